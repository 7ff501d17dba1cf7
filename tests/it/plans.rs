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
    assert_eq!(rules, p.rules().len());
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
