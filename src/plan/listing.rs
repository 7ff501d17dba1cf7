//! The stable numbered listing of a plan, each line with its source location: what the
//! plan snapshots hold.

use std::fmt::{self, Display, Write};

use super::*;

/// The column where `# file:line` comments start.
const COMMENT_COLUMN: usize = 64;

use crate::model::format_number as num;

fn with_comment(f: &mut fmt::Formatter<'_>, line: &str, location: &str) -> fmt::Result {
    let pad = COMMENT_COLUMN.saturating_sub(line.chars().count()).max(1);
    writeln!(f, "{line}{:pad$}# {location}", "")
}

impl Plan {
    fn term_text(&self, t: Id<PlanTerm>) -> String {
        let term = &self.terms[t];
        let p = self.term_params(t);
        let args = match term.shape {
            ShapeKind::Discrete => p
                .chunks(2)
                .map(|c| format!("({}, {})", num(c[0]), num(c[1])))
                .collect::<Vec<_>>()
                .join(", "),
            ShapeKind::Function => match term.formula {
                Some(f) => format!("f{f}"),
                None => String::new(),
            },
            _ => p.iter().map(|v| num(*v)).collect::<Vec<_>>().join(", "),
        };
        let mut s = format!("{}({args})", term.shape.name());
        if term.height != 1.0 {
            let _ = write!(s, " height {}", num(term.height));
        }
        s
    }

    fn var_line(&self, role: &str, i: usize, v: &PlanVar) -> String {
        let mut s = format!("{role} {i} {}: {} .. {}", v.name, num(v.lo), num(v.hi));
        if let Some(u) = v.unit {
            let _ = write!(s, " {}", u.symbol());
        }
        if !v.enabled {
            s.push_str(", disabled");
        }
        if v.lock_range {
            s.push_str(", lock range");
        }
        s
    }

    fn short_term(&self, t: Id<PlanTerm>) -> &str {
        &self.terms[t].name
    }

    fn op_text(&self, op: &Op) -> String {
        match *op {
            Op::Fuzzify { term, out, .. } => format!("s{out} = {}", self.short_term(term)),
            Op::OutputDegree { term, out, .. } => {
                format!("s{out} = degree {}", self.short_term(term))
            }
            Op::Const { value, out } => format!("s{out} = {}", num(value)),
            Op::Hedge { hedge, arg, out } => format!("s{out} = {} s{arg}", hedge.keyword()),
            Op::Complement { arg, out } => format!("s{out} = 1 - s{arg}"),
            Op::And { norm, a, b, out } => format!("s{out} = {}(s{a}, s{b})", norm.name()),
            Op::Or { norm, a, b, out } => format!("s{out} = {}(s{a}, s{b})", norm.name()),
        }
    }

    fn conclusion_text(&self, c: &PlanConclusion) -> String {
        let hedges: String = self.hedges[c.hedges.start as usize..c.hedges.end as usize]
            .iter()
            .map(|h| format!("{} ", h.keyword()))
            .collect();
        match c.target {
            Target::Output(_) => format!("{hedges}{}", self.short_term(c.term)),
            Target::Behaviour(b) => self.behaviours[b as usize].clone(),
        }
    }
}

pub(super) fn defuzzifier_text(d: Option<Defuzzifier>) -> String {
    let Some(d) = d else { return "none".into() };
    match (d.kind(), d.resolution().flatten()) {
        (Some(k), _) => format!("{}({})", d.name(), k.name()),
        (None, Some(r)) => format!("{}({r})", d.name()),
        (None, None) => format!("{} exact", d.name()),
    }
}

impl Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "plan {}: {}, profile {}, {} slots",
            self.name,
            self.kind.keyword(),
            self.profile.name(),
            self.slots
        )?;
        let terms = |f: &mut fmt::Formatter<'_>, v: &PlanVar| -> fmt::Result {
            for t in v.terms {
                let line = format!("  term {t} {} = {}", self.short_term(t), self.term_text(t));
                with_comment(f, &line, &self.locations[self.terms[t].location as usize])?;
            }
            Ok(())
        };
        for (i, v) in self.inputs.iter().enumerate() {
            with_comment(
                f,
                &self.var_line("input", i, v),
                &self.locations[v.location as usize],
            )?;
            terms(f, v)?;
        }
        for (i, o) in self.outputs.iter().enumerate() {
            let mut line =
                self.var_line(if o.memory { "memory output" } else { "output" }, i, &o.var);
            let agg = o.aggregation.map(|a| a.name()).unwrap_or("none");
            let _ = write!(
                line,
                ", {}, aggregate {agg}",
                defuzzifier_text(o.defuzzifier)
            );
            if !o.default.is_nan() {
                let _ = write!(line, ", default {}", num(o.default));
            }
            if o.lock_previous {
                line.push_str(", lock previous");
            }
            with_comment(f, &line, &self.locations[o.var.location as usize])?;
            terms(f, &o.var)?;
        }
        for (i, b) in self.behaviours.iter().enumerate() {
            writeln!(f, "behaviour {i} {b}")?;
        }
        for (i, code) in self.formulas.iter().enumerate() {
            writeln!(f, "formula f{i}: {}", formula_text(self, code))?;
        }
        writeln!(f, "prelude")?;
        for (i, op) in self.prelude.iter().enumerate() {
            writeln!(f, "  p{i:03} {}", self.op_text(op))?;
        }
        for (bi, b) in self.blocks.iter().enumerate() {
            let mut line = format!("block {bi}");
            if let Some(n) = &b.name {
                let _ = write!(line, " {n}");
            }
            let imp = b.implication.map(|t| t.name()).unwrap_or("none");
            let _ = write!(
                line,
                ": activation {}, implication {imp}",
                b.activation.fz_text()
            );
            if !b.enabled {
                line.push_str(", disabled");
            }
            with_comment(f, &line, &self.locations[b.location as usize])?;
            if let Some(index) = &b.index {
                writeln!(
                    f,
                    "  index: {} nodes over {} rules, {} rules outside",
                    index.nodes.len(),
                    index.rules.len(),
                    index.others.len()
                )?;
            }
            for ri in b.rules {
                let r = &self.rules[ri];
                for oi in r.ops.clone() {
                    writeln!(f, "  {oi:04} {}", self.op_text(&self.ops[oi as usize]))?;
                }
                let concl: Vec<String> = self
                    .conclusions_of(r)
                    .iter()
                    .map(|c| self.conclusion_text(c))
                    .collect();
                let line = format!(
                    "  rule {ri}: s{} w={} -> {}",
                    r.condition,
                    num(r.weight),
                    concl.join(", ")
                );
                with_comment(f, &line, &self.locations[r.location as usize])?;
            }
        }
        self.analysis_text(f)
    }
}

impl Plan {
    /// The analysis: how each output keeps its entries and finds its value, and which
    /// paths each block and its rules take.
    fn analysis_text(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = &self.analysis;
        writeln!(f, "analysis")?;
        if a.lock_inputs {
            writeln!(f, "  inputs: some lock their range")?;
        }
        if a.stateful {
            writeln!(f, "  state: an evaluation reads the last one's outputs")?;
        }
        for (i, (o, c)) in self.outputs.iter().zip(&a.outputs).enumerate() {
            let mut words = Vec::new();
            if c.merge {
                words.push("merges entries".to_string());
            }
            if c.dense {
                let imp = c.implication.map(|t| t.name()).unwrap_or("none");
                words.push(format!("dense under implication {imp}"));
            }
            match c.closed {
                Some(Closed::Sampled { product: false }) => {
                    words.push("closed centroid, tabulated".into())
                }
                Some(Closed::Sampled { product: true }) => {
                    words.push("closed centroid, tabulated under product".into())
                }
                Some(Closed::Exact) => words.push("closed centroid, exact by pairs".into()),
                None if a.listed.contains(&Id::new(i)) => words.push("listed".into()),
                None => {}
            }
            if words.is_empty() {
                words.push("general".into());
            }
            writeln!(f, "  output {i} {}: {}", o.var.name, words.join(", "))?;
        }
        for (bi, (b, c)) in self.blocks.iter().zip(&a.blocks).enumerate() {
            let rules = &a.rules[b.rules.range()];
            let path = match (c.kernel, c.minimal, c.straight) {
                (_, true, _) => "kernel, minimal",
                (true, false, _) => "kernel",
                (false, false, true) => "general, straight",
                _ => "general",
            };
            writeln!(
                f,
                "  block {bi}: {path}; of {} rules {} simple, {} lean",
                rules.len(),
                rules.iter().filter(|r| r.simple).count(),
                rules.iter().filter(|r| r.lean).count()
            )?;
        }
        Ok(())
    }
}

pub(super) fn formula_text(plan: &Plan, code: &[FormulaOp]) -> String {
    code.iter()
        .map(|op| match op {
            FormulaOp::Number(v) => num(*v),
            FormulaOp::X => "x".into(),
            FormulaOp::Input(i) => plan.inputs[*i].name.clone(),
            FormulaOp::Output(o) => plan.outputs[*o].var.name.clone(),
            FormulaOp::Neg => "neg".into(),
            FormulaOp::Binary(b) => b.symbol().into(),
            FormulaOp::Call1(func) | FormulaOp::Call2(func) => func.name().into(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}
