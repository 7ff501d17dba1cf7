//! The code both languages write alike: each op, a rule's degree and its conclusions,
//! and the trie walks of indexed blocks. What differs between C and Rust is only how
//! each writes a statement or an access, which [`Lang`] says.

use std::fmt::Write;

use super::{hedge_code, shape_code, snorm_code, tnorm_code, Analysis, Syntax};
use crate::model::{Profile, ShapeKind, TNorm};
use crate::plan::{Op, Plan, Slot, Target};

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
    fn term_value(&self, t: u32, x: &str) -> String;
    /// `then` where term `bit` of output `o`'s live set is, else 0.
    fn if_live(&self, o: usize, bit: u32, then: &str) -> String;
    /// The statement folding the degrees of output `o`'s entries (from `at`) of term
    /// `term` into slot `out`, by the s-norm of code `norm`, or summed.
    fn fold_entries(
        &self,
        ind: &str,
        entries: (usize, usize),
        of: (u32, Option<u32>),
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
    /// into output `o`'s entries from `at`, `cap` of them (`entries`: `at`, `cap`, `o`).
    fn add_merged(
        &self,
        ind: &str,
        entries: (usize, usize, usize),
        t: u32,
        imp: i64,
        dv: &str,
    ) -> String;
    /// A new entry of term `t` at degree `dv` for output `o`, whose entries start at `at`
    /// (`entries`), implied by the t-norm of code `imp`, its term complemented or not
    /// (`how`).
    fn push_entry(
        &self,
        ind: &str,
        entries: (usize, usize),
        t: u32,
        how: (i64, bool),
        dv: &str,
    ) -> String;
    /// Candidate `k` of block `b` marked.
    fn candidate(&self, ind: &str, b: usize, k: usize) -> String;
}

/// A plan's rules as code in one language.
pub(super) struct Rules<'a> {
    pub plan: &'a Plan,
    pub a: &'a Analysis<'a>,
    pub lang: &'a dyn Lang,
}

impl Rules<'_> {
    /// The membership of term `t` at `x` (an expression).
    fn term_expr(&self, t: u32, x: &str) -> String {
        let term = &self.plan.terms[t as usize];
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
                let o = output as usize;
                let agg = plan.outputs[o].aggregation;
                if !a.outputs[o].dense {
                    let norm = agg.map(snorm_code);
                    return l.fold_entries(ind, (a.entry_at[o], o), (term, norm), out);
                }
                let bit = term - plan.outputs[o].var.terms.start;
                match agg {
                    Some(n) => {
                        let td = l.work("td", term as usize);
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
        let imp = plan.blocks[rule.block as usize]
            .implication
            .map_or(-1, |t| tnorm_code(t) as i64);
        let mut s = l.if_positive(ind);
        let mut running = "d".to_string();
        let i2 = format!("{ind}    ");
        for (k, cn) in plan.conclusions_of(rule).iter().enumerate() {
            match cn.target {
                Target::Output(o) => {
                    let o = o as usize;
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
                    let comp = plan.complements(o as u32, hedges);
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
                    let at = a.entry_at[o];
                    if a.outputs[o].merge && a.outputs[o].dense {
                        let bit = t - plan.outputs[o].var.terms.start;
                        let (td, live) = (l.work("td", t as usize), l.work("live", o));
                        let _ = writeln!(
                            s,
                            "{i2}{td} = fz_max({td}, {dv});\n{i2}{live} |= {} << {bit};",
                            l.one_bit()
                        );
                    } else if a.outputs[o].merge {
                        s.push_str(&l.add_merged(&i2, (at, a.entry_cap[o], o), t, imp, &dv));
                    } else {
                        s.push_str(&l.push_entry(&i2, (at, o), t, (imp, comp), &dv));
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
                    o.push_str(&self.rule_degree(r as usize, var, &i));
                    o.push_str(&self.trigger(r as usize, &i));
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
            c.push_str(&self.degree(r as usize, ind));
            c.push_str(&self.trigger(r as usize, ind));
        }
        c
    }

    /// The marks of the candidates of indexed block `b` (its rules from `first`): its
    /// other rules at `ind`, then those its trie reaches, from scopes `depth` deep.
    pub fn candidates(&self, b: usize, first: usize, depth: usize, ind: &str) -> String {
        let l = self.lang;
        let index = self.plan.blocks[b]
            .index
            .as_ref()
            .expect("an indexed block");
        let mut c = String::new();
        for &r in &index.others {
            c.push_str(&l.candidate(ind, b, r as usize - first));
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
                        .push_str(&l.candidate(&i, b, r as usize - first));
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
}
