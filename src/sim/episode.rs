//! Episodes: from a start until the robot arrives, collides or runs out of steps, with
//! a pilot choosing each step's behaviour (or primitive action).

use std::fmt::Write as _;

use rand_xoshiro::Xoshiro256PlusPlus;

use super::bind::{Rig, Runner, DISTANCE, FIRST_GROUP, PATH_ERROR, THETA_ERROR};
use super::memory::Memory;
use super::robot::{wrap_deg, Sensing, State};
use super::world::World;

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Outcome {
    Arrived,
    Collided,
    /// `max_steps` steps without arriving.
    Timeout,
    /// No progress: the best distance to the goal has not improved by [`PROGRESS`] m for
    /// [`STALL_STEPS`] steps (a walled-in goal, a robot circling).
    Stalled,
}

/// The time without progress that ends an episode `stalled`: 90 s of steps, as exploring
/// the dead ends of a maze can lead away from the goal for a minute.
pub const STALL_STEPS: u32 = 900;
/// How much nearer the goal counts as progress, m.
pub(crate) const PROGRESS: f64 = 0.05;

impl Outcome {
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Arrived => "arrived",
            Outcome::Collided => "collided",
            Outcome::Timeout => "timeout",
            Outcome::Stalled => "stalled",
        }
    }
}

/// What the robot knows at a step.
#[derive(Debug, Clone)]
pub struct Sensed {
    pub state: State,
    /// `distance` (m), `theta_error` and `path_error` (deg), then each group's reading (m), in the
    /// order of [`super::bind::Rig::signal_names`].
    pub signals: Vec<f64>,
    /// Each ray's reading, m.
    pub rays: Vec<f64>,
}

impl Sensed {
    pub fn distance(&self) -> f64 {
        self.signals[DISTANCE]
    }

    pub(crate) fn theta_error(&self) -> f64 {
        self.signals[THETA_ERROR]
    }

    /// The planned path's bearing minus the heading (the goal's when nothing plans).
    pub fn path_error(&self) -> f64 {
        self.signals[PATH_ERROR]
    }

    /// The readings of the sensor groups, m.
    pub fn groups(&self) -> &[f64] {
        &self.signals[FIRST_GROUP..]
    }
}

/// A pilot's choice for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Act {
    /// Index into the pilot's [`Pilot::labels`].
    pub choice: usize,
    /// Heading change asked for, deg, + = left.
    pub steering: f64,
    /// Forward speed, m/s.
    pub velocity: f64,
}

/// Chooses what the robot does at each step.
pub trait Pilot {
    /// The names of the choices [`Act::choice`] indexes: the rig's behaviours, unless
    /// the pilot chooses among something else.
    fn labels(&self, rig: &Rig) -> Vec<String> {
        rig.behaviour_names().map(String::from).collect()
    }
    /// Called before the first step of each episode.
    fn begin(&mut self) {}
    fn act(
        &mut self,
        runner: &mut Runner<'_>,
        sensed: &Sensed,
        rng: &mut Xoshiro256PlusPlus,
    ) -> Act;
    /// Called once the episode has ended, with what the robot sensed last.
    fn end(&mut self, _outcome: Outcome, _sensed: &Sensed) {}
}

/// Always the same behaviour.
pub struct Fixed(pub usize);

impl Pilot for Fixed {
    fn act(&mut self, runner: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let (steering, velocity) = runner.behave(self.0, &s.signals);
        Act {
            choice: self.0,
            steering,
            velocity,
        }
    }
}

/// The fixed coordination: each step, the behaviour of the supervisor's strongest
/// context. The running behaviour goes on while its strength is within [`HYSTERESIS`]
/// of the strongest (so that the robot does not chatter between two behaviours whose
/// contexts cross), and when no context fires.
pub struct Supervised {
    /// Which behaviours may be chosen (`--without` takes some out).
    pub allowed: Vec<bool>,
    current: usize,
}

impl Supervised {
    pub fn new(allowed: Vec<bool>) -> Supervised {
        let current = allowed.iter().position(|&a| a).unwrap_or(0);
        Supervised { allowed, current }
    }

    /// The behaviour the supervisor picks from `strengths`, given the one running now.
    pub fn pick(allowed: &[bool], strengths: &[f64], current: usize) -> usize {
        let top = strengths
            .iter()
            .zip(allowed)
            .filter(|(_, &a)| a)
            .map(|(&s, _)| s)
            .fold(0.0, f64::max);
        if top <= 0.0 {
            return current;
        }
        if allowed[current] && strengths[current] >= top - HYSTERESIS {
            return current;
        }
        (0..strengths.len())
            .find(|&i| allowed[i] && strengths[i] >= top)
            .unwrap_or(current)
    }
}

/// How much stronger another behaviour must be for the fixed coordination to switch.
pub(crate) const HYSTERESIS: f64 = 0.1;

impl Pilot for Supervised {
    fn begin(&mut self) {
        self.current = self.allowed.iter().position(|&a| a).unwrap_or(0);
    }

    fn act(&mut self, runner: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let strengths = runner.supervise(&s.signals);
        self.current = Supervised::pick(&self.allowed, strengths, self.current);
        let (steering, velocity) = runner.behave(self.current, &s.signals);
        Act {
            choice: self.current,
            steering,
            velocity,
        }
    }
}

/// One recorded step: the pose when the choice was made, the choice and its command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub state: State,
    pub choice: usize,
    pub steering: f64,
    pub velocity: f64,
}

/// An episode's result, and its steps when recorded.
#[derive(Debug, Clone)]
pub struct Episode {
    pub start: usize,
    pub outcome: Outcome,
    pub steps: u32,
    pub path_length: f64,
    /// Robot edge to the nearest surface over the run; 0 on collision.
    pub min_clearance: f64,
    pub final_distance: f64,
    pub final_state: State,
    /// Names of the choices in [`Row::choice`].
    pub labels: Vec<String>,
    pub rows: Vec<Row>,
    /// Per recorded row, every group's reading, flat.
    pub readings: Vec<f64>,
    pub group_names: Vec<String>,
}

/// Scratch for running episodes, allocated once.
pub struct Sim<'w> {
    pub world: &'w World,
    sensed: Sensed,
    sensing: Sensing,
    memory: Memory,
}

impl<'w> Sim<'w> {
    pub fn new(world: &'w World) -> Sim<'w> {
        let g = world.robot.groups.len();
        Sim {
            world,
            sensed: Sensed {
                state: State {
                    position: world.starts[0].position,
                    theta: world.starts[0].heading,
                    speed: 0.0,
                },
                signals: vec![0.0; FIRST_GROUP + g],
                rays: vec![0.0; world.robot.rays.len()],
            },
            sensing: Sensing::default(),
            memory: Memory::new(world.width, world.height, &world.robot),
        }
    }

    /// Senses at the current state; with `plan`, remembers the hits and plans the path
    /// that `path_error` reads (otherwise it is `theta_error`: no plan reads it).
    fn sense(&mut self, rng: &mut Xoshiro256PlusPlus, plan: bool) {
        let w = self.world;
        let s = &mut self.sensed;
        w.robot.sense(
            &w.scene,
            &s.state,
            rng,
            &mut self.sensing,
            &mut s.rays,
            &mut s.signals[FIRST_GROUP..],
        );
        let to_goal = w.goal - s.state.position;
        s.signals[DISTANCE] = to_goal.norm();
        s.signals[THETA_ERROR] =
            wrap_deg(to_goal.y.atan2(to_goal.x).to_degrees() - s.state.theta.to_degrees());
        let state = s.state;
        if !plan {
            s.signals[PATH_ERROR] = s.signals[THETA_ERROR];
            return;
        }
        let sensing = &self.sensing;
        self.memory
            .observe(&w.robot, &state, |i| sensing.direction(i), &s.rays);
        s.signals[PATH_ERROR] =
            match self
                .memory
                .lookahead(&state.position, &w.goal, w.arrival_radius)
            {
                Some(bearing) => wrap_deg(bearing.to_degrees() - state.theta.to_degrees()),
                // No way to the goal over what was seen: the path lies behind, and goal
                // reaching turns on the spot rather than drive into what blocks it.
                None => 180.0,
            };
    }

    /// Runs one episode from start `start`.
    pub fn run(
        &mut self,
        start: usize,
        runner: &mut Runner<'_>,
        pilot: &mut dyn Pilot,
        rng: &mut Xoshiro256PlusPlus,
        record: bool,
    ) -> Episode {
        let w = self.world;
        let s0 = w.starts[start];
        self.sensed.state = State {
            position: s0.position,
            theta: s0.heading,
            speed: 0.0,
        };
        runner.reset();
        // The memory and its plan serve `path_error` only: a rig that reads it not
        // (a baseline, the paper's reactive rules) pays for neither.
        let plan = runner.rig().reads(PATH_ERROR);
        if plan {
            self.memory.reset();
        }
        pilot.begin();
        let mut rows = Vec::new();
        let mut readings = Vec::new();
        let mut path_length = 0.0;
        let mut min_clearance = w.scene.clearance(&s0.position) - w.robot.radius;
        let mut steps = 0;
        self.sense(rng, plan);
        let arrived = |s: &Sensed| s.distance() <= w.arrival_radius;
        let mut outcome = if arrived(&self.sensed) {
            Outcome::Arrived
        } else {
            Outcome::Timeout
        };
        let (mut best, mut best_at) = (self.sensed.distance(), 0);
        while outcome == Outcome::Timeout && steps < w.max_steps {
            let act = pilot.act(runner, &self.sensed, rng);
            if record {
                rows.push(Row {
                    state: self.sensed.state,
                    choice: act.choice,
                    steering: act.steering,
                    velocity: act.velocity,
                });
                readings.extend_from_slice(self.sensed.groups());
            }
            path_length += w
                .robot
                .drive(&mut self.sensed.state, act.steering, act.velocity);
            runner.end_step();
            steps += 1;
            self.sense(rng, plan);
            let clearance = w.scene.clearance_near(
                &self.sensed.state.position,
                &self.sensing.near,
                w.robot.reach(),
            ) - w.robot.radius;
            if clearance <= 0.0 {
                min_clearance = 0.0;
                outcome = Outcome::Collided;
                break;
            }
            min_clearance = min_clearance.min(clearance);
            if arrived(&self.sensed) {
                outcome = Outcome::Arrived;
            } else if self.sensed.distance() < best - PROGRESS {
                (best, best_at) = (self.sensed.distance(), steps);
            } else if steps - best_at >= STALL_STEPS {
                outcome = Outcome::Stalled;
            }
        }
        pilot.end(outcome, &self.sensed);
        let labels = pilot.labels(runner.rig());
        Episode {
            start,
            outcome,
            steps,
            path_length,
            min_clearance,
            final_distance: self.sensed.distance(),
            final_state: self.sensed.state,
            labels,
            rows,
            readings,
            group_names: w.robot.groups.iter().map(|g| g.name.clone()).collect(),
        }
    }
}

impl Sim<'_> {
    /// Runs the given starts in turn, start i on its own random stream
    /// ([`super::episode_rng`]`(seed, i)`), so that a start's run does not depend on
    /// which others ran.
    pub fn run_starts(
        &mut self,
        starts: &[usize],
        runner: &mut Runner<'_>,
        pilot: &mut dyn Pilot,
        seed: u64,
        record: bool,
    ) -> Vec<Episode> {
        starts
            .iter()
            .map(|&i| self.run(i, runner, pilot, &mut super::episode_rng(seed, i), record))
            .collect()
    }

    /// [`Sim::run_starts`] over every start of the world.
    pub fn run_all(
        &mut self,
        runner: &mut Runner<'_>,
        pilot: &mut dyn Pilot,
        seed: u64,
        record: bool,
    ) -> Vec<Episode> {
        let all: Vec<usize> = (0..self.world.starts.len()).collect();
        self.run_starts(&all, runner, pilot, seed, record)
    }
}

/// How often the choice changes from one step to the next.
pub(crate) fn switches(e: &Episode) -> u32 {
    e.rows
        .windows(2)
        .filter(|w| w[0].choice != w[1].choice)
        .count() as u32
}

/// How often the robot's turning changes direction over the recorded steps: sign
/// changes of the heading change, ignoring changes under 1°.
pub(crate) fn heading_reversals(e: &Episode) -> u32 {
    let mut headings: Vec<f64> = e.rows.iter().map(|r| r.state.theta).collect();
    headings.push(e.final_state.theta);
    let mut last = 0.0f64;
    let mut count = 0;
    for w in headings.windows(2) {
        let d = super::robot::wrap_rad(w[1] - w[0]).to_degrees();
        if d.abs() < 1.0 {
            continue;
        }
        if last != 0.0 && d.signum() != last.signum() {
            count += 1;
        }
        last = d;
    }
    count
}

/// The line `fzc sim` prints for an episode.
pub fn summary_line(e: &Episode) -> String {
    format!(
        "start {}: {} steps={} path={:.2} m min_clearance={:.2} m",
        e.start,
        e.outcome.name(),
        e.steps,
        e.path_length,
        e.min_clearance
    )
}

/// The recorded steps as CSV: `step,t,x,y,theta,behaviour,steering,velocity` and each
/// group's reading. `theta` and `steering` in degrees, the rest in m, s and m/s.
pub fn to_csv(e: &Episode) -> String {
    let mut out = String::from("step,t,x,y,theta,behaviour,steering,velocity");
    for g in &e.group_names {
        out.push(',');
        out.push_str(g);
    }
    out.push('\n');
    let g = e.group_names.len();
    for (k, r) in e.rows.iter().enumerate() {
        let _ = write!(
            out,
            "{k},{:.1},{:.6},{:.6},{:.6},{},{:.6},{:.6}",
            k as f64 * super::robot::DT,
            r.state.position.x,
            r.state.position.y,
            r.state.theta.to_degrees(),
            e.labels[r.choice],
            r.steering,
            r.velocity
        );
        for v in &e.readings[k * g..(k + 1) * g] {
            let _ = write!(out, ",{v:.6}");
        }
        out.push('\n');
    }
    out
}
