//! The `cauer` binary: the command line, the only front end that does I/O. It parses the
//! arguments, calls the library (`cauer::model` and the layers below) and renders the results.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
