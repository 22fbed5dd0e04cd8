//! The C boundary every FMI version shares: what an instance pointer (`fmi2Component`,
//! `fmi3Instance`) and an FMU state pointer (`fmi2FMUstate`, `fmi3FMUState`) point to, the
//! entry that catches panics (they never cross into C: the instance goes to the fatal state
//! and Fatal is returned) and checks the instance pointer, C arrays and strings, and the
//! functions whose C signatures differ between the versions in their types only: the FMU
//! states, debug logging, the Model Exchange arrays. The versions' `common.rs`,
//! `cosimulation.rs` and `model_exchange.rs` call these with their names and types.
//!
//! # Safety
//! Each function takes its pointers as the FMI standards define them: NULL or valid for the
//! given length. NULL, foreign instance and state pointers are refused; a dangling one cannot
//! be detected.
#![allow(clippy::missing_safety_doc)]

use std::any::Any;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::info::ModelInfo;
use super::log::{Log, Severity};
use super::machine::{ErrorStatus, Interface, Machine, Snapshot, Status, Version, FATAL, OK};
use super::model::Model;
use super::resources::Resources;
use super::values::Value;

/// What an instance pointer points to.
struct Handle<M: Model, V: Version> {
    tag: u64,
    instance: Machine<M, V>,
    /// The FMU states this instance made (get or deserialize) and has not freed: freeing the
    /// instance frees them.
    states: Vec<*mut StateHandle<M, V>>,
}

/// What an FMU state pointer points to.
struct StateHandle<M: Model, V: Version> {
    tag: u64,
    /// The instance that made it and frees it.
    owner: *const Handle<M, V>,
    snapshot: Snapshot<M, V>,
}

/// What tells one version's pointers from those of the other and from each other.
pub trait Tags: Version {
    /// Mixed into the model's tag (a hash of its GUID): an instance's and a state's.
    const INSTANCE_TAG: u64;
    const STATE_TAG: u64;
    /// How the version spells "FMU state" in its function names and messages.
    const FMU_STATE: &'static str;
    /// fmi2DeSerializeFMUstate, fmi3DeserializeFMUState.
    const DESERIALIZE: &'static str;
}

fn instance_tag<M: Model, V: Tags>() -> u64 {
    M::info().tag() ^ V::INSTANCE_TAG
}
fn state_tag<M: Model, V: Tags>() -> u64 {
    M::info().tag() ^ V::STATE_TAG
}

unsafe fn handle<'a, M: Model, V: Tags>(c: *mut c_void) -> Option<&'a mut Handle<M, V>> {
    let handle = (c as *mut Handle<M, V>).as_mut()?;
    (handle.tag == instance_tag::<M, V>()).then_some(handle)
}

fn panic_message(panic: &(dyn Any + Send)) -> String {
    if let Some(s) = panic.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = panic.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_string()
    }
}

/// Runs `body` on the instance behind `c`, turning a panic into Fatal.
pub unsafe fn with_instance<M: Model, V: Tags>(
    c: *mut c_void,
    function: &str,
    body: impl FnOnce(&mut Machine<M, V>) -> Result<Status, ErrorStatus>,
) -> Status {
    with_handle::<M, V>(c, function, |h| body(&mut h.instance))
}

/// [`with_instance`] for the functions that also need the instance's FMU states.
unsafe fn with_handle<M: Model, V: Tags>(
    c: *mut c_void,
    function: &str,
    body: impl FnOnce(&mut Handle<M, V>) -> Result<Status, ErrorStatus>,
) -> Status {
    // Without a valid instance there is no logger to explain this: only the status is left.
    let Some(handle) = handle::<M, V>(c) else {
        return super::machine::ERROR;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *handle))) {
        Ok(Ok(status)) | Ok(Err(status)) => status,
        Err(panic) => {
            handle.instance.fatal(function, &panic_message(&*panic));
            FATAL
        }
    }
}

pub fn done(result: Result<(), ErrorStatus>) -> Result<Status, ErrorStatus> {
    result.map(|()| OK)
}

/// A C array as a slice; `None` for a NULL pointer with a non-zero length.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

pub fn null<M: Model, V: Version>(
    instance: &Machine<M, V>,
    function: &str,
    argument: &str,
) -> ErrorStatus {
    instance.refuse(function, &format!("{argument} is NULL"))
}

pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// What an instantiation function was given, as the version reads its arguments.
pub struct Instantiation<'a> {
    /// The C function, for the messages.
    pub function: &'a str,
    pub name: &'a str,
    pub log: Log,
    /// The interface asked for, or why it cannot be (given the model's metadata).
    pub interface: &'a dyn Fn(&ModelInfo) -> Result<Interface, String>,
    /// What the token is called (GUID, instantiationToken) and the one given.
    pub token: (&'a str, Option<&'a str>),
    pub resources: &'a dyn Fn() -> Resources,
}

/// A new instance of `M`, its pointer; NULL, with the reason logged, where the instance name
/// is empty, the interface cannot be had or the token is not this binary's.
pub fn instantiate<M: Model, V: Tags>(i: Instantiation) -> *mut c_void {
    let refuse = |message: String| {
        (i.log).message(Severity::Error, &format!("{}: {message}", i.function));
        std::ptr::null_mut()
    };
    let info = M::info();
    if i.name.trim().is_empty() {
        return refuse("instanceName must be a non-empty string".into());
    }
    let interface = match (i.interface)(info) {
        Ok(interface) => interface,
        Err(message) => return refuse(message),
    };
    let expected = V::token(info);
    match i.token {
        (_, Some(t)) if t == expected => {}
        (name, t) => {
            return refuse(format!(
                "{name} {} does not match this binary's {expected}: the modelDescription.xml is not this FMU's",
                t.unwrap_or("(NULL)")
            ))
        }
    }
    (i.log).event(&format!(
        "instantiated {} {expected} for {interface:?}",
        info.identifier
    ));
    let handle = Box::new(Handle {
        tag: instance_tag::<M, V>(),
        instance: Machine::<M, V>::of(interface, i.log, (i.resources)()),
        states: Vec::new(),
    });
    Box::into_raw(handle) as *mut c_void
}

pub unsafe fn free_instance<M: Model, V: Tags>(c: *mut c_void) {
    if handle::<M, V>(c).is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            let mut handle = Box::from_raw(c as *mut Handle<M, V>);
            handle.tag = 0;
            for state in handle.states.drain(..) {
                drop_state(state);
            }
            drop(handle);
        }));
    }
}

pub unsafe fn set_debug_logging<M: Model, V: Tags>(
    c: *mut c_void,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> Status {
    let f = &V::function("SetDebugLogging");
    with_instance::<M, V>(c, f, |i| {
        let Some(pointers) = slice(categories, n_categories) else {
            return Err(null(i, f, "categories"));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            match c_str(p) {
                Some(name) => names.push(name),
                None => return Err(i.refuse(f, "a category is NULL or not UTF-8")),
            }
        }
        done(i.set_debug_logging(logging_on, &names))
    })
}

/// The values of a set function, each converted by `convert` (an error names the value
/// reference).
pub fn values<M: Model, V: Version, T: Copy>(
    i: &Machine<M, V>,
    function: &str,
    vrs: &[u32],
    inputs: &[T],
    convert: impl Fn(T) -> Result<Value, String>,
) -> Result<Vec<Value>, ErrorStatus> {
    let mut values = Vec::with_capacity(vrs.len());
    for (vr, &v) in vrs.iter().zip(inputs) {
        match convert(v) {
            Ok(v) => values.push(v),
            Err(message) => {
                return Err(i.refuse(function, &format!("value reference {vr}: {message}")))
            }
        }
    }
    Ok(values)
}

pub fn read_real(v: &Value) -> Option<f64> {
    match v {
        Value::Real(r) => Some(*r),
        _ => None,
    }
}

pub fn read_integer(v: &Value) -> Option<i32> {
    match v {
        Value::Integer(i) => Some(*i),
        _ => None,
    }
}

/// The strings stay valid until the next call that changes them, as the standards require.
pub fn read_string(v: &Value) -> Option<*const c_char> {
    match v {
        Value::String(s) => Some(s.as_ptr()),
        _ => None,
    }
}

/// A C string to set, checked.
pub unsafe fn string_value(p: *const c_char) -> Result<Value, String> {
    if p.is_null() {
        return Err("the string is NULL".into());
    }
    let s = CStr::from_ptr(p);
    s.to_str()
        .map_err(|_| "the string is not UTF-8".to_string())?;
    Ok(Value::String(CString::from(s)))
}

/// Co-Simulation's output derivatives: none (`maxOutputDerivativeOrder = 0`).
pub unsafe fn no_output_derivatives<M: Model, V: Tags>(c: *mut c_void, function: &str) -> Status {
    with_instance::<M, V>(c, function, |i| {
        i.expect_interface(function, Interface::CoSimulation)?;
        i.expect(function, &V::OUTPUT_DERIVATIVES)?;
        Err(i.refuse(
            function,
            "this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)",
        ))
    })
}

// The FMU states.

unsafe fn state_handle<'a, M: Model, V: Tags>(
    state: *mut c_void,
) -> Option<&'a mut StateHandle<M, V>> {
    let handle = (state as *mut StateHandle<M, V>).as_mut()?;
    (handle.tag == state_tag::<M, V>()).then_some(handle)
}

/// Stores `snapshot` in `*state`: over the one there, or in a new one that `owner` keeps.
unsafe fn put_state<M: Model, V: Tags>(
    owner: &mut Handle<M, V>,
    state: *mut *mut c_void,
    snapshot: Snapshot<M, V>,
) {
    match state_handle::<M, V>(*state) {
        Some(existing) => existing.snapshot = snapshot,
        None => {
            let new = Box::into_raw(Box::new(StateHandle {
                tag: state_tag::<M, V>(),
                owner: owner as *const Handle<M, V>,
                snapshot,
            }));
            owner.states.push(new);
            *state = new as *mut c_void;
        }
    }
}

unsafe fn drop_state<M: Model, V: Version>(state: *mut StateHandle<M, V>) {
    let mut state = Box::from_raw(state);
    state.tag = 0;
    drop(state);
}

/// "FMUstate is NULL or not a state of this FMU", in the version's spelling.
fn not_a_state<V: Tags>() -> String {
    format!("{} is NULL or not a state of this FMU", V::FMU_STATE)
}

pub unsafe fn get_fmu_state<M: Model, V: Tags>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = &V::function(&format!("Get{}", V::FMU_STATE));
    with_handle::<M, V>(c, f, |h| {
        h.instance.expect(f, &V::ALIVE)?;
        if state.is_null() {
            return Err(null(&h.instance, f, V::FMU_STATE));
        }
        let snapshot = h.instance.snapshot();
        put_state(h, state, snapshot);
        Ok(OK)
    })
}

pub unsafe fn set_fmu_state<M: Model, V: Tags>(c: *mut c_void, state: *mut c_void) -> Status {
    let f = &V::function(&format!("Set{}", V::FMU_STATE));
    with_instance::<M, V>(c, f, |i| {
        i.expect(f, &V::ALIVE)?;
        let Some(saved) = state_handle::<M, V>(state) else {
            return Err(i.refuse(f, &not_a_state::<V>()));
        };
        i.restore(&saved.snapshot).map_err(|m| i.refuse(f, &m))?;
        Ok(OK)
    })
}

pub unsafe fn free_fmu_state<M: Model, V: Tags>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = &V::function(&format!("Free{}", V::FMU_STATE));
    with_handle::<M, V>(c, f, |h| {
        h.instance.expect(f, &V::ALIVE)?;
        if state.is_null() || (*state).is_null() {
            return Ok(OK); // nothing to free
        }
        let Some(saved) = state_handle::<M, V>(*state) else {
            let message = format!("{} is not a state of this FMU", V::FMU_STATE);
            return Err(h.instance.refuse(f, &message));
        };
        if !std::ptr::eq(saved.owner, h) {
            return Err(h.instance.refuse(
                f,
                "the FMU state was made by another instance: free it with that one",
            ));
        }
        let pointer = *state as *mut StateHandle<M, V>;
        h.states.retain(|&p| p != pointer);
        drop_state(pointer);
        *state = std::ptr::null_mut();
        Ok(OK)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model, V: Tags>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    let f = &V::function(&format!("Serialized{}Size", V::FMU_STATE));
    with_instance::<M, V>(c, f, |i| {
        i.expect(f, &V::ALIVE)?;
        let Some(saved) = state_handle::<M, V>(state) else {
            return Err(i.refuse(f, &not_a_state::<V>()));
        };
        let Some(size) = size.as_mut() else {
            return Err(null(i, f, "size"));
        };
        *size = i
            .serialize(&saved.snapshot)
            .map_err(|e| i.refuse(f, &e))?
            .len();
        Ok(OK)
    })
}

pub unsafe fn serialize_fmu_state<M: Model, V: Tags>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    let f = &V::function(&format!("Serialize{}", V::FMU_STATE));
    with_instance::<M, V>(c, f, |i| {
        i.expect(f, &V::ALIVE)?;
        let Some(saved) = state_handle::<M, V>(state) else {
            return Err(i.refuse(f, &not_a_state::<V>()));
        };
        let serialized = i.serialize(&saved.snapshot).map_err(|e| i.refuse(f, &e))?;
        if size != serialized.len() {
            return Err(i.refuse(
                f,
                &format!(
                    "size = {size}, but the state takes {} bytes ({}Serialized{}Size)",
                    serialized.len(),
                    V::PREFIX,
                    V::FMU_STATE
                ),
            ));
        }
        let Some(out) = slice_mut(bytes, size) else {
            return Err(null(i, f, "serializedState"));
        };
        out.copy_from_slice(&serialized);
        Ok(OK)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model, V: Tags>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    let f = V::DESERIALIZE;
    with_handle::<M, V>(c, f, |h| {
        h.instance.expect(f, &V::ALIVE)?;
        let Some(serialized) = slice(bytes, size) else {
            return Err(null(&h.instance, f, "serializedState"));
        };
        if state.is_null() {
            return Err(null(&h.instance, f, V::FMU_STATE));
        }
        match h.instance.deserialize(serialized) {
            Ok(snapshot) => {
                put_state(h, state, snapshot);
                Ok(OK)
            }
            Err(message) => Err(h.instance.refuse(f, &format!("refused: {message}"))),
        }
    })
}

// Model Exchange.

pub unsafe fn set_continuous_states<M: Model, V: Tags>(
    c: *mut c_void,
    argument: &str,
    x: *const f64,
    nx: usize,
) -> Status {
    let f = &V::function("SetContinuousStates");
    with_instance::<M, V>(c, f, |i| {
        let Some(x) = slice(x, nx) else {
            return Err(null(i, f, argument));
        };
        done(i.set_continuous_states(x))
    })
}

/// The ME functions that fill an array of the states' length: `body` with the slice.
pub unsafe fn states_out<M: Model, V: Tags>(
    c: *mut c_void,
    (function, argument): (&str, &str),
    p: *mut f64,
    n: usize,
    body: impl FnOnce(&mut Machine<M, V>, &mut [f64]) -> Result<(), ErrorStatus>,
) -> Status {
    with_instance::<M, V>(c, function, |i| {
        let Some(out) = slice_mut(p, n) else {
            return Err(null(i, function, argument));
        };
        done(body(i, out))
    })
}

/// fmi2CompletedIntegratorStep, fmi3CompletedIntegratorStep: `flag` is the version's Boolean.
pub unsafe fn completed_integrator_step<M: Model, V: Tags, B>(
    c: *mut c_void,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
    flag: fn(bool) -> B,
) -> Status {
    let f = &V::function("CompletedIntegratorStep");
    with_instance::<M, V>(c, f, |i| {
        let Some(enter) = enter_event_mode.as_mut() else {
            return Err(null(i, f, "enterEventMode"));
        };
        let Some(terminate) = terminate_simulation.as_mut() else {
            return Err(null(i, f, "terminateSimulation"));
        };
        let (event, end) = i.completed_integrator_step()?;
        *enter = flag(event);
        *terminate = flag(end);
        Ok(OK)
    })
}
