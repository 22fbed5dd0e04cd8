//! VtolAttitude.fmu: the attitude and altitude controller of the paper's Fig. 8. In: pitch,
//! roll, yaw and altitude commands (from VtolGuidance.fmu or another vendor's), the sensed
//! attitude, rates, altitude and vertical speed, the plant's hover rotor speed; out: the four
//! vane commands and the rotor speed command for the DuctedFan.fmu inputs.

use std::f64::consts::{FRAC_PI_2, PI};

use super::attitude::{step, AxisGains, Commands, Gains, Inputs, State};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::model_variables;

const DEG: f64 = PI / 180.0;
const INF: f64 = f64::INFINITY;

model_variables! {
    pub enum V {
        RollGain = Variable::parameter("roll_gain", "1/s", 6.0, "Roll-rate command (Euler rate) per rad of roll error").range(0.0, 1000.0),
        PitchGain = Variable::parameter("pitch_gain", "1/s", 6.0, "Pitch-rate command (Euler rate) per rad of pitch error").range(0.0, 1000.0),
        YawGain = Variable::parameter("yaw_gain", "1/s", 4.0, "Yaw-rate command (Euler rate) per rad of heading error").range(0.0, 1000.0),
        TiltRateLimit = Variable::parameter("tilt_rate_limit", "rad/s", 3.0, "Largest roll- and pitch-rate command").range(0.0, 100.0),
        YawRateLimit = Variable::parameter("yaw_rate_limit", "rad/s", 1.5, "Largest yaw-rate command").range(0.0, 100.0),
        RollRateGain = Variable::parameter("roll_rate_gain", "s", 0.4, "Aileron-equivalent per rad/s of roll-rate error (roll damper)").range(0.0, 100.0),
        PitchRateGain = Variable::parameter("pitch_rate_gain", "s", 0.4, "Elevator-equivalent per rad/s of pitch-rate error (pitch damper)").range(0.0, 100.0),
        YawRateGain = Variable::parameter("yaw_rate_gain", "s", 0.2, "Rudder-equivalent per rad/s of yaw-rate error (yaw damper)").range(0.0, 100.0),
        RollIntegralGain = Variable::parameter("roll_integral_gain", "1/s", 1.0, "Aileron-equivalent per rad s of integrated roll error").range(0.0, 1000.0),
        PitchIntegralGain = Variable::parameter("pitch_integral_gain", "1/s", 1.0, "Elevator-equivalent per rad s of integrated pitch error").range(0.0, 1000.0),
        YawIntegralGain = Variable::parameter("yaw_integral_gain", "1/s", 0.5, "Rudder-equivalent per rad s of integrated heading error").range(0.0, 1000.0),
        AttitudeIntegralLimit = Variable::parameter("attitude_integral_limit", "rad", 20.0 * DEG, "Largest deflection each attitude integrator may hold").range(0.0, FRAC_PI_2),
        MomentumDragCompensation = Variable::parameter("momentum_drag_compensation", "", 0.065, "Elevator-equivalent per m/s of body-x airspeed, minus aileron-equivalent per m/s of body-y airspeed, cancelling the inlet momentum drag's moment [rad s/m]; 0.065 for the default DuctedFan in hover, 0: off").range(0.0, 10.0),
        GyroDecoupling = Variable::parameter("gyro_decoupling", "s", 0.089, "Elevator-equivalent per rad/s of roll rate, minus aileron-equivalent per rad/s of pitch rate, cancelling the rotor's gyroscopic couple (I_th omega_th over the vane pair's moment per rad); 0.089 for the default DuctedFan in hover, 0: off").range(0.0, 10.0),
        SpinUpCompensation = Variable::parameter("spin_up_compensation", "", 8.9e-5, "Minus rudder-equivalent per rad/s2 of rotor acceleration, cancelling the spin-up's reaction torque (I_th over the four vanes' yaw moment per rad) [s2]; 8.9e-5 for the default DuctedFan in hover, 0: off").range(0.0, 1.0),
        MotorTimeConstant = Variable::parameter("motor_time_constant", "s", 0.035, "Time constant of the first-order motor model that estimates the rotor acceleration (the plant's motor_time_constant)").range(1e-4, 10.0),
        AltitudeGain = Variable::parameter("altitude_gain", "1/s", 1.5, "Climb-rate command per m of altitude error").range(0.0, 1000.0),
        ClimbRateMax = Variable::parameter("climb_rate_max", "m/s", 3.0, "Largest climb-rate command").range(0.0, INF),
        DescentRateMax = Variable::parameter("descent_rate_max", "m/s", 2.0, "Largest descent-rate command (positive)").range(0.0, INF),
        ClimbRateGain = Variable::parameter("climb_rate_gain", "1/s", 3.0, "Vertical acceleration command per m/s of climb-rate error").range(0.0, 1000.0),
        AltitudeIntegralGain = Variable::parameter("altitude_integral_gain", "", 0.5, "Vertical acceleration per m s of integrated altitude error [1/s3]").range(0.0, 1000.0),
        AltitudeIntegralLimit = Variable::parameter("altitude_integral_limit", "m/s2", 3.0, "Largest vertical acceleration the altitude integrator may hold").range(0.0, INF),
        VerticalAccelLimit = Variable::parameter("vertical_accel_limit", "m/s2", 10.0, "Largest vertical acceleration command, +- (at -g and below the rotor command is zero)").range(0.0, 1000.0),
        VaneLimit = Variable::parameter("vane_limit", "rad", 25.0 * DEG, "Control-vane command limit, +-: the mixing keeps every vane within it, pitch and roll first").range(0.0, FRAC_PI_2),
        RotorSpeedMin = Variable::parameter("rotor_speed_min", "rad/s", 0.0, "Smallest rotor speed command").range(0.0, INF),
        RotorSpeedMax = Variable::parameter("rotor_speed_max", "rad/s", 1400.0, "Largest rotor speed command (the plant's rotor_speed_max)").range(0.0, INF),
        RotorAccelerationLimit = Variable::parameter("rotor_acceleration_limit", "", 2000.0, "Largest rate of change of the rotor speed command [rad/s2]: the spin-up's reaction torque yaws the body").range(1e-6, INF),
        ThrustTiltLimit = Variable::parameter("thrust_tilt_limit", "rad", 45.0 * DEG, "Tilt up to which the rotor speed is raised by 1/sqrt(cos phi cos theta) to hold altitude").range(0.0, 85.0 * DEG),
        Gravity = Variable::parameter("gravity", "m/s2", 9.80665, "Gravity, for the thrust feed-forward").range(1e-3, 100.0),
        PhiCmd = Variable::input("phi_cmd", "rad", 0.0, "Roll command (+ right side down)"),
        ThetaCmd = Variable::input("theta_cmd", "rad", 0.0, "Pitch command (+ nose up; a ducted fan pitched nose up moves backwards)"),
        PsiCmd = Variable::input("psi_cmd", "rad", 0.0, "Heading command (the error is taken the short way round)"),
        HCmd = Variable::input("h_cmd", "m", 0.0, "Altitude command (positive up)"),
        ClimbRateCmd = Variable::input("climb_rate_cmd", "m/s", 0.0, "Climb rate of the altitude command (feed-forward; 0 if not connected)"),
        Phi = Variable::input("phi", "rad", 0.0, "Roll angle"),
        Theta = Variable::input("theta", "rad", 0.0, "Pitch angle"),
        Psi = Variable::input("psi", "rad", 0.0, "Heading"),
        P = Variable::input("p", "rad/s", 0.0, "Roll rate, body x"),
        Q = Variable::input("q", "rad/s", 0.0, "Pitch rate, body y"),
        R = Variable::input("r", "rad/s", 0.0, "Yaw rate, body z"),
        H = Variable::input("h", "m", 0.0, "Altitude (positive up)"),
        VelD = Variable::input("vel_d", "m/s", 0.0, "Ground velocity down"),
        Vt = Variable::input("vt", "m/s", 0.0, "Airspeed (for the momentum-drag feed-forward; 0 if not connected: none)"),
        Alpha = Variable::input("alpha", "rad", 0.0, "Angle of attack atan2(w, u)"),
        Beta = Variable::input("beta", "rad", 0.0, "Sideslip angle"),
        TrimRotorSpeed = Variable::input("trim_rotor_speed", "rad/s", 1032.0, "Rotor speed that hovers (feed-forward; connect the plant's trim_rotor_speed); must be positive"),
        Landed = Variable::input("landed", "1", 0.0, "On the ground after a landing (connect the guidance's landed): at 0.5 or more the rotor command goes down to rotor_speed_min at the rate limit and the integrators are cleared"),
        RotorSpeed = Variable::input("rotor_speed", "rad/s", 0.0, "Rotor speed at the start (connect the plant's rotor_speed): the rotor command's rate limit starts from it"),
        Vane1Cmd = Variable::output("vane1_cmd", "rad", "Command of control vane 1: rudder - elevator"),
        Vane2Cmd = Variable::output("vane2_cmd", "rad", "Command of control vane 2: rudder - aileron"),
        Vane3Cmd = Variable::output("vane3_cmd", "rad", "Command of control vane 3: rudder + elevator"),
        Vane4Cmd = Variable::output("vane4_cmd", "rad", "Command of control vane 4: rudder + aileron"),
        RotorSpeedCmd = Variable::output("rotor_speed_cmd", "rad/s", "Rotor speed command"),
        ElevatorCmd = Variable::output("elevator_cmd", "rad", "Elevator-equivalent command delta_e as mixed (+ nose down)"),
        AileronCmd = Variable::output("aileron_cmd", "rad", "Aileron-equivalent command delta_a as mixed (+ roll left)"),
        RudderCmd = Variable::output("rudder_cmd", "rad", "Rudder-equivalent command delta_r as mixed (+ yaw left)"),
        RollRateCmd = Variable::output("roll_rate_cmd", "rad/s", "Body roll-rate command P of the angle loops"),
        PitchRateCmd = Variable::output("pitch_rate_cmd", "rad/s", "Body pitch-rate command Q of the angle loops"),
        YawRateCmd = Variable::output("yaw_rate_cmd", "rad/s", "Body yaw-rate command R of the angle loops"),
        VerticalAccelCmd = Variable::output("vertical_accel_cmd", "m/s2", "Vertical acceleration command (up) of the altitude loop"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "VtolAttitude",
    "Ducted-fan VTOL attitude and altitude controller (PID): angle errors through body-rate loops to elevator, aileron and rudder equivalents, mixed into four vane commands (eqs. 23-24, pitch and roll first); altitude through climb rate to the rotor speed around hover",
    V::VARIABLES,
    (0.0, 15.0, 0.01),
);

#[derive(Clone, Debug, Default)]
pub struct VtolAttitude {
    gains: Option<Gains>,
    state: State,
}

fn gains(values: &Values) -> Gains {
    let r = |v: V| values.real(v);
    let axis = |angle, rate_limit, rate, integral| AxisGains {
        angle_gain: r(angle),
        rate_limit: r(rate_limit),
        rate_gain: r(rate),
        integral_gain: r(integral),
    };
    Gains {
        roll: axis(
            V::RollGain,
            V::TiltRateLimit,
            V::RollRateGain,
            V::RollIntegralGain,
        ),
        pitch: axis(
            V::PitchGain,
            V::TiltRateLimit,
            V::PitchRateGain,
            V::PitchIntegralGain,
        ),
        yaw: axis(
            V::YawGain,
            V::YawRateLimit,
            V::YawRateGain,
            V::YawIntegralGain,
        ),
        attitude_integral_limit: r(V::AttitudeIntegralLimit),
        momentum_drag_compensation: r(V::MomentumDragCompensation),
        gyro_decoupling: r(V::GyroDecoupling),
        spin_up_compensation: r(V::SpinUpCompensation),
        motor_time_constant: r(V::MotorTimeConstant),
        altitude_gain: r(V::AltitudeGain),
        climb_rate_max: r(V::ClimbRateMax),
        descent_rate_max: r(V::DescentRateMax),
        climb_rate_gain: r(V::ClimbRateGain),
        altitude_integral_gain: r(V::AltitudeIntegralGain),
        altitude_integral_limit: r(V::AltitudeIntegralLimit),
        vertical_accel_limit: r(V::VerticalAccelLimit),
        vane_limit: r(V::VaneLimit),
        rotor_speed_min: r(V::RotorSpeedMin),
        rotor_speed_max: r(V::RotorSpeedMax),
        rotor_acceleration_limit: r(V::RotorAccelerationLimit),
        thrust_tilt_limit: r(V::ThrustTiltLimit),
        gravity: r(V::Gravity),
    }
}

fn inputs(values: &Values) -> Result<Inputs, String> {
    let r = |v: V| values.real(v);
    let trim_rotor_speed = r(V::TrimRotorSpeed);
    if trim_rotor_speed <= 0.0 {
        return Err(format!(
            "trim_rotor_speed = {trim_rotor_speed} rad/s: the hover rotor speed must be positive (connect the plant's trim_rotor_speed, or set it)"
        ));
    }
    // body-axis airspeed from the air data, as the plant and Sensors.fmu give it
    let (vt, alpha, beta) = (r(V::Vt), r(V::Alpha), r(V::Beta));
    Ok(Inputs {
        u: vt * alpha.cos() * beta.cos(),
        v: vt * beta.sin(),
        phi_cmd: r(V::PhiCmd),
        theta_cmd: r(V::ThetaCmd),
        psi_cmd: r(V::PsiCmd),
        h_cmd: r(V::HCmd),
        climb_rate_cmd: r(V::ClimbRateCmd),
        phi: r(V::Phi),
        theta: r(V::Theta),
        psi: r(V::Psi),
        p: r(V::P),
        q: r(V::Q),
        r: r(V::R),
        h: r(V::H),
        vel_d: r(V::VelD),
        trim_rotor_speed,
        landed: r(V::Landed) >= 0.5,
    })
}

fn outputs(c: &Commands) -> [(V, f64); 12] {
    [
        (V::Vane1Cmd, c.vanes[0]),
        (V::Vane2Cmd, c.vanes[1]),
        (V::Vane3Cmd, c.vanes[2]),
        (V::Vane4Cmd, c.vanes[3]),
        (V::RotorSpeedCmd, c.rotor_speed),
        (V::ElevatorCmd, c.elevator),
        (V::AileronCmd, c.aileron),
        (V::RudderCmd, c.rudder),
        (V::RollRateCmd, c.rate_cmd[0]),
        (V::PitchRateCmd, c.rate_cmd[1]),
        (V::YawRateCmd, c.rate_cmd[2]),
        (V::VerticalAccelCmd, c.vertical_accel),
    ]
}

impl VtolAttitude {
    /// One update over `dt`: on `Err` (outputs no longer finite) nothing changes.
    fn update(&mut self, dt: f64, values: &mut Values) -> Result<(), String> {
        let gains = self
            .gains
            .ok_or("the attitude controller was not initialized")?;
        let u = inputs(values)?;
        let mut state = self.state;
        let outputs = outputs(&step(&mut state, &u, &gains, dt));
        values.set_finite_reals(V::VARIABLES, &outputs)?;
        self.state = state;
        Ok(())
    }
}

impl Model for VtolAttitude {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        VtolAttitude::default()
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        let gains = gains(values);
        if gains.rotor_speed_min > gains.rotor_speed_max {
            return Err(format!(
                "rotor_speed_min = {} rad/s is above rotor_speed_max = {} rad/s",
                gains.rotor_speed_min, gains.rotor_speed_max
            ));
        }
        let rotor_speed = values
            .real(V::RotorSpeed)
            .clamp(gains.rotor_speed_min, gains.rotor_speed_max);
        let state = State {
            rotor_speed_cmd: rotor_speed,
            rotor_speed_estimate: rotor_speed,
            ..State::default()
        };
        let mut started = VtolAttitude {
            gains: Some(gains),
            state,
        };
        // A zero-length step: the commands that go with the inputs, integrators untouched.
        started.update(0.0, values)?;
        *self = started;
        Ok(())
    }

    fn do_step(&mut self, _time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        self.update(dt, values)
    }

    fn save(&self, out: &mut Writer) {
        let s = &self.state;
        out.f64s(&[
            s.roll_integral.value,
            s.pitch_integral.value,
            s.yaw_integral.value,
            s.altitude_integral.value,
            s.rotor_speed_cmd,
            s.rotor_speed_estimate,
        ]);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        let n = input.f64s(6)?;
        if n.iter().any(|v| !v.is_finite()) {
            return Err("the saved attitude controller state holds a non-finite number".into());
        }
        self.gains = Some(gains(values));
        let s = &mut self.state;
        s.roll_integral.value = n[0];
        s.pitch_integral.value = n[1];
        s.yaw_integral.value = n[2];
        s.altitude_integral.value = n[3];
        s.rotor_speed_cmd = n[4];
        s.rotor_speed_estimate = n[5];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initialized_in_hover_it_commands_the_hover_and_steps() {
        let mut values = Values::start(V::VARIABLES);
        values.set_real(V::RotorSpeed, 1032.0);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!(values.real(V::RotorSpeedCmd), 1032.0);
        values.set_real(V::ThetaCmd, 0.1);
        model.do_step(0.0, 0.01, &mut values).unwrap();
        assert!(values.real(V::ElevatorCmd) < 0.0);
        assert_eq!(values.real(V::Vane1Cmd), -values.real(V::ElevatorCmd));
    }

    #[test]
    fn a_hover_speed_that_is_not_positive_is_an_error() {
        let mut values = Values::start(V::VARIABLES);
        values.set_real(V::TrimRotorSpeed, 0.0);
        let e = VtolAttitude::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("trim_rotor_speed"), "{e}");
        let mut values = Values::start(V::VARIABLES);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(V::TrimRotorSpeed, -1.0);
        let before = model.state;
        assert!(model.do_step(0.0, 0.01, &mut values).is_err());
        assert_eq!(model.state, before);
    }

    #[test]
    fn inputs_beyond_any_flight_give_limited_commands_not_a_panic() {
        let mut values = Values::start(V::VARIABLES);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        for (v, x) in [
            (V::ThetaCmd, 1e308),
            (V::P, -1e308),
            (V::H, -1e308),
            (V::VelD, 1e308),
            (V::Vt, 1e308),
            (V::Psi, 1e300),
        ] {
            values.set_real(v, x);
        }
        model.do_step(0.0, 0.01, &mut values).unwrap();
        let limit = 25.0 * DEG + 1e-12;
        for v in [V::Vane1Cmd, V::Vane2Cmd, V::Vane3Cmd, V::Vane4Cmd] {
            assert!(values.real(v).abs() <= limit);
        }
        assert!(values.real(V::RotorSpeedCmd) <= 1400.0);
    }

    #[test]
    fn saved_state_round_trips_and_garbage_is_refused() {
        let mut values = Values::start(V::VARIABLES);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(V::ThetaCmd, 0.01);
        values.set_real(V::HCmd, 0.5);
        for k in 0..50 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
        }
        let mut w = Writer::default();
        model.save(&mut w);
        let bytes = w.into_bytes();
        let mut other = VtolAttitude::new();
        other.load(&mut Reader::new(&bytes), &values).unwrap();
        assert_eq!(other.state, model.state);
        assert!(other.load(&mut Reader::new(&bytes[..10]), &values).is_err());
        let mut w = Writer::default();
        w.f64s(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]);
        assert!(other
            .load(&mut Reader::new(&w.into_bytes()), &values)
            .is_err());
    }
}
