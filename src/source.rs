//! Source text and locations: the `SourceMap` of every file a compilation read, and the
//! `Span`s that point into it.
//!
//! Columns are counted in characters, lines and columns from 1, as the command line
//! contract asks.

use std::ops::Range;

/// The index of a file in a [`SourceMap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub struct FileId(pub u32);

/// A byte range in one file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn range(self) -> Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// One file's path (as given, or as resolved from a `use`) and its text.
#[derive(Debug, Clone)]
pub struct SourceFile {
    pub path: String,
    pub text: String,
    line_starts: Vec<usize>,
}

impl SourceFile {
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> SourceFile {
        let text = text.into();
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        SourceFile {
            path: path.into(),
            text,
            line_starts,
        }
    }

    /// The 0-based line index holding byte `offset`.
    pub(crate) fn line_index(&self, offset: usize) -> usize {
        match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        }
    }

    /// How many lines the text has (a text ending in a newline has an empty last one).
    pub(crate) fn line_count(&self) -> usize {
        self.line_starts.len()
    }

    /// The byte range of 0-based line `index`, without its newline.
    pub(crate) fn line_range(&self, index: usize) -> Option<Range<usize>> {
        let start = *self.line_starts.get(index)?;
        let end = self
            .line_starts
            .get(index + 1)
            .map(|e| e - 1)
            .unwrap_or(self.text.len());
        Some(start..end)
    }

    /// The 1-based line and character column of byte `offset`.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_index(offset);
        let start = self.line_starts[line];
        let mut end = offset;
        while !self.text.is_char_boundary(end) {
            end -= 1;
        }
        let col = self.text[start..end].chars().count() + 1;
        (line + 1, col)
    }
}

/// Every file a compilation read, in the order it read them.
#[derive(Debug, Default, Clone)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    pub fn add(&mut self, path: impl Into<String>, text: impl Into<String>) -> FileId {
        self.files.push(SourceFile::new(path, text));
        FileId(self.files.len() as u32 - 1)
    }

    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    pub fn files(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files
            .iter()
            .enumerate()
            .map(|(i, f)| (FileId(i as u32), f))
    }

    /// The 1-based line of the start of `span`.
    pub fn line(&self, span: Span) -> usize {
        self.get(span.file).line_col(span.start as usize).0
    }

    /// `path:line` of the start of `span`, as plan listings print it.
    pub(crate) fn short_location(&self, span: Span) -> String {
        let file = self.get(span.file);
        let name = file.path.rsplit(['/', '\\']).next().unwrap_or(&file.path);
        format!("{}:{}", name, file.line_col(span.start as usize).0)
    }
}

impl<'a> codespan_reporting::files::Files<'a> for SourceMap {
    type FileId = FileId;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: FileId) -> Result<&'a str, codespan_reporting::files::Error> {
        self.files
            .get(id.0 as usize)
            .map(|f| f.path.as_str())
            .ok_or(codespan_reporting::files::Error::FileMissing)
    }

    fn source(&'a self, id: FileId) -> Result<&'a str, codespan_reporting::files::Error> {
        self.files
            .get(id.0 as usize)
            .map(|f| f.text.as_str())
            .ok_or(codespan_reporting::files::Error::FileMissing)
    }

    fn line_index(
        &'a self,
        id: FileId,
        byte_index: usize,
    ) -> Result<usize, codespan_reporting::files::Error> {
        let file = self
            .files
            .get(id.0 as usize)
            .ok_or(codespan_reporting::files::Error::FileMissing)?;
        Ok(file.line_index(byte_index.min(file.text.len())))
    }

    fn line_range(
        &'a self,
        id: FileId,
        line_index: usize,
    ) -> Result<Range<usize>, codespan_reporting::files::Error> {
        let file = self
            .files
            .get(id.0 as usize)
            .ok_or(codespan_reporting::files::Error::FileMissing)?;
        match file.line_range(line_index) {
            Some(r) => Ok(r.start..(r.end + 1).min(file.text.len())),
            None if line_index == file.line_starts.len() => Ok(file.text.len()..file.text.len()),
            None => Err(codespan_reporting::files::Error::LineTooLarge {
                given: line_index,
                max: file.line_starts.len(),
            }),
        }
    }
}

/// A problem found by a reader of a data file (FLD and CSV rows, worlds, experiments,
/// Q-tables): where, 1-based line and column (in characters), and what was expected.
/// The one error type of those readers; `.fz`, `.fll`, `.fis` and `.fcl` files, which
/// can hold many problems, have diagnostics instead.
#[derive(Debug, Clone, PartialEq)]
pub struct Located {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl Located {
    /// The problem at byte `offset` of `text`.
    pub fn at(text: &str, offset: usize, message: impl Into<String>) -> Located {
        let (line, column) = SourceFile::new("", text).line_col(offset);
        Located {
            line,
            column,
            message: message.into(),
        }
    }

    /// `path:line:col: error: message`, the one-line error of every such reader.
    pub fn render(&self, path: &str) -> String {
        format!(
            "{path}:{}:{}: error: {}",
            self.line, self.column, self.message
        )
    }
}

/// The one-line error of the readers of TOML, JSON, FLD and command-line values:
/// `path:line:col: error: message`, for byte `offset` of `text`.
pub fn one_line_error(path: &str, text: &str, offset: usize, message: &str) -> String {
    Located::at(text, offset, message).render(path)
}

/// A TOML reader's error as (byte offset, one-line message).
pub(crate) fn toml_error(e: &toml::de::Error) -> (usize, String) {
    (
        e.span().map(|s| s.start).unwrap_or(0),
        e.message().trim_end().replace('\n', "; "),
    )
}

/// Reads TOML `text` as a `T`; an error as (byte offset, one-line message), the offset at
/// the key the error is about. The TOML reader places an error inside an array of tables
/// at the array's first header, however far below the key is: the path of the error
/// finds the key instead.
pub(crate) fn from_toml<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, (usize, String)> {
    serde_path_to_error::deserialize(toml::Deserializer::new(text)).map_err(|e| {
        let path = e.path().clone();
        let (offset, message) = toml_error(e.inner());
        let at = toml_edit::ImDocument::parse(text)
            .ok()
            .and_then(|doc| key_at_path(doc.as_table(), &path, &message));
        // Where the reader's own place lies within what the path names, it is the nearer.
        (at.filter(|&a| a > offset).unwrap_or(offset), message)
    })
}

/// The offset of what `path` names in `table`: a key, or, for an unknown field the
/// message names, that key; None where the path leaves the document.
fn key_at_path(
    table: &toml_edit::Table,
    path: &serde_path_to_error::Path,
    message: &str,
) -> Option<usize> {
    use serde_path_to_error::Segment;
    use toml_edit::{Item, Value};
    /// Where a step of the path has reached.
    #[derive(Clone, Copy)]
    enum At<'a> {
        Table(&'a toml_edit::Table),
        Inline(&'a toml_edit::InlineTable),
        Tables(&'a toml_edit::ArrayOfTables),
        Array(&'a toml_edit::Array),
        Other,
    }
    fn item(i: &Item) -> At<'_> {
        match i {
            Item::Table(t) => At::Table(t),
            Item::ArrayOfTables(a) => At::Tables(a),
            Item::Value(v) => value(v),
            Item::None => At::Other,
        }
    }
    fn value(v: &Value) -> At<'_> {
        match v {
            Value::InlineTable(t) => At::Inline(t),
            Value::Array(a) => At::Array(a),
            _ => At::Other,
        }
    }
    // The span of a key of a table, and what it holds.
    fn key<'a>(here: At<'a>, k: &str) -> Option<(Option<Range<usize>>, At<'a>)> {
        match here {
            At::Table(t) => Some((t.key(k).and_then(|k| k.span()), item(t.get(k)?))),
            At::Inline(t) => Some((t.key(k).and_then(|k| k.span()), value(t.get(k)?))),
            _ => None,
        }
    }
    let (mut here, mut at) = (At::Table(table), None);
    for segment in path.iter() {
        let (span, next) = match (segment, here) {
            // `Spanned` values are read through private fields of their own.
            (Segment::Map { key: k }, _) if k.starts_with("$__") => continue,
            (Segment::Map { key: k }, _) => key(here, k)?,
            (Segment::Seq { index }, At::Tables(a)) => {
                let t = a.get(*index)?;
                (t.span(), At::Table(t))
            }
            (Segment::Seq { index }, At::Array(a)) => {
                let v = a.get(*index)?;
                (v.span(), value(v))
            }
            _ => break,
        };
        at = span.or(at);
        here = next;
    }
    // An unknown field is reported at the table that holds it: the key itself is better.
    let unknown = message
        .strip_prefix("unknown field `")
        .and_then(|m| m.split('`').next())
        .and_then(|k| key(here, k))
        .and_then(|(span, _)| span);
    unknown.or(at).map(|r| r.start)
}

/// Where top-level key or table `key` is first written in `text` (`[key]`, `[key.…]`,
/// `key = …` or `key.… = …`); 0 when it is not.
pub(crate) fn key_offset(text: &str, key: &str) -> usize {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim_start();
        let lead = line.len() - t.len();
        let rest = t.strip_prefix('[').map(str::trim_start).unwrap_or(t);
        if let Some(after) = rest.strip_prefix(key) {
            let after = after.trim_start();
            if after.starts_with(['=', '.', ']']) {
                return offset + lead;
            }
        }
        offset += line.len();
    }
    0
}
