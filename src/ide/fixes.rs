//! Fixes that need a run: the sign hint of a `synthesize` step.
//!
//! When the unknown a `synthesize` step solves for is not positive real but would be with the
//! response negated, the run warns with the line to write (a flow taken in the other direction:
//! `flow(body)` where the body's velocity is the flow leaving its port, `flow_out(body)`; see
//! `model::statements::synthesize`). The check cannot know it (it needs the numbers), so the
//! editor asks for it on demand: [`sign_fix`] runs the model's steps up to that one, without
//! figures, and turns the hint into an edit of the step's relation `RESPONSE = DESIRED`.

use super::Analysis;
use crate::lang::ast::StepKind;
use crate::lang::Span;
use crate::model::{RunOptions, StepOutcome, StepResult};
use serde::Serialize;

/// An edit a run suggests: replace the bytes of `span` with `replacement`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct RunFix {
    /// The bytes to replace (the relation `RESPONSE = DESIRED` of the step).
    pub span: Span,
    /// The text to write there.
    pub replacement: String,
    /// Why: the run's warning.
    pub message: String,
}

/// The sign fix of the `synthesize` step that overlaps the bytes `from..=to`, or `None` when
/// there is none (no such step, a model with errors, a step that fails, or an unknown that is
/// positive real as written). Runs the steps up to that one (without figures).
pub fn sign_fix(a: &Analysis, from: usize, to: usize) -> Option<RunFix> {
    let model = a.model.as_ref()?;
    if a.report.errors > 0 {
        return None;
    }
    let index = model.steps.iter().position(|s| {
        matches!(s.kind, StepKind::Synthesize { .. }) && s.span.start <= to && from <= s.span.end
    })?;
    if let Some(known) = a
        .sign_fixes
        .lock()
        .ok()
        .and_then(|m| m.get(&index).cloned())
    {
        return known;
    }
    let fix = run_sign_fix(a, index);
    if let Ok(mut known) = a.sign_fixes.lock() {
        known.insert(index, fix.clone());
    }
    fix
}

/// [`sign_fix`] of the step `index`, made by running the steps up to it.
fn run_sign_fix(a: &Analysis, index: usize) -> Option<RunFix> {
    let model = a.model.as_ref()?;
    let StepKind::Synthesize { lhs, rhs, .. } = &model.steps.get(index)?.kind else {
        return None;
    };
    let span = Span::new(lhs.span.start, rhs.span.end);
    let mut loaded = crate::model::load("model.bg", &a.source).ok()?;
    loaded.model.steps.truncate(index + 1);
    let report = crate::model::run(&loaded, &RunOptions { figures: false });
    let StepOutcome::Done {
        result: StepResult::Synthesis(r),
        ..
    } = &report.steps.get(index)?.outcome
    else {
        return None;
    };
    let hint = r.sign_hint.as_ref()?;
    // The hint ends with "write `RESPONSE = DESIRED`".
    let written = &hint[hint.rfind("write `")? + "write `".len()..];
    let replacement = written.strip_suffix('`')?.to_string();
    Some(RunFix {
        span,
        replacement,
        message: hint.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sign_hint_becomes_an_edit_of_the_relation() {
        let src = "cauer 1\nchain c domain translational {\n  shunt 1\n  series unknown Z\n}\n\
                   synthesize Z in c such that flow(port2)/flow(port1) = 1/(s + 1)\n";
        let a = Analysis::new("m.bg", src);
        let at = src.find("synthesize").unwrap();
        let fix = sign_fix(&a, at, at).expect("a sign fix");
        assert_eq!(
            &src[fix.span.start..fix.span.end],
            "flow(port2)/flow(port1) = 1/(s + 1)"
        );
        assert_eq!(fix.replacement, "flow_out(port2)/flow(port1) = 1/(s + 1)");
        // Written that way, the unknown is positive real: no fix.
        let fixed = src.replace("flow(port2)", "flow_out(port2)");
        let a = Analysis::new("m.bg", &fixed);
        assert_eq!(sign_fix(&a, at, at), None);
        // Away from the step, none either.
        assert_eq!(sign_fix(&a, 0, 3), None);
    }
}
