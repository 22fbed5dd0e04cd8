//! What a model says about itself besides its variables: identifier, default experiment,
//! interfaces, continuous states, dependencies, and its identity (GUID and pointer tag).

use super::variable::{Causality, Start, Variability, Variable};
use super::{fmi2, fmi3};

/// Per value reference of an output or state derivative, the value references of the states
/// and inputs it depends on ([`ModelInfo::with_dependencies`]).
pub type Dependencies = fn() -> Vec<(usize, Vec<usize>)>;

/// What the model says about itself besides its variables.
pub struct ModelInfo {
    pub identifier: &'static str,
    pub description: &'static str,
    pub variables: &'static [Variable],
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    /// Whether the FMU also implements Model Exchange ([`ModelInfo::with_model_exchange`]).
    pub model_exchange: bool,
    /// Whether the model computes directional derivatives
    /// ([`super::Model::directional_derivative`]; `providesDirectionalDerivative`).
    pub provides_directional_derivative: bool,
    /// The exact dependencies of the outputs and state derivatives on the continuous states
    /// and inputs ([`ModelInfo::with_dependencies`]).
    pub dependencies: Option<Dependencies>,
    /// The GUID and its hash, computed once from the description (the hash tags every
    /// instance and state pointer, checked on every call).
    identity: std::sync::OnceLock<Identity>,
    /// FMI 3.0's `instantiationToken`, computed once from the FMI 3.0 description.
    token: std::sync::OnceLock<String>,
    states: std::sync::OnceLock<Vec<(usize, usize)>>,
}

/// A model's identity: its GUID and a hash of it.
struct Identity {
    guid: String,
    tag: u64,
}

impl ModelInfo {
    /// A model's description: its identifier, what it is, its variables and its default
    /// experiment (start, stop, communication step).
    pub const fn new(
        identifier: &'static str,
        description: &'static str,
        variables: &'static [Variable],
        (start_time, stop_time, step_size): (f64, f64, f64),
    ) -> Self {
        ModelInfo {
            identifier,
            description,
            variables,
            start_time,
            stop_time,
            step_size,
            model_exchange: false,
            provides_directional_derivative: false,
            dependencies: None,
            identity: std::sync::OnceLock::new(),
            token: std::sync::OnceLock::new(),
            states: std::sync::OnceLock::new(),
        }
    }

    /// The model also implements Model Exchange: its continuous states are the variables its
    /// `der(x)` variables name, in their order (see [`ModelInfo::continuous_states`]).
    pub const fn with_model_exchange(mut self) -> Self {
        self.model_exchange = true;
        self
    }

    /// The model computes directional derivatives (`providesDirectionalDerivative="true"`).
    pub const fn with_directional_derivative(mut self) -> Self {
        self.provides_directional_derivative = true;
        self
    }

    /// The model knows exactly on which continuous states and inputs each output and state
    /// derivative depends: `dependencies()` gives, per value reference of an output or a
    /// `der(...)`, the value references it depends on (sorted; typically the sparsity of the
    /// model's exact Jacobian).
    /// ModelStructure's `<Outputs>` and `<Derivatives>` list them; an output it does not name
    /// keeps the dependencies it declares.
    pub const fn with_dependencies(
        mut self,
        dependencies: fn() -> Vec<(usize, Vec<usize>)>,
    ) -> Self {
        self.dependencies = Some(dependencies);
        self
    }

    /// A model written as one state-space function: Model Exchange beside Co-Simulation, its
    /// directional derivatives exact (the function's dual evaluation) and its ModelStructure
    /// what `dependencies` gives (see [`ModelInfo::with_dependencies`]).
    pub const fn with_state_space(self, dependencies: fn() -> Vec<(usize, Vec<usize>)>) -> Self {
        self.with_model_exchange()
            .with_directional_derivative()
            .with_dependencies(dependencies)
    }

    /// The continuous states, in the order of the state vector: (value reference of the
    /// state, value reference of its derivative `der(state)`), in the order of the `der(...)`
    /// variables. Empty for a Co-Simulation-only model.
    ///
    /// # Panics
    /// If a `der(x)` names no variable `x` that can be a state (a continuous Real output or
    /// local): a bug in the model's declaration, found by every build of its description.
    pub fn continuous_states(&self) -> &[(usize, usize)] {
        self.states.get_or_init(|| {
            (self.variables.iter().enumerate())
                .filter_map(|(d, v)| v.state_name().map(|x| (x, d)))
                .map(|(x, d)| {
                    let (s, state) = self
                        .variable(x)
                        .unwrap_or_else(|| panic!("der({x}): there is no variable {x}"));
                    assert!(
                        matches!(state.start, Start::Real(_))
                            && state.variability == Variability::Continuous
                            && matches!(state.causality, Causality::Output | Causality::Local),
                        "der({x}): {x} is not a continuous Real output or local"
                    );
                    (s, d)
                })
                .collect()
        })
    }

    /// Whether `vr` is a continuous state.
    pub fn is_state(&self, vr: usize) -> bool {
        self.continuous_states().iter().any(|&(s, _)| s == vr)
    }

    /// Whether `vr` is the derivative of a continuous state.
    pub fn is_derivative(&self, vr: usize) -> bool {
        self.continuous_states().iter().any(|&(_, d)| d == vr)
    }

    /// The nominal values of the continuous states, in their order.
    pub fn nominals(&self) -> impl Iterator<Item = f64> + '_ {
        (self.continuous_states().iter()).map(|&(s, _)| self.variables[s].nominal.unwrap_or(1.0))
    }

    pub fn variable(&self, name: &str) -> Option<(usize, &'static Variable)> {
        self.variables
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == name)
    }

    /// The GUID: a hash of the model's FMI 2.0 description written without it, so a changed
    /// interface gets a new one (FMI 3.0's token is made the same way from its own
    /// description: [`ModelInfo::instantiation_token`]).
    fn identity(&self) -> &Identity {
        self.identity.get_or_init(|| {
            let guid = guid_of(&fmi2::description::xml_with_guid(self, ""));
            let tag = fnv1a64(guid.as_bytes(), 0x1157_a9ce_0000_0001);
            Identity { guid, tag }
        })
    }

    /// FMI 3.0's `instantiationToken`: a hash, in the GUID's form, of the model's FMI 3.0
    /// description written without it. It differs from the GUID, so neither version's
    /// description or serialized state is taken by the other's binary.
    pub fn instantiation_token(&self) -> &str {
        self.token
            .get_or_init(|| guid_of(&fmi3::description::xml_with_token(self, "")))
    }

    pub fn guid(&self) -> &str {
        &self.identity().guid
    }

    /// A hash of the GUID: tells this model's pointers from any other's.
    pub fn tag(&self) -> u64 {
        self.identity().tag
    }
}

/// A GUID in the usual `{8-4-4-4-12}` form from two FNV-1a hashes of the text.
fn guid_of(text: &str) -> String {
    let h1 = fnv1a64(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a64(text.as_bytes(), 0x6c62_272e_07bb_0142);
    let hex = format!("{h1:016x}{h2:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

pub(crate) fn fnv1a64(bytes: &[u8], seed: u64) -> u64 {
    bytes.iter().fold(seed, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
