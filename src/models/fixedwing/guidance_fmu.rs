//! FixedWingGuidance.fmu: the flight-path controller, the heading and flight-path-angle
//! controller and the acceleration controller of the paper's Fig. 2, as one FMU. In: the
//! aircraft's sensed state; out: load factor, bank error and airspeed commands for an
//! autopilot (FixedWingAutopilot.fmu or another vendor's).

use nalgebra::Vector3;

use super::guidance::{guide, Aircraft, Gains};
use super::path::{Path, PAPER_PATH};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::math::attitude::Euler;
use crate::model_variables;

model_variables! {
    pub enum V {
        Path = Variable::string_parameter("path", PAPER_PATH, "The desired path as text (start, line and arc items; see the documentation); the paper's path by default. Ignored when path_file is set"),
        PathFile = Variable::string_parameter("path_file", "", "A file holding the path as text (absolute, or relative to the importer's working directory); empty: use path"),
        LookaheadTime = Variable::parameter("lookahead_time", "s", 2.0, "Look-ahead distance along the path, as time at the ground speed").range(0.05, 60.0),
        LookaheadMin = Variable::parameter("lookahead_min", "m", 50.0, "Shortest look-ahead distance").range(1.0, f64::INFINITY),
        L1Gain = Variable::parameter("l1_gain", "1", 2.0, "K of the required acceleration K V^2/L (2: L1 guidance)").range(0.0, 20.0),
        SpeedGain = Variable::parameter("speed_gain", "1/s", 0.5, "Along-path acceleration per m/s of airspeed error").range(0.0, 20.0),
        NzMax = Variable::parameter("nz_max", "1", 9.0, "Largest load-factor command").range(0.0, 50.0),
        NzMin = Variable::parameter("nz_min", "1", -2.0, "Smallest (most negative) load-factor command").range(-50.0, 0.0),
        PushLimit = Variable::parameter("push_limit", "1", 0.5, "Lift demands below this (in g) are met by pushing (negative g) rather than by rolling over").range(0.0, 50.0),
        BankFade = Variable::parameter("bank_fade", "1", 0.5, "Lift (in g) below which the bank error fades out to zero").range(1e-3, 10.0),
        Gravity = Variable::parameter("gravity", "m/s2", 9.80665, "Gravity used for the specific force").range(0.0, 100.0),
        PosN = Variable::input("pos_n", "m", 0.0, "Position north"),
        PosE = Variable::input("pos_e", "m", 0.0, "Position east"),
        H = Variable::input("h", "m", 0.0, "Altitude (positive up)"),
        VelN = Variable::input("vel_n", "m/s", 0.0, "Ground velocity north"),
        VelE = Variable::input("vel_e", "m/s", 0.0, "Ground velocity east"),
        VelD = Variable::input("vel_d", "m/s", 0.0, "Ground velocity down"),
        Vt = Variable::input("vt", "m/s", 0.0, "True airspeed"),
        Alpha = Variable::input("alpha", "rad", 0.0, "Angle of attack"),
        Beta = Variable::input("beta", "rad", 0.0, "Sideslip angle"),
        Phi = Variable::input("phi", "rad", 0.0, "Roll angle"),
        Theta = Variable::input("theta", "rad", 0.0, "Pitch angle"),
        Psi = Variable::input("psi", "rad", 0.0, "Heading"),
        NzCmd = Variable::output("nz_cmd", "1", "Load factor the wings must make"),
        BankError = Variable::output("bank_error", "rad", "Roll from the present attitude that points the lift where the required specific force is (+ right wing down)"),
        VtCmd = Variable::output("vt_cmd", "m/s", "Airspeed command: the path's speed"),
        PathError = Variable::output("path_error", "m", "Distance from the aircraft to the nearest point of the path"),
        PathS = Variable::output("path_s", "m", "Distance along the path of the nearest point"),
        PathN = Variable::output("path_n", "m", "Nearest point of the path, north"),
        PathE = Variable::output("path_e", "m", "Nearest point of the path, east"),
        PathH = Variable::output("path_h", "m", "Nearest point of the path, altitude"),
        LookaheadN = Variable::output("lookahead_n", "m", "Look-ahead point, north"),
        LookaheadE = Variable::output("lookahead_e", "m", "Look-ahead point, east"),
        LookaheadH = Variable::output("lookahead_h", "m", "Look-ahead point, altitude"),
        AccelN = Variable::output("accel_n", "m/s2", "Required acceleration, north"),
        AccelE = Variable::output("accel_e", "m/s2", "Required acceleration, east"),
        AccelD = Variable::output("accel_d", "m/s2", "Required acceleration, down"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "FixedWingGuidance",
    "Fixed-wing flight-path guidance by required acceleration (L1 look-ahead plus path curvature): load factor, bank error and airspeed commands",
    V::VARIABLES,
    (0.0, 60.0, 0.01),
);

#[derive(Clone, Debug)]
pub struct FixedWingGuidance {
    path: Path,
    gains: Gains,
    /// Distance along the path reached so far: the nearest point is sought from here on.
    progress: f64,
}

fn gains(values: &Values) -> Gains {
    Gains {
        lookahead_time: values.real(V::LookaheadTime),
        lookahead_min: values.real(V::LookaheadMin),
        l1_gain: values.real(V::L1Gain),
        speed_gain: values.real(V::SpeedGain),
        nz_max: values.real(V::NzMax),
        nz_min: values.real(V::NzMin),
        push_limit: values.real(V::PushLimit),
        bank_fade: values.real(V::BankFade),
        g: values.real(V::Gravity),
    }
}

fn load_path(values: &Values) -> Result<Path, String> {
    let file = values.string(V::PathFile);
    if file.is_empty() {
        Path::parse(values.string(V::Path)).map_err(|e| format!("parameter path: {e}"))
    } else {
        let text = std::fs::read_to_string(file).map_err(|e| format!("path_file \"{file}\": {e}"))?;
        Path::parse(&text).map_err(|e| format!("path_file \"{file}\": {e}"))
    }
}

fn aircraft(values: &Values) -> (Aircraft, f64) {
    let attitude = Euler::new(values.real(V::Phi), values.real(V::Theta), values.real(V::Psi)).to_quaternion();
    let (vt, alpha, beta) = (values.real(V::Vt), values.real(V::Alpha), values.real(V::Beta));
    let body = Vector3::new(alpha.cos() * beta.cos(), beta.sin(), alpha.sin() * beta.cos()) * vt;
    let aircraft = Aircraft {
        position: Vector3::new(values.real(V::PosN), values.real(V::PosE), -values.real(V::H)),
        ground_velocity: Vector3::new(values.real(V::VelN), values.real(V::VelE), values.real(V::VelD)),
        air_velocity: attitude * body,
        attitude,
    };
    (aircraft, vt)
}

impl FixedWingGuidance {
    fn update(&mut self, values: &mut Values) {
        let (aircraft, vt) = aircraft(values);
        let c = guide(&self.path, self.progress, &aircraft, vt, &self.gains);
        self.progress = self.progress.max(c.projection.s);
        let p = c.projection.point;
        let outputs = [
            (V::NzCmd, c.nz),
            (V::BankError, c.bank_error),
            (V::VtCmd, self.path.speed),
            (V::PathError, (p - aircraft.position).norm()),
            (V::PathS, c.projection.s),
            (V::PathN, p.x),
            (V::PathE, p.y),
            (V::PathH, -p.z),
            (V::LookaheadN, c.lookahead.x),
            (V::LookaheadE, c.lookahead.y),
            (V::LookaheadH, -c.lookahead.z),
            (V::AccelN, c.acceleration.x),
            (V::AccelE, c.acceleration.y),
            (V::AccelD, c.acceleration.z),
        ];
        for (vr, value) in outputs {
            values.set_real(vr, value);
        }
    }
}

impl Model for FixedWingGuidance {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(V::VARIABLES);
        FixedWingGuidance { path: load_path(&values).expect("the paper's path parses"), gains: gains(&values), progress: 0.0 }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let path = load_path(values)?;
        log.event(&format!("path of {:.1} m at {} m/s", path.length(), path.speed));
        let (aircraft, _) = aircraft(values);
        let progress = path.project(&aircraft.position, 0.0, f64::INFINITY).s;
        *self = FixedWingGuidance { path, gains: gains(values), progress };
        self.update(values);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, _step: f64, values: &mut Values) -> Result<(), String> {
        self.update(values);
        Ok(())
    }

    fn save(&self, out: &mut Writer) {
        out.f64(self.progress);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        self.path = load_path(values)?;
        self.gains = gains(values);
        self.progress = input.f64()?;
        if !self.progress.is_finite() {
            return Err("the saved path progress is not finite".into());
        }
        Ok(())
    }
}
