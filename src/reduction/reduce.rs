//! One entry point for the `cauer reduce` command and the reduce step of `cauer run` (`f64`).
//!
//! [`reduce`] takes a state-space system and [`ReduceOptions`] (order choice, method, whether to
//! reduce the stable part only) and returns a [`ReduceOutcome`]: the reduced model, the Hankel
//! singular values, the a priori bound, the achieved H-infinity error `||G - G_r||_inf`
//! measured by [`super::hinf`], and the numerical positive-real check of the result
//! ([`super::positive_real::check_positive_real`]). [`reduce_transfer_function`] does the same
//! for a transfer function `G(s)` ([`crate::poly::RationalFunction`]), keeping the polynomial part of an improper function
//! aside and adding it back: `G_r = P + N_r / D_r`, so `num_r = P D_r + N_r`.
//!
//! With `stable_part_only`, `G = G_s + G_u` ([`super::decompose`]), `G_s` is reduced, and the
//! result is `G_{s,r} + G_u`; the bound and the measured error concern `G_s` alone, which is
//! also `G - G_r`. Without it, a pole on or right of the imaginary axis is a named error.
//!
//! # References
//! See the module [`super`].

use super::balanced::{
    balanced_truncation_with, hankel_singular_values_with, rank_tolerance, OrderChoice,
    TruncationMethod,
};
use super::decompose::{default_margin, parallel, stable_decomposition};
use super::hinf::{hinf_norm, hinf_norm_with, HinfNorm};
use super::lyapunov::check_stable;
use super::popov::{passivity_verdict, PassivityVerdict};
use super::positive_real::{inverse_error_system, positive_real_truncation};
use super::response::{ResponseSum, SchurResponse};
use super::schur::real_schur;
use super::state_space::StateSpace;
use super::ReductionError;
use crate::poly::{Poly, RationalFunction};
use serde::Serialize;

pub use crate::methods::ReductionMethod;

/// Options of [`reduce`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReduceOptions {
    /// How the order is chosen.
    pub order: OrderChoice,
    /// The method.
    pub method: ReductionMethod,
    /// Reduce the stable part only and keep the poles on or right of the imaginary axis.
    pub stable_part_only: bool,
}

/// What [`reduce_report`] measures besides the reduction itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeasureOptions {
    /// Measure `||G - G_r||_inf` (and the inverse error of the positive-real method).
    pub hinf_error: bool,
    /// Test the passivity of a square reduced model ([`super::popov::passivity_verdict`]).
    pub passivity: bool,
}

impl Default for MeasureOptions {
    fn default() -> Self {
        Self {
            hinf_error: true,
            passivity: true,
        }
    }
}

/// What the a priori bound bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundKind {
    /// `||G - G_r||_inf` (balanced methods).
    Hinf,
    /// `||(G + D^T)^{-1} - (G_r + D^T)^{-1}||_inf` (positive-real method).
    InverseHinf,
}

/// The full result of a reduction, as `cauer reduce --json` prints it.
#[derive(Debug, Clone, Serialize)]
pub struct ReductionReport {
    /// The method.
    pub method: ReductionMethod,
    /// Order of the reduced stable part.
    pub order: usize,
    /// Order of the minimal realization of the stable part.
    pub minimal_order: usize,
    /// Rank tolerance used for minimality.
    pub rank_tolerance: f64,
    /// Number of states kept aside unreduced by `--stable-part` (the poles with
    /// `Re >= -margin`); 0 without it. The reduced model has `order + kept_states` states.
    pub kept_states: usize,
    /// The number of states of the reduced model, `order + kept_states`.
    pub reduced_states: usize,
    /// Why this order: given, or chosen from the Hankel singular values and by which rule.
    pub order_reason: OrderReason,
    /// Whether every pole of the reduced model lies in the open left half plane (`f64` test
    /// on its real Schur form; `false` when unstable or marginal states were kept).
    pub stable: bool,
    /// Hankel singular values of the (stable part of the) system, descending. Values below the
    /// numerical rank of the Gramian product (all under `eps sigma_1`) may be reported as the
    /// bound they cannot exceed (see `balanced::sorted_svd`).
    pub hsv: Vec<f64>,
    /// Positive-real characteristic values, for [`ReductionMethod::PositiveRealBalanced`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pr_values: Option<Vec<f64>>,
    /// The a priori bound.
    pub error_bound: f64,
    /// What it bounds.
    pub error_bound_kind: BoundKind,
    /// The measured `||G - G_r||_inf` with its frequency and certified upper bound.
    pub hinf_error: Option<HinfNorm>,
    /// The measured inverse error (positive-real method only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inverse_hinf_error: Option<HinfNorm>,
    /// The passivity verdict on the reduced model (square, stable reduced models).
    pub passivity: Option<PassivityVerdict>,
    /// Why passivity was not tested, when it was not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub passivity_not_tested: Option<String>,
    /// The reduced model (including the kept unstable or marginal part).
    #[serde(flatten)]
    pub reduced: StateSpace,
}

/// Why the reduced order is what it is (the `order_reason` of `cauer reduce --json`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
#[serde(tag = "rule", rename_all = "snake_case")]
pub enum OrderReason {
    /// The order was given.
    Given,
    /// The smallest order whose a priori bound is at most `tolerance`.
    Tolerance {
        /// The tolerance asked for.
        tolerance: f64,
    },
    /// The largest ratio `sigma_r / sigma_{r+1}` of consecutive Hankel singular values (the
    /// default when neither an order nor a tolerance is given).
    LargestGap {
        /// That ratio (`null` in JSON when `sigma_{r+1}` is zero).
        ratio: Option<f64>,
    },
    /// The first ratio `sigma_r / sigma_{r+1}` at least `threshold`.
    FirstGap {
        /// The threshold asked for.
        threshold: f64,
        /// The ratio found there (`null` when none reaches it and the minimal order is kept).
        ratio: Option<f64>,
    },
}

impl OrderReason {
    /// The reason of `order` chosen by `choice` from the singular values `hsv`.
    pub fn of(choice: OrderChoice, hsv: &[f64], order: usize) -> Self {
        let ratio = (order >= 1 && order < hsv.len() && hsv[order] > 0.0)
            .then(|| hsv[order - 1] / hsv[order])
            .filter(|r| r.is_finite());
        match choice {
            OrderChoice::Fixed(_) => Self::Given,
            OrderChoice::Tolerance(tolerance) => Self::Tolerance { tolerance },
            OrderChoice::LargestGap => Self::LargestGap { ratio },
            OrderChoice::FirstGap(threshold) => Self::FirstGap {
                threshold,
                ratio: ratio.filter(|&r| r >= threshold),
            },
        }
    }
}

impl std::fmt::Display for OrderReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let g = |x: f64| crate::number::format_f64(x, 4);
        match self {
            Self::Given => write!(f, "given"),
            Self::Tolerance { tolerance } => write!(
                f,
                "chosen: the smallest order whose error bound is at most {}",
                g(*tolerance)
            ),
            Self::LargestGap { ratio: Some(r) } => write!(
                f,
                "chosen: the largest ratio of consecutive Hankel singular values, {}x (give --order, --tol or --gap to choose)",
                g(*r)
            ),
            Self::LargestGap { ratio: None } => write!(
                f,
                "chosen: every Hankel singular value past it is zero (give --order, --tol or --gap to choose)"
            ),
            Self::FirstGap { threshold, ratio: Some(r) } => write!(
                f,
                "chosen: the first ratio of consecutive Hankel singular values at least {}, {}x",
                g(*threshold),
                g(*r)
            ),
            Self::FirstGap { threshold, ratio: None } => write!(
                f,
                "chosen: no ratio of consecutive Hankel singular values reaches {}, so the minimal order",
                g(*threshold)
            ),
        }
    }
}

/// What [`reduce`] found (the measured error is always there).
#[derive(Debug, Clone)]
pub struct ReduceOutcome {
    /// The reduced model (including the kept unstable or marginal part).
    pub reduced: StateSpace,
    /// Hankel singular values of the (stable part of the) system, descending. Values below the
    /// numerical rank of the Gramian product (all under `eps sigma_1`) may be reported as the
    /// bound they cannot exceed (see `balanced::sorted_svd`).
    pub hsv: Vec<f64>,
    /// Positive-real characteristic values, for [`ReductionMethod::PositiveRealBalanced`].
    pub pr_values: Option<Vec<f64>>,
    /// Order of the reduced stable part.
    pub order: usize,
    /// Order of the minimal realization of the stable part.
    pub minimal_order: usize,
    /// Rank tolerance used for minimality.
    pub rank_tolerance: f64,
    /// The a priori bound: on `||G - G_r||_inf` for the balanced methods, on
    /// `||(G + D^T)^{-1} - (G_r + D^T)^{-1}||_inf` for the positive-real method.
    pub error_bound: f64,
    /// The measured `||G - G_r||_inf`.
    pub hinf_error: HinfNorm,
    /// The measured `||(G + D^T)^{-1} - (G_r + D^T)^{-1}||_inf` (positive-real method only).
    pub inverse_hinf_error: Option<f64>,
    /// Number of states kept aside (poles with `Re >= -margin`).
    pub kept_states: usize,
    /// The passivity verdict of the reduced model (square systems only).
    pub passivity: Option<PassivityVerdict>,
}

/// Reduces a state-space system, measuring everything ([`MeasureOptions::default`]).
pub fn reduce(sys: &StateSpace, opts: &ReduceOptions) -> Result<ReduceOutcome, ReductionError> {
    let r = reduce_report(sys, opts, &MeasureOptions::default())?;
    let hinf_error = r
        .hinf_error
        .ok_or(ReductionError::HinfNoConvergence { iterations: 0 })?;
    Ok(ReduceOutcome {
        reduced: r.reduced,
        hsv: r.hsv,
        pr_values: r.pr_values,
        order: r.order,
        minimal_order: r.minimal_order,
        rank_tolerance: r.rank_tolerance,
        error_bound: r.error_bound,
        hinf_error,
        inverse_hinf_error: r.inverse_hinf_error.map(|h| h.value),
        kept_states: r.kept_states,
        passivity: r.passivity,
    })
}

/// Reduces a state-space system and measures what `measure` asks for.
///
/// The real Schur form of the (stable part of the) system is computed once and serves the
/// Gramians, the error's norm (each frequency `O(n^2)`, [`super::response`]) and nothing is
/// converted to a transfer function.
pub fn reduce_report(
    sys: &StateSpace,
    opts: &ReduceOptions,
    measure: &MeasureOptions,
) -> Result<ReductionReport, ReductionError> {
    reduce_report_with(sys, opts, measure, false)
}

/// [`reduce_report`]; with `proven_stable` (an exact test has proven every pole of `sys` in the
/// open left half plane) the Schur form of `sys` is marked so
/// ([`super::schur::RealSchur::with_proven_stability`]) and its stability tests use the per-pole
/// relative margin. The reduced model's own tests (its passivity, the error system's norm) keep
/// the rounding margin: its poles were not proven.
pub(crate) fn reduce_report_with(
    sys: &StateSpace,
    opts: &ReduceOptions,
    measure: &MeasureOptions,
    proven_stable: bool,
) -> Result<ReductionReport, ReductionError> {
    if opts.order == OrderChoice::Fixed(0) {
        return Err(ReductionError::ZeroOrder);
    }
    let (stable, rest) = if opts.stable_part_only {
        let dec = stable_decomposition(sys, default_margin(&sys.A))?;
        (dec.stable, Some(dec.rest))
    } else {
        (sys.clone(), None)
    };
    let schur = if stable.order() > 0 {
        let s = real_schur(&stable.A)?;
        let s = if proven_stable {
            s.with_proven_stability()
        } else {
            s
        };
        check_stable(&s)?;
        Some(s)
    } else {
        None
    };
    let mut inverse_hinf_error = None;
    let (red, hsv, pr_values, order, minimal_order, tol, bound) = match opts.method {
        ReductionMethod::Balanced | ReductionMethod::MatchDc => {
            let m = if opts.method == ReductionMethod::Balanced {
                TruncationMethod::Balanced
            } else {
                TruncationMethod::MatchDc
            };
            // The small fast path first (orders up to `small::SMALL_ORDER`), else the general
            // route on the Schur form computed above.
            let bt = balanced_truncation_with(&stable, opts.order, m, schur.as_ref())?;
            (
                bt.reduced,
                bt.hsv,
                None,
                bt.order,
                bt.minimal_order,
                bt.rank_tolerance,
                bt.error_bound,
            )
        }
        ReductionMethod::PositiveRealBalanced => {
            let hsv = hankel_singular_values_with(&stable, schur.as_ref())?;
            let pr = positive_real_truncation(&stable, opts.order)?;
            if measure.hinf_error {
                inverse_hinf_error = Some(hinf_norm(
                    &inverse_error_system(&stable, &pr.reduced)?,
                    1e-9,
                )?);
            }
            let tol = rank_tolerance(&hsv);
            (
                pr.reduced,
                hsv,
                Some(pr.pr_values),
                pr.order,
                pr.minimal_order,
                tol,
                pr.error_bound,
            )
        }
    };
    let hinf_error = if measure.hinf_error {
        let err_sys = stable.difference(&red)?;
        Some(match &schur {
            Some(s) => {
                let sr = real_schur(&red.A)?;
                check_stable(&sr)?;
                let resp = ResponseSum::difference(
                    SchurResponse::from_schur(&stable, s),
                    SchurResponse::from_schur(&red, &sr),
                )?;
                hinf_norm_with(&err_sys, &resp, 1e-9)?
            }
            None => hinf_norm(&err_sys, 1e-9)?,
        })
    } else {
        None
    };
    let kept_states = rest.as_ref().map_or(0, |r| r.order());
    let reduced = match &rest {
        Some(r) if r.order() > 0 => parallel(&red, r),
        _ => red,
    };
    let (passivity, passivity_not_tested) = if !measure.passivity {
        (None, Some("not asked for".to_string()))
    } else if reduced.inputs() != reduced.outputs() {
        (
            None,
            Some(format!(
                "the system is not square ({} inputs, {} outputs)",
                reduced.inputs(),
                reduced.outputs()
            )),
        )
    } else if kept_states > 0 {
        (
            None,
            Some(format!(
                "{kept_states} kept states on or right of the imaginary axis: the state-space test needs a stable model"
            )),
        )
    } else {
        match passivity_verdict(&reduced) {
            Ok(v) => (Some(v), None),
            Err(
                e
                @ (ReductionError::MarginallyStable { .. } | ReductionError::Factorization { .. }),
            ) => (None, Some(e.to_string())),
            Err(e) => return Err(e),
        }
    };
    let stable_reduced = kept_states == 0
        && (reduced.order() == 0 || real_schur(&reduced.A).is_ok_and(|s| check_stable(&s).is_ok()));
    Ok(ReductionReport {
        method: opts.method,
        order,
        minimal_order,
        rank_tolerance: tol,
        kept_states,
        reduced_states: reduced.order(),
        order_reason: OrderReason::of(opts.order, &hsv, order),
        stable: stable_reduced,
        hsv,
        pr_values,
        error_bound: bound,
        error_bound_kind: if opts.method == ReductionMethod::PositiveRealBalanced {
            BoundKind::InverseHinf
        } else {
            BoundKind::Hinf
        },
        hinf_error,
        inverse_hinf_error,
        passivity,
        passivity_not_tested,
        reduced,
    })
}

/// A reduced transfer function: the report of [`reduce_report`] on a realization of `G(s)`,
/// and the reduced `G_r(s)` with the polynomial part of an improper `G` added back.
#[derive(Debug, Clone)]
pub struct ReducedFunction {
    /// The reduced model, its Hankel singular values, bounds and what was measured.
    pub report: ReductionReport,
    /// `G_r(s)`, `f64` coefficients (the reduction is numerical).
    pub function: RationalFunction<f64>,
}

/// Reduces the transfer function `g` (`f64` coefficients): `g` is realized in controllable
/// canonical form (its polynomial part, when improper, kept aside), reduced by
/// [`reduce_report`] measuring what `measure` asks for, and converted back.
///
/// ```
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::reduction::{
///     reduce_transfer_function, MeasureOptions, OrderChoice, ReductionMethod, ReduceOptions,
/// };
///
/// // (s + 4)(s + 3) / ((s + 2)(s + 6)(s + 20)) keeps its dominant pole pair at order 2.
/// let g = RationalFunction::new(
///     Poly::from_descending(vec![1.0, 7.0, 12.0]),
///     Poly::from_descending(vec![1.0, 28.0, 172.0, 240.0]),
/// )?;
/// let opts = ReduceOptions {
///     order: OrderChoice::Fixed(2),
///     method: ReductionMethod::Balanced,
///     stable_part_only: false,
/// };
/// let r = reduce_transfer_function(&g, &opts, &MeasureOptions::default())?;
/// assert_eq!(r.function.den().degree(), Some(2));
/// // One state discarded: the error attains the bound 2 sigma_3 (Glover 1984).
/// let measured = r.report.hinf_error.expect("measured by default");
/// assert!((measured.value - r.report.error_bound).abs() <= 1e-9 * r.report.error_bound);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn reduce_transfer_function(
    g: &RationalFunction<f64>,
    opts: &ReduceOptions,
    measure: &MeasureOptions,
) -> Result<ReducedFunction, ReductionError> {
    reduce_transfer_function_with(g, opts, measure, false)
}

/// [`reduce_transfer_function`] with the margin of [`reduce_report_with`].
pub(crate) fn reduce_transfer_function_with(
    g: &RationalFunction<f64>,
    opts: &ReduceOptions,
    measure: &MeasureOptions,
    proven_stable: bool,
) -> Result<ReducedFunction, ReductionError> {
    let num = g.num().descending();
    let den = g.den().descending();
    let (sys, poly) = StateSpace::from_transfer_function(&num, &den)?;
    let report = reduce_report_with(&sys, opts, measure, proven_stable)?;
    let (nr, dr) = report.reduced.to_transfer_function()?;
    let num_r = if poly.is_empty() {
        nr
    } else {
        let mut prod = super::balanced_poly_mul(&poly, &dr);
        let off = prod.len() - nr.len();
        for (k, c) in nr.iter().enumerate() {
            prod[off + k] += c;
        }
        prod
    };
    let function = RationalFunction::new(Poly::from_descending(num_r), Poly::from_descending(dr))
        .map_err(|_| ReductionError::ZeroDenominator)?;
    Ok(ReducedFunction { report, function })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::balanced::tests::flagship_za;

    /// `reduce_transfer_function` on descending coefficients, measuring everything; the report
    /// and the reduced numerator and denominator, descending.
    pub(super) fn reduce_tf(
        num: &[f64],
        den: &[f64],
        opts: &ReduceOptions,
    ) -> Result<(ReductionReport, Vec<f64>, Vec<f64>), ReductionError> {
        let g = RationalFunction::new(
            Poly::from_descending(num.to_vec()),
            Poly::from_descending(den.to_vec()),
        )
        .map_err(|_| ReductionError::ZeroDenominator)?;
        let r = reduce_transfer_function(&g, opts, &MeasureOptions::default())?;
        Ok((
            r.report,
            r.function.num().descending(),
            r.function.den().descending(),
        ))
    }

    #[test]
    fn flagship_through_the_entry_point() {
        let (num, den) = flagship_za();
        let opts = ReduceOptions {
            order: OrderChoice::FirstGap(5.0),
            method: ReductionMethod::Balanced,
            stable_part_only: false,
        };
        let (out, n2, d2) = reduce_tf(&num, &den, &opts).unwrap();
        assert_eq!(out.order, 2);
        assert_eq!((n2.len(), d2.len()), (3, 3));
        assert!(out.hinf_error.unwrap().value <= out.error_bound);
        assert!(out.passivity.unwrap().positive_real);
        let opts = ReduceOptions {
            method: ReductionMethod::PositiveRealBalanced,
            ..opts
        };
        let (out, _, _) = reduce_tf(&num, &den, &opts).unwrap();
        assert!(out.passivity.unwrap().positive_real);
        assert!(out.inverse_hinf_error.unwrap().value <= out.error_bound);
    }

    #[test]
    fn improper_impedance_with_a_pole_at_zero() {
        // Zp + 1/((s+1)(s+2)) with Zp = Jt s + B + kh/s: polynomial part Jt s, a pole at 0 kept,
        // the stable part of order 2 reduced to 1.
        let (jt, b, kh) = (2.0, 3.0, 5.0);
        // Z = (Jt s^2 + B s + kh)/s + 1/(s^2 + 3s + 2) over s (s^2 + 3 s + 2).
        let zp_num = [jt, b, kh];
        let q = [1.0, 3.0, 2.0];
        let mut num = crate::reduction::balanced_poly_mul(&zp_num, &q);
        let l = num.len();
        num[l - 2] += 1.0;
        let den = crate::reduction::balanced_poly_mul(&[1.0, 0.0], &q);
        let opts = ReduceOptions {
            order: OrderChoice::Fixed(1),
            method: ReductionMethod::Balanced,
            stable_part_only: false,
        };
        assert!(matches!(
            reduce_tf(&num, &den, &opts),
            Err(ReductionError::MarginallyStable { .. })
        ));
        let opts = ReduceOptions {
            stable_part_only: true,
            ..opts
        };
        let (out, n2, d2) = reduce_tf(&num, &den, &opts).unwrap();
        assert_eq!(out.kept_states, 1);
        assert_eq!(out.reduced.order(), 2);
        assert_eq!(d2.len(), 3);
        assert_eq!(n2.len(), 4, "improper again: degree 3 over degree 2");
        assert!((n2[0] - jt).abs() < 1e-9);
        // Large w: Z ~ Jt s + B; small w: Z ~ kh / s.
        let z = |w: f64| {
            let s = faer::c64::new(0.0, w);
            crate::reduction::state_space::poly_eval(&n2, s)
                / crate::reduction::state_space::poly_eval(&d2, s)
        };
        assert!(((z(1e-4) * faer::c64::new(0.0, 1e-4)).re - kh).abs() < 1e-2);
        assert!((z(1e4).re - b).abs() < 1e-2);
    }
}

#[cfg(test)]
mod snapshots {
    use super::*;
    use crate::reduction::balanced::tests::flagship_za;

    fn fmt(v: &[f64]) -> String {
        v.iter()
            .map(|x| format!("{x:.4e}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The flagship Za (exact coefficients in f64) and its order-2 reductions by the three
    /// methods, at four significant digits. Compare eq. 53: (1.702e5 s^2 + 2.192e6 s +
    /// 6.498e5)/(s^2 + 0.7527 s + 0.4306), computed by the report from its rounded eq. 51.
    #[test]
    fn flagship_reductions_snapshot() {
        let (num, den) = flagship_za();
        let mut out = String::new();
        for method in [
            ReductionMethod::Balanced,
            ReductionMethod::MatchDc,
            ReductionMethod::PositiveRealBalanced,
        ] {
            let opts = ReduceOptions {
                order: OrderChoice::Fixed(2),
                method,
                stable_part_only: false,
            };
            let (o, n2, d2) = super::tests::reduce_tf(&num, &den, &opts).unwrap();
            out.push_str(&format!(
                "{method:?}\n  hsv [{}]\n  num [{}]\n  den [{}]\n  bound {:.4e} hinf_error {:.4e} positive_real {}\n",
                fmt(&o.hsv),
                fmt(&n2),
                fmt(&d2),
                o.error_bound,
                o.hinf_error.unwrap().value,
                o.passivity.as_ref().map(|p| p.positive_real).unwrap_or(false)
            ));
        }
        insta::assert_snapshot!(out);
    }
}
