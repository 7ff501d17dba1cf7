//! `fzc plot FILE --var NAME -o OUT.svg`: a variable's membership functions;
//! `fzc plot FILE --x IN [--z OUT] [--fix NAME=VALUE …] -o OUT.svg`: an output's transfer
//! curve over one input; `fzc plot FILE --x IN1 --y IN2 [--z OUT] [--fix NAME=VALUE …]
//! -o OUT.svg` (or `--surface OUT.svg` for `-o`): its control surface over two.
//!
//! The inputs on no axis are held at their `--fix` values, the others at the middle of
//! their universes; the figure says where each is held, and a note on standard error
//! names those held by default.

use super::compile_or_report;
use crate::error::{Done, Fail};
use fzc::figures::rules::{self, Slice};
use fzc::fld;

pub(super) struct Args<'a> {
    pub file: &'a str,
    /// The variable whose membership functions to draw.
    pub var: Option<&'a str>,
    /// The SVG file to write (`-o`).
    pub output: Option<&'a str>,
    /// The SVG file of a surface, the older spelling of `-o` with `--x` and `--y`.
    pub surface: Option<&'a str>,
    pub x: Option<&'a str>,
    pub y: Option<&'a str>,
    /// The output a curve or a surface shows.
    pub z: Option<&'a str>,
    /// `NAME=VALUE`: inputs held off the axes.
    pub fix: &'a [String],
    pub color: bool,
}

/// The figure the flags ask for.
enum Figure<'a> {
    Memberships(&'a str),
    Curve(&'a str),
    Surface(&'a str, &'a str),
}

const USAGE: &str = "give --var NAME -o OUT.svg (membership functions), --x INPUT -o OUT.svg \
                     (a transfer curve) or --x IN1 --y IN2 -o OUT.svg (a control surface)";

pub(super) fn run(a: Args<'_>) -> Done {
    let (figure, path) = match figure(&a) {
        Ok(f) => f,
        Err(why) => {
            errln!("error: {why}");
            return Err(Fail::Io);
        }
    };
    let fixed = match a
        .fix
        .iter()
        .map(|f| parse_fix(f))
        .collect::<Result<Vec<_>, _>>()
    {
        Ok(f) => f,
        Err(why) => {
            errln!("error: {why}");
            return Err(Fail::Io);
        }
    };
    let compiled = compile_or_report(a.file, a.color)?;
    let plan = &compiled.plan;
    let drawn = match figure {
        Figure::Memberships(var) => rules::memberships(plan, var).map(|svg| (svg, Vec::new())),
        Figure::Curve(x) => Slice::new(plan, &[x], a.z, &fixed)
            .and_then(|s| rules::curve(plan, &s).map(|svg| (svg, s.held_by_default(plan)))),
        Figure::Surface(x, y) => Slice::new(plan, &[x, y], a.z, &fixed)
            .and_then(|s| rules::surface(plan, &s, 60).map(|svg| (svg, s.held_by_default(plan)))),
    };
    match drawn {
        Ok((svg, held)) => match super::write_atomic(path, svg.as_bytes()) {
            Ok(()) => {
                if !held.is_empty() {
                    let whose = if held.len() == 1 {
                        "its universe"
                    } else {
                        "their universes"
                    };
                    errln!(
                        "note: held at the middle of {whose}: {}; hold elsewhere with --fix NAME=VALUE",
                        held.join(", ")
                    );
                }
                Ok(())
            }
            Err(e) => {
                errln!("error: cannot write \"{path}\": {e}");
                Err(Fail::Io)
            }
        },
        Err(why) => {
            errln!("error: {why}");
            Err(Fail::Io)
        }
    }
}

/// The figure the flags ask for and the file to write it to, or why the flags do not go
/// together.
fn figure<'a>(a: &Args<'a>) -> Result<(Figure<'a>, &'a str), String> {
    if let Some(var) = a.var {
        let others: Vec<&str> = [
            ("--surface", a.surface.is_some()),
            ("--x", a.x.is_some()),
            ("--y", a.y.is_some()),
            ("--z", a.z.is_some()),
            ("--fix", !a.fix.is_empty()),
        ]
        .into_iter()
        .filter_map(|(flag, given)| given.then_some(flag))
        .collect();
        if !others.is_empty() {
            return Err(format!(
                "--var draws a variable's membership functions and takes -o OUT.svg alone, not {}; \
                 for a curve give --x INPUT -o OUT.svg, for a surface --x IN1 --y IN2 -o OUT.svg",
                others.join(", ")
            ));
        }
        let path = a
            .output
            .ok_or("--var needs -o OUT.svg, the file to write")?;
        return Ok((Figure::Memberships(var), path));
    }
    let path = match (a.surface, a.output) {
        (Some(_), Some(_)) => {
            return Err(
                "--surface OUT.svg and -o OUT.svg both name the file to write: give one \
                        (the output the figure shows is --z NAME)"
                    .into(),
            )
        }
        (Some(path), None) => {
            if a.x.is_none() || a.y.is_none() {
                return Err("--surface needs --x INPUT and --y INPUT".into());
            }
            path
        }
        (None, Some(path)) => path,
        (None, None) if a.x.is_some() => {
            return Err("give -o OUT.svg, the file to write the figure to".into())
        }
        (None, None) => return Err(USAGE.into()),
    };
    match (a.x, a.y) {
        (Some(x), Some(y)) => Ok((Figure::Surface(x, y), path)),
        (Some(x), None) => Ok((Figure::Curve(x), path)),
        (None, Some(_)) => Err(
            "--y needs --x INPUT: --x alone draws a transfer curve, --x with --y a surface".into(),
        ),
        (None, None) => Err(USAGE.into()),
    }
}

/// `--fix NAME=VALUE` as a name and a number, or why it is not one.
fn parse_fix(arg: &str) -> Result<(&str, f64), String> {
    let Some((name, value)) = arg.split_once('=') else {
        return Err(format!(
            "--fix {arg}: expected NAME=VALUE, an input and the value to hold it at"
        ));
    };
    let (name, value) = (name.trim(), value.trim());
    if name.is_empty() {
        return Err(format!(
            "--fix {arg}: expected NAME=VALUE, and the name is missing"
        ));
    }
    match fld::parse_number(value) {
        Some(v) if v.is_finite() => Ok((name, v)),
        _ => Err(format!(
            "--fix {arg}: expected a number for `{name}`, found `{value}`"
        )),
    }
}
