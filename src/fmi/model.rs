//! What a model implements to become an FMU. The model never sees a raw pointer or an FMI
//! status; the layer never knows physics.

use serde::{de::DeserializeOwned, Serialize};

use super::info::ModelInfo;
use super::log::Log;
use super::resources::Resources;
use super::values::Values;

/// A model of the layer. Every model implements Co-Simulation (initialize, do_step, save,
/// load); a model that also implements Model Exchange (its [`ModelInfo`] says so, and it
/// declares a `der(x)` variable per continuous state) implements the methods after
/// [`Model::load`] as well.
pub trait Model: Clone + Send + Sized + 'static {
    /// What the model keeps beyond its variables (integrator states, timers, ...), saved in an
    /// FMU state through its serde derives.
    type Saved: Serialize + DeserializeOwned;

    /// The model's description: identifier, variables, default experiment.
    fn info() -> &'static ModelInfo;

    /// A new model in its start state (at fmi2Instantiate and fmi2Reset).
    fn new() -> Self;

    /// A new model of an instance whose FMU's files are in `resources` (from fmi2Instantiate's
    /// fmuResourceLocation; fmi2Reset and a deserialized state keep it). Only a model that
    /// reads files needs more than [`Model::new`].
    fn with_resources(resources: &Resources) -> Self {
        let _ = resources;
        Self::new()
    }

    /// Computes what the parameters and the inputs' start values fix (the initial state, a
    /// trim) and writes every output. Called during initialization mode whenever a value was
    /// set since the last call and an output is read, and at fmi2ExitInitializationMode.
    fn initialize(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), String>;

    /// Advances from `time` by `step` with the inputs in `values` held, then writes the
    /// outputs. On `Err` the model and the values must be left as they were before the call.
    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String>;

    /// What the last [`Model::do_step`] found wrong without failing (a limit of the flight
    /// envelope left): the layer takes them after each step and logs each as a warning
    /// (category logStatusWarning).
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// The model's internal state (what is not in `values`) for an FMU state.
    fn save(&self) -> Self::Saved;

    /// Takes back what [`Model::save`] gave, with `values` already restored (so that what the
    /// model derives from its parameters can be rebuilt). A serialized state may come from
    /// anywhere: check it (finite numbers, indices in range), never trust it.
    fn load(&mut self, saved: Self::Saved, values: &Values) -> Result<(), String>;

    // Model Exchange: only for a model whose description says so
    // ([`ModelInfo::with_model_exchange`]); the layer never calls these otherwise. The state
    // vector `x` has [`ModelInfo::continuous_states`]`().len()` numbers, in the order of the
    // model's `der(...)` variables; the layer checks every length and that what it passes in
    // is finite. Time is the importer's (fmi2SetTime); an autonomous model may ignore it.

    /// Refuses, at fmi2ExitInitializationMode of a Model Exchange instance, what Co-Simulation
    /// allows and Model Exchange does not (the instance stays in initialization mode).
    fn check_model_exchange(&self, values: &Values) -> Result<(), String> {
        let _ = values;
        Ok(())
    }

    /// Writes the current continuous states into `x`: after initialization the initial (for
    /// a trim, the trimmed) state, then what [`Model::set_continuous_states`] last took.
    fn continuous_states(&self, x: &mut [f64]) {
        let _ = x;
        unreachable!("a Co-Simulation-only model has no continuous states")
    }

    /// Takes the continuous states from the importer's integrator. `Err` (a state the model
    /// cannot even hold, such as a zero attitude quaternion) leaves the model unchanged.
    fn set_continuous_states(&mut self, x: &[f64], values: &Values) -> Result<(), String> {
        let _ = (x, values);
        Err("this FMU implements Co-Simulation only".into())
    }

    /// The derivatives `dx` of the continuous states at `time`, the current states and the
    /// inputs in `values`: the same derivative function the model integrates in
    /// Co-Simulation. `Err` where the model is not defined (the importer gets fmi2Discard and
    /// can retry with a shorter step).
    fn derivatives(&self, time: f64, values: &Values, dx: &mut [f64]) -> Result<(), String> {
        let _ = (time, values, dx);
        Err("this FMU implements Co-Simulation only".into())
    }

    /// Writes every output, and every local (the states that are not outputs and the
    /// `der(...)` variables), computed from the current states and the inputs in `values`
    /// at `time` (Model Exchange; in Co-Simulation [`Model::do_step`] writes them). On `Err`
    /// (as for [`Model::derivatives`]) `values` may be partly written: the layer computes
    /// them again before they are read.
    fn compute_outputs(&self, time: f64, values: &mut Values) -> Result<(), String> {
        let _ = (time, values);
        Err("this FMU implements Co-Simulation only".into())
    }

    /// The directional derivative (fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative),
    /// only for a model whose description says it provides them
    /// ([`ModelInfo::with_directional_derivative`]): `Σ_j ∂unknowns[i]/∂knowns[j] · seed[j]`
    /// for each unknown `i` of `direction`, at its time, the current continuous states and
    /// the inputs in `values`, with the outputs and derivatives as
    /// [`Model::compute_outputs`] and [`Model::derivatives`] compute them (Model Exchange's
    /// equations: outputs depend on the states and directly on the inputs they declare;
    /// the Co-Simulation instance answers with the same partials).
    ///
    /// The layer has checked, before calling: every value reference of `unknowns` is a
    /// `der(...)` variable or an output, every one of `knowns` a continuous state or a Real
    /// input (FMI 2.0.4 §3.2.1), `seed.len() == knowns.len()`, the seed finite, and the
    /// instance initialized; after, that every number is finite. `Err` is reported as an
    /// error status with its message.
    fn directional_derivative(&self, values: &Values, d: Direction) -> Result<Vec<f64>, String> {
        let _ = (values, d);
        Err("not provided by this FMU (providesDirectionalDerivative = false)".into())
    }
}

/// A directional derivative asked for: `Σ_j ∂unknowns[i]/∂knowns[j] · seed[j]` for each
/// unknown `i` at `time`, by value reference (the seed one per known).
#[derive(Clone, Copy, Debug)]
pub struct Direction<'a> {
    pub time: f64,
    pub unknowns: &'a [u32],
    pub knowns: &'a [u32],
    pub seed: &'a [f64],
}
