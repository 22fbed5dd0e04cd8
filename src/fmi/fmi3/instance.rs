//! An FMI 3.0 instance: the version-neutral state machine [`Machine`] in FMI 3.0's names
//! (FMI 3.0 section 2.3), as `fmi2::Instance` is FMI 2.0's. Co-Simulation without Event Mode
//! (`hasEventMode = false`): Instantiated, Initialization Mode, Step Mode, Terminated; Model
//! Exchange: Event Mode and Continuous-Time Mode in place of Step Mode. Configuration Mode,
//! Clock Activation Mode and Intermediate Update Mode never occur (this FMU has no structural
//! parameters, no clocks and no intermediate update). Here: the calls only FMI 3.0 has
//! (`time` as a variable, the experiment set on entering initialization, the adjoint
//! derivative). Everything here is safe Rust; the C boundary is in `common.rs`,
//! `cosimulation.rs` and `model_exchange.rs`.

use serde::{Deserialize, Serialize};

use super::ffi::*;
use crate::fmi::handle::Tags;
use crate::fmi::info::ModelInfo;
pub use crate::fmi::machine::{ErrorStatus, Interface};
use crate::fmi::machine::{Machine, Version};
use crate::fmi::model::Model;
use crate::fmi::values::Value;

/// The states of FMI 3.0's state machine that occur here. (New variants go last: a
/// serialized state holds the variant's index.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
    Fatal,
}

use Mode::*;

/// FMI 3.0 as a [`Version`] of the state machine.
pub struct Fmi3;

impl Version for Fmi3 {
    type Mode = Mode;
    const PREFIX: &'static str = "fmi3";
    const INSTANTIATED: Mode = Instantiated;
    const INITIALIZATION_MODE: Mode = InitializationMode;
    const STEP: Mode = StepMode;
    const EVENT_MODE: Mode = EventMode;
    const CONTINUOUS_TIME_MODE: Mode = ContinuousTimeMode;
    const TERMINATED: Mode = Terminated;
    const ERROR: Mode = Error;
    const FATAL: Mode = Fatal;
    const GET_DERIVATIVES: &'static str = "fmi3GetContinuousStateDerivatives";
    const N_STATES: &'static str = "nContinuousStates";
    const N_EVENT_INDICATORS: &'static str = "nEventIndicators";
    /// FMI 3.0 allows them in Initialization Mode too.
    const NOMINALS: &'static [Mode] = &[
        Instantiated,
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];

    fn token(info: &'static ModelInfo) -> &'static str {
        info.instantiation_token()
    }
}

impl Tags for Fmi3 {
    const INSTANCE_TAG: u64 = 0x0f31_3000_0000_0001;
    const STATE_TAG: u64 = 0x0f31_3000_0000_0002;
    const FMU_STATE: &'static str = "FMUState";
    const DESERIALIZE: &'static str = "fmi3DeserializeFMUState";
}

/// What fmi3UpdateDiscreteStates reports: no discrete states, no events, so all false.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteStates {
    pub update_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// What fmi3GetFMUState saves: the instance's state and where in the state machine it was.
pub type Snapshot<M> = crate::fmi::machine::Snapshot<M, Fmi3>;

pub type Instance<M> = Machine<M, Fmi3>;

impl<M: Model> Machine<M, Fmi3> {
    /// fmi3EnterInitializationMode: the experiment's start and stop time, then
    /// initialization. The tolerance is for the model's own integrator, which has none to set.
    pub fn enter_initialization_mode(
        &mut self,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3EnterInitializationMode";
        self.expect(F, &[Instantiated])?;
        (self.core.set_experiment(start, stop)).map_err(|m| self.refuse(F, &m))?;
        self.begin_initialization();
        Ok(())
    }

    /// Reads variables for fmi3Get{Float64,Int32,Boolean,String}; `read` turns each value
    /// into the C value or says the type is wrong. `time` (the independent variable, value
    /// reference [`time_reference`]) is read as the instance's time.
    pub fn get<T>(
        &mut self,
        function: &str,
        vrs: &[fmi3ValueReference],
        out: &mut [T],
        mut read: impl FnMut(&Value) -> Option<T>,
    ) -> Result<(), ErrorStatus> {
        self.prepare_get(function)?;
        let time = time_reference::<M>();
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let value = if *vr == time {
                Value::Real(self.time())
            } else {
                let Some(value) = self.core.values().get(*vr as usize) else {
                    return Err(self.refuse(
                        function,
                        &format!("value reference {vr} does not exist (this FMU has 0..{time})"),
                    ));
                };
                value.clone()
            };
            match read(&value) {
                Some(v) => *slot = v,
                None => {
                    let (name, type_name) = if *vr == time {
                        ("time", "Float64")
                    } else {
                        let v = &M::info().variables[*vr as usize];
                        (v.name, type_name(v.start.type_name()))
                    };
                    return Err(self.refuse(
                        function,
                        &format!("{name} (value reference {vr}) is a {type_name}"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Writes variables for fmi3Set*: `time` is not one of them.
    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi3ValueReference],
        values: Vec<Value>,
    ) -> Result<(), ErrorStatus> {
        self.expect(function, &Fmi3::SET)?;
        if vrs.contains(&time_reference::<M>()) {
            return Err(self.refuse(
                function,
                "time is the independent variable: it cannot be set (fmi3SetTime sets it in Model Exchange)",
            ));
        }
        self.store(function, vrs, values)
    }

    /// fmi3DoStep; returns the time reached (`lastSuccessfulTime`).
    pub fn do_step(&mut self, current: f64, step: f64) -> Result<f64, ErrorStatus> {
        self.step(current, step)?;
        Ok(self.time())
    }

    pub fn enter_event_mode(&mut self) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3EnterEventMode";
        if self.interface == Interface::CoSimulation {
            return Err(self.refuse(
                F,
                "this Co-Simulation FMU has no Event Mode (hasEventMode = false)",
            ));
        }
        self.expect(F, &Fmi3::ENTER_EVENT_MODE)?;
        self.enter(EventMode);
        Ok(())
    }

    pub fn update_discrete_states(&mut self) -> Result<DiscreteStates, ErrorStatus> {
        self.expect_me("fmi3UpdateDiscreteStates", &[EventMode])?;
        Ok(DiscreteStates::default())
    }

    /// fmi3GetAdjointDerivative: `sensitivity = Jᵀ · seed` (seed one number per unknown,
    /// sensitivity one per known), from the same exact partials: column j of J is the
    /// directional derivative along known j.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[fmi3ValueReference],
        knowns: &[fmi3ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ErrorStatus> {
        const F: &str = "fmi3GetAdjointDerivative";
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(self.refuse(F, &format!("seed holds {v}, not a finite number")));
        }
        let mut column = vec![0.0; unknowns.len()];
        for (j, slot) in out.iter_mut().enumerate() {
            let mut unit = vec![0.0; knowns.len()];
            unit[j] = 1.0;
            self.directional_derivative(F, unknowns, knowns, &unit, &mut column)?;
            *slot = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        if out.is_empty() {
            // No knowns: nothing to compute, but the call is checked all the same.
            self.directional_derivative(F, unknowns, knowns, &[], &mut column)?;
        }
        Ok(())
    }
}

/// The value reference of `time`, the independent variable FMI 3.0 asks for: the one after
/// the model's variables (theirs are the same as in FMI 2.0).
pub fn time_reference<M: Model>() -> fmi3ValueReference {
    M::info().variables.len() as fmi3ValueReference
}

/// FMI 3.0's name of a core type.
pub fn type_name(core: &str) -> &'static str {
    match core {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        _ => "String",
    }
}
