//! Ground contact at the four leg tips and, for a vehicle that tips over, at points around the
//! two edges of the duct (its lip at the top and its exit at the bottom): at each point a
//! spring-damper normal force while it is below the surface, N = d (k + λ ḋ) for a depth d
//! (Hunt and Crossley's form: no jump at touchdown; it pushes, never pulls), and Coulomb
//! friction regularized near zero slip speed (μN·v/√(v² + v_s²)), so the vehicle can rest,
//! take off, land and lie on its side without events.

use nalgebra::{Matrix3, Vector3};

use super::params::Ground;
use crate::math::real::Real;

/// The ground's load on the vehicle (through the legs and the duct), body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact<T: Real = f64> {
    /// N.
    pub force: Vector3<T>,
    /// About the c.g., N·m.
    pub moment: Vector3<T>,
    /// Sum of the normal forces, N (0 in the air).
    pub normal: T,
}

impl Contact {
    pub const NONE: Contact = Contact {
        force: Vector3::new(0.0, 0.0, 0.0),
        moment: Vector3::new(0.0, 0.0, 0.0),
        normal: 0.0,
    };
}

/// How far below the surface the leg tip `leg` (body axes) is, m (negative: above it).
#[inline]
pub fn depth<T: Real>(
    pos_ned: &Vector3<T>,
    to_ned: &Matrix3<T>,
    leg: &Vector3<T>,
    g: &Ground,
) -> T {
    // the surface is at NED z = −height
    pos_ned.z + to_ned.row(2).transpose().dot(leg) + g.ground_height
}

/// The duct's edges as circles of `RIM_POINTS` contact points: the unit directions of the
/// points from the duct axis, every 30° from body x.
pub const RIM_POINTS: usize = 12;
const HALF_SQRT_3: f64 = 0.866_025_403_784_438_6;
const RIM: [[f64; 2]; RIM_POINTS] = [
    [1.0, 0.0],
    [HALF_SQRT_3, 0.5],
    [0.5, HALF_SQRT_3],
    [0.0, 1.0],
    [-0.5, HALF_SQRT_3],
    [-HALF_SQRT_3, 0.5],
    [-1.0, 0.0],
    [-HALF_SQRT_3, -0.5],
    [-0.5, -HALF_SQRT_3],
    [0.0, -1.0],
    [0.5, -HALF_SQRT_3],
    [HALF_SQRT_3, -0.5],
];

/// The contact load for a vehicle at `pos_ned` with body-to-NED matrix `to_ned`, ground
/// velocity `vel_body` and body rates `omega`: the legs' and the duct's.
#[inline]
pub fn contact<T: Real>(
    pos_ned: &Vector3<T>,
    to_ned: &Matrix3<T>,
    vel_body: &Vector3<T>,
    omega: &Vector3<T>,
    g: &Ground,
) -> Contact<T> {
    let mut total = Contact {
        force: Vector3::zeros(),
        moment: Vector3::zeros(),
        normal: T::from(0.0),
    };
    if !g.ground {
        return total;
    }
    let at_point = |total: &mut Contact<T>, point: &Vector3<T>| {
        point_contact(total, pos_ned, to_ned, vel_body, omega, point, g)
    };
    for leg in g.legs() {
        at_point(&mut total, &Vector3::from(leg).map(T::from));
    }
    for z in [-g.duct_top, g.duct_bottom] {
        // Upright, no point of an edge reaches the ground (the legs hold it up): skip the
        // circle while even its lowest point is above the surface, its centre's depth plus
        // the radius times the sine of the duct's tilt (the downward parts of body x and y).
        let centre = Vector3::new(T::from(0.0), T::from(0.0), T::from(z));
        let (r20, r21) = (to_ned[(2, 0)].re(), to_ned[(2, 1)].re());
        let lowest = depth(pos_ned, to_ned, &centre, g).re() + g.duct_radius * r20.hypot(r21);
        if lowest <= 0.0 {
            continue;
        }
        for [c, s] in RIM {
            let point = Vector3::new(
                T::from(g.duct_radius * c),
                T::from(g.duct_radius * s),
                T::from(z),
            );
            at_point(&mut total, &point);
        }
    }
    total
}

/// Adds the load of the contact at `point` (body axes) to `total`, if it is below the surface.
#[inline]
fn point_contact<T: Real>(
    total: &mut Contact<T>,
    pos_ned: &Vector3<T>,
    to_ned: &Matrix3<T>,
    vel_body: &Vector3<T>,
    omega: &Vector3<T>,
    point: &Vector3<T>,
    g: &Ground,
) {
    let d = depth(pos_ned, to_ned, point, g);
    if d.re() <= 0.0 {
        return;
    }
    let tip_velocity = to_ned * (vel_body + omega.cross(point));
    // Hunt-Crossley: the damping grows with the depth, so the force starts from zero at
    // touchdown; down is +z: a point moving down (into the ground) is pushed harder (never
    // pulled: a NaN pushes nothing either, as max(NaN, 0) = 0 did)
    let normal = d * (tip_velocity.z * g.ground_damping + g.ground_stiffness);
    if normal.re().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return;
    }
    let (vn, ve) = (tip_velocity.x, tip_velocity.y);
    let friction = normal * -g.ground_friction
        / (vn * vn + ve * ve + g.ground_slip_velocity * g.ground_slip_velocity).sqrt();
    let force_ned = Vector3::new(friction * vn, friction * ve, -normal);
    let force = to_ned.transpose() * force_ned;
    total.force += force;
    total.moment += point.cross(&force);
    total.normal += normal;
}

#[cfg(test)]
mod tests {
    use super::*;

    use std::sync::LazyLock;

    static GROUND: LazyLock<Ground> = LazyLock::new(Ground::default);

    #[test]
    fn a_level_vehicle_pressed_into_the_ground_is_pushed_straight_up() {
        let pos = Vector3::new(3.0, -2.0, -(GROUND.leg_depth - 0.01));
        let c = contact(
            &pos,
            &Matrix3::identity(),
            &Vector3::zeros(),
            &Vector3::zeros(),
            &GROUND,
        );
        assert!((c.normal - 4.0 * GROUND.ground_stiffness * 0.01).abs() < 1e-9);
        assert!((c.force - Vector3::new(0.0, 0.0, -c.normal)).amax() < 1e-12);
        assert_eq!(c.moment, Vector3::zeros());
    }

    #[test]
    fn legs_above_the_surface_or_pulling_away_carry_no_load() {
        let above = Vector3::new(0.0, 0.0, -(GROUND.leg_depth + 0.001));
        let c = contact(
            &above,
            &Matrix3::identity(),
            &Vector3::zeros(),
            &Vector3::zeros(),
            &GROUND,
        );
        assert_eq!(c, Contact::NONE);
        // just touching and lifting off fast: the damper would pull, so nothing
        let touching = Vector3::new(0.0, 0.0, -(GROUND.leg_depth - 0.001));
        let up = Vector3::new(0.0, 0.0, -1.0);
        let c = contact(
            &touching,
            &Matrix3::identity(),
            &up,
            &Vector3::zeros(),
            &GROUND,
        );
        assert_eq!(c.normal, 0.0);
        assert_eq!(c.force, Vector3::zeros());
    }

    #[test]
    fn friction_opposes_sliding_and_is_bounded_by_mu_times_the_load() {
        let pos = Vector3::new(0.0, 0.0, -(GROUND.leg_depth - 0.005));
        let sliding = Vector3::new(2.0, -1.0, 0.0);
        let c = contact(
            &pos,
            &Matrix3::identity(),
            &sliding,
            &Vector3::zeros(),
            &GROUND,
        );
        let horizontal = Vector3::new(c.force.x, c.force.y, 0.0);
        assert!(horizontal.dot(&sliding) < 0.0);
        assert!(horizontal.norm() <= GROUND.ground_friction * c.normal);
        assert!(horizontal.norm() > 0.99 * GROUND.ground_friction * c.normal);
        // friction at the tips, below the c.g., tips the vehicle forward when it slides
        // forward: a nose-down moment
        let forward = Vector3::new(1.0, 0.0, 0.0);
        let c = contact(
            &pos,
            &Matrix3::identity(),
            &forward,
            &Vector3::zeros(),
            &GROUND,
        );
        assert!(c.moment.y < 0.0);
    }

    /// Rolled 90° right (body y down), the c.g. `sunk` less than the duct's radius above the
    /// ground.
    fn on_its_right_side(sunk: f64) -> (Vector3<f64>, Matrix3<f64>) {
        let to_ned = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
        (Vector3::new(0.0, 0.0, -(GROUND.duct_radius - sunk)), to_ned)
    }

    #[test]
    fn lying_on_its_side_the_duct_edges_carry_the_load() {
        let (pos, to_ned) = on_its_right_side(0.005);
        let c = contact(&pos, &to_ned, &Vector3::zeros(), &Vector3::zeros(), &GROUND);
        // the point at 90° of each edge, 5 mm deep; the legs (0.113 m to the side) are clear
        assert!((c.normal - 2.0 * GROUND.ground_stiffness * 0.005).abs() < 1e-12);
        assert!((c.force - Vector3::new(0.0, -c.normal, 0.0)).amax() < 1e-12);
        // the lip is above the c.g. and the exit below it: their moments almost cancel
        let expected = 0.5 * c.normal * (GROUND.duct_bottom - GROUND.duct_top);
        assert!((c.moment - Vector3::new(expected, 0.0, 0.0)).amax() < 1e-12);
        // and it slides on them with friction
        let sliding = Vector3::new(1.0, 0.0, 0.0);
        let c = contact(&pos, &to_ned, &sliding, &Vector3::zeros(), &GROUND);
        assert!(c.force.x < -0.99 * GROUND.ground_friction * c.normal);
    }

    #[test]
    fn the_duct_contact_is_differentiated_exactly_in_dual_numbers() {
        use num_dual::Dual64;
        // lying on its side, sinking at 0.1 m/s: the normal force's slope in the depth is
        // (k + λ ḋ) at each of its two points
        let (pos, to_ned) = on_its_right_side(0.004);
        let depth = Dual64::new(pos.z, 1.0);
        let pos = Vector3::new(Dual64::from(0.0), Dual64::from(0.0), depth);
        let sinking = Vector3::new(0.0, 0.1, 0.0).map(Dual64::from);
        let c = contact(
            &pos,
            &to_ned.map(Dual64::from),
            &sinking,
            &Vector3::zeros(),
            &GROUND,
        );
        let slope = 2.0 * (GROUND.ground_stiffness + GROUND.ground_damping * 0.1);
        assert!((c.normal.re - 0.004 * slope).abs() < 1e-12);
        assert!((c.normal.eps - slope).abs() < 1e-9, "{}", c.normal.eps);
    }

    #[test]
    fn switched_off_the_ground_is_not_there() {
        let ground = Ground {
            ground: false,
            ..*GROUND
        };
        let deep = Vector3::new(0.0, 0.0, 1.0);
        let c = contact(
            &deep,
            &Matrix3::identity(),
            &Vector3::zeros(),
            &Vector3::zeros(),
            &ground,
        );
        assert_eq!(c, Contact::NONE);
    }
}
