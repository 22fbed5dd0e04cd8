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

/// The dual numbers: a real part and its derivatives, which follow it through every branch.
macro_rules! real_for_dual {
    ($(#[$doc:meta] impl$(<const $n:ident: usize>)? for $dual:ty;)*) => {$(
        #[$doc]
        impl$(<const $n: usize>)? Real for $dual {
            const DUAL: bool = true;
            #[inline]
            fn re(self) -> f64 {
                self.re
            }
            #[inline]
            fn powf_const(self, n: f64) -> Self {
                DualNum::powf(&self, n)
            }
        }
    )*};
}

real_for_dual! {
    /// One direction: a directional derivative per evaluation.
    impl for Dual64;
    /// `N` directions at once: `N` columns of a Jacobian per evaluation.
    impl<const N: usize> for DualSVec64<N>;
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

    #[test]
    fn clamping_holds_a_constant_at_the_limits() {
        let inside = Dual64::from(0.5).derivative().clamp_re(0.0, 1.0);
        let above = Dual64::from(1.5).derivative().clamp_re(0.0, 1.0);
        assert_eq!((inside.re, inside.eps), (0.5, 1.0));
        assert_eq!((above.re, above.eps), (1.0, 0.0));
        assert!(f64::NAN.clamp_re(0.0, 1.0).is_nan());
    }
}
