//! pest pairs to AST: one `lower_<rule>` function per grammar rule, each keeping spans.
//!
//! The grammar has already accepted the text, so the shape of every pair is known; an
//! `expect` here states what the grammar guarantees.

use pest::iterators::{Pair, Pairs};

use super::ast::*;
use super::{content_end, Rule};
use crate::source::{FileId, Span};

struct Lower {
    file: FileId,
    /// Where the parsed text starts in its file (text embedded in another format).
    offset: usize,
}

pub(super) fn lower_file(file: FileId, pair: Pair<'_, Rule>) -> File {
    Lower { file, offset: 0 }.file(pair)
}

/// Lowers `rule_text`; spans are shifted by `offset`.
pub(super) fn lower_rule_text(
    file: FileId,
    offset: usize,
    pair: Pair<'_, Rule>,
) -> super::ast::Rule {
    let rule = pair.into_inner().next().expect("rule_text holds a rule");
    Lower { file, offset }.rule(rule)
}

/// Lowers `expr_text`; spans are shifted by `offset`.
pub(super) fn lower_expr_text(file: FileId, offset: usize, pair: Pair<'_, Rule>) -> Expr {
    let e = pair
        .into_inner()
        .next()
        .expect("expr_text holds an expression");
    Lower { file, offset }.expr(e)
}

fn only(pair: Pair<'_, Rule>) -> Pair<'_, Rule> {
    pair.into_inner()
        .next()
        .expect("the grammar gives this rule one child")
}

impl Lower {
    /// The pair's span without the white space and comments pest lets it end with.
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        let start = self.offset + s.start();
        Span::new(self.file, start, start + content_end(s.as_str()))
    }

    fn file(&self, pair: Pair<'_, Rule>) -> File {
        let mut inner = pair.into_inner();
        let header = inner.next().expect("a file starts with its header");
        let (kind, kind_span, name) = self.header(header);
        let items = inner
            .filter(|p| p.as_rule() != Rule::EOI)
            .map(|p| self.item(p))
            .collect();
        File {
            kind,
            kind_span,
            name,
            items,
            warnings: Vec::new(),
        }
    }

    fn header(&self, pair: Pair<'_, Rule>) -> (FileKind, Span, Ident) {
        let mut inner = pair.into_inner();
        let kind_pair = inner.next().expect("header kind");
        let kind_span = self.span(&kind_pair);
        let kind = match only(kind_pair).as_rule() {
            Rule::kw_behaviour => FileKind::Behaviour,
            Rule::kw_supervisor => FileKind::Supervisor,
            Rule::kw_module => FileKind::Module,
            _ => FileKind::Engine,
        };
        let name = self.ident(inner.next().expect("header name"));
        (kind, kind_span, name)
    }

    fn item(&self, pair: Pair<'_, Rule>) -> Item {
        match pair.as_rule() {
            Rule::profile_item => {
                Item::Profile(self.ident(pair.into_inner().nth(1).expect("name")))
            }
            Rule::use_item => Item::Use(self.use_item(pair)),
            Rule::input_decl => Item::Variable(Box::new(self.var_decl(pair, VarRole::Input))),
            Rule::output_decl => Item::Variable(Box::new(self.var_decl(pair, VarRole::Output))),
            Rule::rules_block => Item::Rules(self.rule_block(pair)),
            Rule::contexts_block => Item::Contexts(self.rule_block(pair)),
            Rule::behaviours_block => Item::Behaviours(self.behaviours_block(pair)),
            r => unreachable!("the grammar has no item {r:?}"),
        }
    }

    fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        Ident {
            name: pair.as_str().to_string(),
            span: self.span(&pair),
        }
    }

    fn string(&self, pair: Pair<'_, Rule>) -> (String, Span) {
        let s = pair.as_str();
        (s[1..s.len() - 1].to_string(), self.span(&pair))
    }

    fn use_item(&self, pair: Pair<'_, Rule>) -> UseItem {
        let span = self.span(&pair);
        let (path, path_span) = self.string(pair.into_inner().nth(1).expect("path"));
        UseItem {
            path,
            path_span,
            span,
        }
    }

    fn var_decl(&self, pair: Pair<'_, Rule>, role: VarRole) -> VarDecl {
        let span = self.span(&pair);
        let mut memory = None;
        let mut names = Vec::new();
        let mut universe = None;
        let mut unit = None;
        let mut terms = Vec::new();
        let mut options = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::memory_flag => memory = Some(self.span(&p)),
                Rule::ident_list => names = self.ident_list(p),
                Rule::universe => universe = Some(self.universe(p)),
                Rule::unit => unit = Some(self.ident(p)),
                Rule::var_body => self.var_body(p, &mut terms, &mut options),
                _ => {}
            }
        }
        VarDecl {
            role,
            memory,
            names,
            universe: universe.expect("a variable has a universe"),
            unit,
            terms,
            options,
            span,
        }
    }

    fn ident_list(&self, pair: Pair<'_, Rule>) -> Vec<Ident> {
        pair.into_inner()
            .filter(|p| p.as_rule() == Rule::ident)
            .map(|p| self.ident(p))
            .collect()
    }

    fn universe(&self, pair: Pair<'_, Rule>) -> Universe {
        let span = self.span(&pair);
        let mut exprs = pair.into_inner().filter(|p| p.as_rule() == Rule::expr);
        let lo = self.expr(exprs.next().expect("low bound"));
        let hi = self.expr(exprs.next().expect("high bound"));
        Universe { lo, hi, span }
    }

    fn var_body(
        &self,
        pair: Pair<'_, Rule>,
        terms: &mut Vec<TermDef>,
        options: &mut Vec<VarOption>,
    ) {
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::term_def => terms.push(self.term_def(p)),
                Rule::aggregate_opt => options.push(VarOption::Aggregate(
                    self.ident(p.into_inner().nth(1).expect("norm")),
                )),
                Rule::defuzzify_opt => options.push(self.defuzzify_opt(p)),
                Rule::default_opt => options.push(VarOption::Default(
                    self.expr(p.into_inner().nth(1).expect("value")),
                )),
                Rule::lock_opt => options.push(self.lock_opt(p)),
                Rule::enabled_opt => {
                    let (on, span) = self.enabled_opt(p);
                    options.push(VarOption::Enabled(on, span))
                }
                _ => {}
            }
        }
    }

    fn term_def(&self, pair: Pair<'_, Rule>) -> TermDef {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.ident(inner.next().expect("term name"));
        let mut shape_name = None;
        let mut args = Vec::new();
        let mut args_span = span;
        let mut height = None;
        for p in inner {
            match p.as_rule() {
                Rule::shape => {
                    let (n, a, s) = self.shape(p);
                    shape_name = Some(n);
                    args = a;
                    args_span = s;
                }
                Rule::height => height = Some(self.expr(p.into_inner().nth(1).expect("height"))),
                _ => {}
            }
        }
        TermDef {
            name,
            shape: shape_name.expect("a term has a shape"),
            args,
            args_span,
            height,
            span,
        }
    }

    fn shape(&self, pair: Pair<'_, Rule>) -> (Ident, Vec<ShapeArg>, Span) {
        let mut inner = pair.into_inner();
        let name = self.ident(inner.next().expect("shape name"));
        let mut args = Vec::new();
        let mut start = None;
        let mut end = name.span;
        for p in inner {
            match p.as_rule() {
                Rule::lparen => start = Some(self.span(&p)),
                Rule::rparen => end = self.span(&p),
                Rule::shape_args => args = self.shape_args(p),
                _ => {}
            }
        }
        (name, args, start.unwrap_or(end).to(end))
    }

    fn shape_args(&self, pair: Pair<'_, Rule>) -> Vec<ShapeArg> {
        pair.into_inner()
            .filter_map(|p| match p.as_rule() {
                Rule::expr => Some(ShapeArg::Expr(self.expr(p))),
                Rule::point => Some(self.point(p)),
                _ => None,
            })
            .collect()
    }

    fn point(&self, pair: Pair<'_, Rule>) -> ShapeArg {
        let span = self.span(&pair);
        let mut exprs = pair.into_inner().filter(|p| p.as_rule() == Rule::expr);
        let x = self.expr(exprs.next().expect("x"));
        let y = self.expr(exprs.next().expect("y"));
        ShapeArg::Point(x, y, span)
    }

    fn defuzzify_opt(&self, pair: Pair<'_, Rule>) -> VarOption {
        let span = self.span(&pair);
        let mut inner = pair.into_inner().skip(1);
        let name = self.ident(inner.next().expect("defuzzifier"));
        let args = inner
            .find(|p| p.as_rule() == Rule::call_args)
            .map(|p| self.call_args(p))
            .unwrap_or_default();
        VarOption::Defuzzify { name, args, span }
    }

    fn lock_opt(&self, pair: Pair<'_, Rule>) -> VarOption {
        let span = self.span(&pair);
        let what = pair.into_inner().nth(1).expect("what to lock");
        match what.as_rule() {
            Rule::kw_previous => VarOption::LockPrevious(span),
            _ => VarOption::LockRange(span),
        }
    }

    fn enabled_opt(&self, pair: Pair<'_, Rule>) -> (bool, Span) {
        let span = self.span(&pair);
        let b = only(pair.into_inner().nth(1).expect("boolean"));
        (b.as_rule() == Rule::kw_true, span)
    }

    fn rule_block(&self, pair: Pair<'_, Rule>) -> RuleBlock {
        let span = self.span(&pair);
        let mut keyword = span;
        let mut name = None;
        let mut options = Vec::new();
        let mut rules = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::kw_rules | Rule::kw_contexts => keyword = self.span(&p),
                Rule::ident => name = Some(self.ident(p)),
                Rule::block_body => self.block_body(p, &mut options, &mut rules),
                _ => {}
            }
        }
        RuleBlock {
            name,
            keyword,
            options,
            rules,
            span,
        }
    }

    fn block_body(
        &self,
        pair: Pair<'_, Rule>,
        options: &mut Vec<BlockOption>,
        rules: &mut Vec<RuleItem>,
    ) {
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::conjunction_opt => options.push(BlockOption::Conjunction(
                    self.ident(p.into_inner().nth(1).expect("norm")),
                )),
                Rule::disjunction_opt => options.push(BlockOption::Disjunction(
                    self.ident(p.into_inner().nth(1).expect("norm")),
                )),
                Rule::implication_opt => options.push(BlockOption::Implication(
                    self.ident(p.into_inner().nth(1).expect("norm")),
                )),
                Rule::activation_opt => options.push(self.activation_opt(p)),
                Rule::enabled_opt => {
                    let (on, span) = self.enabled_opt(p);
                    options.push(BlockOption::Enabled(on, span))
                }
                Rule::rule => rules.push(RuleItem::Rule(self.rule(p))),
                Rule::table => rules.push(RuleItem::Table(self.table(p))),
                _ => {}
            }
        }
    }

    fn activation_opt(&self, pair: Pair<'_, Rule>) -> BlockOption {
        let span = self.span(&pair);
        let mut inner = pair.into_inner().skip(1);
        let name = self.ident(inner.next().expect("activation"));
        let args = inner
            .find(|p| p.as_rule() == Rule::activation_args)
            .map(|p| self.activation_args(p))
            .unwrap_or_default();
        BlockOption::Activation { name, args, span }
    }

    fn activation_args(&self, pair: Pair<'_, Rule>) -> Vec<ActivationArg> {
        pair.into_inner()
            .filter_map(|p| match p.as_rule() {
                Rule::comparison => Some(ActivationArg::Comparison(
                    p.as_str().to_string(),
                    self.span(&p),
                )),
                Rule::expr => Some(ActivationArg::Number(self.expr(p))),
                _ => None,
            })
            .collect()
    }

    fn rule(&self, pair: Pair<'_, Rule>) -> Rule_ {
        let span = self.span(&pair);
        let mut antecedent = None;
        let mut consequents = Vec::new();
        let mut weight = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::antecedent => antecedent = Some(self.antecedent(p)),
                Rule::consequents => consequents = self.consequents(p),
                Rule::weight => weight = Some(self.weight(p)),
                _ => {}
            }
        }
        Rule_ {
            antecedent: antecedent.expect("a rule has a condition"),
            consequents,
            weight,
            span,
        }
    }

    fn weight(&self, pair: Pair<'_, Rule>) -> Expr {
        self.expr(pair.into_inner().nth(1).expect("weight"))
    }

    fn antecedent(&self, pair: Pair<'_, Rule>) -> Antecedent {
        self.disjunction(only(pair))
    }

    fn disjunction(&self, pair: Pair<'_, Rule>) -> Antecedent {
        self.fold(pair.into_inner(), Rule::conjunction, Antecedent::Or)
    }

    fn conjunction(&self, pair: Pair<'_, Rule>) -> Antecedent {
        self.fold(pair.into_inner(), Rule::negation, Antecedent::And)
    }

    /// Folds `a op b op c` to the left, as fuzzylite evaluates equal operators.
    fn fold(
        &self,
        pairs: Pairs<'_, Rule>,
        operand: Rule,
        make: fn(Box<Antecedent>, Box<Antecedent>) -> Antecedent,
    ) -> Antecedent {
        let mut acc: Option<Antecedent> = None;
        for p in pairs.filter(|p| p.as_rule() == operand) {
            let next = match operand {
                Rule::conjunction => self.conjunction(p),
                _ => self.negation(p),
            };
            acc = Some(match acc {
                None => next,
                Some(a) => make(Box::new(a), Box::new(next)),
            });
        }
        acc.expect("at least one operand")
    }

    fn negation(&self, pair: Pair<'_, Rule>) -> Antecedent {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let first = inner.next().expect("negation child");
        match first.as_rule() {
            Rule::kw_not => Antecedent::Not(
                Box::new(self.negation(inner.next().expect("negated"))),
                span,
            ),
            Rule::group => self.group(first),
            _ => Antecedent::Prop(self.proposition(first)),
        }
    }

    fn group(&self, pair: Pair<'_, Rule>) -> Antecedent {
        let inner = pair
            .into_inner()
            .find(|p| p.as_rule() == Rule::disjunction)
            .expect("group content");
        self.disjunction(inner)
    }

    fn proposition(&self, pair: Pair<'_, Rule>) -> Proposition {
        let span = self.span(&pair);
        let mut idents = Vec::new();
        let mut hedges = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::ident => idents.push(self.ident(p)),
                Rule::hedge => hedges.push(self.hedge(p)),
                _ => {}
            }
        }
        let mut idents = idents.into_iter();
        Proposition {
            var: idents.next().expect("the variable"),
            hedges,
            term: idents.next(),
            span,
        }
    }

    fn hedge(&self, pair: Pair<'_, Rule>) -> HedgeName {
        let span = self.span(&pair);
        let hedge = match only(pair).as_rule() {
            Rule::kw_not => Hedge::Not,
            Rule::kw_very => Hedge::Very,
            Rule::kw_somewhat => Hedge::Somewhat,
            Rule::kw_extremely => Hedge::Extremely,
            Rule::kw_seldom => Hedge::Seldom,
            _ => Hedge::Any,
        };
        HedgeName { hedge, span }
    }

    fn consequents(&self, pair: Pair<'_, Rule>) -> Vec<Consequent> {
        pair.into_inner()
            .filter(|p| p.as_rule() == Rule::consequent)
            .map(|p| self.consequent(p))
            .collect()
    }

    fn consequent(&self, pair: Pair<'_, Rule>) -> Consequent {
        let p = self.proposition(pair);
        Consequent {
            target: p.var,
            hedges: p.hedges,
            term: p.term,
            span: p.span,
        }
    }

    fn table(&self, pair: Pair<'_, Rule>) -> Table {
        let span = self.span(&pair);
        let mut lists = Vec::new();
        let mut rows = Vec::new();
        let mut header_end = span;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::ident_list => {
                    header_end = self.span(&p);
                    lists.push(self.ident_list(p));
                }
                Rule::table_row => rows.push(self.table_row(p)),
                _ => {}
            }
        }
        let mut lists = lists.into_iter();
        Table {
            inputs: lists.next().expect("table inputs"),
            outputs: lists.next().expect("table outputs"),
            rows,
            header_span: Span {
                end: header_end.end,
                ..span
            },
            span,
        }
    }

    fn table_row(&self, pair: Pair<'_, Rule>) -> TableRow {
        let mut span = self.span(&pair);
        let mut cells = Vec::new();
        let mut weight = None;
        let mut last_end = span.start;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::cells => {
                    last_end = self.span(&p).end;
                    cells.push(self.cells(p));
                }
                Rule::row_weight => {
                    last_end = self.span(&p).end;
                    let n = p
                        .into_inner()
                        .find(|q| q.as_rule() == Rule::number)
                        .expect("weight");
                    weight = Some(self.atom(n));
                }
                _ => {}
            }
        }
        // The row's span ends at its last cell, not at the newline or comment after it.
        span.end = last_end;
        let mut cells = cells.into_iter();
        TableRow {
            inputs: cells.next().expect("input cells"),
            outputs: cells.next().expect("output cells"),
            weight,
            span,
        }
    }

    fn cells(&self, pair: Pair<'_, Rule>) -> Vec<Cell> {
        pair.into_inner()
            .filter(|p| p.as_rule() == Rule::cell)
            .map(|p| self.cell(p))
            .collect()
    }

    fn cell(&self, pair: Pair<'_, Rule>) -> Cell {
        let span = self.span(&pair);
        let mut hedges = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::star => return Cell::Any(span),
                Rule::hedge => hedges.push(self.hedge(p)),
                Rule::ident => {
                    return Cell::Term {
                        hedges,
                        term: self.ident(p),
                        span,
                    }
                }
                _ => {}
            }
        }
        Cell::Any(span)
    }

    fn behaviours_block(&self, pair: Pair<'_, Rule>) -> BehavioursBlock {
        let span = self.span(&pair);
        let entries = pair
            .into_inner()
            .filter(|p| p.as_rule() == Rule::behaviour_entry)
            .map(|p| self.behaviour_entry(p))
            .collect();
        BehavioursBlock { entries, span }
    }

    fn behaviour_entry(&self, pair: Pair<'_, Rule>) -> BehaviourEntry {
        let mut inner = pair.into_inner();
        let name = self.ident(inner.next().expect("behaviour name"));
        let (path, path_span) =
            self.string(inner.find(|p| p.as_rule() == Rule::string).expect("path"));
        BehaviourEntry {
            name,
            path,
            path_span,
        }
    }

    fn call_args(&self, pair: Pair<'_, Rule>) -> Vec<Expr> {
        pair.into_inner()
            .filter(|p| p.as_rule() == Rule::expr)
            .map(|p| self.expr(p))
            .collect()
    }

    fn expr(&self, pair: Pair<'_, Rule>) -> Expr {
        self.sum(only(pair))
    }

    fn sum(&self, pair: Pair<'_, Rule>) -> Expr {
        self.binary_chain(pair, Rule::product)
    }

    fn product(&self, pair: Pair<'_, Rule>) -> Expr {
        self.binary_chain(pair, Rule::unary)
    }

    /// `a op b op c`, left-associative, for `sum` and `product`.
    fn binary_chain(&self, pair: Pair<'_, Rule>, operand: Rule) -> Expr {
        let mut acc: Option<Expr> = None;
        let mut op = BinOp::Add;
        for p in pair.into_inner() {
            let r = p.as_rule();
            if r == Rule::add_op || r == Rule::mul_op {
                op = match p.as_str() {
                    "+" => BinOp::Add,
                    "-" => BinOp::Sub,
                    "*" => BinOp::Mul,
                    "/" => BinOp::Div,
                    _ => BinOp::Rem,
                };
                continue;
            }
            let next = if operand == Rule::product {
                self.product(p)
            } else {
                self.unary(p)
            };
            acc = Some(match acc {
                None => next,
                Some(a) => {
                    let span = a.span.to(next.span);
                    Expr {
                        kind: ExprKind::Binary(op, Box::new(a), Box::new(next)),
                        span,
                    }
                }
            });
        }
        acc.expect("at least one operand")
    }

    fn unary(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let first = inner.next().expect("unary child");
        match first.as_rule() {
            Rule::neg_op => {
                let operand = self.unary(inner.next().expect("operand"));
                if first.as_str() == "+" {
                    return operand;
                }
                Expr {
                    kind: ExprKind::Neg(Box::new(operand)),
                    span,
                }
            }
            _ => self.power(first),
        }
    }

    fn power(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let mut inner = pair
            .into_inner()
            .filter(|p| !matches!(p.as_rule(), Rule::caret | Rule::lparen | Rule::rparen));
        let base = self.atom(inner.next().expect("base"));
        match inner.next() {
            Some(exp) => Expr {
                kind: ExprKind::Binary(BinOp::Pow, Box::new(base), Box::new(self.unary(exp))),
                span,
            },
            None => base,
        }
    }

    fn atom(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::number => Expr {
                // The grammar accepts only digits, one point and an exponent, which
                // `f64::from_str` always parses (an overflow gives infinity).
                kind: ExprKind::Number(pair.as_str().parse().unwrap_or(f64::NAN)),
                span,
            },
            Rule::ident => Expr {
                kind: ExprKind::Name(pair.as_str().to_string()),
                span,
            },
            Rule::call => self.call(pair),
            Rule::expr => self.expr(pair),
            // The parentheses of `( expr )` are their own pairs.
            _ => Expr {
                kind: ExprKind::Number(f64::NAN),
                span,
            },
        }
    }

    fn call(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = inner.next().expect("function name");
        let name_span = self.span(&name);
        let args = inner
            .find(|p| p.as_rule() == Rule::call_args)
            .map(|p| self.call_args(p))
            .unwrap_or_default();
        Expr {
            kind: ExprKind::Call(name.as_str().to_string(), name_span, args),
            span,
        }
    }
}

/// The AST's rule, renamed here because pest's `Rule` enum takes the name.
type Rule_ = super::ast::Rule;
