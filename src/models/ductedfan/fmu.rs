//! DuctedFan.fmu: the ducted-fan VTOL plant behind the FMI layer. Variables per
//! `docs/interfaces.md`, SI units; rigid body, rotor, vane servos and ground contact integrated
//! together with RK4 at `solver_step`.
//!
//! Every parameter has its unit but the body-drag coefficients, in m^0.7 s^-0.7 (FMI 2.0's
//! base units take integer exponents only), which their descriptions state.

use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::LazyLock;

use nalgebra::{Quaternion, Vector3, Vector4};

use super::dynamics::{self, Commands, Plant, State};
use super::params::{DuctedFanParams, Ground};
use super::state_space::{self, NU, NX, NY};
use super::trim::{self, HoverRequest};
use crate::fmi::directional::{PlantModel, StateSpaceMap};
use crate::fmi::log::Severity;
use crate::fmi::{Log, Model, ModelInfo, Values};
use crate::math::attitude::Euler;
use crate::math::rigid_body::{
    body_from_states, Integrated, RigidBody, RigidBodyOutputs, WindInput, BODY_STATES,
    SAVED_BODY_LEN,
};
use crate::models::model_exchange::{self as me, RigidBodyDerivatives, RigidBodyStates};
use crate::{model_variables, variables};

const INF: f64 = f64::INFINITY;
/// A hover trim farther than this from an equilibrium (m/s², rad/s²) is reported.
const TRIM_TOLERANCE: f64 = 1e-9;

variables! {
    /// How the flight starts, and the solver (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Initialization {
        /// Initialization: 0 start from the _0 state; 1 hover (level, at rest over the ground,
        /// rotor at the hover speed) at pos_n_0, pos_e_0, h_0, psi_0, or at rest on the legs if
        /// they reach the ground there
        trim_mode: i32 = integer_parameter(1).range(0.0, 1.0),
        /// Initial position north
        pos_n_0: f64 = parameter("m", 0.0),
        /// Initial position east
        pos_e_0: f64 = parameter("m", 0.0),
        /// Initial altitude of the c.g. (positive up); with trim_mode 1 and the legs at or below
        /// the ground, the rest height on the legs is used instead
        h_0: f64 = parameter("m", 0.0),
        /// Initial roll angle (trim_mode 0)
        phi_0: f64 = parameter("rad", 0.0).range(-PI, PI),
        /// Initial pitch angle (trim_mode 0)
        theta_0: f64 = parameter("rad", 0.0).range(-FRAC_PI_2, FRAC_PI_2),
        /// Initial heading (kept by trim_mode 1)
        psi_0: f64 = parameter("rad", 0.0).range(-2.0 * PI, 2.0 * PI),
        /// Initial body-x velocity relative to the air (trim_mode 0)
        u_0: f64 = parameter("m/s", 0.0),
        /// Initial body-y velocity relative to the air (trim_mode 0)
        v_0: f64 = parameter("m/s", 0.0),
        /// Initial body-z velocity relative to the air (trim_mode 0)
        w_0: f64 = parameter("m/s", 0.0),
        /// Initial roll rate (trim_mode 0)
        p_0: f64 = parameter("rad/s", 0.0),
        /// Initial pitch rate (trim_mode 0)
        q_0: f64 = parameter("rad/s", 0.0),
        /// Initial yaw rate (trim_mode 0)
        r_0: f64 = parameter("rad/s", 0.0),
        /// Initial rotor speed (trim_mode 0, and trim_mode 1 on the ground); at most
        /// rotor_speed_max
        rotor_speed_0: f64 = parameter("rad/s", 0.0).range(0.0, INF),
        /// Largest internal RK4 step; each communication step is split into equal steps no longer
        /// than this (the ground contact needs about 1 ms)
        solver_step: f64 = parameter("s", 0.001).range(1e-5, 0.01),
    }

    /// The commands, held over a communication step.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Inputs {
        /// Command of control vane 1 (at +y, lift +x), saturated by its servo
        vane1_cmd: f64 = input("rad", 0.0),
        /// Command of control vane 2 (at +x, lift -y), saturated by its servo
        vane2_cmd: f64 = input("rad", 0.0),
        /// Command of control vane 3 (at -y, lift -x), saturated by its servo
        vane3_cmd: f64 = input("rad", 0.0),
        /// Command of control vane 4 (at -x, lift +y), saturated by its servo
        vane4_cmd: f64 = input("rad", 0.0),
        /// Rotor speed command, saturated to 0..rotor_speed_max
        rotor_speed_cmd: f64 = input("rad/s", 0.0),
    }

    /// What the ducted fan computes beside its rigid body's outputs.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Deflection of control vane 1
        vane1: f64 = output("rad"),
        /// Deflection of control vane 2
        vane2: f64 = output("rad"),
        /// Deflection of control vane 3
        vane3: f64 = output("rad"),
        /// Deflection of control vane 4
        vane4: f64 = output("rad"),
        /// Rotor speed
        rotor_speed: f64 = output("rad/s"),
        /// Air velocity in the duct, v_ad = k_v rotor_speed
        duct_velocity: f64 = output("m/s"),
        /// Rotor thrust k_T rotor_speed^2, along body -z
        thrust: f64 = output("N"),
        /// Total normal force of the ground on the legs and the duct (0 in the air)
        ground_force: f64 = output("N"),
    }

    /// The hover trim, fixed at initialization.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrimOutputs {
        /// Hover rotor speed at the initial point (trim_mode 1, also when starting on the ground);
        /// with trim_mode 0 the rotor_speed_cmd start value
        trim_rotor_speed: f64 = discrete_output("rad/s"),
    }

    /// The derivatives of the ducted fan's own continuous states (the outputs rotor_speed and
    /// vane1..vane4), after the rigid body's 13.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct DuctedFanDerivatives {
        /// Rate of the rotor speed
        der_rotor_speed: f64 = derivative("der(rotor_speed)", "rad/s2"),
        /// Rate of vane 1
        der_vane1: f64 = derivative("der(vane1)", "rad/s"),
        /// Rate of vane 2
        der_vane2: f64 = derivative("der(vane2)", "rad/s"),
        /// Rate of vane 3
        der_vane3: f64 = derivative("der(vane3)", "rad/s"),
        /// Rate of vane 4
        der_vane4: f64 = derivative("der(vane4)", "rad/s"),
    }
}

model_variables! {
    /// DuctedFan's variables, in value-reference order.
    pub const VARIABLES: Variables {
        params: DuctedFanParams,
        ground: Ground,
        initialization: Initialization,
        inputs: Inputs,
        wind: WindInput,
        body: RigidBodyOutputs,
        outputs: Outputs,
        trim: TrimOutputs,
        // Model Exchange's states and derivatives, last: the value references before them
        // are those of the Co-Simulation-only FMU.
        body_states: RigidBodyStates,
        body_derivatives: RigidBodyDerivatives,
        derivatives: DuctedFanDerivatives,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "DuctedFan",
    "Ducted-fan VTOL plant of Yoshitani et al. (propeller at the top, fixed anti-torque vanes, four control vanes): vane lift and drag, body drag ~ V^1.3, momentum drag, rotor gyroscopics, motor and servo dynamics, ground contact, hover trim at initialization",
    Variables::ALL,
    (0.0, 15.0, 0.01),
)
.with_model_exchange()
.with_directional_derivative()
.with_dependencies(|| STATE_SPACE.dependencies(&state_space::structure()));

/// What stays fixed after initialization.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Config {
    plant: Plant,
    solver_step: f64,
}

impl Config {
    fn from(values: &Values) -> Self {
        let params = VARIABLES.params.read(values);
        let ground = VARIABLES.ground.read(values);
        Config {
            plant: Plant::new(params, ground),
            solver_step: VARIABLES.initialization.read(values).solver_step,
        }
    }
}

impl Commands {
    fn read(values: &Values) -> Self {
        let u = VARIABLES.inputs.read(values);
        Commands {
            vanes: Vector4::new(u.vane1_cmd, u.vane2_cmd, u.vane3_cmd, u.vane4_cmd),
            rotor_speed: u.rotor_speed_cmd,
            wind_ned: VARIABLES.wind.read(values).ned(),
        }
    }
}

/// Where every initialization starts: `pos_n_0`, `pos_e_0`, `h_0`.
fn initial_position(i: &Initialization) -> Vector3<f64> {
    Vector3::new(i.pos_n_0, i.pos_e_0, -i.h_0)
}

#[derive(Clone, Debug)]
pub struct DuctedFan {
    config: Config,
    state: Integrated<State>,
    /// The attitude quaternion as Model Exchange's integrator carries it (see
    /// `crate::models::model_exchange`); in Co-Simulation the unit attitude.
    quaternion: Quaternion<f64>,
}

impl DuctedFan {
    /// Refuses a state the model cannot continue from, naming what is wrong.
    fn check(&self, x: &Integrated<State>) -> Result<(), String> {
        let s = &x.state;
        let finite = x.body_is_finite()
            && s.vanes.iter().all(|v| v.is_finite())
            && s.rotor_speed.is_finite();
        if !finite {
            return Err("the state is no longer finite (the vehicle diverged)".into());
        }
        let g = &self.config.plant.ground;
        let below = s.body.altitude() - g.ground_height;
        if g.ground && below < 0.0 {
            return Err(format!(
                "the c.g. is {:.3} m below the ground surface (ground_height {} m): the vehicle went through the ground (too hard a landing for ground_stiffness, or a solver_step too long for the contact)",
                -below, g.ground_height
            ));
        }
        Ok(())
    }

    /// The initial state from the `_0` parameters (trim_mode 0).
    fn initial_state(i: &Initialization, config: &Config, u: &Commands) -> State {
        let attitude = Euler::new(i.phi_0, i.theta_0, i.psi_0).to_quaternion();
        let v_air = Vector3::new(i.u_0, i.v_0, i.w_0);
        State {
            body: RigidBody {
                pos_ned: initial_position(i),
                vel_body: v_air + attitude.inverse_transform_vector(&u.wind_ned),
                attitude,
                omega: Vector3::new(i.p_0, i.q_0, i.r_0),
            },
            rotor_speed: i.rotor_speed_0,
            vanes: u.vanes.map(|d| config.plant.servo.saturate(d)),
        }
    }

    fn hover_state(
        i: &Initialization,
        config: &Config,
        u: &Commands,
        log: &Log,
    ) -> Result<(State, f64), String> {
        let request = HoverRequest {
            pos_ned: initial_position(i),
            psi: i.psi_0,
            // The hover trim has its vanes neutral, whatever the commands are at
            // initialization (they move the vanes from there): the initial state does not
            // depend on how a master initializes a closed loop.
            vanes: Vector4::zeros(),
            rotor_speed_on_ground: i.rotor_speed_0,
            wind_ned: u.wind_ned,
        };
        let t = trim::hover(&request, &config.plant).map_err(|e| format!("hover trim: {e}"))?;
        let p = &config.plant.params;
        let rpm = t.rotor_speed * 30.0 / PI;
        if t.on_ground {
            log.event(&format!(
                "hover trim: on the ground at h = {:.4} m (ground_height {} m), each leg compressed {:.2} mm, rotor at {:.1} rad/s; the hover rotor speed here is {:.3} rad/s ({rpm:.0} rpm)",
                t.state.body.altitude(), config.plant.ground.ground_height, t.leg_compression * 1e3, t.state.rotor_speed, t.rotor_speed
            ));
        } else {
            log.event(&format!(
                "hover trim at h = {:.3} m: rotor speed {:.3} rad/s ({rpm:.0} rpm), thrust {:.4} N, duct velocity {:.3} m/s; residual {:.1e}",
                t.state.body.altitude(), t.rotor_speed, p.thrust_coefficient * t.rotor_speed.powi(2),
                config.plant.duct_velocity_gain * t.rotor_speed, t.residual
            ));
        }
        if t.rotor_speed > p.rotor_speed_max {
            log.message(Severity::Warning, &format!(
                "hovering needs rotor speed {:.1} rad/s, beyond rotor_speed_max {} rad/s: the vehicle cannot hold its altitude",
                t.rotor_speed, p.rotor_speed_max
            ));
        } else if !t.on_ground && t.residual > TRIM_TOLERANCE {
            log.message(Severity::Warning, &format!(
                "the level hover trim is not an equilibrium here (largest acceleration {:.3e}): a horizontal wind needs a tilt the trim does not solve for",
                t.residual
            ));
        }
        Ok((t.state, t.rotor_speed))
    }

    /// Integrates from `time` over `step` with the inputs in `values` held, in equal RK4
    /// steps no longer than `solver_step`; on `Err` the state is unchanged.
    pub fn advance(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let u = Commands::read(values);
        let plant = &self.config.plant;
        self.state = self.state.advanced(
            time,
            step,
            self.config.solver_step,
            |x| dynamics::evaluate(x, &u, plant).derivative,
            |x| self.check(x),
        )?;
        self.quaternion = *self.state.state.body.attitude.quaternion();
        Ok(())
    }
}

/// Where the variables sit in the state-space function of [`Plant`] (the states and
/// their derivatives, the inputs, the outputs).
static STATE_SPACE: LazyLock<StateSpaceMap> =
    LazyLock::new(|| StateSpaceMap::of::<Plant, NX, NU, NY>(&INFO));

impl Model for DuctedFan {
    /// The rigid body's numbers, then the vanes and the rotor speed.
    type Saved = Vec<f64>;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(Variables::ALL);
        let config = Config::from(&values);
        let initialization = VARIABLES.initialization.read(&values);
        let u = Commands::read(&values);
        let state = Self::initial_state(&initialization, &config, &u);
        DuctedFan {
            config,
            state: Integrated::new(state),
            quaternion: *state.body.attitude.quaternion(),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let config = Config::from(values);
        let i = VARIABLES.initialization.read(values);
        let inputs = VARIABLES.inputs.read(values);
        let u = Commands::read(values);
        let p = &config.plant.params;
        if i.rotor_speed_0 > p.rotor_speed_max {
            return Err(format!(
                "rotor_speed_0 = {} rad/s is above rotor_speed_max = {} rad/s",
                i.rotor_speed_0, p.rotor_speed_max
            ));
        }
        let (state, trim_rotor_speed) = if i.trim_mode == 0 {
            (Self::initial_state(&i, &config, &u), inputs.rotor_speed_cmd)
        } else {
            Self::hover_state(&i, &config, &u, log)?
        };
        let candidate = DuctedFan {
            config,
            state: Integrated::new(state),
            quaternion: *state.body.attitude.quaternion(),
        };
        candidate
            .check(&candidate.state)
            .map_err(|m| format!("the initial state: {m}"))?;
        *self = candidate;
        VARIABLES
            .trim
            .write(values, &TrimOutputs { trim_rotor_speed });
        self.write_plant_outputs(values);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.advance(time, step, values)?;
        self.write_plant_outputs(values);
        Ok(())
    }

    fn save(&self) -> Vec<f64> {
        let x = &self.state.state;
        let mut numbers = me::save_body(&self.state, &self.quaternion).to_vec();
        numbers.extend(x.vanes.iter());
        numbers.push(x.rotor_speed);
        numbers
    }

    fn load(&mut self, n: Vec<f64>, values: &Values) -> Result<(), String> {
        let config = Config::from(values);
        if n.len() != SAVED_BODY_LEN + 5 {
            return Err(format!(
                "the saved ducted-fan state holds {} numbers where {} were expected",
                n.len(),
                SAVED_BODY_LEN + 5
            ));
        }
        let (body, own) = n.split_at(SAVED_BODY_LEN);
        if own.iter().any(|v| !v.is_finite()) {
            return Err("the saved ducted-fan state holds a non-finite number".into());
        }
        let (body, quaternion) = me::load_body(body.try_into().expect("split at its length"))?;
        let rotor_speed = own[4];
        if rotor_speed < 0.0 {
            return Err(format!(
                "the saved rotor speed {rotor_speed} rad/s is negative"
            ));
        }
        self.config = config;
        self.state = Integrated::new(State {
            body,
            vanes: Vector4::new(own[0], own[1], own[2], own[3]),
            rotor_speed,
        });
        self.quaternion = quaternion;
        Ok(())
    }

    // Model Exchange: the state vector is the rigid body's 13 numbers, the rotor speed and the
    // vanes, the derivative function the one RK4 integrates in Co-Simulation.

    crate::plant_model_exchange!();
}

/// Model Exchange: the state vector is the rigid body's 13 numbers and the plant's own states,
/// the derivative function the one RK4 integrates in Co-Simulation.
impl PlantModel<NX, NU, NY> for DuctedFan {
    type Plant = Plant;

    fn state_space() -> &'static StateSpaceMap {
        &STATE_SPACE
    }

    fn plant(&self) -> &Plant {
        &self.config.plant
    }

    fn state_vector(&self) -> [f64; NX] {
        state_space::state_vector(&self.state.state, &self.quaternion)
    }

    fn set_state_vector(&mut self, x: &[f64; NX]) -> Result<(), String> {
        me::check_attitude(x)?;
        let (body, quaternion) = body_from_states(x);
        let own = &x[BODY_STATES..];
        self.state = Integrated::new(State {
            body,
            rotor_speed: own[0],
            vanes: Vector4::new(own[1], own[2], own[3], own[4]),
        });
        self.quaternion = quaternion;
        Ok(())
    }

    fn check_state(&self, _values: &Values) -> Result<(), String> {
        self.check(&self.state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_vector_is_the_declared_states_in_order() {
        // the map checks the names of the declared continuous states against the plant's
        LazyLock::force(&STATE_SPACE);
    }
}
