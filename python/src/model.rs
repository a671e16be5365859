//! `Model`: a `.bg` source checked and loaded (`cauer::model::load`), and its run
//! (`cauer::model::run_with`, data files read relative to the model's directory as `cauer run`
//! reads them).

use crate::errors::{self, CauerError, ModelError as PyModelError};
use crate::function::Function;
use crate::network::Network;
use cauer::limits::MAX_DATA_BYTES;
use cauer::model::{self, DataSource, DataSourceError, Loaded, RunOptions, RunReport, StepResult};
use pyo3::prelude::*;
use std::path::{Path, PathBuf};

/// Reads data files relative to a directory, refusing files above `MAX_DATA_BYTES`.
struct Directory(Option<PathBuf>);

impl DataSource for Directory {
    fn read(&self, path: &str) -> Result<String, DataSourceError> {
        let Some(dir) = &self.0 else {
            return Err(DataSourceError::NoSource { path: path.into() });
        };
        let file = dir.join(path);
        let meta = std::fs::metadata(&file).map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                DataSourceError::NotFound {
                    path: path.into(),
                    looked_at: Some(file.display().to_string()),
                }
            } else {
                DataSourceError::Unreadable {
                    path: path.into(),
                    reason: e.to_string(),
                }
            }
        })?;
        if !meta.is_file() {
            return Err(DataSourceError::Unreadable {
                path: path.into(),
                reason: "not a regular file".into(),
            });
        }
        if meta.len() > MAX_DATA_BYTES {
            return Err(DataSourceError::TooLarge {
                path: path.into(),
                bytes: meta.len(),
                limit: MAX_DATA_BYTES,
            });
        }
        std::fs::read_to_string(&file).map_err(|e| DataSourceError::Unreadable {
            path: path.into(),
            reason: e.to_string(),
        })
    }
}

/// A loaded model.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct Model {
    loaded: Loaded,
    dir: Option<PathBuf>,
}

/// The diagnostics of `cauer check --json` for `source` (JSON text).
#[pyfunction]
pub fn check_text(py: Python<'_>, file: &str, source: &str) -> String {
    let report = py.allow_threads(|| model::check(file, source));
    serde_json::to_string(&report).unwrap_or_default()
}

/// Checks and loads `source`; a model with errors raises `ParseError` carrying every
/// diagnostic (`diagnostics`, the dicts of `check`) and the first one's location.
#[pyfunction]
#[pyo3(signature = (file, source, dir = None))]
pub fn load_text(
    py: Python<'_>,
    file: &str,
    source: &str,
    dir: Option<PathBuf>,
) -> PyResult<Model> {
    let loaded = py.allow_threads(|| model::load(file, source));
    match loaded {
        Ok(loaded) => Ok(Model { loaded, dir }),
        Err(cauer::model::ModelError::Invalid {
            rendered,
            errors: n,
            ..
        }) => {
            let report = model::check(file, source);
            let first = report.diagnostics.iter().find(|d| d.is_error());
            let diags = serde_json::to_string(&report.diagnostics).unwrap_or_default();
            let diags = errors::json_to_py(py, &diags)?;
            let (line, column, hint, code, message) = match first {
                Some(d) => (
                    d.line,
                    d.column,
                    d.hint.clone(),
                    Some(d.code.clone()),
                    d.message.clone(),
                ),
                None => (1, 1, None, None, "the model has errors".to_string()),
            };
            let err = errors::parse_error(
                py,
                format!("{file}:{line}:{column}: {message} ({n} error(s))"),
                line,
                column,
                hint,
                code,
                rendered,
            );
            let _ = err.value(py).setattr("diagnostics", diags);
            Err(err)
        }
        Err(e) => Err(PyErr::new::<PyModelError, _>(errors::chain(&e))),
    }
}

#[pymethods]
impl Model {
    /// The file name as given.
    #[getter]
    fn file(&self) -> &str {
        &self.loaded.file
    }

    /// The source text.
    #[getter]
    fn source(&self) -> &str {
        &self.loaded.source
    }

    /// The warnings of the elaboration (JSON text, the dicts of `check`).
    fn warnings_json(&self) -> String {
        serde_json::to_string(&self.loaded.warnings).unwrap_or_default()
    }

    /// The document of `cauer tmatrix FILE --json` for `chain` or `graph` (the model's first
    /// two-port when neither is given), in `form`, optionally at `s = j at`.
    #[pyo3(signature = (chain = None, graph = None, form = "abcd", at = None))]
    fn tmatrix(
        &self,
        chain: Option<String>,
        graph: Option<String>,
        form: &str,
        at: Option<f64>,
    ) -> PyResult<String> {
        let form: cauer::twoport::Form =
            form.parse().map_err(|e: cauer::twoport::TwoPortError| {
                PyErr::new::<CauerError, _>(e.to_string())
            })?;
        let target = match (chain, graph) {
            (Some(c), None) => Some(model::derive::Target::Chain(c)),
            (None, Some(g)) => Some(model::derive::Target::Graph(g)),
            (None, None) => None,
            _ => return Err(PyErr::new::<CauerError, _>("give chain or graph, not both")),
        };
        let at: Vec<f64> = at.into_iter().collect();
        if at.iter().any(|w| !w.is_finite()) {
            return Err(PyErr::new::<CauerError, _>(
                "at: the frequency must be finite",
            ));
        }
        let report = model::derive::tmatrix(
            &self.loaded.model,
            &self.loaded.elab,
            target,
            false,
            form,
            &at,
        )
        .map_err(|e| PyErr::new::<PyModelError, _>(errors::chain(&e)))?;
        serde_json::to_string(&report).map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }

    /// Runs every step (the GIL is released); `figures` also makes the SVG/CSV/SPICE files.
    #[pyo3(signature = (figures = false))]
    fn run(&self, py: Python<'_>, figures: bool) -> Report {
        let data = Directory(self.dir.clone());
        let report =
            py.allow_threads(|| model::run_with(&self.loaded, &RunOptions { figures }, &data));
        Report { report }
    }
}

/// The report of a run: one record a step, with its typed result or its located failure.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct Report {
    report: RunReport,
}

#[pymethods]
impl Report {
    /// Whether every step ran.
    fn succeeded(&self) -> bool {
        self.report.succeeded()
    }

    /// The JSON of `cauer run --json` (also `results.json`).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }

    /// The text report of `cauer run`.
    fn to_text(&self) -> String {
        model::render_text(&self.report)
    }

    /// `report.md`.
    fn to_markdown(&self) -> String {
        model::render_markdown(&self.report)
    }

    /// `report.html` (self-contained, with the figures of a run with `figures=True`).
    fn to_html(&self) -> String {
        model::render_html(&self.report, &self.report.files)
    }

    /// The exact function named `name` (a parameter in `s`, or a synthesized, reduced or
    /// fitted result), or `None`.
    fn function(&self, name: &str) -> Option<Function> {
        self.report.function(name).map(|f| Function { f })
    }

    /// The network bound by `realize ... as NAME`, or `None`.
    fn network(&self, name: &str) -> Option<Network> {
        let r = self.report.realization(name)?;
        let function = self.report.function(&r.target)?;
        Some(Network {
            name: r.result.clone(),
            function,
            realization: r.realization.clone(),
            circuit: r.circuit.clone(),
        })
    }

    /// The names of the networks, in order.
    fn network_names(&self) -> Vec<String> {
        self.report
            .realizations()
            .map(|r| r.result.clone())
            .collect()
    }

    /// The result name of each step that binds one (`synthesize`, `reduce`, `realize`, `fit`):
    /// `(step index, name)`, 0-based.
    fn result_names(&self) -> Vec<(usize, String)> {
        let mut out = Vec::new();
        for (k, s) in self.report.steps.iter().enumerate() {
            let name = match s.result() {
                Some(StepResult::Synthesis(r)) => Some(r.unknown.clone()),
                Some(StepResult::Realization(r)) => Some(r.result.clone()),
                Some(StepResult::Reduction(r)) => Some(r.result.clone()),
                Some(StepResult::StateReduction(r)) => Some(r.result.clone()),
                Some(StepResult::Fit(r)) => Some(r.result.clone()),
                _ => None,
            };
            if let Some(n) = name {
                out.push((k, n));
            }
        }
        out
    }

    /// The files of a run with `figures=True`: `(name, text)` (binary files are left out).
    fn files(&self) -> Vec<(String, String)> {
        self.report
            .files
            .iter()
            .filter(|f| f.binary.is_none())
            .map(|f| (f.name.clone(), f.contents.clone()))
            .collect()
    }
}

/// The directory of a model file, for its data files.
#[pyfunction]
pub fn model_dir(path: &str) -> PathBuf {
    Path::new(path)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}
