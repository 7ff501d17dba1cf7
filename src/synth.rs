//! Synthetic engines for benchmarks and scale tests: `k` inputs with `n` terms each and a
//! complete table of `n^k` rows, as `.fz` text.

use std::fmt::Write;

/// An engine with inputs `x1..xk` and one output `y`, each over `0 .. 1` with `n` evenly
/// spaced triangular terms `t0..t{n-1}`, and one table row per combination of input
/// terms. Row `(i1, .., ik)` concludes `y is t((i1 + .. + ik) mod n)`.
pub fn table_engine(k: usize, n: usize) -> String {
    assert!(
        k >= 1 && n >= 2,
        "a table engine needs an input and two terms"
    );
    let mut s = String::new();
    let _ = writeln!(s, "engine table_{k}x{n}\n");
    let names: Vec<String> = (1..=k).map(|i| format!("x{i}")).collect();
    let _ = writeln!(s, "input {}: 0 .. 1 {{", names.join(", "));
    terms(&mut s, n);
    s.push_str("}\n\noutput y: 0 .. 1 {\n");
    terms(&mut s, n);
    let _ = writeln!(s, "}}\n\nrules {{\n    table {} => y {{", names.join(", "));
    let mut combo = vec![0usize; k];
    loop {
        s.push_str("        ");
        for c in &combo {
            let _ = write!(s, "t{c} ");
        }
        let _ = writeln!(s, "=> t{}", combo.iter().sum::<usize>() % n);
        let mut i = k;
        loop {
            if i == 0 {
                s.push_str("    }\n}\n");
                return s;
            }
            i -= 1;
            combo[i] += 1;
            if combo[i] < n {
                break;
            }
            combo[i] = 0;
        }
    }
}

fn terms(s: &mut String, n: usize) {
    let step = 1.0 / (n - 1) as f64;
    for i in 0..n {
        let c = i as f64 * step;
        let a = (c - step).max(0.0);
        let b = (c + step).min(1.0);
        let _ = writeln!(s, "    t{i} = triangle({a}, {c}, {b})");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{check_text, MemoryLoader};

    #[test]
    fn generated_tables_are_complete_and_clean() {
        for (k, n) in [(1, 2), (2, 5), (3, 5), (4, 3)] {
            let text = table_engine(k, n);
            let c = check_text("t.fz", &text, &mut MemoryLoader::new());
            assert!(c.diagnostics.is_empty(), "{k}x{n}: {:?}", c.diagnostics);
            assert_eq!(c.model.unwrap().rule_count(), n.pow(k as u32));
        }
    }
}
