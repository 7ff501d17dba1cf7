//! What `fzc eval --explain` prints for a row: each rule's degree, each output's
//! activated terms with their source lines, and a supervisor's strengths.

use std::fmt::Write;

use super::Evaluator;
use crate::plan::Target;

/// What `--explain` prints for row `number` (`row`, the input vector just evaluated by
/// `eval`): each rule's degree and each output's activated terms, with their source
/// lines, and a supervisor's strengths.
pub fn trace(eval: &Evaluator<'_>, row: &[f64], number: usize) -> String {
    let plan = eval.plan();
    let mut s = String::new();
    let inputs: Vec<String> = plan
        .inputs
        .iter()
        .zip(row)
        .map(|(v, x)| format!("{}={}", v.name, crate::model::format_number(*x)))
        .collect();
    let _ = writeln!(s, "row {number}: {}", inputs.join(" "));
    let degrees = eval.degrees();
    for (bi, b) in plan.blocks.iter().enumerate() {
        let _ = writeln!(s, "block {bi}  # {}", plan.locations[b.location as usize]);
        for r in b.rules {
            let rule = &plan.rules[r];
            let concl: Vec<String> = plan
                .conclusions_of(rule)
                .iter()
                .map(|c| match c.target {
                    Target::Output(_) => plan.terms[c.term].name.clone(),
                    Target::Behaviour(b) => plan.behaviours[b as usize].clone(),
                })
                .collect();
            let _ = writeln!(
                s,
                "  rule {r}: degree {:.6} -> {}  # {}",
                degrees[r.index()],
                concl.join(", "),
                plan.locations[rule.location as usize]
            );
        }
    }
    for (o, out) in plan.outputs.iter().enumerate() {
        let _ = writeln!(
            s,
            "output {} = {}  # {}",
            out.var.name,
            crate::model::format_number(eval.values()[o]),
            plan.locations[out.var.location as usize]
        );
        // In term order: the order entries were made in depends on how the rules
        // were reached, which is not something the trace should show.
        let mut entries = eval.activated(o).to_vec();
        entries.sort_by_key(|a| a.term);
        for a in &entries {
            let t = &plan.terms[a.term];
            let not = if a.complement { "not " } else { "" };
            let _ = writeln!(
                s,
                "  {not}{} {:.6}  # {}",
                t.name, a.degree, plan.locations[t.location as usize]
            );
        }
    }
    for (b, name) in plan.behaviours.iter().enumerate() {
        let _ = writeln!(s, "behaviour {name} strength {:.6}", eval.strengths()[b]);
    }
    s
}
