//! The exact positive-real test of a one-port impedance `Z(s) = N(s) / D(s)` (appendix E.1-E.2).
//!
//! `Z` is positive real (Guillemin; Van Valkenburg, ch. 4) exactly when
//! 1. its coefficients are real (true by construction: the input is rational);
//! 2. `|deg N - deg D| <= 1`;
//! 3. it has no pole in the open right half plane;
//! 4. its poles on the `jw` axis, `s = 0` and `s = inf` included, are simple with real positive
//!    residues;
//! 5. `Re Z(jw) >= 0` for every real `w`.
//!
//! # How each condition is decided, exactly
//! Write a real polynomial on the axis as `p(jw) = p_e(x) + j w p_o(x)` with `x = w^2`,
//! `p_e(x) = sum p_{2k} (-x)^k` and `p_o(x) = sum p_{2k+1} (-x)^k`.
//! - **Poles at the origin**: the power of `s` dividing `D`; the residue is `N(0) / (D / s)(0)`.
//! - **Pole at infinity**: `deg N = deg D + 1`, residue `lc(N) / lc(D)`.
//! - **Poles at `s = +-j w0`, `w0 > 0`**: with `D = s^m D'`, they are the positive roots
//!   `x0 = w0^2` of `g = gcd(D'_e, D'_o)` (with the multiplicity of the pole). Other roots of `g`
//!   (negative or complex) are pairs `p, -p` of poles, one in the right half plane. With
//!   `Q(s) = g(-s^2)` and `D' = Q D_r`, the term of the pole is `K s / (s^2 + x0)` with
//!   `K = -F(j w0) / g'(x0)`, `F = N / (s s^m D_r)`, and
//!   with `C = s^m D_r`, `N(jw) conj(jw C(jw)) = x B(x) - j w A(x)`, `A = N_e C_e + x N_o C_o`,
//!   `B = N_o C_e - N_e C_o`. So the residue is real iff `A(x0) = 0` and positive iff
//!   `sign B(x0) = -sign g'(x0)`; both are decided at the algebraic number `x0` by
//!   [`realroot::sign_at_root`] (gcd for zero, interval refinement for the sign).
//! - **Right half plane**: `D_r` has no imaginary-axis roots and no pairs `p, -p`, so its exact
//!   Routh array ([`super::routh::routh_array`]) counts its right-half-plane roots without a row
//!   of zeros; the non-positive roots of `g` add one each. Above degree 16 a strictly Hurwitz
//!   `D_r` (the common case) is certified by Hermite-Biehler interlacing instead, which is much
//!   cheaper than an exact array of that size ([`hurwitz_test`]); the same holds for the quick
//!   screen `N + D`.
//! - **Real part**: `Re Z(jw) = P(w^2) / |D(jw)|^2` with
//!   `P(x) = Re[N(jw) conj D(jw)] = N_e(x) D_e(x) + x N_o(x) D_o(x)`. This is the report's
//!   `P(w^2) = E_N(jw) E_D(jw) - O_N(jw) O_D(jw)` (appendix E.2), since `O(jw) = j w p_o(x)`.
//!   `P` is decomposed square-free; its positive roots are isolated by Descartes' rule with
//!   Vincent-Collins-Akritas bisection ([`realroot::positive_roots`]). `Re Z >= 0` iff no
//!   positive root has odd multiplicity and `P > 0` away from its roots (its leading coefficient is
//!   positive). Even-multiplicity roots are where `Re Z` touches zero; `P = 0` identically means
//!   `Z` is lossless (a reactance). On failure the witness is a rational frequency `w` with
//!   `w^2` in a gap between root locations where `P < 0`, with the exact value of `Re Z(jw)`.
//! - **The report's quick screen** (E.2): `N + D` strictly Hurwitz, by its exact Routh array. It is
//!   necessary, not sufficient; it is reported with the certificate, not used as a verdict.
//!
//! The common factors of `N` and `D` are cancelled first (an integer gcd), and the cancelled
//! factor is reported.
//!
//! # References
//! - E. A. Guillemin, *Synthesis of Passive Networks*, Wiley 1957, ch. 1-2.
//! - M. E. Van Valkenburg, *Introduction to Modern Network Synthesis*, Wiley 1960, ch. 4
//!   (positive-real conditions, the Sturm test on `Re Z(jw)`, the Hurwitz test of `N + D`).
//! - The report, appendix E.1-E.2.

use super::routh::{hurwitz_test, RouthTable};
use crate::number::Rational;
use crate::poly::realroot::{self, PositiveRoot, RootLocation};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// A point of the imaginary axis where a pole or a touching zero of `Re Z` lies.
#[derive(Debug, Clone, PartialEq)]
pub enum AxisPoint {
    /// `s = 0`.
    Origin,
    /// `s = inf`.
    Infinity,
    /// `s = +-j w` with `w^2` in the given exact location.
    Frequency {
        /// Where `w^2` lies (exact, or an isolating interval with rational ends).
        omega_squared: RootLocation,
        /// The frequency `w` in rad/s, as a float estimate.
        omega_estimate: f64,
    },
}

impl std::fmt::Display for AxisPoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AxisPoint::Origin => write!(f, "s = 0"),
            AxisPoint::Infinity => write!(f, "s = infinity"),
            AxisPoint::Frequency {
                omega_squared,
                omega_estimate,
            } => write!(
                f,
                "s = +-j{} (w^2 in {omega_squared})",
                crate::number::format_f64(*omega_estimate, 6)
            ),
        }
    }
}

/// A simple pole on the imaginary axis and its residue coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisPole {
    /// Where the pole is.
    pub point: AxisPoint,
    /// The coefficient of the pole's term: `k` in `k / s`, `k s`, or `K s / (s^2 + w0^2)` (twice
    /// the residue at `j w0`). Exact for the origin and infinity, `None` for a finite frequency
    /// (an algebraic number; see `residue_estimate`).
    pub residue: Option<Rational>,
    /// The coefficient as a float.
    pub residue_estimate: f64,
    /// The exact sign of the coefficient (0 if it is not real).
    pub residue_sign: i8,
    /// Whether the residue is real.
    pub residue_is_real: bool,
}

/// Where a right-half-plane pole lies.
#[derive(Debug, Clone, PartialEq)]
pub enum PoleWitness {
    /// A real pole `s > 0` isolated exactly.
    RealPositive(RootLocation),
    /// A complex pole, estimated in floating point (real and imaginary parts).
    Estimate {
        /// The real part (positive).
        re: f64,
        /// The imaginary part.
        im: f64,
    },
    /// A pair `p, -p` of poles found from the imaginary-axis gcd: `p^2 = -x` for a root `x` of it
    /// that is not positive; the estimate is of `p` with positive real part.
    SymmetricPair {
        /// The real part of `p` (positive).
        re: f64,
        /// The imaginary part of `p`.
        im: f64,
    },
}

/// Why a function is not positive real.
#[derive(Debug, Clone, PartialEq)]
pub enum FailureReason {
    /// The degrees of the numerator and denominator differ by more than one.
    DegreeDifference {
        /// The degree of the numerator.
        numerator_degree: usize,
        /// The degree of the denominator.
        denominator_degree: usize,
    },
    /// Poles in the open right half plane: how many (with multiplicity) and one of them.
    RightHalfPlanePole {
        /// The number of such poles.
        count: usize,
        /// One of them.
        witness: PoleWitness,
    },
    /// A pole on the imaginary axis (or at the origin) that is not simple.
    MultipleAxisPole {
        /// Where the pole is.
        point: AxisPoint,
        /// Its multiplicity.
        multiplicity: usize,
    },
    /// A simple axis pole whose residue is not real.
    NonRealResidue {
        /// The pole.
        pole: AxisPole,
    },
    /// A simple axis pole whose residue is real and negative (never zero for a pole).
    NegativeResidue {
        /// The pole.
        pole: AxisPole,
    },
    /// `Re Z(jw) < 0` at the rational frequency `omega` (rad/s), with the exact value.
    NegativeRealPart {
        /// The frequency.
        omega: Rational,
        /// `Re Z(j omega)`, exact.
        value: Rational,
    },
}

impl std::fmt::Display for FailureReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FailureReason::DegreeDifference {
                numerator_degree,
                denominator_degree,
            } => write!(
                f,
                "the degrees of the numerator ({numerator_degree}) and the denominator \
                 ({denominator_degree}) differ by more than one"
            ),
            FailureReason::RightHalfPlanePole { count, witness } => {
                write!(f, "{count} pole(s) in the open right half plane, ")?;
                match witness {
                    PoleWitness::RealPositive(loc) => write!(f, "one real at s in {loc}"),
                    PoleWitness::Estimate { re, im } | PoleWitness::SymmetricPair { re, im } => {
                        write!(
                            f,
                            "one near s = {} {} {}j",
                            crate::number::format_f64(*re, 6),
                            if *im < 0.0 { "-" } else { "+" },
                            crate::number::format_f64(im.abs(), 6)
                        )
                    }
                }
            }
            FailureReason::MultipleAxisPole {
                point,
                multiplicity,
            } => write!(f, "a pole of multiplicity {multiplicity} at {point}"),
            FailureReason::NonRealResidue { pole } => {
                write!(f, "the residue at the pole {} is not real", pole.point)
            }
            FailureReason::NegativeResidue { pole } => write!(
                f,
                "the residue at the pole {} is negative ({})",
                pole.point,
                match &pole.residue {
                    Some(r) => crate::number::abbreviate(r),
                    None => crate::number::format_f64(pole.residue_estimate, 6),
                }
            ),
            FailureReason::NegativeRealPart { omega, value } => write!(
                f,
                "re z(jw) = {} < 0 at w = {} rad/s",
                crate::number::abbreviate_f64_or_exact(value),
                crate::number::abbreviate(omega)
            ),
        }
    }
}

/// The real-part certificate: `P(x)` and its positive roots.
#[derive(Debug, Clone, PartialEq)]
pub struct RealPartCertificate {
    /// `P(x)`, ascending in `x = w^2`, a positive multiple of `Re[N(jw) conj D(jw)]`.
    pub p: Vec<BigInt>,
    /// Whether `P` is identically zero (a lossless function).
    pub identically_zero: bool,
    /// The positive roots of `P` with multiplicities (disjoint exact locations).
    pub positive_roots: Vec<PositiveRoot>,
    /// The sign of `P` for large `x` (-1, 0, 1).
    pub sign_at_infinity: i8,
    /// The primitive Sturm sequence of the square-free part of `P` (for degree at most
    /// [`STURM_DISPLAY_MAX_DEGREE`]) and its count `V(0+) - V(inf)`.
    pub sturm: Option<(Vec<Vec<BigInt>>, usize)>,
}

/// The largest degree of `P` for which the Sturm sequence is built for display.
pub const STURM_DISPLAY_MAX_DEGREE: usize = 16;

/// The verdict of the positive-real test with its certificate.
#[derive(Debug, Clone, PartialEq)]
pub struct PositiveRealReport {
    /// Whether `Z` is positive real.
    pub positive_real: bool,
    /// Why not, when it is not (every reason found, not only the first).
    pub reasons: Vec<FailureReason>,
    /// Whether `Re Z(jw) = 0` for all `w` (lossless).
    pub lossless: bool,
    /// The numerator after cancellation, integer and ascending (`Z = numerator / denominator`).
    pub numerator: Vec<BigInt>,
    /// The denominator after cancellation, integer, ascending, positive leading coefficient.
    pub denominator: Vec<BigInt>,
    /// The common factor of the given numerator and denominator that was cancelled, if any.
    pub cancelled_factor: Option<Vec<BigInt>>,
    /// The simple poles on the imaginary axis (origin and infinity included) with residues.
    pub axis_poles: Vec<AxisPole>,
    /// The real-part certificate.
    pub real_part: RealPartCertificate,
    /// The Routh array of the denominator with its imaginary-axis factor removed.
    pub denominator_routh: RouthTable,
    /// The report's quick screen: the Routh array of `N + D` (`None` when `N + D = 0`, that is
    /// `Z = -1`, and above degree 16 when `N + D` is not strictly Hurwitz by interlacing: the
    /// screen has failed and its exact array could be very costly).
    pub screen: Option<RouthTable>,
    /// Frequencies (as `w^2` locations) where `Re Z(jw)` touches zero: even-multiplicity roots.
    pub touches_zero: Vec<AxisPoint>,
    /// Whether the coefficients came from `f64` values, tested exactly as the rationals they are.
    pub from_f64: bool,
}

/// Errors of the positive-real test.
#[derive(Debug, Clone, PartialEq)]
pub enum PassivityError {
    /// The denominator is zero.
    ZeroDenominator,
    /// A floating-point coefficient is NaN or infinite.
    NotFinite {
        /// The coefficient.
        value: f64,
    },
}

impl std::fmt::Display for PassivityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PassivityError::ZeroDenominator => write!(f, "the denominator is zero"),
            PassivityError::NotFinite { value } => {
                write!(f, "a coefficient is {value}, not a finite number")
            }
        }
    }
}

impl std::error::Error for PassivityError {}

impl PositiveRealReport {
    /// Whether the report's quick screen passes: `N + D` strictly Hurwitz (necessary for positive
    /// realness, not sufficient).
    pub fn screen_passed(&self) -> bool {
        self.screen
            .as_ref()
            .is_some_and(|t| t.is_strictly_hurwitz())
    }
}

// ---------------------------------------------------------------------------------------------
// Helpers on integer polynomials (ascending).
// ---------------------------------------------------------------------------------------------

/// `(p_e, p_o)` with `p(jw) = p_e(w^2) + j w p_o(w^2)`.
pub fn axis_parts(p: &[BigInt]) -> (Vec<BigInt>, Vec<BigInt>) {
    let mut e = Vec::new();
    let mut o = Vec::new();
    for (k, c) in p.iter().enumerate() {
        let sign_neg = (k / 2) % 2 == 1;
        let v = if sign_neg { -c.clone() } else { c.clone() };
        if k % 2 == 0 {
            e.push(v);
        } else {
            o.push(v);
        }
    }
    (realroot::trim(e), realroot::trim(o))
}

pub(crate) fn add(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let n = a.len().max(b.len());
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        out.push(a.get(k).cloned().unwrap_or_default() + b.get(k).cloned().unwrap_or_default());
    }
    realroot::trim(out)
}

pub(crate) fn neg(a: &[BigInt]) -> Vec<BigInt> {
    a.iter().map(|c| -c.clone()).collect()
}

pub(crate) fn shift_x(a: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() {
        return Vec::new();
    }
    let mut out = vec![BigInt::zero()];
    out.extend(a.iter().cloned());
    out
}

/// `Q(s) = g(-s^2)` for a polynomial `g` in `x`.
pub(crate) fn axis_factor(g: &[BigInt]) -> Vec<BigInt> {
    let mut out = vec![BigInt::zero(); 2 * g.len().max(1) - 1];
    for (k, c) in g.iter().enumerate() {
        out[2 * k] = if k % 2 == 1 { -c.clone() } else { c.clone() };
    }
    realroot::trim(out)
}

fn to_rationals(p: &[BigInt]) -> Vec<Rational> {
    p.iter()
        .map(|c| Rational::from_integer(c.clone()))
        .collect()
}

fn eval_f64(p: &[BigInt], x: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, c| {
        acc * x + crate::number::rational_to_f64(&Rational::from_integer(c.clone()))
    })
}

/// The numerator and denominator scaled by one positive rational to coprime integer polynomials,
/// the denominator's leading coefficient positive; with the cancelled common factor.
#[allow(clippy::type_complexity)]
pub fn normalize_fraction(
    num: &[Rational],
    den: &[Rational],
) -> Result<(Vec<BigInt>, Vec<BigInt>, Option<Vec<BigInt>>), PassivityError> {
    let mut l = BigInt::one();
    for c in num.iter().chain(den.iter()) {
        l = num_integer::Integer::lcm(&l, c.denom());
    }
    let lr = Rational::from_integer(l);
    let n: Vec<BigInt> = realroot::trim(num.iter().map(|c| (c * &lr).to_integer()).collect());
    let d: Vec<BigInt> = realroot::trim(den.iter().map(|c| (c * &lr).to_integer()).collect());
    if d.is_empty() {
        return Err(PassivityError::ZeroDenominator);
    }
    let (mut n, mut d, cancelled) = if n.is_empty() {
        (n, vec![BigInt::one()], None)
    } else {
        let g = realroot::gcd(&n, &d);
        if realroot::degree(&g) == Some(0) {
            (n, d, None)
        } else {
            let n2 = realroot::exact_division(&n, &g).expect("gcd divides");
            let d2 = realroot::exact_division(&d, &g).expect("gcd divides");
            (n2, d2, Some(g))
        }
    };
    // Remove the common integer content, keeping the ratio, and make lc(D) > 0.
    let c = num_integer::Integer::gcd(&realroot::content(&n), &realroot::content(&d));
    if !c.is_zero() && !c.is_one() {
        n = n.into_iter().map(|x| x / &c).collect();
        d = d.into_iter().map(|x| x / &c).collect();
    }
    if d.last().is_some_and(|x| x.is_negative()) {
        n = neg(&n);
        d = neg(&d);
    }
    Ok((n, d, cancelled))
}

// ---------------------------------------------------------------------------------------------
// The test.
// ---------------------------------------------------------------------------------------------

/// Decides exactly whether `Z = num / den` (ascending rational coefficients) is positive real.
pub fn positive_real_parts(
    num: &[Rational],
    den: &[Rational],
) -> Result<PositiveRealReport, PassivityError> {
    let (n, d, cancelled) = normalize_fraction(num, den)?;
    let mut reasons = Vec::new();
    let mut axis_poles = Vec::new();
    let deg_d = realroot::degree(&d).expect("nonzero denominator");
    let deg_n = realroot::degree(&n);

    // Condition 2: degrees (the zero function is a short circuit, positive real).
    if let Some(dn) = deg_n {
        if dn > deg_d + 1 || deg_d > dn + 1 {
            reasons.push(FailureReason::DegreeDifference {
                numerator_degree: dn,
                denominator_degree: deg_d,
            });
        }
        // The pole at infinity.
        if dn == deg_d + 1 {
            let k = Rational::new(n[dn].clone(), d[deg_d].clone());
            let pole = AxisPole {
                point: AxisPoint::Infinity,
                residue_estimate: crate::number::rational_to_f64(&k),
                residue_sign: if k.is_positive() { 1 } else { -1 },
                residue: Some(k.clone()),
                residue_is_real: true,
            };
            if !k.is_positive() {
                reasons.push(FailureReason::NegativeResidue { pole: pole.clone() });
            }
            axis_poles.push(pole);
        }
    }

    // Poles at the origin.
    let den = analyze_denominator(&d);
    let m0 = den.origin_multiplicity;
    if m0 >= 2 {
        reasons.push(FailureReason::MultipleAxisPole {
            point: AxisPoint::Origin,
            multiplicity: m0,
        });
    } else if m0 == 1 {
        let n0 = n.first().cloned().unwrap_or_default();
        let k = Rational::new(n0, den.without_origin[0].clone());
        let pole = AxisPole {
            point: AxisPoint::Origin,
            residue_estimate: crate::number::rational_to_f64(&k),
            residue_sign: if k.is_positive() { 1 } else { -1 },
            residue: Some(k.clone()),
            residue_is_real: true,
        };
        if !k.is_positive() {
            reasons.push(FailureReason::NegativeResidue { pole: pole.clone() });
        }
        axis_poles.push(pole);
    }

    // Poles on the axis away from the origin.
    if !den.axis_roots.is_empty() {
        let (ne, no) = axis_parts(&n);
        let (dre, dro) = axis_parts(&den.cofactor);
        // A = N_e D_re + x N_o D_ro, B = N_o D_re - N_e D_ro.
        let a_poly = add(
            &realroot::multiply(&ne, &dre),
            &shift_x(&realroot::multiply(&no, &dro)),
        );
        let b_poly = add(
            &realroot::multiply(&no, &dre),
            &neg(&realroot::multiply(&ne, &dro)),
        );
        let g_der = realroot::derivative(&den.axis_gcd);
        for root in &den.axis_roots {
            let point = frequency_point(root);
            if root.multiplicity > 1 {
                reasons.push(FailureReason::MultipleAxisPole {
                    point,
                    multiplicity: root.multiplicity,
                });
                continue;
            }
            let a_sign = realroot::sign_at_root(&a_poly, &root.factor, &root.location);
            let b_sign = realroot::sign_at_root(&b_poly, &root.factor, &root.location);
            let gd_sign = realroot::sign_at_root(&g_der, &root.factor, &root.location);
            let k_sign = -gd_sign * b_sign;
            let estimate = residue_estimate(&n, &den.cofactor, &g_der, root);
            let pole = AxisPole {
                point,
                residue: None,
                residue_estimate: estimate,
                residue_sign: if a_sign == 0 { k_sign } else { 0 },
                residue_is_real: a_sign == 0,
            };
            if a_sign != 0 {
                reasons.push(FailureReason::NonRealResidue { pole: pole.clone() });
            } else if k_sign <= 0 {
                reasons.push(FailureReason::NegativeResidue { pole: pole.clone() });
            }
            axis_poles.push(pole);
        }
    }

    // The right half plane.
    if den.right_half_plane_count > 0 {
        reasons.push(FailureReason::RightHalfPlanePole {
            count: den.right_half_plane_count,
            witness: den
                .right_half_plane_witness
                .clone()
                .unwrap_or(PoleWitness::Estimate {
                    re: f64::NAN,
                    im: f64::NAN,
                }),
        });
    }
    let denominator_routh = den.routh.clone();

    // Condition 5: the real part.
    let (ne, no) = axis_parts(&n);
    let (de, do_) = axis_parts(&d);
    let p = add(
        &realroot::multiply(&ne, &de),
        &shift_x(&realroot::multiply(&no, &do_)),
    );
    let real_part = real_part_certificate(&p);
    let mut touches_zero = Vec::new();
    if !real_part.identically_zero {
        if let Some((omega, value)) = negative_point(&p, &real_part) {
            let x = &omega * &omega;
            let e = realroot::eval_rational(&de, &x);
            let o = realroot::eval_rational(&do_, &x);
            let magnitude = &e * &e + &x * &o * &o;
            reasons.push(FailureReason::NegativeRealPart {
                omega,
                value: value / magnitude,
            });
        } else {
            for r in &real_part.positive_roots {
                touches_zero.push(frequency_point(r));
            }
            if p.first().is_some_and(|c| c.is_zero()) {
                touches_zero.insert(0, AxisPoint::Origin);
            }
        }
    }

    // The quick screen: N + D strictly Hurwitz. Above the table degree only the interlacing
    // certificate is tried: an exact array of a large `N + D` with rows of zeros (`s^22 + 1`)
    // grows without bound, and the screen is only a necessary condition.
    let sum = to_rationals(&add(&n, &d));
    let screen = if sum.len() > super::routh::ROUTH_TABLE_MAX_DEGREE + 1 {
        super::routh::interlacing_table(&sum)
    } else {
        hurwitz_test(&sum).ok()
    };

    Ok(PositiveRealReport {
        positive_real: reasons.is_empty(),
        reasons,
        lossless: real_part.identically_zero,
        numerator: n,
        denominator: d,
        cancelled_factor: cancelled,
        axis_poles,
        real_part,
        denominator_routh,
        screen,
        touches_zero,
        from_f64: false,
    })
}

/// The pole structure of a denominator `D = s^m Q D_r` with `Q(s) = g(-s^2)`.
#[derive(Debug, Clone)]
pub(crate) struct DenominatorAnalysis {
    /// `m`, the multiplicity of the pole at the origin.
    pub origin_multiplicity: usize,
    /// `D / s^m`.
    pub without_origin: Vec<BigInt>,
    /// `g = gcd(D'_e, D'_o)` in `x = w^2`.
    pub axis_gcd: Vec<BigInt>,
    /// The positive roots of `g`: the poles `+-j w`, `w^2` = root, with multiplicity.
    pub axis_roots: Vec<PositiveRoot>,
    /// `D / Q = s^m D_r`, the cofactor of the finite axis poles.
    pub cofactor: Vec<BigInt>,
    /// The Routh array of `D_r`.
    pub routh: RouthTable,
    /// The number of right-half-plane roots of `D` with multiplicity.
    pub right_half_plane_count: usize,
    /// One of them.
    pub right_half_plane_witness: Option<PoleWitness>,
}

/// Splits a nonzero denominator into its origin, imaginary-axis and remaining factors and counts
/// its right-half-plane roots exactly.
pub(crate) fn analyze_denominator(d: &[BigInt]) -> DenominatorAnalysis {
    let m0 = d.iter().take_while(|c| c.is_zero()).count();
    let d_prime: Vec<BigInt> = d[m0..].to_vec();
    let (dpe, dpo) = axis_parts(&d_prime);
    let g = realroot::gcd(&dpe, &dpo);
    let deg_g = realroot::degree(&g).unwrap_or(0);
    let q = axis_factor(&g);
    let d_r = realroot::exact_division(&d_prime, &q).expect("the axis factor divides");
    let mut rhp_count = 0usize;
    let mut rhp_witness = None;
    let roots = if deg_g > 0 {
        realroot::positive_roots(&g)
    } else {
        Vec::new()
    };
    let positive_with_mult: usize = roots.iter().map(|r| r.multiplicity).sum();
    if positive_with_mult < deg_g {
        // Roots of g that are not positive are pairs p, -p of D, one in the right half plane.
        rhp_count += deg_g - positive_with_mult;
        rhp_witness = symmetric_pair_witness(&g);
    }
    // The Routh array of D_r with a positive leading coefficient (the count is sign-invariant).
    let routh =
        hurwitz_test(&to_rationals(&realroot::primitive_part(&d_r))).expect("nonzero polynomial");
    if routh.right_half_plane_roots > 0 {
        rhp_count += routh.right_half_plane_roots;
        rhp_witness = Some(rhp_witness_of(&d_r));
    }
    let mut cofactor = vec![BigInt::zero(); m0];
    cofactor.extend(d_r.iter().cloned());
    DenominatorAnalysis {
        cofactor,
        origin_multiplicity: m0,
        without_origin: d_prime,
        axis_gcd: g,
        axis_roots: roots,
        routh,
        right_half_plane_count: rhp_count,
        right_half_plane_witness: rhp_witness,
    }
}

pub(crate) fn frequency_point(root: &PositiveRoot) -> AxisPoint {
    let loc = refine_relative(root);
    let x = loc.estimate();
    AxisPoint::Frequency {
        omega_squared: loc,
        omega_estimate: x.sqrt(),
    }
}

/// The root's location refined to a relative width of `2^-30` (for display and estimates).
fn refine_relative(root: &PositiveRoot) -> RootLocation {
    let width = root.location.hi() * Rational::new(1.into(), BigInt::from(1u64) << 30);
    realroot::refine(&root.factor, &root.location, &width)
}

/// A float estimate of `K = -F(j w0) / g'(x0)`, `F = N / (s D_r)`.
fn residue_estimate(n: &[BigInt], d_r: &[BigInt], g_der: &[BigInt], root: &PositiveRoot) -> f64 {
    let loc = realroot::refine(
        &root.factor,
        &root.location,
        &(root.location.hi() * Rational::new(1.into(), BigInt::from(1u64) << 52)),
    );
    let x0 = loc.estimate();
    let w0 = x0.sqrt();
    let s = num_complex::Complex64::new(0.0, w0);
    let eval_c = |p: &[BigInt]| {
        p.iter()
            .rev()
            .fold(num_complex::Complex64::new(0.0, 0.0), |acc, c| {
                acc * s + crate::number::rational_to_f64(&Rational::from_integer(c.clone()))
            })
    };
    let f = eval_c(n) / (s * eval_c(d_r));
    -f.re / eval_f64(g_der, x0)
}

/// A right-half-plane root of `g(-s^2)` from a non-positive root of `g`.
fn symmetric_pair_witness(g: &[BigInt]) -> Option<PoleWitness> {
    let q = axis_factor(g);
    let roots = float_roots(&q);
    roots
        .into_iter()
        .filter(|z| z.re > 1e-12 * (1.0 + z.norm()))
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .map(|z| PoleWitness::SymmetricPair { re: z.re, im: z.im })
}

/// A right-half-plane root of `p`: exact if it is real, a float estimate otherwise.
fn rhp_witness_of(p: &[BigInt]) -> PoleWitness {
    let real = realroot::isolate_positive_roots(p);
    if let Some(loc) = real.into_iter().next() {
        return PoleWitness::RealPositive(loc);
    }
    let roots = float_roots(p);
    match roots.into_iter().max_by(|a, b| a.re.total_cmp(&b.re)) {
        Some(z) => PoleWitness::Estimate { re: z.re, im: z.im },
        None => PoleWitness::Estimate {
            re: f64::NAN,
            im: f64::NAN,
        },
    }
}

/// Float roots of an integer polynomial (used for witnesses only, never for a decision).
fn float_roots(p: &[BigInt]) -> Vec<num_complex::Complex64> {
    let coeffs: Vec<f64> = p
        .iter()
        .map(|c| crate::number::rational_to_f64(&Rational::from_integer(c.clone())))
        .collect();
    crate::poly::roots(&crate::poly::Poly::from_ascending(coeffs))
}

/// The certificate that `p(x) >= 0` on `x > 0` (or not): its positive roots, sign and Sturm
/// sequence.
pub(crate) fn real_part_certificate(p: &[BigInt]) -> RealPartCertificate {
    if p.is_empty() {
        return RealPartCertificate {
            p: Vec::new(),
            identically_zero: true,
            positive_roots: Vec::new(),
            sign_at_infinity: 0,
            sturm: None,
        };
    }
    let mut roots = realroot::positive_roots(p);
    for r in roots.iter_mut() {
        r.location = refine_relative(r);
    }
    let deg = realroot::degree(p).unwrap_or(0);
    let sturm = if deg <= STURM_DISPLAY_MAX_DEGREE && deg > 0 {
        let g = realroot::gcd(p, &realroot::derivative(p));
        let sqf = if realroot::degree(&g) == Some(0) {
            p.to_vec()
        } else {
            realroot::exact_division(&realroot::primitive_part(p), &g).expect("gcd divides")
        };
        let mut sqf = sqf;
        let z = sqf.iter().take_while(|c| c.is_zero()).count();
        sqf.drain(..z);
        let seq = realroot::sturm_sequence(&sqf);
        let count = realroot::sturm_count_positive(&seq);
        Some((seq, count))
    } else {
        None
    };
    RealPartCertificate {
        p: p.to_vec(),
        identically_zero: false,
        positive_roots: roots,
        sign_at_infinity: realroot::sign_at_infinity(p),
        sturm,
    }
}

/// A rational `w` with `P(w^2) < 0` and the exact value `P(w^2)`, if there is one: `P` is then
/// not nonnegative on `x > 0`.
pub(crate) fn negative_point(
    p: &[BigInt],
    cert: &RealPartCertificate,
) -> Option<(Rational, Rational)> {
    let odd = cert.positive_roots.iter().any(|r| r.multiplicity % 2 == 1);
    if !odd && cert.sign_at_infinity > 0 {
        return None;
    }
    // Make the gaps between root locations open intervals of positive length, starting above 0.
    let mut roots = cert.positive_roots.clone();
    loop {
        let mut changed = false;
        if let Some(first) = roots.first_mut() {
            if first.location.lo().is_zero() {
                first.location = realroot::bisect(&first.factor, &first.location);
                changed = true;
            }
        }
        for i in 1..roots.len() {
            if roots[i - 1].location.hi() >= roots[i].location.lo() {
                let wa = roots[i - 1].location.hi() - roots[i - 1].location.lo();
                let wb = roots[i].location.hi() - roots[i].location.lo();
                let j = if wa >= wb { i - 1 } else { i };
                roots[j].location = realroot::bisect(&roots[j].factor, &roots[j].location);
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    let mut gaps: Vec<(Rational, Option<Rational>)> = Vec::new();
    let mut a = Rational::zero();
    for r in &roots {
        gaps.push((a.clone(), Some(r.location.lo().clone())));
        a = r.location.hi().clone();
    }
    gaps.push((a, None));
    for (lo, hi) in gaps {
        let omega = realroot::rational_sqrt_between(&lo, hi.as_ref());
        let x = &omega * &omega;
        let value = realroot::eval_rational(p, &x);
        if value.is_negative() {
            return Some((omega, value));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};

    fn r(v: &[i64]) -> Vec<Rational> {
        v.iter().map(|&c| rat(c)).collect()
    }

    fn test(num: &[i64], den: &[i64]) -> PositiveRealReport {
        positive_real_parts(&r(num), &r(den)).unwrap()
    }

    #[test]
    fn resistor_inductor_capacitor() {
        assert!(test(&[3], &[1]).positive_real);
        let l = test(&[0, 2], &[1]);
        assert!(l.positive_real && l.lossless);
        assert_eq!(l.axis_poles[0].point, AxisPoint::Infinity);
        let c = test(&[1], &[0, 5]);
        assert!(c.positive_real && c.lossless);
        assert_eq!(c.axis_poles[0].residue, Some(ratio(1, 5)));
        assert!(test(&[1, 1], &[1]).positive_real);
    }

    #[test]
    fn lc_tank_is_lossless_with_real_residue() {
        // Z = s / (s^2 + 4): K = 1 at w = 2.
        let z = test(&[0, 1], &[4, 0, 1]);
        assert!(z.positive_real, "{:?}", z.reasons);
        assert!(z.lossless);
        assert_eq!(z.axis_poles.len(), 1);
        assert!((z.axis_poles[0].residue_estimate - 1.0).abs() < 1e-12);
        // Z = -s / (s^2 + 4): negative residue.
        let z = test(&[0, -1], &[4, 0, 1]);
        assert!(matches!(
            z.reasons[0],
            FailureReason::NegativeResidue { .. }
        ));
        // A Foster form with a pole at the origin too: 1/s + s/(s^2 + 4) = (2 s^2 + 4)/(s^3 + 4 s).
        let z = test(&[4, 0, 2], &[0, 4, 0, 1]);
        assert!(z.positive_real, "{:?}", z.reasons);
        assert_eq!(z.axis_poles.len(), 2);
        assert!((z.axis_poles[1].residue_estimate - 1.0).abs() < 1e-12);
        // Z = 1 / (s^2 + 4): the residue at j2 is imaginary.
        let z = test(&[1], &[4, 0, 1]);
        assert!(z
            .reasons
            .iter()
            .any(|r| matches!(r, FailureReason::NonRealResidue { .. })));
    }

    #[test]
    fn negative_real_part_is_witnessed() {
        // Z = (s^2 + s + 1) / (s^2 + 2 s + 100): Re Z < 0 near w^2 in (1, 100)... check the witness.
        let z = test(&[1, 1, 1], &[100, 2, 1]);
        let w = z
            .reasons
            .iter()
            .find_map(|r| match r {
                FailureReason::NegativeRealPart { omega, value } => {
                    Some((omega.clone(), value.clone()))
                }
                _ => None,
            })
            .expect("a negative real part");
        assert!(w.1.is_negative());
        let omega = crate::number::rational_to_f64(&w.0);
        let s = num_complex::Complex64::new(0.0, omega);
        let val = (s * s + s + 1.0) / (s * s + 2.0 * s + 100.0);
        assert!(val.re < 0.0);
        assert!((val.re - crate::number::rational_to_f64(&w.1)).abs() < 1e-12);
    }

    #[test]
    fn multiple_poles_and_degrees() {
        // (s + 1) / s^2: a double pole at the origin, degrees fine (Re Z = -1/w^2 is negative too,
        // as near any double axis pole).
        assert!(test(&[1, 1], &[0, 0, 1]).reasons.iter().any(|r| matches!(
            r,
            FailureReason::MultipleAxisPole {
                point: AxisPoint::Origin,
                multiplicity: 2
            }
        )));
        assert!(test(&[1], &[1, 0, 2, 0, 1])
            .reasons
            .iter()
            .any(|r| matches!(
                r,
                FailureReason::MultipleAxisPole {
                    multiplicity: 2,
                    ..
                }
            )));
        assert!(matches!(
            test(&[0, 0, 1], &[1]).reasons[0],
            FailureReason::DegreeDifference { .. }
        ));
        assert!(matches!(
            test(&[1], &[1, 2, 1]).reasons[0],
            FailureReason::DegreeDifference { .. }
        ));
    }

    #[test]
    fn right_half_plane_poles() {
        // Z = 1 / (s - 1).
        let z = test(&[1], &[-1, 1]);
        assert!(z.reasons.iter().any(|r| matches!(
            r,
            FailureReason::RightHalfPlanePole {
                count: 1,
                witness: PoleWitness::RealPositive(_)
            }
        )));
        // Z = (s + 1) / (s^2 - s + 1): complex RHP pair.
        let z = test(&[1, 1], &[1, -1, 1]);
        assert!(z
            .reasons
            .iter()
            .any(|r| matches!(r, FailureReason::RightHalfPlanePole { count: 2, .. })));
        // Z = s / (s^2 - 1): a pair p, -p found through the axis gcd.
        let z = test(&[0, 1], &[-1, 0, 1]);
        assert!(z
            .reasons
            .iter()
            .any(|r| matches!(r, FailureReason::RightHalfPlanePole { count: 1, .. })));
    }

    #[test]
    fn touching_zero_and_cancellation() {
        // Z = (s^2 + 1) / (s^2 + s + 1): Re Z(jw) = (1 - w^2)^2 / |D|^2 touches zero at w = 1.
        let z = test(&[1, 0, 1], &[1, 1, 1]);
        assert!(z.positive_real, "{:?}", z.reasons);
        assert_eq!(z.touches_zero.len(), 1);
        assert_eq!(z.real_part.positive_roots[0].multiplicity, 2);
        // (s + 1)(s + 2) / ((s + 1)(s + 3)) cancels to (s + 2) / (s + 3).
        let z = test(&[2, 3, 1], &[3, 4, 1]);
        assert!(z.positive_real);
        assert_eq!(
            z.cancelled_factor,
            Some(vec![BigInt::from(1), BigInt::from(1)])
        );
        assert_eq!(z.denominator, vec![BigInt::from(3), BigInt::from(1)]);
    }

    #[test]
    fn screen_is_consistent() {
        let z = test(&[2, 3, 1], &[3, 4, 1]);
        assert!(z.screen_passed());
        let z = test(&[1], &[-1, 1]);
        assert!(!z.screen_passed() || !z.positive_real);
    }
}
