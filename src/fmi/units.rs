//! The units of the interface: every unit a variable may use, with its exponents of the SI
//! base units and a display unit (each FMI version's description lists those its model uses).

/// A unit of the interface: its exponents of the SI base units and a display unit.
pub struct Unit {
    pub name: &'static str,
    /// (base unit, exponent), e.g. [("m", 1), ("s", -1)].
    pub base: &'static [(&'static str, i32)],
    pub factor: f64,
    pub display: Option<(&'static str, f64)>,
}

const RAD_TO_DEG: f64 = 180.0 / std::f64::consts::PI;

/// Every unit a variable may use.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "1",
        base: &[],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "%",
        base: &[],
        factor: 0.01,
        display: None,
    },
    Unit {
        name: "%/s",
        base: &[("s", -1)],
        factor: 0.01,
        display: None,
    },
    Unit {
        name: "s",
        base: &[("s", 1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/s",
        base: &[("s", -1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "m",
        base: &[("m", 1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        factor: 1.0,
        display: Some(("km/h", 3.6)),
    },
    Unit {
        name: "m/s2",
        base: &[("m", 1), ("s", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "m/s3",
        base: &[("m", 1), ("s", -3)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "kg",
        base: &[("kg", 1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "Pa",
        base: &[("kg", 1), ("m", -1), ("s", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "rad",
        base: &[("rad", 1)],
        factor: 1.0,
        display: Some(("deg", RAD_TO_DEG)),
    },
    Unit {
        name: "rad/s",
        base: &[("rad", 1), ("s", -1)],
        factor: 1.0,
        display: Some(("deg/s", RAD_TO_DEG)),
    },
    Unit {
        name: "1/m",
        base: &[("m", -1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "s/m",
        base: &[("s", 1), ("m", -1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/rad",
        base: &[("rad", -1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "m2",
        base: &[("m", 2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "kg/m3",
        base: &[("kg", 1), ("m", -3)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "kg.m2",
        base: &[("kg", 1), ("m", 2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "N/m",
        base: &[("kg", 1), ("s", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "N.s/m2",
        base: &[("kg", 1), ("m", -1), ("s", -1)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "N.s2/rad2",
        base: &[("kg", 1), ("m", 1), ("rad", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/s2",
        base: &[("s", -2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/s3",
        base: &[("s", -3)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "s2",
        base: &[("s", 2)],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "rad/s2",
        base: &[("rad", 1), ("s", -2)],
        factor: 1.0,
        display: Some(("deg/s2", RAD_TO_DEG)),
    },
    Unit {
        name: "rad.s/m",
        base: &[("rad", 1), ("s", 1), ("m", -1)],
        factor: 1.0,
        display: Some(("deg.s/m", RAD_TO_DEG)),
    },
];

pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// The `<UnitDefinitions>` of a description (the same in FMI 2.0 and 3.0): the units its
/// variables use.
pub(crate) fn write_definitions(info: &crate::fmi::ModelInfo, x: &mut crate::xml::XmlWriter) {
    use crate::xml::Attributes;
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
