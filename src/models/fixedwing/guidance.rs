//! Flight-path guidance by required acceleration (the paper's Fig. 2, layers 1-3; docs/control.md):
//! the path's look-ahead point gives the required acceleration (L1 guidance, which holds the
//! arc's curvature), and the specific force the wings must make for it gives the load factor and
//! the bank angle, taken relative to the body so that a vertical climb has no singularity.

use nalgebra::{UnitQuaternion, Vector3};

use super::path::{Path, Projection};
use crate::math::real::Real;
use crate::variables;

// The gains, the inputs and the outputs, declared as the FMU's variables (names, units, defaults).
variables! {
    /// The guidance law's gains and limits (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gains {
        /// Look-ahead distance along the path, as time at the ground speed
        lookahead_time: f64 = parameter("s", 2.0).range(0.05, 60.0),
        /// Shortest look-ahead distance
        lookahead_min: f64 = parameter("m", 50.0).range(1.0, f64::INFINITY),
        /// K of the required acceleration K V^2/L (2: L1 guidance)
        l1_gain: f64 = parameter("1", 2.0).range(0.0, 20.0),
        /// Along-path acceleration per m/s of airspeed error
        speed_gain: f64 = parameter("1/s", 0.5).range(0.0, 20.0),
        /// Largest load-factor command
        nz_max: f64 = parameter("1", 9.0).range(0.0, 50.0),
        /// Smallest (most negative) load-factor command
        nz_min: f64 = parameter("1", -2.0).range(-50.0, 0.0),
        /// Lift demands below this (in g) are met by pushing (negative g) rather than by rolling over
        push_limit: f64 = parameter("1", 0.5).range(0.0, 50.0),
        /// Lift (in g) below which the bank error fades out to zero
        bank_fade: f64 = parameter("1", 0.5).range(1e-3, 10.0),
        /// Gravity used for the specific force
        gravity: f64 = parameter("m/s2", 9.80665).range(0.0, 100.0),
    }

    /// The aircraft's sensed state.
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    pub struct Inputs {
        /// Position north
        pos_n: f64 = input("m", 0.0),
        /// Position east
        pos_e: f64 = input("m", 0.0),
        /// Altitude (positive up)
        h: f64 = input("m", 0.0),
        /// Ground velocity north
        vel_n: f64 = input("m/s", 0.0),
        /// Ground velocity east
        vel_e: f64 = input("m/s", 0.0),
        /// Ground velocity down
        vel_d: f64 = input("m/s", 0.0),
        /// True airspeed
        vt: f64 = input("m/s", 0.0),
        /// Angle of attack
        alpha: f64 = input("rad", 0.0),
        /// Sideslip angle
        beta: f64 = input("rad", 0.0),
        /// Roll angle
        phi: f64 = input("rad", 0.0),
        /// Pitch angle
        theta: f64 = input("rad", 0.0),
        /// Heading
        psi: f64 = input("rad", 0.0),
    }

    /// The commands for the autopilot and where on the path the guidance is.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Load factor the wings must make
        nz_cmd: f64 = output("1"),
        /// Roll from the present attitude that points the lift where the required specific force is (+ right wing down)
        bank_error: f64 = output("rad"),
        /// Airspeed command: the path's speed
        vt_cmd: f64 = output("m/s"),
        /// Distance from the aircraft to the nearest point of the path
        path_error: f64 = output("m"),
        /// Distance along the path of the nearest point
        path_s: f64 = output("m"),
        /// Nearest point of the path, north
        path_n: f64 = output("m"),
        /// Nearest point of the path, east
        path_e: f64 = output("m"),
        /// Nearest point of the path, altitude
        path_h: f64 = output("m"),
        /// Look-ahead point, north
        lookahead_n: f64 = output("m"),
        /// Look-ahead point, east
        lookahead_e: f64 = output("m"),
        /// Look-ahead point, altitude
        lookahead_h: f64 = output("m"),
        /// Required acceleration, north
        accel_n: f64 = output("m/s2"),
        /// Required acceleration, east
        accel_e: f64 = output("m/s2"),
        /// Required acceleration, down
        accel_d: f64 = output("m/s2"),
    }
}

/// What the aircraft is doing, from its sensors (over any [`Real`]: in dual numbers for the
/// exact derivatives of Model Exchange).
#[derive(Clone, Copy, Debug)]
pub struct Aircraft<T: Real = f64> {
    pub position: Vector3<T>,
    pub ground_velocity: Vector3<T>,
    /// Velocity relative to the air, NED.
    pub air_velocity: Vector3<T>,
    pub attitude: UnitQuaternion<T>,
}

#[derive(Clone, Copy, Debug)]
pub struct Command<T: Real = f64> {
    /// Required acceleration, NED, m/s².
    pub acceleration: Vector3<T>,
    pub lookahead: Vector3<T>,
    /// Load factor the wings must make.
    pub nz: T,
    /// Roll angle from the body's present attitude to the one that points the lift along
    /// the required specific force, rad (+ right wing down).
    pub bank_error: T,
    pub projection: Projection<T>,
}

/// `x` but at least `lo` (as `f64::max` for a finite `x`), on its value.
fn at_least<T: Real>(x: T, lo: f64) -> T {
    x.clamp_re(lo, f64::INFINITY)
}

/// The required acceleration toward the look-ahead point (docs/control.md, step 2).
/// Returns the acceleration, the look-ahead point and the path's curvature there.
pub fn required_acceleration<T: Real>(
    path: &Path,
    nearest: &Projection<T>,
    aircraft: &Aircraft<T>,
    gains: &Gains,
) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
    let v = aircraft.ground_velocity;
    let speed = at_least(v.norm(), 1.0);
    let v_hat = v / speed;
    let reach = at_least(speed * gains.lookahead_time, gains.lookahead_min);
    let ahead = path.at(nearest.s + reach);
    let lookahead = ahead.point;
    let to_lookahead = lookahead - aircraft.position;
    let distance = at_least(to_lookahead.norm(), 1.0);
    let l_hat = to_lookahead / distance;
    // The look-ahead point lies on the path, so on an arc the chord geometry makes this
    // exactly V²/R toward the centre (sin η = d / 2R for a chord d): the curvature
    // feed-forward is already in it, and it rises before the arc begins.
    let pursuit =
        (l_hat - v_hat * l_hat.dot(&v_hat)) * (T::from(gains.l1_gain) * speed * speed / distance);
    (pursuit, lookahead, ahead.curvature)
}

/// Load factor and bank error for a required acceleration and along-path acceleration
/// (docs/control.md, step 3): f = a_req + a_t v̂ − g; its part f⊥ across the air velocity is
/// lift.
///
/// - The bank error is the roll, taken relative to the body, that points the body's lift
///   axis (−z) along f⊥; the load-factor command is the part of f⊥ along that axis now, so
///   the aircraft unloads while it rolls and pushes while it is still inverted.
/// - Small demands (below `push_limit` g) are met by pushing rather than rolling over: the
///   roll is folded into ±90°, the load factor taking the sign.
/// - Where little lift is needed (a vertical climb) its direction says little, so the roll
///   aims at f⊥ + bank_fade·g·n̂, with n̂ the direction the path will curve next (at the
///   look-ahead point): the aircraft rolls into the plane of the coming arc while unloaded.
pub fn lift_command<T: Real>(
    acceleration: &Vector3<T>,
    along: T,
    next_turn: &Vector3<T>,
    aircraft: &Aircraft<T>,
    gains: &Gains,
) -> (T, T) {
    let w = aircraft.air_velocity;
    let w_hat = w / at_least(w.norm(), 1.0);
    let v_hat = aircraft.ground_velocity / at_least(aircraft.ground_velocity.norm(), 1.0);
    let f = acceleration + v_hat * along - Vector3::new(0.0, 0.0, gains.gravity).map(T::from);
    let lift = f - w_hat * f.dot(&w_hat);
    let turn = next_turn - w_hat * next_turn.dot(&w_hat);
    let turn = if turn.norm().re() > 1e-9 {
        turn.normalize()
    } else {
        Vector3::zeros()
    };
    let reference = lift + turn * T::from(gains.bank_fade * gains.gravity);
    let body = aircraft.attitude.inverse_transform_vector(&reference);
    let mut bank_error = body.y.atan2(-body.z);
    if reference.norm().re() < gains.push_limit * gains.gravity
        && bank_error.re().abs() > std::f64::consts::FRAC_PI_2
    {
        bank_error -= T::from(std::f64::consts::PI.copysign(bank_error.re()));
    }
    let fade =
        (reference.norm() / (gains.bank_fade * gains.gravity)).clamp_re(f64::NEG_INFINITY, 1.0);
    let nz = -aircraft.attitude.inverse_transform_vector(&lift).z / gains.gravity;
    (nz.clamp_re(gains.nz_min, gains.nz_max), bank_error * fade)
}

/// The whole guidance law at one instant; `progress` is the path distance reached so far.
/// Over any [`Real`]: in `f64` for Co-Simulation's step, in dual numbers for the exact
/// derivatives of Model Exchange (the path's piece and the progress held).
pub fn guide<T: Real>(
    path: &Path,
    progress: f64,
    aircraft: &Aircraft<T>,
    airspeed: T,
    gains: &Gains,
) -> Command<T> {
    let nearest = path.project_real(&aircraft.position, progress, 3000.0);
    let (acceleration, lookahead, next_turn) =
        required_acceleration(path, &nearest, aircraft, gains);
    let along = (T::from(path.speed) - airspeed) * gains.speed_gain;
    let (nz, bank_error) = lift_command(&acceleration, along, &next_turn, aircraft, gains);
    Command {
        acceleration,
        lookahead,
        nz,
        bank_error,
        projection: nearest,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::Euler;
    use crate::models::fixedwing::path::PAPER_PATH;

    const GAINS: Gains = Gains {
        lookahead_time: 1.5,
        lookahead_min: 50.0,
        l1_gain: 2.0,
        speed_gain: 0.5,
        nz_max: 9.0,
        nz_min: -3.0,
        push_limit: 0.5,
        bank_fade: 0.2,
        gravity: 9.80665,
    };

    fn level(position: Vector3<f64>, heading: f64, speed: f64) -> Aircraft {
        let velocity = Vector3::new(heading.cos(), heading.sin(), 0.0) * speed;
        Aircraft {
            position,
            ground_velocity: velocity,
            air_velocity: velocity,
            attitude: Euler::new(0.0, 0.0, heading).to_quaternion(),
        }
    }

    #[test]
    fn on_a_straight_path_level_flight_needs_one_g_and_no_bank() {
        let path = Path::parse("start 0 0 0 heading 0 gamma 0 speed 150\nline 5000").unwrap();
        let c = guide(
            &path,
            0.0,
            &level(Vector3::new(100.0, 0.0, 0.0), 0.0, 150.0),
            150.0,
            &GAINS,
        );
        assert!(c.acceleration.norm() < 1e-9);
        assert!(
            (c.nz - 1.0).abs() < 1e-12 && c.bank_error.abs() < 1e-12,
            "{c:?}"
        );
    }

    #[test]
    fn right_of_the_path_it_banks_left_toward_it() {
        let path = Path::parse("start 0 0 0 heading 0 gamma 0 speed 150\nline 5000").unwrap();
        let c = guide(
            &path,
            0.0,
            &level(Vector3::new(100.0, 20.0, 0.0), 0.0, 150.0),
            150.0,
            &GAINS,
        );
        // Roll left; until it has rolled, the lift axis is asked for no more than now.
        assert!(
            c.acceleration.y < 0.0 && c.bank_error < 0.0 && (c.nz - 1.0).abs() < 1e-9,
            "{c:?}"
        );
    }

    #[test]
    fn on_the_pull_up_it_asks_for_v_squared_over_r_plus_one_g() {
        let path = Path::parse(PAPER_PATH).unwrap();
        // At the bottom of the quarter circle, on the path, at the path speed.
        let aircraft = level(Vector3::new(122.0, 0.0, 0.0), 0.0, 156.0);
        let c = guide(&path, 122.0, &aircraft, 156.0, &GAINS);
        let expected = 1.0 + 156.0f64.powi(2) / 518.0 / 9.80665;
        assert!(
            (c.nz - expected).abs() < 1e-9,
            "nz {} expected about {expected}",
            c.nz
        );
        assert!(c.bank_error.abs() < 1e-9);
    }

    #[test]
    fn climbing_vertically_the_bank_is_taken_from_the_body_without_singularity() {
        let path = Path::parse(PAPER_PATH).unwrap();
        // Vertical at the top of the first arc, belly... lift pointing south as after the pull-up.
        let s = 122.0 + 518.0 * std::f64::consts::FRAC_PI_2 + 244.0;
        let on_path = path.at(s);
        let attitude = Euler::new(0.0, std::f64::consts::FRAC_PI_2, 0.0).to_quaternion();
        let velocity = on_path.tangent * 120.0;
        let aircraft = Aircraft {
            position: on_path.point,
            ground_velocity: velocity,
            air_velocity: velocity,
            attitude,
        };
        let c = guide(&path, s, &aircraft, 120.0, &GAINS);
        // The next arc turns east: the lift must point east, a quarter roll to the right.
        assert!(c.nz.is_finite() && c.bank_error.is_finite());
        assert!(
            (c.bank_error - std::f64::consts::FRAC_PI_2).abs() < 0.05,
            "{}",
            c.bank_error
        );
    }
}
