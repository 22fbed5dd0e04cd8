//! An FMI 2.0 instance: the standard's call-order state machine around the version-neutral
//! [`crate::fmi::Instance`] (the model, its values, time). Everything here is safe Rust; the
//! C boundary is in `common.rs`, `cosimulation.rs` and `model_exchange.rs`.

use serde::{Deserialize, Serialize};

use super::ffi::*;
use crate::fmi::instance::{Instance as Core, Saved, State};
use crate::fmi::log::{Log, Severity};
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::serialized;
use crate::fmi::values::{SetPhase, Value, Values};
use crate::fmi::{Causality, Variability};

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

/// The interface an instance was instantiated for (fmi2Instantiate's fmuType).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    /// The modes an instance of this interface can be in.
    fn has(self, mode: Mode) -> bool {
        match self {
            Interface::CoSimulation => !matches!(mode, EventMode | ContinuousTimeMode),
            Interface::ModelExchange => mode != StepComplete,
        }
    }
}

/// Where each function may be called: FMI 2.0.4's state tables, Co-Simulation (section 4.2.4)
/// and Model Exchange (section 3.2.3) in one (an instance is only ever in the modes of its
/// interface, and the functions of one interface only are refused in the other, see
/// [`Instance::expect_interface`]).
pub mod allowed {
    use super::Mode::{self, *};
    /// Every mode of an instance not yet freed, Instantiated first.
    pub const ALIVE: &[Mode] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const SETUP: &[Mode] = &[Instantiated];
    pub const EXIT_INITIALIZATION: &[Mode] = &[InitializationMode];
    pub const TERMINATE: &[Mode] = &[StepComplete, EventMode, ContinuousTimeMode];
    /// Every mode of a live instance but Instantiated (where no value is computed yet).
    pub const GET: &[Mode] = ALIVE.split_at(1).1;
    /// fmi2SetReal; fmi2SetInteger, fmi2SetBoolean and fmi2SetString not in
    /// Continuous-Time Mode, where only continuous inputs are set.
    pub const SET: &[Mode] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const SET_DISCRETE: &[Mode] = &[Instantiated, InitializationMode, StepComplete, EventMode];
    pub const OUTPUT_DERIVATIVES: &[Mode] = &[StepComplete, Terminated, Error];
    pub const DO_STEP: &[Mode] = &[StepComplete];
    pub const STATUS: &[Mode] = &[StepComplete, Terminated];
    pub const ENTER_EVENT_MODE: &[Mode] = &[EventMode, ContinuousTimeMode];
    pub const EVENT_MODE: &[Mode] = &[EventMode];
    pub const CONTINUOUS_TIME_MODE: &[Mode] = &[ContinuousTimeMode];
    pub const SET_TIME: &[Mode] = &[EventMode, ContinuousTimeMode];
    /// fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates.
    pub const GET_STATES: &[Mode] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const NOMINALS: &[Mode] = &[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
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
#[derive(Clone)]
pub struct Snapshot<M> {
    interface: Interface,
    mode: Mode,
    state: State<M>,
}

pub struct Instance<M: Model> {
    core: Core<M>,
    interface: Interface,
    mode: Mode,
}

/// The status of a call that was refused or failed, its message logged already.
pub type ErrorStatus = fmi2Status;

impl<M: Model> Instance<M> {
    pub fn new(log: Log) -> Self {
        Self::with_resources(log, Resources::none())
    }

    /// A Co-Simulation instance whose model finds its files in `resources`.
    pub fn with_resources(log: Log, resources: Resources) -> Self {
        Self::of(Interface::CoSimulation, log, resources)
    }

    /// An instance of `interface` (Model Exchange only for a model that implements it: the
    /// caller, fmi2Instantiate, checks).
    pub fn of(interface: Interface, log: Log, resources: Resources) -> Self {
        Instance {
            core: Core::new(log, resources),
            interface,
            mode: Instantiated,
        }
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn time(&self) -> f64 {
        self.core.time()
    }

    pub fn values(&self) -> &Values {
        self.core.values()
    }

    /// Logs an error for `function` and returns fmi2Error; the instance is unchanged.
    pub fn refuse(&self, function: &str, message: &str) -> ErrorStatus {
        self.core
            .log
            .message(Severity::Error, &format!("{function}: {message}"));
        fmi2Error
    }

    /// The model could not go on: log, enter the error state.
    fn fail(&mut self, function: &str, message: &str) -> ErrorStatus {
        self.mode = Error;
        self.refuse(function, message)
    }

    /// After a panic inside the model: nothing about this instance can be trusted.
    pub fn fatal(&mut self, function: &str, message: &str) {
        self.mode = Fatal;
        self.core.log.message(
            Severity::Fatal,
            &format!("{function}: internal error: {message}"),
        );
    }

    pub fn discard(&self, function: &str, message: &str) -> fmi2Status {
        self.core
            .log
            .message(Severity::Discard, &format!("{function}: {message}"));
        fmi2Discard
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
    pub fn expect(&self, function: &str, modes: &[Mode]) -> Result<(), ErrorStatus> {
        if modes.contains(&self.mode) {
            Ok(())
        } else {
            let allowed: Vec<String> = (modes.iter())
                .filter(|m| self.interface.has(**m))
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
        self.mode = InitializationMode;
        self.core.begin_initialization();
        Ok(())
    }

    /// Initializes (a trim, in the plants) and enters stepping (Co-Simulation) or Event Mode
    /// (Model Exchange), whose continuous states are then the initialized ones.
    pub fn exit_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2ExitInitializationMode";
        self.expect(F, allowed::EXIT_INITIALIZATION)?;
        self.initialize_if_dirty(F)?;
        if self.interface == Interface::ModelExchange {
            (self.core.model())
                .check_model_exchange(self.core.values())
                .map_err(|m| self.refuse(F, &m))?;
        }
        self.mode = match self.interface {
            Interface::CoSimulation => StepComplete,
            Interface::ModelExchange => EventMode,
        };
        Ok(())
    }

    /// In initialization mode the outputs follow the values set so far. A failure leaves the
    /// instance in initialization mode, so the importer can correct a parameter and go on.
    fn initialize_if_dirty(&mut self, function: &str) -> Result<(), ErrorStatus> {
        if self.mode != InitializationMode {
            return Ok(());
        }
        self.core
            .initialize()
            .map_err(|m| self.refuse(function, &m))
    }

    /// Model Exchange: the outputs computed again when a state, an input or the time changed.
    /// Where the model is not defined: fmi2Discard (the integrator may retry with a shorter
    /// step), the instance staying in its mode.
    fn update_outputs(&mut self, function: &str) -> Result<(), ErrorStatus> {
        self.core
            .update_outputs()
            .map_err(|m| self.discard(function, &m))
    }

    pub fn terminate(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2Terminate", allowed::TERMINATE)?;
        self.mode = Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2Reset", allowed::ALIVE)?;
        self.mode = Instantiated;
        self.core.reset();
        self.core.log.event("reset to the start values");
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2SetDebugLogging";
        self.expect(F, allowed::ALIVE)?;
        let result = self.core.log.set_categories(on, categories);
        result.map_err(|m| self.refuse(F, &m))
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
        self.expect(function, allowed::GET)?;
        self.initialize_if_dirty(function)?;
        self.update_outputs(function)?;
        (self.core.get(vrs, out, read)).map_err(|m| self.refuse(function, &m))
    }

    /// Writes variables for fmi2Set*: every value is checked before any is stored, so a
    /// refused call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        let modes = if function == "fmi2SetReal" {
            allowed::SET
        } else {
            allowed::SET_DISCRETE
        };
        self.expect(function, modes)?;
        let mode = self.mode;
        let phase = match mode {
            StepComplete | EventMode | ContinuousTimeMode => SetPhase::Running,
            _ => SetPhase::BeforeStart,
        };
        let allowed = |v: &crate::fmi::Variable| {
            let continuous_input =
                v.causality == Causality::Input && v.variability == Variability::Continuous;
            if mode == ContinuousTimeMode && !continuous_input {
                return Err(format!(
                    "{} cannot be set in Continuous-Time Mode, where only continuous inputs change (set it in Event Mode)",
                    v.name
                ));
            }
            Ok(())
        };
        let result = self.core.set(vrs, values, phase, allowed);
        result.map_err(|m| self.refuse(function, &m))?;
        match mode {
            Instantiated | InitializationMode => self.core.invalidate_initialization(),
            EventMode | ContinuousTimeMode => self.core.invalidate_outputs(),
            _ => {}
        }
        Ok(())
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2DoStep";
        self.expect_interface(F, Interface::CoSimulation)?;
        self.expect(F, allowed::DO_STEP)?;
        (self.core.check_step(current, step)).map_err(|m| self.refuse(F, &m))?;
        let warnings = self
            .core
            .do_step(current, step)
            .map_err(|m| self.fail(F, &m))?;
        for warning in warnings {
            (self.core.log).message(Severity::Warning, &format!("{F}: {warning}"));
        }
        Ok(())
    }

    // Model Exchange (FMI 2.0.4 section 3.2): no event indicators, no time events, no
    // discrete states; the state machine and the continuous states.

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

    fn expect_me(&self, function: &str, modes: &[Mode]) -> Result<(), ErrorStatus> {
        self.expect_interface(function, Interface::ModelExchange)?;
        self.expect(function, modes)
    }

    pub fn enter_event_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect_me("fmi2EnterEventMode", allowed::ENTER_EVENT_MODE)?;
        self.mode = EventMode;
        Ok(())
    }

    pub fn new_discrete_states(&mut self) -> Result<EventInfo, ErrorStatus> {
        self.expect_me("fmi2NewDiscreteStates", allowed::EVENT_MODE)?;
        Ok(EventInfo::default())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect_me("fmi2EnterContinuousTimeMode", allowed::EVENT_MODE)?;
        self.mode = ContinuousTimeMode;
        Ok(())
    }

    /// (enterEventMode, terminateSimulation): never, this FMU has no step events.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), ErrorStatus> {
        self.expect_me("fmi2CompletedIntegratorStep", allowed::CONTINUOUS_TIME_MODE)?;
        Ok((false, false))
    }

    pub fn set_time(&mut self, time: f64) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2SetTime";
        self.expect_me(F, allowed::SET_TIME)?;
        self.core.set_time(time).map_err(|m| self.refuse(F, &m))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2SetContinuousStates";
        self.expect_me(F, allowed::CONTINUOUS_TIME_MODE)?;
        self.expect_length(F, "nx", x.len(), self.state_count())?;
        let result = self.core.set_continuous_states(x);
        result.map_err(|m| self.refuse(F, &m))
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2GetContinuousStates";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "nx", x.len(), self.state_count())?;
        self.initialize_if_dirty(F)?;
        self.core.continuous_states(x);
        Ok(())
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2GetDerivatives";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "nx", dx.len(), self.state_count())?;
        self.initialize_if_dirty(F)?;
        self.core.derivatives(dx).map_err(|m| self.discard(F, &m))
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2GetEventIndicators";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "ni (event indicators)", n, 0)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2GetNominalsOfContinuousStates";
        self.expect_me(F, allowed::NOMINALS)?;
        self.expect_length(F, "nx", out.len(), self.state_count())?;
        self.core.nominals(out);
        Ok(())
    }

    /// fmi2GetDirectionalDerivative: the references checked (unknowns: derivatives or
    /// outputs; knowns: continuous states or Real inputs), then the model's
    /// [`Model::directional_derivative`], where the model provides it.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2GetDirectionalDerivative";
        self.expect(F, allowed::GET)?;
        let checked = self.core.check_directional(unknowns, knowns, seed);
        checked.map_err(|m| self.refuse(F, &m))?;
        self.initialize_if_dirty(F)?;
        let result = self
            .core
            .directional_derivative(unknowns, knowns, seed, out);
        result.map_err(|m| self.refuse(F, &m))
    }

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            interface: self.interface,
            mode: self.mode,
            state: self.core.snapshot(),
        }
    }

    /// Takes back a state of an instance of the same interface.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Result<(), String> {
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

    /// The bytes of an FMU state: its payload in postcard, in the checked envelope.
    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let payload = Payload {
            interface: snapshot.interface,
            mode: snapshot.mode,
            state: snapshot.state.saved(),
        };
        let bytes = postcard::to_stdvec(&payload)
            .map_err(|e| format!("the state cannot be serialized: {e}"))?;
        let info = M::info();
        Ok(serialized::seal(info.identifier, info.guid(), &bytes))
    }

    /// The FMU state in `bytes`, checked as a set is: a state is not trusted more.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let info = M::info();
        let payload = serialized::open(info.identifier, info.guid(), bytes)?;
        let (p, rest): (Payload<M::Saved>, _) = postcard::take_from_bytes(payload)
            .map_err(|e| format!("the state cannot be read: {e}"))?;
        if !rest.is_empty() {
            return Err("the state has trailing bytes".into());
        }
        if p.mode == Fatal {
            return Err("the state is of an instance in the fatal state".into());
        }
        if p.interface != self.interface {
            return Err(format!(
                "the state is of a {:?} instance; this one is {:?}",
                p.interface, self.interface
            ));
        }
        if !p.interface.has(p.mode) {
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
struct Payload<S> {
    interface: Interface,
    mode: Mode,
    state: Saved<S>,
}
