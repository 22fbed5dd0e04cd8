//! The linear model of a plant about a point and how two Jacobians compare. The exact
//! Jacobian comes from automatic differentiation of the plant's state-space function
//! ([`crate::math::state_space::StateSpace::linear`]).

/// A linear model `ẋ = A x + B u`, `y = C x + D u` about a point: rows of each matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Linear<const X: usize, const U: usize, const Y: usize> {
    pub a: [[f64; X]; X],
    pub b: [[f64; U]; X],
    pub c: [[f64; X]; Y],
    pub d: [[f64; U]; Y],
}

impl<const X: usize, const U: usize, const Y: usize> Linear<X, U, Y> {
    /// The whole Jacobian, rows the derivatives then the outputs, columns the states then the
    /// inputs.
    pub fn rows(&self) -> Vec<Vec<f64>> {
        let joined = |x: &[f64], u: &[f64]| x.iter().chain(u).copied().collect();
        let derivatives = self.a.iter().zip(&self.b).map(|(a, b)| joined(a, b));
        let outputs = self.c.iter().zip(&self.d).map(|(c, d)| joined(c, d));
        derivatives.chain(outputs).collect()
    }
}

/// The largest difference between two Jacobians, each entry's relative to the larger of its
/// own magnitude and `floor` times the largest magnitude in its row (entries far below
/// their row's scale are held to that scale: rounding in the differences is relative to it).
pub fn largest_relative_difference(
    exact: &[Vec<f64>],
    approximate: &[Vec<f64>],
    floor: f64,
) -> (f64, usize, usize) {
    let mut worst = (0.0, 0, 0);
    for (i, (e, a)) in exact.iter().zip(approximate).enumerate() {
        let scale = e.iter().fold(0.0f64, |m, v| m.max(v.abs())) * floor;
        for j in 0..e.len() {
            let denominator = e[j].abs().max(scale);
            let difference = (e[j] - a[j]).abs();
            let relative = if difference == 0.0 {
                0.0
            } else {
                difference / denominator
            };
            if relative > worst.0 {
                worst = (relative, i, j);
            }
        }
    }
    worst
}
