//! Rational functions $F(s) = N(s)/D(s)$.
//!
//! Normal form: the denominator is monic; exact functions are in lowest terms (the GCD of
//! numerator and denominator is cancelled exactly), so two exact functions are equal exactly when
//! their coefficients are. Floating-point functions are only made monic: cancelling an
//! approximate common factor is a modelling decision, left to [`RationalFunction::cancel_approx`].

use super::{roots, Poly, PolyError};
use crate::number::{Rational, Scalar};
use num_complex::Complex64;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The value of a function at `s = 0` or `s = inf`.
#[derive(Clone, Debug, PartialEq)]
pub enum Limit<T> {
    /// A finite value.
    Finite(T),
    /// A pole there.
    Infinite,
}

/// A rational function of `s` in normal form.
#[derive(Clone, Debug, PartialEq)]
pub struct RationalFunction<T: Scalar> {
    num: Poly<T>,
    den: Poly<T>,
}

impl<T: Scalar> RationalFunction<T> {
    /// `num/den` in normal form; a zero denominator is an error.
    ///
    /// The normal form is in lowest terms with a monic denominator, so equal functions compare
    /// equal:
    ///
    /// ```
    /// use cauer::number::{rat, ratio};
    /// use cauer::poly::{Poly, PolyError, RationalFunction};
    ///
    /// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    /// // (2 s^2 - 2) / (4 s + 4) = (s - 1) / 2.
    /// let f = RationalFunction::new(p(&[2, 0, -2]), p(&[4, 4])).unwrap();
    /// assert_eq!(f, RationalFunction::new(p(&[1, -1]), p(&[2])).unwrap());
    /// assert_eq!(f.den(), &Poly::one());
    /// assert_eq!(f.num().ascending(), &[ratio(-1, 2), ratio(1, 2)]);
    /// // At s = j: (j - 1) / 2.
    /// let v = f.eval_jw(1.0);
    /// assert_eq!((v.re, v.im), (-0.5, 0.5));
    /// assert_eq!(RationalFunction::new(p(&[1]), Poly::zero()), Err(PolyError::ZeroDenominator));
    /// ```
    pub fn new(num: Poly<T>, den: Poly<T>) -> Result<Self, PolyError> {
        if den.is_zero() {
            return Err(PolyError::ZeroDenominator);
        }
        Ok(Self::normalized(num, den))
    }

    fn normalized(num: Poly<T>, den: Poly<T>) -> Self {
        if num.is_zero() {
            return RationalFunction {
                num,
                den: Poly::one(),
            };
        }
        // A constant numerator or denominator has no common factor with the other side: no gcd
        // (the common case of polynomials, `p/1`, in long sums and products).
        let (num, den) = if T::EXACT && num.degree_or_zero() > 0 && den.degree_or_zero() > 0 {
            let g = num.gcd(&den);
            if g.degree_or_zero() > 0 {
                (
                    num.div_rem(&g).expect("gcd is non-zero").0,
                    den.div_rem(&g).expect("gcd is non-zero").0,
                )
            } else {
                (num, den)
            }
        } else {
            (num, den)
        };
        let lead = den.leading();
        if lead == T::one() {
            return RationalFunction { num, den };
        }
        RationalFunction {
            num: num.scale(&(T::one() / lead.clone())),
            den: den.monic(),
        }
    }

    /// The polynomial `p` as `p/1`.
    pub fn from_poly(p: Poly<T>) -> Self {
        RationalFunction {
            num: p,
            den: Poly::one(),
        }
    }

    /// A constant function.
    pub fn constant(c: T) -> Self {
        Self::from_poly(Poly::constant(c))
    }

    /// The identity function `s`.
    pub fn s() -> Self {
        Self::from_poly(Poly::s())
    }

    /// The zero function.
    pub fn zero() -> Self {
        Self::from_poly(Poly::zero())
    }

    /// The constant function 1.
    pub fn one() -> Self {
        Self::from_poly(Poly::one())
    }

    /// The numerator.
    pub fn num(&self) -> &Poly<T> {
        &self.num
    }

    /// The (monic) denominator.
    pub fn den(&self) -> &Poly<T> {
        &self.den
    }

    /// Whether the function is identically zero.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// Whether the function is a polynomial (denominator 1).
    pub fn is_polynomial(&self) -> bool {
        self.den.degree() == Some(0)
    }

    /// Evaluates at a complex point.
    pub fn eval_complex(&self, z: Complex64) -> Complex64 {
        self.num.eval_complex(z) / self.den.eval_complex(z)
    }

    /// Evaluates on the imaginary axis, `F(j w)`.
    pub fn eval_jw(&self, w: f64) -> Complex64 {
        self.eval_complex(Complex64::new(0.0, w))
    }

    /// `deg D - deg N` (so a proper function has a non-negative relative degree). The zero
    /// function has relative degree `i64::MAX`.
    pub fn relative_degree(&self) -> i64 {
        match self.num.degree() {
            None => i64::MAX,
            Some(n) => self.den.degree_or_zero() as i64 - n as i64,
        }
    }

    /// Whether `deg N <= deg D`.
    pub fn is_proper(&self) -> bool {
        self.relative_degree() >= 0
    }

    /// Whether `deg N < deg D`.
    pub fn is_strictly_proper(&self) -> bool {
        self.relative_degree() > 0
    }

    /// The value at `s = 0`.
    pub fn at_zero(&self) -> Limit<T> {
        let zn = self.num.trailing_zeros();
        let zd = self.den.trailing_zeros();
        if self.num.is_zero() || zn > zd {
            Limit::Finite(T::zero())
        } else if zn < zd {
            Limit::Infinite
        } else {
            Limit::Finite(self.num.coeff(zn) / self.den.coeff(zd))
        }
    }

    /// The value at `s = inf`.
    pub fn at_infinity(&self) -> Limit<T> {
        match self.relative_degree() {
            d if d > 0 => Limit::Finite(T::zero()),
            0 => Limit::Finite(self.num.leading() / self.den.leading()),
            _ => Limit::Infinite,
        }
    }

    /// The poles (roots of the denominator), numerically.
    pub fn poles(&self) -> Vec<Complex64> {
        roots(&self.den.map_f64())
    }

    /// The finite zeros (roots of the numerator), numerically.
    pub fn zeros(&self) -> Vec<Complex64> {
        roots(&self.num.map_f64())
    }

    /// `1/F`; an error for the zero function.
    pub fn inv(&self) -> Result<Self, PolyError> {
        Self::new(self.den.clone(), self.num.clone())
    }

    /// `F^n` for any integer `n`.
    pub fn pow(&self, n: i32) -> Result<Self, PolyError> {
        if n < 0 {
            if self.is_zero() {
                return Err(PolyError::ZeroToNegativePower);
            }
            return self.inv()?.pow(-n);
        }
        let n = n as u32;
        if T::EXACT {
            // In lowest terms with a monic denominator already, so are the powers: no gcd.
            return Ok(RationalFunction {
                num: self.num.pow(n),
                den: self.den.pow(n),
            });
        }
        Ok(Self::normalized(self.num.pow(n), self.den.pow(n)))
    }

    /// `F / G`, an error when `G` is identically zero.
    pub fn checked_div(&self, g: &Self) -> Result<Self, PolyError> {
        if g.is_zero() {
            return Err(PolyError::DivisionByZero);
        }
        Ok(Self::normalized(&self.num * &g.den, &self.den * &g.num))
    }

    /// Multiplies by a scalar.
    pub fn scale(&self, c: &T) -> Self {
        Self::normalized(self.num.scale(c), self.den.clone())
    }

    /// The same function with `f64` coefficients.
    pub fn map_f64(&self) -> RationalFunction<f64> {
        RationalFunction::normalized(self.num.map_f64(), self.den.map_f64())
    }

    /// Substitutes `s -> -s`.
    pub fn reflect(&self) -> Self {
        Self::normalized(self.num.reflect(), self.den.reflect())
    }

    /// The polynomial part and the strictly proper remainder: `F = P + R/D`.
    pub fn polynomial_part(&self) -> (Poly<T>, Self) {
        let (q, r) = self
            .num
            .div_rem(&self.den)
            .expect("denominator is non-zero");
        (q, Self::normalized(r, self.den.clone()))
    }

    /// The derivative `dF/ds`.
    pub fn derivative(&self) -> Self {
        let n = &(&self.num.derivative() * &self.den) - &(&self.num * &self.den.derivative());
        Self::normalized(n, &self.den * &self.den)
    }
}

impl RationalFunction<f64> {
    /// Cancels numerator and denominator roots closer than `tol` (relative) to each other, a
    /// numerical simplification for floating-point input.
    pub fn cancel_approx(&self, tol: f64) -> Self {
        let g = self.num.gcd(&self.den);
        if g.degree_or_zero() == 0 {
            return self.clone();
        }
        let (n, rn) = self.num.div_rem(&g).expect("gcd non-zero");
        let (d, rd) = self.den.div_rem(&g).expect("gcd non-zero");
        if rn.norm_inf() > tol * self.num.norm_inf() || rd.norm_inf() > tol * self.den.norm_inf() {
            return self.clone();
        }
        RationalFunction::normalized(n, d)
    }
}

/// Why [`RationalFunction::value_on_axis`] has no finite value to give.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AxisValueError {
    /// The frequency is NaN or infinite.
    NotFinite {
        /// The frequency as given, as text (`NaN`, `inf`).
        w: String,
    },
    /// `s = jw` is a pole.
    Pole {
        /// The frequency, rad/s.
        w: String,
    },
    /// The value is finite but beyond the range of `f64`.
    Overflow {
        /// The frequency, rad/s.
        w: String,
    },
}

impl fmt::Display for AxisValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AxisValueError::NotFinite { w } => {
                write!(f, "the frequency {w} is not a finite number")
            }
            AxisValueError::Pole { w } => {
                write!(f, "s = j{w} is a pole: the value there is infinite")
            }
            AxisValueError::Overflow { w } => write!(
                f,
                "the value at s = j{w} is beyond the range of double precision (above 1.8e308)"
            ),
        }
    }
}

impl std::error::Error for AxisValueError {}

/// The real and imaginary parts of `p(jw)`, exactly: `p(jw) = p_e(w^2) + j w p_o(w^2)` with
/// `p_e(x) = sum p_{2k} (-x)^k` and `p_o(x) = sum p_{2k+1} (-x)^k`.
fn axis_parts_exact(p: &Poly<Rational>, w: &Rational) -> (Rational, Rational) {
    let x = -(w * w);
    let c = p.ascending();
    let horner = |v: Vec<&Rational>| {
        v.into_iter()
            .rev()
            .fold(Rational::zero(), |acc, ck| acc * &x + ck)
    };
    let even = horner(c.iter().step_by(2).collect());
    let odd = horner(c.iter().skip(1).step_by(2).collect());
    (even, w * odd)
}

/// The roots of `p` with multiplicities, from its exact square-free decomposition.
fn roots_with_multiplicity(p: &Poly<Rational>) -> Vec<(Complex64, usize)> {
    let mut out = Vec::new();
    for (f, k) in p.square_free() {
        for z in roots(&f.map_f64()) {
            out.push((z, k));
        }
    }
    out.sort_by(|a, b| {
        (a.0.re, a.0.im)
            .partial_cmp(&(b.0.re, b.0.im))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    out
}

impl RationalFunction<Rational> {
    /// `F(jw)` computed exactly at the rational value of `w` and rounded once to `f64` per part,
    /// so it is correct to the last bit whatever the size of `w` (`1e200` included) or of the
    /// coefficients. A pole on the axis, a non-finite `w` and a value beyond `f64` are errors:
    /// no non-finite number is ever returned.
    pub fn value_on_axis(&self, w: f64) -> Result<Complex64, AxisValueError> {
        let text = crate::number::format_f64(w, 17);
        let wr = crate::number::rational_from_f64(w)
            .map_err(|_| AxisValueError::NotFinite { w: format!("{w}") })?;
        let (a, b) = axis_parts_exact(&self.num, &wr);
        let (c, d) = axis_parts_exact(&self.den, &wr);
        let m = &c * &c + &d * &d;
        if m.is_zero() {
            return Err(AxisValueError::Pole { w: text });
        }
        let re = (&a * &c + &b * &d) / &m;
        let im = (&b * &c - &a * &d) / &m;
        let z = Complex64::new(re.to_f64(), im.to_f64());
        if !(z.re.is_finite() && z.im.is_finite() && z.norm().is_finite()) {
            return Err(AxisValueError::Overflow { w: text });
        }
        Ok(z)
    }

    /// The distinct poles with their multiplicities: the denominator is decomposed square-free
    /// exactly (`D = prod f_i^i`, [`Poly::square_free`]) and only the simple roots of each `f_i`
    /// are computed numerically, so a multiple pole comes out as one accurate value (`(s+1)^20`
    /// has the pole `-1` of multiplicity 20, not twenty scattered roots).
    pub fn poles_with_multiplicity(&self) -> Vec<(Complex64, usize)> {
        roots_with_multiplicity(&self.den)
    }

    /// The distinct finite zeros with their multiplicities (see
    /// [`RationalFunction::poles_with_multiplicity`]).
    pub fn zeros_with_multiplicity(&self) -> Vec<(Complex64, usize)> {
        roots_with_multiplicity(&self.num)
    }

    /// The exact function with the value of each `f64` coefficient.
    pub fn from_f64_exact(f: &RationalFunction<f64>) -> Result<Self, crate::number::NumberError> {
        let n = Poly::from_f64_exact(f.num())?;
        let d = Poly::from_f64_exact(f.den())?;
        Ok(Self::normalized(n, d))
    }
}

impl<T: Scalar> Add for &RationalFunction<T> {
    type Output = RationalFunction<T>;
    fn add(self, g: &RationalFunction<T>) -> RationalFunction<T> {
        if self.den == g.den {
            return RationalFunction::normalized(&self.num + &g.num, self.den.clone());
        }
        RationalFunction::normalized(
            &(&self.num * &g.den) + &(&g.num * &self.den),
            &self.den * &g.den,
        )
    }
}

impl<T: Scalar> Sub for &RationalFunction<T> {
    type Output = RationalFunction<T>;
    fn sub(self, g: &RationalFunction<T>) -> RationalFunction<T> {
        self + &(-g)
    }
}

impl<T: Scalar> Mul for &RationalFunction<T> {
    type Output = RationalFunction<T>;
    fn mul(self, g: &RationalFunction<T>) -> RationalFunction<T> {
        RationalFunction::normalized(&self.num * &g.num, &self.den * &g.den)
    }
}

impl<T: Scalar> Div for &RationalFunction<T> {
    type Output = RationalFunction<T>;
    /// Panics when `g` is identically zero; use [`RationalFunction::checked_div`] on user data.
    fn div(self, g: &RationalFunction<T>) -> RationalFunction<T> {
        self.checked_div(g).expect("division by the zero function")
    }
}

impl<T: Scalar> Neg for &RationalFunction<T> {
    type Output = RationalFunction<T>;
    fn neg(self) -> RationalFunction<T> {
        RationalFunction {
            num: -&self.num,
            den: self.den.clone(),
        }
    }
}

macro_rules! forward_owned {
    ($tr:ident, $m:ident) => {
        impl<T: Scalar> $tr for RationalFunction<T> {
            type Output = RationalFunction<T>;
            fn $m(self, rhs: RationalFunction<T>) -> RationalFunction<T> {
                (&self).$m(&rhs)
            }
        }
    };
}
forward_owned!(Add, add);
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);
forward_owned!(Div, div);

impl<T: Scalar> Neg for RationalFunction<T> {
    type Output = RationalFunction<T>;
    fn neg(self) -> RationalFunction<T> {
        -&self
    }
}

impl<T: Scalar> fmt::Display for RationalFunction<T> {
    /// Prints `(N)/(D)`, or just `N` for a polynomial.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_polynomial() {
            write!(f, "{}", self.num)
        } else {
            write!(f, "({})/({})", self.num, self.den)
        }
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

    fn rf(n: &[i64], d: &[i64]) -> RationalFunction<Rational> {
        RationalFunction::new(p(n), p(d)).unwrap()
    }

    #[test]
    fn lowest_terms_and_monic() {
        // (2s^2 - 2)/(4s + 4) = (s - 1)/2
        let f = rf(&[2, 0, -2], &[4, 4]);
        assert_eq!(f.num().descending(), vec![ratio(1, 2), ratio(-1, 2)]);
        assert_eq!(f.den().descending(), vec![rat(1)]);
        assert!(f.is_polynomial());
        assert!(RationalFunction::new(p(&[1]), Poly::zero()).is_err());
    }

    #[test]
    fn limits_and_degrees() {
        let z = rf(&[1, 0, 1], &[1, 0]); // (s^2+1)/s: LC
        assert_eq!(z.at_zero(), Limit::Infinite);
        assert_eq!(z.at_infinity(), Limit::Infinite);
        assert_eq!(z.relative_degree(), -1);
        assert!(!z.is_proper());
        let y = z.inv().unwrap();
        assert_eq!(y.at_zero(), Limit::Finite(rat(0)));
        assert!(y.is_strictly_proper());
        let c = rf(&[3, 1], &[1, 2]);
        assert_eq!(c.at_zero(), Limit::Finite(ratio(1, 2)));
        assert_eq!(c.at_infinity(), Limit::Finite(rat(3)));
    }

    #[test]
    fn evaluation_and_poles() {
        let f = rf(&[1], &[1, 3, 2]);
        let v = f.eval_jw(1.0);
        let expect = Complex64::new(1.0, 0.0) / Complex64::new(1.0, 3.0);
        assert!((v - expect).norm() < 1e-15);
        let mut poles: Vec<f64> = f.poles().iter().map(|z| z.re).collect();
        poles.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert!((poles[0] + 2.0).abs() < 1e-12 && (poles[1] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn exact_cancellation_of_the_flagship_kind() {
        // Zp (1/BR - 1) with a factor s cancelling exactly.
        let zp = rf(&[2, 1, 3], &[1, 0]);
        let k = rf(&[1, 0], &[1, 5]);
        let prod = &zp * &k;
        assert_eq!(prod.den().descending(), vec![rat(1), rat(5)]);
    }

    fn arb_rf() -> impl Strategy<Value = RationalFunction<Rational>> {
        let poly = proptest::collection::vec(-9i64..9, 1..4);
        (poly.clone(), poly).prop_filter_map("zero denominator", |(n, d)| {
            RationalFunction::new(p(&n), p(&d)).ok()
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn field_laws(a in arb_rf(), b in arb_rf(), c in arb_rf()) {
            prop_assert_eq!(&a + &b, &b + &a);
            prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
            prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
            if !b.is_zero() {
                prop_assert_eq!(&(&a / &b) * &b, a.clone());
            }
        }
    }
}

/// A rational function prepared for fast evaluation on the imaginary axis.
///
/// On `s = jw` a real polynomial splits as $p(j\omega) = E(-\omega^2) + j\omega\\, O(-\omega^2)$,
/// where `E` and `O` hold the even and odd coefficients; each is a Horner evaluation in the real
/// variable $x = -\omega^2$, so a point costs about `deg N + deg D` real multiply-adds and one
/// complex division.
#[derive(Clone, Debug)]
pub struct FrequencyResponse {
    num_even: Vec<f64>,
    num_odd: Vec<f64>,
    den_even: Vec<f64>,
    den_odd: Vec<f64>,
}

fn split_parity(ascending: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let even = ascending.iter().step_by(2).copied().collect();
    let odd = ascending.iter().skip(1).step_by(2).copied().collect();
    (even, odd)
}

#[inline]
fn horner_real(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
}

/// The block size of [`FrequencyResponse::eval_into`].
const LANES: usize = 8;

/// Horner's rule for one polynomial at [`LANES`] points at once.
#[inline(always)]
fn horner_lanes(c: &[f64], x: &[f64; LANES]) -> [f64; LANES] {
    let mut acc = [0.0; LANES];
    for &k in c.iter().rev() {
        for l in 0..LANES {
            acc[l] = acc[l] * x[l] + k;
        }
    }
    acc
}

impl FrequencyResponse {
    /// Prepares `f` (coefficients rounded to `f64`).
    pub fn new<T: Scalar>(f: &RationalFunction<T>) -> Self {
        let (num_even, num_odd) = split_parity(&f.num().ascending_f64());
        let (den_even, den_odd) = split_parity(&f.den().ascending_f64());
        FrequencyResponse {
            num_even,
            num_odd,
            den_even,
            den_odd,
        }
    }

    /// `F(j w)`.
    #[inline]
    pub fn at(&self, w: f64) -> Complex64 {
        let x = -w * w;
        let n = Complex64::new(
            horner_real(&self.num_even, x),
            w * horner_real(&self.num_odd, x),
        );
        let d = Complex64::new(
            horner_real(&self.den_even, x),
            w * horner_real(&self.den_odd, x),
        );
        n / d
    }

    /// `F(j w)` at every frequency of `ws`, written into `out` (which must be as long).
    ///
    /// Points are taken in blocks of `LANES` (eight): the four Horner recurrences of a block run in
    /// lockstep over independent lanes, which the compiler turns into SIMD instructions, and the
    /// complex quotient is formed as `N conj(D) / |D|^2` with one real division a lane. The
    /// arithmetic is the same as [`FrequencyResponse::at`] except for that quotient, which can
    /// overflow only where `|D|^2` does (beyond about `1e154`); the last partial block goes
    /// through [`FrequencyResponse::at`].
    pub fn eval_into(&self, ws: &[f64], out: &mut [Complex64]) {
        let mut w_blocks = ws.chunks_exact(LANES);
        let mut o_blocks = out.chunks_exact_mut(LANES);
        for (wb, ob) in (&mut w_blocks).zip(&mut o_blocks) {
            let w: [f64; LANES] = wb.try_into().expect("a full block");
            let mut x = [0.0; LANES];
            for l in 0..LANES {
                x[l] = -w[l] * w[l];
            }
            let ne = horner_lanes(&self.num_even, &x);
            let no = horner_lanes(&self.num_odd, &x);
            let de = horner_lanes(&self.den_even, &x);
            let dodd = horner_lanes(&self.den_odd, &x);
            for l in 0..LANES {
                // N = a + j b, D = c + j d.
                let (a, b) = (ne[l], w[l] * no[l]);
                let (c, d) = (de[l], w[l] * dodd[l]);
                let inv = 1.0 / (c * c + d * d);
                ob[l] = Complex64::new((a * c + b * d) * inv, (b * c - a * d) * inv);
            }
        }
        for (o, &w) in o_blocks
            .into_remainder()
            .iter_mut()
            .zip(w_blocks.remainder())
        {
            *o = self.at(w);
        }
    }

    /// `F(j w)` at every frequency of `ws`.
    pub fn eval(&self, ws: &[f64]) -> Vec<Complex64> {
        let mut out = vec![Complex64::new(0.0, 0.0); ws.len()];
        self.eval_into(ws, &mut out);
        out
    }
}

/// `n` frequencies spaced logarithmically from `lo` to `hi` (both included).
pub fn logspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if n < 2 {
        return vec![lo];
    }
    let (a, b) = (lo.log10(), hi.log10());
    (0..n)
        .map(|k| 10f64.powf(a + (b - a) * k as f64 / (n - 1) as f64))
        .collect()
}

#[cfg(test)]
mod frequency_tests {
    use super::*;

    #[test]
    fn fast_response_matches_horner() {
        let f = RationalFunction::new(
            Poly::from_descending(vec![1.0, 2.0, 3.0, 4.0, 5.0]),
            Poly::from_descending(vec![1.0, 0.5, 0.25, 0.125]),
        )
        .unwrap();
        let fr = FrequencyResponse::new(&f);
        for w in logspace(1e-2, 1e2, 17) {
            let a = fr.at(w);
            let b = f.eval_jw(w);
            assert!((a - b).norm() <= 1e-12 * b.norm().max(1.0), "{a} vs {b}");
        }
    }

    #[test]
    fn block_evaluation_matches_single_points() {
        // 8 * 3 + 5 points: full blocks and a remainder.
        let f = RationalFunction::new(
            Poly::from_descending(vec![2.0, -1.0, 3.0, 4.0, 5.0, 0.5]),
            Poly::from_descending(vec![1.0, 0.5, 0.25, 0.125, 3.0, 1.0, 2.0]),
        )
        .unwrap();
        let fr = FrequencyResponse::new(&f);
        let ws = logspace(1e-3, 1e3, 29);
        let block = fr.eval(&ws);
        assert_eq!(block.len(), ws.len());
        for (&w, z) in ws.iter().zip(&block) {
            let b = f.eval_jw(w);
            assert!((z - b).norm() <= 1e-12 * b.norm(), "at {w}: {z} vs {b}");
        }
    }
}
