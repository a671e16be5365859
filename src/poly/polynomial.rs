//! The polynomial type $p(s) = c_0 + c_1 s + \dots + c_n s^n$ over a [`Scalar`] field.

use super::PolyError;
use crate::number::{format_f64, format_rational, Rational, Scalar};
use num_bigint::BigInt;
use num_complex::Complex64;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A polynomial in `s`. Coefficients are stored in ascending powers, with no trailing zero
/// coefficient (so the zero polynomial has no coefficients at all).
#[derive(Clone, Debug, PartialEq)]
pub struct Poly<T: Scalar> {
    coeffs: Vec<T>,
}

impl<T: Scalar> Poly<T> {
    /// The polynomial with coefficients in ascending powers `c[0] + c[1] s + ...`.
    pub fn from_ascending(mut coeffs: Vec<T>) -> Self {
        while coeffs.last().is_some_and(|c| c.is_zero()) {
            coeffs.pop();
        }
        Poly { coeffs }
    }

    /// The polynomial with coefficients in descending powers `c[0] s^n + ... + c[n]`.
    pub fn from_descending(mut coeffs: Vec<T>) -> Self {
        coeffs.reverse();
        Self::from_ascending(coeffs)
    }

    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { coeffs: Vec::new() }
    }

    /// The constant polynomial 1.
    pub fn one() -> Self {
        Self::constant(T::one())
    }

    /// A constant polynomial.
    pub fn constant(c: T) -> Self {
        Self::from_ascending(vec![c])
    }

    /// The monomial `s`.
    pub fn s() -> Self {
        Self::monomial(T::one(), 1)
    }

    /// The monomial `c s^k`.
    pub fn monomial(c: T, k: usize) -> Self {
        let mut coeffs = vec![T::zero(); k + 1];
        coeffs[k] = c;
        Self::from_ascending(coeffs)
    }

    /// The degree, or `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// The degree with the zero polynomial counted as degree 0 (for sizes and bounds).
    pub fn degree_or_zero(&self) -> usize {
        self.degree().unwrap_or(0)
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// Whether this is a constant (including zero).
    pub fn is_constant(&self) -> bool {
        self.coeffs.len() <= 1
    }

    /// The coefficient of `s^k` (zero beyond the degree).
    pub fn coeff(&self, k: usize) -> T {
        self.coeffs.get(k).cloned().unwrap_or_else(T::zero)
    }

    /// The coefficients in ascending powers.
    pub fn ascending(&self) -> &[T] {
        &self.coeffs
    }

    /// The coefficients in descending powers (`[0]` for the zero polynomial).
    pub fn descending(&self) -> Vec<T> {
        if self.coeffs.is_empty() {
            return vec![T::zero()];
        }
        self.coeffs.iter().rev().cloned().collect()
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn leading(&self) -> T {
        self.coeffs.last().cloned().unwrap_or_else(T::zero)
    }

    /// The lowest power with a non-zero coefficient (the multiplicity of the root at zero).
    pub fn trailing_zeros(&self) -> usize {
        self.coeffs.iter().take_while(|c| c.is_zero()).count()
    }

    /// Evaluates at a point of the field by Horner's rule.
    pub fn eval(&self, x: &T) -> T {
        let mut acc = T::zero();
        for c in self.coeffs.iter().rev() {
            acc = acc * x.clone() + c.clone();
        }
        acc
    }

    /// Evaluates at a complex point by Horner's rule, with coefficients rounded to `f64`.
    pub fn eval_complex(&self, z: Complex64) -> Complex64 {
        let mut acc = Complex64::new(0.0, 0.0);
        for c in self.coeffs.iter().rev() {
            acc = acc * z + c.to_f64();
        }
        acc
    }

    /// The coefficients rounded to `f64`, ascending.
    pub fn ascending_f64(&self) -> Vec<f64> {
        self.coeffs.iter().map(|c| c.to_f64()).collect()
    }

    /// The same polynomial with coefficients rounded to `f64`.
    pub fn map_f64(&self) -> Poly<f64> {
        Poly::from_ascending(self.ascending_f64())
    }

    /// The derivative `dp/ds`.
    pub fn derivative(&self) -> Self {
        let coeffs = self
            .coeffs
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| c.clone() * T::from_i64(k as i64))
            .collect();
        Self::from_ascending(coeffs)
    }

    /// Multiplies every coefficient by `c`.
    pub fn scale(&self, c: &T) -> Self {
        Self::from_ascending(self.coeffs.iter().map(|x| x.clone() * c.clone()).collect())
    }

    /// The monic polynomial with the same roots (the zero polynomial stays zero).
    pub fn monic(&self) -> Self {
        if self.is_zero() {
            return self.clone();
        }
        let lead = self.leading();
        Self::from_ascending(
            self.coeffs
                .iter()
                .map(|x| x.clone() / lead.clone())
                .collect(),
        )
    }

    /// The even part `E(s)`: the terms of even power, so that `p = E + O`.
    pub fn even_part(&self) -> Self {
        self.parity_part(0)
    }

    /// The odd part `O(s)`: the terms of odd power, so that `p = E + O`.
    pub fn odd_part(&self) -> Self {
        self.parity_part(1)
    }

    fn parity_part(&self, parity: usize) -> Self {
        let coeffs = self
            .coeffs
            .iter()
            .enumerate()
            .map(|(k, c)| {
                if k % 2 == parity {
                    c.clone()
                } else {
                    T::zero()
                }
            })
            .collect();
        Self::from_ascending(coeffs)
    }

    /// Substitutes `s -> -s`.
    pub fn reflect(&self) -> Self {
        let coeffs = self
            .coeffs
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
            .collect();
        Self::from_ascending(coeffs)
    }

    /// `s^n p(1/s)`: the substitution `s -> 1/s`, cleared of denominators with `n >= deg p`.
    pub fn reverse(&self, n: usize) -> Self {
        let mut coeffs = vec![T::zero(); n + 1];
        for (k, c) in self.coeffs.iter().enumerate() {
            if k <= n {
                coeffs[n - k] = c.clone();
            }
        }
        Self::from_ascending(coeffs)
    }

    /// Substitutes `s -> s^2` (used for polynomials in `x = w^2`).
    pub fn in_square(&self) -> Self {
        let mut coeffs = vec![T::zero(); 2 * self.coeffs.len()];
        for (k, c) in self.coeffs.iter().enumerate() {
            coeffs[2 * k] = c.clone();
        }
        Self::from_ascending(coeffs)
    }

    /// For an even polynomial `E(s) = e0 + e2 s^2 + ...`, the polynomial `e0 + e2 x + ...` with
    /// `x = s^2`; odd-power coefficients are ignored.
    pub fn even_in_square_root(&self) -> Self {
        Self::from_ascending(self.coeffs.iter().step_by(2).cloned().collect())
    }

    /// The composition `p(q(s))`.
    pub fn compose(&self, q: &Self) -> Self {
        let mut acc = Self::zero();
        for c in self.coeffs.iter().rev() {
            acc = &(&acc * q) + &Self::constant(c.clone());
        }
        acc
    }

    /// `p^n`.
    pub fn pow(&self, n: u32) -> Self {
        // A power of a monomial `c s^k` is `c^n s^(k n)`: no dense products (`s^999`).
        let mut nonzero = self.coeffs.iter().enumerate().filter(|(_, c)| !c.is_zero());
        if let (Some((k, c)), None) = (nonzero.next(), nonzero.next()) {
            if n > 0 {
                let c = Poly::constant(c.clone()).pow_dense(n).coeff(0);
                return Self::monomial(c, k * n as usize);
            }
        }
        self.pow_dense(n)
    }

    /// `p^n` by repeated squaring.
    fn pow_dense(&self, n: u32) -> Self {
        let mut result = Self::one();
        let mut base = self.clone();
        let mut n = n;
        while n > 0 {
            if n & 1 == 1 {
                result = &result * &base;
            }
            n >>= 1;
            // The square after the last bit is not needed (it would be the largest product).
            if n > 0 {
                base = &base * &base;
            }
        }
        result
    }

    /// Division with remainder: `self = q d + r` with `deg r < deg d`.
    pub fn div_rem(&self, d: &Self) -> Result<(Self, Self), PolyError> {
        let dd = d.degree().ok_or(PolyError::DivisionByZero)?;
        let Some(nd) = self.degree() else {
            return Ok((Self::zero(), Self::zero()));
        };
        if nd < dd {
            return Ok((Self::zero(), self.clone()));
        }
        let lead = d.leading();
        let mut r = self.coeffs.clone();
        let mut q = vec![T::zero(); nd - dd + 1];
        for k in (0..=nd - dd).rev() {
            let c = r[k + dd].clone() / lead.clone();
            if !c.is_zero() {
                for (j, dc) in d.coeffs.iter().enumerate() {
                    r[k + j] = r[k + j].clone() - c.clone() * dc.clone();
                }
            }
            // The leading term cancels exactly in theory; force it for floating point.
            r[k + dd] = T::zero();
            q[k] = c;
        }
        r.truncate(dd);
        Ok((Self::from_ascending(q), Self::from_ascending(r)))
    }

    /// The largest absolute coefficient (as `f64`).
    pub fn norm_inf(&self) -> f64 {
        self.coeffs
            .iter()
            .map(|c| c.magnitude())
            .fold(0.0, f64::max)
    }

    /// The monic greatest common divisor. Exact over [`Rational`]; over `f64` a remainder
    /// whose coefficients are below a relative tolerance of the dividend counts as zero, which
    /// makes the result a numerical (approximate) GCD.
    pub fn gcd(&self, other: &Self) -> Self {
        // Exact coefficients: the gcd of the primitive integer polynomials (a primitive
        // remainder sequence, after a modular test that settles the common coprime case at
        // once), which avoids the coefficient growth of Euclid's algorithm over the rationals.
        if T::EXACT {
            let any_a = self as &dyn std::any::Any;
            let any_b = other as &dyn std::any::Any;
            if let (Some(a), Some(b)) = (
                any_a.downcast_ref::<Poly<Rational>>(),
                any_b.downcast_ref::<Poly<Rational>>(),
            ) {
                let g = super::realroot::gcd(&a.to_integer_primitive(), &b.to_integer_primitive());
                let g = Poly::<Rational>::from_integers(&g).monic();
                let boxed: Box<dyn std::any::Any> = Box::new(g);
                if let Ok(g) = boxed.downcast::<Poly<T>>() {
                    return *g;
                }
            }
        }
        let mut a = self.clone();
        let mut b = other.clone();
        if a.degree_or_zero() < b.degree_or_zero() {
            std::mem::swap(&mut a, &mut b);
        }
        loop {
            if b.is_zero() {
                return a.monic();
            }
            let (_, r) = match a.div_rem(&b) {
                Ok(qr) => qr,
                Err(_) => return a.monic(),
            };
            let r = if T::EXACT {
                r
            } else {
                let scale = a.norm_inf().max(b.norm_inf()) * 1e-9;
                if r.norm_inf() <= scale {
                    Self::zero()
                } else {
                    r
                }
            };
            a = b.monic();
            b = r.monic();
        }
    }

    /// Square-free decomposition (Yun): `p = c * prod_i f_i^i` with each `f_i` square-free and
    /// pairwise coprime. Returns the non-constant `(f_i, i)`; exact over [`Rational`].
    pub fn square_free(&self) -> Vec<(Self, usize)> {
        let mut out = Vec::new();
        if self.degree_or_zero() == 0 {
            return out;
        }
        let p = self.monic();
        let dp = p.derivative();
        let mut a = p.gcd(&dp);
        let mut b = p.div_rem(&a).map(|x| x.0).unwrap_or_else(|_| p.clone());
        let mut c = dp.div_rem(&a).map(|x| x.0).unwrap_or_else(|_| Self::zero());
        let mut d = &c - &b.derivative();
        let mut i = 1;
        while b.degree_or_zero() > 0 {
            a = b.gcd(&d);
            if a.degree_or_zero() > 0 {
                out.push((a.clone(), i));
            }
            b = b.div_rem(&a).map(|x| x.0).unwrap_or_else(|_| Self::zero());
            c = d.div_rem(&a).map(|x| x.0).unwrap_or_else(|_| Self::zero());
            d = &c - &b.derivative();
            i += 1;
            if i > 10_000 {
                break;
            }
        }
        out
    }
}

impl Poly<Rational> {
    /// The exact polynomial with the value of each `f64` coefficient.
    pub fn from_f64_exact(p: &Poly<f64>) -> Result<Self, crate::number::NumberError> {
        let coeffs = p
            .ascending()
            .iter()
            .map(|c| crate::number::rational_from_f64(*c))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self::from_ascending(coeffs))
    }

    /// The polynomial from integer coefficients, ascending.
    pub fn from_integers(coeffs: &[BigInt]) -> Self {
        Self::from_ascending(
            coeffs
                .iter()
                .map(|c| Rational::from_integer(c.clone()))
                .collect(),
        )
    }

    /// The primitive integer polynomial with the same roots: denominators cleared, content
    /// removed, leading coefficient positive. Ascending.
    pub fn to_integer_primitive(&self) -> Vec<BigInt> {
        if self.is_zero() {
            return Vec::new();
        }
        let mut lcm = BigInt::one();
        for c in &self.coeffs {
            lcm = lcm.lcm(c.denom());
        }
        let ints: Vec<BigInt> = self
            .coeffs
            .iter()
            .map(|c| (c * Rational::from_integer(lcm.clone())).to_integer())
            .collect();
        let mut g = BigInt::zero();
        for c in &ints {
            g = g.gcd(c);
        }
        if g.is_zero() {
            g = BigInt::one();
        }
        let sign = if ints.last().is_some_and(|c| c.is_negative()) {
            -BigInt::one()
        } else {
            BigInt::one()
        };
        ints.into_iter().map(|c| c / &g * &sign).collect()
    }
}

/// The sum (or difference, `sign < 0`) of two exact polynomials through the integer fast paths
/// of [`super::qarith`] (no gcd for integer coefficients), or `None` when `T` is not
/// [`Rational`].
fn add_exact<T: Scalar>(a: &Poly<T>, b: &Poly<T>, subtract: bool) -> Option<Poly<T>> {
    if !T::EXACT {
        return None;
    }
    let a = (a as &dyn std::any::Any).downcast_ref::<Poly<Rational>>()?;
    let b = (b as &dyn std::any::Any).downcast_ref::<Poly<Rational>>()?;
    let n = a.coeffs.len().max(b.coeffs.len());
    let zero = <Rational as Zero>::zero();
    let coeffs = (0..n)
        .map(|k| {
            let (x, y) = (
                a.coeffs.get(k).unwrap_or(&zero),
                b.coeffs.get(k).unwrap_or(&zero),
            );
            if subtract {
                super::qarith::sub(x, y)
            } else {
                super::qarith::add(x, y)
            }
        })
        .collect();
    let boxed: Box<dyn std::any::Any> = Box::new(Poly::from_ascending(coeffs));
    boxed.downcast::<Poly<T>>().ok().map(|p| *p)
}

impl<T: Scalar> Add for &Poly<T> {
    type Output = Poly<T>;
    fn add(self, rhs: &Poly<T>) -> Poly<T> {
        if let Some(p) = add_exact(self, rhs, false) {
            return p;
        }
        let n = self.coeffs.len().max(rhs.coeffs.len());
        let coeffs = (0..n).map(|k| self.coeff(k) + rhs.coeff(k)).collect();
        Poly::from_ascending(coeffs)
    }
}

impl<T: Scalar> Sub for &Poly<T> {
    type Output = Poly<T>;
    fn sub(self, rhs: &Poly<T>) -> Poly<T> {
        if let Some(p) = add_exact(self, rhs, true) {
            return p;
        }
        let n = self.coeffs.len().max(rhs.coeffs.len());
        let coeffs = (0..n).map(|k| self.coeff(k) - rhs.coeff(k)).collect();
        Poly::from_ascending(coeffs)
    }
}

impl<T: Scalar> Mul for &Poly<T> {
    type Output = Poly<T>;
    fn mul(self, rhs: &Poly<T>) -> Poly<T> {
        if self.is_zero() || rhs.is_zero() {
            return Poly::zero();
        }
        // Exact coefficients: multiply over the integers and divide once per coefficient. Each
        // product and sum of big rationals normalizes by a gcd, whose cost dominated products
        // such as `(2 s + 1)^999`; the integer form needs one gcd per result coefficient.
        if T::EXACT {
            let any_a = self as &dyn std::any::Any;
            let any_b = rhs as &dyn std::any::Any;
            if let (Some(a), Some(b)) = (
                any_a.downcast_ref::<Poly<Rational>>(),
                any_b.downcast_ref::<Poly<Rational>>(),
            ) {
                let boxed: Box<dyn std::any::Any> = Box::new(mul_rational(a, b));
                if let Ok(p) = boxed.downcast::<Poly<T>>() {
                    return *p;
                }
            }
        }
        let mut coeffs = vec![T::zero(); self.coeffs.len() + rhs.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in rhs.coeffs.iter().enumerate() {
                coeffs[i + j] = coeffs[i + j].clone() + a.clone() * b.clone();
            }
        }
        Poly::from_ascending(coeffs)
    }
}

/// The coefficients of `p` as integers over one common denominator: `p = (1/d) sum n_k s^k`.
fn over_common_denominator(p: &Poly<Rational>) -> (Vec<BigInt>, BigInt) {
    let d = p.coeffs.iter().fold(BigInt::one(), |d, c| d.lcm(c.denom()));
    let n = p
        .coeffs
        .iter()
        .map(|c| {
            if c.denom() == &d {
                c.numer().clone()
            } else {
                c.numer() * (&d / c.denom())
            }
        })
        .collect();
    (n, d)
}

/// The exact product of two polynomials with rational coefficients, computed over the integers
/// (see the `Mul` implementation).
fn mul_rational(a: &Poly<Rational>, b: &Poly<Rational>) -> Poly<Rational> {
    let (na, da) = over_common_denominator(a);
    let (nb, db) = over_common_denominator(b);
    let mut acc = vec![BigInt::zero(); na.len() + nb.len() - 1];
    for (i, x) in na.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in nb.iter().enumerate() {
            if !y.is_zero() {
                acc[i + j] += x * y;
            }
        }
    }
    let d = da * db;
    let coeffs = acc
        .into_iter()
        .map(|n| {
            if d.is_one() {
                Rational::from_integer(n)
            } else {
                Rational::new(n, d.clone())
            }
        })
        .collect();
    Poly::from_ascending(coeffs)
}

impl<T: Scalar> Neg for &Poly<T> {
    type Output = Poly<T>;
    fn neg(self) -> Poly<T> {
        Poly::from_ascending(self.coeffs.iter().map(|c| -c.clone()).collect())
    }
}

macro_rules! forward_owned {
    ($tr:ident, $m:ident) => {
        impl<T: Scalar> $tr for Poly<T> {
            type Output = Poly<T>;
            fn $m(self, rhs: Poly<T>) -> Poly<T> {
                (&self).$m(&rhs)
            }
        }
    };
}
forward_owned!(Add, add);
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);

impl<T: Scalar> Neg for Poly<T> {
    type Output = Poly<T>;
    fn neg(self) -> Poly<T> {
        -&self
    }
}

/// Formats one coefficient: exact rationals as integers or fractions, `f64` with 6 significant
/// digits.
pub(crate) fn format_coeff<T: Scalar>(c: &T) -> String {
    if T::EXACT {
        // Display of BigRational gives `p/q`; reuse it through the trait's Display.
        let s = c.to_string();
        if let Ok(r) = s.parse::<Rational>() {
            return format_rational(&r);
        }
        s
    } else {
        format_f64(c.to_f64(), 6)
    }
}

impl<T: Scalar> fmt::Display for Poly<T> {
    /// Prints in descending powers, e.g. `2*s^2 - 3*s + 1/2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return write!(f, "0");
        }
        let mut first = true;
        for k in (0..self.coeffs.len()).rev() {
            let c = &self.coeffs[k];
            if c.is_zero() {
                continue;
            }
            let negative = c.signum_i() < 0;
            let abs = if negative { -c.clone() } else { c.clone() };
            let coeff = format_coeff(&abs);
            let coeff = if coeff.contains('/') && k > 0 {
                format!("({coeff})")
            } else {
                coeff
            };
            if first {
                if negative {
                    write!(f, "-")?;
                }
            } else {
                write!(f, " {} ", if negative { "-" } else { "+" })?;
            }
            first = false;
            let is_one = abs == T::one();
            match k {
                0 => write!(f, "{coeff}")?,
                1 if is_one => write!(f, "s")?,
                1 => write!(f, "{coeff}*s")?,
                _ if is_one => write!(f, "s^{k}")?,
                _ => write!(f, "{coeff}*s^{k}")?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};
    use proptest::prelude::*;

    fn p(c: &[i64]) -> Poly<Rational> {
        Poly::from_descending(c.iter().map(|&x| rat(x)).collect())
    }

    #[test]
    fn basic_arithmetic_and_printing() {
        let a = p(&[1, 0, -1]);
        let b = p(&[1, 1]);
        assert_eq!((&a * &b).descending(), p(&[1, 1, -1, -1]).descending());
        assert_eq!(a.to_string(), "s^2 - 1");
        let (q, r) = a.div_rem(&b).unwrap();
        assert_eq!(q, p(&[1, -1]));
        assert!(r.is_zero());
        assert_eq!(a.gcd(&b), p(&[1, 1]));
        assert_eq!(p(&[2, -3, 0]).to_string(), "2*s^2 - 3*s");
        let half = Poly::from_descending(vec![ratio(1, 2), rat(0), ratio(-3, 4)]);
        assert_eq!(half.to_string(), "(1/2)*s^2 - 3/4");
        assert!(a.div_rem(&Poly::zero()).is_err());
    }

    #[test]
    fn parts_and_substitutions() {
        let a = p(&[1, 2, 3, 4]);
        assert_eq!(&a.even_part() + &a.odd_part(), a);
        assert_eq!(a.reflect(), p(&[-1, 2, -3, 4]));
        assert_eq!(a.reverse(3), p(&[4, 3, 2, 1]));
        assert_eq!(a.derivative(), p(&[3, 4, 3]));
        assert_eq!(p(&[1, 1]).compose(&p(&[1, 0, 1])), p(&[1, 0, 2]));
        assert_eq!(p(&[1, 1]).pow(3), p(&[1, 3, 3, 1]));
        let z = Complex64::new(0.0, 2.0);
        let v = a.eval_complex(z);
        assert!((v - Complex64::new(-4.0, -2.0)).norm() < 1e-12);
        assert_eq!(a.eval(&rat(2)), rat(8 + 8 + 6 + 4));
    }

    #[test]
    fn square_free_decomposition() {
        // (s+1)^2 (s+2)^3 (s+3)
        let f = &(&p(&[1, 1]).pow(2) * &p(&[1, 2]).pow(3)) * &p(&[1, 3]);
        let sf = f.square_free();
        assert_eq!(sf.len(), 3);
        assert!(sf.contains(&(p(&[1, 3]), 1)));
        assert!(sf.contains(&(p(&[1, 1]), 2)));
        assert!(sf.contains(&(p(&[1, 2]), 3)));
    }

    #[test]
    fn integer_primitive() {
        let f = Poly::from_descending(vec![ratio(1, 2), ratio(-1, 3), rat(1)]);
        assert_eq!(
            f.to_integer_primitive(),
            vec![BigInt::from(6), BigInt::from(-2), BigInt::from(3)]
        );
    }

    #[test]
    fn float_gcd_is_numerically_careful() {
        let a = Poly::from_descending(vec![1.0, 0.3, -0.1]); // (s+0.5)(s-0.2)
        let b = Poly::from_descending(vec![1.0, 1.5, 0.5]); // (s+0.5)(s+1)
        let g = a.gcd(&b);
        assert_eq!(g.degree(), Some(1));
        assert!((g.coeff(0) - 0.5).abs() < 1e-9);
    }

    fn arb_poly() -> impl Strategy<Value = Poly<Rational>> {
        proptest::collection::vec((-20i64..20, 1i64..5), 0..6)
            .prop_map(|v| Poly::from_ascending(v.into_iter().map(|(n, d)| ratio(n, d)).collect()))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn ring_laws(a in arb_poly(), b in arb_poly(), c in arb_poly()) {
            prop_assert_eq!(&a + &b, &b + &a);
            prop_assert_eq!(&a * &b, &b * &a);
            prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
            prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
            prop_assert_eq!(&(&a - &b) + &b, a.clone());
        }

        #[test]
        fn division_identity(a in arb_poly(), b in arb_poly()) {
            prop_assume!(!b.is_zero());
            let (q, r) = a.div_rem(&b).unwrap();
            prop_assert_eq!(&(&q * &b) + &r, a.clone());
            prop_assert!(r.is_zero() || r.degree() < b.degree());
        }

        #[test]
        fn gcd_divides_both(a in arb_poly(), b in arb_poly(), c in arb_poly()) {
            prop_assume!(!c.is_zero());
            prop_assume!(!a.is_zero() || !b.is_zero());
            let ac = &a * &c;
            let bc = &b * &c;
            let g = ac.gcd(&bc);
            prop_assert!(ac.div_rem(&g).unwrap().1.is_zero());
            prop_assert!(bc.div_rem(&g).unwrap().1.is_zero());
            prop_assert!(g.div_rem(&c.monic()).unwrap().1.is_zero());
        }
    }
}
