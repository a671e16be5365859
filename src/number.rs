//! Scalars: the numbers the algebra is generic over.
//!
//! Two fields are supported: exact big rationals ([`Rational`], backed by `num-rational`'s
//! `BigRational`) and IEEE `f64`. Every algorithm in the symbolic stages (chain products, the
//! unknown solve, Sturm and Routh tests, continued fractions) runs over [`Rational`] when its input
//! is exact; numerical stages (Lyapunov, balanced truncation, frequency sweeps) use `f64`.
//! Evaluation at a complex point always goes through [`Complex64`].
//!
//! Conversions are exact where they can be:
//! - a decimal literal such as `2.63e18` or `0.1` parses with [`parse_decimal`] to the rational it
//!   denotes (`0.1` is `1/10`, not the binary fraction nearest to it);
//! - every finite `f64` converts with [`rational_from_f64`] to the rational it *is*
//!   (`0.1_f64` becomes `3602879701896397/36028797018963968`).
//!
//! The backend sits behind [`Scalar`] so that it can change (for example to a faster integer
//! library) without touching the algebra.

use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt::{Debug, Display};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// An exact arbitrary-precision rational number.
pub type Rational = num_rational::BigRational;

/// The field operations the polynomial and rational-function algebra needs.
///
/// `is_exact` tells algorithms whether equality tests are exact (rationals) or need a
/// tolerance (`f64`); `magnitude` is a non-negative size used for pivoting and for the
/// relative tolerances of the floating-point paths.
pub trait Scalar:
    Clone
    + Debug
    + Display
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// Whether arithmetic on this type is exact.
    const EXACT: bool;
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// An integer as a scalar.
    fn from_i64(v: i64) -> Self;
    /// A rational as a scalar (rounded to nearest for `f64`).
    fn from_rational(r: &Rational) -> Self;
    /// The nearest `f64`.
    fn to_f64(&self) -> f64;
    /// Whether the value is exactly zero.
    fn is_zero(&self) -> bool;
    /// A non-negative size of the value (`|x|` as `f64`).
    fn magnitude(&self) -> f64 {
        self.to_f64().abs()
    }
    /// The sign: -1, 0 or 1.
    fn signum_i(&self) -> i32 {
        if self.is_zero() {
            0
        } else if self.to_f64() < 0.0 {
            -1
        } else {
            1
        }
    }
    /// Whether the value is zero, relative to `scale` for inexact types.
    fn is_negligible(&self, scale: f64) -> bool {
        if Self::EXACT {
            self.is_zero()
        } else {
            self.magnitude() <= f64::EPSILON * 64.0 * scale.max(f64::MIN_POSITIVE)
        }
    }
}

impl Scalar for f64 {
    const EXACT: bool = false;
    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn from_i64(v: i64) -> Self {
        v as f64
    }
    fn from_rational(r: &Rational) -> Self {
        rational_to_f64(r)
    }
    fn to_f64(&self) -> f64 {
        *self
    }
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    fn signum_i(&self) -> i32 {
        if *self > 0.0 {
            1
        } else if *self < 0.0 {
            -1
        } else {
            0
        }
    }
}

impl Scalar for Rational {
    const EXACT: bool = true;
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        One::one()
    }
    fn from_i64(v: i64) -> Self {
        Rational::from_integer(BigInt::from(v))
    }
    fn from_rational(r: &Rational) -> Self {
        r.clone()
    }
    fn to_f64(&self) -> f64 {
        rational_to_f64(self)
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn signum_i(&self) -> i32 {
        if Zero::is_zero(self) {
            0
        } else if self.is_negative() {
            -1
        } else {
            1
        }
    }
}

/// Errors from reading numbers.
#[derive(Debug, Clone, PartialEq)]
pub enum NumberError {
    /// The text is not a decimal literal; `offset` is the byte where it went wrong.
    Malformed { text: String, offset: usize },
    /// The `f64` is NaN or infinite and has no rational value.
    NotFinite { value: f64 },
    /// The decimal exponent is beyond [`crate::limits::MAX_DECIMAL_EXPONENT`] in magnitude.
    ExponentTooLarge { text: String },
}

impl Display for NumberError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NumberError::Malformed { text, offset } => {
                write!(f, "malformed number `{text}` at byte {offset}")
            }
            NumberError::NotFinite { value } => write!(f, "{value} has no rational value"),
            NumberError::ExponentTooLarge { text } => write!(
                f,
                "the exponent of `{text}` is beyond +-{} (`cauer::limits::MAX_DECIMAL_EXPONENT`)",
                crate::limits::MAX_DECIMAL_EXPONENT
            ),
        }
    }
}

impl std::error::Error for NumberError {}

/// An integer as a [`Rational`].
pub fn rat(n: i64) -> Rational {
    Rational::from_integer(BigInt::from(n))
}

/// The fraction `n/d` as a [`Rational`]; panics only if `d == 0`, which callers rule out.
pub fn ratio(n: i64, d: i64) -> Rational {
    assert!(d != 0, "ratio with zero denominator");
    Rational::new(BigInt::from(n), BigInt::from(d))
}

/// Parses a decimal literal (`12`, `-0.1`, `2.63e18`, `5E-3`, `.5`) to the exact rational it
/// denotes. A leading sign is accepted; white space is not.
///
/// ```
/// use cauer::number::{parse_decimal, rat, ratio, NumberError};
///
/// // 0.1 is exactly 1/10, not the binary double nearest to it.
/// assert_eq!(parse_decimal("0.1").unwrap(), ratio(1, 10));
/// assert_eq!(parse_decimal("-2.5e-3").unwrap(), ratio(-1, 400));
/// assert_eq!(parse_decimal("2.63e18").unwrap(), rat(263) * rat(10).pow(16));
/// // A malformed literal says where it went wrong.
/// assert_eq!(
///     parse_decimal("1.2x"),
///     Err(NumberError::Malformed { text: "1.2x".into(), offset: 3 })
/// );
/// ```
pub fn parse_decimal(text: &str) -> Result<Rational, NumberError> {
    let bad = |offset: usize| NumberError::Malformed {
        text: text.to_string(),
        offset,
    };
    let bytes = text.as_bytes();
    let mut i = 0;
    let mut negative = false;
    if i < bytes.len() && (bytes[i] == b'+' || bytes[i] == b'-') {
        negative = bytes[i] == b'-';
        i += 1;
    }
    let mut digits = String::new();
    let mut frac_digits: i64 = 0;
    let mut seen_digit = false;
    while i < bytes.len() && bytes[i].is_ascii_digit() {
        digits.push(bytes[i] as char);
        seen_digit = true;
        i += 1;
    }
    if i < bytes.len() && bytes[i] == b'.' {
        i += 1;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            digits.push(bytes[i] as char);
            frac_digits += 1;
            seen_digit = true;
            i += 1;
        }
    }
    if !seen_digit {
        return Err(bad(i));
    }
    let mut exponent: i64 = 0;
    if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        i += 1;
        let start = i;
        if i < bytes.len() && (bytes[i] == b'+' || bytes[i] == b'-') {
            i += 1;
        }
        let digits_start = i;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        if i == digits_start {
            return Err(bad(i));
        }
        let too_large = || NumberError::ExponentTooLarge {
            text: text.to_string(),
        };
        exponent = text[start..i].parse::<i64>().map_err(|_| too_large())?;
        if exponent.abs() > crate::limits::MAX_DECIMAL_EXPONENT {
            return Err(too_large());
        }
    }
    if i != bytes.len() {
        return Err(bad(i));
    }
    let mantissa: BigInt = digits.parse().map_err(|_| bad(0))?;
    let mantissa = if negative { -mantissa } else { mantissa };
    let shift = exponent - frac_digits;
    let ten = BigInt::from(10);
    let value = if shift >= 0 {
        Rational::from_integer(mantissa * num_traits::pow(ten, shift as usize))
    } else {
        // `m / 10^k` in lowest terms without a general gcd (the binary gcd of a small numerator
        // and a huge power of ten is quadratic in its bits): only the factors 2 and 5 of `m`
        // can cancel.
        let k = (-shift) as u64;
        let mut m = mantissa;
        let (mut twos, mut fives) = (k, k);
        if m.is_zero() {
            return Ok(<Rational as num_traits::Zero>::zero());
        }
        let tz = m.trailing_zeros().unwrap_or(0).min(twos);
        m >>= tz as usize;
        twos -= tz;
        let five = BigInt::from(5);
        while fives > 0 && (&m % &five).is_zero() {
            m /= &five;
            fives -= 1;
        }
        let den =
            num_traits::pow(BigInt::from(2), twos as usize) * num_traits::pow(five, fives as usize);
        Rational::new_raw(m, den)
    };
    Ok(value)
}

/// The exact rational value of a finite `f64`.
pub fn rational_from_f64(x: f64) -> Result<Rational, NumberError> {
    Rational::from_float(x).ok_or(NumberError::NotFinite { value: x })
}

/// The `f64` nearest to a rational (correctly rounded for values in range).
pub fn rational_to_f64(r: &Rational) -> f64 {
    if let (Some(n), Some(d)) = (r.numer().to_f64(), r.denom().to_f64()) {
        if n.is_finite() && d.is_finite() && n.abs() < 9.0e15 && d < 9.0e15 {
            return n / d;
        }
    }
    // Scale so that the quotient of two big integers keeps 64 significant bits, then divide.
    let n = r.numer();
    let d = r.denom();
    let nbits = n.bits() as i64;
    let dbits = d.bits() as i64;
    let shift = 64 - (nbits - dbits);
    let q = if shift >= 0 {
        (n.abs() << (shift as usize)) / d
    } else {
        (n.abs() >> ((-shift) as usize)) / d
    };
    // Scale in two steps so that neither factor underflows or overflows on its own.
    let half = (-shift / 2) as i32;
    let rest = (-shift) as i32 - half;
    let mag = q.to_f64().unwrap_or(f64::INFINITY) * 2f64.powi(half) * 2f64.powi(rest);
    if n.is_negative() {
        -mag
    } else {
        mag
    }
}

/// Formats a rational compactly: as an integer, a short decimal when exact, or `p/q`.
pub fn format_rational(r: &Rational) -> String {
    if r.is_integer() {
        return r.numer().to_string();
    }
    r.to_string()
}

/// Formats an `f64` with `sig` significant digits in scientific notation when large or small,
/// so that snapshots are stable across platforms.
pub fn format_f64(x: f64, sig: usize) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let exp = x.abs().log10().floor() as i32;
    if (-3..6).contains(&exp) {
        let decimals = (sig as i32 - 1 - exp).max(0) as usize;
        let s = format!("{x:.decimals$}");
        trim_zeros(&s)
    } else {
        let s = format!("{:.*e}", sig.saturating_sub(1), x);
        // Rust prints `1.5e6`; keep that form but trim the mantissa.
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{}", trim_zeros(m), e),
            None => s,
        }
    }
}

/// Formats a rational value for people at 6 significant digits (element values in text, DOT and
/// schematic notes; machine output carries the exact value and the full-precision `f64`).
///
/// ```
/// use cauer::number::{fmt_value, ratio};
///
/// assert_eq!(fmt_value(&ratio(2, 3)), "0.666667");
/// assert_eq!(fmt_value(&ratio(-5, 2)), "-2.5");
/// ```
pub fn fmt_value(v: &Rational) -> String {
    format_f64(rational_to_f64(v), 6)
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        let t = s.trim_end_matches('0').trim_end_matches('.');
        t.to_string()
    } else {
        s.to_string()
    }
}

/// A complex number from a scalar.
pub fn complex<T: Scalar>(x: &T) -> Complex64 {
    Complex64::new(x.to_f64(), 0.0)
}

/// A complex number as text, `a + bj`, with 6 significant digits.
pub fn complex_text(z: num_complex::Complex64) -> String {
    if z.im == 0.0 {
        return format_f64(z.re, 6);
    }
    let sign = if z.im < 0.0 { "-" } else { "+" };
    format!(
        "{} {sign} {}j",
        format_f64(z.re, 6),
        format_f64(z.im.abs(), 6)
    )
}

/// An exact value as a person reads it in a message: the exact rational when it is short (up
/// to 24 characters), otherwise its value to six digits (`1.5e-7`), and beyond the range of `f64`
/// two digits marked as rounded (`~5.0e-801`, `~2.0e400`), computed from the integers' leading
/// digits and lengths, never as `inf` or `0`. Machine output keeps the exact value beside it.
pub fn abbreviate(r: &Rational) -> String {
    let exact = format_rational(r);
    if exact.len() <= 24 {
        return exact;
    }
    let x = rational_to_f64(r);
    if x.is_finite() && x != 0.0 && x.abs() >= f64::MIN_POSITIVE {
        return format_f64(x, 6);
    }
    // |r| = (n / 10^(ln - 17)) / (d / 10^(ld - 17)) * 10^(ln - ld), with the leading 17 digits.
    let n = r.numer().abs().to_string();
    let d = r.denom().to_string();
    let lead = |t: &str| -> f64 { t[..t.len().min(17)].parse::<f64>().unwrap_or(1.0) };
    let scale = |t: &str| -> i64 { t.len().min(17) as i64 - 1 };
    let mut m =
        (lead(&n) / 10f64.powi(scale(&n) as i32)) / (lead(&d) / 10f64.powi(scale(&d) as i32));
    let mut e = (n.len() as i64) - (d.len() as i64);
    while m >= 10.0 {
        m /= 10.0;
        e += 1;
    }
    while m < 1.0 {
        m *= 10.0;
        e -= 1;
    }
    let sign = if r.is_negative() { "-" } else { "" };
    format!("~{sign}{m:.1}e{e}")
}

/// A value in a message as six significant digits (`-2.6e-14`), like [`format_f64`], but
/// abbreviated from the exact integers when it is beyond the range of `f64` (`~-5.0e-801`),
/// never `0` or `inf`.
pub fn abbreviate_f64_or_exact(r: &Rational) -> String {
    let x = rational_to_f64(r);
    if (x == 0.0 && !Zero::is_zero(r))
        || !x.is_finite()
        || (x != 0.0 && x.abs() < f64::MIN_POSITIVE)
    {
        return abbreviate(r);
    }
    format_f64(x, 6)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_literals_are_exact() {
        assert_eq!(parse_decimal("0.1").unwrap(), ratio(1, 10));
        assert_eq!(parse_decimal("-2.5e-3").unwrap(), ratio(-1, 400));
        assert_eq!(parse_decimal(".5").unwrap(), ratio(1, 2));
        assert_eq!(parse_decimal("12").unwrap(), rat(12));
        let big = parse_decimal("2.63e18").unwrap();
        assert_eq!(big, rat(2_630_000_000_000_000_000i64 / 10) * rat(10));
        assert!(parse_decimal("1e").is_err());
        assert!(parse_decimal("abc").is_err());
        assert!(parse_decimal("1.2.3").is_err());
    }

    #[test]
    fn floats_convert_exactly() {
        let r = rational_from_f64(0.1).unwrap();
        assert_ne!(r, ratio(1, 10));
        assert_eq!(rational_to_f64(&r), 0.1);
        assert!(rational_from_f64(f64::NAN).is_err());
        for x in [1e300, -3.25, 1e-300, 123456.789] {
            assert_eq!(rational_to_f64(&rational_from_f64(x).unwrap()), x);
        }
    }

    #[test]
    fn float_formatting_is_stable() {
        assert_eq!(format_f64(170200.0, 4), "170200");
        assert_eq!(format_f64(1.702e6, 4), "1.702e6");
        assert_eq!(format_f64(0.7527, 4), "0.7527");
        assert_eq!(format_f64(-3.0, 4), "-3");
    }

    #[test]
    fn abbreviate_keeps_short_values_and_rounds_huge_ones() {
        assert_eq!(abbreviate(&ratio(-3, 5)), "-3/5");
        let big = parse_decimal("2e400").unwrap();
        assert_eq!(abbreviate(&big), "~2.0e400");
        let tiny = parse_decimal("-5e-801").unwrap();
        assert_eq!(abbreviate(&tiny), "~-5.0e-801");
        let mid = Rational::new(BigInt::from(10).pow(30) + 1u32, BigInt::from(3));
        assert_eq!(abbreviate(&mid), "3.33333e29");
    }
}
