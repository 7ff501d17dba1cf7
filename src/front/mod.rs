//! The readers: `.fz` text (`fz/`, where the pest grammar lives), FLL (fuzzylite's,
//! `fll.rs`), MATLAB's FIS (`fis/`) and IEC 61131-7's FCL (`fcl/`), all into the same
//! AST, so every command that reads `.fz` reads `.fll`, `.fis` and `.fcl` too. The
//! writers are in `back`.

pub mod fcl;
pub mod fis;
pub mod fll;
pub mod fz;
mod tok;

use crate::diag::Diagnostic;
use crate::source::FileId;
use fz::ast;

/// Parses a source file into an AST, choosing the reader by the file's extension:
/// `.fll` is FLL, `.fis` is FIS, `.fcl` is FCL, `.fz` is `.fz`; text without any of
/// them (standard input) is FIS when its first line that is not a comment is
/// `[System]`, FCL when it starts with `FUNCTION_BLOCK`, FLL when it is an FLL key.
pub(crate) fn parse_source(
    file: FileId,
    path: &str,
    text: &str,
) -> Result<ast::File, Vec<Diagnostic>> {
    let lower = path.to_ascii_lowercase();
    let known = [".fz", ".fll", ".fis", ".fcl"]
        .iter()
        .any(|e| lower.ends_with(e));
    if lower.ends_with(".fis") || (!known && looks_like_fis(text)) {
        return fis::parse(file, text);
    }
    if lower.ends_with(".fcl") || (!known && fcl::looks_like_fcl(text)) {
        return fcl::parse(file, text);
    }
    let fll = lower.ends_with(".fll") || (!lower.ends_with(".fz") && looks_like_fll(text));
    if fll {
        fll::parse(file, text)
    } else {
        fz::parse(file, text).map_err(|d| vec![d])
    }
}

/// Whether the first line that is neither blank nor a `#` or `%` comment is `[System]`.
fn looks_like_fis(text: &str) -> bool {
    text.lines()
        .map(|l| l.trim().trim_start_matches('\u{feff}'))
        .find(|l| !l.is_empty() && !l.starts_with(['#', '%']))
        .is_some_and(|l| l == "[System]")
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
