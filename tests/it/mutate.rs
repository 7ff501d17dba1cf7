//! Mutations of every shipped rule file: truncations, byte flips, token swaps, deletions
//! and insertions. The checker must not panic, must finish, and must locate every
//! diagnostic it reports inside the file it names.

use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;

use fzc::check::{check_text, MemoryLoader};
use fzc::source::SourceMap;

use crate::support::{fz_files, root};

fn rule_files() -> Vec<(String, Vec<u8>)> {
    fz_files("rules")
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(root().join(&f)).unwrap();
            (f, bytes)
        })
        .collect()
}

#[derive(Debug, Clone)]
pub(crate) enum Mutation {
    Truncate(usize),
    Flip(usize, u8),
    SwapTokens(usize, usize),
    Delete(usize, usize),
    Insert(usize, String),
}

pub(crate) fn mutation() -> impl Strategy<Value = Mutation> {
    let token = prop_oneof![
        Just("{".to_string()),
        Just("}".to_string()),
        Just("(".to_string()),
        Just(")".to_string()),
        Just("=>".to_string()),
        Just("*".to_string()),
        Just(",".to_string()),
        Just("..".to_string()),
        Just(" and ".to_string()),
        Just(" if ".to_string()),
        Just(" then ".to_string()),
        Just(" is ".to_string()),
        Just("\n".to_string()),
        Just("\"".to_string()),
        Just("/*".to_string()),
        Just("1e999".to_string()),
        Just("-".to_string()),
        Just("\u{feff}".to_string()),
        Just("é".to_string()),
        Just("→".to_string()),
        Just("\u{a0}".to_string()),
        Just("\r\n".to_string()),
        "[a-z_]{1,8}",
        "[ -~]{1,12}",
    ];
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::Flip(i, b)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapTokens(a, b)),
        (any::<usize>(), 1usize..40).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<usize>(), token).prop_map(|(a, t)| Mutation::Insert(a, t)),
    ]
}

pub(crate) fn apply(m: &Mutation, src: &[u8]) -> Vec<u8> {
    let n = src.len().max(1);
    match m {
        Mutation::Truncate(i) => src[..i % n].to_vec(),
        Mutation::Flip(i, b) => {
            let mut v = src.to_vec();
            if !v.is_empty() {
                v[i % n] = *b;
            }
            v
        }
        Mutation::SwapTokens(a, b) => {
            let text = String::from_utf8_lossy(src);
            let mut tokens: Vec<&str> = text.split_whitespace().collect();
            if tokens.len() > 1 {
                let (i, j) = (a % tokens.len(), b % tokens.len());
                tokens.swap(i, j);
            }
            tokens.join(" ").into_bytes()
        }
        Mutation::Delete(a, len) => {
            let start = a % n;
            let end = (start + len).min(src.len());
            [&src[..start.min(src.len())], &src[end..]].concat()
        }
        Mutation::Insert(a, t) => {
            let at = a % (src.len() + 1);
            [&src[..at], t.as_bytes(), &src[at..]].concat()
        }
    }
}

fn located(sources: &SourceMap, d: &fzc::diag::Diagnostic) -> Result<(), String> {
    let span = d
        .primary_span()
        .ok_or_else(|| format!("{}: no location", d.message))?;
    for l in &d.labels {
        let file = sources.get(l.span.file);
        if l.span.start > l.span.end || l.span.end as usize > file.text.len() {
            return Err(format!(
                "label outside {}: {:?} ({})",
                file.path, l.span, d.message
            ));
        }
    }
    let (line, col) = sources.get(span.file).line_col(span.start as usize);
    if line == 0 || col == 0 {
        return Err(format!("bad line/column for {}", d.message));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]
    #[test]
    fn mutated_rules_never_panic_and_are_located(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let files = rule_files();
        let (path, src) = files[which % files.len()].clone();
        let mutated = apply(&m2, &apply(&m, &src));
        let mut loader = MemoryLoader::new();
        for (p, bytes) in &files {
            loader.files.insert(p.clone(), bytes.clone());
        }
        loader.files.insert(path.clone(), mutated.clone());
        let (tx, rx) = mpsc::channel();
        let worker_path = path.clone();
        std::thread::spawn(move || {
            let text = String::from_utf8_lossy(&mutated).into_owned();
            let mut loader = loader;
            let c = if std::str::from_utf8(&mutated).is_ok() {
                check_text(&worker_path, &text, &mut loader)
            } else {
                fzc::check::check_file(&worker_path, &mut loader).expect("in memory")
            };
            let _ = tx.send(c);
        });
        // A hang guard, not a speed claim: one check of a small file must end.
        let c = rx.recv_timeout(Duration::from_secs(20)).expect("the check finished (no panic, no hang)");
        for d in &c.diagnostics {
            if let Err(e) = located(&c.sources, d) {
                return Err(TestCaseError::fail(format!("{path} after {m:?} then {m2:?}: {e}")));
            }
        }
    }
}

#[test]
fn deep_nesting_is_a_diagnostic_not_a_stack_overflow() {
    for depth in [65usize, 1000, 100_000] {
        let text = format!(
            "engine deep\ninput a: 0 .. 1 {{ x = triangle(0, 0.5, 1) }}\noutput b: 0 .. 1 {{ y = triangle(0, 0.5, 1) }}\nrules {{ if {}a is x{} then b is y }}\n",
            "(".repeat(depth),
            ")".repeat(depth)
        );
        let c = check_text("deep.fz", &text, &mut MemoryLoader::new());
        assert_eq!(c.diagnostics.len(), 1, "depth {depth}");
        assert_eq!(c.diagnostics[0].code, fzc::diag::Code::TooDeep);
    }
    // Within the limit, it parses.
    let ok = format!(
        "engine deep\ninput a: 0 .. 1 {{ x = triangle(0, 0.5, 1) }}\noutput b: 0 .. 1 {{ y = triangle(0, 0.5, 1) }}\nrules {{ if {}a is x{} then b is y }}\n",
        "(".repeat(60),
        ")".repeat(60)
    );
    let c = check_text("deep.fz", &ok, &mut MemoryLoader::new());
    assert!(c.diagnostics.is_empty(), "{:?}", c.diagnostics);
}

/// Every shipped `.fz` and `.fll` file with a BOM, CRLF line ends, or a non-ASCII
/// character (`é`, `→`, a non-breaking space, a BOM) put before and after every token in
/// turn: each reader must answer with located diagnostics, never a panic.
#[test]
fn non_ascii_text_around_every_token_is_located() {
    let mut files = rule_files();
    for f in ["rules/goal.fll", "tests/data/conformance/random_1001.fll"] {
        files.push((f.to_string(), std::fs::read(root().join(f)).unwrap()));
    }
    let inserts = ["\u{feff}", "é", "→", "\u{a0}"];
    let mut checked = 0;
    for (path, bytes) in &files {
        let text = String::from_utf8(bytes.clone()).unwrap();
        let mut variants = vec![format!("\u{feff}{text}"), text.replace('\n', "\r\n")];
        // Each token in turn gets one character before it, inside it or after it,
        // cycling through the characters and the three places.
        let b = text.as_bytes();
        let starts = (0..b.len())
            .filter(|&i| !b[i].is_ascii_whitespace() && (i == 0 || b[i - 1].is_ascii_whitespace()));
        for (k, start) in starts.enumerate() {
            let end = (start..b.len())
                .find(|&i| b[i].is_ascii_whitespace())
                .unwrap_or(b.len());
            let inside = (start + 1..end)
                .find(|&i| text.is_char_boundary(i))
                .unwrap_or(end);
            let at = [start, inside, end][k % 3];
            let ins = inserts[(k / 3) % inserts.len()];
            variants.push(format!("{}{ins}{}", &text[..at], &text[at..]));
        }
        for v in variants {
            let mut loader = MemoryLoader::new();
            for (p, bytes) in &files {
                loader.files.insert(p.clone(), bytes.clone());
            }
            let c = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                check_text(path, &v, &mut loader)
            }))
            .unwrap_or_else(|_| panic!("{path} panicked on:\n{v}"));
            for d in &c.diagnostics {
                if let Err(e) = located(&c.sources, d) {
                    panic!("{path}: {e}");
                }
            }
            checked += 1;
        }
    }
    assert!(checked > 1000, "only {checked} variants");
}
