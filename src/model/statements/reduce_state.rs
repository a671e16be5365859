//! The `reduce state of` statement.

use crate::lang::ast::*;
use crate::lang::ast::{Argument, Step, StepKind};
use crate::lang::builtins;
use crate::lang::check::{Checker, Item};
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::lang::units::Quantity;
use crate::model::derive;
use crate::number::format_f64;
use crate::poly::{FunctionData, Poly, RationalFunction};
use crate::reduction::{MeasureOptions, ReductionMethod};

use super::reduce::{reduce_fail, reduce_options};
use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

/// `reduce state of GRAPH to order N`: the bond graph's port state equations, reduced (MIMO).
fn reduce_state(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let opts = reduce_options(run, order, method, options)?;
    let loaded = run.loaded;
    let name = &target.name;
    let ports = derive::port_state_space(&loaded.model, &loaded.elab, name).map_err(|e| Fail {
        span: Some(target.span),
        ..Fail::from(e)
    })?;
    let report = crate::reduction::reduce_report(&ports.system, &opts, &MeasureOptions::default())
        .map_err(reduce_fail)?;
    let entry_errors = if report.kept_states == 0 {
        crate::reduction::entries::entry_errors(&ports.system, &report.reduced)
            .map_err(reduce_fail)?
    } else {
        None
    };
    let method_name = opts.method.description();
    let hinf = report.hinf_error;
    let verdict = match (&report.passivity, &report.passivity_not_tested) {
        (Some(v), _) if v.positive_real => format!("positive real ({})", v.why),
        (Some(v), _) => {
            // The witness: where G(jw) + G(jw)^H is least, or the pole that is not stable.
            let witness = if !v.stable {
                "a pole of the reduced model on or right of the imaginary axis".to_string()
            } else if v.min_eigenvalue < 0.0 {
                format!(
                    "G(jw) + G(jw)^H has the eigenvalue {} at w = {} rad/s",
                    format_f64(v.min_eigenvalue, 4),
                    if v.omega.is_finite() {
                        format_f64(v.omega, 6)
                    } else {
                        "inf".to_string()
                    }
                )
            } else {
                format!(
                    "D + D^T has the eigenvalue {}",
                    format_f64(v.feedthrough_min_eigenvalue, 4)
                )
            };
            format!("NOT positive real: {witness} ({})", v.why)
        }
        (None, Some(why)) => format!("not tested: {why}"),
        (None, None) => "not tested".to_string(),
    };
    let mut text = render_state_reduction(&ports, &report, method_name, result, &verdict);
    if let Some(errs) = &entry_errors {
        text.push_str(&render_entry_errors(&ports, errs));
    }
    let exact = bind_state_function(run, name, &ports, &report.reduced, result)?;
    if let Some(f) = &exact {
        let d = FunctionData::new(f);
        text.push_str(&format!(
            "{result}(s) = {} = ({}) / ({}) (the reduced model's transfer function, a function of s for later steps)\n",
            ports.outputs[0].clone() + " / " + &ports.inputs[0],
            d.num.iter().map(|c| format_f64(*c, 6)).collect::<Vec<_>>().join(", "),
            d.den.iter().map(|c| format_f64(*c, 6)).collect::<Vec<_>>().join(", ")
        ));
    }
    Ok(StepOut {
        summary: format!(
            "reduced the state equations of `{name}` ({} states, {} inputs) to order {} as `{result}` (bound {}, achieved {}; {})",
            ports.states.len(),
            ports.inputs.len(),
            report.order,
            format_f64(report.error_bound, 3),
            hinf.map_or("not measured".to_string(), |h| format_f64(h.value, 3)),
            match &report.passivity {
                Some(v) if v.positive_real => "positive real",
                Some(_) => "not positive real",
                None => "passivity not tested",
            }
        ),
        text,
        result: StepResult::StateReduction(Box::new(StateReductionResult {
            target: name.clone(),
            result: result.to_string(),
            method_name,
            states: ports.states,
            inputs: ports.inputs,
            outputs: ports.outputs,
            report,
            entry_errors,
            function: exact.as_ref().map(FunctionData::new),
            exact,
        })),
    })
}

/// Binds the transfer function of a one-input one-output reduced state model to `result`, as
/// a function of `s` for later steps (`plot bode`, `check passivity`, `realize`), with the unit
/// of its immittance: an admittance when the input is an effort (its output a flow), an
/// impedance when it is a flow. A multi-input model binds nothing.
fn bind_state_function(
    run: &mut Run<'_>,
    graph: &str,
    ports: &derive::PortStateSpace,
    reduced: &crate::reduction::StateSpace,
    result: &str,
) -> Result<Option<Rf>, Fail> {
    if reduced.inputs() != 1 || reduced.outputs() != 1 {
        return Ok(None);
    }
    let (num, den) = reduced.to_transfer_function().map_err(reduce_fail)?;
    let f = RationalFunction::new(Poly::from_descending(num), Poly::from_descending(den))?;
    let exact = Rf::from_f64_exact(&f)?;
    run.functions.insert(result.to_string(), exact.clone());
    run.from_float.insert(result.to_string(), true);
    if let Some(d) = run.model_domain(graph) {
        // The output of an effort input is the flow into the graph, and conversely.
        let q = if ports.outputs[0].starts_with('e') {
            Quantity::Impedance
        } else {
            Quantity::Admittance
        };
        run.units
            .insert(result.to_string(), q.unit_name(d).to_string());
    }
    Ok(Some(exact))
}

/// The text section of `reduce state of`.
fn render_state_reduction(
    ports: &derive::PortStateSpace,
    report: &crate::reduction::ReductionReport,
    method_name: &str,
    result: &str,
    verdict: &str,
) -> String {
    let list = |v: &[f64], digits: usize| {
        v.iter()
            .map(|x| format_f64(*x, digits))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut text = format!(
        "{method_name} of the state equations of `{}` ({} states) to order {} as `{result}` (f64)\n",
        ports.graph,
        ports.states.len(),
        report.order
    );
    text.push_str(&format!(
        "u = ({}); y = ({}) (each input with its power-conjugate output)\n",
        ports.inputs.join(", "),
        ports.outputs.join(", ")
    ));
    text.push_str(&format!(
        "Hankel singular values: [{}]\n",
        list(&report.hsv, 5)
    ));
    text.push_str(&format!(
        "a priori bound = {}",
        format_f64(report.error_bound, 5)
    ));
    match &report.hinf_error {
        Some(h) => text.push_str(&format!(
            "; achieved H-inf error = {} at w = {} rad/s (certified upper bound {})\n",
            format_f64(h.value, 5),
            format_f64(h.omega, 4),
            format_f64(h.upper, 5)
        )),
        None => text.push('\n'),
    }
    let r = &report.reduced;
    for (label, m) in [("A", &r.A), ("B", &r.B), ("C", &r.C), ("D", &r.D)] {
        text.push_str(&format!(
            "{label}_{result} ({} x {}):\n",
            m.nrows(),
            m.ncols()
        ));
        for i in 0..m.nrows() {
            let row: Vec<f64> = (0..m.ncols()).map(|j| m[(i, j)]).collect();
            text.push_str(&format!("  [{}]\n", list(&row, 6)));
        }
    }
    text.push_str(&format!("passivity of `{result}`: {verdict}\n"));
    text
}

/// The table of per-entry errors: each output against each input, absolute and relative to
/// the entry's own peak.
fn render_entry_errors(
    ports: &derive::PortStateSpace,
    errs: &[crate::reduction::entries::EntryError],
) -> String {
    let mut text = String::from(
        "error by entry (||G_ij - Gr_ij||_inf, and relative to the entry's own peak ||G_ij||_inf):\n",
    );
    for e in errs {
        let output = ports.outputs.get(e.output).map_or("?", String::as_str);
        let input = ports.inputs.get(e.input).map_or("?", String::as_str);
        let relative = match e.relative {
            Some(r) => format!(
                "{} % of {}",
                format_f64(100.0 * r, 3),
                format_f64(e.reference, 4)
            ),
            None => "the entry is zero".to_string(),
        };
        let at = match e.omega {
            Some(w) => format!("at w = {} rad/s", format_f64(w, 4)),
            None => "at w = inf".to_string(),
        };
        text.push_str(&format!(
            "  {output} / {input}: {} {at} ({relative})\n",
            format_f64(e.error, 4)
        ));
    }
    text
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Reduce {
        state: true,
        target,
        order,
        method,
        options,
        result,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    let result = super::reduce::result_name(target, *order, result);
    reduce_state(run, target, *order as usize, *method, options, &result)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    let StepKind::Reduce {
        state: true,
        target,
        options,
        result,
        ..
    } = &step.kind
    else {
        return;
    };
    let _ = results;
    match cx.item(&target.name) {
        Some(Item::Graph(g)) => {
            if let Some(r) = result {
                // The inputs of its state equations (`derive state of`): the sources and the
                // unknown elements.
                let inputs = g
                    .elements
                    .iter()
                    .filter(|e| {
                        matches!(
                            e.kind,
                            ElementKind::EffortSource
                                | ElementKind::FlowSource
                                | ElementKind::Unknown(_)
                        )
                    })
                    .count();
                cx.state_models
                    .insert(r.name.as_str(), (inputs, g.name.name.as_str()));
            }
        }
        Some(Item::Chain(_)) => {
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::WrongItemKind {
                        name: target.name.clone(),
                        expected: "a bond graph".into(),
                        found: "a chain".into(),
                    },
                    target.span,
                )
                .with_hint(
                    "`reduce state of` reduces the state equations of a bond graph; a chain \
                     has none",
                ),
            );
        }
        None => {
            let names: Vec<&str> = cx
                .model
                .bond_graphs
                .iter()
                .map(|g| g.name.name.as_str())
                .collect();
            cx.unknown_item(target, "bond graph", names, None);
        }
    }
    cx.step_options("reduce", builtins::REDUCE_OPTIONS, options);
}
