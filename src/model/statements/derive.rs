//! The `derive tmatrix|state|causality` statement.

use crate::bondgraph::elaborate::{elaborate, ParameterMode};
use crate::lang::ast::{Derivation, Step, StepKind};
use crate::lang::check::{Checker, Item};
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::model::derive;

use crate::model::context::{Fail, Run, StepOut};
use crate::model::results::*;

fn derive_step(
    run: &mut Run<'_>,
    derivation: Derivation,
    target: &crate::lang::ast::Ident,
    form: Option<crate::twoport::Form>,
) -> Result<StepOut, Fail> {
    let loaded = run.loaded;
    // The whole `source()` chain goes into the message (`Fail::from`), at the target's span.
    let located = |e: crate::model::ModelError| Fail {
        span: Some(target.span),
        ..Fail::from(e)
    };
    match derivation {
        Derivation::TransmissionMatrix => {
            let form = form.unwrap_or(crate::twoport::Form::Abcd);
            let which = if loaded.model.chain(&target.name).is_some() {
                derive::Target::Chain(target.name.clone())
            } else {
                derive::Target::Graph(target.name.clone())
            };
            // The symbolic matrix keeps the parameter names (eq. 41-42 as printed).
            let env = crate::model::plant_env(&loaded.model)?;
            let (sym_elab, _) = elaborate(&loaded.model, ParameterMode::Symbolic, env);
            let r = derive::tmatrix(&loaded.model, &sym_elab, Some(which), true, form, &[])
                .map_err(located)?;
            let text = format!(
                "{}\nLaTeX:\n{}",
                derive::render_tmatrix(&r, false),
                derive::render_tmatrix(&r, true)
            );
            Ok(StepOut {
                summary: format!("{} of `{}` (symbolic, exact)", r.form.title(), target.name),
                text,
                result: StepResult::TransmissionMatrix(Box::new(r)),
            })
        }
        Derivation::StateSpace => {
            let r = derive::state(
                &loaded.model,
                &loaded.elab,
                Some(&target.name),
                false,
                false,
                None,
            )
            .map_err(located)?;
            Ok(StepOut {
                summary: format!("state equations of `{}` (exact)", target.name),
                text: derive::render_state(&r, false),
                result: StepResult::StateEquations(Box::new(r)),
            })
        }
        Derivation::Causality => causality_step(run, target, "causality"),
    }
}

/// The causal assignment of a bond graph (SCAP), printed as text and drawn (SVG and TikZ) with
/// figures: `derive causality` (files `causality_NAME.*`) and `plot bondgraph`
/// (`bondgraph_NAME.*`).
pub(super) fn causality_step(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    prefix: &str,
) -> Result<StepOut, Fail> {
    use crate::emit::bond_graph;
    let graph = run.loaded.elab.graph(&target.name).ok_or_else(|| {
        Fail::checkable(
            target.span,
            format!("no bond graph named `{}`", target.name),
        )
    })?;
    let causality = crate::bondgraph::causality::assign_causality(graph);
    let assignment = bond_graph::causal_assignment(graph, &causality);
    let text = bond_graph::causality_text(&assignment);
    if run.options.figures {
        let domains = run
            .loaded
            .model
            .bond_graphs
            .iter()
            .find(|g| g.name.name == target.name)
            .map(bond_graph::node_domains)
            .unwrap_or_default();
        let drawing = bond_graph::layout_in_domains(graph, &causality, &domains);
        let stem = format!("{prefix}_{}", target.name);
        run.file(format!("{stem}.svg"), || bond_graph::svg(&drawing));
        run.file(format!("{stem}.tex"), || bond_graph::tikz(&drawing));
    }
    let storage = assignment.storage.len();
    let integral = assignment.storage.iter().filter(|s| s.integral).count();
    Ok(StepOut {
        summary: format!(
            "causal assignment of `{}`: {} bonds, {integral} of {storage} storage elements in integral causality, {} warning(s)",
            target.name,
            assignment.bonds.len(),
            assignment.warnings.len()
        ),
        text,
        result: StepResult::Causality(Box::new(assignment)),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Derive {
        derivation,
        target,
        form,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    derive_step(run, *derivation, target, *form)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    let StepKind::Derive {
        derivation, target, ..
    } = &step.kind
    else {
        return;
    };
    let _ = results;
    match cx.item(&target.name) {
        Some(Item::Chain(_)) if *derivation != Derivation::TransmissionMatrix => {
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
                    "state equations and causality come from a bond graph; \
                     a chain gives `derive tmatrix`",
                ),
            );
        }
        Some(Item::Graph(g))
            if *derivation == Derivation::TransmissionMatrix && g.ports.len() != 2 =>
        {
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::WrongItemKind {
                        name: target.name.clone(),
                        expected: "a two-port bond graph".into(),
                        found: format!("a bond graph with {} port(s)", g.ports.len()),
                    },
                    target.span,
                )
                .with_hint(
                    "a transmission matrix relates two ports: mark them in the graph with \
                     `port p1 = BOND` and `port p2 = BOND`",
                ),
            );
        }
        Some(_) => {}
        None => {
            let names = cx.model_names();
            cx.unknown_item(target, "bond graph or chain", names, None);
        }
    }
}

/// A step that needs the state equations of a bond graph (`derive state of`, `reduce state of`)
/// whose causal assignment leaves a storage element in derivative causality cannot run. That is
/// structural, so it is an error of the check at the step, not a failure of the run. The
/// causality is the elaboration's, hence this check runs after it (`check_elaborated`).
pub(crate) fn check_state_causality(
    model: &crate::lang::ast::Model,
    step: &Step,
    elab: &[crate::bondgraph::elaborate::ElabDiagnostic],
    source: &str,
) -> Option<Diagnostic> {
    let target = match &step.kind {
        StepKind::Derive {
            derivation: Derivation::StateSpace,
            target,
            ..
        }
        | StepKind::Reduce {
            state: true,
            target,
            ..
        } => target,
        _ => return None,
    };
    let g = model.bond_graph(&target.name)?;
    let derivative: Vec<String> = elab
        .iter()
        .filter(|e| {
            matches!(&e.kind, crate::bondgraph::elaborate::ElabKind::Causality(m) if m.contains("derivative causality"))
                && g.span.start <= e.span.start
                && e.span.end <= g.span.end
        })
        .map(|e| format!("`{}`", source.get(e.span.start..e.span.end).unwrap_or("")))
        .collect();
    if derivative.is_empty() {
        return None;
    }
    Some(
        Diagnostic::new(
            DiagnosticKind::WrongItemKind {
                name: target.name.clone(),
                expected: "a bond graph with state equations".into(),
                found: format!(
                    "a bond graph whose storage element(s) {} are in derivative causality",
                    derivative.join(", ")
                ),
            },
            target.span,
        )
        .with_hint(
            "state equations need every storage element in integral causality; two inertias joined rigidly (through a 1-junction or a transformer) are one: merge them into one `I` with the inertia reflected through the ratio, or put a compliance (a `C` shaft) between them",
        ),
    )
}
