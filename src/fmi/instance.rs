//! One FMU instance: the standard's call-order state machine, values, time and the model.
//! Everything here is safe Rust; the C boundary is in `api.rs`.

use serde::{Deserialize, Serialize};

use super::description::{Causality, Variable};
use super::ffi::*;
use super::log::{Log, Severity};
use super::model::Model;
use super::resources::Resources;
use super::serialized;
use super::values::{check_set, check_value, SetPhase, Value, Values};

/// The states of the FMI 2.0 Co-Simulation state machine that occur: fmi2DoStep returns only
/// when the step is done, so never `stepInProgress`, nor `stepFailed` or `stepCanceled` (a
/// step that fails is an error, with the instance in `Error`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

use Mode::*;

/// Where each function may be called (FMI 2.0.4, section 4.2.4, the Co-Simulation state table).
pub mod allowed {
    use super::Mode::{self, *};
    pub const ALIVE: &[Mode] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        Terminated,
        Error,
    ];
    pub const SETUP: &[Mode] = &[Instantiated];
    pub const EXIT_INITIALIZATION: &[Mode] = &[InitializationMode];
    pub const TERMINATE: &[Mode] = &[StepComplete];
    pub const GET: &[Mode] = &[InitializationMode, StepComplete, Terminated, Error];
    pub const SET: &[Mode] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Mode] = &[StepComplete, Terminated, Error];
    pub const DO_STEP: &[Mode] = &[StepComplete];
    pub const STATUS: &[Mode] = &[StepComplete, Terminated];
}

/// What fmi2GetFMUstate saves: everything that makes up the instance's simulation state.
#[derive(Clone)]
pub struct Snapshot<M> {
    mode: Mode,
    start_time: f64,
    time: f64,
    values: Values,
    dirty: bool,
    model: M,
}

pub struct Instance<M: Model> {
    pub log: Log,
    mode: Mode,
    start_time: f64,
    time: f64,
    values: Values,
    /// A value was set in initialization mode since the model last initialized.
    dirty: bool,
    model: M,
    /// Where the FMU's files are, for the model (fmi2Reset makes it anew).
    resources: Resources,
}

/// The status of a call that was refused or failed, its message logged already.
pub type ErrorStatus = fmi2Status;

impl<M: Model> Instance<M> {
    pub fn new(log: Log) -> Self {
        Self::with_resources(log, Resources::none())
    }

    /// An instance whose model finds its files in `resources`.
    pub fn with_resources(log: Log, resources: Resources) -> Self {
        let info = M::info();
        Instance {
            log,
            mode: Instantiated,
            start_time: 0.0,
            time: 0.0,
            values: Values::start(info.variables),
            dirty: true,
            model: M::with_resources(&resources),
            resources,
        }
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    /// Logs an error for `function` and returns fmi2Error; the instance is unchanged.
    pub fn refuse(&self, function: &str, message: &str) -> ErrorStatus {
        self.log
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
        self.log.message(
            Severity::Fatal,
            &format!("{function}: internal error: {message}"),
        );
    }

    pub fn discard(&self, function: &str, message: &str) -> fmi2Status {
        self.log
            .message(Severity::Discard, &format!("{function}: {message}"));
        fmi2Discard
    }

    /// Checks the call order: `function` may be called only in `modes`.
    pub fn expect(&self, function: &str, modes: &[Mode]) -> Result<(), ErrorStatus> {
        if modes.contains(&self.mode) {
            Ok(())
        } else {
            let allowed: Vec<String> = modes.iter().map(|m| format!("{m:?}")).collect();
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
        if !start.is_finite() {
            return Err(self.refuse(F, &format!("startTime = {start} is not a finite number")));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return Err(self.refuse(
                    F,
                    &format!("stopTime = {stop} is before startTime = {start}"),
                ));
            }
        }
        self.start_time = start;
        self.time = start;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2EnterInitializationMode", allowed::SETUP)?;
        self.mode = InitializationMode;
        self.time = self.start_time;
        self.dirty = true;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2ExitInitializationMode";
        self.expect(F, allowed::EXIT_INITIALIZATION)?;
        self.initialize_if_dirty(F)?;
        self.mode = StepComplete;
        Ok(())
    }

    /// In initialization mode the outputs follow the values set so far. A failure leaves the
    /// instance in initialization mode, so the importer can correct a parameter and go on.
    fn initialize_if_dirty(&mut self, function: &str) -> Result<(), ErrorStatus> {
        if self.mode != InitializationMode || !self.dirty {
            return Ok(());
        }
        let mut model = self.model.clone();
        let mut values = self.values.clone();
        let result = model
            .initialize(self.time, &mut values, &self.log)
            .and_then(|()| finite_outputs::<M>(&values));
        match result {
            Ok(()) => {
                self.model = model;
                self.values = values;
                self.dirty = false;
                Ok(())
            }
            Err(message) => {
                Err(self.refuse(function, &format!("initialization failed: {message}")))
            }
        }
    }

    pub fn terminate(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2Terminate", allowed::TERMINATE)?;
        self.mode = Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), ErrorStatus> {
        self.expect("fmi2Reset", allowed::ALIVE)?;
        self.mode = Instantiated;
        self.start_time = 0.0;
        self.time = 0.0;
        self.values = Values::start(M::info().variables);
        self.dirty = true;
        self.model = M::with_resources(&self.resources);
        self.log.event("reset to the start values");
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2SetDebugLogging";
        self.expect(F, allowed::ALIVE)?;
        self.log
            .set_categories(on, categories)
            .map_err(|m| self.refuse(F, &m))
    }

    /// Reads variables for fmi2Get{Real,Integer,Boolean,String}; `read` turns each value into
    /// the C value or says the type is wrong.
    pub fn get<T>(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        out: &mut [T],
        mut read: impl FnMut(&Value) -> Option<T>,
    ) -> Result<(), ErrorStatus> {
        self.expect(function, allowed::GET)?;
        self.initialize_if_dirty(function)?;
        let variables = M::info().variables;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let Some(value) = self.values.get(*vr as usize) else {
                return Err(self.refuse(
                    function,
                    &format!(
                        "value reference {vr} does not exist (this FMU has 0..{})",
                        variables.len() - 1
                    ),
                ));
            };
            match read(value) {
                Some(v) => *slot = v,
                None => {
                    let v = &variables[*vr as usize];
                    return Err(self.refuse(
                        function,
                        &format!(
                            "{} (value reference {vr}) is a {}",
                            v.name,
                            v.start.type_name()
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Writes variables for fmi2Set*: every value is checked before any is stored, so a
    /// refused call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        self.expect(function, allowed::SET)?;
        let phase = if self.mode == StepComplete {
            SetPhase::Running
        } else {
            SetPhase::BeforeStart
        };
        let variables = M::info().variables;
        for (vr, value) in vrs.iter().zip(&values) {
            if let Err(message) = check_set(variables, *vr, value, phase) {
                return Err(self.refuse(function, &message));
            }
        }
        for (vr, value) in vrs.iter().zip(values) {
            self.values.store(*vr as usize, value);
        }
        if self.mode != StepComplete {
            self.dirty = true;
        }
        Ok(())
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<(), ErrorStatus> {
        const F: &str = "fmi2DoStep";
        self.expect(F, allowed::DO_STEP)?;
        if !step.is_finite() || step <= 0.0 {
            return Err(self.refuse(
                F,
                &format!("communicationStepSize = {step}; it must be a finite number > 0"),
            ));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !current.is_finite() || (current - self.time).abs() > tolerance {
            return Err(self.refuse(
                F,
                &format!(
                    "currentCommunicationPoint = {current} is not this FMU's time {}",
                    self.time
                ),
            ));
        }
        let result = self
            .model
            .do_step(current, step, &mut self.values)
            .and_then(|()| finite_outputs::<M>(&self.values));
        match result {
            Ok(()) => {
                self.time = current + step;
                Ok(())
            }
            Err(message) => {
                Err(self.fail(F, &format!("step from t = {current} s failed: {message}")))
            }
        }
    }

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            mode: self.mode,
            start_time: self.start_time,
            time: self.time,
            values: self.values.clone(),
            dirty: self.dirty,
            model: self.model.clone(),
        }
    }

    pub fn restore(&mut self, snapshot: &Snapshot<M>) {
        self.mode = snapshot.mode;
        self.start_time = snapshot.start_time;
        self.time = snapshot.time;
        self.values = snapshot.values.clone();
        self.dirty = snapshot.dirty;
        self.model = snapshot.model.clone();
    }

    /// The bytes of an FMU state: its payload in postcard, in the checked envelope.
    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let payload = Payload {
            mode: snapshot.mode,
            start_time: snapshot.start_time,
            time: snapshot.time,
            dirty: snapshot.dirty,
            values: snapshot.values.items().to_vec(),
            model: snapshot.model.save(),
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
        if !p.start_time.is_finite() || !p.time.is_finite() {
            return Err("the state's time is not a finite number".into());
        }
        if p.values.len() != info.variables.len() {
            return Err(format!(
                "the state has {} variables; this FMU has {}",
                p.values.len(),
                info.variables.len()
            ));
        }
        for (v, value) in info.variables.iter().zip(&p.values) {
            if value.type_name() != v.start.type_name() {
                return Err(format!(
                    "{} holds a {}, not a {}",
                    v.name,
                    value.type_name(),
                    v.start.type_name()
                ));
            }
            // What an importer could set is checked as a set is.
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                check_value(v, value).map_err(|e| format!("in the state, {e}"))?;
            }
        }
        let mut values = Values::start(info.variables);
        values.replace(p.values);
        let mut model = M::with_resources(&self.resources);
        model.load(p.model, &values)?;
        Ok(Snapshot {
            mode: p.mode,
            start_time: p.start_time,
            time: p.time,
            values,
            dirty: p.dirty,
            model,
        })
    }
}

/// Refuses computed values that are not finite, naming the first: results that make no sense
/// (parameters or inputs beyond any flight's range) are never passed on as numbers.
fn finite_outputs<M: Model>(values: &Values) -> Result<(), String> {
    let computed = |v: &Variable| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Local
        )
    };
    match M::info()
        .variables
        .iter()
        .zip(values.items())
        .find(|(v, value)| matches!(value, Value::Real(r) if !r.is_finite()) && computed(v))
    {
        Some((v, Value::Real(r))) => Err(format!(
            "the output {} = {r} is not finite (parameters or inputs out of any flight's range)",
            v.name
        )),
        _ => Ok(()),
    }
}

/// What a serialized FMU state holds: the instance's part of a [`Snapshot`] and what the
/// model saves.
#[derive(Serialize, Deserialize)]
struct Payload<S> {
    mode: Mode,
    start_time: f64,
    time: f64,
    dirty: bool,
    values: Vec<Value>,
    model: S,
}
