//! The command-line interface: the only layer that does I/O.
//!
//! Flags are parsed in two stages (as ripgrep does): clap turns the command line into raw
//! argument structs, each command's `run` resolves them into library calls and prints the
//! result as text or, with `--json`, as one JSON document on stdout. [`main`] only turns a
//! `Result` into an exit code: errors are printed on stderr and give exit code 1 (usage errors
//! from clap give 2). `cauer passivity` exits 0 for positive real, 1 for not positive real and 2
//! for an error. A closed stdout (`cauer tf ... | head`) ends a command normally with exit code 0
//! and no message. No command panics on user input.

mod bondgraph;
mod common;
mod draw;
mod explain;
mod fit;
mod fmt;
mod ladder;
mod lsp;
mod memory;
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
    /// Fit a rational model to measured frequency-response data (vector fitting), certify it.
    Fit(fit::FitArgs),
    /// Simulate a maneuver of the 6-DOF submarine or actuator designs in a seaway.
    Simulate(simulate::SimulateArgs),
    /// Draw a bond graph with its causal strokes (SVG or TikZ), or print its causal assignment.
    Draw(draw::DrawArgs),
    /// Explain a diagnostic code (`cauer explain E020`), or list every code.
    Explain(explain::ExplainArgs),
    /// Lay .bg files out in the canonical layout, in place (--check only reports what would
    /// change).
    Fmt(fmt::FmtArgs),
    /// Serve the Language Server Protocol over stdio, for editors (diagnostics, hover,
    /// definitions, references, completion, outline, formatting, quick fixes).
    Lsp(lsp::LspArgs),
}

/// The stack of the thread that runs a command. Every recursion over user input is bounded
/// (`lang::MAX_DEPTH`, `lang::MAX_TREE_DEPTH`); this margin keeps the bounds far from the stack's
/// end in debug builds too.
const STACK_BYTES: usize = 64 << 20;

/// Runs the command line and returns the process exit code.
pub fn main() -> ExitCode {
    // The allocator's defaults stay where glibc refuses a setting.
    let _ = memory::tune();
    // A command that still uses `println!` panics when stdout is closed; that is a normal end
    // too (the commands themselves write through `common::write_stdout`).
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let message = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if message.starts_with("failed printing to stdout") && message.contains("Broken pipe") {
            std::process::exit(0);
        }
        default_hook(info)
    }));
    match std::thread::Builder::new()
        .name("cauer".into())
        .stack_size(STACK_BYTES)
        .spawn(run_command)
    {
        Ok(handle) => handle.join().unwrap_or(ExitCode::from(101)),
        Err(_) => run_command(),
    }
}

fn run_command() -> ExitCode {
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
        Command::Fit(args) => fit::run(args),
        Command::Draw(args) => draw::run(args),
        Command::Explain(args) => explain::run(args),
        Command::Fmt(args) => fmt::run(args),
        Command::Lsp(args) => lsp::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that closed stdout (`| head`) ends the command normally.
        Err(e) if e.downcast_ref::<common::StdoutClosed>().is_some() => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<common::ExitWith>().is_some() => {
            ExitCode::from(e.downcast_ref::<common::ExitWith>().map_or(1, |x| x.0))
        }
        Err(e) => {
            eprintln!("{}", common::render_error(&e));
            // `passivity` keeps 1 for its verdict "not positive real": its errors are 2.
            let code = if matches!(cli.command, Command::Passivity(_)) {
                2
            } else {
                1
            };
            ExitCode::from(code)
        }
    }
}
