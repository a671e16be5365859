//! Two-port synthesis: a voltage transfer function realized as a doubly terminated LC ladder
//! (Darlington's insertion-loss synthesis).
//!
//! The problem: given `H(s) = V2 / Es = N(s) / D(s)`, the transfer from the EMF of a source
//! with internal resistance `R1` to the voltage across a load `R2`, find a lossless ladder
//! between them. The power delivered to the load is at most the available power of the source,
//! `|V2|^2 / R2 <= |Es|^2 / (4 R1)`, so `|H(jw)|^2 <= R2 / (4 R1)`, and the lossless two-port
//! reflects the rest (Feldtkeller's equation):
//!
//! $$
//! |S_{11}(j\omega)|^2 = 1 - \frac{4 R_1}{R_2} |H(j\omega)|^2 .
//! $$
//!
//! On `s -> -s` this is `S11(s) S11(-s) = q(s) / (D(s) D(-s))` with the even polynomial
//! `q = D D* - (4 R1 / R2) N N*` (`p*(s) = p(-s)`). Any `F` with `F F* = q` gives a bounded-real
//! `S11 = F / D` (Belevitch), and the input impedance of the ladder terminated in `R2` is
//!
//! $$
//! Z_{in} = R_1 \frac{1 + S_{11}}{1 - S_{11}} = R_1 \frac{D + F}{D - F},
//! $$
//!
//! positive real, whose real part on the axis, `R1 (D D* - F F*) / |D - F|^2`, vanishes exactly
//! at the transmission zeros (the zeros of `N`). [`factor_reflection`] factors `q` exactly where
//! it can: `q(s) = Q(s^2)`, `Q = c x^m prod g_i^i` (square-free decomposition), each even power
//! `g_i^(2k)` gives `g_i(s^2)^k`, `x^m` gives `s^m`; what is left, a square-free `g` with no
//! root on the negative real axis, is split by its roots in `s` into a left- or right-half-plane
//! factor ([`spectral::half_plane_factor`], both offered by [`Half`]), computed in high precision
//! and rounded once (the rounding is stated in the result). The ladder is then extracted from
//! `Z_in` ([`extract`]): Cauer's full pole removal for the zeros at infinity and at zero, zero
//! shifting and a resonator for each finite zero on the `jw` axis.
//!
//! **Verified** means: the ladder's transfer is recomputed from its element values
//! ([`Ladder::response`], exact) and compared with `H` by the relative coefficient error of
//! [`crate::realization::coefficient_error`]: zero ([`TwoPortVerification::exact`]) when the
//! values are exact, and at most [`TWO_PORT_TOLERANCE`] when a spectral factor was rounded. The
//! ladder's input impedance is certified positive real by the exact test of
//! [`crate::passivity`].
//!
//! Prototypes (Butterworth, Chebyshev I and II, elliptic, Bessel), frequency transformations and
//! impedance scaling are in [`prototype`]; the elliptic functions in `f64` in [`elliptic`].
//!
//! # References
//! - S. Darlington, "Synthesis of reactance 4-poles which produce prescribed insertion loss
//!   characteristics", J. Math. Phys. 18 (1939).
//! - V. Belevitch, "Classical Network Theory", Holden-Day (1968).
//! - E. A. Guillemin, "Synthesis of Passive Networks", Wiley (1957), ch. 11.
//! - G. C. Temes and J. W. LaPatra, "Introduction to Circuit Synthesis and Design" (1977).
//! - R. Saal and E. Ulbrich, "On the design of filters by synthesis", IRE Trans. CT-5 (1958).

pub mod elliptic;
pub mod extract;
pub mod ladder;
pub mod prototype;
pub mod spectral;
#[cfg(test)]
mod tests;

pub use ladder::{Arm, Ladder, LadderResponse, Placement};
pub use spectral::{Half, SpectralError};

use crate::limits::LimitExceeded;
use crate::number::{rational_to_f64, Rational};
use crate::poly::algebraic::{real_roots, RealNumber};
use crate::poly::{Poly, RationalFunction};
use extract::{Engine, Kind, Zeros};
use num_traits::{One, Signed};
use std::fmt;

type P = Poly<Rational>;

/// The bound on the relative coefficient error between the ladder's transfer and `H` when a
/// spectral factor was rounded (at [`spectral::ROUND_BITS`] bits the error is near `1e-50`).
pub const TWO_PORT_TOLERANCE: f64 = 1e-30;
/// Rounded data: a coefficient this many bits below the largest (at the frequency scale) is a
/// structural zero that the rounding left nonzero.
const DROP_BITS: i64 = 128;

/// Which end of the ladder starts with a series arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FirstArm {
    /// Prefer a shunt arm at the source (the minimum-inductor form), else a series one.
    #[default]
    Auto,
    /// A series arm at the source.
    Series,
    /// A shunt arm at the source.
    Shunt,
}

/// Options of [`darlington`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TwoPortOptions {
    /// The half plane of the reflection zeros that are not on the axis.
    pub reflection_zeros: Option<Half>,
    /// The first arm.
    pub first: FirstArm,
}

/// How the ladder's transfer was checked against `H`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TwoPortVerification {
    /// The recomputed transfer equals `H` exactly.
    pub exact: bool,
    /// The relative coefficient error (zero when exact).
    pub coefficient_error: f64,
    /// The bound it was held to.
    pub tolerance: f64,
    /// The input impedance of the ladder (load included) passed the exact positive-real test.
    pub input_impedance_positive_real: bool,
}

/// A verified doubly terminated ladder.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoPortRealization {
    /// The transfer `H = V2 / Es` that was realized.
    pub transfer: RationalFunction<Rational>,
    /// The ladder.
    pub ladder: Ladder,
    /// The reflection numerator `F` (`S11 = F / D`).
    pub reflection: P,
    /// The half plane of its zeros off the axis (`None`: every zero exact).
    pub reflection_zeros: Option<Half>,
    /// The transmission zeros placed: at infinity, at zero, finite `w^2`.
    pub zeros: Zeros,
    /// The g-values (at unit frequency) of an all-pole low-pass ladder.
    pub g_values: Option<Vec<Rational>>,
    /// The check.
    pub verification: TwoPortVerification,
    /// Every rounding made, in words (empty: none).
    pub rounding: Vec<String>,
    /// Other remarks.
    pub notes: Vec<String>,
}

/// Why a transfer function has no ladder (or the construction failed).
#[derive(Debug, Clone, PartialEq)]
pub enum DarlingtonError {
    /// A termination is not positive.
    Termination {
        /// `source` or `load`.
        which: &'static str,
        /// Its value.
        value: f64,
    },
    /// `H` is zero or improper.
    NotProper {
        /// Why.
        reason: String,
    },
    /// The denominator has roots in the closed right half plane.
    NotHurwitz {
        /// Why.
        reason: String,
    },
    /// A zero of `H` is off the imaginary axis.
    ZeroOffAxis {
        /// The zero, in words.
        zero: String,
    },
    /// A finite transmission zero `w^2` is irrational.
    IrrationalZero {
        /// Its nearest `f64`.
        w2: f64,
    },
    /// `|H|` exceeds what the terminations allow.
    GainTooHigh {
        /// The peak `|H(jw)|`, and where.
        peak: f64,
        /// Its frequency.
        omega: f64,
        /// The largest `|H|` the terminations allow, `sqrt(R2 / (4 R1))`.
        max: f64,
        /// The smallest load that would allow the peak, `4 R1 peak^2`.
        min_load: f64,
    },
    /// A ladder between these terminations cannot give this `H` (for example an even-order
    /// Chebyshev or elliptic response with equal terminations).
    TerminationMismatch {
        /// Why.
        reason: String,
        /// The loads that would work.
        loads: Vec<f64>,
    },
    /// The transmission zeros cannot all be placed in a ladder (finite zeros with none at zero
    /// or infinity, where zero shifting needs a pole).
    NotALadder {
        /// Why.
        reason: String,
    },
    /// The spectral factor failed.
    Spectral(SpectralError),
    /// A step would need a non-positive element.
    NegativeElement {
        /// The step.
        step: String,
        /// The element.
        element: &'static str,
        /// Its value.
        value: f64,
    },
    /// A structural step failed.
    Extraction(String),
    /// The ladder's transfer differs from `H`.
    VerificationFailed {
        /// The measured relative coefficient error.
        error: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The ladder's input impedance failed the positive-real test.
    NotPositiveReal,
    /// A limit.
    Limit(LimitExceeded),
    /// A prototype's parameter is out of range.
    Parameter {
        /// The parameter.
        name: &'static str,
        /// Why.
        reason: String,
    },
}

impl fmt::Display for DarlingtonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = |x: f64| crate::number::format_f64(x, 6);
        match self {
            DarlingtonError::Termination { which, value } => {
                write!(f, "the {which} resistance must be positive (it is {})", g(*value))
            }
            DarlingtonError::NotProper { reason } => write!(f, "{reason}"),
            DarlingtonError::NotHurwitz { reason } => write!(
                f,
                "the denominator of H is not strictly Hurwitz ({reason}): a passive ladder has its poles in the open left half plane"
            ),
            DarlingtonError::ZeroOffAxis { zero } => write!(
                f,
                "H has a zero {zero} off the imaginary axis; a ladder's transmission zeros lie on the jw axis, at zero or at infinity (an all-pass factor would need a lattice)"
            ),
            DarlingtonError::IrrationalZero { w2 } => write!(
                f,
                "the transmission zero at w^2 = {} is irrational; give it as a rational (for example s^2 + {})",
                g(*w2),
                g(*w2)
            ),
            DarlingtonError::GainTooHigh { peak, omega, max, min_load } => write!(
                f,
                "|H| reaches {} at w = {}, above the {} that the terminations allow (sqrt(R2/(4 R1))); scale H by {} or use a load of at least {}",
                g(*peak),
                g(*omega),
                g(*max),
                g(max / peak),
                g(*min_load)
            ),
            DarlingtonError::TerminationMismatch { reason, loads } => {
                write!(f, "{reason}")?;
                if !loads.is_empty() {
                    let l: Vec<String> = loads.iter().map(|x| g(*x)).collect();
                    write!(f, "; a load of {} would work", l.join(" or "))?;
                }
                Ok(())
            }
            DarlingtonError::NotALadder { reason } => write!(f, "{reason}"),
            DarlingtonError::Spectral(e) => write!(f, "the reflection factor: {e}"),
            DarlingtonError::NegativeElement { step, element, value } => write!(
                f,
                "{step} would need a non-positive element {element} = {}",
                g(*value)
            ),
            DarlingtonError::Extraction(e) => write!(f, "{e}"),
            DarlingtonError::VerificationFailed { error, tolerance } => write!(
                f,
                "the ladder's transfer differs from H by a relative coefficient error of {error:.3e} (tolerance {tolerance:.1e})"
            ),
            DarlingtonError::NotPositiveReal => {
                write!(f, "the ladder's input impedance failed the exact positive-real test")
            }
            DarlingtonError::Limit(e) => write!(f, "{e}"),
            DarlingtonError::Parameter { name, reason } => write!(f, "{name}: {reason}"),
        }
    }
}

impl std::error::Error for DarlingtonError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            DarlingtonError::Limit(e) => Some(e),
            _ => None,
        }
    }
}

/// A reflection numerator `F` with `F(s) F(-s) = q(s)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflectionFactor {
    /// `F`.
    pub poly: P,
    /// The roundings made (empty: `F` is exact).
    pub rounding: Vec<String>,
    /// The half plane of the numerically split zeros, if there were any.
    pub half: Option<Half>,
}

/// Factors the even polynomial `q(s)` as `F(s) F(-s)` (see the module documentation).
pub fn factor_reflection(q: &P, half: Half) -> Result<ReflectionFactor, DarlingtonError> {
    if q.is_zero() {
        return Ok(ReflectionFactor {
            poly: P::zero(),
            rounding: Vec::new(),
            half: None,
        });
    }
    if !q.odd_part().is_zero() {
        return Err(DarlingtonError::Extraction(
            "the reflection polynomial is not even in s".into(),
        ));
    }
    let big_q = q.even_in_square_root();
    let m = big_q.trailing_zeros();
    let rest = P::from_ascending(big_q.ascending()[m..].to_vec());
    let mut f = P::monomial(Rational::one(), m);
    let mut odd = P::one();
    for (g, i) in rest.square_free() {
        let gs = g.in_square();
        f = f * gs.pow((i / 2) as u32);
        if i % 2 == 1 {
            odd = odd * g;
        }
    }
    let mut rounding = Vec::new();
    let mut used = None;
    if odd.degree_or_zero() > 0 {
        let h = spectral::half_plane_factor(&odd, half).map_err(DarlingtonError::Spectral)?;
        rounding.push(format!(
            "reflection zeros off the axis ({} half plane): {}",
            half.name(),
            h.rounding()
        ));
        f = f * h.poly;
        used = Some(half);
    }
    // The constant: F F* and q must agree in their leading coefficients.
    let ff = f.clone() * f.reflect();
    let c2 = q.leading() / ff.leading();
    if !c2.is_positive() {
        return Err(DarlingtonError::Extraction(
            "the reflection polynomial is negative at infinity".into(),
        ));
    }
    let (c, exact) = spectral::sqrt_rational(&c2);
    if !exact {
        rounding.push(format!(
            "the constant of F, sqrt({}), rounded to {} bits",
            crate::number::fmt_value(&c2),
            spectral::ROUND_BITS
        ));
    }
    Ok(ReflectionFactor {
        poly: f.scale(&c),
        rounding,
        half: used,
    })
}

/// The transmission zeros of `H = N / D`: the multiplicity of `s = 0`, the finite `w^2` (which
/// must be rational), and the count at infinity.
pub fn transmission_zeros(n: &P, d: &P) -> Result<Zeros, DarlingtonError> {
    let m0 = n.trailing_zeros();
    let rest = P::from_ascending(n.ascending()[m0..].to_vec());
    if !rest.odd_part().is_zero() {
        return Err(DarlingtonError::ZeroOffAxis {
            zero: "(the numerator, after its zeros at s = 0, is not even in s)".into(),
        });
    }
    let qx = rest.even_in_square_root();
    let roots = real_roots(&qx);
    if roots.nonreal > 0 {
        return Err(DarlingtonError::ZeroOffAxis {
            zero: "(a complex root of the numerator in s^2)".into(),
        });
    }
    let mut finite = Vec::new();
    for r in &roots.roots {
        match &r.value {
            RealNumber::Rational(x) if x.is_negative() => {
                for _ in 0..r.multiplicity {
                    finite.push(-x.clone());
                }
            }
            RealNumber::Rational(x) => {
                return Err(DarlingtonError::ZeroOffAxis {
                    zero: format!(
                        "at s = +-{}",
                        crate::number::format_f64(rational_to_f64(x).sqrt(), 6)
                    ),
                })
            }
            RealNumber::Algebraic(a) => {
                let x = a.to_f64();
                if x < 0.0 {
                    return Err(DarlingtonError::IrrationalZero { w2: -x });
                }
                return Err(DarlingtonError::ZeroOffAxis {
                    zero: format!("at s = +-{}", crate::number::format_f64(x.sqrt(), 6)),
                });
            }
        }
    }
    let dd = d.degree_or_zero();
    let dn = n.degree_or_zero();
    Ok(Zeros {
        infinity: dd.saturating_sub(dn),
        zero: m0,
        finite,
    })
}

fn check_terminations(r1: &Rational, r2: &Rational) -> Result<(), DarlingtonError> {
    if !r1.is_positive() {
        return Err(DarlingtonError::Termination {
            which: "source",
            value: rational_to_f64(r1),
        });
    }
    if !r2.is_positive() {
        return Err(DarlingtonError::Termination {
            which: "load",
            value: rational_to_f64(r2),
        });
    }
    Ok(())
}

/// Checks `H`: nonzero, proper, within the degree limit, strictly Hurwitz denominator.
fn check_transfer(h: &RationalFunction<Rational>) -> Result<(), DarlingtonError> {
    if h.is_zero() {
        return Err(DarlingtonError::NotProper {
            reason: "H is zero: a ladder that transmits nothing has no elements".into(),
        });
    }
    let (dn, dd) = (h.num().degree_or_zero(), h.den().degree_or_zero());
    let limit = crate::limits::MAX_LADDER_ORDER;
    if dd > limit {
        return Err(DarlingtonError::Limit(LimitExceeded::new(
            "the degree of H's denominator",
            dd,
            limit,
            "cauer::limits::MAX_LADDER_ORDER",
        )));
    }
    if dn > dd {
        return Err(DarlingtonError::NotProper {
            reason: format!(
                "H is improper (numerator degree {dn} above denominator degree {dd}); a passive ladder's transfer is bounded"
            ),
        });
    }
    let table = crate::passivity::routh::hurwitz_test(h.den().ascending()).map_err(|e| {
        DarlingtonError::NotHurwitz {
            reason: e.to_string(),
        }
    })?;
    if !table.is_strictly_hurwitz() {
        let worst = h
            .poles()
            .into_iter()
            .max_by(|a, b| a.re.total_cmp(&b.re))
            .map(crate::number::complex_text)
            .unwrap_or_default();
        return Err(DarlingtonError::NotHurwitz {
            reason: format!("a pole at {worst}"),
        });
    }
    Ok(())
}

/// The characteristic frequency of `d`: `|d(0) / lead(d)|^(1/n)` as a power-of-two exponent.
fn scale_exponent(d: &P) -> i64 {
    let n = d.degree_or_zero();
    let c0 = rational_to_f64(&d.coeff(d.trailing_zeros()).abs());
    let cn = rational_to_f64(&d.leading().abs());
    let k = n - d.trailing_zeros();
    if k == 0 || c0 <= 0.0 || cn <= 0.0 {
        return 0;
    }
    let e = ((c0.log2() - cn.log2()) / k as f64).round();
    if e.is_finite() {
        e as i64
    } else {
        0
    }
}

/// The peak of `|H(jw)|` on a logarithmic grid around the characteristic frequency.
fn peak_gain(h: &RationalFunction<Rational>, e: i64) -> (f64, f64) {
    let f = h.map_f64();
    let w0 = 2f64.powi(e as i32);
    let mut best = (f.eval_jw(0.0).norm(), 0.0);
    for k in 0..=4000 {
        let w = w0 * 10f64.powf(-4.0 + 8.0 * k as f64 / 4000.0);
        let g = f.eval_jw(w).norm();
        if g.is_finite() && g > best.0 {
            best = (g, w);
        }
    }
    best
}

/// Realizes `H = V2 / Es` between a source `R1` and a load `R2` as a doubly terminated ladder
/// (see the module documentation).
///
/// The Butterworth response of order 3 has the rational polynomial `s^3 + 2 s^2 + 2 s + 1`;
/// between equal terminations of one ohm, `H = 1/2 / (s^3 + 2 s^2 + 2 s + 1)` is the ladder
/// `C = 1`, `L = 2`, `C = 1`, exactly:
///
/// ```
/// use cauer::number::rat;
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::realization::darlington::{darlington, TwoPortOptions};
///
/// let den = Poly::from_descending(vec![rat(2), rat(4), rat(4), rat(2)]);
/// let h = RationalFunction::new(Poly::constant(rat(1)), den).unwrap();
/// let r = darlington(&h, &rat(1), &rat(1), &TwoPortOptions::default()).unwrap();
/// assert!(r.verification.exact);
/// assert_eq!(r.g_values.unwrap(), vec![rat(1), rat(2), rat(1), rat(1)]);
/// ```
pub fn darlington(
    h: &RationalFunction<Rational>,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    check_terminations(source, load)?;
    check_transfer(h)?;
    let (n, d) = (h.num(), h.den());
    let zeros = transmission_zeros(n, d)?;
    let k = Rational::from_integer(4.into()) * source / load;
    let q = d.clone() * d.reflect() - (n.clone() * n.reflect()).scale(&k);
    // |H(jw)|^2 <= R2 / (4 R1): q(jw) >= 0 for every w, that is Q(-y) >= 0 for y >= 0.
    let e = scale_exponent(d);
    let qy = {
        let qx = q.even_in_square_root();
        P::from_ascending(
            qx.ascending()
                .iter()
                .enumerate()
                .map(|(i, c)| if i % 2 == 1 { -c.clone() } else { c.clone() })
                .collect(),
        )
    };
    let violated = if qy.is_zero() {
        false
    } else {
        qy.leading().is_negative()
            || qy.coeff(0).is_negative()
            || real_roots(&qy)
                .roots
                .iter()
                .any(|r| r.multiplicity % 2 == 1 && r.value.signum() > 0)
    };
    if violated {
        let (peak, omega) = peak_gain(h, e);
        let max = (rational_to_f64(load) / (4.0 * rational_to_f64(source))).sqrt();
        return Err(DarlingtonError::GainTooHigh {
            peak,
            omega,
            max,
            min_load: 4.0 * rational_to_f64(source) * peak * peak,
        });
    }
    let half = options.reflection_zeros.unwrap_or(Half::Left);
    let f = factor_reflection(&q, half)?;
    realize_with(h, f, zeros, source, load, options, Vec::new())
}

/// The common construction once `F` is known (`F F* = q` for the denominator `h.den()` of `h` as
/// it is stored, in normal form): both signs of `S11 = +-F/D`, the orderings of the
/// finite zeros, the termination check, the verification.
pub(crate) fn realize_with(
    h: &RationalFunction<Rational>,
    f: ReflectionFactor,
    zeros: Zeros,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
    mut rounding: Vec<String>,
) -> Result<TwoPortRealization, DarlingtonError> {
    let (n, d) = (h.num(), h.den());
    rounding.extend(f.rounding.iter().cloned());
    let rounded = !rounding.is_empty();
    let e = scale_exponent(d);
    // A high-pass problem with finite zeros (zeros at 0, none at infinity) is solved in 1/s.
    let reciprocal = zeros.infinity == 0 && zeros.zero > 0 && !zeros.finite.is_empty();
    if zeros.infinity == 0 && zeros.zero == 0 && !zeros.finite.is_empty() {
        return Err(DarlingtonError::NotALadder {
            reason: "H has finite transmission zeros but none at zero or infinity (|H(0)| and |H(inf)| are both nonzero), so zero shifting has no pole to shift from; this needs coupled coils or a lattice (for an even-order elliptic or inverse Chebyshev response use the modified type b, with a zero at infinity)".into(),
        });
    }
    let mut engine_zeros = zeros.clone();
    if reciprocal {
        engine_zeros = Zeros {
            infinity: zeros.zero,
            zero: 0,
            finite: zeros.finite.iter().map(|u| Rational::one() / u).collect(),
        };
    }
    let orders = orderings(&engine_zeros.finite);
    let mut candidates: Vec<(extract::Extracted, f64, i8)> = Vec::new();
    let mut terminations: Vec<Rational> = Vec::new();
    let mut last_error: Option<DarlingtonError> = None;
    for sign in [1i8, -1] {
        let fs = if sign > 0 {
            f.poly.clone()
        } else {
            -f.poly.clone()
        };
        let mut a = (d.clone() + fs.clone()).scale(source);
        let mut b = d.clone() - fs;
        if reciprocal {
            let deg = a.degree_or_zero().max(b.degree_or_zero());
            a = a.reverse(deg);
            b = b.reverse(deg);
        }
        for order in &orders {
            let mut engine = Engine {
                tolerance_bits: if rounded { Some(DROP_BITS) } else { None },
                scale_exponent: if reciprocal { -e } else { e },
                dropped: 0.0,
            };
            let z = Zeros {
                finite: order.clone(),
                ..engine_zeros.clone()
            };
            match engine.run(a.clone(), b.clone(), Kind::Z, &z, reciprocal) {
                Ok(x) => {
                    let matches = if rounded {
                        rational_to_f64(&((&x.termination - load).abs() / load)) < 1e-25
                    } else {
                        &x.termination == load
                    };
                    if matches {
                        candidates.push((x, engine.dropped, sign));
                    } else {
                        terminations.push(x.termination.clone());
                    }
                    break;
                }
                Err(err) => last_error = Some(err),
            }
        }
    }
    if candidates.is_empty() {
        if !terminations.is_empty() {
            let loads: Vec<f64> = terminations.iter().map(rational_to_f64).collect();
            return Err(DarlingtonError::TerminationMismatch {
                reason: format!(
                    "the ladder of this H ends in a resistance other than the load {} (the gain at the frequency where the ladder is transparent does not match the terminations)",
                    crate::number::fmt_value(load)
                ),
                loads,
            });
        }
        return Err(last_error
            .unwrap_or_else(|| DarlingtonError::Extraction("no extraction succeeded".into())));
    }
    let starts_shunt =
        |x: &extract::Extracted| x.arms.first().map(|a| a.placement) == Some(Placement::Shunt);
    let pick = match options.first {
        FirstArm::Auto | FirstArm::Shunt => candidates.iter().position(|c| starts_shunt(&c.0)),
        FirstArm::Series => candidates.iter().position(|c| !starts_shunt(&c.0)),
    }
    .unwrap_or(0);
    let (x, dropped, sign) = candidates.swap_remove(pick);
    let mut notes = Vec::new();
    if options.first != FirstArm::Auto && (options.first == FirstArm::Shunt) != starts_shunt(&x) {
        notes.push(format!(
            "no ladder of this H starts with a {} arm; this one starts with the other",
            if options.first == FirstArm::Shunt {
                "shunt"
            } else {
                "series"
            }
        ));
    }
    if dropped > 0.0 {
        rounding.push(format!(
            "the extraction set to zero coefficients that the rounding left where the transmission zeros force zeros (largest relative size {dropped:.2e})"
        ));
    }
    let mut arms = x.arms;
    if rounded {
        // The element values of a rounded construction are rounded once more, to
        // ELEMENT_BITS significant bits, so that the ladder is small exact data.
        arms = arms
            .into_iter()
            .map(|a| Arm {
                placement: a.placement,
                branch: round_network(&a.branch),
            })
            .collect();
        rounding.push(format!(
            "the extraction keeps {} significant bits; element values rounded to {ELEMENT_BITS} significant bits",
            extract::KEEP_BITS
        ));
    }
    let ladder = Ladder {
        source: source.clone(),
        arms,
        load: load.clone(),
    };
    let verification = verify_ladder(&ladder, n, d, rounded)?;
    let g_values = if zeros.zero == 0 && zeros.finite.is_empty() {
        ladder.g_values(&Rational::one())
    } else {
        None
    };
    let fpoly = if sign > 0 { f.poly } else { -f.poly };
    Ok(TwoPortRealization {
        transfer: h.clone(),
        ladder,
        reflection: fpoly,
        reflection_zeros: f.half,
        zeros,
        g_values,
        verification,
        rounding,
        notes,
    })
}

/// Significant bits of an element value of a rounded construction.
pub const ELEMENT_BITS: u64 = 256;

fn round_network(n: &crate::realization::Network) -> crate::realization::Network {
    use crate::realization::Network;
    match n {
        Network::Element(e) => {
            let mut e2 = e.clone();
            e2.value = extract::round_significant(&e.value, ELEMENT_BITS);
            Network::Element(e2)
        }
        Network::Series(v) => Network::Series(v.iter().map(round_network).collect()),
        Network::Parallel(v) => Network::Parallel(v.iter().map(round_network).collect()),
        Network::Brune(b) => Network::Brune(b.clone()),
    }
}

/// The orderings of the finite zeros to try: descending `w^2`, ascending, then the others up
/// to [`crate::limits::MAX_ZERO_ORDERINGS`].
fn orderings(u: &[Rational]) -> Vec<Vec<Rational>> {
    let mut asc = u.to_vec();
    asc.sort();
    let mut desc = asc.clone();
    desc.reverse();
    let mut out = vec![desc.clone()];
    if asc != desc {
        out.push(asc.clone());
    }
    // Every permutation of the ascending list (Heap's algorithm), bounded.
    let mut p = asc.clone();
    let n = p.len();
    let mut c = vec![0usize; n];
    let mut i = 0;
    while i < n && out.len() < crate::limits::MAX_ZERO_ORDERINGS {
        if c[i] < i {
            if i.is_multiple_of(2) {
                p.swap(0, i);
            } else {
                p.swap(c[i], i);
            }
            if !out.contains(&p) {
                out.push(p.clone());
            }
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out
}

/// Recomputes the ladder's transfer and compares it with `n / d`; certifies its input impedance.
pub fn verify_ladder(
    ladder: &Ladder,
    n: &P,
    d: &P,
    rounded: bool,
) -> Result<TwoPortVerification, DarlingtonError> {
    let resp = ladder.response();
    let err = crate::realization::coefficient_error(n, d, &resp.h_num, &resp.h_den);
    let tolerance = if rounded { TWO_PORT_TOLERANCE } else { 0.0 };
    if err > tolerance || !err.is_finite() {
        return Err(DarlingtonError::VerificationFailed {
            error: err,
            tolerance,
        });
    }
    let pr = crate::passivity::is_positive_real_fraction(&resp.v, &resp.i)
        .map(|r| r.positive_real)
        .unwrap_or(false);
    if !pr {
        return Err(DarlingtonError::NotPositiveReal);
    }
    Ok(TwoPortVerification {
        exact: err == 0.0,
        coefficient_error: err,
        tolerance,
        input_impedance_positive_real: pr,
    })
}
