//! `cauer run FILE`: loads a `.bg` model, runs its steps with [`cauer::model::run_with`] (data
//! files of `fit` steps read relative to the model file's directory) and renders the result.
//!
//! Every step prints a progress line on stderr and a section of the report on stdout; with
//! `--out DIR` the run also writes `report.md`, the figures, schematics and netlists, and
//! `results.json`; with `--json` it prints that JSON document on stdout instead of text. A step
//! that fails does not stop the others: the run goes on with every step that does not depend on
//! it, writes what succeeded, and exits with status 1.

use super::common::{print_json, write_outputs, CliError};
use cauer::model::{self, RunOptions, StepOutcome};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `cauer run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// The `.bg` model to run.
    pub file: PathBuf,
    /// Write report.md, report.html, SVG plots with the CSV of their numbers, schematics, SPICE
    /// netlists and results.json here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the JSON document of all results on stdout instead of the text report.
    #[arg(long)]
    pub json: bool,
    /// No progress lines on stderr (the located errors of failed steps are still printed there).
    #[arg(long, short)]
    pub quiet: bool,
    /// With --out: also write a PNG beside each SVG (rendered in Rust with embedded fonts).
    /// Needs a build with the cargo feature `png` (`cargo build --release --features png`).
    #[arg(long, requires = "out")]
    pub png: bool,
}

/// Runs `cauer run`.
pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    super::common::require_png(args.png)?;
    let (file, source) = super::common::read_source(&args.file)?;
    let loaded = model::load(&file, &source).map_err(|e| CliError(e.to_string()))?;
    let progress = !args.quiet;
    for w in &loaded.warnings {
        eprint!("{}", w.rendered);
    }
    let options = RunOptions {
        figures: args.out.is_some(),
    };
    // `fit` steps read their data files relative to the model file's directory.
    let data = super::common::ModelDirectory::of(&args.file);
    let mut report = model::run_with(&loaded, &options, &data);
    if args.png {
        report
            .render_pngs(cauer::emit::png::DEFAULT_SCALE)
            .map_err(|e| CliError(format!("error: --png: {e}")))?;
    }
    // `--quiet` drops the progress lines, never the diagnostics: a failed step's located
    // error is on stderr either way, as a compiler prints it.
    let n = report.steps.len();
    for s in &report.steps {
        match &s.outcome {
            StepOutcome::Done { summary, .. } if progress => {
                eprintln!("[{}/{n}] {summary} ({:.1} ms)", s.step, s.elapsed_ms)
            }
            StepOutcome::Failed { diagnostic, .. } => {
                if progress {
                    eprintln!("[{}/{n}] FAILED", s.step);
                }
                eprint!("{}", diagnostic.rendered);
            }
            StepOutcome::Skipped { reason, .. } if progress => {
                eprintln!("[{}/{n}] skipped: {reason}", s.step)
            }
            _ => {}
        }
    }
    let mut write_failures = 0;
    if let Some(dir) = &args.out {
        // `report.md` and `results.json` first: they are always written, and a file that
        // cannot be written is reported and the others written all the same.
        let mut files: Vec<(String, Vec<u8>)> = vec![
            ("report.md".into(), model::render_markdown(&report).into()),
            (
                "results.json".into(),
                (serde_json::to_string_pretty(&report)? + "\n").into(),
            ),
            (
                "report.html".into(),
                model::render_html(&report, &report.files).into(),
            ),
        ];
        files.extend(
            report
                .files
                .iter()
                .map(|f| (f.name.clone(), f.bytes().to_vec())),
        );
        super::common::create_out_dir(dir)?;
        let mut written: Vec<PathBuf> = Vec::new();
        for (name, contents) in &files {
            // The names are the run's own (shortened past `MAX_FILE_NAME_BYTES`), each a plain
            // file name; `write_outputs` refuses anything else.
            match write_outputs(dir, std::slice::from_ref(&(name.clone(), contents))) {
                Ok(_) => written.push(dir.join(name)),
                Err(e) => {
                    write_failures += 1;
                    let e = e.to_string();
                    eprintln!("{}", e.trim_end_matches(" (no file was written)"));
                }
            }
        }
        if progress {
            super::common::announce_written(&written);
        }
        if write_failures > 0 {
            eprintln!(
                "wrote {} of {} file(s) to {}",
                written.len(),
                files.len(),
                dir.display()
            );
        }
    }
    if args.json {
        print_json(&serde_json::to_value(&report)?)?;
    } else {
        super::common::print_text(&model::render_text(&report))?;
    }
    if progress {
        eprintln!("done in {:.1} ms", started.elapsed().as_secs_f64() * 1e3);
    }
    let failed = report.failures().count();
    if write_failures > 0 && failed == 0 {
        return Err(CliError(format!(
            "{file}: {write_failures} file(s) could not be written"
        ))
        .into());
    }
    if failed > 0 {
        return Err(CliError(format!(
            "{file}: {failed} of {} step(s) did not run",
            report.steps.len()
        ))
        .into());
    }
    Ok(())
}
