//! `--watch`, shared by `fzc check` and `fzc eval`: run once, then again whenever a
//! watched file changes on disk, until Ctrl-C. The watched files are the ones named on
//! the command line and every file the last run asked for (read or not: a `use` of a
//! missing file runs again when the file appears). A file is looked at every
//! [`POLL`] by its modification time, length and inode; a change runs again once the
//! files have stayed the same for one more poll, so that a save in several writes gives
//! one run.

use std::io::Write;
use std::time::{Duration, SystemTime};

use super::FsLoader;
use crate::error::{Done, Fail};
use fzc::check::{normalize, Loader};

/// How often the watched files are looked at.
const POLL: Duration = Duration::from_millis(200);

/// Reads from disk as [`FsLoader`] does, and writes down every path asked for, whether
/// it could be read or not: what a run read, for [`run`] to watch.
#[derive(Default)]
pub(super) struct Recorder {
    inner: FsLoader,
    paths: Vec<String>,
}

impl Recorder {
    /// The paths asked for, in order (a path asked for twice, twice).
    pub(super) fn into_paths(self) -> Vec<String> {
        self.paths
    }
}

impl Loader for Recorder {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        self.paths.push(path.to_string());
        self.inner.read(path)
    }

    fn identity(&mut self, path: &str) -> Option<String> {
        self.inner.identity(path)
    }
}

/// What a file looked like on disk; `None` when it is not there (or cannot be looked at).
type Stamp = Option<(Option<SystemTime>, u64, u64)>;

fn stamp(path: &str) -> Stamp {
    let m = std::fs::metadata(path).ok()?;
    #[cfg(unix)]
    let inode = std::os::unix::fs::MetadataExt::ino(&m);
    #[cfg(not(unix))]
    let inode = 0;
    Some((m.modified().ok(), m.len(), inode))
}

/// Runs `once` (which gives the paths it read), then again each time a watched file
/// changes, saying which before it does (`doing`: "checking again"). Never returns but
/// with exit 2, before any run, when `named` (the files named on the command line)
/// holds `-`: standard input cannot be read again.
pub(super) fn run(named: &[String], doing: &str, mut once: impl FnMut() -> Vec<String>) -> Done {
    if named.iter().any(|p| p == "-") {
        errln!("error: --watch cannot watch standard input (`-`); name a file instead");
        return Err(Fail::Io);
    }
    let before: Vec<(String, Stamp)> = named.iter().map(|p| (p.clone(), stamp(p))).collect();
    let mut watched = after_run(named, once(), &before);
    errln!(
        "[watch] watching {} file{}; Ctrl-C to stop",
        watched.len(),
        if watched.len() == 1 { "" } else { "s" }
    );
    loop {
        std::thread::sleep(POLL);
        let mut now = stamps(&watched);
        if now == watched {
            continue;
        }
        // Wait for the writes to settle: the same stamps two polls running.
        loop {
            std::thread::sleep(POLL);
            let next = stamps(&watched);
            if next == now {
                break;
            }
            now = next;
        }
        if now == watched {
            continue;
        }
        errln!("[watch] {}; {doing}", changes(&watched, &now));
        watched = after_run(named, once(), &now);
    }
}

/// The files to watch after a run that read `read`: `named` and `read`, each once, with
/// the stamps they had before the run (`before`; a file first read by this run, as it
/// is now), so that a change during the run is seen at the next poll.
fn after_run(
    named: &[String],
    read: Vec<String>,
    before: &[(String, Stamp)],
) -> Vec<(String, Stamp)> {
    // What the run printed is out before the wait (standard output may be a pipe).
    let _ = std::io::stdout().flush();
    let mut watched: Vec<(String, Stamp)> = Vec::new();
    for path in named.iter().cloned().chain(read) {
        let key = normalize(&path);
        if watched.iter().any(|(p, _)| normalize(p) == key) {
            continue;
        }
        let was = before
            .iter()
            .find(|(p, _)| normalize(p) == key)
            .map_or_else(|| stamp(&path), |(_, s)| *s);
        watched.push((path, was));
    }
    watched
}

/// `watched`'s files with their stamps now.
fn stamps(watched: &[(String, Stamp)]) -> Vec<(String, Stamp)> {
    watched.iter().map(|(p, _)| (p.clone(), stamp(p))).collect()
}

/// What changed from `was` to `now` (the same files in the same order), in words:
/// `a.fz changed, b.fz was deleted`, the first three and how many more.
fn changes(was: &[(String, Stamp)], now: &[(String, Stamp)]) -> String {
    let words: Vec<String> = was
        .iter()
        .zip(now)
        .filter(|((_, a), (_, b))| a != b)
        .map(|((path, a), (_, b))| match (a, b) {
            (Some(_), None) => format!("{path} was deleted"),
            (None, Some(_)) => format!("{path} was created"),
            _ => format!("{path} changed"),
        })
        .collect();
    match words.len() {
        0..=3 => words.join(", "),
        n => format!(
            "{}, and {} more files changed",
            words[..3].join(", "),
            n - 3
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::changes;

    #[test]
    fn changes_are_said_in_words() {
        let t = std::time::SystemTime::UNIX_EPOCH;
        let was = vec![
            ("a.fz".to_string(), Some((Some(t), 1, 1))),
            ("b.fz".to_string(), Some((Some(t), 1, 2))),
            ("c.fz".to_string(), None),
            ("d.fz".to_string(), None),
        ];
        let now = vec![
            ("a.fz".to_string(), Some((Some(t), 2, 1))),
            ("b.fz".to_string(), None),
            ("c.fz".to_string(), Some((Some(t), 0, 3))),
            ("d.fz".to_string(), None),
        ];
        assert_eq!(
            changes(&was, &now),
            "a.fz changed, b.fz was deleted, c.fz was created"
        );
    }
}
