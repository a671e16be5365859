//! Dense real least squares by Householder QR (`f64`), sized for vector fitting: tall matrices
//! of a few hundred rows and a few dozen columns, stored column-major.
//!
//! [`Dense::householder`] reduces `[A | b]` to `[R | Q^T b]` in place (Golub and Van Loan,
//! *Matrix Computations*, 4th ed., algorithm 5.2.1); [`lstsq`] scales the columns of `A` to unit
//! norm first (which makes the result independent of the units of the unknowns) and treats a
//! diagonal entry of `R` below `1e-13` times the largest as a rank deficiency: that unknown is
//! set to zero.

/// A column-major dense matrix.
#[derive(Debug, Clone)]
pub(crate) struct Dense {
    pub rows: usize,
    pub cols: usize,
    pub a: Vec<f64>,
}

impl Dense {
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Dense {
            rows,
            cols,
            a: vec![0.0; rows * cols],
        }
    }

    #[inline]
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.a[j * self.rows + i]
    }

    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.a[j * self.rows + i] = v;
    }

    pub fn col_mut(&mut self, j: usize) -> &mut [f64] {
        let r = self.rows;
        &mut self.a[j * r..(j + 1) * r]
    }

    /// Householder reduction of the first `k` columns; the reflections are applied to every
    /// column (so trailing columns, a right-hand side for example, become `Q^T` times them).
    pub fn householder(&mut self, k: usize) {
        let m = self.rows;
        let k = k.min(m).min(self.cols);
        for j in 0..k {
            let (head, tail) = self.a.split_at_mut((j + 1) * m);
            let col = &mut head[j * m..];
            let norm = col[j..].iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm == 0.0 {
                continue;
            }
            let alpha = if col[j] > 0.0 { -norm } else { norm };
            // v = x - alpha e1, stored in place of x; beta = 2 / (v^T v).
            col[j] -= alpha;
            let vtv: f64 = col[j..].iter().map(|x| x * x).sum();
            if vtv == 0.0 {
                col[j] = alpha;
                continue;
            }
            let beta = 2.0 / vtv;
            for c in tail.chunks_mut(m) {
                let dot: f64 = col[j..].iter().zip(&c[j..]).map(|(v, x)| v * x).sum();
                let f = beta * dot;
                for (x, v) in c[j..].iter_mut().zip(&col[j..]) {
                    *x -= f * v;
                }
            }
            col[j] = alpha;
            for x in col[j + 1..].iter_mut() {
                *x = 0.0;
            }
        }
    }
}

/// Solves `min || A x - b ||` with column scaling and a rank guard. `a` is `rows x cols`.
pub(crate) fn lstsq(a: &Dense, b: &[f64]) -> Vec<f64> {
    lstsq_multi(a, &[b.to_vec()])
        .pop()
        .expect("one right-hand side")
}

/// [`lstsq`] for several right-hand sides sharing one factorization.
#[allow(clippy::needless_range_loop)]
pub(crate) fn lstsq_multi(a: &Dense, bs: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let (m, n) = (a.rows, a.cols);
    let mut w = Dense::zeros(m, n + bs.len());
    let mut scale = vec![1.0; n];
    for j in 0..n {
        let src = &a.a[j * m..(j + 1) * m];
        let norm = src.iter().map(|x| x * x).sum::<f64>().sqrt();
        let s = if norm > 0.0 && norm.is_finite() {
            1.0 / norm
        } else {
            1.0
        };
        scale[j] = s;
        for (d, x) in w.col_mut(j).iter_mut().zip(src) {
            *d = x * s;
        }
    }
    for (k, b) in bs.iter().enumerate() {
        w.col_mut(n + k).copy_from_slice(b);
    }
    w.householder(n);
    let kmax = n.min(m);
    let rmax = (0..kmax).map(|i| w.at(i, i).abs()).fold(0.0, f64::max);
    let tiny = 1e-13 * rmax;
    bs.iter()
        .enumerate()
        .map(|(k, _)| {
            let mut x = vec![0.0; n];
            for i in (0..kmax).rev() {
                let rii = w.at(i, i);
                if rii.abs() <= tiny {
                    x[i] = 0.0;
                    continue;
                }
                let mut s = w.at(i, n + k);
                for (j, xj) in x.iter().enumerate().take(kmax).skip(i + 1) {
                    s -= w.at(i, j) * xj;
                }
                x[i] = s / rii;
            }
            x.iter().zip(&scale).map(|(x, s)| x * s).collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_an_overdetermined_system() {
        // Fit y = 2 + 3 t exactly.
        let ts = [0.0, 1.0, 2.0, 3.0, 4.0];
        let mut a = Dense::zeros(5, 2);
        let mut b = vec![0.0; 5];
        for (i, t) in ts.iter().enumerate() {
            a.set(i, 0, 1.0);
            a.set(i, 1, *t * 1e6);
            b[i] = 2.0 + 3.0 * t;
        }
        let x = lstsq(&a, &b);
        assert!((x[0] - 2.0).abs() < 1e-12);
        assert!((x[1] - 3e-6).abs() < 1e-18);
    }

    #[test]
    fn rank_deficient_columns_get_zero() {
        let mut a = Dense::zeros(3, 2);
        for i in 0..3 {
            a.set(i, 0, 1.0);
            a.set(i, 1, 1.0);
        }
        let x = lstsq(&a, &[1.0, 1.0, 1.0]);
        assert!((x[0] + x[1] - 1.0).abs() < 1e-12);
    }
}
