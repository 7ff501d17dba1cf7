//! The robot's memory of what its rays hit, and the path it plans over that memory.
//!
//! Every ray that sees a surface marks the 5 cm cell of its hit point. The memory is
//! kept in the odometry frame, which the simulator's exact odometry makes the world
//! frame. Over the cells it keeps, for each, the distance to the nearest remembered hit
//! (up to [`SOFT`]); a cell nearer a hit than the robot's radius cannot hold the robot's
//! centre. Toward the goal, A* finds the cheapest path over the cells, where what was
//! never seen is free (an optimistic plan, as D* Lite and TangentBug plan), and a cell
//! costs more the closer it is to a hit, so that the path keeps to the middle of a
//! passage. The plan is made again only when a new hit blocks a cell of the path, or
//! the robot strays from it.
//!
//! What the behaviours read is `path_error`, from [`Memory::lookahead`]: the bearing of a point a short
//! way along the path, less the heading. Where the remembered hits leave no path to the
//! goal, there is no plan, and the signal reads 180: the robot turns on the spot.
//!
//! Architecture Invariant: nothing here allocates per step. The grids and the path are
//! sized in [`Memory::new`]; the search's heap starts with a cell's worth of room each
//! and keeps whatever it grows to, so that a step allocates nothing once episodes are
//! under way (the allocation test counts it).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use nalgebra::{Point2, Vector2};

use super::robot::{Robot, State};

/// The side of a cell, m, in an arena of up to [`MAX_CELLS`] such cells.
pub(crate) const CELL: f64 = 0.05;
/// The most cells a memory holds (100 × 100 m at 5 cm; its grids take 17 bytes a cell,
/// about 70 MB, and the search and the path may grow to 28 more): a larger arena
/// gets larger cells, so that no arena a world may have exhausts memory, and no plan:
/// there `path_error` is the goal's bearing.
pub(crate) const MAX_CELLS: f64 = 4.0e6;
/// How far a remembered hit makes cells dearer, m.
pub(crate) const SOFT: f64 = 0.5;
/// How much dearer a cell next to the robot's reach of a hit is than a free one.
const NEAR_COST: f32 = 4.0;
/// How far along the path the steered-for point lies, m.
pub(crate) const LOOKAHEAD: f64 = 0.3;
/// The room beyond the robot's radius a planned cell keeps from every hit, m: the
/// distances are from cell centres, so a little more than the radius.
const BLOCK_MARGIN: f64 = 0.04;
/// The room beyond the robot's radius a straight line to the steered-for point keeps, m.
const CLEAR_MARGIN: f32 = 0.05;
/// Within this much room beyond the blocking distance of a hit, the steered-for point
/// comes nearer, down to half the lookahead, m.
const NEAR_ROOM: f64 = 0.1;
/// How far from the robot the straight line to the steered-for point may keep less than
/// the full margin, when the robot is nearer a surface than that already, m.
const NEAR_START: f64 = 0.1;
/// How far from the path the robot may stray before the plan is made again, m.
const STRAY: f64 = 0.2;
/// Two hits nearer each other than this are one surface: the robot's diameter, less a
/// margin for noise, m.
const JOIN: f64 = 0.35;
/// How much the A* estimate weighs the straight distance left: above 1, fewer cells are
/// searched for a path that may cost up to this factor more than the cheapest.
const HEURISTIC_WEIGHT: f32 = 1.3;
/// A blocked cell of the path fewer than this many cells ahead of the robot calls for a
/// new plan at once.
const SOON: usize = 20;
/// A blocked cell of the path farther ahead calls for a new plan within this many steps.
const REPLAN_EVERY: u32 = 10;
/// How far past its outermost hits a joined surface is taken to go on, m.
const EXTEND: f64 = 0.025;
/// A reading this close to the top of the sensor range may be noise on "nothing seen".
const NOTHING_MARGIN: f64 = 0.05;

/// The most columns a hit's stamp spans, 2 ⌈SOFT / CELL⌉ + 1 (cells are never smaller),
/// rounded up to a multiple of 8.
const STAMP_WIDTH: usize = (2 * (SOFT / CELL) as usize + 3).div_ceil(8) * 8;

/// [`Memory::touched`] when no hit changed a cell.
const UNTOUCHED: [usize; 4] = [usize::MAX, 0, usize::MAX, 0];

/// An open cell of the A* search, as [`open`] packs it.
type Open = Reverse<u64>;

/// An open cell as one number: its estimate's bits (a positive `f32`'s bits order as
/// the number does) above its index, so that the heap compares once.
fn open(f: f32, k: usize) -> Open {
    Reverse((u64::from(f.to_bits()) << 32) | k as u64)
}

/// The eight steps from a cell to its neighbours, as `(dx, dy)`: a node records the
/// one its cheapest known path arrived by.
const STEPS: [(isize, isize); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// A cell as the A* search knows it, in 8 bytes with the path's way back: the search
/// keeps no other array per cell.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    /// The cheapest cost from the start found so far.
    g: f32,
    /// The search `g` belongs to, times 16; plus 8 once that search expanded the cell;
    /// plus the index in [`STEPS`] of the step its cheapest known path arrived by.
    tag: u32,
}

impl Node {
    /// The tag without the step: the search, and whether it expanded the cell.
    fn state(self) -> u32 {
        self.tag & !7
    }
}

/// The memory and the planner's scratch, sized once for an arena.
#[derive(Debug, Clone)]
pub(crate) struct Memory {
    /// The side of a cell, m: [`CELL`], or more in a very large arena.
    cell: f64,
    /// Cells per metre, 1 / `cell`: a product where a quotient would be slower.
    per_m: f64,
    /// How many cells a hit's stamp reaches on each side, ⌈SOFT / cell⌉, and how many
    /// of them the robot's radius (and one) covers.
    reach: isize,
    inner: isize,
    nx: usize,
    ny: usize,
    /// `nx` and `ny` as numbers, to compare a position's cell coordinates with.
    extent: (f64, f64),
    /// The robot's radius: a cell nearer a hit cannot hold its centre.
    block: f32,
    occupied: Vec<bool>,
    /// The cells a hit changed since the last [`Memory::reset`], as inclusive bounds
    /// `[x0, x1, y0, y1]` (none while `x0 > x1`): a reset need only restore these.
    touched: [usize; 4],
    /// Per cell, the squared distance from its centre to the nearest remembered hit, at
    /// most SOFT²: squares, so that a new hit lowers them without a square root.
    near2: Vec<f32>,
    /// The search's record of each cell, side by side for the neighbours it reads.
    nodes: Vec<Node>,
    search: u32,
    heap: BinaryHeap<Open>,
    /// Cells from the robot to the goal; empty when there is no plan.
    path: Vec<u32>,
    /// The centre of each cell of the path.
    path_at: Vec<Point2<f64>>,
    /// Per cell, 1 + its index on the current path, or 0 off it.
    on_path: Vec<u32>,
    /// Where along the path the robot was last.
    along: usize,
    replan: bool,
    /// A cell of the path far ahead became blocked: plan again soon.
    stale: bool,
    /// Steps since the last plan.
    since: u32,
    /// No path exists over what is remembered: none will while nothing is forgotten.
    unreachable: bool,
    /// Per ray, this step's hit and the last step's.
    hits: Vec<Option<Point2<f64>>>,
    last: Vec<Option<Point2<f64>>>,
    /// The rays in order of bearing: neighbours see neighbouring surfaces.
    order: Vec<usize>,
}

impl Memory {
    /// A memory for an arena of `width` × `height` m and `robot`.
    pub fn new(width: f64, height: f64, robot: &Robot) -> Memory {
        let radius = robot.radius;
        let mut order: Vec<usize> = (0..robot.rays.len()).collect();
        order.sort_by(|&a, &b| robot.rays[a].total_cmp(&robot.rays[b]));
        let cell = CELL.max((width * height / MAX_CELLS).sqrt());
        let nx = ((width / cell).ceil() as usize).max(1);
        let ny = ((height / cell).ceil() as usize).max(1);
        let n = nx * ny;
        let block = radius + BLOCK_MARGIN;
        Memory {
            cell,
            per_m: 1.0 / cell,
            reach: (SOFT / cell).ceil() as isize,
            inner: (block / cell).ceil() as isize + 1,
            nx,
            ny,
            extent: (nx as f64, ny as f64),
            block: block as f32,
            occupied: vec![false; n],
            touched: UNTOUCHED,
            near2: vec![(SOFT * SOFT) as f32; n],
            nodes: vec![Node::default(); n],
            search: 0,
            heap: BinaryHeap::with_capacity(n),
            path: Vec::with_capacity(n),
            path_at: Vec::with_capacity(n),
            on_path: vec![0; n],
            along: 0,
            replan: true,
            stale: false,
            since: 0,
            unreachable: false,
            hits: vec![None; robot.rays.len()],
            last: vec![None; robot.rays.len()],
            order,
        }
    }

    /// Forgets everything: a new episode.
    pub fn reset(&mut self) {
        let [x0, x1, y0, y1] = std::mem::replace(&mut self.touched, UNTOUCHED);
        if x0 <= x1 {
            for row in (y0..=y1).map(|iy| iy * self.nx) {
                self.occupied[row + x0..=row + x1].fill(false);
                self.near2[row + x0..=row + x1].fill((SOFT * SOFT) as f32);
            }
        }
        self.forget_path();
        self.hits.fill(None);
        self.last.fill(None);
    }

    /// Remembers every surface of `scene`, as if every cell had been seen: the map an
    /// upper-bound planner starts with.
    pub(crate) fn remember_world(&mut self, scene: &super::geom::Scene) {
        let near = self.cell * std::f64::consts::FRAC_1_SQRT_2;
        for k in 0..self.nx * self.ny {
            let c = self.centre(k);
            if scene.clearance(&c) <= near {
                self.mark(&c);
            }
        }
    }

    /// Forgets the path but not the hits: a new episode in a world already known.
    pub(crate) fn forget_path(&mut self) {
        self.clear_path();
        self.replan = true;
        self.stale = false;
        self.since = 0;
        self.unreachable = false;
    }

    fn clear_path(&mut self) {
        for &k in &self.path {
            self.on_path[k as usize] = 0;
        }
        self.path.clear();
        self.path_at.clear();
        self.along = 0;
    }

    fn cell_of(&self, p: &Point2<f64>) -> Option<usize> {
        let (x, y) = (p.x * self.per_m, p.y * self.per_m);
        if !(x >= 0.0 && y >= 0.0 && x < self.extent.0 && y < self.extent.1) {
            return None;
        }
        // SAFETY: both are finite and in 0..nx and 0..ny (checked above), which fit a
        // u32: the truncation is exact and skips `as`'s saturation checks, which cost
        // more than the rest of a lookup on the hottest path of a step.
        let (ix, iy) = unsafe {
            (
                x.to_int_unchecked::<u32>() as usize,
                y.to_int_unchecked::<u32>() as usize,
            )
        };
        Some(iy * self.nx + ix)
    }

    /// The distance from cell `k`'s centre to the nearest remembered hit, at most SOFT.
    fn near(&self, k: usize) -> f32 {
        self.near2[k].sqrt()
    }

    fn centre(&self, k: usize) -> Point2<f64> {
        Point2::new(
            ((k % self.nx) as f64 + 0.5) * self.cell,
            ((k / self.nx) as f64 + 0.5) * self.cell,
        )
    }

    /// Remembers the hits of one step's rays (`readings`, m from the body edge, along
    /// `direction(i)` for ray `i`, as [`Robot::ray_direction`] gives it) from the robot
    /// at `state`. Two hits close enough that the robot could not pass between
    /// them are joined by a line of hits, so that the memory holds surfaces, not points:
    /// the hits of rays next to each other, and each ray's hit and its hit of the step
    /// before.
    pub(crate) fn observe(
        &mut self,
        robot: &Robot,
        state: &State,
        direction: impl Fn(usize) -> Vector2<f64>,
        readings: &[f64],
    ) {
        let top = robot.range.1;
        for (i, &reading) in readings.iter().enumerate() {
            let hit = (reading < top - NOTHING_MARGIN)
                .then(|| state.position + direction(i) * (robot.radius + reading));
            if let Some(p) = hit {
                self.mark(&p);
                if let Some(q) = self.last[i] {
                    self.join(&q, &p);
                }
            }
            self.hits[i] = hit;
        }
        let n = self.order.len();
        for w in 0..n {
            // The next by bearing, round to the first.
            let (i, j) = (
                self.order[w],
                self.order[if w + 1 == n { 0 } else { w + 1 }],
            );
            if let (Some(p), Some(q)) = (self.hits[i], self.hits[j]) {
                self.join(&p, &q);
            }
        }
        std::mem::swap(&mut self.last, &mut self.hits);
    }

    /// Marks the line from `p` to `q` as hits, where the robot could not pass between.
    fn join(&mut self, p: &Point2<f64>, q: &Point2<f64>) {
        let d = q - p;
        let len = d.norm();
        if !(self.cell..JOIN).contains(&len) {
            return;
        }
        let steps = (len * 2.0 * self.per_m).ceil() as usize;
        for k in 1..steps {
            self.mark(&(p + d * (k as f64 / steps as f64)));
        }
        // A surface goes on a little past the hits that show it: the end of a thin wall
        // lies beyond the last hit on it.
        let u = d / len;
        self.mark(&(p - u * EXTEND));
        self.mark(&(q + u * EXTEND));
    }

    fn mark(&mut self, p: &Point2<f64>) {
        if let Some(k) = self.cell_of(p) {
            if !self.occupied[k] {
                self.occupied[k] = true;
                self.stamp(p);
            }
        }
    }

    /// Lowers the distance-to-hit of the cells around a new hit at `p`. A cell of the
    /// path that becomes blocked calls for a new plan: at once where the robot is about
    /// to reach it, at the next [`REPLAN_EVERY`] steps otherwise.
    #[inline(never)]
    fn stamp(&mut self, p: &Point2<f64>) {
        let (cell, reach, inner) = (self.cell, self.reach, self.inner);
        let (cx, cy) = ((p.x * self.per_m) as isize, (p.y * self.per_m) as isize);
        let block2 = self.block * self.block;
        let soft2 = (SOFT * SOFT) as f32;
        let (x0, x1) = ((cx - reach).max(0), (cx + reach).min(self.nx as isize - 1));
        let (y0, y1) = ((cy - reach).max(0), (cy + reach).min(self.ny as isize - 1));
        if x0 > x1 || y0 > y1 {
            return;
        }
        // The cells the hit blocks lie within the robot's radius of it: only their rows
        // and columns are looked up on the path.
        let (b0, b1) = ((cx - inner).max(x0) as usize, (cx + inner).min(x1) as usize);
        let (x0, x1, y0, y1) = (x0 as usize, x1 as usize, y0 as usize, y1 as usize);
        let t = &mut self.touched;
        *t = [t[0].min(x0), t[1].max(x1), t[2].min(y0), t[3].max(y1)];
        // The squared x-distances of the columns, the same on every row.
        let mut dx2 = [f32::INFINITY; STAMP_WIDTH];
        let width = (x1 - x0 + 1).min(STAMP_WIDTH);
        let (dx0, cell32) = ((((x0 as f64) + 0.5) * cell - p.x) as f32, cell as f32);
        for (j, v) in dx2[..width].iter_mut().enumerate() {
            let dx = dx0 + j as f32 * cell32;
            *v = dx * dx;
        }
        let planned = !self.path.is_empty();
        for iy in y0 as isize..=y1 as isize {
            let dy = (iy as f64 + 0.5) * cell - p.y;
            let dy2 = (dy * dy) as f32;
            if dy2 >= soft2 {
                // Every cell of the row is as far as the memory looks, or farther.
                continue;
            }
            let row = iy as usize * self.nx;
            if planned
                && (iy - cy).abs() <= inner
                && self.on_path[row + b0..=row + b1]
                    .iter()
                    .fold(0, |any, &i| any | i)
                    != 0
            {
                for ix in b0..=b1 {
                    let k = row + ix;
                    if self.on_path[k] != 0
                        && dx2[ix - x0] + dy2 < block2
                        && self.near2[k] >= block2
                    {
                        if (self.on_path[k] as usize) < self.along + SOON {
                            self.replan = true;
                        } else {
                            self.stale = true;
                        }
                    }
                }
            }
            // A select rather than `f32::min` (no distance here is NaN), over a row of a
            // fixed width where it fits (the columns past the stamp's are infinitely far
            // and change nothing): the compiler makes this a vector loop.
            let lower = |near2: &mut f32, dx2: f32| {
                let d2 = dx2 + dy2;
                *near2 = if d2 < *near2 { d2 } else { *near2 };
            };
            if let Some(cells) = self
                .near2
                .get_mut(row + x0..row + x0 + STAMP_WIDTH)
                .filter(|_| x0 + STAMP_WIDTH <= self.nx)
            {
                let cells: &mut [f32; STAMP_WIDTH] = cells.try_into().expect("the stamp's width");
                for (c, &d) in cells.iter_mut().zip(&dx2) {
                    lower(c, d);
                }
            } else {
                let cells = &mut self.near2[row + x0..row + x0 + width];
                for (c, &d) in cells.iter_mut().zip(&dx2[..width]) {
                    lower(c, d);
                }
            }
        }
    }

    /// Plans from `from` to within `radius` of `goal`; false when no path exists over
    /// what is remembered.
    #[inline(never)]
    fn plan(&mut self, from: &Point2<f64>, goal: &Point2<f64>, radius: f64) -> bool {
        self.clear_path();
        let Some(start) = self.cell_of(from) else {
            return false;
        };
        self.search += 1;
        if self.search > u32::MAX / 16 {
            self.nodes.fill(Node::default());
            self.search = 1;
        }
        let (seen, closed) = (16 * self.search, 16 * self.search + 8);
        self.heap.clear();
        let cell = self.cell;
        // The goal region: cells whose centre is within the arrival radius, less a
        // margin for the cell's own size.
        let target = (radius - cell).max(cell / 2.0);
        // Positions in cells, where cell (ix, iy) has its centre at (ix, iy): the goal's,
        // and the start's.
        let per_m = self.per_m;
        let at = |p: &Point2<f64>| ((p.x * per_m - 0.5) as f32, (p.y * per_m - 0.5) as f32);
        let ((gx, gy), (fx, fy)) = (at(goal), at(from));
        let (target_cells, cell32) = ((target / cell) as f32, cell as f32);
        let target2 = target_cells * target_cells;
        // The straight distance left, weighted: the search goes for the goal rather than
        // proving its path the cheapest (a path within HEURISTIC_WEIGHT of it).
        let h = |ix: usize, iy: usize| {
            let (dx, dy) = (ix as f32 - gx, iy as f32 - gy);
            ((dx * dx + dy * dy).sqrt() - target_cells).max(0.0) * cell32 * HEURISTIC_WEIGHT
        };
        let (block2, soft, soft2) = (self.block * self.block, SOFT as f32, (SOFT * SOFT) as f32);
        let near_scale = NEAR_COST / (soft - self.block);
        let (sx, sy) = (start % self.nx, start / self.nx);
        self.nodes[start] = Node { g: 0.0, tag: seen };
        self.heap.push(open(h(sx, sy), start));
        let diag = std::f64::consts::SQRT_2 as f32 * cell32;
        let mut reached = None;
        while let Some(Reverse(entry)) = self.heap.pop() {
            let k = (entry & u64::from(u32::MAX)) as usize;
            if self.nodes[k].state() == closed {
                continue;
            }
            self.nodes[k].tag |= 8;
            let (ix, iy) = (k % self.nx, k / self.nx);
            let (dgx, dgy) = (ix as f32 - gx, iy as f32 - gy);
            if dgx * dgx + dgy * dgy <= target2 {
                reached = Some(k);
                break;
            }
            let g = self.nodes[k].g;
            for (way, &(dx, dy)) in STEPS.iter().enumerate() {
                let (jx, jy) = (ix.wrapping_add_signed(dx), iy.wrapping_add_signed(dy));
                if jx >= self.nx || jy >= self.ny {
                    continue;
                }
                let j = jy * self.nx + jx;
                let tag = self.nodes[j].state();
                if tag == closed {
                    continue;
                }
                // What a step into the cell costs, per metre: more the nearer a hit. The
                // robot's own cell and its neighbours may be nearer a hit than it may
                // come: it is there, so it can leave.
                let near2 = self.near2[j];
                let cost = if near2 >= soft2 {
                    1.0
                } else if near2 >= block2 {
                    1.0 + (soft - near2.sqrt()) * near_scale
                } else {
                    let (ex, ey) = (jx as f32 - fx, jy as f32 - fy);
                    if ex * ex + ey * ey >= 4.0 {
                        continue;
                    }
                    1.0 + NEAR_COST
                };
                let step = if dx != 0 && dy != 0 { diag } else { cell32 };
                let ng = g + step * cost;
                if tag != seen || ng < self.nodes[j].g {
                    self.nodes[j] = Node {
                        g: ng,
                        tag: seen | way as u32,
                    };
                    self.heap.push(open(ng + h(jx, jy), j));
                }
            }
        }
        let Some(mut k) = reached else {
            return false;
        };
        loop {
            self.path.push(k as u32);
            if k == start {
                break;
            }
            // Back by the step the cheapest path arrived by.
            let (dx, dy) = STEPS[(self.nodes[k].tag & 7) as usize];
            k = k.wrapping_add_signed(-(dy * self.nx as isize + dx));
        }
        self.path.reverse();
        for (i, &k) in self.path.iter().enumerate() {
            self.on_path[k as usize] = i as u32 + 1;
            self.path_at.push(self.centre(k as usize));
        }
        true
    }

    /// The bearing (rad, world frame) from `position` of the point [`LOOKAHEAD`] along
    /// the path to the goal, planning again first where needed; `None` without a plan.
    pub(crate) fn lookahead(
        &mut self,
        position: &Point2<f64>,
        goal: &Point2<f64>,
        radius: f64,
    ) -> Option<f64> {
        if self.cell > CELL {
            // Cells too coarse to plan through (an arena far over 100 × 100 m): the goal's
            // own bearing, as without a memory.
            let v = goal - position;
            return Some(v.y.atan2(v.x));
        }
        if !self.replan && !self.path.is_empty() {
            // Where along the path the robot is now: the nearest of the next few cells.
            let end = (self.along + 40).min(self.path.len());
            let window = self.path_at[self.along..end]
                .iter()
                .enumerate()
                .map(|(i, c)| (self.along + i, (c - position).norm_squared()));
            let (i, d2) = window.fold((self.along, f64::INFINITY), |best, x| {
                if x.1 < best.1 {
                    x
                } else {
                    best
                }
            });
            if d2 > STRAY * STRAY {
                self.replan = true;
            } else {
                self.along = i;
            }
        }
        self.since += 1;
        if self.stale && self.since >= REPLAN_EVERY {
            self.replan = true;
        }
        if self.replan && !self.unreachable {
            self.replan = false;
            self.stale = false;
            self.since = 0;
            if !self.plan(position, goal, radius) {
                self.unreachable = true;
            }
        }
        if self.path.is_empty() {
            return None;
        }
        // The farthest point within the lookahead that the robot sees in a straight line
        // with room to spare: steering for a point past a corner would cut the corner.
        // At least a few cells on, so that the bearing is not that of the robot's own
        // cell.
        let first = (self.along + 3).min(self.path.len() - 1);
        let mut ahead = self.path_at[first];
        // Close to a surface, a nearer point: the robot keeps to the path round a corner.
        let here = self.cell_of(position).map_or(SOFT as f32, |k| self.near(k));
        let room = ((here - self.block) as f64 / NEAR_ROOM).clamp(0.5, 1.0);
        let reach = LOOKAHEAD * room;
        for c in &self.path_at[first + 1..] {
            if (c - position).norm_squared() > reach * reach || !self.clear_line(position, c) {
                break;
            }
            ahead = *c;
        }
        if self.path.len() - self.along <= 1 {
            ahead = *goal;
        }
        let v = ahead - position;
        Some(v.y.atan2(v.x))
    }

    /// Whether every cell on the straight line from `a` to `b` keeps the robot's radius
    /// and a margin from every remembered hit.
    #[inline(never)]
    fn clear_line(&self, a: &Point2<f64>, b: &Point2<f64>) -> bool {
        let d = b - a;
        let len = d.norm();
        let steps = (len * 2.0 * self.per_m).ceil().max(1.0) as usize;
        // Near a surface already, the line's first stretch need only keep the room the
        // robot has; beyond, the margin too. Squares, as the memory keeps them.
        let here = self.cell_of(a).map_or(SOFT as f32, |k| self.near(k));
        let full = self.block + CLEAR_MARGIN;
        let start = full.min(here).max(self.block);
        let (start2, full2) = (start * start, full * full);
        (1..=steps).all(|i| {
            let t = i as f64 / steps as f64;
            let need2 = if t * len < NEAR_START { start2 } else { full2 };
            self.cell_of(&(a + d * t))
                .is_none_or(|k| self.near2[k] >= need2)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot_at(x: f64, y: f64, theta: f64) -> State {
        State {
            position: Point2::new(x, y),
            theta,
            speed: 0.0,
        }
    }

    /// Readings of a lone ray straight ahead (the others see nothing).
    fn ahead(robot: &Robot, reading: f64) -> Vec<f64> {
        let mut r = vec![robot.range.1; robot.rays.len()];
        let front = robot.rays.iter().position(|&b| b == 10.0).unwrap();
        r[front] = reading;
        r
    }

    /// Hits along a wall from (3, 0) to (3, 4) in a 6 × 6 arena, seen from the left.
    fn walled() -> Memory {
        let robot = Robot::default();
        let mut m = Memory::new(6.0, 6.0, &robot);
        for i in 0..=80 {
            let y = i as f64 * 0.05;
            let s = robot_at(2.5, y, -10f64.to_radians());
            m.observe(
                &robot,
                &s,
                |i| robot.ray_direction(&s, i),
                &ahead(&robot, 0.3),
            );
        }
        m
    }

    /// A reset restores only the cells hits changed: what it leaves is a new memory's,
    /// after hits in the middle, at every edge and in the corners.
    #[test]
    fn a_reset_memory_is_a_new_one() {
        let robot = Robot::default();
        let fresh = Memory::new(6.0, 5.0, &robot);
        let mut m = Memory::new(6.0, 5.0, &robot);
        m.join(&Point2::new(0.5, 0.5), &Point2::new(0.5, 4.5));
        for p in [
            (0.0, 0.0),
            (5.99, 4.99),
            (0.02, 4.9),
            (5.9, 0.01),
            (3.0, 2.5),
        ] {
            m.mark(&Point2::new(p.0, p.1));
        }
        assert!(m.occupied.iter().any(|&o| o));
        m.reset();
        assert_eq!(m.occupied, fresh.occupied);
        assert_eq!(m.near2, fresh.near2);
        // And again, from a box of other bounds.
        m.mark(&Point2::new(1.0, 1.0));
        m.reset();
        assert_eq!(m.occupied, fresh.occupied);
        assert_eq!(m.near2, fresh.near2);
    }

    #[test]
    fn the_path_goes_around_what_was_seen() {
        let mut m = walled();
        let from = Point2::new(1.0, 2.0);
        let goal = Point2::new(5.0, 2.0);
        let bearing = m.lookahead(&from, &goal, 0.3).unwrap();
        // The wall ends at y = 4: the way round is up, to the left of the goal's bearing.
        assert!(bearing > 0.3, "{bearing}");
        let top = m
            .path
            .iter()
            .map(|&k| m.centre(k as usize).y)
            .fold(0.0, f64::max);
        assert!(top > 4.2, "{top}");
        // Every cell of the path keeps the robot's radius from every hit.
        assert!(m.path.iter().all(|&k| m.near(k as usize) >= 0.2));
    }

    #[test]
    fn without_hits_the_path_is_straight_and_a_closed_goal_has_none() {
        let mut m = Memory::new(6.0, 6.0, &Robot::default());
        let b = m
            .lookahead(&Point2::new(1.0, 1.0), &Point2::new(5.0, 5.0), 0.3)
            .unwrap();
        assert!((b - std::f64::consts::FRAC_PI_4).abs() < 0.2, "{b}");
        // A ring of hits around the goal, seen from the goal by a robot turning there.
        let robot = Robot::default();
        let mut m = Memory::new(6.0, 6.0, &robot);
        for i in 0..400 {
            let s = robot_at(4.0, 4.0, i as f64 * std::f64::consts::TAU / 400.0);
            m.observe(
                &robot,
                &s,
                |i| robot.ray_direction(&s, i),
                &ahead(&robot, 0.4),
            );
        }
        assert_eq!(
            m.lookahead(&Point2::new(1.0, 1.0), &Point2::new(4.0, 4.0), 0.3),
            None
        );
    }
}
