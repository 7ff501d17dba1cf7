//! Model to Plan: flat arrays of ops over numbered slots, parameters in one contiguous
//! array, names and source lines in side tables.
//!
//! Architecture Invariant: an op reads only slots written by ops before it, and no op
//! holds a pointer, a string or a trait object. [`Plan::validate`] checks the first;
//! lowering runs it in debug builds and the tests run it on every plan.

mod listing;

use std::collections::HashMap;
use std::ops::Range;

use serde::Serialize;

pub use crate::fuzzy::LaneShape;
use crate::fuzzy::{self, Tol};
use crate::model::*;
use crate::source::SourceMap;
use crate::units::Unit;

/// A slot index: one `f64` of the evaluator's scratch.
pub type Slot = u32;

/// A compiled fuzzy system.
#[derive(Debug, Clone, Serialize)]
pub struct Plan {
    pub name: String,
    pub kind: FileKind,
    pub profile: Profile,
    pub inputs: Vec<PlanVar>,
    pub outputs: Vec<PlanOutput>,
    /// A supervisor's behaviours: its contexts conclude these.
    pub behaviours: Vec<String>,
    /// Every term of every variable; a variable's `terms` range indexes here.
    pub terms: Vec<PlanTerm>,
    /// Term parameters, contiguous; a term's `params` range indexes here.
    pub params: Vec<f64>,
    /// `function` formulas in postfix form.
    pub formulas: Vec<Vec<FormulaOp>>,
    /// Tabulated memberships of sampled outputs; see [`SampleTable`].
    pub sample_values: Vec<f64>,
    /// Where each tabulated term's membership is not 0.
    pub sample_supports: Vec<(u32, u32)>,
    /// Per term of a tabulated centroid, its support's memberships sorted, with running
    /// sums; see [`SampleMoments`].
    pub sample_moments: Vec<MomentRow>,
    /// Per term of a tabulated centroid (and per pair of an overlap run, see
    /// [`SamplePair`]): where its rows and levels begin.
    pub sample_moment_terms: Vec<MomentTerm>,
    /// Per term of a tabulated centroid, a level index into its sorted rows; see
    /// [`MomentTerm`].
    pub sample_levels: Vec<u32>,
    /// Runs of samples where two or more terms of a tabulated centroid are not 0; see
    /// [`SampleMoments`].
    pub sample_overlaps: Vec<Overlap>,
    /// The pairs of terms of overlap runs; see [`SamplePair`].
    pub sample_pairs: Vec<SamplePair>,
    /// Vertices `[x, y]` (height included) of piecewise-linear output terms, sorted by x;
    /// the membership is constant beyond the first and last. A term's `polyline` range
    /// indexes here.
    pub polylines: Vec<[f64; 2]>,
    /// Overlapping pairs of terms of exact centroids; see [`TermPairs`].
    pub term_pairs: Vec<TermPair>,
    /// Triples of terms that may overlap at one point, as masks; see [`TermPairs`].
    pub term_triples: Vec<u64>,
    /// Per term of an exact centroid's output, `[top, ∫, ∫ x]`: its moments at any
    /// degree at or above `top`, which clips nothing
    /// ([`fuzzy::unclipped_moments`]); see [`TermPairs`].
    pub term_unclipped: Vec<[f64; 3]>,
    /// Memberships of inputs: computed once per evaluation, before any rule.
    pub prelude: Vec<Op>,
    /// The prelude's triangles, trapezoids and ramps with finite parameters, grouped by
    /// shape four at a time; see [`Lanes`].
    pub prelude_lanes: Vec<Lanes>,
    /// The rest of the prelude, as indices into `prelude`.
    pub prelude_rest: Vec<u32>,
    /// The ops of every rule, in order; a rule's `ops` range indexes here.
    pub ops: Vec<Op>,
    pub rules: Vec<PlanRule>,
    pub conclusions: Vec<PlanConclusion>,
    /// Hedges of conclusions; a conclusion's `hedges` range indexes here.
    pub hedges: Vec<Hedge>,
    pub blocks: Vec<PlanBlock>,
    /// How many slots the evaluator needs.
    pub slots: u32,
    /// The side table of source locations: `file:line` of each term and rule.
    pub locations: Vec<String>,
}

/// A variable's universe and options.
#[derive(Debug, Clone, Serialize)]
pub struct PlanVar {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub unit: Option<Unit>,
    pub enabled: bool,
    pub lock_range: bool,
    pub terms: Range<u32>,
    /// Index into [`Plan::locations`].
    pub location: u32,
}

/// An output and how it becomes a number.
#[derive(Debug, Clone, Serialize)]
pub struct PlanOutput {
    pub var: PlanVar,
    pub aggregation: Option<SNorm>,
    pub defuzzifier: Option<Defuzzifier>,
    pub default: f64,
    pub lock_previous: bool,
    pub memory: bool,
    /// For a sampled centroid or maximum: every term's membership at every sample
    /// point, computed once, since neither depends on the inputs.
    pub samples: Option<SampleTable>,
    /// For an exact centroid under maximum aggregation of piecewise-linear terms: the
    /// overlaps of its terms (see [`TermPairs`]).
    pub pairs: Option<TermPairs>,
}

/// The exact centroid of one entry per term, no three of them above 0 at one point:
/// under maximum aggregation `max(a, b) = a + b - min(a, b)`, and under minimum
/// implication `min(min(μ₁, d₁), min(μ₂, d₂)) = min(min(μ₁, μ₂), min(d₁, d₂))`, so its
/// moments are the entries' clipped moments less those of each pair's minimum, clipped
/// at the lower degree. `pairs` ranges over [`Plan::term_pairs`]: the pairs of terms
/// whose minimum is above 0 somewhere. `triples` ranges over [`Plan::term_triples`]: the
/// three terms of a triangle of such pairs, which may be above 0 at one point (the sum
/// does not serve where all three are entries).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TermPairs {
    pub pairs: (u32, u32),
    pub triples: (u32, u32),
    /// Per term of the output, into [`Plan::term_unclipped`]: its moments where a degree
    /// clips nothing.
    pub unclipped: (u32, u32),
}

/// Two terms of an output (bits of `mask`: the output's terms) and their minimum, a
/// polyline in [`Plan::polylines`] with a term's conventions (constant beyond its ends;
/// two vertices at one x for a jump).
#[derive(Debug, Clone, Serialize)]
pub struct TermPair {
    pub mask: u64,
    pub polyline: Range<u32>,
    /// Its moments where a degree clips nothing
    /// ([`fuzzy::unclipped_moments`]).
    pub unclipped: [f64; 3],
}

/// Memberships at the sample points `xᵢ = lo + (i + ½) dx`, in [`Plan::sample_values`]
/// from `start`: the `n` points, then `n` values per term of the output.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SampleTable {
    pub start: u32,
    pub n: u32,
    /// Per term, from [`Plan::sample_supports`] at this index: the sample indices
    /// `[first, last)` outside of which its membership is 0.
    pub supports: u32,
    /// For a centroid whose tabulated memberships are finite and not negative: what
    /// computes its sums without visiting every sample.
    pub moments: Option<SampleMoments>,
}

/// A sampled centroid in closed form. Clipped at degree `d`, a term's support of `m`
/// samples sums to `sum[j] + d (m - j)`, and its first moment to `moment[j] + d rest_x[j]`,
/// where `j` counts its memberships below `d`: its rows in [`Plan::sample_moments`] (see
/// [`MomentTerm`]) hold those sums for every `j`. Where terms overlap, the aggregate is
/// their maximum, not their sum: the runs in [`Plan::sample_overlaps`]
/// (`overlaps.0..overlaps.1`) say where to subtract the rest, which for two entries
/// under minimum implication their pair's sorted minimum gives in one search
/// ([`SamplePair`]).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SampleMoments {
    /// Into [`Plan::sample_moment_terms`], one per term of the output.
    pub terms: u32,
    pub overlaps: (u32, u32),
}

/// Where a term's sorted support lies: `len + 1` rows in [`Plan::sample_moments`] from
/// `rows`, and `len` levels in [`Plan::sample_levels`] from `levels`. Level `b` is the
/// first row whose value `v` has `⌊v · scale⌋ ≥ b`: no row before it reaches a `d` with
/// `⌊d · scale⌋ = b`, so the count below `d` is a short scan from there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MomentTerm {
    pub rows: u32,
    pub levels: u32,
    pub len: u32,
    /// `len` over the largest membership.
    pub scale: f64,
    /// The largest membership, and how many are below it.
    pub max: f64,
    pub below_max: u32,
}

/// Row `j` of a term's sorted support (see [`SampleMoments`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MomentRow {
    /// The `j`-th smallest membership (from 0); +∞ in the last row.
    pub value: f64,
    /// Σ y over the `j` smallest memberships.
    pub sum: f64,
    /// Σ x y over the `j` smallest.
    pub moment: f64,
    /// Σ x over the others.
    pub rest_x: f64,
}

/// Samples `[first, last)` where the terms in `mask` (bit `k`: the output's term `k`), and
/// no others, are all not 0. `pairs` ranges over [`Plan::sample_pairs`]: for a run of at
/// most four terms, each pair's minimum over the run, sorted as a term's support is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Overlap {
    pub first: u32,
    pub last: u32,
    pub mask: u64,
    pub pairs: (u32, u32),
}

/// Two terms of an overlap run (`mask`, two bits) and their minimum over it, as a term
/// of [`Plan::sample_moment_terms`] (`term`). Under minimum implication
/// `min(min(μ₁, d₁), min(μ₂, d₂)) = min(min(μ₁, μ₂), min(d₁, d₂))`: what two entries
/// count twice over the run is that minimum clipped at the lower degree, whose sums
/// the rows give as a term's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SamplePair {
    pub mask: u64,
    pub term: u32,
}

/// Four prelude memberships of one shape, computed together without branches (the same
/// operations as one at a time, so the same numbers): `out[k] = μ(sign[k] · x)` with
/// `x = inputs[input[k]]`. A falling ramp is the rising ramp of `-x`, so its parameters
/// are negated and its sign is -1; every other sign is 1. The four slots are
/// consecutive, so that the four are stored at once. A group of `len` < 4 repeats its
/// last lane into slots nothing else writes or reads.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Lanes {
    pub shape: LaneShape,
    /// How many lanes are memberships of the prelude (the rest repeat the last).
    pub len: u32,
    pub input: [u32; 4],
    pub out: [Slot; 4],
    /// `params[i][k]`: parameter `i` of lane `k` (a ramp's start and end, then unused).
    pub params: [[f64; 4]; 4],
    pub height: [f64; 4],
    pub sign: [f64; 4],
}

/// The most sample values a plan tabulates for one output.
const MAX_TABLE: usize = 1 << 18;

/// A membership function with its parameters.
#[derive(Debug, Clone, Serialize)]
pub struct PlanTerm {
    /// `variable.term`, for listings and traces.
    pub name: String,
    pub shape: ShapeKind,
    pub params: Range<u32>,
    pub height: f64,
    /// Index into [`Plan::formulas`] for a `function` term.
    pub formula: Option<u32>,
    /// The term's vertices in [`Plan::polylines`], for piecewise-linear output terms.
    pub polyline: Option<Range<u32>>,
    pub location: u32,
}

/// One step of a `function` formula, evaluated on a small stack.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum FormulaOp {
    Number(f64),
    X,
    Input(u32),
    Output(u32),
    Neg,
    Binary(BinOp),
    Call1(Func),
    Call2(Func),
}

/// An operation writing one slot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Op {
    /// `out = μ_term(input)`: `distance is near`.
    Fuzzify { input: u32, term: u32, out: Slot },
    /// `out` = how far `term` of an output is activated so far: `power is LOW`.
    OutputDegree { output: u32, term: u32, out: Slot },
    /// `out = value`: 1 for `x is any` or a row of `*` cells; 0 for a disabled variable.
    Const { value: f64, out: Slot },
    /// `out = hedge(arg)`: `very near`.
    Hedge { hedge: Hedge, arg: Slot, out: Slot },
    /// `out = 1 - arg`: `not (a or b)`.
    Complement { arg: Slot, out: Slot },
    /// `out = T(a, b)`: `a and b`.
    And {
        norm: TNorm,
        a: Slot,
        b: Slot,
        out: Slot,
    },
    /// `out = S(a, b)`: `a or b`.
    Or {
        norm: SNorm,
        a: Slot,
        b: Slot,
        out: Slot,
    },
}

impl Op {
    pub fn out(&self) -> Slot {
        match *self {
            Op::Fuzzify { out, .. }
            | Op::OutputDegree { out, .. }
            | Op::Const { out, .. }
            | Op::Hedge { out, .. }
            | Op::Complement { out, .. }
            | Op::And { out, .. }
            | Op::Or { out, .. } => out,
        }
    }

    fn reads(&self) -> [Option<Slot>; 2] {
        match *self {
            Op::Hedge { arg, .. } | Op::Complement { arg, .. } => [Some(arg), None],
            Op::And { a, b, .. } | Op::Or { a, b, .. } => [Some(a), Some(b)],
            _ => [None, None],
        }
    }
}

/// A rule: the ops computing its condition, and what it concludes.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRule {
    pub block: u32,
    pub ops: Range<u32>,
    /// The slot holding the condition's value once `ops` ran.
    pub condition: Slot,
    pub weight: f64,
    pub conclusions: Range<u32>,
    pub location: u32,
}

/// What a conclusion sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Target {
    Output(u32),
    Behaviour(u32),
}

/// `steering is very F`: a target, a term (for outputs) and hedges.
#[derive(Debug, Clone, Serialize)]
pub struct PlanConclusion {
    pub target: Target,
    /// The term, global index into [`Plan::terms`]; unused for a behaviour.
    pub term: u32,
    pub hedges: Range<u32>,
}

/// A rule block's rules and how they are activated.
#[derive(Debug, Clone, Serialize)]
pub struct PlanBlock {
    pub name: Option<String>,
    pub enabled: bool,
    pub rules: Range<u32>,
    pub activation: Activation,
    pub implication: Option<TNorm>,
    /// The t-norm of `and` (`None`: `conjunction none`, which no rule then uses).
    pub conjunction: Option<TNorm>,
    /// For a large block, the rules indexed by their factors, so that rules a zero
    /// membership rules out are never evaluated.
    pub index: Option<RuleIndex>,
    pub location: u32,
}

/// A trie over the factors of a block's conjunctive rules.
///
/// A rule whose condition is a conjunction (any t-norm) of plain input propositions, no
/// hedges, has a degree of at most 0 when one of its factors is at most 0 (0 absorbs in
/// every t-norm, and fuzzylite's tolerance can make a membership slightly negative): it
/// cannot fire. The trie holds such rules under the sequence of their factor slots; an
/// evaluation walks only the branches whose slots are above 0 (or NaN), and evaluates
/// the rules it reaches and the block's other rules, in rule order.
#[derive(Debug, Clone, Serialize)]
pub struct RuleIndex {
    pub nodes: Vec<IndexNode>,
    /// The nodes of the first factor.
    pub roots: Range<u32>,
    /// The rules each node ends, as ranges of `rules`.
    pub rules: Vec<u32>,
    /// The block's rules the trie cannot hold, evaluated always.
    pub others: Vec<u32>,
}

impl RuleIndex {
    /// The rules ending at `node`.
    pub fn rules_of(&self, node: &IndexNode) -> &[u32] {
        &self.rules[node.rules.start as usize..node.rules.end as usize]
    }
}

/// One factor of the trie: a slot, the nodes of the next factor, the rules ending here.
#[derive(Debug, Clone, Serialize)]
pub struct IndexNode {
    pub slot: Slot,
    pub children: Range<u32>,
    pub rules: Range<u32>,
}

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

/// Whether a condition is a chain `((p1 and p2) and p3) …` with a proposition on the
/// right of every `and`.
fn left_deep(c: &Condition) -> bool {
    match c {
        Condition::And(a, b) => left_deep(a) && matches!(**b, Condition::Prop { .. }),
        Condition::Prop { .. } => true,
        _ => false,
    }
}

/// Blocks with fewer rules are evaluated rule by rule.
const INDEX_MIN_RULES: usize = 8;

impl Plan {
    /// Lowers a checked Model. Source locations come from `sources`.
    pub fn lower(model: &Model, sources: &SourceMap) -> Plan {
        let mut l = Lowering {
            plan: Plan {
                name: model.name.clone(),
                kind: model.kind,
                profile: model.profile,
                inputs: Vec::new(),
                outputs: Vec::new(),
                behaviours: model.behaviours.iter().map(|b| b.name.clone()).collect(),
                terms: Vec::new(),
                params: Vec::new(),
                formulas: Vec::new(),
                polylines: Vec::new(),
                term_pairs: Vec::new(),
                term_triples: Vec::new(),
                term_unclipped: Vec::new(),
                sample_values: Vec::new(),
                sample_supports: Vec::new(),
                sample_moments: Vec::new(),
                sample_moment_terms: Vec::new(),
                sample_levels: Vec::new(),
                sample_overlaps: Vec::new(),
                sample_pairs: Vec::new(),
                prelude: Vec::new(),
                prelude_lanes: Vec::new(),
                prelude_rest: Vec::new(),
                ops: Vec::new(),
                rules: Vec::new(),
                conclusions: Vec::new(),
                hedges: Vec::new(),
                blocks: Vec::new(),
                slots: 0,
                locations: Vec::new(),
            },
            sources,
            fuzzified: HashMap::new(),
            input_terms: Vec::new(),
            output_terms: Vec::new(),
        };
        for v in &model.inputs {
            let var = l.var(v);
            l.input_terms.push(var.terms.start);
            l.plan.inputs.push(var);
        }
        for o in &model.outputs {
            let var = l.var(&o.var);
            l.output_terms.push(var.terms.start);
            for t in var.terms.clone() {
                l.polyline(t);
            }
            let defuzzifier = o.defuzzifier.map(|d| d.resolved(model.profile));
            l.plan.outputs.push(PlanOutput {
                var,
                aggregation: o.aggregation,
                defuzzifier,
                default: o.default,
                lock_previous: o.lock_previous,
                memory: o.memory,
                samples: None,
                pairs: None,
            });
            let o = l.plan.outputs.len() - 1;
            l.plan.outputs[o].pairs = l.term_pairs(o);
        }
        l.formulas(model);
        for o in 0..l.plan.outputs.len() {
            l.sample_table(o);
        }
        l.prelude(model);
        for b in &model.blocks {
            l.block(b);
        }
        if let Some(c) = &model.contexts {
            l.block(c);
        }
        let plan = l.plan;
        debug_assert_eq!(plan.validate(), Ok(()));
        plan
    }

    /// Checks that every op reads only slots written before it, and that every index is
    /// in range.
    pub fn validate(&self) -> Result<(), String> {
        let mut written = vec![false; self.slots as usize];
        let check_op = |op: &Op, written: &mut Vec<bool>, at: &str| -> Result<(), String> {
            for r in op.reads().into_iter().flatten() {
                if !written.get(r as usize).copied().unwrap_or(false) {
                    return Err(format!("{at}: reads s{r} before it is written"));
                }
            }
            let out = op.out() as usize;
            if out >= written.len() {
                return Err(format!(
                    "{at}: writes s{out} past the {} slots",
                    written.len()
                ));
            }
            match *op {
                Op::Fuzzify { input, term, .. } => {
                    let v = self
                        .inputs
                        .get(input as usize)
                        .ok_or(format!("{at}: no input {input}"))?;
                    if !v.terms.contains(&term) {
                        return Err(format!("{at}: term {term} is not a term of input {input}"));
                    }
                }
                Op::OutputDegree { output, term, .. } => {
                    let v = self
                        .outputs
                        .get(output as usize)
                        .ok_or(format!("{at}: no output {output}"))?;
                    if !v.var.terms.contains(&term) {
                        return Err(format!(
                            "{at}: term {term} is not a term of output {output}"
                        ));
                    }
                }
                _ => {}
            }
            written[out] = true;
            Ok(())
        };
        for (i, op) in self.prelude.iter().enumerate() {
            check_op(op, &mut written, &format!("prelude op {i}"))?;
        }
        let mut next_op = 0u32;
        for (ri, r) in self.rules.iter().enumerate() {
            if r.ops.start != next_op || r.ops.end > self.ops.len() as u32 {
                return Err(format!("rule {ri}: ops {:?} are not in order", r.ops));
            }
            next_op = r.ops.end;
            for i in r.ops.clone() {
                check_op(&self.ops[i as usize], &mut written, &format!("op {i}"))?;
            }
            if !written.get(r.condition as usize).copied().unwrap_or(false) {
                return Err(format!(
                    "rule {ri}: condition s{} is never written",
                    r.condition
                ));
            }
            for c in &self.conclusions[r.conclusions.start as usize..r.conclusions.end as usize] {
                let ok = match c.target {
                    Target::Output(o) => self
                        .outputs
                        .get(o as usize)
                        .is_some_and(|v| v.var.terms.contains(&c.term)),
                    Target::Behaviour(b) => (b as usize) < self.behaviours.len(),
                };
                if !ok || c.hedges.end as usize > self.hedges.len() {
                    return Err(format!("rule {ri}: a conclusion is out of range"));
                }
            }
        }
        if next_op != self.ops.len() as u32 {
            return Err("ops not owned by any rule".into());
        }
        // The lanes and the rest run the prelude: each of its ops once, as it says.
        let mut covered = vec![false; self.prelude.len()];
        for &i in &self.prelude_rest {
            match covered.get_mut(i as usize) {
                Some(c) if !*c => *c = true,
                _ => return Err(format!("prelude rest {i}: out of range or repeated")),
            }
        }
        let tol = Tol::of(self.profile);
        // Every slot an op writes, which no lane's padding may.
        let op_outs: std::collections::HashSet<Slot> =
            self.prelude.iter().chain(&self.ops).map(Op::out).collect();
        for l in &self.prelude_lanes {
            let contiguous = (0..4).all(|k| l.out[k] == l.out[0] + k as u32);
            if !(1..=4).contains(&l.len) || !contiguous || l.out[3] >= self.slots {
                return Err(format!(
                    "a lane group at s{} is not 1 to 4 lanes in four consecutive slots",
                    l.out[0]
                ));
            }
            for k in 0..4 {
                if k as u32 >= l.len {
                    // Padding: the last lane again, into a slot of its own.
                    let last = l.len as usize - 1;
                    let same = l.input[k] == l.input[last]
                        && (0..4).all(|p| l.params[p][k].to_bits() == l.params[p][last].to_bits())
                        && l.height[k].to_bits() == l.height[last].to_bits()
                        && l.sign[k] == l.sign[last];
                    if !same || op_outs.contains(&l.out[k]) {
                        return Err(format!(
                            "the padding lane at s{} is not its group's last",
                            l.out[k]
                        ));
                    }
                    continue;
                }
                // The prelude op the lane stands for, and the lane its term makes.
                let found = self
                    .prelude
                    .iter()
                    .enumerate()
                    .find_map(|(i, op)| match *op {
                        Op::Fuzzify { input, term, out }
                            if input == l.input[k] && out == l.out[k] =>
                        {
                            let t = self.terms.get(term as usize)?;
                            let p = self
                                .params
                                .get(t.params.start as usize..t.params.end as usize)?;
                            Some((i, LaneShape::of(t.shape, p, t.height, tol), t.height))
                        }
                        _ => None,
                    });
                let Some((i, Some((shape, params, sign)), height)) = found else {
                    return Err(format!(
                        "a lane writes s{}, which no prelude op of its shape does",
                        l.out[k]
                    ));
                };
                let same = shape == l.shape
                    && (0..4).all(|p| params[p].to_bits() == l.params[p][k].to_bits())
                    && height.to_bits() == l.height[k].to_bits()
                    && sign == l.sign[k];
                if !same {
                    return Err(format!("the lane of prelude op {i} is not its term's"));
                }
                if covered[i] {
                    return Err(format!("prelude op {i} runs twice"));
                }
                covered[i] = true;
            }
        }
        if let Some(i) = covered.iter().position(|c| !c) {
            return Err(format!("prelude op {i} is in no lane and not in the rest"));
        }
        for o in &self.outputs {
            if let Some(t) = o.samples {
                let terms = o.var.terms.len();
                let end = t.start as usize + (1 + terms) * t.n as usize;
                let supports_ok = self.sample_supports[t.supports as usize..]
                    .iter()
                    .take(terms)
                    .all(|(a, b)| a <= b && *b <= t.n);
                // A sorted support of `len` samples: its rows and levels in range.
                let sorted_ok = |r: &MomentTerm, len: u32| {
                    r.len == len
                        && r.below_max <= r.len
                        && ((r.rows + r.len) as usize) < self.sample_moments.len()
                        && self
                            .sample_levels
                            .get(r.levels as usize..(r.levels + r.len) as usize)
                            .is_some_and(|l| l.iter().all(|&j| j <= r.len))
                };
                let moments_ok = t.moments.is_none_or(|m| {
                    let per_term = self
                        .sample_moment_terms
                        .get(m.terms as usize..m.terms as usize + terms);
                    let rows_ok = per_term.is_some_and(|per_term| {
                        per_term
                            .iter()
                            .zip(&self.sample_supports[t.supports as usize..])
                            .all(|(r, &(a, b))| sorted_ok(r, b - a))
                    });
                    let overlaps = self
                        .sample_overlaps
                        .get(m.overlaps.0 as usize..m.overlaps.1 as usize);
                    // Each pair: two of the run's terms, sorted over the run.
                    let pair_ok = |r: &Overlap, p: &SamplePair| {
                        p.mask.count_ones() == 2
                            && p.mask & !r.mask == 0
                            && self
                                .sample_moment_terms
                                .get(p.term as usize)
                                .is_some_and(|t| sorted_ok(t, r.last - r.first))
                    };
                    rows_ok
                        && overlaps.is_some_and(|v| {
                            v.iter().all(|r| {
                                r.first < r.last
                                    && r.last <= t.n
                                    && (terms >= 64 || r.mask >> terms == 0)
                                    && self
                                        .sample_pairs
                                        .get(r.pairs.0 as usize..r.pairs.1 as usize)
                                        .is_some_and(|ps| ps.iter().all(|p| pair_ok(r, p)))
                            })
                        })
                });
                if end > self.sample_values.len() || !supports_ok || !moments_ok {
                    return Err(format!(
                        "output {}: its sample table is out of range",
                        o.var.name
                    ));
                }
            }
            if let Some(p) = o.pairs {
                // Two of the output's terms per pair, three per triple, every range in
                // bounds, and every term a polyline.
                let within = |m: u64, bits: u32| {
                    m.count_ones() == bits
                        && (o.var.terms.len() >= 64 || m >> o.var.terms.len() == 0)
                };
                let pairs = self.term_pairs.get(p.pairs.0 as usize..p.pairs.1 as usize);
                let triples = self
                    .term_triples
                    .get(p.triples.0 as usize..p.triples.1 as usize);
                let ok = pairs.is_some_and(|v| {
                    v.iter().all(|q| {
                        within(q.mask, 2)
                            && q.polyline.start < q.polyline.end
                            && q.polyline.end as usize <= self.polylines.len()
                    })
                }) && triples.is_some_and(|v| v.iter().all(|&m| within(m, 3)))
                    && p.unclipped.1 - p.unclipped.0 == o.var.terms.len() as u32
                    && p.unclipped.1 as usize <= self.term_unclipped.len()
                    && o.var
                        .terms
                        .clone()
                        .all(|t| self.terms[t as usize].polyline.is_some());
                if !ok {
                    return Err(format!(
                        "output {}: its term pairs are out of range",
                        o.var.name
                    ));
                }
            }
        }
        let prelude_slots: Vec<Slot> = self.prelude.iter().map(|op| op.out()).collect();
        for (bi, b) in self.blocks.iter().enumerate() {
            let Some(index) = &b.index else { continue };
            for n in &index.nodes {
                if !prelude_slots.contains(&n.slot) {
                    return Err(format!(
                        "block {bi}: the index reads s{}, which the prelude does not write",
                        n.slot
                    ));
                }
                if n.children.end as usize > index.nodes.len()
                    || n.rules.end as usize > index.rules.len()
                {
                    return Err(format!("block {bi}: an index node is out of range"));
                }
            }
            let mut all: Vec<u32> = index.rules.iter().chain(&index.others).copied().collect();
            all.sort_unstable();
            if all != b.rules.clone().collect::<Vec<_>>() {
                return Err(format!(
                    "block {bi}: the index does not hold each rule once"
                ));
            }
        }
        for t in &self.terms {
            if t.params.end as usize > self.params.len() {
                return Err(format!("term {}: parameters out of range", t.name));
            }
            if let Some(f) = t.formula {
                if f as usize >= self.formulas.len() {
                    return Err(format!("term {}: no formula {f}", t.name));
                }
            }
        }
        Ok(())
    }

    pub fn input_named(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| v.name == name)
    }

    pub fn output_named(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|v| v.var.name == name)
    }

    pub fn term_params(&self, term: u32) -> &[f64] {
        let t = &self.terms[term as usize];
        &self.params[t.params.start as usize..t.params.end as usize]
    }

    /// A rule's conclusions.
    pub fn conclusions_of(&self, rule: &PlanRule) -> &[PlanConclusion] {
        &self.conclusions[rule.conclusions.start as usize..rule.conclusions.end as usize]
    }
}

struct Lowering<'a> {
    plan: Plan,
    sources: &'a SourceMap,
    /// Slots already holding an input's membership of a term.
    fuzzified: HashMap<(u32, u32), Slot>,
    /// The global index of each variable's first term.
    input_terms: Vec<u32>,
    output_terms: Vec<u32>,
}

impl Lowering<'_> {
    fn location(&mut self, span: crate::source::Span) -> u32 {
        self.plan.locations.push(self.sources.short_location(span));
        self.plan.locations.len() as u32 - 1
    }

    fn slot(&mut self) -> Slot {
        self.plan.slots += 1;
        self.plan.slots - 1
    }

    fn var(&mut self, v: &Variable) -> PlanVar {
        let start = self.plan.terms.len() as u32;
        for t in &v.terms {
            let p0 = self.plan.params.len() as u32;
            self.plan.params.extend_from_slice(&t.params);
            let location = self.location(t.span);
            self.plan.terms.push(PlanTerm {
                name: format!("{}.{}", v.name, t.name),
                shape: t.shape,
                params: p0..self.plan.params.len() as u32,
                height: t.height,
                formula: None,
                polyline: None,
                location,
            });
        }
        let location = self.location(v.span);
        PlanVar {
            name: v.name.clone(),
            lo: v.lo,
            hi: v.hi,
            unit: v.unit,
            enabled: v.enabled,
            lock_range: v.lock_range,
            terms: start..self.plan.terms.len() as u32,
            location,
        }
    }

    /// The prelude: every membership of an enabled input that a condition reads, once
    /// per (input, term), in the order the rules read them. The triangles, trapezoids and
    /// ramps come first, grouped by shape four at a time into [`Lanes`] of four
    /// consecutive slots; the rest follow, in `prelude_rest`.
    fn prelude(&mut self, model: &Model) {
        fn props(c: &Condition, out: &mut Vec<(u32, TermId)>) {
            match c {
                Condition::Prop {
                    var: VarRef::Input(i),
                    term: Some(t),
                    ..
                } => out.push((i.0, *t)),
                Condition::Not(a) => props(a, out),
                Condition::And(a, b) | Condition::Or(a, b) => {
                    props(a, out);
                    props(b, out);
                }
                _ => {}
            }
        }
        let mut read = Vec::new();
        for b in model.blocks.iter().chain(&model.contexts) {
            for r in &b.rules {
                props(&r.condition, &mut read);
            }
        }
        let mut used: Vec<(u32, u32)> = Vec::new();
        for (i, t) in read {
            let term = self.global_term(VarRef::Input(InputId(i)), t);
            if self.plan.inputs[i as usize].enabled && !used.contains(&(i, term)) {
                used.push((i, term));
            }
        }
        let tol = Tol::of(self.plan.profile);
        // Per shape: each lane's input, term, parameters, height and sign.
        type Lane = (u32, u32, [f64; 4], f64, f64);
        let mut groups: [Vec<Lane>; 3] = Default::default();
        let mut rest = Vec::new();
        for (input, term) in used {
            let t = &self.plan.terms[term as usize];
            let p = &self.plan.params[t.params.start as usize..t.params.end as usize];
            match LaneShape::of(t.shape, p, t.height, tol) {
                Some((shape, params, sign)) => {
                    groups[shape as usize].push((input, term, params, t.height, sign))
                }
                None => rest.push((input, term)),
            }
        }
        let shapes = [LaneShape::Triangle, LaneShape::Trapezoid, LaneShape::Ramp];
        for (shape, group) in shapes.into_iter().zip(&groups) {
            for chunk in group.chunks(4) {
                let base = self.plan.slots;
                self.plan.slots += 4;
                let mut l = Lanes {
                    shape,
                    len: chunk.len() as u32,
                    input: [0; 4],
                    out: [base, base + 1, base + 2, base + 3],
                    params: [[0.0; 4]; 4],
                    height: [0.0; 4],
                    sign: [1.0; 4],
                };
                for k in 0..4 {
                    let (input, _, params, height, sign) = chunk[k.min(chunk.len() - 1)];
                    l.input[k] = input;
                    for (i, v) in params.into_iter().enumerate() {
                        l.params[i][k] = v;
                    }
                    l.height[k] = height;
                    l.sign[k] = sign;
                }
                for (k, &(input, term, ..)) in chunk.iter().enumerate() {
                    self.fuzzify(input, term, l.out[k]);
                }
                self.plan.prelude_lanes.push(l);
            }
        }
        for (input, term) in rest {
            self.plan.prelude_rest.push(self.plan.prelude.len() as u32);
            let out = self.slot();
            self.fuzzify(input, term, out);
        }
    }

    /// The prelude op of `input`'s `term`, writing `out`.
    fn fuzzify(&mut self, input: u32, term: u32, out: Slot) {
        self.plan.prelude.push(Op::Fuzzify { input, term, out });
        self.fuzzified.insert((input, term), out);
    }

    /// Tabulates an output's memberships at its sample points when its defuzzifier
    /// samples them in order (centroid, the maxima) and no term depends on the inputs.
    fn sample_table(&mut self, o: usize) {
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
        let terms = out.var.terms.clone();
        let n_terms = terms.len();
        let (lo, hi) = (out.var.lo, out.var.hi);
        let parametric = terms.clone().all(|t| {
            !matches!(
                self.plan.terms[t as usize].shape,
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
            let term = &self.plan.terms[t as usize];
            let p = &self.plan.params[term.params.start as usize..term.params.end as usize];
            let row = self.plan.sample_values.len();
            for i in 0..n {
                // The sample point exactly as the defuzzifiers compute it.
                let x = lo + (i as f64 + 0.5) * dx;
                let v = fuzzy::membership(term.shape, p, term.height, x, tol);
                self.plan.sample_values.push(v);
            }
            // 0 is the identity of every s-norm and absorbs in every t-norm: samples
            // where the term is 0 change no aggregate.
            let values = &self.plan.sample_values[row..];
            let first = values.iter().position(|v| *v != 0.0).unwrap_or(n);
            let last = values
                .iter()
                .rposition(|v| *v != 0.0)
                .map(|i| i + 1)
                .unwrap_or(first);
            self.plan.sample_supports.push((first as u32, last as u32));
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
    fn sample_moments(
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
        let spans: Vec<(u32, u32)> =
            plan.sample_supports[supports as usize..supports as usize + terms].to_vec();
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
        let first_overlap = plan.sample_overlaps.len() as u32;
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
            let first_pair = plan.sample_pairs.len() as u32;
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
                pairs: (first_pair, plan.sample_pairs.len() as u32),
            });
        }
        Some(SampleMoments {
            terms: first_term,
            overlaps: (first_overlap, plan.sample_overlaps.len() as u32),
        })
    }

    /// The overlaps of output `o`'s terms, for an exact centroid under maximum
    /// aggregation of at most 64 terms, all piecewise linear, none below 0.
    fn term_pairs(&mut self, o: usize) -> Option<TermPairs> {
        let plan = &mut self.plan;
        let out = &plan.outputs[o];
        let exact = out.defuzzifier == Some(Defuzzifier::Centroid { resolution: None });
        if !(exact && out.aggregation == Some(SNorm::Maximum) && out.var.terms.len() <= 64) {
            return None;
        }
        let mut lines = Vec::new();
        for t in out.var.terms.clone() {
            let r = plan.terms[t as usize].polyline.clone()?;
            let v = plan.polylines[r.start as usize..r.end as usize].to_vec();
            if v.iter().any(|p| !(p[1] >= 0.0 && p[1].is_finite())) {
                return None;
            }
            lines.push(v);
        }
        let (lo, hi) = (out.var.lo, out.var.hi);
        let unclipped = |v: &[[f64; 2]]| fuzzy::unclipped_moments(v, lo, hi);
        let first_term = plan.term_unclipped.len() as u32;
        plan.term_unclipped
            .extend(lines.iter().map(|v| unclipped(v)));
        let first_pair = plan.term_pairs.len() as u32;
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
        let pairs: Vec<u64> = plan.term_pairs[first_pair as usize..]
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
        let first_triple = plan.term_triples.len() as u32;
        plan.term_triples.extend(triples);
        Some(TermPairs {
            pairs: (first_pair, plan.term_pairs.len() as u32),
            triples: (first_triple, plan.term_triples.len() as u32),
            unclipped: (first_term, plan.term_unclipped.len() as u32),
        })
    }

    /// The vertices of a piecewise-linear term with finite parameters.
    fn polyline(&mut self, t: u32) {
        let term = &self.plan.terms[t as usize];
        let p = &self.plan.params[term.params.start as usize..term.params.end as usize];
        let h = term.height;
        if p.iter().any(|v| !v.is_finite()) {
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
        self.plan.terms[t as usize].polyline = Some(start..self.plan.polylines.len() as u32);
    }

    fn formulas(&mut self, model: &Model) {
        let vars = model
            .inputs
            .iter()
            .enumerate()
            .map(|(i, v)| (v, self.input_terms[i]))
            .chain(
                model
                    .outputs
                    .iter()
                    .enumerate()
                    .map(|(o, v)| (&v.var, self.output_terms[o])),
            )
            .collect::<Vec<_>>();
        for (v, first) in vars {
            for (k, t) in v.terms.iter().enumerate() {
                if let Some(f) = &t.formula {
                    let mut code = Vec::new();
                    postfix(f, &mut code);
                    self.plan.formulas.push(code);
                    self.plan.terms[first as usize + k].formula =
                        Some(self.plan.formulas.len() as u32 - 1);
                }
            }
        }
    }

    fn global_term(&self, var: VarRef, term: TermId) -> u32 {
        match var {
            VarRef::Input(i) => self.input_terms[i.0 as usize] + term.0,
            VarRef::Output(o) => self.output_terms[o.0 as usize] + term.0,
        }
    }

    fn block(&mut self, b: &RuleBlock) {
        let index = self.plan.blocks.len() as u32;
        let first_rule = self.plan.rules.len() as u32;
        for r in &b.rules {
            let ops_start = self.plan.ops.len() as u32;
            let condition = self.condition(&r.condition, b);
            let c0 = self.plan.conclusions.len() as u32;
            for c in &r.conclusions {
                let h0 = self.plan.hedges.len() as u32;
                let (target, term) = match c {
                    Conclusion::Term {
                        output,
                        hedges,
                        term,
                    } => {
                        self.plan.hedges.extend_from_slice(hedges);
                        (
                            Target::Output(output.0),
                            self.global_term(VarRef::Output(*output), *term),
                        )
                    }
                    Conclusion::Behaviour(bid) => (Target::Behaviour(bid.0), 0),
                };
                self.plan.conclusions.push(PlanConclusion {
                    target,
                    term,
                    hedges: h0..self.plan.hedges.len() as u32,
                });
            }
            let location = self.location(r.span);
            self.plan.rules.push(PlanRule {
                block: index,
                ops: ops_start..self.plan.ops.len() as u32,
                condition,
                weight: r.weight,
                conclusions: c0..self.plan.conclusions.len() as u32,
                location,
            });
        }
        let location = self.location(b.span);
        let index = self.index(b, first_rule);
        self.plan.blocks.push(PlanBlock {
            name: b.name.clone(),
            enabled: b.enabled,
            rules: first_rule..self.plan.rules.len() as u32,
            activation: b.activation,
            implication: b.implication,
            conjunction: b.conjunction,
            index,
            location,
        });
    }

    /// The factor slots of a conjunction of plain input propositions, left to right.
    fn factors(&self, c: &Condition, out: &mut Vec<Slot>) -> bool {
        match c {
            Condition::And(a, b) => self.factors(a, out) && self.factors(b, out),
            Condition::Prop {
                var: VarRef::Input(i),
                hedges,
                term: Some(t),
            } if hedges.is_empty() && self.plan.inputs[i.0 as usize].enabled => {
                let term = self.global_term(VarRef::Input(*i), *t);
                match self.fuzzified.get(&(i.0, term)) {
                    Some(s) => {
                        out.push(*s);
                        true
                    }
                    None => false,
                }
            }
            _ => false,
        }
    }

    /// The trie of a block's conjunctive rules. Only left-deep conjunctions
    /// (`a and b and c`, not `a and (b and c)`) enter it, so that folding the t-norm
    /// along a trie path computes what the rule's ops compute, in the same order (which
    /// matters for rounding and for NaN).
    fn index(&self, b: &RuleBlock, first_rule: u32) -> Option<RuleIndex> {
        if b.rules.len() < INDEX_MIN_RULES {
            return None;
        }
        // Build the trie with owned children, then flatten it breadth first.
        struct Node {
            slot: Slot,
            children: Vec<usize>,
            rules: Vec<u32>,
        }
        let mut nodes: Vec<Node> = Vec::new();
        let mut roots: Vec<usize> = Vec::new();
        let mut others = Vec::new();
        for (k, r) in b.rules.iter().enumerate() {
            let id = first_rule + k as u32;
            let mut f = Vec::new();
            if r.weight <= 0.0
                || !left_deep(&r.condition)
                || !self.factors(&r.condition, &mut f)
                || f.is_empty()
            {
                others.push(id);
                continue;
            }
            let mut parent: Option<usize> = None;
            for slot in f {
                let list = match parent {
                    None => &roots,
                    Some(p) => &nodes[p].children,
                };
                let n = match list.iter().copied().find(|&n| nodes[n].slot == slot) {
                    Some(n) => n,
                    None => {
                        nodes.push(Node {
                            slot,
                            children: Vec::new(),
                            rules: Vec::new(),
                        });
                        let n = nodes.len() - 1;
                        match parent {
                            None => roots.push(n),
                            Some(p) => nodes[p].children.push(n),
                        }
                        n
                    }
                };
                parent = Some(n);
            }
            if let Some(leaf) = parent {
                nodes[leaf].rules.push(id);
            }
        }
        if others.len() == b.rules.len() {
            return None;
        }
        let mut flat: Vec<IndexNode> = Vec::with_capacity(nodes.len());
        let mut rules = Vec::new();
        let mut order: Vec<usize> = roots.clone();
        let mut queue_pos = 0;
        // Breadth first: each node's children are consecutive.
        let mut position = vec![0u32; nodes.len()];
        while queue_pos < order.len() {
            let n = order[queue_pos];
            position[n] = queue_pos as u32;
            order.extend(nodes[n].children.iter().copied());
            queue_pos += 1;
        }
        for &n in &order {
            let r0 = rules.len() as u32;
            rules.extend(nodes[n].rules.iter().copied());
            let children = match (nodes[n].children.first(), nodes[n].children.last()) {
                (Some(f), Some(l)) => position[*f]..position[*l] + 1,
                _ => 0..0,
            };
            flat.push(IndexNode {
                slot: nodes[n].slot,
                children,
                rules: r0..rules.len() as u32,
            });
        }
        Some(RuleIndex {
            nodes: flat,
            roots: 0..roots.len() as u32,
            rules,
            others,
        })
    }

    /// Emits the ops of a condition; returns the slot holding its value.
    fn condition(&mut self, c: &Condition, b: &RuleBlock) -> Slot {
        match c {
            Condition::Prop { var, hedges, term } => {
                let enabled = match var {
                    VarRef::Input(i) => self.plan.inputs[i.0 as usize].enabled,
                    VarRef::Output(o) => self.plan.outputs[o.0 as usize].var.enabled,
                };
                if !enabled {
                    // A disabled variable's proposition is 0, hedges and all (fuzzylite).
                    let out = self.slot();
                    self.plan.ops.push(Op::Const { value: 0.0, out });
                    return out;
                }
                let mut slot = match (var, term) {
                    (_, None) => {
                        let out = self.slot();
                        self.plan.ops.push(Op::Const { value: 1.0, out });
                        out
                    }
                    (VarRef::Input(i), Some(t)) => {
                        let term = self.global_term(*var, *t);
                        // The prelude holds every membership a condition reads.
                        *self
                            .fuzzified
                            .get(&(i.0, term))
                            .expect("a membership of the prelude")
                    }
                    (VarRef::Output(o), Some(t)) => {
                        let term = self.global_term(*var, *t);
                        let out = self.slot();
                        self.plan.ops.push(Op::OutputDegree {
                            output: o.0,
                            term,
                            out,
                        });
                        out
                    }
                };
                // `any` is written last and applies first; hedges apply right to left.
                for h in hedges.iter().rev() {
                    if *h == Hedge::Any && term.is_none() {
                        continue;
                    }
                    let out = self.slot();
                    self.plan.ops.push(Op::Hedge {
                        hedge: *h,
                        arg: slot,
                        out,
                    });
                    slot = out;
                }
                slot
            }
            Condition::Not(inner) => {
                let arg = self.condition(inner, b);
                let out = self.slot();
                self.plan.ops.push(Op::Complement { arg, out });
                out
            }
            Condition::And(x, y) => {
                let a = self.condition(x, b);
                let bb = self.condition(y, b);
                let out = self.slot();
                // The checker refuses `and` under `conjunction none`.
                let norm = b.conjunction.unwrap_or(TNorm::Minimum);
                self.plan.ops.push(Op::And {
                    norm,
                    a,
                    b: bb,
                    out,
                });
                out
            }
            Condition::Or(x, y) => {
                let a = self.condition(x, b);
                let bb = self.condition(y, b);
                let out = self.slot();
                let norm = b.disjunction.unwrap_or(SNorm::Maximum);
                self.plan.ops.push(Op::Or {
                    norm,
                    a,
                    b: bb,
                    out,
                });
                out
            }
            Condition::Always => {
                let out = self.slot();
                self.plan.ops.push(Op::Const { value: 1.0, out });
                out
            }
        }
    }
}

fn postfix(f: &Formula, code: &mut Vec<FormulaOp>) {
    match f {
        Formula::Number(v) => code.push(FormulaOp::Number(*v)),
        Formula::X => code.push(FormulaOp::X),
        Formula::Var(VarRef::Input(i)) => code.push(FormulaOp::Input(i.0)),
        Formula::Var(VarRef::Output(o)) => code.push(FormulaOp::Output(o.0)),
        Formula::Neg(a) => {
            postfix(a, code);
            code.push(FormulaOp::Neg);
        }
        Formula::Binary(op, a, b) => {
            postfix(a, code);
            postfix(b, code);
            code.push(FormulaOp::Binary(*op));
        }
        Formula::Call(func, args) => {
            for a in args {
                postfix(a, code);
            }
            code.push(if args.len() == 2 {
                FormulaOp::Call2(*func)
            } else {
                FormulaOp::Call1(*func)
            });
        }
    }
}
