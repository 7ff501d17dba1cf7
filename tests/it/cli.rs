//! The command line's contract: exit codes, output streams and formats.

use std::io::Write;
use std::process::{Command, Output, Stdio};

use crate::support::{code, fzc, root, scratch_dir};

pub(crate) fn fzc_stdin(args: &[&str], input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fzc"))
        .args(args)
        .current_dir(root())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("fzc runs");
    child.stdin.take().unwrap().write_all(input).unwrap();
    child.wait_with_output().unwrap()
}

pub(crate) fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const BAD: &str = "tests/data/check/err/E011_unknown_term.fz";
const WARN: &str = "tests/data/check/err/W001_unused_term.fz";

#[test]
fn check_exit_codes() {
    assert_eq!(
        code(&fzc(&["check", "rules/goal.fz", "rules/supervisor.fz"])),
        0
    );
    let bad = fzc(&["check", BAD]);
    assert_eq!(code(&bad), 1);
    assert!(stderr(&bad).contains("error[E011]"), "{}", stderr(&bad));
    assert!(bad.stdout.is_empty(), "diagnostics go to stderr");
    // A missing file is IO: 2, and it wins over errors in other files.
    assert_eq!(code(&fzc(&["check", "no/such/file.fz"])), 2);
    assert_eq!(code(&fzc(&["check", BAD, "no/such/file.fz"])), 2);
    // Warnings alone pass, unless denied.
    assert_eq!(code(&fzc(&["check", WARN])), 0);
    assert_eq!(code(&fzc(&["check", "--deny-warnings", WARN])), 1);
    // Usage errors are 2.
    assert_eq!(code(&fzc(&["check"])), 2);
    assert_eq!(code(&fzc(&["frobnicate"])), 2);
}

/// Every line is one JSON object with every key, for rule files and world files alike
/// (a world error has no code).
#[test]
fn check_json_is_one_object_per_line() {
    let world = scratch_dir("json").join("bad.toml");
    std::fs::write(
        &world,
        "version = 1\nname = \"w\"\n[arena]\nwidth = \"wide\"\n",
    )
    .unwrap();
    let world = world.to_string_lossy().into_owned();
    for file in [BAD, world.as_str()] {
        let o = fzc(&["check", "--message-format", "json", file]);
        assert_eq!(code(&o), 1, "{file}");
        let text = String::from_utf8(o.stdout).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert!(!lines.is_empty(), "{file}");
        for line in lines {
            let v: serde_json::Value = serde_json::from_str(line).expect("each line is JSON");
            for key in [
                "severity", "code", "message", "file", "line", "column", "labels", "notes", "help",
            ] {
                assert!(v.get(key).is_some(), "missing {key} in {line}");
            }
            assert_eq!(v["file"], file);
            assert!(v["line"].as_u64().unwrap() >= 1 && v["column"].as_u64().unwrap() >= 1);
            assert_eq!(v["code"].is_null(), file == world, "{line}");
            for l in v["labels"].as_array().unwrap() {
                for key in ["file", "line", "column", "message"] {
                    assert!(l.get(key).is_some(), "label lacks {key}: {line}");
                }
            }
        }
    }
}

#[test]
fn check_reads_stdin() {
    let text = std::fs::read(root().join(BAD)).unwrap();
    let o = fzc_stdin(&["check", "--color", "never", "-"], &text);
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("error[E011]"));
    let goal = std::fs::read(root().join("rules/goal.fz")).unwrap();
    // The file names "motion.fz", which is not beside standard input: E040, located.
    let o = fzc_stdin(&["check", "--color", "never", "-"], &goal);
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("error[E040]"), "{}", stderr(&o));
}

#[test]
fn colour_follows_the_flag_and_no_color() {
    let always = fzc(&["check", "--color", "always", BAD]);
    assert!(stderr(&always).contains('\u{1b}'), "--color always colours");
    let never = fzc(&["check", "--color", "never", BAD]);
    assert!(!stderr(&never).contains('\u{1b}'));
    // Not a terminal: `auto` does not colour.
    let auto = fzc(&["check", BAD]);
    assert!(!stderr(&auto).contains('\u{1b}'));
}

#[test]
fn explain_prints_every_code() {
    for c in fzc::diag::Code::ALL {
        let o = fzc(&["explain", c.as_str()]);
        assert_eq!(code(&o), 0);
        let out = String::from_utf8(o.stdout).unwrap();
        assert!(
            out.starts_with(c.as_str()) && out.contains(c.title()),
            "{out}"
        );
    }
    assert_eq!(code(&fzc(&["explain", "E999"])), 2);
}

#[test]
fn fll_reads_from_standard_input_too() {
    let fll = std::fs::read(root().join("rules/goal.fll")).unwrap();
    let o = fzc_stdin(
        &[
            "eval",
            "-",
            "--input",
            "distance=2",
            "--input",
            "path_error=-30",
        ],
        &fll,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with("distance path_error steering velocity speed_limit\n"),
        "{text}"
    );
}

#[test]
fn eval_arguments_are_checked() {
    let base = [
        "eval",
        "rules/goal.fz",
        "--input",
        "distance=1",
        "--input",
        "path_error=1",
    ];
    let with = |extra: &[&str]| {
        let mut v: Vec<&str> = base.to_vec();
        v.extend_from_slice(extra);
        code(&fzc(&v))
    };
    assert_eq!(with(&[]), 0);
    assert_eq!(with(&["--decimals", "65536"]), 2);
    assert_eq!(with(&["--explain", "--row", "0"]), 2);
    assert_eq!(with(&["--explain", "--row", "2"]), 2);
    // A missing data file is IO, whatever the rule file holds.
    assert_eq!(code(&fzc(&["eval", BAD, "--data", "no/such.fld"])), 2);
    assert_eq!(
        code(&fzc(&["eval", "rules/goal.fz", "--input", "distance=1"])),
        2
    );
}

/// `fzc bench` reads its data as `fzc eval` does: a header matched by name (a missing
/// input's column is an error), bytes that are not UTF-8 an error at the first, and
/// the rules and the data not both from standard input, refused before either is read.
#[test]
fn bench_reads_data_as_eval_does() {
    let dir = scratch_dir("bench");
    let data = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p.to_string_lossy().into_owned()
    };
    let bench = |d: &str| fzc(&["bench", "rules/goal.fz", "--data", d]);
    let swapped = data("swapped.fld", b"path_error distance\n0 2\n30 1\n");
    let o = bench(&swapped);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let last = String::from_utf8_lossy(&o.stdout)
        .lines()
        .last()
        .unwrap_or("")
        .to_string();
    assert!(last.starts_with("ns per evaluation: "), "{last}");
    let refused: [(&str, &[u8], &str); 2] = [
        (
            "missing.fld",
            b"path_error\n0\n",
            "no column for input `distance`",
        ),
        (
            "bad.fld",
            b"0 1\n\xff 2\n",
            "bad.fld:2:1: error: the file is not valid UTF-8",
        ),
    ];
    // Content errors are 1, as in every reader.
    for (name, text, message) in refused {
        let o = bench(&data(name, text));
        assert_eq!(code(&o), 1, "{name}");
        assert!(stderr(&o).contains(message), "{name}: {}", stderr(&o));
    }
    for cmd in ["bench", "eval"] {
        let o = fzc_stdin(&[cmd, "-", "--data", "-"], b"");
        assert_eq!(code(&o), 2, "{cmd}");
        assert!(
            stderr(&o).contains("both come from standard input"),
            "{cmd}: {}",
            stderr(&o)
        );
    }
}

/// A reader that stops early (`fzc … | head -1`) closes the pipe: fzc ends quietly,
/// by the signal or with 0, never with a panic's 101.
#[test]
fn a_closed_pipe_is_a_quiet_end() {
    use std::io::{BufRead, BufReader};
    let dir = scratch_dir("pipe");
    let data = dir.join("rows.fld");
    let rows: String = (0..200_000)
        .map(|i| format!("{} {}\n", (i % 50) as f64 / 10.0, (i % 360) as f64 - 180.0))
        .collect();
    std::fs::write(&data, format!("distance path_error\n{rows}")).unwrap();
    let commands: [&[&str]; 2] = [
        &["eval", "rules/goal.fz", "--data", data.to_str().unwrap()],
        &["explain", "W004"],
    ];
    for args in commands {
        let mut child = Command::new(env!("CARGO_BIN_EXE_fzc"))
            .args(args)
            .current_dir(root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut first)
            .unwrap();
        assert!(!first.is_empty(), "{args:?} printed nothing");
        // The reader is gone: the rest of fzc's output meets a closed pipe.
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            assert!(
                out.status.code() == Some(0) || out.status.signal() == Some(libc::SIGPIPE),
                "{args:?}: {:?}",
                out.status
            );
        }
    }
}

/// Inputs and outputs at their limits: a read stops at 16 MiB however long the input
/// is, a full disk on standard output is exit 2, and a universe too wide to draw is an
/// error, not a plot that never ends.
#[cfg(target_os = "linux")]
#[test]
fn reads_writes_and_plots_stop_at_their_limits() {
    let started = std::time::Instant::now();
    let o = fzc(&["eval", "rules/goal.fz", "--data", "/dev/zero"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("larger than 16 MiB"), "{}", stderr(&o));
    let dir = scratch_dir("limits");
    let used = dir.join("uses_zero.fz");
    std::fs::write(&used, "engine z\nuse \"/dev/zero\"\n").unwrap();
    let o = fzc(&["check", &used.to_string_lossy()]);
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("larger than 16 MiB"), "{}", stderr(&o));
    assert!(started.elapsed().as_secs() < 20);

    let full = std::fs::File::create("/dev/full").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_fzc"))
        .args(["explain", "E011"])
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("cannot write to standard output"),
        "{}",
        stderr(&o)
    );

    // A full standard error (diagnostics, usage errors) or standard output (help) is
    // exit 2 too, whatever the command's own outcome, and never a panic (101).
    let bad = dir.join("bad.fz");
    std::fs::write(
        &bad,
        "engine b\ninput x: 0 .. 1 {\n    a = triangle(0, 1)\n}\n",
    )
    .unwrap();
    let bad = bad.to_string_lossy().into_owned();
    let full_run = |args: &[&str], stdout: bool| {
        let full = || std::fs::File::create("/dev/full").unwrap();
        let mut c = Command::new(env!("CARGO_BIN_EXE_fzc"));
        c.args(args).current_dir(root());
        if stdout {
            c.stdout(full());
        } else {
            c.stderr(full()).stdout(Stdio::null());
        }
        c.status().unwrap().code()
    };
    for args in [
        &["check", &bad][..],
        &["check", "tests/data/check/err/W001_unused_term.fz"],
        &[
            "eval",
            "rules/goal.fz",
            "--explain",
            "--input",
            "goal_distance=1",
        ],
        &["explain", "E999"],
        &["sim", "--no-such-flag"],
    ] {
        assert_eq!(
            full_run(args, false),
            Some(2),
            "{args:?} with a full stderr"
        );
    }
    for args in [&["--help"][..], &["check", "--help"], &["--version"]] {
        assert_eq!(full_run(args, true), Some(2), "{args:?} with a full stdout");
    }

    let wide = dir.join("wide.fz");
    std::fs::write(
        &wide,
        "engine h\ninput x: -1e308 .. 1e308 {\n    a = triangle(-1e308, 0, 1e308)\n}\n\
         input z: 0 .. 1 {\n    c = triangle(0, 0.5, 1)\n}\n\
         output y: 0 .. 1 {\n    b = triangle(0, 0.5, 1)\n}\n\
         rules {\n    if x is a and z is c then y is b\n}\n",
    )
    .unwrap();
    let svg = dir.join("wide.svg").to_string_lossy().into_owned();
    let wide = wide.to_string_lossy().into_owned();
    for args in [
        &["plot", &wide, "--var", "x", "-o", &svg][..],
        &["plot", &wide, "--surface", &svg, "--x", "x", "--y", "z"][..],
    ] {
        let o = fzc(args);
        assert_eq!(code(&o), 2, "{args:?}");
        assert!(stderr(&o).contains("too wide to plot"), "{}", stderr(&o));
    }
    let o = fzc(&["plot", &wide, "--var", "z", "-o", &svg]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

/// `-o` replaces only what is a file of the user's: a link is followed and stays a link,
/// a 0600 file stays 0600, a pipe or a directory is refused (exit 2), nothing temporary
/// is left behind, and `-o -` is standard output.
#[cfg(unix)]
#[test]
fn writes_respect_what_is_there() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch_dir("writes");
    let real = dir.join("real.fz");
    let link = dir.join("link.fz");
    std::fs::write(&real, "old").unwrap();
    std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o600)).unwrap();
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink("real.fz", &link).unwrap();
    let o = fzc(&["import", "rules/goal.fll", "-o", &link.to_string_lossy()]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let text = std::fs::read_to_string(&real).unwrap();
    assert!(text.contains("engine goal_reaching"), "{text}");
    let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);

    let pipe = dir.join("pipe");
    let _ = std::fs::remove_file(&pipe);
    assert!(Command::new("mkfifo")
        .arg(&pipe)
        .status()
        .unwrap()
        .success());
    for target in [pipe.clone(), dir.clone()] {
        let o = fzc(&["import", "rules/goal.fll", "-o", &target.to_string_lossy()]);
        assert_eq!(code(&o), 2);
        assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
    }
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata(&pipe).unwrap().file_type().is_fifo());
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");

    let o = fzc(&[
        "train",
        "examples/worlds/fig4_goal.toml",
        "--episodes",
        "2",
        "-o",
        "-",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // The table alone on standard output; the summary goes to standard error.
    let q = fzc::learn::QTable::parse(&String::from_utf8_lossy(&o.stdout)).unwrap();
    assert_eq!(q.episodes, 2);
    assert!(
        stderr(&o).starts_with("trained 2 episodes"),
        "{}",
        stderr(&o)
    );
}

/// The exit codes of README's table, the same for every reader: a file whose content is
/// wrong (not UTF-8 included) is 1, one that cannot be read is 2, and so is a usage
/// error.
#[test]
fn every_reader_exits_as_documented() {
    let dir = scratch_dir("exits");
    let file = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p.to_string_lossy().into_owned()
    };
    let bad_utf8 = b"\xff\xfe not text\n";
    let world = "examples/worlds/fig4_goal.toml";
    let cases: Vec<(Vec<String>, i32)> = vec![
        // .fz, .fll, world: content, then not UTF-8.
        (vec!["check".into(), file("bad.fz", b"behaviour {\n")], 1),
        (vec!["check".into(), file("utf.fz", bad_utf8)], 1),
        (
            vec![
                "check".into(),
                file("bad.fll", b"Engine: x\nInputVariable: \n  range: a b\n"),
            ],
            1,
        ),
        (
            vec![
                "check".into(),
                file("bad.toml", b"version = 1\n[arena]\nwidth = -1\n"),
            ],
            1,
        ),
        (vec!["check".into(), file("utf.toml", bad_utf8)], 1),
        // FLD data.
        (
            vec![
                "eval".into(),
                "rules/goal.fz".into(),
                "--data".into(),
                file("bad.fld", b"distance path_error\n1 x\n"),
            ],
            1,
        ),
        (
            vec![
                "eval".into(),
                "rules/goal.fz".into(),
                "--data".into(),
                file("utf.fld", bad_utf8),
            ],
            1,
        ),
        // Q-tables and experiments.
        (
            vec![
                "sim".into(),
                world.into(),
                "--q".into(),
                file("bad.json", b"{\"format\": 3}"),
            ],
            1,
        ),
        (
            vec![
                "sim".into(),
                world.into(),
                "--q".into(),
                file("utf.json", bad_utf8),
            ],
            1,
        ),
        (
            vec![
                "train".into(),
                world.into(),
                "--config".into(),
                file("bad_exp.toml", b"alpha = 7\n"),
                "-o".into(),
                dir.join("q.json").to_string_lossy().into_owned(),
            ],
            1,
        ),
        (
            vec![
                "train".into(),
                world.into(),
                "--config".into(),
                file("utf_exp.toml", bad_utf8),
                "-o".into(),
                dir.join("q.json").to_string_lossy().into_owned(),
            ],
            1,
        ),
        // Unreadable files and usage.
        (
            vec![
                "check".into(),
                dir.join("absent.fz").to_string_lossy().into_owned(),
            ],
            2,
        ),
        (
            vec![
                "eval".into(),
                "rules/goal.fz".into(),
                "--data".into(),
                dir.join("absent.fld").to_string_lossy().into_owned(),
            ],
            2,
        ),
        (
            vec![
                "sim".into(),
                world.into(),
                "--q".into(),
                dir.join("absent.json").to_string_lossy().into_owned(),
            ],
            2,
        ),
        (
            vec![
                "eval".into(),
                "rules/goal.fz".into(),
                "--input".into(),
                "nothing".into(),
            ],
            2,
        ),
    ];
    for (args, want) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = fzc(&args);
        assert_eq!(code(&o), want, "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).is_empty(), "{args:?} says why");
    }
}

/// A run's files are written as one: when one of them cannot be written, none is, and
/// the files of the run before stay as they were.
#[test]
fn a_run_writes_all_its_files_or_none() {
    let dir = scratch_dir("set");
    let q = dir.join("q.json");
    std::fs::write(&q, "old table").unwrap();
    let curve = dir.join("curve.csv");
    let _ = std::fs::remove_file(&curve);
    std::fs::create_dir_all(&curve).unwrap();
    let o = fzc(&[
        "train",
        "examples/worlds/fig4_goal.toml",
        "--episodes",
        "2",
        "-o",
        &q.to_string_lossy(),
        "--curve",
        &curve.to_string_lossy(),
    ]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("nothing of this run was written"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_to_string(&q).unwrap(), "old table");
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// `--data` reads CSV (a header naming the inputs, in any order, comma-separated rows)
/// to the same numbers as FLD; `--format csv` writes the same table with commas.
#[test]
fn eval_reads_and_writes_csv() {
    let dir = scratch_dir("csv");
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    let fld = write("rows.fld", "distance path_error\n2 -30\n0.2 10\n4.5 170\n");
    let csv = write(
        "rows.csv",
        "path_error, distance\n-30,2\n10 , 0.2\n170,4.5\n",
    );
    // A comma on the first line makes CSV of a file with another extension.
    let txt = write("rows.txt", "distance,path_error\n2,-30\n0.2,10\n4.5,170\n");
    let eval = |d: &str, format: &str| {
        let o = fzc(&["eval", "rules/goal.fz", "--data", d, "--format", format]);
        assert_eq!(code(&o), 0, "{d}: {}", stderr(&o));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let from_fld = eval(&fld, "fld");
    assert_eq!(eval(&csv, "fld"), from_fld);
    assert_eq!(eval(&txt, "fld"), from_fld);
    let as_csv = eval(&csv, "csv");
    let header = as_csv.lines().next().unwrap();
    assert_eq!(header, "distance,path_error,steering,velocity,speed_limit");
    assert_eq!(as_csv.replace(',', " "), from_fld);
    assert_eq!(as_csv.lines().count(), 4);
    // Each CSV row is evaluated: the values are fzc's, not copies of the inputs.
    let first: Vec<f64> = as_csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let direct = fzc(&[
        "eval",
        "rules/goal.fz",
        "--input",
        "distance=2",
        "--input",
        "path_error=-30",
    ]);
    let direct: Vec<f64> = String::from_utf8_lossy(&direct.stdout)
        .lines()
        .nth(1)
        .unwrap()
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(first, direct);
    // Content errors are located and exit 1.
    let refused = [
        (
            "short.csv",
            "distance,path_error\n2\n",
            "short.csv:2:1: error: expected 2 comma-separated values",
        ),
        (
            "word.csv",
            "distance,path_error\n2,west\n",
            "word.csv:2:3: error: expected a number, found `west`",
        ),
        (
            "empty.csv",
            "distance,path_error\n2,\n",
            "empty.csv:2:3: error: expected a number, found an empty cell",
        ),
        (
            "missing.csv",
            "distance,heading\n2,1\n",
            "no column for input `path_error`",
        ),
    ];
    for (name, text, message) in refused {
        let o = fzc(&["eval", "rules/goal.fz", "--data", &write(name, text)]);
        assert_eq!(code(&o), 1, "{name}");
        assert!(stderr(&o).contains(message), "{name}: {}", stderr(&o));
    }
}

/// Standard input is FIS when its first line is `[System]` and FCL when it starts with
/// `FUNCTION_BLOCK` (after comments), so `fzc eval -` reads both.
#[test]
fn standard_input_may_be_fis_or_fcl() {
    for file in [
        "tests/data/check/ok/octave_tipper.fis",
        "tests/data/check/ok/jfuzzy_tipper.fcl",
    ] {
        let text = std::fs::read(root().join(file)).unwrap();
        let o = fzc_stdin(
            &["eval", "-", "--input", "service=3", "--input", "food=7"],
            &text,
        );
        assert_eq!(code(&o), 0, "{file}: {}", stderr(&o));
        let by_path = fzc(&["eval", file, "--input", "service=3", "--input", "food=7"]);
        assert_eq!(o.stdout, by_path.stdout, "{file}");
    }
}

/// `fzc eval --data -` answers each row as it arrives: the answer to a row is read
/// before the next row is written, through a pipe, and equals `fzc eval --input`'s.
#[test]
fn eval_answers_each_row_of_standard_input_as_it_arrives() {
    use std::io::{BufRead, BufReader};
    use std::sync::mpsc;
    let mut child = Command::new(env!("CARGO_BIN_EXE_fzc"))
        .args(["eval", "rules/goal.fz", "--data", "-", "--decimals", "12"])
        .current_dir(root())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let (tx, rx) = mpsc::channel();
    let stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            if tx.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    let next = |rx: &mpsc::Receiver<String>| {
        rx.recv_timeout(std::time::Duration::from_secs(20))
            .expect("an answer before the next row is written")
    };
    writeln!(stdin, "# distance and bearing\ndistance path_error").unwrap();
    stdin.flush().unwrap();
    assert_eq!(
        next(&rx),
        "distance path_error steering velocity speed_limit"
    );
    for (d, p) in [(1.0, 30.0), (0.2, -170.0), (4.0, 0.0)] {
        writeln!(stdin, "{d} {p}").unwrap();
        stdin.flush().unwrap();
        let answer = next(&rx);
        let single = fzc(&[
            "eval",
            "rules/goal.fz",
            "--input",
            &format!("distance={d}"),
            "--input",
            &format!("path_error={p}"),
            "--decimals",
            "12",
        ]);
        let expected = String::from_utf8(single.stdout).unwrap();
        assert_eq!(answer, expected.lines().nth(1).unwrap());
    }
    drop(stdin);
    assert!(child.wait().unwrap().success());
}

/// `fzc emit` writes `P.h` and `P.c` (or `P.rs`) into its folder, names them after the
/// engine or `--prefix`, and refuses a prefix that is not an identifier (exit 2) and a
/// file with errors (exit 1).
#[test]
fn emit_writes_the_files_the_contract_names() {
    let dir = scratch_dir("emit-cli");
    let out = dir.join("c");
    let o = fzc(&[
        "emit",
        "rules/goal.fz",
        "--to",
        "c",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let h = std::fs::read_to_string(out.join("goal_reaching.h")).unwrap();
    for needle in [
        "#define GOAL_REACHING_INPUTS 2",
        "#define GOAL_REACHING_OUTPUTS 3",
        "} goal_reaching_state;",
        "void goal_reaching_init(goal_reaching_state *s);",
        "void goal_reaching_eval(goal_reaching_state *s, const double *in, double *out);",
        "extern const char *const goal_reaching_input_names[];",
        "extern const char *const goal_reaching_output_names[];",
    ] {
        assert!(h.contains(needle), "{needle} not in\n{h}");
    }
    assert!(out.join("goal_reaching.c").exists());
    let o = fzc(&[
        "emit",
        "rules/goal.fz",
        "--to",
        "rust",
        "-o",
        out.to_str().unwrap(),
        "--prefix",
        "goal",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let rs = std::fs::read_to_string(out.join("goal.rs")).unwrap();
    assert!(rs.contains("pub struct Goal {"), "{rs}");
    let o = fzc(&[
        "emit",
        "rules/goal.fz",
        "--to",
        "c",
        "-o",
        "x",
        "--prefix",
        "9a",
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("--prefix 9a"), "{}", stderr(&o));
    let bad = dir.join("bad.fz");
    std::fs::write(&bad, "engine e\ninput x: 0 .. 1 { a = triangle(0, 1) }\n").unwrap();
    let o = fzc(&["emit", bad.to_str().unwrap(), "--to", "c", "-o", "x"]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
}

/// A module reached through a link and through its own path is one module: its names
/// are not defined twice (E020).
#[cfg(unix)]
#[test]
fn a_module_through_a_link_is_the_same_module() {
    let dir = scratch_dir("linked_module");
    std::fs::create_dir_all(dir.join("real")).unwrap();
    std::fs::copy(root().join("rules/motion.fz"), dir.join("real/motion.fz")).unwrap();
    let _ = std::fs::remove_file(dir.join("alias"));
    std::os::unix::fs::symlink("real", dir.join("alias")).unwrap();
    let b = dir.join("b.fz");
    std::fs::write(
        &b,
        "behaviour b\nuse \"real/motion.fz\"\nuse \"alias/motion.fz\"\n\
         input distance: 0 .. 10 m {\n    near = ramp(1, 0)\n}\n\
         rules {\n    if distance is near then velocity is Z\n}\n",
    )
    .unwrap();
    let o = fzc(&["check", &b.to_string_lossy()]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

/// 100,000 rules (a complete table of 5 inputs × 10 terms), evaluated within 2 GB of
/// address space, under a summing aggregation (every rule's entry kept) as under the
/// maximum (entries merged by term): the evaluator's scratch grows with the entries an
/// output holds, not with their square.
#[cfg(target_os = "linux")]
#[test]
fn a_hundred_thousand_rules_evaluate_in_bounded_memory() {
    let dir = scratch_dir("hundred_thousand");
    let text = crate::synth::table_engine(5, 10);
    let summed = text.replacen(
        "output y: 0 .. 1 {\n",
        "output y: 0 .. 1 {\n    aggregate algebraic_sum\n",
        1,
    );
    assert_ne!(summed, text);
    for (name, text) in [("max.fz", &text), ("sum.fz", &summed)] {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "ulimit -v 2000000; exec \"$0\" eval \"$1\" {}",
                (1..=5)
                    .map(|i| format!("--input x{i}=0.{i}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            ))
            .arg(env!("CARGO_BIN_EXE_fzc"))
            .arg(&path)
            .output()
            .unwrap();
        assert_eq!(code(&o), 0, "{name}: {}", stderr(&o));
        let out = String::from_utf8_lossy(&o.stdout);
        let y: f64 = out
            .lines()
            .nth(1)
            .and_then(|l| l.split_whitespace().last())
            .unwrap()
            .parse()
            .unwrap();
        assert!((0.0..=1.0).contains(&y), "{name}: y = {y}");
    }
}
