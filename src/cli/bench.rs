//! `fzc bench FILE --data IN.fld [--profile P] [--resolution N]`: evaluates every row
//! many times in process; the last line is `ns per evaluation: <median>`.

use std::time::Instant;

use super::{compile_or_report, out, read_input};
use crate::eval::Evaluator;
use crate::model::Profile;
use crate::plan::Plan;

pub(super) fn run(
    file: &str,
    data: &str,
    profile: Option<&str>,
    resolution: Option<u32>,
    color: bool,
) -> u8 {
    let compiled = match compile_or_report(file, color) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let mut model = compiled.checked.model.clone().expect("compiled");
    if let Some(p) = profile {
        match Profile::ALL.iter().find(|(n, _)| *n == p) {
            Some((_, p)) => model.profile = *p,
            None => {
                eprintln!("error: --profile {p}: expected exact or fuzzylite6");
                return 2;
            }
        }
    }
    if let Some(r) = resolution {
        for o in &mut model.outputs {
            o.defuzzifier = o.defuzzifier.map(|d| d.with_resolution(Some(r)));
        }
    }
    let plan = Plan::lower(&model, &compiled.checked.sources);
    let bytes = match read_input(data) {
        Ok(b) => b,
        Err(code) => return code,
    };
    let table = match crate::fld::parse(&String::from_utf8_lossy(&bytes)) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{data}:{}:{}: error: {}", e.line, e.column, e.message);
            return 2;
        }
    };
    let n_in = plan.inputs.len();
    let rows: Vec<f64> = table
        .rows
        .iter()
        .flat_map(|(_, v)| (0..n_in).map(move |i| v.get(i).copied().unwrap_or(f64::NAN)))
        .collect();
    if rows.is_empty() {
        eprintln!("error: {data} has no rows");
        return 2;
    }
    let n_rows = rows.len() / n_in.max(1);
    let mut eval = Evaluator::new(&plan);
    let mut sink = 0.0;
    let mut batch = |times: usize| {
        for _ in 0..times {
            for row in rows.chunks(n_in.max(1)) {
                sink += eval.eval(row).first().copied().unwrap_or(0.0);
            }
        }
    };
    // Calibrate a batch to about 50 ms, then time 11 batches.
    let mut times = 1usize;
    loop {
        let t0 = Instant::now();
        batch(times);
        if t0.elapsed().as_millis() > 50 || times > 1 << 24 {
            break;
        }
        times *= 2;
    }
    let mut ns: Vec<f64> = (0..11)
        .map(|_| {
            let t0 = Instant::now();
            batch(times);
            t0.elapsed().as_nanos() as f64 / (times * n_rows) as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    std::hint::black_box(sink);
    out(&format!(
        "{}: {} rules, profile {}, {n_rows} rows, {} evaluations per batch, min {:.1} ns\nns per evaluation: {:.1}\n",
        plan.name,
        plan.rules.len(),
        plan.profile.name(),
        times * n_rows,
        ns[0],
        ns[ns.len() / 2]
    ));
    0
}
