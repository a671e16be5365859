//! The positive-real Riccati equations (`f64`).
//!
//! Positive-real balancing (Desai and Pal) needs the minimal solutions of
//!
//! $$
//! A P + P A^T + (P C^T - B) R^{-1} (P C^T - B)^T = 0, \qquad
//! A^T Q + Q A + (Q B - C^T) R^{-1} (Q B - C^T)^T = 0, \qquad R = D + D^T > 0.
//! $$
//!
//! Both have the form `F X + X F^T + X G X + H = 0` with `G, H >= 0`: for `P`,
//! `F = A - B R^{-1} C`, `G = C^T R^{-1} C`, `H = B R^{-1} B^T`; for `Q`, `F = (A - B R^{-1} C)^T`,
//! `G = B R^{-1} B^T`, `H = C^T R^{-1} C`. The minimal solution is the stabilizing one
//! (`F + X G` stable; in the scalar case it is the smaller root). It spans the stable invariant
//! subspace `[I; X]` of the Hamiltonian
//!
//! $$
//! \mathcal H = \begin{bmatrix} F^T & G \\\\ -H & -F \end{bmatrix},
//! $$
//!
//! found with the matrix sign function `W = sign(H)` ([`super::sign`]) as the least-squares
//! solution of `[W_12; W_22 + I] X = -[W_11 + I; W_21]` (Roberts; Byers). Two Newton steps
//! (Kleinman), each a Lyapunov equation `(F + X G) E + E (F + X G)^T = -Res(X)` solved by
//! Bartels-Stewart, polish the result; the relative residual is checked. An imaginary-axis
//! eigenvalue of the Hamiltonian (the system is not strictly positive real) makes the sign
//! iteration or the check fail.
//!
//! # References
//! - U. B. Desai, D. Pal, "A transformation approach to stochastic model reduction", IEEE TAC 29
//!   (1984).
//! - R. Byers, Linear Algebra Appl. 85 (1987); D. L. Kleinman, "On an iterative technique for
//!   Riccati equation computations", IEEE TAC 13 (1968).

use super::lyapunov::solve_lyapunov;
use super::sign::matrix_sign;
use super::ReductionError;
use faer::prelude::SolveLstsq;
use faer::Mat;

/// The relative residual of `F X + X F^T + X G X + H = 0`.
#[allow(non_snake_case)]
pub fn riccati_residual(F: &Mat<f64>, G: &Mat<f64>, H: &Mat<f64>, X: &Mat<f64>) -> f64 {
    let res = F * X + X * F.transpose() + X * G * X + H;
    let scale = 2.0 * F.norm_l2() * X.norm_l2() + G.norm_l2() * X.norm_l2().powi(2) + H.norm_l2();
    res.norm_l2() / scale.max(f64::MIN_POSITIVE)
}

/// The stabilizing (minimal) solution of `F X + X F^T + X G X + H = 0`.
#[allow(non_snake_case)]
pub fn solve_positive_real_riccati(
    F: &Mat<f64>,
    G: &Mat<f64>,
    H: &Mat<f64>,
) -> Result<Mat<f64>, ReductionError> {
    let n = F.nrows();
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    let ham = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => F[(j, i)],
        (true, false) => G[(i, j - n)],
        (false, true) => -H[(i - n, j)],
        (false, false) => -F[(i - n, j - n)],
    });
    let w = matrix_sign(&ham)?;
    let lhs = Mat::from_fn(2 * n, n, |i, j| {
        if i < n {
            w[(i, j + n)]
        } else {
            w[(i, j + n)] + if i - n == j { 1.0 } else { 0.0 }
        }
    });
    let rhs = Mat::from_fn(2 * n, n, |i, j| {
        if i < n {
            -(w[(i, j)] + if i == j { 1.0 } else { 0.0 })
        } else {
            -w[(i, j)]
        }
    });
    let sol = lhs.qr().solve_lstsq(&rhs);
    let mut x = Mat::from_fn(n, n, |i, j| 0.5 * (sol[(i, j)] + sol[(j, i)]));
    // Newton (Kleinman) refinement.
    for _ in 0..2 {
        let res = F * &x + &x * F.transpose() + &x * G * &x + H;
        let fc = F + &x * G;
        let Ok(e) = solve_lyapunov(&fc, &res) else {
            break;
        };
        let next = &x + &e;
        if riccati_residual(F, G, H, &next) < riccati_residual(F, G, H, &x) {
            x = next;
        } else {
            break;
        }
    }
    let residual = riccati_residual(F, G, H, &x);
    if !residual.is_finite() || residual > 1e-8 {
        return Err(ReductionError::RiccatiFailed { residual });
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalar_case_takes_the_smaller_root() {
        // 2 f x + g x^2 + h = 0 with f = -3, g = 1, h = 5: x = 3 - 2 = 1 (the other root is 5).
        let m = |v: f64| Mat::from_fn(1, 1, |_, _| v);
        let x = solve_positive_real_riccati(&m(-3.0), &m(1.0), &m(5.0)).unwrap();
        assert!((x[(0, 0)] - 1.0).abs() < 1e-13, "{}", x[(0, 0)]);
    }
}
