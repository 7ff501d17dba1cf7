//! The C99 writer: `P.h` (the API) and `P.c` (tables, the runtime, the engine's code).

use std::fmt::Write;

use super::code::{Code, Entries, Lang, SetCall};
use super::{Analysis, Closed, Files, Syntax};
use crate::model::{Activation, Func, ShapeKind};
use crate::plan::{Id, Ids, Plan, PlanOutput, PlanTerm, PlanVar, Slot};

/// The runtime: scalar functions, then fuzzy sets, defuzzifiers and helpers.
const RUNTIME: &str = concat!(include_str!("runtime.c"), include_str!("runtime_sets.c"));

/// The types the tables and the runtime share.
const TYPES: &str = "\
typedef struct { int shape, p, np; double h; int poly, npoly; } fz_term;
typedef struct { double value, sum, moment, rest_x; } fz_mrow;
typedef struct { int rows, levels, len; double scale, max; int below_max; } fz_mterm;
typedef struct { int first, last; uint64_t mask; int p0, p1; } fz_overlap;
typedef struct { uint64_t mask; int term; } fz_spair;
typedef struct { uint64_t mask; int poly, npoly; double unclipped[3]; } fz_tpair;
typedef struct {
    double lo, hi;
    int first, nterms;
    int t_start, t_n, t_supports, t_mterms, t_ov0, t_ov1;
    int p0, p1, tr0, tr1, u0;
} fz_out;
";

struct CSyntax;

impl Syntax for CSyntax {
    fn number(&self, v: f64) -> String {
        num(v)
    }
    fn call(&self, f: Func, a: &str, b: &str) -> String {
        let name = match f {
            Func::Abs => "fabs",
            Func::Sqrt => "sqrt",
            Func::Exp => "exp",
            Func::Log => "log",
            Func::Log10 => "log10",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Asinh => "fz_asinh",
            Func::Acosh => "fz_acosh",
            Func::Atanh => "fz_atanh",
            Func::Log1p => "log1p",
            Func::Floor => "floor",
            Func::Ceil => "ceil",
            Func::Round => "round",
            Func::Atan2 => return format!("atan2({a}, {b})"),
            Func::Min => return format!("fmin({a}, {b})"),
            Func::Max => return format!("fmax({a}, {b})"),
            Func::Pow => return format!("pow({a}, {b})"),
            Func::Fmod => return format!("fmod({a}, {b})"),
        };
        format!("{name}({a})")
    }
    fn rem(&self, a: &str, b: &str) -> String {
        format!("fmod({a}, {b})")
    }
    fn pow(&self, a: &str, b: &str) -> String {
        format!("pow({a}, {b})")
    }
    fn input(&self, i: Id<PlanVar>) -> String {
        format!("w->x[{i}]")
    }
    fn output(&self, o: Id<PlanOutput>) -> String {
        format!("s->values[{o}]")
    }
}

impl Lang for CSyntax {
    fn work(&self, field: &str, i: usize) -> String {
        format!("w->{field}[{i}]")
    }
    fn state(&self, field: &str, i: usize) -> String {
        format!("s->{field}[{i}]")
    }
    fn with_tol(&self, f: &str, args: &str) -> String {
        format!("fz_{f}({args}, FZ_TOL)")
    }
    fn membership(&self, code: u32, p: std::ops::Range<u32>, height: f64, x: &str) -> String {
        format!(
            "fz_mf({code}, &FZ_PARAMS[{}], {}, {}, {x}, FZ_TOL)",
            p.start,
            p.len(),
            num(height)
        )
    }
    fn term_value(&self, t: Id<PlanTerm>, x: &str) -> String {
        format!("fz_term_value(s, w, {t}, {x})")
    }
    fn if_live(&self, o: usize, bit: usize, then: &str) -> String {
        format!("((w->live[{o}] >> {bit}) & 1u) ? {then} : 0.0")
    }
    fn fold_entries(
        &self,
        ind: &str,
        Entries { o, at, .. }: Entries,
        (term, norm): (Id<PlanTerm>, Option<u32>),
        out: Slot,
    ) -> String {
        let fold = match norm {
            Some(n) => self.with_tol("snorm", &format!("{n}, r, w->ent[k].deg")),
            None => "r + w->ent[k].deg".into(),
        };
        format!(
            "{ind}{{\n{ind}    double r = 0.0;\n{ind}    int k;\n{ind}    for (k = {at}; k < {at} + w->nent[{o}]; k++)\n{ind}        if (w->ent[k].term == {term}) r = {fold};\n{ind}    w->m[{out}] = r;\n{ind}}}\n"
        )
    }
    fn let_value(&self, ind: &str, name: &str, e: &str) -> String {
        format!("{ind}double {name} = {e};\n")
    }
    fn assign(&self, ind: &str, out: Slot, v: &str) -> String {
        format!("{ind}w->m[{out}] = {v};\n")
    }
    fn if_positive(&self, ind: &str) -> String {
        format!("{ind}if (fz_positive(FZ_TOL, d)) {{\n")
    }
    fn if_open(&self, ind: &str, v: &str) -> String {
        format!("{ind}if (fz_open({v})) {{\n")
    }
    fn one_bit(&self) -> &'static str {
        "(uint64_t)1"
    }
    fn add_merged(
        &self,
        ind: &str,
        Entries { o, at, .. }: Entries,
        t: Id<PlanTerm>,
        imp: i64,
        dv: &str,
    ) -> String {
        format!("{ind}fz_add_merged(&w->ent[{at}], &w->nent[{o}], {t}, {imp}, {dv});\n")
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
            "{ind}{{\n{ind}    fz_ent *e = &w->ent[{at} + w->nent[{o}]++];\n{ind}    e->term = {t};\n{ind}    e->imp = {imp};\n{ind}    e->comp = {};\n{ind}    e->deg = {dv};\n{ind}}}\n",
            i32::from(comp)
        )
    }
    fn candidate(&self, ind: &str, b: usize, k: usize) -> String {
        format!("{ind}cand{b}[{k}] = 1;\n")
    }
    fn if_candidate(&self, ind: &str, b: usize, k: usize) -> String {
        format!("{ind}if (cand{b}[{k}]) {{\n")
    }

    fn block_comment(&self, b: usize, location: &str) -> String {
        format!("    /* block {b}: {location} */\n")
    }
    fn candidate_marks(&self, ind: &str, b: usize, n: usize) -> String {
        format!("{ind}unsigned char cand{b}[{n}] = {{0}};\n")
    }
    fn candidate_list(&self, b: usize, n: usize, first: usize, indexed: bool) -> String {
        let add = match indexed {
            true => format!("\n        if (cand{b}[k]) cl[nc++] = {first} + k;"),
            false => format!(" cl[nc++] = {first} + k;"),
        };
        format!("    int cl[{n}], nc = 0, k;\n    (void)k;\n    for (k = 0; k < {n}; k++){add}\n")
    }
    fn tol_test(&self, f: &str, args: &str) -> String {
        format!("fz_{f}(FZ_TOL, {args})")
    }
    fn fire_first(&self, pick: &str, limit: u64, test: &str) -> String {
        format!("    {{\n        unsigned long fired = 0;\n        for (k = 0; k < nc; k++) {{\n            int r = {pick};\n            d = fz_rule_degree(s, w, r);\n            if (fired < {limit}UL && {test}) {{\n                fz_trigger(s, w, r, d);\n                fired++;\n            }}\n        }}\n    }}\n")
    }
    fn fire_highest(&self, n: usize, limit: u64, highest: bool) -> String {
        let hi = i32::from(highest);
        format!("    {{\n        int heap[{n}], hl = 0;\n        unsigned long i;\n        for (k = 0; k < nc; k++) {{\n            d = fz_rule_degree(s, w, cl[k]);\n            if (fz_gt(FZ_TOL, d, 0.0)) fz_heap_push(heap, &hl, cl[k], w->deg, {hi});\n        }}\n        for (i = 0; i < {limit}UL; i++) {{\n            int r;\n            if (hl == 0) break;\n            r = fz_heap_pop(heap, &hl, w->deg, {hi});\n            fz_trigger(s, w, r, w->deg[r]);\n        }}\n    }}\n")
    }
    fn fire_proportional(&self) -> String {
        "    {\n        double sum = 0.0;\n        for (k = 0; k < nc; k++) sum += fz_rule_degree(s, w, cl[k]);\n        for (k = 0; k < nc; k++) {\n            int r = cl[k];\n            d = w->deg[r] / sum;\n            w->deg[r] = d;\n            fz_trigger(s, w, r, d);\n        }\n    }\n".into()
    }
    fn fire_passing(&self, test: &str) -> String {
        format!("    for (k = 0; k < nc; k++) {{\n        d = fz_rule_degree(s, w, cl[k]);\n        if ({test}) fz_trigger(s, w, cl[k], d);\n    }}\n")
    }

    fn output_open(&self, name: &str, location: &str) -> String {
        format!("    /* output {name}: {location} */\n    {{\n        double v = 0.0;\n        int has = 0, done = 0;\n        (void)done;\n")
    }
    fn closed_centroid(&self, o: usize, terms: Ids<PlanTerm>, closed: Closed) -> String {
        let first = terms.first();
        let call = match closed {
            Closed::Sampled { product } => format!(
                "fz_closed_centroid(&FZ_OUTS[{o}], &w->td[{first}], w->live[{o}], {}, &v)",
                i32::from(product)
            ),
            Closed::Exact => {
                format!("fz_pair_centroid(&FZ_OUTS[{o}], &w->td[{first}], w->live[{o}], &v)")
            }
        };
        format!("        if (w->live[{o}] != 0 && {call}) {{\n            has = 1;\n            done = 1;\n        }}\n")
    }
    fn materialize(
        &self,
        Entries { o, at, .. }: Entries,
        terms: Ids<PlanTerm>,
        imp: i64,
    ) -> String {
        let (first, n) = (terms.first(), terms.len());
        format!("            int k;\n            for (k = 0; k < {n}; k++) {{\n                if ((w->live[{o}] >> k) & 1u) {{\n                    fz_ent *e = &w->ent[{at} + w->nent[{o}]++];\n                    e->term = {first} + k;\n                    e->imp = {imp};\n                    e->comp = 0;\n                    e->deg = w->td[{first} + k];\n                }}\n            }}\n")
    }
    fn weighted(
        &self,
        Entries { o, at, .. }: Entries,
        tsk: bool,
        (lo, hi): (f64, f64),
        value: &str,
    ) -> String {
        format!(
            "            if (w->nent[{o}] != 0) {{\n                double sum = 0.0, wsum = 0.0;\n                int q;\n                for (q = 0; q < w->nent[{o}]; q++) {{\n                    const fz_ent *e = &w->ent[{at} + q];\n                    const fz_term *tm = &FZ_TERMS[e->term];\n                    double wt = e->deg, z;\n                    if ({} || tm->shape == 18 || tm->shape == 19 || tm->shape == 20)\n                        z = fz_term_value(s, w, e->term, wt);\n                    else\n                        z = fz_tsukamoto(tm->shape, &FZ_PARAMS[tm->p], tm->np, tm->h, wt, {}, {}, FZ_TOL);\n                    sum += wt * z;\n                    wsum += wt;\n                }}\n                v = {value};\n                has = 1;\n            }}\n",
            i32::from(tsk),
            num(lo),
            num(hi)
        )
    }
    fn choose(&self, cond: &str, then: &str, otherwise: &str) -> String {
        format!("{cond} ? {then} : {otherwise}")
    }
    fn defuzzify(
        &self,
        Entries { o, at, .. }: Entries,
        agg: i64,
        (lo, hi): (f64, f64),
        how: SetCall,
    ) -> String {
        let call = match how {
            SetCall::Matlab { kind, points } => format!("fz_matlab(&set, {kind}, {points})"),
            SetCall::Tabulated { kind, res } => {
                format!("fz_tabulated(&set, &FZ_OUTS[{o}], {kind}, {res})")
            }
            SetCall::General { kind, res } => format!("fz_defuzzify(&set, {kind}, {res})"),
        };
        format!(
            "            if (w->nent[{o}] != 0) {{\n                fz_set set;\n                set.e = &w->ent[{at}];\n                set.n = w->nent[{o}];\n                set.agg = {agg};\n                set.t = FZ_TOL;\n                set.lo = {};\n                set.hi = {};\n                v = {call};\n                has = 1;\n            }}\n",
            num(lo),
            num(hi)
        )
    }
    fn no_entry(&self, o: usize, mid: &str) -> String {
        format!("            if (w->nent[{o}] == 0) {{\n                v = {mid};\n                has = 1;\n            }}\n")
    }
    fn unless_done(&self, body: &str) -> String {
        format!("        if (!done) {{\n{body}        }}\n")
    }
    fn result(&self, o: usize, lock_previous: bool, default: &str) -> String {
        if lock_previous {
            format!("has ? v : (!fz_nan(s->previous[{o}]) ? s->previous[{o}] : {default})")
        } else {
            format!("has ? v : {default}")
        }
    }
    fn keep_previous(&self, o: usize, result: &str) -> String {
        format!("        if (isfinite(s->values[{o}])) s->previous[{o}] = s->values[{o}];\n        v = {result};\n")
    }
    fn output_close(&self, o: usize, range: Option<(f64, f64)>) -> String {
        match range {
            Some((lo, hi)) => format!(
                "        s->values[{o}] = fz_bound(v, {}, {});\n    }}\n",
                num(lo),
                num(hi)
            ),
            None => format!("        s->values[{o}] = v;\n    }}\n"),
        }
    }
}

/// A number as a C literal that reads back as the same `double`.
pub(super) fn num(v: f64) -> String {
    if v.is_nan() {
        "NAN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "INFINITY" } else { "(-INFINITY)" }.into()
    } else if v < 0.0 || (v == 0.0 && v.is_sign_negative()) {
        format!("({v:?})")
    } else {
        format!("{v:?}")
    }
}

pub(super) fn emit(plan: &Plan, a: &Analysis<'_>, prefix: &str) -> Files {
    let up = prefix.to_ascii_uppercase();
    let n_in = plan.inputs.iter().filter(|v| v.enabled).count();
    let n_out = plan.outputs.len();
    let mut h = String::new();
    let _ = writeln!(
        h,
        "/* {prefix}.h: the fuzzy engine `{}`, emitted by fzc. */\n#ifndef {up}_H\n#define {up}_H\n",
        plan.name
    );
    let _ = writeln!(h, "/* Inputs and outputs, in the order of `fzc eval`. */");
    let _ = writeln!(
        h,
        "#define {up}_INPUTS {n_in}\n#define {up}_OUTPUTS {n_out}\n/* A supervisor's behaviours, whose strengths the state holds. */\n#define {up}_BEHAVIOURS {}\n",
        plan.behaviours.len()
    );
    let _ = writeln!(
        h,
        "/* What the engine keeps between evaluations: each output's value and last finite\n   value, and each behaviour's strength in the last evaluation. */"
    );
    let _ = writeln!(
        h,
        "typedef struct {{\n    double values[{}];\n    double previous[{}];\n    double strengths[{}];\n}} {prefix}_state;\n",
        n_out.max(1),
        n_out.max(1),
        plan.behaviours.len().max(1)
    );
    let _ = writeln!(
        h,
        "/* Sets the state of a new engine. */\nvoid {prefix}_init({prefix}_state *s);"
    );
    let _ = writeln!(
        h,
        "/* Evaluates one row: in[{up}_INPUTS] to out[{up}_OUTPUTS]. */\nvoid {prefix}_eval({prefix}_state *s, const double *in, double *out);\n"
    );
    let _ = writeln!(
        h,
        "extern const char *const {prefix}_input_names[];\nextern const char *const {prefix}_output_names[];\n\n#endif"
    );

    let mut c = String::new();
    let _ = writeln!(
        c,
        "/* {prefix}.c: the fuzzy engine `{}`, emitted by fzc. */\n#include \"{prefix}.h\"\n#include <math.h>\n#include <stdint.h>\n",
        plan.name
    );
    let _ = writeln!(c, "#define FZ_TOL {}", num(a.tol.eps));
    let _ = writeln!(c, "#define FZ_MATLAB {}", i32::from(a.tol.matlab));
    let _ = writeln!(c, "#define FZ_MAX_ENTRIES {}", a.max_entries);
    let _ = writeln!(c, "#define FZ_MAX_POINTS {}", a.max_points);
    let _ = writeln!(c, "#define FZ_MAX_VERTS {}", a.max_verts);
    let _ = writeln!(c, "#define FZ_MAX_CUTS {}", a.max_cuts);
    let _ = writeln!(c, "#define FZ_MAX_SAMPLES {}\n", a.max_samples);
    c.push_str(TYPES);
    super::tables::c(&mut c, plan);
    c.push_str(RUNTIME);
    names(&mut c, plan, prefix);
    Engine { plan, a, prefix }.code(&mut c);
    vec![(format!("{prefix}.h"), h), (format!("{prefix}.c"), c)]
}

fn names(c: &mut String, plan: &Plan, prefix: &str) {
    let q = |s: &str| format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""));
    let ins: Vec<String> = plan
        .inputs
        .iter()
        .filter(|v| v.enabled)
        .map(|v| q(&v.name))
        .collect();
    let outs: Vec<String> = plan.outputs.iter().map(|o| q(&o.var.name)).collect();
    let list = |v: Vec<String>| {
        if v.is_empty() {
            "0".to_string()
        } else {
            v.join(", ")
        }
    };
    let _ = writeln!(
        c,
        "\nconst char *const {prefix}_input_names[] = {{{}}};",
        list(ins)
    );
    let _ = writeln!(
        c,
        "const char *const {prefix}_output_names[] = {{{}}};\n",
        list(outs)
    );
}

/// The engine's own code: the work area, its terms, rules and outputs.
struct Engine<'a> {
    plan: &'a Plan,
    a: &'a Analysis<'a>,
    prefix: &'a str,
}

impl Engine<'_> {
    fn shared(&self) -> Code<'_> {
        Code {
            plan: self.plan,
            a: self.a,
            lang: &CSyntax,
        }
    }

    fn code(&self, c: &mut String) {
        let (plan, a, prefix) = (self.plan, self.a, self.prefix);
        let n_entries: usize = a.entry_cap.iter().sum();
        let _ = writeln!(
            c,
            "/* One evaluation's scratch. */\ntypedef struct {{\n    double x[{}];\n    double m[{}];\n    double deg[{}];\n    double td[{}];\n    uint64_t live[{}];\n    fz_ent ent[{}];\n    int nent[{}];\n}} fz_work;\n",
            plan.inputs.len().max(1),
            (plan.slots as usize).max(1),
            plan.rules.len().max(1),
            plan.terms.len().max(1),
            plan.outputs.len().max(1),
            n_entries.max(1),
            plan.outputs.len().max(1)
        );
        self.term_value(c);
        self.dynamic_rules(c);
        let _ = writeln!(c, "void {prefix}_init({prefix}_state *s) {{\n    int k;");
        let _ = writeln!(
            c,
            "    for (k = 0; k < {}; k++) {{\n        s->values[k] = NAN;\n        s->previous[k] = NAN;\n    }}",
            plan.outputs.len().max(1)
        );
        let _ = writeln!(
            c,
            "    for (k = 0; k < {}; k++) s->strengths[k] = 0.0;\n}}\n",
            plan.behaviours.len().max(1)
        );
        let _ = writeln!(
            c,
            "void {prefix}_eval({prefix}_state *s, const double *in, double *out) {{\n    fz_work work;\n    fz_work *w = &work;\n    double d;\n    (void)d;"
        );
        let mut j = 0;
        for (i, v) in plan.inputs.iter().enumerate() {
            let x = if v.enabled {
                j += 1;
                format!("in[{}]", j - 1)
            } else {
                "NAN".into()
            };
            if v.lock_range {
                let _ = writeln!(
                    c,
                    "    w->x[{i}] = fz_bound({x}, {}, {});",
                    num(v.lo),
                    num(v.hi)
                );
            } else {
                let _ = writeln!(c, "    w->x[{i}] = {x};");
            }
        }
        if plan.inputs.iter().all(|v| !v.enabled) {
            c.push_str("    (void)in;\n");
        }
        for (o, out) in plan.outputs.iter().enumerate() {
            let _ = writeln!(c, "    w->nent[{o}] = 0;\n    w->live[{o}] = 0;");
            if a.outputs[o].dense {
                for t in out.var.terms {
                    let _ = writeln!(c, "    w->td[{t}] = NAN;");
                }
            }
        }
        for b in 0..plan.behaviours.len() {
            let _ = writeln!(c, "    s->strengths[{b}] = 0.0;");
        }
        for op in &plan.prelude {
            c.push_str(&self.shared().op(op, "    "));
        }
        for b in 0..plan.blocks.len() {
            c.push_str(&self.shared().block(b, 1, "    "));
        }
        for o in 0..plan.outputs.len() {
            c.push_str(&self.shared().output(o));
        }
        for o in 0..plan.outputs.len() {
            let _ = writeln!(c, "    out[{o}] = s->values[{o}];");
        }
        if plan.outputs.is_empty() {
            c.push_str("    (void)out;\n");
        }
        c.push_str("}\n");
    }

    /// `fz_term_value`: the membership of a term computed from the variables' values
    /// (`linear`, `function`), or of any other term.
    fn term_value(&self, c: &mut String) {
        let plan = self.plan;
        c.push_str("static inline double fz_term_value(const fz_state_t *s, const fz_work *w, int t, double x) {\n    (void)s;\n    (void)w;\n    switch (t) {\n");
        let n = plan.inputs.len();
        for (t, term) in plan.terms.iter().enumerate() {
            let p = plan.term_params(Id::new(t));
            match term.shape {
                ShapeKind::Linear => {
                    let _ = writeln!(c, "    case {t}: {{\n        double r = 0.0;");
                    for (i, coef) in p.iter().enumerate().take(n) {
                        let _ = writeln!(c, "        r += {} * w->x[{i}];", num(*coef));
                    }
                    if p.len() > n {
                        let _ = writeln!(c, "        r += {};", num(p[p.len() - 1]));
                    }
                    c.push_str("        return r;\n    }\n");
                }
                ShapeKind::Function => {
                    let e = match term.formula {
                        Some(f) => super::formula_expr(&plan.formulas[f as usize], &CSyntax),
                        None => "NAN".into(),
                    };
                    let _ = writeln!(c, "    case {t}: return {e};");
                }
                _ => {}
            }
        }
        c.push_str("    default: {\n        const fz_term *tm = &FZ_TERMS[t];\n        return fz_mf(tm->shape, &FZ_PARAMS[tm->p], tm->np, tm->h, x, FZ_TOL);\n    }\n    }\n}\n\n");
        let fixed = c.replace("fz_state_t", &format!("{}_state", self.prefix));
        *c = fixed;
    }

    /// Blocks whose activation picks rules at run time call their rules by number.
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
        let st = format!("{}_state", self.prefix);
        let _ = writeln!(
            c,
            "static inline double fz_rule_degree({st} *s, fz_work *w, int r) {{\n    double d = 0.0;\n    (void)s;\n    switch (r) {{"
        );
        for &r in &dynamic {
            let _ = writeln!(
                c,
                "    case {r}:\n{}        break;",
                self.shared().degree(r, "        ")
            );
        }
        c.push_str("    default: break;\n    }\n    return d;\n}\n\n");
        let _ = writeln!(
            c,
            "static inline void fz_trigger({st} *s, fz_work *w, int r, double d) {{\n    (void)s;\n    (void)w;\n    switch (r) {{"
        );
        for &r in &dynamic {
            let _ = writeln!(
                c,
                "    case {r}:\n{}        break;",
                self.shared().trigger(r, "        ")
            );
        }
        c.push_str("    default: break;\n    }\n}\n\n");
    }
}
