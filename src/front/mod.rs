//! The readers: `.fz` text (`fz/`, where the pest grammar lives) and FLL (fuzzylite's,
//! `fll.rs`), both into the same AST, so every command that reads `.fz` reads `.fll`
//! too. The writers are in `back`.

pub mod fll;
pub mod fz;

use crate::diag::Diagnostic;
use crate::source::FileId;
use fz::ast;

/// Parses a source file into an AST, choosing the reader by the file's extension:
/// `.fll` is FLL, `.fz` is `.fz`; text without either (standard input) is FLL when its
/// first line that is not a comment is an FLL key.
pub fn parse_source(file: FileId, path: &str, text: &str) -> Result<ast::File, Vec<Diagnostic>> {
    let lower = path.to_ascii_lowercase();
    let fll = lower.ends_with(".fll") || (!lower.ends_with(".fz") && looks_like_fll(text));
    if fll {
        fll::parse(file, text)
    } else {
        fz::parse(file, text).map_err(|d| vec![d])
    }
}

/// Whether the first line that is neither blank nor a `#` comment starts with an FLL
/// section key.
fn looks_like_fll(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .is_some_and(|l| {
            [
                "Engine:",
                "InputVariable:",
                "OutputVariable:",
                "RuleBlock:",
                "description:",
            ]
            .iter()
            .any(|k| l.starts_with(k))
        })
}
