//! F16.fmu: the F-16 plant behind the FMI layer. Variables per `INTERFACES.md`, SI units;
//! the airframe, servos and engine integrated together with RK4 at `solver_step`.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;

use super::dynamics::{self, Airframe, Controls, State, StateDerivative};
use super::trim::{self, TrimKind, TrimRequest};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::log::Severity;
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::math::attitude::Euler;
use crate::math::control::Servo;
use crate::math::rigid_body::{
    self, body_velocity, Integrated, PlantState, RigidBody, RigidBodyRates, SAVED_BODY_LEN,
};
use crate::math::rk4::substeps;
use crate::model_variables;

const DEG: f64 = PI / 180.0;
const FT: f64 = 0.3048;

/// Above this altitude the book's atmosphere has no density left (tfac = 1 − 0.703e-5 h ft
/// reaches 0 at 43.4 km).
const MAX_ALTITUDE: f64 = 43_000.0;
/// The equations divide by the airspeed; below this the model is not defined.
const MIN_AIRSPEED: f64 = 1.0;

model_variables! {
    pub enum V {
        // Parameters
        Xcg = Variable::parameter("xcg", "1", 0.35, "Centre-of-gravity position, fraction of the mean aerodynamic chord (the book's data: trims at 0.30, 0.35, 0.38)").range(0.1, 0.6),
        TrimMode = Variable::integer_parameter("trim_mode", 1, "Initialization: 0 start from the _0 state; 1 wings-level steady flight at trim_gamma; 2 coordinated turn at trim_turn_rate; 3 pull-up at trim_pitch_rate").range(0.0, 3.0),
        TrimGamma = Variable::parameter("trim_gamma", "rad", 0.0, "Flight-path angle of the trim (modes 1-3)").range(-FRAC_PI_2, FRAC_PI_2),
        TrimTurnRate = Variable::parameter("trim_turn_rate", "rad/s", 0.0, "Turn rate (heading rate) of the coordinated-turn trim (mode 2)"),
        TrimPitchRate = Variable::parameter("trim_pitch_rate", "rad/s", 0.0, "Pitch rate of the pull-up trim (mode 3)"),
        Vt0 = Variable::parameter("vt_0", "m/s", 502.0 * FT, "Initial true airspeed (kept by every trim mode)").range(MIN_AIRSPEED, 1000.0),
        Alpha0 = Variable::parameter("alpha_0", "rad", 0.0, "Initial angle of attack (trim_mode 0)").range(-PI, PI),
        Beta0 = Variable::parameter("beta_0", "rad", 0.0, "Initial sideslip angle (trim_mode 0)").range(-FRAC_PI_2, FRAC_PI_2),
        Phi0 = Variable::parameter("phi_0", "rad", 0.0, "Initial roll angle (trim_mode 0)").range(-PI, PI),
        Theta0 = Variable::parameter("theta_0", "rad", 0.0, "Initial pitch angle (trim_mode 0)").range(-FRAC_PI_2, FRAC_PI_2),
        Psi0 = Variable::parameter("psi_0", "rad", 0.0, "Initial heading (kept by every trim mode)").range(-2.0 * PI, 2.0 * PI),
        P0 = Variable::parameter("p_0", "rad/s", 0.0, "Initial roll rate (trim_mode 0)"),
        Q0 = Variable::parameter("q_0", "rad/s", 0.0, "Initial pitch rate (trim_mode 0)"),
        R0 = Variable::parameter("r_0", "rad/s", 0.0, "Initial yaw rate (trim_mode 0)"),
        PosN0 = Variable::parameter("pos_n_0", "m", 0.0, "Initial position north"),
        PosE0 = Variable::parameter("pos_e_0", "m", 0.0, "Initial position east"),
        H0 = Variable::parameter("h_0", "m", 0.0, "Initial altitude above sea level (positive up)").range(-1000.0, MAX_ALTITUDE),
        Power0 = Variable::parameter("power_0", "%", 0.0, "Initial engine power, percent (trim_mode 0)").range(0.0, 100.0),
        Actuators = Variable::boolean_parameter("actuators", true, "true: first-order servos with position and rate limits; false: the commands are the deflections"),
        ElevatorBandwidth = Variable::parameter("elevator_bandwidth", "1/s", 20.2, "Elevator servo reciprocal time constant").range(1e-3, f64::INFINITY),
        ElevatorLimit = Variable::parameter("elevator_limit", "rad", 25.0 * DEG, "Elevator deflection limit, +-").range(0.0, FRAC_PI_2),
        ElevatorRateLimit = Variable::parameter("elevator_rate_limit", "rad/s", 60.0 * DEG, "Elevator rate limit, +-").range(1e-6, f64::INFINITY),
        AileronBandwidth = Variable::parameter("aileron_bandwidth", "1/s", 20.2, "Aileron servo reciprocal time constant").range(1e-3, f64::INFINITY),
        AileronLimit = Variable::parameter("aileron_limit", "rad", 21.5 * DEG, "Aileron deflection limit, +-").range(0.0, FRAC_PI_2),
        AileronRateLimit = Variable::parameter("aileron_rate_limit", "rad/s", 80.0 * DEG, "Aileron rate limit, +-").range(1e-6, f64::INFINITY),
        RudderBandwidth = Variable::parameter("rudder_bandwidth", "1/s", 20.2, "Rudder servo reciprocal time constant").range(1e-3, f64::INFINITY),
        RudderLimit = Variable::parameter("rudder_limit", "rad", 30.0 * DEG, "Rudder deflection limit, +-").range(0.0, FRAC_PI_2),
        RudderRateLimit = Variable::parameter("rudder_rate_limit", "rad/s", 120.0 * DEG, "Rudder rate limit, +-").range(1e-6, f64::INFINITY),
        SolverStep = Variable::parameter("solver_step", "s", 0.005, "Largest internal RK4 step; each communication step is split into equal steps no longer than this").range(1e-5, 0.05),
        // Inputs
        ThrottleCmd = Variable::input("throttle_cmd", "1", 0.0, "Throttle command, 0..1 (saturated to 0..1)"),
        ElevatorCmd = Variable::input("elevator_cmd", "rad", 0.0, "Elevator command, + nose down (saturated by the servo)"),
        AileronCmd = Variable::input("aileron_cmd", "rad", 0.0, "Aileron command, + roll left (saturated by the servo)"),
        RudderCmd = Variable::input("rudder_cmd", "rad", 0.0, "Rudder command, + yaw left (saturated by the servo)"),
        WindN = Variable::input("wind_n", "m/s", 0.0, "Velocity of the air mass over the ground, north (a wind from the north is negative)"),
        WindE = Variable::input("wind_e", "m/s", 0.0, "Velocity of the air mass over the ground, east"),
        WindD = Variable::input("wind_d", "m/s", 0.0, "Velocity of the air mass over the ground, down"),
        // Outputs
        Vt = Variable::output("vt", "m/s", "True airspeed"),
        Alpha = Variable::output("alpha", "rad", "Angle of attack"),
        Beta = Variable::output("beta", "rad", "Sideslip angle"),
        Phi = Variable::output("phi", "rad", "Roll angle (3-2-1 Euler)"),
        Theta = Variable::output("theta", "rad", "Pitch angle (3-2-1 Euler)"),
        Psi = Variable::output("psi", "rad", "Heading (3-2-1 Euler), in (-pi, pi]"),
        P = Variable::output("p", "rad/s", "Roll rate, body x"),
        Q = Variable::output("q", "rad/s", "Pitch rate, body y"),
        R = Variable::output("r", "rad/s", "Yaw rate, body z"),
        PosN = Variable::output("pos_n", "m", "Position north"),
        PosE = Variable::output("pos_e", "m", "Position east"),
        H = Variable::output("h", "m", "Altitude (positive up)"),
        VelN = Variable::output("vel_n", "m/s", "Ground velocity north"),
        VelE = Variable::output("vel_e", "m/s", "Ground velocity east"),
        VelD = Variable::output("vel_d", "m/s", "Ground velocity down"),
        U = Variable::output("u", "m/s", "Body-x velocity relative to the air"),
        Vb = Variable::output("v", "m/s", "Body-y velocity relative to the air"),
        W = Variable::output("w", "m/s", "Body-z velocity relative to the air"),
        Ax = Variable::output("ax", "m/s2", "Specific force at the c.g., body x (accelerometer)"),
        Ay = Variable::output("ay", "m/s2", "Specific force at the c.g., body y (accelerometer)"),
        Az = Variable::output("az", "m/s2", "Specific force at the c.g., body z (accelerometer; -g in level flight)"),
        Mach = Variable::output("mach", "1", "Mach number"),
        Qbar = Variable::output("qbar", "Pa", "Dynamic pressure"),
        Nz = Variable::output("nz", "1", "Normal load factor -az/g (1 in level flight)"),
        Power = Variable::output("power", "%", "Engine power, percent"),
        Thrust = Variable::output("thrust", "N", "Engine thrust along body x"),
        Elevator = Variable::output("elevator", "rad", "Elevator deflection"),
        Aileron = Variable::output("aileron", "rad", "Aileron deflection"),
        Rudder = Variable::output("rudder", "rad", "Rudder deflection"),
        TrimThrottle = Variable::discrete_output("trim_throttle", "1", "Trim throttle (with trim_mode 0: the throttle_cmd start value); may exceed 1 where the trim needs more than full throttle"),
        TrimElevator = Variable::discrete_output("trim_elevator", "rad", "Trim elevator (with trim_mode 0: the elevator_cmd start value)"),
        TrimAileron = Variable::discrete_output("trim_aileron", "rad", "Trim aileron (with trim_mode 0: the aileron_cmd start value)"),
        TrimRudder = Variable::discrete_output("trim_rudder", "rad", "Trim rudder (with trim_mode 0: the rudder_cmd start value)"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "F16",
    "Stevens & Lewis F-16 6-DOF nonlinear plant (NASA TP-1538 data) with servos, engine power lag, standard atmosphere, wind input and trim at initialization",
    V::VARIABLES,
    (0.0, 60.0, 0.01),
);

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
    airframe: Airframe,
    actuators: bool,
    servos: [Servo; 3],
    solver_step: f64,
}

/// Commands held over a communication step.
#[derive(Clone, Copy, Debug)]
struct Inputs {
    throttle: f64,
    surfaces: Vector3<f64>,
    wind_ned: Vector3<f64>,
}

impl Config {
    fn from(values: &Values) -> Self {
        let servo = |bandwidth, limit, rate_limit| Servo {
            bandwidth: values.real(bandwidth),
            limit: values.real(limit),
            rate_limit: values.real(rate_limit),
        };
        Config {
            airframe: Airframe::new(values.real(V::Xcg)),
            actuators: values.boolean(V::Actuators),
            servos: [
                servo(V::ElevatorBandwidth, V::ElevatorLimit, V::ElevatorRateLimit),
                servo(V::AileronBandwidth, V::AileronLimit, V::AileronRateLimit),
                servo(V::RudderBandwidth, V::RudderLimit, V::RudderRateLimit),
            ],
            solver_step: values.real(V::SolverStep),
        }
    }

    /// The deflections the airframe sees: the servo states, or the saturated commands.
    fn deflections(&self, x: &AircraftState, u: &Inputs) -> Vector3<f64> {
        if self.actuators {
            x.surfaces
        } else {
            Vector3::from_fn(|i, _| self.servos[i].saturate(u.surfaces[i]))
        }
    }

    fn controls(&self, x: &AircraftState, u: &Inputs) -> Controls {
        let d = self.deflections(x, u);
        Controls {
            throttle: u.throttle,
            elevator: d.x,
            aileron: d.y,
            rudder: d.z,
        }
    }

    /// The plant's derivative: airframe, and servos when they are on.
    fn derivative(&self, x: &AircraftState, u: &Inputs) -> AircraftRates {
        let controls = self.controls(x, u);
        let airframe =
            dynamics::evaluate(&x.airframe, &controls, &u.wind_ned, &self.airframe).derivative;
        let surfaces = if self.actuators {
            Vector3::from_fn(|i, _| self.servos[i].rate(x.surfaces[i], u.surfaces[i]))
        } else {
            Vector3::zeros()
        };
        AircraftRates { airframe, surfaces }
    }
}

impl Inputs {
    fn from(values: &Values) -> Self {
        Inputs {
            // Saturated here, at the boundary: the book model itself does not clamp.
            throttle: values.real(V::ThrottleCmd).clamp(0.0, 1.0),
            surfaces: Vector3::new(
                values.real(V::ElevatorCmd),
                values.real(V::AileronCmd),
                values.real(V::RudderCmd),
            ),
            wind_ned: Vector3::new(
                values.real(V::WindN),
                values.real(V::WindE),
                values.real(V::WindD),
            ),
        }
    }
}

#[derive(Clone, Debug)]
pub struct F16 {
    config: Config,
    state: Integrated<AircraftState>,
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

    fn write_outputs(&self, values: &mut Values, inputs: &Inputs) {
        let x = &self.state.state;
        let controls = self.config.controls(x, inputs);
        let e = dynamics::evaluate(
            &x.airframe,
            &controls,
            &inputs.wind_ned,
            &self.config.airframe,
        );
        rigid_body::write_standard_outputs(
            values,
            V::Vt,
            &x.airframe.body,
            &e.v_air,
            &e.specific_force,
        );
        let outputs = [
            (V::Mach, e.air.mach),
            (V::Qbar, e.air.qbar),
            (V::Nz, -e.specific_force.z / self.config.airframe.g),
            (V::Power, x.airframe.power),
            (V::Thrust, e.thrust),
            (V::Elevator, controls.elevator),
            (V::Aileron, controls.aileron),
            (V::Rudder, controls.rudder),
        ];
        for (vr, value) in outputs {
            values.set_real(vr, value);
        }
    }

    /// The initial state from the `_0` parameters (trim_mode 0).
    fn initial_state(values: &Values, wind_ned: &Vector3<f64>) -> State {
        let attitude = Euler::new(
            values.real(V::Phi0),
            values.real(V::Theta0),
            values.real(V::Psi0),
        )
        .to_quaternion();
        let v_air = body_velocity(
            values.real(V::Vt0),
            values.real(V::Alpha0),
            values.real(V::Beta0),
        );
        State {
            body: RigidBody {
                pos_ned: Vector3::new(
                    values.real(V::PosN0),
                    values.real(V::PosE0),
                    -values.real(V::H0),
                ),
                vel_body: v_air + attitude.inverse() * wind_ned,
                attitude,
                omega: Vector3::new(values.real(V::P0), values.real(V::Q0), values.real(V::R0)),
            },
            power: values.real(V::Power0),
        }
    }

    fn trimmed_state(
        values: &Values,
        config: &Config,
        wind_ned: &Vector3<f64>,
        log: &Log,
    ) -> Result<(State, Controls), String> {
        let (kind, name) = match values.integer(V::TrimMode) {
            1 => (TrimKind::WingsLevel, "wings-level"),
            2 => (
                TrimKind::Turn {
                    turn_rate: values.real(V::TrimTurnRate),
                },
                "coordinated turn",
            ),
            _ => (
                TrimKind::PullUp {
                    pitch_rate: values.real(V::TrimPitchRate),
                },
                "pull-up",
            ),
        };
        let request = TrimRequest {
            vt: values.real(V::Vt0),
            altitude: values.real(V::H0),
            gamma: values.real(V::TrimGamma),
            psi: values.real(V::Psi0),
            kind,
        };
        let t = trim::trim(&request, &config.airframe).map_err(|e| format!("{name} trim: {e}"))?;
        log.event(&format!(
            "{name} trim at {:.2} m/s, {:.0} m, gamma {:.3} deg: alpha {:.4} deg, beta {:.4} deg, throttle {:.5}, elevator {:.4} deg, aileron {:.4} deg, rudder {:.4} deg; residual {:.1e} after {} iterations",
            request.vt, request.altitude, request.gamma / DEG, t.alpha / DEG, t.beta / DEG, t.controls.throttle,
            t.controls.elevator / DEG, t.controls.aileron / DEG, t.controls.rudder / DEG, t.residual, t.iterations
        ));
        if !(0.0..=1.0).contains(&t.controls.throttle) {
            log.message(Severity::Warning, &format!("the trim needs throttle {:.4}, outside 0..1: throttle_cmd is saturated, so the aircraft cannot hold this trim", t.controls.throttle));
        }
        let surfaces = [t.controls.elevator, t.controls.aileron, t.controls.rudder];
        for (servo, (deflection, surface)) in config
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
        body.pos_ned = Vector3::new(
            values.real(V::PosN0),
            values.real(V::PosE0),
            -values.real(V::H0),
        );
        body.vel_body += body.attitude.inverse() * wind_ned;
        Ok((state, t.controls))
    }
}

impl F16 {
    /// Integrates from `time` over `step` with the inputs in `values` held, in equal RK4
    /// steps no longer than `solver_step`; on `Err` the state is unchanged.
    pub fn advance(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let inputs = Inputs::from(values);
        let (n, h) = substeps(step, self.config.solver_step);
        let mut x = self.state;
        for i in 0..n {
            x = x.step(h, |x| self.config.derivative(x, &inputs));
            self.check(&x, &inputs.wind_ned)
                .map_err(|m| format!("at t = {:.6} s: {m}", time + (i + 1) as f64 * h))?;
        }
        self.state = x;
        Ok(())
    }
}

impl Model for F16 {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(V::VARIABLES);
        let config = Config::from(&values);
        let inputs = Inputs::from(&values);
        F16 {
            config,
            state: Integrated::new(AircraftState {
                airframe: Self::initial_state(&values, &inputs.wind_ned),
                surfaces: Vector3::zeros(),
            }),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let config = Config::from(values);
        let inputs = Inputs::from(values);
        let (airframe, trim) = if values.integer(V::TrimMode) == 0 {
            let controls = Controls {
                throttle: values.real(V::ThrottleCmd),
                elevator: values.real(V::ElevatorCmd),
                aileron: values.real(V::AileronCmd),
                rudder: values.real(V::RudderCmd),
            };
            (Self::initial_state(values, &inputs.wind_ned), controls)
        } else {
            Self::trimmed_state(values, &config, &inputs.wind_ned, log)?
        };
        let surfaces = Vector3::from_fn(|i, _| {
            config.servos[i].saturate([trim.elevator, trim.aileron, trim.rudder][i])
        });
        let state = Integrated::new(AircraftState { airframe, surfaces });
        let candidate = F16 { config, state };
        candidate.check(&state, &inputs.wind_ned)?;
        *self = candidate;
        values.set_real(V::TrimThrottle, trim.throttle);
        values.set_real(V::TrimElevator, trim.elevator);
        values.set_real(V::TrimAileron, trim.aileron);
        values.set_real(V::TrimRudder, trim.rudder);
        self.write_outputs(values, &inputs);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.advance(time, step, values)?;
        self.write_outputs(values, &Inputs::from(values));
        Ok(())
    }

    fn save(&self, out: &mut Writer) {
        let x = &self.state.state;
        let mut numbers = self.state.save_body().to_vec();
        numbers.extend(x.surfaces.iter());
        numbers.push(x.airframe.power);
        out.f64s(&numbers);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        let config = Config::from(values);
        let n = input.f64s(SAVED_BODY_LEN + 4)?;
        let (body, own) = n.split_at(SAVED_BODY_LEN);
        if own.iter().any(|v| !v.is_finite()) {
            return Err("the saved F-16 state holds a non-finite number".into());
        }
        let body = rigid_body::load_body(body.try_into().expect("split at its length"))?;
        self.config = config;
        self.state = Integrated::new(AircraftState {
            airframe: State {
                body,
                power: own[3],
            },
            surfaces: Vector3::new(own[0], own[1], own[2]),
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rigid_body_outputs_are_declared_in_their_order() {
        rigid_body::check_standard_outputs(V::VARIABLES, V::Vt).unwrap();
    }
}
