//! The matrix sign function (`f64`).
//!
//! For `A` with no eigenvalue on the imaginary axis, `sign(A) = A (A^2)^{-1/2}` has the same
//! invariant subspaces as `A`, with eigenvalue `-1` on the stable one and `+1` on the unstable
//! one, so `(I - sign(A)) / 2` projects onto the stable invariant subspace. It is computed by
//! Newton's iteration with determinant scaling,
//!
//! $$
//! Z_0 = A, \qquad Z_{k+1} = \tfrac12 \left(c_k Z_k + (c_k Z_k)^{-1}\right),
//! \qquad c_k = |\det Z_k|^{-1/n},
//! $$
//!
//! the scaling dropped once the iterates settle (relative change below `1e-2`). Convergence is
//! global and quadratic; an eigenvalue on or near the axis shows as a failure to converge in 100
//! steps ([`ReductionError::SignNoConvergence`]). It serves the stable/unstable decomposition
//! ([`super::decompose`]) and the Riccati equations ([`super::riccati`]).
//!
//! # References
//! - J. D. Roberts, "Linear model reduction and solution of the algebraic Riccati equation by
//!   use of the sign function", Int. J. Control 32 (1980; report of 1971).
//! - R. Byers, "Solving the algebraic Riccati equation with the matrix sign function", Linear
//!   Algebra Appl. 85 (1987).
//! - N. J. Higham, "Functions of Matrices", SIAM (2008), chapter 5.

use super::ReductionError;
use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;

fn norm1(m: &Mat<f64>) -> f64 {
    (0..m.ncols())
        .map(|j| (0..m.nrows()).map(|i| m[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Computes `sign(A)`.
pub fn matrix_sign(a: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    let n = a.nrows();
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    let mut z = a.clone();
    let mut scale = true;
    let mut last = f64::INFINITY;
    let tol = 1e3 * n as f64 * f64::EPSILON;
    for it in 0..100 {
        let lu = z.partial_piv_lu();
        let c = if scale {
            let u = lu.U();
            let logdet: f64 = (0..n).map(|i| u[(i, i)].abs().ln()).sum();
            (-logdet / n as f64).exp()
        } else {
            1.0
        };
        if !c.is_finite() || c == 0.0 {
            return Err(ReductionError::SignNoConvergence { iterations: it });
        }
        let zinv = lu.inverse();
        let next = Mat::from_fn(n, n, |i, j| 0.5 * (c * z[(i, j)] + zinv[(i, j)] / c));
        let diff = norm1(&(&next - &z)) / norm1(&next);
        if !diff.is_finite() {
            return Err(ReductionError::SignNoConvergence { iterations: it });
        }
        z = next;
        if diff < 1e-2 {
            scale = false;
        }
        // Stop at convergence, or when rounding stops the decrease near convergence.
        if diff <= tol || (diff < 1e-6 && diff >= last) {
            return Ok(z);
        }
        last = diff;
    }
    Err(ReductionError::SignNoConvergence { iterations: 100 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_of_a_mixed_matrix() {
        // Eigenvalues -1, -2 +- 3j, 0.5, 4.
        let a = Mat::from_fn(5, 5, |i, j| match (i, j) {
            (0, 0) => -1.0,
            (1, 1) | (2, 2) => -2.0,
            (1, 2) => 3.0,
            (2, 1) => -3.0,
            (3, 3) => 0.5,
            (4, 4) => 4.0,
            (0, 4) => 2.0,
            (1, 3) => 1.0,
            _ => 0.0,
        });
        let s = matrix_sign(&a).unwrap();
        let s2 = &s * &s - Mat::<f64>::identity(5, 5);
        assert!(s2.norm_max() < 1e-12);
        let comm = &s * &a - &a * &s;
        assert!(comm.norm_max() < 1e-12);
        let trace: f64 = (0..5).map(|i| s[(i, i)]).sum();
        assert!(
            (trace + 1.0).abs() < 1e-12,
            "3 stable, 2 unstable eigenvalues"
        );
    }
}
