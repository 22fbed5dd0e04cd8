//! What the FMI 2.0 and FMI 3.0 `modelDescription.xml` writers (`fmi2::description`,
//! `fmi3::description`) write alike from a [`ModelInfo`]: the root element's attributes, the
//! unit definitions, log categories and default experiment, each variable's value
//! reference of its state, its `initial`, unit and start as text. Each writer arranges them
//! in its version's elements.

use super::log::Severity;
use super::units::unit;
use super::{Causality, ModelInfo, Start, Variability, Variable};
use crate::xml::{Attributes, XmlWriter};

/// The attributes of `<fmiModelDescription>`: the FMI version, the model, its `token`
/// (`(attribute, value)`: FMI 2.0's guid, FMI 3.0's instantiationToken), this tool.
pub fn root(info: &ModelInfo, fmi_version: &str, (name, token): (&str, &str)) -> Attributes {
    let version = env!("CARGO_PKG_VERSION");
    Attributes::new()
        .with("fmiVersion", fmi_version)
        .with("modelName", info.identifier)
        .with(name, token)
        .with("description", info.description)
        .with("version", version)
        .with("generationTool", format!("flightfmu {version}"))
        .with("variableNamingConvention", "flat")
}

/// The description of each log category (the categories are [`Severity`]'s); `prefix` names
/// the statuses (`fmi2`: fmi2Warning, ...).
fn category_description(severity: Severity, prefix: &str) -> String {
    match severity {
        Severity::Event => "Initialization, trim results, resets".to_string(),
        Severity::Warning => format!("Messages with status {prefix}Warning"),
        Severity::Discard => format!("Messages with status {prefix}Discard"),
        Severity::Error => {
            format!("Messages with status {prefix}Error: wrong calls, bad values, failed steps")
        }
        Severity::Fatal => format!("Messages with status {prefix}Fatal: internal errors"),
    }
}

/// The elements between the interfaces and the variables: `<UnitDefinitions>`,
/// `<LogCategories>` (statuses named with `prefix`) and `<DefaultExperiment>`.
pub fn write_metadata(info: &ModelInfo, x: &mut XmlWriter, prefix: &str) {
    super::units::write_definitions(info, x);
    x.start("LogCategories", Attributes::new());
    for severity in Severity::ALL {
        x.empty(
            "Category",
            Attributes::new()
                .with("name", severity.category())
                .with("description", category_description(severity, prefix)),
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
}

/// The rest of the description after the `<ModelVariables>` start (and what the version
/// writes first in it): each variable written by `variable` with its value reference and
/// that of the state whose derivative it is, the `<ModelStructure>` by `structure`, the end.
pub fn finish(
    mut x: XmlWriter,
    info: &ModelInfo,
    variable: impl Fn(&mut XmlWriter, usize, &Variable, Option<usize>),
    structure: impl FnOnce(&ModelInfo, &mut XmlWriter),
) -> String {
    for (vr, v, state) in variables(info) {
        variable(&mut x, vr, v, state);
    }
    x.end();
    structure(info, &mut x);
    x.end();
    x.finish()
}

/// Each variable with its value reference and that of the state whose derivative it is.
fn variables(info: &ModelInfo) -> impl Iterator<Item = (usize, &Variable, Option<usize>)> {
    info.variables.iter().enumerate().map(|(vr, v)| {
        let state = v.state_name().map(|x| {
            info.variable(x)
                .expect("a derivative names an existing variable")
                .0
        });
        (vr, v, state)
    })
}

/// `initial` where it is not the default (the same rules in FMI 2.0 and 3.0).
pub fn initial(v: &Variable) -> Option<&'static str> {
    match (v.causality, v.variability) {
        // The defaults: exact (parameters, constants) or none (inputs).
        (Causality::Parameter | Causality::Input, _) | (_, Variability::Constant) => None,
        (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => {
            Some("calculated")
        }
    }
}

/// A variable's unit and display unit, where it has one.
pub fn units(v: &Variable) -> (Option<&'static str>, Option<&'static str>) {
    let unit_name = (!v.unit.is_empty()).then_some(v.unit);
    let display_unit = (unit_name.and_then(unit))
        .and_then(|u| u.display)
        .map(|(name, _)| name);
    (unit_name, display_unit)
}

/// A start value as the attribute's text.
pub fn start_text(start: &Start) -> String {
    match start {
        Start::Real(r) => format!("{r}"),
        Start::Integer(i) => format!("{i}"),
        Start::Boolean(b) => format!("{b}"),
        Start::String(s) => s.to_string(),
    }
}
