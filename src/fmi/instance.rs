//! What an instance is in every FMI version: the model, the values of its variables, time,
//! and the calls whose result does not depend on the version's state machine. The state
//! machine ([`super::machine::Machine`], as `fmi2::Instance` and `fmi3::Instance`) wraps it,
//! checks the call order and turns an `Err` into its status and a logged message naming the
//! function.

use serde::{Deserialize, Serialize};

use super::log::Log;
use super::model::{Direction, Model};
use super::resources::Resources;
use super::values::{check_set, check_value, SetPhase, Value, Values};
use super::variable::{Causality, Start, Variable};

/// The model and its values. A call that returns `Err` leaves them as they were, unless its
/// documentation says otherwise.
pub struct Instance<M: Model> {
    pub log: Log,
    state: State<M>,
    /// Where the FMU's files are, for the model (a reset makes the model anew with them).
    resources: Resources,
}

/// What an FMU state saves of an [`Instance`]: everything that makes up its simulation state.
#[derive(Clone)]
pub struct State<M> {
    start_time: f64,
    time: f64,
    values: Values,
    /// A value was set before the start since the model last initialized.
    dirty: bool,
    /// Model Exchange: a state, an input or the time was set since the outputs were last
    /// computed (they are computed again before one is read).
    stale: bool,
    model: M,
}

/// What a serialized FMU state holds of a [`State`]: the instance's part and what the model
/// saves (postcard writes a struct as its fields in order, so a version's payload may hold it
/// as a field).
#[derive(Serialize, Deserialize)]
pub struct Saved<S> {
    start_time: f64,
    time: f64,
    dirty: bool,
    stale: bool,
    values: Vec<Value>,
    model: S,
}

impl<M: Model> Instance<M> {
    pub fn new(log: Log, resources: Resources) -> Self {
        Instance {
            log,
            state: State::start(&resources),
            resources,
        }
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    pub fn values(&self) -> &Values {
        &self.state.values
    }

    pub fn model(&self) -> &M {
        &self.state.model
    }

    /// The start values, a new model, time 0 (fmi2Reset).
    pub fn reset(&mut self) {
        self.state = State::start(&self.resources);
    }

    /// The experiment starts at `start` and ends at `stop`, if given (both checked).
    pub fn set_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not a finite number"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return Err(format!("stopTime = {stop} is before startTime = {start}"));
            }
        }
        self.state.start_time = start;
        self.state.time = start;
        Ok(())
    }

    /// Initialization begins: time goes back to the start time and the model initializes
    /// before an output is read.
    pub fn begin_initialization(&mut self) {
        self.state.time = self.state.start_time;
        self.state.dirty = true;
    }

    /// Initializes the model if a value was set since it last did, so that the outputs
    /// follow the values set so far.
    pub fn initialize(&mut self) -> Result<(), String> {
        let s = &mut self.state;
        if !s.dirty {
            return Ok(());
        }
        let mut model = s.model.clone();
        let mut values = s.values.clone();
        model
            .initialize(s.time, &mut values, &self.log)
            .and_then(|()| finite_outputs::<M>(&values))
            .map_err(|message| format!("initialization failed: {message}"))?;
        s.model = model;
        s.values = values;
        s.dirty = false;
        s.stale = false;
        Ok(())
    }

    /// Model Exchange: the outputs computed again from the current states, inputs and time
    /// when one of them changed.
    pub fn update_outputs(&mut self) -> Result<(), String> {
        let s = &mut self.state;
        if !s.stale {
            return Ok(());
        }
        let mut values = s.values.clone();
        s.model
            .compute_outputs(s.time, &mut values)
            .and_then(|()| finite_outputs::<M>(&values))
            .map_err(|message| {
                format!("at t = {} s the model is not defined: {message}", s.time)
            })?;
        s.values = values;
        s.stale = false;
        Ok(())
    }

    /// Reads the values at `vrs`; `read` turns each into the C value or says the type is
    /// wrong.
    pub fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        mut read: impl FnMut(&Value) -> Option<T>,
    ) -> Result<(), String> {
        let variables = M::info().variables;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let Some(value) = self.state.values.get(*vr as usize) else {
                return Err(format!(
                    "value reference {vr} does not exist (this FMU has 0..{})",
                    variables.len() - 1
                ));
            };
            match read(value) {
                Some(v) => *slot = v,
                None => {
                    let v = &variables[*vr as usize];
                    return Err(format!(
                        "{} (value reference {vr}) is a {}",
                        v.name,
                        v.start.type_name()
                    ));
                }
            }
        }
        Ok(())
    }

    /// Writes `values` at `vrs`, each checked by [`check_set`] and then by `allowed` (what
    /// the version's current mode allows) before any is stored, so a refused call changes
    /// nothing.
    pub fn set(
        &mut self,
        vrs: &[u32],
        values: Vec<Value>,
        phase: SetPhase,
        allowed: impl Fn(&Variable) -> Result<(), String>,
    ) -> Result<(), String> {
        let variables = M::info().variables;
        for (vr, value) in vrs.iter().zip(&values) {
            check_set(variables, *vr, value, phase)?;
            allowed(&variables[*vr as usize])?;
        }
        for (vr, value) in vrs.iter().zip(values) {
            self.state.values.store(*vr as usize, value);
        }
        Ok(())
    }

    /// A parameter or an input was set before the start: the model initializes again before
    /// an output is read.
    pub fn invalidate_initialization(&mut self) {
        self.state.dirty = true;
    }

    /// Model Exchange: a state, an input or the time changed: the outputs are computed again
    /// before one is read.
    pub fn invalidate_outputs(&mut self) {
        self.state.stale = true;
    }

    /// Checks the arguments of a Co-Simulation step from `current` by `step`.
    pub fn check_step(&self, current: f64, step: f64) -> Result<(), String> {
        if !step.is_finite() || step <= 0.0 {
            return Err(format!(
                "communicationStepSize = {step}; it must be a finite number > 0"
            ));
        }
        let time = self.state.time;
        let tolerance = 1e-9 * time.abs().max(1.0);
        if !current.is_finite() || (current - time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {current} is not this FMU's time {time}"
            ));
        }
        Ok(())
    }

    /// The model's step (arguments checked by [`Instance::check_step`]). On `Err` the values
    /// may be partly written: the version's state machine enters its error state.
    /// Returns what the model found wrong without failing ([`Model::take_warnings`]), for the
    /// version to log as warnings.
    pub fn do_step(&mut self, current: f64, step: f64) -> Result<Vec<String>, String> {
        let s = &mut self.state;
        s.model
            .do_step(current, step, &mut s.values)
            .and_then(|()| finite_outputs::<M>(&s.values))
            .map_err(|message| format!("step from t = {current} s failed: {message}"))?;
        s.time = current + step;
        Ok(s.model.take_warnings())
    }

    // Model Exchange: the continuous states, their derivatives and the directional
    // derivatives. Array lengths are the version's to check (its arguments have its names).

    /// The number of continuous states.
    pub fn state_count(&self) -> usize {
        M::info().continuous_states().len()
    }

    /// Model Exchange's time (checked finite).
    pub fn set_time(&mut self, time: f64) -> Result<(), String> {
        if !time.is_finite() {
            return Err(format!("time = {time} is not a finite number"));
        }
        self.state.time = time;
        self.state.stale = true;
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        let info = M::info();
        if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            let name = info.variables[info.continuous_states()[i].0].name;
            return Err(format!("x[{i}] ({name}) = {v} is not a finite number"));
        }
        let s = &mut self.state;
        let mut model = s.model.clone();
        model.set_continuous_states(x, &s.values)?;
        s.model = model;
        s.stale = true;
        Ok(())
    }

    pub fn continuous_states(&self, x: &mut [f64]) {
        self.state.model.continuous_states(x);
    }

    /// The derivatives of the continuous states, checked finite.
    pub fn derivatives(&self, dx: &mut [f64]) -> Result<(), String> {
        let s = &self.state;
        s.model
            .derivatives(s.time, &s.values, dx)
            .and_then(|()| match dx.iter().position(|d| !d.is_finite()) {
                None => Ok(()),
                Some(i) => {
                    let info = M::info();
                    let der = info.variables[info.continuous_states()[i].1].name;
                    Err(format!("{der} = {} is not finite", dx[i]))
                }
            })
            .map_err(|message| format!("at t = {} s the model is not defined: {message}", s.time))
    }

    pub fn nominals(&self, out: &mut [f64]) {
        for (slot, nominal) in out.iter_mut().zip(M::info().nominals()) {
            *slot = nominal;
        }
    }

    /// Checks the references and the seed of a directional derivative: unknowns are
    /// derivatives or outputs, knowns continuous states or Real inputs (FMI 2.0.4 §3.2.1),
    /// the seed finite; and that the model provides them.
    pub fn check_directional(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<(), String> {
        let info = M::info();
        if !info.provides_directional_derivative {
            return Err(
                "not provided by this FMU (providesDirectionalDerivative = false)".to_string(),
            );
        }
        let name = |vr: u32| info.variables.get(vr as usize).map(|v| v.name);
        for &vr in unknowns {
            let ok = (info.variables.get(vr as usize)).is_some_and(|v| {
                v.causality == Causality::Output || info.is_derivative(vr as usize)
            });
            if !ok {
                return Err(format!(
                    "unknown {vr} ({}) is neither a state derivative nor an output",
                    name(vr).unwrap_or("no such variable")
                ));
            }
        }
        for &vr in knowns {
            let ok = (info.variables.get(vr as usize)).is_some_and(|v| {
                info.is_state(vr as usize)
                    || (v.causality == Causality::Input && matches!(v.start, Start::Real(_)))
            });
            if !ok {
                return Err(format!(
                    "known {vr} ({}) is neither a continuous state nor a Real input",
                    name(vr).unwrap_or("no such variable")
                ));
            }
        }
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(format!("dvKnown holds {v}, not a finite number"));
        }
        Ok(())
    }

    /// The model's directional derivative (arguments checked by
    /// [`Instance::check_directional`]).
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let s = &self.state;
        let direction = Direction {
            time: s.time,
            unknowns,
            knowns,
            seed,
        };
        let along = s.model.directional_derivative(&s.values, direction)?;
        if let Some((i, v)) = along.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            let name = M::info().variables[unknowns[i] as usize].name;
            return Err(format!(
                "the derivative of {name} is {v} here: not defined at this point (e.g. an angle of a zero air velocity)"
            ));
        }
        out.copy_from_slice(&along);
        Ok(())
    }

    // FMU states.

    pub fn snapshot(&self) -> State<M> {
        self.state.clone()
    }

    pub fn restore(&mut self, state: &State<M>) {
        self.state = state.clone();
    }

    /// The state `saved` holds, checked as a set is: a state is not trusted more.
    pub fn load(&self, saved: Saved<M::Saved>) -> Result<State<M>, String> {
        let info = M::info();
        if !saved.start_time.is_finite() || !saved.time.is_finite() {
            return Err("the state's time is not a finite number".into());
        }
        if saved.values.len() != info.variables.len() {
            return Err(format!(
                "the state has {} variables; this FMU has {}",
                saved.values.len(),
                info.variables.len()
            ));
        }
        for (v, value) in info.variables.iter().zip(&saved.values) {
            if value.type_name() != v.start.type_name() {
                return Err(format!(
                    "{} holds a {}, not a {}",
                    v.name,
                    value.type_name(),
                    v.start.type_name()
                ));
            }
            // What an importer could set is checked as a set is.
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                check_value(v, value).map_err(|e| format!("in the state, {e}"))?;
            }
        }
        let mut values = Values::start(info.variables);
        values.replace(saved.values);
        let mut model = M::with_resources(&self.resources);
        model.load(saved.model, &values)?;
        Ok(State {
            start_time: saved.start_time,
            time: saved.time,
            values,
            dirty: saved.dirty,
            stale: saved.stale,
            model,
        })
    }
}

impl<M: Model> State<M> {
    /// What a serialized state holds of this one.
    pub fn saved(&self) -> Saved<M::Saved> {
        Saved {
            start_time: self.start_time,
            time: self.time,
            dirty: self.dirty,
            stale: self.stale,
            values: self.values.items().to_vec(),
            model: self.model.save(),
        }
    }

    fn start(resources: &Resources) -> Self {
        State {
            start_time: 0.0,
            time: 0.0,
            values: Values::start(M::info().variables),
            dirty: true,
            stale: false,
            model: M::with_resources(resources),
        }
    }
}

/// Refuses computed values that are not finite, naming the first: results that make no sense
/// (parameters or inputs beyond any flight's range) are never passed on as numbers.
fn finite_outputs<M: Model>(values: &Values) -> Result<(), String> {
    let computed = |v: &Variable| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Local
        )
    };
    match M::info()
        .variables
        .iter()
        .zip(values.items())
        .find(|(v, value)| matches!(value, Value::Real(r) if !r.is_finite()) && computed(v))
    {
        Some((v, Value::Real(r))) => Err(format!(
            "the output {} = {r} is not finite (parameters or inputs out of any flight's range)",
            v.name
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::fmi::declare::{input, output, parameter};
    use crate::fmi::ModelInfo;

    /// y = gain · u; an initialization with gain 0 fails. Co-Simulation only.
    #[derive(Clone)]
    pub(crate) struct Gain;

    static VARIABLES: [Variable; 3] = [
        parameter("1", 2.0)
            .range(0.0, 10.0)
            .named("gain", "the gain"),
        input("1", 1.0).named("u", "the input"),
        output("1").named("y", "gain · u"),
    ];
    static INFO: ModelInfo = ModelInfo::new("Gain", "y = gain u", &VARIABLES, (0.0, 1.0, 0.1));

    impl Model for Gain {
        type Saved = ();
        fn info() -> &'static ModelInfo {
            &INFO
        }
        fn new() -> Self {
            Gain
        }
        fn initialize(&mut self, _: f64, values: &mut Values, _: &Log) -> Result<(), String> {
            if values.real(0u32) == 0.0 {
                return Err("gain 0".into());
            }
            self.do_step(0.0, 0.0, values)
        }
        fn do_step(&mut self, _: f64, _: f64, values: &mut Values) -> Result<(), String> {
            values.set_real(2u32, values.real(0u32) * values.real(1u32));
            Ok(())
        }
        fn save(&self) {}
        fn load(&mut self, _: (), _: &Values) -> Result<(), String> {
            Ok(())
        }
    }

    fn instance() -> Instance<Gain> {
        Instance::new(Log::silent(), Resources::none())
    }

    fn everything(_: &Variable) -> Result<(), String> {
        Ok(())
    }

    #[test]
    fn a_set_with_one_bad_value_stores_none_of_them() {
        let mut i = instance();
        let set = [Value::Real(3.0), Value::Real(20.0)];
        let err = (i.set(&[1, 0], set.to_vec(), SetPhase::BeforeStart, everything)).unwrap_err();
        assert!(
            err.contains("gain = 20") && err.contains("[0, 10]"),
            "{err}"
        );
        assert_eq!(i.values(), &Values::start(&VARIABLES));
    }

    #[test]
    fn what_the_version_does_not_allow_is_refused_before_anything_is_stored() {
        let mut i = instance();
        let no_inputs = |v: &Variable| match v.causality {
            Causality::Input => Err(format!("{} not now", v.name)),
            _ => Ok(()),
        };
        let set = vec![Value::Real(3.0), Value::Real(4.0)];
        let err = (i.set(&[0, 1], set, SetPhase::BeforeStart, no_inputs)).unwrap_err();
        assert_eq!(err, "u not now");
        assert_eq!(i.values().real(0u32), 2.0);
    }

    #[test]
    fn a_failed_initialization_changes_nothing_and_is_tried_again() {
        let mut i = instance();
        let zero = vec![Value::Real(0.0)];
        i.set(&[0], zero, SetPhase::BeforeStart, everything)
            .unwrap();
        let before = i.values().clone();
        let err = i.initialize().unwrap_err();
        assert_eq!(err, "initialization failed: gain 0");
        assert_eq!(i.values(), &before);
        let three = vec![Value::Real(3.0)];
        i.set(&[0], three, SetPhase::BeforeStart, everything)
            .unwrap();
        i.invalidate_initialization();
        i.initialize().unwrap();
        assert_eq!(i.values().real(2u32), 3.0);
    }

    #[test]
    fn a_saved_state_loads_back_and_one_out_of_range_is_refused() {
        let mut i = instance();
        i.set_experiment(1.5, None).unwrap();
        i.initialize().unwrap();
        let state = i.load(i.snapshot().saved()).unwrap();
        assert_eq!((state.time, &state.values), (1.5, i.values()));
        let mut bad = i.snapshot().saved();
        bad.values[0] = Value::Real(11.0);
        let err = i.load(bad).err().unwrap();
        assert!(err.starts_with("in the state, gain = 11"), "{err}");
    }
}
