//! Fixed-wing flight control of the paper's Fig. 2, cut where a user would swap a part:
//! guidance (flight path → required acceleration → load factor and bank) and autopilot
//! (load factor, bank, airspeed → surfaces and throttle). Laws as pure functions in
//! `path`, `guidance` and `autopilot`; the FMU glue in the `*_fmu` files.

pub mod autopilot;
pub mod autopilot_fmu;
pub mod guidance;
pub mod guidance_fmu;
pub mod path;

pub use autopilot_fmu::FixedWingAutopilot;
pub use guidance_fmu::FixedWingGuidance;
