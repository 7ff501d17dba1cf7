//! Integral defuzzifiers over an output's aggregated fuzzy set: fuzzylite's sampled
//! algorithms, and exact centroid and bisector.
//!
//! Exact integration splits the universe at every breakpoint of the activated terms
//! (their parameters, and where a term meets its clipping degree). Where every entry is
//! piecewise linear, implied by minimum or product and aggregated by maximum, the set is
//! the upper envelope of lines on each piece, integrated in closed form; otherwise each
//! piece is integrated by adaptive Gauss–Kronrod quadrature.

use super::terms;
use super::Activated;
use crate::fuzzy::{self, clipped_moments, piece_moments, Tol};
use crate::model::{Defuzzifier, SNorm, ShapeKind, TNorm};
use crate::plan::{Ids, Plan, PlanTerm, SampleTable};

/// Preallocated room for breakpoints, so that defuzzifying allocates nothing.
#[derive(Debug, Clone, Default)]
pub(crate) struct Scratch {
    points: Vec<f64>,
    /// Each entry's line on the current piece: its values at the two ends.
    lines: Vec<(f64, f64)>,
    /// Where the lines of the current piece cross.
    cuts: Vec<f64>,
    /// The implied polylines of the entries, and each one's range.
    verts: Vec<[f64; 2]>,
    ranges: Vec<(u32, u32)>,
    /// Per polyline, the vertex at or before the current piece.
    cursors: Vec<u32>,
    /// The aggregated membership at each sample point of a tabulated output.
    agg: Vec<f64>,
    /// Whether this processor has AVX2, for the sample loops and the prelude's lanes.
    pub(super) avx2: bool,
}

impl Scratch {
    pub fn new(max_entries: usize, max_params: usize, max_samples: usize) -> Scratch {
        // A clipped polyline has at most twice the vertices of its term, which has at
        // most `max_params` (discrete: half of them).
        let verts = max_entries * (2 * max_params + 2);
        Scratch {
            points: Vec::with_capacity(2 + max_entries * (3 * max_params + 2) + verts),
            lines: Vec::with_capacity(max_entries),
            // Every pair of entries may cross once; past a bound (a thousand entries)
            // the list grows as it must rather than all at once.
            cuts: Vec::with_capacity(2 + max_entries.min(1024).pow(2) / 2),
            verts: Vec::with_capacity(verts),
            ranges: Vec::with_capacity(max_entries),
            cursors: Vec::with_capacity(max_entries),
            agg: Vec::with_capacity(max_samples),
            avx2: terms::has_avx2(),
        }
    }
}

/// An output's aggregated fuzzy set for one evaluation.
pub(crate) struct FuzzySet<'a> {
    pub plan: &'a Plan,
    pub entries: &'a [Activated],
    pub aggregation: Option<SNorm>,
    pub tol: Tol,
    pub lo: f64,
    pub hi: f64,
    /// What `linear` and `function` terms read.
    pub vars: super::Vars<'a>,
}

/// Relative accuracy of exact quadrature where no closed form applies.
const QUADRATURE_TOLERANCE: f64 = 1e-13;
const MAX_QUADRATURE_DEPTH: u32 = 40;
/// The most Gauss–Kronrod cells one integral refines into: a set that will not settle
/// (a pole of a norm fed degrees above 1) ends with the estimate it has, in bounded time.
const MAX_QUADRATURE_SPLITS: u32 = 1 << 16;
const QUADRATURE_CELLS: f64 = 256.0;

impl FuzzySet<'_> {
    /// The entry's implied membership at `x`: implication(μ_term(x), degree).
    fn implied(&self, a: &Activated, x: f64) -> f64 {
        let t = &self.plan.terms[a.term];
        let p = self.plan.term_params(a.term);
        // As fuzzylite: a `linear` term is its value at the inputs, a `function` term
        // its formula at x, over the whole range.
        let m = match (t.shape, t.formula) {
            (ShapeKind::Linear, _) => self.vars.linear(p),
            (ShapeKind::Function, Some(f)) => self.vars.formula(self.plan, f, x),
            _ => fuzzy::membership(t.shape, p, t.height, x, self.tol),
        };
        // A NaN membership goes through the implication too, as in fuzzylite: the
        // minimum and the bounded difference ignore it.
        let m = if a.complement { 1.0 - m } else { m };
        fuzzy::tnorm(
            a.implication.unwrap_or(TNorm::Minimum),
            m,
            a.degree,
            self.tol,
        )
    }

    /// The aggregated membership at `x`.
    pub fn membership(&self, x: f64) -> f64 {
        if x.is_nan() {
            return f64::NAN;
        }
        let s = self.aggregation.unwrap_or(SNorm::Maximum);
        let mut mu = 0.0;
        for a in self.entries {
            mu = fuzzy::snorm(s, mu, self.implied(a, x), self.tol);
        }
        mu
    }

    /// Defuzzifies from the output's tabulated memberships: the aggregate at every
    /// sample point, folded over the entries in order as fuzzylite does, then the
    /// defuzzifier's loop over it. The numbers are the sampling loops' exactly.
    pub fn tabulated(
        &self,
        d: Defuzzifier,
        table: SampleTable,
        terms: Ids<PlanTerm>,
        scratch: &mut Scratch,
    ) -> f64 {
        let n = table.n as usize;
        // Outside its term's support an entry adds nothing when its degree is in
        // (0, 1]: a t-norm of 0 and such a degree is 0, and an s-norm of an aggregate
        // in [0, 1] and 0 is the aggregate. A degree above 1 (an unbounded
        // disjunction) or NaN (a hedge past its domain) can add something everywhere
        // (a bounded difference of 0 and 1.5 is 0.5, a product of 0 and NaN is NaN):
        // then every entry covers every sample, through the general norms.
        let general = self
            .entries
            .iter()
            .any(|e| !(e.degree > 0.0 && e.degree <= 1.0));
        let support = |e: &Activated| {
            if general {
                (0, n as u32)
            } else {
                let s = &self.plan.sample_supports[table.supports as usize + terms.offset(e.term)];
                (s.start, s.end)
            }
        };
        // A centroid only needs the samples some entry covers (0 adds nothing to its
        // sums); the maxima scan every sample, zeros included.
        let (from, to) = if matches!(d, Defuzzifier::Centroid { .. }) {
            self.entries
                .iter()
                .map(support)
                .fold((n as u32, 0u32), |(a, b), (f, l)| (a.min(f), b.max(l)))
        } else {
            (0, n as u32)
        };
        let (from, to) = (from as usize, (to as usize).max(from as usize));
        let agg = &mut scratch.agg;
        agg.clear();
        agg.resize(to - from, 0.0);
        let s = self.aggregation.unwrap_or(SNorm::Maximum);
        let xs = &self.plan.sample_values[table.start as usize + from..table.start as usize + to];
        for e in self.entries {
            let k = terms.offset(e.term);
            let (first, last) = support(e);
            let (first, last) = (
                (first as usize).max(from),
                (last as usize).min(to).max(first as usize),
            );
            let at = table.start as usize + (1 + k) * n;
            let row = &self.plan.sample_values[at + first..at + last.max(first)];
            let agg = &mut agg[first - from..last.max(first) - from];
            let dg = e.degree;
            // Plain comparisons, which compile to vector min and max, give fuzzylite's
            // NaN-ignoring results here: the degree (outside `general`) and the running
            // maximum are never NaN, and a NaN membership loses both comparisons.
            match (s, e.implication.unwrap_or(TNorm::Minimum)) {
                (SNorm::Maximum, TNorm::Minimum) if !general => {
                    #[cfg(target_arch = "x86_64")]
                    if scratch.avx2 {
                        // SAFETY: the processor has AVX2 (checked when the scratch was made).
                        unsafe { max_min_avx2(agg, row, dg) };
                        continue;
                    }
                    max_min(agg, row, dg);
                }
                (SNorm::Maximum, TNorm::AlgebraicProduct) if !general => {
                    for (a, &m) in agg.iter_mut().zip(row) {
                        let v = m * dg;
                        *a = if v > *a { v } else { *a };
                    }
                }
                (s, t) => {
                    for (a, m) in agg.iter_mut().zip(row) {
                        *a = fuzzy::snorm(s, *a, fuzzy::tnorm(t, *m, dg, self.tol), self.tol);
                    }
                }
            }
        }
        match d {
            Defuzzifier::Centroid { .. } => {
                #[cfg(target_arch = "x86_64")]
                if scratch.avx2 {
                    // SAFETY: the processor has AVX2 (checked when the scratch was made).
                    return unsafe { centroid_sums_avx2(agg, xs) };
                }
                centroid_sums(agg, xs)
            }
            Defuzzifier::SmallestOfMaximum { .. } => {
                self.smallest_of(xs.iter().copied().zip(agg.iter().copied()))
            }
            Defuzzifier::LargestOfMaximum { .. } => {
                self.largest_of(xs.iter().copied().zip(agg.iter().copied()))
            }
            Defuzzifier::MeanOfMaximum { .. } => {
                self.mean_of(xs.iter().copied().zip(agg.iter().copied()))
            }
            _ => self.defuzzify(d, scratch),
        }
    }

    pub fn defuzzify(&self, d: Defuzzifier, scratch: &mut Scratch) -> f64 {
        if !(self.lo + self.hi).is_finite() {
            return f64::NAN;
        }
        match d {
            Defuzzifier::Centroid {
                resolution: Some(n),
            } => self.sampled_centroid(n),
            Defuzzifier::Centroid { resolution: None } => self.exact_centroid(scratch),
            Defuzzifier::Bisector {
                resolution: Some(n),
            } => self.sampled_bisector(n),
            Defuzzifier::Bisector { resolution: None } => self.exact_bisector(scratch),
            Defuzzifier::MeanOfMaximum { resolution } => {
                self.mean_of_maximum(resolution.unwrap_or(100))
            }
            Defuzzifier::SmallestOfMaximum { resolution } => {
                self.smallest_of_maximum(resolution.unwrap_or(100))
            }
            Defuzzifier::LargestOfMaximum { resolution } => {
                self.largest_of_maximum(resolution.unwrap_or(100))
            }
            Defuzzifier::WeightedAverage { .. } | Defuzzifier::WeightedSum { .. } => f64::NAN,
        }
    }

    /// MATLAB's defuzzification over `n` points `xᵢ = lo + i·step`, `step = (hi - lo) / (n - 1)`
    /// (both ends included, as `evalfis` samples): the centroid `Σ xᵢ μᵢ / Σ μᵢ`; the
    /// bisector the first `xᵢ` where the running `Σ μ` reaches half the whole; the mean
    /// of the maximum at the mean index of the points of highest membership; the
    /// smallest and largest of maximum as those of smallest and largest magnitude `|xᵢ|`
    /// (the first on a tie); and the midpoint of the range where the set is 0 at every
    /// point (docs/matlab-semantics.md).
    pub fn matlab(&self, d: Defuzzifier, n: u32) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        let n = n.max(2);
        let step = (hi - lo) / (n - 1) as f64;
        let x = |i: u32| lo + step * i as f64;
        let mu = |i: u32| self.membership(x(i));
        let mut total = 0.0;
        let mut max = f64::NEG_INFINITY;
        for i in 0..n {
            let m = mu(i);
            total += m;
            max = if m > max { m } else { max };
        }
        if total == 0.0 {
            return fuzzy::midpoint(lo, hi);
        }
        match d {
            Defuzzifier::Centroid { .. } => {
                let mut sum = 0.0;
                for i in 0..n {
                    sum += mu(i) * x(i);
                }
                sum / total
            }
            Defuzzifier::Bisector { .. } => {
                let mut part = 0.0;
                for i in 0..n {
                    part += mu(i);
                    if part >= total / 2.0 {
                        return x(i);
                    }
                }
                hi
            }
            Defuzzifier::MeanOfMaximum { .. } => {
                let (mut sum, mut count) = (0.0, 0u32);
                for i in 0..n {
                    if mu(i) == max {
                        sum += i as f64;
                        count += 1;
                    }
                }
                lo + step * sum / count as f64
            }
            Defuzzifier::SmallestOfMaximum { .. } | Defuzzifier::LargestOfMaximum { .. } => {
                let smallest = matches!(d, Defuzzifier::SmallestOfMaximum { .. });
                let mut best: Option<(f64, u32)> = None;
                for i in 0..n {
                    if mu(i) != max {
                        continue;
                    }
                    let m = x(i).abs();
                    let better = match best {
                        None => true,
                        Some((b, _)) if smallest => m < b,
                        Some((b, _)) => m > b,
                    };
                    if better {
                        best = Some((m, i));
                    }
                }
                best.map_or(f64::NAN, |(_, i)| x(i))
            }
            Defuzzifier::WeightedAverage { .. } | Defuzzifier::WeightedSum { .. } => f64::NAN,
        }
    }

    fn dx(&self, n: u32) -> f64 {
        (self.hi - self.lo) / n as f64
    }

    fn sample(&self, i: u32, dx: f64) -> f64 {
        self.lo + (i as f64 + 0.5) * dx
    }

    fn sampled_centroid(&self, n: u32) -> f64 {
        let dx = self.dx(n);
        let (mut area, mut xc) = (0.0, 0.0);
        for i in 0..n {
            let x = self.sample(i, dx);
            let y = self.membership(x);
            xc += y * x;
            area += y;
        }
        xc / area
    }

    fn sampled_bisector(&self, n: u32) -> f64 {
        let dx = self.dx(n);
        let (mut left, mut right) = (0u32, 0u32);
        let (mut la, mut ra) = (0.0, 0.0);
        let (mut xl, mut xr) = (self.lo, self.hi);
        for _ in 0..n {
            if self.tol.le(la, ra) {
                xl = self.lo + (left as f64 + 0.5) * dx;
                la += self.membership(xl);
                left += 1;
            } else {
                xr = self.hi - (right as f64 + 0.5) * dx;
                ra += self.membership(xr);
                right += 1;
            }
        }
        (la * xr + ra * xl) / (la + ra)
    }

    /// `(x, μ(x))` at the `n` sample points, in order.
    fn samples(&self, n: u32) -> impl Iterator<Item = (f64, f64)> + '_ {
        let dx = self.dx(n);
        (0..n).map(move |i| {
            let x = self.sample(i, dx);
            (x, self.membership(x))
        })
    }

    fn smallest_of_maximum(&self, n: u32) -> f64 {
        self.smallest_of(self.samples(n))
    }

    fn largest_of_maximum(&self, n: u32) -> f64 {
        self.largest_of(self.samples(n))
    }

    fn mean_of_maximum(&self, n: u32) -> f64 {
        self.mean_of(self.samples(n))
    }

    /// fuzzylite's smallest of maximum over samples: the first x of the (tolerantly)
    /// highest membership.
    fn smallest_of(&self, samples: impl Iterator<Item = (f64, f64)>) -> f64 {
        let (mut ymax, mut xs) = (-1.0, self.lo);
        for (x, y) in samples {
            if self.tol.gt(y, ymax) {
                xs = x;
                ymax = y;
            }
        }
        xs
    }

    /// fuzzylite's largest of maximum: a later sample within the tolerance of the
    /// maximum wins, and lowers it.
    fn largest_of(&self, samples: impl Iterator<Item = (f64, f64)>) -> f64 {
        let (mut ymax, mut xl) = (-1.0, self.hi);
        for (x, y) in samples {
            if self.tol.ge(y, ymax) {
                ymax = y;
                xl = x;
            }
        }
        xl
    }

    /// fuzzylite's mean of maximum: the middle of the first maximal plateau.
    fn mean_of(&self, samples: impl Iterator<Item = (f64, f64)>) -> f64 {
        let (mut ymax, mut xs, mut xl, mut same) = (-1.0, self.lo, self.hi, false);
        for (x, y) in samples {
            if self.tol.gt(y, ymax) {
                ymax = y;
                xs = x;
                xl = x;
                same = true;
            } else if same && self.tol.eq(y, ymax) {
                xl = x;
            } else if self.tol.lt(y, ymax) {
                same = false;
            }
        }
        0.5 * (xl + xs)
    }

    /// Whether the set is an envelope of lines between breakpoints: every entry a
    /// polyline (a piecewise-linear term, implied by minimum or product), aggregated by
    /// maximum.
    fn piecewise_linear(&self) -> bool {
        let linear_agg = match self.entries {
            // One entry under any s-norm: S(0, y) = y for y in [0, 1].
            [e] => self.aggregation.is_none_or(|s| s == SNorm::Maximum) || self.within_unit(e),
            _ => self.aggregation == Some(SNorm::Maximum),
        };
        linear_agg
            && self.entries.iter().all(|a| {
                self.plan.terms[a.term].polyline.is_some()
                    && matches!(
                        a.implication,
                        Some(TNorm::Minimum) | Some(TNorm::AlgebraicProduct) | None
                    )
            })
    }

    /// Whether an entry's implied polyline stays within [0, 1].
    fn within_unit(&self, e: &Activated) -> bool {
        let Some(r) = self.plan.terms[e.term].polyline.clone() else {
            return false;
        };
        let src = &self.plan.polylines[r.start as usize..r.end as usize];
        let (lo, hi) = src
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v[1]), b.max(v[1]))
            });
        let top = match e.implication {
            Some(TNorm::AlgebraicProduct) => hi * e.degree,
            _ => hi.min(e.degree),
        };
        lo >= 0.0 && top <= 1.0
    }

    /// Each entry's implied polyline into `scratch.verts` (ranges in `scratch.ranges`),
    /// and every vertex within the universe, sorted, into `scratch.points`.
    fn implied_polylines(&self, scratch: &mut Scratch) {
        let Scratch {
            points,
            verts,
            ranges,
            ..
        } = scratch;
        verts.clear();
        ranges.clear();
        points.clear();
        points.push(self.lo);
        points.push(self.hi);
        for e in self.entries {
            let r = self.plan.terms[e.term]
                .polyline
                .clone()
                .expect("a polyline entry");
            let src = &self.plan.polylines[r.start as usize..r.end as usize];
            let start = verts.len();
            let d = e.degree;
            match e.implication {
                Some(TNorm::AlgebraicProduct) => verts.extend(src.iter().map(|v| [v[0], v[1] * d])),
                _ => {
                    // Clip at the degree, adding the points where a segment crosses it.
                    for (i, v) in src.iter().enumerate() {
                        if i > 0 {
                            let u = src[i - 1];
                            if (u[1] - d) * (v[1] - d) < 0.0 && v[0] > u[0] {
                                let x = u[0] + (d - u[1]) * (v[0] - u[0]) / (v[1] - u[1]);
                                verts.push([x, d]);
                            }
                        }
                        verts.push([v[0], v[1].min(d)]);
                    }
                }
            }
            ranges.push((start as u32, verts.len() as u32));
            for v in &verts[start..] {
                if v[0] > self.lo && v[0] < self.hi {
                    points.push(v[0]);
                }
            }
        }
        points.sort_unstable_by(f64::total_cmp);
        points.dedup();
    }

    /// Sorted breakpoints of the set within the universe.
    fn breakpoints(&self, scratch: &mut Scratch) {
        let pts = &mut scratch.points;
        pts.clear();
        pts.push(self.lo);
        pts.push(self.hi);
        for a in self.entries {
            let t = &self.plan.terms[a.term];
            let p = self.plan.term_params(a.term);
            let xs: &mut dyn FnMut(f64) = &mut |x: f64| {
                if x > self.lo && x < self.hi {
                    pts.push(x);
                }
            };
            match t.shape {
                ShapeKind::Discrete => p.chunks(2).for_each(|c| xs(c[0])),
                _ => p.iter().for_each(|&x| xs(x)),
            }
            // Where a linear piece meets the clipping degree, minimum implication bends.
            if fuzzy::is_piecewise_linear(t.shape)
                && fuzzy::in_order(t.shape, p)
                && matches!(a.implication, Some(TNorm::Minimum) | None)
            {
                let level = a.degree / t.height;
                let mut cross = |x0: f64, y0: f64, x1: f64, y1: f64| {
                    if (y0 - level) * (y1 - level) < 0.0 && x1 > x0 {
                        xs(x0 + (level - y0) * (x1 - x0) / (y1 - y0));
                    }
                };
                match t.shape {
                    ShapeKind::Triangle => {
                        cross(p[0], 0.0, p[1], 1.0);
                        cross(p[1], 1.0, p[2], 0.0);
                    }
                    ShapeKind::Trapezoid => {
                        cross(p[0], 0.0, p[1], 1.0);
                        cross(p[2], 1.0, p[3], 0.0);
                    }
                    ShapeKind::Ramp => {
                        if p[0] < p[1] {
                            cross(p[0], 0.0, p[1], 1.0)
                        } else {
                            cross(p[1], 1.0, p[0], 0.0)
                        }
                    }
                    ShapeKind::Discrete => {
                        for i in 0..(p.len() / 2).saturating_sub(1) {
                            cross(p[2 * i], p[2 * i + 1], p[2 * i + 2], p[2 * i + 3]);
                        }
                    }
                    _ => {}
                }
            }
        }
        pts.sort_unstable_by(f64::total_cmp);
        pts.dedup();
    }

    /// Calls `f(a, b, ya, yb)` for each linear piece of the set, in order; stops when
    /// `f` returns false.
    ///
    /// Between two vertices every entry's polyline is a line; the set is their upper
    /// envelope, which bends only where two lines cross. Splitting at every crossing and
    /// taking the highest line at the middle of each part is exact, and robust to lines
    /// that cross at (or within rounding of) an end.
    fn linear_pieces(&self, scratch: &mut Scratch, mut f: impl FnMut(f64, f64, f64, f64) -> bool) {
        self.implied_polylines(scratch);
        let Scratch {
            points,
            lines,
            cuts,
            verts,
            ranges,
            cursors,
            ..
        } = scratch;
        cursors.clear();
        cursors.extend(ranges.iter().map(|r| r.0));
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a || b.is_nan() || a.is_nan() {
                continue;
            }
            // Each polyline's line on (a, b): its last vertex at or before a, and the next.
            lines.clear();
            for (k, &(start, end)) in ranges.iter().enumerate() {
                let c = &mut cursors[k];
                while *c + 1 < end && verts[*c as usize + 1][0] <= a {
                    *c += 1;
                }
                let v = verts[*c as usize];
                let line = if v[0] > a || *c + 1 >= end {
                    // Before the first vertex or after the last: constant.
                    debug_assert!(v[0] <= a || *c == start);
                    (v[1], v[1])
                } else {
                    let u = verts[*c as usize + 1];
                    let slope = (u[1] - v[1]) / (u[0] - v[0]);
                    (v[1] + slope * (a - v[0]), v[1] + slope * (b - v[0]))
                };
                lines.push(line);
            }
            cuts.clear();
            cuts.push(a);
            for i in 0..lines.len() {
                for j in i + 1..lines.len() {
                    let (da, db) = (lines[i].0 - lines[j].0, lines[i].1 - lines[j].1);
                    if da * db < 0.0 {
                        cuts.push(a + da / (da - db) * (b - a));
                    }
                }
            }
            cuts.push(b);
            if cuts.len() > 2 {
                cuts.sort_unstable_by(f64::total_cmp);
            }
            let at = |(ya, yb): (f64, f64), x: f64| ya + (yb - ya) * ((x - a) / (b - a));
            for c in cuts.windows(2) {
                let (x0, x1) = (c[0], c[1]);
                if x1 <= x0 {
                    continue;
                }
                let mid = 0.5 * (x0 + x1);
                let mut best = lines[0];
                for l in &lines[1..] {
                    if at(*l, mid) > at(best, mid) {
                        best = *l;
                    }
                }
                if !f(x0, x1, at(best, x0).max(0.0), at(best, x1).max(0.0)) {
                    return;
                }
            }
        }
    }

    /// ∫ μ and ∫ x μ of one entry's implied polyline (minimum or product of a
    /// piecewise-linear term not below 0) over the universe, piece by piece: there is
    /// no envelope to find. None for any other entry. The set must be piecewise linear.
    fn single_moments(&self, e: &Activated) -> Option<(f64, f64)> {
        let r = self.plan.terms[e.term].polyline.clone()?;
        let src = &self.plan.polylines[r.start as usize..r.end as usize];
        let d = e.degree;
        let product = match e.implication {
            Some(TNorm::AlgebraicProduct) => true,
            Some(TNorm::Minimum) | None => false,
            Some(_) => return None,
        };
        if src.is_empty()
            || !(d >= 0.0 && d.is_finite())
            || src.iter().any(|v| v[1] < 0.0 || v[1].is_nan())
        {
            return None;
        }
        Some(clipped_moments(src, d, product, self.lo, self.hi))
    }

    /// ∫ μ and ∫ x μ over the universe, exactly.
    fn moments(&self, scratch: &mut Scratch) -> (f64, f64) {
        let (mut area, mut first) = (0.0, 0.0);
        if self.piecewise_linear() {
            if let [e] = self.entries {
                if let Some(m) = self.single_moments(e) {
                    return m;
                }
            }
            self.linear_pieces(scratch, |a, b, ya, yb| {
                let (m0, m1) = piece_moments(a, b, ya, yb);
                area += m0;
                first += m1;
                true
            });
        } else {
            self.breakpoints(scratch);
            for w in scratch.points.windows(2) {
                let (m0, m1) = self.quadrature(w[0], w[1]);
                area += m0;
                first += m1;
            }
        }
        (area, first)
    }

    fn exact_centroid(&self, scratch: &mut Scratch) -> f64 {
        let (area, first) = self.moments(scratch);
        first / area
    }

    fn exact_bisector(&self, scratch: &mut Scratch) -> f64 {
        let (area, _) = self.moments(scratch);
        if area.is_nan() || area <= 0.0 {
            return f64::NAN;
        }
        let half = 0.5 * area;
        let mut acc = 0.0;
        let mut result = f64::NAN;
        if self.piecewise_linear() {
            self.linear_pieces(scratch, |a, b, ya, yb| {
                let piece = piece_moments(a, b, ya, yb).0;
                if acc + piece < half {
                    acc += piece;
                    return true;
                }
                // Solve ya t + s t²/2 = r for t in [0, b - a], with s the slope.
                let r = half - acc;
                let s = (yb - ya) / (b - a);
                let t = if s.abs() < 1e-300 {
                    r / ya
                } else {
                    let disc = (ya * ya + 2.0 * s * r).max(0.0);
                    // The stable root of s t² / 2 + ya t - r = 0.
                    2.0 * r / (ya + disc.sqrt())
                };
                result = a + t.clamp(0.0, b - a);
                false
            });
        } else {
            self.breakpoints(scratch);
            let n = scratch.points.len();
            for i in 0..n.saturating_sub(1) {
                let (a, b) = (scratch.points[i], scratch.points[i + 1]);
                let (piece, _) = self.quadrature(a, b);
                if acc + piece < half {
                    acc += piece;
                    continue;
                }
                let (mut lo, mut hi) = (a, b);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    if acc + self.quadrature(a, mid).0 < half {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                result = 0.5 * (lo + hi);
                break;
            }
        }
        result
    }

    /// ∫ μ and ∫ x μ over [a, b], adaptive Gauss–Kronrod (7, 15) on cells no wider
    /// than 1/`QUADRATURE_CELLS` of the universe, so that a narrow feature between
    /// breakpoints (a nilpotent or drastic operator's step) is not stepped over.
    fn quadrature(&self, a: f64, b: f64) -> (f64, f64) {
        let cells = (((b - a) / (self.hi - self.lo)) * QUADRATURE_CELLS)
            .ceil()
            .clamp(1.0, QUADRATURE_CELLS);
        let n = cells as u32;
        let h = (b - a) / cells;
        let (mut m0, mut m1) = (0.0, 0.0);
        let mut budget = MAX_QUADRATURE_SPLITS;
        for i in 0..n {
            let x0 = a + i as f64 * h;
            let x1 = if i + 1 == n {
                b
            } else {
                a + (i + 1) as f64 * h
            };
            let (p, q) = self.gk_adaptive(x0, x1, MAX_QUADRATURE_DEPTH, &mut budget);
            m0 += p;
            m1 += q;
        }
        (m0, m1)
    }

    /// Adaptive Gauss–Kronrod. The error is measured against the largest area the set
    /// could have on this cell (its height, at least 1, times the width), so that
    /// near-zero tails do not make the recursion chase relative accuracy, nor degrees
    /// above 1 an accuracy their size rules out; a NaN, the depth or `budget` (cells
    /// left to split) stops it.
    fn gk_adaptive(&self, a: f64, b: f64, depth: u32, budget: &mut u32) -> (f64, f64) {
        let (k0, k1, g0, g1, top) = self.gk15(a, b);
        let x_scale = a.abs().max(b.abs()).max(1.0);
        let err = (k0 - g0).abs().max((k1 - g1).abs() / x_scale);
        let allowed =
            QUADRATURE_TOLERANCE * (b - a).abs().max(1e-300).max(1e-3 * k0.abs()) * top.max(1.0);
        if depth == 0 || *budget == 0 || err.is_nan() || err <= allowed {
            return (k0, k1);
        }
        *budget -= 1;
        let m = 0.5 * (a + b);
        let (l0, l1) = self.gk_adaptive(a, m, depth - 1, budget);
        let (r0, r1) = self.gk_adaptive(m, b, depth - 1, budget);
        (l0 + r0, l1 + r1)
    }

    #[allow(clippy::excessive_precision)]
    /// The Kronrod and Gauss estimates of ∫ μ and ∫ x μ on [a, b], and the largest |μ|
    /// met.
    fn gk15(&self, a: f64, b: f64) -> (f64, f64, f64, f64, f64) {
        const XK: [f64; 8] = [
            0.991455371120812639206854697526329,
            0.949107912342758524526189684047851,
            0.864864423359769072789712788640926,
            0.741531185599394439863864773280788,
            0.586087235467691130294144845693013,
            0.405845151377397166906606412076961,
            0.207784955007898467600689403773245,
            0.000000000000000000000000000000000,
        ];
        const WK: [f64; 8] = [
            0.022935322010529224963732008058970,
            0.063092092629978553290700663189204,
            0.104790010322250183839876322541518,
            0.140653259715525918745189590510238,
            0.169004726639267902826583426598550,
            0.190350578064785409913256402421014,
            0.204432940075298892414161999234649,
            0.209482141084727828012999174891714,
        ];
        const WG: [f64; 4] = [
            0.129484966168869693270611432679082,
            0.279705391489276667901467771423780,
            0.381830050505118944950369775488975,
            0.417959183673469387755102040816327,
        ];
        let c = 0.5 * (a + b);
        let h = 0.5 * (b - a);
        let (mut k0, mut k1, mut g0, mut g1, mut top) = (0.0, 0.0, 0.0, 0.0, 0.0f64);
        for (i, (&x, &w)) in XK.iter().zip(&WK).enumerate() {
            let pts: [f64; 2] = [c - h * x, c + h * x];
            let n = if x == 0.0 { 1 } else { 2 };
            for &p in &pts[..n] {
                let y = self.membership(p);
                top = top.max(y.abs());
                k0 += w * y;
                k1 += w * y * p;
                if i % 2 == 1 {
                    let wg = WG[i / 2];
                    g0 += wg * y;
                    g1 += wg * y * p;
                }
            }
        }
        (k0 * h, k1 * h, g0 * h, g1 * h, top)
    }
}

/// `agg = max(agg, min(row, dg))`, element by element. Plain comparisons, which compile
/// to vector min and max, give fuzzylite's NaN-ignoring results here: the degree and
/// the running maximum are never NaN, and a NaN membership loses both comparisons.
#[inline(always)]
fn max_min(agg: &mut [f64], row: &[f64], dg: f64) {
    for (a, &m) in agg.iter_mut().zip(row) {
        let v = if m < dg { m } else { dg };
        *a = if v > *a { v } else { *a };
    }
}

/// [`max_min`] compiled for AVX2: the same operations, so the same numbers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn max_min_avx2(agg: &mut [f64], row: &[f64], dg: f64) {
    max_min(agg, row, dg)
}

/// Σ x·y / Σ y with four running sums instead of one: the sums differ from fuzzylite's
/// sequential ones only by rounding (far below 1e-9), and run four additions at once.
#[inline(always)]
fn centroid_sums(agg: &[f64], xs: &[f64]) -> f64 {
    let (mut area, mut xc) = ([0.0f64; 4], [0.0f64; 4]);
    let m = agg.len();
    let tail = m - m % 4;
    for (y, x) in agg.chunks_exact(4).zip(xs.chunks_exact(4)) {
        for k in 0..4 {
            xc[k] += y[k] * x[k];
            area[k] += y[k];
        }
    }
    for i in tail..m {
        xc[0] += agg[i] * xs[i];
        area[0] += agg[i];
    }
    ((xc[0] + xc[1]) + (xc[2] + xc[3])) / ((area[0] + area[1]) + (area[2] + area[3]))
}

/// [`centroid_sums`] compiled for AVX2: the same operations in the same order, so the
/// same numbers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn centroid_sums_avx2(agg: &[f64], xs: &[f64]) -> f64 {
    centroid_sums(agg, xs)
}
