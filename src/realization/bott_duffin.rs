//! The Bott-Duffin construction: a transformerless realization of a minimum function.
//!
//! Let `Z` be positive real with `Re Z(j w1) = 0`, `Z(j w1) = j X1`, `L = X1 / w1 > 0` (when
//! `X1 < 0` the construction is applied to `Y = 1/Z` and the result dualized). There is a `k > 0`
//! with `Z(k) = L k` (a root of `N(s) - L s D(s)`); with `R0 = Z(k)` Richards' function
//!
//! ```text
//! R(s) = (k Z(s) - s R0) / (k R0 - s Z(s))
//! ```
//!
//! is positive real of the same degree (the common factor `s - k` cancels) and vanishes at
//! `s = +-j w1`. Solving for `Z`:
//!
//! ```text
//! Z = 1 / ( R/R0 + k/(R0 s) ) + 1 / ( 1/(R0 R) + s/(k R0) )
//! ```
//!
//! that is, `R0/R` in parallel with an inductor `R0/k`, in series with `R0 R` in parallel with a
//! capacitor `1/(k R0)`. `R0/R` has a pole pair at `+-j w1` (a series tank) and `R0 R` a zero pair
//! (a shunt series-LC branch); what is left of each has degree `deg Z - 2` and is realized in turn.
//! A biquadratic minimum function gives the classical eight elements (six reactive, two
//! resistive). When `w1^2` or `k` is irrational the construction runs on `f64` roundings and is
//! verified to a tolerance.
//!
//! # References
//! - R. Bott and R. J. Duffin, "Impedance synthesis without use of transformers", J. Appl. Phys.
//!   20 (1949), 816.
//! - P. I. Richards, "A special class of functions with positive real part in a half-plane",
//!   Duke Math. J. 14 (1947).
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis" (1960), ch. 9.

use super::ladder::Engine;
use super::{
    divide_out, inv, mod_s2_plus, remove_jw_pole, require_positive, rf, round_rational, round_rf,
    Network, RealizationError, Rf, P,
};
use crate::number::Rational;
use crate::poly::algebraic::{real_roots, RealNumber};
use num_traits::{One, Signed};

/// The Bott-Duffin step on the minimum function `zm` at `u = w1^2` with `L1 = X1 / w1`.
pub(crate) fn cycle(
    engine: &mut Engine,
    zm: Rf,
    u: Rational,
    l1: Rational,
) -> Result<Network, RealizationError> {
    if l1.is_positive() {
        return impedance_form(engine, &zm, &u, &l1);
    }
    // Work on Y = 1/Z: Y(j w1) = j (-1/X1), so its "L" is -1/(X1 w1) > 0.
    let y = inv(&zm)?;
    let (n0, n1) = mod_s2_plus(y.num(), &u);
    let (d0, d1) = mod_s2_plus(y.den(), &u);
    let mut ly = (&n1 * &d0 - &n0 * &d1) / (&d0 * &d0 + &d1 * &d1 * &u);
    if !engine.exact {
        ly = round_rational(&ly);
    }
    let net = impedance_form(engine, &y, &u, &ly)?;
    net.dual().ok_or_else(|| RealizationError::NotRealizable {
        method: engine.method,
        reason: "bott_duffin: the admittance form has no dual".into(),
    })
}

fn impedance_form(
    engine: &mut Engine,
    z: &Rf,
    u: &Rational,
    l: &Rational,
) -> Result<Network, RealizationError> {
    let method = engine.method;
    require_positive(
        l,
        method,
        "bott_duffin: the reactance slope at the minimum frequency",
        "L",
    )?;
    let one = Rational::one();
    let s = P::monomial(one.clone(), 1);
    // k > 0 with N(k) - L k D(k) = 0.
    let p = z.num().clone() - (s.clone() * z.den().clone()).scale(l);
    // The exact positive roots of p: a rational one if there is one, else the smallest.
    let positive: Vec<RealNumber> = real_roots(&p)
        .roots
        .into_iter()
        .map(|r| r.value)
        .filter(|x| x.signum() > 0)
        .collect();
    let k = match positive
        .iter()
        .find(|x| matches!(x, RealNumber::Rational(_)))
        .or(positive.first())
    {
        Some(RealNumber::Rational(k)) => k.clone(),
        Some(x) => {
            engine.exact = false;
            engine.notes.push(format!(
                "bott_duffin: k = {:.17e} is irrational, rounded to 110 bits",
                x.to_f64()
            ));
            super::round_real(x)
        }
        None => {
            return Err(RealizationError::NotRealizable {
                method,
                reason: "bott_duffin: no positive k with Z(k) = L k".into(),
            })
        }
    };
    let exact = engine.exact;
    let r0 = l * &k;
    // R = (k N - s R0 D) / (k R0 D - s N), with the common factor (s - k) divided out.
    let n = z.num().clone();
    let d = z.den().clone();
    let num = n.scale(&k) - (s.clone() * d.clone()).scale(&r0);
    let den = d.scale(&(&k * &r0)) - s.clone() * n;
    let lin = P::from_ascending(vec![-k.clone(), one.clone()]);
    let num = divide_out(
        &num,
        &lin,
        exact,
        method,
        "bott_duffin: Richards' numerator",
    )?;
    let den = divide_out(
        &den,
        &lin,
        exact,
        method,
        "bott_duffin: Richards' denominator",
    )?;
    let rr = rf(num, den)?;
    let rr = if exact { rr } else { round_rf(&rr)? };
    if rr.is_zero() {
        return Err(RealizationError::NotRealizable {
            method,
            reason: "bott_duffin: Richards' function vanishes".into(),
        });
    }
    // Branch A: R0/R (pole pair) in parallel with the inductor R0/k.
    let za = super::cst(r0.clone()) * inv(&rr)?;
    let (ra, za_rest) = remove_jw_pole(&za, u, exact, method)?;
    require_positive(&ra, method, "bott_duffin: the tank of R0/R", "C")?;
    let tank = Network::parallel(vec![Network::l(&ra / u), Network::c(&one / &ra)]);
    let a_inner = if za_rest.is_zero() {
        tank
    } else {
        let rest = if exact { za_rest } else { round_rf(&za_rest)? };
        Network::series(vec![tank, engine.realize_z(rest)?])
    };
    let branch_a = Network::parallel(vec![Network::l(&r0 / &k), a_inner]);
    // Branch B: R0 R (zero pair) in parallel with the capacitor 1/(k R0).
    let yb = inv(&(super::cst(r0.clone()) * rr))?;
    let (rb, yb_rest) = remove_jw_pole(&yb, u, exact, method)?;
    require_positive(&rb, method, "bott_duffin: the shunt branch of R0 R", "L")?;
    let shunt = Network::series(vec![Network::l(&one / &rb), Network::c(&rb / u)]);
    let mut b_parts = vec![Network::c(&one / (&k * &r0)), shunt];
    if !yb_rest.is_zero() {
        let rest = if exact { yb_rest } else { round_rf(&yb_rest)? };
        b_parts.push(engine.realize_z(inv(&rest)?)?);
    }
    let branch_b = Network::parallel(b_parts);
    engine.notes.push(format!(
        "bott_duffin: w1 = {} rad/s, k = {}, R0 = Z(k) = {}",
        crate::number::format_f64(crate::number::rational_to_f64(u).sqrt(), 6),
        crate::number::fmt_value(&k),
        crate::number::fmt_value(&r0)
    ));
    Ok(Network::series(vec![branch_a, branch_b]))
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::super::{realize, Method};

    #[test]
    fn bott_duffin_biquadratic_has_eight_elements() {
        let z = rfi(&[1, 1, 1], &[1, 1, 4]);
        let r = realize(&z, Method::BottDuffin).unwrap();
        assert!(r.verification.is_exact(), "{:?}", r.verification);
        assert_eq!(r.network.brune_sections(), 0);
        assert_eq!(r.network.element_count(), 8, "{}", r.network);
    }

    #[test]
    fn bott_duffin_with_negative_reactance_uses_the_dual() {
        // Z = (s^2 + s + 4)/(s^2 + s + 1): the reciprocal of the textbook function, X1 < 0.
        let z = rfi(&[1, 1, 4], &[1, 1, 1]);
        let r = realize(&z, Method::BottDuffin).unwrap();
        assert!(r.verification.is_exact());
        assert_eq!(r.network.element_count(), 8, "{}", r.network);
    }

    #[test]
    fn bott_duffin_degree_six_touching_zero_at_w2_4() {
        // Z = N/D with D = (s+1)(s+2)(s^2+s+1)(s^2+2s+3) and N chosen so that
        // Re Z(jw) = (u - 4)^2 (u^2 + 1)(u^2 + u + 2) / |D(jw)|^2, u = w^2: positive real, a
        // rational touch at w^2 = 4, and an irrational k. The rounded remainders must not be
        // reported as "not positive real".
        let z = rfi(
            &[5643, 18298, 53358, 102438, 130967, 88878, 30096],
            &[5643, 33858, 95931, 163647, 169290, 107217, 33858],
        );
        assert!(crate::passivity::is_positive_real(&z).positive_real);
        let r = realize(&z, Method::BottDuffin).unwrap();
        assert!(r.verification.error() <= super::super::APPROXIMATE_TOLERANCE);
        assert_eq!(r.network.brune_sections(), 0);
        // Brune realizes the same function.
        assert!(realize(&z, Method::Brune).is_ok());
    }
}
