//! `fzc emit`: a plan as C99 (`P.h`, `P.c`) or Rust (`P.rs`) that computes what the
//! evaluator (`eval`) computes, operation for operation.
//!
//! The plan's tables become constant arrays; the prelude, every rule's ops, the trie
//! walks of indexed blocks and every conclusion become straight-line code; a fixed
//! runtime (`runtime.c`, `runtime.rs`) holds the membership functions, norms and
//! defuzzifiers as `src/fuzzy` and `src/eval/defuzz.rs` compute them. Each output is
//! defuzzified by the path the evaluator takes for it (the closed forms of dense
//! outputs where they apply, else the general one), as the plan's analysis says.

mod c;
mod code;
mod rust;
mod tables;

use crate::fuzzy::Tol;
use crate::model::{Defuzzifier, Func, SNorm, ShapeKind, TNorm};
use crate::plan::{
    BlockClass, FormulaOp, Id, OutputClass, Plan, PlanOutput, PlanRule, PlanVar, Slot,
};

/// The languages `fzc emit` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lang {
    C,
    Rust,
}

/// A feature of a plan that emission does not cover, at the plan's `file:line`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unemitted {
    pub location: String,
    pub message: String,
}

/// The files of one emission: names (within the output folder) and contents.
pub type Files = Vec<(String, String)>;

/// The prefix of an engine's names: its name with every character that cannot be in
/// an identifier as `_` (and a leading `_` before a digit).
pub fn default_prefix(name: &str) -> String {
    let mut p: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if p.is_empty() || p.starts_with(|c: char| c.is_ascii_digit()) {
        p.insert(0, '_');
    }
    p
}

/// Whether `p` can prefix the emitted names.
pub fn valid_prefix(p: &str) -> bool {
    !p.is_empty()
        && p.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !p.starts_with(|c: char| c.is_ascii_digit())
}

/// Emits `plan` in `lang` with names prefixed by `prefix`.
pub fn emit(plan: &Plan, lang: Lang, prefix: &str) -> Result<Files, Unemitted> {
    let a = Analysis::of(plan)?;
    Ok(match lang {
        Lang::C => c::emit(plan, &a, prefix),
        Lang::Rust => rust::emit(plan, &a, prefix),
    })
}

pub(crate) use crate::plan::Closed;

/// What the evaluator does with a plan (the plan's own analysis), and the sizes of the
/// emitted scratch.
pub(crate) struct Analysis<'p> {
    pub outputs: &'p [OutputClass],
    pub blocks: &'p [BlockClass],
    /// Per output, where its entries begin in the entry array, and how many it holds.
    pub entry_at: Vec<usize>,
    pub entry_cap: Vec<usize>,
    pub max_entries: usize,
    pub max_points: usize,
    pub max_verts: usize,
    pub max_cuts: usize,
    pub max_samples: usize,
    /// The profile's comparisons and formulas.
    pub tol: Tol,
}

impl<'p> Analysis<'p> {
    /// Where output `o`'s entries lie.
    fn entries(&self, o: usize) -> code::Entries {
        code::Entries {
            o,
            at: self.entry_at[o],
            cap: self.entry_cap[o],
        }
    }

    fn of(plan: &'p Plan) -> Result<Analysis<'p>, Unemitted> {
        for o in &plan.outputs {
            if !o.defuzzifier.is_some_and(|d| d.is_integral()) {
                continue;
            }
            let formula =
                o.var.terms.iter().find(|&t| {
                    matches!(plan.terms[t].shape, ShapeKind::Linear | ShapeKind::Function)
                });
            if let Some(t) = formula {
                let term = &plan.terms[t];
                return Err(Unemitted {
                    location: plan.locations[term.location as usize].clone(),
                    message: format!(
                        "the term `{}` is a {} term of an output that an integral \
                         defuzzifier integrates; emitted code integrates only \
                         parametric shapes",
                        term.name,
                        term.shape.name()
                    ),
                });
            }
        }
        let n_out = plan.outputs.len();
        let outputs = &plan.analysis.outputs;
        // Entries: a dense output materializes at most one per term.
        let entry_cap: Vec<usize> = (0..n_out)
            .map(|o| {
                let terms = plan.outputs[o].var.terms.len();
                outputs[o]
                    .entries
                    .max(if outputs[o].dense { terms } else { 0 })
                    .max(1)
            })
            .collect();
        let mut entry_at = Vec::with_capacity(n_out);
        let mut at = 0;
        for cap in &entry_cap {
            entry_at.push(at);
            at += cap;
        }
        let max_entries = entry_cap.iter().copied().max().unwrap_or(1);
        let max_params = plan
            .outputs
            .iter()
            .flat_map(|o| o.var.terms)
            .map(|t| plan.terms[t].params.len())
            .max()
            .unwrap_or(0);
        let max_poly = plan
            .terms
            .iter()
            .filter_map(|t| t.polyline.as_ref().map(|r| r.len()))
            .max()
            .unwrap_or(0);
        let max_verts = max_entries * (2 * max_poly.max(max_params) + 2);
        let max_samples = plan
            .outputs
            .iter()
            .filter_map(|o| o.samples)
            .map(|t| t.n as usize)
            .max()
            .unwrap_or(0);
        if max_samples > 1 << 20 {
            let o = plan
                .outputs
                .iter()
                .find(|o| o.samples.is_some_and(|t| t.n as usize == max_samples))
                .expect("the output with the most samples");
            return Err(Unemitted {
                location: plan.locations[o.var.location as usize].clone(),
                message: format!(
                    "output `{}` is tabulated at {max_samples} samples; emitted code keeps \
                     its aggregate on the stack, which holds at most 1048576",
                    o.var.name
                ),
            });
        }
        Ok(Analysis {
            outputs,
            blocks: &plan.analysis.blocks,
            entry_at,
            entry_cap,
            max_entries,
            max_points: 2 + max_entries * (3 * max_params + 2) + max_verts,
            max_verts: max_verts.max(1),
            max_cuts: 2 + max_entries * max_entries.saturating_sub(1) / 2,
            max_samples: max_samples.max(1),
            tol: Tol::of(plan.profile),
        })
    }
}

/// The code of a t-norm in the runtimes.
pub(crate) fn tnorm_code(n: TNorm) -> u32 {
    match n {
        TNorm::Minimum => 0,
        TNorm::AlgebraicProduct => 1,
        TNorm::BoundedDifference => 2,
        TNorm::DrasticProduct => 3,
        TNorm::EinsteinProduct => 4,
        TNorm::HamacherProduct => 5,
        TNorm::NilpotentMinimum => 6,
    }
}

/// The code of an s-norm in the runtimes.
pub(crate) fn snorm_code(n: SNorm) -> u32 {
    match n {
        SNorm::Maximum => 0,
        SNorm::AlgebraicSum => 1,
        SNorm::BoundedSum => 2,
        SNorm::DrasticSum => 3,
        SNorm::EinsteinSum => 4,
        SNorm::HamacherSum => 5,
        SNorm::NilpotentMaximum => 6,
        SNorm::NormalizedSum => 7,
        SNorm::UnboundedSum => 8,
    }
}

/// The code of a hedge in the runtimes.
pub(crate) fn hedge_code(h: crate::model::Hedge) -> u32 {
    use crate::model::Hedge;
    match h {
        Hedge::Not => 0,
        Hedge::Very => 1,
        Hedge::Somewhat => 2,
        Hedge::Extremely => 3,
        Hedge::Seldom => 4,
        Hedge::Any => 5,
    }
}

/// The code of a shape in the runtimes.
pub(crate) fn shape_code(s: ShapeKind) -> u32 {
    match s {
        ShapeKind::Triangle => 0,
        ShapeKind::Trapezoid => 1,
        ShapeKind::Rectangle => 2,
        ShapeKind::Ramp => 3,
        ShapeKind::Discrete => 4,
        ShapeKind::Gaussian => 5,
        ShapeKind::GaussianProduct => 6,
        ShapeKind::Bell => 7,
        ShapeKind::PiShape => 8,
        ShapeKind::SShape => 9,
        ShapeKind::ZShape => 10,
        ShapeKind::Sigmoid => 11,
        ShapeKind::SigmoidDifference => 12,
        ShapeKind::SigmoidProduct => 13,
        ShapeKind::Cosine => 14,
        ShapeKind::Concave => 15,
        ShapeKind::Spike => 16,
        ShapeKind::Binary => 17,
        ShapeKind::Constant => 18,
        ShapeKind::Linear => 19,
        ShapeKind::Function => 20,
    }
}

/// An integral defuzzifier's code and resolution (0: exact) in the runtimes.
pub(crate) fn defuzz_code(d: Defuzzifier) -> (u32, u32) {
    match d {
        Defuzzifier::Centroid { resolution } => (0, resolution.unwrap_or(0)),
        Defuzzifier::Bisector { resolution } => (1, resolution.unwrap_or(0)),
        Defuzzifier::MeanOfMaximum { resolution } => (2, resolution.unwrap_or(0)),
        Defuzzifier::SmallestOfMaximum { resolution } => (3, resolution.unwrap_or(0)),
        Defuzzifier::LargestOfMaximum { resolution } => (4, resolution.unwrap_or(0)),
        Defuzzifier::WeightedAverage { .. } | Defuzzifier::WeightedSum { .. } => (5, 0),
    }
}

/// How each language writes the parts of a formula.
pub(crate) trait Syntax {
    fn number(&self, v: f64) -> String;
    fn call(&self, f: Func, a: &str, b: &str) -> String;
    fn rem(&self, a: &str, b: &str) -> String;
    fn pow(&self, a: &str, b: &str) -> String;
    fn input(&self, i: Id<PlanVar>) -> String;
    fn output(&self, o: Id<PlanOutput>) -> String;
}

/// A `function` formula as one expression of `x` (the postfix code's stack, resolved
/// while emitting; a missing operand is NaN, as the evaluator's empty stack gives).
pub(crate) fn formula_expr(code: &[FormulaOp], syn: &dyn Syntax) -> String {
    let nan = syn.number(f64::NAN);
    let mut stack: Vec<String> = Vec::new();
    for op in code {
        let v = match *op {
            FormulaOp::Number(v) => syn.number(v),
            FormulaOp::X => "x".to_string(),
            FormulaOp::Input(i) => syn.input(i),
            FormulaOp::Output(o) => syn.output(o),
            FormulaOp::Neg => format!("(-{})", stack.pop().unwrap_or_else(|| nan.clone())),
            FormulaOp::Binary(b) => {
                let r = stack.pop().unwrap_or_else(|| nan.clone());
                let l = stack.pop().unwrap_or_else(|| nan.clone());
                use crate::model::BinOp;
                match b {
                    BinOp::Add => format!("({l} + {r})"),
                    BinOp::Sub => format!("({l} - {r})"),
                    BinOp::Mul => format!("({l} * {r})"),
                    BinOp::Div => format!("({l} / {r})"),
                    BinOp::Rem => syn.rem(&l, &r),
                    BinOp::Pow => syn.pow(&l, &r),
                }
            }
            FormulaOp::Call1(f) => {
                let a = stack.pop().unwrap_or_else(|| nan.clone());
                syn.call(f, &a, &syn.number(0.0))
            }
            FormulaOp::Call2(f) => {
                let r = stack.pop().unwrap_or_else(|| nan.clone());
                let l = stack.pop().unwrap_or_else(|| nan.clone());
                syn.call(f, &l, &r)
            }
        };
        stack.push(v);
    }
    stack.pop().unwrap_or(nan)
}

/// The trie walk of an indexed block, in the evaluator's order: from each open root in
/// turn, a node's rules, then its open leaves in order, then its open inner children
/// in reverse (the evaluator's stack pops them so). `open(slot, var, run)` opens a
/// guarded scope binding `var` to the folded degree (`run` is the parent's, `None` at a
/// root); `visit(rules, var)` visits rules; `close()` ends a scope.
pub(crate) fn walk_trie(
    index: &crate::plan::RuleIndex,
    open: &mut dyn FnMut(Slot, &str, Option<&str>),
    visit: &mut dyn FnMut(&[Id<PlanRule>], &str),
    close: &mut dyn FnMut(),
) {
    fn node(
        index: &crate::plan::RuleIndex,
        n: u32,
        var: &str,
        open: &mut dyn FnMut(Slot, &str, Option<&str>),
        visit: &mut dyn FnMut(&[Id<PlanRule>], &str),
        close: &mut dyn FnMut(),
    ) {
        let nd = &index.nodes[n as usize];
        if !nd.rules.is_empty() {
            visit(index.rules_of(nd), var);
        }
        for c in nd.children.clone() {
            let child = &index.nodes[c as usize];
            if child.children.is_empty() {
                let v = format!("r{c}");
                open(child.slot, &v, Some(var));
                visit(index.rules_of(child), &v);
                close();
            }
        }
        for c in nd.children.clone().rev() {
            let child = &index.nodes[c as usize];
            if !child.children.is_empty() {
                let v = format!("r{c}");
                open(child.slot, &v, Some(var));
                node(index, c, &v, open, visit, close);
                close();
            }
        }
    }
    for n in index.roots.clone() {
        let v = format!("r{n}");
        open(index.nodes[n as usize].slot, &v, None);
        node(index, n, &v, open, visit, close);
        close();
    }
}
