//! Realization round trips and snapshots: textbook LC, RC and RL functions in all four canonical
//! forms, a Brune and a Bott-Duffin example, and the report's flagship Zred (eq. 53) in every
//! domain, as text, SPICE and SVG; property tests that every method that succeeds on a function
//! built from a random network returns a network with exactly that impedance.

use cauer::emit::Format as FormatArg;

mod common;
use cauer::domain::{self, Domain, ElectricalMapping, Frame};
use cauer::number::{rat, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::{realize, same_function, Method, Network};
use common::{render, zred};
use proptest::prelude::*;

fn rfi(num: &[i64], den: &[i64]) -> RationalFunction<Rational> {
    RationalFunction::new(
        Poly::from_descending(num.iter().map(|&x| rat(x)).collect()),
        Poly::from_descending(den.iter().map(|&x| rat(x)).collect()),
    )
    .unwrap()
}

const ELECTRICAL: Domain = Domain::Electrical {
    mapping: ElectricalMapping::Impedance,
};

fn text(z: &RationalFunction<Rational>, m: Method, d: &Domain) -> String {
    render(z, m, d, FormatArg::Text, "Z").unwrap()
}

// LC: Z = (s^2 + 1)(s^2 + 3) / (s (s^2 + 2)); RC: Z = (s + 1)(s + 3) / (s (s + 2));
// RL: Z = s (s + 2) / ((s + 1)(s + 3)) (Van Valkenburg, ch. 5-6).
fn lc() -> RationalFunction<Rational> {
    rfi(&[1, 0, 4, 0, 3], &[1, 0, 2, 0])
}
fn rc() -> RationalFunction<Rational> {
    rfi(&[1, 4, 3], &[1, 2, 0])
}
fn rl() -> RationalFunction<Rational> {
    rfi(&[1, 2, 0], &[1, 4, 3])
}

#[test]
fn textbook_functions_in_all_four_canonical_forms() {
    for (name, z) in [("lc", lc()), ("rc", rc()), ("rl", rl())] {
        for m in [
            Method::Foster1,
            Method::Foster2,
            Method::Cauer1,
            Method::Cauer2,
        ] {
            let r = realize(&z, m).unwrap_or_else(|e| panic!("{name} {m}: {e}"));
            assert!(r.verification.is_exact(), "{name} {m}");
            assert!(
                same_function(&r.network.impedance().unwrap(), &z),
                "{name} {m}"
            );
            insta::assert_snapshot!(format!("{name}_{}", m.name()), text(&z, m, &ELECTRICAL));
        }
    }
}

#[test]
fn canonical_forms_have_the_textbook_element_values() {
    // Foster I of the LC function: L = 1, C = 2/3, tank L = 1/4 || C = 2.
    assert_eq!(
        realize(&lc(), Method::Foster1).unwrap().network.to_string(),
        "L(1) + C(2/3) + (L(1/4) || C(2))"
    );
    // Cauer I: L = 1, C = 1/2, L = 4, C = 1/6.
    assert_eq!(
        realize(&lc(), Method::Cauer1).unwrap().network.to_string(),
        "L(1) + (C(1/2) || (L(4) + C(1/6)))"
    );
    // Cauer II of the RC function: Z = 3/(2s) + 1/(4/3 + 1/(...)), the first element C = 2/3.
    let c2 = realize(&rc(), Method::Cauer2).unwrap().network;
    assert!(c2.to_string().starts_with("C(2/3)"), "{c2}");
    // Foster II of the RL function: Y = 1 + (1/2)/s ... as parallel R, L, series R-L.
    let f2 = realize(&rl(), Method::Foster2).unwrap().network;
    assert!(matches!(f2, Network::Parallel(_)), "{f2}");
}

#[test]
fn brune_and_bott_duffin_examples() {
    // Re Z(jw) = (w^2 - 2)^2 / |D(jw)|^2: a minimum function at w^2 = 2 (Van Valkenburg, ch. 9).
    let z = rfi(&[1, 1, 1], &[1, 1, 4]);
    assert!(realize(&z, Method::Ladder).is_err());
    let b = realize(&z, Method::Brune).unwrap();
    assert!(b.verification.is_exact());
    assert_eq!(b.network.brune_sections(), 1);
    insta::assert_snapshot!("brune_text", text(&z, Method::Brune, &ELECTRICAL));
    insta::assert_snapshot!(
        "brune_spice",
        render(&z, Method::Brune, &ELECTRICAL, FormatArg::Spice, "BRUNE").unwrap()
    );
    insta::assert_snapshot!(
        "brune_svg",
        render(&z, Method::Brune, &ELECTRICAL, FormatArg::Svg, "BRUNE").unwrap()
    );
    let d = realize(&z, Method::BottDuffin).unwrap();
    assert!(d.verification.is_exact());
    assert_eq!(d.network.brune_sections(), 0);
    assert_eq!(d.network.element_count(), 8);
    insta::assert_snapshot!(
        "bott_duffin_text",
        text(&z, Method::BottDuffin, &ELECTRICAL)
    );
    insta::assert_snapshot!(
        "bott_duffin_svg",
        render(
            &z,
            Method::BottDuffin,
            &ELECTRICAL,
            FormatArg::Svg,
            "BOTT_DUFFIN"
        )
        .unwrap()
    );
    // The transformerless network maps into a mechanical domain; Brune's does not.
    let tr = Domain::Translational {
        frame: Frame::Floating,
    };
    assert!(domain::map(&d.network, &tr).is_ok());
    assert!(domain::map(&b.network, &tr).is_err());
}

#[test]
fn brune_and_bott_duffin_with_an_irrational_minimum_are_verified_to_a_tolerance() {
    // Z = (s^2 + s + 1)/(s^2 + s + 3): Re Z(jw) has its minimum at an irrational w^2, so the
    // cycle runs on rounded numbers and is checked on a frequency grid.
    let z = rfi(&[1, 1, 1], &[1, 1, 3]);
    for m in [Method::Brune, Method::BottDuffin] {
        let r = realize(&z, m).unwrap_or_else(|e| panic!("{m}: {e}"));
        assert!(!r.verification.is_exact(), "{m}");
        let err = r.verification.error();
        assert!(err < 1e-9, "{m}: {err}");
        // The grid check is independent of the method's own: evaluate the network directly.
        let zf = z.map_f64();
        for w in [0.1, 0.9, 1.2247, 3.0, 40.0] {
            let s = num_complex::Complex64::new(0.0, w);
            let a = zf.eval_complex(s);
            let b = r.network.impedance_at(s);
            assert!((a - b).norm() / a.norm() < 1e-9, "{m} at w = {w}");
        }
    }
    // The minimum resistance comes first, then the cycle.
    assert_eq!(
        realize(&z, Method::Brune).unwrap().network.brune_sections(),
        1
    );
}

#[test]
fn flagship_in_every_domain() {
    let z = zred();
    let domains = [
        (
            "translational",
            Domain::Translational {
                frame: Frame::Floating,
            },
        ),
        ("rotational", Domain::Rotational),
        (
            "electrical_fv",
            Domain::Electrical {
                mapping: ElectricalMapping::ForceVoltage,
            },
        ),
        (
            "electrical_fc",
            Domain::Electrical {
                mapping: ElectricalMapping::Mobility,
            },
        ),
        (
            "electrical_kt100",
            Domain::Electrical {
                mapping: ElectricalMapping::Motor { kt: rat(100) },
            },
        ),
    ];
    for (name, d) in &domains {
        insta::assert_snapshot!(format!("flagship_{name}_text"), text(&z, Method::Ladder, d));
        insta::assert_snapshot!(
            format!("flagship_{name}_spice"),
            render(&z, Method::Ladder, d, FormatArg::Spice, "ZRED").unwrap()
        );
        insta::assert_snapshot!(
            format!("flagship_{name}_svg"),
            render(&z, Method::Ladder, d, FormatArg::Svg, "ZRED").unwrap()
        );
    }
    insta::assert_snapshot!(
        "flagship_translational_json",
        render(&z, Method::Ladder, &domains[0].1, FormatArg::Json, "ZRED").unwrap()
    );
    insta::assert_snapshot!(
        "flagship_rotational_bg",
        render(&z, Method::Ladder, &domains[1].1, FormatArg::Bg, "ZRED").unwrap()
    );
    insta::assert_snapshot!(
        "flagship_translational_dot",
        render(&z, Method::Ladder, &domains[0].1, FormatArg::Dot, "ZRED").unwrap()
    );
}

#[test]
fn flagship_eq54_and_the_corrected_eq58() {
    // Eq. 54: b11 = 1.70e5, k12 = 2.06e6, b12 = 4.36e6, m21 = 6.917e6, b21 = 1.932e6.
    let r = realize(&zred(), Method::Ladder).unwrap();
    let tr = domain::map(
        &r.network,
        &Domain::Translational {
            frame: Frame::Floating,
        },
    )
    .unwrap();
    let v: Vec<(String, f64)> = tr
        .root
        .parts()
        .iter()
        .map(|p| (p.name.clone(), cauer::number::rational_to_f64(&p.value)))
        .collect();
    let expect = [
        ("c1", 1.70e5),
        ("k1", 2.06e6),
        ("c2", 4.36e6),
        ("b1", 6.917e6),
        ("c3", 1.932e6),
    ];
    for ((n, x), (en, ex)) in v.iter().zip(expect) {
        assert_eq!(n, en);
        assert!((x - ex).abs() / ex < 0.005, "{n} = {x}, eq. 54 prints {ex}");
    }
    // errata E6: Z_e = R_a || (L + R_b + (C || R_c)) with R_a = K_T^2/b11, L = K_T^2/k12,
    // R_b = K_T^2/b12, C = m21/K_T^2, R_c = K_T^2/b21; the port shows K_T^2 / Zred.
    let kt = 100.0;
    let el = domain::map(
        &r.network,
        &Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt: rat(100) },
        },
    )
    .unwrap();
    let e: Vec<f64> = el
        .root
        .parts()
        .iter()
        .map(|p| cauer::number::rational_to_f64(&p.value))
        .collect();
    let m: Vec<f64> = v.iter().map(|x| x.1).collect();
    let want = [
        kt * kt / m[0],
        kt * kt / m[1],
        kt * kt / m[2],
        m[3] / (kt * kt),
        kt * kt / m[4],
    ];
    for (a, b) in e.iter().zip(want) {
        assert!((a - b).abs() / b < 1e-12, "{a} vs {b}");
    }
    let zf = zred().map_f64();
    for w in [0.01, 0.3, 1.0, 7.0, 100.0] {
        let s = num_complex::Complex64::new(0.0, w);
        let ze = el.port_impedance_at(s);
        let want = num_complex::Complex64::new(kt * kt, 0.0) / zf.eval_complex(s);
        assert!((ze - want).norm() / want.norm() < 1e-12, "w = {w}");
    }
}

#[test]
fn negative_elements_are_refused_with_the_step() {
    // Z = (s^2 - s + 1)/(s + 1) is not positive real.
    let z = rfi(&[1, -1, 1], &[1, 1]);
    for m in [Method::Cauer1, Method::Ladder] {
        let e = realize(&z, m).unwrap_err().to_string();
        assert!(
            e.contains("non-positive") || e.contains("not positive real"),
            "{m}: {e}"
        );
    }
    let e = realize(&z, Method::Cauer1).unwrap_err().to_string();
    assert!(e.contains("step"), "{e}");
}

/// A random network of up to `depth` levels over `kinds` (0 = R, 1 = L, 2 = C).
fn network(kinds: Vec<u8>, depth: u32) -> impl Strategy<Value = Network> {
    let leaf = (prop::sample::select(kinds), 1i64..6, 1i64..4).prop_map(|(k, n, d)| {
        let v = cauer::number::ratio(n, d);
        match k {
            0 => Network::r(v),
            1 => Network::l(v),
            _ => Network::c(v),
        }
    });
    leaf.prop_recursive(depth, 6, 3, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 2..=3).prop_map(Network::series),
            prop::collection::vec(inner, 2..=3).prop_map(Network::parallel),
        ]
    })
}

fn check_all_methods(net: &Network) {
    let z = net.impedance().unwrap();
    if z.is_zero() || z.num().degree().unwrap_or(0) > 6 || z.den().degree().unwrap_or(0) > 6 {
        return;
    }
    for m in Method::CONCRETE {
        if let Ok(r) = realize(&z, m) {
            assert!(r.network.is_passive(), "{m}: {}", r.network);
            if r.verification.is_exact() {
                assert!(
                    same_function(&r.network.impedance().unwrap(), &z),
                    "{m} of {net}: {}",
                    r.network
                );
            } else {
                // "Verified" never means more than the stated bound.
                assert!(
                    r.verification.error() <= cauer::realization::APPROXIMATE_TOLERANCE,
                    "{m} of {net}"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn lc_networks_round_trip(net in network(vec![1, 2], 2)) {
        check_all_methods(&net);
        // An LC function always has all four canonical forms.
        let z = net.impedance().unwrap();
        if z.num().degree().unwrap_or(0) <= 6 && z.den().degree().unwrap_or(0) <= 6 {
            for m in [Method::Cauer1, Method::Cauer2] {
                prop_assert!(realize(&z, m).is_ok(), "{} of {}", m, net);
            }
        }
    }

    #[test]
    fn rc_networks_round_trip(net in network(vec![0, 2], 2)) {
        check_all_methods(&net);
    }

    #[test]
    fn rlc_networks_round_trip(net in network(vec![0, 1, 2], 2)) {
        check_all_methods(&net);
        let z = net.impedance().unwrap();
        if z.num().degree().unwrap_or(0) <= 4 && z.den().degree().unwrap_or(0) <= 4 {
            // Every positive-real function built from a network has a Bott-Duffin realization.
            let r = realize(&z, Method::BottDuffin);
            prop_assert!(r.is_ok(), "bott-duffin of {}: {:?}", net, r.err());
        }
    }
}

#[test]
fn flagship_as_floating_input_is_verified_to_the_stated_tolerance() {
    // Eq. 53 as f64 coefficients: converted exactly, realized, and checked against the floats.
    let z = RationalFunction::new(
        Poly::from_descending(vec![1.702e5, 2.192e6, 6.498e5]),
        Poly::from_descending(vec![1.0, 0.7527, 0.4306]),
    )
    .unwrap();
    let r = cauer::realization::realize_f64(&z, Method::Ladder).unwrap();
    match r.verification {
        cauer::realization::Verification::WithinTolerance {
            relative_error,
            tolerance,
        } => {
            assert_eq!(tolerance, cauer::realization::FLOAT_INPUT_TOLERANCE);
            assert!(relative_error <= 1e-14, "{relative_error}");
        }
        v => panic!("{v:?}"),
    }
    assert_eq!(r.network.element_count(), 5);
}

#[test]
fn emitted_bond_graphs_read_back_without_diagnostics() {
    let z = zred();
    for d in [
        Domain::Translational {
            frame: Frame::Floating,
        },
        Domain::Rotational,
        Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt: rat(100) },
        },
    ] {
        let src = render(&z, Method::Ladder, &d, FormatArg::Bg, "zred").unwrap();
        let parsed = cauer::model::analyze(&src);
        assert!(parsed.model.is_some(), "{src}");
        let msgs: Vec<String> = parsed
            .diagnostics
            .iter()
            .map(|x| x.render("zred.bg", &src))
            .collect();
        assert!(msgs.is_empty(), "{src}\n{}", msgs.join("\n"));
    }
}
