//! Cauer's first and second forms: continued fractions at infinity and at zero.
//!
//! Starting from `W = Z` (an impedance arm), each step removes exactly one term from `W` and
//! inverts the remainder, alternating between series impedance arms and shunt admittance arms:
//!
//! ```text
//! Cauer I  (at s = inf):  W = a s + W'    or, without a pole there,  W = W(inf) + W'
//! Cauer II (at s = 0):    W = a / s + W'  or, without a pole there,  W = W(0) + W'
//! ```
//!
//! In an impedance arm `a s` is a series inductor `L = a`, `a / s` a series capacitor `C = 1/a`,
//! a constant `R`; in an admittance arm `a s` is a shunt capacitor `C = a`, `a / s` a shunt
//! inductor `L = 1/a`, a constant a shunt resistor `R = 1/c`. A constant is removed only when it
//! is the smaller of `W(0)` and `W(inf)` (else the remainder would not be positive real); otherwise
//! the arm is left empty and the inverted function, whose end values are reciprocal, removes it:
//! so the first form of an RL impedance begins with a shunt resistor `R = Z(inf)`. For LC functions only poles are
//! removed (`Z = L1 s + 1/(C2 s + 1/(L3 s + ...))`); for RC and RL functions poles and constants
//! alternate. Every step is exact over the rationals; a non-positive coefficient is refused.
//!
//! # References
//! - W. Cauer, Arch. Elektrotech. 17 (1926), 355-388.
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis" (1960), ch. 5-6.

use super::{
    build_ladder, cst, inv, pole_at_infinity, pole_at_zero, require_positive, times_s,
    value_at_infinity, value_at_zero, Method, Network, RealizationError, Rf,
};
use crate::number::Rational;
use num_traits::{One, Zero};

/// Which Cauer form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CauerForm {
    /// Expansion at infinity.
    First,
    /// Expansion at zero.
    Second,
}

/// Realizes `z` in Cauer's first or second form (see the module documentation).
pub fn cauer(z: &Rf, form: CauerForm) -> Result<(Network, bool, Vec<String>), RealizationError> {
    let method = match form {
        CauerForm::First => Method::Cauer1,
        CauerForm::Second => Method::Cauer2,
    };
    let mut w = z.clone();
    let mut is_z = true;
    let mut arms: Vec<(bool, Vec<Network>)> = Vec::new();
    let mut step = 0usize;
    let one = Rational::one();
    loop {
        step += 1;
        if step > 4096 {
            return Err(RealizationError::NotRealizable {
                method,
                reason: "the continued fraction does not terminate".into(),
            });
        }
        let arm = if is_z { "Z" } else { "Y" };
        let mut part = None;
        match form {
            CauerForm::First => {
                if let Some(a) = pole_at_infinity(&w, method).map_err(|e| midway(e, step, form))? {
                    require_positive(
                        &a,
                        method,
                        format!("removing the pole at infinity of {arm} (step {step})"),
                        if is_z { "L" } else { "C" },
                    )?;
                    part = Some(if is_z {
                        Network::l(a.clone())
                    } else {
                        Network::c(a.clone())
                    });
                    w = w - times_s(&a);
                } else {
                    let c = value_at_infinity(&w).expect("no pole at infinity");
                    // Only the smaller end value can be removed and leave a positive-real
                    // remainder; otherwise the next (inverted) arm removes it.
                    let smaller = value_at_zero(&w).map(|c0| c <= c0).unwrap_or(true);
                    if !c.is_zero() && smaller {
                        require_positive(
                            &c,
                            method,
                            format!("removing the constant {arm}(inf) (step {step})"),
                            "R",
                        )?;
                        part = Some(Network::r(if is_z { c.clone() } else { &one / &c }));
                        w = w - cst(c);
                    }
                }
            }
            CauerForm::Second => {
                if let Some(a) = pole_at_zero(&w, method).map_err(|e| midway(e, step, form))? {
                    require_positive(
                        &a,
                        method,
                        format!("removing the pole at zero of {arm} (step {step})"),
                        if is_z { "C" } else { "L" },
                    )?;
                    part = Some(if is_z {
                        Network::c(&one / &a)
                    } else {
                        Network::l(&one / &a)
                    });
                    w = super::minus_pole_at_zero(&w, &a)?;
                } else {
                    let c = value_at_zero(&w).expect("no pole at zero");
                    let smaller = value_at_infinity(&w).map(|ci| c <= ci).unwrap_or(true);
                    if !c.is_zero() && smaller {
                        require_positive(
                            &c,
                            method,
                            format!("removing the constant {arm}(0) (step {step})"),
                            "R",
                        )?;
                        part = Some(Network::r(if is_z { c.clone() } else { &one / &c }));
                        w = w - cst(c);
                    }
                }
            }
        }
        let removed = part.is_some();
        arms.push((is_z, part.into_iter().collect()));
        if w.is_zero() {
            break;
        }
        if !removed && arms.len() >= 2 && arms[arms.len() - 2].1.is_empty() {
            return Err(RealizationError::NotRealizable {
                method,
                reason: format!(
                    "step {step}: nothing to remove at {}",
                    if form == CauerForm::First {
                        "infinity"
                    } else {
                        "zero"
                    }
                ),
            });
        }
        w = inv(&w)?;
        is_z = !is_z;
    }
    Ok((build_ladder(arms, None), true, Vec::new()))
}

/// A remainder that is not positive real after the first step means the form does not apply
/// to this (positive-real) function, not that the function is not positive real: a Cauer form
/// realizes LC, RC and RL functions. A Butterworth input impedance,
/// `(2s^3 + 2s^2 + 2s + 1)/(2s^2 + 2s + 1)`, leaves `2s^3/(2s^2 + 2s + 1)` after its constant at
/// zero, whose reciprocal has a triple pole there.
fn midway(e: RealizationError, step: usize, form: CauerForm) -> RealizationError {
    let method = match form {
        CauerForm::First => Method::Cauer1,
        CauerForm::Second => Method::Cauer2,
    };
    match e {
        RealizationError::NotPositiveReal { reason, .. } if step > 1 => {
            RealizationError::NotRealizable {
                method,
                reason: format!(
                    "step {step}: the remainder has {reason}, so Cauer's {} form does not apply \
                     (it realizes LC, RC and RL functions; for this one use `ladder`, `brune` or \
                     `bott_duffin`)",
                    if form == CauerForm::First {
                        "first"
                    } else {
                        "second"
                    }
                ),
            }
        }
        e => e,
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::super::{realize, Method, RealizationError};

    #[test]
    fn lc_cauer_forms() {
        // Z = (s^4 + 4 s^2 + 3) / (s^3 + 2 s): Cauer I gives L1 = 1, C2 = 1/2, L3 = 4, C4 = 1/6.
        let z = rfi(&[1, 0, 4, 0, 3], &[1, 0, 2, 0]);
        let r = realize(&z, Method::Cauer1).unwrap();
        assert!(r.verification.is_exact());
        assert_eq!(r.network.to_string(), "L(1) + (C(1/2) || (L(4) + C(1/6)))");
        let r2 = realize(&z, Method::Cauer2).unwrap();
        assert!(r2.verification.is_exact());
    }

    #[test]
    fn a_form_that_does_not_apply_is_not_called_not_positive_real() {
        // The Butterworth input impedance is positive real; Cauer II stops at step 2.
        let z = rfi(&[2, 2, 2, 1], &[2, 2, 1]);
        let e = realize(&z, Method::Cauer2).unwrap_err();
        assert!(matches!(e, RealizationError::NotRealizable { .. }), "{e:?}");
        assert!(e.to_string().contains("does not apply"), "{e}");
        // The first form realizes it (L 1, C 2, L 1, R 1).
        assert!(realize(&z, Method::Cauer1).is_ok());
    }

    #[test]
    fn cauer_refuses_a_negative_step() {
        // Z = (s^2 - s + 1)/(s + 1) is not positive real: Cauer I needs L = 1, then Y = (s+1)/(-2s+1).
        let z = rfi(&[1, -1, 1], &[1, 1]);
        let e = realize(&z, Method::Cauer1).unwrap_err();
        assert!(e.to_string().contains("non-positive"), "{e}");
    }
}
