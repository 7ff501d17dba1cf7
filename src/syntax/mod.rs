//! Text to AST: the pest grammar `grammar/fz.pest`, its human rule names, and the
//! lowering of pest's pairs into our own [`ast`].
//!
//! Architecture Invariant: no pest type leaves this folder. Everything outside sees
//! [`ast::File`] and [`Diagnostic`].

pub mod ast;
mod lower;
mod names;

use pest::Parser as _;

use crate::diag::{Code, Diagnostic};
use crate::source::{FileId, Span};

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/fz.pest"]
struct FzParser;

/// The deepest nesting of parentheses and braces a file may have.
pub const MAX_DEPTH: usize = 64;

/// The largest .fz file fzc reads, in bytes.
pub const MAX_FILE_SIZE: usize = 16 * 1024 * 1024;

/// Parses one file. A file has at most one syntax error: pest stops at the first.
pub fn parse(file: FileId, text: &str) -> Result<ast::File, Diagnostic> {
    if text.len() > MAX_FILE_SIZE {
        return Err(Diagnostic::new(
            Code::TooLarge,
            Span::new(file, 0, 0),
            format!(
                "the file is {} bytes, more than the {} bytes fzc reads",
                text.len(),
                MAX_FILE_SIZE
            ),
        ));
    }
    check_depth(file, text)?;
    let pairs = FzParser::parse(Rule::file, text).map_err(|e| syntax_error(file, text, e))?;
    let file_pair = pairs.into_iter().next().expect("the file rule matched");
    Ok(lower::lower_file(file, file_pair))
}

/// One delimiter found by [`scan_delimiters`].
struct Open {
    ch: char,
    at: usize,
}

/// Walks the text outside comments and strings, calling `f` with the stack of open
/// delimiters after each opening one; returns the delimiters still open at `until`.
fn scan_delimiters(text: &str, until: usize, mut f: impl FnMut(&[Open]) -> bool) -> Vec<Open> {
    let bytes = text.as_bytes();
    let mut stack: Vec<Open> = Vec::new();
    let mut i = 0;
    while i < bytes.len().min(until) {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                    i += 1;
                }
                i += 2;
                continue;
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            c @ (b'(' | b'{') => {
                stack.push(Open {
                    ch: c as char,
                    at: i,
                });
                if !f(&stack) {
                    return stack;
                }
            }
            b')' | b'}' => {
                stack.pop();
            }
            _ => {}
        }
        i += 1;
    }
    stack
}

/// Refuses nesting deeper than [`MAX_DEPTH`] before pest's recursion could overflow.
fn check_depth(file: FileId, text: &str) -> Result<(), Diagnostic> {
    let mut too_deep = None;
    scan_delimiters(text, text.len(), |stack| {
        if stack.len() > MAX_DEPTH {
            too_deep = Some(stack[stack.len() - 1].at);
            false
        } else {
            true
        }
    });
    match too_deep {
        Some(at) => Err(Diagnostic::new(
            Code::TooDeep,
            Span::new(file, at, at + 1),
            format!("parentheses and braces nest deeper than {MAX_DEPTH} levels"),
        )
        .with_label(format!("level {} opens here", MAX_DEPTH + 1))),
        None => Ok(()),
    }
}

fn syntax_error(file: FileId, text: &str, e: pest::error::Error<Rule>) -> Diagnostic {
    let pos = match e.location {
        pest::error::InputLocation::Pos(p) => p,
        pest::error::InputLocation::Span((s, _)) => s,
    };
    let mut expected = match &e.variant {
        pest::error::ErrorVariant::ParsingError { positives, .. } => {
            let mut names: Vec<&'static str> = Vec::new();
            for r in positives {
                let n = names::rule_name(*r);
                if !names.contains(&n) {
                    names.push(n);
                }
            }
            names
        }
        pest::error::ErrorVariant::CustomError { .. } => Vec::new(),
    };
    // Operators are always possible after a number; naming them hides what is missing.
    let operators = ["`+` or `-`", "`*`, `/` or `%`", "`^`"];
    if expected.iter().any(|n| !operators.contains(n)) {
        expected.retain(|n| !operators.contains(n));
    }
    let (found, found_len) = found_at(text, pos);
    let message = if expected.is_empty() {
        format!("unexpected {found}")
    } else {
        format!("expected {}, found {found}", names::join_or(&expected))
    };
    // When the unexpected token starts a later line, what is missing belongs at the end
    // of the line before it, as rustc points.
    let before = text[..pos].trim_end_matches([' ', '\t', '\r', '\n']);
    let (at, len, label) = if text[before.len()..pos].contains('\n') && !before.is_empty() {
        let end = before.len();
        let prev = before.chars().next_back().map(char::len_utf8).unwrap_or(0);
        let label = if !expected.is_empty() && expected.len() <= 3 {
            format!("expected {} after this", names::join_or(&expected))
        } else {
            "the text before this is not complete".to_string()
        };
        (end - prev, prev, label)
    } else {
        let label = match expected.first() {
            Some(first) if expected.len() == 1 => format!("expected {first} here"),
            _ => "unexpected here".to_string(),
        };
        (pos, found_len, label)
    };
    let mut d =
        Diagnostic::new(Code::Syntax, Span::new(file, at, at + len), message).with_label(label);
    let open = scan_delimiters(text, pos, |_| true);
    if let Some(o) = open.last() {
        let closing = if o.ch == '{' { '}' } else { ')' };
        let starts_item = ITEM_KEYWORDS.iter().any(|k| found == format!("`{k}`"));
        if expected
            .iter()
            .any(|n| n.contains(closing) || n.contains("end of file"))
            || found == "end of file"
            || starts_item
        {
            d = d.with_secondary(
                Span::new(file, o.at, o.at + 1),
                format!("this `{}` is not closed", o.ch),
            );
            if starts_item {
                d = d.with_help(format!(
                    "close this `{}` with `{closing}` before {found}",
                    o.ch
                ));
            }
        }
    }
    d
}

/// Words that begin a top-level item: finding one inside braces means a `}` is missing.
const ITEM_KEYWORDS: &[&str] = &[
    "input",
    "output",
    "memory",
    "rules",
    "contexts",
    "behaviours",
    "use",
    "profile",
];

/// What stands at `pos`, in words, and its length in bytes.
fn found_at(text: &str, pos: usize) -> (String, usize) {
    let rest = &text[pos.min(text.len())..];
    let Some(c) = rest.chars().next() else {
        return ("end of file".to_string(), 0);
    };
    if c.is_ascii_alphanumeric() || c == '_' {
        let len = rest
            .find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_' || ch == '.'))
            .unwrap_or(rest.len());
        return (format!("`{}`", &rest[..len]), len);
    }
    if c == '\n' || c == '\r' {
        return ("end of line".to_string(), c.len_utf8());
    }
    (format!("`{c}`"), c.len_utf8())
}
