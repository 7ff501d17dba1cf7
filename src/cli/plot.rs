//! `fzc plot FILE --var NAME -o OUT.svg` and
//! `fzc plot FILE --surface OUT.svg --x IN1 --y IN2 [--output NAME]`

use super::compile_or_report;

pub(super) struct Args<'a> {
    pub file: &'a str,
    pub var: Option<&'a str>,
    pub output_file: Option<&'a str>,
    pub surface: Option<&'a str>,
    pub x: Option<&'a str>,
    pub y: Option<&'a str>,
    pub output: Option<&'a str>,
    pub color: bool,
}

pub(super) fn run(a: Args<'_>) -> u8 {
    let compiled = match compile_or_report(a.file, a.color) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let plan = &compiled.plan;
    let (svg, path) = match (a.var, a.surface) {
        (Some(var), None) => {
            let Some(path) = a.output_file else {
                eprintln!("error: --var needs -o OUT.svg");
                return 2;
            };
            (crate::figures::rules::memberships(plan, var), path)
        }
        (None, Some(path)) => {
            let (Some(x), Some(y)) = (a.x, a.y) else {
                eprintln!("error: --surface needs --x INPUT and --y INPUT");
                return 2;
            };
            (
                crate::figures::rules::surface(plan, x, y, a.output, 60),
                path,
            )
        }
        _ => {
            eprintln!("error: give --var NAME -o OUT.svg, or --surface OUT.svg --x IN1 --y IN2");
            return 2;
        }
    };
    match svg {
        Ok(svg) => match super::write_atomic(path, svg.as_bytes()) {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("error: cannot write \"{path}\": {e}");
                2
            }
        },
        Err(why) => {
            eprintln!("error: {why}");
            2
        }
    }
}
