//! The ducted-fan VTOL's flight control in closed loop, the models driven directly and wired
//! the way the co-simulation runner wires the FMUs (Gauss-Seidel: DuctedFan, VtolGuidance,
//! VtolAttitude) at a communication step of 0.01 s: the paper's attitude scenario (its
//! Figs. 9-10) and a mission with takeoff, waypoints, hovering and landing in a wind.

mod common;

use common::closed_loop::{step_response, Sample, VtolLoop, PAPER_ATTITUDE};

/// The communication step, s.
const STEP: f64 = 0.01;

/// The loop with the default gains; `examples/tune.rs` flies it with others and traces it.
fn closed_loop(plant: &[(&str, f64)], mission: &str, wind: (f64, f64)) -> VtolLoop {
    VtolLoop::new(plant, mission, wind, &[], &[], STEP)
}

#[test]
fn the_papers_attitude_scenario_steps_pitch_and_roll_quickly_holding_altitude_and_heading() {
    // hovering at 0 m from the start; the ground far below
    let mut flight = closed_loop(&[("ground_height", -10.0)], PAPER_ATTITUDE, (0.0, 0.0));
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
    // on the ground at 0 m with the rotor stopped; a 3 m/s wind from the north
    let mut flight = closed_loop(&[], SQUARE, (-3.0, 0.0));
    let f = flight.fly(100.0);
    // the hover items are the 3rd, 5th, ... (speed is no item): phases 3, 5, 7, 9 and 11
    let mut worst_hover: f64 = 0.0;
    for (corner, phase) in [3, 5, 7, 9, 11].iter().enumerate() {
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
        let duration = hover.last().unwrap().t - hover[0].t + STEP;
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
    let landed = f.iter().find(|s| s.landed).expect("no touchdown detected");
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
