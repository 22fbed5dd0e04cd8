//! `dist/<System>.ssp`: the systems of FMUs as SSP 1.0 archives (System Structure and
//! Parameterization), so that any SSP tool runs them.
//!
//! Each system is described once, below, as Rust data: its components (an instance name and
//! the identifier of one of our FMUs), its connections (an output to an input) and its
//! parameter bindings (a value for a parameter or an input's start value). At `cargo xtask
//! dist` every system is checked against the FMUs' own variable lists (the same data their
//! `modelDescription.xml` is written from) and written as
//! ```text
//! <System>.ssp
//!   SystemStructure.ssd     components with their connectors, connections, inline
//!                           ssv:ParameterSets, units, default experiment
//!   resources/<Id>.fmu      a copy of dist/<Id>.fmu for every FMU the system uses
//! ```
//! The SSD validates against the SSP 1.0 schema (`python/tests/schema/ssp1.0`) and carries
//! what libcosim's SSP loader needs: connectors with their types on every component, the
//! `ssd`/`ssc`/`ssv`/`osp` prefixes it matches literally, one parameter set per component, and
//! the step size as its `com.opensimulationplatform` annotation of the default experiment.
//!
//! The parts: [`systems`] (the shipped systems, as data), [`system`] (what a system is, and
//! the builder they are written with), [`check`] (a system against the FMUs' variables),
//! [`ssd`] (the `SystemStructure.ssd` of a checked system), [`archive`] (the `.ssp` file).
//!
//! Adding a system: write a function returning a [`system::System`] built like
//! `systems::f16_open_loop` and list it in [`systems::systems`].

mod archive;
mod check;
mod ssd;
mod system;
mod systems;

use std::path::{Path, PathBuf};

/// Writes `dist/<System>.ssp` for every system, from the FMUs already in `dist` (FMI 2.0's
/// in `dist/`, FMI 3.0's in `dist/fmi3/`: `description` is the version's writer, that each
/// FMU's description is checked against).
pub fn dist(
    dist: &Path,
    description: fn(&flightfmu::fmi::ModelInfo) -> String,
) -> Result<Vec<PathBuf>, String> {
    let systems = systems::systems();
    let checked: Vec<check::Checked> =
        systems.iter().map(check::check).collect::<Result<_, _>>()?;
    checked
        .iter()
        .map(|c| archive::write_ssp(c, dist, description))
        .collect()
}
