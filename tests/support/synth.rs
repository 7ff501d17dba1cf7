//! Synthetic engines, support for the tests, benchmarks and examples (not part of the
//! library; each includes this file with `#[path]`): complete tables of `k` inputs × `n`
//! terms as `.fz` text, engines of many terms, and random FLL engines with rows of
//! inputs.
// Each includer uses some of it.
#![allow(dead_code)]
use std::fmt::Write;

/// An engine with inputs `x1..xk` and one output `y`, each over `0 .. 1` with `n` evenly
/// spaced triangular terms `t0..t{n-1}`, and one table row per combination of input
/// terms. Row `(i1, .., ik)` concludes `y is t((i1 + .. + ik) mod n)`.
pub fn table_engine(k: usize, n: usize) -> String {
    assert!(
        k >= 1 && n >= 2,
        "a table engine needs an input and two terms"
    );
    let mut s = String::new();
    let _ = writeln!(s, "engine table_{k}x{n}\n");
    let names: Vec<String> = (1..=k).map(|i| format!("x{i}")).collect();
    let _ = writeln!(s, "input {}: 0 .. 1 {{", names.join(", "));
    terms(&mut s, n);
    s.push_str("}\n\noutput y: 0 .. 1 {\n");
    terms(&mut s, n);
    let _ = writeln!(s, "}}\n\nrules {{\n    table {} => y {{", names.join(", "));
    let mut combo = vec![0usize; k];
    loop {
        s.push_str("        ");
        for c in &combo {
            let _ = write!(s, "t{c} ");
        }
        let _ = writeln!(s, "=> t{}", combo.iter().sum::<usize>() % n);
        let mut i = k;
        loop {
            if i == 0 {
                s.push_str("    }\n}\n");
                return s;
            }
            i -= 1;
            combo[i] += 1;
            if combo[i] < n {
                break;
            }
            combo[i] = 0;
        }
    }
}

/// An engine whose input `x` has `n` evenly spaced triangular terms `t0..t{n-1}`, read
/// by two rules, over an output `y` of two terms: the cost of terms, apart from rules.
pub fn terms_engine(n: usize) -> String {
    assert!(n >= 2, "a terms engine needs two terms");
    let mut s = format!("engine terms_{n}\n\ninput x: 0 .. 1 {{\n");
    terms(&mut s, n);
    s.push_str("}\n\noutput y: 0 .. 1 {\n");
    terms(&mut s, 2);
    let _ = writeln!(
        s,
        "}}\n\nrules {{\n    if x is t0 then y is t0\n    if x is t{} then y is t1\n}}",
        n - 1
    );
    s
}

fn terms(s: &mut String, n: usize) {
    let step = 1.0 / (n - 1) as f64;
    for i in 0..n {
        let c = i as f64 * step;
        let a = (c - step).max(0.0);
        let b = (c + step).min(1.0);
        let _ = writeln!(s, "    t{i} = triangle({a}, {c}, {b})");
    }
}

/// A random FLL engine exercising every term, norm, hedge, defuzzifier and activation
/// method fuzzylite 6.0 has, and 60 rows of inputs for it (some outside the ranges,
/// some NaN), both as text. The same seed gives the same engine.
pub fn random_fll(seed: u64) -> (String, String) {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let r3 = |x: f64| format!("{x:.3}");
    let mut l: Vec<String> = vec![format!("Engine: random_{seed}")];
    let n_in = rng.random_range(1..=3usize);
    let mut inputs = Vec::new();
    for i in 0..n_in {
        let lo = [0.0, -1.0, -10.0][rng.random_range(0..3usize)];
        let hi = lo + [1.0, 2.0, 20.0][rng.random_range(0..3usize)];
        l.push(format!("InputVariable: in{i}"));
        l.push("  enabled: true".into());
        l.push(format!("  range: {} {}", r3(lo), r3(hi)));
        l.push(format!("  lock-range: {}", rng.random_bool(0.3)));
        let n = rng.random_range(2..=4usize);
        for j in 0..n {
            let t = random_term(&mut rng, &format!("t{j}"), lo, hi, INPUT_SHAPES);
            l.push(format!("  {t}"));
        }
        inputs.push((format!("in{i}"), n, lo, hi));
    }
    let n_out = rng.random_range(1..=3usize);
    let mut outputs = Vec::new();
    for o in 0..n_out {
        let lo = [0.0, -1.0][rng.random_range(0..2usize)];
        let hi = lo + [1.0, 2.0, 10.0][rng.random_range(0..3usize)];
        let (defuzzifier, aggregation, shapes): (String, String, &[&str]) =
            match rng.random_range(0..4u32) {
                0 | 1 => (
                    format!(
                        "{} {}",
                        pick(
                            &mut rng,
                            &[
                                "Centroid",
                                "Bisector",
                                "MeanOfMaximum",
                                "SmallestOfMaximum",
                                "LargestOfMaximum"
                            ]
                        ),
                        pick(&mut rng, &["50", "100", "200", "333"])
                    ),
                    pick(&mut rng, SNORMS).to_string(),
                    INPUT_SHAPES,
                ),
                2 => (
                    format!(
                        "{} {}",
                        pick(&mut rng, &["WeightedAverage", "WeightedSum"]),
                        pick(&mut rng, &["TakagiSugeno", "Automatic"])
                    ),
                    "none".into(),
                    &["Constant", "Linear", "Function"],
                ),
                _ => (
                    format!(
                        "{} {}",
                        pick(&mut rng, &["WeightedAverage", "WeightedSum"]),
                        pick(&mut rng, &["Tsukamoto", "Automatic"])
                    ),
                    "none".into(),
                    &["Ramp", "SShape", "ZShape", "Concave", "Sigmoid"],
                ),
            };
        l.push(format!("OutputVariable: out{o}"));
        l.push("  enabled: true".into());
        l.push(format!("  range: {} {}", r3(lo), r3(hi)));
        l.push(format!("  lock-range: {}", rng.random_bool(0.5)));
        l.push(format!("  aggregation: {aggregation}"));
        l.push(format!("  defuzzifier: {defuzzifier}"));
        l.push(format!(
            "  default: {}",
            pick(&mut rng, &["nan", "0.5", "-1"])
        ));
        l.push(format!("  lock-previous: {}", rng.random_bool(0.5)));
        let n = rng.random_range(2..=4usize);
        for j in 0..n {
            let t = random_term(&mut rng, &format!("u{j}"), lo, hi, shapes);
            l.push(format!("  {t}"));
        }
        outputs.push((format!("out{o}"), n));
    }
    l.push("RuleBlock: rules".into());
    l.push("  enabled: true".into());
    l.push(format!("  conjunction: {}", pick(&mut rng, TNORMS)));
    l.push(format!("  disjunction: {}", pick(&mut rng, SNORMS)));
    l.push(format!("  implication: {}", pick(&mut rng, TNORMS)));
    l.push(format!("  activation: {}", pick(&mut rng, ACTIVATIONS)));
    for _ in 0..rng.random_range(3..=9u32) {
        let condition = random_condition(&mut rng, &inputs, 2);
        let mut chosen: Vec<usize> = (0..outputs.len()).collect();
        let keep = rng.random_range(1..=outputs.len());
        while chosen.len() > keep {
            let k = rng.random_range(0..chosen.len());
            chosen.remove(k);
        }
        let conclusions: Vec<String> = chosen
            .iter()
            .map(|&o| {
                let hedge = if rng.random_bool(0.25) {
                    format!("{} ", pick(&mut rng, HEDGES))
                } else {
                    String::new()
                };
                format!(
                    "{} is {hedge}u{}",
                    outputs[o].0,
                    rng.random_range(0..outputs[o].1)
                )
            })
            .collect();
        let weight = if rng.random_bool(0.3) {
            format!(" with {}", r3(rng.random_range(0.1..1.0)))
        } else {
            String::new()
        };
        l.push(format!(
            "  rule: if {condition} then {}{weight}",
            conclusions.join(" and ")
        ));
    }
    let mut data = Vec::new();
    for _ in 0..60 {
        let row: Vec<String> = inputs
            .iter()
            .map(|(_, _, lo, hi)| {
                let u: f64 = rng.random();
                if u < 0.03 {
                    "nan".to_string()
                } else if u < 0.1 {
                    r3(if rng.random_bool(0.5) { *lo } else { *hi })
                } else {
                    let w = hi - lo;
                    format!("{:?}", rng.random_range(lo - 0.1 * w..hi + 0.1 * w))
                }
            })
            .collect();
        data.push(row.join(" "));
    }
    (l.join("\n") + "\n", data.join("\n") + "\n")
}

const INPUT_SHAPES: &[&str] = &[
    "Triangle",
    "Trapezoid",
    "Rectangle",
    "Ramp",
    "SShape",
    "ZShape",
    "Concave",
    "Sigmoid",
    "Gaussian",
    "GaussianProduct",
    "Bell",
    "PiShape",
    "SigmoidDifference",
    "SigmoidProduct",
    "Cosine",
    "Spike",
    "Binary",
    "Discrete",
];
const TNORMS: &[&str] = &[
    "Minimum",
    "AlgebraicProduct",
    "BoundedDifference",
    "DrasticProduct",
    "EinsteinProduct",
    "HamacherProduct",
    "NilpotentMinimum",
];
const SNORMS: &[&str] = &[
    "Maximum",
    "AlgebraicSum",
    "BoundedSum",
    "DrasticSum",
    "EinsteinSum",
    "HamacherSum",
    "NilpotentMaximum",
    "NormalizedSum",
    "UnboundedSum",
];
const ACTIVATIONS: &[&str] = &[
    "General",
    "First 2 0.2",
    "Last 2 0.1",
    "Highest 2",
    "Highest 1",
    "Lowest 2",
    "Proportional",
    "Threshold > 0.3",
    "Threshold <= 0.5",
    "Threshold != 0.25",
    "First 1 0",
    "Lowest 1",
];
const HEDGES: &[&str] = &["not", "very", "somewhat", "extremely", "seldom"];

fn pick<'a, R: rand::Rng>(rng: &mut R, from: &[&'a str]) -> &'a str {
    from[rng.random_range(0..from.len())]
}

fn random_condition<R: rand::Rng>(
    rng: &mut R,
    inputs: &[(String, usize, f64, f64)],
    depth: u32,
) -> String {
    if depth == 0 || rng.random_bool(0.4) {
        let (name, n, _, _) = &inputs[rng.random_range(0..inputs.len())];
        let hedges: Vec<&str> = (0..[0, 0, 0, 1, 2][rng.random_range(0..5usize)])
            .map(|_| pick(rng, HEDGES))
            .collect();
        let h = if hedges.is_empty() {
            String::new()
        } else {
            format!("{} ", hedges.join(" "))
        };
        if rng.random_bool(0.05) {
            return format!("{name} is {h}any");
        }
        return format!("{name} is {h}t{}", rng.random_range(0..*n));
    }
    let a = random_condition(rng, inputs, depth - 1);
    let b = random_condition(rng, inputs, depth - 1);
    let e = format!("{a} {} {b}", pick(rng, &["and", "or"]));
    if rng.random_bool(0.4) {
        format!("( {e} )")
    } else {
        e
    }
}

fn random_term<R: rand::Rng>(rng: &mut R, name: &str, lo: f64, hi: f64, shapes: &[&str]) -> String {
    let w = hi - lo;
    let k = pick(rng, shapes);
    let r3 = |x: f64| format!("{x:.3}");
    let sorted = |rng: &mut R, n: usize| {
        let mut v: Vec<f64> = (0..n)
            .map(|_| rng.random_range(lo - 0.1 * w..hi + 0.1 * w))
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let height = if rng.random_bool(0.3) {
        format!(" {}", r3(rng.random_range(0.3..1.0)))
    } else {
        String::new()
    };
    let sign = |rng: &mut R| if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    // Now and then two positions swapped: fuzzylite evaluates such a term as written.
    let mostly_sorted = |rng: &mut R, n: usize| {
        let mut v = sorted(rng, n);
        if rng.random_bool(0.15) {
            let i = rng.random_range(0..n - 1);
            v.swap(i, rng.random_range(i + 1..n));
        }
        v
    };
    let p: Vec<String> = match k {
        "Triangle" => mostly_sorted(rng, 3).into_iter().map(r3).collect(),
        "Trapezoid" | "PiShape" => mostly_sorted(rng, 4).into_iter().map(r3).collect(),
        "Rectangle" => mostly_sorted(rng, 2).into_iter().map(r3).collect(),
        "SShape" | "ZShape" => sorted(rng, 2).into_iter().map(r3).collect(),
        "Ramp" => {
            let mut v = sorted(rng, 2);
            if rng.random_bool(0.5) {
                v.reverse();
            }
            v.into_iter().map(r3).collect()
        }
        "Concave" => {
            let e = rng.random_range(lo..hi);
            let i = e + sign(rng) * rng.random_range(0.05..0.5) * w;
            vec![r3(i), r3(e)]
        }
        "Sigmoid" => vec![
            r3(rng.random_range(lo..hi)),
            r3(sign(rng) * rng.random_range(2.0..40.0) / w),
        ],
        "Gaussian" => vec![
            r3(rng.random_range(lo..hi)),
            r3(rng.random_range(0.05..0.4) * w),
        ],
        "GaussianProduct" => {
            let m = sorted(rng, 2);
            vec![
                r3(m[0]),
                r3(rng.random_range(0.05..0.3) * w),
                r3(m[1]),
                r3(rng.random_range(0.05..0.3) * w),
            ]
        }
        "Bell" => vec![
            r3(rng.random_range(lo..hi)),
            r3(rng.random_range(0.05..0.4) * w),
            r3(rng.random_range(0.5..4.0)),
        ],
        "SigmoidDifference" | "SigmoidProduct" => {
            let m = sorted(rng, 2);
            let falling =
                rng.random_range(2.0..30.0) / w * if k == "SigmoidProduct" { -1.0 } else { 1.0 };
            vec![
                r3(m[0]),
                r3(rng.random_range(2.0..30.0) / w),
                r3(falling),
                r3(m[1]),
            ]
        }
        "Cosine" => vec![
            r3(rng.random_range(lo..hi)),
            r3(rng.random_range(0.1..0.8) * w),
        ],
        "Spike" => vec![
            r3(rng.random_range(lo..hi)),
            r3(rng.random_range(0.1..1.0) * w),
        ],
        "Binary" => vec![
            r3(rng.random_range(lo..hi)),
            pick(rng, &["inf", "-inf"]).to_string(),
        ],
        "Discrete" => {
            let n = rng.random_range(2..=6usize);
            sorted(rng, n)
                .into_iter()
                .flat_map(|x| [r3(x), r3(rng.random_range(0.0..1.0))])
                .collect()
        }
        "Constant" => return format!("term: {name} Constant {}", r3(rng.random_range(lo..hi))),
        "Linear" => {
            let n = rng.random_range(1..=4usize);
            let c: Vec<String> = (0..n).map(|_| r3(rng.random_range(-2.0..2.0))).collect();
            return format!("term: {name} Linear {}", c.join(" "));
        }
        _ => {
            let f = pick(
                rng,
                &[
                    "x*2+in0",
                    "sin(in0)+cos(x)",
                    "max(in0,x)^2",
                    "in0 % 0.3 + 0.5",
                    "fabs(in0-x)*x",
                ],
            );
            return format!("term: {name} Function {f}");
        }
    };
    format!("term: {name} {k} {}{height}", p.join(" "))
}
