//! The ducted fan's parameter set, in SI, declared once: each field is an FMU parameter (its
//! doc comment the description, its start value the default; the comments above it say where
//! the value comes from).
//!
//! Source: `docs/data.md`, one coherent set for a 2.5 kg electric ducted fan of the Yoshitani
//! et al. layout, each value derived there (momentum theory, thin-airfoil and drag estimates, a
//! component mass model) with published small ducted fans as anchors. The paper gives the
//! model's structure but not its numbers ("not well adjusted to actual values"), so every value
//! is an FMU parameter. [`DuctedFanParams::default`] and [`Ground::default`] are that set.
//!
//! Not parameters, by design: the propeller torque coefficient `k_Q` (2.87e-7 N·m·s²) and the
//! fixed vanes' `k_fixed`: the fixed vanes cancel the propeller's reaction torque exactly at
//! every speed (both scale with ω²), so neither enters the equations. The derived checks of the
//! set (ω_hover, v_ad, ṁ, powers) are results: see the tests.

use std::f64::consts::FRAC_PI_2;

use crate::fmi::declare::Group;
use crate::fmi::Values;
use crate::variables;

const INF: f64 = f64::INFINITY;

variables! {
    /// Everything the plant's equations use but the ground.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct DuctedFanParams {
        // Environment, mass
        /// rho: air density (constant)
        air_density: f64 = parameter("kg/m3", 1.225).range(1e-6, INF),
        /// g: gravity
        gravity: f64 = parameter("m/s2", 9.80665).range(0.0, INF),
        // choice: GTSpy-class, about 2.5 kg (anchors: SHC09 2.1 kg, ductedfan4 1.4-1.6 kg)
        /// m: mass
        mass: f64 = parameter("kg", 2.5).range(1e-3, INF),
        // component mass model (thin-shell duct + parts, parallel axis to the c.g.);
        // cross-check: ductedfan4 J_x 0.0115 at 1.5 kg scaled by m·D² gives about 0.029
        /// I_x: roll moment of inertia about the c.g.
        inertia_x: f64 = parameter("kg.m2", 0.0309).range(1e-9, INF),
        /// I_y: pitch moment of inertia about the c.g.
        inertia_y: f64 = parameter("kg.m2", 0.0309).range(1e-9, INF),
        /// I_z: yaw moment of inertia about the c.g., the rotor's included
        inertia_z: f64 = parameter("kg.m2", 0.0185).range(1e-9, INF),
        // Rotor and duct
        // C_T = 0.017 (T = C_T ρ π R² (ωR)²); anchors: ductedfan4 C_T 0.0142, SHC09 0.022
        /// k_T: thrust Th = k_T omega_th^2
        thrust_coefficient: f64 = parameter("N.s2/rad2", 2.3e-5).range(1e-12, INF),
        // π D²/4 with D = 0.28 m (11 in); hub blockage ignored
        /// S_d: duct (fan disk) area
        duct_area: f64 = parameter("m2", 0.06158).range(1e-6, INF),
        // straight duct (0.5 reproduces the open rotor's v = √(T / (2 ρ S)))
        /// sigma: exit-to-fan area ratio; duct velocity v_ad = k_v omega_th with k_v =
        /// sqrt(k_T/(rho sigma S_d))
        duct_exit_area_ratio: f64 = parameter("1", 1.0).range(1e-3, INF),
        // rotor 9.3e-5 (SHC09 rotor scaled by R⁵) + motor bell 2e-5
        /// I_th: rotor (propeller and motor bell) inertia about its axis
        rotor_inertia: f64 = parameter("kg.m2", 1.2e-4).range(0.0, INF),
        // thrust-to-weight 1.84
        /// Largest rotor speed; rotor_speed_cmd is saturated to 0..rotor_speed_max
        rotor_speed_max: f64 = parameter("rad/s", 1400.0).range(0.0, INF),
        // first order; physical estimate (K_t, R_w, battery) 0.033 s
        /// Time constant of the first-order rotor speed response
        motor_time_constant: f64 = parameter("s", 0.035).range(1e-4, INF),
        // Geometry, body axes from the c.g., z down
        /// z_m: z of the duct inlet, where the momentum drag acts (negative: above the c.g.)
        inlet_z: f64 = parameter("m", -0.0662),
        /// z_v: z of the control vanes' centre of pressure (positive: below the c.g.)
        vane_z: f64 = parameter("m", 0.179),
        // hub radius + gap + half span
        /// d_v: distance of each control vane's centre of pressure from the duct axis
        vane_arm: f64 = parameter("m", 0.087).range(0.0, INF),
        // centroid of the side projected area
        /// z_d: z where the side body drag F_dx, F_dy acts
        drag_z: f64 = parameter("m", 0.0242),
        // Control vanes
        // span 0.1 m, chord 0.07 m
        /// S_v: area of one control vane
        vane_area: f64 = parameter("m2", 0.007).range(0.0, INF),
        // Helmbold with A_eff = 2.86 (hub and duct wall as end plates), x0.85
        /// c_Lvdelta: vane lift F_Lvi = 0.5 rho c_Lvdelta delta_i v_ad^2 S_v
        vane_lift_slope: f64 = parameter("1/rad", 2.8).range(0.0, INF),
        // mean secant slope over 5-20° of induced + half leading-edge-suction loss, |δ| form
        /// c_dvdelta: vane drag F_dvi = 0.5 rho (c_dv0 + c_dvdelta |delta_i|) v_ad^2 S_v
        vane_drag_slope: f64 = parameter("1/rad", 0.52).range(0.0, INF),
        // a profile drag of 0.02 would be plausible; the paper's formula has none
        /// c_dv0: zero-deflection drag coefficient of a vane (not in the paper's formula; about
        /// 0.02 would be plausible)
        vane_profile_drag: f64 = parameter("1", 0.0).range(0.0, INF),
        // 25°, 350°/s, 0.03 s (PX4 ductedfan4 SIH uses the same time constant)
        /// Control-vane deflection limit, +-; commands beyond it are saturated
        vane_limit: f64 = parameter("rad", 0.4363).range(0.0, FRAC_PI_2),
        /// Control-vane rate limit, +-
        vane_rate_limit: f64 = parameter("rad/s", 6.11).range(1e-6, INF),
        /// Time constant of the first-order vane servos
        vane_time_constant: f64 = parameter("s", 0.03).range(1e-4, INF),
        // Body drag
        // D_out·H_duct + vane/leg strip; π D_out²/4
        /// S_x: body area projected on the yz plane
        drag_area_x: f64 = parameter("m2", 0.075).range(0.0, INF),
        /// S_y: body area projected on the zx plane
        drag_area_y: f64 = parameter("m2", 0.075).range(0.0, INF),
        /// S_z: body area projected on the xy plane
        drag_area_z: f64 = parameter("m2", 0.0707).range(0.0, INF),
        // ½ C_D V² at V_ref 5 m/s with C_D 1.0 edgewise and 0.5 axial: c = ½ C_D V_ref^0.7
        /// c_dx: body drag F_dx = -rho c_dx sign(U) |U|^1.3 S_x, U air-relative [m^0.7 s^-0.7]
        drag_coefficient_x: f64 = parameter("", 1.54).range(0.0, INF),
        /// c_dy: body drag F_dy = -rho c_dy sign(V) |V|^1.3 S_y [m^0.7 s^-0.7]
        drag_coefficient_y: f64 = parameter("", 1.54).range(0.0, INF),
        /// c_dz: body drag F_dz = -rho c_dz sign(W) |W|^1.3 S_z [m^0.7 s^-0.7]
        drag_coefficient_z: f64 = parameter("", 0.771).range(0.0, INF),
    }

    /// The ground, the four landing legs and the duct's edges: a spring-damper at each leg tip
    /// (and at points around the duct, for a vehicle that tips over) that pushes (never pulls)
    /// while the point is below the surface, with regularized Coulomb friction. Not in the
    /// paper (which has no landing gear): our choice for the 2.5 kg vehicle.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Ground {
        /// true: ground contact at the four leg tips; false: no ground
        ground: bool = boolean_parameter(true),
        /// Altitude of the ground surface (positive up)
        ground_height: f64 = parameter("m", 0.0),
        // 6 mm static deflection at full weight on 4 legs; heave and pitch modes about 40 rad/s
        /// Normal stiffness of each leg
        ground_stiffness: f64 = parameter("N/m", 1000.0).range(0.0, INF),
        // 30 N·s/m per leg at the static deflection: about 0.6 of critical in heave and pitch
        /// Normal damping of each leg per metre of its depth d: normal force d (ground_stiffness +
        /// ground_damping d_dot), never pulling
        ground_damping: f64 = parameter("N.s/m2", 5000.0).range(0.0, INF),
        // rubber feet on a hard surface
        /// Coulomb friction coefficient of the leg tips (regularized: mu N v/sqrt(v^2 + v_s^2))
        ground_friction: f64 = parameter("1", 0.5).range(0.0, INF),
        /// v_s: slip speed of the friction regularization (below it friction is viscous)
        ground_slip_velocity: f64 = parameter("m/s", 0.05).range(1e-6, INF),
        // the legs' ring radius of the component model
        /// Radius of the four leg tips from the duct axis (at 45, 135, 225, 315 deg azimuth)
        leg_radius: f64 = parameter("m", 0.16).range(0.0, INF),
        // 36 mm below the control vanes' trailing edges (z_v + chord/2 = 0.214 m)
        /// Distance of the leg tips below the c.g.
        leg_depth: f64 = parameter("m", 0.25).range(0.0, INF),
        // the duct shell of the component model: 0.145 m radius, 0.22 m tall, its lip
        // 0.106 m above the c.g.
        /// Outer radius of the duct, where a vehicle that tips over touches the ground: 12
        /// contact points on each of the duct's two edges, with the legs' stiffness, damping
        /// and friction
        duct_radius: f64 = parameter("m", 0.145).range(0.0, INF),
        /// Height of the duct's lip (its top edge) above the c.g.
        duct_top: f64 = parameter("m", 0.106),
        /// Depth of the duct's bottom edge (its exit) below the c.g.
        duct_bottom: f64 = parameter("m", 0.114),
    }
}

impl Default for DuctedFanParams {
    /// The default set: the start values of the parameters.
    fn default() -> Self {
        Self::read(&Values::start(Self::VARIABLES), 0)
    }
}

impl Default for Ground {
    fn default() -> Self {
        Self::read(&Values::start(Self::VARIABLES), 0)
    }
}

impl DuctedFanParams {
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

    fn close(value: f64, expected: f64, relative: f64) -> bool {
        ((value - expected) / expected).abs() < relative
    }

    #[test]
    fn derived_values_match_the_checks_of_the_parameter_set() {
        let p = DuctedFanParams::default();
        let k_v = p.duct_velocity_gain();
        assert!(close(k_v, 0.01746, 1e-3), "k_v {k_v}");
        let omega_hover = (p.mass * p.gravity / p.thrust_coefficient).sqrt();
        assert!(close(omega_hover, 1032.0, 1e-3), "{omega_hover}");
        assert!(close(k_v * omega_hover, 18.0, 5e-3), "v_ad");
        let mdot = p.air_density * p.duct_area * k_v * omega_hover;
        assert!(close(mdot, 1.36, 5e-3), "mdot {mdot}");
        let t_over_w = p.thrust_coefficient * p.rotor_speed_max.powi(2) / (p.mass * p.gravity);
        assert!(close(t_over_w, 1.84, 5e-3), "T/W {t_over_w}");
        // kL = ½ ρ c_Lvδ S_v
        assert!(close(
            p.vane_force_factor() * p.vane_lift_slope,
            0.01201,
            1e-3
        ));
        assert!(close(p.rotor_inertia * omega_hover, 0.124, 5e-3), "h_rotor");
        assert!(close(p.vane_limit, 25f64.to_radians(), 1e-4));
        assert!(close(p.vane_rate_limit, 350f64.to_radians(), 1e-3));
    }

    #[test]
    fn drag_coefficients_match_half_cd_v2_at_the_reference_speed() {
        let p = DuctedFanParams::default();
        // c = ½ C_D V_ref^0.7 with V_ref = 5 m/s
        assert!(close(
            p.drag_coefficient_x,
            0.5 * 1.0 * 5f64.powf(0.7),
            5e-3
        ));
        assert!(close(
            p.drag_coefficient_z,
            0.5 * 0.5 * 5f64.powf(0.7),
            5e-3
        ));
    }

    #[test]
    fn the_legs_reach_below_the_vanes_and_are_symmetric() {
        let (p, g) = (DuctedFanParams::default(), Ground::default());
        assert!(g.leg_depth > p.vane_z + 0.035);
        let legs = g.legs();
        let sum = legs
            .iter()
            .fold([0.0; 2], |s, l| [s[0] + l[0], s[1] + l[1]]);
        assert_eq!(sum, [0.0, 0.0]);
        // the static deflection at full weight
        let deflection = p.mass * p.gravity / (4.0 * g.ground_stiffness);
        assert!(deflection > 0.003 && deflection < 0.01, "{deflection}");
    }
}
