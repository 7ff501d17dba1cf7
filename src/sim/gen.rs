//! Seeded world generators for families of worlds (random fields, baffled and thin-wall
//! corridors, U-traps, rooms, mazes), each checked for solvability, and the grid shortest
//! path that checks it.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::robot::Robot;
use super::world::{Shape, Start, World, DEFAULT_ARRIVAL_RADIUS};

/// A family of worlds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Discs and boxes scattered between the starts and the goal.
    RandomField { obstacles: u32 },
    /// An open arena crossed by baffles from alternating sides.
    Baffles,
    /// A straight or L-shaped corridor of thin walls, 0.55 to 1.2 m wide.
    Corridor,
    /// A U-shaped trap of thin walls opening toward the start, the goal behind it.
    UTrap,
    /// A grid of 2 × 2 or 3 × 3 rooms of thin walls, joined by 0.7 to 0.9 m doorways.
    Rooms,
    /// A perfect maze on a grid of cells, start and goal in opposite corners.
    Maze,
}

pub(crate) const FAMILIES: &[&str] = &[
    "random_field",
    "baffles",
    "corridor",
    "u_trap",
    "rooms",
    "maze",
];

impl Family {
    /// The family named `name`; `obstacles` is the count for a random field.
    pub fn parse(name: &str, obstacles: Option<u32>) -> Result<Family, String> {
        let family = match name {
            "random_field" => Family::RandomField {
                obstacles: obstacles.unwrap_or(20),
            },
            "baffles" => Family::Baffles,
            "corridor" => Family::Corridor,
            "u_trap" => Family::UTrap,
            "rooms" => Family::Rooms,
            "maze" => Family::Maze,
            _ => {
                return Err(format!(
                    "unknown world family `{name}`; the families are {}",
                    FAMILIES.join(", ")
                ))
            }
        };
        if obstacles.is_some() && !matches!(family, Family::RandomField { .. }) {
            return Err(format!(
                "`obstacles` is a count for random_field, not for {name}"
            ));
        }
        Ok(family)
    }

    /// The smallest arena the family's layout fits in, m.
    pub(crate) fn smallest_arena(self) -> (f64, f64) {
        match self {
            Family::RandomField { .. } => (6.0, 3.0),
            Family::Baffles => (7.0, 2.5),
            Family::Corridor => (10.0, 8.0),
            Family::UTrap => (12.0, 8.0),
            Family::Rooms => (7.0, 7.0),
            Family::Maze => (3.2, 3.2),
        }
    }

    /// A short name for tables: `random_field_20`, `corridor`, …
    pub fn label(self) -> String {
        match self {
            Family::RandomField { obstacles } => format!("random_field_{obstacles}"),
            Family::Baffles => "baffles".into(),
            Family::Corridor => "corridor".into(),
            Family::UTrap => "u_trap".into(),
            Family::Rooms => "rooms".into(),
            Family::Maze => "maze".into(),
        }
    }
}

/// What to generate.
#[derive(Debug, Clone)]
pub struct Params {
    pub family: Family,
    pub seed: u64,
    pub starts: u32,
    /// The arena's width and height; the family's own when `None`.
    pub size: Option<(f64, f64)>,
    pub max_steps: u32,
    pub robot: Robot,
}

/// The most starts and random-field obstacles a generated world takes.
pub(crate) const MAX_STARTS: u32 = 100;
pub(crate) const MAX_OBSTACLES: u32 = 2000;
/// The largest side of a generated arena, m (the solvability grid has 5 cm cells).
pub(crate) const MAX_GENERATED_SIDE: f64 = 100.0;

/// Tries this many layouts before giving up on a solvable one.
const ATTEMPTS: u64 = 64;

/// A solvable world of the family: every start reaches the goal on the grid.
pub fn generate(p: &Params) -> Result<World, String> {
    generate_with_paths(p).map(|(w, _)| w)
}

/// [`generate`], with each start's shortest path on the grid that proved it solvable.
pub(crate) fn generate_with_paths(p: &Params) -> Result<(World, Vec<f64>), String> {
    if !(1..=MAX_STARTS).contains(&p.starts) {
        return Err(format!(
            "a generated world takes 1 to {MAX_STARTS} starts, not {}",
            p.starts
        ));
    }
    if let Family::RandomField { obstacles } = p.family {
        if obstacles > MAX_OBSTACLES {
            return Err(format!(
                "a random field takes at most {MAX_OBSTACLES} obstacles, not {obstacles}"
            ));
        }
    }
    let (min_w, min_h) = p.family.smallest_arena();
    if let Some((w, h)) = p.size {
        let fits = w.is_finite() && h.is_finite() && w >= min_w && h >= min_h;
        if !fits || w > MAX_GENERATED_SIDE || h > MAX_GENERATED_SIDE {
            return Err(format!(
                "a {} world needs an arena from {min_w} × {min_h} m to {MAX_GENERATED_SIDE} × {MAX_GENERATED_SIDE} m, not {w} × {h}",
                p.family.label()
            ));
        }
    }
    let mut last = String::new();
    for attempt in 0..ATTEMPTS {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(
            p.seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add(attempt),
        );
        let layout = match p.family {
            Family::RandomField { obstacles } => random_field(&mut rng, p, obstacles),
            Family::Baffles => baffles(&mut rng, p),
            Family::Corridor => corridor(&mut rng, p),
            Family::UTrap => u_trap(&mut rng, p),
            Family::Rooms => rooms(&mut rng, p),
            Family::Maze => maze(&mut rng, p),
        };
        let Some((size, obstacles, goal, starts)) = layout else {
            last = "no room for the starts".into();
            continue;
        };
        let name = format!("{}-{}", p.family.label(), p.seed);
        match World::new(
            name,
            size,
            obstacles,
            goal,
            DEFAULT_ARRIVAL_RADIUS,
            starts,
            p.max_steps,
            p.robot.clone(),
        ) {
            Ok(w) => {
                let field = PathField::new(&w);
                let paths: Option<Vec<f64>> =
                    w.starts.iter().map(|s| field.from(s.position)).collect();
                if let Some(paths) = paths {
                    return Ok((w, paths));
                }
                last = "no path from a start to the goal".into();
            }
            Err(e) => last = e.message,
        }
    }
    Err(format!(
        "no solvable {} world in {ATTEMPTS} attempts (last: {last})",
        p.family.label()
    ))
}

type Layout = ((f64, f64), Vec<Shape>, Point2<f64>, Vec<Start>);

/// Up to `n` starts in the rectangle `[x0, x1] × [y0, y1]` with clearance, random headings.
fn starts_in(
    rng: &mut Xoshiro256PlusPlus,
    n: u32,
    area: ([f64; 2], [f64; 2]),
    obstacles: &[Shape],
    clear: f64,
) -> Option<Vec<Start>> {
    let mut out: Vec<Start> = Vec::new();
    for _ in 0..n * 50 {
        if out.len() == n as usize {
            break;
        }
        let p = Point2::new(
            rng.random_range(area.0[0]..area.0[1]),
            rng.random_range(area.1[0]..area.1[1]),
        );
        if obstacles.iter().all(|o| far_from(o, &p, clear))
            && out.iter().all(|s| (s.position - p).norm() > 0.5)
        {
            let heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            out.push(Start {
                position: p,
                heading,
            });
        }
    }
    (out.len() == n as usize).then_some(out)
}

/// Whether `p` is at least `clear` from the shape's bounding circle (cheap and safe).
fn far_from(shape: &Shape, p: &Point2<f64>, clear: f64) -> bool {
    let (c, r) = shape.bounding_circle();
    (p - c).norm() - r >= clear
}

fn random_field(rng: &mut Xoshiro256PlusPlus, p: &Params, n: u32) -> Option<Layout> {
    let (w, h) = p.size.unwrap_or((10.0, 10.0));
    let goal = Point2::new(w - 1.0, rng.random_range(1.0..h - 1.0));
    let start_area = ([0.5, 1.5], [0.6, h - 0.6]);
    let mut obstacles = Vec::new();
    let mut tries = 0u64;
    while obstacles.len() < n as usize && tries < n as u64 * 100 {
        tries += 1;
        let c = Point2::new(
            rng.random_range(2.0..w - 2.0),
            rng.random_range(0.4..h - 0.4),
        );
        let shape = if rng.random_bool(0.5) {
            Shape::Disc {
                centre: c,
                radius: rng.random_range(0.15..0.4),
            }
        } else {
            Shape::Box {
                centre: c,
                size: Vector2::new(rng.random_range(0.3..0.8), rng.random_range(0.3..0.8)),
                angle: rng.random_range(0.0..std::f64::consts::PI),
            }
        };
        // Keep the goal free and leave gaps a robot fits through between obstacles.
        if !far_from(&shape, &goal, 0.7) {
            continue;
        }
        let gap = 2.0 * p.robot.radius + 0.1;
        let (c1, r1) = shape.bounding_circle();
        if obstacles.iter().all(|o: &Shape| {
            let (c2, r2) = o.bounding_circle();
            (c1 - c2).norm() - r1 - r2 >= gap
        }) {
            obstacles.push(shape);
        }
    }
    let starts = starts_in(rng, p.starts, start_area, &obstacles, p.robot.radius + 0.3)?;
    Some(((w, h), obstacles, goal, starts))
}

fn baffles(rng: &mut Xoshiro256PlusPlus, p: &Params) -> Option<Layout> {
    let (w, h) = p.size.unwrap_or((12.0, 4.0));
    let mut obstacles = Vec::new();
    let baffles = rng.random_range(2..=4);
    let spacing = (w - 4.0) / baffles as f64;
    let mut from_bottom = rng.random_bool(0.5);
    for i in 0..baffles {
        let x = 2.5 + spacing * (i as f64 + rng.random_range(0.2..0.8));
        let len = h * rng.random_range(0.45..0.6);
        let y = if from_bottom {
            len / 2.0
        } else {
            h - len / 2.0
        };
        obstacles.push(Shape::Box {
            centre: Point2::new(x, y),
            size: Vector2::new(0.2, len),
            angle: 0.0,
        });
        from_bottom = !from_bottom;
    }
    let goal = Point2::new(w - 0.8, rng.random_range(0.8..h - 0.8));
    let starts = starts_in(
        rng,
        p.starts,
        ([0.5, 1.5], [0.6, h - 0.6]),
        &obstacles,
        p.robot.radius + 0.3,
    )?;
    Some(((w, h), obstacles, goal, starts))
}

/// A thin wall from `a` to `b`.
fn wall(a: (f64, f64), b: (f64, f64)) -> Shape {
    Shape::Segment {
        from: Point2::new(a.0, a.1),
        to: Point2::new(b.0, b.1),
    }
}

/// Points the starts at the goal.
fn facing(starts: Vec<Start>, goal: Point2<f64>) -> Vec<Start> {
    starts
        .into_iter()
        .map(|s| Start {
            heading: (goal - s.position).y.atan2((goal - s.position).x),
            ..s
        })
        .collect()
}

fn corridor(rng: &mut Xoshiro256PlusPlus, p: &Params) -> Option<Layout> {
    let (w, h) = p.size.unwrap_or((12.0, 8.0));
    let width = rng.random_range(0.55..1.2);
    let half = width / 2.0;
    let x0: f64 = rng.random_range(1.0..2.5);
    let bent = rng.random_bool(0.5);
    let mut obstacles = Vec::new();
    let (goal, start_area);
    if bent {
        // Along +x, then up or down to the goal.
        let up = rng.random_bool(0.5);
        let y0 = if up {
            rng.random_range(1.0..h * 0.4)
        } else {
            rng.random_range(h * 0.6..h - 1.0)
        };
        let xc = rng.random_range((x0 + 3.0).min(w - 1.5)..(w - 1.5));
        let (sy, y_end) = if up { (1.0, h - 0.6) } else { (-1.0, 0.6) };
        let leg = (y_end - y0).abs();
        let y2 = y0 + sy * rng.random_range(leg * 0.6..leg);
        // The outer wall runs below (or above) the first leg and outside the second.
        obstacles.push(wall((x0, y0 - sy * half), (xc + half, y0 - sy * half)));
        obstacles.push(wall((xc + half, y0 - sy * half), (xc + half, y2)));
        obstacles.push(wall((x0, y0 + sy * half), (xc - half, y0 + sy * half)));
        obstacles.push(wall((xc - half, y0 + sy * half), (xc - half, y2)));
        goal = Point2::new(xc, y2 - sy * rng.random_range(0.4..1.0));
        start_area = ([x0 - 0.8, x0 + 0.6], [y0 - 0.05, y0 + 0.05]);
    } else {
        let y0 = rng.random_range(1.0..h - 1.0);
        let x1 = rng.random_range((x0 + 4.0).min(w - 1.0)..(w - 0.8));
        obstacles.push(wall((x0, y0 - half), (x1, y0 - half)));
        obstacles.push(wall((x0, y0 + half), (x1, y0 + half)));
        goal = Point2::new(
            x1 - rng.random_range(-0.3f64..1.0).min(x1 - x0 - 1.0),
            y0 + rng.random_range(-0.05..0.05),
        );
        start_area = ([x0 - 0.8, x0 + 0.6], [y0 - 0.05, y0 + 0.05]);
    }
    if goal.x >= w - 0.3 || goal.x <= 0.3 {
        return None;
    }
    let clear = p.robot.radius + 0.05;
    let starts = starts_in(rng, p.starts, start_area, &[], 0.0)?
        .into_iter()
        .filter(|s| clear_of(&obstacles, &s.position, clear))
        .collect::<Vec<_>>();
    if starts.len() < p.starts as usize {
        return None;
    }
    // Headings are random: the robot may start facing a wall.
    Some(((w, h), obstacles, goal, starts))
}

/// Whether `q` is more than `clear` from every obstacle.
fn clear_of(obstacles: &[Shape], q: &Point2<f64>, clear: f64) -> bool {
    obstacles.iter().all(|o| o.distance(q) > clear)
}

fn u_trap(rng: &mut Xoshiro256PlusPlus, p: &Params) -> Option<Layout> {
    let (w, h) = p.size.unwrap_or((12.0, 10.0));
    let width = rng.random_range(1.0..(h - 2.0).min(3.5));
    let depth = rng.random_range(1.0..3.0);
    let cy = h / 2.0 + rng.random_range(-0.5..0.5) * (h - 2.0 - width).max(0.0);
    let back_x = w / 2.0 + rng.random_range(-1.0..1.5);
    let (top, bottom) = (cy + width / 2.0, cy - width / 2.0);
    // The opening faces −x, toward the starts; the goal lies beyond the back.
    let obstacles = vec![
        wall((back_x, bottom), (back_x, top)),
        wall((back_x - depth, top), (back_x, top)),
        wall((back_x - depth, bottom), (back_x, bottom)),
    ];
    let goal = Point2::new(
        (back_x + rng.random_range(0.8..3.0)).min(w - 0.6),
        cy + rng.random_range(-0.4..0.4) * width,
    );
    let x0 = (back_x - depth - rng.random_range(0.8..3.0)).max(0.6);
    let spread = (width / 2.0 - 0.3).max(0.05);
    let starts = starts_in(
        rng,
        p.starts,
        ([x0, x0 + 0.5], [cy - spread, cy + spread]),
        &[],
        0.0,
    )?;
    let clear = p.robot.radius + 0.05;
    if !starts
        .iter()
        .all(|s| clear_of(&obstacles, &s.position, clear))
    {
        return None;
    }
    // Point the robot at the trap: the trap works when the goal pulls it in.
    Some(((w, h), obstacles, goal, facing(starts, goal)))
}

fn rooms(rng: &mut Xoshiro256PlusPlus, p: &Params) -> Option<Layout> {
    let n = if rng.random_bool(0.5) { 2 } else { 3 };
    let side = rng.random_range(2.3..3.4);
    let (w, h) = p.size.unwrap_or((n as f64 * side, n as f64 * side));
    let (cw, ch) = (w / n as f64, h / n as f64);
    // A spanning tree of doors between rooms, then a few more doors.
    let room = |r: usize, c: usize| r * n + c;
    let mut door_right = vec![false; n * n];
    let mut door_up = vec![false; n * n];
    let mut seen = vec![false; n * n];
    let mut stack = vec![(0usize, 0usize)];
    seen[0] = true;
    while let Some(&(r, c)) = stack.last() {
        let mut next = Vec::new();
        for (dr, dc) in [(1isize, 0isize), (-1, 0), (0, 1), (0, -1)] {
            let (nr, nc) = (r as isize + dr, c as isize + dc);
            let inside = nr >= 0 && nc >= 0 && (nr as usize) < n && (nc as usize) < n;
            if inside && !seen[room(nr as usize, nc as usize)] {
                next.push((nr as usize, nc as usize));
            }
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let (nr, nc) = next[rng.random_range(0..next.len())];
        match (nr as isize - r as isize, nc as isize - c as isize) {
            (1, 0) => door_up[room(r, c)] = true,
            (-1, 0) => door_up[room(nr, nc)] = true,
            (0, 1) => door_right[room(r, c)] = true,
            _ => door_right[room(nr, nc)] = true,
        }
        seen[room(nr, nc)] = true;
        stack.push((nr, nc));
    }
    for k in 0..n * n {
        door_right[k] |= rng.random_bool(0.25);
        door_up[k] |= rng.random_bool(0.25);
    }
    let mut obstacles = Vec::new();
    // A wall from `a` to `b` along one axis, with a doorway somewhere along it.
    let split = |a: f64, b: f64, door: bool, rng: &mut Xoshiro256PlusPlus| -> Vec<(f64, f64)> {
        if !door {
            return vec![(a, b)];
        }
        let gap = rng.random_range(0.7..0.9);
        let at = rng.random_range(a + 0.3..b - 0.3 - gap);
        vec![(a, at), (at + gap, b)]
    };
    for r in 0..n {
        for c in 0..n {
            let k = room(r, c);
            if c + 1 < n {
                let x = (c + 1) as f64 * cw;
                let (y0, y1) = (r as f64 * ch, (r + 1) as f64 * ch);
                for (a, b) in split(y0, y1, door_right[k], rng) {
                    obstacles.push(wall((x, a), (x, b)));
                }
            }
            if r + 1 < n {
                let y = (r + 1) as f64 * ch;
                let (x0, x1) = (c as f64 * cw, (c + 1) as f64 * cw);
                for (a, b) in split(x0, x1, door_up[k], rng) {
                    obstacles.push(wall((a, y), (b, y)));
                }
            }
        }
    }
    let goal = Point2::new(
        w - cw * rng.random_range(0.25..0.75),
        h - ch * rng.random_range(0.25..0.75),
    );
    let starts = starts_in(
        rng,
        p.starts,
        ([cw * 0.2, cw * 0.8], [ch * 0.2, ch * 0.8]),
        &[],
        0.0,
    )?;
    let clear = p.robot.radius + 0.1;
    let inside = |q: &Point2<f64>| {
        clear_of(&obstacles, q, clear)
            && q.x > clear
            && q.y > clear
            && q.x < w - clear
            && q.y < h - clear
    };
    if !starts.iter().all(|s| inside(&s.position)) || !inside(&goal) {
        return None;
    }
    Some(((w, h), obstacles, goal, starts))
}

fn maze(rng: &mut Xoshiro256PlusPlus, p: &Params) -> Option<Layout> {
    let (w, h) = p.size.unwrap_or((8.0, 8.0));
    let (cols, rows) = (
        ((w / 1.6).floor() as usize).max(2),
        ((h / 1.6).floor() as usize).max(2),
    );
    let (cw, ch) = (w / cols as f64, h / rows as f64);
    // Walls between cells: right[r][c] is the wall east of (r, c), up[r][c] north of it.
    let mut right = vec![vec![true; cols]; rows];
    let mut up = vec![vec![true; cols]; rows];
    let mut seen = vec![vec![false; cols]; rows];
    let mut stack = vec![(0usize, 0usize)];
    seen[0][0] = true;
    while let Some(&(r, c)) = stack.last() {
        let mut next = Vec::new();
        if r + 1 < rows && !seen[r + 1][c] {
            next.push((r + 1, c));
        }
        if r > 0 && !seen[r - 1][c] {
            next.push((r - 1, c));
        }
        if c + 1 < cols && !seen[r][c + 1] {
            next.push((r, c + 1));
        }
        if c > 0 && !seen[r][c - 1] {
            next.push((r, c - 1));
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let (nr, nc) = next[rng.random_range(0..next.len())];
        match (nr as isize - r as isize, nc as isize - c as isize) {
            (1, 0) => up[r][c] = false,
            (-1, 0) => up[nr][nc] = false,
            (0, 1) => right[r][c] = false,
            _ => right[nr][nc] = false,
        }
        seen[nr][nc] = true;
        stack.push((nr, nc));
    }
    let t = 0.1;
    let mut obstacles = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            if c + 1 < cols && right[r][c] {
                obstacles.push(Shape::Box {
                    centre: Point2::new((c + 1) as f64 * cw, (r as f64 + 0.5) * ch),
                    size: Vector2::new(t, ch + t),
                    angle: 0.0,
                });
            }
            if r + 1 < rows && up[r][c] {
                obstacles.push(Shape::Box {
                    centre: Point2::new((c as f64 + 0.5) * cw, (r + 1) as f64 * ch),
                    size: Vector2::new(cw + t, t),
                    angle: 0.0,
                });
            }
        }
    }
    let goal = Point2::new(w - cw / 2.0, h - ch / 2.0);
    let starts = starts_in(
        rng,
        p.starts,
        ([cw * 0.3, cw * 0.7], [ch * 0.3, ch * 0.7]),
        &obstacles,
        0.0,
    )?;
    Some(((w, h), obstacles, goal, starts))
}

/// The grid step of [`shortest_path`], m.
const CELL: f64 = 0.05;

/// Shortest path lengths to the goal over a grid of 5 cm cells (8-connected), for the
/// robot's disc: within a few percent of the true lengths.
pub(crate) struct PathField {
    nx: usize,
    ny: usize,
    dist: Vec<f64>,
}

fn cell_centre(ix: usize, iy: usize) -> Point2<f64> {
    Point2::new((ix as f64 + 0.5) * CELL, (iy as f64 + 0.5) * CELL)
}

impl PathField {
    /// Every free cell's distance to within the arrival radius of the goal.
    pub fn new(world: &World) -> PathField {
        let (nx, ny) = (
            ((world.width / CELL).ceil() as usize).max(1),
            ((world.height / CELL).ceil() as usize).max(1),
        );
        // A cell is free when its centre is more than the robot's radius from every part:
        // each part blocks the cells of its box grown by the radius that are that near,
        // so the cost grows with the parts' areas, not with cells times parts.
        let r = world.robot.radius;
        let mut free = vec![true; nx * ny];
        let span = |lo: f64, hi: f64, n: usize| -> Option<(usize, usize)> {
            let first = ((lo - r) / CELL - 0.5).floor().max(0.0);
            let last = ((hi + r) / CELL - 0.5).ceil();
            (last >= 0.0 && first < n as f64).then(|| (first as usize, (last as usize).min(n - 1)))
        };
        for part in &world.scene.parts {
            let (lo, hi) = part.aabb();
            let (Some((x0, x1)), Some((y0, y1))) = (span(lo.x, hi.x, nx), span(lo.y, hi.y, ny))
            else {
                continue;
            };
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let k = iy * nx + ix;
                    if free[k] && part.distance(&cell_centre(ix, iy)) <= r {
                        free[k] = false;
                    }
                }
            }
        }
        let mut dist = vec![f64::INFINITY; nx * ny];
        let mut heap = BinaryHeap::new();
        for k in 0..nx * ny {
            if free[k] && (cell_centre(k % nx, k / nx) - world.goal).norm() <= world.arrival_radius
            {
                dist[k] = 0.0;
                heap.push(Entry(0.0, k));
            }
        }
        let diag = CELL * std::f64::consts::SQRT_2;
        while let Some(Entry(d, k)) = heap.pop() {
            if d > dist[k] {
                continue;
            }
            let (ix, iy) = ((k % nx) as isize, (k / nx) as isize);
            for (dx, dy) in [
                (-1, 0),
                (1, 0),
                (0, -1),
                (0, 1),
                (-1, -1),
                (-1, 1),
                (1, -1),
                (1, 1),
            ] {
                let (jx, jy) = (ix + dx, iy + dy);
                if jx < 0 || jy < 0 || jx >= nx as isize || jy >= ny as isize {
                    continue;
                }
                let j = jy as usize * nx + jx as usize;
                if !free[j] {
                    continue;
                }
                let nd = d + if dx != 0 && dy != 0 { diag } else { CELL };
                if nd < dist[j] {
                    dist[j] = nd;
                    heap.push(Entry(nd, j));
                }
            }
        }
        PathField { nx, ny, dist }
    }

    /// The shortest path length from `p`, through the nearest reachable cell of the
    /// 3 × 3 around it (its own cell may be blocked on the grid while `p` is free).
    pub fn from(&self, p: Point2<f64>) -> Option<f64> {
        let ix = ((p.x / CELL).max(0.0) as usize).min(self.nx - 1) as isize;
        let iy = ((p.y / CELL).max(0.0) as usize).min(self.ny - 1) as isize;
        let mut best = f64::INFINITY;
        for dy in -1..=1 {
            for dx in -1..=1 {
                let (jx, jy) = (ix + dx, iy + dy);
                if jx < 0 || jy < 0 || jx >= self.nx as isize || jy >= self.ny as isize {
                    continue;
                }
                let (jx, jy) = (jx as usize, jy as usize);
                let d = self.dist[jy * self.nx + jx] + (cell_centre(jx, jy) - p).norm();
                best = best.min(d);
            }
        }
        best.is_finite().then_some(best)
    }
}

/// A heap entry ordered by smallest distance first.
#[derive(PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(family: Family, seed: u64) -> Params {
        Params {
            family,
            seed,
            starts: 2,
            size: None,
            max_steps: 1000,
            robot: Robot::default(),
        }
    }

    #[test]
    fn every_family_generates_solvable_worlds_and_repeats_them_by_seed() {
        for family in [
            Family::RandomField { obstacles: 20 },
            Family::Baffles,
            Family::Corridor,
            Family::UTrap,
            Family::Rooms,
            Family::Maze,
        ] {
            for seed in 0..2 {
                let w = generate(&params(family, seed)).unwrap();
                assert_eq!(w.starts.len(), 2);
                let field = PathField::new(&w);
                for i in 0..2 {
                    let d = field.from(w.starts[i].position).unwrap();
                    let straight = (w.goal - w.starts[i].position).norm() - w.arrival_radius;
                    assert!(
                        d >= straight - 2.0 * CELL,
                        "{family:?} {seed}: {d} < {straight}"
                    );
                }
                let again = generate(&params(family, seed)).unwrap();
                assert_eq!(w.obstacles, again.obstacles);
                assert_eq!(w.starts, again.starts);
            }
        }
    }

    #[test]
    fn the_shortest_path_goes_around_a_wall() {
        let w = World::new(
            String::new(),
            (6.0, 6.0),
            vec![Shape::Segment {
                from: Point2::new(3.0, 0.0),
                to: Point2::new(3.0, 5.0),
            }],
            Point2::new(5.0, 1.0),
            0.3,
            vec![Start {
                position: Point2::new(1.0, 1.0),
                heading: 0.0,
            }],
            100,
            Robot::default(),
        )
        .unwrap();
        let d = PathField::new(&w).from(w.starts[0].position).unwrap();
        // Up past the wall's end (y = 5 + radius) and down again: about 2 × 4.3 + 2.
        assert!(d > 9.0 && d < 11.5, "{d}");
    }
}
