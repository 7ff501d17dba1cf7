//! The evaluator's closed-form centroids (tabulated and exact by pairs) against the
//! general path they stand for, on random engines and tables.

use fzc::check::MemoryLoader;
use fzc::eval::Evaluator;
use fzc::plan::Shortcut;

use crate::conformance::{grid_rows, within};
use crate::support::root;

/// A tabulated centroid's closed form (sorted sums per term, overlaps subtracted) gives
/// the sampling loop's numbers, and so does the loop over the tables: on random engines
/// of every shape, norm and implication, on goal.fll and on complete tables, against the
/// plan without tables, within 1e-12 · max(1, |b|).
#[test]
fn tabulated_centroids_agree_with_the_sampling_loop() {
    let mut engines: Vec<(String, String)> = (0..340u64)
        .map(|seed| (format!("random {seed}"), crate::synth::random_fll(seed).0))
        .collect();
    engines.push((
        "goal.fll".into(),
        std::fs::read_to_string(root().join("rules/goal.fll")).unwrap(),
    ));
    for k in [2, 3] {
        let text = crate::synth::table_engine(k, 5).replacen('\n', "\nprofile fuzzylite6\n", 1);
        engines.push((format!("table {k}"), text));
    }
    let (mut closed, mut multi, mut three) = (0, 0, 0);
    for (what, text) in &engines {
        let path = if what.starts_with("table") {
            "t.fz"
        } else {
            "e.fll"
        };
        let c = fzc::check::check_text(path, text, &mut MemoryLoader::new());
        let Some(model) = c.model.as_ref().filter(|_| !c.has_errors()) else {
            continue;
        };
        let plan = fzc::plan::Plan::lower(model, &c.sources);
        closed += plan
            .outputs()
            .iter()
            .filter(|o| o.samples.is_some_and(|t| t.moments.is_some()))
            .count();
        let looped = plan.without(Shortcut::SampleMoments);
        let direct = plan.without(Shortcut::SampleTables);
        // Each variant has lost what it is without, and nothing else.
        for o in looped.outputs() {
            assert!(o.samples.is_none_or(|t| t.moments.is_none()), "{what}");
        }
        assert!(
            direct.outputs().iter().all(|o| o.samples.is_none()),
            "{what}"
        );
        assert_eq!(looped.outputs().len(), plan.outputs().len());
        assert_eq!(looped.validate(), Ok(()));
        assert_eq!(direct.validate(), Ok(()));
        let rows = grid_rows(&plan, 200, 11);
        let (mut a, mut b, mut d) = (
            Evaluator::new(&plan),
            Evaluator::new(&looped),
            Evaluator::new(&direct),
        );
        for r in &rows {
            let (x, y, z) = (a.eval(r).to_vec(), b.eval(r).to_vec(), d.eval(r).to_vec());
            for o in 0..x.len() {
                if plan.outputs()[o]
                    .samples
                    .is_some_and(|t| t.moments.is_some())
                {
                    multi += (a.activated(o).len() > 1) as u32;
                    three += (a.activated(o).len() > 2) as u32;
                }
                for (name, v) in [("closed form", x[o]), ("tabulated loop", y[o])] {
                    let w = z[o];
                    assert!(
                        within(v, w, 1e-12),
                        "{what}, inputs {r:?}, output {o}: {name} {v:?}, sampling loop {w:?}\n{text}"
                    );
                }
            }
        }
    }
    assert!(
        closed >= 60 && multi >= 5000 && three >= 1000,
        "{closed} outputs in closed form, {multi} evaluations with several entries, {three} with three or more"
    );
}

/// A random engine of two inputs and two outputs of 3 to 6 piecewise-linear terms each
/// (triangles, trapezoids, rectangles, ramps both ways, discrete; some reaching past the
/// universe, some with a height), under maximum aggregation, minimum implication and
/// exact centroids, with a complete table concluding random terms.
pub(crate) fn polyline_engine(seed: u64) -> String {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut s = String::from("engine pairs\n\ninput x1, x2: 0 .. 1 {\n");
    s.push_str("    a = triangle(0, 0, 0.6)\n    b = triangle(0.2, 0.5, 0.8)\n");
    s.push_str("    c = triangle(0.4, 1, 1)\n}\n\n");
    let mut counts = Vec::new();
    for out in ["y", "z"] {
        let n = 3 + (next() * 4.0) as usize;
        counts.push(n);
        s.push_str(&format!("output {out}: 0 .. 10 {{\n"));
        for t in 0..n {
            let mut p: Vec<f64> = (0..4).map(|_| (next() * 12.0 - 1.0).round()).collect();
            p.sort_by(f64::total_cmp);
            let shape = match (next() * 6.0) as u32 {
                0 => format!("triangle({}, {}, {})", p[0], p[1], p[2] + 1.0),
                1 => format!("trapezoid({}, {}, {}, {})", p[0], p[1], p[2], p[3] + 1.0),
                2 => format!("rectangle({}, {})", p[0], p[3] + 1.0),
                3 => format!("ramp({}, {})", p[0], p[3] + 1.0),
                4 => format!("ramp({}, {})", p[3] + 1.0, p[0]),
                _ => format!(
                    "discrete(({}, 0), ({}, {:.2}), ({}, 1), ({}, 0))",
                    p[0],
                    p[1],
                    next(),
                    p[2] + 0.5,
                    p[3] + 1.0
                ),
            };
            let height = if next() < 0.2 { " height 0.7" } else { "" };
            s.push_str(&format!("    t{t} = {shape}{height}\n"));
        }
        s.push_str("}\n\n");
    }
    s.push_str("rules {\n    table x1, x2 => y, z {\n");
    for a in ["a", "b", "c"] {
        for b in ["a", "b", "c"] {
            let (y, z) = (
                (next() * counts[0] as f64) as usize,
                (next() * counts[1] as f64) as usize,
            );
            s.push_str(&format!("        {a} {b} => t{y} t{z}\n"));
        }
    }
    s.push_str("    }\n}\n");
    s
}

/// Exact centroids from the terms' pairs (entries' clipped moments less their pairs')
/// agree with the integration of the aggregated envelope, within 1e-12 · max(1, |b|): on
/// random piecewise-linear engines (jumps and shoulders past the universe included),
/// goal.fz and complete tables.
#[test]
fn pair_centroids_agree_with_the_envelope() {
    let mut models = Vec::new();
    for seed in 0..200u64 {
        let text = polyline_engine(seed);
        let c = fzc::check::check_text("p.fz", &text, &mut MemoryLoader::new());
        let model = c.model.clone().filter(|_| !c.has_errors());
        let model = model.unwrap_or_else(|| panic!("{}\n{text}", crate::support::rendered(&c)));
        models.push((format!("engine {seed}"), model, c.sources));
    }
    let goal = crate::support::check("rules/goal.fz");
    models.push(("goal.fz".into(), goal.model.clone().unwrap(), goal.sources));
    for k in [2, 3] {
        let text = crate::synth::table_engine(k, 5);
        let c = fzc::check::check_text("t.fz", &text, &mut MemoryLoader::new());
        models.push((format!("table {k}"), c.model.clone().unwrap(), c.sources));
    }
    let (mut paired, mut multi) = (0, 0);
    for (what, model, sources) in &models {
        let plan = fzc::plan::Plan::lower(model, sources);
        paired += plan.outputs().iter().filter(|o| o.pairs.is_some()).count();
        let envelope = plan.without(Shortcut::TermPairs);
        assert!(
            envelope.outputs().iter().all(|o| o.pairs.is_none()),
            "{what}"
        );
        assert_eq!(envelope.validate(), Ok(()));
        let rows = grid_rows(&plan, 200, 13);
        let (mut a, mut b) = (Evaluator::new(&plan), Evaluator::new(&envelope));
        for r in &rows {
            let (x, y) = (a.eval(r).to_vec(), b.eval(r).to_vec());
            for o in 0..x.len() {
                if plan.outputs()[o].pairs.is_some() {
                    multi += (a.activated(o).len() > 1) as u32;
                }
                assert!(
                    within(x[o], y[o], 1e-12) || (x[o].is_nan() && y[o].is_nan()),
                    "{what}, inputs {r:?}, output {o}: pairs {:?}, envelope {:?}",
                    x[o],
                    y[o]
                );
            }
        }
    }
    assert!(
        paired >= 300 && multi >= 20000,
        "{paired} outputs with pairs, {multi} evaluations with several entries"
    );
}
