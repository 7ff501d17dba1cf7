//! `fzc plan FILE [--format text|json]`

use super::{compile_or_report, out};
use crate::error::{Done, Fail};

pub(super) fn run(file: &str, json: bool, color: bool) -> Done {
    let compiled = compile_or_report(file, color)?;
    if json {
        match serde_json::to_string_pretty(&compiled.plan.to_json()) {
            Ok(s) => out(&format!("{s}\n")),
            Err(e) => {
                errln!("error: cannot write the plan as JSON: {e}");
                return Err(Fail::Input);
            }
        }
    } else {
        out(&compiled.plan.to_string());
    }
    Ok(())
}
