//! Tolerant comparisons and fuzzylite's NaN-ignoring minimum and maximum.

use crate::model::Profile;

/// fuzzylite's tolerance for comparisons, used under the `fuzzylite6` profile.
pub const FUZZYLITE_TOLERANCE: f64 = 1e-6;

/// A profile's arithmetic: tolerant comparisons (`eq` is `a == b`, or closer than
/// `eps`, or both NaN), and whose formula a shape follows where MATLAB's and
/// fuzzylite's differ in the order of their operations.
#[derive(Debug, Clone, Copy)]
pub struct Tol {
    pub eps: f64,
    /// MATLAB's formulas (`profile matlab`): `sigmoid_product` multiplies its two
    /// sigmoids, where fuzzylite divides 1 by the product of their denominators.
    pub matlab: bool,
}

impl Tol {
    /// Comparisons within `eps`, fuzzylite's formulas.
    pub const fn new(eps: f64) -> Tol {
        Tol { eps, matlab: false }
    }

    /// A profile's: fuzzylite's 1e-6 under `fuzzylite6`, none under `exact` and
    /// `matlab` (MATLAB compares exactly), and MATLAB's formulas under `matlab`.
    pub fn of(profile: Profile) -> Tol {
        match profile {
            Profile::Fuzzylite6 => Tol::new(FUZZYLITE_TOLERANCE),
            Profile::Exact => Tol::new(0.0),
            Profile::Matlab => Tol {
                eps: 0.0,
                matlab: true,
            },
        }
    }

    #[inline]
    pub fn eq(self, a: f64, b: f64) -> bool {
        a == b || (a - b).abs() < self.eps || (a.is_nan() && b.is_nan())
    }
    #[inline]
    pub(crate) fn lt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a < b
    }
    #[inline]
    pub(crate) fn gt(self, a: f64, b: f64) -> bool {
        !self.eq(a, b) && a > b
    }
    /// `gt(x, 0.0)`, the trigger test of a degree, without branches: above 0 and not
    /// within the tolerance of it.
    #[inline]
    pub(crate) fn positive(self, x: f64) -> bool {
        (x > 0.0) & (x >= self.eps)
    }
    #[inline]
    pub(crate) fn le(self, a: f64, b: f64) -> bool {
        self.eq(a, b) || a < b
    }
    #[inline]
    pub(crate) fn ge(self, a: f64, b: f64) -> bool {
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

#[cfg(test)]
mod tests {
    use super::*;

    const F: Tol = Tol::new(1e-6);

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
        for t in [F, Tol::new(0.0)] {
            for &x in &values {
                assert_eq!(t.positive(x), t.gt(x, 0.0), "{x} under {}", t.eps);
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
}
