//! The library API in a few lines: compile a rule file, evaluate its plan.
//!
//! `cargo run --example evaluate` evaluates the shipped goal-reaching behaviour (Table 1)
//! at a few distances and goal bearings.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;

fn main() {
    // A loader says where files come from; here, the shipped rules, from memory.
    let mut loader = MemoryLoader::new()
        .with("rules/goal.fz", include_str!("../rules/goal.fz"))
        .with("rules/motion.fz", include_str!("../rules/motion.fz"));
    let compiled = match fzc::compile("rules/goal.fz", &mut loader) {
        Ok(c) => c,
        Err(fzc::Failure::Invalid(checked)) => {
            eprint!(
                "{}",
                fzc::diag::render(&checked.diagnostics, &checked.sources, false)
            );
            std::process::exit(1);
        }
        Err(fzc::Failure::Unreadable(why)) => panic!("{why}"),
    };
    let plan = &compiled.plan;
    let distance = plan
        .input_named("distance")
        .expect("goal.fz reads distance");
    let theta = plan.input_named("path_error").expect("and path_error");
    let mut eval = Evaluator::new(plan);
    println!("distance path_error -> steering velocity");
    for (d, t) in [
        (2.0, 0.0),
        (2.0, 90.0),
        (2.0, -30.0),
        (0.5, 10.0),
        (0.1, 0.0),
    ] {
        let mut input = vec![0.0; plan.inputs().len()];
        input[distance.index()] = d;
        input[theta.index()] = t;
        let out = eval.eval(&input);
        println!("{d:8.2} {t:11.1} -> {:8.2} deg {:8.3} m/s", out[0], out[1]);
    }
}
