//! The paper's F-16 path flight (its Figs. 3-4) as a closed loop of the models themselves,
//! wired the way the co-simulation runner wires the FMUs (Gauss-Seidel: plant, guidance,
//! autopilot): fast enough to pin the flight's figures in every test run.

mod common;

use common::closed_loop::Block;
use flightfmu::models::f16::F16;
use flightfmu::models::fixedwing::{FixedWingAutopilot, FixedWingGuidance};

struct Flight {
    time: Vec<f64>,
    error: Vec<f64>,
    vt: Vec<f64>,
    psi: Vec<f64>,
    path_s: Vec<f64>,
    h: Vec<f64>,
}

fn fly(stop: f64, h: f64, wind_step: Option<(f64, f64)>) -> Flight {
    fly_path(None, &[("vt_0", 156.0)], stop, h, wind_step)
}

fn fly_path(path_file: Option<&str>, plant: &[(&str, f64)], stop: f64, h: f64, wind_step: Option<(f64, f64)>) -> Flight {
    let tuning = |name: &str| -> Vec<(String, f64)> {
        std::env::var(name).unwrap_or_default().split(',').filter(|s| !s.is_empty()).map(|kv| {
            let (k, v) = kv.split_once('=').unwrap();
            (k.to_string(), v.parse().unwrap())
        }).collect()
    };
    let (g, a) = (tuning("GUIDANCE"), tuning("AUTOPILOT"));
    let g: Vec<(&str, f64)> = g.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    let a: Vec<(&str, f64)> = a.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    let mut f16 = Block::<F16>::new(plant);
    let mut guidance = Block::<FixedWingGuidance>::new(&g);
    if let Some(file) = path_file {
        let vr = Block::<FixedWingGuidance>::vr("path_file") as u32;
        guidance.values.set_string(vr, &format!("{}/{file}", env!("CARGO_MANIFEST_DIR")));
    }
    let mut autopilot = Block::<FixedWingAutopilot>::new(&a);
    f16.initialize();
    guidance.take_from(&f16);
    guidance.initialize();
    autopilot.take_from(&f16);
    autopilot.take_from(&guidance);
    autopilot.initialize();
    let mut flight = Flight { time: vec![], error: vec![], vt: vec![], psi: vec![], path_s: vec![], h: vec![] };
    let steps = (stop / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        f16.take_from(&autopilot);
        if let Some((at, wind_n)) = wind_step {
            f16.set("wind_n", if t >= at { wind_n } else { 0.0 });
        }
        if let Err(e) = f16.step(t, h) {
            println!("{e}");
            break;
        }
        guidance.take_from(&f16);
        guidance.step(t, h).unwrap();
        autopilot.take_from(&f16);
        autopilot.take_from(&guidance);
        autopilot.step(t, h).unwrap();
        if std::env::var("TRACE").is_ok() && k % 25 == 0 {
            println!(
                "t {:5.2} err {:6.2} s {:6.0} vt {:6.1} h {:6.0} nzc {:5.2} nz {:5.2} bank_err {:7.1} phi {:7.1} th {:6.1} psi {:7.1} al {:5.1} el {:6.1} ail {:6.1} thr {:4.2} pw {:5.1}",
                t + h, guidance.get("path_error"), guidance.get("path_s"), f16.get("vt"), f16.get("h"), guidance.get("nz_cmd"), f16.get("nz"),
                guidance.get("bank_error").to_degrees(), f16.get("phi").to_degrees(), f16.get("theta").to_degrees(), f16.get("psi").to_degrees(),
                f16.get("alpha").to_degrees(), f16.get("elevator").to_degrees(), f16.get("aileron").to_degrees(), autopilot.get("throttle_cmd"), f16.get("power")
            );
        }
        flight.time.push(t + h);
        flight.error.push(guidance.get("path_error"));
        flight.vt.push(f16.get("vt"));
        flight.psi.push(f16.get("psi"));
        flight.path_s.push(guidance.get("path_s"));
        flight.h.push(f16.get("h"));
    }
    flight
}

/// The figures the paper's flight is judged by.
struct Figures {
    max_error: f64,
    rms_error: f64,
    /// Largest path error in the 10 s after the wind step, less the largest in the 5 s before.
    wind_step_move: f64,
    lowest_airspeed: f64,
    /// Time after the lowest airspeed until it is back within 2 m/s of 156 m/s for good.
    recovery_time: f64,
    /// ψ over the last 10 s: its range and its mean, deg.
    psi_settled: (f64, f64),
}

fn figures(f: &Flight, wind_at: f64) -> Figures {
    let window = |a: f64, b: f64| f.time.iter().zip(&f.error).filter(move |(t, _)| **t > a && **t <= b).map(|(_, e)| *e);
    let max_error = f.error.iter().cloned().fold(0.0, f64::max);
    let rms_error = (f.error.iter().map(|e| e * e).sum::<f64>() / f.error.len() as f64).sqrt();
    let wind_step_move = window(wind_at, wind_at + 10.0).fold(0.0, f64::max) - window(wind_at - 5.0, wind_at).fold(0.0, f64::max);
    let (i_low, lowest_airspeed) = f.vt.iter().cloned().enumerate().fold((0, f64::INFINITY), |a, (i, v)| if v < a.1 { (i, v) } else { a });
    let last_outside = (i_low..f.vt.len()).rev().find(|&i| (f.vt[i] - 156.0).abs() > 2.0).unwrap_or(i_low);
    let recovery_time = f.time[last_outside] - f.time[i_low];
    let last: Vec<f64> = f.time.iter().zip(&f.psi).filter(|(t, _)| **t > f.time.last().unwrap() - 10.0).map(|(_, p)| p.to_degrees()).collect();
    let range = last.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - last.iter().cloned().fold(f64::INFINITY, f64::min);
    let mean = last.iter().sum::<f64>() / last.len() as f64;
    Figures { max_error, rms_error, wind_step_move, lowest_airspeed, recovery_time, psi_settled: (range, mean) }
}

#[test]
fn the_paper_path_is_flown_closely_and_the_nose_turns_into_the_wind() {
    let flight = fly(60.0, 0.01, Some((20.0, -30.0)));
    let f = figures(&flight, 20.0);
    println!(
        "path error max {:.2} m, rms {:.2} m; wind step moves the path error by {:.2} m; lowest airspeed {:.1} m/s, back within 2 m/s of 156 after {:.1} s; psi over the last 10 s {:.2} deg (range {:.3})",
        f.max_error, f.rms_error, f.wind_step_move, f.lowest_airspeed, f.recovery_time, f.psi_settled.1, f.psi_settled.0
    );
    assert!(f.max_error < 15.0, "largest path error {} m", f.max_error);
    assert!(f.rms_error < 5.0, "rms path error {} m", f.rms_error);
    assert!(f.wind_step_move < 10.0, "the wind step moved the path error by {} m", f.wind_step_move);
    assert!((78.0..80.0).contains(&f.psi_settled.1) && f.psi_settled.0 < 0.5, "psi {:?}", f.psi_settled);
    assert!(f.lowest_airspeed > 90.0 && f.recovery_time < 30.0, "airspeed {} m/s, recovery {} s", f.lowest_airspeed, f.recovery_time);
}

#[test]
fn a_path_of_our_own_from_a_file_is_flown_with_no_change_of_code() {
    let flight = fly_path(Some("paths/tour.path"), &[("vt_0", 156.0), ("h_0", 1000.0)], 100.0, 0.01, None);
    let f = figures(&flight, 50.0);
    println!("tour: path error max {:.2} m, rms {:.2} m; altitude {:.0}..{:.0} m; distance flown {:.0} m",
        f.max_error, f.rms_error, flight.h.iter().cloned().fold(f64::INFINITY, f64::min), flight.h.iter().cloned().fold(0.0, f64::max), flight.path_s.last().unwrap());
    assert!(f.max_error < 15.0 && f.rms_error < 5.0, "max {} rms {}", f.max_error, f.rms_error);
    assert!(*flight.path_s.last().unwrap() > 12_000.0, "the tour was not flown to its end");
}

/// Load-factor step responses of the autopilot on the F-16, for tuning: `cargo test --release
/// --test fixedwing_paper_path tune_pitch -- --ignored --nocapture`.
#[test]
#[ignore]
fn tune_pitch() {
    for kp in [0.1, 0.15, 0.2] {
        for ki in [0.1, 0.2, 0.3] {
            for kq in [0.3, 0.4, 0.5] {
                let mut f16 = Block::<F16>::new(&[("vt_0", 156.0)]);
                let mut autopilot = Block::<FixedWingAutopilot>::new(&[("nz_kp", kp), ("nz_ki", ki), ("pitch_damping", kq)]);
                f16.initialize();
                autopilot.take_from(&f16);
                autopilot.set("vt_cmd", 156.0);
                autopilot.set("nz_cmd", 1.0);
                autopilot.initialize();
                let (mut peak, mut t90, mut low) = (0.0f64, f64::NAN, f64::INFINITY);
                let mut ok = true;
                for k in 0..300 {
                    let t = k as f64 * 0.01;
                    f16.take_from(&autopilot);
                    if f16.step(t, 0.01).is_err() {
                        ok = false;
                        break;
                    }
                    autopilot.take_from(&f16);
                    autopilot.set("vt_cmd", 156.0);
                    autopilot.set("nz_cmd", if t >= 0.5 { 4.0 } else { 1.0 });
                    autopilot.step(t, 0.01).unwrap();
                    let nz = f16.get("nz");
                    if t > 0.5 {
                        peak = peak.max(nz);
                        if t90.is_nan() && nz > 1.0 + 0.9 * 3.0 {
                            t90 = t - 0.5;
                        }
                        if t > 1.5 {
                            low = low.min(nz);
                        }
                    }
                }
                println!("kp {kp:5.2} ki {ki:4.2} kq {kq:4.2}: t90 {t90:5.2} s peak {peak:5.2} low after 1 s {low:5.2} end {:5.2} ok {ok}", f16.get("nz"));
            }
        }
    }
}
