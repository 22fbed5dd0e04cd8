//! One FMU instance: the standard's call-order state machine, values, time and the model.
//! Everything here is safe Rust; the C boundary is in `api.rs`.

use super::blob::{self, Reader, Writer};
use super::description::{Causality, Start};
use super::ffi::*;
use super::log::{Log, Severity};
use super::model::Model;
use super::values::{check_set, check_value, SetPhase, Value, Values};

/// The states of the FMI 2.0 Co-Simulation state machine. `StepInProgress` never occurs:
/// fmi2DoStep returns only when the step is done.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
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
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ];
    pub const SETUP: &[Mode] = &[Instantiated];
    pub const EXIT_INITIALIZATION: &[Mode] = &[InitializationMode];
    pub const TERMINATE: &[Mode] = &[StepComplete, StepFailed];
    pub const GET: &[Mode] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ];
    pub const SET: &[Mode] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Mode] =
        &[StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const DO_STEP: &[Mode] = &[StepComplete];
    pub const CANCEL_STEP: &[Mode] = &[]; // StepInProgress only, which never occurs
    pub const STATUS: &[Mode] = &[StepComplete, StepFailed, Terminated];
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
}

/// A refused or failed call: the status to return (the message is logged already).
pub type Refused = fmi2Status;

impl<M: Model> Instance<M> {
    pub fn new(log: Log) -> Self {
        let info = M::info();
        Instance {
            log,
            mode: Instantiated,
            start_time: 0.0,
            time: 0.0,
            values: Values::start(info.variables),
            dirty: true,
            model: M::new(),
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
    pub fn refuse(&self, function: &str, message: &str) -> Refused {
        self.log
            .message(Severity::Error, &format!("{function}: {message}"));
        fmi2Error
    }

    /// The model could not go on: log, enter the error state.
    fn fail(&mut self, function: &str, message: &str) -> Refused {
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
    pub fn expect(&self, function: &str, modes: &[Mode]) -> Result<(), Refused> {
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

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Refused> {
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

    pub fn enter_initialization_mode(&mut self) -> Result<(), Refused> {
        self.expect("fmi2EnterInitializationMode", allowed::SETUP)?;
        self.mode = InitializationMode;
        self.time = self.start_time;
        self.dirty = true;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Refused> {
        const F: &str = "fmi2ExitInitializationMode";
        self.expect(F, allowed::EXIT_INITIALIZATION)?;
        self.initialize_if_dirty(F)?;
        self.mode = StepComplete;
        Ok(())
    }

    /// In initialization mode the outputs follow the values set so far. A failure leaves the
    /// instance in initialization mode, so the importer can correct a parameter and go on.
    fn initialize_if_dirty(&mut self, function: &str) -> Result<(), Refused> {
        if self.mode != InitializationMode || !self.dirty {
            return Ok(());
        }
        let mut model = self.model.clone();
        let mut values = self.values.clone();
        match model.initialize(self.time, &mut values, &self.log) {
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

    pub fn terminate(&mut self) -> Result<(), Refused> {
        self.expect("fmi2Terminate", allowed::TERMINATE)?;
        self.mode = Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), Refused> {
        self.expect("fmi2Reset", allowed::ALIVE)?;
        self.mode = Instantiated;
        self.start_time = 0.0;
        self.time = 0.0;
        self.values = Values::start(M::info().variables);
        self.dirty = true;
        self.model = M::new();
        self.log.event("reset to the start values");
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Refused> {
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
    ) -> Result<(), Refused> {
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
    ) -> Result<(), Refused> {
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

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<(), Refused> {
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
        match self.model.do_step(current, step, &mut self.values) {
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

    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Vec<u8> {
        let mut w = Writer::default();
        w.u8(mode_code(snapshot.mode));
        w.f64(snapshot.start_time);
        w.f64(snapshot.time);
        w.bool(snapshot.dirty);
        w.u32(snapshot.values.len() as u32);
        for value in snapshot.values.items() {
            match value {
                Value::Real(r) => {
                    w.u8(0);
                    w.f64(*r)
                }
                Value::Integer(i) => {
                    w.u8(1);
                    w.i32(*i)
                }
                Value::Boolean(b) => {
                    w.u8(2);
                    w.bool(*b)
                }
                Value::String(s) => {
                    w.u8(3);
                    w.bytes(s.as_bytes())
                }
            }
        }
        let mut model = Writer::default();
        snapshot.model.save(&mut model);
        w.bytes(&model.into_bytes());
        let info = M::info();
        blob::seal(info.identifier, info.guid(), &w.into_bytes())
    }

    pub fn deserialize(&self, blob: &[u8]) -> Result<Snapshot<M>, String> {
        let info = M::info();
        let payload = blob::open(info.identifier, info.guid(), blob)?;
        let mut r = Reader::new(payload);
        let mode = mode_from_code(r.u8()?)?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        if !start_time.is_finite() || !time.is_finite() {
            return Err("the state's time is not a finite number".into());
        }
        let dirty = r.bool()?;
        let count = r.u32()? as usize;
        if count != info.variables.len() {
            return Err(format!(
                "the state has {count} variables; this FMU has {}",
                info.variables.len()
            ));
        }
        let mut items = Vec::with_capacity(count);
        for v in info.variables {
            let value = match (r.u8()?, v.start) {
                (0, Start::Real(_)) => Value::Real(r.f64()?),
                (1, Start::Integer(_)) => Value::Integer(r.i32()?),
                (2, Start::Boolean(_)) => Value::Boolean(r.bool()?),
                (3, Start::String(_)) => Value::String(
                    std::ffi::CString::new(r.bytes()?)
                        .map_err(|_| format!("{} holds a NUL byte", v.name))?,
                ),
                (tag, _) => {
                    return Err(format!(
                        "{} has type tag {tag}, which is not a {}",
                        v.name,
                        v.start.type_name()
                    ))
                }
            };
            // What an importer could set is checked as a set is: a state is not trusted more.
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                check_value(v, &value).map_err(|e| format!("in the state, {e}"))?;
            }
            items.push(value);
        }
        let mut values = Values::start(info.variables);
        values.replace(items);
        let mut model = M::new();
        let mut model_reader = Reader::new(r.bytes()?);
        model.load(&mut model_reader, &values)?;
        if !model_reader.is_empty() || !r.is_empty() {
            return Err("the state has trailing bytes".into());
        }
        Ok(Snapshot {
            mode,
            start_time,
            time,
            values,
            dirty,
            model,
        })
    }
}

fn mode_code(mode: Mode) -> u8 {
    mode as u8
}

fn mode_from_code(code: u8) -> Result<Mode, String> {
    [
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]
    .into_iter()
    .find(|m| *m as u8 == code)
    .ok_or_else(|| format!("invalid instance state code {code}"))
}
