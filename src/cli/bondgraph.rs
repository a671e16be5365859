//! The derivation commands: `cauer check`, `cauer tmatrix`, `cauer state`.
//!
//! - `cauer check FILE [--json]`: every diagnostic of the file (syntax, structure, elaboration,
//!   causality warnings), rendered with file, line and column; exit status 1 if one is an error.
//! - `cauer tmatrix FILE [--chain NAME | --graph NAME] [--symbolic] [--latex] [--form F] [--at W]
//!   [--json]`: the two-port matrix of a chain or of a bond graph with two ports, exact, with the
//!   file's limits (`param K -> inf`) applied; `--at W` also evaluates it at `s = jW`.
//! - `cauer state FILE [--graph NAME] [--symbolic] [--latex] [--input U --output flow(X)] [--json]`:
//!   the state equations in energy variables and, with `--input`/`--output`, a transfer function.
//!
//! Without `--symbolic` the parameters take their values (exact rationals); with it they keep
//! their names. The computations are [`cauer::model::check`], [`cauer::model::derive::tmatrix`]
//! and [`cauer::model::derive::state`].

use super::common::{print_json, print_text, read_source, CliError};
use anyhow::bail;
use cauer::bondgraph::elaborate::ParameterMode;
use cauer::bondgraph::TwoPortForm;
use cauer::model::{self, derive};
use std::path::PathBuf;

/// `cauer check FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct CheckArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `cauer tmatrix FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct TmatrixArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// The chain to use (default: the target of the first `derive tmatrix`, else the first chain).
    #[arg(long, conflicts_with = "graph")]
    pub chain: Option<String>,
    /// The two-port bond graph to use instead of a chain.
    #[arg(long)]
    pub graph: Option<String>,
    /// Keep parameter names instead of their values.
    #[arg(long)]
    pub symbolic: bool,
    /// Print the matrix as LaTeX.
    #[arg(long)]
    pub latex: bool,
    /// The two-port form (Z, Y, H, G: both flows entering; ABCD: f2 leaving port 2).
    #[arg(long, value_parser = super::common::form_parser(), default_value = "abcd")]
    pub form: TwoPortForm,
    /// Also evaluate the matrix at s = jW (rad/s), repeatable; needs numeric parameters. An
    /// entry with a pole there is reported as `pole`; the other entries keep their values.
    #[arg(long, value_name = "W")]
    pub at: Vec<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `cauer state FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct StateArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// The bond graph (default: the target of the first `derive state`, else the first graph).
    #[arg(long)]
    pub graph: Option<String>,
    /// Keep parameter names instead of their values.
    #[arg(long)]
    pub symbolic: bool,
    /// Print matrices as LaTeX.
    #[arg(long)]
    pub latex: bool,
    /// The input (a source or unknown element) of a transfer function to print.
    #[arg(long, requires = "output")]
    pub input: Option<String>,
    /// The output of the transfer function: `flow(NAME)` or `effort(NAME)`.
    #[arg(long, requires = "input")]
    pub output: Option<String>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `cauer check`.
pub fn run_check(args: &CheckArgs) -> anyhow::Result<()> {
    let (file, source) = read_source(&args.file)?;
    let report = model::check(&file, &source);
    if args.json {
        print_json(&serde_json::to_value(&report)?)?;
    } else {
        eprint!(
            "{}",
            model::render_diagnostics(&report.diagnostics, report.omitted)
        );
        super::common::outln!(
            "{file}: {} error(s), {} warning(s)",
            report.errors,
            report.warnings
        );
    }
    if report.errors > 0 {
        bail!("{file} has {} error(s)", report.errors);
    }
    Ok(())
}

/// Reads and loads a model file, with parameters kept symbolic when asked.
fn load(path: &std::path::Path, symbolic: bool) -> anyhow::Result<model::Loaded> {
    let (file, source) = read_source(path)?;
    let mode = if symbolic {
        ParameterMode::Symbolic
    } else {
        ParameterMode::Numeric
    };
    Ok(model::load_with(&file, &source, mode).map_err(|e| CliError(e.to_string()))?)
}

/// Runs `cauer tmatrix`.
pub fn run_tmatrix(args: &TmatrixArgs) -> anyhow::Result<()> {
    let loaded = load(&args.file, args.symbolic)?;
    let target = match (&args.chain, &args.graph) {
        (Some(c), _) => Some(derive::Target::Chain(c.clone())),
        (_, Some(g)) => Some(derive::Target::Graph(g.clone())),
        _ => None,
    };
    let report = derive::tmatrix(
        &loaded.model,
        &loaded.elab,
        target,
        args.symbolic,
        args.form,
        &args.at,
    )?;
    for w in &loaded.warnings {
        eprint!("{}", w.rendered);
    }
    if args.json {
        print_json(&serde_json::to_value(&report)?)?;
    } else {
        print_text(&derive::render_tmatrix(&report, args.latex))?;
    }
    Ok(())
}

/// Runs `cauer state`.
pub fn run_state(args: &StateArgs) -> anyhow::Result<()> {
    let loaded = load(&args.file, args.symbolic)?;
    let transfer = match (&args.input, &args.output) {
        (Some(i), Some(o)) => Some((i.as_str(), o.as_str())),
        _ => None,
    };
    let report = derive::state(
        &loaded.model,
        &loaded.elab,
        args.graph.as_deref(),
        args.symbolic,
        args.latex,
        transfer,
    )?;
    for w in &loaded.warnings {
        eprint!("{}", w.rendered);
    }
    if args.json {
        print_json(&serde_json::to_value(&report)?)?;
    } else {
        print_text(&derive::render_state(&report, args.latex))?;
    }
    Ok(())
}
