//! Multivariate polynomials over [`Rational`] in named variables.
//!
//! A polynomial is a finite sum of terms `c * x1^k1 * ... * xn^kn` with exact rational coefficients
//! `c != 0`. Variables are plain names (`s`, `Js`, `stern.stiffness`); the Laplace variable `s` is
//! just one of them. Terms are kept in a `BTreeMap` keyed by [`Monomial`], so equal polynomials have
//! equal representations and `==` is structural equality.
//!
//! Division and the greatest common divisor use the lexicographic monomial order with variables
//! ordered by name (the alphabetically first variable is the most significant). The gcd is the
//! classical recursive one: view both polynomials as univariate in their first variable with
//! coefficients in the others, take the gcd of the contents recursively, and run a primitive
//! pseudo-remainder sequence on the primitive parts, dividing every remainder by its content
//! (polynomial and numeric) so that coefficients stay as small as the gcd allows. When both
//! polynomials are in one common variable, the gcd and the exact division run on dense
//! univariate polynomials instead ([`crate::poly::Poly`]), which is much cheaper.
//!
//! # References
//! - K. O. Geddes, S. R. Czapor, G. Labahn, *Algorithms for Computer Algebra*, Kluwer 1992,
//!   ch. 7 (primitive polynomial remainder sequences, recursive multivariate gcd).
//! - D. Cox, J. Little, D. O'Shea, *Ideals, Varieties, and Algorithms*, ch. 2 (monomial orders,
//!   the division algorithm).

use crate::number::Rational;
use crate::poly::Poly;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};

/// A power product `x1^k1 * ... * xn^kn`, stored as `(name, exponent)` pairs sorted by name with
/// every exponent positive. The empty monomial is `1`.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Monomial(Vec<(String, u32)>);

impl Monomial {
    /// The monomial `1`.
    pub fn one() -> Self {
        Monomial(Vec::new())
    }

    /// The monomial `var^exp` (`1` when `exp == 0`).
    pub fn var(name: &str, exp: u32) -> Self {
        if exp == 0 {
            Monomial::one()
        } else {
            Monomial(vec![(name.to_string(), exp)])
        }
    }

    /// The `(name, exponent)` pairs, sorted by name.
    pub fn factors(&self) -> &[(String, u32)] {
        &self.0
    }

    /// Whether this is the monomial `1`.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The exponent of `name` (0 when absent).
    pub fn exponent(&self, name: &str) -> u32 {
        self.0
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, e)| *e)
            .unwrap_or(0)
    }

    /// The total degree.
    pub fn total_degree(&self) -> u32 {
        self.0.iter().map(|(_, e)| e).sum()
    }

    /// The product of two monomials.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let mut map: BTreeMap<String, u32> = self.0.iter().cloned().collect();
        for (n, e) in &other.0 {
            *map.entry(n.clone()).or_insert(0) += e;
        }
        Monomial(map.into_iter().collect())
    }

    /// The quotient `self / other` when `other` divides `self`.
    pub fn div(&self, other: &Monomial) -> Option<Monomial> {
        let mut map: BTreeMap<String, u32> = self.0.iter().cloned().collect();
        for (n, e) in &other.0 {
            let have = map.get_mut(n)?;
            if *have < *e {
                return None;
            }
            *have -= e;
        }
        Some(Monomial(map.into_iter().filter(|(_, e)| *e > 0).collect()))
    }

    /// The greatest common divisor (minimum exponents).
    pub fn gcd(&self, other: &Monomial) -> Monomial {
        Monomial(
            self.0
                .iter()
                .filter_map(|(n, e)| {
                    let f = other.exponent(n);
                    (f > 0).then(|| (n.clone(), (*e).min(f)))
                })
                .collect(),
        )
    }

    /// The monomial without the variable `name`.
    pub fn without(&self, name: &str) -> Monomial {
        Monomial(self.0.iter().filter(|(n, _)| n != name).cloned().collect())
    }

    /// The lexicographic monomial order, variables ordered by name (first name most significant).
    pub fn lex_cmp(&self, other: &Monomial) -> Ordering {
        let (mut i, mut j) = (0, 0);
        loop {
            match (self.0.get(i), other.0.get(j)) {
                (None, None) => return Ordering::Equal,
                (Some(_), None) => return Ordering::Greater,
                (None, Some(_)) => return Ordering::Less,
                (Some((a, ea)), Some((b, eb))) => match a.cmp(b) {
                    // `a` comes first and is absent from `other`: `self` has the larger exponent.
                    Ordering::Less => return Ordering::Greater,
                    Ordering::Greater => return Ordering::Less,
                    Ordering::Equal => {
                        if ea != eb {
                            return ea.cmp(eb);
                        }
                        i += 1;
                        j += 1;
                    }
                },
            }
        }
    }
}

/// A polynomial in named variables with exact rational coefficients.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct MultiPoly {
    terms: BTreeMap<Monomial, Rational>,
}

impl MultiPoly {
    /// The zero polynomial.
    pub fn zero() -> Self {
        MultiPoly::default()
    }

    /// The constant polynomial `1`.
    pub fn one() -> Self {
        MultiPoly::constant(Rational::one())
    }

    /// A constant polynomial.
    pub fn constant(c: Rational) -> Self {
        MultiPoly::term(c, Monomial::one())
    }

    /// The polynomial consisting of the variable `name`.
    pub fn var(name: &str) -> Self {
        MultiPoly::term(Rational::one(), Monomial::var(name, 1))
    }

    /// A single term `c * m`.
    pub fn term(c: Rational, m: Monomial) -> Self {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(m, c);
        }
        MultiPoly { terms }
    }

    /// The terms as `(monomial, coefficient)` pairs.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }

    /// The number of terms (zero for the zero polynomial, see [`MultiPoly::is_zero`]).
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether this is the polynomial `1`.
    pub fn is_one(&self) -> bool {
        self.as_constant().is_some_and(|c| c.is_one())
    }

    /// The value when the polynomial is a constant (zero included).
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.len() {
            0 => Some(Rational::zero()),
            1 => self
                .terms
                .iter()
                .next()
                .filter(|(m, _)| m.is_one())
                .map(|(_, c)| c.clone()),
            _ => None,
        }
    }

    /// The single monomial with its coefficient when the polynomial has exactly one term.
    pub fn as_term(&self) -> Option<(&Monomial, &Rational)> {
        if self.terms.len() == 1 {
            self.terms.iter().next()
        } else {
            None
        }
    }

    /// The variables that occur, sorted by name.
    pub fn variables(&self) -> BTreeSet<String> {
        self.terms
            .keys()
            .flat_map(|m| m.0.iter().map(|(n, _)| n.clone()))
            .collect()
    }

    /// The degree in `name` (`None` for the zero polynomial).
    pub fn degree_in(&self, name: &str) -> Option<u32> {
        self.terms.keys().map(|m| m.exponent(name)).max()
    }

    /// The lowest exponent of `name` over all terms (`None` for the zero polynomial).
    pub fn low_degree_in(&self, name: &str) -> Option<u32> {
        self.terms.keys().map(|m| m.exponent(name)).min()
    }

    /// The coefficient of `name^k`, a polynomial in the other variables.
    pub fn coeff_in(&self, name: &str, k: u32) -> MultiPoly {
        let mut out = MultiPoly::zero();
        for (m, c) in &self.terms {
            if m.exponent(name) == k {
                out.add_term(m.without(name), c.clone());
            }
        }
        out
    }

    /// The polynomial as `sum_k coeff_k * name^k`, coefficients free of `name` (index = power).
    pub fn coefficients_in(&self, name: &str) -> Vec<MultiPoly> {
        let deg = self.degree_in(name).unwrap_or(0) as usize;
        let mut out = vec![MultiPoly::zero(); deg + 1];
        for (m, c) in &self.terms {
            out[m.exponent(name) as usize].add_term(m.without(name), c.clone());
        }
        out
    }

    fn add_term(&mut self, m: Monomial, c: Rational) {
        if c.is_zero() {
            return;
        }
        let entry = self.terms.entry(m);
        match entry {
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut o) => {
                let sum = o.get().clone() + c;
                if sum.is_zero() {
                    o.remove();
                } else {
                    *o.get_mut() = sum;
                }
            }
        }
    }

    /// The sum.
    pub fn add(&self, other: &MultiPoly) -> MultiPoly {
        let mut out = self.clone();
        for (m, c) in &other.terms {
            out.add_term(m.clone(), c.clone());
        }
        out
    }

    /// The difference.
    pub fn sub(&self, other: &MultiPoly) -> MultiPoly {
        self.add(&other.neg())
    }

    /// The negation.
    pub fn neg(&self) -> MultiPoly {
        MultiPoly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }

    /// The product.
    pub fn mul(&self, other: &MultiPoly) -> MultiPoly {
        let mut out = MultiPoly::zero();
        for (m1, c1) in &self.terms {
            for (m2, c2) in &other.terms {
                out.add_term(m1.mul(m2), c1 * c2);
            }
        }
        out
    }

    /// The product with a scalar.
    pub fn scale(&self, c: &Rational) -> MultiPoly {
        if c.is_zero() {
            return MultiPoly::zero();
        }
        MultiPoly {
            terms: self.terms.iter().map(|(m, d)| (m.clone(), d * c)).collect(),
        }
    }

    /// The product with a monomial.
    pub fn mul_monomial(&self, m: &Monomial) -> MultiPoly {
        MultiPoly {
            terms: self
                .terms
                .iter()
                .map(|(n, c)| (n.mul(m), c.clone()))
                .collect(),
        }
    }

    /// The `n`-th power.
    pub fn pow(&self, n: u32) -> MultiPoly {
        let mut out = MultiPoly::one();
        let mut base = self.clone();
        let mut n = n;
        while n > 0 {
            if n & 1 == 1 {
                out = out.mul(&base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(&base);
            }
        }
        out
    }

    /// The leading term in the lexicographic order (`None` for zero).
    pub fn leading_term(&self) -> Option<(&Monomial, &Rational)> {
        self.terms.iter().max_by(|a, b| a.0.lex_cmp(b.0))
    }

    /// The leading coefficient in the lexicographic order (zero for the zero polynomial).
    pub fn leading_coefficient(&self) -> Rational {
        self.leading_term()
            .map(|(_, c)| c.clone())
            .unwrap_or_else(Rational::zero)
    }

    /// The greatest common divisor of all monomials (`1` for the zero polynomial).
    pub fn monomial_content(&self) -> Monomial {
        let mut it = self.terms.keys();
        match it.next() {
            None => Monomial::one(),
            Some(first) => it.fold(first.clone(), |g, m| g.gcd(m)),
        }
    }

    /// Divides every term by a monomial that divides all of them.
    pub fn div_monomial(&self, m: &Monomial) -> Option<MultiPoly> {
        let mut terms = BTreeMap::new();
        for (n, c) in &self.terms {
            terms.insert(n.div(m)?, c.clone());
        }
        Some(MultiPoly { terms })
    }

    /// The exact quotient `self / d`, or `None` when `d` does not divide `self` (or is zero).
    pub fn exact_div(&self, d: &MultiPoly) -> Option<MultiPoly> {
        if d.is_zero() {
            return None;
        }
        if let Some(c) = d.as_constant() {
            return Some(self.scale(&(Rational::one() / c)));
        }
        // Both in one variable: dense division.
        if let Some((var, a, b)) = univariate_pair(self, d) {
            let (q, r) = a.div_rem(&b).ok()?;
            return r.is_zero().then(|| from_univariate(&q, &var));
        }
        let (lm, lc) = d.leading_term().map(|(m, c)| (m.clone(), c.clone()))?;
        let mut r = self.clone();
        let mut q = MultiPoly::zero();
        // Each step removes the leading term of `r`; the loop ends because the lexicographic
        // order is a well-order. A guard bounds the work on pathological inputs.
        let mut guard = 0usize;
        while let Some((rm, rc)) = r.leading_term().map(|(m, c)| (m.clone(), c.clone())) {
            let qm = rm.div(&lm)?;
            let qc = rc / &lc;
            let t = MultiPoly::term(qc, qm);
            r = r.sub(&t.mul(d));
            q = q.add(&t);
            guard += 1;
            if guard > 100_000 {
                return None;
            }
        }
        Some(q)
    }

    /// The greatest common divisor, normalized to leading coefficient 1 (zero only if both are).
    pub fn gcd(&self, other: &MultiPoly) -> MultiPoly {
        gcd_rec(self, other).normalized()
    }

    /// The polynomial divided by its leading coefficient (zero stays zero).
    pub fn normalized(&self) -> MultiPoly {
        let lc = self.leading_coefficient();
        if lc.is_zero() || lc.is_one() {
            self.clone()
        } else {
            self.scale(&(Rational::one() / lc))
        }
    }

    /// Substitutes a polynomial for the variable `name`.
    pub fn substitute(&self, name: &str, value: &MultiPoly) -> MultiPoly {
        let powers = self.coefficients_in(name);
        // Horner's scheme in `value`.
        let mut out = MultiPoly::zero();
        for c in powers.iter().rev() {
            out = out.mul(value).add(c);
        }
        out
    }

    /// The value at rational values for every variable; `None` if one is missing.
    pub fn eval(&self, values: &BTreeMap<String, Rational>) -> Option<Rational> {
        let mut sum = Rational::zero();
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for (n, e) in &m.0 {
                let v = values.get(n)?;
                t *= num_traits::pow(v.clone(), *e as usize);
            }
            sum += t;
        }
        Some(sum)
    }

    /// Whether the coefficient of the leading term is negative.
    pub fn leading_is_negative(&self) -> bool {
        self.leading_coefficient().is_negative()
    }
}

/// The content of `p` with respect to `var`: the gcd of its coefficients in `var`.
fn content_in(p: &MultiPoly, var: &str) -> MultiPoly {
    let mut g = MultiPoly::zero();
    for c in p.coefficients_in(var) {
        if c.is_zero() {
            continue;
        }
        g = gcd_rec(&g, &c);
        if g.as_constant().is_some() {
            return MultiPoly::one();
        }
    }
    g.normalized()
}

/// The remainder of `a` by `b` as polynomials in `var`, premultiplied by powers of the leading
/// coefficient of `b` so that no division is needed.
fn pseudo_rem(a: &MultiPoly, b: &MultiPoly, var: &str) -> MultiPoly {
    let db = b.degree_in(var).unwrap_or(0);
    let lb = b.coeff_in(var, db);
    let mut r = a.clone();
    while let Some(dr) = r.degree_in(var) {
        if r.is_zero() || dr < db {
            break;
        }
        let lr = r.coeff_in(var, dr);
        let shift = MultiPoly::term(Rational::one(), Monomial::var(var, dr - db));
        r = r.mul(&lb).sub(&lr.mul(&shift).mul(b));
    }
    r
}

/// The single variable of `p`, or `None` when it has none or several.
fn single_variable(p: &MultiPoly) -> Option<&str> {
    let mut var: Option<&str> = None;
    for m in p.terms.keys() {
        for (n, _) in &m.0 {
            match var {
                None => var = Some(n),
                Some(v) if v == n => {}
                Some(_) => return None,
            }
        }
    }
    var
}

/// The dense coefficients of a polynomial in `var` alone.
fn to_univariate(p: &MultiPoly, var: &str) -> Poly<Rational> {
    let deg = p.degree_in(var).unwrap_or(0) as usize;
    let mut c = vec![Rational::zero(); deg + 1];
    for (m, v) in &p.terms {
        c[m.exponent(var) as usize] = v.clone();
    }
    Poly::from_ascending(c)
}

fn from_univariate(p: &Poly<Rational>, var: &str) -> MultiPoly {
    let mut terms = BTreeMap::new();
    for (k, c) in p.ascending().iter().enumerate() {
        if !c.is_zero() {
            terms.insert(Monomial::var(var, k as u32), c.clone());
        }
    }
    MultiPoly { terms }
}

/// Both polynomials as dense polynomials in one common variable, when neither has another (a
/// constant has none and goes with the other's variable).
fn univariate_pair(
    a: &MultiPoly,
    b: &MultiPoly,
) -> Option<(String, Poly<Rational>, Poly<Rational>)> {
    let va = single_variable(a);
    let vb = single_variable(b);
    let var = match (va, vb) {
        (Some(x), Some(y)) if x == y => x,
        (Some(x), None) if b.as_constant().is_some() => x,
        (None, Some(y)) if a.as_constant().is_some() => y,
        _ => return None,
    };
    Some((
        var.to_string(),
        to_univariate(a, var),
        to_univariate(b, var),
    ))
}

/// `p` scaled to integer coefficients without a common factor (zero stays zero). Dividing out
/// this numeric content at each step of the pseudo-remainder sequence is what keeps the
/// coefficients from growing exponentially.
fn numeric_primitive(p: &MultiPoly) -> MultiPoly {
    use num_integer::Integer;
    let mut den = num_bigint::BigInt::one();
    let mut num = num_bigint::BigInt::zero();
    for c in p.terms.values() {
        den = den.lcm(c.denom());
        num = num.gcd(c.numer());
    }
    if num.is_zero() {
        return p.clone();
    }
    p.scale(&Rational::new(den, num))
}

fn gcd_rec(a: &MultiPoly, b: &MultiPoly) -> MultiPoly {
    if a.is_zero() {
        return b.normalized();
    }
    if b.is_zero() {
        return a.normalized();
    }
    if a.as_constant().is_some() || b.as_constant().is_some() {
        return MultiPoly::one();
    }
    // One common variable: the dense Euclidean algorithm over the rationals.
    if let Some((var, pa, pb)) = univariate_pair(a, b) {
        return from_univariate(&pa.gcd(&pb), &var);
    }
    // Common monomial factor first: cheap and frequent.
    let ma = a.monomial_content();
    let mb = b.monomial_content();
    let mg = ma.gcd(&mb);
    let a = a.div_monomial(&ma).unwrap_or_else(|| a.clone());
    let b = b.div_monomial(&mb).unwrap_or_else(|| b.clone());
    let mono = MultiPoly::term(Rational::one(), mg);
    if a.as_constant().is_some() || b.as_constant().is_some() {
        return mono;
    }
    if let Some(q) = a.exact_div(&b) {
        let _ = q;
        return b.normalized().mul(&mono);
    }
    if let Some(q) = b.exact_div(&a) {
        let _ = q;
        return a.normalized().mul(&mono);
    }
    let vars: BTreeSet<String> = a.variables().union(&b.variables()).cloned().collect();
    let var = match vars.iter().next() {
        Some(v) => v.clone(),
        None => return mono,
    };
    let in_a = a.degree_in(&var).unwrap_or(0) > 0;
    let in_b = b.degree_in(&var).unwrap_or(0) > 0;
    let g = match (in_a, in_b) {
        (true, false) => gcd_rec(&content_in(&a, &var), &b),
        (false, true) => gcd_rec(&a, &content_in(&b, &var)),
        _ => {
            let ca = content_in(&a, &var);
            let cb = content_in(&b, &var);
            let cg = gcd_rec(&ca, &cb);
            let mut p = numeric_primitive(&a.exact_div(&ca).unwrap_or(a.clone()));
            let mut q = numeric_primitive(&b.exact_div(&cb).unwrap_or(b.clone()));
            if p.degree_in(&var) < q.degree_in(&var) {
                std::mem::swap(&mut p, &mut q);
            }
            // Primitive pseudo-remainder sequence.
            loop {
                let r = pseudo_rem(&p, &q, &var);
                if r.is_zero() {
                    break;
                }
                if r.degree_in(&var) == Some(0) {
                    q = MultiPoly::one();
                    break;
                }
                let cr = content_in(&r, &var);
                let r = numeric_primitive(&r.exact_div(&cr).unwrap_or(r));
                p = q;
                q = r;
            }
            q.normalized().mul(&cg)
        }
    };
    g.normalized().mul(&mono)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    fn v(n: &str) -> MultiPoly {
        MultiPoly::var(n)
    }
    fn c(n: i64) -> MultiPoly {
        MultiPoly::constant(rat(n))
    }

    #[test]
    fn arithmetic_and_division() {
        let a = v("x").add(&v("y"));
        let b = v("x").sub(&v("y"));
        let p = a.mul(&b);
        assert_eq!(p, v("x").pow(2).sub(&v("y").pow(2)));
        assert_eq!(p.exact_div(&a), Some(b.clone()));
        assert_eq!(p.exact_div(&v("x")), None);
        assert_eq!(a.pow(3).coeff_in("x", 1), v("y").pow(2).scale(&rat(3)));
    }

    #[test]
    fn gcd_finds_common_factors() {
        let f = v("s").mul(&v("K")).add(&c(1)); // K s + 1
        let g1 = v("s").add(&v("B"));
        let g2 = v("s").pow(2).add(&c(3));
        let a = f.mul(&g1).mul(&v("J"));
        let b = f.mul(&g2).mul(&v("J")).mul(&v("s"));
        let g = a.gcd(&b);
        assert_eq!(g, f.mul(&v("J")).normalized());
        assert!(g1.gcd(&g2).is_one());
    }

    #[test]
    fn substitution_and_evaluation() {
        let p = v("x").pow(2).add(&v("y"));
        let q = p.substitute("x", &v("y").add(&c(1)));
        assert_eq!(q, v("y").pow(2).add(&v("y").scale(&rat(3))).add(&c(1)));
        let mut env = BTreeMap::new();
        env.insert("y".to_string(), rat(2));
        assert_eq!(q.eval(&env), Some(rat(11)));
    }
}
