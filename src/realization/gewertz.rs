//! Gewertz's construction: the impedance with a prescribed denominator and real part.
//!
//! Given a Hurwitz denominator `D(s)` of degree `n` and the real part on the imaginary axis as
//! `Re Z(jw) = A(w^2) / |D(jw)|^2` with `A(u) >= 0` for `u >= 0` and `deg A <= n`, the numerator
//! `N(s) = n_0 + ... + n_n s^n` solves the linear system
//!
//! ```text
//! Ev[ N(s) D(-s) ] = A(-s^2),
//! ```
//!
//! `n + 1` equations (the coefficients of `s^0, s^2, ..., s^(2n)`) in the `n + 1` unknowns, solved
//! exactly by Gaussian elimination over the rationals. `Z = N / D` is then positive real: it is
//! analytic in the closed right half plane and its real part on the axis is `A / |D|^2 >= 0`. With
//! a double root of `A` at `u1 > 0` it is a *minimum function* (`Re Z(j sqrt(u1)) = 0`), the input
//! of Brune's and Bott-Duffin's cycles; the tests and benchmarks build their cases this way.
//!
//! # References
//! - C. M. Gewertz, "Synthesis of a finite, four-terminal network from its prescribed driving-point
//!   functions and transfer function", J. Math. Phys. 12 (1933).
//! - E. A. Guillemin, "Synthesis of Passive Networks" (1957), ch. 9.

use super::{rf, RealizationError, Rf, P};
use crate::number::Rational;
use num_traits::{One, Zero};

/// The impedance `N / D` whose real part on the axis is `A(w^2) / |D(jw)|^2` (see the module
/// documentation). `a` is `A(u)` in ascending powers of `u`. Errors when the system is singular
/// (`D` and `D(-s)` share a factor) or `deg A > deg D`.
pub fn gewertz(d: &P, a: &P) -> Result<Rf, RealizationError> {
    let n = d
        .degree()
        .ok_or_else(|| RealizationError::Poly("zero denominator".into()))?;
    let bad = |reason: &str| RealizationError::NotRealizable {
        method: super::Method::Auto,
        reason: format!("gewertz: {reason}"),
    };
    if a.degree().unwrap_or(0) > n {
        return Err(bad(
            "the real part's numerator has a degree above the denominator's",
        ));
    }
    // Row j: coefficient of s^(2j) of N(s) D(-s) = sum_k n_k d_(2j-k) (-1)^(2j-k).
    let mut m: Vec<Vec<Rational>> = Vec::with_capacity(n + 1);
    for j in 0..=n {
        let mut row = vec![Rational::zero(); n + 2];
        for (k, cell) in row.iter_mut().enumerate().take(n + 1) {
            let Some(l) = (2 * j).checked_sub(k) else {
                continue;
            };
            let c = d.coeff(l);
            *cell = if l % 2 == 1 { -c } else { c };
        }
        // A(-x) at x^j: A_j (-1)^j.
        let aj = a.coeff(j);
        row[n + 1] = if j % 2 == 1 { -aj } else { aj };
        m.push(row);
    }
    // Gaussian elimination with exact pivots.
    for col in 0..=n {
        let piv = (col..=n)
            .find(|&r| !m[r][col].is_zero())
            .ok_or_else(|| bad("the linear system is singular (D(s) and D(-s) share a factor)"))?;
        m.swap(col, piv);
        let p = m[col][col].clone();
        for x in m[col].iter_mut() {
            *x = &*x / &p;
        }
        for r in 0..=n {
            if r != col && !m[r][col].is_zero() {
                let f = m[r][col].clone();
                let pivot_row = m[col].clone();
                for (x, y) in m[r].iter_mut().zip(pivot_row.iter()) {
                    *x -= &f * y;
                }
            }
        }
    }
    let num: Vec<Rational> = (0..=n).map(|k| m[k][n + 1].clone()).collect();
    let _ = Rational::one();
    rf(P::from_ascending(num), d.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    #[test]
    fn the_real_part_is_the_prescribed_one() {
        // D = (s + 1)(s + 2), A(u) = (u - 1)^2: Re Z(jw) = (w^2 - 1)^2 / |D(jw)|^2.
        let d = P::from_descending(vec![rat(1), rat(3), rat(2)]);
        let a = P::from_ascending(vec![rat(1), rat(-2), rat(1)]);
        let z = gewertz(&d, &a).unwrap();
        for w in [0.3, 1.0, 2.0, 7.0] {
            let v = z.map_f64().eval_jw(w).re;
            let dd = d
                .map_f64()
                .eval_complex(num_complex::Complex64::new(0.0, w))
                .norm_sqr();
            let want = (w * w - 1.0).powi(2) / dd;
            assert!((v - want).abs() < 1e-12, "{w}: {v} vs {want}");
        }
    }
}
