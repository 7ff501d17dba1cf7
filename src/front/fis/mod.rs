//! MATLAB's FIS text format (version 2.0, and what Octave's fuzzy-logic-toolkit and
//! fuzzylite write) read into our AST with spans into the FIS text, so that a malformed
//! file gets located diagnostics as a `.fz` file does.
//!
//! A file is sections: `[System]` (the name, type and operators), `[Input1]` …,
//! `[Output1]` … (a name, a range, and `MF1='name':'trimf',[a b c]` terms), and
//! `[Rules]`, one rule a line: `1 -2, 3 (0.5) : 1` gives a term index per input (0: not
//! used, negative: `not`, a fraction: a hedge), a term index per output after the comma,
//! the weight in parentheses, and the connective (1 `and`, 2 `or`).
//!
//! The file is read as MATLAB reads it ([`DIALECT`] is the one place that says so):
//! every imported file carries `profile matlab` and its weights whole; MATLAB's
//! parameter orders become fuzzylite's (`gaussmf [sigma c]` is `gaussian(c, sigma)`),
//! and an operator the file does not name is `none`.

use crate::diag::{Code, Diagnostic};
use crate::front::fz::ast::*;
use crate::front::fz::is_ident;
use crate::front::tok::{Reading, Tok};
use crate::model::ShapeKind;
use crate::source::{FileId, Span};

mod rules;
mod terms;

/// How a FIS file's meaning is read where readers differ.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Dialect {
    /// The profile every imported file carries.
    pub profile: &'static str,
    /// Rule weights rounded to this many decimals (fuzzylite 6.0 writes the weight
    /// into its rule text with 3), or kept whole.
    pub weight_decimals: Option<usize>,
    /// Whether `NumInputs`, `NumOutputs`, `NumRules` and `NumMFs` must match what
    /// follows (fuzzylite ignores them).
    pub counts_checked: bool,
}

/// The dialect `.fis` files are read in: MATLAB's (`profile matlab`, weights whole),
/// with fuzzylite's tolerance of counts that do not match what follows. `--profile
/// fuzzylite6` evaluates a file as fuzzylite does.
pub(crate) const DIALECT: Dialect = Dialect {
    profile: "matlab",
    weight_decimals: None,
    counts_checked: false,
};

/// MATLAB's membership functions, their shapes, and where each of fuzzylite's
/// parameters comes from in MATLAB's order (`[1, 0]`: the second, then the first).
const SHAPES: &[(&str, ShapeKind, &[usize])] = &[
    ("trimf", ShapeKind::Triangle, &[]),
    ("trapmf", ShapeKind::Trapezoid, &[]),
    ("gaussmf", ShapeKind::Gaussian, &[1, 0]),
    ("gauss2mf", ShapeKind::GaussianProduct, &[1, 0, 3, 2]),
    ("gbellmf", ShapeKind::Bell, &[2, 0, 1]),
    ("sigmf", ShapeKind::Sigmoid, &[1, 0]),
    ("dsigmf", ShapeKind::SigmoidDifference, &[1, 0, 2, 3]),
    ("psigmf", ShapeKind::SigmoidProduct, &[1, 0, 2, 3]),
    ("zmf", ShapeKind::ZShape, &[]),
    ("smf", ShapeKind::SShape, &[]),
    ("pimf", ShapeKind::PiShape, &[]),
    ("constant", ShapeKind::Constant, &[]),
    ("linear", ShapeKind::Linear, &[]),
    // fuzzylite's own names for its other shapes.
    ("rampmf", ShapeKind::Ramp, &[]),
    // MATLAB's linear saturations (R2022a on): `linsmf [a b]` rises from a to b, and
    // `linzmf [a b]` falls from a to b, the ramp from b to a. After `rampmf`, so that
    // the writer keeps writing ramps as `rampmf`.
    ("linsmf", ShapeKind::Ramp, &[]),
    ("linzmf", ShapeKind::Ramp, &[1, 0]),
    ("rectmf", ShapeKind::Rectangle, &[]),
    ("concavemf", ShapeKind::Concave, &[]),
    ("cosinemf", ShapeKind::Cosine, &[]),
    ("spikemf", ShapeKind::Spike, &[]),
    ("binarymf", ShapeKind::Binary, &[]),
    ("discretemf", ShapeKind::Discrete, &[]),
    ("function", ShapeKind::Function, &[]),
];

/// The names in [`SHAPES`] that only fuzzylite writes: a parameter past their own is a
/// height, as fuzzylite reads it, where MATLAB ignores one past its functions' own.
const FUZZYLITE_ONLY: &[&str] = &[
    "rampmf",
    "rectmf",
    "concavemf",
    "cosinemf",
    "spikemf",
    "binarymf",
    "discretemf",
    "function",
];

/// The shape a FIS name (`gaussmf`) stands for and its parameter order: what a `.fz`
/// writer coming from MATLAB is told to write instead. Only MATLAB's own names: `constant`,
/// `linear` and `function` are `.fz` names too.
pub(crate) fn matlab_shape(name: &str) -> Option<(ShapeKind, &'static [usize])> {
    SHAPES
        .iter()
        .filter(|e| e.0.ends_with("mf"))
        .find(|e| e.0.eq_ignore_ascii_case(name))
        .map(|e| (e.1, e.2))
}

/// The FIS name of `shape` and its parameter order, for the writer.
pub(crate) fn shape_entry(shape: ShapeKind) -> Option<(&'static str, &'static [usize])> {
    SHAPES.iter().find(|e| e.1 == shape).map(|e| (e.0, e.2))
}

/// FIS t-norm names and their `.fz` names.
pub const TNORMS: &[(&str, &str)] = &[
    ("min", "minimum"),
    ("prod", "algebraic_product"),
    ("bounded_difference", "bounded_difference"),
    ("drastic_product", "drastic_product"),
    ("einstein_product", "einstein_product"),
    ("hamacher_product", "hamacher_product"),
    ("nilpotent_minimum", "nilpotent_minimum"),
];

/// FIS s-norm names and their `.fz` names.
pub const SNORMS: &[(&str, &str)] = &[
    ("max", "maximum"),
    ("probor", "algebraic_sum"),
    ("sum", "unbounded_sum"),
    ("bounded_sum", "bounded_sum"),
    ("drastic_sum", "drastic_sum"),
    ("einstein_sum", "einstein_sum"),
    ("hamacher_sum", "hamacher_sum"),
    ("nilpotent_maximum", "nilpotent_maximum"),
    ("normalized_sum", "normalized_sum"),
];

/// FIS defuzzification methods and their `.fz` names.
pub(crate) const DEFUZZIFIERS: &[(&str, &str)] = &[
    ("centroid", "centroid"),
    ("bisector", "bisector"),
    ("mom", "mean_of_maximum"),
    ("som", "smallest_of_maximum"),
    ("lom", "largest_of_maximum"),
    ("wtaver", "weighted_average"),
    ("wtsum", "weighted_sum"),
];

/// The hedges a rule index's fraction stands for, as fuzzylite writes them.
pub(crate) const HEDGE_CODES: &[(f64, &[Hedge])] = &[
    (0.01, &[Hedge::Seldom]),
    (0.05, &[Hedge::Somewhat]),
    (0.2, &[Hedge::Very]),
    (0.3, &[Hedge::Extremely]),
    (0.4, &[Hedge::Very, Hedge::Very]),
    (0.99, &[Hedge::Any]),
];

/// A `[Input1]` or `[Output1]` section as read.
struct Var<'a> {
    role: VarRole,
    header: Tok<'a>,
    name: Option<Ident>,
    universe: Option<Universe>,
    num_mfs: Option<(usize, Tok<'a>)>,
    /// Every term's name, those whose definition has an error too (so that rules
    /// naming them are not reported a second time).
    term_names: Vec<String>,
    terms: Vec<TermDef>,
    options: Vec<VarOption>,
}

/// The `[System]` section's values.
#[derive(Default)]
struct System<'a> {
    name: Option<Tok<'a>>,
    and: Option<Tok<'a>>,
    or: Option<Tok<'a>>,
    imp: Option<Tok<'a>>,
    agg: Option<Tok<'a>>,
    defuzz: Option<Tok<'a>>,
    num_inputs: Option<(usize, Tok<'a>)>,
    num_outputs: Option<(usize, Tok<'a>)>,
    num_rules: Option<(usize, Tok<'a>)>,
}

enum Section<'a> {
    None,
    System,
    Var(Box<Var<'a>>),
    Rules,
}

struct Reader<'a> {
    file: FileId,
    diags: Vec<Diagnostic>,
    /// What the file is read with, warned of (a rule that uses no input).
    warnings: Vec<Diagnostic>,
    system: System<'a>,
    system_seen: bool,
    vars: Vec<Var<'a>>,
    rules: Vec<Tok<'a>>,
    rules_header: Option<Tok<'a>>,
    /// The file says fuzzylite or fzc wrote it (`#Code automatically generated with
    /// fuzzylite`, `% Exported from x.fz by fzc.`): a number past a function's own
    /// parameters is its height, as both write it.
    by_fuzzylite: bool,
}

/// Parses FIS text into a `.fz` AST (an `engine` with the dialect's profile).
pub fn parse(file: FileId, text: &str) -> Result<File, Vec<Diagnostic>> {
    let mut r = Reader {
        file,
        diags: Vec::new(),
        warnings: Vec::new(),
        system: System::default(),
        system_seen: false,
        vars: Vec::new(),
        rules: Vec::new(),
        rules_header: None,
        by_fuzzylite: false,
    };
    r.sections(text);
    let f = r.file();
    if r.diags.is_empty() {
        Ok(f)
    } else {
        Err(r.diags)
    }
}

/// A FIS name as `.fz` can write it: letters (of any script), digits and `_` kept, `.`
/// made `_`, the rest dropped as fuzzylite drops them (`'Low Risk'` is `LowRisk`); then
/// `_` before a name that starts with a digit or is a reserved word, and `unnamed` for
/// nothing left.
pub(crate) fn valid_name(name: &str) -> String {
    let mut n: String = name
        .chars()
        .filter_map(|c| match c {
            '.' => Some('_'),
            c if crate::front::fz::is_name_char(c) => Some(c),
            _ => None,
        })
        .collect();
    if n.is_empty() {
        return "unnamed".into();
    }
    if !is_ident(&n) {
        n.insert(0, '_');
    }
    n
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
    fn sections(&mut self, src: &'a str) {
        let mut section = Section::None;
        let mut offset = 0;
        for raw in src.split_inclusive('\n') {
            let mut at = offset;
            offset += raw.len();
            let mut raw = raw;
            // A byte-order mark before the first line is no text (as in `.fz`).
            if at == 0 {
                if let Some(rest) = raw.strip_prefix('\u{feff}') {
                    raw = rest;
                    at += '\u{feff}'.len_utf8();
                }
            }
            let line = Tok { text: raw, at }.trim();
            // MATLAB comments with `%`, Octave and fuzzylite with `#`.
            if line.text.is_empty() || line.text.starts_with(['%', '#']) {
                self.by_fuzzylite |= !self.system_seen
                    && (line.text.contains("generated with fuzzylite")
                        || line.text.starts_with("% Exported from")
                            && line.text.ends_with("by fzc."));
                continue;
            }
            if line.text.starts_with('[') {
                self.close(&mut section);
                section = self.header(line);
                continue;
            }
            match &mut section {
                Section::Rules => self.rules.push(line),
                Section::None => self.error(
                    Code::Syntax,
                    line,
                    "expected a section such as `[System]` first",
                    "outside a section",
                ),
                _ => {
                    let Some((key, value)) = line.split_once("=") else {
                        self.error(
                            Code::Syntax,
                            line,
                            "expected `Key=value`",
                            "no `=` on this line",
                        );
                        continue;
                    };
                    let (key, value) = (key.trim(), value.trim());
                    match &mut section {
                        Section::System => self.system_key(key, value),
                        Section::Var(v) => self.var_key(v, key, value),
                        Section::None | Section::Rules => {}
                    }
                }
            }
        }
        self.close(&mut section);
    }

    fn close(&mut self, section: &mut Section<'a>) {
        if let Section::Var(v) = std::mem::replace(section, Section::None) {
            self.vars.push(*v);
        }
    }

    fn header(&mut self, line: Tok<'a>) -> Section<'a> {
        let Some(inner) = line
            .text
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
        else {
            self.error(
                Code::Syntax,
                line,
                "expected `]` at the end of the section header",
                "unclosed header",
            );
            return Section::None;
        };
        let numbered = |prefix: &str| -> Option<usize> {
            inner.strip_prefix(prefix).and_then(|n| n.parse().ok())
        };
        if inner == "System" {
            if self.system_seen {
                self.error(
                    Code::Duplicate,
                    line,
                    "`[System]` is given twice",
                    "second `[System]`",
                );
            }
            self.system_seen = true;
            Section::System
        } else if inner == "Rules" {
            if self.rules_header.is_some() {
                self.error(
                    Code::Duplicate,
                    line,
                    "`[Rules]` is given twice",
                    "second `[Rules]`",
                );
            }
            self.rules_header = Some(line);
            Section::Rules
        } else if let Some((role, n)) = numbered("Input")
            .map(|n| (VarRole::Input, n))
            .or_else(|| numbered("Output").map(|n| (VarRole::Output, n)))
        {
            let before = self.vars.iter().filter(|v| v.role == role).count();
            if n != before + 1 {
                self.error(
                    Code::FisCount,
                    line,
                    format!(
                        "expected `[{}{}]` here: sections are numbered from 1 in order",
                        if role == VarRole::Input {
                            "Input"
                        } else {
                            "Output"
                        },
                        before + 1
                    ),
                    "out of order",
                );
            }
            Section::Var(Box::new(Var {
                role,
                header: line,
                name: None,
                universe: None,
                num_mfs: None,
                term_names: Vec::new(),
                terms: Vec::new(),
                options: Vec::new(),
            }))
        } else {
            self.error(
                Code::Syntax,
                line,
                format!("unknown section `{}`", line.text),
                "expected [System], [InputN], [OutputN] or [Rules]",
            );
            Section::None
        }
    }

    /// A quoted string's contents (`'mamdani'`), or the text as it is.
    fn unquote(t: Tok<'a>) -> Tok<'a> {
        match t.text.strip_prefix('\'').and_then(|s| s.strip_suffix('\'')) {
            Some(inner) => Tok {
                text: inner,
                at: t.at + 1,
            },
            None => t,
        }
    }

    fn count(&mut self, value: Tok<'a>) -> Option<(usize, Tok<'a>)> {
        match value.text.parse::<usize>() {
            Ok(n) => Some((n, value)),
            Err(_) => {
                self.error(
                    Code::Syntax,
                    value,
                    format!("expected a count, found `{}`", value.text),
                    "not a whole number",
                );
                None
            }
        }
    }

    fn system_key(&mut self, key: Tok<'a>, value: Tok<'a>) {
        let s = Self::unquote(value);
        match key.text {
            "Name" => self.system.name = Some(s),
            // The type decides nothing the methods do not: fuzzylite reads `mamdani`,
            // `sugeno`, `tsukamoto` and `hybrid` files alike.
            "Type" | "Version" | "NumMFs" => {}
            // Newer MATLAB releases write it; it changes nothing in the file's meaning.
            "DisableStructuralChecks" => {}
            "NumInputs" => self.system.num_inputs = self.count(value),
            "NumOutputs" => self.system.num_outputs = self.count(value),
            "NumRules" => self.system.num_rules = self.count(value),
            "AndMethod" => self.system.and = Some(s),
            "OrMethod" => self.system.or = Some(s),
            "ImpMethod" => self.system.imp = Some(s),
            "AggMethod" => self.system.agg = Some(s),
            "DefuzzMethod" => self.system.defuzz = Some(s),
            _ => self.unknown_key("FIS", key, SYSTEM_KEYS),
        }
    }

    /// `0` or `1`, as fuzzylite writes flags.
    fn flag(&mut self, t: Tok<'_>) -> bool {
        match t.text {
            "1" => true,
            "0" => false,
            _ => {
                self.error(
                    Code::Syntax,
                    t,
                    format!("expected 0 or 1, found `{}`", t.text),
                    "not a flag",
                );
                false
            }
        }
    }

    /// A name as `.fz` writes it ([`valid_name`]), unique among `taken`: MATLAB names a
    /// variable and a term by its number, so any name reads the same. A warning says
    /// when the name read is not the name written.
    fn ident(&mut self, t: Tok<'_>, what: &str, taken: &[String]) -> Ident {
        let valid = valid_name(t.text);
        let name = crate::front::tok::unique_name(&valid, taken);
        if name != t.text {
            let why = if name != valid {
                format!("an earlier {what} has that name")
            } else {
                ".fz names are letters, digits and `_`, and no keyword".into()
            };
            self.warnings.push(
                Diagnostic::new(
                    Code::Renamed,
                    self.span(t),
                    format!("the {what} `{}` is read as `{name}`", t.text),
                )
                .with_label(why)
                .with_note(if what == "variable" {
                    format!("`--input`, `--data` headers and exports name it `{name}`")
                } else {
                    format!("exports name it `{name}`")
                }),
            );
        }
        // `valid_name` gives a name `.fz` writes: no check is left to make.
        Ident {
            name,
            span: self.span(t),
        }
    }

    /// A number, or a constant expression such as `-pi/4`, which MATLAB reads (it
    /// evaluates a bracket's text as MATLAB code) and the checker evaluates.
    fn value(&mut self, t: Tok<'_>) -> Expr {
        if crate::fld::parse_number(t.text).is_none() {
            if let Ok(e) = crate::front::fz::parse_expr(self.file, t.at, t.text) {
                return e;
            }
        }
        self.number(t)
    }

    /// `[lo hi]`: the contents between the brackets, or an error.
    fn bracketed(&mut self, value: Tok<'a>, what: &str) -> Option<Tok<'a>> {
        let inner = value
            .text
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'));
        match inner {
            Some(text) => Some(Tok {
                text,
                at: value.at + 1,
            }),
            None => {
                self.error(
                    Code::Syntax,
                    value,
                    format!("expected {what} in brackets: `[...]`"),
                    "no brackets",
                );
                None
            }
        }
    }

    fn var_key(&mut self, v: &mut Var<'a>, key: Tok<'a>, value: Tok<'a>) {
        let output = v.role == VarRole::Output;
        let span = self.span(value);
        match key.text {
            "Name" => {
                let taken: Vec<String> = self
                    .vars
                    .iter()
                    .filter_map(|v| v.name.as_ref().map(|n| n.name.clone()))
                    .collect();
                v.name = Some(self.ident(Self::unquote(value), "variable", &taken));
            }
            "Range" => {
                let Some(inner) = self.bracketed(value, "the range") else {
                    return;
                };
                let w = inner.words();
                if w.len() != 2 {
                    self.error(
                        Code::Syntax,
                        value,
                        "expected `Range=[MIN MAX]`",
                        "two numbers",
                    );
                    return;
                }
                v.universe = Some(Universe {
                    lo: self.value(w[0]),
                    hi: self.value(w[1]),
                    span,
                });
            }
            "NumMFs" => v.num_mfs = self.count(value),
            "Enabled" => {
                if !self.flag(value) {
                    v.options.push(VarOption::Enabled(false, span));
                }
            }
            // fuzzylite reads `LockRange` in an output's section only.
            "LockRange" if output => {
                if self.flag(value) {
                    v.options.push(VarOption::LockRange(span));
                }
            }
            "Default" if output => {
                let e = self.number(value);
                v.options.push(VarOption::Default(e));
            }
            "LockPrevious" | "LockValid" if output => {
                if self.flag(value) {
                    v.options.push(VarOption::LockPrevious(span));
                }
            }
            k if k.starts_with("MF") => {
                // MATLAB reads the terms in the order written, whatever their numbers.
                let n = v.term_names.len() + 1;
                if k[2..].parse::<usize>().ok() != Some(n) {
                    let d = Diagnostic::new(
                        Code::TermNumber,
                        self.span(key),
                        format!(
                            "`{}` is read as `MF{n}`, the term's place in order",
                            key.text
                        ),
                    )
                    .with_label("out of order")
                    .with_note("rules name a term by its place among the terms");
                    self.warnings.push(d);
                }
                let (name, term) = self.term(value, &v.term_names);
                v.term_names.extend(name);
                v.terms.extend(term);
            }
            _ => self.unknown_key("FIS", key, if output { OUTPUT_KEYS } else { INPUT_KEYS }),
        }
    }

    /// An operator's FIS name to its `.fz` name; `none` when the file names none.
    fn operator(
        &mut self,
        value: Option<Tok<'_>>,
        names: &[(&str, &str)],
        at: Span,
        what: &str,
    ) -> Ident {
        let Some(value) = value.filter(|v| !v.text.trim().is_empty()) else {
            return Ident {
                name: "none".into(),
                span: at,
            };
        };
        // fuzzylite also takes the other names it knows: ours are its own in snake case.
        let found = names
            .iter()
            .find(|(fis, fz)| *fis == value.text || *fz == value.text)
            .map(|(_, fz)| *fz);
        self.operator_named(
            value,
            found,
            names.iter().map(|(f, _)| *f),
            what,
            "not a FIS method name",
        )
    }

    fn file(&mut self) -> File {
        let start = Span::new(self.file, 0, 0);
        if !self.system_seen {
            self.diags.push(
                Diagnostic::new(Code::Syntax, start, "expected a `[System]` section")
                    .with_label("the file has none"),
            );
        }
        // The engine's name is only a name: what `.fz` cannot write becomes `_`.
        let name = match self.system.name {
            Some(t) => {
                let mut n: String = t
                    .text
                    .chars()
                    .map(|c| {
                        if crate::front::fz::is_name_char(c) {
                            c
                        } else {
                            '_'
                        }
                    })
                    .collect();
                if !is_ident(&n) {
                    n.insert(0, '_');
                }
                if !is_ident(&n) {
                    n = "imported".into();
                }
                Ident {
                    name: n,
                    span: self.span(t),
                }
            }
            None => Ident {
                name: "imported".into(),
                span: start,
            },
        };
        let mut items = vec![Item::Profile(Ident {
            name: DIALECT.profile.into(),
            span: start,
        })];
        let counts = [
            (
                self.system.num_inputs,
                VarRole::Input,
                "NumInputs",
                "[Input",
            ),
            (
                self.system.num_outputs,
                VarRole::Output,
                "NumOutputs",
                "[Output",
            ),
        ];
        for (count, role, key, section) in counts {
            let found = self.vars.iter().filter(|v| v.role == role).count();
            if let Some((n, t)) = count.filter(|_| DIALECT.counts_checked) {
                if n != found {
                    self.error(
                        Code::FisCount,
                        t,
                        format!("{key}={n}, but the file has {found} `{section}N]` sections"),
                        "does not match the sections",
                    );
                }
            }
        }
        let agg_at = self.system.agg.map(|t| self.span(t)).unwrap_or(start);
        let vars = std::mem::take(&mut self.vars);
        let mut inputs = Vec::new();
        let mut outputs = Vec::new();
        for v in &vars {
            if let Some((n, t)) = v.num_mfs.filter(|_| DIALECT.counts_checked) {
                if n != v.terms.len() {
                    self.error(
                        Code::FisCount,
                        t,
                        format!("NumMFs={n}, but the section has {} terms", v.terms.len()),
                        "does not match the terms",
                    );
                }
            }
            let header = self.span(v.header);
            let name = v.name.clone().unwrap_or_else(|| {
                self.diags.push(
                    Diagnostic::new(Code::Syntax, header, "this section has no `Name=`")
                        .with_label("a variable needs a name"),
                );
                Ident {
                    name: "unnamed".into(),
                    span: header,
                }
            });
            let universe = v.universe.clone().unwrap_or_else(|| {
                self.diags.push(
                    Diagnostic::new(
                        Code::Syntax,
                        header,
                        "this section has no `Range=[MIN MAX]`",
                    )
                    .with_label("a variable needs a range"),
                );
                Universe {
                    lo: num_expr(f64::NEG_INFINITY, header),
                    hi: num_expr(f64::INFINITY, header),
                    span: header,
                }
            });
            let mut options = v.options.clone();
            if v.role == VarRole::Output {
                let agg = self.operator(self.system.agg, SNORMS, agg_at, "aggregation");
                let defuzz_at = self.system.defuzz.map(|t| self.span(t)).unwrap_or(start);
                let d = self.operator(
                    self.system.defuzz,
                    DEFUZZIFIERS,
                    defuzz_at,
                    "defuzzification method",
                );
                options.insert(0, VarOption::Aggregate(agg));
                options.insert(
                    1,
                    VarOption::Defuzzify {
                        span: d.span,
                        name: d,
                        args: Vec::new(),
                    },
                );
            }
            let decl = VarDecl {
                role: v.role,
                memory: None,
                names: vec![name.clone()],
                universe,
                unit: None,
                terms: v.terms.clone(),
                options,
                span: header,
            };
            match v.role {
                VarRole::Input => inputs.push((name, v.term_names.clone())),
                VarRole::Output => outputs.push((name, v.term_names.clone())),
            }
            items.push(Item::Variable(Box::new(decl)));
        }
        let block_at = self.rules_header.map(|t| self.span(t)).unwrap_or(start);
        let and = self.operator(self.system.and, TNORMS, block_at, "conjunction");
        let or = self.operator(self.system.or, SNORMS, block_at, "disjunction");
        let imp = self.operator(self.system.imp, TNORMS, block_at, "implication");
        let mut block = RuleBlock {
            name: None,
            keyword: block_at,
            options: vec![
                BlockOption::Conjunction(and),
                BlockOption::Disjunction(or),
                BlockOption::Implication(imp),
            ],
            rules: Vec::new(),
            span: block_at,
        };
        let lines = std::mem::take(&mut self.rules);
        if let Some((n, t)) = self.system.num_rules.filter(|_| DIALECT.counts_checked) {
            if n != lines.len() {
                self.error(
                    Code::FisCount,
                    t,
                    format!("NumRules={n}, but `[Rules]` has {} rules", lines.len()),
                    "does not match the rules",
                );
            }
        }
        for line in lines {
            if let Some(r) = self.rule(line, &inputs, &outputs) {
                block.rules.push(RuleItem::Rule(r));
            }
        }
        items.push(Item::Rules(block));
        File {
            kind: FileKind::Engine,
            kind_span: start,
            name,
            items,
            warnings: std::mem::take(&mut self.warnings),
        }
    }
}

const SYSTEM_KEYS: &[&str] = &[
    "Name",
    "Type",
    "Version",
    "NumInputs",
    "NumOutputs",
    "NumRules",
    "AndMethod",
    "OrMethod",
    "ImpMethod",
    "AggMethod",
    "DefuzzMethod",
    "DisableStructuralChecks",
];
const INPUT_KEYS: &[&str] = &["Name", "Range", "NumMFs", "MF1…", "Enabled"];
const OUTPUT_KEYS: &[&str] = &[
    "Name",
    "Range",
    "NumMFs",
    "MF1…",
    "Enabled",
    "LockRange",
    "Default",
    "LockPrevious",
];

fn num_expr(v: f64, span: Span) -> Expr {
    Expr {
        kind: ExprKind::Number(v),
        span,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_read_as_fz_writes_them() {
        for (fis, fz) in [
            ("Low Risk", "LowRisk"),
            ("Скорость вращения", "Скоростьвращения"),
            ("Почти -2", "Почти2"),
            ("v.1", "v_1"),
            ("2nd", "_2nd"),
            ("if", "_if"),
            ("Flow m³/s", "Flowms"),
            ("%%", "unnamed"),
            ("e\u{301}", "e\u{301}"),
        ] {
            assert_eq!(valid_name(fis), fz, "{fis}");
            assert!(is_ident(&valid_name(fis)), "{fis}");
        }
    }
}
