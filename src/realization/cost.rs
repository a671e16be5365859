//! The cost model of the realization methods, checked before the work.
//!
//! A realization's time is set by the size of the exact numbers it works on, not by its degree
//! alone. With `n` the degree of the function (the larger of numerator and denominator) and `b`
//! the bit size of its largest coefficient scaled to coprime integers
//! ([`crate::passivity::coefficient_bits`]), the estimate in units is:
//!
//! - Foster, Cauer and the plain ladder: `n^2 max(n, b)`. About `n` steps (a pole or a constant
//!   removed, then an inversion), each a normalized rational-function operation (a gcd of two
//!   polynomials of degree up to `n`, about `n` coefficient operations on numbers of about
//!   `max(n, b)` bits each, times `n` for the remainder sequence is bounded by the step count).
//! - Brune: the ladder's estimate times 4 (the exact critical points of `Re Z(jw)` are the roots
//!   of a polynomial of degree about `2 n` in `w^2`, isolated at each cycle).
//! - Bott-Duffin: the ladder's estimate times `2^(n/2)`: each cycle leaves two functions of degree
//!   `n - 2` to realize, so a function of degree `n` has up to `2^(n/2)` of them.
//! - `auto` and `form minimal`: the ladder's estimate (they skip a method over the limit).
//!
//! A method whose estimate is above [`MAX_REALIZATION_COST`] is refused before any work, with the
//! estimate, the limit and what to do. The measured times are with the limit's documentation.

use super::{Method, Rf};
use crate::limits::{LimitExceeded, MAX_REALIZATION_COST};
use crate::passivity::coefficient_bits;

/// The estimated cost of realizing `z` with `method` (see the module documentation).
pub fn realization_cost(z: &Rf, method: Method) -> u128 {
    let n = z.num().degree_or_zero().max(z.den().degree_or_zero()) as u128;
    let b = coefficient_bits(z.num()).max(coefficient_bits(z.den())) as u128;
    let base = n.saturating_mul(n).saturating_mul(n.max(b)).max(1);
    match method {
        Method::Brune => base.saturating_mul(4),
        Method::BottDuffin => {
            let cycles = (n / 2).min(100) as u32;
            base.saturating_mul(1u128 << cycles)
        }
        _ => base,
    }
}

/// Refuses `z` for `method` when [`realization_cost`] is above [`MAX_REALIZATION_COST`], naming
/// the degree, the coefficient size and what to do.
pub fn check_realization_cost(z: &Rf, method: Method) -> Result<(), LimitExceeded> {
    let cost = realization_cost(z, method);
    if cost <= MAX_REALIZATION_COST as u128 {
        return Ok(());
    }
    let n = z.num().degree_or_zero().max(z.den().degree_or_zero());
    let b = coefficient_bits(z.num()).max(coefficient_bits(z.den()));
    let hint = match method {
        Method::BottDuffin => {
            "Bott-Duffin doubles its work with each cycle: use brune, or lower the degree"
        }
        _ => "lower the degree, or cancel or round the coefficients first",
    };
    Err(LimitExceeded::new(
        format!(
            "the estimated cost of realizing a function of degree {n} with {b}-bit coefficients by {method} ({hint})"
        ),
        cost,
        MAX_REALIZATION_COST,
        "cauer::limits::MAX_REALIZATION_COST",
    ))
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::*;

    #[test]
    fn bott_duffin_costs_more_than_brune_and_the_ladder() {
        let z = rfi(&[1, 1, 1, 1, 1, 1, 1, 1, 1], &[1, 2, 3, 4, 5, 6, 7, 8, 9]);
        let l = realization_cost(&z, Method::Ladder);
        assert!(l < realization_cost(&z, Method::Brune));
        assert!(realization_cost(&z, Method::Brune) <= realization_cost(&z, Method::BottDuffin));
        assert!(check_realization_cost(&z, Method::BottDuffin).is_ok());
    }

    use crate::number::{rat, Rational};
    use crate::poly::Poly;

    /// `prod (s^2 + u)` over `us` (times `s` when `with_s`), or `prod (s + a)` for `linear`.
    fn product(roots: impl Iterator<Item = i64>, quadratic: bool, with_s: bool) -> Poly<Rational> {
        let mut p = if with_s {
            Poly::monomial(rat(1), 1)
        } else {
            Poly::constant(rat(1))
        };
        for r in roots {
            let f = if quadratic {
                Poly::from_ascending(vec![rat(r), rat(0), rat(1)])
            } else {
                Poly::from_ascending(vec![rat(r), rat(1)])
            };
            p = p * f;
        }
        p
    }

    /// An LC impedance of degree `n` (even): zeros at `w^2 = 1, 3, ..., n - 1`, poles at 0 and
    /// `w^2 = 2, 4, ..., n - 2`.
    pub(crate) fn lc(n: i64) -> Rf {
        let num = product((1..n).step_by(2), true, false);
        let den = product((2..n - 1).step_by(2), true, true);
        super::super::rf(num, den).unwrap()
    }

    /// An RC (`rc`) or RL impedance of degree `n`: poles and zeros interlacing at `-1, -2, ...`.
    pub(crate) fn rc_rl(n: i64, rc: bool) -> Rf {
        let odd = product((0..n).map(|k| 2 * k + 1), false, false);
        let even = product((0..n).map(|k| 2 * k + 2), false, false);
        if rc {
            super::super::rf(even, odd).unwrap()
        } else {
            super::super::rf(odd, even).unwrap()
        }
    }

    #[test]
    fn lc_of_degree_24_and_40_realize_within_the_cost() {
        for n in [24, 40, 60] {
            let z = lc(n);
            for m in [Method::Foster1, Method::Cauer1] {
                assert!(
                    check_realization_cost(&z, m).is_ok(),
                    "degree {n}: {}",
                    realization_cost(&z, m)
                );
            }
        }
        for n in [24, 40] {
            let r = super::super::realize(&lc(n), Method::Cauer1).unwrap();
            assert!(r.verification.is_exact());
            assert_eq!(r.network.element_count(), n as usize);
        }
        // Bott-Duffin of degree 30 is refused before the work.
        assert!(matches!(
            super::super::realize(&lc(30), Method::BottDuffin),
            Err(super::super::RealizationError::TooCostly(_))
        ));
    }

    /// Times the exact forms at degree 60 and Bott-Duffin at degree 8 (run with `--ignored
    /// --nocapture`; a measurement, not a test).
    #[test]
    #[ignore]
    fn measure_realization_times() {
        let time = |what: &str, z: &Rf, m: Method| {
            let t = std::time::Instant::now();
            let r = super::super::realize(z, m);
            eprintln!(
                "{what} {m}: cost {} {:.3} s {}",
                realization_cost(z, m),
                t.elapsed().as_secs_f64(),
                match &r {
                    Ok(r) => format!(
                        "ok, {} elements, exact {}",
                        r.network.element_count(),
                        r.verification.is_exact()
                    ),
                    Err(e) => e.to_string(),
                }
            );
        };
        for n in [24, 40, 60] {
            let z = lc(n);
            for m in [
                Method::Foster1,
                Method::Foster2,
                Method::Cauer1,
                Method::Cauer2,
            ] {
                time(&format!("LC degree {n}"), &z, m);
            }
        }
        for n in [30, 60] {
            for (rc, name) in [(true, "RC"), (false, "RL")] {
                let z = rc_rl(n, rc);
                for m in [
                    Method::Foster1,
                    Method::Foster2,
                    Method::Cauer1,
                    Method::Cauer2,
                ] {
                    time(&format!("{name} degree {n}"), &z, m);
                }
            }
        }
        let bd8 = super::super::testutil::rfi(
            &[
                5643, 29363, 103967, 257890, 463312, 560593, 450230, 210000, 45144,
            ],
            &[
                5643, 39501, 141075, 327294, 524799, 603801, 479655, 248292, 67716,
            ],
        );
        time("PR degree 8", &bd8, Method::BottDuffin);
        time("PR degree 8", &bd8, Method::Brune);
    }
}
