//! SVG figures of a plan: the membership functions of a variable (the paper's Figs. 1-3
//! and its velocity figure), and a control surface of an output over two inputs.
//! Pure functions returning SVG text; plotters' SVG backend draws text as SVG text, so
//! the bytes do not depend on the fonts of the machine.

use plotters::prelude::*;

use crate::eval::Evaluator;
use crate::fuzzy::{self, Tol};
use crate::model::ShapeKind;
use crate::plan::{Plan, PlanVar};

use super::{err, PALETTE};

const WIDTH: u32 = 720;
const HEIGHT: u32 = 420;
const SAMPLES: usize = 600;

fn axis_label(v: &PlanVar) -> String {
    match v.unit {
        Some(u) => format!("{} ({})", v.name, u.symbol()),
        None => v.name.clone(),
    }
}

/// The widest universe an axis draws: beyond, the width of the axis or of its ticks
/// overflows.
const MAX_WIDTH: f64 = 1e300;

/// `v`'s universe as an axis, or why it cannot be one.
fn axis(v: &PlanVar) -> Result<(f64, f64), String> {
    let width = v.hi - v.lo;
    if !(width.is_finite() && width <= MAX_WIDTH) {
        return Err(format!(
            "`{}`'s universe {:e} .. {:e} is too wide to plot (at most {MAX_WIDTH:e} wide)",
            v.name, v.lo, v.hi
        ));
    }
    Ok((v.lo, v.hi))
}

/// The membership functions of the input or output named `name`.
pub fn memberships(plan: &Plan, name: &str) -> Result<String, String> {
    let var = plan
        .inputs
        .iter()
        .chain(plan.outputs.iter().map(|o| &o.var))
        .find(|v| v.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = plan
                .inputs
                .iter()
                .map(|v| v.name.as_str())
                .chain(plan.outputs.iter().map(|o| o.var.name.as_str()))
                .collect();
            format!("no variable `{name}` (variables: {})", names.join(", "))
        })?;
    let tol = Tol::of(plan.profile);
    let (lo, hi) = axis(var)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("{}: membership functions of {}", plan.name, var.name),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(48)
            .build_cartesian_2d(lo..hi, 0.0..1.08)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(axis_label(var))
            .y_desc("membership")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        for (k, t) in var.terms.clone().enumerate() {
            let term = &plan.terms[t as usize];
            if matches!(
                term.shape,
                ShapeKind::Constant | ShapeKind::Linear | ShapeKind::Function
            ) {
                continue;
            }
            let p = plan.term_params(t);
            let colour = PALETTE[k % PALETTE.len()];
            let points: Vec<(f64, f64)> = (0..=SAMPLES)
                .map(|i| {
                    let x = lo + (hi - lo) * i as f64 / SAMPLES as f64;
                    (
                        x,
                        fuzzy::membership(term.shape, p, term.height, x, tol).clamp(0.0, 1.0),
                    )
                })
                .collect();
            let label = term
                .name
                .rsplit('.')
                .next()
                .unwrap_or(&term.name)
                .to_string();
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The value of `output` over inputs `x` and `y` (the other inputs at the middle of
/// their universes), as a heat map on an `n` × `n` grid.
pub fn surface(
    plan: &Plan,
    x: &str,
    y: &str,
    output: Option<&str>,
    n: usize,
) -> Result<String, String> {
    let xi = plan
        .input_named(x)
        .ok_or_else(|| format!("no input `{x}`"))?;
    let yi = plan
        .input_named(y)
        .ok_or_else(|| format!("no input `{y}`"))?;
    if xi == yi {
        return Err(format!(
            "--x and --y are both `{x}`: a surface needs two inputs"
        ));
    }
    let oi = match output {
        Some(o) => plan
            .output_named(o)
            .ok_or_else(|| format!("no output `{o}`"))?,
        None if plan.outputs.is_empty() => return Err("the file has no output".into()),
        None => 0,
    };
    let (xv, yv, ov) = (&plan.inputs[xi], &plan.inputs[yi], &plan.outputs[oi].var);
    for v in [xv, yv, ov] {
        axis(v)?;
    }
    let mut eval = Evaluator::new(plan);
    let mut row: Vec<f64> = plan.inputs.iter().map(|v| 0.5 * (v.lo + v.hi)).collect();
    let mut grid = vec![f64::NAN; n * n];
    for j in 0..n {
        for i in 0..n {
            row[xi] = xv.lo + (xv.hi - xv.lo) * (i as f64 + 0.5) / n as f64;
            row[yi] = yv.lo + (yv.hi - yv.lo) * (j as f64 + 0.5) / n as f64;
            eval.reset();
            grid[j * n + i] = eval.eval(&row)[oi];
        }
    }
    let (zlo, zhi) = (ov.lo, ov.hi);
    let colour = |z: f64| -> RGBColor {
        if z.is_nan() {
            return RGBColor(200, 200, 200);
        }
        let t = ((z - zlo) / (zhi - zlo)).clamp(0.0, 1.0);
        // Blue (low) through white to red (high).
        let (r, g, b) = if t < 0.5 {
            let s = t / 0.5;
            (40.0 + 215.0 * s, 90.0 + 165.0 * s, 200.0 + 55.0 * s)
        } else {
            let s = (t - 0.5) / 0.5;
            (255.0, 255.0 - 175.0 * s, 255.0 - 195.0 * s)
        };
        RGBColor(r as u8, g as u8, b as u8)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT + 60)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (main, bar) = root.split_vertically(HEIGHT);
        let mut chart = ChartBuilder::on(&main)
            .caption(
                format!(
                    "{}: {} over {} and {}",
                    plan.name, ov.name, xv.name, yv.name
                ),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(xv.lo..xv.hi, yv.lo..yv.hi)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(axis_label(xv))
            .y_desc(axis_label(yv))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        let (dx, dy) = ((xv.hi - xv.lo) / n as f64, (yv.hi - yv.lo) / n as f64);
        chart
            .draw_series((0..n * n).map(|k| {
                let (i, j) = (k % n, k / n);
                let x0 = xv.lo + dx * i as f64;
                let y0 = yv.lo + dy * j as f64;
                Rectangle::new([(x0, y0), (x0 + dx, y0 + dy)], colour(grid[k]).filled())
            }))
            .map_err(err)?;
        // The colour scale.
        let mut scale = ChartBuilder::on(&bar)
            .margin_left(68)
            .margin_right(12)
            .x_label_area_size(24)
            .build_cartesian_2d(zlo..zhi, 0.0..1.0)
            .map_err(err)?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_y_axis()
            .x_desc(axis_label(ov))
            .x_label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .draw()
            .map_err(err)?;
        let steps = 100;
        scale
            .draw_series((0..steps).map(|s| {
                let a = zlo + (zhi - zlo) * s as f64 / steps as f64;
                let b = zlo + (zhi - zlo) * (s + 1) as f64 / steps as f64;
                Rectangle::new([(a, 0.0), (b, 1.0)], colour(0.5 * (a + b)).filled())
            }))
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
