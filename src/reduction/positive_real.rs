//! Positive-real balanced truncation and a numerical positive-real check (`f64`).
//!
//! A stable system `Z(s) = C (sI - A)^{-1} B + D` is positive real when
//! `Z(jw) + Z(jw)^H >= 0` for all `w` (an impedance that absorbs power). Plain balanced
//! truncation does not keep this property in general (the report's section C.6 assumes it
//! does). Positive-real balanced truncation (Desai and Pal) does: with `R = D + D^T > 0`, let
//! `P = L_c L_c^T` and `Q = L_o L_o^T` be the minimal solutions of the two positive-real
//! Riccati equations ([`super::riccati`]). The singular values `pi_1 >= ... >= pi_n` of
//! `L_o^T L_c` (the positive-real characteristic values, all below 1) balance the two, and
//! truncation with the square-root projections of [`super::balanced`] gives a reduced model
//! that is again positive real and minimal, with `D_r = D`. Its error bound (Gugercin and
//! Antoulas 2004, section 3.3) is on the inverses:
//!
//! $$
//! \\| (Z + D^T)^{-1} - (Z_r + D^T)^{-1} \\|\_\infty \le 2 \\|R^{-1}\\|\_2 \sum_{i > r} \pi_i .
//! $$
//!
//! (The bound is checked numerically on random passive systems in this module's tests.)
//!
//! **When `D + D^T` is singular** (for example a strictly proper impedance, `D = 0`), the
//! Riccati equations are singular and the method does not apply: the call fails with
//! [`ReductionError::FeedthroughNotPositive`]. Adding a series resistance `eps` first
//! (`Z + eps` is strictly positive real) and removing it after the reduction may destroy
//! passivity, so cauer does not do it silently; the user may do it and check the result.
//!
//! [`check_positive_real`] is the numerical test used until the exact test of the `passivity`
//! module is wired in: stability from the eigenvalues of `A`, then, when `R > 0`, the
//! eigenvalue test (the zeros of the Popov function `Z(s) + Z(-s)^T` are the eigenvalues of
//! `[[A - B R^{-1} C, -B R^{-1} B^T], [C^T R^{-1} C, -(A - B R^{-1} C)^T]]`; none on the imaginary
//! axis means `Z(jw) + Z(jw)^H` never becomes singular, hence stays positive definite), and a
//! logarithmic frequency sweep of the smallest eigenvalue of `Z(jw) + Z(jw)^H`.
//!
//! # References
//! - U. B. Desai, D. Pal, IEEE TAC 29 (1984).
//! - S. Gugercin, A. C. Antoulas, Int. J. Control 77 (2004).
//! - B. D. O. Anderson, S. Vongpanitlerd, "Network Analysis and Synthesis", Prentice-Hall (1973),
//!   the positive-real lemma.

use super::balanced::{choose_order, OrderChoice};
use super::riccati::solve_positive_real_riccati;
use super::schur::eigenvalues;
use super::state_space::StateSpace;
use super::ReductionError;
use faer::linalg::solvers::DenseSolveCore;
use faer::{c64, Mat, Side};

/// The outcome of a positive-real balanced truncation.
#[derive(Debug, Clone)]
pub struct PositiveRealTruncation {
    /// The reduced model (positive real by construction).
    pub reduced: StateSpace,
    /// The positive-real characteristic values `pi_i`, descending.
    pub pr_values: Vec<f64>,
    /// The chosen order.
    pub order: usize,
    /// The number of values above the rank tolerance.
    pub minimal_order: usize,
    /// The bound `2 ||R^{-1}|| sum_{i>r} pi_i` on `||(Z + D^T)^{-1} - (Z_r + D^T)^{-1}||_inf`.
    pub error_bound: f64,
}

/// The result of the numerical positive-real check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositiveRealCheck {
    /// All poles in the open left half plane.
    pub stable: bool,
    /// `Some(true)` when the Popov Hamiltonian has no imaginary-axis eigenvalue, `None` when
    /// `D + D^T` is singular and the test does not apply.
    pub hamiltonian_clear: Option<bool>,
    /// The smallest eigenvalue of `Z(jw) + Z(jw)^H` found by the sweep (including `w = 0`
    /// and `w = infinity`).
    pub min_eigenvalue: f64,
    /// Where it was found (rad/s).
    pub omega: f64,
    /// The verdict: stable, no negative value in the sweep, and the Hamiltonian test passed or
    /// not applicable.
    pub positive_real: bool,
}

fn hermitian_min_eig(g: &Mat<c64>) -> f64 {
    if g.nrows() == 1 {
        return 2.0 * g[(0, 0)].re;
    }
    let h = Mat::from_fn(g.nrows(), g.ncols(), |i, j| g[(i, j)] + g[(j, i)].conj());
    h.self_adjoint_eigenvalues(Side::Lower)
        .map(|v| v.into_iter().fold(f64::INFINITY, f64::min))
        .unwrap_or(f64::NAN)
}

fn feedthrough_r(sys: &StateSpace) -> Result<(Mat<f64>, f64), ReductionError> {
    let r = &sys.D + sys.D.transpose();
    let min = if r.nrows() == 0 {
        0.0
    } else {
        r.self_adjoint_eigenvalues(Side::Lower)
            .map_err(|_| ReductionError::Factorization {
                what: "symmetric eigenvalue",
            })?
            .into_iter()
            .fold(f64::INFINITY, f64::min)
    };
    Ok((r, min))
}

/// The numerical positive-real check described in the module documentation.
pub fn check_positive_real(sys: &StateSpace) -> Result<PositiveRealCheck, ReductionError> {
    if sys.inputs() != sys.outputs() {
        return Err(ReductionError::NotSiso {
            inputs: sys.inputs(),
            outputs: sys.outputs(),
        });
    }
    let poles = eigenvalues(&sys.A)?;
    let scale = sys.A.norm_max().max(1.0);
    let stable = poles.iter().all(|p| p.re < -1e-12 * scale);
    let (r, rmin) = feedthrough_r(sys)?;
    let n = sys.order();
    let hamiltonian_clear = if rmin > 1e-14 * sys.D.norm_max().max(1.0) && n > 0 {
        let rinv = r.partial_piv_lu().inverse();
        let f = &sys.A - &sys.B * &rinv * &sys.C;
        let h12 = -(&sys.B * &rinv * sys.B.transpose());
        let h21 = sys.C.transpose() * &rinv * &sys.C;
        let h = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => f[(i, j)],
            (true, false) => h12[(i, j - n)],
            (false, true) => h21[(i - n, j)],
            (false, false) => -f[(j - n, i - n)],
        });
        let hs = h.norm_max().max(1.0);
        let ev = eigenvalues(&h)?;
        Some(
            !ev.iter()
                .any(|z| z.re.abs() <= 1e-8 * z.norm().max(1e-6 * hs)),
        )
    } else {
        None
    };
    // Sweep from well below the slowest pole to well above the fastest.
    let mags: Vec<f64> = poles
        .iter()
        .map(|p| p.norm())
        .filter(|m| *m > 0.0)
        .collect();
    let lo = mags.iter().copied().fold(1.0, f64::min) * 1e-3;
    let hi = mags.iter().copied().fold(1.0, f64::max) * 1e3;
    let (mut min_eig, mut omega) = (rmin, f64::INFINITY);
    let points = 400;
    let mut ws = vec![0.0];
    ws.extend((0..points).map(|k| lo * (hi / lo).powf(k as f64 / (points - 1) as f64)));
    ws.extend(poles.iter().map(|p| p.im.abs()));
    for w in ws {
        let e = hermitian_min_eig(&sys.eval(c64::new(0.0, w)));
        if e < min_eig {
            min_eig = e;
            omega = w;
        }
    }
    let tol = 1e-12
        * sys
            .D
            .norm_max()
            .max(sys.eval(c64::new(0.0, 0.0)).norm_max())
            .max(1e-300);
    let positive_real = stable && min_eig >= -tol && hamiltonian_clear != Some(false);
    Ok(PositiveRealCheck {
        stable,
        hamiltonian_clear,
        min_eigenvalue: min_eig,
        omega,
        positive_real,
    })
}

/// A symmetric positive semidefinite matrix's factor `L` with `X = L L^T` (eigenvalues below
/// zero from rounding are set to zero).
fn psd_factor(x: &Mat<f64>) -> Result<Mat<f64>, ReductionError> {
    let n = x.nrows();
    let evd = x
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ReductionError::Factorization {
            what: "symmetric eigenvalue",
        })?;
    let (u, s) = (evd.U(), evd.S().column_vector());
    Ok(Mat::from_fn(n, n, |i, j| u[(i, j)] * s[j].max(0.0).sqrt()))
}

/// Positive-real balanced truncation of a stable, strictly positive-real system.
pub fn positive_real_truncation(
    sys: &StateSpace,
    choice: OrderChoice,
) -> Result<PositiveRealTruncation, ReductionError> {
    if sys.inputs() != sys.outputs() {
        return Err(ReductionError::NotSiso {
            inputs: sys.inputs(),
            outputs: sys.outputs(),
        });
    }
    let (r, rmin) = feedthrough_r(sys)?;
    if rmin <= 0.0 || !rmin.is_finite() {
        return Err(ReductionError::FeedthroughNotPositive {
            min_eigenvalue: rmin,
        });
    }
    let n = sys.order();
    let poles = eigenvalues(&sys.A)?;
    let scale = sys.A.norm_max().max(1.0);
    for p in &poles {
        if p.re > 1e-12 * scale {
            return Err(ReductionError::Unstable { re: p.re, im: p.im });
        }
        if p.re >= -1e-12 * scale {
            return Err(ReductionError::MarginallyStable { re: p.re, im: p.im });
        }
    }
    let rinv = r.partial_piv_lu().inverse();
    let rinv_norm = rinv.singular_values().map(|s| s[0]).unwrap_or(f64::NAN);
    let f = &sys.A - &sys.B * &rinv * &sys.C;
    let gc = sys.C.transpose() * &rinv * &sys.C;
    let hb = &sys.B * &rinv * sys.B.transpose();
    let not_pr = |e: ReductionError| match e {
        ReductionError::SignNoConvergence { .. } | ReductionError::RiccatiFailed { .. } => {
            match check_positive_real(sys) {
                Ok(c) if !c.positive_real => ReductionError::NotPositiveReal {
                    omega: c.omega,
                    min_eigenvalue: c.min_eigenvalue,
                },
                _ => e,
            }
        }
        e => e,
    };
    let p = solve_positive_real_riccati(&f, &gc, &hb).map_err(not_pr)?;
    let q = solve_positive_real_riccati(&f.transpose().to_owned(), &hb, &gc).map_err(not_pr)?;
    let lc = psd_factor(&p)?;
    let lo = psd_factor(&q)?;
    let prod = lo.transpose() * &lc;
    let svd = prod.svd().map_err(|_| ReductionError::Factorization {
        what: "singular value",
    })?;
    let s = svd.S().column_vector();
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
    let pr_values: Vec<f64> = idx.iter().map(|&i| s[i]).collect();
    let tol = n.max(1) as f64 * f64::EPSILON * pr_values.first().copied().unwrap_or(0.0) * 1e3;
    let nmin = pr_values.iter().filter(|&&v| v > tol).count();
    let order = choose_order(&pr_values, nmin, choice)?;
    let (w, v) = (svd.U(), svd.V());
    let wr = Mat::from_fn(n, order, |i, j| w[(i, idx[j])] / pr_values[j].sqrt());
    let vr = Mat::from_fn(n, order, |i, j| v[(i, idx[j])] / pr_values[j].sqrt());
    let tl = &lo * wr;
    let tr = &lc * vr;
    let tlt = tl.transpose();
    let reduced = StateSpace {
        A: tlt * &sys.A * &tr,
        B: tlt * &sys.B,
        C: &sys.C * &tr,
        D: sys.D.clone(),
    };
    let error_bound = 2.0 * rinv_norm * pr_values.iter().skip(order).sum::<f64>();
    Ok(PositiveRealTruncation {
        reduced,
        pr_values,
        order,
        minimal_order: nmin,
        error_bound,
    })
}

/// The error system `(Z + D^T)^{-1} - (Z_r + D^T)^{-1}` whose H-infinity norm the positive-real
/// bound controls (both systems share `D`, and `Z + D^T` has the invertible feedthrough `R`).
pub fn inverse_error_system(
    full: &StateSpace,
    reduced: &StateSpace,
) -> Result<StateSpace, ReductionError> {
    let inv = |s: &StateSpace| -> Result<StateSpace, ReductionError> {
        // (Z + D^T)^{-1} for Z + D^T = (A, B, C, R): (A - B R^{-1} C, B R^{-1}, -R^{-1} C, R^{-1}).
        let (r, rmin) = feedthrough_r(s)?;
        if rmin <= 0.0 {
            return Err(ReductionError::FeedthroughNotPositive {
                min_eigenvalue: rmin,
            });
        }
        let ri = r.partial_piv_lu().inverse();
        Ok(StateSpace {
            A: &s.A - &s.B * &ri * &s.C,
            B: &s.B * &ri,
            C: -(&ri * &s.C),
            D: ri,
        })
    };
    inv(full)?.difference(&inv(reduced)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::balanced::tests::{eq51_literal, flagship_za};
    use crate::reduction::hinf::hinf_norm;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// A random strictly passive system: A = (J - K) with J skew and K > 0, C = B^T, D > 0
    /// (port-Hamiltonian form, so Z + Z^H = 2 D + 2 B^T (..) K (..) B > 0), then a random
    /// change of state coordinates so the structure is hidden.
    fn random_passive(n: usize, seed: &mut u64) -> StateSpace {
        let m = Mat::from_fn(n, n, |_, _| lcg(seed));
        let k0 = Mat::from_fn(n, n, |_, _| lcg(seed));
        let k = &k0 * k0.transpose() * 0.3 + Mat::<f64>::identity(n, n) * 0.05;
        let j = (&m - m.transpose()) * 1.5;
        let a = &j - &k;
        let b = Mat::from_fn(n, 1, |_, _| lcg(seed));
        let c = b.transpose().to_owned();
        let d = Mat::from_fn(1, 1, |_, _| 0.05 + 0.5 * lcg(seed).abs());
        let t = Mat::from_fn(n, n, |i, jj| {
            lcg(seed) * 0.3 + if i == jj { 1.0 } else { 0.0 }
        });
        let ti = t.partial_piv_lu().inverse();
        StateSpace {
            A: a,
            B: b,
            C: c,
            D: d,
        }
        .transform(&t, &ti)
    }

    #[test]
    fn random_passive_systems_stay_positive_real() {
        let mut seed = 99;
        for trial in 0..8 {
            let n = 3 + trial;
            let sys = random_passive(n, &mut seed);
            let full = check_positive_real(&sys).unwrap();
            assert!(full.positive_real, "trial {trial}: {full:?}");
            for r in 1..n {
                let pr = positive_real_truncation(&sys, OrderChoice::Fixed(r)).unwrap();
                assert!(
                    pr.pr_values.iter().all(|&v| v < 1.0 + 1e-9),
                    "{:?}",
                    pr.pr_values
                );
                let check = check_positive_real(&pr.reduced).unwrap();
                assert!(check.positive_real, "trial {trial} r {r}: {check:?}");
                let e = hinf_norm(&inverse_error_system(&sys, &pr.reduced).unwrap(), 1e-8).unwrap();
                assert!(
                    e.value <= pr.error_bound * (1.0 + 1e-6) + 1e-12,
                    "trial {trial} r {r}: {} > {}",
                    e.value,
                    pr.error_bound
                );
            }
        }
    }

    #[test]
    fn flagship_is_positive_real_and_so_are_its_reductions() {
        let (num, den) = flagship_za();
        let (za, _) = StateSpace::from_transfer_function(&num, &den).unwrap();
        assert!(check_positive_real(&za).unwrap().positive_real);
        let pr = positive_real_truncation(&za, OrderChoice::Fixed(2)).unwrap();
        let c = check_positive_real(&pr.reduced).unwrap();
        assert!(c.positive_real, "{c:?}");
        // Plain balanced truncation happens to keep positive realness here (errata E8).
        let bt = crate::reduction::balanced::balanced_truncation(
            &eq51_literal(),
            OrderChoice::Fixed(2),
            crate::reduction::balanced::TruncationMethod::Balanced,
        )
        .unwrap();
        let c = check_positive_real(&bt.reduced).unwrap();
        assert!(
            c.positive_real && c.hamiltonian_clear == Some(true),
            "{c:?}"
        );
    }

    #[test]
    fn strictly_proper_impedance_is_refused() {
        let (sys, _) = StateSpace::from_transfer_function(&[1.0], &[1.0, 1.0]).unwrap();
        assert!(matches!(
            positive_real_truncation(&sys, OrderChoice::Fixed(1)),
            Err(ReductionError::FeedthroughNotPositive { .. })
        ));
    }

    #[test]
    fn a_non_positive_real_function_is_detected() {
        // (s - 1)/(s + 2) + 0.4: Re at w = 0 is -0.1.
        let (sys, _) = StateSpace::from_transfer_function(&[1.4, -0.2], &[1.0, 2.0]).unwrap();
        let c = check_positive_real(&sys).unwrap();
        assert!(
            !c.positive_real && c.hamiltonian_clear == Some(false),
            "{c:?}"
        );
        assert!(matches!(
            positive_real_truncation(&sys, OrderChoice::Fixed(1)),
            Err(ReductionError::NotPositiveReal { .. })
        ));
    }
}
