//! The call-order state machine every FMI version's instance is, around the version-neutral
//! [`crate::fmi::Instance`]: FMI 2.0 and FMI 3.0 have the same modes under other names
//! (Co-Simulation: Instantiated, Initialization Mode, stepping, Terminated; Model Exchange:
//! Event Mode and Continuous-Time Mode in place of stepping; Error and Fatal), the same
//! statuses and, for what this project's FMUs do, the same transitions. A [`Version`] names
//! its modes, its functions and what its tables allow differently; `fmi2::Instance` and
//! `fmi3::Instance` are a [`Machine`] of their version with the calls only that version has.
//! Everything here is safe Rust; the C boundary is in [`super::handle`] and the versions'
//! `common.rs`, `cosimulation.rs` and `model_exchange.rs`.

use std::ffi::c_uint;
use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::info::ModelInfo;
use super::instance::{Instance as Core, Saved, State};
use super::log::{Log, Severity};
use super::model::Model;
use super::resources::Resources;
use super::serialized;
use super::values::{SetPhase, Value, Values};
use super::{Causality, Variability};

/// An FMI status: FMI 2.0's `fmi2Status` and FMI 3.0's `fmi3Status` are the same C enum
/// values (`tests/ffi_matches_fmi_sys.rs` and `tests/ffi3_matches_fmi_sys.rs` pin them).
pub type Status = c_uint;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// The status a logged message of `severity` explains.
pub fn status(severity: Severity) -> Status {
    match severity {
        Severity::Event => OK,
        Severity::Warning => WARNING,
        Severity::Discard => DISCARD,
        Severity::Error => ERROR,
        Severity::Fatal => FATAL,
    }
}

/// The status of a call that was refused or failed, its message logged already.
pub type ErrorStatus = Status;

/// The interface an instance was instantiated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// What differs between the FMI versions' state machines: the names of the modes (and their
/// order in a serialized state: `Mode` is the version's own enum), the functions' names and
/// the mode tables where the standards differ. The tables with a default are the same in both
/// versions (FMI 2.0.4 sections 3.2.3 and 4.2.4, FMI 3.0 section 2.3), both interfaces in
/// one: an instance is only ever in the modes of its interface.
pub trait Version: Sized + 'static {
    type Mode: Copy + Eq + Debug + Serialize + DeserializeOwned + 'static;
    /// The prefix of the C functions: `fmi2`, `fmi3`.
    const PREFIX: &'static str;
    const INSTANTIATED: Self::Mode;
    const INITIALIZATION_MODE: Self::Mode;
    /// Co-Simulation between steps: FMI 2.0's StepComplete, FMI 3.0's Step Mode.
    const STEP: Self::Mode;
    const EVENT_MODE: Self::Mode;
    const CONTINUOUS_TIME_MODE: Self::Mode;
    const TERMINATED: Self::Mode;
    const ERROR: Self::Mode;
    const FATAL: Self::Mode;
    /// The function that returns the state derivatives (Model Exchange).
    const GET_DERIVATIVES: &'static str;
    /// The names of the arguments that give the number of states and of event indicators.
    const N_STATES: &'static str;
    const N_EVENT_INDICATORS: &'static str;
    /// fmi2GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStates.
    const NOMINALS: &'static [Self::Mode];

    /// Every mode of an instance not yet freed, Instantiated first (the values may be read
    /// in every one but Instantiated, where none is computed yet: [`Machine::prepare_get`]).
    const ALIVE: [Self::Mode; 7] = [
        Self::INSTANTIATED,
        Self::INITIALIZATION_MODE,
        Self::STEP,
        Self::EVENT_MODE,
        Self::CONTINUOUS_TIME_MODE,
        Self::TERMINATED,
        Self::ERROR,
    ];
    /// Every mode a value may be set in (which values, the mode decides: see
    /// [`Machine::store`]).
    const SET: [Self::Mode; 5] = [
        Self::INSTANTIATED,
        Self::INITIALIZATION_MODE,
        Self::STEP,
        Self::EVENT_MODE,
        Self::CONTINUOUS_TIME_MODE,
    ];
    const TERMINATE: [Self::Mode; 3] = [Self::STEP, Self::EVENT_MODE, Self::CONTINUOUS_TIME_MODE];
    const DO_STEP: [Self::Mode; 1] = [Self::STEP];
    const OUTPUT_DERIVATIVES: [Self::Mode; 3] = [Self::STEP, Self::TERMINATED, Self::ERROR];
    const ENTER_EVENT_MODE: [Self::Mode; 2] = [Self::EVENT_MODE, Self::CONTINUOUS_TIME_MODE];
    /// The Model Exchange functions of the continuous states, derivatives and event
    /// indicators.
    const GET_STATES: [Self::Mode; 5] = [
        Self::INITIALIZATION_MODE,
        Self::EVENT_MODE,
        Self::CONTINUOUS_TIME_MODE,
        Self::TERMINATED,
        Self::ERROR,
    ];

    /// What a serialized state is sealed with, so that a state of another build, model or
    /// version is refused: FMI 2.0's GUID, FMI 3.0's instantiation token.
    fn token(info: &'static ModelInfo) -> &'static str;

    /// The C name of the function `name` (`Terminate`: `fmi2Terminate`).
    fn function(name: &str) -> String {
        format!("{}{name}", Self::PREFIX)
    }
}

/// Where a mode occurs: Co-Simulation never in Event or Continuous-Time Mode (this project's
/// FMUs have no Co-Simulation Event Mode), Model Exchange never stepping.
fn occurs<V: Version>(interface: Interface, mode: V::Mode) -> bool {
    match interface {
        Interface::CoSimulation => mode != V::EVENT_MODE && mode != V::CONTINUOUS_TIME_MODE,
        Interface::ModelExchange => mode != V::STEP,
    }
}

/// What an FMU state saves: the instance's state and where in the state machine it was.
pub struct Snapshot<M, V: Version> {
    interface: Interface,
    mode: V::Mode,
    state: State<M>,
}

impl<M: Clone, V: Version> Clone for Snapshot<M, V> {
    fn clone(&self) -> Self {
        Snapshot {
            interface: self.interface,
            mode: self.mode,
            state: self.state.clone(),
        }
    }
}

/// An instance of FMI version `V`: the version-neutral instance, the interface and the mode.
pub struct Machine<M: Model, V: Version> {
    pub(in crate::fmi) core: Core<M>,
    pub(in crate::fmi) interface: Interface,
    pub(in crate::fmi) mode: V::Mode,
}

impl<M: Model, V: Version> Machine<M, V> {
    /// An instance of `interface` (Model Exchange only for a model that implements it: the
    /// caller, the version's instantiation function, checks).
    pub fn of(interface: Interface, log: Log, resources: Resources) -> Self {
        Machine {
            core: Core::new(log, resources),
            interface,
            mode: V::INSTANTIATED,
        }
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn mode(&self) -> V::Mode {
        self.mode
    }

    pub fn time(&self) -> f64 {
        self.core.time()
    }

    pub fn values(&self) -> &Values {
        self.core.values()
    }

    pub fn log(&self) -> &Log {
        &self.core.log
    }

    /// Logs an error for `function` and returns the error status; the instance is unchanged.
    pub fn refuse(&self, function: &str, message: &str) -> ErrorStatus {
        self.core
            .log
            .message(Severity::Error, &format!("{function}: {message}"));
        ERROR
    }

    /// The model could not go on: log, enter the error state.
    fn fail(&mut self, function: &str, message: &str) -> ErrorStatus {
        self.mode = V::ERROR;
        self.refuse(function, message)
    }

    /// After a panic inside the model: nothing about this instance can be trusted.
    pub fn fatal(&mut self, function: &str, message: &str) {
        self.mode = V::FATAL;
        self.core.log.message(
            Severity::Fatal,
            &format!("{function}: internal error: {message}"),
        );
    }

    pub fn discard(&self, function: &str, message: &str) -> Status {
        self.core
            .log
            .message(Severity::Discard, &format!("{function}: {message}"));
        DISCARD
    }

    /// Checks that `function`, a function of `interface` only, is called on an instance of it.
    pub fn expect_interface(
        &self,
        function: &str,
        interface: Interface,
    ) -> Result<(), ErrorStatus> {
        if self.interface == interface {
            Ok(())
        } else {
            Err(self.refuse(
                function,
                &format!(
                    "a function of {interface:?} only; this instance was instantiated for {:?}",
                    self.interface
                ),
            ))
        }
    }

    /// Checks the call order: `function` may be called only in `modes`.
    pub fn expect(&self, function: &str, modes: &[V::Mode]) -> Result<(), ErrorStatus> {
        if modes.contains(&self.mode) {
            return Ok(());
        }
        let allowed: Vec<String> = (modes.iter())
            .filter(|m| occurs::<V>(self.interface, **m))
            .map(|m| format!("{m:?}"))
            .collect();
        let allowed = if allowed.is_empty() {
            "no state of this FMU".to_string()
        } else {
            allowed.join(", ")
        };
        Err(self.refuse(
            function,
            &format!(
                "not allowed in state {:?} (allowed in: {allowed})",
                self.mode
            ),
        ))
    }

    /// Initialization Mode begins (after the version checked the call and set the
    /// experiment).
    pub(in crate::fmi) fn begin_initialization(&mut self) {
        self.mode = V::INITIALIZATION_MODE;
        self.core.begin_initialization();
    }

    /// Initializes (a trim, in the plants) and enters stepping (Co-Simulation) or Event Mode
    /// (Model Exchange), whose continuous states are then the initialized ones.
    pub fn exit_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        let f = &V::function("ExitInitializationMode");
        self.expect(f, &[V::INITIALIZATION_MODE])?;
        self.initialize_if_dirty(f)?;
        if self.interface == Interface::ModelExchange {
            (self.core.model())
                .check_model_exchange(self.core.values())
                .map_err(|m| self.refuse(f, &m))?;
        }
        self.mode = match self.interface {
            Interface::CoSimulation => V::STEP,
            Interface::ModelExchange => V::EVENT_MODE,
        };
        Ok(())
    }

    /// In initialization mode the outputs follow the values set so far. A failure leaves the
    /// instance in initialization mode, so the importer can correct a parameter and go on.
    fn initialize_if_dirty(&mut self, function: &str) -> Result<(), ErrorStatus> {
        if self.mode != V::INITIALIZATION_MODE {
            return Ok(());
        }
        self.core
            .initialize()
            .map_err(|m| self.refuse(function, &m))
    }

    /// What every get does first: the call order checked, the model initialized if a value
    /// was set (Initialization Mode), the outputs computed again if an input, a state or the
    /// time changed (Model Exchange: where the model is not defined, a discard; the
    /// integrator may retry with a shorter step, the instance staying in its mode).
    pub(in crate::fmi) fn prepare_get(&mut self, function: &str) -> Result<(), ErrorStatus> {
        self.expect(function, &V::ALIVE[1..])?;
        self.initialize_if_dirty(function)?;
        (self.core.update_outputs()).map_err(|m| self.discard(function, &m))
    }

    pub fn terminate(&mut self) -> Result<(), ErrorStatus> {
        self.expect(&V::function("Terminate"), &V::TERMINATE)?;
        self.mode = V::TERMINATED;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), ErrorStatus> {
        self.expect(&V::function("Reset"), &V::ALIVE)?;
        self.mode = V::INSTANTIATED;
        self.core.reset();
        self.core.log.event("reset to the start values");
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), ErrorStatus> {
        let f = &V::function("SetDebugLogging");
        self.expect(f, &V::ALIVE)?;
        let result = self.core.log.set_categories(on, categories);
        result.map_err(|m| self.refuse(f, &m))
    }

    /// Writes variables for the set functions, after the version checked the call order:
    /// every value is checked before any is stored, so a refused call changes nothing. In
    /// Continuous-Time Mode only continuous inputs change.
    pub(in crate::fmi) fn store(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        let mode = self.mode;
        let running = [V::STEP, V::EVENT_MODE, V::CONTINUOUS_TIME_MODE].contains(&mode);
        let phase = if running {
            SetPhase::Running
        } else {
            SetPhase::BeforeStart
        };
        let allowed = |v: &crate::fmi::Variable| {
            let continuous_input =
                v.causality == Causality::Input && v.variability == Variability::Continuous;
            if mode == V::CONTINUOUS_TIME_MODE && !continuous_input {
                return Err(format!(
                    "{} cannot be set in Continuous-Time Mode, where only continuous inputs change (set it in Event Mode)",
                    v.name
                ));
            }
            Ok(())
        };
        let result = self.core.set(vrs, values, phase, allowed);
        result.map_err(|m| self.refuse(function, &m))?;
        if mode == V::INSTANTIATED || mode == V::INITIALIZATION_MODE {
            self.core.invalidate_initialization();
        } else if mode == V::EVENT_MODE || mode == V::CONTINUOUS_TIME_MODE {
            self.core.invalidate_outputs();
        }
        Ok(())
    }

    /// The Co-Simulation step: the call checked, the model stepped, its warnings logged.
    pub(in crate::fmi) fn step(&mut self, current: f64, step: f64) -> Result<(), ErrorStatus> {
        let f = &V::function("DoStep");
        self.expect_interface(f, Interface::CoSimulation)?;
        self.expect(f, &V::DO_STEP)?;
        (self.core.check_step(current, step)).map_err(|m| self.refuse(f, &m))?;
        let warnings = self
            .core
            .do_step(current, step)
            .map_err(|m| self.fail(f, &m))?;
        for warning in warnings {
            (self.core.log).message(Severity::Warning, &format!("{f}: {warning}"));
        }
        Ok(())
    }

    // Model Exchange (FMI 2.0.4 section 3.2, FMI 3.0 section 3): no event indicators, no time
    // events, no discrete states; the state machine and the continuous states.

    /// The number of continuous states.
    pub fn state_count(&self) -> usize {
        self.core.state_count()
    }

    /// Checks an array length of an ME function against this FMU's number of states.
    fn expect_length(
        &self,
        function: &str,
        argument: &str,
        n: usize,
        expected: usize,
    ) -> Result<(), ErrorStatus> {
        if n == expected {
            Ok(())
        } else {
            Err(self.refuse(
                function,
                &format!("{argument} = {n}, but this FMU has {expected}"),
            ))
        }
    }

    pub fn expect_me(&self, function: &str, modes: &[V::Mode]) -> Result<(), ErrorStatus> {
        self.expect_interface(function, Interface::ModelExchange)?;
        self.expect(function, modes)
    }

    /// Event Mode entered, after the version checked the call.
    pub(in crate::fmi) fn enter(&mut self, mode: V::Mode) {
        self.mode = mode;
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect_me(&V::function("EnterContinuousTimeMode"), &[V::EVENT_MODE])?;
        self.mode = V::CONTINUOUS_TIME_MODE;
        Ok(())
    }

    /// (enterEventMode, terminateSimulation): never, this FMU has no step events.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), ErrorStatus> {
        let f = &V::function("CompletedIntegratorStep");
        self.expect_me(f, &[V::CONTINUOUS_TIME_MODE])?;
        Ok((false, false))
    }

    pub fn set_time(&mut self, time: f64) -> Result<(), ErrorStatus> {
        let f = &V::function("SetTime");
        self.expect_me(f, &V::ENTER_EVENT_MODE)?;
        self.core.set_time(time).map_err(|m| self.refuse(f, &m))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ErrorStatus> {
        let f = &V::function("SetContinuousStates");
        self.expect_me(f, &[V::CONTINUOUS_TIME_MODE])?;
        self.expect_length(f, V::N_STATES, x.len(), self.state_count())?;
        let result = self.core.set_continuous_states(x);
        result.map_err(|m| self.refuse(f, &m))
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), ErrorStatus> {
        let f = &V::function("GetContinuousStates");
        self.expect_me(f, &V::GET_STATES)?;
        self.expect_length(f, V::N_STATES, x.len(), self.state_count())?;
        self.initialize_if_dirty(f)?;
        self.core.continuous_states(x);
        Ok(())
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ErrorStatus> {
        let f = V::GET_DERIVATIVES;
        self.expect_me(f, &V::GET_STATES)?;
        self.expect_length(f, V::N_STATES, dx.len(), self.state_count())?;
        self.initialize_if_dirty(f)?;
        self.core.derivatives(dx).map_err(|m| self.discard(f, &m))
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Result<(), ErrorStatus> {
        let f = &V::function("GetEventIndicators");
        self.expect_me(f, &V::GET_STATES)?;
        self.expect_length(f, V::N_EVENT_INDICATORS, n, 0)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Result<(), ErrorStatus> {
        let f = &V::function("GetNominalsOfContinuousStates");
        self.expect_me(f, V::NOMINALS)?;
        self.expect_length(f, V::N_STATES, out.len(), self.state_count())?;
        self.core.nominals(out);
        Ok(())
    }

    /// The directional derivative `out = J · seed`, J the partial derivatives of `unknowns`
    /// with respect to `knowns`: the references checked (unknowns: derivatives or outputs;
    /// knowns: continuous states or real inputs), then the model's
    /// [`Model::directional_derivative`], where the model provides it.
    pub fn directional_derivative(
        &mut self,
        function: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ErrorStatus> {
        self.expect(function, &V::ALIVE[1..])?;
        let checked = self.core.check_directional(unknowns, knowns, seed);
        checked.map_err(|m| self.refuse(function, &m))?;
        self.initialize_if_dirty(function)?;
        let result = self
            .core
            .directional_derivative(unknowns, knowns, seed, out);
        result.map_err(|m| self.refuse(function, &m))
    }

    pub fn snapshot(&self) -> Snapshot<M, V> {
        Snapshot {
            interface: self.interface,
            mode: self.mode,
            state: self.core.snapshot(),
        }
    }

    /// Takes back a state of an instance of the same interface.
    pub fn restore(&mut self, snapshot: &Snapshot<M, V>) -> Result<(), String> {
        if snapshot.interface != self.interface {
            return Err(format!(
                "the FMU state is of a {:?} instance; this one is {:?}",
                snapshot.interface, self.interface
            ));
        }
        self.mode = snapshot.mode;
        self.core.restore(&snapshot.state);
        Ok(())
    }

    /// The bytes of an FMU state: its payload in postcard, in the checked envelope sealed
    /// with the version's token (so neither version takes the other's).
    pub fn serialize(&self, snapshot: &Snapshot<M, V>) -> Result<Vec<u8>, String> {
        let payload = Payload {
            interface: snapshot.interface,
            mode: snapshot.mode,
            state: snapshot.state.saved(),
        };
        let bytes = postcard::to_stdvec(&payload)
            .map_err(|e| format!("the state cannot be serialized: {e}"))?;
        let info = M::info();
        Ok(serialized::seal(info.identifier, V::token(info), &bytes))
    }

    /// The FMU state in `bytes`, checked as a set is: a state is not trusted more.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M, V>, String> {
        let info = M::info();
        let payload = serialized::open(info.identifier, V::token(info), bytes)?;
        let (p, rest): (Payload<V::Mode, M::Saved>, _) = postcard::take_from_bytes(payload)
            .map_err(|e| format!("the state cannot be read: {e}"))?;
        if !rest.is_empty() {
            return Err("the state has trailing bytes".into());
        }
        if p.mode == V::FATAL {
            return Err("the state is of an instance in the fatal state".into());
        }
        if p.interface != self.interface {
            return Err(format!(
                "the state is of a {:?} instance; this one is {:?}",
                p.interface, self.interface
            ));
        }
        if !occurs::<V>(p.interface, p.mode) {
            return Err(format!(
                "a {:?} instance cannot be in state {:?}",
                p.interface, p.mode
            ));
        }
        Ok(Snapshot {
            interface: p.interface,
            mode: p.mode,
            state: self.core.load(p.state)?,
        })
    }
}

/// What a serialized FMU state holds: where in the state machine the instance was, then the
/// version-neutral [`Saved`] state (postcard writes it as its fields, in order).
#[derive(Serialize, Deserialize)]
struct Payload<Mode, S> {
    interface: Interface,
    mode: Mode,
    state: Saved<S>,
}
