//! Passivity of a fitted model: assessment and enforcement by residue perturbation (`f64`, with
//! the exact test of [`crate::passivity`] for one-ports).
//!
//! # Assessment
//! - A **one-port immittance** of degree at most [`EXACT_MAX_DEGREE`] is tested exactly: its `f64`
//!   coefficients are taken as the rationals they are and [`crate::passivity::is_positive_real_f64`]
//!   decides positive realness with a certificate (`test = "exact"`).
//! - A **larger or multiport immittance** gets the **Hamiltonian test** (`test = "hamiltonian"`,
//!   or `"popov_pencil"` when `D + D^T` is singular): the model's proper part is realized as a
//!   real block-diagonal state space ([`state_space`]) and [`crate::reduction::popov`] finds
//!   every frequency where `G(jw) + G(jw)^H` is singular as an imaginary eigenvalue of the Popov
//!   Hamiltonian; the smallest eigenvalue between consecutive crossings decides each interval,
//!   so the violation bands' edges are located, not sampled. The `e s` term is imaginary on the
//!   axis and only needs `e >= 0`.
//! - **Scattering parameters** (and a model where the Hamiltonian test does not apply, such as
//!   one with a pole on the axis) get the **sampled** test (`test = "sampled"`): the smallest
//!   eigenvalue of the Hermitian part `G(w) = (H(jw) + H(jw)^H) / 2` (immittance) or of
//!   `I - S(jw)^H S(jw)` (scattering) on a logarithmic grid three decades beyond the data on
//!   each side, refined at the poles' frequencies, plus `w = 0` and `w = infinity`. It names
//!   itself and is not a proof.
//!
//! # Enforcement (immittance)
//! Residue perturbation (Gustavsen and Semlyen 2001): with the poles fixed, the residues and the
//! constant term of every entry change by `dx`, chosen to minimize the weighted change of the model
//! on the data, `|| W Phi dx ||^2`, subject to the linearized constraints
//!
//! $$\lambda_{\min}(\omega_j) + v_j^H \, \Delta G(\omega_j) \, v_j \ge \delta$$
//!
//! at the local minima `w_j` of every violation band (and at infinity), with `v_j` the eigenvector
//! of the smallest eigenvalue and `delta` a small margin relative to the size of `G`. The quadratic
//! program is solved through its dual, a non-negative quadratic program in the multipliers, by
//! projected coordinate descent. The model is updated, re-assessed, and the step repeated with the
//! new minima until the assessment passes (at most [`ENFORCE_MAX_ROUNDS`] rounds). A one-port is
//! re-certified by the exact test, whose witness frequency (a rational `w` with `Re Z(jw) < 0`)
//! becomes a constraint when it still fails.
//!
//! # References
//! - B. Gustavsen and A. Semlyen, "Enforcing passivity for admittance matrices approximated by
//!   rational functions", IEEE Trans. Power Systems 16 (2001), 97-104.
//! - S. Grivet-Talocia, "Passivity enforcement via perturbation of Hamiltonian matrices", IEEE
//!   Trans. Circuits and Systems I 51 (2004), 1755-1769 (the Hamiltonian test).

use super::data::Parameter;
use super::vf::{PoleResidue, Weighting};
use crate::passivity::{is_positive_real_f64, FailureReason, PositiveRealReport};
use crate::reduction::popov::{state_space_passivity, PassivityTest};
use crate::reduction::{ReductionError, StateSpace};
use faer::Mat;
use num_complex::Complex64;
use serde::Serialize;

/// The largest one-port degree tested exactly.
pub const EXACT_MAX_DEGREE: usize = 40;
/// The most enforcement rounds.
pub const ENFORCE_MAX_ROUNDS: usize = 30;

/// A frequency band where the model is not passive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    /// The lowest grid frequency of the band (rad/s).
    pub omega_lo: f64,
    /// The highest (rad/s).
    pub omega_hi: f64,
    /// Where the smallest eigenvalue is most negative (rad/s).
    pub omega_worst: f64,
    /// That eigenvalue (`Re Z` for a one-port impedance).
    pub worst: f64,
}

/// The passivity verdict on a fitted model.
#[derive(Debug, Clone, Serialize)]
pub struct Assessment {
    /// Whether the model is passive (positive real for an immittance, bounded real for `S`).
    pub positive_real: bool,
    /// `exact`, `hamiltonian`, `popov_pencil` or `sampled`.
    pub test: &'static str,
    /// Why it is not (the exact test's reasons, or the sampled violations in words).
    pub reasons: Vec<String>,
    /// The violation bands found on the grid.
    pub violations: Vec<Violation>,
    /// The smallest eigenvalue found on the grid, and where (`w = inf` as `null`).
    pub min_eigenvalue: f64,
    /// Where it is (rad/s); `None` at infinity.
    pub min_omega: Option<f64>,
    /// The exact report (one-port only).
    #[serde(skip)]
    pub exact: Option<PositiveRealReport>,
}

/// The outcome of enforcement.
#[derive(Debug, Clone, Serialize)]
pub struct Enforcement {
    /// Whether the enforced model passed re-certification.
    pub passive: bool,
    /// Rounds of perturbation run.
    pub rounds: usize,
    /// The largest relative change of the model over the data, `max_k |dH_k| / |H_k|`.
    pub max_change: f64,
    /// The relative rms error over the data before enforcement.
    pub rms_error_before: f64,
    /// After.
    pub rms_error_after: f64,
    /// `rms_error_after - rms_error_before`.
    pub added_error: f64,
    /// Notes (clipped negative `e`, constraints used).
    pub notes: Vec<String>,
}

/// Eigenvalues and eigenvectors of a real symmetric matrix by cyclic Jacobi rotations
/// (`a` row-major `n x n`); returns `(values, vectors)` with vectors as columns of a row-major
/// matrix.
fn jacobi_symmetric(mut a: Vec<f64>, n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    for _sweep in 0..60 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j] * a[i * n + j])
            .sum();
        let total: f64 = a.iter().map(|x| x * x).sum();
        if off <= 1e-30 * total.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let akp = a[k * n + p];
                    let akq = a[k * n + q];
                    a[k * n + p] = c * akp - s * akq;
                    a[k * n + q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[p * n + k];
                    let aqk = a[q * n + k];
                    a[p * n + k] = c * apk - s * aqk;
                    a[q * n + k] = s * apk + c * aqk;
                }
                for k in 0..n {
                    let vkp = v[k * n + p];
                    let vkq = v[k * n + q];
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ((0..n).map(|i| a[i * n + i]).collect(), v)
}

/// The smallest eigenvalue of a Hermitian `p x p` matrix (row-major) and a unit eigenvector.
pub(crate) fn min_eig_hermitian(g: &[Complex64], p: usize) -> (f64, Vec<Complex64>) {
    if p == 1 {
        return (g[0].re, vec![Complex64::new(1.0, 0.0)]);
    }
    // [[Re G, -Im G], [Im G, Re G]] has the eigenvalues of G, each twice; an eigenvector
    // [x; y] gives x + j y.
    let n = 2 * p;
    let mut a = vec![0.0; n * n];
    for i in 0..p {
        for j in 0..p {
            let z = g[i * p + j];
            a[i * n + j] = z.re;
            a[i * n + p + j] = -z.im;
            a[(p + i) * n + j] = z.im;
            a[(p + i) * n + p + j] = z.re;
        }
    }
    let (vals, vecs) = jacobi_symmetric(a, n);
    let (k, &lam) = vals
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.partial_cmp(b.1).unwrap_or(std::cmp::Ordering::Equal))
        .expect("n > 0");
    let mut v: Vec<Complex64> = (0..p)
        .map(|i| Complex64::new(vecs[i * n + k], vecs[(p + i) * n + k]))
        .collect();
    let norm = v
        .iter()
        .map(|z| z.norm_sqr())
        .sum::<f64>()
        .sqrt()
        .max(1e-300);
    for z in v.iter_mut() {
        *z /= norm;
    }
    (lam, v)
}

/// The matrix whose smallest eigenvalue must be non-negative, at `s` (`None` = infinity).
fn passivity_matrix(
    model: &PoleResidue,
    parameter: Parameter,
    s: Option<Complex64>,
) -> Vec<Complex64> {
    let p = model.ports;
    let h: Vec<Complex64> = match s {
        Some(s) => model.eval(s),
        None => model.d.iter().map(|d| Complex64::new(*d, 0.0)).collect(),
    };
    let mut g = vec![Complex64::new(0.0, 0.0); p * p];
    if parameter.is_immittance() {
        for i in 0..p {
            for j in 0..p {
                g[i * p + j] = (h[i * p + j] + h[j * p + i].conj()) * 0.5;
            }
        }
    } else {
        // I - S^H S.
        for i in 0..p {
            for j in 0..p {
                let mut acc = Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
                for k in 0..p {
                    acc -= h[k * p + i].conj() * h[k * p + j];
                }
                g[i * p + j] = acc;
            }
        }
    }
    g
}

/// The frequency grid of the sampled test: three decades beyond the data each side, dense, with
/// the poles' frequencies and their neighbours added.
pub(crate) fn test_grid(model: &PoleResidue, omega: &[f64]) -> Vec<f64> {
    // The lowest positive frequency (a DC sample at 0 is in `omega` and is added below).
    let lo = omega.iter().copied().find(|w| *w > 0.0).unwrap_or(1.0) / 1e3;
    let hi = omega.last().copied().unwrap_or(1.0) * 1e3;
    let mut g = crate::poly::logspace(lo, hi, 3000);
    g.extend_from_slice(omega);
    for a in &model.poles {
        let w = a.im.abs().max(a.norm());
        if w > 0.0 && w.is_finite() {
            for f in [0.98, 0.995, 1.0, 1.005, 1.02] {
                g.push(w * f);
            }
        }
        if a.im.abs() > 0.0 {
            g.push(a.im.abs());
        }
    }
    g.retain(|w| w.is_finite() && *w > 0.0);
    g.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    g.dedup();
    g
}

/// The sampled test (see the module documentation): every violation band and the minimum.
pub fn sampled_check(model: &PoleResidue, parameter: Parameter, omega: &[f64]) -> Assessment {
    let grid = test_grid(model, omega);
    let p = model.ports;
    let mut vals: Vec<f64> = Vec::with_capacity(grid.len() + 2);
    for &w in &grid {
        let g = passivity_matrix(model, parameter, Some(Complex64::new(0.0, w)));
        vals.push(min_eig_hermitian(&g, p).0);
    }
    let at_inf = min_eig_hermitian(&passivity_matrix(model, parameter, None), p).0;
    let at_zero = min_eig_hermitian(
        &passivity_matrix(model, parameter, Some(Complex64::new(0.0, 0.0))),
        p,
    )
    .0;
    // For S the matrix `I - S^H S` has the scale 1: values above `-1e-12` are round-off of a
    // lossless (or nearly lossless) model, not violations. Immittances keep the strict sign.
    let tol = if parameter == Parameter::S {
        1e-12
    } else {
        0.0
    };
    let mut violations = Vec::new();
    let mut k = 0;
    while k < grid.len() {
        if vals[k] < -tol {
            let start = k;
            let mut worst = k;
            while k < grid.len() && vals[k] < -tol {
                if vals[k] < vals[worst] {
                    worst = k;
                }
                k += 1;
            }
            violations.push(Violation {
                omega_lo: grid[start],
                omega_hi: grid[k - 1],
                omega_worst: grid[worst],
                worst: vals[worst],
            });
        } else {
            k += 1;
        }
    }
    let (mut min_val, mut min_w) = (at_inf, None);
    for (w, v) in grid.iter().zip(&vals) {
        if *v < min_val {
            min_val = *v;
            min_w = Some(*w);
        }
    }
    let mut reasons: Vec<String> = violations
        .iter()
        .map(|v| {
            format!(
                "the smallest eigenvalue is {:.3e} at w = {:.6e} rad/s (band {:.4e}..{:.4e})",
                v.worst, v.omega_worst, v.omega_lo, v.omega_hi
            )
        })
        .collect();
    if at_inf < -tol {
        reasons.push(format!(
            "the smallest eigenvalue at infinity is {at_inf:.3e}"
        ));
    }
    if at_zero < -tol && at_zero.is_finite() {
        reasons.push(format!("the smallest eigenvalue at w = 0 is {at_zero:.3e}"));
    }
    if model.poles.iter().any(|a| a.re >= 0.0) {
        reasons.push("a pole is not in the open left half plane".into());
    }
    if parameter.is_immittance() && model.ports == 1 && model.e[0] < 0.0 {
        reasons.push(format!(
            "the coefficient of s is negative ({:.3e})",
            model.e[0]
        ));
    }
    Assessment {
        positive_real: reasons.is_empty(),
        test: "sampled",
        reasons,
        violations,
        min_eigenvalue: min_val,
        min_omega: min_w,
        exact: None,
    }
}

/// The state-space realization `G(s) = C (sI - A)^{-1} B + D` of the model's proper part (the
/// `e s` term is left out: it is purely imaginary on the axis). Each input `j` has a copy of the
/// poles: a real pole `a` is the state `x' = a x + u_j` with output row `r_{ij}`; a pair
/// `a = sigma + j omega`, `conj a` with residues `r`, `conj r` is the real block
/// `[[sigma, omega], [-omega, sigma]]` with input column `[2, 0]` and output row
/// `[Re r_{ij}, Im r_{ij}]`, since `r/(s - a) + conj r/(s - conj a) = 2 Re(r (s - conj a)) / |s - a|^2`
/// for real `s`. The order is `ports * N`.
pub fn state_space(model: &PoleResidue) -> Result<StateSpace, ReductionError> {
    let p = model.ports;
    let n = model.order();
    let ns = n * p;
    let mut a = Mat::<f64>::zeros(ns, ns);
    let mut b = Mat::<f64>::zeros(ns, p);
    let mut c = Mat::<f64>::zeros(p, ns);
    let d = Mat::<f64>::from_fn(p, p, |i, j| model.d[i * p + j]);
    for j in 0..p {
        let base = j * n;
        let mut m = 0;
        while m < n {
            let pole = model.poles[m];
            let k = base + m;
            if pole.im != 0.0 && m + 1 < n {
                a[(k, k)] = pole.re;
                a[(k, k + 1)] = pole.im;
                a[(k + 1, k)] = -pole.im;
                a[(k + 1, k + 1)] = pole.re;
                b[(k, j)] = 2.0;
                for i in 0..p {
                    let r = model.residues[i * p + j][m];
                    c[(i, k)] = r.re;
                    c[(i, k + 1)] = r.im;
                }
                m += 2;
            } else {
                a[(k, k)] = pole.re;
                b[(k, j)] = 1.0;
                for i in 0..p {
                    c[(i, k)] = model.residues[i * p + j][m].re;
                }
                m += 1;
            }
        }
    }
    StateSpace::new(a, b, c, d)
}

/// The Hamiltonian test of an immittance model (see the module documentation): `None` when it
/// does not apply (poles on the axis, a numerical failure), so the caller falls back to sampling.
pub fn hamiltonian_check(model: &PoleResidue, parameter: Parameter) -> Option<Assessment> {
    if !parameter.is_immittance() {
        return None;
    }
    let sys = state_space(model).ok()?;
    let v = state_space_passivity(&sys).ok()?;
    // The Popov function is `G + G^H`, twice the Hermitian part this module reports.
    let violations: Vec<Violation> = v
        .bands
        .iter()
        .map(|b| Violation {
            omega_lo: b.from,
            omega_hi: b.to,
            omega_worst: b.omega,
            worst: b.min_eigenvalue / 2.0,
        })
        .collect();
    let mut reasons: Vec<String> = violations
        .iter()
        .map(|b| {
            format!(
                "the smallest eigenvalue is {:.3e} at w = {:.6e} rad/s (band {:.4e}..{:.4e}, \
                 edges from the Hamiltonian's imaginary eigenvalues)",
                b.worst, b.omega_worst, b.omega_lo, b.omega_hi
            )
        })
        .collect();
    if !v.stable {
        reasons.push("a pole is not in the open left half plane".into());
    }
    if v.feedthrough_min_eigenvalue < 0.0 && violations.iter().all(|b| b.omega_hi.is_finite()) {
        reasons.push(format!(
            "the smallest eigenvalue at infinity is {:.3e}",
            v.feedthrough_min_eigenvalue / 2.0
        ));
    }
    if model.ports == 1 && model.e[0] < 0.0 {
        reasons.push(format!(
            "the coefficient of s is negative ({:.3e})",
            model.e[0]
        ));
    }
    if !v.positive_real && reasons.is_empty() {
        reasons.push(v.why.clone());
    }
    Some(Assessment {
        positive_real: v.positive_real && reasons.is_empty(),
        test: match v.test {
            PassivityTest::PopovPencil => "popov_pencil",
            _ => "hamiltonian",
        },
        reasons,
        violations,
        min_eigenvalue: v.min_eigenvalue / 2.0,
        min_omega: v.omega.is_finite().then_some(v.omega),
        exact: None,
    })
}

/// Assesses the passivity of a fitted model: exact for a one-port immittance of degree at most
/// [`EXACT_MAX_DEGREE`], the Hamiltonian test for a larger or multiport immittance, sampled for
/// scattering parameters (and where the Hamiltonian test does not apply).
pub fn assess(model: &PoleResidue, parameter: Parameter, omega: &[f64]) -> Assessment {
    let small_one_port =
        model.ports == 1 && parameter.is_immittance() && model.order() <= EXACT_MAX_DEGREE;
    if !small_one_port {
        if let Some(a) = hamiltonian_check(model, parameter) {
            return a;
        }
    }
    if parameter == Parameter::S {
        if let Some(a) = super::bounded_real::bounded_real_check(model) {
            return a;
        }
    }
    let mut sampled = sampled_check(model, parameter, omega);
    if small_one_port {
        let f = model.entry_function(0);
        if let Ok(report) = is_positive_real_f64(&f) {
            sampled.test = "exact";
            sampled.positive_real = report.positive_real;
            sampled.reasons = report.reasons.iter().map(|r| r.to_string()).collect();
            sampled.exact = Some(report);
        }
    }
    sampled
}

/// The frequencies of the exact test's negative-real-part witnesses.
fn witness_frequencies(a: &Assessment) -> Vec<f64> {
    a.exact
        .as_ref()
        .map(|r| {
            r.reasons
                .iter()
                .filter_map(|x| match x {
                    FailureReason::NegativeRealPart { omega, .. } => {
                        Some(crate::number::rational_to_f64(omega))
                    }
                    _ => None,
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Real-basis coefficients of the model's entries, `x[i] = [c_1..c_N, d]`.
fn coefficients(model: &PoleResidue) -> Vec<Vec<f64>> {
    let n = model.order();
    model
        .residues
        .iter()
        .zip(&model.d)
        .map(|(r, d)| {
            let mut x = vec![0.0; n + 1];
            let mut m = 0;
            while m < n {
                if model.poles[m].im != 0.0 {
                    x[m] = r[m].re;
                    x[m + 1] = r[m].im;
                    m += 2;
                } else {
                    x[m] = r[m].re;
                    m += 1;
                }
            }
            x[n] = *d;
            x
        })
        .collect()
}

fn apply(model: &mut PoleResidue, dx: &[f64]) {
    let n = model.order();
    let e = n + 1;
    for (i, chunk) in dx.chunks(e).enumerate() {
        let mut m = 0;
        while m < n {
            if model.poles[m].im != 0.0 {
                let r = Complex64::new(chunk[m], chunk[m + 1]);
                model.residues[i][m] += r;
                model.residues[i][m + 1] += r.conj();
                m += 2;
            } else {
                model.residues[i][m] += chunk[m];
                m += 1;
            }
        }
        model.d[i] += chunk[n];
    }
}

/// The real basis `[phi_1..phi_N, 1]` at `s` (`None` = infinity: only the constant).
fn basis_row(model: &PoleResidue, s: Option<Complex64>) -> Vec<Complex64> {
    let n = model.order();
    let mut out = vec![Complex64::new(0.0, 0.0); n + 1];
    if let Some(s) = s {
        let j = Complex64::new(0.0, 1.0);
        let mut m = 0;
        while m < n {
            let a = model.poles[m];
            if a.im != 0.0 {
                let g1 = (s - a).inv();
                let g2 = (s - a.conj()).inv();
                out[m] = g1 + g2;
                out[m + 1] = j * g1 - j * g2;
                m += 2;
            } else {
                out[m] = (s - a).inv();
                m += 1;
            }
        }
    }
    out[n] = Complex64::new(1.0, 0.0);
    out
}

/// Cholesky factor (lower, row-major) of a symmetric positive definite matrix.
fn cholesky(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= l[i * n + k] * l[j * n + k];
            }
            if i == j {
                if s <= 0.0 {
                    return None;
                }
                l[i * n + i] = s.sqrt();
            } else {
                l[i * n + j] = s / l[j * n + j];
            }
        }
    }
    Some(l)
}

fn chol_solve(l: &[f64], n: usize, b: &[f64]) -> Vec<f64> {
    let mut y = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            y[i] -= l[i * n + k] * y[k];
        }
        y[i] /= l[i * n + i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            y[i] -= l[k * n + i] * y[k];
        }
        y[i] /= l[i * n + i];
    }
    y
}

/// Enforces passivity of an immittance model in place (see the module documentation).
/// `omega`, `h` and `weighting` are the data and weights of the fit; `margin` is relative to the
/// largest eigenvalue of the Hermitian part over the data.
#[allow(clippy::needless_range_loop)]
pub fn enforce(
    model: &mut PoleResidue,
    parameter: Parameter,
    omega: &[f64],
    h: &[Vec<Complex64>],
    weighting: &Weighting,
    margin: f64,
) -> (Enforcement, Assessment) {
    let original = model.clone();
    let before = super::errors(&original, omega, h).0;
    let mut notes = Vec::new();
    let p = model.ports;
    let entries = p * p;
    let n = model.order();
    let nv = n + 1;
    // A one-port's s coefficient must not be negative: it cannot be fixed by the residues.
    for i in 0..p {
        let e = &mut model.e[i * p + i];
        if *e < 0.0 {
            notes.push(format!(
                "the negative coefficient of s ({e:.3e}) was set to zero"
            ));
            *e = 0.0;
        }
    }
    // The objective's blocks: Q_i = A_i^T A_i with the fit's weights, per entry.
    let w = super::vf::weights(h, weighting);
    let mut chol: Vec<Vec<f64>> = Vec::with_capacity(entries);
    let rows: Vec<Vec<Complex64>> = omega
        .iter()
        .map(|x| basis_row(model, Some(Complex64::new(0.0, *x))))
        .collect();
    for i in 0..entries {
        let mut q = vec![0.0; nv * nv];
        for (k, row) in rows.iter().enumerate() {
            let wk = w[k][i] * w[k][i];
            for a in 0..nv {
                for b in 0..nv {
                    q[a * nv + b] += wk * (row[a].re * row[b].re + row[a].im * row[b].im);
                }
            }
        }
        let tr: f64 = (0..nv)
            .map(|a| q[a * nv + a])
            .sum::<f64>()
            .max(f64::MIN_POSITIVE);
        for a in 0..nv {
            q[a * nv + a] += 1e-12 * tr / nv as f64;
        }
        let l = cholesky(&q, nv).unwrap_or_else(|| {
            let mut id = vec![0.0; nv * nv];
            for a in 0..nv {
                id[a * nv + a] = 1.0;
            }
            id
        });
        chol.push(l);
    }
    // The scale of the margin: the largest eigenvalue size of the Hermitian part on the data.
    let scale = omega
        .iter()
        .map(|x| {
            let g = passivity_matrix(model, parameter, Some(Complex64::new(0.0, *x)));
            g.iter().map(|z| z.norm()).fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let delta = margin * scale;
    let mut points: Vec<Option<f64>> = Vec::new();
    let mut rounds = 0;
    let mut assessment = assess(model, parameter, omega);
    while !assessment.positive_real && rounds < ENFORCE_MAX_ROUNDS {
        rounds += 1;
        // New constraint points: the worst point of each band, the band edges, the exact
        // witnesses, and infinity.
        for v in &assessment.violations {
            for x in [v.omega_worst, v.omega_lo, v.omega_hi] {
                // A band reaching infinity is constrained at infinity (below).
                if x.is_finite() && !points.contains(&Some(x)) {
                    points.push(Some(x));
                }
            }
        }
        for x in witness_frequencies(&assessment) {
            if !points.contains(&Some(x)) {
                points.push(Some(x));
            }
        }
        if !points.contains(&None) {
            points.push(None);
        }
        // Tighten toward the margin at each point: rows g_j dx >= delta - lambda_j.
        let mut g_rows: Vec<Vec<f64>> = Vec::new();
        let mut rhs: Vec<f64> = Vec::new();
        for &pt in &points {
            let s = pt.map(|x| Complex64::new(0.0, x));
            let gm = passivity_matrix(model, parameter, s);
            let (lam, v) = min_eig_hermitian(&gm, p);
            let basis = basis_row(model, s);
            let mut row = vec![0.0; entries * nv];
            for a in 0..p {
                for b in 0..p {
                    let f = v[a].conj() * v[b];
                    for m in 0..nv {
                        row[(a * p + b) * nv + m] = (f * basis[m]).re;
                    }
                }
            }
            g_rows.push(row);
            rhs.push(delta - lam);
        }
        let dx = solve_qp(&chol, nv, &g_rows, &rhs);
        apply(model, &dx);
        assessment = assess(model, parameter, omega);
    }
    let after = super::errors(model, omega, h).0;
    let mut max_change: f64 = 0.0;
    for (k, x) in omega.iter().enumerate() {
        let s = Complex64::new(0.0, *x);
        let a = original.eval(s);
        let b = model.eval(s);
        let d: f64 = a
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).norm_sqr())
            .sum::<f64>()
            .sqrt();
        let hn: f64 = h[k].iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        if hn > 0.0 {
            max_change = max_change.max(d / hn);
        }
    }
    notes.push(format!("{} constraint points", points.len()));
    let _ = coefficients(model);
    (
        Enforcement {
            passive: assessment.positive_real,
            rounds,
            max_change,
            rms_error_before: before,
            rms_error_after: after,
            added_error: after - before,
            notes,
        },
        assessment,
    )
}

/// Minimizes `sum_i dx_i^T Q_i dx_i` subject to `G dx >= h` through the dual
/// `max_{l >= 0} -1/2 l^T M l + h^T l`, `M = G Q^{-1} G^T`, by projected coordinate descent;
/// `dx = Q^{-1} G^T l`.
fn solve_qp(chol: &[Vec<f64>], nv: usize, g: &[Vec<f64>], h: &[f64]) -> Vec<f64> {
    let m = g.len();
    let nx = chol.len() * nv;
    // Q^{-1} g_j for every constraint.
    let qg: Vec<Vec<f64>> = g
        .iter()
        .map(|row| {
            let mut out = vec![0.0; nx];
            for (i, l) in chol.iter().enumerate() {
                let part = chol_solve(l, nv, &row[i * nv..(i + 1) * nv]);
                out[i * nv..(i + 1) * nv].copy_from_slice(&part);
            }
            out
        })
        .collect();
    let mut mm = vec![0.0; m * m];
    for a in 0..m {
        for b in 0..m {
            mm[a * m + b] = g[a].iter().zip(&qg[b]).map(|(x, y)| x * y).sum();
        }
    }
    let mut lam = vec![0.0; m];
    for _ in 0..20000 {
        let mut moved: f64 = 0.0;
        for j in 0..m {
            let mjj = mm[j * m + j];
            if mjj <= 0.0 {
                continue;
            }
            let grad: f64 = (0..m).map(|k| mm[j * m + k] * lam[k]).sum::<f64>() - h[j];
            let new = (lam[j] - grad / mjj).max(0.0);
            moved = moved.max((new - lam[j]).abs() * mjj.sqrt());
            lam[j] = new;
        }
        let hs = h
            .iter()
            .map(|x| x.abs())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        if moved <= 1e-13 * hs {
            break;
        }
    }
    let mut dx = vec![0.0; nx];
    for (l, q) in lam.iter().zip(&qg) {
        if *l != 0.0 {
            for (d, x) in dx.iter_mut().zip(q) {
                *d += l * x;
            }
        }
    }
    dx
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermitian_minimum_eigenvalue() {
        // [[2, j], [-j, 2]] has eigenvalues 1 and 3.
        let g = vec![
            Complex64::new(2.0, 0.0),
            Complex64::new(0.0, 1.0),
            Complex64::new(0.0, -1.0),
            Complex64::new(2.0, 0.0),
        ];
        let (l, v) = min_eig_hermitian(&g, 2);
        assert!((l - 1.0).abs() < 1e-12);
        // G v = v.
        let gv0 = g[0] * v[0] + g[1] * v[1];
        assert!((gv0 - v[0]).norm() < 1e-10);
    }

    #[test]
    fn enforcement_makes_a_one_port_passive() {
        // Z = 0.01 + 1/(s+1) - 0.3 * 2 s / (s^2 + 0.2 s + 4): Re Z dips below zero near w = 2.
        let poles = [
            Complex64::new(-1.0, 0.0),
            Complex64::new(-0.1, 4.0f64.sqrt() * (1.0 - 0.0025f64).sqrt()),
        ];
        let a = poles[1];
        let model_poles = vec![poles[0], a, a.conj()];
        let r = Complex64::new(-0.3, 0.0);
        let mut model = PoleResidue {
            ports: 1,
            poles: model_poles,
            residues: vec![vec![Complex64::new(1.0, 0.0), r, r.conj()]],
            d: vec![0.01],
            e: vec![0.0],
        };
        let omega = crate::poly::logspace(0.1, 10.0, 100);
        let h: Vec<Vec<Complex64>> = omega
            .iter()
            .map(|w| model.eval(Complex64::new(0.0, *w)))
            .collect();
        let before = assess(&model, Parameter::Z, &omega);
        assert!(!before.positive_real);
        assert_eq!(before.test, "exact");
        let (enf, after) = enforce(
            &mut model,
            Parameter::Z,
            &omega,
            &h,
            &Weighting::Uniform,
            1e-6,
        );
        assert!(enf.passive, "{enf:?} {:?}", after.reasons);
        assert!(after.positive_real);
        assert_eq!(after.test, "exact");
        assert!(enf.added_error > 0.0);
    }
}
