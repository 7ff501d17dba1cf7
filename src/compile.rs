//! The library's front door: check and plan a file in one call.
//!
//! The crate's documentation (`lib.rs`) shows it compile a file and evaluate it.

use crate::check::{check_file, Checked, Loader};
use crate::plan::Plan;

/// A file that checked, and its plan.
#[derive(Debug)]
pub struct Compiled {
    pub plan: Plan,
    /// The Model (always present here), the warnings, and the sources read.
    pub checked: Checked,
}

/// Why a file did not compile.
#[derive(Debug)]
pub enum Failure {
    /// The file itself could not be read.
    Unreadable(String),
    /// The file has errors; the diagnostics say which.
    Invalid(Box<Checked>),
}

/// Checks `path` (and what it names) and lowers it to a plan.
pub fn compile(path: &str, loader: &mut dyn Loader) -> Result<Compiled, Failure> {
    let checked = check_file(path, loader).map_err(Failure::Unreadable)?;
    match &checked.model {
        Some(model) => {
            let plan = Plan::lower(model, &checked.sources);
            Ok(Compiled { plan, checked })
        }
        None => Err(Failure::Invalid(Box::new(checked))),
    }
}

impl Compiled {
    /// Evaluates the file under `profile` instead of its own: its model and every
    /// behaviour's take the profile, and the plan is lowered again.
    pub fn set_profile(&mut self, profile: crate::model::Profile) {
        fn set(model: &mut crate::model::Model, profile: crate::model::Profile) {
            model.profile = profile;
            for b in &mut model.behaviours {
                set(&mut b.model, profile);
            }
        }
        if let Some(model) = self.checked.model.as_mut() {
            set(model, profile);
            self.plan = Plan::lower(model, &self.checked.sources);
        }
    }

    /// The plans of a supervisor's behaviours, in the order of its `behaviours` block.
    pub fn behaviour_plans(&self) -> Vec<Plan> {
        let model = self
            .checked
            .model
            .as_ref()
            .expect("a compiled file has its model");
        model
            .behaviours
            .iter()
            .map(|b| Plan::lower(&b.model, &self.checked.sources))
            .collect()
    }
}
