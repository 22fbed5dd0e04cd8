//! FixedWingAutopilot.fmu: the attitude and velocity controller of the paper's Fig. 2. In:
//! load factor, bank error and airspeed commands, the sensed rates and air data, the plant's
//! trim; out: throttle, elevator, aileron and rudder commands for the F16.fmu inputs.

use super::autopilot::{step, Commands, Gains, Inputs, State};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::model_variables;

const DEG: f64 = std::f64::consts::PI / 180.0;

model_variables! {
    pub enum V {
        NzKp = Variable::parameter("nz_kp", "rad", 0.1, "Elevator per g of load-factor error").range(0.0, 10.0),
        NzKi = Variable::parameter("nz_ki", "rad/s", 0.1, "Elevator per g·s of integrated load-factor error").range(0.0, 100.0),
        PitchDamping = Variable::parameter("pitch_damping", "s", 0.4, "Elevator per rad/s of pitch rate (pitch damper)").range(0.0, 10.0),
        BankGain = Variable::parameter("bank_gain", "1/s", 3.0, "Roll-rate command per rad of bank error").range(0.0, 100.0),
        RollRateLimit = Variable::parameter("roll_rate_limit", "rad/s", 3.0, "Largest roll-rate command").range(0.0, 20.0),
        RollRateKp = Variable::parameter("roll_rate_kp", "s", 0.3, "Aileron per rad/s of roll-rate error (roll damper)").range(0.0, 10.0),
        BetaKp = Variable::parameter("beta_kp", "1", 1.0, "Rudder per rad of sideslip").range(0.0, 100.0),
        YawDamping = Variable::parameter("yaw_damping", "s", 0.5, "Rudder per rad/s of washed-out yaw rate (yaw damper)").range(0.0, 10.0),
        YawWashout = Variable::parameter("yaw_washout", "s", 1.0, "Time constant of the yaw-rate washout").range(1e-3, 1000.0),
        SpeedKp = Variable::parameter("speed_kp", "s/m", 0.05, "Throttle per m/s of airspeed error").range(0.0, 10.0),
        SpeedKi = Variable::parameter("speed_ki", "1/m", 0.01, "Throttle per m of integrated airspeed error").range(0.0, 10.0),
        ElevatorLimit = Variable::parameter("elevator_limit", "rad", 25.0 * DEG, "Elevator command limit, +-").range(0.0, 1.6),
        AileronLimit = Variable::parameter("aileron_limit", "rad", 21.5 * DEG, "Aileron command limit, +-").range(0.0, 1.6),
        RudderLimit = Variable::parameter("rudder_limit", "rad", 30.0 * DEG, "Rudder command limit, +-").range(0.0, 1.6),
        NzCmd = Variable::input("nz_cmd", "1", 1.0, "Load-factor command"),
        BankError = Variable::input("bank_error", "rad", 0.0, "Roll still to make (+ right wing down)"),
        VtCmd = Variable::input("vt_cmd", "m/s", 0.0, "Airspeed command"),
        Nz = Variable::input("nz", "1", 1.0, "Normal load factor"),
        Vt = Variable::input("vt", "m/s", 0.0, "True airspeed"),
        Beta = Variable::input("beta", "rad", 0.0, "Sideslip angle"),
        P = Variable::input("p", "rad/s", 0.0, "Roll rate"),
        Q = Variable::input("q", "rad/s", 0.0, "Pitch rate"),
        R = Variable::input("r", "rad/s", 0.0, "Yaw rate"),
        TrimThrottle = Variable::input("trim_throttle", "1", 0.0, "Trim throttle (feed-forward; from the plant's trim output)"),
        TrimElevator = Variable::input("trim_elevator", "rad", 0.0, "Trim elevator (feed-forward; from the plant's trim output)"),
        ThrottleCmd = Variable::output("throttle_cmd", "1", "Throttle command, 0..1"),
        ElevatorCmd = Variable::output("elevator_cmd", "rad", "Elevator command (+ nose down)"),
        AileronCmd = Variable::output("aileron_cmd", "rad", "Aileron command (+ roll left)"),
        RudderCmd = Variable::output("rudder_cmd", "rad", "Rudder command (+ yaw left)"),
        RollRateCmd = Variable::output("roll_rate_cmd", "rad/s", "Roll-rate command of the bank loop"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "FixedWingAutopilot",
    "Fixed-wing attitude and velocity autopilot (PID): load factor with pitch damper, bank through a roll-rate loop, sideslip to zero with a washed-out yaw damper, airspeed PI with trim feed-forward",
    V::VARIABLES,
    (0.0, 60.0, 0.01),
);

#[derive(Clone, Debug, Default)]
pub struct FixedWingAutopilot {
    gains: Option<Gains>,
    state: State,
}

fn gains(values: &Values) -> Gains {
    Gains {
        nz_kp: values.real(V::NzKp),
        nz_ki: values.real(V::NzKi),
        pitch_damping: values.real(V::PitchDamping),
        bank_gain: values.real(V::BankGain),
        roll_rate_limit: values.real(V::RollRateLimit),
        roll_rate_kp: values.real(V::RollRateKp),
        beta_kp: values.real(V::BetaKp),
        yaw_damping: values.real(V::YawDamping),
        yaw_washout: values.real(V::YawWashout),
        speed_kp: values.real(V::SpeedKp),
        speed_ki: values.real(V::SpeedKi),
        elevator_limit: values.real(V::ElevatorLimit),
        aileron_limit: values.real(V::AileronLimit),
        rudder_limit: values.real(V::RudderLimit),
    }
}

fn inputs(values: &Values) -> Inputs {
    Inputs {
        nz_cmd: values.real(V::NzCmd),
        bank_error: values.real(V::BankError),
        vt_cmd: values.real(V::VtCmd),
        nz: values.real(V::Nz),
        vt: values.real(V::Vt),
        beta: values.real(V::Beta),
        p: values.real(V::P),
        q: values.real(V::Q),
        r: values.real(V::R),
        trim_throttle: values.real(V::TrimThrottle),
        trim_elevator: values.real(V::TrimElevator),
    }
}

fn write(values: &mut Values, c: &Commands) {
    values.set_real(V::ThrottleCmd, c.throttle);
    values.set_real(V::ElevatorCmd, c.elevator);
    values.set_real(V::AileronCmd, c.aileron);
    values.set_real(V::RudderCmd, c.rudder);
    values.set_real(V::RollRateCmd, c.roll_rate_cmd);
}

impl Model for FixedWingAutopilot {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        FixedWingAutopilot::default()
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        let gains = gains(values);
        let mut state = State { yaw_rate_lowpass: values.real(V::R), ..State::default() };
        // A zero-length step: the commands that go with the inputs, integrators untouched.
        let commands = step(&mut state, &inputs(values), &gains, 0.0);
        *self = FixedWingAutopilot { gains: Some(gains), state };
        write(values, &commands);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        let gains = self.gains.ok_or("the autopilot was not initialized")?;
        let commands = step(&mut self.state, &inputs(values), &gains, dt);
        write(values, &commands);
        Ok(())
    }

    fn save(&self, out: &mut Writer) {
        out.f64s(&[self.state.nz_integral.value, self.state.speed_integral.value, self.state.yaw_rate_lowpass]);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        let n = input.f64s(3)?;
        if n.iter().any(|v| !v.is_finite()) {
            return Err("the saved autopilot state holds a non-finite number".into());
        }
        self.gains = Some(gains(values));
        self.state.nz_integral.value = n[0];
        self.state.speed_integral.value = n[1];
        self.state.yaw_rate_lowpass = n[2];
        Ok(())
    }
}
