//! The 10 FMI 2.0 functions of Model Exchange only (FMI 2.0.4 section 3.2.2: the event and
//! continuous-time modes, time, the continuous states and their derivatives); the shared ones
//! are in `common.rs`.
#![allow(clippy::missing_safety_doc)]

use super::common::{done, null, with_instance};
use super::ffi::*;
use super::instance::{ErrorStatus, Fmi2, Instance};
use crate::fmi::handle;
use crate::fmi::model::Model;

pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterEventMode", |i| done(i.enter_event_mode()))
}

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    with_instance::<M>(c, F, |i| {
        let Some(out) = event_info.as_mut() else {
            return Err(null(i, F, "eventInfo"));
        };
        let info = i.new_discrete_states()?;
        let flag = |b: bool| if b { fmi2True } else { fmi2False };
        *out = fmi2EventInfo {
            newDiscreteStatesNeeded: flag(info.new_discrete_states_needed),
            terminateSimulation: flag(info.terminate_simulation),
            nominalsOfContinuousStatesChanged: flag(info.nominals_changed),
            valuesOfContinuousStatesChanged: flag(info.values_changed),
            nextEventTimeDefined: flag(info.next_event_time.is_some()),
            nextEventTime: info.next_event_time.unwrap_or(0.0),
        };
        Ok(fmi2OK)
    })
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterContinuousTimeMode", |i| {
        done(i.enter_continuous_time_mode())
    })
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    handle::completed_integrator_step::<M, Fmi2, _>(
        c,
        enter_event_mode,
        terminate_simulation,
        |b| if b { fmi2True } else { fmi2False },
    )
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetTime", |i| done(i.set_time(time)))
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    handle::set_continuous_states::<M, Fmi2>(c, "x[]", x, nx)
}

/// The ME functions that fill an array of the states' length: `body` with the slice.
unsafe fn states_out<M: Model>(
    c: fmi2Component,
    names: (&str, &str),
    p: *mut fmi2Real,
    n: usize,
    body: impl FnOnce(&mut Instance<M>, &mut [f64]) -> Result<(), ErrorStatus>,
) -> fmi2Status {
    handle::states_out(c, names, p, n, body)
}

pub unsafe fn get_derivatives<M: Model>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    states_out::<M>(
        c,
        ("fmi2GetDerivatives", "derivatives[]"),
        derivatives,
        nx,
        |i, dx| i.get_derivatives(dx),
    )
}

pub unsafe fn get_event_indicators<M: Model>(
    c: fmi2Component,
    indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    states_out::<M>(
        c,
        ("fmi2GetEventIndicators", "eventIndicators[]"),
        indicators,
        ni,
        |i, z| i.get_event_indicators(z.len()),
    )
}

pub unsafe fn get_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    states_out::<M>(c, ("fmi2GetContinuousStates", "x[]"), x, nx, |i, x| {
        i.get_continuous_states(x)
    })
}

pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    nominals: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    states_out::<M>(
        c,
        ("fmi2GetNominalsOfContinuousStates", "x_nominal[]"),
        nominals,
        nx,
        |i, n| i.get_nominals(n),
    )
}
