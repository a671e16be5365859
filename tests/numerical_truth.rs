//! Numerical truth of the realizations: Foster forms exact for close critical frequencies, wide
//! spreads, high degrees, rational and irrational poles; "verified" only within the stated bound;
//! Bott-Duffin and Brune on minimum functions of degree 6 and 8 built by Gewertz's construction.

use cauer::methods::Named;
use cauer::number::{rat, ratio, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::{
    gewertz::gewertz, realize, same_function, Exactness, Method, Network, RealizationError,
    Verification, APPROXIMATE_TOLERANCE,
};
use num_traits::One;

type P = Poly<Rational>;
type Rf = RationalFunction<Rational>;

fn lin(a: Rational) -> P {
    P::from_ascending(vec![a, Rational::one()])
}

fn product(roots: &[Rational]) -> P {
    roots.iter().fold(P::one(), |acc, a| acc * lin(a.clone()))
}

/// `prod (s + z_i) / prod (s + p_i)`.
fn zp(zeros: &[Rational], poles: &[Rational]) -> Rf {
    RationalFunction::new(product(zeros), product(poles)).unwrap()
}

/// `prod (s^2 + z_i) / (s prod (s^2 + p_i))`, an LC function when `0 < z_1 < p_1 < z_2 < ...`.
fn lc(zeros: &[Rational], poles: &[Rational]) -> Rf {
    let sq = |a: &Rational| P::from_ascending(vec![a.clone(), rat(0), rat(1)]);
    let n = zeros.iter().fold(P::one(), |acc, a| acc * sq(a));
    let d = poles
        .iter()
        .fold(P::monomial(rat(1), 1), |acc, a| acc * sq(a));
    RationalFunction::new(n, d).unwrap()
}

fn values(n: &Network) -> Vec<Rational> {
    n.elements().iter().map(|e| e.value.clone()).collect()
}

/// Realizes with every Foster and Cauer form and requires an exact result.
fn all_exact(z: &Rf, what: &str) {
    for m in [
        Method::Foster1,
        Method::Foster2,
        Method::Cauer1,
        Method::Cauer2,
    ] {
        let r = realize(z, m).unwrap_or_else(|e| panic!("{what} {m}: {e}"));
        assert_eq!(r.verification, Verification::Exact, "{what} {m}");
        assert!(
            same_function(&r.network.impedance().unwrap(), z),
            "{what} {m}"
        );
        assert!(r.network.is_exact(), "{what} {m}");
    }
}

#[test]
fn close_rational_poles_give_the_exact_foster_values() {
    // The first example of the issue: C = 3200/3 exactly, not 1066.745574.
    let k = |x: i64| ratio(x, 1000);
    let z = zp(
        &[k(1001), k(1003), k(1005), k(1007)],
        &[k(1000), k(1002), k(1004), k(1006)],
    );
    let r = realize(&z, Method::Foster1).unwrap();
    assert_eq!(r.verification, Verification::Exact);
    assert!(
        values(&r.network).contains(&ratio(3200, 3)),
        "{}",
        r.network
    );
    all_exact(&z, "four close poles");
}

#[test]
fn ten_critical_frequencies_a_thousandth_apart() {
    let k = |x: i64| ratio(x, 1000);
    let poles: Vec<Rational> = (0..5).map(|i| k(1000 + 2 * i)).collect();
    let zeros: Vec<Rational> = (0..5).map(|i| k(1001 + 2 * i)).collect();
    all_exact(&zp(&zeros, &poles), "RC, 1.000..1.009");
    // RL: the same frequencies with zeros first.
    let mut z2 = zeros.clone();
    z2.insert(0, rat(0));
    let mut p2 = poles.clone();
    p2.push(k(1010));
    all_exact(&zp(&z2, &p2), "RL, 0 and 1.000..1.010");
}

#[test]
fn fifteen_close_lc_frequencies() {
    let k = |x: i64| ratio(x, 1000);
    // Zeros at w^2 = 1.000, 1.002, ..., 1.014 and poles between them (and at 0).
    let zeros: Vec<Rational> = (0..8).map(|i| k(1000 + 2 * i)).collect();
    let poles: Vec<Rational> = (0..7).map(|i| k(1001 + 2 * i)).collect();
    all_exact(&lc(&zeros, &poles), "LC, 15 frequencies 1e-3 apart");
}

#[test]
fn wide_spreads_of_critical_frequencies() {
    // Critical frequencies 1e-3, 1e-2, ..., 1e3 and 1e-3 ... 1e8 (alternating poles and zeros).
    for top in [3, 8] {
        let f: Vec<Rational> = (-3..=top)
            .map(|e: i32| {
                if e < 0 {
                    ratio(1, 10i64.pow((-e) as u32))
                } else {
                    rat(10i64.pow(e as u32))
                }
            })
            .collect();
        let poles: Vec<Rational> = f.iter().step_by(2).cloned().collect();
        let zeros: Vec<Rational> = f.iter().skip(1).step_by(2).cloned().collect();
        all_exact(&zp(&zeros, &poles), &format!("RC 1e-3..1e{top}"));
        // LC: zeros at the even-indexed frequencies (squared), poles at the odd ones and at 0.
        let sq = |x: &Rational| x * x;
        let lz: Vec<Rational> = poles.iter().map(sq).collect();
        let lp: Vec<Rational> = zeros.iter().map(sq).collect();
        let m = lz.len().min(lp.len());
        all_exact(&lc(&lz[..m], &lp[..m]), &format!("LC 1e-3..1e{top}"));
    }
}

#[test]
fn irrational_poles_give_algebraic_values_within_the_bound() {
    // Z = s D'(s^2) / D(s^2) with D(x) = (x^2+3x+1)(x^2+7x+11)(x^2+5x+5): six irrational poles
    // in x, every residue exactly 1, so each tank's C = 1 is exact and its L = 1/a algebraic.
    let q = |b: i64, c: i64| P::from_descending(vec![rat(1), rat(b), rat(c)]);
    let d = q(3, 1) * q(7, 11) * q(5, 5);
    let sq = |p: &P| p.in_square();
    let z = RationalFunction::new(sq(&d.derivative()) * P::monomial(rat(1), 1), sq(&d)).unwrap();
    let r = realize(&z, Method::Foster1).unwrap();
    let Verification::WithinTolerance {
        relative_error,
        tolerance,
    } = r.verification
    else {
        panic!("{:?}", r.verification)
    };
    assert_eq!(tolerance, APPROXIMATE_TOLERANCE);
    assert!(relative_error <= 1e-14, "{relative_error}");
    let els = r.network.elements();
    assert_eq!(els.len(), 12);
    let exact_ones = els
        .iter()
        .filter(|e| e.exactness == Exactness::Exact)
        .count();
    let algebraic = els
        .iter()
        .filter(|e| matches!(e.exactness, Exactness::Algebraic(_)))
        .count();
    assert_eq!((exact_ones, algebraic), (6, 6), "{}", r.network);
    for e in els.iter().filter(|e| e.exactness == Exactness::Exact) {
        assert_eq!(e.value, rat(1));
    }
    // The L values are 1/a for the roots a of D(-a) = 0: (3 +- sqrt 5)/2 and so on.
    let mut ls: Vec<f64> = els
        .iter()
        .filter(|e| matches!(e.exactness, Exactness::Algebraic(_)))
        .map(|e| cauer::number::rational_to_f64(&e.value))
        .collect();
    ls.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let s5 = 5f64.sqrt();
    let mut want: Vec<f64> = [
        2.0 / (3.0 + s5),
        2.0 / (3.0 - s5),
        2.0 / (7.0 + s5),
        2.0 / (7.0 - s5),
        2.0 / (5.0 + s5),
        2.0 / (5.0 - s5),
    ]
    .to_vec();
    want.sort_by(|a, b| a.partial_cmp(b).unwrap());
    for (g, w) in ls.iter().zip(&want) {
        assert!((g - w).abs() <= 4.0 * f64::EPSILON * w, "{g} vs {w}");
    }
    // Foster II and the Cauer forms too.
    for m in [Method::Foster2, Method::Cauer1, Method::Cauer2] {
        let r = realize(&z, m).unwrap();
        assert!(r.verification.error() <= APPROXIMATE_TOLERANCE, "{m}");
    }
}

#[test]
fn complex_and_multiple_poles_are_decided_exactly() {
    // A double pole at s = -1 - 1e-12 next to a simple one at -1: not multiple.
    let a = rat(1) + ratio(1, 1_000_000_000_000);
    let z = zp(&[ratio(1, 2), ratio(3, 2)], &[rat(1), a.clone()]);
    assert!(realize(&z, Method::Foster1).is_err()); // Not RC: zeros and poles do not interlace.
    let z = zp(
        &[rat(1) + ratio(1, 2_000_000_000_000), rat(2)],
        &[rat(1), a],
    );
    let r = realize(&z, Method::Foster1).unwrap();
    assert_eq!(r.verification, Verification::Exact);
    // A true double pole is named as such.
    let z = zp(&[rat(2), rat(3)], &[rat(1), rat(1)]);
    let e = realize(&z, Method::Foster1).unwrap_err();
    assert!(e.to_string().contains("multiplicity 2"), "{e}");
    // Complex poles (s^2 + 2 s + 2) are named exactly.
    let z = RationalFunction::new(
        P::from_descending(vec![rat(1), rat(1)]),
        P::from_descending(vec![rat(1), rat(2), rat(2)]),
    )
    .unwrap();
    let e = realize(&z, Method::Foster1).unwrap_err();
    assert!(e.to_string().contains("complex pole"), "{e}");
}

/// The degree-6 and degree-8 minimum functions of `benches/realization.rs`.
fn minimum_function(extra: bool) -> Rf {
    let q = |b: Rational, c: Rational| P::from_descending(vec![rat(1), b, c]);
    let l = |c: i64| P::from_descending(vec![rat(1), rat(c)]);
    let mut d = q(rat(1), rat(1)) * q(rat(2), rat(5)) * q(ratio(1, 2), rat(9));
    let mut a = q(rat(-4), rat(4)) * l(1) * l(3);
    if extra {
        d = d * q(rat(3), rat(20));
        a = a * l(5);
    }
    gewertz(&d, &a).unwrap()
}

#[test]
fn bott_duffin_and_brune_at_degree_6_and_8() {
    for extra in [false, true] {
        let z = minimum_function(extra);
        for m in [Method::Brune, Method::BottDuffin] {
            match realize(&z, m) {
                Ok(r) => {
                    assert!(r.network.is_passive(), "{m}");
                    assert!(
                        r.verification.error() <= APPROXIMATE_TOLERANCE,
                        "{m}: {:?}",
                        r.verification
                    );
                    // The recomputed impedance agrees with the input at sample frequencies.
                    for w in [0.1, 1.0, 1.3, 3.0, 10.0] {
                        let s = num_complex::Complex64::new(0.0, w);
                        let want = z.map_f64().eval_complex(s);
                        let got = r.network.impedance_at(s);
                        assert!((got - want).norm() <= 1e-9 * want.norm(), "{m} at {w}");
                    }
                }
                Err(RealizationError::VerificationFailed { .. }) => {
                    panic!(
                        "{m} degree {}: verification failed",
                        if extra { 8 } else { 6 }
                    )
                }
                Err(e) => panic!("{m}: {e}"),
            }
        }
    }
}

#[test]
fn method_names_have_one_spelling_and_old_ones_warn() {
    for &(name, m) in Method::NAMES {
        assert_eq!(m.name(), name);
        let p = Method::parse(name).unwrap();
        assert_eq!((p.value, p.warning), (m, None));
    }
    let p = Method::parse("bott-duffin").unwrap();
    assert_eq!(p.value, Method::BottDuffin);
    assert!(p.warning.unwrap().contains("`bott_duffin`"));
    assert!(Method::parse("foster3")
        .unwrap_err()
        .to_string()
        .contains("foster1"));
}
