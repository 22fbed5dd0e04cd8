//! Wind.fmu: the wind field of the module above as outputs, with Dryden turbulence
//! ([`super::turbulence`]) added when `turbulence_w20` is not zero. Each output is the wind at
//! the communication point, at the start time after initialization and at `t + h` after the
//! step from `t`, so a plant stepping from `t + h` (Gauss-Seidel with the wind first) or one
//! step later (Jacobi) holds the wind of that communication point. The turbulence's inputs
//! (airspeed, altitude, heading) are held over a step and act on the outputs at its end:
//! no output depends directly on an input, so the wind can go first in a loop with the plant.

use std::f64::consts::TAU;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::turbulence::{self, FilterState, Noise, FT};
use super::{Gust, Step, WindField};
use crate::fmi::{Direction, Log, Model, ModelInfo, Values};
use crate::math::rk4::MAX_SUBSTEPS;
use crate::{model_variables, variables};

const INF: f64 = f64::INFINITY;

/// What the wind at the start time depends on: the field's parameters, not the turbulence's
/// inputs (the gusts are zero then), so an importer's initialization has no loop through Wind.
const FIELD_PARAMETERS: &[&str] = &[
    "mean_speed",
    "mean_from",
    "step_time",
    "step_speed",
    "step_from",
    "gust_start",
    "gust_length",
    "gust_amplitude",
    "gust_from",
    "gust_down",
];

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
        wind_n: f64 = output("m/s").initially_depends_on(FIELD_PARAMETERS),
        /// Velocity of the air mass over the ground, east (a wind from the east is negative)
        wind_e: f64 = output("m/s").initially_depends_on(FIELD_PARAMETERS),
        /// Velocity of the air mass over the ground, down
        wind_d: f64 = output("m/s").initially_depends_on(FIELD_PARAMETERS),
    }

    /// The turbulence's parameters (MIL-F-8785C Dryden).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TurbulenceParameters {
        /// Wind speed at 20 ft (6.1 m) that sets the turbulence's intensity: low altitude sigma_w = 0.1 turbulence_w20; above 2000 ft the intensity of MIL-F-8785C Fig. 7 for it (light 15 kt = 7.7 m/s, moderate 15.4, severe 23.2); 0: no turbulence
        turbulence_w20: f64 = parameter("m/s", 0.0).range(0.0, INF),
        /// Seed of the turbulence's white noise: the same seed gives the same gusts
        turbulence_seed: i32 = integer_parameter(1),
        /// Intensity of every gust component above 2000 ft, in place of the one turbulence_w20 gives (0: from turbulence_w20)
        turbulence_sigma_high: f64 = parameter("m/s", 0.0).range(0.0, INF),
        /// Sample period of the turbulence filters, on a grid from the start time of its own (the gusts are held between samples)
        turbulence_sample_period: f64 = parameter("s", 0.01).range(1e-4, INF),
    }

    /// What the turbulence needs of the vehicle (held over a step).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Inputs {
        /// True airspeed of the vehicle, the speed it flies through the frozen turbulence at (at least turbulence_w20 is used)
        airspeed: f64 = input("m/s", 0.0),
        /// Altitude above the ground (the turbulence model's below 3 m, 10 ft, is the one at 3 m)
        altitude: f64 = input("m", 0.0),
        /// Heading of the vehicle (0 north, pi/2 east): the direction of gust_u
        heading: f64 = input("rad", 0.0),
    }

    /// The turbulence along the flight path, included in wind_n, wind_e, wind_d.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gusts {
        /// Gust velocity of the air along the heading (longitudinal)
        gust_u: f64 = output("m/s").initially_depends_on(&[]),
        /// Gust velocity of the air to the right of the heading (lateral)
        gust_v: f64 = output("m/s").initially_depends_on(&[]),
        /// Gust velocity of the air down (vertical, positive down)
        gust_w: f64 = output("m/s").initially_depends_on(&[]),
    }
}

model_variables! {
    /// Wind's variables, in value-reference order (the turbulence's after the first ones).
    pub const VARIABLES: Variables {
        parameters: Parameters,
        outputs: Outputs,
        turbulence: TurbulenceParameters,
        inputs: Inputs,
        gusts: Gusts,
    }
}

/// Model Exchange beside Co-Simulation: in Model Exchange the wind is the field alone, a
/// function of time (no continuous state; see [`Wind`]'s Model Exchange methods).
pub static INFO: ModelInfo = ModelInfo::new(
    "Wind",
    "Wind for the plants' wind inputs (NED velocity of the air mass): a constant mean wind, a step wind, a 1-cosine gust and MIL-F-8785C Dryden turbulence",
    Variables::ALL,
    (0.0, 60.0, 0.01),
)
.with_model_exchange()
.with_directional_derivative();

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

/// Sample instants this little (in sample periods) after a communication point count as
/// reached at it, so that rounding in `t0 + k·h` does not move a sample by a whole step.
const SAMPLE_TOLERANCE: f64 = 1e-6;
/// Sample indices are counted exactly up to 2^53; a step past that is refused.
const MAX_SAMPLE: u64 = 1 << 53;

/// The turbulence's settings, from its parameters (spec units).
#[derive(Clone, Copy, Debug, PartialEq)]
struct TurbulenceConfig {
    /// ft/s; 0: off.
    w20: f64,
    /// ft/s, or from the chart.
    sigma_high: Option<f64>,
    period: f64,
    noise: Noise,
}

impl TurbulenceConfig {
    fn from(values: &Values) -> Self {
        let p = VARIABLES.turbulence.read(values);
        TurbulenceConfig {
            w20: p.turbulence_w20 / FT,
            sigma_high: (p.turbulence_sigma_high > 0.0).then_some(p.turbulence_sigma_high / FT),
            period: p.turbulence_sample_period,
            noise: Noise::new(p.turbulence_seed),
        }
    }

    fn on(&self) -> bool {
        self.w20 > 0.0
    }
}

/// The turbulence filters' state on their sample grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    filter: FilterState,
    /// The index of the next sample, counted from the start time: it also indexes the noise,
    /// so it is the whole state of the random number generator.
    next_sample: u64,
    start_time: f64,
}

#[derive(Clone, Debug)]
pub struct Wind {
    field: WindField,
    config: TurbulenceConfig,
    state: Saved,
}

/// The inputs in the specification's units: airspeed ft/s, altitude ft, heading rad.
fn vehicle(values: &Values) -> (f64, f64, f64) {
    let u = VARIABLES.inputs.read(values);
    (u.airspeed / FT, u.altitude / FT, u.heading)
}

impl Wind {
    /// The gusts (m/s) along the flight path, from the filters' latest sample (none at the
    /// start time).
    fn gusts(&self, values: &Values, started: bool) -> Gusts {
        if !self.config.on() || !started {
            return Gusts {
                gust_u: 0.0,
                gust_v: 0.0,
                gust_w: 0.0,
            };
        }
        let (_, altitude, _) = vehicle(values);
        let scales = turbulence::scales(altitude, self.config.w20, self.config.sigma_high);
        let z = self.state.filter.shaped();
        let g = |i: usize| scales.sigma[i] * z[i] * FT;
        Gusts {
            gust_u: g(0),
            gust_v: g(1),
            gust_w: g(2),
        }
    }

    /// Writes the wind at `t`; with the gusts when `started` (after a step).
    fn write_outputs(&self, t: f64, values: &mut Values, started: bool) {
        // + 0.0 turns the -0.0 of a calm wind from the north into 0.0.
        let mut w = self.field.at(t).add_scalar(0.0);
        let gusts = self.gusts(values, started);
        if self.config.on() && started {
            // From the flight path's axes (along the heading, to its right, down) to NED.
            let (_, _, heading) = vehicle(values);
            let (sin, cos) = heading.sin_cos();
            let (u, v) = (gusts.gust_u, gusts.gust_v);
            w += Vector3::new(u * cos - v * sin, u * sin + v * cos, gusts.gust_w);
        }
        let outputs = Outputs {
            wind_n: w.x,
            wind_e: w.y,
            wind_d: w.z,
        };
        VARIABLES.outputs.write(values, &outputs);
        VARIABLES.gusts.write(values, &gusts);
    }

    /// Advances the filters over every sample instant up to `end` not yet taken, with the inputs
    /// held.
    fn advance(&mut self, end: f64, values: &Values) -> Result<(), String> {
        let c = self.config;
        let s = &mut self.state;
        if !c.on() {
            return Ok(());
        }
        let last = ((end - s.start_time) / c.period + SAMPLE_TOLERANCE).floor();
        if last >= MAX_SAMPLE as f64 {
            return Err(format!(
                "t = {end} s is beyond the {MAX_SAMPLE} turbulence samples this FMU can count from the start time {} s (turbulence_sample_period = {} s)",
                s.start_time, c.period
            ));
        }
        if last < s.next_sample as f64 {
            return Ok(());
        }
        // As the plants' solver (`MAX_SUBSTEPS`): a step is never hours of computing.
        let samples = last - s.next_sample as f64 + 1.0;
        if samples > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "a step to t = {end} s takes {samples:.3e} turbulence samples of turbulence_sample_period = {} s; one step takes at most {MAX_SUBSTEPS} (communication steps up to {} s): use shorter communication steps",
                c.period,
                MAX_SUBSTEPS as f64 * c.period
            ));
        }
        let (airspeed, altitude, _) = vehicle(values);
        let scales = turbulence::scales(altitude, c.w20, c.sigma_high);
        let speed = turbulence::convection_speed(airspeed, c.w20);
        for n in s.next_sample..=last as u64 {
            s.filter
                .advance(c.period, speed, &scales.length, &c.noise.draw(n));
        }
        s.next_sample = last as u64 + 1;
        Ok(())
    }
}

impl Model for Wind {
    /// The turbulence filters' state (the wind field is the parameters', which the values
    /// carry).
    type Saved = Saved;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(Variables::ALL);
        Wind {
            field: field(&VARIABLES.parameters.read(&values)),
            config: TurbulenceConfig::from(&values),
            state: Saved {
                filter: FilterState::stationary(&[0.0; 5]),
                next_sample: 0,
                start_time: 0.0,
            },
        }
    }

    /// The filters start from a draw of their stationary distribution (sample 0): the
    /// turbulence is stationary from the start time. The outputs at the start time are the
    /// wind field's alone: the vehicle's inputs are not known yet when an importer asks for
    /// them (and with them a plant → Wind → plant loop would be a loop of the initialization).
    fn initialize(&mut self, time: f64, values: &mut Values, _log: &Log) -> Result<(), String> {
        self.field = field(&VARIABLES.parameters.read(values));
        self.config = TurbulenceConfig::from(values);
        self.state = Saved {
            filter: FilterState::stationary(&self.config.noise.draw(0)),
            next_sample: 1,
            start_time: time,
        };
        self.write_outputs(time, values, false);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.advance(time + step, values)?;
        self.write_outputs(time + step, values, true);
        Ok(())
    }

    fn save(&self) -> Saved {
        self.state
    }

    fn load(&mut self, saved: Saved, values: &Values) -> Result<(), String> {
        if !saved.filter.is_finite() || !saved.start_time.is_finite() {
            return Err("the saved turbulence state holds a non-finite number".into());
        }
        if saved.next_sample > MAX_SAMPLE {
            return Err(format!(
                "the saved turbulence sample index {} is beyond {MAX_SAMPLE}",
                saved.next_sample
            ));
        }
        self.field = field(&VARIABLES.parameters.read(values));
        self.config = TurbulenceConfig::from(values);
        self.state = saved;
        Ok(())
    }

    // Model Exchange: the wind field alone, at the importer's time. The turbulence is off:
    // it is white noise through the Dryden filters, which have no continuous meaning without
    // their noise (a filter left to itself only decays to rest) and whose outputs would
    // depend directly on the heading and altitude inputs, making a loop of the plant, the
    // sensors and the wind that no component could break. No continuous state, no output
    // depends on an input (the ModelStructure is Co-Simulation's), every partial is zero.

    fn continuous_states(&self, _x: &mut [f64]) {}

    fn set_continuous_states(&mut self, _x: &[f64], _values: &Values) -> Result<(), String> {
        Ok(())
    }

    fn derivatives(&self, _time: f64, _values: &Values, _dx: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn compute_outputs(&self, time: f64, values: &mut Values) -> Result<(), String> {
        self.write_outputs(time, values, false);
        Ok(())
    }

    fn directional_derivative(
        &self,
        _values: &Values,
        direction: Direction,
    ) -> Result<Vec<f64>, String> {
        Ok(vec![0.0; direction.unknowns.len()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_exchange_is_the_field_alone_at_the_importers_time() {
        let on = [
            ("turbulence_w20", Value::Real(10.0)),
            ("step_time", Value::Real(20.0)),
            ("step_speed", Value::Real(30.0)),
            ("gust_start", Value::Real(5.0)),
            ("gust_length", Value::Real(2.0)),
            ("gust_down", Value::Real(3.0)),
        ];
        let (wind, mut values) = turbulent(&on, FLIGHT);
        for t in [0.0, 5.5, 6.0, 19.0, 20.0, 30.0] {
            set_inputs(&mut values, (100.0 + t, 10.0 * t, 0.1 * t));
            wind.compute_outputs(t, &mut values).unwrap();
            let w = wind.field.at(t);
            let o = VARIABLES.outputs.read(&values);
            assert_eq!(
                (o.wind_n, o.wind_e, o.wind_d),
                (w.x + 0.0, w.y + 0.0, w.z + 0.0)
            );
            assert_eq!(VARIABLES.gusts.read(&values).gust_u, 0.0);
        }
        let mut out = [1.0; 3];
        let direction = Direction {
            time: 1.0,
            unknowns: &[11, 12, 13],
            knowns: &[24, 25, 26],
            seed: &[1.0; 3],
        };
        out.copy_from_slice(&wind.directional_derivative(&values, direction).unwrap());
        assert_eq!(out, [0.0; 3]);
        assert!(INFO.continuous_states().is_empty());
    }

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

    /// A Wind with turbulence: `parameters` by name, then initialized at `inputs`
    /// (airspeed, altitude, heading).
    fn turbulent(
        parameters: &[(&str, crate::fmi::Value)],
        inputs: (f64, f64, f64),
    ) -> (Wind, Values) {
        let mut values = Values::start(Variables::ALL);
        for (name, value) in parameters {
            let (vr, _) = INFO.variable(name).unwrap_or_else(|| panic!("no {name}"));
            values.store(vr, value.clone());
        }
        set_inputs(&mut values, inputs);
        let mut wind = Wind::new();
        wind.initialize(0.0, &mut values, &Log::silent()).unwrap();
        (wind, values)
    }

    fn set_inputs(values: &mut Values, (airspeed, altitude, heading): (f64, f64, f64)) {
        values.set_real(VARIABLES.inputs.vr(Inputs::airspeed), airspeed);
        values.set_real(VARIABLES.inputs.vr(Inputs::altitude), altitude);
        values.set_real(VARIABLES.inputs.vr(Inputs::heading), heading);
    }

    /// The outputs after each of `steps` steps of `h` from `t0`.
    fn fly(
        wind: &mut Wind,
        values: &mut Values,
        t0: f64,
        h: f64,
        steps: usize,
    ) -> Vec<(Outputs, Gusts)> {
        (0..steps)
            .map(|k| {
                wind.do_step(t0 + k as f64 * h, h, values).unwrap();
                (VARIABLES.outputs.read(values), VARIABLES.gusts.read(values))
            })
            .collect()
    }

    use crate::fmi::Value;

    const FLIGHT: (f64, f64, f64) = (150.0, 300.0, 0.7);

    #[test]
    fn a_step_of_more_than_a_million_samples_is_refused_and_changes_nothing() {
        let on = [("turbulence_w20", Value::Real(10.0))];
        let (mut wind, mut values) = turbulent(&on, FLIGHT);
        let before = (wind.save(), values.clone());
        let error = wind.do_step(0.0, 1e5, &mut values).unwrap_err();
        assert!(
            error.contains("at most 1000000") && error.contains("up to 10000 s"),
            "{error}"
        );
        assert_eq!((wind.save(), values), before);
        // the longest step allowed is taken
        let (mut wind, mut values) = turbulent(&on, FLIGHT);
        wind.do_step(0.0, 1e4, &mut values).unwrap();
    }

    #[test]
    fn without_turbulence_the_inputs_change_nothing() {
        let steady = [
            ("mean_speed", Value::Real(5.0)),
            ("mean_from", Value::Real(1.0)),
        ];
        let (mut a, mut va) = turbulent(&steady, (0.0, 0.0, 0.0));
        let (mut b, mut vb) = turbulent(&steady, FLIGHT);
        for k in 0..200 {
            set_inputs(&mut vb, (100.0 + k as f64, 50.0 * k as f64, 0.1 * k as f64));
            let (x, y) = (
                fly(&mut a, &mut va, k as f64 * 0.01, 0.01, 1),
                fly(&mut b, &mut vb, k as f64 * 0.01, 0.01, 1),
            );
            assert_eq!(x, y);
            assert_eq!(
                y[0].1,
                Gusts {
                    gust_u: 0.0,
                    gust_v: 0.0,
                    gust_w: 0.0
                }
            );
        }
    }

    #[test]
    fn the_gusts_are_rotated_by_the_heading_into_the_wind() {
        let on = [
            ("turbulence_w20", Value::Real(10.0)),
            ("mean_speed", Value::Real(4.0)),
        ];
        let (mut wind, mut values) = turbulent(&on, FLIGHT);
        let mean = wind.field.at(0.0);
        for (outputs, g) in fly(&mut wind, &mut values, 0.0, 0.01, 50) {
            let (sin, cos) = FLIGHT.2.sin_cos();
            assert!((outputs.wind_n - mean.x - (g.gust_u * cos - g.gust_v * sin)).abs() < 1e-12);
            assert!((outputs.wind_e - mean.y - (g.gust_u * sin + g.gust_v * cos)).abs() < 1e-12);
            assert_eq!(outputs.wind_d, g.gust_w);
            assert!(g.gust_u != 0.0 && g.gust_v != 0.0 && g.gust_w != 0.0);
        }
    }

    #[test]
    fn the_same_seed_repeats_bit_for_bit_and_another_seed_differs() {
        let run = |seed: i32| {
            let on = [
                ("turbulence_w20", Value::Real(8.0)),
                ("turbulence_seed", Value::Integer(seed)),
            ];
            let (mut wind, mut values) = turbulent(&on, FLIGHT);
            fly(&mut wind, &mut values, 0.0, 0.01, 500)
        };
        let (a, b, c) = (run(5), run(5), run(6));
        assert_eq!(a, b);
        assert!(a
            .iter()
            .zip(&c)
            .all(|(x, y)| x.1.gust_u != y.1.gust_u && x.1.gust_w != y.1.gust_w));
    }

    #[test]
    fn the_gusts_do_not_depend_on_the_communication_step() {
        // On the turbulence's own 0.01 s grid: steps of 0.01 s and of 0.05 s meet every 0.05 s.
        let on = [("turbulence_w20", Value::Real(8.0))];
        let (mut fine, mut vf) = turbulent(&on, FLIGHT);
        let (mut coarse, mut vc) = turbulent(&on, FLIGHT);
        let a = fly(&mut fine, &mut vf, 0.0, 0.01, 500);
        let b = fly(&mut coarse, &mut vc, 0.0, 0.05, 100);
        for (k, y) in b.iter().enumerate() {
            assert_eq!(a[5 * k + 4], *y, "at t = {}", (k + 1) as f64 * 0.05);
        }
        // A step shorter than the sample period holds the gusts until the next sample.
        let (mut short, mut vs) = turbulent(&on, FLIGHT);
        let c = fly(&mut short, &mut vs, 0.0, 0.004, 5);
        assert_ne!(c[0].1.gust_u, 0.0, "sample 0, the stationary start");
        assert_eq!(c[1], c[0]);
        assert_eq!(c[2], a[0]);
    }

    #[test]
    fn a_saved_and_loaded_state_continues_identically() {
        let on = [
            ("turbulence_w20", Value::Real(12.0)),
            ("turbulence_seed", Value::Integer(77)),
        ];
        let (mut wind, mut values) = turbulent(&on, FLIGHT);
        fly(&mut wind, &mut values, 0.0, 0.01, 123);
        let saved = wind.save();
        let t = 1.23;
        let expected = fly(&mut wind.clone(), &mut values.clone(), t, 0.01, 100);
        let mut restored = Wind::new();
        restored.load(saved, &values).unwrap();
        assert_eq!(fly(&mut restored, &mut values, t, 0.01, 100), expected);
        let bad = Saved {
            start_time: f64::NAN,
            ..saved
        };
        assert!(Wind::new().load(bad, &values).is_err());
    }

    #[test]
    fn the_intensity_follows_the_altitude_input() {
        // At 1000 ft the low-altitude model is isotropic at σ = 0.1 W20; the gusts at the
        // communication point are σ times the filters' unit-variance state.
        let on = [("turbulence_w20", Value::Real(10.0))];
        let (mut wind, mut values) = turbulent(&on, (100.0, 1000.0 * FT, 0.0));
        fly(&mut wind, &mut values, 0.0, 0.01, 1);
        let (z, g) = (wind.state.filter.shaped(), VARIABLES.gusts.read(&values));
        assert!((g.gust_w - 1.0 * z[2]).abs() < 1e-12, "{g:?} {z:?}");
        assert!((g.gust_u - 1.0 * z[0]).abs() < 1e-12, "{g:?} {z:?}");
        set_inputs(&mut values, (100.0, 30.0, 0.0));
        fly(&mut wind, &mut values, 0.01, 0.01, 1);
        let (z, g) = (wind.state.filter.shaped(), VARIABLES.gusts.read(&values));
        assert!((g.gust_w - 1.0 * z[2]).abs() < 1e-12);
        let d: f64 = 0.177 + 0.000823 * 30.0 / FT;
        assert!((g.gust_u - z[0] / d.powf(0.4)).abs() < 1e-12);
    }

    #[test]
    fn at_the_start_time_the_wind_is_the_fields_alone() {
        let on = [
            ("turbulence_w20", Value::Real(10.0)),
            ("mean_speed", Value::Real(4.0)),
        ];
        let (_, values) = turbulent(&on, FLIGHT);
        let (_, calm) = turbulent(&[("mean_speed", Value::Real(4.0))], FLIGHT);
        assert_eq!(
            VARIABLES.outputs.read(&values),
            VARIABLES.outputs.read(&calm)
        );
        assert_eq!(
            VARIABLES.gusts.read(&values),
            Gusts {
                gust_u: 0.0,
                gust_v: 0.0,
                gust_w: 0.0
            }
        );
        // And the model description says so: no input among the initial dependencies.
        for name in ["wind_n", "gust_u"] {
            let (_, v) = INFO.variable(name).unwrap();
            let knowns = v.initially_depends_on.unwrap();
            assert!(knowns
                .iter()
                .all(|k| !["airspeed", "altitude", "heading"].contains(k)));
        }
    }
}
