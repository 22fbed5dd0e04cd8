//! VtolAttitude.fmu: the attitude and altitude controller of the paper's Fig. 8. In: pitch,
//! roll, yaw and altitude commands (from VtolGuidance.fmu or another vendor's), the sensed
//! attitude, rates, altitude and vertical speed, the plant's hover rotor speed; out: the four
//! vane commands and the rotor speed command for the DuctedFan.fmu inputs.

use super::attitude::{self, continuous, step, AxisGains, Commands, Gains, State};
pub use super::attitude_variables::{
    Derivatives, Inputs, Outputs, Parameters, States, Variables, VARIABLES,
};
use crate::blocks::controller::{
    controller_info, finite, names_of, Continuous, Controller, ControllerFmu, ModelExchange, Ports,
};
use crate::fmi::declare::Group;
use crate::fmi::{Log, ModelInfo, Resources, Values};
use crate::math::real::Real;
use crate::math::state_space::StateSpace;

#[cfg(test)]
const DEG: f64 = std::f64::consts::PI / 180.0;

pub static INFO: ModelInfo = controller_info::<State, _, _, _>(ModelInfo::new(
    "VtolAttitude",
    "Ducted-fan VTOL attitude and altitude controller (PID): angle errors through body-rate loops to elevator, aileron and rudder equivalents, mixed into four vane commands (eqs. 23-24, pitch and roll first); altitude through climb rate to the rotor speed around hover",
    Variables::ALL,
    (0.0, 15.0, 0.01),
));

/// The law's gains: the parameters by axis (roll and pitch share their rate limit).
fn gains(p: &Parameters) -> Gains {
    let axis = |angle_gain, rate_limit, rate_gain, integral_gain| AxisGains {
        angle_gain,
        rate_limit,
        rate_gain,
        integral_gain,
    };
    Gains {
        roll: axis(
            p.roll_gain,
            p.tilt_rate_limit,
            p.roll_rate_gain,
            p.roll_integral_gain,
        ),
        pitch: axis(
            p.pitch_gain,
            p.tilt_rate_limit,
            p.pitch_rate_gain,
            p.pitch_integral_gain,
        ),
        yaw: axis(
            p.yaw_gain,
            p.yaw_rate_limit,
            p.yaw_rate_gain,
            p.yaw_integral_gain,
        ),
        attitude_integral_limit: p.attitude_integral_limit,
        momentum_drag_compensation: p.momentum_drag_compensation,
        gyro_decoupling: p.gyro_decoupling,
        spin_up_compensation: p.spin_up_compensation,
        motor_time_constant: p.motor_time_constant,
        altitude_gain: p.altitude_gain,
        climb_rate_max: p.climb_rate_max,
        descent_rate_max: p.descent_rate_max,
        climb_rate_gain: p.climb_rate_gain,
        altitude_integral_gain: p.altitude_integral_gain,
        altitude_integral_limit: p.altitude_integral_limit,
        vertical_accel_limit: p.vertical_accel_limit,
        vane_limit: p.vane_limit,
        rotor_speed_min: p.rotor_speed_min,
        rotor_speed_max: p.rotor_speed_max,
        rotor_acceleration_limit: p.rotor_acceleration_limit,
        thrust_tilt_limit: p.thrust_tilt_limit,
        gravity: p.gravity,
    }
}

/// What the law is given: the inputs, with the body-axis airspeed from the air data as the
/// plant and Sensors.fmu give it.
fn law_inputs(u: &Inputs) -> Result<attitude::Inputs, String> {
    if u.trim_rotor_speed <= 0.0 {
        return Err(format!(
            "trim_rotor_speed = {} rad/s: the hover rotor speed must be positive (connect the plant's trim_rotor_speed, or set it)",
            u.trim_rotor_speed
        ));
    }
    Ok(attitude::Inputs {
        u: u.vt * u.alpha.cos() * u.beta.cos(),
        v: u.vt * u.beta.sin(),
        phi_cmd: u.phi_cmd,
        theta_cmd: u.theta_cmd,
        psi_cmd: u.psi_cmd,
        h_cmd: u.h_cmd,
        climb_rate_cmd: u.climb_rate_cmd,
        phi: u.phi,
        theta: u.theta,
        psi: u.psi,
        p: u.p,
        q: u.q,
        r: u.r,
        h: u.h,
        vel_d: u.vel_d,
        trim_rotor_speed: u.trim_rotor_speed,
        landed: u.landed,
    })
}

fn outputs(c: &Commands) -> Outputs {
    Outputs {
        vane1_cmd: c.vanes[0],
        vane2_cmd: c.vanes[1],
        vane3_cmd: c.vanes[2],
        vane4_cmd: c.vanes[3],
        rotor_speed_cmd: c.rotor_speed,
        elevator_cmd: c.elevator,
        aileron_cmd: c.aileron,
        rudder_cmd: c.rudder,
        roll_rate_cmd: c.rate_cmd[0],
        pitch_rate_cmd: c.rate_cmd[1],
        yaw_rate_cmd: c.rate_cmd[2],
        vertical_accel_cmd: c.vertical_accel,
    }
}

/// VtolAttitude.fmu's model: the attitude and altitude law, as the controller FMU runs it.
pub type VtolAttitude = ControllerFmu<State>;

impl Controller for State {
    type Gains = Gains;
    type Inputs = Inputs;
    type Outputs = Outputs;
    const PORTS: Ports<Inputs, Outputs> = Ports::new(&INFO, VARIABLES.inputs, VARIABLES.outputs);

    fn gains(values: &Values, _: &Resources, _: &Log) -> Result<Gains, String> {
        let gains = gains(&VARIABLES.parameters.read(values));
        if gains.rotor_speed_min > gains.rotor_speed_max {
            return Err(format!(
                "rotor_speed_min = {} rad/s is above rotor_speed_max = {} rad/s",
                gains.rotor_speed_min, gains.rotor_speed_max
            ));
        }
        Ok(gains)
    }

    /// The rotor command's rate limit and the motor model start from the rotor's speed.
    fn start(g: &Gains, u: &Inputs, _time: f64) -> State {
        let rotor_speed = u.rotor_speed.clamp(g.rotor_speed_min, g.rotor_speed_max);
        State {
            rotor_speed_cmd: rotor_speed,
            rotor_speed_estimate: rotor_speed,
            ..State::default()
        }
    }

    fn step(&mut self, g: &Gains, u: &Inputs, _time: f64, dt: f64) -> Result<Outputs, String> {
        Ok(outputs(&step(self, &law_inputs(u)?, g, dt)))
    }

    fn check(&self, _: &Gains) -> Result<(), String> {
        let integrators = [
            &self.roll_integral,
            &self.pitch_integral,
            &self.yaw_integral,
            &self.altitude_integral,
        ];
        let rotor = [&self.rotor_speed_cmd, &self.rotor_speed_estimate];
        finite(integrators.map(|i| &i.value).into_iter().chain(rotor))
    }

    const MODEL_EXCHANGE: Option<ModelExchange<State>> = Some(ModelExchange::of());
}

/// The continuous part's sizes: states, Real inputs, outputs.
const NX: usize = 5;
const NU: usize = 18;
const NY: usize = 12;

/// The law's continuous part at its gains, `landed` held ([`continuous`]).
pub struct Law<'a> {
    gains: &'a Gains,
    landed: bool,
}

/// The Real inputs, in order: every input but `landed`.
const REAL_INPUTS: [&str; NU] = {
    let all: [&str; NU + 1] = names_of(Inputs::VARIABLES);
    let mut real = [""; NU];
    let (mut i, mut j) = (0, 0);
    while i < NU + 1 {
        if i != Inputs::landed as usize {
            real[j] = all[i];
            j += 1;
        }
        i += 1;
    }
    real
};

impl StateSpace<NX, NU, NY> for Law<'_> {
    const STATES: [&'static str; NX] = names_of(States::VARIABLES);
    const INPUTS: [&'static str; NU] = REAL_INPUTS;
    const OUTPUTS: [&'static str; NY] = names_of(Outputs::VARIABLES);

    fn evaluate<T: Real>(&self, x: &[T; NX], u: &[T; NU], y: Option<&mut [T; NY]>) -> [T; NX] {
        continuous(self.gains, self.landed, x, u, y)
    }
}

impl Continuous<NX, NU, NY> for State {
    type Law<'a> = Law<'a>;

    /// Refuses a hover rotor speed that is not positive, as Co-Simulation does.
    fn law<'a>(&'a self, gains: &'a Gains, u: &Inputs) -> Result<Law<'a>, String> {
        law_inputs(u)?;
        Ok(Law {
            gains,
            landed: u.landed,
        })
    }

    fn states(&self) -> [f64; NX] {
        [
            self.roll_integral.value,
            self.pitch_integral.value,
            self.yaw_integral.value,
            self.altitude_integral.value,
            self.rotor_speed_estimate,
        ]
    }

    fn set_states(&mut self, x: &[f64; NX]) {
        [
            self.roll_integral.value,
            self.pitch_integral.value,
            self.yaw_integral.value,
            self.altitude_integral.value,
            self.rotor_speed_estimate,
        ] = *x;
    }

    const STRUCTURE: fn() -> Vec<Vec<bool>> = || {
        let gains = gains(&VARIABLES.parameters.read(&Values::start(Variables::ALL)));
        let law = Law {
            gains: &gains,
            landed: false,
        };
        let (x, u) = GENERIC;
        let points: Vec<_> = [950.0, 1000.0, 1030.0, 1060.0]
            .map(|estimate| {
                let mut x = x;
                x[4] = estimate;
                (x, u)
            })
            .into();
        law.sparsity(&points)
    };
}

/// A generic point of the continuous part in hover: every limit inside, no partial zero by
/// accident.
const GENERIC: ([f64; NX], [f64; NU]) = (
    [0.01, -0.02, 0.015, 0.1, 1000.0],
    [
        0.02, -0.03, 0.4, 10.2, 0.1, 0.01, -0.01, 0.38, 0.02, -0.01, 0.03, 10.0, -0.05, 2.0, 0.1,
        0.05, 1032.0, 1000.0,
    ],
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Model;

    #[test]
    fn initialized_in_hover_it_commands_the_hover_and_steps() {
        let mut values = Values::start(Variables::ALL);
        values.set_real(VARIABLES.inputs.vr(Inputs::rotor_speed), 1032.0);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        assert_eq!(
            values.real(VARIABLES.outputs.vr(Outputs::rotor_speed_cmd)),
            1032.0
        );
        values.set_real(VARIABLES.inputs.vr(Inputs::theta_cmd), 0.1);
        model.do_step(0.0, 0.01, &mut values).unwrap();
        assert!(values.real(VARIABLES.outputs.vr(Outputs::elevator_cmd)) < 0.0);
        assert_eq!(
            values.real(VARIABLES.outputs.vr(Outputs::vane1_cmd)),
            -values.real(VARIABLES.outputs.vr(Outputs::elevator_cmd))
        );
    }

    #[test]
    fn a_hover_speed_that_is_not_positive_is_an_error() {
        let mut values = Values::start(Variables::ALL);
        values.set_real(VARIABLES.inputs.vr(Inputs::trim_rotor_speed), 0.0);
        let e = VtolAttitude::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("trim_rotor_speed"), "{e}");
        let mut values = Values::start(Variables::ALL);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::trim_rotor_speed), -1.0);
        let before = *model.state();
        assert!(model.do_step(0.0, 0.01, &mut values).is_err());
        assert_eq!(*model.state(), before);
    }

    #[test]
    fn inputs_beyond_any_flight_give_limited_commands_not_a_panic() {
        let mut values = Values::start(Variables::ALL);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        for (v, x) in [
            (VARIABLES.inputs.vr(Inputs::theta_cmd), 1e308),
            (VARIABLES.inputs.vr(Inputs::p), -1e308),
            (VARIABLES.inputs.vr(Inputs::h), -1e308),
            (VARIABLES.inputs.vr(Inputs::vel_d), 1e308),
            (VARIABLES.inputs.vr(Inputs::vt), 1e308),
            (VARIABLES.inputs.vr(Inputs::psi), 1e300),
        ] {
            values.set_real(v, x);
        }
        model.do_step(0.0, 0.01, &mut values).unwrap();
        let limit = 25.0 * DEG + 1e-12;
        for v in [
            VARIABLES.outputs.vr(Outputs::vane1_cmd),
            VARIABLES.outputs.vr(Outputs::vane2_cmd),
            VARIABLES.outputs.vr(Outputs::vane3_cmd),
            VARIABLES.outputs.vr(Outputs::vane4_cmd),
        ] {
            assert!(values.real(v).abs() <= limit);
        }
        assert!(values.real(VARIABLES.outputs.vr(Outputs::rotor_speed_cmd)) <= 1400.0);
    }

    #[test]
    fn saved_state_round_trips_and_garbage_is_refused() {
        let mut values = Values::start(Variables::ALL);
        let mut model = VtolAttitude::new();
        model.initialize(0.0, &mut values, &Log::silent()).unwrap();
        values.set_real(VARIABLES.inputs.vr(Inputs::theta_cmd), 0.01);
        values.set_real(VARIABLES.inputs.vr(Inputs::h_cmd), 0.5);
        for k in 0..50 {
            model.do_step(k as f64 * 0.01, 0.01, &mut values).unwrap();
        }
        let saved = model.save();
        let mut other = VtolAttitude::new();
        other.load(saved, &values).unwrap();
        assert_eq!(other.state(), model.state());
        let mut bad = saved;
        bad.pitch_integral.value = f64::NAN;
        assert!(other.load(bad, &values).is_err());
    }
}

/// VtolAttitude's defaults are the default DuctedFan's numbers: its motor, limits and gravity,
/// and the feed-forward gains of its hover.
#[cfg(test)]
mod defaults_match_the_default_ducted_fan {
    use super::{Inputs, Parameters, Variables, VARIABLES};
    use crate::fmi::Values;
    use crate::models::ductedfan::params::DuctedFanParams;
    use std::sync::LazyLock;

    static FAN: LazyLock<DuctedFanParams> = LazyLock::new(DuctedFanParams::default);

    fn defaults() -> (Parameters, Inputs) {
        let start = Values::start(Variables::ALL);
        (
            VARIABLES.parameters.read(&start),
            VARIABLES.inputs.read(&start),
        )
    }

    /// Whether `printed` is `exact` to its last printed digit (`half_unit`: half of it).
    fn rounds_to(exact: f64, printed: f64, half_unit: f64) -> bool {
        (exact - printed).abs() <= half_unit
    }

    fn hover_speed() -> f64 {
        (FAN.mass * FAN.gravity / FAN.thrust_coefficient).sqrt()
    }

    /// The pitch (or roll) moment of the vane pair per rad of δe (δa) in hover, N·m:
    /// 2 vanes' lift ½ρ c_Lvδ v_ad² S_v at the arm z_v.
    fn pair_moment_per_rad() -> f64 {
        let v_ad = FAN.duct_velocity_gain() * hover_speed();
        2.0 * FAN.vane_force_factor() * FAN.vane_lift_slope * v_ad * v_ad * FAN.vane_z
    }

    #[test]
    fn the_plant_constants_are_the_plants() {
        let (p, u) = defaults();
        assert_eq!(p.motor_time_constant, FAN.motor_time_constant);
        assert_eq!(p.rotor_speed_max, FAN.rotor_speed_max);
        assert_eq!(p.gravity, FAN.gravity);
        // 25°, which the plant gives to four digits
        assert!(rounds_to(p.vane_limit, FAN.vane_limit, 0.5e-4));
        assert!(rounds_to(hover_speed(), u.trim_rotor_speed, 0.5));
    }

    /// The defaults give them to two digits: within 1 % of these hover values (0.0645,
    /// 0.0889, 8.84e-5 for 0.065, 0.089, 8.9e-5).
    #[test]
    fn the_feed_forward_gains_are_the_hovers() {
        let v_ad = FAN.duct_velocity_gain() * hover_speed();
        let lift_per_rad = FAN.vane_force_factor() * FAN.vane_lift_slope * v_ad * v_ad;
        let (p, _) = defaults();
        let derived = [
            // the inlet's momentum drag ρ S_d v_ad |z_m| per m/s, cancelled by the vane pair
            (
                "momentum_drag_compensation",
                p.momentum_drag_compensation,
                FAN.air_density * FAN.duct_area * v_ad * -FAN.inlet_z / pair_moment_per_rad(),
            ),
            // the rotor's gyroscopic couple I_th ω_hover per rad/s
            (
                "gyro_decoupling",
                p.gyro_decoupling,
                FAN.rotor_inertia * hover_speed() / pair_moment_per_rad(),
            ),
            // the spin-up's reaction I_th per rad/s², cancelled by the four vanes' yaw moment
            (
                "spin_up_compensation",
                p.spin_up_compensation,
                FAN.rotor_inertia / (4.0 * lift_per_rad * FAN.vane_arm),
            ),
        ];
        for (name, default, hover) in derived {
            assert!(
                ((default - hover) / hover).abs() < 0.01,
                "{name}: {default} vs {hover}"
            );
        }
    }
}

#[cfg(test)]
mod me_tests {
    use super::*;
    use crate::blocks::controller::checks;
    use crate::fmi::Model;

    /// Hover near the commands (nothing saturates in 2 s): every state moves.
    const OFF_TRIM: [(&str, f64); 13] = [
        ("phi_cmd", 0.02),
        ("theta_cmd", -0.03),
        ("psi_cmd", 0.4),
        ("h_cmd", 10.2),
        ("phi", 0.01),
        ("theta", -0.01),
        ("psi", 0.38),
        ("p", 0.02),
        ("h", 10.0),
        ("vel_d", -0.05),
        ("vt", 2.0),
        ("alpha", 0.1),
        ("trim_rotor_speed", 1032.0),
    ];

    #[test]
    fn model_exchange_is_the_continuous_limit_of_the_co_simulation_step() {
        // the rotor starts at the speed the law wants (the rate limit, off in ME, idle)
        let mut values = Values::start(Variables::ALL);
        for (name, v) in OFF_TRIM {
            values.set_real(INFO.variable(name).unwrap().0 as u32, v);
        }
        let mut me = VtolAttitude::new();
        me.initialize(0.0, &mut values, &Log::silent()).unwrap();
        me.compute_outputs(0.0, &mut values).unwrap();
        let wanted = values.real(VARIABLES.outputs.vr(Outputs::rotor_speed_cmd));
        let mut inputs = OFF_TRIM.to_vec();
        inputs.push(("rotor_speed", wanted));
        let worst = checks::continuous_limit::<State>(&[], &inputs, &[], 2.0, 1e-5, 1e-3);
        println!("2 s, CS in steps of 10 us against RK4 of ME in 1 ms: {worst:.1e}");
        assert!(worst < 1e-5, "{worst}");
        assert!(
            checks::continuous_limit::<State>(&[], &inputs, &[], 2.0, 2e-2, 1e-3) > 10.0 * worst
        );
    }

    #[test]
    fn the_directional_derivatives_are_exact_and_the_structure_holds_every_partial() {
        let (x, u) = GENERIC;
        let worst = checks::largest_jacobian_difference(&State::default(), &x, &u);
        assert!(worst < 1e-6, "{worst}");
        let points: Vec<_> = (1..20)
            .map(|k| {
                let s = |i: usize| ((k * 7 + i * 13) as f64 * 0.37).sin();
                (
                    std::array::from_fn(|i| x[i] * (1.0 + 0.2 * s(i))),
                    std::array::from_fn(|i| u[i] + 0.02 * s(i + NX) * u[i].abs().max(1.0)),
                )
            })
            .collect();
        checks::assert_structure_holds(&State::default(), &points);
    }
}
