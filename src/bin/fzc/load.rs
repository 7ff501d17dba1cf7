//! What several commands load: worlds, supervisors (with the built-in copy of the
//! shipped rules), Q-tables, and whether a table fits a supervisor. Each prints its
//! error and gives the exit code.

use super::{compile_or_report, read_input, read_text};
use crate::error::Fail;
use fzc::learn::qtable::{hash, RuleFile};
use fzc::learn::QTable;
use fzc::sim::{self, Rig, World};

/// Reads and checks a world file (one world, or a generated world's `count`); prints
/// its error and fails otherwise.
pub(super) fn load_worlds(path: &str) -> Result<Vec<World>, Fail> {
    sim::world::file::parse_bytes(read_input(path)?).map_err(|e| {
        errln!("{}", e.render(path));
        Fail::Input
    })
}

/// When `path` (from the current directory) is not on disk but names a shipped rule
/// file (`…/rules/NAME`), the name its built-in copy has (`rules/NAME`).
fn shipped(path: &str) -> Option<String> {
    let path = fzc::check::normalize(path);
    if std::path::Path::new(&path).exists() {
        return None;
    }
    fzc::embedded::RULES
        .iter()
        .map(|(name, _)| format!("rules/{name}"))
        .find(|key| path == *key || path.ends_with(&format!("/{key}")))
}

/// The supervisor `path` bound to `world`'s robot (under `profile` where one is given),
/// and the rule files it read. A path of
/// the shipped rules falls back to their built-in copy when it is not on disk.
pub(super) fn supervisor(
    path: &str,
    world: &sim::World,
    profile: Option<fzc::model::Profile>,
    color: bool,
) -> Result<(Rig, Vec<RuleFile>), Fail> {
    let mut compiled = match shipped(path) {
        None => compile_or_report(path, color)?,
        Some(key) => {
            if key != path {
                errln!("note: {path} is not on disk; using the built-in copy of {key}");
            }
            fzc::compile(&key, &mut fzc::embedded::rules_loader()).map_err(|_| {
                errln!("error: the shipped {key} does not compile");
                Fail::Input
            })?
        }
    };
    if let Some(p) = profile {
        compiled.set_profile(p);
    }
    let rules = compiled
        .sources
        .files()
        .map(|(_, f)| RuleFile {
            path: f.path.clone(),
            hash: hash(&f.text),
        })
        .collect();
    let rig = sim::supervisor_rig(path, compiled, &world.robot).map_err(|why| {
        errln!("error: {why}");
        Fail::Input
    })?;
    Ok((rig, rules))
}

/// Reads a Q-table; a damaged one is a located error. The table names its supervisor
/// from where it lies (version 1: from the current directory); the result names it
/// from the current directory.
pub(super) fn load_q(path: &str) -> Result<QTable, Fail> {
    let text = read_text(path)?;
    let mut q = QTable::parse(&text).map_err(|e| {
        errln!("{}", e.render(path));
        Fail::Input
    })?;
    if q.version >= 2 {
        q.parameters.supervisor = fzc::check::resolve_path(path, &q.parameters.supervisor);
    }
    q.version = fzc::learn::qtable::QTABLE_VERSION;
    Ok(q)
}

/// Checks that `q` decides among `rig`'s behaviours, and warns when it was learned
/// against other rule texts.
pub(super) fn fits(q: &QTable, q_path: &str, rig: &Rig, rules: &[RuleFile]) -> Result<(), Fail> {
    let names: Vec<&str> = rig.behaviour_names().collect();
    if q.decisions != names {
        errln!(
            "error: {q_path}: the table decides among {}, but the supervisor's behaviours are {}",
            q.decisions.join(", "),
            names.join(", ")
        );
        return Err(Fail::Input);
    }
    // Paths differ from where the command runs; the texts are what matters.
    if !q
        .rules
        .iter()
        .map(|r| &r.hash)
        .eq(rules.iter().map(|r| &r.hash))
    {
        errln!("warning: {q_path} was learned against other rules (their texts differ); using it anyway");
    }
    Ok(())
}
