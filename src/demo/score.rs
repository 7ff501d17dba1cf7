//! The demo's scores: each coordinator run over a world's starts, its arrivals,
//! collisions and paths against the shortest.

use super::*;

/// The results of one coordinator over a set of runs.
#[derive(Debug, Default, Clone)]
pub(super) struct Score {
    pub(super) runs: u32,
    pub(super) arrived: u32,
    pub(super) collided: u32,
    /// Path over shortest, of each arrival with a known shortest path.
    pub(super) ratios: Vec<f64>,
    pub(super) time_sum: f64,
    pub(super) clearance_sum: f64,
}

impl Score {
    pub(super) fn merge(&mut self, o: &Score) {
        self.runs += o.runs;
        self.arrived += o.arrived;
        self.collided += o.collided;
        self.ratios.extend(&o.ratios);
        self.time_sum += o.time_sum;
        self.clearance_sum += o.clearance_sum;
    }

    /// `A % (C % collided)`: the shares of runs that arrived and collided.
    pub(super) fn outcomes(&self) -> String {
        let pct = |n: u32| 100.0 * n as f64 / self.runs.max(1) as f64;
        format!(
            "{:.0} % ({:.0} % collided)",
            pct(self.arrived),
            pct(self.collided)
        )
    }

    pub(super) fn add(&mut self, e: &Episode, shortest: Option<f64>) {
        self.runs += 1;
        self.clearance_sum += e.min_clearance;
        match e.outcome {
            Outcome::Arrived => {
                self.arrived += 1;
                self.time_sum += e.steps as f64 * sim::robot::DT;
                if let Some(s) = shortest.filter(|s| *s > 0.0) {
                    self.ratios.push(e.path_length / s);
                }
            }
            Outcome::Collided => self.collided += 1,
            Outcome::Timeout | Outcome::Stalled => {}
        }
    }

    /// The median path over shortest of the arrivals, `–` when none.
    pub(super) fn median_ratio(&self) -> String {
        if self.ratios.is_empty() {
            "–".to_string()
        } else {
            format!("{:.2}", learn::median(&mut self.ratios.clone()))
        }
    }

    pub(super) fn row(&self, name: &str, stable: &str) -> String {
        let pct = |n: u32| 100.0 * n as f64 / self.runs.max(1) as f64;
        let mean = |s: f64, n: u32| {
            if n == 0 {
                "–".to_string()
            } else {
                format!("{:.2}", s / n as f64)
            }
        };
        format!(
            "| {name} | {:.0} % | {:.0} % | {} | {} | {:.2} | {stable} |\n",
            pct(self.arrived),
            pct(self.collided),
            self.median_ratio(),
            mean(self.time_sum, self.arrived),
            self.clearance_sum / self.runs.max(1) as f64,
        )
    }
}

/// Each start's shortest path to the goal.
pub(super) fn shortest_paths(w: &World) -> Vec<Option<f64>> {
    let field = PathField::new(w);
    w.starts.iter().map(|s| field.from(s.position)).collect()
}

/// A coordinator of the comparison.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Who {
    /// Learned with `navigate.toml` on the curriculum.
    Navigator,
    /// `rules/supervisor.fz`, which follows the planned path.
    Navigation,
    Learned,
    OracleFree,
    Supervisor,
    Fusion,
    Random,
    Primitive,
    /// A baseline of [`sim::pilots`], by name.
    Baseline(&'static str),
}

pub(super) const WHO: &[(Who, &str)] = &[
    (Who::Navigator, "learned navigator (navigate.toml)"),
    (Who::Navigation, "navigation supervisor"),
    (
        Who::Learned,
        "paper: learned coordinator (Q over behaviours)",
    ),
    (Who::OracleFree, "paper: learned, oracle-free reward"),
    (Who::Supervisor, "paper: fixed supervisor"),
    (Who::Fusion, "paper: weighted fusion"),
    (Who::Random, "random behaviour"),
    (Who::Primitive, "Q over primitive actions"),
    (Who::Baseline("bug2"), "Bug2 (baseline)"),
    (Who::Baseline("vfh"), "VFH+-style (baseline)"),
    (Who::Baseline("astar"), "A* on the full map (upper bound)"),
];

/// The learners' tables, one per training seed, their configurations, and the rigs:
/// the paper's supervisor and the navigation supervisor.
pub(super) struct Tables<'a> {
    pub(super) paper: &'a Rig,
    pub(super) navigation: &'a Rig,
    pub(super) navigator: Vec<&'a QTable>,
    pub(super) navigate: &'a Config,
    pub(super) learned: Vec<&'a QTable>,
    pub(super) oracle_free: Vec<&'a QTable>,
    pub(super) primitive: Vec<&'a QTable>,
    pub(super) config: &'a Config,
    /// The reward of the learners without an oracle: oracle-free and primitive.
    pub(super) no_oracle: &'a Config,
}

pub(super) fn evaluate(
    w: &World,
    shortest: &[Option<f64>],
    who: Who,
    t: &Tables<'_>,
    (score, steps): (&mut Score, &mut u64),
    record: bool,
) -> Result<Vec<Episode>, String> {
    let mut kept = Vec::new();
    let rig = match who {
        Who::Navigator | Who::Navigation => t.navigation,
        _ => t.paper,
    };
    // A learner runs once per training seed's table; the fixed coordinators once.
    let tables = match who {
        Who::Navigator => &t.navigator,
        Who::Learned => &t.learned,
        Who::OracleFree => &t.oracle_free,
        Who::Primitive => &t.primitive,
        _ => &Vec::new(),
    };
    for k in 0..tables.len().max(1) {
        let q = tables.get(k).copied();
        let map = |q: &QTable, c: &Config| StateMap::new(&rig.signal_names, c, q.decisions.len());
        let mut pilot: Box<dyn Pilot + '_> = match (who, q) {
            (Who::Navigator, Some(q)) => Box::new(Learner::new(
                Table::Fixed(q),
                t.navigate,
                map(q, t.navigate)?,
            )),
            (Who::Learned, Some(q)) => {
                Box::new(Learner::new(Table::Fixed(q), t.config, map(q, t.config)?))
            }
            (Who::OracleFree, Some(q)) => Box::new(Learner::new(
                Table::Fixed(q),
                t.no_oracle,
                map(q, t.no_oracle)?,
            )),
            (Who::Primitive, Some(q)) => Box::new(Primitive::new(
                Table::Fixed(q),
                t.no_oracle,
                map(q, t.no_oracle)?,
            )),
            (Who::Fusion, _) => Box::new(Fusion::new(rig.behaviour_count())),
            (Who::Random, _) => Box::new(RandomPilot),
            (Who::Baseline(name), _) => {
                sim::pilots::by_name(name, w).ok_or_else(|| format!("no baseline {name}"))?
            }
            _ => Box::new(Supervised::new(vec![true; rig.behaviour_count()])),
        };
        let episodes = Sim::new(w).run_all(&mut Runner::new(rig), pilot.as_mut(), 7, record);
        for (e, &best) in episodes.iter().zip(shortest) {
            *steps += e.steps as u64;
            score.add(e, best);
        }
        if record {
            kept.extend(episodes);
        }
    }
    Ok(kept)
}

/// How bad a run is, for picking the worst: a collision, then a run that did not
/// arrive, then the longest path over the shortest.
pub(super) fn badness(e: &Episode, shortest: Option<f64>) -> f64 {
    match e.outcome {
        Outcome::Collided => 3e9,
        Outcome::Stalled | Outcome::Timeout => 2e9,
        Outcome::Arrived => shortest
            .filter(|s| *s > 0.0)
            .map_or(1.0, |s| e.path_length / s),
    }
}
