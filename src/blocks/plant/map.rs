//! The map between a plant FMU's value references and the positions in its state-space
//! function's vectors ([`StateSpace`]), by the variables' names, and what the generic plant
//! FMU ([`super::PlantFmu`]) needs of the function through it: the inputs, the
//! derivatives, the outputs and locals, the directional derivatives and the exact
//! ModelStructure. The knowns are the continuous states then the Real inputs, the unknowns
//! the state derivatives then the outputs.

use std::any::TypeId;
use std::sync::{Mutex, PoisonError};

use crate::fmi::{Direction, ModelInfo, Values};
use crate::math::state_space::StateSpace;

/// Where a value reference sits in a plant's (states, inputs) and (derivatives, outputs).
#[derive(Debug)]
pub struct StateSpaceMap {
    /// Per value reference: its position among the knowns, if it is one.
    known: Vec<Option<usize>>,
    /// Per value reference: its position among the unknowns, if it is one.
    unknown: Vec<Option<usize>>,
    knowns: usize,
    unknowns: usize,
    /// The value references of the states, the derivatives, the inputs, the outputs, in the
    /// plant's order.
    states: Vec<u32>,
    derivatives: Vec<u32>,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
}

impl StateSpaceMap {
    /// The map of `info`'s variables onto a function whose states are `info`'s continuous
    /// states in order (their names must be `states`), whose inputs are `inputs` and whose
    /// outputs are `outputs` (names of `info`'s variables).
    ///
    /// # Panics
    /// If a name is not one of `info`'s variables or the states are not `info`'s: a bug in
    /// the model, found by its first test.
    pub fn new(info: &ModelInfo, states: &[&str], inputs: &[&str], outputs: &[&str]) -> Self {
        let n = info.variables.len();
        let (mut known, mut unknown) = (vec![None; n], vec![None; n]);
        let continuous = info.continuous_states();
        let vr = |name: &str| {
            info.variable(name)
                .unwrap_or_else(|| panic!("{} has no variable {name}", info.identifier))
                .0
        };
        assert_eq!(
            continuous.len(),
            states.len(),
            "{}: the states",
            info.identifier
        );
        for (i, (&(state, derivative), name)) in continuous.iter().zip(states).enumerate() {
            assert_eq!(
                info.variables[state].name, *name,
                "{}: state {i}",
                info.identifier
            );
            known[state] = Some(i);
            unknown[derivative] = Some(i);
        }
        for (j, name) in inputs.iter().enumerate() {
            known[vr(name)] = Some(states.len() + j);
        }
        for (i, name) in outputs.iter().enumerate() {
            unknown[vr(name)] = Some(states.len() + i);
        }
        let vrs = |names: &[&str]| names.iter().map(|n| vr(n) as u32).collect();
        StateSpaceMap {
            known,
            unknown,
            knowns: states.len() + inputs.len(),
            unknowns: states.len() + outputs.len(),
            states: continuous.iter().map(|&(s, _)| s as u32).collect(),
            derivatives: continuous.iter().map(|&(_, d)| d as u32).collect(),
            inputs: vrs(inputs),
            outputs: vrs(outputs),
        }
    }

    /// The map of `info`'s variables onto plant `P`'s vectors ([`StateSpaceMap::new`] with
    /// the plant's names).
    pub fn of<P, const NX: usize, const NU: usize, const NY: usize>(info: &ModelInfo) -> Self
    where
        P: StateSpace<NX, NU, NY>,
    {
        Self::new(info, &P::STATES, &P::INPUTS, &P::OUTPUTS)
    }

    /// The map of the model `K` (a plant, a controller): built by `build` at the first use,
    /// then kept, one for each model.
    pub fn shared<K: 'static>(build: impl FnOnce() -> StateSpaceMap) -> &'static StateSpaceMap {
        static MAPS: Mutex<Vec<(TypeId, &'static StateSpaceMap)>> = Mutex::new(Vec::new());
        let mut maps = MAPS.lock().unwrap_or_else(PoisonError::into_inner);
        let model = TypeId::of::<K>();
        if let Some(&(_, map)) = maps.iter().find(|(m, _)| *m == model) {
            return map;
        }
        let map: &'static StateSpaceMap = Box::leak(Box::new(build()));
        maps.push((model, map));
        map
    }

    /// The plant's input vector, read from `values`.
    #[inline]
    pub fn inputs<const NU: usize>(&self, values: &Values) -> [f64; NU] {
        std::array::from_fn(|j| values.real(self.inputs[j]))
    }

    /// The state derivatives of `plant` at the states `x` and the inputs in `values`.
    #[inline]
    pub fn derivatives<P, const NX: usize, const NU: usize, const NY: usize>(
        &self,
        plant: &P,
        x: &[f64; NX],
        values: &Values,
    ) -> [f64; NX]
    where
        P: StateSpace<NX, NU, NY>,
    {
        plant.evaluate(x, &self.inputs(values), None)
    }

    /// Writes into `values` the outputs of `plant` at the states `x` and the inputs in
    /// `values`, and the states and their derivatives (outputs or locals).
    pub fn write_outputs<P, const NX: usize, const NU: usize, const NY: usize>(
        &self,
        plant: &P,
        x: &[f64; NX],
        values: &mut Values,
    ) where
        P: StateSpace<NX, NU, NY>,
    {
        let (dx, y) = plant.derivatives_and_outputs(x, &self.inputs(values));
        let written = (self.states.iter().zip(x))
            .chain(self.derivatives.iter().zip(&dx))
            .chain(self.outputs.iter().zip(&y));
        for (&vr, &v) in written {
            values.set_real(vr, v);
        }
    }

    /// Writes the states `x` into `values` (a controller in Co-Simulation: its locals).
    pub fn write_states(&self, x: &[f64], values: &mut Values) {
        for (&vr, &v) in self.states.iter().zip(x) {
            values.set_real(vr, v);
        }
    }

    /// fmi2GetDirectionalDerivative of `plant` at the states `x` and the inputs in `values`:
    /// `out[i] = Σ_j ∂unknowns[i]/∂knowns[j] · seed[j]`; `Err` names a reference that is not
    /// a known. An unknown that is not one of the plant's (a discrete output, fixed after
    /// initialization) has 0.
    pub fn directional<P, const NX: usize, const NU: usize, const NY: usize>(
        &self,
        plant: &P,
        x: &[f64; NX],
        values: &Values,
        direction: Direction,
        out: &mut [f64],
    ) -> Result<(), String>
    where
        P: StateSpace<NX, NU, NY>,
    {
        let dz = self.direction(direction.knowns, direction.seed)?;
        let (dx, du) = (
            std::array::from_fn(|i| dz[i]),
            std::array::from_fn(|j| dz[NX + j]),
        );
        let (dd, dy) = plant.directional(x, &self.inputs(values), &dx, &du);
        let along: Vec<f64> = dd.iter().chain(&dy).copied().collect();
        self.pick(direction.unknowns, &along, out);
        Ok(())
    }

    /// The direction in the knowns of `seed` on the value references `knowns` (a reference
    /// given twice adds its seeds); `Err` names a reference that is not a known.
    fn direction(&self, knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, String> {
        let mut dz = vec![0.0; self.knowns];
        for (&vr, &s) in knowns.iter().zip(seed) {
            match self.known.get(vr as usize).copied().flatten() {
                Some(j) => dz[j] += s,
                None => return Err(format!("value reference {vr} is not a known of this model")),
            }
        }
        Ok(dz)
    }

    /// The derivatives of the unknowns `unknowns` out of `along`, the derivative of every
    /// unknown; an output that is not one of the function's (a discrete output, fixed after
    /// initialization) has 0.
    fn pick(&self, unknowns: &[u32], along: &[f64], out: &mut [f64]) {
        for (&vr, o) in unknowns.iter().zip(out) {
            *o = match self.unknown.get(vr as usize).copied().flatten() {
                Some(i) => along[i],
                None => 0.0,
            };
        }
    }

    /// The dependencies of every unknown (by value reference) on the knowns (value references,
    /// sorted), from the sparsity `depends[unknown][known]` of the plant's Jacobian
    /// ([`StateSpace::sparsity`]).
    pub fn dependencies(&self, depends: &[Vec<bool>]) -> Vec<(usize, Vec<usize>)> {
        assert!(
            depends.len() == self.unknowns && depends.iter().all(|row| row.len() == self.knowns),
            "sparsity of the wrong shape"
        );
        let mut known_vr = vec![0; self.knowns];
        for (vr, j) in self.known.iter().enumerate() {
            if let Some(j) = j {
                known_vr[*j] = vr;
            }
        }
        let mut result = Vec::new();
        for (vr, i) in self.unknown.iter().enumerate() {
            if let Some(i) = i {
                let mut on: Vec<usize> = (0..self.knowns)
                    .filter(|&j| depends[*i][j])
                    .map(|j| known_vr[j])
                    .collect();
                on.sort_unstable();
                result.push((vr, on));
            }
        }
        result
    }
}
