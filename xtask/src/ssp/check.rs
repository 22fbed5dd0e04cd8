//! A system checked against the FMUs' own variable lists (the data their
//! `modelDescription.xml` is written from), before anything is written.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use flightfmu::fmi::{Causality, ModelInfo, Start, Variable};

use super::system::{model_info, Endpoint, System, Value};
use crate::package::FMUS;

/// A checked system: each component with its model, and the bindings with the values typed
/// as their variables.
pub(super) struct Checked<'a> {
    pub system: &'a System,
    pub models: Vec<&'static ModelInfo>,
    pub bindings: Vec<(usize, &'static Variable, Value)>,
}

/// "an output", "a parameter", ... for messages.
fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
        Causality::Local => "a local variable",
    }
}

/// "a Real", "an Integer", ...
fn type_text(type_name: &str) -> String {
    let article = if type_name.starts_with(['A', 'E', 'I', 'O', 'U']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {type_name}")
}

fn is_name(s: &str) -> bool {
    !s.is_empty()
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !s.starts_with(|c: char| c.is_ascii_digit())
}

fn is_file_name(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with('.')
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "._-".contains(c))
}

/// Checks `system` against the FMUs' variable lists; the error lists every problem found.
pub(super) fn check(system: &System) -> Result<Checked<'_>, String> {
    let mut problems = Vec::new();
    if !is_name(&system.name) {
        problems.push(format!(
            "the system name \"{}\" must be letters, digits and _ (it names the file)",
            system.name
        ));
    }
    if !(system.start_time.is_finite()
        && system.stop_time > system.start_time
        && system.step_size > 0.0
        && system.step_size.is_finite())
    {
        problems.push(format!(
            "the experiment start {} stop {} step {} must have start < stop and a step > 0",
            system.start_time, system.stop_time, system.step_size
        ));
    }
    let mut index = HashMap::new();
    let mut models = Vec::new();
    for (i, c) in system.components.iter().enumerate() {
        if !is_name(&c.name) {
            problems.push(format!(
                "component name \"{}\": use letters, digits and _ (a dot separates component and variable)",
                c.name
            ));
        }
        if index.insert(c.name.as_str(), i).is_some() {
            problems.push(format!("two components are named {}", c.name));
        }
        let info = model_info(&c.fmu);
        if info.is_none() {
            let known: Vec<&str> = FMUS.iter().map(|f| f.info.identifier).collect();
            problems.push(format!(
                "component {}: no FMU {} (the FMUs are {})",
                c.name,
                c.fmu,
                known.join(", ")
            ));
        }
        models.push(info);
    }
    let lookup = |e: &Endpoint| -> Result<(usize, &'static Variable), String> {
        let &i = index
            .get(e.component.as_str())
            .ok_or_else(|| format!("{e}: there is no component {}", e.component))?;
        let info = models[i].ok_or_else(|| format!("{e}: component {} has no FMU", e.component))?;
        let (_, v) = info.variable(&e.variable).ok_or_else(|| {
            format!(
                "{e}: {} ({}) has no variable {}",
                e.component, info.identifier, e.variable
            )
        })?;
        Ok((i, v))
    };

    let mut driven = BTreeMap::new();
    for c in &system.connections {
        let (from, to) = match (lookup(&c.from), lookup(&c.to)) {
            (Ok(a), Ok(b)) => (a.1, b.1),
            (a, b) => {
                problems.extend(a.err());
                problems.extend(b.err());
                continue;
            }
        };
        let what = format!("connection {} -> {}", c.from, c.to);
        if !matches!(
            from.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            problems.push(format!(
                "{what}: {} is {}, not an output",
                c.from,
                causality_text(from.causality)
            ));
        }
        if to.causality != Causality::Input {
            problems.push(format!(
                "{what}: {} is {}, not an input",
                c.to,
                causality_text(to.causality)
            ));
        }
        if from.start.type_name() != to.start.type_name() {
            problems.push(format!(
                "{what}: {} cannot drive {}",
                type_text(from.start.type_name()),
                type_text(to.start.type_name())
            ));
        }
        if from.unit != to.unit {
            problems.push(format!(
                "{what}: unit \"{}\" into unit \"{}\" (no conversion is made)",
                from.unit, to.unit
            ));
        }
        if let Some(other) = driven.insert(c.to.clone(), c.from.clone()) {
            problems.push(format!("{} is driven by both {other} and {}", c.to, c.from));
        }
    }

    let mut bindings = Vec::new();
    let mut bound = BTreeSet::new();
    for b in &system.bindings {
        let (i, v) = match lookup(&b.target) {
            Ok(found) => found,
            Err(e) => {
                problems.push(format!("parameter {e}"));
                continue;
            }
        };
        let what = format!("parameter {} = {:?}", b.target, b.value);
        if !bound.insert(b.target.clone()) {
            problems.push(format!("{what}: {} is bound twice", b.target));
        }
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            problems.push(format!(
                "{what}: {} is {}; only parameters and inputs' start values can be bound",
                b.target,
                causality_text(v.causality)
            ));
        }
        let value = match (&b.value, v.start) {
            (Value::Integer(n), Start::Real(_)) => Value::Real(*n as f64),
            (value, _) => value.clone(),
        };
        if value.type_name() != v.start.type_name() {
            problems.push(format!(
                "{what}: {} is {}, not {}",
                b.target,
                type_text(v.start.type_name()),
                type_text(value.type_name())
            ));
        }
        if let Value::String(_) = value {
            problems.push(format!(
                "{what}: a String value, which not every SSP tool sets (OMSimulator 2.1.3 drops ssv:String values): give the text as a file of the component's FMU (System::resource)"
            ));
        }
        let number = match value {
            Value::Real(r) => Some(r),
            Value::Integer(n) => Some(n as f64),
            _ => None,
        };
        if let Some(x) = number {
            if !x.is_finite() || x < v.min || x > v.max {
                problems.push(format!(
                    "{what}: outside the valid range {}",
                    v.range_text()
                ));
            }
        }
        bindings.push((i, v, value));
    }
    let mut files = BTreeSet::new();
    for f in &system.files {
        let what = format!("file {} of {}", f.name, f.component);
        if !index.contains_key(f.component.as_str()) {
            problems.push(format!("{what}: there is no component {}", f.component));
        }
        if !is_file_name(&f.name) {
            problems.push(format!(
                "{what}: a file of resources/ is named by letters, digits, '.', '_' and '-', not starting with '.'"
            ));
        }
        if !files.insert((&f.component, &f.name)) {
            problems.push(format!("{what} is given twice"));
        }
    }
    if problems.is_empty() {
        Ok(Checked {
            system,
            models: models.into_iter().flatten().collect(),
            bindings,
        })
    } else {
        Err(format!(
            "system {}:\n  {}",
            system.name,
            problems.join("\n  ")
        ))
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wrong_system_is_refused_with_every_problem_named() {
        let s = System::new("Bad", "")
            .component("F16", "F16")
            .component("S", "Sensors")
            .component("X", "NoSuchFmu")
            .connect("F16.vtt", "S.vt_true")
            .connect("F16.vt", "S.vt")
            .connect("F16.alpha", "S.vt_true")
            .connect("F16.trim_mode", "S.alpha_true")
            .set("F16.xcg", 2.0)
            .set("F16.trim_mode", 1.5)
            .set("F16.vt", 3.0)
            .set("S.seed", 3)
            .set("S.seed", 4)
            .component("G", "FixedWingGuidance")
            .set("G.path", "line 100")
            .resource("Nobody", "scenario.path", "")
            .resource("G", "../scenario.path", "")
            .resource("G", "scenario.path", "")
            .resource("G", "scenario.path", "");
        let e = check(&s).err().expect("refused");
        for expected in [
            "no FMU NoSuchFmu",
            "F16 (F16) has no variable vtt",
            "S.vt is an output, not an input",
            "unit \"rad\" into unit \"m/s\"",
            "F16.trim_mode is a parameter, not an output",
            "an Integer cannot drive a Real",
            "F16.xcg = Real(2.0): outside the valid range [0.1, 0.6]",
            "F16.trim_mode is an Integer, not a Real",
            "only parameters and inputs' start values can be bound",
            "S.seed is bound twice",
            "G.path = String(\"line 100\"): a String value, which not every SSP tool sets",
            "file scenario.path of Nobody: there is no component Nobody",
            "file ../scenario.path of G: a file of resources/ is named by",
            "file scenario.path of G is given twice",
        ] {
            assert!(e.contains(expected), "missing \"{expected}\" in\n{e}");
        }
    }

    #[test]
    fn an_integer_is_accepted_for_a_real_parameter() {
        let s = System::new("Ok", "")
            .component("F16", "F16")
            .set("F16.h_0", 1000);
        let c = check(&s).unwrap();
        assert_eq!(c.bindings[0].2, Value::Real(1000.0));
        assert!(c.ssd().contains(r#"<ssv:Real value="1000.0"/>"#));
    }
}
