//! VtolGuidance.fmu: the flight-path and velocity controller of the paper's Fig. 8. In: the
//! vehicle's sensed position, velocity and heading; out: pitch, roll, yaw and altitude
//! commands for an attitude and altitude controller (VtolAttitude.fmu or another vendor's).

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::guidance::{
    continuous, length, step, Commands, Derivatives, Gains, Inputs, Outputs, State, States, NX,
};
use super::mission::{Mission, MissionSource, PAPER_SCENARIO, SCENARIO_FILE};
use crate::blocks::controller::{
    controller_info, finite, names_of, Continuous, Controller, ControllerFmu, ModelExchange, Ports,
};
use crate::blocks::scenario::Source;
use crate::fmi::declare::Group;
use crate::fmi::{Log, ModelInfo, Resources, Values};
use crate::math::real::Real;
use crate::math::state_space::StateSpace;
use crate::model_variables;

model_variables! {
    /// VtolGuidance's variables, in value-reference order.
    pub const VARIABLES: Variables {
        mission: MissionSource,
        gains: Gains,
        inputs: Inputs,
        outputs: Outputs,
        states: States,
        derivatives: Derivatives,
    }
}

/// The continuous part's sizes: the states ([`NX`]), the inputs, the Real outputs.
const NU: usize = 7;
const NY: usize = 11;

pub static INFO: ModelInfo = controller_info::<State, _, _, _>(ModelInfo::new(
    "VtolGuidance",
    "Ducted-fan VTOL flight-path and velocity controller: flies a mission (takeoff, waypoints at a speed, hover, yaw, land, open attitude schedules) known beforehand, commanding pitch, roll, yaw and altitude",
    Variables::ALL,
    (0.0, 15.0, 0.01),
))
.without_directional_derivative_in_co_simulation();

/// The outputs of a guidance state and its commands.
fn outputs(s: &State, u: &Inputs, c: &Commands) -> Outputs {
    Outputs {
        phi_cmd: c.phi,
        theta_cmd: c.theta,
        psi_cmd: c.psi,
        h_cmd: c.h,
        climb_rate_cmd: c.climb_rate,
        phase: i32::try_from(s.item + 1).unwrap_or(i32::MAX),
        landed: s.landed,
        target_n: s.target.x,
        target_e: s.target.y,
        target_h: s.target_h,
        distance_to_target: length(s.target - Vector2::new(u.pos_n, u.pos_e)),
        vel_n_cmd: c.velocity.x,
        vel_e_cmd: c.velocity.y,
    }
}

/// VtolGuidance.fmu's model: the mission guidance, fixed with the mission and the gains, as
/// the controller FMU runs it.
pub type VtolGuidance = ControllerFmu<State>;

impl Controller for State {
    type Gains = (Mission, Gains);
    type Inputs = Inputs;
    type Outputs = Outputs;
    const PORTS: Ports<Inputs, Outputs> = Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

    /// The mission from the text, the file, the FMU's scenario file or the paper's scenario.
    fn gains(values: &Values, resources: &Resources, log: &Log) -> Result<Self::Gains, String> {
        let m = VARIABLES.mission.read(values);
        let source = Source {
            text: ("mission", &m.mission),
            file: ("mission_file", &m.mission_file),
            resource: SCENARIO_FILE,
            builtin: ("the paper's scenario", PAPER_SCENARIO),
        };
        let (mission, origin) = source.read(resources, Mission::parse)?;
        let items = mission.items.len();
        log.event(&format!("mission of {items} items from {origin}"));
        Ok((mission, VARIABLES.gains.read(values)))
    }

    fn start((mission, _): &Self::Gains, u: &Inputs, time: f64) -> State {
        State::start(mission, u, time)
    }

    fn step(
        &mut self,
        (mission, gains): &Self::Gains,
        u: &Inputs,
        time: f64,
        dt: f64,
    ) -> Result<Outputs, String> {
        let commands = step(self, mission, u, gains, time + dt, dt);
        Ok(outputs(self, u, &commands))
    }

    fn check(&self, (mission, _): &Self::Gains) -> Result<(), String> {
        let s = self;
        let numbers = [
            s.item_start,
            s.target_h,
            s.h_cmd,
            s.climb_rate,
            s.target_psi,
            s.psi_cmd,
            s.item_start_h,
            s.home_h,
            s.touchdown_timer,
        ];
        let vectors = [s.target, s.leg_start, s.velocity_integral, s.velocity_cmd];
        finite(numbers.iter().chain(vectors.iter().flatten()))?;
        if s.item > mission.items.len() {
            return Err(format!(
                "the saved mission item {} is beyond the mission's {} items",
                s.item,
                mission.items.len()
            ));
        }
        if s.target_psi.abs() > PI || s.psi_cmd.abs() > PI {
            return Err("the saved heading command is not within +-pi".into());
        }
        Ok(())
    }

    const MODEL_EXCHANGE: Option<ModelExchange<State>> = Some(ModelExchange::of());
}

/// The guidance's continuous part ([`continuous`]) with the item being flown held.
pub struct Law<'a> {
    state: &'a State,
    mission: &'a Mission,
    gains: &'a Gains,
}

impl StateSpace<NX, NU, NY> for Law<'_> {
    const STATES: [&'static str; NX] = {
        let [a, b, c, d] = names_of::<4>(States::VARIABLES);
        [a, b, c, d, "h_cmd"]
    };
    const INPUTS: [&'static str; NU] = names_of(Inputs::VARIABLES);
    const OUTPUTS: [&'static str; NY] = [
        "phi_cmd",
        "theta_cmd",
        "psi_cmd",
        "h_cmd",
        "climb_rate_cmd",
        "target_n",
        "target_e",
        "target_h",
        "distance_to_target",
        "vel_n_cmd",
        "vel_e_cmd",
    ];

    fn evaluate<T: Real>(&self, x: &[T; NX], u: &[T; NU], y: Option<&mut [T; NY]>) -> [T; NX] {
        continuous(self.state, self.mission, self.gains, x, u, y)
    }
}

impl Continuous<NX, NU, NY> for State {
    type Law<'a> = Law<'a>;

    fn law<'a>(&'a self, (mission, gains): &'a Self::Gains, _: &Inputs) -> Result<Law<'a>, String> {
        Ok(Law {
            state: self,
            mission,
            gains,
        })
    }

    fn states(&self) -> [f64; NX] {
        self.continuous_states()
    }

    fn set_states(&mut self, x: &[f64; NX]) {
        self.set_continuous_states(x);
    }

    const STRUCTURE: fn() -> Vec<Vec<bool>> = || {
        let gains = VARIABLES.gains.read(&Values::start(Variables::ALL));
        let mut depends = vec![vec![false; NX + NU]; NX + NY];
        for (mission, held) in generic_items() {
            let law = Law {
                state: &held,
                mission: &mission,
                gains: &gains,
            };
            for (d, found) in depends.iter_mut().zip(law.sparsity(&GENERIC)) {
                for (d, f) in d.iter_mut().zip(found) {
                    *d |= f;
                }
            }
        }
        depends
    };
}

/// Missions at a generic item of each kind that the law treats differently: a goto (the leg,
/// flown off it), a hover (the hold), a landing (its descent), an attitude item.
fn generic_items() -> Vec<(Mission, State)> {
    [
        "goto 30 10 5 speed 3",
        "hover 10",
        "land",
        "attitude 2 pitch 5 roll 3",
    ]
    .into_iter()
    .map(|text| {
        let mission = Mission::parse(text).expect("a mission");
        let u = Inputs {
            pos_n: 1.0,
            pos_e: -2.0,
            h: 3.0,
            ..Inputs::default()
        };
        let state = State::start(&mission, &u, 0.0);
        (mission, state)
    })
    .collect()
}

/// Generic points of the continuous part: the vehicle off the leg and moving, no limit
/// reached (but the land's flare), no partial zero by accident.
const GENERIC: [([f64; NX], [f64; NU]); 2] = [
    (
        [0.3, -0.2, 0.05, 0.04, 3.2],
        [2.0, -1.5, 3.1, 0.4, -0.3, -0.1, 0.2],
    ),
    (
        [-0.1, 0.4, -0.03, 0.06, 2.7],
        [1.2, -2.5, 2.9, -0.2, 0.5, 0.1, -0.4],
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::controller::checks;
    use crate::fmi::Model;

    #[test]
    fn model_exchange_is_the_continuous_limit_of_the_co_simulation_step() {
        // Hovering 1 m off the target, moving: the position and velocity loops and the
        // velocity integral all move, and nothing reaches a limit in 2 s.
        let hover = [("mission", "hover 100")];
        let off = [
            ("pos_n", 1.0),
            ("pos_e", -0.5),
            ("vel_n", 0.3),
            ("vel_e", 0.1),
            ("psi", 0.3),
        ];
        let limit =
            |cs_step| checks::continuous_limit::<State>(&hover, &[], &off, 2.0, cs_step, 1e-2);
        let worst = limit(1e-4);
        println!("2 s, CS in steps of 0.1 ms against RK4 of ME in 10 ms: {worst:.1e}");
        assert!(worst < 1e-3, "{worst}");
        // and a step of 50 ms is visibly not the limit: the check can fail
        assert!(limit(5e-2) > 3.0 * worst);
    }

    #[test]
    fn the_directional_derivatives_are_exact_and_the_structure_holds_every_partial() {
        for (mission, held) in generic_items() {
            for (x, u) in &GENERIC {
                let values = Values::start(Variables::ALL);
                let gains = VARIABLES.gains.read(&values);
                let law = Law {
                    state: &held,
                    mission: &mission,
                    gains: &gains,
                };
                crate::math::state_space::checks::assert_directional_is_the_jacobian_times_the_direction(&law, x, u);
                let step = |v: &f64| 1e-6 * v.abs().max(1.0);
                let worst = crate::math::state_space::checks::largest_difference(
                    &law,
                    (x, u),
                    (&x.map(|v| step(&v)), &u.map(|v| step(&v))),
                    |_, _| true,
                );
                assert!(worst < 1e-6, "{worst} in {mission:?}");
            }
            let points: Vec<_> = (1..20)
                .map(|k| {
                    let s = |i: usize| ((k * 7 + i * 13) as f64 * 0.37).sin();
                    let (x, u) = GENERIC[k % 2];
                    (
                        std::array::from_fn(|i| x[i] + 0.05 * s(i)),
                        std::array::from_fn(|i| u[i] + 0.1 * s(i + NX)),
                    )
                })
                .collect();
            checks::assert_structure_holds(&held, &points);
        }
    }

    const DEG: f64 = PI / 180.0;

    #[test]
    fn the_default_mission_is_the_papers_scenario() {
        let mut values = Values::start(Variables::ALL);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!(values.integer(VARIABLES.outputs.vr(Outputs::phase)), 1);
        assert!((values.real(VARIABLES.outputs.vr(Outputs::theta_cmd)) - 5.0 * DEG).abs() < 1e-12);
        for k in 0..600 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
            let t = (k + 1) as f64 * 0.01;
            let (theta, phi) = (
                values.real(VARIABLES.outputs.vr(Outputs::theta_cmd)),
                values.real(VARIABLES.outputs.vr(Outputs::phi_cmd)),
            );
            if t < 4.995 {
                assert!((theta - 5.0 * DEG).abs() < 1e-12 && phi == 0.0, "t {t}");
            } else if t > 5.005 && t < 8.995 {
                assert!(theta == 0.0 && (phi - 5.0 * DEG).abs() < 1e-12, "t {t}");
            } else if t > 9.005 {
                assert!(theta == 0.0 && phi == 0.0, "t {t}");
            }
            assert_eq!(values.real(VARIABLES.outputs.vr(Outputs::h_cmd)), 0.0);
            assert_eq!(values.real(VARIABLES.outputs.vr(Outputs::psi_cmd)), 0.0);
        }
    }

    #[test]
    fn the_fmus_scenario_file_is_flown_unless_a_text_or_a_file_is_given() {
        let dir =
            std::env::temp_dir().join(format!("flightfmu-vtol-resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(SCENARIO_FILE), "takeoff 5\nland\n").unwrap();
        std::fs::write(dir.join("other.mission"), "takeoff 5\nhover 1\nland\n").unwrap();
        let items = |text: &str, file: &str| {
            let mut values = Values::start(Variables::ALL);
            values.set_string(VARIABLES.mission.vr(MissionSource::mission), text);
            values.set_string(VARIABLES.mission.vr(MissionSource::mission_file), file);
            let mut model = VtolGuidance::with_resources(&Resources::in_folder(&dir));
            model
                .initialize(0.0, &mut values, &Log::silent())
                .map(|()| model.gains().unwrap().0.items.len())
        };
        assert_eq!(items("", ""), Ok(2));
        assert_eq!(items("", "other.mission"), Ok(3));
        assert_eq!(items("hover 1", "other.mission"), Ok(1));
        let e = items("", "missing.mission").unwrap_err();
        let folder = dir.display().to_string();
        assert!(
            e.contains("mission_file \"missing.mission\"") && e.contains(&folder),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_malformed_mission_is_an_initialization_error_naming_the_line() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission),
            "takeoff 10\ngoto 1 2\n",
        );
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(
            e.contains("line 2") && e.contains("altitude is missing"),
            "{e}"
        );
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission_file),
            "/nonexistent/mission.txt",
        );
        let e = VtolGuidance::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("mission_file"), "{e}");
    }

    #[test]
    fn inputs_beyond_any_flight_are_an_error_that_changes_nothing() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(VARIABLES.mission.vr(MissionSource::mission), "goto 10 0 5");
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::pos_n), 1e308);
        values.set_real(VARIABLES.inputs.vr(Inputs::pos_e), -1e308);
        values.set_real(VARIABLES.inputs.vr(Inputs::vel_n), 1e308);
        let (before, outputs) = (*model.state(), values.clone());
        match model.do_step(0.0, 0.01, &mut values) {
            Ok(()) => assert!(values
                .items()
                .iter()
                .all(|v| !matches!(v, crate::fmi::Value::Real(x) if !x.is_finite()))),
            Err(e) => {
                assert!(e.contains("not finite"), "{e}");
                assert_eq!(*model.state(), before);
                assert_eq!(values, outputs);
            }
        }
    }

    #[test]
    fn saved_state_round_trips_and_garbage_is_refused() {
        let mut values = Values::start(Variables::ALL);
        values.set_string(
            VARIABLES.mission.vr(MissionSource::mission),
            "takeoff 5\ngoto 10 0 5\nhover 2\nland",
        );
        values.set_real(VARIABLES.inputs.vr(Inputs::h), 0.25);
        let mut model = VtolGuidance::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::h), 5.0);
        for k in 0..800 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
        }
        assert_eq!(values.integer(VARIABLES.outputs.vr(Outputs::phase)), 2);
        let mut other = VtolGuidance::new();
        other.load(model.save(), &values).unwrap();
        assert_eq!(other.state(), model.state());
        let beyond = State {
            item: 9,
            ..model.save()
        };
        let e = other.load(beyond, &values).unwrap_err();
        assert!(e.contains("beyond"), "{e}");
        let not_finite = State {
            velocity_cmd: Vector2::new(0.0, f64::INFINITY),
            ..model.save()
        };
        assert!(other.load(not_finite, &values).is_err());
    }
}
