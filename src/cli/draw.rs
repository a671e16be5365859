//! `cauer draw FILE.bg [--graph NAME] [--format svg|tikz|text] [--out FILE] [--json]`: draws a
//! bond graph of a model with its causal strokes and state variables (SVG, or a standalone TikZ
//! document), or prints its causal assignment as text.
//!
//! The drawing and the assignment are library functions (`cauer::emit::bond_graph`); this
//! command only loads the model (`cauer::model::load`, as `cauer state` does), picks the graph and writes the
//! result to stdout or to `--out`.

use anyhow::{anyhow, Context};
use cauer::bondgraph::causality::assign_causality;
use cauer::emit::bond_graph;
use cauer::model as crate_model;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// What `cauer draw` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DrawFormat {
    /// An SVG drawing.
    Svg,
    /// A standalone LaTeX document with a TikZ picture.
    Tikz,
    /// The causal assignment as text.
    Text,
}

/// Arguments of `cauer draw`.
#[derive(Args, Debug)]
pub struct DrawArgs {
    /// The `.bg` model.
    pub file: PathBuf,
    /// The bond graph to draw (default: the first of the file).
    #[arg(long)]
    pub graph: Option<String>,
    /// The output format.
    #[arg(long, value_enum, default_value = "svg")]
    pub format: DrawFormat,
    /// Write to this file instead of stdout (its folder is created if needed).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the causal assignment as one JSON document.
    #[arg(long)]
    pub json: bool,
    /// With --out and the SVG format: also write a PNG beside the SVG (FILE with the extension
    /// .png), rendered in Rust with embedded fonts.
    /// Needs a build with the cargo feature `png` (`cargo build --release --features png`).
    #[arg(long, requires = "out")]
    pub png: bool,
}

/// Runs `cauer draw`.
pub fn run(args: &DrawArgs) -> anyhow::Result<()> {
    super::common::require_png(args.png)?;
    if args.png && (args.json || args.format != DrawFormat::Svg) {
        return Err(anyhow!(
            "--png needs the SVG format (--format svg, without --json)"
        ));
    }
    let source = std::fs::read_to_string(&args.file)
        .with_context(|| format!("cannot read {}", args.file.display()))?;
    let file = args.file.display().to_string();
    let loaded = crate_model::load(&file, &source).map_err(|e| anyhow!("{e}"))?;
    let elab = &loaded.elab;
    let graph = match &args.graph {
        Some(name) => elab.graph(name).ok_or_else(|| {
            let names: Vec<&str> = elab.graphs.iter().map(|g| g.name.as_str()).collect();
            anyhow!(
                "no bond graph named `{name}` in {file} (bond graphs: {})",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            )
        })?,
        None => elab
            .graphs
            .first()
            .ok_or_else(|| anyhow!("{file} has no bond graph"))?,
    };
    let causality = assign_causality(graph);
    let domains = loaded
        .model
        .bond_graphs
        .iter()
        .find(|g| g.name.name == graph.name)
        .map(bond_graph::node_domains)
        .unwrap_or_default();
    let layout = || bond_graph::layout_in_domains(graph, &causality, &domains);
    let text = if args.json {
        serde_json::to_string_pretty(&bond_graph::causal_assignment(graph, &causality))? + "\n"
    } else {
        match args.format {
            DrawFormat::Svg => bond_graph::svg(&layout()),
            DrawFormat::Tikz => bond_graph::tikz(&layout()),
            DrawFormat::Text => {
                bond_graph::causality_text(&bond_graph::causal_assignment(graph, &causality))
            }
        }
    };
    if let Some(dir) = args.out.as_deref().and_then(|p| p.parent()) {
        if !dir.as_os_str().is_empty() {
            super::common::create_out_dir(dir)?;
        }
    }
    match &args.out {
        Some(path) if args.png => {
            let written = super::common::write_svg(path, &text, true)?;
            super::common::announce_written(&written);
        }
        Some(path) => {
            super::common::write_file(path, text.as_bytes()).map_err(|e| anyhow::anyhow!(e))?;
            super::common::announce_written(&[path]);
        }
        None => super::common::print_text(&text)?,
    }
    Ok(())
}
