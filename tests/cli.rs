//! Integration tests of the `cauer` binary: exit codes, stdout JSON, stderr diagnostics.

use std::process::{Command, Output};

fn cauer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("the cauer binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

#[test]
fn tf_normalizes_and_reports_in_json() {
    let out = cauer(&["tf", "(2*s^2 - 2)/(4*s + 4)", "--json", "--at", "1"]);
    let v = json(&out);
    assert_eq!(v["num_exact"], serde_json::json!(["1/2", "-1/2"]));
    assert_eq!(v["den_exact"], serde_json::json!(["1"]));
    assert_eq!(v["proper"], false);
    let value = &v["at"][0]["value"];
    assert_eq!(value[0].as_f64().unwrap(), -0.5);
    assert_eq!(value[1].as_f64().unwrap(), 0.5);
}

#[test]
fn tf_syntax_error_points_at_the_column() {
    let out = cauer(&["tf", "s^2 + * 3"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("<EXPR>:1:7"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn tf_unknown_name_is_an_error_not_a_panic() {
    let out = cauer(&["tf", "s + x"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown name `x`"));
}

#[test]
fn twoport_l_section_in_z_form() {
    let out = cauer(&[
        "twoport",
        "series(2*s)",
        "shunt(1/(3*s))",
        "--form",
        "z",
        "--at",
        "1",
        "--json",
    ]);
    let v = json(&out);
    let m = &v["at"][0]["matrix"];
    assert_eq!(m[0][0][1].as_f64().unwrap(), 5.0);
    assert_eq!(m[0][1][1].as_f64().unwrap(), 3.0);
    assert_eq!(v["reciprocal"], true);
}

#[test]
fn twoport_series_element_has_no_z_matrix() {
    let out = cauer(&["twoport", "series(2*s)", "--form", "z"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("Z matrix does not exist"), "{err}");
}

#[test]
fn usage_errors_exit_with_two() {
    let out = cauer(&["no-such-command"]);
    assert_eq!(out.status.code(), Some(2));
}
