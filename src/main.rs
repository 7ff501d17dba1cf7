fn main() -> std::process::ExitCode {
    // Rust ignores SIGPIPE, so writing to a closed pipe (`fzc explain E011 | head -1`)
    // would be an error at every print. A command-line tool ends quietly instead, as
    // the shell expects: killed by the signal, exit status 141.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    fzc::cli::main()
}
