//! FMI 3.0 over the version-neutral core, as [`super::fmi2`] is FMI 2.0: the C types, the
//! exported functions (a file per interface type), the state machine, the
//! `modelDescription.xml` writer and the logger callback. [`crate::export_fmu3!`] exports
//! the 75 functions of `fmi3Functions.h` under their C names.
//!
//! ```text
//! fmi3DoStep (C symbol, export_fmu3!)  -> fmi3::do_step::<M>     pointers checked, panics caught
//!   -> fmi3::Instance::do_step         = fmi::machine::Machine<M, Fmi3>: call order (Mode),
//!                                       error status and message
//!     -> fmi::Instance::do_step        step size and time checked, outputs checked finite
//!       -> Model::do_step              the model: integrates its pure derivative function
//! ```
//!
//! The variables keep their FMI 2.0 value references; `time`, the independent variable FMI
//! 3.0 asks for, takes the next one ([`time_reference`]).

pub mod common;
pub mod cosimulation;
pub mod description;
mod export;
pub mod ffi;
pub mod instance;
mod logger;
pub mod model_exchange;

pub use common::*;
pub use cosimulation::*;
pub use description::model_description;
pub use instance::{time_reference, Instance, Interface, Mode};
pub use model_exchange::*;

/// Why the clock functions are refused.
pub const NO_CLOCKS: &str =
    "this FMU has no clocks (its modelDescription.xml declares no Clock variable)";
/// Why fmi3GetNumberOfVariableDependencies and fmi3GetVariableDependencies are refused.
pub const NO_DEPENDENCIES: &str = "not provided (providesPerElementDependencies = false): the <ModelStructure> of modelDescription.xml lists every dependency";
/// Why Configuration Mode is refused.
pub const NO_CONFIGURATION: &str =
    "this FMU has no structural parameters, so no Configuration Mode";
