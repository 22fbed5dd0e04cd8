//! Wind.fmu: the wind field of the module above as outputs. No inputs, no state: each output
//! is the field at the communication point, at the start time after initialization and at
//! `t + h` after the step from `t`, so a plant stepping from `t + h` (Gauss-Seidel with the
//! wind first) or one step later (Jacobi) holds the wind of that communication point.

use std::f64::consts::TAU;

use super::{Gust, Step, WindField};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::model_variables;

const INF: f64 = f64::INFINITY;

model_variables! {
    pub enum V {
        MeanSpeed = Variable::parameter("mean_speed", "m/s", 0.0, "Constant wind speed").range(0.0, INF),
        MeanFrom = Variable::parameter("mean_from", "rad", 0.0, "Direction the constant wind blows from (0 north, pi/2 east)").range(-TAU, TAU),
        StepTime = Variable::parameter("step_time", "s", 0.0, "Time of the step wind: on from this time"),
        StepSpeed = Variable::parameter("step_speed", "m/s", 0.0, "Speed of the step wind (0: no step)").range(0.0, INF),
        StepFrom = Variable::parameter("step_from", "rad", 0.0, "Direction the step wind blows from (0 north, pi/2 east)").range(-TAU, TAU),
        GustStart = Variable::parameter("gust_start", "s", 0.0, "Start time of the 1-cosine gust"),
        GustLength = Variable::parameter("gust_length", "s", 0.0, "Duration of the 1-cosine gust (0: no gust)").range(0.0, INF),
        GustAmplitude = Variable::parameter("gust_amplitude", "m/s", 0.0, "Horizontal peak speed of the gust, reached at mid-gust").range(0.0, INF),
        GustFrom = Variable::parameter("gust_from", "rad", 0.0, "Direction the horizontal gust blows from (0 north, pi/2 east)").range(-TAU, TAU),
        GustDown = Variable::parameter("gust_down", "m/s", 0.0, "Vertical peak speed of the gust, positive down (a downdraft)"),
        WindN = Variable::output("wind_n", "m/s", "Velocity of the air mass over the ground, north (a wind from the north is negative)"),
        WindE = Variable::output("wind_e", "m/s", "Velocity of the air mass over the ground, east (a wind from the east is negative)"),
        WindD = Variable::output("wind_d", "m/s", "Velocity of the air mass over the ground, down"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "Wind",
    "Wind for the plants' wind inputs (NED velocity of the air mass): a constant mean wind, a step wind and a 1-cosine gust",
    V::VARIABLES,
    (0.0, 60.0, 0.01),
);

fn field(values: &Values) -> WindField {
    WindField {
        mean_speed: values.real(V::MeanSpeed),
        mean_from: values.real(V::MeanFrom),
        step: Step {
            time: values.real(V::StepTime),
            speed: values.real(V::StepSpeed),
            from: values.real(V::StepFrom),
        },
        gust: Gust {
            start: values.real(V::GustStart),
            length: values.real(V::GustLength),
            amplitude: values.real(V::GustAmplitude),
            from: values.real(V::GustFrom),
            down: values.real(V::GustDown),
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
        values.set_real(V::WindN, w.x);
        values.set_real(V::WindE, w.y);
        values.set_real(V::WindD, w.z);
    }
}

impl Model for Wind {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        Wind {
            field: field(&Values::start(V::VARIABLES)),
        }
    }

    fn initialize(&mut self, time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        self.field = field(values);
        self.write_outputs(time, values);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.write_outputs(time + step, values);
        Ok(())
    }

    /// Nothing beyond the parameters, which the values carry.
    fn save(&self, _out: &mut Writer) {}

    fn load(&mut self, _input: &mut Reader, values: &Values) -> Result<(), String> {
        self.field = field(values);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_calm() {
        let mut values = Values::start(V::VARIABLES);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        for k in 0..1000 {
            wind.do_step(k as f64 * 0.1, 0.1, &mut values).unwrap();
            for v in [V::WindN, V::WindE, V::WindD] {
                assert_eq!(values.real(v), 0.0);
            }
        }
    }

    #[test]
    fn the_output_after_a_step_is_the_wind_at_its_end() {
        let mut values = Values::start(V::VARIABLES);
        values.set_real(V::StepTime, 20.0);
        values.set_real(V::StepSpeed, 30.0);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let h = 0.01;
        for k in 0..2100 {
            wind.do_step(k as f64 * h, h, &mut values).unwrap();
            let expected = if k + 1 >= 2000 { -30.0 } else { 0.0 };
            assert_eq!(
                values.real(V::WindN),
                expected,
                "after the step from t = {}",
                k as f64 * h
            );
            assert_eq!(values.real(V::WindE), 0.0);
        }
    }

    #[test]
    fn a_step_at_the_start_is_on_at_initialization() {
        let mut values = Values::start(V::VARIABLES);
        values.set_real(V::StepSpeed, 10.0);
        values.set_real(V::StepFrom, std::f64::consts::FRAC_PI_2);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert!((values.real(V::WindE) + 10.0).abs() < 1e-12);
        assert!(values.real(V::WindN).abs() < 1e-12);
    }
}
