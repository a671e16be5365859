//! The real Schur form `A = Q T Q^T` (`f64`).
//!
//! `Q` is orthogonal and `T` upper quasi-triangular: its diagonal holds 1x1 blocks (real
//! eigenvalues) and 2x2 blocks (pairs of complex conjugate eigenvalues, or occasionally a pair
//! of real ones the iteration left coupled). Every solver of this module that works "on the
//! Schur form" (Bartels-Stewart, Hammarling) walks these blocks.
//!
//! faer 0.24 computes a real Schur form inside its eigenvalue solver but does not export it
//! (`linalg::evd::schur::real_schur` is private to the crate), so the form comes from
//! nalgebra's `Schur` (Hessenberg reduction and Francis double-shift QR). The result is cleaned:
//! entries below the first subdiagonal are set to zero, and subdiagonal entries negligible
//! against their diagonal neighbours (LAPACK's deflation test) are set to zero.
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

/// Computes the real Schur form of a square matrix.
pub fn real_schur(a: &Mat<f64>) -> Result<RealSchur, ReductionError> {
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
