//! FLL, fuzzylite's engine format, read into our AST with spans into the FLL text, so
//! that a malformed file gets the same located diagnostics as a `.fz` file (where
//! fuzzylite skips or stops).
//!
//! Every imported file carries `profile fuzzylite6`, so that its numbers stay
//! fuzzylite's. FLL's defaults are written out explicitly: an FLL block without a
//! conjunction has `conjunction none`, as fuzzylite reads it.

use crate::diag::{Code, Diagnostic};
use crate::front::fz;
use crate::front::fz::ast::*;
use crate::front::tok::{Reading, Tok};
use crate::model::{Defuzzifier, SNorm, ShapeKind, TNorm, WeightedKind};
use crate::source::{FileId, Span};

struct Reader<'a> {
    file: FileId,
    src: &'a str,
    diags: Vec<Diagnostic>,
}

/// The section an FLL line belongs to.
enum Section {
    None,
    Var(Box<VarDecl>),
    Block(RuleBlock),
}

/// Parses FLL text into a `.fz` AST (an `engine` with `profile fuzzylite6`).
pub fn parse(file: FileId, text: &str) -> Result<File, Vec<Diagnostic>> {
    let mut r = Reader {
        file,
        src: text,
        diags: Vec::new(),
    };
    let f = r.file();
    if r.diags.is_empty() {
        Ok(f)
    } else {
        Err(r.diags)
    }
}

impl Reading for Reader<'_> {
    fn file_id(&self) -> FileId {
        self.file
    }

    fn diags(&mut self) -> &mut Vec<Diagnostic> {
        &mut self.diags
    }
}

impl<'a> Reader<'a> {
    /// A syntax error at `t`.
    fn syntax(&mut self, t: Tok<'_>, message: impl Into<String>, label: impl Into<String>) {
        self.error(Code::Syntax, t, message, label);
    }

    fn ident(&mut self, t: Tok<'_>, what: &str) -> Ident {
        self.name(t, t.text.to_string(), what)
    }

    fn boolean(&mut self, t: Tok<'_>) -> bool {
        match t.text {
            "true" => true,
            "false" => false,
            _ => {
                self.syntax(
                    t,
                    format!("expected `true` or `false`, found `{}`", t.text),
                    "not a boolean",
                );
                false
            }
        }
    }

    fn file(&mut self) -> File {
        let src = self.src;
        let mut name = Ident {
            name: "imported".into(),
            span: Span::new(self.file, 0, 0),
        };
        let mut items = vec![Item::Profile(Ident {
            name: "fuzzylite6".into(),
            span: Span::new(self.file, 0, 0),
        })];
        let mut section = Section::None;
        let mut offset = 0;
        for raw in src.split_inclusive('\n') {
            let at = offset;
            offset += raw.len();
            // A byte-order mark before the first line is no text (as in `.fz`).
            let (raw, at) = match raw.strip_prefix('\u{feff}') {
                Some(rest) if at == 0 => (rest, at + '\u{feff}'.len_utf8()),
                _ => (raw, at),
            };
            let line = raw.split('#').next().unwrap_or("");
            let trimmed = line.trim();
            if trimmed.is_empty() {
                continue;
            }
            let lead = line.len() - line.trim_start().len();
            let tok = Tok {
                text: trimmed,
                at: at + lead,
            };
            let Some(colon) = trimmed.find(':') else {
                self.syntax(tok, "expected `key: value`", "no `:` on this line");
                continue;
            };
            let key = Tok {
                text: trimmed[..colon].trim(),
                at: tok.at,
            };
            let rest = &trimmed[colon + 1..];
            let value = Tok {
                text: rest.trim(),
                at: tok.at + colon + 1 + (rest.len() - rest.trim_start().len()),
            };
            match key.text {
                "Engine" => {
                    if !value.text.is_empty() {
                        name = self.ident(value, "engine");
                    }
                }
                "InputVariable" | "OutputVariable" => {
                    self.close(&mut section, &mut items);
                    let role = if key.text == "InputVariable" {
                        VarRole::Input
                    } else {
                        VarRole::Output
                    };
                    let n = self.ident(value, "variable");
                    let full = Span::new(self.file, tok.at, tok.at + trimmed.len());
                    section = Section::Var(Box::new(VarDecl {
                        role,
                        memory: None,
                        names: vec![n],
                        universe: Universe {
                            lo: num_expr(f64::NEG_INFINITY, full),
                            hi: num_expr(f64::INFINITY, full),
                            span: full,
                        },
                        unit: None,
                        terms: Vec::new(),
                        options: Vec::new(),
                        span: full,
                    }));
                }
                "RuleBlock" => {
                    self.close(&mut section, &mut items);
                    let keyword = self.span(key);
                    let bname = if value.text.is_empty() {
                        None
                    } else {
                        Some(self.ident(value, "rule block"))
                    };
                    // FLL's defaults: no operators, general activation.
                    let none = |s| Ident {
                        name: "none".into(),
                        span: s,
                    };
                    section = Section::Block(RuleBlock {
                        name: bname,
                        keyword,
                        options: vec![
                            BlockOption::Conjunction(none(keyword)),
                            BlockOption::Disjunction(none(keyword)),
                            BlockOption::Implication(none(keyword)),
                        ],
                        rules: Vec::new(),
                        span: keyword,
                    });
                }
                "description" => {}
                _ => match &mut section {
                    Section::Var(v) => self.var_key(v, key, value),
                    Section::Block(b) => self.block_key(b, key, value),
                    Section::None => self.syntax(
                        key,
                        format!("unexpected `{}` before any `InputVariable:`, `OutputVariable:` or `RuleBlock:`", key.text),
                        "outside a section",
                    ),
                },
            }
        }
        self.close(&mut section, &mut items);
        File {
            kind: FileKind::Engine,
            kind_span: Span::new(self.file, 0, 0),
            name,
            items,
            warnings: Vec::new(),
        }
    }

    fn close(&mut self, section: &mut Section, items: &mut Vec<Item>) {
        match std::mem::replace(section, Section::None) {
            Section::None => {}
            Section::Var(v) => items.push(Item::Variable(v)),
            Section::Block(b) => items.push(Item::Rules(b)),
        }
    }

    fn var_key(&mut self, v: &mut VarDecl, key: Tok<'_>, value: Tok<'_>) {
        let output = v.role == VarRole::Output;
        let span = self.span(value);
        match key.text {
            "enabled" => {
                let on = self.boolean(value);
                if !on {
                    v.options.push(VarOption::Enabled(false, span));
                }
            }
            "range" => {
                let w = value.words();
                if w.len() != 2 {
                    self.syntax(value, "expected `range: MIN MAX`", "two numbers");
                    return;
                }
                v.universe = Universe {
                    lo: self.number(w[0]),
                    hi: self.number(w[1]),
                    span,
                };
            }
            "lock-range" => {
                if self.boolean(value) {
                    v.options.push(VarOption::LockRange(span));
                }
            }
            "term" => {
                if let Some(t) = self.term(value) {
                    v.terms.push(t);
                }
            }
            "aggregation" | "accumulation" if output => {
                let n = self.operator(value, SNorm::ALL.iter().map(|e| (e.1, e.0)), "s-norm");
                v.options.push(VarOption::Aggregate(n));
            }
            "defuzzifier" if output => {
                if let Some(o) = self.defuzzifier(value) {
                    v.options.push(o);
                }
            }
            "default" if output => {
                let e = self.number(value);
                v.options.push(VarOption::Default(e));
            }
            "lock-previous" | "lock-valid" if output => {
                if self.boolean(value) {
                    v.options.push(VarOption::LockPrevious(span));
                }
            }
            _ => self.unknown_key("FLL", key, if output { OUTPUT_KEYS } else { INPUT_KEYS }),
        }
    }

    /// An operator's FLL class name to its `.fz` name; `none` stays.
    fn operator<'n>(
        &mut self,
        value: Tok<'_>,
        names: impl Iterator<Item = (&'n str, &'n str)> + Clone,
        what: &str,
    ) -> Ident {
        if value.text == "none" {
            return Ident {
                name: "none".into(),
                span: self.span(value),
            };
        }
        let found = names
            .clone()
            .find(|(fll, _)| *fll == value.text)
            .map(|(_, fz)| fz);
        self.operator_named(
            value,
            found,
            names.map(|(f, _)| f),
            what,
            "not an FLL class name",
        )
    }

    fn defuzzifier(&mut self, value: Tok<'_>) -> Option<VarOption> {
        let span = self.span(value);
        let w = value.words();
        let first = *w.first()?;
        let name = self.operator(
            first,
            Defuzzifier::NAMES.iter().map(|(fz, fll)| (*fll, *fz)),
            "defuzzifier",
        );
        let mut args = Vec::new();
        if let Some(p) = w.get(1) {
            if name.name.starts_with("weighted_") {
                let kind = WeightedKind::ALL
                    .iter()
                    .find(|e| e.1 == p.text)
                    .map(|e| e.0);
                match kind {
                    Some(k) => args.push(Expr {
                        kind: ExprKind::Name(k.to_string()),
                        span: self.span(*p),
                    }),
                    None => self.syntax(
                        *p,
                        format!("unknown weighted defuzzifier kind `{}`", p.text),
                        "expected Automatic, TakagiSugeno or Tsukamoto",
                    ),
                }
            } else if name.name != "none" {
                // fuzzylite truncates the resolution to a whole number.
                let e = self.number(*p);
                let v = match e.kind {
                    ExprKind::Number(v) => v.trunc(),
                    _ => f64::NAN,
                };
                args.push(Expr {
                    kind: ExprKind::Number(v),
                    span: e.span,
                });
            }
        }
        Some(VarOption::Defuzzify { name, args, span })
    }

    fn term(&mut self, value: Tok<'_>) -> Option<TermDef> {
        let span = self.span(value);
        let w = value.words();
        if w.len() < 2 {
            self.syntax(
                value,
                "expected `term: NAME CLASS PARAMETERS`",
                "incomplete term",
            );
            return None;
        }
        let name = self.ident(w[0], "term");
        let Some(shape) = ShapeKind::from_fll_name(w[1].text) else {
            let known: Vec<&str> = ShapeKind::ALL.iter().map(|k| k.fll_name()).collect();
            let d = Diagnostic::new(
                Code::UnknownShape,
                self.span(w[1]),
                format!("unknown term class `{}`", w[1].text),
            )
            .with_label("not an FLL term class")
            .with_note(format!("the known classes: {}", known.join(", ")));
            self.diags.push(d);
            return None;
        };
        self.term_of(name, span, shape, w[1], &w[2..])
    }

    /// A term whose name and shape are read: its parameters as FLL gives them (a
    /// height after the shape's own; a formula from the first to the last).
    fn term_of(
        &mut self,
        name: Ident,
        span: Span,
        shape: ShapeKind,
        class: Tok<'_>,
        params: &[Tok<'_>],
    ) -> Option<TermDef> {
        let shape_ident = Ident {
            name: shape.name().to_string(),
            span: self.span(class),
        };
        let args_span = match (params.first(), params.last()) {
            (Some(a), Some(b)) => Span::new(self.file, a.at, b.at + b.text.len()),
            _ => self.span(class),
        };
        let mut height = None;
        let mut args = Vec::new();
        match shape.params() {
            crate::model::Params::Fixed(names) => {
                let n = names.len();
                for p in params.iter().take(n) {
                    args.push(ShapeArg::Expr(self.number(*p)));
                }
                if params.len() > n && !matches!(shape, ShapeKind::Constant) {
                    height = Some(self.number(params[n]));
                }
                if matches!(shape, ShapeKind::Constant) && params.len() > 1 {
                    args.extend(params[1..].iter().map(|p| ShapeArg::Expr(self.number(*p))));
                }
            }
            crate::model::Params::Points => {
                let pairs = params.len() / 2;
                for k in 0..pairs {
                    let (x, y) = (params[2 * k], params[2 * k + 1]);
                    let s = Span::new(self.file, x.at, y.at + y.text.len());
                    args.push(ShapeArg::Point(self.number(x), self.number(y), s));
                }
                if params.len() % 2 == 1 {
                    height = Some(self.number(params[params.len() - 1]));
                }
            }
            crate::model::Params::Coefficients => {
                for p in params {
                    args.push(ShapeArg::Expr(self.number(*p)));
                }
            }
            crate::model::Params::Formula => {
                let (Some(first), Some(last)) = (params.first(), params.last()) else {
                    self.syntax(class, "a Function term needs a formula", "no formula");
                    return None;
                };
                let start = first.at;
                let end = last.at + last.text.len();
                // fuzzylite writes negation as `~` (same length, so spans hold).
                let formula = self.src[start..end].replace('~', "-");
                match fz::parse_expr(self.file, start, &formula) {
                    Ok(e) => args.push(ShapeArg::Expr(e)),
                    Err(d) => {
                        self.diags.push(d);
                        return None;
                    }
                }
            }
        }
        Some(TermDef {
            name,
            shape: shape_ident,
            args,
            args_span,
            height,
            span,
        })
    }

    fn block_key(&mut self, b: &mut RuleBlock, key: Tok<'_>, value: Tok<'_>) {
        let span = self.span(value);
        let set = |b: &mut RuleBlock, opt: BlockOption| {
            let same = |o: &BlockOption| std::mem::discriminant(o) == std::mem::discriminant(&opt);
            b.options.retain(|o| !same(o));
            b.options.push(opt);
        };
        match key.text {
            "enabled" => {
                let on = self.boolean(value);
                if !on {
                    set(b, BlockOption::Enabled(false, span));
                }
            }
            "conjunction" => {
                let n = self.operator(value, TNorm::ALL.iter().map(|e| (e.1, e.0)), "t-norm");
                set(b, BlockOption::Conjunction(n));
            }
            "disjunction" => {
                let n = self.operator(value, SNorm::ALL.iter().map(|e| (e.1, e.0)), "s-norm");
                set(b, BlockOption::Disjunction(n));
            }
            "implication" => {
                let n = self.operator(value, TNorm::ALL.iter().map(|e| (e.1, e.0)), "t-norm");
                set(b, BlockOption::Implication(n));
            }
            "activation" => {
                if let Some(a) = self.activation(value) {
                    set(b, a);
                }
            }
            "rule" => {
                // `rule:` text is a .fz rule; its spans point into the FLL file.
                match fz::parse_rule(self.file, value.at, value.text) {
                    Ok(r) => b.rules.push(RuleItem::Rule(r)),
                    Err(d) => self.diags.push(d),
                }
            }
            _ => self.unknown_key("FLL", key, BLOCK_KEYS),
        }
    }

    fn activation(&mut self, value: Tok<'_>) -> Option<BlockOption> {
        let span = self.span(value);
        let w = value.words();
        let first = *w.first()?;
        let name = match first.text {
            "none" | "General" => "general",
            "First" => "first",
            "Last" => "last",
            "Highest" => "highest",
            "Lowest" => "lowest",
            "Proportional" => "proportional",
            "Threshold" => "threshold",
            other => {
                self.syntax(
                    first,
                    format!("unknown activation method `{other}`"),
                    "expected General, First, Last, Highest, Lowest, Proportional or Threshold",
                );
                return None;
            }
        };
        let mut args = Vec::new();
        for p in &w[1..] {
            if matches!(p.text, "<" | "<=" | "==" | "!=" | ">=" | ">") {
                args.push(ActivationArg::Comparison(p.text.to_string(), self.span(*p)));
            } else {
                args.push(ActivationArg::Number(self.number(*p)));
            }
        }
        Some(BlockOption::Activation {
            name: Ident {
                name: name.into(),
                span: self.span(first),
            },
            args,
            span,
        })
    }
}

/// A term written as FLL writes its class and parameters, for the readers of formats
/// that write terms so (FCL): `name` and `span` as read, the class at `class` and the
/// parameters at `params` (byte ranges of `src`, in fuzzylite's order).
pub(super) fn term_of(
    file: FileId,
    src: &str,
    name: Ident,
    span: Span,
    shape: ShapeKind,
    class: std::ops::Range<usize>,
    params: &[std::ops::Range<usize>],
) -> Result<TermDef, Vec<Diagnostic>> {
    let mut r = Reader {
        file,
        src,
        diags: Vec::new(),
    };
    let tok = |range: &std::ops::Range<usize>| Tok {
        text: &src[range.clone()],
        at: range.start,
    };
    let params: Vec<Tok<'_>> = params.iter().map(tok).collect();
    let term = r.term_of(name, span, shape, tok(&class), &params);
    match term {
        Some(t) if r.diags.is_empty() => Ok(t),
        _ => Err(r.diags),
    }
}

const INPUT_KEYS: &[&str] = &["description", "enabled", "range", "lock-range", "term"];
const OUTPUT_KEYS: &[&str] = &[
    "description",
    "enabled",
    "range",
    "lock-range",
    "aggregation",
    "defuzzifier",
    "default",
    "lock-previous",
    "term",
];
const BLOCK_KEYS: &[&str] = &[
    "description",
    "enabled",
    "conjunction",
    "disjunction",
    "implication",
    "activation",
    "rule",
];

fn num_expr(v: f64, span: Span) -> Expr {
    Expr {
        kind: ExprKind::Number(v),
        span,
    }
}
