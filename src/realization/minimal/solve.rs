//! The numerical part of the search (`f64`): element values of one topology that reproduce a
//! target impedance, by Levenberg-Marquardt on the logarithms of the values from several starts.
//!
//! The target `Z(s)` is first scaled to `Zs(p) = Z(w0 p) / z0`, with `w0` the geometric mean of
//! the magnitudes of its nonzero poles and zeros and `z0 = Z(w0)` (positive and finite on the positive real axis), so that every value of a
//! matching network is near 1 in the scaled units. A scaled resistance `r` is `R = z0 r`, a scaled
//! inductance `l` is `L = z0 l / w0` and a scaled capacitance `c` is `C = c / (z0 w0)`.
//!
//! The residual is `(Z_net(p_j) - Zs(p_j)) / |Zs(p_j)|` at points `p_j` on the imaginary axis
//! (real and imaginary parts) and on the positive real axis, spread over the band of the scaled
//! poles and zeros. A network whose reduced impedance equals the target makes it zero at every
//! point; enough points (more real equations than coefficients of the target) make the converse
//! hold except on a set of measure zero, and every candidate is verified afterwards exactly or to
//! the coefficient bound (module `verify`), so a false match is never reported.
//!
//! The unknowns are `u_k = ln x_k`, which keeps every value positive; a run that sends a value to
//! `0` or `inf` (`|u_k| > U_MAX`) is a degenerate network with fewer elements and is abandoned.
//! At a solution the rank of the Jacobian (Jacobi eigenvalues of `J^T J`) gives the dimension
//! of the family of solutions through it.

use super::topology::Topology;
use num_complex::Complex64;

/// The largest `|ln x|` of a scaled value before a run counts as degenerate.
pub const U_MAX: f64 = 23.0;
/// The residual (largest component) below which a run has converged.
pub const CONVERGED: f64 = 1e-11;

/// The scaled target sampled at its points.
#[derive(Debug, Clone)]
pub struct Target {
    /// The sample points in the scaled variable `p`.
    pub points: Vec<Complex64>,
    /// `Zs(p_j)`.
    pub values: Vec<Complex64>,
    /// `1 / |Zs(p_j)|`.
    pub weights: Vec<f64>,
    /// The frequency scale `w0` [rad/s].
    pub w0: f64,
    /// The impedance scale `z0`.
    pub z0: f64,
}

impl Target {
    /// Samples `z` (given by numerator and denominator, ascending, `f64`) after scaling.
    pub fn new(num: &[f64], den: &[f64]) -> Option<Target> {
        use crate::poly::Poly;
        let n = Poly::from_ascending(num.to_vec());
        let d = Poly::from_ascending(den.to_vec());
        let mut mags: Vec<f64> = crate::poly::roots(&n)
            .into_iter()
            .chain(crate::poly::roots(&d))
            .map(|r| r.norm())
            .filter(|m| m.is_finite() && *m > 1e-300)
            .collect();
        if mags.is_empty() {
            mags.push(1.0);
        }
        let w0 = (mags.iter().map(|m| m.ln()).sum::<f64>() / mags.len() as f64).exp();
        let lo = mags.iter().cloned().fold(f64::INFINITY, f64::min) / w0;
        let hi = mags.iter().cloned().fold(0.0, f64::max) / w0;
        let eval = |p: Complex64| n.eval_complex(p * w0) / d.eval_complex(p * w0);
        // On the positive real axis a positive-real function is finite and positive.
        let z0 = eval(Complex64::new(1.0, 0.0)).norm();
        if !(z0.is_finite() && z0 > 0.0 && w0.is_finite() && w0 > 0.0) {
            return None;
        }
        let (lo, hi) = ((lo / 3.0).min(0.3), (hi * 3.0).max(3.0));
        let mut points = Vec::new();
        // Two real equations a point on the imaginary axis: nine of them and two real points
        // give 20 equations for at most `2 degree + 1` coefficients (fewer points make the
        // solver miss ill-conditioned solutions, such as bridges, more often).
        let degree = num.len().max(den.len()).saturating_sub(1);
        let k = (degree + 4).max(9);
        for j in 0..k {
            // Slightly irregular frequencies keep the points off poles and zeros at round values.
            let t = (j as f64 + 0.31) / (k as f64 - 0.4);
            let w = lo * (hi / lo).powf(t);
            points.push(Complex64::new(0.0, w));
        }
        points.push(Complex64::new(0.57, 0.0));
        points.push(Complex64::new(1.73, 0.0));
        let mut values = Vec::new();
        let mut weights = Vec::new();
        for p in &points {
            let v = eval(*p) / z0;
            if !(v.is_finite() && v.norm() > 0.0) {
                return None;
            }
            values.push(v);
            weights.push(1.0 / v.norm());
        }
        Some(Target {
            points,
            values,
            weights,
            w0,
            z0,
        })
    }

    /// The number of real residuals.
    pub fn residual_len(&self) -> usize {
        self.points
            .iter()
            .map(|p| if p.im == 0.0 { 1 } else { 2 })
            .sum()
    }
}

/// The residual vector at `u` (log scaled values).
pub fn residual(t: &Topology, target: &Target, u: &[f64], out: &mut Vec<f64>) -> bool {
    out.clear();
    let mut buf = [0.0f64; 8];
    let x: &mut [f64] = if u.len() <= 8 {
        &mut buf[..u.len()]
    } else {
        return false;
    };
    for (xi, ui) in x.iter_mut().zip(u) {
        *xi = ui.exp();
    }
    let x = &*x;
    for ((p, v), w) in target
        .points
        .iter()
        .zip(&target.values)
        .zip(&target.weights)
    {
        let z = t.eval(x, *p);
        let e = (z - v) * *w;
        if !e.is_finite() {
            return false;
        }
        out.push(e.re);
        if p.im != 0.0 {
            out.push(e.im);
        }
    }
    true
}

/// The Jacobian by central differences (`central`, for ranks) or forward differences from the
/// residual `r0` at `u` (for the solver's steps), one column a free value.
fn jacobian(
    t: &Topology,
    target: &Target,
    u: &[f64],
    free: &[usize],
    r0: Option<&[f64]>,
) -> Option<Vec<Vec<f64>>> {
    if let Some(r0) = r0 {
        let h = 1e-7;
        let mut cols = Vec::with_capacity(free.len());
        let mut up = u.to_vec();
        let mut rp = Vec::new();
        for &k in free {
            up[k] = u[k] + h;
            if !residual(t, target, &up, &mut rp) {
                return None;
            }
            up[k] = u[k];
            cols.push(rp.iter().zip(r0).map(|(a, b)| (a - b) / h).collect());
        }
        return Some(cols);
    }
    let h = 1e-5;
    let mut cols = Vec::with_capacity(free.len());
    let mut up = u.to_vec();
    let mut rp = Vec::new();
    let mut rm = Vec::new();
    for &k in free {
        up[k] = u[k] + h;
        if !residual(t, target, &up, &mut rp) {
            return None;
        }
        up[k] = u[k] - h;
        if !residual(t, target, &up, &mut rm) {
            return None;
        }
        up[k] = u[k];
        cols.push(
            rp.iter()
                .zip(&rm)
                .map(|(a, b)| (a - b) / (2.0 * h))
                .collect::<Vec<f64>>(),
        );
    }
    Some(cols)
}

fn norm2(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Solves the small dense system `a x = b` by Gaussian elimination with partial pivoting.
#[allow(clippy::needless_range_loop)] // Index loops read as the elimination's formulas.
pub fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].abs() < 1e-300 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|k| a[c][k] * x[k]).sum();
        x[c] = (b[c] - s) / a[c][c];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// The outcome of one Levenberg-Marquardt run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The log scaled values.
    pub u: Vec<f64>,
    /// The largest residual component.
    pub residual: f64,
}

/// Levenberg-Marquardt from `u0`, moving only the indices `free` (the others stay fixed).
/// Returns the run when it converged to [`CONVERGED`] without a degenerate value.
pub fn levenberg_marquardt(
    t: &Topology,
    target: &Target,
    u0: &[f64],
    free: &[usize],
    max_iter: usize,
) -> Option<Run> {
    let mut u = u0.to_vec();
    let mut r = Vec::new();
    if !residual(t, target, &u, &mut r) {
        return None;
    }
    let mut cost = norm2(&r);
    let mut mu = 1e-3;
    let mut trial = Vec::new();
    let mut checkpoint = cost;
    for it in 0..max_iter {
        let worst = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if worst < CONVERGED {
            return Some(Run { u, residual: worst });
        }
        // A run that is still far off after many steps, or that has stalled, rarely converges:
        // give up early.
        if (it == 25 && worst > 1e-2) || (it == 50 && worst > 1e-5) {
            return None;
        }
        if it % 10 == 0 {
            if it > 0 && cost > 1e-16 && cost > 0.98 * checkpoint {
                return None;
            }
            checkpoint = cost;
        }
        // Forward differences far from a solution, central ones near it (where their accuracy
        // decides the last digits).
        let j = jacobian(t, target, &u, free, (worst > 1e-6).then_some(&r[..]))?;
        let nf = free.len();
        let mut a = vec![vec![0.0; nf]; nf];
        let mut g = vec![0.0; nf];
        for p in 0..nf {
            for q in p..nf {
                let v: f64 = j[p].iter().zip(&j[q]).map(|(x, y)| x * y).sum();
                a[p][q] = v;
                a[q][p] = v;
            }
            g[p] = -j[p].iter().zip(&r).map(|(x, y)| x * y).sum::<f64>();
        }
        let mut improved = false;
        for _ in 0..12 {
            let mut m = a.clone();
            for p in 0..nf {
                m[p][p] += mu * (a[p][p] + 1e-9);
            }
            let Some(step) = solve_dense(m, g.clone()) else {
                mu *= 10.0;
                continue;
            };
            let mut un = u.clone();
            for (p, &k) in free.iter().enumerate() {
                un[k] += step[p].clamp(-3.0, 3.0);
            }
            if un.iter().any(|v| v.abs() > U_MAX) {
                mu *= 10.0;
                continue;
            }
            if residual(t, target, &un, &mut trial) && norm2(&trial) < cost {
                u = un;
                std::mem::swap(&mut r, &mut trial);
                cost = norm2(&r);
                mu = (mu / 5.0).max(1e-15);
                improved = true;
                break;
            }
            mu *= 8.0;
        }
        if !improved {
            break;
        }
    }
    let worst = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    (worst < CONVERGED).then_some(Run { u, residual: worst })
}

/// The eigenvalues and eigenvectors (columns) of a small symmetric matrix, by cyclic Jacobi.
#[allow(clippy::needless_range_loop)] // Index loops read as the rotation's formulas.
pub fn symmetric_eigen(mut a: Vec<Vec<f64>>) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = a.len();
    let mut v = vec![vec![0.0; n]; n];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _ in 0..60 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        if off < 1e-300 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q].abs() < 1e-300 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let tt = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let tt = if theta == 0.0 { 1.0 } else { tt };
                let c = 1.0 / (tt * tt + 1.0).sqrt();
                let s = tt * c;
                for k in 0..n {
                    let akp = a[k][p];
                    let akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[p][k];
                    let aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let vkp = row[p];
                    let vkq = row[q];
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ((0..n).map(|i| a[i][i]).collect(), v)
}

/// The dimension of the solution family through `u` and, when it is one, the tangent direction
/// (in `u`), from the singular values of the Jacobian (relative threshold `1e-6`).
pub fn family_dimension(t: &Topology, target: &Target, u: &[f64]) -> (usize, Option<Vec<f64>>) {
    let free: Vec<usize> = (0..u.len()).collect();
    let Some(j) = jacobian(t, target, u, &free, None) else {
        return (0, None);
    };
    let n = u.len();
    let mut a = vec![vec![0.0; n]; n];
    for p in 0..n {
        for q in 0..n {
            a[p][q] = j[p].iter().zip(&j[q]).map(|(x, y)| x * y).sum();
        }
    }
    let (vals, vecs) = symmetric_eigen(a);
    let max = vals.iter().cloned().fold(0.0, f64::max);
    let small: Vec<usize> = (0..n).filter(|&i| vals[i] <= 1e-12 * max).collect();
    let dir = (small.len() == 1).then(|| (0..n).map(|k| vecs[k][small[0]]).collect());
    (small.len(), dir)
}

/// A deterministic pseudo-random sequence (xorshift64*), for the starting points.
pub struct Rng(u64);

impl Rng {
    /// A sequence from a seed.
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// A number in `[-1, 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The spread of a set of values: the sum over element kinds of `ln(max / min)` (zero when every
/// kind has one element), the same in scaled and physical units.
pub fn spread(t: &Topology, u: &[f64]) -> f64 {
    let kinds = t.kinds();
    let mut total = 0.0;
    for kind in [
        crate::realization::ElementKind::Resistance,
        crate::realization::ElementKind::Inductance,
        crate::realization::ElementKind::Capacitance,
    ] {
        let v: Vec<f64> = kinds
            .iter()
            .zip(u)
            .filter(|(k, _)| **k == kind)
            .map(|(_, x)| *x)
            .collect();
        if v.len() > 1 {
            let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
            total += hi - lo;
        }
    }
    total
}

/// A one-parameter family traced through a solution by continuation in the value `param`.
#[derive(Debug, Clone)]
pub struct Trace {
    /// The index of the free value.
    pub param: usize,
    /// The smallest and largest `u[param]` reached with every value finite and positive.
    pub range: (f64, f64),
    /// Whether each end was closed by a value leaving the range (rather than the steps failing).
    pub member: Vec<f64>,
}

/// Traces the family through `u` along the value whose tangent component is largest: steps of
/// `0.2` in its logarithm both ways, re-solving the others, until a run fails or a value
/// degenerates; returns the range reached and the member of smallest [`spread`].
pub fn trace_family(t: &Topology, target: &Target, u: &[f64], dir: &[f64]) -> Trace {
    let param = (0..dir.len())
        .max_by(|&a, &b| dir[a].abs().total_cmp(&dir[b].abs()))
        .unwrap_or(0);
    let free: Vec<usize> = (0..u.len()).filter(|&k| k != param).collect();
    let mut best = (spread(t, u), u.to_vec());
    let mut range = (u[param], u[param]);
    for sign in [1.0, -1.0] {
        let mut cur = u.to_vec();
        let mut step = 0.2;
        let mut steps = 0;
        while steps < 120 {
            let mut next = cur.clone();
            next[param] += sign * step;
            if next[param].abs() > U_MAX {
                break;
            }
            match levenberg_marquardt(t, target, &next, &free, 60) {
                Some(run) => {
                    cur = run.u;
                    steps += 1;
                    let sp = spread(t, &cur);
                    if sp < best.0 {
                        best = (sp, cur.clone());
                    }
                    if sign > 0.0 {
                        range.1 = cur[param];
                    } else {
                        range.0 = cur[param];
                    }
                    if cur.iter().any(|v| v.abs() > U_MAX - 3.0) {
                        break;
                    }
                }
                None => {
                    step /= 4.0;
                    if step < 1e-3 {
                        break;
                    }
                }
            }
        }
    }
    // Refine the smallest spread by golden-section search on the parameter near the best sample.
    let f = |x: f64, guess: &[f64]| -> Option<(f64, Vec<f64>)> {
        let mut g = guess.to_vec();
        g[param] = x;
        levenberg_marquardt(t, target, &g, &free, 60).map(|r| (spread(t, &r.u), r.u))
    };
    let c = best.1[param];
    let (mut a, mut b) = ((c - 0.2).max(range.0), (c + 0.2).min(range.1));
    let phi = 0.618_033_988_749_895;
    for _ in 0..30 {
        if b - a < 1e-7 {
            break;
        }
        let x1 = b - phi * (b - a);
        let x2 = a + phi * (b - a);
        let (Some(f1), Some(f2)) = (f(x1, &best.1), f(x2, &best.1)) else {
            break;
        };
        if f1.0 < best.0 {
            best = f1.clone();
        }
        if f2.0 < best.0 {
            best = f2.clone();
        }
        if f1.0 < f2.0 {
            b = x2;
        } else {
            a = x1;
        }
    }
    Trace {
        param,
        range,
        member: best.1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::realization::ElementKind;

    #[test]
    fn a_known_network_is_recovered() {
        // R1 + (L1 || C1) with R = 2, L = 3, C = 1/2: Z = (3 s^2 + 3 s + 2)... sampled directly.
        let t = Topology::Series(vec![
            Topology::Leaf(ElementKind::Resistance),
            Topology::Parallel(vec![
                Topology::Leaf(ElementKind::Inductance),
                Topology::Leaf(ElementKind::Capacitance),
            ]),
        ]);
        // Z = R + L s / (L C s^2 + 1) = (R L C s^2 + L s + R) / (L C s^2 + 1).
        let (r, l, c) = (2.0, 3.0, 0.5);
        let target = Target::new(&[r, l, r * l * c], &[1.0, 0.0, l * c]).unwrap();
        let mut rng = Rng::new(7);
        let mut found = false;
        for _ in 0..8 {
            let u0: Vec<f64> = (0..3).map(|_| 2.0 * rng.uniform()).collect();
            if let Some(run) = levenberg_marquardt(&t, &target, &u0, &[0, 1, 2], 200) {
                let x: Vec<f64> = run.u.iter().map(|v| v.exp()).collect();
                let rr = x[0] * target.z0;
                let ll = x[1] * target.z0 / target.w0;
                let cc = x[2] / (target.z0 * target.w0);
                assert!((rr - r).abs() < 1e-9 && (ll - l).abs() < 1e-9 && (cc - c).abs() < 1e-9);
                found = true;
                assert_eq!(family_dimension(&t, &target, &run.u).0, 0);
            }
        }
        assert!(found);
    }

    #[test]
    fn jacobi_finds_the_eigenvalues() {
        let (vals, _) = symmetric_eigen(vec![vec![2.0, 1.0], vec![1.0, 2.0]]);
        let mut v = vals.clone();
        v.sort_by(f64::total_cmp);
        assert!((v[0] - 1.0).abs() < 1e-12 && (v[1] - 3.0).abs() < 1e-12);
    }
}
