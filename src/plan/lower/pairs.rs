//! Term polylines, and where two terms of an output overlap, the polyline of their
//! minimum and its moments: what an exact centroid of overlapping terms subtracts.

use super::Lowering;
use crate::fuzzy;
use crate::model::*;
use crate::plan::*;

/// A polyline's value just left of `x` (`left`) or just right of it, with a term's
/// conventions: constant beyond its ends, two vertices at one x for a jump.
fn polyline_at(v: &[[f64; 2]], x: f64, left: bool) -> f64 {
    let (first, last) = (v[0], v[v.len() - 1]);
    if (left && x <= first[0]) || (!left && x < first[0]) {
        return first[1];
    }
    if (left && x > last[0]) || (!left && x >= last[0]) {
        return last[1];
    }
    // The segment (u, w) holding x: for the left limit the first vertex at or after x
    // ends it, for the right one the last vertex at or before x starts it.
    let j = if left {
        v.iter().position(|p| p[0] >= x).expect("x is within")
    } else {
        v.iter().rposition(|p| p[0] <= x).expect("x is within") + 1
    };
    let (u, w) = (v[j - 1], v[j]);
    if w[0] == x {
        w[1]
    } else if u[0] == x {
        u[1]
    } else {
        u[1] + (w[1] - u[1]) * ((x - u[0]) / (w[0] - u[0]))
    }
}

/// The polyline of `min(f, g)` for two term polylines: their vertices' x, and where
/// they cross between.
fn pair_minimum(f: &[[f64; 2]], g: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut xs: Vec<f64> = f.iter().chain(g).map(|p| p[0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let at = |x: f64, left: bool| (polyline_at(f, x, left), polyline_at(g, x, left));
    let min = |(a, b): (f64, f64)| a.min(b);
    let mut v = vec![[xs[0], min(at(xs[0], true))]];
    for (i, &x) in xs.iter().enumerate() {
        let right = at(x, false);
        if min(right) != v[v.len() - 1][1] {
            v.push([x, min(right)]);
        }
        if let Some(&y) = xs.get(i + 1) {
            let end = at(y, true);
            let (da, db) = (right.0 - right.1, end.0 - end.1);
            if da * db < 0.0 {
                let t = da / (da - db);
                v.push([x + t * (y - x), right.0 + t * (end.0 - right.0)]);
            }
            v.push([y, min(end)]);
        }
    }
    v
}

impl Lowering<'_> {
    /// The overlaps of output `o`'s terms, for an exact centroid under maximum
    /// aggregation of at most 64 terms, all piecewise linear, none below 0.
    pub(super) fn term_pairs(&mut self, o: usize) -> Option<TermPairs> {
        let plan = &mut self.plan;
        let out = &plan.outputs[o];
        let exact = out.defuzzifier == Some(Defuzzifier::Centroid { resolution: None });
        if !(exact && out.aggregation == Some(SNorm::Maximum) && out.var.terms.len() <= 64) {
            return None;
        }
        let mut lines = Vec::new();
        for t in out.var.terms {
            let r = plan.terms[t].polyline.clone()?;
            let v = plan.polylines[r.start as usize..r.end as usize].to_vec();
            if v.iter().any(|p| !(p[1] >= 0.0 && p[1].is_finite())) {
                return None;
            }
            lines.push(v);
        }
        let (lo, hi) = (out.var.lo, out.var.hi);
        let unclipped = |v: &[[f64; 2]]| fuzzy::unclipped_moments(v, lo, hi);
        let first_unclipped = plan.term_unclipped.len();
        plan.term_unclipped
            .extend(lines.iter().map(|v| unclipped(v)));
        let first_pair = plan.term_pairs.len();
        for k1 in 0..lines.len() {
            for k2 in k1 + 1..lines.len() {
                let v = pair_minimum(&lines[k1], &lines[k2]);
                if v.iter().all(|p| p[1] <= 0.0) {
                    continue;
                }
                let start = plan.polylines.len() as u32;
                let full = unclipped(&v);
                plan.polylines.extend(v);
                plan.term_pairs.push(TermPair {
                    mask: 1 << k1 | 1 << k2,
                    polyline: start..plan.polylines.len() as u32,
                    unclipped: full,
                });
            }
        }
        let pairs: Vec<u64> = plan.term_pairs[first_pair..]
            .iter()
            .map(|p| p.mask)
            .collect();
        let mut triples = Vec::new();
        for (i, &a) in pairs.iter().enumerate() {
            for &b in &pairs[i + 1..] {
                let m = a | b;
                if m.count_ones() == 3 && pairs.contains(&(m & !(a & b))) {
                    triples.push(m);
                }
            }
        }
        triples.sort_unstable();
        triples.dedup();
        let first_triple = plan.term_triples.len();
        plan.term_triples.extend(triples);
        Some(TermPairs {
            pairs: Ids::since(first_pair, &plan.term_pairs),
            triples: Ids::since(first_triple, &plan.term_triples),
            unclipped: Ids::since(first_unclipped, &plan.term_unclipped),
        })
    }

    /// The vertices of a piecewise-linear term with finite parameters.
    pub(super) fn polyline(&mut self, t: Id<PlanTerm>) {
        let term = &self.plan.terms[t];
        let p = &self.plan.params[term.params.start as usize..term.params.end as usize];
        let h = term.height;
        if p.iter().any(|v| !v.is_finite()) || !crate::fuzzy::in_order(term.shape, p) {
            return;
        }
        let v: Vec<[f64; 2]> = match term.shape {
            ShapeKind::Triangle => vec![[p[0], 0.0], [p[1], h], [p[2], 0.0]],
            ShapeKind::Trapezoid => vec![[p[0], 0.0], [p[1], h], [p[2], h], [p[3], 0.0]],
            ShapeKind::Rectangle => vec![[p[0], 0.0], [p[0], h], [p[1], h], [p[1], 0.0]],
            ShapeKind::Ramp if p[0] < p[1] => vec![[p[0], 0.0], [p[1], h]],
            ShapeKind::Ramp if p[0] > p[1] => vec![[p[1], h], [p[0], 0.0]],
            ShapeKind::Discrete if p.chunks(2).is_sorted_by(|a, b| a[0] <= b[0]) => {
                p.chunks(2).map(|c| [c[0], h * c[1]]).collect()
            }
            _ => return,
        };
        let start = self.plan.polylines.len() as u32;
        self.plan.polylines.extend(v);
        self.plan.terms[t].polyline = Some(start..self.plan.polylines.len() as u32);
    }
}
