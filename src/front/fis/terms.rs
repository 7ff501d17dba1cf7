//! A FIS term, `MF1='name':'trimf',[a b c]`, in fuzzylite's parameter order.

use super::{Reader, Tok, FUZZYLITE_ONLY, SHAPES};
use crate::diag::{Code, Diagnostic};
use crate::front::fz::{self, ast::*};
use crate::front::tok::Reading;
use crate::model::{Params, ShapeKind};
use crate::source::Span;

impl<'a> Reader<'a> {
    /// `'name':'trimf',[a b c]`: the term's name when it has one, and the term when it
    /// has no error.
    /// `taken` are the names of the variable's earlier terms.
    pub(super) fn term(
        &mut self,
        value: Tok<'a>,
        taken: &[String],
    ) -> (Option<String>, Option<TermDef>) {
        let mut name = None;
        let term = self.term_def(value, taken, &mut name);
        (name, term)
    }

    fn term_def(
        &mut self,
        value: Tok<'a>,
        taken: &[String],
        named: &mut Option<String>,
    ) -> Option<TermDef> {
        let span = self.span(value);
        let expected = "expected `'NAME':'TYPE',[PARAMETERS]`";
        let Some((name, rest)) = value.split_once(":") else {
            self.error(Code::Syntax, value, expected, "no `:` after the name");
            return None;
        };
        let Some((class, params)) = rest.split_once(",") else {
            self.error(Code::Syntax, rest, expected, "no `,` after the type");
            return None;
        };
        let name = self.ident(Self::unquote(name.trim()), "term", taken);
        *named = Some(name.name.clone());
        let class = Self::unquote(class.trim());
        let entry = SHAPES
            .iter()
            .find(|e| e.0 == class.text)
            .map(|e| (e.1, e.2));
        // MATLAB ignores the parameters past its own functions'; fuzzylite reads one
        // more as the height, of every function in a file it wrote.
        let extra_is_height =
            self.by_fuzzylite || entry.is_none() || FUZZYLITE_ONLY.contains(&class.text);
        // fuzzylite also takes its own class names (`'Triangle'`).
        let entry = entry.or_else(|| ShapeKind::from_fll_name(class.text).map(|k| (k, &[][..])));
        let Some((shape, order)) = entry else {
            let known: Vec<&str> = SHAPES.iter().map(|e| e.0).collect();
            let d = Diagnostic::new(
                Code::UnknownShape,
                self.span(class),
                format!("unknown membership function `{}`", class.text),
            )
            .with_label("not a FIS membership function")
            .with_note(format!("the known types: {}", known.join(", ")));
            self.diags.push(d);
            return None;
        };
        let inner = self.bracketed(params.trim(), "the parameters")?;
        let shape_ident = Ident {
            name: shape.name().to_string(),
            span: self.span(class),
        };
        let mut words = inner.words();
        // MATLAB's order to fuzzylite's; with too few parameters, as written (the
        // checker counts them).
        if !order.is_empty() && words.len() >= order.len() {
            let reordered: Vec<Tok<'a>> = order.iter().map(|i| words[*i]).collect();
            words.splice(..order.len(), reordered);
        }
        let args_span = self.span(inner.trim());
        let mut height = None;
        let mut args = Vec::new();
        match shape.params() {
            Params::Fixed(names) => {
                let n = names.len();
                for p in words.iter().take(n) {
                    args.push(ShapeArg::Expr(self.value(*p)));
                }
                if words.len() > n && !extra_is_height {
                    let (first, last) = (words[n], words[words.len() - 1]);
                    let d = Diagnostic::new(
                        Code::IgnoredParameters,
                        Span::new(self.file, first.at, last.at + last.text.len()),
                        format!(
                            "`{}` takes {n} parameters; MATLAB ignores the {} after them",
                            class.text,
                            match words.len() - n {
                                1 => "one".to_string(),
                                k => k.to_string(),
                            }
                        ),
                    )
                    .with_label("ignored");
                    self.warnings.push(d);
                } else if words.len() > n {
                    height = Some(self.value(words[n]));
                }
                if words.len() > n + 1 && extra_is_height {
                    self.error(
                        Code::ParameterCount,
                        words[n + 1],
                        format!(
                            "`{}` takes {n} parameters and a height, found {}",
                            class.text,
                            words.len()
                        ),
                        "one too many",
                    );
                }
            }
            Params::Points => {
                for pair in words.chunks(2) {
                    match pair {
                        [x, y] => {
                            let s = Span::new(self.file, x.at, y.at + y.text.len());
                            args.push(ShapeArg::Point(self.value(*x), self.value(*y), s));
                        }
                        [h] => height = Some(self.value(*h)),
                        _ => {}
                    }
                }
            }
            Params::Coefficients => {
                for p in &words {
                    args.push(ShapeArg::Expr(self.value(*p)));
                }
            }
            Params::Formula => {
                if inner.text.trim().is_empty() {
                    self.error(
                        Code::Syntax,
                        value,
                        "a function term needs a formula",
                        "no formula",
                    );
                    return None;
                }
                match fz::parse_expr(self.file, inner.at, inner.text) {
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
}
