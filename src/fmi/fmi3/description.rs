//! The FMI 3.0 `modelDescription.xml` of a model, written from the same [`ModelInfo`] as the
//! FMI 2.0 one: the same variables under the same value references, names, units, ranges,
//! starts and descriptions, typed (`Float64`, `Int32`, `Boolean`, `String`), with `time`, the
//! one independent variable, after them ([`super::time_reference`]), and the
//! `<ModelStructure>` by value reference.

use crate::fmi::describe::{self, initial, start_text};
use crate::fmi::{structure, ModelInfo, Start, Variable};
use crate::xml::{Attributes, XmlWriter};

/// The FMI 3.0 description of the model of `info`, with its instantiation token.
pub fn model_description(info: &ModelInfo) -> String {
    xml_with_token(info, info.instantiation_token())
}

/// The description with `token` as its `instantiationToken` (the token is a hash of this
/// text written with an empty one: [`ModelInfo::instantiation_token`]).
pub(crate) fn xml_with_token(info: &ModelInfo, token: &str) -> String {
    let mut x = XmlWriter::new();
    let root = describe::root(info, "3.0", ("instantiationToken", token));
    x.start("fmiModelDescription", root);
    if info.model_exchange {
        let me = |a: Attributes| {
            a.with("needsCompletedIntegratorStep", false)
                .with("providesEvaluateDiscreteStates", false)
        };
        x.empty("ModelExchange", interface(info, me));
    }
    let cs = |a: Attributes| {
        a.with("canHandleVariableCommunicationStepSize", true)
            .with("maxOutputDerivativeOrder", 0)
            .with("providesIntermediateUpdate", false)
            .with("mightReturnEarlyFromDoStep", false)
            .with("canReturnEarlyAfterIntermediateUpdate", false)
            .with("hasEventMode", false)
            .with("providesEvaluateDiscreteStates", false)
    };
    x.empty("CoSimulation", interface(info, cs));
    describe::write_metadata(info, &mut x, "fmi3");
    x.start("ModelVariables", Attributes::new());
    x.empty(
        "Float64",
        Attributes::new()
            .with("name", "time")
            .with("valueReference", info.variables.len())
            .with("description", "Simulation time")
            .with("causality", "independent")
            .with("variability", "continuous"),
    );
    describe::finish(x, info, write_variable, write_structure)
}

/// The attributes of an interface element: the identifier, the interface's own capability
/// flags (`own`), then the flags every interface shares.
fn interface(info: &ModelInfo, own: impl FnOnce(Attributes) -> Attributes) -> Attributes {
    let exact = info.provides_directional_derivative;
    let head = Attributes::new()
        .with("modelIdentifier", info.identifier)
        .with("needsExecutionTool", false)
        .with("canBeInstantiatedOnlyOncePerProcess", false)
        .with("canGetAndSetFMUState", true)
        .with("canSerializeFMUState", true)
        .with("providesDirectionalDerivatives", exact)
        .with("providesAdjointDerivatives", exact)
        .with("providesPerElementDependencies", false);
    own(head)
}

fn references(on: &[usize]) -> String {
    let refs: Vec<String> = on.iter().map(usize::to_string).collect();
    refs.join(" ")
}

fn write_structure(info: &ModelInfo, x: &mut XmlWriter) {
    let unknown = |x: &mut XmlWriter, element, vr: usize, on: Option<&[usize]>| {
        x.empty(
            element,
            Attributes::new()
                .with("valueReference", vr)
                .with_some("dependencies", on.map(references)),
        );
    };
    x.start("ModelStructure", Attributes::new());
    for (vr, on) in structure::outputs(info) {
        unknown(x, "Output", vr, Some(&on));
    }
    for (vr, on) in structure::derivatives(info) {
        unknown(x, "ContinuousStateDerivative", vr, on.as_deref());
    }
    for (vr, on) in structure::initial_unknowns(info) {
        unknown(x, "InitialUnknown", vr, Some(&on));
    }
    x.end();
}

/// FMI 3.0's element of a variable's type.
fn element(start: &Start) -> &'static str {
    match start {
        Start::Real(_) => "Float64",
        Start::Integer(_) => "Int32",
        Start::Boolean(_) => "Boolean",
        Start::String(_) => "String",
    }
}

/// One variable; `state` is the value reference of the state whose derivative it is.
fn write_variable(x: &mut XmlWriter, vr: usize, v: &Variable, state: Option<usize>) {
    let start = v.has_start().then(|| v.start_value());
    let mut a = Attributes::new()
        .with("name", v.name)
        .with("valueReference", vr)
        .with("description", v.description)
        .with("causality", v.causality.name())
        .with("variability", v.variability.name())
        .with_some("initial", initial(v));
    let (unit_name, display_unit) = describe::units(v);
    if matches!(v.start, Start::Real(_)) {
        a = a
            .with_some("unit", unit_name)
            .with_some("displayUnit", display_unit);
    }
    if matches!(v.start, Start::Real(_) | Start::Integer(_)) {
        a = a
            .with_some("min", v.min.is_finite().then_some(v.min))
            .with_some("max", v.max.is_finite().then_some(v.max));
    }
    if matches!(v.start, Start::Real(_)) {
        a = a.with_some("nominal", v.nominal);
    }
    match start {
        Some(Start::String(s)) => {
            x.start("String", a);
            x.empty("Start", Attributes::new().with("value", s));
            x.end();
        }
        start => {
            let start = start.map(|s| start_text(&s));
            let a = a.with_some("start", start).with_some("derivative", state);
            x.empty(element(&v.start), a);
        }
    }
}
