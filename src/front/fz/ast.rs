//! The abstract syntax tree of one `.fz` file.
//!
//! It owns its strings and carries our own [`Span`]s; nothing from pest appears here.
//! Names are not resolved yet: that is the checker's work.

pub use crate::model::{BinOp, FileKind, Hedge};
use crate::source::Span;

/// A name as written, with where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// One parsed file.
#[derive(Debug, Clone, PartialEq)]
pub struct File {
    /// `behaviour`, `supervisor`, `module` or `engine`.
    pub kind: FileKind,
    pub kind_span: Span,
    /// The name after the kind: `behaviour goal_reaching`.
    pub name: Ident,
    pub items: Vec<Item>,
    /// What the reader warns of (a `.fis` rule that uses no input), for the check to
    /// report beside its own.
    pub warnings: Vec<crate::diag::Diagnostic>,
}

/// A top-level item.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `profile fuzzylite6`
    Profile(Ident),
    /// `use "sensors.fz"`
    Use(UseItem),
    /// `input distance: 0 .. 5 m { ... }` or `output ...`
    Variable(Box<VarDecl>),
    /// `rules NAME? { ... }`
    Rules(RuleBlock),
    /// `behaviours { goal_reaching = "goal.fz" }`
    Behaviours(BehavioursBlock),
    /// `contexts { if FR is near then obstacle_avoidance }`
    Contexts(RuleBlock),
}

impl Item {
    /// Where the item is written.
    pub fn span(&self) -> Span {
        match self {
            Item::Profile(name) => name.span,
            Item::Use(u) => u.span,
            Item::Variable(v) => v.span,
            Item::Rules(b) | Item::Contexts(b) => b.span,
            Item::Behaviours(b) => b.span,
        }
    }
}

/// `use "file.fz"`: the path relative to the file that says it.
#[derive(Debug, Clone, PartialEq)]
pub struct UseItem {
    pub path: String,
    pub path_span: Span,
    pub span: Span,
}

/// Input or output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarRole {
    Input,
    Output,
}

/// `input FL, FR: 100 .. 800 mm { near = ..., far = ... }`: one or more variables sharing
/// a universe, a unit, terms and options.
#[derive(Debug, Clone, PartialEq)]
pub struct VarDecl {
    pub role: VarRole,
    /// `memory output turn: ...`: an output that does not drive the robot but is fed back
    /// as the input signal `prev_turn` at the next step.
    pub memory: Option<Span>,
    pub names: Vec<Ident>,
    pub universe: Universe,
    pub unit: Option<Ident>,
    pub terms: Vec<TermDef>,
    pub options: Vec<VarOption>,
    pub span: Span,
}

/// `lo .. hi`
#[derive(Debug, Clone, PartialEq)]
pub struct Universe {
    pub lo: Expr,
    pub hi: Expr,
    pub span: Span,
}

/// `near = trapezoid(0, 0, 0.1, 0.3) height 0.9`
#[derive(Debug, Clone, PartialEq)]
pub struct TermDef {
    pub name: Ident,
    /// The shape's name: `trapezoid`.
    pub shape: Ident,
    pub args: Vec<ShapeArg>,
    /// The span of `(...)`.
    pub args_span: Span,
    pub height: Option<Expr>,
    pub span: Span,
}

/// One argument of a membership function.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeArg {
    /// `0.3`, `-pi / 2`, or a formula in `x` for `function(...)`.
    Expr(Expr),
    /// `(0.5, 1)`: a point of a `discrete` term.
    Point(Expr, Expr, Span),
}

impl ShapeArg {
    pub fn span(&self) -> Span {
        match self {
            ShapeArg::Expr(e) => e.span,
            ShapeArg::Point(_, _, s) => *s,
        }
    }
}

/// An option inside a variable's braces.
#[derive(Debug, Clone, PartialEq)]
pub enum VarOption {
    /// `aggregate maximum`
    Aggregate(Ident),
    /// `defuzzify centroid(200)`, `defuzzify weighted_average`
    Defuzzify {
        name: Ident,
        args: Vec<Expr>,
        span: Span,
    },
    /// `default nan`
    Default(Expr),
    /// `lock previous`
    LockPrevious(Span),
    /// `lock range`
    LockRange(Span),
    /// `enabled false`
    Enabled(bool, Span),
}

/// `rules NAME? { options, rules and tables }`, and a supervisor's `contexts { ... }`.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleBlock {
    pub name: Option<Ident>,
    pub keyword: Span,
    pub options: Vec<BlockOption>,
    pub rules: Vec<RuleItem>,
    pub span: Span,
}

/// An operator choice for a rule block.
#[derive(Debug, Clone, PartialEq)]
pub enum BlockOption {
    /// `conjunction minimum`
    Conjunction(Ident),
    /// `disjunction maximum`
    Disjunction(Ident),
    /// `implication minimum`
    Implication(Ident),
    /// `activation highest(2)`, `activation threshold(>=, 0.5)`
    Activation {
        name: Ident,
        args: Vec<ActivationArg>,
        span: Span,
    },
    /// `enabled false`
    Enabled(bool, Span),
}

/// An argument of an activation method.
#[derive(Debug, Clone, PartialEq)]
pub enum ActivationArg {
    Number(Expr),
    /// `>=` in `threshold(>=, 0.5)`.
    Comparison(String, Span),
}

/// A rule or a table of rules.
#[derive(Debug, Clone, PartialEq)]
pub enum RuleItem {
    /// `if distance is near and theta_error is Z then velocity is Z with 0.5`
    Rule(Rule),
    /// `table distance, theta_error => steering, velocity { small Z => F P }`
    Table(Table),
}

/// `if ANTECEDENT then CONSEQUENT and CONSEQUENT with W`
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    pub antecedent: Antecedent,
    pub consequents: Vec<Consequent>,
    pub weight: Option<Expr>,
    pub span: Span,
}

/// A rule's condition.
#[derive(Debug, Clone, PartialEq)]
pub enum Antecedent {
    /// `distance is very near`, `FL is any`
    Prop(Proposition),
    /// `not (A or B)`
    Not(Box<Antecedent>, Span),
    /// `A and B`
    And(Box<Antecedent>, Box<Antecedent>),
    /// `A or B`
    Or(Box<Antecedent>, Box<Antecedent>),
}

impl Antecedent {
    pub fn span(&self) -> Span {
        match self {
            Antecedent::Prop(p) => p.span,
            Antecedent::Not(_, s) => *s,
            Antecedent::And(a, b) | Antecedent::Or(a, b) => a.span().to(b.span()),
        }
    }
}

/// `VAR is HEDGE* TERM`; the term is absent only after `any`.
#[derive(Debug, Clone, PartialEq)]
pub struct Proposition {
    pub var: Ident,
    pub hedges: Vec<HedgeName>,
    pub term: Option<Ident>,
    pub span: Span,
}

/// A hedge keyword with where it was written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HedgeName {
    pub hedge: Hedge,
    pub span: Span,
}

/// `steering is F`, or in a supervisor's contexts a behaviour's name alone.
#[derive(Debug, Clone, PartialEq)]
pub struct Consequent {
    pub target: Ident,
    pub hedges: Vec<HedgeName>,
    /// `None` for a behaviour (`then goal_reaching`).
    pub term: Option<Ident>,
    pub span: Span,
}

/// `table IN, IN => OUT, OUT { rows }`
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub inputs: Vec<Ident>,
    pub outputs: Vec<Ident>,
    pub rows: Vec<TableRow>,
    /// The span of the header `table ... => ...`.
    pub header_span: Span,
    pub span: Span,
}

/// `small Z => F P with 0.5`
#[derive(Debug, Clone, PartialEq)]
pub struct TableRow {
    pub inputs: Vec<Cell>,
    pub outputs: Vec<Cell>,
    pub weight: Option<Expr>,
    pub span: Span,
}

/// One cell of a table row.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// `*`: any term.
    Any(Span),
    /// `very Z`
    Term {
        hedges: Vec<HedgeName>,
        term: Ident,
        span: Span,
    },
}

impl Cell {
    pub fn span(&self) -> Span {
        match self {
            Cell::Any(s) => *s,
            Cell::Term { span, .. } => *span,
        }
    }
}

/// `behaviours { NAME = "file.fz" }`
#[derive(Debug, Clone, PartialEq)]
pub struct BehavioursBlock {
    pub entries: Vec<BehaviourEntry>,
    pub span: Span,
}

/// `goal_reaching = "goal.fz"`
#[derive(Debug, Clone, PartialEq)]
pub struct BehaviourEntry {
    pub name: Ident,
    pub path: String,
    pub path_span: Span,
}

/// An arithmetic expression: a parameter, a bound, a weight, or a `function` formula.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

/// The forms of [`Expr`].
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// `0.25`
    Number(f64),
    /// `x`, `pi`, `nan`, `distance`
    Name(String),
    /// `-a`
    Neg(Box<Expr>),
    /// `a + b`, `a ^ b`
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `sin(x)`, `max(a, b)`
    Call(String, Span, Vec<Expr>),
}
