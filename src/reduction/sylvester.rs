//! Bartels-Stewart for the quasi-triangular Sylvester equation `A X + X B = C` (`f64`).
//!
//! With `A` (m x m) and `B` (n x n) upper quasi-triangular (real Schur forms) the equation
//! decouples into small ones for the blocks `X_kl` (1x1, 1x2, 2x1 or 2x2),
//!
//! $$
//! A_{kk} X_{kl} + X_{kl} B_{ll} = C_{kl} - \sum_{j > k} A_{kj} X_{jl} -
//! \sum_{j < l} X_{kj} B_{jl},
//! $$
//!
//! solved from the bottom block row up and from the left block column to the right, each by
//! Gaussian elimination with complete pivoting on its Kronecker form
//! `(I ⊗ A_kk + B_ll^T ⊗ I) vec X_kl = vec E_kl` (at most 4x4). The equation is singular when
//! an eigenvalue of `A` and one of `-B` coincide; a pivot below `eps * (|A| + |B|)` is reported
//! as [`ReductionError::SingularEquation`]. This is LAPACK's `dtrsyl` without its scaling.
//!
//! # References
//! - R. H. Bartels, G. W. Stewart, "Solution of the matrix equation AX + XB = C", Comm. ACM 15
//!   (1972).

use super::schur::blocks_of;
use super::ReductionError;
use faer::Mat;

/// Solves a small dense system `M x = r` (`k <= 4`, `M` row-major k x k) by complete pivoting.
/// Returns the smallest pivot magnitude.
pub(crate) fn solve_small(m: &mut [f64], r: &mut [f64], k: usize) -> f64 {
    let mut perm: [usize; 4] = [0, 1, 2, 3];
    let mut min_pivot = f64::INFINITY;
    for col in 0..k {
        // Complete pivoting: the largest entry of the trailing block.
        let (mut pi, mut pj, mut best) = (col, col, -1.0);
        for i in col..k {
            for j in col..k {
                let v = m[i * k + j].abs();
                if v > best {
                    best = v;
                    pi = i;
                    pj = j;
                }
            }
        }
        if pi != col {
            for j in 0..k {
                m.swap(col * k + j, pi * k + j);
            }
            r.swap(col, pi);
        }
        if pj != col {
            for i in 0..k {
                m.swap(i * k + col, i * k + pj);
            }
            perm.swap(col, pj);
        }
        let p = m[col * k + col];
        min_pivot = min_pivot.min(p.abs());
        if p == 0.0 {
            continue;
        }
        for i in col + 1..k {
            let f = m[i * k + col] / p;
            if f != 0.0 {
                for j in col..k {
                    m[i * k + j] -= f * m[col * k + j];
                }
                r[i] -= f * r[col];
            }
        }
    }
    let mut x = [0.0; 4];
    for i in (0..k).rev() {
        let mut s = r[i];
        for j in i + 1..k {
            s -= m[i * k + j] * x[j];
        }
        let p = m[i * k + i];
        x[i] = if p == 0.0 { 0.0 } else { s / p };
    }
    for i in 0..k {
        r[perm[i]] = x[i];
    }
    min_pivot
}

/// Solves `A X + X B = C` for upper quasi-triangular `A` and `B`.
#[allow(non_snake_case)]
pub fn solve_quasi_triangular_sylvester(
    A: &Mat<f64>,
    B: &Mat<f64>,
    C: &Mat<f64>,
) -> Result<Mat<f64>, ReductionError> {
    let (m, n) = (A.nrows(), B.nrows());
    if C.nrows() != m || C.ncols() != n {
        return Err(ReductionError::DimensionMismatch {
            what: "C",
            expected: (m, n),
            found: (C.nrows(), C.ncols()),
        });
    }
    let a: Vec<f64> = (0..m * m).map(|idx| A[(idx % m, idx / m)]).collect();
    let b: Vec<f64> = (0..n * n).map(|idx| B[(idx % n, idx / n)]).collect();
    // X is built column-major in `x`, starting from C.
    let mut x: Vec<f64> = (0..m * n).map(|idx| C[(idx % m, idx / m)]).collect();
    let scale = A.norm_max() + B.norm_max();
    let tiny = f64::EPSILON * scale.max(f64::MIN_POSITIVE);
    let mut worst = f64::INFINITY;
    let ablocks = blocks_of(A);
    let bblocks = blocks_of(B);
    // Walk the block columns of X left to right; within each, block rows bottom up. Before a
    // block column is solved, the contributions of all columns to its left (through B) are
    // subtracted; within the column, the contributions of the rows below (through A).
    for &(l, q) in &bblocks {
        // E(:, l..l+q) -= X(:, 0..l) B(0..l, l..l+q).
        for jj in l..l + q {
            for j in 0..l {
                let bj = b[j + jj * n];
                if bj != 0.0 {
                    let (src, dst) = (j * m, jj * m);
                    for i in 0..m {
                        x[dst + i] -= x[src + i] * bj;
                    }
                }
            }
        }
        for &(k, p) in ablocks.iter().rev() {
            // E(k..k+p, l..l+q) has already lost the rows below k (see the update after solve).
            let dim = p * q;
            let mut mat = [0.0; 16];
            let mut rhs = [0.0; 4];
            for jq in 0..q {
                for ip in 0..p {
                    let row = ip + p * jq;
                    rhs[row] = x[(k + ip) + (l + jq) * m];
                    for jq2 in 0..q {
                        for ip2 in 0..p {
                            let col = ip2 + p * jq2;
                            let mut v = 0.0;
                            if jq == jq2 {
                                v += a[(k + ip) + (k + ip2) * m];
                            }
                            if ip == ip2 {
                                v += b[(l + jq2) + (l + jq) * n];
                            }
                            mat[row * dim + col] = v;
                        }
                    }
                }
            }
            let piv = solve_small(&mut mat[..dim * dim], &mut rhs[..dim], dim);
            worst = worst.min(piv);
            for jq in 0..q {
                for ip in 0..p {
                    x[(k + ip) + (l + jq) * m] = rhs[ip + p * jq];
                }
            }
            // Rows above k in this block column: E(0..k, l..l+q) -= A(0..k, k..k+p) X(k..k+p, l..l+q).
            for jq in 0..q {
                let col = (l + jq) * m;
                for ip in 0..p {
                    let xv = x[(k + ip) + col];
                    if xv != 0.0 {
                        let acol = (k + ip) * m;
                        for i in 0..k {
                            x[col + i] -= a[acol + i] * xv;
                        }
                    }
                }
            }
        }
    }
    if worst <= tiny {
        return Err(ReductionError::SingularEquation { pivot: worst });
    }
    Ok(Mat::from_fn(m, n, |i, j| x[i + j * m]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::schur::real_schur;

    #[test]
    fn solves_against_schur_forms() {
        let (m, n) = (6, 5);
        let a = Mat::from_fn(m, m, |i, j| {
            (((i * 5 + j * 11) % 7) as f64 - 3.0) * 0.5 + if i == j { -4.0 } else { 0.0 }
        });
        let b = Mat::from_fn(n, n, |i, j| {
            (((i * 3 + j * 13) % 5) as f64 - 2.0) * 0.7 + if i == j { 1.0 } else { 0.0 }
        });
        let ta = real_schur(&a).unwrap().T;
        let tb = real_schur(&b).unwrap().T;
        let c = Mat::from_fn(m, n, |i, j| (i as f64 + 1.0) * 0.3 - j as f64);
        let x = solve_quasi_triangular_sylvester(&ta, &tb, &c).unwrap();
        let r = &ta * &x + &x * &tb - &c;
        assert!(
            r.norm_max() < 1e-12 * c.norm_max(),
            "residual {}",
            r.norm_max()
        );
    }
}
