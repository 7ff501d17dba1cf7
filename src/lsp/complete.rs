//! Completion, from the text before the cursor (which is often half a rule, so the
//! file may not parse) and the names the workspace knows: after `X is`, X's terms and
//! the hedges; after `NAME =` in a variable, the shapes with their parameters as a
//! snippet; after `then` in a supervisor's contexts, its behaviours; elsewhere, the
//! variables the file sees.

use lsp_types::{CompletionItem, CompletionItemKind, InsertTextFormat};

use super::workspace::Workspace;
use crate::front::fz::ast::Hedge;
use crate::front::fz::is_name_char;
use crate::model::{Params, ShapeKind};

const HEDGES: [Hedge; 6] = [
    Hedge::Not,
    Hedge::Very,
    Hedge::Somewhat,
    Hedge::Extremely,
    Hedge::Seldom,
    Hedge::Any,
];

/// What the cursor follows.
#[derive(Debug, PartialEq)]
enum Context {
    /// `X is`, perhaps with hedges: X's terms, and more hedges unless the last was `any`.
    Terms { var: String, after_any: bool },
    /// `NAME =` inside a variable's braces.
    Shape,
    /// `then` (or `and` after it) in a supervisor's contexts.
    Behaviour,
    /// Anything else.
    Names,
}

/// The completions at byte `offset` of `text`, the text of the file at `path`; `ws`
/// holds that file's last text that parsed when this one does not.
pub fn complete(ws: &mut Workspace, path: &str, text: &str, offset: usize) -> Vec<CompletionItem> {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    match context(before) {
        Context::Terms { var, after_any } => {
            let mut out = Vec::new();
            if let Some(loc) = ws.scope(path).get(&var).cloned() {
                if let Some(v) = ws.var(&loc) {
                    if !after_any {
                        out.extend(v.terms.iter().map(|t| CompletionItem {
                            label: t.name.name.clone(),
                            kind: Some(CompletionItemKind::ENUM_MEMBER),
                            detail: Some(t.shape.clone()),
                            ..Default::default()
                        }));
                    }
                }
            }
            if !after_any {
                out.extend(HEDGES.iter().map(|h| keyword(h.keyword(), "hedge")));
            }
            out
        }
        Context::Shape => ShapeKind::ALL.iter().map(|&k| shape(k)).collect(),
        Context::Behaviour => {
            let Some(known) = ws.index(path) else {
                return Vec::new();
            };
            let ix = known.index.as_ref().expect("indexed");
            ix.behaviours
                .iter()
                .map(|b| CompletionItem {
                    label: b.name.name.clone(),
                    kind: Some(CompletionItemKind::CLASS),
                    detail: Some(b.path.clone()),
                    ..Default::default()
                })
                .collect()
        }
        Context::Names => {
            let scope = ws.scope(path);
            let mut names: Vec<(String, super::workspace::VarLoc)> =
                scope.iter().map(|(n, l)| (n.clone(), l.clone())).collect();
            names.sort_by(|a, b| a.0.cmp(&b.0));
            names
                .into_iter()
                .map(|(name, loc)| {
                    let detail = ws.var(&loc).map(|v| {
                        let unit = v.unit.map_or(String::new(), |u| format!(" {u}"));
                        format!("{}{unit}", v.universe)
                    });
                    CompletionItem {
                        label: name,
                        kind: Some(CompletionItemKind::VARIABLE),
                        detail,
                        ..Default::default()
                    }
                })
                .collect()
        }
    }
}

fn keyword(word: &str, detail: &str) -> CompletionItem {
    CompletionItem {
        label: word.to_string(),
        kind: Some(CompletionItemKind::KEYWORD),
        detail: Some(detail.to_string()),
        ..Default::default()
    }
}

/// A shape with its parameters as a snippet: `triangle(${1:a}, ${2:b}, ${3:c})`.
fn shape(k: ShapeKind) -> CompletionItem {
    let params: Vec<String> = match k.params() {
        Params::Fixed(names) => names.iter().map(|n| n.to_string()).collect(),
        Params::Points => vec!["(x1, y1)".into(), "(x2, y2)".into()],
        Params::Coefficients => vec!["c1".into(), "k".into()],
        Params::Formula => vec!["x".into()],
    };
    let snippet: Vec<String> = params
        .iter()
        .enumerate()
        .map(|(i, p)| format!("${{{}:{p}}}", i + 1))
        .collect();
    CompletionItem {
        label: k.name().to_string(),
        kind: Some(CompletionItemKind::FUNCTION),
        detail: Some(format!("{}({})", k.name(), params.join(", "))),
        insert_text: Some(format!("{}({})", k.name(), snippet.join(", "))),
        insert_text_format: Some(InsertTextFormat::SNIPPET),
        ..Default::default()
    }
}

/// The words before the cursor, the one being typed left out.
fn context(before: &str) -> Context {
    let code = strip_comments(before);
    let typed = code.trim_end_matches(is_name_char);
    let words = words_back(typed);
    let mut i = 0;
    let mut after_any = false;
    while let Some(w) = words.get(i) {
        match HEDGES.iter().find(|h| h.keyword() == w) {
            Some(h) => {
                after_any |= i == 0 && *h == Hedge::Any;
                i += 1;
            }
            None => break,
        }
    }
    if words.get(i).map(String::as_str) == Some("is") {
        if let Some(var) = words.get(i + 1).filter(|w| is_name(w)) {
            return Context::Terms {
                var: var.clone(),
                after_any,
            };
        }
    }
    let head = open_block_head(&code);
    let first = head.split_whitespace().next().unwrap_or("");
    match words.first().map(String::as_str) {
        Some("=") if matches!(first, "input" | "output" | "memory") => Context::Shape,
        Some("then" | "and") if first == "contexts" && in_conclusion(&words) => Context::Behaviour,
        _ => Context::Names,
    }
}

/// Whether the words (last first) follow a `then` of the rule being written.
fn in_conclusion(words: &[String]) -> bool {
    for w in words {
        match w.as_str() {
            "then" => return true,
            "if" | "{" | "}" => return false,
            _ => {}
        }
    }
    false
}

fn is_name(w: &str) -> bool {
    w.chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '_')
        && w.chars().all(is_name_char)
}

/// Up to 64 words before the end of `code`, the last first: names, numbers, and each
/// other character on its own.
fn words_back(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while out.len() < 64 {
        rest = rest.trim_end();
        let Some(c) = rest.chars().next_back() else {
            break;
        };
        let word = |c: char| is_name_char(c) || c == '.';
        let start = if word(c) {
            rest.trim_end_matches(word).len()
        } else {
            rest.len() - c.len_utf8()
        };
        out.push(rest[start..].to_string());
        rest = &rest[..start];
    }
    out
}

/// The text of the head of the innermost brace still open at the end of `code`: from
/// the start of its line to the brace.
fn open_block_head(code: &str) -> &str {
    let mut depth = 0usize;
    for (i, c) in code.char_indices().rev() {
        match c {
            '}' => depth += 1,
            '{' if depth == 0 => {
                let line_start = code[..i].rfind('\n').map_or(0, |j| j + 1);
                return code[line_start..i].trim();
            }
            '{' => depth -= 1,
            _ => {}
        }
    }
    ""
}

/// `code` with its comments and strings blanked to spaces, so that a brace or a word
/// in them does not count.
fn strip_comments(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    let mut chars = code.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '/' if chars.peek() == Some(&'*') => {
                chars.next();
                let mut last = ' ';
                for d in chars.by_ref() {
                    if last == '*' && d == '/' {
                        break;
                    }
                    out.push(if d == '\n' { '\n' } else { ' ' });
                    last = d;
                }
            }
            '"' => {
                out.push(' ');
                for d in chars.by_ref() {
                    if d == '"' || d == '\n' {
                        out.push(if d == '\n' { '\n' } else { ' ' });
                        break;
                    }
                    out.push(' ');
                }
            }
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_words_before_the_cursor_choose_what_completes() {
        let terms = |v: &str, any| Context::Terms {
            var: v.into(),
            after_any: any,
        };
        assert_eq!(
            context("rules {\n  if distance is "),
            terms("distance", false)
        );
        assert_eq!(context("if distance is very ne"), terms("distance", false));
        assert_eq!(context("if FL is any "), terms("FL", true));
        assert_eq!(context("input d: 0 .. 1 {\n  near = "), Context::Shape);
        assert_eq!(
            context("contexts {\n  if FL is near then "),
            Context::Behaviour
        );
        assert_eq!(context("rules {\n  if FL is near then "), Context::Names);
        assert_eq!(context("rules {\n  if "), Context::Names);
        // A brace in a comment is not a block.
        assert_eq!(context("input d: 0 .. 1 { // }\n  near = "), Context::Shape);
    }
}
