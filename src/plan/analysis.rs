//! What the evaluator needs to know of a plan beyond its ops: which outputs merge their
//! entries, keep them dense or have a closed-form centroid, which rules and blocks take
//! the evaluator's shorter paths, and how much scratch an evaluation needs. It depends
//! on the plan alone, so lowering computes it once ([`Analysis::of`], the last pass),
//! the listing shows it, and [`Plan::validate`] computes it again and compares.

use super::*;

/// The plan's classifications: side tables parallel to its outputs, rules, blocks and
/// conclusions.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Analysis {
    pub outputs: Vec<OutputClass>,
    pub rules: Vec<RuleClass>,
    pub blocks: Vec<BlockClass>,
    /// Per conclusion (as `Plan::conclusions`) to a dense output: where a lean rule's
    /// conclusion goes; the default for any other.
    pub fire: Vec<Fire>,
    /// The dense outputs without a closed form, whose defuzzifiers read entries.
    pub listed: Vec<Id<PlanOutput>>,
    /// Whether some input locks its range (a plain copy of the inputs serves if not).
    pub lock_inputs: bool,
    /// Whether an evaluation can read what the ones before it left: an output under
    /// `lock previous`, or a formula reading an output's value (the last evaluation's
    /// until its output is defuzzified). If not, rows evaluate independently.
    pub stateful: bool,
    /// The scratch an evaluation needs.
    pub sizes: Sizes,
}

/// How an output's conclusions are kept and its value computed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct OutputClass {
    /// Entries of one term merge: maximum aggregation and an integral defuzzifier.
    pub merge: bool,
    /// Its entries are kept dense, as a degree per term: a merging output of at most
    /// 64 terms whose conclusions all come under one implication, `implication`.
    pub dense: bool,
    /// The implication its conclusions come under, when one (or none) is shared.
    pub implication: Option<TNorm>,
    /// How a dense output's centroid is computed in closed form, if it is.
    pub closed: Option<Closed>,
    /// The conclusions that may add an entry to it.
    pub entries: usize,
}

/// How a dense output's centroid is computed in closed form: tabulated
/// ([`SampleMoments`], under product implication or minimum), or exact from its terms'
/// pairs ([`TermPairs`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Closed {
    Sampled { product: bool },
    Exact,
}

/// The paths a rule's conclusions may take.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct RuleClass {
    /// Every conclusion is plain (no hedge) and goes to a merging, enabled output, so
    /// that a kernel block adds them without the general trigger's cases.
    pub simple: bool,
    /// Simple, and every conclusion goes to a dense output (see [`Fire`]).
    pub lean: bool,
}

/// The paths a block may take.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct BlockClass {
    /// Its trie computes its rules' degrees itself: an indexed block under general
    /// activation with a conjunction, whose every conclusion goes to a merging output or
    /// to a behaviour. The maximum is exact and commutative, so the order the trie
    /// reaches its rules in cannot change a number.
    pub kernel: bool,
    /// A kernel block under the minimum whose rules are all lean and all in its trie.
    pub minimal: bool,
    /// A block under general activation without a trie: each rule runs its ops and
    /// its conclusions in turn, with no candidates gathered.
    pub straight: bool,
}

/// Where a lean rule's conclusion goes: its output, the global term, and the term's
/// bit among the output's terms.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Fire {
    pub output: Id<PlanOutput>,
    pub term: Id<PlanTerm>,
    pub bit: u64,
}

/// The largest of each kind of scratch an evaluation uses.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Sizes {
    /// The longest formula: its evaluation stack.
    pub formula: usize,
    /// The most parameters of an output term.
    pub params: usize,
    /// The most rules of a block.
    pub block_rules: usize,
    /// The most nodes of a block's trie.
    pub trie_nodes: usize,
    /// The most samples of an output's table.
    pub samples: usize,
}

/// A shorter path the plan offers the evaluator: each computes what the general path
/// computes, so a plan without it gives the same numbers, more slowly (bit for bit
/// without the rule index; to rounding, within 1e-12 relative, without a closed form,
/// which sums in another order; docs/evaluator.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shortcut {
    /// Tabulated centroids in closed form, from sorted sums ([`SampleMoments`]).
    SampleMoments,
    /// The tabulated memberships of sampled outputs ([`SampleTable`]), and with them
    /// their closed forms.
    SampleTables,
    /// Exact centroids from their terms' pairs ([`TermPairs`]).
    TermPairs,
    /// The tries over blocks' conjunctive rules ([`RuleIndex`]).
    RuleIndex,
}

impl Plan {
    /// This plan without `shortcut`, analysed again: to compare the paths, or to time
    /// what one saves.
    pub fn without(&self, shortcut: Shortcut) -> Plan {
        let mut plan = self.clone();
        let outputs = plan.outputs.iter_mut();
        match shortcut {
            Shortcut::SampleMoments => outputs
                .filter_map(|o| o.samples.as_mut())
                .for_each(|t| t.moments = None),
            Shortcut::SampleTables => outputs.for_each(|o| o.samples = None),
            Shortcut::TermPairs => outputs.for_each(|o| o.pairs = None),
            Shortcut::RuleIndex => plan.blocks.iter_mut().for_each(|b| b.index = None),
        }
        plan.analysis = Analysis::of(&plan);
        plan
    }
}

impl Analysis {
    /// The analysis of `plan`, from everything but its own `analysis`.
    pub fn of(plan: &Plan) -> Analysis {
        let n_out = plan.outputs.len();
        let mut entries = vec![0usize; n_out];
        for c in &plan.conclusions {
            if let Target::Output(o) = c.target {
                entries[o.index()] += 1;
            }
        }
        // Merging entries of one term keeps the largest degree, which is exact while
        // every implication is monotone in it: so for degrees in [0, 1]. Past 1 the
        // Einstein product has a pole and the drastic product drops to 0, and a hedge
        // past its domain gives NaN.
        let bounded = degrees_bounded(plan);
        // Under `profile matlab` a complemented term (`y is not T`) is an entry of its
        // own, not the term's.
        let mut complemented = vec![false; n_out];
        // A degree rounded past 1 (a Hamacher sum of 1 and 0.3 is 1.0000000000000004)
        // through `seldom` or `somewhat` is NaN, which fuzzylite's minimum ignores (the
        // entry is then its whole term) but a merge's maximum drops: such conclusions
        // keep entries of their own, unless no degree can round past 1.
        let exact = bounded && degrees_exact(plan);
        let mut sqrt_hedged = vec![false; n_out];
        for c in &plan.conclusions {
            let hedges = &plan.hedges[c.hedges.start as usize..c.hedges.end as usize];
            if let Target::Output(o) = c.target {
                complemented[o.index()] |= plan.complements(o, hedges);
                sqrt_hedged[o.index()] |= hedges
                    .iter()
                    .any(|h| matches!(h, Hedge::Somewhat | Hedge::Seldom));
            }
        }
        let merge: Vec<bool> = plan
            .outputs
            .iter()
            .enumerate()
            .map(|(i, o)| {
                bounded
                    && !complemented[i]
                    && (!sqrt_hedged[i] || exact)
                    && o.aggregation == Some(SNorm::Maximum)
                    && o.defuzzifier.is_some_and(|d| d.is_integral())
            })
            .collect();
        // The implication each output's conclusions come under, and whether they come
        // under more than one.
        let mut implication: Vec<Option<Option<TNorm>>> = vec![None; n_out];
        let mut mixed = vec![false; n_out];
        for r in &plan.rules {
            let i = plan.blocks[r.block].implication;
            for c in plan.conclusions_of(r) {
                if let Target::Output(o) = c.target {
                    let o = o.index();
                    mixed[o] |= implication[o].is_some_and(|j| j != i);
                    implication[o] = Some(i);
                }
            }
        }
        let outputs: Vec<OutputClass> = (0..n_out)
            .map(|o| {
                let out = &plan.outputs[o];
                let dense = merge[o] && !mixed[o] && out.var.terms.len() <= 64;
                let implication = implication[o].flatten();
                let centroid = matches!(out.defuzzifier, Some(Defuzzifier::Centroid { .. }));
                let tabulated = out.samples.is_some_and(|t| t.moments.is_some());
                let closed = if !(dense && centroid) {
                    None
                } else {
                    match (implication.unwrap_or(TNorm::Minimum), tabulated) {
                        (TNorm::Minimum, true) => Some(Closed::Sampled { product: false }),
                        (TNorm::AlgebraicProduct, true) => Some(Closed::Sampled { product: true }),
                        (TNorm::Minimum, false) if out.pairs.is_some() => Some(Closed::Exact),
                        _ => None,
                    }
                };
                OutputClass {
                    merge: merge[o],
                    dense,
                    implication,
                    closed,
                    entries: entries[o],
                }
            })
            .collect();
        let to_output = |c: &PlanConclusion, f: &dyn Fn(usize) -> bool| matches!(c.target, Target::Output(o) if f(o.index()));
        let rules: Vec<RuleClass> = plan
            .rules
            .iter()
            .map(|r| {
                let cs = plan.conclusions_of(r);
                let simple = cs.iter().all(|c| {
                    c.hedges.is_empty()
                        && to_output(c, &|o| outputs[o].merge && plan.outputs[o].var.enabled)
                });
                let lean = simple && cs.iter().all(|c| to_output(c, &|o| outputs[o].dense));
                RuleClass { simple, lean }
            })
            .collect();
        let fire = plan
            .conclusions
            .iter()
            .map(|c| match c.target {
                Target::Output(o) if outputs[o.index()].dense => Fire {
                    output: o,
                    term: c.term,
                    bit: 1 << plan.outputs[o].var.terms.offset(c.term),
                },
                _ => Fire::default(),
            })
            .collect();
        let blocks = plan
            .blocks
            .iter()
            .map(|b| {
                let kernel = b.index.is_some()
                    && b.activation == Activation::General
                    && b.conjunction.is_some()
                    && plan.rules[b.rules]
                        .iter()
                        .flat_map(|r| plan.conclusions_of(r))
                        .all(|c| match c.target {
                            Target::Output(o) => outputs[o.index()].merge,
                            Target::Behaviour(_) => true,
                        });
                let minimal = kernel
                    && b.conjunction == Some(TNorm::Minimum)
                    && b.index.as_ref().is_some_and(|i| i.others.is_empty())
                    && b.rules.iter().all(|r| rules[r.index()].lean);
                let straight = b.index.is_none() && b.activation == Activation::General;
                BlockClass {
                    kernel,
                    minimal,
                    straight,
                }
            })
            .collect();
        let listed = (0..n_out)
            .filter(|&o| outputs[o].dense && outputs[o].closed.is_none())
            .map(Id::new)
            .collect();
        let sizes = Sizes {
            formula: plan.formulas.iter().map(|f| f.len()).max().unwrap_or(0),
            params: plan
                .outputs
                .iter()
                .flat_map(|o| o.var.terms)
                .map(|t| plan.terms[t].params.len())
                .max()
                .unwrap_or(0),
            block_rules: plan.blocks.iter().map(|b| b.rules.len()).max().unwrap_or(0),
            trie_nodes: plan
                .blocks
                .iter()
                .filter_map(|b| b.index.as_ref())
                .map(|i| i.nodes.len())
                .max()
                .unwrap_or(0),
            samples: plan
                .outputs
                .iter()
                .filter_map(|o| o.samples)
                .map(|t| t.n as usize)
                .max()
                .unwrap_or(0),
        };
        Analysis {
            outputs,
            rules,
            blocks,
            fire,
            listed,
            lock_inputs: plan.inputs.iter().any(|v| v.lock_range),
            stateful: plan.outputs.iter().any(|o| o.lock_previous)
                || plan
                    .formulas
                    .iter()
                    .flatten()
                    .any(|op| matches!(op, FormulaOp::Output(_))),
            sizes,
        }
    }
}

/// Whether every rule's degree lies in [0, 1] for inputs in their terms' domains: every
/// term a condition reads has memberships in [0, 1] by its shape and height, no
/// constant or weight is outside [0, 1], and no disjunction is the unbounded sum (the
/// other norms, hedges and `not` keep [0, 1]).
fn degrees_bounded(plan: &Plan) -> bool {
    let unit = |v: f64| (0.0..=1.0).contains(&v);
    let op_bounded = |op: &Op| match *op {
        Op::Fuzzify { term, .. } | Op::OutputDegree { term, .. } => plan.term_in_unit(term),
        Op::Const { value, .. } => unit(value),
        Op::Or { norm, .. } => norm != SNorm::UnboundedSum,
        Op::Hedge { .. } | Op::Complement { .. } | Op::And { .. } => true,
    };
    plan.prelude.iter().chain(&plan.ops).all(op_bounded)
        && plan.rules.iter().all(|r| unit(r.weight))
}

/// Whether no degree a condition computes can round past 1 or below 0, given
/// [`degrees_bounded`]: its norms are those whose results in floating point stay in
/// [0, 1] (not the algebraic, Einstein or Hamacher ones, whose sums and quotients
/// round), and no term it reads is concave or discrete (a quotient, an interpolation).
fn degrees_exact(plan: &Plan) -> bool {
    let op_exact = |op: &Op| match *op {
        Op::Fuzzify { term, .. } | Op::OutputDegree { term, .. } => !matches!(
            plan.terms[term].shape,
            ShapeKind::Concave | ShapeKind::Discrete
        ),
        Op::And { norm, .. } => !matches!(norm, TNorm::EinsteinProduct | TNorm::HamacherProduct),
        Op::Or { norm, .. } => !matches!(
            norm,
            SNorm::AlgebraicSum | SNorm::EinsteinSum | SNorm::HamacherSum
        ),
        Op::Const { .. } | Op::Hedge { .. } | Op::Complement { .. } => true,
    };
    plan.prelude.iter().chain(&plan.ops).all(op_exact)
}

impl Plan {
    /// Whether term `t`'s membership lies in [0, 1] (or is NaN) at every value: its
    /// height is in [0, 1], it is no function, line or constant, and a discrete term's
    /// points are in order with values in [0, 1].
    pub(crate) fn term_in_unit(&self, term: Id<PlanTerm>) -> bool {
        let unit = |v: f64| (0.0..=1.0).contains(&v);
        let (t, p) = (&self.terms[term], self.term_params(term));
        unit(t.height)
            && match t.shape {
                ShapeKind::Function | ShapeKind::Linear | ShapeKind::Constant => false,
                // Points out of order interpolate outside their values.
                ShapeKind::Discrete => {
                    p.chunks(2).all(|xy| xy.len() == 2 && unit(xy[1]))
                        && p.chunks(2)
                            .zip(p.chunks(2).skip(1))
                            .all(|(a, b)| a[0] <= b[0])
                }
                _ => p.iter().all(|v| !v.is_nan()),
            }
    }
}
