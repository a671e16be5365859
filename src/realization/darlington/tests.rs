//! Tests of the two-port synthesis.

use super::prototype::{design_ladder, prototype, realize_prototype, Band, Family, PrototypeSpec};
use super::*;
use crate::number::{rat, ratio, rational_to_f64};
use num_complex::Complex64;
use std::f64::consts::PI;

fn p(c: &[i64]) -> P {
    P::from_descending(c.iter().map(|&x| rat(x)).collect())
}

fn spec(family: Family, order: usize) -> PrototypeSpec {
    PrototypeSpec {
        family,
        order,
        ripple_db: 0.5,
        stop_db: 40.0,
    }
}

/// Takahasi's closed form for the Butterworth (`eps = None`) and Chebyshev ladders between
/// `R1 = 1` and `R2 = r`, with the DC transducer gain `k` (Matthaei, Young and Jones 1964,
/// sec. 4.05; Takahasi 1951).
fn takahasi(n: usize, eps: Option<f64>, kdc: f64) -> Vec<f64> {
    let nf = n as f64;
    let (x, y) = match eps {
        None => (1.0, (1.0 - kdc).max(0.0).powf(1.0 / (2.0 * nf))),
        Some(e) => (
            ((1.0 / e).asinh() / nf).sinh(),
            (((1.0 - kdc).max(0.0).sqrt() / e).asinh() / nf).sinh(),
        ),
    };
    let a = |k: usize| ((2 * k - 1) as f64 * PI / (2.0 * nf)).sin();
    let mut g = vec![2.0 * a(1) / (x - y)];
    for k in 1..n {
        let kk = k as f64 * PI / nf;
        let b = match eps {
            None => x * x + y * y - 2.0 * x * y * kk.cos(),
            Some(_) => x * x + y * y + kk.sin().powi(2) - 2.0 * x * y * kk.cos(),
        };
        let prev = g[k - 1];
        g.push(4.0 * a(k) * a(k + 1) / (b * prev));
    }
    g
}

fn check_g(family: Family, n: usize, r: &Rational) {
    let s = spec(family, n);
    let proto = prototype(&s).unwrap();
    let real = realize_prototype(&proto, &rat(1), r, &TwoPortOptions::default())
        .unwrap_or_else(|e| panic!("{family:?} n = {n} r = {r}: {e}"));
    assert!(real.verification.coefficient_error <= TWO_PORT_TOLERANCE);
    assert!(real.verification.input_impedance_positive_real);
    let g: Vec<f64> = real
        .g_values
        .as_ref()
        .unwrap()
        .iter()
        .map(rational_to_f64)
        .collect();
    let rf = rational_to_f64(r);
    let k = 4.0 * rf / ((1.0 + rf) * (1.0 + rf));
    let eps = match family {
        Family::Butterworth => None,
        _ => Some((10f64.powf(0.05) - 1.0).sqrt()),
    };
    let kdc = if family == Family::Chebyshev1 && n.is_multiple_of(2) {
        k * (1.0 + eps.unwrap() * eps.unwrap())
    } else {
        k
    };
    let want = takahasi(n, eps, kdc);
    assert_eq!(g.len(), n + 1);
    // The ladder is read from the source; Takahasi's values from whichever end has the larger
    // resistance ratio may be reversed: compare with both.
    let fwd = g[..n]
        .iter()
        .zip(&want)
        .all(|(a, b)| ((a - b) / b).abs() < 1e-12);
    let rev = g[..n]
        .iter()
        .rev()
        .zip(&want)
        .all(|(a, b)| ((a - b) / b).abs() < 1e-12);
    assert!(fwd || rev, "{family:?} n = {n} r = {r}: {g:?} vs {want:?}");
    assert!((g[n] - rf).abs() < 1e-12 * rf);
}

#[test]
fn butterworth_orders_1_to_20_match_takahasi() {
    for n in 1..=20 {
        for r in [rat(1), rat(2), ratio(1, 3)] {
            check_g(Family::Butterworth, n, &r);
        }
    }
}

#[test]
fn chebyshev_orders_1_to_20_match_takahasi() {
    for n in 1..=20 {
        let loads = if n % 2 == 1 {
            vec![rat(1), rat(3), ratio(1, 2)]
        } else {
            vec![rat(3), ratio(1, 3)]
        };
        for r in loads {
            check_g(Family::Chebyshev1, n, &r);
        }
    }
}

#[test]
fn even_chebyshev_between_equal_terminations_is_refused_with_the_load_that_works() {
    let proto = prototype(&spec(Family::Chebyshev1, 4)).unwrap();
    let err = realize_prototype(&proto, &rat(1), &rat(1), &TwoPortOptions::default()).unwrap_err();
    let DarlingtonError::TerminationMismatch { loads, .. } = &err else {
        panic!("{err}");
    };
    // coth^2(beta/4) for 0.5 dB: 1.9841.
    let eps = (10f64.powf(0.05) - 1.0).sqrt();
    let beta = 2.0 * (1.0 / eps).asinh();
    let want = (1.0 / (beta / 4.0).tanh()).powi(2);
    assert!((loads[0] - want).abs() < 1e-9, "{loads:?} vs {want}");
    assert!(err.to_string().contains("a load of"), "{err}");
}

#[test]
fn exact_transfer_gives_an_exact_ladder() {
    // H = 1 / (2 s^3 + 4 s^2 + 4 s + 2): Butterworth of order 3 (whose polynomial is rational)
    // between 1 ohm and 1 ohm: C = 1, L = 2, C = 1.
    let h = RationalFunction::new(p(&[1]), p(&[2, 4, 4, 2])).unwrap();
    let r = darlington(&h, &rat(1), &rat(1), &TwoPortOptions::default()).unwrap();
    assert!(r.verification.exact);
    assert!(r.rounding.is_empty());
    let g = r.g_values.unwrap();
    assert_eq!(g, vec![rat(1), rat(2), rat(1), rat(1)]);
    assert_eq!(r.ladder.arms[0].placement, Placement::Shunt);
    let series = darlington(
        &h,
        &rat(1),
        &rat(1),
        &TwoPortOptions {
            first: FirstArm::Series,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(series.ladder.arms[0].placement, Placement::Series);
}

#[test]
fn a_finite_zero_is_placed_by_zero_shifting() {
    // A third-order elliptic-like function: H = k (s^2 + 4) / D, D Hurwitz.
    let d = p(&[1, 2, 2, 1]).scale(&rat(8));
    let h = RationalFunction::new(p(&[1, 0, 4]), d).unwrap();
    let r = darlington(&h, &rat(1), &rat(1), &TwoPortOptions::default());
    // Either a ladder with a resonator or a named reason; a ladder must verify.
    match r {
        Ok(r) => {
            assert!(r.verification.coefficient_error <= TWO_PORT_TOLERANCE);
            assert_eq!(r.zeros.finite, vec![rat(4)]);
        }
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn bad_inputs_are_named() {
    let o = TwoPortOptions::default();
    // Gain above sqrt(R2 / 4 R1) = 1/2.
    let h = RationalFunction::new(p(&[1]), p(&[1, 1])).unwrap();
    let e = darlington(&h, &rat(1), &rat(1), &o).unwrap_err();
    assert!(matches!(e, DarlingtonError::GainTooHigh { .. }), "{e}");
    assert!(e.to_string().contains("use a load of at least 4"), "{e}");
    // A right-half-plane pole.
    let h = RationalFunction::new(p(&[1]), p(&[1, -1])).unwrap();
    assert!(matches!(
        darlington(&h, &rat(1), &rat(1), &o),
        Err(DarlingtonError::NotHurwitz { .. })
    ));
    // A zero off the axis.
    let h = RationalFunction::new(p(&[1, -1]), p(&[4, 8, 4])).unwrap();
    assert!(matches!(
        darlington(&h, &rat(1), &rat(1), &o),
        Err(DarlingtonError::ZeroOffAxis { .. })
    ));
    // An irrational transmission zero: s^4 + 4 s^2 + 2 has s^2 = -2 +- sqrt(2).
    let h = RationalFunction::new(p(&[1, 0, 4, 0, 2]), p(&[64, 320, 640, 640, 320, 64])).unwrap();
    let e = darlington(&h, &rat(1), &rat(1), &o).unwrap_err();
    assert!(matches!(e, DarlingtonError::IrrationalZero { .. }), "{e}");
    // A negative load.
    assert!(matches!(
        darlington(&h, &rat(1), &rat(-1), &o),
        Err(DarlingtonError::Termination { .. })
    ));
}

fn elliptic_reference_db(n: usize, w: f64) -> f64 {
    let d = elliptic::design(n, 0.5, 40.0);
    let r = |w: f64| {
        let mut v = if n % 2 == 1 { w } else { 1.0 };
        for (z, t) in d.reflection_zeros.iter().zip(&d.transmission_zeros) {
            v *= (w * w - z * z) / (w * w - t * t);
        }
        v
    };
    let c = 1.0 / r(1.0);
    let rn = c * r(w);
    -10.0 * (1.0 + d.ep2 * rn * rn).log10()
}

#[test]
fn elliptic_odd_orders_reproduce_the_design() {
    for n in [3, 5, 7, 9, 11] {
        let proto = prototype(&spec(Family::Elliptic, n)).unwrap();
        let real = realize_prototype(&proto, &rat(1), &rat(1), &TwoPortOptions::default())
            .unwrap_or_else(|e| panic!("n = {n}: {e}"));
        assert!(real.verification.input_impedance_positive_real);
        assert_eq!(real.zeros.finite.len(), (n - 1) / 2);
        let mut worst: f64 = 0.0;
        for k in 0..1000 {
            let w = 10f64.powf(-2.0 + 4.0 * (k as f64 + 0.5) / 1000.0);
            let h = real.ladder.transfer_at(Complex64::new(0.0, w));
            let got = 20.0 * (2.0 * h.norm()).log10();
            let want = elliptic_reference_db(n, w);
            if want < -200.0 {
                continue;
            }
            worst = worst.max((got - want).abs());
        }
        assert!(worst < 1e-9, "n = {n}: {worst:e} dB");
    }
}

#[test]
fn even_elliptic_and_inverse_chebyshev_are_refused_with_the_reason() {
    for family in [Family::Elliptic, Family::Chebyshev2] {
        let proto = prototype(&spec(family, 4)).unwrap();
        let e =
            realize_prototype(&proto, &rat(1), &rat(3), &TwoPortOptions::default()).unwrap_err();
        assert!(
            matches!(
                e,
                DarlingtonError::NotALadder { .. } | DarlingtonError::TerminationMismatch { .. }
            ),
            "{family:?}: {e}"
        );
    }
}

#[test]
fn inverse_chebyshev_odd_and_bessel_verify() {
    for n in [3, 5] {
        let proto = prototype(&spec(Family::Chebyshev2, n)).unwrap();
        let r = realize_prototype(&proto, &rat(1), &rat(1), &TwoPortOptions::default())
            .unwrap_or_else(|e| panic!("cheby2 n = {n}: {e}"));
        assert!(r.verification.input_impedance_positive_real);
        // -40 dB at the stopband edge w = 1.
        let h = r.ladder.transfer_at(Complex64::new(0.0, 1.0));
        assert!((20.0 * (2.0 * h.norm()).log10() + 40.0).abs() < 1e-9);
    }
    for n in 1..=8 {
        let proto = prototype(&spec(Family::Bessel, n)).unwrap();
        let r = realize_prototype(&proto, &rat(1), &rat(1), &TwoPortOptions::default())
            .unwrap_or_else(|e| panic!("bessel n = {n}: {e}"));
        assert!(r.verification.coefficient_error <= TWO_PORT_TOLERANCE);
    }
}

#[test]
fn inverse_chebyshev_of_order_seven_and_nine_is_made_or_refused_with_the_reason() {
    for n in [7, 9] {
        let proto = prototype(&spec(Family::Chebyshev2, n)).unwrap();
        match realize_prototype(&proto, &rat(1), &rat(1), &TwoPortOptions::default()) {
            Ok(r) => assert!(r.verification.input_impedance_positive_real, "n = {n}"),
            Err(DarlingtonError::NotALadder { reason }) => {
                assert!(reason.contains("both ends"), "n = {n}: {reason}")
            }
            Err(e) => panic!("n = {n}: {e}"),
        }
    }
}

#[test]
fn band_transformations_verify() {
    let s = spec(Family::Chebyshev1, 3);
    for band in [
        Band::Lowpass(rat(1000)),
        Band::Highpass(rat(1000)),
        Band::Bandpass {
            w0_squared: rat(1_000_000),
            bandwidth: rat(200),
        },
        Band::Bandstop {
            w0_squared: rat(1_000_000),
            bandwidth: rat(200),
        },
    ] {
        let r = design_ladder(&s, &band, &rat(50), &rat(50), &TwoPortOptions::default())
            .unwrap_or_else(|e| panic!("{band:?}: {e}"));
        assert!(
            r.verification.coefficient_error <= TWO_PORT_TOLERANCE,
            "{band:?}"
        );
    }
    let e = design_ladder(
        &spec(Family::Elliptic, 5),
        &Band::Highpass(rat(10)),
        &rat(1),
        &rat(1),
        &TwoPortOptions::default(),
    )
    .unwrap();
    assert!(e.verification.input_impedance_positive_real);
}
