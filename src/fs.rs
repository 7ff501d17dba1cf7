//! The file system, for the command line and the programs that embed fzc: a
//! [`Loader`] that reads files (and `-`, standard input) as `fzc` does. With the
//! command line, the only part of fzc that reads files or standard input.
#![allow(clippy::disallowed_methods)]

use std::io::Read;

use crate::check::Loader;

/// Reads files from disk (`-`: standard input, read once), at most 16 MiB each, as every
/// command does: for the programs that embed fzc (the Python module) and the command line.
#[derive(Default)]
pub struct FsLoader {
    stdin: Option<Vec<u8>>,
}

impl Loader for FsLoader {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        if path == "-" {
            if let Some(b) = &self.stdin {
                return Ok(b.clone());
            }
            let buf = read_bounded(std::io::stdin().lock())?;
            self.stdin = Some(buf.clone());
            return Ok(buf);
        }
        let f = std::fs::File::open(path).map_err(|e| crate::check::io_reason(&e))?;
        read_bounded(f)
    }

    fn identity(&mut self, path: &str) -> Option<String> {
        if path == "-" {
            return None;
        }
        let real = std::fs::canonicalize(path).ok()?;
        Some(real.to_string_lossy().into_owned())
    }
}

/// Reads at most [`MAX_FILE_SIZE`] bytes, stopping there: a larger input (`/dev/zero`)
/// is an error after that much, not after all of it.
pub fn read_bounded(r: impl Read) -> Result<Vec<u8>, String> {
    let limit = crate::front::fz::MAX_FILE_SIZE;
    let mut buf = Vec::new();
    r.take(limit as u64 + 1)
        .read_to_end(&mut buf)
        .map_err(|e| crate::check::io_reason(&e))?;
    if buf.len() > limit {
        return Err(format!(
            "it is larger than {} MiB, the most fzc reads",
            limit >> 20
        ));
    }
    Ok(buf)
}
