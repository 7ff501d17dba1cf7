//! Text to AST: the pest grammar `grammar/fz.pest`, its human rule names, and the
//! lowering of pest's pairs into our own [`ast`].
//!
//! Architecture Invariant: no pest type leaves this folder. Everything outside sees
//! [`ast::File`] and [`Diagnostic`].

pub mod ast;
pub mod layout;
mod limits;
mod lower;
mod names;

use pest::Parser as _;

use crate::diag::{Code, Diagnostic};
use crate::source::{FileId, Span};

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/fz.pest"]
struct FzParser;

/// The deepest nesting of parentheses and braces a file may have.
pub(crate) const MAX_DEPTH: usize = 64;

/// The most propositions one condition may join with `and` and `or`.
pub(crate) const MAX_PROPOSITIONS: usize = 256;

/// The most binary operators (`+ - * / % ^`) in one expression: each is a level of the
/// expression tree that checking and lowering walk.
pub(crate) const MAX_EXPRESSION_OPERATORS: usize = 1024;

/// The largest .fz file fzc reads, in bytes.
pub const MAX_FILE_SIZE: usize = 16 * 1024 * 1024;

/// Parses one file. A file has at most one syntax error: pest stops at the first.
pub fn parse(file: FileId, text: &str) -> Result<ast::File, Diagnostic> {
    let pair = parse_file(file, text)?;
    Ok(lower::lower_file(file, pair))
}

/// Parses one file into its layout (tokens and comments, for `fzc fmt`), with the same
/// syntax errors as [`parse`].
pub fn parse_layout(file: FileId, text: &str) -> Result<layout::Layout, Diagnostic> {
    let pair = parse_file(file, text)?;
    layout::build(file, text, pair)
}

/// Runs the grammar's `file` rule, after the limits on size and nesting.
fn parse_file(file: FileId, text: &str) -> Result<pest::iterators::Pair<'_, Rule>, Diagnostic> {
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
    limits::check(file, text)?;
    let pairs = FzParser::parse(Rule::file, text).map_err(|e| syntax_error(file, text, e))?;
    Ok(pairs.into_iter().next().expect("the file rule matched"))
}

/// Parses one rule written inside another format's text; `offset` is where `text` starts
/// in file `file`, so that spans and diagnostics point into that file.
pub(crate) fn parse_rule(file: FileId, offset: usize, text: &str) -> Result<ast::Rule, Diagnostic> {
    parse_embedded(file, offset, text, Rule::rule_text, lower::lower_rule_text)
}

/// Parses one formula written inside another format's text, as [`parse_rule`].
pub(crate) fn parse_expr(file: FileId, offset: usize, text: &str) -> Result<ast::Expr, Diagnostic> {
    parse_embedded(file, offset, text, Rule::expr_text, lower::lower_expr_text)
}

fn parse_embedded<T>(
    file: FileId,
    offset: usize,
    text: &str,
    entry: Rule,
    lower: fn(FileId, usize, pest::iterators::Pair<'_, Rule>) -> T,
) -> Result<T, Diagnostic> {
    limits::check(file, text).map_err(|d| shift(d, offset))?;
    let pairs =
        FzParser::parse(entry, text).map_err(|e| shift(syntax_error(file, text, e), offset))?;
    let pair = pairs.into_iter().next().expect("an entry rule matched");
    Ok(lower(file, offset, pair))
}

fn shift(mut d: Diagnostic, offset: usize) -> Diagnostic {
    for l in &mut d.labels {
        l.span.start += offset as u32;
        l.span.end += offset as u32;
    }
    d
}

/// Whether `name` can be written as a .fz name.
pub(crate) fn is_ident(name: &str) -> bool {
    FzParser::parse(Rule::ident, name).is_ok_and(|p| p.as_str() == name)
}

/// A character a name can hold after its first: a letter or digit of any script, or `_`
/// (the grammar's `XID_CONTINUE`).
pub(crate) fn is_name_char(c: char) -> bool {
    unicode_ident::is_xid_continue(c)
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
    if expected.contains(&"a name") {
        if let Some(word) = names::RESERVED.iter().find(|w| found == format!("`{w}`")) {
            return reserved_word(file, pos, word);
        }
    }
    if let Some(d) = migrant(file, text, pos, &found, found_len, &expected) {
        return d;
    }
    let message = if expected.is_empty() {
        format!("unexpected {found}")
    } else {
        format!("expected {}, found {found}", names::join_or(&expected))
    };
    // When the unexpected token starts a later line and what was expected continues
    // the text before it, the label goes at the end of that text, as rustc points.
    let before_end = content_end(&text[..pos]);
    let continuation = !expected.is_empty()
        && !expected.iter().any(|n| {
            n.contains("end of file") || ITEM_KEYWORDS.iter().any(|k| *n == format!("`{k}`"))
        });
    let (at, len, label) = if continuation && before_end > 0 && text[before_end..pos].contains('\n')
    {
        let prev = text[..before_end]
            .chars()
            .next_back()
            .map(char::len_utf8)
            .unwrap_or(0);
        let label = if expected.len() <= 3 {
            format!("expected {} after this", names::join_or(&expected))
        } else {
            "the text before this is not complete".to_string()
        };
        (before_end - prev, prev, label)
    } else {
        let label = match expected.first() {
            Some(first) if expected.len() == 1 => format!("expected {first} here"),
            _ => "unexpected here".to_string(),
        };
        (pos, found_len, label)
    };
    let mut d =
        Diagnostic::new(Code::Syntax, Span::new(file, at, at + len), message).with_label(label);
    // An item keyword found, or just passed, inside braces: a `}` is missing before it.
    let previous_word = last_word(&text[..before_end]);
    let item_word = ITEM_KEYWORDS
        .iter()
        .find(|k| found == format!("`{k}`") || previous_word == **k)
        .copied();
    let open = scan_delimiters(text, pos, |_| true);
    if let Some(o) = open.last() {
        let closing = if o.ch == '{' { '}' } else { ')' };
        let closer_expected = expected
            .iter()
            .any(|n| n.contains(closing) || n.contains("end of file"))
            || found == "end of file";
        let item_inside = item_word.is_some() && o.ch == '{';
        if closer_expected || item_inside {
            d = d.with_secondary(
                Span::new(file, o.at, o.at + 1),
                format!("this `{}` is not closed", o.ch),
            );
        }
        if let (true, Some(k)) = (item_inside, item_word) {
            d = d.with_help(format!("close this `{{` with `}}` before `{k}`"));
        }
    }
    d
}

/// What writers coming from MATLAB, FCL or jFuzzyLogic write where .fz wants another
/// thing: a keyword in capitals, a universe `[lo, hi]`, `%` as a unit, a number ending
/// in `.`. Said as such, with what to write.
fn migrant(
    file: FileId,
    text: &str,
    pos: usize,
    found: &str,
    found_len: usize,
    expected: &[&str],
) -> Option<Diagnostic> {
    let word = found.trim_matches('`');
    let lower = word.to_ascii_lowercase();
    if lower != word && expected.iter().any(|e| *e == format!("`{lower}`")) {
        return Some(
            Diagnostic::new(
                Code::Syntax,
                Span::new(file, pos, pos + found_len),
                format!("keywords are written in lower case: `{word}` is `{lower}`"),
            )
            .with_label(format!("write `{lower}`")),
        );
    }
    let before = &text[..content_end(&text[..pos])];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let declaring = {
        let l = before[line_start..].trim_start();
        ["input", "output", "memory"]
            .iter()
            .any(|k| l.starts_with(k))
    };
    if found == "`[`" && declaring && before.ends_with(':') {
        let close = text[pos..].find([']', '\n']).map(|i| pos + i);
        let inner = close.map(|c| &text[pos + 1..c]);
        let bounds: Vec<&str> = inner
            .map(|i| i.split([',', ' ']).filter(|p| !p.is_empty()).collect())
            .unwrap_or_default();
        let end = close
            .filter(|&c| text[c..].starts_with(']'))
            .map_or(pos + 1, |c| c + 1);
        let mut d = Diagnostic::new(
            Code::Syntax,
            Span::new(file, pos, end),
            "a universe is written `lo .. hi`, not in brackets",
        )
        .with_label("a universe in brackets");
        if let [lo, hi] = bounds[..] {
            d = d.with_help(format!("write `{lo} .. {hi}`"));
        }
        return Some(d);
    }
    if declaring && before.ends_with('%') && before[line_start..].contains("..") {
        let at = before.len() - 1;
        return Some(
            Diagnostic::new(
                Code::Syntax,
                Span::new(file, at, at + 1),
                "`%` is not a unit: a percentage is a number without a unit",
            )
            .with_label("not a unit")
            .with_help(
                "leave the unit out (`0 .. 100`), or write the value as a fraction (`0 .. 1`)",
            ),
        );
    }
    if found == "`.`" && text[..pos].ends_with(|c: char| c.is_ascii_digit()) {
        let digits = text[..pos]
            .trim_end_matches(|c: char| c.is_ascii_digit())
            .len();
        let number = &text[digits..pos];
        return Some(
            Diagnostic::new(
                Code::Syntax,
                Span::new(file, pos, pos + 1),
                "a number does not end with `.`",
            )
            .with_label("a trailing `.`")
            .with_help(format!("write `{number}` or `{number}.0`")),
        );
    }
    None
}

/// A reserved word at `pos` where a name was expected: said as such, at the word.
fn reserved_word(file: FileId, pos: usize, word: &str) -> Diagnostic {
    let role = match word {
        "very" | "somewhat" | "extremely" | "seldom" | "not" => "a hedge",
        "any" => "the term that matches every value",
        _ => "a keyword of rules",
    };
    Diagnostic::new(
        Code::Syntax,
        Span::new(file, pos, pos + word.len()),
        format!("`{word}` is a reserved word ({role}) and cannot be a name"),
    )
    .with_label("a reserved word")
    .with_help(format!(
        "rename it, such as `{word}_` or a longer word; reserved: {}",
        names::RESERVED
            .iter()
            .map(|w| format!("`{w}`"))
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// The length of `text` up to the end of its last character outside comments and white
/// space.
pub(crate) fn content_end(text: &str) -> usize {
    let b = text.as_bytes();
    let (mut i, mut end) = (0, 0);
    while i < b.len() {
        if b[i] == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < b.len() && !(b[i] == b'*' && b.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i += 2;
        } else if b[i] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' && b[i] != b'\n' {
                i += 1;
            }
            i += 1;
            end = i.min(b.len());
        } else {
            if !b[i].is_ascii_whitespace() {
                end = i + 1;
            }
            i += 1;
        }
    }
    // A multi-byte character ends where its last byte is.
    while end < b.len() && !text.is_char_boundary(end) {
        end += 1;
    }
    end.min(b.len())
}

/// The identifier that `text` ends with, if any.
fn last_word(text: &str) -> &str {
    // The byte after the last character that is not part of a word: a character's own
    // length, since the text may hold multi-byte characters (a BOM, `é`, `→`).
    let start = text
        .char_indices()
        .rfind(|&(_, c)| !is_name_char(c))
        .map(|(i, c)| i + c.len_utf8())
        .unwrap_or(0);
    &text[start..]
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
    if is_name_char(c) {
        let len = rest
            .find(|ch: char| !(is_name_char(ch) || ch == '.'))
            .unwrap_or(rest.len());
        return (format!("`{}`", &rest[..len]), len);
    }
    if c == '\n' || c == '\r' {
        // A zero-length label: a newline has no width to underline.
        return ("end of line".to_string(), 0);
    }
    (format!("`{c}`"), c.len_utf8())
}
