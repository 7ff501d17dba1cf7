//! AST to Model: resolves names into typed ids, evaluates constants, fills defaults, and
//! reports every problem of a file, sorted by position, not only the first.
//!
//! Reading files goes through a [`Loader`] the caller supplies, so this module does no
//! IO: the command line reads from disk, `fzc demo` from the rules embedded in the
//! binary, tests from memory.

mod allow;
mod consts;
mod error;
mod rules;
pub(crate) mod suggest;

/// The candidate closest to a name, if close enough to be a likely typo: the "did you mean"
/// of every diagnostic, for the command line's own messages.
pub use suggest::best as closest_name;
mod terms;
mod usage;
mod vars;

use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use crate::diag::{self, Code, Diagnostic, Severity};
use crate::front::fz::ast;
use crate::model::*;
use crate::source::{FileId, SourceMap, Span};
pub use error::Error;

/// The most diagnostics one check reports; the last says how many more there were.
pub(crate) const MAX_DIAGNOSTICS: usize = 200;

/// Reads the files a check needs: the root, and every file a `use` or a `behaviours`
/// block names.
pub trait Loader {
    /// The bytes at `path`, or why they cannot be read.
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String>;

    /// A name of the file at `path` that every path to it shares (through links, the
    /// canonical path), where the loader knows one; `None`: the path, normalised.
    fn identity(&mut self, _path: &str) -> Option<String> {
        None
    }
}

/// A loader over files held in memory, keyed by path.
#[derive(Debug, Default, Clone)]
pub struct MemoryLoader {
    pub files: HashMap<String, Vec<u8>>,
}

impl MemoryLoader {
    pub fn new() -> MemoryLoader {
        MemoryLoader::default()
    }

    pub fn with(mut self, path: &str, text: &str) -> MemoryLoader {
        self.files.insert(normalize(path), text.as_bytes().to_vec());
        self
    }
}

impl Loader for MemoryLoader {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        self.files
            .get(&normalize(path))
            .cloned()
            .ok_or_else(|| "no such file".to_string())
    }
}

/// What checking a file gives: the Model when there was no error, every diagnostic, and
/// the sources they point into.
#[derive(Debug)]
pub struct Checked {
    pub model: Option<Model>,
    pub diagnostics: Vec<Diagnostic>,
    pub sources: SourceMap,
}

impl Checked {
    pub fn has_errors(&self) -> bool {
        self.diagnostics
            .iter()
            .any(|d| d.severity == Severity::Error)
    }
}

/// Checks the file at `path` and every file it names. `Err` only when `path` itself
/// cannot be read.
pub fn check_file(path: &str, loader: &mut dyn Loader) -> Result<Checked, String> {
    let bytes = loader.read(path)?;
    let mut session = Session {
        loader,
        sources: SourceMap::new(),
        diags: Vec::new(),
        allowances: Vec::new(),
        cache: HashMap::new(),
        stack: Vec::new(),
        entered_at: Vec::new(),
    };
    let key = session.key(path);
    let model = session.check_bytes(path, key, bytes);
    let root = FileId(0);
    let mut diagnostics = session.diags;
    diagnostics.retain(|d| !allow::allowed(&session.allowances, d));
    // Warnings belong to the checked file only: never to what a module exports or a
    // behaviour file holds (checking that file itself reports them).
    diagnostics.retain(|d| {
        d.severity == Severity::Error || d.primary_span().is_none_or(|s| s.file == root)
    });
    diag::sort(&mut diagnostics);
    // A module's problem is found again by each file that uses it: report it once.
    diagnostics.dedup();
    if diagnostics.len() > MAX_DIAGNOSTICS {
        let more = diagnostics.len() - MAX_DIAGNOSTICS;
        diagnostics.truncate(MAX_DIAGNOSTICS);
        if let Some(last) = diagnostics.last_mut() {
            last.notes
                .push(format!("{more} more diagnostics are not shown"));
        }
    }
    let has_errors = diagnostics.iter().any(|d| d.is_error());
    Ok(Checked {
        model: if has_errors { None } else { model },
        diagnostics,
        sources: session.sources,
    })
}

/// Checks text given directly, with `loader` for the files it names.
pub fn check_text(path: &str, text: &str, loader: &mut dyn Loader) -> Checked {
    let mut with_root = RootLoader {
        path: normalize(path),
        text: text.as_bytes(),
        rest: loader,
    };
    check_file(path, &mut with_root).expect("the root text is in memory")
}

struct RootLoader<'a> {
    path: String,
    text: &'a [u8],
    rest: &'a mut dyn Loader,
}

impl Loader for RootLoader<'_> {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        if normalize(path) == self.path {
            Ok(self.text.to_vec())
        } else {
            self.rest.read(path)
        }
    }

    fn identity(&mut self, path: &str) -> Option<String> {
        self.rest.identity(path)
    }
}

/// An IO error in words, without the operating system's error number.
pub fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        std::io::ErrorKind::IsADirectory => "it is a directory".into(),
        _ => {
            let s = e.to_string();
            match s.find(" (os error") {
                Some(i) => s[..i].to_string(),
                None => s,
            }
        }
    }
}

/// `base`'s directory joined with `relative`, normalised lexically.
pub fn resolve_path(base: &str, relative: &str) -> String {
    if relative.starts_with('/') {
        return normalize(relative);
    }
    let dir = match base.rfind('/') {
        Some(i) => &base[..=i],
        None => "",
    };
    normalize(&format!("{dir}{relative}"))
}

/// Removes `.` and `name/..` segments without touching the file system.
pub fn normalize(path: &str) -> String {
    let absolute = path.starts_with('/');
    let mut parts: Vec<&str> = Vec::new();
    for seg in path.split('/') {
        match seg {
            "" | "." => {}
            ".." if parts.last().is_some_and(|p| *p != "..") => {
                parts.pop();
            }
            s => parts.push(s),
        }
    }
    let joined = parts.join("/");
    if absolute {
        format!("/{joined}")
    } else {
        joined
    }
}

/// The most files one chain of `use`s (and behaviours' files) may hold, the first
/// included.
pub(crate) const MAX_USE_DEPTH: usize = 256;

/// The most samples a defuzzifier's resolution asks for: a million samples of every
/// output at every evaluation is a second of work per thousand rows, not a hang.
pub(crate) const MAX_RESOLUTION: u32 = 1_000_000;

/// State shared by the files of one check.
struct Session<'a> {
    loader: &'a mut dyn Loader,
    sources: SourceMap,
    diags: Vec<Diagnostic>,
    /// The warnings each file allows where they are written (`// fzc: allow(W004)`).
    allowances: Vec<allow::Allowance>,
    /// Checked modules and behaviours by normalised path; `None` when they had errors.
    cache: HashMap<String, Option<Rc<Model>>>,
    /// The files being checked, outermost first, for cycle detection: each one's key
    /// (see [`Session::key`]) and its path as named.
    stack: Vec<(String, String)>,
    /// Where each file on the stack after the first was named.
    entered_at: Vec<Span>,
}

impl Session<'_> {
    fn error(&mut self, e: Error) {
        self.diags.push(e.into());
    }

    /// What identifies the file at `path` in the cache and the stack: one key for every
    /// path to one file, so that a module reached through a link and through its own
    /// path is one module (not two that define the same names).
    fn key(&mut self, path: &str) -> String {
        self.loader
            .identity(path)
            .unwrap_or_else(|| normalize(path))
    }

    /// Checks a file named at `at` by a `use` or a `behaviours` entry, once per file.
    fn check_named(&mut self, path: &str, at: Span) -> Option<Rc<Model>> {
        let key = self.key(path);
        // Each file of a chain is a level of recursion here.
        if self.stack.len() >= MAX_USE_DEPTH {
            self.error(Error::UseTooDeep { span: at });
            return None;
        }
        if let Some(i) = self.stack.iter().position(|(k, _)| *k == key) {
            let mut chain: Vec<String> = self.stack[i..].iter().map(|(_, p)| p.clone()).collect();
            chain.push(normalize(path));
            // The `use`s that led from the first file of the cycle to this one.
            let earlier = self.entered_at[i..].to_vec();
            self.error(Error::UseCycle {
                chain,
                span: at,
                earlier,
            });
            return None;
        }
        if let Some(done) = self.cache.get(&key) {
            return done.clone();
        }
        let model = match self.loader.read(path) {
            Ok(bytes) => {
                self.entered_at.push(at);
                let m = self.check_bytes(path, key.clone(), bytes).map(Rc::new);
                self.entered_at.pop();
                m
            }
            Err(reason) => {
                self.error(Error::MissingFile {
                    path: path.to_string(),
                    reason,
                    span: at,
                });
                None
            }
        };
        self.cache.insert(key, model.clone());
        model
    }

    /// Checks the text of the file at `path`, known by `key` (see [`Session::key`]).
    fn check_bytes(&mut self, path: &str, key: String, bytes: Vec<u8>) -> Option<Model> {
        let text = match String::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let at = e.utf8_error().valid_up_to();
                let lossy = String::from_utf8_lossy(e.as_bytes()).into_owned();
                // The lossy text has the same prefix, so `at` points at the bad byte.
                let id = self.sources.add(path, lossy);
                self.diags.push(
                    Diagnostic::new(
                        Code::InvalidUtf8,
                        Span::new(id, at, at + 1),
                        "the file is not valid UTF-8",
                    )
                    .with_label("this byte does not start a UTF-8 character")
                    .with_help("save the file as UTF-8"),
                );
                return None;
            }
        };
        let id = self.sources.add(path, text);
        let parsed = crate::front::parse_source(id, path, &self.sources.get(id).text);
        let mut file = match parsed {
            Ok(f) => f,
            Err(ds) => {
                self.diags.extend(ds);
                return None;
            }
        };
        self.diags.append(&mut file.warnings);
        let (allowances, errors) = allow::allowances(id, self.sources.get(id), &file);
        self.allowances.extend(allowances);
        self.diags.extend(errors);
        self.stack.push((key, normalize(path)));
        let before = self.diags.iter().filter(|d| d.is_error()).count();
        let model = FileChecker::new(self, path, &file).run();
        self.stack.pop();
        let after = self.diags.iter().filter(|d| d.is_error()).count();
        (after == before).then_some(model)
    }
}

/// A name in a file's scope.
#[derive(Debug, Clone, Copy)]
enum Binding {
    Var(VarRef),
    Behaviour(BehaviourId),
}

/// Checks one file; its side tables record what the rules use.
struct FileChecker<'s, 'a> {
    session: &'s mut Session<'a>,
    path: String,
    file: &'s ast::File,
    profile: Profile,
    inputs: Vec<Variable>,
    outputs: Vec<OutputVariable>,
    names: HashMap<String, (Binding, Span)>,
    behaviours: Vec<Behaviour>,
    blocks: Vec<RuleBlock>,
    contexts: Option<RuleBlock>,
    /// Terms and variables some rule, cell or formula uses.
    used_terms: HashSet<(VarRef, TermId)>,
    used_vars: HashSet<VarRef>,
    used_behaviours: HashSet<BehaviourId>,
    /// Outputs some conclusion sets (reading one in a condition does not count).
    set_outputs: HashSet<OutputId>,
    /// Behaviours whose entry failed: contexts naming them are not reported again.
    failed_behaviours: HashSet<String>,
    /// A `use` of this file failed: unknown names may be that module's.
    use_failed: bool,
    /// Errors reported while checking this file, so that warnings about unused items,
    /// which such errors often cause, are left out.
    errors: usize,
    /// Formulas of `function` terms, resolved once every variable is known.
    pending_formulas: Vec<(VarRef, TermId, &'s ast::Expr)>,
    /// `linear` terms, whose coefficient count depends on the number of inputs.
    pending_linear: Vec<(VarRef, Span, usize)>,
    /// Variables with a term that failed to check: no coverage warning for them.
    broken_vars: HashSet<String>,
}

impl<'s, 'a> FileChecker<'s, 'a> {
    fn new(session: &'s mut Session<'a>, path: &str, file: &'s ast::File) -> Self {
        FileChecker {
            session,
            path: path.to_string(),
            file,
            profile: Profile::default(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            names: HashMap::new(),
            behaviours: Vec::new(),
            blocks: Vec::new(),
            contexts: None,
            used_terms: HashSet::new(),
            used_vars: HashSet::new(),
            used_behaviours: HashSet::new(),
            set_outputs: HashSet::new(),
            failed_behaviours: HashSet::new(),
            use_failed: false,
            errors: 0,
            pending_formulas: Vec::new(),
            pending_linear: Vec::new(),
            broken_vars: HashSet::new(),
        }
    }

    fn error(&mut self, e: Error) {
        let d: Diagnostic = e.into();
        if d.is_error() {
            self.errors += 1;
        }
        self.session.diags.push(d);
    }

    fn kind_name(&self) -> &'static str {
        self.file.kind.keyword()
    }

    fn run(mut self) -> Model {
        let file = self.file;
        let mut profile_at: Option<Span> = None;
        // Pass 1: profile, uses and variables, so rules may name what comes after them.
        for item in &file.items {
            match item {
                ast::Item::Profile(name) => {
                    if let Some(prev) = profile_at {
                        self.error(Error::Redefinition {
                            what: "profile",
                            name: name.name.clone(),
                            previous: prev,
                            current: name.span,
                        });
                    }
                    profile_at = Some(name.span);
                    match Profile::ALL.iter().find(|(n, _)| *n == name.name) {
                        Some((_, p)) => self.profile = *p,
                        None => self.error(Error::Unknown {
                            kind: error::NameKind::Profile,
                            name: name.name.clone(),
                            span: name.span,
                            candidates: Profile::ALL.iter().map(|(n, _)| n.to_string()).collect(),
                            context: None,
                        }),
                    }
                }
                ast::Item::Use(u) => self.use_module(u),
                ast::Item::Variable(decl) => self.variable(decl),
                _ => {}
            }
        }
        self.resolve_pending();
        // Pass 2: behaviours, then rule blocks and contexts.
        let mut behaviours_at: Option<Span> = None;
        for item in &file.items {
            if let ast::Item::Behaviours(b) = item {
                if self.file.kind != ast::FileKind::Supervisor {
                    let keyword = Span {
                        end: b.span.start + "behaviours".len() as u32,
                        ..b.span
                    };
                    self.misplaced(
                        "a `behaviours` block",
                        keyword,
                        "only a supervisor names behaviours",
                    );
                    continue;
                }
                if let Some(prev) = behaviours_at {
                    self.error(Error::Redefinition {
                        what: "`behaviours` block",
                        name: "behaviours".into(),
                        previous: prev,
                        current: b.span,
                    });
                }
                behaviours_at = Some(b.span);
                self.behaviours_block(b);
            }
        }
        for item in &file.items {
            match item {
                ast::Item::Rules(block) => {
                    if matches!(
                        self.file.kind,
                        ast::FileKind::Module | ast::FileKind::Supervisor
                    ) {
                        let help = if self.file.kind == ast::FileKind::Module {
                            "a module holds variables only; write rules in the behaviour that uses it"
                        } else {
                            "a supervisor's rules are its `contexts`"
                        };
                        self.misplaced("a `rules` block", block.keyword, help);
                        continue;
                    }
                    if let Some(b) = self.rule_block(block, false) {
                        self.blocks.push(b);
                    }
                }
                ast::Item::Contexts(block) => {
                    if self.file.kind != ast::FileKind::Supervisor {
                        self.misplaced(
                            "a `contexts` block",
                            block.keyword,
                            "only a supervisor has contexts",
                        );
                        continue;
                    }
                    if let Some(prev) = &self.contexts {
                        let previous = prev.span;
                        self.error(Error::Redefinition {
                            what: "`contexts` block",
                            name: "contexts".into(),
                            previous,
                            current: block.keyword,
                        });
                        continue;
                    }
                    self.contexts = self.rule_block(block, true);
                }
                _ => {}
            }
        }
        self.duplicate_block_names();
        self.operators_needed();
        self.report_unused();
        Model {
            kind: file.kind,
            name: file.name.name.clone(),
            path: self.path.clone(),
            profile: self.profile,
            inputs: self.inputs,
            outputs: self.outputs,
            blocks: self.blocks,
            behaviours: self.behaviours,
            contexts: self.contexts,
        }
    }

    fn misplaced(&mut self, item: &'static str, span: Span, help: &str) {
        let kind = self.kind_name();
        self.error(Error::Misplaced {
            item,
            kind,
            span,
            help: help.to_string(),
        });
    }

    fn use_module(&mut self, u: &ast::UseItem) {
        let path = resolve_path(&self.path, &u.path);
        let Some(module) = self.session.check_named(&path, u.path_span) else {
            // Its variables are unknown now; the names rules take from it are not
            // reported again.
            self.use_failed = true;
            return;
        };
        if module.kind != ast::FileKind::Module {
            self.error(Error::WrongFileKind {
                path: u.path.clone(),
                expected: "module",
                found: module.kind.keyword(),
                span: u.path_span,
            });
            return;
        }
        for v in &module.inputs {
            self.import_var(v.clone(), None);
        }
        for o in &module.outputs {
            self.import_var(o.var.clone(), Some(o.clone()));
        }
    }

    /// Adds a variable from a module; the same variable reached twice is one.
    fn import_var(&mut self, mut var: Variable, output: Option<OutputVariable>) {
        if let Some((_, prev)) = self.names.get(&var.name) {
            if *prev == var.span {
                return;
            }
        }
        var.local = false;
        match output {
            None => {
                self.add_input(var);
            }
            Some(mut o) => {
                o.var = var;
                self.add_output(o);
            }
        }
    }

    /// Binds a name, reporting a redefinition; false when it was taken.
    fn bind(&mut self, name: &str, binding: Binding, span: Span, what: &'static str) -> bool {
        if let Some((_, prev)) = self.names.get(name) {
            let previous = *prev;
            self.error(Error::Redefinition {
                what,
                name: name.to_string(),
                previous,
                current: span,
            });
            return false;
        }
        self.names.insert(name.to_string(), (binding, span));
        true
    }

    fn add_input(&mut self, var: Variable) -> Option<InputId> {
        let id = InputId(self.inputs.len() as u32);
        if !self.bind(
            &var.name,
            Binding::Var(VarRef::Input(id)),
            var.span,
            "variable",
        ) {
            return None;
        }
        self.inputs.push(var);
        Some(id)
    }

    fn add_output(&mut self, out: OutputVariable) -> Option<OutputId> {
        let id = OutputId(self.outputs.len() as u32);
        if !self.bind(
            &out.var.name,
            Binding::Var(VarRef::Output(id)),
            out.var.span,
            "variable",
        ) {
            return None;
        }
        self.outputs.push(out);
        Some(id)
    }

    fn var(&self, r: VarRef) -> &Variable {
        match r {
            VarRef::Input(i) => &self.inputs[i.0 as usize],
            VarRef::Output(o) => &self.outputs[o.0 as usize].var,
        }
    }

    fn var_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .inputs
            .iter()
            .map(|v| v.name.clone())
            .chain(self.outputs.iter().map(|o| o.var.name.clone()))
            .collect();
        v.sort();
        v
    }

    fn lookup_var(&self, name: &str) -> Option<VarRef> {
        match self.names.get(name) {
            Some((Binding::Var(r), _)) => Some(*r),
            _ => None,
        }
    }

    fn behaviours_block(&mut self, block: &ast::BehavioursBlock) {
        for entry in &block.entries {
            let path = resolve_path(&self.path, &entry.path);
            // Until it checks, the name stands for a failed behaviour.
            self.failed_behaviours.insert(entry.name.name.clone());
            let Some(model) = self.session.check_named(&path, entry.path_span) else {
                continue;
            };
            if model.kind != ast::FileKind::Behaviour {
                self.error(Error::WrongFileKind {
                    path: entry.path.clone(),
                    expected: "behaviour",
                    found: model.kind.keyword(),
                    span: entry.path_span,
                });
                continue;
            }
            if model.name != entry.name.name {
                self.error(Error::BehaviourName {
                    expected: entry.name.name.clone(),
                    found: model.name.clone(),
                    span: entry.path_span,
                });
                continue;
            }
            self.failed_behaviours.remove(&entry.name.name);
            let id = BehaviourId(self.behaviours.len() as u32);
            if self.bind(
                &entry.name.name,
                Binding::Behaviour(id),
                entry.name.span,
                "behaviour",
            ) {
                self.behaviours.push(Behaviour {
                    name: entry.name.name.clone(),
                    path,
                    model: Box::new((*model).clone()),
                    span: entry.name.span,
                });
            }
        }
    }

    fn duplicate_block_names(&mut self) {
        let mut seen: HashMap<&str, Span> = HashMap::new();
        let mut dups = Vec::new();
        for item in &self.file.items {
            if let ast::Item::Rules(ast::RuleBlock {
                name: Some(name), ..
            }) = item
            {
                if let Some(prev) = seen.insert(&name.name, name.span) {
                    dups.push(Error::Redefinition {
                        what: "rule block",
                        name: name.name.clone(),
                        previous: prev,
                        current: name.span,
                    });
                }
            }
        }
        for d in dups {
            self.error(d);
        }
    }
}
