//! The FMI 2.0 `modelDescription.xml` of a model, written from its [`ModelInfo`] (the
//! variables, units and metadata, version-neutral in [`crate::fmi`]).

use crate::fmi::describe::{self, initial, start_text};
use crate::fmi::{structure, ModelInfo, Variable};
use crate::xml::{Attributes, XmlWriter};

/// The description of the model of `info`, with its GUID.
pub fn model_description(info: &ModelInfo) -> String {
    xml_with_guid(info, info.guid())
}

pub(crate) fn xml_with_guid(info: &ModelInfo, guid: &str) -> String {
    let mut x = XmlWriter::new();
    let root = describe::root(info, "2.0", ("guid", guid));
    x.start(
        "fmiModelDescription",
        root.with("numberOfEventIndicators", 0),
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
    describe::write_metadata(info, &mut x, "fmi2");
    x.start("ModelVariables", Attributes::new());
    describe::finish(x, info, write_variable, write_structure)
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
    let (unit_name, display_unit) = describe::units(v);
    let start = v.has_start().then(|| start_text(&v.start_value()));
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
