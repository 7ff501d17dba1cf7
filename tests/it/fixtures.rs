//! Fixture folders are contracts: `ok/*.fz` (and `.fis`, `.fcl`) must give no diagnostic
//! at all, `err/*.fz` (and `.fis`, `.fcl`) at least the one its name starts with; the
//! rendered output of each `err` file is snapshotted together with its source.

use fzc::diag::Code;

use crate::support::{check, fixture_files, relative, rendered};

#[test]
fn ok_fixtures_give_no_diagnostics() {
    let files = fixture_files("tests/data/check/ok");
    assert!(
        files.len() >= 5,
        "expected the ok fixtures, found {files:?}"
    );
    for f in files {
        let c = check(&f);
        assert!(
            c.diagnostics.is_empty(),
            "{f} should be clean:\n{}",
            rendered(&c)
        );
        assert!(c.model.is_some(), "{f} gave no model");
    }
}

#[test]
fn err_fixtures_give_their_code() {
    insta::glob!("../data/check/err", "*.{fz,fis,fcl}", |path| {
        let rel = relative(path);
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let code =
            Code::parse(&name[..4]).unwrap_or_else(|| panic!("{rel}: name must start with a code"));
        let c = check(&rel);
        assert!(
            c.diagnostics.iter().any(|d| d.code == code),
            "{rel} should report {}:\n{}",
            code.as_str(),
            rendered(&c)
        );
        if code.severity() == fzc::diag::Severity::Error {
            assert!(
                c.model.is_none(),
                "{rel}: a file with errors must give no model"
            );
        }
        let source = String::from_utf8_lossy(&std::fs::read(path).unwrap()).into_owned();
        insta::assert_snapshot!(format!(
            "----- SOURCE\n{source}\n----- DIAGNOSTICS\n{}",
            rendered(&c)
        ));
    });
}

#[test]
fn every_code_has_a_fixture() {
    let names: Vec<String> = fixture_files("tests/data/check/err")
        .iter()
        .map(|f| f.rsplit('/').next().unwrap().to_string())
        .collect();
    for code in Code::ALL {
        // A file over the size limit is not kept in the repository: see `too_large`.
        if *code == Code::TooLarge {
            continue;
        }
        assert!(
            names.iter().any(|n| n.starts_with(code.as_str())),
            "no fixture tests/data/check/err/{}_*.fz or .fis",
            code.as_str()
        );
    }
}

#[test]
fn too_large() {
    let mut text = String::from("engine big\n");
    text.push_str(&"// padding\n".repeat(fzc::front::fz::MAX_FILE_SIZE / 11 + 1));
    let c = fzc::check::check_text("big.fz", &text, &mut fzc::check::MemoryLoader::new());
    assert_eq!(c.diagnostics.len(), 1);
    assert_eq!(c.diagnostics[0].code, Code::TooLarge);
}

#[test]
fn an_error_in_a_module_is_reported_once_not_in_every_rule_using_it() {
    let goal = std::fs::read_to_string(crate::support::root().join("rules/goal.fz")).unwrap();
    let motion = std::fs::read_to_string(crate::support::root().join("rules/motion.fz"))
        .unwrap()
        .replace("triangle(-30, -15, 0)", "triangle(0, -15, -30)");
    let mut loader = fzc::check::MemoryLoader::new().with("rules/motion.fz", &motion);
    let c = fzc::check::check_text("rules/goal.fz", &goal, &mut loader);
    let codes: Vec<&str> = c.diagnostics.iter().map(|d| d.code.as_str()).collect();
    assert_eq!(codes, ["E022"], "{}", rendered(&c));
}
