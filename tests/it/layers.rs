//! The layers import downward only: a module never names one above it, and none names
//! `fs`, the file reader of the command line and the programs that embed fzc. The
//! table is the rule; ARCHITECTURE.md draws it.

use crate::support::root;

/// Each layer, and the modules of the crate it must not name.
const RULES: &[(&str, &[&str])] = &[
    (
        "model",
        &[
            "front", "check", "plan", "eval", "back", "emit", "figures", "sim", "learn", "demo",
            "lsp", "fs",
        ],
    ),
    (
        "fuzzy",
        &[
            "front", "check", "plan", "eval", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "front",
        &[
            "check", "plan", "eval", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "check",
        &[
            "plan", "eval", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "plan",
        &[
            "front", "check", "eval", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "eval",
        &[
            "front", "check", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "back",
        &[
            "check", "plan", "eval", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    (
        "emit",
        &[
            "front", "check", "eval", "back", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    ("sim", &["learn", "figures", "demo", "fs"]),
    (
        "lsp",
        &[
            "plan", "eval", "emit", "figures", "sim", "learn", "demo", "fs",
        ],
    ),
    ("learn", &["figures", "demo", "fs"]),
    ("figures", &["demo", "fs"]),
    ("demo", &["fs"]),
];

/// Every `.rs` file under `dir`, or `dir.rs` itself.
fn sources(module: &str) -> Vec<std::path::PathBuf> {
    let dir = root().join("src").join(module);
    let mut out = Vec::new();
    let file = root().join("src").join(format!("{module}.rs"));
    if file.exists() {
        out.push(file);
    }
    let mut stack = vec![dir];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out
}

/// The crate modules a source text names: `crate::NAME` and `use crate::{NAME, …}`.
fn named(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices("crate::") {
        let rest = &text[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for part in group[..end].split(',') {
                let name: String = part
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                out.push(name);
            }
        } else {
            out.push(
                rest.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect(),
            );
        }
    }
    out
}

#[test]
fn layers_import_only_downward() {
    let mut broken = Vec::new();
    for (layer, forbidden) in RULES {
        let files = sources(layer);
        assert!(!files.is_empty(), "no sources for {layer}");
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for name in named(&text) {
                if forbidden.contains(&name.as_str()) {
                    broken.push(format!(
                        "{} names crate::{name}",
                        crate::support::relative(&f)
                    ));
                }
            }
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

#[test]
fn the_import_scan_sees_groups_and_paths() {
    let names = named("use crate::{plan::Plan, eval};\nlet x = crate::sim::World::new();");
    assert_eq!(names, ["plan", "eval", "sim"]);
}
