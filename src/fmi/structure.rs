//! What a description's `<ModelStructure>` says, version-neutral: for each output, state
//! derivative and initial unknown the value references it depends on. FMI 2.0 writes them as
//! indices (value reference + 1, `fmi2/description.rs`), FMI 3.0 as value references
//! (`fmi3/description.rs`).

use super::info::ModelInfo;
use super::variable::{Causality, Variability, Variable};

/// The value references of the variables `names`.
fn references(info: &ModelInfo, names: &[&str]) -> Vec<usize> {
    let reference = |name: &&str| {
        info.variable(name)
            .expect("a dependency names an existing variable")
            .0
    };
    names.iter().map(reference).collect()
}

/// The exact dependencies the model gives (for some outputs and derivatives, or none).
fn exact(info: &ModelInfo) -> Vec<(usize, Vec<usize>)> {
    info.dependencies.map(|f| f()).unwrap_or_default()
}

/// Those of the output or derivative at `vr` in `exact`, if any.
fn exact_of(exact: &[(usize, Vec<usize>)], vr: usize) -> Option<Vec<usize>> {
    (exact.iter().find(|(unknown, _)| *unknown == vr)).map(|(_, on)| on.clone())
}

/// The dependencies of an output without exact ones: the inputs it declares and, in a Model
/// Exchange FMU, for a continuous output every continuous state (sorted).
fn declared(info: &ModelInfo, v: &Variable) -> Vec<usize> {
    let mut on = references(info, v.depends_on);
    if !info.model_exchange {
        return on;
    }
    if v.variability == Variability::Continuous {
        on.extend(info.continuous_states().iter().map(|&(s, _)| s));
    }
    on.sort_unstable();
    on.dedup();
    on
}

/// Every output (value reference) with what it depends on.
pub fn outputs(info: &ModelInfo) -> Vec<(usize, Vec<usize>)> {
    let exact = exact(info);
    (info.variables.iter().enumerate())
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i, exact_of(&exact, i).unwrap_or_else(|| declared(info, v))))
        .collect()
}

/// Every state derivative with its exact dependencies (`None`: it may depend on every state
/// and input).
pub fn derivatives(info: &ModelInfo) -> Vec<(usize, Option<Vec<usize>>)> {
    let exact = exact(info);
    (info.continuous_states().iter())
        .map(|&(_, d)| (d, exact_of(&exact, d)))
        .collect()
}

/// The initial unknowns with what they depend on. Outputs and calculated parameters are
/// computed at initialization from the knowns of initialization mode (the inputs and the
/// variables with initial="exact", here every parameter); so are the continuous states and
/// their derivatives. Each depends on all of them unless it says which
/// (`initially_depends_on`).
pub fn initial_unknowns(info: &ModelInfo) -> Vec<(usize, Vec<usize>)> {
    let knowns: Vec<usize> = (info.variables.iter().enumerate())
        .filter(|(_, v)| matches!(v.causality, Causality::Input | Causality::Parameter))
        .map(|(i, _)| i)
        .collect();
    let computed = |(i, v): &(usize, &Variable)| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) || info.is_state(*i)
            || info.is_derivative(*i)
    };
    (info.variables.iter().enumerate())
        .filter(computed)
        .map(|(i, v)| {
            let on = match v.initially_depends_on {
                None => knowns.clone(),
                Some(names) => references(info, names),
            };
            (i, on)
        })
        .collect()
}
