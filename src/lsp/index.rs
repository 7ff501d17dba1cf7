//! What one `.fz` file defines and names, read from its AST: the variables and terms it
//! declares, the files it uses, the behaviours it names, and every place where it writes
//! a variable's, a term's or a behaviour's name. Names are not resolved here; the
//! workspace resolves them across `use`.

use crate::check::resolve_path;
use crate::front::fz::ast::{self, Antecedent, Cell, ExprKind, Item, RuleItem, ShapeArg};
use crate::source::{FileId, Span};

/// One file's definitions and name occurrences.
#[derive(Debug, Clone)]
pub(crate) struct FileIndex {
    pub kind: ast::FileKind,
    pub name: ast::Ident,
    pub vars: Vec<VarDef>,
    pub uses: Vec<UseRef>,
    pub behaviours: Vec<BehaviourDef>,
    /// Every occurrence of a name that refers to something defined elsewhere in the file
    /// or in another file, in text order.
    pub refs: Vec<Ref>,
    /// Rule blocks and contexts: a name (`rules`, `rules braking`, `contexts`) and where.
    pub blocks: Vec<(String, Span)>,
}

/// A declared variable; a declaration of several names gives one per name, sharing
/// their terms.
#[derive(Debug, Clone)]
pub(crate) struct VarDef {
    pub name: ast::Ident,
    pub role: ast::VarRole,
    pub memory: bool,
    /// The universe as written: `0 .. 5`.
    pub universe: String,
    pub unit: Option<String>,
    pub terms: Vec<TermDef>,
    /// The whole declaration.
    pub span: Span,
}

/// A term of a variable.
#[derive(Debug, Clone)]
pub struct TermDef {
    pub name: ast::Ident,
    /// The shape and its parameters as written: `trapezoid(0, 0, 0.15, 0.35)`, with
    /// `height h` when it has one.
    pub shape: String,
    pub span: Span,
}

/// `use "motion.fz"`.
#[derive(Debug, Clone)]
pub(crate) struct UseRef {
    /// The path resolved from the file that names it.
    pub path: String,
    pub path_span: Span,
}

/// A supervisor's `goal_reaching = "goal.fz"`.
#[derive(Debug, Clone)]
pub(crate) struct BehaviourDef {
    pub name: ast::Ident,
    /// The behaviour's file, resolved from the supervisor's.
    pub path: String,
    pub path_span: Span,
}

/// One occurrence of a name.
#[derive(Debug, Clone)]
pub(crate) enum Ref {
    /// A variable: `distance` in `distance is near`, a table's column, a formula's name.
    Var(ast::Ident),
    /// A term of the variable `var`: `near` in `distance is near`, a table's cell.
    Term { var: String, term: ast::Ident },
    /// A behaviour in a supervisor's contexts: `then goal_reaching`.
    Behaviour(ast::Ident),
}

impl Ref {
    /// The name written and where.
    pub fn ident(&self) -> &ast::Ident {
        match self {
            Ref::Var(i) | Ref::Behaviour(i) => i,
            Ref::Term { term, .. } => term,
        }
    }
}

/// Parses `.fz` text into its index; `None` when it does not parse (or is not `.fz`).
pub(crate) fn index_text(path: &str, text: &str) -> Option<FileIndex> {
    let lower = path.to_ascii_lowercase();
    if [".fll", ".fis", ".fcl"].iter().any(|e| lower.ends_with(e)) {
        return None;
    }
    let file = crate::front::fz::parse(FileId(0), text).ok()?;
    Some(build(path, text, &file))
}

fn build(path: &str, text: &str, file: &ast::File) -> FileIndex {
    let mut ix = FileIndex {
        kind: file.kind,
        name: file.name.clone(),
        vars: Vec::new(),
        uses: Vec::new(),
        behaviours: Vec::new(),
        refs: Vec::new(),
        blocks: Vec::new(),
    };
    let slice = |s: Span| text.get(s.range()).unwrap_or("").to_string();
    for item in &file.items {
        match item {
            Item::Profile(_) => {}
            Item::Use(u) => ix.uses.push(UseRef {
                path: resolve_path(path, &u.path),
                path_span: u.path_span,
            }),
            Item::Variable(decl) => {
                let terms: Vec<TermDef> = decl
                    .terms
                    .iter()
                    .map(|t| TermDef {
                        name: t.name.clone(),
                        // From the shape's name to the end of the definition.
                        shape: slice(Span {
                            start: t.shape.span.start,
                            ..t.span
                        }),
                        span: t.span,
                    })
                    .collect();
                for name in &decl.names {
                    ix.vars.push(VarDef {
                        name: name.clone(),
                        role: decl.role,
                        memory: decl.memory.is_some(),
                        universe: slice(decl.universe.span),
                        unit: decl.unit.as_ref().map(|u| u.name.clone()),
                        terms: terms.clone(),
                        span: decl.span,
                    });
                }
                for t in &decl.terms {
                    for arg in &t.args {
                        match arg {
                            ShapeArg::Expr(e) => names_in(e, &mut ix.refs),
                            ShapeArg::Point(a, b, _) => {
                                names_in(a, &mut ix.refs);
                                names_in(b, &mut ix.refs);
                            }
                        }
                    }
                }
            }
            Item::Rules(block) | Item::Contexts(block) => {
                let label = match (&block.name, matches!(item, Item::Contexts(_))) {
                    (_, true) => "contexts".to_string(),
                    (Some(n), false) => format!("rules {}", n.name),
                    (None, false) => "rules".to_string(),
                };
                ix.blocks.push((label, block.span));
                for rule in &block.rules {
                    match rule {
                        RuleItem::Rule(r) => rule_refs(r, &mut ix.refs),
                        RuleItem::Table(t) => table_refs(t, &mut ix.refs),
                    }
                }
            }
            Item::Behaviours(b) => {
                for e in &b.entries {
                    ix.behaviours.push(BehaviourDef {
                        name: e.name.clone(),
                        path: resolve_path(path, &e.path),
                        path_span: e.path_span,
                    });
                }
            }
        }
    }
    ix.refs.sort_by_key(|r| r.ident().span.start);
    ix
}

fn rule_refs(r: &ast::Rule, refs: &mut Vec<Ref>) {
    let mut stack = vec![&r.antecedent];
    while let Some(a) = stack.pop() {
        match a {
            Antecedent::Prop(p) => {
                refs.push(Ref::Var(p.var.clone()));
                if let Some(t) = &p.term {
                    refs.push(Ref::Term {
                        var: p.var.name.clone(),
                        term: t.clone(),
                    });
                }
            }
            Antecedent::Not(inner, _) => stack.push(inner),
            Antecedent::And(a, b) | Antecedent::Or(a, b) => {
                stack.push(a);
                stack.push(b);
            }
        }
    }
    for c in &r.consequents {
        match &c.term {
            Some(t) => {
                refs.push(Ref::Var(c.target.clone()));
                refs.push(Ref::Term {
                    var: c.target.name.clone(),
                    term: t.clone(),
                });
            }
            None => refs.push(Ref::Behaviour(c.target.clone())),
        }
    }
    if let Some(w) = &r.weight {
        names_in(w, refs);
    }
}

fn table_refs(t: &ast::Table, refs: &mut Vec<Ref>) {
    for v in t.inputs.iter().chain(&t.outputs) {
        refs.push(Ref::Var(v.clone()));
    }
    for row in &t.rows {
        let columns = t.inputs.iter().zip(&row.inputs);
        let columns = columns.chain(t.outputs.iter().zip(&row.outputs));
        for (var, cell) in columns {
            if let Cell::Term { term, .. } = cell {
                refs.push(Ref::Term {
                    var: var.name.clone(),
                    term: term.clone(),
                });
            }
        }
    }
}

/// Names in a formula that may be variables (`function(distance * 2)`); the workspace
/// keeps those that are.
fn names_in(e: &ast::Expr, refs: &mut Vec<Ref>) {
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Number(_) => {}
            ExprKind::Name(n) => refs.push(Ref::Var(ast::Ident {
                name: n.clone(),
                span: e.span,
            })),
            ExprKind::Neg(a) => stack.push(a),
            ExprKind::Binary(_, a, b) => {
                stack.push(a);
                stack.push(b);
            }
            ExprKind::Call(_, _, args) => stack.extend(args),
        }
    }
}
