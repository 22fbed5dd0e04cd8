//! F16.fmu: the F-16 plant behind the FMI layer. Variables per `docs/interfaces.md`, SI units;
//! the airframe, servos and engine integrated together with RK4 at `solver_step`.

use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::LazyLock;

use nalgebra::{Quaternion, Vector3};

use super::dynamics::{self, Airframe, Controls, State, StateDerivative};
use super::state_space::{self, Aircraft, NU, NX, NY};
use super::trim::{self, TrimKind, TrimRequest};
use crate::fmi::directional::{PlantModel, StateSpaceMap};
use crate::fmi::log::Severity;
use crate::fmi::{Log, Model, ModelInfo, Values};
use crate::math::attitude::Euler;
use crate::math::control::Servo;
use crate::math::rigid_body::{
    body_from_states, body_velocity, Integrated, PlantState, RigidBody, RigidBodyOutputs,
    RigidBodyRates, WindInput, BODY_STATES, SAVED_BODY_LEN,
};
use crate::models::model_exchange::{self as me, RigidBodyDerivatives, RigidBodyStates};
use crate::{model_variables, variables};

const DEG: f64 = PI / 180.0;
const FT: f64 = 0.3048;

/// The wind inputs: what the air data, the thrust (through the Mach number) and the load
/// factor depend on directly in Model Exchange.
const AIR: &[&str] = &["wind_n", "wind_e", "wind_d"];

/// Above this altitude the book's atmosphere has no density left (tfac = 1 − 0.703e-5 h ft
/// reaches 0 at 43.4 km).
const MAX_ALTITUDE: f64 = 43_000.0;
/// The equations divide by the airspeed; below this the model is not defined.
const MIN_AIRSPEED: f64 = 1.0;

variables! {
    /// The airframe, the initialization, the servos and the solver (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Parameters {
        /// Centre-of-gravity position, fraction of the mean aerodynamic chord (the book's data:
        /// trims at 0.30, 0.35, 0.38)
        xcg: f64 = parameter("1", 0.35).range(0.1, 0.6),
        /// Initialization: 0 start from the _0 state; 1 wings-level steady flight at trim_gamma; 2
        /// coordinated turn at trim_turn_rate; 3 pull-up at trim_pitch_rate
        trim_mode: i32 = integer_parameter(1).range(0.0, 3.0),
        /// Flight-path angle of the trim (modes 1-3)
        trim_gamma: f64 = parameter("rad", 0.0).range(-FRAC_PI_2, FRAC_PI_2),
        /// Turn rate (heading rate) of the coordinated-turn trim (mode 2)
        trim_turn_rate: f64 = parameter("rad/s", 0.0),
        /// Pitch rate of the pull-up trim (mode 3)
        trim_pitch_rate: f64 = parameter("rad/s", 0.0),
        /// Initial true airspeed (kept by every trim mode)
        vt_0: f64 = parameter("m/s", 502.0 * FT).range(MIN_AIRSPEED, 1000.0),
        /// Initial angle of attack (trim_mode 0)
        alpha_0: f64 = parameter("rad", 0.0).range(-PI, PI),
        /// Initial sideslip angle (trim_mode 0)
        beta_0: f64 = parameter("rad", 0.0).range(-FRAC_PI_2, FRAC_PI_2),
        /// Initial roll angle (trim_mode 0)
        phi_0: f64 = parameter("rad", 0.0).range(-PI, PI),
        /// Initial pitch angle (trim_mode 0)
        theta_0: f64 = parameter("rad", 0.0).range(-FRAC_PI_2, FRAC_PI_2),
        /// Initial heading (kept by every trim mode)
        psi_0: f64 = parameter("rad", 0.0).range(-2.0 * PI, 2.0 * PI),
        /// Initial roll rate (trim_mode 0)
        p_0: f64 = parameter("rad/s", 0.0),
        /// Initial pitch rate (trim_mode 0)
        q_0: f64 = parameter("rad/s", 0.0),
        /// Initial yaw rate (trim_mode 0)
        r_0: f64 = parameter("rad/s", 0.0),
        /// Initial position north
        pos_n_0: f64 = parameter("m", 0.0),
        /// Initial position east
        pos_e_0: f64 = parameter("m", 0.0),
        /// Initial altitude above sea level (positive up)
        h_0: f64 = parameter("m", 0.0).range(-1000.0, MAX_ALTITUDE),
        /// Initial engine power, percent (trim_mode 0)
        power_0: f64 = parameter("%", 0.0).range(0.0, 100.0),
        /// true: first-order servos with position and rate limits; false: the commands are the
        /// deflections
        actuators: bool = boolean_parameter(true),
        /// Elevator servo reciprocal time constant
        elevator_bandwidth: f64 = parameter("1/s", 20.2).range(1e-3, f64::INFINITY),
        /// Elevator deflection limit, +-
        elevator_limit: f64 = parameter("rad", 25.0 * DEG).range(0.0, FRAC_PI_2),
        /// Elevator rate limit, +-
        elevator_rate_limit: f64 = parameter("rad/s", 60.0 * DEG).range(1e-6, f64::INFINITY),
        /// Aileron servo reciprocal time constant
        aileron_bandwidth: f64 = parameter("1/s", 20.2).range(1e-3, f64::INFINITY),
        /// Aileron deflection limit, +-
        aileron_limit: f64 = parameter("rad", 21.5 * DEG).range(0.0, FRAC_PI_2),
        /// Aileron rate limit, +-
        aileron_rate_limit: f64 = parameter("rad/s", 80.0 * DEG).range(1e-6, f64::INFINITY),
        /// Rudder servo reciprocal time constant
        rudder_bandwidth: f64 = parameter("1/s", 20.2).range(1e-3, f64::INFINITY),
        /// Rudder deflection limit, +-
        rudder_limit: f64 = parameter("rad", 30.0 * DEG).range(0.0, FRAC_PI_2),
        /// Rudder rate limit, +-
        rudder_rate_limit: f64 = parameter("rad/s", 120.0 * DEG).range(1e-6, f64::INFINITY),
        /// Largest internal RK4 step; each communication step is split into equal steps no longer
        /// than this
        solver_step: f64 = parameter("s", 0.005).range(1e-5, 0.05),
    }

    /// The commands, held over a communication step.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Inputs {
        /// Throttle command, 0..1 (saturated to 0..1)
        throttle_cmd: f64 = input("1", 0.0),
        /// Elevator command, + nose down (saturated by the servo)
        elevator_cmd: f64 = input("rad", 0.0),
        /// Aileron command, + roll left (saturated by the servo)
        aileron_cmd: f64 = input("rad", 0.0),
        /// Rudder command, + yaw left (saturated by the servo)
        rudder_cmd: f64 = input("rad", 0.0),
    }

    /// What the F-16 computes beside its rigid body's outputs.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Mach number
        mach: f64 = output("1").depends_on(AIR),
        /// Dynamic pressure
        qbar: f64 = output("Pa").depends_on(AIR),
        /// Normal load factor -az/g (1 in level flight)
        nz: f64 = output("1").depends_on(AIR),
        /// Engine power, percent (a continuous state, nominal 100 %)
        power: f64 = output("%").nominal(100.0),
        /// Engine thrust along body x
        thrust: f64 = output("N").depends_on(AIR),
        /// Elevator deflection
        elevator: f64 = output("rad"),
        /// Aileron deflection
        aileron: f64 = output("rad"),
        /// Rudder deflection
        rudder: f64 = output("rad"),
    }

    /// The trim's controls, fixed at initialization.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrimOutputs {
        /// Trim throttle (with trim_mode 0: the throttle_cmd start value); may exceed 1 where the
        /// trim needs more than full throttle
        trim_throttle: f64 = discrete_output("1"),
        /// Trim elevator (with trim_mode 0: the elevator_cmd start value)
        trim_elevator: f64 = discrete_output("rad"),
        /// Trim aileron (with trim_mode 0: the aileron_cmd start value)
        trim_aileron: f64 = discrete_output("rad"),
        /// Trim rudder (with trim_mode 0: the rudder_cmd start value)
        trim_rudder: f64 = discrete_output("rad"),
    }

    /// The servos' positions, continuous states (with actuators off: the saturated trim
    /// deflections, unused; the deflections are then the outputs elevator, aileron, rudder).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct ServoStates {
        /// Elevator servo position (continuous state)
        elevator_servo: f64 = state("rad"),
        /// Aileron servo position (continuous state)
        aileron_servo: f64 = state("rad"),
        /// Rudder servo position (continuous state)
        rudder_servo: f64 = state("rad"),
    }

    /// The derivatives of the F-16's own continuous states, after the rigid body's 13.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct F16Derivatives {
        /// Rate of the engine power
        der_power: f64 = derivative("der(power)", "%/s"),
        /// Rate of the elevator servo
        der_elevator_servo: f64 = derivative("der(elevator_servo)", "rad/s"),
        /// Rate of the aileron servo
        der_aileron_servo: f64 = derivative("der(aileron_servo)", "rad/s"),
        /// Rate of the rudder servo
        der_rudder_servo: f64 = derivative("der(rudder_servo)", "rad/s"),
    }
}

model_variables! {
    /// F16's variables, in value-reference order.
    pub const VARIABLES: Variables {
        parameters: Parameters,
        inputs: Inputs,
        wind: WindInput,
        body: RigidBodyOutputs,
        outputs: Outputs,
        trim: TrimOutputs,
        // Model Exchange's states and derivatives, last: the value references before them
        // are those of the Co-Simulation-only FMU.
        body_states: RigidBodyStates,
        servos: ServoStates,
        body_derivatives: RigidBodyDerivatives,
        derivatives: F16Derivatives,
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "F16",
    "Stevens & Lewis F-16 6-DOF nonlinear plant (NASA TP-1538 data) with servos, engine power lag, standard atmosphere, wind input and trim at initialization",
    Variables::ALL,
    (0.0, 60.0, 0.01),
)
.with_model_exchange()
.with_directional_derivative()
.with_dependencies(|| STATE_SPACE.dependencies(&state_space::structure()));

/// The aircraft's state: the airframe (rigid body and engine) and the surface deflections.
#[derive(Clone, Copy, Debug, PartialEq)]
struct AircraftState {
    airframe: State,
    /// Elevator, aileron, rudder deflections, rad.
    surfaces: Vector3<f64>,
}

#[derive(Clone, Copy)]
struct AircraftRates {
    airframe: StateDerivative,
    surfaces: Vector3<f64>,
}

impl std::ops::Add for AircraftRates {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        AircraftRates {
            airframe: StateDerivative {
                body: self.airframe.body + o.airframe.body,
                power: self.airframe.power + o.airframe.power,
            },
            surfaces: self.surfaces + o.surfaces,
        }
    }
}

impl std::ops::Mul<f64> for AircraftRates {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        AircraftRates {
            airframe: StateDerivative {
                body: self.airframe.body * k,
                power: self.airframe.power * k,
            },
            surfaces: self.surfaces * k,
        }
    }
}

impl PlantState for AircraftState {
    type Rates = AircraftRates;
    fn body(&self) -> &RigidBody {
        &self.airframe.body
    }
    fn body_mut(&mut self) -> &mut RigidBody {
        &mut self.airframe.body
    }
    fn body_rates(rates: &AircraftRates) -> &RigidBodyRates {
        &rates.airframe.body
    }
    fn body_rates_mut(rates: &mut AircraftRates) -> &mut RigidBodyRates {
        &mut rates.airframe.body
    }
    #[inline]
    fn advanced_with(&self, body: RigidBody, d: &AircraftRates, h: f64) -> Self {
        AircraftState {
            airframe: State {
                body,
                power: self.airframe.power + d.airframe.power * h,
            },
            surfaces: self.surfaces + d.surfaces * h,
        }
    }
}

/// What stays fixed after initialization.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Config {
    /// The plant: airframe and servos.
    aircraft: Aircraft,
    solver_step: f64,
}

/// Commands held over a communication step.
#[derive(Clone, Copy, Debug)]
struct Commands {
    throttle: f64,
    surfaces: Vector3<f64>,
    wind_ned: Vector3<f64>,
}

impl Config {
    fn from(p: &Parameters) -> Self {
        let aircraft = Aircraft {
            airframe: Airframe::new(p.xcg),
            actuators: p.actuators,
            servos: [
                Servo {
                    bandwidth: p.elevator_bandwidth,
                    limit: p.elevator_limit,
                    rate_limit: p.elevator_rate_limit,
                },
                Servo {
                    bandwidth: p.aileron_bandwidth,
                    limit: p.aileron_limit,
                    rate_limit: p.aileron_rate_limit,
                },
                Servo {
                    bandwidth: p.rudder_bandwidth,
                    limit: p.rudder_limit,
                    rate_limit: p.rudder_rate_limit,
                },
            ],
        };
        Config {
            aircraft,
            solver_step: p.solver_step,
        }
    }

    /// The deflections the airframe sees: the servo states, or the saturated commands.
    fn deflections(&self, x: &AircraftState, u: &Commands) -> Vector3<f64> {
        if self.aircraft.actuators {
            x.surfaces
        } else {
            Vector3::from_fn(|i, _| self.aircraft.servos[i].saturate(u.surfaces[i]))
        }
    }

    fn controls(&self, x: &AircraftState, u: &Commands) -> Controls {
        let d = self.deflections(x, u);
        Controls {
            throttle: u.throttle,
            elevator: d.x,
            aileron: d.y,
            rudder: d.z,
        }
    }

    /// The plant's derivative: airframe, and servos when they are on.
    fn derivative(&self, x: &AircraftState, u: &Commands) -> AircraftRates {
        let controls = self.controls(x, u);
        let airframe =
            dynamics::evaluate(&x.airframe, &controls, &u.wind_ned, &self.aircraft.airframe)
                .derivative;
        AircraftRates {
            airframe,
            surfaces: self.surface_rates(x, u),
        }
    }

    /// The servos' rates (zero with the actuators off).
    fn surface_rates(&self, x: &AircraftState, u: &Commands) -> Vector3<f64> {
        if self.aircraft.actuators {
            Vector3::from_fn(|i, _| self.aircraft.servos[i].rate(x.surfaces[i], u.surfaces[i]))
        } else {
            Vector3::zeros()
        }
    }
}

impl Commands {
    fn read(values: &Values) -> Self {
        let u = VARIABLES.inputs.read(values);
        Commands {
            // Saturated here, at the boundary: the book model itself does not clamp.
            throttle: u.throttle_cmd.clamp(0.0, 1.0),
            surfaces: Vector3::new(u.elevator_cmd, u.aileron_cmd, u.rudder_cmd),
            wind_ned: VARIABLES.wind.read(values).ned(),
        }
    }
}

/// Where every initialization starts: `pos_n_0`, `pos_e_0`, `h_0`.
fn initial_position(p: &Parameters) -> Vector3<f64> {
    Vector3::new(p.pos_n_0, p.pos_e_0, -p.h_0)
}

#[derive(Clone, Debug)]
pub struct F16 {
    config: Config,
    state: Integrated<AircraftState>,
    /// The attitude quaternion as Model Exchange's integrator carries it (see
    /// `crate::models::model_exchange`); in Co-Simulation the unit attitude.
    quaternion: Quaternion<f64>,
}

impl F16 {
    /// Refuses a state the model cannot continue from, naming what is wrong.
    fn check(&self, x: &Integrated<AircraftState>, wind_ned: &Vector3<f64>) -> Result<(), String> {
        let s = &x.state;
        let finite = x.body_is_finite()
            && s.surfaces.iter().all(|v| v.is_finite())
            && s.airframe.power.is_finite();
        if !finite {
            return Err("the state is no longer finite (the aircraft diverged)".into());
        }
        let body = &s.airframe.body;
        let vt = body.air_velocity(wind_ned).norm();
        if vt < MIN_AIRSPEED {
            return Err(format!(
                "airspeed {vt:.3} m/s: the F-16 model is defined only above {MIN_AIRSPEED} m/s"
            ));
        }
        let h = body.altitude();
        if h > MAX_ALTITUDE {
            return Err(format!(
                "altitude {h:.0} m is above the model's atmosphere ({MAX_ALTITUDE} m)"
            ));
        }
        Ok(())
    }

    /// The initial state from the `_0` parameters (trim_mode 0).
    fn initial_state(p: &Parameters, wind_ned: &Vector3<f64>) -> State {
        let attitude = Euler::new(p.phi_0, p.theta_0, p.psi_0).to_quaternion();
        let v_air = body_velocity(p.vt_0, p.alpha_0, p.beta_0);
        State {
            body: RigidBody {
                pos_ned: initial_position(p),
                vel_body: v_air + attitude.inverse() * wind_ned,
                attitude,
                omega: Vector3::new(p.p_0, p.q_0, p.r_0),
            },
            power: p.power_0,
        }
    }

    fn trimmed_state(
        p: &Parameters,
        config: &Config,
        wind_ned: &Vector3<f64>,
        log: &Log,
    ) -> Result<(State, Controls), String> {
        let (kind, name) = match p.trim_mode {
            1 => (TrimKind::WingsLevel, "wings-level"),
            2 => (
                TrimKind::Turn {
                    turn_rate: p.trim_turn_rate,
                },
                "coordinated turn",
            ),
            _ => (
                TrimKind::PullUp {
                    pitch_rate: p.trim_pitch_rate,
                },
                "pull-up",
            ),
        };
        let request = TrimRequest {
            vt: p.vt_0,
            altitude: p.h_0,
            gamma: p.trim_gamma,
            psi: p.psi_0,
            kind,
        };
        let t = trim::trim(&request, &config.aircraft.airframe)
            .map_err(|e| format!("{name} trim: {e}"))?;
        log.event(&format!(
            "{name} trim at {:.2} m/s, {:.0} m, gamma {:.3} deg: alpha {:.4} deg, beta {:.4} deg, throttle {:.5}, elevator {:.4} deg, aileron {:.4} deg, rudder {:.4} deg; residual {:.1e} after {} iterations",
            request.vt, request.altitude, request.gamma / DEG, t.alpha / DEG, t.beta / DEG, t.controls.throttle,
            t.controls.elevator / DEG, t.controls.aileron / DEG, t.controls.rudder / DEG, t.residual, t.iterations
        ));
        for outside in &t.outside_data {
            log.message(Severity::Warning, &format!("{name} trim: {outside}"));
        }
        if !(0.0..=1.0).contains(&t.controls.throttle) {
            log.message(Severity::Warning, &format!("the trim needs throttle {:.4}, outside 0..1: throttle_cmd is saturated, so the aircraft cannot hold this trim", t.controls.throttle));
        }
        let surfaces = [t.controls.elevator, t.controls.aileron, t.controls.rudder];
        for (servo, (deflection, surface)) in config
            .aircraft
            .servos
            .iter()
            .zip(surfaces.iter().zip(["elevator", "aileron", "rudder"]))
        {
            if deflection.abs() > servo.limit {
                log.message(
                    Severity::Warning,
                    &format!(
                        "the trim needs {surface} {:.3} deg, beyond its limit {:.3} deg",
                        deflection / DEG,
                        servo.limit / DEG
                    ),
                );
            }
        }
        let mut state = t.state;
        let body = &mut state.body;
        body.pos_ned = initial_position(p);
        body.vel_body += body.attitude.inverse() * wind_ned;
        Ok((state, t.controls))
    }
}

impl F16 {
    /// Integrates from `time` over `step` with the inputs in `values` held, in equal RK4
    /// steps no longer than `solver_step`; on `Err` the state is unchanged.
    pub fn advance(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let inputs = Commands::read(values);
        self.state = self.state.advanced(
            time,
            step,
            self.config.solver_step,
            |x| self.config.derivative(x, &inputs),
            |x| self.check(x, &inputs.wind_ned),
        )?;
        self.quaternion = *self.state.state.airframe.body.attitude.quaternion();
        Ok(())
    }
}

/// Where the variables sit in the state-space function of [`Aircraft`] (the states and
/// their derivatives, the inputs, the outputs).
static STATE_SPACE: LazyLock<StateSpaceMap> =
    LazyLock::new(|| StateSpaceMap::of::<Aircraft, NX, NU, NY>(&INFO));

impl Model for F16 {
    /// The rigid body's numbers, then the surfaces and the power.
    type Saved = Vec<f64>;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(Variables::ALL);
        let p = VARIABLES.parameters.read(&values);
        let inputs = Commands::read(&values);
        let airframe = Self::initial_state(&p, &inputs.wind_ned);
        F16 {
            config: Config::from(&p),
            state: Integrated::new(AircraftState {
                airframe,
                surfaces: Vector3::zeros(),
            }),
            quaternion: *airframe.body.attitude.quaternion(),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let p = VARIABLES.parameters.read(values);
        let u = VARIABLES.inputs.read(values);
        let config = Config::from(&p);
        let inputs = Commands::read(values);
        let (airframe, trim) = if p.trim_mode == 0 {
            let controls = Controls {
                throttle: u.throttle_cmd,
                elevator: u.elevator_cmd,
                aileron: u.aileron_cmd,
                rudder: u.rudder_cmd,
            };
            (Self::initial_state(&p, &inputs.wind_ned), controls)
        } else {
            Self::trimmed_state(&p, &config, &inputs.wind_ned, log)?
        };
        let surfaces = Vector3::from_fn(|i, _| {
            config.aircraft.servos[i].saturate([trim.elevator, trim.aileron, trim.rudder][i])
        });
        let state = Integrated::new(AircraftState { airframe, surfaces });
        let quaternion = *airframe.body.attitude.quaternion();
        let candidate = F16 {
            config,
            state,
            quaternion,
        };
        candidate.check(&state, &inputs.wind_ned)?;
        *self = candidate;
        let trim = TrimOutputs {
            trim_throttle: trim.throttle,
            trim_elevator: trim.elevator,
            trim_aileron: trim.aileron,
            trim_rudder: trim.rudder,
        };
        VARIABLES.trim.write(values, &trim);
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
        numbers.extend(x.surfaces.iter());
        numbers.push(x.airframe.power);
        numbers
    }

    fn load(&mut self, n: Vec<f64>, values: &Values) -> Result<(), String> {
        let config = Config::from(&VARIABLES.parameters.read(values));
        if n.len() != SAVED_BODY_LEN + 4 {
            return Err(format!(
                "the saved F-16 state holds {} numbers where {} were expected",
                n.len(),
                SAVED_BODY_LEN + 4
            ));
        }
        let (body, own) = n.split_at(SAVED_BODY_LEN);
        if own.iter().any(|v| !v.is_finite()) {
            return Err("the saved F-16 state holds a non-finite number".into());
        }
        let (body, quaternion) = me::load_body(body.try_into().expect("split at its length"))?;
        self.config = config;
        self.state = Integrated::new(AircraftState {
            airframe: State {
                body,
                power: own[3],
            },
            surfaces: Vector3::new(own[0], own[1], own[2]),
        });
        self.quaternion = quaternion;
        Ok(())
    }

    // Model Exchange: the state vector is the rigid body's 13 numbers, power and the servos
    // (see `ServoStates`), the derivative function the one RK4 integrates in Co-Simulation.

    fn check_model_exchange(&self, _values: &Values) -> Result<(), String> {
        if self.config.aircraft.actuators {
            return Ok(());
        }
        Err("actuators = false is not available in Model Exchange: without servos the deflections, and with them ax, ay, az and nz, would follow the commands directly, a feedthrough this FMU's model structure (shared with Co-Simulation, where no output follows an input at the same communication point) does not declare; use actuators = true (a bare airframe's model: the servo states' columns of the Jacobian)".into())
    }

    crate::plant_model_exchange!();
}

/// Model Exchange: the state vector is the rigid body's 13 numbers and the plant's own states,
/// the derivative function the one RK4 integrates in Co-Simulation.
impl PlantModel<NX, NU, NY> for F16 {
    type Plant = Aircraft;

    fn state_space() -> &'static StateSpaceMap {
        &STATE_SPACE
    }

    fn plant(&self) -> &Aircraft {
        &self.config.aircraft
    }

    fn state_vector(&self) -> [f64; NX] {
        let s = &self.state.state;
        state_space::state_vector(&s.airframe, &s.surfaces, &self.quaternion)
    }

    fn set_state_vector(&mut self, x: &[f64; NX]) -> Result<(), String> {
        me::check_attitude(x)?;
        let (body, quaternion) = body_from_states(x);
        let own = &x[BODY_STATES..];
        self.state = Integrated::new(AircraftState {
            airframe: State {
                body,
                power: own[0],
            },
            surfaces: Vector3::new(own[1], own[2], own[3]),
        });
        self.quaternion = quaternion;
        Ok(())
    }

    fn check_state(&self, values: &Values) -> Result<(), String> {
        self.check(&self.state, &VARIABLES.wind.read(values).ned())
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
