//! The exact entry of the transfer-function reduction: what the exact coefficients decide before
//! the numerical work.
//!
//! A function with exact (rational) coefficients, as every expression of the language has,
//! needs no `f64` test for where its poles lie: the square-free decomposition of the
//! denominator, `D = prod_i f_i^i` ([`Poly::square_free`]), gives the multiplicity of every
//! pole, and the exact Routh-Hurwitz test of [`crate::passivity::routh::hurwitz_test`] counts
//! the roots in the open right half plane and on the imaginary axis. [`reduce_exact_function`]
//! decides both first, then runs [`reduce_transfer_function`] on the `f64` image:
//!
//! - a pole of multiplicity above [`crate::limits::MAX_POLE_MULTIPLICITY`] is refused as a
//!   [`ReductionError::Limit`]: an `f64` state space of a pole of multiplicity `m` has
//!   eigenvalues scattered about it by about `eps^(1/m)` relative (0.2 at `m = 20`, beyond the
//!   imaginary axis for large `m`), so balanced truncation would see other poles than the
//!   function's;
//! - a denominator that is not strictly Hurwitz is [`ReductionError::NotStable`] with the exact
//!   counts (unless the stable part alone is reduced, which the numerical decomposition does);
//! - a strictly Hurwitz denominator is never called marginal or unstable. Its sign being known,
//!   the numerical eigenvalue test is made per pole, relative to the pole
//!   (`Re p < -STABILITY_TOL |p|`,
//!   [`crate::reduction::schur::RealSchur::with_proven_stability`]) rather than against the
//!   solver's absolute rounding error `64 eps |A|`: `1/((s + 1e-8)(s + 1e8))`, whose slow pole
//!   is below that absolute margin (`1.4e-6`), is reduced, and its order-1 model
//!   keeps the dominant pole `-1e-8`. When even the relative test cannot tell a computed pole
//!   from the axis, the error is [`ReductionError::IllConditioned`], which says that the system
//!   is stable and why `f64` cannot reduce it.
//!
//! The exact tests run on the denominator only; their cost is that of a gcd and a Routh array
//! (or its Hermite-Biehler certificate) of the degree of the function. The half planes are
//! decided exactly up to degree [`EXACT_HURWITZ_MAX_DEGREE`]; above it the numerical eigenvalue
//! test alone decides, as for a state-space input.

use super::ReductionError;
use super::{MeasureOptions, ReduceOptions, ReducedFunction};
use crate::limits::{LimitExceeded, MAX_POLE_MULTIPLICITY};
use crate::number::Rational;
use crate::passivity::routh::{hurwitz_test, HurwitzClass};
use crate::poly::{Poly, RationalFunction};
use serde::Serialize;

/// Where the poles of an exact function lie, decided exactly.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ExactStability {
    /// The largest multiplicity of a pole (0 for a polynomial).
    pub max_multiplicity: usize,
    /// The degree of the square-free factor holding the poles of that multiplicity.
    pub multiple_factor_degree: usize,
    /// Poles in the open right half plane, with multiplicity.
    pub right_half_plane: usize,
    /// Poles on the imaginary axis (0 included), with multiplicity.
    pub imaginary_axis: usize,
    /// Whether the half planes were decided (the degree is at most
    /// [`EXACT_HURWITZ_MAX_DEGREE`]); when not, the counts are 0 and the numerical test decides.
    pub decided: bool,
}

/// The largest degree of a denominator whose half planes [`exact_stability`] decides exactly.
/// The exact Routh array (or its Hermite-Biehler certificate) of a product of 200 first-order
/// factors takes longer than the reduction's budget of seconds; up to this degree it takes
/// milliseconds.
pub const EXACT_HURWITZ_MAX_DEGREE: usize = 40;

impl ExactStability {
    /// Whether every pole lies in the open left half plane.
    pub fn is_stable(&self) -> bool {
        self.decided && self.right_half_plane == 0 && self.imaginary_axis == 0
    }

    /// Whether some pole is proven to lie on or right of the imaginary axis.
    pub fn is_not_stable(&self) -> bool {
        self.right_half_plane > 0 || self.imaginary_axis > 0
    }
}

/// Decides the multiplicities and the half planes of the roots of `den` exactly, refusing a
/// multiplicity above [`MAX_POLE_MULTIPLICITY`] before the Routh test; the half planes only up
/// to [`EXACT_HURWITZ_MAX_DEGREE`].
pub fn exact_stability(den: &Poly<Rational>) -> Result<ExactStability, ReductionError> {
    let (mut max_multiplicity, mut multiple_factor_degree) = (0, 0);
    if den.degree_or_zero() > 0 {
        // Coprime with its derivative: square-free, every pole simple (a fast modular test).
        let simple = den.gcd(&den.derivative()).degree_or_zero() == 0;
        if simple {
            max_multiplicity = 1;
            multiple_factor_degree = den.degree_or_zero();
        } else {
            for (f, k) in den.square_free() {
                if k > max_multiplicity {
                    max_multiplicity = k;
                    multiple_factor_degree = f.degree_or_zero();
                }
            }
        }
    }
    if max_multiplicity > MAX_POLE_MULTIPLICITY {
        return Err(ReductionError::Limit(LimitExceeded::new(
            format!(
                "the multiplicity of a pole (of {multiple_factor_degree} distinct pole(s) of \
                 the denominator; in f64 a pole of multiplicity m scatters by about eps^(1/m), \
                 so balanced truncation would not see it)"
            ),
            max_multiplicity,
            MAX_POLE_MULTIPLICITY,
            "cauer::limits::MAX_POLE_MULTIPLICITY",
        )));
    }
    let (mut right_half_plane, mut imaginary_axis) = (0, 0);
    if den.degree_or_zero() > EXACT_HURWITZ_MAX_DEGREE {
        return Ok(ExactStability {
            max_multiplicity,
            multiple_factor_degree,
            right_half_plane,
            imaginary_axis,
            decided: false,
        });
    }
    if den.degree_or_zero() > 0 {
        let table = hurwitz_test(den.ascending()).map_err(|_| ReductionError::ZeroDenominator)?;
        if table.class != HurwitzClass::StrictlyHurwitz {
            right_half_plane = table.right_half_plane_roots;
            imaginary_axis = table.imaginary_axis_roots;
            if right_half_plane == 0 && imaginary_axis == 0 {
                // The array proved "not strictly Hurwitz" without counting: a root on the axis.
                imaginary_axis = 1;
            }
        }
    }
    Ok(ExactStability {
        max_multiplicity,
        multiple_factor_degree,
        right_half_plane,
        imaginary_axis,
        decided: true,
    })
}

/// Reduces a function with exact coefficients: the poles are classified exactly
/// ([`exact_stability`]), then the `f64` image is reduced by [`reduce_transfer_function`].
///
/// ```
/// use cauer::number::Rational;
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::reduction::{
///     reduce_exact_function, MeasureOptions, OrderChoice, ReductionMethod, ReduceOptions,
///     ReductionError,
/// };
///
/// let q = |n: i64| Rational::from_integer(n.into());
/// // 1/((s + 1)(s + 2)(s - 3)): one exact root in the right half plane.
/// let den = &(&Poly::from_ascending(vec![q(1), q(1)]) * &Poly::from_ascending(vec![q(2), q(1)]))
///     * &Poly::from_ascending(vec![q(-3), q(1)]);
/// let g = RationalFunction::new(Poly::constant(q(1)), den)?;
/// let opts = ReduceOptions {
///     order: OrderChoice::Fixed(1),
///     method: ReductionMethod::Balanced,
///     stable_part_only: false,
/// };
/// let err = reduce_exact_function(&g, &opts, &MeasureOptions::default()).unwrap_err();
/// assert!(matches!(err, ReductionError::NotStable { right_half_plane: 1, imaginary_axis: 0 }));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn reduce_exact_function(
    g: &RationalFunction<Rational>,
    opts: &ReduceOptions,
    measure: &MeasureOptions,
) -> Result<ReducedFunction, ReductionError> {
    let stability = exact_stability(g.den())?;
    if stability.is_not_stable() && !opts.stable_part_only {
        return Err(ReductionError::NotStable {
            right_half_plane: stability.right_half_plane,
            imaginary_axis: stability.imaginary_axis,
        });
    }
    let gf = g.map_f64();
    // Proven stable exactly: the f64 test of each pole is relative to the pole (a slow pole
    // beside a fast one is not refused for the fast one's scale).
    let reduced =
        super::reduce::reduce_transfer_function_with(&gf, opts, measure, stability.is_stable());
    match reduced {
        Err(ReductionError::MarginallyStable { re, im } | ReductionError::Unstable { re, im })
            if stability.is_stable() =>
        {
            let (small, large) = pole_moduli(g.den());
            Err(ReductionError::IllConditioned {
                re,
                im,
                reason: format!(
                    "its distance from the axis is below the relative margin {:e} of its modulus \
                     (`STABILITY_TOL`; the poles range in modulus from about {small:.3e} to \
                     {large:.3e} rad/s); reduce the slow and the fast part separately, or rescale \
                     time",
                    super::lyapunov::STABILITY_TOL
                ),
            })
        }
        other => other,
    }
}

/// Bounds of the moduli of the roots of `den` from its coefficients (Cauchy's bounds of `D` and
/// of its reversal), as `f64`: `(lower, upper)`.
fn pole_moduli(den: &Poly<Rational>) -> (f64, f64) {
    let c: Vec<f64> = den.ascending_f64();
    let n = c.len().saturating_sub(1);
    if n == 0 {
        return (0.0, 0.0);
    }
    let lead = c[n].abs();
    let upper = 1.0 + c[..n].iter().fold(0.0f64, |m, x| m.max(x.abs())) / lead;
    let first = c.iter().position(|x| *x != 0.0).unwrap_or(0);
    let low = c[first].abs();
    let lower = if first == n {
        0.0
    } else {
        low / (low + c[first + 1..].iter().fold(0.0f64, |m, x| m.max(x.abs())))
    };
    (lower, upper)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduction::OrderChoice;

    fn q(n: i64) -> Rational {
        Rational::from_integer(n.into())
    }

    fn linear(a: Rational) -> Poly<Rational> {
        Poly::from_ascending(vec![a, q(1)])
    }

    fn opts(order: usize) -> ReduceOptions {
        ReduceOptions {
            order: OrderChoice::Fixed(order),
            method: crate::reduction::ReductionMethod::Balanced,
            stable_part_only: false,
        }
    }

    #[test]
    fn a_slow_stable_pole_is_never_called_marginal() {
        // 1/((s + 1e-8)(s + 1e8)), exactly.
        let small = Rational::new(1.into(), 100_000_000.into());
        let den = &linear(small.clone()) * &linear(q(100_000_000));
        let g = RationalFunction::new(Poly::constant(q(1)), den).unwrap();
        let s = exact_stability(g.den()).unwrap();
        assert!(s.is_stable());
        // Proven stable, it is reduced (the f64 test is relative to each pole), and the order-1
        // model keeps the dominant pole -1e-8 with the DC gain 1 of G.
        let r = reduce_exact_function(&g, &opts(1), &MeasureOptions::default()).unwrap();
        let den = r.function.den().ascending().to_vec();
        assert_eq!(den.len(), 2);
        let pole = -den[0] / den[1];
        assert!((pole / -1e-8 - 1.0).abs() < 1e-6, "{pole:e}");
        let dc = r.function.eval_jw(0.0);
        assert!((dc.re - 1.0).abs() < 1e-6 && dc.im == 0.0, "{dc}");
        // The balanced-truncation bound 2 sigma_2 covers the error, which is about 1e-16 of
        // the norm |G|_inf = 1 (the fast pole's share).
        let bound = r.report.error_bound;
        assert!(bound < 1e-6, "{bound:e}");
        for w in [0.0, 1e-9, 1e-8, 1e-6, 1.0, 1e8, 1e10] {
            let e = (g.map_f64().eval_jw(w) - r.function.eval_jw(w)).norm();
            assert!(e <= bound * (1.0 + 1e-6) + 1e-12, "{w}: {e:e} > {bound:e}");
        }
        // Three poles over twelve decades reduce to the two slow ones.
        let den = &(&linear(small.clone()) * &linear(q(1))) * &linear(q(1_000_000));
        let g = RationalFunction::new(Poly::constant(q(1_000_000)), den).unwrap();
        let r = reduce_exact_function(&g, &opts(2), &MeasureOptions::default()).unwrap();
        let mut poles: Vec<f64> = crate::poly::roots(r.function.den())
            .iter()
            .map(|p| p.re)
            .collect();
        poles.sort_by(f64::total_cmp);
        assert!((poles[0] + 1.0).abs() < 1e-6 && (poles[1] / -1e-8 - 1.0).abs() < 1e-6);
        // The margin is relative, not absent: a pole 1e-20 of its modulus from the axis is
        // still refused, as ill-conditioned (stable, exactly).
        let den =
            &Poly::from_ascending(vec![q(1), Rational::new(1.into(), 10.into()).pow(20), q(1)])
                * &linear(q(2));
        let g = RationalFunction::new(Poly::constant(q(1)), den).unwrap();
        let e = reduce_exact_function(&g, &opts(1), &MeasureOptions::default()).unwrap_err();
        let text = e.to_string();
        assert!(matches!(e, ReductionError::IllConditioned { .. }), "{text}");
        assert!(
            text.contains("stable (exact") && text.contains("STABILITY_TOL"),
            "{text}"
        );
    }

    #[test]
    fn a_pole_of_high_multiplicity_is_a_named_limit() {
        let mut den = Poly::constant(q(1));
        for _ in 0..(MAX_POLE_MULTIPLICITY + 1) {
            den = &den * &linear(q(1));
        }
        let err = exact_stability(&den).unwrap_err();
        assert!(
            err.to_string()
                .contains("cauer::limits::MAX_POLE_MULTIPLICITY"),
            "{err}"
        );
        // At the limit the multiplicity is accepted and the pole is stable.
        let mut den = Poly::constant(q(1));
        for _ in 0..4 {
            den = &den * &linear(q(1));
        }
        let s = exact_stability(&den).unwrap();
        assert_eq!((s.max_multiplicity, s.multiple_factor_degree), (4, 1));
        assert!(s.is_stable());
    }

    #[test]
    fn axis_and_right_half_plane_roots_are_counted_exactly() {
        // s (s^2 + 1) (s + 2): three roots on the axis.
        let den = &(&Poly::from_ascending(vec![q(0), q(1)])
            * &Poly::from_ascending(vec![q(1), q(0), q(1)]))
            * &linear(q(2));
        let s = exact_stability(&den).unwrap();
        assert_eq!((s.right_half_plane, s.imaginary_axis), (0, 3));
        // (s - 1e-9) (s + 1e9): a right-half-plane root a numerical test could miss.
        let tiny = Rational::new((-1).into(), 1_000_000_000.into());
        let den = &linear(tiny) * &linear(q(1_000_000_000));
        let g = RationalFunction::new(Poly::constant(q(1)), den).unwrap();
        let err = reduce_exact_function(&g, &opts(1), &MeasureOptions::default()).unwrap_err();
        assert!(
            matches!(
                err,
                ReductionError::NotStable {
                    right_half_plane: 1,
                    ..
                }
            ),
            "{err}"
        );
    }
}
