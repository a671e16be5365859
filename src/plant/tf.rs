//! A small `f64` transfer function `N(s)/D(s)` with coefficients in descending powers.
//!
//! This is a numerical helper for this layer and `sim` (actuator impedances, filters); it only
//! evaluates, adds, multiplies and cancels a common root at the origin. Exact rational functions
//! live in `poly`; this type does not replace them and makes no claim about coprimality.
//!
//! # References
//! - Any text on polynomial arithmetic; Horner's rule for evaluation.

use super::PlantError;
use num_complex::Complex64;

/// `N(s)/D(s)` with `num = [n_k, ..., n_0]` and `den = [d_m, ..., d_0]` (descending powers).
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// Numerator coefficients, highest power first.
    pub num: Vec<f64>,
    /// Denominator coefficients, highest power first.
    pub den: Vec<f64>,
}

/// Multiplies two polynomials given in descending coefficients.
pub fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Adds two polynomials given in descending coefficients.
pub fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut out = vec![0.0; n];
    for (k, x) in a.iter().enumerate() {
        out[n - a.len() + k] += x;
    }
    for (k, y) in b.iter().enumerate() {
        out[n - b.len() + k] += y;
    }
    out
}

/// Evaluates a polynomial (descending coefficients) at a complex point by Horner's rule.
pub fn poly_eval(p: &[f64], s: Complex64) -> Complex64 {
    p.iter()
        .fold(Complex64::new(0.0, 0.0), |acc, c| acc * s + c)
}

/// Drops leading zero coefficients (keeps at least one).
fn trim(mut p: Vec<f64>) -> Vec<f64> {
    while p.len() > 1 && p[0] == 0.0 {
        p.remove(0);
    }
    if p.is_empty() {
        p.push(0.0);
    }
    p
}

impl TransferFunction {
    /// Builds `num/den`, dropping leading zeros; the denominator must not be identically zero and
    /// every coefficient must be finite.
    pub fn new(num: Vec<f64>, den: Vec<f64>) -> Result<Self, PlantError> {
        if num.iter().chain(&den).any(|c| !c.is_finite()) {
            return Err(PlantError::InvalidParameter {
                name: "coefficient",
                value: f64::NAN,
                expected: "finite",
            });
        }
        if den.iter().all(|&c| c == 0.0) {
            return Err(PlantError::ZeroDenominator);
        }
        Ok(TransferFunction {
            num: trim(num),
            den: trim(den),
        })
    }

    /// The constant `c`.
    pub fn constant(c: f64) -> Self {
        TransferFunction {
            num: vec![c],
            den: vec![1.0],
        }
    }

    /// Degree of the numerator.
    pub fn num_degree(&self) -> usize {
        self.num.len().saturating_sub(1)
    }

    /// Degree of the denominator.
    pub fn den_degree(&self) -> usize {
        self.den.len().saturating_sub(1)
    }

    /// Whether `deg N <= deg D`.
    pub fn is_proper(&self) -> bool {
        self.num_degree() <= self.den_degree()
    }

    /// The value at a complex point.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        poly_eval(&self.num, s) / poly_eval(&self.den, s)
    }

    /// The frequency response at `w` rad/s.
    pub fn response(&self, w: f64) -> Complex64 {
        self.eval(Complex64::new(0.0, w))
    }

    /// The product.
    pub fn mul(&self, other: &Self) -> Self {
        TransferFunction {
            num: poly_mul(&self.num, &other.num),
            den: poly_mul(&self.den, &other.den),
        }
    }

    /// The sum over the product of the denominators (no cancellation).
    pub fn add(&self, other: &Self) -> Self {
        TransferFunction {
            num: trim(poly_add(
                &poly_mul(&self.num, &other.den),
                &poly_mul(&other.num, &self.den),
            )),
            den: poly_mul(&self.den, &other.den),
        }
    }

    /// The difference `self - other`.
    pub fn sub(&self, other: &Self) -> Self {
        self.add(&other.scale(-1.0))
    }

    /// `c` times the function.
    pub fn scale(&self, c: f64) -> Self {
        TransferFunction {
            num: self.num.iter().map(|x| x * c).collect(),
            den: self.den.clone(),
        }
    }

    /// The reciprocal `D/N`; fails if the numerator is identically zero.
    pub fn recip(&self) -> Result<Self, PlantError> {
        TransferFunction::new(self.den.clone(), self.num.clone())
    }

    /// Divides numerator and denominator by `s` while both have a constant term that is zero or
    /// below `rel_tol` times their largest coefficient: the floating-point remnant of an exact
    /// pole-zero cancellation at the origin (e.g. in `Zp (1/BR - 1)`).
    pub fn cancel_origin(&self, rel_tol: f64) -> Self {
        let mut out = self.clone();
        let small = |p: &[f64]| {
            let scale = p.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            p.len() > 1 && p[p.len() - 1].abs() <= rel_tol * scale
        };
        while small(&out.num) && small(&out.den) {
            out.num.pop();
            out.den.pop();
        }
        out
    }

    /// Scales numerator and denominator so that the leading denominator coefficient is 1.
    pub fn normalized(&self) -> Self {
        let d0 = self.den[0];
        TransferFunction {
            num: self.num.iter().map(|x| x / d0).collect(),
            den: self.den.iter().map(|x| x / d0).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_agrees_with_pointwise_evaluation() {
        let a = TransferFunction::new(vec![1.0, 2.0], vec![1.0, 3.0, 2.0]).unwrap();
        let b = TransferFunction::new(vec![4.0], vec![1.0, 0.5]).unwrap();
        let s = Complex64::new(0.2, 1.7);
        assert!((a.mul(&b).eval(s) - a.eval(s) * b.eval(s)).norm() < 1e-12);
        assert!((a.add(&b).eval(s) - (a.eval(s) + b.eval(s))).norm() < 1e-12);
        assert!((a.sub(&b).eval(s) - (a.eval(s) - b.eval(s))).norm() < 1e-12);
        assert!((a.recip().unwrap().eval(s) - 1.0 / a.eval(s)).norm() < 1e-12);
    }

    #[test]
    fn origin_cancellation() {
        // s (s + 1) / (s (s + 2)) with a rounding remnant in both constant terms.
        let f = TransferFunction::new(vec![1.0, 1.0, 1e-17], vec![1.0, 2.0, -1e-17]).unwrap();
        let g = f.cancel_origin(1e-12);
        assert_eq!(g.num, vec![1.0, 1.0]);
        assert_eq!(g.den, vec![1.0, 2.0]);
        assert!(TransferFunction::new(vec![1.0], vec![0.0, 0.0]).is_err());
    }
}
