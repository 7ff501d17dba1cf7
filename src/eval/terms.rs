//! Membership functions, hedges and norms, as fuzzylite 6.0 computes them
//! (docs/fuzzylite6-semantics.md), with its comparison tolerance as a parameter: 1e-6
//! under the `fuzzylite6` profile, 0 (exact comparisons) under `exact`.

use crate::model::{Hedge, Profile, SNorm, ShapeKind, TNorm};
use crate::plan::{LaneShape, Lanes};

/// Tolerant comparisons: `eq` is `a == b`, or closer than `tol`, or both NaN.
#[derive(Debug, Clone, Copy)]
pub struct Tol(pub f64);

impl Tol {
    /// The tolerance of a profile: fuzzylite's 1e-6 under `fuzzylite6`, none under
    /// `exact`.
    pub fn of(profile: Profile) -> Tol {
        Tol(match profile {
            Profile::Fuzzylite6 => super::FUZZYLITE_TOLERANCE,
            Profile::Exact => 0.0,
        })
    }

    #[inline]
    pub fn eq(self, a: f64, b: f64) -> bool {
        a == b || (a - b).abs() < self.0 || (a.is_nan() && b.is_nan())
    }
    #[inline]
    pub fn lt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a < b
    }
    #[inline]
    pub fn gt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a > b
    }
    /// `gt(x, 0.0)`, the trigger test of a degree, without branches: above 0 and not
    /// within the tolerance of it.
    #[inline]
    pub fn positive(self, x: f64) -> bool {
        (x > 0.0) & (x >= self.0)
    }
    #[inline]
    pub fn le(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a < b
    }
    #[inline]
    pub fn ge(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a > b
    }
}

/// fuzzylite's NaN-ignoring minimum, written as two selects so that it compiles
/// without branches: `a < b` is false when either is NaN, which leaves `b`, and a NaN `b`
/// gives way to `a`.
#[inline]
pub fn fmin(a: f64, b: f64) -> f64 {
    let m = if a < b { a } else { b };
    if b.is_nan() {
        a
    } else {
        m
    }
}

/// fuzzylite's NaN-ignoring maximum, as [`fmin`].
#[inline]
pub fn fmax(a: f64, b: f64) -> f64 {
    let m = if a > b { a } else { b };
    if b.is_nan() {
        a
    } else {
        m
    }
}

#[inline]
pub fn tnorm(n: TNorm, a: f64, b: f64, t: Tol) -> f64 {
    match n {
        TNorm::Minimum => fmin(a, b),
        TNorm::AlgebraicProduct => a * b,
        TNorm::BoundedDifference => fmax(0.0, a + b - 1.0),
        TNorm::DrasticProduct => {
            if t.eq(fmax(a, b), 1.0) {
                fmin(a, b)
            } else {
                0.0
            }
        }
        TNorm::EinsteinProduct => (a * b) / (2.0 - (a + b - a * b)),
        TNorm::HamacherProduct => {
            if t.eq(a + b, 0.0) {
                0.0
            } else {
                (a * b) / (a + b - a * b)
            }
        }
        TNorm::NilpotentMinimum => {
            if t.gt(a + b, 1.0) {
                fmin(a, b)
            } else {
                0.0
            }
        }
    }
}

#[inline]
pub fn snorm(n: SNorm, a: f64, b: f64, t: Tol) -> f64 {
    match n {
        SNorm::Maximum => fmax(a, b),
        SNorm::AlgebraicSum => a + b - (a * b),
        SNorm::BoundedSum => fmin(1.0, a + b),
        SNorm::DrasticSum => {
            if t.eq(fmin(a, b), 0.0) {
                fmax(a, b)
            } else {
                1.0
            }
        }
        SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
        SNorm::HamacherSum => {
            if t.eq(a * b, 1.0) {
                1.0
            } else {
                (a + b - 2.0 * a * b) / (1.0 - a * b)
            }
        }
        SNorm::NilpotentMaximum => {
            if t.lt(a + b, 1.0) {
                fmax(a, b)
            } else {
                1.0
            }
        }
        SNorm::NormalizedSum => (a + b) / fmax(1.0, a + b),
        SNorm::UnboundedSum => a + b,
    }
}

#[inline]
pub fn hedge(h: Hedge, x: f64, t: Tol) -> f64 {
    match h {
        Hedge::Not => 1.0 - x,
        Hedge::Very => x * x,
        Hedge::Somewhat => x.sqrt(),
        Hedge::Extremely => {
            if t.le(x, 0.5) {
                2.0 * x * x
            } else {
                1.0 - 2.0 * (1.0 - x) * (1.0 - x)
            }
        }
        Hedge::Seldom => {
            if t.le(x, 0.5) {
                (0.5 * x).sqrt()
            } else {
                1.0 - (0.5 * (1.0 - x)).sqrt()
            }
        }
        Hedge::Any => 1.0,
    }
}

/// Four memberships at once (see [`Lanes`]): on each lane [`membership`]'s comparisons
/// and arithmetic, chosen by selects instead of branches, so the same numbers. `x` is
/// each lane's signed input; the parameters are finite.
#[inline(always)]
pub fn lanes(l: &Lanes, x: [f64; 4], t: Tol) -> [f64; 4] {
    let x = F4(x);
    // `near` as one comparison: with no tolerance, only 0 is below the least
    // positive number, and the difference of two finite numbers is 0 only when equal.
    let t = F4([if t.0 > 0.0 { t.0 } else { f64::from_bits(1) }; 4]);
    let p = |i: usize| F4(l.params[i]);
    let h = F4(l.height);
    let v = match l.shape {
        LaneShape::Triangle => triangle_lanes(x, [p(0), p(1), p(2)], h, t),
        LaneShape::Trapezoid => trapezoid_lanes(x, [p(0), p(1), p(2), p(3)], h, t),
        LaneShape::Ramp => ramp_lanes(x, [p(0), p(1)], h, t),
    };
    F4::select(x.is_nan(), F4([f64::NAN; 4]), v).0
}

/// `Tol::eq` for an x that is not NaN and a finite parameter, `t` above 0: `x == v`
/// implies `|x - v| < t`.
#[inline(always)]
fn near(x: F4, v: F4, t: F4) -> M4 {
    (x - v).abs().lt(t)
}

#[inline(always)]
fn triangle_lanes(x: F4, [a, b, c]: [F4; 3], h: F4, t: F4) -> F4 {
    let outside = (!near(x, a, t) & x.lt(a)) | (!near(x, c, t) & c.lt(x));
    // One division: the rising or the falling side's, as `membership` computes it.
    let rising = x.lt(b);
    let num = F4::select(rising, h * (x - a), h * (c - x));
    let den = F4::select(rising, b - a, c - b);
    let v = F4::select(near(x, b, t), h, num / den);
    F4::select(outside, h * F4([0.0; 4]), v)
}

#[inline(always)]
fn trapezoid_lanes(x: F4, [a, b, c, d]: [F4; 4], h: F4, t: F4) -> F4 {
    let outside = (!near(x, a, t) & x.lt(a)) | (!near(x, d, t) & d.lt(x));
    // One division: the rising side's ratio, or the falling side's value.
    let rising = !near(x, b, t) & x.lt(b);
    let num = F4::select(rising, x - a, h * (d - x));
    let den = F4::select(rising, b - a, d - c);
    let q = num / den;
    let one = F4([1.0; 4]);
    let zero = h * F4([0.0; 4]);
    let rise = h * F4::select(q.lt(one), q, one);
    let v = F4::select(!near(x, d, t) & x.lt(d), q, zero);
    let v = F4::select(near(x, c, t) | x.lt(c), h, v);
    let v = F4::select(rising, rise, v);
    F4::select(outside, zero, v)
}

#[inline(always)]
fn ramp_lanes(x: F4, [s, e]: [F4; 2], h: F4, t: F4) -> F4 {
    let v = h * (x - s) / (e - s);
    let v = F4::select(near(x, e, t) | e.lt(x), h, v);
    F4::select(near(x, s, t) | x.lt(s), h * F4([0.0; 4]), v)
}

/// Four f64 lanes, each operation written lane by lane so that it compiles to one
/// vector instruction.
#[derive(Clone, Copy)]
struct F4([f64; 4]);

/// Four lane masks: all ones or all zeros.
#[derive(Clone, Copy)]
struct M4([u64; 4]);

impl F4 {
    #[inline(always)]
    fn zip(self, o: F4, f: impl Fn(f64, f64) -> f64) -> F4 {
        F4([
            f(self.0[0], o.0[0]),
            f(self.0[1], o.0[1]),
            f(self.0[2], o.0[2]),
            f(self.0[3], o.0[3]),
        ])
    }
    #[inline(always)]
    fn test(self, o: F4, f: impl Fn(f64, f64) -> bool) -> M4 {
        let m = |k: usize| if f(self.0[k], o.0[k]) { u64::MAX } else { 0 };
        M4([m(0), m(1), m(2), m(3)])
    }
    #[inline(always)]
    fn lt(self, o: F4) -> M4 {
        self.test(o, |a, b| a < b)
    }
    #[inline(always)]
    fn is_nan(self) -> M4 {
        self.test(self, |a, b| a != b)
    }
    #[inline(always)]
    fn abs(self) -> F4 {
        F4(self.0.map(f64::abs))
    }
    /// `a` where the mask is set, else `b`.
    #[inline(always)]
    fn select(m: M4, a: F4, b: F4) -> F4 {
        let s =
            |k: usize| f64::from_bits((m.0[k] & a.0[k].to_bits()) | (!m.0[k] & b.0[k].to_bits()));
        F4([s(0), s(1), s(2), s(3)])
    }
}

impl std::ops::Sub for F4 {
    type Output = F4;
    #[inline(always)]
    fn sub(self, o: F4) -> F4 {
        self.zip(o, |a, b| a - b)
    }
}

impl std::ops::Mul for F4 {
    type Output = F4;
    #[inline(always)]
    fn mul(self, o: F4) -> F4 {
        self.zip(o, |a, b| a * b)
    }
}

impl std::ops::Div for F4 {
    type Output = F4;
    #[inline(always)]
    fn div(self, o: F4) -> F4 {
        self.zip(o, |a, b| a / b)
    }
}

impl std::ops::BitAnd for M4 {
    type Output = M4;
    #[inline(always)]
    fn bitand(self, o: M4) -> M4 {
        M4([0, 1, 2, 3].map(|k| self.0[k] & o.0[k]))
    }
}

impl std::ops::BitOr for M4 {
    type Output = M4;
    #[inline(always)]
    fn bitor(self, o: M4) -> M4 {
        M4([0, 1, 2, 3].map(|k| self.0[k] | o.0[k]))
    }
}

impl std::ops::Not for M4 {
    type Output = M4;
    #[inline(always)]
    fn not(self) -> M4 {
        M4(self.0.map(|m| !m))
    }
}

/// Runs the prelude's lanes: every lane's membership into its slot.
#[inline(always)]
fn run_lanes_inline(lanes: &[Lanes], inputs: &[f64], slots: &mut [f64], t: Tol) {
    for l in lanes {
        let mut x = [0.0; 4];
        for k in 0..4 {
            x[k] = inputs[l.input[k] as usize];
        }
        if l.shape == LaneShape::Ramp {
            for (x, s) in x.iter_mut().zip(&l.sign) {
                *x *= s;
            }
        }
        // The four slots are consecutive: one store.
        let at = l.out[0] as usize;
        slots[at..at + 4].copy_from_slice(&self::lanes(l, x, t));
    }
}

/// [`run_lanes_inline`] compiled for AVX2: the same operations, so the same numbers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn run_lanes_avx2(lanes: &[Lanes], inputs: &[f64], slots: &mut [f64], t: Tol) {
    run_lanes_inline(lanes, inputs, slots, t)
}

/// Runs the prelude's lanes, four wide where the processor has AVX2 (`avx2`, from
/// [`has_avx2`]).
pub fn run_lanes(lanes: &[Lanes], inputs: &[f64], slots: &mut [f64], t: Tol, avx2: bool) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: the caller found AVX2 with `has_avx2`.
        return unsafe { run_lanes_avx2(lanes, inputs, slots, t) };
    }
    let _ = avx2;
    run_lanes_inline(lanes, inputs, slots, t)
}

/// Whether the processor running this has AVX2 (the sample loops and the prelude's
/// lanes then run 4 wide).
pub fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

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

#[cfg(test)]
#[allow(clippy::excessive_precision)]
mod tests {
    use super::*;

    const F: Tol = Tol(1e-6);

    /// The branchless forms are fuzzylite's: `positive` is `gt(x, 0)` under both
    /// tolerances, and `fmin`/`fmax` ignore a NaN on either side.
    #[test]
    fn branchless_comparisons_are_the_plain_ones() {
        let values = [
            f64::NAN,
            f64::NEG_INFINITY,
            -1.0,
            -1e-7,
            -0.0,
            0.0,
            5e-324,
            1e-7,
            1e-6,
            1.0000001e-6,
            0.5,
            1.0,
            f64::INFINITY,
        ];
        for t in [F, Tol(0.0)] {
            for &x in &values {
                assert_eq!(t.positive(x), t.gt(x, 0.0), "{x} under {}", t.0);
            }
        }
        let (reference_min, reference_max) = (
            |a: f64, b: f64| {
                if a.is_nan() {
                    b
                } else if b.is_nan() || a < b {
                    a
                } else {
                    b
                }
            },
            |a: f64, b: f64| {
                if a.is_nan() {
                    b
                } else if b.is_nan() || a > b {
                    a
                } else {
                    b
                }
            },
        );
        for &a in &values {
            for &b in &values {
                for (got, want) in [
                    (fmin(a, b), reference_min(a, b)),
                    (fmax(a, b), reference_max(a, b)),
                ] {
                    assert!(
                        got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                        "{a} {b}"
                    );
                }
            }
        }
    }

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

    /// The lanes give `membership`'s numbers bit for bit: near every parameter (within
    /// and just beyond the tolerance), at NaN and ±∞, for random triangles, trapezoids
    /// and both kinds of ramp, degenerate ones included, under both tolerances.
    #[test]
    fn lanes_are_membership_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
        let mut lanes_seen = [0usize; 3];
        for case in 0..4000 {
            let tol = if case % 2 == 0 { F } else { Tol(0.0) };
            let shape = [ShapeKind::Triangle, ShapeKind::Trapezoid, ShapeKind::Ramp][case % 3];
            let n = match shape {
                ShapeKind::Triangle => 3,
                ShapeKind::Trapezoid => 4,
                _ => 2,
            };
            let mut p: Vec<f64> = (0..n).map(|_| rng.random_range(-2.0..2.0)).collect();
            if shape != ShapeKind::Ramp {
                p.sort_by(f64::total_cmp);
            }
            // Degenerate shapes: equal neighbours, or ends within the tolerance.
            match rng.random_range(0..6) {
                0 => p[1] = p[0],
                1 => p[n - 1] = p[n - 2],
                2 => p[1] = p[0] + 5e-7,
                _ => {}
            }
            let h = [1.0, 0.5, -0.7, 2.0][rng.random_range(0..4)];
            let Some((lane, params, sign)) = Lanes::lane(shape, &p, h, tol) else {
                continue;
            };
            lanes_seen[lane as usize] += 1;
            let mut xs = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0];
            for &v in &p {
                for d in [0.0, 5e-7, -5e-7, 1e-6, -1e-6, 2e-6, -2e-6, 1e-12, -1e-12] {
                    xs.push(v + d);
                }
            }
            xs.extend((0..8).map(|_| rng.random_range(-3.0..3.0)));
            for chunk in xs.chunks(4) {
                let l = Lanes {
                    shape: lane,
                    len: 4,
                    input: [0; 4],
                    out: [0; 4],
                    params: [0, 1, 2, 3].map(|i| [params[i]; 4]),
                    height: [h; 4],
                    sign: [sign; 4],
                };
                let x: [f64; 4] = [0, 1, 2, 3].map(|k| chunk[k.min(chunk.len() - 1)]);
                let got = lanes(&l, x.map(|x| x * sign), tol);
                for k in 0..4 {
                    let want = membership(shape, &p, h, x[k], tol);
                    assert!(
                        got[k].to_bits() == want.to_bits() || (got[k].is_nan() && want.is_nan()),
                        "{shape:?} {p:?} h={h} tol={} at x={}: lanes {}, membership {}",
                        tol.0,
                        x[k],
                        got[k],
                        want
                    );
                }
            }
        }
        assert!(lanes_seen.iter().all(|&n| n > 500), "{lanes_seen:?}");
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
