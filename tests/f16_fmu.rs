//! F16.fmu from `dist/`, through the C API as an importer uses it.

mod common;

use common::Fmu;
use flightfmu::fmi::fmi2::ffi::*;

const TRIM_INPUTS: [(&str, &str); 4] = [
    ("throttle_cmd", "trim_throttle"),
    ("elevator_cmd", "trim_elevator"),
    ("aileron_cmd", "trim_aileron"),
    ("rudder_cmd", "trim_rudder"),
];

fn fly_trimmed(instance: &common::Instance) {
    for (input, trim) in TRIM_INPUTS {
        assert_eq!(instance.set_real(input, instance.get(trim)), fmi2OK);
    }
}

const OUTPUTS: [&str; 12] = [
    "vt", "alpha", "beta", "phi", "theta", "psi", "q", "pos_n", "pos_e", "h", "power", "elevator",
];

fn record(instance: &mut common::Instance, fmu: &Fmu, steps: usize, h: f64) -> Vec<Vec<f64>> {
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| fmu.vr(n)).collect();
    (0..steps)
        .map(|_| {
            instance.step(h);
            instance.get_many(&vrs)
        })
        .collect()
}

#[test]
fn sixty_seconds_from_trim_with_the_trim_inputs_hold_altitude_and_speed() {
    let fmu = Fmu::load("F16", "trim60");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[], &[]);
    fly_trimmed(&f16);
    let (h0, vt0) = (f16.get("h"), f16.get("vt"));
    assert!((vt0 - 502.0 * 0.3048).abs() < 1e-9);
    for _ in 0..6000 {
        f16.step(0.01);
    }
    let (dh, dvt) = (f16.get("h") - h0, f16.get("vt") - vt0);
    println!("after 60 s from trim: altitude change {dh:.3e} m, airspeed change {dvt:.3e} m/s");
    assert!(dh.abs() < 1.0, "altitude drifted {dh} m");
    assert!(dvt.abs() < 0.1, "airspeed drifted {dvt} m/s");
    assert!(
        (f16.get("pos_n") - vt0 * 60.0).abs() < 1.0,
        "flew {} m north",
        f16.get("pos_n")
    );
}

#[test]
fn a_restored_state_continues_identically_in_memory_and_serialized() {
    let fmu = Fmu::load("F16", "state");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[("xcg", 0.30)], &[]);
    fly_trimmed(&f16);
    assert_eq!(
        f16.set_real("elevator_cmd", f16.get("trim_elevator") - 0.02),
        fmi2OK
    );
    record(&mut f16, &fmu, 100, 0.01);
    common::assert_state_restores(&fmu, &mut f16, |f| record(f, &fmu, 300, 0.01));
}

#[test]
fn corrupted_or_foreign_states_are_refused_with_a_message() {
    let fmu = Fmu::load("F16", "corrupt");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[], &[]);
    let saved = f16.get_state();
    let bytes = f16.serialize(saved);
    for i in (0..bytes.len()).step_by(7) {
        let mut bad = bytes.clone();
        bad[i] ^= 0x40;
        assert_eq!(
            f16.deserialize(&bad),
            Err(fmi2Error),
            "byte {i} corrupted was accepted"
        );
    }
    assert_eq!(f16.deserialize(&bytes[..bytes.len() / 2]), Err(fmi2Error));
    assert_eq!(f16.deserialize(b"not a state"), Err(fmi2Error));
    assert!(
        f16.last_message().contains("fmi2DeSerializeFMUstate"),
        "{}",
        f16.last_message()
    );
    // Still flying after all of that.
    f16.step(0.01);
    f16.free_state(saved);
}

#[test]
fn reset_then_rerun_gives_identical_results() {
    let fmu = Fmu::load("F16", "reset");
    let mut f16 = fmu.instantiate("f16");
    let run = |f16: &mut common::Instance| {
        f16.initialize(&[("xcg", 0.30)], &[]);
        fly_trimmed(f16);
        assert_eq!(f16.set_real("aileron_cmd", 0.05), fmi2OK);
        record(f16, &fmu, 200, 0.02)
    };
    let first = run(&mut f16);
    assert_eq!(f16.reset(), fmi2OK);
    assert_eq!(run(&mut f16), first);
}

#[test]
fn calls_out_of_order_are_refused_with_a_message_and_change_nothing() {
    let fmu = Fmu::load("F16", "order");
    let mut f16 = fmu.instantiate("f16");
    assert_eq!(f16.do_step_at(0.0, 0.01), fmi2Error);
    assert!(
        f16.last_message().contains("fmi2DoStep") && f16.last_message().contains("Instantiated"),
        "{}",
        f16.last_message()
    );
    assert_eq!(
        f16.get_real_status(fmu.vr("vt")).0,
        fmi2Error,
        "fmi2GetReal before initialization"
    );
    assert_eq!(f16.exit_init(), fmi2Error);
    f16.initialize(&[], &[]);
    assert_eq!(f16.setup(0.0), fmi2Error);
    assert_eq!(f16.enter_init(), fmi2Error);
    assert_eq!(
        f16.do_step_at(5.0, 0.01),
        fmi2Error,
        "a communication point that is not the FMU's time"
    );
    assert!(f16.last_message().contains("currentCommunicationPoint"));
    assert_eq!(f16.do_step_at(0.0, -0.01), fmi2Error);
    assert_eq!(f16.do_step_at(0.0, f64::NAN), fmi2Error);
    f16.step(0.01);
    assert_eq!(f16.terminate(), fmi2OK);
    assert_eq!(
        f16.do_step_at(f16.time, 0.01),
        fmi2Error,
        "fmi2DoStep after fmi2Terminate"
    );
    assert!(
        f16.get("vt") > 150.0,
        "outputs stay readable after termination"
    );
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_range() {
    let fmu = Fmu::load("F16", "values");
    let mut f16 = fmu.instantiate("f16");
    assert_eq!(f16.set_real("xcg", 0.9), fmi2Error);
    let m = f16.last_message();
    assert!(m.contains("xcg") && m.contains("[0.1, 0.6]"), "{m}");
    assert_eq!(f16.set_real("vt_0", f64::NAN), fmi2Error);
    assert!(
        f16.last_message().contains("vt_0"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.set_real("throttle_cmd", f64::INFINITY), fmi2Error);
    assert_eq!(f16.set_integer("trim_mode", 7), fmi2Error);
    assert!(f16.last_message().contains("trim_mode"));
    assert_eq!(
        f16.set_real("vt", 100.0),
        fmi2Error,
        "an output cannot be set"
    );
    assert_eq!(f16.set_real_vr(100_000, 1.0), fmi2Error);
    assert!(f16.last_message().contains("100000"));
    assert_eq!(f16.set_integer("xcg", 1), fmi2Error, "wrong type");

    f16.initialize(&[], &[]);
    let vt = f16.get("vt");
    assert_eq!(
        f16.set_real("xcg", 0.3),
        fmi2Error,
        "a fixed parameter after initialization"
    );
    assert!(
        f16.last_message().contains("fixed parameter"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.set_real("elevator_cmd", f64::NAN), fmi2Error);
    assert_eq!(
        f16.raw_get_real(&fmu.vr("vt"), 1, std::ptr::null_mut()),
        fmi2Error,
        "NULL value pointer"
    );
    // Nothing was lost: the instance flies on from where it was.
    assert_eq!(f16.get("vt"), vt);
    fly_trimmed(&f16);
    f16.step(0.01);
    // A command beyond a servo limit is saturated, not refused.
    assert_eq!(f16.set_real("elevator_cmd", 1.0), fmi2OK);
    for _ in 0..100 {
        f16.step(0.01);
    }
    assert!(
        (f16.get("elevator") - 25f64.to_radians()).abs() < 1e-5,
        "elevator {}",
        f16.get("elevator")
    );
    assert!(f16.get("elevator") <= 25f64.to_radians());
}

#[test]
fn instantiation_checks_guid_and_interface_type() {
    let fmu = Fmu::load("F16", "guid");
    let err = fmu
        .instantiate_with(
            "f16",
            fmi2CoSimulation,
            "{00000000-0000-0000-0000-000000000000}",
        )
        .err()
        .unwrap();
    assert!(err.iter().any(|m| m.contains("GUID")), "{err:?}");
    assert!(fmu
        .instantiate_with("f16", fmi2ModelExchange, &fmu.guid)
        .is_ok());
    let err = fmu.instantiate_with("f16", 2, &fmu.guid).err().unwrap();
    assert!(err.iter().any(|m| m.contains("fmuType = 2")), "{err:?}");
    assert!(fmu
        .instantiate_with("", fmi2CoSimulation, &fmu.guid)
        .is_err());
}

#[test]
fn a_state_the_model_cannot_handle_ends_the_step_with_an_error_and_finite_outputs() {
    let fmu = Fmu::load("F16", "limits");
    let mut f16 = fmu.instantiate("f16");
    // Straight up at 300 m/s, 40 m under the top of the model's atmosphere.
    f16.initialize(
        &[
            ("vt_0", 300.0),
            ("h_0", 42_960.0),
            ("theta_0", 1.5),
            ("power_0", 100.0),
        ],
        &[("trim_mode", 0)],
    );
    assert_eq!(f16.set_real("throttle_cmd", 1.0), fmi2OK);
    let saved = f16.get_state();
    let mut status = fmi2OK;
    while status == fmi2OK && f16.time < 2.0 {
        status = f16.do_step_at(f16.time, 0.01);
        if status == fmi2OK {
            f16.time += 0.01;
        }
    }
    assert_eq!(status, fmi2Error);
    assert!(
        f16.last_message().contains("altitude"),
        "{}",
        f16.last_message()
    );
    for name in ["vt", "h", "alpha", "theta"] {
        assert!(
            f16.get(name).is_finite(),
            "{name} not finite after the failed step"
        );
    }
    assert!(f16.get("h") <= 43_000.0);
    // From the error state, a saved state brings it back.
    assert_eq!(f16.set_state(saved), fmi2OK);
    f16.time = 0.0;
    f16.step(0.01);
    f16.free_state(saved);
}

#[test]
fn many_instances_in_parallel_threads_match_one_alone() {
    let fmu = Fmu::load("F16", "threads");
    let fly = |aileron: f64| {
        let mut f16 = fmu.instantiate("f16");
        f16.initialize(&[("xcg", 0.30)], &[]);
        fly_trimmed(&f16);
        assert_eq!(f16.set_real("aileron_cmd", aileron), fmi2OK);
        record(&mut f16, &fmu, 300, 0.01)
    };
    let alone: Vec<_> = (0..4).map(|i| fly(0.01 * i as f64)).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..16)
            .map(|k| s.spawn(move || fly(0.01 * (k % 4) as f64)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, run) in parallel.iter().enumerate() {
        assert_eq!(run, &alone[k % 4], "instance {k}");
    }
}

#[test]
fn any_communication_step_lands_exactly_on_its_point() {
    let fmu = Fmu::load("F16", "steps");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[], &[]);
    fly_trimmed(&f16);
    for h in [0.0123, 0.001, 0.05, 0.2, 1.0 / 3.0] {
        f16.step(h);
    }
    let t = 0.0123 + 0.001 + 0.05 + 0.2 + 1.0 / 3.0;
    assert_eq!(f16.last_successful_time(), t);
}

#[test]
fn the_default_solver_step_is_accurate_against_a_much_finer_one() {
    let fmu = Fmu::load("F16", "accuracy");
    let fly = |solver_step: f64| {
        let mut f16 = fmu.instantiate("f16");
        f16.initialize(&[("xcg", 0.30), ("solver_step", solver_step)], &[]);
        fly_trimmed(&f16);
        // An elevator doublet and an aileron pulse: servos at their rate limits.
        let trim = f16.get("trim_elevator");
        let mut out = Vec::new();
        for k in 0..1000 {
            let t = k as f64 * 0.01;
            let doublet = if t < 1.0 {
                0.0
            } else if t < 2.0 {
                -0.05
            } else if t < 3.0 {
                0.05
            } else {
                0.0
            };
            assert_eq!(f16.set_real("elevator_cmd", trim + doublet), fmi2OK);
            assert_eq!(
                f16.set_real(
                    "aileron_cmd",
                    if (4.0..5.0).contains(&t) { 0.1 } else { 0.0 }
                ),
                fmi2OK
            );
            f16.step(0.01);
            out.push([f16.get("alpha"), f16.get("q"), f16.get("phi"), f16.get("h")]);
        }
        out
    };
    let default = fly(0.005);
    let fine = fly(1e-4);
    let max_error = |i: usize| {
        default
            .iter()
            .zip(&fine)
            .map(|(a, b)| (a[i] - b[i]).abs())
            .fold(0.0, f64::max)
    };
    let (alpha, q, phi, h) = (max_error(0), max_error(1), max_error(2), max_error(3));
    println!("solver_step 0.005 s vs 1e-4 s over a 10 s doublet: |d alpha| {alpha:.2e} rad, |d q| {q:.2e} rad/s, |d phi| {phi:.2e} rad, |d h| {h:.2e} m");
    assert!(
        alpha < 1e-5 && q < 1e-4 && phi < 1e-4 && h < 5e-3,
        "alpha {alpha} q {q} phi {phi} h {h}"
    );
}

#[test]
fn log_categories_filter_the_debug_messages_and_errors_always_come_with_their_reason() {
    let fmu = Fmu::load("F16", "logging");
    let mut f16 = fmu.instantiate("f16"); // loggingOn = false
    let trim_events = |f16: &common::Instance| {
        f16.messages()
            .iter()
            .filter(|m| m.contains("logEvents") && m.contains("trim"))
            .count()
    };
    // Logging off altogether: a refused call still says why, under its category.
    assert_eq!(f16.set_debug_logging(false, &[]), fmi2OK);
    assert_eq!(f16.set_real("xcg", 9.0), fmi2Error);
    assert!(
        f16.last_message()
            .contains("logStatusError: fmi2SetReal: xcg"),
        "{}",
        f16.last_message()
    );
    // Only the listed categories: no events.
    assert_eq!(f16.set_debug_logging(true, &["logStatusError"]), fmi2OK);
    f16.initialize(&[], &[]);
    assert_eq!(trim_events(&f16), 0, "{:?}", f16.messages());
    // Events on: initialization reports the trim.
    assert_eq!(f16.reset(), fmi2OK);
    assert_eq!(f16.set_debug_logging(true, &["logEvents"]), fmi2OK);
    f16.initialize(&[], &[]);
    assert_eq!(trim_events(&f16), 1, "{:?}", f16.messages());
    // And off again by name.
    assert_eq!(f16.reset(), fmi2OK);
    assert_eq!(f16.set_debug_logging(false, &["logEvents"]), fmi2OK);
    f16.initialize(&[], &[]);
    assert_eq!(trim_events(&f16), 1);
    assert_eq!(f16.set_debug_logging(true, &["logNonsense"]), fmi2Error);
    assert!(f16.last_message().contains("logNonsense") && f16.last_message().contains("logEvents"));
}

#[test]
fn the_status_functions_answer_as_the_standard_says() {
    let fmu = Fmu::load("F16", "status");
    let mut f16 = fmu.instantiate("f16");
    assert_eq!(
        f16.do_step_status(),
        fmi2Error,
        "before initialization: wrong state"
    );
    f16.initialize(&[], &[]);
    f16.step(0.01);
    // No step is ever pending: the DoStep status is not available, and nothing to cancel.
    assert_eq!(f16.do_step_status(), fmi2Discard);
    assert_eq!(f16.terminated_status(), (fmi2OK, fmi2False));
    assert_eq!(f16.cancel_step(), fmi2Error);
    assert_eq!(f16.last_successful_time(), 0.01);
    f16.step(0.01);
}

#[test]
fn a_state_is_freed_by_the_instance_that_made_it() {
    let fmu = Fmu::load("F16", "ownership");
    let mut a = fmu.instantiate("a");
    a.initialize(&[], &[]);
    let b = fmu.instantiate("b");
    let state = a.get_state();
    // Another instance may restore it, not free it.
    assert_eq!(b.set_state(state), fmi2OK);
    let mut s = state;
    assert_eq!(unsafe { b.raw_free_state(&mut s) }, fmi2Error);
    assert!(
        b.last_message().contains("another instance"),
        "{}",
        b.last_message()
    );
    a.free_state(state);
    // States left unfreed are freed with their instance (no leak, no double free).
    let _left = a.get_state();
    drop(a);
}

#[test]
fn a_trim_that_cannot_converge_is_an_error_with_its_residual_and_can_be_corrected() {
    let fmu = Fmu::load("F16", "trimfail");
    let mut f16 = fmu.instantiate("f16");
    assert_eq!(f16.setup(0.0), fmi2OK);
    assert_eq!(f16.enter_init(), fmi2OK);
    assert_eq!(f16.set_real("vt_0", 30.0), fmi2OK); // far too slow to fly level
    assert_eq!(f16.exit_init(), fmi2Error);
    let m = f16.last_message();
    assert!(
        m.contains("fmi2ExitInitializationMode") && m.contains("trim") && m.contains("residual"),
        "{m}"
    );
    // Still in initialization mode: a flyable speed, and it goes on.
    assert_eq!(f16.set_real("vt_0", 150.0), fmi2OK);
    assert_eq!(f16.exit_init(), fmi2OK, "{}", f16.last_message());
    f16.step(0.01);
}

#[test]
fn a_trim_just_past_the_data_trims_with_a_warning_that_says_where() {
    // Stevens & Lewis Table 3.6-2's slowest level flight (docs/data.md): 130 ft/s needs alpha
    // 45.6°, past the tables' 45°, where they extrapolate linearly as the book's do
    let fmu = Fmu::load("F16", "pastdata");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[("vt_0", 130.0 * 0.3048), ("xcg", 0.35)], &[]);
    let messages = f16.messages();
    let warning = messages
        .iter()
        .find(|m| m.contains("outside the data"))
        .unwrap_or_else(|| panic!("no warning: {messages:?}"));
    assert!(
        warning.contains("logStatusWarning") && warning.contains("alpha 45.59°"),
        "{warning}"
    );
    // the book's throttle, alpha and elevator, to their printed digits
    assert!((f16.get("trim_throttle") - 0.816).abs() <= 0.0005);
    assert!((f16.get("alpha").to_degrees() - 45.6).abs() <= 0.05);
    assert!((f16.get("trim_elevator").to_degrees() - 20.1).abs() <= 0.05);
    // and it flies from there: a second of steady flight at the trim
    fly_trimmed(&f16);
    for _ in 0..100 {
        f16.step(0.01);
    }
    assert!(
        (f16.get("vt") - 130.0 * 0.3048).abs() < 1e-3,
        "{}",
        f16.get("vt")
    );
    assert!(f16.get("h").abs() < 1e-3, "{}", f16.get("h"));
}

// Model Exchange.

/// The number of continuous states: the rigid body's 13, power, three servos.
const STATES: usize = 17;

/// An ME instance trimmed with `parameters` (xcg etc.), in Continuous-Time Mode, with the
/// trim inputs set.
fn me_trimmed<'a>(fmu: &'a Fmu, name: &str, parameters: &[(&str, f64)]) -> common::Instance<'a> {
    let mut f16 = fmu.instantiate_me(name);
    f16.initialize(parameters, &[]);
    f16.start_continuous_time();
    fly_trimmed(&f16);
    f16
}

#[test]
fn the_model_exchange_call_sequence_and_its_refusals() {
    let fmu = Fmu::load("F16", "me-sequence");
    assert_eq!(fmu.state_names().len(), STATES);
    let mut f16 = fmu.instantiate_me("f16");
    // Before initialization: nominals, nothing that needs the state.
    assert_eq!(f16.nominals(STATES).0, fmi2OK);
    assert_eq!(f16.derivatives(STATES).0, fmi2Error);
    assert!(
        f16.last_message()
            .contains("fmi2GetDerivatives: not allowed in state Instantiated"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.enter_event_mode(), fmi2Error);
    assert_eq!(f16.setup(0.0), fmi2OK);
    assert_eq!(f16.enter_init(), fmi2OK);
    assert_eq!(f16.set_real("xcg", 0.3), fmi2OK);
    // In initialization mode the states are the trim's already.
    let (status, x_init) = f16.continuous_states(STATES);
    assert_eq!(status, fmi2OK, "{}", f16.last_message());
    assert_eq!(f16.exit_init(), fmi2OK);
    // Event Mode: no event indicators, no discrete states.
    assert_eq!(f16.event_indicators(0).0, fmi2OK);
    assert_eq!(f16.event_indicators(1).0, fmi2Error);
    assert!(
        f16.last_message().contains("has 0"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.set_continuous_states(&x_init), fmi2Error);
    assert!(
        f16.last_message()
            .contains("allowed in: ContinuousTimeMode"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.completed_integrator_step().0, fmi2Error);
    assert_eq!(f16.do_step_at(0.0, 0.01), fmi2Error);
    assert!(
        f16.last_message()
            .contains("a function of CoSimulation only"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.last_successful_time_status(), fmi2Error);
    f16.start_continuous_time();
    assert_eq!(f16.enter_continuous_time_mode(), fmi2Error);
    assert_eq!(f16.new_discrete_states().0, fmi2Error);
    let (status, x) = f16.continuous_states(STATES);
    assert_eq!(status, fmi2OK);
    assert_eq!(x, x_init);
    // The state vector is the state variables.
    let names = fmu.state_names();
    for (name, value) in names.iter().zip(&x) {
        assert_eq!(f16.get(name), *value, "{name}");
    }
    // In Continuous-Time Mode only continuous inputs are set; wrong lengths, NaN refused.
    assert_eq!(f16.set_real("elevator_cmd", 0.01), fmi2OK);
    assert_eq!(f16.set_real("xcg", 0.31), fmi2Error);
    assert!(f16.last_message().contains("xcg"), "{}", f16.last_message());
    assert_eq!(f16.set_integer("trim_mode", 0), fmi2Error);
    assert_eq!(f16.derivatives(STATES - 1).0, fmi2Error);
    assert!(
        f16.last_message().contains("nx = 16, but this FMU has 17"),
        "{}",
        f16.last_message()
    );
    let mut bad = x.clone();
    bad[3] = f64::NAN;
    assert_eq!(f16.set_continuous_states(&bad), fmi2Error);
    assert!(
        f16.last_message().contains("u_ground"),
        "{}",
        f16.last_message()
    );
    bad[3] = x[3];
    bad[6..10].copy_from_slice(&[0.0; 4]);
    assert_eq!(f16.set_continuous_states(&bad), fmi2Error);
    assert!(
        f16.last_message().contains("q0..q3"),
        "{}",
        f16.last_message()
    );
    assert_eq!(
        f16.continuous_states(STATES).1,
        x,
        "a refused set changes nothing"
    );
    // A state where the model is not defined: fmi2Discard, an integrator retries (the reason
    // in the debug category logStatusDiscard).
    assert_eq!(f16.set_debug_logging(true, &["logStatusDiscard"]), fmi2OK);
    let mut slow = x.clone();
    slow[3..6].copy_from_slice(&[0.1, 0.0, 0.0]);
    assert_eq!(f16.set_continuous_states(&slow), fmi2OK);
    assert_eq!(f16.derivatives(STATES).0, fmi2Discard);
    assert!(
        f16.last_message().contains("airspeed"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.get_real_status(fmu.vr("alpha")).0, fmi2Discard);
    assert_eq!(f16.set_continuous_states(&x), fmi2OK);
    assert_eq!(f16.derivatives(STATES).0, fmi2OK);
    assert_eq!(f16.set_time(f64::INFINITY), fmi2Error);
    common::me_rk4_step(&mut f16, STATES, 0.0, 0.01);
    assert_eq!(f16.enter_event_mode(), fmi2OK);
    assert_eq!(f16.set_real("elevator_cmd", 0.0), fmi2OK);
    assert_eq!(f16.new_discrete_states().0, fmi2OK);
    assert_eq!(f16.terminate(), fmi2OK);
    assert_eq!(f16.derivatives(STATES).0, fmi2OK);
    assert_eq!(f16.nominals(STATES).0, fmi2OK);
    assert_eq!(f16.enter_event_mode(), fmi2Error);
    assert_eq!(f16.reset(), fmi2OK);
    assert_eq!(f16.continuous_states(STATES).0, fmi2Error);
}

#[test]
fn a_co_simulation_instance_refuses_the_model_exchange_functions() {
    let fmu = Fmu::load("F16", "me-cs");
    let mut f16 = fmu.instantiate("f16");
    f16.initialize(&[], &[]);
    assert_eq!(f16.derivatives(STATES).0, fmi2Error);
    assert!(
        f16.last_message().contains(
            "a function of ModelExchange only; this instance was instantiated for CoSimulation"
        ),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.enter_event_mode(), fmi2Error);
    assert_eq!(f16.set_time(1.0), fmi2Error);
    f16.time = 0.0;
    // Co-Simulation shows the states and derivatives too, at the end of each step.
    f16.step(0.01);
    assert!((f16.get("der(h)") + f16.get("vel_d")).abs() < 1e-12);
}

#[test]
fn the_derivatives_are_the_co_simulation_models_at_the_same_state_and_inputs() {
    let fmu = Fmu::load("F16", "me-derivatives");
    let mut cs = fmu.instantiate("cs");
    cs.initialize(&[("xcg", 0.3)], &[]);
    fly_trimmed(&cs);
    assert_eq!(
        cs.set_real("elevator_cmd", cs.get("trim_elevator") - 0.05),
        fmi2OK
    );
    assert_eq!(cs.set_real("wind_n", -10.0), fmi2OK);
    for _ in 0..50 {
        cs.step(0.01);
    }
    let mut me = me_trimmed(&fmu, "me", &[("xcg", 0.3)]);
    let names = fmu.state_names();
    let x: Vec<f64> = names.iter().map(|n| cs.get(n)).collect();
    assert_eq!(me.set_continuous_states(&x), fmi2OK);
    for input in [
        "throttle_cmd",
        "elevator_cmd",
        "aileron_cmd",
        "rudder_cmd",
        "wind_n",
    ] {
        assert_eq!(me.set_real(input, cs.get(input)), fmi2OK);
    }
    let (status, dx) = me.derivatives(STATES);
    assert_eq!(status, fmi2OK);
    for (name, d) in names.iter().zip(&dx) {
        let expected = cs.get(&format!("der({name})"));
        assert!(
            (d - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "der({name}): {d} vs {expected}"
        );
    }
    // ... and the outputs too.
    for name in [
        "vt", "alpha", "beta", "nz", "ax", "mach", "thrust", "elevator", "psi", "h",
    ] {
        let (a, b) = (me.get(name), cs.get(name));
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1.0),
            "{name}: {a} vs {b}"
        );
    }
    // The servos move at their rate limit, the elevator towards its command.
    assert!(dx[14] < 0.0 && dx[14].abs() <= 60f64.to_radians() + 1e-12);
    let _ = &mut me;
}

#[test]
fn an_rk4_integration_through_model_exchange_flies_the_co_simulation_doublet() {
    let fmu = Fmu::load("F16", "me-rk4");
    let mut cs = fmu.instantiate("cs");
    cs.initialize(&[("xcg", 0.3)], &[]);
    fly_trimmed(&cs);
    let mut me = me_trimmed(&fmu, "me", &[("xcg", 0.3)]);
    let trim = cs.get("trim_elevator");
    let doublet = |t: f64| {
        trim + if t < 1.0 {
            -0.02
        } else if t < 2.0 {
            0.02
        } else {
            0.0
        }
    };
    let (mut worst_alpha, mut worst_h) = (0.0f64, 0.0f64);
    for k in 0..400 {
        let t = k as f64 * 0.01;
        assert_eq!(cs.set_real("elevator_cmd", doublet(t)), fmi2OK);
        assert_eq!(me.set_real("elevator_cmd", doublet(t)), fmi2OK);
        cs.step(0.01);
        // solver_step is 0.005: two RK4 steps per communication step, as Co-Simulation takes
        common::me_rk4_step(&mut me, STATES, t, 0.005);
        common::me_rk4_step(&mut me, STATES, t + 0.005, 0.005);
        worst_alpha = worst_alpha.max((me.get("alpha") - cs.get("alpha")).abs());
        worst_h = worst_h.max((me.get("h") - cs.get("h")).abs());
    }
    let (_, x) = me.continuous_states(STATES);
    let norm = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
    println!("4 s doublet, ME by RK4 against CS: alpha {worst_alpha:.2e} rad, h {worst_h:.2e} m; |q| - 1 = {:.1e}", norm - 1.0);
    assert!(worst_alpha < 1e-9, "alpha differs by {worst_alpha}");
    assert!(worst_h < 1e-6, "h differs by {worst_h}");
    assert!((norm - 1.0).abs() < 1e-9);
}

#[test]
fn the_quaternion_returns_to_unit_norm_under_an_integrator_that_drifts() {
    let fmu = Fmu::load("F16", "me-norm");
    let mut f16 = me_trimmed(&fmu, "f16", &[]);
    let (_, mut x) = f16.continuous_states(STATES);
    for q in &mut x[6..10] {
        *q *= 1.01; // an integrator's error, much larger than any tolerance
    }
    assert_eq!(f16.set_continuous_states(&x), fmi2OK);
    // the flight is the same: the physics sees the attitude normalized
    assert!((f16.get("vt") - 502.0 * 0.3048).abs() < 1e-9);
    for k in 0..100 {
        common::me_rk4_step(&mut f16, STATES, k as f64 * 0.01, 0.01);
    }
    let (_, x) = f16.continuous_states(STATES);
    let norm2: f64 = x[6..10].iter().map(|q| q * q).sum();
    // |q|² − 1 decays as exp(−2 k t) with k = 1/s: from 0.0201 to 0.0201 e^-2 after 1 s
    let expected = 0.0201 * (-2.0f64).exp();
    assert!(
        ((norm2 - 1.0) / expected - 1.0).abs() < 0.02,
        "|q|² − 1 = {}",
        norm2 - 1.0
    );
}

#[test]
fn the_nominals_are_the_declared_ones() {
    let fmu = Fmu::load("F16", "me-nominals");
    let f16 = fmu.instantiate_me("f16");
    let (status, nominals) = f16.nominals(STATES);
    assert_eq!(status, fmi2OK);
    let power = fmu.state_names().iter().position(|n| n == "power").unwrap();
    for (i, n) in nominals.iter().enumerate() {
        assert_eq!(*n, if i == power { 100.0 } else { 1.0 }, "{i}");
    }
}

#[test]
fn a_model_exchange_state_restores_with_its_continuous_states_and_time() {
    let fmu = Fmu::load("F16", "me-state");
    let mut f16 = me_trimmed(&fmu, "f16", &[("xcg", 0.3)]);
    assert_eq!(
        f16.set_real("elevator_cmd", f16.get("trim_elevator") - 0.02),
        fmi2OK
    );
    let fly = |f: &mut common::Instance, from: f64| -> Vec<f64> {
        for k in 0..50 {
            common::me_rk4_step(f, STATES, from + k as f64 * 0.01, 0.01);
        }
        f.continuous_states(STATES).1
    };
    fly(&mut f16, 0.0);
    // saved in the middle of an integrator step: off the unit sphere, at an odd time
    let (_, mut x) = f16.continuous_states(STATES);
    x[6] *= 1.000001;
    assert_eq!(f16.set_continuous_states(&x), fmi2OK);
    assert_eq!(f16.set_time(0.5), fmi2OK);
    let saved = f16.get_state();
    let first = fly(&mut f16, 0.5);
    assert_eq!(f16.set_state(saved), fmi2OK);
    assert_eq!(f16.continuous_states(STATES).1, x);
    assert_eq!(fly(&mut f16, 0.5), first, "fmi2SetFMUstate");
    let bytes = f16.serialize(saved);
    let mut other = fmu.instantiate_me("other");
    let restored = other.deserialize(&bytes).expect("deserialize");
    assert_eq!(other.set_state(restored), fmi2OK);
    assert_eq!(
        fly(&mut other, 0.5),
        first,
        "serialized, in another instance"
    );
    // its time came along: the instance is in Continuous-Time Mode at 0.5 s
    assert_eq!(other.completed_integrator_step().0, fmi2OK);
    // a Co-Simulation instance does not take a Model Exchange state
    let cs = fmu.instantiate("cs");
    assert_eq!(cs.deserialize(&bytes), Err(fmi2Error));
    assert!(
        cs.last_message().contains("ModelExchange"),
        "{}",
        cs.last_message()
    );
    other.free_state(restored);
    f16.free_state(saved);
}

#[test]
fn actuators_off_is_refused_in_model_exchange_and_can_be_corrected() {
    let fmu = Fmu::load("F16", "me-actuators");
    let mut f16 = fmu.instantiate_me("f16");
    assert_eq!(f16.setup(0.0), fmi2OK);
    assert_eq!(f16.enter_init(), fmi2OK);
    assert_eq!(f16.set_boolean("actuators", false), fmi2OK);
    assert_eq!(f16.exit_init(), fmi2Error);
    assert!(
        f16.last_message()
            .contains("actuators = false is not available in Model Exchange"),
        "{}",
        f16.last_message()
    );
    assert_eq!(f16.set_boolean("actuators", true), fmi2OK);
    assert_eq!(f16.exit_init(), fmi2OK);
}

/// The inputs and the (continuous) outputs, as the state-space function orders them.
const INPUTS: [&str; 7] = [
    "throttle_cmd",
    "elevator_cmd",
    "aileron_cmd",
    "rudder_cmd",
    "wind_n",
    "wind_e",
    "wind_d",
];
const ALL_OUTPUTS: [&str; 29] = [
    "vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "pos_n", "pos_e", "h", "vel_n",
    "vel_e", "vel_d", "u", "v", "w", "ax", "ay", "az", "mach", "qbar", "nz", "power", "thrust",
    "elevator", "aileron", "rudder",
];

/// Central-difference steps: 1e-4 of each known's scale (positions, velocities, power and
/// the wind 100, the quaternion and rates 10: their partials are small beside the 150 m/s they
/// multiply, whose rounding a shorter step would leave in the differences; surfaces and
/// commands 1).
fn step(j: usize) -> f64 {
    1e-4 * match j {
        0..=5 | 13 => 100.0,
        6..=12 => 10.0,
        _ if j >= STATES + 4 => 100.0,
        _ => 1.0,
    }
}

#[test]
fn directional_derivatives_are_exact_at_the_nominal_trim_and_in_a_turn_in_wind() {
    let fmu = Fmu::load("F16", "me-directional");
    for (mode, xcg) in [(1, 0.35), (2, 0.30)] {
        let mut f16 = fmu.instantiate_me("f16");
        f16.initialize(
            &[("xcg", xcg), ("trim_turn_rate", 0.05)],
            &[("trim_mode", mode)],
        );
        f16.start_continuous_time();
        fly_trimmed(&f16);
        if mode == 2 {
            for (w, v) in [("wind_n", -8.0), ("wind_e", 3.0), ("wind_d", 0.5)] {
                assert_eq!(f16.set_real(w, v), fmi2OK);
            }
        }
        let (worst, at) = common::directional_derivatives_against_differences(
            &f16,
            &fmu,
            &INPUTS,
            &ALL_OUTPUTS,
            step,
        );
        println!("trim_mode {mode}: largest relative difference {worst:.2e} at {at}");
        assert!(worst < 1e-6, "trim_mode {mode}: {worst:.2e} at {at}");
    }
}

#[test]
fn co_simulation_answers_with_the_model_exchange_partials_and_the_structure_is_exact() {
    let fmu = Fmu::load("F16", "cs-directional");
    let (mut me, mut cs) = (fmu.instantiate_me("me"), fmu.instantiate("cs"));
    me.initialize(&[("xcg", 0.3)], &[]);
    me.start_continuous_time();
    cs.initialize(&[("xcg", 0.3)], &[]);
    fly_trimmed(&me);
    fly_trimmed(&cs);
    let states = fmu.state_names();
    let knowns: Vec<u32> = (states.iter().map(|s| fmu.vr(s)))
        .chain(INPUTS.iter().map(|i| fmu.vr(i)))
        .collect();
    let declared = fmu.declared_dependencies();
    let unknowns: Vec<u32> = declared.iter().map(|(vr, _)| *vr).collect();
    let seed: Vec<f64> = (0..knowns.len()).map(|j| (j as f64 * 0.37).sin()).collect();
    let (status, from_me) = me.directional_derivative(&unknowns, &knowns, &seed);
    assert_eq!(status, fmi2OK, "{}", me.last_message());
    let (status, from_cs) = cs.directional_derivative(&unknowns, &knowns, &seed);
    assert_eq!(status, fmi2OK, "{}", cs.last_message());
    assert_eq!(from_me, from_cs);
    // Every partial that is not zero is declared, and far from every unknown depends on every
    // known.
    let mut declared_count = 0;
    for (j, known) in knowns.iter().enumerate() {
        let (_, column) = me.directional_derivative(&unknowns, &[*known], &[1.0]);
        for ((unknown, on), d) in declared.iter().zip(column) {
            let on = on
                .as_ref()
                .expect("every output and derivative declares its dependencies");
            if d != 0.0 {
                assert!(
                    on.contains(known),
                    "d {unknown} / d {} = {d} is not declared",
                    knowns[j]
                );
            }
        }
    }
    for (unknown, on) in &declared {
        let on = on.as_ref().unwrap();
        declared_count += on.len();
        assert!(
            on.iter().all(|k| knowns.contains(k)),
            "{unknown}: a dependency that is no known"
        );
    }
    let all = declared.len() * knowns.len();
    println!("{declared_count} of {all} dependencies declared");
    assert!(declared_count < all / 2, "{declared_count} of {all}");
}

#[test]
fn without_servos_co_simulation_answers_only_declared_partials() {
    // With actuators = false (Co-Simulation only) the deflections follow the commands: the
    // accelerations depend on them (declared), the outputs (held between communication
    // points) do not.
    let fmu = Fmu::load("F16", "cs-no-servos");
    let mut cs = fmu.instantiate("cs");
    assert_eq!(cs.setup(0.0), fmi2OK);
    assert_eq!(cs.enter_init(), fmi2OK);
    assert_eq!(cs.set_boolean("actuators", false), fmi2OK);
    assert_eq!(cs.exit_init(), fmi2OK, "{:?}", cs.messages());
    fly_trimmed(&cs);
    let knowns: Vec<u32> = (fmu.state_names().iter().map(|s| fmu.vr(s)))
        .chain(INPUTS.iter().map(|i| fmu.vr(i)))
        .collect();
    let declared = fmu.declared_dependencies();
    let unknowns: Vec<u32> = declared.iter().map(|(vr, _)| *vr).collect();
    let commands: Vec<u32> = INPUTS[..4].iter().map(|i| fmu.vr(i)).collect();
    let mut on_commands = 0;
    for known in &knowns {
        let (status, column) = cs.directional_derivative(&unknowns, &[*known], &[1.0]);
        assert_eq!(status, fmi2OK, "{}", cs.last_message());
        for ((unknown, on), d) in declared.iter().zip(column) {
            if d != 0.0 {
                assert!(
                    on.as_ref().unwrap().contains(known),
                    "d {unknown} / d {known} = {d} is not declared"
                );
                on_commands += usize::from(commands.contains(known));
            }
        }
    }
    println!("{on_commands} partials on the commands, all declared");
    assert!(on_commands > 4, "{on_commands}");
}
