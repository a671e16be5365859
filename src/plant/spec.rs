//! The band-reject specification of the flagship example (report appendix C.1, eq. 39).
//!
//! # Function
//! ```text
//! BR(s) = [ (s/(alpha tau1) + 1) (s/(tau2/alpha) + 1) / ((s/tau1 + 1) (s/tau2 + 1)) ]^n
//!       = [ (s + alpha tau1) (s + tau2/alpha) / ((s + tau1) (s + tau2)) ]^n
//! ```
//!
//! The two forms are equal because `(alpha tau1)(tau2/alpha) = tau1 tau2`, so the gain is 1 at
//! `s = 0` and at infinity. The report's `tau1 = 0.1` and `tau2 = 5` act as corner *frequencies*
//! in rad/s (the function is written with `s/tau1`), not as time constants: the notch spans
//! roughly `tau1..tau2` rad/s and is deepest at `sqrt(tau1 tau2)`. With `tau1 = 0.1, tau2 = 5,
//! alpha = 6, n = 2` it is `[(s + 3/5)(s + 5/6) / ((s + 1/10)(s + 5))]^2` (`docs/errata.md`). Eq. 43
//! prints it with `s` replaced by 1: a typo.
//!
//! This module holds the specification as data with `f64` evaluation; the exact polynomial form
//! belongs to the synthesis layer.
//!
//! # References
//! - Report appendix C.1, eq. 39-40; `docs/errata.md` ("Band reject").

use super::{positive, PlantError, TransferFunction};
use num_complex::Complex64;

/// The band-reject function of eq. 39.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandReject {
    /// Lower corner, rad/s.
    pub tau1: f64,
    /// Upper corner, rad/s.
    pub tau2: f64,
    /// Slope factor (> 1 for a notch).
    pub alpha: f64,
    /// Order (the power the section is raised to).
    pub n: u32,
}

impl BandReject {
    /// Builds a band reject; needs `0 < tau1 < tau2`, `alpha > 1`, `n >= 1`.
    pub fn new(tau1: f64, tau2: f64, alpha: f64, n: u32) -> Result<Self, PlantError> {
        positive("tau1", tau1)?;
        positive("tau2", tau2)?;
        if tau2 <= tau1 {
            return Err(PlantError::InvalidParameter {
                name: "tau2",
                value: tau2,
                expected: "greater than tau1",
            });
        }
        if !(alpha.is_finite() && alpha > 1.0) {
            return Err(PlantError::InvalidParameter {
                name: "alpha",
                value: alpha,
                expected: "finite and > 1",
            });
        }
        if n == 0 {
            return Err(PlantError::InvalidParameter {
                name: "n",
                value: 0.0,
                expected: "at least 1",
            });
        }
        Ok(BandReject {
            tau1,
            tau2,
            alpha,
            n,
        })
    }

    /// The flagship specification: tau1 = 0.1, tau2 = 5, alpha = 6, n = 2.
    pub fn flagship() -> Self {
        BandReject {
            tau1: 0.1,
            tau2: 5.0,
            alpha: 6.0,
            n: 2,
        }
    }

    /// The rejected band `(tau1, tau2)`, rad/s.
    pub fn band(&self) -> (f64, f64) {
        (self.tau1, self.tau2)
    }

    /// The zeros of one section, `-alpha tau1` and `-tau2/alpha` (each of multiplicity `n`).
    pub fn zeros(&self) -> [f64; 2] {
        [-self.alpha * self.tau1, -self.tau2 / self.alpha]
    }

    /// The poles of one section, `-tau1` and `-tau2` (each of multiplicity `n`).
    pub fn poles(&self) -> [f64; 2] {
        [-self.tau1, -self.tau2]
    }

    /// `BR(s)` at a complex point.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        let [z1, z2] = self.zeros();
        let [p1, p2] = self.poles();
        let section = (s - z1) * (s - z2) / ((s - p1) * (s - p2));
        section.powu(self.n)
    }

    /// `BR(jw)`.
    pub fn response(&self, w: f64) -> Complex64 {
        self.eval(Complex64::new(0.0, w))
    }

    /// The frequency of the deepest attenuation, `sqrt(tau1 tau2)` rad/s.
    pub fn notch_frequency(&self) -> f64 {
        (self.tau1 * self.tau2).sqrt()
    }

    /// `BR` as a transfer function with monic numerator and denominator (descending).
    pub fn transfer_function(&self) -> TransferFunction {
        let [z1, z2] = self.zeros();
        let [p1, p2] = self.poles();
        let num_section = vec![1.0, -(z1 + z2), z1 * z2];
        let den_section = vec![1.0, -(p1 + p2), p1 * p2];
        let mut num = vec![1.0];
        let mut den = vec![1.0];
        for _ in 0..self.n {
            num = super::tf::poly_mul(&num, &num_section);
            den = super::tf::poly_mul(&den, &den_section);
        }
        TransferFunction { num, den }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flagship_factors_match_notes() {
        let b = BandReject::flagship();
        let [z1, z2] = b.zeros();
        assert!((z1 + 0.6).abs() < 1e-15 && (z2 + 5.0 / 6.0).abs() < 1e-15);
        // The two printed forms of eq. 39 agree.
        let s = Complex64::new(0.3, 0.8);
        let eq39 = ((s / (b.alpha * b.tau1) + 1.0) * (s / (b.tau2 / b.alpha) + 1.0)
            / ((s / b.tau1 + 1.0) * (s / b.tau2 + 1.0)))
            .powu(2);
        assert!((eq39 - b.eval(s)).norm() < 1e-12);
        assert!((b.transfer_function().eval(s) - b.eval(s)).norm() < 1e-12);
    }

    #[test]
    fn unit_gain_outside_the_band_and_a_notch_inside() {
        let b = BandReject::flagship();
        assert!((b.response(1e-6).norm() - 1.0).abs() < 1e-4);
        assert!((b.response(1e6).norm() - 1.0).abs() < 1e-4);
        let depth = b.response(b.notch_frequency()).norm();
        // Each section at sqrt(0.5) rad/s: |(j w + 0.6)(j w + 5/6)| / |(j w + 0.1)(j w + 5)|.
        let w = 0.5f64.sqrt();
        let sec =
            ((w * w + 0.36) * (w * w + 25.0 / 36.0) / ((w * w + 0.01) * (w * w + 25.0))).sqrt();
        assert!((depth - sec * sec).abs() < 1e-12);
        assert!(depth < 0.1, "{depth}");
    }

    #[test]
    fn invalid_specs_are_rejected() {
        assert!(BandReject::new(5.0, 0.1, 6.0, 2).is_err());
        assert!(BandReject::new(0.1, 5.0, 0.5, 2).is_err());
        assert!(BandReject::new(0.1, 5.0, 6.0, 0).is_err());
    }
}
