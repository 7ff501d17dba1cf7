//! Variables: universes, units, terms and output options.

use std::collections::HashMap;

use super::consts;
use super::error::{Error, NameKind};
use super::{Binding, FileChecker, MAX_RESOLUTION};
use crate::front::fz::ast;
use crate::model::*;
use crate::signals;
use crate::source::Span;
use crate::units::Unit;

impl<'s> FileChecker<'s, '_> {
    pub(super) fn variable(&mut self, decl: &'s ast::VarDecl) {
        let (lo, hi, universe_ok) = self.universe(&decl.universe);
        let unit = decl.unit.as_ref().and_then(|u| self.unit(u));
        if let Some(m) = decl.memory {
            if self.file.kind != ast::FileKind::Behaviour {
                self.misplaced(
                    "a `memory` output",
                    m,
                    "memory outputs are fed back to a behaviour by the simulator",
                );
            }
        }
        let mut terms: Vec<Term> = Vec::new();
        let mut pending = Vec::new();
        let mut broken = false;
        // Each name's term, to find a redefinition without comparing every pair.
        let mut by_name: HashMap<&str, usize> = HashMap::new();
        for t in &decl.terms {
            if let Some(&prev) = by_name.get(t.name.name.as_str()) {
                let previous = terms[prev].span;
                self.error(Error::Redefinition {
                    what: "term",
                    name: t.name.name.clone(),
                    previous,
                    current: t.name.span,
                });
                continue;
            }
            by_name.insert(&t.name.name, terms.len());
            match self.term(t, lo, hi, universe_ok) {
                Some((term, extra)) => {
                    pending.push((TermId(terms.len() as u32), extra));
                    terms.push(term);
                }
                None => {
                    // Keep the name, so rules that use it are not reported as well; the
                    // file has an error, so this placeholder never reaches a Model.
                    broken = true;
                    terms.push(Term {
                        name: t.name.name.clone(),
                        shape: ShapeKind::Constant,
                        params: vec![0.0],
                        formula: None,
                        height: 0.0,
                        span: t.name.span,
                    });
                }
            }
        }
        let opts = self.var_options(decl, &terms);
        for name in &decl.names {
            if broken {
                self.broken_vars.insert(name.name.clone());
            }
            let var = Variable {
                name: name.name.clone(),
                lo,
                hi,
                unit,
                terms: terms.clone(),
                enabled: opts.enabled,
                lock_range: opts.lock_range,
                span: name.span,
                local: true,
            };
            let r = match decl.role {
                ast::VarRole::Input => self.add_input(var).map(VarRef::Input),
                ast::VarRole::Output => self
                    .add_output(OutputVariable {
                        var,
                        aggregation: opts.aggregation,
                        defuzzifier: opts.defuzzifier,
                        default: opts.default,
                        lock_previous: opts.lock_previous,
                        memory: decl.memory.is_some(),
                    })
                    .map(VarRef::Output),
            };
            let Some(r) = r else { continue };
            for (id, extra) in &pending {
                match extra {
                    Pending::None => {}
                    Pending::Formula(e) => self.pending_formulas.push((r, *id, e)),
                    Pending::Linear(span, n) => self.pending_linear.push((r, *span, *n)),
                }
            }
        }
    }

    /// The bounds, and whether they make a universe. A single point (`lo = hi`) does,
    /// with W013, but under `profile exact`: MATLAB takes one (ANFIS writes `[0 0]` for
    /// its Sugeno outputs), and so do fuzzylite and jFuzzyLogic (which takes universes
    /// from the terms, `[0 0]` for points at 0).
    fn universe(&mut self, u: &ast::Universe) -> (f64, f64, bool) {
        let lo = consts::eval(&u.lo, "a universe bound");
        let hi = consts::eval(&u.hi, "a universe bound");
        match (lo, hi) {
            (Ok(lo), Ok(hi)) => {
                let point = self.profile != Profile::Exact && lo == hi && lo.is_finite();
                let ok = point || lo < hi && lo.is_finite() && hi.is_finite();
                if point {
                    self.error(Error::PointUniverse {
                        at: lo,
                        span: u.span,
                    });
                } else if !ok {
                    self.error(Error::BadUniverse {
                        lo,
                        hi,
                        span: u.span,
                    });
                } else if let Some(bound) = [lo, hi].into_iter().find(|b| {
                    b.abs() > super::error::IMPRECISE_BOUND
                        || (*b != 0.0 && b.abs() < f64::MIN_POSITIVE)
                }) {
                    self.error(Error::ImpreciseUniverse {
                        bound,
                        span: u.span,
                    });
                }
                (lo, hi, ok)
            }
            (lo, hi) => {
                for e in [lo.err(), hi.err()].into_iter().flatten() {
                    self.error(e);
                }
                (0.0, 1.0, false)
            }
        }
    }

    fn unit(&mut self, u: &ast::Ident) -> Option<Unit> {
        let found = Unit::from_symbol(&u.name);
        if found.is_none() {
            self.error(Error::Unknown {
                kind: NameKind::Unit,
                name: u.name.clone(),
                span: u.span,
                candidates: Unit::ALL.iter().map(|u| u.symbol().to_string()).collect(),
                context: None,
            });
        }
        found
    }

    fn var_options(&mut self, decl: &ast::VarDecl, terms: &[Term]) -> VarOptions {
        let weighted_terms = !terms.is_empty()
            && terms.iter().all(|t| {
                matches!(
                    t.shape,
                    ShapeKind::Constant | ShapeKind::Linear | ShapeKind::Function
                )
            });
        let mut o = VarOptions {
            enabled: true,
            lock_range: false,
            aggregation: Some(SNorm::Maximum),
            defuzzifier: Some(if weighted_terms {
                Defuzzifier::WeightedAverage {
                    kind: WeightedKind::Automatic,
                }
            } else {
                Defuzzifier::Centroid { resolution: None }
            }),
            default: f64::NAN,
            lock_previous: false,
        };
        let mut seen: Vec<(&'static str, Span)> = Vec::new();
        let output = decl.role == ast::VarRole::Output;
        for opt in &decl.options {
            let (key, span) = match opt {
                ast::VarOption::Aggregate(n) => ("aggregate", n.span),
                ast::VarOption::Defuzzify { span, .. } => ("defuzzify", *span),
                ast::VarOption::Default(e) => ("default", e.span),
                ast::VarOption::LockPrevious(s) => ("lock previous", *s),
                ast::VarOption::LockRange(s) => ("lock range", *s),
                ast::VarOption::Enabled(_, s) => ("enabled", *s),
            };
            if let Some((_, prev)) = seen.iter().find(|(k, _)| *k == key) {
                let previous = *prev;
                self.error(Error::Redefinition {
                    what: "option",
                    name: key.into(),
                    previous,
                    current: span,
                });
                continue;
            }
            seen.push((key, span));
            let output_only = matches!(
                opt,
                ast::VarOption::Aggregate(_)
                    | ast::VarOption::Defuzzify { .. }
                    | ast::VarOption::Default(_)
                    | ast::VarOption::LockPrevious(_)
            );
            if output_only && !output {
                self.error(Error::Misplaced {
                    item: "an output option",
                    kind: "input",
                    span,
                    help: format!("`{key}` applies to outputs only"),
                });
                continue;
            }
            match opt {
                ast::VarOption::Aggregate(n) => {
                    if let Ok(v) = self.snorm(n) {
                        o.aggregation = v;
                    }
                }
                ast::VarOption::Defuzzify { name, args, span } => {
                    if let Ok(d) = self.defuzzifier(name, args, *span) {
                        o.defuzzifier = d;
                    }
                }
                ast::VarOption::Default(e) => match consts::eval(e, "a default value") {
                    Ok(v) => o.default = v,
                    Err(err) => self.error(err),
                },
                ast::VarOption::LockPrevious(_) => o.lock_previous = true,
                ast::VarOption::LockRange(_) => o.lock_range = true,
                ast::VarOption::Enabled(on, _) => o.enabled = *on,
            }
        }
        o
    }

    /// An s-norm by name; `none` is `None`, as fuzzylite's.
    pub(super) fn snorm(&mut self, n: &ast::Ident) -> Result<Option<SNorm>, ()> {
        if n.name == "none" {
            return Ok(None);
        }
        let found = SNorm::ALL.iter().find(|e| e.0 == n.name).map(|e| e.2);
        if found.is_none() {
            self.unknown_operator(n, SNorm::ALL.iter().map(|e| e.0), "an s-norm");
        }
        found.map(Some).ok_or(())
    }

    pub(super) fn tnorm(&mut self, n: &ast::Ident) -> Result<Option<TNorm>, ()> {
        if n.name == "none" {
            return Ok(None);
        }
        let found = TNorm::ALL.iter().find(|e| e.0 == n.name).map(|e| e.2);
        if found.is_none() {
            self.unknown_operator(n, TNorm::ALL.iter().map(|e| e.0), "a t-norm");
        }
        found.map(Some).ok_or(())
    }

    pub(super) fn unknown_operator<'n>(
        &mut self,
        n: &ast::Ident,
        names: impl Iterator<Item = &'n str>,
        what: &str,
    ) {
        self.error(Error::Unknown {
            kind: NameKind::Operator,
            name: n.name.clone(),
            span: n.span,
            candidates: names.map(String::from).collect(),
            context: Some(format!("(expected {what})")),
        });
    }

    fn defuzzifier(
        &mut self,
        name: &ast::Ident,
        args: &[ast::Expr],
        span: Span,
    ) -> Result<Option<Defuzzifier>, ()> {
        if name.name == "none" {
            return Ok(None);
        }
        if !Defuzzifier::NAMES.iter().any(|(n, _)| *n == name.name) {
            self.unknown_operator(
                name,
                Defuzzifier::NAMES.iter().map(|(n, _)| *n),
                "a defuzzifier",
            );
            return Err(());
        }
        let weighted = name.name.starts_with("weighted_");
        if args.len() > 1 {
            self.error(Error::ParameterCount {
                height_note: false,
                shape: name.name.clone(),
                expected: if weighted {
                    "at most one argument (automatic, takagi_sugeno or tsukamoto)".into()
                } else {
                    "at most one argument (the resolution)".into()
                },
                found: args.len(),
                span,
            });
            return Err(());
        }
        let mut resolution = None;
        let mut kind = WeightedKind::Automatic;
        if let Some(a) = args.first() {
            if weighted {
                let n = match &a.kind {
                    ast::ExprKind::Name(n) => n.as_str(),
                    _ => "",
                };
                match WeightedKind::ALL.iter().find(|e| e.0 == n) {
                    Some(e) => kind = e.2,
                    None => {
                        self.error(Error::Unknown {
                            kind: NameKind::Operator,
                            name: if n.is_empty() {
                                "(a number)".into()
                            } else {
                                n.into()
                            },
                            span: a.span,
                            candidates: WeightedKind::ALL.iter().map(|e| e.0.to_string()).collect(),
                            context: Some("(expected a weighted defuzzifier's kind)".into()),
                        });
                        return Err(());
                    }
                }
            } else {
                match consts::eval(a, "a resolution") {
                    Ok(v) if v >= 1.0 && v.fract() == 0.0 && v <= MAX_RESOLUTION as f64 => {
                        resolution = Some(v as u32)
                    }
                    Ok(v) => {
                        self.error(Error::InvalidValue {
                            message: format!(
                                "a resolution must be a whole number from 1 to {MAX_RESOLUTION}, not {}",
                                super::error::num(v)
                            ),
                            span: a.span,
                            label: "invalid resolution".into(),
                        });
                        return Err(());
                    }
                    Err(e) => {
                        self.error(e);
                        return Err(());
                    }
                }
            }
        }
        Ok(Defuzzifier::from_name(&name.name, resolution, kind))
    }

    /// Resolves formulas and checks `linear` arity once every variable is known, and
    /// the units of signal-bound inputs.
    pub(super) fn resolve_pending(&mut self) {
        let n_inputs = self.inputs.len();
        for (r, span, n) in std::mem::take(&mut self.pending_linear) {
            // fuzzylite takes any count (coefficients past the inputs but the last are
            // ignored); its profile does too.
            if n != n_inputs + 1 && self.profile != Profile::Fuzzylite6 {
                let name = self.var(r).name.clone();
                self.error(Error::ParameterCount {
                    height_note: false,
                    shape: "linear".into(),
                    expected: format!(
                        "{} coefficients (one per input, then a constant) in `{name}`",
                        n_inputs + 1
                    ),
                    found: n,
                    span,
                });
            }
        }
        for (r, id, e) in std::mem::take(&mut self.pending_formulas) {
            let names = self.var_names();
            let mut used = Vec::new();
            let result = consts::formula(
                e,
                &mut |n| {
                    let found = self.lookup_var(n);
                    if let Some(v) = found {
                        used.push(v);
                    }
                    found
                },
                &|| names.clone(),
            );
            match result {
                Ok(f) => {
                    self.used_vars.extend(used);
                    match r {
                        VarRef::Input(i) => {
                            self.inputs[i.0 as usize].terms[id.0 as usize].formula = Some(f)
                        }
                        VarRef::Output(o) => {
                            self.outputs[o.0 as usize].var.terms[id.0 as usize].formula = Some(f)
                        }
                    }
                }
                Err(err) => self.error(err),
            }
        }
        if matches!(
            self.file.kind,
            ast::FileKind::Behaviour | ast::FileKind::Supervisor
        ) {
            self.signal_units();
        }
    }

    /// Inputs named after robot signals must measure what the signal measures.
    fn signal_units(&mut self) {
        let mut errors = Vec::new();
        for v in &self.inputs {
            let (expected, other) = if let Some(u) = signals::signal_unit(&v.name) {
                (u, None)
            } else if let Some(out) = v.name.strip_prefix(signals::PREV_PREFIX) {
                match self.names.get(out) {
                    Some((Binding::Var(VarRef::Output(o)), _)) => {
                        let o = &self.outputs[o.0 as usize].var;
                        match o.unit {
                            Some(u) => (
                                u,
                                Some((o.span, format!("`{}` is in {}", o.name, u.symbol()))),
                            ),
                            None => continue,
                        }
                    }
                    _ => {
                        if self.file.kind == ast::FileKind::Behaviour {
                            let mut candidates: Vec<String> =
                                self.outputs.iter().map(|o| o.var.name.clone()).collect();
                            candidates.sort();
                            errors.push(Error::Unknown {
                                kind: NameKind::Variable,
                                name: out.to_string(),
                                span: v.span,
                                candidates,
                                context: Some(format!(
                                    "(`{}` is the previous value of an output of this behaviour)",
                                    v.name
                                )),
                            });
                        }
                        continue;
                    }
                }
            } else {
                let mut names: Vec<String> = signals::SIGNALS
                    .iter()
                    .map(|(n, _)| n.to_string())
                    .collect();
                let help =
                    super::suggest::best(&v.name, &names).map(|b| format!("did you mean `{b}`?"));
                names.push(format!("{}<output>", signals::PREV_PREFIX));
                errors.push(Error::RobotBinding {
                    message: format!("input `{}` is no robot signal", v.name),
                    span: v.span,
                    label: "the robot provides no signal of this name".into(),
                    help,
                    note: Some(format!(
                        "a {} reads the signals {}; a controller that is not for the robot is an `engine`",
                        if self.file.kind == ast::FileKind::Behaviour {
                            "behaviour"
                        } else {
                            "supervisor"
                        },
                        names.join(", ")
                    )),
                });
                continue;
            };
            let Some(unit) = v.unit else { continue };
            if unit.dimension() != expected.dimension() {
                errors.push(Error::UnitMismatch {
                    message: format!(
                        "`{}` is {}, but this variable is in {} ({})",
                        v.name,
                        expected.dimension().name(),
                        unit.symbol(),
                        unit.dimension().name()
                    ),
                    span: v.span,
                    label: format!(
                        "expected a unit of {}, such as {}",
                        expected.dimension().name(),
                        expected.symbol()
                    ),
                    other,
                });
            }
        }
        if self.file.kind == ast::FileKind::Behaviour {
            errors.extend(self.drive_outputs());
        }
        for e in errors {
            self.error(e);
        }
    }

    /// A behaviour's outputs `steering` and `velocity` (and `speed_limit`, where it has
    /// one) must be what the robot is driven by.
    fn drive_outputs(&self) -> Vec<Error> {
        use crate::units::Dimension;
        let mut errors = Vec::new();
        let drives: [(&str, &[Dimension], &str); 3] = [
            (
                signals::STEERING,
                &[Dimension::Angle, Dimension::TurnRate],
                "an angle (deg) or a turn rate (deg/s)",
            ),
            (signals::VELOCITY, &[Dimension::Speed], "a speed (m/s)"),
            (signals::SPEED_LIMIT, &[Dimension::Speed], "a speed (m/s)"),
        ];
        for (name, dims, what) in drives {
            let found = self.outputs.iter().find(|o| o.var.name == name);
            match found {
                // A failed `use` may be what holds it: that error is reported already.
                None if name != signals::SPEED_LIMIT && !self.use_failed => {
                    errors.push(Error::RobotBinding {
                        message: format!(
                            "behaviour `{}` has no output `{name}`",
                            self.file.name.name
                        ),
                        span: self.file.name.span,
                        label: format!(
                            "the robot is driven by `steering` and `velocity`; `{name}` is missing"
                        ),
                        help: Some(format!(
                            "declare an output `{name}`, {what}, or `use` a module that has one"
                        )),
                        note: None,
                    })
                }
                Some(o) => {
                    if let Some(u) = o.var.unit {
                        if !dims.contains(&u.dimension()) {
                            errors.push(Error::UnitMismatch {
                                message: format!(
                                    "output `{name}` is in {} ({}), but the robot takes it as {what}",
                                    u.symbol(),
                                    u.dimension().name()
                                ),
                                span: o.var.span,
                                label: format!("expected {what}"),
                                other: None,
                            });
                        }
                    }
                }
                None => {}
            }
        }
        errors
    }
}

/// Work left for after every variable is known.
pub(super) enum Pending<'e> {
    None,
    Formula(&'e ast::Expr),
    Linear(Span, usize),
}

struct VarOptions {
    enabled: bool,
    lock_range: bool,
    aggregation: Option<SNorm>,
    defuzzifier: Option<Defuzzifier>,
    default: f64,
    lock_previous: bool,
}
