//! SVG figures of a plan: the membership functions of a variable (the paper's Figs. 1-3
//! and its velocity figure), and an output over one input (a transfer curve) or two (a
//! control surface), the other inputs held where a [`Slice`] says, which the figure
//! writes below itself.
//! Pure functions returning SVG text; plotters' SVG backend draws text as SVG text, so
//! the bytes do not depend on the fonts of the machine.

use plotters::coord::Shift;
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
        for (k, t) in var.terms.iter().enumerate() {
            let term = &plan.terms[t];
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

/// An input held still while a curve or a surface sweeps others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Held {
    /// The input, by its index in the plan's inputs.
    pub input: usize,
    /// Where it is held, in the input's unit.
    pub value: f64,
    /// No `--fix` named it: it is held at the middle of its universe.
    pub by_default: bool,
}

/// What a curve or a surface shows: one output over one input (a curve) or two (a
/// surface), every other input held. Disabled inputs play no part in the rules: they are
/// held at the middle of their universes too, but only listed when fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct Slice {
    /// The output shown, by its index in the plan's outputs.
    pub output: usize,
    /// The inputs along the axes, by index: x, then y for a surface.
    pub axes: Vec<usize>,
    /// The other inputs, in the plan's order, and where each is held.
    pub held: Vec<Held>,
}

/// The flags that name the axes, in order, for messages.
const AXIS_FLAGS: [&str; 2] = ["--x", "--y"];

impl Slice {
    /// The slice of `plan` along the inputs named `axes` (one or two), showing the output
    /// named `output` (default: the first), with the inputs of `fixed` held at their
    /// values and every other input at the middle of its universe; or why there is none
    /// (an unknown name, a value outside a universe, an input both on an axis and fixed).
    /// Messages name the flags of `fzc plot`: `--x`, `--y`, `--z`, `--fix`.
    pub fn new(
        plan: &Plan,
        axes: &[&str],
        output: Option<&str>,
        fixed: &[(&str, f64)],
    ) -> Result<Slice, String> {
        if axes.is_empty() || axes.len() > AXIS_FLAGS.len() {
            return Err(format!(
                "a curve has one input along its axis and a surface two, not {}",
                axes.len()
            ));
        }
        let mut on_axes = Vec::with_capacity(axes.len());
        for (name, flag) in axes.iter().zip(AXIS_FLAGS) {
            on_axes.push(input_index(plan, flag, &format!("{flag} {name}"), name)?);
        }
        if let [x, y] = on_axes[..] {
            if x == y {
                return Err(format!(
                    "--x and --y are both `{}`: a surface needs two inputs",
                    axes[0]
                ));
            }
        }
        let output = match output {
            Some(name) => plan.output_named(name).map(|o| o.index()).ok_or_else(|| {
                let outputs: Vec<&str> = plan.outputs.iter().map(|o| o.var.name.as_str()).collect();
                let what = if plan.input_named(name).is_some() {
                    format!("`{name}` is an input, and --z names an output")
                } else {
                    format!("no output `{name}`")
                };
                format!("--z {name}: {what} (outputs: {})", outputs.join(", "))
            })?,
            None if plan.outputs.is_empty() => {
                return Err("the file has no output to plot".into());
            }
            None => 0,
        };
        let mut at: Vec<Option<f64>> = vec![None; plan.inputs.len()];
        for &(name, value) in fixed {
            let shown = format!("--fix {name}={}", number(value));
            let i = input_index(plan, "--fix", &shown, name)?;
            let v = &plan.inputs[i];
            if let Some(k) = on_axes.iter().position(|&a| a == i) {
                return Err(format!(
                    "{shown}: `{name}` is along the {} axis (given by {}); hold another input, or draw `{name}` along the axis without fixing it",
                    &AXIS_FLAGS[k][2..],
                    AXIS_FLAGS[k]
                ));
            }
            if let Some(before) = at[i] {
                return Err(format!(
                    "--fix {name}: given twice ({} and {}); fix each input once",
                    number(before),
                    number(value)
                ));
            }
            if !(v.lo <= value && value <= v.hi) {
                return Err(format!(
                    "{shown}: {} is outside `{name}`'s universe {} .. {}{}",
                    number(value),
                    number(v.lo),
                    number(v.hi),
                    unit_suffix(v)
                ));
            }
            at[i] = Some(value);
        }
        let held = plan
            .inputs
            .iter()
            .enumerate()
            .filter(|(i, v)| !on_axes.contains(i) && (v.enabled || at[*i].is_some()))
            .map(|(i, v)| Held {
                input: i,
                value: at[i].unwrap_or(middle(v)),
                by_default: at[i].is_none(),
            })
            .collect();
        Ok(Slice {
            output,
            axes: on_axes,
            held,
        })
    }

    /// A row of inputs for the evaluator: every held input at its value, every other
    /// (the axes', disabled ones) at the middle of its universe.
    pub fn row(&self, plan: &Plan) -> Vec<f64> {
        let mut row: Vec<f64> = plan.inputs.iter().map(middle).collect();
        for h in &self.held {
            row[h.input] = h.value;
        }
        row
    }

    /// Where the held inputs are, for the figure: `with service = 5, food held at 5
    /// (middle)`; `None` when no input is held.
    pub fn note(&self, plan: &Plan) -> Option<String> {
        let parts: Vec<String> = self
            .held
            .iter()
            .map(|h| {
                let v = &plan.inputs[h.input];
                if h.by_default {
                    format!("{} held at {} (middle)", v.name, value_in(h.value, v))
                } else {
                    format!("{} = {}", v.name, value_in(h.value, v))
                }
            })
            .collect();
        (!parts.is_empty()).then(|| format!("with {}", parts.join(", ")))
    }

    /// The inputs held at the middle of their universes because no `--fix` named them,
    /// each as `food = 5`; empty when there are none.
    pub fn held_by_default(&self, plan: &Plan) -> Vec<String> {
        self.held
            .iter()
            .filter(|h| h.by_default)
            .map(|h| {
                let v = &plan.inputs[h.input];
                format!("{} = {}", v.name, value_in(h.value, v))
            })
            .collect()
    }
}

/// The input named `name`, given by `flag` (as `shown`: `--fix FL=300`), or an error
/// naming the inputs there are.
fn input_index(plan: &Plan, flag: &str, shown: &str, name: &str) -> Result<usize, String> {
    plan.input_named(name).map(|i| i.index()).ok_or_else(|| {
        let names: Vec<String> = plan.inputs.iter().map(|v| v.name.clone()).collect();
        let what = if plan.output_named(name).is_some() {
            format!("`{name}` is an output, and {flag} names an input")
        } else {
            format!("no input `{name}`")
        };
        let hint = crate::check::suggest::best(name, &names)
            .map(|b| format!("; did you mean `{b}`?"))
            .unwrap_or_default();
        format!("{shown}: {what} (inputs: {}){hint}", names.join(", "))
    })
}

/// The middle of `v`'s universe, where an input no one fixed is held.
fn middle(v: &PlanVar) -> f64 {
    0.5 * (v.lo + v.hi)
}

/// ` mm` for a variable in millimetres, nothing for one without a unit.
fn unit_suffix(v: &PlanVar) -> String {
    v.unit
        .map(|u| format!(" {}", u.symbol()))
        .unwrap_or_default()
}

/// `x` in `v`'s unit: `450 mm`.
fn value_in(x: f64, v: &PlanVar) -> String {
    format!("{}{}", number(x), unit_suffix(v))
}

/// `x` as a reader wants it: as written when that is short (`0.25`, `-180`), else to six
/// significant digits (`0.333333`, `1.5e300`).
fn number(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= 10 || !x.is_finite() {
        return plain;
    }
    let a = x.abs();
    if (1e-4..1e6).contains(&a) {
        let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        let s = format!("{x:.5e}");
        match s.split_once('e') {
            Some((m, e)) => {
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.')
                } else {
                    m
                };
                format!("{m}e{e}")
            }
            None => s,
        }
    }
}

/// The widest line of a note under a figure, in characters.
const NOTE_WIDTH: usize = 96;
/// The height of a line of a note under a figure, in pixels.
const NOTE_LINE: u32 = 18;

/// `note` in lines of at most [`NOTE_WIDTH`] characters, broken after commas (a part
/// longer than a line is a line of its own).
fn wrap(note: &str) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for part in note.split_inclusive(", ") {
        if !line.is_empty() && line.chars().count() + part.trim_end().chars().count() > NOTE_WIDTH {
            lines.push(line.trim_end().to_string());
            line.clear();
        }
        line.push_str(part);
    }
    if !line.trim().is_empty() {
        lines.push(line.trim_end().to_string());
    }
    lines
}

/// The height of the band below a figure that `lines` take.
fn band_height(lines: &[String]) -> u32 {
    if lines.is_empty() {
        0
    } else {
        NOTE_LINE * lines.len() as u32 + 12
    }
}

/// Draws `lines` into `band`, the strip below a figure.
fn draw_note(band: &DrawingArea<SVGBackend<'_>, Shift>, lines: &[String]) -> Result<(), String> {
    for (k, line) in lines.iter().enumerate() {
        band.draw(&Text::new(
            line.clone(),
            (12, 6 + (NOTE_LINE as usize * k) as i32),
            ("sans-serif", 14),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// How many points a transfer curve samples: 200 steps, both ends of the universe
/// included.
pub const CURVE_SAMPLES: usize = 201;

/// The output of `slice` (one input along its axis) at `n` points evenly spaced over the
/// axis input's universe, both ends included: (input, output) pairs, the output NaN where
/// it has no value. Each point is evaluated afresh, as `fzc eval` evaluates one row.
pub fn curve_points(plan: &Plan, slice: &Slice, n: usize) -> Result<Vec<(f64, f64)>, String> {
    let [xi] = slice.axes[..] else {
        return Err(format!(
            "a curve has one input along its axis, not {}",
            slice.axes.len()
        ));
    };
    let xv = &plan.inputs[xi];
    axis(xv)?;
    let n = n.max(2);
    let mut eval = Evaluator::new(plan);
    let mut row = slice.row(plan);
    Ok((0..n)
        .map(|i| {
            let x = if i + 1 == n {
                xv.hi
            } else {
                xv.lo + (xv.hi - xv.lo) * i as f64 / (n - 1) as f64
            };
            row[xi] = x;
            eval.reset();
            (x, eval.eval(&row)[slice.output])
        })
        .collect())
}

/// The transfer curve of `slice`: its output against its one axis input, over that
/// input's universe at [`CURVE_SAMPLES`] points; the line breaks where the output has no
/// value (NaN: no rule fires). The held inputs are written below the figure.
pub fn curve(plan: &Plan, slice: &Slice) -> Result<String, String> {
    let points = curve_points(plan, slice, CURVE_SAMPLES)?;
    let (xv, ov) = (&plan.inputs[slice.axes[0]], &plan.outputs[slice.output].var);
    let (xlo, xhi) = axis(xv)?;
    axis(ov)?;
    // The output's universe, widened to any value beyond it (a linear term's can be).
    let (ylo, yhi) = points
        .iter()
        .map(|p| p.1)
        .filter(|y| y.is_finite())
        .fold((ov.lo, ov.hi), |(lo, hi), y| (lo.min(y), hi.max(y)));
    if !(yhi - ylo).is_finite() || yhi - ylo > MAX_WIDTH {
        return Err(format!(
            "`{}`'s values {ylo:e} .. {yhi:e} are too far apart to plot (at most {MAX_WIDTH:e})",
            ov.name
        ));
    }
    let mut lines = slice.note(plan).map(|n| wrap(&n)).unwrap_or_default();
    if points.iter().any(|p| !p.1.is_finite()) {
        lines.push(format!(
            "the line breaks where `{}` has no value (no rule fires)",
            ov.name
        ));
    }
    let colour = PALETTE[0];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT + band_height(&lines)))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (main, band) = root.split_vertically(HEIGHT);
        let mut chart = ChartBuilder::on(&main)
            .caption(
                format!("{}: {} over {}", plan.name, ov.name, xv.name),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(xlo..xhi, ylo..yhi)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(axis_label(xv))
            .y_desc(axis_label(ov))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        for run in points.split(|p| !p.1.is_finite()) {
            match run {
                [] => {}
                [one] => {
                    chart
                        .draw_series(std::iter::once(Circle::new(*one, 2, colour.filled())))
                        .map_err(err)?;
                }
                _ => {
                    chart
                        .draw_series(LineSeries::new(run.iter().copied(), colour.stroke_width(2)))
                        .map_err(err)?;
                }
            }
        }
        draw_note(&band, &lines)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The control surface of `slice` (two inputs along its axes): its output over x and y
/// as a heat map on an `n` × `n` grid, a colour scale below; NaN (no value) is grey. The
/// held inputs are written below the scale.
pub fn surface(plan: &Plan, slice: &Slice, n: usize) -> Result<String, String> {
    let [xi, yi] = slice.axes[..] else {
        return Err(format!(
            "a surface has two inputs along its axes, not {}",
            slice.axes.len()
        ));
    };
    let oi = slice.output;
    let (xv, yv, ov) = (&plan.inputs[xi], &plan.inputs[yi], &plan.outputs[oi].var);
    for v in [xv, yv, ov] {
        axis(v)?;
    }
    let mut eval = Evaluator::new(plan);
    let mut row = slice.row(plan);
    let mut grid = vec![f64::NAN; n * n];
    for j in 0..n {
        for i in 0..n {
            row[xi] = xv.lo + (xv.hi - xv.lo) * (i as f64 + 0.5) / n as f64;
            row[yi] = yv.lo + (yv.hi - yv.lo) * (j as f64 + 0.5) / n as f64;
            eval.reset();
            grid[j * n + i] = eval.eval(&row)[oi];
        }
    }
    let lines = slice.note(plan).map(|n| wrap(&n)).unwrap_or_default();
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
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT + 60 + band_height(&lines)))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (figure, band) = root.split_vertically(HEIGHT + 60);
        let (main, bar) = figure.split_vertically(HEIGHT);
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
        draw_note(&band, &lines)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::{number, wrap, NOTE_WIDTH};

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(450.0), "450");
        assert_eq!(number(-0.25), "-0.25");
        assert_eq!(number(0.1 + 0.2), "0.3");
        assert_eq!(number(1.0 / 3.0), "0.333333");
        assert_eq!(number(2.0e300), "2e300");
        assert_eq!(number(-1.234567e-9), "-1.23457e-9");
    }

    #[test]
    fn notes_wrap_after_commas() {
        let note = (0..20)
            .map(|k| format!("input_{k} held at {k} (middle)"))
            .collect::<Vec<_>>()
            .join(", ");
        let lines = wrap(&note);
        assert!(lines.len() > 1);
        assert!(lines.iter().all(|l| l.chars().count() <= NOTE_WIDTH));
        assert_eq!(lines.join(" "), note);
        assert_eq!(wrap("with x = 1"), ["with x = 1"]);
    }
}
