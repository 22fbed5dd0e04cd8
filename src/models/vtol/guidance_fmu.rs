//! VtolGuidance.fmu: the flight-path and velocity controller of the paper's Fig. 8. In: the
//! vehicle's sensed position, velocity and heading; out: pitch, roll, yaw and altitude
//! commands for an attitude and altitude controller (VtolAttitude.fmu or another vendor's).

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::guidance::{length, step, Commands, State};
use super::mission::{Mission, PAPER_SCENARIO};
use crate::fmi::resources::text_or_file;
use crate::fmi::{Log, Model, ModelInfo, Resources, Values};
use crate::{model_variables, variables};

const DEG: f64 = PI / 180.0;
const INF: f64 = f64::INFINITY;

variables! {
    /// Where the mission comes from.
    #[derive(Clone, Debug, PartialEq)]
    pub struct MissionSource {
        /// The mission as text (takeoff, goto, hover, yaw, land, attitude and speed items; see the documentation). Empty: the file mission_file, else the FMU's resources/scenario.mission, else the paper's attitude scenario
        mission: String = string_parameter(""),
        /// A file holding the mission as text, read when mission is empty: an absolute path, or a name in the FMU's resources folder
        mission_file: String = string_parameter(""),
    }

    /// The guidance law's gains, limits and thresholds (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gains {
        /// Horizontal speed of a goto that gives none (and of no speed item before it); also the speed limit of position holds
        speed: f64 = parameter("m/s", 2.0).range(1e-3, INF),
        /// Vertical speed of altitude changes and of a takeoff that gives no rate; a landing's descent down to flare_height
        climb_rate: f64 = parameter("m/s", 1.0).range(1e-3, INF),
        /// Largest rate of change of the altitude profile's climb rate, and its braking
        vertical_accel: f64 = parameter("m/s2", 1.0).range(1e-3, INF),
        /// Climb rate of the altitude profile per m still to go, near its end
        vertical_gain: f64 = parameter("1/s", 2.0).range(1e-3, 100.0),
        /// Descent rate of a landing below flare_height when land gives no rate
        land_rate: f64 = parameter("m/s", 0.3).range(1e-3, INF),
        /// Height above the altitude at initialization (the ground, when starting on it) below which a landing descends at its land rate
        flare_height: f64 = parameter("m", 1.0).range(0.0, INF),
        /// Rate at which the heading command turns to a new heading
        yaw_rate: f64 = parameter("rad/s", 30.0 * DEG).range(1e-6, INF),
        /// Velocity command per m of position error (along and across the leg)
        position_gain: f64 = parameter("1/s", 0.8).range(0.0, 100.0),
        /// Largest rate of change of the velocity command, and the braking of the approach to a waypoint
        max_accel: f64 = parameter("m/s2", 1.5).range(1e-3, INF),
        /// Time constant with which the velocity command follows the position loop (0: at once); keeps position noise out of the acceleration feed-forward
        velocity_smoothing: f64 = parameter("s", 0.3).range(0.0, 60.0),
        /// Horizontal acceleration command per m/s of velocity error
        velocity_gain: f64 = parameter("1/s", 2.0).range(0.0, 100.0),
        /// Horizontal acceleration per m of integrated velocity error (takes out wind and drag)
        velocity_integral_gain: f64 = parameter("1/s2", 0.5).range(0.0, 100.0),
        /// Largest acceleration the velocity integrator may hold
        velocity_integral_limit: f64 = parameter("m/s2", 4.0).range(0.0, INF),
        /// Horizontal acceleration feed-forward per m/s of velocity command (the momentum drag's m_dot/m, about 0.54 1/s in hover)
        drag_feedforward: f64 = parameter("1/s", 0.5).range(0.0, 100.0),
        /// Largest tilt the acceleration command may ask for
        max_tilt: f64 = parameter("rad", 30.0 * DEG).range(0.0, 80.0 * DEG),
        /// A goto is done within this horizontal distance of its waypoint ...
        arrival_radius: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... within this distance of its altitude (also a takeoff) ...
        arrival_height: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... and below this ground speed
        arrival_speed: f64 = parameter("m/s", 0.3).range(0.0, INF),
        /// A yaw item is done within this heading error
        yaw_tolerance: f64 = parameter("rad", 2.0 * DEG).range(0.0, PI),
        /// A takeoff commands no tilt until this far above where it began (the legs are on the ground)
        liftoff_height: f64 = parameter("m", 0.1).range(0.0, INF),
        /// Touchdown: the altitude is less than this above the altitude at initialization (the ground the flight started from, on which the legs stand at that altitude) ...
        touchdown_height: f64 = parameter("m", 0.15).range(0.0, INF),
        /// ... or, elsewhere, stays this far above the descending altitude command (more than a gust that stalls the descent in the air leaves) ...
        touchdown_margin: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... with a vertical speed below this (the legs' bounce and the sensor's noise stay below it) ...
        touchdown_speed: f64 = parameter("m/s", 0.15).range(0.0, INF),
        /// ... for this long; a land followed by more items ends this long after the touchdown
        touchdown_time: f64 = parameter("s", 0.05).range(0.0, INF),
        /// Landed, the altitude command is this far below the vehicle, so the altitude controller takes the rotor down
        landed_depth: f64 = parameter("m", 5.0).range(0.0, INF),
        /// Gravity, for the tilt that gives an acceleration
        gravity: f64 = parameter("m/s2", 9.80665).range(1e-3, 100.0),
    }

    /// What the guidance measures: position (north, east, altitude up), ground velocity
    /// (north, east, down) and heading.
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    pub struct Inputs {
        /// Position north
        pos_n: f64 = input("m", 0.0),
        /// Position east
        pos_e: f64 = input("m", 0.0),
        /// Altitude (positive up)
        h: f64 = input("m", 0.0),
        /// Ground velocity north
        vel_n: f64 = input("m/s", 0.0),
        /// Ground velocity east
        vel_e: f64 = input("m/s", 0.0),
        /// Ground velocity down
        vel_d: f64 = input("m/s", 0.0),
        /// Heading
        psi: f64 = input("rad", 0.0),
    }

    /// The commands for the attitude controller and what the guidance is doing.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Roll command (+ right side down: moves right)
        phi_cmd: f64 = output("rad"),
        /// Pitch command (+ nose up: moves backwards)
        theta_cmd: f64 = output("rad"),
        /// Heading command, in (-pi, pi]
        psi_cmd: f64 = output("rad"),
        /// Altitude command (positive up)
        h_cmd: f64 = output("m"),
        /// Climb rate of the altitude command (feed-forward for the altitude controller)
        climb_rate_cmd: f64 = output("m/s"),
        /// Mission item being flown: 1 for the first, ...; the number of items + 1 once the mission is complete (then the position is held)
        phase: i32 = integer_output(),
        /// true after a landing's touchdown, until the next item (connect to the attitude controller's landed: it takes the rotor down); false otherwise
        // false at the start whatever the knowns (a touchdown takes time): declared so, it is no
        // part of an initialization loop through the attitude controller, which OMSimulator
        // 2.1.3 cannot solve with a Boolean in it.
        landed: bool = boolean_output().initially_depends_on(&[]),
        /// Position being flown to or held, north
        target_n: f64 = output("m"),
        /// Position being flown to or held, east
        target_e: f64 = output("m"),
        /// Altitude the altitude command moves to
        target_h: f64 = output("m"),
        /// Horizontal distance to the target position
        distance_to_target: f64 = output("m"),
        /// Ground velocity command, north (0 in attitude items and on the ground)
        vel_n_cmd: f64 = output("m/s"),
        /// Ground velocity command, east
        vel_e_cmd: f64 = output("m/s"),
    }
}

model_variables! {
    /// VtolGuidance's variables, in value-reference order.
    pub const VARIABLES: Variables {
        mission: MissionSource,
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "VtolGuidance",
    "Ducted-fan VTOL flight-path and velocity controller: flies a mission (takeoff, waypoints at a speed, hover, yaw, land, open attitude schedules) known beforehand, commanding pitch, roll, yaw and altitude",
    Variables::ALL,
    (0.0, 15.0, 0.01),
);

#[derive(Clone, Debug, Default)]
pub struct VtolGuidance {
    mission: Mission,
    gains: Option<Gains>,
    state: State,
    resources: Resources,
}

/// The file in which an SSP's own copy of this FMU carries its mission.
pub const SCENARIO_FILE: &str = "scenario.mission";

/// The mission and where it came from: the text, the file, the FMU's scenario file or the
/// paper's scenario (see [`text_or_file`]).
fn load_mission(values: &Values, resources: &Resources) -> Result<(Mission, String), String> {
    let source = VARIABLES.mission.read(values);
    let text = ("mission", source.mission.as_str());
    let file = ("mission_file", source.mission_file.as_str());
    match text_or_file(resources, text, file, SCENARIO_FILE)? {
        Some((text, origin)) => Mission::parse(&text)
            .map(|m| (m, origin.clone()))
            .map_err(|e| format!("{origin}: {e}")),
        None => Ok((
            Mission::parse(PAPER_SCENARIO).expect("the paper's scenario parses"),
            "the paper's scenario".into(),
        )),
    }
}

/// The outputs of a guidance state and its commands.
fn outputs(s: &State, u: &Inputs, c: &Commands) -> Outputs {
    Outputs {
        phi_cmd: c.phi,
        theta_cmd: c.theta,
        psi_cmd: c.psi,
        h_cmd: c.h,
        climb_rate_cmd: c.climb_rate,
        phase: i32::try_from(s.item + 1).unwrap_or(i32::MAX),
        landed: s.landed,
        target_n: s.target.x,
        target_e: s.target.y,
        target_h: s.target_h,
        distance_to_target: length(s.target - Vector2::new(u.pos_n, u.pos_e)),
        vel_n_cmd: c.velocity.x,
        vel_e_cmd: c.velocity.y,
    }
}

impl VtolGuidance {
    /// One update at `time` after `dt`: on `Err` (outputs no longer finite) nothing changes.
    fn update(&mut self, time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        let gains = self.gains.ok_or("the guidance was not initialized")?;
        let u = VARIABLES.inputs.read(values);
        let mut state = self.state;
        let commands = step(&mut state, &self.mission, &u, &gains, time, dt);
        VARIABLES
            .outputs
            .write_finite(values, &outputs(&state, &u, &commands))?;
        self.state = state;
        Ok(())
    }
}

impl Model for VtolGuidance {
    type Saved = State;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        VtolGuidance::default()
    }

    fn with_resources(resources: &Resources) -> Self {
        VtolGuidance {
            resources: resources.clone(),
            ..VtolGuidance::default()
        }
    }

    fn initialize(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let (mission, origin) = load_mission(values, &self.resources)?;
        log.event(&format!(
            "mission of {} items from {origin}",
            mission.items.len()
        ));
        let state = State::start(&mission, &VARIABLES.inputs.read(values), time);
        let mut started = VtolGuidance {
            mission,
            gains: Some(VARIABLES.gains.read(values)),
            state,
            resources: self.resources.clone(),
        };
        // A zero-length step: the commands at the start, nothing integrated.
        started.update(time, 0.0, values)?;
        *self = started;
        Ok(())
    }

    fn do_step(&mut self, time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        self.update(time + dt, dt, values)
    }

    fn save(&self) -> State {
        self.state
    }

    fn load(&mut self, saved: State, values: &Values) -> Result<(), String> {
        let (mission, _) = load_mission(values, &self.resources)?;
        let numbers = [
            saved.item_start,
            saved.target_h,
            saved.h_cmd,
            saved.climb_rate,
            saved.target_psi,
            saved.psi_cmd,
            saved.item_start_h,
            saved.home_h,
            saved.touchdown_timer,
        ];
        let vectors = [
            saved.target,
            saved.leg_start,
            saved.velocity_integral,
            saved.velocity_cmd,
        ];
        if numbers
            .iter()
            .chain(vectors.iter().flatten())
            .any(|v| !v.is_finite())
        {
            return Err("the saved guidance state holds a non-finite number".into());
        }
        if saved.item > mission.items.len() {
            return Err(format!(
                "the saved mission item {} is beyond the mission's {} items",
                saved.item,
                mission.items.len()
            ));
        }
        if saved.target_psi.abs() > PI || saved.psi_cmd.abs() > PI {
            return Err("the saved heading command is not within +-pi".into());
        }
        self.state = saved;
        self.mission = mission;
        self.gains = Some(VARIABLES.gains.read(values));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_mission_is_the_papers_scenario() {
        let mut values = Values::start(Variables::ALL);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!(values.integer(VARIABLES.outputs.vr(Outputs::phase)), 1);
        assert!((values.real(VARIABLES.outputs.vr(Outputs::theta_cmd)) - 5.0 * DEG).abs() < 1e-12);
        for k in 0..600 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
            let t = (k + 1) as f64 * 0.01;
            let (theta, phi) = (
                values.real(VARIABLES.outputs.vr(Outputs::theta_cmd)),
                values.real(VARIABLES.outputs.vr(Outputs::phi_cmd)),
            );
            if t < 4.995 {
                assert!((theta - 5.0 * DEG).abs() < 1e-12 && phi == 0.0, "t {t}");
            } else if t > 5.005 && t < 8.995 {
                assert!(theta == 0.0 && (phi - 5.0 * DEG).abs() < 1e-12, "t {t}");
            } else if t > 9.005 {
                assert!(theta == 0.0 && phi == 0.0, "t {t}");
            }
            assert_eq!(values.real(VARIABLES.outputs.vr(Outputs::h_cmd)), 0.0);
            assert_eq!(values.real(VARIABLES.outputs.vr(Outputs::psi_cmd)), 0.0);
        }
    }

    #[test]
    fn the_fmus_scenario_file_is_flown_unless_a_text_or_a_file_is_given() {
        let dir =
            std::env::temp_dir().join(format!("flightfmu-vtol-resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(SCENARIO_FILE), "takeoff 5\nland\n").unwrap();
        std::fs::write(dir.join("other.mission"), "takeoff 5\nhover 1\nland\n").unwrap();
        let items = |text: &str, file: &str| {
            let mut values = Values::start(Variables::ALL);
            values.set_string(VARIABLES.mission.vr(MissionSource::mission), text);
            values.set_string(VARIABLES.mission.vr(MissionSource::mission_file), file);
            let mut model = VtolGuidance::with_resources(&Resources::in_folder(&dir));
            model
                .initialize(0.0, &mut values, &Log::silent())
                .map(|()| model.mission.items.len())
        };
        assert_eq!(items("", ""), Ok(2));
        assert_eq!(items("", "other.mission"), Ok(3));
        assert_eq!(items("hover 1", "other.mission"), Ok(1));
        let e = items("", "missing.mission").unwrap_err();
        let folder = dir.display().to_string();
        assert!(
            e.contains("mission_file \"missing.mission\"") && e.contains(&folder),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_malformed_mission_is_an_initialization_error_naming_the_line() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission),
            "takeoff 10\ngoto 1 2\n",
        );
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(
            e.contains("line 2") && e.contains("altitude is missing"),
            "{e}"
        );
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission_file),
            "/nonexistent/mission.txt",
        );
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("mission_file"), "{e}");
    }

    #[test]
    fn inputs_beyond_any_flight_are_an_error_that_changes_nothing() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(VARIABLES.mission.vr(MissionSource::mission), "goto 10 0 5");
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::pos_n), 1e308);
        values.set_real(VARIABLES.inputs.vr(Inputs::pos_e), -1e308);
        values.set_real(VARIABLES.inputs.vr(Inputs::vel_n), 1e308);
        let (before, outputs) = (model.state, values.clone());
        match model.do_step(0.0, 0.01, &mut values) {
            Ok(()) => assert!(values
                .items()
                .iter()
                .all(|v| !matches!(v, crate::fmi::Value::Real(x) if !x.is_finite()))),
            Err(e) => {
                assert!(e.contains("not finite"), "{e}");
                assert_eq!(model.state, before);
                assert_eq!(values, outputs);
            }
        }
    }

    #[test]
    fn saved_state_round_trips_and_garbage_is_refused() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission),
            "takeoff 5\ngoto 10 0 5\nhover 2\nland",
        );
        values.set_real(VARIABLES.inputs.vr(Inputs::h), 0.25);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::h), 5.0);
        for k in 0..800 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
        }
        assert_eq!(values.integer(VARIABLES.outputs.vr(Outputs::phase)), 2);
        let mut other = VtolGuidance::new();
        other.load(model.save(), &values).unwrap();
        assert_eq!(other.state, model.state);
        let beyond = State {
            item: 9,
            ..model.save()
        };
        let e = other.load(beyond, &values).unwrap_err();
        assert!(e.contains("beyond"), "{e}");
        let not_finite = State {
            velocity_cmd: Vector2::new(0.0, f64::INFINITY),
            ..model.save()
        };
        assert!(other.load(not_finite, &values).is_err());
    }
}
