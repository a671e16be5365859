//! The `expand` statement.

use crate::lang::ast::{Step, StepKind};
use crate::lang::check::Checker;
use crate::synthesis::{self};

use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

fn expand(name: &str, z: &Rf) -> Result<StepOut, Fail> {
    let split = synthesis::split_passive(z)?;
    let text = synthesis::render::split_text(&split);
    Ok(StepOut {
        summary: format!("partial fractions of `{name}` (exact) and its passive/active split"),
        text,
        result: StepResult::PartialFractions(Box::new(SplitResult {
            target: name.to_string(),
            split,
        })),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Expand { target } = &step.kind else {
        return Err(Fail::wrong_statement(step));
    };
    let z = run.function(&target.name, target.span)?;
    expand(&target.name, &z)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Expand { target } = &step.kind {
        cx.result_target(target, results);
    }
}
