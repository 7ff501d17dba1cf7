//! `fzc plan --format json`: a plan as tools read it, in a documented shape of its own
//! (docs/plan-json.md) that does not follow the plan's internal layout: its variables
//! and terms, its blocks and rules, each with its source location. Numbers are JSON
//! numbers; a NaN or infinite one (a default of NaN) is `null`.

use serde::Serialize;

use super::{Id, Plan, PlanRule, PlanVar, Target};

/// The version of the shape; a change that removes or renames a field raises it.
pub(crate) const FORMAT: u32 = 1;

/// A plan, as `fzc plan --format json` writes it.
#[derive(Debug, Serialize)]
pub struct PlanJson<'p> {
    pub format: u32,
    pub name: &'p str,
    /// `engine`, `behaviour`, `supervisor` or `module`.
    pub kind: &'static str,
    pub profile: &'static str,
    pub inputs: Vec<VarJson<'p>>,
    pub outputs: Vec<OutputJson<'p>>,
    /// A supervisor's behaviours, which its contexts conclude.
    pub behaviours: &'p [String],
    pub blocks: Vec<BlockJson<'p>>,
    /// How many `f64` slots an evaluation uses.
    pub slots: u32,
}

/// An input, or the variable part of an output.
#[derive(Debug, Serialize)]
pub struct VarJson<'p> {
    pub name: &'p str,
    /// `[lo, hi]`.
    pub range: [Option<f64>; 2],
    /// The unit's symbol (`m`, `deg`), if it has one.
    pub unit: Option<&'static str>,
    pub enabled: bool,
    pub lock_range: bool,
    pub terms: Vec<TermJson<'p>>,
    /// `file:line` of its declaration.
    pub location: &'p str,
}

/// A term of a variable.
#[derive(Debug, Serialize)]
pub struct TermJson<'p> {
    pub name: &'p str,
    /// The `.fz` shape (`triangle`, `gaussian`, …).
    pub shape: &'static str,
    /// The shape's parameters in `.fz` order (a discrete term's points as x, y, x, y…).
    pub params: Vec<Option<f64>>,
    /// A `function` term's formula, in postfix (`min(1, abs(x) / 90)` is `1 x abs 90 / min`).
    pub formula: Option<String>,
    pub height: Option<f64>,
    pub location: &'p str,
}

/// An output: its variable, and how it becomes a number.
#[derive(Debug, Serialize)]
pub struct OutputJson<'p> {
    #[serde(flatten)]
    pub var: VarJson<'p>,
    /// A memory output's value is read back as an input by the simulator.
    pub memory: bool,
    /// `centroid(100)`, `centroid exact`, `weighted_average(takagi_sugeno)`, …, or `none`.
    pub defuzzifier: String,
    pub aggregation: Option<&'static str>,
    /// The value where no rule fires (`null`: NaN).
    pub default: Option<f64>,
    pub lock_previous: bool,
}

/// A rule block.
#[derive(Debug, Serialize)]
pub struct BlockJson<'p> {
    pub name: Option<&'p str>,
    pub enabled: bool,
    /// As `.fz` writes it: `general`, `highest 2`, `threshold >= 0.5`, …
    pub activation: String,
    pub conjunction: Option<&'static str>,
    pub implication: Option<&'static str>,
    pub rules: Vec<RuleJson<'p>>,
    pub location: &'p str,
}

/// A rule: its weight, how many operations its condition takes, its conclusions.
#[derive(Debug, Serialize)]
pub struct RuleJson<'p> {
    /// Its number in the plan (as `fzc plan` and `fzc eval --explain` number it).
    pub index: u32,
    pub weight: f64,
    pub ops: u32,
    pub conclusions: Vec<ConclusionJson<'p>>,
    pub location: &'p str,
}

/// `steering is very F` (`output`, `term`, `hedges`), or a context's behaviour.
#[derive(Debug, Serialize)]
#[serde(untagged)]
pub enum ConclusionJson<'p> {
    Output {
        output: &'p str,
        term: &'p str,
        hedges: Vec<&'static str>,
    },
    Behaviour {
        behaviour: &'p str,
    },
}

/// A finite number, or `None` (JSON `null`).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl Plan {
    /// The plan as `fzc plan --format json` writes it.
    pub fn to_json(&self) -> PlanJson<'_> {
        PlanJson {
            format: FORMAT,
            name: &self.name,
            kind: self.kind.keyword(),
            profile: self.profile.name(),
            inputs: self.inputs.iter().map(|v| self.var_json(v)).collect(),
            outputs: self
                .outputs
                .iter()
                .map(|o| OutputJson {
                    var: self.var_json(&o.var),
                    memory: o.memory,
                    defuzzifier: super::listing::defuzzifier_text(o.defuzzifier),
                    aggregation: o.aggregation.map(|a| a.name()),
                    default: finite(o.default),
                    lock_previous: o.lock_previous,
                })
                .collect(),
            behaviours: &self.behaviours,
            blocks: self
                .blocks
                .iter()
                .map(|b| BlockJson {
                    name: b.name.as_deref(),
                    enabled: b.enabled,
                    activation: b.activation.fz_text(),
                    conjunction: b.conjunction.map(|t| t.name()),
                    implication: b.implication.map(|t| t.name()),
                    rules: b.rules.iter().map(|r| self.rule_json(r)).collect(),
                    location: &self.locations[b.location as usize],
                })
                .collect(),
            slots: self.slots,
        }
    }

    fn var_json<'p>(&'p self, v: &'p PlanVar) -> VarJson<'p> {
        VarJson {
            name: &v.name,
            range: [finite(v.lo), finite(v.hi)],
            unit: v.unit.map(|u| u.symbol()),
            enabled: v.enabled,
            lock_range: v.lock_range,
            terms: v
                .terms
                .iter()
                .map(|t| {
                    let term = &self.terms[t];
                    TermJson {
                        name: term_name(&term.name),
                        shape: term.shape.name(),
                        params: self.term_params(t).iter().map(|&p| finite(p)).collect(),
                        formula: term.formula.map(|f| {
                            super::listing::formula_text(self, &self.formulas[f as usize])
                        }),
                        height: finite(term.height),
                        location: &self.locations[term.location as usize],
                    }
                })
                .collect(),
            location: &self.locations[v.location as usize],
        }
    }

    fn rule_json(&self, r: Id<PlanRule>) -> RuleJson<'_> {
        let rule = &self.rules[r];
        RuleJson {
            index: r.raw(),
            weight: rule.weight,
            ops: rule.ops.len() as u32,
            conclusions: self
                .conclusions_of(rule)
                .iter()
                .map(|c| match c.target {
                    Target::Output(o) => ConclusionJson::Output {
                        output: &self.outputs[o].var.name,
                        term: term_name(&self.terms[c.term].name),
                        hedges: self.hedges[c.hedges.start as usize..c.hedges.end as usize]
                            .iter()
                            .map(|h| h.keyword())
                            .collect(),
                    },
                    Target::Behaviour(b) => ConclusionJson::Behaviour {
                        behaviour: &self.behaviours[b as usize],
                    },
                })
                .collect(),
            location: &self.locations[rule.location as usize],
        }
    }
}

/// A term's own name, without its variable's (`steering.F` is `F`).
fn term_name(full: &str) -> &str {
    full.split_once('.').map_or(full, |(_, t)| t)
}
