//! What a system is: components (an instance name and one of our FMUs), connections (an
//! output to an input) and parameter bindings; and the builder the systems are written with.

use flightfmu::fmi::ModelInfo;
use flightfmu::models::sensors::fmu::Channel;

use crate::package::FMUS;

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
    pub(super) fn type_name(&self) -> &'static str {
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
    pub(super) fn parse(path: &str) -> Endpoint {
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

/// A file in the `resources/` folder of a component's FMU: how text (a path, a mission)
/// reaches an FMU in every SSP tool, since not every tool sets a String parameter
/// (OMSimulator 2.1.3 drops `ssv:String` values). The SSP carries a copy of the FMU of its
/// own for such a component.
#[derive(Clone, Debug)]
pub struct File {
    pub component: String,
    pub name: String,
    pub text: String,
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
    pub files: Vec<File>,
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
            files: Vec::new(),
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

    /// A file `name` with `text` in the `resources/` folder of `component`'s FMU.
    pub fn resource(mut self, component: &str, name: &str, text: &str) -> Self {
        self.files.push(File {
            component: component.into(),
            name: name.into(),
            text: text.into(),
        });
        self
    }

    /// Where the SSP holds the FMU of `component`: the copy of its FMU that components share,
    /// or, when it has files of its own, its own copy (named by the model identifier still).
    pub fn source(&self, component: &Component) -> String {
        if self.files.iter().any(|f| f.component == component.name) {
            format!("resources/{}/{}.fmu", component.name, component.fmu)
        } else {
            format!("resources/{}.fmu", component.fmu)
        }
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
        let info = self
            .components
            .iter()
            .find(|c| c.name == plant)
            .and_then(|c| model_info(&c.fmu));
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
            s.set(&format!("{sensors}.{x}_lag"), *lag)
                .set(&format!("{sensors}.{x}_noise"), *noise)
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

pub(super) fn model_info(fmu: &str) -> Option<&'static ModelInfo> {
    FMUS.iter()
        .map(|f| f.info)
        .find(|info| info.identifier == fmu)
}
