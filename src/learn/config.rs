//! An experiment's parameters, read from TOML (every key optional; the defaults are the
//! paper's values where it gives them, ours elsewhere, documented in docs/learning.md).

use serde::{Deserialize, Serialize};

use crate::source::Located;

/// The largest magnitude of a reward or penalty: the values learned stay finite (a
/// step's target is at most this over 1 − γ, or this times the steps when γ = 1), so a
/// table is always written with numbers its reader accepts.
pub(crate) const MAX_REWARD: f64 = 1e12;

/// The schema version of experiment files.
pub(crate) const CONFIG_VERSION: u32 = 1;

/// How the learner explores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Exploration {
    /// With probability ε a uniformly random behaviour.
    EpsilonGreedy,
    /// With probability ε the supervisor's best behaviour (random when it cannot
    /// decide): the paper's "the decision is chosen based on the fuzzy logic results".
    SupervisorGuided,
}

/// The coordinator's state: what of the robot's situation the table tells apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum States {
    /// The paper's 96: four sensor groups near or far, the goal near or far, and the
    /// goal's bearing (`theta_error`) aligned, to the left or to the right.
    Paper,
    /// For navigation: the four groups and the goal as in the paper, the planned path's
    /// bearing (`path_error`, from the memory of hits) in place of the goal's, and the
    /// previous decision (what the coordinator is in the middle of).
    Navigate,
}

impl States {
    /// The name an experiment file gives it.
    pub fn name(self) -> &'static str {
        match self {
            States::Paper => "paper",
            States::Navigate => "navigate",
        }
    }
}

/// The order in which training takes the worlds' starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Order {
    /// Episode k runs start (k − 1) mod n of all the worlds' starts together.
    Cycle,
    /// A curriculum: the budget in as many equal stages as there are worlds; stage s
    /// cycles through the starts of the first s worlds, so each stage adds the next
    /// world (give them easiest first) and keeps rehearsing the earlier ones.
    Curriculum,
}

/// Everything an experiment can set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    pub version: u32,
    /// The supervisor whose behaviours are the decisions and whose best is the oracle.
    pub supervisor: String,
    /// Learning rate α and discount γ (the paper: 0.2 and 0.8).
    pub alpha: f64,
    pub gamma: f64,
    /// Sensor groups at or below this read "near" in the state, m (the paper: 0.3).
    pub obstacle_split: f64,
    /// The goal is "near" at or below this distance, m (the paper: 0.3).
    pub goal_split: f64,
    /// |θ-error| below this is the "aligned" band, deg (the paper: 5).
    pub theta_band: f64,
    /// Which state space the table has.
    pub states: States,
    /// Under `states = "navigate"`: |path_error| below this is "ahead", deg.
    pub path_band: f64,
    /// Episodes `fzc train` runs unless `--episodes` says otherwise.
    pub episodes: u32,
    /// How training goes through the worlds' starts.
    pub order: Order,
    /// Reward on arriving (the paper: 60000).
    pub goal_reward: f64,
    /// Reward when the decision is the supervisor's best, and when it is not (the
    /// paper: +1500 and −1500).
    pub agree: f64,
    pub disagree: f64,
    /// The supervisor cannot decide when its top two are within this margin (reward 0).
    pub margin: f64,
    /// Use the supervisor's opinion in the reward; `false` is the oracle-free reward.
    pub oracle: bool,
    /// Reward per metre of progress toward the goal (0: off).
    pub progress: f64,
    /// Subtracted on collision.
    pub collision_penalty: f64,
    /// Subtracted every step.
    pub step_cost: f64,
    pub exploration: Exploration,
    /// ε at the first episode, its floor, and its decay per episode.
    pub epsilon: f64,
    pub epsilon_floor: f64,
    pub epsilon_decay: f64,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            version: CONFIG_VERSION,
            supervisor: "rules/paper/supervisor.fz".into(),
            alpha: 0.2,
            gamma: 0.8,
            obstacle_split: 0.3,
            goal_split: 0.3,
            theta_band: 5.0,
            states: States::Paper,
            path_band: 45.0,
            episodes: 200,
            order: Order::Cycle,
            goal_reward: 60000.0,
            agree: 1500.0,
            disagree: -1500.0,
            margin: 0.05,
            oracle: true,
            progress: 0.0,
            collision_penalty: 0.0,
            step_cost: 0.0,
            exploration: Exploration::EpsilonGreedy,
            epsilon: 1.0,
            epsilon_floor: 0.05,
            epsilon_decay: 0.97,
        }
    }
}

impl Config {
    /// ε at episode `k` (from 0): decays to its floor and stays there.
    pub(crate) fn epsilon_at(&self, k: u32) -> f64 {
        (self.epsilon * self.epsilon_decay.powi(k.min(i32::MAX as u32) as i32))
            .max(self.epsilon_floor)
    }

    /// Reads an experiment file.
    pub fn parse(text: &str) -> Result<Config, Located> {
        let c: Config =
            crate::source::from_toml(text).map_err(|(at, m)| Located::at(text, at, m))?;
        c.validate()
            .map_err(|(key, m)| Located::at(text, crate::source::key_offset(text, key), m))?;
        Ok(c)
    }

    /// What is wrong with the parameters, if anything: the key and why.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if self.version != CONFIG_VERSION {
            return Err((
                "version",
                format!(
                    "experiment version {} is not known to this fzc, which reads version {CONFIG_VERSION}",
                    self.version
                ),
            ));
        }
        for (key, v) in [
            ("alpha", self.alpha),
            ("gamma", self.gamma),
            ("epsilon", self.epsilon),
            ("epsilon_floor", self.epsilon_floor),
            ("epsilon_decay", self.epsilon_decay),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err((key, format!("`{key}` must be between 0 and 1, got {v}")));
            }
        }
        for (key, v) in [
            ("obstacle_split", self.obstacle_split),
            ("goal_split", self.goal_split),
            ("theta_band", self.theta_band),
            ("path_band", self.path_band),
            ("margin", self.margin),
            ("collision_penalty", self.collision_penalty),
            ("step_cost", self.step_cost),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err((
                    key,
                    format!("`{key}` must be a finite number, 0 or more, got {v}"),
                ));
            }
        }
        for (key, v) in [
            ("goal_reward", self.goal_reward),
            ("agree", self.agree),
            ("disagree", self.disagree),
            ("progress", self.progress),
        ] {
            if !v.is_finite() {
                return Err((key, format!("`{key}` must be a finite number, got {v}")));
            }
        }
        for (key, v) in [
            ("goal_reward", self.goal_reward),
            ("agree", self.agree),
            ("disagree", self.disagree),
            ("progress", self.progress),
            ("collision_penalty", self.collision_penalty),
            ("step_cost", self.step_cost),
        ] {
            if v.abs() > MAX_REWARD {
                return Err((
                    key,
                    format!("`{key}` must be within ±{MAX_REWARD:e}, so that the values learned stay finite; got {v:e}"),
                ));
            }
        }
        if self.episodes == 0 {
            return Err(("episodes", "`episodes` must be 1 or more".into()));
        }
        Ok(())
    }

    /// Whether two configurations split the state space the same way.
    pub fn same_states(&self, other: &Config) -> bool {
        self.states == other.states
            && self.obstacle_split == other.obstacle_split
            && self.goal_split == other.goal_split
            && match self.states {
                States::Paper => self.theta_band == other.theta_band,
                States::Navigate => self.path_band == other.path_band,
            }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rewards_that_could_overflow_the_values_are_refused_at_their_key() {
        let e = Config::parse("version = 1\n\nagree = 1e308\n").unwrap_err();
        // At the key, the third line's start.
        assert_eq!((e.line, e.column), (3, 1));
        let m = e.message;
        assert!(m.contains("agree") && m.contains("1e308"), "{m}");
        let m = Config::parse("collision_penalty = 2e12")
            .unwrap_err()
            .message;
        assert!(m.contains("collision_penalty"), "{m}");
        assert!(Config::parse("goal_reward = -1e12").is_ok());
        assert!(Config::parse("episodes = 0").is_err());
    }
}
