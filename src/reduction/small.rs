//! A fast path of balanced truncation for small, well-conditioned systems (`f64`).
//!
//! For `n <= SMALL_ORDER` states the general route ([`super::schur`], [`super::lyapunov`],
//! faer's SVD) spends most of its few microseconds on set-up and allocation. Here everything
//! lives in fixed-size arrays:
//!
//! 1. the Gramians from the Lyapunov equations `A P + P A^T + B B^T = 0` and
//!    `A^T Q + Q A + C^T C = 0` written in Kronecker form on their `n (n + 1) / 2` independent
//!    entries (`P` symmetric) and solved by Gaussian elimination with partial pivoting;
//! 2. their Cholesky factors `P = L_c L_c^T`, `Q = L_o L_o^T`;
//! 3. the SVD `L_o^T L_c = W Sigma V^T` by one-sided Jacobi rotations (Hestenes), which is
//!    accurate to a few ulps relative to each singular value of a well-conditioned matrix;
//! 4. the square-root projections `T_R = L_c V_r Sigma_r^{-1/2}`, `T_L = L_o W_r Sigma_r^{-1/2}`
//!    and the reduced model `(T_L^T A T_R, T_L^T B, C T_R, D)`, as in [`super::balanced`].
//!
//! Forming `P` and `Q` (rather than their factors, as Hammarling's method does) costs accuracy
//! in the small Hankel singular values when a Gramian is ill-conditioned, and the Kronecker
//! solve does not look at the eigenvalues. So the fast path **declines** (returns `None`, and
//! the caller takes the general route, which also names an unstable or marginally stable
//! eigenvalue) unless every check below holds:
//! - each elimination pivot is at least `PIVOT_TOL` times the largest one (a Lyapunov operator
//!   that is nearly singular means two eigenvalues nearly summing to zero);
//! - both Cholesky factorizations succeed with `(max_i l_ii / min_i l_ii)^2 <= GRAMIAN_COND_MAX`
//!   (a lower bound of the condition number of the Gramian);
//! - the Jacobi iteration converges and no Hankel singular value is zero.
//!
//! Gaussian elimination with partial pivoting is backward stable, so a residual test would
//! add nothing; the pivot and condition limits keep the forward error of the Gramians, and so
//! of the Hankel singular values, near `1e-10` relative on the systems accepted. The unit tests
//! compare both routes on random systems.
//!
//! A positive definite `P` that solves `A P + P A^T = -B B^T` proves that no eigenvalue of `A`
//! has a positive real part (for a left eigenvector `v`, `2 Re(lambda) v* P v = -|B^T v|^2`);
//! an eigenvalue on the axis makes the operator singular, which the pivot test catches. The
//! flagship's companion-form realization (eq. 51) has Gramians with condition numbers far above
//! the limit and always takes the general route.

use super::state_space::StateSpace;
use faer::Mat;

/// The largest order handled here.
pub const SMALL_ORDER: usize = 6;
/// The smallest accepted pivot, relative to the largest.
const PIVOT_TOL: f64 = 1e-6;
/// The largest accepted (estimated) condition number of a Gramian.
const GRAMIAN_COND_MAX: f64 = 1e4;

/// A square matrix of order `N` (the order of the system: every loop bound is a constant).
pub type Sq<const N: usize> = [[f64; N]; N];

/// The balanced quantities of a small system: Hankel singular values (descending) and the
/// full-order projections (columns in the order of the singular values).
pub struct SmallBalance {
    n: usize,
    /// The Hankel singular values, descending.
    pub hsv: Vec<f64>,
    /// The balanced realization of all `n` states, row-major and one after the other:
    /// `T_L^T A T_R` (`n` x `n`), `T_L^T B` (`n` x `m`), `C T_R` (`p` x `n`), with
    /// `T_L = L_o W Sigma^{-1/2}` and `T_R = L_c V Sigma^{-1/2}`.
    abc: Vec<f64>,
}

/// `a > b`, false when either is NaN (so that a NaN always makes the fast path decline).
#[inline]
fn greater(a: f64, b: f64) -> bool {
    a > b
}

fn load<const N: usize>(m: &Mat<f64>) -> Sq<N> {
    let mut a = [[0.0; N]; N];
    for (i, row) in a.iter_mut().enumerate().take(m.nrows()) {
        for (j, x) in row.iter_mut().enumerate().take(m.ncols()) {
            *x = m[(i, j)];
        }
    }
    a
}

/// The index of the entry `(i, j)`, `i <= j`, of a symmetric matrix of order `n`.
#[inline]
fn sym_index<const N: usize>(i: usize, j: usize) -> usize {
    let n = N;
    let (i, j) = if i <= j { (i, j) } else { (j, i) };
    i * n - i * (i + 1) / 2 + j
}

/// Solves both `A P + P A^T + W_p = 0` and `A^T Q + Q A + W_q = 0` for symmetric `P`, `Q`
/// (order `N`, `K = N (N + 1) / 2` unknowns each), or `None` when a pivot is small.
///
/// Write `L_A(X) = A X + X A^T` on the `K` entries `x_k = X_ij`, `i <= j`, as the matrix `M`.
/// Under the trace inner product `<X, Y> = sum_ij X_ij Y_ij = x^T D y` (with `d_k = 2` for an
/// off-diagonal entry, 1 on the diagonal) `L_{A^T}` is the adjoint of `L_A`, so its matrix is
/// `D^{-1} M^T D`: one LU factorization of `M` solves both equations.
#[allow(clippy::needless_range_loop)]
pub fn lyapunov_pair<const N: usize, const K: usize>(
    a: &Sq<N>,
    w_p: &Sq<N>,
    w_q: &Sq<N>,
) -> Option<(Sq<N>, Sq<N>)> {
    debug_assert_eq!(K, N * (N + 1) / 2);
    let mut m = [[0.0; K]; K];
    let mut b = [0.0; K];
    let mut d = [0.0; K];
    for i in 0..N {
        for j in i..N {
            let row = sym_index::<N>(i, j);
            // (A X)_ij + (X A^T)_ij = sum_l A_il X_lj + sum_l X_il A_jl.
            for l in 0..N {
                m[row][sym_index::<N>(l, j)] += a[i][l];
                m[row][sym_index::<N>(i, l)] += a[j][l];
            }
            let weight = if i == j { 1.0 } else { 2.0 };
            b[row] = -w_p[i][j];
            d[row] = -weight * w_q[i][j];
        }
    }
    // LU with partial pivoting: row `r` of the factors is row `perm[r]` of `M`.
    let mut perm = [0usize; K];
    for (k, p) in perm.iter_mut().enumerate() {
        *p = k;
    }
    let mut max_pivot = 0.0f64;
    for c in 0..K {
        let mut p = c;
        for r in c + 1..K {
            if m[r][c].abs() > m[p][c].abs() {
                p = r;
            }
        }
        let piv = m[p][c];
        max_pivot = max_pivot.max(piv.abs());
        if !greater(piv.abs(), PIVOT_TOL * max_pivot) {
            return None;
        }
        m.swap(c, p);
        perm.swap(c, p);
        let inv = 1.0 / piv;
        let (top, bottom) = m.split_at_mut(c + 1);
        let pivot_row = &top[c];
        for row in bottom.iter_mut() {
            let f = row[c] * inv;
            row[c] = f;
            if f != 0.0 {
                for (x, y) in row[c + 1..].iter_mut().zip(&pivot_row[c + 1..]) {
                    *x -= f * y;
                }
            }
        }
    }
    // A later pivot much larger than an earlier one also declines.
    for c in 0..K {
        if !greater(m[c][c].abs(), PIVOT_TOL * max_pivot) {
            return None;
        }
    }
    // M x = b: L y = b[perm], U x = y.
    let mut x = [0.0; K];
    for r in 0..K {
        let mut s = b[perm[r]];
        for cc in 0..r {
            s -= m[r][cc] * x[cc];
        }
        x[r] = s;
    }
    for r in (0..K).rev() {
        let mut s = x[r];
        for cc in r + 1..K {
            s -= m[r][cc] * x[cc];
        }
        x[r] = s / m[r][r];
    }
    // M^T z = D c: U^T w = D c, L^T u = w, z[perm[r]] = u[r]; then y = D^{-1} z.
    let mut u = [0.0; K];
    for r in 0..K {
        let mut s = d[r];
        for cc in 0..r {
            s -= m[cc][r] * u[cc];
        }
        u[r] = s / m[r][r];
    }
    for r in (0..K).rev() {
        let mut s = u[r];
        for cc in r + 1..K {
            s -= m[cc][r] * u[cc];
        }
        u[r] = s;
    }
    let mut y = [0.0; K];
    for r in 0..K {
        y[perm[r]] = u[r];
    }
    let (mut p_out, mut q_out) = ([[0.0; N]; N], [[0.0; N]; N]);
    for i in 0..N {
        for j in 0..N {
            let k = sym_index::<N>(i, j);
            p_out[i][j] = x[k];
            q_out[i][j] = y[k] / if i == j { 1.0 } else { 2.0 };
        }
    }
    Some((p_out, q_out))
}

/// The lower Cholesky factor, or `None` when `x` is not safely positive definite.
#[allow(clippy::needless_range_loop)]
pub fn cholesky<const N: usize>(x: &Sq<N>) -> Option<Sq<N>> {
    let n = N;
    let mut l = [[0.0; N]; N];
    for j in 0..n {
        let mut d = x[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if !greater(d, 0.0) {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        for i in j + 1..n {
            let mut s = x[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / d;
        }
    }
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for j in 0..n {
        lo = lo.min(l[j][j]);
        hi = hi.max(l[j][j]);
    }
    let ratio = hi / lo;
    (ratio * ratio <= GRAMIAN_COND_MAX).then_some(l)
}

/// One-sided Jacobi SVD of `m` (order `N`): `(W, sigma, V)` with `m = W diag(sigma) V^T`,
/// sorted descending, or `None` if it does not converge or a singular value is zero.
///
/// The rotations act on columns; they are stored as the rows of `ut` and `vt` so that every
/// inner loop runs over contiguous memory.
#[allow(clippy::needless_range_loop)]
pub fn jacobi_svd<const N: usize>(m: &Sq<N>) -> Option<(Sq<N>, [f64; N], Sq<N>)> {
    let mut ut = [[0.0; N]; N];
    let mut vt = [[0.0; N]; N];
    for i in 0..N {
        vt[i][i] = 1.0;
        for j in 0..N {
            ut[j][i] = m[i][j];
        }
    }
    let dot = |x: &[f64; N], y: &[f64; N]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
    let mut norms = [0.0; N];
    for p in 0..N {
        norms[p] = dot(&ut[p], &ut[p]);
    }
    let mut converged = false;
    for _sweep in 0..40 {
        let mut rotated = false;
        // Round-robin (tournament) ordering: the rotations of one round touch disjoint pairs of
        // columns, so their dependency chains of divisions and square roots overlap.
        let players = N + N % 2;
        for round in 0..players.saturating_sub(1) {
            for k in 0..players / 2 {
                let (a, b) = if k == 0 {
                    (round, players - 1)
                } else {
                    let m = players - 1;
                    ((round + k) % m, (round + m - k) % m)
                };
                let (p, q) = (a.min(b), a.max(b));
                if q >= N {
                    continue;
                }
                let (alpha, beta) = (norms[p], norms[q]);
                let gamma = dot(&ut[p], &ut[q]);
                if gamma * gamma <= f64::EPSILON * f64::EPSILON * alpha * beta {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                // For |zeta| > 1e8, 1/(2 zeta) and 1 - t^2/2 agree with the exact t and c to
                // rounding (Rutishauser), which saves two square roots in the last sweeps.
                let (t, c) = if zeta.abs() > 1e8 {
                    let t = 0.5 / zeta;
                    (t, 1.0 - 0.5 * t * t)
                } else {
                    let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                    (t, 1.0 / (1.0 + t * t).sqrt())
                };
                let s = c * t;
                let (up, uq) = (ut[p], ut[q]);
                let (vp, vq) = (vt[p], vt[q]);
                for i in 0..N {
                    ut[p][i] = c * up[i] - s * uq[i];
                    ut[q][i] = s * up[i] + c * uq[i];
                    vt[p][i] = c * vp[i] - s * vq[i];
                    vt[q][i] = s * vp[i] + c * vq[i];
                }
                // The rotation changes the squared norms by -t gamma and +t gamma exactly.
                norms[p] = alpha - t * gamma;
                norms[q] = beta + t * gamma;
            }
        }
        if !rotated {
            converged = true;
            break;
        }
    }
    if !converged {
        return None;
    }
    let mut sigma = [0.0; N];
    for j in 0..N {
        sigma[j] = dot(&ut[j], &ut[j]).sqrt();
        if !greater(sigma[j], 0.0) {
            return None;
        }
    }
    let mut order = [0usize; N];
    for (j, o) in order.iter_mut().enumerate() {
        *o = j;
    }
    order.sort_by(|&a, &b| sigma[b].total_cmp(&sigma[a]));
    let (mut w, mut v, mut ss) = ([[0.0; N]; N], [[0.0; N]; N], [0.0; N]);
    for (k, &j) in order.iter().enumerate() {
        ss[k] = sigma[j];
        for i in 0..N {
            w[i][k] = ut[j][i] / sigma[j];
            v[i][k] = vt[j][i];
        }
    }
    Some((w, ss, v))
}

/// The Hankel singular values and balancing projections of a small system, or `None` when the
/// fast path declines (see the module docs); the caller then takes the general route.
///
/// With `realize` false only the Hankel singular values are computed (and
/// [`SmallBalance::project`] must not be called).
pub fn balance(sys: &StateSpace, realize: bool) -> Option<SmallBalance> {
    if sys.order() > SMALL_ORDER {
        return None;
    }
    match sys.order() {
        1 => balance_n::<1, 1>(sys, realize),
        2 => balance_n::<2, 3>(sys, realize),
        3 => balance_n::<3, 6>(sys, realize),
        4 => balance_n::<4, 10>(sys, realize),
        5 => balance_n::<5, 15>(sys, realize),
        6 => balance_n::<6, 21>(sys, realize),
        _ => None,
    }
}

#[allow(clippy::needless_range_loop)]
fn balance_n<const N: usize, const K: usize>(
    sys: &StateSpace,
    realize: bool,
) -> Option<SmallBalance> {
    let n = N;
    let a: Sq<N> = load(&sys.A);
    let mut bbt = [[0.0; N]; N];
    let mut ctc = [[0.0; N]; N];
    for k in 0..sys.B.ncols() {
        let col: [f64; N] = std::array::from_fn(|i| sys.B[(i, k)]);
        for i in 0..n {
            for j in 0..n {
                bbt[i][j] += col[i] * col[j];
            }
        }
    }
    for k in 0..sys.C.nrows() {
        let row: [f64; N] = std::array::from_fn(|i| sys.C[(k, i)]);
        for i in 0..n {
            for j in 0..n {
                ctc[i][j] += row[i] * row[j];
            }
        }
    }
    let (p, q) = lyapunov_pair::<N, K>(&a, &bbt, &ctc)?;
    let lc = cholesky(&p)?;
    let lo = cholesky(&q)?;
    // M = L_o^T L_c.
    let mut m = [[0.0; N]; N];
    for i in 0..n {
        for j in 0..n {
            m[i][j] = (0..n).map(|k| lo[k][i] * lc[k][j]).sum();
        }
    }
    let (w, s, v) = jacobi_svd(&m)?;
    if !realize {
        return Some(SmallBalance {
            n,
            hsv: s.to_vec(),
            abc: Vec::new(),
        });
    }
    let (mut tl, mut tr) = ([[0.0; N]; N], [[0.0; N]; N]);
    for j in 0..n {
        let scale = 1.0 / s[j].sqrt();
        for i in 0..n {
            tl[i][j] = (0..n).map(|k| lo[i][k] * w[k][j]).sum::<f64>() * scale;
            tr[i][j] = (0..n).map(|k| lc[i][k] * v[k][j]).sum::<f64>() * scale;
        }
    }
    // A T_R, then T_L^T (A T_R).
    let mut atr = [[0.0; N]; N];
    for i in 0..n {
        for j in 0..n {
            atr[i][j] = (0..n).map(|k| a[i][k] * tr[k][j]).sum();
        }
    }
    let (mi, po) = (sys.B.ncols(), sys.C.nrows());
    // One buffer holds the balanced A (n x n), B (n x m) and C (p x n), row-major.
    let mut abc = vec![0.0; n * n + n * mi + po * n];
    let (ab, rest) = abc.split_at_mut(n * n);
    let (bb, cb) = rest.split_at_mut(n * mi);
    for i in 0..n {
        for j in 0..n {
            ab[i * n + j] = (0..n).map(|k| tl[k][i] * atr[k][j]).sum();
        }
    }
    for i in 0..n {
        for j in 0..mi {
            bb[i * mi + j] = (0..n).map(|k| tl[k][i] * sys.B[(k, j)]).sum();
        }
    }
    for i in 0..po {
        for j in 0..n {
            cb[i * n + j] = (0..n).map(|k| sys.C[(i, k)] * tr[k][j]).sum();
        }
    }
    Some(SmallBalance {
        n,
        hsv: s.to_vec(),
        abc,
    })
}

impl SmallBalance {
    /// The model projected on the first `r` balanced states: `(T_L^T A T_R, T_L^T B, C T_R, D)`
    /// restricted to those states.
    pub fn project(&self, sys: &StateSpace, r: usize) -> StateSpace {
        let n = self.n;
        let (mi, po) = (sys.B.ncols(), sys.C.nrows());
        let (a, rest) = self.abc.split_at(n * n);
        let (b, c) = rest.split_at(n * mi);
        StateSpace {
            A: Mat::from_fn(r, r, |i, j| a[i * n + j]),
            B: Mat::from_fn(r, mi, |i, j| b[i * mi + j]),
            C: Mat::from_fn(po, r, |i, j| c[i * n + j]),
            D: sys.D.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::balanced::{project, sorted_svd};
    use crate::reduction::lyapunov::gramian_factors;
    use crate::reduction::schur::real_schur;
    use faer::c64;

    fn next(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// A random stable system: a random `A` shifted left of its spectral abscissa.
    fn random_system(n: usize, m: usize, p: usize, seed: &mut u64) -> StateSpace {
        let a = Mat::from_fn(n, n, |_, _| next(seed));
        let abscissa = a
            .eigenvalues()
            .unwrap()
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max);
        let shift = abscissa + 0.2 + next(seed).abs();
        StateSpace {
            A: Mat::from_fn(n, n, |i, j| a[(i, j)] - if i == j { shift } else { 0.0 }),
            B: Mat::from_fn(n, m, |_, _| next(seed)),
            C: Mat::from_fn(p, n, |_, _| next(seed)),
            D: Mat::from_fn(p, m, |_, _| next(seed)),
        }
    }

    /// The general route: Schur form, Hammarling, faer's SVD; the order-r projection.
    fn general(sys: &StateSpace, r: usize) -> (Vec<f64>, StateSpace) {
        let schur = real_schur(&sys.A).unwrap();
        let f = gramian_factors(&schur, &sys.B, &sys.C).unwrap();
        let svd = sorted_svd(&f.product).unwrap();
        let red = project(&schur, &f, &svd, r, &sys.D);
        let hsv = (0..sys.order())
            .map(|i| {
                let s = f.product.singular_values().unwrap();
                let mut s = s.clone();
                s.sort_by(|a, b| b.total_cmp(a));
                s[i]
            })
            .collect();
        (hsv, red)
    }

    #[test]
    fn agrees_with_the_general_route_on_random_systems() {
        let mut seed = 11u64;
        let mut accepted = 0;
        let mut tried = 0;
        for n in 1..=SMALL_ORDER {
            for &(m, p) in &[(1, 1), (2, 1), (1, 3), (2, 2)] {
                for _ in 0..8 {
                    let sys = random_system(n, m, p, &mut seed);
                    tried += 1;
                    let Some(fast) = balance(&sys, true) else {
                        continue;
                    };
                    accepted += 1;
                    let r = n.div_ceil(2);
                    let (hsv, slow) = general(&sys, r);
                    for (a, b) in fast.hsv.iter().zip(&hsv) {
                        assert!((a - b).abs() <= 1e-9 * b, "n {n}: hsv {a} vs {b}");
                    }
                    // The reduced models are equal up to state signs: compare their responses.
                    let red = fast.project(&sys, r);
                    for w in [0.0, 0.1, 0.7, 3.0, 20.0] {
                        let (g1, g2) = (red.eval(c64::new(0.0, w)), slow.eval(c64::new(0.0, w)));
                        for i in 0..p {
                            for j in 0..m {
                                let d = (g1[(i, j)] - g2[(i, j)]).norm();
                                assert!(d <= 1e-8 * (1.0 + g2[(i, j)].norm()), "n {n} w {w}");
                            }
                        }
                    }
                }
            }
        }
        // The fast path must actually run on most of these well-conditioned systems.
        assert!(accepted * 2 >= tried, "accepted {accepted} of {tried}");
    }

    #[test]
    fn declines_unstable_and_marginal_systems() {
        let unstable = StateSpace {
            A: Mat::from_fn(2, 2, |i, j| [[0.5, 1.0], [0.0, -1.0]][i][j]),
            B: Mat::from_fn(2, 1, |_, _| 1.0),
            C: Mat::from_fn(1, 2, |_, _| 1.0),
            D: Mat::zeros(1, 1),
        };
        assert!(balance(&unstable, true).is_none());
        // An LC tank: eigenvalues +-j.
        let lossless = StateSpace {
            A: Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-1.0, 0.0]][i][j]),
            B: Mat::from_fn(2, 1, |i, _| i as f64),
            C: Mat::from_fn(1, 2, |_, j| j as f64),
            D: Mat::zeros(1, 1),
        };
        assert!(balance(&lossless, true).is_none());
        // The public entry points still name the trouble (through the general route).
        assert!(matches!(
            crate::reduction::hankel_singular_values(&unstable),
            Err(crate::reduction::ReductionError::Unstable { .. })
        ));
        assert!(matches!(
            crate::reduction::hankel_singular_values(&lossless),
            Err(crate::reduction::ReductionError::MarginallyStable { .. })
        ));
    }

    #[test]
    fn declines_the_flagship_companion_form() {
        // Eq. 51's controllable companion form has badly conditioned Gramians.
        let sys = crate::reduction::balanced::tests::eq51_literal();
        assert!(balance(&sys, true).is_none());
    }

    #[test]
    fn declines_nearly_uncontrollable_systems() {
        // The second state is almost unreachable: P is nearly singular.
        let sys = StateSpace {
            A: Mat::from_fn(2, 2, |i, j| [[-1.0, 0.0], [0.0, -2.0]][i][j]),
            B: Mat::from_fn(2, 1, |i, _| [1.0, 1e-6][i]),
            C: Mat::from_fn(1, 2, |_, _| 1.0),
            D: Mat::zeros(1, 1),
        };
        assert!(balance(&sys, true).is_none());
        let hsv = crate::reduction::hankel_singular_values(&sys).unwrap();
        assert!(hsv[1] < 1e-6 * hsv[0]);
    }
}
