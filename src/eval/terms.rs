//! The evaluator's four-lane memberships: triangles, trapezoids and ramps of the prelude
//! computed four at a time, bit for bit as [`crate::fuzzy::membership`] computes them one by one.

use crate::fuzzy::{LaneShape, Tol};
use crate::plan::Lanes;

/// Four memberships at once (see [`Lanes`]): on each lane [`crate::fuzzy::membership`]'s comparisons
/// and arithmetic, chosen by selects instead of branches, so the same numbers. `x` is
/// each lane's signed input; the parameters are finite.
#[inline(always)]
pub(crate) fn lanes(l: &Lanes, x: [f64; 4], t: Tol) -> [f64; 4] {
    let x = F4(x);
    // `near` as one comparison: with no tolerance, only 0 is below the least
    // positive number, and the difference of two finite numbers is 0 only when equal.
    let t = F4([if t.eps > 0.0 {
        t.eps
    } else {
        f64::from_bits(1)
    }; 4]);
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
            x[k] = inputs[l.input[k].index()];
        }
        if l.shape == LaneShape::Ramp {
            for (x, s) in x.iter_mut().zip(&l.sign) {
                *x *= s;
            }
        }
        // The four slots are consecutive: one store.
        let at = l.out[0].index();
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
pub(crate) fn run_lanes(lanes: &[Lanes], inputs: &[f64], slots: &mut [f64], t: Tol, avx2: bool) {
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
pub(crate) fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fuzzy::membership;
    use crate::model::ShapeKind;

    const F: Tol = Tol::new(1e-6);

    /// The lanes give `membership`'s numbers bit for bit: near every parameter (within
    /// and just beyond the tolerance), at NaN and ±∞, for random triangles, trapezoids
    /// and both kinds of ramp, degenerate ones included, under both tolerances.
    #[test]
    fn lanes_are_membership_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
        let mut lanes_seen = [0usize; 3];
        for case in 0..4000 {
            let tol = if case % 2 == 0 { F } else { Tol::new(0.0) };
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
            let Some((lane, params, sign)) = LaneShape::of(shape, &p, h, tol) else {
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
                    input: [crate::plan::Id::new(0); 4],
                    out: [crate::plan::Slot(0); 4],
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
                        tol.eps,
                        x[k],
                        got[k],
                        want
                    );
                }
            }
        }
        assert!(lanes_seen.iter().all(|&n| n > 500), "{lanes_seen:?}");
    }
}
