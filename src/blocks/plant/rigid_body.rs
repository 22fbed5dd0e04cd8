//! The rigid body's FMU variables, declared once for every plant: the wind input, the outputs
//! every plant has, its continuous states that are not outputs and the `der(...)` of all 13;
//! the attitude a state vector must hold; and the rigid body's part of a saved state. The
//! numbers behind them are [`crate::math::rigid_body`]'s ([`body_output_values`] in the order
//! of [`RigidBodyOutputs`], [`crate::math::rigid_body::body_from_states`] in the order of
//! [`crate::math::rigid_body::BODY_STATE_NAMES`]).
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
//! [`crate::math::rigid_body::NORM_RESTORING_RATE`] = 1/s: the error decays with a time
//! constant of 0.5 s, and the eigenvalue −2/s it adds lies inside each plant's own band (the
//! F-16's servos at −20 1/s, the ducted fan's ground contact and motor faster still), so it
//! never makes the equations stiffer for an explicit integrator. On the unit sphere the term
//! vanishes. Co-Simulation's RK4 integrates the same function and puts the quaternion back on
//! the sphere after every step ([`normalize_attitude`]).

use nalgebra::{Quaternion, Vector3};

use crate::fmi::declare::{names_of, Group};
use crate::fmi::Variable;
use crate::math::rigid_body::{body_output_values, BODY_OUTPUTS, BODY_STATES};
use crate::math::state_space::names;
use crate::variables;

/// Below this norm the four numbers are no attitude: refused (`|q|` stays near 1).
const SMALLEST_NORM: f64 = 0.5;

/// The wind inputs: what the air-relative outputs depend on directly (Model Exchange; see
/// `crate::fmi::Variable::depends_on`).
const AIR: &[&str] = &["wind_n", "wind_e", "wind_d"];

variables! {
    /// The wind every plant flies in: the velocity of the air mass over the ground, NED (taken
    /// constant over a communication step).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct WindInput {
        /// Velocity of the air mass over the ground, north (a wind from the north is negative)
        wind_n: f64 = input("m/s", 0.0),
        /// Velocity of the air mass over the ground, east
        wind_e: f64 = input("m/s", 0.0),
        /// Velocity of the air mass over the ground, down
        wind_d: f64 = input("m/s", 0.0),
    }

    /// The outputs of every plant's rigid body, declared once and placed in each plant's
    /// variables.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct RigidBodyOutputs {
        /// True airspeed (magnitude of the velocity relative to the air)
        vt: f64 = output("m/s").depends_on(AIR),
        /// Angle of attack atan2(w, u) (-90 deg climbing vertically; 0 at zero airspeed)
        alpha: f64 = output("rad").depends_on(AIR),
        /// Sideslip angle atan2(v, sqrt(u^2 + w^2)) (0 at zero airspeed)
        beta: f64 = output("rad").depends_on(AIR),
        /// Roll angle (3-2-1 Euler)
        phi: f64 = output("rad"),
        /// Pitch angle (3-2-1 Euler)
        theta: f64 = output("rad"),
        /// Heading (3-2-1 Euler), in (-pi, pi]
        psi: f64 = output("rad"),
        /// Roll rate, body x
        p: f64 = output("rad/s"),
        /// Pitch rate, body y
        q: f64 = output("rad/s"),
        /// Yaw rate, body z
        r: f64 = output("rad/s"),
        /// Position north
        pos_n: f64 = output("m"),
        /// Position east
        pos_e: f64 = output("m"),
        /// Altitude of the c.g. (positive up)
        h: f64 = output("m"),
        /// Ground velocity north
        vel_n: f64 = output("m/s"),
        /// Ground velocity east
        vel_e: f64 = output("m/s"),
        /// Ground velocity down
        vel_d: f64 = output("m/s"),
        /// Body-x velocity relative to the air
        u: f64 = output("m/s").depends_on(AIR),
        /// Body-y velocity relative to the air
        v: f64 = output("m/s").depends_on(AIR),
        /// Body-z velocity relative to the air
        w: f64 = output("m/s").depends_on(AIR),
        /// Specific force at the c.g., body x (accelerometer)
        ax: f64 = output("m/s2").depends_on(AIR),
        /// Specific force at the c.g., body y (accelerometer)
        ay: f64 = output("m/s2").depends_on(AIR),
        /// Specific force at the c.g., body z (accelerometer; -g in steady level flight, in
        /// hover and at rest on the ground)
        az: f64 = output("m/s2").depends_on(AIR),
    }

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

/// The names of [`RigidBodyOutputs`], in its order (that of [`body_output_values`]).
pub const BODY_OUTPUT_NAMES: [&str; BODY_OUTPUTS] =
    names_of(<RigidBodyOutputs as Group>::VARIABLES);

impl WindInput {
    /// The wind as a NED vector, m/s.
    pub fn ned(&self) -> Vector3<f64> {
        Vector3::new(self.wind_n, self.wind_e, self.wind_d)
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

/// Puts the attitude quaternion of a state vector (its numbers 6 to 9) back on the unit
/// sphere, as Co-Simulation does after every RK4 step.
#[inline]
pub fn normalize_attitude(x: &mut [f64]) {
    let q = Quaternion::new(x[6], x[7], x[8], x[9]).normalize();
    x[6..10].copy_from_slice(&[q.w, q.i, q.j, q.k]);
}

/// How many numbers the rigid body's part of a saved state has.
pub const SAVED_BODY_LEN: usize = 13;

/// The rigid body's part of a saved state of the state vector `x`: the NED position, the
/// body-axis ground velocity, the attitude quaternion (i, j, k, w) as the integrator carries
/// it (in Model Exchange off the unit sphere by the integrator's error), the rates.
pub fn save_body(x: &[f64]) -> [f64; SAVED_BODY_LEN] {
    [
        x[0], x[1], -x[2], x[3], x[4], x[5], x[7], x[8], x[9], x[6], x[10], x[11], x[12],
    ]
}

/// The rigid body's part of a state vector (see [`crate::math::rigid_body::BODY_STATE_NAMES`])
/// of what [`save_body`]
/// wrote, refused unless finite and the quaternion's norm near 1 (within a factor of 2).
pub fn load_body(n: &[f64; SAVED_BODY_LEN]) -> Result<[f64; BODY_STATES], String> {
    let quaternion = Quaternion::new(n[9], n[6], n[7], n[8]);
    let norm = quaternion.norm();
    if !(SMALLEST_NORM..=1.0 / SMALLEST_NORM).contains(&norm) {
        return Err(format!(
            "the saved attitude quaternion has norm {norm:.3e}, not near 1"
        ));
    }
    if n.iter().any(|v| !v.is_finite()) {
        return Err("the saved rigid body holds a non-finite number".into());
    }
    Ok([
        n[0], n[1], -n[2], n[3], n[4], n[5], n[9], n[6], n[7], n[8], n[10], n[11], n[12],
    ])
}

impl RigidBodyOutputs {
    /// The outputs of body `x` with the air-relative velocity `v_air` (body axes) and the
    /// specific force `specific_force` (body axes).
    pub fn of(
        x: &crate::math::rigid_body::RigidBody,
        v_air: &Vector3<f64>,
        specific_force: &Vector3<f64>,
    ) -> Self {
        let [vt, alpha, beta, phi, theta, psi, p, q, r, pos_n, pos_e, h, vel_n, vel_e, vel_d, u, v, w, ax, ay, az] =
            body_output_values(x, v_air, specific_force);
        RigidBodyOutputs {
            vt,
            alpha,
            beta,
            phi,
            theta,
            psi,
            p,
            q,
            r,
            pos_n,
            pos_e,
            h,
            vel_n,
            vel_e,
            vel_d,
            u,
            v,
            w,
            ax,
            ay,
            az,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::{quaternion_rate as unit_rate, Euler};
    use crate::math::rigid_body::{
        body_from_states, body_state_rates, body_states, RigidBody, RigidBodyRates,
        NORM_RESTORING_RATE,
    };

    #[test]
    fn the_state_vector_maps_back_to_the_body_with_h_positive_up() {
        let b = RigidBody::tumbling();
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
    fn a_saved_body_loads_as_it_was_and_a_bad_one_is_refused() {
        let b = RigidBody::tumbling();
        let mut x = body_states(&b, &(b.attitude.quaternion() * 1.01));
        let saved = save_body(&x);
        assert_eq!(&saved[..3], b.pos_ned.as_slice());
        assert_eq!(load_body(&saved).unwrap(), x);
        let mut bad = saved;
        bad[6] += 3.0;
        assert!(load_body(&bad).unwrap_err().contains("not near 1"));
        bad = saved;
        bad[0] = f64::NAN;
        assert!(load_body(&bad).unwrap_err().contains("non-finite"));
        normalize_attitude(&mut x);
        assert_eq!(&x[6..10], &body_states(&b, b.attitude.quaternion())[6..10]);
    }

    #[test]
    fn on_the_unit_sphere_the_quaternion_rate_is_the_kinematics_alone() {
        let b = RigidBody::tumbling();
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

    #[test]
    fn the_outputs_are_the_body_seen_in_the_wind() {
        let x = RigidBody::tumbling();
        let wind = Vector3::new(-3.0, 1.0, 0.0);
        let v_air = x.air_velocity(&wind);
        let force = Vector3::new(0.1, 0.2, -9.8);
        let out = RigidBodyOutputs::of(&x, &v_air, &force);
        let euler = Euler::from_quaternion(&x.attitude);
        assert_eq!(
            (out.phi, out.theta, out.psi),
            (euler.phi, euler.theta, euler.psi)
        );
        assert_eq!((out.h, out.q, out.az), (100.0, 2.0, -9.8));
        assert_eq!((out.u, out.v, out.w), (v_air.x, v_air.y, v_air.z));
        let ground = Vector3::new(out.vel_n, out.vel_e, out.vel_d);
        assert!((ground - (x.attitude * v_air + wind)).amax() < 1e-14);
        assert!((out.vt - v_air.norm()).abs() < 1e-14);
    }
}
