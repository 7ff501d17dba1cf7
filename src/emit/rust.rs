//! The Rust writer: one `P.rs` module (tables, the runtime, the engine's code). It
//! needs `std` for the float functions, or, under `#![no_std]`, the `libm` crate and
//! the cargo feature `libm` of the crate that holds it.

use std::fmt::Write;

use super::code::{Code, Entries, Lang, SetCall};
use super::{Analysis, Closed, Files, Syntax};
use crate::model::{Activation, Func, ShapeKind};
use crate::plan::{Id, Ids, Plan, PlanOutput, PlanTerm, PlanVar, Slot};

/// The runtime: the float functions, scalar functions, then fuzzy sets, defuzzifiers and
/// helpers.
const RUNTIME: &str = concat!(
    include_str!("runtime_math.rs.in"),
    include_str!("runtime.rs.in"),
    include_str!("runtime_sets.rs.in")
);

struct RSyntax;

impl Syntax for RSyntax {
    fn number(&self, v: f64) -> String {
        num(v)
    }
    fn call(&self, f: Func, a: &str, b: &str) -> String {
        let name = match f {
            Func::Abs => "m::fabs",
            Func::Sqrt => "m::sqrt",
            Func::Exp => "m::exp",
            Func::Log => "m::log",
            Func::Log10 => "m::log10",
            Func::Sin => "m::sin",
            Func::Cos => "m::cos",
            Func::Tan => "m::tan",
            Func::Asin => "m::asin",
            Func::Acos => "m::acos",
            Func::Atan => "m::atan",
            Func::Sinh => "m::sinh",
            Func::Cosh => "m::cosh",
            Func::Tanh => "m::tanh",
            Func::Asinh => "fz_asinh",
            Func::Acosh => "fz_acosh",
            Func::Atanh => "fz_atanh",
            Func::Log1p => "m::log1p",
            Func::Floor => "m::floor",
            Func::Ceil => "m::ceil",
            Func::Round => "m::round",
            Func::Atan2 => return format!("m::atan2({a}, {b})"),
            Func::Min => return format!("m::fmin({a}, {b})"),
            Func::Max => return format!("m::fmax({a}, {b})"),
            Func::Pow => return format!("m::pow({a}, {b})"),
            Func::Fmod => return format!("m::fmod({a}, {b})"),
        };
        format!("{name}({a})")
    }
    fn rem(&self, a: &str, b: &str) -> String {
        format!("m::fmod({a}, {b})")
    }
    fn pow(&self, a: &str, b: &str) -> String {
        format!("m::pow({a}, {b})")
    }
    fn input(&self, i: Id<PlanVar>) -> String {
        format!("w.x[{i}]")
    }
    fn output(&self, o: Id<PlanOutput>) -> String {
        format!("s.values[{o}]")
    }
}

impl Lang for RSyntax {
    fn work(&self, field: &str, i: usize) -> String {
        format!("w.{field}[{i}]")
    }
    fn state(&self, field: &str, i: usize) -> String {
        format!("s.{field}[{i}]")
    }
    fn with_tol(&self, f: &str, args: &str) -> String {
        format!("{f}({args}, TOL)")
    }
    fn membership(&self, code: u32, p: std::ops::Range<u32>, height: f64, x: &str) -> String {
        format!(
            "mf({code}, &PARAMS[{}..{}], {}, {x}, TOL)",
            p.start,
            p.end,
            num(height)
        )
    }
    fn term_value(&self, t: Id<PlanTerm>, x: &str) -> String {
        format!("term_value(s, w, {t}, {x})")
    }
    fn if_live(&self, o: usize, bit: usize, then: &str) -> String {
        format!("if (w.live[{o}] >> {bit}) & 1 != 0 {{ {then} }} else {{ 0.0 }}")
    }
    fn fold_entries(
        &self,
        ind: &str,
        Entries { o, at, .. }: Entries,
        (term, norm): (Id<PlanTerm>, Option<u32>),
        out: Slot,
    ) -> String {
        let fold = match norm {
            Some(n) => self.with_tol("snorm", &format!("{n}, r, e.deg")),
            None => "r + e.deg".into(),
        };
        format!(
            "{ind}{{\n{ind}    let mut r = 0.0;\n{ind}    for e in &w.ent[{at}..{at} + w.nent[{o}]] {{\n{ind}        if e.term == {term} {{ r = {fold}; }}\n{ind}    }}\n{ind}    w.m[{out}] = r;\n{ind}}}\n"
        )
    }
    fn let_value(&self, ind: &str, name: &str, e: &str) -> String {
        format!("{ind}let {name} = {e};\n")
    }
    fn assign(&self, ind: &str, out: Slot, v: &str) -> String {
        format!("{ind}let v = {v};\n{ind}w.m[{out}] = v;\n")
    }
    fn if_positive(&self, ind: &str) -> String {
        format!("{ind}if positive(TOL, d) {{\n")
    }
    fn if_open(&self, ind: &str, v: &str) -> String {
        format!("{ind}if open({v}) {{\n")
    }
    fn one_bit(&self) -> &'static str {
        "1u64"
    }
    fn add_merged(
        &self,
        ind: &str,
        Entries { o, at, cap }: Entries,
        t: Id<PlanTerm>,
        imp: i64,
        dv: &str,
    ) -> String {
        format!(
            "{ind}add_merged(&mut w.ent[{at}..{}], &mut w.nent[{o}], {t}, {imp}, {dv});\n",
            at + cap
        )
    }
    fn push_entry(
        &self,
        ind: &str,
        Entries { o, at, .. }: Entries,
        t: Id<PlanTerm>,
        (imp, comp): (i64, bool),
        dv: &str,
    ) -> String {
        format!(
            "{ind}w.ent[{at} + w.nent[{o}]] = Ent {{ term: {t}, imp: {imp}, comp: {comp}, deg: {dv} }};\n{ind}w.nent[{o}] += 1;\n"
        )
    }
    fn candidate(&self, ind: &str, _b: usize, k: usize) -> String {
        format!("{ind}cand[{k}] = true;\n")
    }
    fn if_candidate(&self, ind: &str, _b: usize, k: usize) -> String {
        format!("{ind}if cand[{k}] {{\n")
    }

    fn block_comment(&self, b: usize, location: &str) -> String {
        format!("        // block {b}: {location}\n")
    }
    fn candidate_marks(&self, ind: &str, _b: usize, n: usize) -> String {
        format!("{ind}let mut cand = [false; {n}];\n")
    }
    fn candidate_list(&self, _b: usize, n: usize, first: usize, indexed: bool) -> String {
        let add = format!("cl[nc] = {first} + k; nc += 1;");
        let add = match indexed {
            true => format!("if cand[k] {{ {add} }}"),
            false => add,
        };
        format!("        let mut cl = [0usize; {n}];\n        let mut nc = 0;\n        for k in 0..{n} {{ {add} }}\n")
    }
    fn tol_test(&self, f: &str, args: &str) -> String {
        format!("{f}(TOL, {args})")
    }
    fn fire_first(&self, pick: &str, limit: u64, test: &str) -> String {
        format!("        let mut fired = 0u64;\n        for k in 0..nc {{\n            let r = {pick};\n            d = rule_degree(s, w, r);\n            if fired < {limit} && {test} {{\n                trigger(s, w, r, d);\n                fired += 1;\n            }}\n        }}\n")
    }
    fn fire_highest(&self, n: usize, limit: u64, highest: bool) -> String {
        format!("        let mut heap = [0usize; {n}];\n        let mut hl = 0;\n        for k in 0..nc {{\n            d = rule_degree(s, w, cl[k]);\n            if gt(TOL, d, 0.0) {{ heap_push(&mut heap, &mut hl, cl[k], &w.deg, {highest}); }}\n        }}\n        for _ in 0..{limit}u64 {{\n            if hl == 0 {{ break; }}\n            let r = heap_pop(&mut heap, &mut hl, &w.deg, {highest});\n            let dr = w.deg[r];\n            trigger(s, w, r, dr);\n        }}\n")
    }
    fn fire_proportional(&self) -> String {
        "        let mut sum = 0.0;\n        for k in 0..nc { sum += rule_degree(s, w, cl[k]); }\n        for k in 0..nc {\n            let r = cl[k];\n            d = w.deg[r] / sum;\n            w.deg[r] = d;\n            trigger(s, w, r, d);\n        }\n".into()
    }
    fn fire_passing(&self, test: &str) -> String {
        format!("        for k in 0..nc {{\n            d = rule_degree(s, w, cl[k]);\n            if {test} {{ trigger(s, w, cl[k], d); }}\n        }}\n")
    }

    fn output_open(&self, name: &str, location: &str) -> String {
        format!("        // output {name}: {location}\n        {{\n        let mut v = 0.0;\n        let mut has = false;\n        let mut done = false;\n")
    }
    fn closed_centroid(&self, o: usize, terms: Ids<PlanTerm>, closed: Closed) -> String {
        let (first, k) = (terms.first(), terms.len());
        let first = first.index();
        let call = match closed {
            Closed::Sampled { product } => format!(
                "closed_centroid(&OUTS[{o}], &w.td[{first}..{}], w.live[{o}], {product})",
                first + k
            ),
            Closed::Exact => format!(
                "pair_centroid(&OUTS[{o}], &w.td[{first}..{}], w.live[{o}])",
                first + k
            ),
        };
        format!("        if w.live[{o}] != 0 {{\n            if let Some(x) = {call} {{\n                v = x;\n                has = true;\n                done = true;\n            }}\n        }}\n")
    }
    fn materialize(
        &self,
        Entries { o, at, .. }: Entries,
        terms: Ids<PlanTerm>,
        imp: i64,
    ) -> String {
        let (first, k) = (terms.first(), terms.len());
        format!("            for k in 0..{k} {{\n                if (w.live[{o}] >> k) & 1 != 0 {{\n                    w.ent[{at} + w.nent[{o}]] = Ent {{ term: {first} + k, imp: {imp}, comp: false, deg: w.td[{first} + k] }};\n                    w.nent[{o}] += 1;\n                }}\n            }}\n")
    }
    fn weighted(
        &self,
        Entries { o, at, .. }: Entries,
        tsk: bool,
        (lo, hi): (f64, f64),
        value: &str,
    ) -> String {
        format!(
            "            if w.nent[{o}] != 0 {{\n                let (mut sum, mut wsum) = (0.0, 0.0);\n                for q in 0..w.nent[{o}] {{\n                    let e = w.ent[{at} + q];\n                    let tm = &TERMS[e.term];\n                    let wt = e.deg;\n                    let z = if {tsk} || tm.shape == 18 || tm.shape == 19 || tm.shape == 20 {{\n                        term_value(s, w, e.term, wt)\n                    }} else {{\n                        tsukamoto(tm.shape, params(tm), tm.h, wt, {}, {}, TOL)\n                    }};\n                    sum += wt * z;\n                    wsum += wt;\n                }}\n                v = {value};\n                has = true;\n            }}\n",
            num(lo),
            num(hi)
        )
    }
    fn choose(&self, cond: &str, then: &str, otherwise: &str) -> String {
        format!("if {cond} {{ {then} }} else {{ {otherwise} }}")
    }
    fn defuzzify(
        &self,
        Entries { o, at, .. }: Entries,
        agg: i64,
        (lo, hi): (f64, f64),
        how: SetCall,
    ) -> String {
        let call = match how {
            SetCall::Matlab { kind, points } => format!("set.matlab({kind}, {points})"),
            SetCall::Tabulated { kind, res } => format!("set.tabulated(&OUTS[{o}], {kind}, {res})"),
            SetCall::General { kind, res } => format!("set.defuzzify({kind}, {res})"),
        };
        format!(
            "            if w.nent[{o}] != 0 {{\n                let set = Set {{ e: &w.ent[{at}..{at} + w.nent[{o}]], agg: {agg}, t: TOL, lo: {}, hi: {} }};\n                v = {call};\n                has = true;\n            }}\n",
            num(lo),
            num(hi)
        )
    }
    fn no_entry(&self, o: usize, mid: &str) -> String {
        format!("            if w.nent[{o}] == 0 {{\n                v = {mid};\n                has = true;\n            }}\n")
    }
    fn unless_done(&self, body: &str) -> String {
        format!("        if !done {{\n{body}        }}\n")
    }
    fn result(&self, o: usize, lock_previous: bool, default: &str) -> String {
        if lock_previous {
            format!("if has {{ v }} else if !s.previous[{o}].is_nan() {{ s.previous[{o}] }} else {{ {default} }}")
        } else {
            format!("if has {{ v }} else {{ {default} }}")
        }
    }
    fn keep_previous(&self, o: usize, result: &str) -> String {
        format!("        if s.values[{o}].is_finite() {{ s.previous[{o}] = s.values[{o}]; }}\n        v = {result};\n")
    }
    fn output_close(&self, o: usize, range: Option<(f64, f64)>) -> String {
        match range {
            Some((lo, hi)) => format!(
                "        s.values[{o}] = bound(v, {}, {});\n        }}\n",
                num(lo),
                num(hi)
            ),
            None => format!("        s.values[{o}] = v;\n        }}\n"),
        }
    }
}

/// A number as a Rust literal that reads back as the same `f64`.
pub(super) fn num(v: f64) -> String {
    if v.is_nan() {
        "f64::NAN".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "f64::INFINITY"
        } else {
            "f64::NEG_INFINITY"
        }
        .into()
    } else if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
        format!("({v:?}_f64)")
    } else {
        format!("{v:?}_f64")
    }
}

/// `goal_reaching` as `GoalReaching`.
fn camel(prefix: &str) -> String {
    let mut s = String::new();
    let mut up = true;
    for c in prefix.chars() {
        if c == '_' {
            up = true;
        } else if up {
            s.extend(c.to_uppercase());
            up = false;
        } else {
            s.push(c);
        }
    }
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'E');
    }
    s
}

pub(super) fn emit(plan: &Plan, a: &Analysis<'_>, prefix: &str) -> Files {
    let ty = camel(prefix);
    let n_in = plan.inputs.iter().filter(|v| v.enabled).count();
    let n_out = plan.outputs.len();
    let mut r = String::new();
    let _ = writeln!(
        r,
        "//! {prefix}.rs: the fuzzy engine `{}`, emitted by fzc.\n#![allow(dead_code, unused_imports, unused_mut, unused_variables, unused_assignments, unused_parens, clippy::all)]\n",
        plan.name
    );
    let q = |s: &str| format!("{s:?}");
    let ins: Vec<String> = plan
        .inputs
        .iter()
        .filter(|v| v.enabled)
        .map(|v| q(&v.name))
        .collect();
    let outs: Vec<String> = plan.outputs.iter().map(|o| q(&o.var.name)).collect();
    let _ = writeln!(
        r,
        "/// Inputs and outputs, in the order of `fzc eval`.\npub const INPUTS: usize = {n_in};\npub const OUTPUTS: usize = {n_out};\n/// A supervisor's behaviours, whose strengths [`{ty}::strengths`] gives.\npub const BEHAVIOURS: usize = {};\npub const INPUT_NAMES: [&str; {n_in}] = [{}];\npub const OUTPUT_NAMES: [&str; {n_out}] = [{}];\n",
        plan.behaviours.len(),
        ins.join(", "),
        outs.join(", ")
    );
    let _ = writeln!(r, "const TOL: f64 = {};", num(a.tol.eps));
    let _ = writeln!(r, "const MATLAB: bool = {};", a.tol.matlab);
    let _ = writeln!(r, "const MAX_ENTRIES: usize = {};", a.max_entries);
    let _ = writeln!(r, "const MAX_POINTS: usize = {};", a.max_points);
    let _ = writeln!(r, "const MAX_VERTS: usize = {};", a.max_verts);
    let _ = writeln!(r, "const MAX_CUTS: usize = {};", a.max_cuts);
    let _ = writeln!(r, "const MAX_SAMPLES: usize = {};\n", a.max_samples);
    super::tables::rust(&mut r, plan);
    r.push_str(RUNTIME);
    Engine { plan, a, ty: &ty }.code(&mut r);
    vec![(format!("{prefix}.rs"), r)]
}

struct Engine<'a> {
    plan: &'a Plan,
    a: &'a Analysis<'a>,
    ty: &'a str,
}

impl Engine<'_> {
    fn shared(&self) -> Code<'_> {
        Code {
            plan: self.plan,
            a: self.a,
            lang: &RSyntax,
        }
    }

    fn code(&self, r: &mut String) {
        let (plan, a, ty) = (self.plan, self.a, self.ty);
        let n_entries: usize = a.entry_cap.iter().sum();
        let (n_o, n_b) = (plan.outputs.len(), plan.behaviours.len());
        let _ = writeln!(
            r,
            "
/// What the engine keeps between evaluations: each output's value and last finite
/// value, and each behaviour's strength in the last evaluation.
struct State {{
    values: [f64; {n_o}],
    previous: [f64; {n_o}],
    strengths: [f64; {n_b}],
}}

/// One evaluation's scratch.
struct Work {{
    x: [f64; {}],
    m: [f64; {}],
    deg: [f64; {}],
    td: [f64; {}],
    live: [u64; {n_o}],
    ent: [Ent; {n_entries}],
    nent: [usize; {n_o}],
}}

/// The engine `{}`: its state and scratch.
pub struct {ty} {{
    s: State,
    w: Work,
}}

impl Default for {ty} {{
    fn default() -> Self {{
        Self::new()
    }}
}}

impl {ty} {{
    /// A new engine: every output NaN, as fzc's evaluator starts.
    pub fn new() -> Self {{
        {ty} {{
            s: State {{ values: [f64::NAN; {n_o}], previous: [f64::NAN; {n_o}], strengths: [0.0; {n_b}] }},
            w: Work {{
                x: [0.0; {}], m: [0.0; {}], deg: [0.0; {}], td: [f64::NAN; {}],
                live: [0; {n_o}], ent: [NO_ENT; {n_entries}], nent: [0; {n_o}],
            }},
        }}
    }}

    /// Each behaviour's strength in the last evaluation (a supervisor's contexts).
    pub fn strengths(&self) -> &[f64] {{
        &self.s.strengths
    }}

    /// Evaluates one row.
    pub fn eval(&mut self, input: &[f64; INPUTS], output: &mut [f64; OUTPUTS]) {{
        let (s, w) = (&mut self.s, &mut self.w);
        let mut d: f64 = 0.0;",
            plan.inputs.len(),
            plan.slots,
            plan.rules.len(),
            plan.terms.len(),
            plan.name,
            plan.inputs.len(),
            plan.slots,
            plan.rules.len(),
            plan.terms.len(),
        );
        let ind = "        ";
        let mut j = 0;
        for (i, v) in plan.inputs.iter().enumerate() {
            let x = if v.enabled {
                j += 1;
                format!("input[{}]", j - 1)
            } else {
                "f64::NAN".into()
            };
            if v.lock_range {
                let _ = writeln!(
                    r,
                    "{ind}w.x[{i}] = bound({x}, {}, {});",
                    num(v.lo),
                    num(v.hi)
                );
            } else {
                let _ = writeln!(r, "{ind}w.x[{i}] = {x};");
            }
        }
        for (o, out) in plan.outputs.iter().enumerate() {
            let _ = writeln!(r, "{ind}w.nent[{o}] = 0;\n{ind}w.live[{o}] = 0;");
            if a.outputs[o].dense {
                for t in out.var.terms {
                    let _ = writeln!(r, "{ind}w.td[{t}] = f64::NAN;");
                }
            }
        }
        for b in 0..plan.behaviours.len() {
            let _ = writeln!(r, "{ind}s.strengths[{b}] = 0.0;");
        }
        for op in &plan.prelude {
            r.push_str(&self.shared().op(op, ind));
        }
        for b in 0..plan.blocks.len() {
            r.push_str(&self.shared().block(b, 2, ind));
        }
        for o in 0..plan.outputs.len() {
            r.push_str(&self.shared().output(o));
        }
        for o in 0..plan.outputs.len() {
            let _ = writeln!(r, "{ind}output[{o}] = s.values[{o}];");
        }
        r.push_str("    }\n}\n\n");
        self.term_value(r);
        self.dynamic_rules(r);
    }

    fn term_value(&self, r: &mut String) {
        let plan = self.plan;
        r.push_str("/// The membership of term `t` at `x`, `linear` and `function` terms from the\n/// variables' values.\nfn term_value(s: &State, w: &Work, t: usize, x: f64) -> f64 {\n    match t {\n");
        let n = plan.inputs.len();
        for (t, term) in plan.terms.iter().enumerate() {
            let p = plan.term_params(Id::new(t));
            match term.shape {
                ShapeKind::Linear => {
                    let _ = writeln!(r, "        {t} => {{\n            let mut r = 0.0;");
                    for (i, coef) in p.iter().enumerate().take(n) {
                        let _ = writeln!(r, "            r += {} * w.x[{i}];", num(*coef));
                    }
                    if p.len() > n {
                        let _ = writeln!(r, "            r += {};", num(p[p.len() - 1]));
                    }
                    r.push_str("            r\n        }\n");
                }
                ShapeKind::Function => {
                    let e = match term.formula {
                        Some(f) => super::formula_expr(&plan.formulas[f as usize], &RSyntax),
                        None => "f64::NAN".into(),
                    };
                    let _ = writeln!(r, "        {t} => {e},");
                }
                _ => {}
            }
        }
        r.push_str("        _ => {\n            let tm = &TERMS[t];\n            mf(tm.shape, params(tm), tm.h, x, TOL)\n        }\n    }\n}\n\n");
    }

    fn dynamic_rules(&self, c: &mut String) {
        let plan = self.plan;
        let dynamic: Vec<usize> = plan
            .blocks
            .iter()
            .filter(|b| b.enabled && b.activation != Activation::General)
            .flat_map(|b| b.rules.iter().map(|r| r.index()))
            .collect();
        if dynamic.is_empty() {
            return;
        }
        c.push_str("fn rule_degree(s: &mut State, w: &mut Work, r: usize) -> f64 {\n    let mut d = 0.0;\n    match r {\n");
        for &r in &dynamic {
            let _ = writeln!(
                c,
                "        {r} => {{\n{}        }}",
                self.shared().degree(r, "            ")
            );
        }
        c.push_str("        _ => {}\n    }\n    d\n}\n\n");
        c.push_str("fn trigger(s: &mut State, w: &mut Work, r: usize, d: f64) {\n    match r {\n");
        for &r in &dynamic {
            let _ = writeln!(
                c,
                "        {r} => {{\n{}        }}",
                self.shared().trigger(r, "            ")
            );
        }
        c.push_str("        _ => {}\n    }\n}\n\n");
    }
}
