//! IEC 61131-7's Fuzzy Control Language (FCL), with jFuzzyLogic's common extensions
//! and fuzzylite's term classes, read into our AST with spans into the FCL text.
//!
//! A file is one `FUNCTION_BLOCK`: `VAR_INPUT` and `VAR_OUTPUT` declare the variables,
//! a `FUZZIFY` block gives an input its `RANGE` and `TERM`s, a `DEFUZZIFY` block an
//! output's too with `METHOD`, `ACCU`, `DEFAULT` and `LOCK`, and each `RULEBLOCK` its
//! operators (`AND`, `OR`, `ACT`, and `ACCU` for the outputs without their own) and
//! `RULE n : if … then … ;` statements (over lines, conclusions apart by commas). A
//! term is fuzzylite's class and parameters (`Triangle 0 1 2`), one of jFuzzyLogic's
//! (`trian`, `trape`, `gauss`, `gauss2`, `gbell`, `sigm`, `dsigm`, `cosine`, in any
//! case), points `(x, y) …` (a discrete term) or a number (a constant). Comments are
//! `//` to the end of the line, `(* … *)` and `/* … */`. What a file leaves out but
//! `ACCU` is jFuzzyLogic's default (the dual of the conjunction or disjunction, `MIN`
//! activation, `COG`, a universe from the terms), where fuzzylite's `none` would
//! evaluate nothing.
//!
//! The file is read as fuzzylite 6.0 reads it: an `ACCU` the file does not name is
//! `none`, `DEFAULT := v | NC` is the default v and `lock previous`, `LOCK` names every
//! lock the variable has, and every imported file carries `profile fuzzylite6`; the
//! other operators, the method and the universe it leaves out are jFuzzyLogic's
//! defaults (above). Keywords in rules may be in any case, as IEC and jFuzzyLogic write
//! them.

use crate::diag::{Code, Diagnostic};
use crate::front::fz;
use crate::front::fz::ast::*;
use crate::front::tok::{Reading, Tok};
use crate::model::ShapeKind;
use crate::source::{FileId, Span};

mod terms;
mod text;

use text::{conclusions_apart, lower_keywords, statements, uncommented, Statement};

/// FCL's t-norm names and their `.fz` names.
pub const TNORMS: &[(&str, &str)] = &[
    ("MIN", "minimum"),
    ("PROD", "algebraic_product"),
    ("BDIF", "bounded_difference"),
    ("DPROD", "drastic_product"),
    ("EPROD", "einstein_product"),
    ("HPROD", "hamacher_product"),
    ("NMIN", "nilpotent_minimum"),
    // jFuzzyLogic's names.
    ("DMIN", "drastic_product"),
    ("NIPMIN", "nilpotent_minimum"),
    ("HAMACHER", "hamacher_product"),
];

/// FCL's s-norm names and their `.fz` names.
pub const SNORMS: &[(&str, &str)] = &[
    ("MAX", "maximum"),
    ("ASUM", "algebraic_sum"),
    ("BSUM", "bounded_sum"),
    ("DSUM", "drastic_sum"),
    ("ESUM", "einstein_sum"),
    ("HSUM", "hamacher_sum"),
    ("NMAX", "nilpotent_maximum"),
    ("NSUM", "normalized_sum"),
    ("SUM", "unbounded_sum"),
    // jFuzzyLogic's names.
    ("PROBOR", "algebraic_sum"),
    ("DMAX", "drastic_sum"),
    ("NIPMAX", "nilpotent_maximum"),
    ("EINSTEIN", "einstein_sum"),
];

/// FCL's defuzzification methods and their `.fz` names.
pub(crate) const METHODS: &[(&str, &str)] = &[
    ("COG", "centroid"),
    ("COA", "bisector"),
    ("COGS", "weighted_average"),
    ("COGSS", "weighted_sum"),
    // jFuzzyLogic's centre of gravity of functions: the weighted average of their values.
    ("COGF", "weighted_average"),
    ("MM", "mean_of_maximum"),
    ("LM", "smallest_of_maximum"),
    ("RM", "largest_of_maximum"),
];

/// jFuzzyLogic's membership functions, their shapes, and where each of fuzzylite's
/// parameters comes from in jFuzzyLogic's order.
const JFUZZY: &[(&str, ShapeKind, &[usize])] = &[
    ("trian", ShapeKind::Triangle, &[]),
    ("trape", ShapeKind::Trapezoid, &[]),
    ("gauss", ShapeKind::Gaussian, &[]),
    ("gbell", ShapeKind::Bell, &[2, 0, 1]),
    ("sigm", ShapeKind::Sigmoid, &[1, 0]),
    ("gauss2", ShapeKind::GaussianProduct, &[]),
    // jFuzzyLogic's `dsigm` is max(s1 - s2, 0); fuzzylite's |s1 - s2|: the same where
    // the first sigmoid is the higher.
    ("dsigm", ShapeKind::SigmoidDifference, &[1, 0, 2, 3]),
];

/// A declared variable and what its block gave it.
struct Var {
    decl: VarDecl,
    /// Whether a `FUZZIFY` or `DEFUZZIFY` block gave it its terms.
    defined: bool,
    /// Whether its block names an `ACCU`.
    accu: bool,
    /// Whether it has a `RANGE`.
    ranged: bool,
}

enum Block {
    None,
    /// A block already reported (it names no declared variable): its lines are skipped.
    Skip,
    Vars(VarRole),
    Var(usize),
    Rules(RuleBlock, Option<Ident>),
}

struct Reader<'a> {
    file: FileId,
    src: &'a str,
    diags: Vec<Diagnostic>,
    vars: Vec<Var>,
    blocks: Vec<(RuleBlock, Option<Ident>)>,
    /// What the file is read with, warned of (a universe taken from the terms).
    warnings: Vec<Diagnostic>,
}

/// Parses FCL text into a `.fz` AST (an `engine` with `profile fuzzylite6`).
pub fn parse(file: FileId, text: &str) -> Result<File, Vec<Diagnostic>> {
    let (clean, unclosed) = uncommented(text);
    let mut r = Reader {
        file,
        src: text,
        diags: Vec::new(),
        vars: Vec::new(),
        blocks: Vec::new(),
        warnings: Vec::new(),
    };
    if let Some(at) = unclosed {
        r.diags.push(
            Diagnostic::new(
                Code::Syntax,
                Span::new(file, at, at + 2),
                "this comment is never closed",
            )
            .with_label(if text[at..].starts_with("/*") {
                "expected `*/` after it"
            } else {
                "expected `*)` after it"
            }),
        );
    }
    let f = r.file(&clean);
    if r.diags.is_empty() {
        Ok(f)
    } else {
        Err(r.diags)
    }
}

/// Whether the first line of `text` that is not blank once comments are blanked starts
/// with `FUNCTION_BLOCK`.
pub(crate) fn looks_like_fcl(text: &str) -> bool {
    uncommented(text)
        .0
        .lines()
        .map(|l| l.trim().trim_start_matches('\u{feff}'))
        .find(|l| !l.is_empty())
        .is_some_and(|l| l.starts_with("FUNCTION_BLOCK"))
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
    fn ident(&mut self, t: Tok<'_>, what: &str) -> Ident {
        self.name(t, t.text.to_string(), what)
    }

    fn file(&mut self, clean: &str) -> File {
        let start = Span::new(self.file, 0, 0);
        let mut name = Ident {
            name: "imported".into(),
            span: start,
        };
        let mut block = Block::None;
        for line in statements(clean) {
            let words = line.words();
            let head = words[0];
            let rest = Tok {
                text: &line.text[head.text.len()..],
                at: head.at + head.text.len(),
            }
            .statement();
            match head.text {
                "FUNCTION_BLOCK" => {
                    if let Some(n) = rest.words().first() {
                        name = self.ident(*n, "function block");
                    }
                }
                "END_FUNCTION_BLOCK" => {}
                "VAR_INPUT" => block = Block::Vars(VarRole::Input),
                "VAR_OUTPUT" => block = Block::Vars(VarRole::Output),
                "END_VAR" | "END_FUZZIFY" | "END_DEFUZZIFY" => block = Block::None,
                "FUZZIFY" | "DEFUZZIFY" => {
                    let role = if head.text == "FUZZIFY" {
                        VarRole::Input
                    } else {
                        VarRole::Output
                    };
                    block = match self.var_block(rest, role) {
                        Some(i) => Block::Var(i),
                        None => Block::Skip,
                    };
                }
                "RULEBLOCK" => {
                    let bname = rest.words().first().map(|n| self.ident(*n, "rule block"));
                    let keyword = self.span(head);
                    let none = |s| Ident {
                        name: "none".into(),
                        span: s,
                    };
                    let b = RuleBlock {
                        name: bname,
                        keyword,
                        options: vec![
                            BlockOption::Conjunction(none(keyword)),
                            BlockOption::Disjunction(none(keyword)),
                            BlockOption::Implication(none(keyword)),
                        ],
                        rules: Vec::new(),
                        span: keyword,
                    };
                    block = Block::Rules(b, None);
                }
                "END_RULEBLOCK" => {
                    if let Block::Rules(b, accu) = std::mem::replace(&mut block, Block::None) {
                        self.blocks.push((b, accu));
                    }
                }
                _ => match &mut block {
                    Block::Vars(role) => {
                        let role = *role;
                        self.declare(line.statement(), role);
                    }
                    Block::Var(i) => {
                        let i = *i;
                        self.var_statement(i, line.statement());
                    }
                    Block::Rules(b, accu) => {
                        let (mut b2, mut a2) = (std::mem::replace(b, empty_block()), accu.take());
                        self.rule_statement(&mut b2, &mut a2, line.statement());
                        *b = b2;
                        *accu = a2;
                    }
                    Block::Skip => {}
                    Block::None => self.error(
                        Code::Syntax,
                        head,
                        format!("unexpected `{}` outside a block", head.text),
                        "expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY or RULEBLOCK",
                    ),
                },
            }
        }
        if let Block::Rules(b, accu) = block {
            self.blocks.push((b, accu));
        }
        self.assemble(name, start)
    }

    /// `name : REAL;` in `VAR_INPUT` or `VAR_OUTPUT`.
    fn declare(&mut self, line: Tok<'_>, role: VarRole) {
        let Some((n, _ty)) = line.split_once(":") else {
            self.error(
                Code::Syntax,
                line,
                "expected `NAME : REAL;`",
                "no `:` in the declaration",
            );
            return;
        };
        let name = self.ident(n.trim(), "variable");
        if let Some(v) = self.vars.iter().find(|v| v.decl.names[0].name == name.name) {
            let d = Diagnostic::new(
                Code::Duplicate,
                name.span,
                format!("`{}` is declared twice", name.name),
            )
            .with_label("declared again here");
            let d = d.with_secondary(v.decl.names[0].span, "first declared here");
            self.diags.push(d);
            return;
        }
        let span = name.span;
        self.vars.push(Var {
            decl: VarDecl {
                role,
                memory: None,
                names: vec![name],
                universe: Universe {
                    lo: num_expr(f64::NEG_INFINITY, span),
                    hi: num_expr(f64::INFINITY, span),
                    span,
                },
                unit: None,
                terms: Vec::new(),
                options: Vec::new(),
                span,
            },
            defined: false,
            accu: false,
            ranged: false,
        });
    }

    /// `FUZZIFY name` or `DEFUZZIFY name`: the declared variable's index.
    fn var_block(&mut self, rest: Tok<'_>, role: VarRole) -> Option<usize> {
        let Some(n) = rest.words().first().copied() else {
            self.error(
                Code::Syntax,
                rest,
                "expected the variable's name",
                "no name",
            );
            return None;
        };
        let found = self
            .vars
            .iter()
            .position(|v| v.decl.names[0].name == n.text && v.decl.role == role);
        if found.is_none() {
            let (decl, other) = match role {
                VarRole::Input => ("VAR_INPUT", "FUZZIFY"),
                VarRole::Output => ("VAR_OUTPUT", "DEFUZZIFY"),
            };
            self.error(
                Code::UnknownVariable,
                n,
                format!("`{}` is not declared in {decl}", n.text),
                format!("a {other} block needs a declared variable"),
            );
        }
        if let Some(i) = found {
            self.vars[i].defined = true;
        }
        found
    }

    fn var_statement(&mut self, i: usize, line: Tok<'_>) {
        let output = self.vars[i].decl.role == VarRole::Output;
        let words = line.words();
        let Some(head) = words.first().copied() else {
            return;
        };
        let value = |sep: &str| line.split_once(sep).map(|(_, v)| v.trim());
        match head.text {
            "RANGE" => {
                let range = value(":=").and_then(|v| {
                    let inner = v.text.strip_prefix('(')?.strip_suffix(')')?;
                    let (lo, hi) = inner.split_once("..")?;
                    let at = v.at + 1;
                    Some((
                        Tok { text: lo, at }.trim(),
                        Tok {
                            text: hi,
                            at: at + lo.len() + 2,
                        }
                        .trim(),
                    ))
                });
                let Some((lo, hi)) = range else {
                    self.error(
                        Code::Syntax,
                        line,
                        "expected `RANGE := (MIN .. MAX);`",
                        "not a range",
                    );
                    return;
                };
                let universe = Universe {
                    lo: self.number(lo),
                    hi: self.number(hi),
                    span: self.span(line),
                };
                self.vars[i].decl.universe = universe;
                self.vars[i].ranged = true;
            }
            "TERM" => {
                if let Some(t) = self.term(line) {
                    self.vars[i].decl.terms.push(t);
                }
            }
            "METHOD" if output => {
                let Some(v) = value(":") else {
                    return self.error(Code::Syntax, line, "expected `METHOD : NAME;`", "no `:`");
                };
                let n = self.operator(v, METHODS, "defuzzification method");
                let span = n.span;
                self.vars[i].decl.options.push(VarOption::Defuzzify {
                    name: n,
                    args: Vec::new(),
                    span,
                });
            }
            "ACCU" if output => {
                let Some(v) = value(":") else {
                    return self.error(Code::Syntax, line, "expected `ACCU : NAME;`", "no `:`");
                };
                let n = self.operator(v, SNORMS, "accumulation");
                self.vars[i].decl.options.push(VarOption::Aggregate(n));
                self.vars[i].accu = true;
            }
            "DEFAULT" if output => {
                // jFuzzyLogic also reads `DEFAULT = 0` (recovering from the error).
                let Some(v) = value(":=").or_else(|| value("=")) else {
                    return self.error(
                        Code::Syntax,
                        line,
                        "expected `DEFAULT := VALUE;`",
                        "no `:=`",
                    );
                };
                // `| NC` (no change): the previous value when no rule fires.
                let (v, nc) = match v.split_once("|") {
                    Some((a, b)) => (a.trim(), Some(b.trim())),
                    None => (v, None),
                };
                // jFuzzyLogic's `DEFAULT := NC`: no default, and the previous value kept.
                let (e, nc) = match nc {
                    None if v.text.eq_ignore_ascii_case("NC") => {
                        (num_expr(f64::NAN, self.span(v)), Some(v))
                    }
                    _ => (self.number(v), nc),
                };
                self.vars[i].decl.options.push(VarOption::Default(e));
                if let Some(nc) = nc {
                    if nc.text.eq_ignore_ascii_case("NC") {
                        let span = self.span(nc);
                        self.vars[i]
                            .decl
                            .options
                            .push(VarOption::LockPrevious(span));
                    } else {
                        self.error(
                            Code::Syntax,
                            nc,
                            format!("expected `NC`, found `{}`", nc.text),
                            "after `|`",
                        );
                    }
                }
            }
            // fuzzylite reads `LOCK` in a DEFUZZIFY block only.
            "LOCK" if output => {
                let Some(v) = value(":") else {
                    return self.error(
                        Code::Syntax,
                        line,
                        "expected `LOCK : PREVIOUS, RANGE;`",
                        "no `:`",
                    );
                };
                // As in fuzzylite, `LOCK` says both locks: what it does not name is off.
                self.vars[i]
                    .decl
                    .options
                    .retain(|o| !matches!(o, VarOption::LockPrevious(_) | VarOption::LockRange(_)));
                for w in v.words() {
                    let w = Tok {
                        text: w.text.trim_end_matches(','),
                        at: w.at,
                    };
                    let span = self.span(w);
                    match w.text {
                        "RANGE" => self.vars[i].decl.options.push(VarOption::LockRange(span)),
                        "PREVIOUS" | "VALID" => self.vars[i]
                            .decl
                            .options
                            .push(VarOption::LockPrevious(span)),
                        "" => {}
                        _ => self.error(
                            Code::Syntax,
                            w,
                            format!("unknown lock `{}`", w.text),
                            "expected PREVIOUS or RANGE",
                        ),
                    }
                }
            }
            "ENABLED" => {
                if let Some(v) = value(":") {
                    if v.text.eq_ignore_ascii_case("FALSE") {
                        let span = self.span(v);
                        self.vars[i]
                            .decl
                            .options
                            .push(VarOption::Enabled(false, span));
                    }
                }
            }
            _ => self.error(
                Code::Syntax,
                head,
                format!("unknown statement `{}`", head.text),
                if output {
                    "expected RANGE, TERM, METHOD, ACCU, DEFAULT, LOCK or ENABLED"
                } else {
                    "expected RANGE, TERM or ENABLED"
                },
            ),
        }
    }

    fn operator(&mut self, value: Tok<'_>, names: &[(&str, &str)], what: &str) -> Ident {
        let found = names
            .iter()
            .find(|(fcl, _)| fcl.eq_ignore_ascii_case(value.text))
            .map(|(_, fz)| *fz);
        self.operator_named(
            value,
            found,
            names.iter().map(|(f, _)| *f),
            what,
            "not an FCL name",
        )
    }

    fn rule_statement(&mut self, b: &mut RuleBlock, accu: &mut Option<Ident>, line: Tok<'_>) {
        let words = line.words();
        let Some(head) = words.first().copied() else {
            return;
        };
        // `AND: MIN;` as `AND : MIN;`.
        let head = Tok {
            text: head.text.trim_end_matches(':'),
            at: head.at,
        };
        let value = line.split_once(":").map(|(_, v)| v.trim());
        let set = |b: &mut RuleBlock, opt: BlockOption| {
            let same = |o: &BlockOption| std::mem::discriminant(o) == std::mem::discriminant(&opt);
            b.options.retain(|o| !same(o));
            b.options.push(opt);
        };
        let Some(value) = value else {
            self.error(Code::Syntax, line, "expected `KEY : VALUE;`", "no `:`");
            return;
        };
        match head.text.to_ascii_uppercase().as_str() {
            "AND" => {
                let n = self.operator(value, TNORMS, "conjunction");
                set(b, BlockOption::Conjunction(n));
            }
            "OR" => {
                let n = self.operator(value, SNORMS, "disjunction");
                set(b, BlockOption::Disjunction(n));
            }
            "ACT" => {
                let n = self.operator(value, TNORMS, "activation (implication)");
                set(b, BlockOption::Implication(n));
            }
            "ACCU" => *accu = Some(self.operator(value, SNORMS, "accumulation")),
            "ENABLED" => {
                if value.text.eq_ignore_ascii_case("FALSE") {
                    let span = self.span(value);
                    set(b, BlockOption::Enabled(false, span));
                }
            }
            "RULE" => {
                // IEC writes keywords in upper case (jFuzzyLogic in any case); the .fz
                // grammar reads them in lower case, and the same length keeps the spans.
                let text = lower_keywords(value.text);
                // `THEN a IS x, b IS y`: one conclusion per comma, each parsed in a copy
                // of the rule where the others are blanked, so that every span stays.
                let mut rule: Option<Rule> = None;
                let mut consequents = Vec::new();
                for variant in conclusions_apart(&text) {
                    match fz::parse_rule(self.file, value.at, &variant) {
                        Ok(r) => {
                            consequents.extend(r.consequents.iter().cloned());
                            rule = Some(r);
                        }
                        Err(d) => {
                            self.diags.push(d);
                            return;
                        }
                    }
                }
                if let Some(mut r) = rule {
                    r.consequents = consequents;
                    b.rules.push(RuleItem::Rule(r));
                }
            }
            _ => self.error(
                Code::Syntax,
                head,
                format!("unknown statement `{}`", head.text),
                "expected AND, OR, ACT, ACCU, ENABLED or RULE",
            ),
        }
    }

    fn assemble(&mut self, name: Ident, start: Span) -> File {
        let mut items = vec![Item::Profile(Ident {
            name: "fuzzylite6".into(),
            span: start,
        })];
        // A rule block's ACCU is the accumulation of the outputs without their own.
        let block_accu = self.blocks.iter().find_map(|(_, a)| a.clone());
        let vars = std::mem::take(&mut self.vars);
        for mut v in vars {
            if !v.defined {
                // jFuzzyLogic leaves such a variable out; a rule naming it is an error.
                let (what, block) = match v.decl.role {
                    VarRole::Input => ("input", "FUZZIFY"),
                    VarRole::Output => ("output", "DEFUZZIFY"),
                };
                let d = Diagnostic::new(
                    Code::UnusedVariable,
                    v.decl.span,
                    format!(
                        "the {what} `{}` has no {block} block: it is left out",
                        v.decl.names[0].name
                    ),
                )
                .with_label("declared here, never defined");
                self.warnings.push(d);
                continue;
            }
            if v.decl.role == VarRole::Output && !v.accu {
                let agg = block_accu.clone().unwrap_or(Ident {
                    name: "none".into(),
                    span: v.decl.span,
                });
                v.decl.options.insert(0, VarOption::Aggregate(agg));
            }
            if v.decl.role == VarRole::Output
                && !v
                    .decl
                    .options
                    .iter()
                    .any(|o| matches!(o, VarOption::Defuzzify { .. }))
            {
                // jFuzzyLogic's default method (fuzzylite has none, and evaluates nothing).
                let span = v.decl.span;
                v.decl.options.push(VarOption::Defuzzify {
                    name: Ident {
                        name: "centroid".into(),
                        span,
                    },
                    args: Vec::new(),
                    span,
                });
            }
            if !v.ranged {
                self.estimate_universe(&mut v);
            }
            items.push(Item::Variable(Box::new(v.decl)));
        }
        // Several function blocks are read as one engine; a rule block named as an
        // earlier one (of another function block) takes `_2`, `_3`, ... after its name.
        let mut names: Vec<String> = Vec::new();
        for (mut b, _) in std::mem::take(&mut self.blocks) {
            if let Some(n) = &mut b.name {
                n.name = crate::front::tok::unique_name(&n.name, &names);
                names.push(n.name.clone());
            }
            with_defaults(&mut b);
            items.push(Item::Rules(b));
        }
        File {
            kind: FileKind::Engine,
            kind_span: start,
            name,
            items,
            warnings: std::mem::take(&mut self.warnings),
        }
    }

    /// A variable without `RANGE`: jFuzzyLogic's universe, from its terms' extents
    /// (a triangle's or trapezoid's ends, a Gaussian's mean ± 4σ, a sigmoid's centre ±
    /// 9 / gain, a bell's points of membership 0.001, a set of points' first and last,
    /// a constant's value), with a warning. fuzzylite takes -inf .. inf, where it
    /// defuzzifies nothing.
    fn estimate_universe(&mut self, v: &mut Var) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for (a, b) in v.decl.terms.iter().filter_map(term_extent) {
            lo = lo.min(a);
            hi = hi.max(b);
        }
        // Terms of formulas alone (a Sugeno output's `FUNCTION`s) have no extent: their
        // value is a weighted average, which no universe bounds. An output without
        // terms has its default's point.
        if v.decl.terms.is_empty() {
            let default = v.decl.options.iter().find_map(|o| match o {
                VarOption::Default(Expr {
                    kind: ExprKind::Number(d),
                    ..
                }) => Some(*d),
                _ => None,
            });
            if let Some(d) = default {
                (lo, hi) = (d, d);
            }
        } else if lo > hi {
            (lo, hi) = (0.0, 0.0);
        }
        if !(lo.is_finite() && hi.is_finite()) {
            return;
        }
        let span = v.decl.universe.span;
        v.decl.universe.lo = num_expr(lo, span);
        v.decl.universe.hi = num_expr(hi, span);
        self.warnings.push(
            Diagnostic::new(
                Code::EstimatedUniverse,
                v.decl.names[0].span,
                format!(
                    "`{}` has no RANGE: its universe is {} .. {}, from its terms",
                    v.decl.names[0].name,
                    crate::model::format_number(lo),
                    crate::model::format_number(hi)
                ),
            )
            .with_label("no RANGE")
            .with_note("jFuzzyLogic takes the universe so; fuzzylite takes -inf .. inf"),
        );
    }
}

/// Where a term is above 0, as jFuzzyLogic estimates it; `None` for a term whose
/// parameters are not plain numbers.
fn term_extent(t: &TermDef) -> Option<(f64, f64)> {
    fn num(e: &Expr) -> Option<f64> {
        match &e.kind {
            ExprKind::Number(v) => Some(*v),
            ExprKind::Neg(a) => num(a).map(|v| -v),
            // A jFuzzyLogic cosine's width, twice its half width.
            ExprKind::Binary(BinOp::Mul, a, b) => Some(num(a)? * num(b)?),
            _ => None,
        }
    }
    let mut p = Vec::new();
    let mut xs = Vec::new();
    for a in &t.args {
        match a {
            ShapeArg::Expr(e) => p.push(num(e)?),
            ShapeArg::Point(x, _, _) => xs.push(num(x)?),
        }
    }
    let shape = ShapeKind::from_name(&t.shape.name)?;
    let sig = |c: f64, g: f64| (c - 9.0 / g.abs(), c + 9.0 / g.abs());
    Some(match (shape, p.as_slice()) {
        (ShapeKind::Discrete, _) => (*xs.first()?, *xs.last()?),
        (ShapeKind::Triangle, [a, _, c]) => (*a, *c),
        (ShapeKind::Trapezoid, [a, _, _, d]) => (*a, *d),
        (ShapeKind::Gaussian, [m, s]) => (m - 4.0 * s, m + 4.0 * s),
        (ShapeKind::GaussianProduct, [m1, s1, m2, s2]) => (m1 - 4.0 * s1, m2 + 4.0 * s2),
        (ShapeKind::Bell, [c, w, s]) => {
            let r = 999f64.powf(1.0 / (2.0 * s)) * w;
            (c - r, c + r)
        }
        (ShapeKind::Sigmoid, [c, g]) => sig(*c, *g),
        (ShapeKind::SigmoidDifference, [l, r, f, rt]) => {
            let (a, b) = (sig(*l, *r), sig(*rt, *f));
            (a.0.min(b.0), a.1.max(b.1))
        }
        (ShapeKind::Constant, [k]) => (*k, *k),
        (ShapeKind::Cosine, [c, w]) => (c - w / 2.0, c + w / 2.0),
        (ShapeKind::Spike, [c, w]) => (c - w, c + w),
        (ShapeKind::Linear | ShapeKind::Function, _) => return None,
        (_, p) if !p.is_empty() => (
            p.iter().copied().fold(f64::INFINITY, f64::min),
            p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ),
        _ => return None,
    })
}

/// jFuzzyLogic's operators where a rule block names none (fuzzylite has none, and
/// evaluates no rule that needs them): the dual of the conjunction or disjunction given,
/// `minimum` and `maximum` where neither is, and `minimum` activation.
fn with_defaults(b: &mut RuleBlock) {
    const DUALS: &[(&str, &str)] = &[
        ("minimum", "maximum"),
        ("algebraic_product", "algebraic_sum"),
        ("bounded_difference", "bounded_sum"),
        ("drastic_product", "drastic_sum"),
        ("nilpotent_minimum", "nilpotent_maximum"),
        // jFuzzyLogic pairs its HAMACHER conjunction with its EINSTEIN disjunction.
        ("hamacher_product", "einstein_sum"),
        ("einstein_product", "einstein_sum"),
        ("hamacher_product", "hamacher_sum"),
    ];
    let named = |b: &RuleBlock, conj: bool| {
        b.options.iter().find_map(|o| match o {
            BlockOption::Conjunction(n) if conj && n.name != "none" => Some(n.name.clone()),
            BlockOption::Disjunction(n) if !conj && n.name != "none" => Some(n.name.clone()),
            _ => None,
        })
    };
    let (and, or) = (named(b, true), named(b, false));
    let and = and.unwrap_or_else(|| {
        let or = or.as_deref().unwrap_or("maximum");
        DUALS
            .iter()
            .find(|d| d.1 == or)
            .map_or("minimum", |d| d.0)
            .into()
    });
    let or = or.unwrap_or_else(|| {
        DUALS
            .iter()
            .find(|d| d.0 == and)
            .map_or("maximum", |d| d.1)
            .into()
    });
    for o in &mut b.options {
        match o {
            BlockOption::Conjunction(n) if n.name == "none" => n.name = and.clone(),
            BlockOption::Disjunction(n) if n.name == "none" => n.name = or.clone(),
            BlockOption::Implication(n) if n.name == "none" => n.name = "minimum".into(),
            _ => {}
        }
    }
}

fn empty_block() -> RuleBlock {
    let s = Span::new(FileId(0), 0, 0);
    RuleBlock {
        name: None,
        keyword: s,
        options: Vec::new(),
        rules: Vec::new(),
        span: s,
    }
}

fn num_expr(v: f64, span: Span) -> Expr {
    Expr {
        kind: ExprKind::Number(v),
        span,
    }
}

#[cfg(test)]
mod tests;
