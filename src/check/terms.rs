//! Terms: a shape's parameters (numbers, order, widths) and where they lie against
//! the variable's universe.

use super::consts;
use super::error::{Error, NameKind};
use super::vars::Pending;
use super::FileChecker;
use crate::front::fz::ast;
use crate::model::*;

impl<'s> FileChecker<'s, '_> {
    pub(super) fn term<'e>(
        &mut self,
        t: &'e ast::TermDef,
        lo: f64,
        hi: f64,
        universe_ok: bool,
    ) -> Option<(Term, Pending<'e>)> {
        let Some(shape) = ShapeKind::from_name(&t.shape.name) else {
            if let Some((kind, order)) = crate::front::fis::matlab_shape(&t.shape.name) {
                let params: Vec<&'static str> = match kind.params() {
                    Params::Fixed(names) => names.to_vec(),
                    _ => Vec::new(),
                };
                let text = &self.session.sources.get(t.shape.span.file).text;
                let args = (t.args.len() == params.len()).then(|| {
                    t.args
                        .iter()
                        .map(|a| {
                            let s = a.span();
                            text[s.start as usize..s.end as usize].to_string()
                        })
                        .collect()
                });
                self.error(Error::MatlabShape {
                    name: t.shape.name.clone(),
                    shape: kind.name(),
                    params,
                    order,
                    args,
                    span: t.shape.span,
                });
                return None;
            }
            self.error(Error::Unknown {
                kind: NameKind::Shape,
                name: t.shape.name.clone(),
                span: t.shape.span,
                candidates: ShapeKind::ALL
                    .iter()
                    .map(|k| k.name().to_string())
                    .collect(),
                context: None,
            });
            return None;
        };
        let height = match &t.height {
            None => 1.0,
            Some(h)
                if matches!(
                    shape,
                    ShapeKind::Constant | ShapeKind::Linear | ShapeKind::Function
                ) =>
            {
                self.error(Error::InvalidValue {
                    message: format!(
                        "a `{}` term has no height: its value is not a membership",
                        shape.name()
                    ),
                    span: h.span,
                    label: "remove this height".into(),
                });
                1.0
            }
            Some(h) => match consts::eval(h, "a height") {
                Ok(v) if (0.0..=1.0).contains(&v) => v,
                Ok(v) => {
                    self.error(Error::InvalidValue {
                        message: format!(
                            "a height must lie in [0, 1], not {}",
                            super::error::num(v)
                        ),
                        span: h.span,
                        label: "invalid height".into(),
                    });
                    1.0
                }
                Err(e) => {
                    self.error(e);
                    1.0
                }
            },
        };
        let mut pending = Pending::None;
        let mut formula = None;
        let params = match shape.params() {
            Params::Fixed(names) => {
                if t.args.len() != names.len() {
                    self.error(Error::ParameterCount {
                        height_note: true,
                        shape: shape.name().into(),
                        expected: format!(
                            "{} parameter{} ({})",
                            names.len(),
                            if names.len() == 1 { "" } else { "s" },
                            names.join(", ")
                        ),
                        found: t.args.len(),
                        span: t.args_span,
                    });
                    return None;
                }
                self.numbers(&t.args)?
            }
            Params::Coefficients => {
                let p = self.numbers(&t.args)?;
                pending = Pending::Linear(t.args_span, p.len());
                p
            }
            Params::Points => {
                let mut p = Vec::new();
                let mut ok = true;
                for a in &t.args {
                    match a {
                        ast::ShapeArg::Point(x, y, _) => {
                            for e in [x, y] {
                                match consts::eval(e, "a point coordinate") {
                                    Ok(v) if v.is_nan() => {
                                        self.error(Error::InvalidValue {
                                            message: "a point coordinate must be a number, not nan"
                                                .into(),
                                            span: e.span,
                                            label: "nan".into(),
                                        });
                                        ok = false;
                                    }
                                    Ok(v) => p.push(v),
                                    Err(err) => {
                                        self.error(err);
                                        ok = false;
                                    }
                                }
                            }
                        }
                        ast::ShapeArg::Expr(e) => {
                            self.error(Error::InvalidValue {
                                message: "a `discrete` term takes points `(x, y)`".into(),
                                span: e.span,
                                label: "expected a point such as `(0.5, 1)`".into(),
                            });
                            ok = false;
                        }
                    }
                }
                if !ok {
                    return None;
                }
                if p.len() < 4 {
                    self.error(Error::ParameterCount {
                        height_note: false,
                        shape: "discrete".into(),
                        expected: "at least two points `(x, y)`".into(),
                        found: p.len() / 2,
                        span: t.args_span,
                    });
                    return None;
                }
                p
            }
            Params::Formula => {
                match t.args.as_slice() {
                    [ast::ShapeArg::Expr(e)] => pending = Pending::Formula(e),
                    _ => {
                        self.error(Error::ParameterCount {
                            height_note: false,
                            shape: "function".into(),
                            expected: "one formula in `x` and variable names".into(),
                            found: t.args.len(),
                            span: t.args_span,
                        });
                        return None;
                    }
                }
                formula = Some(Formula::Number(f64::NAN));
                Vec::new()
            }
        };
        if !self.parameter_order(shape, &params, t) || !self.widths(shape, &params, t) {
            return None;
        }
        if universe_ok {
            self.outside_universe(shape, &params, t, lo, hi);
        }
        Some((
            Term {
                name: t.name.name.clone(),
                shape,
                params,
                formula,
                height,
                span: t.name.span,
            },
            pending,
        ))
    }

    /// Every argument as a constant number; `None` after reporting the bad ones.
    pub(super) fn numbers(&mut self, args: &[ast::ShapeArg]) -> Option<Vec<f64>> {
        let mut out = Vec::new();
        let mut ok = true;
        for a in args {
            match a {
                ast::ShapeArg::Expr(e) => match consts::eval(e, "a parameter") {
                    Ok(v) if v.is_nan() => {
                        self.error(Error::InvalidValue {
                            message: "a parameter must be a number, not nan".into(),
                            span: e.span,
                            label: "nan".into(),
                        });
                        ok = false;
                    }
                    Ok(v) => out.push(v),
                    Err(err) => {
                        self.error(err);
                        ok = false;
                    }
                },
                ast::ShapeArg::Point(_, _, span) => {
                    self.error(Error::InvalidValue {
                        message: "only a `discrete` term takes points".into(),
                        span: *span,
                        label: "expected a number".into(),
                    });
                    ok = false;
                }
            }
        }
        ok.then_some(out)
    }

    /// Checks the order the shape needs; false after reporting.
    pub(super) fn parameter_order(
        &mut self,
        shape: ShapeKind,
        p: &[f64],
        t: &ast::TermDef,
    ) -> bool {
        let ordered = crate::fuzzy::ordered_positions(shape).min(p.len());
        let names = match shape.params() {
            Params::Fixed(n) => n,
            _ => &[][..],
        };
        // fuzzylite evaluates such a term as written, and so does its profile.
        let tolerated = self.profile == Profile::Fuzzylite6;
        for j in 1..ordered {
            let i = j - 1;
            if p[i] > p[j] {
                let span = t.args.get(j).map(|a| a.span()).unwrap_or(t.args_span);
                self.error(Error::ParameterOrder {
                    tolerated,
                    shape: shape.name().into(),
                    detail: format!(
                        "`{}` = {} is less than `{}` = {}",
                        names[j],
                        super::error::num(p[j]),
                        names[i],
                        super::error::num(p[i])
                    ),
                    span,
                });
                return tolerated;
            }
        }
        if shape == ShapeKind::Discrete {
            for k in 1..p.len() / 2 {
                if p[2 * k] < p[2 * k - 2] {
                    self.error(Error::ParameterOrder {
                        shape: "discrete".into(),
                        detail: format!(
                            "x = {} comes after x = {}",
                            super::error::num(p[2 * k]),
                            super::error::num(p[2 * k - 2])
                        ),
                        span: t.args[k].span(),
                        tolerated: false,
                    });
                    return false;
                }
            }
        }
        true
    }

    /// Widths and deviations a shape divides by must not be zero.
    pub(super) fn widths(&mut self, shape: ShapeKind, p: &[f64], t: &ast::TermDef) -> bool {
        let divisors: &[usize] = match shape {
            ShapeKind::Gaussian | ShapeKind::Bell | ShapeKind::Cosine | ShapeKind::Spike => &[1],
            ShapeKind::GaussianProduct => &[1, 3],
            _ => &[],
        };
        let names = match shape.params() {
            Params::Fixed(n) => n,
            _ => &[][..],
        };
        for &i in divisors {
            if p[i] == 0.0 || !p[i].is_finite() {
                self.error(Error::InvalidValue {
                    message: format!(
                        "`{}` of `{}` must be a finite number other than 0, not {}",
                        names[i],
                        shape.name(),
                        super::error::num(p[i])
                    ),
                    span: t.args[i].span(),
                    label: "the membership would be undefined".into(),
                });
                return false;
            }
        }
        true
    }

    pub(super) fn outside_universe(
        &mut self,
        shape: ShapeKind,
        p: &[f64],
        t: &ast::TermDef,
        lo: f64,
        hi: f64,
    ) {
        let names = match shape.params() {
            Params::Fixed(n) => n,
            _ => &[][..],
        };
        let tolerance = 1e-9 * (hi - lo).abs().max(1.0);
        for &i in shape.positions() {
            let v = p[i];
            if v < lo - tolerance || v > hi + tolerance {
                self.error(Error::OutsideUniverse {
                    param: names[i],
                    value: v,
                    lo,
                    hi,
                    span: t.args[i].span(),
                });
            }
        }
        if shape == ShapeKind::Discrete {
            for k in 0..p.len() / 2 {
                let x = p[2 * k];
                if x < lo - tolerance || x > hi + tolerance {
                    self.error(Error::OutsideUniverse {
                        param: "x",
                        value: x,
                        lo,
                        hi,
                        span: t.args[k].span(),
                    });
                    // One point tells; the others say the same.
                    break;
                }
            }
        }
    }
}
