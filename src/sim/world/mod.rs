//! Worlds: the arena, its obstacles, the goal and the starts, as values. `file.rs` reads
//! them from TOML (schema in `docs/worlds.md`, version [`WORLD_VERSION`]); `gen` makes
//! them from a family and a seed.

pub mod file;

use nalgebra::{Point2, Vector2};

use super::geom::{self, Part, Scene};
use super::robot::Robot;

/// The schema version this build reads and writes.
pub(crate) const WORLD_VERSION: u32 = 1;
/// Steps before an episode times out, unless the world says otherwise.
pub(crate) const DEFAULT_MAX_STEPS: u32 = 1000;
/// The largest arena side a world may have, m.
pub(crate) const MAX_SIDE: f64 = 10_000.0;
/// The most steps an episode may take: a day of simulated time at 0.1 s a step, so that
/// an episode's record stays within memory.
pub(crate) const MAX_STEPS: u32 = 864_000;
/// The most points one polygon may have: a non-convex one is cut into triangles, in
/// time that grows with the square of its points.
pub(crate) const MAX_POLYGON_POINTS: usize = 10_000;
/// The paper's "distance near": an episode arrives within it.
pub(crate) const DEFAULT_ARRIVAL_RADIUS: f64 = 0.3;

/// An obstacle as written.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Disc {
        centre: Point2<f64>,
        radius: f64,
    },
    /// `size` is the full width and height; `angle` radians about the centre.
    Box {
        centre: Point2<f64>,
        size: Vector2<f64>,
        angle: f64,
    },
    Segment {
        from: Point2<f64>,
        to: Point2<f64>,
    },
    Polygon {
        points: Vec<Point2<f64>>,
    },
}

impl Shape {
    /// A circle holding the whole shape: centre and radius.
    pub(crate) fn bounding_circle(&self) -> (Point2<f64>, f64) {
        match self {
            Shape::Disc { centre, radius } => (*centre, *radius),
            Shape::Box { centre, size, .. } => (*centre, size.norm() / 2.0),
            Shape::Segment { from, to } => (nalgebra::center(from, to), (to - from).norm() / 2.0),
            Shape::Polygon { points } => super::geom::vertex_circle(points),
        }
    }

    /// The distance from `q` to the shape's surface; 0 inside it.
    pub fn distance(&self, q: &Point2<f64>) -> f64 {
        self.parts()
            .iter()
            .map(|p| p.distance(q))
            .fold(f64::INFINITY, f64::min)
    }

    /// The convex parts the shape is made of.
    fn parts(&self) -> Vec<Part> {
        match self {
            Shape::Disc { centre, radius } => vec![Part::disc(*centre, *radius)],
            Shape::Box {
                centre,
                size,
                angle,
            } => vec![Part::cuboid(*centre, *size, *angle)],
            Shape::Segment { from, to } => vec![Part::segment(*from, *to)],
            Shape::Polygon { points } => geom::convex_pieces(points)
                .iter()
                .filter_map(|piece| Part::convex(piece))
                .collect(),
        }
    }

    /// What is wrong with the shape's numbers, if anything.
    fn problem(&self) -> Option<String> {
        let finite = |p: &Point2<f64>| p.x.is_finite() && p.y.is_finite();
        match self {
            Shape::Disc { centre, radius } => {
                if !(finite(centre) && radius.is_finite() && *radius > 0.0) {
                    return Some(format!(
                        "a disc needs a finite centre and a positive radius, got radius {radius}"
                    ));
                }
            }
            Shape::Box {
                centre,
                size,
                angle,
            } => {
                if !(finite(centre)
                    && angle.is_finite()
                    && size.x.is_finite()
                    && size.y.is_finite()
                    && size.x > 0.0
                    && size.y > 0.0)
                {
                    return Some(format!(
                        "a box needs a finite centre and angle and a positive size, got size [{}, {}]",
                        size.x, size.y
                    ));
                }
            }
            Shape::Segment { from, to } => {
                if !finite(from) || !finite(to) || from == to {
                    return Some("a segment needs two distinct finite end points".into());
                }
            }
            Shape::Polygon { points } => {
                if points.len() < 3 || !points.iter().all(finite) {
                    return Some(format!(
                        "a polygon needs at least 3 finite points, got {}",
                        points.len()
                    ));
                }
                if points.len() > MAX_POLYGON_POINTS {
                    return Some(format!(
                        "a polygon has at most {MAX_POLYGON_POINTS} points, got {}",
                        points.len()
                    ));
                }
                if geom::signed_area(points).abs() < 1e-12 {
                    return Some("the polygon has no area".into());
                }
                if geom::self_intersects(points) {
                    return Some("the polygon's edges cross each other".into());
                }
            }
        }
        None
    }
}

/// A start pose: heading in radians, counter-clockwise from +x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    pub position: Point2<f64>,
    pub heading: f64,
}

/// A world ready to simulate.
#[derive(Debug, Clone)]
pub struct World {
    pub name: String,
    /// The arena is `[0, width] × [0, height]`, walled.
    pub width: f64,
    pub height: f64,
    pub obstacles: Vec<Shape>,
    pub goal: Point2<f64>,
    pub arrival_radius: f64,
    pub starts: Vec<Start>,
    pub max_steps: u32,
    pub robot: Robot,
    /// The obstacles' convex parts, then the four walls.
    pub scene: Scene,
}

/// The part of a world a problem is about, so that a reader can point at its text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    Arena,
    Goal,
    Start(usize),
    Obstacle(usize),
    Robot,
    MaxSteps,
}

/// A problem with a world's contents.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub item: Item,
    pub message: String,
}

impl World {
    /// Checks the contents and builds the scene.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: String,
        (width, height): (f64, f64),
        obstacles: Vec<Shape>,
        goal: Point2<f64>,
        arrival_radius: f64,
        starts: Vec<Start>,
        max_steps: u32,
        robot: Robot,
    ) -> Result<World, Problem> {
        let problem = |item, message: String| Err(Problem { item, message });
        if !(width > 0.0 && height > 0.0 && width <= MAX_SIDE && height <= MAX_SIDE) {
            return problem(
                Item::Arena,
                format!("the arena's width and height must be above 0 and at most {MAX_SIDE} m, got {width} × {height}"),
            );
        }
        if robot.max_speed * super::robot::DT >= robot.radius {
            return problem(
                Item::Robot,
                format!(
                    "a step of {} s at max_speed {} m/s moves the robot more than its radius ({} m), so it could pass through a thin wall; lower max_speed below {} m/s",
                    super::robot::DT,
                    robot.max_speed,
                    robot.radius,
                    robot.radius / super::robot::DT
                ),
            );
        }
        let mut scene = Scene::default();
        for (i, shape) in obstacles.iter().enumerate() {
            if let Some(message) = shape.problem() {
                return problem(Item::Obstacle(i), format!("obstacle {i}: {message}"));
            }
            scene.parts.extend(shape.parts());
        }
        let corners = [
            Point2::new(0.0, 0.0),
            Point2::new(width, 0.0),
            Point2::new(width, height),
            Point2::new(0.0, height),
        ];
        for i in 0..4 {
            scene
                .parts
                .push(Part::segment(corners[i], corners[(i + 1) % 4]));
        }
        let inside = |p: &Point2<f64>| p.x > 0.0 && p.x < width && p.y > 0.0 && p.y < height;
        if !(goal.x.is_finite() && goal.y.is_finite() && inside(&goal)) {
            return problem(
                Item::Goal,
                format!("the goal ({}, {}) is outside the arena", goal.x, goal.y),
            );
        }
        if !(arrival_radius.is_finite() && arrival_radius > 0.0) {
            return problem(
                Item::Goal,
                format!("the arrival radius must be positive, got {arrival_radius}"),
            );
        }
        if scene.clearance(&goal) == 0.0 {
            return problem(
                Item::Goal,
                format!("the goal ({}, {}) lies inside an obstacle", goal.x, goal.y),
            );
        }
        if starts.is_empty() {
            return problem(Item::Arena, "the world has no [[start]]".into());
        }
        for (i, s) in starts.iter().enumerate() {
            let p = s.position;
            if !s.heading.is_finite() {
                return problem(
                    Item::Start(i),
                    format!("start {i}'s heading must be a finite number of degrees"),
                );
            }
            if !(p.x.is_finite() && p.y.is_finite() && inside(&p)) {
                return problem(
                    Item::Start(i),
                    format!("start {i} at ({}, {}) is outside the arena", p.x, p.y),
                );
            }
            let c = scene.clearance(&p);
            if c <= robot.radius {
                return problem(
                    Item::Start(i),
                    format!(
                        "start {i} at ({}, {}) puts the robot (radius {} m) inside an obstacle or wall: its centre is {:.3} m from the nearest surface",
                        p.x, p.y, robot.radius, c
                    ),
                );
            }
        }
        if !(1..=MAX_STEPS).contains(&max_steps) {
            return problem(
                Item::MaxSteps,
                format!("max_steps must be from 1 to {MAX_STEPS} (a day of simulated time), got {max_steps}"),
            );
        }
        Ok(World {
            name,
            width,
            height,
            obstacles,
            goal,
            arrival_radius,
            starts,
            max_steps,
            robot,
            scene,
        })
    }
}
