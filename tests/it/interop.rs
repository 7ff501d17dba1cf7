//! FLL, FIS and FCL in and out: importing and exporting keep every number, and `rules/goal.fll` is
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
            plan.inputs()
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
            let range = exact.outputs()[k].var.hi - exact.outputs()[k].var.lo;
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

/// `.fz` → `.fis` → `.fz` of `text`: the Model as `.fz` before and after, and the notes.
fn fis_round_trip(path: &str, text: &str) -> Result<(String, String, Vec<String>), String> {
    let c = check_text(path, text, &mut MemoryLoader::new());
    let model = c.model.as_ref().expect("the engine checks");
    let (fis, notes) = write::to_fis(model, &c.sources).map_err(|e| e.0)?;
    let back = check_text("exported.fis", &fis, &mut MemoryLoader::new());
    assert!(
        !back.has_errors(),
        "the exported FIS does not read back:\n{}\n{fis}",
        crate::support::rendered(&back)
    );
    // A `.fis` file reads under `profile matlab`; the rest comes back as it was, and is
    // compared under the original profile, as `--profile` evaluates it.
    let mut back_model = back.model.clone().unwrap();
    assert_eq!(back_model.profile, fzc::model::Profile::Matlab);
    back_model.profile = model.profile;
    let rewritten = restore_rewritten_terms(model, &mut back_model);
    let before = write::to_fz(model).unwrap();
    let after = write::to_fz(&back_model).unwrap();
    let (profile, notes): (Vec<String>, Vec<String>) = notes
        .into_iter()
        .map(|write::Note(n)| n)
        .partition(|n| n.contains("read as MATLAB reads it (profile matlab)"));
    assert_eq!(
        profile.len(),
        usize::from(model.profile != fzc::model::Profile::Matlab),
        "{profile:?}"
    );
    // Every input term written in another form is noted.
    for (var, term) in rewritten
        .iter()
        .filter(|(v, _)| model.input_named(v).is_some())
    {
        assert!(
            notes
                .iter()
                .any(|n| n.starts_with(&format!("the term `{term}` of `{var}` is written as"))),
            "{var}.{term} is rewritten without a note: {notes:?}"
        );
    }
    Ok((before, after, notes))
}

/// The terms the FIS writer wrote in another form (a shoulder or a ramp as strictly
/// ordered breakpoints beyond the universe), as `(variable, term)`: each must have the
/// membership of the original at 2,001 points of its universe, and is put back as it
/// was, so that the rest of the round trip compares as text.
fn restore_rewritten_terms(
    model: &fzc::model::Model,
    back: &mut fzc::model::Model,
) -> Vec<(String, String)> {
    let tol = fzc::fuzzy::Tol::of(model.profile);
    let pairs = model.inputs.iter().zip(back.inputs.iter_mut()).chain(
        model
            .outputs
            .iter()
            .map(|o| &o.var)
            .zip(back.outputs.iter_mut().map(|o| &mut o.var)),
    );
    let mut rewritten = Vec::new();
    for (v, w) in pairs {
        for (t, u) in v.terms.iter().zip(w.terms.iter_mut()) {
            if t.shape == u.shape && t.params == u.params {
                continue;
            }
            for k in 0..=2000 {
                let x = v.lo + (v.hi - v.lo) * k as f64 / 2000.0;
                let (a, b) = (
                    fzc::fuzzy::membership(t.shape, &t.params, t.height, x, tol),
                    fzc::fuzzy::membership(u.shape, &u.params, u.height, x, tol),
                );
                assert!(
                    (a - b).abs() <= 1e-12,
                    "`{}` of `{}` at {x}: {a} as written, {b} read back from FIS",
                    t.name,
                    v.name
                );
            }
            (u.shape, u.params) = (t.shape, t.params.clone());
            rewritten.push((v.name.clone(), t.name.clone()));
        }
    }
    rewritten
}

#[test]
fn fis_round_trip_keeps_every_number() {
    let path = "tests/data/interop/every_fis_shape.fz";
    let text = std::fs::read_to_string(root().join(path)).unwrap();
    let (before, after, notes) = fis_round_trip(path, &text).expect("FIS expresses it");
    // Only fuzzylite's own shapes and heights, which MATLAB does not read, and
    // breakpoints Octave wants strictly ordered, are noted.
    assert!(
        notes
            .iter()
            .all(|n| n.ends_with("which fuzzylite reads and MATLAB does not")
                || n.contains("strictly ordered as Octave's fuzzy-logic-toolkit wants")),
        "{notes:?}"
    );
    // The ramp, which MATLAB lacks, is a trapezoid beyond the universe.
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("the term `beyond` of `sonar` is written as trapmf")),
        "{notes:?}"
    );
    assert_eq!(before, after, "the .fz of the FIS differs");
    let (direct, _) = plan_of(path, &text);
    let (back, _) = plan_of("back.fz", &after);
    let input = rows(&direct);
    same(&outputs(&back, &input), &outputs(&direct, &input), path);
}

/// A random engine that FIS expresses (profile fuzzylite6): every shape FIS has, with
/// parameters at full precision, heights, rules of one proposition per input with the
/// hedges FIS codes, and weights of 3 decimals.
pub fn random_fis_engine(seed: u64) -> String {
    use rand::{Rng, SeedableRng};
    use std::fmt::Write;
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut s = format!("engine random{seed}\nprofile fuzzylite6\n");
    let n_in = rng.random_range(1..=3);
    let n_out = rng.random_range(1..=2);
    let mut terms = Vec::new();
    for v in 0..n_in + n_out {
        let output = v >= n_in;
        let _ = writeln!(
            s,
            "{} v{v}: 0 .. 1 {{",
            if output { "output" } else { "input" }
        );
        let n = rng.random_range(2..=4);
        for t in 0..n {
            let mut p = |k: usize| {
                let mut v: Vec<f64> = (0..k).map(|_| rng.random_range(0.0..1.0)).collect();
                v.sort_by(f64::total_cmp);
                v.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let shape = match (output, t % 3) {
                (true, 0) => format!("triangle({})", p(3)),
                (true, 1) => format!("trapezoid({})", p(4)),
                (true, _) => format!("gaussian({}, 0.{})", p(1), 1 + t),
                _ => match (seed as usize + v * 5 + t) % 16 {
                    0 => format!("triangle({})", p(3)),
                    1 => format!("trapezoid({})", p(4)),
                    2 => format!(
                        "gaussian({}, {})",
                        p(1),
                        0.05 + p(1).parse::<f64>().unwrap()
                    ),
                    3 => format!("gaussian_product({}, 0.2, {}, 0.3)", p(1), p(1)),
                    4 => format!(
                        "bell({}, 0.25, {})",
                        p(1),
                        1.0 + p(1).parse::<f64>().unwrap()
                    ),
                    5 => format!("pi_shape({})", p(4)),
                    6 => format!("s_shape({})", p(2)),
                    7 => format!("z_shape({})", p(2)),
                    8 => format!("sigmoid({}, 12.5)", p(1)),
                    9 => format!("sigmoid_difference({}, 10, 20, 0.9)", p(1)),
                    10 => format!("sigmoid_product({}, 10, -20, 0.9)", p(1)),
                    11 => format!("cosine({}, 0.6)", p(1)),
                    12 => format!("concave({})", p(2)),
                    13 => format!("spike({}, 0.4)", p(1)),
                    14 => format!("rectangle({})", p(2)),
                    _ => {
                        let x: Vec<String> = p(3).split(", ").map(String::from).collect();
                        format!("discrete(({}, 0), ({}, 1), ({}, 0.25))", x[0], x[1], x[2])
                    }
                },
            };
            let height = if rng.random_bool(0.25) {
                format!(" height {}", rng.random_range(0.5..1.0))
            } else {
                String::new()
            };
            let _ = writeln!(s, "    t{t} = {shape}{height}");
        }
        if output {
            let _ = writeln!(
                s,
                "    aggregate maximum\n    defuzzify centroid\n    default nan"
            );
        }
        s.push_str("}\n");
        terms.push(n);
    }
    let hedges = [
        "",
        "not ",
        "very ",
        "somewhat ",
        "seldom ",
        "extremely ",
        "very very ",
        "not very ",
    ];
    s.push_str(
        "rules {\n    conjunction minimum\n    disjunction maximum\n    implication minimum\n",
    );
    for _ in 0..rng.random_range(2..8) {
        let or = rng.random_bool(0.3);
        let mut props = Vec::new();
        for (v, n) in terms.iter().enumerate().take(n_in) {
            if props.is_empty() || rng.random_bool(0.7) {
                let h = hedges[rng.random_range(0..hedges.len())];
                props.push(format!("v{v} is {h}t{}", rng.random_range(0..*n)));
            }
        }
        let mut concl = Vec::new();
        for (v, n) in terms.iter().enumerate().skip(n_in) {
            if concl.is_empty() || rng.random_bool(0.5) {
                concl.push(format!("v{v} is t{}", rng.random_range(0..*n)));
            }
        }
        let weight = (rng.random_range(1..=1000) as f64) / 1000.0;
        let _ = writeln!(
            s,
            "    if {} then {} with {weight}",
            props.join(if or { " or " } else { " and " }),
            concl.join(" and ")
        );
    }
    s.push_str("}\n");
    s
}

#[test]
fn random_engines_that_fis_expresses_keep_every_number() {
    for seed in 0..200u64 {
        let fz = random_fis_engine(seed);
        let (before, after, notes) = fis_round_trip("random.fz", &fz)
            .unwrap_or_else(|why| panic!("seed {seed}: {why}\n{fz}"));
        assert!(
            notes
                .iter()
                .all(|n| n.ends_with("which fuzzylite reads and MATLAB does not")),
            "seed {seed}: {notes:?}"
        );
        assert_eq!(before, after, "seed {seed}:\n{fz}");
        let (direct, _) = plan_of("random.fz", &fz);
        let (back, _) = plan_of("back.fz", &after);
        let input = rows(&direct);
        same(
            &outputs(&back, &input),
            &outputs(&direct, &input),
            &format!("seed {seed}"),
        );
    }
}

#[test]
fn a_weight_fuzzylite_reads_rounded_is_a_note() {
    let text = std::fs::read_to_string(root().join("tests/data/interop/every_fis_shape.fz"))
        .unwrap()
        .replace("with 0.25", "with 0.2504");
    let (before, after, notes) = fis_round_trip("w.fz", &text).unwrap();
    assert!(
        notes.iter().any(
            |n| n.contains("w.fz:") && n.contains("fuzzylite reads the weight 0.2504 as 0.25 ")
        ),
        "{notes:?}"
    );
    // fzc reads it whole, as MATLAB does.
    assert_eq!(before, after);
}

#[test]
fn what_fis_cannot_express_is_an_error_naming_the_rule() {
    let o = crate::support::fzc(&["export", "rules/emergency.fz", "--to", "fis"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(crate::support::code(&o), 1, "{err}");
    assert!(
        err.contains("rules/emergency.fz:28:") && err.contains("mixes `and` and `or`"),
        "{err}"
    );
    assert!(o.stdout.is_empty());
    let o = crate::support::fzc(&[
        "export",
        "tests/data/interop/every_fis_shape.fz",
        "--to",
        "fis",
        "--resolution",
        "200",
    ]);
    assert_eq!(crate::support::code(&o), 2);
}

/// The engine of `every_fis_shape.fz` with its rules split into two blocks, the second
/// under the operators `ops`.
fn two_blocks(ops: &str) -> String {
    let text =
        std::fs::read_to_string(root().join("tests/data/interop/every_fis_shape.fz")).unwrap();
    text.replacen(
        "    if tilt is leaning_right then speed is stop\n",
        &format!("}}\n\nrules {{\n{ops}    if tilt is leaning_right then speed is stop\n"),
        1,
    )
}

#[test]
fn rule_blocks_that_share_their_operators_are_one_fis_rule_list() {
    let text = two_blocks("    conjunction algebraic_product\n    implication minimum\n");
    let (before, after, _) = fis_round_trip("two.fz", &text).expect("FIS expresses it");
    // Read back, the rules are one block: the same numbers.
    assert_ne!(before, after);
    let (direct, _) = plan_of("two.fz", &text);
    let (back, _) = plan_of("back.fz", &after);
    let input = rows(&direct);
    same(
        &outputs(&back, &input),
        &outputs(&direct, &input),
        "two blocks",
    );
    // Under another conjunction, the second block is named.
    let other = two_blocks("    conjunction minimum\n    implication minimum\n");
    let err = fis_round_trip("two.fz", &other).unwrap_err();
    assert!(
        err.contains("two.fz:81:")
            && err.contains("conjunction is minimum and that of the block at two.fz:66"),
        "{err}"
    );
}

#[test]
fn a_fis_file_imports_as_fz() {
    let o = crate::support::fzc(&["import", "tests/data/check/ok/octave_tipper.fis"]);
    assert_eq!(crate::support::code(&o), 0);
    let fz = String::from_utf8_lossy(&o.stdout);
    assert!(fz.contains("excellent = bell(10, 2, 4)"), "{fz}");
    assert!(
        fz.contains("if service is not very poor then tip is somewhat average"),
        "{fz}"
    );
    let (imported, _) = plan_of("imported.fz", &fz);
    let text =
        std::fs::read_to_string(root().join("tests/data/check/ok/octave_tipper.fis")).unwrap();
    let (direct, _) = plan_of("octave_tipper.fis", &text);
    let input = rows(&direct);
    same(
        &outputs(&imported, &input),
        &outputs(&direct, &input),
        "octave_tipper",
    );
}

/// `.fz` → `.fcl` → `.fz` of `text`: the Model as `.fz` before and after, and the notes.
fn fcl_round_trip(path: &str, text: &str) -> Result<(String, String, Vec<String>), String> {
    let c = check_text(path, text, &mut MemoryLoader::new());
    let model = c.model.as_ref().expect("the engine checks");
    let (fcl, notes) = write::to_fcl(model, &c.sources).map_err(|e| e.0)?;
    let back = check_text("exported.fcl", &fcl, &mut MemoryLoader::new());
    assert!(
        !back.has_errors(),
        "the exported FCL does not read back:\n{}\n{fcl}",
        crate::support::rendered(&back)
    );
    Ok((
        write::to_fz(model).unwrap(),
        write::to_fz(back.model.as_ref().unwrap()).unwrap(),
        notes.into_iter().map(|write::Note(n)| n).collect(),
    ))
}

#[test]
fn fcl_round_trip_keeps_every_number() {
    let path = "tests/data/interop/every_fis_shape.fz";
    let text = std::fs::read_to_string(root().join(path)).unwrap();
    let mut engines = vec![(path.to_string(), text)];
    engines.extend((0..100).map(|seed| (format!("random{seed}.fz"), random_fis_engine(seed))));
    for (path, text) in engines {
        let (before, after, notes) =
            fcl_round_trip(&path, &text).unwrap_or_else(|why| panic!("{path}: {why}"));
        assert_eq!(notes, Vec::<String>::new(), "{path}");
        assert_eq!(before, after, "{path}: the .fz of the FCL differs");
        let (direct, _) = plan_of(&path, &text);
        let (back, _) = plan_of("back.fz", &after);
        let input = rows(&direct);
        same(&outputs(&back, &input), &outputs(&direct, &input), &path);
    }
}

#[test]
fn what_fcl_cannot_express_is_an_error_naming_the_block() {
    let o = crate::support::fzc(&["export", "tests/data/check/ok/activation.fz", "--to", "fcl"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(crate::support::code(&o), 1, "{err}");
    assert!(
        err.contains("tests/data/check/ok/activation.fz:12:") && err.contains("activation first"),
        "{err}"
    );
    let o = crate::support::fzc(&["export", "rules/wall.fz", "--to", "fcl"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(crate::support::code(&o), 1, "{err}");
    assert!(err.contains("rules/wall.fz:30:"), "{err}");
}

/// `rules/goal.fz` exports to FIS: its `speed_limit` rules name `path_error` twice, so
/// the disjunction is written as one FIS rule per proposition and `not N and not P` as
/// a proposition on a new trapezoid, each with a note. Read back (under the file's own
/// profile, exact), the FIS gives goal reaching's numbers, on a grid of 2,500 inputs,
/// to 1e-12.
#[test]
fn goal_reaching_exports_to_fis_exactly() {
    let o = crate::support::fzc(&["export", "rules/goal.fz", "--to", "fis"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(crate::support::code(&o), 0, "{err}");
    assert!(
        err.contains("rules/goal.fz:54: written as 2 FIS rules"),
        "{err}"
    );
    assert!(
        err.contains("rules/goal.fz:55: its propositions on `path_error` are written as one, on the new term `not_N_and_not_P` = trapmf [-60 -25 25 60]"),
        "{err}"
    );
    let fis = String::from_utf8(o.stdout).unwrap();
    let back = check_text("goal.fis", &fis, &mut MemoryLoader::new());
    assert!(!back.has_errors(), "{}", crate::support::rendered(&back));
    let mut m = back.model.unwrap();
    m.profile = fzc::model::Profile::Exact;
    let fis_plan = Plan::lower(&m, &back.sources);
    let goal = check("rules/goal.fz");
    let goal_plan = Plan::lower(goal.model.as_ref().unwrap(), &goal.sources);
    let mut a = Evaluator::new(&goal_plan);
    let mut b = Evaluator::new(&fis_plan);
    let (d, p) = (&goal_plan.inputs()[0], &goal_plan.inputs()[1]);
    for i in 0..50 {
        for j in 0..50 {
            let row = [
                d.lo + (d.hi - d.lo) * i as f64 / 49.0,
                p.lo + (p.hi - p.lo) * j as f64 / 49.0,
            ];
            let (x, y) = (a.eval(&row).to_vec(), b.eval(&row).to_vec());
            for (u, v) in x.iter().zip(&y) {
                assert!(
                    (u - v).abs() <= 1e-12,
                    "at {row:?}: goal.fz {x:?}, its FIS {y:?}"
                );
            }
        }
    }
}

/// The FIS rewriting beyond goal reaching: a derived term takes a fresh name where the
/// input already has a term of its name, the rewritten engine gives the engine's
/// numbers, and a minimum that is no trapezoid (two triangles that overlap, whose
/// minimum never reaches 1) stays an error naming the rule.
#[test]
fn fis_rewrites_only_what_it_writes_exactly() {
    let text = "engine e\n\
        input x: 0 .. 10 {\n    A = trapezoid(0, 0, 2, 4)\n    B = trapezoid(6, 8, 10, 10)\n\
        \x20   not_A_and_not_B = triangle(0, 5, 10)\n    C = triangle(0, 2, 4)\n    D = triangle(1, 3, 5)\n}\n\
        output y: 0 .. 1 {\n    lo = triangle(0, 0, 0.6)\n    hi = triangle(0.4, 1, 1)\n}\n\
        rules {\n    if x is not A and x is not B then y is hi\n    if x is A or x is B then y is lo\n\
        \x20   if x is not_A_and_not_B then y is lo\n}\n";
    let c = check_text("e.fz", text, &mut MemoryLoader::new());
    let model = c.model.as_ref().expect("it checks");
    let (fis, notes) = write::to_fis(model, &c.sources).expect("FIS expresses it");
    assert!(
        fis.contains("MF6='not_A_and_not_B_2':'trapmf',[2 4 6 8]"),
        "{fis}"
    );
    assert!(
        notes.iter().any(|n| n.0.contains("written as 2 FIS rules")),
        "{notes:?}"
    );
    let back = check_text("e.fis", &fis, &mut MemoryLoader::new());
    let mut m = back.model.unwrap();
    m.profile = model.profile;
    let (a, b) = (
        Plan::lower(model, &c.sources),
        Plan::lower(&m, &back.sources),
    );
    let input: Vec<Vec<f64>> = (0..=100).map(|k| vec![k as f64 / 10.0]).collect();
    let (x, y) = (outputs(&a, &input), outputs(&b, &input));
    for (r, (p, q)) in input.iter().zip(x.iter().zip(&y)) {
        assert!(
            (p[0] - q[0]).abs() <= 1e-12,
            "x = {r:?}: {p:?} against {q:?}"
        );
    }
    let overlap = text.replace("if x is not_A_and_not_B", "if x is C and x is D");
    let c = check_text("o.fz", &overlap, &mut MemoryLoader::new());
    let e = write::to_fis(c.model.as_ref().unwrap(), &c.sources).unwrap_err();
    assert!(
        e.0.contains("o.fz:16:") && e.0.contains("names `x` twice"),
        "{}",
        e.0
    );
}

/// A shoulder or a ramp is written with strictly ordered breakpoints beyond the universe
/// (Octave's toolkit refuses equal ones), noted on an input, silent on an output (its
/// defuzzifier reads the universe only); an edge inside the universe stays, noted.
#[test]
fn shoulders_and_ramps_are_written_strictly_ordered() {
    let text = "engine e
input x: 0 .. 5 {
    low = trapezoid(0, 0, 1, 2)
    edge = triangle(1, 1, 2)
    high = ramp(3, 4)
}
output y: 0 .. 1 {
    off = triangle(0, 0, 0.5)
    on = triangle(0.5, 1, 1)
    defuzzify centroid
}
rules {
    if x is low then y is off
    if x is edge then y is on
    if x is high then y is on
}
";
    let c = check_text("e.fz", text, &mut MemoryLoader::new());
    let model = c.model.as_ref().unwrap();
    let (fis, notes) = write::to_fis(model, &c.sources).unwrap();
    let notes: Vec<String> = notes.into_iter().map(|write::Note(n)| n).collect();
    for line in [
        "MF1='low':'trapmf',[-5 0 1 2]",
        "MF2='edge':'trimf',[1 1 2]",
        "MF3='high':'trapmf',[3 4 5 10]",
        "MF1='off':'trimf',[-1 0 0.5]",
        "MF2='on':'trimf',[0.5 1 2]",
    ] {
        assert!(fis.contains(line), "{line} not in\n{fis}");
    }
    let about = |t: &str| {
        notes
            .iter()
            .filter(|n| n.contains(&format!("`{t}`")))
            .count()
    };
    assert!(
        notes.iter().any(|n| n.starts_with(
            "the term `low` of `x` is written as trapmf [-5 0 1 2], strictly ordered"
        ) && n.ends_with("below 0 it falls to 0 at -5, where the term is 0")),
        "{notes:?}"
    );
    assert!(
        notes.iter().any(|n| n
            .starts_with("the term `edge` of `x` has breakpoints that are not strictly ordered")),
        "{notes:?}"
    );
    assert!(
        notes
            .iter()
            .any(|n| n.contains("`high` of `x`") && n.ends_with("where the ramp stays 1")),
        "{notes:?}"
    );
    assert_eq!((about("off"), about("on")), (0, 0), "{notes:?}");
    // The same numbers on the universe, read back as MATLAB reads them.
    let (direct, _) = plan_of(
        "e.fz",
        &text.replace("engine e", "engine e\nprofile matlab"),
    );
    let (back, _) = plan_of("e.fis", &fis);
    let input: Vec<Vec<f64>> = (0..=500).map(|k| vec![k as f64 / 100.0]).collect();
    same(&outputs(&back, &input), &outputs(&direct, &input), "e.fz");
}
