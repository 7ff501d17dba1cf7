//! A piece of a source text with its byte offset: what the line-based readers (FLL, FIS,
//! FCL) cut their text into, so that every diagnostic they make points into the file.

use crate::diag::{Code, Diagnostic};
use crate::front::fz::ast::{Expr, ExprKind, Ident};
use crate::front::fz::is_ident;
use crate::source::{FileId, Span};

/// A piece of a source text and where it starts, in bytes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok<'a> {
    pub text: &'a str,
    pub at: usize,
}

impl<'a> Tok<'a> {
    /// Without white space at either end.
    pub fn trim(self) -> Tok<'a> {
        let lead = self.text.len() - self.text.trim_start().len();
        Tok {
            text: self.text.trim(),
            at: self.at + lead,
        }
    }

    /// The parts before and after the first `pat`.
    pub fn split_once(self, pat: &str) -> Option<(Tok<'a>, Tok<'a>)> {
        let i = self.text.find(pat)?;
        Some((
            Tok {
                text: &self.text[..i],
                at: self.at,
            },
            Tok {
                text: &self.text[i + pat.len()..],
                at: self.at + i + pat.len(),
            },
        ))
    }

    /// The words between white space.
    pub fn words(self) -> Vec<Tok<'a>> {
        let mut out = Vec::new();
        let mut start = None;
        for (i, c) in self.text.char_indices() {
            if c.is_whitespace() {
                if let Some(s) = start.take() {
                    out.push(Tok {
                        text: &self.text[s..i],
                        at: self.at + s,
                    });
                }
            } else if start.is_none() {
                start = Some(i);
            }
        }
        if let Some(s) = start {
            out.push(Tok {
                text: &self.text[s..],
                at: self.at + s,
            });
        }
        out
    }
}

/// What the line-based readers share: the file their pieces lie in and the diagnostics
/// they collect; from these, located errors, numbers, names and the names of operators.
pub(crate) trait Reading {
    fn file_id(&self) -> FileId;
    fn diags(&mut self) -> &mut Vec<Diagnostic>;

    fn span(&self, t: Tok<'_>) -> Span {
        Span::new(self.file_id(), t.at, t.at + t.text.len())
    }

    fn error(
        &mut self,
        code: Code,
        t: Tok<'_>,
        message: impl Into<String>,
        label: impl Into<String>,
    ) {
        let d = Diagnostic::new(code, self.span(t), message).with_label(label);
        self.diags().push(d);
    }

    /// A number, or an error and NaN.
    fn number(&mut self, t: Tok<'_>) -> Expr {
        let v = crate::fld::parse_number(t.text).unwrap_or_else(|| {
            self.error(
                Code::Syntax,
                t,
                format!("expected a number, found `{}`", t.text),
                "not a number",
            );
            f64::NAN
        });
        Expr {
            kind: ExprKind::Number(v),
            span: self.span(t),
        }
    }

    /// `name`, read from `t`, as a `.fz` name: an error if `.fz` cannot write it.
    fn name(&mut self, t: Tok<'_>, name: String, what: &str) -> Ident {
        if !is_ident(&name) {
            self.error(
                Code::Syntax,
                t,
                format!("the {what} name `{}` cannot be written in .fz", t.text),
                "a name is a letter or `_`, then letters, digits and `_`, and no keyword",
            );
        }
        Ident {
            name,
            span: self.span(t),
        }
    }

    /// A key no section of `format` has here; `known` are the ones it has.
    fn unknown_key(&mut self, format: &str, key: Tok<'_>, known: &[&str]) {
        let d = Diagnostic::new(
            Code::Syntax,
            self.span(key),
            format!("unknown {format} key `{}`", key.text),
        )
        .with_label("not a key of this section")
        .with_note(format!("the keys here: {}", known.join(", ")));
        self.diags().push(d);
    }

    /// An operator named by `value`: `found`, its `.fz` name, where the reader knows it;
    /// otherwise an error listing the `known` names (`not_a` labels it), read as `none`.
    fn operator_named<'n>(
        &mut self,
        value: Tok<'_>,
        found: Option<&str>,
        known: impl Iterator<Item = &'n str>,
        what: &str,
        not_a: &str,
    ) -> Ident {
        let span = self.span(value);
        let name = match found {
            Some(fz) => fz.to_string(),
            None => {
                let known: Vec<&str> = known.collect();
                let d = Diagnostic::new(
                    Code::UnknownOperator,
                    span,
                    format!("unknown {what} `{}`", value.text),
                )
                .with_label(not_a)
                .with_note(format!("the known names: {}", known.join(", ")));
                self.diags().push(d);
                "none".into()
            }
        };
        Ident { name, span }
    }
}

/// `name`, or `name_2`, `name_3`, … : the first that `taken` does not hold.
pub(crate) fn unique_name(name: &str, taken: &[String]) -> String {
    let mut n = name.to_string();
    let mut k = 1;
    while taken.contains(&n) {
        k += 1;
        n = format!("{name}_{k}");
    }
    n
}
