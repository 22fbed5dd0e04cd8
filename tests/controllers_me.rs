//! The controllers that are also Model Exchange FMUs (docs/model-exchange.md, "The controllers
//! as Model Exchange"), through their C API in `dist/`: RK4 of the Model Exchange derivatives
//! flies as Co-Simulation in small steps does, the directional derivatives are the central
//! differences of the derivatives and outputs, and the ModelStructure declares every partial
//! that is not zero.

mod common;

use common::Fmu;
use flightfmu::fmi::fmi2::ffi::*;
use flightfmu::fmi::{Causality, Start};

/// The Real inputs and the outputs of FMU `id`, by name.
fn inputs_and_outputs(id: &str) -> (Vec<&'static str>, Vec<&'static str>) {
    let info = (flightfmu::models::FMUS.iter())
        .find(|f| f.info.identifier == id)
        .unwrap()
        .info;
    let named = |causality: Causality| -> Vec<&'static str> {
        (info.variables.iter())
            .filter(|v| v.causality == causality && matches!(v.start, Start::Real(_)))
            .map(|v| v.name)
            .collect()
    };
    (named(Causality::Input), named(Causality::Output))
}

/// (FMU, the inputs and parameters set at initialization, the inputs stepped after it):
/// off trim, nothing saturating over the seconds flown.
#[allow(clippy::type_complexity)]
const CASES: &[(&str, &[(&str, f64)], &[(&str, f64)])] = &[
    (
        "FixedWingAutopilot",
        &[
            ("trim_throttle", 0.3),
            ("trim_elevator", -0.02),
            ("vt_cmd", 150.0),
            ("vt", 150.0),
        ],
        &[
            ("nz_cmd", 1.2),
            ("bank_error", 0.1),
            ("vt", 148.0),
            ("beta", 0.02),
            ("r", 0.05),
        ],
    ),
    (
        "VtolAttitude",
        &[("h", 10.0), ("h_cmd", 10.0), ("rotor_speed", 1032.0)],
        &[
            ("phi_cmd", 0.02),
            ("theta_cmd", -0.03),
            ("psi_cmd", 0.02),
            ("p", 0.02),
            ("vel_d", -0.05),
        ],
    ),
    (
        "Sensors",
        &[
            ("vt_true", 150.0),
            ("vt_lag", 0.2),
            ("psi_lag", 0.5),
            ("q_lag", 0.05),
            ("q_bias", 0.01),
        ],
        &[("vt_true", 155.0), ("psi_true", 0.3), ("q_true", -0.1)],
    ),
    (
        "FixedWingGuidance",
        &[("pos_n", 10.0), ("vel_n", 156.0), ("vt", 156.0)],
        // ahead of the progress the start found (at 10 m), where the nearest point moves on
        &[
            ("pos_n", 20.0),
            ("pos_e", 15.0),
            ("h", 8.0),
            ("vel_e", 3.0),
            ("vel_d", -2.0),
            ("alpha", 0.05),
            ("beta", 0.01),
            ("phi", 0.1),
            ("theta", 0.06),
            ("psi", 0.02),
        ],
    ),
    (
        // the paper's attitude scenario: its first item, 5 s of open attitude commands at the
        // altitude it starts at (the altitude profile's climb-rate limit is off in ME)
        "VtolGuidance",
        &[("h", 0.0)],
        &[
            ("pos_n", 0.5),
            ("pos_e", -0.3),
            ("vel_n", 0.2),
            ("psi", 0.1),
        ],
    ),
    (
        "Wind",
        &[
            ("mean_speed", 3.0),
            ("gust_start", 0.2),
            ("gust_length", 2.0),
            ("gust_amplitude", 5.0),
            ("gust_down", 1.0),
        ],
        &[("airspeed", 150.0), ("altitude", 300.0), ("heading", 0.5)],
    ),
];

#[test]
fn rk4_of_model_exchange_flies_as_co_simulation_in_small_steps() {
    for &(id, start, stepped) in CASES {
        let fmu = Fmu::load(id, "me-limit");
        let n = fmu.state_names().len();
        let (_, outputs) = inputs_and_outputs(id);
        let mut cs = fmu.instantiate("cs");
        let mut me = fmu.instantiate_me("me");
        cs.initialize(start, &[]);
        me.initialize(start, &[]);
        me.start_continuous_time();
        for (name, v) in stepped {
            assert_eq!(cs.set_real(name, *v), fmi2OK);
            assert_eq!(me.set_real(name, *v), fmi2OK);
        }
        // 1 s: CS in steps of 0.1 ms, RK4 of ME in steps of 1 ms
        for _ in 0..10_000 {
            cs.step(1e-4);
        }
        for k in 0..1000 {
            common::me_rk4_step(&mut me, n, k as f64 * 1e-3, 1e-3);
        }
        let (mut worst, mut at) = (0.0f64, "");
        for name in &outputs {
            let (a, b) = (me.get(name), cs.get(name));
            let d = (a - b).abs() / b.abs().max(1.0);
            if d > worst {
                (worst, at) = (d, name);
            }
        }
        println!("{id}: 1 s, RK4 of ME (1 ms) against CS (0.1 ms): largest difference {worst:.1e} at {at}");
        assert!(worst < 2e-5, "{id}: {worst} at {at}");
    }
}

#[test]
fn directional_derivatives_are_exact_and_the_structure_declares_every_partial() {
    for &(id, start, stepped) in CASES {
        let fmu = Fmu::load(id, "me-jacobian");
        let (inputs, outputs) = inputs_and_outputs(id);
        let mut me = fmu.instantiate_me("me");
        me.initialize(start, &[]);
        me.start_continuous_time();
        for (name, v) in stepped {
            assert_eq!(me.set_real(name, *v), fmi2OK);
        }
        let states = fmu.state_names();
        let n = states.len();
        let (_, x) = me.continuous_states(n);
        // away from the start point, where the states are off their steady state
        let moved: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, x)| x + 1e-3 * (i as f64 + 1.0))
            .collect();
        assert_eq!(me.set_continuous_states(&moved), fmi2OK);
        let scale: Vec<f64> = (states.iter().map(|s| me.get(s)))
            .chain(inputs.iter().map(|i| me.get(i)))
            .collect();
        let (worst, at) = common::directional_derivatives_against_differences(
            &me,
            &fmu,
            &inputs,
            &outputs,
            |j| 1e-6 * scale[j].abs().max(1.0),
        );
        println!("{id}: exact against central differences: {worst:.1e} at {at}");
        assert!(worst < 1e-6, "{id}: {worst} at {at}");
        // every partial that is not zero is declared
        let knowns: Vec<u32> = (states.iter().map(|s| fmu.vr(s)))
            .chain(inputs.iter().map(|i| fmu.vr(i)))
            .collect();
        for (unknown, declared) in fmu.declared_dependencies() {
            let declared = declared.expect("exact dependencies");
            for &known in &knowns {
                let (status, d) = me.directional_derivative(&[unknown], &[known], &[1.0]);
                assert_eq!(status, fmi2OK);
                assert!(
                    d[0] == 0.0 || declared.contains(&known),
                    "{id}: {unknown} on {known} is not declared"
                );
            }
        }
    }
}
