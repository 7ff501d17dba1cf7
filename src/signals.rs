//! The robot signals a behaviour's or supervisor's inputs bind to, by name (the command
//! line contract): what each measures and the unit the simulator provides it in.

use crate::units::Unit;

/// Signals other than `prev_<output>`, with the unit the robot reports them in.
pub(crate) const SIGNALS: &[(&str, Unit)] = &[
    ("distance", Unit::M),
    ("theta_error", Unit::Deg),
    ("path_error", Unit::Deg),
    ("FL", Unit::M),
    ("FR", Unit::M),
    ("LU", Unit::M),
    ("RU", Unit::M),
    ("LD", Unit::M),
    ("RD", Unit::M),
];

/// The outputs a behaviour drives the robot with: the heading change and the speed.
pub(crate) const STEERING: &str = "steering";
pub(crate) const VELOCITY: &str = "velocity";
/// The optional output of a behaviour that caps its own `velocity`, m/s.
pub(crate) const SPEED_LIMIT: &str = "speed_limit";

/// The prefix of memory signals: `prev_steering` is the previous step's `steering`.
pub(crate) const PREV_PREFIX: &str = "prev_";

/// The unit the simulator provides signal `name` in, if it is a fixed signal.
pub(crate) fn signal_unit(name: &str) -> Option<Unit> {
    SIGNALS.iter().find(|(n, _)| *n == name).map(|(_, u)| *u)
}
