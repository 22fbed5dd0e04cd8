//! The systems `cargo xtask dist` writes, each described once as data.

use super::system::System;

/// What Wind's turbulence needs of the plant: its airspeed, altitude and heading. Every system
/// has it wired and the turbulence off (`Wind.turbulence_w20` = 0), so that a campaign or a
/// `--set` turns it on. Plant → Wind → plant is a loop that Wind breaks: none of its outputs
/// depends directly on an input, so Wind, first in each SSD, still steps first.
trait TurbulenceInputs {
    fn turbulence_inputs(self, plant: &str) -> Self;
}

impl TurbulenceInputs for System {
    fn turbulence_inputs(self, plant: &str) -> Self {
        [("vt", "airspeed"), ("h", "altitude"), ("psi", "heading")]
            .iter()
            .fold(self, |s, (from, to)| {
                s.connect(&format!("{plant}.{from}"), &format!("Wind.{to}"))
            })
    }
}

/// Every system `cargo xtask dist` writes.
pub fn systems() -> Vec<System> {
    vec![
        f16_open_loop(),
        f16_paper_path(),
        ducted_fan_paper_attitude(),
        ducted_fan_mission(),
    ]
}

/// The ducted fan's closed loop: plant → sensors → VTOL guidance → attitude controller →
/// plant (the paper's Fig. 8).
fn ducted_fan_loop(name: &str, description: &str) -> System {
    System::new(name, description)
        .component("Wind", "Wind")
        .component("DuctedFan", "DuctedFan")
        .component("Sensors", "Sensors")
        .component("Guidance", "VtolGuidance")
        .component("Attitude", "VtolAttitude")
        .connect_same_names("Wind", "DuctedFan", &["wind_n", "wind_e", "wind_d"])
        .turbulence_inputs("DuctedFan")
        .sensors("DuctedFan", "Sensors")
        .connect_same_names(
            "Sensors",
            "Guidance",
            &["pos_n", "pos_e", "h", "vel_n", "vel_e", "vel_d", "psi"],
        )
        .connect_same_names(
            "Sensors",
            "Attitude",
            &[
                "phi", "theta", "psi", "p", "q", "r", "h", "vel_d", "vt", "alpha", "beta",
            ],
        )
        .connect_same_names(
            "Guidance",
            "Attitude",
            &[
                "phi_cmd",
                "theta_cmd",
                "psi_cmd",
                "h_cmd",
                "climb_rate_cmd",
                "landed",
            ],
        )
        .connect_same_names(
            "DuctedFan",
            "Attitude",
            &["trim_rotor_speed", "rotor_speed"],
        )
        .connect_same_names(
            "Attitude",
            "DuctedFan",
            &[
                "vane1_cmd",
                "vane2_cmd",
                "vane3_cmd",
                "vane4_cmd",
                "rotor_speed_cmd",
            ],
        )
}

/// The paper's VTOL attitude scenario (its Figs. 9-10): hovering at 0 m, pitch 5° from 0 to
/// 5 s, roll 5° from 5 to 9 s, heading north; the ground well below (it is not in the test).
fn ducted_fan_paper_attitude() -> System {
    ducted_fan_loop(
        "DuctedFanPaperAttitude",
        "The paper's ducted-fan attitude scenario: hover at 0 m, pitch command 5 deg from 0 to 5 s, roll command 5 deg from 5 to 9 s, altitude 0 m, heading north, 15 s",
    )
    .experiment(0.0, 15.0, 0.01)
    .set("DuctedFan.trim_mode", 1)
    .set("DuctedFan.h_0", 0.0)
    .set("DuctedFan.ground_height", -10.0)
    .resource("Guidance", MISSION_FILE, flightfmu::models::vtol::mission::PAPER_SCENARIO)
}

/// A waypoint mission: take off from the ground to 10 m, a 20 m square at 3 m/s hovering 5 s
/// at each corner, back home and land, in a 3 m/s wind from the north, with sensor noise.
fn ducted_fan_mission() -> System {
    ducted_fan_loop(
        "DuctedFanMission",
        "A ducted-fan mission: take off to 10 m, four waypoints at 3 m/s with 5 s hovers, return and land; 3 m/s wind from the north; sensor noise",
    )
    .experiment(0.0, 100.0, 0.01)
    .resource("Guidance", MISSION_FILE, VTOL_MISSION)
    .set("Wind.mean_speed", 3.0)
    .set("Wind.mean_from", 0.0)
    // splayed legs (docs/control.md, the landing): upright up to 35 deg, and sliding rather than tripping
    .set("DuctedFan.leg_radius", 0.25)
    .set("Sensors.seed", 8)
    .sensor_dynamics("Sensors", VTOL_SENSORS)
}

/// The file VtolGuidance reads its mission from, in its FMU's resources (in every SSP tool: a
/// String parameter is not set by all of them).
const MISSION_FILE: &str = flightfmu::models::vtol::mission::SCENARIO_FILE;

/// The mission of `DuctedFanMission`.
const VTOL_MISSION: &str = include_str!("../../../paths/square.mission");

/// Sensor dynamics of the ducted fan's loop (channel, lag s, noise standard deviation): ours,
/// of the order of a small UAV's IMU (10 ms) with a filtered RTK-GPS/INS solution (50 ms).
const VTOL_SENSORS: &[(&str, f64, f64)] = &[
    ("phi", 0.01, 0.002),
    ("theta", 0.01, 0.002),
    ("psi", 0.01, 0.002),
    ("p", 0.01, 0.005),
    ("q", 0.01, 0.005),
    ("r", 0.01, 0.005),
    ("pos_n", 0.05, 0.02),
    ("pos_e", 0.05, 0.02),
    ("h", 0.05, 0.02),
    ("vel_n", 0.05, 0.02),
    ("vel_e", 0.05, 0.02),
    ("vel_d", 0.05, 0.02),
];

/// Sensor dynamics of the F-16's loop: (channel, first-order lag s, white-noise standard
/// deviation). The paper names sensor dynamics but gives no numbers; these are ours: a 20 ms
/// lag on the attitude and rate gyros and the air data, and noise of the order of a small
/// UAV-grade INS/GPS.
const F16_SENSORS: &[(&str, f64, f64)] = &[
    ("vt", 0.02, 0.2),
    ("alpha", 0.02, 0.002),
    ("beta", 0.02, 0.002),
    ("phi", 0.02, 0.002),
    ("theta", 0.02, 0.002),
    ("psi", 0.02, 0.002),
    ("p", 0.02, 0.002),
    ("q", 0.02, 0.002),
    ("r", 0.02, 0.002),
    ("nz", 0.02, 0.01),
    ("pos_n", 0.0, 0.5),
    ("pos_e", 0.0, 0.5),
    ("h", 0.0, 0.5),
    ("vel_n", 0.0, 0.1),
    ("vel_e", 0.0, 0.1),
    ("vel_d", 0.0, 0.1),
];

/// What a fixed-wing guidance reads from the sensors.
const GUIDANCE_INPUTS: &[&str] = &[
    "pos_n", "pos_e", "h", "vel_n", "vel_e", "vel_d", "vt", "alpha", "beta", "phi", "theta", "psi",
];

/// The paper's F-16 flight (its Figs. 3-4; docs/control.md): the five-segment path at 156 m/s from
/// sea level heading north, trimmed on the first segment, a 30 m/s wind from the north from
/// 20 s on; wind → plant → sensors → guidance → autopilot → plant.
fn f16_paper_path() -> System {
    System::new(
        "F16PaperPath",
        "The paper's F-16 path-following flight: 122 m level, a quarter upward circle of 518 m, 244 m vertical, a quarter circle ending level heading east, level east; 156 m/s; a 30 m/s wind from the north steps in at 20 s",
    )
    .experiment(0.0, 60.0, 0.01)
    .component("Wind", "Wind")
    .component("F16", "F16")
    .component("Sensors", "Sensors")
    .component("Guidance", "FixedWingGuidance")
    .component("Autopilot", "FixedWingAutopilot")
    .connect_same_names("Wind", "F16", &["wind_n", "wind_e", "wind_d"])
    .turbulence_inputs("F16")
    .sensors("F16", "Sensors")
    .connect_same_names("Sensors", "Guidance", GUIDANCE_INPUTS)
    .connect_same_names("Guidance", "Autopilot", &["nz_cmd", "bank_error", "vt_cmd"])
    .connect_same_names("Sensors", "Autopilot", &["nz", "vt", "beta", "p", "q", "r"])
    .connect_same_names("F16", "Autopilot", &["trim_throttle", "trim_elevator", "qbar"])
    .connect_same_names("Autopilot", "F16", &["throttle_cmd", "elevator_cmd", "aileron_cmd", "rudder_cmd"])
    .set("Sensors.seed", 2024)
    .sensor_dynamics("Sensors", F16_SENSORS)
    .set("F16.vt_0", 156.0)
    .set("F16.h_0", 0.0)
    .set("F16.psi_0", 0.0)
    .set("F16.trim_mode", 1)
    .set("Wind.step_time", 20.0)
    .set("Wind.step_speed", 30.0)
    .set("Wind.step_from", 0.0)
}

/// The F-16 flying its trim open loop (its trim outputs wired to its own command inputs)
/// through the paper's wind step (30 m/s from the north at 20 s), measured by the sensors:
/// the test bed of the SSP and the runner before any controller exists. At xcg 0.30 the bare
/// airframe is stable, so the wind step excites a phugoid that stays flyable.
pub(super) fn f16_open_loop() -> System {
    System::new(
        "F16OpenLoop",
        "The F-16 at its trim, open loop, through a 30 m/s wind step from the north at 20 s; its state measured by the sensors",
    )
    .experiment(0.0, 60.0, 0.01)
    .component("Wind", "Wind")
    .component("F16", "F16")
    .component("Sensors", "Sensors")
    .connect_same_names("Wind", "F16", &["wind_n", "wind_e", "wind_d"])
    .turbulence_inputs("F16")
    .connect("F16.trim_throttle", "F16.throttle_cmd")
    .connect("F16.trim_elevator", "F16.elevator_cmd")
    .connect("F16.trim_aileron", "F16.aileron_cmd")
    .connect("F16.trim_rudder", "F16.rudder_cmd")
    .sensors("F16", "Sensors")
    .set("F16.xcg", 0.30)
    .set("F16.h_0", 1000.0)
    .set("Wind.step_time", 20.0)
    .set("Wind.step_speed", 30.0)
    .set("Wind.step_from", 0.0)
    .set("Sensors.seed", 1)
    .set("Sensors.psi_lag", 0.05)
    .set("Sensors.vt_noise", 0.2)
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::ssp::check::check;

    #[test]
    fn every_system_checks() {
        for s in systems() {
            if let Err(e) = check(&s) {
                panic!("{e}");
            }
        }
    }
}
