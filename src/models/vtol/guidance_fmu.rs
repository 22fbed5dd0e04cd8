//! VtolGuidance.fmu: the flight-path and velocity controller of the paper's Fig. 8. In: the
//! vehicle's sensed position, velocity and heading; out: pitch, roll, yaw and altitude
//! commands for an attitude and altitude controller (VtolAttitude.fmu or another vendor's).

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::guidance::{length, step, Commands, Gains, Inputs, State};
use super::mission::{Mission, PAPER_SCENARIO};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::model_variables;

const DEG: f64 = PI / 180.0;
const INF: f64 = f64::INFINITY;

model_variables! {
    pub enum V {
        MissionText = Variable::string_parameter("mission", PAPER_SCENARIO, "The mission as text (takeoff, goto, hover, yaw, land, attitude and speed items; see the documentation); the paper's attitude scenario by default. Ignored when mission_file is set"),
        MissionFile = Variable::string_parameter("mission_file", "", "A file holding the mission as text (absolute, or relative to the importer's working directory); empty: use mission"),
        Speed = Variable::parameter("speed", "m/s", 2.0, "Horizontal speed of a goto that gives none (and of no speed item before it); also the speed limit of position holds").range(1e-3, INF),
        ClimbRate = Variable::parameter("climb_rate", "m/s", 1.0, "Vertical speed of altitude changes and of a takeoff that gives no rate; a landing's descent down to flare_height").range(1e-3, INF),
        VerticalAccel = Variable::parameter("vertical_accel", "m/s2", 1.0, "Largest rate of change of the altitude profile's climb rate, and its braking").range(1e-3, INF),
        VerticalGain = Variable::parameter("vertical_gain", "1/s", 2.0, "Climb rate of the altitude profile per m still to go, near its end").range(1e-3, 100.0),
        LandRate = Variable::parameter("land_rate", "m/s", 0.3, "Descent rate of a landing below flare_height when land gives no rate").range(1e-3, INF),
        FlareHeight = Variable::parameter("flare_height", "m", 1.0, "Height above the altitude at initialization (the ground, when starting on it) below which a landing descends at its land rate").range(0.0, INF),
        YawRate = Variable::parameter("yaw_rate", "rad/s", 30.0 * DEG, "Rate at which the heading command turns to a new heading").range(1e-6, INF),
        PositionGain = Variable::parameter("position_gain", "1/s", 0.8, "Velocity command per m of position error (along and across the leg)").range(0.0, 100.0),
        MaxAccel = Variable::parameter("max_accel", "m/s2", 1.5, "Largest rate of change of the velocity command, and the braking of the approach to a waypoint").range(1e-3, INF),
        VelocitySmoothing = Variable::parameter("velocity_smoothing", "s", 0.3, "Time constant with which the velocity command follows the position loop (0: at once); keeps position noise out of the acceleration feed-forward").range(0.0, 60.0),
        VelocityGain = Variable::parameter("velocity_gain", "1/s", 2.0, "Horizontal acceleration command per m/s of velocity error").range(0.0, 100.0),
        VelocityIntegralGain = Variable::parameter("velocity_integral_gain", "", 0.5, "Horizontal acceleration per m of integrated velocity error [1/s2] (takes out wind and drag)").range(0.0, 100.0),
        VelocityIntegralLimit = Variable::parameter("velocity_integral_limit", "m/s2", 4.0, "Largest acceleration the velocity integrator may hold").range(0.0, INF),
        DragFeedforward = Variable::parameter("drag_feedforward", "1/s", 0.5, "Horizontal acceleration feed-forward per m/s of velocity command (the momentum drag's m_dot/m, about 0.54 1/s in hover)").range(0.0, 100.0),
        MaxTilt = Variable::parameter("max_tilt", "rad", 30.0 * DEG, "Largest tilt the acceleration command may ask for").range(0.0, 80.0 * DEG),
        ArrivalRadius = Variable::parameter("arrival_radius", "m", 0.3, "A goto is done within this horizontal distance of its waypoint ...").range(0.0, INF),
        ArrivalHeight = Variable::parameter("arrival_height", "m", 0.3, "... within this distance of its altitude (also a takeoff) ...").range(0.0, INF),
        ArrivalSpeed = Variable::parameter("arrival_speed", "m/s", 0.3, "... and below this ground speed").range(0.0, INF),
        YawTolerance = Variable::parameter("yaw_tolerance", "rad", 2.0 * DEG, "A yaw item is done within this heading error").range(0.0, PI),
        LiftoffHeight = Variable::parameter("liftoff_height", "m", 0.1, "A takeoff commands no tilt until this far above where it began (the legs are on the ground)").range(0.0, INF),
        TouchdownMargin = Variable::parameter("touchdown_margin", "m", 0.02, "Touchdown: the altitude stays this far above the descending altitude command ...").range(0.0, INF),
        TouchdownSpeed = Variable::parameter("touchdown_speed", "m/s", 0.1, "... with a vertical speed below this ...").range(0.0, INF),
        TouchdownTime = Variable::parameter("touchdown_time", "s", 0.05, "... for this long; a land followed by more items ends this long after the touchdown").range(0.0, INF),
        LandedDepth = Variable::parameter("landed_depth", "m", 5.0, "Landed, the altitude command is this far below the vehicle, so the altitude controller takes the rotor down").range(0.0, INF),
        Gravity = Variable::parameter("gravity", "m/s2", 9.80665, "Gravity, for the tilt that gives an acceleration").range(1e-3, 100.0),
        PosN = Variable::input("pos_n", "m", 0.0, "Position north"),
        PosE = Variable::input("pos_e", "m", 0.0, "Position east"),
        H = Variable::input("h", "m", 0.0, "Altitude (positive up)"),
        VelN = Variable::input("vel_n", "m/s", 0.0, "Ground velocity north"),
        VelE = Variable::input("vel_e", "m/s", 0.0, "Ground velocity east"),
        VelD = Variable::input("vel_d", "m/s", 0.0, "Ground velocity down"),
        Psi = Variable::input("psi", "rad", 0.0, "Heading"),
        PhiCmd = Variable::output("phi_cmd", "rad", "Roll command (+ right side down: moves right)"),
        ThetaCmd = Variable::output("theta_cmd", "rad", "Pitch command (+ nose up: moves backwards)"),
        PsiCmd = Variable::output("psi_cmd", "rad", "Heading command, in (-pi, pi]"),
        HCmd = Variable::output("h_cmd", "m", "Altitude command (positive up)"),
        ClimbRateCmd = Variable::output("climb_rate_cmd", "m/s", "Climb rate of the altitude command (feed-forward for the altitude controller)"),
        Phase = Variable::output("phase", "1", "Mission item being flown: 1 for the first, ...; the number of items + 1 once the mission is complete (then the position is held)"),
        Landed = Variable::output("landed", "1", "1 after a landing's touchdown, until the next item (connect to the attitude controller's landed: it takes the rotor down); 0 otherwise"),
        TargetN = Variable::output("target_n", "m", "Position being flown to or held, north"),
        TargetE = Variable::output("target_e", "m", "Position being flown to or held, east"),
        TargetH = Variable::output("target_h", "m", "Altitude the altitude command moves to"),
        DistanceToTarget = Variable::output("distance_to_target", "m", "Horizontal distance to the target position"),
        VelNCmd = Variable::output("vel_n_cmd", "m/s", "Ground velocity command, north (0 in attitude items and on the ground)"),
        VelECmd = Variable::output("vel_e_cmd", "m/s", "Ground velocity command, east"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "VtolGuidance",
    "Ducted-fan VTOL flight-path and velocity controller: flies a mission (takeoff, waypoints at a speed, hover, yaw, land, open attitude schedules) known beforehand, commanding pitch, roll, yaw and altitude",
    V::VARIABLES,
    (0.0, 15.0, 0.01),
);

#[derive(Clone, Debug, Default)]
pub struct VtolGuidance {
    mission: Mission,
    gains: Option<Gains>,
    state: State,
}

fn gains(values: &Values) -> Gains {
    let r = |v: V| values.real(v);
    Gains {
        speed: r(V::Speed),
        climb_rate: r(V::ClimbRate),
        vertical_accel: r(V::VerticalAccel),
        vertical_gain: r(V::VerticalGain),
        land_rate: r(V::LandRate),
        flare_height: r(V::FlareHeight),
        yaw_rate: r(V::YawRate),
        position_gain: r(V::PositionGain),
        max_accel: r(V::MaxAccel),
        velocity_smoothing: r(V::VelocitySmoothing),
        velocity_gain: r(V::VelocityGain),
        velocity_integral_gain: r(V::VelocityIntegralGain),
        velocity_integral_limit: r(V::VelocityIntegralLimit),
        drag_feedforward: r(V::DragFeedforward),
        max_tilt: r(V::MaxTilt),
        arrival_radius: r(V::ArrivalRadius),
        arrival_height: r(V::ArrivalHeight),
        arrival_speed: r(V::ArrivalSpeed),
        yaw_tolerance: r(V::YawTolerance),
        liftoff_height: r(V::LiftoffHeight),
        touchdown_margin: r(V::TouchdownMargin),
        touchdown_speed: r(V::TouchdownSpeed),
        touchdown_time: r(V::TouchdownTime),
        landed_depth: r(V::LandedDepth),
        gravity: r(V::Gravity),
    }
}

fn load_mission(values: &Values) -> Result<Mission, String> {
    let file = values.string(V::MissionFile);
    if file.is_empty() {
        Mission::parse(values.string(V::MissionText)).map_err(|e| format!("parameter mission: {e}"))
    } else {
        let text =
            std::fs::read_to_string(file).map_err(|e| format!("mission_file \"{file}\": {e}"))?;
        Mission::parse(&text).map_err(|e| format!("mission_file \"{file}\": {e}"))
    }
}

fn inputs(values: &Values) -> Inputs {
    let r = |v: V| values.real(v);
    Inputs {
        pos_n: r(V::PosN),
        pos_e: r(V::PosE),
        h: r(V::H),
        vel_n: r(V::VelN),
        vel_e: r(V::VelE),
        vel_d: r(V::VelD),
        psi: r(V::Psi),
    }
}

/// The outputs of a guidance state and its commands.
fn outputs(s: &State, u: &Inputs, c: &Commands) -> [(V, f64); 13] {
    [
        (V::PhiCmd, c.phi),
        (V::ThetaCmd, c.theta),
        (V::PsiCmd, c.psi),
        (V::HCmd, c.h),
        (V::ClimbRateCmd, c.climb_rate),
        (V::Phase, (s.item + 1) as f64),
        (V::Landed, if s.landed { 1.0 } else { 0.0 }),
        (V::TargetN, s.target.x),
        (V::TargetE, s.target.y),
        (V::TargetH, s.target_h),
        (
            V::DistanceToTarget,
            length(s.target - Vector2::new(u.pos_n, u.pos_e)),
        ),
        (V::VelNCmd, c.velocity.x),
        (V::VelECmd, c.velocity.y),
    ]
}

impl VtolGuidance {
    /// One update at `time` after `dt`: on `Err` (outputs no longer finite) nothing changes.
    fn update(&mut self, time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        let gains = self.gains.ok_or("the guidance was not initialized")?;
        let u = inputs(values);
        let mut state = self.state;
        let commands = step(&mut state, &self.mission, &u, &gains, time, dt);
        let outputs = outputs(&state, &u, &commands);
        values.set_finite_reals(V::VARIABLES, &outputs)?;
        self.state = state;
        Ok(())
    }
}

impl Model for VtolGuidance {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        VtolGuidance::default()
    }

    fn initialize(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let mission = load_mission(values)?;
        log.event(&format!("mission of {} items", mission.items.len()));
        let state = State::start(&mission, &inputs(values), time);
        let mut started = VtolGuidance {
            mission,
            gains: Some(gains(values)),
            state,
        };
        // A zero-length step: the commands at the start, nothing integrated.
        started.update(time, 0.0, values)?;
        *self = started;
        Ok(())
    }

    fn do_step(&mut self, time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        self.update(time + dt, dt, values)
    }

    fn save(&self, out: &mut Writer) {
        let s = &self.state;
        out.u64(s.item as u64);
        out.bool(s.landed);
        out.bool(s.descending);
        out.f64s(&[
            s.item_start,
            s.target.x,
            s.target.y,
            s.leg_start.x,
            s.leg_start.y,
            s.target_h,
            s.h_cmd,
            s.climb_rate,
            s.target_psi,
            s.psi_cmd,
            s.velocity_integral.x,
            s.velocity_integral.y,
            s.velocity_cmd.x,
            s.velocity_cmd.y,
            s.item_start_h,
            s.home_h,
            s.touchdown_timer,
        ]);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        let mission = load_mission(values)?;
        let item = input.u64()?;
        let landed = input.bool()?;
        let descending = input.bool()?;
        let n = input.f64s(17)?;
        if n.iter().any(|v| !v.is_finite()) {
            return Err("the saved guidance state holds a non-finite number".into());
        }
        if item > mission.items.len() as u64 {
            return Err(format!(
                "the saved mission item {item} is beyond the mission's {} items",
                mission.items.len()
            ));
        }
        if n[8].abs() > PI || n[9].abs() > PI {
            return Err("the saved heading command is not within +-pi".into());
        }
        self.state = State {
            item: item as usize,
            item_start: n[0],
            target: Vector2::new(n[1], n[2]),
            leg_start: Vector2::new(n[3], n[4]),
            target_h: n[5],
            h_cmd: n[6],
            climb_rate: n[7],
            target_psi: n[8],
            psi_cmd: n[9],
            velocity_integral: Vector2::new(n[10], n[11]),
            velocity_cmd: Vector2::new(n[12], n[13]),
            item_start_h: n[14],
            home_h: n[15],
            touchdown_timer: n[16],
            descending,
            landed,
        };
        self.mission = mission;
        self.gains = Some(gains(values));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_mission_is_the_papers_scenario() {
        let mut values = Values::start(V::VARIABLES);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!(values.real(V::Phase), 1.0);
        assert!((values.real(V::ThetaCmd) - 5.0 * DEG).abs() < 1e-12);
        for k in 0..600 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
            let t = (k + 1) as f64 * 0.01;
            let (theta, phi) = (values.real(V::ThetaCmd), values.real(V::PhiCmd));
            if t < 4.995 {
                assert!((theta - 5.0 * DEG).abs() < 1e-12 && phi == 0.0, "t {t}");
            } else if t > 5.005 && t < 8.995 {
                assert!(theta == 0.0 && (phi - 5.0 * DEG).abs() < 1e-12, "t {t}");
            } else if t > 9.005 {
                assert!(theta == 0.0 && phi == 0.0, "t {t}");
            }
            assert_eq!(values.real(V::HCmd), 0.0);
            assert_eq!(values.real(V::PsiCmd), 0.0);
        }
    }

    #[test]
    fn a_malformed_mission_is_an_initialization_error_naming_the_line() {
        let mut values = Values::start(V::VARIABLES);
        values.set_string(V::MissionText, "takeoff 10\ngoto 1 2\n");
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(
            e.contains("line 2") && e.contains("altitude is missing"),
            "{e}"
        );
        let mut values = Values::start(V::VARIABLES);
        values.set_string(V::MissionFile, "/nonexistent/mission.txt");
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("mission_file"), "{e}");
    }

    #[test]
    fn inputs_beyond_any_flight_are_an_error_that_changes_nothing() {
        let mut values = Values::start(V::VARIABLES);
        values.set_string(V::MissionText, "goto 10 0 5");
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(V::PosN, 1e308);
        values.set_real(V::PosE, -1e308);
        values.set_real(V::VelN, 1e308);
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
        let mut values = Values::start(V::VARIABLES);
        values.set_string(V::MissionText, "takeoff 5\ngoto 10 0 5\nhover 2\nland");
        values.set_real(V::H, 0.25);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(V::H, 5.0);
        for k in 0..800 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
        }
        assert_eq!(values.real(V::Phase), 2.0);
        let mut w = Writer::default();
        model.save(&mut w);
        let bytes = w.into_bytes();
        let mut other = VtolGuidance::new();
        other.load(&mut Reader::new(&bytes), &values).unwrap();
        assert_eq!(other.state, model.state);
        assert!(other.load(&mut Reader::new(&bytes[..20]), &values).is_err());
        let mut w = Writer::default();
        w.u64(9);
        w.bool(false);
        w.bool(false);
        w.f64s(&[0.0; 17]);
        let e = other
            .load(&mut Reader::new(&w.into_bytes()), &values)
            .unwrap_err();
        assert!(e.contains("beyond"), "{e}");
    }
}
