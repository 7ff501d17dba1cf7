//! Parse + check time against rule count: generated complete tables of k inputs × 5
//! terms (25 to 15,625 rules). The times should grow linearly with the rule count.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

#[path = "../tests/support/synth.rs"]
mod synth;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use fzc::check::{check_text, MemoryLoader};

fn check_tables(c: &mut Criterion) {
    let mut group = c.benchmark_group("check_table");
    group.sample_size(10);
    for k in 2..=6usize {
        let text = synth::table_engine(k, 5);
        let rules = 5u64.pow(k as u32);
        group.throughput(Throughput::Elements(rules));
        group.bench_with_input(BenchmarkId::from_parameter(rules), &text, |b, text| {
            b.iter(|| {
                let c = check_text("table.fz", text, &mut MemoryLoader::new());
                assert!(c.model.is_some());
                c
            })
        });
    }
    group.finish();
}

fn check_shipped(c: &mut Criterion) {
    let goal = include_str!("../rules/goal.fz");
    let motion = include_str!("../rules/motion.fz");
    c.bench_function("check_goal_fz", |b| {
        b.iter(|| {
            let mut loader = MemoryLoader::new().with("rules/motion.fz", motion);
            check_text("rules/goal.fz", goal, &mut loader)
        })
    });
}

/// Check and plan together at 1k, 10k and 100k rules (complete tables of 3, 4 and 5
/// inputs × 10 terms) and at 1k, 10k and 100k terms of one input: the growth exponent is
/// the slope of log time against log size.
fn check_and_plan(c: &mut Criterion) {
    let mut group = c.benchmark_group("check_plan");
    group.sample_size(10);
    let cases = [3usize, 4, 5].map(|k| {
        (
            format!("rules/{}", 10u64.pow(k as u32)),
            synth::table_engine(k, 10),
        )
    });
    let terms =
        [1_000usize, 10_000, 100_000].map(|n| (format!("terms/{n}"), synth::terms_engine(n)));
    for (name, text) in cases.iter().chain(&terms) {
        group.bench_with_input(BenchmarkId::from_parameter(name), text, |b, text| {
            b.iter(|| {
                let c = check_text("big.fz", text, &mut MemoryLoader::new());
                let model = c.model.as_ref().expect("the engine checks");
                fzc::plan::Plan::lower(model, &c.sources)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, check_tables, check_shipped, check_and_plan);
criterion_main!(benches);
