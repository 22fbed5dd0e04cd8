//! Sensor dynamics: what the controllers see of the aircraft's true state.
//!
//! Each measured signal goes through the same chain, the paper's sensor block:
//! ```text
//! true value ─> first-order lag ─> sample-and-hold ─> + bias + white noise ─> measured
//! ```
//! The pure pieces live here: the lag as the exact discretization of `τ ẏ = u − y` for an
//! input held over the interval, the wrapped difference for angles that jump at ±π, and a
//! counter-based normal random number generator (no state but a counter, so that a run is
//! reproducible from its seed and each channel has its own independent stream). The FMU
//! around them is [`fmu`].

pub mod fmu;

pub use fmu::Sensors;

use std::f64::consts::TAU;

use crate::math::attitude::wrap_pi;

/// A first-order lag `τ ẏ = u − y` advanced by `dt` with `u` held: exact, for any `dt`.
/// `τ = 0` is no lag (the output follows the input at once). For an angle that wraps, the lag
/// acts on the wrapped difference, so a true heading that crosses ±π is followed the short way
/// round instead of through a 360° transient; the result is wrapped again.
pub fn lag(y: f64, u: f64, tau: f64, dt: f64, wraps: bool) -> f64 {
    if tau <= 0.0 {
        return u;
    }
    let approach = -(-dt / tau).exp_m1(); // 1 − e^(−dt/τ), accurate for dt ≪ τ
    if wraps {
        wrap_pi(y + approach * wrap_pi(u - y))
    } else {
        y + approach * (u - y)
    }
}

/// The SplitMix64 finalizer: a bijection on u64 that mixes every input bit into every output
/// bit (Steele, Lea & Flood 2014).
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A counter-based generator of standard normal numbers: the `counter`-th number of stream
/// `stream` under `seed` is a pure function of the three, so nothing is shared between
/// instances, a run is reproduced by its seed, and saving the counter saves the generator.
/// Each (seed, stream) maps counters to 64-bit words through a chain of bijections, so no two
/// counters of a stream give the same word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NormalStream {
    key: u64,
}

const GOLDEN_GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

impl NormalStream {
    pub fn new(seed: i64, stream: u64) -> Self {
        let seed_key = mix64((seed as u64).wrapping_add(GOLDEN_GAMMA));
        NormalStream {
            key: mix64(seed_key ^ mix64(stream.wrapping_mul(GOLDEN_GAMMA) ^ 0x5851_f42d_4c95_7f2d)),
        }
    }

    /// A uniform number in (0, 1) (never 0, so its logarithm is finite).
    fn uniform(&self, counter: u64) -> f64 {
        let bits = mix64(mix64(self.key ^ counter).wrapping_add(GOLDEN_GAMMA));
        ((bits >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// The `n`-th standard normal number (Box–Muller on two uniforms of their own).
    pub fn normal(&self, n: u64) -> f64 {
        let u1 = self.uniform(n.wrapping_mul(2));
        let u2 = self.uniform(n.wrapping_mul(2).wrapping_add(1));
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lag_is_exact_for_a_held_input_whatever_the_step() {
        let (tau, u) = (0.5, 2.0);
        let once = lag(0.0, u, tau, 1.0, false);
        let mut many = 0.0;
        for _ in 0..1000 {
            many = lag(many, u, tau, 0.001, false);
        }
        let exact = u * (1.0 - (-1.0f64 / tau).exp());
        assert!((once - exact).abs() < 1e-15, "{once} {exact}");
        assert!((many - exact).abs() < 1e-12, "{many} {exact}");
        assert_eq!(lag(0.3, u, 0.0, 0.01, false), u);
    }

    #[test]
    fn a_lagged_angle_takes_the_short_way_across_pi() {
        // From 179° toward -179°: 2° the short way, never through 0.
        let (from, to) = (179f64.to_radians(), (-179f64).to_radians());
        let mut y = from;
        for _ in 0..100 {
            y = lag(y, to, 0.1, 0.01, true);
            assert!(
                y.abs() > 178f64.to_radians(),
                "went the long way: {}",
                y.to_degrees()
            );
        }
        assert!((y - to).abs() < 1e-3);
    }

    #[test]
    fn normal_numbers_have_zero_mean_unit_variance_and_no_correlation() {
        let a = NormalStream::new(7, 0);
        let b = NormalStream::new(7, 1);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|i| a.normal(i)).collect();
        let ys: Vec<f64> = (0..n).map(|i| b.normal(i)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        let lag1 = xs.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / n as f64;
        let cross = xs.iter().zip(&ys).map(|(x, y)| x * y).sum::<f64>() / n as f64;
        // 5 standard errors of each estimate (1/sqrt(n) = 0.0022; the variance's is √2 that).
        assert!(mean.abs() < 0.012, "mean {mean}");
        assert!((var - 1.0).abs() < 0.016, "variance {var}");
        assert!(lag1.abs() < 0.012, "lag-1 correlation {lag1}");
        assert!(cross.abs() < 0.012, "cross correlation {cross}");
        let beyond_3_sigma = xs.iter().filter(|x| x.abs() > 3.0).count() as f64 / n as f64;
        assert!(
            (beyond_3_sigma - 0.0027).abs() < 0.0006,
            "tails {beyond_3_sigma}"
        );
    }

    #[test]
    fn a_stream_is_a_pure_function_of_seed_stream_and_counter() {
        let a = NormalStream::new(-3, 5);
        assert_eq!(a.normal(12345), NormalStream::new(-3, 5).normal(12345));
        assert_ne!(a.normal(12345), NormalStream::new(-2, 5).normal(12345));
        assert_ne!(a.normal(12345), NormalStream::new(-3, 6).normal(12345));
    }
}
