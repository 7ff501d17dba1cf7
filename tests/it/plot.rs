//! `fzc plot`: membership figures, curves and surfaces as SVG, checked against
//! `fzc eval`, and its errors.

use crate::cli::stderr;
use crate::support::{code, fzc, scratch_dir};

#[test]
fn plot_writes_svg_figures() {
    let dir = scratch_dir("plot");
    let var = dir.join("steering.svg");
    let surface = dir.join("surface.svg");
    let v = var.to_str().unwrap();
    let s = surface.to_str().unwrap();
    assert_eq!(
        code(&fzc(&[
            "plot",
            "rules/goal.fz",
            "--var",
            "steering",
            "-o",
            v
        ])),
        0
    );
    let svg = std::fs::read_to_string(&var).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for term in ["R", "RF", "F", "FL", "L"] {
        assert!(
            svg.contains(&format!(">\n{term}\n</text>")),
            "legend names {term}"
        );
    }
    let cmd = [
        "plot",
        "rules/goal.fz",
        "--surface",
        s,
        "--x",
        "distance",
        "--y",
        "path_error",
    ];
    assert_eq!(code(&fzc(&cmd)), 0);
    let first = std::fs::read(&surface).unwrap();
    assert_eq!(code(&fzc(&cmd)), 0);
    assert_eq!(
        first,
        std::fs::read(&surface).unwrap(),
        "the same figure, byte for byte"
    );
    assert_eq!(
        code(&fzc(&["plot", "rules/goal.fz", "--var", "nope", "-o", v])),
        2
    );
    assert_eq!(
        code(&fzc(&[
            "plot",
            "rules/goal.fz",
            "--surface",
            s,
            "--x",
            "distance"
        ])),
        2
    );
    // The surface command with both axes on one input.
    let mut both = cmd;
    both[7] = "distance";
    let same = fzc(&both);
    assert_eq!(code(&same), 2);
    assert!(
        stderr(&same).contains("both `distance`"),
        "{}",
        stderr(&same)
    );
}

/// A tipping engine of three inputs, in `dir`: no term of `service` covers (4, 6), where no
/// rule fires and `tip` has no value; `wait` changes the tip of a poor and of a good
/// service.
fn tip_engine(dir: &std::path::Path) -> String {
    let path = dir.join("tip.fz");
    std::fs::write(
        &path,
        "engine tip\n\
         input service: 0 .. 10 {\n    poor = triangle(0, 0, 4)\n    good = triangle(6, 10, 10)\n}\n\
         input food: 0 .. 10 {\n    bad = triangle(0, 0, 10)\n    tasty = triangle(0, 10, 10)\n}\n\
         input wait: 0 .. 60 s {\n    short = triangle(0, 0, 60)\n    long = triangle(0, 60, 60)\n}\n\
         output tip: 0 .. 30 {\n    low = triangle(0, 5, 10)\n    mid = triangle(10, 15, 20)\n    high = triangle(20, 25, 30)\n}\n\
         rules {\n\
         \x20   if service is poor and food is bad then tip is low\n\
         \x20   if service is good and food is tasty then tip is high\n\
         \x20   if service is good and wait is long then tip is mid\n\
         \x20   if service is poor and wait is short then tip is mid\n\
         }\n",
    )
    .unwrap();
    path.to_string_lossy().into_owned()
}

/// The cells of a surface (every `<rect>` but the background), in order.
fn cells(svg: &str) -> Vec<&str> {
    svg.lines()
        .filter(|l| l.starts_with("<rect"))
        .skip(1)
        .collect()
}

/// The lines a curve draws in the figure's colour, each as its points in pixels.
fn curve_lines(svg: &str) -> Vec<Vec<(i64, i64)>> {
    svg.lines()
        .filter(|l| l.starts_with("<polyline") && l.contains("stroke=\"#1F77B4\""))
        .map(|l| {
            let points = l
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            points
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// `fzc eval FILE --input …`'s value of `column`.
fn eval_value(file: &str, inputs: &[(&str, f64)], column: &str) -> f64 {
    let mut args = vec!["eval".to_string(), file.to_string()];
    for (name, v) in inputs {
        args.push("--input".into());
        args.push(format!("{name}={v}"));
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = fzc(&args);
    assert_eq!(code(&o), 0, "{args:?}: {}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(' ').collect();
    let row: Vec<&str> = lines.next().unwrap().split(' ').collect();
    let k = header.iter().position(|h| *h == column).unwrap();
    fzc::fld::parse_number(row[k]).unwrap()
}

/// A surface over two inputs of a three-input engine holds the third at the middle of its
/// universe and says so, in the figure and on standard error; `--fix` holds it elsewhere,
/// which the figure says and its cells show; `--surface OUT.svg` and `-o OUT.svg` draw the
/// same figure.
#[test]
fn plot_surface_says_where_it_holds_the_other_inputs() {
    let dir = scratch_dir("plot-held");
    let tip = tip_engine(&dir);
    let svg = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let (by_default, at_middle, fixed, legacy) = (
        svg("default.svg"),
        svg("middle.svg"),
        svg("fixed.svg"),
        svg("legacy.svg"),
    );
    let axes = ["plot", tip.as_str(), "--x", "service", "--y", "food"];
    let run = |extra: &[&str]| {
        let mut args = axes.to_vec();
        args.extend_from_slice(extra);
        let o = fzc(&args);
        assert_eq!(code(&o), 0, "{args:?}: {}", stderr(&o));
        stderr(&o)
    };
    let note = run(&["-o", &by_default]);
    assert!(
        note.contains("note: held at the middle of its universe: wait = 30 s;"),
        "{note}"
    );
    assert!(note.contains("--fix NAME=VALUE"), "{note}");
    let quiet = run(&["--fix", "wait=30", "-o", &at_middle]);
    assert!(!quiet.contains("note:"), "nothing held by default: {quiet}");
    run(&["--fix", "wait=5", "-o", &fixed]);
    run(&["--surface", &legacy]);

    let read = |p: &str| std::fs::read_to_string(p).unwrap();
    let (by_default, at_middle, fixed, legacy) = (
        read(&by_default),
        read(&at_middle),
        read(&fixed),
        read(&legacy),
    );
    assert!(by_default.contains(">\nwith wait held at 30 s (middle)\n</text>"));
    assert!(at_middle.contains(">\nwith wait = 30 s\n</text>"));
    assert!(fixed.contains(">\nwith wait = 5 s\n</text>"));
    assert!(!fixed.contains("(middle)"));
    assert!(by_default.contains(">\ntip: tip over service and food\n</text>"));
    assert_eq!(legacy, by_default, "--surface is -o for a surface");
    // Where the third input is held is where the surface is cut.
    assert_eq!(cells(&by_default).len(), 60 * 60 + 100);
    assert_eq!(cells(&at_middle), cells(&by_default));
    let differ = cells(&fixed)
        .iter()
        .zip(cells(&by_default))
        .filter(|(a, b)| *a != b)
        .count();
    assert!(
        differ >= 60 * 30,
        "wait = 5 s changes a poor and a good service's tips: {differ} cells differ"
    );

    // Through the library: the row the surface evaluates.
    let compiled = fzc::compile(&tip, &mut crate::support::DiskLoader).unwrap();
    let plan = &compiled.plan;
    let slice = fzc::figures::rules::Slice::new(plan, &["service", "food"], None, &[("wait", 5.0)])
        .unwrap();
    assert_eq!(slice.axes, [0, 1]);
    assert_eq!(slice.row(plan)[2], 5.0);
    assert_eq!(slice.held.len(), 1);
    assert!(!slice.held[0].by_default);
    let slice = fzc::figures::rules::Slice::new(plan, &["food", "wait"], None, &[]).unwrap();
    assert_eq!(slice.row(plan)[0], 5.0);
    assert_eq!(
        slice.note(plan).as_deref(),
        Some("with service held at 5 (middle)")
    );
}

/// `--x INPUT -o OUT.svg` draws the output against one input: the values `fzc eval`
/// gives at every sample, the axes named with their units, the held input written.
#[test]
fn plot_curve_matches_eval() {
    use fzc::figures::rules::{curve_points, Slice, CURVE_SAMPLES};
    let dir = scratch_dir("plot-curve");
    let path = dir.join("curve.svg");
    let out = path.to_str().unwrap();
    let o = fzc(&["plot", "rules/goal.fz", "--x", "path_error", "-o", out]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("note: held at the middle of its universe: distance = 2.5 m;"),
        "{}",
        stderr(&o)
    );
    let svg = std::fs::read_to_string(&path).unwrap();
    for text in [
        "goal_reaching: steering over path_error",
        "path_error (deg)",
        "steering (deg)",
        "with distance held at 2.5 m (middle)",
    ] {
        assert!(svg.contains(&format!(">\n{text}\n</text>")), "names {text}");
    }

    let compiled = fzc::compile("rules/goal.fz", &mut crate::support::DiskLoader).unwrap();
    let plan = &compiled.plan;
    let slice = Slice::new(plan, &["path_error"], None, &[]).unwrap();
    let points = curve_points(plan, &slice, CURVE_SAMPLES).unwrap();
    assert_eq!(points.len(), 201);
    assert_eq!((points[0].0, points[200].0), (-180.0, 180.0));
    assert_eq!(points[100].0, 0.0);
    for k in [0, 45, 90, 100, 111, 130, 200] {
        let (x, y) = points[k];
        let want = eval_value(
            "rules/goal.fz",
            &[("distance", 2.5), ("path_error", x)],
            "steering",
        );
        assert!(
            (y - want).abs() < 1e-8,
            "path_error {x}: {y} against {want}"
        );
    }
    // The line is the points: one per sample, higher where the value is.
    let lines = curve_lines(&svg);
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0].len(), points.len());
    for (a, pa) in points.iter().zip(&lines[0]) {
        for (b, pb) in points.iter().zip(&lines[0]) {
            if a.1 > b.1 + 1.0 {
                assert!(pa.1 < pb.1, "{a:?} is drawn above {b:?}");
            }
        }
    }
    assert!(lines[0].windows(2).all(|w| w[0].0 <= w[1].0));

    // Another output, the other input fixed.
    let o = fzc(&[
        "plot",
        "rules/goal.fz",
        "--x",
        "path_error",
        "--z",
        "velocity",
        "--fix",
        "distance=0.2",
        "-o",
        out,
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(!stderr(&o).contains("note:"), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains(">\nvelocity (m/s)\n</text>"));
    assert!(svg.contains(">\nwith distance = 0.2 m\n</text>"));
    let slice = Slice::new(
        plan,
        &["path_error"],
        Some("velocity"),
        &[("distance", 0.2)],
    )
    .unwrap();
    let points = curve_points(plan, &slice, CURVE_SAMPLES).unwrap();
    for k in [20, 100, 160] {
        let (x, y) = points[k];
        let want = eval_value(
            "rules/goal.fz",
            &[("distance", 0.2), ("path_error", x)],
            "velocity",
        );
        assert!(
            (y - want).abs() < 1e-8,
            "path_error {x}: {y} against {want}"
        );
    }
}

/// Where no rule fires the output has no value, and the curve leaves a gap there.
#[test]
fn plot_curve_breaks_where_no_rule_fires() {
    use fzc::figures::rules::{curve_points, Slice, CURVE_SAMPLES};
    let dir = scratch_dir("plot-gap");
    let tip = tip_engine(&dir);
    let path = dir.join("gap.svg");
    let o = fzc(&["plot", &tip, "--x", "service", "-o", path.to_str().unwrap()]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("held at the middle of their universes: food = 5, wait = 30 s;"),
        "{}",
        stderr(&o)
    );
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains(">\nwith food held at 5 (middle), wait held at 30 s (middle)\n</text>"));
    assert!(svg.contains("the line breaks where `tip` has no value"));

    let compiled = fzc::compile(&tip, &mut crate::support::DiskLoader).unwrap();
    let plan = &compiled.plan;
    let slice = Slice::new(plan, &["service"], None, &[]).unwrap();
    let points = curve_points(plan, &slice, CURVE_SAMPLES).unwrap();
    for x in [2.0, 5.0, 8.0] {
        let (_, y) = points[(x * 20.0) as usize];
        let want = eval_value(
            &tip,
            &[("service", x), ("food", 5.0), ("wait", 30.0)],
            "tip",
        );
        assert!(
            y == want || (y.is_nan() && want.is_nan()),
            "service {x}: {y} against {want}"
        );
    }
    assert!(points[100].1.is_nan(), "no rule fires at service 5");
    // Two lines: service below 4, and above 6.
    let runs: Vec<usize> = points
        .split(|p| p.1.is_nan())
        .map(<[_]>::len)
        .filter(|n| *n > 0)
        .collect();
    assert_eq!(runs, [80, 80]);
    let lines: Vec<usize> = curve_lines(&svg).iter().map(Vec::len).collect();
    assert_eq!(lines, runs);
}

/// Every flag that names something that is not there, or flags that do not go together:
/// exit 2, a message naming the problem, nothing written.
#[test]
fn plot_errors_name_the_problem() {
    let dir = scratch_dir("plot-errors");
    let tip = tip_engine(&dir);
    let path = dir.join("never.svg");
    let out = path.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["--x", "service", "--fix", "nope=3"],
            "--fix nope=3: no input `nope` (inputs: service, food, wait)",
        ),
        (
            &["--x", "servise"],
            "--x servise: no input `servise` (inputs: service, food, wait); did you mean `service`?",
        ),
        (&["--x", "service", "--y", "nope"], "--y nope: no input `nope`"),
        (
            &["--x", "service", "--z", "nope"],
            "--z nope: no output `nope` (outputs: tip)",
        ),
        (&["--x", "service", "--z", "food"], "`food` is an input, and --z names an output"),
        (&["--x", "tip"], "`tip` is an output, and --x names an input"),
        (
            &["--x", "service", "--fix", "food=lots"],
            "--fix food=lots: expected a number for `food`, found `lots`",
        ),
        (&["--x", "service", "--fix", "wait=nan"], "expected a number for `wait`"),
        (
            &["--x", "service", "--fix", "wait=61"],
            "--fix wait=61: 61 is outside `wait`'s universe 0 .. 60 s",
        ),
        (&["--x", "service", "--fix", "food=-0.5"], "universe 0 .. 10"),
        (
            &["--x", "service", "--y", "food", "--fix", "food=3"],
            "`food` is along the y axis (given by --y)",
        ),
        (
            &["--x", "service", "--fix", "service=3"],
            "`service` is along the x axis (given by --x)",
        ),
        (&["--x", "service", "--fix", "food"], "--fix food: expected NAME=VALUE"),
        (&["--x", "service", "--fix", "=3"], "the name is missing"),
        (
            &["--x", "service", "--fix", "food=3", "--fix", "food=4"],
            "--fix food: given twice (3 and 4)",
        ),
        (&["--var", "tip", "--x", "service"], "--var draws a variable's membership functions and takes -o OUT.svg alone, not --x"),
        (&["--var", "tip", "--fix", "food=3"], "not --fix"),
        (&["--y", "food"], "--y needs --x INPUT"),
        (&["--z", "tip"], "give --var NAME -o OUT.svg"),
        (&["--x", "service", "--y", "service"], "both `service`"),
    ];
    for (flags, message) in cases {
        let mut args = vec!["plot", tip.as_str()];
        args.extend_from_slice(flags);
        args.extend_from_slice(&["-o", out]);
        let o = fzc(&args);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
        assert!(!path.exists(), "{args:?} wrote the figure");
    }
    // Without -o, or with two files.
    let cases: &[(&[&str], &str)] = &[
        (&["--x", "service"], "give -o OUT.svg"),
        (&["--var", "tip"], "--var needs -o OUT.svg"),
        (
            &["--surface", out, "--x", "service", "--y", "food", "-o", out],
            "--surface OUT.svg and -o OUT.svg both name the file to write",
        ),
        (
            &[
                "--surface",
                out,
                "--x",
                "service",
                "--y",
                "food",
                "--output",
                "tip",
            ],
            "(the output the figure shows is --z NAME)",
        ),
        (
            &["--surface", out, "--x", "service"],
            "--surface needs --x INPUT and --y INPUT",
        ),
    ];
    for (flags, message) in cases {
        let mut args = vec!["plot", tip.as_str()];
        args.extend_from_slice(flags);
        let o = fzc(&args);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(message), "{args:?}: {}", stderr(&o));
        assert!(!path.exists(), "{args:?} wrote the figure");
    }
}
