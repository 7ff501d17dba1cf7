//! The robot world the plans run in: geometry (parry2d), the robot and its infrared
//! groups, worlds from TOML or generators, binding plans to signals, episodes, figures.
//!
//! Architecture Invariant: nothing here does IO or reads the clock; files come in as
//! text through a [`Loader`](crate::check::Loader) or a string, and go out as strings.

pub mod bind;
pub mod episode;
pub mod gen;
pub mod geom;
pub mod memory;
pub mod pilots;
pub mod robot;
pub mod world;

pub use bind::{best, Rig, Runner};
pub use episode::{Act, Episode, Fixed, Outcome, Pilot, Sensed, Sim, Supervised};
pub use robot::Robot;
pub use world::World;

use crate::model::FileKind;
use crate::Compiled;

/// A rig that runs one compiled behaviour file, named `path` in messages.
pub fn behaviour_rig(path: &str, c: Compiled, robot: &Robot) -> Result<Rig, String> {
    if c.plan.kind == FileKind::Supervisor {
        return Err(format!(
            "`{path}` is a supervisor; run it with --supervisor"
        ));
    }
    if c.plan.kind == FileKind::Module {
        return Err(format!(
            "`{path}` is a module: it declares variables for others to `use`, and has no rules to run"
        ));
    }
    let name = c.plan.name.clone();
    Rig::new(vec![(name, c.plan)], None, robot)
}

/// A rig that runs a compiled supervisor file with the behaviours it names.
pub fn supervisor_rig(path: &str, c: Compiled, robot: &Robot) -> Result<Rig, String> {
    if c.plan.kind != FileKind::Supervisor {
        return Err(format!(
            "`{path}` is not a supervisor (it has no `behaviours` block); run a behaviour with --behaviour"
        ));
    }
    let plans = c.behaviour_plans();
    let behaviours = c.plan.behaviours.iter().cloned().zip(plans).collect();
    Rig::new(behaviours, Some(c.plan), robot)
}

/// The random stream of start `start` under `seed`: noise and dropout draws.
pub fn episode_rng(seed: u64, start: usize) -> rand_xoshiro::Xoshiro256PlusPlus {
    use rand::SeedableRng;
    rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(
        seed ^ (start as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15),
    )
}
