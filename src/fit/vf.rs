//! Relaxed vector fitting with a common pole set (`f64`).
//!
//! Every entry `H_i(s)` of a response is fitted by
//!
//! $$H_i(s) \approx \sum_{n=1}^{N} \frac{r_{i,n}}{s - a_n} + d_i + e_i s$$
//!
//! with poles `a_n` shared by all entries (real, or complex-conjugate pairs). The poles are found
//! by repeated *pole relocation*: with the current poles, the weighted linear least-squares
//! problem
//!
//! $$\Big(\sum_n \frac{r_{i,n}}{s_k - a_n} + d_i + e_i s_k\Big)
//!   - \Big(\sum_n \frac{\tilde r_n}{s_k - a_n} + \tilde d\Big) H_i(s_k) \approx 0$$
//!
//! is solved together with the relaxation `Re sum_k sigma(s_k) = K` that excludes the trivial
//! solution (Gustavsen 2006), and the zeros of `sigma(s) = sum_n r~_n / (s - a_n) + d~` are the
//! new poles: the eigenvalues of `A - b c~^T / d~`, where `(A, b)` is the real form of the pole
//! set (a `2 x 2` block `[[a', a''], [-a'', a']]` with `b = [2, 0]` for a pair `a' +- j a''`).
//! Unstable new poles are reflected into the left half plane (`a -> -conj a`). When `|d~|` is too
//! small the step is repeated with `d~ = 1` fixed (the non-relaxed form). For a multiport the
//! unknowns of each entry are eliminated by a QR factorization of that entry's block, and only the
//! `N + 1` shared unknowns are solved from the stacked triangular factors (the "fast" variant of
//! Deschrijver et al. 2008). Once the poles settle, the residues, `d` and `e` are the weighted
//! least-squares solution with the poles fixed.
//!
//! The basis is real: a real pole contributes `1/(s - a)`; a pair contributes
//! `1/(s - a) + 1/(s - conj a)` and `j/(s - a) - j/(s - conj a)`, whose coefficients are the real
//! and imaginary parts of the residue at `a`. The frequency is scaled by the geometric mean of the
//! band before fitting (so that the columns are of comparable size) and the model is scaled back.
//!
//! Units: `s` in rad/s; the model has the units of the data.
//!
//! # References
//! - B. Gustavsen and A. Semlyen, "Rational approximation of frequency domain responses by vector
//!   fitting", IEEE Trans. Power Delivery 14 (1999), 1052-1061.
//! - B. Gustavsen, "Improving the pole relocating properties of vector fitting", IEEE Trans. Power
//!   Delivery 21 (2006), 1587-1592 (the relaxed form).
//! - D. Deschrijver, M. Mrozowski, T. Dhaene and D. De Zutter, "Macromodeling of multiport systems
//!   using a fast implementation of the vector fitting method", IEEE Microwave and Wireless
//!   Components Letters 18 (2008), 383-385.

use super::lsq::{lstsq, lstsq_multi, Dense};
use crate::poly::{Poly, RationalFunction};
use num_complex::Complex64;

/// The behaviour at `s = infinity` of the fitted entries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Asymptote {
    /// `d = e = 0`.
    StrictlyProper,
    /// `d` fitted, `e = 0`.
    Proper,
    /// `d` and `e` fitted (an impedance with an inductor or inerter at the port).
    Improper,
}

impl Asymptote {
    /// The number of polynomial unknowns per entry.
    pub fn unknowns(self) -> usize {
        match self {
            Asymptote::StrictlyProper => 0,
            Asymptote::Proper => 1,
            Asymptote::Improper => 2,
        }
    }

    /// The name used in JSON and reports (`strictly_proper`, `proper`, `improper`).
    pub fn name(self) -> &'static str {
        match self {
            Asymptote::StrictlyProper => "strictly_proper",
            Asymptote::Proper => "proper",
            Asymptote::Improper => "improper",
        }
    }
}

/// How the poles start.
#[derive(Debug, Clone, PartialEq)]
pub enum StartingPoles {
    /// Complex pairs with imaginary parts spread logarithmically over the band and real parts
    /// 1/100 of them (Gustavsen 1999), with one real pole when the order is odd.
    Complex,
    /// Real poles spread logarithmically over the band.
    Real,
    /// `real` real poles and `pairs` complex pairs (the order is `real + 2 pairs`).
    Mixed {
        /// The number of real poles.
        real: usize,
        /// The number of complex pairs.
        pairs: usize,
    },
    /// Given poles (conjugate pairs are completed).
    Given(Vec<Complex64>),
}

/// The weight of each sample in the least-squares problems.
#[derive(Debug, Clone, PartialEq)]
pub enum Weighting {
    /// Every sample weighs 1 (absolute error).
    Uniform,
    /// `1/|H_i(s_k)|` per entry (relative error).
    InverseMagnitude,
    /// `1/sqrt|H_i(s_k)|` per entry (between the two).
    InverseSqrtMagnitude,
    /// The weights given with the data (one per frequency).
    User(Vec<f64>),
}

/// A pole-residue model with a common pole set.
#[derive(Debug, Clone, PartialEq)]
pub struct PoleResidue {
    /// The number of ports (entries are `ports^2`, row-major).
    pub ports: usize,
    /// The poles; a complex pair is stored as `a` (positive imaginary part) then `conj a`.
    pub poles: Vec<Complex64>,
    /// `residues[i][n]` is the residue of entry `i` at `poles[n]` (conjugate for a pair).
    pub residues: Vec<Vec<Complex64>>,
    /// The constant term of each entry.
    pub d: Vec<f64>,
    /// The coefficient of `s` of each entry.
    pub e: Vec<f64>,
}

impl PoleResidue {
    /// The value of every entry at `s`.
    pub fn eval(&self, s: Complex64) -> Vec<Complex64> {
        let inv: Vec<Complex64> = self.poles.iter().map(|a| (s - a).inv()).collect();
        self.residues
            .iter()
            .enumerate()
            .map(|(i, r)| {
                r.iter().zip(&inv).map(|(r, g)| r * g).sum::<Complex64>()
                    + self.d[i]
                    + self.e[i] * s
            })
            .collect()
    }

    /// Entry `i` as a rational function with real coefficients (monic denominator).
    pub fn entry_function(&self, i: usize) -> RationalFunction<f64> {
        let mut den = Poly::one();
        let mut terms: Vec<(Poly<f64>, Poly<f64>)> = Vec::new();
        let mut n = 0;
        while n < self.poles.len() {
            let a = self.poles[n];
            let r = self.residues[i][n];
            if a.im != 0.0 {
                // r/(s-a) + conj r/(s - conj a) = (2 Re r s - 2 Re(r conj a)) / (s^2 - 2 Re a s + |a|^2).
                let q = Poly::from_descending(vec![1.0, -2.0 * a.re, a.norm_sqr()]);
                let p = Poly::from_descending(vec![2.0 * r.re, -2.0 * (r * a.conj()).re]);
                terms.push((p, q));
                n += 2;
            } else {
                terms.push((
                    Poly::constant(r.re),
                    Poly::from_descending(vec![1.0, -a.re]),
                ));
                n += 1;
            }
        }
        for (_, q) in &terms {
            den = &den * q;
        }
        let mut num = &den * &Poly::from_descending(vec![self.e[i], self.d[i]]);
        for (k, (p, _)) in terms.iter().enumerate() {
            let mut t = p.clone();
            for (j, (_, q)) in terms.iter().enumerate() {
                if j != k {
                    t = &t * q;
                }
            }
            num = &num + &t;
        }
        RationalFunction::new(num, den).expect("the denominator is monic")
    }

    /// The number of poles.
    pub fn order(&self) -> usize {
        self.poles.len()
    }

    fn scaled(&self, w0: f64) -> PoleResidue {
        // The model was fitted in s' = s / w0: a' = a / w0, r' = r / w0, e' = e w0.
        PoleResidue {
            ports: self.ports,
            poles: self.poles.iter().map(|a| a * w0).collect(),
            residues: self
                .residues
                .iter()
                .map(|r| r.iter().map(|r| r * w0).collect())
                .collect(),
            d: self.d.clone(),
            e: self.e.iter().map(|e| e / w0).collect(),
        }
    }
}

/// The result of one fit at a given order.
#[derive(Debug, Clone)]
pub struct VfResult {
    /// The model.
    pub model: PoleResidue,
    /// Pole-relocation iterations run.
    pub iterations: usize,
    /// Whether the relocation stopped by itself: the poles settled (relative change below the
    /// tolerance) or the fit error stagnated (see [`STAGNATION`]).
    pub converged: bool,
    /// The largest relative pole change in the last iteration.
    pub last_pole_change: f64,
}

/// Why a fit could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum VfError {
    /// The least-squares problem has more unknowns than equations.
    TooFewPoints {
        /// The frequencies given.
        points: usize,
        /// The real unknowns of the pole identification (per entry).
        unknowns: usize,
    },
    /// An eigenvalue problem failed.
    Eigenvalues,
    /// The starting pole list is unusable.
    BadStart(String),
}

/// Real basis values at one frequency: `cols[n]` for the real-basis column `n`.
fn basis(poles: &[Complex64], s: Complex64, out: &mut [Complex64]) {
    let mut n = 0;
    let j = Complex64::new(0.0, 1.0);
    while n < poles.len() {
        let a = poles[n];
        if a.im != 0.0 {
            let g1 = (s - a).inv();
            let g2 = (s - a.conj()).inv();
            out[n] = g1 + g2;
            out[n + 1] = j * g1 - j * g2;
            n += 2;
        } else {
            out[n] = (s - a).inv();
            n += 1;
        }
    }
}

/// Puts a pole list in canonical order: real poles and pairs, a pair as `a, conj a` with
/// `Im a > 0`, flipping unstable poles when asked.
fn canonical(poles: &[Complex64], flip: bool) -> Vec<Complex64> {
    let mut out = Vec::with_capacity(poles.len());
    let scale = poles
        .iter()
        .map(|p| p.norm())
        .fold(0.0, f64::max)
        .max(1e-300);
    let mut uppers: Vec<Complex64> = Vec::new();
    let mut reals: Vec<f64> = Vec::new();
    for &p in poles {
        let mut p = p;
        if flip && p.re > 0.0 {
            p.re = -p.re;
        }
        if p.im.abs() <= 1e-12 * scale.max(p.norm()) {
            reals.push(p.re);
        } else if p.im > 0.0 {
            uppers.push(p);
        }
    }
    // Pairs of conjugates are counted once (the upper member); an eigenvalue solver returns both.
    while reals.len() + 2 * uppers.len() > poles.len() {
        let u = uppers.pop().expect("more pairs than poles");
        reals.push(u.re);
    }
    let missing = poles.len() - reals.len() - 2 * uppers.len();
    // Any imbalance (an unmatched complex value) becomes real poles.
    for _ in 0..missing {
        reals.push(-scale * 1e-3);
    }
    reals.sort_by(|a, b| b.partial_cmp(a).unwrap_or(std::cmp::Ordering::Equal));
    for r in reals {
        // A pole exactly at zero would make a basis function singular at s = 0 only; keep it
        // slightly stable when flipping.
        out.push(Complex64::new(r, 0.0));
    }
    uppers.sort_by(|a, b| a.im.partial_cmp(&b.im).unwrap_or(std::cmp::Ordering::Equal));
    for u in uppers {
        out.push(u);
        out.push(u.conj());
    }
    out
}

/// The starting poles for `order` poles over the normalized band `[lo, hi]`.
pub(crate) fn starting_poles(
    start: &StartingPoles,
    order: usize,
    lo: f64,
    hi: f64,
) -> Result<Vec<Complex64>, VfError> {
    let spread = |n: usize| -> Vec<f64> {
        if n == 0 {
            return Vec::new();
        }
        if n == 1 {
            return vec![(lo * hi).sqrt()];
        }
        crate::poly::logspace(lo, hi, n)
    };
    let (real, pairs) = match start {
        StartingPoles::Complex => (order % 2, order / 2),
        StartingPoles::Real => (order, 0),
        StartingPoles::Mixed { real, pairs } => (*real, *pairs),
        StartingPoles::Given(p) => {
            let c = canonical(p, true);
            if c.is_empty() {
                return Err(VfError::BadStart("no starting poles".into()));
            }
            return Ok(c);
        }
    };
    let mut out = Vec::new();
    // Real poles and pairs share the band: the pairs' imaginary parts and the real poles'
    // magnitudes are interleaved over it.
    for w in spread(real) {
        out.push(Complex64::new(-w, 0.0));
    }
    for w in spread(pairs) {
        out.push(Complex64::new(-w / 100.0, w));
        out.push(Complex64::new(-w / 100.0, -w));
    }
    Ok(canonical(&out, true))
}

/// The weights `w[k][i]` of every sample.
pub(crate) fn weights(h: &[Vec<Complex64>], weighting: &Weighting) -> Vec<Vec<f64>> {
    let floor = |x: f64, scale: f64| x.max(1e-12 * scale).max(f64::MIN_POSITIVE);
    let scale = h
        .iter()
        .flat_map(|r| r.iter().map(|z| z.norm()))
        .fold(0.0, f64::max);
    h.iter()
        .enumerate()
        .map(|(k, row)| {
            row.iter()
                .map(|z| match weighting {
                    Weighting::Uniform => 1.0,
                    Weighting::InverseMagnitude => 1.0 / floor(z.norm(), scale),
                    Weighting::InverseSqrtMagnitude => 1.0 / floor(z.norm(), scale).sqrt(),
                    Weighting::User(w) => w.get(k).copied().unwrap_or(1.0),
                })
                .collect()
        })
        .collect()
}

/// One pole relocation; returns the new (stable, canonical) poles.
fn relocate(
    s: &[Complex64],
    h: &[Vec<Complex64>],
    w: &[Vec<f64>],
    poles: &[Complex64],
    asym: Asymptote,
) -> Result<Vec<Complex64>, VfError> {
    let k = s.len();
    let n = poles.len();
    let entries = h[0].len();
    let nd = asym.unknowns();
    let ncx = n + nd;
    let ncs = n + 1;
    let mut phi = vec![Complex64::new(0.0, 0.0); k * n];
    for (kk, &sk) in s.iter().enumerate() {
        basis(poles, sk, &mut phi[kk * n..(kk + 1) * n]);
    }
    let rows = 2 * k;
    // Scale of the relaxation row (vectfit3): the weighted data norm over the sample count.
    let mut data_norm = 0.0;
    for (kk, row) in h.iter().enumerate() {
        for (i, z) in row.iter().enumerate() {
            data_norm += (w[kk][i] * z.norm()).powi(2);
        }
    }
    let relax_scale = data_norm.sqrt() / k as f64;
    let solve = |relaxed: bool| -> Vec<f64> {
        // Unknowns of the sigma part: relaxed c~ (n) and d~, or c~ alone with d~ = 1.
        let nsig = if relaxed { ncs } else { n };
        let mut stacked = Dense::zeros(entries * nsig + usize::from(relaxed), nsig);
        let mut rhs = vec![0.0; stacked.rows];
        for i in 0..entries {
            let mut a = Dense::zeros(rows, ncx + nsig + 1);
            for kk in 0..k {
                let wk = w[kk][i];
                let hk = h[kk][i];
                let mut put = |col: usize, z: Complex64| {
                    a.set(2 * kk, col, z.re);
                    a.set(2 * kk + 1, col, z.im);
                };
                for m in 0..n {
                    put(m, phi[kk * n + m] * wk);
                }
                if nd >= 1 {
                    put(n, Complex64::new(wk, 0.0));
                }
                if nd >= 2 {
                    put(n + 1, s[kk] * wk);
                }
                for m in 0..n {
                    put(ncx + m, -hk * phi[kk * n + m] * wk);
                }
                if relaxed {
                    put(ncx + n, -hk * wk);
                } else {
                    put(ncx + nsig, hk * wk);
                }
            }
            // Scale the entry's own columns (not the shared ones, whose scale must be common).
            for j in 0..ncx {
                let c = a.col_mut(j);
                let norm = c.iter().map(|x| x * x).sum::<f64>().sqrt();
                if norm > 0.0 {
                    for x in c.iter_mut() {
                        *x /= norm;
                    }
                }
            }
            a.householder(ncx + nsig);
            for r in 0..nsig {
                for c in 0..nsig {
                    stacked.set(i * nsig + r, c, a.at(ncx + r, ncx + c));
                }
                rhs[i * nsig + r] = a.at(ncx + r, ncx + nsig);
            }
        }
        if relaxed {
            let last = stacked.rows - 1;
            for m in 0..n {
                let sum: f64 = (0..k).map(|kk| phi[kk * n + m].re).sum();
                stacked.set(last, m, relax_scale * sum);
            }
            stacked.set(last, n, relax_scale * k as f64);
            rhs[last] = relax_scale * k as f64;
        }
        lstsq(&stacked, &rhs)
    };
    let mut y = solve(true);
    let dt = y[n];
    if !dt.is_finite() || dt.abs() <= 1e-8 || dt.abs() > 1e8 {
        let mut c = solve(false);
        c.push(1.0);
        y = c;
    }
    let dt = y[n];
    // Zeros of sigma: eig(A - b c~^T / d~) in real form.
    let mut m = faer::Mat::<f64>::zeros(n, n);
    let mut bvec = vec![0.0; n];
    let mut idx = 0;
    while idx < n {
        let a = poles[idx];
        if a.im != 0.0 {
            m[(idx, idx)] = a.re;
            m[(idx, idx + 1)] = a.im;
            m[(idx + 1, idx)] = -a.im;
            m[(idx + 1, idx + 1)] = a.re;
            bvec[idx] = 2.0;
            idx += 2;
        } else {
            m[(idx, idx)] = a.re;
            bvec[idx] = 1.0;
            idx += 1;
        }
    }
    for r in 0..n {
        for c in 0..n {
            m[(r, c)] -= bvec[r] * y[c] / dt;
        }
    }
    let ev = m.eigenvalues().map_err(|_| VfError::Eigenvalues)?;
    let ev: Vec<Complex64> = ev.iter().map(|z| Complex64::new(z.re, z.im)).collect();
    if ev.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(VfError::Eigenvalues);
    }
    Ok(canonical(&ev, true))
}

/// The residues, `d` and `e` with the poles fixed.
#[allow(clippy::needless_range_loop)]
fn residues(
    s: &[Complex64],
    h: &[Vec<Complex64>],
    w: &[Vec<f64>],
    poles: &[Complex64],
    asym: Asymptote,
    ports: usize,
) -> PoleResidue {
    let k = s.len();
    let n = poles.len();
    let entries = h[0].len();
    let nd = asym.unknowns();
    let mut phi = vec![Complex64::new(0.0, 0.0); n];
    let uniform_rows = w.iter().all(|r| r.iter().all(|x| *x == r[0]));
    let build = |i: usize| -> (Dense, Vec<f64>) {
        let mut a = Dense::zeros(2 * k, n + nd);
        let mut b = vec![0.0; 2 * k];
        let mut phi = vec![Complex64::new(0.0, 0.0); n];
        for kk in 0..k {
            basis(poles, s[kk], &mut phi);
            let wk = w[kk][i];
            let mut put = |col: usize, z: Complex64| {
                a.set(2 * kk, col, z.re);
                a.set(2 * kk + 1, col, z.im);
            };
            for m in 0..n {
                put(m, phi[m] * wk);
            }
            if nd >= 1 {
                put(n, Complex64::new(wk, 0.0));
            }
            if nd >= 2 {
                put(n + 1, s[kk] * wk);
            }
            let z = h[kk][i] * wk;
            b[2 * kk] = z.re;
            b[2 * kk + 1] = z.im;
        }
        (a, b)
    };
    let solutions: Vec<Vec<f64>> = if uniform_rows && entries > 1 {
        // One factorization serves every entry when the weights do not depend on it.
        let (a, _) = build(0);
        let bs: Vec<Vec<f64>> = (0..entries)
            .map(|i| {
                let mut b = vec![0.0; 2 * k];
                for kk in 0..k {
                    let z = h[kk][i] * w[kk][i];
                    b[2 * kk] = z.re;
                    b[2 * kk + 1] = z.im;
                }
                b
            })
            .collect();
        lstsq_multi(&a, &bs)
    } else {
        (0..entries)
            .map(|i| {
                let (a, b) = build(i);
                lstsq(&a, &b)
            })
            .collect()
    };
    let _ = &mut phi;
    let mut model = PoleResidue {
        ports,
        poles: poles.to_vec(),
        residues: Vec::with_capacity(entries),
        d: Vec::with_capacity(entries),
        e: Vec::with_capacity(entries),
    };
    for x in solutions {
        let mut r = vec![Complex64::new(0.0, 0.0); n];
        let mut m = 0;
        while m < n {
            if poles[m].im != 0.0 {
                r[m] = Complex64::new(x[m], x[m + 1]);
                r[m + 1] = r[m].conj();
                m += 2;
            } else {
                r[m] = Complex64::new(x[m], 0.0);
                m += 1;
            }
        }
        model.residues.push(r);
        model.d.push(if nd >= 1 { x[n] } else { 0.0 });
        model.e.push(if nd >= 2 { x[n + 1] } else { 0.0 });
    }
    model
}

/// The relative improvement of the weighted residual below which an iteration counts as no
/// progress: after [`STAGNATION_ITERATIONS`] such iterations in a row the relocation stops with
/// the best model seen. Poles that never settle to the pole tolerance (a double pole split in
/// two, noise fitted by the last poles) then stop in a few iterations instead of the limit.
pub const STAGNATION: f64 = 1e-3;

/// See [`STAGNATION`].
pub const STAGNATION_ITERATIONS: usize = 3;

/// The weighted least-squares residual `sum_k sum_i (w_ki |H_fit,i(s_k) - H_ki|)^2` of a model on
/// the (scaled) samples.
fn weighted_residual(
    model: &PoleResidue,
    s: &[Complex64],
    h: &[Vec<Complex64>],
    w: &[Vec<f64>],
) -> f64 {
    let mut sum = 0.0;
    for ((sk, row), wk) in s.iter().zip(h).zip(w) {
        let m = model.eval(*sk);
        for ((a, b), wi) in m.iter().zip(row).zip(wk) {
            sum += (wi * (a - b).norm()).powi(2);
        }
    }
    sum
}

/// The unknowns of the pole identification of one entry at `order` poles.
pub fn unknowns(order: usize, asym: Asymptote) -> usize {
    2 * order + asym.unknowns() + 1
}

/// Fits `order` poles to the samples `h[k]` (row-major entries) at `omega[k]` (rad/s).
///
/// `max_iterations` bounds the pole relocations; the fit stops earlier once the largest relative
/// pole change falls below `pole_tolerance`, or once the weighted residual has stagnated (see
/// [`STAGNATION`]; the best model seen is returned).
#[allow(clippy::too_many_arguments)]
pub fn vector_fit(
    omega: &[f64],
    h: &[Vec<Complex64>],
    ports: usize,
    order: usize,
    start: &StartingPoles,
    weighting: &Weighting,
    asym: Asymptote,
    max_iterations: usize,
    pole_tolerance: f64,
) -> Result<VfResult, VfError> {
    let k = omega.len();
    let need = unknowns(order, asym);
    if 2 * k < need || k == 0 {
        return Err(VfError::TooFewPoints {
            points: k,
            unknowns: need,
        });
    }
    // A DC sample (w = 0) does not set the band: the scale and the starting poles come from the
    // positive frequencies.
    let hi = omega[k - 1];
    let lo = omega.iter().copied().find(|w| *w > 0.0).unwrap_or(hi);
    let w0 = if lo > 0.0 { (lo * hi).sqrt() } else { 1.0 };
    let (lo, hi) = if lo > 0.0 { (lo, hi) } else { (0.1, 10.0) };
    let s: Vec<Complex64> = omega.iter().map(|w| Complex64::new(0.0, w / w0)).collect();
    let start = match start {
        StartingPoles::Given(p) => StartingPoles::Given(p.iter().map(|a| a / w0).collect()),
        other => other.clone(),
    };
    let mut poles = starting_poles(&start, order, lo / w0, hi / w0)?;
    let w = weights(h, weighting);
    let mut iterations = 0;
    let mut change = f64::INFINITY;
    // The best model so far by its weighted residual, and the iterations since it last improved
    // by more than `STAGNATION`.
    let mut best: Option<(f64, PoleResidue)> = None;
    let mut stale = 0;
    let mut stagnated = false;
    while iterations < max_iterations {
        let next = relocate(&s, h, &w, &poles, asym)?;
        iterations += 1;
        change = pole_change(&poles, &next);
        poles = next;
        if change < pole_tolerance {
            break;
        }
        let model = residues(&s, h, &w, &poles, asym, ports);
        let r = weighted_residual(&model, &s, h, &w);
        match &best {
            Some((b, _)) if r.is_nan() || r >= *b * (1.0 - STAGNATION) => {
                stale += 1;
                if r < *b {
                    best = Some((r, model));
                }
            }
            _ => {
                stale = 0;
                best = Some((r, model));
            }
        }
        if stale >= STAGNATION_ITERATIONS {
            stagnated = true;
            break;
        }
    }
    let settled = change < pole_tolerance;
    let model = match best {
        Some((_, m)) if !settled => m,
        _ => residues(&s, h, &w, &poles, asym, ports),
    }
    .scaled(w0);
    Ok(VfResult {
        model,
        iterations,
        converged: settled || stagnated,
        last_pole_change: change,
    })
}

/// The largest relative change between two canonical pole lists (infinite when their structure
/// differs).
fn pole_change(a: &[Complex64], b: &[Complex64]) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    let mut used = vec![false; b.len()];
    let mut worst: f64 = 0.0;
    for p in a {
        let mut best = (f64::INFINITY, usize::MAX);
        for (j, q) in b.iter().enumerate() {
            if !used[j] {
                let d = (p - q).norm() / p.norm().max(q.norm()).max(1e-300);
                if d < best.0 {
                    best = (d, j);
                }
            }
        }
        if best.1 == usize::MAX {
            return f64::INFINITY;
        }
        used[best.1] = true;
        worst = worst.max(best.0);
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(f: impl Fn(Complex64) -> Complex64, omega: &[f64]) -> Vec<Vec<Complex64>> {
        omega
            .iter()
            .map(|w| vec![f(Complex64::new(0.0, *w))])
            .collect()
    }

    #[test]
    fn double_poles_stop_on_stagnation_with_the_best_model() {
        // H(s) = 1/((s + 0.6)^2 (s + 0.8)^2) + 0.1: the double poles split and never settle to
        // 1e-12, so the relocation stops on stagnation long before the limit of 200.
        let f = |s: Complex64| ((s + 0.6) * (s + 0.6) * (s + 0.8) * (s + 0.8)).inv() + 0.1;
        let omega = crate::poly::logspace(0.01, 100.0, 200);
        let h = sample(f, &omega);
        let run = |limit| {
            vector_fit(
                &omega,
                &h,
                1,
                4,
                &StartingPoles::Real,
                &Weighting::Uniform,
                Asymptote::Proper,
                limit,
                1e-12,
            )
            .unwrap()
        };
        let fit = run(200);
        assert!(
            fit.converged && fit.iterations < 30,
            "{} iterations",
            fit.iterations
        );
        let err = |m: &PoleResidue| {
            omega
                .iter()
                .map(|w| (m.eval(Complex64::new(0.0, *w))[0] - f(Complex64::new(0.0, *w))).norm())
                .fold(0.0, f64::max)
        };
        assert!(err(&fit.model) < 1e-9, "{}", err(&fit.model));
    }

    #[test]
    fn recovers_the_poles_of_a_rational_function() {
        // H(s) = 2/(s+1) + (3+4j)/(s+5-20j) + conj + 0.5
        let a = Complex64::new(-5.0, 20.0);
        let r = Complex64::new(3.0, 4.0);
        let f = |s: Complex64| {
            2.0 / (s + 1.0) + r / (s - a) + r.conj() / (s - a.conj()) + Complex64::new(0.5, 0.0)
        };
        let omega = crate::poly::logspace(0.01, 1000.0, 200);
        let h = sample(f, &omega);
        let fit = vector_fit(
            &omega,
            &h,
            1,
            3,
            &StartingPoles::Complex,
            &Weighting::Uniform,
            Asymptote::Proper,
            30,
            1e-12,
        )
        .unwrap();
        let p = &fit.model.poles;
        assert_eq!(p.len(), 3);
        assert!((p[0] - Complex64::new(-1.0, 0.0)).norm() < 1e-9, "{p:?}");
        assert!((p[1] - a).norm() / a.norm() < 1e-9, "{p:?}");
        assert!((fit.model.d[0] - 0.5).abs() < 1e-9);
        assert!((fit.model.residues[0][1] - r).norm() < 1e-8);
        let rf = fit.model.entry_function(0);
        for w in [0.1, 3.0, 77.0] {
            let s = Complex64::new(0.0, w);
            assert!((rf.eval_complex(s) - f(s)).norm() < 1e-9 * f(s).norm());
        }
    }

    #[test]
    fn too_few_points() {
        let omega = [1.0, 2.0];
        let h = sample(|s| 1.0 / (s + 1.0), &omega);
        let e = vector_fit(
            &omega,
            &h,
            1,
            4,
            &StartingPoles::Complex,
            &Weighting::Uniform,
            Asymptote::Proper,
            10,
            1e-10,
        )
        .unwrap_err();
        assert_eq!(
            e,
            VfError::TooFewPoints {
                points: 2,
                unknowns: 10
            }
        );
    }
}
