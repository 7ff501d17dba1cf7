//! `fzc emit`: the emitted C and Rust against the evaluator, |a − b| ≤ 1e-12 · max(1, |b|)
//! and NaN with NaN, on every shipped behaviour, every engine the conformance suites
//! read, complete tables, a few hundred random engines and about a hundred under
//! `profile matlab` (random MATLAB engines, Octave's examples), over rows that include
//! inputs out of range, NaN and ±∞.
//!
//! The suites need a C compiler (`cc`) and `rustc`: they are ignored tests (`needs cc`),
//! which `.ci/run` runs; without the compiler they fail, not skip.
//!
//! The shipped behaviours and the tables compile optimised (`-O2`, `rustc -C
//! opt-level=3`), as a user builds them, where the compilers' warnings see most; the
//! conformance engines, fuzzylite's examples and the random engines compile unoptimised, with the same warnings, which saves
//! most of the compile time and loses nothing of parity: neither language contracts or
//! reorders floating-point operations at any level (C99 under `-std=c99` on x86-64
//! without FMA; Rust never), and unoptimised Rust checks integer overflow besides.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use fzc::check::MemoryLoader;
use fzc::emit::{self, Lang};
use fzc::eval::Evaluator;
use fzc::plan::Plan;

use crate::support::{root, scratch_dir, DiskLoader};

/// The strict flags every emitted C file compiles under, with an optimisation level.
pub const CFLAGS: &[&str] = &["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"];

/// How many seeds of random engines the suites try: each gives an FLL engine, most an
/// exact `.fz` twin besides, and every fourth a polyline engine (about 300 engines).
const RANDOM: u64 = 136;

/// How many seeds of random MATLAB engines (and of `.fz` twins under `profile matlab`,
/// every third seed) the suites try.
const MATLAB: u64 = 90;

/// How a harness is compiled.
#[derive(Clone, Copy)]
pub enum Opt {
    /// `-O2` and `rustc -C opt-level=3`.
    Optimised,
    /// `-O0` and `rustc -C opt-level=0`: quicker to build.
    Unoptimised,
}

/// An engine to compare: a name for messages, its plan and its rows (one value per
/// plan input, NaN for a disabled one).
pub struct Case {
    pub name: String,
    pub plan: Plan,
    pub rows: Vec<Vec<f64>>,
}

fn plan_of_text(path: &str, text: &str) -> Option<Plan> {
    let c = fzc::check::check_text(path, text, &mut MemoryLoader::new());
    let model = c.model.as_ref().filter(|_| !c.has_errors())?;
    Some(Plan::lower(model, &c.sources))
}

fn plan_of_file(rel: &str) -> Option<Plan> {
    fzc::compile(rel, &mut DiskLoader).ok().map(|c| c.plan)
}

/// Rows over the inputs' ranges, their ends, beyond them, NaN and ±∞, from a seed.
pub fn rows_for(plan: &Plan, n: usize, seed: u64) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n)
        .map(|k| {
            plan.inputs()
                .iter()
                .map(|v| {
                    if !v.enabled {
                        return f64::NAN;
                    }
                    let span = (v.hi - v.lo).abs().max(1e-9);
                    let (lo, hi) = if (v.lo + v.hi).is_finite() {
                        (v.lo, v.hi)
                    } else {
                        (-1e3, 1e3)
                    };
                    match (k + rng.random_range(0..3usize)) % 16 {
                        0 => lo,
                        1 => hi,
                        2 => 0.5 * (lo + hi),
                        3 => lo - rng.random_range(0.0..1.0) * span,
                        4 => hi + rng.random_range(0.0..1.0) * span,
                        5 if rng.random_bool(0.5) => f64::NAN,
                        6 if rng.random_bool(0.5) => f64::INFINITY,
                        7 if rng.random_bool(0.5) => f64::NEG_INFINITY,
                        _ => rng.random_range(lo..=hi),
                    }
                })
                .collect()
        })
        .collect()
}

/// Our evaluator's outputs for each row, in order on one state, then the behaviours'
/// strengths.
pub fn evaluated(plan: &Plan, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut e = Evaluator::new(plan);
    rows.iter()
        .map(|r| {
            let mut v = e.eval(r).to_vec();
            v.extend_from_slice(e.strengths());
            v
        })
        .collect()
}

/// The enabled inputs of a row, as the emitted code takes them.
fn enabled(plan: &Plan, row: &[f64]) -> Vec<f64> {
    plan.inputs()
        .iter()
        .zip(row)
        .filter(|(v, _)| v.enabled)
        .map(|(_, x)| *x)
        .collect()
}

fn token(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{v:?}")
    }
}

fn parse(t: &str) -> f64 {
    match t.trim_start_matches(['-', '+']) {
        "nan" | "NaN" => f64::NAN,
        _ => fzc::fld::parse_number(t).unwrap_or_else(|| panic!("not a number: `{t}`")),
    }
}

/// The relative difference the suites allow at most: |a − b| / max(1, |b|), 0 for NaN
/// with NaN or an infinity with itself, ∞ for any other mismatch of NaN or ∞.
pub fn difference(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        return if a.is_nan() && b.is_nan() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if a.is_infinite() || b.is_infinite() {
        return if a == b { 0.0 } else { f64::INFINITY };
    }
    (a - b).abs() / b.abs().max(1.0)
}

fn run(cmd: &mut Command, what: &str) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{what}: {cmd:?} failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The harness's stdin for a case: one line per row (a dummy token for no inputs).
fn stdin_of(case: &Case) -> String {
    let mut s = String::new();
    for r in &case.rows {
        let ins = enabled(&case.plan, r);
        if ins.is_empty() {
            s.push('x');
        }
        s.push_str(&ins.iter().map(|v| token(*v)).collect::<Vec<_>>().join(" "));
        s.push('\n');
    }
    s
}

/// Runs the harness for case `k` and parses its rows.
fn outputs(bin: &Path, k: usize, case: &Case) -> Vec<Vec<f64>> {
    let mut child = Command::new(bin)
        .arg(k.to_string())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let input = stdin_of(case);
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().unwrap();
    assert!(out.status.success(), "{}: harness failed", case.name);
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.split_whitespace().map(parse).collect())
        .collect()
}

/// Compares a batch's emitted outputs with the evaluator's; the largest difference.
fn compare(bin: &Path, cases: &[Case], lang: &str) -> f64 {
    let mut worst = 0.0f64;
    for (k, case) in cases.iter().enumerate() {
        let theirs = evaluated(&case.plan, &case.rows);
        let ours = outputs(bin, k, case);
        assert_eq!(ours.len(), theirs.len(), "{lang} {}: row count", case.name);
        for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            assert_eq!(a.len(), b.len(), "{lang} {}: row {i} width", case.name);
            for (j, (x, y)) in a.iter().zip(b).enumerate() {
                let d = difference(*x, *y);
                assert!(
                    d <= 1e-12,
                    "{lang} {}: row {i} (inputs {:?}) {}: emitted {x:?}, evaluator {y:?}",
                    case.name,
                    case.rows[i],
                    case.plan
                        .outputs()
                        .get(j)
                        .map_or_else(|| format!("strength {j}"), |o| o.var.name.clone())
                );
                worst = worst.max(d);
            }
        }
    }
    worst
}

/// Emits every case as C (prefix `e<k>`), builds one harness over all of them with the
/// strict flags, and compares. Returns the largest difference.
pub fn check_c(cases: &[Case], dir: &Path, opt: Opt) -> f64 {
    std::fs::create_dir_all(dir).unwrap();
    let mut main = String::from("#include <stdio.h>\n#include <stdlib.h>\n");
    let mut sources = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let p = format!("e{k}");
        let files =
            emit::emit(&case.plan, Lang::C, &p).unwrap_or_else(|e| panic!("{}: {e:?}", case.name));
        for (name, text) in files {
            std::fs::write(dir.join(&name), text).unwrap();
            if name.ends_with(".c") {
                sources.push(dir.join(name));
            }
        }
        main.push_str(&format!("#include \"{p}.h\"\n"));
    }
    main.push_str(
        "#define RUN(P, NI, NO, NB) static int run_##P(void) { \\
    P##_state s; double in[NI + 1], out[NO + 1]; char tok[64]; int i; \\
    P##_init(&s); \\
    for (;;) { \\
        for (i = 0; i < NI; i++) { if (scanf(\"%63s\", tok) != 1) return 0; in[i] = strtod(tok, 0); } \\
        if (NI == 0 && scanf(\"%63s\", tok) != 1) return 0; \\
        P##_eval(&s, in, out); \\
        for (i = 0; i < NO; i++) printf(i ? \" %.17g\" : \"%.17g\", out[i]); \\
        for (i = 0; i < NB; i++) printf(NO + i ? \" %.17g\" : \"%.17g\", s.strengths[i]); \\
        printf(\"\\n\"); \\
    } }\n",
    );
    for k in 0..cases.len() {
        main.push_str(&format!(
            "RUN(e{k}, E{k}_INPUTS, E{k}_OUTPUTS, E{k}_BEHAVIOURS)\n"
        ));
    }
    main.push_str("int main(int argc, char **argv) {\n    if (argc < 2) return 2;\n    switch (atoi(argv[1])) {\n");
    for k in 0..cases.len() {
        main.push_str(&format!("    case {k}: return run_e{k}();\n"));
    }
    main.push_str("    default: return 2;\n    }\n}\n");
    std::fs::write(dir.join("main.c"), main).unwrap();
    let bin = dir.join("harness");
    run(
        Command::new("cc")
            .args(CFLAGS)
            .arg(match opt {
                Opt::Optimised => "-O2",
                Opt::Unoptimised => "-O0",
            })
            .arg(dir.join("main.c"))
            .args(&sources)
            .arg("-o")
            .arg(&bin)
            .arg("-lm"),
        "cc",
    );
    compare(&bin, cases, "C")
}

/// Emits every case as a Rust module (prefix `e<k>`), builds one program over all of
/// them with `rustc -O`, and compares. Returns the largest difference.
pub fn check_rust(cases: &[Case], dir: &Path, opt: Opt) -> f64 {
    std::fs::create_dir_all(dir).unwrap();
    let mut main = String::from(
        "use std::io::{Read, Write};\n\
fn parse(t: &str) -> f64 {\n\
    match t { \"nan\" => f64::NAN, \"inf\" => f64::INFINITY, \"-inf\" => f64::NEG_INFINITY, _ => t.parse().unwrap() }\n\
}\n\
macro_rules! run { ($m:ident, $t:ident) => {{\n\
    let mut text = String::new();\n\
    std::io::stdin().read_to_string(&mut text).unwrap();\n\
    let mut e = $m::$t::new();\n\
    let mut input = [0.0f64; $m::INPUTS];\n\
    let mut output = [0.0f64; $m::OUTPUTS];\n\
    let mut out = String::new();\n\
    for line in text.lines() {\n\
        let toks: Vec<&str> = line.split_whitespace().collect();\n\
        for i in 0..$m::INPUTS { input[i] = parse(toks[i]); }\n\
        e.eval(&input, &mut output);\n\
        let cells: Vec<String> = output.iter().chain(e.strengths()).map(|v| format!(\"{v:?}\")).collect();\n\
        out.push_str(&cells.join(\" \"));\n\
        out.push('\\n');\n\
    }\n\
    std::io::stdout().write_all(out.as_bytes()).unwrap();\n\
}}}\n",
    );
    for (k, case) in cases.iter().enumerate() {
        let p = format!("e{k}");
        for (name, text) in emit::emit(&case.plan, Lang::Rust, &p)
            .unwrap_or_else(|e| panic!("{}: {e:?}", case.name))
        {
            std::fs::write(dir.join(name), text).unwrap();
        }
        main.push_str(&format!("mod {p};\n"));
    }
    main.push_str(
        "fn main() {\n    match std::env::args().nth(1).unwrap().parse::<usize>().unwrap() {\n",
    );
    for k in 0..cases.len() {
        main.push_str(&format!("        {k} => run!(e{k}, E{k}),\n"));
    }
    main.push_str("        _ => std::process::exit(2),\n    }\n}\n");
    std::fs::write(dir.join("main.rs"), main).unwrap();
    let bin = dir.join("harness");
    run(
        Command::new("rustc")
            .args(["--edition", "2021", "-D", "warnings", "-C"])
            .arg(match opt {
                Opt::Optimised => "opt-level=3",
                Opt::Unoptimised => "opt-level=0",
            })
            .arg(dir.join("main.rs"))
            .arg("-o")
            .arg(&bin),
        "rustc",
    );
    compare(&bin, cases, "Rust")
}

/// Every shipped behaviour (`rules/`, `rules/paper/`, `rules/goal.fll`).
pub fn shipped_cases() -> Vec<Case> {
    let mut files: Vec<String> = crate::support::fz_files("rules");
    files.extend(crate::support::fz_files("rules/paper"));
    files.push("rules/goal.fll".into());
    let (cases, refused) = cases_of(&files, 0);
    assert!(refused.is_empty(), "{refused:?}");
    cases
}

/// Every engine file the conformance suites read, and fuzzylite's examples where
/// installed (each in FLL, FIS and FCL: three readers' plans of one engine).
pub fn engine_file_cases() -> Vec<Case> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("tests/data/conformance"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fll" || x == "fz"))
        .collect();
    files.sort();
    let mut ex = Vec::new();
    walk(Path::new("/usr/share/doc/fuzzylite/examples"), &mut ex);
    ex.sort();
    files.extend(ex);
    let files: Vec<String> = files.iter().map(|p| crate::support::relative(p)).collect();
    let (cases, refused) = cases_of(&files, 1000);
    // Only the engine of `function` and `linear` terms under integral defuzzifiers.
    assert!(
        refused.len() == 1
            && refused[0].0.ends_with("conformance/formula_terms.fll")
            && refused[0].1.contains("integrates only parametric shapes"),
        "{refused:?}"
    );
    cases
}

/// The engines of `files` that have rules (modules have none: nothing to emit), with
/// rows seeded from `seed` on; and the files emission refuses, with its messages.
fn cases_of(files: &[String], seed: usize) -> (Vec<Case>, Vec<(String, String)>) {
    let mut cases = Vec::new();
    let mut refused = Vec::new();
    for (k, f) in files.iter().enumerate() {
        let Some(plan) = plan_of_file(f) else {
            continue;
        };
        if plan.rules().is_empty() {
            continue;
        }
        // Emission refuses what it does not cover (an `Unemitted` error).
        if let Err(e) = emit::emit(&plan, Lang::C, "p") {
            refused.push((f.clone(), e.message));
            continue;
        }
        let rows = rows_for(&plan, 120, (seed + k) as u64);
        cases.push(Case {
            name: f.clone(),
            plan,
            rows,
        });
    }
    (cases, refused)
}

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

/// Random engines of every feature (fuzzylite6, sampled), their exact-profile
/// variants, random piecewise-linear engines and complete tables.
pub fn random_cases(n: u64) -> Vec<Case> {
    let mut cases = Vec::new();
    for seed in 0..n {
        let (fll, data) = crate::synth::random_fll(seed);
        let Some(plan) = plan_of_text("random.fll", &fll) else {
            continue;
        };
        let mut rows: Vec<Vec<f64>> = data
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
            .filter_map(|l| l.split_whitespace().map(fzc::fld::parse_number).collect())
            .filter(|r: &Vec<f64>| r.len() == plan.inputs().len())
            .collect();
        rows.extend(rows_for(&plan, 40, seed));
        cases.push(Case {
            name: format!("random engine {seed}"),
            plan,
            rows,
        });
        if let Some(model) = exact_of(&fll) {
            let rows = rows_for(&model, 40, seed + 1);
            cases.push(Case {
                name: format!("random engine {seed}, exact"),
                plan: model,
                rows,
            });
        }
    }
    for seed in 0..n / 4 {
        let text = crate::closed::polyline_engine(seed);
        if let Some(plan) = plan_of_text("p.fz", &text) {
            let rows = rows_for(&plan, 40, seed);
            cases.push(Case {
                name: format!("polyline engine {seed}"),
                plan,
                rows,
            });
        }
    }
    cases
}

/// Engines under `profile matlab`: the MATLAB files of the tests, Octave's toolkit's
/// examples where installed, `n` random MATLAB engines (the Octave suite's), and every
/// third random FLL engine's `.fz` twin under the profile (hedges, activation methods,
/// supervisors: what `.fz` can say beyond a `.fis` file).
pub fn matlab_cases(n: u64) -> Vec<Case> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("tests/data/matlab"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files.extend(crate::octave::example_files());
    let files: Vec<String> = files.iter().map(|p| crate::support::relative(p)).collect();
    let (mut cases, refused) = cases_of(&files, 2000);
    assert!(refused.is_empty(), "{refused:?}");
    for seed in 0..n {
        let (fis, mut rows) = crate::matlab_engines::random_fis(seed);
        let Some(plan) = plan_of_text("random.fis", &fis) else {
            continue;
        };
        rows.extend(rows_for(&plan, 20, seed));
        cases.push(Case {
            name: format!("random MATLAB engine {seed}"),
            plan,
            rows,
        });
    }
    for seed in (0..n).step_by(3) {
        let (fll, _) = crate::synth::random_fll(seed);
        if let Some(plan) = fz_of(&fll, "matlab") {
            let rows = rows_for(&plan, 30, seed + 2);
            cases.push(Case {
                name: format!("random engine {seed}, matlab"),
                plan,
                rows,
            });
        }
    }
    cases
}

/// An FLL engine as `.fz` under the exact profile (exact centroids and bisectors).
fn exact_of(fll: &str) -> Option<Plan> {
    fz_of(fll, "exact")
}

/// An FLL engine as `.fz` under `profile` (exact centroids and bisectors: MATLAB's
/// points under `matlab`).
fn fz_of(fll: &str, profile: &str) -> Option<Plan> {
    let c = fzc::check::check_text("r.fll", fll, &mut MemoryLoader::new());
    let fz = fzc::back::to_fz(c.model.as_ref()?).ok()?;
    let mut out = String::new();
    for line in fz.lines() {
        if line.starts_with("profile ") {
            out.push_str(&format!("profile {profile}\n"));
            continue;
        }
        let t = line.trim_start();
        let d = ["centroid", "bisector"]
            .iter()
            .find(|d| t.starts_with(&format!("defuzzify {d}(")));
        match d {
            Some(d) => out.push_str(&format!("    defuzzify {d}\n")),
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    plan_of_text("e.fz", &out)
}

/// Complete tables (625 rules among them), both profiles.
pub fn table_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for (k, n) in [(2usize, 5usize), (4, 5), (3, 7)] {
        let text = crate::synth::table_engine(k, n);
        for profile in ["exact", "fuzzylite6"] {
            let text = text.replacen('\n', &format!("\nprofile {profile}\n"), 1);
            let plan = plan_of_text("t.fz", &text).expect("a table engine checks");
            let rows = rows_for(&plan, 200, (k * 10 + n) as u64);
            cases.push(Case {
                name: format!("table {k}x{n} {profile}"),
                plan,
                rows,
            });
        }
    }
    cases
}

/// The shipped behaviours and the tables, optimised; the conformance engines and
/// fuzzylite's examples, random engines from `random` seeds and the engines under
/// `profile matlab`, unoptimised, in
/// batches of 60 (a harness each). Returns the number of engines and the largest
/// difference.
fn check_all(check: fn(&[Case], &Path, Opt) -> f64, dir: &Path, random: u64) -> (usize, f64) {
    let mut shipped = shipped_cases();
    shipped.extend(table_cases());
    let mut worst = check(&shipped, &dir.join("shipped"), Opt::Optimised);
    let mut rest = engine_file_cases();
    rest.extend(random_cases(random));
    rest.extend(matlab_cases(MATLAB));
    for (b, batch) in rest.chunks(60).enumerate() {
        let at = dir.join(format!("batch{b}"));
        worst = worst.max(check(batch, &at, Opt::Unoptimised));
    }
    (shipped.len() + rest.len(), worst)
}

#[test]
#[ignore = "needs cc"]
fn emitted_c_matches_the_evaluator() {
    let (n, worst) = check_all(check_c, &scratch_dir("emit-c"), RANDOM);
    eprintln!("emitted C: {n} engines, largest relative difference {worst:e}");
    assert!(n >= 300);
}

#[test]
#[ignore = "needs rustc"]
fn emitted_rust_matches_the_evaluator() {
    let (n, worst) = check_all(check_rust, &scratch_dir("emit-rust"), RANDOM);
    eprintln!("emitted Rust: {n} engines, largest relative difference {worst:e}");
    assert!(n >= 300);
}

/// Runs a document's example: its program (the block of `lang`, as `file`) and its shell
/// commands in a scratch folder beside the shipped rules, with `fzc` on the path; what it
/// prints is the document's last `text` block, and `fzc eval`'s numbers.
fn run_doc_example(doc: &str, lang: &str, file: &str) {
    let dir = scratch_dir(&format!("emit-doc-{lang}"));
    let rules = dir.join("rules");
    if !rules.exists() {
        std::os::unix::fs::symlink(root().join("rules"), &rules).unwrap();
    }
    let program = crate::docs::blocks(doc, lang)
        .into_iter()
        .next()
        .expect("a program");
    std::fs::write(dir.join(file), program).unwrap();
    let script = crate::docs::blocks(doc, "sh")
        .into_iter()
        .next()
        .expect("the commands");
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_fzc")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("bash")
        .args(["-ec", &script])
        .current_dir(&dir)
        .env("PATH", path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{doc}: the example failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8(out.stdout).unwrap();
    let expected = crate::docs::blocks(doc, "text")
        .pop()
        .expect("the expected output");
    assert_eq!(printed, expected, "{doc}: what the example prints");
    let eval = crate::support::fzc(&[
        "eval",
        "rules/goal.fz",
        "--input",
        "distance=1",
        "--input",
        "path_error=30",
        "--decimals",
        "6",
    ]);
    let rows = String::from_utf8(eval.stdout).unwrap();
    let values: Vec<&str> = rows.lines().nth(1).unwrap().split_whitespace().collect();
    let shown: Vec<&str> = printed
        .lines()
        .map(|l| l.rsplit(' ').next().unwrap())
        .collect();
    assert_eq!(shown, values[2..], "{doc}: the example against fzc eval");
}

#[test]
#[ignore = "needs cc"]
fn the_c_example_of_the_docs_runs() {
    run_doc_example("docs/emit-c.md", "c", "main.c");
}

#[test]
#[ignore = "needs rustc"]
fn the_rust_example_of_the_docs_runs() {
    run_doc_example("docs/emit-rust.md", "rust", "main.rs");
}
