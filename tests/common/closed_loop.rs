//! Closed loops of models driven directly through the `Model` trait, wired the way the
//! co-simulation runner wires the FMUs: fast enough to fly whole scenarios in every test run.
#![allow(dead_code)]

use flightfmu::fmi::{Causality, Log, Model, Value, Values};

/// A model with its values, addressed by variable name.
pub struct Block<M: Model> {
    pub model: M,
    pub values: Values,
}

impl<M: Model> Block<M> {
    pub fn new(parameters: &[(&str, f64)]) -> Self {
        let mut block = Block {
            model: M::new(),
            values: Values::start(M::info().variables),
        };
        for (name, value) in parameters {
            block.set(name, *value);
        }
        block
    }
    pub fn vr(name: &str) -> usize {
        M::info()
            .variable(name)
            .unwrap_or_else(|| panic!("{} has no {name}", M::info().identifier))
            .0
    }
    pub fn set(&mut self, name: &str, value: f64) {
        self.values.set_real(Self::vr(name) as u32, value);
    }
    pub fn get(&self, name: &str) -> f64 {
        match self.values.get(Self::vr(name)) {
            Some(Value::Real(r)) => *r,
            other => panic!("{name}: {other:?}"),
        }
    }
    /// Sets every input of this block that `from` has an output of the same name.
    pub fn take_from<N: Model>(&mut self, from: &Block<N>) {
        for v in M::info()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
        {
            if let Some((i, source)) = N::info().variable(v.name) {
                if source.causality == Causality::Output {
                    if let Some(Value::Real(r)) = from.values.get(i) {
                        self.values.set_real(Self::vr(v.name) as u32, *r);
                    }
                }
            }
        }
    }
    pub fn initialize(&mut self) {
        self.model
            .initialize(0.0, &mut self.values, &Log::silent())
            .unwrap();
    }
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.model
            .do_step(t, h, &mut self.values)
            .map_err(|e| format!("{} at t = {t}: {e}", M::info().identifier))
    }
}
