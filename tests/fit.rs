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

#[test]
fn noiseless_simple_poles_are_recovered_to_1e_8() {
    // Poles -0.5, -30, -2 +- 15j, -0.8 +- 3j (benches/fit_vs_skrf.py writes the file).
    let text = include_str!("../benches/data/simple6.csv");
    let f = fit::fit_contents(
        "simple6.csv",
        text,
        &FitOptions {
            order: OrderChoice::Fixed(6),
            start: fit::StartingPoles::Mixed { real: 2, pairs: 2 },
            ..FitOptions::default()
        },
    )
    .unwrap();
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
    let f = fit::fit_contents(
        "ring_slot.s2p",
        text,
        &FitOptions {
            order: OrderChoice::Fixed(6),
            start: fit::StartingPoles::Mixed { real: 2, pairs: 2 },
            ..FitOptions::default()
        },
    )
    .unwrap();
    assert_eq!(f.model.ports, 2);
    assert_eq!(f.model.residues.len(), 4);
    assert_eq!(f.parameter, fit::Parameter::S);
    // scikit-rf reaches 1.27e-6 (absolute rms) on this case at this order.
    assert!(f.rms_abs_error < 1.27e-6, "{}", f.rms_abs_error);
    assert_eq!(f.passivity.test, "sampled");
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
