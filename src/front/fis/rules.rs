//! The `[Rules]` lines of a FIS file: term indices to propositions and conclusions.

use super::{Reader, Tok, DIALECT, HEDGE_CODES};
use crate::diag::{Code, Diagnostic};
use crate::front::fz::ast::*;
use crate::front::tok::Reading;

impl<'a> Reader<'a> {
    /// `1 -2, 3 (0.5) : 1`
    pub(super) fn rule(
        &mut self,
        line: Tok<'a>,
        inputs: &[(Ident, Vec<String>)],
        outputs: &[(Ident, Vec<String>)],
    ) -> Option<Rule> {
        let span = self.span(line);
        let shape = "expected a rule `INPUT-INDICES, OUTPUT-INDICES (WEIGHT) : CONNECTIVE`";
        let Some((ante, rest)) = line.split_once(",") else {
            self.error(Code::Syntax, line, shape, "no `,` after the input indices");
            return None;
        };
        let Some((cons, rest)) = rest.split_once("(") else {
            self.error(Code::Syntax, rest, shape, "no `(WEIGHT)`");
            return None;
        };
        let Some((weight, rest)) = rest.split_once(")") else {
            self.error(Code::Syntax, rest, shape, "no `)` after the weight");
            return None;
        };
        let Some((gap, connective)) = rest.split_once(":") else {
            self.error(Code::Syntax, rest, shape, "no `: CONNECTIVE`");
            return None;
        };
        if !gap.text.trim().is_empty() {
            self.error(
                Code::Syntax,
                gap.trim(),
                shape,
                "unexpected text before `:`",
            );
            return None;
        }
        let connective = connective.trim();
        let or = match connective.text {
            "1" => false,
            "2" => true,
            _ => {
                self.error(
                    Code::FisRule,
                    connective,
                    format!(
                        "expected the connective 1 (and) or 2 (or), found `{}`",
                        connective.text
                    ),
                    "not a connective",
                );
                return None;
            }
        };
        let ante_codes = ante.words();
        let cons_codes = cons.words();
        let mut ok = true;
        for (codes, vars, what, at) in [
            (&ante_codes, inputs, "input", ante),
            (&cons_codes, outputs, "output", cons),
        ] {
            if codes.len() != vars.len() {
                let at = if codes.is_empty() { at } else { at.trim() };
                self.error(
                    Code::FisRule,
                    at,
                    format!(
                        "expected {} {what} {}, one per {what} variable, found {}",
                        vars.len(),
                        if vars.len() == 1 { "index" } else { "indices" },
                        codes.len()
                    ),
                    "wrong number of indices",
                );
                ok = false;
            }
        }
        let w = self.number(weight.trim());
        if !ok {
            return None;
        }
        let mut antecedent: Option<Antecedent> = None;
        for (code, (var, terms)) in ante_codes.iter().zip(inputs) {
            let Some((hedges, term)) = self.code(*code, var, terms)? else {
                continue;
            };
            let p = Antecedent::Prop(Proposition {
                var: Ident {
                    name: var.name.clone(),
                    span: self.span(*code),
                },
                hedges,
                term,
                span: self.span(*code),
            });
            antecedent = Some(match antecedent {
                None => p,
                Some(a) if or => Antecedent::Or(Box::new(a), Box::new(p)),
                Some(a) => Antecedent::And(Box::new(a), Box::new(p)),
            });
        }
        let mut consequents = Vec::new();
        for (code, (var, terms)) in cons_codes.iter().zip(outputs) {
            let Some((hedges, term)) = self.code(*code, var, terms)? else {
                continue;
            };
            consequents.push(Consequent {
                target: Ident {
                    name: var.name.clone(),
                    span: self.span(*code),
                },
                hedges,
                term,
                span: self.span(*code),
            });
        }
        let Some(antecedent) = antecedent else {
            // fuzzylite reads such a rule and never loads it; MATLAB refuses it.
            let d = Diagnostic::new(
                Code::RuleWithoutInput,
                self.span(ante.trim()),
                "this rule uses no input, so it never fires",
            )
            .with_label("every index is 0")
            .with_note("fuzzylite writes a condition on an output so, which FIS cannot express; it reads the rule and never fires it, and so does fzc");
            self.warnings.push(d);
            return None;
        };
        if consequents.is_empty() {
            self.error(
                Code::FisRule,
                cons.trim(),
                "a rule must set at least one output",
                "every index is 0",
            );
            return None;
        }
        let weight = match (&w.kind, DIALECT.weight_decimals) {
            (ExprKind::Number(v), Some(d)) if v.is_finite() => Expr {
                kind: ExprKind::Number(format!("{v:.d$}").parse().unwrap_or(*v)),
                span: w.span,
            },
            _ => w,
        };
        Some(Rule {
            antecedent,
            consequents,
            weight: Some(weight),
            span,
        })
    }

    /// A rule index: `None` for 0 (the variable is not used), else its hedges and term.
    /// `None` from the outer option is an error already reported.
    #[allow(clippy::type_complexity)]
    fn code(
        &mut self,
        t: Tok<'_>,
        var: &Ident,
        terms: &[String],
    ) -> Option<Option<(Vec<HedgeName>, Option<Ident>)>> {
        let Some(v) = crate::fld::parse_number(t.text).filter(|v| v.is_finite()) else {
            self.error(
                Code::Syntax,
                t,
                format!("expected a term index, found `{}`", t.text),
                "not a number",
            );
            return None;
        };
        if v == 0.0 {
            return Some(None);
        }
        let span = self.span(t);
        let whole = v.abs().floor();
        let fraction = v.abs() - whole;
        let hedge = |h: Hedge| HedgeName { hedge: h, span };
        let mut hedges = Vec::new();
        if v < 0.0 {
            hedges.push(hedge(Hedge::Not));
        }
        if fraction.abs() > 1e-6 {
            match HEDGE_CODES
                .iter()
                .find(|(f, _)| (fraction - f).abs() < 1e-6)
            {
                Some((_, hs)) => hedges.extend(hs.iter().map(|h| hedge(*h))),
                None => {
                    self.error(
                        Code::FisRule,
                        t,
                        format!("`{}` has a fraction that stands for no hedge", t.text),
                        "expected .01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very or .99 any",
                    );
                    return None;
                }
            }
        }
        let any = hedges.last().is_some_and(|h| h.hedge == Hedge::Any);
        if whole < 1.0 || whole > terms.len() as f64 {
            if any && whole < 1.0 {
                return Some(Some((hedges, None)));
            }
            self.error(
                Code::FisRule,
                t,
                format!(
                    "`{}` names term {whole} of `{}`, which has {}",
                    t.text,
                    var.name,
                    match terms.len() {
                        1 => "1 term".to_string(),
                        n => format!("{n} terms"),
                    }
                ),
                "no such term",
            );
            return None;
        }
        if any {
            // `any` stands for every term, so the term it names is not needed.
            return Some(Some((hedges, None)));
        }
        let term = Ident {
            name: terms[whole as usize - 1].clone(),
            span,
        };
        Some(Some((hedges, Some(term))))
    }
}
