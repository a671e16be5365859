//! The `cauer` binary: parses the command line and turns the result into an exit code.

fn main() -> std::process::ExitCode {
    cauer::cli::main()
}
