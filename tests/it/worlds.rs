//! World files: what the reader refuses, and where it says so; generated worlds and
//! the limits of arenas and polygons.

use fzc::sim::{self, episode, Outcome, Supervised};

use crate::sim::{run_all, supervisor};
use crate::support::{code, fzc, root};

#[test]
fn malformed_worlds_are_errors_at_their_line() {
    let text = std::fs::read_to_string(root().join("examples/worlds/fig6_utrap.toml")).unwrap();
    // Cut inside an obstacle table.
    let cut = &text[..text.find("size = [2.0").unwrap() + 8];
    let e = sim::world::file::parse(cut).unwrap_err();
    let line = e.render("fig6_utrap.toml");
    assert!(line.starts_with("fig6_utrap.toml:"), "{line}");
    assert!(line.contains(": error: "), "{line}");
    // A start inside an obstacle names the start and its line.
    let inside = text.replace("position = [1.5, 5.0]", "position = [6.0, 5.0]");
    let e = sim::world::file::parse(&inside).unwrap_err();
    let at = inside.find("[[start]]").unwrap();
    let want = fzc::source::Located::at(&inside, at, "");
    assert_eq!(
        (e.line, e.column),
        (want.line, want.column),
        "{}",
        e.message
    );
    assert!(e.message.contains("start 0"), "{}", e.message);
    for (bad, says) in [
        (text.replace("version = 1", "version = 9"), "version"),
        (text.replace("kind = \"box\"", "kind = \"blob\""), "blob"),
        (text.replace("[goal]", "[goal]\nradius = -1"), "radius"),
        (
            text.replace("size = [2.0, 0.2]", "size = [2.0, 0.0]"),
            "size",
        ),
        (format!("{text}\n[robot]\ndropout = 2\n"), "dropout"),
        // Coordinates and sizes past ±1e6 m: a polygon that would enclose the arena,
        // a disc as large.
        (
            format!("{text}\n[[obstacle]]\nkind = \"polygon\"\npoints = [[-1e160, -1e160], [1e160, -1e160], [1e160, 1e160], [-1e160, 1e160]]\n"),
            "beyond ±1e6 m",
        ),
        (
            format!("{text}\n[[obstacle]]\nkind = \"disc\"\ncenter = [5.0, 5.0]\nradius = 1e160\n"),
            "beyond 1e6 m",
        ),
        (
            text.replace("position = [1.5, 5.0]", "position = [1.5, 2e6]"),
            "beyond ±1e6 m",
        ),
    ] {
        let e = sim::world::file::parse(&bad).unwrap_err();
        assert!(e.message.contains(says), "{says}: {}", e.message);
    }
    let o = fzc(&[
        "check",
        "examples/worlds/fig6_utrap.toml",
        "examples/worlds/fig4_goal.toml",
    ]);
    assert_eq!(code(&o), 0);
}

#[test]
fn a_generated_world_is_read_from_its_generate_table() {
    let w = sim::world::file::parse(
        "version = 1\n[generate]\nfamily = \"u_trap\"\nseed = 4\nstarts = 3\n",
    )
    .unwrap();
    assert_eq!(w.starts.len(), 3);
    assert_eq!(w.obstacles.len(), 3);
    let e = sim::world::file::parse("version = 1\n[generate]\nfamily = \"cave\"\n").unwrap_err();
    assert!(e.message.contains("random_field"), "{}", e.message);
}

#[test]
fn odd_worlds_are_errors_not_panics() {
    let parse = |t: &str| {
        sim::world::file::parse(t)
            .map(|_| ())
            .map_err(|e| e.message)
    };
    let base = "version = 1\n[arena]\nwidth = 6\nheight = 6\n[goal]\nposition = [5, 5]\n[[start]]\nposition = [1, 1]\n";
    // Dotted keys and a sub-table without its parent's header are TOML too.
    let dotted_robot = base.replace("version = 1\n", "version = 1\nrobot.radius = 0.25\n");
    assert_eq!(parse(&dotted_robot), Ok(()));
    assert_eq!(
        parse(&format!("{base}[robot.groups]\nFL = [10]\nFR = [-10]\n")),
        Ok(())
    );
    let dotted = "version = 1\narena.width = 6.0\narena.height = 6.0\ngoal.position = [5, 5]\n[[start]]\nposition = [1, 1]\n";
    assert_eq!(parse(dotted), Ok(()));
    for (text, says) in [
        (
            format!("{base}[[obstacle]]\nkind = \"box\"\ncenter = [3, 3]\nsize = [inf, 0.5]\n"),
            "size",
        ),
        (base.replace("width = 6", "width = 1e300"), "at most"),
        (base.replace("width = 6", "width = nan"), "width"),
        (format!("{base}[robot]\nmax_speed = 5.0\n"), "max_speed"),
        (format!("max_steps = 0\n{base}"), "max_steps"),
        (
            format!("max_steps = 1000000000\n{base}"),
            "from 1 to 864000",
        ),
        (
            "version = 1\nmax_steps = 864001\n[generate]\nfamily = \"maze\"\n".into(),
            "from 1 to 864000",
        ),
        (
            base.replace("position = [5, 5]", "position = [5, 5, 3, 4]"),
            "expected two numbers [x, y], found 4",
        ),
        (
            format!("{base}heading = inf\n"),
            "heading must be a finite number",
        ),
        (
            "version = 1\n[generate]\nfamily = \"random_field\"\n[arena]\nwidth = 3\nheight = 3\n"
                .into(),
            "arena",
        ),
        (
            "version = 1\n[generate]\nfamily = \"corridor\"\n[arena]\nwidth = nan\nheight = 1\n"
                .into(),
            "arena",
        ),
        (
            "version = 1\n[generate]\nfamily = \"u_trap\"\nstarts = 100000000\n".into(),
            "starts",
        ),
        (
            "version = 1\n[generate]\nfamily = \"random_field\"\nobstacles = 4294967295\n".into(),
            "obstacles",
        ),
    ] {
        let e = parse(&text).unwrap_err();
        assert!(e.contains(says), "{says}: {e}");
    }
    // A problem in a table points at its line.
    let text = format!("{base}\n[robot]\nmax_speed = 5.0\n");
    let e = sim::world::file::parse(&text).unwrap_err();
    assert!(e.render("w.toml").starts_with("w.toml:10:1: error:"));
}

/// Every prefix of every shipped world, and seeded byte changes, read without a panic;
/// an error always points inside the text.
#[test]
fn damaged_worlds_never_panic() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(5);
    for (name, text) in fzc::embedded::WORLDS {
        let mut cases: Vec<String> = (0..text.len())
            .step_by(3)
            .filter(|&i| text.is_char_boundary(i))
            .map(|i| text[..i].to_string())
            .collect();
        let bytes = text.as_bytes();
        let alphabet = b"[]=\"., 0123456789-einfa\n#";
        for _ in 0..300 {
            let mut b = bytes.to_vec();
            for _ in 0..2 {
                let i = rng.random_range(0..b.len());
                b[i] = alphabet[rng.random_range(0..alphabet.len())];
            }
            if let Ok(s) = String::from_utf8(b) {
                cases.push(s);
            }
        }
        for case in &cases {
            if let Err(e) = sim::world::file::parse(case) {
                let lines = case.split('\n').count();
                assert!(
                    e.line >= 1 && e.line <= lines && e.column >= 1,
                    "{name}: {e:?}"
                );
                let _ = e.render(name);
            }
        }
    }
}

/// The memory of hits is bounded whatever the arena: a 10 km arena gets coarse cells
/// (and the goal's own bearing for `path_error`), not terabytes.
#[test]
fn a_huge_arena_keeps_the_memory_bounded() {
    let text = "version = 1\n[arena]\nwidth = 10000.0\nheight = 10000.0\n[goal]\nposition = [5000.0, 5000.0]\n[[start]]\nposition = [4990.0, 5000.0]\n";
    let w = sim::world::file::parse(text).unwrap();
    let rig = supervisor(&w);
    let mut pilot = Supervised::new(vec![true; rig.behaviour_count()]);
    let e = &run_all(&w, &rig, &mut pilot, 0)[0];
    assert_eq!(e.outcome, Outcome::Arrived, "{}", episode::summary_line(e));
}

/// Polygons at their limits: a ring written closed is the polygon it closes, and one of
/// more than 10,000 points is an error at its obstacle, while one of 10,000 is accepted.
#[test]
fn polygons_closed_and_at_their_limit() {
    let dir = crate::support::scratch_dir("polygons");
    let world = |points: &str| {
        format!(
            "version = 1\n[arena]\nwidth = 40\nheight = 40\n[goal]\nposition = [38, 38]\n\
             [[start]]\nposition = [2, 2]\nheading = 0\n[[obstacle]]\nkind = \"polygon\"\npoints = [{points}]\n"
        )
    };
    let ring = |n: usize| {
        (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                let r = if k % 2 == 0 { 5.0 } else { 4.0 };
                format!("[{:.6}, {:.6}]", 20.0 + r * a.cos(), 20.0 + r * a.sin())
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let check = |name: &str, text: String| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        fzc(&["check", &path.to_string_lossy()])
    };
    let closed = check(
        "closed.toml",
        world("[10, 10], [14, 10], [12, 13], [10, 10]"),
    );
    assert_eq!(
        code(&closed),
        0,
        "{}",
        String::from_utf8_lossy(&closed.stderr)
    );
    assert_eq!(code(&check("ten_thousand.toml", world(&ring(10_000)))), 0);
    let over = check("too_many.toml", world(&ring(10_002)));
    assert_eq!(code(&over), 1);
    let err = String::from_utf8_lossy(&over.stderr);
    assert!(
        err.contains("too_many.toml:10:1") && err.contains("at most 10000 points"),
        "{err}"
    );
}

/// An error about a key of a world is at that key's line, however far into an array of
/// tables it is: the second start's, the third obstacle's, a dotted table's.
#[test]
fn world_errors_are_at_the_line_of_their_key() {
    let text = std::fs::read_to_string(root().join("examples/worlds/fig10_crowded.toml")).unwrap();
    let line_of = |t: &str, needle: &str| t[..t.find(needle).unwrap()].matches('\n').count() + 1;
    let at = |t: &str| {
        let e = sim::world::file::parse(t).unwrap_err();
        let rendered = e.render("w.toml");
        let line: usize = rendered.split(':').nth(1).unwrap().parse().unwrap();
        (line, e.message)
    };
    // The third obstacle's `size`, misspelt.
    let third = text.match_indices("size = ").nth(2).unwrap().0;
    let typo = format!("{}sise{}", &text[..third], &text[third + 4..]);
    let (line, message) = at(&typo);
    assert_eq!(line, line_of(&typo, "sise"), "{message}");
    assert!(message.contains("unknown field `sise`"), "{message}");
    // The second start's heading, misspelt, and of the wrong type.
    let second = text.match_indices("heading = 180").next().unwrap().0;
    let typo = format!("{}headin{}", &text[..second], &text[second + 7..]);
    assert_eq!(at(&typo).0, line_of(&typo, "headin ="));
    let wrong = text.replace("heading = 180", "heading = \"south\"");
    assert_eq!(at(&wrong).0, line_of(&wrong, "\"south\""));
    // A value of the wrong type in an obstacle, a field its kind does not take, and one
    // it needs and lacks (at its kind).
    let wrong = text.replacen("size = [1.0, 0.2]", "size = [1.0, \"wide\"]", 1);
    assert_eq!(at(&wrong).0, line_of(&wrong, "\"wide\""));
    let radius = text.replacen("size = [1.0, 0.2]", "radius = 0.5", 1);
    let (line, message) = at(&radius);
    assert_eq!(line, line_of(&radius, "radius = 0.5"), "{message}");
    assert!(
        message.contains("`radius` is not a field of a box obstacle"),
        "{message}"
    );
    let lacking = text.replacen("size = [1.0, 0.2]\n", "", 1);
    let (line, message) = at(&lacking);
    let kind_line = text[..text.find("size = [1.0, 0.2]").unwrap()]
        .matches('\n')
        .count()
        - 1;
    assert_eq!(line, kind_line, "{message}");
    assert!(message.contains("a box obstacle needs `size`"), "{message}");
    // A dotted table's key.
    let dotted = "version = 1\nname = \"d\"\narena.width = 6.0\narena.heigth = 6.0\n";
    assert_eq!(at(dotted).0, 4);
    // An obstacle's kind, misspelt: at its value.
    let kind = text.replacen("kind = \"box\"", "kind = \"boxx\"", 2);
    let (line, message) = at(&kind);
    assert_eq!(line, line_of(&kind, "\"boxx\""), "{message}");
}
