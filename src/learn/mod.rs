//! The coordinator: Q-learning over behaviours, on the paper's 96 states or the
//! navigation states (the planned path's bearing and the previous decision), with the
//! paper's reward (the supervisor as oracle), and the baselines it is compared with.
//!
//! Architecture Invariant: no IO and no clock; tables and curves go out as strings.

pub mod config;
pub mod qtable;

use rand::Rng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::sim::{best, Act, Episode, Outcome, Pilot, Rig, Runner, Sensed, Sim};

pub use config::{Config, Exploration, Order, States};
pub use qtable::QTable;

/// The four groups of the state, by name, in the paper's order D_ro_1..4.
pub(crate) const STATE_GROUPS: [&str; 4] = ["RU", "FR", "FL", "LU"];
/// The paper's states: 2⁴ obstacle bits × 2 goal-distance bits × 3 θ-error bands.
pub const STATES: usize = 96;

/// How a situation becomes a state: where the state's signals are in
/// [`Sensed::signals`], the splits the experiment gives them, and how many states there
/// are.
#[derive(Debug, Clone, Copy)]
pub struct StateMap {
    groups: [usize; 4],
    states: States,
    decisions: usize,
    obstacle_split: f64,
    goal_split: f64,
    /// The bearing's "aligned" band: `theta_band` or `path_band`, by `states`.
    band: f64,
}

impl StateMap {
    /// The state of a coordinator deciding among `decisions` behaviours, its groups found
    /// among `signal_names`; an error names a missing one.
    pub fn new(signal_names: &[String], c: &Config, decisions: usize) -> Result<StateMap, String> {
        let mut groups = [0; 4];
        for (slot, name) in groups.iter_mut().zip(STATE_GROUPS) {
            *slot = signal_names.iter().position(|s| s == name).ok_or_else(|| {
                format!(
                    "the coordinator's state reads sensor group `{name}`, which the robot lacks"
                )
            })?;
        }
        Ok(StateMap {
            groups,
            states: c.states,
            decisions: decisions.max(1),
            obstacle_split: c.obstacle_split,
            goal_split: c.goal_split,
            band: match c.states {
                States::Paper => c.theta_band,
                States::Navigate => c.path_band,
            },
        })
    }

    /// How many states there are: 96 for the paper's, 96 × the decisions for navigation.
    pub fn count(&self) -> usize {
        match self.states {
            States::Paper => STATES,
            States::Navigate => STATES * self.decisions,
        }
    }

    /// The state index: obstacle bits (near = 1) RU, FR, FL, LU, then the goal bit
    /// (near = 1), then the bearing's band (0: |θ| < band, 1: θ > 0, 2: θ < 0), the
    /// bearing being the goal's (`paper`) or the path's (`navigate`); for navigation,
    /// then the previous decision (`previous`, 0 at an episode's first step).
    pub fn state(&self, s: &Sensed, previous: usize) -> usize {
        let mut k = 0;
        for (bit, &g) in self.groups.iter().enumerate() {
            if s.signals[g] <= self.obstacle_split {
                k |= 1 << bit;
            }
        }
        let near = usize::from(s.distance() <= self.goal_split);
        let t = match self.states {
            States::Paper => s.theta_error(),
            States::Navigate => s.path_error(),
        };
        let band = if t.abs() < self.band {
            0
        } else if t > 0.0 {
            1
        } else {
            2
        };
        let paper = (k * 2 + near) * 3 + band;
        match self.states {
            States::Paper => paper,
            States::Navigate => previous.min(self.decisions - 1) * STATES + paper,
        }
    }
}

/// The labels of every state, as the Q-table writes them: `RU=N FR=F FL=F LU=F D=F T=0`
/// for the paper's; for navigation `… D=F P=0 prev=goal_reaching` (P: the path's band).
pub(crate) fn state_labels(c: &Config, decisions: &[String]) -> Vec<String> {
    match c.states {
        States::Paper => (0..STATES).map(|k| paper_label(k, "T")).collect(),
        States::Navigate => decisions
            .iter()
            .flat_map(|d| (0..STATES).map(move |k| format!("{} prev={d}", paper_label(k, "P"))))
            .collect(),
    }
}

/// The label of the paper's state `k`, its bearing's band named `bearing`.
fn paper_label(k: usize, bearing: &str) -> String {
    let band = ["0", "+", "-"][k % 3];
    let near = (k / 3) % 2 == 1;
    let bits = k / 6;
    let mut out = String::new();
    for (bit, name) in STATE_GROUPS.iter().enumerate() {
        let n = bits & (1 << bit) != 0;
        out.push_str(&format!("{name}={} ", if n { "N" } else { "F" }));
    }
    out.push_str(&format!(
        "D={} {bearing}={band}",
        if near { "N" } else { "F" }
    ));
    out
}

/// What the coordinator learns from: a pending transition.
#[derive(Debug, Clone, Copy)]
struct Pending {
    state: usize,
    decision: usize,
    reward: f64,
}

/// Per-episode figures of a learner, for the curve.
#[derive(Debug, Clone, Copy, Default)]
pub struct Tally {
    pub reward: f64,
    pub decided: u32,
    pub agreed: u32,
}

/// The table a learner reads: one it learns into, or, in the test phase, one it only
/// reads (always the best-valued decision).
pub enum Table<'q> {
    Learn(&'q mut QTable),
    Fixed(&'q QTable),
}

impl Table<'_> {
    pub fn get(&self) -> &QTable {
        match self {
            Table::Learn(q) => q,
            Table::Fixed(q) => q,
        }
    }
}

/// Tabular Q-learning as both learners run it: the table, the transition waiting for
/// its next state, the update, the end of an episode.
pub struct Core<'q> {
    pub table: Table<'q>,
    pub config: &'q Config,
    pub map: StateMap,
    /// The chance this episode of exploring.
    pub epsilon: f64,
    pending: Option<Pending>,
    /// The decision of the last step (0 before the first), for the navigation state.
    previous: usize,
    last_distance: f64,
    pub tally: Tally,
}

impl<'q> Core<'q> {
    pub fn new(table: Table<'q>, config: &'q Config, map: StateMap) -> Self {
        Core {
            table,
            config,
            map,
            epsilon: 0.0,
            pending: None,
            previous: 0,
            last_distance: f64::NAN,
            tally: Tally::default(),
        }
    }

    fn begin(&mut self) {
        self.pending = None;
        self.previous = 0;
        self.last_distance = f64::NAN;
        self.tally = Tally::default();
    }

    /// The progress reward of the step that ended at `s`.
    fn progress(&mut self, s: &Sensed) -> f64 {
        let r = if self.config.progress != 0.0 && self.last_distance.is_finite() {
            self.config.progress * (self.last_distance - s.distance())
        } else {
            0.0
        };
        self.last_distance = s.distance();
        r
    }

    /// Whether it learns (not the test phase).
    pub fn learning(&self) -> bool {
        matches!(self.table, Table::Learn(_))
    }

    fn q(&self) -> &QTable {
        self.table.get()
    }

    fn update(&mut self, p: Pending, target: f64) {
        if let Table::Learn(q) = &mut self.table {
            let a = self.config.alpha;
            let q = &mut q.values[p.state][p.decision];
            *q = (1.0 - a) * *q + a * target;
        }
    }

    /// At a new step: the state, after settling the last step's transition with it.
    fn observe(&mut self, s: &Sensed) -> usize {
        let state = self.map.state(s, self.previous);
        let progress = self.progress(s);
        if let Some(p) = self.pending.take() {
            let reward = p.reward + progress;
            self.tally.reward += reward;
            self.update(p, reward + self.config.gamma * self.q().max(state));
        }
        state
    }

    /// Whether to explore at this step.
    fn explores(&self, rng: &mut Xoshiro256PlusPlus) -> bool {
        self.learning() && rng.random::<f64>() < self.epsilon
    }

    /// Records this step's decision and its reward so far (the step's progress is added
    /// when the next state is seen).
    fn decided(&mut self, state: usize, decision: usize, reward: f64) {
        self.previous = decision;
        self.pending = Some(Pending {
            state,
            decision,
            reward: reward - self.config.step_cost,
        });
    }

    /// The end of an episode: no bootstrap from `arrived` or `collided`; a timeout or a
    /// stall is a truncation and bootstraps from where the robot stopped.
    fn end(&mut self, outcome: Outcome, s: &Sensed) {
        let progress = self.progress(s);
        let Some(p) = self.pending.take() else { return };
        let c = self.config;
        let (reward, target) = match outcome {
            // The paper: 60000 when the goal is near, in place of the step's reward.
            Outcome::Arrived => (c.goal_reward, c.goal_reward),
            Outcome::Collided => {
                let r = p.reward + progress - c.collision_penalty;
                (r, r)
            }
            Outcome::Timeout | Outcome::Stalled => {
                let r = p.reward + progress;
                (
                    r,
                    r + c.gamma * self.q().max(self.map.state(s, self.previous)),
                )
            }
        };
        self.tally.reward += reward;
        self.update(p, target);
    }
}

/// A learner `train_pilot` can drive: a pilot over a Q-learning core.
pub(crate) trait Learning<'q>: Pilot {
    fn core(&mut self) -> &mut Core<'q>;
}

/// Q-learning over behaviours, the paper's coordinator: its reward compares each
/// decision with the supervisor's best.
pub struct Learner<'q> {
    pub core: Core<'q>,
    /// The decisions it may take (`--without` takes some out of the greedy choice).
    pub allowed: Vec<bool>,
}

impl<'q> Learner<'q> {
    pub fn new(table: Table<'q>, config: &'q Config, map: StateMap) -> Self {
        let n = table.get().decisions.len();
        Learner {
            core: Core::new(table, config, map),
            allowed: vec![true; n],
        }
    }
}

impl Pilot for Learner<'_> {
    fn begin(&mut self) {
        self.core.begin();
    }

    fn act(&mut self, runner: &mut Runner<'_>, s: &Sensed, rng: &mut Xoshiro256PlusPlus) -> Act {
        let state = self.core.observe(s);
        let c = self.core.config;
        // The oracle's opinion is over every behaviour, whatever this run allows. The
        // test phase neither rewards nor explores: it needs none (a supervisor writes
        // no memory, so skipping it changes nothing else).
        let oracle = if self.core.learning() {
            best(runner.supervise(&s.signals), c.margin)
        } else {
            None
        };
        let n = self.core.q().decisions.len();
        let decision = if !self.core.explores(rng) {
            self.core.q().argmax_among(state, &self.allowed)
        } else {
            match c.exploration {
                Exploration::EpsilonGreedy => rng.random_range(0..n),
                Exploration::SupervisorGuided => oracle.unwrap_or_else(|| rng.random_range(0..n)),
            }
        };
        let mut reward = 0.0;
        if let Some(b) = oracle {
            self.core.tally.decided += 1;
            if b == decision {
                self.core.tally.agreed += 1;
            }
            if c.oracle {
                reward = if b == decision { c.agree } else { c.disagree };
            }
        }
        self.core.decided(state, decision, reward);
        let (steering, velocity) = runner.behave(decision, &s.signals);
        Act {
            choice: decision,
            steering,
            velocity,
        }
    }

    fn end(&mut self, outcome: Outcome, s: &Sensed) {
        self.core.end(outcome, s);
    }
}

impl<'q> Learning<'q> for Learner<'q> {
    fn core(&mut self) -> &mut Core<'q> {
        &mut self.core
    }
}

/// The rows of a learning curve, one per episode.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveRow {
    pub episode: u32,
    pub start: usize,
    pub steps: u32,
    pub final_distance: f64,
    pub path_length: f64,
    pub reward: f64,
    pub oracle_agreement: f64,
    pub epsilon: f64,
    pub outcome: Outcome,
}

/// Trains `q` over behaviours for `episodes` episodes, cycling through the world's
/// starts; the curve. ε follows the schedule from the table's own episode count, so a
/// resumed table goes on where it stopped.
pub fn train(
    sims: &mut [Sim<'_>],
    runner: &mut Runner<'_>,
    q: &mut QTable,
    config: &Config,
    episodes: u32,
    rng: &mut Xoshiro256PlusPlus,
    progress: impl FnMut(u32),
) -> Result<Vec<CurveRow>, String> {
    let map = StateMap::new(&runner.rig().signal_names, config, q.decisions.len())?;
    let learned = q.episodes;
    let mut learner = Learner::new(Table::Learn(q), config, map);
    let curve = train_pilot(
        sims,
        runner,
        &mut learner,
        config,
        (learned, episodes),
        rng,
        progress,
    );
    q.episodes = q.episodes.saturating_add(episodes);
    Ok(curve)
}

/// Runs `episodes.1` learning episodes of any learner after the `episodes.0` it has
/// already learned, ε following `config`'s schedule; the curve. The starts of every
/// world, in order (the first world's, then the next's), are taken as `config.order`
/// says: in turn (episode k, from 1, runs start (k − 1) mod n), or as a curriculum
/// (see [`Order::Curriculum`]). A row's `start` is the index among all of them.
pub(crate) fn train_pilot<'q>(
    sims: &mut [Sim<'_>],
    runner: &mut Runner<'_>,
    learner: &mut impl Learning<'q>,
    config: &Config,
    (learned, episodes): (u32, u32),
    rng: &mut Xoshiro256PlusPlus,
    mut progress: impl FnMut(u32),
) -> Vec<CurveRow> {
    let pairs: Vec<(usize, usize)> = sims
        .iter()
        .enumerate()
        .flat_map(|(w, s)| (0..s.world.starts.len()).map(move |i| (w, i)))
        .collect();
    let mut curve = Vec::new();
    for k in 0..episodes {
        let epsilon = config.epsilon_at(learned.saturating_add(k));
        learner.core().epsilon = epsilon;
        let start = start_of(config.order, &pairs, sims.len(), k, episodes);
        let (w, i) = pairs[start];
        let e = sims[w].run(i, runner, learner, rng, false);
        let t = learner.core().tally;
        curve.push(CurveRow {
            episode: k + 1,
            start,
            steps: e.steps,
            final_distance: e.final_distance,
            path_length: e.path_length,
            reward: t.reward,
            oracle_agreement: if t.decided == 0 {
                0.0
            } else {
                t.agreed as f64 / t.decided as f64
            },
            epsilon,
            outcome: e.outcome,
        });
        progress(k + 1);
    }
    curve
}

/// The index among `pairs` (every world's starts, world by world) that episode `k` (from
/// 0) of `episodes` runs, in `order` over `worlds` worlds.
fn start_of(order: Order, pairs: &[(usize, usize)], worlds: usize, k: u32, episodes: u32) -> usize {
    let k = k as usize;
    match order {
        Order::Cycle => k % pairs.len(),
        Order::Curriculum => {
            // Stage s (from 0) spans episodes [s·E/W, (s+1)·E/W) and draws on the
            // starts of worlds 0..=s, which come first among the pairs.
            let (e, w) = (episodes.max(1) as usize, worlds.max(1));
            let stage = (k * w / e).min(w - 1);
            let first = (stage * e).div_ceil(w);
            let pool = pairs
                .iter()
                .take_while(|(world, _)| *world <= stage)
                .count();
            (k - first) % pool.max(1)
        }
    }
}

/// The curve as CSV (section 9 of the design).
pub fn curve_csv(rows: &[CurveRow]) -> String {
    let mut out = String::from(
        "episode,start,steps,final_distance,path_length,reward,oracle_agreement,epsilon,outcome\n",
    );
    for r in rows {
        out.push_str(&format!(
            "{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{}\n",
            r.episode,
            r.start,
            r.steps,
            r.final_distance,
            r.path_length,
            r.reward,
            r.oracle_agreement,
            r.epsilon,
            r.outcome.name()
        ));
    }
    out
}

/// When learning counts as stable; see [`stable_episode`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stability {
    /// Episodes of one start whose median is judged (an outlier in it does not count).
    pub window: usize,
    /// The last episodes of a start whose median steps are the settled value.
    pub tail: usize,
    /// How far, as a fraction of the settled value, a window's median may be.
    pub tolerance: f64,
}

/// The rule `fzc train` and `fzc demo` report: windows of 5 episodes of a start, within
/// 5 % of the median of its last 20 (the usual 5 % settling band).
pub const STABILITY: Stability = Stability {
    window: 5,
    tail: 20,
    tolerance: 0.05,
};

/// The median of `v` (the upper one of an even count), sorting it.
pub fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The episode from which learning is stable. Per start, an episode's steps count as
/// infinite unless it arrived; the settled value is the median over the start's last
/// `tail` episodes; learning is stable from the first episode after which the median
/// of every window of `window` episodes of the start is within `tolerance` of it, over
/// at least `tail` episodes. The latest of the starts' episodes; `None` when a start
/// never settles. Medians of windows let a single exploratory collision late on pass,
/// as ε's floor makes some.
pub fn stable_episode(rows: &[CurveRow], rule: Stability) -> Option<u32> {
    let starts = rows.iter().map(|r| r.start).max()? + 1;
    let mut settled_from = 0u32;
    for s in 0..starts {
        let mine: Vec<&CurveRow> = rows.iter().filter(|r| r.start == s).collect();
        let steps: Vec<f64> = mine
            .iter()
            .map(|r| {
                if r.outcome == Outcome::Arrived {
                    r.steps as f64
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        let n = steps.len();
        if n < rule.window.max(1) {
            return None;
        }
        let settled = median(&mut steps[n.saturating_sub(rule.tail)..].to_vec());
        if !settled.is_finite() {
            return None;
        }
        let ok = |k: usize| {
            let m = median(&mut steps[k..k + rule.window].to_vec());
            (m - settled).abs() <= rule.tolerance * settled.max(1.0)
        };
        let windows = n - rule.window + 1;
        // The first window from which every later window is within the tolerance.
        let mut from = windows;
        while from > 0 && ok(from - 1) {
            from -= 1;
        }
        if from == windows || n - from < rule.tail.min(n / 2).max(1) {
            return None;
        }
        settled_from = settled_from.max(mine[from].episode);
    }
    Some(settled_from)
}

/// The learned coordinator's greedy run of every start.
pub(crate) fn test_runs(
    sim: &mut Sim<'_>,
    runner: &mut Runner<'_>,
    q: &QTable,
    config: &Config,
    seed: u64,
    record: bool,
) -> Result<Vec<Episode>, String> {
    let map = StateMap::new(&runner.rig().signal_names, config, q.decisions.len())?;
    let mut learner = Learner::new(Table::Fixed(q), config, map);
    Ok(sim.run_all(runner, &mut learner, seed, record))
}

/// Weighted fusion, the paper's first strategy: every behaviour runs and the commands
/// are averaged with the supervisor's strengths as weights. When no context fires, the
/// last behaviour that had the most weight drives, as the fixed supervisor does.
pub struct Fusion {
    weights: Vec<f64>,
    current: usize,
}

impl Fusion {
    pub fn new(behaviours: usize) -> Fusion {
        Fusion {
            weights: vec![0.0; behaviours],
            current: 0,
        }
    }
}

impl Pilot for Fusion {
    fn labels(&self, _: &Rig) -> Vec<String> {
        vec!["fusion".into()]
    }

    fn begin(&mut self) {
        self.current = 0;
    }

    fn act(&mut self, runner: &mut Runner<'_>, s: &Sensed, _: &mut Xoshiro256PlusPlus) -> Act {
        let strengths = runner.supervise(&s.signals);
        let n = self.weights.len().min(strengths.len());
        self.weights[..n].copy_from_slice(&strengths[..n]);
        let (mut steer, mut vel, mut total) = (0.0, 0.0, 0.0);
        let mut top = f64::NEG_INFINITY;
        for b in 0..n {
            let w = self.weights[b];
            if w > 0.0 {
                let (st, v) = runner.behave(b, &s.signals);
                steer += w * st;
                vel += w * v;
                total += w;
                if w > top {
                    top = w;
                    self.current = b;
                }
            }
        }
        let (steering, velocity) = if total > 0.0 {
            (steer / total, vel / total)
        } else {
            runner.behave(self.current, &s.signals)
        };
        Act {
            choice: 0,
            steering,
            velocity,
        }
    }
}

/// A behaviour drawn at random each step.
pub struct RandomPilot;

impl Pilot for RandomPilot {
    fn act(&mut self, runner: &mut Runner<'_>, s: &Sensed, rng: &mut Xoshiro256PlusPlus) -> Act {
        let b = rng.random_range(0..runner.rig().behaviour_count());
        let (steering, velocity) = runner.behave(b, &s.signals);
        Act {
            choice: b,
            steering,
            velocity,
        }
    }
}

/// The primitive actions plain Q-learning chooses among: (name, steering deg, velocity).
pub(crate) const PRIMITIVES: [(&str, f64, f64); 3] = [
    ("turn_left", 20.0, 0.1),
    ("turn_right", -20.0, 0.1),
    ("straight", 0.0, 0.3),
];

/// Plain Q-learning over primitive actions on the same states: no fuzzy behaviour and
/// no oracle, so its reward is what its config gives (the demo: the goal, progress
/// toward it, a collision penalty).
pub(crate) struct Primitive<'q> {
    pub core: Core<'q>,
}

impl<'q> Primitive<'q> {
    pub fn new(table: Table<'q>, config: &'q Config, map: StateMap) -> Self {
        Primitive {
            core: Core::new(table, config, map),
        }
    }
}

impl Pilot for Primitive<'_> {
    fn labels(&self, _: &Rig) -> Vec<String> {
        PRIMITIVES.iter().map(|p| p.0.to_string()).collect()
    }

    fn begin(&mut self) {
        self.core.begin();
    }

    fn act(&mut self, _: &mut Runner<'_>, s: &Sensed, rng: &mut Xoshiro256PlusPlus) -> Act {
        let state = self.core.observe(s);
        let decision = if self.core.explores(rng) {
            rng.random_range(0..PRIMITIVES.len())
        } else {
            self.core.q().argmax(state)
        };
        self.core.decided(state, decision, 0.0);
        let (_, steering, velocity) = PRIMITIVES[decision];
        Act {
            choice: decision,
            steering,
            velocity,
        }
    }

    fn end(&mut self, outcome: Outcome, s: &Sensed) {
        self.core.end(outcome, s);
    }
}

impl<'q> Learning<'q> for Primitive<'q> {
    fn core(&mut self) -> &mut Core<'q> {
        &mut self.core
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_96_distinct_state_labels() {
        let paper = state_labels(&Config::default(), &[]);
        let labels: std::collections::BTreeSet<&String> = paper.iter().collect();
        assert_eq!(labels.len(), STATES);
        assert_eq!(paper[0], "RU=F FR=F FL=F LU=F D=F T=0");
        assert_eq!(paper[STATES - 1], "RU=N FR=N FL=N LU=N D=N T=-");
    }

    #[test]
    fn navigation_states_add_the_previous_decision() {
        let c = Config {
            states: States::Navigate,
            ..Config::default()
        };
        let decisions = ["a".to_string(), "b".to_string()];
        let labels = state_labels(&c, &decisions);
        assert_eq!(labels.len(), 2 * STATES);
        assert_eq!(
            labels
                .iter()
                .collect::<std::collections::BTreeSet<_>>()
                .len(),
            2 * STATES
        );
        assert_eq!(labels[0], "RU=F FR=F FL=F LU=F D=F P=0 prev=a");
        assert_eq!(labels[2 * STATES - 1], "RU=N FR=N FL=N LU=N D=N P=- prev=b");
        let names: Vec<String> = [
            "distance",
            "theta_error",
            "path_error",
            "FL",
            "FR",
            "LU",
            "RU",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let map = StateMap::new(&names, &c, 2).unwrap();
        assert_eq!(map.count(), labels.len());
        // Far from everything, the goal far, the path 60° to the right, after `b`: the
        // state whose label says so.
        let s = Sensed {
            state: Default::default(),
            signals: vec![2.0, 10.0, -60.0, 0.8, 0.8, 0.8, 0.8],
            rays: Vec::new(),
        };
        assert_eq!(
            labels[map.state(&s, 1)],
            "RU=F FR=F FL=F LU=F D=F P=- prev=b"
        );
        // The paper's state reads the goal's bearing instead, and no previous decision.
        let paper = StateMap::new(&names, &Config::default(), 2).unwrap();
        let k = paper.state(&s, 1);
        assert_eq!(
            state_labels(&Config::default(), &[])[k],
            "RU=F FR=F FL=F LU=F D=F T=+"
        );
    }

    #[test]
    fn a_curriculum_adds_a_world_per_stage() {
        // Two worlds of two starts and one of one: pairs 0, 1 | 2, 3 | 4.
        let pairs = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 0)];
        let seq: Vec<usize> = (0..9)
            .map(|k| start_of(Order::Curriculum, &pairs, 3, k, 9))
            .collect();
        assert_eq!(seq, [0, 1, 0, 0, 1, 2, 0, 1, 2]);
        let seq: Vec<usize> = (0..7)
            .map(|k| start_of(Order::Cycle, &pairs, 3, k, 7))
            .collect();
        assert_eq!(seq, [0, 1, 2, 3, 4, 0, 1]);
    }

    fn row(episode: u32, steps: u32, outcome: Outcome) -> CurveRow {
        CurveRow {
            episode,
            start: 0,
            steps,
            final_distance: 0.0,
            path_length: 0.0,
            reward: 0.0,
            oracle_agreement: 0.0,
            epsilon: 0.0,
            outcome,
        }
    }

    #[test]
    fn learning_is_stable_once_every_window_settles() {
        let rule = Stability {
            window: 5,
            tail: 10,
            tolerance: 0.2,
        };
        let mut rows: Vec<CurveRow> = (1..=10).map(|e| row(e, 900, Outcome::Timeout)).collect();
        rows.extend((11..=40).map(|e| row(e, 300 + e % 3, Outcome::Arrived)));
        // The first window of five with a settled median starts at episode 9: episodes
        // 9 and 10 timed out, 11 to 13 arrived.
        assert_eq!(stable_episode(&rows, rule), Some(9));
        // One late collision does not undo it; a run of them does.
        rows[30].outcome = Outcome::Collided;
        assert_eq!(stable_episode(&rows, rule), Some(9));
        for r in &mut rows[35..] {
            r.outcome = Outcome::Timeout;
        }
        assert_eq!(stable_episode(&rows, rule), None);
        // Too few episodes to judge.
        assert_eq!(stable_episode(&rows[..3], rule), None);
    }
}
