//! Exact real-root tools for integer polynomials: square-free decomposition, Descartes' rule of
//! signs with Vincent-Collins-Akritas bisection, root refinement and (optionally) Sturm sequences.
//!
//! Polynomials here are `&[BigInt]`, **ascending** (`p[k]` is the coefficient of `x^k`); trailing
//! zeros are ignored. Everything is exact: no floating point is used to decide anything.
//!
//! # Descartes' rule and the Vincent-Collins-Akritas (VCA) bisection
//! The number of sign variations `V(p)` of the coefficient sequence bounds the number of positive
//! roots, counted with multiplicity, and exceeds it by an even number. For the open interval
//! `(0, 1)` the roots of `p` correspond to the positive roots of
//! `T(p)(x) = (x + 1)^n p(1 / (x + 1))`, so `V(T(p))` bounds the roots in `(0, 1)`. When the bound is
//! 0 or 1 it is exact. The bisection of Collins and Akritas (1976) scales the positive roots into
//! `(0, 1)` with an upper bound `2^k`, then splits `(0, 1)` into halves, `p_L(x) = 2^n p(x / 2)` and
//! `p_R(x) = p_L(x + 1)`, until every piece has a bound of 0 or 1. For a square-free polynomial this
//! terminates (Vincent's theorem) and yields disjoint *isolating intervals* with dyadic rational
//! endpoints. A root found exactly at a midpoint is recorded as an exact root and deflated.
//!
//! # Multiplicities
//! Yun's square-free decomposition `p = c f_1 f_2^2 ... f_m^m` (pairwise coprime square-free
//! `f_i`), computed with gcds of primitive polynomials (a primitive polynomial remainder
//! sequence, so the coefficients stay integers of moderate size). Each root of `f_i` is a root of
//! `p` of multiplicity exactly `i`. A gcd is first tried modulo two large primes: if it is 1 there,
//! it is 1 over the integers, which is the common case and avoids the remainder sequence.
//!
//! # Sturm sequences
//! [`sturm_sequence`] gives the primitive signed remainder sequence `p, p', -rem, ...` (each term
//! divided by its positive content, which keeps the signs). `V(0+) - V(+inf)` counts the distinct
//! roots in `(0, inf)`. It costs far more than VCA at high degree (the measured with sympy, see benches/README.md measured sympy's
//! rational Sturm count at 22 s for degree 32), so it is only a displayable certificate.
//!
//! # References
//! - G. E. Collins and A. G. Akritas, "Polynomial real root isolation using Descartes' rule of
//!   signs", SYMSAC 1976.
//! - A. G. Akritas, *Elements of Computer Algebra with Applications*, Wiley 1989 (VCA, Vincent's
//!   theorem).
//! - D. Y. Y. Yun, "On square-free decomposition algorithms", SYMSAC 1976.
//! - J. von zur Gathen and J. Gerhard, *Modern Computer Algebra*, ch. 6 (primitive remainder
//!   sequences, modular gcd).

use crate::number::Rational;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;

/// Where one real root lies: exactly at a rational point, or strictly inside an open interval
/// whose rational endpoints are not roots of the polynomial it was isolated for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RootLocation {
    /// The root is this rational number.
    Exact(Rational),
    /// The root is the only root of its square-free factor in `(lo, hi)`.
    Interval {
        /// The lower endpoint (not a root).
        lo: Rational,
        /// The upper endpoint (not a root).
        hi: Rational,
    },
}

impl RootLocation {
    /// The lower end of the location (the root itself if exact).
    pub fn lo(&self) -> &Rational {
        match self {
            RootLocation::Exact(r) => r,
            RootLocation::Interval { lo, .. } => lo,
        }
    }

    /// The upper end of the location (the root itself if exact).
    pub fn hi(&self) -> &Rational {
        match self {
            RootLocation::Exact(r) => r,
            RootLocation::Interval { hi, .. } => hi,
        }
    }

    /// The midpoint as the nearest `f64` (an estimate of the root).
    pub fn estimate(&self) -> f64 {
        match self {
            RootLocation::Exact(r) => crate::number::rational_to_f64(r),
            RootLocation::Interval { lo, hi } => {
                crate::number::rational_to_f64(&((lo + hi) / Rational::from_integer(2.into())))
            }
        }
    }

    /// Whether the location is a single exact point.
    pub fn is_exact(&self) -> bool {
        matches!(self, RootLocation::Exact(_))
    }
}

impl std::fmt::Display for RootLocation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RootLocation::Exact(r) => write!(f, "{r}"),
            RootLocation::Interval { lo, hi } => write!(f, "({lo}, {hi})"),
        }
    }
}

/// A positive real root of a polynomial with its multiplicity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PositiveRoot {
    /// Where the root lies; intervals of different roots in one answer are disjoint.
    pub location: RootLocation,
    /// The multiplicity of the root in the polynomial.
    pub multiplicity: usize,
    /// The square-free factor (ascending, primitive) that the root is a simple root of.
    pub factor: Vec<BigInt>,
}

// ---------------------------------------------------------------------------------------------
// Integer polynomial arithmetic (ascending coefficient vectors).
// ---------------------------------------------------------------------------------------------

/// Removes trailing zero coefficients.
pub fn trim(mut p: Vec<BigInt>) -> Vec<BigInt> {
    while p.last().is_some_and(|c| c.is_zero()) {
        p.pop();
    }
    p
}

/// The degree, `None` for the zero polynomial.
pub fn degree(p: &[BigInt]) -> Option<usize> {
    p.iter().rposition(|c| !c.is_zero())
}

fn leading(p: &[BigInt]) -> &BigInt {
    let d = degree(p).expect("leading coefficient of the zero polynomial");
    &p[d]
}

/// The content: the positive gcd of the coefficients (0 for the zero polynomial).
pub fn content(p: &[BigInt]) -> BigInt {
    let mut g = BigInt::zero();
    for c in p {
        if !c.is_zero() {
            g = g.gcd(c);
            if g.is_one() {
                break;
            }
        }
    }
    g
}

/// The primitive part with a positive leading coefficient (zero stays zero).
pub fn primitive_part(p: &[BigInt]) -> Vec<BigInt> {
    let p = trim(p.to_vec());
    if p.is_empty() {
        return p;
    }
    let mut g = content(&p);
    if leading(&p).is_negative() {
        g = -g;
    }
    if g.is_one() {
        return p;
    }
    p.into_iter().map(|c| c / &g).collect()
}

/// Divides by the positive content, keeping the signs.
fn divide_positive_content(p: Vec<BigInt>) -> Vec<BigInt> {
    let g = content(&p);
    if g.is_zero() || g.is_one() {
        return p;
    }
    p.into_iter().map(|c| c / &g).collect()
}

/// The derivative.
pub fn derivative(p: &[BigInt]) -> Vec<BigInt> {
    trim(
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| c * BigInt::from(k))
            .collect(),
    )
}

/// The pseudo-remainder `lc(b)^(deg a - deg b + 1) a mod b`.
fn pseudo_remainder(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let mut r = trim(a.to_vec());
    let db = degree(b).expect("pseudo-remainder by zero");
    let lb = b[db].clone();
    let Some(da) = degree(&r) else {
        return r;
    };
    if da < db {
        return r;
    }
    let mut steps = da - db + 1;
    while let Some(dr) = degree(&r) {
        if dr < db {
            break;
        }
        let lr = r[dr].clone();
        for c in r.iter_mut() {
            *c *= &lb;
        }
        let shift = dr - db;
        for (k, bk) in b.iter().enumerate().take(db + 1) {
            r[k + shift] -= &lr * bk;
        }
        r = trim(r);
        steps -= 1;
    }
    // Multiply by the remaining power so that the result is the true pseudo-remainder.
    if steps > 0 {
        let f = num_traits::pow(lb, steps);
        for c in r.iter_mut() {
            *c *= &f;
        }
    }
    r
}

/// Exact division over the integers: `Some(q)` with `a = q b`, or `None` if `b` does not divide
/// `a` in `Z[x]`.
pub fn exact_division(a: &[BigInt], b: &[BigInt]) -> Option<Vec<BigInt>> {
    let mut r = trim(a.to_vec());
    let db = degree(b)?;
    let Some(da) = degree(&r) else {
        return Some(Vec::new());
    };
    if da < db {
        return None;
    }
    let lb = &b[db];
    let mut q = vec![BigInt::zero(); da - db + 1];
    for k in (0..=da - db).rev() {
        let c = &r[k + db];
        if c.is_zero() {
            continue;
        }
        let (quot, rem) = c.div_rem(lb);
        if !rem.is_zero() {
            return None;
        }
        for (j, bj) in b.iter().enumerate().take(db + 1) {
            r[k + j] -= &quot * bj;
        }
        q[k] = quot;
    }
    if r.iter().all(|c| c.is_zero()) {
        Some(trim(q))
    } else {
        None
    }
}

/// The product of two polynomials.
pub fn multiply(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![BigInt::zero(); a.len() + b.len() - 1];
    for (i, ai) in a.iter().enumerate() {
        if ai.is_zero() {
            continue;
        }
        for (j, bj) in b.iter().enumerate() {
            out[i + j] += ai * bj;
        }
    }
    trim(out)
}

const PRIMES: [u64; 2] = [2_305_843_009_213_693_951, 4_611_686_018_427_387_847];

fn mulmod(a: u64, b: u64, p: u64) -> u64 {
    ((a as u128 * b as u128) % p as u128) as u64
}

fn powmod(mut a: u64, mut e: u64, p: u64) -> u64 {
    let mut r = 1u64;
    while e > 0 {
        if e & 1 == 1 {
            r = mulmod(r, a, p);
        }
        a = mulmod(a, a, p);
        e >>= 1;
    }
    r
}

fn reduce_mod(p: &[BigInt], m: u64) -> Vec<u64> {
    let bm = BigInt::from(m);
    let mut v: Vec<u64> = p
        .iter()
        .map(|c| c.mod_floor(&bm).to_u64().expect("residue fits"))
        .collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

/// The degree of `gcd(a, b)` modulo the prime `m`.
fn gcd_degree_mod(a: &[BigInt], b: &[BigInt], m: u64) -> Option<usize> {
    let mut x = reduce_mod(a, m);
    let mut y = reduce_mod(b, m);
    if x.is_empty() && y.is_empty() {
        return None;
    }
    while !y.is_empty() {
        // x mod y.
        let inv = powmod(*y.last().expect("nonzero"), m - 2, m);
        while x.len() >= y.len() {
            let f = mulmod(*x.last().expect("nonzero"), inv, m);
            let shift = x.len() - y.len();
            for (k, yk) in y.iter().enumerate() {
                let t = mulmod(f, *yk, m);
                x[k + shift] = (x[k + shift] + m - t) % m;
            }
            while x.last() == Some(&0) {
                x.pop();
            }
            if x.is_empty() {
                break;
            }
        }
        std::mem::swap(&mut x, &mut y);
    }
    Some(x.len() - 1)
}

/// The gcd of two integer polynomials, primitive with a positive leading coefficient
/// (`[1]` when they are coprime, empty when both are zero).
pub fn gcd(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let a = primitive_part(a);
    let b = primitive_part(b);
    if a.is_empty() {
        return b;
    }
    if b.is_empty() {
        return a;
    }
    // Fast path: a prime that divides neither leading coefficient gives a modular gcd whose degree
    // is at least the true one; degree 0 there proves coprimality.
    for &m in &PRIMES {
        let bm = BigInt::from(m);
        if (leading(&a) % &bm).is_zero() || (leading(&b) % &bm).is_zero() {
            continue;
        }
        if gcd_degree_mod(&a, &b, m) == Some(0) {
            return vec![BigInt::one()];
        }
        break;
    }
    let (mut x, mut y) = if degree(&a) >= degree(&b) {
        (a, b)
    } else {
        (b, a)
    };
    while !y.is_empty() {
        let r = primitive_part(&pseudo_remainder(&x, &y));
        x = y;
        y = r;
    }
    primitive_part(&x)
}

/// Yun's square-free decomposition of a nonzero polynomial: `[(f_1, 1), (f_2, 2), ...]` with the
/// `f_i` primitive, square-free and pairwise coprime, `p = c prod f_i^i` for a rational constant
/// `c`; factors equal to 1 are omitted.
pub fn square_free_decomposition(p: &[BigInt]) -> Vec<(Vec<BigInt>, usize)> {
    let a0 = primitive_part(p);
    if degree(&a0).unwrap_or(0) == 0 {
        return Vec::new();
    }
    let da0 = derivative(&a0);
    let b = gcd(&a0, &da0);
    if degree(&b) == Some(0) {
        return vec![(a0, 1)];
    }
    let mut c = exact_division(&a0, &b).expect("gcd divides the polynomial");
    let mut d = exact_division(&da0, &b).expect("gcd divides the derivative");
    d = sub(&d, &derivative(&c));
    let mut out = Vec::new();
    let mut i = 1;
    while degree(&c).unwrap_or(0) > 0 {
        let ai = gcd(&c, &d);
        c = exact_division(&c, &ai).expect("gcd divides");
        d = sub(
            &exact_division(&d, &ai).expect("gcd divides"),
            &derivative(&c),
        );
        if degree(&ai).unwrap_or(0) > 0 {
            out.push((ai, i));
        }
        i += 1;
    }
    out
}

fn sub(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let n = a.len().max(b.len());
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let x = a.get(k).cloned().unwrap_or_default();
        let y = b.get(k).cloned().unwrap_or_default();
        out.push(x - y);
    }
    trim(out)
}

// ---------------------------------------------------------------------------------------------
// Evaluation and sign counting.
// ---------------------------------------------------------------------------------------------

/// The number of sign variations in a sequence, zeros skipped.
pub fn sign_variations(seq: &[BigInt]) -> usize {
    let mut last = 0i8;
    let mut count = 0;
    for c in seq {
        let s = sign_of(c);
        if s != 0 {
            if last != 0 && s != last {
                count += 1;
            }
            last = s;
        }
    }
    count
}

fn sign_of(c: &BigInt) -> i8 {
    if c.is_zero() {
        0
    } else if c.is_negative() {
        -1
    } else {
        1
    }
}

/// `p(n / d) d^deg`, an integer with the sign of `p(n / d)` (for `d > 0`).
fn eval_homogeneous(p: &[BigInt], n: &BigInt, d: &BigInt) -> BigInt {
    let Some(deg) = degree(p) else {
        return BigInt::zero();
    };
    // Horner in the homogeneous form: acc = acc * n + a_k d^(deg - k).
    let mut acc = BigInt::zero();
    let mut dpow = BigInt::one();
    // Accumulate from the top: value = sum a_k n^k d^(deg - k).
    let mut terms = Vec::with_capacity(deg + 1);
    for _ in 0..=deg {
        terms.push(dpow.clone());
        dpow *= d;
    }
    for k in (0..=deg).rev() {
        acc = acc * n + &p[k] * &terms[deg - k];
    }
    acc
}

/// The exact value of `p` at a rational point.
pub fn eval_rational(p: &[BigInt], x: &Rational) -> Rational {
    let deg = degree(p).unwrap_or(0);
    let v = eval_homogeneous(p, x.numer(), x.denom());
    Rational::new(v, num_traits::pow(x.denom().clone(), deg))
}

/// The sign (-1, 0, 1) of `p` at a rational point.
pub fn sign_at(p: &[BigInt], x: &Rational) -> i8 {
    sign_of(&eval_homogeneous(p, x.numer(), x.denom()))
}

/// The sign of `p` just to the right of 0 (of its lowest nonzero coefficient).
pub fn sign_near_zero(p: &[BigInt]) -> i8 {
    p.iter().map(sign_of).find(|&s| s != 0).unwrap_or(0)
}

/// The sign of `p` at `+inf` (of its leading coefficient).
pub fn sign_at_infinity(p: &[BigInt]) -> i8 {
    p.iter().rev().map(sign_of).find(|&s| s != 0).unwrap_or(0)
}

/// In-place Taylor shift `p(x) -> p(x + 1)`.
fn taylor_shift_one(p: &mut [BigInt]) {
    let n = p.len();
    for i in 0..n {
        for j in (i..n.saturating_sub(1)).rev() {
            let (lo, hi) = p.split_at_mut(j + 1);
            lo[j] += &hi[0];
        }
    }
}

/// Descartes' bound for the roots in `(0, 1)`: the variations of `(x + 1)^n p(1 / (x + 1))`.
fn variations_unit_interval(p: &[BigInt]) -> usize {
    let mut r: Vec<BigInt> = p.iter().rev().cloned().collect();
    taylor_shift_one(&mut r);
    sign_variations(&r)
}

/// The number of roots of `p` in the open interval `(lo, hi)` bounded by Descartes' rule
/// (exact when the answer is 0 or 1).
pub fn descartes_bound(p: &[BigInt], lo: &Rational, hi: &Rational) -> usize {
    // q(x) = p(lo + (hi - lo) x) with denominators cleared, then the unit-interval transform.
    let p = trim(p.to_vec());
    let Some(n) = degree(&p) else {
        return 0;
    };
    let w = hi - lo;
    // Evaluate p(lo + w x) by Horner over rational polynomials, then clear denominators.
    let mut acc: Vec<Rational> = vec![Rational::zero()];
    for k in (0..=n).rev() {
        // acc = acc * (lo + w x) + p_k.
        let mut next = vec![Rational::zero(); acc.len() + 1];
        for (i, a) in acc.iter().enumerate() {
            next[i] += a * lo;
            next[i + 1] += a * &w;
        }
        next[0] += Rational::from_integer(p[k].clone());
        acc = next;
    }
    let q = integer_primitive(&acc);
    variations_unit_interval(&q)
}

/// Clears denominators of a rational polynomial (ascending) and removes the content; the sign of
/// every coefficient is kept.
pub fn integer_primitive(p: &[Rational]) -> Vec<BigInt> {
    let mut l = BigInt::one();
    for c in p {
        l = l.lcm(c.denom());
    }
    let v: Vec<BigInt> = p
        .iter()
        .map(|c| (c * Rational::from_integer(l.clone())).to_integer())
        .collect();
    divide_positive_content(trim(v))
}

// ---------------------------------------------------------------------------------------------
// VCA isolation.
// ---------------------------------------------------------------------------------------------

/// An integer `k` with every positive root of `p` below `2^k` (Cauchy's bound).
fn positive_root_bound_exponent(p: &[BigInt]) -> u64 {
    let n = degree(p).expect("nonzero polynomial");
    let lead_bits = p[n].bits();
    let max_bits = p[..n].iter().map(|c| c.bits()).max().unwrap_or(0);
    // |roots| < 1 + max |a_i| / |a_n| <= 2^(max_bits - lead_bits + 2).
    (max_bits + 2).saturating_sub(lead_bits).max(1)
}

/// Isolates the positive roots of a **square-free** polynomial with nonzero constant term... or
/// any polynomial: its square-free part is taken first and a root at 0 is ignored. The locations
/// are sorted, disjoint, and their endpoints are not roots of `p`.
pub fn isolate_positive_roots(p: &[BigInt]) -> Vec<RootLocation> {
    let p = primitive_part(p);
    if degree(&p).unwrap_or(0) == 0 {
        return Vec::new();
    }
    let g = gcd(&p, &derivative(&p));
    let mut sqf = if degree(&g) == Some(0) {
        p
    } else {
        exact_division(&p, &g).expect("gcd divides")
    };
    // Remove a root at 0.
    let zeros = sqf.iter().take_while(|c| c.is_zero()).count();
    sqf.drain(..zeros);
    isolate_square_free(&sqf)
}

/// VCA on a square-free polynomial with `p(0) != 0`.
fn isolate_square_free(p: &[BigInt]) -> Vec<RootLocation> {
    let Some(n) = degree(p) else {
        return Vec::new();
    };
    if n == 0 || sign_variations(p) == 0 {
        return Vec::new();
    }
    let k = positive_root_bound_exponent(p);
    let scale = Rational::from_integer(BigInt::one() << k);
    if sign_variations(p) == 1 {
        return vec![RootLocation::Interval {
            lo: Rational::zero(),
            hi: scale,
        }];
    }
    // q(x) = p(2^k x): coefficient i times 2^(k i).
    let q: Vec<BigInt> = p
        .iter()
        .enumerate()
        .map(|(i, c)| c << (k as usize * i))
        .collect();
    let mut exact = Vec::new();
    let mut open = Vec::new();
    // Work stack of (polynomial on (0,1), c, d) for the interval (c / 2^d, (c + 1) / 2^d).
    let mut stack = vec![(q, BigInt::zero(), 0u64)];
    while let Some((q, c, d)) = stack.pop() {
        let v = variations_unit_interval(&q);
        if v == 0 {
            continue;
        }
        let denom = BigInt::one() << d;
        if v == 1 {
            open.push((
                Rational::new(c.clone(), denom.clone()) * &scale,
                Rational::new(&c + 1, denom) * &scale,
            ));
            continue;
        }
        let deg = degree(&q).expect("nonzero");
        // q_L(x) = 2^deg q(x / 2).
        let mut left: Vec<BigInt> = q.iter().enumerate().map(|(i, a)| a << (deg - i)).collect();
        // A root at the midpoint x = 1/2 is q_L(1) = 0.
        let mid_value: BigInt = left.iter().sum();
        if mid_value.is_zero() {
            exact.push(Rational::new(2 * &c + 1, BigInt::one() << (d + 1)) * &scale);
            // Deflate by (x - 1): q_L(x) = (x - 1) r(x).
            left =
                exact_division(&left, &[BigInt::from(-1), BigInt::one()]).expect("x = 1 is a root");
        }
        let mut right = left.clone();
        taylor_shift_one(&mut right);
        stack.push((right, 2 * &c + 1, d + 1));
        stack.push((left, 2 * &c, d + 1));
    }
    let mut out: Vec<RootLocation> = exact.into_iter().map(RootLocation::Exact).collect();
    for (lo, hi) in open {
        out.push(tighten(p, lo, hi));
    }
    out.sort_by(|a, b| a.lo().cmp(b.lo()));
    out
}

/// Makes the endpoints of an isolating interval of the square-free `p` non-roots of `p` (an
/// endpoint can be an exact root deflated earlier).
fn tighten(p: &[BigInt], mut lo: Rational, mut hi: Rational) -> RootLocation {
    let two = Rational::from_integer(2.into());
    loop {
        let slo = sign_at(p, &lo);
        let shi = sign_at(p, &hi);
        if slo != 0 && shi != 0 {
            return RootLocation::Interval { lo, hi };
        }
        let mid = (&lo + &hi) / &two;
        let sm = sign_at(p, &mid);
        if sm == 0 {
            return RootLocation::Exact(mid);
        }
        // The one root inside lies where the number of roots in the half is 1.
        if descartes_bound(p, &lo, &mid) == 1 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
}

/// Halves an isolating interval of the root of the square-free `p` (whose endpoints are not
/// roots), returning the half that holds the root, or the exact root.
pub fn bisect(p: &[BigInt], location: &RootLocation) -> RootLocation {
    match location {
        RootLocation::Exact(r) => RootLocation::Exact(r.clone()),
        RootLocation::Interval { lo, hi } => {
            let mid = (lo + hi) / Rational::from_integer(2.into());
            let sm = sign_at(p, &mid);
            if sm == 0 {
                return RootLocation::Exact(mid);
            }
            if sm == sign_at(p, lo) {
                RootLocation::Interval {
                    lo: mid,
                    hi: hi.clone(),
                }
            } else {
                RootLocation::Interval {
                    lo: lo.clone(),
                    hi: mid,
                }
            }
        }
    }
}

/// Refines an isolating interval of the square-free `p` until its width is at most `width`.
pub fn refine(p: &[BigInt], location: &RootLocation, width: &Rational) -> RootLocation {
    let mut loc = location.clone();
    while let RootLocation::Interval { lo, hi } = &loc {
        if &(hi - lo) <= width {
            break;
        }
        loc = bisect(p, &loc);
    }
    loc
}

/// The positive roots of `p` with their multiplicities, sorted, with pairwise disjoint locations.
pub fn positive_roots(p: &[BigInt]) -> Vec<PositiveRoot> {
    let mut roots = Vec::new();
    for (f, m) in square_free_decomposition(p) {
        let mut f0 = f.clone();
        let zeros = f0.iter().take_while(|c| c.is_zero()).count();
        f0.drain(..zeros);
        for loc in isolate_square_free(&f0) {
            roots.push(PositiveRoot {
                location: loc,
                multiplicity: m,
                factor: f0.clone(),
            });
        }
    }
    separate(&mut roots);
    roots
}

/// Refines locations from different factors until no two overlap, then sorts them.
fn separate(roots: &mut [PositiveRoot]) {
    loop {
        roots.sort_by(|a, b| a.location.lo().cmp(b.location.lo()));
        let mut changed = false;
        for i in 1..roots.len() {
            let overlap = match roots[i - 1].location.hi().cmp(roots[i].location.lo()) {
                Ordering::Less => false,
                // Touching at a point: an open interval's endpoint is never a root, so it only
                // overlaps if one of the two is an exact point.
                Ordering::Equal => roots[i - 1].location.is_exact() || roots[i].location.is_exact(),
                Ordering::Greater => true,
            };
            if overlap {
                // Refine whichever is an interval (the wider one if both).
                let wa = roots[i - 1].location.hi() - roots[i - 1].location.lo();
                let wb = roots[i].location.hi() - roots[i].location.lo();
                let j = if wa >= wb { i - 1 } else { i };
                let new = bisect(&roots[j].factor, &roots[j].location);
                roots[j].location = new;
                changed = true;
                break;
            }
        }
        if !changed {
            return;
        }
    }
}

/// The number of distinct positive roots (VCA).
pub fn count_distinct_positive_roots(p: &[BigInt]) -> usize {
    isolate_positive_roots(p).len()
}

/// The number of positive roots counted with multiplicity.
pub fn count_positive_roots(p: &[BigInt]) -> usize {
    square_free_decomposition(p)
        .iter()
        .map(|(f, m)| {
            let mut f0 = f.clone();
            let zeros = f0.iter().take_while(|c| c.is_zero()).count();
            f0.drain(..zeros);
            isolate_square_free(&f0).len() * m
        })
        .sum()
}

/// The sign of `s` at the root of the square-free `g` located by `location`: -1, 0 or 1, exactly.
pub fn sign_at_root(s: &[BigInt], g: &[BigInt], location: &RootLocation) -> i8 {
    let s = trim(s.to_vec());
    if s.is_empty() {
        return 0;
    }
    match location {
        RootLocation::Exact(r) => sign_at(&s, r),
        RootLocation::Interval { .. } => {
            // s vanishes at the root iff gcd(s, g) does; the gcd has at most that one root in the
            // interval, and it is simple, so a sign change across the endpoints decides.
            let h = gcd(&s, g);
            if degree(&h).unwrap_or(0) > 0
                && sign_at(&h, location.lo()) != sign_at(&h, location.hi())
            {
                return 0;
            }
            let mut loc = location.clone();
            loop {
                match &loc {
                    RootLocation::Exact(r) => return sign_at(&s, r),
                    RootLocation::Interval { lo, hi } => {
                        let a = sign_at(&s, lo);
                        if a != 0 && a == sign_at(&s, hi) && descartes_bound(&s, lo, hi) == 0 {
                            return a;
                        }
                    }
                }
                loc = bisect(g, &loc);
            }
        }
    }
}

/// The simplest dyadic rational `w >= 0` with `a < w^2 < b` (`b = None` for no upper limit),
/// found by exact bisection; `a < b` is required.
pub fn rational_sqrt_between(a: &Rational, b: Option<&Rational>) -> Rational {
    let two = Rational::from_integer(2.into());
    let mut lo = Rational::zero();
    let mut hi = Rational::one();
    // Grow hi until hi^2 > a; then hi is the answer unless hi^2 >= b.
    while &(&hi * &hi) <= a {
        hi = &hi * &two;
    }
    let Some(b) = b else {
        return hi;
    };
    if &(&hi * &hi) < b {
        return hi;
    }
    // Invariant: lo^2 <= a and hi^2 >= b.
    loop {
        let mid = (&lo + &hi) / &two;
        let m2 = &mid * &mid;
        if &m2 <= a {
            lo = mid;
        } else if &m2 >= b {
            hi = mid;
        } else {
            return mid;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Sturm sequences.
// ---------------------------------------------------------------------------------------------

/// The primitive Sturm sequence `p, p', -prem, ...` with each term divided by its positive content
/// (signs kept). Meant as a displayable certificate for moderate degrees.
pub fn sturm_sequence(p: &[BigInt]) -> Vec<Vec<BigInt>> {
    let p0 = trim(p.to_vec());
    if p0.is_empty() {
        return Vec::new();
    }
    let mut seq = vec![divide_positive_content(p0.clone())];
    let p1 = derivative(&p0);
    if p1.is_empty() {
        return seq;
    }
    seq.push(divide_positive_content(p1));
    loop {
        let n = seq.len();
        let a = &seq[n - 2];
        let b = &seq[n - 1];
        let delta = degree(a).unwrap_or(0) - degree(b).unwrap_or(0);
        let mut r = pseudo_remainder(a, b);
        // prem multiplies by lc(b)^(delta + 1); undo a negative factor so the sign is right.
        if leading(b).is_negative() && (delta + 1) % 2 == 1 {
            r = r.into_iter().map(|c| -c).collect();
        }
        let r: Vec<BigInt> = r.into_iter().map(|c| -c).collect();
        let r = divide_positive_content(trim(r));
        if r.is_empty() {
            break;
        }
        seq.push(r);
    }
    seq
}

/// `V(0+) - V(+inf)` for a Sturm sequence: the number of distinct roots in `(0, inf)`.
pub fn sturm_count_positive(seq: &[Vec<BigInt>]) -> usize {
    let at0: Vec<BigInt> = seq
        .iter()
        .map(|s| BigInt::from(sign_near_zero(s)))
        .collect();
    let atinf: Vec<BigInt> = seq
        .iter()
        .map(|s| BigInt::from(sign_at_infinity(s)))
        .collect();
    sign_variations(&at0).saturating_sub(sign_variations(&atinf))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::ratio;

    fn ip(v: &[i64]) -> Vec<BigInt> {
        v.iter().map(|&c| BigInt::from(c)).collect()
    }

    /// The ascending coefficients of prod (x - r_i) for integer roots.
    fn from_roots(roots: &[i64]) -> Vec<BigInt> {
        let mut p = ip(&[1]);
        for &r in roots {
            p = multiply(&p, &ip(&[-r, 1]));
        }
        p
    }

    #[test]
    fn descartes_counts_variations() {
        assert_eq!(sign_variations(&ip(&[1, -3, 0, 2])), 2);
        assert_eq!(sign_variations(&ip(&[1, 1, 1])), 0);
    }

    #[test]
    fn gcd_and_division() {
        let a = multiply(&from_roots(&[1, 2]), &ip(&[1, 0, 1]));
        let b = multiply(&from_roots(&[2, 3]), &ip(&[1, 0, 1]));
        let g = gcd(&a, &b);
        assert_eq!(g, multiply(&from_roots(&[2]), &ip(&[1, 0, 1])));
        assert_eq!(gcd(&from_roots(&[1]), &from_roots(&[2])), ip(&[1]));
        assert!(exact_division(&a, &from_roots(&[3])).is_none());
        assert_eq!(exact_division(&a, &g).unwrap(), from_roots(&[1]));
    }

    #[test]
    fn square_free_decomposition_finds_multiplicities() {
        // (x - 1) (x - 2)^2 (x^2 + 1)^3.
        let p = multiply(
            &multiply(&from_roots(&[1]), &from_roots(&[2, 2])),
            &multiply(&ip(&[1, 0, 1]), &multiply(&ip(&[1, 0, 1]), &ip(&[1, 0, 1]))),
        );
        let d = square_free_decomposition(&p);
        assert_eq!(d.len(), 3);
        assert_eq!(d[0], (from_roots(&[1]), 1));
        assert_eq!(d[1], (from_roots(&[2]), 2));
        assert_eq!(d[2], (ip(&[1, 0, 1]), 3));
    }

    #[test]
    fn isolation_separates_close_and_exact_roots() {
        // Roots 1/2 (exact at a bisection midpoint of the scaled interval), 3, 5 and sqrt(2).
        let p = multiply(
            &multiply(&ip(&[-1, 2]), &from_roots(&[3, 5])),
            &ip(&[-2, 0, 1]),
        );
        let roots = isolate_positive_roots(&p);
        assert_eq!(roots.len(), 4);
        for loc in &roots {
            if let RootLocation::Interval { lo, hi } = loc {
                assert_ne!(sign_at(&p, lo), 0);
                assert_ne!(sign_at(&p, hi), 0);
                assert_ne!(sign_at(&p, lo), sign_at(&p, hi));
            }
        }
        let est: Vec<f64> = roots.iter().map(|r| r.estimate()).collect();
        let sqrt2 = refine(&ip(&[-2, 0, 1]), &roots[1], &ratio(1, 1 << 30));
        assert!((sqrt2.estimate() - 2f64.sqrt()).abs() < 1e-8, "{est:?}");
        // Negative roots and complex roots are not counted.
        assert_eq!(count_positive_roots(&from_roots(&[-1, -2, 4])), 1);
        assert_eq!(count_positive_roots(&ip(&[1, 0, 1])), 0);
    }

    #[test]
    fn clustered_roots_are_isolated() {
        // 1000 x - 1001 and 1000 x - 1002 and x - 1: three roots within 0.002.
        let p = multiply(
            &multiply(&ip(&[-1001, 1000]), &ip(&[-1002, 1000])),
            &ip(&[-1, 1]),
        );
        let roots = isolate_positive_roots(&p);
        assert_eq!(roots.len(), 3);
        for w in roots.windows(2) {
            assert!(w[0].hi() <= w[1].lo());
        }
    }

    #[test]
    fn positive_roots_report_multiplicity() {
        // (x - 1)^2 (x - 2) (x + 3)^3 x.
        let p = multiply(
            &multiply(&from_roots(&[1, 1, 2, 0]), &from_roots(&[-3, -3, -3])),
            &ip(&[1]),
        );
        let roots = positive_roots(&p);
        assert_eq!(roots.len(), 2);
        assert_eq!(roots[0].multiplicity, 2);
        assert_eq!(roots[1].multiplicity, 1);
        assert!((roots[0].location.estimate() - 1.0).abs() < 1.5);
        assert_eq!(count_positive_roots(&p), 3);
    }

    #[test]
    fn sturm_agrees_with_vca() {
        let p = multiply(&from_roots(&[1, 4, -2]), &ip(&[-3, 0, 1]));
        let seq = sturm_sequence(&p);
        assert_eq!(sturm_count_positive(&seq), 3);
        assert_eq!(count_distinct_positive_roots(&p), 3);
    }

    #[test]
    fn sign_at_algebraic_root() {
        // At sqrt(2): x - 1 > 0, x - 2 < 0, x^2 - 2 = 0.
        let g = ip(&[-2, 0, 1]);
        let loc = isolate_positive_roots(&g).remove(0);
        assert_eq!(sign_at_root(&ip(&[-1, 1]), &g, &loc), 1);
        assert_eq!(sign_at_root(&ip(&[-2, 1]), &g, &loc), -1);
        assert_eq!(sign_at_root(&ip(&[-4, 0, 2]), &g, &loc), 0);
        // 99/70 is a close rational approximation above sqrt 2 (99^2 = 9801 > 2 * 70^2 = 9800).
        assert_eq!(sign_at_root(&ip(&[-99, 70]), &g, &loc), -1);
    }

    #[test]
    fn rational_square_roots() {
        let w = rational_sqrt_between(&ratio(2, 1), Some(&ratio(3, 1)));
        let w2 = &w * &w;
        assert!(w2 > ratio(2, 1) && w2 < ratio(3, 1));
        let w = rational_sqrt_between(&ratio(10, 1), None);
        assert!(&w * &w > ratio(10, 1));
        let w = rational_sqrt_between(&Rational::zero(), Some(&ratio(1, 1000)));
        assert!(&w * &w < ratio(1, 1000) && w > Rational::zero());
    }
}
