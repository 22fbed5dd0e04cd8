//! The values of an instance's variables, indexed by value reference, and the checks every
//! set goes through.

use std::ffi::CString;

use serde::{Deserialize, Serialize};

use super::variable::{Causality, Start, Variability, Variable};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(CString),
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }
}

/// Where in its life an instance is, as far as setting values is concerned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    /// Instantiated or initialization mode: parameters and inputs.
    BeforeStart,
    /// Stepping: inputs and tunable parameters only.
    Running,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    items: Vec<Value>,
}

impl Values {
    pub fn start(variables: &[Variable]) -> Self {
        let items = variables
            .iter()
            .map(|v| match v.start_value() {
                Start::Real(r) => Value::Real(r),
                Start::Integer(i) => Value::Integer(i),
                Start::Boolean(b) => Value::Boolean(b),
                Start::String(s) => Value::String(CString::new(s).unwrap_or_default()),
            })
            .collect();
        Values { items }
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    pub fn get(&self, vr: usize) -> Option<&Value> {
        self.items.get(vr)
    }

    pub fn items(&self) -> &[Value] {
        &self.items
    }

    /// Replaces all values (a restored FMU state); the caller has checked the types.
    pub(crate) fn replace(&mut self, items: Vec<Value>) {
        self.items = items;
    }

    /// The Real at `vr`. A model asking for a Real where its own table declares another type
    /// is a bug in the model, so this panics (the FMI layer turns that into fmi2Fatal).
    pub fn real(&self, vr: impl Into<u32>) -> f64 {
        match self.items[vr.into() as usize] {
            Value::Real(r) => r,
            ref other => panic!("model bug: variable is a {}, not a Real", other.type_name()),
        }
    }
    pub fn integer(&self, vr: impl Into<u32>) -> i32 {
        match self.items[vr.into() as usize] {
            Value::Integer(i) => i,
            ref other => panic!(
                "model bug: variable is a {}, not an Integer",
                other.type_name()
            ),
        }
    }
    pub fn boolean(&self, vr: impl Into<u32>) -> bool {
        match self.items[vr.into() as usize] {
            Value::Boolean(b) => b,
            ref other => panic!(
                "model bug: variable is a {}, not a Boolean",
                other.type_name()
            ),
        }
    }
    pub fn string(&self, vr: impl Into<u32>) -> &str {
        match &self.items[vr.into() as usize] {
            Value::String(s) => s.to_str().unwrap_or(""),
            other => panic!(
                "model bug: variable is a {}, not a String",
                other.type_name()
            ),
        }
    }

    /// Writes a computed value (an output); models call this, users go through [`check_set`].
    pub fn set_real(&mut self, vr: impl Into<u32>, value: f64) {
        self.items[vr.into() as usize] = Value::Real(value);
    }

    pub fn set_integer(&mut self, vr: impl Into<u32>, value: i32) {
        self.items[vr.into() as usize] = Value::Integer(value);
    }

    pub fn set_boolean(&mut self, vr: impl Into<u32>, value: bool) {
        self.items[vr.into() as usize] = Value::Boolean(value);
    }

    /// Writes a String (for tools that drive a model directly; importers go through
    /// [`check_set`]).
    pub fn set_string(&mut self, vr: impl Into<u32>, value: &str) {
        self.items[vr.into() as usize] =
            Value::String(CString::new(value.replace('\0', " ")).unwrap_or_default());
    }

    /// Stores a value that [`check_set`] accepted.
    pub(crate) fn store(&mut self, vr: usize, value: Value) {
        self.items[vr] = value;
    }
}

/// Whether `value` may be written to variable `vr` now; the message names the variable, what
/// is wrong and what would be right.
pub fn check_set(
    variables: &[Variable],
    vr: u32,
    value: &Value,
    phase: SetPhase,
) -> Result<(), String> {
    let Some(v) = variables.get(vr as usize) else {
        return Err(format!(
            "value reference {vr} does not exist (this FMU has value references 0..{})",
            variables.len().saturating_sub(1)
        ));
    };
    let declared = v.start.type_name();
    if declared != value.type_name() {
        return Err(format!(
            "{} (value reference {vr}) is a {declared}, not a {}",
            v.name,
            value.type_name()
        ));
    }
    match (v.causality, v.variability, phase) {
        (Causality::Output | Causality::CalculatedParameter | Causality::Local, _, _) => {
            return Err(format!(
                "{} is computed by the FMU ({:?}); it cannot be set",
                v.name, v.causality
            ));
        }
        (Causality::Parameter, Variability::Fixed | Variability::Constant, SetPhase::Running) => {
            return Err(format!(
                "{} is a fixed parameter: it can be set only until initialization mode is left (reset the instance to change it)",
                v.name
            ));
        }
        _ => {}
    }
    check_value(v, value)
}

/// Whether `value` is a valid value of `v`: finite and within its declared range.
pub fn check_value(v: &Variable, value: &Value) -> Result<(), String> {
    match *value {
        Value::Real(r) if !r.is_finite() => Err(format!(
            "{} = {r} is not a finite number; valid range {}",
            v.name,
            v.range_text()
        )),
        Value::Real(r) if r < v.min || r > v.max => Err(format!(
            "{} = {r} is outside its valid range {}",
            v.name,
            v.range_text()
        )),
        Value::Integer(i) if (i as f64) < v.min || (i as f64) > v.max => Err(format!(
            "{} = {i} is outside its valid range {}",
            v.name,
            v.range_text()
        )),
        _ => Ok(()),
    }
}
