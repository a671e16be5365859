//! The `compare` statement.

use crate::lang::ast::{Path, Step, StepKind};
use crate::lang::check::{hint_for, Checker};
use crate::lang::diagnostic::{closest, Diagnostic, DiagnosticKind};
use crate::number::{format_f64, Scalar};
use crate::published::{self, Subject};
use crate::synthesis::{self};

use crate::model::context::{Fail, Run, StepOut};
use crate::model::results::*;

fn compare(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    reference: &Path,
) -> Result<StepOut, Fail> {
    let key = match reference.parts.as_slice() {
        [head, key] if head.name == "report" => key.name.as_str(),
        _ => "",
    };
    let Some(r) = published::reference(key) else {
        return Err(Fail::checkable(
            reference.span,
            format!(
                "no published reference `{}`: the references are report.{}",
                reference.dotted(),
                published::keys().join(", report.")
            ),
        ));
    };
    let name = target.name.as_str();
    if let Some(step) = run.missing.get(name) {
        return Err(Fail {
            skipped: Some(*step),
            ..Fail::at(
                target.span,
                format!("`{name}` was not made: step {step} failed"),
            )
        });
    }
    let wrong = |what: &str| {
        Fail::at(
            target.span,
            format!(
                "`{name}` is not {what}, which {} ({}) compares with",
                r.key, r.equation
            ),
        )
    };
    let published: Vec<f64> = r.values.iter().map(|v| v.value()).collect();
    let mut ours: Vec<(String, f64, f64)> = Vec::new();
    match r.subject {
        Subject::Constant => {
            let v = run
                .loaded
                .elab
                .env
                .get(name)
                .and_then(|v| v.as_constant())
                .ok_or_else(|| wrong("a constant parameter"))?;
            ours.push((
                format!("{name} [{}]", r.values[0].unit),
                v.to_f64(),
                published[0],
            ));
        }
        Subject::Function => {
            let f = run.function(name, target.span)?;
            let (num, den) = (f.num().descending(), f.den().descending());
            let half = published.len() / 2;
            if num.len() != half || den.len() != published.len() - half {
                return Err(Fail::at(
                    target.span,
                    format!(
                        "`{name}` has degrees {}/{}, {} prints degrees {}/{}",
                        num.len().saturating_sub(1),
                        den.len().saturating_sub(1),
                        r.equation,
                        half.saturating_sub(1),
                        published.len() - half - 1
                    ),
                ));
            }
            // Both sides normalized by their leading denominator coefficient.
            let scale = den[0].to_f64();
            let pscale = published[half];
            for (k, c) in num.iter().chain(den.iter()).enumerate() {
                if k == half {
                    continue;
                }
                let per = if published[half] == 1.0 {
                    String::new()
                } else {
                    format!("/{}", r.values[half].quantity)
                };
                ours.push((
                    format!("{name} {}{per}", r.values[k].quantity),
                    c.to_f64() / scale,
                    published[k] / pscale,
                ));
            }
        }
        Subject::PassivePart => {
            let f = run.function(name, target.span)?;
            let split = synthesis::split_passive(&f)?;
            let found = passive_parameters(&split);
            for (k, v) in r.values.iter().enumerate() {
                let value = found
                    .iter()
                    .find(|(l, _)| *l == v.quantity)
                    .map(|(_, x)| *x)
                    .ok_or_else(|| {
                        wrong(
                            "a function whose passive part is a damper plus one spring-damper term",
                        )
                    })?;
                ours.push((v.quantity.to_string(), value, published[k]));
            }
        }
        Subject::HankelSingularValues => {
            let Some(StepResult::Reduction(red)) = run.results.get(name) else {
                return Err(wrong("the result of a reduce step"));
            };
            for (k, v) in r.values.iter().enumerate() {
                if let Some(h) = red.hsv.get(k) {
                    ours.push((v.quantity.to_string(), *h, published[k]));
                }
            }
        }
        Subject::Ladder => {
            let Some(StepResult::Realization(real)) = run.results.get(name) else {
                return Err(wrong("the network of a realize step"));
            };
            let values = ladder_values(&real.network).ok_or_else(|| {
                wrong("a mechanical ladder of three dampers, one spring and one inerter")
            })?;
            for (k, v) in r.values.iter().enumerate() {
                ours.push((
                    format!("{} ({})", v.quantity, real.domain),
                    values[k],
                    published[k],
                ));
            }
        }
    }
    let rows: Vec<ComparisonRow> = ours
        .into_iter()
        .map(|(quantity, ours, report)| ComparisonRow {
            quantity,
            equation: r.equation,
            ours,
            report,
            relative_difference: (ours - report) / report.abs().max(f64::MIN_POSITIVE),
            remark: r.remark,
        })
        .collect();
    let worst = rows
        .iter()
        .map(|c| c.relative_difference.abs())
        .fold(0.0, f64::max);
    let mut text = format!(
        "`{name}` against {} of the report ({}; printed to {} digits):\n",
        r.equation, r.remark, r.digits
    );
    for c in &rows {
        text.push_str(&format!(
            "  {}: cauer {}, report {} ({:+.2} %)\n",
            c.quantity,
            format_f64(c.ours, 5),
            format_f64(c.report, 5),
            100.0 * c.relative_difference
        ));
    }
    let errata = r
        .errata
        .iter()
        .filter_map(|id| published::erratum(id).map(|t| (*id, t)))
        .collect();
    Ok(StepOut {
        summary: format!(
            "compared `{name}` with the report, {} ({} value{}, largest difference {:.2} %)",
            r.equation,
            rows.len(),
            if rows.len() == 1 { "" } else { "s" },
            100.0 * worst
        ),
        text,
        result: StepResult::Comparison(Box::new(Comparison {
            target: name.to_string(),
            reference: r.key,
            rows,
            errata,
        })),
    })
}

/// The report's names for the passive part of eq. 45: a constant `b11` and one spring-damper
/// term `k12/(s + k12/b12)`.
fn passive_parameters(split: &synthesis::PassiveSplit) -> Vec<(&'static str, f64)> {
    let z = &split.passive;
    let (q, r) = z.polynomial_part();
    let mut out = Vec::new();
    if q.degree_or_zero() == 0 && !q.is_zero() {
        out.push(("b11", q.coeff(0).to_f64()));
    }
    // r = k/(s + a): k12 = k, b12 = k/a.
    if r.den().degree() == Some(1) && r.num().degree_or_zero() == 0 && !r.is_zero() {
        let k = r.num().coeff(0).to_f64();
        let a = r.den().coeff(0).to_f64();
        out.push(("k12", k));
        if a != 0.0 {
            out.push(("b12", k / a));
        }
    }
    out
}

/// The element values of a mechanical ladder of eq. 54 in the order `b11, b21, b12, k12, m21`:
/// the three dampers in order of size, the spring, the inerter.
fn ladder_values(network: &serde_json::Value) -> Option<[f64; 5]> {
    let elements = network.get("elements")?.as_array()?;
    let values = |kinds: &[&str]| -> Vec<f64> {
        let mut v: Vec<f64> = elements
            .iter()
            .filter(|e| e["kind"].as_str().is_some_and(|k| kinds.contains(&k)))
            .filter_map(|e| e["value"].as_f64())
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let dampers = values(&["damper", "rotary_damper"]);
    let springs = values(&["spring", "torsion_spring"]);
    let inerters = values(&["inerter", "rotary_inerter", "mass"]);
    if dampers.len() != 3 || springs.len() != 1 || inerters.len() != 1 {
        return None;
    }
    Some([dampers[0], dampers[1], dampers[2], springs[0], inerters[0]])
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Compare { target, reference } = &step.kind else {
        return Err(Fail::wrong_statement(step));
    };
    compare(run, target, reference)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Compare { target, reference } = &step.kind {
        cx.result_target(target, results);
        check_reference(cx, reference);
    }
}

pub(crate) fn check_reference(cx: &mut Checker<'_>, reference: &Path) {
    let parts: Vec<&str> = reference.parts.iter().map(|p| p.name.as_str()).collect();
    if let ["report", key] = parts.as_slice() {
        if crate::published::reference(key).is_some() {
            return;
        }
    }
    let written = reference.dotted();
    let key = parts.last().copied().unwrap_or("");
    let suggestion = closest(key, crate::published::keys()).map(|k| format!("report.{k}"));
    let keys: Vec<String> = crate::published::keys()
        .iter()
        .map(|k| format!("report.{k}"))
        .collect();
    cx.push(
        Diagnostic::new(
            DiagnosticKind::UnknownName {
                name: written,
                what: "published reference".into(),
                suggestion: suggestion.clone(),
            },
            reference.span,
        )
        .with_hint(
            hint_for(&suggestion)
                .unwrap_or_else(|| format!("the references are {}", keys.join(", "))),
        ),
    );
}
