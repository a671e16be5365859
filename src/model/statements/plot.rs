//! The `plot` statement.

use crate::figures::FrequencyOptions;
use crate::lang::ast::*;
use crate::lang::ast::{PlotKind, Span, Step, StepKind};
use crate::lang::builtins::{self};
use crate::lang::check::{Checker, Item};
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::model::figures;
use crate::number::format_f64;

use crate::model::context::{Fail, Run, StepOut};
use crate::model::results::*;

/// The frequency sweep and the step-response span a plot's options ask for
/// ([`builtins::PLOT_OPTIONS`]; the checker has checked them).
fn plot_options(
    options: &[crate::lang::ast::PlotClause],
) -> Result<(FrequencyOptions, Option<f64>), Fail> {
    let mut freq = FrequencyOptions::default();
    let (mut from, mut to) = (None, None);
    for o in options {
        let Some(spec) = builtins::plot_option(&o.word.name) else {
            return Err(Fail::checkable(
                o.word.span,
                format!("unknown plot option `{}`", o.word.name),
            ));
        };
        let v: f64 = o
            .value
            .parse()
            .map_err(|_| Fail::checkable(o.value_span, format!("`{}` is not a number", o.value)))?;
        match spec.id {
            builtins::PlotOption::From => from = Some(v),
            builtins::PlotOption::To => to = Some(v),
            builtins::PlotOption::Points => freq.points = v as usize,
        }
    }
    if let (Some(from), Some(to)) = (from, to) {
        freq.range = crate::figures::FrequencyRange::Fixed { from, to };
    }
    Ok((freq, to))
}

fn plot(
    run: &mut Run<'_>,
    kind: PlotKind,
    targets: &[crate::lang::ast::Ident],
    options: &[crate::lang::ast::PlotClause],
    span: Span,
) -> Result<StepOut, Fail> {
    if kind == PlotKind::BondGraph {
        let mut outs = Vec::new();
        for t in targets {
            outs.push(super::derive::causality_step(run, t, "bondgraph")?);
        }
        if outs.len() == 1 {
            return Ok(outs.remove(0));
        }
        let text = outs
            .iter()
            .map(|o| o.text.as_str())
            .collect::<Vec<_>>()
            .join("\n");
        let summary = outs
            .iter()
            .map(|o| o.summary.as_str())
            .collect::<Vec<_>>()
            .join("; ");
        let last = outs
            .pop()
            .ok_or_else(|| Fail::at(span, "no bond graph to draw"))?;
        return Ok(StepOut {
            summary,
            text,
            result: last.result,
        });
    }
    let (freq, span_s) = plot_options(options)?;
    let mut curves = Vec::new();
    for t in targets {
        let f = run.function(&t.name, t.span)?;
        curves.push(run.curve(&t.name, &t.name, &f));
    }
    let names: Vec<String> = targets.iter().map(|t| t.name.clone()).collect();
    let list = names.join(", ");
    let sweep = format!(
        "f64 sweep, {} points, {}",
        freq.points,
        match freq.range {
            crate::figures::FrequencyRange::Auto =>
                "over the decades of the poles and zeros".to_string(),
            crate::figures::FrequencyRange::Fixed { from, to } => format!(
                "from {} to {} rad/s",
                format_f64(from, 6),
                format_f64(to, 6)
            ),
        }
    );
    let (prefix, what): (&'static str, (&str, String)) = match kind {
        PlotKind::Bode => ("bode", ("Bode plot", sweep)),
        PlotKind::Nyquist => (
            "nyquist",
            (
                "Nyquist diagram",
                format!("{sweep}, and the mirror for w < 0"),
            ),
        ),
        PlotKind::PoleZero => ("poles", ("pole-zero map", "f64 roots".into())),
        PlotKind::Step => (
            "step",
            (
                "step response",
                format!(
                    "f64, companion form, Dormand-Prince 5(4), {}",
                    match span_s {
                        Some(t) => format!("0 to {} s", format_f64(t, 6)),
                        None => "over eight time constants of the slowest pole".into(),
                    }
                ),
            ),
        ),
        PlotKind::BondGraph => return Err(Fail::at(span, "a bond graph is drawn above")),
    };
    // The step response is computed even without figures: an improper function fails here.
    let figure = match kind {
        PlotKind::Bode => figures::bode(&format!("Bode plot of {list}"), &curves, &freq),
        PlotKind::Nyquist => {
            figures::nyquist(&format!("Nyquist diagram of {list}"), &curves, &freq)
        }
        PlotKind::PoleZero => figures::pole_zero(&format!("Poles and zeros of {list}"), &curves),
        PlotKind::Step => figures::step(&format!("Step response of {list}"), &curves, span_s),
        PlotKind::BondGraph => return Err(Fail::at(span, "a bond graph is drawn above")),
    }
    .map_err(|e| Fail::at(span, e.to_string()))?;
    let stems: Vec<String> = targets.iter().map(|t| t.stem()).collect();
    let file = format!("{prefix}_{}.svg", stems.join("_"));
    run.figure(&file, || Ok(figure));
    Ok(StepOut {
        summary: format!("{} of {list} ({})", what.0, what.1),
        text: format!("written as {file} with --out\n"),
        result: StepResult::Plot(Box::new(PlotResult {
            kind: prefix,
            functions: names,
            file,
        })),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Plot {
        kind,
        targets,
        options,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    plot(run, *kind, targets, options, step.span)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    let StepKind::Plot {
        kind,
        targets,
        options,
    } = &step.kind
    else {
        return;
    };
    if *kind == PlotKind::BondGraph {
        for t in targets {
            match cx.item(&t.name) {
                Some(Item::Graph(_)) => {}
                Some(Item::Chain(_)) => cx.push(
                    Diagnostic::new(
                        DiagnosticKind::WrongItemKind {
                            name: t.name.clone(),
                            expected: "a bond graph".into(),
                            found: "a chain".into(),
                        },
                        t.span,
                    )
                    .with_hint("`plot bondgraph` draws a bond graph"),
                ),
                None => {
                    let names = cx.model_names();
                    cx.unknown_item(t, "bond graph", names, None);
                }
            }
        }
    } else {
        for t in targets {
            cx.result_target(t, results);
        }
    }
    check_plot_options(cx, *kind, options);
}

/// Checks the options of a plot against [`builtins::PLOT_OPTIONS`]: each applies to the
/// kind, is given once, has a positive finite value (`points` an integer from 2 to
/// [`crate::limits::MAX_FREQUENCY_POINTS`]), and a frequency range has both ends, `from` below `to`.
pub(crate) fn check_plot_options(cx: &mut Checker<'_>, kind: PlotKind, options: &[PlotClause]) {
    let bad = |option: &PlotClause, reason: String| {
        Diagnostic::new(
            DiagnosticKind::BadPlotOption {
                option: option.word.name.clone(),
                reason,
            },
            option.word.span.to(option.value_span),
        )
    };
    let mut seen: std::collections::HashMap<builtins::PlotOption, &PlotClause> =
        std::collections::HashMap::new();
    for o in options {
        let Some(spec) = builtins::plot_option(&o.word.name) else {
            continue;
        };
        if !spec.kinds.contains(&kind.word()) {
            let d = bad(
                o,
                format!("`plot {}` takes no `{}`", kind.word(), spec.name),
            )
            .with_hint(format!(
                "`{}` applies to `plot {}`",
                spec.name,
                spec.kinds.join("`, `plot ")
            ));
            cx.push(d);
            continue;
        }
        if seen.insert(spec.id, o).is_some() {
            cx.push(bad(o, "given twice".into()));
            continue;
        }
        let value: Option<f64> = o.value.parse().ok().filter(|v: &f64| v.is_finite());
        let ok = match (spec.id, value) {
            (builtins::PlotOption::Points, Some(v)) => {
                v.fract() == 0.0 && (2.0..=crate::limits::MAX_FREQUENCY_POINTS as f64).contains(&v)
            }
            (_, Some(v)) => v > 0.0,
            (_, None) => false,
        };
        if !ok {
            let want = match spec.id {
                builtins::PlotOption::Points => {
                    format!(
                        "an integer from 2 to {}",
                        crate::limits::MAX_FREQUENCY_POINTS
                    )
                }
                _ => format!("a positive number ({})", spec.unit),
            };
            cx.push(bad(o, format!("`{}` is not {want}", o.value)));
            seen.remove(&spec.id);
        }
    }
    let from = seen.get(&builtins::PlotOption::From).copied();
    let to = seen.get(&builtins::PlotOption::To).copied();
    if matches!(kind, PlotKind::Bode | PlotKind::Nyquist) {
        match (from, to) {
            (Some(f), None) | (None, Some(f)) => cx.push(
                bad(f, "a frequency range needs both `from` and `to`".into())
                    .with_hint("write `from LOW to HIGH` in rad/s"),
            ),
            (Some(f), Some(t)) => {
                let (a, b): (f64, f64) = (
                    f.value.parse().unwrap_or(0.0),
                    t.value.parse().unwrap_or(0.0),
                );
                if a >= b {
                    cx.push(bad(
                        t,
                        format!("`to {}` is not above `from {}`", t.value, f.value),
                    ));
                }
            }
            (None, None) => {}
        }
    }
    if let Some(t) = to.filter(|_| kind == PlotKind::Step) {
        let v: f64 = t.value.parse().unwrap_or(0.0);
        if v > crate::limits::MAX_STEP_HORIZON {
            cx.push(bad(
                t,
                format!(
                    "the time span is at most {} s",
                    crate::limits::MAX_STEP_HORIZON
                ),
            ));
        }
    }
}
