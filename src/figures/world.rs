//! SVG of a world and the paths run in it: obstacles, the goal and its arrival circle,
//! each path coloured by the behaviour (or action) driving it, the robot's footprint
//! every second. Several panels may stand side by side (the paper's Fig. 5).

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{err, PALETTE};
use crate::sim::world::{Shape, World};
use crate::sim::Episode;

/// One panel: a world and the episodes run in it.
pub struct Panel<'a> {
    pub title: String,
    pub world: &'a World,
    pub episodes: &'a [Episode],
}

/// Steps between footprints: one a second.
const FOOTPRINT_EVERY: usize = 10;
const PANEL_WIDTH: u32 = 640;

/// A choice's colour: the four behaviours keep theirs (the palette's first four) in
/// every figure; other choices take the rest in turn.
fn colour(label: &str, index: usize) -> RGBColor {
    PALETTE[match label {
        "goal_reaching" => 0,
        "obstacle_avoidance" => 1,
        "wall_following" => 2,
        "emergency" => 3,
        _ => 4 + index % 4,
    }]
}

fn circle(c: (f64, f64), r: f64, n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (c.0 + r * a.cos(), c.1 + r * a.sin())
        })
        .collect()
}

fn outline(shape: &Shape) -> Vec<(f64, f64)> {
    match shape {
        Shape::Disc { centre, radius } => circle((centre.x, centre.y), *radius, 48),
        Shape::Box {
            centre,
            size,
            angle,
        } => {
            let (c, s) = (angle.cos(), angle.sin());
            [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .iter()
                .map(|(u, v)| {
                    let (x, y) = (u * size.x / 2.0, v * size.y / 2.0);
                    (centre.x + c * x - s * y, centre.y + s * x + c * y)
                })
                .collect()
        }
        Shape::Segment { from, to } => vec![(from.x, from.y), (to.x, to.y)],
        Shape::Polygon { points } => points.iter().map(|p| (p.x, p.y)).collect(),
    }
}

/// The panels side by side, as SVG text.
pub fn draw(panels: &[Panel<'_>]) -> Result<String, String> {
    let height = panels
        .iter()
        .map(|p| {
            (PANEL_WIDTH as f64 * p.world.height / p.world.width).clamp(240.0, 900.0) as u32 + 70
        })
        .max()
        .unwrap_or(400);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (PANEL_WIDTH * panels.len() as u32, height))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let areas = root.split_evenly((1, panels.len().max(1)));
        for (panel, area) in panels.iter().zip(&areas) {
            draw_panel(panel, area)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw_panel(
    panel: &Panel<'_>,
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
) -> Result<(), String> {
    let w = panel.world;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(36)
        .build_cartesian_2d(0.0..w.width, 0.0..w.height)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    draw_world(&mut chart, w)?;
    // One legend entry per choice that drove any path.
    let mut used: Vec<(String, usize)> = Vec::new();
    for e in panel.episodes {
        for r in &e.rows {
            let label = &e.labels[r.choice];
            if !used.iter().any(|(l, _)| l == label) {
                used.push((label.clone(), r.choice));
            }
        }
    }
    for e in panel.episodes {
        draw_path(&mut chart, w, e)?;
    }
    for (label, index) in &used {
        let c = colour(label, *index);
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(err)?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(3)));
    }
    if !used.is_empty() {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", 12))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn draw_world(chart: &mut Chart<'_, '_>, w: &World) -> Result<(), String> {
    let grey = RGBColor(120, 120, 120);
    for shape in &w.obstacles {
        let pts = outline(shape);
        if matches!(shape, Shape::Segment { .. }) {
            chart
                .draw_series(std::iter::once(PathElement::new(pts, grey.stroke_width(3))))
                .map_err(err)?;
        } else {
            chart
                .draw_series(std::iter::once(Polygon::new(pts, grey.mix(0.6).filled())))
                .map_err(err)?;
        }
    }
    let goal = (w.goal.x, w.goal.y);
    let mut ring = circle(goal, w.arrival_radius, 48);
    ring.push(ring[0]);
    chart
        .draw_series(std::iter::once(PathElement::new(
            ring,
            BLACK.stroke_width(1),
        )))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Cross::new(goal, 6, BLACK.stroke_width(2))))
        .map_err(err)?;
    Ok(())
}

fn draw_path(chart: &mut Chart<'_, '_>, w: &World, e: &Episode) -> Result<(), String> {
    let mut points: Vec<(f64, f64)> = e
        .rows
        .iter()
        .map(|r| (r.state.position.x, r.state.position.y))
        .collect();
    points.push((e.final_state.position.x, e.final_state.position.y));
    // Runs of one choice, each joined to the next run's first point.
    let mut k = 0;
    while k < e.rows.len() {
        let choice = e.rows[k].choice;
        let mut end = k;
        while end < e.rows.len() && e.rows[end].choice == choice {
            end += 1;
        }
        let c = colour(&e.labels[choice], choice);
        chart
            .draw_series(std::iter::once(PathElement::new(
                points[k..=end].to_vec(),
                c.stroke_width(2),
            )))
            .map_err(err)?;
        k = end;
    }
    for (k, r) in e.rows.iter().enumerate().step_by(FOOTPRINT_EVERY) {
        let mut ring = circle((r.state.position.x, r.state.position.y), w.robot.radius, 24);
        ring.push(ring[0]);
        let c = colour(&e.labels[r.choice], r.choice);
        chart
            .draw_series(std::iter::once(PathElement::new(
                ring,
                c.mix(0.35).stroke_width(1),
            )))
            .map_err(err)?;
        if k == 0 {
            let (x, y) = (r.state.position.x, r.state.position.y);
            let h = r.state.theta;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(x, y), (x + 0.35 * h.cos(), y + 0.35 * h.sin())],
                    BLACK.stroke_width(2),
                )))
                .map_err(err)?;
            // The label sits opposite the heading, clear of the path's start.
            let (lx, ly) = (x - 0.45 * h.cos() - 0.3, y - 0.45 * h.sin() + 0.25);
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("start {}", e.start),
                    (lx, ly),
                    ("sans-serif", 12),
                )))
                .map_err(err)?;
        }
    }
    let end = (e.final_state.position.x, e.final_state.position.y);
    let marker = match e.outcome {
        crate::sim::Outcome::Collided => Cross::new(end, 5, RED.stroke_width(2)),
        _ => Cross::new(end, 3, BLACK.stroke_width(1)),
    };
    chart.draw_series(std::iter::once(marker)).map_err(err)?;
    Ok(())
}
