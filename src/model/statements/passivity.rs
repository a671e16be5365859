//! The `check passivity` statement.

use crate::lang::ast::{Step, StepKind};
use crate::lang::check::Checker;
use crate::poly::FunctionData;

use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

fn passivity(run: &mut Run<'_>, name: &str, z: &Rf) -> Result<StepOut, Fail> {
    crate::passivity::check_positivity_cost(z)?;
    let report = crate::passivity::is_positive_real(z);
    let from_float = run.from_float.get(name).copied().unwrap_or(false);
    let mut text = crate::passivity::render::report_text(z, &report);
    if let (false, Some(h)) = (report.positive_real, run.hints.get(name)) {
        text.push_str(&format!("hint: {h}\n"));
    }
    if from_float {
        text.push_str(
            "note: this function came from a floating-point computation; its f64 coefficients were tested exactly as the rationals they are\n",
        );
    }
    Ok(StepOut {
        summary: format!(
            "`{name}` is {}positive real (exact certificate)",
            if report.positive_real { "" } else { "NOT " }
        ),
        text,
        result: StepResult::Passivity(Box::new(PassivityResult {
            target: name.to_string(),
            function: FunctionData::new(z),
            positive_real: report.positive_real,
            from_float,
            report,
        })),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::CheckPassivity { target } = &step.kind else {
        return Err(Fail::wrong_statement(step));
    };
    let z = run.function(&target.name, target.span)?;
    passivity(run, &target.name, &z)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::CheckPassivity { target } = &step.kind {
        cx.result_target(target, results);
    }
}
