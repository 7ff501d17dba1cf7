//! `fzc eval FILE (--input NAME=VALUE … | --data IN.fld|IN.csv) [--format fld|csv] [--decimals N] [--profile P] [--explain [--row N]] [--watch]`

use super::{compile_through, out, read_text, watch, FsLoader};
use crate::error::{Done, Fail};
use fzc::check::Loader;
use fzc::eval::{trace, Evaluator};
use fzc::fld;
use fzc::plan::Plan;

pub(super) struct Args<'a> {
    pub file: &'a str,
    pub inputs: &'a [String],
    pub data: Option<&'a str>,
    pub decimals: usize,
    /// Comma-separated output (a header, then rows) instead of FLD.
    pub csv: bool,
    /// Evaluate under this profile instead of the file's.
    pub profile: Option<&'a str>,
    pub explain: bool,
    pub row: usize,
    pub color: bool,
    /// Evaluate again whenever the rule file, a file it reached, or the data changes.
    pub watch: bool,
}

pub(super) fn run(a: Args<'_>) -> Done {
    if !a.watch {
        return once(&a, &mut FsLoader::default());
    }
    let named: Vec<String> = std::iter::once(a.file)
        .chain(a.data)
        .map(String::from)
        .collect();
    watch::run(&named, "evaluating again", || {
        let mut loader = watch::Recorder::default();
        // Each run's outcome is what it printed; the watch goes on.
        let _ = once(&a, &mut loader);
        loader.into_paths()
    })
}

/// One evaluation, the rule files read through `loader`.
fn once(a: &Args<'_>, loader: &mut dyn Loader) -> Done {
    if a.data == Some("-") && a.inputs.is_empty() && !a.explain && a.file != "-" {
        let compiled = compile_through(a.file, loader, a.color)?;
        return match super::plan_under(&compiled, a.profile)? {
            Some(plan) => stream(&plan, a.decimals),
            None => stream(&compiled.plan, a.decimals),
        };
    }
    let data = match a.data {
        Some(path) => Some((path, read_data(a.file, path)?)),
        None => None,
    };
    let compiled = compile_through(a.file, loader, a.color)?;
    let relowered = super::plan_under(&compiled, a.profile)?;
    let plan = relowered.as_ref().unwrap_or(&compiled.plan);
    let rows = match (data, a.inputs.is_empty()) {
        (Some((path, text)), true) => data_rows(plan, path, &text)?,
        (None, false) => vec![input_row(plan, a.inputs)?],
        (Some(_), false) => {
            errln!("error: give either --input or --data, not both");
            return Err(Fail::Io);
        }
        (None, true) => {
            errln!("error: give the inputs with --input NAME=VALUE or --data FILE.fld");
            return Err(Fail::Io);
        }
    };
    let mut eval = Evaluator::new(plan);
    let enabled: Vec<usize> = (0..plan.inputs().len())
        .filter(|i| plan.inputs()[*i].enabled)
        .collect();
    let mut text = String::new();
    let header: Vec<&str> = enabled
        .iter()
        .map(|i| plan.inputs()[*i].name.as_str())
        .chain(plan.outputs().iter().map(|o| o.var.name.as_str()))
        .collect();
    let sep = if a.csv { "," } else { " " };
    text.push_str(&header.join(sep));
    text.push('\n');
    for (k, row) in rows.iter().enumerate() {
        let values = eval.eval(row);
        let cells: Vec<String> = enabled
            .iter()
            .map(|i| row[*i])
            .chain(values.iter().copied())
            .map(|v| fld::format_value(v, a.decimals))
            .collect();
        text.push_str(&cells.join(sep));
        text.push('\n');
        if a.explain && k + 1 == a.row {
            err!("{}", trace(&eval, row, k + 1));
        }
    }
    if a.explain && a.row > rows.len() {
        errln!(
            "error: --row {} but there {}",
            a.row,
            if rows.len() == 1 {
                "is 1 row".to_string()
            } else {
                format!("are {} rows", rows.len())
            }
        );
        return Err(Fail::Io);
    }
    out(&text);
    Ok(())
}

fn input_row(plan: &Plan, inputs: &[String]) -> Result<Vec<f64>, Fail> {
    let mut row = vec![f64::NAN; plan.inputs().len()];
    let mut given = vec![false; plan.inputs().len()];
    for arg in inputs {
        let Some((name, value)) = arg.split_once('=') else {
            errln!("error: --input {arg}: expected NAME=VALUE");
            return Err(Fail::Io);
        };
        let Some(i) = plan.input_named(name.trim()) else {
            let names: Vec<String> = plan.inputs().iter().map(|v| v.name.clone()).collect();
            let hint = fzc::check::closest_name(name.trim(), &names)
                .map(|b| format!("; did you mean `{b}`?"))
                .unwrap_or_default();
            errln!(
                "error: --input {arg}: no input `{}` (inputs: {}){hint}",
                name.trim(),
                names.join(", ")
            );
            return Err(Fail::Io);
        };
        let Some(v) = fld::parse_number(value.trim()) else {
            errln!(
                "error: --input {arg}: expected a number, found `{}`",
                value.trim()
            );
            return Err(Fail::Io);
        };
        row[i.index()] = v;
        given[i.index()] = true;
    }
    let missing: Vec<&str> = plan
        .inputs()
        .iter()
        .zip(&given)
        .filter(|(v, g)| v.enabled && !**g)
        .map(|(v, _)| v.name.as_str())
        .collect();
    if !missing.is_empty() {
        errln!("error: missing --input for {}", missing.join(", "));
        return Err(Fail::Io);
    }
    Ok(row)
}

/// Reads the data file of rule file `file`, before the rules: an unreadable file is IO
/// (2), which wins over the rules' errors. Both cannot be standard input.
pub(super) fn read_data(file: &str, data: &str) -> Result<String, Fail> {
    if data == "-" && file == "-" {
        errln!("error: the rule file and the data cannot both come from standard input");
        return Err(Fail::Io);
    }
    read_text(data)
}

/// The rows of FLD or CSV `text` as input vectors of `plan`: with a header, columns
/// matched by name; without, the first n are the inputs. CSV is a `.csv` file, or text
/// whose first line has a comma.
pub(super) fn data_rows(plan: &Plan, path: &str, text: &str) -> Result<Vec<Vec<f64>>, Fail> {
    let csv = path.to_ascii_lowercase().ends_with(".csv") || fld::looks_like_csv(text);
    let parsed = if csv {
        fld::parse_csv(text)
    } else {
        fld::parse(text)
    };
    let table = parsed.map_err(|e| {
        errln!("{path}:{}:{}: error: {}", e.line, e.column, e.message);
        Fail::Input
    })?;
    let columns = match &table.header {
        Some(names) => columns(plan, path, names, if csv { "," } else { " " })?,
        None => (0..plan.inputs().len()).collect(),
    };
    let mut rows = Vec::with_capacity(table.rows.len());
    for (line, values) in &table.rows {
        rows.push(input_of(plan, path, &columns, *line, values)?);
    }
    Ok(rows)
}

/// Which column holds each input of `plan`, from a header's names (`usize::MAX`: none,
/// for a disabled input); `sep` joins the names back in a message.
fn columns(plan: &Plan, path: &str, names: &[String], sep: &str) -> Result<Vec<usize>, Fail> {
    let mut cols = Vec::new();
    for v in plan.inputs() {
        match names.iter().position(|n| *n == v.name) {
            Some(c) => cols.push(c),
            None if !v.enabled => cols.push(usize::MAX),
            None => {
                // A first line of numbers with one typo reads as a header: say so.
                let numeric = names
                    .iter()
                    .filter(|n| fzc::fld::parse_number(n).is_some())
                    .count();
                let hint = if numeric > 0 {
                    format!(" (the first line, `{}`, was read as a header because not all of it is numbers)", names.join(sep))
                } else {
                    String::new()
                };
                errln!(
                    "{path}:1:1: error: the header has no column for input `{}`{hint}",
                    v.name
                );
                return Err(Fail::Input);
            }
        }
    }
    Ok(cols)
}

/// The input vector of the row at `line`.
fn input_of(
    plan: &Plan,
    path: &str,
    columns: &[usize],
    line: usize,
    values: &[f64],
) -> Result<Vec<f64>, Fail> {
    let mut row = Vec::with_capacity(columns.len());
    for (i, c) in columns.iter().enumerate() {
        match values.get(*c) {
            Some(v) => row.push(*v),
            None if *c == usize::MAX => row.push(f64::NAN),
            None => {
                errln!(
                    "{path}:{line}:1: error: expected {} values, one per input, found {} (no value for `{}`)",
                    columns.iter().filter(|c| **c != usize::MAX).count(),
                    values.len(),
                    plan.inputs()[i].name
                );
                return Err(Fail::Input);
            }
        }
    }
    Ok(row)
}

/// `--data -`: each row of standard input answered as it arrives, the output flushed
/// after each row, so that a program can drive the engine through a pipe.
fn stream(plan: &Plan, decimals: usize) -> Done {
    use std::io::{BufRead, Write};
    let mut eval = Evaluator::new(plan);
    let enabled: Vec<usize> = (0..plan.inputs().len())
        .filter(|i| plan.inputs()[*i].enabled)
        .collect();
    let header: Vec<&str> = enabled
        .iter()
        .map(|i| plan.inputs()[*i].name.as_str())
        .chain(plan.outputs().iter().map(|o| o.var.name.as_str()))
        .collect();
    let stdout = std::io::stdout();
    let mut w = stdout.lock();
    let mut write = |text: &str| -> Result<(), Fail> {
        match w.write_all(text.as_bytes()).and_then(|()| w.flush()) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
            Err(e) => {
                errln!("error: cannot write to standard output: {e}");
                Err(Fail::Io)
            }
        }
    };
    write(&format!("{}\n", header.join(" ")))?;
    let mut reader = fld::Reader::default();
    let mut columns: Vec<usize> = (0..plan.inputs().len()).collect();
    let mut read = 0usize;
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let mut bytes = Vec::new();
    for number in 1.. {
        bytes.clear();
        match input.read_until(b'\n', &mut bytes) {
            Ok(0) => break,
            Ok(n) => read += n,
            Err(e) => {
                errln!("error: cannot read standard input: {e}");
                return Err(Fail::Io);
            }
        }
        if read > fzc::front::fz::MAX_FILE_SIZE {
            errln!("-:{number}:1: error: standard input is larger than 16 MiB");
            return Err(Fail::Input);
        }
        let Ok(line) = std::str::from_utf8(&bytes) else {
            errln!("-:{number}:1: error: the line is not valid UTF-8");
            return Err(Fail::Input);
        };
        let had_header = reader.header.is_some();
        let values = match reader.line(line.trim_end_matches(['\n', '\r']), number) {
            Ok(v) => v,
            Err(e) => {
                errln!("-:{}:{}: error: {}", e.line, e.column, e.message);
                return Err(Fail::Input);
            }
        };
        if !had_header {
            if let Some(names) = &reader.header {
                columns = self::columns(plan, "-", names, " ")?;
            }
        }
        let Some(values) = values else { continue };
        let row = input_of(plan, "-", &columns, number, &values)?;
        let outputs = eval.eval(&row);
        let cells: Vec<String> = enabled
            .iter()
            .map(|i| row[*i])
            .chain(outputs.iter().copied())
            .map(|v| fld::format_value(v, decimals))
            .collect();
        write(&format!("{}\n", cells.join(" ")))?;
    }
    Ok(())
}
