//! One simulation step in the crowded world (15 rays among its 19 obstacles and 4 walls,
//! the supervisor's plan, the chosen behaviour's plan, kinematics), timed over whole
//! episodes: criterion reports the time per step through its throughput. Supervised,
//! and while learning (the same, plus the state, exploration and the Q update).
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

use fzc::learn::{Config, Learner, QTable, StateMap, Table};
use fzc::sim::{self, Pilot, Runner, Sim, Supervised};

/// Every start run once (seed 0); the steps taken.
fn all_steps(s: &mut Sim<'_>, runner: &mut Runner<'_>, pilot: &mut dyn Pilot) -> u64 {
    s.run_all(runner, pilot, 0, false)
        .iter()
        .map(|e| e.steps as u64)
        .sum()
}

fn steps(c: &mut Criterion) {
    let world =
        sim::world::file::parse(fzc::embedded::world("fig10_crowded.toml").unwrap()).unwrap();
    let compiled = fzc::compile("rules/supervisor.fz", &mut fzc::embedded::rules_loader())
        .expect("supervisor.fz compiles");
    let rig = sim::supervisor_rig("rules/supervisor.fz", compiled, &world.robot).unwrap();
    let mut runner = Runner::new(&rig);
    let mut s = Sim::new(&world);
    let mut pilot = Supervised::new(vec![true; rig.behaviour_count()]);
    let mut g = c.benchmark_group("sim");
    g.throughput(Throughput::Elements(all_steps(
        &mut s,
        &mut runner,
        &mut pilot,
    )));
    g.bench_function("fig10_crowded supervised, both starts", |b| {
        b.iter(|| all_steps(&mut s, &mut runner, &mut pilot))
    });
    let config = Config {
        epsilon: 0.05,
        ..Config::default()
    };
    let mut q = QTable::new(
        rig.behaviour_names().map(String::from).collect(),
        config.clone(),
        Vec::new(),
    );
    let map = StateMap::new(&rig.signal_names, &config, q.decisions.len()).unwrap();
    let mut learner = Learner::new(Table::Learn(&mut q), &config, map);
    learner.core.epsilon = 0.05;
    g.throughput(Throughput::Elements(all_steps(
        &mut s,
        &mut runner,
        &mut learner,
    )));
    g.bench_function("fig10_crowded learning, both starts", |b| {
        b.iter(|| all_steps(&mut s, &mut runner, &mut learner))
    });
    g.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
