//! Hankel singular values and square-root balanced truncation (`f64`).
//!
//! With the Gramians factored as `P = L_c L_c^T` and `Q = L_o L_o^T` ([`super::lyapunov`]),
//! the singular value decomposition
//!
//! $$
//! L_o^T L_c = W \Sigma V^T, \qquad \Sigma = \mathrm{diag}(\sigma_1 \ge \dots \ge \sigma_n)
//! $$
//!
//! gives the Hankel singular values `sigma_i = sqrt(lambda_i(P Q))` and, for an order `r`, the
//! projections (square-root method of Laub et al. and of Tombs and Postlethwaite)
//!
//! $$
//! T_R = L_c V_r \Sigma_r^{-1/2}, \qquad T_L = L_o W_r \Sigma_r^{-1/2}, \qquad
//! T_L^T T_R = I_r,
//! $$
//!
//! and the reduced model `(T_L^T A T_R, T_L^T B, C T_R, D)`, whose Gramians both equal
//! `Sigma_r`. With `r` the number of Hankel singular values above the rank tolerance
//! `n eps sigma_1` this is the balanced minimal realization: states that are uncontrollable or
//! unobservable have a zero Hankel singular value and are removed (the tolerance is reported).
//! The report's eq. 52 is the leading 2x2 block of the balanced realization of eq. 51; a
//! balanced realization is unique up to the signs of its states.
//!
//! The DC-matching variant ([`TruncationMethod::MatchDc`], singular perturbation approximation
//! of Liu and Anderson) residualizes the discarded balanced states instead of deleting them:
//!
//! $$
//! A_r = A_{11} - A_{12} A_{22}^{-1} A_{21},\ B_r = B_1 - A_{12} A_{22}^{-1} B_2,\quad
//! C_r = C_1 - C_2 A_{22}^{-1} A_{21},\ D_r = D - C_2 A_{22}^{-1} B_2,
//! $$
//!
//! so that `G_r(0) = G(0)`. Both variants satisfy the bound
//! `||G - G_r||_inf <= 2 (sigma_{r+1} + ... + sigma_n)` (Glover 1984, Enns 1984; Liu and
//! Anderson 1989). The report (appendix D.1) writes it as an equality; it is an inequality.
//!
//! The order is chosen ([`OrderChoice`]) as given, from a tolerance on the bound, from the
//! largest ratio `sigma_r / sigma_{r+1}`, or from the first ratio above a threshold (the report's
//! "order of magnitude drop": with the flagship's values `[1.52, 0.854, 0.0972, 0.0026] 1e6` the
//! largest ratio is between the third and fourth values (37x), the first one above 5x between the
//! second and third (8.8x), which is the report's order 2).
//!
//! # References
//! - A. J. Laub, M. T. Heath, C. C. Paige, R. C. Ward, IEEE TAC 32 (1987).
//! - M. S. Tombs, I. Postlethwaite, Int. J. Control 46 (1987).
//! - Y. Liu, B. D. O. Anderson, "Singular perturbation approximation of balanced systems",
//!   Int. J. Control 50 (1989).
//! - K. Glover, Int. J. Control 39 (1984); D. Enns, "Model reduction with balanced
//!   realizations: an error bound and a frequency weighted generalization", CDC (1984).

use super::lyapunov::{gramian_factors, GramianFactors};
use super::schur::real_schur;
use super::state_space::StateSpace;
use super::ReductionError;
use faer::Mat;

/// How the discarded balanced states are treated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TruncationMethod {
    /// Delete them (exact at infinite frequency: `D_r = D`).
    Balanced,
    /// Residualize them (singular perturbation: exact at DC, `G_r(0) = G(0)`).
    MatchDc,
}

/// How the reduced order is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrderChoice {
    /// This order.
    Fixed(usize),
    /// The smallest order whose bound `2 sum_{i>r} sigma_i` is at most this value.
    Tolerance(f64),
    /// The order `r` maximizing `sigma_r / sigma_{r+1}`.
    LargestGap,
    /// The smallest order `r` with `sigma_r / sigma_{r+1}` at least this ratio (the report's
    /// "order of magnitude drop"), or the minimal order if there is none.
    FirstGap(f64),
}

/// The outcome of a balanced truncation.
#[derive(Debug, Clone)]
pub struct BalancedTruncation {
    /// The reduced model.
    pub reduced: StateSpace,
    /// All Hankel singular values of the original system, descending; those below the
    /// numerical rank of the Gramian product (all under `eps sigma_1`) may be reported as the
    /// bound they cannot exceed (the rank-revealing route of `sorted_svd`).
    pub hsv: Vec<f64>,
    /// The chosen order r.
    pub order: usize,
    /// The number of Hankel singular values above the rank tolerance.
    pub minimal_order: usize,
    /// The rank tolerance `n eps sigma_1` used to decide minimality.
    pub rank_tolerance: f64,
    /// The a priori bound `2 (sigma_{r+1} + ... + sigma_n)` on `||G - G_r||_inf`.
    pub error_bound: f64,
    /// The method used.
    pub method: TruncationMethod,
}

/// The Hankel singular values of a stable system, descending.
pub fn hankel_singular_values(sys: &StateSpace) -> Result<Vec<f64>, ReductionError> {
    hankel_singular_values_with(sys, None)
}

/// [`hankel_singular_values`] on a given Schur form of `sys.A` (computed when `None`).
pub(crate) fn hankel_singular_values_with(
    sys: &StateSpace,
    schur: Option<&super::schur::RealSchur>,
) -> Result<Vec<f64>, ReductionError> {
    if sys.order() == 0 {
        return Ok(Vec::new());
    }
    if let Some(small) = super::small::balance(sys, false) {
        return Ok(small.hsv);
    }
    let f = match schur {
        Some(s) => gramian_factors(s, &sys.B, &sys.C)?,
        None => gramian_factors(&real_schur(&sys.A)?, &sys.B, &sys.C)?,
    };
    singular_values(&f.product)
}

fn singular_values(m: &Mat<f64>) -> Result<Vec<f64>, ReductionError> {
    let mut s = m
        .singular_values()
        .map_err(|_| ReductionError::Factorization {
            what: "singular value",
        })?;
    s.sort_by(|a, b| b.total_cmp(a));
    Ok(s)
}

/// The rank tolerance for Hankel singular values: `max(n, 1) eps sigma_1`.
pub fn rank_tolerance(hsv: &[f64]) -> f64 {
    hsv.len().max(1) as f64 * f64::EPSILON * hsv.first().copied().unwrap_or(0.0)
}

/// Chooses the order from the Hankel singular values; `minimal_order` caps the answer.
pub fn choose_order(
    hsv: &[f64],
    minimal_order: usize,
    choice: OrderChoice,
) -> Result<usize, ReductionError> {
    let nmin = minimal_order.min(hsv.len());
    let ratio = |r: usize| {
        if hsv[r] > 0.0 {
            hsv[r - 1] / hsv[r]
        } else {
            f64::INFINITY
        }
    };
    match choice {
        OrderChoice::Fixed(r) => {
            if r > nmin {
                Err(ReductionError::OrderTooLarge {
                    requested: r,
                    available: nmin,
                })
            } else {
                Ok(r)
            }
        }
        OrderChoice::Tolerance(tol) => {
            let mut tail = 0.0;
            let mut r = hsv.len();
            // Walk down from the full order while the bound stays within the tolerance.
            while r > 0 && 2.0 * (tail + hsv[r - 1]) <= tol {
                tail += hsv[r - 1];
                r -= 1;
            }
            Ok(r.min(nmin))
        }
        OrderChoice::LargestGap => {
            if nmin <= 1 {
                return Ok(nmin);
            }
            let best = (1..nmin)
                .max_by(|&a, &b| ratio(a).total_cmp(&ratio(b)))
                .unwrap_or(nmin);
            Ok(best)
        }
        OrderChoice::FirstGap(threshold) => {
            Ok((1..nmin).find(|&r| ratio(r) >= threshold).unwrap_or(nmin))
        }
    }
}

/// The a priori bound `2 sum_{i >= r} sigma_i` (0-based `i`).
pub fn error_bound(hsv: &[f64], r: usize) -> f64 {
    2.0 * hsv.iter().skip(r).sum::<f64>()
}

/// The SVD `L_o^T L_c = W Sigma V^T` with the singular values sorted descending. `w` and `v`
/// hold the leading singular vectors: all `n` of them, or the first `k` (the numerical rank)
/// when [`sorted_svd`] took the rank-revealing route.
pub(crate) struct SortedSvd {
    w: Mat<f64>,
    v: Mat<f64>,
    s: Vec<f64>,
}

/// From this order on [`sorted_svd`] tries the rank-revealing route.
pub const RANK_REVEALING_MIN_ORDER: usize = 64;

/// The rank-revealing route is taken when the numerical rank is at most this fraction of the
/// order (below it the pivoted QR saves less than it costs).
pub const RANK_REVEALING_MAX_FRACTION: f64 = 0.7;

/// The SVD of the Gramian factor product `M` (square, `n x n`), on its numerical range when
/// that is small.
///
/// The product of two Cholesky factors of Gramians is numerically of low rank: on the bench
/// systems only 111 of 200 and 253 of 800 singular values exceed `eps sigma_1`. A QR
/// factorization with column pivoting `M Pi = Q R` exposes it: with `k` the least index whose
/// trailing block `R_22 = R[k.., k..]` has `|R_22|_F <= eps |r_11|` (and `|r_11| <= sigma_1`),
/// `M = Q_k R_1 Pi^T + E` with `R_1 = R[..k, ..]` and `|E|_2 <= |R_22|_F <= eps sigma_1`: a
/// perturbation of the size of the backward error of the full SVD itself (Weyl's inequality
/// bounds the change of every singular value by it). The thin SVD of the `k x n` block
/// `R_1 = U Sigma V^T` then gives the leading triplets `W = Q [U; 0]`, `Z = Pi V`, at about a
/// third of the cost of the full SVD at n = 800. The other `n - k` singular values of `M` are
/// at most `|R_22|_2` (Weyl again: `R` minus its rank-`k` part is `R_22`) and at most
/// `sigma_k`; they are reported as `min(|R_22|_F, sigma_k)`, so that the values stay
/// descending and the error bound `2 sum sigma_i` stays an upper bound (both up to the same
/// `eps sigma_1`). Below
/// [`RANK_REVEALING_MIN_ORDER`], or when `k > RANK_REVEALING_MAX_FRACTION n`, the full SVD runs.
pub(crate) fn sorted_svd(m: &Mat<f64>) -> Result<SortedSvd, ReductionError> {
    if let Some(svd) = rank_revealing_svd(m) {
        return Ok(svd);
    }
    full_sorted_svd(m)
}

/// The rank-revealing route of [`sorted_svd`]; `None` when it does not apply or fails.
fn rank_revealing_svd(m: &Mat<f64>) -> Option<SortedSvd> {
    let n = m.nrows();
    if n < RANK_REVEALING_MIN_ORDER || m.ncols() != n {
        return None;
    }
    let qr = m.col_piv_qr();
    let r = qr.R();
    let r00 = r[(0, 0)].abs();
    if !(r00 > 0.0 && r00.is_finite()) {
        return None;
    }
    // tails[k] = |R[k.., k..]|_F^2: the rows of R from k on, each nonzero from its diagonal on.
    let mut tails = vec![0.0f64; n + 1];
    for i in (0..n).rev() {
        let row: f64 = (i..n).map(|j| r[(i, j)] * r[(i, j)]).sum();
        tails[i] = tails[i + 1] + row;
    }
    if !tails[0].is_finite() {
        return None;
    }
    let delta = f64::EPSILON * r00;
    let k = (1..=n).find(|&k| tails[k].sqrt() <= delta)?;
    if k as f64 > RANK_REVEALING_MAX_FRACTION * n as f64 {
        return None;
    }
    let svd = r.get(..k, ..).thin_svd().ok()?;
    let (u, v) = (svd.U(), svd.V());
    let sv = svd.S().column_vector();
    if (1..k).any(|i| sv[i] > sv[i - 1]) || (0..k).any(|i| !sv[i].is_finite()) {
        return None;
    }
    // W = Q [U; 0] (n x k), by the Householder factors of the pivoted QR.
    let mut w = Mat::<f64>::zeros(n, k);
    w.as_mut().get_mut(..k, ..).copy_from(u);
    {
        use faer::dyn_stack::{MemBuffer, MemStack};
        use faer::linalg::householder as hh;
        let (basis, coeff) = (qr.Q_basis(), qr.Q_coeff());
        let req = hh::apply_block_householder_sequence_on_the_left_in_place_scratch::<f64>(
            basis.nrows(),
            coeff.nrows(),
            k,
        );
        hh::apply_block_householder_sequence_on_the_left_in_place_with_conj(
            basis,
            coeff,
            faer::Conj::No,
            w.as_mut(),
            faer::Par::Seq,
            MemStack::new(&mut MemBuffer::new(req)),
        );
    }
    // Z = Pi V: row j of V belongs to the column fwd[j] of M.
    let (fwd, _) = qr.P().arrays();
    let mut z = Mat::<f64>::zeros(n, k);
    for (j, &col) in fwd.iter().enumerate() {
        for c in 0..k {
            z[(col, c)] = v[(j, c)];
        }
    }
    // The tail: at most |R_22|_F, and (up to the same eps sigma_1) at most sigma_k.
    let bound = tails[k].sqrt().min(sv[k - 1]);
    let mut s: Vec<f64> = (0..k).map(|i| sv[i]).collect();
    s.resize(n, bound);
    Some(SortedSvd { w, v: z, s })
}

/// The full SVD of `m` (every singular vector), sorted descending.
fn full_sorted_svd(m: &Mat<f64>) -> Result<SortedSvd, ReductionError> {
    let svd = m.thin_svd().map_err(|_| ReductionError::Factorization {
        what: "singular value",
    })?;
    let (w, v) = (svd.U(), svd.V());
    let sv = svd.S().column_vector();
    let k = sv.nrows();
    // faer returns the singular values in non-increasing order; keep an index map anyway.
    let mut idx: Vec<usize> = (0..k).collect();
    idx.sort_by(|&a, &b| sv[b].total_cmp(&sv[a]));
    Ok(SortedSvd {
        w: Mat::from_fn(w.nrows(), k, |i, j| w[(i, idx[j])]),
        v: Mat::from_fn(v.nrows(), k, |i, j| v[(i, idx[j])]),
        s: idx.iter().map(|&i| sv[i]).collect(),
    })
}

/// The balanced model of order `r` in the Schur basis `A = U T U^T`: with
/// `R_o S_c = W Sigma Z^T` ([`GramianFactors`]), the projections are
/// `T_L = R_o^T W_r Sigma_r^{-1/2}` and `T_R = S_c Z_r Sigma_r^{-1/2}` (so `T_L^T T_R = I_r`;
/// in the original coordinates they are `U T_L` and `U T_R`), and the model is
/// `(T_L^T T T_R, T_L^T U^T B, C U T_R, D)`. Both triangular factors are applied as such.
pub(crate) fn project(
    schur: &super::schur::RealSchur,
    f: &GramianFactors,
    svd: &SortedSvd,
    r: usize,
    d: &Mat<f64>,
) -> StateSpace {
    use faer::linalg::matmul::triangular::{matmul, BlockStructure};
    let n = f.ro.nrows();
    let wr = Mat::from_fn(n, r, |i, j| svd.w[(i, j)] / svd.s[j].sqrt());
    let zr = Mat::from_fn(n, r, |i, j| svd.v[(i, j)] / svd.s[j].sqrt());
    // A triangular factor times a full n x r block.
    let tri_mul = |tri: faer::MatRef<'_, f64>, structure: BlockStructure, x: &Mat<f64>| {
        let mut out = Mat::<f64>::zeros(n, r);
        matmul(
            out.as_mut(),
            BlockStructure::Rectangular,
            faer::Accum::Replace,
            tri,
            structure,
            x.as_ref(),
            BlockStructure::Rectangular,
            1.0,
            faer::Par::Seq,
        );
        out
    };
    let tl = tri_mul(f.ro.transpose(), BlockStructure::TriangularLower, &wr);
    let tr = tri_mul(f.sc.as_ref(), BlockStructure::TriangularUpper, &zr);
    let tlt = tl.transpose();
    StateSpace {
        A: tlt * (&schur.T * &tr),
        B: tlt * &f.ub,
        C: &f.cu * &tr,
        D: d.clone(),
    }
}

/// The balanced minimal realization (all states with a Hankel singular value above the rank
/// tolerance) and the Hankel singular values.
pub fn balanced_realization(sys: &StateSpace) -> Result<(StateSpace, Vec<f64>), ReductionError> {
    let bt = balanced_truncation(
        sys,
        OrderChoice::Fixed(usize::MAX),
        TruncationMethod::Balanced,
    );
    match bt {
        Err(ReductionError::OrderTooLarge { available, .. }) => {
            let bt = balanced_truncation(
                sys,
                OrderChoice::Fixed(available),
                TruncationMethod::Balanced,
            )?;
            Ok((bt.reduced, bt.hsv))
        }
        Ok(bt) => Ok((bt.reduced, bt.hsv)),
        Err(e) => Err(e),
    }
}

/// Balanced truncation (square-root method) of a stable system.
///
/// `G(s) = 1/(s + 1) + 1/(s + 100)` has one dominant state; truncated to order 1 with the
/// discarded state residualized, the reduced model keeps the DC gain `G(0) = 1.01` and stays
/// within the a priori bound `2 sigma_2`:
///
/// ```
/// use cauer::reduction::{balanced_truncation, OrderChoice, StateSpace, TruncationMethod};
///
/// // (2 s + 101) / (s^2 + 101 s + 100), descending coefficients.
/// let (sys, polynomial_part) =
///     StateSpace::from_transfer_function(&[2.0, 101.0], &[1.0, 101.0, 100.0]).unwrap();
/// assert!(polynomial_part.is_empty());
/// let bt = balanced_truncation(&sys, OrderChoice::Fixed(1), TruncationMethod::MatchDc).unwrap();
/// assert_eq!(bt.reduced.order(), 1);
/// assert!(bt.hsv[1] < bt.hsv[0] / 10.0);
/// assert_eq!(bt.error_bound, 2.0 * bt.hsv[1]);
/// let (num, den) = bt.reduced.to_transfer_function().unwrap();
/// let dc = num.last().unwrap() / den.last().unwrap();
/// assert!((dc - 1.01).abs() < 1e-9);
/// // The error at 1 rad/s is below the bound.
/// let g = |s: num_complex::Complex64| 1.0 / (s + 1.0) + 1.0 / (s + 100.0);
/// let s = num_complex::Complex64::new(0.0, 1.0);
/// let gr = num.iter().fold(s * 0.0, |acc, c| acc * s + c) / den.iter().fold(s * 0.0, |acc, c| acc * s + c);
/// assert!((g(s) - gr).norm() <= bt.error_bound);
/// ```
pub fn balanced_truncation(
    sys: &StateSpace,
    choice: OrderChoice,
    method: TruncationMethod,
) -> Result<BalancedTruncation, ReductionError> {
    balanced_truncation_with(sys, choice, method, None)
}

/// [`balanced_truncation`] whose general route uses a given Schur form of `sys.A` (computed
/// when `None`); the small fast path is tried first either way.
pub(crate) fn balanced_truncation_with(
    sys: &StateSpace,
    choice: OrderChoice,
    method: TruncationMethod,
    schur: Option<&super::schur::RealSchur>,
) -> Result<BalancedTruncation, ReductionError> {
    let n = sys.order();
    if n == 0 {
        let r = choose_order(&[], 0, choice)?;
        return Ok(BalancedTruncation {
            reduced: sys.clone(),
            hsv: Vec::new(),
            order: r,
            minimal_order: 0,
            rank_tolerance: 0.0,
            error_bound: 0.0,
            method,
        });
    }
    // Small, well-conditioned systems take the allocation-free fast path of `small`.
    if let Some(small) = super::small::balance(sys, true) {
        let tol = rank_tolerance(&small.hsv);
        let nmin = small.hsv.iter().filter(|&&s| s > tol).count();
        let r = choose_order(&small.hsv, nmin, choice)?;
        let reduced = match method {
            TruncationMethod::Balanced => small.project(sys, r),
            TruncationMethod::MatchDc => {
                let full = small.project(sys, nmin);
                residualize(&full.A, &full.B, &full.C, &sys.D, r)?
            }
        };
        return Ok(BalancedTruncation {
            reduced,
            error_bound: error_bound(&small.hsv, r),
            hsv: small.hsv,
            order: r,
            minimal_order: nmin,
            rank_tolerance: tol,
            method,
        });
    }
    match schur {
        Some(s) => balanced_truncation_on(sys, s, choice, method),
        None => balanced_truncation_on(sys, &real_schur(&sys.A)?, choice, method),
    }
}

/// Balanced truncation of a stable system given the real Schur form of its `A` (the general
/// route of [`balanced_truncation`]; the caller reuses the form, e.g. for the error's norm).
pub fn balanced_truncation_on(
    sys: &StateSpace,
    schur: &super::schur::RealSchur,
    choice: OrderChoice,
    method: TruncationMethod,
) -> Result<BalancedTruncation, ReductionError> {
    let f = gramian_factors(schur, &sys.B, &sys.C)?;
    let mut svd = sorted_svd(&f.product)?;
    let hsv = svd.s.clone();
    let tol = rank_tolerance(&hsv);
    let nmin = hsv.iter().filter(|&&s| s > tol).count();
    let r = choose_order(&hsv, nmin, choice)?;
    let keep = match method {
        TruncationMethod::Balanced => r,
        TruncationMethod::MatchDc => nmin,
    };
    if keep > svd.w.ncols() {
        // Not reached (the numerical rank bounds the minimal order), kept as a guard.
        svd = full_sorted_svd(&f.product)?;
    }
    let full = project(schur, &f, &svd, keep, &sys.D);
    let reduced = match method {
        TruncationMethod::Balanced => full,
        TruncationMethod::MatchDc => residualize(&full.A, &full.B, &full.C, &sys.D, r)?,
    };
    Ok(BalancedTruncation {
        reduced,
        error_bound: error_bound(&hsv, r),
        hsv,
        order: r,
        minimal_order: nmin,
        rank_tolerance: tol,
        method,
    })
}

/// Singular perturbation: residualizes the states `r..` of `(A, B, C, D)`.
#[allow(non_snake_case)]
pub fn residualize(
    A: &Mat<f64>,
    B: &Mat<f64>,
    C: &Mat<f64>,
    D: &Mat<f64>,
    r: usize,
) -> Result<StateSpace, ReductionError> {
    use faer::prelude::Solve;
    let n = A.nrows();
    let k = n - r;
    let a11 = A.get(..r, ..r).to_owned();
    let a12 = A.get(..r, r..).to_owned();
    let a21 = A.get(r.., ..r).to_owned();
    let a22 = A.get(r.., r..).to_owned();
    let b1 = B.get(..r, ..).to_owned();
    let b2 = B.get(r.., ..).to_owned();
    let c1 = C.get(.., ..r).to_owned();
    let c2 = C.get(.., r..).to_owned();
    if k == 0 {
        return Ok(StateSpace {
            A: a11,
            B: b1,
            C: c1,
            D: D.clone(),
        });
    }
    let lu = a22.partial_piv_lu();
    // A22 of a balanced stable system is stable, hence invertible; check the solve anyway.
    let x21 = lu.solve(&a21);
    let x2b = lu.solve(&b2);
    if !(x21.norm_max().is_finite() && x2b.norm_max().is_finite()) {
        return Err(ReductionError::SingularEquation { pivot: 0.0 });
    }
    Ok(StateSpace {
        A: &a11 - &a12 * &x21,
        B: &b1 - &a12 * &x2b,
        C: &c1 - &c2 * &x21,
        D: D - &c2 * &x2b,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::reduction::hinf::hinf_norm;
    use crate::reduction::lyapunov::tests::lcg;

    /// The Gramian factor product of a random stable system of order 120 (poles spread over
    /// four decades, the kind of the bench systems) is numerically of low rank, so the
    /// rank-revealing SVD applies; it must agree with the full SVD to rounding, reconstruct the
    /// product on its range, keep orthonormal vectors, and report the tail as a bound below
    /// `eps sigma_1` and above the full SVD's tail.
    #[test]
    fn the_rank_revealing_svd_agrees_with_the_full_svd() {
        let n = 120;
        let mut seed = 3u64;
        // Uniform in [-0.5, 0.5) (lcg's [-1, 1) halved, exactly).
        let mut rnd = || lcg(&mut seed) * 0.5;
        let q = Mat::from_fn(n, n, |_, _| rnd()).qr().compute_Q();
        let poles: Vec<f64> = (0..n).map(|_| -(10f64.powf(4.0 * rnd()))).collect();
        let a = Mat::from_fn(n, n, |i, j| q[(i, j)] * poles[j]) * q.transpose();
        let b = Mat::from_fn(n, 1, |_, _| rnd());
        let c = Mat::from_fn(1, n, |_, _| rnd());
        let schur = real_schur(&a).unwrap();
        let m = gramian_factors(&schur, &b, &c).unwrap().product;
        let rr = rank_revealing_svd(&m).expect("numerically of low rank");
        let k = rr.w.ncols();
        assert!(k < n * 7 / 10, "numerical rank {k}");
        let full = full_sorted_svd(&m).unwrap();
        let s1 = full.s[0];
        for i in 0..n {
            assert!(
                (rr.s[i] - full.s[i]).abs() <= 4.0 * f64::EPSILON * s1,
                "{i}"
            );
        }
        let tail = rr.s[n - 1];
        assert!(tail <= f64::EPSILON * s1 && tail >= full.s[k], "{tail}");
        assert!((1..n).all(|i| rr.s[i] <= rr.s[i - 1]), "descending");
        let rebuilt = Mat::from_fn(n, k, |i, j| rr.w[(i, j)] * rr.s[j]) * rr.v.transpose();
        let res = (&rebuilt - &m).norm_l2();
        assert!(res <= 32.0 * f64::EPSILON * s1, "{res} vs {s1}");
        let eye = Mat::<f64>::identity(k, k);
        assert!((rr.w.transpose() * &rr.w - &eye).norm_max() < 1e-13);
        assert!((rr.v.transpose() * &rr.v - &eye).norm_max() < 1e-13);
        // A matrix of full numerical rank takes the full SVD.
        assert!(rank_revealing_svd(&q).is_none());
    }

    /// Multiplies descending polynomials.
    pub(crate) fn mul(p: &[f64], q: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; p.len() + q.len() - 1];
        for (i, a) in p.iter().enumerate() {
            for (j, b) in q.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        out
    }

    /// The flagship actuator impedance Za = Zp (1/BR - 1) in f64 (docs/errata.md, "The flagship,
    /// reconstructed"): Zp = Jt s + B + kh/s, BR = [(s+3/5)(s+5/6)/((s+1/10)(s+5))]^2. The common
    /// factor s of Zp's denominator and of (den BR - num BR) is cancelled by hand.
    pub(crate) fn flagship_za() -> (Vec<f64>, Vec<f64>) {
        let (jt, b, kh) = (23200.0, 226000.0, 88245.05);
        let nbr = mul(
            &mul(&[1.0, 0.6], &[1.0, 5.0 / 6.0]),
            &mul(&[1.0, 0.6], &[1.0, 5.0 / 6.0]),
        );
        let dbr = mul(
            &mul(&[1.0, 0.1], &[1.0, 5.0]),
            &mul(&[1.0, 0.1], &[1.0, 5.0]),
        );
        // (dbr - nbr) / s: drop the (zero) constant and the cancelled s^4 terms.
        let diff: Vec<f64> = (1..4).map(|k| dbr[k] - nbr[k]).collect();
        let num = mul(&[jt, b, kh], &diff);
        (num, nbr)
    }

    /// The report's eq. 51, taken literally (A12 printed -3.055).
    pub(crate) fn eq51_literal() -> StateSpace {
        let a = [
            [-2.867, -3.055, -1.433, -0.25],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        let c = [1.725e6, 5.628e6, 2.698e6, 2.873e5];
        StateSpace {
            A: Mat::from_fn(4, 4, |i, j| a[i][j]),
            B: Mat::from_fn(4, 1, |i, _| if i == 0 { 1.0 } else { 0.0 }),
            C: Mat::from_fn(1, 4, |_, j| c[j]),
            D: Mat::from_fn(1, 1, |_, _| 1.702e5),
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Compares a reduced 2nd-order model with eq. 52 (up to state signs) and eq. 53.
    #[allow(clippy::needless_range_loop)]
    fn check_eq52_53(red: &StateSpace, tol52: f64, tol53: f64) {
        let a52: [[f64; 2]; 2] = [[-0.7043, -0.6297], [0.6297, -0.0484]];
        let b52: [f64; 2] = [-1465.0, 287.7];
        let c52: [f64; 2] = [-1465.0, -287.7];
        for i in 0..2 {
            assert!(
                rel(red.B[(i, 0)].abs(), b52[i].abs()) < tol52,
                "B {i}: {}",
                red.B[(i, 0)]
            );
            assert!(
                rel(red.C[(0, i)].abs(), c52[i].abs()) < tol52,
                "C {i}: {}",
                red.C[(0, i)]
            );
            for j in 0..2 {
                assert!(
                    rel(red.A[(i, j)].abs(), a52[i][j].abs()) < tol52,
                    "A {i}{j}: {}",
                    red.A[(i, j)]
                );
            }
        }
        // Signs: the diagonal of A is fixed; the off-diagonal pair is skew as in eq. 52.
        assert!(red.A[(0, 0)] < 0.0 && red.A[(1, 1)] < 0.0);
        assert!(red.A[(0, 1)] * red.A[(1, 0)] < 0.0);
        let (num, den) = red.to_transfer_function().unwrap();
        let num53 = [1.702e5, 2.192e6, 6.498e5];
        let den53 = [1.0, 0.7527, 0.4306];
        for k in 0..3 {
            assert!(rel(num[k], num53[k]) < tol53, "num {k}: {}", num[k]);
            assert!(rel(den[k], den53[k]) < tol53, "den {k}: {}", den[k]);
        }
    }

    #[test]
    fn report_eq51_taken_literally_reproduces_hsv_and_eq52_53() {
        // Appendix D "G_error" holds the Hankel singular values in units of 1e6 (errata E2).
        let sys = eq51_literal();
        let bt =
            balanced_truncation(&sys, OrderChoice::Fixed(2), TruncationMethod::Balanced).unwrap();
        let report_hsv = [1.5235e6, 0.8543e6, 0.0972e6, 0.0026e6];
        for (k, (got, want)) in bt.hsv.iter().zip(report_hsv).enumerate() {
            // The last value is printed with two significant digits.
            let tol = if k < 3 { 1e-3 } else { 0.03 };
            assert!(rel(*got, want) < tol, "hsv {k}: {got}");
        }
        check_eq52_53(&bt.reduced, 3e-3, 2e-3);
        let h = hinf_norm(&sys.difference(&bt.reduced).unwrap(), 1e-9).unwrap();
        assert!(
            h.value <= bt.error_bound,
            "{} > {}",
            h.value,
            bt.error_bound
        );
        // The report's "order of magnitude drop": the first ratio above 5 is at order 2.
        assert_eq!(
            choose_order(&bt.hsv, 4, OrderChoice::FirstGap(5.0)).unwrap(),
            2
        );
        assert_eq!(
            choose_order(&bt.hsv, 4, OrderChoice::LargestGap).unwrap(),
            3
        );
    }

    #[test]
    fn flagship_za_reduces_to_eq53_within_the_report_accuracy() {
        // The exact Za differs from eq. 51 by about 2 % in Za(0) (errata E1), so the
        // comparison with eq. 51-53 is to a few percent only.
        let (num, den) = flagship_za();
        let (za, poly) = StateSpace::from_transfer_function(&num, &den).unwrap();
        assert!(poly.is_empty());
        // Eq. 44 to its printed rounding (a4/b4 = 2.63e18/1.55e13 etc.): D and Za(0).
        assert!(rel(za.D[(0, 0)], 2.63e18 / 1.55e13) < 3e-3);
        assert!(rel(za.dc_gain()[(0, 0)], 5.00e18 / 3.87e12) < 3e-3);
        let bt = balanced_truncation(&za, OrderChoice::FirstGap(5.0), TruncationMethod::Balanced)
            .unwrap();
        assert_eq!(bt.order, 2);
        let report_hsv = [1.5235e6, 0.8543e6, 0.0972e6, 0.0026e6];
        for (k, (got, want)) in bt.hsv.iter().zip(report_hsv).enumerate() {
            let tol = if k < 3 { 0.03 } else { 0.12 };
            assert!(rel(*got, want) < tol, "hsv {k}: {got}");
        }
        // The small entry A22 = -0.0484 moves most (6 %); the others agree to 4 %.
        check_eq52_53(&bt.reduced, 0.07, 0.04);
        let h = hinf_norm(&za.difference(&bt.reduced).unwrap(), 1e-9).unwrap();
        assert!(
            h.value <= bt.error_bound,
            "{} > {}",
            h.value,
            bt.error_bound
        );
        // The largest error is at DC, where truncation is least accurate; matching DC fixes it.
        let dc =
            balanced_truncation(&za, OrderChoice::Fixed(2), TruncationMethod::MatchDc).unwrap();
        assert!(rel(dc.reduced.dc_gain()[(0, 0)], za.dc_gain()[(0, 0)]) < 1e-10);
        let hdc = hinf_norm(&za.difference(&dc.reduced).unwrap(), 1e-9).unwrap();
        assert!(hdc.value <= dc.error_bound);
    }
}

#[cfg(test)]
mod random_tests {
    use super::*;
    use crate::reduction::hinf::hinf_norm;
    use crate::reduction::lyapunov::tests::lcg;

    /// A seeded random stable system of order n with m inputs and p outputs.
    pub(crate) fn random_system(n: usize, m: usize, p: usize, seed: &mut u64) -> StateSpace {
        let a = Mat::from_fn(n, n, |_, _| lcg(seed));
        let ev = a.eigenvalues().unwrap();
        let max_re = ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        let shift = max_re + 0.05 + 0.5 * lcg(seed).abs();
        StateSpace {
            A: Mat::from_fn(n, n, |i, j| a[(i, j)] - if i == j { shift } else { 0.0 }),
            B: Mat::from_fn(n, m, |_, _| lcg(seed)),
            C: Mat::from_fn(p, n, |_, _| lcg(seed)),
            D: Mat::from_fn(p, m, |_, _| lcg(seed)),
        }
    }

    #[test]
    fn bound_holds_and_gramians_are_balanced_on_random_systems() {
        let mut seed = 2026;
        for trial in 0..12 {
            let n = 3 + trial % 8;
            let (m, p) = if trial % 3 == 0 { (2, 2) } else { (1, 1) };
            let sys = random_system(n, m, p, &mut seed);
            let gnorm = hinf_norm(&sys, 1e-9).unwrap().value;
            for r in 1..n {
                for method in [TruncationMethod::Balanced, TruncationMethod::MatchDc] {
                    let bt = balanced_truncation(&sys, OrderChoice::Fixed(r), method).unwrap();
                    let err = hinf_norm(&sys.difference(&bt.reduced).unwrap(), 1e-9).unwrap();
                    // The measured error is at least the largest discarded value (Glover) and at
                    // most the bound (equal to it when one state is removed), up to rounding
                    // relative to the size of G.
                    let slack = 1e-6 * bt.error_bound + 1e-10 * gnorm;
                    assert!(
                        err.value <= bt.error_bound + slack,
                        "trial {trial} r {r} {method:?}: {} > {}",
                        err.value,
                        bt.error_bound
                    );
                    assert!(
                        err.upper >= bt.hsv[r] * (1.0 - 1e-6),
                        "trial {trial} r {r}: {} < sigma_r+1 {}",
                        err.upper,
                        bt.hsv[r]
                    );
                }
            }
            // The truncated model's Gramians are diag(sigma_1..sigma_r).
            let r = n - 1;
            let bt = balanced_truncation(&sys, OrderChoice::Fixed(r), TruncationMethod::Balanced)
                .unwrap();
            let red = &bt.reduced;
            let p_gram =
                crate::reduction::lyapunov::solve_lyapunov(&red.A, &(&red.B * red.B.transpose()))
                    .unwrap();
            let q_gram = crate::reduction::lyapunov::solve_lyapunov(
                &red.A.transpose().to_owned(),
                &(red.C.transpose() * &red.C),
            )
            .unwrap();
            for i in 0..r {
                for j in 0..r {
                    let want = if i == j { bt.hsv[i] } else { 0.0 };
                    assert!((p_gram[(i, j)] - want).abs() < 1e-8 * bt.hsv[0], "P {i}{j}");
                    assert!((q_gram[(i, j)] - want).abs() < 1e-8 * bt.hsv[0], "Q {i}{j}");
                }
            }
        }
    }

    #[test]
    fn non_minimal_states_are_removed_with_the_tolerance_reported() {
        // 1/(s+1) realized with an extra uncontrollable state and an extra unobservable one.
        let a = Mat::from_fn(
            3,
            3,
            |i, j| if i == j { [-1.0, -2.0, -3.0][i] } else { 0.0 },
        );
        let b = Mat::from_fn(3, 1, |i, _| [1.0, 0.0, 1.0][i]);
        let c = Mat::from_fn(1, 3, |_, j| [1.0, 1.0, 0.0][j]);
        let sys = StateSpace {
            A: a,
            B: b,
            C: c,
            D: Mat::zeros(1, 1),
        };
        let (bal, hsv) = balanced_realization(&sys).unwrap();
        assert_eq!(bal.order(), 1);
        assert!((hsv[0] - 0.5).abs() < 1e-14);
        assert!(hsv[1] <= rank_tolerance(&hsv));
        assert!((bal.A[(0, 0)] + 1.0).abs() < 1e-12);
        let err = balanced_truncation(&sys, OrderChoice::Fixed(2), TruncationMethod::Balanced)
            .unwrap_err();
        assert_eq!(
            err,
            ReductionError::OrderTooLarge {
                requested: 2,
                available: 1
            }
        );
    }

    #[test]
    fn tolerance_choice_respects_the_bound() {
        let hsv = [3.0, 1.0, 0.1, 0.01];
        assert_eq!(
            choose_order(&hsv, 4, OrderChoice::Tolerance(0.25)).unwrap(),
            2
        );
        assert_eq!(
            choose_order(&hsv, 4, OrderChoice::Tolerance(0.01)).unwrap(),
            4
        );
        assert_eq!(
            choose_order(&hsv, 4, OrderChoice::Tolerance(0.021)).unwrap(),
            3
        );
        assert_eq!(
            choose_order(&hsv, 4, OrderChoice::FirstGap(5.0)).unwrap(),
            2
        );
        let hsv = [3.0, 0.1, 0.05, 0.01];
        assert_eq!(choose_order(&hsv, 4, OrderChoice::LargestGap).unwrap(), 1);
        assert_eq!(
            choose_order(&hsv, 3, OrderChoice::FirstGap(50.0)).unwrap(),
            3
        );
    }
}
