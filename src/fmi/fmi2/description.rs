//! The FMI 2.0 `modelDescription.xml` of a model, written from its [`ModelInfo`] (the
//! variables, units and metadata, version-neutral in [`crate::fmi`]).

use crate::fmi::log::Severity;
use crate::fmi::units::unit;
use crate::fmi::{structure, Causality, ModelInfo, Start, Variability, Variable};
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
        x.empty("ModelExchange", interface(info, me));
    }
    let cs = |a: Attributes| {
        a.with("canHandleVariableCommunicationStepSize", true)
            .with("canInterpolateInputs", false)
            .with("maxOutputDerivativeOrder", 0)
            .with("canRunAsynchronuously", false)
    };
    x.empty("CoSimulation", interface(info, cs));
    crate::fmi::units::write_definitions(info, &mut x);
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
/// flags (`own`), then the flags both interfaces share.
fn interface(info: &ModelInfo, own: impl FnOnce(Attributes) -> Attributes) -> Attributes {
    let head = Attributes::new()
        .with("modelIdentifier", info.identifier)
        .with("needsExecutionTool", false);
    own(head)
        .with("canBeInstantiatedOnlyOncePerProcess", false)
        .with("canNotUseMemoryManagementFunctions", true)
        .with("canGetAndSetFMUstate", true)
        .with("canSerializeFMUstate", true)
        .with(
            "providesDirectionalDerivative",
            info.provides_directional_derivative,
        )
}

/// Value references as FMI 2.0's list of indices (value reference + 1).
fn indices(references: &[usize]) -> String {
    let indices: Vec<String> = references.iter().map(|i| (i + 1).to_string()).collect();
    indices.join(" ")
}

fn write_structure(info: &ModelInfo, x: &mut XmlWriter) {
    x.start("ModelStructure", Attributes::new());
    x.start("Outputs", Attributes::new());
    for (vr, on) in structure::outputs(info) {
        unknown(x, vr, Some(indices(&on)));
    }
    x.end();
    if !info.continuous_states().is_empty() {
        // Without exact dependencies, no attribute: each derivative may depend on every
        // state and input.
        x.start("Derivatives", Attributes::new());
        for (vr, on) in structure::derivatives(info) {
            unknown(x, vr, on.as_deref().map(indices));
        }
        x.end();
    }
    x.start("InitialUnknowns", Attributes::new());
    for (vr, on) in structure::initial_unknowns(info) {
        unknown(x, vr, Some(indices(&on)));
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
