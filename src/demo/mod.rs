//! `fzc demo`: the paper's experiments end to end, and the comparison beyond it. Pure:
//! takes the rules through a [`Loader`], gives back the files to write.

use std::fmt::Write as _;

use plotters::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

mod score;

use score::{badness, evaluate, shortest_paths, Score, Tables, Who, WHO};

use crate::check::Loader;
use crate::figures::{self, err, PALETTE};
use crate::learn::{
    self, Config, CurveRow, Fusion, Learner, Primitive, QTable, RandomPilot, StateMap, Table,
};
use crate::sim::gen::{self, Family, PathField};
use crate::sim::{
    self, episode, Episode, Fixed, Outcome, Pilot, Rig, Runner, Sim, Supervised, World,
};

/// How much the demo runs.
#[derive(Debug, Clone)]
pub struct Options {
    /// Training runs (seeds) per learner.
    pub seeds: u32,
    /// Episodes per training run.
    pub episodes: u32,
    /// Held-out worlds per family.
    pub worlds: usize,
}

impl Options {
    pub fn new(seeds: Option<u32>, full: bool) -> Options {
        Options {
            seeds: seeds.unwrap_or(if full { 10 } else { 5 }).max(1),
            episodes: if full { 300 } else { 200 },
            worlds: if full { 100 } else { 20 },
        }
    }
}

/// Why the demo stopped.
#[derive(Debug)]
pub enum DemoError {
    /// A rule file could not be read.
    Unreadable(String),
    /// Anything else: rules with errors, plans that do not fit, a figure.
    Failed(String),
}

impl From<String> for DemoError {
    fn from(s: String) -> DemoError {
        DemoError::Failed(s)
    }
}

impl std::fmt::Display for DemoError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DemoError::Unreadable(s) | DemoError::Failed(s) => f.write_str(s),
        }
    }
}

/// What the demo made: files by name, and lines for the terminal.
pub struct Made {
    pub files: Vec<(String, String)>,
    pub report: Vec<String>,
    /// Simulated steps, over every episode the demo ran.
    pub steps: u64,
}

/// The held-out families, seeded apart from every training world.
const FAMILIES: &[Family] = &[
    Family::RandomField { obstacles: 10 },
    Family::RandomField { obstacles: 20 },
    Family::RandomField { obstacles: 30 },
    Family::Baffles,
    Family::Corridor,
    Family::UTrap,
    Family::Rooms,
    Family::Maze,
];
const HELD_OUT_SEED: u64 = 10_000;

fn world(name: &str) -> Result<World, String> {
    let text = crate::embedded::world(name).ok_or_else(|| format!("no shipped world {name}"))?;
    sim::world::file::parse(text).map_err(|e| e.render(name))
}

fn compile(path: &str, loader: &mut dyn Loader) -> Result<crate::Compiled, DemoError> {
    crate::compile(path, loader).map_err(|f| match f {
        crate::Failure::Unreadable(why) => {
            DemoError::Unreadable(format!("cannot read \"{path}\": {why}"))
        }
        crate::Failure::Invalid(c) => DemoError::Failed(format!(
            "{path} has errors:\n{}",
            crate::diag::render(&c.diagnostics, &c.sources, false)
        )),
    })
}

fn run_starts(
    w: &World,
    rig: &Rig,
    pilot: &mut dyn Pilot,
    record: bool,
    steps: &mut u64,
) -> Vec<Episode> {
    let episodes = Sim::new(w).run_all(&mut Runner::new(rig), pilot, 0, record);
    *steps += episodes.iter().map(|e| e.steps as u64).sum::<u64>();
    episodes
}

fn lines(episodes: &[Episode]) -> String {
    episodes
        .iter()
        .map(|e| format!("    {}\n", episode::summary_line(e)))
        .collect()
}

/// Trains one learner per seed on the worlds `w`; the tables and curves.
fn train_seeds(
    w: &[World],
    rig: &Rig,
    config: &Config,
    (seeds, episodes): (u32, u32),
    primitive: bool,
    steps: &mut u64,
) -> Result<Vec<(QTable, Vec<CurveRow>)>, String> {
    use rayon::prelude::*;
    // Each seed learns on its own, in parallel; the tables come back in seed order.
    let out: Vec<(QTable, Vec<CurveRow>)> = (0..seeds)
        .into_par_iter()
        .map(|seed| -> Result<(QTable, Vec<CurveRow>), String> {
            let decisions: Vec<String> = if primitive {
                learn::PRIMITIVES.iter().map(|p| p.0.to_string()).collect()
            } else {
                rig.behaviour_names().map(String::from).collect()
            };
            let map = StateMap::new(&rig.signal_names, config, decisions.len())?;
            let mut q = QTable::new(decisions, config.clone(), Vec::new());
            let mut runner = Runner::new(rig);
            let mut sims: Vec<Sim<'_>> = w.iter().map(Sim::new).collect();
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed as u64);
            let curve = if primitive {
                let mut p = Primitive::new(Table::Learn(&mut q), config, map);
                learn::train_pilot(
                    &mut sims,
                    &mut runner,
                    &mut p,
                    config,
                    (0, episodes),
                    &mut rng,
                    |_| {},
                )
            } else {
                learn::train(
                    &mut sims,
                    &mut runner,
                    &mut q,
                    config,
                    episodes,
                    &mut rng,
                    |_| {},
                )?
            };
            Ok((q, curve))
        })
        .collect::<Result<_, _>>()?;
    *steps += out
        .iter()
        .flat_map(|(_, c)| c)
        .map(|r| r.steps as u64)
        .sum::<u64>();
    Ok(out)
}

/// Per-seed stable episodes, and their median ("never" counts as past the end).
fn stability(
    curves: &[&[CurveRow]],
    episodes: u32,
    rule: learn::Stability,
) -> (Vec<Option<u32>>, Option<u32>) {
    let per: Vec<Option<u32>> = curves
        .iter()
        .map(|c| learn::stable_episode(c, rule))
        .collect();
    let mut v: Vec<u32> = per.iter().map(|s| s.unwrap_or(episodes + 1)).collect();
    v.sort_unstable();
    let m = v[v.len() / 2];
    (per, (m <= episodes).then_some(m))
}

/// Runs the demo.
pub fn run(
    o: &Options,
    loader: &mut dyn Loader,
    rules_dir: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Made, DemoError> {
    let path = |f: &str| format!("{rules_dir}/{f}");
    // The paper's figures and learning run the paper's rules; the navigation supervisor
    // and its learner are compared with them on the held-out worlds.
    let sup_path = path("paper/supervisor.fz");
    let goal_path = path("paper/goal.fz");
    let nav_path = path("supervisor.fz");
    let mut files = Vec::new();
    let mut report = Vec::new();
    let mut steps = 0u64;
    let mut summary = String::new();

    // The paper's behaviour figures.
    progress("figures 4, 5 and 6");
    let w4 = world("fig4_goal.toml")?;
    let goal_rig = sim::behaviour_rig(&goal_path, compile(&goal_path, loader)?, &w4.robot)?;
    let fig4 = run_starts(&w4, &goal_rig, &mut Fixed(0), true, &mut steps);
    files.push((
        "fig4_goal.svg".to_string(),
        figures::world::draw(&[figures::world::Panel {
            title: "Fig. 4: goal reaching alone".into(),
            world: &w4,
            episodes: &fig4,
        }])?,
    ));
    report.push(format!("fig4_goal: goal reaching alone\n{}", lines(&fig4)));

    let w5 = world("fig5_wall.toml")?;
    let rig = sim::supervisor_rig(&sup_path, compile(&sup_path, loader)?, &w5.robot)?;
    let n = rig.behaviour_count();
    let with = run_starts(
        &w5,
        &rig,
        &mut Supervised::new(vec![true; n]),
        true,
        &mut steps,
    );
    let mut allowed = vec![true; n];
    if let Some(wf) = rig.behaviour_named("wall_following") {
        allowed[wf] = false;
    }
    let without = run_starts(&w5, &rig, &mut Supervised::new(allowed), true, &mut steps);
    files.push((
        "fig5_wall.svg".to_string(),
        figures::world::draw(&[
            figures::world::Panel {
                title: "Fig. 5: with wall following".into(),
                world: &w5,
                episodes: &with,
            },
            figures::world::Panel {
                title: "Fig. 5: without wall following".into(),
                world: &w5,
                episodes: &without,
            },
        ])?,
    ));
    report.push(format!(
        "fig5_wall: with wall following\n{}  without it\n{}",
        lines(&with),
        lines(&without)
    ));

    let w6 = world("fig6_utrap.toml")?;
    let fig6 = run_starts(
        &w6,
        &rig,
        &mut Supervised::new(vec![true; n]),
        true,
        &mut steps,
    );
    files.push((
        "fig6_utrap.svg".to_string(),
        figures::world::draw(&[figures::world::Panel {
            title: "Fig. 6: out of a U-trap (fixed supervisor)".into(),
            world: &w6,
            episodes: &fig6,
        }])?,
    ));
    report.push(format!("fig6_utrap: fixed supervisor\n{}", lines(&fig6)));

    // Learning on the crowded world.
    progress("learning (Fig. 9)");
    let w10 = world("fig10_crowded.toml")?;
    let config = Config::default();
    // The paper's learners train on the crowded world, each seed's table on its own.
    let on_w10 = |config: &Config, primitive: bool, steps: &mut u64| {
        train_seeds(
            std::slice::from_ref(&w10),
            &rig,
            config,
            (o.seeds, o.episodes),
            primitive,
            steps,
        )
    };
    let trained = on_w10(&config, false, &mut steps)?;
    let curves: Vec<&[CurveRow]> = trained.iter().map(|(_, c)| c.as_slice()).collect();
    let stable_of = |t: &[(QTable, Vec<CurveRow>)], episodes: u32| {
        let c: Vec<&[CurveRow]> = t.iter().map(|(_, c)| c.as_slice()).collect();
        stability(&c, episodes, learn::STABILITY)
    };
    let (per_seed, stable) = stable_of(&trained, o.episodes);
    let stable_within = |tolerance: f64| {
        let rule = learn::Stability {
            tolerance,
            ..learn::STABILITY
        };
        stability(&curves, o.episodes, rule).1
    };
    files.push((
        "fig9_learning.svg".to_string(),
        learning_figure(&curves, stable)?,
    ));

    progress("after learning (Fig. 10)");
    let fig10 = {
        let mut runner = Runner::new(&rig);
        let mut s = Sim::new(&w10);
        let e = learn::test_runs(&mut s, &mut runner, &trained[0].0, &config, 0, true)?;
        steps += e.iter().map(|e| e.steps as u64).sum::<u64>();
        e
    };
    files.push((
        "fig10_crowded.svg".to_string(),
        figures::world::draw(&[figures::world::Panel {
            title: "Fig. 10: the crowded world after learning".into(),
            world: &w10,
            episodes: &fig10,
        }])?,
    ));
    report.push(format!(
        "fig10_crowded: learned coordinator (seed 0)\n{}",
        lines(&fig10)
    ));

    // The baselines' learning.
    progress("baselines: oracle-free and primitive-action learning");
    let free_config = Config {
        oracle: false,
        progress: 1000.0,
        collision_penalty: 1500.0,
        ..Config::default()
    };
    let free = on_w10(&free_config, false, &mut steps)?;
    // Primitive actions have no oracle to imitate: the same reward as the oracle-free one.
    let prim = on_w10(&free_config, true, &mut steps)?;
    let (free_per, free_stable) = stable_of(&free, o.episodes);
    let (prim_per, prim_stable) = stable_of(&prim, o.episodes);

    // Navigation: the supervisor that follows the planned path, and a coordinator
    // learned with navigate.toml on the curriculum.
    progress("learning to navigate (navigate.toml, the curriculum)");
    let navigation = sim::supervisor_rig(&nav_path, compile(&nav_path, loader)?, &w10.robot)?;
    let navigate = Config::parse(crate::embedded::NAVIGATE)
        .map_err(|e| e.render("examples/experiments/navigate.toml"))?;
    let mut curriculum = Vec::new();
    for (name, text) in crate::embedded::CURRICULUM {
        curriculum.extend(sim::world::file::parse_all(text).map_err(|e| e.render(name))?);
    }
    let navigator = train_seeds(
        &curriculum,
        &navigation,
        &navigate,
        (o.seeds, navigate.episodes),
        false,
        &mut steps,
    )?;

    // The comparison.
    progress("comparison on the paper's worlds and held-out families");
    let tables = Tables {
        paper: &rig,
        navigation: &navigation,
        navigator: navigator.iter().map(|(q, _)| q).collect(),
        navigate: &navigate,
        learned: trained.iter().map(|(q, _)| q).collect(),
        oracle_free: free.iter().map(|(q, _)| q).collect(),
        primitive: prim.iter().map(|(q, _)| q).collect(),
        config: &config,
        no_oracle: &free_config,
    };
    let show = |s: Option<u32>| {
        s.map(|e| e.to_string())
            .unwrap_or_else(|| format!("not within {}", o.episodes))
    };
    let stable_col = |who: Who| match who {
        Who::Learned => show(stable),
        Who::OracleFree => show(free_stable),
        Who::Primitive => show(prim_stable),
        _ => "–".to_string(),
    };
    let header = "| coordinator | success | collision | path / shortest | time to goal (s) | min clearance (m) | episodes to stable |\n|---|---|---|---|---|---|---|\n";
    let mut sections = String::new();
    let paper_worlds = [
        ("fig5_wall", &w5),
        ("fig6_utrap", &w6),
        ("fig10_crowded (training world)", &w10),
    ];
    for (name, w) in paper_worlds {
        let _ = writeln!(sections, "\n### {name}\n\n{header}");
        sections.pop();
        let shortest = shortest_paths(w);
        for &(who, label) in WHO {
            let mut sc = Score::default();
            evaluate(w, &shortest, who, &tables, (&mut sc, &mut steps), false)?;
            sections.push_str(&sc.row(label, &stable_col(who)));
        }
    }
    use rayon::prelude::*;
    let robot = sim::Robot::default();
    // Every held-out run, per coordinator, for the answers below the tables.
    let mut held_out = vec![Score::default(); WHO.len()];
    for &family in FAMILIES {
        // Each held-out world runs every coordinator, the worlds in parallel; the
        // results are merged in world order, so the numbers do not depend on the
        // threads.
        type WorldRuns = (World, Vec<Score>, Vec<Episode>, Vec<Option<f64>>, u64);
        let runs: Vec<WorldRuns> = (0..o.worlds)
            .into_par_iter()
            .map(|k| -> Result<WorldRuns, String> {
                let (w, paths) = gen::generate_with_paths(&gen::Params {
                    family,
                    seed: HELD_OUT_SEED + k as u64,
                    starts: 1,
                    size: None,
                    max_steps: 1500,
                    robot: robot.clone(),
                })?;
                let shortest: Vec<Option<f64>> = paths.into_iter().map(Some).collect();
                let mut scores = vec![Score::default(); WHO.len()];
                let mut learned = Vec::new();
                let mut steps = 0;
                for (i, &(who, _)) in WHO.iter().enumerate() {
                    let runs = evaluate(
                        &w,
                        &shortest,
                        who,
                        &tables,
                        (&mut scores[i], &mut steps),
                        who == Who::Navigator,
                    )?;
                    learned.extend(runs);
                }
                Ok((w, scores, learned, shortest, steps))
            })
            .collect::<Result<_, String>>()?;
        let mut scores = vec![Score::default(); WHO.len()];
        // The learned coordinator's worst run of the family, drawn below.
        let mut worst: Option<(f64, World, Episode)> = None;
        for (w, world_scores, learned, shortest, world_steps) in runs {
            steps += world_steps;
            for (total, s) in scores.iter_mut().zip(&world_scores) {
                total.merge(s);
            }
            for e in learned {
                let bad = badness(&e, shortest[e.start]);
                if worst.as_ref().is_none_or(|(b, _, _)| bad > *b) {
                    worst = Some((bad, w.clone(), e));
                }
            }
        }
        if let Some((_, w, e)) = worst {
            files.push((
                format!("worst_{}.svg", family.label()),
                figures::world::draw(&[figures::world::Panel {
                    title: format!(
                        "{}: the learned navigator's worst held-out run ({})",
                        w.name,
                        e.outcome.name()
                    ),
                    world: &w,
                    episodes: std::slice::from_ref(&e),
                }])?,
            ));
        }
        let _ = writeln!(
            sections,
            "\n### {} ({} worlds, held out)\n\n{header}",
            family.label(),
            o.worlds
        );
        sections.pop();
        for (i, &(who, label)) in WHO.iter().enumerate() {
            sections.push_str(&scores[i].row(label, &stable_col(who)));
            held_out[i].merge(&scores[i]);
        }
    }
    let held = |who: Who| {
        let i = WHO.iter().position(|(w, _)| *w == who).expect("listed");
        &held_out[i]
    };
    let success = |who: Who| held(who).outcomes();

    let per = |v: &[Option<u32>]| {
        v.iter()
            .map(|s| s.map(|e| e.to_string()).unwrap_or_else(|| "never".into()))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (r_with, r_without) = (&with[0], &without[0]);
    let _ = write!(
        summary,
        "# fzc demo\n\n\
         Budgets: {seeds} training seeds × {eps} episodes per learner on fig10_crowded; {worlds} held-out worlds per family \
         (seeds from {HELD_OUT_SEED}), one start each; 1500 steps per held-out episode. \
         Learning: α = {a}, γ = {g}, ε from {e0} decaying ×{ed} per episode to a floor of {ef} ({expl}). \
         Stable: from the first episode after which, for each start, the median steps of every {win} of its episodes \
         (a failure counting as infinite) is within {tol:.0} % of the median of its last {tail}.\n\n\
         ## The paper's figures\n\n\
         - Fig. 4 (`fig4_goal.svg`): goal reaching alone, {n4} starts: {a4} arrived.\n\
         - Fig. 5 (`fig5_wall.svg`): with wall following {o1} in {s1} steps, path {p1:.2} m, {h1} heading reversals, \
         {w1} behaviour switches; without it {o2} in {s2} steps, path {p2:.2} m, {h2} heading reversals, {w2} behaviour switches.\n\
         - Fig. 6 (`fig6_utrap.svg`): the fixed supervisor {o6} in {s6} steps.\n\
         - Fig. 9 (`fig9_learning.svg`): learning becomes stable at episode {st} (median over seeds; per seed: {ps}; the paper: about 60). \
         The number depends on the band: within 10 % it is {st10}, within 25 % {st25}.\n\
         - Fig. 10 (`fig10_crowded.svg`): after learning, start 0 {o10a} in {s10a} steps, start 1 (an emergency) {o10b} in {s10b} steps.\n\n\
         ## Learning without the supervisor's behaviours\n\n\
         Episodes to become stable, per seed: Q over behaviours {ps}; oracle-free reward {fp}; Q over primitive actions {pp}. \
         Over all held-out worlds the learners arrive in: Q over behaviours {s_learned}, oracle-free reward \
         {s_free}, primitive actions {s_prim}; the fixed supervisor the first imitates, {s_sup}.\n\n\
         ## Navigation\n\n\
         The paper's rules react to what the rays see now. The navigation supervisor (`rules/supervisor.fz`) follows the path \
         planned over the memory of ray hits (`path_error`); the learned navigator is Q-learning with \
         `examples/experiments/navigate.toml` ({nav_seeds} seeds × {nav_eps} episodes on the curriculum of {nav_worlds} generated \
         worlds, `examples/worlds/curriculum/`). Over all held-out worlds they arrive in: the learned navigator {s_nav}, \
         median path / shortest {r_nav}; the navigation supervisor {s_navsup}, {r_navsup}; Bug2 {s_bug2}, {r_bug2}; the paper's \
         learned coordinator {s_learned}. The navigator's \"episodes to stable\" is not given: the rule is per start, and a \
         curriculum runs its later worlds' starts too few times to judge. \
         `worst_FAMILY.svg` draws the learned navigator's worst held-out run of each family.\n\n\
         ## Comparison\n\n\
         Path / shortest is the median over the runs that arrived, time to goal their mean; min clearance is the mean over all \
         runs (0 on collision). The learners run greedily, every training seed's table on every world.\n{sections}",
        seeds = o.seeds,
        eps = o.episodes,
        worlds = o.worlds,
        a = config.alpha,
        g = config.gamma,
        e0 = config.epsilon,
        ed = config.epsilon_decay,
        ef = config.epsilon_floor,
        expl = match config.exploration {
            learn::Exploration::EpsilonGreedy => "ε-greedy",
            learn::Exploration::SupervisorGuided => "supervisor-guided",
        },
        win = learn::STABILITY.window,
        tol = learn::STABILITY.tolerance * 100.0,
        tail = learn::STABILITY.tail,
        n4 = fig4.len(),
        a4 = fig4.iter().filter(|e| e.outcome == Outcome::Arrived).count(),
        o1 = r_with.outcome.name(),
        s1 = r_with.steps,
        p1 = r_with.path_length,
        h1 = episode::heading_reversals(r_with),
        w1 = episode::switches(r_with),
        w2 = episode::switches(r_without),
        o2 = r_without.outcome.name(),
        s2 = r_without.steps,
        p2 = r_without.path_length,
        h2 = episode::heading_reversals(r_without),
        o6 = fig6[0].outcome.name(),
        s6 = fig6[0].steps,
        st = show(stable),
        st10 = show(stable_within(0.10)),
        st25 = show(stable_within(0.25)),
        ps = per(&per_seed),
        o10a = fig10[0].outcome.name(),
        s10a = fig10[0].steps,
        o10b = fig10.get(1).map(|e| e.outcome.name()).unwrap_or("-"),
        s10b = fig10.get(1).map(|e| e.steps).unwrap_or(0),
        fp = per(&free_per),
        s_learned = success(Who::Learned),
        s_nav = success(Who::Navigator),
        s_navsup = success(Who::Navigation),
        s_bug2 = success(Who::Baseline("bug2")),
        r_nav = held(Who::Navigator).median_ratio(),
        r_navsup = held(Who::Navigation).median_ratio(),
        r_bug2 = held(Who::Baseline("bug2")).median_ratio(),
        nav_seeds = o.seeds,
        nav_eps = navigate.episodes,
        nav_worlds = curriculum.len(),
        s_free = success(Who::OracleFree),
        s_prim = success(Who::Primitive),
        s_sup = success(Who::Supervisor),
        pp = per(&prim_per),
    );
    files.push(("summary.md".to_string(), summary));
    report.push(format!(
        "learning stable at episode {} (median over {} seeds)",
        show(stable),
        o.seeds
    ));
    Ok(Made {
        files,
        report,
        steps,
    })
}

/// Fig. 9: steps and final distance to the goal per episode, for each start its median
/// and range over the seeds, the stable episode marked.
fn learning_figure(curves: &[&[CurveRow]], stable: Option<u32>) -> Result<String, String> {
    let n = curves.iter().map(|c| c.len()).min().unwrap_or(0);
    let starts = curves
        .first()
        .map(|c| c.iter().map(|r| r.start).max().unwrap_or(0) + 1)
        .unwrap_or(1);
    // Per start: (episode, min, median, max) over the seeds.
    let series = |start: usize, f: &dyn Fn(&CurveRow) -> f64| -> Vec<(f64, f64, f64, f64)> {
        (0..n)
            .filter(|&k| curves[0][k].start == start)
            .map(|k| {
                let mut v: Vec<f64> = curves.iter().map(|c| f(&c[k])).collect();
                v.sort_by(f64::total_cmp);
                ((k + 1) as f64, v[0], v[v.len() / 2], v[v.len() - 1])
            })
            .collect()
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 640)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (top, bottom) = root.split_vertically(320);
        type Panel<'a, 'b> = (
            &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
            &'static str,
            &'a dyn Fn(&CurveRow) -> f64,
        );
        let steps = |r: &CurveRow| r.steps as f64;
        let dist = |r: &CurveRow| r.final_distance;
        let panels: [Panel<'_, '_>; 2] = [
            (&top, "steps per episode", &steps),
            (&bottom, "distance to goal at the end (m)", &dist),
        ];
        for (area, what, f) in panels {
            let all: Vec<Vec<(f64, f64, f64, f64)>> = (0..starts).map(|s| series(s, f)).collect();
            let ymax = all.iter().flatten().map(|p| p.3).fold(1e-9, f64::max) * 1.05;
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!(
                        "Fig. 9: {what}, median and range over {} seeds",
                        curves.len()
                    ),
                    ("sans-serif", 15),
                )
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(50)
                .build_cartesian_2d(1.0..n.max(2) as f64, 0.0..ymax)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc("episode")
                .y_desc(what)
                .x_label_formatter(&|x| format!("{x:.0}"))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(err)?;
            for (start, pts) in all.iter().enumerate() {
                let c = PALETTE[start % PALETTE.len()];
                let band: Vec<(f64, f64)> = pts
                    .iter()
                    .map(|p| (p.0, p.3))
                    .chain(pts.iter().rev().map(|p| (p.0, p.1)))
                    .collect();
                chart
                    .draw_series(std::iter::once(Polygon::new(band, c.mix(0.18).filled())))
                    .map_err(err)?;
                chart
                    .draw_series(LineSeries::new(
                        pts.iter().map(|p| (p.0, p.2)),
                        c.stroke_width(2),
                    ))
                    .map_err(err)?
                    .label(format!("start {start}: median (band: range)"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                    });
            }
            if let Some(s) = stable {
                let red = RGBColor(214, 39, 40);
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(s as f64, 0.0), (s as f64, ymax)],
                        red.stroke_width(2),
                    )))
                    .map_err(err)?
                    .label(format!("stable from episode {s}"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], red.stroke_width(2))
                    });
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
