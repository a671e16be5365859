//! The flagship: `cauer run examples/submarine_actuator.bg` end to end, against the report's
//! published numbers (each assertion cites its equation) and as a snapshot of its JSON at fixed
//! precision.

use cauer::number::Rational;
use serde_json::Value;
use std::process::Command;

fn run_flagship() -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(["run", "examples/submarine_actuator.bg", "--json", "--quiet"])
        .output()
        .expect("cauer runs");
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

fn comparison<'a>(doc: &'a Value, quantity: &str) -> &'a Value {
    doc["comparisons"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["quantity"] == quantity)
        .unwrap_or_else(|| panic!("no comparison named {quantity}"))
}

fn rel(doc: &Value, quantity: &str) -> f64 {
    comparison(doc, quantity)["relative_difference"]
        .as_f64()
        .unwrap()
        .abs()
}

fn step<'a>(doc: &'a Value, keyword: &str, nth: usize) -> &'a Value {
    doc["steps"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["keyword"] == keyword)
        .nth(nth)
        .unwrap_or_else(|| panic!("no step {keyword} #{nth}"))
}

/// Rounds every float in a JSON document to 4 significant digits so that the snapshot is stable.
fn rounded(v: &Value) -> Value {
    match v {
        Value::Number(n) if n.is_f64() => {
            let x = n.as_f64().unwrap();
            if x == 0.0 || !x.is_finite() {
                return v.clone();
            }
            let e = x.abs().log10().floor() as i32;
            let scale = 10f64.powi(3 - e);
            serde_json::json!((x * scale).round() / scale)
        }
        Value::Array(a) => Value::Array(a.iter().map(rounded).collect()),
        Value::Object(o) => Value::Object(
            o.iter()
                .filter(|(k, _)| k.as_str() != "file")
                .map(|(k, v)| (k.clone(), rounded(v)))
                .collect(),
        ),
        _ => v.clone(),
    }
}

#[test]
fn eq44_is_matched_to_its_printed_rounding() {
    let doc = run_flagship();
    for q in ["a4", "a3", "a2", "a1", "a0"] {
        let d = rel(&doc, &format!("Za {q}/b4"));
        assert!(d < 0.004, "eq. 44 {q}: {d}");
    }
    for q in ["b3", "b2", "b1", "b0"] {
        let d = rel(&doc, &format!("Za {q}/b4"));
        assert!(d < 0.004, "eq. 44 {q}: {d}");
    }
    // Eq. 33 with the parameters of errata R5.
    assert!(rel(&doc, "kh [N m/rad]") < 1e-6);
    let synth = &step(&doc, "synthesize", 0)["result"];
    assert_eq!(synth["meets_desired_exactly"], true);
    // The denominator of Za is exactly ((s + 3/5)(s + 5/6))^2 (docs/errata.md).
    assert_eq!(
        synth["value"]["den_exact"],
        serde_json::json!(["1", "43/15", "2749/900", "43/30", "1/4"])
    );
}

#[test]
fn za_and_zred_are_positive_real_with_certificates() {
    let doc = run_flagship();
    let za = &step(&doc, "check passivity", 0)["result"];
    assert_eq!(za["positive_real"], true);
    let zred = &step(&doc, "check passivity", 1)["result"];
    assert_eq!(zred["positive_real"], true);
    assert_eq!(
        step(&doc, "reduce", 0)["result"]["positive_real_exact"],
        true
    );
}

#[test]
fn eq45_passive_part_matches() {
    let doc = run_flagship();
    for q in ["b11", "k12", "b12"] {
        let d = rel(&doc, q);
        assert!(d < 0.005, "eq. 45 {q}: {d}");
    }
}

#[test]
fn reduction_matches_eq51_to_53_within_their_inconsistency() {
    let doc = run_flagship();
    // The report's Hankel singular values come from eq. 51, 2 % off eq. 44 (errata E1).
    for k in 1..=3 {
        let d = rel(&doc, &format!("Hankel singular value {k}"));
        assert!(d < 0.03, "HSV {k}: {d}");
    }
    for q in [
        "Zred numerator s^2",
        "Zred numerator s^1",
        "Zred numerator s^0",
        "Zred denominator s^1",
        "Zred denominator s^0",
    ] {
        let d = rel(&doc, q);
        assert!(d < 0.04, "eq. 53 {q}: {d}");
    }
    let r = &step(&doc, "reduce", 0)["result"];
    let bound = r["error_bound"].as_f64().unwrap();
    let achieved = r["hinf_error"].as_f64().unwrap();
    assert!(achieved <= bound * (1.0 + 1e-9), "{achieved} > {bound}");
}

#[test]
fn eq54_ladder_matches_in_both_mechanical_domains() {
    let doc = run_flagship();
    for domain in ["translational", "rotational"] {
        for q in ["b11", "k12", "b12", "m21", "b21"] {
            let d = rel(&doc, &format!("{q} ({domain})"));
            assert!(d < 0.04, "eq. 54 {q} {domain}: {d}");
        }
    }
}

#[test]
fn electrical_network_is_the_dual_scaled_by_kt_squared() {
    // errata E6: Z_e = R_a || (L + R_b + (C || R_c)), R_a = K_T^2/b11, L = K_T^2/k12.
    let doc = run_flagship();
    let elec = &step(&doc, "realize", 2)["result"];
    let elements = elec["elements"].as_array().unwrap();
    let kinds: Vec<&str> = elements
        .iter()
        .map(|e| e["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds.iter().filter(|k| **k == "R").count(), 3, "{kinds:?}");
    assert_eq!(kinds.iter().filter(|k| **k == "L").count(), 1);
    assert_eq!(kinds.iter().filter(|k| **k == "C").count(), 1);
    let mech = &step(&doc, "realize", 0)["result"];
    // The exact element values: the dual relations hold exactly, not only to rounding.
    let value = |doc: &Value, kind: &str| -> Rational {
        doc["elements"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["kind"] == kind)
            .unwrap()["exact"]
            .as_str()
            .unwrap()
            .parse()
            .unwrap()
    };
    let kt2: Rational = "10000".parse().unwrap();
    assert_eq!(value(elec, "L"), &kt2 / value(mech, "spring"));
    assert_eq!(value(elec, "C"), value(mech, "inerter") / &kt2);
}

#[test]
fn whole_run_snapshot() {
    let doc = run_flagship();
    let mut summary = serde_json::Map::new();
    summary.insert("comparisons".into(), rounded(&doc["comparisons"]));
    let steps: Vec<Value> = doc["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| serde_json::json!({"keyword": s["keyword"], "summary": s["summary"]}))
        .collect();
    summary.insert("steps".into(), Value::Array(steps));
    insta::assert_json_snapshot!("flagship_run", Value::Object(summary));
}
