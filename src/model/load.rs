//! Loading a `.bg` source: parse, check, evaluate the plants, elaborate.

use super::ModelError;
use crate::bondgraph::elaborate::{elaborate, ElabDiagnostic, Elaborated, ParameterMode};
use crate::lang::ast::Model;
use crate::lang::diagnostic::LineIndex;
use crate::number::{rational_from_f64, Scalar};
use crate::symbolic::{eval_expr, Env, SymRational};
use serde::Serialize;

/// One diagnostic of a source, located and rendered.
#[derive(Debug, Clone, Serialize)]
pub struct DiagnosticReport {
    /// `error` or `warning`.
    pub severity: &'static str,
    /// The stable code (`E001`, `B003`, `R001`).
    pub code: String,
    /// The message.
    pub message: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// The hint, if any.
    pub hint: Option<String>,
    /// The rendered text, as a compiler prints it.
    pub rendered: String,
    /// The other places it points at ("declared here", "first here").
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub labels: Vec<LabelReport>,
    /// The bytes the diagnostic underlines (for an editor; the JSON has `line` and `column`).
    #[serde(skip)]
    pub span: crate::lang::Span,
    /// The label under the underlined bytes (empty when there is none).
    #[serde(skip)]
    pub label: String,
    /// The earlier place the diagnostic refers to (a duplicate's first declaration), if any.
    #[serde(skip)]
    pub related: Option<crate::lang::Span>,
}

/// A secondary place of a diagnostic, located.
#[derive(Debug, Clone, Serialize)]
pub struct LabelReport {
    /// 1-based line.
    pub line: usize,
    /// 1-based column (characters).
    pub column: usize,
    /// Byte offsets `[start, end)` into the source.
    pub span: [usize; 2],
    /// What this place is.
    pub text: String,
}

impl DiagnosticReport {
    /// The report of a checker diagnostic, located with a line index of `source`.
    pub fn of(
        d: &crate::lang::diagnostic::Diagnostic,
        file: &str,
        source: &str,
        lines: &LineIndex,
    ) -> DiagnosticReport {
        let (line, column) = lines.line_col(source, d.span.start);
        DiagnosticReport {
            severity: severity_word(d.is_error()),
            code: d.code().to_string(),
            message: d.message(),
            line,
            column,
            hint: d.hint.clone(),
            rendered: d.render_with(file, source, lines),
            span: d.span,
            label: d.label(),
            related: d.related(),
            labels: d
                .secondary()
                .into_iter()
                .map(|l| {
                    let (line, column) = lines.line_col(source, l.span.start);
                    LabelReport {
                        line,
                        column,
                        span: [l.span.start, l.span.end],
                        text: l.text,
                    }
                })
                .collect(),
        }
    }

    /// Whether this is an error (not a warning).
    pub fn is_error(&self) -> bool {
        self.severity == "error"
    }
}

/// Everything [`check`] found in a source.
#[derive(Debug, Clone, Default, Serialize)]
pub struct CheckReport {
    /// The file name as given.
    pub file: String,
    /// The diagnostics: the parser's and checker's first (in source order), then the
    /// elaborator's; at most [`crate::limits::MAX_DIAGNOSTICS_SHOWN`] of them.
    pub diagnostics: Vec<DiagnosticReport>,
    /// How many diagnostics there were beyond [`crate::limits::MAX_DIAGNOSTICS_SHOWN`]: counted in
    /// `errors` and `warnings`, not listed. (When the parser and checker alone report that many,
    /// the elaboration is skipped and its diagnostics are not counted.)
    pub omitted: usize,
    /// How many are errors (listed or omitted).
    pub errors: usize,
    /// How many are warnings (listed or omitted).
    pub warnings: usize,
}

fn severity_word(error: bool) -> &'static str {
    if error {
        "error"
    } else {
        "warning"
    }
}

fn elab_report(
    d: &ElabDiagnostic,
    file: &str,
    source: &str,
    lines: &LineIndex,
) -> DiagnosticReport {
    let (line, column) = lines.line_col(source, d.span.start);
    DiagnosticReport {
        severity: severity_word(d.is_error()),
        code: d.code().to_string(),
        message: d.to_string(),
        line,
        column,
        hint: d.hint.clone(),
        rendered: d.render_with(file, source, lines),
        labels: Vec::new(),
        span: d.span,
        label: String::new(),
        related: None,
    }
}

/// The rendered text of `diagnostics`, followed by a line that counts the `omitted` ones, if
/// any; the list is cut at [`crate::limits::MAX_DIAGNOSTICS_SHOWN`] (those beyond are counted
/// too), so that a file of 80,000 errors prints a page, not megabytes.
pub fn render_diagnostics<'a>(
    diagnostics: impl IntoIterator<Item = &'a DiagnosticReport>,
    omitted: usize,
) -> String {
    use crate::limits::MAX_DIAGNOSTICS_SHOWN;
    let mut out = String::new();
    let mut more = omitted;
    for (k, d) in diagnostics.into_iter().enumerate() {
        if k < MAX_DIAGNOSTICS_SHOWN {
            out.push_str(&d.rendered);
        } else {
            more += 1;
        }
    }
    if more > 0 {
        out.push_str(&format!(
            "... and {more} more diagnostic(s) not shown (limit \
             `cauer::limits::MAX_DIAGNOSTICS_SHOWN` = {MAX_DIAGNOSTICS_SHOWN})\n"
        ));
    }
    out
}

/// A model without errors: its syntax tree and its elaboration.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The file name as given (used in every located message).
    pub file: String,
    /// The source text.
    pub source: String,
    /// The line index of `source`, for locating any number of messages in it.
    pub lines: LineIndex,
    /// The syntax tree.
    pub model: Model,
    /// The elaborated bond graphs and chains, with the parameters as exact values (or symbols,
    /// with [`load_with`] and [`ParameterMode::Symbolic`]).
    pub elab: Elaborated,
    /// The warnings (errors make [`load`] fail).
    pub warnings: Vec<DiagnosticReport>,
}

/// Parses, checks and elaborates `source` (named `file` in messages), collecting every
/// diagnostic; never fails.
///
/// ```
/// let report = cauer::model::check("bad.bg", "cauer 1\nparam a = 2 *\n");
/// assert_eq!(report.errors, 1);
/// assert_eq!((report.diagnostics[0].line, report.diagnostics[0].column), (2, 14));
/// ```
pub fn check(file: &str, source: &str) -> CheckReport {
    check_parts(file, source).1
}

/// [`check`] that also returns the syntax tree it checked (`None` when the source is no model),
/// for a front end that answers questions about the source (the editor's `cauer::ide`).
pub fn check_parts(file: &str, source: &str) -> (Option<Model>, CheckReport) {
    // Never cancelled, so never `None`.
    check_parts_unless(file, source, &|| false).unwrap_or_default()
}

/// [`check_parts`] that gives up (`None`) as soon as `cancelled()` says so, asked between its
/// phases (parse and checks, elaboration, the checks of the elaborated model): an editor calls it
/// with "a newer text has arrived", so that the check of an old text does not delay the new one.
pub fn check_parts_unless(
    file: &str,
    source: &str,
    cancelled: &dyn Fn() -> bool,
) -> Option<(Option<Model>, CheckReport)> {
    use crate::limits::MAX_DIAGNOSTICS_SHOWN;
    let parsed = crate::model::statements::analyze(source);
    if cancelled() {
        return None;
    }
    // One line index for every diagnostic: locating each one then costs `O(log n)`, not a scan
    // of the file (20,000 dangling bonds were quadratic).
    let lines = LineIndex::new(source);
    let mut errors = parsed.diagnostics.iter().filter(|d| d.is_error()).count();
    let mut total = parsed.diagnostics.len();
    // Only the first `MAX_DIAGNOSTICS_SHOWN` are located and rendered; the rest are counted.
    let mut diagnostics: Vec<DiagnosticReport> = parsed
        .diagnostics
        .iter()
        .take(MAX_DIAGNOSTICS_SHOWN)
        .map(|d| DiagnosticReport::of(d, file, source, &lines))
        .collect();
    // When the parser and checker already fill the report, the elaboration (whose diagnostics
    // would all be omitted) is skipped: its cost grows with the file, and its errors are mostly
    // the checker's again (an unknown name is `E020` and `B001`).
    let elaborate_too = diagnostics.len() < MAX_DIAGNOSTICS_SHOWN;
    if let Some(model) = parsed.model.as_ref().filter(|_| elaborate_too) {
        match plant_env(model) {
            Ok(env) => {
                let (_, elab) = elaborate(model, ParameterMode::Numeric, env);
                if cancelled() {
                    return None;
                }
                // One root cause, one error: an elaboration error where the parser or the
                // checker already reported one (an unknown name is `E020` there and `B001`
                // here) is left out, and so is every one of a model whose declarations did not
                // all parse (the elaboration sees only part of it).
                let reported: Vec<crate::lang::Span> = parsed
                    .diagnostics
                    .iter()
                    .filter(|d| d.is_error())
                    .map(|d| d.span)
                    .collect();
                let elab: Vec<_> = if model.broken.is_empty() {
                    elab.into_iter()
                        .filter(|e| {
                            !reported.iter().any(|r| {
                                r.start < e.span.end.max(e.span.start + 1)
                                    && e.span.start < r.end.max(r.start + 1)
                            })
                        })
                        .collect()
                } else {
                    Vec::new()
                };
                errors += elab.iter().filter(|d| d.is_error()).count();
                total += elab.len();
                // The checks of steps that need the elaboration (the statements' own, in
                // `model::statements`).
                for d in crate::model::statements::check_elaborated(model, &elab, source) {
                    errors += 1;
                    total += 1;
                    if diagnostics.len() < MAX_DIAGNOSTICS_SHOWN {
                        diagnostics.push(DiagnosticReport::of(&d, file, source, &lines));
                    }
                }
                let room = MAX_DIAGNOSTICS_SHOWN.saturating_sub(diagnostics.len());
                diagnostics.extend(
                    elab.iter()
                        .take(room)
                        .map(|d| elab_report(d, file, source, &lines)),
                );
            }
            Err(d) => {
                errors += 1;
                total += 1;
                if diagnostics.len() < MAX_DIAGNOSTICS_SHOWN {
                    diagnostics.push(d.report(file, source));
                }
            }
        }
    }
    let omitted = total - diagnostics.len();
    Some((
        parsed.model,
        CheckReport {
            file: file.to_string(),
            diagnostics,
            omitted,
            errors,
            warnings: total - errors,
        },
    ))
}

/// [`load_with`] in [`ParameterMode::Numeric`]: every parameter takes its exact value.
pub fn load(file: &str, source: &str) -> Result<Loaded, ModelError> {
    load_with(file, source, ParameterMode::Numeric)
}

/// Parses, checks and elaborates `source`; fails with every error, rendered and located, if
/// there is one.
///
/// ```
/// let err = cauer::model::load("m.bg", "cauer 1\nparam a = b\n").unwrap_err();
/// assert!(err.to_string().contains("m.bg:2:11"), "{err}");
/// ```
pub fn load_with(file: &str, source: &str, mode: ParameterMode) -> Result<Loaded, ModelError> {
    let (model, report) = check_parts(file, source);
    if report.errors > 0 {
        return Err(ModelError::Invalid {
            file: file.to_string(),
            errors: report.errors,
            rendered: {
                let shown = report.diagnostics.iter().filter(|d| d.is_error());
                render_diagnostics(shown.clone(), report.errors - shown.count())
            },
        });
    }
    let Some(model) = model else {
        return Err(ModelError::Unsupported(format!(
            "{file} is not a cauer model"
        )));
    };
    let env = plant_env(&model).map_err(|d| ModelError::Invalid {
        file: file.to_string(),
        errors: 1,
        rendered: d.report(file, source).rendered,
    })?;
    let (elab, diags) = elaborate(&model, mode, env);
    let lines = LineIndex::new(source);
    let warnings = diags
        .iter()
        .filter(|d| !d.is_error())
        .map(|d| elab_report(d, file, source, &lines))
        .collect();
    Ok(Loaded {
        file: file.to_string(),
        source: source.to_string(),
        lines,
        model,
        elab,
        warnings,
    })
}

/// A plant statement that could not be evaluated, located at the offending argument.
#[derive(Debug, Clone)]
pub struct PlantError {
    /// Where.
    pub span: crate::lang::Span,
    /// Why.
    pub message: String,
}

impl PlantError {
    fn report(&self, file: &str, source: &str) -> DiagnosticReport {
        let (line, column) = crate::lang::diagnostic::line_col(source, self.span.start);
        let rendered = crate::lang::diagnostic::render_at(
            &crate::lang::diagnostic::Snippet {
                severity: crate::lang::diagnostic::Severity::Error,
                code: "P001",
                message: &self.message,
                label: "",
                span: self.span,
                hint: None,
            },
            file,
            source,
        );
        DiagnosticReport {
            severity: "error",
            code: "P001".into(),
            message: self.message.clone(),
            line,
            column,
            hint: None,
            rendered,
            labels: Vec::new(),
            span: self.span,
            label: String::new(),
            related: None,
        }
    }
}

impl std::fmt::Display for PlantError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for PlantError {}

/// Evaluates the `plant` statements and binds their outputs (`stern.stiffness`) as exact
/// rationals (the `f64` the plant model computes, taken exactly). An argument that is not a
/// number, or that the plant model refuses (a zero speed), is an error located at it.
pub fn plant_env(model: &Model) -> Result<Env, PlantError> {
    // The parameters may call the filter prototypes (`param H = butterworth(n = 5, wc = 1)`).
    let mut env = Env::new().with_calls(super::prototypes::call);
    for plant in &model.plants {
        let mut args: Vec<(String, f64)> = Vec::new();
        for arg in &plant.args {
            let Some(name) = arg.name.as_ref().map(|n| n.name.clone()) else {
                return Err(PlantError {
                    span: arg.span,
                    message: format!("plant `{}`: arguments must be named", plant.name.name),
                });
            };
            let value = eval_expr(&arg.value, &Env::new())
                .ok()
                .and_then(|v| v.as_constant())
                .ok_or_else(|| PlantError {
                    span: arg.span,
                    message: format!(
                        "plant `{}`: argument `{name}` must be a number",
                        plant.name.name
                    ),
                })?;
            args.push((name, value.to_f64()));
        }
        let built =
            crate::plant::builtin(&plant.builtin.dotted(), &args).map_err(|e| PlantError {
                span: plant.span,
                message: format!("plant `{}`: {e}", plant.name.name),
            })?;
        for (attr, value) in built.attributes() {
            let exact = rational_from_f64(value).map_err(|e| PlantError {
                span: plant.span,
                message: format!("plant `{}`: output `{attr}`: {e}", plant.name.name),
            })?;
            env.bind(
                &format!("{}.{attr}", plant.name.name),
                SymRational::constant(exact),
            );
        }
    }
    Ok(env)
}
