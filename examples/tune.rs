//! Tuning the controllers: gain sweeps and traced flights of the closed loops the tests fly
//! (`tests/common/closed_loop.rs`), with gains and conditions from the command line.
//!
//! ```sh
//! cargo run --release --example tune -- pitch                 # FixedWingAutopilot nz steps on the F-16
//! cargo run --release --example tune -- attitude [GAINS]      # VtolAttitude on the paper's scenario
//! cargo run --release --example tune -- paper-path [--guidance GAINS] [--autopilot GAINS] [--trace N]
//! cargo run --release --example tune -- vtol paper|square [--guidance GAINS] [--attitude GAINS]
//!     [--step S] [--wind N,E] [--trace N] [--from T]
//! ```
//! GAINS is `name=value,name=value,...` (parameters of the FMU). `--trace N` prints every N-th
//! communication step.

#[path = "../tests/common/closed_loop.rs"]
mod closed_loop;

use closed_loop::{
    as_refs, gains, step_response, Block, FixedWingLoop, Sample, VtolLoop, PAPER_ATTITUDE,
};
use flightfmu::models::f16::F16;
use flightfmu::models::fixedwing::FixedWingAutopilot;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let option = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let number = |name: &str, default: f64| {
        option(name).map_or(default, |v| {
            v.parse()
                .unwrap_or_else(|_| panic!("{name} {v}: not a number"))
        })
    };
    let trace = option("--trace").map(|v| v.parse::<usize>().expect("--trace N"));
    match args.first().map(String::as_str) {
        Some("pitch") => sweep_pitch(),
        Some("attitude") => sweep_attitude(args.get(1).map_or("", String::as_str)),
        Some("paper-path") => paper_path(
            &gains(&option("--guidance").unwrap_or_default()),
            &gains(&option("--autopilot").unwrap_or_default()),
            trace.unwrap_or(25),
        ),
        Some("vtol") => {
            let mission = match args.get(1).map(String::as_str) {
                Some("square") => include_str!("../paths/square.mission"),
                _ => PAPER_ATTITUDE,
            };
            let wind = option("--wind").map_or((0.0, 0.0), |w| {
                let (n, e) = w.split_once(',').expect("--wind N,E");
                (n.parse().unwrap(), e.parse().unwrap())
            });
            // the paper's scenario hovers at 0 m: the ground far below
            let plant: &[(&str, f64)] = if mission == PAPER_ATTITUDE {
                &[("ground_height", -10.0)]
            } else {
                &[]
            };
            let mut closed = VtolLoop::new(
                plant,
                mission,
                wind,
                &as_refs(&gains(&option("--guidance").unwrap_or_default())),
                &as_refs(&gains(&option("--attitude").unwrap_or_default())),
                number("--step", 0.01),
            );
            let seconds = if mission == PAPER_ATTITUDE {
                15.0
            } else {
                100.0
            };
            vtol(
                &mut closed,
                seconds,
                trace.unwrap_or(25),
                number("--from", 0.0),
            );
        }
        _ => {
            eprintln!("usage: tune pitch | attitude [GAINS] | paper-path [options] | vtol paper|square [options] (see examples/tune.rs)");
            std::process::exit(2);
        }
    }
}

/// Load-factor steps (1 g to 4 g at 0.5 s) of the autopilot on the F-16 at 156 m/s.
fn sweep_pitch() {
    for kp in [0.1, 0.15, 0.2] {
        for ki in [0.1, 0.2, 0.3] {
            for kq in [0.3, 0.4, 0.5] {
                let mut f16 = Block::<F16>::new(&[("vt_0", 156.0)]);
                let mut autopilot = Block::<FixedWingAutopilot>::new(&[
                    ("nz_kp", kp),
                    ("nz_ki", ki),
                    ("pitch_damping", kq),
                ]);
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

/// VtolAttitude's angle, rate and integral gains on the paper's scenario; `extra` gains are
/// added to every run.
fn sweep_attitude(extra: &str) {
    let deg = 5f64.to_radians();
    for angle in [4.0, 5.0, 6.0, 8.0] {
        for rate in [0.2, 0.3, 0.4, 0.5] {
            for ki in [0.0, 0.5, 1.0, 2.0] {
                let mut attitude = gains(&format!("pitch_gain={angle},roll_gain={angle},pitch_rate_gain={rate},roll_rate_gain={rate},pitch_integral_gain={ki},roll_integral_gain={ki}"));
                attitude.extend(gains(extra));
                let mut closed = VtolLoop::new(
                    &[("ground_height", -10.0)],
                    PAPER_ATTITUDE,
                    (0.0, 0.0),
                    &[],
                    &as_refs(&attitude),
                    0.01,
                );
                let f = closed.fly(15.0);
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

/// The paper's F-16 flight (60 s, the wind step at 20 s) with the given gains, traced.
fn paper_path(guidance: &[(String, f64)], autopilot: &[(String, f64)], every: usize) {
    let h = 0.01;
    let mut closed = FixedWingLoop::new(
        None,
        &[("vt_0", 156.0)],
        &as_refs(guidance),
        &as_refs(autopilot),
        Some((20.0, -30.0)),
    );
    for k in 0..6000 {
        let t = k as f64 * h;
        if let Err(e) = closed.step(t, h) {
            println!("{e}");
            break;
        }
        let (f16, g, a) = (&closed.f16, &closed.guidance, &closed.autopilot);
        if k % every.max(1) == 0 {
            println!(
                "t {:5.2} err {:6.2} s {:6.0} vt {:6.1} h {:6.0} nzc {:5.2} nz {:5.2} bank_err {:7.1} phi {:7.1} th {:6.1} psi {:7.1} al {:5.1} el {:6.1} ail {:6.1} thr {:4.2} pw {:5.1}",
                t + h, g.get("path_error"), g.get("path_s"), f16.get("vt"), f16.get("h"), g.get("nz_cmd"), f16.get("nz"),
                g.get("bank_error").to_degrees(), f16.get("phi").to_degrees(), f16.get("theta").to_degrees(), f16.get("psi").to_degrees(),
                f16.get("alpha").to_degrees(), f16.get("elevator").to_degrees(), f16.get("aileron").to_degrees(), a.get("throttle_cmd"), f16.get("power")
            );
        }
    }
}

/// A VTOL flight, traced every `every` steps from `from` s.
fn vtol(closed: &mut VtolLoop, seconds: f64, every: usize, from: f64) {
    let h = closed.step_size;
    for k in 0..(seconds / h).round() as usize {
        let s: Sample = match closed.step(k as f64 * h) {
            Ok(s) => s,
            Err(e) => {
                println!("{e}");
                break;
            }
        };
        if s.t >= from && (k + 1) % every.max(1) == 0 {
            let (p, g, a) = (&closed.plant, &closed.guidance, &closed.attitude);
            println!(
                "t {:6.2} ph {:2} l {:1} n {:6.2} e {:6.2} h {:6.2} dist {:5.2} vn {:5.2}/{:5.2} ve {:5.2}/{:5.2} th {:6.2}/{:6.2} phi {:6.2}/{:6.2} psi {:6.2} de {:6.2} da {:6.2} dr {:6.2} w {:6.1} gf {:5.1}",
                s.t, s.phase, s.landed as u8, s.pos_n, s.pos_e, s.h, s.distance,
                p.get("vel_n"), g.get("vel_n_cmd"), p.get("vel_e"), g.get("vel_e_cmd"),
                s.theta.to_degrees(), g.get("theta_cmd").to_degrees(), s.phi.to_degrees(), g.get("phi_cmd").to_degrees(),
                s.psi.to_degrees(), a.get("elevator_cmd").to_degrees(), a.get("aileron_cmd").to_degrees(), a.get("rudder_cmd").to_degrees(),
                s.rotor_speed, s.ground_force
            );
        }
    }
}
