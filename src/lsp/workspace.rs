//! The files the server knows, indexed once per request, and names resolved across
//! `use` as the checker resolves them: a file sees its own variables and those of every
//! module it uses (and theirs), a supervisor its behaviours.
//!
//! A symbol is known by where it is defined ([`Key`]), so that the same variable reached
//! through two files, or a term shared by the variables of one declaration, is one.

use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use super::index::{index_text, BehaviourDef, FileIndex, Ref, VarDef};
use super::text::LineIndex;
use crate::check::MAX_USE_DEPTH;
use crate::source::Span;

/// Where the text of a file comes from: an open document's, or the file's.
pub(crate) trait Sources {
    /// The text at `path`, and whether it is an open document (an editor's text, whose
    /// byte-order mark is a column) rather than a file read from disk.
    fn text(&mut self, path: &str) -> Option<(String, bool)>;
}

/// A symbol, by the file and offset of its defining name.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) enum Key {
    /// A variable declared at `at` in `path`.
    Var { path: String, at: u32 },
    /// A term defined at `at` in `path`.
    Term { path: String, at: u32 },
    /// A behaviour named at `at` in the supervisor `path`.
    Behaviour { path: String, at: u32 },
    /// A file, named by a `use` or a behaviour's entry.
    File(String),
}

/// One known file: its lines and, when it parses, its index.
#[derive(Debug)]
pub(crate) struct Known {
    pub lines: LineIndex,
    pub index: Option<FileIndex>,
}

/// A variable visible in a file: the file that declares it and its place there.
#[derive(Debug, Clone)]
pub(crate) struct VarLoc {
    pub path: String,
    pub var: usize,
}

/// The files of one request.
pub(crate) struct Workspace<'a> {
    sources: &'a mut dyn Sources,
    cache: HashMap<String, Option<Rc<Known>>>,
    scopes: HashMap<String, Rc<HashMap<String, VarLoc>>>,
}

impl<'a> Workspace<'a> {
    pub fn new(sources: &'a mut dyn Sources) -> Workspace<'a> {
        Workspace {
            sources,
            cache: HashMap::new(),
            scopes: HashMap::new(),
        }
    }

    /// The file at `path`, read and indexed once.
    pub fn file(&mut self, path: &str) -> Option<Rc<Known>> {
        if let Some(k) = self.cache.get(path) {
            return k.clone();
        }
        let known = self.sources.text(path).map(|(text, open)| {
            let lines = if open {
                LineIndex::new(&text)
            } else {
                LineIndex::from_disk(&text)
            };
            Rc::new(Known {
                index: index_text(path, &text),
                lines,
            })
        });
        self.cache.insert(path.to_string(), known.clone());
        known
    }

    /// The index of the file at `path`, when it parses.
    pub fn index(&mut self, path: &str) -> Option<Rc<Known>> {
        self.file(path).filter(|k| k.index.is_some())
    }

    /// The variables `path` sees, by name: those of the modules it uses, then its own.
    pub fn scope(&mut self, path: &str) -> Rc<HashMap<String, VarLoc>> {
        self.scope_at(path, &mut Vec::new())
    }

    fn scope_at(&mut self, path: &str, stack: &mut Vec<String>) -> Rc<HashMap<String, VarLoc>> {
        if let Some(s) = self.scopes.get(path) {
            return s.clone();
        }
        let mut scope = HashMap::new();
        // A cycle of `use`s, or a chain too long, sees no further (the checker reports it).
        if stack.iter().any(|p| p == path) || stack.len() >= MAX_USE_DEPTH {
            return Rc::new(scope);
        }
        if let Some(known) = self.index(path) {
            let ix = known.index.as_ref().expect("indexed");
            stack.push(path.to_string());
            for u in &ix.uses {
                let theirs = self.scope_at(&u.path, stack);
                for (name, loc) in theirs.iter() {
                    scope.entry(name.clone()).or_insert_with(|| loc.clone());
                }
            }
            stack.pop();
            for (i, v) in ix.vars.iter().enumerate() {
                scope.entry(v.name.name.clone()).or_insert(VarLoc {
                    path: path.to_string(),
                    var: i,
                });
            }
        }
        let scope = Rc::new(scope);
        self.scopes.insert(path.to_string(), scope.clone());
        scope
    }

    /// The variable `loc` points at.
    pub fn var(&mut self, loc: &VarLoc) -> Option<VarDef> {
        let known = self.index(&loc.path)?;
        known.index.as_ref()?.vars.get(loc.var).cloned()
    }

    /// The behaviour of the supervisor at `path` whose name starts at `at`.
    pub fn behaviour(&mut self, path: &str, at: u32) -> Option<BehaviourDef> {
        let known = self.index(path)?;
        let ix = known.index.as_ref()?;
        ix.behaviours
            .iter()
            .find(|b| b.name.span.start == at)
            .cloned()
    }

    /// What a name written in `path` refers to.
    pub(crate) fn resolve(&mut self, path: &str, r: &Ref) -> Option<Key> {
        match r {
            Ref::Var(i) => {
                let loc = self.scope(path).get(&i.name)?.clone();
                let v = self.var(&loc)?;
                Some(Key::Var {
                    path: loc.path,
                    at: v.name.span.start,
                })
            }
            Ref::Term { var, term } => {
                let loc = self.scope(path).get(var)?.clone();
                let v = self.var(&loc)?;
                let t = v.terms.iter().find(|t| t.name.name == term.name)?;
                Some(Key::Term {
                    path: loc.path,
                    at: t.name.span.start,
                })
            }
            Ref::Behaviour(i) => {
                let known = self.index(path)?;
                let b = known
                    .index
                    .as_ref()?
                    .behaviours
                    .iter()
                    .find(|b| b.name.name == i.name)?;
                Some(Key::Behaviour {
                    path: path.to_string(),
                    at: b.name.span.start,
                })
            }
        }
    }

    /// The symbol whose name (or file path) is under byte `offset` of `path`, and the
    /// span of that name.
    pub fn at(&mut self, path: &str, offset: usize) -> Option<(Span, Key)> {
        let known = self.index(path)?;
        let ix = known.index.as_ref()?;
        let offset = offset as u32;
        let under = |s: Span| s.start <= offset && offset <= s.end;
        for v in &ix.vars {
            if under(v.name.span) {
                let key = Key::Var {
                    path: path.to_string(),
                    at: v.name.span.start,
                };
                return Some((v.name.span, key));
            }
            for t in &v.terms {
                if under(t.name.span) {
                    let key = Key::Term {
                        path: path.to_string(),
                        at: t.name.span.start,
                    };
                    return Some((t.name.span, key));
                }
            }
        }
        for b in &ix.behaviours {
            if under(b.name.span) {
                let key = Key::Behaviour {
                    path: path.to_string(),
                    at: b.name.span.start,
                };
                return Some((b.name.span, key));
            }
            if under(b.path_span) {
                return Some((b.path_span, Key::File(b.path.clone())));
            }
        }
        for u in &ix.uses {
            if under(u.path_span) {
                return Some((u.path_span, Key::File(u.path.clone())));
            }
        }
        let r = ix.refs.iter().find(|r| under(r.ident().span))?.clone();
        let key = self.resolve(path, &r)?;
        Some((r.ident().span, key))
    }

    /// Where `key` is defined: a file and the span of its name (the start of a file).
    pub fn definition(&mut self, key: &Key) -> Option<(String, Span)> {
        match key {
            Key::Var { path, at } | Key::Term { path, at } => {
                let known = self.index(path)?;
                let ix = known.index.as_ref()?;
                let names = ix
                    .vars
                    .iter()
                    .flat_map(|v| std::iter::once(&v.name).chain(v.terms.iter().map(|t| &t.name)));
                let span = names.map(|n| n.span).find(|s| s.start == *at)?;
                Some((path.clone(), span))
            }
            Key::Behaviour { path, at } => {
                let b = self.behaviour(path, *at)?;
                Some(self.file_start(&b.path))
            }
            Key::File(p) => Some(self.file_start(p)),
        }
    }

    /// A file's header name (`behaviour goal_reaching`), or its start.
    fn file_start(&mut self, path: &str) -> (String, Span) {
        let zero = Span::new(crate::source::FileId(0), 0, 0);
        let span = self
            .index(path)
            .and_then(|k| k.index.as_ref().map(|ix| ix.name.span))
            .unwrap_or(zero);
        (path.to_string(), span)
    }

    /// Every file reachable from `roots` by `use` and by a supervisor's behaviours, the
    /// roots first.
    pub(crate) fn closure(&mut self, roots: &[String]) -> Vec<String> {
        let mut seen: HashSet<String> = HashSet::new();
        let mut order = Vec::new();
        let mut todo: Vec<String> = roots.iter().rev().cloned().collect();
        while let Some(p) = todo.pop() {
            if !seen.insert(p.clone()) {
                continue;
            }
            if let Some(known) = self.index(&p) {
                let ix = known.index.as_ref().expect("indexed");
                let named = ix.uses.iter().map(|u| &u.path);
                let named = named.chain(ix.behaviours.iter().map(|b| &b.path));
                todo.extend(named.filter(|n| !seen.contains(*n)).cloned());
            }
            order.push(p);
        }
        order
    }

    /// Every place among `files` where `key` is written: its definition, then the names
    /// that refer to it, file by file.
    pub(crate) fn occurrences(&mut self, key: &Key, files: &[String]) -> Vec<(String, Span)> {
        let mut out = Vec::new();
        let mut seen = HashSet::new();
        for path in files {
            if !seen.insert(path.clone()) {
                continue;
            }
            let Some(known) = self.index(path) else {
                continue;
            };
            let ix = known.index.as_ref().expect("indexed");
            match key {
                Key::Var { path: p, .. } | Key::Term { path: p, .. } if p == path => {
                    if let Some((_, span)) = self.definition(key) {
                        out.push((path.clone(), span));
                    }
                }
                Key::Behaviour { path: p, at } if p == path => {
                    if let Some(b) = ix.behaviours.iter().find(|b| b.name.span.start == *at) {
                        out.push((path.clone(), b.name.span));
                    }
                }
                _ => {}
            }
            for r in &ix.refs {
                if self.resolve(path, r).as_ref() == Some(key) {
                    out.push((path.clone(), r.ident().span));
                }
            }
        }
        out
    }
}
