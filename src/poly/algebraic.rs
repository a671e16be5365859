//! Exact real roots of rational polynomials, and real algebraic numbers.
//!
//! Every real root of a polynomial `p` with rational coefficients is found exactly
//! ([`real_roots`]): `p` is cleared of denominators and split by Yun's square-free decomposition
//! `p = c f_1 f_2^2 ... f_m^m` (each root of `f_i` has multiplicity exactly `i`); the positive and
//! the negative roots of each `f_i` are isolated by the Vincent-Collins-Akritas bisection of
//! [`super::realroot`]; and each isolating interval is tested for a rational root. A rational root
//! `a/b` of the primitive integer polynomial `f` with leading coefficient `l` has `b | l`, so
//! `l a / b` is an integer: once the interval is refined below width `1/|l|` it holds at most one
//! candidate `k / l`, and `f(k / l) = 0` is tested exactly. Rational roots are divided out; what is
//! left are [`RealAlgebraic`] numbers, each a square-free integer polynomial without rational roots
//! and an open interval with rational endpoints holding exactly one of its roots. The count of
//! non-real roots is `deg p` minus the real roots counted with multiplicity. Nothing here decides
//! anything with floating point.
//!
//! A value `h(alpha)` of a polynomial `h` at an algebraic `alpha` (a root of `g`) is again
//! algebraic ([`value_at`]): it is a root of the characteristic polynomial
//! `chi(t) = prod_i (t - h(alpha_i)) = Res_x(g(x), t - h(x))` (for monic `g`), computed by exact
//! resultants at `deg g + 1` points and interpolation; the root that is `h(alpha)` is picked by
//! evaluating `h` on the isolating interval of `alpha` in interval arithmetic, refining until one
//! root of `chi` is left. Quotients `a(alpha) / b(alpha)` reduce to `h = a b^{-1} mod g` by the
//! extended Euclidean algorithm ([`quotient_at`]).
//!
//! [`RealAlgebraic::to_f64`] refines the interval until both endpoints round to the same `f64`,
//! which is then the value to full double precision.
//!
//! # References
//! - G. E. Collins and A. G. Akritas, "Polynomial real root isolation using Descartes' rule of
//!   signs", SYMSAC 1976.
//! - H. Cohen, *A Course in Computational Algebraic Number Theory*, Springer 1993, sec. 3.3
//!   (resultants, the characteristic polynomial of an element of `Q[x]/(g)`).
//! - J. von zur Gathen and J. Gerhard, *Modern Computer Algebra*, ch. 6 (resultants, rational roots).

use super::realroot::{self, RootLocation};
use super::Poly;
use crate::number::{rational_to_f64, Rational};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;

/// The most bisections any refinement here makes (a guard; far above what double precision or a
/// separation of roots of moderate height needs).
const MAX_BISECTIONS: usize = 20_000;

/// A real algebraic number: the only root of `poly` in the open interval `(lo, hi)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RealAlgebraic {
    /// A square-free integer polynomial with no rational root, ascending, primitive.
    poly: Vec<BigInt>,
    /// The lower end of the isolating interval (not a root).
    lo: Rational,
    /// The upper end (not a root).
    hi: Rational,
}

impl RealAlgebraic {
    /// The defining polynomial, ascending integer coefficients.
    pub fn poly(&self) -> &[BigInt] {
        &self.poly
    }
    /// The lower end of the isolating interval.
    pub fn lo(&self) -> &Rational {
        &self.lo
    }
    /// The upper end of the isolating interval.
    pub fn hi(&self) -> &Rational {
        &self.hi
    }

    /// Halves the isolating interval (the polynomial has no rational root, so the midpoint is
    /// never the root).
    pub fn bisect(&mut self) {
        let mid = (&self.lo + &self.hi) / Rational::from_integer(2.into());
        let sm = realroot::sign_at(&self.poly, &mid);
        if sm == realroot::sign_at(&self.poly, &self.lo) {
            self.lo = mid;
        } else {
            self.hi = mid;
        }
    }

    /// Refines until the interval is no wider than `width`.
    pub fn refine_to(&mut self, width: &Rational) {
        for _ in 0..MAX_BISECTIONS {
            if &(&self.hi - &self.lo) <= width {
                return;
            }
            self.bisect();
        }
    }

    /// The value to full double precision: the interval is refined until both ends round to the
    /// same `f64`.
    pub fn to_f64(&self) -> f64 {
        let mut x = self.clone();
        for _ in 0..MAX_BISECTIONS {
            let a = rational_to_f64(&x.lo);
            let b = rational_to_f64(&x.hi);
            if a == b || (b - a).abs() <= f64::EPSILON * a.abs().max(b.abs()) * 0.5 {
                return rational_to_f64(&((&x.lo + &x.hi) / Rational::from_integer(2.into())));
            }
            x.bisect();
        }
        rational_to_f64(&((&x.lo + &x.hi) / Rational::from_integer(2.into())))
    }

    /// The sign of the number (never zero: zero is rational).
    pub fn signum(&self) -> i8 {
        if self.hi.is_positive() && !self.lo.is_negative() {
            1
        } else if !self.hi.is_positive() {
            -1
        } else {
            // The interval straddles zero: refine until it does not.
            let mut x = self.clone();
            while x.lo.is_negative() && x.hi.is_positive() {
                x.bisect();
            }
            x.signum()
        }
    }

    /// The defining polynomial as descending decimal strings.
    pub fn poly_descending(&self) -> Vec<String> {
        self.poly.iter().rev().map(|c| c.to_string()).collect()
    }

    /// `-alpha` (a root of `p(-x)` in `(-hi, -lo)`).
    pub fn neg(&self) -> RealAlgebraic {
        let mut poly: Vec<BigInt> = self
            .poly
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { -c } else { c.clone() })
            .collect();
        if poly.last().is_some_and(|c| c.is_negative()) {
            poly.iter_mut().for_each(|c| *c = -c.clone());
        }
        RealAlgebraic {
            poly,
            lo: -self.hi.clone(),
            hi: -self.lo.clone(),
        }
    }

    /// `c / alpha` for a rational `c != 0` (a root of `x^n p(c / x)`).
    pub fn reciprocal_scaled(&self, c: &Rational) -> RealAlgebraic {
        let mut x = self.clone();
        while x.lo.is_negative() && x.hi.is_positive() || x.lo.is_zero() || x.hi.is_zero() {
            x.bisect();
        }
        // q(y) = y^n p(c / y) = sum_k p_k c^k y^(n - k).
        let n = x.poly.len() - 1;
        let coeffs: Vec<Rational> = (0..=n)
            .map(|j| {
                let k = n - j;
                Rational::from_integer(x.poly[k].clone()) * num_traits::pow(c.clone(), k)
            })
            .collect();
        let poly = positive_primitive(realroot::integer_primitive(&coeffs));
        let (a, b) = (c / &x.lo, c / &x.hi);
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        RealAlgebraic { poly, lo, hi }
    }

    /// `c alpha` for a rational `c != 0` (a root of `p(x / c)`).
    pub fn scaled(&self, c: &Rational) -> RealAlgebraic {
        let coeffs: Vec<Rational> = self
            .poly
            .iter()
            .enumerate()
            .map(|(k, a)| Rational::from_integer(a.clone()) / num_traits::pow(c.clone(), k))
            .collect();
        let poly = positive_primitive(realroot::integer_primitive(&coeffs));
        let (a, b) = (c * &self.lo, c * &self.hi);
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        RealAlgebraic { poly, lo, hi }
    }
}

fn positive_primitive(mut p: Vec<BigInt>) -> Vec<BigInt> {
    if p.last().is_some_and(|c| c.is_negative()) {
        p.iter_mut().for_each(|c| *c = -c.clone());
    }
    p
}

/// A real number known exactly: rational, or algebraic.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RealNumber {
    /// A rational number.
    Rational(Rational),
    /// An irrational algebraic number.
    Algebraic(RealAlgebraic),
}

impl RealNumber {
    /// The value to full double precision.
    pub fn to_f64(&self) -> f64 {
        match self {
            RealNumber::Rational(r) => rational_to_f64(r),
            RealNumber::Algebraic(a) => a.to_f64(),
        }
    }
    /// The sign: -1, 0 or 1.
    pub fn signum(&self) -> i8 {
        match self {
            RealNumber::Rational(r) => {
                if r.is_zero() {
                    0
                } else if r.is_negative() {
                    -1
                } else {
                    1
                }
            }
            RealNumber::Algebraic(a) => a.signum(),
        }
    }
    /// The exact sign of `q` at this number (-1, 0 or 1).
    pub fn sign_of(&self, q: &Poly<Rational>) -> i8 {
        match self {
            RealNumber::Rational(r) => {
                let v = q.eval(r);
                if v.is_zero() {
                    0
                } else if v.is_negative() {
                    -1
                } else {
                    1
                }
            }
            RealNumber::Algebraic(a) => {
                // The integer image has the sign of q scaled by a positive constant.
                let qi = q.to_integer_primitive();
                let flip = q.leading().is_negative();
                let loc = RootLocation::Interval {
                    lo: a.lo.clone(),
                    hi: a.hi.clone(),
                };
                let sg = realroot::sign_at_root(&qi, &a.poly, &loc);
                if flip {
                    -sg
                } else {
                    sg
                }
            }
        }
    }
    /// The rational value, if rational.
    pub fn as_rational(&self) -> Option<&Rational> {
        match self {
            RealNumber::Rational(r) => Some(r),
            RealNumber::Algebraic(_) => None,
        }
    }
    /// The nearest `f64` as an exact rational (the rational itself when rational).
    pub fn rounded(&self) -> Rational {
        match self {
            RealNumber::Rational(r) => r.clone(),
            RealNumber::Algebraic(a) => {
                crate::number::rational_from_f64(a.to_f64()).unwrap_or_else(|_| Rational::zero())
            }
        }
    }
    /// `-x`.
    pub fn neg(&self) -> RealNumber {
        match self {
            RealNumber::Rational(r) => RealNumber::Rational(-r.clone()),
            RealNumber::Algebraic(a) => RealNumber::Algebraic(a.neg()),
        }
    }
    /// `c / x` for `x != 0`, `c != 0`.
    pub fn reciprocal_scaled(&self, c: &Rational) -> RealNumber {
        match self {
            RealNumber::Rational(r) => RealNumber::Rational(c / r),
            RealNumber::Algebraic(a) => RealNumber::Algebraic(a.reciprocal_scaled(c)),
        }
    }
    /// `c x` for `c != 0`.
    pub fn scaled(&self, c: &Rational) -> RealNumber {
        match self {
            RealNumber::Rational(r) => RealNumber::Rational(c * r),
            RealNumber::Algebraic(a) => RealNumber::Algebraic(a.scaled(c)),
        }
    }
}

/// A real root with its multiplicity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RealRoot {
    /// The root.
    pub value: RealNumber,
    /// Its multiplicity as a root of the polynomial.
    pub multiplicity: usize,
}

/// Every real root of a polynomial, and the number of the others.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RealRoots {
    /// The distinct real roots, ascending.
    pub roots: Vec<RealRoot>,
    /// The number of non-real roots, counted with multiplicity.
    pub nonreal: usize,
}

impl RealRoots {
    /// Whether some root has multiplicity above one.
    pub fn has_multiple(&self) -> bool {
        self.roots.iter().any(|r| r.multiplicity > 1)
    }
    /// Whether every root is rational.
    pub fn all_rational(&self) -> bool {
        self.nonreal == 0
            && self
                .roots
                .iter()
                .all(|r| matches!(r.value, RealNumber::Rational(_)))
    }
}

/// The rational root of the primitive square-free `f` in the isolating interval `loc`, if any
/// (see the module documentation). Returns the root or the interval refined on the way.
fn rational_in(f: &[BigInt], loc: RootLocation) -> Result<Rational, Box<(Rational, Rational)>> {
    let (mut lo, mut hi) = match loc {
        RootLocation::Exact(r) => return Ok(r),
        RootLocation::Interval { lo, hi } => (lo, hi),
    };
    let l = f.last().expect("nonzero").abs();
    let lr = Rational::from_integer(l.clone());
    let target = Rational::new(BigInt::one(), l);
    // Try the f64 estimate's neighbourhood first: a tight exact bracket around it saves most of
    // the bisections.
    let two = Rational::from_integer(2.into());
    let mut steps = 0usize;
    while &hi - &lo >= target {
        let mid = (&lo + &hi) / &two;
        let sm = realroot::sign_at(f, &mid);
        if sm == 0 {
            return Ok(mid);
        }
        if sm == realroot::sign_at(f, &lo) {
            lo = mid;
        } else {
            hi = mid;
        }
        steps += 1;
        if steps > MAX_BISECTIONS {
            break;
        }
    }
    // At most one integer k with lo < k / l < hi.
    let k = (&lo * &lr).floor() + Rational::one();
    let r = k / &lr;
    if r > lo && r < hi && realroot::sign_at(f, &r) == 0 {
        return Ok(r);
    }
    Err(Box::new((lo, hi)))
}

/// The twelve largest primes below `2^31`, for the modular root test (a unit test checks them).
const TEST_PRIMES: [u64; 12] = [
    2_147_483_647,
    2_147_483_629,
    2_147_483_587,
    2_147_483_579,
    2_147_483_563,
    2_147_483_549,
    2_147_483_543,
    2_147_483_497,
    2_147_483_489,
    2_147_483_477,
    2_147_483_423,
    2_147_483_399,
];

fn mod_p(f: &[BigInt], p: u64) -> Vec<u64> {
    let bp = BigInt::from(p);
    let mut v: Vec<u64> = f
        .iter()
        .map(|c| {
            let r = ((c % &bp) + &bp) % &bp;
            num_traits::ToPrimitive::to_u64(&r).expect("a residue fits")
        })
        .collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

fn inv_mod(a: u64, p: u64) -> u64 {
    let (mut r, mut b, mut e) = (1u64, a % p, p - 2);
    while e > 0 {
        if e & 1 == 1 {
            r = ((r as u128 * b as u128) % p as u128) as u64;
        }
        b = ((b as u128 * b as u128) % p as u128) as u64;
        e >>= 1;
    }
    r
}

/// `a mod f` over `F_p` for a monic `f`.
fn rem_mod(mut a: Vec<u64>, f: &[u64], p: u64) -> Vec<u64> {
    let n = f.len() - 1;
    while a.len() > n {
        let c = a.pop().expect("nonempty");
        if c != 0 {
            let shift = a.len() - n;
            for k in 0..n {
                let t = ((c as u128 * f[k] as u128) % p as u128) as u64;
                a[shift + k] = (a[shift + k] + p - t) % p;
            }
        }
    }
    while a.last() == Some(&0) {
        a.pop();
    }
    a
}

fn mul_mod(a: &[u64], b: &[u64], f: &[u64], p: u64) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0u64; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] = ((out[i + j] as u128 + *x as u128 * *y as u128) % p as u128) as u64;
        }
    }
    rem_mod(out, f, p)
}

/// The degree of `gcd(a, b)` over `F_p`.
fn gcd_degree(mut a: Vec<u64>, mut b: Vec<u64>, p: u64) -> usize {
    while !b.is_empty() {
        let inv = inv_mod(*b.last().expect("nonzero"), p);
        let monic: Vec<u64> = b
            .iter()
            .map(|c| ((*c as u128 * inv as u128) % p as u128) as u64)
            .collect();
        let r = rem_mod(a, &monic, p);
        a = monic;
        b = r;
    }
    a.len().saturating_sub(1)
}

/// Whether the integer polynomial `f` (degree at least 2) provably has no rational root: for
/// some prime `p` not dividing its leading coefficient, `f` has no root modulo `p`
/// (`gcd(x^p - x, f) = 1` over `F_p`). A rational root `a/b` has `b` dividing the leading
/// coefficient, so it would be a root modulo every such `p`.
fn no_rational_root(f: &[BigInt]) -> bool {
    for &p in &TEST_PRIMES {
        let fp = mod_p(f, p);
        if fp.len() != f.len() {
            continue;
        }
        let inv = inv_mod(*fp.last().expect("nonzero"), p);
        let monic: Vec<u64> = fp
            .iter()
            .map(|c| ((*c as u128 * inv as u128) % p as u128) as u64)
            .collect();
        // x^p mod f by squaring.
        let mut result = vec![1u64];
        let mut base = rem_mod(vec![0, 1], &monic, p);
        let mut e = p;
        while e > 0 {
            if e & 1 == 1 {
                result = mul_mod(&result, &base, &monic, p);
            }
            base = mul_mod(&base, &base, &monic, p);
            e >>= 1;
        }
        // x^p - x.
        if result.len() < 2 {
            result.resize(2, 0);
        }
        result[1] = (result[1] + p - 1) % p;
        while result.last() == Some(&0) {
            result.pop();
        }
        if result.is_empty() {
            // x^p = x mod f: every root of f is in F_p.
            continue;
        }
        if gcd_degree(monic, result, p) == 0 {
            return true;
        }
    }
    false
}

/// A rational root of `f` in `(lo, hi)` among the continued-fraction convergents of the
/// interval's midpoint refined to about double precision (cheap; finds every rational root of
/// moderate height).
fn quick_rational(f: &[BigInt], lo: &Rational, hi: &Rational) -> Option<Rational> {
    let mut x = RealAlgebraic {
        poly: f.to_vec(),
        lo: lo.clone(),
        hi: hi.clone(),
    };
    for _ in 0..200 {
        let (a, b) = (rational_to_f64(&x.lo), rational_to_f64(&x.hi));
        if (b - a).abs() <= 1e-15 * a.abs().max(b.abs()) {
            break;
        }
        let mid = (&x.lo + &x.hi) / Rational::from_integer(2.into());
        let sm = realroot::sign_at(f, &mid);
        if sm == 0 {
            return Some(mid);
        }
        x.bisect();
    }
    let mid = (&x.lo + &x.hi) / Rational::from_integer(2.into());
    // Convergents of mid.
    let (mut h0, mut h1) = (BigInt::zero(), BigInt::one());
    let (mut k0, mut k1) = (BigInt::one(), BigInt::zero());
    let mut rem = mid;
    for _ in 0..64 {
        let a = rem.floor().to_integer();
        let h2 = &a * &h1 + &h0;
        let k2 = &a * &k1 + &k0;
        let q = Rational::new(h2.clone(), k2.clone());
        if &q > lo && &q < hi && realroot::sign_at(f, &q) == 0 {
            return Some(q);
        }
        h0 = h1;
        h1 = h2;
        k0 = k1;
        k1 = k2;
        let frac = &rem - Rational::from_integer(a);
        if frac.is_zero() {
            break;
        }
        rem = Rational::one() / frac;
    }
    None
}

/// Every real root of `p` exactly (see the module documentation). The zero polynomial and
/// constants have none.
pub fn real_roots(p: &Poly<Rational>) -> RealRoots {
    let ip = p.to_integer_primitive();
    let n = realroot::degree(&ip).unwrap_or(0);
    let mut roots: Vec<RealRoot> = Vec::new();
    let mut real_count = 0usize;
    for (f, m) in realroot::square_free_decomposition(&ip) {
        let mut f0 = f.clone();
        let zeros = f0.iter().take_while(|c| c.is_zero()).count();
        if zeros > 0 {
            f0.drain(..zeros);
            roots.push(RealRoot {
                value: RealNumber::Rational(Rational::zero()),
                multiplicity: m,
            });
            real_count += m;
        }
        let reflected: Vec<BigInt> = f0
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
            .collect();
        let mut found_rational: Vec<Rational> = Vec::new();
        let mut intervals: Vec<(Rational, Rational)> = Vec::new();
        for (poly, negative) in [(&f0, false), (&reflected, true)] {
            for loc in realroot::isolate_positive_roots(poly) {
                real_count += m;
                match loc {
                    RootLocation::Exact(r) => found_rational.push(if negative { -r } else { r }),
                    RootLocation::Interval { lo, hi } => {
                        intervals.push(if negative { (-hi, -lo) } else { (lo, hi) })
                    }
                }
            }
        }
        // Rational roots: none at all when a modular test says so; else the cheap candidates,
        // then (only if the remaining factor still may have one) the exact search.
        let mut rest = f0.clone();
        let deflate = |rest: &mut Vec<BigInt>, r: &Rational| {
            let lin = vec![-r.numer().clone(), r.denom().clone()];
            *rest = realroot::exact_division(rest, &lin).expect("a root's linear factor divides");
        };
        for r in &found_rational {
            deflate(&mut rest, r);
        }
        let degree_of = |p: &Vec<BigInt>| realroot::degree(p).unwrap_or(0);
        if !intervals.is_empty() && (degree_of(&rest) == 1 || !no_rational_root(&rest)) {
            let mut left = Vec::new();
            for (lo, hi) in std::mem::take(&mut intervals) {
                match quick_rational(&rest, &lo, &hi) {
                    Some(r) => {
                        deflate(&mut rest, &r);
                        found_rational.push(r);
                    }
                    None => left.push((lo, hi)),
                }
            }
            if !left.is_empty() && (degree_of(&rest) == 1 || !no_rational_root(&rest)) {
                for (lo, hi) in left {
                    match rational_in(&rest, RootLocation::Interval { lo, hi }) {
                        Ok(r) => {
                            deflate(&mut rest, &r);
                            found_rational.push(r);
                        }
                        Err(iv) => intervals.push(*iv),
                    }
                }
            } else {
                intervals = left;
            }
        }
        for r in found_rational {
            roots.push(RealRoot {
                value: RealNumber::Rational(r),
                multiplicity: m,
            });
        }
        let rest = positive_primitive(realroot::primitive_part(&rest));
        for (lo, hi) in intervals {
            roots.push(RealRoot {
                value: RealNumber::Algebraic(RealAlgebraic {
                    poly: rest.clone(),
                    lo,
                    hi,
                }),
                multiplicity: m,
            });
        }
    }
    roots.sort_by(|a, b| compare_disjoint(&a.value, &b.value));
    RealRoots {
        roots,
        nonreal: n.saturating_sub(real_count),
    }
}

/// Orders two distinct real numbers (refining algebraic intervals until they separate).
pub fn compare_disjoint(a: &RealNumber, b: &RealNumber) -> Ordering {
    let mut a = a.clone();
    let mut b = b.clone();
    for _ in 0..MAX_BISECTIONS {
        let (alo, ahi) = bounds(&a);
        let (blo, bhi) = bounds(&b);
        if ahi < blo || (ahi == blo && !(is_point(&a) && is_point(&b))) {
            return Ordering::Less;
        }
        if bhi < alo || (bhi == alo && !(is_point(&a) && is_point(&b))) {
            return Ordering::Greater;
        }
        if is_point(&a) && is_point(&b) {
            return alo.cmp(&blo);
        }
        if let RealNumber::Algebraic(x) = &mut a {
            x.bisect();
        }
        if let RealNumber::Algebraic(x) = &mut b {
            x.bisect();
        }
    }
    a.to_f64()
        .partial_cmp(&b.to_f64())
        .unwrap_or(Ordering::Equal)
}

fn bounds(x: &RealNumber) -> (Rational, Rational) {
    match x {
        RealNumber::Rational(r) => (r.clone(), r.clone()),
        RealNumber::Algebraic(a) => (a.lo.clone(), a.hi.clone()),
    }
}

fn is_point(x: &RealNumber) -> bool {
    matches!(x, RealNumber::Rational(_))
}

// ---------------------------------------------------------------------------------------------
// Arithmetic in Q[x]/(g).
// ---------------------------------------------------------------------------------------------

type P = Poly<Rational>;

fn poly_of(ints: &[BigInt]) -> P {
    P::from_ascending(
        ints.iter()
            .map(|c| Rational::from_integer(c.clone()))
            .collect(),
    )
}

/// `a mod g`.
fn reduce(a: &P, g: &P) -> P {
    a.div_rem(g).expect("g is nonzero").1
}

/// The inverse of `b` modulo `g` (extended Euclid over `Q`), if `gcd(b, g) = 1`.
fn inverse_mod(b: &P, g: &P) -> Option<P> {
    // Invariant: r_i = s_i b (mod g).
    let (mut r0, mut r1) = (g.clone(), reduce(b, g));
    let (mut s0, mut s1) = (P::zero(), P::one());
    while !r1.is_zero() {
        let (q, r) = r0.div_rem(&r1).ok()?;
        let s = &s0 - &(q * s1.clone());
        r0 = r1;
        r1 = r;
        s0 = s1;
        s1 = s;
    }
    if r0.degree()? != 0 {
        return None;
    }
    let c = r0.coeff(0);
    Some(reduce(&s0.scale(&(Rational::one() / c)), g))
}

/// The resultant `Res(a, b)` over `Q` by the Euclidean algorithm.
fn resultant(a: &P, b: &P) -> Rational {
    let (Some(da), Some(db)) = (a.degree(), b.degree()) else {
        return Rational::zero();
    };
    if db == 0 {
        return num_traits::pow(b.coeff(0), da);
    }
    if da == 0 {
        return num_traits::pow(a.coeff(0), db);
    }
    let r = reduce(a, b);
    let Some(dr) = r.degree() else {
        return Rational::zero();
    };
    let sign = if (da * db) % 2 == 1 {
        -Rational::one()
    } else {
        Rational::one()
    };
    sign * num_traits::pow(b.leading(), da - dr) * resultant(b, &r)
}

/// The monic polynomial `prod_i (t - h(alpha_i))` over the roots of the monic `g`, ascending.
fn characteristic_polynomial(h: &P, g: &P) -> P {
    let m = g.degree().expect("g is not constant");
    // chi(t_j) = Res(g, t_j - h) for t_j = 0..m, then Newton interpolation.
    let ts: Vec<Rational> = (0..=m).map(|j| Rational::from_integer(j.into())).collect();
    let mut values: Vec<Rational> = ts
        .iter()
        .map(|t| resultant(g, &(&P::constant(t.clone()) - h)))
        .collect();
    // Divided differences.
    for k in 1..=m {
        for j in (k..=m).rev() {
            values[j] = (&values[j] - &values[j - 1]) / (&ts[j] - &ts[j - k]);
        }
    }
    let mut out = P::constant(values[m].clone());
    for k in (0..m).rev() {
        out = out * P::from_ascending(vec![-ts[k].clone(), Rational::one()])
            + P::constant(values[k].clone());
    }
    out
}

/// The range of `h` over `[lo, hi]` in rational interval arithmetic (Horner).
fn interval_eval(h: &P, lo: &Rational, hi: &Rational) -> (Rational, Rational) {
    let mut a = Rational::zero();
    let mut b = Rational::zero();
    for c in h.ascending().iter().rev() {
        let cands = [&a * lo, &a * hi, &b * lo, &b * hi];
        let mn = cands.iter().min().expect("four").clone();
        let mx = cands.iter().max().expect("four").clone();
        a = mn + c;
        b = mx + c;
    }
    (a, b)
}

/// Whether the location of `x` meets the closed interval `[lo, hi]`.
fn meets(x: &RealNumber, lo: &Rational, hi: &Rational) -> bool {
    let (a, b) = bounds(x);
    match x {
        RealNumber::Rational(_) => &a >= lo && &a <= hi,
        RealNumber::Algebraic(_) => &a < hi && &b > lo,
    }
}

/// The exact value `h(alpha)` (see the module documentation).
pub fn value_at(h: &P, alpha: &RealNumber) -> RealNumber {
    let alpha = match alpha {
        RealNumber::Rational(r) => return RealNumber::Rational(h.eval(r)),
        RealNumber::Algebraic(a) => a,
    };
    let g = poly_of(&alpha.poly).monic();
    let h = reduce(h, &g);
    if h.degree().unwrap_or(0) == 0 {
        return RealNumber::Rational(h.coeff(0));
    }
    let chi = characteristic_polynomial(&h, &g);
    let mut candidates: Vec<RealNumber> = real_roots(&chi)
        .roots
        .into_iter()
        .map(|r| r.value)
        .collect();
    let mut a = alpha.clone();
    for _ in 0..MAX_BISECTIONS {
        let (lo, hi) = interval_eval(&h, &a.lo, &a.hi);
        let hits: Vec<usize> = (0..candidates.len())
            .filter(|&i| meets(&candidates[i], &lo, &hi))
            .collect();
        if hits.len() == 1 {
            return candidates.swap_remove(hits[0]);
        }
        a.bisect();
        for &i in &hits {
            if let RealNumber::Algebraic(c) = &mut candidates[i] {
                c.bisect();
            }
        }
    }
    // Unreachable for a valid input; fall back on the nearest candidate.
    let x = rational_to_f64(&h.eval(&a.lo));
    candidates
        .into_iter()
        .min_by(|p, q| {
            (p.to_f64() - x)
                .abs()
                .partial_cmp(&(q.to_f64() - x).abs())
                .unwrap_or(Ordering::Equal)
        })
        .unwrap_or(RealNumber::Rational(Rational::zero()))
}

/// The exact value `a(alpha) / b(alpha)`, or `None` when `b(alpha) = 0`.
pub fn quotient_at(a: &P, b: &P, alpha: &RealNumber) -> Option<RealNumber> {
    match alpha {
        RealNumber::Rational(r) => {
            let d = b.eval(r);
            if d.is_zero() {
                None
            } else {
                Some(RealNumber::Rational(a.eval(r) / d))
            }
        }
        RealNumber::Algebraic(x) => {
            let g = poly_of(&x.poly).monic();
            let binv = inverse_mod(b, &g)?;
            Some(value_at(&reduce(&(a.clone() * binv), &g), alpha))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};

    fn pd(c: &[i64]) -> P {
        P::from_descending(c.iter().map(|&x| rat(x)).collect())
    }

    #[test]
    fn rational_and_irrational_roots_are_separated() {
        // (x - 1/3)(x + 2)(x^2 - 2)(x^2 + 1)
        let p = pd(&[3, -1]) * pd(&[1, 2]) * pd(&[1, 0, -2]) * pd(&[1, 0, 1]);
        let r = real_roots(&p);
        assert_eq!(r.nonreal, 2);
        assert_eq!(r.roots.len(), 4);
        let v: Vec<f64> = r.roots.iter().map(|x| x.value.to_f64()).collect();
        assert_eq!(v[0], -2.0);
        assert_eq!(v[1], -std::f64::consts::SQRT_2);
        assert_eq!(v[2], 1.0 / 3.0);
        assert_eq!(v[3], std::f64::consts::SQRT_2);
        assert_eq!(r.roots[2].value, RealNumber::Rational(ratio(1, 3)));
        assert!(matches!(r.roots[3].value, RealNumber::Algebraic(_)));
    }

    #[test]
    fn the_test_primes_are_prime() {
        for p in TEST_PRIMES {
            assert!(
                (2..).take_while(|d: &u64| d * d <= p).all(|d| p % d != 0),
                "{p}"
            );
        }
    }

    #[test]
    fn a_modular_certificate_excludes_rational_roots() {
        // x^2 - 2 has no rational root; (3x - 1)(x^2 - 2) has one, so no certificate.
        let a: Vec<BigInt> = [-2, 0, 1].iter().map(|&x| BigInt::from(x)).collect();
        assert!(no_rational_root(&a));
        let b = realroot::multiply(&a, &[BigInt::from(-1), BigInt::from(3)]);
        assert!(!no_rational_root(&b));
    }

    #[test]
    fn multiplicities_are_exact() {
        let p = pd(&[1, 1]) * pd(&[1, 1]) * pd(&[1, 0, -3]);
        let r = real_roots(&p);
        assert!(r.has_multiple());
        assert_eq!(r.roots.iter().map(|x| x.multiplicity).sum::<usize>(), 4);
    }

    #[test]
    fn close_rational_roots_are_found() {
        // Roots 1, 1.001, ..., 1.009 (ten of them, 1e-3 apart).
        let mut p = P::one();
        for k in 0..10 {
            p = p * P::from_ascending(vec![-ratio(1000 + k, 1000), rat(1)]);
        }
        let r = real_roots(&p);
        assert!(r.all_rational());
        assert_eq!(r.roots.len(), 10);
        assert_eq!(r.roots[3].value, RealNumber::Rational(ratio(1003, 1000)));
    }

    #[test]
    fn values_at_algebraic_numbers() {
        // alpha = sqrt 2: alpha^2 = 2 (rational), 1/(alpha + 1) = sqrt 2 - 1.
        let p = pd(&[1, 0, -2]);
        let r = real_roots(&p);
        let alpha = &r.roots[1].value;
        assert_eq!(
            value_at(&pd(&[1, 0, 0]), alpha),
            RealNumber::Rational(rat(2))
        );
        let q = quotient_at(&P::one(), &pd(&[1, 1]), alpha).unwrap();
        // sqrt 2 - 1 = 0.41421356237309504880...: the nearest f64 (the float subtraction is off
        // by one unit).
        assert_eq!(q.to_f64(), 0.414_213_562_373_095_03);
        assert_eq!(q.signum(), 1);
        let n = r.roots[0].value.clone();
        let q = quotient_at(&P::one(), &pd(&[1, 1]), &n).unwrap();
        // 1/(1 - sqrt 2) = -(1 + sqrt 2) = -2.41421356237309504880...
        assert_eq!(q.to_f64(), -2.414_213_562_373_095);
        assert_eq!(q.signum(), -1);
        let s = q.reciprocal_scaled(&rat(3));
        assert!((s.to_f64() - 3.0 * (1.0 - std::f64::consts::SQRT_2)).abs() < 1e-15);
    }
}
