//! FixedWingGuidance.fmu: the flight-path controller, the heading and flight-path-angle
//! controller and the acceleration controller of the paper's Fig. 2, as one FMU. In: the
//! aircraft's sensed state; out: load factor, bank error and airspeed commands for an
//! autopilot (FixedWingAutopilot.fmu or another vendor's).

use nalgebra::Vector3;

use super::guidance::{guide, Aircraft};
use super::path::{Path, PAPER_PATH};
use crate::fmi::resources::text_or_file;
use crate::fmi::{Log, Model, ModelInfo, Resources, Values};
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

    /// The guidance law's gains and limits (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gains {
        /// Look-ahead distance along the path, as time at the ground speed
        lookahead_time: f64 = parameter("s", 2.0).range(0.05, 60.0),
        /// Shortest look-ahead distance
        lookahead_min: f64 = parameter("m", 50.0).range(1.0, f64::INFINITY),
        /// K of the required acceleration K V^2/L (2: L1 guidance)
        l1_gain: f64 = parameter("1", 2.0).range(0.0, 20.0),
        /// Along-path acceleration per m/s of airspeed error
        speed_gain: f64 = parameter("1/s", 0.5).range(0.0, 20.0),
        /// Largest load-factor command
        nz_max: f64 = parameter("1", 9.0).range(0.0, 50.0),
        /// Smallest (most negative) load-factor command
        nz_min: f64 = parameter("1", -2.0).range(-50.0, 0.0),
        /// Lift demands below this (in g) are met by pushing (negative g) rather than by rolling over
        push_limit: f64 = parameter("1", 0.5).range(0.0, 50.0),
        /// Lift (in g) below which the bank error fades out to zero
        bank_fade: f64 = parameter("1", 0.5).range(1e-3, 10.0),
        /// Gravity used for the specific force
        gravity: f64 = parameter("m/s2", 9.80665).range(0.0, 100.0),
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

#[derive(Clone, Debug)]
pub struct FixedWingGuidance {
    path: Path,
    gains: Gains,
    /// Distance along the path reached so far: the nearest point is sought from here on.
    progress: f64,
    resources: Resources,
}

/// The file in which an SSP's own copy of this FMU carries its path.
pub const SCENARIO_FILE: &str = "scenario.path";

/// The path and where it came from: the text, the file, the FMU's scenario file or the
/// paper's path (see [`text_or_file`]).
fn load_path(values: &Values, resources: &Resources) -> Result<(Path, String), String> {
    let source = VARIABLES.path.read(values);
    let text = ("path", source.path.as_str());
    let file = ("path_file", source.path_file.as_str());
    match text_or_file(resources, text, file, SCENARIO_FILE)? {
        Some((text, origin)) => Path::parse(&text)
            .map(|p| (p, origin.clone()))
            .map_err(|e| format!("{origin}: {e}")),
        None => Ok((
            Path::parse(PAPER_PATH).expect("the paper's path parses"),
            "the paper's path".into(),
        )),
    }
}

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

impl FixedWingGuidance {
    fn update(&mut self, values: &mut Values) {
        let (aircraft, vt) = aircraft(&VARIABLES.inputs.read(values));
        let c = guide(&self.path, self.progress, &aircraft, vt, &self.gains);
        self.progress = self.progress.max(c.projection.s);
        let p = c.projection.point;
        let outputs = Outputs {
            nz_cmd: c.nz,
            bank_error: c.bank_error,
            vt_cmd: self.path.speed,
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
        };
        VARIABLES.outputs.write(values, &outputs);
    }
}

impl Model for FixedWingGuidance {
    /// The distance along the path reached so far.
    type Saved = f64;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        Self::with_resources(&Resources::none())
    }

    fn with_resources(resources: &Resources) -> Self {
        let values = Values::start(Variables::ALL);
        FixedWingGuidance {
            path: Path::parse(PAPER_PATH).expect("the paper's path parses"),
            gains: VARIABLES.gains.read(&values),
            progress: 0.0,
            resources: resources.clone(),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let (path, origin) = load_path(values, &self.resources)?;
        log.event(&format!(
            "path of {:.1} m at {} m/s from {origin}",
            path.length(),
            path.speed
        ));
        let (aircraft, _) = aircraft(&VARIABLES.inputs.read(values));
        let progress = path.project(&aircraft.position, 0.0, f64::INFINITY).s;
        *self = FixedWingGuidance {
            path,
            gains: VARIABLES.gains.read(values),
            progress,
            resources: self.resources.clone(),
        };
        self.update(values);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, _step: f64, values: &mut Values) -> Result<(), String> {
        self.update(values);
        Ok(())
    }

    fn save(&self) -> f64 {
        self.progress
    }

    fn load(&mut self, progress: f64, values: &Values) -> Result<(), String> {
        if !progress.is_finite() {
            return Err("the saved path progress is not finite".into());
        }
        self.path = load_path(values, &self.resources)?.0;
        self.gains = VARIABLES.gains.read(values);
        self.progress = progress;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
                .map(|()| model.path.length())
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
