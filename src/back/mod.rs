//! Writers: a Model as FLL, MATLAB's FIS (`fis.rs`) or IEC's FCL (`fcl.rs`) for
//! `fzc export`, and as `.fz` (`fzc import`). Numbers are written at full precision (the
//! shortest text that reads back as the same `f64`), so a round trip keeps every number.
//! `fmt` lays out `.fz` text itself (`fzc fmt`), comments and all.

mod fcl;
mod fis;
pub mod fmt;

use std::fmt::Write;

pub use fcl::to_fcl;
pub use fis::to_fis;

use crate::model::*;

/// What an export could not keep, or had to choose.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Note(pub String);

/// Why a Model cannot be written in a format.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unsupported(pub String);

/// The note for a variable with a unit, which `format` (FIS, FCL) writes without one.
fn unit_note(format: &str, v: &Variable) -> Option<Note> {
    v.unit.map(|u| {
        Note(format!(
            "`{}` is in {1}; {format} has no units: its numbers are written as they are, in {1}, without the unit",
            v.name,
            u.symbol()
        ))
    })
}

/// The notes for what of output `o`'s defuzzifier `format` (FIS, FCL) cannot keep: a
/// resolution other than fuzzylite's 100 (or an exact one, under `profile`), and the
/// kind of a weighted average.
fn defuzzifier_notes(format: &str, o: &OutputVariable, profile: Profile, notes: &mut Vec<Note>) {
    let Some(d) = o.defuzzifier else {
        return;
    };
    let r = d.resolved(Profile::Fuzzylite6).resolution().flatten();
    if r.is_some_and(|r| r != 100) || (d.resolution() == Some(None) && profile == Profile::Exact) {
        notes.push(Note(format!(
            "`{}` has {}: {format} has no resolution, so it is read back with 100",
            o.var.name,
            match d.resolution().flatten() {
                Some(r) => format!("resolution {r}"),
                None => format!("an exact {}", d.name()),
            }
        )));
    }
    if let Some(k) = d.kind().filter(|k| *k != WeightedKind::Automatic) {
        notes.push(Note(format!(
            "`{}` has {}({}): {format} has no kind, so it is read back as automatic",
            o.var.name,
            d.name(),
            k.name()
        )));
    }
}

fn num(v: f64) -> String {
    format_number(v)
}

/// Numbers as [`num`] writes them, joined by `sep`.
fn nums(vs: &[f64], sep: &str) -> String {
    vs.iter().map(|v| num(*v)).collect::<Vec<_>>().join(sep)
}

fn hedge_words(hedges: &[Hedge]) -> String {
    hedges.iter().map(|h| format!("{} ", h.keyword())).collect()
}

/// The FLL text of `model`. An exact centroid or bisector is written with `resolution`
/// (fuzzylite has no exact mode); without one, 100 and a note saying so.
pub fn to_fll(model: &Model, resolution: Option<u32>) -> Result<(String, Vec<Note>), Unsupported> {
    if model.kind == FileKind::Supervisor {
        return Err(Unsupported(
            "a supervisor's contexts name behaviours, which FLL cannot express; export each behaviour".into(),
        ));
    }
    let mut notes = Vec::new();
    let mut s = String::new();
    let file = model.path.rsplit('/').next().unwrap_or(&model.path);
    let _ = writeln!(s, "# Exported from {file} by fzc.");
    let _ = writeln!(s, "Engine: {}", model.name);
    for v in &model.inputs {
        let _ = writeln!(s, "InputVariable: {}", v.name);
        fll_var(&mut s, v, model);
    }
    for o in &model.outputs {
        let _ = writeln!(s, "OutputVariable: {}", o.var.name);
        let _ = writeln!(s, "  enabled: {}", o.var.enabled);
        let _ = writeln!(s, "  range: {} {}", num(o.var.lo), num(o.var.hi));
        let _ = writeln!(s, "  lock-range: {}", o.var.lock_range);
        let agg = o.aggregation.map(|a| a.fll_name()).unwrap_or("none");
        let _ = writeln!(s, "  aggregation: {agg}");
        let d = match o.defuzzifier {
            None => "none".to_string(),
            Some(d) => {
                let class = Defuzzifier::NAMES
                    .iter()
                    .find(|n| n.0 == d.name())
                    .map(|n| n.1)
                    .unwrap_or("?");
                let d = d.resolved(model.profile);
                match (d.kind(), d.resolution().flatten()) {
                    (Some(kind), _) => format!("{class} {}", kind.fll_name()),
                    (None, Some(r)) => format!("{class} {r}"),
                    (None, None) => {
                        // Exact: FLL samples it.
                        let r = resolution.unwrap_or_else(|| {
                            notes.push(Note(format!(
                                "`{}` has an exact {}; FLL samples it: written with resolution 100 (give --resolution N for another)",
                                o.var.name,
                                d.name()
                            )));
                            100
                        });
                        format!("{class} {r}")
                    }
                }
            }
        };
        let _ = writeln!(s, "  defuzzifier: {d}");
        let _ = writeln!(s, "  default: {}", num(o.default));
        let _ = writeln!(s, "  lock-previous: {}", o.lock_previous);
        for t in &o.var.terms {
            fll_term(&mut s, t, model);
        }
    }
    if model.profile == Profile::Exact {
        let carries = model.blocks.iter().flat_map(|b| &b.rules).any(|r| {
            let n = r.conclusions.len();
            r.conclusions
                .iter()
                .take(n.saturating_sub(1))
                .any(|c| match c {
                    Conclusion::Term { hedges, .. } => !hedges.is_empty(),
                    Conclusion::Behaviour(_) => false,
                })
        });
        if carries {
            notes.push(Note(
                "a rule hedges a conclusion before another: fuzzylite carries that hedge over to the next conclusions, which the exact profile does not, so their numbers differ".into(),
            ));
        }
    }
    for b in &model.blocks {
        let _ = writeln!(s, "RuleBlock: {}", b.name.as_deref().unwrap_or(""));
        let _ = writeln!(s, "  enabled: {}", b.enabled);
        let _ = writeln!(
            s,
            "  conjunction: {}",
            b.conjunction.map(|t| t.fll_name()).unwrap_or("none")
        );
        let _ = writeln!(
            s,
            "  disjunction: {}",
            b.disjunction.map(|t| t.fll_name()).unwrap_or("none")
        );
        let _ = writeln!(
            s,
            "  implication: {}",
            b.implication.map(|t| t.fll_name()).unwrap_or("none")
        );
        let _ = writeln!(s, "  activation: {}", b.activation.fll_text());
        for r in &b.rules {
            let _ = writeln!(s, "  rule: {}", rule_text(model, r, true)?);
        }
    }
    Ok((s, notes))
}

fn fll_var(s: &mut String, v: &Variable, model: &Model) {
    let _ = writeln!(s, "  enabled: {}", v.enabled);
    let _ = writeln!(s, "  range: {} {}", num(v.lo), num(v.hi));
    let _ = writeln!(s, "  lock-range: {}", v.lock_range);
    for t in &v.terms {
        fll_term(s, t, model);
    }
}

fn fll_term(s: &mut String, t: &Term, model: &Model) {
    let _ = writeln!(s, "  term: {} {}", t.name, fll_term_text(t, model));
}

/// A term's definition as fuzzylite writes it, in FLL and in FCL: its class, its
/// parameters in fuzzylite's order (a formula in fuzzylite's syntax), and its height
/// where it is not 1.
fn fll_term_text(t: &Term, model: &Model) -> String {
    let params = match t.shape {
        ShapeKind::Function => formula_text(
            model,
            t.formula.as_ref().unwrap_or(&Formula::Number(f64::NAN)),
            true,
        ),
        _ => nums(&t.params, " "),
    };
    let height = if t.height != 1.0 {
        format!(" {}", num(t.height))
    } else {
        String::new()
    };
    format!("{} {params}{height}", t.shape.fll_name())
}

/// A formula in fuzzylite's syntax (`~` negates) or ours.
fn formula_text(model: &Model, f: &Formula, fll: bool) -> String {
    let neg = if fll { "~" } else { "-" };
    match f {
        Formula::Number(v) if *v < 0.0 => format!("({neg}{})", num(-v)),
        Formula::Number(v) => num(*v),
        Formula::X => "x".into(),
        Formula::Var(r) => model.var(*r).name.clone(),
        Formula::Neg(a) => format!("({neg}{})", formula_text(model, a, fll)),
        Formula::Binary(op, a, b) => format!(
            "({} {} {})",
            formula_text(model, a, fll),
            op.symbol(),
            formula_text(model, b, fll)
        ),
        Formula::Call(func, args) => {
            let a: Vec<String> = args.iter().map(|x| formula_text(model, x, fll)).collect();
            format!("{}({})", func.name(), a.join(", "))
        }
    }
}

/// A rule's text: `if CONDITION then CONCLUSIONS [with W]`.
fn rule_text(model: &Model, r: &Rule, fll: bool) -> Result<String, Unsupported> {
    let mut s = format!("if {} then ", condition_text(model, &r.condition, fll)?);
    let c: Vec<String> = r
        .conclusions
        .iter()
        .map(|c| match c {
            Conclusion::Term {
                output,
                hedges,
                term,
            } => {
                let o = model.output(*output);
                format!(
                    "{} is {}{}",
                    o.var.name,
                    hedge_words(hedges),
                    o.var.term(*term).name
                )
            }
            Conclusion::Behaviour(b) => model.behaviours[b.0 as usize].name.clone(),
        })
        .collect();
    s.push_str(&c.join(" and "));
    if r.weight != 1.0 {
        let _ = write!(s, " with {}", num(r.weight));
    }
    Ok(s)
}

fn condition_text(model: &Model, c: &Condition, fll: bool) -> Result<String, Unsupported> {
    Ok(match c {
        Condition::Prop { var, hedges, term } => {
            let v = model.var(*var);
            match term {
                Some(t) => format!("{} is {}{}", v.name, hedge_words(hedges), v.term(*t).name),
                None => format!("{} is {}", v.name, hedge_words(hedges).trim_end()),
            }
        }
        Condition::Not(inner) => match (fll, &**inner) {
            (false, _) => format!("not ({})", condition_text(model, inner, fll)?),
            (true, Condition::Prop { var, hedges, term }) => {
                let mut h = vec![Hedge::Not];
                h.extend_from_slice(hedges);
                condition_text(
                    model,
                    &Condition::Prop {
                        var: *var,
                        hedges: h,
                        term: *term,
                    },
                    fll,
                )?
            }
            (true, _) => return Err(Unsupported(
                "FLL has no `not` over a parenthesised condition; write `x is not T` or use .fz"
                    .into(),
            )),
        },
        Condition::And(a, b) => format!(
            "{} and {}",
            operand(model, a, fll, false, false)?,
            operand(model, b, fll, false, true)?
        ),
        Condition::Or(a, b) => format!(
            "{} or {}",
            operand(model, a, fll, true, false)?,
            operand(model, b, fll, true, true)?
        ),
        Condition::Always => match model.inputs.first() {
            Some(v) => format!("{} is any", v.name),
            None => {
                return Err(Unsupported(
                    "a rule that always fires needs an input to write it".into(),
                ))
            }
        },
    })
}

/// An operand of `and`/`or`, parenthesised where the precedence needs it (`and` binds
/// tighter than `or`; both are read from the left, so a right operand of the same
/// operator keeps its parentheses).
fn operand(
    model: &Model,
    c: &Condition,
    fll: bool,
    in_or: bool,
    right: bool,
) -> Result<String, Unsupported> {
    let text = condition_text(model, c, fll)?;
    let needs = match c {
        Condition::Or(..) => !in_or || right,
        Condition::And(..) => !in_or && right,
        _ => false,
    };
    Ok(if needs { format!("( {text} )") } else { text })
}

/// The `.fz` text of `model` (an imported engine): every option written out. A
/// supervisor's contexts name behaviour files, which this does not write.
pub fn to_fz(model: &Model) -> Result<String, Unsupported> {
    if model.kind == FileKind::Supervisor {
        return Err(Unsupported(
            "a supervisor's behaviours and contexts are not written; it is .fz already".into(),
        ));
    }
    let mut s = String::new();
    let _ = writeln!(s, "{} {}", model.kind.keyword(), model.name);
    if model.profile != Profile::Exact {
        let _ = writeln!(s, "profile {}", model.profile.name());
    }
    for v in &model.inputs {
        s.push('\n');
        fz_var(&mut s, "input", v, model);
        fz_var_options(&mut s, v);
        s.push_str("}\n");
    }
    for o in &model.outputs {
        s.push('\n');
        fz_var(
            &mut s,
            if o.memory { "memory output" } else { "output" },
            &o.var,
            model,
        );
        fz_var_options(&mut s, &o.var);
        let agg = o.aggregation.map(|a| a.name()).unwrap_or("none");
        let _ = writeln!(s, "    aggregate {agg}");
        let d = match o.defuzzifier {
            None => "none".to_string(),
            Some(d) => match (d.kind(), d.resolution().flatten()) {
                (Some(kind), _) => format!("{}({})", d.name(), kind.name()),
                (None, Some(r)) => format!("{}({r})", d.name()),
                (None, None) => d.name().to_string(),
            },
        };
        let _ = writeln!(s, "    defuzzify {d}");
        let _ = writeln!(s, "    default {}", num(o.default));
        if o.lock_previous {
            s.push_str("    lock previous\n");
        }
        s.push_str("}\n");
    }
    for b in &model.blocks {
        s.push('\n');
        match &b.name {
            Some(n) => {
                let _ = writeln!(s, "rules {n} {{");
            }
            None => s.push_str("rules {\n"),
        }
        if !b.enabled {
            s.push_str("    enabled false\n");
        }
        let _ = writeln!(
            s,
            "    conjunction {}",
            b.conjunction.map(|t| t.name()).unwrap_or("none")
        );
        let _ = writeln!(
            s,
            "    disjunction {}",
            b.disjunction.map(|t| t.name()).unwrap_or("none")
        );
        let _ = writeln!(
            s,
            "    implication {}",
            b.implication.map(|t| t.name()).unwrap_or("none")
        );
        let _ = writeln!(s, "    activation {}", b.activation.fz_text());
        for r in &b.rules {
            let _ = writeln!(s, "    {}", rule_text(model, r, false)?);
        }
        s.push_str("}\n");
    }
    Ok(s)
}

fn fz_var(s: &mut String, role: &str, v: &Variable, model: &Model) {
    let unit = v
        .unit
        .map(|u| format!(" {}", u.symbol()))
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "{role} {}: {} .. {}{unit} {{",
        v.name,
        num(v.lo),
        num(v.hi)
    );
    for t in &v.terms {
        let args = match t.shape {
            ShapeKind::Discrete => t
                .params
                .chunks(2)
                .map(|c| format!("({}, {})", num(c[0]), num(c[1])))
                .collect::<Vec<_>>()
                .join(", "),
            ShapeKind::Function => formula_text(
                model,
                t.formula.as_ref().unwrap_or(&Formula::Number(f64::NAN)),
                false,
            ),
            _ => nums(&t.params, ", "),
        };
        let height = if t.height != 1.0 {
            format!(" height {}", num(t.height))
        } else {
            String::new()
        };
        let _ = writeln!(s, "    {} = {}({args}){height}", t.name, t.shape.name());
    }
}

fn fz_var_options(s: &mut String, v: &Variable) {
    if !v.enabled {
        s.push_str("    enabled false\n");
    }
    if v.lock_range {
        s.push_str("    lock range\n");
    }
}
