//! The checked Model: every name resolved to a typed index, every value a number, every
//! default filled in. The planner lowers it; nothing in it refers back to text except
//! spans for listings and traces.

mod vocab;

use crate::source::Span;
use crate::units::Unit;
pub use vocab::*;

/// An input variable's index in [`Model::inputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct InputId(pub u32);

/// An output variable's index in [`Model::outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct OutputId(pub u32);

/// A term's index in its variable's `terms`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct TermId(pub u32);

/// A behaviour's index in [`Model::behaviours`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct BehaviourId(pub u32);

/// A variable a proposition reads: an input, or (as fuzzylite allows) an output's value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum VarRef {
    Input(InputId),
    Output(OutputId),
}

/// Numeric semantics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum Profile {
    /// Exact centroid and bisector where no resolution is given.
    #[default]
    Exact,
    /// fuzzylite 6.0's numbers: tolerant comparisons, sampled defuzzifiers.
    Fuzzylite6,
    /// MATLAB's `evalfis`: integral defuzzifiers over 101 points from one end of the
    /// range to the other, the midpoint of the range where no rule fires
    /// (docs/matlab-semantics.md).
    Matlab,
}

impl Profile {
    pub const ALL: &'static [(&'static str, Profile)] = &[
        ("exact", Profile::Exact),
        ("fuzzylite6", Profile::Fuzzylite6),
        ("matlab", Profile::Matlab),
    ];

    pub fn name(self) -> &'static str {
        match self {
            Profile::Exact => "exact",
            Profile::Fuzzylite6 => "fuzzylite6",
            Profile::Matlab => "matlab",
        }
    }
}

/// A checked file: a behaviour, supervisor, module or engine.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Model {
    pub kind: FileKind,
    pub name: String,
    /// The path the file was read from.
    pub path: String,
    pub profile: Profile,
    pub inputs: Vec<Variable>,
    pub outputs: Vec<OutputVariable>,
    pub blocks: Vec<RuleBlock>,
    /// A supervisor's behaviours, each checked.
    pub behaviours: Vec<Behaviour>,
    /// A supervisor's contexts: rules whose conclusions name behaviours.
    pub contexts: Option<RuleBlock>,
}

impl Model {
    pub fn input(&self, id: InputId) -> &Variable {
        &self.inputs[id.0 as usize]
    }

    pub fn output(&self, id: OutputId) -> &OutputVariable {
        &self.outputs[id.0 as usize]
    }

    pub fn var(&self, r: VarRef) -> &Variable {
        match r {
            VarRef::Input(i) => self.input(i),
            VarRef::Output(o) => &self.output(o).var,
        }
    }

    pub fn input_named(&self, name: &str) -> Option<InputId> {
        self.inputs
            .iter()
            .position(|v| v.name == name)
            .map(|i| InputId(i as u32))
    }

    pub fn output_named(&self, name: &str) -> Option<OutputId> {
        self.outputs
            .iter()
            .position(|v| v.var.name == name)
            .map(|i| OutputId(i as u32))
    }

    /// The number of rules in all blocks.
    pub fn rule_count(&self) -> usize {
        self.blocks.iter().map(|b| b.rules.len()).sum()
    }
}

/// A variable's universe, unit and terms.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Variable {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub unit: Option<Unit>,
    pub terms: Vec<Term>,
    pub enabled: bool,
    /// Clamp values to the universe (`lock range`).
    pub lock_range: bool,
    /// Where the name was written; in a module for imported variables.
    pub span: Span,
    /// Defined in the checked file itself, not imported from a module.
    pub local: bool,
}

impl Variable {
    pub(crate) fn term_named(&self, name: &str) -> Option<TermId> {
        self.terms
            .iter()
            .position(|t| t.name == name)
            .map(|i| TermId(i as u32))
    }

    pub fn term(&self, id: TermId) -> &Term {
        &self.terms[id.0 as usize]
    }
}

/// An output: a variable and how its aggregate becomes a number.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct OutputVariable {
    pub var: Variable,
    /// `None` is fuzzylite's `aggregation: none`.
    pub aggregation: Option<SNorm>,
    pub defuzzifier: Option<Defuzzifier>,
    /// The value when no rule fires (NaN unless set).
    pub default: f64,
    pub lock_previous: bool,
    /// Fed back to the behaviour as `prev_<name>`, not sent to the robot.
    pub memory: bool,
}

/// `near = trapezoid(0, 0, 0.1, 0.3)`
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Term {
    pub name: String,
    pub shape: ShapeKind,
    /// Parameters in fuzzylite's order; the points of a `discrete` term as x0 y0 x1 y1 …
    pub params: Vec<f64>,
    pub formula: Option<Formula>,
    pub height: f64,
    pub span: Span,
}

/// A `function` term's formula, names resolved.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Formula {
    Number(f64),
    /// `x`: the value the membership is asked for.
    X,
    Var(VarRef),
    Neg(Box<Formula>),
    Binary(BinOp, Box<Formula>, Box<Formula>),
    Call(Func, Vec<Formula>),
}

/// A rule block with its operators resolved.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct RuleBlock {
    pub name: Option<String>,
    pub enabled: bool,
    /// `None` is fuzzylite's `none`: the block may not use `and`.
    pub conjunction: Option<TNorm>,
    pub disjunction: Option<SNorm>,
    pub implication: Option<TNorm>,
    pub activation: Activation,
    pub rules: Vec<Rule>,
    pub span: Span,
}

/// `if CONDITION then CONCLUSIONS with WEIGHT`
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Rule {
    pub condition: Condition,
    pub conclusions: Vec<Conclusion>,
    pub weight: f64,
    pub span: Span,
}

/// A rule's condition, names resolved.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Condition {
    /// `VAR is HEDGE* TERM`; `term` is `None` after `any`.
    Prop {
        var: VarRef,
        hedges: Vec<Hedge>,
        term: Option<TermId>,
    },
    Not(Box<Condition>),
    And(Box<Condition>, Box<Condition>),
    Or(Box<Condition>, Box<Condition>),
    /// A table row of `*` cells only: always 1.
    Always,
}

/// What a rule concludes.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Conclusion {
    /// `steering is very F`
    Term {
        output: OutputId,
        hedges: Vec<Hedge>,
        term: TermId,
    },
    /// A context's behaviour: `then goal_reaching`.
    Behaviour(BehaviourId),
}

/// A supervisor's behaviour, its file checked.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub struct Behaviour {
    pub name: String,
    /// The path as resolved against the supervisor's own.
    pub path: String,
    pub model: Box<Model>,
    pub span: Span,
}
