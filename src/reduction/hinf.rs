//! The H-infinity norm `||G||_inf = sup_w sigma_max(G(jw))` of a stable system (`f64`).
//!
//! Level-set method of Boyd, Balakrishnan and Bruinsma-Steinbuch: for `gamma > sigma_max(D)`,
//! `gamma` is a singular value of `G(jw)` exactly when `jw` is an eigenvalue of the Hamiltonian
//!
//! $$
//! M_\gamma = \begin{bmatrix} A - B R^{-1} D^T C & -\gamma B R^{-1} B^T \\\\
//! \gamma C^T S^{-1} C & -A^T + C^T D R^{-1} B^T \end{bmatrix}, \quad
//! R = D^T D - \gamma^2 I,\ S = D D^T - \gamma^2 I.
//! $$
//!
//! The expensive part is the dense eigenvalue problem of order `2n`; everything else works on
//! the real Schur form of `A`, computed once ([`super::response`]: `O(n^2)` a frequency). So the
//! iteration is arranged to need as few Hamiltonians as possible:
//!
//! 1. **Estimate.** `sigma_max` at `w = 0`, at infinity, at the frequencies of the most lightly
//!    damped poles (`|Im p|`, or `|p|` for a real pole) and on a logarithmic grid spanning the
//!    poles; the best local maxima are then refined by golden-section search, so the estimate
//!    `gamma_lb` is usually the norm to nearly full precision.
//! 2. **Certify.** With `gamma = (1 + 2 tol) gamma_lb`, the imaginary-axis eigenvalues
//!    `j w_1 < ... < j w_k` of `M_gamma` are computed. None: `gamma` is a certified upper bound
//!    and the iteration stops (usually at the first Hamiltonian).
//! 3. **Level set.** Otherwise `sigma_max > gamma` somewhere in the intervals `[w_i, w_{i+1}]`:
//!    `gamma_lb` is raised to the largest `sigma_max` at their midpoints (Bruinsma-Steinbuch) and
//!    the best interval is refined by golden section; back to 2. The convergence is quadratic.
//!
//! The value returned is always an attained `sigma_max(G(jw))` (a lower bound) and the upper
//! bound is returned with it, so a misjudged imaginary eigenvalue can only stop the iteration
//! early, never overstate the norm.
//!
//! 4. **Refine.** At the peak frequency the response is evaluated once more by
//!    [`ResponseSum::eval_refined`] (iterative refinement with compensated residuals on the
//!    original matrices, the difference of an error system formed in double-double), and that
//!    value is returned: for an error system `G - G_r` whose two terms nearly cancel, the
//!    double-precision value is only accurate to `eps cond(A) |G| / |G - G_r|` relative. The
//!    upper bound is scaled by the same ratio when the refined value is larger, so that
//!    `upper >= value` always holds.
//!
//! # References
//! - S. Boyd, V. Balakrishnan, P. Kabamba, "A bisection method for computing the H-infinity norm
//!   of a transfer matrix and related problems", Math. Control Signals Systems 2 (1989).
//! - N. A. Bruinsma, M. Steinbuch, "A fast algorithm to compute the H-infinity-norm of a transfer
//!   function matrix", Systems & Control Letters 14 (1990).
//! - A. J. Laub, "Efficient multivariable frequency response computations", IEEE TAC 26 (1981).

use super::lyapunov::check_stable;
use super::response::{sigma_max_of, ResponseSum, SchurResponse};
use super::schur::{eigenvalues, real_schur};
use super::state_space::StateSpace;
use super::ReductionError;
use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;

/// The H-infinity norm, the frequency where it is attained and a certified upper bound.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HinfNorm {
    /// `sigma_max(G(j omega))`, attained (a lower bound of the norm within `rel_tol`).
    pub value: f64,
    /// The frequency (rad/s) of the peak; `f64::INFINITY` when the supremum is at infinity
    /// (serialized as `null`).
    #[serde(serialize_with = "finite_or_null")]
    pub omega: f64,
    /// An upper bound certified by a Hamiltonian with no imaginary eigenvalue.
    pub upper: f64,
    /// Level-set iterations spent (Hamiltonian eigenvalue problems solved).
    pub iterations: usize,
}

/// Serializes a float, or `null` when it is not finite.
pub(crate) fn finite_or_null<S: serde::Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    if x.is_finite() {
        s.serialize_f64(*x)
    } else {
        s.serialize_none()
    }
}

/// The largest singular value of a real matrix (0 for an empty one).
pub(crate) fn norm2(d: &Mat<f64>) -> f64 {
    if d.nrows() * d.ncols() == 0 {
        0.0
    } else {
        d.singular_values()
            .map(|s| s.into_iter().fold(0.0, f64::max))
            .unwrap_or(0.0)
    }
}

/// Computes the H-infinity norm of a stable system to relative accuracy `rel_tol` (e.g. 1e-9).
pub fn hinf_norm(sys: &StateSpace, rel_tol: f64) -> Result<HinfNorm, ReductionError> {
    if sys.order() == 0 {
        let d = norm2(&sys.D);
        return Ok(HinfNorm {
            value: d,
            omega: f64::INFINITY,
            upper: d,
            iterations: 0,
        });
    }
    let schur = real_schur(&sys.A)?;
    check_stable(&schur)?;
    let resp = ResponseSum::single(SchurResponse::from_schur(sys, &schur));
    hinf_norm_with(sys, &resp, rel_tol)
}

/// The golden-section search for the largest `sigma_max` on `[lo, hi]` (in `log w` when
/// `lo > 0`), starting from the sampled best point `mid`; returns `(w, sigma)`.
fn golden_max(resp: &ResponseSum, lo: f64, mid: (f64, f64), hi: f64) -> (f64, f64) {
    let logs = lo > 0.0 && hi.is_finite();
    let (to, from) = if logs {
        (f64::ln as fn(f64) -> f64, f64::exp as fn(f64) -> f64)
    } else {
        ((|x| x) as fn(f64) -> f64, (|x| x) as fn(f64) -> f64)
    };
    if !hi.is_finite() {
        return mid;
    }
    let (mut a, mut b) = (to(lo), to(hi));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let f = |x: f64| resp.sigma_max(from(x));
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    let mut best = mid;
    for _ in 0..80 {
        if (b - a).abs() <= 1e-12 * (a.abs() + b.abs()).max(1e-300) {
            break;
        }
        if f1 >= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    for (x, fx) in [(x1, f1), (x2, f2)] {
        if fx > best.1 {
            best = (from(x), fx);
        }
    }
    best
}

/// The estimate of step 1: samples, then golden-section refinement of the best local maxima.
fn estimate(resp: &ResponseSum, d_norm: f64) -> (f64, f64) {
    let poles = resp.poles();
    let mut ws: Vec<f64> = vec![0.0];
    // The most lightly damped poles first.
    let mut ranked: Vec<(f64, f64)> = poles
        .iter()
        .filter(|p| p.1 >= 0.0)
        .map(|&(re, im)| {
            let w = if im != 0.0 { im.abs() } else { re.abs() };
            (re.abs() / (re.abs() + im.abs()).max(f64::MIN_POSITIVE), w)
        })
        .collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    ws.extend(ranked.iter().take(96).map(|r| r.1));
    let mags: Vec<f64> = poles
        .iter()
        .map(|p| p.0.hypot(p.1))
        .filter(|m| *m > 0.0 && m.is_finite())
        .collect();
    if !mags.is_empty() {
        let lo = mags.iter().copied().fold(f64::INFINITY, f64::min) * 0.1;
        let hi = mags.iter().copied().fold(0.0, f64::max) * 10.0;
        let k = 64;
        ws.extend((0..k).map(|i| lo * (hi / lo).powf(i as f64 / (k - 1) as f64)));
    }
    ws.retain(|w| w.is_finite());
    ws.sort_by(f64::total_cmp);
    ws.dedup();
    let samples: Vec<(f64, f64)> = ws.iter().map(|&w| (w, resp.sigma_max(w))).collect();
    let (mut lb, mut omega) = (d_norm, f64::INFINITY);
    // Local maxima, best first; refine the best four.
    let mut peaks: Vec<usize> = (0..samples.len())
        .filter(|&i| {
            let left = i == 0 || samples[i - 1].1 <= samples[i].1;
            let right = i + 1 == samples.len() || samples[i + 1].1 <= samples[i].1;
            left && right
        })
        .collect();
    peaks.sort_by(|&a, &b| samples[b].1.total_cmp(&samples[a].1));
    for &i in peaks.iter().take(4) {
        let lo = if i == 0 { 0.0 } else { samples[i - 1].0 };
        let hi = if i + 1 == samples.len() {
            samples[i].0 * 10.0
        } else {
            samples[i + 1].0
        };
        let (w, s) = if samples[i].0 == 0.0 && samples.len() > 1 {
            // A maximum at DC: search [0, next] linearly.
            golden_max(resp, 0.0, samples[i], hi)
        } else {
            golden_max(resp, lo, samples[i], hi)
        };
        if s > lb {
            lb = s;
            omega = w;
        }
    }
    for &(w, s) in &samples {
        if s > lb {
            lb = s;
            omega = w;
        }
    }
    (lb, omega)
}

/// The Hamiltonian `M_gamma` of the module documentation.
fn hamiltonian(sys: &StateSpace, gamma: f64) -> Mat<f64> {
    let (a, b, c, d) = (&sys.A, &sys.B, &sys.C, &sys.D);
    let (n, m, p) = (sys.order(), sys.inputs(), sys.outputs());
    let g2 = gamma * gamma;
    let dtd = d.transpose() * d;
    let ddt = d * d.transpose();
    let r = Mat::from_fn(m, m, |i, j| dtd[(i, j)] - if i == j { g2 } else { 0.0 });
    let s = Mat::from_fn(p, p, |i, j| ddt[(i, j)] - if i == j { g2 } else { 0.0 });
    let rinv = r.partial_piv_lu().inverse();
    let sinv = s.partial_piv_lu().inverse();
    let brinv = b * &rinv;
    let h11 = a - &brinv * (d.transpose() * c);
    let h12 = -(&brinv * b.transpose()) * gamma;
    let h21 = (c.transpose() * &sinv) * c * gamma;
    let mut h = Mat::<f64>::zeros(2 * n, 2 * n);
    h.as_mut().get_mut(..n, ..n).copy_from(&h11);
    h.as_mut().get_mut(..n, n..).copy_from(&h12);
    h.as_mut().get_mut(n.., ..n).copy_from(&h21);
    // H22 = -H11^T.
    h.as_mut().get_mut(n.., n..).copy_from(-h11.transpose());
    h
}

/// The imaginary-axis eigenvalues `w >= 0` of a Hamiltonian, ascending.
fn imaginary_eigenvalues(h: &Mat<f64>) -> Result<Vec<f64>, ReductionError> {
    let ev = eigenvalues(h)?;
    let hscale = h.norm_max().max(1.0);
    let mut ws: Vec<f64> = ev
        .iter()
        .filter(|z| z.re.abs() <= 1e-7 * z.norm().max(1e-3 * hscale).max(1.0) && z.im >= 0.0)
        .map(|z| z.im)
        .collect();
    ws.sort_by(f64::total_cmp);
    Ok(ws)
}

/// The H-infinity norm of `sys` (stable; not checked here) whose response `resp` is already in
/// Schur form (for example an error system `G - G_r` given as a [`ResponseSum::difference`]).
pub fn hinf_norm_with(
    sys: &StateSpace,
    resp: &ResponseSum,
    rel_tol: f64,
) -> Result<HinfNorm, ReductionError> {
    let d_norm = norm2(&sys.D);
    if sys.order() == 0 {
        return Ok(HinfNorm {
            value: d_norm,
            omega: f64::INFINITY,
            upper: d_norm,
            iterations: 0,
        });
    }
    let (lb, omega, upper, iterations) = level_set(sys, resp, d_norm, rel_tol)?;
    Ok(refine_peak(resp, lb, omega, upper, iterations))
}

/// The number of refinement steps at the peak (each `O(n^2)` an input; two usually suffice).
const REFINE_STEPS: usize = 3;

/// Step 4 of the module documentation: the refined value at the peak, the upper bound kept
/// above it.
fn refine_peak(resp: &ResponseSum, lb: f64, omega: f64, upper: f64, iterations: usize) -> HinfNorm {
    let plain = HinfNorm {
        value: lb,
        omega,
        upper,
        iterations,
    };
    if !omega.is_finite() || lb <= 0.0 {
        return plain;
    }
    let v = resp.sigma_max_refined(omega, REFINE_STEPS);
    if !v.is_finite() {
        return plain;
    }
    // A peak found just above DC (golden section never evaluates the end point 0 of its
    // bracket) is reported at w = 0 when the value there is the same to 12 digits: the
    // supremum is attained at DC, and `w = 6.7e-8 rad/s` would send a reader looking for a
    // resonance that is not there.
    let (v, omega) = if omega > 0.0 {
        let v0 = resp.sigma_max_refined(0.0, REFINE_STEPS);
        if v0.is_finite() && v0 >= v * (1.0 - 1e-12) {
            (v0.max(v), 0.0)
        } else {
            (v, omega)
        }
    } else {
        (v, omega)
    };
    HinfNorm {
        value: v,
        omega,
        upper: upper * (v / lb).max(1.0),
        iterations,
    }
}

/// Steps 1 to 3 of the module documentation: `(lower bound, its frequency, certified upper
/// bound, Hamiltonians solved)`, all in double precision.
fn level_set(
    sys: &StateSpace,
    resp: &ResponseSum,
    d_norm: f64,
    rel_tol: f64,
) -> Result<(f64, f64, f64, usize), ReductionError> {
    let (mut lb, mut omega) = estimate(resp, d_norm);
    if lb == 0.0 {
        return Ok((0.0, 0.0, 0.0, 0));
    }
    let try_w = |w: f64, lb: &mut f64, omega: &mut f64| {
        let s = resp.sigma_max(w);
        if s > *lb {
            *lb = s;
            *omega = w;
        }
    };
    for it in 1..=60 {
        let gamma = (1.0 + 2.0 * rel_tol) * lb;
        let ws = imaginary_eigenvalues(&hamiltonian(sys, gamma))?;
        if ws.is_empty() {
            return Ok((lb, omega, gamma, it));
        }
        let old = lb;
        for &w in &ws {
            try_w(w, &mut lb, &mut omega);
        }
        // The midpoints, and a golden-section refinement of the best interval.
        let mut best: Option<(f64, f64, f64, f64)> = None;
        for pair in ws.windows(2) {
            let mid = 0.5 * (pair[0] + pair[1]);
            let s = resp.sigma_max(mid);
            if s > lb {
                lb = s;
                omega = mid;
            }
            if best.is_none_or(|b| s > b.3) {
                best = Some((pair[0], mid, pair[1], s));
            }
        }
        if let Some((lo, mid, hi, s_mid)) = best {
            let (w, s) = golden_max(resp, lo, (mid, s_mid), hi);
            if s > lb {
                lb = s;
                omega = w;
            }
        }
        if lb <= old * (1.0 + 0.5 * rel_tol) {
            // The imaginary eigenvalues were spurious or the level is already within tolerance.
            return Ok((lb, omega, gamma, it));
        }
    }
    Err(ReductionError::HinfNoConvergence { iterations: 60 })
}

/// The largest singular value of `G(j omega)` by a dense solve (for tests and small systems).
pub fn sigma_max_dense(sys: &StateSpace, omega: f64) -> f64 {
    sigma_max_of(&sys.eval(faer::c64::new(0.0, omega)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_lowpass_and_resonance() {
        // 1/(s+1): peak 1 at DC.
        let (sys, _) = StateSpace::from_transfer_function(&[1.0], &[1.0, 1.0]).unwrap();
        let h = hinf_norm(&sys, 1e-10).unwrap();
        assert!((h.value - 1.0).abs() < 1e-9);
        // 1/(s^2 + 2 zeta s + 1), zeta = 0.05: peak 1/(2 zeta sqrt(1 - zeta^2)) at sqrt(1 - 2 zeta^2).
        let z: f64 = 0.05;
        let (sys, _) = StateSpace::from_transfer_function(&[1.0], &[1.0, 2.0 * z, 1.0]).unwrap();
        let h = hinf_norm(&sys, 1e-12).unwrap();
        let want = 1.0 / (2.0 * z * (1.0 - z * z).sqrt());
        assert!(
            (h.value - want).abs() < 1e-9 * want,
            "{} vs {want}",
            h.value
        );
        assert!((h.omega - (1.0 - 2.0 * z * z).sqrt()).abs() < 1e-4);
        assert!(h.upper >= want);
    }

    #[test]
    fn peak_at_infinity_is_d() {
        // (2s + 1)/(s + 1): |G| rises from 1 to 2.
        let (sys, _) = StateSpace::from_transfer_function(&[2.0, 1.0], &[1.0, 1.0]).unwrap();
        let h = hinf_norm(&sys, 1e-10).unwrap();
        assert!((h.value - 2.0).abs() < 1e-8, "{}", h.value);
    }

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// `G = H + delta / (s + 1)` and `G_r = H` in other coordinates (a permutation and a
    /// power-of-two scaling, so both realize the same `H` exactly), with
    /// `delta = 1e-5 |H(0)|`: the error system is exactly `delta / (s + 1)`, which the
    /// double-precision evaluation misses by `eps cond |H| / delta`.
    #[test]
    fn refined_error_of_a_nearly_cancelling_difference() {
        let n = 40;
        let mut seed = 7;
        let mut ah = Mat::<f64>::zeros(n, n);
        for i in 0..n {
            ah[(i, i)] = -(0.002 + 0.05 * i as f64);
            for j in i + 1..n {
                ah[(i, j)] = 0.3 * lcg(&mut seed);
            }
        }
        // A dense (not triangular) A, by an exact similarity with a permutation.
        let perm: Vec<usize> = (0..n).map(|i| (7 * i + 3) % n).collect();
        let ah = Mat::from_fn(n, n, |i, j| ah[(perm[i], perm[j])]);
        let bh = Mat::from_fn(n, 1, |_, _| lcg(&mut seed));
        let ch = Mat::from_fn(1, n, |_, _| lcg(&mut seed));
        let h = StateSpace {
            A: ah.clone(),
            B: bh.clone(),
            C: ch.clone(),
            D: Mat::zeros(1, 1),
        };
        let h0 = h.eval(faer::c64::new(0.0, 0.0))[(0, 0)].norm();
        let delta = 1e-5 * h0;
        let g = StateSpace {
            A: Mat::from_fn(n + 1, n + 1, |i, j| match (i < n, j < n) {
                (true, true) => ah[(i, j)],
                _ if i == n && j == n => -1.0,
                _ => 0.0,
            }),
            B: Mat::from_fn(n + 1, 1, |i, _| if i < n { bh[(i, 0)] } else { delta }),
            C: Mat::from_fn(1, n + 1, |_, j| if j < n { ch[(0, j)] } else { 1.0 }),
            D: Mat::zeros(1, 1),
        };
        // G_r: states reversed and scaled by 2^(i mod 5), exactly.
        let sc = |i: usize| (1u32 << (i % 5)) as f64;
        let rv = |i: usize| n - 1 - i;
        let gr = StateSpace {
            A: Mat::from_fn(n, n, |i, j| ah[(rv(i), rv(j))] * sc(i) / sc(j)),
            B: Mat::from_fn(n, 1, |i, _| bh[(rv(i), 0)] * sc(i)),
            C: Mat::from_fn(1, n, |_, j| ch[(0, rv(j))] / sc(j)),
            D: Mat::zeros(1, 1),
        };
        let resp = ResponseSum::difference(
            SchurResponse::new(&g).unwrap(),
            SchurResponse::new(&gr).unwrap(),
        )
        .unwrap();
        let plain = resp.sigma_max(0.0);
        let refined = resp.sigma_max_refined(0.0, REFINE_STEPS);
        let (e_plain, e_ref) = (
            (plain - delta).abs() / delta,
            (refined - delta).abs() / delta,
        );
        // The test is only meaningful when double precision is visibly off.
        assert!(e_plain > 1e-10, "plain error {e_plain:e}");
        assert!(e_ref < 1e-13, "refined error {e_ref:e} (plain {e_plain:e})");
        // The whole norm computation returns the refined value at its peak frequency.
        let err_sys = g.difference(&gr).unwrap();
        let hn = hinf_norm_with(&err_sys, &resp, 1e-9).unwrap();
        let want = delta / (1.0 + hn.omega * hn.omega).sqrt();
        assert!(
            (hn.value - want).abs() < 1e-13 * delta,
            "{:e} vs {want:e} at {}",
            hn.value,
            hn.omega
        );
        assert!(hn.upper >= hn.value);
        assert!(hn.value <= delta * (1.0 + 1e-13));
    }

    /// The refined response agrees with the plain one on a well-conditioned MIMO difference.
    #[test]
    fn refined_mimo_response_matches_the_plain_one() {
        let mut seed = 5;
        let mut mk = |n: usize| StateSpace {
            A: Mat::from_fn(n, n, |i, j| lcg(&mut seed) - if i == j { 4.0 } else { 0.0 }),
            B: Mat::from_fn(n, 2, |_, _| lcg(&mut seed)),
            C: Mat::from_fn(3, n, |_, _| lcg(&mut seed)),
            D: Mat::from_fn(3, 2, |_, _| lcg(&mut seed)),
        };
        let (g1, g2) = (mk(12), mk(5));
        let resp = ResponseSum::difference(
            SchurResponse::new(&g1).unwrap(),
            SchurResponse::new(&g2).unwrap(),
        )
        .unwrap();
        for w in [0.0, 0.7, 3.0, 40.0] {
            let (a, b) = (resp.eval_jw(w), resp.eval_refined(w, REFINE_STEPS));
            for i in 0..3 {
                for j in 0..2 {
                    assert!((a[(i, j)] - b[(i, j)]).norm() < 1e-12, "w {w}");
                }
            }
            let s = resp.sigma_max_refined(w, REFINE_STEPS);
            assert!((s - resp.sigma_max(w)).abs() < 1e-12 * s);
        }
    }
}
