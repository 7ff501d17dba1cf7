//! Reading worlds from TOML (schema in `docs/worlds.md`, version [`WORLD_VERSION`]): one
//! world, or a generated family's `count`. Every problem is an [`Error`] at a byte offset.

use std::collections::BTreeMap;
use std::ops::Range;

use nalgebra::{Point2, Vector2};
use serde::Deserialize;
use toml::Spanned;

use super::{
    Item, Shape, Start, World, DEFAULT_ARRIVAL_RADIUS, DEFAULT_MAX_STEPS, MAX_STEPS, WORLD_VERSION,
};
use crate::sim::gen::{self, Family};
use crate::sim::robot::{wrap_deg, Robot, DEFAULT_GROUPS};
use crate::source::{key_offset, Located};

/// A world file's problem at byte `offset` of its text, while it is read; the readers
/// below give it as a [`Located`].
#[derive(Debug, Clone, PartialEq)]
struct Error {
    offset: usize,
    message: String,
}

impl Error {
    fn located(self, text: &str) -> Located {
        Located::at(text, self.offset, self.message)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WorldFile {
    version: Spanned<u32>,
    name: Option<String>,
    // Tables that may be written with dotted keys (`robot.radius = 0.3`) are not
    // `Spanned`, which toml cannot give for them; `key_offset` finds them instead.
    arena: Option<ArenaSpec>,
    goal: Option<GoalSpec>,
    #[serde(default)]
    start: Vec<Spanned<StartSpec>>,
    #[serde(default)]
    obstacle: Vec<Spanned<ObstacleSpec>>,
    max_steps: Option<u32>,
    robot: Option<RobotSpec>,
    generate: Option<GenerateSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ArenaSpec {
    width: f64,
    height: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GoalSpec {
    position: XY,
    radius: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StartSpec {
    position: XY,
    /// Degrees, counter-clockwise from +x.
    #[serde(default)]
    heading: f64,
}

/// An obstacle as written: its kind and the fields of every kind, so that each field
/// is read on its own (an error in one is at its line), and which fields the kind takes
/// is said in words ([`ObstacleSpec::shape`]).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstacleSpec {
    kind: Spanned<ObstacleKind>,
    center: Option<Spanned<XY>>,
    radius: Option<Spanned<f64>>,
    size: Option<Spanned<XY>>,
    /// Degrees, counter-clockwise.
    angle: Option<Spanned<f64>>,
    from: Option<Spanned<XY>>,
    to: Option<Spanned<XY>>,
    points: Option<Spanned<Vec<XY>>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
enum ObstacleKind {
    Disc,
    Box,
    Segment,
    Polygon,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotSpec {
    radius: Option<f64>,
    max_speed: Option<f64>,
    max_turn_rate: Option<f64>,
    max_accel: Option<f64>,
    sensor_range: Option<XY>,
    noise: Option<f64>,
    dropout: Option<f64>,
    /// Group name → ray bearings in degrees.
    groups: Option<BTreeMap<String, Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GenerateSpec {
    family: String,
    #[serde(default)]
    seed: u64,
    obstacles: Option<u32>,
    starts: Option<u32>,
    /// How many worlds: seeds `seed` to `seed + count - 1`.
    count: Option<u32>,
}

/// The largest coordinate, size or radius a world may give, m: a hundred times the
/// largest arena, and small enough that squares and sums of coordinates stay exact to
/// well under a millimetre.
pub(crate) const MAX_COORDINATE: f64 = 1e6;

/// Two numbers `[x, y]`, exactly two, each at most [`MAX_COORDINATE`] in magnitude (an
/// infinity or NaN is left to the checks that name the field).
#[derive(Debug, Clone, Copy, PartialEq)]
struct XY([f64; 2]);

impl std::ops::Index<usize> for XY {
    type Output = f64;
    fn index(&self, i: usize) -> &f64 {
        &self.0[i]
    }
}

impl<'de> Deserialize<'de> for XY {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<XY, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        match *v.as_slice() {
            [x, y]
                if [x, y]
                    .iter()
                    .any(|v| v.is_finite() && v.abs() > MAX_COORDINATE) =>
            {
                Err(serde::de::Error::custom(format!(
                    "[{x:e}, {y:e}] lies beyond ±1e6 m, the most a coordinate may be"
                )))
            }
            [x, y] => Ok(XY([x, y])),
            _ => Err(serde::de::Error::custom(format!(
                "expected two numbers [x, y], found {}",
                v.len()
            ))),
        }
    }
}

fn pt(p: XY) -> Point2<f64> {
    Point2::new(p[0], p[1])
}

impl ObstacleKind {
    fn name(self) -> &'static str {
        match self {
            ObstacleKind::Disc => "disc",
            ObstacleKind::Box => "box",
            ObstacleKind::Segment => "segment",
            ObstacleKind::Polygon => "polygon",
        }
    }

    /// The fields the kind takes, and those it needs.
    fn fields(self) -> (&'static [&'static str], &'static [&'static str]) {
        match self {
            ObstacleKind::Disc => (&["center", "radius"], &["center", "radius"]),
            ObstacleKind::Box => (&["center", "size", "angle"], &["center", "size"]),
            ObstacleKind::Segment => (&["from", "to"], &["from", "to"]),
            ObstacleKind::Polygon => (&["points"], &["points"]),
        }
    }
}

impl ObstacleSpec {
    /// The shape; a field the kind does not take is an error at the field, one it needs
    /// and lacks at the kind.
    fn shape(&self) -> Result<Shape, Error> {
        let kind = *self.kind.get_ref();
        let (takes, needs) = kind.fields();
        let given: [(&str, Option<Range<usize>>); 7] = [
            ("center", self.center.as_ref().map(Spanned::span)),
            ("radius", self.radius.as_ref().map(Spanned::span)),
            ("size", self.size.as_ref().map(Spanned::span)),
            ("angle", self.angle.as_ref().map(Spanned::span)),
            ("from", self.from.as_ref().map(Spanned::span)),
            ("to", self.to.as_ref().map(Spanned::span)),
            ("points", self.points.as_ref().map(Spanned::span)),
        ];
        let list = |fields: &[&str]| {
            let quoted: Vec<String> = fields.iter().map(|f| format!("`{f}`")).collect();
            quoted.join(", ")
        };
        for (field, span) in &given {
            if let Some(span) = span.as_ref().filter(|_| !takes.contains(field)) {
                return Err(Error {
                    offset: span.start,
                    message: format!(
                        "`{field}` is not a field of a {} obstacle, which takes {}",
                        kind.name(),
                        list(takes)
                    ),
                });
            }
        }
        for field in needs {
            if given.iter().any(|(f, span)| f == field && span.is_none()) {
                return Err(Error {
                    offset: self.kind.span().start,
                    message: format!(
                        "a {} obstacle needs `{field}` (it takes {})",
                        kind.name(),
                        list(takes)
                    ),
                });
            }
        }
        if let Some(r) = self
            .radius
            .as_ref()
            .filter(|r| r.get_ref().is_finite() && r.get_ref().abs() > MAX_COORDINATE)
        {
            return Err(Error {
                offset: r.span().start,
                message: format!(
                    "a radius of {:e} m is beyond 1e6 m, the most a world's sizes may be",
                    r.get_ref()
                ),
            });
        }
        let xy = |v: &Option<Spanned<XY>>| v.as_ref().map_or(XY([0.0, 0.0]), |v| *v.get_ref());
        let number = |v: &Option<Spanned<f64>>| v.as_ref().map_or(0.0, |v| *v.get_ref());
        Ok(match kind {
            ObstacleKind::Disc => Shape::Disc {
                centre: pt(xy(&self.center)),
                radius: number(&self.radius),
            },
            ObstacleKind::Box => {
                let size = xy(&self.size);
                Shape::Box {
                    centre: pt(xy(&self.center)),
                    size: Vector2::new(size[0], size[1]),
                    angle: number(&self.angle).to_radians(),
                }
            }
            ObstacleKind::Segment => Shape::Segment {
                from: pt(xy(&self.from)),
                to: pt(xy(&self.to)),
            },
            ObstacleKind::Polygon => {
                let points = self.points.as_ref().map_or(&[][..], |p| p.get_ref());
                // A ring written closed (the first point again at the end) is the same
                // polygon.
                let closed = points.len() > 3 && points.first() == points.last();
                let points = &points[..points.len() - usize::from(closed)];
                Shape::Polygon {
                    points: points.iter().map(|p| pt(*p)).collect(),
                }
            }
        })
    }
}

impl RobotSpec {
    fn robot(&self) -> Result<Robot, String> {
        let mut robot = match &self.groups {
            None => Robot::default(),
            Some(groups) => {
                // The six standard groups first, in their order, then any others.
                let mut ordered: Vec<(String, Vec<f64>)> = Vec::new();
                for (name, _) in DEFAULT_GROUPS {
                    if let Some(b) = groups.get(*name) {
                        ordered.push((name.to_string(), b.clone()));
                    }
                }
                for (name, b) in groups {
                    if !DEFAULT_GROUPS.iter().any(|(n, _)| n == name) {
                        ordered.push((name.clone(), b.clone()));
                    }
                }
                for (name, b) in &ordered {
                    if b.is_empty() || b.iter().any(|x| !x.is_finite()) {
                        return Err(format!(
                            "sensor group `{name}` needs at least one finite bearing"
                        ));
                    }
                }
                Robot::with_groups(&ordered)
            }
        };
        let positive = |what: &str, v: Option<f64>, into: &mut f64| -> Result<(), String> {
            if let Some(v) = v {
                if !(v.is_finite() && v > 0.0) {
                    return Err(format!("`{what}` must be positive, got {v}"));
                }
                *into = v;
            }
            Ok(())
        };
        positive("radius", self.radius, &mut robot.radius)?;
        positive("max_speed", self.max_speed, &mut robot.max_speed)?;
        positive(
            "max_turn_rate",
            self.max_turn_rate,
            &mut robot.max_turn_rate,
        )?;
        if let Some(a) = self.max_accel {
            let mut v = 0.0;
            positive("max_accel", Some(a), &mut v)?;
            robot.max_accel = Some(v);
        }
        if let Some(XY([lo, hi])) = self.sensor_range {
            if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi) {
                return Err(format!(
                    "`sensor_range` must be [low, high] with 0 ≤ low < high, got [{lo}, {hi}]"
                ));
            }
            robot.range = (lo, hi);
        }
        if let Some(n) = self.noise {
            if !(n.is_finite() && n >= 0.0) {
                return Err(format!("`noise` must be 0 or more, got {n}"));
            }
            robot.noise = n;
        }
        if let Some(d) = self.dropout {
            if !(0.0..=1.0).contains(&d) {
                return Err(format!("`dropout` must be between 0 and 1, got {d}"));
            }
            robot.dropout = d;
        }
        Ok(robot)
    }
}

/// The most worlds one generated world file stands for (`count`).
pub(crate) const MAX_COUNT: u32 = 1000;

/// Reads the worlds of a file from its bytes (one, or `count` generated ones). Bytes
/// that are not UTF-8 are an error at the first bad one.
pub fn parse_bytes(bytes: Vec<u8>) -> Result<Vec<World>, Located> {
    match String::from_utf8(bytes) {
        Ok(text) => parse_all(&text),
        Err(e) => {
            let offset = e.utf8_error().valid_up_to();
            let text = String::from_utf8_lossy(e.as_bytes());
            Err(Located::at(
                &text,
                offset,
                "the world file is not valid UTF-8",
            ))
        }
    }
}

/// Reads a world from its TOML text: the first, where a generated world has a `count`.
pub fn parse(text: &str) -> Result<World, Located> {
    read(text, 1)
        .map(|mut worlds| worlds.swap_remove(0))
        .map_err(|e| e.located(text))
}

/// Reads every world of a TOML text: one, or `count` generated ones.
pub fn parse_all(text: &str) -> Result<Vec<World>, Located> {
    read(text, MAX_COUNT).map_err(|e| e.located(text))
}

/// Reads the first `at_most` worlds of a TOML text (a generated world is made only when
/// it is asked for).
fn read(text: &str, at_most: u32) -> Result<Vec<World>, Error> {
    let file: WorldFile =
        crate::source::from_toml(text).map_err(|(offset, message)| Error { offset, message })?;
    let spans = Spans::of(&file, text);
    let at = |span: Range<usize>, message: String| Error {
        offset: span.start,
        message,
    };
    if *file.version.get_ref() != WORLD_VERSION {
        return Err(at(
            file.version.span(),
            format!(
                "world schema version {} is not known to this fzc, which reads version {WORLD_VERSION}",
                file.version.get_ref()
            ),
        ));
    }
    let robot = match &file.robot {
        Some(r) => r
            .robot()
            .map_err(|m| at(spans.robot.clone(), format!("robot: {m}")))?,
        None => Robot::default(),
    };
    let max_steps = file.max_steps.unwrap_or(DEFAULT_MAX_STEPS);
    if !(1..=MAX_STEPS).contains(&max_steps) {
        return Err(at(
            spans.max_steps.clone(),
            format!("max_steps must be from 1 to {MAX_STEPS} (a day of simulated time), got {max_steps}"),
        ));
    }
    let name = file.name.clone();
    Ok(match &file.generate {
        Some(spec) => {
            if file.goal.is_some() || !file.start.is_empty() || !file.obstacle.is_empty() {
                return Err(at(
                    spans.generate.clone(),
                    "a generated world takes no [goal], [[start]] or [[obstacle]] of its own"
                        .into(),
                ));
            }
            let family = Family::parse(&spec.family, spec.obstacles)
                .map_err(|m| at(spans.generate.clone(), m))?;
            let count = spec.count.unwrap_or(1);
            if !(1..=MAX_COUNT).contains(&count) {
                return Err(at(
                    spans.generate.clone(),
                    format!("a generated world takes a count of 1 to {MAX_COUNT}, not {count}"),
                ));
            }
            let size = file.arena.as_ref().map(|a| (a.width, a.height));
            let mut worlds = Vec::new();
            for k in 0..count.min(at_most) {
                let params = gen::Params {
                    family,
                    seed: spec.seed.wrapping_add(k as u64),
                    starts: spec.starts.unwrap_or(1),
                    size,
                    max_steps,
                    robot: robot.clone(),
                };
                let generated =
                    gen::generate(&params).map_err(|m| at(spans.generate.clone(), m))?;
                // Its own name, unless the file gives one (with the seed, for several).
                worlds.push(match &name {
                    Some(name) if count == 1 => World {
                        name: name.clone(),
                        ..generated
                    },
                    Some(name) => World {
                        name: format!("{name}-{}", params.seed),
                        ..generated
                    },
                    None => generated,
                });
            }
            worlds
        }
        None => {
            let arena = file.arena.as_ref().ok_or_else(|| Error {
                offset: 0,
                message: "the world has no [arena] (width and height, in m)".into(),
            })?;
            let goal = file.goal.as_ref().ok_or_else(|| Error {
                offset: 0,
                message: "the world has no [goal] (position, and optionally radius, in m)".into(),
            })?;
            vec![World::new(
                name.unwrap_or_default(),
                (arena.width, arena.height),
                file.obstacle
                    .iter()
                    .map(|o| o.get_ref().shape())
                    .collect::<Result<_, _>>()?,
                pt(goal.position),
                goal.radius.unwrap_or(DEFAULT_ARRIVAL_RADIUS),
                file.start
                    .iter()
                    .map(|s| Start {
                        position: pt(s.get_ref().position),
                        heading: wrap_deg(s.get_ref().heading).to_radians(),
                    })
                    .collect(),
                max_steps,
                robot,
            )
            .map_err(|p| at(spans.of_item(p.item), p.message))?]
        }
    })
}

/// Where each item of a world file was written: array items by their `Spanned` tables,
/// the tables that may be dotted by [`key_offset`].
struct Spans {
    arena: Range<usize>,
    goal: Range<usize>,
    robot: Range<usize>,
    max_steps: Range<usize>,
    generate: Range<usize>,
    starts: Vec<Range<usize>>,
    obstacles: Vec<Range<usize>>,
}

impl Spans {
    fn of(file: &WorldFile, text: &str) -> Spans {
        let key = |k: &str| {
            let o = key_offset(text, k);
            o..o
        };
        Spans {
            arena: key("arena"),
            goal: key("goal"),
            robot: key("robot"),
            max_steps: key("max_steps"),
            generate: key("generate"),
            starts: file.start.iter().map(|s| s.span()).collect(),
            obstacles: file.obstacle.iter().map(|o| o.span()).collect(),
        }
    }

    fn of_item(&self, item: Item) -> Range<usize> {
        match item {
            Item::Arena => self.arena.clone(),
            Item::Goal => self.goal.clone(),
            Item::Robot => self.robot.clone(),
            Item::MaxSteps => self.max_steps.clone(),
            Item::Start(i) => self.starts.get(i).cloned().unwrap_or(0..0),
            Item::Obstacle(i) => self.obstacles.get(i).cloned().unwrap_or(0..0),
        }
    }
}
