//! Hover trim, for initialization: level at the requested position and heading, at rest over
//! the ground, the rotor at the speed whose thrust balances the weight, the vanes' drag and
//! the body drag of a vertical wind. Every vertical load but the body drag scales with ω²
//! (v_ad = k_v ω), so the speed is closed-form, exact to rounding:
//!
//! `ω² (k_T − ½ρ S_v k_v² Σ(c_dv0 + c_dvδ|δi|)) = m g + F_dz(W)`.
//!
//! With the ground on and the leg tips at or below its surface at the requested altitude, the
//! vehicle starts at rest on its legs instead, the rotor at its start speed, each leg
//! compressed to carry its share of what the thrust does not.
//!
//! Level hover is an equilibrium only without a horizontal wind and with symmetric vane
//! commands (zero by default); [`Hover::residual`] says how far from one the result is.

use nalgebra::{Vector3, Vector4};

use super::dynamics::{evaluate, Commands, Plant, State};
use super::params::DuctedFanParams;
use crate::math::attitude::Euler;
use crate::math::rigid_body::RigidBody;

/// Where and how to hover.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoverRequest {
    /// Requested position, NED, m (altitude −z).
    pub pos_ned: Vector3<f64>,
    /// Heading, rad.
    pub psi: f64,
    /// Vane deflections held, rad (already within the servo limits).
    pub vanes: Vector4<f64>,
    /// Rotor speed if the vehicle starts on the ground, rad/s.
    pub rotor_speed_on_ground: f64,
    pub wind_ned: Vector3<f64>,
}

/// A hover (or rest) condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hover {
    pub state: State,
    /// The rotor speed of hover at this point, rad/s (the controller's feed-forward), also
    /// when the vehicle starts on the ground at another speed.
    pub rotor_speed: f64,
    /// Whether the vehicle starts resting on its legs.
    pub on_ground: bool,
    /// Compression of each leg, m (0 in the air).
    pub leg_compression: f64,
    /// Largest |v̇| (m/s²) or |ω̇| (rad/s²) left at the trim, with the rotor and vanes held.
    pub residual: f64,
}

/// The vertical load factor of the vanes' drag: F_dv,total = D ω², N·s²/rad².
fn vane_drag_per_speed_squared(vanes: &Vector4<f64>, p: &DuctedFanParams) -> f64 {
    let k_v = p.duct_velocity_gain();
    let coefficients: f64 = vanes
        .iter()
        .map(|d| p.vane_profile_drag + p.vane_drag_slope * d.abs())
        .sum();
    p.vane_force_factor() * k_v * k_v * coefficients
}

/// The body's vertical drag when level and at rest over the ground in `wind_ned`, N (+down).
fn vertical_body_drag(wind_ned: &Vector3<f64>, p: &DuctedFanParams) -> f64 {
    let w = -wind_ned.z; // air-relative, body z = down
    -p.air_density * p.drag_coefficient_z * p.drag_area_z * w * w.abs().powf(0.3)
}

/// The rotor speed that holds the weight, level and at rest over the ground; 0 where an
/// updraft alone carries the vehicle.
pub fn hover_rotor_speed(
    vanes: &Vector4<f64>,
    wind_ned: &Vector3<f64>,
    p: &DuctedFanParams,
) -> Result<f64, String> {
    let net_thrust_coefficient = p.thrust_coefficient - vane_drag_per_speed_squared(vanes, p);
    if net_thrust_coefficient <= 0.0 {
        return Err(format!(
            "the vanes' drag at these deflections ({:.4} N s2) is not less than the thrust ({:.4} N s2, per rotor speed squared): the vehicle cannot hover",
            vane_drag_per_speed_squared(vanes, p),
            p.thrust_coefficient
        ));
    }
    let load = p.mass * p.gravity + vertical_body_drag(wind_ned, p);
    Ok((load.max(0.0) / net_thrust_coefficient).sqrt())
}

/// Hover at `req`, or rest on the legs if they reach the ground there.
pub fn hover(req: &HoverRequest, plant: &Plant) -> Result<Hover, String> {
    let p = &plant.params;
    let hover_speed = hover_rotor_speed(&req.vanes, &req.wind_ned, p)?;
    let attitude = Euler::new(0.0, 0.0, req.psi).to_quaternion();
    let mut state = State {
        body: RigidBody {
            pos_ned: req.pos_ned,
            vel_body: Vector3::zeros(),
            attitude,
            omega: Vector3::zeros(),
        },
        rotor_speed: plant.motor.saturate(hover_speed),
        vanes: req.vanes,
    };
    let g = &plant.ground;
    let altitude = -req.pos_ned.z;
    let on_ground = g.ground && altitude - g.leg_depth <= g.ground_height;
    let mut leg_compression = 0.0;
    if on_ground {
        if g.ground_stiffness <= 0.0 {
            return Err(
                "the vehicle starts on the ground, but ground_stiffness 0 cannot carry it".into(),
            );
        }
        let omega = plant.motor.saturate(req.rotor_speed_on_ground);
        let net_thrust =
            (p.thrust_coefficient - vane_drag_per_speed_squared(&req.vanes, p)) * omega * omega;
        let load = p.mass * p.gravity + vertical_body_drag(&req.wind_ned, p) - net_thrust;
        leg_compression = load.max(0.0) / (4.0 * g.ground_stiffness);
        state.rotor_speed = omega;
        state.body.pos_ned.z = -(g.ground_height + g.leg_depth - leg_compression);
    }
    let commands = Commands {
        vanes: req.vanes,
        rotor_speed: state.rotor_speed,
        wind_ned: req.wind_ned,
    };
    let d = evaluate(&state, &commands, plant).derivative;
    let residual = d.body.vel_body.amax().max(d.body.omega.amax());
    Ok(Hover {
        state,
        rotor_speed: hover_speed,
        on_ground,
        leg_compression,
        residual,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::ductedfan::dynamics::tests::{plant, PARAMS};

    fn request(altitude: f64) -> HoverRequest {
        HoverRequest {
            pos_ned: Vector3::new(12.0, -4.0, -altitude),
            psi: 0.8,
            vanes: Vector4::zeros(),
            rotor_speed_on_ground: 0.0,
            wind_ned: Vector3::zeros(),
        }
    }

    #[test]
    fn hover_trim_balances_the_weight_at_about_1032_rad_s() {
        let h = hover(&request(10.0), &plant()).unwrap();
        println!(
            "hover trim: {:.3} rad/s, residual {:.1e}",
            h.rotor_speed, h.residual
        );
        assert!((h.rotor_speed - 1032.0).abs() < 1.0, "{}", h.rotor_speed);
        assert!(
            (h.rotor_speed - (PARAMS.mass * PARAMS.gravity / PARAMS.thrust_coefficient).sqrt())
                .abs()
                < 1e-9
        );
        assert!(!h.on_ground);
        assert!(h.residual < 1e-12, "{}", h.residual);
        assert_eq!(h.state.body.pos_ned, Vector3::new(12.0, -4.0, -10.0));
        assert!((h.state.body.attitude.euler_angles().2 - 0.8).abs() < 1e-15);
    }

    #[test]
    fn vane_drag_and_a_downdraft_need_more_rotor_speed() {
        let clean = hover_rotor_speed(&Vector4::zeros(), &Vector3::zeros(), &PARAMS).unwrap();
        let d = 10f64.to_radians();
        // symmetric deflections: their lifts cancel, their drags add
        let vanes = Vector4::new(d, d, -d, -d);
        let mut req = request(10.0);
        req.vanes = vanes;
        let deflected = hover(&req, &plant()).unwrap();
        assert!(deflected.rotor_speed > clean);
        let k_v = PARAMS.duct_velocity_gain();
        let drag = 4.0
            * PARAMS.vane_force_factor()
            * PARAMS.vane_drag_slope
            * d
            * (k_v * deflected.rotor_speed).powi(2);
        let thrust = PARAMS.thrust_coefficient * deflected.rotor_speed.powi(2);
        assert!((thrust - drag - PARAMS.mass * PARAMS.gravity).abs() < 1e-9);
        let down =
            hover_rotor_speed(&Vector4::zeros(), &Vector3::new(0.0, 0.0, 2.0), &PARAMS).unwrap();
        assert!(down > clean);
    }

    #[test]
    fn a_horizontal_wind_leaves_a_residual_the_trim_reports() {
        let mut req = request(10.0);
        req.wind_ned = Vector3::new(-3.0, 0.0, 0.0);
        let h = hover(&req, &plant()).unwrap();
        assert!(h.residual > 0.1, "{}", h.residual);
    }

    #[test]
    fn starting_on_the_ground_rests_on_compressed_legs() {
        let g = plant().ground;
        let mut req = request(0.0);
        req.rotor_speed_on_ground = 600.0;
        let h = hover(&req, &plant()).unwrap();
        assert!(h.on_ground);
        assert_eq!(h.state.rotor_speed, 600.0);
        let expected = (PARAMS.mass * PARAMS.gravity - PARAMS.thrust_coefficient * 600.0 * 600.0)
            / (4.0 * g.ground_stiffness);
        assert!((h.leg_compression - expected).abs() < 1e-15);
        assert!(
            (-h.state.body.pos_ned.z - (g.ground_height + g.leg_depth - expected)).abs() < 1e-15
        );
        assert!(h.residual < 1e-12, "{}", h.residual);
        // the hover speed is still reported for the controller
        assert!((h.rotor_speed - 1032.0).abs() < 1.0);
        // far below the surface: put on it
        let below = hover(&request(-3.0), &plant()).unwrap();
        assert!(below.on_ground && below.residual < 1e-12);
    }

    #[test]
    fn the_paper_scenario_hovers_at_0_m_over_ground_at_minus_10_m() {
        let mut plant = plant();
        plant.ground.ground_height = -10.0;
        let h = hover(&request(0.0), &plant).unwrap();
        assert!(!h.on_ground && h.residual < 1e-12);
        assert_eq!(h.state.body.pos_ned.z, 0.0);
    }

    #[test]
    fn vanes_dragging_more_than_the_rotor_pushes_cannot_hover() {
        let mut p = *PARAMS;
        p.vane_drag_slope = 1e3;
        let e = hover_rotor_speed(&Vector4::repeat(0.4), &Vector3::zeros(), &p).unwrap_err();
        assert!(e.contains("cannot hover"), "{e}");
    }
}
