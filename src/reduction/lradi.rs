//! Balanced truncation of large sparse systems by low-rank ADI Gramian factors (`f64`).
//!
//! For a stable [`SparseStateSpace`] the Gramians `P` and `Q` of
//! `A P + P A^T + B B^T = 0` and `A^T Q + Q A + C^T C = 0` have rapidly decaying eigenvalues
//! and are approximated by low-rank factors `P ~ Z_c Z_c^T`, `Q ~ Z_o Z_o^T` (n x k, `k << n`)
//! computed by the **low-rank ADI iteration** in its residual form (Benner, Kuerschner and
//! Saak 2013): with `W_0 = B` and shifts `p_k` in the open left half plane,
//!
//! $$V_k = (A + p_k I)^{-1} W_{k-1},\qquad W_k = W_{k-1} - 2\,\mathrm{Re}(p_k) V_k,\qquad
//!   Z_c \leftarrow [Z_c,\ \sqrt{-2\,\mathrm{Re}(p_k)}\, V_k],$$
//!
//! so that the Lyapunov residual is `W_k W_k^T` and the iteration stops when
//! `||W_k^T W_k|| <= tol ||B^T B||`. A complex shift is used with its conjugate in one real
//! double step (`gamma = 2 sqrt(-Re p)`, `delta = Re p / Im p`:
//! `W <- W + gamma^2 (Re V + delta Im V)`, columns `gamma (Re V + delta Im V)` and
//! `gamma sqrt(delta^2 + 1) Im V`), so the factors stay real. `Q` uses `A^T`: the same sparse LU
//! of `A + p I` (faer) solves both, transposed for `Q`, so the two iterations share their
//! factorizations.
//!
//! **Shifts** (Penzl's heuristic): Ritz values of `A` (Arnoldi, `k_+` steps) and reciprocals of
//! Ritz values of `A^{-1}` (`k_-` steps, on the LU of `A`) approximate the outer and inner
//! spectrum; from those in the left half plane, the shifts are picked greedily, each time the
//! candidate where the ADI rational function `prod |(t - conj p)/(t + p)|` is largest, and then
//! cycled. When the candidates' real parts span more than three decades (a stiff system, such as
//! a long RC line whose spectrum fills `[-4, -2.5e-10]`), 64 logarithmically spaced real
//! candidates between them are added, because Ritz values cover the ends of a spectrum well and
//! its middle poorly; on the RC line of order 10^5 this cuts the steps from 241 to about 40.
//!
//! **Square-root truncation on the factors**: the SVD `Z_o^T Z_c = U Sigma V^T` gives the
//! (approximate) Hankel singular values, and `T_R = Z_c V_r Sigma_r^{-1/2}`,
//! `T_L = Z_o U_r Sigma_r^{-1/2}` the reduced model `(T_L^T A T_R, T_L^T B, C T_R, D)`; nothing
//! of order n x n is formed. The bound `2 sum_{i>r} sigma_i` is evaluated on the computed values
//! (approximate: the values beyond the factors' rank are not known; the report says so).
//!
//! A numerically singular `A` (the solution of `A x = v` beyond `|v| / (eps |A|)` by a factor
//! 1e-3) is [`ReductionError::MarginallyStable`] with the Rayleigh quotient of `x` as the pole;
//! Ritz values all on or right of the axis are [`ReductionError::Unstable`] (or marginal).
//! A shift that makes `A + p I` singular, or numerically singular (a solution beyond
//! `|w| / (eps |A + p I|)` by the factor 1e-3), is [`ReductionError::SingularShift`]: shifts
//! lie in the open left half plane, so `-p` is then an eigenvalue of `A` in the right half
//! plane, which Ritz values on both sides of the axis do not rule out; a residual
//! still above the tolerance after `max_steps` is [`ReductionError::AdiNoConvergence`] with the
//! steps and the residual.
//!
//! # References
//! - T. Penzl, "A cyclic low-rank Smith method for large sparse Lyapunov equations", SIAM J.
//!   Sci. Comput. 21 (2000), the shift heuristic.
//! - P. Benner, P. Kuerschner, J. Saak, "Efficient handling of complex shift parameters in the
//!   low-rank ADI method", Numer. Algorithms 62 (2013).
//! - J.-R. Li, J. White, "Low rank solution of Lyapunov equations", SIAM J. Matrix Anal. Appl.
//!   24 (2002).

use super::balanced::{choose_order, OrderChoice};
use super::sparse::SparseStateSpace;
use super::state_space::StateSpace;
use super::ReductionError;
use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::SparseColMat;
use faer::{c64, Conj, Mat};
use serde::Serialize;
use std::rc::Rc;

/// Options of the low-rank ADI iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdiOptions {
    /// Relative residual `||W^T W|| / ||B^T B||` to reach.
    pub tol: f64,
    /// Largest number of steps.
    pub max_steps: usize,
    /// Number of heuristic shifts.
    pub shifts: usize,
    /// Arnoldi steps on `A` and on `A^{-1}` for the shifts.
    pub arnoldi_steps: usize,
}

impl Default for AdiOptions {
    fn default() -> Self {
        Self {
            tol: 1e-12,
            max_steps: 400,
            shifts: 40,
            arnoldi_steps: 30,
        }
    }
}

/// What one Gramian's iteration did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AdiReport {
    /// `"controllability"` or `"observability"`.
    pub gramian: &'static str,
    /// Steps taken (a complex pair counts two).
    pub steps: usize,
    /// The final relative residual.
    pub residual: f64,
    /// Columns of the factor.
    pub columns: usize,
}

/// The outcome of [`sparse_balanced_truncation`].
#[derive(Debug, Clone, Serialize)]
pub struct SparseTruncation {
    /// The reduced (dense) model.
    #[serde(flatten)]
    pub reduced: StateSpace,
    /// The computed Hankel singular values, descending (as many as the factors' rank).
    pub hsv: Vec<f64>,
    /// The chosen order.
    pub order: usize,
    /// The number of computed values above `n eps sigma_1`.
    pub minimal_order: usize,
    /// `2 sum_{i>r} sigma_i` over the computed values (approximate).
    pub error_bound: f64,
    /// The shifts used, `(re, im)`.
    pub shifts: Vec<(f64, f64)>,
    /// The two ADI iterations.
    pub adi: Vec<AdiReport>,
}

/// The growth factor (relative to `1 / eps`) beyond which the solution of a shifted system
/// counts as that of a singular matrix; the same as the test of a singular `A` in
/// [`gramian_factors_lradi`].
const SINGULAR_GROWTH: f64 = 1e-3;

/// `y = A x` for a sparse A and dense x (n x k).
fn spmm(a: &SparseColMat<usize, f64>, x: &Mat<f64>) -> Mat<f64> {
    let n = a.nrows();
    let mut y = Mat::<f64>::zeros(n, x.ncols());
    let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    for k in 0..x.ncols() {
        for j in 0..a.ncols() {
            let xj = x[(j, k)];
            if xj == 0.0 {
                continue;
            }
            for idx in cp[j]..cp[j + 1] {
                y[(ri[idx], k)] += v[idx] * xj;
            }
        }
    }
    y
}

/// The pattern of `A + I` with the positions of the diagonal, so that `A + p I` is a copy of
/// the values with `p` added at those positions.
struct Shifted {
    pattern: SparseColMat<usize, f64>,
    diag: Vec<usize>,
    symbolic: SymbolicLu<usize>,
    /// `max |a_ij|`, the scale of the growth test of [`Shifted::check_growth`].
    anorm: f64,
}

impl Shifted {
    fn new(a: &SparseColMat<usize, f64>) -> Result<Self, ReductionError> {
        let n = a.nrows();
        let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
        let mut t = Vec::with_capacity(v.len() + n);
        for j in 0..n {
            for idx in cp[j]..cp[j + 1] {
                t.push(faer::sparse::Triplet::new(ri[idx], j, v[idx]));
            }
            t.push(faer::sparse::Triplet::new(j, j, 0.0));
        }
        let fail = |_| ReductionError::Factorization {
            what: "sparse assembly",
        };
        let pattern = SparseColMat::try_new_from_triplets(n, n, &t).map_err(fail)?;
        let (cp, ri) = (pattern.symbolic().col_ptr(), pattern.symbolic().row_idx());
        let diag = (0..n)
            .map(|j| {
                (cp[j]..cp[j + 1])
                    .find(|&idx| ri[idx] == j)
                    .expect("the diagonal was inserted")
            })
            .collect();
        let symbolic =
            SymbolicLu::try_new(pattern.symbolic()).map_err(|_| ReductionError::Factorization {
                what: "symbolic sparse LU",
            })?;
        Ok(Self {
            pattern,
            diag,
            symbolic,
            anorm: v.iter().fold(0.0f64, |m, x| m.max(x.abs())),
        })
    }

    /// Checks the solution `v` of `(A + p I) v = w` (or the transposed system): a non-finite
    /// `v`, or one beyond `|w| / (eps |A + p I|)` by the factor [`SINGULAR_GROWTH`], means
    /// that `A + p I` is numerically singular ([`ReductionError::SingularShift`]). For a stable
    /// `A` and `Re p < 0` it never is: `-p` would be an eigenvalue of `A` in the right half
    /// plane.
    fn check_growth(&self, p: c64, vmax: f64, wmax: f64) -> Result<(), ReductionError> {
        let scale = self.anorm + p.norm();
        if !vmax.is_finite() || scale * vmax > SINGULAR_GROWTH / f64::EPSILON * wmax {
            return Err(ReductionError::SingularShift { re: p.re, im: p.im });
        }
        Ok(())
    }

    fn real_lu(&self, p: f64) -> Result<Lu<usize, f64>, ReductionError> {
        let mut m = self.pattern.clone();
        for &d in &self.diag {
            m.val_mut()[d] += p;
        }
        Lu::try_new_with_symbolic(self.symbolic.clone(), m.as_ref())
            .map_err(|_| ReductionError::SingularShift { re: p, im: 0.0 })
    }

    fn complex_lu(&self, p: c64) -> Result<Lu<usize, c64>, ReductionError> {
        let (sym, val) = self.pattern.parts();
        let mut vals: Vec<c64> = val.iter().map(|&x| c64::new(x, 0.0)).collect();
        for &d in &self.diag {
            vals[d] += p;
        }
        let m = SparseColMat::new(
            sym.to_owned().map_err(|_| ReductionError::Factorization {
                what: "sparse assembly",
            })?,
            vals,
        );
        Lu::try_new_with_symbolic(self.symbolic.clone(), m.as_ref())
            .map_err(|_| ReductionError::SingularShift { re: p.re, im: p.im })
    }
}

/// Ritz values of a linear operator from `k` Arnoldi steps started at `v0`.
fn ritz_values(op: &dyn Fn(&Mat<f64>) -> Mat<f64>, v0: &Mat<f64>, k: usize) -> Vec<c64> {
    let n = v0.nrows();
    let k = k.min(n);
    // The basis is one allocation (given back to the system when freed, where `k` separate
    // vectors of 8 MB would stay in the heap of the process).
    let mut basis = Mat::<f64>::with_capacity(n, k + 1);
    let nrm = v0.norm_l2();
    if nrm == 0.0 || !nrm.is_finite() {
        return Vec::new();
    }
    basis.resize_with(n, 1, |i, _| v0[(i, 0)] / nrm);
    let mut h = Mat::<f64>::zeros(k + 1, k);
    let mut steps = 0;
    for j in 0..k {
        let mut w = op(&basis.get(.., j..j + 1).to_owned());
        // Modified Gram-Schmidt, twice for stability.
        for _ in 0..2 {
            for i in 0..basis.ncols() {
                let q = basis.col(i);
                let c: f64 = (0..n).map(|r| q[r] * w[(r, 0)]).sum();
                h[(i, j)] += c;
                for r in 0..n {
                    w[(r, 0)] -= c * q[r];
                }
            }
        }
        let nw = w.norm_l2();
        steps = j + 1;
        h[(j + 1, j)] = nw;
        if nw.is_nan() || nw <= 1e-14 * h.norm_max() || !nw.is_finite() {
            break;
        }
        basis.resize_with(n, j + 2, |i, _| w[(i, 0)] / nw);
    }
    let hk = h.get(..steps, ..steps).to_owned();
    hk.eigenvalues().unwrap_or_default()
}

/// Penzl's heuristic selection of `count` shifts from candidate values.
fn penzl_shifts(cands: &[c64], count: usize) -> Vec<c64> {
    let cands: Vec<c64> = cands
        .iter()
        .copied()
        .filter(|z| z.re < 0.0 && z.re.is_finite() && z.im.is_finite())
        .collect();
    if cands.is_empty() {
        return Vec::new();
    }
    // |s_P(t)| = prod_p |(t - conj p) / (t + p)|.
    let s = |set: &[c64], t: c64| {
        set.iter()
            .map(|&p| ((t - p.conj()) / (t + p)).norm())
            .product::<f64>()
    };
    let mut best = cands[0];
    let mut best_val = f64::INFINITY;
    for &p in &cands {
        let mut set = vec![p];
        if p.im != 0.0 {
            set.push(p.conj());
        }
        let worst = cands.iter().map(|&t| s(&set, t)).fold(0.0, f64::max);
        if worst < best_val {
            best_val = worst;
            best = p;
        }
    }
    let mut shifts = vec![best];
    if best.im != 0.0 {
        shifts.push(best.conj());
    }
    while shifts.len() < count {
        let (mut arg, mut val) = (None, 0.0);
        for &t in &cands {
            let v = s(&shifts, t);
            if v > val {
                val = v;
                arg = Some(t);
            }
        }
        let Some(t) = arg else { break };
        if val <= 1e-300 {
            break;
        }
        shifts.push(t);
        if t.im != 0.0 {
            shifts.push(t.conj());
        }
    }
    // Conjugate pairs adjacent, positive imaginary part first.
    let mut out = Vec::new();
    for z in shifts {
        if z.im < 0.0 {
            continue;
        }
        out.push(z);
        if z.im > 0.0 {
            out.push(z.conj());
        }
    }
    out
}

/// The state of one low-rank ADI iteration (for `A` when `transpose` is false, `A^T`
/// otherwise): the residual factor `W`, the columns of `Z` found so far and the relative
/// residual `||W^T W|| / ||W_0^T W_0||`.
struct AdiRun {
    gramian: &'static str,
    transpose: bool,
    w: Mat<f64>,
    /// The columns of `Z`, in chunks of at most [`CHUNK_COLUMNS`] columns each allocated
    /// once (so that each is one large allocation, given back to the system when freed).
    chunks: Vec<Mat<f64>>,
    steps: usize,
    norm0: f64,
    res: f64,
}

impl AdiRun {
    fn new(w0: Mat<f64>, transpose: bool) -> Self {
        let norm0 = gram_norm(&w0).max(f64::MIN_POSITIVE);
        let res = gram_norm(&w0) / norm0;
        Self {
            gramian: if transpose {
                "observability"
            } else {
                "controllability"
            },
            transpose,
            w: w0,
            chunks: Vec::new(),
            steps: 0,
            norm0,
            res,
        }
    }

    /// Whether the iteration has converged; an error when it needs another step and has used
    /// `max_steps`.
    fn done(&self, opts: &AdiOptions) -> Result<bool, ReductionError> {
        if self.res <= opts.tol {
            return Ok(true);
        }
        if self.steps >= opts.max_steps || !self.res.is_finite() {
            return Err(ReductionError::AdiNoConvergence {
                gramian: self.gramian,
                steps: self.steps,
                residual: self.res,
            });
        }
        Ok(false)
    }

    /// One step with the real shift `p` (`lu` factors `A + p I`).
    fn real_step(
        &mut self,
        shifted: &Shifted,
        lu: &Lu<usize, f64>,
        p: f64,
    ) -> Result<(), ReductionError> {
        let mut v = self.w.clone();
        if self.transpose {
            lu.solve_transpose_in_place_with_conj(Conj::No, v.as_mut());
        } else {
            lu.solve_in_place_with_conj(Conj::No, v.as_mut());
        }
        shifted.check_growth(c64::new(p, 0.0), v.norm_max(), self.w.norm_max())?;
        self.w -= &v * (2.0 * p);
        self.push(&v, (-2.0 * p).sqrt());
        self.steps += 1;
        self.res = gram_norm(&self.w) / self.norm0;
        Ok(())
    }

    /// The double step with the complex shift `p` and its conjugate (`lu` factors `A + p I`).
    fn complex_step(
        &mut self,
        shifted: &Shifted,
        lu: &Lu<usize, c64>,
        p: c64,
    ) -> Result<(), ReductionError> {
        let (n, k) = (self.w.nrows(), self.w.ncols());
        let mut v = Mat::from_fn(n, k, |i, j| c64::new(self.w[(i, j)], 0.0));
        if self.transpose {
            lu.solve_transpose_in_place_with_conj(Conj::No, v.as_mut());
        } else {
            lu.solve_in_place_with_conj(Conj::No, v.as_mut());
        }
        let vr = Mat::from_fn(n, k, |i, j| v[(i, j)].re);
        let vi = Mat::from_fn(n, k, |i, j| v[(i, j)].im);
        drop(v);
        shifted.check_growth(p, vr.norm_max().max(vi.norm_max()), self.w.norm_max())?;
        let gamma = 2.0 * (-p.re).sqrt();
        let delta = p.re / p.im;
        let u = &vr + &vi * delta;
        self.w += &u * (gamma * gamma);
        self.push(&u, gamma);
        self.push(&vi, gamma * (delta * delta + 1.0).sqrt());
        self.steps += 2;
        self.res = gram_norm(&self.w) / self.norm0;
        Ok(())
    }

    /// Appends the columns of `scale v` to `Z`.
    fn push(&mut self, v: &Mat<f64>, scale: f64) {
        let n = v.nrows();
        for j in 0..v.ncols() {
            let full = self
                .chunks
                .last()
                .is_none_or(|c| c.ncols() == CHUNK_COLUMNS);
            if full {
                self.chunks.push(Mat::with_capacity(n, CHUNK_COLUMNS));
            }
            let c = self.chunks.last_mut().expect("a chunk with room");
            let at = c.ncols();
            c.resize_with(n, at + 1, |i, _| scale * v[(i, j)]);
        }
    }

    /// The factor `Z` and the report. The factor is assembled chunk by chunk into storage
    /// reserved (not written) up front, each chunk freed once copied: the peak is one factor
    /// and one chunk, not two factors (10^6 states and 78 columns: 0.6 GB, not 1.2 GB).
    fn finish(mut self) -> (Mat<f64>, AdiReport) {
        let n = self.w.nrows();
        let total: usize = self.chunks.iter().map(|c| c.ncols()).sum();
        let mut z = Mat::<f64>::with_capacity(n, total);
        for c in self.chunks.drain(..) {
            let at = z.ncols();
            z.resize_with(n, at + c.ncols(), |i, j| c[(i, j - at)]);
        }
        let report = AdiReport {
            gramian: self.gramian,
            steps: self.steps,
            residual: self.res,
            columns: total,
        };
        (z, report)
    }
}

/// The columns of one allocation of a low-rank factor (16 columns of 10^6 states: 128 MB).
const CHUNK_COLUMNS: usize = 16;

/// Both low-rank ADI iterations, the controllability Gramian's from `B` and the
/// observability Gramian's from `C^T`, run in lockstep over the same shifts, so that each
/// factorization of `A + p I` serves both at once and a factorization the memory budget
/// could not keep is made again only when the shifts are cycled.
fn lradi_pair(
    shifted: &Shifted,
    b: Mat<f64>,
    ct: Mat<f64>,
    shifts: &[c64],
    opts: &AdiOptions,
) -> Result<[(Mat<f64>, AdiReport); 2], ReductionError> {
    let mut runs = [AdiRun::new(b, false), AdiRun::new(ct, true)];
    let mut lus = LuCache::new(shifted);
    let mut idx = 0;
    loop {
        let mut active = [false; 2];
        for (a, r) in active.iter_mut().zip(&runs) {
            *a = !r.done(opts)?;
        }
        if active == [false; 2] {
            break;
        }
        let p = shifts[idx % shifts.len()];
        if p.im == 0.0 {
            let lu = lus.real(shifted, p.re)?;
            for (r, _) in runs.iter_mut().zip(active).filter(|(_, a)| *a) {
                r.real_step(shifted, &lu, p.re)?;
            }
            idx += 1;
        } else {
            let lu = lus.complex(shifted, p)?;
            for (r, _) in runs.iter_mut().zip(active).filter(|(_, a)| *a) {
                r.complex_step(shifted, &lu, p)?;
            }
            // Skip the conjugate, which this double step has used.
            idx += 2;
        }
    }
    let [c, o] = runs;
    Ok([c.finish(), o.finish()])
}

/// `||W^T W||_2` (the largest eigenvalue of the small Gram matrix).
fn gram_norm(w: &Mat<f64>) -> f64 {
    let g = w.transpose() * w;
    if g.nrows() == 1 {
        return g[(0, 0)];
    }
    g.self_adjoint_eigenvalues(faer::Side::Lower)
        .map(|v| v.into_iter().fold(0.0, f64::max))
        .unwrap_or(f64::NAN)
}

/// The memory the cache of factorizations of `A + p I` may hold, in bytes. The shifts are
/// cycled, so every factorization kept saves one when the cycle comes round again; past the
/// budget they are made again instead (a sparse LU of a banded `A` takes a few tens of
/// milliseconds at 10^6 states, and 40 of them would hold 2.5 GB).
pub const LU_CACHE_BYTES: usize = 256 << 20;

/// The LU factorizations of `A + p I` met so far, within [`LU_CACHE_BYTES`].
struct LuCache {
    real: Vec<(f64, Rc<Lu<usize, f64>>)>,
    complex: Vec<(c64, Rc<Lu<usize, c64>>)>,
    /// An estimate of one real factorization's size: 16 bytes (an index and a value) for each
    /// entry of `L` and `U`, taken as twice the entries of `A + I` each (a complex one twice
    /// that).
    real_bytes: usize,
    used: usize,
}

impl LuCache {
    fn new(s: &Shifted) -> Self {
        Self {
            real: Vec::new(),
            complex: Vec::new(),
            real_bytes: 64 * s.pattern.val().len().max(1),
            used: 0,
        }
    }

    fn real(&mut self, s: &Shifted, p: f64) -> Result<Rc<Lu<usize, f64>>, ReductionError> {
        if let Some((_, lu)) = self.real.iter().find(|(q, _)| *q == p) {
            return Ok(lu.clone());
        }
        let lu = Rc::new(s.real_lu(p)?);
        if self.used + self.real_bytes <= LU_CACHE_BYTES {
            self.used += self.real_bytes;
            self.real.push((p, lu.clone()));
        }
        Ok(lu)
    }

    fn complex(&mut self, s: &Shifted, p: c64) -> Result<Rc<Lu<usize, c64>>, ReductionError> {
        if let Some((_, lu)) = self.complex.iter().find(|(q, _)| *q == p) {
            return Ok(lu.clone());
        }
        let lu = Rc::new(s.complex_lu(p)?);
        if self.used + 2 * self.real_bytes <= LU_CACHE_BYTES {
            self.used += 2 * self.real_bytes;
            self.complex.push((p, lu.clone()));
        }
        Ok(lu)
    }
}

/// Low-rank Gramian factors `Z_c`, `Z_o`, the shifts and the two reports.
pub type LowRankFactors = (Mat<f64>, Mat<f64>, Vec<c64>, Vec<AdiReport>);

/// Low-rank Gramian factors `(Z_c, Z_o)`, the shifts and the two reports.
pub fn gramian_factors_lradi(
    sys: &SparseStateSpace,
    opts: &AdiOptions,
) -> Result<LowRankFactors, ReductionError> {
    let n = sys.order();
    let shifted = Shifted::new(&sys.A)?;
    // Shifts from Ritz values of A and of A^{-1}.
    let lu0 = shifted.real_lu(0.0)?;
    let mut v0 = Mat::from_fn(n, 1, |i, _| {
        (0..sys.B.ncols()).map(|j| sys.B[(i, j)]).sum::<f64>() + 1e-3
    });
    if v0.norm_l2() == 0.0 {
        v0 = Mat::from_fn(n, 1, |_, _| 1.0);
    }
    let a = &sys.A;
    // A (numerically) singular A, a pole at the origin, leaves the sparse LU without an error
    // but with a solution of A x = v0 far beyond |v0| / (eps |A|); the Rayleigh quotient
    // x^T A x / x^T x = x^T v0 / x^T x estimates the eigenvalue nearest the origin.
    {
        let mut x = v0.clone();
        lu0.solve_in_place_with_conj(Conj::No, x.as_mut());
        let (xn, vn) = (x.norm_l2(), v0.norm_l2());
        if !xn.is_finite() || shifted.anorm * xn > SINGULAR_GROWTH / f64::EPSILON * vn {
            let re = if xn.is_finite() && xn > 0.0 {
                let xv: f64 = (0..n).map(|i| x[(i, 0)] * v0[(i, 0)]).sum();
                xv / (xn * xn)
            } else {
                0.0
            };
            return Err(ReductionError::MarginallyStable { re, im: 0.0 });
        }
    }
    let plus = ritz_values(&|x| spmm(a, x), &v0, opts.arnoldi_steps);
    let minus = ritz_values(
        &|x| {
            let mut y = x.clone();
            lu0.solve_in_place_with_conj(Conj::No, y.as_mut());
            y
        },
        &v0,
        opts.arnoldi_steps,
    );
    let mut cands: Vec<c64> = plus;
    cands.extend(
        minus
            .iter()
            .filter(|z| z.norm() > 0.0)
            .map(|z| c64::new(1.0, 0.0) / z),
    );
    if let Some(z) = cands.iter().find(|z| z.re >= 0.0 && z.norm() > 0.0) {
        // A Ritz value on or right of the axis: A is probably not stable.
        if cands.iter().all(|z| z.re >= 0.0) {
            return Err(if z.re > 0.0 {
                ReductionError::Unstable { re: z.re, im: z.im }
            } else {
                ReductionError::MarginallyStable { re: z.re, im: z.im }
            });
        }
    }
    // Ritz values cover the ends of the spectrum well and its middle poorly: when their real
    // parts span decades (a stiff system such as a long RC line), logarithmically spaced real
    // candidates between them fill the gap, so the greedy choice covers the whole range.
    let res: Vec<f64> = cands.iter().filter(|z| z.re < 0.0).map(|z| -z.re).collect();
    let (lo, hi) = (
        res.iter().copied().fold(f64::INFINITY, f64::min),
        res.iter().copied().fold(0.0, f64::max),
    );
    if lo.is_finite() && lo > 0.0 && hi > 1e3 * lo {
        let k = 64;
        cands
            .extend((0..k).map(|i| c64::new(-lo * (hi / lo).powf(i as f64 / (k - 1) as f64), 0.0)));
    }
    let shifts = penzl_shifts(&cands, opts.shifts);
    if shifts.is_empty() {
        return Err(ReductionError::AdiNoConvergence {
            gramian: "controllability",
            steps: 0,
            residual: 1.0,
        });
    }
    let [(zc, rc), (zo, ro)] = lradi_pair(
        &shifted,
        sys.B.clone(),
        sys.C.transpose().to_owned(),
        &shifts,
        opts,
    )?;
    Ok((zc, zo, shifts, vec![rc, ro]))
}

/// Square-root balanced truncation of a sparse system on its low-rank Gramian factors.
pub fn sparse_balanced_truncation(
    sys: &SparseStateSpace,
    choice: OrderChoice,
    opts: &AdiOptions,
) -> Result<SparseTruncation, ReductionError> {
    let (zc, zo, shifts, adi) = gramian_factors_lradi(sys, opts)?;
    let prod = zo.transpose() * &zc;
    let svd = prod.thin_svd().map_err(|_| ReductionError::Factorization {
        what: "singular value",
    })?;
    let s = svd.S().column_vector();
    let k = s.nrows();
    let mut idx: Vec<usize> = (0..k).collect();
    idx.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
    let hsv: Vec<f64> = idx.iter().map(|&i| s[i]).collect();
    let tol = sys.order().max(1) as f64 * f64::EPSILON * hsv.first().copied().unwrap_or(0.0);
    let nmin = hsv.iter().filter(|&&v| v > tol).count();
    let r = choose_order(&hsv, nmin, choice)?;
    let (u, v) = (svd.U(), svd.V());
    let ur = Mat::from_fn(u.nrows(), r, |i, j| u[(i, idx[j])] / hsv[j].sqrt());
    let vr = Mat::from_fn(v.nrows(), r, |i, j| v[(i, idx[j])] / hsv[j].sqrt());
    let tl = &zo * ur;
    let tr = &zc * vr;
    // The factors are the largest matrices of the reduction: free them before the rest.
    drop((zo, zc));
    let atr = spmm(&sys.A, &tr);
    let reduced = StateSpace {
        A: tl.transpose() * &atr,
        B: tl.transpose() * &sys.B,
        C: &sys.C * &tr,
        D: sys.D.clone(),
    };
    Ok(SparseTruncation {
        reduced,
        error_bound: 2.0 * hsv.iter().skip(r).sum::<f64>(),
        hsv,
        order: r,
        minimal_order: nmin,
        shifts: shifts.iter().map(|z| (z.re, z.im)).collect(),
        adi,
    })
}

/// The reduction of a sparse system with the passivity verdict of the reduced model.
#[derive(Debug, Clone, Serialize)]
pub struct SparseReductionReport {
    /// The method (square-root balanced truncation, the only one of the sparse route).
    pub method: super::reduce::ReductionMethod,
    /// The truncation.
    #[serde(flatten)]
    pub truncation: SparseTruncation,
    /// What the bound bounds (approximately: on the computed values).
    pub error_bound_kind: &'static str,
    /// The measured error is not computed for sparse systems (the dense Hamiltonian of order
    /// `2 (n + r)` is what sparse reduction avoids); always `None`.
    pub hinf_error: Option<super::hinf::HinfNorm>,
    /// The passivity verdict on the reduced model (square systems).
    pub passivity: Option<super::popov::PassivityVerdict>,
    /// Why passivity was not tested, when it was not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub passivity_not_tested: Option<String>,
    /// Why this order (as in the dense report).
    pub order_reason: super::reduce::OrderReason,
    /// Whether every pole of the reduced model lies in the open left half plane.
    pub stable: bool,
}

/// Reduces a sparse system ([`sparse_balanced_truncation`]) and tests the reduced model's
/// passivity when `measure.passivity` asks for it.
pub fn reduce_sparse(
    sys: &SparseStateSpace,
    choice: OrderChoice,
    opts: &AdiOptions,
    measure: &super::reduce::MeasureOptions,
) -> Result<SparseReductionReport, ReductionError> {
    if choice == OrderChoice::Fixed(0) {
        return Err(ReductionError::ZeroOrder);
    }
    let t = sparse_balanced_truncation(sys, choice, opts)?;
    let (passivity, not_tested) = if !measure.passivity {
        (None, Some("not asked for".to_string()))
    } else if t.reduced.inputs() != t.reduced.outputs() {
        (None, Some("the system is not square".to_string()))
    } else {
        match super::popov::passivity_verdict(&t.reduced) {
            Ok(v) => (Some(v), None),
            Err(
                e @ (ReductionError::Unstable { .. } | ReductionError::MarginallyStable { .. }),
            ) => (None, Some(format!("the reduced model: {e}"))),
            Err(e) => return Err(e),
        }
    };
    let order_reason = super::reduce::OrderReason::of(choice, &t.hsv, t.order);
    let stable = t.reduced.order() == 0
        || super::schur::real_schur(&t.reduced.A)
            .is_ok_and(|s| super::lyapunov::check_stable(&s).is_ok());
    Ok(SparseReductionReport {
        method: super::reduce::ReductionMethod::Balanced,
        order_reason,
        stable,
        truncation: t,
        error_bound_kind: "hinf_on_computed_values",
        hinf_error: None,
        passivity,
        passivity_not_tested: not_tested,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::balanced::{balanced_truncation, TruncationMethod};
    use crate::reduction::sparse::rc_line;

    #[test]
    fn rc_line_matches_the_dense_route() {
        let sys = rc_line(300);
        let t = sparse_balanced_truncation(&sys, OrderChoice::Fixed(10), &AdiOptions::default())
            .unwrap();
        let dense = balanced_truncation(
            &sys.to_dense(),
            OrderChoice::Fixed(10),
            TruncationMethod::Balanced,
        )
        .unwrap();
        let s1 = dense.hsv[0];
        for (k, (a, b)) in t.hsv.iter().zip(&dense.hsv).enumerate() {
            if *b < 1e-8 * s1 {
                break;
            }
            assert!((a - b).abs() <= 1e-6 * b, "hsv {k}: {a} vs {b}");
        }
        // The reduced models agree in frequency response.
        for w in [0.0, 1e-3, 0.1, 1.0] {
            let g1 = t.reduced.eval_jw(w);
            let g2 = dense.reduced.eval_jw(w);
            assert!((g1 - g2).norm() < 1e-6 * g2.norm().max(1e-3), "w {w}");
        }
    }

    #[test]
    fn complex_shifts_on_a_nonsymmetric_system() {
        // A damped chain of oscillators: complex spectrum.
        let n = 120;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, -0.05 - 0.01 * i as f64));
            if i + 1 < n {
                t.push((i, i + 1, 1.0));
                t.push((i + 1, i, -1.0));
            }
        }
        let a = crate::reduction::sparse::SparseMatrix::from_triplets(n, t).unwrap();
        let b = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
        let c = Mat::from_fn(1, n, |_, j| if j == 0 { 1.0 } else { 0.0 });
        let sys = SparseStateSpace::new(&a, b, c, Mat::zeros(1, 1)).unwrap();
        let tr = sparse_balanced_truncation(&sys, OrderChoice::Fixed(8), &AdiOptions::default())
            .unwrap();
        assert!(tr.shifts.iter().any(|s| s.1 != 0.0), "{:?}", tr.shifts);
        let dense = balanced_truncation(
            &sys.to_dense(),
            OrderChoice::Fixed(8),
            TruncationMethod::Balanced,
        )
        .unwrap();
        for k in 0..8 {
            let (a, b) = (tr.hsv[k], dense.hsv[k]);
            assert!((a - b).abs() <= 1e-6 * dense.hsv[0], "hsv {k}: {a} vs {b}");
        }
    }

    #[test]
    fn singular_and_unstable_sparse_systems_are_named() {
        // The RC line with its last node floating (no resistor to ground): A is singular, a
        // pole at the origin; the error names it (before this check the iteration ran its 400
        // steps and reported a residual of 2e-2).
        let n = 50;
        let mut t = Vec::new();
        for i in 0..n {
            let deg = usize::from(i > 0) + usize::from(i + 1 < n);
            t.push((i, i, -(deg as f64)));
            if i + 1 < n {
                t.push((i, i + 1, 1.0));
                t.push((i + 1, i, 1.0));
            }
        }
        let a = crate::reduction::sparse::SparseMatrix::from_triplets(n, t).unwrap();
        let b = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
        let c = Mat::from_fn(1, n, |_, j| if j == 0 { 1.0 } else { 0.0 });
        let sys = SparseStateSpace::new(&a, b.clone(), c.clone(), Mat::zeros(1, 1)).unwrap();
        let e = sparse_balanced_truncation(&sys, OrderChoice::Fixed(4), &AdiOptions::default())
            .unwrap_err();
        assert!(
            matches!(e, ReductionError::MarginallyStable { re, im }
                if re.abs() < 1e-10 && im == 0.0),
            "{e}"
        );
        // Every diagonal entry positive: all poles in the right half plane.
        let t: Vec<_> = (0..n).map(|i| (i, i, 1.0 + i as f64)).collect();
        let a = crate::reduction::sparse::SparseMatrix::from_triplets(n, t).unwrap();
        let sys = SparseStateSpace::new(&a, b, c, Mat::zeros(1, 1)).unwrap();
        let e = sparse_balanced_truncation(&sys, OrderChoice::Fixed(4), &AdiOptions::default())
            .unwrap_err();
        assert!(
            matches!(e, ReductionError::Unstable { re, .. } if re > 0.0),
            "{e}"
        );
    }

    #[test]
    fn non_convergence_is_named() {
        let sys = rc_line(200);
        let opts = AdiOptions {
            max_steps: 2,
            ..AdiOptions::default()
        };
        let e = sparse_balanced_truncation(&sys, OrderChoice::Fixed(4), &opts).unwrap_err();
        assert!(
            matches!(e, ReductionError::AdiNoConvergence { steps: 2, .. }),
            "{e}"
        );
    }
}
