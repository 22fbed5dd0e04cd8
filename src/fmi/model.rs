//! What a model implements to become an FMU. The model never sees a raw pointer or an FMI
//! status; the layer never knows physics.

use serde::{de::DeserializeOwned, Serialize};

use super::description::ModelInfo;
use super::log::Log;
use super::resources::Resources;
use super::values::Values;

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

    /// The model's internal state (what is not in `values`) for an FMU state.
    fn save(&self) -> Self::Saved;

    /// Takes back what [`Model::save`] gave, with `values` already restored (so that what the
    /// model derives from its parameters can be rebuilt). A serialized state may come from
    /// anywhere: check it (finite numbers, indices in range), never trust it.
    fn load(&mut self, saved: Self::Saved, values: &Values) -> Result<(), String>;
}
