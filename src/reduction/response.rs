//! Frequency responses at `O(n^2)` a point on the real Schur form (`f64`).
//!
//! With `A = Q T Q^T` ([`super::schur`]), `T` upper quasi-triangular,
//!
//! $$G(j\omega) = (C Q) (j\omega I - T)^{-1} (Q^T B) + D,$$
//!
//! and `(j omega I - T) x = b` is solved by back substitution over the 1x1 and 2x2 diagonal
//! blocks of `T`: about `n^2` real-times-complex multiply-adds per input column instead of the
//! `8 n^3 / 3` of a dense complex LU. The form is computed once per system (the balanced
//! truncation already has it), so the level-set iteration of [`super::hinf`], the frequency
//! sweeps and the band search of [`super::passivity`] evaluate thousands of frequencies for the
//! price of a few dense factorizations. This is the Hessenberg approach of Laub (1981) with the
//! Schur form, which is Hessenberg, as the Hessenberg form.
//!
//! A [`SchurResponse`] holds one system; an error system `G_1 - G_2` is evaluated as the
//! difference of two of them ([`ResponseSum`]), so that the Schur form of the full-order part
//! is never recomputed for the error system of order `n + r`.
//!
//! **Refined evaluation** ([`ResponseSum::eval_refined`]). An error system subtracts two
//! responses of similar size (`|G| / |G - G_r|` reaches 5e4 on a random system of order 400),
//! so the `eps cond(A) |G|` error of a double-precision solve becomes a relative error of
//! `eps cond(A) |G| / |G - G_r|` in the difference (1e-7 there). At one frequency (the peak
//! found by [`super::hinf`]) each column `x` of `(sI - A)^{-1} B` is therefore refined by mixed
//! precision iterative refinement on the *original* `A`:
//!
//! $$r_k = B_{:,j} - (sI - A) x_k, \quad (sI - A) d_k = r_k, \quad x_{k+1} = x_k + d_k,$$
//!
//! where the residual is computed with compensated (double-double) dot products (Ogita, Rump
//! and Oishi), `x` is kept as an unevaluated sum of two doubles, and the correction `d_k`
//! comes from the Schur-form solve `Q (sI - T)^{-1} Q^T r_k` (the inexact inner solver, `O(n^2)`
//! a step). The outputs `C x + D` and the signed sum over the parts are accumulated in
//! double-double too, and only the difference is rounded to `f64`. While
//! `eps cond(sI - A) < 1` each step gains a factor `eps cond` in accuracy, so two or three steps
//! give `x` to well beyond double precision and the difference to about `eps` relative.
//! The exact products of the residuals come from Dekker's TwoProduct (Veltkamp splitting); it
//! overflows for entries above about `1e300`, and a non-finite refined value is never returned
//! ([`super::hinf`] keeps the double-precision one then).
//!
//! # References
//! - A. J. Laub, "Efficient multivariable frequency response computations", IEEE TAC 26 (1981).
//! - T. Ogita, S. M. Rump, S. Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26
//!   (2005).
//! - N. J. Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., SIAM (2002),
//!   chapter 12 (iterative refinement).

use super::schur::{blocks_of, real_schur, RealSchur};
use super::state_space::StateSpace;
use super::ReductionError;
use faer::{c64, Mat};

/// One system in Schur coordinates, ready for fast frequency evaluation.
#[derive(Debug, Clone)]
pub struct SchurResponse {
    n: usize,
    m: usize,
    p: usize,
    /// `T`, row-major.
    t: Vec<f64>,
    /// The diagonal blocks of `T` as `(start, size)`.
    blocks: Vec<(usize, usize)>,
    /// `Q^T B`, one input column after the other (column-major).
    b: Vec<f64>,
    /// `C Q`, row-major.
    c: Vec<f64>,
    /// `D`, row-major.
    d: Vec<f64>,
    /// The eigenvalues `(re, im)` of `A`, from the diagonal blocks of `T`.
    poles: Vec<(f64, f64)>,
    /// The original `A`, row-major (the residuals of the refined evaluation use it).
    a0: Vec<f64>,
    /// `Q`, row-major.
    q: Vec<f64>,
    /// The original `B`, one input column after the other.
    b0: Vec<f64>,
    /// The original `C`, row-major.
    c0: Vec<f64>,
}

/// `a + b = s + e` exactly (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's splitting of `a` into two halves of 26 bits, `a = hi + lo` exactly.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a b = p + e` exactly (Dekker's TwoProduct; plain multiplications and additions, so it is
/// inlined and vectorized where `f64::mul_add` would be a library call without a compile-time
/// FMA target feature).
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// A compensated accumulator (Ogita-Rump-Oishi `Dot2`): the sum of the terms added is
/// `s + c` with an error of about `eps^2` times the sum of their moduli.
#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    s: f64,
    c: f64,
}

impl Acc {
    /// Adds `x`.
    fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.s, x);
        self.s = s;
        self.c += e;
    }

    /// Adds the exact product `a b` (its rounding error by Dekker's TwoProduct).
    fn add_prod(&mut self, a: f64, b: f64) {
        let (p, ep) = two_prod(a, b);
        let (s, e) = two_sum(self.s, p);
        self.s = s;
        self.c += e + ep;
    }

    /// Adds another accumulator's value.
    fn add_acc(&mut self, o: &Acc) {
        self.add(o.s);
        self.c += o.c;
    }

    /// The value rounded to `f64`.
    fn value(&self) -> f64 {
        self.s + self.c
    }
}

impl SchurResponse {
    /// Builds the evaluator from a system and the real Schur form of its `A`.
    pub fn from_schur(sys: &StateSpace, schur: &RealSchur) -> Self {
        let (n, m, p) = (sys.order(), sys.inputs(), sys.outputs());
        let qb = schur.qt_mul(&sys.B);
        let cq = schur.mul_q(&sys.C);
        let q = schur.q();
        Self {
            n,
            m,
            p,
            t: (0..n * n).map(|k| schur.T[(k / n, k % n)]).collect(),
            blocks: blocks_of(&schur.T),
            b: (0..n * m).map(|k| qb[(k % n, k / n)]).collect(),
            c: (0..p * n).map(|k| cq[(k / n, k % n)]).collect(),
            d: (0..p * m).map(|k| sys.D[(k / m, k % m)]).collect(),
            poles: schur.eigenvalues(),
            a0: (0..n * n).map(|k| sys.A[(k / n, k % n)]).collect(),
            q: (0..n * n).map(|k| q[(k / n, k % n)]).collect(),
            b0: (0..n * m).map(|k| sys.B[(k % n, k / n)]).collect(),
            c0: (0..p * n).map(|k| sys.C[(k / n, k % n)]).collect(),
        }
    }

    /// Computes the Schur form of `A` and builds the evaluator.
    pub fn new(sys: &StateSpace) -> Result<Self, ReductionError> {
        Ok(Self::from_schur(sys, &real_schur(&sys.A)?))
    }

    /// The number of states.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The poles `(re, im)`.
    pub fn poles(&self) -> &[(f64, f64)] {
        &self.poles
    }

    /// Solves `(s I - T) x = b` in place (`x` holds `b` on entry), by block back substitution.
    fn solve_in_place(&self, s: c64, x: &mut [c64]) {
        let n = self.n;
        let t = &self.t;
        for &(k, size) in self.blocks.iter().rev() {
            let hi = k + size;
            // Subtract the contribution of the solved unknowns: r_i = b_i + sum_{j >= hi} T_ij x_j
            // (the sign: (sI - T) x = b means s x_i - sum_j T_ij x_j = b_i).
            for i in k..hi {
                let row = &t[i * n + hi..i * n + n];
                let mut acc_re = 0.0;
                let mut acc_im = 0.0;
                for (tij, xj) in row.iter().zip(&x[hi..n]) {
                    acc_re += tij * xj.re;
                    acc_im += tij * xj.im;
                }
                x[i] += c64::new(acc_re, acc_im);
            }
            if size == 1 {
                x[k] /= s - t[k * n + k];
            } else {
                // [[s - a, -b], [-c, s - d]] [x0; x1] = [r0; r1] by Cramer's rule.
                let (a, b) = (t[k * n + k], t[k * n + k + 1]);
                let (c, d) = (t[(k + 1) * n + k], t[(k + 1) * n + k + 1]);
                let m00 = s - a;
                let m11 = s - d;
                let det = m00 * m11 - b * c;
                let (r0, r1) = (x[k], x[k + 1]);
                x[k] = (m11 * r0 + r1 * b) / det;
                x[k + 1] = (m00 * r1 + r0 * c) / det;
            }
        }
    }

    /// Solves `(sI - A) x = r` through the Schur form: `x = Q (sI - T)^{-1} Q^T r`.
    fn solve_original(&self, s: c64, r: &[c64], tmp: &mut Vec<c64>, x: &mut [c64]) {
        let n = self.n;
        tmp.clear();
        // Q^T r: column i of Q is the row i of Q^T.
        tmp.extend((0..n).map(|i| {
            let (mut re, mut im) = (0.0, 0.0);
            for (k, rk) in r.iter().enumerate() {
                let qki = self.q[k * n + i];
                re += qki * rk.re;
                im += qki * rk.im;
            }
            c64::new(re, im)
        }));
        self.solve_in_place(s, tmp);
        for (i, xi) in x.iter_mut().enumerate() {
            let row = &self.q[i * n..(i + 1) * n];
            let (mut re, mut im) = (0.0, 0.0);
            for (qik, yk) in row.iter().zip(tmp.iter()) {
                re += qik * yk.re;
                im += qik * yk.im;
            }
            *xi = c64::new(re, im);
        }
    }

    /// Adds `sign * G(s)` (with `D`) to `out` (p x m, row-major, real and imaginary parts as
    /// compensated accumulators), each column of `(sI - A)^{-1} B` refined by at most `steps`
    /// steps of iterative refinement with compensated residuals on the original `A` (module
    /// documentation).
    fn add_refined(&self, s: c64, sign: f64, steps: usize, out: &mut [(Acc, Acc)]) {
        let (n, m, p) = (self.n, self.m, self.p);
        for (o, d) in out.iter_mut().zip(&self.d) {
            o.0.add(sign * d);
        }
        if n == 0 {
            return;
        }
        let zero = c64::new(0.0, 0.0);
        let (mut xh, mut xl) = (vec![zero; n], vec![zero; n]);
        let (mut r, mut dx, mut tmp) = (vec![zero; n], vec![zero; n], Vec::with_capacity(n));
        for j in 0..m {
            let bj = &self.b0[j * n..(j + 1) * n];
            for (ri, bi) in r.iter_mut().zip(bj) {
                *ri = c64::new(*bi, 0.0);
            }
            self.solve_original(s, &r, &mut tmp, &mut xh);
            xl.iter_mut().for_each(|x| *x = zero);
            for _ in 0..steps {
                // r = b - (sI - A)(xh + xl): the xh part compensated, the small xl part plain.
                for i in 0..n {
                    let row = &self.a0[i * n..(i + 1) * n];
                    let (mut re, mut im) = (Acc::default(), Acc::default());
                    re.add(bj[i]);
                    re.add_prod(-s.re, xh[i].re);
                    re.add_prod(s.im, xh[i].im);
                    im.add_prod(-s.re, xh[i].im);
                    im.add_prod(-s.im, xh[i].re);
                    for (aik, xk) in row.iter().zip(&xh) {
                        re.add_prod(*aik, xk.re);
                        im.add_prod(*aik, xk.im);
                    }
                    let (mut lre, mut lim) = (0.0, 0.0);
                    for (aik, xk) in row.iter().zip(&xl) {
                        lre += aik * xk.re;
                        lim += aik * xk.im;
                    }
                    let sxl = s * xl[i];
                    re.add(lre - sxl.re);
                    im.add(lim - sxl.im);
                    r[i] = c64::new(re.value(), im.value());
                }
                self.solve_original(s, &r, &mut tmp, &mut dx);
                let (mut dmax, mut xmax) = (0.0f64, 0.0f64);
                for ((h, l), d) in xh.iter_mut().zip(xl.iter_mut()).zip(&dx) {
                    let (hre, lre) = two_sum(h.re, d.re);
                    let (hre, lre) = two_sum(hre, lre + l.re);
                    let (him, lim) = two_sum(h.im, d.im);
                    let (him, lim) = two_sum(him, lim + l.im);
                    *h = c64::new(hre, him);
                    *l = c64::new(lre, lim);
                    dmax = dmax.max(d.norm());
                    xmax = xmax.max(h.norm());
                }
                if dmax <= 1e-30 * xmax || !dmax.is_finite() {
                    // Converged to double-double accuracy (or the correction is not finite).
                    break;
                }
            }
            for i in 0..p {
                let row = &self.c0[i * n..(i + 1) * n];
                let (mut re, mut im) = (Acc::default(), Acc::default());
                for ((ck, h), l) in row.iter().zip(&xh).zip(&xl) {
                    re.add_prod(*ck, h.re);
                    re.add_prod(*ck, l.re);
                    im.add_prod(*ck, h.im);
                    im.add_prod(*ck, l.im);
                }
                if sign < 0.0 {
                    re = Acc { s: -re.s, c: -re.c };
                    im = Acc { s: -im.s, c: -im.c };
                }
                out[i * m + j].0.add_acc(&re);
                out[i * m + j].1.add_acc(&im);
            }
        }
    }

    /// Adds `sign * G(s)` (without `D`) to `out` (p x m, row-major), using `work` (length n).
    fn add_strictly_proper(&self, s: c64, sign: f64, out: &mut [c64], work: &mut Vec<c64>) {
        let (n, m, p) = (self.n, self.m, self.p);
        work.resize(n, c64::new(0.0, 0.0));
        for j in 0..m {
            for (w, b) in work.iter_mut().zip(&self.b[j * n..(j + 1) * n]) {
                *w = c64::new(*b, 0.0);
            }
            self.solve_in_place(s, work);
            for i in 0..p {
                let row = &self.c[i * n..(i + 1) * n];
                let mut acc = c64::new(0.0, 0.0);
                for (ci, xi) in row.iter().zip(work.iter()) {
                    acc += xi * *ci;
                }
                out[i * m + j] += acc * sign;
            }
        }
    }
}

/// A signed sum of systems with the same inputs and outputs, `sum_k sign_k G_k(s)`.
#[derive(Debug, Clone)]
pub struct ResponseSum {
    parts: Vec<(SchurResponse, f64)>,
    m: usize,
    p: usize,
    d: Vec<f64>,
}

impl ResponseSum {
    /// One system.
    pub fn single(g: SchurResponse) -> Self {
        Self {
            m: g.m,
            p: g.p,
            d: g.d.clone(),
            parts: vec![(g, 1.0)],
        }
    }

    /// The difference `G_1 - G_2` (the error system of a reduction).
    pub fn difference(g1: SchurResponse, g2: SchurResponse) -> Result<Self, ReductionError> {
        if g1.m != g2.m || g1.p != g2.p {
            return Err(ReductionError::DimensionMismatch {
                what: "second system",
                expected: (g1.p, g1.m),
                found: (g2.p, g2.m),
            });
        }
        let d = g1.d.iter().zip(&g2.d).map(|(a, b)| a - b).collect();
        Ok(Self {
            m: g1.m,
            p: g1.p,
            d,
            parts: vec![(g1, 1.0), (g2, -1.0)],
        })
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.m
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.p
    }

    /// The total number of states.
    pub fn order(&self) -> usize {
        self.parts.iter().map(|(g, _)| g.n).sum()
    }

    /// The feedthrough, p x m.
    pub fn feedthrough(&self) -> Mat<f64> {
        Mat::from_fn(self.p, self.m, |i, j| self.d[i * self.m + j])
    }

    /// All poles `(re, im)` of all parts.
    pub fn poles(&self) -> Vec<(f64, f64)> {
        self.parts
            .iter()
            .flat_map(|(g, _)| g.poles.iter().copied())
            .collect()
    }

    /// The response at a complex point, p x m.
    pub fn eval(&self, s: c64) -> Mat<c64> {
        let mut out: Vec<c64> = self.d.iter().map(|&x| c64::new(x, 0.0)).collect();
        let mut work = Vec::new();
        for (g, sign) in &self.parts {
            g.add_strictly_proper(s, *sign, &mut out, &mut work);
        }
        Mat::from_fn(self.p, self.m, |i, j| out[i * self.m + j])
    }

    /// The response at `s = j omega`; `omega = infinity` gives `D`.
    pub fn eval_jw(&self, omega: f64) -> Mat<c64> {
        if omega.is_infinite() {
            return Mat::from_fn(self.p, self.m, |i, j| c64::new(self.d[i * self.m + j], 0.0));
        }
        self.eval(c64::new(0.0, omega))
    }

    /// The largest singular value of `G(j omega)`.
    pub fn sigma_max(&self, omega: f64) -> f64 {
        sigma_max_of(&self.eval_jw(omega))
    }

    /// The response at `s = j omega` with each part refined and the signed sum accumulated in
    /// double-double before rounding (module documentation; `O(n^2)` a refinement step and
    /// input, at most `steps` steps). `omega = infinity` gives `D`. The parts' sign must be
    /// `+1` or `-1`.
    pub fn eval_refined(&self, omega: f64, steps: usize) -> Mat<c64> {
        if omega.is_infinite() {
            return self.eval_jw(omega);
        }
        let s = c64::new(0.0, omega);
        let mut out = vec![(Acc::default(), Acc::default()); self.p * self.m];
        for (g, sign) in &self.parts {
            g.add_refined(s, *sign, steps, &mut out);
        }
        Mat::from_fn(self.p, self.m, |i, j| {
            let (re, im) = &out[i * self.m + j];
            c64::new(re.value(), im.value())
        })
    }

    /// The largest singular value of the refined response [`Self::eval_refined`].
    pub fn sigma_max_refined(&self, omega: f64, steps: usize) -> f64 {
        sigma_max_of(&self.eval_refined(omega, steps))
    }
}

/// The largest singular value of a complex matrix (the modulus for 1 x 1).
pub fn sigma_max_of(g: &Mat<c64>) -> f64 {
    if g.nrows() == 1 && g.ncols() == 1 {
        return g[(0, 0)].norm();
    }
    if g.nrows() * g.ncols() == 0 {
        return 0.0;
    }
    g.singular_values()
        .map(|s| s.into_iter().fold(0.0, f64::max))
        .unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn schur_response_matches_the_dense_solve() {
        let mut seed = 3;
        for (n, m, p) in [(1, 1, 1), (5, 1, 1), (12, 2, 3), (40, 3, 2)] {
            let a = Mat::from_fn(n, n, |_, _| lcg(&mut seed));
            let sys = StateSpace {
                A: a,
                B: Mat::from_fn(n, m, |_, _| lcg(&mut seed)),
                C: Mat::from_fn(p, n, |_, _| lcg(&mut seed)),
                D: Mat::from_fn(p, m, |_, _| lcg(&mut seed)),
            };
            let r = ResponseSum::single(SchurResponse::new(&sys).unwrap());
            for w in [0.0, 0.3, 1.7, 25.0] {
                let s = c64::new(0.1, w);
                let (want, got) = (sys.eval(s), r.eval(s));
                let err = (0..p)
                    .flat_map(|i| (0..m).map(move |j| (i, j)))
                    .map(|(i, j)| (want[(i, j)] - got[(i, j)]).norm())
                    .fold(0.0, f64::max);
                assert!(err < 1e-10 * (1.0 + sigma_max_of(&want)), "n {n}: {err}");
            }
        }
    }

    #[test]
    fn difference_is_the_error_system() {
        let mut seed = 11;
        let mk = |n: usize, seed: &mut u64| StateSpace {
            A: Mat::from_fn(n, n, |i, j| lcg(seed) - if i == j { 3.0 } else { 0.0 }),
            B: Mat::from_fn(n, 2, |_, _| lcg(seed)),
            C: Mat::from_fn(2, n, |_, _| lcg(seed)),
            D: Mat::from_fn(2, 2, |_, _| lcg(seed)),
        };
        let (g1, g2) = (mk(9, &mut seed), mk(4, &mut seed));
        let e = g1.difference(&g2).unwrap();
        let r = ResponseSum::difference(
            SchurResponse::new(&g1).unwrap(),
            SchurResponse::new(&g2).unwrap(),
        )
        .unwrap();
        assert_eq!(r.order(), 13);
        for w in [0.0, 1.0, 10.0] {
            let (want, got) = (e.eval(c64::new(0.0, w)), r.eval_jw(w));
            for i in 0..2 {
                for j in 0..2 {
                    assert!((want[(i, j)] - got[(i, j)]).norm() < 1e-11);
                }
            }
        }
    }
}
