//! Sensors.fmu and Wind.fmu from `dist/`, through the C API as an importer uses them.

mod common;

use common::Fmu;
use flightfmu::fmi::ffi::*;

const H: f64 = 0.01;

/// Steps `n` times with the true airspeed following a ramp; the measured airspeed after each.
fn fly(instance: &mut common::Instance, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| {
            assert_eq!(instance.set_real("vt_true", 150.0 + instance.time), fmi2OK);
            instance.step(H);
            instance.get("vt")
        })
        .collect()
}

#[test]
fn a_serialized_sensor_state_continues_with_the_same_noise() {
    let fmu = Fmu::load("Sensors", "sensors-state");
    let mut a = fmu.instantiate("a");
    a.initialize(
        &[("vt_noise", 0.5), ("vt_lag", 0.3), ("sample_period", 0.05)],
        &[("seed", 42)],
    );
    fly(&mut a, 123);
    let state = a.get_state();
    let bytes = a.serialize(state);
    a.free_state(state);
    let t = a.time;
    let expected = fly(&mut a, 200);

    // Into a fresh instance, initialized with other parameters: the state brings its own.
    let mut b = fmu.instantiate("b");
    b.initialize(&[], &[("seed", 7)]);
    let restored = b.deserialize(&bytes).expect("the state deserializes");
    assert_eq!(b.set_state(restored), fmi2OK, "{}", b.last_message());
    b.free_state(restored);
    b.time = t;
    assert_eq!(fly(&mut b, 200), expected);
    assert!(
        expected.windows(2).any(|w| w[0] != w[1]),
        "the sensor moves"
    );
}

#[test]
fn two_instances_with_the_same_seed_measure_the_same_and_with_another_seed_not() {
    let fmu = Fmu::load("Sensors", "sensors-seeds");
    let run = |name: &str, seed: i32| {
        let mut s = fmu.instantiate(name);
        s.initialize(&[("vt_noise", 1.0)], &[("seed", seed)]);
        fly(&mut s, 100)
    };
    let (a, b, c) = (run("a", 3), run("b", 3), run("c", 4));
    assert_eq!(a, b);
    assert!(a.iter().zip(&c).all(|(x, y)| x != y));
}

#[test]
fn a_negative_lag_is_refused_with_the_valid_range() {
    let fmu = Fmu::load("Sensors", "sensors-range");
    let mut s = fmu.instantiate("s");
    assert_eq!(s.setup(0.0), fmi2OK);
    assert_eq!(s.set_real("psi_lag", -1.0), fmi2Error);
    assert!(
        s.last_message()
            .contains("psi_lag = -1 is outside its valid range [0, inf] s"),
        "{}",
        s.last_message()
    );
}

#[test]
fn the_wind_fmu_blows_the_step_from_its_communication_point() {
    let fmu = Fmu::load("Wind", "wind");
    let mut w = fmu.instantiate("w");
    w.initialize(
        &[("step_time", 0.5), ("step_speed", 30.0), ("step_from", 0.0)],
        &[],
    );
    assert_eq!(w.get("wind_n"), 0.0);
    for k in 1..=100 {
        w.step(H);
        let expected = if k >= 50 { -30.0 } else { 0.0 };
        assert_eq!(w.get("wind_n"), expected, "at t = {}", w.time);
        assert_eq!(w.get("wind_e"), 0.0);
        assert_eq!(w.get("wind_d"), 0.0);
    }
}
