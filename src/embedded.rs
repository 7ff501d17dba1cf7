//! The shipped rules and worlds, built into the binary so that `fzc demo` runs from any
//! directory.

use crate::check::MemoryLoader;

/// The rule files under `rules/`, by file name.
pub const RULES: &[(&str, &str)] = &[
    ("sensors.fz", include_str!("../rules/sensors.fz")),
    ("motion.fz", include_str!("../rules/motion.fz")),
    ("goal.fz", include_str!("../rules/goal.fz")),
    ("avoid.fz", include_str!("../rules/avoid.fz")),
    ("wall.fz", include_str!("../rules/wall.fz")),
    ("emergency.fz", include_str!("../rules/emergency.fz")),
    ("supervisor.fz", include_str!("../rules/supervisor.fz")),
    ("paper/goal.fz", include_str!("../rules/paper/goal.fz")),
    (
        "paper/supervisor.fz",
        include_str!("../rules/paper/supervisor.fz"),
    ),
];

/// The worlds under `examples/worlds/`, by file name.
pub const WORLDS: &[(&str, &str)] = &[
    (
        "fig4_goal.toml",
        include_str!("../examples/worlds/fig4_goal.toml"),
    ),
    (
        "fig5_wall.toml",
        include_str!("../examples/worlds/fig5_wall.toml"),
    ),
    (
        "fig6_utrap.toml",
        include_str!("../examples/worlds/fig6_utrap.toml"),
    ),
    (
        "fig10_crowded.toml",
        include_str!("../examples/worlds/fig10_crowded.toml"),
    ),
];

/// The navigation curriculum under `examples/worlds/curriculum/`, easiest first.
pub const CURRICULUM: &[(&str, &str)] = &[
    (
        "1_open.toml",
        include_str!("../examples/worlds/curriculum/1_open.toml"),
    ),
    (
        "2_crowded.toml",
        include_str!("../examples/worlds/curriculum/2_crowded.toml"),
    ),
    (
        "3_corridor.toml",
        include_str!("../examples/worlds/curriculum/3_corridor.toml"),
    ),
    (
        "4_u_trap.toml",
        include_str!("../examples/worlds/curriculum/4_u_trap.toml"),
    ),
    (
        "5_rooms.toml",
        include_str!("../examples/worlds/curriculum/5_rooms.toml"),
    ),
    (
        "6_maze.toml",
        include_str!("../examples/worlds/curriculum/6_maze.toml"),
    ),
];

/// `examples/experiments/navigate.toml`.
pub const NAVIGATE: &str = include_str!("../examples/experiments/navigate.toml");

/// A loader holding the shipped rules as `rules/NAME`.
pub fn rules_loader() -> MemoryLoader {
    RULES.iter().fold(MemoryLoader::new(), |l, (name, text)| {
        l.with(&format!("rules/{name}"), text)
    })
}

/// The text of a shipped world.
pub fn world(name: &str) -> Option<&'static str> {
    WORLDS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}
