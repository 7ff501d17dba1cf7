//! A Model as MATLAB's FIS text (version 2.0), as `front::fis` reads it back: every
//! number at full precision, MATLAB's parameter orders.
//!
//! FIS has one rule list (rule blocks that share their operators are written as one), one
//! set of operators for every output, rules that are a plain conjunction or disjunction
//! of one proposition per input, and a few hedges.
//! Rules that name an input twice are first rewritten, exactly, where FIS has a form
//! for them ([`fit_rules`]: a disjunction as one rule per proposition, a conjunction on
//! one input as a new trapezoid), each with a note.
//! What it cannot express is an error naming the rule (`file:line`) or the item; what
//! it expresses only approximately (a resolution, a unit, a weight that fuzzylite reads
//! to 3 decimals, a profile other than MATLAB's) is a note, and so is what fuzzylite reads and MATLAB does not (its
//! other membership functions, heights).

use std::fmt::Write;

use super::{num, nums, Note, Unsupported};
use crate::front::fis::{self as reader, DEFUZZIFIERS, HEDGE_CODES, SNORMS, TNORMS};
use crate::model::*;
use crate::source::{SourceMap, Span};

/// The membership functions MATLAB itself knows; fuzzylite reads more.
const MATLAB_SHAPES: &[&str] = &[
    "trimf", "trapmf", "gaussmf", "gauss2mf", "gbellmf", "sigmf", "dsigmf", "psigmf", "zmf", "smf",
    "pimf", "constant", "linear",
];

/// The FIS text of `model`; `sources` locate rules in the messages.
pub fn to_fis(model: &Model, sources: &SourceMap) -> Result<(String, Vec<Note>), Unsupported> {
    let at = |span: Span| {
        let f = sources.get(span.file);
        format!("{}:{}", f.path, sources.line(span))
    };
    if model.kind == FileKind::Supervisor {
        return Err(Unsupported(
            "a supervisor's contexts name behaviours, which FIS cannot express; export each behaviour".into(),
        ));
    }
    let mut notes = Vec::new();
    let fitted = fit_rules(model, &at, &mut notes);
    let model = &fitted;
    if model.profile != Profile::Matlab {
        notes.push(Note(format!(
            "the file has the {} profile; a .fis file is read as MATLAB reads it (profile matlab), so its numbers follow MATLAB's unless `--profile {}` is given",
            model.profile.name(),
            model.profile.name()
        )));
    }
    // FIS has one rule list under one set of operators: blocks that are all enabled,
    // activate every rule and share their operators are that list, in order.
    for b in &model.blocks {
        if !b.enabled {
            return Err(Unsupported(format!(
                "{}: the rule block is disabled, which FIS cannot express",
                at(b.span)
            )));
        }
        if b.activation != Activation::General {
            return Err(Unsupported(format!(
                "{}: activation {} ; FIS activates every rule (general)",
                at(b.span),
                b.activation.fz_text()
            )));
        }
    }
    let shared = |what: &str, of: &dyn Fn(&RuleBlock) -> Option<&'static str>| {
        let mut found: Option<(&'static str, &RuleBlock)> = None;
        for b in &model.blocks {
            match (of(b), found) {
                (Some(n), Some((m, first))) if n != m => {
                    return Err(Unsupported(format!(
                        "{}: this rule block's {what} is {n} and that of the block at {} is {m}; FIS has one {what} for every rule",
                        at(b.span),
                        at(first.span)
                    )))
                }
                (Some(n), None) => found = Some((n, b)),
                _ => {}
            }
        }
        Ok(found.map(|f| f.0))
    };
    let conjunction = shared("conjunction", &|b| b.conjunction.map(|t| t.name()))?;
    let disjunction = shared("disjunction", &|b| b.disjunction.map(|t| t.name()))?;
    let implication = shared("implication", &|b| b.implication.map(|t| t.name()))?;
    let rules: Vec<&Rule> = model.blocks.iter().flat_map(|b| &b.rules).collect();
    // One aggregation and one defuzzifier for every output.
    let first = model.outputs.first();
    for o in model.outputs.iter().skip(1) {
        let f = first.expect("a first output");
        if o.aggregation != f.aggregation {
            return Err(Unsupported(format!(
                "{}: `{}` aggregates otherwise than `{}`; FIS has one aggregation for every output",
                at(o.var.span),
                o.var.name,
                f.var.name
            )));
        }
        if o.defuzzifier.map(|d| d.name()) != f.defuzzifier.map(|d| d.name()) {
            return Err(Unsupported(format!(
                "{}: `{}` defuzzifies otherwise than `{}`; FIS has one defuzzifier for every output",
                at(o.var.span),
                o.var.name,
                f.var.name
            )));
        }
    }
    let fis_name = |names: &[(&'static str, &str)], fz: Option<&str>| -> &'static str {
        fz.and_then(|n| names.iter().find(|e| e.1 == n).map(|e| e.0))
            .unwrap_or("")
    };
    let defuzz = first.and_then(|o| o.defuzzifier);
    let weighted = defuzz.is_some_and(|d| !d.is_integral());
    for o in &model.outputs {
        super::defuzzifier_notes("FIS", o, model.profile, &mut notes);
    }
    let mut s = String::new();
    let file = model.path.rsplit('/').next().unwrap_or(&model.path);
    let _ = writeln!(s, "% Exported from {file} by fzc.\n");
    let _ = writeln!(s, "[System]");
    let _ = writeln!(s, "Name='{}'", model.name);
    let _ = writeln!(s, "Type='{}'", if weighted { "sugeno" } else { "mamdani" });
    let _ = writeln!(s, "Version=2.0");
    let _ = writeln!(s, "NumInputs={}", model.inputs.len());
    let _ = writeln!(s, "NumOutputs={}", model.outputs.len());
    let _ = writeln!(s, "NumRules={}", rules.len());
    let _ = writeln!(s, "AndMethod='{}'", fis_name(TNORMS, conjunction));
    let _ = writeln!(s, "OrMethod='{}'", fis_name(SNORMS, disjunction));
    let _ = writeln!(s, "ImpMethod='{}'", fis_name(TNORMS, implication));
    let _ = writeln!(
        s,
        "AggMethod='{}'",
        fis_name(SNORMS, first.and_then(|o| o.aggregation).map(|a| a.name()))
    );
    let _ = writeln!(
        s,
        "DefuzzMethod='{}'",
        fis_name(DEFUZZIFIERS, defuzz.map(|d| d.name()))
    );
    for (i, v) in model.inputs.iter().enumerate() {
        if v.lock_range {
            return Err(Unsupported(format!(
                "{}: `{}` locks its range, which a FIS input cannot (fuzzylite reads `LockRange` of outputs only)",
                at(v.span),
                v.name
            )));
        }
        let _ = writeln!(s, "\n[Input{}]", i + 1);
        variable(&mut s, v, None, model, &mut notes)?;
    }
    for (i, o) in model.outputs.iter().enumerate() {
        let _ = writeln!(s, "\n[Output{}]", i + 1);
        variable(&mut s, &o.var, Some(o), model, &mut notes)?;
        if !o.default.is_nan() {
            let _ = writeln!(s, "Default={}", num(o.default));
        }
        if o.lock_previous {
            let _ = writeln!(s, "LockPrevious=1");
        }
    }
    let _ = writeln!(s, "\n[Rules]");
    for r in rules {
        let line = rule(model, r).map_err(|why| {
            Unsupported(format!(
                "{}: this rule cannot be written in FIS: {why}",
                at(r.span)
            ))
        })?;
        let rounded: f64 = format!("{:.3}", r.weight).parse().unwrap_or(r.weight);
        if rounded != r.weight {
            notes.push(Note(format!(
                "{}: fuzzylite reads the weight {} as {} (it reads weights to 3 decimals; MATLAB and fzc read them whole)",
                at(r.span),
                num(r.weight),
                num(rounded)
            )));
        }
        let _ = writeln!(s, "{line}");
    }
    Ok((s, notes))
}

fn variable(
    s: &mut String,
    v: &Variable,
    output: Option<&OutputVariable>,
    model: &Model,
    notes: &mut Vec<Note>,
) -> Result<(), Unsupported> {
    let _ = writeln!(s, "Name='{}'", v.name);
    let _ = writeln!(s, "Range=[{} {}]", num(v.lo), num(v.hi));
    if !v.enabled {
        let _ = writeln!(s, "Enabled=0");
    }
    if v.lock_range {
        let _ = writeln!(s, "LockRange=1");
    }
    notes.extend(super::unit_note("FIS", v));
    let _ = writeln!(s, "NumMFs={}", v.terms.len());
    for (k, t) in v.terms.iter().enumerate() {
        let (mut class, order) = reader::shape_entry(t.shape).ok_or_else(|| {
            Unsupported(format!(
                "the term `{}` of `{}` has no FIS type",
                t.name, v.name
            ))
        })?;
        let mut strict = true;
        let params = match t.shape {
            ShapeKind::Function => super::formula_text(
                model,
                t.formula.as_ref().unwrap_or(&Formula::Number(f64::NAN)),
                false,
            ),
            _ => {
                // fuzzylite's order to MATLAB's.
                let mut p: Vec<f64> = t.params.clone();
                if !order.is_empty() && p.len() >= order.len() {
                    for (k, from) in order.iter().enumerate() {
                        p[*from] = t.params[k];
                    }
                }
                // An integral defuzzifier reads an output's terms on its universe
                // only: nothing changes. A weighted one inverts them (Tsukamoto), and
                // an input may be given a value beyond its universe.
                let integral = output.map(|o| o.defuzzifier.is_some_and(|d| d.is_integral()));
                let rewritten = match integral {
                    Some(false) => None,
                    _ => strictly_ordered(class, &mut p, v),
                };
                if let Some((c, beyond)) = rewritten {
                    let written = nums(&p, " ");
                    // (A FIS input cannot lock its range: that is refused above.)
                    if integral.is_none() {
                        notes.push(Note(format!(
                            "the term `{}` of `{}` is written as {c} [{written}], strictly ordered as Octave's fuzzy-logic-toolkit wants: the same on the universe {} .. {}; {beyond}",
                            t.name,
                            v.name,
                            num(v.lo),
                            num(v.hi)
                        )));
                    }
                    class = c;
                }
                strict = p.windows(2).all(|w| w[0] < w[1]);
                if t.height != 1.0 {
                    p.push(t.height);
                }
                nums(&p, " ")
            }
        };
        if t.shape == ShapeKind::Function && t.height != 1.0 {
            return Err(Unsupported(format!(
                "the function term `{}` of `{}` has a height, which FIS cannot give a formula",
                t.name, v.name
            )));
        }
        if !MATLAB_SHAPES.contains(&class) {
            notes.push(Note(format!(
                "the term `{}` of `{}` is written as `{class}`, which fuzzylite reads and MATLAB does not",
                t.name, v.name
            )));
        } else if t.height != 1.0 {
            notes.push(Note(format!(
                "the term `{}` of `{}` has a height, written as a last parameter, which fuzzylite reads and MATLAB does not",
                t.name, v.name
            )));
        }
        // Octave's toolkit wants these breakpoints strictly ordered; MATLAB does not.
        if ["trimf", "trapmf", "pimf"].contains(&class) && !strict {
            notes.push(Note(format!(
                "the term `{}` of `{}` has breakpoints that are not strictly ordered ([{params}]): MATLAB reads it, Octave's fuzzy-logic-toolkit refuses it",
                t.name, v.name
            )));
        }
        let _ = writeln!(s, "MF{}='{}':'{class}',[{params}]", k + 1, t.name);
    }
    Ok(())
}

/// A triangle or trapezoid whose equal breakpoints stand at or beyond a bound of `v`'s
/// universe (a shoulder, `trapmf [0 0 1 2]` on 0 .. 5), or a ramp (which MATLAB lacks),
/// as strictly ordered `trimf` or `trapmf` parameters, rewritten in place: the outer
/// breakpoint moves one universe width beyond the bound, which changes nothing on the
/// universe. The class written, and what it is beyond the bound; `None` leaves `p` as
/// it was (already ordered, or a vertical edge inside the universe, which no ordered
/// form has).
fn strictly_ordered(
    class: &'static str,
    p: &mut Vec<f64>,
    v: &Variable,
) -> Option<(&'static str, String)> {
    let (lo, hi, w) = (v.lo, v.hi, v.hi - v.lo);
    if !(w > 0.0 && w.is_finite()) || p.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mut q = p.clone();
    let mut beyond = Vec::new();
    match (class, q.len()) {
        ("trimf", 3) | ("trapmf", 4) => {
            let n = q.len();
            if q[0] == q[1] && q[1] <= lo {
                q[0] = q[1] - w;
                beyond.push(format!(
                    "below {} it falls to 0 at {}, where the term is 0",
                    num(q[1]),
                    num(q[0])
                ));
            }
            if q[n - 2] == q[n - 1] && q[n - 2] >= hi {
                q[n - 1] = q[n - 2] + w;
                beyond.push(format!(
                    "above {} it falls to 0 at {}, where the term is 0",
                    num(q[n - 2]),
                    num(q[n - 1])
                ));
            }
        }
        // ramp(a, b): 0 up to a, 1 from b on (a < b), or the mirror image.
        ("rampmf", 2) if q[0] < q[1] => {
            let c = if hi > q[1] { hi } else { q[1] + w };
            q = vec![q[0], q[1], c, c + w];
            beyond.push(format!(
                "above {} it falls to 0 at {}, where the ramp stays 1",
                num(c),
                num(c + w)
            ));
        }
        ("rampmf", 2) if q[0] > q[1] => {
            let b = if lo < q[1] { lo } else { q[1] - w };
            q = vec![b - w, b, q[1], q[0]];
            beyond.push(format!(
                "below {} it falls to 0 at {}, where the ramp stays 1",
                num(b),
                num(b - w)
            ));
        }
        _ => {}
    }
    if beyond.is_empty() || !q.windows(2).all(|r| r[0] < r[1]) {
        return None;
    }
    *p = q;
    let class = if class == "rampmf" { "trapmf" } else { class };
    Some((class, beyond.join("; ")))
}

/// The FIS line of a rule: one index per input, then per output, the weight and the
/// connective; `Err` says why it cannot be one.
fn rule(model: &Model, r: &Rule) -> Result<String, String> {
    let mut props = Vec::new();
    let or = flatten(&r.condition, &mut props, None)?;
    let mut inputs = vec![0.0; model.inputs.len()];
    for (var, hedges, term, negated) in props {
        let VarRef::Input(i) = var else {
            return Err(format!(
                "its condition reads the output `{}`, and FIS conditions read inputs only",
                model.var(var).name
            ));
        };
        let slot = &mut inputs[i.0 as usize];
        if *slot != 0.0 {
            return Err(format!(
                "it names `{}` twice, and FIS has one index per input",
                model.input(i).name
            ));
        }
        *slot = code(hedges, term, negated)?;
    }
    let mut outputs = vec![0.0; model.outputs.len()];
    for c in &r.conclusions {
        let Conclusion::Term {
            output,
            hedges,
            term,
        } = c
        else {
            return Err("it concludes a behaviour".into());
        };
        let (negated, rest) = match hedges.split_first() {
            Some((Hedge::Not, rest)) => (true, rest),
            _ => (false, hedges.as_slice()),
        };
        let slot = &mut outputs[output.0 as usize];
        if *slot != 0.0 {
            return Err(format!(
                "it concludes `{}` twice, and FIS has one index per output",
                model.output(*output).var.name
            ));
        }
        *slot = code(rest, Some(*term), negated)?;
    }
    let join = |v: &[f64]| v.iter().map(|c| num(*c)).collect::<Vec<_>>().join(" ");
    Ok(format!(
        "{}, {} ({}) : {}",
        join(&inputs),
        join(&outputs),
        num(r.weight),
        if or == Some(true) { 2 } else { 1 }
    ))
}

type Prop<'m> = (VarRef, &'m [Hedge], Option<TermId>, bool);

/// The propositions of a condition that is one proposition, or propositions joined
/// by one connective; `Some(true)` when it is `or`.
fn flatten<'m>(
    c: &'m Condition,
    out: &mut Vec<Prop<'m>>,
    mut or: Option<bool>,
) -> Result<Option<bool>, String> {
    match c {
        Condition::Prop { var, hedges, term } => {
            let (negated, rest) = match hedges.split_first() {
                Some((Hedge::Not, rest)) => (true, rest),
                _ => (false, hedges.as_slice()),
            };
            out.push((*var, rest, *term, negated));
        }
        Condition::Not(inner) => match &**inner {
            Condition::Prop { var, hedges, term } if hedges.first() != Some(&Hedge::Not) => {
                out.push((*var, hedges, *term, true))
            }
            _ => return Err("it negates more than one proposition".into()),
        },
        Condition::And(a, b) | Condition::Or(a, b) => {
            let this = matches!(c, Condition::Or(..));
            if or.is_some_and(|o| o != this) {
                return Err(
                    "it mixes `and` and `or`; FIS joins a rule's propositions with one of them"
                        .into(),
                );
            }
            or = Some(this);
            flatten(a, out, or)?;
            flatten(b, out, or)?;
        }
        Condition::Always => {
            return Err("it always fires, and a FIS rule must name an input".into())
        }
    }
    Ok(or)
}

/// A term index with its hedges as a fraction and `not` as a minus sign.
fn code(hedges: &[Hedge], term: Option<TermId>, negated: bool) -> Result<f64, String> {
    let fraction = if hedges.is_empty() {
        0.0
    } else {
        HEDGE_CODES
            .iter()
            .find(|(_, hs)| *hs == hedges)
            .map(|(f, _)| *f)
            .ok_or_else(|| {
                let words: Vec<&str> = hedges.iter().map(|h| h.keyword()).collect();
                format!(
                    "FIS has no code for the hedges `{}` (it has not, seldom, somewhat, very, extremely, very very and any)",
                    words.join(" ")
                )
            })?
    };
    let index = match term {
        Some(t) => f64::from(t.0 + 1),
        None => 0.0,
    };
    let c = index + fraction;
    Ok(if negated { -c } else { c })
}

/// `model` with the rules FIS cannot write as they stand rewritten, exactly, into rules
/// it can (each a note):
/// - a disjunction naming an input twice (`x is A or x is B`) becomes one rule per
///   proposition, which is the same under maximum disjunction and aggregation;
/// - a conjunction under the minimum of plain or negated propositions on one input
///   (`x is not A and x is not B`) becomes a proposition on a new term of that input,
///   where their minimum is a trapezoid (`trapmf`), to the last bits.
///
/// Any other rule is left as it is, for [`rule`] to refuse by name.
fn fit_rules(model: &Model, at: &dyn Fn(Span) -> String, notes: &mut Vec<Note>) -> Model {
    let mut fitted = model.clone();
    let maxima = model.outputs.iter().all(|o| {
        o.aggregation == Some(SNorm::Maximum) && o.defuzzifier.is_some_and(|d| d.is_integral())
    });
    for b in 0..fitted.blocks.len() {
        let block = fitted.blocks[b].clone();
        let mut rules = Vec::new();
        for r in &block.rules {
            let mut props = Vec::new();
            let Ok(or) = flatten(&r.condition, &mut props, None) else {
                rules.push(r.clone());
                continue;
            };
            let repeats = props.iter().enumerate().any(|(k, p)| {
                matches!(p.0, VarRef::Input(_)) && props[..k].iter().any(|q| q.0 == p.0)
            });
            if !repeats {
                rules.push(r.clone());
                continue;
            }
            if or == Some(true) {
                if !(maxima && block.disjunction == Some(SNorm::Maximum)) {
                    rules.push(r.clone());
                    continue;
                }
                notes.push(Note(format!(
                    "{}: written as {} FIS rules, one per proposition (the same under maximum disjunction and aggregation)",
                    at(r.span),
                    props.len()
                )));
                for p in &props {
                    let mut one = r.clone();
                    one.condition = prop_condition(p);
                    rules.push(one);
                }
                continue;
            }
            if block.conjunction != Some(TNorm::Minimum) {
                rules.push(r.clone());
                continue;
            }
            // Group the propositions by input, in order; a group of two or more becomes
            // one proposition on a derived term.
            let mut groups: Vec<(VarRef, Vec<Prop<'_>>)> = Vec::new();
            for p in props {
                match groups.iter_mut().find(|g| g.0 == p.0) {
                    Some(g) => g.1.push(p),
                    None => groups.push((p.0, vec![p])),
                }
            }
            let mut parts = Vec::new();
            let mut fits = true;
            for (var, group) in &groups {
                if group.len() == 1 {
                    parts.push(prop_condition(&group[0]));
                    continue;
                }
                let VarRef::Input(i) = *var else {
                    fits = false;
                    break;
                };
                match derived_trapezoid(&fitted.inputs[i.0 as usize], group) {
                    Some(mut term) => {
                        let v = &mut fitted.inputs[i.0 as usize];
                        // The same term made for an earlier rule serves; a term of that
                        // name that is another shape makes the name unique.
                        let same = |t: &Term| t.shape == term.shape && t.params == term.params;
                        let id = match v.terms.iter().position(|t| t.name == term.name && same(t)) {
                            Some(k) => k,
                            None => {
                                let base = term.name.clone();
                                let mut n = 1;
                                while v.terms.iter().any(|t| t.name == term.name) {
                                    n += 1;
                                    term.name = format!("{base}_{n}");
                                }
                                v.terms.push(term);
                                v.terms.len() - 1
                            }
                        };
                        notes.push(Note(format!(
                            "{}: its propositions on `{}` are written as one, on the new term `{}` = trapmf [{}]",
                            at(r.span),
                            v.name,
                            v.terms[id].name,
                            nums(&v.terms[id].params, " ")
                        )));
                        parts.push(Condition::Prop {
                            var: *var,
                            hedges: Vec::new(),
                            term: Some(TermId(id as u32)),
                        });
                    }
                    None => {
                        fits = false;
                        break;
                    }
                }
            }
            if !fits {
                rules.push(r.clone());
                continue;
            }
            let mut one = r.clone();
            one.condition = parts
                .into_iter()
                .reduce(|a, b| Condition::And(Box::new(a), Box::new(b)))
                .expect("a proposition");
            rules.push(one);
        }
        fitted.blocks[b].rules = rules;
    }
    fitted
}

/// The condition of one proposition as [`flatten`] found it.
fn prop_condition(p: &Prop<'_>) -> Condition {
    let (var, hedges, term, negated) = *p;
    let mut hs = Vec::new();
    if negated {
        hs.push(Hedge::Not);
    }
    hs.extend_from_slice(hedges);
    Condition::Prop {
        var,
        hedges: hs,
        term,
    }
}

/// The minimum of plain or negated propositions on `v` (no other hedge; triangles,
/// trapezoids, ramps and rectangles of height 1) as a new term of `v`, where it is a
/// trapezoid: its breakpoints checked at every kink of the minimum and between them.
fn derived_trapezoid(v: &Variable, group: &[Prop<'_>]) -> Option<Term> {
    let tol = crate::fuzzy::Tol::new(0.0);
    let mut parts = Vec::new();
    for &(_, hedges, term, negated) in group {
        let t = &v.terms[term?.0 as usize];
        let linear = matches!(
            t.shape,
            ShapeKind::Triangle | ShapeKind::Trapezoid | ShapeKind::Ramp | ShapeKind::Rectangle
        );
        if !hedges.is_empty() || !linear || t.height != 1.0 {
            return None;
        }
        parts.push((t, negated));
    }
    // One proposition's degree, and their minimum.
    let g = |t: &Term, negated: bool, x: f64| {
        let m = crate::fuzzy::membership(t.shape, &t.params, t.height, x, tol);
        if negated {
            1.0 - m
        } else {
            m
        }
    };
    let f = |x: f64| {
        parts
            .iter()
            .map(|(t, negated)| g(t, *negated, x))
            .fold(f64::INFINITY, f64::min)
    };
    // The kinks: the universe's ends, every parameter within it, and where two parts
    // cross between those.
    let mut xs: Vec<f64> = parts
        .iter()
        .flat_map(|(t, _)| t.params.iter().copied())
        .chain([v.lo, v.hi])
        .filter(|x| (v.lo..=v.hi).contains(x))
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut kinks = xs.clone();
    for w in xs.windows(2) {
        for (i, (a, na)) in parts.iter().enumerate() {
            for (b, nb) in &parts[i + 1..] {
                let (d0, d1) = (
                    g(a, *na, w[0]) - g(b, *nb, w[0]),
                    g(a, *na, w[1]) - g(b, *nb, w[1]),
                );
                if d0 * d1 < 0.0 {
                    kinks.push(w[0] + (w[1] - w[0]) * d0 / (d0 - d1));
                }
            }
        }
    }
    kinks.sort_by(f64::total_cmp);
    let ys: Vec<f64> = kinks.iter().map(|&x| f(x)).collect();
    // The plateau at 1, and the lines on either side of it.
    let top = ys.iter().position(|&y| y == 1.0)?;
    let end = ys.iter().rposition(|&y| y == 1.0)?;
    let (b, c) = (kinks[top], kinks[end]);
    let rise = (0..top).rev().find(|&k| ys[k] < 1.0);
    let fall = (end + 1..kinks.len()).find(|&k| ys[k] < 1.0);
    // A side's zero, from the point next to the plateau; past the universe where the
    // plateau reaches its end.
    let a = match rise {
        Some(k) => b - (b - kinks[k]) / (1.0 - ys[k]),
        None => v.lo - (v.hi - v.lo),
    };
    let d = match fall {
        Some(k) => c + (kinks[k] - c) / (1.0 - ys[k]),
        None => v.hi + (v.hi - v.lo),
    };
    if !(a < b && b <= c && c < d) {
        return None;
    }
    let name = group
        .iter()
        .map(|&(_, _, term, negated)| {
            let t = &v.terms[term.expect("a term").0 as usize].name;
            if negated {
                format!("not_{t}")
            } else {
                t.clone()
            }
        })
        .collect::<Vec<_>>()
        .join("_and_");
    let params = vec![a, b, c, d];
    let trap = |x: f64| crate::fuzzy::membership(ShapeKind::Trapezoid, &params, 1.0, x, tol);
    let mids = kinks.windows(2).map(|w| 0.5 * (w[0] + w[1]));
    let same = kinks
        .iter()
        .copied()
        .chain(mids)
        .all(|x| (trap(x) - f(x)).abs() <= 1e-12);
    same.then(|| Term {
        name,
        shape: ShapeKind::Trapezoid,
        params,
        formula: None,
        height: 1.0,
        span: group[0].2.map_or(v.span, |t| v.terms[t.0 as usize].span),
    })
}
