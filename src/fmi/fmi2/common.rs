//! The FMI 2.0 functions both interfaces share (FMI 2.0.4 section 2.1: instantiation, the
//! experiment and initialization, get and set, FMU states, directional derivatives), generic
//! over the model; `cosimulation.rs` and `model_exchange.rs` hold the functions of each
//! interface. These three files are the only place where C pointers are touched. Every entry
//! catches panics (they never cross into C: the instance goes to the fatal state and
//! fmi2Fatal is returned) and checks every pointer it is given. [`crate::export_fmu!`]
//! exports them under their C names.
//!
//! # Safety
//! Each function takes its pointers as the FMI 2.0 standard defines them: NULL or valid for
//! the given length. NULL, foreign instance and state pointers are refused; a dangling one
//! cannot be detected.
#![allow(clippy::missing_safety_doc)]

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::ffi::*;
use super::instance::{allowed, ErrorStatus, Instance, Interface, Snapshot};
use super::logger;
use crate::fmi::log::Severity;
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::values::Value;

/// What an fmi2Component points to.
struct Handle<M: Model> {
    tag: u64,
    instance: Instance<M>,
    /// The FMU states this instance made (fmi2GetFMUstate, fmi2DeSerializeFMUstate) and has
    /// not freed: fmi2FreeInstance frees them.
    states: Vec<*mut StateHandle<M>>,
}

/// What an fmi2FMUstate points to.
struct StateHandle<M: Model> {
    tag: u64,
    /// The instance that made it and frees it.
    owner: *const Handle<M>,
    snapshot: Snapshot<M>,
}

/// Tags that tell our pointers from foreign or mixed-up ones (another model's instance or
/// another build's, an instance passed as a state): hashes of the model's GUID.
fn instance_tag<M: Model>() -> u64 {
    M::info().tag()
}
fn state_tag<M: Model>() -> u64 {
    M::info().tag() ^ 0x57a7_e000_0000_0002
}

unsafe fn handle<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Handle<M>> {
    let handle = (c as *mut Handle<M>).as_mut()?;
    (handle.tag == instance_tag::<M>()).then_some(handle)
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

/// Runs `body` on the instance behind `c`, turning a panic into fmi2Fatal.
pub(super) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, ErrorStatus>,
) -> fmi2Status {
    with_handle::<M>(c, function, |h| body(&mut h.instance))
}

/// [`with_instance`] for the functions that also need the instance's FMU states.
unsafe fn with_handle<M: Model>(
    c: fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Handle<M>) -> Result<fmi2Status, ErrorStatus>,
) -> fmi2Status {
    // Without a valid instance there is no logger to explain this: only the status is left.
    let Some(handle) = handle::<M>(c) else {
        return fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| body(&mut *handle)));
    match result {
        Ok(Ok(status)) | Ok(Err(status)) => status,
        Err(panic) => {
            handle.instance.fatal(function, &panic_message(&*panic));
            fmi2Fatal
        }
    }
}

pub(super) fn done(result: Result<(), ErrorStatus>) -> Result<fmi2Status, ErrorStatus> {
    result.map(|()| fmi2OK)
}

/// A C array as a slice; `None` for a NULL pointer with a non-zero length.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

pub(super) fn null(instance: &Instance<impl Model>, function: &str, argument: &str) -> ErrorStatus {
    instance.refuse(function, &format!("{argument} is NULL"))
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr() as *const c_char
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // Every error is reported through the importer's logger (FMI 2.0.4 §2.1.5): without
        // the callback functions or their logger nothing could say why, so no instance.
        let Some(functions) = functions.as_ref() else {
            return std::ptr::null_mut();
        };
        if functions.logger.is_none() {
            return std::ptr::null_mut();
        }
        let (callback, environment) = (functions.logger, functions.componentEnvironment);
        let name = c_str(instance_name).unwrap_or("");
        let log = logger::log(callback, environment, name, logging_on != fmi2False);
        let refuse = |message: String| {
            log.message(Severity::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        let info = M::info();
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        let interface = if fmu_type == fmi2CoSimulation {
            Interface::CoSimulation
        } else if fmu_type == fmi2ModelExchange && info.model_exchange {
            Interface::ModelExchange
        } else if fmu_type == fmi2ModelExchange {
            return refuse(format!(
                "{} implements Co-Simulation only (fmuType = fmi2ModelExchange); instantiate it with fmi2CoSimulation",
                info.identifier
            ));
        } else {
            return refuse(format!(
                "fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            ));
        };
        let expected = info.guid();
        match c_str(guid) {
            Some(g) if g == expected => {}
            g => {
                return refuse(format!(
                    "GUID {} does not match this binary's {expected}: the modelDescription.xml is not this FMU's",
                    g.unwrap_or("(NULL)")
                ))
            }
        }
        log.event(&format!(
            "instantiated {} {expected} for {interface:?}",
            info.identifier
        ));
        let handle = Box::new(Handle {
            tag: instance_tag::<M>(),
            instance: Instance::<M>::of(
                interface,
                log,
                Resources::from_location(c_str(resource_location)),
            ),
            states: Vec::new(),
        });
        Box::into_raw(handle) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if handle::<M>(c).is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            let mut handle = Box::from_raw(c as *mut Handle<M>);
            handle.tag = 0;
            for state in handle.states.drain(..) {
                drop_state(state);
            }
            drop(handle);
        }));
    }
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with_instance::<M>(c, F, |i| {
        let Some(pointers) = slice(categories, n_categories) else {
            return Err(null(i, F, "categories"));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            match c_str(p) {
                Some(name) => names.push(name),
                None => return Err(i.refuse(F, "a category is NULL or not UTF-8")),
            }
        }
        done(i.set_debug_logging(logging_on != fmi2False, &names))
    })
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |i| {
        done(i.setup_experiment(
            start_time,
            (stop_time_defined != fmi2False).then_some(stop_time),
        ))
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |i| {
        done(i.enter_initialization_mode())
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", |i| {
        done(i.exit_initialization_mode())
    })
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |i| done(i.terminate()))
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |i| done(i.reset()))
}

unsafe fn get<M: Model, T>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    read: impl FnMut(&Value) -> Option<T>,
) -> fmi2Status {
    with_instance::<M>(c, function, |i| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null(i, function, "vr[]"));
        };
        let Some(out) = slice_mut(value, nvr) else {
            return Err(null(i, function, "value[]"));
        };
        done(i.get(function, vrs, out, read))
    })
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetReal", vr, nvr, value, |v| match v {
        Value::Real(r) => Some(*r),
        _ => None,
    })
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetInteger", vr, nvr, value, |v| match v {
        Value::Integer(i) => Some(*i),
        _ => None,
    })
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetBoolean", vr, nvr, value, |v| match v {
        Value::Boolean(b) => Some(if *b { fmi2True } else { fmi2False }),
        _ => None,
    })
}

/// The strings stay valid until the next call that changes them, as the standard requires.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetString", vr, nvr, value, |v| match v {
        Value::String(s) => Some(s.as_ptr()),
        _ => None,
    })
}

unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> Result<Value, String>,
) -> fmi2Status {
    with_instance::<M>(c, function, |i| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null(i, function, "vr[]"));
        };
        let Some(inputs) = slice(value, nvr) else {
            return Err(null(i, function, "value[]"));
        };
        let mut values = Vec::with_capacity(nvr);
        for (vr, &v) in vrs.iter().zip(inputs) {
            match convert(v) {
                Ok(v) => values.push(v),
                Err(message) => {
                    return Err(i.refuse(function, &format!("value reference {vr}: {message}")))
                }
            }
        }
        done(i.set(function, vrs, values))
    })
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetReal", vr, nvr, value, |v| Ok(Value::Real(v)))
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetInteger", vr, nvr, value, |v| {
        Ok(Value::Integer(v))
    })
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetBoolean", vr, nvr, value, |v| {
        Ok(Value::Boolean(v != fmi2False))
    })
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetString", vr, nvr, value, |p| {
        if p.is_null() {
            return Err("the string is NULL".into());
        }
        let s = CStr::from_ptr(p);
        s.to_str()
            .map_err(|_| "the string is not UTF-8".to_string())?;
        Ok(Value::String(CString::from(s)))
    })
}

unsafe fn state_handle<'a, M: Model>(state: fmi2FMUstate) -> Option<&'a mut StateHandle<M>> {
    let handle = (state as *mut StateHandle<M>).as_mut()?;
    (handle.tag == state_tag::<M>()).then_some(handle)
}

/// Stores `snapshot` in `*state`: over the one there, or in a new one that `owner` keeps.
unsafe fn put_state<M: Model>(
    owner: &mut Handle<M>,
    state: *mut fmi2FMUstate,
    snapshot: Snapshot<M>,
) {
    match state_handle::<M>(*state) {
        Some(existing) => existing.snapshot = snapshot,
        None => {
            let new = Box::into_raw(Box::new(StateHandle {
                tag: state_tag::<M>(),
                owner: owner as *const Handle<M>,
                snapshot,
            }));
            owner.states.push(new);
            *state = new as fmi2FMUstate;
        }
    }
}

unsafe fn drop_state<M: Model>(state: *mut StateHandle<M>) {
    let mut state = Box::from_raw(state);
    state.tag = 0;
    drop(state);
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        if state.is_null() {
            return Err(null(&h.instance, F, "FMUstate"));
        }
        let snapshot = h.instance.snapshot();
        put_state(h, state, snapshot);
        Ok(fmi2OK)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUstate is NULL or not a state of this FMU"));
        };
        i.restore(&saved.snapshot).map_err(|m| i.refuse(F, &m))?;
        Ok(fmi2OK)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        if state.is_null() || (*state).is_null() {
            return Ok(fmi2OK); // nothing to free
        }
        let Some(saved) = state_handle::<M>(*state) else {
            return Err(h.instance.refuse(F, "FMUstate is not a state of this FMU"));
        };
        if !std::ptr::eq(saved.owner, h) {
            return Err(h.instance.refuse(
                F,
                "the FMU state was made by another instance: free it with that one",
            ));
        }
        let pointer = *state as *mut StateHandle<M>;
        h.states.retain(|&p| p != pointer);
        drop_state(pointer);
        *state = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUstate is NULL or not a state of this FMU"));
        };
        let Some(size) = size.as_mut() else {
            return Err(null(i, F, "size"));
        };
        *size = i
            .serialize(&saved.snapshot)
            .map_err(|e| i.refuse(F, &e))?
            .len();
        Ok(fmi2OK)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUstate is NULL or not a state of this FMU"));
        };
        let serialized = i.serialize(&saved.snapshot).map_err(|e| i.refuse(F, &e))?;
        if size != serialized.len() {
            return Err(i.refuse(
                F,
                &format!(
                    "size = {size}, but the state takes {} bytes (fmi2SerializedFMUstateSize)",
                    serialized.len()
                ),
            ));
        }
        let Some(out) = slice_mut(bytes as *mut u8, size) else {
            return Err(null(i, F, "serializedState"));
        };
        out.copy_from_slice(&serialized);
        Ok(fmi2OK)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        let Some(serialized) = slice(bytes as *const u8, size) else {
            return Err(null(&h.instance, F, "serializedState"));
        };
        if state.is_null() {
            return Err(null(&h.instance, F, "FMUstate"));
        }
        match h.instance.deserialize(serialized) {
            Ok(snapshot) => {
                put_state(h, state, snapshot);
                Ok(fmi2OK)
            }
            Err(message) => Err(h.instance.refuse(F, &format!("refused: {message}"))),
        }
    })
}

/// fmi2GetDirectionalDerivative, its two reference arrays each as (pointer, length): `dvKnown`
/// has the length of `vKnown_ref`, `dvUnknown` that of `vUnknown_ref`.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    (unknowns, n_unknowns): (*const fmi2ValueReference, usize),
    (knowns, n_knowns): (*const fmi2ValueReference, usize),
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    with_instance::<M>(c, F, |i| {
        let Some(unknowns) = slice(unknowns, n_unknowns) else {
            return Err(null(i, F, "vUnknown_ref[]"));
        };
        let Some(knowns) = slice(knowns, n_knowns) else {
            return Err(null(i, F, "vKnown_ref[]"));
        };
        let Some(seed) = slice(dv_known, n_knowns) else {
            return Err(null(i, F, "dvKnown[]"));
        };
        let Some(out) = slice_mut(dv_unknown, n_unknowns) else {
            return Err(null(i, F, "dvUnknown[]"));
        };
        done(i.directional_derivative(unknowns, knowns, seed, out))
    })
}
