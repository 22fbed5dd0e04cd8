//! One rigid body for every plant (JSBSim's `FGPropagate` with `FGAccelerations`, and the air
//! angles of `FGAuxiliary`): the state of a body over a flat, non-rotating Earth with constant
//! gravity, its kinematics, Euler's equations given the plant's force and moment, the
//! air-relative velocity and angles, the values of the outputs every plant has, and the rigid
//! body's part of a plant's state vector (its mapping to a body and its rates, with the
//! quaternion's norm-restoring term). A plant supplies only its own force and moment (and the
//! angular momentum of its rotors). Numbers only: the FMU variables these values are declared
//! as are `crate::blocks::plant::rigid_body`'s.
//!
//! Axes: position north-east-down from the origin (altitude `h = -pos_ned.z`); body axes x
//! forward, y right, z down; the attitude rotates body-axis vectors into NED, `v_ned =
//! attitude * v_body` (see [`crate::math::attitude`]).

use std::ops::{Add, Mul};

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use super::attitude::{quaternion_rate, Euler};
use super::real::Real;

/// Position, velocity, attitude and rates of the body (in `f64`, or in dual numbers for
/// derivatives: see [`Real`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody<T: Real = f64> {
    /// Position of the c.g., m, north-east-down.
    pub pos_ned: Vector3<T>,
    /// Velocity over the ground in body axes (u, v, w), m/s.
    pub vel_body: Vector3<T>,
    /// Attitude, body to NED.
    pub attitude: UnitQuaternion<T>,
    /// Body rates P, Q, R, rad/s.
    pub omega: Vector3<T>,
}

/// Rates of the [`RigidBody`] components (the attitude's as its four quaternion components).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyRates<T: Real = f64> {
    pub pos_ned: Vector3<T>,
    pub vel_body: Vector3<T>,
    pub attitude: Quaternion<T>,
    pub omega: Vector3<T>,
}

impl<T: Real> Add for RigidBodyRates<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        RigidBodyRates {
            pos_ned: self.pos_ned + o.pos_ned,
            vel_body: self.vel_body + o.vel_body,
            attitude: self.attitude + o.attitude,
            omega: self.omega + o.omega,
        }
    }
}

impl Mul<f64> for RigidBodyRates {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        RigidBodyRates {
            pos_ned: self.pos_ned * k,
            vel_body: self.vel_body * k,
            attitude: self.attitude * k,
            omega: self.omega * k,
        }
    }
}

/// A force and its moment about the c.g., body axes, N and N·m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Load<T: Real = f64> {
    pub force: Vector3<T>,
    pub moment: Vector3<T>,
}

impl Load {
    pub const ZERO: Load = Load {
        force: Vector3::new(0.0, 0.0, 0.0),
        moment: Vector3::new(0.0, 0.0, 0.0),
    };
}

impl<T: Real> Load<T> {
    /// No force, no moment.
    #[inline]
    pub fn zero() -> Self {
        Load {
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
        }
    }

    /// Force `force` acting at `point` (body axes from the c.g.).
    #[inline]
    pub fn at(point: Vector3<T>, force: Vector3<T>) -> Self {
        Load {
            force,
            moment: point.cross(&force),
        }
    }
}

impl<T: Real> Add for Load<T> {
    type Output = Load<T>;
    #[inline]
    fn add(self, o: Load<T>) -> Load<T> {
        Load {
            force: self.force + o.force,
            moment: self.moment + o.moment,
        }
    }
}

/// The inverse inertia of a body symmetric about its xz plane (`J_xy = J_yz = 0`), as the
/// constants c1..c9 of Stevens & Lewis (section 1.7): c3, c4, c7, c9 in 1/(kg·m²), the others
/// dimensionless. A plant may give them rounded, as the book's F-16 does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
    pub c5: f64,
    pub c6: f64,
    pub c7: f64,
    pub c8: f64,
    pub c9: f64,
}

impl Inertia {
    /// The constants of the moments of inertia `jx`, `jy`, `jz` and the product `jxz`
    /// (`J = [[jx, 0, -jxz], [0, jy, 0], [-jxz, 0, jz]]`), kg·m².
    pub fn new(jx: f64, jy: f64, jz: f64, jxz: f64) -> Self {
        let gamma = jx * jz - jxz * jxz;
        Inertia {
            c1: ((jy - jz) * jz - jxz * jxz) / gamma,
            c2: (jx - jy + jz) * jxz / gamma,
            c3: jz / gamma,
            c4: jxz / gamma,
            c5: (jz - jx) / jy,
            c6: jxz / jy,
            c7: 1.0 / jy,
            c8: (jx * (jx - jy) + jxz * jxz) / gamma,
            c9: jx / gamma,
        }
    }

    /// Euler's equations `J ω̇ = M − ω × (J ω + h)`: the body's angular acceleration at rates
    /// `omega` under the moment `moment` (N·m), with rotors of angular momentum `rotor`
    /// (body axes, kg·m²/s) aboard, whose gyroscopic couple `−ω × h` couples the axes.
    #[inline]
    pub fn angular_acceleration<T: Real>(
        &self,
        omega: &Vector3<T>,
        moment: &Vector3<T>,
        rotor: &Vector3<T>,
    ) -> Vector3<T> {
        let Inertia {
            c1,
            c2,
            c3,
            c4,
            c5,
            c6,
            c7,
            c8,
            c9,
        } = *self;
        let (p, q, r) = (omega.x, omega.y, omega.z);
        let (roll, pitch, yaw) = (moment.x, moment.y, moment.z);
        let (hx, hy, hz) = (rotor.x, rotor.y, rotor.z);
        // The book's grouping, with the terms of hy and hz beside those of its engine's hx.
        // (Constants written after the variable: the product is the same in f64.)
        Vector3::new(
            (p * c2 + r * c1 + hx * c4 - hz * c3) * q + (roll + hy * r) * c3 + (yaw - hy * p) * c4,
            (p * c5 - hx * c7) * r + (r * r - p * p) * c6 + (pitch + hz * p) * c7,
            (p * c8 - r * c2 + hx * c9 - hz * c4) * q + (roll + hy * r) * c4 + (yaw - hy * p) * c9,
        )
    }
}

/// Mass and inertia.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// kg.
    pub mass: f64,
    pub inertia: Inertia,
}

/// The rigid body's rates under a load, and what an accelerometer at the c.g. reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accelerations<T: Real = f64> {
    pub rates: RigidBodyRates<T>,
    /// Every force but gravity over the mass, body axes, m/s² (−g along z in level flight,
    /// in hover and at rest on the ground).
    pub specific_force: Vector3<T>,
}

impl<T: Real> RigidBody<T> {
    /// Altitude of the c.g., m (positive up).
    #[inline]
    pub fn altitude(&self) -> T {
        -self.pos_ned.z
    }

    /// The body-to-NED rotation matrix, computed once per evaluation.
    #[inline]
    pub fn to_ned(&self) -> Matrix3<T> {
        self.attitude.to_rotation_matrix().into_inner()
    }

    /// Velocity over the ground, NED, m/s.
    #[inline]
    pub fn ground_velocity(&self) -> Vector3<T> {
        self.attitude * self.vel_body
    }

    /// The air-relative velocity in body axes: ground velocity less the wind (`wind_ned`, the
    /// air mass's velocity over the ground, NED, m/s).
    #[inline]
    pub fn air_velocity(&self, wind_ned: &Vector3<T>) -> Vector3<T> {
        self.vel_body - self.attitude.inverse_transform_vector(wind_ned)
    }

    /// The rates under `load` (body axes, gravity excluded) with rotors of angular momentum
    /// `rotor` aboard, in gravity `g` (m/s², along NED z); `to_ned` is [`RigidBody::to_ned`].
    ///
    /// The translational equation is for the ground velocity in body axes, `v̇ = F/m + q⁻¹ g
    /// − ω × v`; the rotational one is [`Inertia::angular_acceleration`].
    #[inline]
    pub fn accelerations(
        &self,
        to_ned: &Matrix3<T>,
        load: &Load<T>,
        rotor: &Vector3<T>,
        body: &MassProperties,
        g: f64,
    ) -> Accelerations<T> {
        let specific_force = load.force / T::from(body.mass);
        // Gravity (0, 0, g) in NED, into body axes: g times the last row of the body-to-NED matrix.
        let gravity_body =
            Vector3::new(to_ned[(2, 0)], to_ned[(2, 1)], to_ned[(2, 2)]) * T::from(g);
        Accelerations {
            rates: RigidBodyRates {
                pos_ned: to_ned * self.vel_body,
                vel_body: specific_force + gravity_body - self.omega.cross(&self.vel_body),
                attitude: quaternion_rate(&self.attitude, &self.omega),
                omega: body
                    .inertia
                    .angular_acceleration(&self.omega, &load.moment, rotor),
            },
            specific_force,
        }
    }
}

impl RigidBody {
    pub fn is_finite(&self) -> bool {
        self.pos_ned
            .iter()
            .chain(self.vel_body.iter())
            .chain(self.attitude.coords.iter())
            .chain(self.omega.iter())
            .all(|v| v.is_finite())
    }
}

/// Body-axis velocity (u, v, w) of airspeed `vt`, angle of attack `alpha` and sideslip `beta`.
#[inline]
pub fn body_velocity<T: Real>(vt: T, alpha: T, beta: T) -> Vector3<T> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Vector3::new(vt * ca * cb, vt * sb, vt * sa * cb)
}

/// Airspeed, angle of attack and sideslip `(vt, alpha, beta)` of a body-axis air velocity:
/// `alpha = atan2(w, u)`, `beta = atan2(v, √(u² + w²))`. All three are 0 at zero airspeed. A
/// ducted fan reads them as an aeroplane would: in a vertical climb alpha is −90°.
#[inline]
pub fn air_angles<T: Real>(v_air: &Vector3<T>) -> (T, T, T) {
    let uw2 = v_air.x * v_air.x + v_air.z * v_air.z;
    if T::DUAL && uw2.re() == 0.0 {
        // Along body y or at rest: no slope of alpha (nor of vt, at rest); taken as 0.
        let beta = T::from(v_air.y.re().atan2(0.0));
        return (v_air.y.abs_symmetric(), T::from(0.0), beta);
    }
    let uw = uw2.sqrt();
    let vt = (uw * uw + v_air.y * v_air.y).sqrt();
    let alpha = v_air.z.atan2(v_air.x);
    // beta = asin(v / vt), as an atan2: no domain to leave by rounding, and cheaper here.
    let beta = v_air.y.atan2(uw);
    (vt, alpha, beta)
}

/// The rates `(vt_dot, alpha_dot, beta_dot)` of the air angles of a body-axis air velocity
/// and its rate. Singular at `vt = 0` and `u² + w² = 0`.
#[inline]
pub fn air_angle_rates<T: Real>(v_air: &Vector3<T>, v_air_dot: &Vector3<T>) -> (T, T, T) {
    let (u, v, w) = (v_air.x, v_air.y, v_air.z);
    let (u_dot, v_dot, w_dot) = (v_air_dot.x, v_air_dot.y, v_air_dot.z);
    let vt = v_air.norm();
    let uw2 = u * u + w * w;
    let vt_dot = v_air.dot(v_air_dot) / vt;
    let alpha_dot = (u * w_dot - w * u_dot) / uw2;
    // (vt v̇ − v vṫ) cos β / (u² + w²), with cos β = √(u² + w²) / vt
    let beta_dot = (vt * v_dot - v * vt_dot) / (vt * uw2.sqrt());
    (vt_dot, alpha_dot, beta_dot)
}

/// How many outputs every plant's rigid body has (the FMU variables
/// `crate::blocks::plant::rigid_body::RigidBodyOutputs`).
pub const BODY_OUTPUTS: usize = 21;

/// The outputs every plant's rigid body has, in any scalar: body `x` with the air-relative
/// velocity `v_air` (body axes) and the specific force `specific_force` (body axes), in this
/// order: `vt`, `alpha`, `beta`; `phi`, `theta`, `psi` (3-2-1 Euler); `p`, `q`, `r`; `pos_n`,
/// `pos_e`, `h`; the ground velocity NED; the air-relative velocity `u`, `v`, `w`; the
/// specific force `ax`, `ay`, `az`.
#[inline]
pub fn body_output_values<T: Real>(
    x: &RigidBody<T>,
    v_air: &Vector3<T>,
    specific_force: &Vector3<T>,
) -> [T; BODY_OUTPUTS] {
    let (vt, alpha, beta) = air_angles(v_air);
    let euler = Euler::from_quaternion(&x.attitude);
    let vel_ned = x.ground_velocity();
    [
        vt,
        alpha,
        beta,
        euler.phi,
        euler.theta,
        euler.psi,
        x.omega.x,
        x.omega.y,
        x.omega.z,
        x.pos_ned.x,
        x.pos_ned.y,
        x.altitude(),
        vel_ned.x,
        vel_ned.y,
        vel_ned.z,
        v_air.x,
        v_air.y,
        v_air.z,
        specific_force.x,
        specific_force.y,
        specific_force.z,
    ]
}

/// How many numbers of a plant's continuous state vector are the rigid body's.
pub const BODY_STATES: usize = 13;

/// The names of the rigid body's part of a continuous state vector (see [`body_from_states`]).
pub const BODY_STATE_NAMES: [&str; BODY_STATES] = [
    "pos_n", "pos_e", "h", "u_ground", "v_ground", "w_ground", "q0", "q1", "q2", "q3", "p", "q",
    "r",
];

/// The rigid body's part of a continuous state vector, in this order: `pos_n`, `pos_e`, `h`
/// (m; minus the NED down position), `u_ground`, `v_ground`, `w_ground` (the velocity over the
/// ground in body axes, m/s), `q0..q3` (the attitude quaternion, scalar part first, of any
/// norm: an integrator carries it freely), `p`, `q`, `r` (rad/s). The body (its attitude
/// normalized) and the raw quaternion.
#[inline]
pub fn body_from_states<T: Real>(x: &[T]) -> (RigidBody<T>, Quaternion<T>) {
    let quaternion = Quaternion::new(x[6], x[7], x[8], x[9]);
    let body = RigidBody {
        pos_ned: Vector3::new(x[0], x[1], -x[2]),
        vel_body: Vector3::new(x[3], x[4], x[5]),
        attitude: UnitQuaternion::from_quaternion(quaternion),
        omega: Vector3::new(x[10], x[11], x[12]),
    };
    (body, quaternion)
}

/// The rigid body's part of a continuous state vector (see [`body_from_states`]) of body
/// `body` whose attitude an integrator carries as `quaternion`.
#[inline]
pub fn body_states<T: Real>(body: &RigidBody<T>, quaternion: &Quaternion<T>) -> [T; BODY_STATES] {
    let (p, v, w, q) = (body.pos_ned, body.vel_body, body.omega, quaternion);
    [
        p.x, p.y, -p.z, v.x, v.y, v.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z,
    ]
}

/// `k` of the term `k (1 − |q|²) q` that restores the norm of a quaternion carried by an
/// outside integrator (a norm error decays as `exp(−2k t)`), 1/s.
pub const NORM_RESTORING_RATE: f64 = 1.0;

/// The rates of the rigid body's part of a continuous state vector (see [`body_from_states`]):
/// the raw quaternion's is the unit attitude's rate scaled by `|q|` (the kinematics are linear
/// in q) plus the norm-restoring term.
#[inline]
pub fn body_state_rates<T: Real>(
    rates: &RigidBodyRates<T>,
    quaternion: &Quaternion<T>,
) -> [T; BODY_STATES] {
    let (p, v, w) = (rates.pos_ned, rates.vel_body, rates.omega);
    let norm2 = quaternion.norm_squared();
    let q = rates.attitude * norm2.sqrt() + quaternion * ((-norm2 + 1.0) * NORM_RESTORING_RATE);
    [
        p.x, p.y, -p.z, v.x, v.y, v.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z,
    ]
}

#[cfg(test)]
impl RigidBody {
    /// A body off every axis, for tests: 100 m up, moving, banked, pitched and yawed, tumbling.
    pub(crate) fn tumbling() -> RigidBody {
        RigidBody {
            pos_ned: Vector3::new(10.0, -5.0, -100.0),
            vel_body: Vector3::new(3.0, 1.0, -2.0),
            attitude: crate::math::attitude::Euler::new(0.3, -0.4, 2.0).to_quaternion(),
            omega: Vector3::new(0.3, 2.0, 0.1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rk4::rk4_step;
    use nalgebra::{Matrix3, SVector};

    fn tensor(jx: f64, jy: f64, jz: f64, jxz: f64) -> Matrix3<f64> {
        Matrix3::new(jx, 0.0, -jxz, 0.0, jy, 0.0, -jxz, 0.0, jz)
    }

    #[test]
    fn eulers_equations_hold_with_a_product_of_inertia_and_a_rotor() {
        let (jx, jy, jz, jxz) = (1.3, 7.5, 8.4, 0.13);
        let inertia = Inertia::new(jx, jy, jz, jxz);
        let j = tensor(jx, jy, jz, jxz);
        let omega = Vector3::new(0.7, -0.8, 0.9);
        let moment = Vector3::new(3.0, -2.0, 0.5);
        let rotor = Vector3::new(0.4, -0.1, 0.25);
        let omega_dot = inertia.angular_acceleration(&omega, &moment, &rotor);
        // J ω̇ = M − ω × (J ω + h)
        let residual = j * omega_dot - (moment - omega.cross(&(j * omega + rotor)));
        assert!(residual.amax() < 1e-14, "{residual}");
    }

    #[test]
    fn without_a_product_of_inertia_the_axes_decouple_into_the_principal_form() {
        let (ix, iy, iz) = (0.0309, 0.0309, 0.0185);
        let inertia = Inertia::new(ix, iy, iz, 0.0);
        assert_eq!((inertia.c2, inertia.c4, inertia.c6), (0.0, 0.0, 0.0));
        let omega = Vector3::new(0.2, -0.3, 1.1);
        let moment = Vector3::new(0.01, 0.02, -0.03);
        let acc = inertia.angular_acceleration(&omega, &moment, &Vector3::zeros());
        let (p, q, r) = (omega.x, omega.y, omega.z);
        let principal = Vector3::new(
            (moment.x - q * r * (iz - iy)) / ix,
            (moment.y - p * r * (ix - iz)) / iy,
            (moment.z - p * q * (iy - ix)) / iz,
        );
        assert!((acc - principal).amax() < 1e-14, "{acc} vs {principal}");
    }

    #[test]
    fn a_force_at_a_point_has_the_moment_r_cross_f() {
        let load = Load::at(Vector3::new(0.0, 0.0, 0.2), Vector3::new(1.0, 0.0, 0.0));
        assert_eq!(load.moment, Vector3::new(0.0, 0.2, 0.0));
        let sum = load + Load::at(Vector3::new(0.0, 1.0, 0.0), Vector3::new(0.0, 0.0, 2.0));
        assert_eq!(sum.force, Vector3::new(1.0, 0.0, 2.0));
        assert_eq!(sum.moment, Vector3::new(2.0, 0.2, 0.0));
    }

    #[test]
    fn in_free_fall_the_body_falls_at_g_and_tumbles_keeping_its_angular_momentum() {
        let (jx, jy, jz, jxz) = (2.0, 3.0, 4.0, 0.3);
        let body = MassProperties {
            mass: 5.0,
            inertia: Inertia::new(jx, jy, jz, jxz),
        };
        let j = tensor(jx, jy, jz, jxz);
        let g = 9.80665;
        let start = RigidBody::tumbling();
        let momentum = |x: &RigidBody| x.attitude * (j * x.omega);
        let energy = |x: &RigidBody| 0.5 * x.omega.dot(&(j * x.omega));
        // RK4 over the state vector, its quaternion back on the unit sphere after each step
        let mut x = SVector::from(body_states(&start, start.attitude.quaternion()));
        let (h, n) = (0.001, 2000);
        for _ in 0..n {
            x = rk4_step(&x, h, |x| {
                let (b, q) = body_from_states(x.as_slice());
                let a = b.accelerations(&b.to_ned(), &Load::ZERO, &Vector3::zeros(), &body, g);
                SVector::from(body_state_rates(&a.rates, &q))
            });
            let q = Quaternion::new(x[6], x[7], x[8], x[9]).normalize();
            x.as_mut_slice()[6..10].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        }
        let t = h * n as f64;
        let end = &body_from_states(x.as_slice()).0;
        // the c.g. follows the parabola, whatever the tumbling
        let v0 = start.ground_velocity();
        let expected = start.pos_ned + v0 * t + Vector3::new(0.0, 0.0, 0.5 * g * t * t);
        assert!(
            (end.pos_ned - expected).amax() < 1e-9,
            "{}",
            end.pos_ned - expected
        );
        let v = end.ground_velocity() - v0 - Vector3::new(0.0, 0.0, g * t);
        assert!(v.amax() < 1e-9, "{v}");
        // torque-free: the angular momentum in NED and the rotational energy stay
        assert!((momentum(end) - momentum(&start)).amax() < 1e-9);
        assert!((energy(end) - energy(&start)).abs() < 1e-9);
        assert!((end.attitude.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn air_angles_invert_body_velocity() {
        let v = body_velocity(150.0, 0.3, -0.2);
        let (vt, alpha, beta) = air_angles(&v);
        assert!(
            (vt - 150.0).abs() < 1e-12 && (alpha - 0.3).abs() < 1e-15 && (beta + 0.2).abs() < 1e-15
        );
        assert_eq!(air_angles(&Vector3::zeros()), (0.0, 0.0, 0.0));
        // climbing vertically, a ducted fan's air comes from above: alpha −90°
        let (_, alpha, _) = air_angles(&Vector3::new(0.0, 0.0, -2.0));
        assert_eq!(alpha, -std::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn air_angle_rates_match_finite_differences() {
        let v = body_velocity(150.0, 0.3, -0.2);
        let v_dot = Vector3::new(3.0, -5.0, 7.0);
        let h = 1e-6;
        let ahead = air_angles(&(v + v_dot * h));
        let behind = air_angles(&(v - v_dot * h));
        let (vt_dot, alpha_dot, beta_dot) = air_angle_rates(&v, &v_dot);
        assert!((vt_dot - (ahead.0 - behind.0) / (2.0 * h)).abs() < 1e-7);
        assert!((alpha_dot - (ahead.1 - behind.1) / (2.0 * h)).abs() < 1e-9);
        assert!((beta_dot - (ahead.2 - behind.2) / (2.0 * h)).abs() < 1e-9);
    }
}
