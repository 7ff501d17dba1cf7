//! `fzc check FILE…`

use super::{out, watch, FsLoader};
use crate::error::{Done, Fail};
use fzc::check::check_file;
use fzc::check::Loader;
use fzc::diag::{self, Severity};

/// Checks `files`; with `watch`, again whenever one of them, or a file they reached,
/// changes.
pub(super) fn run(
    files: &[String],
    deny_warnings: bool,
    json: bool,
    color: bool,
    watch: bool,
) -> Done {
    if !watch {
        return once(
            files,
            deny_warnings,
            json,
            color,
            false,
            &mut FsLoader::default(),
        );
    }
    watch::run(files, "checking again", || {
        let mut loader = watch::Recorder::default();
        // Each run's outcome is what it printed; the watch goes on.
        let _ = once(files, deny_warnings, json, color, true, &mut loader);
        loader.into_paths()
    })
}

/// One check of `files`, reading through `loader`. With `summarise`, the
/// human summary is printed for a clean check too (`fzc: 0 errors, 0 warnings`), so that
/// a watched run is seen to end.
fn once(
    files: &[String],
    deny_warnings: bool,
    json: bool,
    color: bool,
    summarise: bool,
    loader: &mut dyn Loader,
) -> Done {
    let mut io_failed = false;
    let (mut errors, mut warnings) = (0usize, 0usize);
    for path in files {
        if path.to_ascii_lowercase().ends_with(".toml") {
            match check_world(path, loader, json) {
                WorldCheck::Clean => {}
                WorldCheck::Invalid => errors += 1,
                WorldCheck::Unreadable => io_failed = true,
            }
            continue;
        }
        let mut checked = match check_file(path, loader) {
            Ok(c) => c,
            Err(reason) => {
                errln!("error: cannot read \"{path}\": {reason}");
                io_failed = true;
                continue;
            }
        };
        super::drop_allowed(&mut checked.diagnostics);
        for d in &checked.diagnostics {
            match d.severity {
                Severity::Error => errors += 1,
                Severity::Warning => warnings += 1,
            }
        }
        if json {
            let mut text = String::new();
            for d in &checked.diagnostics {
                text.push_str(&diag::to_json(d, &checked.sources).to_string());
                text.push('\n');
            }
            out(&text);
        } else {
            err!(
                "{}",
                diag::render(&checked.diagnostics, &checked.sources, color)
            );
        }
    }
    if !json && (summarise || errors > 0 || warnings > 0) {
        let plural = |n: usize, w: &str| format!("{n} {w}{}", if n == 1 { "" } else { "s" });
        errln!(
            "fzc: {}, {}",
            plural(errors, "error"),
            plural(warnings, "warning")
        );
    }
    if io_failed {
        Err(Fail::Io)
    } else if errors > 0 || (deny_warnings && warnings > 0) {
        Err(Fail::Input)
    } else {
        Ok(())
    }
}

enum WorldCheck {
    Clean,
    Invalid,
    Unreadable,
}

/// Checks a world file: one line `path:line:col: error: …` (or one JSON object) for
/// its first problem.
fn check_world(path: &str, loader: &mut dyn Loader, json: bool) -> WorldCheck {
    let bytes = match loader.read(path) {
        Ok(b) => b,
        Err(reason) => {
            errln!("error: cannot read \"{path}\": {reason}");
            return WorldCheck::Unreadable;
        }
    };
    let Err(e) = fzc::sim::world::file::parse_bytes(bytes) else {
        return WorldCheck::Clean;
    };
    if json {
        let obj = fzc::diag::error_json(&e.message, path, e.line, e.column);
        out(&format!("{obj}\n"));
    } else {
        errln!("{}", e.render(path));
    }
    WorldCheck::Invalid
}
