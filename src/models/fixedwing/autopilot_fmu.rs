//! FixedWingAutopilot.fmu: the attitude and velocity controller of the paper's Fig. 2. In:
//! load factor, bank error and airspeed commands, the sensed rates and air data, the plant's
//! trim; out: throttle, elevator, aileron and rudder commands for the F16.fmu inputs.

use super::autopilot::{step, Commands, State};
use serde::{Deserialize, Serialize};

use crate::fmi::{Log, Model, ModelInfo, Values};
use crate::{model_variables, variables};

const DEG: f64 = std::f64::consts::PI / 180.0;

variables! {
    /// The control law's gains and limits (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gains {
        /// Elevator per g of load-factor error
        nz_kp: f64 = parameter("rad", 0.1).range(0.0, 10.0),
        /// Elevator per g·s of integrated load-factor error
        nz_ki: f64 = parameter("rad/s", 0.1).range(0.0, 100.0),
        /// Elevator per rad/s of pitch rate (pitch damper)
        pitch_damping: f64 = parameter("s", 0.4).range(0.0, 10.0),
        /// Roll-rate command per rad of bank error
        bank_gain: f64 = parameter("1/s", 3.0).range(0.0, 100.0),
        /// Largest roll-rate command
        roll_rate_limit: f64 = parameter("rad/s", 3.0).range(0.0, 20.0),
        /// Aileron per rad/s of roll-rate error (roll damper)
        roll_rate_kp: f64 = parameter("s", 0.3).range(0.0, 10.0),
        /// Rudder per rad of sideslip
        beta_kp: f64 = parameter("1", 1.0).range(0.0, 100.0),
        /// Rudder per rad/s of washed-out yaw rate (yaw damper)
        yaw_damping: f64 = parameter("s", 0.5).range(0.0, 10.0),
        /// Time constant of the yaw-rate washout
        yaw_washout: f64 = parameter("s", 1.0).range(1e-3, 1000.0),
        /// Throttle per m/s of airspeed error
        speed_kp: f64 = parameter("s/m", 0.05).range(0.0, 10.0),
        /// Throttle per m of integrated airspeed error
        speed_ki: f64 = parameter("1/m", 0.01).range(0.0, 10.0),
        /// Elevator command limit, +-
        elevator_limit: f64 = parameter("rad", 25.0 * DEG).range(0.0, 1.6),
        /// Aileron command limit, +-
        aileron_limit: f64 = parameter("rad", 21.5 * DEG).range(0.0, 1.6),
        /// Rudder command limit, +-
        rudder_limit: f64 = parameter("rad", 30.0 * DEG).range(0.0, 1.6),
    }

    /// What the autopilot is told and measures.
    #[derive(Clone, Copy, Debug, Default)]
    pub struct Inputs {
        /// Load-factor command
        nz_cmd: f64 = input("1", 1.0),
        /// Roll still to make (+ right wing down)
        bank_error: f64 = input("rad", 0.0),
        /// Airspeed command
        vt_cmd: f64 = input("m/s", 0.0),
        /// Normal load factor
        nz: f64 = input("1", 1.0),
        /// True airspeed
        vt: f64 = input("m/s", 0.0),
        /// Sideslip angle
        beta: f64 = input("rad", 0.0),
        /// Roll rate
        p: f64 = input("rad/s", 0.0),
        /// Pitch rate
        q: f64 = input("rad/s", 0.0),
        /// Yaw rate
        r: f64 = input("rad/s", 0.0),
        /// Trim throttle (feed-forward; from the plant's trim output)
        trim_throttle: f64 = input("1", 0.0),
        /// Trim elevator (feed-forward; from the plant's trim output)
        trim_elevator: f64 = input("rad", 0.0),
    }

    /// The commands for the plant.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Throttle command, 0..1
        throttle_cmd: f64 = output("1"),
        /// Elevator command (+ nose down)
        elevator_cmd: f64 = output("rad"),
        /// Aileron command (+ roll left)
        aileron_cmd: f64 = output("rad"),
        /// Rudder command (+ yaw left)
        rudder_cmd: f64 = output("rad"),
        /// Roll-rate command of the bank loop
        roll_rate_cmd: f64 = output("rad/s"),
    }
}

model_variables! {
    /// FixedWingAutopilot's variables, in value-reference order.
    pub const VARIABLES: Variables {
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "FixedWingAutopilot",
    "Fixed-wing attitude and velocity autopilot (PID): load factor with pitch damper, bank through a roll-rate loop, sideslip to zero with a washed-out yaw damper, airspeed PI with trim feed-forward",
    Variables::ALL,
    (0.0, 60.0, 0.01),
);

#[derive(Clone, Debug, Default)]
pub struct FixedWingAutopilot {
    gains: Option<Gains>,
    state: State,
}

fn write(values: &mut Values, c: &Commands) {
    let outputs = Outputs {
        throttle_cmd: c.throttle,
        elevator_cmd: c.elevator,
        aileron_cmd: c.aileron,
        rudder_cmd: c.rudder,
        roll_rate_cmd: c.roll_rate_cmd,
    };
    VARIABLES.outputs.write(values, &outputs);
}

/// What an FMU state keeps of the autopilot beyond its variables.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    nz_integral: f64,
    speed_integral: f64,
    yaw_rate_lowpass: f64,
}

impl Model for FixedWingAutopilot {
    type Saved = Saved;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        FixedWingAutopilot::default()
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        let (gains, inputs) = (VARIABLES.gains.read(values), VARIABLES.inputs.read(values));
        let mut state = State {
            yaw_rate_lowpass: inputs.r,
            ..State::default()
        };
        // A zero-length step: the commands that go with the inputs, integrators untouched.
        let commands = step(&mut state, &inputs, &gains, 0.0);
        *self = FixedWingAutopilot {
            gains: Some(gains),
            state,
        };
        write(values, &commands);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        let gains = self.gains.ok_or("the autopilot was not initialized")?;
        let commands = step(&mut self.state, &VARIABLES.inputs.read(values), &gains, dt);
        write(values, &commands);
        Ok(())
    }

    fn save(&self) -> Saved {
        Saved {
            nz_integral: self.state.nz_integral.value,
            speed_integral: self.state.speed_integral.value,
            yaw_rate_lowpass: self.state.yaw_rate_lowpass,
        }
    }

    fn load(&mut self, saved: Saved, values: &Values) -> Result<(), String> {
        let numbers = [
            saved.nz_integral,
            saved.speed_integral,
            saved.yaw_rate_lowpass,
        ];
        if numbers.iter().any(|v| !v.is_finite()) {
            return Err("the saved autopilot state holds a non-finite number".into());
        }
        self.gains = Some(VARIABLES.gains.read(values));
        self.state.nz_integral.value = saved.nz_integral;
        self.state.speed_integral.value = saved.speed_integral;
        self.state.yaw_rate_lowpass = saved.yaw_rate_lowpass;
        Ok(())
    }
}
