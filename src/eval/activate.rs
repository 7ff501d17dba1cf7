//! Rule blocks by activation method: the general path (fuzzylite's order, its heap order
//! for highest and lowest, its trigger threshold), and the shorter paths of kernel and
//! minimal blocks and lean rules that the plan's analysis names.

use super::*;

impl Evaluator<'_> {
    /// A rule's activation degree: its weight times its condition.
    fn rule_degree(&mut self, r: Id<PlanRule>) -> f64 {
        // The plan's tables read once: a slot written may, for all the compiler knows,
        // be the evaluator's own fields.
        let plan = self.plan;
        let rule = &plan.rules[r];
        for op in &plan.ops[rule.ops.start as usize..rule.ops.end as usize] {
            let v = self.op(op);
            self.slots[op.out().index()] = v;
        }
        let d = rule.weight * self.slots[rule.condition.index()];
        self.degrees[r.index()] = d;
        d
    }

    /// Adds a fired rule's conclusions; a degree below the trigger threshold adds none.
    #[inline(never)]
    fn trigger(&mut self, r: Id<PlanRule>, degree: f64) {
        if !self.tol.positive(degree) {
            return;
        }
        let rule = &self.plan.rules[r];
        let implication = self.plan.blocks[rule.block].implication;
        let mut running = degree;
        for c in self.plan.conclusions_of(rule) {
            let hedges = &self.plan.hedges[c.hedges.start as usize..c.hedges.end as usize];
            match c.target {
                Target::Output(o) => {
                    if !self.plan.outputs[o].var.enabled {
                        continue;
                    }
                    // fuzzylite 6.0 lets a conclusion's hedges change the degree the
                    // following conclusions of the rule receive; `exact` does not.
                    let mut d = if self.exact { degree } else { running };
                    // MATLAB complements a fuzzy output's term, not the degree.
                    let complement = self.plan.complements(o, hedges);
                    if !complement {
                        for h in hedges.iter().rev() {
                            d = fuzzy::hedge(*h, d, self.tol);
                        }
                    }
                    running = d;
                    if self.plan.analysis.outputs[o.index()].merge {
                        self.add_merged(o.index(), c.term, implication, d);
                    } else {
                        self.filled = true;
                        self.activated[o.index()].push(Activated {
                            term: c.term,
                            degree: d,
                            implication,
                            complement,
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
            self.candidates.extend(block.rules);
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
    fn add_merged(&mut self, o: usize, term: Id<PlanTerm>, implication: Option<TNorm>, d: f64) {
        if self.plan.analysis.outputs[o].dense {
            let f = Fire {
                output: Id::new(o),
                term,
                bit: 1 << self.plan.outputs[o].var.terms.offset(term),
            };
            raise(&mut self.term_degree, &mut self.live, &f, d);
            return;
        }
        let at = self.entry_of[term.index()];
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
            self.entry_of[term.index()] = entries.len() as u32;
        }
        self.filled = true;
        entries.push(Activated {
            term,
            degree: d,
            implication,
            complement: false,
        });
    }

    /// A rule of a kernel block the walk reached, whose path folds to `run`.
    #[inline(always)]
    fn kernel_rule(&mut self, b: usize, r: Id<PlanRule>, run: f64) {
        let plan = self.plan;
        let rule = &plan.rules[r];
        let d = rule.weight * run;
        self.degrees[r.index()] = d;
        self.evaluated[b].push(r);
        if self.plan.analysis.rules[r.index()].lean {
            let tol = self.tol;
            fire_lean(
                &self.plan.analysis.fire,
                &mut self.term_degree,
                &mut self.live,
                tol,
                rule,
                d,
            );
        } else if self.plan.analysis.rules[r.index()].simple {
            if self.tol.positive(d) {
                let implication = plan.blocks[b].implication;
                for c in plan.conclusions_of(rule) {
                    if let Target::Output(o) = c.target {
                        self.add_merged(o.index(), c.term, implication, d);
                    }
                }
            }
        } else {
            self.trigger(r, d);
        }
    }

    /// A kernel block: the trie walk computes each reached rule's degree as the t-norm
    /// folded along its path (the rule's own ops, in their order), then the block's
    /// other rules run as usual.
    pub(super) fn activate_kernel(&mut self, b: usize) {
        let plan = self.plan;
        let block = &plan.blocks[b];
        let index = block.index.as_ref().expect("a kernel block is indexed");
        let norm = block.conjunction.expect("a kernel block has a conjunction");
        self.forget_degrees(b);
        // The t-norm chosen once, not per node.
        let tol = self.tol;
        let (slots, stack, reached) = (&self.slots, &mut self.kernel_walk, &mut self.reached);
        reached.clear();
        let visit =
            |rules: &[Id<PlanRule>], run: f64| reached.extend(rules.iter().map(|&r| (r, run)));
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
            let d = self.rule_degree(r);
            self.evaluated[b].push(r);
            self.trigger(r, d);
        }
    }

    /// Sets to 0 the degrees the last evaluation of indexed block `b` set (rules it does
    /// not reach keep 0).
    #[inline(always)]
    fn forget_degrees(&mut self, b: usize) {
        for k in 0..self.evaluated[b].len() {
            let r = self.evaluated[b][k];
            self.degrees[r.index()] = 0.0;
        }
        self.evaluated[b].clear();
    }

    /// A kernel block under the minimum whose rules are all lean and all in its trie:
    /// the common case, its walk in line. Its rules' degrees are not kept:
    /// [`Self::degrees`] walks the trie again when asked.
    #[inline(always)]
    pub(super) fn activate_minimal(&mut self, b: usize) {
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
                let rule = &plan.rules[r];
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

    /// A straight block: each rule's degree and conclusions in turn. Its rules are all
    /// evaluated, so each sets its own degree: no candidates, nothing to clear first.
    pub(super) fn activate_straight(&mut self, b: usize) {
        for r in self.plan.blocks[b].rules {
            let d = self.rule_degree(r);
            self.fire_general(r, d);
        }
    }

    /// A rule under general activation fired at degree `d`: a lean rule's conclusions
    /// are dense terms' degrees raised, what [`Self::trigger`] comes to for them without
    /// its cases.
    #[inline(always)]
    fn fire_general(&mut self, r: Id<PlanRule>, d: f64) {
        let plan = self.plan;
        if plan.analysis.rules[r.index()].lean {
            let (fire, rule) = (&plan.analysis.fire, &plan.rules[r]);
            fire_lean(
                fire,
                &mut self.term_degree,
                &mut self.live,
                self.tol,
                rule,
                d,
            );
        } else {
            self.trigger(r, d);
        }
    }

    /// A block that is not a kernel: its rules one by one, as its activation method
    /// says. Kept out of line, so that the kernel's code stays together.
    #[inline(never)]
    pub(super) fn activate_rules(&mut self, b: usize) {
        let block = &self.plan.blocks[b];
        // Rules not evaluated keep degree 0: reset what the last evaluation set.
        if block.index.is_some() {
            self.forget_degrees(b);
        } else {
            for r in block.rules {
                self.degrees[r.index()] = 0.0;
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
                    let r = self.candidates[k];
                    let d = self.rule_degree(r);
                    self.fire_general(r, d);
                }
            }
            Activation::First { n, threshold } | Activation::Last { n, threshold } => {
                let first = matches!(block.activation, Activation::First { .. });
                let mut fired = 0u32;
                for k in 0..n_candidates {
                    let r = self.candidates[if first { k } else { n_candidates - 1 - k }];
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
                    let r = self.candidates[k];
                    let d = self.rule_degree(r);
                    if t.gt(d, 0.0) {
                        heap_push(&mut self.heap, r, &self.degrees, highest);
                    }
                }
                for _ in 0..n {
                    let Some(r) = heap_pop(&mut self.heap, &self.degrees, highest) else {
                        break;
                    };
                    let d = self.degrees[r.index()];
                    self.trigger(r, d);
                }
            }
            Activation::Proportional => {
                let mut sum = 0.0;
                for k in 0..n_candidates {
                    let r = self.candidates[k];
                    sum += self.rule_degree(r);
                }
                for k in 0..n_candidates {
                    let r = self.candidates[k];
                    let d = self.degrees[r.index()] / sum;
                    self.degrees[r.index()] = d;
                    self.trigger(r, d);
                }
            }
            Activation::Threshold {
                comparison,
                threshold,
            } => {
                for k in 0..n_candidates {
                    let r = self.candidates[k];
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
    let t = &mut term_degree[f.term.index()];
    *t = fuzzy::fmax(*t, d);
    live[f.output.index()] |= f.bit;
}

/// The walk of a kernel block's trie over `slots`: depth first from each open root in
/// turn, `visit(rules, run)` for the rules ending at each node whose factors are all
/// open, with `run` its path's factors folded by `and`. Leaves are visited in place.
#[inline(always)]
pub(super) fn trie_walk(
    index: &RuleIndex,
    slots: &[f64],
    and: impl Fn(f64, f64) -> f64 + Copy,
    stack: &mut Vec<(u32, f64)>,
    mut visit: impl FnMut(&[Id<PlanRule>], f64),
) {
    stack.clear();
    for n in index.roots.clone() {
        let v = slots[index.nodes[n as usize].slot.index()];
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
                let v = slots[child.slot.index()];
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

/// libstdc++'s `priority_queue` push, so that ties pop in fuzzylite's order.
/// The heap's order: for `highest`, a rule of lower degree is "less".
fn heap_less(deg: &[f64], highest: bool) -> impl Fn(Id<PlanRule>, Id<PlanRule>) -> bool + '_ {
    move |a, b| {
        if highest {
            deg[a.index()] < deg[b.index()]
        } else {
            deg[a.index()] > deg[b.index()]
        }
    }
}

fn heap_push(h: &mut Vec<Id<PlanRule>>, v: Id<PlanRule>, deg: &[f64], highest: bool) {
    h.push(v);
    let hole = h.len() - 1;
    sift_up(h, hole, v, &heap_less(deg, highest));
}

/// Moves `v` up from `hole` while its parent is less, then writes it there.
fn sift_up(
    h: &mut [Id<PlanRule>],
    mut hole: usize,
    v: Id<PlanRule>,
    less: &impl Fn(Id<PlanRule>, Id<PlanRule>) -> bool,
) {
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
fn heap_pop(h: &mut Vec<Id<PlanRule>>, deg: &[f64], highest: bool) -> Option<Id<PlanRule>> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// A straight block gives the general path's numbers, degrees and strengths bit for
    /// bit: the plans of the shipped rules and fixtures with straight blocks (of lean
    /// rules, of TSK rules, of a supervisor's contexts, of rules to memory outputs),
    /// evaluated as
    /// they are and with every block sent down the general path, on random rows (a
    /// NaN input now and then, and values past the ranges).
    #[test]
    fn straight_blocks_are_the_general_path() {
        let dir = "tests/data/check/ok";
        let files = [
            (
                "activation.fz",
                include_str!("../../tests/data/check/ok/activation.fz"),
            ),
            (
                "support/sensors.fz",
                include_str!("../../tests/data/check/ok/support/sensors.fz"),
            ),
            (
                "support/motion.fz",
                include_str!("../../tests/data/check/ok/support/motion.fz"),
            ),
            (
                "differential.fz",
                include_str!("../../tests/data/check/ok/differential.fz"),
            ),
            (
                "module.fz",
                include_str!("../../tests/data/check/ok/module.fz"),
            ),
            (
                "units.fz",
                include_str!("../../tests/data/check/ok/units.fz"),
            ),
            (
                "jfuzzy_tipper.fcl",
                include_str!("../../tests/data/check/ok/jfuzzy_tipper.fcl"),
            ),
            ("tsk.fz", include_str!("../../tests/data/check/ok/tsk.fz")),
            (
                "memory.fz",
                include_str!("../../tests/data/check/ok/memory.fz"),
            ),
        ];
        let mut loader = files
            .iter()
            .fold(crate::embedded::rules_loader(), |l, (name, text)| {
                l.with(&format!("{dir}/{name}"), text)
            });
        let rules = ["goal", "emergency", "supervisor", "avoid"].map(|f| format!("rules/{f}.fz"));
        let fixtures = [
            "activation.fz",
            "differential.fz",
            "units.fz",
            "jfuzzy_tipper.fcl",
            "tsk.fz",
            "memory.fz",
        ]
        .map(|f| format!("{dir}/{f}"));
        let paths = rules.iter().chain(&fixtures);
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(11);
        let (mut straight, mut not_lean) = (0, 0);
        for path in paths {
            let Ok(compiled) = crate::compile(path, &mut loader) else {
                panic!("{path} compiles");
            };
            let plan = compiled.plan;
            straight += plan.analysis.blocks.iter().filter(|c| c.straight).count();
            // Straight blocks' rules that go through the general trigger.
            not_lean += plan.rules[..]
                .iter()
                .zip(&plan.analysis.rules)
                .filter(|(r, c)| plan.analysis.blocks[r.block.index()].straight && !c.lean)
                .count();
            let mut general = plan.clone();
            general
                .analysis
                .blocks
                .iter_mut()
                .for_each(|c| c.straight = false);
            let (mut a, mut b) = (Evaluator::new(&plan), Evaluator::new(&general));
            for _ in 0..2000 {
                let row: Vec<f64> = plan
                    .inputs
                    .iter()
                    .map(|v| match rng.random_range(0..40) {
                        0 => f64::NAN,
                        _ => {
                            let w = v.hi - v.lo;
                            rng.random_range(v.lo - 0.1 * w..=v.hi + 0.1 * w)
                        }
                    })
                    .collect();
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(a.eval(&row)), bits(b.eval(&row)), "{path} at {row:?}");
                assert_eq!(bits(&a.degrees()), bits(&b.degrees()), "{path} at {row:?}");
                assert_eq!(
                    bits(a.strengths()),
                    bits(b.strengths()),
                    "{path} at {row:?}"
                );
            }
        }
        assert!(straight >= 4, "only {straight} straight blocks were tried");
        assert!(
            not_lean >= 4,
            "only {not_lean} rules of straight blocks are not lean"
        );
    }
}
