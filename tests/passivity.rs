//! Integration tests of the exact positive-real test, the partial fractions and the flagship
//! synthesis (report appendices C and E; docs/errata.md).

use cauer::number::{rat, ratio, Rational};
use cauer::passivity::oneport::axis_parts;
use cauer::passivity::{
    is_positive_real, is_positive_real_f64, is_positive_real_fraction, routh_array, FailureReason,
};
use cauer::poly::{Poly, RationalFunction};
use cauer::synthesis::flagship::{eq44_literal, synthesize_actuator};
use num_bigint::BigInt;
use proptest::prelude::*;

type Rf = RationalFunction<Rational>;

fn f(num: &[i64], den: &[i64]) -> Rf {
    RationalFunction::new(
        Poly::from_ascending(num.iter().map(|&c| rat(c)).collect()),
        Poly::from_ascending(den.iter().map(|&c| rat(c)).collect()),
    )
    .unwrap()
}

fn has(z: &Rf, pred: impl Fn(&FailureReason) -> bool) -> bool {
    is_positive_real(z).reasons.iter().any(pred)
}

#[test]
fn each_failure_reason_with_a_minimal_function() {
    // Degrees: s^2 and 1/s^2-like 1/(s^2 + s + 1).
    assert!(has(&f(&[0, 0, 1], &[1]), |r| matches!(
        r,
        FailureReason::DegreeDifference { .. }
    )));
    assert!(has(&f(&[1], &[1, 1, 1]), |r| matches!(
        r,
        FailureReason::DegreeDifference { .. }
    )));
    // A right-half-plane pole: 1/(s - 1).
    assert!(has(&f(&[1], &[-1, 1]), |r| matches!(
        r,
        FailureReason::RightHalfPlanePole { count: 1, .. }
    )));
    // A double pole at the origin: (s + 1)/s^2.
    assert!(has(&f(&[1, 1], &[0, 0, 1]), |r| matches!(
        r,
        FailureReason::MultipleAxisPole {
            multiplicity: 2,
            ..
        }
    )));
    // A double pole on the axis: s (s^2 + 2) / (s^2 + 1)^2 (degrees differ by one).
    assert!(has(&f(&[0, 2, 0, 1], &[1, 0, 2, 0, 1]), |r| matches!(
        r,
        FailureReason::MultipleAxisPole {
            multiplicity: 2,
            ..
        }
    )));
    // A non-real residue: (s + 1)/(s^2 + 1) has residue (1 - j)/2 at j.
    assert!(has(&f(&[1, 1], &[1, 0, 1]), |r| matches!(
        r,
        FailureReason::NonRealResidue { .. }
    )));
    // Negative residues: -1/s, -s, -s/(s^2 + 1).
    for z in [
        f(&[-1], &[0, 1]),
        f(&[0, -1], &[1]),
        f(&[0, -1], &[1, 0, 1]),
    ] {
        assert!(
            has(&z, |r| matches!(r, FailureReason::NegativeResidue { .. })),
            "{z}"
        );
    }
    // A negative real part: (s^2 + s + 1)/(s^2 + 2 s + 100).
    assert!(has(&f(&[1, 1, 1], &[100, 2, 1]), |r| matches!(
        r,
        FailureReason::NegativeRealPart { .. }
    )));
    // A negative resistance.
    assert!(has(&f(&[-1], &[1]), |r| matches!(
        r,
        FailureReason::NegativeRealPart { .. }
    )));
}

#[test]
fn positive_real_lossless_touching_and_improper_functions() {
    // Improper impedances: an inductor s and s + 1.
    for z in [f(&[0, 1], &[1]), f(&[1, 1], &[1])] {
        let r = is_positive_real(&z);
        assert!(r.positive_real, "{z}: {:?}", r.reasons);
    }
    // Lossless: a Foster reactance (s^2 + 1)(s^2 + 3)/(s (s^2 + 2)).
    let z = f(&[3, 0, 4, 0, 1], &[0, 2, 0, 1]);
    let r = is_positive_real(&z);
    assert!(r.positive_real && r.lossless, "{:?}", r.reasons);
    assert_eq!(r.axis_poles.len(), 3);
    // Re Z touching zero: (s^2 + 1)/(s^2 + s + 1) at w = 1 (a double root of P).
    let r = is_positive_real(&f(&[1, 0, 1], &[1, 1, 1]));
    assert!(r.positive_real);
    assert_eq!(r.touches_zero.len(), 1);
    // Re Z touching zero at w = 0: s/(s + 1).
    let r = is_positive_real(&f(&[0, 1], &[1, 1]));
    assert!(r.positive_real);
    assert!(!r.touches_zero.is_empty());
}

#[test]
fn shared_factor_is_cancelled_and_reported() {
    // (s + 1)(s - 1) / ((s - 1)(s + 2)): the RHP factor cancels, leaving (s + 1)/(s + 2).
    let num = Poly::from_ascending(vec![rat(-1), rat(0), rat(1)]);
    let den = Poly::from_ascending(vec![rat(-2), rat(1), rat(1)]);
    let r = is_positive_real_fraction(&num, &den).unwrap();
    assert!(r.positive_real, "{:?}", r.reasons);
    assert_eq!(
        r.cancelled_factor,
        Some(vec![BigInt::from(-1), BigInt::from(1)])
    );
    assert_eq!(r.denominator, vec![BigInt::from(2), BigInt::from(1)]);
}

#[test]
fn flagship_actuator_is_positive_real_with_certificate() {
    let za = synthesize_actuator(&cauer::plant::flagship_parameters())
        .unwrap()
        .actuator;
    let r = is_positive_real(&za);
    assert!(r.positive_real, "{:?}", r.reasons);
    assert!(!r.from_f64);
    assert!(r.real_part.positive_roots.is_empty());
    assert_eq!(r.real_part.sign_at_infinity, 1);
    let (seq, count) = r
        .real_part
        .sturm
        .clone()
        .expect("degree 4: a Sturm sequence is shown");
    assert_eq!(count, 0);
    assert!(seq.len() >= 2);
    assert!(r.axis_poles.is_empty());
    // The float version of Za, tested exactly as the rationals its f64 coefficients are.
    let rf = is_positive_real_f64(&za.map_f64()).unwrap();
    assert!(rf.positive_real && rf.from_f64);
    // The report's eq. 44 coefficients taken literally.
    assert!(is_positive_real(&eq44_literal()).positive_real);
}

#[test]
fn routh_table_snapshot() {
    // s^4 + s^3 + 2 s^2 + 2 s + 3: a zero pivot (epsilon method) and two RHP roots.
    let t = routh_array(&[rat(3), rat(2), rat(2), rat(1), rat(1)]).unwrap();
    insta::assert_json_snapshot!(t);
}

/// A random passive network: series and parallel combinations of positive R, L and C.
#[derive(Debug, Clone)]
enum Net {
    R(i64),
    L(i64),
    C(i64),
    Series(Box<Net>, Box<Net>),
    Parallel(Box<Net>, Box<Net>),
}

impl Net {
    fn impedance(&self) -> Rf {
        match self {
            Net::R(r) => Rf::constant(rat(*r)),
            Net::L(l) => &Rf::constant(rat(*l)) * &Rf::s(),
            Net::C(c) => (&Rf::constant(rat(*c)) * &Rf::s()).inv().unwrap(),
            Net::Series(a, b) => &a.impedance() + &b.impedance(),
            Net::Parallel(a, b) => {
                let (za, zb) = (a.impedance(), b.impedance());
                (&za * &zb).checked_div(&(&za + &zb)).unwrap()
            }
        }
    }
}

fn arb_net() -> impl Strategy<Value = Net> {
    let leaf = prop_oneof![
        (1i64..20).prop_map(Net::R),
        (1i64..20).prop_map(Net::L),
        (1i64..20).prop_map(Net::C),
    ];
    leaf.prop_recursive(4, 12, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Net::Series(Box::new(a), Box::new(b))),
            (inner.clone(), inner).prop_map(|(a, b)| Net::Parallel(Box::new(a), Box::new(b))),
        ]
    })
}

/// The exact `Re Z(j w)` at a rational `w`.
fn re_at(z: &Rf, w: &Rational) -> Rational {
    let ints = |p: &Poly<Rational>| -> Vec<BigInt> {
        // Scale by the common denominator of both (the ratio is unchanged).
        let mut l = BigInt::from(1);
        for c in z.num().ascending().iter().chain(z.den().ascending()) {
            l = num_integer::Integer::lcm(&l, c.denom());
        }
        p.ascending()
            .iter()
            .map(|c| (c * Rational::from_integer(l.clone())).to_integer())
            .collect()
    };
    let (ne, no) = axis_parts(&ints(z.num()));
    let (de, do_) = axis_parts(&ints(z.den()));
    let x = w * w;
    let ev = |p: &[BigInt]| cauer::poly::realroot::eval_rational(p, &x);
    let p = ev(&ne) * ev(&de) + &x * ev(&no) * ev(&do_);
    let mag = ev(&de) * ev(&de) + &x * ev(&do_) * ev(&do_);
    p / mag
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_rlc_networks_are_positive_real(net in arb_net()) {
        let z = net.impedance();
        let r = is_positive_real(&z);
        prop_assert!(r.positive_real, "{} : {:?}", z, r.reasons);
        // The report's screen is necessary: N + D is strictly Hurwitz for every PR function.
        prop_assert!(r.screen_passed(), "{}", z);
    }

    #[test]
    fn a_negative_resistance_that_makes_re_z_negative_is_caught(
        net in arb_net(),
        w in prop_oneof![Just(ratio(1, 3)), Just(rat(1)), Just(rat(3))],
    ) {
        let z = net.impedance();
        // Subtract a resistance 1/100 larger than Re Z(j w): Re of the result is -1/100 at w.
        let r0 = &re_at(&z, &w) + &ratio(1, 100);
        let bad = &z - &Rf::constant(r0);
        prop_assert_eq!(re_at(&bad, &w), ratio(-1, 100));
        let report = is_positive_real(&bad);
        prop_assert!(!report.positive_real, "{}", bad);
        let witness = report.reasons.iter().find_map(|r| match r {
            FailureReason::NegativeRealPart { omega, value } => Some((omega.clone(), value.clone())),
            _ => None,
        });
        // A function with Re Z < 0 somewhere always gets a negative-real-part witness whose value
        // is the exact Re Z there.
        let (omega, value) = witness.expect("a negative real part is witnessed");
        prop_assert!(value < Rational::from_integer(0.into()));
        prop_assert_eq!(re_at(&bad, &omega), value);
    }
}
