//! FixedWingAutopilot.fmu: the attitude and velocity controller of the paper's Fig. 2. In:
//! load factor, bank error and airspeed commands, the sensed rates and air data, the plant's
//! trim; out: throttle, elevator, aileron and rudder commands for the F16.fmu inputs.

use super::autopilot::{continuous, step, Derivatives, Gains, Inputs, Outputs, State, States};
use crate::blocks::controller::{
    controller_info, finite, names_of, Continuous, Controller, ControllerFmu, ModelExchange, Ports,
};
use crate::fmi::declare::Group;
use crate::fmi::{Log, ModelInfo, Resources, Values};
use crate::math::real::Real;
use crate::math::state_space::StateSpace;
use crate::model_variables;

model_variables! {
    /// FixedWingAutopilot's variables, in value-reference order.
    pub const VARIABLES: Variables {
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
        states: States,
        derivatives: Derivatives,
    }
}

pub static INFO: ModelInfo = controller_info::<State, _, _, _>(ModelInfo::new(
    "FixedWingAutopilot",
    "Fixed-wing attitude and velocity autopilot (PID): load factor with pitch damper, bank through a roll-rate loop, sideslip to zero with a washed-out yaw damper, airspeed PI with trim feed-forward",
    Variables::ALL,
    (0.0, 60.0, 0.01),
));

/// FixedWingAutopilot.fmu's model: the autopilot's law, as the controller FMU runs it.
pub type FixedWingAutopilot = ControllerFmu<State>;

impl Controller for State {
    type Gains = Gains;
    type Inputs = Inputs;
    type Outputs = Outputs;
    const PORTS: Ports<Inputs, Outputs> = Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

    fn gains(values: &Values, _: &Resources, _: &Log) -> Result<Gains, String> {
        Ok(VARIABLES.gains.read(values))
    }

    fn start(_: &Gains, u: &Inputs, _time: f64) -> State {
        State {
            yaw_rate_lowpass: u.r,
            ..State::default()
        }
    }

    fn step(&mut self, g: &Gains, u: &Inputs, _time: f64, dt: f64) -> Result<Outputs, String> {
        Ok(step(self, u, g, dt))
    }

    fn check(&self, _: &Gains) -> Result<(), String> {
        let integrals = [&self.nz_integral.value, &self.speed_integral.value];
        finite(integrals.into_iter().chain([&self.yaw_rate_lowpass]))
    }

    const MODEL_EXCHANGE: Option<ModelExchange<State>> = Some(ModelExchange::of());
}

/// The continuous part's sizes: states, inputs, outputs.
const NX: usize = 3;
const NU: usize = 12;
const NY: usize = 6;

/// The autopilot's continuous part at its gains ([`continuous`]).
pub struct Law<'a>(&'a Gains);

impl StateSpace<NX, NU, NY> for Law<'_> {
    const STATES: [&'static str; NX] = names_of(States::VARIABLES);
    const INPUTS: [&'static str; NU] = names_of(Inputs::VARIABLES);
    const OUTPUTS: [&'static str; NY] = names_of(Outputs::VARIABLES);

    fn evaluate<T: Real>(&self, x: &[T; NX], u: &[T; NU], y: Option<&mut [T; NY]>) -> [T; NX] {
        continuous(self.0, x, u, y)
    }
}

impl Continuous<NX, NU, NY> for State {
    type Law<'a> = Law<'a>;

    fn law<'a>(&'a self, gains: &'a Gains, _: &Inputs) -> Result<Law<'a>, String> {
        Ok(Law(gains))
    }

    fn states(&self) -> [f64; NX] {
        [
            self.nz_integral.value,
            self.speed_integral.value,
            self.yaw_rate_lowpass,
        ]
    }

    fn set_states(&mut self, x: &[f64; NX]) {
        [
            self.nz_integral.value,
            self.speed_integral.value,
            self.yaw_rate_lowpass,
        ] = *x;
    }

    const STRUCTURE: fn() -> Vec<Vec<bool>> = || {
        let gains = VARIABLES.gains.read(&Values::start(Variables::ALL));
        Law(&gains).sparsity(&[GENERIC])
    };
}

/// A generic point of the continuous part: every limit inside, no partial zero by accident.
const GENERIC: ([f64; NX], [f64; NU]) = (
    [0.01, 0.02, 0.03],
    [
        1.1, 0.05, 150.0, 1.0, 149.0, 0.01, 0.02, 0.03, 0.04, 0.3, -0.02, 9000.0,
    ],
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::controller::checks;

    /// Inputs off trim that saturate nothing in 2 s: every state moves.
    const OFF_TRIM: [(&str, f64); 9] = [
        ("nz_cmd", 1.2),
        ("nz", 1.0),
        ("bank_error", 0.1),
        ("vt_cmd", 150.0),
        ("vt", 148.0),
        ("beta", 0.02),
        ("r", 0.05),
        ("trim_throttle", 0.3),
        ("trim_elevator", -0.02),
    ];

    #[test]
    fn model_exchange_is_the_continuous_limit_of_the_co_simulation_step() {
        let worst = checks::continuous_limit::<State>(&[], &OFF_TRIM, &[], 2.0, 1e-5, 1e-2);
        println!("2 s, CS in steps of 10 us against RK4 of ME in 10 ms: {worst:.1e}");
        assert!(worst < 1e-5, "{worst}");
        // and a step of 10 ms is visibly not the limit: the check can fail
        assert!(checks::continuous_limit::<State>(&[], &OFF_TRIM, &[], 2.0, 1e-2, 1e-2) > 1e-4);
    }

    #[test]
    fn the_directional_derivatives_are_exact_and_the_structure_holds_every_partial() {
        let (x, u) = GENERIC;
        let worst = checks::largest_jacobian_difference(&State::default(), &x, &u);
        assert!(worst < 1e-7, "{worst}");
        let points: Vec<_> = (1..20)
            .map(|k| {
                let s = |i: usize| ((k * 7 + i * 13) as f64 * 0.37).sin();
                (
                    std::array::from_fn(|i| 0.05 * s(i)),
                    std::array::from_fn(|i| u[i] + 0.1 * s(i + NX) * u[i].abs().max(1.0)),
                )
            })
            .collect();
        checks::assert_structure_holds(&State::default(), &points);
    }
}
