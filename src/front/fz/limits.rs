//! Limits checked on the raw text before pest runs, so that no input can exhaust the
//! stack: the nesting of parentheses and braces, runs of prefix operators and `^` (each
//! a level of recursion in the grammar), the number of `and`/`or` in one condition (each
//! a level of the condition tree), and the number of binary operators in one expression
//! (each a level of the expression tree).

use super::{MAX_DEPTH, MAX_EXPRESSION_OPERATORS, MAX_PROPOSITIONS};
use crate::diag::{Code, Diagnostic};
use crate::source::{FileId, Span};

/// The first place where the text goes past a limit.
pub(super) fn check(file: FileId, text: &str) -> Result<(), Diagnostic> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut prefix_run = 0usize;
    let mut pow_run = 0usize;
    let mut chain = 0usize;
    // Binary operators in the expression under way, and the parentheses open in it: an
    // expression ends at a newline outside parentheses, a brace, `=` or a keyword.
    let mut ops = 0usize;
    let mut parens = 0usize;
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
                if parens == 0 {
                    ops = 0;
                }
            }
            i += 1;
            continue;
        }
        // A word: ASCII letters, digits and `_`, and the bytes of other scripts' letters.
        if c.is_ascii_alphabetic() || c == b'_' || c >= 0x80 {
            let start = i;
            while i < bytes.len()
                && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_' || bytes[i] >= 0x80)
            {
                i += 1;
            }
            match &text[start..i] {
                "not" => {
                    prefix_run += 1;
                    after_operand = false;
                }
                "and" | "or" => {
                    // `chain` operators join chain + 1 propositions.
                    chain += 1;
                    if chain >= MAX_PROPOSITIONS {
                        return Err(Diagnostic::new(
                            Code::TooDeep,
                            Span::new(file, start, i),
                            format!("a condition joins more than {MAX_PROPOSITIONS} propositions with `and` and `or`"),
                        )
                        .with_label("one too many")
                        .with_help("split the rule, or write the situation as a table"));
                    }
                    prefix_run = 0;
                    after_operand = false;
                }
                "if" | "then" | "with" => {
                    chain = 0;
                    ops = 0;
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
            let binary = after_operand && matches!(c, b'+' | b'-' | b'*' | b'/' | b'%' | b'^');
            if binary {
                ops += 1;
                if ops > MAX_EXPRESSION_OPERATORS {
                    return Err(Diagnostic::new(
                        Code::TooDeep,
                        Span::new(file, i, i + 1),
                        format!("an expression has more than {MAX_EXPRESSION_OPERATORS} operators"),
                    )
                    .with_label("one too many")
                    .with_help("split the formula into terms, or compute it outside fzc"));
                }
            }
            match c {
                b'(' | b'{' => {
                    depth += 1;
                    if c == b'(' {
                        parens += 1;
                    } else {
                        ops = 0;
                        parens = 0;
                    }
                    after_operand = false;
                }
                b')' | b'}' => {
                    depth = depth.saturating_sub(1);
                    if c == b'}' {
                        chain = 0;
                        pow_run = 0;
                        ops = 0;
                        parens = 0;
                    } else {
                        parens = parens.saturating_sub(1);
                    }
                    after_operand = true;
                }
                b'=' => {
                    ops = 0;
                    parens = 0;
                    after_operand = false;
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

#[cfg(test)]
mod tests {
    use super::*;

    fn condition(propositions: usize) -> String {
        let joined = vec!["x is a"; propositions].join(" or ");
        format!("rules {{\n    if {joined} then y is b\n}}\n")
    }

    #[test]
    fn a_condition_joins_at_most_the_documented_propositions() {
        let file = FileId(0);
        assert!(check(file, &condition(MAX_PROPOSITIONS)).is_ok());
        let e = check(file, &condition(MAX_PROPOSITIONS + 1)).unwrap_err();
        assert!(e.message.contains("256"), "{}", e.message);
        // Each rule counts on its own.
        let two = condition(MAX_PROPOSITIONS).repeat(2);
        assert!(check(file, &two).is_ok());
    }

    #[test]
    fn an_expression_has_at_most_the_documented_operators() {
        let file = FileId(0);
        let sum = |n: usize| format!("a = function(x{})\n", " + x".repeat(n));
        assert!(check(file, &sum(MAX_EXPRESSION_OPERATORS)).is_ok());
        assert!(check(file, &sum(MAX_EXPRESSION_OPERATORS + 1)).is_err());
        // Lines outside parentheses are expressions of their own; a sign is no operator.
        let lines = sum(MAX_EXPRESSION_OPERATORS).repeat(3);
        assert!(check(file, &lines).is_ok());
        let signs = format!(
            "a = function(x{})\n",
            " + -x".repeat(MAX_EXPRESSION_OPERATORS)
        );
        assert!(check(file, &signs).is_ok());
    }
}
