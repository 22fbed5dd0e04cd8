//! Look-up tables: piecewise-multilinear interpolation on breakpoint axes, with linear
//! extrapolation from the end segments (never clamped).
//!
//! Aerodynamic and engine data are tabulated on a few breakpoints and the model is flown
//! beyond them (high alpha, large deflections, altitude above the last column). Clamping
//! would silently freeze a coefficient there; the Stevens & Lewis Fortran extrapolates the
//! end segment instead, and so do we.
//!
//! One axis type ([`Axis`], uniform or with arbitrary breakpoints) serves both table shapes:
//! [`Table1`] (one input) and [`Table2`] (rows × columns). Everything is `const`-constructible
//! and a look-up allocates nothing. When several tables share an axis, locate the input once
//! with [`Axis::locate`] and evaluate each table with `at`.

/// Where an input falls on an axis: the segment `[index, index + 1]` used for interpolation
/// and the fraction along it (below 0 or above 1 when extrapolating).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub index: usize,
    pub frac: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Spacing {
    /// Breakpoints `first + i * step`; stores 1/step so a look-up is a multiply and a floor.
    Uniform { first: f64, inv_step: f64 },
    /// Strictly increasing breakpoints.
    Breakpoints(&'static [f64]),
}

/// The breakpoints of one table input (at least two).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    spacing: Spacing,
    len: usize,
}

impl Axis {
    /// `len` breakpoints `first, first + step, ...`; `step > 0`, `len >= 2`.
    pub const fn uniform(first: f64, step: f64, len: usize) -> Self {
        assert!(len >= 2, "an axis needs at least two breakpoints");
        assert!(step > 0.0, "breakpoints must increase");
        Axis {
            spacing: Spacing::Uniform {
                first,
                inv_step: 1.0 / step,
            },
            len,
        }
    }

    /// Arbitrary strictly increasing breakpoints.
    pub const fn breakpoints(points: &'static [f64]) -> Self {
        assert!(points.len() >= 2, "an axis needs at least two breakpoints");
        let mut i = 1;
        while i < points.len() {
            assert!(points[i] > points[i - 1], "breakpoints must increase");
            i += 1;
        }
        Axis {
            spacing: Spacing::Breakpoints(points),
            len: points.len(),
        }
    }

    /// Number of breakpoints.
    pub const fn len(&self) -> usize {
        self.len
    }

    /// Never true: an axis has at least two breakpoints.
    pub const fn is_empty(&self) -> bool {
        false
    }

    /// The interpolation segment of `x`. Outside the axis the end segment is returned with a
    /// fraction outside 0..1, which extrapolates it linearly. A NaN input gives a NaN fraction
    /// (and a NaN look-up), never a panic.
    #[inline]
    pub fn locate(&self, x: f64) -> Segment {
        let last = self.len - 2;
        match self.spacing {
            Spacing::Uniform { first, inv_step } => {
                let s = (x - first) * inv_step;
                // The cast truncates, which is the floor for s >= 0, and saturates negative
                // and NaN values to 0: segment 0 is where those belong anyway. (Cheaper than
                // f64::floor, a library call on baseline x86-64.)
                let index = (s as usize).min(last);
                Segment {
                    index,
                    frac: s - index as f64,
                }
            }
            Spacing::Breakpoints(points) => {
                // Points are few; count the interior breakpoints at or below x.
                let index = points[1..=last].iter().take_while(|&&p| p <= x).count();
                let (x0, x1) = (points[index], points[index + 1]);
                Segment {
                    index,
                    frac: (x - x0) / (x1 - x0),
                }
            }
        }
    }
}

/// Linear interpolation written so that `frac` 0 and 1 return the end values exactly.
#[inline(always)]
fn lerp(a: f64, b: f64, frac: f64) -> f64 {
    (1.0 - frac) * a + frac * b
}

/// A table of one input: `values[i]` at breakpoint `i` of `axis`.
#[derive(Clone, Copy, Debug)]
pub struct Table1<const N: usize> {
    axis: Axis,
    values: [f64; N],
}

impl<const N: usize> Table1<N> {
    pub const fn new(axis: Axis, values: [f64; N]) -> Self {
        assert!(axis.len == N, "axis and values differ in length");
        Table1 { axis, values }
    }

    pub const fn axis(&self) -> &Axis {
        &self.axis
    }

    pub const fn values(&self) -> &[f64; N] {
        &self.values
    }

    /// The interpolated (or extrapolated) value at `x`.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        self.at(self.axis.locate(x))
    }

    /// The value at a segment located on this table's axis (or an identical one).
    #[inline]
    pub fn at(&self, s: Segment) -> f64 {
        lerp(self.values[s.index], self.values[s.index + 1], s.frac)
    }
}

/// A table of two inputs: `values[r][c]` at breakpoint `r` of `rows` and `c` of `cols`.
#[derive(Clone, Copy, Debug)]
pub struct Table2<const R: usize, const C: usize> {
    rows: Axis,
    cols: Axis,
    values: [[f64; C]; R],
}

impl<const R: usize, const C: usize> Table2<R, C> {
    pub const fn new(rows: Axis, cols: Axis, values: [[f64; C]; R]) -> Self {
        assert!(rows.len == R, "row axis and values differ in length");
        assert!(cols.len == C, "column axis and values differ in length");
        Table2 { rows, cols, values }
    }

    pub const fn rows(&self) -> &Axis {
        &self.rows
    }

    pub const fn cols(&self) -> &Axis {
        &self.cols
    }

    pub const fn values(&self) -> &[[f64; C]; R] {
        &self.values
    }

    /// The bilinearly interpolated (or extrapolated) value at (`row_x`, `col_x`).
    #[inline]
    pub fn eval(&self, row_x: f64, col_x: f64) -> f64 {
        self.at(self.rows.locate(row_x), self.cols.locate(col_x))
    }

    /// The value at segments located on this table's axes (or identical ones).
    #[inline]
    pub fn at(&self, r: Segment, c: Segment) -> f64 {
        let low = &self.values[r.index];
        let high = &self.values[r.index + 1];
        let at_low = lerp(low[c.index], low[c.index + 1], c.frac);
        let at_high = lerp(high[c.index], high[c.index + 1], c.frac);
        lerp(at_low, at_high, r.frac)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: Axis = Axis::uniform(-10.0, 5.0, 4); // -10, -5, 0, 5
    const LINE: Table1<4> = Table1::new(X, [1.0, 3.0, 2.0, 6.0]);
    const UNEVEN: Axis = Axis::breakpoints(&[0.0, 1.0, 4.0]);
    const LINE_UNEVEN: Table1<3> = Table1::new(UNEVEN, [0.0, 2.0, -1.0]);
    // rows y = 0, 10, 20; columns x = -10, -5, 0, 5
    const PLANE: Table2<3, 4> = Table2::new(
        Axis::uniform(0.0, 10.0, 3),
        X,
        [
            [1.0, 3.0, 2.0, 6.0],
            [2.0, 5.0, 0.0, 4.0],
            [0.0, 1.0, 1.0, 8.0],
        ],
    );

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn grid_points_return_the_tabulated_values() {
        for (i, &v) in LINE.values().iter().enumerate() {
            assert_eq!(LINE.eval(-10.0 + 5.0 * i as f64), v);
        }
        for (i, &v) in LINE_UNEVEN.values().iter().enumerate() {
            assert_eq!(LINE_UNEVEN.eval([0.0, 1.0, 4.0][i]), v);
        }
        for r in 0..3 {
            for c in 0..4 {
                let (y, x) = (10.0 * r as f64, -10.0 + 5.0 * c as f64);
                assert_eq!(PLANE.eval(y, x), PLANE.values()[r][c], "at ({y}, {x})");
            }
        }
    }

    #[test]
    fn between_grid_points_interpolates_linearly() {
        assert!(close(LINE.eval(-8.0), 1.0 + 0.4 * 2.0));
        assert!(close(LINE.eval(-2.5), 2.5));
        assert!(close(LINE.eval(4.0), 2.0 + 0.8 * 4.0));
        assert!(close(LINE_UNEVEN.eval(0.25), 0.5));
        assert!(close(LINE_UNEVEN.eval(2.5), 0.5));
        // bilinear in a cell: rows 0..10 at 0.3, columns -5..0 at 0.6
        let low = 3.0 + 0.6 * (2.0 - 3.0);
        let high = 5.0 + 0.6 * (0.0 - 5.0);
        assert!(close(PLANE.eval(3.0, -2.0), low + 0.3 * (high - low)));
    }

    #[test]
    fn beyond_either_end_extrapolates_the_end_segment() {
        // below -10: slope of the first segment (3 - 1) / 5
        assert!(close(LINE.eval(-20.0), 1.0 - 2.0 * 2.0));
        // above 5: slope of the last segment (6 - 2) / 5
        assert!(close(LINE.eval(12.5), 6.0 + 1.5 * 4.0));
        assert!(close(LINE_UNEVEN.eval(-1.0), -2.0));
        assert!(close(LINE_UNEVEN.eval(7.0), -4.0));
    }

    #[test]
    fn two_input_table_extrapolates_both_ends_of_each_axis() {
        // columns below and above, on a grid row
        assert!(close(PLANE.eval(10.0, -15.0), 2.0 - (5.0 - 2.0)));
        assert!(close(PLANE.eval(10.0, 10.0), 4.0 + (4.0 - 0.0)));
        // rows below and above, on a grid column
        assert!(close(PLANE.eval(-5.0, 0.0), 2.0 - 0.5 * (0.0 - 2.0)));
        assert!(close(PLANE.eval(30.0, 5.0), 8.0 + (8.0 - 4.0)));
        // both at once (a corner): the corner cell (rows 10..20, columns 0..5) extended;
        // row 40 is 3 row-steps past row 10, column 12.5 is 2.5 column-steps past column 0.
        let at = |r: usize, c: usize| PLANE.values()[r][c];
        let (fr, fc) = (3.0, 2.5);
        let low = at(1, 2) + fc * (at(1, 3) - at(1, 2));
        let high = at(2, 2) + fc * (at(2, 3) - at(2, 2));
        let expected = low + fr * (high - low);
        assert!(close(PLANE.eval(40.0, 12.5), expected));
    }

    #[test]
    fn nan_input_gives_nan_not_a_panic() {
        assert!(LINE.eval(f64::NAN).is_nan());
        assert!(LINE_UNEVEN.eval(f64::NAN).is_nan());
        assert!(PLANE.eval(f64::NAN, 0.0).is_nan());
    }
}
