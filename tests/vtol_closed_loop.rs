//! The ducted-fan VTOL's flight control in closed loop, the models driven directly and wired
//! the way the co-simulation runner wires the FMUs (Gauss-Seidel: DuctedFan, VtolGuidance,
//! VtolAttitude) at a communication step of 0.01 s: the paper's attitude scenario (its
//! Figs. 9-10) and a mission with takeoff, waypoints, hovering and landing in a wind.
//!
//! Tuning: `ATTITUDE=pitch_gain=6,... GUIDANCE=velocity_gain=2,... TRACE=1 cargo test
//! --release --test vtol_closed_loop -- --nocapture`.

mod common;

use common::closed_loop::Block;
use flightfmu::models::ductedfan::DuctedFan;
use flightfmu::models::vtol::{VtolAttitude, VtolGuidance};

/// The communication step, s (`STEP=0.005` to try another).
fn step_size() -> f64 {
    std::env::var("STEP")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.01)
}

fn tuning(name: &str) -> Vec<(String, f64)> {
    std::env::var(name)
        .unwrap_or_default()
        .split(',')
        .filter(|s| !s.is_empty())
        .map(|kv| {
            let (k, v) = kv.split_once('=').unwrap();
            (k.to_string(), v.parse().unwrap())
        })
        .collect()
}

fn as_refs(v: &[(String, f64)]) -> Vec<(&str, f64)> {
    v.iter().map(|(k, x)| (k.as_str(), *x)).collect()
}

/// One sample of the flight.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    phi: f64,
    theta: f64,
    psi: f64,
    h: f64,
    pos_n: f64,
    pos_e: f64,
    climb: f64,
    ground_force: f64,
    rotor_speed: f64,
    phase: f64,
    landed: f64,
    distance: f64,
    target_h: f64,
    vanes_max: f64,
}

struct Loop {
    plant: Block<DuctedFan>,
    guidance: Block<VtolGuidance>,
    attitude: Block<VtolAttitude>,
    wind: (f64, f64),
}

impl Loop {
    fn new(plant: &[(&str, f64)], mission: &str, wind: (f64, f64)) -> Loop {
        let (g, a) = (tuning("GUIDANCE"), tuning("ATTITUDE"));
        let mut plant = Block::<DuctedFan>::new(plant);
        let mut guidance = Block::<VtolGuidance>::new(&as_refs(&g));
        let vr = Block::<VtolGuidance>::vr("mission") as u32;
        guidance.values.set_string(vr, mission);
        let mut attitude = Block::<VtolAttitude>::new(&as_refs(&a));
        plant.set("wind_n", wind.0);
        plant.set("wind_e", wind.1);
        plant.initialize();
        guidance.take_from(&plant);
        guidance.initialize();
        attitude.take_from(&plant);
        attitude.take_from(&guidance);
        attitude.initialize();
        Loop {
            plant,
            guidance,
            attitude,
            wind,
        }
    }

    fn step(&mut self, t: f64) -> Result<Sample, String> {
        self.plant.take_from(&self.attitude);
        self.plant.set("wind_n", self.wind.0);
        self.plant.set("wind_e", self.wind.1);
        self.plant.step(t, step_size())?;
        self.guidance.take_from(&self.plant);
        self.guidance.step(t, step_size())?;
        self.attitude.take_from(&self.plant);
        self.attitude.take_from(&self.guidance);
        self.attitude.step(t, step_size())?;
        let (p, g) = (&self.plant, &self.guidance);
        let s = Sample {
            t: t + step_size(),
            phi: p.get("phi"),
            theta: p.get("theta"),
            psi: p.get("psi"),
            h: p.get("h"),
            pos_n: p.get("pos_n"),
            pos_e: p.get("pos_e"),
            climb: -p.get("vel_d"),
            ground_force: p.get("ground_force"),
            rotor_speed: p.get("rotor_speed"),
            phase: g.get("phase"),
            landed: g.get("landed"),
            distance: g.get("distance_to_target"),
            target_h: g.get("target_h"),
            vanes_max: ["vane1", "vane2", "vane3", "vane4"]
                .iter()
                .map(|v| p.get(v).abs())
                .fold(0.0, f64::max),
        };
        let every: i64 = std::env::var("TRACE")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(25);
        let from: f64 = std::env::var("TRACE_FROM")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.0);
        if std::env::var("TRACE").is_ok()
            && s.t >= from
            && (s.t * 100.0).round() as i64 % every == 0
        {
            let a = &self.attitude;
            println!(
                "t {:6.2} ph {:2.0} l {:1.0} n {:6.2} e {:6.2} h {:6.2} dist {:5.2} vn {:5.2}/{:5.2} ve {:5.2}/{:5.2} th {:6.2}/{:6.2} phi {:6.2}/{:6.2} psi {:6.2} de {:6.2} da {:6.2} dr {:6.2} w {:6.1} gf {:5.1}",
                s.t, s.phase, s.landed, s.pos_n, s.pos_e, s.h, s.distance,
                p.get("vel_n"), g.get("vel_n_cmd"), p.get("vel_e"), g.get("vel_e_cmd"),
                s.theta.to_degrees(), g.get("theta_cmd").to_degrees(), s.phi.to_degrees(), g.get("phi_cmd").to_degrees(),
                s.psi.to_degrees(), a.get("elevator_cmd").to_degrees(), a.get("aileron_cmd").to_degrees(), a.get("rudder_cmd").to_degrees(),
                s.rotor_speed, s.ground_force
            );
        }
        Ok(s)
    }

    fn fly(&mut self, seconds: f64) -> Vec<Sample> {
        let h = step_size();
        (0..(seconds / h).round() as usize)
            .map(|k| self.step(k as f64 * h).unwrap_or_else(|e| panic!("{e}")))
            .collect()
    }
}

/// Rise time to 90 % and overshoot (fraction of the step) of `signal` stepping from `from` to
/// `to` at `t0`, judged until `t1`.
fn step_response(
    flight: &[Sample],
    signal: impl Fn(&Sample) -> f64,
    t0: f64,
    t1: f64,
    from: f64,
    to: f64,
) -> (f64, f64) {
    let window: Vec<&Sample> = flight
        .iter()
        .filter(|s| s.t > t0 + 1e-9 && s.t <= t1 + 1e-9)
        .collect();
    let step = to - from;
    let rise = window
        .iter()
        .find(|s| (signal(s) - from) / step >= 0.9)
        .map_or(f64::INFINITY, |s| s.t - t0);
    let peak = window
        .iter()
        .map(|s| (signal(s) - from) / step)
        .fold(f64::NEG_INFINITY, f64::max);
    (rise, peak - 1.0)
}

const PAPER: &str = "\
attitude 5 pitch 5 roll 0 yaw 0 altitude 0
attitude 4 pitch 0 roll 5
attitude 6 pitch 0 roll 0
";

#[test]
fn the_papers_attitude_scenario_steps_pitch_and_roll_quickly_holding_altitude_and_heading() {
    // hovering at 0 m from the start; the ground far below
    let mut flight = Loop::new(&[("ground_height", -10.0)], PAPER, (0.0, 0.0));
    let f = flight.fly(15.0);
    let deg = 5f64.to_radians();
    let (pitch_rise, pitch_overshoot) = step_response(&f, |s| s.theta, 0.0, 5.0, 0.0, deg);
    let (roll_rise, roll_overshoot) = step_response(&f, |s| s.phi, 5.0, 9.0, 0.0, deg);
    let (pitch_back, pitch_back_overshoot) = step_response(&f, |s| s.theta, 5.0, 9.0, deg, 0.0);
    let (roll_back, roll_back_overshoot) = step_response(&f, |s| s.phi, 9.0, 15.0, deg, 0.0);
    let altitude = f.iter().map(|s| s.h.abs()).fold(0.0, f64::max);
    let yaw = f
        .iter()
        .map(|s| s.psi.abs())
        .fold(0.0, f64::max)
        .to_degrees();
    // how well each attitude is held once reached
    let held = |signal: fn(&Sample) -> f64, a: f64, b: f64, value: f64| {
        f.iter()
            .filter(|s| s.t > a && s.t <= b)
            .map(|s| (signal(s) - value).abs())
            .fold(0.0, f64::max)
            .to_degrees()
    };
    let pitch_hold = held(|s| s.theta, 1.0, 5.0, deg);
    let roll_hold = held(|s| s.phi, 6.0, 9.0, deg);
    let end = f.last().unwrap();
    println!(
        "paper scenario: pitch 5 deg: 90 % in {pitch_rise:.2} s, overshoot {:.1} %, held within {pitch_hold:.2} deg; back to 0: {pitch_back:.2} s, {:.1} %",
        pitch_overshoot * 100.0, pitch_back_overshoot * 100.0
    );
    println!(
        "                roll 5 deg: 90 % in {roll_rise:.2} s, overshoot {:.1} %, held within {roll_hold:.2} deg; back to 0: {roll_back:.2} s, {:.1} %",
        roll_overshoot * 100.0, roll_back_overshoot * 100.0
    );
    println!(
        "                largest altitude deviation {altitude:.3} m, largest yaw deviation {yaw:.3} deg; moved to ({:.2}, {:.2}) m; largest vane {:.1} deg",
        end.pos_n, end.pos_e, f.iter().map(|s| s.vanes_max).fold(0.0, f64::max).to_degrees()
    );
    assert!(
        pitch_rise < 0.5 && roll_rise < 0.5,
        "rise times {pitch_rise} s, {roll_rise} s"
    );
    assert!(
        pitch_overshoot < 0.1 && roll_overshoot < 0.1,
        "overshoots {pitch_overshoot}, {roll_overshoot}"
    );
    assert!(
        pitch_back < 0.5
            && roll_back < 0.5
            && pitch_back_overshoot < 0.1
            && roll_back_overshoot < 0.1
    );
    assert!(altitude < 0.2, "altitude deviation {altitude} m");
    assert!(yaw < 1.0, "yaw deviation {yaw} deg");
    // pitched nose up it went backwards (south), rolled right it went right (east)
    assert!(
        end.pos_n < -1.0 && end.pos_e > 1.0,
        "({}, {})",
        end.pos_n,
        end.pos_e
    );
}

const SQUARE: &str = include_str!("../paths/square.mission");

#[test]
fn the_square_mission_in_a_wind_hovers_on_its_waypoints_and_lands_softly() {
    // on the ground at 0 m with the rotor stopped; a 3 m/s wind from the north (`WIND=n,e` to
    // try another)
    let wind = std::env::var("WIND").ok().map_or((-3.0, 0.0), |w| {
        let (n, e) = w.split_once(',').unwrap();
        (n.parse().unwrap(), e.parse().unwrap())
    });
    let mut flight = Loop::new(&[], SQUARE, wind);
    let f = flight.fly(100.0);
    // the hover items are the 3rd, 5th, ... (speed is no item): phases 3, 5, 7, 9 and 11
    let mut worst_hover: f64 = 0.0;
    for (corner, phase) in [3.0, 5.0, 7.0, 9.0, 11.0].iter().enumerate() {
        let hover: Vec<&Sample> = f.iter().filter(|s| s.phase == *phase).collect();
        assert!(
            !hover.is_empty(),
            "never hovered at waypoint {}",
            corner + 1
        );
        let distance = hover.iter().map(|s| s.distance).fold(0.0, f64::max);
        let altitude = hover
            .iter()
            .map(|s| (s.h - s.target_h).abs())
            .fold(0.0, f64::max);
        let duration = hover.last().unwrap().t - hover[0].t + step_size();
        println!(
            "waypoint {}: reached at {:5.1} s, hovered {duration:.2} s within {distance:.3} m of it, altitude within {altitude:.3} m",
            corner + 1,
            hover[0].t
        );
        worst_hover = worst_hover.max(distance);
    }
    let touchdown = f
        .windows(2)
        .find(|w| w[0].ground_force == 0.0 && w[1].ground_force > 0.0 && w[1].t > 5.0)
        .map(|w| w[1])
        .expect("never touched down");
    let landed = f
        .iter()
        .find(|s| s.landed == 1.0)
        .expect("no touchdown detected");
    let end = f.last().unwrap();
    let bounced = f
        .iter()
        .any(|s| s.t > touchdown.t + 0.5 && s.ground_force == 0.0);
    let airborne = |s: &&Sample| s.t > 2.0 && s.t < touchdown.t;
    let tilt = f
        .iter()
        .filter(airborne)
        .map(|s| s.theta.abs().max(s.phi.abs()))
        .fold(0.0, f64::max)
        .to_degrees();
    let yaw = f
        .iter()
        .filter(airborne)
        .map(|s| s.psi.abs())
        .fold(0.0, f64::max)
        .to_degrees();
    let tilt_of = |s: &Sample| s.theta.abs().max(s.phi.abs()).to_degrees();
    let at_touchdown = tilt_of(&touchdown);
    let after = f
        .iter()
        .filter(|s| s.t > touchdown.t)
        .map(tilt_of)
        .fold(0.0, f64::max);
    println!(
        "touchdown at {:.1} s at {:.3} m/s, {:.2} m from home; landed detected {:.2} s later; rests {:.2} m from home; tilted {at_touchdown:.1} deg (into the wind) at the touchdown, at most {after:.1} deg after it; rotor {:.0} rad/s at the end",
        touchdown.t,
        -touchdown.climb,
        touchdown.pos_n.hypot(touchdown.pos_e),
        landed.t - touchdown.t,
        end.pos_n.hypot(end.pos_e),
        end.rotor_speed,
    );
    println!(
        "in flight: largest tilt {tilt:.1} deg, largest heading deviation {yaw:.1} deg, largest vane {:.1} deg",
        f.iter().map(|s| s.vanes_max).fold(0.0, f64::max).to_degrees()
    );
    assert!(worst_hover < 0.5, "hovered {worst_hover} m from a waypoint");
    assert!(
        -touchdown.climb < 0.5,
        "touchdown at {} m/s",
        -touchdown.climb
    );
    assert!(!bounced, "bounced");
    assert!(touchdown.pos_n.hypot(touchdown.pos_e) < 0.5);
    // it stays upright on its legs where it touched down, the rotor stopped
    assert!(
        after < at_touchdown + 3.0
            && end.theta.abs() < 2f64.to_radians()
            && end.phi.abs() < 2f64.to_radians(),
        "tipped: {after} deg"
    );
    assert!(end.pos_n.hypot(end.pos_e) < 0.5 && end.ground_force > 0.0);
    assert!(
        end.rotor_speed < 0.1 * 1032.0,
        "rotor still at {} rad/s",
        end.rotor_speed
    );
    assert!(yaw < 10.0, "heading off by {yaw} deg");
}

/// Attitude gains for the paper's scenario, for tuning: `cargo test --release --test
/// vtol_closed_loop tune_attitude -- --ignored --nocapture`.
#[test]
#[ignore]
fn tune_attitude() {
    let deg = 5f64.to_radians();
    let extra = std::env::var("EXTRA").unwrap_or_default();
    for angle in [4.0, 5.0, 6.0, 8.0] {
        for rate in [0.2, 0.3, 0.4, 0.5] {
            for ki in [0.0, 0.5, 1.0, 2.0] {
                std::env::set_var("ATTITUDE", format!("pitch_gain={angle},roll_gain={angle},pitch_rate_gain={rate},roll_rate_gain={rate},pitch_integral_gain={ki},roll_integral_gain={ki}{extra}"));
                let mut flight = Loop::new(&[("ground_height", -10.0)], PAPER, (0.0, 0.0));
                let f = flight.fly(15.0);
                let (pr, po) = step_response(&f, |s| s.theta, 0.0, 5.0, 0.0, deg);
                let (rr, ro) = step_response(&f, |s| s.phi, 5.0, 9.0, 0.0, deg);
                let (pb, pbo) = step_response(&f, |s| s.theta, 5.0, 9.0, deg, 0.0);
                let (rb, rbo) = step_response(&f, |s| s.phi, 9.0, 15.0, deg, 0.0);
                let hold = f
                    .iter()
                    .filter(|s| s.t > 1.0 && s.t <= 5.0)
                    .map(|s| (s.theta - deg).abs())
                    .fold(0.0, f64::max)
                    .to_degrees();
                let yaw = f
                    .iter()
                    .map(|s| s.psi.abs())
                    .fold(0.0, f64::max)
                    .to_degrees();
                println!("angle {angle} rate {rate} ki {ki}: pitch {pr:.2} s {:4.1} %, back {pb:.2} s {:4.1} %; roll {rr:.2} s {:4.1} %, back {rb:.2} s {:4.1} %; pitch hold {hold:.2} deg, yaw {yaw:.2} deg",
                    po * 100.0, pbo * 100.0, ro * 100.0, rbo * 100.0);
            }
        }
    }
}
