//! Numbers against fuzzylite 6.0: |ours − theirs| ≤ 1e-9 · max(1, |theirs|), NaN where
//! fuzzylite gives NaN.
//!
//! - `reference_tables`: our own engines with tables fuzzylite computed
//!   (`scripts/references.sh` regenerates them); runs in every `cargo test`.
//! - The live suites run fuzzylite itself: every example engine of Debian's package, and
//!   random engines. They run when `FZC_FUZZYLITE=1`, and then fail, not skip, if the
//!   `fuzzylite` binary is missing. `.ci/run` installs the package and sets it.

use std::path::{Path, PathBuf};
use std::process::Command;

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;

use crate::support::root;

const LIVE: &str = "FZC_FUZZYLITE";
const EXAMPLES: &str = "/usr/share/doc/fuzzylite/examples";

fn live() -> bool {
    std::env::var_os(LIVE).is_some_and(|v| !v.is_empty() && v != "0")
}

fn close(a: f64, b: f64) -> bool {
    if b.is_nan() {
        return a.is_nan();
    }
    if b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

fn parse_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|t| {
                    fzc::fld::parse_number(t)
                        .unwrap_or_else(|| panic!("not a number `{t}` in `{l}`"))
                })
                .collect()
        })
        .collect()
}

/// Our outputs for each row, evaluated in order on one state as fuzzylite does.
fn ours(path: &str, text: &str, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let c = fzc::check::check_text(path, text, &mut MemoryLoader::new());
    assert!(
        !c.has_errors(),
        "{path} does not check:\n{}",
        crate::support::rendered(&c)
    );
    let plan = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
    assert_eq!(plan.validate(), Ok(()));
    let mut e = Evaluator::new(&plan);
    rows.iter().map(|r| e.eval(r).to_vec()).collect()
}

/// Compares our outputs with fuzzylite's rows (its input columns first).
fn compare(what: &str, inputs: &[Vec<f64>], ours: &[Vec<f64>], theirs: &[Vec<f64>]) {
    assert_eq!(ours.len(), theirs.len(), "{what}: row count");
    for (i, (o, t)) in ours.iter().zip(theirs).enumerate() {
        let n_in = t.len() - o.len();
        for (j, (a, b)) in o.iter().zip(&t[n_in..]).enumerate() {
            assert!(
                close(*a, *b),
                "{what}: row {} (inputs {:?}) output {j}: ours {a:?}, fuzzylite {b:?}",
                i + 1,
                inputs[i]
            );
        }
    }
}

#[test]
fn reference_tables() {
    let dir = root().join("tests/data/conformance");
    let mut n = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fll"))
        .collect();
    entries.sort();
    for fll in entries {
        let stem = fll.file_stem().unwrap().to_string_lossy().to_string();
        let inputs =
            parse_rows(&std::fs::read_to_string(dir.join(format!("{stem}.in.fld"))).unwrap());
        let reference =
            parse_rows(&std::fs::read_to_string(dir.join(format!("{stem}.ref.fld"))).unwrap());
        let text = std::fs::read_to_string(&fll).unwrap();
        let got = ours(&format!("{stem}.fll"), &text, &inputs);
        compare(&stem, &inputs, &got, &reference);
        n += 1;
    }
    assert!(n >= 10, "expected the conformance engines, found {n}");
}

/// Runs fuzzylite on an engine and data file; panics on any error it prints.
fn fuzzylite(fll: &Path, data: &Path, rows: usize) -> Vec<Vec<f64>> {
    let out = Command::new("fuzzylite")
        .args(["-i"])
        .arg(fll)
        .args(["-of", "fld", "-d"])
        .arg(data)
        .args(["-decimals", "17", "-dheader", "false"])
        .output()
        .unwrap_or_else(|e| {
            panic!("{LIVE} is set but fuzzylite cannot run ({e}): apt-get install fuzzylite")
        });
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // fuzzylite exits 0 even on errors, and prints them among the data.
    assert!(
        !stdout.contains("error") && !stderr.contains("error"),
        "fuzzylite failed on {}:\n{stdout}\n{stderr}",
        fll.display()
    );
    let parsed = parse_rows(&stdout);
    assert_eq!(
        parsed.len(),
        rows,
        "fuzzylite gave {} rows for {} on {}",
        parsed.len(),
        rows,
        fll.display()
    );
    parsed
}

fn example_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "fll") {
                out.push(p);
            }
        }
    }
    let mut v = Vec::new();
    walk(Path::new(EXAMPLES), &mut v);
    v.sort();
    v
}

/// Rows over each input's range, with its ends and middle, from a fixed seed.
fn grid_rows(plan: &fzc::plan::Plan, n: usize, seed: u64) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n)
        .map(|k| {
            plan.inputs
                .iter()
                .map(|v| match k % 10 {
                    0 => v.lo,
                    1 => v.hi,
                    2 => 0.5 * (v.lo + v.hi),
                    _ => rng.random_range(v.lo..=v.hi),
                })
                .collect()
        })
        .collect()
}

fn write_rows(path: &Path, rows: &[Vec<f64>]) {
    let text: String = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect();
    std::fs::write(path, text).unwrap();
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fzc-conformance-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn live_every_fuzzylite_example() {
    if !live() {
        return;
    }
    let files = example_files();
    assert!(
        files.len() >= 20,
        "{LIVE} is set but {EXAMPLES} has {} engines: apt-get install fuzzylite",
        files.len()
    );
    for (k, fll) in files.iter().enumerate() {
        let text = std::fs::read_to_string(fll).unwrap();
        let path = fll.to_string_lossy().to_string();
        let c = fzc::check::check_text(&path, &text, &mut MemoryLoader::new());
        let plan =
            fzc::plan::Plan::lower(c.model.as_ref().expect("every example checks"), &c.sources);
        let rows = grid_rows(&plan, 400, k as u64);
        let data = scratch(&format!("example{k}.fld"));
        write_rows(&data, &rows);
        let theirs = fuzzylite(fll, &data, rows.len());
        compare(&path, &rows, &ours(&path, &text, &rows), &theirs);
    }
}

#[test]
fn live_random_engines() {
    if !live() {
        return;
    }
    for seed in 0..300u64 {
        let (fll, data) = fzc::synth::random_fll(seed);
        let rows = parse_rows(&data);
        let fll_path = scratch(&format!("random{seed}.fll"));
        let data_path = scratch(&format!("random{seed}.fld"));
        std::fs::write(&fll_path, &fll).unwrap();
        std::fs::write(&data_path, &data).unwrap();
        let theirs = fuzzylite(&fll_path, &data_path, rows.len());
        compare(
            &format!("random engine {seed}:\n{fll}"),
            &rows,
            &ours("random.fll", &fll, &rows),
            &theirs,
        );
    }
}
