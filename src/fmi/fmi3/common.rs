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

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::ffi::*;
use super::instance::{type_name, Fmi3, Instance, Interface};
use crate::fmi::handle::{self, c_str, Instantiation};
pub(super) use crate::fmi::handle::{done, null, slice, slice_mut};
pub use crate::fmi::handle::{read_integer as read_int32, read_real as read_float64};
pub use crate::fmi::handle::{read_string, string_value};
use crate::fmi::log::Log;
use crate::fmi::log::Severity;
use crate::fmi::machine::ErrorStatus;
use crate::fmi::model::Model;
use crate::fmi::resources::Resources;
use crate::fmi::values::Value;

/// Runs `body` on the instance behind `c`, turning a panic into fmi3Fatal.
pub(super) unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi3Status, ErrorStatus>,
) -> fmi3Status {
    handle::with_instance(c, function, body)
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
    interface: Interface,
    (instance_name, token, resource_path, logging_on): (fmi3String, fmi3String, fmi3String, bool),
    (environment, log_message): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
) -> fmi3Instance {
    let function = match interface {
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // Without a logMessage callback (FMI 3.0 allows NULL) the instance works and logs
        // nothing: every error is still its status.
        let name = c_str(instance_name).unwrap_or("");
        handle::instantiate::<M, Fmi3>(Instantiation {
            function,
            name,
            log: Log::to_callback(log_message, environment, name, logging_on),
            interface: &|info| {
                if interface == Interface::ModelExchange && !info.model_exchange {
                    return Err(format!(
                        "{} implements Co-Simulation only: instantiate it with fmi3InstantiateCoSimulation",
                        info.identifier
                    ));
                }
                Ok(interface)
            },
            token: ("instantiationToken", c_str(token)),
            resources: &|| match c_str(resource_path) {
                // FMI 3.0 gives the folder's path, not a URI.
                Some(path) if !path.is_empty() => Resources::in_folder(path),
                _ => Resources::none(),
            },
        })
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateScheduledExecution: not provided; the reason goes to the given logger.
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    instance_name: fmi3String,
    logging_on: fmi3Boolean,
    (environment, log_message): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        let log = Log::to_callback(log_message, environment, name, logging_on);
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
    handle::free_instance::<M, Fmi3>(c)
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    handle::set_debug_logging::<M, Fmi3>(c, logging_on, n_categories, categories)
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

pub fn read_boolean(v: &Value) -> Option<fmi3Boolean> {
    match v {
        Value::Boolean(b) => Some(flag(*b)),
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
        let values = handle::values(i, function, vrs, inputs, convert)?;
        done(i.set(function, vrs, values))
    })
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

// The FMU states (FMI 3.0 section 2.3.6): `crate::fmi::handle`'s, in FMI 3.0's names.

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    handle::get_fmu_state::<M, Fmi3>(c, state)
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    handle::set_fmu_state::<M, Fmi3>(c, state)
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    handle::free_fmu_state::<M, Fmi3>(c, state)
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    handle::serialized_fmu_state_size::<M, Fmi3>(c, state, size)
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    handle::serialize_fmu_state::<M, Fmi3>(c, state, bytes, size)
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::deserialize_fmu_state::<M, Fmi3>(c, bytes, size, state)
}

/// fmi3GetDirectionalDerivative (`adjoint` false) and fmi3GetAdjointDerivative (true): the
/// arrays checked (the seed has one number per known, the sensitivity one per unknown; the
/// adjoint the other way round), then the instance's exact partials.
pub unsafe fn derivative<M: Model>(
    c: fmi3Instance,
    adjoint: bool,
    (unknowns, n_unknowns): (*const fmi3ValueReference, usize),
    (knowns, n_knowns): (*const fmi3ValueReference, usize),
    (seed, n_seed, sensitivity, n_sensitivity): (
        *const fmi3Float64,
        usize,
        *mut fmi3Float64,
        usize,
    ),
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
