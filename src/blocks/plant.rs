//! A plant is its physics: one state-space function of its continuous states and inputs to
//! its state derivatives and outputs ([`StateSpace`], written once over any
//! [`crate::math::real::Real`]), with its parameters, its initialization (a trim) and the
//! checks of a state ([`Plant`]). [`PlantFmu`] makes any plant an FMU, once for all:
//!
//! - Co-Simulation: RK4 over the `f64` evaluation of that function, the communication step
//!   split into equal steps no longer than the plant's `solver_step`, the attitude quaternion
//!   put back on the unit sphere after every step ([`rigid_body::normalize_attitude`]), every
//!   state checked;
//! - Model Exchange: the same function's derivatives and outputs at the importer's states;
//! - the directional derivatives and the model structure: the same function in dual numbers
//!   (exact, by forward-mode automatic differentiation);
//! - the saved FMU state: the rigid body's numbers ([`rigid_body::save_body`]) then the
//!   plant's own states in the order [`Plant::SAVED`] names.
//!
//! The state vector is the rigid body's 13 numbers ([`rigid_body`]) then the plant's own.

pub mod map;
pub mod rigid_body;

use std::fmt::Debug;

use nalgebra::SVector;

pub use map::StateSpaceMap;

use crate::fmi::declare::{Group, Slot};
use crate::fmi::{Direction, Log, Model, ModelInfo, Values};
use crate::math::rigid_body::BODY_STATES;
use crate::math::rk4::{rk4_step, substeps};
use crate::math::state_space::StateSpace;
use rigid_body::{check_attitude, load_body, normalize_attitude, save_body, SAVED_BODY_LEN};

/// A plant of `NX` continuous states, `NU` inputs and `NY` outputs: its state-space function
/// (the supertrait) and what its FMU needs beside it. Everything else the FMU does is
/// [`PlantFmu`]'s, the same for every plant.
pub trait Plant<const NX: usize, const NU: usize, const NY: usize>:
    StateSpace<NX, NU, NY> + Clone + Debug + Send + 'static
{
    /// The plant's name in messages ("F-16").
    const NAME: &'static str;
    /// The FMU's description ([`plant_info`]).
    const INFO: &'static ModelInfo;

    /// Which derivatives and outputs depend on which states and inputs (`[unknown][known]`,
    /// as [`StateSpace::sparsity`] gives them): the FMU's ModelStructure.
    const STRUCTURE: fn() -> Vec<Vec<bool>>;

    /// The plant as the parameters in `values` configure it.
    fn configure(values: &Values) -> Self;

    /// The largest RK4 step of Co-Simulation (a parameter in `values`), s.
    fn solver_step(values: &Values) -> f64;

    /// The state vector before initialization (at instantiation and reset), from the start
    /// values in `values`.
    fn start(&self, values: &Values) -> [f64; NX];

    /// The trim outputs: fixed at initialization, written once.
    type Trim: Group;
    /// Where the trim outputs sit in the FMU's variables.
    const TRIM: Slot<Self::Trim>;

    /// The initial state vector (its attitude quaternion of unit norm) that the parameters
    /// and the inputs' start values in `values` fix, and the trim outputs; events and
    /// warnings to `log`.
    fn initialize(&self, values: &Values, log: &Log) -> Result<([f64; NX], Self::Trim), String>;

    /// Refuses a (finite) state `x` at the inputs `u` where the plant is not defined, naming
    /// what is wrong.
    fn check(&self, x: &[f64; NX], u: &[f64; NU]) -> Result<(), String>;

    /// The limits of its flight envelope that the plant is outside at the end of a step
    /// (beyond a structural limit, outside its data), with the outputs of that step in
    /// `values`: for each, a name (the same while the excursion lasts) and what was left by how
    /// much. The flight goes on; [`PlantFmu`] warns once per excursion, when it begins.
    fn outside_limits(&self, values: &Values) -> Vec<(&'static str, String)> {
        let _ = values;
        Vec::new()
    }

    /// The positions in the state vector of the plant's own states (each once), in the order
    /// a saved FMU state holds them after the rigid body's numbers.
    const SAVED: &'static [usize];

    /// Refuses, in a saved state `x` (finite, its attitude near the unit sphere), what the
    /// plant cannot hold.
    fn check_saved(&self, x: &[f64; NX]) -> Result<(), String> {
        let _ = x;
        Ok(())
    }

    /// Refuses what Co-Simulation allows and Model Exchange does not
    /// ([`Model::check_model_exchange`]).
    fn check_model_exchange(&self) -> Result<(), String> {
        Ok(())
    }
}

/// The description of plant `P`'s FMU: `info` (identifier, what it is, its variables in
/// value-reference order, its default experiment) with Model Exchange and exact directional
/// derivatives, its ModelStructure the plant's [`Plant::STRUCTURE`] through its map.
pub const fn plant_info<P, const NX: usize, const NU: usize, const NY: usize>(
    info: ModelInfo,
) -> ModelInfo
where
    P: Plant<NX, NU, NY>,
{
    info.with_state_space(dependencies::<P, NX, NU, NY>)
}

/// The dependencies of plant `P`'s outputs and derivatives, by value reference.
fn dependencies<P, const NX: usize, const NU: usize, const NY: usize>() -> Vec<(usize, Vec<usize>)>
where
    P: Plant<NX, NU, NY>,
{
    map_of::<P, NX, NU, NY>().dependencies(&(P::STRUCTURE)())
}

/// Where plant `P`'s FMU variables sit in its vectors: built from its description at the
/// first use, then kept, one for each plant.
///
/// # Panics
/// If the description's continuous states are not the plant's `STATES` or a name of its
/// `INPUTS` or `OUTPUTS` is no variable: a bug in the plant, found by its first test.
pub fn map_of<P, const NX: usize, const NU: usize, const NY: usize>() -> &'static StateSpaceMap
where
    P: Plant<NX, NU, NY>,
{
    StateSpaceMap::shared::<P>(|| StateSpaceMap::of::<P, NX, NU, NY>(P::INFO))
}

/// How long the flight must be back inside a limit before its excursion is over, s.
pub const EXCURSION_END: f64 = 1.0;

/// The FMU of plant `P`: the plant as the parameters configured it and its state vector (in
/// Co-Simulation the attitude of unit norm after every step; in Model Exchange as the
/// importer's integrator carries it).
#[derive(Clone, Debug)]
pub struct PlantFmu<P, const NX: usize, const NU: usize, const NY: usize> {
    /// Where the FMU's variables sit in the plant's vectors ([`map_of`]).
    map: &'static StateSpaceMap,
    plant: P,
    solver_step: f64,
    x: [f64; NX],
    /// The excursions ([`Plant::outside_limits`]) under way: each limit and the last time the
    /// flight was outside it.
    outside: Vec<(&'static str, f64)>,
    /// The warnings of the last step: the excursions that began in it.
    warnings: Vec<String>,
}

impl<P: Plant<NX, NU, NY>, const NX: usize, const NU: usize, const NY: usize>
    PlantFmu<P, NX, NU, NY>
{
    /// The plant, as the parameters configured it.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The current state vector.
    pub fn state(&self) -> &[f64; NX] {
        &self.x
    }

    /// Integrates from `time` over `step` with the inputs in `values` held, in equal RK4
    /// steps no longer than `solver_step`, each state checked; on `Err` (the first state
    /// refused, with its time) the state is unchanged.
    pub fn advance(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let u = self.map.inputs(values);
        let (n, h) = substeps(step, self.solver_step)?;
        let derivative =
            |x: &SVector<f64, NX>| SVector::from(self.plant.evaluate(&(*x).into(), &u, None));
        let mut x = SVector::from(self.x);
        for i in 0..n {
            x = rk4_step(&x, h, derivative);
            normalize_attitude(x.as_mut_slice());
            check(&self.plant, &x.into(), &u)
                .map_err(|m| format!("at t = {:.6} s: {m}", time + (i + 1) as f64 * h))?;
        }
        self.x = x.into();
        Ok(())
    }

    /// Refuses the current state, with the inputs in `values`, where the plant is not defined.
    fn check_state(&self, values: &Values) -> Result<(), String> {
        check(&self.plant, &self.x, &self.map.inputs(values))
    }

    /// Writes into `values` the outputs of the current state and the inputs in `values`, and
    /// the states and their derivatives.
    fn write_outputs(&self, values: &mut Values) {
        self.map.write_outputs(&self.plant, &self.x, values);
    }

    /// Follows the excursions beyond the plant's limits at `time`, its outputs in `values`:
    /// a warning when one begins, none while it lasts; it is over once the flight has been
    /// back inside for [`EXCURSION_END`] (an oscillation across a limit is one excursion).
    fn watch_limits(&mut self, time: f64, values: &Values) {
        self.outside
            .retain(|&(_, last)| time - last < EXCURSION_END);
        for (limit, what) in self.plant.outside_limits(values) {
            match self.outside.iter_mut().find(|(l, _)| *l == limit) {
                Some((_, last)) => *last = time,
                None => {
                    self.warnings.push(format!("at t = {time:.3} s: {what}"));
                    self.outside.push((limit, time));
                }
            }
        }
    }
}

/// Refuses a state `x` at the inputs `u` that is not finite or where `plant` is not defined.
fn check<P, const NX: usize, const NU: usize, const NY: usize>(
    plant: &P,
    x: &[f64; NX],
    u: &[f64; NU],
) -> Result<(), String>
where
    P: Plant<NX, NU, NY>,
{
    if x.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "the state is no longer finite (the {} diverged)",
            P::NAME
        ));
    }
    plant.check(x, u)
}

impl<P: Plant<NX, NU, NY>, const NX: usize, const NU: usize, const NY: usize> Model
    for PlantFmu<P, NX, NU, NY>
{
    /// The rigid body's numbers, then the plant's own states ([`Plant::SAVED`]).
    type Saved = Vec<f64>;

    fn info() -> &'static ModelInfo {
        P::INFO
    }

    fn new() -> Self {
        let values = Values::start(P::INFO.variables);
        let plant = P::configure(&values);
        PlantFmu {
            map: map_of::<P, NX, NU, NY>(),
            x: plant.start(&values),
            solver_step: P::solver_step(&values),
            plant,
            outside: Vec::new(),
            warnings: Vec::new(),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let plant = P::configure(values);
        let (x, trim) = plant.initialize(values, log)?;
        check(&plant, &x, &self.map.inputs(values))
            .map_err(|m| format!("the initial state: {m}"))?;
        *self = PlantFmu {
            map: self.map,
            plant,
            solver_step: P::solver_step(values),
            x,
            outside: Vec::new(),
            warnings: Vec::new(),
        };
        P::TRIM.write(values, &trim);
        self.write_outputs(values);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.advance(time, step, values)?;
        self.write_outputs(values);
        self.watch_limits(time + step, values);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save(&self) -> Vec<f64> {
        let mut numbers = save_body(&self.x).to_vec();
        numbers.extend(P::SAVED.iter().map(|&i| self.x[i]));
        numbers
    }

    fn load(&mut self, n: Vec<f64>, values: &Values) -> Result<(), String> {
        let plant = P::configure(values);
        if n.len() != NX {
            return Err(format!(
                "the saved {} state holds {} numbers where {NX} were expected",
                P::NAME,
                n.len(),
            ));
        }
        let (body, own) = n.split_at(SAVED_BODY_LEN);
        if own.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "the saved {} state holds a non-finite number",
                P::NAME
            ));
        }
        let mut x = [0.0; NX];
        debug_assert_eq!(BODY_STATES + P::SAVED.len(), NX);
        x[..BODY_STATES].copy_from_slice(&load_body(body.try_into().expect("split at 13"))?);
        for (&i, &v) in P::SAVED.iter().zip(own) {
            x[i] = v;
        }
        plant.check_saved(&x)?;
        // An excursion under way when the state was saved warns again if it goes on.
        *self = PlantFmu {
            map: self.map,
            plant,
            solver_step: P::solver_step(values),
            x,
            outside: Vec::new(),
            warnings: Vec::new(),
        };
        Ok(())
    }

    fn check_model_exchange(&self, _values: &Values) -> Result<(), String> {
        self.plant.check_model_exchange()
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x);
    }

    fn set_continuous_states(&mut self, x: &[f64], _values: &Values) -> Result<(), String> {
        check_attitude(x)?;
        self.x = x.try_into().expect("the layer checked the length");
        Ok(())
    }

    /// The `f64` evaluation of the plant's state-space function, whose dual evaluations are
    /// the directional derivatives.
    #[inline]
    fn derivatives(&self, _time: f64, values: &Values, dx: &mut [f64]) -> Result<(), String> {
        self.check_state(values)?;
        dx.copy_from_slice(&self.map.derivatives(&self.plant, &self.x, values));
        Ok(())
    }

    fn compute_outputs(&self, _time: f64, values: &mut Values) -> Result<(), String> {
        self.check_state(values)?;
        self.write_outputs(values);
        Ok(())
    }

    /// Exact, by forward-mode automatic differentiation of the plant's state-space function;
    /// in Co-Simulation the same partials of the same equations at the current state.
    fn directional_derivative(
        &self,
        values: &Values,
        direction: Direction,
    ) -> Result<Vec<f64>, String> {
        self.check_state(values)?;
        let mut along = vec![0.0; direction.unknowns.len()];
        (self.map).directional(&self.plant, &self.x, values, direction, &mut along)?;
        Ok(along)
    }
}

/// Checks that a plant's [`Plant::SAVED`] names each of its own states once (for its tests).
#[cfg(test)]
pub(crate) fn assert_saved_is_every_own_state<
    P,
    const NX: usize,
    const NU: usize,
    const NY: usize,
>()
where
    P: Plant<NX, NU, NY>,
{
    let mut own = P::SAVED.to_vec();
    own.sort_unstable();
    assert_eq!(own, (BODY_STATES..NX).collect::<Vec<_>>(), "{}", P::NAME);
}
