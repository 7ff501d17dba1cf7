//! Runs a plan. An [`Evaluator`] allocates its scratch once; evaluating an input vector
//! then allocates nothing.
//!
//! Architecture Invariant: `Evaluator::eval` performs no heap allocation (a test with a
//! counting allocator holds it to that).
//!
//! State persists from one evaluation to the next as in fuzzylite: each output keeps its
//! value and its last finite value (for `lock previous`), and output values feed
//! propositions and formulas that read them.

mod activate;
mod closed;
pub(crate) mod defuzz;
pub mod terms;
mod trace;

use std::cell::RefCell;

use crate::fuzzy::{self, Tol};
use crate::model::{Activation, Comparison, Defuzzifier, Profile, ShapeKind, TNorm};
use crate::plan::{Closed, Fire, FormulaOp, Id, Op, Plan, PlanRule, PlanTerm, RuleIndex, Target};
use activate::trie_walk;

pub use crate::fuzzy::FUZZYLITE_TOLERANCE;
pub use trace::trace;

const NO_ENTRY: u32 = u32::MAX;

/// Whether a trie node's factor lets its rules fire: above 0, or NaN (which fuzzylite's
/// minimum ignores).
#[inline]
fn open(v: f64) -> bool {
    v > 0.0 || v.is_nan()
}

/// One conclusion added to an output's fuzzy set: its term, degree and implication.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Activated {
    pub term: Id<PlanTerm>,
    pub degree: f64,
    pub implication: Option<TNorm>,
    /// The term's membership complemented, 1 − μ, before the implication: MATLAB's
    /// reading of a negative consequent index (`y is not T` under `profile matlab`).
    pub complement: bool,
}

/// The evaluation state of one plan.
#[derive(Debug, Clone)]
pub struct Evaluator<'p> {
    plan: &'p Plan,
    tol: Tol,
    exact: bool,
    /// MATLAB's defuzzification (`evalfis`): sampled over both ends of the range, the
    /// range's midpoint where no rule fires.
    matlab: bool,
    inputs: Vec<f64>,
    values: Vec<f64>,
    previous: Vec<f64>,
    slots: Vec<f64>,
    /// Each rule's activation degree in this evaluation, but for minimal blocks, which
    /// keep none (see [`Self::degrees`]).
    degrees: Vec<f64>,
    /// Each output's conclusions so far, in trigger order (a dense output's only where
    /// its defuzzifier reads entries, made after the blocks ran).
    activated: Vec<Vec<Activated>>,
    /// Whether some output's `activated` may hold entries.
    filled: bool,
    /// Per output: the terms that have an entry (bit `k`: the output's term `k`).
    live: Vec<u64>,
    /// Per global term of a dense output: its entry's degree, NaN for none (which
    /// fuzzylite's maximum ignores).
    term_degree: Vec<f64>,
    /// Each behaviour's strength: the maximum degree of the contexts naming it.
    strengths: Vec<f64>,
    heap: Vec<Id<PlanRule>>,
    /// The stack `function` formulas are evaluated on (shared with the fuzzy sets of
    /// integral outputs, whose `function` terms read it).
    stack: RefCell<Vec<f64>>,
    /// The rules a block may fire in this evaluation, in order.
    candidates: Vec<Id<PlanRule>>,
    /// Per block, the rules the last evaluation evaluated (indexed blocks).
    evaluated: Vec<Vec<Id<PlanRule>>>,
    /// The trie walk of an indexed block: node and the t-norm of its path so far.
    kernel_walk: Vec<(u32, f64)>,
    /// The rules the walk reached, with their paths' t-norms.
    reached: Vec<(Id<PlanRule>, f64)>,
    /// Per term of a merging output (global term index): the index of its entry in its
    /// output's `activated`, or `NO_ENTRY`.
    entry_of: Vec<u32>,
    scratch: defuzz::Scratch,
}

impl<'p> Evaluator<'p> {
    /// An evaluator of `plan`: its scratch, sized by the plan's analysis.
    pub fn new(plan: &'p Plan) -> Evaluator<'p> {
        let a = &plan.analysis;
        // The entries an output holds at once: where they merge, one per term and
        // implication (at most one implication per block).
        let held: Vec<usize> = a
            .outputs
            .iter()
            .zip(&plan.outputs)
            .map(|(c, o)| {
                if c.merge {
                    c.entries.min(o.var.terms.len() * plan.blocks.len().max(1))
                } else {
                    c.entries
                }
            })
            .collect();
        Evaluator {
            plan,
            live: vec![0; plan.outputs.len()],
            term_degree: vec![f64::NAN; plan.terms.len()],
            tol: Tol::of(plan.profile),
            exact: plan.profile != Profile::Fuzzylite6,
            matlab: plan.profile == Profile::Matlab,
            inputs: vec![f64::NAN; plan.inputs.len()],
            values: vec![f64::NAN; plan.outputs.len()],
            previous: vec![f64::NAN; plan.outputs.len()],
            slots: vec![0.0; plan.slots as usize],
            degrees: vec![0.0; plan.rules.len()],
            filled: false,
            activated: held.iter().map(|&n| Vec::with_capacity(n)).collect(),
            strengths: vec![0.0; plan.behaviours.len()],
            heap: Vec::with_capacity(plan.rules.len()),
            candidates: Vec::with_capacity(a.sizes.block_rules),
            evaluated: plan
                .blocks
                .iter()
                .map(|b| Vec::with_capacity(if b.index.is_some() { b.rules.len() } else { 0 }))
                .collect(),
            entry_of: vec![NO_ENTRY; plan.terms.len()],
            kernel_walk: Vec::with_capacity(a.sizes.trie_nodes),
            reached: Vec::with_capacity(a.sizes.block_rules),
            stack: RefCell::new(Vec::with_capacity(a.sizes.formula)),
            scratch: defuzz::Scratch::new(
                held.iter().copied().max().unwrap_or(0),
                a.sizes.params,
                a.sizes.samples,
            ),
        }
    }

    pub fn plan(&self) -> &'p Plan {
        self.plan
    }

    /// Forgets the state kept between evaluations, as a new evaluator.
    pub fn reset(&mut self) {
        self.values.fill(f64::NAN);
        self.previous.fill(f64::NAN);
        self.inputs.fill(f64::NAN);
        self.clear_activated();
    }

    /// Empties every output's entries, and the index of the merging ones.
    #[inline(always)]
    fn clear_activated(&mut self) {
        if std::mem::take(&mut self.filled) {
            for a in &mut self.activated {
                for e in a.iter() {
                    self.entry_of[e.term.index()] = NO_ENTRY;
                }
                a.clear();
            }
        }
        for (o, live) in self.live.iter_mut().enumerate() {
            let terms = self.plan.outputs[o].var.terms;
            while *live != 0 {
                self.term_degree[terms.nth(live.trailing_zeros() as usize).index()] = f64::NAN;
                *live &= *live - 1;
            }
        }
    }

    /// Evaluates one input vector (in the plan's input order, in each variable's unit);
    /// returns the output values.
    pub fn eval(&mut self, inputs: &[f64]) -> &[f64] {
        let n = self.inputs.len();
        if !self.plan.analysis.lock_inputs && inputs.len() >= n {
            self.inputs.copy_from_slice(&inputs[..n]);
        } else {
            for (i, v) in self.plan.inputs.iter().enumerate() {
                let x = inputs.get(i).copied().unwrap_or(f64::NAN);
                self.inputs[i] = if v.lock_range {
                    bound(x, v.lo, v.hi)
                } else {
                    x
                };
            }
        }
        self.clear_activated();
        if !self.strengths.is_empty() {
            self.strengths.fill(0.0);
        }
        let plan = self.plan;
        terms::run_lanes(
            &plan.prelude_lanes,
            &self.inputs,
            &mut self.slots,
            self.tol,
            self.scratch.avx2,
        );
        // The rest of the prelude (shapes the lanes do not hold) straight to
        // `term_membership`, without `op`'s dispatch.
        for &i in &plan.prelude_rest {
            let op = &plan.prelude[i as usize];
            let v = match *op {
                Op::Fuzzify { input, term, .. } => {
                    self.term_membership(term, self.inputs[input.index()])
                }
                _ => self.op(op),
            };
            self.slots[op.out().index()] = v;
        }
        for b in 0..self.plan.blocks.len() {
            if !self.plan.blocks[b].enabled {
                continue;
            }
            let class = self.plan.analysis.blocks[b];
            if class.minimal {
                self.activate_minimal(b);
            } else if class.kernel {
                self.activate_kernel(b);
            } else if class.straight {
                self.activate_straight(b);
            } else {
                self.activate_rules(b);
            }
        }
        // The entries of dense outputs whose defuzzifier reads entries, made before any
        // output is defuzzified.
        let plan = self.plan;
        for &o in &plan.analysis.listed {
            self.materialize(o.index());
        }
        for o in 0..self.plan.outputs.len() {
            if !self.closed_form(o) {
                self.defuzzify(o);
            }
        }
        &self.values
    }

    /// Output `o`'s value from its closed-form centroid, where it has one and it applies
    /// (see [`Self::defuzzify`] for the rest); whether it did.
    #[inline(always)]
    fn closed_form(&mut self, o: usize) -> bool {
        let (Some(closed), live) = (self.plan.analysis.outputs[o].closed, self.live[o]) else {
            return false;
        };
        if live == 0 {
            return false;
        }
        let out = &self.plan.outputs[o];
        let terms = out.var.terms;
        let degrees = &self.term_degree[terms.range()];
        let v = match closed {
            Closed::Sampled { product } => {
                let t = out.samples.as_ref().expect("a sample table");
                let m = t.moments.as_ref().expect("a closed form");
                if product {
                    closed::closed_centroid::<true>(self.plan, t, m, degrees, live)
                } else {
                    closed::closed_centroid::<false>(self.plan, t, m, degrees, live)
                }
            }
            Closed::Exact => {
                let p = out.pairs.as_ref().expect("term pairs");
                let range = (out.var.lo, out.var.hi);
                closed::pair_centroid(self.plan, terms, p, (degrees, live), range)
            }
        };
        let Some(v) = v else {
            return false;
        };
        self.store(o, Some(v));
        true
    }

    /// Output `o`'s new value, from its defuzzified `result`: none gives the previous
    /// finite value under `lock previous`, else the default; the range locks it. The
    /// value it replaces is kept as the previous one when finite.
    #[inline(always)]
    fn store(&mut self, o: usize, result: Option<f64>) {
        let out = &self.plan.outputs[o];
        let value = self.values[o];
        if value.is_finite() {
            self.previous[o] = value;
        }
        let result = match result {
            Some(v) => v,
            None if out.lock_previous && !self.previous[o].is_nan() => self.previous[o],
            None => out.default,
        };
        self.values[o] = if out.var.lock_range {
            bound(result, out.var.lo, out.var.hi)
        } else {
            result
        };
    }

    /// Evaluates many rows in order on this one state, as [`Self::eval`] one by one: `rows`
    /// holds one value per plan input for each row, and `out` receives per row the
    /// outputs and, with `strengths`, each behaviour's strength after them (it must
    /// hold that many values per row; for a plan without inputs, the rows are as many
    /// as `out` holds). Where the plan's evaluations are independent of
    /// one another ([`crate::plan::Analysis::stateful`] is false) and the rows are many,
    /// they are shared among up to `threads` threads, each on a copy of this evaluator
    /// but one on this one, in parts each thread takes when it has done the last (so
    /// that a thread on a busier core takes fewer); the last row is this evaluator's.
    /// The numbers are those of one thread, and this evaluator is left as after the
    /// last row.
    ///
    /// # Panics
    ///
    /// If `out` holds fewer values than the rows need.
    pub fn eval_rows(&mut self, rows: &[f64], out: &mut [f64], strengths: bool, threads: usize) {
        /// Below this many rows a thread costs more than it saves.
        const ROWS_PER_THREAD: usize = 4096;
        /// The rows a thread takes at a time.
        const PART: usize = 1024;
        let n_in = self.plan.inputs.len();
        let behaviours = if strengths {
            self.plan.behaviours.len()
        } else {
            0
        };
        let width = self.plan.outputs.len() + behaviours;
        let n = match (n_in, width) {
            (0, 0) => 0,
            (0, w) => out.len() / w,
            (k, _) => rows.len() / k,
        };
        assert!(
            out.len() >= n * width,
            "eval_rows: {n} rows of {width} values need {}, out holds {}",
            n * width,
            out.len()
        );
        let threads = if self.plan.analysis.stateful || width == 0 {
            1
        } else {
            threads.min(n / ROWS_PER_THREAD).max(1)
        };
        let rows_of = |first: usize| &rows[(first * n_in).min(rows.len())..];
        if threads == 1 {
            return self.rows_into(rows_of(0), out, width, n);
        }
        // Every row but the last in parts, taken in turn by whichever thread is free.
        let (head, last) = out[..n * width].split_at_mut((n - 1) * width);
        let parts = std::sync::Mutex::new(head.chunks_mut(PART * width).enumerate());
        let work = |e: &mut Evaluator<'_>| loop {
            // A panicking thread ends the scope with its panic: the lock's poison adds
            // nothing.
            let next = parts.lock().unwrap_or_else(|p| p.into_inner()).next();
            let Some((k, dst)) = next else {
                break;
            };
            let count = dst.len() / width;
            e.rows_into(rows_of(k * PART), dst, width, count);
        };
        std::thread::scope(|scope| {
            for _ in 1..threads {
                let mut e = self.clone();
                scope.spawn(move || work(&mut e));
            }
            work(self);
        });
        self.rows_into(rows_of(n - 1), last, width, 1);
    }

    /// `count` rows of `rows` into `out`, `width` values each: the outputs, then as
    /// many strengths as fit.
    fn rows_into(&mut self, rows: &[f64], out: &mut [f64], width: usize, count: usize) {
        let (n_in, n_out) = (self.plan.inputs.len(), self.plan.outputs.len());
        for r in 0..count {
            self.eval(&rows[r * n_in..(r + 1) * n_in]);
            let dst = &mut out[r * width..(r + 1) * width];
            dst[..n_out].copy_from_slice(&self.values);
            dst[n_out..].copy_from_slice(&self.strengths[..width - n_out]);
        }
    }

    /// The output values of the last evaluation.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The behaviours' strengths of the last evaluation (a supervisor's contexts).
    pub fn strengths(&self) -> &[f64] {
        &self.strengths
    }

    /// Each rule's activation degree in the last evaluation (a rule no membership
    /// let fire has 0).
    pub fn degrees(&self) -> Vec<f64> {
        let mut degrees = self.degrees.clone();
        // A minimal block keeps none: its trie walked again over the last memberships.
        let mut stack = Vec::new();
        for (b, block) in self.plan.blocks.iter().enumerate() {
            let Some(index) = block
                .index
                .as_ref()
                .filter(|_| self.plan.analysis.blocks[b].minimal && block.enabled)
            else {
                continue;
            };
            trie_walk(index, &self.slots, fuzzy::fmin, &mut stack, |rules, run| {
                for &r in rules {
                    degrees[r.index()] = self.plan.rules[r].weight * run;
                }
            });
        }
        degrees
    }

    /// The conclusions added to output `o` in the last evaluation: in trigger order, or
    /// where entries of one term merge (maximum aggregation, an integral defuzzifier),
    /// one per term, in an order that changes no number.
    pub fn activated(&self, o: usize) -> Vec<Activated> {
        if self.plan.analysis.outputs[o].dense {
            let mut v = Vec::new();
            self.dense_entries(o, &mut v);
            v
        } else {
            self.activated[o].clone()
        }
    }

    /// A dense output's entries, into its `activated`.
    fn materialize(&mut self, o: usize) {
        let mut entries = std::mem::take(&mut self.activated[o]);
        self.dense_entries(o, &mut entries);
        self.activated[o] = entries;
        self.filled = true;
    }

    /// A dense output's entries, in term order, onto `out`.
    fn dense_entries(&self, o: usize, out: &mut Vec<Activated>) {
        let terms = self.plan.outputs[o].var.terms;
        let mut live = self.live[o];
        while live != 0 {
            let term = terms.nth(live.trailing_zeros() as usize);
            live &= live - 1;
            out.push(Activated {
                term,
                degree: self.term_degree[term.index()],
                implication: self.plan.analysis.outputs[o].implication,
                complement: false,
            });
        }
    }

    /// One op's value: the connectives most rules are made of (`and` as the minimum,
    /// `or` as the maximum, `not`) in line where it is called, the rest out of line.
    /// The same numbers as [`fuzzy::tnorm`] and [`fuzzy::snorm`] give for them.
    #[inline(always)]
    fn op(&mut self, op: &Op) -> f64 {
        let s = &self.slots;
        match *op {
            Op::And {
                norm: TNorm::Minimum,
                a,
                b,
                ..
            } => fuzzy::fmin(s[a.index()], s[b.index()]),
            Op::Or {
                norm: crate::model::SNorm::Maximum,
                a,
                b,
                ..
            } => fuzzy::fmax(s[a.index()], s[b.index()]),
            Op::Complement { arg, .. } => 1.0 - s[arg.index()],
            _ => self.op_rest(op),
        }
    }

    #[inline(never)]
    fn op_rest(&mut self, op: &Op) -> f64 {
        let s = &self.slots;
        match *op {
            Op::Fuzzify { input, term, .. } => {
                self.term_membership(term, self.inputs[input.index()])
            }
            Op::OutputDegree { output, term, .. }
                if self.plan.analysis.outputs[output.index()].dense =>
            {
                // One entry per term, if any.
                let o = output.index();
                let bit = self.plan.outputs[o].var.terms.offset(term);
                match self.plan.outputs[o].aggregation {
                    Some(n) if self.live[o] & 1 << bit != 0 => {
                        fuzzy::snorm(n, 0.0, self.term_degree[term.index()], self.tol)
                    }
                    _ => 0.0,
                }
            }
            Op::OutputDegree { output, term, .. } => {
                let agg = self.plan.outputs[output].aggregation;
                let mut r = 0.0;
                for a in &self.activated[output.index()] {
                    if a.term == term {
                        r = match agg {
                            Some(n) => fuzzy::snorm(n, r, a.degree, self.tol),
                            None => r + a.degree,
                        };
                    }
                }
                r
            }
            Op::Const { value, .. } => value,
            Op::Hedge { hedge, arg, .. } => fuzzy::hedge(hedge, s[arg.index()], self.tol),
            Op::Complement { arg, .. } => 1.0 - s[arg.index()],
            Op::And { norm, a, b, .. } => fuzzy::tnorm(norm, s[a.index()], s[b.index()], self.tol),
            Op::Or { norm, a, b, .. } => fuzzy::snorm(norm, s[a.index()], s[b.index()], self.tol),
        }
    }

    /// The membership of `x` in term `t`, with `linear`, `constant` and `function` terms
    /// computed from the current variable values.
    #[inline]
    fn term_membership(&mut self, t: Id<PlanTerm>, x: f64) -> f64 {
        let term = &self.plan.terms[t];
        let p = self.plan.term_params(t);
        match term.shape {
            ShapeKind::Linear => Vars {
                inputs: &self.inputs,
                values: &self.values,
                stack: &self.stack,
            }
            .linear(p),
            ShapeKind::Function => match term.formula {
                Some(f) => self.formula(f, x),
                None => f64::NAN,
            },
            shape => fuzzy::membership(shape, p, term.height, x, self.tol),
        }
    }

    fn formula(&mut self, f: u32, x: f64) -> f64 {
        let vars = Vars {
            inputs: &self.inputs,
            values: &self.values,
            stack: &self.stack,
        };
        vars.formula(self.plan, f, x)
    }

    fn defuzzify(&mut self, o: usize) {
        let out = &self.plan.outputs[o];
        if !out.var.enabled {
            return;
        }
        let result = if self.live[o] == 0 && self.activated[o].is_empty() {
            // MATLAB gives the midpoint of the range when no rule fires.
            self.matlab.then(|| fuzzy::midpoint(out.var.lo, out.var.hi))
        } else {
            out.defuzzifier.map(|d| self.defuzzify_with(o, d))
        };
        self.store(o, result);
    }

    fn defuzzify_with(&mut self, o: usize, d: Defuzzifier) -> f64 {
        if self.plan.analysis.outputs[o].dense && self.activated[o].is_empty() {
            // The defuzzifiers below read entries (a closed form that did not apply).
            self.materialize(o);
        }
        let (lo, hi) = (self.plan.outputs[o].var.lo, self.plan.outputs[o].var.hi);
        match d {
            Defuzzifier::WeightedAverage { kind } | Defuzzifier::WeightedSum { kind } => {
                let mut sum = 0.0;
                let mut wsum = 0.0;
                for k in 0..self.activated[o].len() {
                    let a = self.activated[o][k];
                    let w = a.degree;
                    let term = &self.plan.terms[a.term];
                    let z = match (kind, term.shape) {
                        (_, ShapeKind::Linear | ShapeKind::Function | ShapeKind::Constant) => {
                            self.term_membership(a.term, w)
                        }
                        (crate::model::WeightedKind::TakagiSugeno, _) => {
                            self.term_membership(a.term, w)
                        }
                        _ => {
                            let p = self.plan.term_params(a.term);
                            fuzzy::tsukamoto(term.shape, p, term.height, w, lo, hi, self.tol)
                        }
                    };
                    sum += w * z;
                    wsum += w;
                }
                if self.matlab && wsum == 0.0 {
                    fuzzy::midpoint(lo, hi)
                } else if matches!(d, Defuzzifier::WeightedAverage { .. }) {
                    sum / wsum
                } else {
                    sum
                }
            }
            _ => {
                let agg = self.plan.outputs[o].aggregation;
                let set = defuzz::FuzzySet {
                    plan: self.plan,
                    entries: &self.activated[o],
                    aggregation: agg,
                    tol: self.tol,
                    lo,
                    hi,
                    vars: Vars {
                        inputs: &self.inputs,
                        values: &self.values,
                        stack: &self.stack,
                    },
                };
                if self.matlab {
                    let n = d.matlab_points();
                    return set.matlab(d, n);
                }
                match self.plan.outputs[o].samples {
                    Some(table) => {
                        let terms = self.plan.outputs[o].var.terms;
                        set.tabulated(d, table, terms, &mut self.scratch)
                    }
                    None => set.defuzzify(d, &mut self.scratch),
                }
            }
        }
    }
}

/// What `linear` and `function` terms read: the inputs' and outputs' current values,
/// and the stack formulas are evaluated on.
#[derive(Clone, Copy)]
pub(crate) struct Vars<'a> {
    pub inputs: &'a [f64],
    pub values: &'a [f64],
    pub stack: &'a RefCell<Vec<f64>>,
}

impl Vars<'_> {
    /// `Σ cᵢ vᵢ (+ k)` of a `linear` term's parameters `p`.
    pub fn linear(&self, p: &[f64]) -> f64 {
        let n = self.inputs.len();
        let mut r = 0.0;
        for (c, v) in p.iter().zip(self.inputs).take(n) {
            r += c * v;
        }
        if p.len() > n {
            r += p[p.len() - 1];
        }
        r
    }

    /// The value of formula `f` at `x`.
    pub fn formula(&self, plan: &Plan, f: u32, x: f64) -> f64 {
        let mut stack = self.stack.borrow_mut();
        stack.clear();
        for op in &plan.formulas[f as usize] {
            let v = match *op {
                FormulaOp::Number(v) => v,
                FormulaOp::X => x,
                FormulaOp::Input(i) => self.inputs[i.index()],
                FormulaOp::Output(o) => self.values[o.index()],
                FormulaOp::Neg => -stack.pop().unwrap_or(f64::NAN),
                FormulaOp::Binary(b) => {
                    let r = stack.pop().unwrap_or(f64::NAN);
                    let l = stack.pop().unwrap_or(f64::NAN);
                    crate::model::apply_binop(b, l, r)
                }
                FormulaOp::Call1(func) => func.apply(stack.pop().unwrap_or(f64::NAN), 0.0),
                FormulaOp::Call2(func) => {
                    let r = stack.pop().unwrap_or(f64::NAN);
                    let l = stack.pop().unwrap_or(f64::NAN);
                    func.apply(l, r)
                }
            };
            stack.push(v);
        }
        stack.pop().unwrap_or(f64::NAN)
    }
}

#[inline]
fn bound(x: f64, lo: f64, hi: f64) -> f64 {
    if x > hi {
        hi
    } else if x < lo {
        lo
    } else {
        x
    }
}
