//! Other formats in and out: today the `.fz` text itself; FLL joins here.

use crate::diag::Diagnostic;
use crate::source::FileId;
use crate::syntax::{self, ast};

/// Parses a source file into an AST, choosing the reader by the file's extension.
pub fn parse_source(file: FileId, _path: &str, text: &str) -> Result<ast::File, Vec<Diagnostic>> {
    syntax::parse(file, text).map_err(|d| vec![d])
}
