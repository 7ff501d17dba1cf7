//! The checker's problems as a rich enum, translated to [`Diagnostic`]s in one place.

use crate::diag::{Code, Diagnostic};
use crate::source::Span;

/// The kinds of names an unknown-name error can be about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NameKind {
    Variable,
    Term,
    Behaviour,
    Shape,
    Operator,
    Function,
    Unit,
    Profile,
}

impl NameKind {
    fn code(self) -> Code {
        match self {
            NameKind::Variable => Code::UnknownVariable,
            NameKind::Term => Code::UnknownTerm,
            NameKind::Behaviour => Code::UnknownBehaviour,
            NameKind::Shape => Code::UnknownShape,
            NameKind::Operator | NameKind::Function => Code::UnknownOperator,
            NameKind::Unit => Code::UnknownUnit,
            NameKind::Profile => Code::UnknownProfile,
        }
    }

    fn noun(self) -> &'static str {
        match self {
            NameKind::Variable => "variable",
            NameKind::Term => "term",
            NameKind::Behaviour => "behaviour",
            NameKind::Shape => "membership function",
            NameKind::Operator => "operator",
            NameKind::Function => "function",
            NameKind::Unit => "unit",
            NameKind::Profile => "profile",
        }
    }
}

/// The largest universe bound whose numbers stay precise to its scale: every whole
/// number up to it is a double.
pub(crate) const IMPRECISE_BOUND: f64 = 1e15;

/// A problem the checker found.
#[derive(Debug, Clone)]
pub enum Error {
    Unknown {
        kind: NameKind,
        name: String,
        span: Span,
        /// Names that would have been accepted, for the did-you-mean.
        candidates: Vec<String>,
        /// Extra words for the message: "of variable `distance`".
        context: Option<String>,
    },
    Redefinition {
        what: &'static str,
        name: String,
        previous: Span,
        current: Span,
    },
    ParameterCount {
        /// Whether to remind that a height is written after the call.
        height_note: bool,
        shape: String,
        expected: String,
        found: usize,
        span: Span,
    },
    /// A MATLAB membership function's name (`gaussmf`) where a `.fz` shape is expected.
    MatlabShape {
        name: String,
        /// The `.fz` shape and its parameters' names, in its order.
        shape: &'static str,
        params: Vec<&'static str>,
        /// Where each `.fz` parameter stands in MATLAB's order (empty: the same order).
        order: &'static [usize],
        /// The arguments as written, when there are as many as the shape takes.
        args: Option<Vec<String>>,
        span: Span,
    },
    ParameterOrder {
        shape: String,
        detail: String,
        span: Span,
        /// Under `profile fuzzylite6`: a warning, and the term evaluated as written.
        tolerated: bool,
    },
    BadUniverse {
        lo: f64,
        hi: f64,
        span: Span,
    },
    /// A universe bound beyond [`IMPRECISE_BOUND`] in magnitude, or subnormal.
    ImpreciseUniverse {
        bound: f64,
        span: Span,
    },
    PointUniverse {
        at: f64,
        span: Span,
    },
    UnitMismatch {
        message: String,
        span: Span,
        label: String,
        other: Option<(Span, String)>,
    },
    InvalidValue {
        message: String,
        span: Span,
        label: String,
    },
    /// An input that is no robot signal, or a behaviour that cannot drive the robot.
    RobotBinding {
        message: String,
        span: Span,
        label: String,
        help: Option<String>,
        note: Option<String>,
    },
    WrongRole {
        message: String,
        span: Span,
        label: String,
        help: Option<String>,
    },
    MissingTerm {
        message: String,
        span: Span,
    },
    Misplaced {
        item: &'static str,
        kind: &'static str,
        span: Span,
        help: String,
    },
    WrongFileKind {
        path: String,
        expected: &'static str,
        found: &'static str,
        span: Span,
    },
    TableIncomplete {
        span: Span,
        missing: Vec<String>,
        total: usize,
    },
    TableContradiction {
        combination: String,
        first: Span,
        second: Span,
    },
    TableArity {
        expected: (usize, usize),
        found: (usize, usize),
        span: Span,
    },
    MissingFile {
        path: String,
        reason: String,
        span: Span,
    },
    /// A `use` (or a behaviour's file) that would be file `MAX_USE_DEPTH + 1` of a chain.
    UseTooDeep {
        span: Span,
    },
    UseCycle {
        chain: Vec<String>,
        span: Span,
        /// The other `use`s of the cycle.
        earlier: Vec<Span>,
    },
    BehaviourName {
        expected: String,
        found: String,
        span: Span,
    },
    UnusedTerm {
        var: String,
        term: String,
        span: Span,
    },
    UnusedVariable {
        name: String,
        what: &'static str,
        span: Span,
    },
    OutsideUniverse {
        param: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
        span: Span,
    },
    Uncovered {
        var: String,
        gaps: Vec<(f64, f64)>,
        span: Span,
    },
    RepeatedRule {
        /// `rule` or `row`.
        what: &'static str,
        first: Span,
        second: Span,
    },
    UnusedBehaviour {
        name: String,
        span: Span,
    },
}

pub use crate::model::format_number as num;

/// `a` or `an` before a word.
fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

fn quoted_list(names: &[String]) -> String {
    let q: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    q.join(", ")
}

impl From<Error> for Diagnostic {
    fn from(e: Error) -> Diagnostic {
        match e {
            Error::Unknown {
                kind,
                name,
                span,
                candidates,
                context,
            } => {
                let ctx = context.map(|c| format!(" {c}")).unwrap_or_default();
                let mut d = Diagnostic::new(
                    kind.code(),
                    span,
                    format!("unknown {} `{name}`{ctx}", kind.noun()),
                )
                .with_label(format!("no {} of this name", kind.noun()));
                if let Some(best) = super::suggest::best(&name, &candidates) {
                    d = d.with_help(format!("did you mean `{best}`?"));
                }
                if !candidates.is_empty() && candidates.len() <= 32 {
                    let plural = if candidates.len() == 1 { "" } else { "s" };
                    d = d.with_note(format!(
                        "the known {}{plural}: {}",
                        kind.noun(),
                        quoted_list(&candidates)
                    ));
                }
                d
            }
            Error::MatlabShape {
                name,
                shape,
                params,
                order,
                args,
                span,
            } => {
                let at = |i: usize| order.get(i).copied().unwrap_or(i);
                let ordered = if order.is_empty() {
                    "the same parameters in the same order".to_string()
                } else {
                    let mut matlab = params.clone();
                    for (i, p) in params.iter().enumerate() {
                        if let Some(slot) = matlab.get_mut(at(i)) {
                            *slot = p;
                        }
                    }
                    format!(
                        "its parameters in another order than MATLAB's `[{}]`",
                        matlab.join(" ")
                    )
                };
                let mut d = Diagnostic::new(
                    Code::UnknownShape,
                    span,
                    format!("unknown membership function `{name}`: a MATLAB name"),
                )
                .with_label(format!("MATLAB's name for `{shape}`"))
                .with_note(format!(
                    "`{name}` is `{shape}({})` in .fz, {ordered}",
                    params.join(", ")
                ));
                if let Some(args) = args {
                    let fz: Vec<&str> = (0..args.len())
                        .map(|i| args.get(at(i)).map_or("?", String::as_str))
                        .collect();
                    d = d.with_help(format!("write `{shape}({})`", fz.join(", ")));
                }
                d
            }
            Error::Redefinition {
                what,
                name,
                previous,
                current,
            } => Diagnostic::new(
                Code::Duplicate,
                current,
                format!("{what} `{name}` is defined twice"),
            )
            .with_label("defined again here")
            .with_secondary(previous, "first defined here")
            .with_help(format!(
                "rename or remove one of the two, so that one {what} remains"
            )),
            Error::ParameterCount {
                height_note,
                shape,
                expected,
                found,
                span,
            } => {
                let d = Diagnostic::new(
                    Code::ParameterCount,
                    span,
                    format!(
                        "`{shape}` takes {expected}, but {found} {} given",
                        if found == 1 { "was" } else { "were" }
                    ),
                )
                .with_label(format!("{found} given"));
                if height_note {
                    d.with_note(
                        "a term's height is written after the call: `triangle(0, 1, 2) height 0.5`",
                    )
                } else {
                    d
                }
            }
            Error::ParameterOrder {
                shape,
                detail,
                span,
                tolerated: false,
            } => Diagnostic::new(
                Code::ParameterOrder,
                span,
                format!("the parameters of `{shape}` are out of order"),
            )
            .with_label(detail)
            .with_help("write the positions from left to right"),
            Error::ParameterOrder {
                shape,
                detail,
                span,
                tolerated: true,
            } => Diagnostic::new(
                Code::UnorderedParameters,
                span,
                format!(
                    "the parameters of `{shape}` are out of order; evaluated as fuzzylite does, as written"
                ),
            )
            .with_label(detail)
            .with_help("write the positions from left to right, if this shape was not meant"),
            Error::PointUniverse { at, span } => Diagnostic::new(
                Code::PointUniverse,
                span,
                format!("the universe `{} .. {}` is a single point", num(at), num(at)),
            )
            .with_label("taken as MATLAB, fuzzylite and jFuzzyLogic take it"),
            Error::ImpreciseUniverse { bound, span } => {
                if bound.abs() > IMPRECISE_BOUND {
                    Diagnostic::new(
                        Code::ImpreciseUniverse,
                        span,
                        format!(
                            "the universe reaches {bound:e}, where numbers round by about {:.0e} per sample",
                            bound.abs() * f64::EPSILON
                        ),
                    )
                    .with_label("beyond 1e15, not every whole number is a double")
                    .with_note("outputs are not precise below that, and fzc's and fuzzylite's may differ by as much")
                    .with_help("scale the variable (another unit) so that its bounds are below 1e15")
                } else {
                    Diagnostic::new(
                        Code::ImpreciseUniverse,
                        span,
                        format!(
                            "the bound {bound:e} is a subnormal number, with fewer than 16 significant digits"
                        ),
                    )
                    .with_label("below 2.2e-308")
                    .with_help("write 0, or scale the variable")
                }
            }
            Error::BadUniverse { lo, hi, span } => {
                let what = if lo.is_finite() && hi.is_finite() {
                    if lo == hi {
                        "empty"
                    } else {
                        "reversed"
                    }
                } else {
                    "not finite"
                };
                let mut d = Diagnostic::new(
                    Code::BadUniverse,
                    span,
                    format!("the universe `{} .. {}` is {what}", num(lo), num(hi)),
                )
                .with_label(if what == "not finite" {
                    "both bounds must be finite numbers"
                } else {
                    "the low bound must be below the high bound"
                });
                if what == "reversed" {
                    d = d.with_help(format!("write `{} .. {}`", num(hi), num(lo)));
                }
                d
            }
            Error::UnitMismatch {
                message,
                span,
                label,
                other,
            } => {
                let mut d = Diagnostic::new(Code::UnitMismatch, span, message).with_label(label);
                if let Some((s, m)) = other {
                    d = d.with_secondary(s, m);
                }
                d
            }
            Error::InvalidValue {
                message,
                span,
                label,
            } => Diagnostic::new(Code::InvalidValue, span, message).with_label(label),
            Error::RobotBinding {
                message,
                span,
                label,
                help,
                note,
            } => {
                let mut d = Diagnostic::new(Code::RobotBinding, span, message).with_label(label);
                if let Some(n) = note {
                    d = d.with_note(n);
                }
                if let Some(h) = help {
                    d = d.with_help(h);
                }
                d
            }
            Error::WrongRole {
                message,
                span,
                label,
                help,
            } => {
                let mut d = Diagnostic::new(Code::WrongRole, span, message).with_label(label);
                if let Some(h) = help {
                    d = d.with_help(h);
                }
                d
            }
            Error::MissingTerm { message, span } => {
                Diagnostic::new(Code::MissingTerm, span, message).with_label("here")
            }
            Error::Misplaced {
                item,
                kind,
                span,
                help,
            } => Diagnostic::new(
                Code::MisplacedItem,
                span,
                format!("{} {kind} cannot hold {item}", article(kind)),
            )
            .with_label("not allowed here")
            .with_help(help),
            Error::WrongFileKind {
                path,
                expected,
                found,
                span,
            } => Diagnostic::new(
                Code::WrongFileKind,
                span,
                format!(
                    "\"{path}\" is {} {found}, but {} {expected} is needed here",
                    article(found),
                    article(expected)
                ),
            )
            .with_label(format!("expected {} {expected}", article(expected))),
            Error::TableIncomplete {
                span,
                missing,
                total,
            } => {
                let more = if total > missing.len() {
                    format!(" and {} more", total - missing.len())
                } else {
                    String::new()
                };
                Diagnostic::new(
                    Code::TableIncomplete,
                    span,
                    format!(
                        "this table has no row for {total} combination{}",
                        if total == 1 { "" } else { "s" }
                    ),
                )
                .with_label("incomplete table")
                .with_note(format!("missing: {}{more}", missing.join("; ")))
                .with_help("add the missing rows, or cover them with `*` cells")
            }
            Error::TableContradiction {
                combination,
                first,
                second,
            } => Diagnostic::new(
                Code::TableContradiction,
                second,
                format!("two rows give different outputs for `{combination}`"),
            )
            .with_label("this row")
            .with_secondary(first, "contradicts this row"),
            Error::TableArity {
                expected,
                found,
                span,
            } => Diagnostic::new(
                Code::TableArity,
                span,
                format!(
                    "this row has {} input and {} output cells, the table header {} and {}",
                    found.0, found.1, expected.0, expected.1
                ),
            )
            .with_label("wrong number of cells")
            .with_help("give one cell per variable of the header; `*` stands for any term"),
            Error::MissingFile { path, reason, span } => Diagnostic::new(
                Code::MissingFile,
                span,
                format!("cannot read \"{path}\": {reason}"),
            )
            .with_label("named here")
            .with_note("paths are relative to the file that names them"),
            Error::UseTooDeep { span } => Diagnostic::new(
                Code::TooDeep,
                span,
                format!("`use` chains more than {} files deep", super::MAX_USE_DEPTH),
            )
            .with_label("this file would be one too many")
            .with_help("use the deepest modules from a shallower file"),
            Error::UseCycle {
                chain,
                span,
                earlier,
            } => {
                let mut d = Diagnostic::new(
                    Code::UseCycle,
                    span,
                    if chain.len() <= 2 {
                        "this module uses itself"
                    } else {
                        "these modules use each other in a cycle"
                    },
                )
                .with_label("this `use` closes the cycle")
                .with_note(format!("cycle: {}", chain.join(" -> ")));
                for e in earlier {
                    d = d.with_secondary(e, "part of the cycle");
                }
                d
            }
            Error::BehaviourName {
                expected,
                found,
                span,
            } => Diagnostic::new(
                Code::BehaviourName,
                span,
                format!("this file is behaviour `{found}`, not `{expected}`"),
            )
            .with_label(format!("expected `behaviour {expected}` in this file")),
            Error::UnusedTerm { var, term, span } => Diagnostic::new(
                Code::UnusedTerm,
                span,
                format!("term `{term}` of `{var}` is never used"),
            )
            .with_label("no rule uses it"),
            Error::UnusedVariable { name, what, span } => {
                let (message, label) = if what == "output" {
                    (
                        format!("output `{name}` is never set"),
                        "no rule concludes it",
                    )
                } else {
                    (format!("{what} `{name}` is never used"), "no rule reads it")
                };
                Diagnostic::new(Code::UnusedVariable, span, message).with_label(label)
            }
            Error::OutsideUniverse {
                param,
                value,
                lo,
                hi,
                span,
            } => Diagnostic::new(
                Code::OutsideUniverse,
                span,
                format!(
                    "parameter `{param}` = {} lies outside the universe {} .. {}",
                    num(value),
                    num(lo),
                    num(hi)
                ),
            )
            .with_label("outside the universe"),
            Error::Uncovered { var, gaps, span } => {
                let list: Vec<String> = gaps
                    .iter()
                    .map(|(a, b)| format!("({}, {})", num(*a), num(*b)))
                    .collect();
                Diagnostic::new(
                    Code::Uncovered,
                    span,
                    format!("no term of `{var}` covers {}", list.join(", ")),
                )
                .with_label("a value there fires no rule")
                .with_help("widen the neighbouring terms so that they overlap")
            }
            Error::RepeatedRule {
                what,
                first,
                second,
            } => Diagnostic::new(
                Code::RepeatedRule,
                second,
                format!("this {what} is given twice"),
            )
            .with_label("repeated here")
            .with_secondary(first, "first given here"),
            Error::UnusedBehaviour { name, span } => Diagnostic::new(
                Code::UnusedBehaviour,
                span,
                format!("behaviour `{name}` is named by no context"),
            )
            .with_label("never chosen"),
        }
    }
}
