//! The step runner: executes the steps of a loaded model over named results.
//!
//! A `synthesize` step binds the unknown's value to its name (`Za`) and the natural response to
//! `natural`; `reduce ... as Zred` binds the reduced function; `realize ... as N` binds a
//! network; later steps refer to them by name. A step that fails records its located failure and
//! marks the names it would have bound as missing: a later step that needs one of them is
//! skipped (saying which step it depended on), and every other step still runs.

use crate::model::statements::{self, statement_of};

use crate::lang::ast::{Span, Step, StepKind};
use crate::lang::diagnostic::{render_at_with, Severity, Snippet};
use crate::lang::units::{self};
use crate::model::data::{DataSource, NoData};
use crate::model::load::{DiagnosticReport, Loaded};
use std::collections::BTreeMap;

use crate::model::context::{univariate, Fail, Rf, Run, StepOut};
use crate::model::results::*;
use crate::poly::FunctionData;

/// Runs every step of `loaded` (see the module documentation). Never fails: each step's
/// failure is in its [`StepRecord`].
///
/// ```
/// let source = "cauer 1\nparam Z = (s^2 + s + 1)/(s + 2)\ncheck passivity Z\nexpand Zx\nexpand Z\n";
/// // `Zx` is unknown: `check` would report it, so load refuses the model.
/// assert!(cauer::model::load("m.bg", source).is_err());
/// let ok = "cauer 1\nparam Z = (s^2 + s + 1)/(s + 2)\ncheck passivity Z\nexpand Z\n";
/// let model = cauer::model::load("m.bg", ok).unwrap();
/// let report = cauer::model::run(&model, &cauer::model::RunOptions { figures: false });
/// assert!(report.succeeded());
/// assert_eq!(report.steps.len(), 2);
/// ```
pub fn run(loaded: &Loaded, options: &RunOptions) -> RunReport {
    run_with(loaded, options, &NoData)
}

/// [`run`] with a source of the data files that `fit` steps name (see
/// [`DataSource`](super::DataSource)); the runner itself reads no file.
pub fn run_with(loaded: &Loaded, options: &RunOptions, data: &dyn DataSource) -> RunReport {
    let mut run = Run {
        loaded,
        options,
        data,
        functions: BTreeMap::new(),
        from_float: BTreeMap::new(),
        missing: BTreeMap::new(),
        results: BTreeMap::new(),
        desired: None,
        units: crate::lang::parameter_dimensions(&loaded.model)
            .into_iter()
            .map(|(name, d)| (name, units::unit_label(d)))
            .collect(),
        files: Vec::new(),
        hints: BTreeMap::new(),
    };
    let model = &loaded.model;
    let title = model
        .declaration
        .as_ref()
        .map(|d| {
            format!(
                "{}{}",
                d.name.name,
                d.title
                    .as_ref()
                    .map(|t| format!(": {t}"))
                    .unwrap_or_default()
            )
        })
        .unwrap_or_else(|| loaded.file.clone());
    let mut steps = Vec::new();
    let mut comparisons = Vec::new();
    let mut errata: Vec<(&'static str, &'static str)> = Vec::new();
    for (i, step) in model.steps.iter().enumerate() {
        let (line, column) = loaded.lines.line_col(&loaded.source, step.span.start);
        let statement = loaded
            .source
            .get(step.span.start..step.span.end)
            .unwrap_or("")
            .trim()
            .to_string();
        let started = std::time::Instant::now();
        let files_before = run.files.len();
        let outcome = match execute(&mut run, step) {
            Ok(out) => {
                if let StepResult::Comparison(c) = &out.result {
                    comparisons.extend(c.rows.iter().cloned());
                    for e in &c.errata {
                        if !errata.contains(e) {
                            errata.push(*e);
                        }
                    }
                }
                if let Some(name) = step.kind.result() {
                    run.results.insert(name.name.clone(), out.result.clone());
                }
                StepOutcome::Done {
                    summary: out.summary,
                    result: out.result,
                    text: out.text,
                }
            }
            Err(fail) => {
                // The names this step would have made are missing for the steps after it.
                for name in made_by(step) {
                    run.missing.insert(name, i + 1);
                }
                match fail.skipped {
                    Some(depends_on) => StepOutcome::Skipped {
                        reason: fail.message,
                        depends_on,
                    },
                    None => {
                        let span = fail.span.unwrap_or(step.span);
                        let message = format!(
                            "step {} (`{}`) failed: {}",
                            i + 1,
                            step.kind.keyword(),
                            fail.message
                        );
                        let code = if fail.checkable {
                            "R099"
                        } else {
                            fail.code.unwrap_or(statement_of(&step.kind).run_code)
                        };
                        StepOutcome::Failed {
                            diagnostic: step_diagnostic(loaded, span, code, &message),
                            checkable: fail.checkable,
                        }
                    }
                }
            }
        };
        steps.push(StepRecord {
            step: i + 1,
            keyword: step.kind.keyword(),
            statement,
            line,
            column,
            outcome,
            files: run.files[files_before..]
                .iter()
                .map(|f| f.name.clone())
                .collect(),
            elapsed_ms: started.elapsed().as_secs_f64() * 1e3,
        });
    }
    // The parameters that are functions of `s` alone, as the steps read them.
    let parameter_functions: BTreeMap<String, Rf> = model
        .params
        .iter()
        .filter_map(|p| {
            let name = &p.name.name;
            let v = loaded.elab.env.get(name)?;
            let v = run.apply_limits(v).ok()?;
            univariate(&v).ok().map(|f| (name.clone(), f))
        })
        .collect();
    RunReport {
        parameters: parameter_functions
            .iter()
            .map(|(k, f)| (k.clone(), FunctionData::new(f)))
            .collect(),
        parameter_functions,
        model: title,
        file: loaded.file.clone(),
        warnings: loaded.warnings.clone(),
        steps,
        comparisons,
        errata,
        files: run.files,
    }
}

/// The names a step binds when it succeeds.
fn made_by(step: &Step) -> Vec<String> {
    match &step.kind {
        StepKind::Synthesize { unknown, .. } => vec![unknown.name.clone(), "natural".into()],
        StepKind::Reduce {
            target,
            order,
            result,
            ..
        } => vec![statements::reduce::result_name(target, *order, result)],
        StepKind::Realize { target, result, .. } => {
            vec![statements::realize::result_name(target, result)]
        }
        StepKind::RealizeTwoPort { target, result, .. } => {
            vec![statements::realize_two_port::result_name(target, result)]
        }
        StepKind::Fit { name, result, .. } => vec![result.as_ref().unwrap_or(name).name.clone()],
        _ => Vec::new(),
    }
}

fn step_diagnostic(loaded: &Loaded, span: Span, code: &str, message: &str) -> DiagnosticReport {
    let (line, column) = loaded.lines.line_col(&loaded.source, span.start);
    let rendered = render_at_with(
        &Snippet {
            severity: Severity::Error,
            code,
            message,
            label: "",
            span,
            hint: None,
        },
        &loaded.file,
        &loaded.source,
        &loaded.lines,
    );
    DiagnosticReport {
        severity: "error",
        code: code.into(),
        message: message.to_string(),
        line,
        column,
        hint: None,
        rendered,
        labels: Vec::new(),
        span,
        label: String::new(),
        related: None,
    }
}

fn execute(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    (statement_of(&step.kind).run)(run, step)
}
