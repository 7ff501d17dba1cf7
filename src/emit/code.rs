//! The code both languages write alike: each op, a rule's degree and its conclusions,
//! each block (the trie walks of indexed ones, the choice of an activation method's
//! loop), and each output's defuzzification. What differs
//! between C and Rust is only how each writes a statement, an access or a call, which
//! [`Lang`] says.

use std::fmt::Write;

use super::{
    defuzz_code, hedge_code, shape_code, snorm_code, tnorm_code, Analysis, Closed, Syntax,
};
use crate::fuzzy;
use crate::model::{Activation, Comparison, Defuzzifier, Profile, ShapeKind, TNorm, WeightedKind};
use crate::plan::{Id, Ids, Op, Plan, PlanTerm, Slot, Target};

/// Where output `o`'s entries lie in the work area's array of them: from `at`, at most
/// `cap` of them.
#[derive(Debug, Clone, Copy)]
pub(super) struct Entries {
    pub o: usize,
    pub at: usize,
    pub cap: usize,
}

/// How a language writes the statements and accesses of the engine's code.
pub(super) trait Lang: Syntax {
    /// Element `i` of the work area's array `field` (`w->m[3]`, `w.m[3]`).
    fn work(&self, field: &str, i: usize) -> String;
    /// Element `i` of the state's array `field`.
    fn state(&self, field: &str, i: usize) -> String;
    /// A runtime function of the tolerance after `args`.
    fn with_tol(&self, f: &str, args: &str) -> String;
    /// The membership at `x` of a term of shape `code` by the runtime's shapes.
    fn membership(&self, code: u32, params: std::ops::Range<u32>, height: f64, x: &str) -> String;
    /// The membership at `x` of term `t`, computed from the variables' values.
    fn term_value(&self, t: Id<PlanTerm>, x: &str) -> String;
    /// `then` where term `bit` of output `o`'s live set is, else 0.
    fn if_live(&self, o: usize, bit: usize, then: &str) -> String;
    /// The statement folding the degrees of an output's `entries` of term `term` into
    /// slot `out`, by the s-norm of code `norm`, or summed.
    fn fold_entries(
        &self,
        ind: &str,
        entries: Entries,
        of: (Id<PlanTerm>, Option<u32>),
        out: Slot,
    ) -> String;
    /// `name = e` as a new variable, one line.
    fn let_value(&self, ind: &str, name: &str, e: &str) -> String;
    /// `v` written to slot `out`, as an op's statement.
    fn assign(&self, ind: &str, out: Slot, v: &str) -> String;
    /// The opening of the scope of a fired rule's conclusions.
    fn if_positive(&self, ind: &str) -> String;
    /// The opening of the scope guarded by `v` being open (above 0, not NaN).
    fn if_open(&self, ind: &str, v: &str) -> String;
    /// 1 as a 64-bit mask.
    fn one_bit(&self) -> &'static str;
    /// A merged entry of term `t` at degree `dv`, implied by the t-norm of code `imp`,
    /// into an output's `entries`.
    fn add_merged(
        &self,
        ind: &str,
        entries: Entries,
        t: Id<PlanTerm>,
        imp: i64,
        dv: &str,
    ) -> String;
    /// A new entry of term `t` at degree `dv` among an output's `entries`, implied by the
    /// t-norm of code `imp`, its term complemented or not (`how`).
    fn push_entry(
        &self,
        ind: &str,
        entries: Entries,
        t: Id<PlanTerm>,
        how: (i64, bool),
        dv: &str,
    ) -> String;
    /// Candidate `k` of block `b` marked.
    fn candidate(&self, ind: &str, b: usize, k: usize) -> String;
    /// The opening of the scope of candidate `k` of block `b`, where it is marked.
    fn if_candidate(&self, ind: &str, b: usize, k: usize) -> String;

    /// The comment heading block `b`, declared at `location`.
    fn block_comment(&self, b: usize, location: &str) -> String;
    /// The marks of block `b`'s `n` candidates declared, none set.
    fn candidate_marks(&self, ind: &str, b: usize, n: usize) -> String;
    /// The list `cl` of a block's `nc` candidates, in rule order from rule `first`: its
    /// `n` rules, or the marked ones where `indexed` (block `b`'s).
    fn candidate_list(&self, b: usize, n: usize, first: usize, indexed: bool) -> String;
    /// A test of the tolerance on `args` by the runtime's `f` (`gt`, `eq`, …).
    fn tol_test(&self, f: &str, args: &str) -> String;
    /// The first (or last: `pick` is the candidate's index) `limit` candidates whose
    /// degree passes `test` triggered.
    fn fire_first(&self, pick: &str, limit: u64, test: &str) -> String;
    /// The `limit` candidates of highest degree (of lowest where not `highest`) among
    /// those above 0 triggered, in the heap's order; `n` the block's rules.
    fn fire_highest(&self, n: usize, limit: u64, highest: bool) -> String;
    /// Every candidate triggered at its degree over the sum of theirs.
    fn fire_proportional(&self) -> String;
    /// Every candidate whose degree passes `test` triggered.
    fn fire_passing(&self, test: &str) -> String;

    /// The opening of the scope of output `name` (declared at `location`), declaring
    /// its value `v`, whether it has one (`has`) and whether a closed form gave it
    /// (`done`).
    fn output_open(&self, name: &str, location: &str) -> String;
    /// Output `o`'s closed-form centroid of its live terms (of `terms`) into `v`, where
    /// one applies.
    fn closed_centroid(&self, o: usize, terms: Ids<PlanTerm>, closed: Closed) -> String;
    /// An output's live terms (`terms`) as its `entries`, in term order, implied by the
    /// t-norm of code `imp`.
    fn materialize(&self, entries: Entries, terms: Ids<PlanTerm>, imp: i64) -> String;
    /// The weighted value of an output's `entries` into `v`: each entry's term
    /// read as a function of the variables where `tsk` (or a linear, constant or
    /// function term), else its Tsukamoto inverse over `range`; `value` of `sum` and
    /// `wsum`.
    fn weighted(&self, entries: Entries, tsk: bool, range: (f64, f64), value: &str) -> String;
    /// `then` where `cond` holds, else `otherwise`, as an expression.
    fn choose(&self, cond: &str, then: &str, otherwise: &str) -> String;
    /// The integral defuzzification of an output's `entries` into `v`: their set under
    /// the s-norm of code `agg` over `range`, by `how`.
    fn defuzzify(&self, entries: Entries, agg: i64, range: (f64, f64), how: SetCall) -> String;
    /// `v` the midpoint `mid` where output `o` has no entry.
    fn no_entry(&self, o: usize, mid: &str) -> String;
    /// `body` where no closed form gave `v`.
    fn unless_done(&self, body: &str) -> String;
    /// Output `o`'s value: `v` where it has one, else its last finite value where
    /// `lock_previous`, else `default`.
    fn result(&self, o: usize, lock_previous: bool, default: &str) -> String;
    /// Output `o`'s last finite value kept, then `v` its `result`.
    fn keep_previous(&self, o: usize, result: &str) -> String;
    /// `v` stored as output `o`'s value, bound to `range` where given, and the output's
    /// scope closed.
    fn output_close(&self, o: usize, range: Option<(f64, f64)>) -> String;
}

/// How a set of entries is defuzzified: MATLAB's sampling at `points`, from the
/// output's tables, or fuzzylite's loop, at the defuzzifier of code `kind` and
/// resolution `res`.
pub(super) enum SetCall {
    Matlab { kind: u32, points: u32 },
    Tabulated { kind: u32, res: u32 },
    General { kind: u32, res: u32 },
}

/// A plan as code in one language.
pub(super) struct Code<'a> {
    pub plan: &'a Plan,
    pub a: &'a Analysis<'a>,
    pub lang: &'a dyn Lang,
}

impl Code<'_> {
    /// The membership of term `t` at `x` (an expression).
    fn term_expr(&self, t: Id<PlanTerm>, x: &str) -> String {
        let term = &self.plan.terms[t];
        match term.shape {
            ShapeKind::Linear | ShapeKind::Function => self.lang.term_value(t, x),
            shape => self
                .lang
                .membership(shape_code(shape), term.params.clone(), term.height, x),
        }
    }

    /// One op as a statement.
    pub fn op(&self, op: &Op, ind: &str) -> String {
        let (plan, a, l) = (self.plan, self.a, self.lang);
        let m = |s: Slot| l.work("m", s.index());
        let v = match *op {
            Op::Fuzzify { input, term, .. } => self.term_expr(term, &l.input(input)),
            Op::OutputDegree { output, term, out } => {
                let o = output.index();
                let agg = plan.outputs[o].aggregation;
                if !a.outputs[o].dense {
                    let norm = agg.map(snorm_code);
                    return l.fold_entries(ind, a.entries(o), (term, norm), out);
                }
                let bit = plan.outputs[o].var.terms.offset(term);
                match agg {
                    Some(n) => {
                        let td = l.work("td", term.index());
                        let then = l.with_tol("snorm", &format!("{}, 0.0, {td}", snorm_code(n)));
                        l.if_live(o, bit, &then)
                    }
                    None => "0.0".into(),
                }
            }
            Op::Const { value, .. } => l.number(value),
            Op::Hedge { hedge, arg, .. } => {
                l.with_tol("hedge", &format!("{}, {}", hedge_code(hedge), m(arg)))
            }
            Op::Complement { arg, .. } => format!("1.0 - {}", m(arg)),
            Op::And { norm, a, b, .. } => l.with_tol(
                "tnorm",
                &format!("{}, {}, {}", tnorm_code(norm), m(a), m(b)),
            ),
            Op::Or { norm, a, b, .. } => l.with_tol(
                "snorm",
                &format!("{}, {}, {}", snorm_code(norm), m(a), m(b)),
            ),
        };
        l.assign(ind, op.out(), &v)
    }

    /// `d`, the degree of rule `r` (its weight times `of`), also kept in `deg`.
    fn rule_degree(&self, r: usize, of: &str, ind: &str) -> String {
        let (weight, deg) = (
            self.lang.number(self.plan.rules[r].weight),
            self.lang.work("deg", r),
        );
        format!("{ind}d = {weight} * {of};\n{ind}{deg} = d;\n")
    }

    /// A rule's ops, then its degree into `d` and `deg`.
    pub fn degree(&self, r: usize, ind: &str) -> String {
        let plan = self.plan;
        let rule = &plan.rules[r];
        let mut s = String::new();
        for i in rule.ops.clone() {
            s.push_str(&self.op(&plan.ops[i as usize], ind));
        }
        s + &self.rule_degree(r, &self.lang.work("m", rule.condition.index()), ind)
    }

    /// A fired rule's conclusions, of degree `d`.
    pub fn trigger(&self, r: usize, ind: &str) -> String {
        let (plan, a, l) = (self.plan, self.a, self.lang);
        let rule = &plan.rules[r];
        let exact = plan.profile != Profile::Fuzzylite6;
        let imp = plan.blocks[rule.block]
            .implication
            .map_or(-1, |t| tnorm_code(t) as i64);
        let mut s = l.if_positive(ind);
        let mut running = "d".to_string();
        let i2 = format!("{ind}    ");
        for (k, cn) in plan.conclusions_of(rule).iter().enumerate() {
            match cn.target {
                Target::Output(o) => {
                    let o = o.index();
                    if !plan.outputs[o].var.enabled {
                        continue;
                    }
                    // fuzzylite 6.0 lets a conclusion's hedges change the degree the
                    // following conclusions receive; the other profiles do not.
                    let mut dv = if exact {
                        "d".to_string()
                    } else {
                        running.clone()
                    };
                    let hedges = &plan.hedges[cn.hedges.start as usize..cn.hedges.end as usize];
                    let comp = plan.complements(Id::new(o), hedges);
                    if !hedges.is_empty() && !comp {
                        let name = format!("h{k}");
                        let mut e = dv.clone();
                        for h in hedges.iter().rev() {
                            e = l.with_tol("hedge", &format!("{}, {e}", hedge_code(*h)));
                        }
                        s.push_str(&l.let_value(&i2, &name, &e));
                        dv = name;
                    }
                    running = dv.clone();
                    let t = cn.term;
                    let entries = a.entries(o);
                    if a.outputs[o].merge && a.outputs[o].dense {
                        let bit = plan.outputs[o].var.terms.offset(t);
                        let (td, live) = (l.work("td", t.index()), l.work("live", o));
                        let _ = writeln!(
                            s,
                            "{i2}{td} = fz_max({td}, {dv});\n{i2}{live} |= {} << {bit};",
                            l.one_bit()
                        );
                    } else if a.outputs[o].merge {
                        s.push_str(&l.add_merged(&i2, entries, t, imp, &dv));
                    } else {
                        s.push_str(&l.push_entry(&i2, entries, t, (imp, comp), &dv));
                    }
                }
                Target::Behaviour(b) => {
                    let st = l.state("strengths", b as usize);
                    let _ = writeln!(s, "{i2}{st} = fz_max({st}, d);");
                }
            }
        }
        let _ = writeln!(s, "{ind}}}");
        s
    }

    /// A kernel block, `b`: the trie walk folding each rule's degree along its path, from
    /// scopes `depth` deep, then its other rules at `ind`.
    pub fn kernel(&self, b: usize, depth: usize, ind: &str) -> String {
        let (plan, l) = (self.plan, self.lang);
        let block = &plan.blocks[b];
        let index = block.index.as_ref().expect("a kernel block is indexed");
        let norm = block.conjunction.expect("a kernel block has a conjunction");
        let and = |x: &str, y: &str| match norm {
            TNorm::Minimum => format!("fz_min({x}, {y})"),
            TNorm::AlgebraicProduct => format!("{x} * {y}"),
            n => l.with_tol("tnorm", &format!("{}, {x}, {y}", tnorm_code(n))),
        };
        let depth = std::cell::Cell::new(depth);
        let out = std::cell::RefCell::new(String::new());
        super::walk_trie(
            index,
            &mut |slot, var, run| {
                let i = "    ".repeat(depth.get());
                let v = l.work("m", slot.index());
                let val = run.map_or(v.clone(), |r| and(r, &v));
                let mut o = out.borrow_mut();
                o.push_str(&l.if_open(&i, &v));
                o.push_str(&l.let_value(&format!("{i}    "), var, &val));
                depth.set(depth.get() + 1);
            },
            &mut |rules, var| {
                let i = "    ".repeat(depth.get());
                for &r in rules {
                    let mut o = out.borrow_mut();
                    o.push_str(&self.rule_degree(r.index(), var, &i));
                    o.push_str(&self.trigger(r.index(), &i));
                }
            },
            &mut || {
                depth.set(depth.get() - 1);
                let i = "    ".repeat(depth.get());
                let _ = writeln!(out.borrow_mut(), "{i}}}");
            },
        );
        let mut c = out.into_inner();
        for &r in &index.others {
            c.push_str(&self.degree(r.index(), ind));
            c.push_str(&self.trigger(r.index(), ind));
        }
        c
    }

    /// The rules of block `b` under general activation, in order, at `ind`: each rule's
    /// degree and conclusions, in the scope of its mark where the block is indexed.
    pub fn general_rules(&self, b: usize, ind: &str) -> String {
        let block = &self.plan.blocks[b];
        let inner = format!("{ind}    ");
        let mut c = String::new();
        for r in block.rules {
            match block.index {
                Some(_) => c.push_str(&self.lang.if_candidate(ind, b, block.rules.offset(r))),
                None => {
                    let _ = writeln!(c, "{ind}{{");
                }
            }
            c.push_str(&self.degree(r.index(), &inner));
            c.push_str(&self.trigger(r.index(), &inner));
            let _ = writeln!(c, "{ind}}}");
        }
        c
    }

    /// Block `b`, from scopes `depth` deep at `ind`: a kernel's walk, or the marks of
    /// the candidates where it is indexed, then general activation's rules in line, or
    /// the list of its candidates and its activation method over them.
    pub fn block(&self, b: usize, depth: usize, ind: &str) -> String {
        let (plan, l) = (self.plan, self.lang);
        let block = &plan.blocks[b];
        if !block.enabled {
            return String::new();
        }
        let mut c = l.block_comment(b, &plan.locations[block.location as usize]);
        if self.a.blocks[b].kernel {
            c.push_str(&self.kernel(b, depth, ind));
            return c;
        }
        // Which rules may fire: all, or those the trie reaches and the others.
        let (n, indexed) = (block.rules.len(), block.index.is_some());
        let close = format!("{ind}}}\n");
        let _ = writeln!(c, "{ind}{{");
        if indexed {
            c.push_str(&l.candidate_marks(ind, b, n));
            c.push_str(&self.candidates(b, depth, ind));
        }
        if block.activation == Activation::General {
            c.push_str(&self.general_rules(b, ind));
            c.push_str(&close);
            return c;
        }
        // The candidates in rule order, then the activation method over them.
        let first = block.rules.first().index();
        c.push_str(&l.candidate_list(b, n, first, indexed));
        let test = |f: &str, t: f64| l.tol_test(f, &format!("d, {}", l.number(t)));
        c.push_str(&match block.activation {
            Activation::General => unreachable!("general activation is straight-line code"),
            Activation::First {
                n: limit,
                threshold,
            }
            | Activation::Last {
                n: limit,
                threshold,
            } => {
                let pick = match block.activation {
                    Activation::First { .. } => "cl[k]",
                    _ => "cl[nc - 1 - k]",
                };
                let above = l.tol_test("gt", "d, 0.0");
                let test = format!("{above} && {}", test("ge", threshold));
                l.fire_first(pick, limit.into(), &test)
            }
            Activation::Highest { n: limit } | Activation::Lowest { n: limit } => {
                let highest = matches!(block.activation, Activation::Highest { .. });
                l.fire_highest(n, limit.into(), highest)
            }
            Activation::Proportional => l.fire_proportional(),
            Activation::Threshold {
                comparison,
                threshold: t,
            } => l.fire_passing(&match comparison {
                Comparison::Lt => test("lt", t),
                Comparison::Le => test("le", t),
                Comparison::Eq => test("eq", t),
                Comparison::Ne => format!("!{}", test("eq", t)),
                Comparison::Ge => test("ge", t),
                Comparison::Gt => test("gt", t),
            }),
        });
        c.push_str(&close);
        c
    }

    /// The marks of the candidates of indexed block `b`: its other rules at `ind`, then
    /// those its trie reaches, from scopes `depth` deep.
    pub fn candidates(&self, b: usize, depth: usize, ind: &str) -> String {
        let l = self.lang;
        let block = &self.plan.blocks[b];
        let index = block.index.as_ref().expect("an indexed block");
        let mut c = String::new();
        for &r in &index.others {
            c.push_str(&l.candidate(ind, b, block.rules.offset(r)));
        }
        let depth = std::cell::Cell::new(depth);
        let out = std::cell::RefCell::new(c);
        super::walk_trie(
            index,
            &mut |slot, _var, _run| {
                let i = "    ".repeat(depth.get());
                let v = l.work("m", slot.index());
                out.borrow_mut().push_str(&l.if_open(&i, &v));
                depth.set(depth.get() + 1);
            },
            &mut |rs, _var| {
                let i = "    ".repeat(depth.get());
                for &r in rs {
                    out.borrow_mut()
                        .push_str(&l.candidate(&i, b, block.rules.offset(r)));
                }
            },
            &mut || {
                depth.set(depth.get() - 1);
                let i = "    ".repeat(depth.get());
                let _ = writeln!(out.borrow_mut(), "{i}}}");
            },
        );
        out.into_inner()
    }

    /// Output `o`'s defuzzification, by the path the evaluator takes for it: a closed
    /// form where one applies, else its entries (a dense output's made first) by its
    /// defuzzifier; then its default, lock-previous and lock-range.
    pub fn output(&self, o: usize) -> String {
        let (plan, a, l) = (self.plan, self.a, self.lang);
        let out = &plan.outputs[o];
        if !out.var.enabled {
            return String::new();
        }
        let entries = a.entries(o);
        let terms = out.var.terms;
        let range = (out.var.lo, out.var.hi);
        let mut c = l.output_open(&out.var.name, &plan.locations[out.var.location as usize]);
        if let Some(closed) = a.outputs[o].closed {
            c.push_str(&l.closed_centroid(o, terms, closed));
        }
        let mut body = String::new();
        if a.outputs[o].dense {
            // The entries in term order, as the evaluator materializes them.
            let imp = a.outputs[o]
                .implication
                .map_or(-1, |t| tnorm_code(t) as i64);
            body.push_str(&l.materialize(entries, terms, imp));
        }
        let mid = l.number(fuzzy::midpoint(out.var.lo, out.var.hi));
        match out.defuzzifier {
            None => {}
            Some(Defuzzifier::WeightedAverage { kind })
            | Some(Defuzzifier::WeightedSum { kind }) => {
                let avg = matches!(out.defuzzifier, Some(Defuzzifier::WeightedAverage { .. }));
                let v = if avg { "sum / wsum" } else { "sum" };
                // MATLAB gives the midpoint where the weights sum to 0.
                let value = if a.tol.matlab {
                    l.choose("wsum == 0.0", &mid, v)
                } else {
                    v.to_string()
                };
                let tsk = kind == WeightedKind::TakagiSugeno;
                body.push_str(&l.weighted(entries, tsk, range, &value));
            }
            Some(d) => {
                let (kind, res) = defuzz_code(d);
                let agg = out.aggregation.map_or(-1, |n| snorm_code(n) as i64);
                let how = if a.tol.matlab {
                    SetCall::Matlab {
                        kind,
                        points: d.matlab_points(),
                    }
                } else if out.samples.is_some() {
                    SetCall::Tabulated { kind, res }
                } else {
                    SetCall::General { kind, res }
                };
                body.push_str(&l.defuzzify(entries, agg, range, how));
            }
        }
        if a.tol.matlab {
            // MATLAB gives the midpoint of the range when no rule fires.
            body.push_str(&l.no_entry(o, &mid));
        }
        c.push_str(&l.unless_done(&body));
        let result = l.result(o, out.lock_previous, &l.number(out.default));
        c.push_str(&l.keep_previous(o, &result));
        c.push_str(&l.output_close(o, out.var.lock_range.then_some(range)));
        c
    }
}
