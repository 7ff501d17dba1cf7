//! The language reference lists every diagnostic code, generated from `src/diag/codes.rs`, so
//! the two cannot drift. `FZC_UPDATE_DOCS=1 cargo test` rewrites the section.

use fzc::diag::Code;

use crate::support::root;

const START: &str = "<!-- diagnostics:start -->";
const END: &str = "<!-- diagnostics:end -->";

fn section() -> String {
    let mut s = String::from("\n");
    for c in Code::ALL {
        s.push_str(&format!(
            "### {}: {} ({})\n\n{}\n\n",
            c.as_str(),
            c.title(),
            c.severity().as_str(),
            c.explanation()
        ));
    }
    s
}

#[test]
fn the_reference_lists_every_diagnostic() {
    let path = root().join("docs/language.md");
    let text = std::fs::read_to_string(&path).expect("docs/language.md exists");
    let (Some(a), Some(b)) = (text.find(START), text.find(END)) else {
        panic!("docs/language.md lacks the markers {START} and {END}");
    };
    let current = &text[a + START.len()..b];
    let wanted = section();
    if current != wanted {
        if std::env::var_os("FZC_UPDATE_DOCS").is_some() {
            let updated = format!(
                "{}{START}{wanted}{END}{}",
                &text[..a],
                &text[b + END.len()..]
            );
            std::fs::write(&path, updated).unwrap();
        } else {
            panic!("the diagnostics section of docs/language.md is out of date: run `FZC_UPDATE_DOCS=1 cargo test`");
        }
    }
}

#[test]
fn the_readme_links_the_reference() {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md exists");
    assert!(readme.contains("docs/language.md"));
}

/// Every example in the reference that is a whole file (it starts with a file header)
/// checks without an error (an excerpt may leave items unused).
#[test]
fn whole_file_examples_in_the_reference_check_clean() {
    let text = std::fs::read_to_string(root().join("docs/language.md")).unwrap();
    let mut checked = 0;
    let mut rest = text.as_str();
    while let Some(start) = rest.find("```fz\n") {
        let body = &rest[start + 6..];
        let end = body.find("```").expect("a closed code block");
        let block = &body[..end];
        rest = &body[end + 3..];
        let first = block
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with("//"))
            .unwrap_or("");
        let header = [
            "behaviour ",
            "behavior ",
            "supervisor ",
            "module ",
            "engine ",
        ];
        // A header alone shows the syntax of the first line, not a whole file.
        let lines = block.lines().filter(|l| !l.trim().is_empty()).count();
        if !header.iter().any(|h| first.starts_with(h)) || block.contains("use \"") || lines < 2 {
            continue;
        }
        let c = fzc::check::check_text("example.fz", block, &mut fzc::check::MemoryLoader::new());
        assert!(
            !c.has_errors(),
            "this example of docs/language.md has errors:\n{block}\n{}",
            crate::support::rendered(&c)
        );
        checked += 1;
    }
    assert!(
        checked >= 3,
        "expected whole-file examples in the reference, found {checked}"
    );
}

/// The code blocks of `lang` in a document.
pub fn blocks(doc: &str, lang: &str) -> Vec<String> {
    let text = std::fs::read_to_string(root().join(doc)).unwrap();
    let fence = format!("```{lang}\n");
    let mut out = Vec::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find(&fence) {
        let body = &rest[start + fence.len()..];
        let end = body.find("```").expect("a closed code block");
        out.push(body[..end].to_string());
        rest = &body[end + 3..];
    }
    out
}

#[test]
fn the_world_schema_examples_are_valid_worlds() {
    let worlds = blocks("docs/worlds.md", "toml");
    assert_eq!(worlds.len(), 2);
    for w in &worlds {
        if let Err(e) = fzc::sim::world::file::parse(w) {
            panic!("{}\n{w}", e.render("docs/worlds.md"));
        }
    }
    let full = fzc::sim::world::file::parse(&worlds[0]).unwrap();
    assert_eq!(full.robot.max_accel, Some(1.0));
    assert_eq!(full.robot.rays.len(), 15);
    assert_eq!(full.obstacles.len(), 4);
}

#[test]
fn the_experiment_example_is_the_defaults() {
    let exp = blocks("docs/learning.md", "toml");
    assert_eq!(exp.len(), 1);
    let parsed = fzc::learn::Config::parse(&exp[0])
        .map_err(|e| e.message)
        .unwrap();
    assert_eq!(parsed, fzc::learn::Config::default());
}
