//! The FMI 3.0 functions of Model Exchange (FMI 3.0 section 3.2) and the discrete-state
//! functions of Event Mode; the shared ones are in `common.rs`. A Co-Simulation-only model
//! exports them too (FMI 3.0 asks for all 75): each refuses, its instance being a
//! Co-Simulation one.
#![allow(clippy::missing_safety_doc)]

use super::common::{done, flag, null, with_instance};
use super::ffi::*;
use super::instance::{ErrorStatus, Fmi3, Instance};
use crate::fmi::handle;
use crate::fmi::model::Model;

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3EnterContinuousTimeMode", |i| {
        done(i.enter_continuous_time_mode())
    })
}

pub unsafe fn evaluate_discrete_states<M: Model>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EvaluateDiscreteStates";
    with_instance::<M>(c, F, |i| {
        Err(i.refuse(
            F,
            "this FMU has no discrete states (providesEvaluateDiscreteStates = false)",
        ))
    })
}

pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    with_instance::<M>(c, F, |i| {
        let (
            Some(update),
            Some(terminate),
            Some(nominals),
            Some(values),
            Some(defined),
            Some(next),
        ) = (
            discrete_states_need_update.as_mut(),
            terminate_simulation.as_mut(),
            nominals_changed.as_mut(),
            values_changed.as_mut(),
            next_event_time_defined.as_mut(),
            next_event_time.as_mut(),
        )
        else {
            return Err(null(i, F, "an output argument"));
        };
        let states = i.update_discrete_states()?;
        *update = flag(states.update_needed);
        *terminate = flag(states.terminate_simulation);
        *nominals = flag(states.nominals_changed);
        *values = flag(states.values_changed);
        *defined = flag(states.next_event_time.is_some());
        *next = states.next_event_time.unwrap_or(0.0);
        Ok(fmi3OK)
    })
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    handle::completed_integrator_step::<M, Fmi3, _>(c, enter_event_mode, terminate_simulation, flag)
}

pub unsafe fn set_time<M: Model>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    with_instance::<M>(c, "fmi3SetTime", |i| done(i.set_time(time)))
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    handle::set_continuous_states::<M, Fmi3>(c, "continuousStates[]", x, nx)
}

/// The ME functions that fill an array of the states' length: `body` with the slice.
unsafe fn states_out<M: Model>(
    c: fmi3Instance,
    names: (&str, &str),
    p: *mut fmi3Float64,
    n: usize,
    body: impl FnOnce(&mut Instance<M>, &mut [f64]) -> Result<(), ErrorStatus>,
) -> fmi3Status {
    handle::states_out(c, names, p, n, body)
}

pub unsafe fn get_continuous_state_derivatives<M: Model>(
    c: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    states_out::<M>(
        c,
        ("fmi3GetContinuousStateDerivatives", "derivatives[]"),
        derivatives,
        nx,
        |i, dx| i.get_derivatives(dx),
    )
}

pub unsafe fn get_event_indicators<M: Model>(
    c: fmi3Instance,
    indicators: *mut fmi3Float64,
    ni: usize,
) -> fmi3Status {
    states_out::<M>(
        c,
        ("fmi3GetEventIndicators", "eventIndicators[]"),
        indicators,
        ni,
        |i, z| i.get_event_indicators(z.len()),
    )
}

pub unsafe fn get_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    states_out::<M>(
        c,
        ("fmi3GetContinuousStates", "continuousStates[]"),
        x,
        nx,
        |i, x| i.get_continuous_states(x),
    )
}

pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    states_out::<M>(
        c,
        ("fmi3GetNominalsOfContinuousStates", "nominals[]"),
        nominals,
        nx,
        |i, n| i.get_nominals(n),
    )
}

/// fmi3GetNumberOfEventIndicators and fmi3GetNumberOfContinuousStates: the model's numbers,
/// answered whatever the interface (they describe the FMU, and change nothing).
unsafe fn count<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    out: *mut usize,
    value: impl FnOnce(&Instance<M>) -> usize,
) -> fmi3Status {
    with_instance::<M>(c, function, |i| {
        let Some(out) = out.as_mut() else {
            return Err(null(i, function, "the count"));
        };
        *out = value(i);
        Ok(fmi3OK)
    })
}

pub unsafe fn get_number_of_event_indicators<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    count::<M>(c, "fmi3GetNumberOfEventIndicators", n, |_| 0)
}

pub unsafe fn get_number_of_continuous_states<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    count::<M>(c, "fmi3GetNumberOfContinuousStates", n, |i| i.state_count())
}
