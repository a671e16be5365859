//! Continuous Lyapunov equations and the Cholesky factors of their solutions (`f64`).
//!
//! The controllability Gramian `P` and the observability Gramian `Q` of a stable system solve
//!
//! $$
//! A P + P A^T + B B^T = 0, \qquad A^T Q + Q A + C^T C = 0.
//! $$
//!
//! Both are solved on the real Schur form `A = U T U^T` ([`super::schur`]).
//!
//! - [`solve_lyapunov`]: Bartels-Stewart for `A X + X A^T + W = 0`, any symmetric `W`. With
//!   `J` the reversal permutation, `T'' = J T^T J` is upper quasi-triangular and
//!   `T Y + Y T'' = -U^T W U J` with `Y = (U^T X U) J` is a quasi-triangular Sylvester equation
//!   ([`super::sylvester`]).
//! - [`hammarling`]: Hammarling's method for `S^T X + X S + R^T R = 0` with `S` upper
//!   quasi-triangular and stable, giving the upper-triangular `V` with `X = V^T V` without ever
//!   forming `X` (so the factor keeps the accuracy of the small Hankel singular values).
//!   Partition `S = [s, s_2; 0, S_2]`, `V = [v, v_2; 0, V_2]`, `R = [r, r_2; 0, R_2]` with `s` the
//!   leading 1x1 or 2x2 block. Then `s^T x + x s + r^T r = 0` gives `x = v^T v`; with
//!   `ŝ = v s v^{-1}` and `α = r v^{-1}`,
//!   $$
//!   \hat s^T v_2 + v_2 S_2 = -(v s_2 + \alpha^T r_2),
//!   $$
//!   and the trailing equation keeps its form with `R_2^T R_2` replaced by
//!   `R_2^T R_2 + y^T y`, `y = r_2 - α v_2` (the identity `ŝ + ŝ^T = -α^T α` makes the cross terms
//!   collapse). The new `R_2` is restored to triangular form by Givens rotations.
//! - [`gramian_factors`]: both Cholesky factors `P = L_c L_c^T`, `Q = L_o L_o^T` from one Schur
//!   form: `L_o = U V_o^T` from `S = T`, `R = C U`, and `L_c = U J V_c^T` from `S = J T^T J`,
//!   `R = B^T U J`.
//!
//! The equations need `A` stable (no two eigenvalues summing to zero); an eigenvalue with real
//! part `>= 0` is reported as [`ReductionError::Unstable`] or
//! [`ReductionError::MarginallyStable`].
//!
//! # References
//! - R. H. Bartels, G. W. Stewart, Comm. ACM 15 (1972).
//! - S. J. Hammarling, "Numerical solution of the stable, non-negative definite Lyapunov
//!   equation", IMA J. Numer. Anal. 2 (1982).
//! - SLICOT routines SB03MD (Bartels-Stewart) and SB03OD (Hammarling), whose block partition
//!   this follows.

use super::schur::{blocks_of, real_schur, RealSchur};
use super::sylvester::{solve_quasi_triangular_sylvester, solve_small};
use super::ReductionError;
use faer::Mat;

/// Relative stability margin: an eigenvalue `p` with `Re p >= -STABILITY_TOL * |p|` (or within
/// the rounding error of the eigenvalue solver, see [`stability_margin`]) counts as on or right
/// of the imaginary axis.
pub const STABILITY_TOL: f64 = 1e-10;

/// How far left of the imaginary axis an eigenvalue of modulus `modulus` of a matrix of norm
/// `scale` must be to count as stable: `STABILITY_TOL` relative to the eigenvalue itself, and at
/// least the absolute error `64 eps |A|` of a backward-stable eigenvalue solver. The test is per
/// pole: in `1/((s+1)(s+1e10))` the pole `-1` is far from the axis although `|A| = 1e10`.
///
/// When `proven_stable` (the exact Routh-Hurwitz test has shown every pole to be in the open
/// left half plane, [`RealSchur::with_proven_stability`]) only the relative margin applies: the
/// absolute term guards the sign of an eigenvalue that rounding could move across the axis, and
/// that sign is known. So `1/((s+1e-8)(s+1e8))`, whose pole `-1e-8` is below
/// `64 eps 1e8 = 1.4e-6`, is reduced.
pub fn stability_margin(modulus: f64, scale: f64, proven_stable: bool) -> f64 {
    if proven_stable {
        STABILITY_TOL * modulus
    } else {
        (STABILITY_TOL * modulus).max(64.0 * f64::EPSILON * scale)
    }
}

/// Checks that all eigenvalues of a Schur form lie in the open left half plane.
/// The margin is that of [`stability_margin`], relative only for a form marked
/// [`RealSchur::with_proven_stability`].
pub fn check_stable(schur: &RealSchur) -> Result<(), ReductionError> {
    let scale = schur.T.norm_max().max(1.0);
    for (re, im) in schur.eigenvalues() {
        let margin = stability_margin(re.hypot(im), scale, schur.proven_stable());
        if re > margin {
            return Err(ReductionError::Unstable { re, im });
        }
        if re >= -margin {
            return Err(ReductionError::MarginallyStable { re, im });
        }
    }
    Ok(())
}

/// `J M^T J` for the reversal permutation `J`: entry (i, j) is `M[(n-1-j, n-1-i)]`.
pub(crate) fn flip_transpose(m: &Mat<f64>) -> Mat<f64> {
    let n = m.nrows();
    Mat::from_fn(n, n, |i, j| m[(n - 1 - j, n - 1 - i)])
}

/// `M J`: the columns of `M` in reverse order.
pub(crate) fn reverse_columns(m: &Mat<f64>) -> Mat<f64> {
    let n = m.ncols();
    Mat::from_fn(m.nrows(), n, |i, j| m[(i, n - 1 - j)])
}

/// Solves `A X + X A^T + W = 0` by Bartels-Stewart; `W` should be symmetric.
#[allow(non_snake_case)]
pub fn solve_lyapunov(A: &Mat<f64>, W: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    let schur = real_schur(A)?;
    solve_lyapunov_schur(&schur, W)
}

/// As [`solve_lyapunov`], given the real Schur form of `A`.
#[allow(non_snake_case)]
pub fn solve_lyapunov_schur(schur: &RealSchur, W: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    let (u, t) = (schur.q(), &schur.T);
    let rhs = -(u.transpose() * W * u);
    let t2 = flip_transpose(t);
    let y = solve_quasi_triangular_sylvester(t, &t2, &reverse_columns(&rhs))?;
    let xt = reverse_columns(&y);
    let x = u * xt * u.transpose();
    // Symmetrize: the exact solution is symmetric.
    let n = x.nrows();
    Ok(Mat::from_fn(n, n, |i, j| 0.5 * (x[(i, j)] + x[(j, i)])))
}

/// Hammarling's method: the upper-triangular `V` with `S^T X + X S + R^T R = 0`, `X = V^T V`,
/// for `S` (n x n) upper quasi-triangular with eigenvalues in the open left half plane and `R`
/// any k x n matrix.
#[allow(non_snake_case)]
pub fn hammarling(S: &Mat<f64>, R: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    hammarling_with(S, R, false)
}

/// [`hammarling`] with the stability margin of [`stability_margin`] for `proven_stable`.
#[allow(non_snake_case)]
pub(crate) fn hammarling_with(
    S: &Mat<f64>,
    R: &Mat<f64>,
    proven_stable: bool,
) -> Result<Mat<f64>, ReductionError> {
    let n = S.nrows();
    if R.ncols() != n {
        return Err(ReductionError::DimensionMismatch {
            what: "R",
            expected: (R.nrows(), n),
            found: (R.nrows(), R.ncols()),
        });
    }
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    // Row-major copies: the algorithm walks rows of S, R and V.
    let s: Vec<f64> = (0..n * n).map(|idx| S[(idx / n, idx % n)]).collect();
    let mut r = vec![0.0; n * n];
    {
        let k = R.nrows();
        if k == 1 {
            // A single row is already upper trapezoidal.
            for j in 0..n {
                r[j] = R[(0, j)];
            }
        } else if k > 0 {
            let qr = R.qr();
            let rr = qr.R();
            for i in 0..rr.nrows().min(n) {
                for j in i..n {
                    r[i * n + j] = rr[(i, j)];
                }
            }
        }
    }
    let mut v = vec![0.0; n * n];
    let blocks = blocks_of(S);
    let scale = S.norm_max().max(f64::MIN_POSITIVE);
    let mut f = vec![0.0; 2 * n];
    let mut y = vec![0.0; 2 * n];
    for &(k, p) in &blocks {
        let o = k + p;
        let m = n - o;
        // The leading block s and r11.
        let sb = |i: usize, j: usize| s[(k + i) * n + k + j];
        let rb = |i: usize, j: usize| r[(k + i) * n + k + j];
        // The leading block of R, normalized by its largest entry `rscale`: the block equation
        // is homogeneous (x(c r) = c^2 x(r), vb(c r) = c vb(r)), and alpha = r11 vb^{-1} and
        // shat = vb s vb^{-1} do not depend on the scale. Squaring an unnormalized r11 of size
        // 1e-160 (the residual of a numerically low-rank Gramian, e.g. a long RC line) lands in
        // the subnormal range, where x, hence alpha, lose most of their digits, and alpha
        // multiplies the O(1) trailing row r2 in y = r2 - alpha v2.
        let rscale = if p == 1 {
            rb(0, 0).abs()
        } else {
            rb(0, 0).abs().max(rb(0, 1).abs()).max(rb(1, 1).abs())
        };
        let rn = |i: usize, j: usize| if rscale > 0.0 { rb(i, j) / rscale } else { 0.0 };
        // Solve s^T x + x s = -rn^T rn for the symmetric p x p block x (of the normalized r).
        let (x00, x01, x11);
        if p == 1 {
            let a = sb(0, 0);
            if a >= -stability_margin(a.abs(), scale, proven_stable) {
                return Err(stability_error(a, 0.0, scale, proven_stable));
            }
            x00 = -rn(0, 0) * rn(0, 0) / (2.0 * a);
            x01 = 0.0;
            x11 = 0.0;
        } else {
            let (a, b, c, d) = (sb(0, 0), sb(0, 1), sb(1, 0), sb(1, 1));
            let tr = 0.5 * (a + d);
            let modulus = (a * d - b * c).abs().sqrt();
            if tr >= -stability_margin(modulus, scale, proven_stable) || a * d - b * c <= 0.0 {
                let disc = 0.25 * (a - d) * (a - d) + b * c;
                let re = if disc >= 0.0 { tr + disc.sqrt() } else { tr };
                return Err(stability_error(
                    re,
                    if disc < 0.0 { (-disc).sqrt() } else { 0.0 },
                    scale,
                    proven_stable,
                ));
            }
            let (r00, r01, r11) = (rn(0, 0), rn(0, 1), rn(1, 1));
            let w00 = r00 * r00;
            let w01 = r00 * r01;
            let w11 = r01 * r01 + r11 * r11;
            // Unknowns (x00, x01, x11) of a^T x + x a = -w with a = [a b; c d].
            let mut mat = [2.0 * a, 2.0 * c, 0.0, b, a + d, c, 0.0, 2.0 * b, 2.0 * d];
            let mut rhs = [-w00, -w01, -w11];
            solve_small(&mut mat, &mut rhs, 3);
            x00 = rhs[0];
            x01 = rhs[1];
            x11 = rhs[2];
        }
        // Cholesky x = vn^T vn, vn upper triangular, guarded against tiny negative pivots; the
        // factor of the block itself is vb = rscale vn.
        let v00 = x00.max(0.0).sqrt();
        let (v01, v11) = if p == 2 {
            let v01 = if v00 > 0.0 { x01 / v00 } else { 0.0 };
            (v01, (x11 - v01 * v01).max(0.0).sqrt())
        } else {
            (0.0, 0.0)
        };
        v[k * n + k] = rscale * v00;
        if p == 2 {
            v[k * n + k + 1] = rscale * v01;
            v[(k + 1) * n + k + 1] = rscale * v11;
        }
        let singular = v00 <= 0.0 || (p == 2 && v11 <= 1e-150 * v00);
        if m == 0 {
            continue;
        }
        if singular {
            // No input reaches this block (r11 = 0): v2 = 0 and y = r2.
            for i in 0..p {
                y[i * m..(i + 1) * m].copy_from_slice(&r[(k + i) * n + o..(k + i) * n + n]);
            }
        } else {
            // vinv = vn^{-1} (upper triangular), alpha = rn vinv, shat = vn s vinv (all of the
            // normalized block), and vbm = vb = rscale vn.
            let (i00, i01, i11) = if p == 2 {
                (1.0 / v00, -v01 / (v00 * v11), 1.0 / v11)
            } else {
                (1.0 / v00, 0.0, 0.0)
            };
            let mut alpha = [0.0; 4];
            let mut shat = [0.0; 4];
            let vinv = [i00, i01, 0.0, i11];
            let vnm = [v00, v01, 0.0, v11];
            let vbm = [rscale * v00, rscale * v01, 0.0, rscale * v11];
            let r11 = [
                rn(0, 0),
                if p == 2 { rn(0, 1) } else { 0.0 },
                0.0,
                if p == 2 { rn(1, 1) } else { 0.0 },
            ];
            let s11 = [
                sb(0, 0),
                if p == 2 { sb(0, 1) } else { 0.0 },
                if p == 2 { sb(1, 0) } else { 0.0 },
                if p == 2 { sb(1, 1) } else { 0.0 },
            ];
            for i in 0..p {
                for j in 0..p {
                    let mut acc_a = 0.0;
                    let mut acc_s = 0.0;
                    for l in 0..p {
                        acc_a += r11[i * 2 + l] * vinv[l * 2 + j];
                        let mut vs = 0.0;
                        for q in 0..p {
                            vs += vnm[i * 2 + q] * s11[q * 2 + l];
                        }
                        acc_s += vs * vinv[l * 2 + j];
                    }
                    alpha[i * 2 + j] = acc_a;
                    shat[i * 2 + j] = acc_s;
                }
            }
            // F = -(vb s2 + alpha^T r2), a p x m block stored row-major in f.
            for i in 0..p {
                for jj in 0..m {
                    let col = o + jj;
                    let mut acc = 0.0;
                    for l in 0..p {
                        acc += vbm[i * 2 + l] * s[(k + l) * n + col];
                        acc += alpha[l * 2 + i] * r[(k + l) * n + col];
                    }
                    f[i * m + jj] = -acc;
                }
            }
            // Solve shat^T v2 + v2 S2 = F block column by block column of S2.
            let mut jb = o;
            while jb < n {
                let q = if jb + 1 < n && s[(jb + 1) * n + jb] != 0.0 {
                    2
                } else {
                    1
                };
                if p == 1 && q == 1 {
                    // One unknown: (shat + s_jj) v = f.
                    let d = shat[0] + s[jb * n + jb];
                    if d.abs() <= f64::EPSILON * scale * 1e-3 {
                        return Err(ReductionError::SingularEquation { pivot: d.abs() });
                    }
                    let val = f[jb - o] / d;
                    v[k * n + jb] = val;
                    if val != 0.0 {
                        let start = jb + 1 - o;
                        let frow = &mut f[start..m];
                        let srow_tail = &s[jb * n + o + start..jb * n + n];
                        for (fv, sv) in frow.iter_mut().zip(srow_tail) {
                            *fv -= val * sv;
                        }
                    }
                    jb += 1;
                    continue;
                }
                let dim = p * q;
                let mut mat = [0.0; 16];
                let mut rhs = [0.0; 4];
                for jq in 0..q {
                    for ip in 0..p {
                        let row = ip + p * jq;
                        rhs[row] = f[ip * m + (jb - o + jq)];
                        for jq2 in 0..q {
                            for ip2 in 0..p {
                                let c = ip2 + p * jq2;
                                let mut val = 0.0;
                                if jq == jq2 {
                                    val += shat[ip2 * 2 + ip];
                                }
                                if ip == ip2 {
                                    val += s[(jb + jq2) * n + jb + jq];
                                }
                                mat[row * dim + c] = val;
                            }
                        }
                    }
                }
                let piv = solve_small(&mut mat[..dim * dim], &mut rhs[..dim], dim);
                if piv <= f64::EPSILON * scale * 1e-3 {
                    return Err(ReductionError::SingularEquation { pivot: piv });
                }
                for jq in 0..q {
                    for ip in 0..p {
                        let val = rhs[ip + p * jq];
                        v[(k + ip) * n + jb + jq] = val;
                    }
                }
                // F(:, j') -= v2(:, jb..jb+q) S2(jb..jb+q, j') for j' beyond the block.
                for jq in 0..q {
                    let srow = (jb + jq) * n;
                    for ip in 0..p {
                        let val = v[(k + ip) * n + jb + jq];
                        if val != 0.0 {
                            let start = jb + q - o;
                            let frow = &mut f[ip * m + start..(ip + 1) * m];
                            let srow_tail = &s[srow + o + start..srow + n];
                            for (fv, sv) in frow.iter_mut().zip(srow_tail) {
                                *fv -= val * sv;
                            }
                        }
                    }
                }
                jb += q;
            }
            // y = r2 - alpha v2.
            for i in 0..p {
                for jj in 0..m {
                    let mut acc = r[(k + i) * n + o + jj];
                    for l in 0..p {
                        acc -= alpha[i * 2 + l] * v[(k + l) * n + o + jj];
                    }
                    y[i * m + jj] = acc;
                }
            }
        }
        // Fold each row of y into the trailing triangle of R by Givens rotations.
        for i in 0..p {
            let yrow = &mut y[i * m..(i + 1) * m];
            for d in 0..m {
                let yd = yrow[d];
                if yd == 0.0 {
                    continue;
                }
                let row = (o + d) * n;
                let rd = r[row + o + d];
                let rho = rd.hypot(yd);
                let (c, sn) = (rd / rho, yd / rho);
                // (r, y) <- (c r + sn y, c y - sn r) on the row tails, by faer's SIMD rotation.
                let rrow = &mut r[row + o + d..row + n];
                faer::linalg::jacobi::JacobiRotation { c, s: -sn }.apply_on_the_left_in_place((
                    faer::RowMut::from_slice_mut(rrow),
                    faer::RowMut::from_slice_mut(&mut yrow[d..]),
                ));
            }
        }
    }
    Ok(Mat::from_fn(n, n, |i, j| v[i * n + j]))
}

fn stability_error(re: f64, im: f64, scale: f64, proven_stable: bool) -> ReductionError {
    if re > stability_margin(re.hypot(im), scale, proven_stable) {
        ReductionError::Unstable { re, im }
    } else {
        ReductionError::MarginallyStable { re, im }
    }
}

/// The Cholesky factors of both Gramians in the Schur basis of one Schur form `A = U T U^T`:
/// the Gramians are `P = U S_c S_c^T U^T` and `Q = U R_o^T R_o U^T` with `S_c` and `R_o`
/// upper triangular (SLICOT's arrangement in AB09AD), so `L_c = U S_c` and `L_o = U R_o^T`.
/// `R_o` is Hammarling's factor for `T^T X + X T + (C U)^T (C U) = 0`; `S_c = J V_c^T J` with
/// `V_c` Hammarling's factor for `T'' = J T^T J` and `R = B^T U J` (then
/// `T (J V_c^T V_c J) + (J V_c^T V_c J) T^T + U^T B B^T U = 0`).
#[derive(Debug, Clone)]
pub struct GramianFactors {
    /// `S_c`, upper triangular: `P = U S_c S_c^T U^T`.
    pub sc: Mat<f64>,
    /// `R_o`, upper triangular: `Q = U R_o^T R_o U^T`.
    pub ro: Mat<f64>,
    /// `R_o S_c = L_o^T L_c` (upper triangular), whose singular values are the Hankel singular
    /// values.
    pub product: Mat<f64>,
    /// `U^T B`.
    pub ub: Mat<f64>,
    /// `C U`.
    pub cu: Mat<f64>,
}

impl GramianFactors {
    /// `(L_c, L_o) = (U S_c, U R_o^T)` in the original coordinates.
    pub fn original(&self, schur: &RealSchur) -> (Mat<f64>, Mat<f64>) {
        (
            schur.q_mul(&self.sc),
            schur.q_mul(&self.ro.transpose().to_owned()),
        )
    }
}

/// Computes [`GramianFactors`] of `(A, B, C)` by Hammarling's method on one Schur form (with
/// the stability margin of that form, [`check_stable`]).
#[allow(non_snake_case)]
pub fn gramian_factors(
    schur: &RealSchur,
    B: &Mat<f64>,
    C: &Mat<f64>,
) -> Result<GramianFactors, ReductionError> {
    check_stable(schur)?;
    let t = &schur.T;
    let cu = schur.mul_q(C);
    let ub = schur.qt_mul(B);
    let proven = schur.proven_stable();
    let ro = hammarling_with(t, &cu, proven)?;
    let vc = hammarling_with(
        &flip_transpose(t),
        &reverse_columns(&ub.transpose().to_owned()),
        proven,
    )?;
    let sc = flip_transpose(&vc);
    drop(vc);
    let n = t.nrows();
    let mut product = Mat::<f64>::zeros(n, n);
    faer::linalg::matmul::triangular::matmul(
        product.as_mut(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularUpper,
        faer::Accum::Replace,
        ro.as_ref(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularUpper,
        sc.as_ref(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularUpper,
        1.0,
        faer::Par::Seq,
    );
    Ok(GramianFactors {
        sc,
        ro,
        product,
        ub,
        cu,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A pole at -1e-8 beside one at -1e8 is within the solver's rounding error of the axis
    /// (64 eps 1e8 = 1.4e-6) unless an exact test has proven it stable; the proof travels with
    /// the Schur form, so another form of the same matrix keeps the rounding margin.
    #[test]
    fn a_proven_form_uses_the_relative_margin_only() {
        let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => -1e-8,
            (1, 1) => -1e8,
            _ => 0.0,
        });
        let plain = real_schur(&a).unwrap();
        assert!(!plain.proven_stable());
        assert!(matches!(
            check_stable(&plain),
            Err(ReductionError::MarginallyStable { .. })
        ));
        let proven = real_schur(&a).unwrap().with_proven_stability();
        check_stable(&proven).unwrap();
        let b = Mat::from_fn(2, 1, |_, _| 1.0);
        let f = gramian_factors(&proven, &b, &b.transpose().to_owned()).unwrap();
        assert!(f.product.norm_max().is_finite());
        assert!(gramian_factors(&plain, &b, &b.transpose().to_owned()).is_err());
    }

    /// A seeded stable random matrix: shifted so that its spectral abscissa is negative.
    pub(crate) fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn random_stable(n: usize, seed: &mut u64) -> Mat<f64> {
        let a = Mat::from_fn(n, n, |_, _| lcg(seed));
        let ev = a.eigenvalues().unwrap();
        let max_re = ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        let shift = max_re + 0.1 + 0.5 * lcg(seed).abs();
        Mat::from_fn(n, n, |i, j| a[(i, j)] - if i == j { shift } else { 0.0 })
    }

    fn rel_residual(a: &Mat<f64>, x: &Mat<f64>, w: &Mat<f64>) -> f64 {
        let r = a * x + x * a.transpose() + w;
        r.norm_l2() / (2.0 * a.norm_l2() * x.norm_l2() + w.norm_l2())
    }

    #[test]
    fn bartels_stewart_matches_kronecker_solve() {
        use faer::prelude::Solve;
        let mut seed = 7;
        for n in [1, 2, 3, 5, 8] {
            let a = random_stable(n, &mut seed);
            let b = Mat::from_fn(n, 2, |_, _| lcg(&mut seed));
            let w = &b * b.transpose();
            let x = solve_lyapunov(&a, &w).unwrap();
            // (I ⊗ A + A ⊗ I) vec X = -vec W.
            let nn = n * n;
            let k = Mat::from_fn(nn, nn, |r, c| {
                let (i, j) = (r % n, r / n);
                let (i2, j2) = (c % n, c / n);
                let mut v = 0.0;
                if j == j2 {
                    v += a[(i, i2)];
                }
                if i == i2 {
                    v += a[(j, j2)];
                }
                v
            });
            let rhs = Mat::from_fn(nn, 1, |r, _| -w[(r % n, r / n)]);
            let xk = k.partial_piv_lu().solve(&rhs);
            for r in 0..nn {
                assert!(
                    (xk[(r, 0)] - x[(r % n, r / n)]).abs() < 1e-10 * x.norm_max(),
                    "n = {n}"
                );
            }
        }
    }

    #[test]
    fn residuals_small_up_to_n200() {
        let mut seed = 42;
        for n in [4, 30, 200] {
            let a = random_stable(n, &mut seed);
            let b = Mat::from_fn(n, 1, |_, _| lcg(&mut seed));
            let c = Mat::from_fn(1, n, |_, _| lcg(&mut seed));
            let schur = real_schur(&a).unwrap();
            let w = &b * b.transpose();
            let x = solve_lyapunov_schur(&schur, &w).unwrap();
            let res = rel_residual(&a, &x, &w);
            assert!(res < 1e-12, "Bartels-Stewart n = {n}: {res:e}");
            let f = gramian_factors(&schur, &b, &c).unwrap();
            let (lc, lo) = f.original(&schur);
            let p = &lc * lc.transpose();
            let res = rel_residual(&a, &p, &w);
            assert!(res < 1e-12, "Hammarling P n = {n}: {res:e}");
            let q = &lo * lo.transpose();
            let at = a.transpose().to_owned();
            let wq = c.transpose() * &c;
            let res = rel_residual(&at, &q, &wq);
            assert!(res < 1e-12, "Hammarling Q n = {n}: {res:e}");
            // The factor agrees with the Bartels-Stewart solution.
            assert!((&p - &x).norm_max() <= 1e-9 * x.norm_max(), "n = {n}");
        }
    }

    /// The regression of the dense route on long RC lines: a diagonal `S` holding the
    /// eigenvalues of the RC line of order 400 (from -4 to -1.5e-5), the fast ones first, and
    /// `R = b^T` its input in the eigenbasis. The leading entry of `R` shrinks below 1e-160
    /// while the slow entries stay of order 0.1, so squaring it unnormalized lost the digits of
    /// `alpha` and `sigma_1` came out 11.0 instead of 427.7 at n = 1000. The exact solution is
    /// the Cauchy-like matrix `X_ij = -b_i b_j / (s_i + s_j)`.
    #[test]
    fn hammarling_keeps_its_digits_when_the_residual_underflows() {
        let sys = crate::reduction::sparse::rc_line(400).to_dense();
        let evd = sys.A.self_adjoint_eigen(faer::Side::Lower).unwrap();
        let (u, s) = (evd.U(), evd.S().column_vector());
        let n = s.nrows();
        let b = u.transpose() * &sys.B;
        for fast_first in [true, false] {
            // faer sorts the eigenvalues ascending: -4 first.
            let idx: Vec<usize> = if fast_first {
                (0..n).collect()
            } else {
                (0..n).rev().collect()
            };
            let sd = Mat::from_fn(n, n, |i, j| if i == j { s[idx[i]] } else { 0.0 });
            let r = Mat::from_fn(1, n, |_, j| b[(idx[j], 0)]);
            let v = hammarling(&sd, &r).unwrap();
            let x = v.transpose() * &v;
            let want = Mat::from_fn(n, n, |i, j| {
                -r[(0, i)] * r[(0, j)] / (sd[(i, i)] + sd[(j, j)])
            });
            let err = (&x - &want).norm_max() / want.norm_max();
            assert!(err < 1e-10, "fast first {fast_first}: {err:e}");
        }
    }

    #[test]
    fn unstable_matrix_is_named() {
        let a = Mat::from_fn(2, 2, |i, j| if i == j { [1.0, -2.0][i] } else { 0.0 });
        let schur = real_schur(&a).unwrap();
        let b = Mat::from_fn(2, 1, |_, _| 1.0);
        let c = Mat::from_fn(1, 2, |_, _| 1.0);
        assert!(matches!(
            gramian_factors(&schur, &b, &c),
            Err(ReductionError::Unstable { .. })
        ));
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-1.0, 0.0]][i][j]);
        let schur = real_schur(&a).unwrap();
        assert!(matches!(
            gramian_factors(&schur, &b, &c),
            Err(ReductionError::MarginallyStable { .. })
        ));
    }
}
