//! The plan of every shipped rule file and of every `ok` fixture, as its numbered
//! listing (insta snapshots), checked by `Plan::validate`, and the JSON of `fzc plan
//! --format json`.

use fzc::plan::Plan;

use crate::support::{check, fz_files};

fn plan(path: &str) -> Option<Plan> {
    let c = check(path);
    let m = c.model.as_ref().unwrap_or_else(|| panic!("{path} checks"));
    (m.kind != fzc::model::FileKind::Module).then(|| Plan::lower(m, &c.sources))
}

#[test]
fn plans_of_the_shipped_rules() {
    for f in fz_files("rules") {
        let Some(p) = plan(&f) else { continue };
        assert_eq!(p.validate(), Ok(()), "{f}");
        let name = f
            .trim_start_matches("rules/")
            .trim_end_matches(".fz")
            .to_string();
        insta::assert_snapshot!(format!("rules__{name}"), p.to_string());
    }
}

#[test]
fn plans_of_the_ok_fixtures() {
    insta::glob!("../data/check/ok", "*.{fz,fis,fcl}", |path| {
        let rel = crate::support::relative(path);
        let Some(p) = plan(&rel) else { return };
        assert_eq!(p.validate(), Ok(()), "{rel}");
        insta::assert_snapshot!(p.to_string());
    });
}

#[test]
fn plan_json_is_its_documented_shape() {
    // A supervisor: behaviours as conclusions, weights, a function term, units.
    let p = plan("tests/data/check/ok/supervisor.fz").unwrap();
    let json = serde_json::to_string_pretty(&p.to_json()).unwrap();
    insta::assert_snapshot!("json__supervisor", json);
    // A behaviour: every rule of the listing, outputs with their terms.
    let p = plan("rules/goal.fz").unwrap();
    let v: serde_json::Value = serde_json::to_value(p.to_json()).unwrap();
    assert_eq!(v["format"], 1);
    assert_eq!(v["name"], "goal_reaching");
    let rules: usize = v["blocks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["rules"].as_array().unwrap().len())
        .sum();
    // Table 1's 15 rules and the speed limit's 2.
    assert_eq!(rules, p.rules.len());
    assert_eq!(rules, 17);
    assert_eq!(v["inputs"][0]["name"], "distance");
    assert_eq!(v["inputs"][0]["unit"], "m");
    let first = &v["blocks"][0]["rules"][0]["conclusions"][0];
    assert_eq!(first["output"], "steering");
    assert!(first["term"].as_str().is_some_and(|t| !t.contains('.')));
    // NaN, the default of an output without one, is null.
    assert!(v["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .any(|o| o["default"].is_null()));
}

#[test]
fn validate_refuses_a_read_before_write() {
    let mut p = plan("rules/goal.fz").unwrap();
    // Make the first rule read a slot only a later op writes.
    let later = p.ops.last().unwrap().out();
    if let fzc::plan::Op::And { a, .. } = &mut p.ops[0] {
        *a = later;
    }
    assert!(p.validate().is_err());
}

#[test]
fn validate_refuses_lanes_that_are_not_the_prelude() {
    let p = plan("rules/goal.fz").unwrap();
    assert!(!p.prelude_lanes.is_empty());
    // A lane whose parameter is not its term's.
    let mut q = p.clone();
    q.prelude_lanes[0].params[1][0] += 0.5;
    assert!(q.validate().is_err());
    // A prelude op neither in a lane nor in the rest.
    let mut q = p.clone();
    q.prelude_lanes.pop();
    assert!(q.validate().is_err());
    // An op in the rest as well as in a lane.
    let mut q = p.clone();
    q.prelude_rest.push(0);
    assert!(q.validate().is_err());
    // A group whose four slots are not consecutive (a lane's store would miss its op).
    let mut q = p.clone();
    q.prelude_lanes[0].out.swap(0, 1);
    assert!(q.validate().is_err());
    // Padding that writes a slot an op writes, or is not the group's last lane.
    let short = p
        .prelude_lanes
        .iter()
        .position(|l| l.len < 4)
        .expect("a short group");
    let mut q = p.clone();
    q.prelude_lanes[short].len += 1;
    assert!(q.validate().is_err());
    let mut q = p.clone();
    let l = &mut q.prelude_lanes[short];
    l.params[0][3] += 1.0;
    assert!(q.validate().is_err());
    assert_eq!(p.validate(), Ok(()));
}

#[test]
fn validate_refuses_term_pairs_out_of_range() {
    let p = plan("rules/goal.fz").unwrap();
    let pairs = p.outputs[0]
        .pairs
        .expect("goal.fz's steering has an exact closed form");
    assert_eq!(p.validate(), Ok(()));
    // Unclipped moments for one term fewer than the output has.
    let mut q = p.clone();
    q.outputs[0].pairs = Some(fzc::plan::TermPairs {
        unclipped: (pairs.unclipped.0, pairs.unclipped.1 - 1),
        ..pairs
    });
    assert!(q.validate().is_err());
    // Past the end of the table.
    let mut q = p.clone();
    q.term_unclipped.truncate(pairs.unclipped.1 as usize - 1);
    assert!(q.validate().is_err());
    // A pair of three terms.
    let mut q = p.clone();
    q.term_pairs[pairs.pairs.0 as usize].mask |= 1 << 4;
    assert!(q.validate().is_err());
}
