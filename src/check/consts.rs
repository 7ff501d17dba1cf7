//! Constant arithmetic (parameters, bounds, weights) and `function` formulas.

use super::error::{Error, NameKind};
use crate::front::fz::ast::{Expr, ExprKind};
use crate::model::{apply_binop, Formula, Func};

/// Named constants every expression may use.
pub(crate) const CONSTANTS: &[(&str, f64)] = &[
    ("pi", std::f64::consts::PI),
    ("e", std::f64::consts::E),
    ("inf", f64::INFINITY),
    ("nan", f64::NAN),
];

fn constant(name: &str) -> Option<f64> {
    CONSTANTS
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|(_, v)| *v)
}

fn function(name: &str, span: crate::source::Span, argc: usize) -> Result<Func, Error> {
    match Func::ALL.iter().find(|(n, _, _)| *n == name) {
        Some((_, f, arity)) if *arity == argc => Ok(*f),
        Some((_, _, arity)) => Err(Error::InvalidValue {
            message: format!(
                "`{name}` takes {arity} argument{}, not {argc}",
                if *arity == 1 { "" } else { "s" }
            ),
            span,
            label: "wrong number of arguments".into(),
        }),
        None => Err(Error::Unknown {
            kind: NameKind::Function,
            name: name.to_string(),
            span,
            candidates: Func::ALL.iter().map(|(n, _, _)| n.to_string()).collect(),
            context: None,
        }),
    }
}

/// Evaluates a constant expression; `what` names the place for the error ("a weight").
pub fn eval(e: &Expr, what: &str) -> Result<f64, Error> {
    Ok(match &e.kind {
        ExprKind::Number(v) => *v,
        ExprKind::Name(n) => constant(n).ok_or_else(|| Error::InvalidValue {
            message: format!("{what} must be a constant number, but `{n}` is a name"),
            span: e.span,
            label: "not a number".into(),
        })?,
        ExprKind::Neg(a) => -eval(a, what)?,
        ExprKind::Binary(op, a, b) => apply_binop(*op, eval(a, what)?, eval(b, what)?),
        ExprKind::Call(name, span, args) => {
            let f = function(name, *span, args.len())?;
            let a = eval(&args[0], what)?;
            let b = match args.get(1) {
                Some(x) => eval(x, what)?,
                None => 0.0,
            };
            f.apply(a, b)
        }
    })
}

/// Resolves a `function` formula; `lookup` maps a variable name to its reference.
pub fn formula(
    e: &Expr,
    lookup: &mut dyn FnMut(&str) -> Option<crate::model::VarRef>,
    candidates: &dyn Fn() -> Vec<String>,
) -> Result<Formula, Error> {
    Ok(match &e.kind {
        ExprKind::Number(v) => Formula::Number(*v),
        ExprKind::Name(n) if n == "x" => Formula::X,
        ExprKind::Name(n) => match lookup(n) {
            Some(r) => Formula::Var(r),
            None => match constant(n) {
                Some(v) => Formula::Number(v),
                None => {
                    let mut c = candidates();
                    c.push("x".into());
                    return Err(Error::Unknown {
                        kind: NameKind::Variable,
                        name: n.clone(),
                        span: e.span,
                        candidates: c,
                        context: Some("in this formula".into()),
                    });
                }
            },
        },
        ExprKind::Neg(a) => Formula::Neg(Box::new(formula(a, lookup, candidates)?)),
        ExprKind::Binary(op, a, b) => Formula::Binary(
            *op,
            Box::new(formula(a, lookup, candidates)?),
            Box::new(formula(b, lookup, candidates)?),
        ),
        ExprKind::Call(name, span, args) => {
            let f = function(name, *span, args.len())?;
            let args = args
                .iter()
                .map(|a| formula(a, lookup, candidates))
                .collect::<Result<Vec<_>, _>>()?;
            Formula::Call(f, args)
        }
    })
}
