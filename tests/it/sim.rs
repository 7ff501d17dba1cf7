//! The simulator: the shipped worlds and what the paper's figures show, determinism,
//! the demo, pilots, and plans that do not fit the robot.

use fzc::sim::{self, episode, Episode, Fixed, Outcome, Pilot, Rig, Runner, Sim, Supervised};

use crate::support::{code, fzc, root, scratch_dir, DiskLoader};

pub(crate) fn world(name: &str) -> sim::World {
    let text = std::fs::read_to_string(root().join("examples/worlds").join(name)).unwrap();
    sim::world::file::parse(&text).unwrap_or_else(|e| panic!("{}", e.render(name)))
}

pub(crate) fn compiled(path: &str) -> fzc::Compiled {
    fzc::compile(path, &mut DiskLoader).unwrap_or_else(|_| panic!("{path} compiles"))
}

pub(crate) fn supervisor(w: &sim::World) -> Rig {
    sim::supervisor_rig(
        "rules/supervisor.fz",
        compiled("rules/supervisor.fz"),
        &w.robot,
    )
    .unwrap()
}

/// Every start of `w` under `pilot`.
pub(crate) fn run_all(w: &sim::World, rig: &Rig, pilot: &mut dyn Pilot, seed: u64) -> Vec<Episode> {
    Sim::new(w).run_all(&mut Runner::new(rig), pilot, seed, true)
}

pub(crate) fn assert_all_arrive(episodes: &[Episode], what: &str) {
    for e in episodes {
        assert_eq!(
            e.outcome,
            Outcome::Arrived,
            "{what}: {}",
            episode::summary_line(e)
        );
        assert!(
            e.min_clearance > 0.0,
            "{what}: {}",
            episode::summary_line(e)
        );
    }
}

#[test]
fn goal_reaching_alone_arrives_from_every_start_of_fig4() {
    let w = world("fig4_goal.toml");
    assert!(w.starts.len() >= 6 && w.obstacles.is_empty());
    let headings: std::collections::BTreeSet<i64> = w
        .starts
        .iter()
        .map(|s| s.heading.to_degrees().round() as i64)
        .collect();
    assert!(headings.len() >= 6, "different headings: {headings:?}");
    let rig = sim::behaviour_rig("rules/goal.fz", compiled("rules/goal.fz"), &w.robot).unwrap();
    let episodes = run_all(&w, &rig, &mut Fixed(0), 0);
    assert_all_arrive(&episodes, "fig4");
    for e in &episodes {
        // Nothing in the way: the path is not much longer than the straight line.
        let straight = (w.goal - w.starts[e.start].position).norm() - w.arrival_radius;
        assert!(
            e.path_length < straight + 0.5,
            "{}",
            episode::summary_line(e)
        );
    }
}

#[test]
fn the_supervisor_passes_the_wall_the_trap_and_the_crowded_room() {
    for name in ["fig5_wall.toml", "fig6_utrap.toml", "fig10_crowded.toml"] {
        let w = world(name);
        let rig = supervisor(&w);
        let mut pilot = Supervised::new(vec![true; rig.behaviour_count()]);
        let episodes = run_all(&w, &rig, &mut pilot, 0);
        assert_all_arrive(&episodes, name);
        // The wall and the trap are seen and planned around: goal reaching, following
        // the path, drives nearly all the way.
        let total: usize = episodes.iter().map(|e| e.rows.len()).sum();
        let goal = episodes
            .iter()
            .flat_map(|e| &e.rows)
            .filter(|r| rig.behaviour_names().nth(r.choice) == Some("goal_reaching"))
            .count();
        assert!(
            goal * 10 > total * 9,
            "{name}: goal reaching {goal} of {total} steps"
        );
    }
}

#[test]
fn without_wall_following_the_supervisor_never_picks_it() {
    let w = world("fig5_wall.toml");
    let rig = supervisor(&w);
    let wf = rig.behaviour_named("wall_following").unwrap();
    let mut allowed = vec![true; rig.behaviour_count()];
    allowed[wf] = false;
    let episodes = run_all(&w, &rig, &mut Supervised::new(allowed), 0);
    assert!(episodes[0].rows.iter().all(|r| r.choice != wf));
}

#[test]
fn the_same_seed_gives_the_same_bytes_and_another_seed_does_not() {
    let mut w = world("fig10_crowded.toml");
    w.robot.noise = 0.01;
    w.robot.dropout = 0.05;
    let rig = supervisor(&w);
    let csv = |seed| -> Vec<String> {
        let mut p = Supervised::new(vec![true; 4]);
        run_all(&w, &rig, &mut p, seed)
            .iter()
            .map(episode::to_csv)
            .collect()
    };
    let a = csv(7);
    assert_eq!(a, csv(7));
    assert_ne!(a, csv(8));
}

#[test]
fn fzc_sim_prints_a_line_per_start_and_writes_its_files() {
    let dir = scratch_dir("sim");
    let run = |out: &str| {
        fzc(&[
            "sim",
            "examples/worlds/fig10_crowded.toml",
            "--supervisor",
            "rules/supervisor.fz",
            "--out",
            out,
        ])
    };
    let (a, b) = (dir.join("a"), dir.join("b"));
    let o = run(a.to_str().unwrap());
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2);
    for (i, l) in lines.iter().enumerate() {
        let prefix = format!("start {i}: arrived steps=");
        assert!(l.starts_with(&prefix), "{l}");
        assert!(l.contains(" path=") && l.ends_with(" m"), "{l}");
    }
    assert_eq!(code(&run(b.to_str().unwrap())), 0);
    for f in ["start_0.csv", "start_1.csv", "world.svg"] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(x == y, "{f} differs between two runs");
    }
    let csv = std::fs::read_to_string(a.join("start_0.csv")).unwrap();
    assert!(csv.starts_with("step,t,x,y,theta,behaviour,steering,velocity,FL,FR,LU,RU,LD,RD\n"));
    let svg = std::fs::read_to_string(a.join("world.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("goal_reaching"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fzc_sim_refuses_what_does_not_fit() {
    let w = "examples/worlds/fig5_wall.toml";
    let o = fzc(&[
        "sim",
        w,
        "--supervisor",
        "rules/supervisor.fz",
        "--without",
        "walls",
    ]);
    assert_eq!(code(&o), 2);
    assert!(String::from_utf8_lossy(&o.stderr).contains("wall_following"));
    let o = fzc(&["sim", w, "--behaviour", "rules/goal.fz", "--start", "3"]);
    assert_eq!(code(&o), 2);
    let o = fzc(&["sim", w, "--behaviour", "rules/supervisor.fz"]);
    assert_eq!(code(&o), 1);
    let o = fzc(&[
        "sim",
        "examples/worlds/missing.toml",
        "--behaviour",
        "rules/goal.fz",
    ]);
    assert_eq!(code(&o), 2);
}

#[test]
fn plans_that_do_not_fit_the_robot_fail_when_bound() {
    let robot = sim::Robot::default();
    // What does not fit is found when checking (E028, E024), and again by the rig of a
    // plan that was not checked as a behaviour.
    let bind = |text: &str| {
        let loader = &mut fzc::check::MemoryLoader::new().with("b.fz", text);
        let c = match fzc::compile("b.fz", loader) {
            Ok(c) => c,
            Err(fzc::Failure::Invalid(checked)) => {
                let codes: Vec<&str> = checked
                    .diagnostics
                    .iter()
                    .map(|d| d.code.as_str())
                    .collect();
                let messages: Vec<&str> = checked
                    .diagnostics
                    .iter()
                    .map(|d| d.message.as_str())
                    .collect();
                return Err(format!("{codes:?} {messages:?}"));
            }
            Err(e) => panic!("{e:?}"),
        };
        sim::behaviour_rig("b.fz", c, &robot).map(|_| ())
    };
    let motion =
        "output steering: -45 .. 45 deg { L = triangle(0, 45, 45) R = triangle(-45, -45, 0) }\n\
                  output velocity: 0 .. 0.5 m/s { S = triangle(0, 0.2, 0.5) }\n";
    let ok = format!("behaviour b\ninput distance: 0 .. 10 m {{ far = ramp(0, 10) }}\n{motion}rules {{ if distance is far then steering is L and velocity is S }}\n");
    assert_eq!(bind(&ok), Ok(()));
    let unknown = ok.replace("distance", "altitude");
    let e = bind(&unknown).unwrap_err();
    assert!(
        e.contains("E028") && e.contains("`altitude` is no robot signal"),
        "{e}"
    );
    let no_velocity = format!(
        "behaviour b\ninput distance: 0 .. 10 m {{ far = ramp(0, 10) }}\n{}rules {{ if distance is far then steering is L }}\n",
        motion.lines().next().unwrap().to_string() + "\n"
    );
    let e = bind(&no_velocity).unwrap_err();
    assert!(
        e.contains("E028") && e.contains("no output `velocity`"),
        "{e}"
    );
    let metres = ok.replace("-45 .. 45 deg", "-45 .. 45 m");
    let e = bind(&metres).unwrap_err();
    assert!(e.contains("E024") && e.contains("steering"), "{e}");
}

#[test]
fn every_shipped_rule_file_and_world_is_embedded() {
    use fzc::embedded::{CURRICULUM, RULES, WORLDS};
    // Names under `dir`, subfolders' as `sub/name`, except those listed apart.
    fn files(dir: &std::path::Path, prefix: &str, ext: &str, out: &mut Vec<String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let e = e.unwrap();
            let name = format!("{prefix}{}", e.file_name().to_string_lossy());
            if e.file_type().unwrap().is_dir() && name != "curriculum" {
                files(&e.path(), &format!("{name}/"), ext, out);
            } else if name.ends_with(ext) {
                out.push(name);
            }
        }
    }
    for (dir, list, ext) in [
        ("rules", RULES, ".fz"),
        ("examples/worlds", WORLDS, ".toml"),
        ("examples/worlds/curriculum", CURRICULUM, ".toml"),
    ] {
        let mut on_disk = Vec::new();
        files(&root().join(dir), "", ext, &mut on_disk);
        on_disk.sort();
        let mut embedded: Vec<String> = list.iter().map(|(n, _)| n.to_string()).collect();
        embedded.sort();
        assert_eq!(on_disk, embedded, "{dir}");
        for (name, text) in list {
            let file = std::fs::read_to_string(root().join(dir).join(name)).unwrap();
            assert_eq!(&file, text, "{dir}/{name}");
        }
    }
    let navigate =
        std::fs::read_to_string(root().join("examples/experiments/navigate.toml")).unwrap();
    assert_eq!(navigate, fzc::embedded::NAVIGATE);
}

#[test]
fn the_demo_writes_every_figure_and_the_summary() {
    let o = fzc::demo::Options {
        seeds: 2,
        episodes: 12,
        worlds: 1,
    };
    let mut loader = fzc::embedded::rules_loader();
    let made = fzc::demo::run(&o, &mut loader, "rules", &mut |_| {}).unwrap();
    let names: Vec<&str> = made.files.iter().map(|(n, _)| n.as_str()).collect();
    let families = [
        "random_field_10",
        "random_field_20",
        "random_field_30",
        "baffles",
        "corridor",
        "u_trap",
        "rooms",
        "maze",
    ];
    let mut expected: Vec<String> = [
        "fig4_goal.svg",
        "fig5_wall.svg",
        "fig6_utrap.svg",
        "fig9_learning.svg",
        "fig10_crowded.svg",
    ]
    .map(String::from)
    .to_vec();
    // The learned coordinator's worst held-out run of each family.
    expected.extend(families.iter().map(|f| format!("worst_{f}.svg")));
    expected.push("summary.md".into());
    assert_eq!(names, expected);
    for (name, text) in &made.files {
        if name.ends_with(".svg") {
            assert!(
                text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
                "{name}"
            );
        }
    }
    let summary = &made.files.last().unwrap().1;
    for family in families {
        assert!(
            summary.contains(&format!("### {family} (1 worlds, held out)")),
            "{family}"
        );
    }
    for who in [
        "learned coordinator",
        "fixed supervisor",
        "weighted fusion",
        "random behaviour",
        "Q over primitive actions",
        "oracle-free",
    ] {
        assert!(summary.contains(who), "{who}");
    }
    // The same budget gives the same files.
    let again = fzc::demo::run(&o, &mut loader, "rules", &mut |_| {}).unwrap();
    assert!(made.files == again.files);
}

#[test]
fn plans_writing_one_memory_in_two_dimensions_fail_when_bound() {
    let robot = sim::Robot::default();
    let behaviour = |name: &str, unit: &str| {
        let text = format!(
            "behaviour {name}\ninput distance: 0 .. 10 m {{ far = ramp(0, 10) }}\n\
             output steering: -45 .. 45 deg {{ L = triangle(0, 45, 45) }}\n\
             output velocity: 0 .. 0.5 m/s {{ S = triangle(0, 0.2, 0.5) }}\n\
             memory output mark: 0 .. 1 {unit} {{ on = triangle(0, 1, 1) }}\n\
             rules {{ if distance is far then steering is L and velocity is S and mark is on }}\n"
        );
        let loader = &mut fzc::check::MemoryLoader::new().with("b.fz", &text);
        fzc::compile("b.fz", loader).expect("compiles").plan
    };
    let rig = fzc::sim::Rig::new(
        vec![
            ("a".into(), behaviour("a", "m")),
            ("b".into(), behaviour("b", "deg")),
        ],
        None,
        &robot,
    );
    let e = rig.unwrap_err();
    assert!(e.contains("`mark`") && e.contains("cannot be both"), "{e}");
    assert!(fzc::sim::Rig::new(
        vec![
            ("a".into(), behaviour("a", "m")),
            ("b".into(), behaviour("b", "cm"))
        ],
        None,
        &robot
    )
    .is_ok());
}

/// Over generated worlds of every family, with every kind of pilot: the run never
/// leaves the arena or enters an obstacle without ending `collided`, moves no faster
/// than the robot can, and reports what the rows show.
#[test]
fn episodes_keep_their_invariants_in_generated_worlds() {
    use fzc::learn::{Fusion, RandomPilot};
    use fzc::sim::gen::{self, Family};
    let robot = sim::Robot::default();
    let c = fzc::compile("rules/supervisor.fz", &mut fzc::embedded::rules_loader()).unwrap();
    let rig = sim::supervisor_rig("rules/supervisor.fz", c, &robot).unwrap();
    let families = [
        Family::RandomField { obstacles: 25 },
        Family::Corridor,
        Family::UTrap,
        Family::Maze,
    ];
    for (k, family) in families.into_iter().enumerate() {
        let mut w = gen::generate(&gen::Params {
            family,
            seed: 77 + k as u64,
            starts: 2,
            size: None,
            max_steps: 400,
            robot: robot.clone(),
        })
        .unwrap();
        w.robot.noise = 0.02;
        w.robot.dropout = 0.05;
        let mut pilots: Vec<Box<dyn Pilot>> = vec![
            Box::new(Supervised::new(vec![true; 4])),
            Box::new(Fusion::new(4)),
            Box::new(RandomPilot),
        ];
        for pilot in &mut pilots {
            for e in run_all(&w, &rig, pilot.as_mut(), k as u64) {
                let line = episode::summary_line(&e);
                assert_eq!(e.rows.len(), e.steps as usize, "{line}");
                let mut travelled = 0.0;
                let mut points: Vec<_> = e.rows.iter().map(|r| r.state.position).collect();
                points.push(e.final_state.position);
                for (a, b) in points.iter().zip(&points[1..]) {
                    let step = (b - a).norm();
                    assert!(step <= w.robot.max_speed * 0.1 + 1e-12, "{line}: {step}");
                    travelled += step;
                }
                assert!((travelled - e.path_length).abs() < 1e-9, "{line}");
                for p in &points[..points.len() - 1] {
                    let clear = w.scene.clearance(p) - w.robot.radius;
                    assert!(clear > 0.0, "{line}: inside something at {p:?}");
                    assert!(e.min_clearance <= clear + 1e-12, "{line}");
                }
                let last = w.scene.clearance(&e.final_state.position) - w.robot.radius;
                match e.outcome {
                    Outcome::Collided => assert!(last <= 0.0 && e.min_clearance == 0.0),
                    Outcome::Arrived => {
                        assert!(e.final_distance <= w.arrival_radius, "{line}")
                    }
                    Outcome::Timeout => assert_eq!(e.steps, w.max_steps, "{line}"),
                    Outcome::Stalled => {
                        assert!(
                            e.steps >= episode::STALL_STEPS && e.steps < w.max_steps,
                            "{line}"
                        )
                    }
                }
            }
        }
    }
}

/// The shipped supervisor on generated worlds of every family, seeds the rules were not
/// tuned on, with sensor noise and dropout: every start arrives, none collides. (The
/// full measurement, 20 worlds a family, is in the demo's table; this keeps a small
/// sample of it true.)
#[test]
fn the_supervisor_navigates_generated_worlds_of_every_family() {
    let mut failures = Vec::new();
    let families = [
        ("random_field", Some(30)),
        ("baffles", None),
        ("corridor", None),
        ("u_trap", None),
        ("rooms", None),
        ("maze", None),
    ];
    for (family, obstacles) in families {
        let text = format!(
            "version = 1\nmax_steps = 2000\n[robot]\nnoise = 0.01\ndropout = 0.02\n[generate]\nfamily = \"{family}\"\nseed = 9100\ncount = 3\n{}",
            obstacles.map(|n| format!("obstacles = {n}\n")).unwrap_or_default()
        );
        let worlds = sim::world::file::parse_all(&text).unwrap();
        assert_eq!(worlds.len(), 3);
        let rig = supervisor(&worlds[0]);
        for w in &worlds {
            let mut pilot = Supervised::new(vec![true; rig.behaviour_count()]);
            for e in run_all(w, &rig, &mut pilot, 0) {
                if e.outcome != Outcome::Arrived {
                    failures.push(format!("{}: {}", w.name, episode::summary_line(&e)));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A robot that makes no progress toward its goal (here one that only turns on the
/// spot) ends `stalled` after the stated time, long before a huge step limit.
#[test]
fn no_progress_ends_stalled() {
    let text = "version = 1\nmax_steps = 864000\n[arena]\nwidth = 8.0\nheight = 6.0\n[goal]\nposition = [6.0, 3.0]\n[[start]]\nposition = [1.0, 3.0]\n";
    let w = sim::world::file::parse(text).unwrap();
    let mut loader = fzc::check::MemoryLoader::new();
    let spin = "behaviour spin\ninput distance: 0 .. 20 m { far = ramp(0, 1) }\noutput steering: -45 .. 45 deg { L = triangle(15, 45, 45) }\noutput velocity: -0.1 .. 0.5 m/s { Z = triangle(-0.1, 0, 0.1) }\nrules { if distance is far then steering is L and velocity is Z }\n";
    loader
        .files
        .insert("spin.fz".into(), spin.as_bytes().to_vec());
    let c = fzc::compile("spin.fz", &mut loader).unwrap_or_else(|_| panic!("spin.fz compiles"));
    let rig = sim::behaviour_rig("spin.fz", c, &w.robot).unwrap();
    let e = &run_all(&w, &rig, &mut Fixed(0), 0)[0];
    assert_eq!(e.outcome, Outcome::Stalled, "{}", episode::summary_line(e));
    assert_eq!(
        e.steps,
        episode::STALL_STEPS,
        "{}",
        episode::summary_line(e)
    );
    assert!(episode::summary_line(e).contains(": stalled steps="));
}

/// A goal walled in on every side cannot be reached: once the robot has seen the walls
/// all round, it has no path, turns on the spot and ends `stalled`, without touching a
/// wall and long before the largest step limit.
#[test]
fn a_walled_in_goal_ends_stalled() {
    let mut text = String::from(
        "version = 1\nmax_steps = 864000\n[arena]\nwidth = 8.0\nheight = 6.0\n[goal]\nposition = [6.0, 3.0]\n[[start]]\nposition = [1.0, 3.0]\n",
    );
    let corners = [(5.0, 2.0), (7.0, 2.0), (7.0, 4.0), (5.0, 4.0)];
    for i in 0..4 {
        let (a, b) = (corners[i], corners[(i + 1) % 4]);
        text += &format!(
            "[[obstacle]]\nkind = \"segment\"\nfrom = [{}, {}]\nto = [{}, {}]\n",
            a.0, a.1, b.0, b.1
        );
    }
    let w = sim::world::file::parse(&text).unwrap();
    let rig = supervisor(&w);
    let mut pilot = Supervised::new(vec![true; rig.behaviour_count()]);
    let e = &run_all(&w, &rig, &mut pilot, 0)[0];
    assert_eq!(e.outcome, Outcome::Stalled, "{}", episode::summary_line(e));
    assert!(
        e.min_clearance > 0.0 && e.steps < 5000,
        "{}",
        episode::summary_line(e)
    );
}

/// The baselines drive in the same simulator: `fzc sim --pilot NAME` prints the same
/// lines; A* over the whole map (the upper bound) reaches the goal round the wall of
/// fig5 without touching it; an unknown name is a usage error.
#[test]
fn baselines_run_as_pilots() {
    let dir = scratch_dir("pilots");
    for pilot in ["bug2", "vfh", "astar"] {
        let out = dir.join(pilot).to_string_lossy().into_owned();
        let o = fzc(&[
            "sim",
            "examples/worlds/fig5_wall.toml",
            "--pilot",
            pilot,
            "--out",
            &out,
        ]);
        assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
        let line = String::from_utf8_lossy(&o.stdout).into_owned();
        assert!(line.starts_with("start 0: "), "{pilot}: {line}");
        if pilot == "astar" {
            assert!(line.contains(": arrived "), "{line}");
        }
        let csv = std::fs::read_to_string(dir.join(pilot).join("start_0.csv")).unwrap();
        assert!(csv.lines().nth(1).unwrap().contains(&format!(",{pilot},")));
    }
    let o = fzc(&[
        "sim",
        "examples/worlds/fig5_wall.toml",
        "--pilot",
        "dijkstra",
    ]);
    assert_eq!(code(&o), 2);
    assert!(String::from_utf8_lossy(&o.stderr).contains("bug2, vfh, astar"));
}

/// Experiments run their episodes on every core, and merge in a fixed order: the demo's
/// files and a multi-world `fzc sim` are the same bytes on 1 thread and on 4.
#[test]
fn the_bytes_do_not_depend_on_the_threads() {
    let demo = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let o = fzc::demo::Options {
                seeds: 2,
                episodes: 6,
                worlds: 2,
            };
            let mut loader = fzc::embedded::rules_loader();
            fzc::demo::run(&o, &mut loader, "rules", &mut |_| {})
                .unwrap()
                .files
        })
    };
    assert!(
        demo(1) == demo(4),
        "the demo's files differ between 1 and 4 threads"
    );
    let dir = scratch_dir("threads");
    let world = dir.join("rooms.toml");
    std::fs::write(
        &world,
        "version = 1\nmax_steps = 300\n[generate]\nfamily = \"rooms\"\nseed = 11\ncount = 4\n",
    )
    .unwrap();
    let run = |threads: &str| {
        let out = dir.join(format!("out{threads}"));
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args([
                "sim",
                world.to_str().unwrap(),
                "--supervisor",
                "rules/supervisor.fz",
            ])
            .arg("--out")
            .arg(&out)
            .current_dir(root())
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
        let csv = std::fs::read(out.join("rooms-13/start_0.csv")).unwrap();
        (o.stdout, csv)
    };
    assert!(
        run("1") == run("4"),
        "fzc sim differs between 1 and 4 threads"
    );
}

/// `--behaviour` runs a behaviour: a module, which has no rules, is refused by name.
#[test]
fn a_module_is_no_behaviour_to_run() {
    let o = fzc(&[
        "sim",
        "examples/worlds/fig4_goal.toml",
        "--behaviour",
        "rules/motion.fz",
    ]);
    assert_eq!(code(&o), 1);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("`rules/motion.fz` is a module"), "{err}");
}

/// Without `--config` and away from the repository, the paper's shipped supervisor is
/// its built-in copy; a table learned so runs beside it quietly, and from elsewhere
/// saying which copy it uses.
#[test]
fn the_shipped_supervisor_serves_where_it_is_not_on_disk() {
    let dir = scratch_dir("shipped");
    let world = root().join("examples/worlds/fig4_goal.toml");
    let world = world.to_string_lossy();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let o = run(&["train", &world, "--episodes", "2", "-o", "q.json"]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(&["sim", &world, "--q", "q.json", "--start", "0", "--out", "o"]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let q = dir.join("q.json").to_string_lossy().into_owned();
    let out = dir.join("o").to_string_lossy().into_owned();
    let o = fzc(&["sim", &world, "--q", &q, "--start", "0", "--out", &out]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("using the built-in copy of rules/paper/supervisor.fz"),
        "{err}"
    );
    assert!(!err.contains("learned against other rules"), "{err}");
}

/// `fzc sim --profile NAME` evaluates every plan under that profile: a behaviour run so
/// drives as its file with `profile NAME` written in does, and a supervisor's run
/// changes with it.
#[test]
fn sim_evaluates_under_the_profile_it_is_given() {
    let tmp = crate::support::scratch_dir("sim-profile");
    for f in ["goal.fz", "motion.fz"] {
        std::fs::copy(root().join("rules").join(f), tmp.join(f)).unwrap();
    }
    let goal = std::fs::read_to_string(tmp.join("goal.fz")).unwrap();
    let written = goal.replacen(
        "behaviour goal_reaching\n",
        "behaviour goal_reaching\nprofile fuzzylite6\n",
        1,
    );
    assert_ne!(written, goal);
    std::fs::write(tmp.join("goal_fl6.fz"), written).unwrap();
    let world = root().join("examples/worlds/fig4_goal.toml");
    let run = |rules: &str, profile: Option<&str>, out: &str| {
        let mut args = vec![
            "sim".to_string(),
            world.to_string_lossy().into_owned(),
            "--out".into(),
            tmp.join(out).to_string_lossy().into_owned(),
        ];
        args.extend(rules.split(' ').map(String::from));
        if let Some(p) = profile {
            args.extend(["--profile".to_string(), p.to_string()]);
        }
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args(&args)
            .current_dir(&tmp)
            .output()
            .unwrap();
        assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(tmp.join(out).join("start_0.csv")).unwrap()
    };
    let given = run("--behaviour goal.fz", Some("fuzzylite6"), "given");
    assert_eq!(given, run("--behaviour goal_fl6.fz", None, "written"));
    assert_ne!(given, run("--behaviour goal.fz", None, "own"));
    let supervisor = root()
        .join("rules/supervisor.fz")
        .to_string_lossy()
        .into_owned();
    let sup = format!("--supervisor {supervisor}");
    assert_ne!(
        run(&sup, Some("fuzzylite6"), "sup-fl6"),
        run(&sup, None, "sup-own")
    );
}
