//! The bounded-real Hamiltonian test of a fitted scattering model (`f64`).
//!
//! A stable scattering model `S(s) = C (sI - A)^{-1} B + D` is passive (bounded real) when
//! `sigma_max(S(jw)) <= 1` for every `w`, equivalently when `I - S(jw)^H S(jw)` is positive
//! semidefinite. With `||D|| < 1`, `R = D^T D - I` and `Q = D D^T - I` (both negative definite),
//! a singular value of `S(jw)` equals 1 exactly where `jw` is an eigenvalue of the Hamiltonian
//! (Boyd, Balakrishnan and Kabamba; Grivet-Talocia)
//!
//! $$ M = \begin{bmatrix} A - B R^{-1} D^T C & -B R^{-1} B^T \\\\
//!        C^T Q^{-1} C & -A^T + C^T D R^{-1} B^T \end{bmatrix}. $$
//!
//! The crossing frequencies `0 <= w_1 < ... < w_k` (the eigenvalues of `M` on the imaginary
//! axis, within a relative `1e-8`) cut the axis into intervals on which no singular value
//! crosses 1; `sigma_max` at each interval's midpoint (and past the last crossing) decides the
//! interval, and a violating interval is sampled to find its worst point. The eigenvalues are
//! dense (faer's real Schur form, [`crate::reduction::schur`]), `O(n^3)` in the model's order
//! times its ports. When `||D|| >= 1` the model is not passive at infinity (or the test does not
//! apply, `||D|| = 1`) and the sampled test decides.
//!
//! # References
//! - S. Boyd, V. Balakrishnan, P. Kabamba, Math. Control Signals Systems 2 (1989) 207-219.
//! - S. Grivet-Talocia, "Passivity enforcement via perturbation of Hamiltonian matrices",
//!   IEEE TCAS I 51 (2004), section II (the scattering case).

use super::passive::{state_space, Assessment, Violation};
use super::vf::PoleResidue;
use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;
use nalgebra::{DMatrix, SVD};
use num_complex::Complex64;

/// `sigma_max` of the model at `s = jw`.
fn sigma_max(model: &PoleResidue, w: f64) -> f64 {
    let p = model.ports;
    let v = model.eval(Complex64::new(0.0, w));
    let m = DMatrix::from_row_slice(p, p, &v);
    SVD::new(m, false, false)
        .singular_values
        .iter()
        .copied()
        .fold(0.0, f64::max)
}

/// The bounded-real Hamiltonian test; `None` when it does not apply (an `s` term, an unstable
/// pole, `||D|| >= 1`, a failed eigenvalue solve), and the sampled test decides then.
pub fn bounded_real_check(model: &PoleResidue) -> Option<Assessment> {
    if model.e.iter().any(|x| *x != 0.0) || model.poles.iter().any(|a| a.re >= 0.0) {
        return None;
    }
    let sys = state_space(model).ok()?;
    let p = model.ports;
    let n = sys.A.nrows();
    let d = DMatrix::from_fn(p, p, |i, j| sys.D[(i, j)]);
    let d_norm = SVD::new(d, false, false)
        .singular_values
        .iter()
        .copied()
        .fold(0.0, f64::max);
    if d_norm >= 1.0 - 1e-12 {
        return None;
    }
    let id = Mat::<f64>::identity(p, p);
    let r = sys.D.transpose() * &sys.D - &id;
    let q = &sys.D * sys.D.transpose() - &id;
    let rinv = r.partial_piv_lu().inverse();
    let qinv = q.partial_piv_lu().inverse();
    let mut h = Mat::<f64>::zeros(2 * n, 2 * n);
    let f = &sys.A - &sys.B * &rinv * sys.D.transpose() * &sys.C;
    h.as_mut().get_mut(..n, ..n).copy_from(&f);
    h.as_mut()
        .get_mut(..n, n..)
        .copy_from(-(&sys.B * &rinv * sys.B.transpose()));
    h.as_mut()
        .get_mut(n.., ..n)
        .copy_from(sys.C.transpose() * &qinv * &sys.C);
    h.as_mut().get_mut(n.., n..).copy_from(-f.transpose());
    let scale = h.norm_max().max(1.0);
    let ev = crate::reduction::schur::eigenvalues(&h).ok()?;
    let mut crossings: Vec<f64> = ev
        .iter()
        .filter(|z| z.re.abs() <= 1e-8 * scale && z.im >= 0.0)
        .map(|z| z.im)
        .collect();
    crossings.sort_by(f64::total_cmp);
    crossings.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
    // The intervals between crossings, the last one closed at twice the last crossing (the
    // model tends to D, ||D|| < 1, beyond every crossing).
    let mut edges = vec![0.0];
    edges.extend(crossings.iter().copied().filter(|w| *w > 0.0));
    let top = edges.last().copied().unwrap_or(0.0);
    edges.push(if top > 0.0 { 2.0 * top } else { 1.0 });
    let mut violations: Vec<Violation> = Vec::new();
    let (mut min_val, mut min_omega) = (1.0 - d_norm * d_norm, None);
    for pair in edges.windows(2) {
        let (lo, hi) = (pair[0], pair[1]);
        let mid = 0.5 * (lo + hi);
        let s = sigma_max(model, mid);
        if s <= 1.0 + 1e-10 {
            continue;
        }
        // A violating interval: its worst point on 64 samples.
        let (mut worst, mut at) = (1.0 - s * s, mid);
        for k in 0..=64 {
            let w = lo + (hi - lo) * k as f64 / 64.0;
            let v = 1.0 - sigma_max(model, w).powi(2);
            if v < worst {
                worst = v;
                at = w;
            }
        }
        if worst < min_val {
            min_val = worst;
            min_omega = Some(at);
        }
        match violations.last_mut() {
            Some(last) if last.omega_hi == lo => {
                last.omega_hi = hi;
                if worst < last.worst {
                    last.worst = worst;
                    last.omega_worst = at;
                }
            }
            _ => violations.push(Violation {
                omega_lo: lo,
                omega_hi: hi,
                omega_worst: at,
                worst,
            }),
        }
    }
    let reasons = violations
        .iter()
        .map(|v| {
            format!(
                "the smallest eigenvalue of I - S^H S is {:.3e} at w = {:.6e} rad/s (band \
                 {:.4e}..{:.4e}, edges from the bounded-real Hamiltonian's imaginary eigenvalues)",
                v.worst, v.omega_worst, v.omega_lo, v.omega_hi
            )
        })
        .collect();
    Some(Assessment {
        positive_real: violations.is_empty(),
        test: "hamiltonian",
        reasons,
        violations,
        min_eigenvalue: min_val,
        min_omega,
        exact: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_port(pole: f64, residue: f64, d: f64) -> PoleResidue {
        PoleResidue {
            ports: 1,
            poles: vec![Complex64::new(pole, 0.0)],
            residues: vec![vec![Complex64::new(residue, 0.0)]],
            d: vec![d],
            e: vec![0.0],
        }
    }

    #[test]
    fn a_first_order_reflection_by_hand() {
        // S(s) = r/(s + 1) + 0.2: |S(0)| = r + 0.2, decreasing with w. With r = 0.5 it is passive;
        // with r = 1.3, |S(jw)| = 1 where |1.3 + 0.2 (1 + jw)|^2 = |1 + jw|^2, i.e.
        // 2.25 + 0.04 w^2 = 1 + w^2, w^2 = 1.25/0.96.
        let ok = bounded_real_check(&one_port(-1.0, 0.5, 0.2)).unwrap();
        assert!(ok.positive_real, "{:?}", ok.reasons);
        let bad = bounded_real_check(&one_port(-1.0, 1.3, 0.2)).unwrap();
        assert!(!bad.positive_real);
        let v = &bad.violations[0];
        assert_eq!(v.omega_lo, 0.0);
        assert!((v.omega_hi - (1.25f64 / 0.96).sqrt()).abs() < 1e-9, "{v:?}");
        // The worst point is w = 0: 1 - 1.5^2.
        assert!(
            (v.worst - (1.0 - 2.25)).abs() < 1e-12 && v.omega_worst == 0.0,
            "{v:?}"
        );
        // ||D|| >= 1: the test does not apply.
        assert!(bounded_real_check(&one_port(-1.0, 0.5, 1.0)).is_none());
    }

    #[test]
    fn a_lossless_all_pass_is_passive_to_round_off() {
        // S(s) = (s - 1)/(s + 1) = 1 - 2/(s + 1): |S(jw)| = 1 at every w, ||D|| = 1, so the
        // sampled test decides, and round-off of 1 - |S|^2 is not a violation.
        let model = one_port(-1.0, -2.0, 1.0);
        assert!(bounded_real_check(&model).is_none());
        let omega = crate::poly::logspace(0.01, 100.0, 200);
        let a = crate::fit::assess(&model, crate::fit::Parameter::S, &omega);
        assert_eq!(a.test, "sampled");
        assert!(a.positive_real, "{:?}", a.reasons);
        // 1.01 times it is not passive.
        let loud = one_port(-1.0, -2.02, 1.01);
        assert!(!crate::fit::assess(&loud, crate::fit::Parameter::S, &omega).positive_real);
    }
}
