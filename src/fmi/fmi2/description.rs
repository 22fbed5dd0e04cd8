//! The FMI 2.0 `modelDescription.xml` of a model, written from its [`ModelInfo`] (the
//! variables, units and metadata, version-neutral in [`crate::fmi`]).

use crate::fmi::log::Severity;
use crate::fmi::units::{unit, UNITS};
use crate::fmi::{Causality, ModelInfo, Start, Variability, Variable};
use crate::xml::{Attributes, XmlWriter};

/// The description of the model of `info`, with its GUID.
pub fn model_description(info: &ModelInfo) -> String {
    xml_with_guid(info, info.guid())
}

/// The description of each log category (the categories are [`Severity`]'s).
fn category_description(severity: Severity) -> &'static str {
    match severity {
        Severity::Event => "Initialization, trim results, resets",
        Severity::Warning => "Messages with status fmi2Warning",
        Severity::Discard => "Messages with status fmi2Discard",
        Severity::Error => "Messages with status fmi2Error: wrong calls, bad values, failed steps",
        Severity::Fatal => "Messages with status fmi2Fatal: internal errors",
    }
}

pub(crate) fn xml_with_guid(info: &ModelInfo, guid: &str) -> String {
    let mut x = XmlWriter::new();
    let version = env!("CARGO_PKG_VERSION");
    x.start(
        "fmiModelDescription",
        Attributes::new()
            .with("fmiVersion", "2.0")
            .with("modelName", info.identifier)
            .with("guid", guid)
            .with("description", info.description)
            .with("version", version)
            .with("generationTool", format!("flightfmu {version}"))
            .with("variableNamingConvention", "flat")
            .with("numberOfEventIndicators", 0),
    );
    if info.model_exchange {
        let me = |a: Attributes| a.with("completedIntegratorStepNotNeeded", true);
        x.empty(
            "ModelExchange",
            interface(info, info.provides_directional_derivative, me),
        );
    }
    let cs = |a: Attributes| {
        a.with("canHandleVariableCommunicationStepSize", true)
            .with("canInterpolateInputs", false)
            .with("maxOutputDerivativeOrder", 0)
            .with("canRunAsynchronuously", false)
    };
    let derivatives =
        info.provides_directional_derivative && info.directional_derivative_in_co_simulation;
    x.empty("CoSimulation", interface(info, derivatives, cs));
    write_units(info, &mut x);
    x.start("LogCategories", Attributes::new());
    for severity in Severity::ALL {
        x.empty(
            "Category",
            Attributes::new()
                .with("name", severity.category())
                .with("description", category_description(severity)),
        );
    }
    x.end();
    x.empty(
        "DefaultExperiment",
        Attributes::new()
            .with("startTime", info.start_time)
            .with("stopTime", info.stop_time)
            .with("stepSize", info.step_size),
    );
    x.start("ModelVariables", Attributes::new());
    for (i, v) in info.variables.iter().enumerate() {
        let state = v.state_name().map(|x| {
            info.variable(x)
                .expect("a derivative names an existing variable")
                .0
        });
        write_variable(&mut x, i, v, state);
    }
    x.end();
    write_structure(info, &mut x);
    x.end();
    x.finish()
}

/// The attributes of an interface element: the identifier, the interface's own capability
/// flags (`own`), then the flags both interfaces share, and whether it declares the
/// directional derivatives (`derivatives`).
fn interface(
    info: &ModelInfo,
    derivatives: bool,
    own: impl FnOnce(Attributes) -> Attributes,
) -> Attributes {
    let head = Attributes::new()
        .with("modelIdentifier", info.identifier)
        .with("needsExecutionTool", false);
    own(head)
        .with("canBeInstantiatedOnlyOncePerProcess", false)
        .with("canNotUseMemoryManagementFunctions", true)
        .with("canGetAndSetFMUstate", true)
        .with("canSerializeFMUstate", true)
        .with("providesDirectionalDerivative", derivatives)
}

fn write_units(info: &ModelInfo, x: &mut XmlWriter) {
    x.start("UnitDefinitions", Attributes::new());
    for u in UNITS
        .iter()
        .filter(|u| info.variables.iter().any(|v| v.unit == u.name))
    {
        x.start("Unit", Attributes::new().with("name", u.name));
        let exponents = u
            .base
            .iter()
            .fold(Attributes::new(), |a, (b, e)| a.with(b, e));
        x.empty(
            "BaseUnit",
            exponents.with_some("factor", (u.factor != 1.0).then_some(u.factor)),
        );
        if let Some((name, factor)) = u.display {
            x.empty(
                "DisplayUnit",
                Attributes::new().with("name", name).with("factor", factor),
            );
        }
        x.end();
    }
    x.end();
}

/// The indices (value reference + 1) of the variables `names`, as a dependencies list.
fn indices(info: &ModelInfo, names: &[&str]) -> String {
    let index = |name: &&str| {
        let (vr, _) = info
            .variable(name)
            .expect("a dependency names an existing variable");
        (vr + 1).to_string()
    };
    names.iter().map(index).collect::<Vec<_>>().join(" ")
}

/// The dependencies of an output (sorted indices, as the standard asks): the inputs it
/// declares and, in a Model Exchange FMU, for a continuous output the continuous states
/// (every one: exact where it matters, the inputs that can close an algebraic loop).
fn output_dependencies(info: &ModelInfo, v: &Variable) -> String {
    if !info.model_exchange {
        return indices(info, v.depends_on);
    }
    let mut indices: Vec<usize> = (v.depends_on.iter())
        .map(|name| {
            info.variable(name)
                .expect("a dependency names an existing variable")
                .0
        })
        .collect();
    if v.variability == Variability::Continuous {
        indices.extend(info.continuous_states().iter().map(|&(s, _)| s));
    }
    indices.sort_unstable();
    indices.dedup();
    let indices: Vec<String> = indices.iter().map(|i| (i + 1).to_string()).collect();
    indices.join(" ")
}

fn write_structure(info: &ModelInfo, x: &mut XmlWriter) {
    let exact = info.dependencies.map(|f| f()).unwrap_or_default();
    let exact_dependencies = |vr: usize| {
        (exact.iter().find(|(unknown, _)| *unknown == vr)).map(|(_, on)| {
            let indices: Vec<String> = on.iter().map(|k| (k + 1).to_string()).collect();
            indices.join(" ")
        })
    };
    x.start("ModelStructure", Attributes::new());
    x.start("Outputs", Attributes::new());
    for (i, v) in info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
    {
        let dependencies = exact_dependencies(i).unwrap_or_else(|| output_dependencies(info, v));
        unknown(x, i, Some(dependencies));
    }
    x.end();
    if !info.continuous_states().is_empty() {
        // Without exact dependencies, no attribute: each derivative may depend on every
        // state and input.
        x.start("Derivatives", Attributes::new());
        for &(_, d) in info.continuous_states() {
            unknown(x, d, exact_dependencies(d));
        }
        x.end();
    }
    x.start("InitialUnknowns", Attributes::new());
    // Outputs and calculated parameters are computed at initialization from the knowns
    // of initialization mode (FMI 2.0 section 2.2.8): the inputs and the variables with
    // initial="exact", here every parameter; so are the continuous states and their
    // derivatives (Model Exchange). Each depends on all of them unless it says which
    // (`initially_depends_on`).
    let knowns: Vec<String> = (info.variables.iter().enumerate())
        .filter(|(_, v)| matches!(v.causality, Causality::Input | Causality::Parameter))
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let all_knowns = knowns.join(" ");
    let computed = |(i, v): &(usize, &Variable)| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) || info.is_state(*i)
            || info.is_derivative(*i)
    };
    for (i, v) in info.variables.iter().enumerate().filter(computed) {
        let dependencies = match v.initially_depends_on {
            None => all_knowns.clone(),
            Some(names) => indices(info, names),
        };
        unknown(x, i, Some(dependencies));
    }
    x.end();
    x.end();
}

/// One `<Unknown>` of the ModelStructure: the variable at `vr` and, if given, the indices it
/// depends on.
fn unknown(x: &mut XmlWriter, vr: usize, dependencies: Option<String>) {
    x.empty(
        "Unknown",
        Attributes::new()
            .with("index", vr + 1)
            .with_some("dependencies", dependencies),
    );
}

/// Writes one ScalarVariable; `state` is the value reference of the state whose derivative
/// it is.
fn write_variable(x: &mut XmlWriter, vr: usize, v: &Variable, state: Option<usize>) {
    x.start(
        "ScalarVariable",
        Attributes::new()
            .with("name", v.name)
            .with("valueReference", vr)
            .with("description", v.description)
            .with("causality", v.causality.name())
            .with("variability", v.variability.name())
            .with_some("initial", initial(v)),
    );
    let unit_name = (!v.unit.is_empty()).then_some(v.unit);
    let start = v.has_start().then(|| match v.start_value() {
        Start::Real(r) => format!("{r}"),
        Start::Integer(i) => format!("{i}"),
        Start::Boolean(b) => format!("{b}"),
        Start::String(s) => s.to_string(),
    });
    let display_unit = unit_name
        .and_then(unit)
        .and_then(|u| u.display)
        .map(|(name, _)| name);
    x.empty(
        v.start.type_name(),
        Attributes::new()
            .with_some("unit", unit_name)
            .with_some("displayUnit", display_unit)
            .with_some("min", v.min.is_finite().then_some(v.min))
            .with_some("max", v.max.is_finite().then_some(v.max))
            .with_some("nominal", v.nominal)
            .with_some("start", start)
            .with_some("derivative", state.map(|s| s + 1)),
    );
    x.end();
}

/// FMI 2.0's `initial` where it is not the default.
fn initial(v: &Variable) -> Option<&'static str> {
    match (v.causality, v.variability) {
        // The defaults: exact (parameters, constants) or none (inputs).
        (Causality::Parameter | Causality::Input, _) | (_, Variability::Constant) => None,
        (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => {
            Some("calculated")
        }
    }
}
