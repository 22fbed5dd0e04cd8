//! The desired flight path, known beforehand (docs/control.md): a start point, direction and speed,
//! then straight lines and circular arcs. An arc turns the direction of flight in the plane
//! that its start and end directions span, so one segment type covers turns, pull-ups and the
//! paper's quarter upward circle.
//!
//! Text form, one item per line (`#` starts a comment; distances m, angles deg, speed m/s;
//! the start altitude is positive up):
//! ```text
//! start <north> <east> <altitude> heading <deg> gamma <deg> speed <m/s>
//! line <length>
//! arc <radius> heading <deg> gamma <deg>      (the direction of flight at the arc's end)
//! ```
//! Beyond its last segment the path goes on straight.

use nalgebra::Vector3;

use crate::math::real::Real;
use crate::variables;

/// The paper's F-16 path (Yoshitani et al., Figs. 3-4; docs/control.md): 400 ft level, a quarter
/// upward circle of 1700 ft, 800 ft vertical, a quarter circle ending level heading east.
pub const PAPER_PATH: &str = "\
# The paper's F-16 path: sea level, north, 156 m/s (512 ft/s)
start 0 0 0 heading 0 gamma 0 speed 156
line 122       # 400 ft level
arc 518 heading 0 gamma 90    # quarter upward circle, 1700 ft
line 244       # 800 ft vertical climb
arc 518 heading 90 gamma 0    # quarter circle ending level, heading east
line 3000      # level flight east
";

#[derive(Clone, Debug, PartialEq)]
enum Piece {
    Line {
        start: Vector3<f64>,
        direction: Vector3<f64>,
        length: f64,
    },
    /// Starts at `center - radius·inward`, flying along `tangent`, turning by `angle` toward
    /// `inward` (the unit vector from the start toward the centre).
    Arc {
        center: Vector3<f64>,
        radius: f64,
        inward: Vector3<f64>,
        tangent: Vector3<f64>,
        angle: f64,
    },
}

impl Piece {
    fn length(&self) -> f64 {
        match *self {
            Piece::Line { length, .. } => length,
            Piece::Arc { radius, angle, .. } => radius * angle,
        }
    }

    /// Point, unit tangent and curvature vector (toward the centre, magnitude 1/R) at
    /// distance `s` from the piece's start, over any [`Real`].
    fn at<T: Real>(&self, s: T) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
        let real = |v: Vector3<f64>| v.map(T::from);
        match *self {
            Piece::Line {
                start, direction, ..
            } => (
                real(start) + real(direction) * s,
                real(direction),
                Vector3::zeros(),
            ),
            Piece::Arc {
                center,
                radius,
                inward,
                tangent,
                ..
            } => {
                let (center, inward, tangent) = (real(center), real(inward), real(tangent));
                let (sin, cos) = (s / radius).sin_cos();
                let point = center + (tangent * sin - inward * cos) * T::from(radius);
                let direction = tangent * cos + inward * sin;
                let curvature = (inward * cos - tangent * sin) / T::from(radius);
                (point, direction, curvature)
            }
        }
    }

    /// The distance along the piece of the point nearest to `x`, within the piece.
    fn project(&self, x: &Vector3<f64>) -> f64 {
        match *self {
            Piece::Line {
                start,
                direction,
                length,
            } => (x - start).dot(&direction).clamp(0.0, length),
            Piece::Arc {
                center,
                radius,
                inward,
                tangent,
                angle,
            } => {
                let r = x - center;
                let phi = r.dot(&tangent).atan2(-r.dot(&inward));
                // Angles just before the start (negative) stay at the start.
                let phi = if phi < -0.5 * (2.0 * std::f64::consts::PI - angle) {
                    phi + 2.0 * std::f64::consts::PI
                } else {
                    phi
                };
                radius * phi.clamp(0.0, angle)
            }
        }
    }
}

/// A flight path with its pieces laid end to end.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    pieces: Vec<Piece>,
    /// Distance along the path at the start of each piece.
    starts: Vec<f64>,
    pub speed: f64,
}

/// Unit direction of flight in NED from heading and flight-path angle (up positive).
pub fn direction(heading: f64, gamma: f64) -> Vector3<f64> {
    Vector3::new(
        gamma.cos() * heading.cos(),
        gamma.cos() * heading.sin(),
        -gamma.sin(),
    )
}

/// Where the aircraft is relative to the path (over any [`Real`]: in dual numbers for the
/// exact derivatives of Model Exchange).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection<T: Real = f64> {
    /// Distance along the path of the nearest point.
    pub s: T,
    pub point: Vector3<T>,
    pub tangent: Vector3<T>,
    /// Toward the centre of curvature, magnitude 1/R (zero on lines).
    pub curvature: Vector3<T>,
    pub piece: usize,
}

impl Path {
    /// Parses the text form; the message names the line and what is wrong with it.
    pub fn parse(text: &str) -> Result<Path, String> {
        let mut start: Option<(Vector3<f64>, Vector3<f64>, f64)> = None;
        let mut pieces = Vec::new();
        let mut position = Vector3::zeros();
        let mut heading_now = Vector3::x();
        for (number, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let at = |message: String| {
                format!("path line {}: {message} (\"{}\")", number + 1, raw.trim())
            };
            let words: Vec<&str> = line.split_whitespace().collect();
            let numbers = |indices: &[usize]| -> Result<Vec<f64>, String> {
                indices
                    .iter()
                    .map(|&i| {
                        let word = words.get(i).ok_or_else(|| {
                            at(format!("expected a number in position {}", i + 1))
                        })?;
                        word.parse::<f64>()
                            .ok()
                            .filter(|v| v.is_finite())
                            .ok_or_else(|| at(format!("\"{word}\" is not a finite number")))
                    })
                    .collect()
            };
            let keyword = |i: usize, expected: &str| -> Result<(), String> {
                match words.get(i) {
                    Some(w) if *w == expected => Ok(()),
                    _ => Err(at(format!("expected \"{expected}\" in position {}", i + 1))),
                }
            };
            match words[0] {
                "start" => {
                    if start.is_some() {
                        return Err(at("a second start".into()));
                    }
                    keyword(4, "heading")?;
                    keyword(6, "gamma")?;
                    keyword(8, "speed")?;
                    let v = numbers(&[1, 2, 3, 5, 7, 9])?;
                    if v[5] <= 0.0 {
                        return Err(at("the speed must be > 0".into()));
                    }
                    position = Vector3::new(v[0], v[1], -v[2]);
                    heading_now = direction(v[3].to_radians(), v[4].to_radians());
                    start = Some((position, heading_now, v[5]));
                }
                _ if start.is_none() => {
                    return Err(at("the path must begin with a start line".into()))
                }
                "line" => {
                    let length = numbers(&[1])?[0];
                    if length <= 0.0 {
                        return Err(at("a line's length must be > 0".into()));
                    }
                    pieces.push(Piece::Line {
                        start: position,
                        direction: heading_now,
                        length,
                    });
                    position += heading_now * length;
                }
                "arc" => {
                    keyword(2, "heading")?;
                    keyword(4, "gamma")?;
                    let v = numbers(&[1, 3, 5])?;
                    let radius = v[0];
                    if radius <= 0.0 {
                        return Err(at("an arc's radius must be > 0".into()));
                    }
                    let end = direction(v[1].to_radians(), v[2].to_radians());
                    let axis = heading_now.cross(&end);
                    let angle = axis.norm().atan2(heading_now.dot(&end));
                    if angle < 1e-6 {
                        return Err(at(
                            "the arc does not change the direction of flight: use a line".into(),
                        ));
                    }
                    if axis.norm() < 1e-6 {
                        return Err(at("a 180° arc has no plane: split it into two arcs".into()));
                    }
                    let inward = axis.normalize().cross(&heading_now);
                    let arc = Piece::Arc {
                        center: position + inward * radius,
                        radius,
                        inward,
                        tangent: heading_now,
                        angle,
                    };
                    let (end_point, end_direction, _) = arc.at(arc.length());
                    pieces.push(arc);
                    position = end_point;
                    heading_now = end_direction;
                }
                other => return Err(at(format!("unknown item \"{other}\" (start, line or arc)"))),
            }
        }
        let Some((_, _, speed)) = start else {
            return Err("the path is empty: it needs a start line".into());
        };
        if pieces.is_empty() {
            return Err("the path has no segment after its start".into());
        }
        let mut starts = Vec::with_capacity(pieces.len());
        let mut s = 0.0;
        for piece in &pieces {
            starts.push(s);
            s += piece.length();
        }
        Ok(Path {
            pieces,
            starts,
            speed,
        })
    }

    pub fn length(&self) -> f64 {
        self.starts.last().unwrap() + self.pieces.last().unwrap().length()
    }

    /// Point, tangent and curvature at distance `s`; beyond the end the path goes straight on.
    /// Over any [`Real`], the piece chosen on the value of `s`.
    pub fn at<T: Real>(&self, s: T) -> Projection<T> {
        let s = s.clamp_re(0.0, f64::INFINITY);
        let piece = self
            .starts
            .iter()
            .rposition(|&start| start <= s.re())
            .unwrap_or(0);
        let last = self.pieces.len() - 1;
        let local = s - self.starts[piece];
        if piece == last && local.re() > self.pieces[last].length() {
            let end = self.pieces[last].length();
            let (point, tangent, _) = self.pieces[last].at(T::from(end));
            return Projection {
                s,
                point: point + tangent * (local - end),
                tangent,
                curvature: Vector3::zeros(),
                piece,
            };
        }
        let (point, tangent, curvature) = self.pieces[piece].at(local);
        Projection {
            s,
            point,
            tangent,
            curvature,
            piece,
        }
    }

    /// [`Path::project`] over any [`Real`]: the nearest point is sought on the value of `x`,
    /// and where it is the foot of the perpendicular (inside a piece) its distance along the
    /// path moves with `x` as the implicit function (p(s) − x)·t(s) = 0 says,
    /// ds/dx = t / (1 + κ·(p − x)), exact to first order (a dual number's derivative; its
    /// value is [`Path::project`]'s). Where the nearest point is held (at the progress, at a
    /// piece's end) it does not move.
    pub fn project_real<T: Real>(&self, x: &Vector3<T>, from: f64, window: f64) -> Projection<T> {
        let value = x.map(|v| v.re());
        let nearest = self.project(&value, from, window);
        let mut s = T::from(nearest.s);
        if T::DUAL {
            let off = nearest.point - value;
            let perpendicular = off.dot(&nearest.tangent).abs() <= 1e-9 * off.norm().max(1.0);
            if perpendicular {
                let moved = (x - value.map(T::from)).dot(&nearest.tangent.map(T::from));
                s += moved / (1.0 + nearest.curvature.dot(&off));
            }
        }
        self.at(s)
    }

    /// The nearest point to `x` at or after `from` (the aircraft's progress so far), among the
    /// pieces within `window` metres of path ahead: progress never jumps to a later part of
    /// the path that happens to pass close by.
    pub fn project(&self, x: &Vector3<f64>, from: f64, window: f64) -> Projection {
        let mut best = self.at(from);
        let mut best_distance = (best.point - x).norm();
        let first = self.at(from).piece;
        for piece in first..self.pieces.len() {
            let start = self.starts[piece];
            if start > from + window {
                break;
            }
            let mut s = start + self.pieces[piece].project(x);
            if piece == self.pieces.len() - 1 {
                // The straight continuation beyond the end.
                let (end, tangent, _) = self.pieces[piece].at(self.pieces[piece].length());
                let beyond = (x - end).dot(&tangent);
                if beyond > 0.0 {
                    s = self.length() + beyond;
                }
            }
            let candidate = self.at(s.max(from));
            let distance = (candidate.point - x).norm();
            if distance < best_distance {
                best = candidate;
                best_distance = distance;
            }
        }
        best
    }
}

/// The file in which an SSP's own copy of FixedWingGuidance.fmu carries its path.
pub const SCENARIO_FILE: &str = "scenario.path";

// Where the text comes from, declared as the FMU's variables.
variables! {
    /// Where the path comes from.
    #[derive(Clone, Debug, PartialEq)]
    pub struct PathSource {
        /// The desired path as text (start, line and arc items; see the documentation). Empty: the file path_file, else the FMU's resources/scenario.path, else the paper's path
        path: String = string_parameter(""),
        /// A file holding the path as text, read when path is empty: an absolute path, or a name in the FMU's resources folder
        path_file: String = string_parameter(""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn the_paper_path_climbs_and_ends_level_heading_east() {
        let path = Path::parse(PAPER_PATH).unwrap();
        assert_eq!(path.speed, 156.0);
        // After the level line and the quarter circle: 122 + 518 north, 518 up, flying up.
        let top_of_arc = path.at(122.0 + 518.0 * FRAC_PI_2);
        assert!((top_of_arc.point - Vector3::new(640.0, 0.0, -518.0)).norm() < 1e-9);
        assert!((top_of_arc.tangent - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        let end = path.at(path.length() - 3000.0);
        // The second arc turns from up to east: centre 518 m east, ends 518 m higher.
        assert!(
            (end.point - Vector3::new(640.0, 518.0, -(518.0 + 244.0 + 518.0))).norm() < 1e-9,
            "{}",
            end.point
        );
        assert!((end.tangent - Vector3::y()).norm() < 1e-12);
    }

    #[test]
    fn curvature_points_to_the_centre_with_magnitude_one_over_r() {
        let path = Path::parse(PAPER_PATH).unwrap();
        let p = path.at(122.0 + 100.0);
        assert!((p.curvature.norm() - 1.0 / 518.0).abs() < 1e-12);
        assert!(
            (p.point + p.curvature * 518.0 * 518.0 - Vector3::new(122.0, 0.0, -518.0)).norm()
                < 1e-9
        );
    }

    #[test]
    fn projection_finds_the_nearest_point_and_keeps_progress() {
        let path = Path::parse(PAPER_PATH).unwrap();
        let p = path.project(&Vector3::new(60.0, 5.0, -3.0), 0.0, 2000.0);
        assert!((p.s - 60.0).abs() < 1e-12);
        // A point off the arc projects radially onto it.
        let on_arc = path.at(122.0 + 300.0);
        let outward = -on_arc.curvature.normalize();
        let p = path.project(&(on_arc.point + outward * 10.0), 122.0, 2000.0);
        assert!((p.s - (122.0 + 300.0)).abs() < 1e-9, "{}", p.s);
        // Beyond the end the path goes on straight east.
        let far = path.at(path.length() + 500.0);
        assert!((far.point - path.at(path.length()).point - Vector3::y() * 500.0).norm() < 1e-9);
        let p = path.project(
            &(far.point + Vector3::new(0.0, 0.0, 7.0)),
            path.length() - 100.0,
            2000.0,
        );
        assert!((p.s - (path.length() + 500.0)).abs() < 1e-9);
    }

    #[test]
    fn malformed_paths_are_refused_naming_the_line() {
        for (text, expected) in [
            ("", "empty"),
            ("line 100", "must begin with a start"),
            ("start 0 0 0 heading 0 gamma 0 speed 100\nline -5", "line 2"),
            (
                "start 0 0 0 heading 0 gamma 0 speed 100\narc 500 heading 0 gamma 0",
                "does not change",
            ),
            (
                "start 0 0 0 heading 0 gamma 0 speed 100\narc 500 heading 180 gamma 0",
                "180",
            ),
            (
                "start 0 0 0 heading 0 gamma 0 speed 100\nloop 5",
                "unknown item",
            ),
            (
                "start 0 0 0 heading x gamma 0 speed 100",
                "\"x\" is not a finite number",
            ),
            ("start 0 0 0 heading 0 gamma 0 speed 100", "no segment"),
        ] {
            let err = Path::parse(text).unwrap_err();
            assert!(err.contains(expected), "{text:?}: {err}");
        }
    }
}
