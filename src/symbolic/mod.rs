//! Symbolic algebra for derivations: rational functions in `s` and named parameters.
//!
//! A [`SymRational`] is a quotient `num / den` of two [`MultiPoly`] polynomials with exact
//! [`Rational`] coefficients in named variables. The Laplace variable is
//! the variable named [`S`] (`"s"`); every other name is a parameter (`Js`, `B1`, `K`, `Za`).
//! Values are kept in lowest terms: after each operation the common monomial factor and the
//! polynomial gcd of numerator and denominator (recursive primitive-PRS gcd, see [`mpoly`]) are
//! cancelled, and the denominator is scaled to leading coefficient 1 in the lexicographic order.
//!
//! Beyond the field operations this module provides
//! - substitution of a number or an expression for a variable ([`SymRational::substitute`]);
//! - limits in one parameter, `K -> inf` and `K -> 0` ([`SymRational::limit`]): for
//!   `f = (a_n K^n + ... ) / (b_m K^m + ...)` the limit at infinity is `a_n / b_m` when `n = m`,
//!   `0` when `n < m`, and diverges when `n > m`; at zero the lowest powers decide the same way.
//!   This is how eq. 41 of the report becomes eq. 42 with the shaft stiffness `K -> inf`;
//! - conversion to a univariate rational function in `s` once every parameter is a number
//!   ([`SymRational::to_univariate`]);
//! - printing as plain text and LaTeX, collected by powers of `s` ([`print`](mod@print));
//! - evaluation of the `.bg` language's expression tree ([`expr`]).
//!
//! # References
//! - K. O. Geddes, S. R. Czapor, G. Labahn, *Algorithms for Computer Algebra*, Kluwer 1992.
//! - The report, appendix C.2, eq. 41-42 (the limit `K -> inf`).

pub mod expr;
pub mod mpoly;
pub mod print;

pub use expr::{eval_expr, eval_in_s, Env, EvalError, EvalErrorKind};
pub use mpoly::{Monomial, MultiPoly};

use crate::number::Rational;
use num_traits::{One, Zero};
use std::collections::BTreeMap;
use std::fmt;

/// The name of the Laplace variable.
pub const S: &str = "s";

/// Errors of the symbolic algebra.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SymbolicError {
    /// Division by an expression that is identically zero.
    DivisionByZero,
    /// A limit in `var` does not exist as a finite expression.
    Diverges { var: String, to: LimitPoint },
    /// A conversion to a univariate function found parameters that are not numbers.
    NotNumeric { names: Vec<String> },
}

impl fmt::Display for SymbolicError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SymbolicError::DivisionByZero => write!(f, "division by an expression equal to zero"),
            SymbolicError::Diverges { var, to } => {
                write!(f, "the limit {var} -> {to} diverges")
            }
            SymbolicError::NotNumeric { names } => {
                write!(
                    f,
                    "parameters without a numeric value: {}",
                    names.join(", ")
                )
            }
        }
    }
}

impl std::error::Error for SymbolicError {}

/// Where a parameter is sent by [`SymRational::limit`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitPoint {
    /// `var -> 0`.
    Zero,
    /// `var -> inf`.
    Infinity,
}

impl fmt::Display for LimitPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LimitPoint::Zero => write!(f, "0"),
            LimitPoint::Infinity => write!(f, "inf"),
        }
    }
}

/// A rational function `num / den` of named variables, in lowest terms.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SymRational {
    num: MultiPoly,
    den: MultiPoly,
}

impl Default for SymRational {
    fn default() -> Self {
        SymRational::zero()
    }
}

impl SymRational {
    /// The zero function.
    pub fn zero() -> Self {
        SymRational {
            num: MultiPoly::zero(),
            den: MultiPoly::one(),
        }
    }

    /// The constant `1`.
    pub fn one() -> Self {
        SymRational::constant(Rational::one())
    }

    /// A rational constant.
    pub fn constant(c: Rational) -> Self {
        SymRational::from_poly(MultiPoly::constant(c))
    }

    /// An integer constant.
    pub fn int(n: i64) -> Self {
        SymRational::constant(crate::number::rat(n))
    }

    /// The variable `name`.
    pub fn var(name: &str) -> Self {
        SymRational::from_poly(MultiPoly::var(name))
    }

    /// The Laplace variable `s`.
    pub fn s() -> Self {
        SymRational::var(S)
    }

    /// A polynomial as a rational function.
    pub fn from_poly(p: MultiPoly) -> Self {
        SymRational {
            num: p,
            den: MultiPoly::one(),
        }
    }

    /// The quotient of two polynomials, reduced; fails when `den` is zero.
    pub fn new(num: MultiPoly, den: MultiPoly) -> Result<Self, SymbolicError> {
        if den.is_zero() {
            return Err(SymbolicError::DivisionByZero);
        }
        Ok(SymRational::reduce(num, den))
    }

    fn reduce(num: MultiPoly, den: MultiPoly) -> Self {
        if num.is_zero() {
            return SymRational::zero();
        }
        let (num, den) = if den.as_constant().is_some() {
            (num, den)
        } else {
            let g = num.gcd(&den);
            if g.is_one() {
                (num, den)
            } else {
                (
                    num.exact_div(&g).unwrap_or(num.clone()),
                    den.exact_div(&g).unwrap_or(den.clone()),
                )
            }
        };
        let lc = den.leading_coefficient();
        if lc.is_one() {
            return SymRational { num, den };
        }
        let inv = Rational::one() / lc;
        SymRational {
            num: num.scale(&inv),
            den: den.scale(&inv),
        }
    }

    /// The numerator.
    pub fn num(&self) -> &MultiPoly {
        &self.num
    }

    /// The denominator (leading coefficient 1).
    pub fn den(&self) -> &MultiPoly {
        &self.den
    }

    /// Whether the function is identically zero.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// Whether the function is the constant 1.
    pub fn is_one(&self) -> bool {
        self.num.is_one() && self.den.is_one()
    }

    /// The value when the function is a constant.
    pub fn as_constant(&self) -> Option<Rational> {
        let n = self.num.as_constant()?;
        let d = self.den.as_constant()?;
        Some(n / d)
    }

    /// The variables that occur in numerator or denominator.
    pub fn variables(&self) -> std::collections::BTreeSet<String> {
        let mut v = self.num.variables();
        v.extend(self.den.variables());
        v
    }

    /// The sum.
    pub fn add(&self, other: &SymRational) -> SymRational {
        if self.is_zero() {
            return other.clone();
        }
        if other.is_zero() {
            return self.clone();
        }
        if self.den == other.den {
            return SymRational::reduce(self.num.add(&other.num), self.den.clone());
        }
        // Use the least common multiple of the denominators when one divides the other.
        if let Some(q) = self.den.exact_div(&other.den) {
            return SymRational::reduce(self.num.add(&other.num.mul(&q)), self.den.clone());
        }
        if let Some(q) = other.den.exact_div(&self.den) {
            return SymRational::reduce(self.num.mul(&q).add(&other.num), other.den.clone());
        }
        SymRational::reduce(
            self.num.mul(&other.den).add(&other.num.mul(&self.den)),
            self.den.mul(&other.den),
        )
    }

    /// The difference.
    pub fn sub(&self, other: &SymRational) -> SymRational {
        self.add(&other.neg())
    }

    /// The negation.
    pub fn neg(&self) -> SymRational {
        SymRational {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }

    /// The product.
    pub fn mul(&self, other: &SymRational) -> SymRational {
        if self.is_zero() || other.is_zero() {
            return SymRational::zero();
        }
        if self.is_one() {
            return other.clone();
        }
        if other.is_one() {
            return self.clone();
        }
        SymRational::reduce(self.num.mul(&other.num), self.den.mul(&other.den))
    }

    /// The product with a rational scalar.
    pub fn scale(&self, c: &Rational) -> SymRational {
        if c.is_zero() {
            return SymRational::zero();
        }
        SymRational {
            num: self.num.scale(c),
            den: self.den.clone(),
        }
    }

    /// The reciprocal; fails for zero.
    pub fn inv(&self) -> Result<SymRational, SymbolicError> {
        SymRational::new(self.den.clone(), self.num.clone())
    }

    /// The quotient; fails when `other` is zero.
    pub fn div(&self, other: &SymRational) -> Result<SymRational, SymbolicError> {
        Ok(self.mul(&other.inv()?))
    }

    /// An integer power; negative powers of zero fail.
    pub fn pow(&self, n: i64) -> Result<SymRational, SymbolicError> {
        let e = n.unsigned_abs().min(u32::MAX as u64) as u32;
        let p = SymRational::reduce(self.num.pow(e), self.den.pow(e));
        if n >= 0 {
            Ok(p)
        } else {
            p.inv()
        }
    }

    /// Substitutes an expression for the variable `name`.
    pub fn substitute(
        &self,
        name: &str,
        value: &SymRational,
    ) -> Result<SymRational, SymbolicError> {
        if !self.variables().contains(name) {
            return Ok(self.clone());
        }
        let n = subst_poly(&self.num, name, value);
        let d = subst_poly(&self.den, name, value);
        n.div(&d)
    }

    /// Substitutes a number for the variable `name`.
    pub fn substitute_value(
        &self,
        name: &str,
        value: &Rational,
    ) -> Result<SymRational, SymbolicError> {
        self.substitute(name, &SymRational::constant(value.clone()))
    }

    /// Substitutes every variable named in `values` by its expression.
    pub fn substitute_all(
        &self,
        values: &BTreeMap<String, SymRational>,
    ) -> Result<SymRational, SymbolicError> {
        let mut out = self.clone();
        for (name, v) in values {
            out = out.substitute(name, v)?;
        }
        Ok(out)
    }

    /// The limit as `var` goes to zero or infinity, the other variables held fixed.
    ///
    /// A spring `K` in series with an inerter `J`, `Z = K J s / (J s^2 + K)`, becomes the inerter
    /// alone as the spring stiffens (`K -> inf`, the report's rigid shaft) and vanishes as it
    /// softens:
    ///
    /// ```
    /// use cauer::symbolic::{LimitPoint, SymRational};
    ///
    /// let (k, j, s) = (SymRational::var("K"), SymRational::var("J"), SymRational::s());
    /// let z = k.mul(&j).mul(&s).div(&j.mul(&s).mul(&s).add(&k)).unwrap();
    /// assert_eq!(z.limit("K", LimitPoint::Infinity).unwrap(), j.mul(&s));
    /// assert!(z.limit("K", LimitPoint::Zero).unwrap().is_zero());
    /// // A limit that does not exist is an error, not a guess.
    /// assert!(k.limit("K", LimitPoint::Infinity).is_err());
    /// ```
    pub fn limit(&self, var: &str, to: LimitPoint) -> Result<SymRational, SymbolicError> {
        if self.is_zero() {
            return Ok(SymRational::zero());
        }
        let (dn, dd, cn, cd) = match to {
            LimitPoint::Infinity => {
                let dn = self.num.degree_in(var).unwrap_or(0);
                let dd = self.den.degree_in(var).unwrap_or(0);
                (
                    dn,
                    dd,
                    self.num.coeff_in(var, dn),
                    self.den.coeff_in(var, dd),
                )
            }
            LimitPoint::Zero => {
                // Lowest powers decide; compare them reversed so that the same rule applies.
                let ln = self.num.low_degree_in(var).unwrap_or(0);
                let ld = self.den.low_degree_in(var).unwrap_or(0);
                (
                    ld,
                    ln,
                    self.num.coeff_in(var, ln),
                    self.den.coeff_in(var, ld),
                )
            }
        };
        match dn.cmp(&dd) {
            std::cmp::Ordering::Less => Ok(SymRational::zero()),
            std::cmp::Ordering::Equal => SymRational::new(cn, cd),
            std::cmp::Ordering::Greater => Err(SymbolicError::Diverges {
                var: var.to_string(),
                to,
            }),
        }
    }

    /// The value at numbers for every variable; `None` when one is missing or the denominator
    /// vanishes there.
    pub fn eval(&self, values: &BTreeMap<String, Rational>) -> Option<Rational> {
        let d = self.den.eval(values)?;
        if d.is_zero() {
            return None;
        }
        Some(self.num.eval(values)? / d)
    }

    /// The coefficients (ascending powers of `var`) of numerator and denominator when `var` is
    /// the only variable left; the denominator is monic in `var`.
    pub fn to_univariate(
        &self,
        var: &str,
    ) -> Result<(Vec<Rational>, Vec<Rational>), SymbolicError> {
        let others: Vec<String> = self.variables().into_iter().filter(|v| v != var).collect();
        if !others.is_empty() {
            return Err(SymbolicError::NotNumeric { names: others });
        }
        let coeffs = |p: &MultiPoly| -> Vec<Rational> {
            p.coefficients_in(var)
                .iter()
                .map(|c| c.as_constant().unwrap_or_else(Rational::zero))
                .collect()
        };
        let mut n = coeffs(&self.num);
        let mut d = coeffs(&self.den);
        let lead = d.last().cloned().unwrap_or_else(Rational::one);
        if !lead.is_zero() && !lead.is_one() {
            n.iter_mut().for_each(|c| *c = &*c / &lead);
            d.iter_mut().for_each(|c| *c = &*c / &lead);
        }
        Ok((n, d))
    }

    /// The value at the complex point `s`, in `f64` arithmetic, once `s` is the only variable.
    pub fn eval_complex(
        &self,
        s: num_complex::Complex64,
    ) -> Result<num_complex::Complex64, SymbolicError> {
        let (n, d) = self.to_univariate(S)?;
        let horner = |c: &[Rational]| {
            c.iter()
                .rev()
                .fold(num_complex::Complex64::new(0.0, 0.0), |acc, x| {
                    acc * s + crate::number::rational_to_f64(x)
                })
        };
        Ok(horner(&n) / horner(&d))
    }

    /// Plain-text form, collected by powers of `s` (see [`print`](mod@print)).
    pub fn to_plain(&self) -> String {
        print::plain(self)
    }

    /// LaTeX form, collected by powers of `s` (see [`print`](mod@print)).
    pub fn to_latex(&self) -> String {
        print::latex(self)
    }
}

fn subst_poly(p: &MultiPoly, name: &str, value: &SymRational) -> SymRational {
    // Horner in `value`, exact in rational-function arithmetic.
    let coeffs = p.coefficients_in(name);
    let mut out = SymRational::zero();
    for c in coeffs.iter().rev() {
        out = out.mul(value).add(&SymRational::from_poly(c.clone()));
    }
    out
}

impl fmt::Display for SymRational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_plain())
    }
}

/// A 2x2 matrix of symbolic entries: a transmission (ABCD) matrix or another two-port form.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SymMatrix2 {
    /// Entries in row-major order: `[[m[0], m[1]], [m[2], m[3]]]`.
    pub m: [SymRational; 4],
}

impl SymMatrix2 {
    /// The matrix `[[a, b], [c, d]]`.
    pub fn new(a: SymRational, b: SymRational, c: SymRational, d: SymRational) -> Self {
        SymMatrix2 { m: [a, b, c, d] }
    }

    /// The identity.
    pub fn identity() -> Self {
        SymMatrix2::new(
            SymRational::one(),
            SymRational::zero(),
            SymRational::zero(),
            SymRational::one(),
        )
    }

    /// The matrix product `self * other`.
    pub fn mul(&self, o: &SymMatrix2) -> SymMatrix2 {
        let [a, b, c, d] = &self.m;
        let [e, f, g, h] = &o.m;
        SymMatrix2::new(
            a.mul(e).add(&b.mul(g)),
            a.mul(f).add(&b.mul(h)),
            c.mul(e).add(&d.mul(g)),
            c.mul(f).add(&d.mul(h)),
        )
    }

    /// The determinant.
    pub fn det(&self) -> SymRational {
        self.m[0].mul(&self.m[3]).sub(&self.m[1].mul(&self.m[2]))
    }

    /// Applies `f` to every entry.
    pub fn try_map(
        &self,
        f: impl Fn(&SymRational) -> Result<SymRational, SymbolicError>,
    ) -> Result<SymMatrix2, SymbolicError> {
        Ok(SymMatrix2::new(
            f(&self.m[0])?,
            f(&self.m[1])?,
            f(&self.m[2])?,
            f(&self.m[3])?,
        ))
    }

    /// The limit of every entry.
    pub fn limit(&self, var: &str, to: LimitPoint) -> Result<SymMatrix2, SymbolicError> {
        self.try_map(|e| e.limit(var, to))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};

    fn v(n: &str) -> SymRational {
        SymRational::var(n)
    }

    #[test]
    fn field_operations_reduce() {
        let s = SymRational::s();
        let x = v("K").add(&s);
        let y = x.mul(&v("J")).div(&x.mul(&s)).unwrap();
        assert_eq!(y, v("J").div(&s).unwrap());
        let z = s.inv().unwrap().add(&s.inv().unwrap());
        assert_eq!(z, SymRational::int(2).div(&s).unwrap());
        assert!(s.sub(&s).is_zero());
        assert_eq!(
            v("a").pow(-2).unwrap().mul(&v("a").pow(2).unwrap()),
            SymRational::one()
        );
        assert!(SymRational::zero().inv().is_err());
    }

    #[test]
    fn limits_in_a_parameter() {
        // (1 + s/K) -> 1 as K -> inf; s/K -> 0; K s / (K + 1) -> s; K -> inf diverges.
        let s = SymRational::s();
        let k = v("K");
        let e = SymRational::one().add(&s.div(&k).unwrap());
        assert_eq!(
            e.limit("K", LimitPoint::Infinity).unwrap(),
            SymRational::one()
        );
        let f = k.mul(&s).div(&k.add(&SymRational::one())).unwrap();
        assert_eq!(f.limit("K", LimitPoint::Infinity).unwrap(), s);
        assert!(f.limit("K", LimitPoint::Zero).unwrap().is_zero());
        assert!(k.limit("K", LimitPoint::Infinity).is_err());
        assert_eq!(
            k.inv().unwrap().limit("K", LimitPoint::Infinity).unwrap(),
            SymRational::zero()
        );
    }

    #[test]
    fn substitution_and_univariate_conversion() {
        let s = SymRational::s();
        let f = v("J").mul(&s).add(&v("B")).div(&s).unwrap();
        let g = f
            .substitute_value("J", &rat(2))
            .unwrap()
            .substitute_value("B", &ratio(1, 2))
            .unwrap();
        let (n, d) = g.to_univariate(S).unwrap();
        assert_eq!(n, vec![ratio(1, 2), rat(2)]);
        assert_eq!(d, vec![rat(0), rat(1)]);
        assert!(f.to_univariate(S).is_err());
    }
}
