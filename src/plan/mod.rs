//! Model to Plan: flat arrays of ops over numbered slots, parameters in one contiguous
//! array, names and source lines in side tables.
//!
//! Architecture Invariant: an op reads only slots written by ops before it, and no op
//! holds a pointer, a string or a trait object. [`Plan::validate`] checks the first;
//! lowering runs it in debug builds and the tests run it on every plan.

mod analysis;
mod id;
pub mod json;
mod listing;
mod lower;
mod validate;

pub use analysis::{Analysis, BlockClass, Closed, Fire, OutputClass, RuleClass, Shortcut, Sizes};
pub use id::{Id, Ids, Slot};

use std::ops::Range;

pub use crate::fuzzy::LaneShape;
use crate::fuzzy::Tol;
use crate::model::*;
use crate::units::Unit;

/// A compiled fuzzy system.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Plan {
    pub(crate) name: String,
    pub(crate) kind: FileKind,
    pub(crate) profile: Profile,
    pub(crate) inputs: Vec<PlanVar>,
    pub(crate) outputs: Vec<PlanOutput>,
    /// A supervisor's behaviours: its contexts conclude these.
    pub(crate) behaviours: Vec<String>,
    /// Every term of every variable; a variable's `terms` range indexes here.
    pub(crate) terms: Vec<PlanTerm>,
    /// Term parameters, contiguous; a term's `params` range indexes here.
    pub(crate) params: Vec<f64>,
    /// `function` formulas in postfix form.
    pub(crate) formulas: Vec<Vec<FormulaOp>>,
    /// Tabulated memberships of sampled outputs; see [`SampleTable`].
    pub(crate) sample_values: Vec<f64>,
    /// Where each tabulated term's membership is not 0.
    pub(crate) sample_supports: Vec<Range<u32>>,
    /// Per term of a tabulated centroid, its support's memberships sorted, with running
    /// sums; see [`SampleMoments`].
    pub(crate) sample_moments: Vec<MomentRow>,
    /// Per term of a tabulated centroid (and per pair of an overlap run, see
    /// [`SamplePair`]): where its rows and levels begin.
    pub(crate) sample_moment_terms: Vec<MomentTerm>,
    /// Per term of a tabulated centroid, a level index into its sorted rows; see
    /// [`MomentTerm`].
    pub(crate) sample_levels: Vec<u32>,
    /// Runs of samples where two or more terms of a tabulated centroid are not 0; see
    /// [`SampleMoments`].
    pub(crate) sample_overlaps: Vec<Overlap>,
    /// The pairs of terms of overlap runs; see [`SamplePair`].
    pub(crate) sample_pairs: Vec<SamplePair>,
    /// Vertices `[x, y]` (height included) of piecewise-linear output terms, sorted by x;
    /// the membership is constant beyond the first and last. A term's `polyline` range
    /// indexes here.
    pub(crate) polylines: Vec<[f64; 2]>,
    /// Overlapping pairs of terms of exact centroids; see [`TermPairs`].
    pub(crate) term_pairs: Vec<TermPair>,
    /// Triples of terms that may overlap at one point, as masks; see [`TermPairs`].
    pub(crate) term_triples: Vec<u64>,
    /// Per term of an exact centroid's output, `[top, ∫, ∫ x]`: its moments at any
    /// degree at or above `top`, which clips nothing
    /// ([`fuzzy::unclipped_moments`]); see [`TermPairs`].
    pub(crate) term_unclipped: Vec<[f64; 3]>,
    /// Memberships of inputs: computed once per evaluation, before any rule.
    pub(crate) prelude: Vec<Op>,
    /// The prelude's triangles, trapezoids and ramps with finite parameters, grouped by
    /// shape four at a time; see [`Lanes`].
    pub(crate) prelude_lanes: Vec<Lanes>,
    /// The rest of the prelude, as indices into `prelude`.
    pub(crate) prelude_rest: Vec<u32>,
    /// The ops of every rule, in order; a rule's `ops` range indexes here.
    pub(crate) ops: Vec<Op>,
    pub(crate) rules: Vec<PlanRule>,
    pub(crate) conclusions: Vec<PlanConclusion>,
    /// Hedges of conclusions; a conclusion's `hedges` range indexes here.
    pub(crate) hedges: Vec<Hedge>,
    pub(crate) blocks: Vec<PlanBlock>,
    /// How many slots the evaluator needs.
    pub(crate) slots: u32,
    /// The side table of source locations: `file:line` of each term and rule.
    pub(crate) locations: Vec<String>,
    /// What the evaluator needs to know beyond the ops, computed from the rest.
    pub(crate) analysis: Analysis,
}

/// A variable's universe and options.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct PlanVar {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub unit: Option<Unit>,
    pub enabled: bool,
    pub lock_range: bool,
    pub terms: Ids<PlanTerm>,
    /// Index into `Plan::locations`.
    pub location: u32,
}

/// An output and how it becomes a number.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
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
/// at the lower degree. `pairs` ranges over `Plan::term_pairs`: the pairs of terms
/// whose minimum is above 0 somewhere. `triples` ranges over `Plan::term_triples`: the
/// three terms of a triangle of such pairs, which may be above 0 at one point (the sum
/// does not serve where all three are entries).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct TermPairs {
    pub(crate) pairs: Ids<TermPair>,
    pub(crate) triples: Ids<u64>,
    /// Per term of the output, into `Plan::term_unclipped`: its moments where a degree
    /// clips nothing.
    pub(crate) unclipped: Ids<[f64; 3]>,
}

/// Two terms of an output (bits of `mask`: the output's terms) and their minimum, a
/// polyline in `Plan::polylines` with a term's conventions (constant beyond its ends;
/// two vertices at one x for a jump).
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct TermPair {
    pub(crate) mask: u64,
    pub(crate) polyline: Range<u32>,
    /// Its moments where a degree clips nothing
    /// ([`fuzzy::unclipped_moments`]).
    pub(crate) unclipped: [f64; 3],
}

/// Memberships at the sample points `xᵢ = lo + (i + ½) dx`, in `Plan::sample_values`
/// from `start`: the `n` points, then `n` values per term of the output.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct SampleTable {
    pub start: u32,
    pub n: u32,
    /// Per term, from `Plan::sample_supports` at this index: the sample indices
    /// `[first, last)` outside of which its membership is 0.
    pub supports: u32,
    /// For a centroid whose tabulated memberships are finite and not negative: what
    /// computes its sums without visiting every sample.
    pub moments: Option<SampleMoments>,
}

/// A sampled centroid in closed form. Clipped at degree `d`, a term's support of `m`
/// samples sums to `sum[j] + d (m - j)`, and its first moment to `moment[j] + d rest_x[j]`,
/// where `j` counts its memberships below `d`: its rows in `Plan::sample_moments` (see
/// [`MomentTerm`]) hold those sums for every `j`. Where terms overlap, the aggregate is
/// their maximum, not their sum: the runs in `Plan::sample_overlaps`
/// (`overlaps`) say where to subtract the rest, which for two entries
/// under minimum implication their pair's sorted minimum gives in one search
/// ([`SamplePair`]).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct SampleMoments {
    /// Into `Plan::sample_moment_terms`, one per term of the output.
    pub(crate) terms: u32,
    pub(crate) overlaps: Ids<Overlap>,
}

/// Where a term's sorted support lies: `len + 1` rows in `Plan::sample_moments` from
/// `rows`, and `len` levels in `Plan::sample_levels` from `levels`. Level `b` is the
/// first row whose value `v` has `⌊v · scale⌋ ≥ b`: no row before it reaches a `d` with
/// `⌊d · scale⌋ = b`, so the count below `d` is a short scan from there.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct MomentTerm {
    pub(crate) rows: u32,
    pub(crate) levels: u32,
    pub(crate) len: u32,
    /// `len` over the largest membership.
    pub(crate) scale: f64,
    /// The largest membership, and how many are below it.
    pub(crate) max: f64,
    pub(crate) below_max: u32,
}

/// Row `j` of a term's sorted support (see [`SampleMoments`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct MomentRow {
    /// The `j`-th smallest membership (from 0); +∞ in the last row.
    pub(crate) value: f64,
    /// Σ y over the `j` smallest memberships.
    pub(crate) sum: f64,
    /// Σ x y over the `j` smallest.
    pub(crate) moment: f64,
    /// Σ x over the others.
    pub(crate) rest_x: f64,
}

/// Samples `[first, last)` where the terms in `mask` (bit `k`: the output's term `k`), and
/// no others, are all not 0. `pairs` ranges over `Plan::sample_pairs`: for a run of at
/// most four terms, each pair's minimum over the run, sorted as a term's support is.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Overlap {
    pub(crate) first: u32,
    pub(crate) last: u32,
    pub(crate) mask: u64,
    pub(crate) pairs: Ids<SamplePair>,
}

/// Two terms of an overlap run (`mask`, two bits) and their minimum over it, as a term
/// of `Plan::sample_moment_terms` (`term`). Under minimum implication
/// `min(min(μ₁, d₁), min(μ₂, d₂)) = min(min(μ₁, μ₂), min(d₁, d₂))`: what two entries
/// count twice over the run is that minimum clipped at the lower degree, whose sums
/// the rows give as a term's.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct SamplePair {
    pub(crate) mask: u64,
    pub(crate) term: u32,
}

/// Four prelude memberships of one shape, computed together without branches (the same
/// operations as one at a time, so the same numbers): `out[k] = μ(sign[k] · x)` with
/// `x = inputs[input[k]]`. A falling ramp is the rising ramp of `-x`, so its parameters
/// are negated and its sign is -1; every other sign is 1. The four slots are
/// consecutive, so that the four are stored at once. A group of `len` < 4 repeats its
/// last lane into slots nothing else writes or reads.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Lanes {
    pub(crate) shape: LaneShape,
    /// How many lanes are memberships of the prelude (the rest repeat the last).
    pub(crate) len: u32,
    pub(crate) input: [Id<PlanVar>; 4],
    pub(crate) out: [Slot; 4],
    /// `params[i][k]`: parameter `i` of lane `k` (a ramp's start and end, then unused).
    pub(crate) params: [[f64; 4]; 4],
    pub(crate) height: [f64; 4],
    pub(crate) sign: [f64; 4],
}

/// A membership function with its parameters.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct PlanTerm {
    /// `variable.term`, for listings and traces.
    pub(crate) name: String,
    pub(crate) shape: ShapeKind,
    pub(crate) params: Range<u32>,
    pub(crate) height: f64,
    /// Index into `Plan::formulas` for a `function` term.
    pub(crate) formula: Option<u32>,
    /// The term's vertices in `Plan::polylines`, for piecewise-linear output terms.
    pub(crate) polyline: Option<Range<u32>>,
    pub(crate) location: u32,
}

/// One step of a `function` formula, evaluated on a small stack.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum FormulaOp {
    Number(f64),
    X,
    Input(Id<PlanVar>),
    Output(Id<PlanOutput>),
    Neg,
    Binary(BinOp),
    Call1(Func),
    Call2(Func),
}

/// An operation writing one slot.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Op {
    /// `out = μ_term(input)`: `distance is near`.
    Fuzzify {
        input: Id<PlanVar>,
        term: Id<PlanTerm>,
        out: Slot,
    },
    /// `out` = how far `term` of an output is activated so far: `power is LOW`.
    OutputDegree {
        output: Id<PlanOutput>,
        term: Id<PlanTerm>,
        out: Slot,
    },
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
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct PlanRule {
    pub(crate) block: Id<PlanBlock>,
    pub(crate) ops: Range<u32>,
    /// The slot holding the condition's value once `ops` ran.
    pub(crate) condition: Slot,
    pub(crate) weight: f64,
    pub(crate) conclusions: Range<u32>,
    pub(crate) location: u32,
}

/// What a conclusion sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Target {
    Output(Id<PlanOutput>),
    Behaviour(u32),
}

/// `steering is very F`: a target, a term (for outputs) and hedges.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct PlanConclusion {
    pub(crate) target: Target,
    /// The term, global index into `Plan::terms`; unused for a behaviour.
    pub(crate) term: Id<PlanTerm>,
    pub(crate) hedges: Range<u32>,
}

/// A rule block's rules and how they are activated.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct PlanBlock {
    pub(crate) name: Option<String>,
    pub(crate) enabled: bool,
    pub(crate) rules: Ids<PlanRule>,
    pub(crate) activation: Activation,
    pub(crate) implication: Option<TNorm>,
    /// The t-norm of `and` (`None`: `conjunction none`, which no rule then uses).
    pub(crate) conjunction: Option<TNorm>,
    /// For a large block, the rules indexed by their factors, so that rules a zero
    /// membership rules out are never evaluated.
    pub(crate) index: Option<RuleIndex>,
    pub(crate) location: u32,
}

/// A trie over the factors of a block's conjunctive rules.
///
/// A rule whose condition is a conjunction (any t-norm) of plain input propositions, no
/// hedges, over terms whose memberships lie in [0, 1], has a degree of at most 0 when
/// one of its factors is at most 0 (0 absorbs in every t-norm on [0, 1], and
/// fuzzylite's tolerance can make a membership slightly negative): it cannot fire. A
/// term that can leave [0, 1] (a function, a discrete point at -5) is no factor. The
/// trie holds such rules under the sequence of their factor slots; an evaluation walks
/// only the branches whose slots are above 0 (or NaN), and evaluates the rules it
/// reaches and the block's other rules, in rule order. A proportional block, which sums
/// every degree, has no trie unless its t-norm lets a factor of 0 absorb a NaN one.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct RuleIndex {
    pub(crate) nodes: Vec<IndexNode>,
    /// The nodes of the first factor.
    pub(crate) roots: Range<u32>,
    /// The rules each node ends, as ranges of `rules`.
    pub(crate) rules: Vec<Id<PlanRule>>,
    /// The block's rules the trie cannot hold, evaluated always.
    pub(crate) others: Vec<Id<PlanRule>>,
}

impl PlanBlock {
    /// Whether its rules are indexed by their factors (a [`RuleIndex`]).
    pub fn is_indexed(&self) -> bool {
        self.index.is_some()
    }
}

impl RuleIndex {
    /// The rules ending at `node`.
    pub(crate) fn rules_of(&self, node: &IndexNode) -> &[Id<PlanRule>] {
        &self.rules[node.rules.start as usize..node.rules.end as usize]
    }
}

/// One factor of the trie: a slot, the nodes of the next factor, the rules ending here.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct IndexNode {
    pub(crate) slot: Slot,
    pub(crate) children: Range<u32>,
    pub(crate) rules: Range<u32>,
}

/// What a plan shows outside the crate: its name, kind and profile, its variables, its
/// behaviours, rules and analysis, read-only. Everything else is lowering's, and
/// [`Plan::validate`] holds it together.
impl Plan {
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn kind(&self) -> FileKind {
        self.kind
    }

    pub fn profile(&self) -> Profile {
        self.profile
    }

    /// The inputs, in the order an evaluation takes them.
    pub fn inputs(&self) -> &[PlanVar] {
        &self.inputs
    }

    /// The outputs, in the order an evaluation gives them.
    pub fn outputs(&self) -> &[PlanOutput] {
        &self.outputs
    }

    /// A supervisor's behaviours, in the order of its strengths.
    pub fn behaviours(&self) -> &[String] {
        &self.behaviours
    }

    /// Every rule of every block, in order.
    pub fn rules(&self) -> &[PlanRule] {
        &self.rules
    }

    /// The rule blocks, a supervisor's contexts last.
    pub fn blocks(&self) -> &[PlanBlock] {
        &self.blocks
    }

    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }
}

impl Plan {
    pub fn input_named(&self, name: &str) -> Option<Id<PlanVar>> {
        self.inputs.iter().position(|v| v.name == name).map(Id::new)
    }

    /// Whether a conclusion with `hedges` to output `o` complements its term's
    /// membership under `profile matlab`: a plain `not` (a negative consequent index)
    /// on an output with an integral defuzzifier. MATLAB's `evalfis` evaluates 1 − μ(y)
    /// at every point, then the implication; over a weighted average it complements
    /// the degree, as every other profile does.
    pub fn complements(&self, o: Id<PlanOutput>, hedges: &[Hedge]) -> bool {
        self.profile == Profile::Matlab
            && matches!(hedges, [Hedge::Not])
            && self.outputs[o].defuzzifier.is_some_and(|d| d.is_integral())
    }

    pub fn output_named(&self, name: &str) -> Option<Id<PlanOutput>> {
        self.outputs
            .iter()
            .position(|v| v.var.name == name)
            .map(Id::new)
    }

    pub(crate) fn term_params(&self, term: Id<PlanTerm>) -> &[f64] {
        let t = &self.terms[term];
        &self.params[t.params.start as usize..t.params.end as usize]
    }

    /// A rule's conclusions.
    pub(crate) fn conclusions_of(&self, rule: &PlanRule) -> &[PlanConclusion] {
        &self.conclusions[rule.conclusions.start as usize..rule.conclusions.end as usize]
    }
}
