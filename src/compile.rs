//! The library's front door: check and plan a file in one call.
//!
//! The crate's documentation (`lib.rs`) shows it compile a file and evaluate it.

use crate::check::{check_file, Checked, Loader};
use crate::diag::Diagnostic;
use crate::model::{Model, Profile};
use crate::plan::Plan;
use crate::source::SourceMap;

/// A file that checked: its Model, its plan, its warnings and the sources read.
#[derive(Debug)]
pub struct Compiled {
    pub plan: Plan,
    pub model: Model,
    /// The file's diagnostics: warnings only, since it compiled.
    pub diagnostics: Vec<Diagnostic>,
    /// Every file read: the file and those it names, which diagnostics point into.
    pub sources: SourceMap,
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
    let Checked {
        model,
        diagnostics,
        sources,
    } = checked;
    match model {
        Some(model) => Ok(Compiled {
            plan: Plan::lower(&model, &sources),
            model,
            diagnostics,
            sources,
        }),
        None => Err(Failure::Invalid(Box::new(Checked {
            model: None,
            diagnostics,
            sources,
        }))),
    }
}

impl Compiled {
    /// Evaluates the file under `profile` instead of its own: its model and every
    /// behaviour's take the profile, and the plan is lowered again.
    pub fn set_profile(&mut self, profile: Profile) {
        fn set(model: &mut Model, profile: Profile) {
            model.profile = profile;
            for b in &mut model.behaviours {
                set(&mut b.model, profile);
            }
        }
        set(&mut self.model, profile);
        self.plan = Plan::lower(&self.model, &self.sources);
    }

    /// The plan of the file under `profile` instead of its own, this file's left as
    /// it is.
    pub fn plan_under(&self, profile: Profile) -> Plan {
        let mut model = self.model.clone();
        model.profile = profile;
        Plan::lower(&model, &self.sources)
    }

    /// The plans of a supervisor's behaviours, in the order of its `behaviours` block.
    pub(crate) fn behaviour_plans(&self) -> Vec<Plan> {
        self.model
            .behaviours
            .iter()
            .map(|b| Plan::lower(&b.model, &self.sources))
            .collect()
    }
}
