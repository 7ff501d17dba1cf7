//! Random MATLAB engines (Mamdani and Sugeno, every membership function, norm,
//! implication, aggregation and defuzzifier MATLAB has), for the Octave and emit suites.

use std::fmt::Write as _;

use rand::{Rng, SeedableRng};

use crate::octave::rows_within;

/// MATLAB's membership functions with random parameters over `[lo, hi]`, in MATLAB's
/// parameter order, within what Octave accepts (ordered breakpoints, strictly but for
/// the shoulders of `trimf` and `trapmf`, a whole `b` for `gbellmf`, a `dsigmf` whose
/// first sigmoid stays above its second).
fn random_mf(rng: &mut impl Rng, lo: f64, hi: f64) -> String {
    let w = hi - lo;
    let at = |k: usize, rng: &mut dyn rand::RngCore| {
        let mut v: Vec<f64> = (0..k)
            .map(|_| lo - 0.2 * w + 1.4 * w * rng.random_range(0.0..1.0))
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let width = |rng: &mut dyn rand::RngCore| w * (0.05 + 0.35 * rng.random_range(0.0..1.0));
    let slope = |rng: &mut dyn rand::RngCore| (2.0 + 18.0 * rng.random_range(0.0..1.0)) / w;
    // A shoulder in one case of three: the first or last two breakpoints equal, as most
    // real files write an end term (MATLAB's formulas take it; the suite's `trimf` and
    // `trapmf` are MATLAB's).
    let shoulder = |mut v: Vec<f64>, rng: &mut dyn rand::RngCore| {
        let n = v.len();
        match rng.random_range(0..6) {
            0 => v[1] = v[0],
            1 => v[n - 2] = v[n - 1],
            _ => {}
        }
        v
    };
    match rng.random_range(0..11) {
        0 => {
            let v = shoulder(at(3, rng), rng);
            format!("'trimf',[{}]", list(&v))
        }
        1 => {
            let v = shoulder(at(4, rng), rng);
            format!("'trapmf',[{}]", list(&v))
        }
        2 => format!("'gaussmf',[{} {:?}]", width(rng), at(1, rng)[0]),
        3 => {
            let c = at(2, rng);
            format!(
                "'gauss2mf',[{:?} {:?} {:?} {:?}]",
                width(rng),
                c[0],
                width(rng),
                c[1]
            )
        }
        4 => format!(
            "'gbellmf',[{:?} {} {:?}]",
            width(rng),
            rng.random_range(1..=4),
            at(1, rng)[0]
        ),
        5 => {
            let s = slope(rng) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            format!("'sigmf',[{s:?} {:?}]", at(1, rng)[0])
        }
        6 => {
            let (s, c) = (slope(rng), at(2, rng));
            format!("'dsigmf',[{s:?} {:?} {s:?} {:?}]", c[0], c[1])
        }
        7 => {
            let c = at(2, rng);
            format!(
                "'psigmf',[{:?} {:?} {:?} {:?}]",
                slope(rng),
                c[0],
                -slope(rng),
                c[1]
            )
        }
        8 => format!("'zmf',[{}]", list(&at(2, rng))),
        9 => format!("'smf',[{}]", list(&at(2, rng))),
        _ => format!("'pimf',[{}]", list(&at(4, rng))),
    }
}

/// A random MATLAB engine of seed `seed` (Mamdani or Sugeno, every membership function,
/// norm, implication, aggregation and defuzzifier MATLAB has, "don't care" zeros, NOT
/// as negative indices, weights), and its rows of inputs.
pub fn random_fis(seed: u64) -> (String, Vec<Vec<f64>>) {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x6f63_7461_7665);
    let sugeno = rng.random_bool(0.35);
    let pick = |rng: &mut rand_xoshiro::Xoshiro256PlusPlus, v: &[&'static str]| {
        v[rng.random_range(0..v.len())]
    };
    let n_in = rng.random_range(1..=3);
    let n_out = rng.random_range(1..=2);
    let n_rules = rng.random_range(2..=8);
    let defuzz = if sugeno {
        pick(&mut rng, &["wtaver", "wtsum"])
    } else {
        pick(&mut rng, &["centroid", "bisector", "mom", "som", "lom"])
    };
    let mut s = String::new();
    let _ = write!(
        s,
        "[System]\nName='random{seed}'\nType='{}'\nVersion=2.0\nNumInputs={n_in}\nNumOutputs={n_out}\nNumRules={n_rules}\nAndMethod='{}'\nOrMethod='{}'\nImpMethod='{}'\nAggMethod='{}'\nDefuzzMethod='{defuzz}'\n",
        if sugeno { "sugeno" } else { "mamdani" },
        pick(&mut rng, &["min", "prod"]),
        pick(&mut rng, &["max", "probor"]),
        pick(&mut rng, &["min", "prod"]),
        pick(&mut rng, &["max", "sum", "probor"]),
    );
    let mut ranges = Vec::new();
    let mut counts = Vec::new();
    for v in 0..n_in + n_out {
        let output = v >= n_in;
        let lo = (rng.random_range(-1000..500) as f64) / 100.0;
        let hi = lo + (rng.random_range(100..2000) as f64) / 100.0;
        let n = rng.random_range(2..=4);
        let _ = write!(
            s,
            "\n[{}{}]\nName='v{v}'\nRange=[{lo:?} {hi:?}]\nNumMFs={n}\n",
            if output { "Output" } else { "Input" },
            if output { v - n_in + 1 } else { v + 1 },
        );
        for t in 0..n {
            let mf = if output && sugeno {
                if rng.random_bool(0.5) {
                    format!(
                        "'constant',[{:?}]",
                        lo + (hi - lo) * rng.random_range(0.0..1.0)
                    )
                } else {
                    let c: Vec<String> = (0..=n_in)
                        .map(|_| format!("{:?}", rng.random_range(-2.0..2.0)))
                        .collect();
                    format!("'linear',[{}]", c.join(" "))
                }
            } else {
                random_mf(&mut rng, lo, hi)
            };
            let _ = writeln!(s, "MF{}='t{t}':{mf}", t + 1);
        }
        ranges.push((lo, hi));
        counts.push(n as i64);
    }
    let _ = write!(s, "\n[Rules]\n");
    for _ in 0..n_rules {
        let mut ante: Vec<i64> = (0..n_in)
            .map(|v| {
                if rng.random_bool(0.25) {
                    0
                } else {
                    let k = rng.random_range(1..=counts[v]);
                    if rng.random_bool(0.2) {
                        -k
                    } else {
                        k
                    }
                }
            })
            .collect();
        if ante.iter().all(|&k| k == 0) {
            ante[0] = 1;
        }
        // A negative index: MATLAB complements the output's term (Mamdani) or the
        // degree (Sugeno).
        let cons: Vec<String> = (n_in..n_in + n_out)
            .map(|v| {
                let k = rng.random_range(1..=counts[v]);
                (if rng.random_bool(0.2) { -k } else { k }).to_string()
            })
            .collect();
        let weight = if rng.random_bool(0.5) {
            1.0
        } else {
            rng.random_range(0.05..1.0)
        };
        let ante: Vec<String> = ante.iter().map(|k| k.to_string()).collect();
        let _ = writeln!(
            s,
            "{}, {} ({weight:?}) : {}",
            ante.join(" "),
            cons.join(" "),
            rng.random_range(1..=2)
        );
    }
    let rows = rows_within(&ranges[..n_in], 5, &mut rng);
    (s, rows)
}
