//! An FCL term: fuzzylite's class and parameters, one of jFuzzyLogic's, points or a
//! number.

use super::{Reader, Tok, JFUZZY};
use crate::diag::{Code, Diagnostic};
use crate::front::fz::ast::*;
use crate::front::tok::Reading;
use crate::model::ShapeKind;
use crate::source::Span;

impl Reader<'_> {
    /// `TERM name := DEFINITION;`
    pub(super) fn term(&mut self, line: Tok<'_>) -> Option<TermDef> {
        let span = self.span(line);
        let Some((head, def)) = line.split_once(":=") else {
            self.error(
                Code::Syntax,
                line,
                "expected `TERM NAME := DEFINITION;`",
                "no `:=`",
            );
            return None;
        };
        let name_tok = head.words().get(1).copied()?;
        let name = self.ident(name_tok, "term");
        let def = def.trim();
        let words = def.words();
        let Some(first) = words.first().copied() else {
            self.error(
                Code::Syntax,
                line,
                "the term has no definition",
                "nothing after `:=`",
            );
            return None;
        };
        let range = |t: Tok<'_>| t.at..t.at + t.text.len();
        if first.text.starts_with('(') {
            return self.points(name, span, def);
        }
        if words.len() == 1 && crate::fld::parse_number(first.text).is_some() {
            return self.built(
                name,
                span,
                ShapeKind::Constant,
                range(first),
                &[range(first)],
            );
        }
        // jFuzzyLogic's `COSINE net_max offset` (fuzzylite writes its class `Cosine
        // centre width`): fuzzylite's cosine of centre `offset`, width twice `net_max`.
        if first.text.eq_ignore_ascii_case("cosine") && first.text != "Cosine" && words.len() == 3 {
            let mut t = self.built(
                name,
                span,
                ShapeKind::Cosine,
                range(first),
                &[range(words[2]), range(words[1])],
            )?;
            if let Some(ShapeArg::Expr(w)) = t.args.get_mut(1) {
                let span = w.span;
                let two = Expr {
                    kind: ExprKind::Number(2.0),
                    span,
                };
                let inner = std::mem::replace(w, two.clone());
                *w = Expr {
                    kind: ExprKind::Binary(BinOp::Mul, Box::new(two), Box::new(inner)),
                    span,
                };
            }
            return Some(t);
        }
        // fuzzylite's class names, in any case (jFuzzyLogic writes `FUNCTION`).
        let fll = ShapeKind::ALL
            .iter()
            .copied()
            .find(|k| k.fll_name().eq_ignore_ascii_case(first.text));
        let (shape, order): (ShapeKind, &[usize]) = match fll {
            Some(k) => (k, &[]),
            None => match JFUZZY.iter().find(|e| e.0.eq_ignore_ascii_case(first.text)) {
                Some(e) => (e.1, e.2),
                None => {
                    let known: Vec<&str> = ShapeKind::ALL
                        .iter()
                        .map(|k| k.fll_name())
                        .chain(JFUZZY.iter().map(|e| e.0))
                        .collect();
                    let d = Diagnostic::new(
                        Code::UnknownShape,
                        self.span(first),
                        format!("unknown membership function `{}`", first.text),
                    )
                    .with_label("not a term class")
                    .with_note(format!("the known classes: {}", known.join(", ")));
                    self.diags.push(d);
                    return None;
                }
            },
        };
        let mut params: Vec<std::ops::Range<usize>> =
            words[1..].iter().map(|w| range(*w)).collect();
        if !order.is_empty() && params.len() >= order.len() {
            let reordered: Vec<_> = order.iter().map(|i| params[*i].clone()).collect();
            params.splice(..order.len(), reordered);
        }
        self.built(name, span, shape, range(first), &params)
    }

    fn built(
        &mut self,
        name: Ident,
        span: Span,
        shape: ShapeKind,
        class: std::ops::Range<usize>,
        params: &[std::ops::Range<usize>],
    ) -> Option<TermDef> {
        match crate::front::fll::term_of(self.file, self.src, name, span, shape, class, params) {
            Ok(t) => Some(t),
            Err(d) => {
                self.diags.extend(d);
                None
            }
        }
    }

    /// `(x, y) (x, y) …`: a discrete term.
    fn points(&mut self, name: Ident, span: Span, def: Tok<'_>) -> Option<TermDef> {
        let mut args = Vec::new();
        let mut rest = def;
        loop {
            rest = rest.trim();
            if rest.text.is_empty() {
                break;
            }
            let Some(inner) = rest.text.strip_prefix('(').and_then(|s| s.split_once(')')) else {
                self.error(
                    Code::Syntax,
                    rest,
                    "expected a point `(x, y)`",
                    "not a point",
                );
                return None;
            };
            let body = Tok {
                text: inner.0,
                at: rest.at + 1,
            };
            let Some((x, y)) = body.split_once(",") else {
                self.error(
                    Code::Syntax,
                    body,
                    "expected a point `(x, y)`",
                    "no `,` in the point",
                );
                return None;
            };
            let s = Span::new(self.file, rest.at, rest.at + inner.0.len() + 2);
            args.push(ShapeArg::Point(
                self.number(x.trim()),
                self.number(y.trim()),
                s,
            ));
            rest = Tok {
                text: inner.1,
                at: rest.at + inner.0.len() + 2,
            };
        }
        Some(TermDef {
            name,
            shape: Ident {
                name: ShapeKind::Discrete.name().into(),
                span: self.span(def),
            },
            args,
            args_span: self.span(def),
            height: None,
            span,
        })
    }
}
