//! Membership functions, their Tsukamoto inverses, and which of them are piecewise
//! linear, as fuzzylite 6.0 computes them (docs/fuzzylite6-semantics.md), or MATLAB
//! where its formula differs (`Tol::matlab`, docs/matlab-semantics.md).

use super::{fmin, Tol};
use crate::model::ShapeKind;

/// The membership of `x` in a parametric shape (not `linear`, `constant` or
/// `function`, which the evaluator computes from the variables' values).
#[inline]
pub fn membership(shape: ShapeKind, p: &[f64], h: f64, x: f64, t: Tol) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    match shape {
        ShapeKind::Triangle => {
            let (a, b, c) = (p[0], p[1], p[2]);
            if t.lt(x, a) || t.gt(x, c) {
                h * 0.0
            } else if t.eq(x, b) {
                h * 1.0
            } else if t.lt(x, b) {
                if a == f64::NEG_INFINITY {
                    h * 1.0
                } else {
                    h * (x - a) / (b - a)
                }
            } else if c == f64::INFINITY {
                h * 1.0
            } else {
                h * (c - x) / (c - b)
            }
        }
        ShapeKind::Trapezoid => {
            let (a, b, c, d) = (p[0], p[1], p[2], p[3]);
            if t.lt(x, a) || t.gt(x, d) {
                h * 0.0
            } else if t.lt(x, b) {
                if a == f64::NEG_INFINITY {
                    h * 1.0
                } else {
                    h * fmin(1.0, (x - a) / (b - a))
                }
            } else if t.le(x, c) {
                h * 1.0
            } else if t.lt(x, d) {
                if d == f64::INFINITY {
                    h * 1.0
                } else {
                    h * (d - x) / (d - c)
                }
            } else if d == f64::INFINITY {
                h * 1.0
            } else {
                h * 0.0
            }
        }
        ShapeKind::Rectangle => {
            if t.ge(x, p[0]) && t.le(x, p[1]) {
                h * 1.0
            } else {
                h * 0.0
            }
        }
        ShapeKind::Ramp => {
            let (s, e) = (p[0], p[1]);
            if t.eq(s, e) {
                h * 0.0
            } else if t.lt(s, e) {
                if t.le(x, s) {
                    h * 0.0
                } else if t.ge(x, e) {
                    h * 1.0
                } else {
                    h * (x - s) / (e - s)
                }
            } else if t.ge(x, s) {
                h * 0.0
            } else if t.le(x, e) {
                h * 1.0
            } else {
                h * (s - x) / (s - e)
            }
        }
        ShapeKind::Discrete => discrete(p, h, x, t),
        ShapeKind::Gaussian => h * ((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1])).exp(),
        ShapeKind::GaussianProduct => {
            let mut a = 1.0;
            let mut b = 1.0;
            if t.lt(x, p[0]) {
                a = ((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1])).exp();
            }
            if t.gt(x, p[2]) {
                b = ((-(x - p[2]) * (x - p[2])) / (2.0 * p[3] * p[3])).exp();
            }
            h * a * b
        }
        ShapeKind::Bell => h * (1.0 / (1.0 + ((x - p[0]) / p[1]).abs().powf(2.0 * p[2]))),
        ShapeKind::PiShape => {
            let (bl, tl, tr, br) = (p[0], p[1], p[2], p[3]);
            let s = if t.le(x, bl) {
                0.0
            } else if t.le(x, 0.5 * (bl + tl)) {
                2.0 * sq((x - bl) / (tl - bl))
            } else if t.lt(x, tl) {
                1.0 - 2.0 * sq((x - tl) / (tl - bl))
            } else {
                1.0
            };
            let z = if t.le(x, tr) {
                1.0
            } else if t.le(x, 0.5 * (tr + br)) {
                1.0 - 2.0 * sq((x - tr) / (br - tr))
            } else if t.lt(x, br) {
                2.0 * sq((x - br) / (br - tr))
            } else {
                0.0
            };
            h * s * z
        }
        ShapeKind::SShape => {
            let (s, e) = (p[0], p[1]);
            if t.le(x, s) {
                h * 0.0
            } else if t.le(x, 0.5 * (s + e)) {
                h * (2.0 * sq((x - s) / (e - s)))
            } else if t.lt(x, e) {
                h * (1.0 - 2.0 * sq((x - e) / (e - s)))
            } else {
                h * 1.0
            }
        }
        ShapeKind::ZShape => {
            let (s, e) = (p[0], p[1]);
            if t.le(x, s) {
                h * 1.0
            } else if t.le(x, 0.5 * (s + e)) {
                h * (1.0 - 2.0 * sq((x - s) / (e - s)))
            } else if t.lt(x, e) {
                h * (2.0 * sq((x - e) / (e - s)))
            } else {
                h * 0.0
            }
        }
        ShapeKind::Sigmoid => h * 1.0 / (1.0 + (-p[1] * (x - p[0])).exp()),
        ShapeKind::SigmoidDifference => {
            let a = 1.0 / (1.0 + (-p[1] * (x - p[0])).exp());
            let b = 1.0 / (1.0 + (-p[2] * (x - p[3])).exp());
            h * (a - b).abs()
        }
        ShapeKind::SigmoidProduct if t.matlab => {
            // MATLAB's psigmf: the product of the two sigmoids.
            let a = 1.0 / (1.0 + (-p[1] * (x - p[0])).exp());
            let b = 1.0 / (1.0 + (-p[2] * (x - p[3])).exp());
            h * (a * b)
        }
        ShapeKind::SigmoidProduct => {
            let a = 1.0 + (-p[1] * (x - p[0])).exp();
            let b = 1.0 + (-p[2] * (x - p[3])).exp();
            h * 1.0 / (a * b)
        }
        ShapeKind::Cosine => {
            let (c, w) = (p[0], p[1]);
            if t.lt(x, c - 0.5 * w) || t.gt(x, c + 0.5 * w) {
                h * 0.0
            } else {
                let pi = 4.0 * 1f64.atan();
                h * (0.5 * (1.0 + (2.0 / w * pi * (x - c)).cos()))
            }
        }
        ShapeKind::Concave => {
            let (i, e) = (p[0], p[1]);
            if t.le(i, e) {
                if t.lt(x, e) {
                    h * (e - i) / (2.0 * e - i - x)
                } else {
                    h * 1.0
                }
            } else if t.gt(x, e) {
                h * (i - e) / (i - 2.0 * e + x)
            } else {
                h * 1.0
            }
        }
        ShapeKind::Spike => h * (-(10.0 / p[1] * (x - p[0])).abs()).exp(),
        ShapeKind::Binary => {
            let (s, d) = (p[0], p[1]);
            if d > s && t.ge(x, s) || d < s && t.le(x, s) {
                h * 1.0
            } else {
                h * 0.0
            }
        }
        // The evaluator handles these; a plain call gives their value without inputs.
        ShapeKind::Constant => p[0],
        ShapeKind::Linear | ShapeKind::Function => f64::NAN,
    }
}

#[inline]
fn sq(v: f64) -> f64 {
    v * v
}

fn discrete(p: &[f64], h: f64, x: f64, t: Tol) -> f64 {
    let n = p.len() / 2;
    if n == 0 {
        return f64::NAN;
    }
    let (x0, y0) = (p[0], p[1]);
    let (xn, yn) = (p[2 * (n - 1)], p[2 * (n - 1) + 1]);
    if t.le(x, x0) {
        return h * y0;
    }
    if t.ge(x, xn) {
        return h * yn;
    }
    // lower_bound: the first point with x_i >= x.
    let lb = (0..n)
        .find(|&i| p[2 * i] >= x || p[2 * i].is_nan())
        .unwrap_or(n - 1);
    if t.eq(x, p[2 * lb]) {
        return h * p[2 * lb + 1];
    }
    // upper_bound: the first point with x_i > x.
    let ub = (0..n).find(|&i| p[2 * i] > x).unwrap_or(n - 1);
    let (xa, ya) = (p[2 * (lb - 1)], p[2 * (lb - 1) + 1]);
    let (xb, yb) = (p[2 * ub], p[2 * ub + 1]);
    h * ((yb - ya) / (xb - xa) * (x - xa) + ya)
}

/// The inverse a weighted defuzzifier uses for a monotonic term (Tsukamoto); other terms
/// give their membership of `w`.
pub fn tsukamoto(shape: ShapeKind, p: &[f64], h: f64, w: f64, lo: f64, hi: f64, t: Tol) -> f64 {
    match shape {
        ShapeKind::Ramp => (p[1] - p[0]) / (1.0 - 0.0) * (w - 0.0) + p[0],
        ShapeKind::SShape | ShapeKind::ZShape => {
            let (s, e) = (p[0], p[1]);
            let d = e - s;
            let (a, b) = if shape == ShapeKind::SShape {
                (
                    s + (0.5 * w * d * d).sqrt(),
                    e + (-0.5 * (w - 1.0) * d * d).sqrt(),
                )
            } else {
                (
                    s + (-0.5 * (w - 1.0) * d * d).sqrt(),
                    e + (0.5 * w * d * d).sqrt(),
                )
            };
            let ea = (w - membership(shape, p, h, a, t)).abs();
            let eb = (w - membership(shape, p, h, b, t)).abs();
            if ea < eb {
                a
            } else {
                b
            }
        }
        ShapeKind::Sigmoid => {
            let (i, slope) = (p[0], p[1]);
            if t.eq(w, 1.0) {
                if t.ge(slope, 0.0) {
                    hi
                } else {
                    lo
                }
            } else if t.eq(w, 0.0) {
                if t.ge(slope, 0.0) {
                    lo
                } else {
                    hi
                }
            } else {
                i + (1.0 / w - 1.0).ln() / (-slope)
            }
        }
        // fuzzylite 6.0 evaluates the term's own membership at w here; kept for equality.
        ShapeKind::Concave => (p[0] - p[1]) / membership(shape, p, h, w, t) + 2.0 * p[1] - p[0],
        _ => membership(shape, p, h, w, t),
    }
}

/// Whether a shape's positions are written from left to right, as its closed forms
/// (polylines, lanes) assume: a term out of order, which `profile fuzzylite6` accepts,
/// is evaluated by [`membership`] alone, formula by formula as fuzzylite does.
pub fn in_order(shape: ShapeKind, p: &[f64]) -> bool {
    match ordered_positions(shape) {
        0 => true,
        n => p.len() == n && p.is_sorted_by(|a, b| a <= b),
    }
}

/// How many of a shape's parameters are positions written from left to right (all of
/// them, from the first), or 0 for a shape that takes no such order.
pub fn ordered_positions(shape: ShapeKind) -> usize {
    match shape {
        ShapeKind::Triangle => 3,
        ShapeKind::Trapezoid | ShapeKind::PiShape => 4,
        ShapeKind::Rectangle => 2,
        _ => 0,
    }
}

/// Whether a shape is linear between its parameters (so exact integrals need no
/// quadrature).
pub fn is_piecewise_linear(shape: ShapeKind) -> bool {
    matches!(
        shape,
        ShapeKind::Triangle
            | ShapeKind::Trapezoid
            | ShapeKind::Rectangle
            | ShapeKind::Ramp
            | ShapeKind::Discrete
    )
}

/// The shapes the evaluator computes four at a time (a falling ramp as the rising ramp
/// of `-x`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum LaneShape {
    Triangle,
    Trapezoid,
    /// Rising: 0 up to the start, 1 from the end.
    Ramp,
}

impl LaneShape {
    /// A term's lane: its shape, parameters and sign, for a triangle, trapezoid or ramp
    /// with finite parameters and height (a ramp's ends apart under `tol`).
    pub fn of(
        shape: ShapeKind,
        p: &[f64],
        height: f64,
        tol: Tol,
    ) -> Option<(LaneShape, [f64; 4], f64)> {
        if !(height.is_finite() && p.iter().all(|v| v.is_finite()) && in_order(shape, p)) {
            return None;
        }
        match (shape, p.len()) {
            (ShapeKind::Triangle, 3) => Some((LaneShape::Triangle, [p[0], p[1], p[2], 0.0], 1.0)),
            (ShapeKind::Trapezoid, 4) => {
                Some((LaneShape::Trapezoid, [p[0], p[1], p[2], p[3]], 1.0))
            }
            (ShapeKind::Ramp, 2) if tol.lt(p[0], p[1]) => {
                Some((LaneShape::Ramp, [p[0], p[1], 0.0, 0.0], 1.0))
            }
            (ShapeKind::Ramp, 2) if tol.gt(p[0], p[1]) => {
                Some((LaneShape::Ramp, [-p[0], -p[1], 0.0, 0.0], -1.0))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)]
mod tests {
    use super::*;

    const F: Tol = Tol::new(1e-6);

    #[test]
    fn triangle_matches_fuzzylite_at_its_edges() {
        let p = [0.0, 0.5, 1.0];
        // Values fuzzylite 6.0 prints (docs/fuzzylite6-semantics.md).
        let table = [
            (-5e-7, -9.9999999999999995e-07),
            (1.0000005, -1.000000000139778e-06),
            (-1e-6, 0.0),
            (0.4999995, 1.0),
            (0.25, 0.5),
        ];
        for (x, want) in table {
            let got = membership(ShapeKind::Triangle, &p, 1.0, x, F);
            assert!((got - want).abs() <= 1e-15, "x={x}: {got} != {want}");
        }
        assert!(membership(ShapeKind::Triangle, &p, 1.0, f64::NAN, F).is_nan());
    }

    #[test]
    fn discrete_interpolates_like_fuzzylite() {
        let p = [0.0, 0.0, 1.0, 1.0, 1.0, 0.5, 2.0, 0.0];
        let table = [
            (1.0, 1.0),
            (0.9999995, 1.0),
            (1.0000005, 0.49999974999999997),
            (1.5, 0.25),
        ];
        for (x, want) in table {
            let got = membership(ShapeKind::Discrete, &p, 1.0, x, F);
            assert!((got - want).abs() <= 1e-15, "x={x}: {got} != {want}");
        }
    }

    #[test]
    fn s_shape_inverse_matches_fuzzylite() {
        let p = [0.0, 1.0];
        for (w, want) in [
            (0.3, 0.3872983346207417),
            (0.8, 0.63245553203367588),
            (0.0, 0.0),
            (1.0, 1.0),
        ] {
            let got = tsukamoto(ShapeKind::SShape, &p, 1.0, w, 0.0, 1.0, F);
            assert!((got - want).abs() <= 1e-15, "w={w}: {got} != {want}");
        }
    }
}
