//! Times an engine emitted by `fzc emit --to rust` (prefix `engine`, beside this file as
//! `engine.rs`) on rows of inputs, as `fzc bench` times the evaluator: every row in
//! order on one state, many passes, the median pass. Usage: emit_bench DATA.
mod engine;

use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).expect("usage: emit_bench DATA");
    let text = std::fs::read_to_string(path).expect("readable rows");
    let numbers: Vec<f64> = text
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    let rows: Vec<[f64; engine::INPUTS]> = numbers
        .chunks_exact(engine::INPUTS.max(1))
        .take(100_000)
        .map(|c| {
            let mut r = [0.0; engine::INPUTS];
            r.copy_from_slice(&c[..engine::INPUTS]);
            r
        })
        .collect();
    assert!(!rows.is_empty(), "no rows");
    let mut e = engine::Engine::new();
    let mut out = [0.0; engine::OUTPUTS];
    let mut sink = 0.0;
    let mut pass = |reps: usize, e: &mut engine::Engine, sink: &mut f64| {
        let t0 = Instant::now();
        for _ in 0..reps {
            for r in &rows {
                e.eval(std::hint::black_box(r), &mut out);
                *sink += out.first().copied().unwrap_or(0.0);
            }
        }
        t0.elapsed().as_secs_f64() * 1e9
    };
    // Enough repetitions that a pass takes at least 20 ms.
    let mut reps = 1;
    while pass(reps, &mut e, &mut sink) < 2e7 {
        reps *= 2;
    }
    let mut times: Vec<f64> = (0..21)
        .map(|_| pass(reps, &mut e, &mut sink) / (reps * rows.len()) as f64)
        .collect();
    times.sort_by(f64::total_cmp);
    std::hint::black_box(sink);
    println!("ns per evaluation: {:.1}", times[10]);
}
