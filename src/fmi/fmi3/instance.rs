//! An FMI 3.0 instance: the standard's state machine (FMI 3.0 section 2.3) around the
//! version-neutral [`crate::fmi::Instance`], as `fmi2::Instance` is FMI 2.0's. Co-Simulation
//! without Event Mode (`hasEventMode = false`): Instantiated, Initialization Mode, Step Mode,
//! Terminated; Model Exchange: Event Mode and Continuous-Time Mode in place of Step Mode.
//! Configuration Mode, Clock Activation Mode and Intermediate Update Mode never occur (this
//! FMU has no structural parameters, no clocks and no intermediate update). Everything here
//! is safe Rust; the C boundary is in `common.rs`, `cosimulation.rs` and `model_exchange.rs`.

use serde::{Deserialize, Serialize};

use super::ffi::*;
use crate::fmi::instance::{Instance as Core, Saved, State};
use crate::fmi::log::{Log, Severity};
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::serialized;
use crate::fmi::values::{SetPhase, Value, Values};
use crate::fmi::{Causality, Variability};

/// The states of FMI 3.0's state machine that occur here. (New variants go last: a
/// serialized state holds the variant's index.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
    Fatal,
}

use Mode::*;

/// The interface an instance was instantiated for (fmi3InstantiateCoSimulation or
/// fmi3InstantiateModelExchange).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    fn has(self, mode: Mode) -> bool {
        match self {
            Interface::CoSimulation => !matches!(mode, EventMode | ContinuousTimeMode),
            Interface::ModelExchange => mode != StepMode,
        }
    }
}

/// Where each function may be called (FMI 3.0 section 2.3's state table, both interfaces in
/// one: an instance is only ever in the modes of its interface).
pub mod allowed {
    use super::Mode::{self, *};
    pub const ALIVE: &[Mode] = &[
        Instantiated,
        InitializationMode,
        StepMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const ENTER_INITIALIZATION: &[Mode] = &[Instantiated];
    pub const EXIT_INITIALIZATION: &[Mode] = &[InitializationMode];
    pub const TERMINATE: &[Mode] = &[StepMode, EventMode, ContinuousTimeMode];
    pub const GET: &[Mode] = &[
        InitializationMode,
        StepMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const SET: &[Mode] = &[
        Instantiated,
        InitializationMode,
        StepMode,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const DO_STEP: &[Mode] = &[StepMode];
    pub const OUTPUT_DERIVATIVES: &[Mode] = &[StepMode, Terminated, Error];
    pub const ENTER_EVENT_MODE: &[Mode] = &[EventMode, ContinuousTimeMode];
    pub const EVENT_MODE: &[Mode] = &[EventMode];
    pub const CONTINUOUS_TIME_MODE: &[Mode] = &[ContinuousTimeMode];
    pub const SET_TIME: &[Mode] = &[EventMode, ContinuousTimeMode];
    pub const GET_STATES: &[Mode] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const NOMINALS: &[Mode] = &[
        Instantiated,
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
}

/// What fmi3UpdateDiscreteStates reports: no discrete states, no events, so all false.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteStates {
    pub update_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// What fmi3GetFMUState saves: the instance's state and where in the state machine it was.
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
pub type ErrorStatus = fmi3Status;

impl<M: Model> Instance<M> {
    /// An instance of `interface` (Model Exchange only for a model that implements it: the
    /// caller, fmi3InstantiateModelExchange, checks).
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

    pub fn log(&self) -> &Log {
        &self.core.log
    }

    /// Logs an error for `function` and returns fmi3Error; the instance is unchanged.
    pub fn refuse(&self, function: &str, message: &str) -> ErrorStatus {
        self.core
            .log
            .message(Severity::Error, &format!("{function}: {message}"));
        fmi3Error
    }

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

    pub fn discard(&self, function: &str, message: &str) -> fmi3Status {
        self.core
            .log
            .message(Severity::Discard, &format!("{function}: {message}"));
        fmi3Discard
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
            return Ok(());
        }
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

    /// fmi3EnterInitializationMode: the experiment's start and stop time, then
    /// initialization. The tolerance is for the model's own integrator, which has none to set.
    pub fn enter_initialization_mode(
        &mut self,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3EnterInitializationMode";
        self.expect(F, allowed::ENTER_INITIALIZATION)?;
        (self.core.set_experiment(start, stop)).map_err(|m| self.refuse(F, &m))?;
        self.mode = InitializationMode;
        self.core.begin_initialization();
        Ok(())
    }

    /// Initializes (a trim, in the plants) and enters Step Mode (Co-Simulation) or Event Mode
    /// (Model Exchange).
    pub fn exit_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3ExitInitializationMode";
        self.expect(F, allowed::EXIT_INITIALIZATION)?;
        self.initialize_if_dirty(F)?;
        if self.interface == Interface::ModelExchange {
            (self.core.model())
                .check_model_exchange(self.core.values())
                .map_err(|m| self.refuse(F, &m))?;
        }
        self.mode = match self.interface {
            Interface::CoSimulation => StepMode,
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

    /// Model Exchange: the outputs computed again when a state, an input or the time changed
    /// (fmi3Discard where the model is not defined).
    fn update_outputs(&mut self, function: &str) -> Result<(), ErrorStatus> {
        self.core
            .update_outputs()
            .map_err(|m| self.discard(function, &m))
    }

    pub fn terminate(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi3Terminate", allowed::TERMINATE)?;
        self.mode = Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi3Reset", allowed::ALIVE)?;
        self.mode = Instantiated;
        self.core.reset();
        self.core.log.event("reset to the start values");
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3SetDebugLogging";
        self.expect(F, allowed::ALIVE)?;
        let result = self.core.log.set_categories(on, categories);
        result.map_err(|m| self.refuse(F, &m))
    }

    /// Reads variables for fmi3Get{Float64,Int32,Boolean,String}; `read` turns each value
    /// into the C value or says the type is wrong. `time` (the independent variable, value
    /// reference [`time_reference`]) is read as the instance's time.
    pub fn get<T>(
        &mut self,
        function: &str,
        vrs: &[fmi3ValueReference],
        out: &mut [T],
        mut read: impl FnMut(&Value) -> Option<T>,
    ) -> Result<(), ErrorStatus> {
        self.expect(function, allowed::GET)?;
        self.initialize_if_dirty(function)?;
        self.update_outputs(function)?;
        let time = time_reference::<M>();
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let value = if *vr == time {
                Value::Real(self.time())
            } else {
                let Some(value) = self.core.values().get(*vr as usize) else {
                    return Err(self.refuse(
                        function,
                        &format!("value reference {vr} does not exist (this FMU has 0..{time})"),
                    ));
                };
                value.clone()
            };
            match read(&value) {
                Some(v) => *slot = v,
                None => {
                    let (name, type_name) = if *vr == time {
                        ("time", "Float64")
                    } else {
                        let v = &M::info().variables[*vr as usize];
                        (v.name, type_name(v.start.type_name()))
                    };
                    return Err(self.refuse(
                        function,
                        &format!("{name} (value reference {vr}) is a {type_name}"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Writes variables for fmi3Set*: every value is checked before any is stored, so a
    /// refused call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi3ValueReference],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        self.expect(function, allowed::SET)?;
        if vrs.contains(&time_reference::<M>()) {
            return Err(self.refuse(
                function,
                "time is the independent variable: it cannot be set (fmi3SetTime sets it in Model Exchange)",
            ));
        }
        let mode = self.mode;
        let phase = match mode {
            StepMode | EventMode | ContinuousTimeMode => SetPhase::Running,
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

    /// fmi3DoStep; returns the time reached (`lastSuccessfulTime`).
    pub fn do_step(&mut self, current: f64, step: f64) -> Result<f64, ErrorStatus> {
        const F: &str = "fmi3DoStep";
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
        Ok(self.time())
    }

    // Model Exchange (FMI 3.0 section 3): no event indicators, no time events, no discrete
    // states; the state machine and the continuous states.

    pub fn state_count(&self) -> usize {
        self.core.state_count()
    }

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

    pub fn expect_me(&self, function: &str, modes: &[Mode]) -> Result<(), ErrorStatus> {
        self.expect_interface(function, Interface::ModelExchange)?;
        self.expect(function, modes)
    }

    pub fn enter_event_mode(&mut self) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3EnterEventMode";
        if self.interface == Interface::CoSimulation {
            return Err(self.refuse(
                F,
                "this Co-Simulation FMU has no Event Mode (hasEventMode = false)",
            ));
        }
        self.expect(F, allowed::ENTER_EVENT_MODE)?;
        self.mode = EventMode;
        Ok(())
    }

    pub fn update_discrete_states(&mut self) -> Result<DiscreteStates, ErrorStatus> {
        self.expect_me("fmi3UpdateDiscreteStates", allowed::EVENT_MODE)?;
        Ok(DiscreteStates::default())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect_me("fmi3EnterContinuousTimeMode", allowed::EVENT_MODE)?;
        self.mode = ContinuousTimeMode;
        Ok(())
    }

    /// (enterEventMode, terminateSimulation): never, this FMU has no step events.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), ErrorStatus> {
        self.expect_me("fmi3CompletedIntegratorStep", allowed::CONTINUOUS_TIME_MODE)?;
        Ok((false, false))
    }

    pub fn set_time(&mut self, time: f64) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3SetTime";
        self.expect_me(F, allowed::SET_TIME)?;
        self.core.set_time(time).map_err(|m| self.refuse(F, &m))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3SetContinuousStates";
        self.expect_me(F, allowed::CONTINUOUS_TIME_MODE)?;
        self.expect_length(F, "nContinuousStates", x.len(), self.state_count())?;
        let result = self.core.set_continuous_states(x);
        result.map_err(|m| self.refuse(F, &m))
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetContinuousStates";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "nContinuousStates", x.len(), self.state_count())?;
        self.initialize_if_dirty(F)?;
        self.core.continuous_states(x);
        Ok(())
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetContinuousStateDerivatives";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "nContinuousStates", dx.len(), self.state_count())?;
        self.initialize_if_dirty(F)?;
        self.core.derivatives(dx).map_err(|m| self.discard(F, &m))
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetEventIndicators";
        self.expect_me(F, allowed::GET_STATES)?;
        self.expect_length(F, "nEventIndicators", n, 0)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetNominalsOfContinuousStates";
        self.expect_me(F, allowed::NOMINALS)?;
        self.expect_length(F, "nContinuousStates", out.len(), self.state_count())?;
        self.core.nominals(out);
        Ok(())
    }

    /// fmi3GetDirectionalDerivative: `sensitivity = J · seed`, J the partial derivatives of
    /// `unknowns` with respect to `knowns` (checked as in FMI 2.0: unknowns derivatives or
    /// outputs, knowns continuous states or Float64 inputs).
    pub fn directional_derivative(
        &mut self,
        function: &str,
        unknowns: &[fmi3ValueReference],
        knowns: &[fmi3ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ErrorStatus> {
        self.expect(function, allowed::GET)?;
        let checked = self.core.check_directional(unknowns, knowns, seed);
        checked.map_err(|m| self.refuse(function, &m))?;
        self.initialize_if_dirty(function)?;
        let result = self
            .core
            .directional_derivative(unknowns, knowns, seed, out);
        result.map_err(|m| self.refuse(function, &m))
    }

    /// fmi3GetAdjointDerivative: `sensitivity = Jᵀ · seed` (seed one number per unknown,
    /// sensitivity one per known), from the same exact partials: column j of J is the
    /// directional derivative along known j.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[fmi3ValueReference],
        knowns: &[fmi3ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetAdjointDerivative";
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(self.refuse(F, &format!("seed holds {v}, not a finite number")));
        }
        let mut column = vec![0.0; unknowns.len()];
        for (j, slot) in out.iter_mut().enumerate() {
            let mut unit = vec![0.0; knowns.len()];
            unit[j] = 1.0;
            self.directional_derivative(F, unknowns, knowns, &unit, &mut column)?;
            *slot = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        if out.is_empty() {
            // No knowns: nothing to compute, but the call is checked all the same.
            self.directional_derivative(F, unknowns, knowns, &[], &mut column)?;
        }
        Ok(())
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

    /// The bytes of an FMU state in the envelope FMI 2.0's use, sealed with the FMI 3.0
    /// instantiation token (so neither version takes the other's).
    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let payload = Payload {
            interface: snapshot.interface,
            mode: snapshot.mode,
            state: snapshot.state.saved(),
        };
        let bytes = postcard::to_stdvec(&payload)
            .map_err(|e| format!("the state cannot be serialized: {e}"))?;
        let info = M::info();
        let token = info.instantiation_token();
        Ok(serialized::seal(info.identifier, token, &bytes))
    }

    /// The FMU state in `bytes`, checked as a set is: a state is not trusted more.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let info = M::info();
        let payload = serialized::open(info.identifier, info.instantiation_token(), bytes)?;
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

/// The value reference of `time`, the independent variable FMI 3.0 asks for: the one after
/// the model's variables (theirs are the same as in FMI 2.0).
pub fn time_reference<M: Model>() -> fmi3ValueReference {
    M::info().variables.len() as fmi3ValueReference
}

/// FMI 3.0's name of a core type.
pub fn type_name(core: &str) -> &'static str {
    match core {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        _ => "String",
    }
}

#[derive(Serialize, Deserialize)]
struct Payload<S> {
    interface: Interface,
    mode: Mode,
    state: Saved<S>,
}
