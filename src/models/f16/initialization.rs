//! How the F-16 starts: from the `_0` parameters, or trimmed (wings level, in a coordinated
//! turn or in a pull-up) at the parameters' request, with the trim's report to the log.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::commands::trim_request;
use super::dynamics::{Controls, State};
use super::params::Parameters;
use super::state_space::Aircraft;
use super::trim;
use crate::fmi::log::Severity;
use crate::fmi::Log;
use crate::math::attitude::Euler;
use crate::math::rigid_body::{body_velocity, RigidBody};
use crate::variables;

variables! {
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
}

const DEG: f64 = PI / 180.0;

/// Where every initialization starts: `pos_n_0`, `pos_e_0`, `h_0`.
fn initial_position(p: &Parameters) -> Vector3<f64> {
    Vector3::new(p.pos_n_0, p.pos_e_0, -p.h_0)
}

/// The initial state from the `_0` parameters (trim_mode 0).
pub fn initial_state(p: &Parameters, wind_ned: &Vector3<f64>) -> State {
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

pub fn trimmed_state(
    p: &Parameters,
    aircraft: &Aircraft,
    wind_ned: &Vector3<f64>,
    log: &Log,
) -> Result<(State, Controls), String> {
    let (request, name) = trim_request(p);
    let t = trim::trim(&request, &aircraft.airframe).map_err(|e| format!("{name} trim: {e}"))?;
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
    for (servo, (deflection, surface)) in aircraft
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
