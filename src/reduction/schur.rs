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
//! - larger matrices: an orthonormal basis `Q` of faer's eigenvectors `V = Q R` (fast,
//!   blocked), `T = R L R^{-1}` from the block-diagonal eigenvalue matrix `L`, `Q` kept as
//!   Householder factors, and the residual `A Q - Q T` checked
//!   ([`real_schur_from_eigenvectors`]); nalgebra's unblocked QR is far too slow at n = 800.
//!   From order 150 to 299 faer's multishift QR runs with 12 shifts and a deflation window of
//!   16 instead of its defaults (32 and about `n / log2 n`), measured faster at order 200.
//!
//! # References
//! - G. H. Golub, C. F. Van Loan, "Matrix Computations", 4th ed., section 7.5 (the practical QR
//!   algorithm).

use super::ReductionError;
use faer::linalg::solvers::Qr;
use faer::Mat;
use std::sync::OnceLock;

/// A real Schur decomposition `A = Q T Q^T`.
///
/// `Q` is held either explicitly or as the Householder factors of a QR factorization (the
/// eigenvector route): [`RealSchur::q`] forms it on first use, while [`RealSchur::qt_mul`] and
/// [`RealSchur::mul_q`] apply it to a few columns or rows without forming it.
#[derive(Debug, Clone)]
#[allow(non_snake_case)]
pub struct RealSchur {
    /// The upper quasi-triangular factor.
    pub T: Mat<f64>,
    /// The orthogonal factor, once formed.
    q: OnceLock<Mat<f64>>,
    /// The Householder factors of `Q` (`Q = H_1 H_2 ... H_n`), when `Q` is not explicit.
    householder: Option<Qr<f64>>,
    /// Whether an exact test (Routh-Hurwitz on the rational denominator) has proven every
    /// eigenvalue to lie in the open left half plane; see [`super::lyapunov::stability_margin`].
    proven_stable: bool,
}

impl RealSchur {
    /// A Schur form from an explicit orthogonal `Q` and quasi-triangular `T`.
    #[allow(non_snake_case)]
    pub fn new(Q: Mat<f64>, T: Mat<f64>) -> Self {
        Self {
            T,
            q: OnceLock::from(Q),
            householder: None,
            proven_stable: false,
        }
    }

    /// Records that an exact test has proven every eigenvalue of the matrix to lie in the open
    /// left half plane: the stability tests on this form then use the per-pole relative margin
    /// only ([`super::lyapunov::stability_margin`]). Call it only with such a proof (as
    /// [`crate::reduction::exact`] does after the Routh-Hurwitz test of the denominator).
    pub fn with_proven_stability(mut self) -> Self {
        self.proven_stable = true;
        self
    }

    /// Whether [`RealSchur::with_proven_stability`] was applied.
    pub fn proven_stable(&self) -> bool {
        self.proven_stable
    }

    /// The orthogonal factor `Q` (formed from its Householder factors on first use).
    pub fn q(&self) -> &Mat<f64> {
        self.q.get_or_init(|| {
            self.householder
                .as_ref()
                .map_or_else(|| Mat::zeros(0, 0), |h| h.compute_Q())
        })
    }

    /// `Q^T B`.
    pub fn qt_mul(&self, b: &Mat<f64>) -> Mat<f64> {
        match (&self.householder, self.q.get()) {
            (Some(h), None) => {
                let mut x = b.clone();
                apply_householder(h, &mut x, true);
                x
            }
            _ => self.q().transpose() * b,
        }
    }

    /// `C Q`.
    pub fn mul_q(&self, c: &Mat<f64>) -> Mat<f64> {
        match (&self.householder, self.q.get()) {
            (Some(h), None) => {
                // C Q = (Q^T C^T)^T.
                let mut x = c.transpose().to_owned();
                apply_householder(h, &mut x, true);
                x.transpose().to_owned()
            }
            _ => c * self.q(),
        }
    }

    /// `Q X`.
    pub fn q_mul(&self, x: &Mat<f64>) -> Mat<f64> {
        match (&self.householder, self.q.get()) {
            (Some(h), None) => {
                let mut y = x.clone();
                apply_householder(h, &mut y, false);
                y
            }
            _ => self.q() * x,
        }
    }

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

/// Applies `Q` (or `Q^T` when `transpose`) of a Householder QR factorization to `x` in place.
fn apply_householder(h: &Qr<f64>, x: &mut Mat<f64>, transpose: bool) {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::householder as hh;
    let (basis, coeff) = (h.Q_basis(), h.Q_coeff());
    type Apply = fn(
        faer::MatRef<'_, f64>,
        faer::MatRef<'_, f64>,
        faer::Conj,
        faer::MatMut<'_, f64>,
        faer::Par,
        &mut MemStack,
    );
    let apply: Apply = if transpose {
        hh::apply_block_householder_sequence_transpose_on_the_left_in_place_with_conj::<f64>
    } else {
        hh::apply_block_householder_sequence_on_the_left_in_place_with_conj::<f64>
    };
    // Both directions need the same workspace (a block-size x ncols temporary).
    let req = hh::apply_block_householder_sequence_on_the_left_in_place_scratch::<f64>(
        basis.nrows(),
        coeff.nrows(),
        x.ncols(),
    );
    let mut buf = MemBuffer::new(req);
    apply(
        basis,
        coeff,
        faer::Conj::No,
        x.as_mut(),
        faer::Par::Seq,
        MemStack::new(&mut buf),
    );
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
/// crossover with nalgebra's unblocked QR in release builds, by instruction counts: nalgebra is
/// cheaper at n = 50, 4.3 M against 6 M instructions, and dearer at n = 100, 27 M against 20 M).
pub const EIGENVECTOR_SCHUR_MIN_ORDER: usize = 80;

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

/// A real Schur form from faer's eigenvectors.
///
/// With `V = [.., v_k, .., x, y, ..]` faer's eigenvectors in real form (one column per real
/// eigenvalue, the real and imaginary parts `x + i y` of one eigenvector per conjugate pair
/// `a + i b`), `A V = V L` holds with `L` block diagonal (`l = [a, b; -b, a]` for a pair).
/// With `V = Q R` its QR factorization, the leading columns of `Q` span invariant subspaces and
/// `T = Q^T A Q = R L R^{-1}` is upper quasi-triangular; it is formed from `R` and `L` (one
/// triangular solve, against two products with `A` for `Q^T A Q`), and `Q` stays in its
/// Householder factors. faer computes `V = Z X` from its own Schur form `A = Z H Z^T`, with `X`
/// upper triangular, so `Q` is `Z` up to signs and `T` is `H` up to signs, up to rounding
/// amplified by the condition of `X`. That rounding is checked, not assumed: the residual
/// `A Q w - Q T w` on two fixed pseudo-random vectors `w` must stay below `tol` times the
/// root-mean-square size `|A|_F / sqrt(n)` of an entry of `A`, relative to `|w|` (an
/// ill-conditioned eigenbasis, a nearly defective matrix, fails it). Returns `None` then, when
/// `R` is numerically singular, or when faer fails. This route exists because faer 0.24 keeps
/// its real Schur form private.
pub fn real_schur_from_eigenvectors(a: &Mat<f64>, tol: f64) -> Option<RealSchur> {
    let n = a.nrows();
    if n == 0 {
        return None;
    }
    let par = faer::Par::Seq;
    let mut v = Mat::<f64>::zeros(n, n);
    let (re, im) = evd_tuned(a, Some(v.as_mut()))?;
    let mut sizes = Vec::with_capacity(n);
    let mut k = 0;
    while k < n {
        if im[k] == 0.0 {
            sizes.push(1);
            k += 1;
        } else {
            // A conjugate pair occupies k and k + 1.
            let modulus = re[k].hypot(im[k]);
            if k + 1 >= n
                || (im[k + 1] + im[k]).abs() > 1e-8 * modulus
                || (re[k + 1] - re[k]).abs() > 1e-8 * modulus
            {
                return None;
            }
            sizes.push(2);
            k += 2;
        }
    }
    let qr = Qr::new(v.as_ref());
    drop(v);
    let r = qr.R();
    let rmax = (0..n).map(|i| r[(i, i)].abs()).fold(0.0, f64::max);
    if (0..n).any(|i| r[(i, i)].is_nan() || r[(i, i)].abs() <= 1e-12 * rmax) {
        return None;
    }
    // M = R L, column by column (L acts on the columns of R from the right).
    let mut t = Mat::<f64>::zeros(n, n);
    let mut start = 0;
    for &size in &sizes {
        let (a0, b0) = (re[start], im[start]);
        if size == 1 {
            for i in 0..=start {
                t[(i, start)] = a0 * r[(i, start)];
            }
        } else {
            for i in 0..=start + 1 {
                let (x, y) = (r[(i, start)], r[(i, start + 1)]);
                t[(i, start)] = a0 * x - b0 * y;
                t[(i, start + 1)] = b0 * x + a0 * y;
            }
        }
        start += size;
    }
    // T = M R^{-1}: T R = M, i.e. R^T T^T = M^T, solved in place on the transposed view.
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        r.transpose(),
        t.as_mut().transpose_mut(),
        par,
    );
    // Exact zeros below the diagonal blocks (the solve leaves zeros there up to the sign).
    let mut start = 0;
    for &size in &sizes {
        for j in start..start + size {
            for i in start + size..n {
                t[(i, j)] = 0.0;
            }
        }
        if size == 2 && t[(start + 1, start)] == 0.0 {
            return None;
        }
        start += size;
    }
    let schur = RealSchur {
        T: t,
        q: OnceLock::new(),
        householder: Some(qr),
        proven_stable: false,
    };
    // The residual A Q w - Q T w on two pseudo-random vectors.
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let w = Mat::from_fn(n, 2, |_, _| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    });
    let qw = schur.q_mul(&w);
    let res = a * &qw - schur.q_mul(&(&schur.T * &w));
    let rms = a.norm_l2() / (n as f64).sqrt();
    let ratio = res.norm_l2() / w.norm_l2();
    if !(ratio.is_finite() && schur.T.norm_max().is_finite()) || ratio > tol * rms {
        return None;
    }
    Some(schur)
}

/// From order [`SMALL_SHIFTS_MIN_ORDER`] up to (not including) this one the multishift QR uses
/// [`SMALL_SHIFTS`] shifts and a deflation window of [`SMALL_WINDOW`]; elsewhere faer's defaults
/// (which below 150 are already 12 shifts or fewer).
pub const SMALL_SHIFTS_MAX_ORDER: usize = 300;

/// See [`SMALL_SHIFTS_MAX_ORDER`].
pub const SMALL_SHIFTS_MIN_ORDER: usize = 150;

/// Shifts per multishift QR sweep below [`SMALL_SHIFTS_MAX_ORDER`] (faer's default is 32 from
/// order 150, LAPACK's `iparmq` about `n / log2 n`).
pub const SMALL_SHIFTS: usize = 12;

/// The aggressive early deflation window below [`SMALL_SHIFTS_MAX_ORDER`].
pub const SMALL_WINDOW: usize = 16;

extern "C" fn shift_count(n: usize, active: usize) -> usize {
    if (SMALL_SHIFTS_MIN_ORDER..SMALL_SHIFTS_MAX_ORDER).contains(&n) {
        SMALL_SHIFTS
    } else {
        (DEFAULT_SCHUR.recommended_shift_count)(n, active)
    }
}

extern "C" fn deflation_window(n: usize, active: usize) -> usize {
    if (SMALL_SHIFTS_MIN_ORDER..SMALL_SHIFTS_MAX_ORDER).contains(&n) {
        SMALL_WINDOW
    } else {
        (DEFAULT_SCHUR.recommended_deflation_window)(n, active)
    }
}

/// faer's default Schur parameters (the fallback of the two functions above).
static DEFAULT_SCHUR: std::sync::LazyLock<faer::linalg::evd::schur::SchurParams> =
    std::sync::LazyLock::new(<faer::linalg::evd::schur::SchurParams as faer::Auto<f64>>::auto);

/// faer's eigensolver parameters with fewer shifts for orders 150 to 300: measured on the
/// bench systems of order 200 (`benches/reduce_vs_slycot.py`), the eigendecomposition takes
/// about 10 % less time with 12 shifts and a window of 16 than with faer's 32 and 26, while at
/// order 400 and 800 the defaults are as fast as any setting tried.
fn evd_params() -> faer::linalg::evd::EvdParams {
    let mut p = <faer::linalg::evd::EvdParams as faer::Auto<f64>>::auto();
    p.schur.recommended_shift_count = shift_count;
    p.schur.recommended_deflation_window = deflation_window;
    p
}

/// The eigenvalues of a real square matrix (empty for n = 0), by faer's eigensolver with the
/// shift counts of [`evd_params`] (no vectors). Every eigenvalue computation of the module goes
/// through it: the poles of a system, the Hamiltonians of the H-infinity and passivity tests.
pub(crate) fn eigenvalues(a: &Mat<f64>) -> Result<Vec<faer::c64>, ReductionError> {
    if a.nrows() == 0 {
        return Ok(Vec::new());
    }
    let (re, im) =
        evd_tuned(a, None).ok_or(ReductionError::Factorization { what: "eigenvalue" })?;
    Ok(re
        .iter()
        .zip(&im)
        .map(|(&r, &i)| faer::c64::new(r, i))
        .collect())
}

/// faer's real eigendecomposition with [`evd_params`]: the real and imaginary parts of the
/// eigenvalues, and the right eigenvectors in real form written into `right` when given
/// (`n x n`); `None` when faer fails.
fn evd_tuned(a: &Mat<f64>, right: Option<faer::MatMut<'_, f64>>) -> Option<(Vec<f64>, Vec<f64>)> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{evd_real, evd_scratch, ComputeEigenvectors};
    let n = a.nrows();
    let par = faer::Par::Seq;
    let params: faer::Spec<faer::linalg::evd::EvdParams, f64> = evd_params().into();
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let vectors = if right.is_some() {
        ComputeEigenvectors::Yes
    } else {
        ComputeEigenvectors::No
    };
    let req = evd_scratch::<f64>(n, ComputeEigenvectors::No, vectors, par, params);
    evd_real(
        a.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        right,
        par,
        MemStack::new(&mut MemBuffer::new(req)),
        params,
    )
    .ok()?;
    let (re, im) = (s_re.column_vector(), s_im.column_vector());
    Some((
        (0..n).map(|i| re[i]).collect(),
        (0..n).map(|i| im[i]).collect(),
    ))
}

/// The real Schur form by nalgebra's Hessenberg reduction and Francis double-shift QR.
pub fn real_schur_francis(a: &Mat<f64>) -> Result<RealSchur, ReductionError> {
    let n = a.nrows();
    if n == 0 {
        return Ok(RealSchur::new(Mat::zeros(0, 0), Mat::zeros(0, 0)));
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
    Ok(RealSchur::new(q, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An `n x n` matrix of seeded pseudo-random entries in `[-0.5, 0.5)`.
    fn random_matrix(n: usize, mut seed: u64) -> Mat<f64> {
        Mat::from_fn(n, n, |_, _| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        })
    }

    #[test]
    fn eigenvector_route_agrees_on_a_random_matrix() {
        let n = 60;
        let a = random_matrix(n, 5);
        let s =
            real_schur_from_eigenvectors(&a, 1e-11).expect("a random matrix has a good eigenbasis");
        let r = s.q() * &s.T * s.q().transpose() - &a;
        assert!(r.norm_max() < 1e-11 * a.norm_max(), "{}", r.norm_max());
        let qtq = s.q().transpose() * s.q() - Mat::<f64>::identity(n, n);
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
            let r = s.q() * &s.T * s.q().transpose() - &j;
            assert!(r.norm_max() < 1e-10, "{}", r.norm_max());
        }
        let s = real_schur(&j).unwrap();
        assert!((s.q() * &s.T * s.q().transpose() - &j).norm_max() < 1e-12);
    }

    /// The tuned shift counts apply from order 150 to 299 only, and the route they tune still
    /// reconstructs a random matrix of order 200 to rounding.
    #[test]
    fn fewer_shifts_in_the_tuned_range_only() {
        let p = evd_params();
        let default = &*DEFAULT_SCHUR;
        assert_eq!((p.schur.recommended_shift_count)(200, 200), SMALL_SHIFTS);
        assert_eq!(
            (p.schur.recommended_deflation_window)(200, 200),
            SMALL_WINDOW
        );
        for n in [100, 149, 300, 800] {
            assert_eq!(
                (p.schur.recommended_shift_count)(n, n),
                (default.recommended_shift_count)(n, n)
            );
            assert_eq!(
                (p.schur.recommended_deflation_window)(n, n),
                (default.recommended_deflation_window)(n, n)
            );
        }
        assert_ne!((default.recommended_shift_count)(200, 200), SMALL_SHIFTS);
        let n = 200;
        let a = random_matrix(n, 11);
        let s = real_schur_from_eigenvectors(&a, 1e-11).expect("a good eigenbasis");
        let r = s.q() * &s.T * s.q().transpose() - &a;
        assert!(r.norm_max() < 1e-11 * a.norm_max(), "{}", r.norm_max());
    }

    #[test]
    fn schur_reconstructs_the_matrix() {
        let n = 7;
        let a = Mat::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { -1.0 } else { 0.0 }
        });
        let s = real_schur(&a).unwrap();
        let r = s.q() * &s.T * s.q().transpose() - &a;
        assert!(r.norm_max() < 1e-12 * a.norm_max());
        let qtq = s.q().transpose() * s.q() - Mat::<f64>::identity(n, n);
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
