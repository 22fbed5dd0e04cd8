//! Sensors.fmu: one measurement chain per signal a controller uses (see the module above).
//!
//! The channel list below is the single source of truth: `sensor_channels!` expands it into
//! the [`Channel`] enum and, for each channel `x`, the input `x_true`, the output `x` and the
//! parameters `x_lag`, `x_bias`, `x_noise`. Each kind of variable is a group of one value per
//! channel ([`TrueValues`], [`Measured`], [`Lags`], [`Biases`], [`Noises`]), after the
//! [`Settings`]; so the value reference of kind k of channel c is `2 + k·CHANNELS + c`.

use serde::{Deserialize, Serialize};

use super::lag;
use crate::blocks::controller::{
    controller_info, finite, names_of, Continuous, Controller, ControllerFmu, ModelExchange, Ports,
};
use crate::fmi::declare::{self, Group};
use crate::fmi::{Log, ModelInfo, Resources, Values, Variable};
use crate::math::attitude::wrap_pi;
use crate::math::random::NormalStream;
use crate::math::real::Real;
use crate::math::state_space::StateSpace;
use crate::{model_variables, variables};

variables! {
    /// What every channel shares.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Settings {
        /// Seed of the noise: the same seed gives the same noise; give each Sensors instance its own seed for independent noise
        seed: i32 = integer_parameter(1),
        /// Sample-and-hold period, measured from the start time (0: a sample at every communication point)
        sample_period: f64 = parameter("s", 0.0).range(0.0, f64::INFINITY),
    }
}

/// A group of one Real per channel, in the order of [`Channel::ALL`].
macro_rules! per_channel {
    ($(#[$meta:meta])* $group:ident = $variables:expr) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $group(pub [f64; CHANNELS]);

        impl Group for $group {
            const VARIABLES: &'static [Variable] = $variables;
            fn read(values: &Values, first: u32) -> Self {
                $group(std::array::from_fn(|i| values.real(first + i as u32)))
            }
            fn write(&self, values: &mut Values, first: u32) {
                for (i, x) in self.0.iter().enumerate() {
                    values.set_real(first + i as u32, *x);
                }
            }
            fn non_finite(&self) -> Option<(usize, f64)> {
                self.0.iter().copied().enumerate().find(|(_, x)| !x.is_finite())
            }
        }
    };
}

macro_rules! sensor_channels {
    ($($channel:ident: $name:literal, $unit:literal, $what:literal, $rate_unit:literal, $wraps:literal;)*) => {
        /// A measured signal, named as the plant's output it measures.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Channel { $($channel,)* }

        impl Channel {
            pub const ALL: &'static [Channel] = &[$(Channel::$channel,)*];

            /// The output's name, which is also the plant output the input `<name>_true` reads.
            pub const fn name(self) -> &'static str {
                match self { $(Channel::$channel => $name,)* }
            }

            /// An angle that lives in (-π, π] and jumps at ±π.
            pub const fn wraps(self) -> bool {
                match self { $(Channel::$channel => $wraps,)* }
            }
        }

        per_channel!(
            /// The true values (inputs `x_true`).
            TrueValues = &[$(declare::input($unit, 0.0).named(concat!($name, "_true"), concat!($what, ", true value (connect from the plant's ", $name, ")")),)*]
        );
        per_channel!(
            /// The measured values (outputs `x`).
            Measured = &[$(declare::output($unit).named($name, concat!($what, ", measured (lagged, sampled, biased, noisy)")),)*]
        );
        per_channel!(
            /// The lagged true values (Model Exchange's continuous states `x_lagged`).
            Lagged = &[$(declare::state($unit).named(concat!($name, "_lagged"), concat!($what, " through its lag (Model Exchange's continuous state)")),)*]
        );
        per_channel!(
            /// Their rates (`der(x_lagged)`).
            LagRates = &[$(declare::derivative(concat!("der(", $name, "_lagged)"), $rate_unit).named(concat!("der(", $name, "_lagged)"), concat!("Rate of ", $name, "_lagged")),)*]
        );
        per_channel!(
            /// The time constants of the lags (parameters `x_lag`).
            Lags = &[$(declare::parameter("s", 0.0).named(concat!($name, "_lag"), concat!("Time constant of the first-order lag of ", $name, " (0: none)")).range(0.0, f64::INFINITY),)*]
        );
        per_channel!(
            /// The biases (parameters `x_bias`).
            Biases = &[$(declare::parameter($unit, 0.0).named(concat!($name, "_bias"), concat!("Constant bias added to ", $name)),)*]
        );
        per_channel!(
            /// The standard deviations of the noise (parameters `x_noise`).
            Noises = &[$(declare::parameter($unit, 0.0).named(concat!($name, "_noise"), concat!("Standard deviation of the white noise added to each sample of ", $name, " (0: none)")).range(0.0, f64::INFINITY),)*]
        );
    };
}

sensor_channels! {
    Vt: "vt", "m/s", "True airspeed", "m/s2", false;
    Alpha: "alpha", "rad", "Angle of attack", "rad/s", false;
    Beta: "beta", "rad", "Sideslip angle", "rad/s", false;
    Phi: "phi", "rad", "Roll angle, in (-pi, pi]", "rad/s", true;
    Theta: "theta", "rad", "Pitch angle", "rad/s", false;
    Psi: "psi", "rad", "Heading, in (-pi, pi]", "rad/s", true;
    P: "p", "rad/s", "Roll rate, body x", "rad/s2", false;
    Q: "q", "rad/s", "Pitch rate, body y", "rad/s2", false;
    R: "r", "rad/s", "Yaw rate, body z", "rad/s2", false;
    PosN: "pos_n", "m", "Position north", "m/s", false;
    PosE: "pos_e", "m", "Position east", "m/s", false;
    H: "h", "m", "Altitude (positive up)", "m/s", false;
    VelN: "vel_n", "m/s", "Ground velocity north", "m/s2", false;
    VelE: "vel_e", "m/s", "Ground velocity east", "m/s2", false;
    VelD: "vel_d", "m/s", "Ground velocity down", "m/s2", false;
    Ax: "ax", "m/s2", "Specific force, body x (accelerometer)", "m/s3", false;
    Ay: "ay", "m/s2", "Specific force, body y (accelerometer)", "m/s3", false;
    Az: "az", "m/s2", "Specific force, body z (accelerometer)", "m/s3", false;
    Nz: "nz", "1", "Normal load factor", "1/s", false;
}

/// The number of channels.
pub const CHANNELS: usize = Channel::ALL.len();

model_variables! {
    /// Sensors' variables, in value-reference order.
    pub const VARIABLES: Variables {
        settings: Settings,
        true_values: TrueValues,
        measured: Measured,
        lags: Lags,
        biases: Biases,
        noises: Noises,
        lagged: Lagged,
        lag_rates: LagRates,
    }
}

pub static INFO: ModelInfo = controller_info::<State, _, _, _>(ModelInfo::new(
    "Sensors",
    "Sensor dynamics for the signals flight controllers use: first-order lag, sample-and-hold, bias and seeded white noise per channel",
    Variables::ALL,
    (0.0, 60.0, 0.01),
));

/// A sample instant this little (in sample periods) after a communication point counts as
/// reached at it, so that rounding in `t0 + k·h` does not move a sample by a whole step.
const SAMPLE_TOLERANCE: f64 = 1e-6;
/// Sample indices are counted exactly up to 2^53 (what an f64 time can tell apart); a step
/// past that is refused rather than wrapped.
const MAX_SAMPLE: u64 = 1 << 53;

/// One channel's fixed parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChannelConfig {
    lag: f64,
    bias: f64,
    noise: f64,
    wraps: bool,
    stream: NormalStream,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    channels: [ChannelConfig; CHANNELS],
    /// 0: every communication point.
    sample_period: f64,
}

impl Config {
    fn from(values: &Values) -> Self {
        let settings = VARIABLES.settings.read(values);
        let (lags, biases, noises) = (
            VARIABLES.lags.read(values).0,
            VARIABLES.biases.read(values).0,
            VARIABLES.noises.read(values).0,
        );
        let channels = std::array::from_fn(|i| ChannelConfig {
            lag: lags[i],
            bias: biases[i],
            noise: noises[i],
            wraps: Channel::ALL[i].wraps(),
            stream: NormalStream::new(settings.seed as i64, i as u64),
        });
        Config {
            channels,
            sample_period: settings.sample_period,
        }
    }
}

/// What the sensors remember (all an FMU state keeps of them beyond their variables).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// The lag states: the true values seen through each channel's lag.
    filtered: [f64; CHANNELS],
    /// The measured values (the outputs), held between samples.
    held: [f64; CHANNELS],
    /// The index of the next sample, counted from the start time: it also indexes the noise,
    /// so it is the whole state of the random number generator.
    next_sample: u64,
    start_time: f64,
}

impl State {
    /// Advances every lag by `dt` with the true values `u` held.
    fn advance(&mut self, c: &Config, u: &[f64; CHANNELS], dt: f64) {
        for ((y, u), c) in self.filtered.iter_mut().zip(u).zip(&c.channels) {
            *y = lag(*y, *u, c.lag, dt, c.wraps);
        }
    }

    /// Sample number `n` of the lagged values: bias and that sample's noise added.
    fn sample(&mut self, c: &Config, n: u64) -> Measured {
        for ((held, y), c) in self.held.iter_mut().zip(&self.filtered).zip(&c.channels) {
            let noise = if c.noise > 0.0 {
                c.noise * c.stream.normal(n)
            } else {
                0.0
            };
            let measured = y + c.bias + noise;
            *held = if c.wraps { wrap_pi(measured) } else { measured };
        }
        self.next_sample = n + 1;
        Measured(self.held)
    }
}

/// Sensors.fmu's model: the measurement chains, a block of the controllers' kind (its
/// parameters, inputs, outputs and state) whose first sample is taken at the start.
pub type Sensors = ControllerFmu<State>;

impl Controller for State {
    type Gains = Config;
    type Inputs = TrueValues;
    type Outputs = Measured;
    const PORTS: Ports<TrueValues, Measured> =
        Ports::new(&INFO, VARIABLES.true_values, VARIABLES.measured);

    fn gains(values: &Values, _: &Resources, _: &Log) -> Result<Config, String> {
        Ok(Config::from(values))
    }

    /// The lags start in steady state at the true values.
    fn start(_: &Config, u: &TrueValues, time: f64) -> State {
        State {
            filtered: u.0,
            start_time: time,
            ..State::default()
        }
    }

    /// Sample 0 is taken at the start.
    fn first(&mut self, c: &Config, _: &TrueValues, _time: f64) -> Result<Measured, String> {
        Ok(self.sample(c, 0))
    }

    fn step(
        &mut self,
        c: &Config,
        u: &TrueValues,
        time: f64,
        step: f64,
    ) -> Result<Measured, String> {
        let (s, u) = (self, &u.0);
        let end = time + step;
        let period = c.sample_period;
        let last_countable = if period > 0.0 {
            ((end - s.start_time) / period).floor()
        } else {
            s.next_sample as f64
        };
        if last_countable >= MAX_SAMPLE as f64 {
            return Err(format!(
                "t = {end} s is beyond the {MAX_SAMPLE} samples this FMU can count from the start time {} s (sample_period = {period} s)",
                s.start_time
            ));
        }
        if period <= 0.0 {
            s.advance(c, u, step);
            return Ok(s.sample(c, s.next_sample));
        }
        // The last sample instant t0 + n·T in (time, end]: only it sets the output, and the
        // lag is exact for a held input, so it is advanced there in one go.
        let last = ((end - s.start_time) / period + SAMPLE_TOLERANCE).floor();
        if last >= s.next_sample as f64 {
            let n = last as u64;
            let at = (s.start_time + n as f64 * period).clamp(time, end);
            s.advance(c, u, at - time);
            s.sample(c, n);
            s.advance(c, u, end - at);
        } else {
            s.advance(c, u, step);
        }
        Ok(Measured(s.held))
    }

    const MODEL_EXCHANGE: Option<ModelExchange<State>> = Some(ModelExchange::of());

    fn check(&self, _: &Config) -> Result<(), String> {
        finite(
            self.filtered
                .iter()
                .chain(&self.held)
                .chain([&self.start_time]),
        )?;
        if self.next_sample > MAX_SAMPLE {
            return Err(format!(
                "the saved sample index {} is beyond {MAX_SAMPLE}",
                self.next_sample
            ));
        }
        Ok(())
    }
}

/// The sensors' continuous part (Model Exchange): each channel's lag, its state the lagged
/// true value, `d/dt y = (u − y) / τ` (wrapped channels: `wrap_pi(u − y) / τ`), whose exact
/// discretization the Co-Simulation step takes; the output the lagged value plus the bias.
/// Sampling and noise are off (white noise and a sample-and-hold have no continuous meaning);
/// a channel without a lag passes its true value through (its state held).
pub struct Law<'a>(&'a Config);

impl StateSpace<CHANNELS, CHANNELS, CHANNELS> for Law<'_> {
    const STATES: [&'static str; CHANNELS] = names_of(Lagged::VARIABLES);
    const INPUTS: [&'static str; CHANNELS] = names_of(TrueValues::VARIABLES);
    const OUTPUTS: [&'static str; CHANNELS] = names_of(Measured::VARIABLES);

    fn evaluate<T: Real>(
        &self,
        x: &[T; CHANNELS],
        u: &[T; CHANNELS],
        y: Option<&mut [T; CHANNELS]>,
    ) -> [T; CHANNELS] {
        // wrap_pi of a dual number: the value wrapped, the derivative as it is
        let wrapped = |v: T| v + (wrap_pi(v.re()) - v.re());
        let c = &self.0.channels;
        if let Some(y) = y {
            *y = std::array::from_fn(|i| {
                let lagged = if c[i].lag > 0.0 { x[i] } else { u[i] };
                let measured = lagged + c[i].bias;
                if c[i].wraps {
                    wrapped(measured)
                } else {
                    measured
                }
            });
        }
        std::array::from_fn(|i| {
            if c[i].lag <= 0.0 {
                return x[i] * 0.0;
            }
            let error = u[i] - x[i];
            let error = if c[i].wraps { wrapped(error) } else { error };
            error / c[i].lag
        })
    }
}

impl Continuous<CHANNELS, CHANNELS, CHANNELS> for State {
    type Law<'a> = Law<'a>;

    fn law<'a>(&'a self, c: &'a Config, _: &TrueValues) -> Result<Law<'a>, String> {
        Ok(Law(c))
    }

    fn states(&self) -> [f64; CHANNELS] {
        self.filtered
    }

    fn set_states(&mut self, x: &[f64; CHANNELS]) {
        self.filtered = *x;
    }

    /// Each output and derivative on its own channel's state and true value only.
    const STRUCTURE: fn() -> Vec<Vec<bool>> = || {
        let x = std::array::from_fn(|i| 0.3 + 0.05 * i as f64);
        let u = std::array::from_fn(|i| 0.1 - 0.04 * i as f64);
        // with a lag (on the state) and without (on the true value)
        let lagged = |lag: f64| {
            let mut values = Values::start(Variables::ALL);
            for i in 0..CHANNELS as u32 {
                values.set_real(VARIABLES.lags.vr(i), lag);
            }
            Law(&Config::from(&values)).sparsity(&[(x, u)])
        };
        let (with, without) = (lagged(0.1), lagged(0.0));
        (with.iter().zip(&without))
            .map(|(a, b)| a.iter().zip(b).map(|(a, b)| a | b).collect())
            .collect()
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::controller::checks;
    use crate::fmi::values::{check_set, SetPhase};
    use crate::fmi::Model;
    use crate::fmi::Value;

    const H: f64 = 0.01;

    /// The value reference of the true value of `c`.
    fn true_vr(c: Channel) -> u32 {
        VARIABLES.true_values.vr(c as u32)
    }

    /// A Sensors model with `parameters` set (by name, checked as an importer's set is).
    fn sensors(parameters: &[(&str, Value)], inputs: &[(Channel, f64)]) -> (Sensors, Values) {
        let mut values = Values::start(Variables::ALL);
        for (name, value) in parameters {
            let (vr, _) = INFO
                .variable(name)
                .unwrap_or_else(|| panic!("no variable {name}"));
            check_set(Variables::ALL, vr as u32, value, SetPhase::BeforeStart).unwrap();
            values.store(vr, value.clone());
        }
        for (c, u) in inputs {
            values.set_real(true_vr(*c), *u);
        }
        let mut model = Sensors::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        (model, values)
    }

    fn set_all(values: &mut Values, u: f64) {
        for c in Channel::ALL {
            values.set_real(true_vr(*c), u);
        }
    }

    fn measured(values: &Values, c: Channel) -> f64 {
        values.real(VARIABLES.measured.vr(c as u32))
    }

    /// `steps` communication steps from `t0`; the measured `c` after each.
    fn run(
        model: &mut Sensors,
        values: &mut Values,
        t0: f64,
        steps: usize,
        c: Channel,
    ) -> Vec<f64> {
        (0..steps)
            .map(|k| {
                model.do_step(t0 + k as f64 * H, H, values).unwrap();
                measured(values, c)
            })
            .collect()
    }

    #[test]
    fn every_channel_has_its_five_variables_at_the_documented_value_references() {
        // and, after them, Model Exchange's states x_lagged and their der(x_lagged)
        assert_eq!(Variables::ALL.len(), 2 + 7 * CHANNELS);
        for c in Channel::ALL {
            let name = c.name();
            for (kind, (first, full)) in [
                (VARIABLES.true_values.first(), format!("{name}_true")),
                (VARIABLES.measured.first(), name.to_string()),
                (VARIABLES.lags.first(), format!("{name}_lag")),
                (VARIABLES.biases.first(), format!("{name}_bias")),
                (VARIABLES.noises.first(), format!("{name}_noise")),
            ]
            .into_iter()
            .enumerate()
            {
                let vr = INFO.variable(&full).map(|(i, _)| i as u32);
                assert_eq!(vr, Some(2 + (kind * CHANNELS) as u32 + *c as u32), "{full}");
                assert_eq!(vr, Some(first + *c as u32), "{full}");
            }
        }
        assert_eq!(INFO.variable("seed").unwrap().0, 0);
        assert_eq!(INFO.variable("sample_period").unwrap().0, 1);
    }

    #[test]
    fn with_the_defaults_the_sensor_is_transparent() {
        let (mut model, mut values) = sensors(&[], &[(Channel::Vt, 150.0), (Channel::Psi, -3.0)]);
        assert_eq!(measured(&values, Channel::Vt), 150.0);
        assert_eq!(measured(&values, Channel::Psi), -3.0);
        for k in 0..100 {
            let u = (k as f64 * 0.37).sin() * 3.0;
            set_all(&mut values, u);
            model.do_step(k as f64 * H, H, &mut values).unwrap();
            for c in Channel::ALL {
                assert_eq!(measured(&values, *c), u, "{}", c.name());
            }
        }
    }

    #[test]
    fn a_lag_answers_a_step_as_1_minus_exp_of_t_over_tau() {
        let tau = 0.5;
        let (mut model, mut values) = sensors(&[("q_lag", Value::Real(tau))], &[]);
        values.set_real(true_vr(Channel::Q), 1.0);
        let response = run(&mut model, &mut values, 0.0, 200, Channel::Q);
        for (k, y) in response.iter().enumerate() {
            let t = (k + 1) as f64 * H;
            assert!((y - (1.0 - (-t / tau).exp())).abs() < 1e-12, "t = {t}: {y}");
        }
        // Other channels are not lagged.
        assert_eq!(measured(&values, Channel::P), 0.0);
    }

    #[test]
    fn a_lagged_heading_crossing_pi_has_no_360_degree_transient() {
        let (mut model, mut values) =
            sensors(&[("psi_lag", Value::Real(0.2))], &[(Channel::Psi, 3.1)]);
        values.set_real(true_vr(Channel::Psi), -3.1); // 0.083 rad further, across ±π
        for y in run(&mut model, &mut values, 0.0, 300, Channel::Psi) {
            assert!(y.abs() > 3.09, "psi went the long way round: {y}");
        }
        assert!((measured(&values, Channel::Psi) + 3.1).abs() < 1e-6);
    }

    #[test]
    fn a_bias_is_added_and_an_angle_with_a_bias_stays_wrapped() {
        let (mut model, mut values) = sensors(
            &[
                ("vt_bias", Value::Real(2.5)),
                ("psi_bias", Value::Real(0.2)),
            ],
            &[(Channel::Vt, 100.0), (Channel::Psi, 3.0)],
        );
        assert_eq!(measured(&values, Channel::Vt), 102.5);
        model.do_step(0.0, H, &mut values).unwrap();
        assert_eq!(measured(&values, Channel::Vt), 102.5);
        assert!((measured(&values, Channel::Psi) - (3.2 - std::f64::consts::TAU)).abs() < 1e-12);
    }

    fn noise_samples(seed: i32, steps: usize) -> Vec<f64> {
        let (mut model, mut values) = sensors(
            &[
                ("h_noise", Value::Real(2.0)),
                ("seed", Value::Integer(seed)),
            ],
            &[(Channel::H, 1000.0)],
        );
        run(&mut model, &mut values, 0.0, steps, Channel::H)
    }

    #[test]
    fn noise_has_the_set_standard_deviation_and_zero_mean() {
        let n = 50_000;
        let xs = noise_samples(11, n);
        let mean = xs.iter().sum::<f64>() / n as f64;
        let std = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
        assert!(
            (mean - 1000.0).abs() < 5.0 * 2.0 / (n as f64).sqrt(),
            "mean {mean}"
        );
        assert!((std - 2.0).abs() < 0.03, "std {std}");
        let lag1 = xs
            .windows(2)
            .map(|w| (w[0] - mean) * (w[1] - mean))
            .sum::<f64>()
            / (n as f64 * std * std);
        assert!(lag1.abs() < 0.025, "white: lag-1 correlation {lag1}");
    }

    #[test]
    fn the_same_seed_gives_the_same_noise_and_another_seed_other_noise() {
        assert_eq!(noise_samples(5, 500), noise_samples(5, 500));
        let (a, b) = (noise_samples(5, 500), noise_samples(6, 500));
        let same = a.iter().zip(&b).filter(|(x, y)| x == y).count();
        assert_eq!(same, 0);
    }

    #[test]
    fn channels_get_independent_noise() {
        let (mut model, mut values) = sensors(
            &[("p_noise", Value::Real(1.0)), ("q_noise", Value::Real(1.0))],
            &[],
        );
        let n = 20_000;
        let mut sum = 0.0;
        for k in 0..n {
            model.do_step(k as f64 * H, H, &mut values).unwrap();
            sum += measured(&values, Channel::P) * measured(&values, Channel::Q);
        }
        assert!(
            (sum / n as f64).abs() < 0.04,
            "correlation {}",
            sum / n as f64
        );
    }

    #[test]
    fn sample_and_hold_updates_only_at_multiples_of_the_period() {
        let (mut model, mut values) = sensors(&[("sample_period", Value::Real(0.1))], &[]);
        let mut last = measured(&values, Channel::PosN);
        for k in 0..100 {
            let t = k as f64 * H;
            values.set_real(true_vr(Channel::PosN), t + H); // a ramp, the value at the end
            model.do_step(t, H, &mut values).unwrap();
            let y = measured(&values, Channel::PosN);
            if (k + 1) % 10 == 0 {
                assert!((y - (t + H)).abs() < 1e-12, "sample at t = {}: {y}", t + H);
            } else {
                assert_eq!(y, last, "held between samples, t = {}", t + H);
            }
            last = y;
        }
    }

    #[test]
    fn sampling_with_a_lag_samples_the_lag_at_the_sample_instant() {
        // Communication step 0.25 s, samples every 0.1 s: the output at 0.25 is the lag at 0.2.
        let tau = 0.3;
        let (mut model, mut values) = sensors(
            &[
                ("sample_period", Value::Real(0.1)),
                ("vt_lag", Value::Real(tau)),
            ],
            &[],
        );
        values.set_real(true_vr(Channel::Vt), 1.0);
        model.do_step(0.0, 0.25, &mut values).unwrap();
        assert!((measured(&values, Channel::Vt) - (1.0 - (-0.2f64 / tau).exp())).abs() < 1e-12);
        model.do_step(0.25, 0.25, &mut values).unwrap();
        assert!((measured(&values, Channel::Vt) - (1.0 - (-0.5f64 / tau).exp())).abs() < 1e-12);
    }

    #[test]
    fn the_noise_of_a_sample_does_not_depend_on_the_communication_step() {
        let parameters = [
            ("sample_period", Value::Real(0.1)),
            ("ax_noise", Value::Real(1.0)),
        ];
        let (mut fine, mut fine_values) = sensors(&parameters, &[]);
        let (mut coarse, mut coarse_values) = sensors(&parameters, &[]);
        for k in 0..10 {
            fine.do_step(k as f64 * 0.01, 0.01, &mut fine_values)
                .unwrap();
        }
        coarse.do_step(0.0, 0.05, &mut coarse_values).unwrap();
        coarse.do_step(0.05, 0.05, &mut coarse_values).unwrap();
        assert_eq!(
            measured(&fine_values, Channel::Ax),
            measured(&coarse_values, Channel::Ax)
        );
    }

    #[test]
    fn a_saved_and_loaded_state_continues_identically() {
        let parameters = [
            ("vt_noise", Value::Real(0.5)),
            ("vt_lag", Value::Real(0.2)),
            ("psi_lag", Value::Real(0.1)),
            ("seed", Value::Integer(99)),
        ];
        let (mut model, mut values) = sensors(&parameters, &[(Channel::Vt, 150.0)]);
        values.set_real(true_vr(Channel::Vt), 160.0);
        run(&mut model, &mut values, 0.0, 37, Channel::Vt);
        let saved = model.save();
        let t = 37.0 * H;
        let expected = run(&mut model.clone(), &mut values.clone(), t, 50, Channel::Vt);
        let mut restored = Sensors::new();
        restored.load(saved, &values).unwrap();
        assert_eq!(
            run(&mut restored, &mut values, t, 50, Channel::Vt),
            expected
        );
        assert!(expected.windows(2).all(|w| w[0] != w[1]), "the noise is on");
        // A state that holds a number that is not finite is refused.
        let held = std::array::from_fn(|i| if i == 3 { f64::NAN } else { 0.0 });
        let bad = State { held, ..saved };
        assert!(Sensors::new().load(bad, &values).is_err());
    }

    /// Lags on four channels (one that wraps), biases, no sampling or noise.
    const LAGGED: [(&str, f64); 10] = [
        ("ax_lag", 0.1),
        ("vt_true", 150.0),
        ("vt_lag", 0.2),
        ("psi_true", 3.1),
        ("psi_lag", 0.5),
        ("psi_bias", 0.01),
        ("q_true", 0.1),
        ("q_lag", 0.05),
        ("q_bias", -0.002),
        ("h_true", 1000.0),
    ];
    /// The true values stepped after the start (psi across pi).
    const STEPPED: [(&str, f64); 4] = [
        ("vt_true", 155.0),
        ("psi_true", -3.1),
        ("q_true", -0.1),
        ("ax_true", 1.0),
    ];

    #[test]
    fn model_exchange_is_the_continuous_limit_of_the_co_simulation_step() {
        // the lag is exact in CS: RK4 of the ME derivative in steps of h/τ ≤ 0.02 is 1e-9 near
        let worst = checks::continuous_limit::<State>(&[], &LAGGED, &STEPPED, 1.0, 1e-2, 1e-3);
        println!("1 s of a step, CS in steps of 10 ms against RK4 of ME in 1 ms: {worst:.1e}");
        assert!(worst < 1e-9, "{worst}");
        assert!(worst > 0.0, "the lags moved");
        // ax has no lag: its output is the true value, its ME state (meaningless) held
        let (mut me, mut values) = (Sensors::new(), Values::start(Variables::ALL));
        me.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(true_vr(Channel::Ax), 2.0);
        me.compute_outputs(0.0, &mut values).unwrap();
        assert_eq!(measured(&values, Channel::Ax), 2.0);
    }

    #[test]
    fn the_directional_derivatives_are_exact_and_the_structure_holds_every_partial() {
        let x = std::array::from_fn(|i| 0.2 + 0.1 * i as f64);
        let u = std::array::from_fn(|i| 0.5 - 0.03 * i as f64);
        let worst = checks::largest_jacobian_difference(&State::default(), &x, &u);
        assert!(worst < 1e-8, "{worst}");
        checks::assert_structure_holds(&State::default(), &[(x, u)]);
    }
}
