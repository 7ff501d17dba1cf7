//! FLL in and out: importing and exporting keep every number, and `rules/goal.fll` is
//! the current export of `rules/goal.fz`.

use fzc::back as write;
use fzc::check::{check_text, MemoryLoader};
use fzc::eval::Evaluator;
use fzc::plan::Plan;

use crate::support::{check, root};

fn plan_of(path: &str, text: &str) -> (Plan, fzc::model::Model) {
    let c = check_text(path, text, &mut MemoryLoader::new());
    assert!(
        !c.has_errors(),
        "{path}:\n{}\n{text}",
        crate::support::rendered(&c)
    );
    let m = c.model.unwrap();
    (Plan::lower(&m, &c.sources), m)
}

fn rows(plan: &Plan) -> Vec<Vec<f64>> {
    (0..50)
        .map(|k| {
            plan.inputs
                .iter()
                .enumerate()
                .map(|(i, v)| v.lo + (v.hi - v.lo) * (((k * 7 + i * 3) % 50) as f64 / 49.0))
                .collect()
        })
        .collect()
}

fn outputs(plan: &Plan, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut e = Evaluator::new(plan);
    rows.iter().map(|r| e.eval(r).to_vec()).collect()
}

fn same(a: &[Vec<f64>], b: &[Vec<f64>], what: &str) {
    for (x, y) in a.iter().zip(b) {
        for (p, q) in x.iter().zip(y) {
            assert!(
                p.to_bits() == q.to_bits() || (p.is_nan() && q.is_nan()),
                "{what}: {p} != {q}"
            );
        }
    }
}

/// Every engine we keep in FLL: the conformance engines.
fn fll_engines() -> Vec<(String, String)> {
    let mut v = Vec::new();
    for dir in [root().join("tests/data/conformance")] {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "fll") {
                v.push((
                    p.to_string_lossy().into_owned(),
                    std::fs::read_to_string(&p).unwrap(),
                ));
            }
        }
    }
    v.sort();
    v
}

#[test]
fn import_then_export_keeps_every_number() {
    for (path, text) in fll_engines() {
        let (direct, model) = plan_of(&path, &text);
        let input = rows(&direct);
        let want = outputs(&direct, &input);
        let fz = write::to_fz(&model).expect("an FLL engine writes as .fz");
        let (imported, model2) = plan_of("imported.fz", &fz);
        same(
            &outputs(&imported, &input),
            &want,
            &format!("{path} as .fz"),
        );
        let (fll, _) = write::to_fll(&model2, None).expect("and back to FLL");
        let (exported, _) = plan_of("exported.fll", &fll);
        same(
            &outputs(&exported, &input),
            &want,
            &format!("{path} back to FLL"),
        );
    }
}

#[test]
fn the_shipped_goal_fll_is_the_export_of_goal_fz() {
    let c = check("rules/goal.fz");
    let (text, notes) = write::to_fll(c.model.as_ref().unwrap(), None).unwrap();
    assert_eq!(
        notes.len(),
        3,
        "the three outputs are exact centroids, written at resolution 100"
    );
    let shipped = std::fs::read_to_string(root().join("rules/goal.fll")).unwrap();
    assert_eq!(
        shipped, text,
        "rules/goal.fll is stale: run `fzc export rules/goal.fz -o rules/goal.fll`"
    );
}

#[test]
fn exported_goal_reaching_samples_what_exact_integrates() {
    // The export samples at resolution 100; exact and sampled centroids agree to a
    // fraction of a sample step on this engine.
    let c = check("rules/goal.fz");
    let exact = Plan::lower(c.model.as_ref().unwrap(), &c.sources);
    let (fll, _) = write::to_fll(c.model.as_ref().unwrap(), Some(100_000)).unwrap();
    let (sampled, _) = plan_of("goal.fll", &fll);
    let input = rows(&exact);
    for (a, b) in outputs(&exact, &input)
        .iter()
        .zip(outputs(&sampled, &input))
    {
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            let range = exact.outputs[k].var.hi - exact.outputs[k].var.lo;
            assert!((x - y).abs() <= 1e-6 * range, "exact {x} vs sampled {y}");
        }
    }
}

/// A supervisor cannot go through either writer: its contexts name behaviour files.
/// Both commands say so and exit 1, writing nothing.
#[test]
fn a_supervisor_is_neither_imported_nor_exported() {
    for args in [
        &["import", "rules/supervisor.fz"][..],
        &["export", "rules/supervisor.fz", "--to", "fll"][..],
    ] {
        let o = crate::support::fzc(args);
        assert_eq!(crate::support::code(&o), 1, "{args:?}");
        assert!(o.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("supervisor"), "{args:?}: {err}");
    }
}

/// `--resolution` is for what fuzzylite cannot do, exact centroids and bisectors: a
/// defuzzifier fzc samples at 100 (a maximum, or anything under `fuzzylite6`) is
/// written at 100, so that the engine keeps fzc's numbers.
#[test]
fn export_resolution_only_replaces_exact_integration() {
    let engine = |profile: &str| {
        format!(
            "engine e\n{profile}\ninput x: 0 .. 1 {{\n    a = triangle(0, 0.5, 1)\n}}\n\
             output y: 0 .. 1 {{\n    b = triangle(0, 0.5, 1)\n    defuzzify centroid\n}}\n\
             output z: 0 .. 1 {{\n    b = triangle(0, 0.5, 1)\n    defuzzify mean_of_maximum\n}}\n\
             rules {{\n    if x is a then y is b and z is b\n}}\n"
        )
    };
    for (profile, centroid) in [("", "Centroid 500"), ("profile fuzzylite6", "Centroid 100")] {
        let text = engine(profile);
        let c = check_text("e.fz", &text, &mut MemoryLoader::new());
        assert!(!c.has_errors(), "{}", crate::support::rendered(&c));
        let (fll, _) = write::to_fll(c.model.as_ref().unwrap(), Some(500)).unwrap();
        assert!(
            fll.contains(&format!("defuzzifier: {centroid}\n")),
            "{profile}:\n{fll}"
        );
        assert!(
            fll.contains("defuzzifier: MeanOfMaximum 100\n"),
            "{profile}:\n{fll}"
        );
    }
}

/// A byte-order mark before an FLL file's first line is no text, as in `.fz`.
#[test]
fn an_fll_file_may_start_with_a_byte_order_mark() {
    let text = std::fs::read_to_string(crate::support::root().join("rules/goal.fll")).unwrap();
    let plain = check_text("goal.fll", &text, &mut MemoryLoader::new());
    let marked = check_text(
        "goal.fll",
        &format!("\u{feff}{text}"),
        &mut MemoryLoader::new(),
    );
    assert!(
        !marked.has_errors(),
        "{}",
        crate::support::rendered(&marked)
    );
    assert_eq!(
        marked.model.map(|m| m.inputs.len()),
        plain.model.map(|m| m.inputs.len())
    );
}
