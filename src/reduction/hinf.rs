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
//! Starting from a lower bound `gamma_lb` (the largest of `sigma_max` at `w = 0`, at infinity and
//! near the poles), each step takes `gamma = (1 + 2 tol) gamma_lb`, finds the imaginary-axis
//! eigenvalues `j w_1 < ... < j w_k` of `M_gamma`, and raises `gamma_lb` to the largest
//! `sigma_max(G(jw))` at the midpoints `(w_i + w_{i+1}) / 2` and at the `w_i` themselves. With
//! no imaginary eigenvalue, `gamma` is an upper bound and the iteration stops; the convergence
//! is quadratic. The value returned is always an attained `sigma_max(G(jw))` (a lower bound)
//! and the certified upper bound is returned with it, so a misjudged imaginary eigenvalue can
//! only stop the iteration early, never overstate the norm.
//!
//! # References
//! - S. Boyd, V. Balakrishnan, P. Kabamba, "A bisection method for computing the H-infinity norm
//!   of a transfer matrix and related problems", Math. Control Signals Systems 2 (1989).
//! - N. A. Bruinsma, M. Steinbuch, "A fast algorithm to compute the H-infinity-norm of a transfer
//!   function matrix", Systems & Control Letters 14 (1990).

use super::state_space::{eigenvalues, StateSpace};
use super::ReductionError;
use faer::linalg::solvers::DenseSolveCore;
use faer::{c64, Mat};

/// The H-infinity norm, the frequency where it is attained and a certified upper bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HinfNorm {
    /// `sigma_max(G(j omega))`, attained (a lower bound of the norm within `rel_tol`).
    pub value: f64,
    /// The frequency (rad/s) of the peak; `f64::INFINITY` when the supremum is at infinity.
    pub omega: f64,
    /// An upper bound certified by a Hamiltonian with no imaginary eigenvalue.
    pub upper: f64,
    /// Iterations spent.
    pub iterations: usize,
}

fn sigma_max(sys: &StateSpace, w: f64) -> f64 {
    let g = sys.eval(c64::new(0.0, w));
    if g.nrows() == 1 && g.ncols() == 1 {
        return g[(0, 0)].norm();
    }
    g.singular_values()
        .map(|s| s.into_iter().fold(0.0, f64::max))
        .unwrap_or(f64::NAN)
}

/// Computes the H-infinity norm of a stable system to relative accuracy `rel_tol` (e.g. 1e-9).
pub fn hinf_norm(sys: &StateSpace, rel_tol: f64) -> Result<HinfNorm, ReductionError> {
    let n = sys.order();
    let d_norm = if sys.D.nrows() * sys.D.ncols() == 0 {
        0.0
    } else {
        sys.D
            .singular_values()
            .map(|s| s.into_iter().fold(0.0, f64::max))
            .unwrap_or(0.0)
    };
    if n == 0 {
        return Ok(HinfNorm {
            value: d_norm,
            omega: f64::INFINITY,
            upper: d_norm,
            iterations: 0,
        });
    }
    let poles = eigenvalues(&sys.A)?;
    let scale = sys.A.norm_max().max(1.0);
    for p in &poles {
        if p.re >= -1e-12 * scale {
            return Err(if p.re > 1e-12 * scale {
                ReductionError::Unstable { re: p.re, im: p.im }
            } else {
                ReductionError::MarginallyStable { re: p.re, im: p.im }
            });
        }
    }
    // Initial lower bound: DC, infinity and the frequencies of (up to 64) poles.
    let (mut lb, mut omega) = (d_norm, f64::INFINITY);
    let try_w = |w: f64, lb: &mut f64, omega: &mut f64| {
        let s = sigma_max(sys, w);
        if s > *lb {
            *lb = s;
            *omega = w;
        }
    };
    try_w(0.0, &mut lb, &mut omega);
    let mut cand: Vec<f64> = poles
        .iter()
        .map(|p| if p.im != 0.0 { p.im.abs() } else { p.norm() })
        .collect();
    cand.sort_by(f64::total_cmp);
    let step = (cand.len() / 64).max(1);
    for w in cand.iter().step_by(step) {
        try_w(*w, &mut lb, &mut omega);
    }
    if lb == 0.0 {
        return Ok(HinfNorm {
            value: 0.0,
            omega: 0.0,
            upper: 0.0,
            iterations: 0,
        });
    }
    let (a, b, c, d) = (&sys.A, &sys.B, &sys.C, &sys.D);
    let (m, p) = (sys.inputs(), sys.outputs());
    for it in 1..=60 {
        let gamma = (1.0 + 2.0 * rel_tol) * lb;
        let g2 = gamma * gamma;
        let r = Mat::from_fn(m, m, |i, j| {
            (d.transpose() * d)[(i, j)] - if i == j { g2 } else { 0.0 }
        });
        let s = Mat::from_fn(p, p, |i, j| {
            (d * d.transpose())[(i, j)] - if i == j { g2 } else { 0.0 }
        });
        let rinv = r.partial_piv_lu().inverse();
        let sinv = s.partial_piv_lu().inverse();
        let h11 = a - b * &rinv * d.transpose() * c;
        let h12 = -(b * &rinv * b.transpose()) * gamma;
        let h21 = c.transpose() * &sinv * c * gamma;
        let h22 = -a.transpose() + c.transpose() * d * &rinv * b.transpose();
        let h = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => h11[(i, j)],
            (true, false) => h12[(i, j - n)],
            (false, true) => h21[(i - n, j)],
            (false, false) => h22[(i - n, j - n)],
        });
        let ev = eigenvalues(&h)?;
        let hscale = h.norm_max().max(1.0);
        let mut ws: Vec<f64> = ev
            .iter()
            .filter(|z| z.re.abs() <= 1e-7 * z.norm().max(1e-3 * hscale).max(1.0) && z.im >= 0.0)
            .map(|z| z.im)
            .collect();
        if ws.is_empty() {
            return Ok(HinfNorm {
                value: lb,
                omega,
                upper: gamma,
                iterations: it,
            });
        }
        ws.sort_by(f64::total_cmp);
        let old = lb;
        for &w in &ws {
            try_w(w, &mut lb, &mut omega);
        }
        for pair in ws.windows(2) {
            try_w(0.5 * (pair[0] + pair[1]), &mut lb, &mut omega);
        }
        if lb <= old * (1.0 + 0.5 * rel_tol) {
            // The imaginary eigenvalues were spurious or the level is already within tolerance.
            return Ok(HinfNorm {
                value: lb,
                omega,
                upper: gamma,
                iterations: it,
            });
        }
    }
    Err(ReductionError::HinfNoConvergence { iterations: 60 })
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
}
