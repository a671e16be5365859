//! Models from `.bg` sources: check them, derive their matrices, and run their steps.
//!
//! This is the pipeline every front end shares (the command line, the examples, and any Rust
//! program that uses cauer as a library). It does no I/O: it takes the source text, and returns
//! typed, `Serialize` results that a front end renders.
//!
//! - [`check`] parses, checks and elaborates a source and returns every diagnostic, each with
//!   its file, line, column and hint ([`CheckReport`]).
//! - [`load`] does the same and, when there is no error, returns the [`Loaded`] model: the syntax
//!   tree and its elaboration with exact (rational) parameter values.
//! - [`derive::tmatrix`] and [`derive::state`] derive a two-port matrix or the state equations.
//! - [`run`] executes the steps of a loaded model (derive, synthesize, check passivity, expand,
//!   reduce, realize, compare, plot, simulate) in order over named results and returns a
//!   [`RunReport`]: one [`StepRecord`] a step, with its typed result or its located failure. A
//!   step that fails does not stop the run: the steps that do not depend on it still run.
//!   [`run_with`] also takes the [`DataSource`] that `fit` steps read their data files from (the
//!   library reads no file itself).
//!
//! Which arithmetic each step uses: `derive`, `synthesize`, `check passivity`, `expand`,
//! `realize` and `compare` are exact (big rationals); `reduce` is numerical (`f64`; its result
//! is converted exactly to the rationals its floats denote before it is tested and realized,
//! and the result says so); plots and simulations are `f64`.
//!
//! # Example
//!
//! ```
//! let source = "cauer 1
//! chain ladder {
//!   series 2*s
//!   shunt unknown Y
//! }
//! synthesize Y in ladder such that effort(port1)/flow(port1) = (2*s^2 + 2)/s
//! check passivity Y
//! realize Y form foster1 domain electrical as N
//! ";
//! let model = cauer::model::load("ladder.bg", source).unwrap();
//! let run = cauer::model::run(&model, &cauer::model::RunOptions::default());
//! assert!(run.succeeded());
//! // Y = 1/Z of the shunt element: Z(s) = 2/s, a capacitor of 1/2 F.
//! let network = run.realization("N").unwrap();
//! assert_eq!(network.realization.network.element_count(), 1);
//! ```

mod context;
mod data;
pub mod derive;
mod eval;
pub mod figures;
mod load;
mod prototypes;
pub mod report;
mod results;
mod runner;
pub mod statements;
mod text;

pub use crate::poly::FunctionData;
pub use data::{DataSource, DataSourceError, NoData};
pub use load::{
    check, check_parts, check_parts_unless, load, load_with, plant_env, render_diagnostics,
    CheckReport, DiagnosticReport, Loaded,
};
pub use report::{render_html, render_markdown};
pub use results::{
    short_file_name, Comparison, ComparisonRow, FitResult, OutputFile, PassivityResult, PlotResult,
    RealizationResult, ReductionResult, RunOptions, RunReport, SeaStateResult, SimulationResult,
    SplitResult, StepOutcome, StepRecord, StepResult, SynthesisResult, TwoPortResult,
    MAX_FILE_NAME_BYTES,
};
pub use runner::{run, run_with};
pub use statements::analyze;
pub use text::{render_step_text, render_text};

use std::fmt;

/// Why a model could not be loaded or a derivation could not be made.
#[derive(Debug)]
pub enum ModelError {
    /// The source has errors; `rendered` holds each, located, as a compiler prints them.
    Invalid {
        /// The file name as given.
        file: String,
        /// How many errors.
        errors: usize,
        /// The rendered diagnostics.
        rendered: String,
    },
    /// A name the request refers to is not in the model.
    NotFound {
        /// What was looked for (`chain`, `bond graph`).
        what: &'static str,
        /// The name.
        name: String,
        /// What there is instead.
        available: Vec<String>,
    },
    /// A request the model cannot answer, with the reason.
    Unsupported(String),
    /// A computation below failed.
    Compute {
        /// What was being computed.
        context: String,
        /// The error of the layer below.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

impl ModelError {
    pub(crate) fn compute(
        context: impl Into<String>,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> ModelError {
        ModelError::Compute {
            context: context.into(),
            source: Box::new(source),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Invalid {
                file,
                errors,
                rendered,
            } => write!(f, "{rendered}{file}: {errors} error(s)"),
            ModelError::NotFound {
                what,
                name,
                available,
            } => {
                write!(f, "no {what} named `{name}`")?;
                if available.is_empty() {
                    write!(f, " (the model has none)")
                } else {
                    write!(f, " (the model has {})", available.join(", "))
                }
            }
            ModelError::Unsupported(m) => write!(f, "{m}"),
            // The source is returned by `source()`, so the message does not repeat it: a
            // renderer of the chain prints each message once.
            ModelError::Compute { context, .. } => write!(f, "{context}"),
        }
    }
}

impl std::error::Error for ModelError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ModelError::Compute { source, .. } => Some(source.as_ref()),
            _ => None,
        }
    }
}
