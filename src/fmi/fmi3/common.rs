//! The FMI 3.0 functions every interface shares (FMI 3.0 section 2.3: instantiation,
//! initialization, get and set, FMU states, derivatives, and the ones for what this FMU
//! lacks: other types, clocks, configuration), generic over the model; `cosimulation.rs` and
//! `model_exchange.rs` hold each interface's own. As in FMI 2.0 (`fmi2/common.rs`): these
//! three files are the only place where C pointers are touched, every entry catches panics
//! (the instance goes to the fatal state, fmi3Fatal is returned) and checks every pointer.
//!
//! # Safety
//! Each function takes its pointers as the FMI 3.0 standard defines them: NULL or valid for
//! the given length. NULL, foreign instance and state pointers are refused; a dangling one
//! cannot be detected.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::ffi::*;
use super::instance::{allowed, type_name, ErrorStatus, Instance, Interface, Snapshot};
use super::logger;
use crate::fmi::log::Severity;
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::values::Value;

/// What an fmi3Instance points to.
struct Handle<M: Model> {
    tag: u64,
    instance: Instance<M>,
    /// The FMU states this instance made and has not freed: fmi3FreeInstance frees them.
    states: Vec<*mut StateHandle<M>>,
}

/// What an fmi3FMUState points to.
struct StateHandle<M: Model> {
    tag: u64,
    owner: *const Handle<M>,
    snapshot: Snapshot<M>,
}

fn instance_tag<M: Model>() -> u64 {
    M::info().tag() ^ 0x0f31_3000_0000_0001
}
fn state_tag<M: Model>() -> u64 {
    M::info().tag() ^ 0x0f31_3000_0000_0002
}

unsafe fn handle<'a, M: Model>(c: fmi3Instance) -> Option<&'a mut Handle<M>> {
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

/// Runs `body` on the instance behind `c`, turning a panic into fmi3Fatal.
pub(super) unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi3Status, ErrorStatus>,
) -> fmi3Status {
    with_handle::<M>(c, function, |h| body(&mut h.instance))
}

unsafe fn with_handle<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    body: impl FnOnce(&mut Handle<M>) -> Result<fmi3Status, ErrorStatus>,
) -> fmi3Status {
    // Without a valid instance there is no logger to explain this: only the status is left.
    let Some(handle) = handle::<M>(c) else {
        return fmi3Error;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *handle))) {
        Ok(Ok(status)) | Ok(Err(status)) => status,
        Err(panic) => {
            handle.instance.fatal(function, &panic_message(&*panic));
            fmi3Fatal
        }
    }
}

pub(super) fn done(result: Result<(), ErrorStatus>) -> Result<fmi3Status, ErrorStatus> {
    result.map(|()| fmi3OK)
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

unsafe fn c_str<'a>(p: fmi3String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

pub(super) fn flag(b: bool) -> fmi3Boolean {
    b
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

/// fmi3InstantiateCoSimulation and fmi3InstantiateModelExchange. Event Mode, early return
/// and intermediate variables are not provided (`hasEventMode`, `mightReturnEarlyFromDoStep`
/// and `providesIntermediateUpdate` are false): FMI 3.0 says the FMU ignores those arguments.
pub unsafe fn instantiate<M: Model>(
    function: &'static str,
    interface: Interface,
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // Without a logMessage callback (FMI 3.0 allows NULL) the instance works and logs
        // nothing: every error is still its status.
        let name = c_str(instance_name).unwrap_or("");
        let log = logger::log(log_message, environment, name, logging_on);
        let refuse = |message: String| {
            log.message(Severity::Error, &format!("{function}: {message}"));
            std::ptr::null_mut()
        };
        let info = M::info();
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if interface == Interface::ModelExchange && !info.model_exchange {
            return refuse(format!(
                "{} implements Co-Simulation only: instantiate it with fmi3InstantiateCoSimulation",
                info.identifier
            ));
        }
        let expected = info.instantiation_token();
        match c_str(token) {
            Some(t) if t == expected => {}
            t => {
                return refuse(format!(
                    "instantiationToken {} does not match this binary's {expected}: the modelDescription.xml is not this FMU's",
                    t.unwrap_or("(NULL)")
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
                match c_str(resource_path) {
                    // FMI 3.0 gives the folder's path, not a URI.
                    Some(path) if !path.is_empty() => Resources::in_folder(path),
                    _ => Resources::none(),
                },
            ),
            states: Vec::new(),
        });
        Box::into_raw(handle) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateScheduledExecution: not provided; the reason goes to the given logger.
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    instance_name: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        let log = logger::log(log_message, environment, name, logging_on);
        log.message(
            Severity::Error,
            &format!(
                "fmi3InstantiateScheduledExecution: {} implements Co-Simulation{} only, not Scheduled Execution (the modelDescription.xml has no <ScheduledExecution>)",
                M::info().identifier,
                if M::info().model_exchange { " and Model Exchange" } else { "" }
            ),
        );
    }));
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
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
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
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
        done(i.set_debug_logging(logging_on, &names))
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    with_instance::<M>(c, "fmi3EnterInitializationMode", |i| {
        let stop = stop_time_defined.then_some(stop_time);
        done(i.enter_initialization_mode(start_time, stop))
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3ExitInitializationMode", |i| {
        done(i.exit_initialization_mode())
    })
}

pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3EnterEventMode", |i| done(i.enter_event_mode()))
}

pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3Terminate", |i| done(i.terminate()))
}

pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3Reset", |i| done(i.reset()))
}

/// Checks the lengths of a get or set of scalars: one value per value reference.
fn scalars(
    i: &Instance<impl Model>,
    function: &str,
    n_refs: usize,
    n_values: usize,
) -> Result<(), ErrorStatus> {
    if n_refs == n_values {
        Ok(())
    } else {
        Err(i.refuse(
            function,
            &format!(
                "nValues = {n_values}, but nValueReferences = {n_refs}: every variable of this FMU is a scalar"
            ),
        ))
    }
}

pub unsafe fn get<M: Model, T>(
    c: fmi3Instance,
    function: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    read: impl FnMut(&Value) -> Option<T>,
) -> fmi3Status {
    with_instance::<M>(c, function, |i| {
        scalars(i, function, nvr, n_values)?;
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null(i, function, "valueReferences[]"));
        };
        let Some(out) = slice_mut(value, nvr) else {
            return Err(null(i, function, "values[]"));
        };
        done(i.get(function, vrs, out, read))
    })
}

pub fn read_float64(v: &Value) -> Option<f64> {
    match v {
        Value::Real(r) => Some(*r),
        _ => None,
    }
}

pub fn read_int32(v: &Value) -> Option<i32> {
    match v {
        Value::Integer(i) => Some(*i),
        _ => None,
    }
}

pub fn read_boolean(v: &Value) -> Option<fmi3Boolean> {
    match v {
        Value::Boolean(b) => Some(flag(*b)),
        _ => None,
    }
}

/// The strings stay valid until the next call that changes them, as the standard requires.
pub fn read_string(v: &Value) -> Option<fmi3String> {
    match v {
        Value::String(s) => Some(s.as_ptr()),
        _ => None,
    }
}

pub unsafe fn set<M: Model, T: Copy>(
    c: fmi3Instance,
    function: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    convert: impl Fn(T) -> Result<Value, String>,
) -> fmi3Status {
    with_instance::<M>(c, function, |i| {
        scalars(i, function, nvr, n_values)?;
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null(i, function, "valueReferences[]"));
        };
        let Some(inputs) = slice(value, nvr) else {
            return Err(null(i, function, "values[]"));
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

pub unsafe fn string_value(p: fmi3String) -> Result<Value, String> {
    if p.is_null() {
        return Err("the string is NULL".into());
    }
    let s = CStr::from_ptr(p);
    s.to_str()
        .map_err(|_| "the string is not UTF-8".to_string())?;
    Ok(Value::String(CString::from(s)))
}

/// fmi3Get and fmi3Set of a type this FMU has no variable of (Float32, the other integer
/// types, Binary): nothing to do for no value references, else an error naming the first
/// one's type.
pub unsafe fn no_variables_of_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    type_wanted: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    with_instance::<M>(c, function, |i| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null(i, function, "valueReferences[]"));
        };
        let Some(&first) = vrs.first() else {
            return Ok(fmi3OK);
        };
        let variables = M::info().variables;
        let what = match variables.get(first as usize) {
            Some(v) => format!(
                "{} (value reference {first}) is a {}",
                v.name,
                type_name(v.start.type_name())
            ),
            None if first as usize == variables.len() => {
                format!("time (value reference {first}) is a Float64")
            }
            None => format!("value reference {first} does not exist"),
        };
        Err(i.refuse(
            function,
            &format!("{what}: this FMU has no {type_wanted} variables"),
        ))
    })
}

/// A function of what this FMU does not have (clocks, structural parameters, per-element
/// dependencies, ...): fmi3Error with `reason`.
pub unsafe fn not_provided<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    reason: &str,
) -> fmi3Status {
    with_instance::<M>(c, function, |i| Err(i.refuse(function, reason)))
}

unsafe fn state_handle<'a, M: Model>(state: fmi3FMUState) -> Option<&'a mut StateHandle<M>> {
    let handle = (state as *mut StateHandle<M>).as_mut()?;
    (handle.tag == state_tag::<M>()).then_some(handle)
}

unsafe fn put_state<M: Model>(
    owner: &mut Handle<M>,
    state: *mut fmi3FMUState,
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
            *state = new as fmi3FMUState;
        }
    }
}

unsafe fn drop_state<M: Model>(state: *mut StateHandle<M>) {
    let mut state = Box::from_raw(state);
    state.tag = 0;
    drop(state);
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        if state.is_null() {
            return Err(null(&h.instance, F, "FMUState"));
        }
        let snapshot = h.instance.snapshot();
        put_state(h, state, snapshot);
        Ok(fmi3OK)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUState is NULL or not a state of this FMU"));
        };
        i.restore(&saved.snapshot).map_err(|m| i.refuse(F, &m))?;
        Ok(fmi3OK)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        if state.is_null() || (*state).is_null() {
            return Ok(fmi3OK); // nothing to free
        }
        let Some(saved) = state_handle::<M>(*state) else {
            return Err(h.instance.refuse(F, "FMUState is not a state of this FMU"));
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
        Ok(fmi3OK)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUState is NULL or not a state of this FMU"));
        };
        let Some(size) = size.as_mut() else {
            return Err(null(i, F, "size"));
        };
        *size = i
            .serialize(&saved.snapshot)
            .map_err(|e| i.refuse(F, &e))?
            .len();
        Ok(fmi3OK)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    with_instance::<M>(c, F, |i| {
        i.expect(F, allowed::ALIVE)?;
        let Some(saved) = state_handle::<M>(state) else {
            return Err(i.refuse(F, "FMUState is NULL or not a state of this FMU"));
        };
        let serialized = i.serialize(&saved.snapshot).map_err(|e| i.refuse(F, &e))?;
        if size != serialized.len() {
            return Err(i.refuse(
                F,
                &format!(
                    "size = {size}, but the state takes {} bytes (fmi3SerializedFMUStateSize)",
                    serialized.len()
                ),
            ));
        }
        let Some(out) = slice_mut(bytes, size) else {
            return Err(null(i, F, "serializedState"));
        };
        out.copy_from_slice(&serialized);
        Ok(fmi3OK)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    with_handle::<M>(c, F, |h| {
        h.instance.expect(F, allowed::ALIVE)?;
        let Some(serialized) = slice(bytes, size) else {
            return Err(null(&h.instance, F, "serializedState"));
        };
        if state.is_null() {
            return Err(null(&h.instance, F, "FMUState"));
        }
        match h.instance.deserialize(serialized) {
            Ok(snapshot) => {
                put_state(h, state, snapshot);
                Ok(fmi3OK)
            }
            Err(message) => Err(h.instance.refuse(F, &format!("refused: {message}"))),
        }
    })
}

/// fmi3GetDirectionalDerivative (`adjoint` false) and fmi3GetAdjointDerivative (true): the
/// arrays checked (the seed has one number per known, the sensitivity one per unknown; the
/// adjoint the other way round), then the instance's exact partials.
pub unsafe fn derivative<M: Model>(
    c: fmi3Instance,
    adjoint: bool,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    let function = if adjoint {
        "fmi3GetAdjointDerivative"
    } else {
        "fmi3GetDirectionalDerivative"
    };
    with_instance::<M>(c, function, |i| {
        let (seed_length, sensitivity_length, seed_name, sensitivity_name) = if adjoint {
            (n_unknowns, n_knowns, "nUnknowns", "nKnowns")
        } else {
            (n_knowns, n_unknowns, "nKnowns", "nUnknowns")
        };
        if n_seed != seed_length || n_sensitivity != sensitivity_length {
            return Err(i.refuse(
                function,
                &format!(
                    "nSeed = {n_seed} and nSensitivity = {n_sensitivity}; they must be {seed_name} = {seed_length} and {sensitivity_name} = {sensitivity_length} (every variable of this FMU is a scalar)"
                ),
            ));
        }
        let Some(unknowns) = slice(unknowns, n_unknowns) else {
            return Err(null(i, function, "unknowns[]"));
        };
        let Some(knowns) = slice(knowns, n_knowns) else {
            return Err(null(i, function, "knowns[]"));
        };
        let Some(seed) = slice(seed, n_seed) else {
            return Err(null(i, function, "seed[]"));
        };
        let Some(out) = slice_mut(sensitivity, n_sensitivity) else {
            return Err(null(i, function, "sensitivity[]"));
        };
        if adjoint {
            done(i.adjoint_derivative(unknowns, knowns, seed, out))
        } else {
            done(i.directional_derivative(function, unknowns, knowns, seed, out))
        }
    })
}
