//! The vocabulary and the maths every layer shares: tolerant comparisons, norms and
//! hedges, membership functions and their inverses, polylines and their moments. Below
//! `plan`, `eval`, `plot` and every back end; it imports nothing of theirs.

mod norms;
mod polyline;
mod shapes;
mod tol;

pub use norms::{hedge, snorm, tnorm};
pub use polyline::{clipped_moments, moments_at, piece_moments, unclipped_moments};
pub use shapes::{
    in_order, is_piecewise_linear, membership, ordered_positions, tsukamoto, LaneShape,
};
pub use tol::{fmax, fmin, Tol, FUZZYLITE_TOLERANCE};

/// The middle of a range, as MATLAB computes it: what `profile matlab` gives an output
/// no rule fires.
#[inline]
pub fn midpoint(lo: f64, hi: f64) -> f64 {
    (lo + hi) / 2.0
}
