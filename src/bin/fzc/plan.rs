//! `fzc plan FILE [--format text|json]`

use super::{compile_or_report, out};

pub(super) fn run(file: &str, json: bool, color: bool) -> u8 {
    let compiled = match compile_or_report(file, color) {
        Ok(c) => c,
        Err(code) => return code,
    };
    if json {
        match serde_json::to_string_pretty(&compiled.plan) {
            Ok(s) => out(&format!("{s}\n")),
            Err(e) => {
                errln!("error: cannot write the plan as JSON: {e}");
                return 1;
            }
        }
    } else {
        out(&compiled.plan.to_string());
    }
    0
}
