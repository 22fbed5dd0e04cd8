//! The one controller FMU. A controller is its law (JSBSim's `FGFCSComponent`: every control
//! block one kind of thing with one interface): its gains, its inputs and outputs (groups of
//! variables), its state, how it starts and how it steps. [`Controller`] is that interface;
//! [`ControllerFmu`] makes any controller an FMU model ([`Model`]) and is written once:
//! initialization, the "was not initialized" refusal, the zero-length first step, the
//! outputs (all or none, refused when not finite), save and load with their checks.
//!
//! ```text
//! initialize  gains <- parameters (and resources)   state <- start(inputs)   outputs <- first step (zero length)
//! do_step     outputs <- step(gains, state, inputs, t, h)   on Err: state and outputs as they were
//! save/load   the state through its serde derives; load rebuilds the gains and checks the state
//! ```
//!
//! Model Exchange: a law whose integrators, washouts and lags are continuous states
//! implements [`Continuous`] beside [`Controller`]: its continuous states (to and from the
//! law's state), and, at its gains and its held discrete parts (an item being flown, a path
//! segment), one state-space function of its states and inputs to their derivatives and its
//! outputs ([`StateSpace`], written once over any [`crate::math::real::Real`]: the exact
//! directional derivatives and the ModelStructure come from its dual evaluation, through the
//! plants' [`StateSpaceMap`]). It says so with [`Controller::MODEL_EXCHANGE`]
//! (`Some(ModelExchange::of())`) and its description with [`controller_info`];
//! [`ControllerFmu`] forwards [`Model`]'s Model Exchange methods to it. The discrete parts
//! are held: the FMUs declare no event indicators, so (FMI 2.0.4 §3.1) their discrete
//! states keep, in Model Exchange, the values initialization gave them. The laws that do
//! not opt in stay Co-Simulation only (the default, `None`).
//!
//! ```text
//! ME  x <-> law's state (Continuous::states / set_states)
//!     der(x), y = law(gains, held)(x, u)        directional derivatives: the same in dual numbers
//! ```

use serde::{de::DeserializeOwned, Serialize};

use crate::blocks::plant::StateSpaceMap;
use crate::fmi::{Direction, Group, Log, Model, ModelInfo, Resources, Slot, Values};
use crate::math::state_space::StateSpace;

/// A control law as an FMU sees it, implemented by the law's state (its memory between
/// steps: integrators, filters, the item being flown), which is what an FMU state keeps
/// beyond the variables, through its serde derives; `Default` is the state of an instance
/// not yet initialized.
pub trait Controller: Clone + Default + Send + Serialize + DeserializeOwned + 'static {
    /// What the law is fixed with at initialization: its gains and limits from the
    /// parameters, and whatever else the parameters and the FMU's resources give (a path, a
    /// mission).
    type Gains: Clone + Send + 'static;
    /// The FMU's inputs, read at every step.
    type Inputs: Group;
    /// The FMU's outputs, written at every step.
    type Outputs: Group;

    /// The model's description and where the inputs and the outputs sit among its variables.
    const PORTS: Ports<Self::Inputs, Self::Outputs>;

    /// The gains from the parameters in `values` (and the FMU's `resources`), checked; `log`
    /// takes what is worth telling (where a scenario came from). Called at initialization
    /// and again when an FMU state is loaded (with a silent log).
    fn gains(values: &Values, resources: &Resources, log: &Log) -> Result<Self::Gains, String>;

    /// The state at `time`, the start, for the inputs `u`.
    fn start(gains: &Self::Gains, u: &Self::Inputs, time: f64) -> Self;

    /// Advances from the communication point `time` by `dt` with the inputs `u` held and
    /// returns the outputs at `time + dt`. `dt = 0` (the first step) gives the outputs that
    /// go with the inputs, nothing integrated. On `Err` the caller drops the state.
    fn step(
        &mut self,
        gains: &Self::Gains,
        u: &Self::Inputs,
        time: f64,
        dt: f64,
    ) -> Result<Self::Outputs, String>;

    /// The outputs at the start: the zero-length first step, unless the law says otherwise
    /// (a sampler takes its first sample there).
    fn first(
        &mut self,
        gains: &Self::Gains,
        u: &Self::Inputs,
        time: f64,
    ) -> Result<Self::Outputs, String> {
        self.step(gains, u, time, 0.0)
    }

    /// Refuses a loaded state the law cannot run from: a serialized state may come from
    /// anywhere, so every number must be finite (see [`finite`]) and every index in range.
    fn check(&self, gains: &Self::Gains) -> Result<(), String>;

    /// Model Exchange, for a law that implements [`Continuous`]: `Some(ModelExchange::of())`;
    /// `None` (the default): Co-Simulation only.
    const MODEL_EXCHANGE: Option<ModelExchange<Self>> = None;
}

/// Where a law plugs into its FMU: the model's description (identifier, variables, default
/// experiment) and the slots of the law's inputs and outputs among its variables.
pub struct Ports<I, O> {
    pub info: &'static ModelInfo,
    pub inputs: Slot<I>,
    pub outputs: Slot<O>,
}

impl<I, O> Ports<I, O> {
    pub const fn new(info: &'static ModelInfo, inputs: Slot<I>, outputs: Slot<O>) -> Self {
        Ports {
            info,
            inputs,
            outputs,
        }
    }
}

/// The continuous part of a law (Model Exchange) of `NX` states, `NU` inputs and `NY`
/// outputs (each named by its FMU variable): in its `STATES`, `INPUTS` and `OUTPUTS` order.
pub trait Continuous<const NX: usize, const NU: usize, const NY: usize>: Controller {
    /// The law's state-space function at its gains and its held discrete parts.
    type Law<'a>: StateSpace<NX, NU, NY>;

    /// The state-space function of the law in the state `self` (its discrete parts held)
    /// with `gains` at the inputs `u` (of which it takes those that are not Real, held, and
    /// checks those it refuses, naming them).
    fn law<'a>(&'a self, gains: &'a Self::Gains, u: &Self::Inputs)
        -> Result<Self::Law<'a>, String>;

    /// The continuous states, read from the law's state.
    fn states(&self) -> [f64; NX];

    /// The continuous states `x` into the law's state.
    fn set_states(&mut self, x: &[f64; NX]);

    /// Which derivatives and outputs depend on which states and inputs (`[unknown][known]`,
    /// as [`StateSpace::sparsity`] gives them at generic points): the ModelStructure.
    const STRUCTURE: fn() -> Vec<Vec<bool>>;
}

/// What [`ControllerFmu`] calls for Model Exchange: a law's [`Continuous`] part, its sizes
/// erased ([`ModelExchange::of`]).
pub struct ModelExchange<C: Controller> {
    states: fn(&C, &mut [f64]),
    set_states: fn(&mut C, &[f64]),
    #[allow(clippy::type_complexity)]
    derivatives: fn(&C, &C::Gains, &Values, &mut [f64]) -> Result<(), String>,
    write: fn(&C, &C::Gains, &mut Values) -> Result<(), String>,
    write_states: fn(&C, &mut Values),
    #[allow(clippy::type_complexity)]
    directional: fn(&C, &C::Gains, &Values, Direction, &mut [f64]) -> Result<(), String>,
}

impl<C: Controller> ModelExchange<C> {
    /// The Model Exchange of law `C`, through its [`Continuous`] part.
    pub const fn of<const NX: usize, const NU: usize, const NY: usize>() -> Self
    where
        C: Continuous<NX, NU, NY>,
    {
        ModelExchange {
            states: |c, x| x.copy_from_slice(&c.states()),
            set_states: |c, x| c.set_states(x.try_into().expect("the layer checked the length")),
            derivatives: |c, g, values, dx| {
                let law = c.law(g, &C::PORTS.inputs.read(values))?;
                dx.copy_from_slice(&map::<C, NX, NU, NY>().derivatives(&law, &c.states(), values));
                Ok(())
            },
            write: |c, g, values| {
                let law = c.law(g, &C::PORTS.inputs.read(values))?;
                map::<C, NX, NU, NY>().write_outputs(&law, &c.states(), values);
                Ok(())
            },
            write_states: |c, values| map::<C, NX, NU, NY>().write_states(&c.states(), values),
            directional: |c, g, values, direction, out| {
                let law = c.law(g, &C::PORTS.inputs.read(values))?;
                let map = map::<C, NX, NU, NY>();
                map.directional(&law, &c.states(), values, direction, out)
            },
        }
    }
}

/// The description of controller `C`'s FMU: `info` (identifier, what it is, its variables,
/// its default experiment) with Model Exchange beside Co-Simulation, its directional
/// derivatives exact and its ModelStructure its [`Continuous::STRUCTURE`].
pub const fn controller_info<C, const NX: usize, const NU: usize, const NY: usize>(
    info: ModelInfo,
) -> ModelInfo
where
    C: Continuous<NX, NU, NY>,
{
    info.with_state_space(|| map::<C, NX, NU, NY>().dependencies(&(C::STRUCTURE)()))
}

/// Where law `C`'s FMU variables sit in its continuous part's vectors, built at the first
/// use.
///
/// # Panics
/// If the description's continuous states are not the law's `STATES` or a name is no
/// variable: a bug in the law, found by its first test.
pub fn map<C, const NX: usize, const NU: usize, const NY: usize>() -> &'static StateSpaceMap
where
    C: Continuous<NX, NU, NY>,
{
    StateSpaceMap::shared::<C>(|| {
        StateSpaceMap::new(
            C::PORTS.info,
            &<C::Law<'static> as StateSpace<NX, NU, NY>>::STATES,
            &<C::Law<'static> as StateSpace<NX, NU, NY>>::INPUTS,
            &<C::Law<'static> as StateSpace<NX, NU, NY>>::OUTPUTS,
        )
    })
}

/// The names of a group's variables, for a law's [`StateSpace`] names.
pub use crate::fmi::declare::names_of;

/// Law `C`'s [`Controller::MODEL_EXCHANGE`] as a `'static` reference.
fn const_me<C: Controller>() -> Option<&'static ModelExchange<C>> {
    struct Holder<C: Controller>(std::marker::PhantomData<C>);
    impl<C: Controller> Holder<C> {
        const ME: &'static Option<ModelExchange<C>> = &C::MODEL_EXCHANGE;
    }
    Holder::<C>::ME.as_ref()
}

/// `Err` unless every number is finite: for [`Controller::check`].
pub fn finite<'a>(numbers: impl IntoIterator<Item = &'a f64>) -> Result<(), String> {
    if numbers.into_iter().any(|x| !x.is_finite()) {
        return Err("the saved state holds a non-finite number".into());
    }
    Ok(())
}

/// The FMU model of a controller `C`: the one implementation of [`Model`] for every
/// controller.
pub struct ControllerFmu<C: Controller> {
    /// `None` until initialized (or loaded).
    gains: Option<C::Gains>,
    state: C,
    resources: Resources,
}

impl<C: Controller> Clone for ControllerFmu<C> {
    fn clone(&self) -> Self {
        ControllerFmu {
            gains: self.gains.clone(),
            state: self.state.clone(),
            resources: self.resources.clone(),
        }
    }
}

impl<C: Controller> std::fmt::Debug for ControllerFmu<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let initialized = self.gains.is_some();
        write!(
            f,
            "{} (initialized: {initialized})",
            C::PORTS.info.identifier
        )
    }
}

impl<C: Controller> ControllerFmu<C> {
    /// The gains, once initialized.
    pub fn gains(&self) -> Option<&C::Gains> {
        self.gains.as_ref()
    }

    /// The law's state.
    pub fn state(&self) -> &C {
        &self.state
    }

    /// The gains, or `Err` before initialization.
    fn initialized(&self) -> Result<&C::Gains, String> {
        (self.gains.as_ref())
            .ok_or_else(|| format!("{} was not initialized", C::PORTS.info.identifier))
    }

    /// The law's Model Exchange, or `Err` for a law of Co-Simulation only.
    fn model_exchange(&self) -> Result<&'static ModelExchange<C>, String> {
        const_me::<C>().ok_or_else(|| "this FMU implements Co-Simulation only".into())
    }

    /// One step of the law, all or nothing: on `Err` (an input it refuses, outputs that are
    /// not finite) neither the state nor the values change.
    fn advance(
        &mut self,
        values: &mut Values,
        law: impl FnOnce(&mut C, &C::Gains, &C::Inputs) -> Result<C::Outputs, String>,
    ) -> Result<(), String> {
        let gains = self
            .gains
            .as_ref()
            .ok_or_else(|| format!("{} was not initialized", C::PORTS.info.identifier))?;
        let mut state = self.state.clone();
        let outputs = law(&mut state, gains, &C::PORTS.inputs.read(values))?;
        C::PORTS.outputs.write_finite(values, &outputs)?;
        if let Some(me) = const_me::<C>() {
            (me.write_states)(&state, values);
        }
        self.state = state;
        Ok(())
    }
}

impl<C: Controller> Model for ControllerFmu<C> {
    type Saved = C;

    fn info() -> &'static ModelInfo {
        C::PORTS.info
    }

    fn new() -> Self {
        Self::with_resources(&Resources::none())
    }

    fn with_resources(resources: &Resources) -> Self {
        ControllerFmu {
            gains: None,
            state: C::default(),
            resources: resources.clone(),
        }
    }

    fn initialize(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let gains = C::gains(values, &self.resources, log)?;
        let mut started = ControllerFmu::<C> {
            state: C::start(&gains, &C::PORTS.inputs.read(values), time),
            gains: Some(gains),
            resources: self.resources.clone(),
        };
        started.advance(values, |s, g, u| s.first(g, u, time))?;
        *self = started;
        Ok(())
    }

    fn do_step(&mut self, time: f64, dt: f64, values: &mut Values) -> Result<(), String> {
        self.advance(values, |s, g, u| s.step(g, u, time, dt))
    }

    fn save(&self) -> C {
        self.state.clone()
    }

    fn load(&mut self, saved: C, values: &Values) -> Result<(), String> {
        let gains = C::gains(values, &self.resources, &Log::silent())?;
        saved.check(&gains)?;
        self.gains = Some(gains);
        self.state = saved;
        Ok(())
    }

    fn check_model_exchange(&self, _values: &Values) -> Result<(), String> {
        self.model_exchange().map(|_| ())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        let me = const_me::<C>().expect("the layer calls it only in a Model Exchange FMU");
        (me.states)(&self.state, x);
    }

    fn set_continuous_states(&mut self, x: &[f64], _values: &Values) -> Result<(), String> {
        let me = self.model_exchange()?;
        (me.set_states)(&mut self.state, x);
        Ok(())
    }

    fn derivatives(&self, _time: f64, values: &Values, dx: &mut [f64]) -> Result<(), String> {
        let me = self.model_exchange()?;
        (me.derivatives)(&self.state, self.initialized()?, values, dx)
    }

    fn compute_outputs(&self, _time: f64, values: &mut Values) -> Result<(), String> {
        let me = self.model_exchange()?;
        (me.write)(&self.state, self.initialized()?, values)
    }

    /// Exact, by forward-mode automatic differentiation of the law's continuous part, at its
    /// held discrete parts; in Co-Simulation the same partials at the current state.
    fn directional_derivative(
        &self,
        values: &Values,
        direction: Direction,
    ) -> Result<Vec<f64>, String> {
        let me = self.model_exchange()?;
        let mut along = vec![0.0; direction.unknowns.len()];
        (me.directional)(
            &self.state,
            self.initialized()?,
            values,
            direction,
            &mut along,
        )?;
        Ok(along)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    crate::variables! {
        /// The gain.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct TestGains {
            /// Rate per unit of input
            gain: f64 = parameter("1/s", 2.0).range(0.0, 10.0),
        }
        /// The input.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct TestInputs {
            /// What is integrated
            u: f64 = input("1", 1.0),
        }
        /// The output.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct TestOutputs {
            /// The integral
            y: f64 = output("1"),
        }
    }

    crate::model_variables! {
        /// The test integrator's variables.
        pub const VARIABLES: Variables {
            gains: TestGains,
            inputs: TestInputs,
            outputs: TestOutputs,
        }
    }

    static INFO: ModelInfo =
        ModelInfo::new("Integral", "y' = gain u", Variables::ALL, (0.0, 1.0, 0.1));

    /// y' = gain·u, refusing an input above 100 and starting at the input.
    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    struct Integral(f64);

    impl Controller for Integral {
        type Gains = TestGains;
        type Inputs = TestInputs;
        type Outputs = TestOutputs;
        const PORTS: Ports<TestInputs, TestOutputs> =
            Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

        fn gains(values: &Values, _: &Resources, _: &Log) -> Result<TestGains, String> {
            Ok(VARIABLES.gains.read(values))
        }
        fn start(_: &TestGains, u: &TestInputs, _time: f64) -> Self {
            Integral(u.u)
        }
        fn step(
            &mut self,
            g: &TestGains,
            u: &TestInputs,
            _: f64,
            dt: f64,
        ) -> Result<TestOutputs, String> {
            if u.u > 100.0 {
                return Err("u is above 100".into());
            }
            self.0 += g.gain * u.u * dt;
            Ok(TestOutputs { y: self.0 })
        }
        fn check(&self, _: &TestGains) -> Result<(), String> {
            finite([&self.0])
        }
    }

    fn y(values: &Values) -> f64 {
        values.real(VARIABLES.outputs.vr(TestOutputs::y))
    }

    #[test]
    fn a_step_before_initialization_is_refused() {
        let mut values = Values::start(Variables::ALL);
        let e = ControllerFmu::<Integral>::new()
            .do_step(0.0, 0.1, &mut values)
            .unwrap_err();
        assert_eq!(e, "Integral was not initialized");
    }

    #[test]
    fn initialization_is_the_start_and_a_zero_length_step() {
        let mut values = Values::start(Variables::ALL);
        let mut model = ControllerFmu::<Integral>::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!((model.state().0, y(&values)), (1.0, 1.0));
        model.do_step(0.0, 0.5, &mut values).unwrap();
        assert_eq!(y(&values), 2.0);
    }

    #[test]
    fn a_refused_step_changes_neither_the_state_nor_the_outputs() {
        let mut values = Values::start(Variables::ALL);
        let mut model = ControllerFmu::<Integral>::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(TestInputs::u), 1000.0);
        let before = values.clone();
        assert!(model.do_step(0.0, 0.5, &mut values).is_err());
        assert_eq!((model.state().0, &values), (1.0, &before));
        // and outputs that are not finite are refused the same way
        values.set_real(VARIABLES.inputs.vr(TestInputs::u), 100.0);
        assert!(model.do_step(0.0, 1e308, &mut values).is_err());
        assert_eq!(model.state().0, 1.0);
    }

    #[test]
    fn a_loaded_state_is_checked_and_brings_its_gains() {
        let values = Values::start(Variables::ALL);
        let mut model = ControllerFmu::<Integral>::new();
        assert!(model.load(Integral(f64::NAN), &values).is_err());
        assert!(model.gains().is_none());
        model.load(Integral(3.0), &values).unwrap();
        assert_eq!(model.gains().map(|g| g.gain), Some(2.0));
        assert_eq!(model.save(), Integral(3.0));
    }
}

/// Checks of a law's Model Exchange, for its tests.
#[cfg(test)]
pub(crate) mod checks {
    use super::*;
    use crate::math::state_space::checks::{
        assert_directional_is_the_jacobian_times_the_direction, largest_difference,
    };

    /// The law `C` at the parameters' start values and the inputs `inputs` (names and
    /// values, the others at their start) after initialization.
    fn initialized<C: Controller>(
        strings: &[(&str, &str)],
        inputs: &[(&str, f64)],
    ) -> (ControllerFmu<C>, Values) {
        let mut values = Values::start(C::PORTS.info.variables);
        for &(name, v) in strings {
            values.set_string(
                C::PORTS.info.variable(name).expect("a parameter").0 as u32,
                v,
            );
        }
        for &(name, v) in inputs {
            values.set_real(C::PORTS.info.variable(name).expect("an input").0 as u32, v);
        }
        let mut model = ControllerFmu::<C>::with_resources(&Resources::none());
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        (model, values)
    }

    /// The outputs and states of a run of `seconds` from the start at `inputs` (the String
    /// parameters `strings` set first: a mission, a path), with those
    /// and then `then` held (a step after the start): Co-Simulation in
    /// steps of `cs_step`, and RK4 in steps of `me_step` of the Model Exchange derivatives;
    /// returns the largest difference of an output or a state (modulo 2π), relative to the
    /// larger of 1 and the value.
    pub fn continuous_limit<C: Controller>(
        strings: &[(&str, &str)],
        inputs: &[(&str, f64)],
        then: &[(&str, f64)],
        seconds: f64,
        cs_step: f64,
        me_step: f64,
    ) -> f64 {
        let set = |values: &mut Values| {
            for &(name, v) in then {
                values.set_real(C::PORTS.info.variable(name).expect("an input").0 as u32, v);
            }
        };
        let (mut cs, mut cs_values) = initialized::<C>(strings, inputs);
        set(&mut cs_values);
        let n = (seconds / cs_step).round() as usize;
        for k in 0..n {
            cs.do_step(k as f64 * cs_step, cs_step, &mut cs_values)
                .unwrap();
        }
        let (mut me, mut values) = initialized::<C>(strings, inputs);
        set(&mut values);
        let nx = C::PORTS.info.continuous_states().len();
        let mut x = vec![0.0; nx];
        me.continuous_states(&mut x);
        let mut f = |x: &[f64]| {
            me.set_continuous_states(x, &values).unwrap();
            let mut dx = vec![0.0; nx];
            me.derivatives(0.0, &values, &mut dx).unwrap();
            dx
        };
        let axpy = |x: &[f64], a: f64, d: &[f64]| -> Vec<f64> {
            x.iter().zip(d).map(|(x, d)| x + a * d).collect()
        };
        for _ in 0..(seconds / me_step).round() as usize {
            let k1 = f(&x);
            let k2 = f(&axpy(&x, me_step / 2.0, &k1));
            let k3 = f(&axpy(&x, me_step / 2.0, &k2));
            let k4 = f(&axpy(&x, me_step, &k3));
            for i in 0..nx {
                x[i] += me_step / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        me.set_continuous_states(&x, &values).unwrap();
        me.compute_outputs(seconds, &mut values).unwrap();
        let compared = (C::PORTS.info.variables.iter().enumerate())
            .filter(|(vr, v)| {
                v.causality == crate::fmi::Causality::Output || C::PORTS.info.is_state(*vr)
            })
            .filter(|(_, v)| matches!(v.start, crate::fmi::Start::Real(_)))
            .map(|(vr, _)| vr as u32);
        let (mut worst, mut at) = (0.0f64, 0);
        for vr in compared {
            let (a, b) = (values.real(vr), cs_values.real(vr));
            // a state modulo 2π: a wrapped angle's CS state is wrapped, its ME state continuous
            let d = if C::PORTS.info.is_state(vr as usize) {
                crate::math::attitude::wrap_pi(a - b).abs() / b.abs().max(1.0)
            } else {
                (a - b).abs() / b.abs().max(1.0)
            };
            if d > worst {
                (worst, at) = (d, vr);
            }
        }
        println!(
            "largest difference {worst:.1e} at {}",
            C::PORTS.info.variables[at as usize].name
        );
        worst
    }

    /// The exact Jacobian of law `C`'s continuous part at the state `x` and the inputs `u`
    /// (the gains at their start values, `held` the law's discrete parts) against central
    /// differences with steps of 1e-6 (relative to 1 and the value): the largest relative
    /// difference; and the directional derivative against the Jacobian times a direction.
    pub fn largest_jacobian_difference<C, const NX: usize, const NU: usize, const NY: usize>(
        held: &C,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> f64
    where
        C: Continuous<NX, NU, NY>,
    {
        let values = Values::start(C::PORTS.info.variables);
        let gains = C::gains(&values, &Resources::none(), &Log::silent()).unwrap();
        let law = held.law(&gains, &C::PORTS.inputs.read(&values)).unwrap();
        assert_directional_is_the_jacobian_times_the_direction(&law, x, u);
        let step = |v: &f64| 1e-6 * v.abs().max(1.0);
        largest_difference(
            &law,
            (x, u),
            (&x.map(|v| step(&v)), &u.map(|v| step(&v))),
            |_, _| true,
        )
    }

    /// Every non-zero partial of law `C`'s continuous part at the states and inputs `points`
    /// is one its [`Continuous::STRUCTURE`] declares; returns how many points were checked.
    pub fn assert_structure_holds<C, const NX: usize, const NU: usize, const NY: usize>(
        held: &C,
        points: &[([f64; NX], [f64; NU])],
    ) where
        C: Continuous<NX, NU, NY>,
    {
        let values = Values::start(C::PORTS.info.variables);
        let gains = C::gains(&values, &Resources::none(), &Log::silent()).unwrap();
        let law = held.law(&gains, &C::PORTS.inputs.read(&values)).unwrap();
        let declared = (C::STRUCTURE)();
        let found = law.sparsity(points);
        for (i, (d, f)) in declared.iter().zip(&found).enumerate() {
            for (j, (d, f)) in d.iter().zip(f).enumerate() {
                assert!(
                    d | !f,
                    "{} is not declared",
                    <C::Law<'_> as StateSpace<NX, NU, NY>>::entry_name(i, j)
                );
            }
        }
    }
}
