//! FMI 2.0 over the version-neutral core: the C types, the exported functions (a file per
//! interface type), the state machine, the `modelDescription.xml` writer and the logger
//! callback. [`crate::export_fmu!`] exports the functions under their C names.
//!
//! ```text
//! fmi2DoStep (C symbol, export_fmu!)  -> fmi2::do_step::<M>     pointers checked, panics caught
//!   -> fmi2::Instance::do_step        = fmi::machine::Machine<M, Fmi2>: call order (Mode),
//!                                      error status and message
//!     -> fmi::Instance::do_step       step size and time checked, outputs checked finite
//!       -> Model::do_step             the model: integrates its pure derivative function
//! ```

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
pub use instance::{Instance, Interface, Mode};
pub use model_exchange::*;
