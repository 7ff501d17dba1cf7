//! T-norms, s-norms and hedges, as fuzzylite 6.0 computes them.

use super::{fmax, fmin, Tol};
use crate::model::{Hedge, SNorm, TNorm};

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
