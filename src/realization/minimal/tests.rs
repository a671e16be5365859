//! Tests of the minimal search on networks built with known values: the search must find a
//! network with at most as many elements, verified.

use super::*;
use crate::number::{rat, ratio, Rational};
use crate::poly::{Poly, RationalFunction};
use crate::realization::ElementKind::{Capacitance as C, Inductance as L, Resistance as R};

type Rf = RationalFunction<Rational>;

fn leaf(k: crate::realization::ElementKind) -> Topology {
    Topology::Leaf(k)
}

/// The impedance of `t` with the values `v`, in lowest terms.
fn impedance(t: &Topology, v: &[Rational]) -> Rf {
    let (n, d) = t.pair(v);
    RationalFunction::new(n, d).unwrap()
}

fn search(z: &Rf) -> MinimalReport {
    minimal(z, &MinimalOptions::default()).unwrap()
}

fn assert_verified(r: &MinimalReport) {
    for a in &r.alternatives {
        assert!(
            a.check.kind == "exact" || a.check.relative_error <= TOLERANCE,
            "{a:?}"
        );
        assert!(a.values.iter().all(|v| v.value > 0.0), "{a:?}");
    }
}

#[test]
fn three_elements_exactly_with_a_proof() {
    let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    let z = RationalFunction::new(p(&[1, 1, 1]), p(&[1, 0, 1])).unwrap();
    let r = search(&z);
    assert_eq!(r.best().elements, 3);
    assert_eq!(r.best().topology, "R1 + (L1 || C1)");
    assert_eq!(r.best().check.kind, "exact");
    assert_eq!(r.minimality.status, "proven");
    assert!(!r.cut_short);
}

#[test]
fn a_four_element_series_parallel_network_is_found() {
    // R1 + (L1 || (R2 + C1)) with R1 = 1, L1 = 2, R2 = 3, C1 = 1/2.
    let t = Topology::Series(vec![
        leaf(R),
        Topology::Parallel(vec![leaf(L), Topology::Series(vec![leaf(R), leaf(C)])]),
    ]);
    let z = impedance(&t, &[rat(1), rat(2), rat(3), ratio(1, 2)]);
    let r = search(&z);
    assert!(r.best().elements <= 4, "{:?}", r.best());
    assert_verified(&r);
    assert!(r.alternatives.iter().any(|a| a.check.kind == "exact"));
}

#[test]
fn a_five_element_bridge_is_found() {
    // A bridge of R, L, C, R, R arms (Chen et al. 2017 consider such five-element bridges).
    let t = Topology::Bridge(Box::new([leaf(R), leaf(L), leaf(C), leaf(R), leaf(R)]));
    let z = impedance(&t, &[rat(1), rat(2), ratio(1, 3), rat(2), rat(1)]);
    let r = search(&z);
    assert!(r.best().elements <= 5, "{:?}", r.best());
    assert_verified(&r);
}

#[test]
fn not_positive_real_is_refused_with_the_reason() {
    let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    let z = RationalFunction::new(p(&[1, -1]), p(&[1, 1])).unwrap();
    let e = minimal(&z, &MinimalOptions::default()).unwrap_err();
    assert!(matches!(e, MinimalError::NotPositiveReal { .. }), "{e}");
    assert!(e.to_string().contains("not positive real"), "{e}");
}

#[test]
fn a_degree_above_the_size_finds_nothing_by_name() {
    let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    // (s + 1)^3 / (s + 2)^3 has degree 3: no network of two elements.
    let z = RationalFunction::new(p(&[1, 3, 3, 1]), p(&[1, 6, 12, 8])).unwrap();
    let opts = MinimalOptions {
        max_elements: 2,
        ..MinimalOptions::default()
    };
    let e = minimal(&z, &opts).unwrap_err();
    assert!(matches!(e, MinimalError::NothingFound { .. }), "{e}");
    assert!(e.to_string().contains("canonical form"), "{e}");
}

#[test]
fn the_realization_form_returns_a_verified_network() {
    let t = Topology::Series(vec![
        leaf(R),
        Topology::Parallel(vec![leaf(L), Topology::Series(vec![leaf(R), leaf(C)])]),
    ]);
    let z = impedance(&t, &[rat(1), rat(2), rat(3), ratio(1, 2)]);
    let real = crate::realization::realize(&z, crate::realization::Method::Minimal).unwrap();
    assert!(real.network.element_count() <= 4);
    let (n, d) = real.network.impedance_pair().unwrap();
    assert!(crate::realization::coefficient_error(z.num(), z.den(), &n, &d) <= TOLERANCE);
}

/// The flagship's `Zred` (the `f64` coefficients of `cauer run examples/submarine_actuator.bg`,
/// as stored for the benchmarks), read exactly.
pub(crate) fn zred() -> Rf {
    let text = include_str!("../../../benches/data/flagship_zred.txt");
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let mut poly = || {
        Poly::from_descending(
            lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|x| crate::number::rational_from_f64(x.parse().unwrap()).unwrap())
                .collect(),
        )
    };
    let n = poly();
    let d = poly();
    RationalFunction::new(n, d).unwrap()
}

#[test]
fn the_flagship_zred() {
    let t0 = std::time::Instant::now();
    let sizes: Vec<usize> = catalogue::catalogue().iter().map(Vec::len).collect();
    eprintln!("catalogue {sizes:?} {:.3} s", t0.elapsed().as_secs_f64());
    let t0 = std::time::Instant::now();
    let r = search(&zred());
    eprintln!("{:.3} s", t0.elapsed().as_secs_f64());
    for a in &r.alternatives {
        eprintln!(
            "{} elements {} inerters {} spread {:.3} {:?} {:?} {:?}",
            a.topology,
            a.elements,
            a.inerters,
            a.spread,
            a.values.iter().map(|v| v.value).collect::<Vec<_>>(),
            a.family,
            a.check
        );
    }
    eprintln!("{:?}\n{:?}", r.minimality, r.sizes);
    assert_verified(&r);
}

#[test]
fn the_flagship_has_five_element_realizations_with_one_inerter() {
    let r = search(&zred());
    assert_eq!(r.best().elements, 5);
    assert_eq!(r.best().inerters, 1);
    // Eq. 54's ladder, b11 + 1/(s/k12 + 1/b12 + 1/(m21 s + b21)), is among them.
    assert!(
        r.alternatives
            .iter()
            .any(|a| a.topology == "R1 + (R2 || C1 || (R3 + L1))"),
        "{:?}",
        r.alternatives
            .iter()
            .map(|a| &a.topology)
            .collect::<Vec<_>>()
    );
    assert!(r.alternatives.iter().all(|a| a.elements == 5));
    assert!(r.alternatives.iter().any(|a| a.bridge));
    assert_verified(&r);
}

#[test]
fn a_bicubic_five_element_network_is_found() {
    let t = Topology::Series(vec![
        leaf(R),
        Topology::Parallel(vec![
            leaf(C),
            Topology::Series(vec![leaf(L), Topology::Parallel(vec![leaf(R), leaf(C)])]),
        ]),
    ]);
    let z = impedance(&t, &[rat(1), ratio(1, 2), rat(2), rat(3), ratio(1, 3)]);
    assert_eq!(z.den().degree_or_zero().max(z.num().degree_or_zero()), 3);
    let t0 = std::time::Instant::now();
    let r = search(&z);
    eprintln!(
        "bicubic: {:.3} s, {:?}",
        t0.elapsed().as_secs_f64(),
        r.sizes
    );
    assert!(r.best().elements <= 5, "{:?}", r.best());
    assert!(r.alternatives.iter().any(|a| a.check.kind == "exact"));
    assert_verified(&r);
}

#[test]
fn every_size_up_to_six_for_the_flagship() {
    let opts = MinimalOptions {
        all_sizes: true,
        ..MinimalOptions::default()
    };
    let _ = catalogue::catalogue();
    let t0 = std::time::Instant::now();
    let r = minimal(&zred(), &opts).unwrap();
    eprintln!(
        "all sizes to 6: {:.3} s, cost {}, {} alternatives, {:?}",
        t0.elapsed().as_secs_f64(),
        r.cost,
        r.alternatives.len(),
        r.sizes
    );
    assert!(!r.cut_short);
    assert_eq!(r.sizes.len(), 6);
    assert_eq!(r.best().elements, 5);
    assert!(r.alternatives.iter().any(|a| a.elements == 6));
    // Six elements for a function of four independent coefficient ratios: families appear.
    assert_verified(&r);
}

#[test]
fn the_preference_changes_the_order() {
    let r = minimal(
        &zred(),
        &MinimalOptions {
            prefer: Prefer::Spread,
            ..MinimalOptions::default()
        },
    )
    .unwrap();
    let s: Vec<f64> = r.alternatives.iter().map(|a| a.spread).collect();
    assert!(s.windows(2).all(|w| w[0] <= w[1]), "{s:?}");
}

/// `docs/minimal.md` is the introduction below plus [`catalogue::markdown`];
/// `CAUER_BLESS_DOCS=1` rewrites it.
#[test]
fn the_catalogue_document_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/minimal.md");
    let text = format!("{}{}", DOC_INTRO, catalogue::markdown());
    if std::env::var_os("CAUER_BLESS_DOCS").is_some() {
        std::fs::write(path, &text).unwrap();
    }
    let current = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        current == text,
        "docs/minimal.md is stale: run `CAUER_BLESS_DOCS=1 cargo test --lib realization::minimal`"
    );
}

const DOC_INTRO: &str = include_str!("doc_intro.md");

/// The flagship's `Zred` has no realization with fewer than five elements: the four-element
/// topologies that pass the exact tests are refuted by exact elimination (the numerical solver
/// alone could only say "not proven").
#[test]
fn fewer_than_five_elements_are_proven_impossible_for_zred() {
    let r = search(&zred());
    assert_eq!(r.best().elements, 5);
    let m = &r.minimality;
    assert_eq!(m.status, "proven", "{}\n{:?}", m.statement, m.unrefuted);
    assert!(m.unrefuted.is_empty());
    assert!(!m.refuted.is_empty(), "{m:?}");
    assert!(m.refuted.iter().all(|p| p.elements < 5));
    assert!(
        m.statement
            .starts_with("no network with fewer than 5 elements realizes this function"),
        "{}",
        m.statement
    );
    let text = report_text(&r);
    assert!(text.contains("impossible: "), "{text}");
}

/// A three-element function is proven minimal at three, and a four-element one whose smaller
/// candidates pass the exact tests gets its proof from the elimination.
#[test]
fn small_functions_are_proven_minimal() {
    let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    let z = RationalFunction::new(p(&[2, 3, 1]), p(&[2, 1])).unwrap();
    // (2 s^2 + 3 s + 1) / (2 s + 1) = s + 1: two elements, a proof at two.
    let r = search(&z);
    assert_eq!(r.best().elements, 2);
    assert_eq!(r.minimality.status, "proven");
    // R1 + (L1 || C1): three elements, proven.
    let z = RationalFunction::new(p(&[1, 1, 1]), p(&[1, 0, 1])).unwrap();
    let r = search(&z);
    assert_eq!(r.best().elements, 3);
    assert_eq!(r.minimality.status, "proven");
    assert!(r.minimality.unrefuted.is_empty());
}
