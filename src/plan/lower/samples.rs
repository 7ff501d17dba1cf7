//! Each sampled output's tables: memberships at the sample points, and per term the
//! moments an exact defuzzifier reads by degree.

use std::ops::Range;

use super::Lowering;
use crate::fuzzy::{self, Tol};
use crate::model::*;
use crate::plan::*;

/// The most sample values a plan tabulates for one output.
const MAX_TABLE: usize = 1 << 18;

/// Sorts `row` over `range` (the samples `xs`) as [`MomentTerm`] says: its rows onto
/// [`Plan::sample_moments`] with running sums, its levels onto [`Plan::sample_levels`].
fn sorted_moments(plan: &mut Plan, xs: &[f64], row: &[f64], range: Range<usize>) -> MomentTerm {
    let mut order: Vec<usize> = range.collect();
    // Ascending memberships, so that each running sum adds small numbers first.
    order.sort_by(|&a, &b| row[a].total_cmp(&row[b]).then(a.cmp(&b)));
    let at = plan.sample_moments.len();
    let (mut sum, mut moment) = (0.0, 0.0);
    for &i in &order {
        plan.sample_moments.push(MomentRow {
            value: row[i],
            sum,
            moment,
            rest_x: 0.0,
        });
        sum += row[i];
        moment += xs[i] * row[i];
    }
    plan.sample_moments.push(MomentRow {
        value: f64::INFINITY,
        sum,
        moment,
        rest_x: 0.0,
    });
    // Σ x of the largest, summed from the largest down.
    let mut rest_x = 0.0;
    for (j, &i) in order.iter().enumerate().rev() {
        rest_x += xs[i];
        plan.sample_moments[at + j].rest_x = rest_x;
    }
    let len = order.len();
    let max = order.last().map_or(0.0, |&i| row[i]);
    let scale = if max > 0.0 { len as f64 / max } else { 0.0 };
    let levels = plan.sample_levels.len() as u32;
    let sorted = &plan.sample_moments[at..at + len];
    let mut j = 0;
    for b in 0..len {
        while j < len && ((sorted[j].value * scale) as usize) < b {
            j += 1;
        }
        plan.sample_levels.push(j as u32);
    }
    MomentTerm {
        rows: at as u32,
        levels,
        len: len as u32,
        scale,
        max,
        below_max: sorted.iter().take_while(|r| r.value < max).count() as u32,
    }
}

impl Lowering<'_> {
    /// Tabulates an output's memberships at its sample points when its defuzzifier
    /// samples them in order (centroid, the maxima), no term depends on the inputs and
    /// the profile is not `matlab`.
    pub(super) fn sample_table(&mut self, o: usize) {
        // MATLAB's points include both ends of the range: the evaluator samples them
        // itself (`FuzzySet::matlab`).
        if self.plan.profile == Profile::Matlab {
            return;
        }
        let out = &self.plan.outputs[o];
        let n = match out.defuzzifier {
            Some(Defuzzifier::Centroid {
                resolution: Some(n),
            })
            | Some(Defuzzifier::MeanOfMaximum {
                resolution: Some(n),
            })
            | Some(Defuzzifier::SmallestOfMaximum {
                resolution: Some(n),
            })
            | Some(Defuzzifier::LargestOfMaximum {
                resolution: Some(n),
            }) => n as usize,
            _ => return,
        };
        let terms = out.var.terms;
        let n_terms = terms.len();
        let (lo, hi) = (out.var.lo, out.var.hi);
        let parametric = terms.iter().all(|t| {
            !matches!(
                self.plan.terms[t].shape,
                ShapeKind::Linear | ShapeKind::Function
            )
        });
        if !parametric || n * terms.len() > MAX_TABLE || !(lo + hi).is_finite() {
            return;
        }
        let tol = Tol::of(self.plan.profile);
        let start = self.plan.sample_values.len() as u32;
        let dx = (hi - lo) / n as f64;
        // The sample points first, exactly as the defuzzifiers compute them.
        for i in 0..n {
            self.plan.sample_values.push(lo + (i as f64 + 0.5) * dx);
        }
        let supports = self.plan.sample_supports.len() as u32;
        for t in terms {
            let term = &self.plan.terms[t];
            let p = &self.plan.params[term.params.start as usize..term.params.end as usize];
            let row = self.plan.sample_values.len();
            for i in 0..n {
                // The sample point exactly as the defuzzifiers compute it.
                let x = lo + (i as f64 + 0.5) * dx;
                let v = fuzzy::membership(term.shape, p, term.height, x, tol);
                self.plan.sample_values.push(v);
            }
            // 0 is the identity of every s-norm over [0, 1] and absorbs in every t-norm
            // with a degree in (0, 1]: samples where the term is 0 change no aggregate.
            // (The evaluator covers every sample when a degree is outside (0, 1], and
            // the table's supports are whole when a membership is outside [0, 1].)
            let values = &self.plan.sample_values[row..];
            let first = values.iter().position(|v| *v != 0.0).unwrap_or(n);
            let last = values
                .iter()
                .rposition(|v| *v != 0.0)
                .map(|i| i + 1)
                .unwrap_or(first);
            self.plan.sample_supports.push(first as u32..last as u32);
        }
        let rows = &self.plan.sample_values[start as usize + n..];
        if rows.iter().any(|v| !(0.0..=1.0).contains(v)) {
            for s in &mut self.plan.sample_supports[supports as usize..] {
                *s = 0..n as u32;
            }
        }
        let moments = match out.defuzzifier {
            Some(Defuzzifier::Centroid { .. }) => self.sample_moments(start, n, n_terms, supports),
            _ => None,
        };
        self.plan.outputs[o].samples = Some(SampleTable {
            start,
            n: n as u32,
            supports,
            moments,
        });
    }

    /// The closed form of a tabulated centroid (see [`SampleMoments`]) of `terms` terms
    /// tabulated at `n` samples from `start`, when every membership is finite and not
    /// negative (the aggregate starts at 0) and there are at most 64 terms.
    pub(super) fn sample_moments(
        &mut self,
        start: u32,
        n: usize,
        terms: usize,
        supports: u32,
    ) -> Option<SampleMoments> {
        let plan = &mut self.plan;
        let start = start as usize;
        let table = start..start + (1 + terms) * n;
        let values = &plan.sample_values[table.start + n..table.end];
        if terms > 64 || values.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
            return None;
        }
        // The table and supports, copied so that the plan's arrays can grow meanwhile.
        let table: Vec<f64> = plan.sample_values[table].to_vec();
        let (xs, values) = table.split_at(n);
        let spans: Vec<(u32, u32)> = plan.sample_supports
            [supports as usize..supports as usize + terms]
            .iter()
            .map(|s| (s.start, s.end))
            .collect();
        let first_term = plan.sample_moment_terms.len() as u32;
        for (k, &(first, last)) in spans.iter().enumerate() {
            let row = &values[k * n..(k + 1) * n];
            let term = sorted_moments(plan, xs, row, first as usize..last as usize);
            plan.sample_moment_terms.push(term);
        }
        // Runs between consecutive support ends where two or more terms are not 0.
        let mut ends: Vec<u32> = spans
            .iter()
            .filter(|(a, b)| a < b)
            .flat_map(|&(a, b)| [a, b])
            .collect();
        ends.sort_unstable();
        ends.dedup();
        let first_overlap = plan.sample_overlaps.len();
        for w in ends.windows(2) {
            let (p, q) = (w[0], w[1]);
            let mask = spans
                .iter()
                .enumerate()
                .filter(|(_, &(a, b))| a <= p && q <= b)
                .fold(0u64, |m, (k, _)| m | 1 << k);
            if mask.count_ones() < 2 {
                continue;
            }
            let first_pair = plan.sample_pairs.len();
            if mask.count_ones() <= 4 {
                let ks: Vec<usize> = (0..terms).filter(|k| mask >> k & 1 == 1).collect();
                for (i, &k1) in ks.iter().enumerate() {
                    for &k2 in &ks[i + 1..] {
                        let (r1, r2) =
                            (&values[k1 * n..(k1 + 1) * n], &values[k2 * n..(k2 + 1) * n]);
                        let min: Vec<f64> = r1.iter().zip(r2).map(|(a, b)| a.min(*b)).collect();
                        let term = sorted_moments(plan, xs, &min, p as usize..q as usize);
                        plan.sample_moment_terms.push(term);
                        plan.sample_pairs.push(SamplePair {
                            mask: 1 << k1 | 1 << k2,
                            term: plan.sample_moment_terms.len() as u32 - 1,
                        });
                    }
                }
            }
            plan.sample_overlaps.push(Overlap {
                first: p,
                last: q,
                mask,
                pairs: Ids::since(first_pair, &plan.sample_pairs),
            });
        }
        Some(SampleMoments {
            terms: first_term,
            overlaps: Ids::since(first_overlap, &plan.sample_overlaps),
        })
    }
}
