//! The [`Network`] type: a two-terminal network of series and parallel connections.
//!
//! A network is a tree. Its leaves are two-terminal [`Element`]s in the canonical (electrical,
//! impedance) form used by every realization method:
//!
//! | element | impedance `Z(s)` |
//! | --- | --- |
//! | resistance `R` | `R` |
//! | inductance `L` | `L s` |
//! | capacitance `C` | `1 / (C s)` |
//!
//! Its inner nodes are [`Network::Series`] (impedances add: `Z = Z_1 + ... + Z_n`) and
//! [`Network::Parallel`] (admittances add: `1/Z = 1/Z_1 + ... + 1/Z_n`), and the Brune section
//! ([`Network::Brune`]), the one place where a realization needs a magnetic coupling. The Brune
//! section is kept in its T form: series arm `L1 s`, shunt arm `L2 s + 1/(C2 s)`, series arm `L3 s`,
//! then the load, so that
//!
//! ```text
//! Z = L1 s + 1 / ( 1/(L2 s + 1/(C2 s)) + 1/(L3 s + Z_load) ),
//! ```
//!
//! with `L1 L2 + L2 L3 + L3 L1 = 0`: one of `L1`, `L3` is negative and the T is built as a pair of
//! perfectly coupled inductors with primary `Lp = L1 + L2`, secondary `Ls = L2 + L3` and mutual
//! inductance `M = L2` (`M^2 = Lp Ls`, coupling coefficient 1), equivalently an inductance `Lp`
//! followed by an ideal transformer of ratio `1 : M/Lp` (Brune 1931; Guillemin ch. 9).
//!
//! The mapping of the canonical elements onto mechanical and electrical parts lives in
//! [`crate::domain`]; this module only knows impedances. [`Network::impedance`] recomputes the
//! impedance exactly over [`Rational`]; [`Network::impedance_at`] evaluates it in `f64` complex
//! arithmetic (for checks against floating data and simulators).
//!
//! An empty [`Network::Series`] is a short circuit (`Z = 0`); an empty [`Network::Parallel`] is an
//! open circuit, whose impedance is not a rational function: [`Network::impedance`] reports it as
//! [`NetworkError::OpenCircuit`].
//!
//! # References
//! - O. Brune, "Synthesis of a finite two-terminal network whose driving-point impedance is a
//!   prescribed function of frequency", J. Math. Phys. 10 (1931).
//! - E. A. Guillemin, "Synthesis of Passive Networks", Wiley (1957).

use crate::number::{format_f64, Rational};
use crate::poly::algebraic::{RealAlgebraic, RealNumber};
use crate::poly::{Poly, RationalFunction};
use num_complex::Complex64;
use num_traits::{Signed, Zero};
use std::fmt;

/// The kind of a canonical two-terminal element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ElementKind {
    /// `Z = R`.
    Resistance,
    /// `Z = L s`.
    Inductance,
    /// `Z = 1 / (C s)`.
    Capacitance,
}

impl ElementKind {
    /// The usual one-letter symbol (`R`, `L`, `C`).
    pub fn symbol(self) -> &'static str {
        match self {
            ElementKind::Resistance => "R",
            ElementKind::Inductance => "L",
            ElementKind::Capacitance => "C",
        }
    }
}

/// How exactly an element value is known.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Exactness {
    /// The value is the exact rational [`Element::value`].
    #[default]
    Exact,
    /// The value is this irrational algebraic number; [`Element::value`] holds the nearest `f64`.
    Algebraic(Box<RealAlgebraic>),
    /// The value came from a step carried out on `f64` roundings of irrational numbers;
    /// [`Element::value`] is that floating result (see the realization's verification bound).
    Rounded,
}

impl Exactness {
    /// `exact`, `algebraic` or `rounded`.
    pub fn name(&self) -> &'static str {
        match self {
            Exactness::Exact => "exact",
            Exactness::Algebraic(_) => "algebraic",
            Exactness::Rounded => "rounded",
        }
    }

    /// The exactness of `c / x` for an element of value `x` (`c` rational, nonzero).
    pub fn reciprocal_scaled(&self, c: &Rational) -> Exactness {
        match self {
            Exactness::Algebraic(a) => Exactness::Algebraic(Box::new(a.reciprocal_scaled(c))),
            e => e.clone(),
        }
    }

    /// The exactness of `c x` for an element of value `x` (`c` rational, nonzero).
    pub fn scaled(&self, c: &Rational) -> Exactness {
        match self {
            Exactness::Algebraic(a) => Exactness::Algebraic(Box::new(a.scaled(c))),
            e => e.clone(),
        }
    }
}

/// A canonical two-terminal element with a positive value.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// What the element is.
    pub kind: ElementKind,
    /// Its value in SI units (ohm, henry, farad in the electrical reading): exact, or the nearest
    /// `f64` when [`Element::exactness`] says so.
    pub value: Rational,
    /// How exactly the value is known.
    pub exactness: Exactness,
}

impl Element {
    /// A resistance.
    pub fn resistance(value: Rational) -> Self {
        Element {
            kind: ElementKind::Resistance,
            value,
            exactness: Exactness::Exact,
        }
    }
    /// An inductance.
    pub fn inductance(value: Rational) -> Self {
        Element {
            kind: ElementKind::Inductance,
            value,
            exactness: Exactness::Exact,
        }
    }
    /// A capacitance.
    pub fn capacitance(value: Rational) -> Self {
        Element {
            kind: ElementKind::Capacitance,
            value,
            exactness: Exactness::Exact,
        }
    }

    /// The element's impedance as an exact rational function of `s`.
    pub fn impedance(&self) -> RationalFunction<Rational> {
        let v = self.value.clone();
        match self.kind {
            ElementKind::Resistance => RationalFunction::constant(v),
            ElementKind::Inductance => RationalFunction::constant(v) * RationalFunction::s(),
            ElementKind::Capacitance => {
                // 1/(C s): the caller guarantees C > 0, so the inversion cannot fail.
                (RationalFunction::constant(v) * RationalFunction::s())
                    .inv()
                    .expect("a capacitance is positive")
            }
        }
    }

    /// The element's impedance at the complex frequency `s`.
    pub fn impedance_at(&self, s: Complex64) -> Complex64 {
        let v = crate::number::rational_to_f64(&self.value);
        match self.kind {
            ElementKind::Resistance => Complex64::new(v, 0.0),
            ElementKind::Inductance => s * v,
            ElementKind::Capacitance => Complex64::new(1.0, 0.0) / (s * v),
        }
    }
}

/// The Brune section in T form (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct BruneSection {
    /// First series arm of the T, `L1` (may be negative).
    pub l1: Rational,
    /// Shunt-arm inductance `L2` (the mutual inductance `M`), positive.
    pub l2: Rational,
    /// Second series arm of the T, `L3` (may be negative).
    pub l3: Rational,
    /// Shunt-arm capacitance `C2`, positive.
    pub c2: Rational,
    /// The network terminating the section.
    pub load: Network,
    /// Whether the values came from `f64` roundings of irrational numbers.
    pub rounded: bool,
}

impl BruneSection {
    /// Primary inductance of the coupled pair, `Lp = L1 + L2`.
    pub fn primary(&self) -> Rational {
        &self.l1 + &self.l2
    }
    /// Secondary inductance of the coupled pair, `Ls = L2 + L3`.
    pub fn secondary(&self) -> Rational {
        &self.l2 + &self.l3
    }
    /// Mutual inductance `M = L2`.
    pub fn mutual(&self) -> Rational {
        self.l2.clone()
    }
    /// Turns ratio `n = M / Lp` of the ideal transformer in the equivalent "inductance `Lp` and ideal
    /// transformer" form (1 : n).
    pub fn turns_ratio(&self) -> Rational {
        self.mutual() / self.primary()
    }
    /// Whether the T is realizable by perfectly coupled inductors: `L2 > 0`, `C2 > 0`, `Lp >= 0`,
    /// `Ls >= 0` and `L1 L2 + L2 L3 + L3 L1 = 0`.
    pub fn is_physical(&self) -> bool {
        let closure = &self.l1 * &self.l2 + &self.l2 * &self.l3 + &self.l3 * &self.l1;
        self.l2.is_positive()
            && self.c2.is_positive()
            && !self.primary().is_negative()
            && !self.secondary().is_negative()
            && closure.is_zero()
    }
}

/// A two-terminal network (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub enum Network {
    /// A single element.
    Element(Element),
    /// Elements whose impedances add. Empty: a short circuit.
    Series(Vec<Network>),
    /// Elements whose admittances add. Empty: an open circuit.
    Parallel(Vec<Network>),
    /// A Brune section with coupled inductors, terminated by its load.
    Brune(Box<BruneSection>),
}

/// Errors from evaluating a network.
#[derive(Debug, Clone, PartialEq)]
pub enum NetworkError {
    /// The network (or a part of it that decides the whole) is an open circuit.
    OpenCircuit,
}

impl fmt::Display for NetworkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NetworkError::OpenCircuit => write!(f, "the network is an open circuit"),
        }
    }
}

impl std::error::Error for NetworkError {}

/// An impedance that may be infinite (an open circuit).
enum Imm {
    Finite(RationalFunction<Rational>),
    Open,
}

impl Network {
    /// A resistance `R`.
    pub fn r(value: Rational) -> Self {
        Network::Element(Element::resistance(value))
    }
    /// An inductance `L`.
    pub fn l(value: Rational) -> Self {
        Network::Element(Element::inductance(value))
    }
    /// A capacitance `C`.
    pub fn c(value: Rational) -> Self {
        Network::Element(Element::capacitance(value))
    }
    /// An element of value `x`: exact when rational, else algebraic with the nearest `f64`.
    pub fn element(kind: ElementKind, x: &RealNumber) -> Self {
        let (value, exactness) = match x {
            RealNumber::Rational(r) => (r.clone(), Exactness::Exact),
            RealNumber::Algebraic(a) => (x.rounded(), Exactness::Algebraic(Box::new(a.clone()))),
        };
        Network::Element(Element {
            kind,
            value,
            exactness,
        })
    }
    /// An element whose value came from rounded irrational numbers.
    pub fn rounded(kind: ElementKind, value: Rational) -> Self {
        Network::Element(Element {
            kind,
            value,
            exactness: Exactness::Rounded,
        })
    }
    /// Whether every value in the network is exact.
    pub fn is_exact(&self) -> bool {
        match self {
            Network::Element(e) => e.exactness == Exactness::Exact,
            Network::Series(p) | Network::Parallel(p) => p.iter().all(|x| x.is_exact()),
            Network::Brune(b) => !b.rounded && b.load.is_exact(),
        }
    }
    /// A short circuit.
    pub fn short() -> Self {
        Network::Series(Vec::new())
    }

    /// Series connection that flattens nested series nodes and drops short circuits, so that the
    /// tree stays canonical (`Series([x])` becomes `x`).
    pub fn series(parts: Vec<Network>) -> Self {
        let mut flat = Vec::new();
        for p in parts {
            match p {
                Network::Series(inner) => flat.extend(inner),
                other => flat.push(other),
            }
        }
        if flat.len() == 1 {
            flat.pop().expect("one part")
        } else {
            Network::Series(flat)
        }
    }

    /// Parallel connection that flattens nested parallel nodes (`Parallel([x])` becomes `x`).
    pub fn parallel(parts: Vec<Network>) -> Self {
        let mut flat = Vec::new();
        for p in parts {
            match p {
                Network::Parallel(inner) => flat.extend(inner),
                other => flat.push(other),
            }
        }
        if flat.len() == 1 {
            flat.pop().expect("one part")
        } else {
            Network::Parallel(flat)
        }
    }

    /// The exact driving-point impedance `Z(s)`.
    pub fn impedance(&self) -> Result<RationalFunction<Rational>, NetworkError> {
        match self.imm() {
            Imm::Finite(z) => Ok(z),
            Imm::Open => Err(NetworkError::OpenCircuit),
        }
    }

    fn imm(&self) -> Imm {
        match self {
            Network::Element(e) => Imm::Finite(e.impedance()),
            Network::Series(parts) => {
                let mut z = RationalFunction::constant(Rational::zero());
                for p in parts {
                    match p.imm() {
                        Imm::Finite(zp) => z = z + zp,
                        Imm::Open => return Imm::Open,
                    }
                }
                Imm::Finite(z)
            }
            Network::Parallel(parts) => {
                let mut y = RationalFunction::constant(Rational::zero());
                for p in parts {
                    match p.imm() {
                        Imm::Finite(zp) => {
                            if zp.is_zero() {
                                return Imm::Finite(zp);
                            }
                            y = y + zp.inv().expect("nonzero impedance");
                        }
                        Imm::Open => {}
                    }
                }
                if y.is_zero() {
                    Imm::Open
                } else {
                    Imm::Finite(y.inv().expect("nonzero admittance"))
                }
            }
            Network::Brune(b) => {
                let s = RationalFunction::s();
                let l1 = RationalFunction::constant(b.l1.clone()) * s.clone();
                let shunt =
                    Network::series(vec![Network::l(b.l2.clone()), Network::c(b.c2.clone())]);
                let l3 = RationalFunction::constant(b.l3.clone()) * s;
                let tail = match b.load.imm() {
                    Imm::Finite(z) => Imm::Finite(l3 + z),
                    Imm::Open => Imm::Open,
                };
                let zs = match shunt.imm() {
                    Imm::Finite(z) => z,
                    Imm::Open => unreachable!("a series LC arm is finite"),
                };
                let middle = match tail {
                    Imm::Finite(t) => {
                        if t.is_zero() || zs.is_zero() {
                            RationalFunction::constant(Rational::zero())
                        } else {
                            let y = zs.inv().expect("nonzero") + t.inv().expect("nonzero");
                            y.inv().expect("a sum of two positive-real admittances")
                        }
                    }
                    Imm::Open => zs,
                };
                Imm::Finite(l1 + middle)
            }
        }
    }

    /// The exact impedance as an unreduced pair `(N, D)`, `Z = N / D`, computed with polynomial
    /// products only (no gcd, so it is cheap even when the values are long rationals); `None`
    /// for an open circuit. Two networks have the same impedance exactly when `N1 D2 = N2 D1`.
    pub fn impedance_pair(&self) -> Option<(Poly<Rational>, Poly<Rational>)> {
        type P = Poly<Rational>;
        let one = || P::one();
        let s = || P::monomial(Rational::from_integer(1.into()), 1);
        let parallel = |acc: Option<(P, P)>, z: Option<(P, P)>| -> Result<Option<(P, P)>, ()> {
            // Admittance sum; an open member is skipped, a short one shorts the whole.
            match (acc, z) {
                (a, None) => Ok(a),
                (_, Some((n, _))) if n.is_zero() => Err(()),
                (None, Some(z)) => Ok(Some(z)),
                (Some((an, ad)), Some((n, d))) => {
                    // 1/Z = ad/an + d/n = (ad n + d an) / (an n).
                    let yn = ad * n.clone() + d * an.clone();
                    Ok(Some(normalize_pair(an * n, yn)))
                }
            }
        };
        match self {
            Network::Element(e) => Some(match e.kind {
                ElementKind::Resistance => (P::constant(e.value.clone()), one()),
                ElementKind::Inductance => (s().scale(&e.value), one()),
                ElementKind::Capacitance => (one(), s().scale(&e.value)),
            }),
            Network::Series(parts) => {
                let mut acc = (P::zero(), one());
                for p in parts {
                    let (n, d) = p.impedance_pair()?;
                    acc = normalize_pair(acc.0 * d.clone() + n * acc.1.clone(), acc.1 * d);
                }
                Some(acc)
            }
            Network::Parallel(parts) => {
                let mut acc = None;
                for p in parts {
                    match parallel(acc, p.impedance_pair()) {
                        Ok(a) => acc = a,
                        Err(()) => return Some((P::zero(), one())),
                    }
                }
                acc
            }
            Network::Brune(b) => {
                let zs = (
                    P::from_ascending(vec![
                        Rational::from_integer(1.into()),
                        Rational::from_integer(0.into()),
                        &b.l2 * &b.c2,
                    ]),
                    s().scale(&b.c2),
                );
                let tail = b
                    .load
                    .impedance_pair()
                    .map(|(n, d)| (s().scale(&b.l3) * d.clone() + n, d));
                let middle = match parallel(Some(zs), tail) {
                    Ok(m) => m.expect("the shunt arm is finite"),
                    Err(()) => (P::zero(), one()),
                };
                Some(normalize_pair(
                    s().scale(&b.l1) * middle.1.clone() + middle.0,
                    middle.1,
                ))
            }
        }
    }

    /// The impedance at the complex frequency `s`, in `f64` complex arithmetic. An open circuit
    /// gives an infinite value.
    pub fn impedance_at(&self, s: Complex64) -> Complex64 {
        let inf = Complex64::new(f64::INFINITY, 0.0);
        match self {
            Network::Element(e) => e.impedance_at(s),
            Network::Series(parts) => parts
                .iter()
                .fold(Complex64::new(0.0, 0.0), |acc, p| acc + p.impedance_at(s)),
            Network::Parallel(parts) => {
                let mut y = Complex64::new(0.0, 0.0);
                for p in parts {
                    let z = p.impedance_at(s);
                    if z.is_finite() {
                        y += Complex64::new(1.0, 0.0) / z;
                    }
                }
                if y == Complex64::new(0.0, 0.0) {
                    inf
                } else {
                    Complex64::new(1.0, 0.0) / y
                }
            }
            Network::Brune(b) => {
                let f = crate::number::rational_to_f64;
                let zs = s * f(&b.l2) + Complex64::new(1.0, 0.0) / (s * f(&b.c2));
                let zl = b.load.impedance_at(s);
                let tail = s * f(&b.l3) + zl;
                let mid = if tail.is_finite() {
                    Complex64::new(1.0, 0.0)
                        / (Complex64::new(1.0, 0.0) / zs + Complex64::new(1.0, 0.0) / tail)
                } else {
                    zs
                };
                s * f(&b.l1) + mid
            }
        }
    }

    /// The elements in depth-first order (a Brune section contributes none: see
    /// [`Network::element_count`]).
    pub fn elements(&self) -> Vec<&Element> {
        let mut out = Vec::new();
        self.collect(&mut out);
        out
    }

    fn collect<'a>(&'a self, out: &mut Vec<&'a Element>) {
        match self {
            Network::Element(e) => out.push(e),
            Network::Series(p) | Network::Parallel(p) => p.iter().for_each(|x| x.collect(out)),
            Network::Brune(b) => b.load.collect(out),
        }
    }

    /// The number of physical parts: elements, plus three for each Brune section (its two coupled
    /// inductors and its capacitor).
    pub fn element_count(&self) -> usize {
        match self {
            Network::Element(_) => 1,
            Network::Series(p) | Network::Parallel(p) => p.iter().map(|x| x.element_count()).sum(),
            Network::Brune(b) => 3 + b.load.element_count(),
        }
    }

    /// The number of Brune sections (each needs coupled inductors or an ideal transformer).
    pub fn brune_sections(&self) -> usize {
        match self {
            Network::Element(_) => 0,
            Network::Series(p) | Network::Parallel(p) => p.iter().map(|x| x.brune_sections()).sum(),
            Network::Brune(b) => 1 + b.load.brune_sections(),
        }
    }

    /// Whether every element value is positive and every Brune section is physical.
    pub fn is_passive(&self) -> bool {
        match self {
            Network::Element(e) => e.value.is_positive(),
            Network::Series(p) | Network::Parallel(p) => p.iter().all(|x| x.is_passive()),
            Network::Brune(b) => b.is_physical() && b.load.is_passive(),
        }
    }

    /// The network with every value rounded to its nearest `f64` and marked
    /// [`Exactness::Rounded`] (the values of an expansion that ran on roundings). A Brune
    /// section keeps its coupling perfect: `L3` is recomputed from the rounded `L1` and `L2` by
    /// the closure relation `L3 = -L1 L2 / (L1 + L2)`.
    pub fn rounded_to_f64(&self) -> Network {
        let r = super::round_to_f64;
        match self {
            Network::Element(e) => Network::Element(Element {
                kind: e.kind,
                value: r(&e.value),
                exactness: match e.exactness {
                    Exactness::Exact => Exactness::Rounded,
                    ref x => x.clone(),
                },
            }),
            Network::Series(p) => Network::Series(p.iter().map(|x| x.rounded_to_f64()).collect()),
            Network::Parallel(p) => {
                Network::Parallel(p.iter().map(|x| x.rounded_to_f64()).collect())
            }
            Network::Brune(b) => {
                let l1 = r(&b.l1);
                let l2 = r(&b.l2);
                let sum = &l1 + &l2;
                let l3 = if num_traits::Zero::is_zero(&sum) {
                    b.l3.clone()
                } else {
                    -(&l1 * &l2) / sum
                };
                Network::Brune(Box::new(BruneSection {
                    l1,
                    l2,
                    l3,
                    c2: r(&b.c2),
                    load: b.load.rounded_to_f64(),
                    rounded: true,
                }))
            }
        }
    }

    /// The dual network: series and parallel swapped, `R -> 1/R`, `L -> C`, `C -> L` with the same
    /// values, so that `Z_dual = 1 / Z` (with a unit reference resistance). Brune sections have no
    /// series-parallel dual and are returned as `None`.
    pub fn dual(&self) -> Option<Network> {
        Some(match self {
            Network::Element(e) => {
                let one = Rational::from_integer(1.into());
                let (kind, value, exactness) = match e.kind {
                    ElementKind::Resistance => (
                        ElementKind::Resistance,
                        &one / &e.value,
                        e.exactness.reciprocal_scaled(&one),
                    ),
                    ElementKind::Inductance => (
                        ElementKind::Capacitance,
                        e.value.clone(),
                        e.exactness.clone(),
                    ),
                    ElementKind::Capacitance => (
                        ElementKind::Inductance,
                        e.value.clone(),
                        e.exactness.clone(),
                    ),
                };
                // The reciprocal of an algebraic resistance is re-rounded from its exact value.
                let value = match &exactness {
                    Exactness::Algebraic(a) => RealNumber::Algebraic((**a).clone()).rounded(),
                    _ => value,
                };
                Network::Element(Element {
                    kind,
                    value,
                    exactness,
                })
            }
            Network::Series(p) => {
                Network::Parallel(p.iter().map(|x| x.dual()).collect::<Option<Vec<_>>>()?)
            }
            Network::Parallel(p) => {
                Network::Series(p.iter().map(|x| x.dual()).collect::<Option<Vec<_>>>()?)
            }
            Network::Brune(_) => return None,
        })
    }
}

/// Scales `(N, D)` by one rational so that all coefficients are integers without a common
/// factor (the quotient is unchanged; it keeps the unreduced pair's numbers small).
fn normalize_pair(n: Poly<Rational>, d: Poly<Rational>) -> (Poly<Rational>, Poly<Rational>) {
    use num_integer::Integer;
    let mut l = num_bigint::BigInt::from(1);
    for c in n.ascending().iter().chain(d.ascending()) {
        l = l.lcm(c.denom());
    }
    let mut g = num_bigint::BigInt::from(0);
    for c in n.ascending().iter().chain(d.ascending()) {
        g = g.gcd(&(c.numer() * (&l / c.denom())));
    }
    if g.is_zero() {
        return (n, d);
    }
    let k = Rational::new(l, g);
    (n.scale(&k), d.scale(&k))
}

impl fmt::Display for Network {
    /// A one-line algebraic form, for example `R(2) + (L(1) || C(1/2))`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Network::Element(e) => write!(
                f,
                "{}({})",
                e.kind.symbol(),
                crate::number::format_rational(&e.value)
            ),
            Network::Series(p) if p.is_empty() => write!(f, "short"),
            Network::Parallel(p) if p.is_empty() => write!(f, "open"),
            Network::Series(p) | Network::Parallel(p) => {
                let sep = if matches!(self, Network::Series(_)) {
                    " + "
                } else {
                    " || "
                };
                for (i, x) in p.iter().enumerate() {
                    if i > 0 {
                        write!(f, "{sep}")?;
                    }
                    let nested = matches!(
                        x,
                        Network::Series(_) | Network::Parallel(_) | Network::Brune(_)
                    );
                    if nested {
                        write!(f, "({x})")?;
                    } else {
                        write!(f, "{x}")?;
                    }
                }
                Ok(())
            }
            Network::Brune(b) => write!(
                f,
                "brune[L1={}, L2={}, L3={}, C2={}; {}]",
                format_f64(crate::number::rational_to_f64(&b.l1), 6),
                format_f64(crate::number::rational_to_f64(&b.l2), 6),
                format_f64(crate::number::rational_to_f64(&b.l3), 6),
                format_f64(crate::number::rational_to_f64(&b.c2), 6),
                b.load
            ),
        }
    }
}
