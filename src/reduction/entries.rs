//! The error of a reduced multi-input multi-output model entry by entry (`f64`).
//!
//! The H-infinity error `||G - G_r||_inf` of a MIMO reduction is one number for the whole
//! matrix; when the entries differ in scale (a DC motor's port admittance of 0.0118 S beside a
//! mechanical entry of order 1) it says nothing of the small ones. So each entry `(i, j)`, the
//! response of output `i` to input `j`, gets
//!
//! $$ e_{ij} = \|G_{ij} - G_{r,ij}\|_\infty, \quad
//!    \rho_{ij} = e_{ij} / \|G_{ij}\|_\infty, $$
//!
//! each norm computed by [`super::hinf::hinf_norm`] on the single-input single-output
//! subsystem `(A, B e_j, e_i^T C, D_ij)` (a relative error of 0.01 is one percent of the
//! entry's own peak). An entry whose own norm is zero has no relative error (`None`).
//!
//! The work is one H-infinity norm of order `n + r` and one of order `n` an entry, each a few
//! dense eigenvalue problems of twice that order; [`MAX_ENTRY_ERROR_WORK`] bounds the total
//! (`entries (n + r)^3`) and a larger model gets no per-entry table rather than a long wait.

use super::hinf::hinf_norm;
use super::state_space::StateSpace;
use super::ReductionError;
use faer::Mat;
use serde::Serialize;

/// The largest `outputs inputs (n + r)^3` for which [`entry_errors`] runs (about a second).
pub const MAX_ENTRY_ERROR_WORK: f64 = 2e8;

/// The error of one entry of a reduced model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EntryError {
    /// The output (row) index, zero-based.
    pub output: usize,
    /// The input (column) index, zero-based.
    pub input: usize,
    /// `||G_ij - G_r,ij||_inf`.
    pub error: f64,
    /// `||G_ij||_inf`, the entry's own peak.
    pub reference: f64,
    /// `error / reference`; `None` (JSON `null`) when the entry is zero.
    pub relative: Option<f64>,
    /// Where the error peaks (rad/s); `None` for infinity.
    pub omega: Option<f64>,
}

/// The single-input single-output subsystem from input `j` to output `i`.
fn entry(sys: &StateSpace, i: usize, j: usize) -> Result<StateSpace, ReductionError> {
    let n = sys.order();
    StateSpace::new(
        sys.A.clone(),
        Mat::from_fn(n, 1, |k, _| sys.B[(k, j)]),
        Mat::from_fn(1, n, |_, k| sys.C[(i, k)]),
        Mat::from_fn(1, 1, |_, _| sys.D[(i, j)]),
    )
}

/// The error of every entry of `reduced` against `full` (both stable, of the same shape), or
/// `None` when the work would exceed [`MAX_ENTRY_ERROR_WORK`].
pub fn entry_errors(
    full: &StateSpace,
    reduced: &StateSpace,
) -> Result<Option<Vec<EntryError>>, ReductionError> {
    let (p, m) = (full.outputs(), full.inputs());
    let size = (full.order() + reduced.order()) as f64;
    if (p * m) as f64 * size.powi(3) > MAX_ENTRY_ERROR_WORK {
        return Ok(None);
    }
    let mut out = Vec::with_capacity(p * m);
    for i in 0..p {
        for j in 0..m {
            let g = entry(full, i, j)?;
            let gr = entry(reduced, i, j)?;
            let reference = hinf_norm(&g, 1e-9)?.value;
            let err = hinf_norm(&g.difference(&gr)?, 1e-9)?;
            out.push(EntryError {
                output: i,
                input: j,
                error: err.value,
                reference,
                relative: (reference > 0.0).then(|| err.value / reference),
                omega: err.omega.is_finite().then_some(err.omega),
            });
        }
    }
    Ok(Some(out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::{reduce_report, MeasureOptions, OrderChoice, ReduceOptions};

    /// Two decoupled channels of very different scale: the small one's relative error is
    /// seen although the matrix norm is dominated by the large one.
    #[test]
    fn small_entries_get_their_own_relative_error() {
        let a = [
            vec![-1.0, 0.0, 0.0],
            vec![0.0, -10.0, 0.0],
            vec![0.0, 0.0, -100.0],
        ];
        let b = [vec![1.0, 0.0], vec![1.0, 0.0], vec![0.0, 0.01]];
        let c = [vec![1.0, 1.0, 0.0], vec![0.0, 0.0, 0.01]];
        let d = [vec![0.0, 0.0], vec![0.0, 0.0]];
        let sys = StateSpace::from_rows(&a, &b, &c, &d).unwrap();
        let opts = ReduceOptions {
            order: OrderChoice::Fixed(1),
            method: crate::reduction::ReductionMethod::Balanced,
            stable_part_only: false,
        };
        let r = reduce_report(&sys, &opts, &MeasureOptions::default()).unwrap();
        let errs = entry_errors(&sys, &r.reduced).unwrap().unwrap();
        assert_eq!(errs.len(), 4);
        // The (1, 1) channel, 1e-4 / (s + 100), is dropped whole by order 1: its relative
        // error is 1 although its absolute error is 1e-6.
        let e11 = errs.iter().find(|e| e.output == 1 && e.input == 1).unwrap();
        assert!(e11.error < 1e-5, "{e11:?}");
        assert!((e11.relative.unwrap() - 1.0).abs() < 1e-6, "{e11:?}");
        // The off-diagonal entries are zero in both models: no relative error.
        let e01 = errs.iter().find(|e| e.output == 0 && e.input == 1).unwrap();
        assert_eq!(e01.relative, None);
        assert!(e01.error.abs() < 1e-12);
    }
}
