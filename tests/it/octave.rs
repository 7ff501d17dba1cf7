//! Numbers against Octave's fuzzy-logic-toolkit (`readfis` + `evalfis`), under
//! `profile matlab`: |ours − theirs| ≤ 1e-9 · max(1, |theirs|).
//!
//! One `octave-cli` process evaluates every engine of a suite (Octave starts slowly).
//! Where Octave and MATLAB differ (docs/matlab-semantics.md), the script computes
//! MATLAB's number from Octave's own intermediate results (the aggregated fuzzy set of a
//! Mamdani output, the location and firing strength of each Sugeno rule) and we compare
//! with that; the raw `evalfis` numbers are printed beside it, and counted.
//!
//! The suites are ignored tests (`needs octave`): `cargo test -- --ignored` runs them and
//! they fail, not skip, when `octave-cli` or the toolkit is missing. `.ci/run` installs
//! Debian's `octave-fuzzy-logic-toolkit` and runs them. `FZC_OCTAVE_SEED` (default 0)
//! and `FZC_OCTAVE_ENGINES` (default 120) choose the random engines.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;
use rand::{Rng, SeedableRng};

use crate::matlab_engines::random_fis;
use crate::support::scratch_dir;

const TOOLKIT: &str = "/usr/share/octave/packages";

fn close(a: f64, b: f64) -> bool {
    if b.is_nan() {
        return a.is_nan();
    }
    if b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

/// One engine for Octave: its file, its rows of inputs, its outputs' ranges.
struct Case {
    path: PathBuf,
    rows: Vec<Vec<f64>>,
}

/// What Octave gave for one row of a case: per output, `evalfis`'s number and MATLAB's.
#[derive(Debug, Clone)]
struct Row {
    raw: Vec<f64>,
    matlab: Vec<f64>,
}

/// The script's functions: MATLAB's defuzzification of an aggregated set, and its
/// weighted average and sum of Sugeno rules (fis.c's `defuzzCentroid`, …, `fisEvaluate`).
const PRELUDE: &str = r#"1;
pkg load fuzzy-logic-toolkit;
## MATLAB's evalfis samples an output at lo + i*step, step = (hi - lo)/(n - 1) (fis.c);
## Octave 7's linspace computes the upper half of its points down from hi, which moves
## them by an ulp and can break a tie of maxima. The toolkit samples with this one.
function r = linspace (a, b, n)
  r = a + ((b - a) / (n - 1)) * (0 : n - 1);
endfunction
function r = matlab_defuzz (x, y, method)
  t = sum (y);
  if (t == 0)
    r = (x(1) + x(end)) / 2;
    return;
  endif
  switch (method)
    case 'centroid'
      r = sum (x .* y) / t;
    case 'bisector'
      r = x(find (cumsum (y) >= t / 2, 1));
    case 'mom'
      r = mean (x(y == max (y)));
    case 'som'
      c = x(y == max (y));
      [~, k] = min (abs (c));
      r = c(k);
    case 'lom'
      c = x(y == max (y));
      [~, k] = max (abs (c));
      r = c(k);
    otherwise
      r = NaN;
  endswitch
endfunction
function fis = octave_names (fis)
  if (strcmp (fis.orMethod, 'probor')) fis.orMethod = 'algebraic_sum'; endif
  if (strcmp (fis.aggMethod, 'probor')) fis.aggMethod = 'algebraic_sum'; endif
endfunction
function m = sugeno_defuzz (fis, ro, j)
  ## MATLAB's weighted average or sum of the rules of output j, from their locations
  ## and strengths (`evalfis`'s third result); the range's midpoint when none fires.
  nr = columns (fis.rule);
  z = ro(1, (j - 1) * nr + 1 : j * nr);
  h = ro(2, (j - 1) * nr + 1 : j * nr);
  range = fis.output(j).range;
  if (sum (h) == 0)
    m = (range(1) + range(2)) / 2;
  elseif (strcmp (fis.defuzzMethod, 'wtsum'))
    m = sum (h .* z);
  else
    m = sum (h .* z) / sum (h);
  endif
endfunction
function m = sugeno_alone (fis, j, input)
  ## Output j of a Sugeno system as a system of its own. Octave fails on the whole
  ## system when no rule fires for one of its outputs (its aggregate is empty and
  ## indexing it fails); MATLAB gives that output the midpoint of its range.
  f = fis;
  f.output = fis.output(j);
  for r = 1 : columns (f.rule)
    f.rule(r).consequent = fis.rule(r).consequent(j);
  endfor
  try
    [~, ~, ro] = evalfis (input, f, 101);
    m = sugeno_defuzz (f, ro, 1);
  catch e
    if (isempty (strfind (e.message, 'next_agg_output')))
      rethrow (e);
    endif
    m = sum (f.output(1).range) / 2;
  end_try_catch
endfunction
function evaluate (k, fis, inputs)
  fis = octave_names (fis);
  no = columns (fis.output);
  for i = 1 : rows (inputs)
    try
      [raw, ~, ro, fo] = evalfis (inputs(i, :), fis, 101);
    catch e
      if (strcmp (fis.type, 'mamdani') || isempty (strfind (e.message, 'next_agg_output')))
        rethrow (e);
      endif
      printf ("R %d %d", k, i);
      for j = 1 : no
        printf (" NaN %.17g", sugeno_alone (fis, j, inputs(i, :)));
      endfor
      printf ("\n");
      continue;
    end_try_catch
    printf ("R %d %d", k, i);
    for j = 1 : no
      if (strcmp (fis.type, 'mamdani'))
        range = fis.output(j).range;
        x = linspace (range(1), range(2), 101);
        m = matlab_defuzz (x, fo(:, j)', fis.defuzzMethod);
      else
        m = sugeno_defuzz (fis, ro, j);
      endif
      printf (" %.17g %.17g", raw(j), m);
    endfor
    printf ("\n");
  endfor
endfunction
"#;

/// The toolkit squares with `^2`, that is `pow`, which can be an ulp from `t * t`;
/// MATLAB's membership functions multiply. Its `psigmf` divides the first sigmoid by the
/// second's denominator; MATLAB's multiplies the two sigmoids. Its `trimf` and `trapmf`
/// refuse equal breakpoints (a shoulder, `trapmf [0 0 2 5]`, in most real files);
/// MATLAB's take them (fis.c's formulas). These are the toolkit's
/// own functions, computed as MATLAB does: files in a folder put first on Octave's path
/// (a function the script defines does not shadow a package's).
const MATLAB_MFS: &[(&str, &str)] = &[
    (
        "matlab_rise",
        "function y = matlab_rise (v, a, b)
  ## From 0 at a to 1 at b, for v in (a, b).
  if (v <= (a + b) / 2)
    t = (v - a) / (b - a); y = 2 * (t * t);
  else
    t = (v - b) / (b - a); y = 1 - 2 * (t * t);
  endif
endfunction
",
    ),
    (
        "matlab_fall",
        "function y = matlab_fall (v, a, b)
  ## From 1 at a to 0 at b, for v in (a, b).
  if (v <= (a + b) / 2)
    t = (v - a) / (b - a); y = 1 - 2 * (t * t);
  else
    t = (v - b) / (b - a); y = 2 * (t * t);
  endif
endfunction
",
    ),
    (
        "smf",
        "function y = smf (x, p)
  y = arrayfun (@(v) smf_at (v, p), x);
endfunction
function y = smf_at (v, p)
  if (v <= p(1))
    y = 0;
  elseif (v < p(2))
    y = matlab_rise (v, p(1), p(2));
  else
    y = 1;
  endif
endfunction
",
    ),
    (
        "zmf",
        "function y = zmf (x, p)
  y = arrayfun (@(v) zmf_at (v, p), x);
endfunction
function y = zmf_at (v, p)
  if (v <= p(1))
    y = 1;
  elseif (v < p(2))
    y = matlab_fall (v, p(1), p(2));
  else
    y = 0;
  endif
endfunction
",
    ),
    (
        "pimf",
        "function y = pimf (x, p)
  y = arrayfun (@(v) pimf_at (v, p), x);
endfunction
function y = pimf_at (v, p)
  if (v <= p(1) || v >= p(4))
    y = 0;
  elseif (v < p(2))
    y = matlab_rise (v, p(1), p(2));
  elseif (v <= p(3))
    y = 1;
  else
    y = matlab_fall (v, p(3), p(4));
  endif
endfunction
",
    ),
    (
        "trimf",
        "function y = trimf (x, p)
  y = arrayfun (@(v) trimf_at (v, p(1), p(2), p(3)), x);
endfunction
function y = trimf_at (x, a, b, c)
  if (a == b && b == c)
    y = (x == a);
  elseif (a == b)
    y = (c - x) / (c - b) * (b <= x) * (x <= c);
  elseif (b == c)
    y = (x - a) / (b - a) * (a <= x) * (x <= b);
  else
    y = max (min ((x - a) / (b - a), (c - x) / (c - b)), 0);
  endif
endfunction
",
    ),
    (
        "trapmf",
        "function y = trapmf (x, p)
  y = arrayfun (@(v) trapmf_at (v, p(1), p(2), p(3), p(4)), x);
endfunction
function y = trapmf_at (x, a, b, c, d)
  y1 = 0;
  y2 = 0;
  if (b <= x)
    y1 = 1;
  elseif (x < a)
    y1 = 0;
  elseif (a != b)
    y1 = (x - a) / (b - a);
  endif
  if (x <= c)
    y2 = 1;
  elseif (d < x)
    y2 = 0;
  elseif (c != d)
    y2 = (d - x) / (d - c);
  endif
  y = min (y1, y2);
endfunction
",
    ),
    (
        "psigmf",
        "function y = psigmf (x, p)
  y = (1 ./ (1 + exp (-p(1) * (x - p(2))))) .* (1 ./ (1 + exp (-p(3) * (x - p(4)))));
endfunction
",
    ),
    (
        "gaussmf",
        "function y = gaussmf (x, p)
  t = x - p(2);
  y = exp ((-(t .* t)) ./ (2 * (p(1) * p(1))));
endfunction
",
    ),
    (
        "gauss2mf",
        "function y = gauss2mf (x, p)
  t1 = x - p(2);
  t2 = x - p(4);
  f1 = (x <= p(2)) .* exp ((-(t1 .* t1)) ./ (2 * (p(1) * p(1)))) + (x > p(2));
  f2 = (x <= p(4)) + (x > p(4)) .* exp ((-(t2 .* t2)) ./ (2 * (p(3) * p(3))));
  y = f1 .* f2;
endfunction
",
    ),
];

/// Runs one Octave process over every case; the rows it gave, per case.
fn octave(cases: &[Case], name: &str) -> Vec<Result<Vec<Row>, String>> {
    let mfs = scratch_dir("octave-mf");
    for (name, text) in MATLAB_MFS {
        std::fs::write(mfs.join(format!("{name}.m")), text).unwrap();
    }
    let mut script = String::from(PRELUDE);
    let _ = writeln!(script, "addpath ('{}');", mfs.display());
    for (k, c) in cases.iter().enumerate() {
        let rows: Vec<String> = c
            .rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|v| format!("{v:?}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect();
        let _ = writeln!(
            script,
            "try\n  evaluate ({k}, readfis ('{}'), [{}]);\ncatch e\n  printf (\"X {k} %s\\n\", strrep (e.message, \"\\n\", \" \"));\nend_try_catch",
            c.path.display(),
            rows.join("; ")
        );
    }
    let path = scratch_dir("octave").join(format!("{name}.m"));
    std::fs::write(&path, &script).unwrap();
    let out = Command::new("octave-cli")
        .args(["--no-gui", "--quiet", "--no-window-system"])
        .arg(&path)
        .output()
        .unwrap_or_else(|e| {
            panic!("octave-cli cannot run ({e}): apt-get install octave-fuzzy-logic-toolkit")
        });
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && !stdout.is_empty(),
        "octave-cli failed on {}:\n{}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut results: Vec<Result<Vec<Row>, String>> = cases.iter().map(|_| Ok(vec![])).collect();
    for line in stdout.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.first() {
            Some(&"R") => {
                let k: usize = w[1].parse().unwrap();
                let nums: Vec<f64> = w[3..]
                    .iter()
                    .map(|t| t.parse().unwrap_or_else(|_| panic!("`{t}` in `{line}`")))
                    .collect();
                if let Ok(rows) = &mut results[k] {
                    rows.push(Row {
                        raw: nums.iter().step_by(2).copied().collect(),
                        matlab: nums.iter().skip(1).step_by(2).copied().collect(),
                    });
                }
            }
            Some(&"X") => {
                let k: usize = w[1].parse().unwrap();
                results[k] = Err(w[2..].join(" "));
            }
            _ => {}
        }
    }
    results
}

/// Our outputs for each row of a `.fis` file, read as fzc reads it (`profile matlab`).
fn ours(path: &Path, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let name = path.display().to_string();
    let c = fzc::check::check_text(&name, &text, &mut MemoryLoader::new());
    assert!(
        !c.has_errors(),
        "{name} does not check:\n{}",
        crate::support::rendered(&c)
    );
    let model = c.model.as_ref().unwrap();
    assert_eq!(model.profile, fzc::model::Profile::Matlab, "{name}");
    let plan = fzc::plan::Plan::lower(model, &c.sources);
    assert_eq!(plan.validate(), Ok(()));
    let mut e = Evaluator::new(&plan);
    rows.iter().map(|r| e.eval(r).to_vec()).collect()
}

/// What a suite measured: rows compared, raw `evalfis` numbers equal to MATLAB's, the
/// worst relative difference.
#[derive(Default, Debug)]
struct Tally {
    engines: usize,
    rows: usize,
    values: usize,
    raw_equal: usize,
    worst: f64,
}

/// Compares every case with Octave; panics naming each disagreement.
fn compare(cases: &[Case], results: &[Result<Vec<Row>, String>]) -> Tally {
    let mut t = Tally::default();
    let mut failures = Vec::new();
    for (c, r) in cases.iter().zip(results) {
        let theirs = match r {
            Ok(rows) => rows,
            Err(e) => {
                failures.push(format!("{}: Octave: {e}", c.path.display()));
                continue;
            }
        };
        if theirs.len() != c.rows.len() {
            failures.push(format!(
                "{}: Octave gave {} rows of {}",
                c.path.display(),
                theirs.len(),
                c.rows.len()
            ));
            continue;
        }
        let got = ours(&c.path, &c.rows);
        t.engines += 1;
        for (i, (o, th)) in got.iter().zip(theirs).enumerate() {
            t.rows += 1;
            for (j, (a, b)) in o.iter().zip(&th.matlab).enumerate() {
                t.values += 1;
                if close(th.raw[j], *b) {
                    t.raw_equal += 1;
                }
                let d = (a - b).abs() / b.abs().max(1.0);
                if d.is_finite() {
                    t.worst = t.worst.max(d);
                }
                if !close(*a, *b) {
                    failures.push(format!(
                        "{}: row {} {:?} output {j}: ours {a:?}, MATLAB's {b:?} (evalfis {:?})",
                        c.path.display(),
                        i + 1,
                        c.rows[i],
                        th.raw[j]
                    ));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} disagreements:\n{}",
        failures.len(),
        failures.join("\n")
    );
    t
}

/// The toolkit's own example files.
pub fn example_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for dir in std::fs::read_dir(TOOLKIT).into_iter().flatten().flatten() {
        if !dir
            .file_name()
            .to_string_lossy()
            .starts_with("fuzzy-logic-toolkit")
        {
            continue;
        }
        for f in std::fs::read_dir(dir.path())
            .into_iter()
            .flatten()
            .flatten()
        {
            if f.path().extension().is_some_and(|e| e == "fis") {
                files.push(f.path());
            }
        }
    }
    files.sort();
    files
}

/// `n` rows of inputs within each input's range (Octave refuses others), the ends of
/// the ranges first.
pub(crate) fn rows_within(ranges: &[(f64, f64)], n: usize, rng: &mut impl Rng) -> Vec<Vec<f64>> {
    let mut rows = vec![
        ranges.iter().map(|r| r.0).collect::<Vec<_>>(),
        ranges.iter().map(|r| r.1).collect(),
    ];
    while rows.len() < n {
        rows.push(
            ranges
                .iter()
                .map(|&(lo, hi)| lo + (hi - lo) * rng.random_range(0.0..1.0))
                .collect(),
        );
    }
    rows
}

/// The examples that use Octave's own hedges (index fractions as powers:
/// docs/matlab-semantics.md, section 7), which MATLAB does not have and fzc reads as
/// fuzzylite's.
const OCTAVE_HEDGES: &[&str] = &["investment_portfolio.fis", "sugeno_tip_calculator.fis"];

#[test]
#[ignore = "needs octave"]
fn live_every_toolkit_example() {
    let all = example_files();
    assert!(
        all.len() >= 6,
        "{TOOLKIT} has {} example engines: apt-get install octave-fuzzy-logic-toolkit",
        all.len()
    );
    let files: Vec<PathBuf> = all
        .into_iter()
        .filter(|f| !OCTAVE_HEDGES.iter().any(|h| f.ends_with(h)))
        .collect();
    assert!(files.len() >= 4, "{files:?}");
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(14);
    let cases: Vec<Case> = files
        .iter()
        .map(|f| {
            let text = std::fs::read_to_string(f).unwrap();
            let c = fzc::check::check_text("x.fis", &text, &mut MemoryLoader::new());
            let model = c
                .model
                .unwrap_or_else(|| panic!("{} does not check", f.display()));
            let ranges: Vec<(f64, f64)> = model.inputs.iter().map(|v| (v.lo, v.hi)).collect();
            Case {
                path: f.clone(),
                rows: rows_within(&ranges, 12, &mut rng),
            }
        })
        .collect();
    let results = octave(&cases, "examples");
    let t = compare(&cases, &results);
    eprintln!("toolkit examples: {t:?}");
}

#[test]
#[ignore = "needs octave"]
fn live_random_engines() {
    let seed: u64 = std::env::var("FZC_OCTAVE_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let n: u64 = std::env::var("FZC_OCTAVE_ENGINES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(120);
    let dir = scratch_dir("octave");
    let cases: Vec<Case> = (seed..seed + n)
        .map(|s| {
            let (text, rows) = random_fis(s);
            let path = dir.join(format!("random{s}.fis"));
            std::fs::write(&path, text).unwrap();
            Case { path, rows }
        })
        .collect();
    let results = octave(&cases, "random");
    let t = compare(&cases, &results);
    eprintln!("random engines {seed}..{}: {t:?}", seed + n);
    assert_eq!(t.engines, n as usize);
}

/// The shipped behaviours that FIS expresses (goal reaching and obstacle avoidance),
/// written by `fzc export --to fis`: Octave's toolkit reads each (its shoulders and
/// ramps written with strictly ordered breakpoints) and gives MATLAB's numbers, which
/// fzc gives reading the same file.
#[test]
#[ignore = "needs octave"]
fn live_the_shipped_behaviours_exported_to_fis() {
    let dir = scratch_dir("octave-shipped");
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(61);
    let cases: Vec<Case> = ["rules/goal.fz", "rules/avoid.fz"]
        .iter()
        .map(|f| {
            let c = crate::support::check(f);
            let model = c
                .model
                .as_ref()
                .unwrap_or_else(|| panic!("{f} does not check"));
            let (fis, _) = fzc::back::to_fis(model, &c.sources).expect("FIS expresses it");
            let path = dir.join(format!("{}.fis", model.name));
            std::fs::write(&path, fis).unwrap();
            let ranges: Vec<(f64, f64)> = model.inputs.iter().map(|v| (v.lo, v.hi)).collect();
            Case {
                path,
                rows: rows_within(&ranges, 40, &mut rng),
            }
        })
        .collect();
    let results = octave(&cases, "shipped");
    let t = compare(&cases, &results);
    eprintln!("shipped behaviours as FIS: {t:?}");
    assert_eq!(t.engines, 2);
}

/// MATLAB's `psigmf` multiplies its two sigmoids, where fuzzylite divides 1 by the
/// product of their denominators (and Octave the first sigmoid by the second's): an ulp
/// apart, which under `mom` decides which points tie at the maximum. The numbers are
/// Octave's aggregated sets with MATLAB's `psigmf` on its path, defuzzified as MATLAB
/// does; with Octave's own, rows 3 and 5 give -0.553525 for `v4`. Runs in every
/// `cargo test`.
#[test]
fn a_product_of_sigmoids_is_matlabs() {
    let path = crate::support::root().join("tests/data/matlab/product_of_sigmoids.fis");
    let rows: [([f64; 3], [f64; 2]); 5] = [
        ([-7.79, -0.91, 0.11], [-2.8629999999999995, -1.1371]),
        (
            [6.39, 8.67, 11.67],
            [-2.6451999999999996, -0.5588090909090909],
        ),
        (
            [-6.38256277908942, 7.775445158672731, 5.890210509798743],
            [-2.7540999999999998, -0.5588090909090909],
        ),
        (
            [-0.3626446616942163, 3.5744232971918493, 8.641773055339977],
            [3.235_400_000_000_001, -0.5588090909090909],
        ),
        (
            [-5.249692341442101, 1.1330145098661402, 6.400706374494385],
            [-2.7540999999999998, -0.5588090909090909],
        ),
    ];
    let inputs: Vec<Vec<f64>> = rows.iter().map(|r| r.0.to_vec()).collect();
    for ((_, want), got) in rows.iter().zip(ours(&path, &inputs)) {
        for (g, w) in got.iter().zip(want) {
            assert!(close(*g, *w), "ours {got:?}, MATLAB's {want:?}");
        }
    }
}

/// MATLAB's numbers on a small engine, worked out by hand (and by Octave's aggregated
/// sets): plateaus on either side of 0 sampled at 101 points of [-10, 10], and a gap of
/// the input that fires no rule. Runs in every `cargo test`.
#[test]
fn matlab_numbers_by_hand() {
    let path = crate::support::root().join("tests/data/matlab/maxima.fis");
    let text = std::fs::read_to_string(&path).unwrap();
    // x = 1 fires `neg` (1 on [-10, -6], falling to -2); x = 5 fires nothing; x = 9 fires
    // `pos` (1 on [2, 5]).
    let expected: &[(&str, [f64; 3])] = &[
        // The maximum of smallest magnitude: -6, not the leftmost -10 (Octave's).
        ("som", [-6.0, 0.0, 2.0]),
        ("lom", [-10.0, 0.0, 5.0]),
        ("mom", [-8.0, 0.0, 3.5]),
        // Σ x μ / Σ μ over the 101 points, both ends in full.
        ("centroid", [-6.940983606557378, 0.0, 3.4999999999999996]),
        // The running sum of μ reaches half the whole (15.25 of 30.5) at -7.
        ("bisector", [-7.0, 0.0, f64::NAN]),
    ];
    for (method, want) in expected {
        let fis = text.replace("DefuzzMethod='som'", &format!("DefuzzMethod='{method}'"));
        let dir = scratch_dir("octave");
        let file = dir.join(format!("maxima_{method}.fis"));
        std::fs::write(&file, &fis).unwrap();
        let got = ours(&file, &[vec![1.0], vec![5.0], vec![9.0]]);
        for (row, (g, w)) in got.iter().zip(want).enumerate() {
            if w.is_nan() {
                continue;
            }
            assert!(close(g[0], *w), "{method} row {row}: {} != {w}", g[0]);
        }
    }
    // Under `--profile fuzzylite6` the gap gives the output's default, NaN.
    let o = crate::support::fzc(&[
        "eval",
        "tests/data/matlab/maxima.fis",
        "--input",
        "x=5",
        "--profile",
        "fuzzylite6",
    ]);
    assert_eq!(crate::support::code(&o), 0);
    assert_eq!(String::from_utf8_lossy(&o.stdout), "x y\n5.000000000 nan\n");
    let o = crate::support::fzc(&["eval", "tests/data/matlab/maxima.fis", "--input", "x=5"]);
    assert_eq!(
        String::from_utf8_lossy(&o.stdout),
        "x y\n5.000000000 0.000000000\n"
    );
    let o = crate::support::fzc(&[
        "eval",
        "tests/data/matlab/maxima.fis",
        "--input",
        "x=5",
        "--profile",
        "octave",
    ]);
    assert_eq!(crate::support::code(&o), 2);
    assert!(String::from_utf8_lossy(&o.stderr)
        .contains("--profile octave: expected exact, fuzzylite6, matlab"));
}

/// A negative consequent index complements the output's term, as MATLAB's `evalfis`
/// does: at x = 0.1, `min(0.9, 1 − large(y))` beside `min(0.1, large(y))`, centroid
/// 3.4024, where complementing the degree (fuzzylite's `not`) gives 5. The references
/// are MATLAB's centroid over Octave's aggregated sets at 101 points. Runs in every
/// `cargo test`.
#[test]
fn a_negative_consequent_complements_the_term() {
    let path = crate::support::root().join("tests/data/matlab/not_consequent.fis");
    let text = std::fs::read_to_string(&path).unwrap();
    let c = fzc::check::check_text("not_consequent.fis", &text, &mut MemoryLoader::new());
    let plan = fzc::plan::Plan::lower(c.model.as_ref().expect("it checks"), &c.sources);
    let mut e = fzc::eval::Evaluator::new(&plan);
    for (x, octave) in [
        (0.1, 3.4023762376237605),
        (0.5, 5.0),
        (0.8, 6.336_831_683_168_326),
    ] {
        let y = e.eval(&[x])[0];
        assert!(close(y, octave), "x = {x}: ours {y}, Octave's set {octave}");
    }
}
