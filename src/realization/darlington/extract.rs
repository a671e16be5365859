//! Ladder extraction from a Darlington input impedance: full pole removal for transmission
//! zeros at infinity and at zero (Cauer's forms), zero shifting for each finite one.
//!
//! The immittance `W = a / b` (an impedance or an admittance, [`Kind`]) is kept as a pair of
//! exact polynomials, never normalized by a GCD. For a transmission zero at infinity the pole of
//! `W` at infinity is removed completely (`W <- W - (lead a / lead b) s`); at zero likewise
//! (`W <- W - (a(0) / b'(0)) / s`); then the remainder is inverted. For a finite zero
//! `s = +-j w`, `u = w^2`, the pole at infinity is removed only partially, by
//! `c = W(jw) / (jw)`, which is real because `Re W(jw) = 0` there, so that `W - c s` vanishes at
//! `+-jw` (zero shifting); its reciprocal then has the pole pair `r s / (s^2 + u)`,
//! `r = [b / (s q)](jw)` with `W - c s = (s^2 + u) q / b`, which is removed completely as a
//! resonator: a parallel tank in a series arm or a series tank in a shunt arm
//! (Guillemin 1957, ch. 11; Temes and LaPatra 1977, ch. 6; Saal and Ulbrich 1958).
//!
//! With exact data every division is exact and every quantity that the structure says is zero
//! (the imaginary part of `W(jw)/(jw)`, the remainders of the divisions by `s^2 + u`, a
//! coefficient that must vanish for the next pole to exist) is checked to be zero. When the
//! data came from a rounding (a numerical spectral factor), those quantities are tiny instead;
//! with [`Engine::tolerance_bits`] set, a coefficient at least that many bits below the largest
//! one (at the frequency scale `2^scale_exponent`) is set to zero, and the largest such relative
//! size is recorded in [`Engine::dropped`].

use super::DarlingtonError;
use crate::number::{rational_to_f64, Rational};
use crate::poly::Poly;
use crate::realization::Network;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::ladder::{Arm, Placement};

type P = Poly<Rational>;

/// Impedance or admittance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// An impedance: what is removed is a series arm.
    Z,
    /// An admittance: what is removed is a shunt arm.
    Y,
}

impl Kind {
    fn flip(self) -> Kind {
        match self {
            Kind::Z => Kind::Y,
            Kind::Y => Kind::Z,
        }
    }
    fn placement(self) -> Placement {
        match self {
            Kind::Z => Placement::Series,
            Kind::Y => Placement::Shunt,
        }
    }
}

/// A term removed from an immittance.
#[derive(Debug, Clone, PartialEq)]
enum Term {
    /// `a s`.
    Infinity(Rational),
    /// `a / s`.
    Zero(Rational),
    /// `r s / (s^2 + u)`.
    Pair(Rational, Rational),
}

/// The transmission zeros to place.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Zeros {
    /// How many at infinity.
    pub infinity: usize,
    /// How many at zero.
    pub zero: usize,
    /// The finite ones, `u = w^2`, in the order of extraction.
    pub finite: Vec<Rational>,
}

/// The extraction engine.
pub struct Engine {
    /// `None`: exact data, every structural zero must be exactly zero. `Some(k)`: coefficients
    /// `k` bits below the largest are structural zeros.
    pub tolerance_bits: Option<i64>,
    /// The frequency scale `2^scale_exponent` at which coefficient sizes are compared.
    pub scale_exponent: i64,
    /// The largest relative size of what was dropped (`2^-bits`), as `f64`.
    pub dropped: f64,
}

/// What the engine made.
pub struct Extracted {
    /// The arms, from the source.
    pub arms: Vec<Arm>,
    /// The terminating resistance the function ends in.
    pub termination: Rational,
}

/// Significant bits kept in the coefficients of an extraction on rounded data.
pub const KEEP_BITS: u64 = 384;

/// `x` rounded to `bits` significant bits (a dyadic rational; zero stays zero).
pub fn round_significant(x: &Rational, bits: u64) -> Rational {
    if x.is_zero() {
        return x.clone();
    }
    let (n, d) = (x.numer(), x.denom());
    let shift = bits as i64 - (n.bits() as i64 - d.bits() as i64);
    let one = num_bigint::BigInt::one();
    if shift >= 0 {
        let num: num_bigint::BigInt = (n << shift as usize) * 2 + d;
        let q = num.div_floor(&(d * 2u32));
        Rational::new(q, one << shift as usize)
    } else {
        // Here |x| has more than `bits` bits above the binary point: x / 2^-shift, rounded,
        // times 2^-shift.
        let dd = d << (-shift) as usize;
        let twice: num_bigint::BigInt = n * 2 + &dd;
        let q = twice.div_floor(&(&dd * 2));
        Rational::from_integer(q << (-shift) as usize)
    }
}

fn log2(x: &Rational) -> f64 {
    if x.is_zero() {
        return f64::NEG_INFINITY;
    }
    let (n, d) = (x.numer().abs(), x.denom().clone());
    let (bn, bd) = (n.bits() as i64, d.bits() as i64);
    // Leading 53 bits of each, for a log good to far better than a bit.
    let top = |v: &num_bigint::BigInt, b: i64| {
        let shift = (b - 60).max(0) as usize;
        let t: f64 = num_traits::ToPrimitive::to_f64(&(v >> shift)).unwrap_or(1.0);
        t.log2() + shift as f64
    };
    let _ = (bn, bd);
    top(&n, bn) - top(&d, bd)
}

impl Engine {
    /// The sizes `log2 |c_k| + k e` of `p`'s coefficients at the frequency scale.
    fn sizes(&self, p: &P) -> Vec<f64> {
        p.ascending()
            .iter()
            .enumerate()
            .map(|(k, c)| log2(c) + (k as i64 * self.scale_exponent) as f64)
            .collect()
    }

    /// Zeroes the coefficients of `p` that are structurally zero (rounded data only), at both
    /// ends of `p`.
    fn trim(&mut self, p: &P) -> P {
        let Some(bits) = self.tolerance_bits else {
            return p.clone();
        };
        let sizes = self.sizes(p);
        let top = sizes.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if !top.is_finite() {
            return p.clone();
        }
        let mut c = p.ascending().to_vec();
        let tiny = |k: usize| sizes[k] < top - bits as f64;
        let record = |k: usize, dropped: &mut f64| {
            *dropped = dropped.max(2f64.powf(sizes[k] - top));
        };
        let mut hi = c.len();
        while hi > 0 && (c[hi - 1].is_zero() || tiny(hi - 1)) {
            if !c[hi - 1].is_zero() {
                record(hi - 1, &mut self.dropped);
            }
            c[hi - 1] = Rational::zero();
            hi -= 1;
        }
        let mut lo = 0;
        while lo < hi && (c[lo].is_zero() || tiny(lo)) {
            if !c[lo].is_zero() {
                record(lo, &mut self.dropped);
            }
            c[lo] = Rational::zero();
            lo += 1;
        }
        // Rounded data: each coefficient is kept to KEEP_BITS significant bits, far below the
        // rounding of the data, so that the exact arithmetic does not grow without need.
        for x in c.iter_mut() {
            *x = round_significant(x, KEEP_BITS);
        }
        P::from_ascending(c)
    }

    /// Whether `x` is zero, structurally: exactly, or (rounded data) tiny against `scale`.
    fn negligible(&mut self, x: &Rational, scale: &Rational) -> bool {
        if x.is_zero() {
            return true;
        }
        let Some(bits) = self.tolerance_bits else {
            return false;
        };
        let d = log2(x) - log2(scale);
        if d < -(bits as f64) {
            self.dropped = self.dropped.max(2f64.powf(d));
            true
        } else {
            false
        }
    }

    /// `p / (s^2 + u)`, whose remainder must be a structural zero.
    fn divide_pair(&mut self, p: &P, u: &Rational, what: &str) -> Result<P, DarlingtonError> {
        let f = P::from_ascending(vec![u.clone(), Rational::zero(), Rational::one()]);
        let (q, r) = p
            .div_rem(&f)
            .map_err(|e| DarlingtonError::Extraction(e.to_string()))?;
        let scale = p
            .ascending()
            .iter()
            .map(|c| c.abs())
            .max()
            .unwrap_or_else(Rational::one);
        for c in r.ascending() {
            if !self.negligible(c, &scale) {
                return Err(DarlingtonError::Extraction(format!(
                    "{what}: s^2 + {} does not divide (relative remainder {:.2e}); the transmission zero at w^2 = {} is not a zero of the real part of the input immittance",
                    crate::number::fmt_value(u),
                    rational_to_f64(&(c.abs() / &scale)),
                    crate::number::fmt_value(u)
                )));
            }
        }
        Ok(q)
    }

    /// `x(s) / y(s)` at `s = j sqrt(u)` divided by `j sqrt(u)`, which must be real.
    fn axis_ratio(&mut self, x: &P, y: &P, u: &Rational) -> Result<Rational, DarlingtonError> {
        let (a0, a1) = crate::realization::mod_s2_plus(x, u);
        let sy = y.clone() * P::monomial(Rational::one(), 1);
        let (c0, c1) = crate::realization::mod_s2_plus(&sy, u);
        let den = &c0 * &c0 + &c1 * &c1 * u;
        if den.is_zero() {
            return Err(DarlingtonError::Extraction(format!(
                "the immittance has a pole at w^2 = {} where a transmission zero was expected",
                crate::number::fmt_value(u)
            )));
        }
        let re = &a0 * &c0 + &a1 * &c1 * u;
        let im = &a1 * &c0 - &a0 * &c1;
        let scale = re.abs() + (&im * &im * u).abs();
        if !self.negligible(&(&im * &im * u), &(&re * &re + scale)) {
            return Err(DarlingtonError::Extraction(format!(
                "the input immittance is not purely reactive at w^2 = {}, so that frequency is not a transmission zero",
                crate::number::fmt_value(u)
            )));
        }
        Ok(re / den)
    }

    /// The element of a removed term in an arm of kind `kind`.
    fn element(kind: Kind, term: &Term, reciprocal: bool) -> Network {
        // With s -> 1/s (a high-pass problem solved as a low-pass one), a s' = a / s and so on.
        let term = if reciprocal {
            match term {
                Term::Infinity(a) => Term::Zero(a.clone()),
                Term::Zero(a) => Term::Infinity(a.clone()),
                Term::Pair(r, u) => Term::Pair(r / u, Rational::one() / u),
            }
        } else {
            term.clone()
        };
        let one = Rational::one();
        match (kind, term) {
            (Kind::Z, Term::Infinity(a)) => Network::l(a),
            (Kind::Z, Term::Zero(a)) => Network::c(&one / a),
            (Kind::Y, Term::Infinity(a)) => Network::c(a),
            (Kind::Y, Term::Zero(a)) => Network::l(&one / a),
            // r s / (s^2 + u) as an impedance: L = r / u in parallel with C = 1 / r.
            (Kind::Z, Term::Pair(r, u)) => {
                Network::parallel(vec![Network::l(&r / &u), Network::c(&one / &r)])
            }
            // As an admittance: L = 1 / r in series with C = r / u.
            (Kind::Y, Term::Pair(r, u)) => {
                Network::series(vec![Network::l(&one / &r), Network::c(&r / &u)])
            }
        }
    }

    fn has_pole_at_infinity(a: &P, b: &P) -> bool {
        a.degree().is_some() && b.degree().is_some() && a.degree() == b.degree().map(|d| d + 1)
    }

    fn has_pole_at_zero(a: &P, b: &P) -> bool {
        !a.coeff(0).is_zero() && b.coeff(0).is_zero() && !b.coeff(1).is_zero()
    }

    /// Extracts the ladder of `w = a / b` (kind `kind`) placing `zeros`.
    pub fn run(
        &mut self,
        a: P,
        b: P,
        kind: Kind,
        zeros: &Zeros,
        reciprocal: bool,
    ) -> Result<Extracted, DarlingtonError> {
        let (mut a, mut b, mut kind) = (self.trim(&a), self.trim(&b), kind);
        let mut arms: Vec<Arm> = Vec::new();
        let push = |kind: Kind, terms: &[Term], arms: &mut Vec<Arm>| {
            let parts: Vec<Network> = terms
                .iter()
                .map(|t| Engine::element(kind, t, reciprocal))
                .collect();
            let branch = if parts.len() == 1 {
                parts.into_iter().next().expect("one part")
            } else {
                match kind {
                    Kind::Z => Network::series(parts),
                    Kind::Y => Network::parallel(parts),
                }
            };
            arms.push(Arm {
                placement: kind.placement(),
                branch,
            });
        };
        // The first arm is of whichever kind has the pole the first step needs.
        let needs_infinity = !zeros.finite.is_empty() || zeros.infinity > 0;
        let has = |a: &P, b: &P| {
            if needs_infinity {
                Engine::has_pole_at_infinity(a, b)
            } else {
                Engine::has_pole_at_zero(a, b)
            }
        };
        if (needs_infinity || zeros.zero > 0) && !has(&a, &b) && has(&b, &a) {
            std::mem::swap(&mut a, &mut b);
            kind = kind.flip();
        }
        for (step, u) in zeros.finite.iter().enumerate() {
            if !Engine::has_pole_at_infinity(&a, &b) {
                return Err(DarlingtonError::Extraction(format!(
                    "zero shifting for the transmission zero at w^2 = {} needs a pole at infinity of the {} and there is none",
                    crate::number::fmt_value(u),
                    if kind == Kind::Z { "impedance" } else { "admittance" }
                )));
            }
            let c = self.axis_ratio(&a, &b, u)?;
            let full = a.leading() / b.leading();
            let what = format!(
                "zero shifting for the transmission zero at w^2 = {} (step {})",
                crate::number::fmt_value(u),
                step + 1
            );
            if !c.is_positive() || c > full {
                return Err(DarlingtonError::NegativeElement {
                    step: what,
                    element: if kind == Kind::Z { "L" } else { "C" },
                    value: rational_to_f64(
                        &(if c.is_positive() {
                            &full - &c
                        } else {
                            c.clone()
                        }),
                    ),
                });
            }
            let a1 = &a - &(b.clone() * P::monomial(c.clone(), 1));
            let q = self.divide_pair(&a1, u, &what)?;
            let q = self.trim(&q);
            // The reciprocal b / ((s^2 + u) q) and its pole pair at +-jw.
            let r = self.axis_ratio(&b, &q, u)?;
            if !r.is_positive() {
                return Err(DarlingtonError::NegativeElement {
                    step: format!("{what}, the resonator"),
                    element: "resonator residue",
                    value: rational_to_f64(&r),
                });
            }
            let b1 = &b - &(q.clone() * P::monomial(r.clone(), 1));
            let b2 = self.divide_pair(&b1, u, &what)?;
            let b2 = self.trim(&b2);
            push(kind, &[Term::Infinity(c)], &mut arms);
            push(kind.flip(), &[Term::Pair(r, u.clone())], &mut arms);
            // The remainder b2 / q is of the other kind; invert it back to `kind`.
            a = q;
            b = b2;
        }
        let (mut inf, mut zero) = (zeros.infinity, zeros.zero);
        let mut idle = 0;
        loop {
            let mut terms = Vec::new();
            if inf > 0 && Engine::has_pole_at_infinity(&a, &b) {
                let k = a.leading() / b.leading();
                a = self.trim(&(&a - &(b.clone() * P::monomial(k.clone(), 1))));
                terms.push(Term::Infinity(k));
                inf -= 1;
            }
            if zero > 0 && Engine::has_pole_at_zero(&a, &b) {
                let k = a.coeff(0) / b.coeff(1);
                let bt = P::from_ascending(b.ascending()[1..].to_vec());
                let rest = &a - &bt.scale(&k);
                a = self.trim(&P::from_ascending(
                    rest.ascending().get(1..).unwrap_or(&[]).to_vec(),
                ));
                b = bt;
                terms.push(Term::Zero(k));
                zero -= 1;
            }
            if !terms.is_empty() {
                push(kind, &terms, &mut arms);
                idle = 0;
            } else {
                idle += 1;
            }
            if inf == 0 && zero == 0 {
                break;
            }
            if idle > 1 || a.is_zero() {
                return Err(DarlingtonError::Extraction(format!(
                    "after {} arms the remaining immittance has no pole at {} for the {} transmission zero(s) left there",
                    arms.len(),
                    if inf > 0 { "infinity" } else { "zero" },
                    if inf > 0 { inf } else { zero }
                )));
            }
            std::mem::swap(&mut a, &mut b);
            kind = kind.flip();
        }
        if a.degree_or_zero() != 0 || b.degree_or_zero() != 0 || a.is_zero() || b.is_zero() {
            return Err(DarlingtonError::Extraction(format!(
                "after placing every transmission zero the remainder is not a resistance (degrees {} and {})",
                a.degree_or_zero(),
                b.degree_or_zero()
            )));
        }
        let w = a.coeff(0) / b.coeff(0);
        let termination = match kind {
            Kind::Z => w,
            Kind::Y => Rational::one() / w,
        };
        if !termination.is_positive() {
            return Err(DarlingtonError::NegativeElement {
                step: "the termination".into(),
                element: "R",
                value: rational_to_f64(&termination),
            });
        }
        Ok(Extracted { arms, termination })
    }
}
