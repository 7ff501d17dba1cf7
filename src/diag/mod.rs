//! Diagnostics as plain values, and the only code that renders them.
//!
//! Every stage reports problems as [`Diagnostic`]s; `render` (codespan-reporting, the
//! rustc look) and `to_json` (one object per diagnostic) turn them into text at the edge.

use codespan_reporting::diagnostic as cs;
use codespan_reporting::term;

pub mod codes;

use crate::source::{SourceMap, Span};
pub use codes::Code;

/// How bad a problem is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    Error,
    Warning,
}

impl Severity {
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// A span with a message. The primary label says where the problem is; secondary labels
/// give context (the previous definition, the unclosed brace).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Label {
    pub span: Span,
    pub message: String,
    pub primary: bool,
}

/// One problem found in the input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub code: Code,
    pub message: String,
    pub labels: Vec<Label>,
    pub notes: Vec<String>,
    pub help: Option<String>,
}

impl Diagnostic {
    /// A diagnostic of `code`'s severity with a primary label.
    pub fn new(code: Code, span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: code.severity(),
            code,
            message: message.into(),
            labels: vec![Label {
                span,
                message: String::new(),
                primary: true,
            }],
            notes: Vec::new(),
            help: None,
        }
    }

    /// Sets the primary label's message.
    pub fn with_label(mut self, message: impl Into<String>) -> Diagnostic {
        if let Some(first) = self.labels.first_mut() {
            first.message = message.into();
        }
        self
    }

    /// Adds a secondary label.
    pub(crate) fn with_secondary(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            message: message.into(),
            primary: false,
        });
        self
    }

    pub(crate) fn with_note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Where the problem is: the primary label's span.
    pub fn primary_span(&self) -> Option<Span> {
        self.labels.iter().find(|l| l.primary).map(|l| l.span)
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Sorts diagnostics: errors before warnings, each by file, then position, keeping the
/// order of equal positions.
pub fn sort(diags: &mut [Diagnostic]) {
    diags.sort_by_key(|d| {
        (
            !d.is_error(),
            d.primary_span().map(|s| (s.file, s.start, s.end)),
        )
    });
}

/// Renders diagnostics as rustc does, with or without ANSI colour.
pub fn render(diags: &[Diagnostic], sources: &SourceMap, color: bool) -> String {
    let mut buffer = if color {
        term::termcolor::Buffer::ansi()
    } else {
        term::termcolor::Buffer::no_color()
    };
    let config = term::Config::default();
    for d in diags {
        // Writing to an in-memory buffer fails only for a span outside its file, which
        // the stages never produce; the message is kept even then.
        if term::emit(&mut buffer, &config, sources, &to_codespan(d)).is_err() {
            buffer_fallback(&mut buffer, d, sources);
        }
    }
    String::from_utf8_lossy(buffer.as_slice()).into_owned()
}

fn buffer_fallback(buffer: &mut term::termcolor::Buffer, d: &Diagnostic, sources: &SourceMap) {
    use std::io::Write;
    let _ = writeln!(buffer, "{}", one_line(d, sources));
}

/// `path:line:col: error[E011]: message`, for contexts without source snippets.
pub(crate) fn one_line(d: &Diagnostic, sources: &SourceMap) -> String {
    match d.primary_span() {
        Some(span) => {
            let file = sources.get(span.file);
            let (line, col) = file.line_col(span.start as usize);
            format!(
                "{}:{}:{}: {}[{}]: {}",
                file.path,
                line,
                col,
                d.severity.as_str(),
                d.code.as_str(),
                d.message
            )
        }
        None => format!(
            "{}[{}]: {}",
            d.severity.as_str(),
            d.code.as_str(),
            d.message
        ),
    }
}

fn to_codespan(d: &Diagnostic) -> cs::Diagnostic<crate::source::FileId> {
    let severity = match d.severity {
        Severity::Error => cs::Severity::Error,
        Severity::Warning => cs::Severity::Warning,
    };
    let labels = d
        .labels
        .iter()
        .map(|l| {
            let style = if l.primary {
                cs::LabelStyle::Primary
            } else {
                cs::LabelStyle::Secondary
            };
            cs::Label::new(style, l.span.file, l.span.range()).with_message(l.message.clone())
        })
        .collect();
    let mut notes = d.notes.clone();
    if let Some(help) = &d.help {
        notes.push(format!("help: {help}"));
    }
    cs::Diagnostic::new(severity)
        .with_code(d.code.as_str())
        .with_message(d.message.clone())
        .with_labels(labels)
        .with_notes(notes)
}

/// One JSON object per diagnostic, as `--message-format json` prints it.
pub fn to_json(d: &Diagnostic, sources: &SourceMap) -> serde_json::Value {
    let locate = |span: Span| {
        let file = sources.get(span.file);
        let (line, col) = file.line_col(span.start as usize);
        (file.path.clone(), line, col)
    };
    let (file, line, column) = match d.primary_span() {
        Some(s) => {
            let (f, l, c) = locate(s);
            (serde_json::Value::from(f), l, c)
        }
        None => (serde_json::Value::Null, 0, 0),
    };
    let labels: Vec<serde_json::Value> = d
        .labels
        .iter()
        .map(|l| {
            let (f, line, col) = locate(l.span);
            serde_json::json!({
                "file": f,
                "line": line,
                "column": col,
                "message": l.message,
                "primary": l.primary,
            })
        })
        .collect();
    json_object(
        d.severity.as_str(),
        Some(d.code.as_str()),
        &d.message,
        (file, line, column),
        labels,
        &d.notes,
        d.help.as_deref(),
    )
}

/// An error without a code (a world file's, say) as `--message-format json` writes
/// diagnostics: the same keys.
pub fn error_json(message: &str, file: &str, line: usize, column: usize) -> serde_json::Value {
    json_object(
        "error",
        None,
        message,
        (file.into(), line, column),
        Vec::new(),
        &[],
        None,
    )
}

/// One JSON diagnostic: every key, always.
fn json_object(
    severity: &str,
    code: Option<&str>,
    message: &str,
    (file, line, column): (serde_json::Value, usize, usize),
    labels: Vec<serde_json::Value>,
    notes: &[String],
    help: Option<&str>,
) -> serde_json::Value {
    serde_json::json!({
        "severity": severity,
        "code": code,
        "message": message,
        "file": file,
        "line": line,
        "column": column,
        "labels": labels,
        "notes": notes,
        "help": help,
    })
}
