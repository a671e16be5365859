//! Exact partial-fraction expansion and the passive/active split of the report's appendix C.3.
//!
//! For `F = N / D` over the rationals,
//! `F(s) = P(s) + sum_phi sum_{k=1}^{m_phi} r_{phi,k}(s) / phi(s)^k`
//! where `P` is the polynomial part, `D = prod phi^{m_phi}` runs over the distinct factors and
//! `deg r_{phi,k} < deg phi`. The factors are found exactly where `D` factors over `Q` into
//! linear and quadratic pieces: a square-free decomposition, then the rational roots of each
//! square-free factor (a root `p/q` has `q | lc`, so `lc * root` is an integer: an isolating
//! interval narrower than `1/lc` holds at most one candidate, tested exactly), then a remaining
//! quadratic (a complex pair, or two irrational real roots), or an even remainder `eta(s^2)` whose
//! rational roots in `s^2` give quadratics `s^2 - y0`. The terms of a factor of multiplicity `m`
//! come from `R/D = A/phi^m + B/C` with `A = R C^{-1} mod phi^m` (extended Euclid) and the
//! `phi`-adic expansion of `A`. Real poles give `r / (s - p)^k`; complex pairs give real
//! second-order terms `(b s + c) / (s^2 + p s + q)^k`. What does not factor this way is kept as
//! one exact term `A / phi^m` and its residues are also given in floating point, which the
//! expansion says ([`PartialFractions::exact`]).
//!
//! The report's eq. 45 writes the expansion of eq. 44 with first-order terms
//! `1 / (s/k + 1/b) = k / (s + k/b)` (a spring `k` in series with a damper `b`) and quadratic terms
//! `1 / (s^2/k_2 + s/k_1 + 1/b)`; as docs/errata.md says, the poles of eq. 44 are the double poles
//! `-3/5` and `-5/6`, so those quadratic terms are the `r / (s - p)^2` terms of the double poles
//! (not element admittances). [`split_passive`] classifies each term by the exact positive-real
//! test ([`crate::passivity`]): a term is *passive* if it is positive real by itself, and the
//! reason is given either way. This is C.3's heuristic: a sum of non-positive-real terms can be
//! positive real, so the split says which terms a passive network can realize one by one, not
//! whether the whole function is passive.
//!
//! # References
//! - The report, appendix C.3, eq. 44-45; errata E4-5.
//! - J. von zur Gathen and J. Gerhard, *Modern Computer Algebra*, sec. 4.1 and 5.11 (extended
//!   Euclid, partial fractions).

use crate::limits::{LimitExceeded, MAX_PFE_COST, MAX_POSITIVITY_COST};
use crate::number::{rat, rational_to_f64, Rational};
use crate::passivity::{coefficient_bits, is_positive_real, FailureReason};
use crate::poly::{realroot, Poly, RationalFunction};
use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{Signed, Zero};

/// One term of a partial-fraction expansion.
#[derive(Debug, Clone, PartialEq)]
pub enum PfeTerm {
    /// `coefficient * s^power`, from the polynomial part.
    Monomial {
        /// The coefficient.
        coefficient: Rational,
        /// The power of `s`.
        power: usize,
    },
    /// `residue / (s - pole)^order` for a rational real pole.
    RealPole {
        /// The pole.
        pole: Rational,
        /// The order of the term (1 up to the multiplicity of the pole).
        order: usize,
        /// The coefficient.
        residue: Rational,
    },
    /// `(b s + c) / (s^2 + p s + q)^order` for an irreducible quadratic (a complex pair or two
    /// irrational real poles).
    Quadratic {
        /// The coefficient of `s` in the numerator.
        b: Rational,
        /// The constant of the numerator.
        c: Rational,
        /// The coefficient of `s` in the factor.
        p: Rational,
        /// The constant of the factor.
        q: Rational,
        /// The order of the term.
        order: usize,
    },
    /// `numerator / factor^multiplicity` for a factor that was not split over `Q` (degree > 2),
    /// exact, with floating-point residues at its (simple) roots when the multiplicity is 1.
    Unfactored {
        /// The numerator, of lower degree than `factor^multiplicity`.
        numerator: Poly<Rational>,
        /// The factor.
        factor: Poly<Rational>,
        /// Its multiplicity in the denominator.
        multiplicity: usize,
        /// `(pole, residue)` pairs in floating point (empty for a repeated factor).
        float_residues: Vec<(Complex64, Complex64)>,
    },
}

impl PfeTerm {
    /// The term as an exact rational function.
    pub fn to_function(&self) -> RationalFunction<Rational> {
        match self {
            PfeTerm::Monomial { coefficient, power } => {
                RationalFunction::from_poly(Poly::monomial(coefficient.clone(), *power))
            }
            PfeTerm::RealPole {
                pole,
                order,
                residue,
            } => {
                let f = Poly::from_ascending(vec![-pole.clone(), rat(1)]);
                RationalFunction::new(Poly::constant(residue.clone()), f.pow(*order as u32))
                    .expect("nonzero factor")
            }
            PfeTerm::Quadratic { b, c, p, q, order } => {
                let f = Poly::from_ascending(vec![q.clone(), p.clone(), rat(1)]);
                RationalFunction::new(
                    Poly::from_ascending(vec![c.clone(), b.clone()]),
                    f.pow(*order as u32),
                )
                .expect("nonzero factor")
            }
            PfeTerm::Unfactored {
                numerator,
                factor,
                multiplicity,
                ..
            } => RationalFunction::new(numerator.clone(), factor.pow(*multiplicity as u32))
                .expect("nonzero factor"),
        }
    }
}

impl std::fmt::Display for PfeTerm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PfeTerm::Monomial { coefficient, power } => match power {
                0 => write!(f, "{coefficient}"),
                1 => write!(f, "{coefficient}*s"),
                _ => write!(f, "{coefficient}*s^{power}"),
            },
            PfeTerm::RealPole {
                pole,
                order,
                residue,
            } => {
                let factor = if pole.is_zero() {
                    "s".to_string()
                } else if pole.is_negative() {
                    format!("(s + {})", -pole.clone())
                } else {
                    format!("(s - {pole})")
                };
                if *order == 1 {
                    write!(f, "{residue}/{factor}")
                } else {
                    write!(f, "{residue}/{factor}^{order}")
                }
            }
            PfeTerm::Quadratic { b, c, p, q, order } => {
                let fac = Poly::from_ascending(vec![q.clone(), p.clone(), rat(1)]);
                let num = Poly::from_ascending(vec![c.clone(), b.clone()]);
                if *order == 1 {
                    write!(f, "({num})/({fac})")
                } else {
                    write!(f, "({num})/({fac})^{order}")
                }
            }
            PfeTerm::Unfactored {
                numerator,
                factor,
                multiplicity,
                ..
            } => {
                if *multiplicity == 1 {
                    write!(f, "({numerator})/({factor})")
                } else {
                    write!(f, "({numerator})/({factor})^{multiplicity}")
                }
            }
        }
    }
}

/// An exact partial-fraction expansion.
#[derive(Debug, Clone, PartialEq)]
pub struct PartialFractions {
    /// The polynomial part as monomials, then the fractions, poles sorted by factor.
    pub terms: Vec<PfeTerm>,
    /// Whether every factor of the denominator was split into linear and quadratic factors over
    /// `Q` (otherwise some term is [`PfeTerm::Unfactored`], with float residues).
    pub exact: bool,
}

impl PartialFractions {
    /// The sum of the terms, exactly (equal to the expanded function).
    pub fn sum(&self) -> RationalFunction<Rational> {
        self.terms
            .iter()
            .fold(RationalFunction::zero(), |acc, t| &acc + &t.to_function())
    }
}

/// `(g, u, v)` with `u a + v b = g = gcd(a, b)` (monic).
fn extended_gcd(
    a: &Poly<Rational>,
    b: &Poly<Rational>,
) -> (Poly<Rational>, Poly<Rational>, Poly<Rational>) {
    let (mut r0, mut r1) = (a.clone(), b.clone());
    let (mut s0, mut s1) = (Poly::one(), Poly::zero());
    let (mut t0, mut t1) = (Poly::zero(), Poly::one());
    while !r1.is_zero() {
        let (q, r) = r0.div_rem(&r1).expect("nonzero divisor");
        r0 = std::mem::replace(&mut r1, r);
        let s2 = &s0 - &(&q * &s1);
        s0 = std::mem::replace(&mut s1, s2);
        let t2 = &t0 - &(&q * &t1);
        t0 = std::mem::replace(&mut t1, t2);
    }
    let lc = r0.leading();
    let inv = Rational::from_integer(1.into()) / lc;
    (r0.scale(&inv), s0.scale(&inv), t0.scale(&inv))
}

fn rem(a: &Poly<Rational>, b: &Poly<Rational>) -> Poly<Rational> {
    a.div_rem(b).expect("nonzero divisor").1
}

/// The rational roots of a square-free integer polynomial (ascending), exactly.
fn rational_roots(f: &[BigInt]) -> Vec<Rational> {
    let mut out = Vec::new();
    let f = realroot::trim(f.to_vec());
    if f.is_empty() {
        return out;
    }
    if f[0].is_zero() {
        out.push(Rational::zero());
    }
    let lc = f.last().expect("nonzero").abs();
    let lcr = Rational::from_integer(lc.clone());
    let width = Rational::new(1.into(), lc.clone() * 2);
    let reflected: Vec<BigInt> = f
        .iter()
        .enumerate()
        .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
        .collect();
    for (poly, sign) in [(&f, 1i64), (&reflected, -1i64)] {
        for loc in realroot::isolate_positive_roots(poly) {
            let loc = realroot::refine(poly, &loc, &width);
            let candidate = match &loc {
                realroot::RootLocation::Exact(r) => Some(r.clone()),
                realroot::RootLocation::Interval { lo, hi } => {
                    // The only integer k with lo < k / lc < hi, if any.
                    let k = (lo * &lcr).floor() + Rational::from_integer(1.into());
                    let r = k / &lcr;
                    (&r < hi && realroot::sign_at(poly, &r) == 0).then_some(r)
                }
            };
            if let Some(r) = candidate {
                out.push(r * rat(sign));
            }
        }
    }
    out.sort();
    out
}

/// Splits a square-free rational polynomial into linear and quadratic factors over `Q` where it
/// can: `(rational roots, quadratic factors (monic), the rest (monic, degree > 2 or 1))`.
fn split_factor(f: &Poly<Rational>) -> (Vec<Rational>, Vec<Poly<Rational>>, Poly<Rational>) {
    let roots = rational_roots(&f.to_integer_primitive());
    let mut rest = f.monic();
    for r in &roots {
        rest = rest
            .div_rem(&Poly::from_ascending(vec![-r.clone(), rat(1)]))
            .expect("nonzero")
            .0;
    }
    let mut quadratics = Vec::new();
    match rest.degree_or_zero() {
        0 => {}
        2 => {
            quadratics.push(rest.monic());
            rest = Poly::one();
        }
        _ => {
            // An even remainder eta(s^2): rational roots y0 of eta give s^2 - y0.
            let asc = rest.ascending();
            if asc.iter().skip(1).step_by(2).all(|c| c.is_zero()) {
                let eta = Poly::from_ascending(asc.iter().step_by(2).cloned().collect());
                for y0 in rational_roots(&eta.to_integer_primitive()) {
                    let quad = Poly::from_ascending(vec![-y0, rat(0), rat(1)]);
                    rest = rest.div_rem(&quad).expect("nonzero").0;
                    quadratics.push(quad);
                }
                if rest.degree_or_zero() == 2 {
                    quadratics.push(rest.monic());
                    rest = Poly::one();
                }
            }
        }
    }
    (roots, quadratics, rest.monic())
}

/// The exact partial-fraction expansion of `f`.
///
/// A denominator with more than one distinct factor needs an inverse modulo each factor power
/// (extended Euclid over `Q`), whose cost grows steeply with the degree and the coefficients: it
/// is refused before that work when `deg D * max(deg D, bits)` exceeds
/// [`crate::limits::MAX_PFE_COST`] (`bits` of the largest integer coefficient of `N` or `D`).
/// A single repeated linear factor `(s - p)^m` needs no inverse: its residues are the Taylor
/// coefficients of the numerator at `p` ([`taylor_at`]), so `1/(s+1)^1000` expands at once.
pub fn partial_fractions(
    f: &RationalFunction<Rational>,
) -> Result<PartialFractions, LimitExceeded> {
    let (poly, proper) = f.polynomial_part();
    let mut terms = Vec::new();
    for (k, c) in poly.ascending().iter().enumerate() {
        if !c.is_zero() {
            terms.push(PfeTerm::Monomial {
                coefficient: c.clone(),
                power: k,
            });
        }
    }
    let mut exact = true;
    if proper.is_zero() {
        return Ok(PartialFractions { terms, exact });
    }
    let r = proper.num().clone();
    let d = proper.den().clone();
    // The distinct factors phi with multiplicities.
    let mut factors: Vec<(Poly<Rational>, usize)> = Vec::new();
    for (sqf, m) in d.square_free() {
        let (roots, quads, rest) = split_factor(&sqf);
        for root in roots {
            factors.push((Poly::from_ascending(vec![-root, rat(1)]), m));
        }
        for q in quads {
            factors.push((q, m));
        }
        if rest.degree_or_zero() > 0 {
            factors.push((rest, m));
        }
    }
    if factors.len() > 1 {
        let n = d.degree_or_zero();
        let cost = n.saturating_mul(n.max(coefficient_bits(&r)).max(coefficient_bits(&d)));
        if cost > MAX_PFE_COST {
            return Err(LimitExceeded::new(
                format!(
                    "the cost of the partial-fraction expansion of a denominator of degree {n} \
                     with {} distinct factors (degree times the larger of degree and \
                     coefficient bits; lower the degree of the function)",
                    factors.len()
                ),
                cost,
                MAX_PFE_COST,
                "cauer::limits::MAX_PFE_COST",
            ));
        }
    }
    for (phi, m) in factors {
        let phim = phi.pow(m as u32);
        let cofactor = d.div_rem(&phim).expect("factor divides").0;
        // A = R C^{-1} mod phi^m.
        let (_, inv, _) = extended_gcd(&rem(&cofactor, &phim), &phim);
        let mut a = rem(&(&r * &inv), &phim);
        match phi.degree_or_zero() {
            1 => {
                let pole = -phi.coeff(0);
                // phi-adic digits of A: A = sum a_j (s - pole)^j, the Taylor coefficients.
                let digits = taylor_at(&a, &pole, m);
                for (j, dgt) in digits.into_iter().enumerate() {
                    if !dgt.is_zero() {
                        terms.push(PfeTerm::RealPole {
                            pole: pole.clone(),
                            order: m - j,
                            residue: dgt,
                        });
                    }
                }
            }
            2 => {
                let mut digits = Vec::new();
                for _ in 0..m {
                    let (q, rr) = a.div_rem(&phi).expect("nonzero");
                    digits.push(rr);
                    a = q;
                }
                for (j, dgt) in digits.into_iter().enumerate() {
                    if !dgt.is_zero() {
                        terms.push(PfeTerm::Quadratic {
                            b: dgt.coeff(1),
                            c: dgt.coeff(0),
                            p: phi.coeff(1),
                            q: phi.coeff(0),
                            order: m - j,
                        });
                    }
                }
            }
            _ => {
                exact = false;
                let float_residues = if m == 1 {
                    let fp = phi.map_f64();
                    let dfp = fp.derivative();
                    let af = a.map_f64();
                    crate::poly::roots(&fp)
                        .into_iter()
                        .map(|p| (p, af.eval_complex(p) / dfp.eval_complex(p)))
                        .collect()
                } else {
                    Vec::new()
                };
                terms.push(PfeTerm::Unfactored {
                    numerator: a,
                    factor: phi,
                    multiplicity: m,
                    float_residues,
                });
            }
        }
    }
    Ok(PartialFractions { terms, exact })
}

/// The first `count` Taylor coefficients of `a` at `p`: `a(s) = sum_j d_j (s - p)^j`, exactly,
/// in integer arithmetic. With `a = A / L` (`A` integer, `L` the lcm of the denominators) and
/// `p = u / v`, `B(x) = v^n A(x / v)` has integer coefficients, `C(y) = B(u + y)` is its
/// integer Taylor shift (`n^2 / 2` multiply-adds, no gcd), and `d_j = C_j v^j / (v^n L)`.
fn taylor_at(a: &Poly<Rational>, p: &Rational, count: usize) -> Vec<Rational> {
    use num_integer::Integer;
    let c = a.ascending();
    if c.is_empty() {
        return vec![Rational::zero(); count];
    }
    let n = c.len() - 1;
    let l = c.iter().fold(BigInt::from(1), |acc, x| acc.lcm(x.denom()));
    let (u, v) = (p.numer().clone(), p.denom().clone());
    let mut vpow = vec![BigInt::from(1); n + 1];
    for k in 1..=n {
        vpow[k] = &vpow[k - 1] * &v;
    }
    let mut b: Vec<BigInt> = (0..=n)
        .map(|k| c[k].numer() * (&l / c[k].denom()) * &vpow[n - k])
        .collect();
    for i in 0..n {
        for k in (i..n).rev() {
            let t = &u * &b[k + 1];
            b[k] += t;
        }
    }
    let den = &vpow[n] * &l;
    (0..count)
        .map(|j| {
            if j <= n {
                Rational::new(&b[j] * &vpow[j], den.clone())
            } else {
                Rational::zero()
            }
        })
        .collect()
}

/// Why a term is or is not realizable by itself with passive elements.
#[derive(Debug, Clone, PartialEq)]
pub enum TermVerdict {
    /// A nonnegative constant: a damper (resistor) `b`.
    Damper {
        /// The damping (resistance).
        b: Rational,
    },
    /// A nonnegative multiple of `s`: an inerter (inductor).
    Inertance {
        /// The coefficient of `s`.
        m: Rational,
    },
    /// `k / s` with `k > 0`: a spring (capacitor `1/k`).
    Spring {
        /// The stiffness.
        k: Rational,
    },
    /// `k / (s + k/b)` with `k, b > 0`: a spring `k` in series with a damper `b` (eq. 45's
    /// `1 / (s/k + 1/b)`).
    SpringDamperSeries {
        /// The stiffness.
        k: Rational,
        /// The damping.
        b: Rational,
    },
    /// Another positive-real term (a quadratic), realizable by itself.
    PositiveReal,
    /// Not positive real by itself, with the reasons of the exact test.
    Active {
        /// The reasons.
        reasons: Vec<FailureReason>,
    },
}

/// A term with its verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassifiedTerm {
    /// The term.
    pub term: PfeTerm,
    /// Whether it is passive by itself.
    pub passive: bool,
    /// Why.
    pub verdict: TermVerdict,
}

/// The split of C.3: `Z = Z_passive + Z_active`.
#[derive(Debug, Clone, PartialEq)]
pub struct PassiveSplit {
    /// The expansion it is based on.
    pub expansion: PartialFractions,
    /// Every term with its verdict.
    pub terms: Vec<ClassifiedTerm>,
    /// The sum of the passive terms.
    pub passive: RationalFunction<Rational>,
    /// The sum of the other terms.
    pub active: RationalFunction<Rational>,
}

/// Expands `z` in partial fractions and classifies each term as passive or not (C.3).
///
/// The exact positive-real tests of the terms share the budget
/// [`crate::limits::MAX_POSITIVITY_COST`] (a bound of [`crate::passivity::positivity_cost`] of
/// each term, summed in order). A term beyond it is classified by its degrees when they decide
/// (`1/(s+1)^1000` is not positive real: its degrees differ by 1000, and that is its reason);
/// otherwise the split is refused with that limit before the test.
///
/// `Z = (s^2 + 2 s - 1) / (s^2 - 1) = 1 + 1/(s - 1) + 1/(s + 1)` has a pole in the right half
/// plane; the split keeps `1 + 1/(s + 1)` as the passive part and `1/(s - 1)` as the rest:
///
/// ```
/// use cauer::number::rat;
/// use cauer::passivity::is_positive_real;
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::synthesis::{partial_fractions, split_passive};
///
/// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
/// let f = |n: &[i64], d: &[i64]| RationalFunction::new(p(n), p(d)).unwrap();
/// let z = f(&[1, 2, -1], &[1, 0, -1]);
/// let expansion = partial_fractions(&z).unwrap();
/// assert!(expansion.exact);
/// assert_eq!(expansion.terms.len(), 3);
/// assert_eq!(expansion.sum(), z);
/// let split = split_passive(&z).unwrap();
/// assert_eq!(split.passive, f(&[1, 2], &[1, 1]));
/// assert_eq!(split.active, f(&[1], &[1, -1]));
/// assert_eq!(&split.passive + &split.active, z);
/// assert!(is_positive_real(&split.passive).positive_real);
/// ```
pub fn split_passive(z: &RationalFunction<Rational>) -> Result<PassiveSplit, LimitExceeded> {
    let expansion = partial_fractions(z)?;
    let mut terms = Vec::new();
    let mut passive = RationalFunction::zero();
    // The exact tests of all the terms share one budget (`(s+1)^100/(s+2)^100` has 100 terms):
    // first the terms that only the test decides, refused together before any test if they
    // exceed it, then, while it lasts, those whose degrees already decide (for their full
    // reasons; past the budget their reason is the degrees).
    let costs: Vec<usize> = expansion.terms.iter().map(term_cost).collect();
    let by_degree: Vec<Option<FailureReason>> = expansion.terms.iter().map(degree_reason).collect();
    let needed: usize = costs
        .iter()
        .zip(&by_degree)
        .filter(|(_, d)| d.is_none())
        .map(|(c, _)| *c)
        .fold(0, usize::saturating_add);
    if needed > MAX_POSITIVITY_COST {
        return Err(LimitExceeded::new(
            format!(
                "the cost of the exact positive-real tests of the terms of the expansion that \
                 their degrees do not decide (degree times the larger of degree and coefficient \
                 bits, summed over {} terms; lower the degree of the function)",
                by_degree.iter().filter(|d| d.is_none()).count()
            ),
            needed,
            MAX_POSITIVITY_COST,
            "cauer::limits::MAX_POSITIVITY_COST",
        ));
    }
    let mut budget = MAX_POSITIVITY_COST - needed;
    for (k, t) in expansion.terms.iter().enumerate() {
        // The term as a function is formed only to be tested or summed: `(s+2)^k` for each
        // of a thousand terms would be the whole cost.
        let (positive_real, reasons) = match &by_degree[k] {
            Some(reason) if costs[k] > budget => (false, vec![reason.clone()]),
            decided => {
                if decided.is_some() {
                    budget -= costs[k];
                }
                let report = is_positive_real(&t.to_function());
                (report.positive_real, report.reasons)
            }
        };
        let verdict = if !positive_real {
            TermVerdict::Active { reasons }
        } else {
            match t {
                PfeTerm::Monomial {
                    coefficient,
                    power: 0,
                } => TermVerdict::Damper {
                    b: coefficient.clone(),
                },
                PfeTerm::Monomial { coefficient, .. } => TermVerdict::Inertance {
                    m: coefficient.clone(),
                },
                PfeTerm::RealPole {
                    pole,
                    order: 1,
                    residue,
                } if pole.is_zero() => TermVerdict::Spring { k: residue.clone() },
                PfeTerm::RealPole {
                    pole,
                    order: 1,
                    residue,
                } => TermVerdict::SpringDamperSeries {
                    k: residue.clone(),
                    b: residue / (-pole.clone()),
                },
                _ => TermVerdict::PositiveReal,
            }
        };
        let is_passive = positive_real;
        if is_passive {
            passive = &passive + &t.to_function();
        }
        terms.push(ClassifiedTerm {
            term: t.clone(),
            passive: is_passive,
            verdict,
        });
    }
    // The expansion is exact, so the active part is the rest: one subtraction rather than a
    // sum of (possibly a hundred) terms, each normalized by a gcd.
    let active = z - &passive;
    Ok(PassiveSplit {
        expansion,
        terms,
        passive,
        active,
    })
}

/// An upper bound of [`crate::passivity::positivity_cost`] of a term, from its parts (without
/// forming the term): the degree `n` of its denominator times the larger of `n` and a bound of its coefficients'
/// bits (`(s - u/v)^k` scaled to integers has coefficients below `2^k max(|u|, v)^k`).
fn term_cost(t: &PfeTerm) -> usize {
    let rbits = |x: &Rational| (x.numer().bits() + x.denom().bits()) as usize;
    let pbits = coefficient_bits;
    let (n, b) = match t {
        PfeTerm::Monomial { coefficient, power } => (*power, rbits(coefficient)),
        PfeTerm::RealPole {
            pole,
            order,
            residue,
        } => (*order, order * (1 + rbits(pole)) + rbits(residue)),
        PfeTerm::Quadratic { b, c, p, q, order } => (
            2 * order,
            order * (2 + rbits(p) + rbits(q)) + rbits(b) + rbits(c),
        ),
        PfeTerm::Unfactored {
            numerator,
            factor,
            multiplicity,
            ..
        } => {
            let d = factor.degree_or_zero();
            (
                d * multiplicity,
                multiplicity * (d + pbits(factor)) + pbits(numerator),
            )
        }
    };
    n.saturating_mul(n.max(b))
}

/// The exact reason a term is not positive real that its degrees give alone, without the test:
/// `r / phi^k` with `k deg phi >= 2` (and `s^k` with `k >= 2`) has degrees differing by more than
/// one. `None` when the degrees do not decide.
fn degree_reason(t: &PfeTerm) -> Option<FailureReason> {
    let (numerator_degree, denominator_degree) = match t {
        PfeTerm::Monomial { power, .. } => (*power, 0),
        PfeTerm::RealPole { order, .. } => (0, *order),
        PfeTerm::Quadratic { b, order, .. } => (usize::from(!b.is_zero()), 2 * order),
        PfeTerm::Unfactored {
            numerator,
            factor,
            multiplicity,
            ..
        } => (
            numerator.degree_or_zero(),
            factor.degree_or_zero() * multiplicity,
        ),
    };
    (numerator_degree.abs_diff(denominator_degree) > 1).then_some(FailureReason::DegreeDifference {
        numerator_degree,
        denominator_degree,
    })
}

/// A float view of a term's main numbers, for display: `(pole or factor root, coefficient)`.
pub fn term_estimate(t: &PfeTerm) -> (f64, f64) {
    match t {
        PfeTerm::Monomial { coefficient, .. } => (0.0, rational_to_f64(coefficient)),
        PfeTerm::RealPole { pole, residue, .. } => {
            (rational_to_f64(pole), rational_to_f64(residue))
        }
        PfeTerm::Quadratic { q, b, .. } => (rational_to_f64(q).sqrt(), rational_to_f64(b)),
        PfeTerm::Unfactored { .. } => (f64::NAN, f64::NAN),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::ratio;

    fn f(num: &[i64], den: &[i64]) -> RationalFunction<Rational> {
        RationalFunction::new(
            Poly::from_ascending(num.iter().map(|&c| rat(c)).collect()),
            Poly::from_ascending(den.iter().map(|&c| rat(c)).collect()),
        )
        .unwrap()
    }

    #[test]
    fn taylor_coefficients_are_the_residues_of_a_linear_factor() {
        // (3s + 1)^7 / (2s + 3)^9: the Taylor shift at -3/2 gives every residue, exactly.
        let num = Poly::from_ascending(vec![rat(1), rat(3)]).pow(7);
        let den = Poly::from_ascending(vec![rat(3), rat(2)]).pow(9);
        let z = RationalFunction::new(num, den).unwrap();
        let e = partial_fractions(&z).unwrap();
        assert!(e.exact);
        // Orders 9 down to 2: the numerator has degree 7 in (s + 3/2).
        assert_eq!(e.terms.len(), 8);
        assert_eq!(e.sum(), z);
        // The Taylor coefficients of s^2 at 1/2: 1/4 + (s - 1/2) + (s - 1/2)^2, then zeros.
        let a = Poly::from_ascending(vec![rat(0), rat(0), rat(1)]);
        let half = ratio(1, 2);
        assert_eq!(
            taylor_at(&a, &half, 4),
            vec![ratio(1, 4), rat(1), rat(1), rat(0)]
        );
    }

    #[test]
    fn large_expansions_are_fast_or_a_named_limit() {
        // One pole of multiplicity 300: one term, decided by its degrees past the test budget.
        let z = RationalFunction::new(
            Poly::constant(rat(1)),
            Poly::from_ascending(vec![rat(1), rat(1)]).pow(300),
        )
        .unwrap();
        let split = split_passive(&z).unwrap();
        assert_eq!(split.terms.len(), 1);
        assert!(matches!(
            &split.terms[0].verdict,
            TermVerdict::Active { reasons } if reasons == &[FailureReason::DegreeDifference {
                numerator_degree: 0,
                denominator_degree: 300,
            }]
        ));
        assert_eq!(split.active, z);
        // Two distinct factors of multiplicity 120: refused before the inverses.
        let den = &Poly::from_ascending(vec![rat(1), rat(1)]).pow(120)
            * &Poly::from_ascending(vec![rat(2), rat(1)]).pow(120);
        let z = RationalFunction::new(Poly::constant(rat(1)), den).unwrap();
        let err = partial_fractions(&z).unwrap_err();
        assert_eq!(err.constant, "cauer::limits::MAX_PFE_COST");
        assert!(
            err.what.contains("degree 240 with 2 distinct factors"),
            "{err}"
        );
    }

    #[test]
    fn repeated_and_complex_poles() {
        // (s^4 + 1) / ((s + 1)^2 (s^2 + s + 1) s): polynomial part 0, five terms.
        let den = &(&Poly::from_ascending(vec![rat(1), rat(2), rat(1)])
            * &Poly::from_ascending(vec![rat(1), rat(1), rat(1)]))
            * &Poly::s();
        let z = RationalFunction::new(
            Poly::from_ascending(vec![rat(1), rat(0), rat(0), rat(0), rat(1)]),
            den,
        )
        .unwrap();
        let e = partial_fractions(&z).unwrap();
        assert!(e.exact);
        assert_eq!(e.sum(), z);
        assert!(e
            .terms
            .iter()
            .any(|t| matches!(t, PfeTerm::RealPole { order: 2, .. })));
        assert!(e
            .terms
            .iter()
            .any(|t| matches!(t, PfeTerm::Quadratic { .. })));
    }

    #[test]
    fn polynomial_part_and_rational_poles() {
        // (2 s^3 + 3) / (2 s^2 + 3 s + 1) = s - 3/2 + ... with poles -1/2 and -1.
        let z = f(&[3, 0, 0, 2], &[1, 3, 2]);
        let e = partial_fractions(&z).unwrap();
        assert_eq!(e.sum(), z);
        let poles: Vec<Rational> = e
            .terms
            .iter()
            .filter_map(|t| match t {
                PfeTerm::RealPole { pole, .. } => Some(pole.clone()),
                _ => None,
            })
            .collect();
        assert_eq!(poles, vec![rat(-1), ratio(-1, 2)]);
    }

    #[test]
    fn irreducible_cubic_falls_back_to_float_residues() {
        // 1 / (s^3 + 2 s + 5): no rational root (+-1, +-5 fail), one real root and a pair.
        let z = f(&[1], &[5, 2, 0, 1]);
        let e = partial_fractions(&z).unwrap();
        assert!(!e.exact);
        assert_eq!(e.sum(), z);
        match &e.terms[0] {
            PfeTerm::Unfactored { float_residues, .. } => {
                assert_eq!(float_residues.len(), 3);
                let total: Complex64 = float_residues.iter().map(|(_, r)| *r).sum();
                // The residues of a strictly proper 1/D with deg D = 3 sum to 0.
                assert!(total.norm() < 1e-12);
            }
            t => panic!("unexpected {t:?}"),
        }
        // An even quartic (s^2 + 1)(s^2 + 2) splits into quadratics.
        let z = f(&[1, 1], &[2, 0, 3, 0, 1]);
        let e = partial_fractions(&z).unwrap();
        assert!(e.exact);
        assert_eq!(e.sum(), z);
    }

    #[test]
    fn split_into_passive_and_active_terms() {
        // 1 + 2/(s + 1) - 1/(s + 3): the last term is active.
        let z = &(&f(&[1], &[1]) + &f(&[2], &[1, 1])) - &f(&[1], &[3, 1]);
        let s = split_passive(&z).unwrap();
        assert_eq!(s.terms.len(), 3);
        assert_eq!(s.terms.iter().filter(|t| t.passive).count(), 2);
        assert_eq!(&s.passive + &s.active, z);
        assert!(s
            .terms
            .iter()
            .any(|t| matches!(t.verdict, TermVerdict::SpringDamperSeries { .. })));
    }
}
