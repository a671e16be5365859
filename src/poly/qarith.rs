//! Fast paths of exact rational arithmetic for integer operands (exact, no rounding).
//!
//! `num_rational` puts every result in lowest terms by a gcd, and its binary gcd takes about
//! `b^2 / 128` word operations on a `b`-bit integer even when the other operand is 1 (one
//! subtraction and one shift of the whole number per two bits). A sum or product of two integers
//! has denominator 1 and needs no gcd at all; a power `(p/q)^n` of a fraction in lowest terms is
//! `p^n / q^n`, again in lowest terms. These functions take those routes and give the same values
//! as the operators (`a + b`, `a * b`, `num_traits::pow`), so that a polynomial with coefficients
//! of thousands of bits (`(s + 2)^1000`, Fibonacci-like recurrences of parameters) costs what its
//! big-integer additions and products cost.

use crate::number::Rational;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// `a + b`.
pub fn add(a: &Rational, b: &Rational) -> Rational {
    if a.is_integer() && b.is_integer() {
        Rational::new_raw(a.numer() + b.numer(), BigInt::one())
    } else {
        a + b
    }
}

/// `a - b`.
pub fn sub(a: &Rational, b: &Rational) -> Rational {
    if a.is_integer() && b.is_integer() {
        Rational::new_raw(a.numer() - b.numer(), BigInt::one())
    } else {
        a - b
    }
}

/// `*a += b`.
pub fn add_assign(a: &mut Rational, b: Rational) {
    if a.is_integer() && b.is_integer() {
        let n = std::mem::replace(a, Rational::zero()).into_raw().0 + b.into_raw().0;
        *a = Rational::new_raw(n, BigInt::one());
    } else {
        *a += b;
    }
}

/// `a * b`.
pub fn mul(a: &Rational, b: &Rational) -> Rational {
    if a.is_integer() && b.is_integer() {
        Rational::new_raw(a.numer() * b.numer(), BigInt::one())
    } else if a.is_zero() || b.is_zero() {
        Rational::zero()
    } else {
        a * b
    }
}

/// `a^n` (for `n >= 0`; `0^0 = 1`).
pub fn pow(a: &Rational, n: u32) -> Rational {
    let (p, q) = (a.numer(), a.denom());
    // A fraction in lowest terms stays in lowest terms under powers, and its denominator
    // stays positive.
    Rational::new_raw(num_traits::pow(p.clone(), n as usize), {
        let d = num_traits::pow(q.clone(), n as usize);
        debug_assert!(d.is_positive());
        d
    })
}

/// The bit size of `a`: the larger of the bit lengths of its numerator and denominator.
pub fn bits(a: &Rational) -> u64 {
    a.numer().bits().max(a.denom().bits())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::ratio;

    #[test]
    fn same_values_as_the_operators() {
        let xs = [
            ratio(0, 1),
            ratio(3, 1),
            ratio(-7, 1),
            ratio(2, 3),
            ratio(-5, 6),
            ratio(1, 1),
        ];
        for a in &xs {
            for b in &xs {
                assert_eq!(add(a, b), a + b);
                assert_eq!(sub(a, b), a - b);
                assert_eq!(mul(a, b), a * b);
                let mut c = a.clone();
                add_assign(&mut c, b.clone());
                assert_eq!(c, a + b);
            }
            for n in 0..5 {
                assert_eq!(pow(a, n), num_traits::pow(a.clone(), n as usize));
            }
        }
        assert_eq!(bits(&ratio(-5, 16)), 5);
    }

    #[test]
    fn big_integers_skip_the_gcd() {
        // 10^(10^5) has 332,193 bits; a gcd with 1 on it takes seconds, these take micro- to
        // milliseconds.
        let big = pow(&ratio(10, 1), 100_000);
        let start = std::time::Instant::now();
        let mut acc = Rational::zero();
        for _ in 0..100 {
            add_assign(&mut acc, big.clone());
        }
        assert_eq!(acc, mul(&big, &ratio(100, 1)));
        assert!(start.elapsed().as_secs_f64() < 5.0);
    }
}
