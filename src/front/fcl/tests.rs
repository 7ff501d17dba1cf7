//! The FCL reader's statements, keywords, conclusions, universes and names.

use super::*;

#[test]
fn a_rule_goes_on_over_lines_to_the_next_statement() {
    let text = "RULEBLOCK b\nAND : MIN;\nRULE 1 : IF x IS a\n   AND y IS b\n THEN z IS c;\nRULE 2 : IF x IS b THEN z IS d\nrange IS low\nEND_RULEBLOCK\n";
    let st: Vec<&str> = statements(text).iter().map(|t| t.text).collect();
    assert_eq!(
        st,
        [
            "RULEBLOCK b",
            "AND : MIN;",
            "RULE 1 : IF x IS a\n   AND y IS b\n THEN z IS c;",
            // fuzzylite's rules end at the line; a variable named `range` goes on.
            "RULE 2 : IF x IS b THEN z IS d\nrange IS low",
            "END_RULEBLOCK",
        ]
    );
    // Every statement is the text at its offset.
    for t in statements(text) {
        assert_eq!(&text[t.at..t.at + t.text.len()], t.text);
    }
}

#[test]
fn keywords_are_lowered_where_they_stand_as_words() {
    let r = "IF NOT(x IS a)\tOR y IS NOTE THEN z IS é";
    let l = lower_keywords(r);
    assert_eq!(l, "if not(x is a) or y is NOTE then z is é");
    assert_eq!(l.len(), r.len());
}

#[test]
fn conclusions_apart_by_commas_keep_the_rule_s_length() {
    let r = "if x is a then\ny is b, zé is c with 0.5";
    let v = conclusions_apart(r);
    let first = "if x is a then\ny is b";
    assert_eq!(
        v,
        [
            format!("{first}{}", " ".repeat(r.len() - first.len())),
            "if x is a then\n        zé is c with 0.5".to_string(),
        ]
    );
    assert!(v.iter().all(|s| s.len() == r.len()));
    assert_eq!(
        conclusions_apart("if x is f(a, b) then y is c"),
        ["if x is f(a, b) then y is c"]
    );
    assert_eq!(
        conclusions_apart("if x is a then y is b"),
        ["if x is a then y is b"]
    );
}

#[test]
fn universes_from_the_terms_are_jfuzzylogic_s() {
    let text = "FUNCTION_BLOCK f\nVAR_INPUT\n x : REAL;\n y : REAL;\nEND_VAR\nVAR_OUTPUT\n z : REAL;\nEND_VAR\nFUZZIFY x\n TERM a := GAUSS 5 1;\n TERM b := TRIAN 2 3 12;\nEND_FUZZIFY\nFUZZIFY y\n TERM c := COSINE 2 10;\n TERM d := SIGM 2 10;\nEND_FUZZIFY\nDEFUZZIFY z\n TERM e := 4;\n TERM f := 6;\n METHOD : COGS;\nEND_DEFUZZIFY\nRULEBLOCK r\n RULE 1 : IF x IS a AND y IS c THEN z IS e;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    let f = parse(FileId(0), text).expect("it reads");
    let bounds: Vec<(f64, f64)> = f
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Variable(v) => match (&v.universe.lo.kind, &v.universe.hi.kind) {
                (ExprKind::Number(a), ExprKind::Number(b)) => Some((*a, *b)),
                _ => None,
            },
            _ => None,
        })
        .collect();
    // x: the Gaussian's 5 ± 4 and the triangle's 2 .. 12; y: the cosine's 10 ± 2
    // and the sigmoid's 10 ± 9/2; z: the constants.
    assert_eq!(bounds, [(1.0, 12.0), (5.5, 14.5), (4.0, 6.0)]);
    assert_eq!(f.warnings.len(), 3);
    assert!(f.warnings.iter().all(|d| d.code == Code::EstimatedUniverse));
}
