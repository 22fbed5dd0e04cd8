//! How fast the F-16 flies: one derivative evaluation, one RK4 step of the whole plant, one
//! fmi2DoStep through the C-API layer. `cargo xtask bench` (release, criterion).

mod harness;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use flightfmu::fmi::fmi2::{self, ffi};
use flightfmu::fmi::{Log, Model, Values};
use flightfmu::math::control::Servo;
use flightfmu::math::state_space::StateSpace;
use flightfmu::models::f16::dynamics::{evaluate, Airframe, Controls};
use flightfmu::models::f16::fmu::{Inputs, TrimOutputs, Variables, VARIABLES};
use flightfmu::models::f16::state_space::Aircraft;
use flightfmu::models::f16::F16;
use nalgebra::Vector3;

/// A trimmed F-16 with its trim inputs set, and its values.
fn trimmed() -> (F16, Values) {
    let mut values = Values::start(Variables::ALL);
    let mut f16 = F16::new();
    f16.initialize(0.0, &mut values, &Log::silent()).unwrap();
    let trim = VARIABLES.trim.read(&values);
    let inputs = Inputs {
        throttle_cmd: trim.trim_throttle,
        elevator_cmd: trim.trim_elevator,
        aileron_cmd: trim.trim_aileron,
        rudder_cmd: trim.trim_rudder,
    };
    VARIABLES.inputs.write(&mut values, &inputs);
    (f16, values)
}

fn benches(c: &mut Criterion) {
    let airframe = Airframe::new(0.35);
    let trim = flightfmu::models::f16::trim::trim(
        &flightfmu::models::f16::trim::TrimRequest {
            vt: 153.0,
            altitude: 0.0,
            gamma: 0.0,
            psi: 0.0,
            kind: flightfmu::models::f16::trim::TrimKind::WingsLevel,
        },
        &airframe,
    )
    .unwrap();
    let controls: Controls = trim.controls;
    let wind = Vector3::new(-5.0, 2.0, 0.0);
    c.bench_function("f16 derivative evaluation", |b| {
        b.iter(|| {
            evaluate(
                black_box(&trim.state),
                black_box(&controls),
                black_box(&wind),
                &airframe,
            )
        })
    });

    // The exact derivatives of the whole plant (airframe, engine, servos) in its continuous
    // states: the full Jacobian of derivatives and outputs by the 17 states and 7 inputs in
    // one evaluation in 24-direction dual numbers, and one directional derivative.
    let aircraft = Aircraft {
        airframe,
        actuators: true,
        servos: [(25.0, 60.0), (21.5, 80.0), (30.0, 120.0)].map(|(limit, rate): (f64, f64)| {
            Servo {
                bandwidth: 20.2,
                limit: limit.to_radians(),
                rate_limit: rate.to_radians(),
            }
        }),
    };
    let (b, q) = (&trim.state.body, trim.state.body.attitude.quaternion());
    let x = [
        0.0,
        0.0,
        0.0,
        b.vel_body.x,
        b.vel_body.y,
        b.vel_body.z,
        q.w,
        q.i,
        q.j,
        q.k,
        b.omega.x,
        b.omega.y,
        b.omega.z,
        trim.state.power,
        controls.elevator,
        controls.aileron,
        controls.rudder,
    ];
    let u = [
        controls.throttle,
        controls.elevator,
        controls.aileron,
        controls.rudder,
        -5.0,
        2.0,
        0.0,
    ];
    c.bench_function("f16 exact Jacobian (17 states, 7 inputs)", |bench| {
        bench.iter(|| aircraft.linear(black_box(&x), black_box(&u)))
    });
    let (dx, du) = ([0.1; 17], [0.1; 7]);
    c.bench_function("f16 exact directional derivative", |bench| {
        bench.iter(|| aircraft.directional(black_box(&x), black_box(&u), &dx, &du))
    });

    // Flights restart from trim every 2000 steps (10 s), so that the unstable bare airframe
    // never drifts far from where it is measured.
    let (start, values) = trimmed();
    let h = VARIABLES.parameters.read(&values).solver_step;
    harness::bench_steps(
        c,
        "f16 RK4 step (airframe, servos, engine)",
        &start,
        |f16| f16.advance(0.0, h, black_box(&values)).unwrap(),
    );

    // The whole C path of fmi2DoStep: pointer checks, call order, step, outputs.
    let (trims, inputs) = (
        [
            TrimOutputs::trim_throttle,
            TrimOutputs::trim_elevator,
            TrimOutputs::trim_aileron,
            TrimOutputs::trim_rudder,
        ]
        .map(|field| VARIABLES.trim.vr(field)),
        [
            Inputs::throttle_cmd,
            Inputs::elevator_cmd,
            Inputs::aileron_cmd,
            Inputs::rudder_cmd,
        ]
        .map(|field| VARIABLES.inputs.vr(field)),
    );
    // initialized (trimmed), flying with the trim's inputs
    let trimmed_instance = |kind| unsafe {
        let instance = harness::instantiate::<F16>(kind);
        fmi2::enter_initialization_mode::<F16>(instance);
        fmi2::exit_initialization_mode::<F16>(instance);
        if kind == ffi::fmi2ModelExchange {
            let mut event_info = std::mem::zeroed::<ffi::fmi2EventInfo>();
            fmi2::new_discrete_states::<F16>(instance, &mut event_info);
            fmi2::enter_continuous_time_mode::<F16>(instance);
        }
        let mut u = [0.0; 4];
        fmi2::get_real::<F16>(instance, trims.as_ptr(), 4, u.as_mut_ptr());
        fmi2::set_real::<F16>(instance, inputs.as_ptr(), 4, u.as_ptr());
        instance
    };
    harness::bench_do_steps::<F16>(
        c,
        "fmi2DoStep of 0.005 s (one RK4 step and all outputs)",
        trimmed_instance(ffi::fmi2CoSimulation),
        0.005,
    );

    unsafe {
        // Model Exchange through the C path: the derivatives, and the whole Jacobian of the
        // derivatives and outputs by the 17 states and 7 inputs as an importer gets it, one
        // fmi2GetDirectionalDerivative per known.
        let me = trimmed_instance(ffi::fmi2ModelExchange);
        let mut dx = [0.0; 17];
        c.bench_function("fmi2GetDerivatives of the F-16 (17 states)", |b| {
            b.iter(|| {
                assert_eq!(
                    fmi2::get_derivatives::<F16>(me, dx.as_mut_ptr(), 17),
                    ffi::fmi2OK
                );
                black_box(&dx);
            })
        });
        let info = F16::info();
        let states = info.continuous_states();
        let vr = |name: &str| info.variable(name).unwrap().0 as u32;
        let knowns: Vec<u32> = (states.iter().map(|&(s, _)| s as u32))
            .chain(Aircraft::INPUTS.map(vr))
            .collect();
        let unknowns: Vec<u32> = (states.iter().map(|&(_, d)| d as u32))
            .chain(Aircraft::OUTPUTS.map(vr))
            .collect();
        let mut column = vec![0.0; unknowns.len()];
        c.bench_function(
            "F-16 Jacobian through fmi2GetDirectionalDerivative (46 x 24, one call per column)",
            |b| {
                b.iter(|| {
                    for known in &knowns {
                        assert_eq!(
                            fmi2::get_directional_derivative::<F16>(
                                me,
                                (unknowns.as_ptr(), unknowns.len()),
                                (known, 1),
                                &1.0,
                                column.as_mut_ptr(),
                            ),
                            ffi::fmi2OK
                        );
                        black_box(&column);
                    }
                })
            },
        );
        fmi2::free_instance::<F16>(me);
    }
}

criterion_group!(f16, benches);
criterion_main!(f16);
