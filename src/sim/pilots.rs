//! Baseline controllers the fuzzy coordinators are measured against, as pilots in the
//! same simulator, with the same robot and, but for A*, the same 15 rays:
//!
//! - [`Bug2`] (Lumelsky and Stepanov, 1987): go along the line from the start to the
//!   goal; when blocked, follow the obstacle's boundary (on the right) until the line is
//!   met again nearer the goal than where the obstacle was hit, with the way to the goal
//!   free. Odometry gives the pose, exact in this simulator.
//! - [`Vfh`], in the manner of VFH+ (Ulrich and Borenstein, 1998): each step, the
//!   directions whose rays see free space wide enough for the robot are candidates; the
//!   one nearest the goal's bearing (and the last choice) is steered for, at a speed
//!   limited by the clearance ahead.
//! - [`Astar`]: A* over the whole world's map, known in advance, and pure pursuit of the
//!   path. Not sensor-based: an upper bound.
//!
//! They drive the robot directly; no behaviour runs, and the runner they are handed is
//! not used.

use nalgebra::Point2;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::bind::Runner;
use super::episode::{Act, Pilot, Sensed};
use super::memory::Memory;
use super::robot::{wrap_deg, Robot, DT};
use super::world::World;

/// The names `fzc sim --pilot` takes.
pub const PILOTS: &[&str] = &["bug2", "vfh", "astar"];

/// The pilot named `name` for `world`.
pub fn by_name(name: &str, world: &World) -> Option<Box<dyn Pilot>> {
    match name {
        "bug2" => Some(Box::new(Bug2::new(world))),
        "vfh" => Some(Box::new(Vfh::new(world))),
        "astar" => Some(Box::new(Astar::new(world))),
        _ => None,
    }
}

/// A command turning toward `error` degrees at up to `speed`, slower the further off.
fn pursue(robot: &Robot, error: f64, speed: f64) -> (f64, f64) {
    let max_turn = robot.max_turn_rate * DT;
    let steering = error.clamp(-max_turn, max_turn);
    let along = error.to_radians().cos().max(0.0);
    // Turn on the spot while the target lies well to a side.
    let velocity = if error.abs() > 60.0 {
        0.0
    } else {
        speed * along
    };
    (steering, velocity)
}

fn act(label: usize, (steering, velocity): (f64, f64)) -> Act {
    Act {
        choice: label,
        steering,
        velocity,
    }
}

/// The nearest reading of the rays whose bearings lie within `half` degrees of
/// `centre` (either side of ±180 alike).
fn nearest(robot: &Robot, rays: &[f64], centre: f64, half: f64) -> f64 {
    robot
        .rays
        .iter()
        .zip(rays)
        .filter(|(b, _)| wrap_deg(*b - centre).abs() <= half)
        .map(|(_, &r)| r)
        .fold(robot.range.1, f64::min)
}

/// Closer than this to the body edge at a front or side ray, a baseline turns away
/// before anything else (on the spot, or edging forward where the front is open), m.
const TOO_CLOSE: f64 = 0.12;

/// Where something is too close ahead or at a side: turn on the spot away from it.
fn too_close(robot: &Robot, rays: &[f64]) -> Option<(f64, f64)> {
    let (left, right) = (
        nearest(robot, rays, 45.0, 45.0),
        nearest(robot, rays, -45.0, 45.0),
    );
    if left.min(right) >= TOO_CLOSE {
        return None;
    }
    let turn = robot.max_turn_rate * DT;
    // Edge away where the way ahead is open, so that turning is not all it does.
    let ahead = nearest(robot, rays, 0.0, 30.0);
    let speed = if ahead > 0.3 { 0.1 } else { 0.0 };
    Some((if left < right { -turn } else { turn }, speed))
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    /// Along the line to the goal.
    Line,
    /// Along an obstacle's boundary, kept on the right; the goal distance where it was hit.
    Boundary { hit: f64 },
}

/// Bug2 with the 15 rays and odometry.
pub(crate) struct Bug2 {
    robot: Robot,
    goal: Point2<f64>,
    start: Option<Point2<f64>>,
    mode: Mode,
    /// Steps in the current boundary walk: the leave test waits until the robot has left
    /// the hit point.
    walked: u32,
}

/// How close ahead an obstacle blocks the way, m from the body edge.
const BLOCKED: f64 = 0.3;
/// The distance from the body edge at which the boundary is followed, m.
const FOLLOW: f64 = 0.25;

impl Bug2 {
    pub fn new(world: &World) -> Bug2 {
        Bug2 {
            robot: world.robot.clone(),
            goal: world.goal,
            start: None,
            mode: Mode::Line,
            walked: 0,
        }
    }

    /// The distance from `p` to the line through the start and the goal.
    fn off_line(&self, p: &Point2<f64>) -> f64 {
        let Some(a) = self.start else { return 0.0 };
        let d = self.goal - a;
        if d.norm() == 0.0 {
            return (p - a).norm();
        }
        let v = p - a;
        (d.x * v.y - d.y * v.x).abs() / d.norm()
    }
}

impl Pilot for Bug2 {
    fn labels(&self, _: &super::bind::Rig) -> Vec<String> {
        vec!["bug2".into()]
    }

    fn begin(&mut self) {
        self.start = None;
        self.mode = Mode::Line;
        self.walked = 0;
    }

    fn act(&mut self, _: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let p = s.state.position;
        self.start.get_or_insert(p);
        let r = &self.robot;
        if let Some(c) = too_close(r, &s.rays) {
            return act(0, c);
        }
        let front = nearest(r, &s.rays, 0.0, 35.0);
        let goal_error = s.theta_error();
        let top = r.max_speed * 0.8;
        if let Mode::Boundary { hit } = self.mode {
            self.walked += 1;
            let toward_goal = nearest(r, &s.rays, goal_error, 35.0);
            let leave = self.walked > 20
                && self.off_line(&p) < 0.1
                && s.distance() < hit - 0.1
                && toward_goal > 2.0 * BLOCKED;
            if leave {
                self.mode = Mode::Line;
            }
        }
        match self.mode {
            Mode::Line => {
                if front < BLOCKED {
                    self.mode = Mode::Boundary { hit: s.distance() };
                    self.walked = 0;
                    return act(0, (r.max_turn_rate * DT, 0.0));
                }
                act(0, pursue(r, goal_error, top))
            }
            Mode::Boundary { .. } => {
                if front < BLOCKED {
                    // Blocked ahead: turn left on the spot, keeping the obstacle right.
                    return act(0, (r.max_turn_rate * DT, 0.0));
                }
                let right = nearest(r, &s.rays, -77.5, 32.5);
                let (steering, velocity) = if right > 2.0 * FOLLOW + 0.2 {
                    // The boundary turned away (a corner): go round it to the right.
                    (-10.0, 0.12)
                } else {
                    // Keep the boundary at FOLLOW on the right.
                    let error = (right - FOLLOW).clamp(-0.2, 0.2);
                    (-60.0 * error, 0.2)
                };
                let max_turn = r.max_turn_rate * DT;
                act(0, (steering.clamp(-max_turn, max_turn), velocity))
            }
        }
    }
}

/// A VFH+-style controller over the 15 rays.
pub(crate) struct Vfh {
    robot: Robot,
    /// The direction chosen at the last step, deg relative to the heading at the time.
    last: f64,
}

impl Vfh {
    pub fn new(world: &World) -> Vfh {
        Vfh {
            robot: world.robot.clone(),
            last: 0.0,
        }
    }
}

/// A direction is free when every ray within this many degrees of it sees farther than
/// [`VFH_FREE`]: a window about the robot's width at that range.
const VFH_WINDOW: f64 = 25.0;
const VFH_FREE: f64 = 0.3;

impl Pilot for Vfh {
    fn labels(&self, _: &super::bind::Rig) -> Vec<String> {
        vec!["vfh".into()]
    }

    fn begin(&mut self) {
        self.last = 0.0;
    }

    fn act(&mut self, _: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let r = &self.robot;
        if let Some(c) = too_close(r, &s.rays) {
            return act(0, c);
        }
        let goal = s.theta_error();
        // Candidates: every 5 degrees, and the goal's bearing itself.
        let candidates = (-36..=36)
            .map(|k| k as f64 * 5.0)
            .chain(std::iter::once(goal));
        let free = |d: f64| {
            r.rays
                .iter()
                .zip(&s.rays)
                .all(|(&b, &x)| wrap_deg(b - d).abs() > VFH_WINDOW || x > VFH_FREE)
        };
        let best = candidates
            .filter(|&d| free(d))
            .map(|d| {
                let cost = 5.0 * wrap_deg(d - goal).abs()
                    + 2.0 * d.abs()
                    + 2.0 * wrap_deg(d - self.last).abs();
                (cost, d)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let command = match best {
            Some((_, d)) => {
                self.last = d;
                let front = nearest(r, &s.rays, 0.0, 50.0);
                let speed = r.max_speed * 0.8 * (front / r.range.1).clamp(0.25, 1.0);
                pursue(r, d, speed)
            }
            // Nothing free: turn on the spot, toward the goal's side.
            None => (r.max_turn_rate * DT * goal.signum(), 0.0),
        };
        act(0, command)
    }
}

/// A* over the world's whole map, and pure pursuit of its path: an upper bound.
pub(crate) struct Astar {
    robot: Robot,
    goal: Point2<f64>,
    arrival: f64,
    map: Memory,
}

impl Astar {
    pub fn new(world: &World) -> Astar {
        let mut map = Memory::new(world.width, world.height, &world.robot);
        map.remember_world(&world.scene);
        Astar {
            robot: world.robot.clone(),
            goal: world.goal,
            arrival: world.arrival_radius,
            map,
        }
    }
}

impl Pilot for Astar {
    fn labels(&self, _: &super::bind::Rig) -> Vec<String> {
        vec!["astar".into()]
    }

    fn begin(&mut self) {
        self.map.forget_path();
    }

    fn act(&mut self, _: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let p = s.state.position;
        let error = match self.map.lookahead(&p, &self.goal, self.arrival) {
            Some(b) => wrap_deg(b.to_degrees() - s.state.theta.to_degrees()),
            None => s.theta_error(),
        };
        act(0, pursue(&self.robot, error, self.robot.max_speed * 0.8))
    }
}
