//! The shipped rules: clean, and goal.fz is exactly Table 1 of the paper.

use fzc::model::{Conclusion, Condition, VarRef};

use crate::support::{check, fz_files, rendered};

#[test]
fn every_shipped_rule_file_is_clean() {
    let files = fz_files("rules");
    for expected in [
        "sensors",
        "motion",
        "goal",
        "avoid",
        "wall",
        "emergency",
        "supervisor",
    ] {
        assert!(
            files.contains(&format!("rules/{expected}.fz")),
            "rules/{expected}.fz is missing"
        );
    }
    for f in files {
        let c = check(&f);
        assert!(c.diagnostics.is_empty(), "{f}:\n{}", rendered(&c));
    }
}

/// Table 1: (distance, θ-error) => (steering, velocity), all 15 rows.
const TABLE_1: &[(&str, &str, &str, &str)] = &[
    ("small", "Z", "F", "P"),
    ("small", "SN", "RF", "SP"),
    ("small", "N", "R", "SP"),
    ("small", "SP", "FL", "SP"),
    ("small", "P", "L", "SP"),
    ("big", "Z", "F", "P"),
    ("big", "SN", "RF", "SP"),
    ("big", "N", "R", "SP"),
    ("big", "SP", "FL", "SP"),
    ("big", "P", "L", "SP"),
    ("near", "Z", "F", "Z"),
    ("near", "SN", "RF", "Z"),
    ("near", "N", "R", "Z"),
    ("near", "SP", "FL", "Z"),
    ("near", "P", "L", "Z"),
];

#[test]
fn goal_reaching_is_table_1() {
    let c = check("rules/goal.fz");
    let m = c.model.expect("goal.fz checks");
    assert_eq!(m.name, "goal_reaching");
    let names: Vec<&str> = m.inputs.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["distance", "path_error"]);
    let outs: Vec<&str> = m.outputs.iter().map(|o| o.var.name.as_str()).collect();
    assert_eq!(outs, ["steering", "velocity", "speed_limit"]);
    let mut found = Vec::new();
    // The first block is the table; the second, the speed limit.
    assert_eq!(m.blocks.len(), 2);
    for rule in &m.blocks[0].rules {
        let Condition::And(a, b) = &rule.condition else {
            panic!("a Table 1 rule tests two inputs: {:?}", rule.condition)
        };
        let term = |c: &Condition| match c {
            Condition::Prop {
                var: VarRef::Input(i),
                hedges,
                term: Some(t),
            } if hedges.is_empty() => m.input(*i).term(*t).name.clone(),
            other => panic!("unexpected proposition {other:?}"),
        };
        let out = |k: usize| match &rule.conclusions[k] {
            Conclusion::Term {
                output,
                term,
                hedges,
            } if hedges.is_empty() => m.output(*output).var.term(*term).name.clone(),
            other => panic!("unexpected conclusion {other:?}"),
        };
        assert_eq!(rule.weight, 1.0);
        found.push((term(a), term(b), out(0), out(1)));
    }
    let expected: Vec<(String, String, String, String)> = TABLE_1
        .iter()
        .map(|(a, b, c, d)| (a.to_string(), b.to_string(), c.to_string(), d.to_string()))
        .collect();
    assert_eq!(found, expected);
}

#[test]
fn the_supervisor_names_the_four_behaviours() {
    let c = check("rules/supervisor.fz");
    let m = c.model.expect("supervisor.fz checks");
    let names: Vec<(&str, &str)> = m
        .behaviours
        .iter()
        .map(|b| (b.name.as_str(), b.path.rsplit('/').next().unwrap()))
        .collect();
    assert_eq!(
        names,
        [
            ("goal_reaching", "goal.fz"),
            ("obstacle_avoidance", "avoid.fz"),
            ("wall_following", "wall.fz"),
            ("emergency", "emergency.fz")
        ]
    );
    for b in &m.behaviours {
        assert_eq!(b.model.name, b.name);
        for out in ["steering", "velocity"] {
            assert!(
                b.model.output_named(out).is_some(),
                "{} lacks {out}",
                b.name
            );
        }
    }
}

/// Evaluated, goal.fz behaves as Table 1 says: it turns toward the goal (right for a
/// negative θ-error), goes fast when aligned and far, slower when turning, and stops
/// near the goal.
#[test]
fn goal_reaching_behaves_as_table_1() {
    let c = check("rules/goal.fz");
    let plan = fzc::plan::Plan::lower(c.model.as_ref().unwrap(), &c.sources);
    let mut e = fzc::eval::Evaluator::new(&plan);
    let mut at = |d: f64, t: f64| {
        let v = e.eval(&[d, t]);
        (v[0], v[1])
    };
    for d in [0.8, 2.0, 4.5] {
        let (s, v) = at(d, 0.0);
        assert!(
            s.abs() < 1e-9 && v > 0.35,
            "aligned at {d} m: F and P, got {s}, {v}"
        );
        let (s, v) = at(d, -120.0);
        assert!(
            s < -30.0 && (0.15..0.25).contains(&v),
            "goal far right: R and SP, got {s}, {v}"
        );
        let (s, _) = at(d, -20.0);
        assert!(
            (-20.0..-10.0).contains(&s),
            "goal a little right: RF, got {s}"
        );
        let (s, _) = at(d, 20.0);
        assert!((10.0..20.0).contains(&s), "goal a little left: FL, got {s}");
        let (s, _) = at(d, 120.0);
        assert!(s > 30.0, "goal far left: L, got {s}");
    }
    // The speed limit: on the spot while the path lies far to a side, free otherwise.
    let mut limit = |d: f64, t: f64| e.eval(&[d, t])[2];
    for d in [0.8, 2.0] {
        assert!(limit(d, 120.0) < 0.05 && limit(d, -120.0) < 0.05);
        assert!(limit(d, 0.0) > 0.35 && limit(d, 20.0) > 0.35);
    }
    let mut at = |d: f64, t: f64| {
        let v = e.eval(&[d, t]);
        (v[0], v[1])
    };
    // Near the goal the speed is Z whatever the bearing; steering still turns.
    for t in [-120.0, -20.0, 0.0, 20.0, 120.0] {
        let (s, v) = at(0.1, t);
        assert!(v < 0.05, "near: Z, got {v}");
        assert!(
            s * t >= 0.0,
            "near: still turns toward the goal, got {s} for {t}"
        );
    }
    // Mirror symmetry: the rule base treats left and right alike.
    for d in [0.2, 0.7, 3.0] {
        for t in [5.0, 17.0, 44.0, 100.0] {
            let (l, vl) = at(d, t);
            let (r, vr) = at(d, -t);
            assert!(
                (l + r).abs() < 1e-9 && (vl - vr).abs() < 1e-12,
                "{d} m, ±{t}°: {l} vs {r}"
            );
        }
    }
}

/// Exact centroids of goal reaching, one entry or several, against the same sets sampled
/// at 200,000 points (piecewise-linear sets, so the midpoint rule is off by far less
/// than the tolerance of 1e-10 of the range).
#[test]
fn goal_reaching_exact_centroids_match_fine_sampling() {
    let c = check("rules/goal.fz");
    let model = c.model.as_ref().unwrap();
    let exact = fzc::plan::Plan::lower(model, &c.sources);
    let mut sampled_model = model.clone();
    for o in &mut sampled_model.outputs {
        o.defuzzifier = Some(fzc::model::Defuzzifier::Centroid {
            resolution: Some(200_000),
        });
    }
    let sampled = fzc::plan::Plan::lower(&sampled_model, &c.sources);
    let (mut a, mut b) = (
        fzc::eval::Evaluator::new(&exact),
        fzc::eval::Evaluator::new(&sampled),
    );
    let (mut single, mut several) = (0, 0);
    for i in 0..40 {
        let row = [0.05 + 0.04 * i as f64, -170.0 + 8.5 * i as f64];
        let (x, y) = (a.eval(&row).to_vec(), b.eval(&row).to_vec());
        for o in 0..x.len() {
            let range = exact.outputs()[o].var.hi - exact.outputs()[o].var.lo;
            assert!(
                (x[o] - y[o]).abs() <= 1e-10 * range,
                "at {row:?}, {}: exact {}, sampled {}",
                exact.outputs()[o].var.name,
                x[o],
                y[o]
            );
            match a.activated(o).len() {
                1 => single += 1,
                _ => several += 1,
            }
        }
    }
    assert!(
        single >= 10 && several >= 10,
        "{single} single, {several} several"
    );
}

/// A chain of 256 `use`d files is checked whole; one file more is E003 at the `use`
/// that would add it, never a false error somewhere down the chain.
#[test]
fn use_chains_are_checked_to_their_documented_depth() {
    let dir = crate::support::scratch_dir("chain");
    let n = 300;
    for i in 0..n {
        let next = if i + 1 < n {
            format!("use \"m{}.fz\"\n", i + 1)
        } else {
            String::new()
        };
        let text =
            format!("module m{i}\n{next}input x{i}: 0 .. 1 {{\n    a = triangle(0, 0.5, 1)\n}}\n");
        std::fs::write(dir.join(format!("m{i}.fz")), text).unwrap();
    }
    let check =
        |i: usize| crate::support::fzc(&["check", &dir.join(format!("m{i}.fz")).to_string_lossy()]);
    let o = check(n - 256);
    assert_eq!(
        crate::support::code(&o),
        0,
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = check(n - 257);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(crate::support::code(&o), 1);
    assert!(
        err.contains("error[E003]") && err.contains("more than 256 files"),
        "{err}"
    );
    assert!(err.contains(&format!("m{}.fz:2:5", n - 2)), "{err}");
    assert_eq!(err.matches("error[").count(), 1, "{err}");
}
