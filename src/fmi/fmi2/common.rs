//! The FMI 2.0 functions both interfaces share (FMI 2.0.4 section 2.1: instantiation, the
//! experiment and initialization, get and set, FMU states, directional derivatives), generic
//! over the model; `cosimulation.rs` and `model_exchange.rs` hold the functions of each
//! interface. These three files and `crate::fmi::handle` (what both versions share of the C
//! boundary) are the only place where C pointers are touched. Every entry catches panics
//! (they never cross into C: the instance goes to the fatal state and fmi2Fatal is returned)
//! and checks every pointer it is given. [`crate::export_fmu!`] exports them under their C
//! names.
//!
//! # Safety
//! Each function takes its pointers as the FMI 2.0 standard defines them: NULL or valid for
//! the given length. NULL, foreign instance and state pointers are refused; a dangling one
//! cannot be detected.
#![allow(clippy::missing_safety_doc)]

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::ffi::*;
use super::instance::{Fmi2, Instance, Interface};
use crate::fmi::handle::{self, c_str, read_integer, read_real, read_string, Instantiation};
pub(super) use crate::fmi::handle::{done, null, slice, slice_mut};
use crate::fmi::log::Log;
use crate::fmi::machine::ErrorStatus;
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::values::Value;

/// Runs `body` on the instance behind `c`, turning a panic into fmi2Fatal.
pub(super) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, ErrorStatus>,
) -> fmi2Status {
    handle::with_instance(c, function, body)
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
        handle::instantiate::<M, Fmi2>(Instantiation {
            function: "fmi2Instantiate",
            name,
            log: Log::to_callback(callback, environment, name, logging_on != fmi2False),
            interface: &|info| {
                if fmu_type == fmi2CoSimulation {
                    Ok(Interface::CoSimulation)
                } else if fmu_type == fmi2ModelExchange && info.model_exchange {
                    Ok(Interface::ModelExchange)
                } else if fmu_type == fmi2ModelExchange {
                    Err(format!(
                        "{} implements Co-Simulation only (fmuType = fmi2ModelExchange); instantiate it with fmi2CoSimulation",
                        info.identifier
                    ))
                } else {
                    Err(format!(
                        "fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                    ))
                }
            },
            token: ("GUID", c_str(guid)),
            resources: &|| Resources::from_location(c_str(resource_location)),
        })
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    handle::free_instance::<M, Fmi2>(c)
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    handle::set_debug_logging::<M, Fmi2>(c, logging_on != fmi2False, n_categories, categories)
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
    (vr, nvr): (*const fmi2ValueReference, usize),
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
    get::<M, _>(c, "fmi2GetReal", (vr, nvr), value, read_real)
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetInteger", (vr, nvr), value, read_integer)
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetBoolean", (vr, nvr), value, |v| match v {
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
    get::<M, _>(c, "fmi2GetString", (vr, nvr), value, read_string)
}

unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    function: &'static str,
    (vr, nvr): (*const fmi2ValueReference, usize),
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
        let values = handle::values(i, function, vrs, inputs, convert)?;
        done(i.set(function, vrs, values))
    })
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetReal", (vr, nvr), value, |v| Ok(Value::Real(v)))
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetInteger", (vr, nvr), value, |v| {
        Ok(Value::Integer(v))
    })
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetBoolean", (vr, nvr), value, |v| {
        Ok(Value::Boolean(v != fmi2False))
    })
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetString", (vr, nvr), value, |p| {
        handle::string_value(p)
    })
}

// The FMU states (FMI 2.0.4 section 2.1.8): `crate::fmi::handle`'s, in FMI 2.0's names.

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    handle::get_fmu_state::<M, Fmi2>(c, state)
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    handle::set_fmu_state::<M, Fmi2>(c, state)
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    handle::free_fmu_state::<M, Fmi2>(c, state)
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    handle::serialized_fmu_state_size::<M, Fmi2>(c, state, size)
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    handle::serialize_fmu_state::<M, Fmi2>(c, state, bytes as *mut u8, size)
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    handle::deserialize_fmu_state::<M, Fmi2>(c, bytes as *const u8, size, state)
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
        done(i.directional_derivative(F, unknowns, knowns, seed, out))
    })
}

#[cfg(test)]
mod tests {
    use std::cell::RefCell;
    use std::ffi::{CStr, CString};

    use super::*;
    use crate::fmi::instance::tests::Gain;

    thread_local! {
        static LOGGED: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
    }

    /// The layer logs with the format "%s" and one string: that string is the message.
    unsafe extern "C" fn logger(
        _: fmi2ComponentEnvironment,
        _: fmi2String,
        _: fmi2Status,
        _: fmi2String,
        _: fmi2String,
        text: *const c_char,
    ) {
        let text = CStr::from_ptr(text).to_string_lossy().into_owned();
        LOGGED.with(|l| l.borrow_mut().push(text));
    }

    type Logger = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );

    #[test]
    fn a_co_simulation_only_model_refuses_model_exchange_saying_so() {
        let functions = fmi2CallbackFunctions {
            // SAFETY: the layer passes exactly one variadic argument, a C string.
            logger: unsafe {
                std::mem::transmute::<Option<Logger>, fmi2CallbackLogger>(Some(logger))
            },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let (name, guid) = (c"gain", CString::new(Gain::info().guid()).unwrap());
        let instantiate = |kind| unsafe {
            instantiate::<Gain>(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                std::ptr::null(),
                &functions,
                0,
                0,
            )
        };
        assert!(instantiate(fmi2ModelExchange).is_null());
        let logged = LOGGED.with(|l| l.borrow().join("\n"));
        assert!(
            logged.contains("Gain implements Co-Simulation only"),
            "{logged}"
        );
        let c = instantiate(fmi2CoSimulation);
        assert!(!c.is_null());
        unsafe { free_instance::<Gain>(c) };
    }
}
