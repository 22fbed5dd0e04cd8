//! The F-16 rigid body (the book's subroutine F16), in SI with a quaternion attitude and a
//! body-axis ground velocity, in a constant wind.
//!
//! The book's state is wind-axis `[vt, alpha, beta, phi, theta, psi, P, Q, R, pN, pE, h, pow]`
//! with Euler angles; ours is `[pos_ned, vel_body, attitude, omega, power]` (see [`State`]),
//! which keeps flying through `theta = ±90°`. [`body_velocity`] and [`wind_axis_rates`] map
//! between the two. Flat, non-rotating Earth; constant gravity.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::aero;
use super::atmosphere::air_data;
use super::data;
use super::data::si::{FT, SLUG, SLUG_FT2};
use super::engine::{power_rate, tgear, thrust};
use crate::math::attitude::quaternion_rate;

/// The book's F-16: mass, inertia, geometry, engine angular momentum, gravity, in SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Airframe {
    /// kg
    pub mass: f64,
    /// Inertia constants c1..c9 of Stevens & Lewis (c3, c4, c7, c9 in 1/(kg·m²),
    /// the others dimensionless), from the unrounded inertias.
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
    pub c5: f64,
    pub c6: f64,
    pub c7: f64,
    pub c8: f64,
    pub c9: f64,
    /// Wing area, m².
    pub s: f64,
    /// Span, m.
    pub b: f64,
    /// Mean aerodynamic chord, m.
    pub cbar: f64,
    /// Reference c.g. of the aerodynamic data, fraction of cbar.
    pub xcgr: f64,
    /// Actual c.g., fraction of cbar.
    pub xcg: f64,
    /// Engine angular momentum along +x body, kg·m²/s.
    pub heng: f64,
    /// Gravity, m/s².
    pub g: f64,
}

impl Airframe {
    /// The F-16 with c1..c9 computed from the unrounded inertias and the mass 636.94 slug:
    /// Ṗ, Q̇, Ṙ differ by up to 2e-4 (relative) and vṫ by 3e-6 from the book's published
    /// numbers, which [`Airframe::new`] reproduces.
    pub fn from_unrounded_inertias(xcg: f64) -> Self {
        // The one place the airframe's book-unit constants become SI.
        let jx = data::JX_SLUG_FT2 * SLUG_FT2;
        let jy = data::JY_SLUG_FT2 * SLUG_FT2;
        let jz = data::JZ_SLUG_FT2 * SLUG_FT2;
        let jxz = data::JXZ_SLUG_FT2 * SLUG_FT2;
        let gamma = jx * jz - jxz * jxz;
        Airframe {
            mass: data::MASS_SLUG * SLUG,
            c1: ((jy - jz) * jz - jxz * jxz) / gamma,
            c2: (jx - jy + jz) * jxz / gamma,
            c3: jz / gamma,
            c4: jxz / gamma,
            c5: (jz - jx) / jy,
            c6: jxz / jy,
            c7: 1.0 / jy,
            c8: (jx * (jx - jy) + jxz * jxz) / gamma,
            c9: jx / gamma,
            s: data::S_FT2 * FT * FT,
            b: data::B_FT * FT,
            cbar: data::CBAR_FT * FT,
            xcgr: data::XCGR,
            xcg,
            heng: data::HENG_SLUG_FT2_PER_S * SLUG_FT2,
            g: data::G_FT_PER_S2 * FT,
        }
    }

    /// The book's F-16 with its c.g. at `xcg` (fraction of cbar; the data's reference is 0.35),
    /// with the constants behind its published numbers (Table 3.5-2): c1..c9 rounded to four
    /// significant digits and 1/mass = 1.57e-3 per slug, as in the book's code (and AeroBench).
    pub fn new(xcg: f64) -> Self {
        let [c1, c2, c3, c4, c5, c6, c7, c8, c9] = data::INERTIA_CONSTANTS_ROUNDED;
        Airframe {
            mass: SLUG / data::RM_PER_SLUG_ROUNDED,
            c1,
            c2,
            // per slug·ft² in the book, per kg·m² here
            c3: c3 / SLUG_FT2,
            c4: c4 / SLUG_FT2,
            c5,
            c6,
            c7: c7 / SLUG_FT2,
            c8,
            c9: c9 / SLUG_FT2,
            ..Airframe::from_unrounded_inertias(xcg)
        }
    }
}

/// Pilot commands: throttle 0..1 (not clamped: the physics extrapolates) and surface
/// deflections in rad, Stevens & Lewis signs (+elevator pitches nose down, +aileron rolls left,
/// +rudder yaws left).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controls {
    pub throttle: f64,
    pub elevator: f64,
    pub aileron: f64,
    pub rudder: f64,
}

/// The rigid-body and engine state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Position, m, north-east-down from the origin; altitude `h = -pos_ned.z`.
    pub pos_ned: Vector3<f64>,
    /// Velocity over the ground in body axes (u, v, w), m/s.
    pub vel_body: Vector3<f64>,
    /// Attitude, body to NED: `v_ned = attitude * v_body`.
    pub attitude: UnitQuaternion<f64>,
    /// Body rates P, Q, R, rad/s.
    pub omega: Vector3<f64>,
    /// Engine power, percent (0..100).
    pub power: f64,
}

/// Rates of the [`State`] components (the attitude's as its four quaternion components).
#[derive(Clone, Copy, Debug)]
pub struct StateDerivative {
    pub pos_ned: Vector3<f64>,
    pub vel_body: Vector3<f64>,
    pub attitude: Quaternion<f64>,
    pub omega: Vector3<f64>,
    pub power: f64,
}

/// Air-relative flow at the aircraft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirData {
    /// True airspeed, m/s.
    pub vt: f64,
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Sideslip, rad.
    pub beta: f64,
    pub mach: f64,
    /// Dynamic pressure, Pa.
    pub qbar: f64,
    /// Density, kg/m³.
    pub rho: f64,
}

/// Everything one evaluation of the model yields.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    pub derivative: StateDerivative,
    pub air: AirData,
    /// Aerodynamic plus thrust force over mass, body axes, m/s²: what an accelerometer at the
    /// c.g. reads (-g·nz along z in level flight).
    pub specific_force: Vector3<f64>,
    /// Engine thrust, N.
    pub thrust: f64,
}

/// Body-axis velocity (u, v, w) of airspeed `vt`, angle of attack `alpha` and sideslip `beta`.
#[inline]
pub fn body_velocity(vt: f64, alpha: f64, beta: f64) -> Vector3<f64> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Vector3::new(vt * ca * cb, vt * sb, vt * sa * cb)
}

/// Airspeed, angle of attack and sideslip `(vt, alpha, beta)` of a body-axis air velocity.
/// At `vt = 0` all three are 0 (and the aerodynamics, which divide by vt, NaN).
#[inline]
pub fn wind_axis_angles(v_air: &Vector3<f64>) -> (f64, f64, f64) {
    let uw = (v_air.x * v_air.x + v_air.z * v_air.z).sqrt();
    let vt = (uw * uw + v_air.y * v_air.y).sqrt();
    let alpha = v_air.z.atan2(v_air.x);
    // beta = asin(v / vt), as an atan2: no domain to leave by rounding, and cheaper here.
    let beta = v_air.y.atan2(uw);
    (vt, alpha, beta)
}

/// The book's wind-axis rates `(vt_dot, alpha_dot, beta_dot)` of a body-axis air velocity and
/// its rate. Singular at `vt = 0` and `u² + w² = 0`.
#[inline]
pub fn wind_axis_rates(v_air: &Vector3<f64>, v_air_dot: &Vector3<f64>) -> (f64, f64, f64) {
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

/// The air velocity in body axes: ground velocity less the wind (`wind_ned`, the air mass's
/// velocity over the ground, NED, m/s).
#[inline]
pub fn air_relative_velocity(x: &State, wind_ned: &Vector3<f64>) -> Vector3<f64> {
    x.vel_body - x.attitude.inverse_transform_vector(wind_ned)
}

/// The state derivative and the air data at state `x`, controls `u` and a wind `wind_ned`
/// (velocity of the air mass over the ground, NED, m/s; taken constant over a step).
///
/// Aerodynamics use the air-relative velocity; the translational equation is for the ground
/// velocity, `v̇ = F/m + q⁻¹ g − ω × v` (for a constant wind the same as the book's equations
/// applied to the air-relative velocity). Never panics: at zero airspeed the outputs are NaN
/// (the caller must refuse such a state).
#[inline]
pub fn evaluate(x: &State, u: &Controls, wind_ned: &Vector3<f64>, af: &Airframe) -> Evaluation {
    let to_ned = x.attitude.to_rotation_matrix();
    let v_air = x.vel_body - to_ned.inverse_transform_vector(wind_ned);
    let (vt, alpha, beta) = wind_axis_angles(&v_air);
    let altitude = -x.pos_ned.z;
    let (rho, _, mach, qbar) = air_data(altitude, vt);

    let c = aero::coefficients(alpha, beta, u, &x.omega, vt, af);
    let thrust = thrust(x.power, altitude, mach);

    let qbar_s = qbar * af.s;
    let specific_force =
        Vector3::new(qbar_s * c.cx + thrust, qbar_s * c.cy, qbar_s * c.cz) / af.mass;
    // Gravity (0, 0, g) in NED, into body axes: g times the last row of the body-to-NED matrix.
    let m = to_ned.matrix();
    let gravity_body = Vector3::new(m[(2, 0)], m[(2, 1)], m[(2, 2)]) * af.g;
    let vel_dot = specific_force + gravity_body - x.omega.cross(&x.vel_body);

    let omega_dot = angular_acceleration(
        &x.omega,
        &Vector3::new(
            qbar_s * af.b * c.cl,
            qbar_s * af.cbar * c.cm,
            qbar_s * af.b * c.cn,
        ),
        af,
    );

    Evaluation {
        derivative: StateDerivative {
            pos_ned: to_ned * x.vel_body,
            vel_body: vel_dot,
            attitude: quaternion_rate(&x.attitude, &x.omega),
            omega: omega_dot,
            power: power_rate(x.power, tgear(u.throttle)),
        },
        air: AirData {
            vt,
            alpha,
            beta,
            mach,
            qbar,
            rho,
        },
        specific_force,
        thrust,
    }
}

/// Euler's equations with the xz product of inertia and the engine's angular momentum (which
/// couples all three axes): body angular acceleration for rates `omega` and aerodynamic
/// moments `moment` (roll, pitch, yaw, N·m).
#[inline]
fn angular_acceleration(
    omega: &Vector3<f64>,
    moment: &Vector3<f64>,
    af: &Airframe,
) -> Vector3<f64> {
    let (p, q, r) = (omega.x, omega.y, omega.z);
    let (roll, pitch, yaw) = (moment.x, moment.y, moment.z);
    let h = af.heng;
    Vector3::new(
        (af.c2 * p + af.c1 * r + af.c4 * h) * q + af.c3 * roll + af.c4 * yaw,
        (af.c5 * p - af.c7 * h) * r + af.c6 * (r * r - p * p) + af.c7 * pitch,
        (af.c8 * p - af.c2 * r + af.c9 * h) * q + af.c4 * roll + af.c9 * yaw,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::{euler_rates, Euler};

    /// Table 3.5-2's published derivatives, as printed, and their names.
    const PUBLISHED: [(&str, &str); 13] = [
        ("vt", "-75.23724"),
        ("alpha", "-0.8813491"),
        ("beta", "-0.475999"),
        ("phi", "2.505734"),
        ("theta", "0.325082"),
        ("psi", "2.145926"),
        ("P", "12.62679"),
        ("Q", "0.9649671"),
        ("R", "0.5809759"),
        ("pN", "342.4439"),
        ("pE", "-266.7707"),
        ("h", "248.1241"),
        ("pow", "-58.68999"),
    ];

    /// How far a double-precision value may sit from a printed one: half a unit in the last
    /// printed digit, plus three single-precision roundings of the value. The book computed in
    /// single precision: its pow_dot, 5 (tgear(0.9) - 90), is -58.69 exactly, printed -58.68999
    /// (what f32 arithmetic gives); phi_dot, pure kinematics of the given state, is 2.5057346,
    /// printed 2.505734.
    fn tolerance(printed: &str) -> f64 {
        let decimals = printed.split('.').nth(1).map_or(0, str::len);
        let value: f64 = printed.parse().unwrap();
        0.5 * 10f64.powi(-(decimals as i32)) + 3.0 * f64::from(f32::EPSILON) * value.abs()
    }

    fn book_check_case() -> (State, Controls) {
        // Table 3.5-2: [vt, alpha, beta, phi, theta, psi, P, Q, R, pN, pE, h, pow]
        let (vt, alpha, beta) = (500.0, 0.5, -0.2);
        let e = Euler::new(-1.0, 1.0, -1.0);
        let x = State {
            pos_ned: Vector3::new(1000.0, 900.0, -10000.0) * FT,
            vel_body: body_velocity(vt * FT, alpha, beta),
            attitude: e.to_quaternion(),
            omega: Vector3::new(0.7, -0.8, 0.9),
            power: 90.0,
        };
        // throttle 0.9; elevator 20°, aileron -15°, rudder -20°
        let deg = |d: f64| d / data::RTOD;
        let u = Controls {
            throttle: 0.9,
            elevator: deg(20.0),
            aileron: deg(-15.0),
            rudder: deg(-20.0),
        };
        (x, u)
    }

    /// The book's 13 derivatives from ours, in the book's units.
    fn book_derivatives(x: &State, eval: &Evaluation) -> [f64; 13] {
        let d = &eval.derivative;
        let (vt_dot, alpha_dot, beta_dot) = wind_axis_rates(&x.vel_body, &d.vel_body);
        let euler = euler_rates(&Euler::from_quaternion(&x.attitude), &x.omega);
        [
            vt_dot / FT,
            alpha_dot,
            beta_dot,
            euler.x,
            euler.y,
            euler.z,
            d.omega.x,
            d.omega.y,
            d.omega.z,
            d.pos_ned.x / FT,
            d.pos_ned.y / FT,
            -d.pos_ned.z / FT,
            d.power,
        ]
    }

    fn check_case_derivatives(af: &Airframe) -> [f64; 13] {
        let (x, u) = book_check_case();
        book_derivatives(&x, &evaluate(&x, &u, &Vector3::zeros(), af))
    }

    #[test]
    fn book_check_case_reproduces_all_thirteen_published_derivatives() {
        let ours = check_case_derivatives(&Airframe::new(0.40));
        let mut failures = Vec::new();
        for ((name, printed), value) in PUBLISHED.iter().zip(ours) {
            let expected: f64 = printed.parse().unwrap();
            if (value - expected).abs() > tolerance(printed) {
                failures.push(format!("{name}_dot: ours {value:.10} published {printed}"));
            }
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    #[test]
    fn exact_inertia_constants_move_only_the_mass_and_inertia_dependent_derivatives() {
        let exact = check_case_derivatives(&Airframe::from_unrounded_inertias(0.40));
        let rounded = check_case_derivatives(&Airframe::new(0.40));
        for (i, (e, r)) in exact.iter().zip(rounded).enumerate() {
            let relative = ((e - r) / r).abs();
            match PUBLISHED[i].0 {
                // through 1/mass (3e-6) and c1..c9 (up to 2e-4)
                "vt" | "alpha" | "beta" => assert!(relative > 1e-8 && relative < 1e-5, "{i}"),
                "P" | "Q" | "R" => assert!(relative > 1e-5 && relative < 3e-4, "{i}"),
                _ => assert_eq!(*e, r, "{i}"),
            }
        }
    }

    #[test]
    fn book_check_case_body_axis_accelerations() {
        // checks.json's body-axis equivalents of the published state derivative, ft/s²
        let (x, u) = book_check_case();
        let af = Airframe::new(0.40);
        let d = evaluate(&x, &u, &Vector3::zeros(), &af).derivative;
        let expected = Vector3::new(100.85362578176154, -218.30802337125917, -437.03989909901253);
        assert!(
            (d.vel_body / FT - expected).amax() < 1e-3,
            "{}",
            d.vel_body / FT
        );
        let v = Vector3::new(430.04466910252364, -99.33466539753061, 234.93447347475765);
        assert!((x.vel_body / FT - v).amax() < 1e-9);
    }

    #[test]
    fn constant_wind_gives_the_same_air_relative_motion() {
        let (still, u) = book_check_case();
        let af = Airframe::new(0.40);
        let wind = Vector3::new(12.0, -7.0, 1.5);
        let mut windy = still;
        windy.vel_body = still.vel_body + still.attitude.inverse_transform_vector(&wind);
        let a = evaluate(&still, &u, &Vector3::zeros(), &af);
        let b = evaluate(&windy, &u, &wind, &af);
        assert!((air_relative_velocity(&windy, &wind) - still.vel_body).amax() < 1e-12);
        assert!((a.air.vt - b.air.vt).abs() < 1e-12);
        assert!((a.air.alpha - b.air.alpha).abs() < 1e-14);
        assert!((a.air.beta - b.air.beta).abs() < 1e-14);
        assert!((a.specific_force - b.specific_force).amax() < 1e-11);
        assert!((a.derivative.omega - b.derivative.omega).amax() < 1e-12);
        // d/dt of the air velocity in body axes: v̇_ground − d/dt(q⁻¹ wind) = v̇_ground + ω × q⁻¹ wind
        let wind_body = windy.attitude.inverse_transform_vector(&wind);
        let air_dot = b.derivative.vel_body + windy.omega.cross(&wind_body);
        assert!((air_dot - a.derivative.vel_body).amax() < 1e-11);
        // the ground track moves with the wind
        assert!((b.derivative.pos_ned - a.derivative.pos_ned - wind).amax() < 1e-11);
    }

    #[test]
    fn zero_airspeed_gives_nan_without_panicking() {
        let (mut x, u) = book_check_case();
        let af = Airframe::new(0.40);
        x.vel_body = Vector3::zeros();
        let e = evaluate(&x, &u, &Vector3::zeros(), &af);
        assert!(e.derivative.vel_body.iter().any(|v| v.is_nan()));
    }

    #[test]
    fn wind_axis_angles_invert_body_velocity() {
        let v = body_velocity(150.0, 0.3, -0.2);
        let (vt, alpha, beta) = wind_axis_angles(&v);
        assert!(
            (vt - 150.0).abs() < 1e-12 && (alpha - 0.3).abs() < 1e-15 && (beta + 0.2).abs() < 1e-15
        );
    }

    #[test]
    fn wind_axis_rates_match_finite_differences() {
        let v = body_velocity(150.0, 0.3, -0.2);
        let v_dot = Vector3::new(3.0, -5.0, 7.0);
        let h = 1e-6;
        let ahead = wind_axis_angles(&(v + v_dot * h));
        let behind = wind_axis_angles(&(v - v_dot * h));
        let (vt_dot, alpha_dot, beta_dot) = wind_axis_rates(&v, &v_dot);
        assert!((vt_dot - (ahead.0 - behind.0) / (2.0 * h)).abs() < 1e-7);
        assert!((alpha_dot - (ahead.1 - behind.1) / (2.0 * h)).abs() < 1e-9);
        assert!((beta_dot - (ahead.2 - behind.2) / (2.0 * h)).abs() < 1e-9);
    }

    #[test]
    fn inertia_constants_match_the_unrounded_values() {
        // data.json's inertia_constants_exact; c3, c4, c7, c9 there are per slug·ft²
        let af = Airframe::from_unrounded_inertias(0.35);
        let exact = [
            -0.7701191867501533,
            0.027547655172561816,
            0.00010547724864439002,
            1.6415001294578605e-06,
            0.9604041996631669,
            0.01759415200487333,
            1.7916651736123554e-05,
            -0.7336124913252067,
            1.5873406547181105e-05,
        ];
        let ours = [
            af.c1, af.c2, af.c3, af.c4, af.c5, af.c6, af.c7, af.c8, af.c9,
        ];
        let per_inertia = [false, false, true, true, false, false, true, false, true];
        for ((e, o), scaled) in exact.iter().zip(ours).zip(per_inertia) {
            let o = if scaled { o * SLUG_FT2 } else { o };
            assert!(((o - e) / e).abs() < 1e-13, "{o} vs {e}");
        }
    }

    #[test]
    fn engine_momentum_couples_pitch_rate_into_roll_and_yaw() {
        let af = Airframe::new(0.35);
        let omega = Vector3::new(0.0, 0.5, 0.0);
        let acc = angular_acceleration(&omega, &Vector3::zeros(), &af);
        assert!((acc.x - af.c4 * af.heng * 0.5).abs() < 1e-15);
        assert!((acc.z - af.c9 * af.heng * 0.5).abs() < 1e-15);
        let yawing = angular_acceleration(&Vector3::new(0.0, 0.0, 0.5), &Vector3::zeros(), &af);
        assert!((yawing.y - (-af.c7 * af.heng * 0.5 + af.c6 * 0.25)).abs() < 1e-15);
    }
}
