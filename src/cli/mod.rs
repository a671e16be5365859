//! The command-line interface: the only layer that does I/O.
//!
//! Flags are parsed in two stages (as ripgrep does): clap turns the command line into raw
//! argument structs, each command's `run` resolves them into library calls and prints the
//! result as text or, with `--json`, as one JSON document on stdout. [`main`] only turns a
//! `Result` into an exit code: errors are printed on stderr and give exit code 1 (usage errors
//! from clap give 2). No command panics on user input.

mod common;
mod simulate;
mod tf;
mod twoport;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub use common::CliError;

/// cauer: network synthesis from bond graphs and two-port chains.
#[derive(Parser, Debug)]
#[command(name = "cauer", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Normalize a rational function of s and print its coefficients, poles and zeros.
    Tf(tf::TfArgs),
    /// Evaluate a chain of two-port sections in any canonical form.
    Twoport(twoport::TwoportArgs),
    /// Simulate a maneuver of the 6-DOF submarine or actuator designs in a seaway.
    Simulate(simulate::SimulateArgs),
}

/// Runs the command line and returns the process exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match &cli.command {
        Command::Tf(args) => tf::run(args),
        Command::Twoport(args) => twoport::run(args),
        Command::Simulate(args) => simulate::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{}", common::render_error(&e));
            ExitCode::from(1)
        }
    }
}
