//! The terminal rendering of a run (`report.md` and `report.html` are in `report`).

use super::results::{RunReport, StepOutcome, StepRecord};
use crate::number::format_f64;

/// The section of one step: its summary line and its text, or its failure.
pub fn render_step_text(step: &StepRecord) -> String {
    match &step.outcome {
        StepOutcome::Done { summary, text, .. } => {
            format!("## Step {}: {summary}\n\n{}\n", step.step, text.trim_end())
        }
        StepOutcome::Failed { diagnostic, .. } => format!(
            "## Step {}: FAILED (`{}`)\n\n{}\n",
            step.step,
            step.statement,
            diagnostic.rendered.trim_end()
        ),
        StepOutcome::Skipped { reason, .. } => format!(
            "## Step {}: skipped (`{}`)\n\n{reason}\n",
            step.step, step.statement
        ),
    }
}

fn comparison_table(r: &RunReport) -> String {
    let mut t = String::from("## Comparison with the report's published values\n\n");
    t.push_str("| quantity | equation | cauer | report | difference | remark |\n");
    t.push_str("|---|---|---|---|---|---|\n");
    for c in &r.comparisons {
        t.push_str(&format!(
            "| {} | {} | {} | {} | {:+.2} % | {} |\n",
            c.quantity,
            c.equation,
            format_f64(c.ours, 5),
            format_f64(c.report, 5),
            100.0 * c.relative_difference,
            c.remark
        ));
    }
    t.push('\n');
    t
}

/// The text report a terminal shows: a title, one section a step, and the comparison table.
pub fn render_text(r: &RunReport) -> String {
    let mut text = format!("# {}\n\n", r.model);
    for step in &r.steps {
        text.push_str(&render_step_text(step));
        text.push('\n');
    }
    if !r.comparisons.is_empty() {
        text.push_str(&comparison_table(r));
    }
    text
}
