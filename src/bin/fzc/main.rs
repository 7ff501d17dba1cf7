//! The `fzc` command line: with `fzc::fs`, the only part of fzc that reads files,
//! writes files, prints, or reads the clock. One file per command; this one parses the
//! arguments, runs the command and maps its outcome to the exit code.
//!
//! Exit codes, every command: 0 done; 1 the input has errors or the job failed; 2 usage
//! or IO. IO wins over errors.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

/// `eprint!` that cannot panic: a write to standard error that fails (a full device) is
/// remembered, and the run exits 2 ([`main`]). A closed pipe ends the run at once
/// (SIGPIPE: exit 141).
macro_rules! err {
    ($($arg:tt)*) => {
        $crate::to_stderr(format_args!($($arg)*))
    };
}

/// `eprintln!` that cannot panic, as [`err!`].
macro_rules! errln {
    () => {
        $crate::to_stderr(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::to_stderr(format_args!("{}\n", format_args!($($arg)*)))
    };
}

use fzc::fs::{read_bounded, FsLoader};

mod bench;
mod check;
mod convert;
mod demo;
mod emit;
mod error;
mod eval;
mod files;
mod fmt;
mod load;
mod lsp;
mod plan;
mod plot;
mod sim;
mod train;
mod watch;

use std::io::{IsTerminal, Write};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::{Parser, Subcommand, ValueEnum};

use fzc::check::Loader;

use crate::error::{exit_code, Done, Fail};
use crate::files::{write_atomic, write_set};

/// fzc: the fuzzy-rule compiler for behaviour-based robot control.
#[derive(Parser, Debug)]
#[command(name = "fzc", version, about, long_about = None)]
struct Cli {
    /// When to colour diagnostics (NO_COLOR turns `auto` off).
    #[arg(long, value_enum, default_value_t = Color::Auto, global = true)]
    color: Color,
    /// Allow a warning everywhere (such as W004): neither printed nor counted; repeat
    /// for more. `// fzc: allow(W004)` in a file allows it where it is written.
    #[arg(long, value_name = "CODE", global = true, value_parser = warning_code)]
    allow: Vec<fzc::diag::Code>,
    #[command(subcommand)]
    command: Command,
}

/// A warning's code for `--allow`.
fn warning_code(s: &str) -> Result<fzc::diag::Code, String> {
    match fzc::diag::Code::parse(s) {
        Some(c) if c.severity() == fzc::diag::Severity::Warning => Ok(c),
        Some(c) => Err(format!(
            "{} is an error; only warnings can be allowed",
            c.as_str()
        )),
        None => Err(format!("`{s}` is not a diagnostic code (W001, W002, …)")),
    }
}

/// The warnings `--allow` names, set once by [`main`] before any command runs.
static ALLOWED: std::sync::OnceLock<Vec<fzc::diag::Code>> = std::sync::OnceLock::new();

/// Leaves out of `diagnostics` the warnings `--allow` names.
fn drop_allowed(diagnostics: &mut Vec<fzc::diag::Diagnostic>) {
    if let Some(allowed) = ALLOWED.get().filter(|a| !a.is_empty()) {
        diagnostics.retain(|d| d.is_error() || !allowed.contains(&d.code));
    }
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum Color {
    Auto,
    Always,
    Never,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum MessageFormat {
    Human,
    Json,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub(crate) enum ExportFormat {
    /// fuzzylite's FLL.
    Fll,
    /// MATLAB's FIS (version 2.0).
    Fis,
    /// IEC 61131-7's FCL, as fuzzylite writes it.
    Fcl,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum DataFormat {
    /// fuzzylite's FLD: values separated by one space.
    Fld,
    /// Comma-separated values.
    Csv,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum EmitLang {
    C,
    Rust,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
enum PlanFormat {
    Text,
    Json,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Check .fz, .fll, .fis and .fcl files (and the modules and behaviours they name), and world .toml files.
    Check {
        /// Files to check; `-` reads standard input.
        #[arg(required = true)]
        files: Vec<String>,
        /// Count warnings as errors for the exit code.
        #[arg(long)]
        deny_warnings: bool,
        /// `json`: one diagnostic object per line on standard output.
        #[arg(long, value_enum, default_value_t = MessageFormat::Human)]
        message_format: MessageFormat,
        /// Check again whenever a file changes: those named, and every module, behaviour
        /// or world file the last check read (or failed to); runs until Ctrl-C.
        #[arg(long)]
        watch: bool,
    },
    /// Rewrite .fz files in their canonical layout, in place; every comment is kept.
    Fmt {
        /// Files to format; `-` reads standard input and writes standard output.
        #[arg(required = true)]
        files: Vec<String>,
        /// Write nothing: print the name of each file that would change, and exit 1 if any
        /// would.
        #[arg(long)]
        check: bool,
    },
    /// Print the evaluation plan of a file: a numbered listing, or JSON.
    Plan {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        #[arg(long, value_enum, default_value_t = PlanFormat::Text)]
        format: PlanFormat,
    },
    /// Evaluate a file on inputs; prints FLD or CSV (a header, then one row per input row).
    Eval {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        /// An input value, NAME=VALUE in the variable's unit; repeat for each input.
        #[arg(long = "input", value_name = "NAME=VALUE")]
        inputs: Vec<String>,
        /// Rows of inputs in FLD (whitespace-separated) or CSV (comma-separated: a .csv
        /// file, or a first line with a comma); an optional header of names; `-` is
        /// standard input.
        #[arg(long, value_name = "IN.fld|IN.csv")]
        data: Option<String>,
        /// The output: FLD (space-separated) or CSV (comma-separated), each with a header.
        #[arg(long, value_enum, default_value_t = DataFormat::Fld)]
        format: DataFormat,
        /// Digits after the decimal point (0 to 60).
        #[arg(long, default_value_t = 9, value_parser = clap::value_parser!(u16).range(0..=60))]
        decimals: u16,
        /// Evaluate under this profile instead of the file's: exact, fuzzylite6 or matlab.
        #[arg(long)]
        profile: Option<String>,
        /// Print the trace of one row to standard error: rule degrees, activated terms.
        #[arg(long)]
        explain: bool,
        /// The row `--explain` traces, from 1.
        #[arg(long, default_value_t = 1, requires = "explain", value_parser = clap::value_parser!(u64).range(1..))]
        row: u64,
        /// Evaluate again, on the same inputs, whenever a file changes: the rule file,
        /// every module or behaviour the last run read (or failed to), and the data;
        /// runs until Ctrl-C.
        #[arg(long)]
        watch: bool,
    },
    /// Draw as SVG a variable's membership functions, or an output over one input or two.
    #[command(after_help = "Examples:
  fzc plot rules/goal.fz --var steering -o steering.svg
  fzc plot rules/goal.fz --x path_error -o curve.svg
  fzc plot rules/goal.fz --x distance --y path_error --z velocity -o surface.svg
  fzc plot rules/avoid.fz --x FL --y FR --fix LU=200 -o avoid.svg")]
    Plot {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        /// The variable whose membership functions to draw (with -o).
        #[arg(long)]
        var: Option<String>,
        /// The SVG file to write.
        #[arg(
            short = 'o',
            long = "output",
            alias = "output-file",
            value_name = "OUT.svg"
        )]
        output: Option<String>,
        /// The SVG file of a control surface (with --x and --y): the same as -o OUT.svg.
        #[arg(long, value_name = "OUT.svg")]
        surface: Option<String>,
        /// The input along the horizontal axis: alone, a transfer curve; with --y, a
        /// surface.
        #[arg(long, value_name = "INPUT")]
        x: Option<String>,
        /// The input along the vertical axis of a surface.
        #[arg(long, value_name = "INPUT")]
        y: Option<String>,
        /// The output the curve or the surface shows (default: the first).
        #[arg(long, value_name = "OUTPUT")]
        z: Option<String>,
        /// Hold an input off the axes at VALUE (in its unit); repeat for more. The others
        /// are held at the middle of their universes; the figure says where each is held.
        #[arg(long, value_name = "NAME=VALUE")]
        fix: Vec<String>,
    },
    /// Time the evaluation of a file on rows of inputs, in process.
    Bench {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        /// Rows of inputs in FLD or CSV, read as `fzc eval --data` reads them.
        #[arg(long, value_name = "IN.fld")]
        data: String,
        /// Evaluate under this profile instead of the file's: exact, fuzzylite6 or matlab.
        #[arg(long)]
        profile: Option<String>,
        /// Sample every integral defuzzifier at this resolution.
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
        resolution: Option<u32>,
    },
    /// Read an FLL, FIS or FCL engine and write it as .fz (profile fuzzylite6, every number kept).
    Import {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        /// The .fz file to write; `-` or none: standard output.
        #[arg(short = 'o', long = "output")]
        output: Option<String>,
    },
    /// Write a .fz file as FLL, for fuzzylite, as FIS, for MATLAB and Octave, or as FCL.
    Export {
        /// A .fz, .fll, .fis or .fcl file; `-` reads standard input.
        file: String,
        /// The format to write.
        #[arg(long, value_enum, default_value_t = ExportFormat::Fll)]
        to: ExportFormat,
        /// The file to write; `-` or none: standard output.
        #[arg(short = 'o', long = "output")]
        output: Option<String>,
        /// The resolution for exact centroids and bisectors, which FLL samples (FLL only).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
        resolution: Option<u32>,
    },
    /// Write a file's engine as C99 (P.h, P.c) or Rust (P.rs) that computes what `fzc eval` does.
    Emit {
        /// A .fz or .fll file; `-` reads standard input.
        file: String,
        /// The language to write.
        #[arg(long, value_enum)]
        to: EmitLang,
        /// The folder to write into (made if missing).
        #[arg(short = 'o', long = "output", value_name = "DIR")]
        output: String,
        /// The prefix of every emitted name (default: the engine's name).
        #[arg(long)]
        prefix: Option<String>,
    },
    /// Run a robot in a world from each start; writes a CSV per start and world.svg.
    Sim {
        /// A world .toml file; `-` reads standard input.
        world: String,
        /// Run this behaviour alone.
        #[arg(long, value_name = "FILE", conflicts_with = "supervisor")]
        behaviour: Option<String>,
        /// Run the behaviours a supervisor names, each step the strongest context's.
        #[arg(long, value_name = "FILE", conflicts_with = "q")]
        supervisor: Option<String>,
        /// Run a learned coordinator: each step the best-valued behaviour of a Q-table.
        #[arg(long, value_name = "Q.json", conflicts_with = "behaviour")]
        q: Option<String>,
        /// Drive with a baseline instead of fuzzy rules: bug2, vfh or astar (A* over the
        /// whole map, an upper bound).
        #[arg(long, value_name = "NAME", conflicts_with_all = ["behaviour", "supervisor", "q"])]
        pilot: Option<String>,
        /// Take a behaviour out of the supervisor's (or the Q-table's) choice; repeat for more.
        #[arg(long, value_name = "BEHAVIOUR")]
        without: Vec<String>,
        /// Run only this start (numbered from 0).
        #[arg(long)]
        start: Option<usize>,
        /// Seed of the sensor noise and dropout.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Where start_N.csv and world.svg go.
        #[arg(long = "out", value_name = "DIR", default_value = "out/sim")]
        out_dir: String,
        /// Evaluate the rules (the supervisor's and every behaviour's) under this profile
        /// instead of their files': exact, fuzzylite6 or matlab.
        #[arg(long, conflicts_with = "pilot")]
        profile: Option<String>,
    },
    /// Learn which behaviour to activate in each state (Q-learning) in a world.
    Train {
        /// World .toml files: one or more, each one world or a generated `count`.
        #[arg(required = true)]
        worlds: Vec<String>,
        /// Episodes to learn, through the starts of every world [default: the
        /// experiment's `episodes`, 200 for the paper's].
        #[arg(long)]
        episodes: Option<u32>,
        /// Seed of exploration, sensor noise and dropout: the same seed, the same bytes.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// An experiment file: parameters, rewards, exploration (defaults: the paper's).
        #[arg(long, value_name = "EXP.toml")]
        config: Option<String>,
        /// The supervisor whose behaviours are learnt, in place of the experiment's
        /// (which the table records, as it records the experiment).
        #[arg(long, value_name = "FILE")]
        supervisor: Option<String>,
        /// Resume from this Q-table.
        #[arg(long, value_name = "Q.json")]
        init: Option<String>,
        /// The Q-table to write.
        #[arg(short = 'o', long = "output", value_name = "Q.json")]
        output: String,
        /// Write one row per episode here.
        #[arg(long, value_name = "CURVE.csv")]
        curve: Option<String>,
    },
    /// Run the paper's experiments end to end: figures and summary.md.
    Demo {
        /// Where the figures and summary.md go.
        #[arg(long = "out", value_name = "DIR", default_value = "out")]
        out_dir: String,
        /// Training seeds per learner (default 5; 10 with --full).
        #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
        seeds: Option<u32>,
        /// More seeds, episodes and held-out worlds (100 per family).
        #[arg(long)]
        full: bool,
        /// Rules to use instead of the shipped ones (a directory like rules/).
        #[arg(long, value_name = "DIR")]
        rules: Option<String>,
    },
    /// Serve the language server protocol on standard input and output, for editors.
    Lsp,
    /// Explain a diagnostic code, such as E011, with an example.
    Explain {
        /// The code, such as E011 or W001.
        code: String,
    },
}

/// Whether a write to standard error failed: the run then exits 2, whatever it did.
static STDERR_FAILED: AtomicBool = AtomicBool::new(false);

/// Writes to standard error, remembering a failure (see [`err!`]).
pub(crate) fn to_stderr(args: std::fmt::Arguments) {
    let mut stderr = std::io::stderr().lock();
    if stderr
        .write_fmt(args)
        .and_then(|()| stderr.flush())
        .is_err()
    {
        STDERR_FAILED.store(true, Ordering::Relaxed);
    }
}

fn main() -> ExitCode {
    // Rust ignores SIGPIPE, so writing to a closed pipe (`fzc explain E011 | head -1`)
    // would be an error at every print. A command-line tool ends quietly instead, as
    // the shell expects: killed by the signal, exit status 141.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let done = run();
    // Output that could not be written is an IO error, over any other outcome.
    let done = if STDERR_FAILED.load(Ordering::Relaxed) {
        Err(Fail::Io)
    } else {
        done
    };
    ExitCode::from(exit_code(done))
}

fn run() -> Done {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        // Help and version go to standard output, usage errors to standard error:
        // either not written is exit 2.
        Err(e) => {
            return match e.print() {
                Err(_) => Err(Fail::Io),
                Ok(()) if e.use_stderr() => Err(Fail::Io),
                Ok(()) => Ok(()),
            };
        }
    };
    let color = use_color(cli.color);
    let _ = ALLOWED.set(cli.allow);
    match cli.command {
        Command::Check {
            files,
            deny_warnings,
            message_format,
            watch,
        } => check::run(
            &files,
            deny_warnings,
            message_format == MessageFormat::Json,
            color,
            watch,
        ),
        Command::Fmt { files, check } => fmt::run(&files, check, color),
        Command::Plan { file, format } => plan::run(&file, format == PlanFormat::Json, color),
        Command::Eval {
            file,
            inputs,
            data,
            format,
            decimals,
            profile,
            explain,
            row,
            watch,
        } => eval::run(eval::Args {
            file: &file,
            inputs: &inputs,
            data: data.as_deref(),
            decimals: decimals as usize,
            csv: format == DataFormat::Csv,
            profile: profile.as_deref(),
            explain,
            row: row as usize,
            color,
            watch,
        }),
        Command::Plot {
            file,
            var,
            output,
            surface,
            x,
            y,
            z,
            fix,
        } => plot::run(plot::Args {
            file: &file,
            var: var.as_deref(),
            output: output.as_deref(),
            surface: surface.as_deref(),
            x: x.as_deref(),
            y: y.as_deref(),
            z: z.as_deref(),
            fix: &fix,
            color,
        }),
        Command::Bench {
            file,
            data,
            profile,
            resolution,
        } => bench::run(&file, &data, profile.as_deref(), resolution, color),
        Command::Import { file, output } => convert::import(&file, output.as_deref(), color),
        Command::Export {
            file,
            to,
            output,
            resolution,
        } => convert::export(&file, to, output.as_deref(), resolution, color),
        Command::Emit {
            file,
            to,
            output,
            prefix,
        } => {
            let lang = match to {
                EmitLang::C => fzc::emit::Lang::C,
                EmitLang::Rust => fzc::emit::Lang::Rust,
            };
            emit::run(&file, lang, &output, prefix.as_deref(), color)
        }
        Command::Sim {
            world,
            behaviour,
            supervisor,
            q,
            pilot,
            without,
            start,
            seed,
            out_dir,
            profile,
        } => sim::run(sim::Args {
            world: &world,
            behaviour: behaviour.as_deref(),
            supervisor: supervisor.as_deref(),
            q: q.as_deref(),
            pilot: pilot.as_deref(),
            without: &without,
            start,
            seed,
            out_dir: &out_dir,
            profile: profile.as_deref(),
            color,
        }),
        Command::Train {
            worlds,
            episodes,
            seed,
            config,
            supervisor,
            init,
            output,
            curve,
        } => train::run(train::Args {
            worlds: &worlds,
            episodes,
            seed,
            config: config.as_deref(),
            supervisor: supervisor.as_deref(),
            init: init.as_deref(),
            output: &output,
            curve: curve.as_deref(),
            color,
        }),
        Command::Demo {
            out_dir,
            seeds,
            full,
            rules,
        } => demo::run(&out_dir, seeds, full, rules.as_deref()),
        Command::Lsp => lsp::run(),
        Command::Explain { code } => explain(&code),
    }
}

fn use_color(choice: Color) -> bool {
    match choice {
        Color::Always => true,
        Color::Never => false,
        Color::Auto => {
            std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                && std::io::stderr().is_terminal()
        }
    }
}

fn explain(code: &str) -> Done {
    match fzc::diag::Code::parse(code) {
        Some(c) => {
            out(&format!(
                "{} ({}): {}\n\n{}\n",
                c.as_str(),
                c.severity().as_str(),
                c.title(),
                c.explanation()
            ));
            Ok(())
        }
        None => {
            errln!("error: `{code}` is not a diagnostic code; codes look like E011 or W001");
            Err(Fail::Io)
        }
    }
}

/// The profile `--profile NAME` names; exit 2 for a name that is none.
fn profile_named(name: &str) -> Result<fzc::model::Profile, Fail> {
    use fzc::model::Profile;
    match Profile::ALL.iter().find(|(n, _)| *n == name) {
        Some((_, p)) => Ok(*p),
        None => {
            let names: Vec<&str> = Profile::ALL.iter().map(|(n, _)| *n).collect();
            errln!("error: --profile {name}: expected {}", names.join(", "));
            Err(Fail::Io)
        }
    }
}

/// The compiled file's plan, lowered again under `profile` when one is given.
fn plan_under(
    compiled: &fzc::Compiled,
    profile: Option<&str>,
) -> Result<Option<fzc::plan::Plan>, Fail> {
    let Some(name) = profile else {
        return Ok(None);
    };
    Ok(Some(compiled.plan_under(profile_named(name)?)))
}

/// Compiles a file, printing its diagnostics (warnings too) to standard error; on
/// failure, how it failed.
fn compile_or_report(file: &str, color: bool) -> Result<fzc::Compiled, Fail> {
    compile_through(file, &mut FsLoader::default(), color)
}

/// [`compile_or_report`], reading through `loader`.
fn compile_through(
    file: &str,
    loader: &mut dyn Loader,
    color: bool,
) -> Result<fzc::Compiled, Fail> {
    match fzc::compile(file, loader) {
        Ok(mut c) => {
            drop_allowed(&mut c.diagnostics);
            if !c.diagnostics.is_empty() {
                err!("{}", fzc::diag::render(&c.diagnostics, &c.sources, color));
            }
            Ok(c)
        }
        Err(fzc::Failure::Unreadable(reason)) => {
            errln!("error: cannot read \"{file}\": {reason}");
            Err(Fail::Io)
        }
        Err(fzc::Failure::Invalid(mut checked)) => {
            drop_allowed(&mut checked.diagnostics);
            err!(
                "{}",
                fzc::diag::render(&checked.diagnostics, &checked.sources, color)
            );
            Err(Fail::Input)
        }
    }
}

/// The bytes of a file named on the command line; `-` is standard input.
fn read_input(path: &str) -> Result<Vec<u8>, Fail> {
    FsLoader::default().read(path).map_err(|reason| {
        errln!("error: cannot read \"{path}\": {reason}");
        Fail::Io
    })
}

/// Reads a text file (`-`: standard input); bytes that are not UTF-8 are an error at
/// the first bad one: a content error (1), as in every reader; a file that cannot be
/// read is 2.
fn read_text(path: &str) -> Result<String, Fail> {
    String::from_utf8(read_input(path)?).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(e.as_bytes());
        let message = "the file is not valid UTF-8";
        errln!("{}", fzc::source::one_line_error(path, &text, at, message));
        Fail::Input
    })
}

/// `target` (a path from the current directory) as a path from `file`'s directory, so
/// that a file can name another by where it lies from itself. An absolute `target`
/// stays absolute when the two share nothing but the root.
fn relative_to(file: &str, target: &str) -> String {
    let absolute = |p: &str| -> Option<String> {
        let p = std::path::absolute(p).ok()?;
        Some(fzc::check::normalize(p.to_str()?))
    };
    let (Some(from), Some(to)) = (absolute(file), absolute(target)) else {
        return target.to_string();
    };
    let dir: Vec<&str> = from.split('/').filter(|s| !s.is_empty()).collect();
    let dir = &dir[..dir.len().saturating_sub(1)];
    let to: Vec<&str> = to.split('/').filter(|s| !s.is_empty()).collect();
    let common = dir.iter().zip(&to).take_while(|(a, b)| a == b).count();
    if common == 0 && target.starts_with('/') {
        return target.to_string();
    }
    let mut parts = vec![".."; dir.len() - common];
    parts.extend(&to[common..]);
    parts.join("/")
}

/// Writes to standard output, ignoring a closed pipe; another failure (a full disk) is
/// exit 2.
fn out(text: &str) {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => {}
        // A reader that stopped reading (`| head`): the end SIGPIPE gives where it is
        // not left at its default (a host program), with its status.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(141),
        Err(e) => {
            errln!(
                "error: cannot write to standard output: {}",
                fzc::check::io_reason(&e)
            );
            std::process::exit(2);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::relative_to;

    #[test]
    fn a_path_is_rewritten_from_another_file() {
        assert_eq!(
            relative_to("q.json", "rules/supervisor.fz"),
            "rules/supervisor.fz"
        );
        assert_eq!(
            relative_to("out/q.json", "rules/supervisor.fz"),
            "../rules/supervisor.fz"
        );
        assert_eq!(relative_to("out/deep/q.json", "out/r.fz"), "../r.fz");
        let here = std::env::current_dir().unwrap();
        let abs = format!("{}/rules/s.fz", here.display());
        assert_eq!(relative_to("q.json", &abs), "rules/s.fz");
    }
}
