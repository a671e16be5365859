//! Additive stable/unstable decomposition `G = G_s + G_u` (`f64`).
//!
//! Balanced truncation needs a stable system; an impedance with a pole at `s = 0` (a spring,
//! `k/s`) or on the imaginary axis (an LC tank) is marginally stable. The usual remedy, which
//! python-control users keep asking for, is to reduce the stable part only and keep the rest:
//! with `V = [V_s, V_u]` whose columns span the invariant subspaces of `A` for the eigenvalues
//! with `Re < -delta` and `Re >= -delta`,
//!
//! $$
//! V^{-1} A V = \begin{bmatrix} A_s & 0 \\\\ 0 & A_u \end{bmatrix},\quad
//! G = \underbrace{C V_s (sI - A_s)^{-1} W_s B + D}\_{G_s} +
//! \underbrace{C V_u (sI - A_u)^{-1} W_u B}\_{G_u},
//! $$
//!
//! with `W = V^{-1}` split by rows. The bases come from the spectral projectors
//! `(I -+ sign(A + delta I)) / 2` ([`super::sign`]) by QR with column pivoting; the shift `delta`
//! moves the imaginary axis into the unstable side so poles on it are kept, never reduced. `D`
//! stays with the stable part.
//!
//! # References
//! - P. Benner, E. S. Quintana-Orti, G. Quintana-Orti, "Balanced truncation model reduction of
//!   large-scale dense systems on parallel computers", Math. Comput. Model. Dyn. Syst. 6 (2000),
//!   the spectral projection approach.
//! - K. Zhou, J. C. Doyle, K. Glover, "Robust and Optimal Control", Prentice-Hall (1996),
//!   section 7.2 (reducing the stable part of an unstable system).

use super::schur::eigenvalues;
use super::sign::matrix_sign;
use super::state_space::StateSpace;
use super::ReductionError;
use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;

/// The two parts of `G = stable + rest`.
#[derive(Debug, Clone)]
pub struct AdditiveDecomposition {
    /// The part with all poles at `Re < -delta`; it carries `D`.
    pub stable: StateSpace,
    /// The part with the poles at `Re >= -delta` (on the axis or right of it); `D = 0`.
    pub rest: StateSpace,
}

/// The default shift: `1e-8 max(1, |A|_max)`.
pub fn default_margin(a: &Mat<f64>) -> f64 {
    1e-8 * a.norm_max().max(1.0)
}

/// Splits a system into its stable part (poles with `Re < -margin`) and the rest.
pub fn stable_decomposition(
    sys: &StateSpace,
    margin: f64,
) -> Result<AdditiveDecomposition, ReductionError> {
    let n = sys.order();
    let (m, p) = (sys.inputs(), sys.outputs());
    let empty = |d: Mat<f64>| StateSpace {
        A: Mat::zeros(0, 0),
        B: Mat::zeros(0, m),
        C: Mat::zeros(p, 0),
        D: d,
    };
    let k = eigenvalues(&sys.A)?
        .iter()
        .filter(|z| z.re < -margin)
        .count();
    if k == n {
        return Ok(AdditiveDecomposition {
            stable: sys.clone(),
            rest: empty(Mat::zeros(p, m)),
        });
    }
    if k == 0 {
        let rest = StateSpace {
            D: Mat::zeros(p, m),
            ..sys.clone()
        };
        return Ok(AdditiveDecomposition {
            stable: empty(sys.D.clone()),
            rest,
        });
    }
    let shifted = Mat::from_fn(n, n, |i, j| {
        sys.A[(i, j)] + if i == j { margin } else { 0.0 }
    });
    let s = matrix_sign(&shifted)?;
    let ps = Mat::from_fn(n, n, |i, j| {
        0.5 * (if i == j { 1.0 } else { 0.0 } - s[(i, j)])
    });
    let pu = Mat::from_fn(n, n, |i, j| {
        0.5 * (if i == j { 1.0 } else { 0.0 } + s[(i, j)])
    });
    let qs = ps.col_piv_qr().compute_Q();
    let qu = pu.col_piv_qr().compute_Q();
    let v = Mat::from_fn(n, n, |i, j| if j < k { qs[(i, j)] } else { qu[(i, j - k)] });
    let w = v.partial_piv_lu().inverse();
    let t = sys.transform(&v, &w);
    // The coupling blocks vanish up to the accuracy of the projectors; check it.
    let off =
        t.A.get(..k, k..)
            .norm_max()
            .max(t.A.get(k.., ..k).norm_max());
    if off.is_nan() || off > 1e-6 * sys.A.norm_max().max(1.0) {
        return Err(ReductionError::SignNoConvergence { iterations: 0 });
    }
    let stable = StateSpace {
        A: t.A.get(..k, ..k).to_owned(),
        B: t.B.get(..k, ..).to_owned(),
        C: t.C.get(.., ..k).to_owned(),
        D: sys.D.clone(),
    };
    let rest = StateSpace {
        A: t.A.get(k.., k..).to_owned(),
        B: t.B.get(k.., ..).to_owned(),
        C: t.C.get(.., k..).to_owned(),
        D: Mat::zeros(p, m),
    };
    Ok(AdditiveDecomposition { stable, rest })
}

/// The parallel connection `G1 + G2`.
pub fn parallel(g1: &StateSpace, g2: &StateSpace) -> StateSpace {
    let (n1, n2) = (g1.order(), g2.order());
    let n = n1 + n2;
    StateSpace {
        A: Mat::from_fn(n, n, |i, j| match (i < n1, j < n1) {
            (true, true) => g1.A[(i, j)],
            (false, false) => g2.A[(i - n1, j - n1)],
            _ => 0.0,
        }),
        B: Mat::from_fn(n, g1.inputs(), |i, j| {
            if i < n1 {
                g1.B[(i, j)]
            } else {
                g2.B[(i - n1, j)]
            }
        }),
        C: Mat::from_fn(g1.outputs(), n, |i, j| {
            if j < n1 {
                g1.C[(i, j)]
            } else {
                g2.C[(i, j - n1)]
            }
        }),
        D: &g1.D + &g2.D,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::c64;

    #[test]
    fn splits_and_recombines() {
        // G = 1/s + 2/(s + 1) + 1/(s - 0.5) + 3/(s^2 + 1) + 0.5 as one companion realization.
        let parts: [(&[f64], &[f64]); 4] = [
            (&[1.0], &[1.0, 0.0]),
            (&[2.0], &[1.0, 1.0]),
            (&[1.0], &[1.0, -0.5]),
            (&[3.0], &[1.0, 0.0, 1.0]),
        ];
        let mut g = StateSpace::from_transfer_function(&[0.5], &[1.0])
            .unwrap()
            .0;
        for (num, den) in parts {
            g = parallel(&g, &StateSpace::from_transfer_function(num, den).unwrap().0);
        }
        // Hide the block structure behind a change of coordinates.
        let n = g.order();
        let t = Mat::from_fn(n, n, |i, j| {
            if i == j {
                1.0
            } else {
                0.2 * ((i + 2 * j) % 3) as f64 - 0.2
            }
        });
        let g = g.transform(&t, &t.partial_piv_lu().inverse());
        let dec = stable_decomposition(&g, default_margin(&g.A)).unwrap();
        assert_eq!(dec.stable.order(), 1);
        assert_eq!(dec.rest.order(), 4);
        assert!((dec.stable.A[(0, 0)] + 1.0).abs() < 1e-9);
        for w in [0.1, 0.7, 3.0] {
            let s = c64::new(0.0, w);
            let want = g.eval(s)[(0, 0)];
            let got = dec.stable.eval(s)[(0, 0)] + dec.rest.eval(s)[(0, 0)];
            assert!((want - got).norm() < 1e-9 * want.norm());
            let stable_want = c64::new(2.0, 0.0) / (s + 1.0) + 0.5;
            assert!((dec.stable.eval(s)[(0, 0)] - stable_want).norm() < 1e-9);
        }
    }
}
