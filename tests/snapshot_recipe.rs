//! The snapshot recipe of `docs/library.md` ("Snapshot-testing your own networks"), run over
//! every example model: each realized network is snapshotted as text and as JSON, with the
//! recipe's code unchanged. The snapshots are `tests/snapshots/snapshot_recipe__*@EXAMPLE.snap`
//! (the example's name is the snapshot suffix, so that networks of the same name in two
//! examples do not share a file).

use cauer::emit::{self, Document, Format};
use cauer::model::{self, RunOptions};
use std::path::Path;

/// The recipe of `docs/library.md`, for the model `file`.
fn networks_of(file: &str) {
    let source = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap();
    let loaded = model::load(file, &source).unwrap_or_else(|e| panic!("{e}"));
    let report = model::run(&loaded, &RunOptions { figures: false });
    let failures: Vec<_> = report.failures().collect();
    assert!(failures.is_empty(), "steps that did not run: {failures:?}");
    let example = Path::new(file).file_stem().unwrap().to_str().unwrap();
    insta::with_settings!({ snapshot_suffix => example }, {
        for r in report.realizations() {
            let function = report.function(&r.target).unwrap();
            let doc = Document {
                name: &r.result,
                function: &function,
                realization: &r.realization,
                circuit: &r.circuit,
            };
            insta::assert_snapshot!(format!("{}_text", r.result), emit::render(&doc, Format::Text).unwrap());
            insta::assert_json_snapshot!(format!("{}_json", r.result), r.network);
        }
        // The doubly terminated ladders (`realize H two_port ...`): the text report and the
        // JSON document of each, as `cauer realize --two-port` prints them.
        for l in report.ladders() {
            insta::assert_snapshot!(format!("{}_ladder_text", l.result), l.text());
            insta::assert_json_snapshot!(format!("{}_ladder_json", l.result), l.ladder);
        }
    });
}

/// The examples this file runs; [`every_example_is_run`] keeps the list complete.
const EXAMPLES: &[&str] = &[
    "submarine_actuator",
    "suspension_strut",
    "butterworth_filter",
    "brune_biquadratic",
    "elliptic_filter",
    "vibration_isolator",
];

#[test]
fn submarine_actuator() {
    networks_of("examples/submarine_actuator.bg");
}

// The three models below realize a `param`: `RunReport::function` answers for parameters
// that are functions of `s` as it does for the results of steps.

#[test]
fn suspension_strut() {
    networks_of("examples/suspension_strut.bg");
}

#[test]
fn butterworth_filter() {
    networks_of("examples/butterworth_filter.bg");
}

#[test]
fn brune_biquadratic() {
    networks_of("examples/brune_biquadratic.bg");
}

#[test]
fn elliptic_filter() {
    networks_of("examples/elliptic_filter.bg");
}

#[test]
fn vibration_isolator() {
    networks_of("examples/vibration_isolator.bg");
}

#[test]
fn every_example_is_run() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bg"))
        .map(|p| p.file_stem().unwrap().to_str().unwrap().to_string())
        .collect();
    found.sort();
    let mut listed: Vec<String> = EXAMPLES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(
        found, listed,
        "every examples/*.bg needs a test function in this file"
    );
}
