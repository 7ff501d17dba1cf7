//! Numbers against fuzzylite 6.0: |ours − theirs| ≤ 1e-9 · max(1, |theirs|), NaN where
//! fuzzylite gives NaN.
//!
//! - `reference_tables`: our own engines with tables fuzzylite computed
//!   (`scripts/references.sh` regenerates them); runs in every `cargo test`.
//! - The live suites run fuzzylite itself: every example engine of Debian's package, and
//!   random engines. They are ignored tests (`needs fuzzylite`): `cargo test` lists them
//!   as ignored, `cargo test -- --ignored` runs them, and then they fail, not skip, if
//!   the `fuzzylite` binary is missing. `.ci/run` installs the package and runs them.

use std::path::{Path, PathBuf};
use std::process::Command;

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;

use crate::support::{root, scratch_dir};

pub(crate) const EXAMPLES: &str = "/usr/share/doc/fuzzylite/examples";

fn close(a: f64, b: f64) -> bool {
    within(a, b, 1e-9)
}

/// |a − b| ≤ `rel` · max(1, |b|); NaN only with NaN, an infinity only with itself.
pub(crate) fn within(a: f64, b: f64, rel: f64) -> bool {
    if b.is_nan() {
        return a.is_nan();
    }
    if b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= rel * b.abs().max(1.0)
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
    fuzzylite_as(fll, "fll", data, rows)
}

/// Runs fuzzylite on an engine in `format` (`fll`, `fis`) and a data file.
fn fuzzylite_as(fll: &Path, format: &str, data: &Path, rows: usize) -> Vec<Vec<f64>> {
    let out = Command::new("fuzzylite")
        .args(["-i"])
        .arg(fll)
        .args(["-if", format, "-of", "fld", "-d"])
        .arg(data)
        .args(["-decimals", "17", "-dheader", "false"])
        .output()
        .unwrap_or_else(|e| panic!("fuzzylite cannot run ({e}): apt-get install fuzzylite"));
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
    example_files_of("fll")
}

/// Every example fuzzylite ships with extension `ext`, sorted.
pub(crate) fn example_files_of(ext: &str) -> Vec<PathBuf> {
    fn walk(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, ext, out);
            } else if p.extension().is_some_and(|x| x == ext) {
                out.push(p);
            }
        }
    }
    let mut v = Vec::new();
    walk(Path::new(EXAMPLES), ext, &mut v);
    v.sort();
    v
}

/// Rows over each input's range, with its ends and middle, from a fixed seed.
pub(crate) fn grid_rows(plan: &fzc::plan::Plan, n: usize, seed: u64) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n)
        .map(|k| {
            plan.inputs()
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
    scratch_dir("conformance").join(name)
}

#[test]
#[ignore = "needs fuzzylite"]
fn live_every_fuzzylite_example() {
    let files = example_files();
    assert!(
        files.len() >= 20,
        "{EXAMPLES} has {} engines: apt-get install fuzzylite",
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

/// Every `.fis` example fuzzylite ships, read by fzc and by fuzzylite, evaluated on the
/// same inputs; each written back as FIS by fzc and read by fuzzylite again.
#[test]
#[ignore = "needs fuzzylite"]
fn live_every_fuzzylite_fis_example() {
    live_examples_in("fis");
}

/// Every `.fcl` example fuzzylite ships, read by fzc and by fuzzylite, evaluated on the
/// same inputs; each written back as FCL by fzc and read by fuzzylite again.
#[test]
#[ignore = "needs fuzzylite"]
fn live_every_fuzzylite_fcl_example() {
    live_examples_in("fcl");
}

/// The examples of extension `ext` (`fis`, `fcl`) against fuzzylite, every one of them
/// read (a `.fis` rule that uses no input, which fuzzylite writes for a rule on an
/// output and never fires, is W009 and never fires in fzc either).
fn live_examples_in(ext: &str) {
    let files = example_files_of(ext);
    assert!(
        files.len() >= 15,
        "{EXAMPLES} has {} .{ext} engines: apt-get install fuzzylite",
        files.len()
    );
    let (mut agreed, mut largest) = (0, 0.0f64);
    for (k, file) in files.iter().enumerate() {
        let text = std::fs::read_to_string(file).unwrap();
        let path = file.to_string_lossy().to_string();
        let c = fzc::check::check_text(&path, &text, &mut MemoryLoader::new());
        let model = c
            .model
            .as_ref()
            .unwrap_or_else(|| panic!("{path} does not check:\n{}", crate::support::rendered(&c)));
        let plan = fzc::plan::Plan::lower(model, &c.sources);
        let rows = grid_rows(&plan, 400, 1000 + k as u64);
        let data = scratch(&format!("{ext}{k}.fld"));
        write_rows(&data, &rows);
        let theirs = fuzzylite_as(file, ext, &data, rows.len());
        // A `.fis` file reads under `profile matlab`: fuzzylite's numbers are those of
        // `--profile fuzzylite6`.
        let mut as_fuzzylite = model.clone();
        as_fuzzylite.profile = fzc::model::Profile::Fuzzylite6;
        let plan = fzc::plan::Plan::lower(&as_fuzzylite, &c.sources);
        let mut e = Evaluator::new(&plan);
        let got: Vec<Vec<f64>> = rows.iter().map(|r| e.eval(r).to_vec()).collect();
        compare(&path, &rows, &got, &theirs);
        // Written back in its format by fzc, fuzzylite reads the same engine.
        let back = match ext {
            "fis" => fzc::back::to_fis(model, &c.sources),
            _ => fzc::back::to_fcl(model, &c.sources),
        };
        let (written_text, _) =
            back.unwrap_or_else(|e| panic!("{path} does not write back as .{ext}: {}", e.0));
        let written = scratch(&format!("back{k}.{ext}"));
        std::fs::write(&written, &written_text).unwrap();
        let again = fuzzylite_as(&written, ext, &data, rows.len());
        compare(&format!("{path} written by fzc"), &rows, &got, &again);
        for (o, t) in got.iter().zip(&theirs) {
            for (a, b) in o.iter().zip(&t[t.len() - o.len()..]) {
                if a.is_finite() && b.is_finite() {
                    largest = largest.max((a - b).abs());
                }
            }
        }
        agreed += 1;
    }
    assert_eq!(agreed, files.len());
    eprintln!("{agreed} .{ext} examples agree with fuzzylite; largest difference {largest:e}");
}

/// Random engines that FIS expresses, written as FIS and as FCL by fzc: fuzzylite's
/// evaluation of each against fzc's of the `.fz`.
#[test]
#[ignore = "needs fuzzylite"]
fn live_random_engines_exported_to_fis() {
    for seed in 0..100u64 {
        let fz = crate::interop::random_fis_engine(seed);
        let c = fzc::check::check_text("random.fz", &fz, &mut MemoryLoader::new());
        let model = c.model.as_ref().expect("the random engine checks");
        let (fis, _) = fzc::back::to_fis(model, &c.sources).expect("FIS expresses it");
        let plan = fzc::plan::Plan::lower(model, &c.sources);
        let rows = grid_rows(&plan, 100, seed);
        let fis_path = scratch(&format!("random{seed}.fis"));
        let data_path = scratch(&format!("random_fis{seed}.fld"));
        std::fs::write(&fis_path, &fis).unwrap();
        write_rows(&data_path, &rows);
        let theirs = fuzzylite_as(&fis_path, "fis", &data_path, rows.len());
        let got = ours("random.fz", &fz, &rows);
        compare(
            &format!("random FIS engine {seed}:\n{fis}"),
            &rows,
            &got,
            &theirs,
        );
        let (fcl, _) = fzc::back::to_fcl(model, &c.sources).expect("FCL expresses it");
        let fcl_path = scratch(&format!("random{seed}.fcl"));
        std::fs::write(&fcl_path, &fcl).unwrap();
        let theirs = fuzzylite_as(&fcl_path, "fcl", &data_path, rows.len());
        compare(
            &format!("random FCL engine {seed}:\n{fcl}"),
            &rows,
            &got,
            &theirs,
        );
    }
}

/// The first seed of a random suite: 0, or `N` from `var=N`, to run engines never looked
/// at before.
fn first_seed(var: &str) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0)
}

#[test]
#[ignore = "needs fuzzylite"]
fn live_random_engines() {
    let mut unordered = 0;
    let first = first_seed("FZC_RANDOM_SEED");
    for seed in first..first + 300 {
        let (fll, data) = crate::synth::random_fll(seed);
        let c = fzc::check::check_text("random.fll", &fll, &mut MemoryLoader::new());
        unordered += c
            .diagnostics
            .iter()
            .any(|d| d.code == fzc::diag::Code::UnorderedParameters) as u32;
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
    // Terms written out of order are evaluated as fuzzylite evaluates them (W007).
    assert!(
        unordered >= 30,
        "{unordered} engines with terms out of order"
    );
}

/// The random engine `seed` as `.fz` under the exact profile, its centroids and
/// bisectors at `resolution` (`None`: exact).
fn exact_variant(seed: u64, resolution: Option<u32>) -> Option<String> {
    let (fll, _) = crate::synth::random_fll(seed);
    let c = fzc::check::check_text("r.fll", &fll, &mut MemoryLoader::new());
    let fz = fzc::back::to_fz(c.model.as_ref()?).ok()?;
    let mut out = String::new();
    let mut integral = false;
    for line in fz.lines() {
        if line.starts_with("profile ") {
            continue;
        }
        let t = line.trim_start();
        let replaced = ["centroid", "bisector"].iter().find_map(|d| {
            t.starts_with(&format!("defuzzify {d}("))
                .then(|| match resolution {
                    Some(r) => format!("    defuzzify {d}({r})"),
                    None => format!("    defuzzify {d}"),
                })
        });
        if replaced.is_some() {
            integral = true;
        }
        out.push_str(&replaced.unwrap_or_else(|| line.to_string()));
        out.push('\n');
    }
    // Linear terms must have one coefficient per input outside fuzzylite6.
    let checks = !fzc::check::check_text("e.fz", &out, &mut MemoryLoader::new()).has_errors();
    (integral && checks).then_some(out)
}

/// Exact centroids and bisectors against dense sampling of the same sets: a gross error
/// (a wrong piece of the envelope) shows as a difference of a whole term.
#[test]
fn exact_defuzzifiers_agree_with_dense_sampling() {
    let mut compared = 0;
    for seed in 0..100u64 {
        let (Some(exact), Some(sampled)) =
            (exact_variant(seed, None), exact_variant(seed, Some(4_000)))
        else {
            continue;
        };
        let (_, data) = crate::synth::random_fll(seed);
        let rows: Vec<Vec<f64>> = parse_rows(&data).into_iter().take(20).collect();
        let a = ours("exact.fz", &exact, &rows);
        let b = ours("sampled.fz", &sampled, &rows);
        let c = fzc::check::check_text("exact.fz", &exact, &mut MemoryLoader::new());
        let plan = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
        for (ra, rb) in a.iter().zip(&b) {
            for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
                let o = &plan.outputs()[k];
                let range = o.var.hi - o.var.lo;
                let ok = (x.is_nan() && y.is_nan()) || (x - y).abs() <= 5e-3 * range;
                assert!(
                    ok,
                    "seed {seed}, output {}: exact {x}, sampled {y}\n{exact}",
                    o.var.name
                );
            }
        }
        compared += 1;
    }
    assert!(
        compared >= 10,
        "only {compared} engines had integral outputs"
    );
}

/// Exact mode against fuzzylite sampling at resolution 10^6, within 1e-6 of the output
/// range, on the shipped goal-reaching behaviour and random engines.
#[test]
#[ignore = "needs fuzzylite"]
fn live_exact_against_fuzzylite_at_high_resolution() {
    let goal = crate::support::check("rules/goal.fz");
    let goal_model = goal.model.as_ref().unwrap();
    let mut cases: Vec<(String, String)> = vec![(
        fzc::back::to_fll(goal_model, None).unwrap().0,
        fzc::back::to_fz(goal_model).unwrap(),
    )];
    for seed in 0..12u64 {
        if let Some(fz) = exact_variant(seed, None) {
            let c = fzc::check::check_text("e.fz", &fz, &mut MemoryLoader::new());
            let m = c.model.unwrap();
            cases.push((fzc::back::to_fll(&m, None).unwrap().0, fz));
        }
    }
    let (mut compared, mut skipped) = (0usize, 0usize);
    for (k, (fll, fz)) in cases.iter().enumerate() {
        let fll = fll
            .lines()
            .map(|l| match l.trim_start().strip_prefix("defuzzifier: ") {
                Some(d) if d.starts_with("Centroid") || d.starts_with("Bisector") => {
                    format!(
                        "  defuzzifier: {} 1000000",
                        d.split_whitespace().next().unwrap()
                    )
                }
                _ => l.to_string(),
            })
            .collect::<Vec<_>>()
            .join("\n");
        let fll_path = scratch(&format!("exact{k}.fll"));
        std::fs::write(&fll_path, &fll).unwrap();
        let c = fzc::check::check_text("e.fz", fz, &mut MemoryLoader::new());
        let plan = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
        let rows = grid_rows(&plan, 300, k as u64);
        let data = scratch(&format!("exact{k}.fld"));
        write_rows(&data, &rows);
        let theirs = fuzzylite(&fll_path, &data, rows.len());
        let got = ours("e.fz", fz, &rows);
        // Rows where the profiles differ before defuzzification (a degree under
        // fuzzylite's 1e-6 trigger threshold, its tolerant comparisons) say nothing
        // about integration: both profiles sampled alike tell them apart.
        let sampled_fz = sampled_variant(fz, 10_000);
        let sampled_exact = ours("s.fz", &sampled_fz, &rows);
        let sampled_fl6 = ours("s6.fz", &with_profile(&sampled_fz, "fuzzylite6"), &rows);
        for (i, (o, t)) in got.iter().zip(&theirs).enumerate() {
            let n_in = t.len() - o.len();
            for (j, (a, b)) in o.iter().zip(&t[n_in..]).enumerate() {
                let out = &plan.outputs()[j];
                if !matches!(
                    out.defuzzifier,
                    Some(fzc::model::Defuzzifier::Centroid { resolution: None })
                        | Some(fzc::model::Defuzzifier::Bisector { resolution: None })
                ) {
                    continue;
                }
                if !close(sampled_exact[i][j], sampled_fl6[i][j]) {
                    skipped += 1;
                    continue;
                }
                let range = out.var.hi - out.var.lo;
                assert!(
                    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-6 * range,
                    "case {k} row {i} output {}: exact {a}, fuzzylite at 10^6 {b}",
                    out.var.name
                );
                compared += 1;
            }
        }
    }
    assert!(
        compared >= 500 && skipped * 5 < compared,
        "compared {compared} values, skipped {skipped}"
    );
}

/// `.fz` text with a `profile` line after its header.
fn with_profile(fz: &str, profile: &str) -> String {
    let mut out = String::new();
    let mut done = false;
    for l in fz.lines() {
        out.push_str(l);
        out.push('\n');
        if !done && !l.starts_with("//") && !l.trim().is_empty() {
            out.push_str(&format!("profile {profile}\n"));
            done = true;
        }
    }
    out
}

/// `.fz` text with every exact centroid and bisector sampled at `resolution`.
fn sampled_variant(fz: &str, resolution: u32) -> String {
    fz.lines()
        .map(|l| {
            let t = l.trim();
            if t == "defuzzify centroid" || t == "defuzzify bisector" {
                format!("    {t}({resolution})\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

/// A large block's rule index changes no number: with and without it, every output is
/// the same, bit for bit, on complete tables and on random rule sets over them.
#[test]
fn the_rule_index_changes_nothing() {
    for (k, n) in [(2usize, 6usize), (3, 5), (4, 5), (3, 4)] {
        let text = crate::synth::table_engine(k, n);
        for profile in ["exact", "fuzzylite6"] {
            let text = text.replacen('\n', &format!("\nprofile {profile}\n"), 1);
            let c = fzc::check::check_text("t.fz", &text, &mut MemoryLoader::new());
            let indexed = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
            assert!(
                indexed.blocks()[0].is_indexed(),
                "a {k}x{n} table is indexed"
            );
            assert_eq!(indexed.validate(), Ok(()));
            let plain = indexed.without(fzc::plan::Shortcut::RuleIndex);
            assert!(plain.blocks().iter().all(|b| !b.is_indexed()));
            assert_eq!(plain.validate(), Ok(()));
            let mut rows = grid_rows(&indexed, 300, k as u64);
            // NaN and infinities, which the trie's pruning and the folded t-norm must
            // treat as the rule's own ops do.
            for (i, special) in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY]
                .into_iter()
                .enumerate()
            {
                for j in 0..k {
                    let mut r = rows[i * k + j].clone();
                    r[j] = special;
                    rows.push(r);
                }
            }
            let (mut a, mut b) = (Evaluator::new(&indexed), Evaluator::new(&plain));
            for r in &rows {
                let (x, y) = (a.eval(r).to_vec(), b.eval(r).to_vec());
                for (p, q) in x.iter().zip(&y) {
                    assert!(
                        p.to_bits() == q.to_bits() || (p.is_nan() && q.is_nan()),
                        "{k}x{n} {profile} at {r:?}: {p} vs {q}"
                    );
                }
                assert_eq!(a.degrees(), b.degrees());
            }
        }
    }
}

/// The generated complete tables (up to 625 rules) against fuzzylite.
#[test]
#[ignore = "needs fuzzylite"]
fn live_large_tables() {
    for k in 2..=4usize {
        let text = crate::synth::table_engine(k, 5);
        let c = fzc::check::check_text("t.fz", &text, &mut MemoryLoader::new());
        let (fll, _) = fzc::back::to_fll(c.model.as_ref().unwrap(), Some(100)).unwrap();
        let fll_path = scratch(&format!("table{k}.fll"));
        std::fs::write(&fll_path, &fll).unwrap();
        let plan = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
        let rows = grid_rows(&plan, 300, k as u64);
        let data = scratch(&format!("table{k}.fld"));
        write_rows(&data, &rows);
        let theirs = fuzzylite(&fll_path, &data, rows.len());
        compare(
            &format!("table {k}x5"),
            &rows,
            &ours("t.fll", &fll, &rows),
            &theirs,
        );
    }
}

/// Random engine `seed` with one or two of its numbers (a bound, a parameter or an
/// input value) replaced by an extreme magnitude: 1e20, 1e150, 1e300 or a subnormal.
fn extreme_variant(seed: u64) -> (String, String) {
    use rand::{Rng, SeedableRng};
    let (fll, data) = crate::synth::random_fll(seed);
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x5eed);
    const EXTREMES: [f64; 10] = [
        1e20, -1e20, 1e150, -1e150, 1e300, 1e-320, -1e-320, 5e-324, 1e-310, 3e19,
    ];
    let mut lines: Vec<Vec<String>> = fll
        .lines()
        .map(|l| l.split(' ').map(str::to_string).collect())
        .collect();
    let mut spots = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let numeric = l.iter().any(|t| t == "range:" || t == "term:");
        if numeric && !l.iter().any(|t| t == "Function") {
            for (j, t) in l.iter().enumerate() {
                if t.parse::<f64>().is_ok() {
                    spots.push((i, j));
                }
            }
        }
    }
    for _ in 0..rng.random_range(1..=2) {
        let (i, j) = spots[rng.random_range(0..spots.len())];
        let x = EXTREMES[rng.random_range(0..EXTREMES.len())];
        lines[i][j] = format!("{x:e}");
    }
    let fll: String = lines.iter().map(|l| l.join(" ") + "\n").collect();
    let mut rows: Vec<Vec<String>> = data
        .lines()
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect();
    if rng.random_bool(0.3) && !rows.is_empty() {
        let r = rng.random_range(0..rows.len());
        let c = rng.random_range(0..rows[r].len());
        rows[r][c] = format!("{:e}", EXTREMES[rng.random_range(0..EXTREMES.len())]);
    }
    let data = rows.iter().map(|r| r.join(" ") + "\n").collect();
    (fll, data)
}

/// Engines with bounds, parameters and inputs of extreme magnitudes (universes of 1e20,
/// subnormal bounds, points at 1e150) evaluate as fuzzylite evaluates them. Engines
/// fuzzylite refuses, or that do not check, are left out; most are compared.
#[test]
#[ignore = "needs fuzzylite"]
fn live_extreme_magnitudes() {
    let first = first_seed("FZC_EXTREME_SEED");
    let (mut compared, mut extreme_bounds) = (0, 0);
    for seed in first..first + 1500 {
        let (fll, data) = extreme_variant(seed);
        let c = fzc::check::check_text("x.fll", &fll, &mut MemoryLoader::new());
        if c.has_errors() {
            continue;
        }
        let rows = parse_rows(&data);
        let fll_path = scratch(&format!("extreme{seed}.fll"));
        let data_path = scratch(&format!("extreme{seed}.fld"));
        std::fs::write(&fll_path, &fll).unwrap();
        std::fs::write(&data_path, &data).unwrap();
        let out = Command::new("fuzzylite")
            .args(["-i"])
            .arg(&fll_path)
            .args(["-if", "fll", "-of", "fld", "-d"])
            .arg(&data_path)
            .args(["-decimals", "17", "-dheader", "false"])
            .output()
            .unwrap_or_else(|e| panic!("fuzzylite cannot run ({e}): apt-get install fuzzylite"));
        let stdout = String::from_utf8_lossy(&out.stdout);
        if stdout.contains("error") {
            continue;
        }
        let what = format!("extreme engine {seed}:\n{fll}");
        compare(
            &what,
            &rows,
            &ours("x.fll", &fll, &rows),
            &parse_rows(&stdout),
        );
        compared += 1;
        extreme_bounds += fll
            .lines()
            .filter_map(|l| l.trim_start().strip_prefix("range:"))
            .any(|r| r.contains('e')) as u32;
    }
    assert!(compared >= 1000, "{compared} engines compared");
    assert!(
        extreme_bounds >= 100,
        "{extreme_bounds} with extreme bounds"
    );
    eprintln!("{compared} engines compared, {extreme_bounds} with extreme bounds");
}

#[test]
fn generated_tables_are_complete_and_clean() {
    for (k, n) in [(1, 2), (2, 5), (3, 5), (4, 3)] {
        let text = crate::synth::table_engine(k, n);
        let c = fzc::check::check_text("t.fz", &text, &mut MemoryLoader::new());
        assert!(c.diagnostics.is_empty(), "{k}x{n}: {:?}", c.diagnostics);
        assert_eq!(c.model.unwrap().rule_count(), n.pow(k as u32));
    }
}
