//! Closed-form centroids of dense outputs (see docs/evaluator.md): tabulated ones from
//! their terms' sorted sums, exact ones from their terms' pairs.

use crate::fuzzy::moments_at;
use crate::plan::{Ids, MomentRow, MomentTerm, Plan, PlanTerm, SampleMoments, SampleTable};

/// An exact centroid under maximum aggregation and minimum implication of one entry per
/// term in `live` (bit `k`: the output's term `k`) of degree `degrees[k]`, from
/// [`crate::plan::TermPairs`]. None where three entries may overlap, or a degree is not
/// finite or not above 0.
#[inline(never)]
pub(crate) fn pair_centroid(
    plan: &Plan,
    terms: Ids<PlanTerm>,
    pairs: &crate::plan::TermPairs,
    (degrees, live): (&[f64], u64),
    (lo, hi): (f64, f64),
) -> Option<f64> {
    // One entry overlaps none.
    let single = live & (live - 1) == 0;
    let triples = &plan.term_triples[pairs.triples];
    // A triple within `live`: every bit outside `live` is outside it.
    if !single && triples.iter().any(|&t| live | !t == u64::MAX) {
        return None;
    }
    let poly = |r: &std::ops::Range<u32>| &plan.polylines[r.start as usize..r.end as usize];
    let (mut area, mut first) = (0.0, 0.0);
    for (k, d) in live_entries(degrees, live) {
        if !closed_degree(d) {
            return None;
        }
        let src = poly(plan.terms[terms.nth(k)].polyline.as_ref()?);
        let full = plan.term_unclipped[pairs.unclipped.nth(k)];
        let (a, f) = moments_at(src, d, full, lo, hi);
        area += a;
        first += f;
    }
    let pairs = if single {
        &[][..]
    } else {
        &plan.term_pairs[pairs.pairs]
    };
    for p in pairs {
        if p.mask & live != p.mask {
            continue;
        }
        let (k1, k2) = (p.mask.trailing_zeros(), 63 - p.mask.leading_zeros());
        let (d1, d2) = (degrees[k1 as usize], degrees[k2 as usize]);
        let (a, f) = moments_at(poly(&p.polyline), d1.min(d2), p.unclipped, lo, hi);
        area -= a;
        first -= f;
    }
    Some(first / area)
}

/// The entries of `live` (bit `k`: the output's term `k`) with their degrees, in term
/// order.
#[inline(always)]
fn live_entries(degrees: &[f64], live: u64) -> impl Iterator<Item = (usize, f64)> + '_ {
    let mut bits = live;
    std::iter::from_fn(move || {
        let k = (bits != 0).then(|| bits.trailing_zeros() as usize)?;
        bits &= bits - 1;
        Some((k, degrees[k]))
    })
}

/// Whether a closed form applies to an entry's degree: finite and above 0.
#[inline(always)]
fn closed_degree(d: f64) -> bool {
    d > 0.0 && d < f64::INFINITY
}

/// A tabulated centroid under maximum aggregation, from its terms' sorted sums (see
/// [`SampleMoments`]), of one entry per term in `live` (bit `k`: the output's term `k`)
/// of degree `degrees[k]`, implied by minimum, or by product where `PRODUCT`: each
/// entry's clipped sums in one search, less what overlapping entries count twice. None
/// where a degree is not finite or not above 0.
pub(crate) fn closed_centroid<const PRODUCT: bool>(
    plan: &Plan,
    table: &SampleTable,
    m: &SampleMoments,
    degrees: &[f64],
    live: u64,
) -> Option<f64> {
    // The implied membership of entry `k` at a tabulated membership `y`.
    let implied = |y: f64, d: f64| {
        if PRODUCT {
            y * d
        } else if y < d {
            y
        } else {
            d
        }
    };
    // In term order: the numbers do not depend on which rule fired first.
    let (mut area, mut first) = (0.0, 0.0);
    for (k, d) in live_entries(degrees, live) {
        if !closed_degree(d) {
            return None;
        }
        let t = &plan.sample_moment_terms[m.terms as usize + k];
        if PRODUCT {
            let r = plan.sample_moments[(t.rows + t.len) as usize];
            area += d * r.sum;
            first += d * r.moment;
        } else {
            let (sum, moment) = clipped_sums(plan, t, d);
            area += sum;
            first += moment;
        }
    }
    let n = table.n as usize;
    let xs = &plan.sample_values[table.start as usize..table.start as usize + n];
    let row = |k: usize| {
        let at = table.start as usize + (1 + k) * n;
        &plan.sample_values[at..at + n]
    };
    let (mut over, mut over_x) = (0.0, 0.0);
    // One entry overlaps none.
    let runs = if live & (live - 1) == 0 {
        &[][..]
    } else {
        &plan.sample_overlaps[m.overlaps]
    };
    for o in runs {
        let both = o.mask & live;
        if both.count_ones() < 2 {
            continue;
        }
        let (p, q) = (o.first as usize, o.last as usize);
        let k1 = both.trailing_zeros() as usize;
        let rest = both & (both - 1);
        if rest.count_ones() == 1 {
            // Two entries: the sum counts the smaller once too many.
            let k2 = rest.trailing_zeros() as usize;
            let (d1, d2) = (degrees[k1], degrees[k2]);
            // Under minimum implication, from the pair's sorted minimum if the plan has it.
            let pairs = &plan.sample_pairs[o.pairs];
            let pair = pairs.iter().find(|p| p.mask == both).filter(|_| !PRODUCT);
            if let Some(pair) = pair {
                // The pair's minimum clipped at the lower degree.
                let t = &plan.sample_moment_terms[pair.term as usize];
                let (sum, moment) = clipped_sums(plan, t, if d1 < d2 { d1 } else { d2 });
                over += sum;
                over_x += moment;
                continue;
            }
            // Plain comparisons, which vectorize: no value here is NaN.
            let min = |a: f64, b: f64| if a < b { a } else { b };
            for ((&x, &y1), &y2) in xs[p..q].iter().zip(&row(k1)[p..q]).zip(&row(k2)[p..q]) {
                let extra = min(implied(y1, d1), implied(y2, d2));
                over += extra;
                over_x += x * extra;
            }
        } else {
            for (i, &x) in xs.iter().enumerate().take(q).skip(p) {
                let (mut sum, mut max) = (0.0, 0.0f64);
                let mut bits = both;
                while bits != 0 {
                    let k = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    let v = implied(row(k)[i], degrees[k]);
                    sum += v;
                    max = max.max(v);
                }
                over += sum - max;
                over_x += x * (sum - max);
            }
        }
    }
    Some((first - over_x) / (area - over))
}

/// A sorted support's sums (see [`SampleMoments`]) clipped at `d`, which is above 0:
/// Σ min(y, d) and Σ x min(y, d).
#[inline(always)]
fn clipped_sums(plan: &Plan, t: &MomentTerm, d: f64) -> (f64, f64) {
    let rows = &plan.sample_moments[t.rows as usize..=(t.rows + t.len) as usize];
    let j = count_below(t, rows, &plan.sample_levels, d);
    let r = rows[j];
    (
        r.sum + d * f64::from(t.len - j as u32),
        r.moment + d * r.rest_x,
    )
}

/// How many of a term's sorted memberships (`rows`, see [`MomentTerm`]) are below `d`,
/// which is above 0: from its level, a scan of the few in the same level.
#[inline]
fn count_below(t: &MomentTerm, rows: &[MomentRow], levels: &[u32], d: f64) -> usize {
    if d >= t.max {
        return if d > t.max { t.len } else { t.below_max } as usize;
    }
    let level = ((d * t.scale) as u32).min(t.len - 1) as usize;
    let mut j = levels[t.levels as usize + level] as usize;
    // The last row's +∞ ends the scan.
    while rows[j].value < d {
        j += 1;
    }
    j
}
