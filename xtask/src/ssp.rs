//! `dist/<System>.ssp`: the systems of FMUs as SSP 1.0 archives (System Structure and
//! Parameterization), so that any SSP tool runs them.
//!
//! Each system is described once, below, as Rust data: its components (an instance name and
//! the identifier of one of our FMUs), its connections (an output to an input) and its
//! parameter bindings (a value for a parameter or an input's start value). At `cargo xtask
//! dist` every system is checked against the FMUs' own variable lists (the same data their
//! `modelDescription.xml` is written from) and written as
//! ```text
//! <System>.ssp
//!   SystemStructure.ssd     components with their connectors, connections, inline
//!                           ssv:ParameterSets, units, default experiment
//!   resources/<Id>.fmu      a copy of dist/<Id>.fmu for every FMU the system uses
//! ```
//! The SSD validates against the SSP 1.0 schema (`python/tests/schema/ssp1.0`) and carries
//! what libcosim's SSP loader needs: connectors with their types on every component, the
//! `ssd`/`ssc`/`ssv`/`osp` prefixes it matches literally, one parameter set per component, and
//! the step size as its `com.opensimulationplatform` annotation of the default experiment.
//!
//! Adding a system: write a function returning a [`System`] built like `f16_open_loop` and
//! list it in [`systems`].

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use flightfmu::fmi::description::{unit, Unit};
use flightfmu::fmi::{Causality, ModelInfo, Start, Variable};
use flightfmu::models::sensors::fmu::Channel;

use crate::package::FMUS;

/// Every system `cargo xtask dist` writes.
pub fn systems() -> Vec<System> {
    vec![f16_open_loop(), f16_paper_path(), ducted_fan_paper_attitude(), ducted_fan_mission()]
}

/// The ducted fan's closed loop: plant → sensors → VTOL guidance → attitude controller →
/// plant (the paper's Fig. 8).
fn ducted_fan_loop(name: &str, description: &str) -> System {
    System::new(name, description)
        .component("Wind", "Wind")
        .component("DuctedFan", "DuctedFan")
        .component("Sensors", "Sensors")
        .component("Guidance", "VtolGuidance")
        .component("Attitude", "VtolAttitude")
        .connect_same_names("Wind", "DuctedFan", &["wind_n", "wind_e", "wind_d"])
        .sensors("DuctedFan", "Sensors")
        .connect_same_names("Sensors", "Guidance", &["pos_n", "pos_e", "h", "vel_n", "vel_e", "vel_d", "psi"])
        .connect_same_names("Sensors", "Attitude", &["phi", "theta", "psi", "p", "q", "r", "h", "vel_d", "vt", "alpha", "beta"])
        .connect_same_names("Guidance", "Attitude", &["phi_cmd", "theta_cmd", "psi_cmd", "h_cmd", "climb_rate_cmd", "landed"])
        .connect_same_names("DuctedFan", "Attitude", &["trim_rotor_speed", "rotor_speed"])
        .connect_same_names("Attitude", "DuctedFan", &["vane1_cmd", "vane2_cmd", "vane3_cmd", "vane4_cmd", "rotor_speed_cmd"])
}

/// The paper's VTOL attitude scenario (its Figs. 9-10): hovering at 0 m, pitch 5° from 0 to
/// 5 s, roll 5° from 5 to 9 s, heading north; the ground well below (it is not in the test).
fn ducted_fan_paper_attitude() -> System {
    ducted_fan_loop(
        "DuctedFanPaperAttitude",
        "The paper's ducted-fan attitude scenario: hover at 0 m, pitch command 5 deg from 0 to 5 s, roll command 5 deg from 5 to 9 s, altitude 0 m, heading north, 15 s",
    )
    .experiment(0.0, 15.0, 0.01)
    .set("DuctedFan.trim_mode", 1)
    .set("DuctedFan.h_0", 0.0)
    .set("DuctedFan.ground_height", -10.0)
    .set("Guidance.mission", flightfmu::models::vtol::mission::PAPER_SCENARIO)
}

/// A waypoint mission: take off from the ground to 10 m, a 20 m square at 3 m/s hovering 5 s
/// at each corner, back home and land, in a 3 m/s wind from the north, with sensor noise.
fn ducted_fan_mission() -> System {
    ducted_fan_loop(
        "DuctedFanMission",
        "A ducted-fan mission: take off to 10 m, four waypoints at 3 m/s with 5 s hovers, return and land; 3 m/s wind from the north; sensor noise",
    )
    .experiment(0.0, 100.0, 0.01)
    .set("Guidance.mission", VTOL_MISSION)
    .set("Wind.mean_speed", 3.0)
    .set("Wind.mean_from", 0.0)
    .set("Sensors.seed", 8)
    .sensor_dynamics("Sensors", VTOL_SENSORS)
}

/// The mission of `DuctedFanMission`.
const VTOL_MISSION: &str = include_str!("../../paths/square.mission");

/// Sensor dynamics of the ducted fan's loop (channel, lag s, noise standard deviation): ours,
/// of the order of a small UAV's IMU (10 ms) with a filtered RTK-GPS/INS solution (50 ms).
const VTOL_SENSORS: &[(&str, f64, f64)] = &[
    ("phi", 0.01, 0.002),
    ("theta", 0.01, 0.002),
    ("psi", 0.01, 0.002),
    ("p", 0.01, 0.005),
    ("q", 0.01, 0.005),
    ("r", 0.01, 0.005),
    ("pos_n", 0.05, 0.02),
    ("pos_e", 0.05, 0.02),
    ("h", 0.05, 0.02),
    ("vel_n", 0.05, 0.02),
    ("vel_e", 0.05, 0.02),
    ("vel_d", 0.05, 0.02),
];

/// Sensor dynamics of the F-16's loop: (channel, first-order lag s, white-noise standard
/// deviation). The paper names sensor dynamics but gives no numbers; these are ours: a 20 ms
/// lag on the attitude and rate gyros and the air data, and noise of the order of a small
/// UAV-grade INS/GPS.
const F16_SENSORS: &[(&str, f64, f64)] = &[
    ("vt", 0.02, 0.2),
    ("alpha", 0.02, 0.002),
    ("beta", 0.02, 0.002),
    ("phi", 0.02, 0.002),
    ("theta", 0.02, 0.002),
    ("psi", 0.02, 0.002),
    ("p", 0.02, 0.002),
    ("q", 0.02, 0.002),
    ("r", 0.02, 0.002),
    ("nz", 0.02, 0.01),
    ("pos_n", 0.0, 0.5),
    ("pos_e", 0.0, 0.5),
    ("h", 0.0, 0.5),
    ("vel_n", 0.0, 0.1),
    ("vel_e", 0.0, 0.1),
    ("vel_d", 0.0, 0.1),
];

/// What a fixed-wing guidance reads from the sensors.
const GUIDANCE_INPUTS: &[&str] = &["pos_n", "pos_e", "h", "vel_n", "vel_e", "vel_d", "vt", "alpha", "beta", "phi", "theta", "psi"];

/// The paper's F-16 flight (its Figs. 3-4, CONTROL.md): the five-segment path at 156 m/s from
/// sea level heading north, trimmed on the first segment, a 30 m/s wind from the north from
/// 20 s on; wind → plant → sensors → guidance → autopilot → plant.
fn f16_paper_path() -> System {
    System::new(
        "F16PaperPath",
        "The paper's F-16 path-following flight: 122 m level, a quarter upward circle of 518 m, 244 m vertical, a quarter circle ending level heading east, level east; 156 m/s; a 30 m/s wind from the north steps in at 20 s",
    )
    .experiment(0.0, 60.0, 0.01)
    .component("Wind", "Wind")
    .component("F16", "F16")
    .component("Sensors", "Sensors")
    .component("Guidance", "FixedWingGuidance")
    .component("Autopilot", "FixedWingAutopilot")
    .connect_same_names("Wind", "F16", &["wind_n", "wind_e", "wind_d"])
    .sensors("F16", "Sensors")
    .connect_same_names("Sensors", "Guidance", GUIDANCE_INPUTS)
    .connect_same_names("Guidance", "Autopilot", &["nz_cmd", "bank_error", "vt_cmd"])
    .connect_same_names("Sensors", "Autopilot", &["nz", "vt", "beta", "p", "q", "r"])
    .connect_same_names("F16", "Autopilot", &["trim_throttle", "trim_elevator"])
    .connect_same_names("Autopilot", "F16", &["throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd"])
    .set("Sensors.seed", 2024)
    .sensor_dynamics("Sensors", F16_SENSORS)
    .set("F16.vt_0", 156.0)
    .set("F16.h_0", 0.0)
    .set("F16.psi_0", 0.0)
    .set("F16.trim_mode", 1)
    .set("Wind.step_time", 20.0)
    .set("Wind.step_speed", 30.0)
    .set("Wind.step_from", 0.0)
}

/// The F-16 flying its trim open loop (its trim outputs wired to its own command inputs)
/// through the paper's wind step (30 m/s from the north at 20 s), measured by the sensors:
/// the test bed of the SSP and the runner before any controller exists. At xcg 0.30 the bare
/// airframe is stable, so the wind step excites a phugoid that stays flyable.
fn f16_open_loop() -> System {
    System::new(
        "F16OpenLoop",
        "The F-16 at its trim, open loop, through a 30 m/s wind step from the north at 20 s; its state measured by the sensors",
    )
    .experiment(0.0, 60.0, 0.01)
    .component("Wind", "Wind")
    .component("F16", "F16")
    .component("Sensors", "Sensors")
    .connect_same_names("Wind", "F16", &["wind_n", "wind_e", "wind_d"])
    .connect("F16.trim_throttle", "F16.throttle_cmd")
    .connect("F16.trim_elevator", "F16.elevator_cmd")
    .connect("F16.trim_aileron", "F16.aileron_cmd")
    .connect("F16.trim_rudder", "F16.rudder_cmd")
    .sensors("F16", "Sensors")
    .set("F16.xcg", 0.30)
    .set("F16.h_0", 1000.0)
    .set("Wind.step_time", 20.0)
    .set("Wind.step_speed", 30.0)
    .set("Wind.step_from", 0.0)
    .set("Sensors.seed", 1)
    .set("Sensors.psi_lag", 0.05)
    .set("Sensors.vt_noise", 0.2)
}

/// A value of a parameter binding.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Integer(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Boolean(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::String(v.to_string())
    }
}

impl Value {
    fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }
}

/// A variable of a component: `component.variable`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Endpoint {
    pub component: String,
    pub variable: String,
}

impl Endpoint {
    /// `"F16.vt"` → (F16, vt); the component name ends at the first dot.
    fn parse(path: &str) -> Endpoint {
        let (component, variable) = path.split_once('.').unwrap_or(("", path));
        Endpoint {
            component: component.to_string(),
            variable: variable.to_string(),
        }
    }
}

impl std::fmt::Display for Endpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

#[derive(Clone, Debug)]
pub struct Component {
    pub name: String,
    /// The model identifier of one of [`FMUS`].
    pub fmu: String,
}

#[derive(Clone, Debug)]
pub struct Connection {
    pub from: Endpoint,
    pub to: Endpoint,
}

#[derive(Clone, Debug)]
pub struct Binding {
    pub target: Endpoint,
    pub value: Value,
}

/// A system of FMUs: what an SSD describes.
#[derive(Clone, Debug)]
pub struct System {
    pub name: String,
    pub description: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub bindings: Vec<Binding>,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

impl System {
    pub fn new(name: &str, description: &str) -> Self {
        System {
            name: name.into(),
            description: description.into(),
            components: Vec::new(),
            connections: Vec::new(),
            bindings: Vec::new(),
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 0.01,
        }
    }

    /// The default experiment: start and stop time, communication step size (s).
    pub fn experiment(mut self, start: f64, stop: f64, step: f64) -> Self {
        self.start_time = start;
        self.stop_time = stop;
        self.step_size = step;
        self
    }

    /// An instance `name` of the FMU with model identifier `fmu`.
    pub fn component(mut self, name: &str, fmu: &str) -> Self {
        self.components.push(Component {
            name: name.into(),
            fmu: fmu.into(),
        });
        self
    }

    /// `"A.out"` → `"B.in"`.
    pub fn connect(mut self, from: &str, to: &str) -> Self {
        self.connections.push(Connection {
            from: Endpoint::parse(from),
            to: Endpoint::parse(to),
        });
        self
    }

    /// `from.v` → `to.v` for each `v` of `names`.
    pub fn connect_same_names(self, from: &str, to: &str, names: &[&str]) -> Self {
        names.iter().fold(self, |s, v| {
            s.connect(&format!("{from}.{v}"), &format!("{to}.{v}"))
        })
    }

    /// Every channel of a Sensors instance from the plant's output of the same name:
    /// `plant.x` → `sensors.x_true`.
    /// Channels the plant has no output for (the ducted fan has no `nz`) stay unconnected.
    pub fn sensors(self, plant: &str, sensors: &str) -> Self {
        let info = self.components.iter().find(|c| c.name == plant).and_then(|c| model_info(&c.fmu));
        Channel::ALL.iter().fold(self, |s, c| {
            let x = c.name();
            if info.is_some_and(|info| info.variable(x).is_none()) {
                return s;
            }
            s.connect(&format!("{plant}.{x}"), &format!("{sensors}.{x}_true"))
        })
    }

    /// Lag and noise of each (channel, lag s, noise standard deviation) of a Sensors instance.
    pub fn sensor_dynamics(self, sensors: &str, channels: &[(&str, f64, f64)]) -> Self {
        channels.iter().fold(self, |s, (x, lag, noise)| {
            s.set(&format!("{sensors}.{x}_lag"), *lag).set(&format!("{sensors}.{x}_noise"), *noise)
        })
    }

    /// `"A.parameter"` = value (an f64, i32, bool or &str; an integer is accepted for a Real).
    pub fn set(mut self, target: &str, value: impl Into<Value>) -> Self {
        self.bindings.push(Binding {
            target: Endpoint::parse(target),
            value: value.into(),
        });
        self
    }
}

fn model_info(fmu: &str) -> Option<&'static ModelInfo> {
    FMUS.iter()
        .map(|f| f.info)
        .find(|info| info.identifier == fmu)
}

/// A checked system: each component with its model, and the bindings with the values typed
/// as their variables.
struct Checked<'a> {
    system: &'a System,
    models: Vec<&'static ModelInfo>,
    bindings: Vec<(usize, &'static Variable, Value)>,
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

/// Checks `system` against the FMUs' variable lists; the error lists every problem found.
fn check(system: &System) -> Result<Checked<'_>, String> {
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

const NAMESPACES: &str = concat!(
    r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" "#,
    r#"xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" "#,
    r#"xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" "#,
    r#"xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations""#
);

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        // Attribute values: a parser turns a raw line break or tab into a space.
        .replace('\n', "&#10;")
        .replace('\r', "&#13;")
        .replace('\t', "&#9;")
}

/// The `ssc:Real` / `ssc:Integer` ... element of a connector.
fn connector_type(v: &Variable) -> String {
    match v.start {
        Start::Real(_) if !v.unit.is_empty() => {
            format!(r#"<ssc:Real unit="{}"/>"#, escape(v.unit))
        }
        other => format!("<ssc:{}/>", other.type_name()),
    }
}

fn unit_element(u: &Unit) -> String {
    let mut attributes: String = u
        .base
        .iter()
        .map(|(b, e)| format!(r#" {b}="{e}""#))
        .collect();
    if u.factor != 1.0 {
        let _ = write!(attributes, r#" factor="{}""#, u.factor);
    }
    format!(
        r#"    <ssc:Unit name="{}"><ssc:BaseUnit{attributes}/></ssc:Unit>"#,
        escape(u.name)
    )
}

fn parameter_value(value: &Value) -> String {
    match value {
        Value::Real(r) => format!(r#"<ssv:Real value="{r:?}"/>"#),
        Value::Integer(n) => format!(r#"<ssv:Integer value="{n}"/>"#),
        Value::Boolean(b) => format!(r#"<ssv:Boolean value="{b}"/>"#),
        Value::String(s) => format!(r#"<ssv:String value="{}"/>"#, escape(s)),
    }
}

impl Checked<'_> {
    fn ssd(&self) -> String {
        let s = self.system;
        let mut x = String::new();
        let mut units = BTreeSet::new();
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="{name}" generationTool="flightfmu {v}">"#,
            name = escape(&s.name),
            v = env!("CARGO_PKG_VERSION"),
        );
        let _ = writeln!(
            x,
            r#"  <ssd:System name="{}" description="{}">"#,
            escape(&s.name),
            escape(&s.description)
        );
        let _ = writeln!(x, "    <ssd:Elements>");
        for (i, (c, info)) in s.components.iter().zip(&self.models).enumerate() {
            let _ = writeln!(
                x,
                r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="resources/{}.fmu">"#,
                escape(&c.name),
                info.identifier
            );
            let _ = writeln!(x, "        <ssd:Connectors>");
            for v in info
                .variables
                .iter()
                .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
            {
                let kind = if v.causality == Causality::Input {
                    "input"
                } else {
                    "output"
                };
                if !v.unit.is_empty() {
                    units.insert(v.unit);
                }
                let _ = writeln!(
                    x,
                    r#"          <ssd:Connector name="{}" kind="{kind}">{}</ssd:Connector>"#,
                    escape(v.name),
                    connector_type(v)
                );
            }
            let _ = writeln!(x, "        </ssd:Connectors>");
            let bound: Vec<_> = self.bindings.iter().filter(|(c, _, _)| *c == i).collect();
            if !bound.is_empty() {
                // One inline parameter set per component: libcosim reads only the first.
                let _ = writeln!(x, "        <ssd:ParameterBindings>");
                let _ = writeln!(x, "          <ssd:ParameterBinding>");
                let _ = writeln!(x, "            <ssd:ParameterValues>");
                let _ = writeln!(
                    x,
                    r#"              <ssv:ParameterSet version="1.0" name="{}">"#,
                    escape(&c.name)
                );
                let _ = writeln!(x, "                <ssv:Parameters>");
                for (_, v, value) in bound {
                    let _ = writeln!(
                        x,
                        r#"                  <ssv:Parameter name="{}">{}</ssv:Parameter>"#,
                        escape(v.name),
                        parameter_value(value)
                    );
                }
                let _ = writeln!(x, "                </ssv:Parameters>");
                let _ = writeln!(x, "              </ssv:ParameterSet>");
                let _ = writeln!(x, "            </ssd:ParameterValues>");
                let _ = writeln!(x, "          </ssd:ParameterBinding>");
                let _ = writeln!(x, "        </ssd:ParameterBindings>");
            }
            let _ = writeln!(x, "      </ssd:Component>");
        }
        let _ = writeln!(x, "    </ssd:Elements>");
        if !s.connections.is_empty() {
            let _ = writeln!(x, "    <ssd:Connections>");
            for c in &s.connections {
                let _ = writeln!(
                    x,
                    r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                    escape(&c.from.component),
                    escape(&c.from.variable),
                    escape(&c.to.component),
                    escape(&c.to.variable)
                );
            }
            let _ = writeln!(x, "    </ssd:Connections>");
        }
        let _ = writeln!(x, "  </ssd:System>");
        if !units.is_empty() {
            let _ = writeln!(x, "  <ssd:Units>");
            for u in units.iter().filter_map(|name| unit(name)) {
                let _ = writeln!(x, "{}", unit_element(u));
            }
            let _ = writeln!(x, "  </ssd:Units>");
        }
        let _ = writeln!(
            x,
            r#"  <ssd:DefaultExperiment startTime="{:?}" stopTime="{:?}">"#,
            s.start_time, s.stop_time
        );
        let _ = writeln!(x, "    <ssd:Annotations>");
        let _ = writeln!(
            x,
            r#"      <ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{:?}"/></osp:Algorithm></ssc:Annotation>"#,
            s.step_size
        );
        let _ = writeln!(x, "    </ssd:Annotations>");
        let _ = writeln!(x, "  </ssd:DefaultExperiment>");
        let _ = writeln!(x, "</ssd:SystemStructureDescription>");
        x
    }
}

/// The model description inside a built FMU, to make sure the archive holds the FMU the
/// system was checked against.
fn description_in(fmu: &Path) -> Result<String, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(xml)
}

/// Writes `dist/<System>.ssp` for every system, from the FMUs already in `dist`.
pub fn dist(dist: &Path) -> Result<Vec<PathBuf>, String> {
    let systems = systems();
    let checked: Vec<Checked> = systems.iter().map(check).collect::<Result<_, _>>()?;
    checked.iter().map(|c| write_ssp(c, dist)).collect()
}

fn write_ssp(system: &Checked, dist: &Path) -> Result<PathBuf, String> {
    let path = dist.join(format!("{}.ssp", system.system.name));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("SystemStructure.ssd".into(), system.ssd().into_bytes())];
    let used: BTreeMap<&str, &ModelInfo> = system
        .models
        .iter()
        .map(|info| (info.identifier, *info))
        .collect();
    for (id, info) in used {
        let fmu = dist.join(format!("{id}.fmu"));
        if description_in(&fmu)? != info.model_description_xml() {
            return Err(format!(
                "{}: its modelDescription.xml is not the one of this build; rebuild with `cargo xtask dist`",
                fmu.display()
            ));
        }
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((format!("resources/{id}.fmu"), bytes));
    }
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_system_checks() {
        for s in systems() {
            if let Err(e) = check(&s) {
                panic!("{e}");
            }
        }
    }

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
            .set("S.seed", 4);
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

    #[test]
    fn the_ssd_declares_connectors_connections_parameters_and_the_step() {
        let system = f16_open_loop();
        let ssd = check(&system).unwrap().ssd();
        assert!(ssd.contains(r#"<ssd:Component name="F16" type="application/x-fmu-sharedlibrary" source="resources/F16.fmu">"#));
        assert!(ssd.contains(
            r#"<ssd:Connector name="vt" kind="output"><ssc:Real unit="m/s"/></ssd:Connector>"#
        ));
        assert!(ssd.contains(r#"<ssd:Connection startElement="F16" startConnector="psi" endElement="Sensors" endConnector="psi_true"/>"#));
        assert!(ssd.contains(
            r#"<ssv:Parameter name="step_speed"><ssv:Real value="30.0"/></ssv:Parameter>"#
        ));
        assert!(
            ssd.contains(r#"<ssv:Parameter name="seed"><ssv:Integer value="1"/></ssv:Parameter>"#)
        );
        assert!(ssd.contains(r#"<osp:FixedStepAlgorithm baseStepSize="0.01"/>"#));
        assert!(ssd.contains(r#"<ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>"#));
    }
}
