//! `fzc sim WORLD (--behaviour FILE | --supervisor FILE | --q Q.json | --pilot NAME)
//! [--without B]… [--start N] [--seed S] [--out DIR] [--profile NAME]`

use super::{compile_or_report, out, write_atomic};
use crate::error::{Done, Fail};
use fzc::figures::world as figure;
use fzc::sim::{self, episode, Fixed, Pilot, Runner, Sim, Supervised, World};

pub(super) struct Args<'a> {
    pub world: &'a str,
    pub behaviour: Option<&'a str>,
    pub supervisor: Option<&'a str>,
    pub q: Option<&'a str>,
    pub pilot: Option<&'a str>,
    pub without: &'a [String],
    pub start: Option<usize>,
    pub seed: u64,
    pub out_dir: &'a str,
    pub profile: Option<&'a str>,
    pub color: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    Behaviour,
    Supervisor,
    Learned,
    Baseline,
}

pub(super) fn run(a: Args<'_>) -> Done {
    let profile = a.profile.map(super::profile_named).transpose()?;
    let worlds = super::load::load_worlds(a.world)?;
    // The worlds of one file share one robot: the rig binds to the first's.
    let world = &worlds[0];
    let (file, mode) = match (a.behaviour, a.supervisor, a.q, a.pilot) {
        (Some(f), None, None, None) => (f, Mode::Behaviour),
        (None, Some(f), None, None) => (f, Mode::Supervisor),
        (None, None, Some(f), None) => (f, Mode::Learned),
        (None, None, None, Some(p)) => {
            if !sim::pilots::PILOTS.contains(&p) {
                errln!(
                    "error: --pilot {p}: no such baseline; the baselines are {}",
                    sim::pilots::PILOTS.join(", ")
                );
                return Err(Fail::Io);
            }
            (p, Mode::Baseline)
        }
        _ => {
            errln!("error: give one of --behaviour FILE, --supervisor FILE, --q Q.json or --pilot NAME");
            return Err(Fail::Io);
        }
    };
    if matches!(mode, Mode::Behaviour | Mode::Baseline) && !a.without.is_empty() {
        errln!("error: --without takes behaviours out of a supervisor's choice; it needs --supervisor or --q");
        return Err(Fail::Io);
    }
    let mut table: Option<fzc::learn::QTable> = None;
    let rig = match mode {
        Mode::Learned => {
            let q = super::load::load_q(file)?;
            let (rig, rules) =
                super::load::supervisor(&q.parameters.supervisor, world, profile, a.color)?;
            super::load::fits(&q, file, &rig, &rules)?;
            table = Some(q);
            Ok(rig)
        }
        // A baseline drives the robot itself: no plan is bound.
        Mode::Baseline => sim::Rig::new(Vec::new(), None, &world.robot),
        _ => {
            let mut compiled = compile_or_report(file, a.color)?;
            if let Some(p) = profile {
                compiled.set_profile(p);
            }
            if mode == Mode::Supervisor {
                sim::supervisor_rig(file, compiled, &world.robot)
            } else {
                sim::behaviour_rig(file, compiled, &world.robot)
            }
        }
    };
    let rig = match rig {
        Ok(r) => r,
        Err(why) => {
            errln!("error: {why}");
            return Err(Fail::Input);
        }
    };
    let mut allowed = vec![true; rig.behaviour_count()];
    for b in a.without {
        match rig.behaviour_named(b) {
            Some(i) => allowed[i] = false,
            None => {
                let names: Vec<&str> = rig.behaviour_names().collect();
                errln!(
                    "error: --without {b}: `{file}` has no behaviour `{b}`; its behaviours are {}",
                    names.join(", ")
                );
                return Err(Fail::Io);
            }
        }
    }
    if !a.without.is_empty() && !allowed.iter().any(|&a| a) {
        errln!("error: --without took out every behaviour");
        return Err(Fail::Io);
    }
    let map = match &table {
        Some(q) => {
            match fzc::learn::StateMap::new(&rig.signal_names, &q.parameters, q.decisions.len()) {
                Ok(m) => Some(m),
                Err(why) => {
                    errln!("error: {why}");
                    return Err(Fail::Input);
                }
            }
        }
        None => None,
    };
    // The pilot of one world (a baseline is made for its world: A* knows the map).
    let make_pilot = |world: &World| -> Box<dyn Pilot + '_> {
        match (&table, map, mode) {
            (Some(q), Some(map), _) => {
                let mut l =
                    fzc::learn::Learner::new(fzc::learn::Table::Fixed(q), &q.parameters, map);
                l.allowed = allowed.clone();
                Box::new(l)
            }
            (_, _, Mode::Baseline) => sim::pilots::by_name(file, world).expect("a known baseline"),
            (_, _, Mode::Supervisor) => Box::new(Supervised::new(allowed.clone())),
            _ => Box::new(Fixed(0)),
        }
    };
    let mut starts_of = Vec::new();
    for world in &worlds {
        starts_of.push(match a.start {
            Some(n) if n < world.starts.len() => vec![n],
            Some(n) => {
                errln!(
                    "error: --start {n}: the world has {} starts, numbered from 0",
                    world.starts.len()
                );
                return Err(Fail::Io);
            }
            None => (0..world.starts.len()).collect::<Vec<usize>>(),
        });
    }
    // The worlds run in parallel, each on its own runner and pilot; every start has its
    // own random stream, so the bytes do not depend on the threads.
    let runs: Vec<Vec<sim::Episode>> = {
        use rayon::prelude::*;
        worlds
            .par_iter()
            .zip(&starts_of)
            .map(|(world, starts)| {
                let mut runner = Runner::new(&rig);
                let mut pilot = make_pilot(world);
                Sim::new(world).run_starts(starts, &mut runner, pilot.as_mut(), a.seed, true)
            })
            .collect()
    };
    let several = worlds.len() > 1;
    for (world, episodes) in worlds.iter().zip(runs) {
        // Several worlds: a line prefix and a folder of files each.
        let (prefix, dir) = if several {
            (
                format!("{}: ", world.name),
                std::path::Path::new(a.out_dir).join(&world.name),
            )
        } else {
            (String::new(), std::path::PathBuf::from(a.out_dir))
        };
        if let Err(e) = std::fs::create_dir_all(&dir) {
            errln!("error: cannot create \"{}\": {e}", dir.display());
            return Err(Fail::Io);
        }
        for e in &episodes {
            out(&format!("{prefix}{}\n", episode::summary_line(e)));
        }
        for e in &episodes {
            let path = dir.join(format!("start_{}.csv", e.start));
            if let Err(err) = write_atomic(&path.to_string_lossy(), episode::to_csv(e).as_bytes()) {
                errln!("error: cannot write \"{}\": {err}", path.display());
                return Err(Fail::Io);
            }
        }
        let title = format!(
            "{}: {}",
            if world.name.is_empty() {
                a.world
            } else {
                &world.name
            },
            file
        );
        let svg = match figure::draw(&[figure::Panel {
            title,
            world,
            episodes: &episodes,
        }]) {
            Ok(s) => s,
            Err(why) => {
                errln!("error: {why}");
                return Err(Fail::Input);
            }
        };
        let path = dir.join("world.svg");
        if let Err(err) = write_atomic(&path.to_string_lossy(), svg.as_bytes()) {
            errln!("error: cannot write \"{}\": {err}", path.display());
            return Err(Fail::Io);
        }
    }
    Ok(())
}
