//! Limits checked on the raw text before pest runs, so that no input can exhaust the
//! stack: the nesting of parentheses and braces, runs of prefix operators and `^` (each
//! a level of recursion in the grammar), and the number of `and`/`or` in one condition
//! (each a level of the condition tree).

use super::{MAX_CONDITION_OPERATORS, MAX_DEPTH};
use crate::diag::{Code, Diagnostic};
use crate::source::{FileId, Span};

/// The first place where the text goes past a limit.
pub(super) fn check(file: FileId, text: &str) -> Result<(), Diagnostic> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut prefix_run = 0usize;
    let mut pow_run = 0usize;
    let mut chain = 0usize;
    // Whether the previous token ends an operand (so `-` after it is binary).
    let mut after_operand = false;
    let mut i = 0;
    let too_deep = |at: usize, len: usize, what: String| {
        Err(
            Diagnostic::new(Code::TooDeep, Span::new(file, at, at + len), what)
                .with_label(format!("level {} starts here", MAX_DEPTH + 1)),
        )
    };
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if c == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i += 2;
            continue;
        }
        if c.is_ascii_whitespace() {
            if c == b'\n' {
                pow_run = 0;
            }
            i += 1;
            continue;
        }
        if c.is_ascii_alphabetic() || c == b'_' {
            let start = i;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            match &text[start..i] {
                "not" => {
                    prefix_run += 1;
                    after_operand = false;
                }
                "and" | "or" => {
                    chain += 1;
                    if chain > MAX_CONDITION_OPERATORS {
                        return Err(Diagnostic::new(
                            Code::TooDeep,
                            Span::new(file, start, i),
                            format!("a condition joins more than {MAX_CONDITION_OPERATORS} propositions with `and` and `or`"),
                        )
                        .with_label("one too many")
                        .with_help("split the rule, or write the situation as a table"));
                    }
                    prefix_run = 0;
                    after_operand = false;
                }
                "if" | "then" | "with" => {
                    chain = 0;
                    prefix_run = 0;
                    pow_run = 0;
                    after_operand = false;
                }
                "is" => after_operand = false,
                _ => {
                    prefix_run = 0;
                    after_operand = true;
                }
            }
        } else if c.is_ascii_digit()
            || c == b'.' && bytes.get(i + 1).is_some_and(|d| d.is_ascii_digit())
        {
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                if bytes[i] == b'.' && bytes.get(i + 1) == Some(&b'.') {
                    break;
                }
                i += 1;
            }
            prefix_run = 0;
            after_operand = true;
            continue;
        } else {
            match c {
                b'(' | b'{' => {
                    depth += 1;
                    after_operand = false;
                }
                b')' | b'}' => {
                    depth = depth.saturating_sub(1);
                    if c == b'}' {
                        chain = 0;
                        pow_run = 0;
                    }
                    after_operand = true;
                }
                b'-' | b'+' if !after_operand => prefix_run += 1,
                b'^' => {
                    pow_run += 1;
                    after_operand = false;
                }
                b',' | b';' => {
                    pow_run = 0;
                    prefix_run = 0;
                    after_operand = false;
                }
                b'"' => {
                    i += 1;
                    while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                        i += 1;
                    }
                    after_operand = true;
                }
                _ => after_operand = false,
            }
            i += 1;
        }
        if depth + prefix_run + pow_run > MAX_DEPTH {
            let at = i.saturating_sub(1);
            let len = text[at..].chars().next().map(char::len_utf8).unwrap_or(0);
            return too_deep(
                at,
                len,
                format!(
                    "parentheses, braces and prefix operators nest deeper than {MAX_DEPTH} levels"
                ),
            );
        }
    }
    Ok(())
}
