//! `Evaluator::eval_rows`: many rows on any number of threads give the numbers of one
//! thread, row for row and bit for bit, and leave the evaluator as after the last row.

use fzc::eval::Evaluator;

use crate::emit::{random_cases, rows_for, shipped_cases, table_cases, Case};

/// Enough rows that four threads take a part each.
const ROWS: usize = 17_000;

fn bits(v: &[f64]) -> Vec<u64> {
    // NaN is NaN, whatever its payload.
    v.iter()
        .map(|x| if x.is_nan() { u64::MAX } else { x.to_bits() })
        .collect()
}

#[test]
fn rows_on_four_threads_are_rows_on_one() {
    let mut cases: Vec<Case> = shipped_cases();
    cases.extend(table_cases());
    cases.extend(random_cases(24));
    let (mut split, mut stateful) = (0, 0);
    for (k, case) in cases.iter().enumerate() {
        let plan = &case.plan;
        let rows: Vec<f64> = rows_for(plan, ROWS, k as u64).concat();
        let width = plan.outputs().len() + plan.behaviours().len();
        let run = |threads: usize| {
            let mut e = Evaluator::new(plan);
            let mut out = vec![0.0; ROWS * width];
            e.eval_rows(&rows, &mut out, true, threads);
            (out, e.values().to_vec(), e.strengths().to_vec())
        };
        let (one, four) = (run(1), run(4));
        assert_eq!(
            bits(&one.0),
            bits(&four.0),
            "{}: the rows differ",
            case.name
        );
        assert_eq!(
            bits(&one.1),
            bits(&four.1),
            "{}: the last values",
            case.name
        );
        assert_eq!(
            bits(&one.2),
            bits(&four.2),
            "{}: the last strengths",
            case.name
        );
        // And one thread is `eval` row by row.
        let mut e = Evaluator::new(plan);
        for (r, row) in rows
            .chunks(plan.inputs().len().max(1))
            .enumerate()
            .take(500)
        {
            let got = &one.0[r * width..r * width + plan.outputs().len()];
            assert_eq!(bits(e.eval(row)), bits(got), "{}: row {r}", case.name);
        }
        if plan.analysis().stateful {
            stateful += 1;
        } else {
            split += 1;
        }
    }
    // No rows: nothing written, on any thread count.
    let plan = &cases[0].plan;
    Evaluator::new(plan).eval_rows(&[], &mut [], true, 4);
    // Both kinds were tried: plans split over threads, and plans kept on one.
    assert!(
        split > 20 && stateful > 0,
        "{split} split, {stateful} stateful"
    );
}
