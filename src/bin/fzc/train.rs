//! `fzc train WORLD… [--episodes N] [--seed S] [--config EXP.toml] [--supervisor FILE]
//! [--init Q.json] -o Q.json [--curve CURVE.csv]`.

use std::io::IsTerminal;

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::load::{fits, load_q, load_worlds, supervisor};
use super::{out, read_text, write_set};
use crate::error::{Done, Fail};
use fzc::learn::{self, Config, QTable};
use fzc::sim::{self, Runner, Sim};

pub(super) struct Args<'a> {
    pub worlds: &'a [String],
    pub episodes: Option<u32>,
    pub seed: u64,
    pub config: Option<&'a str>,
    /// In place of the experiment's supervisor (named from the current directory).
    pub supervisor: Option<&'a str>,
    pub init: Option<&'a str>,
    pub output: &'a str,
    pub curve: Option<&'a str>,
    pub color: bool,
}

/// Reads an experiment file, or the defaults. The file's supervisor is named from
/// where the file lies; the result names it from the current directory.
fn load_config(path: Option<&str>) -> Result<Config, Fail> {
    let Some(path) = path else {
        return Ok(Config::default());
    };
    let text = read_text(path)?;
    let mut c = Config::parse(&text).map_err(|e| {
        errln!("{}", e.render(path));
        Fail::Input
    })?;
    c.supervisor = fzc::check::resolve_path(path, &c.supervisor);
    Ok(c)
}

/// The table as written to `path`: its supervisor named from there.
fn saved(q: &QTable, path: &str) -> Vec<u8> {
    let mut q = q.clone();
    q.parameters.supervisor = super::relative_to(path, &q.parameters.supervisor);
    q.to_json().into_bytes()
}

pub(super) fn run(a: Args<'_>) -> Done {
    let mut worlds = Vec::new();
    for path in a.worlds {
        worlds.extend(load_worlds(path)?);
    }
    // One rig drives every world: their robots must be one robot.
    if let Some(other) = worlds.iter().position(|w| w.robot != worlds[0].robot) {
        errln!(
            "error: world `{}` has another robot than `{}`; train learns for one robot",
            worlds[other].name,
            worlds[0].name
        );
        return Err(Fail::Io);
    }
    let world = &worlds[0];
    let mut config = load_config(a.config)?;
    if let Some(path) = a.supervisor {
        config.supervisor = path.to_string();
    }
    let episodes = a.episodes.unwrap_or(config.episodes);
    let (rig, rules) = supervisor(&config.supervisor, world, None, a.color)?;
    let mut q = match a.init {
        Some(path) => {
            let q = load_q(path)?;
            fits(&q, path, &rig, &rules)?;
            if !q.parameters.same_states(&config) {
                errln!(
                    "error: {path} was learned with other states (`states`, `obstacle_split`, `goal_split`, `theta_band` or `path_band`) than the experiment's: its states would mean something else"
                );
                return Err(Fail::Input);
            }
            // From now on the table is learned against these rules.
            QTable { rules, ..q }
        }
        None => QTable::new(
            rig.behaviour_names().map(String::from).collect(),
            config.clone(),
            rules,
        ),
    };
    q.parameters = config.clone();
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(episodes as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} episodes {elapsed}")
                .expect("a valid template"),
        );
        b
    });
    let mut runner = Runner::new(&rig);
    let mut sims: Vec<Sim<'_>> = worlds.iter().map(Sim::new).collect();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(a.seed);
    let curve = learn::train(
        &mut sims,
        &mut runner,
        &mut q,
        &config,
        episodes,
        &mut rng,
        |k| {
            if let Some(b) = &bar {
                b.set_position(k as u64);
            }
        },
    );
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let curve = match curve {
        Ok(c) => c,
        Err(why) => {
            errln!("error: {why}");
            return Err(Fail::Input);
        }
    };
    // The experiment's bounds keep values finite; a table that is not is never written.
    if q.values.iter().flatten().any(|v| !v.is_finite()) {
        errln!(
            "error: the learned values overflowed; nothing written to \"{}\"",
            a.output
        );
        return Err(Fail::Input);
    }
    // The table and its curve as one: never the table of one run beside the curve of
    // another.
    let table = saved(&q, a.output);
    let csv = a.curve.map(|path| (path, learn::curve_csv(&curve)));
    let mut set: Vec<(&str, &[u8])> = vec![(a.output, &table)];
    if let Some((path, text)) = &csv {
        set.push((path, text.as_bytes()));
    }
    if let Err((path, e)) = write_set(&set) {
        errln!("error: cannot write \"{path}\": {e}; nothing of this run was written");
        return Err(Fail::Io);
    }
    let arrived = curve
        .iter()
        .filter(|r| r.outcome == sim::Outcome::Arrived)
        .count();
    let stable = learn::stable_episode(&curve, learn::STABILITY)
        .map(|e| e.to_string())
        .unwrap_or_else(|| "never".into());
    let line = format!(
        "trained {} episodes: {arrived} arrived; stable from episode {stable}\n",
        episodes
    );
    // The table itself may be standard output (`-o -`): then the summary is not.
    if a.output == "-" {
        err!("{line}");
    } else {
        out(&line);
    }
    Ok(())
}
