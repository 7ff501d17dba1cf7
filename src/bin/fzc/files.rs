//! Writing files whole or not at all: one file (`write_atomic`) or a set of them
//! (`write_set`), through temporary files renamed into place.

use std::io::Write;
use std::sync::atomic::Ordering;

/// Writes a file whole or not at all: a temporary file beside it, then a rename; `-` is
/// standard output. Only a regular file is replaced, keeping its permissions; a symbolic
/// link is followed (the file it names is replaced, the link stays); a directory, device
/// or pipe is refused. The temporary file is removed on every failure.
pub(crate) fn write_atomic(path: &str, bytes: &[u8]) -> std::io::Result<()> {
    write_set(&[(path, bytes)]).map_err(|(_, e)| e)
}

/// Writes several files as one: every one to its temporary file first, and only when
/// all are written, each renamed over its target, so that a failure (a full disk, an
/// unwritable target) leaves every old file as it was; on failure, the path that failed
/// and why.
pub(crate) fn write_set(files: &[(&str, &[u8])]) -> Result<(), (String, std::io::Error)> {
    let mut staged: Vec<Staged> = Vec::new();
    for &(path, bytes) in files {
        if path == "-" {
            continue;
        }
        match Staged::write(path, bytes) {
            Ok(s) => staged.push(s),
            Err(e) => {
                for s in &staged {
                    let _ = std::fs::remove_file(&s.tmp);
                }
                return Err((path.to_string(), e));
            }
        }
    }
    for &(path, bytes) in files {
        if path == "-" {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(bytes)
                .and_then(|()| stdout.flush())
                .map_err(|e| (path.to_string(), e))?;
        }
    }
    // Two runs renaming sets over the same files take turns, so that the files left are
    // all of one run: each folder the set renames into is locked through the renames
    // (in one order, so that two runs cannot wait on each other).
    let mut folders: Vec<&std::path::Path> = staged.iter().map(|s| s.folder()).collect();
    folders.sort();
    folders.dedup();
    let _locks: Vec<std::fs::File> = if staged.len() > 1 {
        folders.iter().filter_map(|d| lock_folder(d)).collect()
    } else {
        Vec::new()
    };
    for (renamed, s) in staged.iter().enumerate() {
        if let Err(e) = std::fs::rename(&s.tmp, &s.target) {
            for s in &staged[renamed..] {
                let _ = std::fs::remove_file(&s.tmp);
            }
            return Err((s.target.to_string_lossy().into_owned(), e));
        }
    }
    Ok(())
}

/// Removes the temporary files of `name` in `dir` that a run killed before it could
/// (`.NAME.tmpPID.N` of a process that is gone): a kill leaves nothing behind for
/// longer than the next write of the same file.
fn remove_stale_temporaries(dir: &std::path::Path, name: &str) {
    let prefix = format!(".{name}.tmp");
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(pid) = file
            .to_str()
            .and_then(|f| f.strip_prefix(&prefix))
            .and_then(|rest| rest.split('.').next())
            .and_then(|pid| pid.parse::<i32>().ok())
        else {
            continue;
        };
        if pid > 0 && !process_alive(pid) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// Whether process `pid` is running (or cannot be told apart from one that is).
fn process_alive(pid: i32) -> bool {
    #[cfg(unix)]
    {
        // SAFETY: signal 0 only asks whether the process exists.
        let r = unsafe { libc::kill(pid, 0) };
        r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Holds an exclusive lock on folder `d` (`flock`) until the file it gives is dropped;
/// `None` where it cannot be taken (the renames then go ahead unlocked).
pub(crate) fn lock_folder(d: &std::path::Path) -> Option<std::fs::File> {
    let f = std::fs::File::open(d).ok()?;
    #[cfg(unix)]
    {
        use std::os::fd::AsRawFd;
        // SAFETY: flock on a descriptor `f` owns, open for as long as the call.
        if unsafe { libc::flock(f.as_raw_fd(), libc::LOCK_EX) } != 0 {
            return None;
        }
    }
    Some(f)
}

/// A file written beside its target, waiting to be renamed over it.
struct Staged {
    tmp: std::path::PathBuf,
    target: std::path::PathBuf,
}

impl Staged {
    /// The folder the file goes into.
    fn folder(&self) -> &std::path::Path {
        self.tmp.parent().unwrap_or(std::path::Path::new("."))
    }

    /// Writes `bytes` to a temporary file beside `path` (links followed, only a regular
    /// file or nothing there), with the permissions of the file it will replace.
    fn write(path: &str, bytes: &[u8]) -> std::io::Result<Staged> {
        use std::path::{Path, PathBuf};
        let mut target = PathBuf::from(path);
        // Follow links (a chain of them too, up to a bound), relative ones from their folder.
        for _ in 0..40 {
            match std::fs::symlink_metadata(&target) {
                Ok(m) if m.file_type().is_symlink() => {
                    let to = std::fs::read_link(&target)?;
                    target = match target.parent() {
                        Some(dir) if to.is_relative() => dir.join(to),
                        _ => to,
                    };
                }
                _ => break,
            }
        }
        let existing = match std::fs::metadata(&target) {
            Ok(m) if !m.is_file() => {
                return Err(std::io::Error::other(
                    "it is not a regular file (a directory, device or pipe); fzc replaces only regular files",
                ))
            }
            Ok(m) => Some(m.permissions()),
            Err(_) => None,
        };
        let dir = target
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        remove_stale_temporaries(dir, &name);
        // Unique to the process and, within it, to the write (threads of a host program).
        static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let n = WRITES.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.tmp{}.{n}", std::process::id()));
        let written = (|| {
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&tmp)?;
            f.write_all(bytes)?;
            if let Some(p) = existing {
                f.set_permissions(p)?;
            }
            f.sync_all()
        })();
        match written {
            Ok(()) => Ok(Staged { tmp, target }),
            Err(e) => {
                let _ = std::fs::remove_file(&tmp);
                Err(e)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{lock_folder, write_set};

    /// A temporary file a killed run left is removed by the next write of its file; a
    /// running process's is not.
    #[test]
    fn a_killed_run_leaves_nothing_past_the_next_write() {
        let dir = std::env::temp_dir().join(format!("fzc-stale-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let gone = dir.join(".q.json.tmp2147483646.0");
        let ours = dir.join(format!(".q.json.tmp{}.999", std::process::id()));
        let other = dir.join(".r.json.tmp2147483646.0");
        for f in [&gone, &ours, &other] {
            std::fs::write(f, "partial").unwrap();
        }
        let q = dir.join("q.json");
        write_set(&[(q.to_str().unwrap(), b"{}")]).unwrap();
        assert!(!gone.exists(), "the dead process's temporary stays");
        assert!(ours.exists() && other.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Two runs writing the same set of files take turns: a reader holding the folder's
    /// lock (as a writer renames under it) sees the files of one run, never a mix.
    #[test]
    fn concurrent_sets_are_never_mixed() {
        let dir = std::env::temp_dir().join(format!("fzc-sets-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("q.json"), dir.join("curve.csv"));
        let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
        write_set(&[(a, b"0"), (b, b"0")]).unwrap();
        std::thread::scope(|s| {
            for run in [b"1", b"2"] {
                s.spawn(move || {
                    for _ in 0..200 {
                        write_set(&[(a, run), (b, run)]).unwrap();
                    }
                });
            }
            s.spawn(|| {
                for _ in 0..400 {
                    let lock = lock_folder(&dir).unwrap();
                    let (x, y) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
                    drop(lock);
                    assert_eq!(x, y, "a mix of two runs");
                }
            });
        });
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
