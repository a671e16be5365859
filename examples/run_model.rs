//! Loads a `.bg` model, runs its steps and prints each realized network, with the library alone.
//!
//! `cargo run --release --example run_model -- examples/submarine_actuator.bg`

use cauer::model::{self, RunOptions, StepOutcome};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: run_model FILE.bg")?;
    let source = std::fs::read_to_string(&path)?;
    // Every error of the file, located, or the checked and elaborated model.
    let loaded = model::load(&path, &source)?;
    // No figures: the steps' results only.
    let report = model::run(&loaded, &RunOptions { figures: false });
    for step in &report.steps {
        match &step.outcome {
            StepOutcome::Done { summary, .. } => println!("[{}] {summary}", step.step),
            StepOutcome::Failed { diagnostic, .. } => eprint!("{}", diagnostic.rendered),
            StepOutcome::Skipped { reason, .. } => eprintln!("[{}] skipped: {reason}", step.step),
        }
    }
    for r in report.realizations() {
        let verified = &r.realization.verification;
        println!(
            "\n{} = {} network of `{}` ({verified:?}):",
            r.result, r.domain, r.target
        );
        for part in r.circuit.root.parts() {
            let (value, unit) = (
                cauer::number::rational_to_f64(&part.value),
                part.kind.unit(),
            );
            println!("  {} {}: {value} {unit}", part.kind.noun(), part.name);
        }
    }
    Ok(())
}
