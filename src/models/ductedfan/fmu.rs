//! DuctedFan.fmu: the ducted-fan VTOL plant ([`Plant`], the rigid body, rotor, vane servos and
//! ground contact as one state-space function) as a [`block::Plant`]: its initialization and
//! trim outputs, where its variables sit, its hover trim and the checks of a state. Variables
//! per `docs/interfaces.md`, SI units; [`PlantFmu`] integrates it with RK4 at `solver_step`.
//!
//! Every parameter has its unit but the body-drag coefficients, in m^0.7 s^-0.7 (FMI 2.0's
//! base units take integer exponents only), which their descriptions state.

use nalgebra::Vector4;

use super::dynamics::{Commands, Plant};
pub use super::initialization::Initialization;
use super::initialization::{hover_state, initial_state};
use super::params::{DuctedFanParams, Ground};
use super::state_space::{self, state_vector, NU, NX, NY};
pub use super::state_space::{DuctedFanDerivatives, Inputs, Outputs};
use crate::blocks::plant::rigid_body::{
    RigidBodyDerivatives, RigidBodyOutputs, RigidBodyStates, WindInput,
};
use crate::blocks::plant::{self as block, plant_info, PlantFmu};
use crate::fmi::declare::Slot;
use crate::fmi::{Log, ModelInfo, Values};
use crate::{model_variables, variables};

variables! {
    /// The hover trim, fixed at initialization.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrimOutputs {
        /// Hover rotor speed at the initial point (trim_mode 1, also when starting on the ground);
        /// with trim_mode 0 the rotor_speed_cmd start value
        trim_rotor_speed: f64 = discrete_output("rad/s"),
    }
}

model_variables! {
    /// DuctedFan's variables, in value-reference order.
    pub const VARIABLES: Variables {
        params: DuctedFanParams,
        ground: Ground,
        initialization: Initialization,
        inputs: Inputs,
        wind: WindInput,
        body: RigidBodyOutputs,
        outputs: Outputs,
        trim: TrimOutputs,
        // Model Exchange's states and derivatives, last: the value references before them
        // are those of the Co-Simulation-only FMU.
        body_states: RigidBodyStates,
        body_derivatives: RigidBodyDerivatives,
        derivatives: DuctedFanDerivatives,
    }
}

pub static INFO: ModelInfo = plant_info::<Plant, NX, NU, NY>(ModelInfo::new(
    "DuctedFan",
    "Ducted-fan VTOL plant of Yoshitani et al. (propeller at the top, fixed anti-torque vanes, four control vanes): vane lift and drag, body drag ~ V^1.3, momentum drag, rotor gyroscopics, motor and servo dynamics, ground contact, hover trim at initialization",
    Variables::ALL,
    (0.0, 15.0, 0.01),
));

/// The ducted-fan FMU.
pub type DuctedFan = PlantFmu<Plant, NX, NU, NY>;

impl block::Plant<NX, NU, NY> for Plant {
    const NAME: &'static str = "ducted fan";
    const INFO: &'static ModelInfo = &INFO;
    const STRUCTURE: fn() -> Vec<Vec<bool>> = state_space::structure;

    fn configure(values: &Values) -> Self {
        Plant::new(VARIABLES.params.read(values), VARIABLES.ground.read(values))
    }

    fn solver_step(values: &Values) -> f64 {
        VARIABLES.initialization.read(values).solver_step
    }

    fn start(&self, values: &Values) -> [f64; NX] {
        let i = VARIABLES.initialization.read(values);
        let s = initial_state(&i, self, &commands(values));
        state_vector(&s, s.body.attitude.quaternion())
    }

    type Trim = TrimOutputs;
    const TRIM: Slot<TrimOutputs> = VARIABLES.trim;

    fn initialize(&self, values: &Values, log: &Log) -> Result<([f64; NX], TrimOutputs), String> {
        let i = VARIABLES.initialization.read(values);
        let u = commands(values);
        if i.rotor_speed_0 > self.params.rotor_speed_max {
            return Err(format!(
                "rotor_speed_0 = {} rad/s is above rotor_speed_max = {} rad/s",
                i.rotor_speed_0, self.params.rotor_speed_max
            ));
        }
        let (state, trim_rotor_speed) = if i.trim_mode == 0 {
            (initial_state(&i, self, &u), u.rotor_speed)
        } else {
            hover_state(&i, self, &u, log)?
        };
        let x = state_vector(&state, state.body.attitude.quaternion());
        Ok((x, TrimOutputs { trim_rotor_speed }))
    }

    fn check(&self, x: &[f64; NX], _u: &[f64; NU]) -> Result<(), String> {
        let g = &self.ground;
        // x[2] is the altitude h
        let below = x[2] - g.ground_height;
        if g.ground && below < 0.0 {
            return Err(format!(
                "the c.g. is {:.3} m below the ground surface (ground_height {} m): the vehicle went through the ground (too hard a landing for ground_stiffness, or a solver_step too long for the contact)",
                -below, g.ground_height
            ));
        }
        Ok(())
    }

    /// The vanes, then the rotor speed.
    const SAVED: &'static [usize] = &[14, 15, 16, 17, 13];

    fn check_saved(&self, x: &[f64; NX]) -> Result<(), String> {
        let rotor_speed = x[state_space::ROTOR_SPEED];
        if rotor_speed < 0.0 {
            return Err(format!(
                "the saved rotor speed {rotor_speed} rad/s is negative"
            ));
        }
        Ok(())
    }
}

/// The commands in `values`.
fn commands(values: &Values) -> Commands {
    let u = VARIABLES.inputs.read(values);
    Commands {
        vanes: Vector4::new(u.vane1_cmd, u.vane2_cmd, u.vane3_cmd, u.vane4_cmd),
        rotor_speed: u.rotor_speed_cmd,
        wind_ned: VARIABLES.wind.read(values).ned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_vector_is_the_declared_states_in_order() {
        // the map checks the names of the declared continuous states against the plant's
        block::map_of::<Plant, NX, NU, NY>();
        block::assert_saved_is_every_own_state::<Plant, NX, NU, NY>();
    }

    #[test]
    fn a_saved_state_round_trips_and_a_negative_rotor_speed_is_refused() {
        use crate::fmi::Model;
        let mut values = Values::start(Variables::ALL);
        let mut fan = DuctedFan::new();
        fan.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let saved = fan.save();
        // the vanes, then the rotor speed, after the rigid body's 13 numbers
        assert_eq!(saved[17], fan.state()[state_space::ROTOR_SPEED]);
        let mut back = DuctedFan::new();
        back.load(saved.clone(), &values).unwrap();
        assert_eq!(back.state(), fan.state());
        let mut bad = saved;
        bad[17] = -1.0;
        let err = back.load(bad, &values).unwrap_err();
        assert!(err.contains("rotor speed -1 rad/s is negative"), "{err}");
        assert_eq!(back.state(), fan.state(), "unchanged");
    }
}
