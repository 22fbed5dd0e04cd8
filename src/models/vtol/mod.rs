//! Flight control of the ducted-fan VTOL (the paper's Fig. 8), cut where a user would swap a
//! part: guidance (a mission of flight commands → pitch, roll, yaw and altitude commands) and
//! the attitude and altitude controller (those commands → four vane commands and the rotor
//! speed for DuctedFan.fmu). Laws as pure functions in [`mission`] (the mission text),
//! [`guidance`] and [`attitude`]; the FMU glue in the `*_fmu` files; the FMUs' documentation in
//! `guidance.html` and `attitude.html`.

pub mod attitude;
pub mod attitude_fmu;
mod attitude_variables;
pub mod guidance;
pub mod guidance_fmu;
pub mod mission;

pub use attitude_fmu::VtolAttitude;
pub use guidance_fmu::VtolGuidance;
