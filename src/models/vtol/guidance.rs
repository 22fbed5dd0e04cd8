//! The VTOL flight-path and velocity controller (the paper's Fig. 8, upper layer; the part the
//! paper left unfinished): flies a [`Mission`] and commands pitch, roll, yaw and altitude to
//! an attitude and altitude controller.
//!
//! - **Position → velocity.** A goto flies the straight leg from the previous target to its
//!   waypoint: along the leg at the leg speed, slowing down near its end on the square-root
//!   profile v = √(2 a (d − a/(2k²))) that brakes at `max_accel` a, linear (v = k d,
//!   k = `position_gain`) within a/k² of the end; the cross-track error is fed back at k; the
//!   command is limited to the leg speed. Hovering (and every item that does not move) holds
//!   the target position with the same law. The velocity command changes at most at
//!   `max_accel`, so a leg starts smoothly.
//! - **Velocity → acceleration**: PI on the ground-velocity error, plus the velocity
//!   command's own rate and a drag feed-forward ∝ the velocity command (the momentum drag
//!   makes the vehicle's speed decay with a time constant of about m/ṁ), limited in
//!   magnitude to g tan(max_tilt) without turning it.
//! - **Acceleration → tilt.** The horizontal acceleration in the heading frame (the NED
//!   acceleration rotated by −ψ) needs θ = −atan(a_x/g) (nose down to go forward: a ducted
//!   fan pitched nose up moves backwards) and φ = atan(a_y cos θ/g) (roll right to go right).
//! - **Altitude and heading** profiles: the altitude command moves toward the item's altitude
//!   at the item's vertical rate, that rate changing at most at `vertical_accel` and braking
//!   on the square-root profile (linear at `vertical_gain` near the end); the rate is given to
//!   the altitude controller as a feed-forward. The heading command turns toward the item's
//!   heading at `yaw_rate`.
//! - **Takeoff** holds the tilt commands at zero until `liftoff_height` above where it began;
//!   **land** descends at `climb_rate` toward `flare_height` above the start altitude (the
//!   ground, if it started there), at the land rate plus 1/s × the height above it when that
//!   is less, then at the land rate, and detects the touchdown when, once it has
//!   been descending at half the land rate or more, the vertical speed is below
//!   `touchdown_speed` for `touchdown_time` while the altitude is less than
//!   `touchdown_height` above the start altitude (the legs on the ground the flight started
//!   from) or stays `touchdown_margin` above its command (elsewhere: a gust that stalls the
//!   descent for a moment is no touchdown); landed, it commands the altitude `landed_depth`
//!   below the ground and the tilt to zero, so the altitude controller takes the rotor down.

use std::f64::consts::PI;

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::mission::{Item, Mission};
use crate::math::attitude::wrap_pi;
use crate::math::real::Real;
use crate::variables;

const DEG: f64 = PI / 180.0;
const INF: f64 = f64::INFINITY;

// The gains, the inputs and the outputs, declared as the FMU's variables (names, units, defaults).
variables! {
    /// The guidance law's gains, limits and thresholds (fixed parameters).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Gains {
        /// Horizontal speed of a goto that gives none (and of no speed item before it); also the speed limit of position holds
        speed: f64 = parameter("m/s", 2.0).range(1e-3, INF),
        /// Vertical speed of altitude changes and of a takeoff that gives no rate; a landing's descent down to flare_height
        climb_rate: f64 = parameter("m/s", 1.0).range(1e-3, INF),
        /// Largest rate of change of the altitude profile's climb rate, and its braking
        vertical_accel: f64 = parameter("m/s2", 1.0).range(1e-3, INF),
        /// Climb rate of the altitude profile per m still to go, near its end
        vertical_gain: f64 = parameter("1/s", 2.0).range(1e-3, 100.0),
        /// Descent rate of a landing below flare_height when land gives no rate
        land_rate: f64 = parameter("m/s", 0.3).range(1e-3, INF),
        /// Height above the altitude at initialization (the ground, when starting on it) below which a landing descends at its land rate
        flare_height: f64 = parameter("m", 1.0).range(0.0, INF),
        /// Rate at which the heading command turns to a new heading
        yaw_rate: f64 = parameter("rad/s", 30.0 * DEG).range(1e-6, INF),
        /// Velocity command per m of position error (along and across the leg)
        position_gain: f64 = parameter("1/s", 0.8).range(0.0, 100.0),
        /// Largest rate of change of the velocity command, and the braking of the approach to a waypoint
        max_accel: f64 = parameter("m/s2", 1.5).range(1e-3, INF),
        /// Time constant with which the velocity command follows the position loop (0: at once); keeps position noise out of the acceleration feed-forward
        velocity_smoothing: f64 = parameter("s", 0.3).range(0.0, 60.0),
        /// Horizontal acceleration command per m/s of velocity error
        velocity_gain: f64 = parameter("1/s", 2.0).range(0.0, 100.0),
        /// Horizontal acceleration per m of integrated velocity error (takes out wind and drag)
        velocity_integral_gain: f64 = parameter("1/s2", 0.5).range(0.0, 100.0),
        /// Largest acceleration the velocity integrator may hold
        velocity_integral_limit: f64 = parameter("m/s2", 4.0).range(0.0, INF),
        /// Horizontal acceleration feed-forward per m/s of velocity command (the momentum drag's m_dot/m, about 0.54 1/s in hover)
        drag_feedforward: f64 = parameter("1/s", 0.5).range(0.0, 100.0),
        /// Largest tilt the acceleration command may ask for
        max_tilt: f64 = parameter("rad", 30.0 * DEG).range(0.0, 80.0 * DEG),
        /// A goto is done within this horizontal distance of its waypoint ...
        arrival_radius: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... within this distance of its altitude (also a takeoff) ...
        arrival_height: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... and below this ground speed
        arrival_speed: f64 = parameter("m/s", 0.3).range(0.0, INF),
        /// A goto that has lasted this long beyond the time its leg takes at its speed is done within twice arrival_radius at any speed (in turbulence the vehicle may never be within the radius and the speed at once; the next item holds the waypoint on)
        arrival_timeout: f64 = parameter("s", 3.0).range(0.0, INF),
        /// A yaw item is done within this heading error
        yaw_tolerance: f64 = parameter("rad", 2.0 * DEG).range(0.0, PI),
        /// A takeoff commands no tilt until this far above where it began (the legs are on the ground)
        liftoff_height: f64 = parameter("m", 0.1).range(0.0, INF),
        /// Touchdown: the altitude is less than this above the altitude at initialization (the ground the flight started from, on which the legs stand at that altitude) ...
        touchdown_height: f64 = parameter("m", 0.15).range(0.0, INF),
        /// ... or, elsewhere, stays this far above the descending altitude command (more than a gust that stalls the descent in the air leaves) ...
        touchdown_margin: f64 = parameter("m", 0.3).range(0.0, INF),
        /// ... with a vertical speed below this (the legs' bounce and the sensor's noise stay below it) ...
        touchdown_speed: f64 = parameter("m/s", 0.15).range(0.0, INF),
        /// ... for this long; a land followed by more items ends this long after the touchdown
        touchdown_time: f64 = parameter("s", 0.05).range(0.0, INF),
        /// Landed, the altitude command is this far below the vehicle, so the altitude controller takes the rotor down
        landed_depth: f64 = parameter("m", 5.0).range(0.0, INF),
        /// Gravity, for the tilt that gives an acceleration
        gravity: f64 = parameter("m/s2", 9.80665).range(1e-3, 100.0),
    }

    /// The commands for the attitude controller and what the guidance is doing.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Roll command (+ right side down: moves right)
        phi_cmd: f64 = output("rad"),
        /// Pitch command (+ nose up: moves backwards)
        theta_cmd: f64 = output("rad"),
        /// Heading command, in (-pi, pi]
        psi_cmd: f64 = output("rad"),
        /// Altitude command (positive up)
        h_cmd: f64 = output("m"),
        /// Climb rate of the altitude command (feed-forward for the altitude controller)
        climb_rate_cmd: f64 = output("m/s"),
        /// Mission item being flown: 1 for the first, ...; the number of items + 1 once the mission is complete (then the position is held)
        phase: i32 = integer_output(),
        /// true after a landing's touchdown, until the next item (connect to the attitude controller's landed: it takes the rotor down); false otherwise
        // false at the start whatever the knowns (a touchdown takes time): declared so, it is no
        // part of an initialization loop through the attitude controller, which OMSimulator
        // 2.1.3 cannot solve with a Boolean in it.
        landed: bool = boolean_output().initially_depends_on(&[]),
        /// Position being flown to or held, north
        target_n: f64 = output("m"),
        /// Position being flown to or held, east
        target_e: f64 = output("m"),
        /// Altitude the altitude command moves to
        target_h: f64 = output("m"),
        /// Horizontal distance to the target position
        distance_to_target: f64 = output("m"),
        /// Ground velocity command, north (0 in attitude items and on the ground)
        vel_n_cmd: f64 = output("m/s"),
        /// Ground velocity command, east
        vel_e_cmd: f64 = output("m/s"),
    }

    /// What the guidance measures: position (north, east, altitude up), ground velocity
    /// (north, east, down) and heading.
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
        /// Heading
        psi: f64 = input("rad", 0.0),
    }
}

/// The guidance's memory (all an FMU state keeps of it beyond its variables).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Index of the item being flown; the number of items once the mission is complete.
    pub item: usize,
    /// When the item began, s.
    pub item_start: f64,
    /// Target position (north, east) and where the leg to it began.
    pub target: Vector2<f64>,
    pub leg_start: Vector2<f64>,
    /// Altitude the profile moves to, and the profile (the altitude command), m, and its climb
    /// rate, m/s.
    pub target_h: f64,
    pub h_cmd: f64,
    pub climb_rate: f64,
    /// Heading the profile turns to, and the heading command, rad.
    pub target_psi: f64,
    pub psi_cmd: f64,
    /// Integral of the velocity error (its acceleration command), m/s².
    pub velocity_integral: Vector2<f64>,
    /// The acceleration-limited ground velocity command, m/s.
    pub velocity_cmd: Vector2<f64>,
    /// Altitude at the start of the item (takeoff) and of the whole flight (land), m.
    pub item_start_h: f64,
    pub home_h: f64,
    /// How long the touchdown condition has held, s; whether the landing has been descending
    /// (so a stop means the ground); whether the vehicle has landed.
    pub touchdown_timer: f64,
    pub descending: bool,
    pub landed: bool,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Commands {
    pub phi: f64,
    pub theta: f64,
    pub psi: f64,
    pub h: f64,
    /// Rate of the altitude command, m/s.
    pub climb_rate: f64,
    pub velocity: Vector2<f64>,
}

impl State {
    /// The state at the start of a mission, at the vehicle's present position and heading.
    pub fn start(mission: &Mission, u: &Inputs, time: f64) -> State {
        let here = Vector2::new(u.pos_n, u.pos_e);
        let mut state = State {
            item: 0,
            item_start: time,
            target: here,
            leg_start: here,
            target_h: u.h,
            h_cmd: u.h,
            climb_rate: 0.0,
            target_psi: u.psi,
            psi_cmd: u.psi,
            velocity_integral: Vector2::zeros(),
            velocity_cmd: Vector2::new(u.vel_n, u.vel_e),
            item_start_h: u.h,
            home_h: u.h,
            touchdown_timer: 0.0,
            descending: false,
            landed: false,
        };
        state.begin(mission, u, time);
        state
    }

    /// Sets up the item `self.item` beginning at `time`.
    fn begin(&mut self, mission: &Mission, u: &Inputs, time: f64) {
        self.item_start = time;
        self.item_start_h = u.h;
        self.touchdown_timer = 0.0;
        self.descending = false;
        self.leg_start = self.target;
        match mission.items.get(self.item) {
            Some(Item::Takeoff { altitude, .. }) => self.target_h = *altitude,
            Some(Item::Goto {
                north,
                east,
                altitude,
                ..
            }) => {
                self.target = Vector2::new(*north, *east);
                self.target_h = *altitude;
            }
            Some(Item::Yaw { heading }) => self.target_psi = wrap_pi(*heading),
            Some(Item::Attitude { yaw, altitude, .. }) => {
                if let Some(y) = yaw {
                    self.target_psi = wrap_pi(*y);
                }
                if let Some(a) = altitude {
                    self.target_h = *a;
                }
            }
            Some(Item::Land { .. }) | Some(Item::Hover { .. }) | None => {}
        }
    }

    /// Ends the item being flown; the next begins.
    fn finish(&mut self, mission: &Mission, u: &Inputs, time: f64) {
        match mission.items.get(self.item) {
            // an open attitude schedule has taken the vehicle somewhere: hold it there
            Some(Item::Attitude { .. }) => {
                self.target = Vector2::new(u.pos_n, u.pos_e);
                self.velocity_integral = Vector2::zeros();
            }
            // back to flying from where it landed
            Some(Item::Land { .. }) => {
                self.landed = false;
                self.h_cmd = u.h;
                self.target_h = u.h;
                self.climb_rate = 0.0;
                self.velocity_integral = Vector2::zeros();
            }
            _ => {}
        }
        self.item += 1;
        self.begin(mission, u, time);
    }

    /// Whether the item being flown is done at `time`.
    fn done(&self, mission: &Mission, u: &Inputs, g: &Gains, time: f64) -> bool {
        let elapsed = time - self.item_start;
        let at_altitude =
            (u.h - self.target_h).abs() < g.arrival_height && self.h_cmd == self.target_h;
        let distance = length(self.target - Vector2::new(u.pos_n, u.pos_e));
        let speed = length(Vector2::new(u.vel_n, u.vel_e));
        match mission.items.get(self.item) {
            Some(Item::Takeoff { .. }) => at_altitude,
            Some(Item::Goto {
                speed: leg_speed, ..
            }) => {
                // the leg at its speed, with the start and the braking at max_accel
                let leg_speed = leg_speed.unwrap_or(g.speed);
                let leg_time =
                    length(self.target - self.leg_start) / leg_speed + leg_speed / g.max_accel;
                at_altitude
                    && ((distance < g.arrival_radius && speed < g.arrival_speed)
                        || (distance < 2.0 * g.arrival_radius
                            && reached(elapsed, leg_time + g.arrival_timeout)))
            }
            Some(Item::Hover { duration }) => reached(elapsed, *duration),
            Some(Item::Yaw { .. }) => {
                self.psi_cmd == self.target_psi
                    && wrap_pi(u.psi - self.target_psi).abs() < g.yaw_tolerance
            }
            // the last land is never done: the vehicle stays on the ground
            Some(Item::Land { .. }) => {
                self.landed
                    && self.item + 1 < mission.items.len()
                    && reached(self.touchdown_timer, g.touchdown_time)
            }
            Some(Item::Attitude { duration, .. }) => reached(elapsed, *duration),
            None => false,
        }
    }
}

/// The length of a horizontal vector, without overflow; over any [`Real`] (at zero with the
/// symmetric slope 0).
pub fn length<T: Real>(v: Vector2<T>) -> T {
    let l = v.x.hypot(v.y);
    if T::DUAL && l.re() == 0.0 {
        T::from(0.0)
    } else {
        l
    }
}

/// `v` shortened to at most `most` (kept if shorter).
fn limited<T: Real>(v: Vector2<T>, most: f64) -> Vector2<T> {
    let l = length(v);
    if l.re() > most {
        v * (T::from(most) / l)
    } else {
        v
    }
}

/// The speed that brings the vehicle to rest in `distance`: linear (`gain` × distance) near
/// the end, braking at `accel` farther out, continuous in value and slope.
pub fn approach_speed<T: Real>(distance: T, gain: f64, accel: f64) -> T {
    // |distance|, with the slope of the side it lies on (the linear part's slope at 0)
    let negative = distance.re().is_sign_negative();
    let d = if negative { -distance } else { distance };
    let linear_limit = accel / (gain * gain);
    let speed = if gain <= 0.0 {
        (d * (2.0 * accel)).sqrt()
    } else if d.re() <= linear_limit || accel <= 0.0 {
        d * gain
    } else {
        ((d - 0.5 * linear_limit) * (2.0 * accel)).sqrt()
    };
    if negative {
        -speed
    } else {
        speed
    }
}

/// The horizontal velocity command that flies from `leg_start` to `target` at `speed` (a
/// hold when they coincide), slowing down near the target.
pub fn velocity_command<T: Real>(
    position: Vector2<T>,
    leg_start: Vector2<f64>,
    target: Vector2<f64>,
    speed: f64,
    gain: f64,
    accel: f64,
) -> Vector2<T> {
    let to_target = target.map(T::from) - position;
    let leg = target - leg_start;
    let command = if length(leg) > 1e-6 {
        let along_unit = (leg / length(leg)).map(T::from);
        let along = along_unit.dot(&to_target);
        let cross = to_target - along_unit * along;
        along_unit * approach_speed(along, gain, accel).clamp_re(-speed, speed)
            + cross * T::from(gain)
    } else {
        let distance = length(to_target);
        if distance.re() > 0.0 {
            to_target * (approach_speed(distance, gain, accel) / distance)
        } else {
            // at the target: zero, with the linear part's slope
            to_target * T::from(gain)
        }
    };
    limited(command, speed)
}

/// Tilt commands (φ, θ) for a horizontal acceleration `accel` (north, east) at heading `psi`.
pub fn tilt_command<T: Real>(accel: Vector2<T>, psi: T, gravity: f64) -> (T, T) {
    let (s, c) = psi.sin_cos();
    let forward = c * accel.x + s * accel.y;
    let right = -s * accel.x + c * accel.y;
    let theta = (-forward).atan2(T::from(gravity));
    let phi = (right * theta.cos()).atan2(T::from(gravity));
    (phi, theta)
}

/// Moves `value` toward `target` by at most `rate` × `dt`; returns the new value and its rate.
fn ramp(value: f64, target: f64, rate: f64, dt: f64) -> (f64, f64) {
    if dt <= 0.0 {
        return (value, 0.0);
    }
    let change = (target - value).clamp(-rate * dt, rate * dt);
    // land exactly, so that "reached" is an equality
    let next = if (target - value).abs() <= rate * dt {
        target
    } else {
        value + change
    };
    (next, (next - value) / dt)
}

/// The velocity command the position loop wants for the item being flown (its leg at the
/// goto's speed, or a hold at the `speed` parameter's), over any [`Real`].
fn wanted_velocity<T: Real>(
    state: &State,
    item: Option<Item>,
    g: &Gains,
    position: Vector2<T>,
) -> Vector2<T> {
    let speed = match item {
        Some(Item::Goto { speed, .. }) => speed.unwrap_or(g.speed),
        _ => g.speed,
    };
    let (k, accel) = (g.position_gain, g.max_accel);
    velocity_command(position, state.leg_start, state.target, speed, k, accel)
}

/// Advances the guidance to `time` (by `dt`) with inputs `u` and returns the commands.
pub fn step(
    state: &mut State,
    mission: &Mission,
    u: &Inputs,
    g: &Gains,
    time: f64,
    dt: f64,
) -> Commands {
    // Items that are done give way to the next, several in one step if they take no time.
    for _ in 0..=mission.items.len() {
        if !state.done(mission, u, g, time) {
            break;
        }
        state.finish(mission, u, time);
    }
    let item = mission.items.get(state.item).copied();
    let position = Vector2::new(u.pos_n, u.pos_e);
    let velocity = Vector2::new(u.vel_n, u.vel_e);

    // Heading profile.
    let turn = wrap_pi(state.target_psi - state.psi_cmd);
    let (turned, _) = ramp(0.0, turn, g.yaw_rate, dt);
    state.psi_cmd = if turned == turn {
        state.target_psi
    } else {
        wrap_pi(state.psi_cmd + turned)
    };

    // Altitude profile: its climb rate moves toward what the item wants at `vertical_accel`.
    let wanted_rate = match item {
        Some(Item::Land { rate }) => land(state, u, g, rate.unwrap_or(g.land_rate), dt),
        _ => {
            let limit = match item {
                Some(Item::Takeoff { rate, .. }) => rate.unwrap_or(g.climb_rate),
                _ => g.climb_rate,
            };
            approach_speed(
                state.target_h - state.h_cmd,
                g.vertical_gain,
                g.vertical_accel,
            )
            .clamp(-limit, limit)
        }
    };
    if !state.landed {
        let most = g.vertical_accel * dt;
        state.climb_rate += (wanted_rate - state.climb_rate).clamp(-most, most);
        state.h_cmd += state.climb_rate * dt;
        if let Some(Item::Land { .. }) = item {
            state.target_h = state.h_cmd;
        } else if (state.target_h - state.h_cmd).abs() < 0.01 && state.climb_rate.abs() < 0.05 {
            // arrived: exactly, so that "reached" is an equality
            state.h_cmd = state.target_h;
            state.climb_rate = 0.0;
        }
    }
    let climb_rate = state.climb_rate;

    // Position and velocity.
    let on_the_ground = match item {
        Some(Item::Takeoff { .. }) => u.h < state.item_start_h + g.liftoff_height,
        _ => state.landed,
    };
    let (phi, theta, velocity_cmd) = match item {
        // not controlling the position: the velocity command follows the vehicle, so that
        // control takes over from the velocity it has
        Some(Item::Attitude { pitch, roll, .. }) => {
            state.velocity_cmd = velocity;
            (roll, pitch, Vector2::zeros())
        }
        _ if on_the_ground => {
            state.velocity_cmd = velocity;
            (0.0, 0.0, Vector2::zeros())
        }
        _ => {
            let wanted = wanted_velocity(state, item, g, position);
            let toward = if g.velocity_smoothing > 0.0 {
                (wanted - state.velocity_cmd) * (dt / g.velocity_smoothing).min(1.0)
            } else {
                wanted - state.velocity_cmd
            };
            let change = limited(toward, g.max_accel * dt);
            state.velocity_cmd += change;
            let velocity_cmd = state.velocity_cmd;
            let accel_ff = if dt > 0.0 {
                change / dt
            } else {
                Vector2::zeros()
            };
            let error = velocity_cmd - velocity;
            let accel = accel_ff
                + velocity_cmd * g.drag_feedforward
                + error * g.velocity_gain
                + state.velocity_integral;
            let max_accel = g.gravity * g.max_tilt.tan();
            // anti-windup: no integration that would push a limited command further out
            if length(accel) <= max_accel || error.dot(&accel) < 0.0 {
                let integral = state.velocity_integral + error * (g.velocity_integral_gain * dt);
                state.velocity_integral = limited(integral, g.velocity_integral_limit);
            }
            let (phi, theta) = tilt_command(limited(accel, max_accel), u.psi, g.gravity);
            (phi, theta, velocity_cmd)
        }
    };
    Commands {
        phi,
        theta,
        psi: state.psi_cmd,
        h: state.h_cmd,
        climb_rate,
        velocity: velocity_cmd,
    }
}

variables! {
    /// The continuous states of Model Exchange (`docs/model-exchange.md`): the velocity
    /// command's lag and the velocity integrator; the altitude command is the output h_cmd.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct States {
        /// The ground velocity command, north, as it follows the position loop (velocity_smoothing, max_accel)
        velocity_cmd_n: f64 = state("m/s"),
        /// The ground velocity command, east
        velocity_cmd_e: f64 = state("m/s"),
        /// Integral of the velocity error times velocity_integral_gain, north (an acceleration)
        velocity_integral_n: f64 = state("m/s2"),
        /// Integral of the velocity error times velocity_integral_gain, east
        velocity_integral_e: f64 = state("m/s2"),
    }

    /// The derivatives of the continuous states.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Derivatives {
        /// Rate of velocity_cmd_n
        der_velocity_cmd_n: f64 = derivative("der(velocity_cmd_n)", "m/s2"),
        /// Rate of velocity_cmd_e
        der_velocity_cmd_e: f64 = derivative("der(velocity_cmd_e)", "m/s2"),
        /// Rate of velocity_integral_n
        der_velocity_integral_n: f64 = derivative("der(velocity_integral_n)", "m/s3"),
        /// Rate of velocity_integral_e
        der_velocity_integral_e: f64 = derivative("der(velocity_integral_e)", "m/s3"),
        /// Rate of the altitude command h_cmd
        der_h_cmd: f64 = derivative("der(h_cmd)", "m/s"),
    }
}

/// The continuous states in Model Exchange's order: the velocity command, the velocity
/// integral, the altitude command.
pub const NX: usize = 5;

impl State {
    /// The continuous states (Model Exchange), in [`NX`]'s order.
    pub fn continuous_states(&self) -> [f64; NX] {
        let (v, i) = (self.velocity_cmd, self.velocity_integral);
        [v.x, v.y, i.x, i.y, self.h_cmd]
    }

    /// The continuous states `x` into the state.
    pub fn set_continuous_states(&mut self, x: &[f64; NX]) {
        self.velocity_cmd = Vector2::new(x[0], x[1]);
        self.velocity_integral = Vector2::new(x[2], x[3]);
        self.h_cmd = x[4];
    }
}

/// The ODE whose step [`step`] takes, for Model Exchange, over any [`Real`]: the derivatives
/// of the states `x` ([`NX`]'s order) at the inputs `u` (as [`Inputs`]) with the item being
/// flown and everything else of `state` held, and the Real outputs into `y` (phi_cmd,
/// theta_cmd, psi_cmd, h_cmd, climb_rate_cmd, target_n, target_e, target_h,
/// distance_to_target, vel_n_cmd, vel_e_cmd). What has no ODE is held or off: the item, the
/// targets, the heading command (a ramp at yaw_rate, not driven by the vehicle) and the
/// landing's touchdown are held; the climb rate's limit (vertical_accel) is off (a rate limit
/// is no ODE: the altitude command moves at the climb rate the item wants); the velocity
/// command follows the position loop with its lag and its acceleration limit.
pub fn continuous<T: Real>(
    state: &State,
    mission: &Mission,
    g: &Gains,
    x: &[T; NX],
    u: &[T; 7],
    y: Option<&mut [T; 11]>,
) -> [T; NX] {
    let [pos_n, pos_e, h, vel_n, vel_e, _vel_d, psi] = *u;
    let (velocity_cmd, integral, h_cmd) =
        (Vector2::new(x[0], x[1]), Vector2::new(x[2], x[3]), x[4]);
    let item = mission.items.get(state.item).copied();
    let position = Vector2::new(pos_n, pos_e);
    let velocity = Vector2::new(vel_n, vel_e);
    let zero = T::from(0.0);

    // Altitude profile: the climb rate the item wants.
    let climb_rate = if state.landed {
        zero
    } else if let Some(Item::Land { rate }) = item {
        let rate = rate.unwrap_or(g.land_rate);
        let flare = state.home_h + g.flare_height;
        let above = (h_cmd - flare).clamp_re(0.0, f64::INFINITY);
        -(above + rate).clamp_re(f64::NEG_INFINITY, g.climb_rate.max(rate))
    } else {
        let limit = match item {
            Some(Item::Takeoff { rate, .. }) => rate.unwrap_or(g.climb_rate),
            _ => g.climb_rate,
        };
        let to_go = T::from(state.target_h) - h_cmd;
        approach_speed(to_go, g.vertical_gain, g.vertical_accel).clamp_re(-limit, limit)
    };

    let on_the_ground = match item {
        Some(Item::Takeoff { .. }) => h.re() < state.item_start_h + g.liftoff_height,
        _ => state.landed,
    };
    let (phi, theta, commanded, rates) = match item {
        Some(Item::Attitude { pitch, roll, .. }) => {
            (T::from(roll), T::from(pitch), Vector2::zeros(), [zero; 4])
        }
        _ if on_the_ground => (zero, zero, Vector2::zeros(), [zero; 4]),
        _ => {
            let wanted = wanted_velocity(state, item, g, position);
            // the lag (none: the command is the position loop's, and its rate is not fed forward)
            let (velocity_cmd, change) = if g.velocity_smoothing > 0.0 {
                let rate = (wanted - velocity_cmd) / T::from(g.velocity_smoothing);
                (velocity_cmd, limited(rate, g.max_accel))
            } else {
                (wanted, Vector2::zeros())
            };
            let error = velocity_cmd - velocity;
            let accel = change
                + velocity_cmd * T::from(g.drag_feedforward)
                + error * T::from(g.velocity_gain)
                + integral;
            let max_accel = g.gravity * g.max_tilt.tan();
            // anti-windup: no integration that pushes a limited command further out, nor the
            // integral beyond its limit
            let mut integrating = error * T::from(g.velocity_integral_gain);
            let pushing = length(accel).re() > max_accel && error.dot(&accel).re() >= 0.0;
            let at_limit = length(integral).re() >= g.velocity_integral_limit
                && integral.dot(&integrating).re() > 0.0;
            if pushing || at_limit {
                integrating = Vector2::zeros();
            }
            let (phi, theta) = tilt_command(limited(accel, max_accel), psi, g.gravity);
            let rates = [change.x, change.y, integrating.x, integrating.y];
            (phi, theta, velocity_cmd, rates)
        }
    };
    if let Some(y) = y {
        let target = state.target.map(T::from);
        *y = [
            phi,
            theta,
            T::from(state.psi_cmd),
            h_cmd,
            climb_rate,
            target.x,
            target.y,
            T::from(state.target_h),
            length(target - position),
            commanded.x,
            commanded.y,
        ];
    }
    [rates[0], rates[1], rates[2], rates[3], climb_rate]
}

/// Whether `elapsed` has reached `duration`, whatever rounding the master's time arithmetic
/// left in it (0.01 s steps from nanoseconds sum to 0.04999999999999999 in five steps): the
/// same flight must switch at the same step under every master.
fn reached(elapsed: f64, duration: f64) -> bool {
    elapsed >= duration - 1e-9 * duration.abs().max(1.0)
}

/// The climb rate a landing wants, and its touchdown detection.
fn land(state: &mut State, u: &Inputs, g: &Gains, rate: f64, dt: f64) -> f64 {
    if state.landed {
        state.touchdown_timer += dt;
        return 0.0;
    }
    // from the climb rate down to the land rate as the flare height comes near; the command
    // descends without end: the ground stops the vehicle, not the profile
    let flare = state.home_h + g.flare_height;
    let descent = (rate + (state.h_cmd - flare).max(0.0)).min(g.climb_rate.max(rate));
    state.descending |= u.vel_d >= 0.5 * rate;
    // Stopped on the ground the flight started from (the legs reach it when the c.g. is at
    // its starting altitude): at once. Anywhere else only a vehicle that stays above its
    // descending command has found the ground: a gust can stall a descent for a moment.
    let on_home_ground = u.h - state.home_h < g.touchdown_height;
    let held_up = state.descending
        && (on_home_ground || u.h - state.h_cmd > g.touchdown_margin)
        && u.vel_d.abs() < g.touchdown_speed;
    state.touchdown_timer = if held_up {
        state.touchdown_timer + dt
    } else {
        0.0
    };
    // A touchdown takes time: never found in a zero-length step (so landed starts false).
    if dt > 0.0 && reached(state.touchdown_timer, g.touchdown_time) {
        state.landed = true;
        state.touchdown_timer = 0.0;
        state.h_cmd = u.h - g.landed_depth;
        state.target_h = state.h_cmd;
        state.climb_rate = 0.0;
        state.velocity_integral = Vector2::zeros();
        return 0.0;
    }
    -descent
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const DEG: f64 = PI / 180.0;

    pub fn gains() -> Gains {
        Gains {
            speed: 2.0,
            climb_rate: 1.0,
            vertical_accel: 1.0,
            vertical_gain: 2.0,
            land_rate: 0.3,
            flare_height: 1.0,
            yaw_rate: 30.0 * DEG,
            position_gain: 0.8,
            max_accel: 1.5,
            velocity_smoothing: 0.3,
            velocity_gain: 2.0,
            velocity_integral_gain: 0.5,
            velocity_integral_limit: 3.0,
            drag_feedforward: 0.5,
            max_tilt: 30.0 * DEG,
            arrival_radius: 0.3,
            arrival_height: 0.3,
            arrival_speed: 0.3,
            arrival_timeout: 5.0,
            yaw_tolerance: 2.0 * DEG,
            liftoff_height: 0.2,
            touchdown_margin: 0.02,
            touchdown_height: 0.0,
            touchdown_speed: 0.1,
            touchdown_time: 0.05,
            landed_depth: 5.0,
            gravity: 9.80665,
        }
    }

    #[test]
    fn to_go_north_the_nose_goes_down_and_to_go_east_the_right_side() {
        let g = 9.80665;
        let (phi, theta) = tilt_command(Vector2::new(1.0, 0.0), 0.0, g);
        assert!(
            theta < 0.0 && phi.abs() < 1e-15,
            "north at heading north: nose down"
        );
        let (phi, theta) = tilt_command(Vector2::new(0.0, 1.0), 0.0, g);
        assert!(
            phi > 0.0 && theta.abs() < 1e-15,
            "east at heading north: roll right"
        );
        // heading east, going north is to the left: roll left
        let (phi, theta) = tilt_command(Vector2::new(1.0, 0.0), PI / 2.0, g);
        assert!(phi < 0.0 && theta.abs() < 1e-12);
        // heading south, going north is backwards: nose up
        let (_, theta) = tilt_command(Vector2::new(1.0, 0.0), PI, g);
        assert!(theta > 0.0);
        let (_, theta) = tilt_command(Vector2::new(g, 0.0), 0.0, g);
        assert!((theta + PI / 4.0).abs() < 1e-12);
    }

    #[test]
    fn a_waypoint_to_the_north_commands_northward_flight_and_a_nose_down_pitch() {
        let mission = Mission::parse("goto 20 0 0 speed 3").unwrap();
        let u = Inputs::default();
        let mut s = State::start(&mission, &u, 0.0);
        let c = step(&mut s, &mission, &u, &gains(), 0.01, 0.01);
        // the velocity command starts toward the north at the acceleration limit
        assert!(
            (c.velocity - Vector2::new(0.015, 0.0)).norm() < 1e-12,
            "{:?}",
            c.velocity
        );
        assert!(c.theta < 0.0 && c.phi.abs() < 1e-12, "{c:?}");
        assert!(c.theta >= -30.0 * DEG - 1e-12);
    }

    #[test]
    fn the_velocity_command_follows_the_leg_and_slows_down_near_its_end() {
        let (a, b) = (Vector2::new(0.0, 0.0), Vector2::new(20.0, 0.0));
        let v = velocity_command(Vector2::new(5.0, 0.0), a, b, 3.0, 0.8, 1.5);
        assert_eq!(v, Vector2::new(3.0, 0.0));
        // off the line to the east: back toward it, the total within the speed
        let v = velocity_command(Vector2::new(5.0, 1.0), a, b, 3.0, 0.8, 1.5);
        assert!(v.y < 0.0 && v.x > 0.0 && (v.norm() - 3.0).abs() < 1e-12);
        // 1 m short: within a/k² = 2.34 m of the end, linear: 0.8 m/s
        let v = velocity_command(Vector2::new(19.0, 0.0), a, b, 3.0, 0.8, 1.5);
        assert!((v - Vector2::new(0.8, 0.0)).norm() < 1e-12);
        // 3 m short: braking at 1.5 m/s²
        let v = velocity_command(Vector2::new(17.0, 0.0), a, b, 3.0, 0.8, 1.5);
        assert!((v.x - (2.0 * 1.5 * (3.0 - 0.5 * 1.5 / 0.64f64)).sqrt()).abs() < 1e-12);
        // overshot: back
        let v = velocity_command(Vector2::new(20.5, 0.0), a, b, 3.0, 0.8, 1.5);
        assert!(v.x < 0.0);
        // a hold
        let v = velocity_command(Vector2::new(1.0, -1.0), b, b, 3.0, 0.8, 1.5);
        assert!(v.x > 0.0 && v.y > 0.0 && v.norm() <= 3.0);
        // the profile is continuous with its slope at the junction
        let (k, acc) = (0.8, 1.5);
        let d0 = acc / (k * k);
        assert!(
            (approach_speed(d0 + 1e-9, k, acc) - approach_speed(d0 - 1e-9, k, acc)).abs() < 1e-8
        );
        assert_eq!(approach_speed(-1.0, k, acc), -0.8);
    }

    #[test]
    fn position_noise_in_a_hover_is_not_differentiated_into_the_tilt_command() {
        let mission = Mission::parse("goto 0 0 0 speed 3\nhover 100").unwrap();
        let mut s = State::start(&mission, &Inputs::default(), 0.0);
        // 2 cm of alternating position noise at 100 Hz: the worst case for a difference.
        let tilts: Vec<f64> = (0..2000)
            .map(|k| {
                let noise = if k % 2 == 0 { 0.02 } else { -0.02 };
                let u = Inputs {
                    pos_n: noise,
                    pos_e: -noise,
                    ..Inputs::default()
                };
                let c = step(&mut s, &mission, &u, &gains(), k as f64 * 0.01, 0.01);
                c.theta.abs().max(c.phi.abs())
            })
            .collect();
        let worst = tilts[1000..]
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .to_degrees();
        assert!(
            worst < 0.5,
            "position noise of 2 cm tilts the command by {worst} deg"
        );
    }

    #[test]
    fn a_speed_the_tilt_cannot_give_does_not_wind_up_the_integrator() {
        let mission = Mission::parse("goto 1000 0 0 speed 10").unwrap();
        let u = Inputs::default(); // not moving at all
        let g = gains();
        let mut s = State::start(&mission, &u, 0.0);
        let mut saturated_at = None;
        for k in 0..10_000 {
            let c = step(&mut s, &mission, &u, &g, k as f64 * 0.01, 0.01);
            assert!(c.theta >= -g.max_tilt - 1e-12);
            if saturated_at.is_none() && c.theta <= -g.max_tilt + 1e-9 {
                saturated_at = Some(s.velocity_integral);
            }
        }
        // it integrated while the velocity command ramped up, and not once the tilt limited
        let saturated_at = saturated_at.expect("never at the tilt limit");
        assert_eq!(s.velocity_integral, saturated_at);
        assert!(s.velocity_integral.norm() < g.velocity_integral_limit);
    }

    #[test]
    fn a_goto_kept_from_its_arrival_speed_is_done_near_its_waypoint_after_its_time() {
        // a 6 m leg at 2 m/s: 3 s, plus 2/1.5 s to start and brake, plus arrival_timeout
        let mission = Mission::parse("goto 6 0 0 speed 2\nhover 5").unwrap();
        let g = gains();
        let done_after = 3.0 + 2.0 / 1.5 + g.arrival_timeout;
        let mut u = Inputs::default();
        let s = State::start(&mission, &u, 0.0);
        // 0.5 m short of the waypoint, blown about at 0.5 m/s: never arrived
        (u.pos_n, u.vel_e) = (5.5, 0.5);
        assert!(!s.done(&mission, &u, &g, done_after - 0.01));
        assert!(s.done(&mission, &u, &g, done_after));
        // but not anywhere: 1 m short it goes on
        u.pos_n = 5.0;
        assert!(!s.done(&mission, &u, &g, 100.0));
        // arrived, it is done at once
        (u.pos_n, u.vel_e) = (5.8, 0.1);
        assert!(s.done(&mission, &u, &g, 1.0));
    }

    #[test]
    fn items_follow_each_other_on_time_and_on_arrival() {
        let mission = Mission::parse(
            "takeoff 2\nhover 1\ngoto 3 0 2\nyaw 90\nattitude 1 pitch 4 roll 0\nhover 1",
        )
        .unwrap();
        let g = gains();
        let mut u = Inputs {
            h: 0.25,
            ..Inputs::default()
        };
        let mut s = State::start(&mission, &u, 0.0);
        let mut t = 0.0;
        // steps until `item` begins (at most `seconds`), returning the time it took
        fn until(
            s: &mut State,
            mission: &Mission,
            u: &Inputs,
            g: &Gains,
            t: &mut f64,
            item: usize,
            seconds: f64,
        ) -> f64 {
            let start = *t;
            while s.item != item {
                *t += 0.01;
                let c = step(s, mission, u, g, *t, 0.01);
                assert!(
                    c.climb_rate.abs() <= 1.0 + 1e-12 && (c.theta == 0.0 || s.item >= 2),
                    "{c:?}"
                );
                assert!(*t - start < seconds, "item {item} never began: {s:?}");
            }
            *t - start
        }
        // on the ground: the altitude command accelerates to the climb rate at 1 m/s² and
        // brakes at the same rate, without tilt; the vehicle must get there too
        let mut c = Commands::default();
        for _ in 0..100 {
            t += 0.01;
            c = step(&mut s, &mission, &u, &g, t, 0.01);
        }
        assert!(
            (c.climb_rate - 1.0).abs() < 1e-9 && (c.h - 0.755).abs() < 1e-9 && c.theta == 0.0,
            "{c:?}"
        );
        until(&mut s, &mission, &u, &g, &mut t, 0, 10.0);
        u.h = 2.0;
        until(&mut s, &mission, &u, &g, &mut t, 1, 10.0);
        assert_eq!(s.h_cmd, 2.0);
        let hovered = until(&mut s, &mission, &u, &g, &mut t, 2, 2.0);
        assert!((hovered - 1.0).abs() < 0.015, "{hovered}");
        assert_eq!(s.target, Vector2::new(3.0, 0.0));
        u.pos_n = 3.0;
        until(&mut s, &mission, &u, &g, &mut t, 3, 0.05);
        // the heading command turns at the yaw rate: 90° in 3 s
        u.psi = 90.0 * DEG;
        let turned = until(&mut s, &mission, &u, &g, &mut t, 4, 4.0);
        assert!((turned - 3.0).abs() < 0.02, "{turned}");
        t += 0.01;
        let c = step(&mut s, &mission, &u, &g, t, 0.01);
        assert!(
            (c.theta - 4.0 * DEG).abs() < 1e-12 && c.psi == 90.0 * DEG,
            "{c:?}"
        );
        u.pos_e = 2.0; // drifted during the attitude item
        until(&mut s, &mission, &u, &g, &mut t, 5, 1.1);
        assert_eq!(
            s.target,
            Vector2::new(3.0, 2.0),
            "holds where the attitude item left it"
        );
        until(&mut s, &mission, &u, &g, &mut t, 6, 1.1);
        assert_eq!(s.item, 6, "complete");
    }

    /// A land item begun at `h` by a flight that started on the ground at `home`, already
    /// descending at the land rate.
    fn landing_from(h: f64, home: f64, g: &Gains) -> (Mission, State, Inputs) {
        let mission = Mission::parse("land").unwrap();
        let mut u = Inputs {
            h: home,
            ..Inputs::default()
        };
        let mut s = State::start(&mission, &u, 0.0);
        (u.h, u.vel_d) = (h, g.land_rate);
        s.h_cmd = h;
        s.descending = true;
        (mission, s, u)
    }

    #[test]
    fn on_the_ground_it_started_from_the_touchdown_is_found_at_once_even_tilted_and_ahead_of_the_command(
    ) {
        let g = Gains {
            touchdown_height: 0.15,
            touchdown_margin: 0.3,
            ..gains()
        };
        // tilted into a wind on its upwind legs, the c.g. 4 cm above its height at the start,
        // and 4 cm below the command
        let (mission, mut s, mut u) = landing_from(0.284, 0.244, &g);
        s.h_cmd = 0.324;
        u.vel_d = 0.0;
        let mut t = 0.0;
        while !s.landed {
            t += 0.01;
            step(&mut s, &mission, &u, &g, t, 0.01);
            assert!(t < 0.5, "no touchdown");
        }
        assert!((t - g.touchdown_time).abs() < 0.015, "found after {t} s");
    }

    #[test]
    fn a_descent_stalled_by_a_gust_in_the_air_is_no_touchdown() {
        let g = Gains {
            touchdown_height: 0.15,
            touchdown_margin: 0.3,
            ..gains()
        };
        // 0.8 m up, the descent stalled for 0.2 s, the command 7 cm below
        let (mission, mut s, mut u) = landing_from(0.8, 0.244, &g);
        s.h_cmd = 0.73;
        u.vel_d = 0.05;
        for k in 1..=20 {
            step(&mut s, &mission, &u, &g, k as f64 * 0.01, 0.01);
            // the command descends on: 7 cm + 0.2 s x 0.3 m/s stays short of the margin, and
            // 0.8 m is far above the ground it started from
            assert!(!s.landed, "landed in the air at {} s", k as f64 * 0.01);
        }
        // with the margin of 2 cm it was a touchdown
        let (mission, mut s, mut u) = landing_from(0.8, 0.244, &gains());
        s.h_cmd = 0.73;
        u.vel_d = 0.05;
        for k in 1..=20 {
            step(&mut s, &mission, &u, &gains(), k as f64 * 0.01, 0.01);
        }
        assert!(s.landed);
    }

    #[test]
    fn a_landing_descends_to_the_ground_detects_the_touchdown_and_takes_the_altitude_command_below_it(
    ) {
        let mission = Mission::parse("land").unwrap();
        let g = gains();
        let ground = 0.25;
        let mut u = Inputs {
            h: ground,
            ..Inputs::default()
        };
        let mut s = State::start(&mission, &u, 0.0);
        u.h = 5.0;
        s.h_cmd = 5.0;
        let mut t = 0.0;
        // at first the vehicle has not started down: that is no touchdown
        for _ in 0..50 {
            t += 0.01;
            step(&mut s, &mission, &u, &g, t, 0.01);
            assert!(!s.landed);
        }
        s.h_cmd = 5.0;
        s.climb_rate = 0.0;
        let (mut c, mut contact, mut landed_at) = (
            Commands {
                h: 5.0,
                ..Commands::default()
            },
            None,
            None,
        );
        for _ in 0..2000 {
            t += 0.01;
            // the vehicle follows the profile down to the ground
            u.h = c.h.max(ground);
            u.vel_d = if u.h > ground { -c.climb_rate } else { 0.0 };
            if u.h == ground && contact.is_none() {
                contact = Some((t, -c.climb_rate));
            }
            c = step(&mut s, &mission, &u, &g, t, 0.01);
            assert!(
                c.climb_rate >= -1.0 - 1e-12 && c.climb_rate <= 1e-12,
                "{c:?}"
            );
            if s.landed && landed_at.is_none() {
                landed_at = Some(t);
            }
        }
        let (contact, speed) = contact.expect("never reached the ground");
        let landed_at = landed_at.expect("no touchdown detected");
        assert!((speed - 0.3).abs() < 1e-6, "touched down at {speed} m/s");
        // the margin 0.02 m at 0.3 m/s and 0.05 s
        assert!(
            landed_at > contact && landed_at - contact < 0.15,
            "{contact} {landed_at}"
        );
        assert!(
            (c.h - (ground - 5.0)).abs() < 1e-9
                && c.theta == 0.0
                && c.phi == 0.0
                && c.climb_rate == 0.0
        );
        assert_eq!(s.item, 0, "the last land stays landed");
    }
}
