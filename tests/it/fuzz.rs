//! A fuzzing harness on the stable toolchain: seeded mutations (those of `mutate.rs`)
//! of a corpus per reader — `.fz` files, `.fll`, `.fis` and `.fcl` engines (each then
//! planned and evaluated), FLD and CSV tables, world TOML, experiment TOML, Q-tables,
//! and `.fz` files through `fzc fmt` — each of which must end without a panic,
//! within a hang guard, with an error located inside the text it read.
//!
//! `cargo test` runs a few cases per reader; `FZC_FUZZ_CASES=N` runs N (`.ci/run` sets
//! a budget). A failing case is kept by proptest under `tests/data/fuzz/` and replayed
//! first on every later run.

use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

use crate::mutate::{apply, mutation, Mutation};
use crate::support::root;

fn cases() -> u32 {
    std::env::var("FZC_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48)
}

fn config(name: &'static str) -> Config {
    scaled(name, 1)
}

/// [`config`] with a `divisor`-th of the cases, for a target whose case costs more.
fn scaled(name: &'static str, divisor: u32) -> Config {
    Config {
        cases: (cases() / divisor).max(16),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(name))),
        ..Config::default()
    }
}

/// The files under `dir` (from the crate root) whose names end with `ext`.
fn corpus(dir: &str, ext: &str) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(ext))
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (crate::support::relative(&p), bytes)
        })
        .collect();
    out.sort();
    assert!(!out.is_empty(), "no {ext} under {dir}");
    out
}

/// Runs `f` on its own thread: a panic is a failure, and so is not ending in 20 s (a
/// hang guard, not a speed claim).
fn guarded<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> Result<T, TestCaseError> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(20))
        .map_err(|_| TestCaseError::fail("panicked or did not finish"))
}

/// The mutated text of corpus entry `which`, after two mutations.
fn mutated(
    corpus: &[(String, Vec<u8>)],
    which: usize,
    m: &Mutation,
    m2: &Mutation,
) -> (String, String) {
    let (path, src) = &corpus[which % corpus.len()];
    let bytes = apply(m2, &apply(m, src));
    (path.clone(), String::from_utf8_lossy(&bytes).into_owned())
}

/// An error offset inside the text (its end included).
fn inside(offset: usize, text: &str, what: &str) -> Result<(), TestCaseError> {
    if offset > text.len() || !text.is_char_boundary(offset) {
        return Err(TestCaseError::fail(format!(
            "{what}: offset {offset} outside the text"
        )));
    }
    Ok(())
}

/// A located error's line and column lie within `text` (a column one past a line's
/// end, or a line one past the last, points at the end).
fn located_inside(e: &fzc::source::Located, text: &str) -> Result<(), TestCaseError> {
    let lines: Vec<&str> = text.split('\n').collect();
    let fits = e.line >= 1
        && e.column >= 1
        && lines
            .get(e.line - 1)
            .is_some_and(|l| e.column <= l.chars().count() + 1);
    if !fits {
        return Err(TestCaseError::fail(format!(
            "{}: {}:{} outside the text",
            e.message, e.line, e.column
        )));
    }
    Ok(())
}

/// Checks a (mutated) engine or behaviour with `loader` for what it uses; where it
/// checks, plans it and evaluates it on inputs at and beyond its universes.
fn check_and_run(
    path: String,
    text: String,
    mut loader: fzc::check::MemoryLoader,
) -> Result<fzc::check::Checked, TestCaseError> {
    guarded(move || {
        let c = fzc::check::check_text(&path, &text, &mut loader);
        if let Some(model) = &c.model {
            let plan = fzc::plan::Plan::lower(model, &c.sources);
            let mut e = fzc::eval::Evaluator::new(&plan);
            for v in [f64::NAN, -1e300, 0.0, 0.5, 1e300] {
                let row: Vec<f64> = plan
                    .inputs()
                    .iter()
                    .map(|i| if v == 0.5 { 0.5 * (i.lo + i.hi) } else { v })
                    .collect();
                e.eval(&row);
            }
        }
        c
    })
}

/// Every diagnostic has a location inside the text it points into.
fn located(checked: &fzc::check::Checked) -> Result<(), TestCaseError> {
    for d in &checked.diagnostics {
        let span = d
            .primary_span()
            .ok_or_else(|| TestCaseError::fail(format!("no location: {}", d.message)))?;
        inside(
            span.end as usize,
            &checked.sources.get(span.file).text,
            &d.message,
        )?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/fll.txt"))]
    /// Engines: check, plan, evaluate on inputs at and beyond their universes.
    #[test]
    fn fuzz_fll_engines(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let mut engines = corpus("tests/data/conformance", ".fll");
        engines.push(("rules/goal.fll".into(), std::fs::read(root().join("rules/goal.fll")).unwrap()));
        let (path, text) = mutated(&engines, which, &m, &m2);
        located(&check_and_run(path, text, fzc::check::MemoryLoader::new())?)?;
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/fis.txt"))]
    /// MATLAB FIS and IEC FCL engines: check, plan, evaluate on inputs at and beyond
    /// their universes.
    #[test]
    fn fuzz_fis_engines(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let mut engines = corpus("tests/data/check/ok", ".fis");
        engines.extend(corpus("tests/data/check/err", ".fis"));
        engines.extend(corpus("tests/data/check/ok", ".fcl"));
        engines.extend(corpus("tests/data/check/err", ".fcl"));
        let (path, text) = mutated(&engines, which, &m, &m2);
        located(&check_and_run(path, text, fzc::check::MemoryLoader::new())?)?;
    }
}

/// Every engine fuzzylite ships (`.fll`, `.fis`, `.fcl`), read once; none is an error
/// (the package is missing).
fn fuzzylite_examples() -> &'static Vec<(String, Vec<u8>)> {
    static EXAMPLES: std::sync::OnceLock<Vec<(String, Vec<u8>)>> = std::sync::OnceLock::new();
    EXAMPLES.get_or_init(|| {
        let v: Vec<(String, Vec<u8>)> = ["fll", "fis", "fcl"]
            .into_iter()
            .flat_map(crate::conformance::example_files_of)
            .map(|p| (p.to_string_lossy().into_owned(), std::fs::read(&p).unwrap()))
            .collect();
        assert!(
            v.len() > 50,
            "{} has too few engines: apt-get install fuzzylite",
            crate::conformance::EXAMPLES
        );
        v
    })
}

proptest! {
    #![proptest_config(scaled("tests/data/fuzz/fuzzylite_examples.txt", 3))]
    /// fuzzylite's own engines, mutated, half of them with a byte-order mark and CRLF
    /// line ends: check, plan, evaluate.
    #[test]
    #[ignore = "needs fuzzylite"]
    fn fuzz_fuzzylite_examples(which in any::<usize>(), m in mutation(), m2 in mutation(), crlf in any::<bool>()) {
        let examples = fuzzylite_examples();
        let (path, mut text) = mutated(examples, which, &m, &m2);
        if crlf {
            text = format!("\u{feff}{}", text.replace('\n', "\r\n"));
        }
        located(&check_and_run(path, text, fzc::check::MemoryLoader::new())?)?;
    }
}

/// Files by path, and a loader holding them.
type Corpus = (Vec<(String, Vec<u8>)>, fzc::check::MemoryLoader);

/// The `.fz` corpus (the shipped rules and the fixtures), and a loader holding it and
/// the fixtures' support modules; read once.
fn fz_corpus() -> &'static Corpus {
    static CORPUS: std::sync::OnceLock<Corpus> = std::sync::OnceLock::new();
    CORPUS.get_or_init(|| {
        let mut files = corpus("rules", ".fz");
        files.extend(corpus("rules/paper", ".fz"));
        files.extend(corpus("tests/data/check/ok", ".fz"));
        files.extend(corpus("tests/data/check/err", ".fz"));
        let mut loader = fzc::check::MemoryLoader::new();
        for (path, bytes) in files
            .iter()
            .chain(&corpus("tests/data/check/ok/support", ".fz"))
        {
            loader
                .files
                .insert(fzc::check::normalize(path), bytes.clone());
        }
        (files, loader)
    })
}

proptest! {
    #![proptest_config(scaled("tests/data/fuzz/fz.txt", 3))]
    /// `.fz` behaviours, engines, supervisors and modules, with the modules they use
    /// unmutated: check, plan, evaluate.
    #[test]
    fn fuzz_fz_files(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let (files, loader) = fz_corpus();
        let (path, text) = mutated(files, which, &m, &m2);
        located(&check_and_run(path, text, loader.clone())?)?;
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/fld.txt"))]
    #[test]
    fn fuzz_fld_tables(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let tables = corpus("tests/data/conformance", ".fld");
        let (_, text) = mutated(&tables, which, &m, &m2);
        // The same rows comma-separated feed the CSV reader.
        let csv = text.replace(' ', ",");
        let (t, c) = (text.clone(), csv.clone());
        let results = guarded(move || [fzc::fld::parse(&t).err(), fzc::fld::parse_csv(&c).err()])?;
        for (e, text) in results.iter().zip([&text, &csv]) {
            if let Some(e) = e {
                prop_assert!(e.line >= 1 && e.line <= text.lines().count().max(1) + 1, "line {} of {}", e.line, text.lines().count());
                prop_assert!(e.column >= 1 && e.column <= text.lines().nth(e.line - 1).map_or(0, |l| l.chars().count()) + 1, "column {} of line {}", e.column, e.line);
            }
        }
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/world.txt"))]
    #[test]
    fn fuzz_world_files(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let mut worlds = corpus("examples/worlds", ".toml");
        worlds.extend(corpus("examples/worlds/curriculum", ".toml"));
        let (_, text) = mutated(&worlds, which, &m, &m2);
        let t = text.clone();
        // The first world only: a count of large generated worlds is slow, not wrong.
        let result = guarded(move || fzc::sim::world::file::parse(&t).err())?;
        if let Some(e) = result {
            located_inside(&e, &text)?;
        }
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/experiment.txt"))]
    #[test]
    fn fuzz_experiment_files(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let experiments = corpus("examples/experiments", ".toml");
        let (_, text) = mutated(&experiments, which, &m, &m2);
        let t = text.clone();
        let result = guarded(move || fzc::learn::Config::parse(&t).err())?;
        if let Some(e) = result {
            located_inside(&e, &text)?;
        }
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/qtable.txt"))]
    #[test]
    fn fuzz_q_tables(m in mutation(), m2 in mutation(), navigate in any::<bool>()) {
        let config = fzc::learn::Config {
            states: if navigate { fzc::learn::States::Navigate } else { fzc::learn::States::Paper },
            ..fzc::learn::Config::default()
        };
        let decisions = ["goal_reaching", "obstacle_avoidance", "wall_following", "emergency"];
        let mut q = fzc::learn::QTable::new(decisions.iter().map(|d| d.to_string()).collect(), config, Vec::new());
        q.values[3][1] = -1234.5;
        let json = q.to_json();
        let (_, text) = mutated(&[("q.json".into(), json.into_bytes())], 0, &m, &m2);
        let t = text.clone();
        let result = guarded(move || fzc::learn::QTable::parse(&t).err())?;
        if let Some(e) = result {
            prop_assert!(e.line >= 1 && e.line <= text.lines().count().max(1) + 1);
            prop_assert!(e.column >= 1);
        }
    }
}

proptest! {
    #![proptest_config(scaled("tests/data/fuzz/degrees.txt", 25))]
    /// Exact and fuzzylite6 evaluation is total: degrees up to 1e6 (a `function` term),
    /// every implication and aggregation, centroids and bisectors exact and sampled,
    /// return, whatever number they give.
    #[test]
    fn fuzz_degrees_above_one_return(
        scale in prop_oneof![Just(1.0), Just(3.0), Just(1e3), Just(1e6)],
        implication in 0usize..6,
        aggregation in 0usize..7,
        defuzzifier in 0usize..4,
        fuzzylite in any::<bool>(),
        width in prop_oneof![Just(0.5), Just(1e-3), Just(1e-6)],
        xs in proptest::collection::vec(0.0f64..1.0, 3),
    ) {
        let tnorms = ["minimum", "algebraic_product", "einstein_product", "hamacher_product", "drastic_product", "nilpotent_minimum"];
        let snorms = ["maximum", "unbounded_sum", "hamacher_sum", "einstein_sum", "algebraic_sum", "bounded_sum", "normalized_sum"];
        let defuzz = ["centroid", "bisector", "centroid(100)", "bisector(1000)"];
        let text = format!(
            "engine degrees\nprofile {}\ninput x: 0 .. 1 {{\n    a = function({scale} * x)\n    b = function({scale} * (1 - x))\n}}\n\
             output y: 0 .. 1 {{\n    p = triangle(0, 0.3, 0.6)\n    q = spike(0.7, {width})\n    aggregate {}\n    defuzzify {}\n}}\n\
             rules {{\n    implication {}\n    if x is a then y is p\n    if x is b then y is q\n    if x is a then y is q\n}}\n",
            if fuzzylite { "fuzzylite6" } else { "exact" },
            snorms[aggregation],
            defuzz[defuzzifier],
            tnorms[implication],
        );
        let checked = text.clone();
        let outs = guarded(move || {
            let c = fzc::check::check_text("degrees.fz", &checked, &mut fzc::check::MemoryLoader::new());
            let model = c.model.as_ref()?;
            let plan = fzc::plan::Plan::lower(model, &c.sources);
            let mut e = fzc::eval::Evaluator::new(&plan);
            Some(xs.iter().map(|&x| e.eval(&[x])[0]).collect::<Vec<f64>>())
        })?;
        prop_assert!(outs.is_some(), "does not check:\n{text}");
    }
}

proptest! {
    #![proptest_config(config("tests/data/fuzz/fmt.txt"))]
    /// fmt: a mutated .fz file is formatted, or refused with an error inside it; what is
    /// formatted is its own formatting.
    #[test]
    fn fuzz_fmt(which in any::<usize>(), m in mutation(), m2 in mutation()) {
        let mut files = corpus("rules", ".fz");
        files.extend(corpus("tests/data/check/ok", ".fz"));
        let (_, text) = mutated(&files, which, &m, &m2);
        let (text, once, twice) = guarded(move || {
            let id = fzc::source::FileId(0);
            let once = fzc::back::fmt::format_text(id, &text);
            let twice = once.as_ref().ok().map(|f| fzc::back::fmt::format_text(id, f));
            (text, once, twice)
        })?;
        match (once, twice) {
            (Err(d), _) => {
                let span = d.primary_span().ok_or_else(|| TestCaseError::fail("no location"))?;
                inside(span.end as usize, &text, &d.message)?;
            }
            (Ok(f), Some(Ok(g))) => prop_assert_eq!(f, g, "not idempotent"),
            (Ok(f), _) => return Err(TestCaseError::fail(format!("its formatting is refused:\n{f}"))),
        }
    }
}
