//! The FMI 3.0 functions of Co-Simulation (FMI 3.0 section 4.2) and of Scheduled Execution
//! (section 5, not provided); the shared ones are in `common.rs`.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::common::{flag, not_provided, null, with_instance};
use super::ffi::*;
use super::instance::{Fmi3, Interface};
use crate::fmi::handle;
use crate::fmi::model::Model;

/// fmi3EnterStepMode: only after Event Mode, which this Co-Simulation FMU does not have
/// (fmi3ExitInitializationMode enters Step Mode).
pub unsafe fn enter_step_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterStepMode";
    with_instance::<M>(c, F, |i| {
        i.expect_interface(F, Interface::CoSimulation)?;
        Err(i.refuse(
            F,
            "this FMU has no Event Mode (hasEventMode = false): fmi3ExitInitializationMode enters Step Mode",
        ))
    })
}

pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _n_values: usize,
) -> fmi3Status {
    handle::no_output_derivatives::<M, Fmi3>(c, "fmi3GetOutputDerivatives")
}

/// fmi3DoStep: the step is always done whole (no event, no early return, never the end).
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    with_instance::<M>(c, F, |i| {
        let (Some(event), Some(terminate), Some(early), Some(last)) = (
            event_handling_needed.as_mut(),
            terminate_simulation.as_mut(),
            early_return.as_mut(),
            last_successful_time.as_mut(),
        ) else {
            return Err(null(
                i,
                F,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
            ));
        };
        let result = i.do_step(current_communication_point, communication_step_size);
        *event = flag(false);
        *terminate = flag(false);
        *early = flag(false);
        *last = i.time();
        result.map(|_| fmi3OK)
    })
}

pub unsafe fn activate_model_partition<M: Model>(
    c: fmi3Instance,
    _clock_reference: fmi3ValueReference,
    _activation_time: fmi3Float64,
) -> fmi3Status {
    not_provided::<M>(
        c,
        "fmi3ActivateModelPartition",
        "this FMU does not implement Scheduled Execution (it has no model partitions)",
    )
}
