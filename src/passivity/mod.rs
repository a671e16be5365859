//! Exact positive-real tests with certificates (layer 5; report appendix E).
//!
//! A one-port impedance `Z(s)` is realizable with passive elements iff it is *positive real*:
//! real for real `s`, analytic with `Re Z >= 0` in `Re s > 0`. For rational `Z = N/D` that is the
//! list of conditions in [`oneport`] (Guillemin's form of appendix E.1), each decided exactly over
//! the rationals: the imaginary-axis poles and their residues through the gcd of the even and odd
//! parts of `D`, the right half plane through an exact Routh array ([`routh`]), and
//! `Re Z(jw) >= 0` through the polynomial `P(w^2) = Re[N(jw) conj D(jw)]` of appendix E.2, whose
//! positive roots and their multiplicities come from a square-free decomposition and
//! Descartes/Vincent-Collins-Akritas isolation ([`crate::poly::realroot`]). The report's
//! "Strum's theorem" condition (E.2) is this one: `P` may have positive roots of even multiplicity
//! (`Re Z` touching zero) but none of odd multiplicity. Its quick screen, `N + D` strictly
//! Hurwitz, is necessary but not sufficient; it is reported alongside.
//!
//! Every verdict carries its certificate (the polynomial `P`, the isolating intervals of its
//! positive roots, a Sturm sequence when the degree is small, the Routh arrays, the axis poles
//! with their residues) and, on failure, every [`FailureReason`] found with a witness: a rational
//! frequency with the exact negative value of `Re Z`, or the location of a right-half-plane pole.
//!
//! Floating-point input is tested **exactly as the rationals its `f64` coefficients are**
//! ([`crate::number::rational_from_f64`]); the report says so ([`PositiveRealReport::from_f64`]).
//! A float function that is positive real only up to rounding is therefore judged on its
//! rounded values, which is the honest answer for those coefficients.
//!
//! Two-ports (appendix E.3) are in [`twoport`]: the poles and residue matrices of the elements and
//! the Hermitian part on the axis, positive semidefinite for all `w` exactly via its diagonal and
//! determinant polynomials.
//!
//! # References
//! - E. A. Guillemin, *Synthesis of Passive Networks*, Wiley 1957.
//! - M. E. Van Valkenburg, *Introduction to Modern Network Synthesis*, Wiley 1960, ch. 4 and 9.
//! - G. E. Collins and A. G. Akritas, "Polynomial real root isolation using Descartes' rule of
//!   signs", SYMSAC 1976.
//! - The report, appendix E.

pub mod oneport;
pub mod render;
pub mod routh;
pub mod twoport;

pub use oneport::{
    AxisPoint, AxisPole, FailureReason, PassivityError, PoleWitness, PositiveRealReport,
    RealPartCertificate,
};
pub use routh::{routh_array, HurwitzClass, RouthError, RouthEvent, RouthTable};
pub use twoport::{is_positive_real_matrix, TwoPortFailure, TwoPortPassivityReport};

use crate::limits::{LimitExceeded, MAX_POSITIVITY_COST};
use crate::number::{rational_from_f64, Rational};
use crate::poly::{Poly, RationalFunction};

/// The estimated cost of the exact positive-real test of `z`: its degree `n` (the larger of
/// numerator and denominator) times the larger of `n` and the bit size `b` of its largest integer
/// coefficient (numerator and denominator each scaled to coprime integers). The Routh arrays,
/// the square-free decomposition and the root isolation of the degree-`2n` real-part polynomial
/// work on numbers of about `n + b` bits, and their time grows about as the square of this
/// estimate: `(s+1)^100/(s+2)^100` (cost 16,000) takes about a second in a release build,
/// `(s+1)^200/(s+2)^200` (cost 64,000) twenty.
pub fn positivity_cost(z: &RationalFunction<Rational>) -> usize {
    let n = z.num().degree_or_zero().max(z.den().degree_or_zero());
    let b = coefficient_bits(z.num()).max(coefficient_bits(z.den()));
    n.saturating_mul(n.max(b))
}

/// The bit size of the largest coefficient of `p` scaled to coprime integers (0 for `p = 0`).
pub fn coefficient_bits(p: &Poly<Rational>) -> usize {
    p.to_integer_primitive()
        .iter()
        .map(|c| c.bits() as usize)
        .max()
        .unwrap_or(0)
}

/// Refuses `z` before its exact positive-real test when [`positivity_cost`] is above
/// [`MAX_POSITIVITY_COST`], saying its degree and coefficient size.
pub fn check_positivity_cost(z: &RationalFunction<Rational>) -> Result<(), LimitExceeded> {
    let cost = positivity_cost(z);
    if cost <= MAX_POSITIVITY_COST {
        return Ok(());
    }
    let n = z.num().degree_or_zero().max(z.den().degree_or_zero());
    Err(LimitExceeded::new(
        format!(
            "the cost of the exact positive-real test of a function of degree {n} \
             (degree times the larger of degree and coefficient bits; lower the degree, or \
             cancel or reduce it first)"
        ),
        cost,
        MAX_POSITIVITY_COST,
        "cauer::limits::MAX_POSITIVITY_COST",
    ))
}

/// Decides exactly whether the impedance `z` is positive real.
///
/// A failed test comes with its witnesses. `Z = (s - 1)/(s + 1)` has its only pole in the left
/// half plane, but `Re Z(jw) = (w^2 - 1)/(w^2 + 1)` is negative below 1 rad/s; the report names
/// an exact rational frequency where it is, with the exact value there:
///
/// ```
/// use cauer::number::{rat, rational_to_f64};
/// use cauer::passivity::{is_positive_real, FailureReason};
/// use cauer::poly::{Poly, RationalFunction};
///
/// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
/// let z = RationalFunction::new(p(&[1, -1]), p(&[1, 1])).unwrap();
/// let report = is_positive_real(&z);
/// assert!(!report.positive_real);
/// let (omega, value) = report
///     .reasons
///     .iter()
///     .find_map(|r| match r {
///         FailureReason::NegativeRealPart { omega, value } => Some((omega.clone(), value.clone())),
///         _ => None,
///     })
///     .expect("a frequency where Re Z(jw) < 0");
/// assert!(value < rat(0));
/// // The witness checks out: (w^2 - 1)/(w^2 + 1) at the frequency found.
/// let w2 = &omega * &omega;
/// assert_eq!(value, (&w2 - rat(1)) / (&w2 + rat(1)));
/// let re = z.eval_jw(rational_to_f64(&omega)).re;
/// assert!((re - rational_to_f64(&value)).abs() < 1e-12);
/// ```
pub fn is_positive_real(z: &RationalFunction<Rational>) -> PositiveRealReport {
    oneport::positive_real_parts(z.num().ascending(), z.den().ascending())
        .expect("a rational function has a nonzero denominator")
}

/// Decides exactly whether `num / den` is positive real, cancelling (and reporting) a common
/// factor of the two.
pub fn is_positive_real_fraction(
    num: &Poly<Rational>,
    den: &Poly<Rational>,
) -> Result<PositiveRealReport, PassivityError> {
    oneport::positive_real_parts(num.ascending(), den.ascending())
}

/// Decides whether a floating-point impedance is positive real, testing exactly the rationals its
/// coefficients are.
pub fn is_positive_real_f64(
    z: &RationalFunction<f64>,
) -> Result<PositiveRealReport, PassivityError> {
    let exact = |p: &Poly<f64>| -> Result<Vec<Rational>, PassivityError> {
        p.ascending()
            .iter()
            .map(|&c| rational_from_f64(c).map_err(|_| PassivityError::NotFinite { value: c }))
            .collect()
    };
    let mut report = oneport::positive_real_parts(&exact(z.num())?, &exact(z.den())?)?;
    report.from_f64 = true;
    Ok(report)
}
