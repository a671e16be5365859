//! Specification functions for desired responses: gains, lead-lag factors and the report's
//! band-reject function (eq. 39), all exact.
//!
//! - gain: `k`;
//! - lead-lag: `(tau_z s + 1) / (tau_p s + 1)` (a lead when `tau_z > tau_p`);
//! - band reject, eq. 39:
//!   `BR(s) = [ (s/(alpha tau1) + 1)(s/(tau2/alpha) + 1) / ((s/tau1 + 1)(s/tau2 + 1)) ]^n`.
//!   With the report's `tau1 = 0.1`, `tau2 = 5`, `alpha = 6`, `n = 2` (read as the exact decimals
//!   they are) this is `[(s + 3/5)(s + 5/6) / ((s + 1/10)(s + 5))]^2`: unit gain at `s = 0` and
//!   `s = inf` and attenuation between the corners. The formula divides `s` by `tau1` and `tau2`,
//!   so despite their names they are corner *frequencies* (0.1 and 5 rad/s, the band the report
//!   attenuates, C.1); the zeros sit `alpha` inside them (`6 tau1 = 3/5`, `tau2/6 = 5/6`). Eq. 43
//!   prints the function with `s` replaced by 1, a typo (docs/errata.md).
//!
//! The desired response of the flagship is `BR / Z_p` (eq. 40): the natural response `1 / Z_p`
//! shaped by the band reject.
//!
//! # References
//! - The report, appendix C.1, eq. 39-40; docs/errata.md.

use crate::number::Rational;
use crate::poly::{Poly, RationalFunction};
use num_traits::{One, Signed};

type Rf = RationalFunction<Rational>;

/// Errors of the specification builders.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SpecError {
    /// A parameter that must be positive is not.
    NonPositiveParameter {
        /// Its name.
        name: &'static str,
    },
    /// The order `n` of the band reject is zero.
    ZeroOrder,
}

impl std::fmt::Display for SpecError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpecError::NonPositiveParameter { name } => write!(f, "{name} must be positive"),
            SpecError::ZeroOrder => write!(f, "the band-reject order n must be at least 1"),
        }
    }
}

impl std::error::Error for SpecError {}

fn positive(x: &Rational, name: &'static str) -> Result<(), SpecError> {
    if x.is_positive() {
        Ok(())
    } else {
        Err(SpecError::NonPositiveParameter { name })
    }
}

/// The constant gain `k`.
pub fn gain(k: Rational) -> Rf {
    RationalFunction::constant(k)
}

/// `tau s + 1`.
fn first_order(tau: &Rational) -> Poly<Rational> {
    Poly::from_ascending(vec![Rational::one(), tau.clone()])
}

/// The lead-lag factor `(tau_zero s + 1) / (tau_pole s + 1)`.
pub fn lead_lag(tau_zero: &Rational, tau_pole: &Rational) -> Result<Rf, SpecError> {
    positive(tau_zero, "tau_zero")?;
    positive(tau_pole, "tau_pole")?;
    Ok(RationalFunction::new(first_order(tau_zero), first_order(tau_pole)).expect("nonzero"))
}

/// The parameters of the band reject of eq. 39.
#[derive(Debug, Clone, PartialEq)]
pub struct BandReject {
    /// `tau1`, the lower limit of the band (the report: 0.1).
    pub tau1: Rational,
    /// `tau2`, the upper limit of the band (the report: 5).
    pub tau2: Rational,
    /// `alpha`, the slope factor (the report: 6).
    pub alpha: Rational,
    /// `n`, the filter order (the report: 2).
    pub n: u32,
}

impl BandReject {
    /// The report's values: `tau1 = 1/10`, `tau2 = 5`, `alpha = 6`, `n = 2`.
    pub fn report() -> Self {
        BandReject {
            tau1: Rational::new(1.into(), 10.into()),
            tau2: Rational::from_integer(5.into()),
            alpha: Rational::from_integer(6.into()),
            n: 2,
        }
    }

    /// `BR(s)` of eq. 39, exactly.
    pub fn function(&self) -> Result<Rf, SpecError> {
        positive(&self.tau1, "tau1")?;
        positive(&self.tau2, "tau2")?;
        positive(&self.alpha, "alpha")?;
        if self.n == 0 {
            return Err(SpecError::ZeroOrder);
        }
        let one = Rational::one();
        // s / c + 1 = (1/c) s + 1.
        let term = |c: Rational| first_order(&(&one / c));
        let num = &term(&self.alpha * &self.tau1) * &term(&self.tau2 / &self.alpha);
        let den = &term(self.tau1.clone()) * &term(self.tau2.clone());
        let base = RationalFunction::new(num, den).expect("nonzero");
        Ok(base.pow(self.n as i32).expect("nonzero base"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};

    #[test]
    fn report_band_reject_is_the_notes_closed_form() {
        let br = BandReject::report().function().unwrap();
        let lin = |a: Rational| Poly::from_ascending(vec![a, rat(1)]);
        let num = &lin(ratio(3, 5)) * &lin(ratio(5, 6));
        let den = &lin(ratio(1, 10)) * &lin(rat(5));
        let expect = RationalFunction::new(num, den).unwrap().pow(2).unwrap();
        assert_eq!(br, expect);
        // Unit gain at 0 and infinity; attenuation in the band.
        assert!((br.eval_jw(0.0).norm() - 1.0).abs() < 1e-12);
        assert!(br.eval_jw(0.7).norm() < 0.5);
    }

    #[test]
    fn lead_lag_and_errors() {
        let f = lead_lag(&rat(2), &ratio(1, 2)).unwrap();
        assert!((f.eval_jw(1e6).norm() - 4.0).abs() < 1e-3);
        assert!(lead_lag(&rat(0), &rat(1)).is_err());
        let mut b = BandReject::report();
        b.n = 0;
        assert_eq!(b.function(), Err(SpecError::ZeroOrder));
        assert_eq!(gain(rat(3)), RationalFunction::constant(rat(3)));
    }
}
