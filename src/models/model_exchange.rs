//! What both plants share for Model Exchange: the rigid body's continuous states, declared once
//! (the states that are not outputs, and the `der(...)` of all 13), the attitude a state
//! vector must hold, and the saved state with the attitude as the integrator carries it. The
//! state vector's mapping to a [`RigidBody`] and its rates is the rigid body's
//! ([`crate::math::rigid_body::body_from_states`], [`crate::math::rigid_body::body_state_rates`]).
//!
//! The rigid body's part of the state vector, in this order: `pos_n`, `pos_e`, `h` (m; `h` is
//! minus the NED down position), `u_ground`, `v_ground`, `w_ground` (m/s: the velocity over the
//! ground in body axes, not the air-relative `u, v, w`), `q0..q3` (the body-to-NED attitude
//! quaternion, scalar part first), `p`, `q`, `r` (rad/s). A plant appends its own states.
//!
//! The importer's integrator carries the quaternion's four numbers freely, so they leave the
//! unit sphere by its error. The physics sees the quaternion normalized; the kinematics of the
//! raw quaternion are `q̇ = ½ q ⊗ ω` (linear in q, so `|q|` times the unit quaternion's rate),
//! plus the norm-restoring term `k (1 − |q|²) q`: with it `d|q|²/dt = 2k (1 − |q|²) |q|²`, so a
//! norm error decays as `exp(−2k t)` instead of accumulating. `k` =
//! [`rigid_body::NORM_RESTORING_RATE`] = 1/s: the error decays with a time constant of 0.5 s, and the
//! eigenvalue −2/s it adds lies inside each plant's own band (the F-16's servos at −20 1/s,
//! the ducted fan's ground contact and motor faster still), so it never makes the equations
//! stiffer for an explicit integrator. On the unit sphere the term vanishes: there the
//! derivatives are exactly Co-Simulation's.

use nalgebra::Quaternion;

use crate::fmi::declare::{names_of, Group};
use crate::fmi::Variable;
use crate::math::rigid_body::{
    self, Integrated, PlantState, RigidBody, WindInput, BODY_OUTPUT_NAMES, SAVED_BODY_LEN,
};
use crate::math::state_space::names;
use crate::variables;

/// Below this norm the four numbers are no attitude: refused (`|q|` stays near 1).
const SMALLEST_NORM: f64 = 0.5;

variables! {
    /// The rigid body's continuous states that are not outputs (in Co-Simulation: the state at
    /// the end of each step).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct RigidBodyStates {
        /// Velocity over the ground, body x (continuous state; u is relative to the air)
        u_ground: f64 = state("m/s"),
        /// Velocity over the ground, body y (continuous state)
        v_ground: f64 = state("m/s"),
        /// Velocity over the ground, body z (continuous state)
        w_ground: f64 = state("m/s"),
        /// Attitude quaternion body to NED, scalar part (continuous state; unit norm up to the
        /// integrator's error, restored by the model)
        q0: f64 = state("1"),
        /// Attitude quaternion body to NED, x part (continuous state)
        q1: f64 = state("1"),
        /// Attitude quaternion body to NED, y part (continuous state)
        q2: f64 = state("1"),
        /// Attitude quaternion body to NED, z part (continuous state)
        q3: f64 = state("1"),
    }

    /// The derivatives of the rigid body's 13 continuous states, in the state vector's order.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct RigidBodyDerivatives {
        /// Rate of pos_n (ground velocity north)
        der_pos_n: f64 = derivative("der(pos_n)", "m/s"),
        /// Rate of pos_e (ground velocity east)
        der_pos_e: f64 = derivative("der(pos_e)", "m/s"),
        /// Rate of h (climb rate)
        der_h: f64 = derivative("der(h)", "m/s"),
        /// Rate of u_ground
        der_u_ground: f64 = derivative("der(u_ground)", "m/s2"),
        /// Rate of v_ground
        der_v_ground: f64 = derivative("der(v_ground)", "m/s2"),
        /// Rate of w_ground
        der_w_ground: f64 = derivative("der(w_ground)", "m/s2"),
        /// Rate of q0
        der_q0: f64 = derivative("der(q0)", "1/s"),
        /// Rate of q1
        der_q1: f64 = derivative("der(q1)", "1/s"),
        /// Rate of q2
        der_q2: f64 = derivative("der(q2)", "1/s"),
        /// Rate of q3
        der_q3: f64 = derivative("der(q3)", "1/s"),
        /// Rate of p (roll acceleration)
        der_p: f64 = derivative("der(p)", "rad/s2"),
        /// Rate of q (pitch acceleration)
        der_q: f64 = derivative("der(q)", "rad/s2"),
        /// Rate of r (yaw acceleration)
        der_r: f64 = derivative("der(r)", "rad/s2"),
    }
}

/// The names of a plant's `N` inputs: its `C` commands (`commands`, its FMU's inputs), then
/// the wind's.
pub const fn plant_inputs<const C: usize, const N: usize>(
    commands: &[Variable],
) -> [&'static str; N] {
    names(names_of::<C>(commands), names_of::<3>(WindInput::VARIABLES))
}

/// The names of a plant's `N` outputs: the rigid body's, then its `O` own (`own`, its FMU's).
pub const fn plant_outputs<const O: usize, const N: usize>(own: &[Variable]) -> [&'static str; N] {
    names(BODY_OUTPUT_NAMES, names_of::<O>(own))
}

/// Refuses a state vector whose quaternion (its numbers 6 to 9, which the caller has checked
/// are finite) is no attitude.
pub fn check_attitude(x: &[f64]) -> Result<(), String> {
    let norm = Quaternion::new(x[6], x[7], x[8], x[9]).norm();
    if norm < SMALLEST_NORM {
        return Err(format!(
            "the attitude quaternion (q0..q3) has norm {norm:.3e}: no attitude (it stays near 1)"
        ));
    }
    Ok(())
}

/// The rigid body's part of a saved state ([`Integrated::save_body`]) with the attitude as the
/// integrator carries it, `quaternion` (in Model Exchange off the unit sphere by the
/// integrator's error).
pub fn save_body<S: PlantState>(
    state: &Integrated<S>,
    quaternion: &Quaternion<f64>,
) -> [f64; SAVED_BODY_LEN] {
    let mut n = state.save_body();
    // coords are (i, j, k, w), as save_body writes them
    n[6..10].copy_from_slice(quaternion.coords.as_slice());
    n
}

/// The rigid body and the raw quaternion of what [`save_body`] wrote, refused unless finite
/// and the quaternion's norm near 1 (within a factor of 2).
pub fn load_body(n: &[f64; SAVED_BODY_LEN]) -> Result<(RigidBody, Quaternion<f64>), String> {
    let quaternion = Quaternion::new(n[9], n[6], n[7], n[8]);
    let norm = quaternion.norm();
    if !(SMALLEST_NORM..=1.0 / SMALLEST_NORM).contains(&norm) {
        return Err(format!(
            "the saved attitude quaternion has norm {norm:.3e}, not near 1"
        ));
    }
    let mut unit = *n;
    unit[6..10].copy_from_slice((quaternion / norm).coords.as_slice());
    Ok((rigid_body::load_body(&unit)?, quaternion))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::{quaternion_rate as unit_rate, Euler};
    use crate::math::rigid_body::{
        body_from_states, body_state_rates, body_states, RigidBodyRates, NORM_RESTORING_RATE,
    };
    use nalgebra::Vector3;

    fn body() -> RigidBody {
        RigidBody {
            pos_ned: Vector3::new(10.0, -5.0, -100.0),
            vel_body: Vector3::new(3.0, 1.0, -2.0),
            attitude: Euler::new(0.3, -0.4, 2.0).to_quaternion(),
            omega: Vector3::new(0.3, 2.0, 0.1),
        }
    }

    #[test]
    fn the_state_vector_maps_back_to_the_body_with_h_positive_up() {
        let b = body();
        let x = body_states(&b, b.attitude.quaternion());
        assert_eq!(x[2], 100.0);
        assert!(check_attitude(&x).is_ok());
        let (back, q) = body_from_states(&x);
        assert_eq!(back, b);
        assert_eq!(q, *b.attitude.quaternion());
        let mut zero = x;
        zero[6..10].copy_from_slice(&[0.0, 1e-3, 0.0, 0.0]);
        assert!(check_attitude(&zero).unwrap_err().contains("q0..q3"));
    }

    #[test]
    fn on_the_unit_sphere_the_quaternion_rate_is_the_kinematics_alone() {
        let b = body();
        let rates = RigidBodyRates {
            pos_ned: Vector3::zeros(),
            vel_body: Vector3::zeros(),
            attitude: unit_rate(&b.attitude, &b.omega),
            omega: Vector3::zeros(),
        };
        let quaternion_rate = |q: &Quaternion<f64>| {
            let d = body_state_rates(&rates, q);
            Quaternion::new(d[6], d[7], d[8], d[9])
        };
        let q = *b.attitude.quaternion();
        assert!((quaternion_rate(&q) - rates.attitude).norm() < 1e-16);
        // off the sphere: |q| scales the kinematics, and the norm error decays at 2k
        let big = q * 1.01;
        let rate = quaternion_rate(&big);
        let norm2_rate = 2.0 * big.dot(&rate);
        let expected = 2.0 * NORM_RESTORING_RATE * (1.0 - big.norm_squared()) * big.norm_squared();
        assert!(
            (norm2_rate - expected).abs() < 1e-14,
            "{norm2_rate} {expected}"
        );
        assert!(
            (rate - big * NORM_RESTORING_RATE * (1.0 - 1.0201) - rates.attitude * 1.01).norm()
                < 1e-15
        );
    }
}
