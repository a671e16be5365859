//! The checker's guarantee, tested on mutants: whatever `cauer check` accepts, `run` fails only
//! for reasons that need the numbers (each with a run-time code of
//! `cauer::model::statements::RUN_CODES`), never for one the checker could have seen (`R099`), and
//! never by a panic.
//!
//! Each case takes one of the repository's models (the examples, the models of `tests/data/ok`)
//! and makes one mutation a user's typing could make: a line deleted or doubled, a name replaced
//! by another name of the file, a number replaced by another, a keyword of a step replaced by
//! another word of its kind. A mutant the checker refuses is fine; one it accepts is run. The
//! default is 256 cases (a few seconds); `PROPTEST_CASES=10000 cargo test --release --test
//! guarantee` is the long run. `simulate` steps are left out of the bases: they are minutes of
//! 6-DOF integration and their only input is a scenario name, which the checker resolves.

use cauer::model::{self, RunOptions, StepOutcome};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// The models mutated, as `(name, source)`.
fn bases() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for dir in ["examples", "tests/data/ok"] {
        let mut paths: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "bg"))
            .collect();
        paths.sort();
        for p in paths {
            let text = std::fs::read_to_string(&p).unwrap();
            let kept: String = text
                .lines()
                .filter(|l| !l.trim_start().starts_with("simulate"))
                .map(|l| format!("{l}\n"))
                .collect();
            out.push((p.display().to_string(), kept));
        }
    }
    out
}

/// Words a mutation puts in place of a name, a number or a keyword.
const NUMBERS: &[&str] = &["0", "-1", "1", "2.5", "1e400", "1e-400", "3/0", "0.1"];
const KEYWORDS: &[&str] = &[
    "foster1",
    "foster2",
    "cauer1",
    "cauer2",
    "ladder",
    "brune",
    "bott_duffin",
    "auto",
    "electrical",
    "translational",
    "rotational",
    "hydraulic",
    "bode",
    "nyquist",
    "step",
    "poles",
    "bondgraph",
    "tmatrix",
    "state",
    "causality",
    "port1",
    "port2",
    "flow",
    "effort",
    "flow_out",
    "natural",
];

/// The identifiers and numbers of `line` as byte ranges.
fn tokens(line: &str) -> Vec<(usize, usize, bool)> {
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'#' {
            break;
        }
        if b[i].is_ascii_alphabetic() || b[i] == b'_' {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            out.push((start, i, false));
        } else if b[i].is_ascii_digit() {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            out.push((start, i, true));
        } else {
            i += 1;
        }
    }
    out
}

/// One mutation of `source`, chosen by the three numbers.
fn mutate(source: &str, which: usize, pick: usize, word: usize) -> String {
    let lines: Vec<&str> = source.lines().collect();
    if lines.is_empty() {
        return source.to_string();
    }
    let k = pick % lines.len();
    let names: Vec<&str> = lines
        .iter()
        .flat_map(|l| {
            tokens(l)
                .into_iter()
                .filter(|t| !t.2)
                .map(move |(a, b, _)| &l[a..b])
        })
        .collect();
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    match which % 5 {
        0 => {
            out.remove(k);
        }
        1 => out.insert(k, lines[k].to_string()),
        kind => {
            let toks = tokens(lines[k]);
            let candidates: Vec<_> = toks
                .iter()
                .filter(|t| (kind == 3) == t.2)
                .copied()
                .collect();
            if let Some(&(a, b, _)) = candidates.get(word % candidates.len().max(1)) {
                let replacement = match kind {
                    2 if !names.is_empty() => names[word % names.len()],
                    3 => NUMBERS[word % NUMBERS.len()],
                    _ => KEYWORDS[word % KEYWORDS.len()],
                };
                out[k] = format!("{}{}{}", &lines[k][..a], replacement, &lines[k][b..]);
            }
        }
    }
    out.join("\n") + "\n"
}

#[test]
fn what_check_accepts_run_fails_only_for_numerical_reasons() {
    let bases = bases();
    assert!(bases.len() >= 8, "{} bases", bases.len());
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let accepted = std::cell::Cell::new(0usize);
    let result = runner.run(
        &(0..bases.len(), 0usize..5, 0usize..10_000, 0usize..10_000),
        |(base, which, pick, word)| {
            let (name, source) = &bases[base];
            let mutant = mutate(source, which, pick, word);
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                let Ok(loaded) = model::load(name, &mutant) else {
                    return Ok(());
                };
                accepted.set(accepted.get() + 1);
                let report = model::run(&loaded, &RunOptions { figures: false });
                for step in &report.steps {
                    if let StepOutcome::Failed {
                        diagnostic,
                        checkable,
                    } = &step.outcome
                    {
                        let known = model::statements::RUN_CODES
                            .iter()
                            .any(|c| c.code == diagnostic.code);
                        if *checkable || diagnostic.code == "R099" || !known {
                            return Err(format!(
                                "check accepted a mutant of {name} that fails at run time for a static reason:\n{}\n--- mutant ---\n{mutant}",
                                diagnostic.rendered
                            ));
                        }
                    }
                }
                Ok(())
            }));
            match outcome {
                Ok(Ok(())) => Ok(()),
                Ok(Err(why)) => Err(TestCaseError::fail(why)),
                Err(_) => Err(TestCaseError::fail(format!(
                    "panic on a mutant of {name}:\n{mutant}"
                ))),
            }
        },
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!(
        "{} of {cases} mutants passed check and were run",
        accepted.get()
    );
    // The test means something only if many mutants get past the checker.
    assert!(
        accepted.get() * 4 >= cases as usize,
        "only {} of {cases} mutants passed check",
        accepted.get()
    );
}

#[test]
fn the_mutations_change_the_source() {
    let (_, source) = &bases()[0];
    let changed = (0..50)
        .filter(|&k| mutate(source, k, k * 7, k * 13) != *source)
        .count();
    assert!(changed > 25, "{changed} of 50 mutations changed the source");
}
