//! The command-line interface: the only layer that does I/O.
//!
//! Flags are parsed in two stages (as ripgrep does): clap turns the command line into raw
//! argument structs, each command's `run` resolves them into library calls and prints the
//! result as text or, with `--json`, as one JSON document on stdout. [`main`] only turns a
//! `Result` into an exit code: errors are printed on stderr and give exit code 1 (usage errors
//! from clap give 2). No command panics on user input.

mod bondgraph;
mod common;
mod draw;
mod passivity;
mod realize;
mod reduce;
mod run;
mod simulate;
mod tf;
mod twoport;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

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
    /// Check a .bg file and print its diagnostics.
    Check(bondgraph::CheckArgs),
    /// Derive the transmission matrix (or another form) of a chain or two-port bond graph.
    Tmatrix(bondgraph::TmatrixArgs),
    /// Derive the state equations and transfer functions of a bond graph.
    State(bondgraph::StateArgs),
    /// Reduce the order of a transfer function or state-space model (balanced truncation).
    Reduce(reduce::ReduceArgs),
    /// Realize an impedance as an electrical, translational or rotational network.
    Realize(realize::RealizeArgs),
    /// Decide exactly whether an impedance (or a 2x2 impedance matrix) is positive real.
    Passivity(passivity::PassivityArgs),
    /// Exact partial fractions and the passive/active split (report C.3).
    Pfe(passivity::PfeArgs),
    /// Solve a chain for its unknown element exactly (the flagship without arguments).
    Synthesize(passivity::SynthesizeArgs),
    /// Run the steps of a .bg model: synthesis, passivity, reduction, realization, plots.
    Run(run::RunArgs),
    /// Simulate a maneuver of the 6-DOF submarine or actuator designs in a seaway.
    Simulate(simulate::SimulateArgs),
    /// Draw a bond graph with its causal strokes (SVG or TikZ), or print its causal assignment.
    Draw(draw::DrawArgs),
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
        Command::Check(args) => bondgraph::run_check(args),
        Command::Tmatrix(args) => bondgraph::run_tmatrix(args),
        Command::State(args) => bondgraph::run_state(args),
        Command::Reduce(args) => reduce::run(args),
        Command::Realize(args) => realize::run(args),
        Command::Passivity(args) => passivity::run_passivity(args),
        Command::Pfe(args) => passivity::run_pfe(args),
        Command::Synthesize(args) => passivity::run_synthesize(args),
        Command::Run(args) => run::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Draw(args) => draw::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{}", common::render_error(&e));
            ExitCode::from(1)
        }
    }
}
