//! Plan evaluation: rules/goal.fz under fuzzylite6 (Centroid 100) and exact, and the
//! generated complete tables of k inputs × 5 terms (k = 2..5, up to 3,125 rules).
//! `scripts/bench-fuzzylite.sh` times fuzzylite beside `fzc bench` for the ratios.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

#[path = "../tests/support/synth.rs"]
mod synth;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;
use fzc::model::Profile;
use fzc::plan::Plan;

fn plan(path: &str, text: &str, loader: MemoryLoader, profile: Option<Profile>) -> Plan {
    let mut loader = loader.with(path, text);
    let c = fzc::compile(path, &mut loader).expect("compiles");
    match profile {
        Some(p) => c.plan_under(p),
        None => c.plan,
    }
}

fn rows(plan: &Plan, n: usize) -> Vec<Vec<f64>> {
    let mut x = 0x9e3779b97f4a7c15u64;
    (0..n)
        .map(|_| {
            plan.inputs()
                .iter()
                .map(|v| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    v.lo + (v.hi - v.lo) * ((x >> 11) as f64 / (1u64 << 53) as f64)
                })
                .collect()
        })
        .collect()
}

fn goal(c: &mut Criterion) {
    let motion = include_str!("../rules/motion.fz");
    let goal = include_str!("../rules/goal.fz");
    let mut group = c.benchmark_group("goal_reaching");
    for (name, profile) in [
        ("fuzzylite6_centroid100", Some(Profile::Fuzzylite6)),
        ("exact", None),
    ] {
        let p = plan(
            "rules/goal.fz",
            goal,
            MemoryLoader::new().with("rules/motion.fz", motion),
            profile,
        );
        let input = rows(&p, 1000);
        let mut e = Evaluator::new(&p);
        group.throughput(Throughput::Elements(input.len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut s = 0.0;
                for r in &input {
                    s += e.eval(r)[0];
                }
                s
            })
        });
    }
    group.finish();
}

fn tables(c: &mut Criterion) {
    let mut group = c.benchmark_group("table");
    group.sample_size(20);
    for k in 2..=5usize {
        let text = synth::table_engine(k, 5);
        let p = plan(
            "t.fz",
            &text,
            MemoryLoader::new(),
            Some(Profile::Fuzzylite6),
        );
        let input = rows(&p, 200);
        let mut e = Evaluator::new(&p);
        group.throughput(Throughput::Elements(input.len() as u64));
        group.bench_with_input(
            BenchmarkId::from_parameter(5usize.pow(k as u32)),
            &input,
            |b, input| {
                b.iter(|| {
                    let mut s = 0.0;
                    for r in input {
                        s += e.eval(r)[0];
                    }
                    s
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, goal, tables);
criterion_main!(benches);
