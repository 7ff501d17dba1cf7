//! Evaluating a plan allocates nothing: a counting allocator counts the allocations of
//! the thread that asks it to, around calls to `Evaluator::eval`.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fzc::eval::Evaluator;
use fzc::plan::Plan;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            COUNT.with(|n| n.set(n.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            COUNT.with(|n| n.set(n.get() + 1));
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(|n| n.get())
}

fn rows(plan: &Plan, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            plan.inputs()
                .iter()
                .enumerate()
                .map(|(i, v)| match (k + i) % 13 {
                    0 => f64::NAN,
                    1 => v.lo - 1.0,
                    _ => v.lo + (v.hi - v.lo) * (((k * 31 + i * 17) % 97) as f64 / 96.0),
                })
                .collect()
        })
        .collect()
}

fn assert_no_allocation(what: &str, plan: &Plan) {
    let input = rows(plan, 200);
    let mut eval = Evaluator::new(plan);
    // From the first evaluation on: the evaluator sized its scratch when it was made.
    let n = allocations(|| {
        for r in &input {
            std::hint::black_box(eval.eval(r));
        }
    });
    assert_eq!(n, 0, "{what}: {n} allocations in 200 evaluations");
}

#[test]
fn the_counter_counts() {
    assert!(
        allocations(|| {
            std::hint::black_box(vec![1u8; 10]);
        }) > 0
    );
}

#[test]
fn evaluating_the_shipped_rules_allocates_nothing() {
    for f in crate::support::fz_files("rules") {
        let c = crate::support::check(&f);
        let m = c.model.as_ref().unwrap();
        if m.kind == fzc::model::FileKind::Module {
            continue;
        }
        assert_no_allocation(&f, &Plan::lower(m, &c.sources));
    }
}

#[test]
fn evaluating_any_engine_allocates_nothing() {
    // Every term, norm, hedge, defuzzifier and activation method, in both profiles.
    for seed in 0..60u64 {
        let (fll, _) = crate::synth::random_fll(seed);
        let c = fzc::check::check_text("r.fll", &fll, &mut fzc::check::MemoryLoader::new());
        let m = c.model.as_ref().unwrap();
        assert_no_allocation(
            &format!("random engine {seed}"),
            &Plan::lower(m, &c.sources),
        );
        let mut exact = m.clone();
        exact.profile = fzc::model::Profile::Exact;
        for o in &mut exact.outputs {
            if let Some(fzc::model::Defuzzifier::Centroid { .. }) = o.defuzzifier {
                o.defuzzifier = Some(fzc::model::Defuzzifier::Centroid { resolution: None });
            }
        }
        assert_no_allocation(
            &format!("random engine {seed}, exact"),
            &Plan::lower(&exact, &c.sources),
        );
    }
}

/// A simulation step allocates nothing: an episode's allocations (its result's labels
/// and names) do not grow with its steps, supervised or learning.
#[test]
fn a_simulation_step_allocates_nothing() {
    use fzc::learn::{Config, Learner, QTable, StateMap, Table};
    use fzc::sim::{self, Pilot, Runner, Sim, Supervised};

    let text = fzc::embedded::world("fig10_crowded.toml").unwrap();
    let mut world = sim::world::file::parse(text).unwrap();
    // Noise and dropout draw every step too.
    world.robot.noise = 0.01;
    world.robot.dropout = 0.01;
    let c = fzc::compile("rules/supervisor.fz", &mut fzc::embedded::rules_loader()).unwrap();
    let rig = sim::supervisor_rig("rules/supervisor.fz", c, &world.robot).unwrap();
    let config = Config::default();
    let mut q = QTable::new(
        rig.behaviour_names().map(String::from).collect(),
        config.clone(),
        Vec::new(),
    );
    let map = StateMap::new(&rig.signal_names, &config, q.decisions.len()).unwrap();
    let mut runner = Runner::new(&rig);
    let mut supervised = Supervised::new(vec![true; 4]);
    let mut learner = Learner::new(Table::Learn(&mut q), &config, map);
    learner.core.epsilon = 0.3;
    let pilots: [&mut dyn Pilot; 2] = [&mut supervised, &mut learner];
    for pilot in pilots {
        let mut count = |steps: u32| {
            world.max_steps = steps;
            let mut s = Sim::new(&world);
            let mut rng = sim::episode_rng(1, 0);
            // Once to grow the scratch, then counted.
            s.run(0, &mut runner, pilot, &mut rng, false);
            let mut e = None;
            let n = allocations(|| e = Some(s.run(0, &mut runner, pilot, &mut rng, false)));
            assert_eq!(
                e.unwrap().steps,
                steps,
                "the episode runs to its step limit"
            );
            n
        };
        let (short, long) = (count(20), count(200));
        assert_eq!(short, long, "allocations grow with the steps");
    }
}
