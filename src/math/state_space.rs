//! A plant as one state-space function of its continuous states `x` and inputs `u` to its
//! state derivatives `ẋ` and outputs `y`, written once over any [`Real`]: in `f64` it is what
//! Model Exchange's `fmi2GetDerivatives` and the outputs evaluate, in dual numbers (`num-dual`,
//! forward-mode automatic differentiation) it gives the exact linear model `A, B, C, D`, a
//! directional derivative (`fmi2GetDirectionalDerivative`) and the sparsity that the model
//! structure declares. A plant implements only [`StateSpace::evaluate`], its physics; the rest
//! is provided here, the same for every plant.

use nalgebra::{Const, U1};
use num_dual::{Derivative, Dual64, DualSVec64};

use super::jacobian::Linear;
use super::real::Real;

/// A plant of `NX` continuous states, `NU` inputs and `NY` outputs, each named by the FMU
/// variable it is.
pub trait StateSpace<const NX: usize, const NU: usize, const NY: usize> {
    /// The continuous states, in the order of the state vector.
    const STATES: [&'static str; NX];
    /// The inputs, in the order of the input vector.
    const INPUTS: [&'static str; NU];
    /// The outputs, in the order of the output vector.
    const OUTPUTS: [&'static str; NY];

    /// The state derivatives at states `x` and inputs `u`, and, when `y` is given, the
    /// outputs into it (what only the outputs need is not computed for the derivatives alone).
    fn evaluate<T: Real>(&self, x: &[T; NX], u: &[T; NU], y: Option<&mut [T; NY]>) -> [T; NX];

    /// The state derivatives and the outputs at `x`, `u`.
    #[inline]
    fn derivatives_and_outputs<T: Real>(&self, x: &[T; NX], u: &[T; NU]) -> ([T; NX], [T; NY]) {
        let mut y = [T::from(0.0); NY];
        let dx = self.evaluate(x, u, Some(&mut y));
        (dx, y)
    }

    /// The state derivatives and outputs at `x`, `u` and their exact Jacobian by the states
    /// and inputs, as the linear model's four matrices: one evaluation in dual numbers of `NX`
    /// directions (A, C), one of `NU` (B, D).
    fn jacobian(&self, x: &[f64; NX], u: &[f64; NU]) -> ([f64; NX], [f64; NY], Linear<NX, NU, NY>) {
        let (dx_x, y_x) = self.derivatives_and_outputs(&seeded(x), &u.map(DualSVec64::from));
        let (dx_u, y_u) = self.derivatives_and_outputs(&x.map(DualSVec64::from), &seeded(u));
        let linear = Linear {
            a: dx_x.map(|d| partials(&d)),
            b: dx_u.map(|d| partials(&d)),
            c: y_x.map(|y| partials(&y)),
            d: y_u.map(|y| partials(&y)),
        };
        (dx_x.map(|d| d.re), y_x.map(|y| y.re), linear)
    }

    /// The exact linear model `A, B, C, D` at `x`, `u`.
    fn linear(&self, x: &[f64; NX], u: &[f64; NU]) -> Linear<NX, NU, NY> {
        self.jacobian(x, u).2
    }

    /// The exact derivatives of the state derivatives and outputs along the direction
    /// (`dx`, `du`) of the states and inputs: one evaluation in scalar dual numbers.
    fn directional(
        &self,
        x: &[f64; NX],
        u: &[f64; NU],
        dx: &[f64; NX],
        du: &[f64; NU],
    ) -> ([f64; NX], [f64; NY]) {
        let along = |v: &[f64; NX], d: &[f64; NX]| std::array::from_fn(|i| Dual64::new(v[i], d[i]));
        let inputs = std::array::from_fn(|j| Dual64::new(u[j], du[j]));
        let (d, y) = self.derivatives_and_outputs(&along(x, dx), &inputs);
        (d.map(|v| v.eps), y.map(|v| v.eps))
    }

    /// Which derivatives and outputs depend on which states and inputs: the union of the exact
    /// Jacobians' non-zero entries at `points` (generic points, where no partial vanishes by
    /// accident: off every symmetry, in every regime of the equations that matters), rows the
    /// derivatives then the outputs, columns the states then the inputs. A structural zero is
    /// exactly zero everywhere.
    fn sparsity(&self, points: &[([f64; NX], [f64; NU])]) -> Vec<Vec<bool>> {
        let mut depends = vec![vec![false; NX + NU]; NX + NY];
        for (x, u) in points {
            for (d, row) in depends.iter_mut().zip(self.linear(x, u).rows()) {
                for (flag, v) in d.iter_mut().zip(row) {
                    *flag |= v != 0.0;
                }
            }
        }
        depends
    }

    /// The Jacobian (as [`StateSpace::linear`]) by fourth-order central differences, each
    /// state `j` stepped by `step_x[j]`, each input by `step_u[j]`: what the exact one is
    /// checked against.
    fn differences(
        &self,
        x: &[f64; NX],
        u: &[f64; NU],
        step_x: &[f64; NX],
        step_u: &[f64; NU],
    ) -> Linear<NX, NU, NY> {
        let eval = |x: &[f64; NX], u: &[f64; NU]| self.derivatives_and_outputs(x, u);
        // the five-point stencil of `f` along one known stepped by `h`
        let stencil = |f: &dyn Fn(f64) -> ([f64; NX], [f64; NY]), h: f64| {
            let (a2, a1, b1, b2) = (f(2.0 * h), f(h), f(-h), f(-2.0 * h));
            let d = |a2: f64, a1: f64, b1: f64, b2: f64| (8.0 * (a1 - b1) - (a2 - b2)) / (12.0 * h);
            (
                std::array::from_fn(|i| d(a2.0[i], a1.0[i], b1.0[i], b2.0[i])),
                std::array::from_fn(|i| d(a2.1[i], a1.1[i], b1.1[i], b2.1[i])),
            )
        };
        let mut l = Linear {
            a: [[0.0; NX]; NX],
            b: [[0.0; NU]; NX],
            c: [[0.0; NX]; NY],
            d: [[0.0; NU]; NY],
        };
        for j in 0..NX {
            let moved = |k: f64| {
                let mut x = *x;
                x[j] += k;
                eval(&x, u)
            };
            let (dd, dy): ([f64; NX], [f64; NY]) = stencil(&moved, step_x[j]);
            (0..NX).for_each(|i| l.a[i][j] = dd[i]);
            (0..NY).for_each(|i| l.c[i][j] = dy[i]);
        }
        for j in 0..NU {
            let moved = |k: f64| {
                let mut u = *u;
                u[j] += k;
                eval(x, &u)
            };
            let (dd, dy): ([f64; NX], [f64; NY]) = stencil(&moved, step_u[j]);
            (0..NX).for_each(|i| l.b[i][j] = dd[i]);
            (0..NY).for_each(|i| l.d[i][j] = dy[i]);
        }
        l
    }

    /// The name of the Jacobian's entry `(i, j)` (rows derivatives then outputs, columns
    /// states then inputs), as `d der(x) / d u`.
    fn entry_name(i: usize, j: usize) -> String {
        let unknown = if i < NX {
            format!("der({})", Self::STATES[i])
        } else {
            Self::OUTPUTS[i - NX].to_string()
        };
        let known = if j < NX {
            Self::STATES[j]
        } else {
            Self::INPUTS[j - NX]
        };
        format!("d {unknown} / d {known}")
    }
}

/// The names `first` then `then`, as one list of `N` (a plant's states or outputs: the rigid
/// body's, then its own).
pub const fn names<const A: usize, const B: usize, const N: usize>(
    first: [&'static str; A],
    then: [&'static str; B],
) -> [&'static str; N] {
    assert!(A + B == N, "the lists do not make N names");
    let mut all = [""; N];
    let mut i = 0;
    while i < N {
        all[i] = if i < A { first[i] } else { then[i - A] };
        i += 1;
    }
    all
}

/// `v` as dual numbers of `K` directions, the `j`th seeded along direction `j`.
fn seeded<const K: usize>(v: &[f64; K]) -> [DualSVec64<K>; K] {
    std::array::from_fn(|j| {
        DualSVec64::new(v[j], Derivative::derivative_generic(Const::<K>, U1, j))
    })
}

/// The partial derivatives a dual number of `K` directions carries.
fn partials<const K: usize>(v: &DualSVec64<K>) -> [f64; K] {
    let eps = v.eps.unwrap_generic(Const::<K>, U1);
    std::array::from_fn(|k| eps[k])
}

/// Checks of a plant's exact derivatives, for its tests.
#[cfg(test)]
pub(crate) mod checks {
    use super::StateSpace;
    use crate::math::jacobian::largest_relative_difference;

    /// The largest relative difference of the exact Jacobian at `x`, `u` from central
    /// differences with the steps `step_x`, `step_u` (an entry far below its row's scale:
    /// relative to 1e-3 of the row's largest), over the entries (row, column) that `compared`
    /// keeps; printed with the entry's name. The Jacobian's values are checked against the
    /// `f64` evaluation on the way (the same arithmetic but for the last digit of a library
    /// function).
    pub fn largest_difference<P, const NX: usize, const NU: usize, const NY: usize>(
        plant: &P,
        (x, u): (&[f64; NX], &[f64; NU]),
        (step_x, step_u): (&[f64; NX], &[f64; NU]),
        compared: impl Fn(usize, usize) -> bool,
    ) -> f64
    where
        P: StateSpace<NX, NU, NY>,
    {
        let (dx, y, exact) = plant.jacobian(x, u);
        let (real_dx, real_y) = plant.derivatives_and_outputs(x, u);
        for (dual, real) in dx.iter().chain(&y).zip(real_dx.iter().chain(&real_y)) {
            assert!(
                (dual - real).abs() <= 1e-13 * (1.0 + real.abs()),
                "{dual} vs {real}"
            );
        }
        let (mut exact, mut differences) =
            (exact.rows(), plant.differences(x, u, step_x, step_u).rows());
        for (i, (e, d)) in exact.iter_mut().zip(&mut differences).enumerate() {
            for j in (0..NX + NU).filter(|&j| !compared(i, j)) {
                (e[j], d[j]) = (0.0, 0.0);
            }
        }
        let (worst, i, j) = largest_relative_difference(&exact, &differences, 1e-3);
        println!(
            "largest relative difference {worst:.2e} at {}",
            P::entry_name(i, j)
        );
        worst
    }

    /// The directional derivative along a direction of every state and input against the
    /// exact Jacobian times that direction, to 1e-12.
    pub fn assert_directional_is_the_jacobian_times_the_direction<
        P,
        const NX: usize,
        const NU: usize,
        const NY: usize,
    >(
        plant: &P,
        x: &[f64; NX],
        u: &[f64; NU],
    ) where
        P: StateSpace<NX, NU, NY>,
    {
        let dx: [f64; NX] = std::array::from_fn(|i| (i as f64 * 0.37).sin());
        let du: [f64; NU] = std::array::from_fn(|i| (i as f64 * 0.71).cos());
        let (dd, dy) = plant.directional(x, u, &dx, &du);
        let along = dd.iter().chain(&dy);
        let direction: Vec<f64> = dx.iter().chain(&du).copied().collect();
        for (i, (d, row)) in along.zip(plant.linear(x, u).rows()).enumerate() {
            let expected: f64 = row.iter().zip(&direction).map(|(r, v)| r * v).sum();
            assert!(
                (d - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                "{i}"
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::jacobian::largest_relative_difference;

    /// `ẋ = x sin y`, `y = (x² + y³, exp(x) / y)` of the state x and the input y.
    struct Example;
    impl StateSpace<1, 1, 2> for Example {
        const STATES: [&'static str; 1] = ["x"];
        const INPUTS: [&'static str; 1] = ["y"];
        const OUTPUTS: [&'static str; 2] = ["a", "b"];
        fn evaluate<T: Real>(&self, x: &[T; 1], u: &[T; 1], y: Option<&mut [T; 2]>) -> [T; 1] {
            let (x, input) = (x[0], u[0]);
            if let Some(out) = y {
                *out = [x * x + input.powi(3), x.exp() / input];
            }
            [x * input.sin()]
        }
    }

    #[test]
    fn the_jacobian_is_the_analytic_one() {
        let (x, y) = (0.3, 1.7);
        let (d, out, l) = Example.jacobian(&[x], &[y]);
        assert_eq!((d, out), Example.derivatives_and_outputs(&[x], &[y]));
        let analytic = [
            [y.sin(), x * y.cos()],
            [2.0 * x, 3.0 * y * y],
            [x.exp() / y, -x.exp() / (y * y)],
        ];
        for (row, expected) in l.rows().iter().zip(analytic) {
            for (a, b) in row.iter().zip(expected) {
                assert!((a - b).abs() < 1e-14 * b.abs(), "{a} vs {b}");
            }
        }
        let (along_d, along_y) = Example.directional(&[x], &[y], &[2.0], &[-1.0]);
        let along: Vec<f64> = along_d.iter().chain(&along_y).copied().collect();
        for (d, row) in along.iter().zip(l.rows()) {
            assert!((d - (2.0 * row[0] - row[1])).abs() < 1e-15);
        }
        let differences = Example.differences(&[x], &[y], &[1e-6], &[1e-6]);
        assert!(largest_relative_difference(&l.rows(), &differences.rows(), 1e-3).0 < 1e-8);
        assert_eq!(Example::entry_name(2, 1), "d b / d y");
        let sparsity = Example.sparsity(&[([x], [y])]);
        assert_eq!(sparsity, vec![vec![true; 2]; 3]);
        assert_eq!(Example.sparsity(&[([0.0], [y])])[0], [true, false]);
    }
}
