//! The mission: the time series of flight commands known beforehand (the paper's section 3.3:
//! altitude, velocity, yaw, waypoints and hovering time), as text.
//!
//! One item per line; `#` starts a comment; words are case-insensitive; distances in m,
//! altitudes positive up, speeds in m/s, angles in degrees, durations in s. Optional words
//! may come in any order.
//!
//! ```text
//! speed <m/s>                                   speed of the gotos that follow (no time)
//! takeoff <altitude> [rate <m/s>]               climb where it stands to the altitude
//! goto <north> <east> <altitude> [speed <m/s>]  fly a straight leg to the waypoint
//! hover <s>                                     hold the position for a time
//! yaw <deg>                                     turn on the spot to a heading
//! land [rate <m/s>]                             descend where it is and touch down
//! attitude <s> pitch <deg> roll <deg> [yaw <deg>] [altitude <m>]
//!                                               open attitude commands for a time
//! ```
//!
//! `takeoff 10 0.5` and `land 0.3` (the rate without its word) are accepted too. A goto
//! without a speed flies at the last `speed` item's, or at the FMU's `speed` parameter.

use std::f64::consts::PI;

use crate::variables;

const DEG: f64 = PI / 180.0;
/// Largest magnitude of any number in a mission (m, m/s, deg, s): far beyond any flight, and
/// small enough that nothing computed from it overflows.
const LARGEST: f64 = 1e9;

/// One flight command. Angles in rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Item {
    Takeoff {
        altitude: f64,
        rate: Option<f64>,
    },
    Goto {
        north: f64,
        east: f64,
        altitude: f64,
        speed: Option<f64>,
    },
    Hover {
        duration: f64,
    },
    Yaw {
        heading: f64,
    },
    Land {
        rate: Option<f64>,
    },
    Attitude {
        duration: f64,
        pitch: f64,
        roll: f64,
        yaw: Option<f64>,
        altitude: Option<f64>,
    },
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mission {
    pub items: Vec<Item>,
    /// The text line (1-based) of each item.
    pub lines: Vec<usize>,
}

/// The paper's scenario (its Figs. 9–10): pitch 5° for 5 s, roll 5° for 4 s, then level,
/// at altitude 0 m, heading north.
pub const PAPER_SCENARIO: &str = "\
# the paper's attitude scenario (Figs. 9-10), 15 s
attitude 5 pitch 5 roll 0 yaw 0 altitude 0
attitude 4 pitch 0 roll 5
attitude 6 pitch 0 roll 0
";

/// The words of one line, consumed left to right.
struct Words<'a> {
    words: Vec<&'a str>,
    next: usize,
}

impl<'a> Words<'a> {
    fn number(&mut self, what: &str) -> Result<f64, String> {
        let word = self
            .words
            .get(self.next)
            .ok_or_else(|| format!("{what} is missing"))?;
        self.next += 1;
        match word.parse::<f64>() {
            Ok(x) if x.abs() <= LARGEST => Ok(x),
            _ => Err(format!(
                "{what} must be a finite number within +-{LARGEST:e}, not \"{word}\""
            )),
        }
    }

    fn positive(&mut self, what: &str) -> Result<f64, String> {
        let x = self.number(what)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(format!("{what} must be positive, not {x}"))
        }
    }

    fn peek_is_number(&self) -> bool {
        self.words
            .get(self.next)
            .is_some_and(|w| w.parse::<f64>().is_ok())
    }

    /// Optional `word value` pairs among `allowed`, in any order, each at most once.
    fn options(&mut self, allowed: &[&str]) -> Result<Vec<(String, f64)>, String> {
        let mut found: Vec<(String, f64)> = Vec::new();
        while let Some(word) = self.words.get(self.next) {
            let word = word.to_ascii_lowercase();
            if !allowed.contains(&word.as_str()) {
                return Err(format!(
                    "unexpected \"{}\" (expected {})",
                    self.words[self.next],
                    list(allowed)
                ));
            }
            if found.iter().any(|(w, _)| *w == word) {
                return Err(format!("{word} given twice"));
            }
            self.next += 1;
            let value = self.number(&word)?;
            found.push((word, value));
        }
        Ok(found)
    }
}

fn list(words: &[&str]) -> String {
    if words.is_empty() {
        "nothing more".into()
    } else {
        words
            .iter()
            .map(|w| format!("\"{w}\""))
            .collect::<Vec<_>>()
            .join(" or ")
    }
}

fn option(found: &[(String, f64)], word: &str) -> Option<f64> {
    found.iter().find(|(w, _)| w == word).map(|(_, v)| *v)
}

fn positive_option(found: &[(String, f64)], word: &str) -> Result<Option<f64>, String> {
    match option(found, word) {
        Some(x) if x <= 0.0 => Err(format!("{word} must be positive, not {x}")),
        x => Ok(x),
    }
}

/// A tilt command must be less than 90°.
fn tilt(x: f64, what: &str) -> Result<f64, String> {
    if x.abs() < 90.0 {
        Ok(x * DEG)
    } else {
        Err(format!("{what} {x} deg is not within (-90, 90) deg"))
    }
}

/// A rate given as `rate <m/s>` or as a bare number.
fn rate(words: &mut Words) -> Result<Option<f64>, String> {
    if words.peek_is_number() {
        let r = words.positive("the rate")?;
        words.options(&[])?;
        Ok(Some(r))
    } else {
        positive_option(&words.options(&["rate"])?, "rate")
    }
}

impl Mission {
    /// Parses the mission text; an error names the line and what is wrong with it.
    pub fn parse(text: &str) -> Result<Mission, String> {
        let mut mission = Mission::default();
        let mut speed = None;
        for (i, line) in text.lines().enumerate() {
            let content = line.split('#').next().unwrap_or("");
            let mut all = content.split_whitespace();
            let Some(keyword) = all.next() else { continue };
            let mut words = Words {
                words: all.collect(),
                next: 0,
            };
            let keyword = keyword.to_ascii_lowercase();
            let item = match keyword.as_str() {
                "speed" => {
                    let s = words.positive("the speed");
                    s.and_then(|s| words.options(&[]).map(|_| s)).map(|s| {
                        speed = Some(s);
                        None
                    })
                }
                "takeoff" => (|| {
                    let altitude = words.number("the altitude")?;
                    Ok(Some(Item::Takeoff { altitude, rate: rate(&mut words)? }))
                })(),
                "goto" => (|| {
                    let north = words.number("north")?;
                    let east = words.number("east")?;
                    let altitude = words.number("the altitude")?;
                    let found = words.options(&["speed"])?;
                    let speed = positive_option(&found, "speed")?.or(speed);
                    Ok(Some(Item::Goto { north, east, altitude, speed }))
                })(),
                "hover" => (|| {
                    let duration = words.number("the hover time")?;
                    if duration < 0.0 {
                        return Err(format!("the hover time must not be negative, not {duration}"));
                    }
                    words.options(&[])?;
                    Ok(Some(Item::Hover { duration }))
                })(),
                "yaw" => (|| {
                    let heading = words.number("the heading")? * DEG;
                    words.options(&[])?;
                    Ok(Some(Item::Yaw { heading }))
                })(),
                "land" => rate(&mut words).map(|rate| Some(Item::Land { rate })),
                "attitude" => (|| {
                    let duration = words.positive("the duration")?;
                    let found = words.options(&["pitch", "roll", "yaw", "altitude"])?;
                    let required = |w: &str| option(&found, w).ok_or_else(|| format!("{w} is missing (attitude <s> pitch <deg> roll <deg> [yaw <deg>] [altitude <m>])"));
                    let pitch = tilt(required("pitch")?, "pitch")?;
                    let roll = tilt(required("roll")?, "roll")?;
                    Ok(Some(Item::Attitude {
                        duration,
                        pitch,
                        roll,
                        yaw: option(&found, "yaw").map(|y| y * DEG),
                        altitude: option(&found, "altitude"),
                    }))
                })(),
                _ => Err(format!(
                    "unknown item \"{keyword}\" (expected speed, takeoff, goto, hover, yaw, land or attitude)"
                )),
            };
            match item {
                Ok(Some(item)) => {
                    mission.items.push(item);
                    mission.lines.push(i + 1);
                }
                Ok(None) => {}
                Err(e) => return Err(format!("line {}: {e}: \"{}\"", i + 1, line.trim())),
            }
        }
        Ok(mission)
    }
}

/// The file in which an SSP's own copy of VtolGuidance.fmu carries its mission.
pub const SCENARIO_FILE: &str = "scenario.mission";

// Where the text comes from, declared as the FMU's variables.
variables! {
    /// Where the mission comes from.
    #[derive(Clone, Debug, PartialEq)]
    pub struct MissionSource {
        /// The mission as text (takeoff, goto, hover, yaw, land, attitude and speed items; see the documentation). Empty: the file mission_file, else the FMU's resources/scenario.mission, else the paper's attitude scenario
        mission: String = string_parameter(""),
        /// A file holding the mission as text, read when mission is empty: an absolute path, or a name in the FMU's resources folder
        mission_file: String = string_parameter(""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_item_parses_with_its_options() {
        let m = Mission::parse(
            "# a mission\n\
             takeoff 10 rate 0.5\n\
             TAKEOFF 12 0.8   # the rate without its word\n\
             speed 3\n\
             goto 20 0 10\n\
             goto 20 20 12 speed 1.5\n\
             \n\
             hover 5\n\
             yaw -90\n\
             attitude 2 roll -3 pitch 5 altitude 4\n\
             land\n\
             land 0.2\n",
        )
        .unwrap();
        assert_eq!(
            m.items,
            vec![
                Item::Takeoff {
                    altitude: 10.0,
                    rate: Some(0.5)
                },
                Item::Takeoff {
                    altitude: 12.0,
                    rate: Some(0.8)
                },
                Item::Goto {
                    north: 20.0,
                    east: 0.0,
                    altitude: 10.0,
                    speed: Some(3.0)
                },
                Item::Goto {
                    north: 20.0,
                    east: 20.0,
                    altitude: 12.0,
                    speed: Some(1.5)
                },
                Item::Hover { duration: 5.0 },
                Item::Yaw {
                    heading: -90.0 * DEG
                },
                Item::Attitude {
                    duration: 2.0,
                    pitch: 5.0 * DEG,
                    roll: -3.0 * DEG,
                    yaw: None,
                    altitude: Some(4.0)
                },
                Item::Land { rate: None },
                Item::Land { rate: Some(0.2) },
            ]
        );
        assert_eq!(m.lines, vec![2, 3, 5, 6, 8, 9, 10, 11, 12]);
        let paper = Mission::parse(PAPER_SCENARIO).unwrap();
        assert_eq!(paper.items.len(), 3);
        assert!(Mission::parse("# nothing\n\n").unwrap().items.is_empty());
    }

    #[test]
    fn a_malformed_mission_is_refused_naming_the_line() {
        let cases = [
            ("takeoff 10\nfly 3 4 5", "line 2: unknown item \"fly\""),
            ("goto 1 2", "line 1: the altitude is missing"),
            (
                "goto 1 x 3",
                "line 1: east must be a finite number within +-1e9, not \"x\"",
            ),
            ("goto 1 2 3 speed 0", "line 1: speed must be positive"),
            ("goto 1 2 3 speed", "line 1: speed is missing"),
            ("goto 1 2 3 fast 4", "line 1: unexpected \"fast\""),
            (
                "\n\nhover -1",
                "line 3: the hover time must not be negative",
            ),
            ("hover 1 2", "line 1: unexpected \"2\""),
            (
                "hover inf",
                "line 1: the hover time must be a finite number",
            ),
            ("land rate -1", "line 1: rate must be positive"),
            ("takeoff 10 0", "line 1: the rate must be positive"),
            ("attitude 5 pitch 5", "line 1: roll is missing"),
            (
                "attitude 5 pitch 95 roll 0",
                "line 1: pitch 95 deg is not within",
            ),
            (
                "attitude 0 pitch 5 roll 0",
                "line 1: the duration must be positive",
            ),
            (
                "attitude 5 pitch 5 roll 0 pitch 3",
                "line 1: pitch given twice",
            ),
            ("speed -3", "line 1: the speed must be positive"),
            ("yaw NaN", "line 1: the heading must be a finite number"),
            (
                "goto 1e300 0 10",
                "line 1: north must be a finite number within",
            ),
        ];
        for (text, expected) in cases {
            let e = Mission::parse(text).unwrap_err();
            assert!(e.starts_with(expected), "{text:?}: {e}");
        }
    }
}
