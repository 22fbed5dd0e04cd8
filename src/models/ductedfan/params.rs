//! The ducted fan's parameter set, in SI.
//!
//! Source: `docs/data.md`, one coherent set for a 2.5 kg electric ducted fan
//! of the Yoshitani et al. layout, each value derived there (momentum theory, thin-airfoil
//! and drag estimates, a component mass model) with published small ducted fans as anchors.
//! The paper gives the model's structure but not its numbers ("not well adjusted to actual
//! values"), so every value is an FMU parameter. [`DuctedFanParams::DEFAULT`] is that set; the
//! FMU's start values are read from it, so the two cannot disagree.
//!
//! Not parameters, by design: the propeller torque coefficient `k_Q` (2.87e-7 N·m·s²) and the
//! fixed vanes' `k_fixed`: the fixed vanes cancel the propeller's reaction torque exactly at
//! every speed (both scale with ω²), so neither enters the equations. The derived checks of
//! params.json (ω_hover, v_ad, ṁ, powers) are results: see the tests.

/// Everything the plant's equations use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DuctedFanParams {
    // Environment
    /// ρ, air density, kg/m³ (sea level, constant: the vehicle flies low).
    pub air_density: f64,
    /// g, m/s².
    pub gravity: f64,

    // Mass and inertia (J_xz = 0: axisymmetric)
    /// m, kg.
    pub mass: f64,
    /// I_x, I_y, I_z about the c.g., kg·m² (the rotor's own inertia included in I_z).
    pub inertia_x: f64,
    pub inertia_y: f64,
    pub inertia_z: f64,

    // Rotor and duct
    /// k_T: thrust Th = k_T ω², N·s²/rad².
    pub thrust_coefficient: f64,
    /// S_d, duct (disk) area, m².
    pub duct_area: f64,
    /// σ, exit-to-fan area ratio: v_ad = k_v ω with k_v = √(k_T / (ρ σ S_d)).
    pub duct_exit_area_ratio: f64,
    /// I_th, rotor (propeller + motor bell) inertia about its axis, kg·m².
    pub rotor_inertia: f64,
    /// Largest rotor speed, rad/s.
    pub rotor_speed_max: f64,
    /// First-order motor: ω̇ = (ω_cmd − ω) / τ, s.
    pub motor_time_constant: f64,

    // Geometry, body axes from the c.g. (z down)
    /// z_m: inlet plane, where the momentum drag acts (negative: above the c.g.), m.
    pub inlet_z: f64,
    /// z_v: control-vane centre of pressure (below the duct exit), m.
    pub vane_z: f64,
    /// d_v: radial distance of each control vane's centre of pressure, m.
    pub vane_arm: f64,
    /// z_d: where the side body drag (F_dx, F_dy) acts, m.
    pub drag_z: f64,

    // Control vanes
    /// S_v, area of one control vane, m².
    pub vane_area: f64,
    /// c_Lvδ: F_Lvi = ½ ρ c_Lvδ δi v_ad² S_v, 1/rad.
    pub vane_lift_slope: f64,
    /// c_dvδ: F_dvi = ½ ρ (c_dv0 + c_dvδ |δi|) v_ad² S_v, 1/rad.
    pub vane_drag_slope: f64,
    /// c_dv0, zero-deflection profile drag of a vane (not in the paper's formula).
    pub vane_profile_drag: f64,
    /// Servo: deflection limit ± rad, rate limit ± rad/s, first-order time constant s.
    pub vane_limit: f64,
    pub vane_rate_limit: f64,
    pub vane_time_constant: f64,

    // Body drag F = −ρ c sign(U)|U|^1.3 S per axis
    /// S_x, S_y, S_z: projected areas on the yz, zx, xy planes, m².
    pub drag_area_x: f64,
    pub drag_area_y: f64,
    pub drag_area_z: f64,
    /// c_dx, c_dy, c_dz: dimensional, m^0.7·s^-0.7 (F in N for U in m/s).
    pub drag_coefficient_x: f64,
    pub drag_coefficient_y: f64,
    pub drag_coefficient_z: f64,

    pub ground: Ground,
}

/// The ground and the four landing legs: a spring-damper at each leg tip that pushes (never
/// pulls) while the tip is below the surface, with regularized Coulomb friction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    pub enabled: bool,
    /// Altitude of the ground surface (h positive up), m.
    pub height: f64,
    /// Normal stiffness per leg, N/m.
    pub stiffness: f64,
    /// Normal damping per leg and per metre of depth (Hunt-Crossley), N·s/m².
    pub damping: f64,
    /// Coulomb friction coefficient μ.
    pub friction: f64,
    /// Slip speed of the regularization: friction is μN·v/√(v² + v_s²), m/s.
    pub slip_velocity: f64,
    /// Legs at azimuth 45°, 135°, 225°, 315° (between the vanes), at this radius, m.
    pub leg_radius: f64,
    /// Leg tips this far below the c.g., m.
    pub leg_depth: f64,
}

impl DuctedFanParams {
    pub const DEFAULT: DuctedFanParams = DuctedFanParams {
        air_density: 1.225,
        gravity: 9.80665,
        // choice: GTSpy-class, about 2.5 kg (anchors: SHC09 2.1 kg, ductedfan4 1.4-1.6 kg)
        mass: 2.5,
        // component mass model (thin-shell duct + parts, parallel axis to the c.g.);
        // cross-check: ductedfan4 J_x 0.0115 at 1.5 kg scaled by m·D² gives about 0.029
        inertia_x: 0.0309,
        inertia_y: 0.0309,
        inertia_z: 0.0185,
        // C_T = 0.017 (T = C_T ρ π R² (ωR)²); anchors: ductedfan4 C_T 0.0142, SHC09 0.022
        thrust_coefficient: 2.3e-5,
        // π D²/4 with D = 0.28 m (11 in); hub blockage ignored
        duct_area: 0.06158,
        // straight duct (0.5 reproduces the open rotor's v = √(T / (2 ρ S)))
        duct_exit_area_ratio: 1.0,
        // rotor 9.3e-5 (SHC09 rotor scaled by R⁵) + motor bell 2e-5
        rotor_inertia: 1.2e-4,
        // thrust-to-weight 1.84
        rotor_speed_max: 1400.0,
        // first order; physical estimate (K_t, R_w, battery) 0.033 s
        motor_time_constant: 0.035,
        inlet_z: -0.0662,
        vane_z: 0.179,
        // hub radius + gap + half span
        vane_arm: 0.087,
        // centroid of the side projected area
        drag_z: 0.0242,
        // span 0.1 m, chord 0.07 m
        vane_area: 0.007,
        // Helmbold with A_eff = 2.86 (hub and duct wall as end plates), x0.85
        vane_lift_slope: 2.8,
        // mean secant slope over 5-20° of induced + half leading-edge-suction loss, |δ| form
        vane_drag_slope: 0.52,
        // params.json's optional estimate is 0.02; the paper's formula has none
        vane_profile_drag: 0.0,
        // 25°, 350°/s, 0.03 s (PX4 ductedfan4 SIH uses the same time constant)
        vane_limit: 0.4363,
        vane_rate_limit: 6.11,
        vane_time_constant: 0.03,
        // D_out·H_duct + vane/leg strip; π D_out²/4
        drag_area_x: 0.075,
        drag_area_y: 0.075,
        drag_area_z: 0.0707,
        // ½ C_D V² at V_ref 5 m/s with C_D 1.0 edgewise and 0.5 axial: c = ½ C_D V_ref^0.7
        drag_coefficient_x: 1.54,
        drag_coefficient_y: 1.54,
        drag_coefficient_z: 0.771,
        ground: Ground::DEFAULT,
    };

    /// k_v: duct velocity per rotor speed, momentum theory T = ρ σ S_d v_ad², m/rad.
    pub fn duct_velocity_gain(&self) -> f64 {
        (self.thrust_coefficient / (self.air_density * self.duct_exit_area_ratio * self.duct_area))
            .sqrt()
    }

    /// ½ ρ S_v: a vane's force per (coefficient · v_ad²), N/(m/s)².
    pub fn vane_force_factor(&self) -> f64 {
        0.5 * self.air_density * self.vane_area
    }
}

impl Ground {
    /// Not in params.json (which has no landing gear): our choice for the 2.5 kg vehicle.
    pub const DEFAULT: Ground = Ground {
        enabled: true,
        height: 0.0,
        // 6 mm static deflection at full weight on 4 legs; heave and pitch modes about 40 rad/s
        stiffness: 1000.0,
        // 30 N·s/m per leg at the static deflection: about 0.6 of critical in heave and pitch
        damping: 5000.0,
        // rubber feet on a hard surface
        friction: 0.5,
        slip_velocity: 0.05,
        // the legs' ring radius of the component model
        leg_radius: 0.16,
        // 36 mm below the control vanes' trailing edges (z_v + chord/2 = 0.214 m)
        leg_depth: 0.25,
    };

    /// The leg tips in body axes.
    pub fn legs(&self) -> [[f64; 3]; 4] {
        let a = self.leg_radius * std::f64::consts::FRAC_1_SQRT_2;
        let z = self.leg_depth;
        // exactly symmetric, so that a level vehicle at rest has no moment to rounding
        [[a, a, z], [-a, a, z], [-a, -a, z], [a, -a, z]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: DuctedFanParams = DuctedFanParams::DEFAULT;

    fn close(value: f64, expected: f64, relative: f64) -> bool {
        ((value - expected) / expected).abs() < relative
    }

    #[test]
    fn derived_values_match_the_checks_of_params_json() {
        let k_v = P.duct_velocity_gain();
        assert!(close(k_v, 0.01746, 1e-3), "k_v {k_v}");
        let omega_hover = (P.mass * P.gravity / P.thrust_coefficient).sqrt();
        assert!(close(omega_hover, 1032.0, 1e-3), "{omega_hover}");
        assert!(close(k_v * omega_hover, 18.0, 5e-3), "v_ad");
        let mdot = P.air_density * P.duct_area * k_v * omega_hover;
        assert!(close(mdot, 1.36, 5e-3), "mdot {mdot}");
        let t_over_w = P.thrust_coefficient * P.rotor_speed_max.powi(2) / (P.mass * P.gravity);
        assert!(close(t_over_w, 1.84, 5e-3), "T/W {t_over_w}");
        // kL = ½ ρ c_Lvδ S_v
        assert!(close(
            P.vane_force_factor() * P.vane_lift_slope,
            0.01201,
            1e-3
        ));
        assert!(close(P.rotor_inertia * omega_hover, 0.124, 5e-3), "h_rotor");
        assert!(close(P.vane_limit, 25f64.to_radians(), 1e-4));
        assert!(close(P.vane_rate_limit, 350f64.to_radians(), 1e-3));
    }

    #[test]
    fn drag_coefficients_match_half_cd_v2_at_the_reference_speed() {
        // c = ½ C_D V_ref^0.7 with V_ref = 5 m/s
        assert!(close(
            P.drag_coefficient_x,
            0.5 * 1.0 * 5f64.powf(0.7),
            5e-3
        ));
        assert!(close(
            P.drag_coefficient_z,
            0.5 * 0.5 * 5f64.powf(0.7),
            5e-3
        ));
    }

    #[test]
    fn the_legs_reach_below_the_vanes_and_are_symmetric() {
        let g = Ground::DEFAULT;
        assert!(g.leg_depth > P.vane_z + 0.035);
        let legs = g.legs();
        let sum = legs
            .iter()
            .fold([0.0; 2], |s, l| [s[0] + l[0], s[1] + l[1]]);
        assert_eq!(sum, [0.0, 0.0]);
        // the static deflection at full weight
        let deflection = P.mass * P.gravity / (4.0 * g.stiffness);
        assert!(deflection > 0.003 && deflection < 0.01, "{deflection}");
    }
}
