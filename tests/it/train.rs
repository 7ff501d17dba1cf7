//! `fzc train`: its bytes, resumed runs, several worlds, the supervisor it is given and
//! the experiment files.

use crate::support::{code, fzc, root, scratch_dir};

#[test]
fn fzc_train_repeats_its_bytes_and_refuses_damaged_tables() {
    let dir = scratch_dir("train");
    let p = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let world = "examples/worlds/fig10_crowded.toml";
    let train = |q: &str, curve: &str, seed: &str| {
        let o = fzc(&[
            "train",
            world,
            "--episodes",
            "30",
            "--seed",
            seed,
            "-o",
            q,
            "--curve",
            curve,
        ]);
        assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    };
    train(&p("a.json"), &p("a.csv"), "3");
    train(&p("b.json"), &p("b.csv"), "3");
    let read = |f: &str| std::fs::read(dir.join(f)).unwrap();
    assert!(read("a.json") == read("b.json"), "Q.json differs");
    assert!(read("a.csv") == read("b.csv"), "CURVE.csv differs");
    let curve = String::from_utf8(read("a.csv")).unwrap();
    let mut lines = curve.lines();
    assert_eq!(
        lines.next(),
        Some("episode,start,steps,final_distance,path_length,reward,oracle_agreement,epsilon,outcome")
    );
    assert_eq!(lines.count(), 30);
    // The learned table runs as a coordinator, and resumes.
    let o = fzc(&["sim", world, "--q", &p("a.json"), "--out", &p("sim")]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 2);
    let o = fzc(&[
        "train",
        world,
        "--episodes",
        "2",
        "--init",
        &p("a.json"),
        "-o",
        &p("c.json"),
    ]);
    assert_eq!(code(&o), 0);
    let resumed = fzc::learn::QTable::parse(&String::from_utf8(read("c.json")).unwrap()).unwrap();
    assert_eq!(resumed.episodes, 32);
    // Truncated, not JSON, or another format: an error at a line, never a panic.
    let text = String::from_utf8(read("a.json")).unwrap();
    for (name, bad) in [
        ("cut.json", text[..text.len() / 3].to_string()),
        ("junk.json", "\u{0}\u{1}garbage".to_string()),
        ("other.json", text.replace("fzc-qtable", "something-else")),
    ] {
        std::fs::write(dir.join(name), bad).unwrap();
        let o = fzc(&["sim", world, "--q", &p(name)]);
        assert_eq!(code(&o), 1, "{name}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(&format!("{name}:")) && err.contains("error:"),
            "{err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn resuming_keeps_the_schedule_and_takes_the_current_rules() {
    let dir = scratch_dir("resume");
    let p = |f: &str| dir.join(f).to_string_lossy().into_owned();
    let world = "examples/worlds/fig10_crowded.toml";
    let o = fzc(&["train", world, "--episodes", "5", "-o", &p("a.json")]);
    assert_eq!(code(&o), 0);
    // Pretend it was learned against another text of the rules.
    let text = std::fs::read_to_string(dir.join("a.json")).unwrap();
    let q = fzc::learn::QTable::parse(&text).unwrap();
    let stale = text.replace(&q.rules[0].hash, "0000000000000000");
    std::fs::write(dir.join("stale.json"), &stale).unwrap();
    let o = fzc(&["sim", world, "--q", &p("stale.json"), "--out", &p("sim")]);
    assert_eq!(code(&o), 0);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("warning"),
        "warns"
    );
    let o = fzc(&[
        "train",
        world,
        "--episodes",
        "3",
        "--init",
        &p("stale.json"),
        "-o",
        &p("b.json"),
        "--curve",
        &p("b.csv"),
    ]);
    assert_eq!(code(&o), 0);
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning"));
    let b =
        fzc::learn::QTable::parse(&std::fs::read_to_string(dir.join("b.json")).unwrap()).unwrap();
    assert_eq!(
        b.rules, q.rules,
        "the resumed table takes the current hashes"
    );
    assert_eq!(b.episodes, 8);
    // ε goes on from episode 6 of the table: 0.97⁵.
    let curve = std::fs::read_to_string(dir.join("b.csv")).unwrap();
    let eps: f64 = curve
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(7)
        .unwrap()
        .parse()
        .unwrap();
    assert!((eps - 0.97f64.powi(5)).abs() < 1e-6, "{eps}");
    // An experiment that splits the states differently is refused.
    std::fs::write(dir.join("exp.toml"), "obstacle_split = 0.4\n").unwrap();
    let o = fzc(&[
        "train",
        world,
        "--episodes",
        "1",
        "--init",
        &p("b.json"),
        "--config",
        &p("exp.toml"),
        "-o",
        &p("c.json"),
    ]);
    assert_eq!(code(&o), 1);
    // Parameters out of range, in an experiment or a table, are located errors.
    std::fs::write(dir.join("bad.toml"), "alpha = 0.2\nobstacle_split = -1\n").unwrap();
    let o = fzc(&[
        "train",
        world,
        "--config",
        &p("bad.toml"),
        "-o",
        &p("d.json"),
    ]);
    assert_eq!(code(&o), 1);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("bad.toml:2:1: error:") && err.contains("obstacle_split"),
        "{err}"
    );
    let bad_q = text.replace("\"alpha\": 0.2", "\"alpha\": 7.0");
    std::fs::write(dir.join("bad.json"), bad_q).unwrap();
    let o = fzc(&["sim", world, "--q", &p("bad.json"), "--out", &p("sim")]);
    assert_eq!(code(&o), 1);
    assert!(String::from_utf8_lossy(&o.stderr).contains("alpha"));
    // The demo with rules that are not there is an IO error.
    let o = fzc(&["demo", "--rules", &p("no-such-dir"), "--out", &p("demo")]);
    assert_eq!(code(&o), 2);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `fzc train` learns on several world files, each one world or a generated `count`,
/// taking every start of every world in turn; `fzc sim` runs every world of a count.
#[test]
fn fzc_train_learns_on_several_worlds() {
    let dir = scratch_dir("train-many");
    let p = |f: &str| dir.join(f).to_string_lossy().into_owned();
    std::fs::write(
        dir.join("rooms.toml"),
        "version = 1\nmax_steps = 400\n[generate]\nfamily = \"rooms\"\nseed = 3\ncount = 2\n",
    )
    .unwrap();
    let o = fzc(&[
        "train",
        &p("rooms.toml"),
        "examples/worlds/fig4_goal.toml",
        "--episodes",
        "12",
        "-o",
        &p("q.json"),
        "--curve",
        &p("curve.csv"),
    ]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    // Two rooms worlds of one start each, then fig4's eight starts: ten in turn.
    let curve = std::fs::read_to_string(dir.join("curve.csv")).unwrap();
    let starts: Vec<&str> = curve
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(
        starts,
        ["0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "0", "1"]
    );
    let o = fzc(&[
        "sim",
        &p("rooms.toml"),
        "--q",
        &p("q.json"),
        "--out",
        &p("sim"),
    ]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let names: Vec<&str> = out.lines().map(|l| l.split(':').next().unwrap()).collect();
    assert_eq!(names, ["rooms-3", "rooms-4"], "{out}");
    assert!(dir.join("sim/rooms-3/start_0.csv").exists());
}

/// `examples/experiments/paper.toml` is the paper's experiment: every value the default
/// that `fzc train` runs without `--config`.
#[test]
fn the_paper_experiment_file_is_the_default() {
    let path = "examples/experiments/paper.toml";
    let text = std::fs::read_to_string(root().join(path)).unwrap();
    let mut c = fzc::learn::Config::parse(&text).unwrap();
    // The file names its supervisor from where it lies.
    c.supervisor = fzc::check::resolve_path(path, &c.supervisor);
    assert_eq!(c, fzc::learn::Config::default());
}

/// Run from anywhere: the experiment names its supervisor from where it lies, the
/// table from where it is written, and `fzc sim --q` finds the rules from the table
/// alone, in another directory, with no warning. The navigation states are the
/// paper's 96 for each of the four behaviours.
#[test]
fn a_navigation_table_finds_its_rules_from_anywhere() {
    let tmp = crate::support::scratch_dir("navtable");
    let run = |dir: &std::path::Path, args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args(args)
            .current_dir(dir)
            .output()
            .unwrap()
    };
    let at = |p: &str| root().join(p).to_string_lossy().into_owned();
    std::fs::create_dir(tmp.as_path().join("out")).unwrap();
    let o = run(
        tmp.as_path(),
        &[
            "train",
            &at("examples/worlds/curriculum/1_open.toml"),
            &at("examples/worlds/curriculum/3_corridor.toml"),
            "--config",
            &at("examples/experiments/navigate.toml"),
            "--episodes",
            "16",
            "-o",
            "out/q.json",
        ],
    );
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("trained 16 episodes"));
    let q = fzc::learn::QTable::parse(
        &std::fs::read_to_string(tmp.as_path().join("out/q.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(q.states.len(), 4 * fzc::learn::STATES);
    assert_eq!(q.parameters.states, fzc::learn::States::Navigate);
    // From the table's folder (here absolute: the two share only the root).
    let sup = std::path::Path::new(&q.parameters.supervisor);
    assert_eq!(
        tmp.as_path().join("out").join(sup).canonicalize().unwrap(),
        root().join("rules/supervisor.fz").canonicalize().unwrap()
    );
    // From the table's own folder, and from the crate root.
    let q_path = tmp
        .as_path()
        .join("out/q.json")
        .to_string_lossy()
        .into_owned();
    for dir in [tmp.join("out"), root()] {
        let o = run(
            &dir,
            &[
                "sim",
                &at("examples/worlds/fig4_goal.toml"),
                "--q",
                &q_path,
                "--start",
                "0",
                "--out",
                &tmp.as_path().join("sim").to_string_lossy(),
            ],
        );
        assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
        assert!(
            o.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(String::from_utf8_lossy(&o.stdout).contains("start 0: arrived"));
    }
}

/// `fzc train --supervisor` learns over another supervisor's behaviours than the
/// experiment's, and the table records it (named from the table's folder); a supervisor
/// that cannot be read is an error naming it, and no table is written.
#[test]
fn train_takes_the_supervisor_it_is_given() {
    let tmp = crate::support::scratch_dir("train-supervisor");
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args(args)
            .current_dir(root())
            .output()
            .unwrap()
    };
    let q_path = tmp.join("q.json").to_string_lossy().into_owned();
    let o = run(&[
        "train",
        "examples/worlds/fig4_goal.toml",
        "--supervisor",
        "rules/supervisor.fz",
        "--episodes",
        "2",
        "-o",
        &q_path,
    ]);
    assert_eq!(code(&o), 0, "{}", String::from_utf8_lossy(&o.stderr));
    let q = fzc::learn::QTable::parse(&std::fs::read_to_string(&q_path).unwrap()).unwrap();
    assert_eq!(
        tmp.join(&q.parameters.supervisor).canonicalize().unwrap(),
        root().join("rules/supervisor.fz").canonicalize().unwrap()
    );
    // The experiment's default is the paper's supervisor.
    assert_ne!(
        fzc::learn::Config::default().supervisor,
        "rules/supervisor.fz"
    );
    let missing = tmp.join("none.json").to_string_lossy().into_owned();
    let o = run(&[
        "train",
        "examples/worlds/fig4_goal.toml",
        "--supervisor",
        "rules/no_such_supervisor.fz",
        "--episodes",
        "2",
        "-o",
        &missing,
    ]);
    assert_ne!(code(&o), 0);
    assert!(String::from_utf8_lossy(&o.stderr).contains("rules/no_such_supervisor.fz"));
    assert!(!std::path::Path::new(&missing).exists());
}
