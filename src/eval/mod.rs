//! Runs a plan. An [`Evaluator`] allocates its scratch once; evaluating an input vector
//! then allocates nothing.
//!
//! Architecture Invariant: `Evaluator::eval` performs no heap allocation (a test with a
//! counting allocator holds it to that).
//!
//! State persists from one evaluation to the next as in fuzzylite: each output keeps its
//! value and its last finite value (for `lock previous`), and output values feed
//! propositions and formulas that read them.

pub(crate) mod defuzz;
pub mod terms;

use crate::fuzzy::{self, Tol};
use crate::model::{Activation, Comparison, Defuzzifier, Profile, ShapeKind, TNorm};
use crate::plan::{Closed, Fire, FormulaOp, Op, Plan, PlanRule, RuleIndex, Target};

pub use crate::fuzzy::FUZZYLITE_TOLERANCE;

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
    pub term: u32,
    pub degree: f64,
    pub implication: Option<TNorm>,
}

/// The evaluation state of one plan.
#[derive(Debug, Clone)]
pub struct Evaluator<'p> {
    plan: &'p Plan,
    tol: Tol,
    exact: bool,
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
    heap: Vec<u32>,
    stack: Vec<f64>,
    /// The rules a block may fire in this evaluation, in order.
    candidates: Vec<u32>,
    /// Per block, the rules the last evaluation evaluated (indexed blocks).
    evaluated: Vec<Vec<u32>>,
    /// The trie walk of an indexed block: node and the t-norm of its path so far.
    kernel_walk: Vec<(u32, f64)>,
    /// The rules the walk reached, with their paths' t-norms.
    reached: Vec<(u32, f64)>,
    /// Per term of a merging output (global term index): the index of its entry in its
    /// output's `activated`, or `NO_ENTRY`.
    entry_of: Vec<u32>,
    scratch: defuzz::Scratch,
}

impl<'p> Evaluator<'p> {
    /// An evaluator of `plan`: its scratch, sized by the plan's analysis.
    pub fn new(plan: &'p Plan) -> Evaluator<'p> {
        let a = &plan.analysis;
        Evaluator {
            plan,
            live: vec![0; plan.outputs.len()],
            term_degree: vec![f64::NAN; plan.terms.len()],
            tol: Tol::of(plan.profile),
            exact: plan.profile != Profile::Fuzzylite6,
            inputs: vec![f64::NAN; plan.inputs.len()],
            values: vec![f64::NAN; plan.outputs.len()],
            previous: vec![f64::NAN; plan.outputs.len()],
            slots: vec![0.0; plan.slots as usize],
            degrees: vec![0.0; plan.rules.len()],
            filled: false,
            activated: a
                .outputs
                .iter()
                .map(|o| Vec::with_capacity(o.entries))
                .collect(),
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
            stack: Vec::with_capacity(a.sizes.formula),
            scratch: defuzz::Scratch::new(
                a.outputs.iter().map(|o| o.entries).max().unwrap_or(0),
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
                    self.entry_of[e.term as usize] = NO_ENTRY;
                }
                a.clear();
            }
        }
        for (o, live) in self.live.iter_mut().enumerate() {
            let first = self.plan.outputs[o].var.terms.start as usize;
            while *live != 0 {
                self.term_degree[first + live.trailing_zeros() as usize] = f64::NAN;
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
                    self.term_membership(term, self.inputs[input as usize])
                }
                _ => self.op(op),
            };
            self.slots[op.out() as usize] = v;
        }
        for b in 0..self.plan.blocks.len() {
            if !self.plan.blocks[b].enabled {
                continue;
            }
            if self.plan.analysis.blocks[b].minimal {
                self.activate_minimal(b);
            } else if self.plan.analysis.blocks[b].kernel {
                self.activate_kernel(b);
            } else {
                self.activate_rules(b);
            }
        }
        // The entries of dense outputs whose defuzzifier reads entries, made before any
        // output is defuzzified.
        let plan = self.plan;
        for &o in &plan.analysis.listed {
            self.materialize(o as usize);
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
        let terms = out.var.terms.clone();
        let degrees = &self.term_degree[terms.start as usize..terms.end as usize];
        let v = match closed {
            Closed::Sampled { product } => {
                let t = out.samples.as_ref().expect("a sample table");
                let m = t.moments.as_ref().expect("a closed form");
                if product {
                    defuzz::closed_centroid::<true>(self.plan, t, m, degrees, live)
                } else {
                    defuzz::closed_centroid::<false>(self.plan, t, m, degrees, live)
                }
            }
            Closed::Exact => {
                let p = out.pairs.as_ref().expect("term pairs");
                let range = (out.var.lo, out.var.hi);
                defuzz::pair_centroid(self.plan, terms.start, p, (degrees, live), range)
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

    /// Evaluates many rows (`inputs.len()` values each) in order on this one state,
    /// writing `outputs.len()` values per row.
    pub fn eval_batch(&mut self, rows: &[f64], out: &mut [f64]) {
        let (n_in, n_out) = (self.plan.inputs.len().max(1), self.plan.outputs.len());
        for (row, dst) in rows.chunks(n_in).zip(out.chunks_mut(n_out.max(1))) {
            let values = self.eval(row);
            dst[..n_out].copy_from_slice(values);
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
                    degrees[r as usize] = self.plan.rules[r as usize].weight * run;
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
        let first = self.plan.outputs[o].var.terms.start;
        let mut live = self.live[o];
        while live != 0 {
            let term = first + live.trailing_zeros();
            live &= live - 1;
            out.push(Activated {
                term,
                degree: self.term_degree[term as usize],
                implication: self.plan.analysis.outputs[o].implication,
            });
        }
    }

    fn op(&mut self, op: &Op) -> f64 {
        let s = &self.slots;
        match *op {
            Op::Fuzzify { input, term, .. } => {
                self.term_membership(term, self.inputs[input as usize])
            }
            Op::OutputDegree { output, term, .. }
                if self.plan.analysis.outputs[output as usize].dense =>
            {
                // One entry per term, if any.
                let o = output as usize;
                let first = self.plan.outputs[o].var.terms.start;
                match self.plan.outputs[o].aggregation {
                    Some(n) if self.live[o] & 1 << (term - first) != 0 => {
                        fuzzy::snorm(n, 0.0, self.term_degree[term as usize], self.tol)
                    }
                    _ => 0.0,
                }
            }
            Op::OutputDegree { output, term, .. } => {
                let agg = self.plan.outputs[output as usize].aggregation;
                let mut r = 0.0;
                for a in &self.activated[output as usize] {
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
            Op::Hedge { hedge, arg, .. } => fuzzy::hedge(hedge, s[arg as usize], self.tol),
            Op::Complement { arg, .. } => 1.0 - s[arg as usize],
            Op::And { norm, a, b, .. } => {
                fuzzy::tnorm(norm, s[a as usize], s[b as usize], self.tol)
            }
            Op::Or { norm, a, b, .. } => fuzzy::snorm(norm, s[a as usize], s[b as usize], self.tol),
        }
    }

    /// The membership of `x` in term `t`, with `linear`, `constant` and `function` terms
    /// computed from the current variable values.
    #[inline]
    fn term_membership(&mut self, t: u32, x: f64) -> f64 {
        let term = &self.plan.terms[t as usize];
        let p = self.plan.term_params(t);
        match term.shape {
            ShapeKind::Linear => {
                let n = self.inputs.len();
                let mut r = 0.0;
                for (c, v) in p.iter().zip(&self.inputs).take(n) {
                    r += c * v;
                }
                if p.len() > n {
                    r += p[p.len() - 1];
                }
                r
            }
            ShapeKind::Function => match term.formula {
                Some(f) => self.formula(f, x),
                None => f64::NAN,
            },
            shape => fuzzy::membership(shape, p, term.height, x, self.tol),
        }
    }

    fn formula(&mut self, f: u32, x: f64) -> f64 {
        self.stack.clear();
        for op in &self.plan.formulas[f as usize] {
            let v = match *op {
                FormulaOp::Number(v) => v,
                FormulaOp::X => x,
                FormulaOp::Input(i) => self.inputs[i as usize],
                FormulaOp::Output(o) => self.values[o as usize],
                FormulaOp::Neg => -self.stack.pop().unwrap_or(f64::NAN),
                FormulaOp::Binary(b) => {
                    let r = self.stack.pop().unwrap_or(f64::NAN);
                    let l = self.stack.pop().unwrap_or(f64::NAN);
                    crate::model::apply_binop(b, l, r)
                }
                FormulaOp::Call1(func) => func.apply(self.stack.pop().unwrap_or(f64::NAN), 0.0),
                FormulaOp::Call2(func) => {
                    let r = self.stack.pop().unwrap_or(f64::NAN);
                    let l = self.stack.pop().unwrap_or(f64::NAN);
                    func.apply(l, r)
                }
            };
            self.stack.push(v);
        }
        self.stack.pop().unwrap_or(f64::NAN)
    }

    /// A rule's activation degree: its weight times its condition.
    fn rule_degree(&mut self, r: usize) -> f64 {
        let rule = &self.plan.rules[r];
        for i in rule.ops.clone() {
            let op = &self.plan.ops[i as usize];
            let v = self.op(op);
            self.slots[op.out() as usize] = v;
        }
        let d = rule.weight * self.slots[rule.condition as usize];
        self.degrees[r] = d;
        d
    }

    /// Adds a fired rule's conclusions; a degree below the trigger threshold adds none.
    #[inline(never)]
    fn trigger(&mut self, r: usize, degree: f64) {
        if !self.tol.positive(degree) {
            return;
        }
        let rule = &self.plan.rules[r];
        let implication = self.plan.blocks[rule.block as usize].implication;
        let mut running = degree;
        for c in self.plan.conclusions_of(rule) {
            let hedges = &self.plan.hedges[c.hedges.start as usize..c.hedges.end as usize];
            match c.target {
                Target::Output(o) => {
                    if !self.plan.outputs[o as usize].var.enabled {
                        continue;
                    }
                    // fuzzylite 6.0 lets a conclusion's hedges change the degree the
                    // following conclusions of the rule receive; `exact` does not.
                    let mut d = if self.exact { degree } else { running };
                    for h in hedges.iter().rev() {
                        d = fuzzy::hedge(*h, d, self.tol);
                    }
                    running = d;
                    if self.plan.analysis.outputs[o as usize].merge {
                        self.add_merged(o as usize, c.term, implication, d);
                    } else {
                        self.filled = true;
                        self.activated[o as usize].push(Activated {
                            term: c.term,
                            degree: d,
                            implication,
                        });
                    }
                }
                Target::Behaviour(b) => {
                    let s = &mut self.strengths[b as usize];
                    *s = fuzzy::fmax(*s, degree);
                }
            }
        }
    }

    /// The rules of block `b` that may fire, in rule order, into `candidates`: all of
    /// them, or for an indexed block those its trie reaches and its other rules.
    fn gather(&mut self, b: usize) {
        let block = &self.plan.blocks[b];
        self.candidates.clear();
        let Some(index) = &block.index else {
            self.candidates.extend(block.rules.clone());
            return;
        };
        // The walk's fold is not needed: the rules run their own ops.
        let (slots, stack, candidates) = (&self.slots, &mut self.kernel_walk, &mut self.candidates);
        trie_walk(
            index,
            slots,
            |_, _| 0.0,
            stack,
            |rules, _| candidates.extend_from_slice(rules),
        );
        self.candidates.extend_from_slice(&index.others);
        self.candidates.sort_unstable();
    }

    /// Adds degree `d` of global term `term` to merging output `o`. Under maximum
    /// aggregation an integral defuzzifier sees only the highest degree of each term:
    /// T(μ, d₁) ∨ T(μ, d₂) = T(μ, d₁ ∨ d₂) for any t-norm T, which is monotonic. One entry
    /// per term and implication then serves.
    #[inline]
    fn add_merged(&mut self, o: usize, term: u32, implication: Option<TNorm>, d: f64) {
        if self.plan.analysis.outputs[o].dense {
            let f = Fire {
                output: o as u32,
                term,
                bit: 1 << (term - self.plan.outputs[o].var.terms.start),
            };
            raise(&mut self.term_degree, &mut self.live, &f, d);
            return;
        }
        let at = self.entry_of[term as usize];
        let entries = &mut self.activated[o];
        if let Some(e) = entries.get_mut(at as usize) {
            if e.implication == implication {
                e.degree = fuzzy::fmax(e.degree, d);
                return;
            }
        }
        if let Some(e) = entries
            .iter_mut()
            .find(|e| e.term == term && e.implication == implication)
        {
            // Another block's implication took the index: search.
            e.degree = fuzzy::fmax(e.degree, d);
            return;
        }
        if at == NO_ENTRY {
            self.entry_of[term as usize] = entries.len() as u32;
        }
        self.filled = true;
        entries.push(Activated {
            term,
            degree: d,
            implication,
        });
    }

    /// A rule of a kernel block the walk reached, whose path folds to `run`.
    #[inline(always)]
    fn kernel_rule(&mut self, b: usize, r: u32, run: f64) {
        let plan = self.plan;
        let rule = &plan.rules[r as usize];
        let d = rule.weight * run;
        self.degrees[r as usize] = d;
        self.evaluated[b].push(r);
        if self.plan.analysis.rules[r as usize].lean {
            let tol = self.tol;
            fire_lean(
                &self.plan.analysis.fire,
                &mut self.term_degree,
                &mut self.live,
                tol,
                rule,
                d,
            );
        } else if self.plan.analysis.rules[r as usize].simple {
            if self.tol.positive(d) {
                let implication = plan.blocks[b].implication;
                for c in plan.conclusions_of(rule) {
                    if let Target::Output(o) = c.target {
                        self.add_merged(o as usize, c.term, implication, d);
                    }
                }
            }
        } else {
            self.trigger(r as usize, d);
        }
    }

    /// A kernel block: the trie walk computes each reached rule's degree as the t-norm
    /// folded along its path (the rule's own ops, in their order), then the block's
    /// other rules run as usual.
    fn activate_kernel(&mut self, b: usize) {
        let plan = self.plan;
        let block = &plan.blocks[b];
        let index = block.index.as_ref().expect("a kernel block is indexed");
        let norm = block.conjunction.expect("a kernel block has a conjunction");
        self.forget_degrees(b);
        // The t-norm chosen once, not per node.
        let tol = self.tol;
        let (slots, stack, reached) = (&self.slots, &mut self.kernel_walk, &mut self.reached);
        reached.clear();
        let visit = |rules: &[u32], run: f64| reached.extend(rules.iter().map(|&r| (r, run)));
        match norm {
            TNorm::Minimum => trie_walk(index, slots, fuzzy::fmin, stack, visit),
            TNorm::AlgebraicProduct => trie_walk(index, slots, |x, y| x * y, stack, visit),
            n => trie_walk(
                index,
                slots,
                |x, y| fuzzy::tnorm(n, x, y, tol),
                stack,
                visit,
            ),
        }
        for k in 0..self.reached.len() {
            let (r, run) = self.reached[k];
            self.kernel_rule(b, r, run);
        }
        for &r in &index.others {
            let d = self.rule_degree(r as usize);
            self.evaluated[b].push(r);
            self.trigger(r as usize, d);
        }
    }

    /// Sets to 0 the degrees the last evaluation of indexed block `b` set (rules it does
    /// not reach keep 0).
    #[inline(always)]
    fn forget_degrees(&mut self, b: usize) {
        for k in 0..self.evaluated[b].len() {
            let r = self.evaluated[b][k];
            self.degrees[r as usize] = 0.0;
        }
        self.evaluated[b].clear();
    }

    /// A kernel block under the minimum whose rules are all lean and all in its trie:
    /// the common case, its walk in line. Its rules' degrees are not kept:
    /// [`Self::degrees`] walks the trie again when asked.
    #[inline(always)]
    fn activate_minimal(&mut self, b: usize) {
        let Evaluator {
            plan,
            slots,
            kernel_walk,
            term_degree,
            live,
            tol,
            ..
        } = self;
        let index = plan.blocks[b].index.as_ref().expect("a kernel block");
        trie_walk(index, slots, fuzzy::fmin, kernel_walk, |rules, run| {
            for &r in rules {
                let rule = &plan.rules[r as usize];
                fire_lean(
                    &plan.analysis.fire,
                    term_degree,
                    live,
                    *tol,
                    rule,
                    rule.weight * run,
                );
            }
        });
    }

    /// A block that is not a kernel: its rules one by one, as its activation method
    /// says. Kept out of line, so that the kernel's code stays together.
    #[inline(never)]
    fn activate_rules(&mut self, b: usize) {
        let block = &self.plan.blocks[b];
        // Rules not evaluated keep degree 0: reset what the last evaluation set.
        if block.index.is_some() {
            self.forget_degrees(b);
        } else {
            for r in block.rules.clone() {
                self.degrees[r as usize] = 0.0;
            }
        }
        self.gather(b);
        if block.index.is_some() {
            self.evaluated[b].extend_from_slice(&self.candidates);
        }
        let n_candidates = self.candidates.len();
        let t = self.tol;
        match block.activation {
            Activation::General => {
                for k in 0..n_candidates {
                    let r = self.candidates[k] as usize;
                    let d = self.rule_degree(r);
                    self.trigger(r, d);
                }
            }
            Activation::First { n, threshold } | Activation::Last { n, threshold } => {
                let first = matches!(block.activation, Activation::First { .. });
                let mut fired = 0u32;
                for k in 0..n_candidates {
                    let r = self.candidates[if first { k } else { n_candidates - 1 - k }] as usize;
                    let d = self.rule_degree(r);
                    if fired < n && t.gt(d, 0.0) && t.ge(d, threshold) {
                        self.trigger(r, d);
                        fired += 1;
                    }
                }
            }
            Activation::Highest { n } | Activation::Lowest { n } => {
                let highest = matches!(block.activation, Activation::Highest { .. });
                self.heap.clear();
                for k in 0..n_candidates {
                    let r = self.candidates[k] as usize;
                    let d = self.rule_degree(r);
                    if t.gt(d, 0.0) {
                        heap_push(&mut self.heap, r as u32, &self.degrees, highest);
                    }
                }
                for _ in 0..n {
                    let Some(r) = heap_pop(&mut self.heap, &self.degrees, highest) else {
                        break;
                    };
                    let d = self.degrees[r as usize];
                    self.trigger(r as usize, d);
                }
            }
            Activation::Proportional => {
                let mut sum = 0.0;
                for k in 0..n_candidates {
                    let r = self.candidates[k] as usize;
                    sum += self.rule_degree(r);
                }
                for k in 0..n_candidates {
                    let r = self.candidates[k] as usize;
                    let d = self.degrees[r] / sum;
                    self.degrees[r] = d;
                    self.trigger(r, d);
                }
            }
            Activation::Threshold {
                comparison,
                threshold,
            } => {
                for k in 0..n_candidates {
                    let r = self.candidates[k] as usize;
                    let d = self.rule_degree(r);
                    let pass = match comparison {
                        Comparison::Lt => t.lt(d, threshold),
                        Comparison::Le => t.le(d, threshold),
                        Comparison::Eq => t.eq(d, threshold),
                        Comparison::Ne => !t.eq(d, threshold),
                        Comparison::Ge => t.ge(d, threshold),
                        Comparison::Gt => t.gt(d, threshold),
                    };
                    if pass {
                        self.trigger(r, d);
                    }
                }
            }
        }
    }

    fn defuzzify(&mut self, o: usize) {
        let out = &self.plan.outputs[o];
        if !out.var.enabled {
            return;
        }
        let result = if self.live[o] == 0 && self.activated[o].is_empty() {
            None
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
                    let term = &self.plan.terms[a.term as usize];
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
                if matches!(d, Defuzzifier::WeightedAverage { .. }) {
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
                };
                match self.plan.outputs[o].samples {
                    Some(table) => {
                        let first = self.plan.outputs[o].var.terms.start;
                        set.tabulated(d, table, first, &mut self.scratch)
                    }
                    None => set.defuzzify(d, &mut self.scratch),
                }
            }
        }
    }
}

/// A lean rule of degree `d`: where it fires, its terms' degrees raised as `fire` lists
/// them.
#[inline(always)]
fn fire_lean(
    fire: &[Fire],
    term_degree: &mut [f64],
    live: &mut [u64],
    tol: Tol,
    rule: &PlanRule,
    d: f64,
) {
    if tol.positive(d) {
        for f in &fire[rule.conclusions.start as usize..rule.conclusions.end as usize] {
            raise(term_degree, live, f, d);
        }
    }
}

/// Raises dense term `f` to degree `d`: the maximum with its entry's degree (NaN for
/// none, which fuzzylite's maximum ignores), and its bit in `live`.
#[inline(always)]
fn raise(term_degree: &mut [f64], live: &mut [u64], f: &Fire, d: f64) {
    let t = &mut term_degree[f.term as usize];
    *t = fuzzy::fmax(*t, d);
    live[f.output as usize] |= f.bit;
}

/// The walk of a kernel block's trie over `slots`: depth first from each open root in
/// turn, `visit(rules, run)` for the rules ending at each node whose factors are all
/// open, with `run` its path's factors folded by `and`. Leaves are visited in place.
#[inline(always)]
fn trie_walk(
    index: &RuleIndex,
    slots: &[f64],
    and: impl Fn(f64, f64) -> f64 + Copy,
    stack: &mut Vec<(u32, f64)>,
    mut visit: impl FnMut(&[u32], f64),
) {
    stack.clear();
    for n in index.roots.clone() {
        let v = slots[index.nodes[n as usize].slot as usize];
        if !open(v) {
            continue;
        }
        stack.push((n, v));
        while let Some((n, run)) = stack.pop() {
            let node = &index.nodes[n as usize];
            if !node.rules.is_empty() {
                visit(index.rules_of(node), run);
            }
            for c in node.children.clone() {
                let child = &index.nodes[c as usize];
                let v = slots[child.slot as usize];
                if open(v) {
                    let next = and(run, v);
                    if child.children.is_empty() {
                        visit(index.rules_of(child), next);
                    } else {
                        stack.push((c, next));
                    }
                }
            }
        }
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

/// libstdc++'s `priority_queue` push, so that ties pop in fuzzylite's order.
/// The heap's order: for `highest`, a rule of lower degree is "less".
fn heap_less(deg: &[f64], highest: bool) -> impl Fn(u32, u32) -> bool + '_ {
    move |a, b| {
        if highest {
            deg[a as usize] < deg[b as usize]
        } else {
            deg[a as usize] > deg[b as usize]
        }
    }
}

fn heap_push(h: &mut Vec<u32>, v: u32, deg: &[f64], highest: bool) {
    h.push(v);
    let hole = h.len() - 1;
    sift_up(h, hole, v, &heap_less(deg, highest));
}

/// Moves `v` up from `hole` while its parent is less, then writes it there.
fn sift_up(h: &mut [u32], mut hole: usize, v: u32, less: &impl Fn(u32, u32) -> bool) {
    while hole > 0 {
        let parent = (hole - 1) / 2;
        if less(h[parent], v) {
            h[hole] = h[parent];
            hole = parent;
        } else {
            break;
        }
    }
    h[hole] = v;
}

/// libstdc++'s `priority_queue` pop.
fn heap_pop(h: &mut Vec<u32>, deg: &[f64], highest: bool) -> Option<u32> {
    let less = heap_less(deg, highest);
    let n = h.len();
    if n == 0 {
        return None;
    }
    let top = h[0];
    if n > 1 {
        let v = h[n - 1];
        h[n - 1] = h[0];
        let len = n - 1;
        let mut hole = 0usize;
        let mut child = 0usize;
        while len > 0 && child < (len - 1) / 2 {
            child = 2 * (child + 1);
            if less(h[child], h[child - 1]) {
                child -= 1;
            }
            h[hole] = h[child];
            hole = child;
        }
        if len % 2 == 0 && len >= 2 && child == (len - 2) / 2 {
            child = 2 * (child + 1);
            h[hole] = h[child - 1];
            hole = child - 1;
        }
        sift_up(h, hole, v, &less);
    }
    h.pop();
    Some(top)
}
