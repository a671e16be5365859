//! Brune's cycle for a minimum function.
//!
//! Let `Z` be positive real with `Re Z(j w1) = 0` at `w1 > 0` (the ladder engine has removed the
//! minimum resistance), `Z(j w1) = j X1` and `u = w1^2`. Brune (1931):
//!
//! 1. `L1 = X1 / w1` (of either sign); `Z1 = Z - L1 s` has zeros at `s = +-j w1`.
//! 2. `Y1 = 1/Z1` has poles there: `Y1 = r s / (s^2 + u) + Y2`, a shunt branch `L2 = 1/r` in
//!    series with `C2 = r/u`.
//! 3. `Z2 = 1/Y2` has a pole at infinity: `Z2 = L3 s + Z3`, and `L1 L2 + L2 L3 + L3 L1 = 0`, so
//!    one of `L1`, `L3` is negative.
//! 4. `Z3` is positive real of degree `deg Z - 2`; it is realized in turn.
//!
//! The T of `L1`, `L2`, `L3` is built as perfectly coupled inductors `Lp = L1 + L2`,
//! `Ls = L2 + L3`, `M = L2` (see [`super::network::BruneSection`]). When `u` is irrational the
//! cycle runs on its `f64` rounding: the expected factors `s^2 + u` are divided out and their tiny
//! remainders dropped, `L3` is set from the closure relation, and the network is verified to a
//! tolerance.
//!
//! # References
//! - O. Brune, J. Math. Phys. 10 (1931), 191-236.
//! - E. A. Guillemin, "Synthesis of Passive Networks" (1957), ch. 9.

use super::ladder::Engine;
use super::{
    inv, pole_at_infinity, remove_jw_pole, require_positive, times_s, BruneSection, Network,
    RealizationError, Rf,
};
use crate::number::Rational;
use num_traits::{One, Zero};

/// One Brune cycle on the minimum function `zm` at `u = w1^2` with `L1 = X1 / w1`.
pub(crate) fn cycle(
    engine: &mut Engine,
    zm: Rf,
    u: Rational,
    l1: Rational,
) -> Result<Network, RealizationError> {
    let method = engine.method;
    let exact = engine.exact;
    let z1 = zm - times_s(&l1);
    let y1 = inv(&z1)?;
    let (r, y2) = remove_jw_pole(&y1, &u, exact, method)?;
    require_positive(
        &r,
        method,
        "brune: the shunt branch at the minimum frequency",
        "L2",
    )?;
    let one = Rational::one();
    let l2 = &one / &r;
    let c2 = &r / &u;
    if y2.is_zero() {
        return Err(RealizationError::NotRealizable {
            method,
            reason: "brune: nothing is left after the shunt branch".into(),
        });
    }
    let z2 = inv(&y2)?;
    let computed_l3 =
        pole_at_infinity(&z2, method)?.ok_or_else(|| RealizationError::NotRealizable {
            method,
            reason: "brune: the remainder has no pole at infinity".into(),
        })?;
    // The closure relation fixes L3 = -L1 L2 / (L1 + L2).
    let l3 = if exact {
        computed_l3.clone()
    } else {
        // Exactly from the rounded L1 and L2, so that the coupling is exactly perfect.
        -(&l1 * &l2) / (&l1 + &l2)
    };
    let z3 = z2 - times_s(&computed_l3);
    let load = if z3.is_zero() {
        Network::short()
    } else {
        let z3 = if exact { z3 } else { super::round_rf(&z3)? };
        engine.realize_z(z3)?
    };
    let section = BruneSection {
        l1,
        l2,
        l3,
        c2,
        load,
        rounded: !exact,
    };
    if !section.is_physical() && exact {
        return Err(RealizationError::NotRealizable {
            method,
            reason: "brune: the T of inductors is not realizable by coupled inductors".into(),
        });
    }
    if !exact {
        // Closure holds by construction; check the signs.
        if section.primary() < Rational::zero() || section.secondary() < Rational::zero() {
            return Err(RealizationError::NotRealizable {
                method,
                reason: "brune: negative winding inductance".into(),
            });
        }
    }
    engine.notes.push(format!(
        "brune: a section at w1 = {} rad/s with L1 = {}, L2 = {}, L3 = {}, C2 = {}",
        crate::number::format_f64(crate::number::rational_to_f64(&u).sqrt(), 6),
        crate::number::fmt_value(&section.l1),
        crate::number::fmt_value(&section.l2),
        crate::number::fmt_value(&section.l3),
        crate::number::fmt_value(&section.c2)
    ));
    Ok(Network::Brune(Box::new(section)))
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::super::{realize, Method, Network};
    use crate::number::ratio;

    #[test]
    fn brune_realizes_a_textbook_minimum_function() {
        // Z = (s^2 + s + 1)/(s^2 + s + 4): Re Z(jw) = (w^2 - 2)^2 / |D|^2, a minimum at w^2 = 2.
        let z = rfi(&[1, 1, 1], &[1, 1, 4]);
        let r = realize(&z, Method::Brune).unwrap();
        assert!(r.verification.is_exact(), "{:?}", r.verification);
        let Network::Brune(b) = &r.network else {
            panic!("{}", r.network)
        };
        assert_eq!(b.l1, ratio(1, 2));
        assert!(b.is_physical());
        assert_eq!(r.network.brune_sections(), 1);
    }

    #[test]
    fn brune_realizes_three_touches_at_irrational_frequencies() {
        // Re Z(jw) = (u^3 - 10 u^2 + 17 u - 4)^2 / |D(jw)|^2 with u = w^2: three touches at
        // irrational u. The cycles run on roundings; a remainder's real part a rounding below zero
        // is not a verdict ("Re Z(jw) = -2.6e-14 < 0" before).
        let z = rfi(&[1, 3, 7, 12, 11, 9, 1], &[1, 3, 22, 12, 41, 9, 16]);
        assert!(crate::passivity::is_positive_real(&z).positive_real);
        let r = realize(&z, Method::Brune).unwrap();
        assert!(!r.verification.is_exact());
        assert!(r.verification.error() <= super::super::APPROXIMATE_TOLERANCE);
        assert_eq!(r.network.brune_sections(), 3, "{}", r.network);
        // No resistor of rounding noise (1e-33) between the sections.
        for e in r.network.elements() {
            assert!(
                crate::number::rational_to_f64(&e.value) > 1e-9,
                "{}",
                r.network
            );
        }
    }
}
