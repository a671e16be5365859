//! Passivity of a state-space model by the Popov function's imaginary zeros (`f64`).
//!
//! A square system `G(s) = C (sI - A)^{-1} B + D` with `A` stable is positive real when the
//! Popov function `Phi(jw) = G(jw) + G(jw)^H` is positive semidefinite for every `w` (an
//! impedance that absorbs power). Its eigenvalues are continuous in `w`, so `Phi` can lose
//! definiteness only where `det Phi(jw) = 0`. With `R = D + D^T`:
//!
//! - **`R` nonsingular: the Hamiltonian test.** `det Phi(jw) = 0` exactly when `jw` is an
//!   eigenvalue of the Popov Hamiltonian (Anderson and Vongpanitlerd, the positive-real lemma)
//!   $$H = \begin{bmatrix} F & -B R^{-1} B^T \\ C^T R^{-1} C & -F^T \end{bmatrix},\quad
//!   F = A - B R^{-1} C.$$
//!   For `R > 0` no imaginary eigenvalue means `Phi(jw) > 0` for all `w` (it is `R > 0` at
//!   infinity and never singular).
//! - **`R` singular** (for example `D = 0`, a strictly proper impedance): the Hamiltonian does
//!   not exist; the same frequencies are the finite imaginary generalized eigenvalues of the
//!   Popov pencil `s E - F` with `E = diag(I, I, 0)` and
//!   $$F = \begin{bmatrix} A & 0 & B \\ 0 & -A^T & -C^T \\ -C & -B^T & -R \end{bmatrix},$$
//!   whose Schur complement is `det(sE - F) = det(sI - A) det(sI + A^T) det Phi(s)` up to sign
//!   (QZ, faer's generalized eigenvalue solver). This is the documented equivalent.
//!
//! In both cases the crossing frequencies `0 <= w_1 < ... < w_k` cut the axis into intervals on
//! which no eigenvalue of `Phi` changes sign; the smallest eigenvalue of `Phi` is evaluated at
//! each interval's midpoint (and at `0` and infinity) on the real Schur form
//! ([`super::response`], `O(n^2)` a point). The intervals where it is negative, merged, are the
//! **violating bands** returned as witnesses. Eigenvalues close to the axis but not on it (a
//! pair of crossings that rounding pushed off the axis) are tested as well, and a band found
//! there has its edges located by bisection. A value counts as negative below
//! `-NEG_TOL * scale`, with `scale` the largest `|Phi|` met; the verdict says so.
//!
//! The exact transfer-function test of [`crate::passivity`] is used instead for SISO models of
//! order at most [`EXACT_MAX_ORDER`]: there the conversion to coefficients is well conditioned
//! and the coefficients, taken as the rationals they denote, decide exactly. Above that order
//! the coefficients of `det(sI - A)` are badly conditioned functions of `A` (a verdict on the
//! rounded coefficients says nothing about the model itself), so the state-space test runs.
//! [`PassivityVerdict::why`] records which test ran and why.
//!
//! # References
//! - B. D. O. Anderson, S. Vongpanitlerd, "Network Analysis and Synthesis", Prentice-Hall
//!   (1973), the positive-real lemma.
//! - S. Grivet-Talocia, "Passivity enforcement via perturbation of Hamiltonian matrices",
//!   IEEE TCAS I 51 (2004), the Hamiltonian test and its bands.
//! - S. Boyd, V. Balakrishnan, P. Kabamba, Math. Control Signals Systems 2 (1989), the
//!   imaginary eigenvalues of Hamiltonians as level crossings.

use super::hinf::finite_or_null;
use super::lyapunov::check_stable;
use super::response::{ResponseSum, SchurResponse};
use super::schur::{eigenvalues, real_schur};
use super::state_space::StateSpace;
use super::ReductionError;
use crate::number::{rational_from_f64, Rational};
use faer::linalg::solvers::DenseSolveCore;
use faer::{c64, Mat, Side};
use serde::Serialize;

/// SISO models up to this order are tested exactly on their transfer function.
pub const EXACT_MAX_ORDER: usize = 4;

/// Relative tolerance below which a value of `lambda_min(Phi)` counts as negative.
pub const NEG_TOL: f64 = 1e-10;

/// Which test decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PassivityTest {
    /// The exact test of `crate::passivity` on the transfer function.
    ExactTransferFunction,
    /// The imaginary eigenvalues of the Popov Hamiltonian (`D + D^T` nonsingular).
    Hamiltonian,
    /// The imaginary generalized eigenvalues of the Popov pencil (`D + D^T` singular).
    PopovPencil,
}

/// A frequency band where `G(jw) + G(jw)^H` has a negative eigenvalue.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrequencyBand {
    /// Lower edge (rad/s).
    pub from: f64,
    /// Upper edge (rad/s); infinite (`null` in JSON) when the band reaches infinity.
    #[serde(serialize_with = "finite_or_null")]
    pub to: f64,
    /// The most negative eigenvalue found in the band.
    pub min_eigenvalue: f64,
    /// Where it was found (rad/s; `null` for infinity).
    #[serde(serialize_with = "finite_or_null")]
    pub omega: f64,
}

/// The verdict on a square state-space model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PassivityVerdict {
    /// Which test ran.
    pub test: PassivityTest,
    /// Why this test (one sentence).
    pub why: String,
    /// The verdict.
    pub positive_real: bool,
    /// All poles in the open left half plane.
    pub stable: bool,
    /// The smallest eigenvalue of `D + D^T`.
    pub feedthrough_min_eigenvalue: f64,
    /// The frequencies (rad/s, ascending) where `G(jw) + G(jw)^H` is singular.
    pub crossings: Vec<f64>,
    /// The bands where it has a negative eigenvalue (empty for a positive-real model).
    pub bands: Vec<FrequencyBand>,
    /// The smallest eigenvalue of `G(jw) + G(jw)^H` met, and where (rad/s).
    pub min_eigenvalue: f64,
    /// Where `min_eigenvalue` was met (`null` for infinity).
    #[serde(serialize_with = "finite_or_null")]
    pub omega: f64,
    /// The failure reasons of the exact test, when it ran and failed: typed, serialized as in
    /// `cauer passivity --json` (`kind`, `message` and the exact values).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub exact_reasons: Vec<crate::passivity::FailureReason>,
}

/// The smallest eigenvalue of `G + G^H`.
fn hermitian_min_eig(g: &Mat<c64>) -> f64 {
    if g.nrows() == 1 {
        return 2.0 * g[(0, 0)].re;
    }
    let h = Mat::from_fn(g.nrows(), g.ncols(), |i, j| g[(i, j)] + g[(j, i)].conj());
    h.self_adjoint_eigenvalues(Side::Lower)
        .map(|v| v.into_iter().fold(f64::INFINITY, f64::min))
        .unwrap_or(f64::NAN)
}

fn sym_min_eig(r: &Mat<f64>) -> Result<f64, ReductionError> {
    if r.nrows() == 0 {
        return Ok(0.0);
    }
    Ok(r.self_adjoint_eigenvalues(Side::Lower)
        .map_err(|_| ReductionError::Factorization {
            what: "symmetric eigenvalue",
        })?
        .into_iter()
        .fold(f64::INFINITY, f64::min))
}

/// The passivity verdict with the test chosen as the module documentation says: exact on the
/// transfer function for SISO models of order at most [`EXACT_MAX_ORDER`], the state-space test
/// otherwise.
pub fn passivity_verdict(sys: &StateSpace) -> Result<PassivityVerdict, ReductionError> {
    if sys.inputs() == 1 && sys.outputs() == 1 && sys.order() <= EXACT_MAX_ORDER {
        if let Some(v) = exact_verdict(sys)? {
            return Ok(v);
        }
    }
    state_space_passivity(sys)
}

/// The exact test on the transfer function of a small SISO model (`None` if the conversion
/// fails, which sends the caller to the state-space test).
fn exact_verdict(sys: &StateSpace) -> Result<Option<PassivityVerdict>, ReductionError> {
    let (num, den) = sys.to_transfer_function()?;
    let asc = |p: &[f64]| -> Option<Vec<Rational>> {
        p.iter().rev().map(|&c| rational_from_f64(c).ok()).collect()
    };
    let (Some(n), Some(d)) = (asc(&num), asc(&den)) else {
        return Ok(None);
    };
    let Ok(report) = crate::passivity::oneport::positive_real_parts(&n, &d) else {
        return Ok(None);
    };
    let poles = sys.poles()?;
    let scale = sys.A.norm_max().max(1.0);
    let stable = poles.iter().all(|p| p.re < -1e-12 * scale);
    let r = &sys.D + sys.D.transpose();
    Ok(Some(PassivityVerdict {
        test: PassivityTest::ExactTransferFunction,
        why: format!(
            "order {} <= {EXACT_MAX_ORDER}: the transfer-function coefficients are well conditioned, \
             so they are tested exactly as the rationals they denote",
            sys.order()
        ),
        positive_real: report.positive_real,
        stable,
        feedthrough_min_eigenvalue: sym_min_eig(&r)?,
        crossings: Vec::new(),
        bands: Vec::new(),
        min_eigenvalue: 2.0 * sys.D[(0, 0)],
        omega: f64::INFINITY,
        exact_reasons: report.reasons.clone(),
    }))
}

/// The imaginary-axis crossing frequencies (`w >= 0`, ascending) and the near-axis candidates
/// from the eigenvalues of the Hamiltonian or the finite ones of the pencil.
fn axis_frequencies(ev: &[c64], scale: f64) -> (Vec<f64>, Vec<f64>) {
    let mut on = Vec::new();
    let mut near = Vec::new();
    for z in ev {
        if !(z.re.is_finite() && z.im.is_finite()) || z.im < 0.0 {
            continue;
        }
        let mag = z.norm().max(1e-6 * scale);
        if z.re.abs() <= 1e-8 * mag {
            on.push(z.im);
        } else if z.re.abs() <= 1e-3 * mag {
            near.push(z.im);
        }
    }
    on.sort_by(f64::total_cmp);
    near.sort_by(f64::total_cmp);
    (on, near)
}

/// The state-space test of the module documentation (Hamiltonian or Popov pencil).
pub fn state_space_passivity(sys: &StateSpace) -> Result<PassivityVerdict, ReductionError> {
    if sys.inputs() != sys.outputs() {
        return Err(ReductionError::NotSquare {
            inputs: sys.inputs(),
            outputs: sys.outputs(),
        });
    }
    let n = sys.order();
    let r = &sys.D + sys.D.transpose();
    let rmin = sym_min_eig(&r)?;
    let schur = real_schur(&sys.A)?;
    let stable_err = check_stable(&schur).err();
    let stable = stable_err.is_none();
    if let Some(e @ ReductionError::MarginallyStable { .. }) = stable_err {
        // Poles on the axis (an LC part): Phi is not defined there; the test does not apply.
        return Err(e);
    }
    let resp = ResponseSum::single(SchurResponse::from_schur(sys, &schur));
    let phi = |w: f64| hermitian_min_eig(&resp.eval_jw(w));
    let rscale = r.norm_max();
    let singular = rmin.abs() <= 1e-12 * rscale.max(sys_scale(sys, &resp));
    let (test, why, ev, hscale) = if n == 0 {
        (
            PassivityTest::Hamiltonian,
            "a static gain: D + D^T decides".to_string(),
            Vec::new(),
            1.0,
        )
    } else if !singular {
        let rinv = r.partial_piv_lu().inverse();
        let f = &sys.A - &sys.B * &rinv * &sys.C;
        let mut h = Mat::<f64>::zeros(2 * n, 2 * n);
        h.as_mut().get_mut(..n, ..n).copy_from(&f);
        h.as_mut()
            .get_mut(..n, n..)
            .copy_from(-(&sys.B * &rinv * sys.B.transpose()));
        h.as_mut()
            .get_mut(n.., ..n)
            .copy_from(sys.C.transpose() * &rinv * &sys.C);
        h.as_mut().get_mut(n.., n..).copy_from(-f.transpose());
        let hs = h.norm_max().max(1.0);
        (
            PassivityTest::Hamiltonian,
            format!(
                "order {n}{}: D + D^T is nonsingular, so the Popov Hamiltonian's imaginary eigenvalues \
                 are the frequencies where G + G^H is singular",
                if sys.inputs() == 1 && n > EXACT_MAX_ORDER {
                    format!(" > {EXACT_MAX_ORDER} (transfer-function coefficients badly conditioned)")
                } else {
                    String::new()
                }
            ),
            eigenvalues(&h)?,
            hs,
        )
    } else {
        let k = 2 * n + sys.inputs();
        let m = sys.inputs();
        let mut f = Mat::<f64>::zeros(k, k);
        f.as_mut().get_mut(..n, ..n).copy_from(&sys.A);
        f.as_mut().get_mut(..n, 2 * n..).copy_from(&sys.B);
        f.as_mut()
            .get_mut(n..2 * n, n..2 * n)
            .copy_from(-sys.A.transpose());
        f.as_mut()
            .get_mut(n..2 * n, 2 * n..)
            .copy_from(-sys.C.transpose());
        f.as_mut().get_mut(2 * n.., ..n).copy_from(-&sys.C);
        f.as_mut()
            .get_mut(2 * n.., n..2 * n)
            .copy_from(-sys.B.transpose());
        f.as_mut().get_mut(2 * n.., 2 * n..).copy_from(-&r);
        let e = Mat::from_fn(k, k, |i, j| if i == j && i < 2 * n { 1.0 } else { 0.0 });
        let gev = f
            .generalized_eigen(&e)
            .map_err(|_| ReductionError::Factorization {
                what: "generalized eigenvalue",
            })?;
        let (alpha, beta) = (gev.S_a(), gev.S_b());
        let fs = f.norm_max().max(1.0);
        let ev: Vec<c64> = (0..k)
            .filter_map(|i| {
                let (a, b) = (alpha[i], beta[i]);
                (b.norm() > 1e-10 * a.norm().max(f64::MIN_POSITIVE) && b.norm() > 1e-13)
                    .then(|| a / b)
            })
            .collect();
        let _ = m;
        (
            PassivityTest::PopovPencil,
            format!(
                "D + D^T is singular (smallest eigenvalue {rmin:e}): the Hamiltonian does not exist, \
                 the finite imaginary eigenvalues of the Popov pencil give the crossings"
            ),
            ev,
            fs,
        )
    };
    let (crossings, near) = axis_frequencies(&ev, hscale);
    let bands_out = bands(&phi, &crossings, &near, rmin);
    let positive_real = stable && bands_out.bands.is_empty() && rmin >= -NEG_TOL * bands_out.scale;
    Ok(PassivityVerdict {
        test,
        why,
        positive_real,
        stable,
        feedthrough_min_eigenvalue: rmin,
        crossings,
        bands: bands_out.bands,
        min_eigenvalue: bands_out.min,
        omega: bands_out.omega,
        exact_reasons: Vec::new(),
    })
}

fn sys_scale(sys: &StateSpace, resp: &ResponseSum) -> f64 {
    let _ = sys;
    super::response::sigma_max_of(&resp.eval_jw(0.0)).max(f64::MIN_POSITIVE)
}

struct Bands {
    bands: Vec<FrequencyBand>,
    min: f64,
    omega: f64,
    scale: f64,
}

/// The violating bands from the crossings (see the module documentation).
fn bands(phi: &dyn Fn(f64) -> f64, crossings: &[f64], near: &[f64], rmin: f64) -> Bands {
    // Points: 0, the crossings, the near-axis candidates, and infinity.
    let mut pts: Vec<(f64, bool)> = vec![(0.0, false)];
    pts.extend(crossings.iter().map(|&w| (w, true)));
    pts.extend(near.iter().map(|&w| (w, false)));
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts.dedup_by(|b, a| {
        let same = (a.0 - b.0).abs() <= 1e-12 * a.0.abs().max(b.0.abs());
        if same {
            a.1 |= b.1;
        }
        same
    });
    // Samples at every point and every midpoint (the last interval [w_k, inf) at 2 w_k + 1),
    // then infinity (D + D^T).
    let mut samples: Vec<(f64, f64, bool)> = Vec::new();
    for (i, &(w, crossing)) in pts.iter().enumerate() {
        samples.push((w, phi(w), crossing));
        let mid = match pts.get(i + 1) {
            Some(&(w2, _)) => 0.5 * (w + w2),
            None => 2.0 * w + 1.0,
        };
        samples.push((mid, phi(mid), false));
    }
    samples.push((f64::INFINITY, rmin, false));
    let scale = samples
        .iter()
        .map(|s| s.1.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let neg = |v: f64| v < -NEG_TOL * scale;
    let (mut min, mut omega) = (f64::INFINITY, f64::INFINITY);
    for s in &samples {
        if s.1 < min {
            min = s.1;
            omega = s.0;
        }
    }
    // Runs of negative samples; a crossing at the edge of a run is the band's edge, any other
    // edge is located by bisection between the last non-negative and first negative sample.
    let mut out = Vec::new();
    let mut i = 0;
    while i < samples.len() {
        if !neg(samples[i].1) {
            i += 1;
            continue;
        }
        let start = i;
        let mut j = i;
        while j + 1 < samples.len() && neg(samples[j + 1].1) {
            j += 1;
        }
        let (mut bmin, mut bw) = (f64::INFINITY, 0.0);
        for s in &samples[start..=j] {
            if s.1 < bmin {
                bmin = s.1;
                bw = s.0;
            }
        }
        let from = if start == 0 {
            0.0
        } else if samples[start - 1].2 {
            samples[start - 1].0
        } else {
            bisect(phi, samples[start - 1].0, samples[start].0, &neg)
        };
        let to = if j + 1 == samples.len() {
            f64::INFINITY
        } else if samples[j + 1].2 {
            samples[j + 1].0
        } else if samples[j].0.is_infinite() || samples[j + 1].0.is_infinite() {
            f64::INFINITY
        } else {
            bisect(phi, samples[j + 1].0, samples[j].0, &neg)
        };
        out.push(FrequencyBand {
            from,
            to,
            min_eigenvalue: bmin,
            omega: bw,
        });
        i = j + 1;
    }
    Bands {
        bands: out,
        min,
        omega,
        scale,
    }
}

/// Bisection for the edge between `good` (non-negative) and `bad` (negative) frequencies.
fn bisect(phi: &dyn Fn(f64) -> f64, mut good: f64, mut bad: f64, neg: &dyn Fn(f64) -> bool) -> f64 {
    for _ in 0..60 {
        let mid = 0.5 * (good + bad);
        if neg(phi(mid)) {
            bad = mid;
        } else {
            good = mid;
        }
        if (good - bad).abs() <= 1e-13 * good.abs().max(bad.abs()) {
            break;
        }
    }
    0.5 * (good + bad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tf(num: &[f64], den: &[f64]) -> StateSpace {
        StateSpace::from_transfer_function(num, den).unwrap().0
    }

    #[test]
    fn hamiltonian_finds_the_band_of_a_resonance_dip() {
        // G = (0.3 s - 0.015)/(s^2 + 0.2 s + 1) + 0.01: Re G(0) = -0.005, so a band starts at
        // w = 0 and ends where Re G(jw) returns to zero; a brute-force scan gives the edge.
        let base = tf(&[1.0], &[1.0, 0.2, 1.0]);
        let sys = StateSpace {
            A: base.A.clone(),
            B: base.B.clone(),
            C: Mat::from_fn(1, 2, |_, j| [0.3, -0.015][j]),
            D: Mat::from_fn(1, 1, |_, _| 0.01),
        };
        let v = state_space_passivity(&sys).unwrap();
        assert_eq!(v.test, PassivityTest::Hamiltonian);
        assert!(!v.positive_real);
        let re = |w: f64| sys.eval_jw(w).re;
        let neg: Vec<f64> = (0..20000)
            .map(|k| k as f64 * 1e-3)
            .filter(|&w| re(w) < 0.0)
            .collect();
        assert_eq!(neg[0], 0.0);
        assert_eq!(v.bands.len(), 1, "{v:?}");
        let b = v.bands[0];
        assert_eq!(b.from, 0.0);
        assert!((b.to - neg[neg.len() - 1]).abs() < 2e-3, "{b:?}");
        assert!(re(b.to).abs() < 1e-12, "{b:?}");
        assert!(b.min_eigenvalue < 0.0);
    }

    #[test]
    fn passive_and_strictly_proper_systems() {
        // (s + 2)/(s^2 + 3 s + 2) * 2 + 0.5 is positive real: order 2 goes to the exact test.
        let sys = tf(&[0.5, 2.0 + 1.5, 4.0 + 1.0], &[1.0, 3.0, 2.0]);
        let v = passivity_verdict(&sys).unwrap();
        assert_eq!(v.test, PassivityTest::ExactTransferFunction);
        assert!(v.positive_real);
        let v = state_space_passivity(&sys).unwrap();
        assert_eq!(v.test, PassivityTest::Hamiltonian);
        assert!(v.positive_real, "{v:?}");
        // D = 0: the pencil. 1/(s+1) is positive real; (1 - s)/(s+1)^2 is not (Re < 0 above 1).
        let v = state_space_passivity(&tf(&[1.0], &[1.0, 1.0])).unwrap();
        assert_eq!(v.test, PassivityTest::PopovPencil);
        assert!(v.positive_real, "{v:?}");
        let v = state_space_passivity(&tf(&[-1.0, 1.0], &[1.0, 2.0, 1.0])).unwrap();
        assert_eq!(v.test, PassivityTest::PopovPencil);
        assert!(!v.positive_real);
        // Re = (1 - 3 w^2)/(1 + w^2)^2 here: negative above 1/sqrt(3).
        assert_eq!(v.bands.len(), 1, "{v:?}");
        assert!((v.bands[0].from - 1.0 / 3f64.sqrt()).abs() < 1e-6, "{v:?}");
        assert!(v.bands[0].to.is_infinite());
    }

    #[test]
    fn negative_feedthrough_is_a_band_at_infinity() {
        // 1/(s+1) - 0.2: Re = 1/(1 + w^2) - 0.2 < 0 for w > 2.
        let v = state_space_passivity(&tf(&[-0.2, 0.8], &[1.0, 1.0])).unwrap();
        assert!(!v.positive_real);
        assert_eq!(v.bands.len(), 1, "{v:?}");
        assert!((v.bands[0].from - 2.0).abs() < 1e-8, "{v:?}");
        assert!(v.bands[0].to.is_infinite());
    }
}
