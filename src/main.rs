fn main() -> std::process::ExitCode {
    fzc::cli::main()
}
