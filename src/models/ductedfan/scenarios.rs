//! DuctedFan's scenarios, the model driven directly: resting on the ground, taking off,
//! landing, hovering, going through the ground and diverging, a refused start, a saved state.

use std::sync::LazyLock;

use super::fmu::{DuctedFan, Variables, INFO};
use super::params::{DuctedFanParams, Ground};
use crate::fmi::{Log, Model, Values};

static PARAMS: LazyLock<DuctedFanParams> = LazyLock::new(DuctedFanParams::default);
static GROUND: LazyLock<Ground> = LazyLock::new(Ground::default);

fn vr(name: &str) -> u32 {
    INFO.variable(name)
        .unwrap_or_else(|| panic!("DuctedFan has no {name}"))
        .0 as u32
}

fn get(values: &Values, name: &str) -> f64 {
    values.real(vr(name))
}

fn set(values: &mut Values, name: &str, value: f64) {
    values.set_real(vr(name), value);
}

/// The start values with these Reals and Integers set.
fn values_with(reals: &[(&str, f64)], integers: &[(&str, i32)]) -> Values {
    let mut values = Values::start(Variables::ALL);
    for &(name, x) in reals {
        set(&mut values, name, x);
    }
    for &(name, x) in integers {
        values.set_integer(vr(name), x);
    }
    values
}

/// What the model saves of itself: equal numbers, equal states.
fn saved(model: &DuctedFan) -> Vec<f64> {
    model.save()
}

fn initialized(values: &mut Values) -> DuctedFan {
    let mut model = DuctedFan::new();
    model.initialize(0.0, values, &Log::silent()).unwrap();
    model
}

/// Steps `seconds` at 0.01 s, calling `control` before each step.
fn fly(
    model: &mut DuctedFan,
    values: &mut Values,
    time: &mut f64,
    seconds: f64,
    mut control: impl FnMut(&mut Values),
) {
    for _ in 0..(seconds / 0.01).round() as usize {
        control(values);
        model.do_step(*time, 0.01, values).unwrap();
        *time += 0.01;
    }
}

#[test]
fn the_default_start_rests_on_the_ground_with_the_rotor_stopped() {
    let mut values = values_with(&[], &[]);
    let mut model = initialized(&mut values);
    let h0 = get(&values, "h");
    let g = *GROUND;
    let compression = PARAMS.mass * PARAMS.gravity / (4.0 * g.ground_stiffness);
    assert!((h0 - (g.leg_depth - compression)).abs() < 1e-12, "{h0}");
    assert!((get(&values, "ground_force") - PARAMS.mass * PARAMS.gravity).abs() < 1e-9);
    assert!((get(&values, "az") + PARAMS.gravity).abs() < 1e-9);
    assert!((get(&values, "trim_rotor_speed") - 1032.0).abs() < 1.0);
    let mut t = 0.0;
    fly(&mut model, &mut values, &mut t, 10.0, |_| {});
    assert!((get(&values, "h") - h0).abs() < 1e-12);
    assert_eq!(get(&values, "pos_n"), 0.0);
}

/// On the ground with the rotor at `rotor`, as a takeoff would start.
fn on_the_ground(rotor: f64) -> (DuctedFan, Values) {
    let mut values = values_with(
        &[
            ("rotor_speed_0", rotor),
            ("rotor_speed_cmd", rotor),
            ("pos_n_0", 5.0),
            ("pos_e_0", -3.0),
            ("psi_0", 0.6),
            ("ground_height", 12.0),
            ("h_0", 12.0),
        ],
        &[],
    );
    let model = initialized(&mut values);
    (model, values)
}

#[test]
fn resting_on_the_ground_below_hover_speed_stays_put_without_sinking_or_drifting() {
    let (mut model, mut values) = on_the_ground(900.0);
    let h0 = get(&values, "h");
    assert!(h0 < 12.0 + GROUND.leg_depth && h0 > 12.0 + GROUND.leg_depth - 0.01);
    let mut t = 0.0;
    let mut lowest = h0;
    fly(&mut model, &mut values, &mut t, 20.0, |v| {
        lowest = lowest.min(get(v, "h"))
    });
    println!(
        "at rest with the rotor at 900 rad/s: h {h0:.6} m -> {:.6} m",
        get(&values, "h")
    );
    assert!(
        (get(&values, "h") - h0).abs() < 1e-9,
        "sank {} m",
        h0 - get(&values, "h")
    );
    assert!(h0 - lowest < 1e-9);
    assert!(
        (get(&values, "pos_n") - 5.0).abs() < 1e-9 && (get(&values, "pos_e") + 3.0).abs() < 1e-9
    );
    assert!((get(&values, "psi") - 0.6).abs() < 1e-9);
    assert!(get(&values, "phi").abs() < 1e-12 && get(&values, "theta").abs() < 1e-12);
}

#[test]
fn a_disturbed_vehicle_on_the_ground_settles_back_level_on_its_legs() {
    // dropped from 5 cm with a tilt and a sideways push
    let mut values = values_with(
        &[
            ("h_0", GROUND.leg_depth + 0.05),
            ("theta_0", 0.05),
            ("phi_0", -0.03),
            ("u_0", 0.3),
            ("v_0", -0.2),
        ],
        &[("trim_mode", 0)],
    );
    let mut model = initialized(&mut values);
    let mut t = 0.0;
    let mut lowest = f64::INFINITY;
    fly(&mut model, &mut values, &mut t, 5.0, |v| {
        lowest = lowest.min(get(v, "h"))
    });
    let rest = GROUND.leg_depth - PARAMS.mass * PARAMS.gravity / (4.0 * GROUND.ground_stiffness);
    assert!(
        (get(&values, "h") - rest).abs() < 1e-4,
        "{}",
        get(&values, "h")
    );
    assert!(lowest > rest - 0.02, "bottomed at {lowest}");
    assert!(get(&values, "theta").abs() < 1e-4 && get(&values, "phi").abs() < 1e-4);
    let speed = get(&values, "vel_n").hypot(get(&values, "vel_e"));
    assert!(speed < 1e-4, "still sliding at {speed} m/s");
}

#[test]
fn speeding_the_rotor_up_on_the_ground_takes_off_straight_up() {
    let (mut model, mut values) = on_the_ground(0.0);
    let h0 = get(&values, "h");
    let hover = get(&values, "trim_rotor_speed");
    let mut t = 0.0;
    fly(&mut model, &mut values, &mut t, 1.0, |_| {});
    assert!(
        (get(&values, "h") - h0).abs() < 1e-9,
        "moved before the rotor spun up"
    );
    // the rotor command ramps up at 400 rad/s per second to 1.1 x hover, then holds
    let mut lift_off = None;
    let mut command = 0.0f64;
    fly(&mut model, &mut values, &mut t, 6.0, |v| {
        command = (command + 4.0).min(1.1 * hover);
        set(v, "rotor_speed_cmd", command);
        if lift_off.is_none() && get(v, "ground_force") == 0.0 {
            lift_off = Some(get(v, "rotor_speed"));
        }
    });
    let climbed = get(&values, "h") - h0;
    let lift_off = lift_off.expect("never lifted off");
    println!("takeoff: lifted off at rotor speed {lift_off:.1} rad/s ({:.3} x hover), {climbed:.2} m up after 6 s", lift_off / hover);
    assert!(climbed > 5.0, "climbed only {climbed} m");
    // the legs let go once the thrust carries the weight (the motor and the legs lag a little)
    assert!(
        lift_off > hover * 0.99 && lift_off < hover * 1.03,
        "{lift_off}"
    );
    assert_eq!(get(&values, "ground_force"), 0.0);
    // straight up: no drift, no tilt, and the spin-up's yaw reaction is all that turns it
    assert!(
        (get(&values, "pos_n") - 5.0).abs() < 1e-6 && (get(&values, "pos_e") + 3.0).abs() < 1e-6
    );
    assert!(get(&values, "phi").abs() < 1e-9 && get(&values, "theta").abs() < 1e-9);
}

#[test]
fn a_controlled_descent_lands_softly_and_comes_to_rest() {
    // hover 2 m above the legs' reach, descend at 0.5 m/s, cut the rotor at touchdown
    let ground = 3.0;
    let mut values = values_with(
        &[
            ("ground_height", ground),
            ("h_0", ground + GROUND.leg_depth + 2.0),
        ],
        &[],
    );
    let mut model = initialized(&mut values);
    let hover = get(&values, "trim_rotor_speed");
    let mut t = 0.0;
    let mut touched = false;
    let (mut peak_force, mut touchdown_speed) = (0.0f64, 0.0);
    let mut lifted_again = false;
    fly(&mut model, &mut values, &mut t, 12.0, |v| {
        let climb = -get(v, "vel_d");
        let force = get(v, "ground_force");
        if force > 0.0 && !touched {
            touched = true;
            touchdown_speed = climb;
        }
        if touched && force == 0.0 {
            lifted_again = true;
        }
        peak_force = peak_force.max(force);
        let command = if touched {
            0.5 * hover
        } else {
            hover * (1.0 + 0.1 * (-0.5 - climb))
        };
        set(v, "rotor_speed_cmd", command);
    });
    let weight = PARAMS.mass * PARAMS.gravity;
    let rest = ground + GROUND.leg_depth
        - (weight - PARAMS.thrust_coefficient * (0.5 * hover).powi(2))
            / (4.0 * GROUND.ground_stiffness);
    println!("landing: touchdown at {touchdown_speed:.3} m/s, peak leg load {:.2} weight, rest h {:.5} m (expected {rest:.5})", peak_force / weight, get(&values, "h"));
    assert!(touched);
    assert!((touchdown_speed + 0.5).abs() < 0.05, "{touchdown_speed}");
    assert!(!lifted_again, "bounced");
    // the legs' energy at 0.5 m/s over about 12 mm of travel: v √(4 k m) = 2 weights
    assert!(peak_force < 2.5 * weight, "hard landing: {peak_force} N");
    assert!((get(&values, "h") - rest).abs() < 1e-5);
    assert!(get(&values, "vel_d").abs() < 1e-5);
    assert!(get(&values, "pos_n").abs() < 1e-9 && get(&values, "pos_e").abs() < 1e-9);
}

#[test]
fn sliding_on_its_legs_it_trips_over_and_comes_to_rest_on_its_side() {
    // On its legs, rotor stopped, sliding forward at 1 m/s: the friction at the leg tips,
    // 0.25 m below the c.g., trips it over its front legs (mu 0.5 is more than the stance's
    // half-width over its height, 0.113 / 0.25), and it lands on the duct.
    let rest = GROUND.leg_depth - PARAMS.mass * PARAMS.gravity / (4.0 * GROUND.ground_stiffness);
    let mut values = values_with(&[("h_0", rest), ("u_0", 1.0)], &[("trim_mode", 0)]);
    let mut model = initialized(&mut values);
    let mut t = 0.0;
    let mut most_pitch: f64 = 0.0;
    fly(&mut model, &mut values, &mut t, 10.0, |v| {
        most_pitch = most_pitch.min(get(v, "theta"))
    });
    let (h, theta, phi) = (
        get(&values, "h"),
        get(&values, "theta"),
        get(&values, "phi"),
    );
    let tilt = (theta.cos() * phi.cos()).acos().to_degrees();
    println!(
        "tripped: pitch down to {:.1} deg; at rest {tilt:.1} deg from upright, c.g. {h:.4} m up, {:.2} m from where it started",
        most_pitch.to_degrees(),
        get(&values, "pos_n")
    );
    assert!(tilt > 80.0 && tilt < 100.0, "tilted {tilt} deg");
    assert!(theta < 0.0, "forward");
    // on the duct, the c.g. about its radius up
    assert!(
        h > GROUND.duct_radius - 0.02 && h < GROUND.leg_radius,
        "{h}"
    );
    let speed = ["vel_n", "vel_e", "vel_d"]
        .map(|n| get(&values, n).abs())
        .into_iter()
        .fold(0.0, f64::max);
    let rate = ["p", "q", "r"]
        .map(|n| get(&values, n).abs())
        .into_iter()
        .fold(0.0, f64::max);
    assert!(
        speed < 1e-3 && rate < 1e-3,
        "still moving: {speed} m/s, {rate} rad/s"
    );
    let weight = PARAMS.mass * PARAMS.gravity;
    assert!((get(&values, "ground_force") - weight).abs() < 1e-3 * weight);
}

#[test]
fn laid_on_its_side_it_rests_on_the_duct() {
    let mut values = values_with(
        &[
            ("h_0", GROUND.duct_radius + 0.02),
            ("phi_0", 0.5 * std::f64::consts::PI),
        ],
        &[("trim_mode", 0)],
    );
    let mut model = initialized(&mut values);
    let mut t = 0.0;
    fly(&mut model, &mut values, &mut t, 5.0, |_| {});
    let h = get(&values, "h");
    println!(
        "on its side: c.g. {h:.4} m up, roll {:.2} deg",
        get(&values, "phi").to_degrees()
    );
    assert!(
        h > GROUND.duct_radius - 0.02 && h < GROUND.duct_radius,
        "{h}"
    );
    let weight = PARAMS.mass * PARAMS.gravity;
    assert!((get(&values, "ground_force") - weight).abs() < 1e-3 * weight);
    assert!(get(&values, "vel_d").abs() < 1e-3 && get(&values, "p").abs() < 1e-3);
}

#[test]
fn thirty_seconds_of_hover_hold_position() {
    let mut values = values_with(
        &[
            ("ground_height", -10.0),
            ("psi_0", -2.0),
            ("pos_n_0", 100.0),
        ],
        &[],
    );
    let mut model = initialized(&mut values);
    let trim = get(&values, "trim_rotor_speed");
    set(&mut values, "rotor_speed_cmd", trim);
    let mut t = 0.0;
    fly(&mut model, &mut values, &mut t, 30.0, |_| {});
    let drift = (get(&values, "pos_n") - 100.0)
        .abs()
        .max(get(&values, "pos_e").abs())
        .max(get(&values, "h").abs());
    assert!(drift < 1e-6, "{drift}");
    assert!((get(&values, "psi") + 2.0).abs() < 1e-9);
}

#[test]
fn through_the_ground_is_an_error_that_leaves_the_state_as_it_was() {
    // falling from 50 m onto legs with the rotor stopped and a tiny stiffness
    let mut values = values_with(
        &[
            ("h_0", 50.0),
            ("ground_stiffness", 10.0),
            ("ground_damping", 0.0),
        ],
        &[("trim_mode", 0)],
    );
    let mut model = initialized(&mut values);
    let mut t = 0.0;
    let error = loop {
        let before = saved(&model);
        match model.do_step(t, 0.01, &mut values) {
            Ok(()) => t += 0.01,
            Err(e) => {
                assert_eq!(saved(&model), before);
                break e;
            }
        }
        assert!(t < 10.0, "never hit the ground");
    };
    assert!(error.contains("below the ground"), "{error}");
}

#[test]
fn a_diverging_state_is_an_error_not_a_panic() {
    let mut values = values_with(&[("h_0", 10.0), ("r_0", 1e300)], &[("trim_mode", 0)]);
    let mut model = initialized(&mut values);
    let e = model.do_step(0.0, 0.01, &mut values).unwrap_err();
    assert!(e.contains("finite"), "{e}");
}

#[test]
fn rotor_speed_0_above_the_maximum_is_refused() {
    let mut values = values_with(&[("rotor_speed_0", 1500.0)], &[]);
    let e = DuctedFan::new()
        .initialize(0.0, &mut values, &Log::silent())
        .unwrap_err();
    assert!(e.contains("rotor_speed_max"), "{e}");
}

#[test]
fn saved_state_round_trips() {
    let mut values = values_with(
        &[("h_0", 10.0), ("q_0", 0.2), ("vane1_cmd", 0.1)],
        &[("trim_mode", 0)],
    );
    let mut model = initialized(&mut values);
    model.do_step(0.0, 0.05, &mut values).unwrap();
    let numbers = saved(&model);
    let mut other = DuctedFan::new();
    other.load(numbers.clone(), &values).unwrap();
    assert_eq!(saved(&other), numbers);
    // and it flies on the same
    let mut again = values.clone();
    model.do_step(0.05, 0.05, &mut values).unwrap();
    other.do_step(0.05, 0.05, &mut again).unwrap();
    assert_eq!(values, again);
    assert_eq!(saved(&other), saved(&model));
}
