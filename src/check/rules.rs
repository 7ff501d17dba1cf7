//! Rule blocks, rules, tables and a supervisor's contexts.

use std::collections::{HashMap, HashSet};

use super::consts;
use super::error::{Error, NameKind};
use super::{Binding, FileChecker};
use crate::front::fz::ast;
use crate::model::*;
use crate::source::Span;

/// A table row that checked: per input, `None` for `*` or the cell's hedges and term;
/// then its conclusions.
type CheckedRow<'t> = (
    &'t ast::TableRow,
    Vec<Option<(Vec<Hedge>, TermId)>>,
    Vec<Conclusion>,
);

/// The largest number of input combinations a table's completeness check enumerates.
const MAX_TABLE_COMBINATIONS: usize = 1 << 24;

/// How many missing combinations an incomplete-table error lists.
const LISTED_MISSING: usize = 8;

impl FileChecker<'_, '_> {
    pub(super) fn rule_block(
        &mut self,
        block: &ast::RuleBlock,
        contexts: bool,
    ) -> Option<RuleBlock> {
        let mut out = RuleBlock {
            name: block.name.as_ref().map(|n| n.name.clone()),
            enabled: true,
            conjunction: Some(TNorm::Minimum),
            disjunction: Some(SNorm::Maximum),
            implication: Some(TNorm::Minimum),
            activation: Activation::General,
            rules: Vec::new(),
            span: block.keyword,
        };
        let mut seen: Vec<(&'static str, Span)> = Vec::new();
        for opt in &block.options {
            let (key, span) = match opt {
                ast::BlockOption::Conjunction(n) => ("conjunction", n.span),
                ast::BlockOption::Disjunction(n) => ("disjunction", n.span),
                ast::BlockOption::Implication(n) => ("implication", n.span),
                ast::BlockOption::Activation { span, .. } => ("activation", *span),
                ast::BlockOption::Enabled(_, s) => ("enabled", *s),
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
            match opt {
                ast::BlockOption::Conjunction(n) => {
                    if let Ok(v) = self.tnorm(n) {
                        out.conjunction = v;
                    }
                }
                ast::BlockOption::Disjunction(n) => {
                    if let Ok(v) = self.snorm(n) {
                        out.disjunction = v;
                    }
                }
                ast::BlockOption::Implication(n) => {
                    if let Ok(v) = self.tnorm(n) {
                        out.implication = v;
                    }
                }
                ast::BlockOption::Activation { name, args, span } => {
                    if let Some(a) = self.activation(name, args, *span) {
                        out.activation = a;
                    }
                }
                ast::BlockOption::Enabled(on, _) => out.enabled = *on,
            }
        }
        let mut repeated: HashMap<String, Span> = HashMap::new();
        for item in &block.rules {
            match item {
                ast::RuleItem::Rule(r) => {
                    if let Some(rule) = self.rule(r, &out, contexts) {
                        let key = format!("{:?} {:?}", rule.condition, rule.conclusions);
                        match repeated.get(&key) {
                            Some(first) => {
                                let first = *first;
                                self.error(Error::RepeatedRule {
                                    what: "rule",
                                    first,
                                    second: r.span,
                                });
                            }
                            None => {
                                repeated.insert(key, r.span);
                            }
                        }
                        out.rules.push(rule);
                    }
                }
                ast::RuleItem::Table(t) => {
                    if contexts {
                        self.misplaced(
                            "a table in `contexts`",
                            t.header_span,
                            "write each context as `if ... then BEHAVIOUR`",
                        );
                        continue;
                    }
                    let conjunction = out.conjunction;
                    self.table(t, conjunction, &mut out.rules);
                }
            }
        }
        Some(out)
    }

    fn activation(
        &mut self,
        name: &ast::Ident,
        args: &[ast::ActivationArg],
        span: Span,
    ) -> Option<Activation> {
        let max_args = match name.name.as_str() {
            "general" | "proportional" => 0,
            "highest" | "lowest" => 1,
            "first" | "last" | "threshold" => 2,
            _ => {
                self.unknown_operator(
                    name,
                    Activation::NAMES.iter().copied(),
                    "an activation method",
                );
                return None;
            }
        };
        if args.len() > max_args {
            let expected = match max_args {
                0 => "no arguments".to_string(),
                1 => "at most one argument (the number of rules)".to_string(),
                _ if name.name == "threshold" => {
                    "at most two arguments (a comparison and a threshold)".to_string()
                }
                _ => "at most two arguments (the number of rules and a threshold)".to_string(),
            };
            self.error(Error::ParameterCount {
                height_note: false,
                shape: name.name.clone(),
                expected,
                found: args.len(),
                span,
            });
            return None;
        }
        let mut numbers = Vec::new();
        let mut comparison = None;
        for a in args {
            match a {
                ast::ActivationArg::Comparison(op, s) => {
                    if name.name != "threshold" || comparison.is_some() || !numbers.is_empty() {
                        self.error(Error::InvalidValue {
                            message: "only `threshold` takes a comparison, as its first argument"
                                .into(),
                            span: *s,
                            label: "unexpected comparison".into(),
                        });
                        return None;
                    }
                    comparison = Comparison::ALL.iter().find(|c| c.0 == op).map(|c| c.1);
                }
                ast::ActivationArg::Number(e) => match consts::eval(e, "an activation argument") {
                    Ok(v) => numbers.push((v, e.span)),
                    Err(err) => {
                        self.error(err);
                        return None;
                    }
                },
            }
        }
        let count = |this: &mut Self, i: usize| -> Option<u32> {
            match numbers.get(i) {
                None => Some(1),
                Some((v, s)) if *v >= 0.0 && v.fract() == 0.0 && *v <= u32::MAX as f64 => {
                    let _ = s;
                    Some(*v as u32)
                }
                Some((v, s)) => {
                    this.error(Error::InvalidValue {
                        message: format!(
                            "the number of rules must be a whole number of at least 0, not {}",
                            super::error::num(*v)
                        ),
                        span: *s,
                        label: "invalid number of rules".into(),
                    });
                    None
                }
            }
        };
        let threshold = |this: &mut Self, i: usize| -> Option<f64> {
            match numbers.get(i) {
                None => Some(0.0),
                Some((v, _)) if (0.0..=1.0).contains(v) => Some(*v),
                Some((v, s)) => {
                    this.error(Error::InvalidValue {
                        message: format!(
                            "a threshold must lie in [0, 1], not {}",
                            super::error::num(*v)
                        ),
                        span: *s,
                        label: "invalid threshold".into(),
                    });
                    None
                }
            }
        };
        if name.name == "threshold" && comparison.is_none() && numbers.len() > 1 {
            self.error(Error::InvalidValue {
                message:
                    "`threshold` takes a comparison and a threshold, such as `threshold(>=, 0.5)`"
                        .into(),
                span: numbers[0].1,
                label: "expected a comparison such as `>=`".into(),
            });
            return None;
        }
        Some(match name.name.as_str() {
            "general" => Activation::General,
            "proportional" => Activation::Proportional,
            "highest" => Activation::Highest { n: count(self, 0)? },
            "lowest" => Activation::Lowest { n: count(self, 0)? },
            "first" => Activation::First {
                n: count(self, 0)?,
                threshold: threshold(self, 1)?,
            },
            "last" => Activation::Last {
                n: count(self, 0)?,
                threshold: threshold(self, 1)?,
            },
            _ => Activation::Threshold {
                comparison: comparison.unwrap_or(Comparison::Ge),
                threshold: threshold(self, 0)?,
            },
        })
    }

    fn rule(&mut self, r: &ast::Rule, block: &RuleBlock, contexts: bool) -> Option<Rule> {
        let condition = self.condition(&r.antecedent, block);
        let mut conclusions = Vec::new();
        let mut ok = true;
        for c in &r.consequents {
            match self.conclusion(c, contexts) {
                Some(c) => conclusions.push(c),
                None => ok = false,
            }
        }
        let weight = self.weight(r.weight.as_ref());
        Some(Rule {
            condition: condition?,
            conclusions: if ok { Some(conclusions) } else { None }?,
            weight: weight?,
            span: r.span,
        })
    }

    fn weight(&mut self, w: Option<&ast::Expr>) -> Option<f64> {
        let Some(w) = w else { return Some(1.0) };
        match consts::eval(w, "a weight") {
            Ok(v) if (0.0..=1.0).contains(&v) => Some(v),
            Ok(v) => {
                self.error(Error::InvalidValue {
                    message: format!(
                        "a rule's weight must lie in [0, 1], not {}",
                        super::error::num(v)
                    ),
                    span: w.span,
                    label: "invalid weight".into(),
                });
                None
            }
            Err(e) => {
                self.error(e);
                None
            }
        }
    }

    /// Lowers a condition, reporting every bad proposition in it.
    fn condition(&mut self, a: &ast::Antecedent, block: &RuleBlock) -> Option<Condition> {
        match a {
            ast::Antecedent::Prop(p) => self.proposition(p),
            ast::Antecedent::Not(inner, _) => {
                Some(Condition::Not(Box::new(self.condition(inner, block)?)))
            }
            ast::Antecedent::And(x, y) | ast::Antecedent::Or(x, y) => {
                let is_and = matches!(a, ast::Antecedent::And(..));
                let l = self.condition(x, block);
                let r = self.condition(y, block);
                let missing = if is_and {
                    block
                        .conjunction
                        .is_none()
                        .then_some(("and", "conjunction"))
                } else {
                    block.disjunction.is_none().then_some(("or", "disjunction"))
                };
                if let Some((word, option)) = missing {
                    self.error(Error::InvalidValue {
                        message: format!(
                            "this rule block has `{option} none`, so its rules cannot use `{word}`"
                        ),
                        span: a.span(),
                        label: format!("uses `{word}`"),
                    });
                    return None;
                }
                let (l, r) = (Box::new(l?), Box::new(r?));
                Some(if is_and {
                    Condition::And(l, r)
                } else {
                    Condition::Or(l, r)
                })
            }
        }
    }

    fn proposition(&mut self, p: &ast::Proposition) -> Option<Condition> {
        let var = self.resolve_var(&p.var)?;
        let hedges = self.hedges(&p.hedges, p.term.as_ref(), p.span)?;
        let term = match &p.term {
            Some(t) => Some(self.resolve_term(var, t)?),
            None => None,
        };
        self.used_vars.insert(var);
        if let Some(t) = term {
            self.used_terms.insert((var, t));
        }
        Some(Condition::Prop { var, hedges, term })
    }

    /// Checks that `any` comes last and alone decides whether a term follows.
    fn hedges(
        &mut self,
        hedges: &[ast::HedgeName],
        term: Option<&ast::Ident>,
        span: Span,
    ) -> Option<Vec<Hedge>> {
        let any_at = hedges.iter().position(|h| h.hedge == Hedge::Any);
        match (any_at, term) {
            (Some(i), _) if i + 1 != hedges.len() => {
                self.error(Error::MissingTerm {
                    message: "`any` must be the last hedge: it stands for every term".into(),
                    span: hedges[i].span,
                });
                None
            }
            (Some(_), Some(t)) => {
                self.error(Error::MissingTerm {
                    message: format!(
                        "`any` stands for every term, so `{}` cannot follow it",
                        t.name
                    ),
                    span: t.span,
                });
                None
            }
            (None, None) => {
                self.error(Error::MissingTerm {
                    message: "this proposition names no term".into(),
                    span,
                });
                None
            }
            _ => Some(hedges.iter().map(|h| h.hedge).collect()),
        }
    }

    fn resolve_var(&mut self, name: &ast::Ident) -> Option<VarRef> {
        match self.names.get(&name.name) {
            Some((Binding::Var(r), _)) => Some(*r),
            Some((Binding::Behaviour(_), _)) => {
                self.error(Error::WrongRole {
                    message: format!("`{}` is a behaviour, not a variable", name.name),
                    span: name.span,
                    label: "a behaviour cannot be tested".into(),
                    help: Some("conditions test variables; behaviours come after `then`".into()),
                });
                None
            }
            None if self.use_failed => None,
            None => {
                let candidates = self.var_names();
                self.error(Error::Unknown {
                    kind: NameKind::Variable,
                    name: name.name.clone(),
                    span: name.span,
                    candidates,
                    context: None,
                });
                None
            }
        }
    }

    fn resolve_term(&mut self, var: VarRef, term: &ast::Ident) -> Option<TermId> {
        let v = self.var(var);
        if let Some(t) = v.term_named(&term.name) {
            return Some(t);
        }
        let candidates = v.terms.iter().map(|t| t.name.clone()).collect();
        let context = Some(format!("of variable `{}`", v.name));
        self.error(Error::Unknown {
            kind: NameKind::Term,
            name: term.name.clone(),
            span: term.span,
            candidates,
            context,
        });
        None
    }

    fn resolve_output(&mut self, name: &ast::Ident) -> Option<OutputId> {
        match self.resolve_var(name)? {
            VarRef::Output(o) => Some(o),
            VarRef::Input(_) => {
                self.error(Error::WrongRole {
                    message: format!("`{}` is an input; only outputs can be concluded", name.name),
                    span: name.span,
                    label: "an input".into(),
                    help: Some(format!(
                        "declare `{}` as an `output`, or conclude another variable",
                        name.name
                    )),
                });
                None
            }
        }
    }

    fn conclusion(&mut self, c: &ast::Consequent, contexts: bool) -> Option<Conclusion> {
        if contexts {
            if c.term.is_some() || !c.hedges.is_empty() {
                self.error(Error::WrongRole {
                    message: "a context concludes a behaviour, not a variable's term".into(),
                    span: c.span,
                    label: "expected a behaviour's name".into(),
                    help: Some("write `then goal_reaching`".into()),
                });
                return None;
            }
            return match self.names.get(&c.target.name) {
                Some((Binding::Behaviour(b), _)) => {
                    let b = *b;
                    self.used_behaviours.insert(b);
                    Some(Conclusion::Behaviour(b))
                }
                Some((Binding::Var(_), _)) => {
                    self.error(Error::WrongRole {
                        message: format!("`{}` is a variable, not a behaviour", c.target.name),
                        span: c.target.span,
                        label: "expected a behaviour".into(),
                        help: None,
                    });
                    None
                }
                None if self.failed_behaviours.contains(&c.target.name) => None,
                None => {
                    let candidates = self.behaviours.iter().map(|b| b.name.clone()).collect();
                    self.error(Error::Unknown {
                        kind: NameKind::Behaviour,
                        name: c.target.name.clone(),
                        span: c.target.span,
                        candidates,
                        context: None,
                    });
                    None
                }
            };
        }
        let Some(term_name) = &c.term else {
            self.error(Error::MissingTerm {
                message: format!("the consequent `{}` names no term", c.target.name),
                span: c.span,
            });
            return None;
        };
        let output = self.resolve_output(&c.target)?;
        let hedges = self.hedges(&c.hedges, Some(term_name), c.span)?;
        let term = self.resolve_term(VarRef::Output(output), term_name)?;
        self.used_vars.insert(VarRef::Output(output));
        self.set_outputs.insert(output);
        self.used_terms.insert((VarRef::Output(output), term));
        Some(Conclusion::Term {
            output,
            hedges,
            term,
        })
    }

    fn table(&mut self, t: &ast::Table, conjunction: Option<TNorm>, rules: &mut Vec<Rule>) {
        let mut header_ok = true;
        let mut inputs = Vec::new();
        let mut seen: HashMap<&str, Span> = HashMap::new();
        for name in t.inputs.iter().chain(&t.outputs) {
            if let Some(prev) = seen.insert(&name.name, name.span) {
                self.error(Error::Redefinition {
                    what: "table column",
                    name: name.name.clone(),
                    previous: prev,
                    current: name.span,
                });
                header_ok = false;
            }
        }
        for name in &t.inputs {
            match self.resolve_var(name) {
                Some(v) => {
                    self.used_vars.insert(v);
                    inputs.push(v);
                }
                None => header_ok = false,
            }
        }
        let mut outputs = Vec::new();
        for name in &t.outputs {
            match self.resolve_output(name) {
                Some(o) => {
                    self.used_vars.insert(VarRef::Output(o));
                    self.set_outputs.insert(o);
                    outputs.push(o);
                }
                None => header_ok = false,
            }
        }
        if t.inputs.len() > 1 && conjunction.is_none() {
            self.error(Error::InvalidValue {
                message: "this rule block has `conjunction none`, so a table cannot combine inputs"
                    .into(),
                span: t.header_span,
                label: "combines inputs with `and`".into(),
            });
            header_ok = false;
        }
        // Each valid row: per input, `None` for `*` or the cell's hedges and term.
        let mut rows: Vec<CheckedRow> = Vec::new();
        let mut all_rows_ok = true;
        for row in &t.rows {
            if row.inputs.len() != t.inputs.len() || row.outputs.len() != t.outputs.len() {
                self.error(Error::TableArity {
                    expected: (t.inputs.len(), t.outputs.len()),
                    found: (row.inputs.len(), row.outputs.len()),
                    span: row.span,
                });
                all_rows_ok = false;
                continue;
            }
            if !header_ok {
                continue;
            }
            let mut ok = true;
            let mut cells = Vec::new();
            for (cell, var) in row.inputs.iter().zip(&inputs) {
                match cell {
                    ast::Cell::Any(_) => cells.push(None),
                    ast::Cell::Term { hedges, term, span } => {
                        let h = self.hedges(hedges, Some(term), *span);
                        let id = self.resolve_term(*var, term);
                        match (h, id) {
                            (Some(h), Some(id)) => {
                                self.used_terms.insert((*var, id));
                                cells.push(Some((h, id)));
                            }
                            _ => ok = false,
                        }
                    }
                }
            }
            let mut conclusions = Vec::new();
            for (cell, out) in row.outputs.iter().zip(&outputs) {
                match cell {
                    ast::Cell::Any(span) => {
                        self.error(Error::WrongRole {
                            message: "an output cell must name a term".into(),
                            span: *span,
                            label: "`*` only stands for the terms of an input".into(),
                            help: Some("name the output's term for this row".into()),
                        });
                        ok = false;
                    }
                    ast::Cell::Term { hedges, term, span } => {
                        let v = VarRef::Output(*out);
                        let h = self.hedges(hedges, Some(term), *span);
                        let id = self.resolve_term(v, term);
                        match (h, id) {
                            (Some(h), Some(id)) => {
                                self.used_terms.insert((v, id));
                                conclusions.push(Conclusion::Term {
                                    output: *out,
                                    hedges: h,
                                    term: id,
                                });
                            }
                            _ => ok = false,
                        }
                    }
                }
            }
            let weight = self.weight(row.weight.as_ref());
            match (ok, weight) {
                (true, Some(weight)) => {
                    rules.push(Rule {
                        condition: table_condition(&inputs, &cells),
                        conclusions: conclusions.clone(),
                        weight,
                        span: row.span,
                    });
                    rows.push((row, cells, conclusions));
                }
                _ => all_rows_ok = false,
            }
        }
        if header_ok && all_rows_ok {
            self.table_coverage(t, &inputs, &rows);
        }
    }

    /// Lists combinations no row covers, and rows that cover one combination differently.
    fn table_coverage(&mut self, t: &ast::Table, inputs: &[VarRef], rows: &[CheckedRow]) {
        let sizes: Vec<usize> = inputs.iter().map(|v| self.var(*v).terms.len()).collect();
        let total = sizes.iter().try_fold(1usize, |acc, s| acc.checked_mul(*s));
        let Some(total) = total.filter(|t| *t <= MAX_TABLE_COMBINATIONS) else {
            return;
        };
        if total == 0 {
            return;
        }
        const NONE: u32 = u32::MAX;
        let mut first_row = vec![NONE; total];
        let mut reported: HashSet<(u32, u32)> = HashSet::new();
        let mut problems = Vec::new();
        for (ri, (row, cells, conclusions)) in rows.iter().enumerate() {
            // The terms each cell covers: all for `*`; for a cell under an odd number of
            // `not`s, every term but its own; otherwise its own.
            let choices: Vec<Vec<usize>> = cells
                .iter()
                .zip(&sizes)
                .map(|(c, &n)| match c {
                    None => (0..n).collect(),
                    Some((h, t)) if h.iter().filter(|h| **h == Hedge::Not).count() % 2 == 1 => {
                        (0..n).filter(|k| *k != t.0 as usize).collect()
                    }
                    Some((_, t)) => vec![t.0 as usize],
                })
                .collect();
            if choices.iter().any(|c| c.is_empty()) {
                continue;
            }
            let mut pick = vec![0usize; sizes.len()];
            loop {
                let index = pick
                    .iter()
                    .zip(&choices)
                    .zip(&sizes)
                    .fold(0usize, |acc, ((p, c), s)| acc * s + c[*p]);
                let prev = first_row[index];
                if prev == NONE {
                    first_row[index] = ri as u32;
                } else if reported.insert((prev, ri as u32)) {
                    let (prow, pcells, pconc) = &rows[prev as usize];
                    if pconc != conclusions {
                        let combo: Vec<usize> =
                            pick.iter().zip(&choices).map(|(p, c)| c[*p]).collect();
                        problems.push(Error::TableContradiction {
                            combination: self.combination_text(inputs, &combo),
                            first: prow.span,
                            second: row.span,
                        });
                    } else if pcells == cells {
                        problems.push(Error::RepeatedRule {
                            what: "row",
                            first: prow.span,
                            second: row.span,
                        });
                    }
                }
                // Advance the odometer.
                let mut k = pick.len();
                let mut advanced = false;
                while k > 0 {
                    k -= 1;
                    pick[k] += 1;
                    if pick[k] < choices[k].len() {
                        advanced = true;
                        break;
                    }
                    pick[k] = 0;
                }
                if !advanced {
                    break;
                }
            }
        }
        let missing: Vec<usize> = (0..total).filter(|i| first_row[*i] == NONE).collect();
        if !missing.is_empty() {
            let listed = missing
                .iter()
                .take(LISTED_MISSING)
                .map(|&i| {
                    let mut combo = vec![0; sizes.len()];
                    let mut rest = i;
                    for k in (0..sizes.len()).rev() {
                        combo[k] = rest % sizes[k];
                        rest /= sizes[k];
                    }
                    format!("`{}`", self.combination_text(inputs, &combo))
                })
                .collect();
            problems.push(Error::TableIncomplete {
                span: t.header_span,
                missing: listed,
                total: missing.len(),
            });
        }
        for p in problems {
            self.error(p);
        }
    }

    fn combination_text(&self, inputs: &[VarRef], combo: &[usize]) -> String {
        inputs
            .iter()
            .zip(combo)
            .map(|(v, t)| self.var(*v).terms[*t].name.clone())
            .collect::<Vec<_>>()
            .join(" ")
    }
}

impl FileChecker<'_, '_> {
    /// Operators an output's defuzzification needs: fuzzylite stops with an error at the
    /// first evaluation without them; here the file does not check.
    pub(super) fn operators_needed(&mut self) {
        let mut problems = Vec::new();
        for (o, out) in self.outputs.iter().enumerate() {
            if !self.set_outputs.contains(&OutputId(o as u32)) {
                continue;
            }
            match out.defuzzifier {
                None => problems.push(Error::InvalidValue {
                    message: format!("rules conclude `{}`, but it has `defuzzify none`", out.var.name),
                    span: out.var.span,
                    label: "needs a defuzzifier".into(),
                }),
                Some(d) if d.is_integral() && out.aggregation.is_none() => problems.push(Error::InvalidValue {
                    message: format!(
                        "`{}` integrates its fuzzy set ({}), which needs an aggregation, not `aggregate none`",
                        out.var.name,
                        d.name()
                    ),
                    span: out.var.span,
                    label: "needs an aggregation such as `maximum`".into(),
                }),
                _ => {}
            }
        }
        for b in &self.blocks {
            if b.implication.is_some() {
                continue;
            }
            let integral = b
                .rules
                .iter()
                .flat_map(|r| &r.conclusions)
                .find_map(|c| match c {
                    Conclusion::Term { output, .. } => {
                        let out = &self.outputs[output.0 as usize];
                        out.defuzzifier
                            .filter(|d| d.is_integral())
                            .map(|_| out.var.name.clone())
                    }
                    Conclusion::Behaviour(_) => None,
                });
            if let Some(name) = integral {
                problems.push(Error::InvalidValue {
                    message: format!(
                        "this rule block has `implication none`, but concludes `{name}`, whose defuzzifier integrates"
                    ),
                    span: b.span,
                    label: "needs an implication such as `minimum`".into(),
                });
            }
        }
        for p in problems {
            self.error(p);
        }
    }
}

/// The condition of a table row: its non-`*` cells joined by `and`.
fn table_condition(inputs: &[VarRef], cells: &[Option<(Vec<Hedge>, TermId)>]) -> Condition {
    let mut props = inputs.iter().zip(cells).filter_map(|(v, c)| {
        c.as_ref().map(|(h, t)| Condition::Prop {
            var: *v,
            hedges: h.clone(),
            term: Some(*t),
        })
    });
    let Some(first) = props.next() else {
        return Condition::Always;
    };
    props.fold(first, |acc, p| Condition::And(Box::new(acc), Box::new(p)))
}
