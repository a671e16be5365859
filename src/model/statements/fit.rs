//! The `fit` step: `fit NAME from "FILE" [order N | tol E] [passive] [as RESULT]`.
//!
//! The step asks the run's [`DataSource`](crate::model::DataSource) for the file's text, reads
//! it by its extension (`.csv`, Touchstone `.s1p`, `.z1p`, ...), fits it by relaxed vector
//! fitting ([`crate::fit::fit`], `f64`), assesses its passivity (exactly for a one-port immittance
//! of modest degree, by the Hamiltonian test otherwise) and, with `passive`, enforces and
//! re-certifies it. A one-port's fitted function, taken exactly as the rationals its `f64`
//! coefficients are, is bound to `RESULT` (or `NAME`) for later steps such as `check passivity`,
//! `realize` and `plot`. Without `order` or `tol` the order is the lowest whose relative rms error
//! is at most `1e-3`.

use crate::fit::{self, Fit, FitOptions, OrderChoice};
use crate::lang::ast::{DataFile, FitOption, FitOptionKind, Ident};
use crate::lang::ast::{Step, StepKind};
use crate::lang::check::Checker;
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::model::context::{Fail, Run, StepOut};
use crate::model::results::StepResult;
use crate::number::format_f64;
use crate::poly::{FunctionData, RationalFunction};
use serde::Serialize;

/// The default error target of a `fit` step without `order` or `tol`.
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// The result of a `fit` step.
#[derive(Clone, Debug, Serialize)]
pub struct FitResult {
    /// The data set's name (`NAME`).
    pub data: String,
    /// The name bound to the fitted function (`RESULT`, or `NAME`).
    pub result: String,
    /// The data file as written in the model.
    pub file: String,
    /// The number of frequencies in the data.
    pub points: usize,
    /// The lowest and highest data frequency (rad/s).
    pub band: [f64; 2],
    /// The fit: `order`, `ports`, `parameter`, `poles` (`[re, im]`), `function` (`num`, `den`
    /// descending), `model` (poles and residues), `rms_error` and `max_error` (relative, over
    /// the data), `passivity` (`positive_real`, `test`: `exact`, `hamiltonian` or `sampled`,
    /// reasons and violation bands), `passivity_before` and `enforcement` (with the error it
    /// added) when `passive` enforced it.
    #[serde(flatten)]
    pub fit: Fit,
    /// The function later steps see: the fitted one-port's coefficients taken exactly.
    pub exact_function: Option<FunctionData>,
    /// The same, for Rust users.
    #[serde(skip)]
    pub exact: Option<RationalFunction<crate::number::Rational>>,
}

/// The fit options a statement's options mean.
pub(crate) fn options_of(options: &[FitOption]) -> Result<FitOptions, Fail> {
    let mut out = FitOptions {
        order: OrderChoice::Tolerance {
            tol: DEFAULT_TOLERANCE,
            max_order: fit::DEFAULT_MAX_ORDER,
        },
        ..FitOptions::default()
    };
    for o in options {
        match &o.kind {
            FitOptionKind::Order(n) => out.order = OrderChoice::Fixed(*n as usize),
            FitOptionKind::Tolerance(text) => {
                let tol = text
                    .parse::<f64>()
                    .ok()
                    .filter(|t| t.is_finite() && *t > 0.0 && *t < 1.0)
                    .ok_or_else(|| {
                        Fail::checkable(
                            o.span,
                            format!(
                                "the fit tolerance must be a positive number below 1, not `{text}`"
                            ),
                        )
                    })?;
                out.order = OrderChoice::Tolerance {
                    tol,
                    max_order: fit::DEFAULT_MAX_ORDER,
                };
            }
            FitOptionKind::Passive => out.enforce_passivity = true,
        }
    }
    Ok(out)
}

pub(super) fn fit_step(
    run: &mut Run<'_>,
    name: &Ident,
    file: &DataFile,
    options: &[FitOption],
    result: &str,
) -> Result<StepOut, Fail> {
    let opts = options_of(options)?;
    let text = run
        .data
        .read(&file.path)
        .map_err(|e| Fail::at(file.span, e.to_string()))?;
    let fitted = fit::fit_contents(&file.path, &text, &opts)
        .map_err(|e| Fail::at(file.span, format!("\"{}\": {e}", file.path)))?;
    let exact = match &fitted.function {
        Some(f) => Some(
            RationalFunction::from_f64_exact(f).map_err(|e| Fail::at(file.span, e.to_string()))?,
        ),
        None => None,
    };
    if let Some(f) = &exact {
        run.functions.insert(result.to_string(), f.clone());
        run.from_float.insert(result.to_string(), true);
    }
    let figure_name = format!("fit_{result}.svg");
    // The figure and its CSV in the unit of the result (N s/m for a mechanical impedance), else
    // in the data's default unit.
    let unit = match run.unit(result) {
        u if u == "1" => fit::figure::default_unit(fitted.parameter).to_string(),
        u => u,
    };
    run.figure(&figure_name, || {
        Ok(crate::model::figures::Rendered {
            svg: fit::figure::figure_in(&fitted, &unit).to_svg(),
            csv: fit::figure::csv_in(&fitted, &unit),
        })
    });
    let p = &fitted.passivity;
    let verdict = if p.positive_real {
        "passive"
    } else {
        "not passive"
    };
    let mut summary = format!(
        "fit `{result}` to \"{}\": order {}, relative rms error {} (max {}), {verdict} ({} test)",
        file.path,
        fitted.model.order(),
        format_f64(fitted.rms_error, 3),
        format_f64(fitted.max_error, 3),
        p.test
    );
    if let Some(e) = &fitted.enforcement {
        summary.push_str(&format!(
            ", enforced: error added {}",
            format_f64(e.added_error, 3)
        ));
    }
    let mut text = format!(
        "data `{}`: {} frequencies from {} to {} rad/s, {}\n",
        name.name,
        fitted.omega.len(),
        format_f64(fitted.omega.first().copied().unwrap_or(0.0), 4),
        format_f64(fitted.omega.last().copied().unwrap_or(0.0), 4),
        match fitted.parameter {
            fit::Parameter::Unknown => "an immittance (the file does not say which)".to_string(),
            p => format!("{p:?} parameters"),
        }
    );
    text.push_str(&fit::render_text(&fitted));
    let band = [
        fitted.omega.first().copied().unwrap_or(0.0),
        fitted.omega.last().copied().unwrap_or(0.0),
    ];
    Ok(StepOut {
        summary,
        text,
        result: StepResult::Fit(Box::new(FitResult {
            data: name.name.clone(),
            result: result.to_string(),
            file: file.path.clone(),
            points: fitted.omega.len(),
            band,
            exact_function: exact.as_ref().map(FunctionData::new),
            exact,
            fit: fitted,
        })),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Fit {
        name,
        file,
        options,
        result,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    let result = result.as_ref().unwrap_or(name).name.clone();
    fit_step(run, name, file, options, &result)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Fit { file, options, .. } = &step.kind {
        let _ = results;
        check_fit_options(cx, file, options);
    }
}

/// Checks a `fit` statement's file name and options: `order` and `tol` exclude each other,
/// no option is repeated, the order is between 1 and [`crate::limits::MAX_FIT_ORDER`], the
/// tolerance is a positive number below 1.
pub(crate) fn check_fit_options(cx: &mut Checker<'_>, file: &DataFile, options: &[FitOption]) {
    if file.path.trim().is_empty() {
        cx.push(
            Diagnostic::new(
                DiagnosticKind::InvalidValue {
                    what: "the data file".into(),
                    found: file.path.clone(),
                    expected: "a file name".into(),
                },
                file.span,
            )
            .with_hint(
                "write the data file's path relative to the model file, as in `from \"strut.csv\"`",
            ),
        );
    }
    let mut seen: Vec<&FitOption> = Vec::new();
    for option in options {
        let clash = seen.iter().find(|o| {
            o.kind.keyword() == option.kind.keyword()
                || matches!(
                    (&o.kind, &option.kind),
                    (FitOptionKind::Order(_), FitOptionKind::Tolerance(_))
                        | (FitOptionKind::Tolerance(_), FitOptionKind::Order(_))
                )
        });
        if let Some(first) = clash {
            let hint = if first.kind.keyword() == option.kind.keyword() {
                "remove one of them".to_string()
            } else {
                "give the number of poles (`order N`) or an error target (`tol E`), not both"
                    .to_string()
            };
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::ConflictingOption {
                        option: option.kind.keyword().into(),
                        with: first.kind.keyword().into(),
                        first: first.span,
                    },
                    option.span,
                )
                .with_hint(hint),
            );
            continue;
        }
        seen.push(option);
        match &option.kind {
            FitOptionKind::Order(n) => {
                if *n == 0 || *n as usize > crate::limits::MAX_FIT_ORDER {
                    cx.push(
                        Diagnostic::new(
                            DiagnosticKind::InvalidValue {
                                what: "the fit order".into(),
                                found: n.to_string(),
                                expected: format!(
                                    "between 1 and {} (`cauer::limits::MAX_FIT_ORDER`)",
                                    crate::limits::MAX_FIT_ORDER
                                ),
                            },
                            option.span,
                        )
                        .with_hint("the order is the number of poles of the fitted model"),
                    );
                }
            }
            FitOptionKind::Tolerance(text) => {
                // The literal is read as the runner reads it, the nearest `f64`.
                let ok = text
                    .parse::<f64>()
                    .is_ok_and(|t| t.is_finite() && t > 0.0 && t < 1.0);
                if !ok {
                    cx.push(
                        Diagnostic::new(
                            DiagnosticKind::InvalidValue {
                                what: "the fit tolerance".into(),
                                found: text.clone(),
                                expected: "a positive number below 1".into(),
                            },
                            option.span,
                        )
                        .with_hint(
                            "the tolerance is the relative rms error to reach, such as \
                             `tol 1e-3`",
                        ),
                    );
                }
            }
            FitOptionKind::Passive => {}
        }
    }
}
