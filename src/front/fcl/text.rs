//! FCL as text: comments out, statements (a rule over lines, to the next statement),
//! rule keywords in upper case, and a rule's conclusions apart.

use crate::front::fz;
use crate::front::tok::Tok;

/// The words of rules that FCL writes in upper case.
pub(super) const RULE_KEYWORDS: &[&str] = &["IF", "IS", "THEN", "AND", "OR", "NOT", "WITH"];

/// FCL's statements.
pub(super) trait Statement<'a> {
    /// Without a `;` at its end.
    fn statement(self) -> Tok<'a>;
}

impl<'a> Statement<'a> for Tok<'a> {
    fn statement(self) -> Tok<'a> {
        let t = self.trim();
        Tok {
            text: t.text.strip_suffix(';').unwrap_or(t.text).trim_end(),
            at: t.at,
        }
    }
}

/// The statements of the (comment-blanked) text: its lines, trimmed, but that a rule
/// goes on over the lines after it until one starts another statement (jFuzzyLogic's
/// rules go on to their `;`; fuzzylite writes a rule a line, without `;`).
pub(super) fn statements(clean: &str) -> Vec<Tok<'_>> {
    let mut out: Vec<Tok<'_>> = Vec::new();
    let mut offset = 0;
    let mut open_rule = false;
    for raw in clean.split_inclusive('\n') {
        let at = offset;
        offset += raw.len();
        let raw = if at == 0 {
            raw.trim_start_matches('\u{feff}')
        } else {
            raw
        };
        let line = Tok {
            text: raw,
            at: at + (offset - at - raw.len()),
        }
        .trim();
        if line.text.is_empty() {
            continue;
        }
        match out.last_mut() {
            Some(last) if open_rule && !starts_statement(line.text) => {
                let end = line.at + line.text.len();
                *last = Tok {
                    text: &clean[last.at..end],
                    at: last.at,
                };
            }
            _ => out.push(line),
        }
        let last = out.last().map_or("", |t| t.text);
        let head = last.split_whitespace().next().unwrap_or("");
        open_rule = head.eq_ignore_ascii_case("RULE") && !last.ends_with(';');
    }
    out
}

/// Whether a line starts a statement of its own, not the rest of a rule: `RULE`, a
/// block's keyword, `TERM name :=`, or a statement's key before its `:` or `:=`
/// (`AND : MIN;`, where a rule goes on with `AND x IS a`, or a variable named `range`).
pub(super) fn starts_statement(line: &str) -> bool {
    const BLOCKS: &[&str] = &[
        "RULE",
        "FUZZIFY",
        "DEFUZZIFY",
        "RULEBLOCK",
        "VAR_INPUT",
        "VAR_OUTPUT",
        "FUNCTION_BLOCK",
    ];
    const KEYS: &[&str] = &[
        "RANGE", "METHOD", "DEFAULT", "LOCK", "ACCU", "ACT", "ENABLED", "AND", "OR",
    ];
    let head = line
        .split(|c: char| c.is_whitespace() || c == ':')
        .next()
        .unwrap_or("");
    let upper = head.to_ascii_uppercase();
    let rest = line[head.len()..].trim_start();
    BLOCKS.contains(&upper.as_str())
        || upper.starts_with("END_")
        || upper == "TERM" && rest.contains(":=")
        || KEYS.contains(&upper.as_str()) && (rest.starts_with(':') || rest.starts_with('='))
}

/// A rule's text with its keywords in lower case, wherever they stand as words
/// (`NOT(x IS a)`), and tabs as spaces: as long as the rule, so that spans stay.
pub(super) fn lower_keywords(rule: &str) -> String {
    let mut out = String::with_capacity(rule.len());
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        if RULE_KEYWORDS.iter().any(|k| k.eq_ignore_ascii_case(word)) {
            out.push_str(&word.to_ascii_lowercase());
        } else {
            out.push_str(word);
        }
        word.clear();
    };
    for c in rule.chars() {
        if fz::is_name_char(c) {
            word.push(c);
        } else {
            flush(&mut word, &mut out);
            out.push(if c == '\t' { ' ' } else { c });
        }
    }
    flush(&mut word, &mut out);
    out
}

/// A rule's text once per conclusion where its conclusions are separated by commas
/// (`then a is x, b is y with 0.5`, as IEC and jFuzzyLogic write them): in each, the
/// other conclusions and the commas are blanked, so that it is as long as the rule. A
/// rule without such commas is itself.
pub(super) fn conclusions_apart(rule: &str) -> Vec<String> {
    // `then` as a word, with any white space (a line break too) around it.
    let word_at = |i: usize| {
        let before = rule[..i].chars().next_back();
        let after = rule[i + 4..].chars().next();
        before.is_none_or(|c| c.is_whitespace() || c == ')')
            && after.is_none_or(|c| c.is_whitespace() || c == '(')
    };
    let Some(then) = rule
        .match_indices("then")
        .map(|(i, _)| i)
        .find(|&i| word_at(i))
        .map(|i| i + 4)
    else {
        return vec![rule.to_string()];
    };
    let mut depth = 0i32;
    let mut cuts = vec![then];
    for (i, c) in rule[then..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => cuts.push(then + i),
            _ => {}
        }
    }
    if cuts.len() == 1 {
        return vec![rule.to_string()];
    }
    cuts.push(rule.len());
    (0..cuts.len() - 1)
        .map(|k| {
            let mut v = rule[..then].to_string();
            for j in 0..cuts.len() - 1 {
                let part = &rule[cuts[j]..cuts[j + 1]];
                if j == k {
                    // Its own comma, if any, blanked.
                    v.push_str(&part.replacen(',', " ", usize::from(j > 0)));
                } else {
                    for c in part.chars() {
                        match c {
                            '\n' => v.push(c),
                            c => v.extend(std::iter::repeat_n(' ', c.len_utf8())),
                        }
                    }
                }
            }
            v
        })
        .collect()
}

/// `text` with its comments blanked out byte for byte, so that offsets stay, and where
/// a block comment is never closed. IEC writes `(* … *)`; jFuzzyLogic also `/* … */`.
pub(super) fn uncommented(text: &str) -> (String, Option<usize>) {
    let bytes = text.as_bytes();
    let mut out = bytes.to_vec();
    let mut unclosed = None;
    let mut i = 0;
    while i < bytes.len() {
        let close: Option<&[u8]> = if bytes[i..].starts_with(b"(*") {
            Some(b"*)")
        } else if bytes[i..].starts_with(b"/*") {
            Some(b"*/")
        } else {
            None
        };
        if bytes[i..].starts_with(b"//") {
            while i < bytes.len() && bytes[i] != b'\n' {
                out[i] = b' ';
                i += 1;
            }
        } else if let Some(close) = close {
            let open = i;
            out[i] = b' ';
            out[i + 1] = b' ';
            i += 2;
            while i < bytes.len() && !bytes[i..].starts_with(close) {
                if bytes[i] != b'\n' {
                    out[i] = b' ';
                }
                i += 1;
            }
            if i >= bytes.len() {
                unclosed = Some(open);
            }
            for _ in 0..2 {
                if i < bytes.len() {
                    out[i] = b' ';
                    i += 1;
                }
            }
        } else {
            i += 1;
        }
    }
    // Whole characters were blanked (comments start and end at ASCII), so this is UTF-8;
    // a comment left open blanks to the end, which is also whole characters.
    let clean = String::from_utf8(out)
        .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
    (clean, unclosed)
}
