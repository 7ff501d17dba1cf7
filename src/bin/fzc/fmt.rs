//! `fzc fmt [--check] FILE…`: .fz files rewritten in their canonical layout.

use super::{write_set, FsLoader};
use crate::error::{Done, Fail};
use fzc::check::Loader;
use fzc::diag::{self, Code, Diagnostic};
use fzc::source::{SourceMap, Span};

/// Formats every file: in place (all written as one set), or to standard output for
/// `-`; with `check`, writes nothing and prints the name of each file that would
/// change. Exit 1 when a file does not parse (or, with `check`, would change); 2 for IO
/// and usage, which wins.
pub(super) fn run(files: &[String], check: bool, color: bool) -> Done {
    let mut loader = FsLoader::default();
    let (mut io_failed, mut invalid) = (false, false);
    let mut writes: Vec<(&str, String)> = Vec::new();
    let mut would_change: Vec<&str> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for path in files {
        // A file named twice is formatted once.
        if !seen.insert(path.as_str()) {
            continue;
        }
        if path.to_ascii_lowercase().ends_with(".fll") {
            errln!("error: cannot format \"{path}\": fzc fmt formats .fz files, not FLL");
            io_failed = true;
            continue;
        }
        let bytes = match loader.read(path) {
            Ok(b) => b,
            Err(reason) => {
                errln!("error: cannot read \"{path}\": {reason}");
                io_failed = true;
                continue;
            }
        };
        let mut sources = SourceMap::new();
        let text = match String::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let at = e.utf8_error().valid_up_to();
                let id = sources.add(path.as_str(), String::from_utf8_lossy(e.as_bytes()));
                let d = Diagnostic::new(
                    Code::InvalidUtf8,
                    Span::new(id, at, at + 1),
                    "the file is not valid UTF-8",
                )
                .with_label("this byte does not start a UTF-8 character")
                .with_help("save the file as UTF-8");
                err!("{}", diag::render(&[d], &sources, color));
                invalid = true;
                continue;
            }
        };
        let id = sources.add(path.as_str(), text);
        let text = &sources.get(id).text;
        match fzc::back::fmt::format_text(id, text) {
            Ok(formatted) => {
                let changed = formatted != *text;
                if check {
                    if changed {
                        would_change.push(path);
                    }
                } else if changed || path == "-" {
                    writes.push((path, formatted));
                }
            }
            Err(d) => {
                err!("{}", diag::render(&[d], &sources, color));
                invalid = true;
            }
        }
    }
    if check {
        let mut names = String::new();
        for p in &would_change {
            names.push_str(p);
            names.push('\n');
        }
        super::out(&names);
    } else {
        let set: Vec<(&str, &[u8])> = writes.iter().map(|(p, t)| (*p, t.as_bytes())).collect();
        if let Err((p, e)) = write_set(&set) {
            errln!("error: cannot write \"{p}\": {}", fzc::check::io_reason(&e));
            io_failed = true;
        }
    }
    if io_failed {
        Err(Fail::Io)
    } else if invalid || !would_change.is_empty() {
        Err(Fail::Input)
    } else {
        Ok(())
    }
}
