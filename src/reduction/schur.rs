//! The real Schur form `A = Q T Q^T` (`f64`).
//!
//! `Q` is orthogonal and `T` upper quasi-triangular: its diagonal holds 1x1 blocks (real
//! eigenvalues) and 2x2 blocks (pairs of complex conjugate eigenvalues, or occasionally a pair
//! of real ones the iteration left coupled). Every solver of this module that works "on the
//! Schur form" (Bartels-Stewart, Hammarling) walks these blocks.
//!
//! faer 0.24 computes a real Schur form inside its eigenvalue solver but does not export it
//! (`linalg::evd::schur::real_schur` is private to the crate). Two routes are used:
//! - small matrices (`n < EIGENVECTOR_SCHUR_MIN_ORDER`), and any matrix the second route
//!   declines: nalgebra's `Schur` (Hessenberg reduction and Francis double-shift QR, unblocked),
//!   cleaned so that entries below the first subdiagonal are zero and subdiagonal entries
//!   negligible against their diagonal neighbours (LAPACK's deflation test) are zero;
//! - larger matrices: an orthonormal basis of faer's eigenvectors (fast, blocked), with
//!   `T = Q^T A Q` formed explicitly and its accuracy checked
//!   ([`real_schur_from_eigenvectors`]); nalgebra's unblocked QR is far too slow at n = 800.
//!
//! # References
//! - G. H. Golub, C. F. Van Loan, "Matrix Computations", 4th ed., section 7.5 (the practical QR
//!   algorithm).

use super::ReductionError;
use faer::Mat;

/// A real Schur decomposition `A = Q T Q^T`.
#[derive(Debug, Clone)]
#[allow(non_snake_case)]
pub struct RealSchur {
    /// The orthogonal factor.
    pub Q: Mat<f64>,
    /// The upper quasi-triangular factor.
    pub T: Mat<f64>,
}

impl RealSchur {
    /// The diagonal blocks of `T` as `(start, size)` with size 1 or 2.
    pub fn blocks(&self) -> Vec<(usize, usize)> {
        blocks_of(&self.T)
    }

    /// The eigenvalues `(re, im)`, read from the diagonal blocks of `T`.
    pub fn eigenvalues(&self) -> Vec<(f64, f64)> {
        let t = &self.T;
        let mut out = Vec::with_capacity(t.nrows());
        for (k, size) in self.blocks() {
            if size == 1 {
                out.push((t[(k, k)], 0.0));
            } else {
                let (a, b, c, d) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
                let tr = 0.5 * (a + d);
                let disc = 0.25 * (a - d) * (a - d) + b * c;
                if disc >= 0.0 {
                    out.push((tr + disc.sqrt(), 0.0));
                    out.push((tr - disc.sqrt(), 0.0));
                } else {
                    out.push((tr, (-disc).sqrt()));
                    out.push((tr, -(-disc).sqrt()));
                }
            }
        }
        out
    }
}

/// The diagonal blocks `(start, size)` of an upper quasi-triangular matrix.
pub fn blocks_of(t: &Mat<f64>) -> Vec<(usize, usize)> {
    let n = t.nrows();
    let mut out = Vec::new();
    let mut k = 0;
    while k < n {
        if k + 1 < n && t[(k + 1, k)] != 0.0 {
            out.push((k, 2));
            k += 2;
        } else {
            out.push((k, 1));
            k += 1;
        }
    }
    out
}

/// From this order on, [`real_schur`] first tries [`real_schur_from_eigenvectors`] (measured
/// crossover with nalgebra's unblocked QR in release builds: between 50 and 200).
pub const EIGENVECTOR_SCHUR_MIN_ORDER: usize = 160;

/// Computes the real Schur form of a square matrix.
///
/// For `n >= EIGENVECTOR_SCHUR_MIN_ORDER` it first tries [`real_schur_from_eigenvectors`]
/// (fast, faer's blocked eigensolver) and falls back to nalgebra's Francis QR when that
/// route is inaccurate.
pub fn real_schur(a: &Mat<f64>) -> Result<RealSchur, ReductionError> {
    let n = a.nrows();
    if n >= EIGENVECTOR_SCHUR_MIN_ORDER {
        if let Some(s) = real_schur_from_eigenvectors(a, 1e-11) {
            return Ok(s);
        }
    }
    real_schur_francis(a)
}

/// A real Schur form from faer's eigenvectors: with `V = [.., v_k, .., Re u, Im u, ..]` (one
/// real column per real eigenvalue, the real and imaginary parts of one eigenvector per
/// conjugate pair) and `V = Q R` its QR factorization, the leading columns of `Q` span
/// invariant subspaces, so `T = Q^T A Q` is block upper triangular. `T` is formed explicitly
/// (so `A = Q T Q^T` holds to rounding) and the entries below its block diagonal, which are
/// zero in exact arithmetic and of size `cond(V) eps |A|` in floating point, are dropped.
/// Returns `None` when they exceed `tol |A|_max` (an ill-conditioned eigenbasis, a nearly
/// defective matrix), when `V` is numerically singular, or when faer fails. This route exists
/// because faer 0.24 keeps its real Schur form private; its accuracy is checked, not assumed.
pub fn real_schur_from_eigenvectors(a: &Mat<f64>, tol: f64) -> Option<RealSchur> {
    let n = a.nrows();
    if n == 0 {
        return None;
    }
    let evd = a.eigen().ok()?;
    let (u, s) = (evd.U(), evd.S().column_vector());
    let mut v = Mat::<f64>::zeros(n, n);
    let mut sizes = Vec::with_capacity(n);
    let mut k = 0;
    while k < n {
        let lam = s[k];
        if lam.im == 0.0 {
            for i in 0..n {
                v[(i, k)] = u[(i, k)].re;
            }
            sizes.push(1);
            k += 1;
        } else {
            // A conjugate pair occupies k and k + 1.
            if k + 1 >= n || (s[k + 1].im + lam.im).abs() > 1e-8 * lam.norm() {
                return None;
            }
            for i in 0..n {
                v[(i, k)] = u[(i, k)].re;
                v[(i, k + 1)] = u[(i, k)].im;
            }
            sizes.push(2);
            k += 2;
        }
    }
    let qr = v.qr();
    let r = qr.R();
    let rmax = (0..n).map(|i| r[(i, i)].abs()).fold(0.0, f64::max);
    if (0..n).any(|i| r[(i, i)].is_nan() || r[(i, i)].abs() <= 1e-12 * rmax) {
        return None;
    }
    let q = qr.compute_Q();
    let mut t = q.transpose() * a * &q;
    let scale = a.norm_max().max(f64::MIN_POSITIVE);
    let mut worst: f64 = 0.0;
    let mut start = 0;
    for size in sizes {
        // Entries of the block column below its diagonal block.
        for j in start..start + size {
            for i in start + size..n {
                worst = worst.max(t[(i, j)].abs());
                t[(i, j)] = 0.0;
            }
        }
        if size == 2 && t[(start + 1, start)] == 0.0 {
            return None;
        }
        start += size;
    }
    if worst.is_nan() || worst > tol * scale {
        return None;
    }
    Some(RealSchur { Q: q, T: t })
}

/// The real Schur form by nalgebra's Hessenberg reduction and Francis double-shift QR.
pub fn real_schur_francis(a: &Mat<f64>) -> Result<RealSchur, ReductionError> {
    let n = a.nrows();
    if n == 0 {
        return Ok(RealSchur {
            Q: Mat::zeros(0, 0),
            T: Mat::zeros(0, 0),
        });
    }
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a[(i, j)]);
    let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 100 * n.max(10))
        .ok_or(ReductionError::SchurNoConvergence { n })?;
    let (q, t) = schur.unpack();
    let q = Mat::from_fn(n, n, |i, j| q[(i, j)]);
    let mut t = Mat::from_fn(n, n, |i, j| if i > j + 1 { 0.0 } else { t[(i, j)] });
    // Deflate negligible subdiagonal entries, and never leave two consecutive non-zero ones.
    for k in 0..n.saturating_sub(1) {
        let scale = t[(k, k)].abs() + t[(k + 1, k + 1)].abs();
        if t[(k + 1, k)].abs() <= f64::EPSILON * scale {
            t[(k + 1, k)] = 0.0;
        }
    }
    let mut k = 0;
    while k + 1 < n {
        if t[(k + 1, k)] != 0.0 {
            if k + 2 < n && t[(k + 2, k + 1)] != 0.0 {
                // nalgebra should never produce this; a 3x3 block cannot be walked.
                return Err(ReductionError::SchurNoConvergence { n });
            }
            k += 2;
        } else {
            k += 1;
        }
    }
    Ok(RealSchur { Q: q, T: t })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvector_route_agrees_on_a_random_matrix() {
        let n = 60;
        let mut seed = 5u64;
        let a = Mat::from_fn(n, n, |_, _| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        });
        let s =
            real_schur_from_eigenvectors(&a, 1e-11).expect("a random matrix has a good eigenbasis");
        let r = &s.Q * &s.T * s.Q.transpose() - &a;
        assert!(r.norm_max() < 1e-11 * a.norm_max(), "{}", r.norm_max());
        let qtq = s.Q.transpose() * &s.Q - Mat::<f64>::identity(n, n);
        assert!(qtq.norm_max() < 1e-13);
        // A Jordan block has no eigenbasis; faer's computed eigenvectors are those of a nearby
        // matrix, so the route may still succeed, but only with a small backward error.
        let j = Mat::from_fn(4, 4, |i, k| {
            if i == k {
                -1.0
            } else if k == i + 1 {
                1.0
            } else {
                0.0
            }
        });
        if let Some(s) = real_schur_from_eigenvectors(&j, 1e-11) {
            let r = &s.Q * &s.T * s.Q.transpose() - &j;
            assert!(r.norm_max() < 1e-10, "{}", r.norm_max());
        }
        let s = real_schur(&j).unwrap();
        assert!((&s.Q * &s.T * s.Q.transpose() - &j).norm_max() < 1e-12);
    }

    #[test]
    fn schur_reconstructs_the_matrix() {
        let n = 7;
        let a = Mat::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { -1.0 } else { 0.0 }
        });
        let s = real_schur(&a).unwrap();
        let r = &s.Q * &s.T * s.Q.transpose() - &a;
        assert!(r.norm_max() < 1e-12 * a.norm_max());
        let qtq = s.Q.transpose() * &s.Q - Mat::<f64>::identity(n, n);
        assert!(qtq.norm_max() < 1e-13);
        for i in 0..n {
            for j in 0..i.saturating_sub(1) {
                assert_eq!(s.T[(i, j)], 0.0);
            }
        }
        let mut want: Vec<f64> = a.eigenvalues().unwrap().iter().map(|z| z.re).collect();
        let mut got: Vec<f64> = s.eigenvalues().iter().map(|z| z.0).collect();
        want.sort_by(f64::total_cmp);
        got.sort_by(f64::total_cmp);
        for (w, g) in want.iter().zip(&got) {
            assert!((w - g).abs() < 1e-10);
        }
    }
}
