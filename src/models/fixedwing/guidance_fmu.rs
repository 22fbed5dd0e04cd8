//! FixedWingGuidance.fmu: the flight-path controller, the heading and flight-path-angle
//! controller and the acceleration controller of the paper's Fig. 2, as one FMU. In: the
//! aircraft's sensed state; out: load factor, bank error and airspeed commands for an
//! autopilot (FixedWingAutopilot.fmu or another vendor's).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::guidance::{guide, Aircraft, Gains};
use super::path::{Path, PAPER_PATH};
use crate::blocks::controller::{finite, Controller, ControllerFmu, Ports};
use crate::blocks::scenario::Source;
use crate::fmi::{Log, ModelInfo, Resources, Values};
use crate::math::attitude::Euler;
use crate::{model_variables, variables};

variables! {
    /// Where the path comes from.
    #[derive(Clone, Debug, PartialEq)]
    pub struct PathSource {
        /// The desired path as text (start, line and arc items; see the documentation). Empty: the file path_file, else the FMU's resources/scenario.path, else the paper's path
        path: String = string_parameter(""),
        /// A file holding the path as text, read when path is empty: an absolute path, or a name in the FMU's resources folder
        path_file: String = string_parameter(""),
    }

    /// The aircraft's sensed state.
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
        /// True airspeed
        vt: f64 = input("m/s", 0.0),
        /// Angle of attack
        alpha: f64 = input("rad", 0.0),
        /// Sideslip angle
        beta: f64 = input("rad", 0.0),
        /// Roll angle
        phi: f64 = input("rad", 0.0),
        /// Pitch angle
        theta: f64 = input("rad", 0.0),
        /// Heading
        psi: f64 = input("rad", 0.0),
    }

    /// The commands for the autopilot and where on the path the guidance is.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Load factor the wings must make
        nz_cmd: f64 = output("1"),
        /// Roll from the present attitude that points the lift where the required specific force is (+ right wing down)
        bank_error: f64 = output("rad"),
        /// Airspeed command: the path's speed
        vt_cmd: f64 = output("m/s"),
        /// Distance from the aircraft to the nearest point of the path
        path_error: f64 = output("m"),
        /// Distance along the path of the nearest point
        path_s: f64 = output("m"),
        /// Nearest point of the path, north
        path_n: f64 = output("m"),
        /// Nearest point of the path, east
        path_e: f64 = output("m"),
        /// Nearest point of the path, altitude
        path_h: f64 = output("m"),
        /// Look-ahead point, north
        lookahead_n: f64 = output("m"),
        /// Look-ahead point, east
        lookahead_e: f64 = output("m"),
        /// Look-ahead point, altitude
        lookahead_h: f64 = output("m"),
        /// Required acceleration, north
        accel_n: f64 = output("m/s2"),
        /// Required acceleration, east
        accel_e: f64 = output("m/s2"),
        /// Required acceleration, down
        accel_d: f64 = output("m/s2"),
    }
}

model_variables! {
    /// FixedWingGuidance's variables, in value-reference order.
    pub const VARIABLES: Variables {
        path: PathSource,
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "FixedWingGuidance",
    "Fixed-wing flight-path guidance by required acceleration (L1 look-ahead plus path curvature): load factor, bank error and airspeed commands",
    Variables::ALL,
    (0.0, 60.0, 0.01),
);

/// The file in which an SSP's own copy of this FMU carries its path.
pub const SCENARIO_FILE: &str = "scenario.path";

/// The aircraft as the law sees it, from the sensed state; and its airspeed.
fn aircraft(u: &Inputs) -> (Aircraft, f64) {
    let attitude = Euler::new(u.phi, u.theta, u.psi).to_quaternion();
    let body = Vector3::new(
        u.alpha.cos() * u.beta.cos(),
        u.beta.sin(),
        u.alpha.sin() * u.beta.cos(),
    ) * u.vt;
    let aircraft = Aircraft {
        position: Vector3::new(u.pos_n, u.pos_e, -u.h),
        ground_velocity: Vector3::new(u.vel_n, u.vel_e, u.vel_d),
        air_velocity: attitude * body,
        attitude,
    };
    (aircraft, u.vt)
}

/// The guidance's state: the distance along the path reached so far, m (the nearest point
/// is sought from there on).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Progress(pub f64);

/// FixedWingGuidance.fmu's model: the guidance law, fixed with the path and the gains, as the
/// controller FMU runs it.
pub type FixedWingGuidance = ControllerFmu<Progress>;

impl Controller for Progress {
    type Gains = (Path, Gains);
    type Inputs = Inputs;
    type Outputs = Outputs;
    const PORTS: Ports<Inputs, Outputs> = Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

    /// The path from the text, the file, the FMU's scenario file or the paper's path.
    fn gains(values: &Values, resources: &Resources, log: &Log) -> Result<(Path, Gains), String> {
        let p = VARIABLES.path.read(values);
        let source = Source {
            text: ("path", &p.path),
            file: ("path_file", &p.path_file),
            resource: SCENARIO_FILE,
            builtin: ("the paper's path", PAPER_PATH),
        };
        let (path, origin) = source.read(resources, Path::parse)?;
        let (length, speed) = (path.length(), path.speed);
        log.event(&format!(
            "path of {length:.1} m at {speed} m/s from {origin}"
        ));
        Ok((path, VARIABLES.gains.read(values)))
    }

    fn start((path, _): &(Path, Gains), u: &Inputs, _time: f64) -> Progress {
        Progress(path.project(&aircraft(u).0.position, 0.0, f64::INFINITY).s)
    }

    fn step(
        &mut self,
        (path, gains): &(Path, Gains),
        u: &Inputs,
        _time: f64,
        _dt: f64,
    ) -> Result<Outputs, String> {
        let (aircraft, vt) = aircraft(u);
        let c = guide(path, self.0, &aircraft, vt, gains);
        self.0 = self.0.max(c.projection.s);
        let p = c.projection.point;
        Ok(Outputs {
            nz_cmd: c.nz,
            bank_error: c.bank_error,
            vt_cmd: path.speed,
            path_error: (p - aircraft.position).norm(),
            path_s: c.projection.s,
            path_n: p.x,
            path_e: p.y,
            path_h: -p.z,
            lookahead_n: c.lookahead.x,
            lookahead_e: c.lookahead.y,
            lookahead_h: -c.lookahead.z,
            accel_n: c.acceleration.x,
            accel_e: c.acceleration.y,
            accel_d: c.acceleration.z,
        })
    }

    fn check(&self, _: &(Path, Gains)) -> Result<(), String> {
        finite([&self.0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Model;

    #[test]
    fn the_fmus_scenario_file_is_flown_unless_a_text_or_a_file_is_given() {
        let dir = std::env::temp_dir().join(format!(
            "flightfmu-fixedwing-resources-{}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let start = "start 0 0 0 heading 0 gamma 0 speed 100\n";
        std::fs::write(dir.join(SCENARIO_FILE), format!("{start}line 200\n")).unwrap();
        std::fs::write(dir.join("other.path"), format!("{start}line 300\n")).unwrap();
        let length = |resources: &Resources, text: &str, file: &str| {
            let mut values = Values::start(Variables::ALL);
            values.set_string(VARIABLES.path.vr(PathSource::path), text);
            values.set_string(VARIABLES.path.vr(PathSource::path_file), file);
            let mut model = FixedWingGuidance::with_resources(resources);
            model
                .initialize(0.0, &mut values, &Log::silent())
                .map(|()| model.gains().unwrap().0.length())
        };
        let resources = Resources::in_folder(&dir);
        assert_eq!(length(&resources, "", ""), Ok(200.0));
        assert_eq!(length(&resources, "", "other.path"), Ok(300.0));
        let text = format!("{start}line 50");
        assert_eq!(length(&resources, &text, "other.path"), Ok(50.0));
        let paper = Path::parse(PAPER_PATH).unwrap().length();
        assert_eq!(length(&Resources::none(), "", ""), Ok(paper));
        let e = length(&Resources::none(), "", "other.path").unwrap_err();
        assert!(
            e.starts_with("path_file \"other.path\": a relative name is looked up in the FMU's resources folder"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
