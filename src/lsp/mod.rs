//! `fzc lsp`: a language server for `.fz` files over the protocol's JSON-RPC.
//!
//! The server (`server.rs`) keeps the editor's open documents and answers from them and
//! from the files they name: diagnostics exactly as `fzc check` finds them
//! (`diagnostics.rs`); hover, definition, references, rename, document symbols and
//! formatting (`features.rs`); completion (`complete.rs`). Names are resolved across
//! `use` by a workspace of indexed files (`workspace.rs`, `index.rs`); offsets become
//! the protocol's UTF-16 positions in `text.rs`.
//!
//! Architecture Invariant: nothing here touches a file or the terminal. Files are read
//! through [`Files`], which the command line implements, and messages go through the
//! [`lsp_server::Connection`] the command line opens.

mod complete;
mod diagnostics;
mod features;
mod index;
mod server;
mod text;
mod workspace;

pub use server::serve;
pub use text::LineIndex;

use lsp_types::Url;

/// The files on disk, as the server sees them.
pub trait Files {
    /// The bytes of the file at `path`, or why they cannot be read.
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String>;
    /// The paths of the `.fz` files directly in folder `dir`: where references to a
    /// module's names are looked for.
    fn fz_files(&mut self, dir: &str) -> Vec<String>;
}

/// Why a request has no answer.
#[derive(Debug)]
pub enum Failure {
    /// Its parameters are not what the method takes.
    Params(String),
    /// It cannot be done (a rename to a keyword, say).
    Request(String),
    /// The method is not one the server answers.
    Method(String),
}

/// The path of a document: a `file:` URI's path, normalised; other URIs as written.
pub(crate) fn path_of(uri: &Url) -> String {
    match uri.to_file_path() {
        Ok(p) => match p.to_str() {
            Some(s) => crate::check::normalize(s),
            None => uri.to_string(),
        },
        Err(()) => uri.to_string(),
    }
}

/// The URI of a path [`path_of`] gave.
pub(crate) fn uri_of(path: &str) -> Option<Url> {
    if path.starts_with('/') {
        Url::from_file_path(path).ok()
    } else {
        Url::parse(path).ok()
    }
}
