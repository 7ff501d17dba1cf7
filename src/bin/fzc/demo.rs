//! `fzc demo [--out DIR] [--seeds N] [--full] [--rules DIR]`

use std::time::Instant;

use super::{out, write_set, FsLoader};
use crate::error::{Done, Fail};
use fzc::check::Loader;
use fzc::demo::{self, Options};

pub(super) fn run(out_dir: &str, seeds: Option<u32>, full: bool, rules: Option<&str>) -> Done {
    let began = Instant::now();
    let options = Options::new(seeds, full);
    let mut fs = FsLoader::default();
    let mut embedded = fzc::embedded::rules_loader();
    let (loader, dir): (&mut dyn Loader, &str) = match rules {
        Some(d) => (&mut fs, d.trim_end_matches('/')),
        None => (&mut embedded, "rules"),
    };
    let mut progress = |what: &str| errln!("fzc demo: {what}");
    let made = match demo::run(&options, loader, dir, &mut progress) {
        Ok(m) => m,
        Err(demo::DemoError::Unreadable(why)) => {
            errln!("error: {why}");
            return Err(Fail::Io);
        }
        Err(why) => {
            errln!("error: {why}");
            return Err(Fail::Input);
        }
    };
    if let Err(e) = std::fs::create_dir_all(out_dir) {
        errln!("error: cannot create \"{out_dir}\": {e}");
        return Err(Fail::Io);
    }
    // The whole set or none of it: a reader never sees figures of one run beside the
    // summary of another.
    let paths: Vec<String> = made
        .files
        .iter()
        .map(|(name, _)| {
            std::path::Path::new(out_dir)
                .join(name)
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let set: Vec<(&str, &[u8])> = paths
        .iter()
        .zip(&made.files)
        .map(|(p, (_, text))| (p.as_str(), text.as_bytes()))
        .collect();
    if let Err((path, e)) = write_set(&set) {
        errln!("error: cannot write \"{path}\": {e}; no file of this run was written");
        return Err(Fail::Io);
    }
    let secs = began.elapsed().as_secs_f64();
    let mut text: String = made.report.iter().map(|l| format!("{l}\n")).collect();
    text.push_str(&format!(
        "wrote {} files to {out_dir}/ in {secs:.1} s ({} simulated steps, {:.0} steps/s)\n",
        made.files.len(),
        made.steps,
        made.steps as f64 / secs.max(1e-9)
    ));
    out(&text);
    Ok(())
}
