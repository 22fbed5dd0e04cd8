//! The ducted-fan VTOL of Yoshitani et al. (section 3): a cylindrical duct with the propeller
//! at the top, four fixed vanes cancelling its torque and four control vanes below the exit.
//!
//! The paper's equations with the signs that r × F gives (written out in `documentation.html`)
//! and the parameter set of `docs/data.md`. Physics as pure functions, in SI: [`params`] (the
//! parameter set and its sources), [`actuators`] (vane servos, motor), [`ground`] (the legs' contact),
//! [`dynamics`] (the loads and the rigid body, quaternion attitude, constant wind) and
//! [`trim`] (hover or rest on the ground at initialization); [`fmu`] is DuctedFan.fmu.

pub mod actuators;
pub mod dynamics;
pub mod fmu;
pub mod ground;
pub mod params;
pub mod trim;

pub use fmu::DuctedFan;
