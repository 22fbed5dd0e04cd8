//! FixedWingGuidance.fmu: the flight-path controller, the heading and flight-path-angle
//! controller and the acceleration controller of the paper's Fig. 2, as one FMU. In: the
//! aircraft's sensed state; out: load factor, bank error and airspeed commands for an
//! autopilot (FixedWingAutopilot.fmu or another vendor's).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::guidance::{guide, Aircraft, Gains, Inputs, Outputs};
use super::path::{Path, PathSource, PAPER_PATH, SCENARIO_FILE};
use crate::blocks::controller::{
    controller_info, finite, names_of, Continuous, Controller, ControllerFmu, ModelExchange, Ports,
};
use crate::blocks::scenario::Source;
use crate::fmi::declare::Group;
use crate::fmi::{Log, ModelInfo, Resources, Values};
use crate::math::attitude::Euler;
use crate::math::real::Real;
use crate::math::state_space::StateSpace;
use crate::model_variables;

model_variables! {
    /// FixedWingGuidance's variables, in value-reference order.
    pub const VARIABLES: Variables {
        path: PathSource,
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
    }
}

pub static INFO: ModelInfo = controller_info::<Progress, _, _, _>(ModelInfo::new(
    "FixedWingGuidance",
    "Fixed-wing flight-path guidance by required acceleration (L1 look-ahead plus path curvature): load factor, bank error and airspeed commands",
    Variables::ALL,
    (0.0, 60.0, 0.01),
))
.without_directional_derivative_in_co_simulation();

/// The aircraft as the law sees it, from the sensed state (the [`Inputs`] in their order),
/// over any [`Real`]; and its airspeed.
fn aircraft<T: Real>(u: &[T; NU]) -> (Aircraft<T>, T) {
    let [pos_n, pos_e, h, vel_n, vel_e, vel_d, vt, alpha, beta, phi, theta, psi] = *u;
    let attitude = Euler::new(phi, theta, psi).to_quaternion();
    let body = Vector3::new(
        alpha.cos() * beta.cos(),
        beta.sin(),
        alpha.sin() * beta.cos(),
    ) * vt;
    let aircraft = Aircraft {
        position: Vector3::new(pos_n, pos_e, -h),
        ground_velocity: Vector3::new(vel_n, vel_e, vel_d),
        air_velocity: attitude * body,
        attitude,
    };
    (aircraft, vt)
}

/// The inputs in their order.
fn inputs(u: &Inputs) -> [f64; NU] {
    [
        u.pos_n, u.pos_e, u.h, u.vel_n, u.vel_e, u.vel_d, u.vt, u.alpha, u.beta, u.phi, u.theta,
        u.psi,
    ]
}

/// The guidance law at one instant with the progress `progress` held: its outputs (in the
/// [`Outputs`] order) and the distance along the path of the nearest point.
fn outputs<T: Real>(path: &Path, gains: &Gains, progress: f64, u: &[T; NU]) -> [T; NY] {
    let (aircraft, vt) = aircraft(u);
    let c = guide(path, progress, &aircraft, vt, gains);
    let p = c.projection.point;
    let off = p - aircraft.position;
    // the distance to the path, with the symmetric slope 0 on it (the norm has none there)
    let path_error = if off.norm().re() > 0.0 {
        off.norm()
    } else {
        T::from(0.0)
    };
    [
        c.nz,
        c.bank_error,
        T::from(path.speed),
        path_error,
        c.projection.s,
        p.x,
        p.y,
        -p.z,
        c.lookahead.x,
        c.lookahead.y,
        -c.lookahead.z,
        c.acceleration.x,
        c.acceleration.y,
        c.acceleration.z,
    ]
}

/// The guidance's state: the distance along the path reached so far, m (the nearest point
/// is sought from there on).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Progress(pub f64);

/// FixedWingGuidance.fmu's model: the guidance law, fixed with the path and the gains, as the
/// controller FMU runs it.
pub type FixedWingGuidance = ControllerFmu<Progress>;

impl Controller for Progress {
    type Gains = (Path, Gains);
    type Inputs = Inputs;
    type Outputs = Outputs;
    const PORTS: Ports<Inputs, Outputs> = Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

    /// The path from the text, the file, the FMU's scenario file or the paper's path.
    fn gains(values: &Values, resources: &Resources, log: &Log) -> Result<(Path, Gains), String> {
        let p = VARIABLES.path.read(values);
        let source = Source {
            text: ("path", &p.path),
            file: ("path_file", &p.path_file),
            resource: SCENARIO_FILE,
            builtin: ("the paper's path", PAPER_PATH),
        };
        let (path, origin) = source.read(resources, Path::parse)?;
        let (length, speed) = (path.length(), path.speed);
        log.event(&format!(
            "path of {length:.1} m at {speed} m/s from {origin}"
        ));
        Ok((path, VARIABLES.gains.read(values)))
    }

    fn start((path, _): &(Path, Gains), u: &Inputs, _time: f64) -> Progress {
        Progress(
            path.project(&aircraft(&inputs(u)).0.position, 0.0, f64::INFINITY)
                .s,
        )
    }

    fn step(
        &mut self,
        (path, gains): &(Path, Gains),
        u: &Inputs,
        _time: f64,
        _dt: f64,
    ) -> Result<Outputs, String> {
        let y = outputs(path, gains, self.0, &inputs(u));
        let [nz_cmd, bank_error, vt_cmd, path_error, path_s, path_n, path_e, path_h, lookahead_n, lookahead_e, lookahead_h, accel_n, accel_e, accel_d] =
            y;
        self.0 = self.0.max(path_s);
        Ok(Outputs {
            nz_cmd,
            bank_error,
            vt_cmd,
            path_error,
            path_s,
            path_n,
            path_e,
            path_h,
            lookahead_n,
            lookahead_e,
            lookahead_h,
            accel_n,
            accel_e,
            accel_d,
        })
    }

    fn check(&self, _: &(Path, Gains)) -> Result<(), String> {
        finite([&self.0])
    }

    const MODEL_EXCHANGE: Option<ModelExchange<Progress>> = Some(ModelExchange::of());
}

/// The guidance at its path and gains, the progress held: a static map of the sensed state
/// to the commands (no continuous state).
pub struct Law<'a> {
    path: &'a Path,
    gains: &'a Gains,
    progress: f64,
}

/// The law's sizes in Model Exchange: no continuous state (the progress along the path is a
/// discrete state, held), 12 inputs, 14 outputs.
const NX: usize = 0;
const NU: usize = 12;
const NY: usize = 14;

impl StateSpace<NX, NU, NY> for Law<'_> {
    const STATES: [&'static str; NX] = [];
    const INPUTS: [&'static str; NU] = names_of(Inputs::VARIABLES);
    const OUTPUTS: [&'static str; NY] = names_of(Outputs::VARIABLES);

    fn evaluate<T: Real>(&self, _: &[T; NX], u: &[T; NU], y: Option<&mut [T; NY]>) -> [T; NX] {
        if let Some(y) = y {
            *y = outputs(self.path, self.gains, self.progress, u);
        }
        []
    }
}

impl Continuous<NX, NU, NY> for Progress {
    type Law<'a> = Law<'a>;

    fn law<'a>(&'a self, (path, gains): &'a (Path, Gains), _: &Inputs) -> Result<Law<'a>, String> {
        Ok(Law {
            path,
            gains,
            progress: self.0,
        })
    }

    fn states(&self) -> [f64; NX] {
        []
    }

    fn set_states(&mut self, _: &[f64; NX]) {}

    const STRUCTURE: fn() -> Vec<Vec<bool>> = || {
        let gains = VARIABLES.gains.read(&Values::start(Variables::ALL));
        let path = Path::parse(GENERIC_PATH).expect("a path");
        let law = Law {
            path: &path,
            gains: &gains,
            progress: 0.0,
        };
        law.sparsity(&generic_points(&path))
    };
}

/// A path in no plane of the axes (the paper's lies in the north-up plane, where the east
/// position changes nothing along it).
const GENERIC_PATH: &str = "start 10 20 30 heading 30 gamma 10 speed 150
line 100
arc 400 heading 80 gamma 30
line 500";

/// Generic points of the law on `path`: off the path on its line and on its arc, climbing,
/// rolled, sideslipping, no partial zero by accident.
fn generic_points(path: &Path) -> Vec<([f64; NX], [f64; NU])> {
    [50.0, 250.0]
        .iter()
        .map(|&s| {
            let on = path.at(s);
            let (x, v) = (on.point + Vector3::new(5.0, -7.0, 3.0), on.tangent * 150.0);
            let u = [
                x.x,
                x.y,
                -x.z,
                v.x + 2.0,
                v.y - 3.0,
                v.z + 1.0,
                150.0,
                0.05,
                0.02,
                0.1,
                0.2,
                0.6,
            ];
            ([], u)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::controller::checks;
    use crate::fmi::Model;
    use crate::math::state_space::checks::{
        assert_directional_is_the_jacobian_times_the_direction, largest_difference,
    };

    #[test]
    fn the_directional_derivatives_are_exact_and_the_structure_holds_every_partial() {
        // On the paper's path (the FMU's default): off it climbing into the first arc, off it
        // on the arc, and exactly on its first line (where the distance to it has the
        // symmetric slope 0), at progress 0.
        let paper = [
            [
                200.0, 15.0, 40.0, 140.0, 3.0, -30.0, 150.0, 0.05, 0.02, 0.1, 0.2, 0.03,
            ],
            [
                300.0, -20.0, 100.0, 120.0, -4.0, -80.0, 140.0, 0.08, -0.03, -0.2, 0.6, -0.05,
            ],
            [
                50.0, 0.0, 0.0, 156.0, 0.0, 0.0, 156.0, 0.04, 0.0, 0.0, 0.04, 0.0,
            ],
        ];
        for u in &paper {
            let worst = checks::largest_jacobian_difference(&Progress(0.0), &[], u);
            assert!(worst < 1e-6, "{worst} at {u:?}");
        }
        // and on a path in no plane of the axes, with every partial the structure declares
        let values = Values::start(Variables::ALL);
        let (path, gains) = (
            Path::parse(GENERIC_PATH).unwrap(),
            VARIABLES.gains.read(&values),
        );
        let law = Law {
            path: &path,
            gains: &gains,
            progress: 0.0,
        };
        let step = |v: &f64| 1e-6 * v.abs().max(1.0);
        let generic = generic_points(&path);
        for (x, u) in &generic {
            assert_directional_is_the_jacobian_times_the_direction(&law, x, u);
            let worst = largest_difference(&law, (x, u), (x, &u.map(|v| step(&v))), |_, _| true);
            assert!(worst < 1e-6, "{worst} at {u:?}");
        }
        let points: Vec<_> = (1..20)
            .map(|k| {
                let s = |i: usize| ((k * 7 + i * 13) as f64 * 0.37).sin();
                let u = generic[k % 2].1;
                (
                    [],
                    std::array::from_fn(|i| u[i] + 0.05 * s(i) * u[i].abs().max(1.0)),
                )
            })
            .collect();
        let declared = (<Progress as Continuous<NX, NU, NY>>::STRUCTURE)();
        for (i, (d, f)) in declared.iter().zip(law.sparsity(&points)).enumerate() {
            for (j, (d, f)) in d.iter().zip(f).enumerate() {
                assert!(d | !f, "{} is not declared", Law::entry_name(i, j));
            }
        }
    }

    #[test]
    fn the_fmus_scenario_file_is_flown_unless_a_text_or_a_file_is_given() {
        let dir = std::env::temp_dir().join(format!(
            "flightfmu-fixedwing-resources-{}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let start = "start 0 0 0 heading 0 gamma 0 speed 100\n";
        std::fs::write(dir.join(SCENARIO_FILE), format!("{start}line 200\n")).unwrap();
        std::fs::write(dir.join("other.path"), format!("{start}line 300\n")).unwrap();
        let length = |resources: &Resources, text: &str, file: &str| {
            let mut values = Values::start(Variables::ALL);
            values.set_string(VARIABLES.path.vr(PathSource::path), text);
            values.set_string(VARIABLES.path.vr(PathSource::path_file), file);
            let mut model = FixedWingGuidance::with_resources(resources);
            model
                .initialize(0.0, &mut values, &Log::silent())
                .map(|()| model.gains().unwrap().0.length())
        };
        let resources = Resources::in_folder(&dir);
        assert_eq!(length(&resources, "", ""), Ok(200.0));
        assert_eq!(length(&resources, "", "other.path"), Ok(300.0));
        let text = format!("{start}line 50");
        assert_eq!(length(&resources, &text, "other.path"), Ok(50.0));
        let paper = Path::parse(PAPER_PATH).unwrap().length();
        assert_eq!(length(&Resources::none(), "", ""), Ok(paper));
        let e = length(&Resources::none(), "", "other.path").unwrap_err();
        assert!(
            e.starts_with("path_file \"other.path\": a relative name is looked up in the FMU's resources folder"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
