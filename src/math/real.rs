//! The scalar the physics is written in: `f64` for flying, dual numbers (the `num-dual`
//! crate) for exact derivatives by forward-mode automatic differentiation through the same
//! code.
//!
//! The physics is generic over [`Real`]: nalgebra's `RealField` (so vectors, matrices and
//! quaternions work) with arithmetic by plain `f64` constants. Branches (table cells, engine
//! regimes, limits) are taken on the real part, [`Real::re`], so a dual number follows the
//! same path as the `f64` it carries; the `f64` instantiation is the code as it always was.

use std::ops::{Add, Div, Mul, Sub};

use nalgebra::RealField;
use num_dual::{Dual64, DualNum, DualSVec64};

/// A real number the physics can be evaluated in.
pub trait Real:
    RealField
    + Copy
    + From<f64>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// Whether this type carries derivatives (false for `f64`: what only derivatives need is
    /// compiled out of the flying code).
    const DUAL: bool;

    /// The value (for a dual number, its real part).
    fn re(self) -> f64;

    /// `self` to a constant power `n`.
    fn powf_const(self, n: f64) -> Self;

    /// The angle `atan2(self, x)` as [`atan2`] computes it: to rounding, without a libm call.
    fn atan2_fast(self, x: Self) -> Self;

    /// `|self|`, whose slope at 0 is taken as 0 (the symmetric derivative, which central
    /// differences give; `abs` would take one side).
    #[inline]
    fn abs_symmetric(self) -> Self {
        let x = self.re();
        if x > 0.0 {
            self
        } else if x < 0.0 {
            -self
        } else {
            self * 0.0
        }
    }

    /// `self` clamped to `[lo, hi]` on its value: a constant at a limit, `self` between
    /// (a NaN stays NaN, as with `f64::clamp`).
    #[inline]
    fn clamp_re(self, lo: f64, hi: f64) -> Self {
        if self.re() < lo {
            Self::from(lo)
        } else if self.re() > hi {
            Self::from(hi)
        } else {
            self
        }
    }
}

impl Real for f64 {
    const DUAL: bool = false;
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn powf_const(self, n: f64) -> Self {
        self.powf(n)
    }
    #[inline(always)]
    fn atan2_fast(self, x: Self) -> Self {
        atan2(self, x)
    }
    #[inline(always)]
    fn abs_symmetric(self) -> Self {
        self.abs()
    }
    /// As `f64::clamp` (a NaN stays NaN), in two steps that compile to `maxsd`, `minsd`
    /// rather than branches.
    #[inline(always)]
    fn clamp_re(self, lo: f64, hi: f64) -> Self {
        let above_lo = if self < lo { lo } else { self };
        if above_lo > hi {
            hi
        } else {
            above_lo
        }
    }
}

/// One direction: a directional derivative per evaluation.
impl Real for Dual64 {
    const DUAL: bool = true;
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn powf_const(self, n: f64) -> Self {
        DualNum::powf(&self, n)
    }
    /// The derivative of the dual atan2, the value of the `f64` one.
    #[inline]
    fn atan2_fast(self, x: Self) -> Self {
        let mut angle = RealField::atan2(self, x);
        angle.re = atan2(self.re, x.re);
        angle
    }
}

/// `N` directions at once: `N` columns of a Jacobian per evaluation.
impl<const N: usize> Real for DualSVec64<N> {
    const DUAL: bool = true;
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn powf_const(self, n: f64) -> Self {
        DualNum::powf(&self, n)
    }
    /// The derivative of the dual atan2, the value of the `f64` one.
    #[inline]
    fn atan2_fast(self, x: Self) -> Self {
        let mut angle = RealField::atan2(self, x);
        angle.re = atan2(self.re, x.re);
        angle
    }
}

/// `atan(k / 16)` for k = 0..=16, each as the nearest `f64` and the rest (from 50-digit
/// arithmetic).
const ATAN_SIXTEENTHS: [(f64, f64); 17] = [
    (0.0, 0.0),
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (std::f64::consts::FRAC_PI_4, 3.061616997868383e-17),
];

/// π/2 and π as the nearest `f64` and the rest.
const HALF_PI: (f64, f64) = (std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
const PI: (f64, f64) = (std::f64::consts::PI, 1.2246467991473532e-16);

/// `atan2(y, x)` in (−π, π], apart from libm's by at most `2 ε |angle|` (its test measures
/// 1.99 on 800,000 pairs), in about a third of libm's instructions: the air angles take two
/// per derivative evaluation.
///
/// The octant brings the ratio `q` of the smaller to the larger magnitude into [0, 1]; the
/// nearest sixteenth `c` of it splits `atan q = atan c + atan t` with `t = (q − c) / (1 + q c)`,
/// `|t| <= 1/32`, where six terms of the series are exact to rounding (the next is below
/// `t · 2⁻⁶⁰`); `q − c` is exact (Sterbenz). Zeros, infinities and NaN go to libm.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    if !(ax.is_finite() && ay.is_finite()) || (ax == 0.0 && ay == 0.0) {
        return y.atan2(x);
    }
    let steep = ay > ax;
    let q = if steep { ax / ay } else { ay / ax };
    // q is in [0, 1]: the cast neither saturates nor meets a NaN.
    let k = (q * 16.0 + 0.5) as u32;
    let c = f64::from(k) * 0.0625;
    let t = (q - c) / (q * c + 1.0);
    let z = t * t;
    let series =
        z * (-1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0)))));
    let (atan_c, atan_c_rest) = ATAN_SIXTEENTHS[k as usize];
    let mut angle = atan_c + (atan_c_rest + (t + t * series));
    if steep {
        angle = HALF_PI.0 - angle + HALF_PI.1;
    }
    if x < 0.0 {
        angle = PI.0 - angle + PI.1;
    }
    angle.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube_plus<T: Real>(x: T) -> T {
        x.powf_const(3.0) + x.sin() * 2.0
    }

    #[test]
    fn a_dual_number_carries_the_derivative_through_generic_code() {
        let x = 0.7;
        let d = cube_plus(Dual64::from(x).derivative());
        assert_eq!(d.re, cube_plus(x));
        assert!((d.eps - (3.0 * x * x + 2.0 * x.cos())).abs() < 1e-14);
    }

    /// Distance in units in the last place.
    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * b.abs().max(f64::MIN_POSITIVE))
    }

    #[test]
    fn atan2_is_within_two_epsilon_of_libm_in_every_quadrant() {
        let mut worst: f64 = 0.0;
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut uniform = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200_000 {
            let (y, x) = (uniform() * 2.0 - 1.0, uniform() * 2.0 - 1.0);
            let scale = 10f64.powf(uniform() * 8.0 - 4.0);
            for (y, x) in [(y, x), (y * scale, x), (y, x * 1e-3), (y * 1e-6, x)] {
                worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
            }
        }
        assert!(worst <= 2.0, "worst {worst} ulp");
        for (y, x) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (0.0, 0.0),
            (-0.0, -0.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (f64::INFINITY, 2.0),
            (3.0, f64::NEG_INFINITY),
        ] {
            assert_eq!(atan2(y, x), y.atan2(x), "atan2({y}, {x})");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn a_dual_atan2_carries_the_slope_of_libms() {
        let (y, x) = (Dual64::from(0.3).derivative(), Dual64::from(-0.7));
        let (ours, libms) = (y.atan2_fast(x), RealField::atan2(y, x));
        assert_eq!((ours.re, ours.eps), (atan2(0.3, -0.7), libms.eps));
    }

    #[test]
    fn clamping_holds_a_constant_at_the_limits() {
        let inside = Dual64::from(0.5).derivative().clamp_re(0.0, 1.0);
        let above = Dual64::from(1.5).derivative().clamp_re(0.0, 1.0);
        assert_eq!((inside.re, inside.eps), (0.5, 1.0));
        assert_eq!((above.re, above.eps), (1.0, 0.0));
        assert!(f64::NAN.clamp_re(0.0, 1.0).is_nan());
    }
}
