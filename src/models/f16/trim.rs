//! Trim (Stevens & Lewis section 3.6): the state and controls of steady flight, for
//! initialization.
//!
//! The book minimised a weighted cost with a simplex; we solve the trim equations themselves
//! with Newton's method (central-difference Jacobian, backtracking line search), to rounding
//! level. Three kinds:
//! - wings-level steady flight at flight-path angle `gamma`: unknowns throttle, elevator, alpha;
//!   `theta = alpha + gamma`, no sideslip, bank or rates; solves vṫ = α̇ = Q̇ = 0;
//! - coordinated turn at turn rate ψ̇: unknowns throttle, elevator, aileron, rudder, alpha, beta;
//!   bank from the turn-coordination constraint, pitch from the rate-of-climb constraint, body
//!   rates from ψ̇; solves vṫ = α̇ = β̇ = Ṗ = Q̇ = Ṙ = 0;
//! - pull-up at pitch rate Q (the instant the path is at `gamma`): the same six unknowns and
//!   equations, with `theta = alpha + gamma` and no bank, roll or yaw rate. The engine's
//!   angular momentum makes it need a little aileron and rudder.
//!
//! In every kind the engine power is at its command, `tgear(throttle)`, so ṗow = 0.
//! The throttle is not clamped (the book's pull-up needs 1.023).

use std::fmt;

use nalgebra::{Const, DimMin, SMatrix, SVector, Vector3};

use super::dynamics::{evaluate, Airframe, Controls, State};
use super::engine::tgear;
use crate::math::attitude::Euler;
use crate::math::rigid_body::{air_angle_rates, body_velocity, RigidBody};

/// Which steady flight to trim for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrimKind {
    /// Straight flight at the requested flight-path angle.
    WingsLevel,
    /// Coordinated turn, `turn_rate` = ψ̇ in rad/s (positive to the right).
    Turn { turn_rate: f64 },
    /// Wings-level pull-up, `pitch_rate` = Q in rad/s (positive nose up).
    PullUp { pitch_rate: f64 },
}

/// What to trim: airspeed `vt` (m/s), `altitude` (m), flight-path angle `gamma` (rad, positive
/// climbing), heading `psi` (rad) and the kind of steady flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimRequest {
    pub vt: f64,
    pub altitude: f64,
    pub gamma: f64,
    pub psi: f64,
    pub kind: TrimKind,
}

/// A trimmed flight condition.
#[derive(Clone, Debug, PartialEq)]
pub struct Trim {
    /// The state, with the air-relative velocity in `vel_body` (no wind) and
    /// `pos_ned = (0, 0, -altitude)`.
    pub state: State,
    pub controls: Controls,
    /// Angle of attack, sideslip, bank and pitch, rad.
    pub alpha: f64,
    pub beta: f64,
    pub phi: f64,
    pub theta: f64,
    /// Largest |vṫ| (m/s²), |α̇|, |β̇| (rad/s), |Ṗ|, |Q̇|, |Ṙ| (rad/s²) left at the trim.
    pub residual: f64,
    /// Newton iterations taken.
    pub iterations: usize,
    /// What the trim needs outside the aerodynamic data, where the tables extrapolate linearly
    /// (as the book's do): a trim to warn about, not to refuse.
    pub outside_data: Vec<String>,
}

/// No trim found: the flight condition may be out of the aircraft's reach (too slow to fly,
/// too tight a turn), or the solver lost its way.
#[derive(Clone, Debug, PartialEq)]
pub struct TrimError {
    /// The largest residual (SI) of the best point reached.
    pub residual: f64,
    pub message: String,
}

impl fmt::Display for TrimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for TrimError {}

/// A converged trim leaves no residual above this (SI).
const ACCEPTED_RESIDUAL: f64 = 1e-9;
/// Newton stops early once the residual is this small (rounding level).
const TARGET_RESIDUAL: f64 = 1e-12;
const MAX_ITERATIONS: usize = 60;
/// Central-difference step for the Jacobian, in the unknowns' units (rad, throttle fraction).
const JACOBIAN_STEP: f64 = 1e-6;

/// Trims the airframe `af` for the steady flight `req`.
pub fn trim(req: &TrimRequest, af: &Airframe) -> Result<Trim, TrimError> {
    if !req.vt.is_finite() || req.vt <= 0.0 {
        return Err(TrimError {
            residual: f64::INFINITY,
            message: format!("cannot trim at airspeed {} m/s", req.vt),
        });
    }
    let mut best: Option<TrimError> = None;
    for guess in initial_guesses(req, af) {
        let attempt = solve_from(req, af, guess).and_then(|(x, n)| accept(req, af, &x, n));
        match attempt {
            Ok(t) => return Ok(t),
            Err(e) => {
                if best.as_ref().is_none_or(|b| explains_better(&e, b)) {
                    best = Some(e);
                }
            }
        }
    }
    let e = best.expect("there is at least one initial guess");
    Err(TrimError {
        residual: e.residual,
        message: format!(
            "no trim for {:?} at vt {} m/s, altitude {} m, gamma {} rad: {} (max residual {:.3e})",
            req.kind, req.vt, req.altitude, req.gamma, e.message, e.residual
        ),
    })
}

/// Which failure to report: a root out of bounds says more than a failed search; between
/// failed searches, the one that got closer.
fn explains_better(e: &TrimError, than: &TrimError) -> bool {
    let at_root = |t: &TrimError| t.residual < ACCEPTED_RESIDUAL;
    match (at_root(e), at_root(than)) {
        (true, false) => true,
        (false, false) => e.residual < than.residual,
        _ => false,
    }
}

/// Newton from one initial guess, on the unknowns of the request's kind.
fn solve_from(
    req: &TrimRequest,
    af: &Airframe,
    guess: Unknowns,
) -> Result<(Unknowns, usize), TrimError> {
    match req.kind {
        TrimKind::WingsLevel => {
            let [throttle, elevator, _, _, alpha, _] = guess;
            solve([throttle, elevator, alpha], |x| {
                let r = residuals(req, af, &expand_wings_level(x));
                [r[0], r[1], r[4]]
            })
            .map(|(x, iterations)| (expand_wings_level(&x), iterations))
        }
        TrimKind::Turn { .. } | TrimKind::PullUp { .. } => solve(guess, |x| residuals(req, af, x)),
    }
}

/// The trim at a root of the equations, unless the aircraft cannot fly it.
fn accept(
    req: &TrimRequest,
    af: &Airframe,
    x: &Unknowns,
    iterations: usize,
) -> Result<Trim, TrimError> {
    let residual = max_abs(&residuals(req, af, x));
    if let Some(message) = beyond_the_surfaces(x) {
        return Err(TrimError { residual, message });
    }
    if residual >= ACCEPTED_RESIDUAL {
        return Err(TrimError {
            residual,
            message: "the residual of the other equations is too large".to_owned(),
        });
    }
    let condition = flight_condition(req, af, x);
    Ok(Trim {
        state: condition.state,
        controls: condition.controls,
        alpha: x[4],
        beta: x[5],
        phi: condition.phi,
        theta: condition.theta,
        residual,
        iterations,
        outside_data: outside_the_data(x),
    })
}

/// Why a root of the trim equations is no trim of this aircraft, if it is not: it needs a
/// surface deflected beyond its usual limit. The tables extrapolate, so roots exist far
/// outside the data (at 30 m/s: alpha 45°, elevator 257°). The throttle is not bounded (the
/// book's pull-up needs 1.023).
fn beyond_the_surfaces(x: &Unknowns) -> Option<String> {
    let [_, elevator, aileron, rudder, _, _] = x.map(f64::to_degrees);
    let limits = [
        ("elevator", elevator, 25.0),
        ("aileron", aileron, 21.5),
        ("rudder", rudder, 30.0),
    ];
    limits
        .iter()
        .find(|(_, value, limit)| value.abs() > *limit)
        .map(|(name, value, limit)| {
            format!("it needs {name} {value:.1}°, beyond its limit ±{limit}°")
        })
}

/// Where a trim lies outside the aerodynamic tables (alpha −10..45°, beta ±30°, elevator ±24°,
/// the axes of `data.rs`): the model extrapolates linearly there, as the book's does, so the
/// trim is defined but its numbers are only as good as the extrapolation.
fn outside_the_data(x: &Unknowns) -> Vec<String> {
    let [_, elevator, _, _, alpha, beta] = x.map(f64::to_degrees);
    let ranges = [
        ("alpha", alpha, -10.0, 45.0),
        ("beta", beta, -30.0, 30.0),
        ("elevator", elevator, -24.0, 24.0),
    ];
    ranges
        .iter()
        .filter(|(_, value, low, high)| !(low..=high).contains(&value))
        .map(|(name, value, low, high)| {
            format!("{name} {value:.2}° is outside the data ({low}..{high}°), where the tables extrapolate linearly")
        })
        .collect()
}

/// The six unknowns: throttle, elevator, aileron, rudder (rad), alpha, beta (rad).
type Unknowns = [f64; 6];

/// Wings-level unknowns (throttle, elevator, alpha) as the six, with no lateral ones.
fn expand_wings_level(x: &[f64; 3]) -> Unknowns {
    [x[0], x[1], 0.0, 0.0, x[2], 0.0]
}

/// Starting points for Newton: the book's (throttle 0.2, elevator -1°, alpha 5°), then one
/// with alpha from the lift the flight needs (slow or high-g trims sit far from 5°).
fn initial_guesses(req: &TrimRequest, af: &Airframe) -> [Unknowns; 2] {
    let book = [
        0.2,
        (-1.0f64).to_radians(),
        0.0,
        0.0,
        5.0f64.to_radians(),
        0.0,
    ];
    let load_factor = match req.kind {
        TrimKind::WingsLevel => req.gamma.cos(),
        TrimKind::Turn { turn_rate } => (1.0 + (turn_rate * req.vt / af.g).powi(2)).sqrt(),
        TrimKind::PullUp { pitch_rate } => req.gamma.cos() + req.vt * pitch_rate / af.g,
    };
    let (_, _, _, qbar) = super::atmosphere::air_data(req.altitude, req.vt);
    let lift_coefficient = load_factor * af.body.mass * af.g / (qbar * af.s);
    // Below stall, -CZ ≈ 0.1 + 0.063 per degree of alpha (the CZ table, alpha 0..20°).
    let alpha_deg = ((lift_coefficient - 0.1) / 0.063).clamp(-5.0, 35.0);
    let lift_based = [
        0.5,
        (-3.0f64).to_radians(),
        0.0,
        0.0,
        alpha_deg.to_radians(),
        0.0,
    ];
    [book, lift_based]
}

/// The state and controls a set of unknowns stands for.
struct FlightCondition {
    state: State,
    controls: Controls,
    phi: f64,
    theta: f64,
}

fn flight_condition(req: &TrimRequest, af: &Airframe, x: &Unknowns) -> FlightCondition {
    let [throttle, elevator, aileron, rudder, alpha, beta] = *x;
    let (phi, theta, omega) = match req.kind {
        TrimKind::WingsLevel => (0.0, alpha + req.gamma, Vector3::zeros()),
        TrimKind::PullUp { pitch_rate } => {
            (0.0, alpha + req.gamma, Vector3::new(0.0, pitch_rate, 0.0))
        }
        TrimKind::Turn { turn_rate } => {
            let g_turn = turn_rate * req.vt / af.g;
            let phi = coordinated_bank(g_turn, alpha, beta, req.gamma);
            let theta = climb_pitch(alpha, beta, phi, req.gamma);
            let (sth, cth) = theta.sin_cos();
            let (sph, cph) = phi.sin_cos();
            let omega = Vector3::new(-sth, cth * sph, cth * cph) * turn_rate;
            (phi, theta, omega)
        }
    };
    FlightCondition {
        state: State {
            body: RigidBody {
                pos_ned: Vector3::new(0.0, 0.0, -req.altitude),
                vel_body: body_velocity(req.vt, alpha, beta),
                attitude: Euler::new(phi, theta, req.psi).to_quaternion(),
                omega,
            },
            power: tgear(throttle),
        },
        controls: Controls {
            throttle,
            elevator,
            aileron,
            rudder,
        },
        phi,
        theta,
    }
}

/// Bank angle of a coordinated turn (the book's turn-coordination constraint), for
/// `g_turn` = ψ̇ vt / g.
fn coordinated_bank(g_turn: f64, alpha: f64, beta: f64, gamma: f64) -> f64 {
    let (sb, cb) = beta.sin_cos();
    let ta = alpha.tan();
    let a = 1.0 - g_turn * ta * sb;
    let b = gamma.sin() / cb;
    let c = 1.0 + g_turn * g_turn * cb * cb;
    let root = (c * (1.0 - b * b) + g_turn * g_turn * sb * sb).sqrt();
    let tan_phi = g_turn * (cb / alpha.cos()) * ((a - b * b) + b * ta * root)
        / (a * a - b * b * (1.0 + c * ta * ta));
    tan_phi.atan()
}

/// Pitch angle giving flight-path angle `gamma` at these flow angles and bank (the book's
/// rate-of-climb constraint).
fn climb_pitch(alpha: f64, beta: f64, phi: f64, gamma: f64) -> f64 {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let (sph, cph) = phi.sin_cos();
    let sg = gamma.sin();
    let a = ca * cb;
    let b = sph * sb + cph * sa * cb;
    let tan_theta = (a * b + sg * (a * a - sg * sg + b * b).sqrt()) / (a * a - sg * sg);
    tan_theta.atan()
}

/// vṫ, α̇, β̇, Ṗ, Q̇, Ṙ at the unknowns `x`.
fn residuals(req: &TrimRequest, af: &Airframe, x: &Unknowns) -> [f64; 6] {
    let c = flight_condition(req, af, x);
    let d = evaluate(&c.state, &c.controls, &Vector3::zeros(), af)
        .derivative
        .body;
    let (vt_dot, alpha_dot, beta_dot) = air_angle_rates(&c.state.body.vel_body, &d.vel_body);
    [vt_dot, alpha_dot, beta_dot, d.omega.x, d.omega.y, d.omega.z]
}

fn max_abs(r: &[f64]) -> f64 {
    r.iter().fold(
        0.0,
        |m, v| if v.is_nan() { f64::NAN } else { m.max(v.abs()) },
    )
}

/// Newton's method on `f(x) = 0` from `x0`: central-difference Jacobian, and a backtracking
/// line search on |f|² so that a step from a poor guess cannot make things worse. Returns the
/// root and the iterations taken, or the best residual reached.
fn solve<const N: usize>(
    x0: [f64; N],
    f: impl Fn(&[f64; N]) -> [f64; N],
) -> Result<([f64; N], usize), TrimError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let fail = |r: &[f64; N], message: &str| TrimError {
        residual: max_abs(r),
        message: message.to_owned(),
    };
    let norm_squared = |r: &[f64; N]| r.iter().map(|v| v * v).sum::<f64>();
    let mut x = x0;
    let mut r = f(&x);
    for iteration in 0..MAX_ITERATIONS {
        let size = max_abs(&r);
        if size.is_nan() {
            return Err(fail(&r, "the model gave NaN"));
        }
        if size <= TARGET_RESIDUAL {
            return Ok((x, iteration));
        }
        let step = jacobian(&f, &x).lu().solve(&-SVector::from(r));
        let Some(step) = step.filter(|s| s.iter().all(|v| v.is_finite())) else {
            return Err(fail(&r, "singular Jacobian"));
        };
        // Backtrack until |f|² decreases (Armijo, with the Newton direction's slope -2|f|²).
        let merit = norm_squared(&r);
        let mut lambda = 1.0;
        loop {
            let candidate: [f64; N] = std::array::from_fn(|k| x[k] + lambda * step[k]);
            let r_candidate = f(&candidate);
            if norm_squared(&r_candidate) <= (1.0 - 1e-4 * lambda) * merit {
                x = candidate;
                r = r_candidate;
                break;
            }
            lambda *= 0.5;
            if lambda < 1e-6 {
                // No descent left: at rounding level that is convergence, elsewhere a failure.
                return if size < ACCEPTED_RESIDUAL {
                    Ok((x, iteration))
                } else {
                    Err(fail(&r, "the line search found no descent"))
                };
            }
        }
    }
    if max_abs(&r) < ACCEPTED_RESIDUAL {
        Ok((x, MAX_ITERATIONS))
    } else {
        Err(fail(&r, "no convergence"))
    }
}

/// Central-difference Jacobian, `j[(row, column)] = ∂f_row / ∂x_column`.
fn jacobian<const N: usize>(
    f: &impl Fn(&[f64; N]) -> [f64; N],
    x: &[f64; N],
) -> SMatrix<f64, N, N> {
    let mut j = SMatrix::zeros();
    for column in 0..N {
        let mut ahead = *x;
        let mut behind = *x;
        ahead[column] += JACOBIAN_STEP;
        behind[column] -= JACOBIAN_STEP;
        let (fa, fb) = (f(&ahead), f(&behind));
        for row in 0..N {
            j[(row, column)] = (fa[row] - fb[row]) / (2.0 * JACOBIAN_STEP);
        }
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::euler_rates;
    use crate::models::f16::data::{si::FT, RTOD};

    fn wings_level(vt: f64, altitude: f64, gamma: f64) -> TrimRequest {
        TrimRequest {
            vt,
            altitude,
            gamma,
            psi: 0.3,
            kind: TrimKind::WingsLevel,
        }
    }

    /// Half a unit in the 4th significant digit of a published value.
    fn four_digits(published: f64) -> f64 {
        0.5 * 10f64.powf(published.abs().log10().floor() - 3.0)
    }

    /// All the state's rates (not only the trimmed ones) vanish, except position and attitude.
    fn assert_steady(t: &Trim, af: &Airframe) {
        let e = evaluate(&t.state, &t.controls, &Vector3::zeros(), af);
        let d = e.derivative.body;
        let (vt_dot, alpha_dot, beta_dot) = air_angle_rates(&t.state.body.vel_body, &d.vel_body);
        for r in [vt_dot, alpha_dot, beta_dot, d.omega.x, d.omega.y, d.omega.z] {
            assert!(r.abs() < 1e-9, "residual {r}");
        }
        assert_eq!(e.derivative.power, 0.0);
        assert!(t.residual < 1e-9);
    }

    #[test]
    fn nominal_trim_matches_table_3_6_3() {
        let af = Airframe::new(0.35);
        let t = trim(&wings_level(502.0 * FT, 0.0, 0.0), &af).unwrap();
        let elevator_deg = t.controls.elevator * RTOD;
        assert!(
            (t.controls.throttle - 0.1385).abs() <= four_digits(0.1385),
            "{}",
            t.controls.throttle
        );
        assert!(
            (elevator_deg - -0.7588).abs() <= four_digits(0.7588),
            "{elevator_deg}"
        );
        assert!(
            (t.alpha - 0.03691).abs() <= four_digits(0.03691),
            "{}",
            t.alpha
        );
        assert!(t.residual < 1e-12, "{}", t.residual);
        assert_steady(&t, &af);
        assert_eq!((t.beta, t.phi, t.theta), (0.0, 0.0, t.alpha));
    }

    #[test]
    fn wings_level_climb_flies_the_requested_path_unaccelerated() {
        let af = Airframe::new(0.35);
        for gamma_deg in [-30.0f64, -10.0, 10.0, 30.0] {
            let gamma = gamma_deg.to_radians();
            let t = trim(&wings_level(200.0, 3000.0, gamma), &af).unwrap();
            assert_steady(&t, &af);
            assert!((t.theta - t.alpha - gamma).abs() < 1e-15);
            let e = evaluate(&t.state, &t.controls, &Vector3::zeros(), &af);
            let velocity_ned = e.derivative.body.pos_ned;
            assert!((-velocity_ned.z - 200.0 * gamma.sin()).abs() < 1e-9);
            // unaccelerated: the accelerometer reads 1 g up
            let force_ned = t.state.body.attitude * e.specific_force;
            assert!(
                (force_ned - Vector3::new(0.0, 0.0, -af.g)).amax() < 1e-9,
                "{force_ned}"
            );
        }
    }

    #[test]
    fn coordinated_turn_turns_at_the_requested_rate() {
        let af = Airframe::new(0.35);
        for (vt, altitude, gamma_deg, turn_rate) in [
            (502.0 * FT, 0.0, 0.0, 0.3),
            (200.0, 3000.0, 0.0, 0.1),
            (150.0, 0.0, 10.0, -0.2),
            (250.0, 8000.0, -5.0, 0.05),
        ] {
            let gamma = f64::to_radians(gamma_deg);
            let req = TrimRequest {
                vt,
                altitude,
                gamma,
                psi: -1.0,
                kind: TrimKind::Turn { turn_rate },
            };
            let t = trim(&req, &af).unwrap();
            assert_steady(&t, &af);
            let rates = euler_rates(&Euler::new(t.phi, t.theta, req.psi), &t.state.body.omega);
            assert!(
                (rates.z - turn_rate).abs() < 1e-12
                    && rates.x.abs() < 1e-12
                    && rates.y.abs() < 1e-12
            );
            assert!(t.phi.signum() == turn_rate.signum());
            let e = evaluate(&t.state, &t.controls, &Vector3::zeros(), &af);
            let velocity_ned = e.derivative.body.pos_ned;
            assert!(
                (-velocity_ned.z - vt * gamma.sin()).abs() < 1e-9,
                "climb rate"
            );
            // the velocity turns about the vertical at ψ̇: a = ψ̇ ẑ × v, f = a - g
            let acceleration = Vector3::new(0.0, 0.0, turn_rate).cross(&velocity_ned);
            let force_ned = t.state.body.attitude * e.specific_force;
            assert!((force_ned - (acceleration - Vector3::new(0.0, 0.0, af.g))).amax() < 1e-9);
            if gamma == 0.0 {
                // level: load factor sqrt(1 + G²); nz ≈ 1 / cos φ (exact for alpha = beta = 0)
                let g_turn = turn_rate * vt / af.g;
                assert!(
                    (e.specific_force.norm() / af.g - (1.0 + g_turn * g_turn).sqrt()).abs() < 1e-10
                );
                // (the exact statement is in wind axes; body-axis nz drifts from it with alpha:
                // 5.5 % at the book's 0.3 rad/s turn, alpha 0.25 rad)
                let nz = -e.specific_force.z / af.g;
                assert!(
                    (nz * t.phi.cos() - 1.0).abs() < 0.06,
                    "nz {nz}, phi {}",
                    t.phi
                );
            }
        }
    }

    #[test]
    fn pull_up_holds_the_requested_pitch_rate() {
        let af = Airframe::new(0.35);
        for (vt, pitch_rate) in [(502.0 * FT, 0.1), (500.0 * FT, 0.2), (200.0, 0.05)] {
            let req = TrimRequest {
                vt,
                altitude: 0.0,
                gamma: 0.0,
                psi: 0.0,
                kind: TrimKind::PullUp { pitch_rate },
            };
            let t = trim(&req, &af).unwrap();
            assert_steady(&t, &af);
            assert_eq!(t.state.body.omega, Vector3::new(0.0, pitch_rate, 0.0));
            assert_eq!((t.phi, t.theta), (0.0, t.alpha));
            // the engine's angular momentum needs some aileron and rudder
            assert!(t.controls.aileron != 0.0 && t.controls.rudder != 0.0);
            // the path curves up at Q: normal specific force vt Q + g on a level path (cos beta:
            // the trim has a hair of sideslip)
            let e = evaluate(&t.state, &t.controls, &Vector3::zeros(), &af);
            let force_ned = t.state.body.attitude * e.specific_force;
            let expected = vt * t.beta.cos() * pitch_rate + af.g;
            assert!((force_ned.z + expected).abs() < 1e-9, "{force_ned}");
            assert!(force_ned.xy().amax() < 1e-9, "{force_ned}");
        }
    }

    #[test]
    fn trims_converge_over_the_envelope() {
        let af = Airframe::new(0.35);
        let mut requests = Vec::new();
        let kinds = [
            TrimKind::WingsLevel,
            TrimKind::Turn { turn_rate: 0.05 },
            TrimKind::Turn { turn_rate: -0.2 },
            TrimKind::PullUp { pitch_rate: 0.1 },
        ];
        for vt in [100.0, 200.0, 300.0] {
            for altitude in [0.0, 6000.0] {
                for gamma_deg in [-10.0f64, 0.0, 10.0] {
                    for kind in kinds {
                        requests.push(TrimRequest {
                            vt,
                            altitude,
                            gamma: gamma_deg.to_radians(),
                            psi: 0.0,
                            kind,
                        });
                    }
                }
            }
        }
        // wings level up to 12 km and ±30°
        for vt in [100.0, 150.0, 200.0, 300.0] {
            for gamma_deg in [-30.0f64, 0.0, 30.0] {
                requests.push(wings_level(vt, 12000.0, gamma_deg.to_radians()));
            }
        }
        // pull-ups at 500 ft/s up to 0.2 rad/s
        for pitch_rate in [0.05, 0.1, 0.15, 0.2] {
            requests.push(TrimRequest {
                vt: 500.0 * FT,
                altitude: 0.0,
                gamma: 0.0,
                psi: 0.0,
                kind: TrimKind::PullUp { pitch_rate },
            });
        }
        let failures: Vec<String> = requests
            .iter()
            .filter_map(|req| match trim(req, &af) {
                Ok(t) if t.residual < 1e-9 => None,
                Ok(t) => Some(format!("{req:?}: residual {}", t.residual)),
                Err(e) => Some(format!("{req:?}: {e}")),
            })
            .collect();
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    /// Stevens & Lewis Table 3.6-2 (`docs/data.md`): steady wings-level flight at sea level,
    /// xcg 0.35, as printed: airspeed ft/s, throttle, alpha deg, elevator deg.
    const TABLE_3_6_2: [(f64, &str, &str, &str); 16] = [
        (130.0, "0.816", "45.6", "20.1"),
        (140.0, "0.736", "40.3", "-1.36"),
        (150.0, "0.619", "34.6", "0.173"),
        (170.0, "0.464", "27.2", "0.621"),
        (200.0, "0.287", "19.7", "0.723"),
        (260.0, "0.148", "11.6", "-0.09"),
        (300.0, "0.122", "8.49", "-0.591"),
        (350.0, "0.107", "5.87", "-0.539"),
        (400.0, "0.108", "4.16", "-0.591"),
        (440.0, "0.113", "3.19", "-0.671"),
        (500.0, "0.137", "2.14", "-0.756"),
        (540.0, "0.16", "1.63", "-0.798"),
        (600.0, "0.2", "1.04", "-0.846"),
        (640.0, "0.23", "0.742", "-0.871"),
        (700.0, "0.282", "0.382", "-0.9"),
        (800.0, "0.378", "-0.045", "-0.943"),
    ];

    /// Whether `value` is `printed` to its last printed digit.
    fn as_printed(value: f64, printed: &str) -> bool {
        let decimals = printed.split('.').nth(1).map_or(0, str::len);
        let expected: f64 = printed.parse().unwrap();
        (value - expected).abs() <= 0.5 * 10f64.powi(-(decimals as i32))
    }

    #[test]
    fn level_flight_from_130_to_800_ft_s_matches_table_3_6_2() {
        let af = Airframe::new(0.35);
        let mut failures = Vec::new();
        for (vt, throttle, alpha, elevator) in TABLE_3_6_2 {
            let t = trim(&wings_level(vt * FT, 0.0, 0.0), &af).unwrap();
            assert_steady(&t, &af);
            let ours = [
                t.controls.throttle,
                t.alpha * RTOD,
                t.controls.elevator * RTOD,
            ];
            for ((name, value), printed) in ["throttle", "alpha", "elevator"]
                .iter()
                .zip(ours)
                .zip([throttle, alpha, elevator])
            {
                if !as_printed(value, printed) {
                    failures.push(format!("{vt} ft/s: {name} {value:.5}, printed {printed}"));
                }
            }
            // only the slowest lies outside the data: alpha 45.6° beyond the tables' 45°
            assert_eq!(
                t.outside_data.len(),
                usize::from(vt == 130.0),
                "{vt}: {:?}",
                t.outside_data
            );
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    #[test]
    fn a_trim_outside_the_data_is_a_trim_that_says_so() {
        let af = Airframe::new(0.35);
        let t = trim(&wings_level(130.0 * FT, 0.0, 0.0), &af).unwrap();
        assert!(t.residual < 1e-9);
        let [warning] = &t.outside_data[..] else {
            panic!("{:?}", t.outside_data)
        };
        assert!(
            warning.contains("alpha 45.59°") && warning.contains("outside the data"),
            "{warning}"
        );
    }

    #[test]
    fn too_slow_to_fly_is_an_error_with_the_residual() {
        let af = Airframe::new(0.35);
        // the equations have a root there, but at alpha 45.1° and elevator 257°: no surface
        // deflects so far
        let e = trim(&wings_level(30.0, 0.0, 0.0), &af).unwrap_err();
        assert!(
            e.to_string().contains("elevator 257.3°") && e.to_string().contains("max residual"),
            "{e}"
        );
        assert!(trim(&wings_level(0.0, 0.0, 0.0), &af).is_err());
    }
}
