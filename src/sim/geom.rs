//! The solid geometry the robot senses and collides with: convex parts (parry2d shapes
//! with a pose), each with a bounding circle so that a step only queries the parts
//! within reach.

use nalgebra::{Isometry2, Point2, Vector2};
use parry2d_f64::query::{PointQuery, Ray};
use parry2d_f64::shape::{Ball, ConvexPolygon, Cuboid, Segment};

/// A convex solid in its own frame.
#[derive(Debug, Clone)]
pub enum Solid {
    Disc(Ball),
    Box(Cuboid),
    Segment(Segment),
    Convex(ConvexPolygon),
}

/// A circle holding `points`: centred on their mean, out to the farthest.
pub(crate) fn vertex_circle(points: &[Point2<f64>]) -> (Point2<f64>, f64) {
    let n = points.len() as f64;
    let centre = Point2::from(points.iter().map(|p| p.coords).sum::<Vector2<f64>>() / n);
    let bound = points
        .iter()
        .map(|p| (p - centre).norm())
        .fold(0.0, f64::max);
    (centre, bound)
}

/// A convex solid placed in the world, with a circle that bounds it.
#[derive(Debug, Clone)]
pub struct Part {
    pub solid: Solid,
    pub pose: Isometry2<f64>,
    pub centre: Point2<f64>,
    pub bound: f64,
}

impl Part {
    pub fn disc(centre: Point2<f64>, radius: f64) -> Part {
        Part {
            solid: Solid::Disc(Ball::new(radius)),
            pose: Isometry2::translation(centre.x, centre.y),
            centre,
            bound: radius,
        }
    }

    /// A box of full size `size`, turned by `angle` radians about its centre.
    pub(crate) fn cuboid(centre: Point2<f64>, size: Vector2<f64>, angle: f64) -> Part {
        Part {
            solid: Solid::Box(Cuboid::new(size / 2.0)),
            pose: Isometry2::new(centre.coords, angle),
            centre,
            bound: size.norm() / 2.0,
        }
    }

    pub fn segment(a: Point2<f64>, b: Point2<f64>) -> Part {
        let centre = nalgebra::center(&a, &b);
        Part {
            solid: Solid::Segment(Segment::new(a, b)),
            pose: Isometry2::identity(),
            centre,
            bound: (b - a).norm() / 2.0,
        }
    }

    /// A convex polygon from its vertices in counter-clockwise order; `None` if they do
    /// not make one.
    pub(crate) fn convex(points: &[Point2<f64>]) -> Option<Part> {
        let (centre, bound) = vertex_circle(points);
        let poly = ConvexPolygon::from_convex_polyline(points.to_vec())?;
        Some(Part {
            solid: Solid::Convex(poly),
            pose: Isometry2::identity(),
            centre,
            bound,
        })
    }

    /// Where along `ray` (unit direction) it first meets the solid, up to `max`; 0 when
    /// the ray starts inside.
    pub fn cast(&self, ray: &Ray, max: f64) -> Option<f64> {
        if self.missed_by(ray) {
            return None;
        }
        self.cast_solid(ray, max)
    }

    /// Whether `ray` misses the bounding circle: a cheap rejection before the solid.
    #[inline(always)]
    fn missed_by(&self, ray: &Ray) -> bool {
        let to_centre = self.centre - ray.origin;
        let along = to_centre.dot(&ray.dir);
        let off2 = to_centre.norm_squared() - along * along;
        off2 > self.bound * self.bound || along + self.bound < 0.0
    }

    fn cast_solid(&self, ray: &Ray, max: f64) -> Option<f64> {
        match &self.solid {
            Solid::Disc(s) => cast_disc(&self.centre, s.radius, ray, max),
            Solid::Box(s) => cast_box(&self.pose, s, ray, max),
            Solid::Segment(s) => cast_segment(s, ray, max),
            Solid::Convex(s) => cast_convex(s, ray, max),
        }
    }

    /// The distance from `p` to the solid's surface; 0 inside.
    pub fn distance(&self, p: &Point2<f64>) -> f64 {
        match &self.solid {
            Solid::Disc(s) => ((p - self.centre).norm() - s.radius).max(0.0),
            Solid::Box(s) => {
                let local = self.pose.inverse_transform_point(p);
                let out = local.coords.abs() - s.half_extents;
                out.sup(&Vector2::zeros()).norm()
            }
            Solid::Segment(s) => {
                let e = s.b - s.a;
                let t = ((p - s.a).dot(&e) / e.norm_squared()).clamp(0.0, 1.0);
                if t.is_nan() {
                    // A segment of no length: a point.
                    (p - s.a).norm()
                } else {
                    (p - (s.a + e * t)).norm()
                }
            }
            Solid::Convex(s) => s.distance_to_point(&self.pose, p, true),
        }
    }

    /// Whether [`Part::distance`] is a closed form (for every solid but a convex polygon).
    fn distance_is_cheap(&self) -> bool {
        !matches!(self.solid, Solid::Convex(_))
    }

    /// A lower bound of [`Part::distance`], from the bounding circle.
    pub(crate) fn distance_bound(&self, p: &Point2<f64>) -> f64 {
        (p - self.centre).norm() - self.bound
    }

    /// The corners of the smallest axis-aligned box holding the part.
    pub(crate) fn aabb(&self) -> (Point2<f64>, Point2<f64>) {
        let b = match &self.solid {
            Solid::Disc(s) => s.aabb(&self.pose),
            Solid::Box(s) => s.aabb(&self.pose),
            Solid::Segment(s) => s.aabb(&self.pose),
            Solid::Convex(s) => s.aabb(&self.pose),
        };
        (b.mins, b.maxs)
    }
}

/// A ray against a disc in closed form: 0 from inside.
fn cast_disc(centre: &Point2<f64>, radius: f64, ray: &Ray, max: f64) -> Option<f64> {
    let o = ray.origin - centre;
    let c = o.norm_squared() - radius * radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = o.dot(&ray.dir);
    let disc = b * b - c;
    if b >= 0.0 || disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t <= max).then_some(t.max(0.0))
}

/// A ray against a box by its slabs, in the box's frame: 0 from inside.
fn cast_box(pose: &Isometry2<f64>, s: &Cuboid, ray: &Ray, max: f64) -> Option<f64> {
    let o = pose.inverse_transform_point(&ray.origin);
    let d = pose.rotation.inverse_transform_vector(&ray.dir);
    let (mut t0, mut t1) = (0.0f64, max);
    for i in 0..2 {
        let h = s.half_extents[i];
        if d[i].abs() < 1e-15 {
            if o[i].abs() > h {
                return None;
            }
            continue;
        }
        let (a, b) = ((-h - o[i]) / d[i], (h - o[i]) / d[i]);
        let (near, far) = if a < b { (a, b) } else { (b, a) };
        t0 = t0.max(near);
        t1 = t1.min(far);
        if t0 > t1 {
            return None;
        }
    }
    Some(t0)
}

/// A ray against a convex polygon by clipping it to each edge's half-plane
/// (Cyrus–Beck): 0 from inside.
fn cast_convex(s: &ConvexPolygon, ray: &Ray, max: f64) -> Option<f64> {
    let (mut t0, mut t1) = (0.0f64, max);
    for (v, n) in s.points().iter().zip(s.normals()) {
        // Inside the edge's half-plane where n · (x − v) ≤ 0.
        let num = n.dot(&(v - ray.origin));
        let den = n.dot(&ray.dir);
        if den.abs() < 1e-15 {
            if num < 0.0 {
                return None;
            }
            continue;
        }
        let t = num / den;
        if den < 0.0 {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
        if t0 > t1 {
            return None;
        }
    }
    Some(t0)
}

/// A ray against a segment in closed form (parry's general support-map cast is several
/// times slower for the long walls every step meets).
fn cast_segment(s: &Segment, ray: &Ray, max: f64) -> Option<f64> {
    let e = s.b - s.a;
    let denom = ray.dir.perp(&e);
    let w = s.a - ray.origin;
    if denom.abs() < 1e-15 {
        // Parallel: a hit only if the ray runs along the segment.
        if w.perp(&ray.dir).abs() > 1e-12 {
            return None;
        }
        let (ta, tb) = (w.dot(&ray.dir), (s.b - ray.origin).dot(&ray.dir));
        let (lo, hi) = (ta.min(tb), ta.max(tb));
        if hi < 0.0 {
            return None;
        }
        let t = lo.max(0.0);
        return (t <= max).then_some(t);
    }
    let t = w.perp(&e) / denom;
    let u = w.perp(&ray.dir) / denom;
    (t >= 0.0 && t <= max && (0.0..=1.0).contains(&u)).then_some(t)
}

/// Every part of a world: its obstacles' and its walls'.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    pub parts: Vec<Part>,
}

impl Scene {
    /// Writes into `out` the parts that may lie within `reach` of `p`.
    pub fn near(&self, p: &Point2<f64>, reach: f64, out: &mut Vec<u32>) {
        out.clear();
        for (i, part) in self.parts.iter().enumerate() {
            let r = reach + part.bound;
            // The circle of a long part is loose (a wall's spans the arena): where its own
            // distance is a closed form, it keeps out the parts far from `p`.
            let within = (p - part.centre).norm_squared() <= r * r
                && !(part.distance_is_cheap() && part.distance(p) > reach);
            if within {
                out.push(i as u32);
            }
        }
    }

    /// The nearest hit of each of `rays` among `candidates` into `out`, or `max` where
    /// none is closer. Part by part, each against every ray: a part's bounding circle is
    /// read once for all of them.
    pub fn cast(&self, candidates: &[u32], rays: &[Ray], max: f64, out: &mut [f64]) {
        out.fill(max);
        for &i in candidates {
            let part = &self.parts[i as usize];
            for (ray, best) in rays.iter().zip(out.iter_mut()) {
                if part.missed_by(ray) {
                    continue;
                }
                if let Some(t) = part.cast_solid(ray, *best) {
                    *best = best.min(t);
                }
            }
        }
    }

    /// [`Scene::clearance`] knowing `near`, the parts within `reach` of `p` by
    /// [`Scene::near`]: exact, and cheaper whenever something lies within reach.
    pub(crate) fn clearance_near(&self, p: &Point2<f64>, near: &[u32], reach: f64) -> f64 {
        let best = near
            .iter()
            .map(|&i| self.parts[i as usize].distance(p))
            .fold(f64::INFINITY, f64::min);
        if best <= reach {
            best
        } else {
            self.clearance(p)
        }
    }

    /// The distance from `p` to the nearest surface of any part (0 inside one).
    pub fn clearance(&self, p: &Point2<f64>) -> f64 {
        let mut best = f64::INFINITY;
        for part in &self.parts {
            if part.distance_bound(p) < best {
                best = best.min(part.distance(p));
            }
        }
        best
    }
}

/// Splits a simple polygon (either orientation) into convex pieces, each counter-
/// clockwise: the polygon itself when convex, else triangles by ear clipping.
pub(crate) fn convex_pieces(points: &[Point2<f64>]) -> Vec<Vec<Point2<f64>>> {
    let mut pts = without_straight_vertices(points);
    if signed_area(&pts) < 0.0 {
        pts.reverse();
    }
    if is_convex(&pts) {
        return vec![pts];
    }
    let mut out = Vec::new();
    let mut idx: Vec<usize> = (0..pts.len()).collect();
    // Where the last ear was: the next is usually next to it, so the search starts there.
    let mut from = 0;
    while idx.len() > 3 {
        let n = idx.len();
        let ear = (0..n).map(|k| (from + k) % n).find(|&i| {
            let (a, b, c) = (
                pts[idx[(i + n - 1) % n]],
                pts[idx[i]],
                pts[idx[(i + 1) % n]],
            );
            cross(a, b, c) > 0.0
                && idx.iter().all(|&j| {
                    let p = pts[j];
                    p == a || p == b || p == c || !in_triangle(p, a, b, c)
                })
        });
        // A simple polygon always has an ear; a degenerate one may not: stop there.
        let Some(i) = ear else { break };
        out.push(vec![
            pts[idx[(i + n - 1) % n]],
            pts[idx[i]],
            pts[idx[(i + 1) % n]],
        ]);
        idx.remove(i);
        from = i.saturating_sub(1);
    }
    if idx.len() == 3 {
        out.push(idx.iter().map(|&i| pts[i]).collect());
    }
    out
}

/// The polygon without the vertices that lie on the straight line between their
/// neighbours (the same region, fewer vertices: a circle written with rounded
/// coordinates stays convex).
fn without_straight_vertices(points: &[Point2<f64>]) -> Vec<Point2<f64>> {
    let n = points.len();
    let straight = |i: usize| {
        let (a, b, c) = (points[(i + n - 1) % n], points[i], points[(i + 1) % n]);
        cross(a, b, c) == 0.0 && (b - a).dot(&(c - b)) > 0.0
    };
    let kept: Vec<Point2<f64>> = (0..n)
        .filter(|&i| !straight(i))
        .map(|i| points[i])
        .collect();
    if kept.len() >= 3 {
        kept
    } else {
        points.to_vec()
    }
}

/// The signed area: positive for counter-clockwise vertices.
pub(crate) fn signed_area(pts: &[Point2<f64>]) -> f64 {
    let n = pts.len();
    (0..n)
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum::<f64>()
        / 2.0
}

fn cross(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> f64 {
    (b - a).perp(&(c - b))
}

fn is_convex(pts: &[Point2<f64>]) -> bool {
    let n = pts.len();
    (0..n).all(|i| cross(pts[i], pts[(i + 1) % n], pts[(i + 2) % n]) > 0.0)
}

fn in_triangle(p: Point2<f64>, a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> bool {
    cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0
}

/// Whether two closed segments `ab` and `cd` meet.
pub(crate) fn segments_meet(
    a: Point2<f64>,
    b: Point2<f64>,
    c: Point2<f64>,
    d: Point2<f64>,
) -> bool {
    let o = |p: Point2<f64>, q: Point2<f64>, r: Point2<f64>| (q - p).perp(&(r - p));
    let on = |p: Point2<f64>, q: Point2<f64>, r: Point2<f64>| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// Whether a polygon's edges cross one another (other than neighbours at their shared
/// vertex). Edges are sorted into a grid of about one cell per edge over the polygon's
/// box, and only edges sharing a cell are compared: about linear for the polygons
/// people draw, however many their vertices.
pub(crate) fn self_intersects(pts: &[Point2<f64>]) -> bool {
    let n = pts.len();
    let edge = |i: usize| (pts[i], pts[(i + 1) % n]);
    let neighbours = |i: usize, j: usize| j == i + 1 || (i == 0 && j == n - 1);
    let (mut lo, mut hi) = (pts[0], pts[0]);
    for p in pts {
        lo = Point2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let side = ((n as f64).sqrt().ceil() as usize).max(1);
    let (w, h) = (
        (hi.x - lo.x).max(f64::MIN_POSITIVE),
        (hi.y - lo.y).max(f64::MIN_POSITIVE),
    );
    let cell_of = |p: Point2<f64>| {
        let cx = (((p.x - lo.x) / w * side as f64) as usize).min(side - 1);
        let cy = (((p.y - lo.y) / h * side as f64) as usize).min(side - 1);
        (cx, cy)
    };
    let mut cells: Vec<Vec<u32>> = vec![Vec::new(); side * side];
    for i in 0..n {
        let (a, b) = edge(i);
        let (ax, ay) = cell_of(a);
        let (bx, by) = cell_of(b);
        for cy in ay.min(by)..=ay.max(by) {
            for cx in ax.min(bx)..=ax.max(bx) {
                cells[cy * side + cx].push(i as u32);
            }
        }
    }
    cells.iter().any(|edges| {
        edges.iter().enumerate().any(|(k, &i)| {
            edges[k + 1..].iter().any(|&j| {
                let (i, j) = (i.min(j) as usize, i.max(j) as usize);
                let ((a, b), (c, d)) = (edge(i), edge(j));
                !neighbours(i, j) && segments_meet(a, b, c, d)
            })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::query::RayCast;

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    #[test]
    fn rays_meet_each_kind_of_solid_where_geometry_says() {
        let ray = Ray::new(p(0.0, 0.0), Vector2::new(1.0, 0.0));
        let disc = Part::disc(p(2.0, 0.0), 0.5);
        assert!((disc.cast(&ray, 10.0).unwrap() - 1.5).abs() < 1e-12);
        let boxed = Part::cuboid(p(3.0, 0.0), Vector2::new(1.0, 4.0), 0.0);
        assert!((boxed.cast(&ray, 10.0).unwrap() - 2.5).abs() < 1e-12);
        let seg = Part::segment(p(1.0, -1.0), p(1.0, 1.0));
        assert!((seg.cast(&ray, 10.0).unwrap() - 1.0).abs() < 1e-12);
        // Along a segment, from before it and from on it; and past its end.
        let along = Part::segment(p(2.0, 0.0), p(4.0, 0.0));
        assert!((along.cast(&ray, 10.0).unwrap() - 2.0).abs() < 1e-12);
        let on = Ray::new(p(3.0, 0.0), Vector2::new(1.0, 0.0));
        assert_eq!(along.cast(&on, 10.0), Some(0.0));
        let past = Ray::new(p(0.0, 1.5), Vector2::new(1.0, 0.0));
        assert_eq!(seg.cast(&past, 10.0), None);
        // The closed form agrees with parry's cast on slanted segments.
        let slanted = Segment::new(p(1.0, -2.0), p(3.0, 1.0));
        for k in 0..20 {
            let a = -1.0 + 0.1 * k as f64;
            let r = Ray::new(p(0.0, 0.0), Vector2::new(a.cos(), a.sin()));
            let ours = cast_segment(&slanted, &r, 10.0);
            let parry = slanted.cast_ray(&Isometry2::identity(), &r, 10.0, true);
            match (ours, parry) {
                (Some(x), Some(y)) => assert!((x - y).abs() < 1e-9, "{a}: {x} {y}"),
                (x, y) => assert_eq!(x.is_some(), y.is_some(), "{a}"),
            }
        }
        let tri = Part::convex(&[p(4.0, -1.0), p(5.0, 0.0), p(4.0, 1.0)]).unwrap();
        assert!((tri.cast(&ray, 10.0).unwrap() - 4.0).abs() < 1e-12);
        // The closed forms agree with parry's casts, from outside and inside, at every
        // bearing.
        let turned = Part::cuboid(p(2.0, 1.0), Vector2::new(1.0, 0.4), 0.7);
        let parts = [&disc, &boxed, &turned, &tri];
        for (x, y) in [(0.0, 0.0), (2.0, 1.1), (3.0, -0.5), (4.2, 0.1), (6.0, 2.05)] {
            for k in 0..72 {
                let a = k as f64 * 5f64.to_radians();
                let r = Ray::new(p(x, y), Vector2::new(a.cos(), a.sin()));
                for part in parts {
                    let theirs = match &part.solid {
                        Solid::Disc(s) => s.cast_ray(&part.pose, &r, 3.0, true),
                        Solid::Box(s) => s.cast_ray(&part.pose, &r, 3.0, true),
                        Solid::Convex(s) => s.cast_ray(&part.pose, &r, 3.0, true),
                        Solid::Segment(_) => unreachable!(),
                    };
                    match (part.cast(&r, 3.0), theirs) {
                        (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "{x},{y} {k}: {a} {b}"),
                        (a, b) => assert_eq!(a.is_some(), b.is_some(), "{x},{y} {k}: {a:?} {b:?}"),
                    }
                }
            }
        }
        // Out of range, behind, or beside: no hit.
        assert_eq!(disc.cast(&ray, 1.0), None);
        assert_eq!(Part::disc(p(-2.0, 0.0), 0.5).cast(&ray, 10.0), None);
        assert_eq!(Part::disc(p(2.0, 0.6), 0.5).cast(&ray, 10.0), None);
    }

    #[test]
    fn distances_in_closed_form_are_parrys() {
        let parts = [
            Part::cuboid(p(2.0, 1.0), Vector2::new(1.0, 0.4), 0.7),
            Part::cuboid(p(-1.0, 0.0), Vector2::new(0.3, 2.0), 0.0),
            Part::segment(p(1.0, -2.0), p(3.0, 1.0)),
            Part::segment(p(0.5, 0.5), p(0.5, 0.5)),
        ];
        for i in 0..400 {
            let q = p((i % 20) as f64 * 0.3 - 2.5, (i / 20) as f64 * 0.3 - 3.0);
            for part in &parts {
                let theirs = match &part.solid {
                    Solid::Box(s) => s.distance_to_point(&part.pose, &q, true),
                    Solid::Segment(s) => s.distance_to_point(&part.pose, &q, true),
                    _ => unreachable!(),
                };
                assert!((part.distance(&q) - theirs).abs() < 1e-12, "{q}: {theirs}");
            }
        }
    }

    #[test]
    fn clearance_is_the_distance_to_the_nearest_surface() {
        let scene = Scene {
            parts: vec![
                Part::disc(p(2.0, 0.0), 0.5),
                Part::segment(p(0.0, -1.0), p(3.0, -1.0)),
            ],
        };
        assert!((scene.clearance(&p(0.0, 0.0)) - 1.0).abs() < 1e-12);
        assert!((scene.clearance(&p(2.0, -0.7)) - 0.2).abs() < 1e-12);
        assert_eq!(scene.clearance(&p(2.0, 0.1)), 0.0);
    }

    #[test]
    fn a_non_convex_polygon_becomes_triangles_of_the_same_area() {
        // An L shape, clockwise.
        let l = [
            p(0.0, 0.0),
            p(0.0, 2.0),
            p(1.0, 2.0),
            p(1.0, 1.0),
            p(2.0, 1.0),
            p(2.0, 0.0),
        ];
        let pieces = convex_pieces(&l);
        assert!(pieces.len() > 1);
        let area: f64 = pieces.iter().map(|t| signed_area(t)).sum();
        assert!((area - 3.0).abs() < 1e-12, "{area}");
        assert!(pieces.iter().all(|t| signed_area(t) > 0.0));
        let square = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)];
        assert_eq!(convex_pieces(&square).len(), 1);
    }

    #[test]
    fn a_bow_tie_crosses_itself() {
        let bow = [p(0.0, 0.0), p(1.0, 1.0), p(1.0, 0.0), p(0.0, 1.0)];
        assert!(self_intersects(&bow));
        assert!(!self_intersects(&[p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)]));
    }

    /// The grid finds what comparing every pair finds: on star-shaped polygons (simple)
    /// and on the same with vertices moved at random (mostly crossing), 3 to 300
    /// vertices, a few edges long enough to span the grid.
    #[test]
    fn the_grid_test_of_crossings_is_the_pairwise_one() {
        use rand::{Rng, SeedableRng};
        let pairwise = |pts: &[Point2<f64>]| {
            let n = pts.len();
            (0..n).any(|i| {
                (i + 1..n).any(|j| {
                    !(j == i + 1 || (i == 0 && j == n - 1))
                        && segments_meet(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n])
                })
            })
        };
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(4);
        let (mut simple, mut crossing) = (0, 0);
        for case in 0..400 {
            let n = rng.random_range(3..300);
            let mut pts: Vec<Point2<f64>> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = rng.random_range(1.0..3.0);
                    p(r * a.cos(), r * a.sin())
                })
                .collect();
            for _ in 0..case % 4 {
                let k = rng.random_range(0..n);
                pts[k] = p(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            }
            let want = pairwise(&pts);
            assert_eq!(self_intersects(&pts), want, "case {case}");
            if want {
                crossing += 1;
            } else {
                simple += 1;
            }
        }
        assert!(simple > 50 && crossing > 50, "{simple} {crossing}");
    }
}
