//! `fzc lsp`: the language server on standard input and output.
//!
//! The transport is ours rather than lsp-server's own, so that a message that is not
//! JSON-RPC (or is larger than any editor sends) is skipped with a note on standard
//! error instead of ending the server.

use std::io::{BufRead, Read};

use lsp_server::{Connection, Message};

use super::read_bounded;
use crate::error::{Done, Fail};

/// The largest message read, in bytes: a document of the 16 MiB fzc reads, escaped.
const MAX_MESSAGE: usize = 64 << 20;

/// Serves until the client exits; 0 after a shutdown, 2 when the connection broke.
pub(super) fn run() -> Done {
    let (to_writer, outgoing) = crossbeam_channel::bounded::<Message>(0);
    let (incoming, from_reader) = crossbeam_channel::bounded::<Message>(0);
    let writer = std::thread::spawn(move || -> std::io::Result<()> {
        let mut stdout = std::io::stdout().lock();
        for m in outgoing {
            m.write(&mut stdout)?;
        }
        Ok(())
    });
    // The reader is not joined: after `exit` it has stopped, and otherwise it may wait
    // on standard input for ever.
    std::thread::spawn(move || {
        let mut stdin = std::io::stdin().lock();
        while let Some(m) = read_message(&mut stdin) {
            let exit = matches!(&m, Message::Notification(n) if n.method == "exit");
            if incoming.send(m).is_err() || exit {
                break;
            }
        }
    });
    let conn = Connection {
        sender: to_writer,
        receiver: from_reader,
    };
    let served = fzc::lsp::serve(&conn, &mut Disk);
    // The writer ends once every sender is gone.
    drop(conn);
    let written = writer.join().unwrap_or(Ok(()));
    match (served, written) {
        (Ok(()), Ok(())) => Ok(()),
        (Err(e), _) => {
            errln!("error: fzc lsp: {e}");
            Err(Fail::Io)
        }
        (_, Err(e)) => {
            errln!("error: fzc lsp: {}", fzc::check::io_reason(&e));
            Err(Fail::Io)
        }
    }
}

/// The next message: headers, an empty line, a body of Content-Length bytes. One that
/// does not parse is skipped; `None` at the end of input or on a read error.
fn read_message(input: &mut impl BufRead) -> Option<Message> {
    loop {
        let mut length: Option<usize> = None;
        let mut line = String::new();
        loop {
            line.clear();
            let mut raw = Vec::new();
            if input.read_until(b'\n', &mut raw).ok()? == 0 {
                return None;
            }
            line.push_str(&String::from_utf8_lossy(&raw));
            let header = line.trim_end_matches(['\r', '\n']);
            if header.is_empty() {
                if length.is_some() {
                    break;
                }
                // Blank lines between messages.
                continue;
            }
            if let Some((name, value)) = header.split_once(':') {
                if name.trim().eq_ignore_ascii_case("content-length") {
                    length = value.trim().parse().ok();
                }
            }
        }
        let length = length.expect("the loop ends with a length");
        if length > MAX_MESSAGE {
            errln!("fzc lsp: a message of {length} bytes was skipped");
            std::io::copy(&mut input.take(length as u64), &mut std::io::sink()).ok()?;
            continue;
        }
        let mut body = vec![0; length];
        input.read_exact(&mut body).ok()?;
        match serde_json::from_slice::<Message>(&body) {
            Ok(m) => return Some(m),
            Err(e) => errln!("fzc lsp: a message that is not JSON-RPC was skipped: {e}"),
        }
    }
}

/// The files on disk, read as every command reads them (at most 16 MiB).
struct Disk;

impl fzc::lsp::Files for Disk {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        let f = std::fs::File::open(path).map_err(|e| fzc::check::io_reason(&e))?;
        if f.metadata().is_ok_and(|m| m.is_dir()) {
            return Err("it is a directory".into());
        }
        read_bounded(f)
    }

    fn fz_files(&mut self, dir: &str) -> Vec<String> {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return Vec::new();
        };
        let mut out: Vec<String> = entries
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "fz") && p.is_file())
            .filter_map(|p| p.to_str().map(str::to_string))
            .collect();
        out.sort();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_that_does_not_parse_is_skipped() {
        let good = r#"{"jsonrpc":"2.0","method":"initialized","params":{}}"#;
        let text = format!(
            "Content-Length: 5\r\n\r\n{{oops\r\nContent-Length: 99999999999\r\n\r\nshort\
             Content-Length: {}\r\n\r\n{good}",
            good.len()
        );
        let mut input = std::io::Cursor::new(text.into_bytes());
        // The oversized one swallows what follows; the end of input ends reading.
        assert!(read_message(&mut input).is_none());
        let text = format!(
            "Content-Length: 5\r\n\r\n{{oops\r\n\r\nContent-Length: {}\r\n\r\n{good}",
            good.len()
        );
        let mut input = std::io::Cursor::new(text.into_bytes());
        let m = read_message(&mut input).expect("the good message");
        assert!(matches!(m, Message::Notification(n) if n.method == "initialized"));
        assert!(read_message(&mut input).is_none());
    }
}
