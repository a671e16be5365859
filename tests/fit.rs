//! Integration tests of `cauer fit` and of the fitting library on the example data.

use cauer::fit::{self, FitError, FitOptions, OrderChoice};
use std::process::{Command, Output};

fn cauer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("the cauer binary runs")
}

const CSV: &str = include_str!("../examples/fit_strut/strut.csv");
const Z1P: &str = include_str!("../examples/fit_strut/strut.z1p");

#[test]
fn csv_and_touchstone_give_the_same_fit() {
    let opts = FitOptions {
        order: OrderChoice::Fixed(1),
        ..FitOptions::default()
    };
    let a = fit::fit_contents("strut.csv", CSV, &opts).unwrap();
    let b = fit::fit_contents("strut.z1p", Z1P, &opts).unwrap();
    assert_eq!(b.parameter, fit::Parameter::Z);
    let (pa, pb) = (a.model.poles[0], b.model.poles[0]);
    assert!((pa - pb).norm() < 1e-9 * pa.norm(), "{pa} vs {pb}");
    // The true pole is -k/c2 = -13.33; 1 % noise moves it by a little.
    assert!((pa.re + 400.0 / 30.0).abs() < 0.03 * 13.33, "{pa}");
    // The noise is 1 %: the fit cannot be better than that, and should not be much worse.
    assert!(
        a.rms_error > 0.005 && a.rms_error < 0.015,
        "{}",
        a.rms_error
    );
}

#[test]
fn cli_fit_certifies_and_realizes_in_json() {
    let out = cauer(&[
        "fit",
        "examples/fit_strut/strut.csv",
        "--order",
        "1",
        "--passive",
        "--realize",
        "auto",
        "--domain",
        "translational",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["poles"].as_array().unwrap().len(), 1);
    assert_eq!(v["function"]["den"].as_array().unwrap().len(), 2);
    assert_eq!(v["passivity"]["positive_real"], true);
    assert_eq!(v["passivity"]["test"], "exact");
    assert!(v["rms_error"].as_f64().unwrap() < 0.02);
    assert!(v["max_error"].as_f64().unwrap() < 0.05);
    let kinds: Vec<&str> = v["network"]["elements"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["kind"].as_str().unwrap())
        .collect();
    assert!(
        kinds.contains(&"inerter") && kinds.contains(&"spring"),
        "{kinds:?}"
    );
    assert!(v["network_data_error"]["rms_error"].as_f64().unwrap() < 0.02);
}

#[test]
fn cli_reports_located_data_errors() {
    let dir = std::env::temp_dir().join(format!("cauer-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "w,re,im\n1,2,3\n1,2,3\n").unwrap();
    let out = cauer(&["fit", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 3, column 1"), "{err}");
    let s2p = dir.join("bad.s2p");
    std::fs::write(&s2p, "# Hz S RI\n1 1 0 1 0 1 0\n").unwrap();
    let out = cauer(&["fit", s2p.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("2-port holds 9 numbers") && err.contains("found 7"),
        "{err}"
    );
}

#[test]
fn order_too_high_is_named() {
    let e = fit::fit_contents(
        "strut.csv",
        CSV,
        &FitOptions {
            order: OrderChoice::Fixed(120),
            ..FitOptions::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            FitError::OrderTooHigh {
                order: 120,
                points: 100,
                ..
            }
        ),
        "{e}"
    );
}

/// A fit of order 6 from two real starting poles and two pairs (the cases the benchmarks compare
/// with scikit-rf).
fn fit_order6(name: &str, text: &str) -> fit::Fit {
    fit::fit_contents(
        name,
        text,
        &FitOptions {
            order: OrderChoice::Fixed(6),
            start: fit::StartingPoles::Mixed { real: 2, pairs: 2 },
            ..FitOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn noiseless_simple_poles_are_recovered_to_1e_8() {
    // Poles -0.5, -30, -2 +- 15j, -0.8 +- 3j (benches/fit_vs_skrf.py writes the file).
    let text = include_str!("../benches/data/simple6.csv");
    let f = fit_order6("simple6.csv", text);
    let truth = [
        num_complex::Complex64::new(-0.5, 0.0),
        num_complex::Complex64::new(-30.0, 0.0),
        num_complex::Complex64::new(-2.0, 15.0),
        num_complex::Complex64::new(-2.0, -15.0),
        num_complex::Complex64::new(-0.8, 3.0),
        num_complex::Complex64::new(-0.8, -3.0),
    ];
    for t in truth {
        let best = f
            .model
            .poles
            .iter()
            .map(|p| (p - t).norm() / t.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(best < 1e-8, "pole {t}: relative error {best:e}");
    }
    assert!(f.passivity.test == "exact");
}

#[test]
fn a_two_port_shares_its_poles() {
    let text = include_str!("../benches/data/ring_slot.s2p");
    let f = fit_order6("ring_slot.s2p", text);
    assert_eq!(f.model.ports, 2);
    assert_eq!(f.model.residues.len(), 4);
    assert_eq!(f.parameter, fit::Parameter::S);
    // scikit-rf reaches 1.27e-6 (absolute rms) on this case at this order.
    assert!(f.rms_abs_error < 1.27e-6, "{}", f.rms_abs_error);
    // The bounded-real Hamiltonian test decides an S model (||D|| < 1 here), and it is passive.
    assert_eq!(f.passivity.test, "hamiltonian");
    assert!(f.passivity.positive_real, "{:?}", f.passivity.reasons);
    assert!(f.function.is_none());
    let e = fit::realize_fit(
        &f,
        cauer::realization::Method::Auto,
        &cauer::domain::Domain::Rotational,
    )
    .unwrap_err();
    assert!(matches!(e, FitError::NotOnePort { ports: 2 }), "{e}");
}

mod properties {
    use cauer::fit::{self, FitOptions, FrequencyData, OrderChoice, Parameter};
    use num_complex::Complex64;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]

        /// Noiseless samples of an RC impedance `d + sum r_i / (s + p_i)` with well separated
        /// poles are fitted to round-off at the true order, and the fit is proven positive real.
        #[test]
        fn rc_impedances_are_recovered_and_certified(
            n in 1usize..4,
            base in 0.1f64..1.0,
            ratios in proptest::collection::vec(2.0f64..6.0, 3),
            residues in proptest::collection::vec(0.1f64..10.0, 3),
            d in 0.05f64..1.0,
        ) {
            let mut poles = vec![base];
            for r in ratios.iter().take(n - 1) {
                let last = *poles.last().unwrap();
                poles.push(last * r);
            }
            let omega = cauer::poly::logspace(base / 10.0, poles[n - 1] * 10.0, 150);
            let values: Vec<Complex64> = omega
                .iter()
                .map(|w| {
                    let s = Complex64::new(0.0, *w);
                    poles
                        .iter()
                        .zip(&residues)
                        .map(|(p, r)| *r / (s + *p))
                        .sum::<Complex64>()
                        + d
                })
                .collect();
            let mut data = FrequencyData::one_port(omega, values).unwrap();
            data.parameter = Parameter::Z;
            let f = fit::fit(
                &data,
                &FitOptions {
                    order: OrderChoice::Fixed(n),
                    start: fit::StartingPoles::Real,
                    asymptote: Some(fit::Asymptote::Proper),
                    ..FitOptions::default()
                },
            )
            .unwrap();
            prop_assert!(f.rms_error < 1e-8, "rms {}", f.rms_error);
            for p in &poles {
                let best = f
                    .model
                    .poles
                    .iter()
                    .map(|q| (q + *p).norm() / p)
                    .fold(f64::INFINITY, f64::min);
                prop_assert!(best < 1e-6, "pole -{p}: {best:e}");
            }
            prop_assert!(f.passivity.positive_real, "{:?}", f.passivity.reasons);
            prop_assert_eq!(f.passivity.test, "exact");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The `.bg` statement `fit NAME from "FILE" [order N | tol E] [passive] [as RESULT]`
// ---------------------------------------------------------------------------------------------

use cauer::model::{self, RunOptions, StepOutcome, StepResult};
use std::collections::BTreeMap;

fn files(entries: &[(&str, &str)]) -> BTreeMap<String, String> {
    entries
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn run_with(source: &str, data: &BTreeMap<String, String>) -> model::RunReport {
    let loaded = model::load("m.bg", source).unwrap_or_else(|e| panic!("{e}"));
    model::run_with(&loaded, &RunOptions { figures: true }, data)
}

fn codes(source: &str) -> Vec<(String, usize, usize)> {
    model::check("m.bg", source)
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .map(|d| (d.code.clone(), d.line, d.column))
        .collect()
}

#[test]
fn the_fit_statement_fits_certifies_and_realizes() {
    let source = "cauer 1\nfit strut from \"strut.csv\" tol 0.02 passive as Zs\n\
                  check passivity Zs\nrealize Zs domain translational as N\nplot bode Zs\n";
    let report = run_with(source, &files(&[("strut.csv", CSV)]));
    assert!(report.succeeded(), "{}", model::render_text(&report));
    let Some(StepResult::Fit(f)) = report.steps[0].result() else {
        panic!("not a fit result")
    };
    assert_eq!((f.data.as_str(), f.result.as_str()), ("strut", "Zs"));
    assert_eq!(f.fit.model.order(), 1);
    assert_eq!(f.fit.passivity.test, "exact");
    assert!(f.fit.passivity.positive_real);
    // The typed result serializes with the fields of `cauer fit --json`.
    let v = serde_json::to_value(&report.steps[0]).unwrap();
    for key in [
        "poles",
        "function",
        "rms_error",
        "max_error",
        "passivity",
        "enforcement",
    ] {
        assert!(v["result"].get(key).is_some(), "{key} missing: {v}");
    }
    assert_eq!(v["result"]["kind"], "fit");
    // The function later steps use is the fit's, exactly.
    let zs = report.function("Zs").unwrap();
    assert_eq!(zs.den().degree(), Some(1));
    // The network's element values are near the true strut's (c1 50, b 2, k 400, c2 30).
    let n = report.realization("N").unwrap();
    let mut values: Vec<f64> = n
        .circuit
        .root
        .parts()
        .iter()
        .map(|p| cauer::number::rational_to_f64(&p.value))
        .collect();
    values.sort_by(f64::total_cmp);
    let truth = [2.0, 30.0, 50.0, 400.0];
    for (v, t) in values.iter().zip(truth) {
        assert!((v - t).abs() < 0.03 * t, "{values:?}");
    }
    // `--out` gets the data-vs-fit figure and its CSV.
    let names: Vec<&str> = report.files.iter().map(|f| f.name.as_str()).collect();
    assert!(
        names.contains(&"fit_Zs.svg") && names.contains(&"fit_Zs.csv"),
        "{names:?}"
    );
    let csv = &report
        .files
        .iter()
        .find(|f| f.name == "fit_Zs.csv")
        .unwrap()
        .contents;
    assert!(csv.starts_with("w (rad/s),re ("), "{csv:.80}");
    assert_eq!(csv.lines().count(), 101);
}

#[test]
fn without_as_the_data_name_is_the_function() {
    let source = "cauer 1\nfit Z from \"z.z1p\" order 1\nexpand Z\n";
    let report = run_with(source, &files(&[("z.z1p", Z1P)]));
    assert!(report.succeeded(), "{}", model::render_text(&report));
}

#[test]
fn the_checker_validates_the_fit_options() {
    let cases = [
        ("fit d from \"d.csv\" order 3 tol 1e-3", "E055", 28),
        ("fit d from \"d.csv\" passive passive", "E055", 28),
        ("fit d from \"d.csv\" order 0", "E056", 20),
        ("fit d from \"d.csv\" order 201", "E056", 20),
        ("fit d from \"d.csv\" tol 2", "E056", 20),
        ("fit d from \"d.csv\" tol 0", "E056", 20),
        ("fit d from \"\"", "E056", 12),
        ("fit d from \"d.csv\" order 99999999999", "E053", 26),
        ("fit d from d.csv", "E001", 12),
        ("fit d \"d.csv\"", "E001", 7),
    ];
    for (statement, code, column) in cases {
        let source = format!("cauer 1\n{statement}\n");
        assert_eq!(
            codes(&source),
            vec![(code.to_string(), 2, column)],
            "{statement}"
        );
    }
    // A fit's names are declared like any other: twice is an error, and a later step needs the
    // result, not the data set's name, when `as` is given.
    assert_eq!(
        codes("cauer 1\nparam Z = 1/s\nfit Z from \"d.csv\"\n")[0].0,
        "E021"
    );
    assert_eq!(
        codes("cauer 1\nfit d from \"d.csv\" as Z\ncheck passivity d\n")[0],
        ("E022".to_string(), 3, 17)
    );
    assert!(codes("cauer 1\nfit d from \"d.csv\" as Z\ncheck passivity Z\n").is_empty());
}

/// The failed step's diagnostic: (line, column, message).
fn failure(report: &model::RunReport, step: usize) -> (usize, usize, String) {
    match &report.steps[step].outcome {
        StepOutcome::Failed {
            diagnostic,
            checkable,
        } => {
            assert!(!checkable, "{diagnostic:?}");
            (
                diagnostic.line,
                diagnostic.column,
                diagnostic.message.clone(),
            )
        }
        other => panic!("step {step} did not fail: {other:?}"),
    }
}

#[test]
fn data_errors_are_located_at_the_file_name_and_dependents_are_skipped() {
    let source = "cauer 1\n# a comment\nfit d from \"d.csv\" order 1 as Z\nrealize Z as N\n";
    // No file: located at the string, line 3, column 12.
    let report = run_with(source, &files(&[]));
    let (line, column, message) = failure(&report, 0);
    assert_eq!((line, column), (3, 12));
    assert!(
        message.contains("data file \"d.csv\" not found"),
        "{message}"
    );
    assert!(matches!(
        report.steps[1].outcome,
        StepOutcome::Skipped { depends_on: 1, .. }
    ));
    // No data source at all (`model::run`).
    let loaded = model::load("m.bg", source).unwrap();
    let report = model::run(&loaded, &RunOptions { figures: false });
    assert!(
        failure(&report, 0).2.contains("no data source"),
        "{}",
        failure(&report, 0).2
    );
    // Malformed data: the data file's own line and column are in the message.
    for (text, expect) in [
        (
            "w,re,im\n1,2,3\n2,x,3\n",
            "line 3, column 3: expected a number",
        ),
        (
            "w,re,im\n1,2,3\n1,2,3\n",
            "line 3, column 1: the frequency 1 does not increase",
        ),
        ("w,re,im\n1,2,3\n2,NaN,3\n", "`NaN` is not a finite number"),
        ("w,re,im\n-1,2,3\n", "the frequency -1 is not positive"),
        ("w,re,im\n1,2,3\n", "fewer than the"),
        ("", "the file holds no data"),
    ] {
        let report = run_with(source, &files(&[("d.csv", text)]));
        let (line, column, message) = failure(&report, 0);
        assert_eq!((line, column), (3, 12), "{message}");
        assert!(message.contains(expect), "{text:?}: {message}");
    }
    // A Touchstone file whose records do not match its port count.
    let report = run_with(
        "cauer 1\nfit d from \"d.s2p\"\n",
        &files(&[("d.s2p", "# Hz S RI\n1 1 0 2 0 3\n")]),
    );
    let message = failure(&report, 0).2;
    assert!(
        message.contains("a record of a 2-port holds 9 numbers"),
        "{message}"
    );
    // An order the data cannot determine, and a tolerance no order meets.
    let short: String = std::iter::once("w,re,im\n".to_string())
        .chain((1..=5).map(|k| format!("{k},{},1\n", 1.0 / k as f64)))
        .collect();
    let report = run_with(
        "cauer 1\nfit d from \"d.csv\" order 20\n",
        &files(&[("d.csv", &short)]),
    );
    let message = failure(&report, 0).2;
    assert!(
        message.contains("order 20 is too high for 5 frequencies"),
        "{message}"
    );
    let report = run_with(
        "cauer 1\nfit d from \"d.csv\" tol 1e-12\n",
        &files(&[("d.csv", CSV)]),
    );
    let message = failure(&report, 0).2;
    assert!(
        message.contains("reaches the tolerance") && message.contains("iterations at order"),
        "{message}"
    );
}

#[test]
fn a_two_port_fit_is_not_a_function() {
    // Z of a two-port with one shared pole.
    let mut text = String::from("w,re11,im11,re12,im12,re21,im21,re22,im22\n");
    for k in 0..40 {
        let w = 10f64.powf(-1.0 + 3.0 * k as f64 / 39.0);
        let z = num_complex::Complex64::new(1.0, 0.0) / num_complex::Complex64::new(1.0, w);
        let zs = [2.0 * z + 1.0, z, z, 3.0 * z + 1.0];
        text.push_str(&format!("{w:?}"));
        for v in zs {
            text.push_str(&format!(",{:?},{:?}", v.re, v.im));
        }
        text.push('\n');
    }
    let report = run_with(
        "cauer 1\nfit d from \"d.csv\" order 1\nrealize d as N\n",
        &files(&[("d.csv", &text)]),
    );
    assert!(matches!(report.steps[0].outcome, StepOutcome::Done { .. }));
    let (line, column, message) = failure(&report, 1);
    assert_eq!((line, column), (3, 9));
    assert!(message.contains("is a 2-port fit"), "{message}");
}

// ---------------------------------------------------------------------------------------------
// Passivity above the exact test's degree: the Hamiltonian test, bands, enforcement
// ---------------------------------------------------------------------------------------------

/// `1 + sum_k g_k 2 z w_k s / (s^2 + 2 z w_k s + w_k^2)` (parallel RLC branches in series with a
/// 1 ohm resistor) sampled at 800 frequencies from 0.3 to 3000 rad/s, as an impedance.
fn resonances(branches: &[(f64, f64)]) -> fit::FrequencyData {
    let zeta = 0.05;
    let omega = cauer::poly::logspace(0.3, 3000.0, 800);
    let values = omega
        .iter()
        .map(|w| {
            let s = num_complex::Complex64::new(0.0, *w);
            branches
                .iter()
                .map(|(g, wk)| *g * 2.0 * zeta * wk * s / (s * s + 2.0 * zeta * wk * s + wk * wk))
                .sum::<num_complex::Complex64>()
                + 1.0
        })
        .collect();
    let mut d = fit::FrequencyData::one_port(omega, values).unwrap();
    d.parameter = fit::Parameter::Z;
    d
}

fn spread(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| (1.0, 10f64.powf(3.0 * k as f64 / (n - 1) as f64)))
        .collect()
}

#[test]
fn above_degree_40_the_hamiltonian_test_decides() {
    // 22 resonances: degree 44, passive (Re Z >= 1).
    let data = resonances(&spread(22));
    let opts = FitOptions {
        order: OrderChoice::Fixed(44),
        ..FitOptions::default()
    };
    let f = fit::fit(&data, &opts).unwrap();
    assert!(f.rms_error < 1e-6, "{}", f.rms_error);
    assert_eq!(f.model.order(), 44);
    assert_eq!(f.passivity.test, "hamiltonian", "{:?}", f.passivity);
    assert!(f.passivity.positive_real, "{:?}", f.passivity.reasons);
    assert!(f.passivity.violations.is_empty());
    // The smallest eigenvalue of the Hermitian part is the resistor's 1, approached between
    // resonances and at the ends of the axis.
    assert!(f.passivity.min_eigenvalue > 0.99 && f.passivity.min_eigenvalue < 1.01);
}

#[test]
fn a_non_passive_fit_above_degree_40_gets_its_band_and_is_enforced_and_recertified() {
    // The same plus a branch of negative gain at 20 rad/s (between two positive ones):
    // Re Z < 0 near 20 rad/s. Degree 46.
    let mut branches = spread(22);
    branches.push((-3.0, 20.0));
    let data = resonances(&branches);
    let opts = FitOptions {
        order: OrderChoice::Fixed(46),
        enforce_passivity: true,
        ..FitOptions::default()
    };
    let f = fit::fit(&data, &opts).unwrap();
    let before = f.passivity_before.as_ref().expect("enforcement ran");
    assert_eq!(before.test, "hamiltonian");
    assert!(!before.positive_real);
    // One violation band, around 20 rad/s, with edges where Re Z crosses zero.
    assert_eq!(before.violations.len(), 1, "{:?}", before.violations);
    let band = &before.violations[0];
    assert!(
        band.omega_lo < 20.0
            && band.omega_hi > 20.0
            && band.omega_hi < 25.0
            && band.omega_lo > 16.0,
        "{band:?}"
    );
    assert!(band.worst < -0.5, "{band:?}");
    let z = |w: f64| f.model.eval(num_complex::Complex64::new(0.0, w))[0].re;
    // The enforced model is re-certified by the same test, and the enforcement's cost reported.
    assert_eq!(f.passivity.test, "hamiltonian");
    assert!(f.passivity.positive_real, "{:?}", f.passivity.reasons);
    let e = f.enforcement.as_ref().unwrap();
    assert!(e.passive && e.added_error > 0.0, "{e:?}");
    assert!(z(band.omega_worst) >= 0.0);
}

/// Writes a data file into the test's own temporary folder.
fn data_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fit_data");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn json_of(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

/// A Touchstone file with a 0 Hz sample (allowed by the format): accepted, and the fit's value
/// at w = 0 is reported against the sample. Z(s) = 2 + 10/(s + 5), so Z(0) = 4.
#[test]
fn a_dc_sample_is_fitted_and_reported() {
    let mut text = String::from("# Hz Z RI R 1\n");
    for f in [0.0, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0] {
        let s = num_complex::Complex64::new(0.0, 2.0 * std::f64::consts::PI * f);
        let z = 2.0 + 10.0 / (s + 5.0);
        text.push_str(&format!("{f} {:e} {:e}\n", z.re, z.im));
    }
    let path = data_file("dc.z1p", &text);
    let v = json_of(&cauer(&[
        "fit",
        path.to_str().unwrap(),
        "--order",
        "1",
        "--json",
    ]));
    let dc = &v["dc"];
    assert!(
        (dc["data"][0][0].as_f64().unwrap() - 4.0).abs() < 1e-12,
        "{dc}"
    );
    assert!(
        (dc["model"][0][0].as_f64().unwrap() - 4.0).abs() < 1e-8,
        "{dc}"
    );
    assert!(dc["relative_error"].as_f64().unwrap() < 1e-8, "{dc}");
    let out = cauer(&["fit", path.to_str().unwrap(), "--order", "1"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("at w = 0 (the DC sample)"), "{text}");
    // A zero frequency after the first is still an error at its line.
    let path = data_file("dc2.z1p", "# Hz Z RI R 1\n0 1 0\n0 1 0\n1 1 0\n");
    let out = cauer(&["fit", path.to_str().unwrap(), "--order", "1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 3"));
}

/// S-parameter data with one non-passive sample (|S21| = 1.318 at 4 GHz): the data's passivity
/// is reported before the fit, in GHz; `--parameter y` converts the Touchstone values.
#[test]
fn scattering_data_passivity_and_conversion() {
    let mut text =
        String::from("! a matched 50 ohm series resistor, one bad sample\n# GHz S RI R 50\n");
    for f in 1..=8 {
        let (s11, s21) = if f == 4 {
            (0.0, 1.318)
        } else {
            (1.0 / 3.0, 2.0 / 3.0)
        };
        text.push_str(&format!("{f} {s11:e} 0 {s21:e} 0 {s21:e} 0 {s11:e} 0\n"));
    }
    let path = data_file("bad.s2p", &text);
    let out = cauer(&["fit", path.to_str().unwrap(), "--order", "1"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("data: NOT passive at 1 of 8 samples") && stdout.contains("1.318 at 4 GHz"),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v = json_of(&cauer(&[
        "fit",
        path.to_str().unwrap(),
        "--order",
        "1",
        "--json",
    ]));
    let d = &v["data_passivity"];
    assert_eq!(d["passive"], false);
    assert!((d["min_eigenvalue"].as_f64().unwrap() - (1.0 - 1.318f64.powi(2))).abs() < 1e-12);
    assert_eq!(v["entry_errors"].as_array().unwrap().len(), 4);
    // The passive samples as Y: a series 50 ohm has Y = [[1, -1], [-1, 1]] / 50.
    let good: String = text
        .lines()
        .filter(|l| !l.starts_with("4 "))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = data_file("good.s2p", &good);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fit_data_y");
    std::fs::create_dir_all(&dir).unwrap();
    let v = json_of(&cauer(&[
        "fit",
        path.to_str().unwrap(),
        "--order",
        "1",
        "--parameter",
        "y",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert_eq!(v["parameter"], "y");
    let csv = std::fs::read_to_string(dir.join("fit.csv")).unwrap();
    let row: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    // w, then re, im, fit_re, fit_im for each entry.
    for (k, want) in [0.02, -0.02, -0.02, 0.02].into_iter().enumerate() {
        assert!((row[1 + 4 * k] - want).abs() < 1e-15, "{row:?}");
    }
    // S to Z does not exist for a series element: I - S is singular.
    let out = cauer(&[
        "fit",
        path.to_str().unwrap(),
        "--order",
        "1",
        "--parameter",
        "z",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("I - S"));
}

/// A tolerance no order meets: the trials are shown and `--tol` / `--order` suggested.
#[test]
fn a_failed_tolerance_search_shows_its_trials() {
    let path = data_file("strut.csv", CSV);
    let out = cauer(&[
        "fit",
        path.to_str().unwrap(),
        "--tol",
        "1e-9",
        "--max-order",
        "3",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("orders tried") && err.contains("1: ") && err.contains("3: "),
        "{err}"
    );
    assert!(err.contains("--tol") && err.contains("--order"), "{err}");
}
