//! Networks realizing positive-real impedances: Foster, Cauer, ladder, Brune, Bott-Duffin (layer 7).
//!
//! Every method takes an impedance `Z(s)` as an exact [`RationalFunction<Rational>`] and returns a
//! [`Realization`]: a canonical [`Network`] of `R`, `L`, `C` elements (and Brune's coupled
//! inductors), the method that built it, and its [`Verification`]: the network's impedance is
//! recomputed from its element values and compared with the input.
//!
//! Every decision (a pole is complex, multiple, on the imaginary axis or in the right half plane;
//! the minimum of `Re Z(jw)` lies inside the band; a constant fits below the real part) is made
//! on exact data: the exact real roots of [`crate::poly::algebraic`] and exact signs, never a
//! floating tolerance. An element value is exact when it is rational ([`Exactness::Exact`]). A
//! Foster value at an irrational pole is an algebraic number, kept as such
//! ([`Exactness::Algebraic`]: a square-free integer polynomial and an isolating interval), with its
//! nearest `f64` as the network's value. When a step of the ladder engine needs an irrational
//! number (an imaginary-axis pole `w^2`, the frequency of Brune's minimum, Bott-Duffin's `k`) it is
//! rounded to the nearest `f64` and the rest of that expansion runs on roundings
//! ([`Exactness::Rounded`]).
//!
//! **Verified** means: the recomputed impedance equals the input exactly ([`Verification::Exact`]),
//! or, when some value is irrational, the relative coefficient error of
//! `N D_net - N_net D` ([`coefficient_error`], computed exactly) is at most
//! [`APPROXIMATE_TOLERANCE`] `= 1e-12` ([`Verification::WithinTolerance`], with the measured error
//! and the bound). Anything else is [`RealizationError::VerificationFailed`], never a result. A
//! floating input ([`realize_f64`]) is converted exactly to rationals, realized, and checked
//! against the floats on a frequency grid to [`FLOAT_INPUT_TOLERANCE`].
//!
//! The methods ([`Method`]):
//! - **Foster I** (`Z` as a sum of partial fractions: series connection of tanks) and **Foster II**
//!   (`Y = 1/Z` likewise: parallel connection of branches), for LC, RC and RL functions
//!   ([`foster`]).
//! - **Cauer I** (continued fraction at `s = infinity`) and **Cauer II** (at `s = 0`), which
//!   remove one pole or constant at a time alternately from `Z` and `Y` ([`cauer`]).
//! - The general **ladder** continued fraction ([`ladder`]): from the current immittance remove its
//!   pole at infinity, its pole at zero and the constant `min(W(0), W(inf))`, then invert; eq. 54
//!   of the report is such an expansion, `Z = b11 + 1/(s/k12 + 1/b12 + 1/(m21 s + b21))`.
//! - **Brune**'s cycle ([`brune`]) for minimum functions: remove the minimum of `Re Z(jw)` at
//!   `w1`, then a T of inductors (one negative, built as perfectly coupled inductors) and a
//!   capacitor, lowering the degree by two.
//! - **Bott-Duffin** ([`bott_duffin`]), transformerless, by Richards' theorem.
//! - **auto** ([`auto`]): the simplest method that succeeds.
//!
//! A step that would need a negative (or zero where it must be positive) element is refused with
//! [`RealizationError::NegativeElement`], naming the step and the value; no negative element is ever
//! returned.
//!
//! # References
//! - R. M. Foster, "A reactance theorem", Bell Syst. Tech. J. 3 (1924).
//! - W. Cauer, "Die Verwirklichung von Wechselstromwiderständen vorgeschriebener
//!   Frequenzabhängigkeit", Arch. Elektrotech. 17 (1926).
//! - O. Brune, J. Math. Phys. 10 (1931); R. Bott and R. J. Duffin, J. Appl. Phys. 20 (1949).
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis", Wiley (1960), ch. 5-9.
//! - E. A. Guillemin, "Synthesis of Passive Networks", Wiley (1957).

pub mod auto;
pub mod bott_duffin;
pub mod brune;
pub mod cauer;
pub mod cost;
pub mod darlington;
pub mod foster;
pub mod gewertz;
pub mod ladder;
pub mod minimal;
pub mod network;

pub use network::{BruneSection, Element, ElementKind, Exactness, Network, NetworkError};

use crate::number::{rational_from_f64, rational_to_f64, Rational};
use crate::poly::{Poly, RationalFunction};
use num_complex::Complex64;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// The bound on the relative coefficient error ([`coefficient_error`]) of a realization whose
/// element values are irrational (given by their nearest `f64`, or computed from `f64` roundings).
pub const APPROXIMATE_TOLERANCE: f64 = 1e-12;
/// Relative tolerance against a floating-point input.
pub const FLOAT_INPUT_TOLERANCE: f64 = 1e-9;

pub use crate::methods::{Named, RealizationMethod as Method};

/// How a realization was checked.
#[derive(Debug, Clone, PartialEq)]
pub enum Verification {
    /// The recomputed impedance equals the input exactly.
    Exact,
    /// The recomputed impedance equals the input to `relative_error <= tolerance`: the relative
    /// coefficient error of [`coefficient_error`] for irrational element values, or (for a
    /// floating input, [`realize_f64`]) the relative error on a logarithmic frequency grid.
    WithinTolerance {
        /// The largest relative error measured.
        relative_error: f64,
        /// The tolerance it was held to.
        tolerance: f64,
    },
}

impl Verification {
    /// The measured relative error (zero when exact).
    pub fn error(&self) -> f64 {
        match self {
            Verification::Exact => 0.0,
            Verification::WithinTolerance { relative_error, .. } => *relative_error,
        }
    }
    /// Whether the check was exact.
    pub fn is_exact(&self) -> bool {
        matches!(self, Verification::Exact)
    }
}

/// A verified realization.
#[derive(Debug, Clone, PartialEq)]
pub struct Realization {
    /// The method that built the network (never [`Method::Auto`]).
    pub method: Method,
    /// The network.
    pub network: Network,
    /// How the network was checked against the input.
    pub verification: Verification,
    /// Explanations (the class found, the steps that needed rounding, auto's choice).
    pub notes: Vec<String>,
}

/// Errors of the realization methods.
#[derive(Debug, Clone, PartialEq)]
pub enum RealizationError {
    /// The zero function has no finite-element realization other than a short circuit.
    ZeroFunction,
    /// A step would need a negative (or zero) element.
    NegativeElement {
        /// The method.
        method: Method,
        /// The step, in words (`removing the pole at infinity of Z (step 2)`).
        step: String,
        /// The element that would be needed (`L`, `C`, `R`).
        element: &'static str,
        /// Its value.
        value: f64,
    },
    /// The function is not of the class the method needs (for example not LC, RC or RL).
    NotRealizable {
        /// The method.
        method: Method,
        /// Why.
        reason: String,
    },
    /// The function is not positive real where the method can see it.
    NotPositiveReal {
        /// The method.
        method: Method,
        /// Why.
        reason: String,
    },
    /// The recomputed impedance differs from the input.
    VerificationFailed {
        /// The method.
        method: Method,
        /// The largest relative error measured.
        relative_error: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// No method succeeded (auto).
    NoMethod {
        /// Each method's error.
        attempts: Vec<(Method, String)>,
    },
    /// A polynomial operation failed.
    Poly(String),
    /// The method's estimated cost is above [`crate::limits::MAX_REALIZATION_COST`]
    /// ([`cost::realization_cost`]), refused before the work.
    TooCostly(crate::limits::LimitExceeded),
}

impl fmt::Display for RealizationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RealizationError::ZeroFunction => write!(f, "the zero function is a short circuit and has no elements"),
            RealizationError::NegativeElement {
                method,
                step,
                element,
                value,
            } => write!(
                f,
                "{method}: {step} would need a non-positive element {element} = {}",
                crate::number::format_f64(*value, 6)
            ),
            RealizationError::NotRealizable { method, reason } => write!(f, "{method}: {reason}"),
            RealizationError::NotPositiveReal { method, reason } => {
                write!(f, "{method}: the function is not positive real: {reason}")
            }
            RealizationError::VerificationFailed {
                method,
                relative_error,
                tolerance,
            } => write!(
                f,
                "{method}: the realized network's impedance differs from the input by {relative_error:.3e} (tolerance {tolerance:.1e})"
            ),
            RealizationError::NoMethod { attempts } => {
                write!(f, "no method realizes the function:")?;
                for (m, e) in attempts {
                    if e.starts_with(m.name()) {
                        write!(f, " [{e}]")?;
                    } else {
                        write!(f, " [{m}: {e}]")?;
                    }
                }
                Ok(())
            }
            RealizationError::Poly(e) => write!(f, "polynomial arithmetic failed: {e}"),
            RealizationError::TooCostly(l) => write!(f, "{l}"),
        }
    }
}

impl std::error::Error for RealizationError {}

/// Realizes the impedance `z` with `method` and verifies the result.
///
/// The LC impedance `Z = (s^2 + 1)(s^2 + 3) / (s (s^2 + 2))` in Foster's first form is
/// `s + 3/(2s) + (s/2)/(s^2 + 2)`: an inductor `L = 1`, a capacitor `C = 2/3` and a parallel
/// tank `L = 1/4`, `C = 2` in series, every value exact:
///
/// ```
/// use cauer::number::{rat, ratio};
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::realization::{realize, ElementKind, Method};
///
/// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
/// let z = RationalFunction::new(p(&[1, 0, 4, 0, 3]), p(&[1, 0, 2, 0])).unwrap();
/// let foster = realize(&z, Method::Foster1).unwrap();
/// let mut values: Vec<(ElementKind, _)> = foster
///     .network
///     .elements()
///     .iter()
///     .map(|e| (e.kind, e.value.clone()))
///     .collect();
/// values.sort_by(|a, b| a.1.cmp(&b.1));
/// assert_eq!(
///     values,
///     [
///         (ElementKind::Inductance, ratio(1, 4)),
///         (ElementKind::Capacitance, ratio(2, 3)),
///         (ElementKind::Inductance, rat(1)),
///         (ElementKind::Capacitance, rat(2)),
///     ]
/// );
/// // Every result is verified: the network's impedance is the input, exactly.
/// assert_eq!(foster.network.impedance().unwrap(), z);
/// // Cauer's first form of the same function is a ladder with as many elements.
/// let cauer = realize(&z, Method::Cauer1).unwrap();
/// assert_eq!(cauer.network.element_count(), 4);
/// assert_eq!(cauer.network.impedance().unwrap(), z);
/// ```
pub fn realize(
    z: &RationalFunction<Rational>,
    method: Method,
) -> Result<Realization, RealizationError> {
    if z.is_zero() {
        return Err(RealizationError::ZeroFunction);
    }
    cost::check_realization_cost(z, method).map_err(RealizationError::TooCostly)?;
    let (network, exact, mut notes) = match method {
        Method::Foster1 => foster::foster(z, foster::FosterForm::First)?,
        Method::Foster2 => foster::foster(z, foster::FosterForm::Second)?,
        Method::Cauer1 => cauer::cauer(z, cauer::CauerForm::First)?,
        Method::Cauer2 => cauer::cauer(z, cauer::CauerForm::Second)?,
        Method::Ladder => ladder::expand(z, ladder::Strategy::Ladder)?,
        Method::Brune => ladder::expand(z, ladder::Strategy::Brune)?,
        Method::BottDuffin => ladder::expand(z, ladder::Strategy::BottDuffin)?,
        Method::Auto => return auto::auto(z, auto::Preference::Fewest),
        Method::Minimal => {
            return minimal::minimal_realization(z, &minimal::MinimalOptions::default())
                .map(|(r, _)| r)
        }
    };
    if !network.is_passive() {
        // Every step refuses negative values; this guards the invariant.
        return Err(RealizationError::NotRealizable {
            method,
            reason: "the construction produced a non-physical element".into(),
        });
    }
    let verification = verify(
        z,
        &network,
        method,
        if exact {
            None
        } else {
            Some(APPROXIMATE_TOLERANCE)
        },
    )?;
    if !exact {
        notes.push(format!(
            "some element values are irrational (given as their nearest f64): the recomputed impedance matches the input to a relative coefficient error of {:.2e} (bound {:.0e})",
            verification.error(),
            APPROXIMATE_TOLERANCE
        ));
    }
    Ok(Realization {
        method,
        network,
        verification,
        notes,
    })
}

/// Realizes a floating-point impedance: its coefficients are converted exactly to rationals, the
/// network is realized and then checked against the floats to [`FLOAT_INPUT_TOLERANCE`] (or
/// [`APPROXIMATE_TOLERANCE`] if a step needed rounding).
pub fn realize_f64(
    z: &RationalFunction<f64>,
    method: Method,
) -> Result<Realization, RealizationError> {
    let conv = |p: &Poly<f64>| -> Result<Poly<Rational>, RealizationError> {
        let c: Result<Vec<Rational>, _> = p
            .ascending()
            .iter()
            .map(|x| rational_from_f64(*x))
            .collect();
        Ok(Poly::from_ascending(
            c.map_err(|e| RealizationError::Poly(e.to_string()))?,
        ))
    };
    let exact = RationalFunction::new(conv(z.num())?, conv(z.den())?)
        .map_err(|e| RealizationError::Poly(e.to_string()))?;
    let mut r = realize(&exact, method)?;
    let tol = if r.verification.is_exact() {
        FLOAT_INPUT_TOLERANCE
    } else {
        APPROXIMATE_TOLERANCE
    };
    let err = grid_error(
        |s| z.eval_complex(s),
        &r.network,
        &characteristic_scales(&exact),
    );
    if err > tol {
        return Err(RealizationError::VerificationFailed {
            method: r.method,
            relative_error: err,
            tolerance: tol,
        });
    }
    r.verification = Verification::WithinTolerance {
        relative_error: err,
        tolerance: tol,
    };
    r.notes.push(format!(
        "floating input: verified against the f64 coefficients to a relative error of {err:.2e} (tolerance {tol:.0e})"
    ));
    Ok(r)
}

/// Verifies `network` against `z` (see [`coefficient_error`]): `Exact` when the recomputed
/// impedance equals `z` exactly; otherwise, with `tolerance` given, `WithinTolerance` when the
/// coefficient error is at most `tolerance`; else [`RealizationError::VerificationFailed`].
pub fn verify(
    z: &RationalFunction<Rational>,
    network: &Network,
    method: Method,
    tolerance: Option<f64>,
) -> Result<Verification, RealizationError> {
    let (nn, dn) = network
        .impedance_pair()
        .ok_or_else(|| RealizationError::NotRealizable {
            method,
            reason: NetworkError::OpenCircuit.to_string(),
        })?;
    let err = coefficient_error(z.num(), z.den(), &nn, &dn);
    if err == 0.0 {
        return Ok(Verification::Exact);
    }
    match tolerance {
        Some(tol) if err <= tol => Ok(Verification::WithinTolerance {
            relative_error: err,
            tolerance: tol,
        }),
        _ => Err(RealizationError::VerificationFailed {
            method,
            relative_error: err,
            tolerance: tolerance.unwrap_or(0.0),
        }),
    }
}

/// The relative coefficient error between `Z = n / d` and `Z' = n2 / d2`: with
/// `E = n d2 - n2 d` and `S_k = sum_i |n_i| |d2_(k-i)| + |n2_i| |d_(k-i)|` (the same products with
/// every term counted positively), the largest `|E_k| / S_k`. It is zero exactly when `Z = Z'`,
/// scale-free, and bounds the error on the imaginary axis:
/// `|Z(jw) - Z'(jw)| <= err * (|n|(w) |d2|(w) + |n2|(w) |d|(w)) / |d(jw) d2(jw)|`, where `|p|(w)` is
/// `p` with its coefficients replaced by their magnitudes. Computed exactly and rounded once.
pub fn coefficient_error(n: &P, d: &P, n2: &P, d2: &P) -> f64 {
    let e = n.clone() * d2.clone() - n2.clone() * d.clone();
    if e.is_zero() {
        return 0.0;
    }
    let abs = |p: &P| P::from_ascending(p.ascending().iter().map(|c| c.abs()).collect());
    let scale = abs(n) * abs(d2) + abs(n2) * abs(d);
    let mut worst = Rational::zero();
    for (k, ek) in e.ascending().iter().enumerate() {
        if ek.is_zero() {
            continue;
        }
        let sk = scale.coeff(k);
        if sk.is_zero() {
            return f64::INFINITY;
        }
        let r = ek.abs() / sk;
        if r > worst {
            worst = r;
        }
    }
    rational_to_f64(&worst)
}

/// Whether two exact rational functions are equal (cross-multiplied, so that no normal form is
/// assumed).
pub fn same_function(a: &RationalFunction<Rational>, b: &RationalFunction<Rational>) -> bool {
    let l = a.num().clone() * b.den().clone();
    let r = b.num().clone() * a.den().clone();
    (l - r).is_zero()
}

/// Frequencies that matter for `z`: the magnitudes of its poles and zeros (and 1).
fn characteristic_scales(z: &RationalFunction<Rational>) -> Vec<f64> {
    let mut v: Vec<f64> = vec![1.0];
    let f = z.map_f64();
    for r in crate::poly::roots(f.num())
        .into_iter()
        .chain(crate::poly::roots(f.den()))
    {
        let m = r.norm();
        if m.is_finite() && m > 0.0 {
            v.push(m);
        }
    }
    v
}

/// The largest relative error `|Z_net(jw) - Z(jw)| / max(|Z(jw)|, |Z_net(jw)|)` on a logarithmic
/// grid spanning four decades around each characteristic frequency.
fn grid_error(z: impl Fn(Complex64) -> Complex64, network: &Network, scales: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for &w0 in scales {
        // The offset keeps the grid off the characteristic frequencies themselves, where a pole
        // on the imaginary axis would make any rounding of its position look like a large error.
        for k in -16..=16 {
            let w = w0 * 10f64.powf((k as f64 + 0.37) / 4.0);
            let s = Complex64::new(0.0, w);
            let a = z(s);
            let b = network.impedance_at(s);
            let scale = a.norm().max(b.norm());
            if !scale.is_finite() || scale == 0.0 {
                continue;
            }
            let e = (a - b).norm() / scale;
            if e.is_finite() {
                worst = worst.max(e);
            } else {
                worst = f64::INFINITY;
            }
        }
    }
    worst
}

// ---------------------------------------------------------------------------------------------
// Helpers shared by the methods: limits, pole removal, exact roots, deflation.
// ---------------------------------------------------------------------------------------------

pub(crate) type Rf = RationalFunction<Rational>;
pub(crate) type P = Poly<Rational>;

pub(crate) fn rf(num: P, den: P) -> Result<Rf, RealizationError> {
    RationalFunction::new(num, den).map_err(|e| RealizationError::Poly(e.to_string()))
}

pub(crate) fn deg(p: &P) -> i64 {
    p.degree().map(|d| d as i64).unwrap_or(-1)
}

pub(crate) fn inv(f: &Rf) -> Result<Rf, RealizationError> {
    f.inv().map_err(|e| RealizationError::Poly(e.to_string()))
}

pub(crate) fn cst(v: Rational) -> Rf {
    RationalFunction::constant(v)
}

/// The coefficient `a` of a simple pole at infinity, `W = a s + O(1)`, if any. `Err` when the pole
/// is not simple.
pub(crate) fn pole_at_infinity(
    w: &Rf,
    method: Method,
) -> Result<Option<Rational>, RealizationError> {
    let dn = deg(w.num());
    let dd = deg(w.den());
    if dn <= dd {
        return Ok(None);
    }
    if dn > dd + 1 {
        return Err(RealizationError::NotPositiveReal {
            method,
            reason: format!("a pole of order {} at infinity", dn - dd),
        });
    }
    Ok(Some(w.num().leading() / w.den().leading()))
}

/// The residue `a` of a simple pole at zero, `W = a / s + O(1)`, if any.
pub(crate) fn pole_at_zero(w: &Rf, method: Method) -> Result<Option<Rational>, RealizationError> {
    let d = w.den();
    if !d.coeff(0).is_zero() {
        return Ok(None);
    }
    if d.coeff(1).is_zero() {
        return Err(RealizationError::NotPositiveReal {
            method,
            reason: "a multiple pole at zero".into(),
        });
    }
    Ok(Some(w.num().coeff(0) / d.coeff(1)))
}

/// `W(inf)` when finite.
pub(crate) fn value_at_infinity(w: &Rf) -> Option<Rational> {
    let dn = deg(w.num());
    let dd = deg(w.den());
    if dn > dd {
        None
    } else if dn < dd {
        Some(Rational::zero())
    } else {
        Some(w.num().leading() / w.den().leading())
    }
}

/// `W(0)` when finite.
pub(crate) fn value_at_zero(w: &Rf) -> Option<Rational> {
    let d0 = w.den().coeff(0);
    if d0.is_zero() {
        None
    } else {
        Some(w.num().coeff(0) / d0)
    }
}

/// `a s` as a rational function.
pub(crate) fn times_s(a: &Rational) -> Rf {
    cst(a.clone()) * RationalFunction::s()
}

/// `a / s` as a rational function.
pub(crate) fn over_s(a: &Rational) -> Rf {
    rf(P::constant(a.clone()), P::monomial(Rational::one(), 1)).expect("s is not zero")
}

/// Whether `x` is positive; otherwise the named error.
pub(crate) fn require_positive(
    x: &Rational,
    method: Method,
    step: impl Into<String>,
    element: &'static str,
) -> Result<(), RealizationError> {
    if x.is_positive() {
        Ok(())
    } else {
        Err(RealizationError::NegativeElement {
            method,
            step: step.into(),
            element,
            value: rational_to_f64(x),
        })
    }
}

/// Divides `p` by `d` where `d` must divide `p`. Exactly: a nonzero remainder is a failure.
/// Approximately (`exact == false`): a remainder small against `p` is dropped.
pub(crate) fn divide_out(
    p: &P,
    d: &P,
    exact: bool,
    method: Method,
    what: &str,
) -> Result<P, RealizationError> {
    let (q, r) = p
        .div_rem(d)
        .map_err(|e| RealizationError::Poly(e.to_string()))?;
    if r.is_zero() {
        return Ok(q);
    }
    let size = |x: &P| {
        x.ascending()
            .iter()
            .map(|c| crate::number::rational_to_f64(c).abs())
            .fold(0.0, f64::max)
    };
    if !exact && size(&r) <= 1e-7 * size(p).max(size(&q) * size(d)) {
        return Ok(q);
    }
    Err(RealizationError::NotRealizable {
        method,
        reason: format!(
            "{what}: the expected factor does not divide (remainder of relative size {:.1e})",
            size(&r) / size(p)
        ),
    })
}

/// The relative precision, in bits, of the roundings inside an expansion that needed an
/// irrational number: each value is rounded to a dyadic rational with this many significant
/// bits (about 33 decimal digits), which keeps the numbers of the recursion small while its
/// errors stay far below the verification's [`APPROXIMATE_TOLERANCE`]; the element values of
/// the result are then rounded once more, to their nearest `f64` ([`Network::rounded_to_f64`]).
pub const ROUNDING_BITS: u64 = 110;

/// Rounds every coefficient to [`ROUNDING_BITS`] significant bits (as an exact rational), to
/// keep the numbers of an approximate computation small.
pub(crate) fn round_poly(p: &P) -> P {
    P::from_ascending(p.ascending().iter().map(round_rational).collect())
}

/// The dyadic rational nearest to `x` with [`ROUNDING_BITS`] significant bits.
fn round_dyadic(x: &Rational) -> Rational {
    use num_bigint::BigInt;
    if x.is_zero() {
        return Rational::zero();
    }
    // 2^(e - 1) <= |x| < 2^(e + 1) with e = bits(num) - bits(den).
    let e = x.numer().bits() as i64 - x.denom().bits() as i64;
    let shift = ROUNDING_BITS as i64 - e;
    let two = BigInt::from(2);
    let scale = |k: i64| -> Rational {
        if k >= 0 {
            Rational::from_integer(num_traits::pow(two.clone(), k as usize))
        } else {
            Rational::new(BigInt::from(1), num_traits::pow(two.clone(), (-k) as usize))
        }
    };
    let scaled = x * scale(shift);
    scaled.round() * scale(-shift)
}

/// Rounds a rational function's coefficients (see [`round_poly`]).
pub(crate) fn round_rf(f: &Rf) -> Result<Rf, RealizationError> {
    rf(round_poly(f.num()), round_poly(f.den()))
}

/// Rounds a rational to [`ROUNDING_BITS`] significant bits.
pub(crate) fn round_rational(x: &Rational) -> Rational {
    round_dyadic(x)
}

/// Rounds a rational to the nearest `f64` value (the element values of a rounded expansion).
pub(crate) fn round_to_f64(x: &Rational) -> Rational {
    rational_from_f64(crate::number::rational_to_f64(x)).unwrap_or_else(|_| Rational::zero())
}

/// A real number to [`ROUNDING_BITS`] significant bits: itself when rational, else the
/// midpoint of an isolating interval refined below the rounding's precision.
pub(crate) fn round_real(x: &crate::poly::algebraic::RealNumber) -> Rational {
    use crate::poly::algebraic::RealNumber;
    match x {
        RealNumber::Rational(r) => r.clone(),
        RealNumber::Algebraic(a) => {
            let mut a = a.clone();
            let size = a.lo().abs().max(a.hi().abs());
            let width = size
                / Rational::from_integer(num_traits::pow(
                    num_bigint::BigInt::from(2),
                    ROUNDING_BITS as usize + 4,
                ));
            a.refine_to(&width);
            round_dyadic(&((a.lo() + a.hi()) / Rational::from_integer(2.into())))
        }
    }
}

/// `W - a/s` for `W = N / (s D1)` with `a = N(0) / D1(0)`: `((N - a D1) / s) / D1`, formed
/// without the gcd that would have to find the factor `s` (the slow case of the exact gcd).
pub(crate) fn minus_pole_at_zero(w: &Rf, a: &Rational) -> Result<Rf, RealizationError> {
    let d = w.den().ascending();
    if d.is_empty() || !d[0].is_zero() {
        return Ok(w.clone() - over_s(a));
    }
    let d1 = P::from_ascending(d[1..].to_vec());
    let n = w.num().clone() - d1.scale(a);
    let c = n.ascending();
    if c.first().is_some_and(|c0| !c0.is_zero()) {
        return Ok(w.clone() - over_s(a));
    }
    let n1 = P::from_ascending(c.get(1..).map(|x| x.to_vec()).unwrap_or_default());
    rf(n1, d1)
}

/// The even part of `p` as a polynomial in `x = s^2`.
pub(crate) fn even_in_x(p: &P) -> P {
    P::from_ascending(p.ascending().iter().step_by(2).cloned().collect())
}

/// The odd part of `p` divided by `s`, as a polynomial in `x = s^2`.
pub(crate) fn odd_in_x(p: &P) -> P {
    P::from_ascending(p.ascending().iter().skip(1).step_by(2).cloned().collect())
}

/// `q(x)` at `x = -u`, that is `q(-u)` with the polynomial in `u` returned.
pub(crate) fn negate_variable(q: &P) -> P {
    P::from_ascending(
        q.ascending()
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
            .collect(),
    )
}

/// `p(s)` reduced modulo `s^2 + u`: the pair `(a, b)` with `p = a + b s (mod s^2 + u)`.
pub(crate) fn mod_s2_plus(p: &P, u: &Rational) -> (Rational, Rational) {
    // s^2 = -u, so s^k = (-u)^(k/2) s^(k%2).
    let mut a = Rational::zero();
    let mut b = Rational::zero();
    let mut pw = Rational::one();
    for (k, c) in p.ascending().iter().enumerate() {
        if k > 0 && k % 2 == 0 {
            pw *= -u.clone();
        }
        if k % 2 == 0 {
            a += c * &pw;
        } else {
            b += c * &pw;
        }
    }
    (a, b)
}

/// `s^2 + u`.
pub(crate) fn s2_plus(u: &Rational) -> P {
    P::from_ascending(vec![u.clone(), Rational::zero(), Rational::one()])
}

/// Removes the pole pair at `s = +-j sqrt(u)` from `w`: returns `(r, rest)` with
/// `w = r s / (s^2 + u) + rest`. With `exact == false` the pole is only approximately there and the
/// remainders are dropped.
pub(crate) fn remove_jw_pole(
    w: &Rf,
    u: &Rational,
    exact: bool,
    method: Method,
) -> Result<(Rational, Rf), RealizationError> {
    let f = s2_plus(u);
    let q = divide_out(
        w.den(),
        &f,
        exact,
        method,
        "removing the pole pair on the imaginary axis",
    )?;
    // r = N(jw1) / (jw1 Q(jw1)): with N = a + b s and s Q = c + d s modulo s^2 + u, the ratio at
    // s = j w1 is real: (a c + b d u) / (c^2 + d^2 u).
    let (a, b) = mod_s2_plus(w.num(), u);
    let sq = q.clone() * P::monomial(Rational::one(), 1);
    let (c, d) = mod_s2_plus(&sq, u);
    let den = &c * &c + &d * &d * u;
    if den.is_zero() {
        return Err(RealizationError::NotRealizable {
            method,
            reason: "the pole pair on the imaginary axis is not simple".into(),
        });
    }
    let mut r = (&a * &c + &b * &d * u) / den;
    if !exact {
        r = round_rational(&r);
    }
    let num = w.num().clone() - P::monomial(r.clone(), 1) * q.clone();
    let num2 = divide_out(
        &num,
        &f,
        exact,
        method,
        "the remainder after removing the pole pair",
    )?;
    Ok((r, rf(num2, q)?))
}

/// Builds the network of a ladder from its arms, innermost last: arm `k` is a list of elements
/// either in series (an impedance arm) or in parallel (an admittance arm), and the rest of the
/// ladder is attached to it in the same way.
pub(crate) fn build_ladder(arms: Vec<(bool, Vec<Network>)>, tail: Option<Network>) -> Network {
    let mut rest = tail;
    for (is_z, mut parts) in arms.into_iter().rev() {
        if let Some(r) = rest.take() {
            parts.push(r);
        }
        if parts.is_empty() {
            continue;
        }
        rest = Some(if is_z {
            Network::series(parts)
        } else {
            Network::parallel(parts)
        });
    }
    rest.unwrap_or_else(Network::short)
}

#[cfg(test)]
pub(crate) mod testutil {
    use super::*;
    use crate::number::rat;

    /// A rational function from descending integer coefficient lists.
    pub fn rfi(num: &[i64], den: &[i64]) -> Rf {
        rf(
            P::from_descending(num.iter().map(|&x| rat(x)).collect()),
            P::from_descending(den.iter().map(|&x| rat(x)).collect()),
        )
        .unwrap()
    }
}
