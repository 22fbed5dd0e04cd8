//! What a model implements to become an FMU. The model never sees a raw pointer or an FMI
//! status; the layer never knows physics.

use super::blob::{Reader, Writer};
use super::description::ModelInfo;
use super::log::Log;
use super::values::Values;

pub trait Model: Clone + Send + Sized + 'static {
    /// The model's description: identifier, variables, default experiment.
    fn info() -> &'static ModelInfo;

    /// A new model in its start state (at fmi2Instantiate and fmi2Reset).
    fn new() -> Self;

    /// Computes what the parameters and the inputs' start values fix (the initial state, a
    /// trim) and writes every output. Called during initialization mode whenever a value was
    /// set since the last call and an output is read, and at fmi2ExitInitializationMode.
    fn initialize(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), String>;

    /// Advances from `time` by `step` with the inputs in `values` held, then writes the
    /// outputs. On `Err` the model and the values must be left as they were before the call.
    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String>;

    /// Writes the model's internal state (what is not in `values`) for an FMU state.
    fn save(&self, out: &mut Writer);

    /// Reads what [`Model::save`] wrote, with `values` already restored (so that what the
    /// model derives from its parameters can be rebuilt); must reject, not trust, anything
    /// malformed.
    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String>;
}
