//! `fzc bench FILE --data IN.fld [--profile P] [--resolution N]`: evaluates every row
//! many times in process; the last line is `ns per evaluation: <median>`.

use std::time::Instant;

use super::{compile_or_report, out};
use crate::error::{Done, Fail};
use fzc::eval::Evaluator;
use fzc::plan::Plan;

pub(super) fn run(
    file: &str,
    data: &str,
    profile: Option<&str>,
    resolution: Option<u32>,
    color: bool,
) -> Done {
    let text = super::eval::read_data(file, data)?;
    let compiled = compile_or_report(file, color)?;
    let mut model = compiled.model.clone();
    if let Some(p) = profile {
        model.profile = super::profile_named(p)?;
    }
    if let Some(r) = resolution {
        for o in &mut model.outputs {
            o.defuzzifier = o.defuzzifier.map(|d| d.with_resolution(Some(r)));
        }
    }
    let plan = Plan::lower(&model, &compiled.sources);
    // The rows as `fzc eval` reads them (a header matched by name), laid end to end.
    let rows = super::eval::data_rows(&plan, data, &text)?;
    if rows.is_empty() {
        errln!("error: {data} has no rows");
        return Err(Fail::Io);
    }
    let (n_in, n_rows) = (plan.inputs().len(), rows.len());
    let rows = rows.concat();
    let mut eval = Evaluator::new(&plan);
    let mut sink = 0.0;
    let mut batch = |times: usize| {
        for _ in 0..times {
            for r in 0..n_rows {
                let row = &rows[r * n_in..(r + 1) * n_in];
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
        plan.name(),
        plan.rules().len(),
        plan.profile().name(),
        times * n_rows,
        ns[0],
        ns[ns.len() / 2]
    ));
    Ok(())
}
