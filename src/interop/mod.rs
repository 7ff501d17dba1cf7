//! Other formats in and out: FLL (fuzzylite's) is read into the same AST as `.fz` text,
//! so every reader of `.fz` accepts `.fll` too.

pub mod fll;
pub mod write;

use crate::diag::Diagnostic;
use crate::source::FileId;
use crate::syntax::{self, ast};

/// Parses a source file into an AST, choosing the reader by the file's extension:
/// `.fll` is FLL, anything else `.fz`.
pub fn parse_source(file: FileId, path: &str, text: &str) -> Result<ast::File, Vec<Diagnostic>> {
    if path.to_ascii_lowercase().ends_with(".fll") {
        fll::parse(file, text)
    } else {
        syntax::parse(file, text).map_err(|d| vec![d])
    }
}
