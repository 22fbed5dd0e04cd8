//! The FMI layer, once for every model: the version-neutral core here, each FMI version's
//! C API, state machine and description in its own folder ([`fmi2`], [`fmi3`]). No model names an FMI
//! version; `docs/fmi-layer.md` draws the call flow and lists the files.
//!
//! The core: the [`Model`] trait, the variable declarations ([`declare`], [`Variable`]), the
//! metadata ([`ModelInfo`], [`units`]), values and their checks ([`values`]), the
//! [`Instance`] the state machine wraps, the one state machine of every version
//! ([`machine`]), what every version does at the C boundary ([`handle`]) and writes alike in
//! its `modelDescription.xml` ([`describe`]), resources, the serialized state, the [`Log`],
//! and the platforms.

pub mod declare;
pub mod describe;
pub mod fmi2;
pub mod fmi3;
pub mod handle;
pub mod info;
pub mod instance;
pub mod log;
pub mod machine;
pub mod model;
pub mod platform;
pub mod resources;
pub mod serialized;
pub mod structure;
pub mod units;
pub mod values;
pub mod variable;

pub use declare::{Group, Slot};
pub use info::{Dependencies, ModelInfo};
pub use instance::Instance;
pub use log::Log;
pub use model::{Direction, Model};
pub use platform::{Platform, PLATFORMS};
pub use resources::Resources;
pub use units::{unit, Unit, UNITS};
pub use values::{Value, Values};
pub use variable::{BaseType, Causality, Start, Variability, Variable};
