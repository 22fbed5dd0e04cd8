//! Wind.fmu: the wind field of the module above as outputs. No inputs, no state: each output
//! is the field at the communication point, at the start time after initialization and at
//! `t + h` after the step from `t`, so a plant stepping from `t + h` (Gauss-Seidel with the
//! wind first) or one step later (Jacobi) holds the wind of that communication point.

use std::f64::consts::TAU;

use super::{Gust, Step, WindField};
use crate::fmi::{Log, Model, ModelInfo, Values};
use crate::{model_variables, variables};

const INF: f64 = f64::INFINITY;

variables! {
    /// The wind field's parameters.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Parameters {
        /// Constant wind speed
        mean_speed: f64 = parameter("m/s", 0.0).range(0.0, INF),
        /// Direction the constant wind blows from (0 north, pi/2 east)
        mean_from: f64 = parameter("rad", 0.0).range(-TAU, TAU),
        /// Time of the step wind: on from this time
        step_time: f64 = parameter("s", 0.0),
        /// Speed of the step wind (0: no step)
        step_speed: f64 = parameter("m/s", 0.0).range(0.0, INF),
        /// Direction the step wind blows from (0 north, pi/2 east)
        step_from: f64 = parameter("rad", 0.0).range(-TAU, TAU),
        /// Start time of the 1-cosine gust
        gust_start: f64 = parameter("s", 0.0),
        /// Duration of the 1-cosine gust (0: no gust)
        gust_length: f64 = parameter("s", 0.0).range(0.0, INF),
        /// Horizontal peak speed of the gust, reached at mid-gust
        gust_amplitude: f64 = parameter("m/s", 0.0).range(0.0, INF),
        /// Direction the horizontal gust blows from (0 north, pi/2 east)
        gust_from: f64 = parameter("rad", 0.0).range(-TAU, TAU),
        /// Vertical peak speed of the gust, positive down (a downdraft)
        gust_down: f64 = parameter("m/s", 0.0),
    }

    /// The wind at the communication point.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Velocity of the air mass over the ground, north (a wind from the north is negative)
        wind_n: f64 = output("m/s"),
        /// Velocity of the air mass over the ground, east (a wind from the east is negative)
        wind_e: f64 = output("m/s"),
        /// Velocity of the air mass over the ground, down
        wind_d: f64 = output("m/s"),
    }
}

model_variables! {
    /// Wind's variables, in value-reference order.
    pub const VARIABLES: Variables {
        parameters: Parameters,
        outputs: Outputs,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "Wind",
    "Wind for the plants' wind inputs (NED velocity of the air mass): a constant mean wind, a step wind and a 1-cosine gust",
    Variables::ALL,
    (0.0, 60.0, 0.01),
);

fn field(p: &Parameters) -> WindField {
    WindField {
        mean_speed: p.mean_speed,
        mean_from: p.mean_from,
        step: Step {
            time: p.step_time,
            speed: p.step_speed,
            from: p.step_from,
        },
        gust: Gust {
            start: p.gust_start,
            length: p.gust_length,
            amplitude: p.gust_amplitude,
            from: p.gust_from,
            down: p.gust_down,
        },
    }
}

#[derive(Clone, Debug)]
pub struct Wind {
    field: WindField,
}

impl Wind {
    fn write_outputs(&self, t: f64, values: &mut Values) {
        // + 0.0 turns the -0.0 of a calm wind from the north into 0.0.
        let w = self.field.at(t).add_scalar(0.0);
        let outputs = Outputs {
            wind_n: w.x,
            wind_e: w.y,
            wind_d: w.z,
        };
        VARIABLES.outputs.write(values, &outputs);
    }
}

impl Model for Wind {
    /// Nothing beyond the parameters, which the values carry.
    type Saved = ();

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        Wind {
            field: field(&VARIABLES.parameters.read(&Values::start(Variables::ALL))),
        }
    }

    fn initialize(&mut self, time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        self.field = field(&VARIABLES.parameters.read(values));
        self.write_outputs(time, values);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.write_outputs(time + step, values);
        Ok(())
    }

    fn save(&self) {}

    fn load(&mut self, _saved: (), values: &Values) -> Result<(), String> {
        self.field = field(&VARIABLES.parameters.read(values));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_calm() {
        let mut values = Values::start(Variables::ALL);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        for k in 0..1000 {
            wind.do_step(k as f64 * 0.1, 0.1, &mut values).unwrap();
            assert_eq!(
                VARIABLES.outputs.read(&values),
                Outputs {
                    wind_n: 0.0,
                    wind_e: 0.0,
                    wind_d: 0.0
                }
            );
        }
    }

    #[test]
    fn the_output_after_a_step_is_the_wind_at_its_end() {
        let mut values = Values::start(Variables::ALL);
        values.set_real(VARIABLES.parameters.vr(Parameters::step_time), 20.0);
        values.set_real(VARIABLES.parameters.vr(Parameters::step_speed), 30.0);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let h = 0.01;
        for k in 0..2100 {
            wind.do_step(k as f64 * h, h, &mut values).unwrap();
            let expected = if k + 1 >= 2000 { -30.0 } else { 0.0 };
            assert_eq!(
                VARIABLES.outputs.read(&values).wind_n,
                expected,
                "after the step from t = {}",
                k as f64 * h
            );
            assert_eq!(VARIABLES.outputs.read(&values).wind_e, 0.0);
        }
    }

    #[test]
    fn a_step_at_the_start_is_on_at_initialization() {
        let mut values = Values::start(Variables::ALL);
        values.set_real(VARIABLES.parameters.vr(Parameters::step_speed), 10.0);
        values.set_real(
            VARIABLES.parameters.vr(Parameters::step_from),
            std::f64::consts::FRAC_PI_2,
        );
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert!((VARIABLES.outputs.read(&values).wind_e + 10.0).abs() < 1e-12);
        assert!(VARIABLES.outputs.read(&values).wind_n.abs() < 1e-12);
    }
}
