//! The FMI 2.0 functions of Co-Simulation only (FMI 2.0.4 section 4.2: the step, input and
//! output derivatives, the status functions); the shared ones are in `common.rs`.
#![allow(clippy::missing_safety_doc)]

use super::common::{done, null, with_instance};
use super::ffi::*;
use super::instance::{allowed, Fmi2, Instance, Interface};
use crate::fmi::handle;
use crate::fmi::machine::Version;
use crate::fmi::model::Model;

pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    with_instance::<M>(c, F, |i| {
        i.expect_interface(F, Interface::CoSimulation)?;
        i.expect(F, &Fmi2::SET)?;
        Err(i.refuse(
            F,
            "this FMU holds its inputs constant over a step (canInterpolateInputs = false)",
        ))
    })
}

pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    handle::no_output_derivatives::<M, Fmi2>(c, "fmi2GetRealOutputDerivatives")
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |i| {
        done(i.do_step(current_communication_point, communication_step_size))
    })
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    with_instance::<M>(c, F, |i| {
        i.expect_interface(F, Interface::CoSimulation)?;
        Err(i.refuse(F, "no step is in progress: fmi2DoStep returns only when the step is done (canRunAsynchronuously = false)"))
    })
}

/// The status functions: what this FMU can answer, and fmi2Discard for what it cannot
/// (no step is ever pending).
unsafe fn status<M: Model, T>(
    c: fmi2Component,
    function: &'static str,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
    unanswerable: &str,
) -> fmi2Status {
    with_instance::<M>(c, function, |i| {
        i.expect_interface(function, Interface::CoSimulation)?;
        i.expect(function, allowed::STATUS)?;
        let Some(out) = value.as_mut() else {
            return Err(null(i, function, "value"));
        };
        match answer(i) {
            Some(v) => {
                *out = v;
                Ok(fmi2OK)
            }
            None => Ok(i.discard(function, unanswerable)),
        }
    })
}

const NOT_PENDING: &str = "this status kind is not available: this FMU never returns fmi2Pending";

pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status::<M, _>(c, "fmi2GetStatus", value, |_| None, NOT_PENDING)
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status::<M, _>(
        c,
        "fmi2GetRealStatus",
        value,
        |i| (kind == fmi2LastSuccessfulTime).then(|| i.time()),
        "only fmi2LastSuccessfulTime is a Real status",
    )
}

pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status::<M, _>(
        c,
        "fmi2GetIntegerStatus",
        value,
        |_| None,
        "FMI 2.0 defines no Integer status",
    )
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // The FMU never asks to end the simulation on its own.
    status::<M, _>(
        c,
        "fmi2GetBooleanStatus",
        value,
        |_| (kind == fmi2Terminated).then_some(fmi2False),
        "only fmi2Terminated is a Boolean status",
    )
}

pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status::<M, _>(c, "fmi2GetStringStatus", value, |_| None, NOT_PENDING)
}
