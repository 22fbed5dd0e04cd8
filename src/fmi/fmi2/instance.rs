//! An FMI 2.0 instance: the version-neutral state machine [`Machine`] in FMI 2.0's names,
//! with the calls only FMI 2.0 has (fmi2SetupExperiment, the set functions' modes,
//! fmi2NewDiscreteStates). Everything here is safe Rust; the C boundary is in `common.rs`,
//! `cosimulation.rs` and `model_exchange.rs`.

use serde::{Deserialize, Serialize};

use super::ffi::*;
use crate::fmi::handle::Tags;
use crate::fmi::info::ModelInfo;
pub use crate::fmi::machine::{ErrorStatus, Interface};
use crate::fmi::machine::{Machine, Version};
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::values::Value;
use crate::fmi::Log;

/// The states of the FMI 2.0 state machines that occur. Co-Simulation: fmi2DoStep returns only
/// when the step is done, so never `stepInProgress`, nor `stepFailed` or `stepCanceled` (a
/// step that fails is an error, with the instance in `Error`). Model Exchange: `EventMode` and
/// `ContinuousTimeMode` in place of `StepComplete`. (New variants go last: a serialized state
/// holds the variant's index.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
    EventMode,
    ContinuousTimeMode,
}

use Mode::*;

/// FMI 2.0 as a [`Version`] of the state machine: FMI 2.0.4's state tables, Co-Simulation
/// (section 4.2.4) and Model Exchange (section 3.2.3).
pub struct Fmi2;

impl Version for Fmi2 {
    type Mode = Mode;
    const PREFIX: &'static str = "fmi2";
    const INSTANTIATED: Mode = Instantiated;
    const INITIALIZATION_MODE: Mode = InitializationMode;
    const STEP: Mode = StepComplete;
    const EVENT_MODE: Mode = EventMode;
    const CONTINUOUS_TIME_MODE: Mode = ContinuousTimeMode;
    const TERMINATED: Mode = Terminated;
    const ERROR: Mode = Error;
    const FATAL: Mode = Fatal;
    const GET_DERIVATIVES: &'static str = "fmi2GetDerivatives";
    const N_STATES: &'static str = "nx";
    const N_EVENT_INDICATORS: &'static str = "ni (event indicators)";
    const NOMINALS: &'static [Mode] = &[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];

    fn token(info: &'static ModelInfo) -> &'static str {
        info.guid()
    }
}

impl Tags for Fmi2 {
    const INSTANCE_TAG: u64 = 0;
    const STATE_TAG: u64 = 0x57a7_e000_0000_0002;
    const FMU_STATE: &'static str = "FMUstate";
    const DESERIALIZE: &'static str = "fmi2DeSerializeFMUstate";
}

/// Where the functions only FMI 2.0 has may be called (the others: [`Version`]'s tables).
pub mod allowed {
    use super::Mode::{self, *};
    pub const SETUP: &[Mode] = &[Instantiated];
    /// fmi2SetInteger, fmi2SetBoolean and fmi2SetString: not in Continuous-Time Mode, where
    /// only continuous inputs are set.
    pub const SET_DISCRETE: &[Mode] = &[Instantiated, InitializationMode, StepComplete, EventMode];
    pub const STATUS: &[Mode] = &[StepComplete, Terminated];
}

/// What fmi2NewDiscreteStates reports: this FMU has no discrete states and no events, so
/// every flag is false and no next event time is defined.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// What fmi2GetFMUstate saves: the instance's state and where in the state machine it was.
pub type Snapshot<M> = crate::fmi::machine::Snapshot<M, Fmi2>;

pub type Instance<M> = Machine<M, Fmi2>;

impl<M: Model> Machine<M, Fmi2> {
    pub fn new(log: Log) -> Self {
        Self::with_resources(log, Resources::none())
    }

    /// A Co-Simulation instance whose model finds its files in `resources`.
    pub fn with_resources(log: Log, resources: Resources) -> Self {
        Self::of(Interface::CoSimulation, log, resources)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2SetupExperiment";
        self.expect(F, allowed::SETUP)?;
        self.core
            .set_experiment(start, stop)
            .map_err(|m| self.refuse(F, &m))
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2EnterInitializationMode", allowed::SETUP)?;
        self.begin_initialization();
        Ok(())
    }

    /// Reads variables for fmi2Get{Real,Integer,Boolean,String}; `read` turns each value into
    /// the C value or says the type is wrong.
    pub fn get<T>(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        out: &mut [T],
        read: impl FnMut(&Value) -> Option<T>,
    ) -> Result<(), ErrorStatus> {
        self.prepare_get(function)?;
        (self.core.get(vrs, out, read)).map_err(|m| self.refuse(function, &m))
    }

    /// Writes variables for fmi2Set*: fmi2SetReal in every mode a value may be set in, the
    /// others not in Continuous-Time Mode.
    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        if function == "fmi2SetReal" {
            self.expect(function, &Fmi2::SET)?;
        } else {
            self.expect(function, allowed::SET_DISCRETE)?;
        }
        self.store(function, vrs, values)
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<(), ErrorStatus> {
        self.step(current, step)
    }

    pub fn enter_event_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect_me("fmi2EnterEventMode", &Fmi2::ENTER_EVENT_MODE)?;
        self.enter(EventMode);
        Ok(())
    }

    pub fn new_discrete_states(&mut self) -> Result<EventInfo, ErrorStatus> {
        self.expect_me("fmi2NewDiscreteStates", &[EventMode])?;
        Ok(EventInfo::default())
    }
}
