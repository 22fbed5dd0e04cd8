//! Look-up tables: piecewise-multilinear interpolation on breakpoint axes, with linear
//! extrapolation from the end segments (never clamped).
//!
//! Aerodynamic and engine data are tabulated on a few breakpoints and the model is flown
//! beyond them (high alpha, large deflections, altitude above the last column). Clamping
//! would silently freeze a coefficient there; the Stevens & Lewis Fortran extrapolates the
//! end segment instead, and so do we.
//!
//! One axis type ([`Axis`], uniform or with arbitrary breakpoints) serves both table shapes:
//! [`Table1`] (one input) and [`Table2`] (rows × columns). Everything is `const`-constructible
//! and a look-up allocates nothing. When several tables share an axis, locate the input once
//! with [`Axis::locate`] and evaluate each table with `at`.
//!
//! Look-ups are generic over the scalar ([`Real`]): the cell is found on the input's value and
//! the interpolation is done in the scalar, so a dual number carries the slope of the cell. On
//! an interior breakpoint (to 1e-9 of a segment) the slope of a piecewise-linear table has no
//! one value; there a dual number gets the mean of the two segments' slopes (the symmetric
//! derivative, which central differences see, and which keeps a table symmetric about
//! beta = 0 symmetric in the linear model). The `f64` look-up is unchanged by this.

use super::real::Real;

/// Where an input falls on an axis: the segment `[index, index + 1]` used for interpolation
/// and the fraction along it (below 0 or above 1 when extrapolating).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment<T = f64> {
    pub index: usize,
    pub frac: T,
}

/// How close to a breakpoint (as a fraction of a segment) a dual number takes the mean slope.
const ON_BREAKPOINT: f64 = 1e-9;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Spacing {
    /// Breakpoints `first + i * step`; stores 1/step so a look-up is a multiply and a floor.
    Uniform { first: f64, inv_step: f64 },
    /// Strictly increasing breakpoints.
    Breakpoints(&'static [f64]),
}

/// The breakpoints of one table input (at least two).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    spacing: Spacing,
    len: usize,
}

impl Axis {
    /// `len` breakpoints `first, first + step, ...`; `step > 0`, `len >= 2`.
    pub const fn uniform(first: f64, step: f64, len: usize) -> Self {
        assert!(len >= 2, "an axis needs at least two breakpoints");
        assert!(step > 0.0, "breakpoints must increase");
        Axis {
            spacing: Spacing::Uniform {
                first,
                inv_step: 1.0 / step,
            },
            len,
        }
    }

    /// Arbitrary strictly increasing breakpoints.
    pub const fn breakpoints(points: &'static [f64]) -> Self {
        assert!(points.len() >= 2, "an axis needs at least two breakpoints");
        let mut i = 1;
        while i < points.len() {
            assert!(points[i] > points[i - 1], "breakpoints must increase");
            i += 1;
        }
        Axis {
            spacing: Spacing::Breakpoints(points),
            len: points.len(),
        }
    }

    /// Number of breakpoints.
    pub const fn len(&self) -> usize {
        self.len
    }

    /// Never true: an axis has at least two breakpoints.
    pub const fn is_empty(&self) -> bool {
        false
    }

    /// The interpolation segment of `x`. Outside the axis the end segment is returned with a
    /// fraction outside 0..1, which extrapolates it linearly. A NaN input gives a NaN fraction
    /// (and a NaN look-up), never a panic.
    #[inline]
    pub fn locate<T: Real>(&self, x: T) -> Segment<T> {
        let last = self.len - 2;
        match self.spacing {
            Spacing::Uniform { first, inv_step } => {
                let s = (x - first) * inv_step;
                // Clamped to the segments first (a NaN to 0: segment 0 is where negative and
                // NaN values belong anyway), then truncated, which is the floor for s >= 0.
                // (Cheaper than f64::floor, a library call on baseline x86-64, and than a
                // saturating cast to usize; a u32 holds every index.)
                let index = s.re().max(0.0).min(last as f64) as u32;
                Segment {
                    index: index as usize,
                    frac: s - f64::from(index),
                }
            }
            Spacing::Breakpoints(points) => {
                // Points are few; count the interior breakpoints at or below x.
                let x_re = x.re();
                let index = points[1..=last].iter().take_while(|&&p| p <= x_re).count();
                let (x0, x1) = (points[index], points[index + 1]);
                Segment {
                    index,
                    frac: (x - x0) / (x1 - x0),
                }
            }
        }
    }

    /// For a dual number on an interior breakpoint: the same point as a fraction of the
    /// neighbouring segment (1 on the one below, 0 on the one above), whose slope the look-up
    /// averages with `s`'s. `None` elsewhere, and always for `f64`.
    #[inline]
    fn neighbour<T: Real>(&self, s: &Segment<T>) -> Option<Segment<T>> {
        if !T::DUAL {
            return None;
        }
        let frac = s.frac.re();
        // The length of segment i over that of segment j.
        let ratio = |i: usize, j: usize| match self.spacing {
            Spacing::Uniform { .. } => 1.0,
            Spacing::Breakpoints(p) => (p[i + 1] - p[i]) / (p[j + 1] - p[j]),
        };
        if frac.abs() < ON_BREAKPOINT && s.index > 0 {
            let below = s.index - 1;
            Some(Segment {
                index: below,
                frac: s.frac * ratio(s.index, below) + 1.0,
            })
        } else if (frac - 1.0).abs() < ON_BREAKPOINT && s.index + 2 < self.len {
            let above = s.index + 1;
            Some(Segment {
                index: above,
                frac: (s.frac - 1.0) * ratio(s.index, above),
            })
        } else {
            None
        }
    }
}

/// Linear interpolation written so that `frac` 0 and 1 return the end values exactly.
#[inline(always)]
fn lerp<T: Real>(a: f64, b: f64, frac: T) -> T {
    (-frac + 1.0) * a + frac * b
}

/// Linear interpolation between two interpolated values.
#[inline(always)]
fn lerp_between<T: Real>(a: T, b: T, frac: T) -> T {
    (-frac + 1.0) * a + frac * b
}

/// A table of one input: `values[i]` at breakpoint `i` of `axis`.
#[derive(Clone, Copy, Debug)]
pub struct Table1<const N: usize> {
    axis: Axis,
    values: [f64; N],
}

impl<const N: usize> Table1<N> {
    pub const fn new(axis: Axis, values: [f64; N]) -> Self {
        assert!(axis.len == N, "axis and values differ in length");
        Table1 { axis, values }
    }

    pub const fn axis(&self) -> &Axis {
        &self.axis
    }

    pub const fn values(&self) -> &[f64; N] {
        &self.values
    }

    /// The interpolated (or extrapolated) value at `x`.
    #[inline]
    pub fn eval<T: Real>(&self, x: T) -> T {
        self.at(self.axis.locate(x))
    }

    /// The value at a segment located on this table's axis (or an identical one).
    #[inline]
    pub fn at<T: Real>(&self, s: Segment<T>) -> T {
        let value = self.in_segment(&s);
        match self.axis.neighbour(&s) {
            Some(n) => (value + self.in_segment(&n)) * 0.5,
            None => value,
        }
    }

    #[inline(always)]
    fn in_segment<T: Real>(&self, s: &Segment<T>) -> T {
        lerp(self.values[s.index], self.values[s.index + 1], s.frac)
    }
}

/// A table of two inputs: `values[r][c]` at breakpoint `r` of `rows` and `c` of `cols`.
#[derive(Clone, Copy, Debug)]
pub struct Table2<const R: usize, const C: usize> {
    rows: Axis,
    cols: Axis,
    values: [[f64; C]; R],
}

impl<const R: usize, const C: usize> Table2<R, C> {
    pub const fn new(rows: Axis, cols: Axis, values: [[f64; C]; R]) -> Self {
        assert!(rows.len == R, "row axis and values differ in length");
        assert!(cols.len == C, "column axis and values differ in length");
        Table2 { rows, cols, values }
    }

    pub const fn rows(&self) -> &Axis {
        &self.rows
    }

    pub const fn cols(&self) -> &Axis {
        &self.cols
    }

    pub const fn values(&self) -> &[[f64; C]; R] {
        &self.values
    }

    /// The bilinearly interpolated (or extrapolated) value at (`row_x`, `col_x`).
    #[inline]
    pub fn eval<T: Real>(&self, row_x: T, col_x: T) -> T {
        self.at(self.rows.locate(row_x), self.cols.locate(col_x))
    }

    /// The value at segments located on this table's axes (or identical ones).
    #[inline]
    pub fn at<T: Real>(&self, r: Segment<T>, c: Segment<T>) -> T {
        let value = self.in_cell(&r, &c);
        if !T::DUAL {
            return value;
        }
        // On a breakpoint of an axis, the mean over the cells on either side of it.
        let value = match self.cols.neighbour(&c) {
            Some(n) => (value + self.in_cell(&r, &n)) * 0.5,
            None => value,
        };
        match self.rows.neighbour(&r) {
            Some(m) => {
                let other = match self.cols.neighbour(&c) {
                    Some(n) => (self.in_cell(&m, &c) + self.in_cell(&m, &n)) * 0.5,
                    None => self.in_cell(&m, &c),
                };
                (value + other) * 0.5
            }
            None => value,
        }
    }

    #[inline(always)]
    fn in_cell<T: Real>(&self, r: &Segment<T>, c: &Segment<T>) -> T {
        let low = &self.values[r.index];
        let high = &self.values[r.index + 1];
        let at_low = lerp(low[c.index], low[c.index + 1], c.frac);
        let at_high = lerp(high[c.index], high[c.index + 1], c.frac);
        lerp_between(at_low, at_high, r.frac)
    }
}

/// `K` tables of one input on one axis, stored side by side (`values[i][k]`: table `k` at
/// breakpoint `i`) so that one segment reads them all at once: each value as
/// [`Table1::at`] gives it, bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct Tables1<const N: usize, const K: usize> {
    axis: Axis,
    values: [[f64; K]; N],
}

impl<const N: usize, const K: usize> Tables1<N, K> {
    /// The tables `tables`, which share one axis.
    pub const fn zip(tables: [&Table1<N>; K]) -> Self {
        let mut values = [[0.0; K]; N];
        let mut k = 0;
        while k < K {
            assert!(tables[k].axis.len == N, "tables on different axes");
            let mut i = 0;
            while i < N {
                values[i][k] = tables[k].values[i];
                i += 1;
            }
            k += 1;
        }
        Tables1 {
            axis: tables[0].axis,
            values,
        }
    }

    pub const fn axis(&self) -> &Axis {
        &self.axis
    }

    /// Every table's value at a segment located on the axis.
    #[inline]
    pub fn at<T: Real>(&self, s: Segment<T>) -> [T; K] {
        let value = self.in_segment(&s);
        match self.axis.neighbour(&s) {
            Some(n) => {
                let other = self.in_segment(&n);
                std::array::from_fn(|k| (value[k] + other[k]) * 0.5)
            }
            None => value,
        }
    }

    #[inline(always)]
    fn in_segment<T: Real>(&self, s: &Segment<T>) -> [T; K] {
        let (low, high) = (&self.values[s.index], &self.values[s.index + 1]);
        std::array::from_fn(|k| lerp(low[k], high[k], s.frac))
    }
}

/// `K` tables of two inputs on the same axes, stored side by side (`values[r][c][k]`) so that
/// one pair of segments reads them all at once: each value as [`Table2::at`] gives it, bit for
/// bit.
#[derive(Clone, Copy, Debug)]
pub struct Tables2<const R: usize, const C: usize, const K: usize> {
    rows: Axis,
    cols: Axis,
    values: [[[f64; K]; C]; R],
}

impl<const R: usize, const C: usize, const K: usize> Tables2<R, C, K> {
    /// The tables `tables`, which share both axes.
    pub const fn zip(tables: [&Table2<R, C>; K]) -> Self {
        let mut values = [[[0.0; K]; C]; R];
        let mut k = 0;
        while k < K {
            assert!(
                tables[k].rows.len == R && tables[k].cols.len == C,
                "tables on different axes"
            );
            let mut r = 0;
            while r < R {
                let mut c = 0;
                while c < C {
                    values[r][c][k] = tables[k].values[r][c];
                    c += 1;
                }
                r += 1;
            }
            k += 1;
        }
        Tables2 {
            rows: tables[0].rows,
            cols: tables[0].cols,
            values,
        }
    }

    pub const fn rows(&self) -> &Axis {
        &self.rows
    }

    pub const fn cols(&self) -> &Axis {
        &self.cols
    }

    /// Every table's value at segments located on the axes.
    #[inline]
    pub fn at<T: Real>(&self, r: Segment<T>, c: Segment<T>) -> [T; K] {
        let value = self.in_cell(&r, &c);
        if !T::DUAL {
            return value;
        }
        // On a breakpoint of an axis, the mean over the cells on either side of it.
        let mean = |a: [T; K], b: [T; K]| std::array::from_fn(|k| (a[k] + b[k]) * 0.5);
        let column_mean = |r: &Segment<T>| {
            let v = self.in_cell(r, &c);
            match self.cols.neighbour(&c) {
                Some(n) => mean(v, self.in_cell(r, &n)),
                None => v,
            }
        };
        let value = column_mean(&r);
        match self.rows.neighbour(&r) {
            Some(m) => mean(value, column_mean(&m)),
            None => value,
        }
    }

    #[inline(always)]
    fn in_cell<T: Real>(&self, r: &Segment<T>, c: &Segment<T>) -> [T; K] {
        let low = &self.values[r.index];
        let high = &self.values[r.index + 1];
        std::array::from_fn(|k| {
            let at_low = lerp(low[c.index][k], low[c.index + 1][k], c.frac);
            let at_high = lerp(high[c.index][k], high[c.index + 1][k], c.frac);
            lerp_between(at_low, at_high, r.frac)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: Axis = Axis::uniform(-10.0, 5.0, 4); // -10, -5, 0, 5
    const LINE: Table1<4> = Table1::new(X, [1.0, 3.0, 2.0, 6.0]);
    const UNEVEN: Axis = Axis::breakpoints(&[0.0, 1.0, 4.0]);
    const LINE_UNEVEN: Table1<3> = Table1::new(UNEVEN, [0.0, 2.0, -1.0]);
    // rows y = 0, 10, 20; columns x = -10, -5, 0, 5
    const PLANE: Table2<3, 4> = Table2::new(
        Axis::uniform(0.0, 10.0, 3),
        X,
        [
            [1.0, 3.0, 2.0, 6.0],
            [2.0, 5.0, 0.0, 4.0],
            [0.0, 1.0, 1.0, 8.0],
        ],
    );

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn grid_points_return_the_tabulated_values() {
        for (i, &v) in LINE.values().iter().enumerate() {
            assert_eq!(LINE.eval(-10.0 + 5.0 * i as f64), v);
        }
        for (i, &v) in LINE_UNEVEN.values().iter().enumerate() {
            assert_eq!(LINE_UNEVEN.eval([0.0, 1.0, 4.0][i]), v);
        }
        for r in 0..3 {
            for c in 0..4 {
                let (y, x) = (10.0 * r as f64, -10.0 + 5.0 * c as f64);
                assert_eq!(PLANE.eval(y, x), PLANE.values()[r][c], "at ({y}, {x})");
            }
        }
    }

    #[test]
    fn between_grid_points_interpolates_linearly() {
        assert!(close(LINE.eval(-8.0), 1.0 + 0.4 * 2.0));
        assert!(close(LINE.eval(-2.5), 2.5));
        assert!(close(LINE.eval(4.0), 2.0 + 0.8 * 4.0));
        assert!(close(LINE_UNEVEN.eval(0.25), 0.5));
        assert!(close(LINE_UNEVEN.eval(2.5), 0.5));
        // bilinear in a cell: rows 0..10 at 0.3, columns -5..0 at 0.6
        let low = 3.0 + 0.6 * (2.0 - 3.0);
        let high = 5.0 + 0.6 * (0.0 - 5.0);
        assert!(close(PLANE.eval(3.0, -2.0), low + 0.3 * (high - low)));
    }

    #[test]
    fn beyond_either_end_extrapolates_the_end_segment() {
        // below -10: slope of the first segment (3 - 1) / 5
        assert!(close(LINE.eval(-20.0), 1.0 - 2.0 * 2.0));
        // above 5: slope of the last segment (6 - 2) / 5
        assert!(close(LINE.eval(12.5), 6.0 + 1.5 * 4.0));
        assert!(close(LINE_UNEVEN.eval(-1.0), -2.0));
        assert!(close(LINE_UNEVEN.eval(7.0), -4.0));
    }

    #[test]
    fn two_input_table_extrapolates_both_ends_of_each_axis() {
        // columns below and above, on a grid row
        assert!(close(PLANE.eval(10.0, -15.0), 2.0 - (5.0 - 2.0)));
        assert!(close(PLANE.eval(10.0, 10.0), 4.0 + (4.0 - 0.0)));
        // rows below and above, on a grid column
        assert!(close(PLANE.eval(-5.0, 0.0), 2.0 - 0.5 * (0.0 - 2.0)));
        assert!(close(PLANE.eval(30.0, 5.0), 8.0 + (8.0 - 4.0)));
        // both at once (a corner): the corner cell (rows 10..20, columns 0..5) extended;
        // row 40 is 3 row-steps past row 10, column 12.5 is 2.5 column-steps past column 0.
        let at = |r: usize, c: usize| PLANE.values()[r][c];
        let (fr, fc) = (3.0, 2.5);
        let low = at(1, 2) + fc * (at(1, 3) - at(1, 2));
        let high = at(2, 2) + fc * (at(2, 3) - at(2, 2));
        let expected = low + fr * (high - low);
        assert!(close(PLANE.eval(40.0, 12.5), expected));
    }

    #[test]
    fn a_dual_number_gets_the_cells_slope_and_on_a_breakpoint_the_mean_of_both() {
        use num_dual::Dual64;
        let slope = |t: &Table1<4>, x: f64| t.eval(Dual64::from(x).derivative()).eps;
        assert!(close(slope(&LINE, -8.0), 2.0 / 5.0));
        assert!(close(slope(&LINE, -20.0), 2.0 / 5.0)); // extrapolated
        assert!(close(slope(&LINE, -5.0), 0.5 * (2.0 - 1.0) / 5.0)); // (0.4 + -0.2) / 2
        assert!(close(slope(&LINE, -10.0), 2.0 / 5.0)); // the first breakpoint: one side
        let uneven = |x: f64| LINE_UNEVEN.eval(Dual64::from(x).derivative());
        assert!(close(uneven(1.0).eps, 0.5 * (2.0 + -1.0)));
        assert_eq!(uneven(1.0).re, 2.0);
        // two inputs: the row slope on a column breakpoint is the mean of both columns' cells
        let d = PLANE.eval(Dual64::from(3.0).derivative(), Dual64::from(-5.0));
        let row_slope = |c: usize| (PLANE.values()[1][c] - PLANE.values()[0][c]) / 10.0;
        assert!(close(d.eps, row_slope(1)));
        let d = PLANE.eval(Dual64::from(3.0), Dual64::from(-5.0).derivative());
        let at = |c: usize| 0.7 * PLANE.values()[0][c] + 0.3 * PLANE.values()[1][c];
        assert!(close(
            d.eps,
            0.5 * ((at(1) - at(0)) + (at(2) - at(1))) / 5.0
        ));
        assert!(close(d.re, at(1)));
    }

    #[test]
    fn tables_side_by_side_give_each_tables_values_bit_for_bit() {
        use num_dual::Dual64;
        let lines = Tables1::zip([&LINE, &LINE]);
        let shifted = Table2::new(
            PLANE.rows,
            PLANE.cols,
            PLANE.values.map(|r| r.map(|v| 2.0 - v)),
        );
        let planes = Tables2::zip([&PLANE, &shifted]);
        for x in [-12.0, -10.0, -7.3, -5.0, 0.1, 5.0, 9.0] {
            assert_eq!(lines.at(X.locate(x)), [LINE.eval(x); 2]);
            for y in [-3.0, 0.0, 4.5, 10.0, 25.0] {
                let (r, c) = (PLANE.rows().locate(y), X.locate(x));
                assert_eq!(planes.at(r, c), [PLANE.eval(y, x), shifted.eval(y, x)]);
                let (dy, dx) = (Dual64::from(y).derivative(), Dual64::from(x));
                let [a, b] = planes.at(PLANE.rows().locate(dy), X.locate(dx));
                assert_eq!(
                    (a.eps, b.eps),
                    (PLANE.eval(dy, dx).eps, shifted.eval(dy, dx).eps)
                );
            }
        }
    }

    #[test]
    fn nan_input_gives_nan_not_a_panic() {
        assert!(LINE.eval(f64::NAN).is_nan());
        assert!(LINE_UNEVEN.eval(f64::NAN).is_nan());
        assert!(PLANE.eval(f64::NAN, 0.0).is_nan());
    }
}
