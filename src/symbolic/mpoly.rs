//! Multivariate polynomials over [`Rational`] in named variables.
//!
//! A polynomial is a finite sum of terms `c * x1^k1 * ... * xn^kn` with exact rational coefficients
//! `c != 0`. Variables are plain names (`s`, `Js`, `stern.stiffness`); the Laplace variable `s` is
//! just one of them. A polynomial stores its variables once, sorted by name, and its terms in a
//! `BTreeMap` keyed by integer exponent vectors aligned with them (the exponent of the `i`-th
//! variable at index `i`); only variables that occur are kept, so equal polynomials have equal
//! representations and `==` is structural equality. Ordered by the exponent vectors, the map is
//! in lexicographic order with the alphabetically first variable most significant, so the
//! leading term is its last entry. [`Monomial`] is the named form of an exponent vector, used
//! to build and print terms.
//!
//! The cost follows the input: a polynomial in one variable (or a constant) is multiplied,
//! raised to a power, divided and gcd'ed as a dense [`crate::poly::Poly`] (the fast univariate
//! code); products accumulate over the integers, with one common denominator per factor, so that
//! a big-rational gcd is taken once per result term, not once per term product.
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
use crate::poly::qarith;
use crate::poly::Poly;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet, HashMap};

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
    /// The variables that occur, sorted by name.
    vars: Vec<String>,
    /// The nonzero coefficients keyed by exponent vectors (one exponent per entry of `vars`).
    terms: BTreeMap<Vec<u32>, Rational>,
}

/// The sorted union of two sorted variable lists.
fn union_vars(a: &[String], b: &[String]) -> Vec<String> {
    if a == b {
        return a.to_vec();
    }
    let mut out: Vec<String> = a.iter().chain(b.iter()).cloned().collect();
    out.sort();
    out.dedup();
    out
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
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(Vec::new(), c);
        }
        MultiPoly {
            vars: Vec::new(),
            terms,
        }
    }

    /// The polynomial consisting of the variable `name`.
    pub fn var(name: &str) -> Self {
        MultiPoly::term(Rational::one(), Monomial::var(name, 1))
    }

    /// A single term `c * m`.
    pub fn term(c: Rational, m: Monomial) -> Self {
        if c.is_zero() {
            return MultiPoly::zero();
        }
        let vars: Vec<String> = m.0.iter().map(|(n, _)| n.clone()).collect();
        let key: Vec<u32> = m.0.iter().map(|(_, e)| *e).collect();
        let mut terms = BTreeMap::new();
        terms.insert(key, c);
        MultiPoly { vars, terms }
    }

    /// Builds a polynomial from terms over `vars`, dropping the variables that do not occur.
    fn from_parts(vars: Vec<String>, terms: BTreeMap<Vec<u32>, Rational>) -> Self {
        let used: Vec<bool> = (0..vars.len())
            .map(|i| terms.keys().any(|k| k[i] > 0))
            .collect();
        if used.iter().all(|u| *u) {
            return MultiPoly { vars, terms };
        }
        let keep: Vec<usize> = (0..vars.len()).filter(|i| used[*i]).collect();
        let new_vars = keep.iter().map(|i| vars[*i].clone()).collect();
        let new_terms = terms
            .into_iter()
            .map(|(k, c)| (keep.iter().map(|i| k[*i]).collect(), c))
            .collect();
        MultiPoly {
            vars: new_vars,
            terms: new_terms,
        }
    }

    /// The terms re-keyed over `vars`, a sorted superset of the polynomial's variables.
    fn aligned(&self, vars: &[String]) -> BTreeMap<Vec<u32>, Rational> {
        if self.vars.as_slice() == vars {
            return self.terms.clone();
        }
        let pos: Vec<usize> = self
            .vars
            .iter()
            .map(|v| vars.binary_search(v).expect("a superset of the variables"))
            .collect();
        self.terms
            .iter()
            .map(|(k, c)| {
                let mut key = vec![0u32; vars.len()];
                for (i, e) in k.iter().enumerate() {
                    key[pos[i]] = *e;
                }
                (key, c.clone())
            })
            .collect()
    }

    /// The index of `name` in the variables.
    fn index_of(&self, name: &str) -> Option<usize> {
        self.vars.binary_search_by(|v| v.as_str().cmp(name)).ok()
    }

    /// The named form of an exponent vector.
    fn monomial(&self, key: &[u32]) -> Monomial {
        Monomial(
            self.vars
                .iter()
                .zip(key)
                .filter(|(_, e)| **e > 0)
                .map(|(n, e)| (n.clone(), *e))
                .collect(),
        )
    }

    /// The exponent vector of a monomial over the polynomial's variables, or `None` when the
    /// monomial has a variable the polynomial does not.
    fn key_of(&self, m: &Monomial) -> Option<Vec<u32>> {
        let mut key = vec![0u32; self.vars.len()];
        for (n, e) in &m.0 {
            key[self.index_of(n)?] = *e;
        }
        Some(key)
    }

    /// The terms as `(monomial, coefficient)` pairs, ordered by the variable names of their
    /// monomials (`1`, `B1`, `B1*Js`, `B1^2`, `Js`), the order of printing.
    pub fn terms(&self) -> impl Iterator<Item = (Monomial, &Rational)> {
        let mut out: Vec<(Monomial, &Rational)> = self
            .terms
            .iter()
            .map(|(k, c)| (self.monomial(k), c))
            .collect();
        out.sort_by(|a, b| a.0.cmp(&b.0));
        out.into_iter()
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
        if self.terms.is_empty() {
            return Some(Rational::zero());
        }
        if !self.vars.is_empty() {
            return None;
        }
        self.terms.values().next().cloned()
    }

    /// The single monomial with its coefficient when the polynomial has exactly one term.
    pub fn as_term(&self) -> Option<(Monomial, &Rational)> {
        if self.terms.len() == 1 {
            self.terms.iter().next().map(|(k, c)| (self.monomial(k), c))
        } else {
            None
        }
    }

    /// The variables that occur, sorted by name.
    pub fn variables(&self) -> BTreeSet<String> {
        self.vars.iter().cloned().collect()
    }

    /// The degree in `name` (`None` for the zero polynomial).
    pub fn degree_in(&self, name: &str) -> Option<u32> {
        if self.is_zero() {
            return None;
        }
        match self.index_of(name) {
            None => Some(0),
            Some(i) => self.terms.keys().map(|k| k[i]).max(),
        }
    }

    /// The lowest exponent of `name` over all terms (`None` for the zero polynomial).
    pub fn low_degree_in(&self, name: &str) -> Option<u32> {
        if self.is_zero() {
            return None;
        }
        match self.index_of(name) {
            None => Some(0),
            Some(i) => self.terms.keys().map(|k| k[i]).min(),
        }
    }

    /// The coefficient of `name^k`, a polynomial in the other variables.
    pub fn coeff_in(&self, name: &str, k: u32) -> MultiPoly {
        let Some(i) = self.index_of(name) else {
            return if k == 0 {
                self.clone()
            } else {
                MultiPoly::zero()
            };
        };
        let mut vars = self.vars.clone();
        vars.remove(i);
        let terms = self
            .terms
            .iter()
            .filter(|(key, _)| key[i] == k)
            .map(|(key, c)| {
                let mut key = key.clone();
                key.remove(i);
                (key, c.clone())
            })
            .collect();
        MultiPoly::from_parts(vars, terms)
    }

    /// The polynomial as `sum_k coeff_k * name^k`, coefficients free of `name` (index = power).
    pub fn coefficients_in(&self, name: &str) -> Vec<MultiPoly> {
        let Some(i) = self.index_of(name) else {
            return vec![self.clone()];
        };
        let deg = self.degree_in(name).unwrap_or(0) as usize;
        let mut vars = self.vars.clone();
        vars.remove(i);
        let mut parts = vec![BTreeMap::new(); deg + 1];
        for (key, c) in &self.terms {
            let mut rest = key.clone();
            let e = rest.remove(i) as usize;
            parts[e].insert(rest, c.clone());
        }
        parts
            .into_iter()
            .map(|t| MultiPoly::from_parts(vars.clone(), t))
            .collect()
    }

    /// The sum.
    pub fn add(&self, other: &MultiPoly) -> MultiPoly {
        if other.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return other.clone();
        }
        let vars = union_vars(&self.vars, &other.vars);
        let mut terms = self.aligned(&vars);
        for (k, c) in other.aligned(&vars) {
            add_term(&mut terms, k, c);
        }
        MultiPoly::from_parts(vars, terms)
    }

    /// The difference.
    pub fn sub(&self, other: &MultiPoly) -> MultiPoly {
        self.add(&other.neg())
    }

    /// The negation.
    pub fn neg(&self) -> MultiPoly {
        MultiPoly {
            vars: self.vars.clone(),
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }

    /// The product. Univariate factors multiply as dense polynomials; otherwise the products of
    /// terms accumulate over the integers (see the module documentation).
    pub fn mul(&self, other: &MultiPoly) -> MultiPoly {
        if self.is_zero() || other.is_zero() {
            return MultiPoly::zero();
        }
        if let Some(c) = other.as_constant() {
            return self.scale(&c);
        }
        if let Some(c) = self.as_constant() {
            return other.scale(&c);
        }
        // A product with one term (`p*s`, `p*K^2`) shifts the exponents and scales: one pass.
        for (p, t) in [(self, other), (other, self)] {
            if let Some((k, c)) = t.terms.iter().next().filter(|_| t.terms.len() == 1) {
                if p.vars == t.vars {
                    let terms = p
                        .terms
                        .iter()
                        .map(|(kp, cp)| {
                            let key = kp.iter().zip(k).map(|(x, y)| x + y).collect();
                            (key, qarith::mul(cp, c))
                        })
                        .collect();
                    return MultiPoly::from_parts(p.vars.clone(), terms);
                }
            }
        }
        if let Some((var, a, b)) = univariate_pair(self, other) {
            return from_univariate(&(&a * &b), &var);
        }
        let vars = union_vars(&self.vars, &other.vars);
        let (na, da) = integer_terms(&self.aligned(&vars));
        let (nb, db) = integer_terms(&other.aligned(&vars));
        let mut acc: HashMap<Vec<u32>, BigInt> = HashMap::with_capacity(na.len() + nb.len());
        for (ka, ca) in &na {
            for (kb, cb) in &nb {
                let key: Vec<u32> = ka.iter().zip(kb).map(|(x, y)| x + y).collect();
                let p = ca * cb;
                match acc.entry(key) {
                    std::collections::hash_map::Entry::Occupied(mut o) => *o.get_mut() += p,
                    std::collections::hash_map::Entry::Vacant(v) => {
                        v.insert(p);
                    }
                }
            }
        }
        let d = da * db;
        let terms = acc
            .into_iter()
            .filter(|(_, n)| !n.is_zero())
            .map(|(k, n)| (k, over(n, &d)))
            .collect();
        MultiPoly::from_parts(vars, terms)
    }

    /// The product with a scalar.
    pub fn scale(&self, c: &Rational) -> MultiPoly {
        if c.is_zero() {
            return MultiPoly::zero();
        }
        if c.is_one() {
            return self.clone();
        }
        MultiPoly {
            vars: self.vars.clone(),
            terms: self
                .terms
                .iter()
                .map(|(m, d)| (m.clone(), qarith::mul(d, c)))
                .collect(),
        }
    }

    /// The product with a monomial.
    pub fn mul_monomial(&self, m: &Monomial) -> MultiPoly {
        self.mul(&MultiPoly::term(Rational::one(), m.clone()))
    }

    /// The `n`-th power (a univariate polynomial through the dense code).
    pub fn pow(&self, n: u32) -> MultiPoly {
        if n == 0 {
            return MultiPoly::one();
        }
        if let Some(c) = self.as_constant() {
            return MultiPoly::constant(qarith::pow(&c, n));
        }
        // A power of one term (`s^999`) multiplies its exponents: no dense product.
        if let Some((k, c)) = self.terms.iter().next().filter(|_| self.terms.len() == 1) {
            let key = k.iter().map(|e| e * n).collect();
            let mut terms = BTreeMap::new();
            terms.insert(key, qarith::pow(c, n));
            return MultiPoly {
                vars: self.vars.clone(),
                terms,
            };
        }
        if self.vars.len() == 1 {
            return from_univariate(&to_univariate(self, &self.vars[0]).pow(n), &self.vars[0]);
        }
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
    pub fn leading_term(&self) -> Option<(Monomial, &Rational)> {
        self.terms
            .iter()
            .next_back()
            .map(|(k, c)| (self.monomial(k), c))
    }

    /// The leading coefficient in the lexicographic order (zero for the zero polynomial).
    pub fn leading_coefficient(&self) -> Rational {
        self.terms
            .values()
            .next_back()
            .cloned()
            .unwrap_or_else(Rational::zero)
    }

    /// The greatest common divisor of all monomials (`1` for the zero polynomial).
    pub fn monomial_content(&self) -> Monomial {
        let mut it = self.terms.keys();
        match it.next() {
            None => Monomial::one(),
            Some(first) => {
                let min = it.fold(first.clone(), |g, k| {
                    g.iter().zip(k).map(|(a, b)| (*a).min(*b)).collect()
                });
                self.monomial(&min)
            }
        }
    }

    /// Divides every term by a monomial that divides all of them.
    pub fn div_monomial(&self, m: &Monomial) -> Option<MultiPoly> {
        if self.is_zero() {
            return Some(MultiPoly::zero());
        }
        let mk = self.key_of(m)?;
        let mut terms = BTreeMap::new();
        for (k, c) in &self.terms {
            let mut key = Vec::with_capacity(k.len());
            for (a, b) in k.iter().zip(&mk) {
                key.push(a.checked_sub(*b)?);
            }
            terms.insert(key, c.clone());
        }
        Some(MultiPoly::from_parts(self.vars.clone(), terms))
    }

    /// The exact quotient `self / d`, or `None` when `d` does not divide `self` (or is zero).
    pub fn exact_div(&self, d: &MultiPoly) -> Option<MultiPoly> {
        if d.is_zero() {
            return None;
        }
        if let Some(c) = d.as_constant() {
            return Some(self.scale(&(Rational::one() / c)));
        }
        if self.is_zero() {
            return Some(MultiPoly::zero());
        }
        // Both in one variable: dense division.
        if let Some((var, a, b)) = univariate_pair(self, d) {
            let (q, r) = a.div_rem(&b).ok()?;
            return r.is_zero().then(|| from_univariate(&q, &var));
        }
        // A variable of `d` that `self` lacks: no exact quotient.
        if d.vars.iter().any(|v| self.index_of(v).is_none()) {
            return None;
        }
        let vars = self.vars.clone();
        let dk = d.aligned(&vars);
        let (lm, lc) = dk.iter().next_back().map(|(k, c)| (k.clone(), c.clone()))?;
        let mut r = self.terms.clone();
        let mut q = BTreeMap::new();
        // Each step removes the leading term of `r`; the loop ends because the lexicographic
        // order is a well-order. A guard bounds the work on pathological inputs.
        let mut guard = 0usize;
        while let Some((rm, rc)) = r.iter().next_back().map(|(k, c)| (k.clone(), c.clone())) {
            let mut qm = Vec::with_capacity(rm.len());
            for (a, b) in rm.iter().zip(&lm) {
                qm.push(a.checked_sub(*b)?);
            }
            let qc = rc / &lc;
            for (k, c) in &dk {
                let key = k.iter().zip(&qm).map(|(a, b)| a + b).collect();
                add_term(&mut r, key, -(&qc * c));
            }
            q.insert(qm, qc);
            guard += 1;
            if guard > 100_000 {
                return None;
            }
        }
        Some(MultiPoly::from_parts(vars, q))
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
        if self.index_of(name).is_none() {
            return self.clone();
        }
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
        let xs: Vec<&Rational> = self
            .vars
            .iter()
            .map(|v| values.get(v))
            .collect::<Option<_>>()?;
        let mut sum = Rational::zero();
        for (k, c) in &self.terms {
            let mut t = c.clone();
            for (x, e) in xs.iter().zip(k) {
                if *e > 0 {
                    t *= num_traits::pow((*x).clone(), *e as usize);
                }
            }
            sum += t;
        }
        Some(sum)
    }

    /// The largest bit size of a coefficient (numerator or denominator; 0 for zero).
    pub fn max_coefficient_bits(&self) -> u64 {
        self.terms.values().map(qarith::bits).max().unwrap_or(0)
    }

    /// Whether the coefficient of the leading term is negative.
    pub fn leading_is_negative(&self) -> bool {
        self.leading_coefficient().is_negative()
    }
}

/// Adds `c` to the coefficient of `key`, removing it when the sum is zero.
fn add_term(terms: &mut BTreeMap<Vec<u32>, Rational>, key: Vec<u32>, c: Rational) {
    if c.is_zero() {
        return;
    }
    match terms.entry(key) {
        std::collections::btree_map::Entry::Vacant(v) => {
            v.insert(c);
        }
        std::collections::btree_map::Entry::Occupied(mut o) => {
            qarith::add_assign(o.get_mut(), c);
            if o.get().is_zero() {
                o.remove();
            }
        }
    }
}

/// The terms with integer coefficients over one common denominator `d`: `p = (1/d) sum n_k x^k`.
fn integer_terms(terms: &BTreeMap<Vec<u32>, Rational>) -> (Vec<(Vec<u32>, BigInt)>, BigInt) {
    use num_integer::Integer;
    let d = terms.values().fold(BigInt::one(), |d, c| d.lcm(c.denom()));
    let n = terms
        .iter()
        .map(|(k, c)| {
            let n = if c.denom() == &d {
                c.numer().clone()
            } else {
                c.numer() * (&d / c.denom())
            };
            (k.clone(), n)
        })
        .collect();
    (n, d)
}

/// `n / d` as a rational, without a gcd when `d` is 1.
fn over(n: BigInt, d: &BigInt) -> Rational {
    if d.is_one() {
        Rational::from_integer(n)
    } else {
        Rational::new(n, d.clone())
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
    match p.vars.as_slice() {
        [v] => Some(v.as_str()),
        _ => None,
    }
}

/// The dense coefficients of a polynomial in `var` alone (or a constant).
fn to_univariate(p: &MultiPoly, var: &str) -> Poly<Rational> {
    let deg = p.degree_in(var).unwrap_or(0) as usize;
    let mut c = vec![Rational::zero(); deg + 1];
    for (k, v) in &p.terms {
        c[k.first().copied().unwrap_or(0) as usize] = v.clone();
    }
    Poly::from_ascending(c)
}

fn from_univariate(p: &Poly<Rational>, var: &str) -> MultiPoly {
    let mut terms = BTreeMap::new();
    for (k, c) in p.ascending().iter().enumerate() {
        if !c.is_zero() {
            terms.insert(vec![k as u32], c.clone());
        }
    }
    MultiPoly::from_parts(vec![var.to_string()], terms)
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

/// `p` as a univariate polynomial in `var` after substituting `point` for the other variables.
fn image_in(p: &MultiPoly, var: &str, point: &BTreeMap<String, Rational>) -> Poly<Rational> {
    let deg = p.degree_in(var).unwrap_or(0) as usize;
    let mut c = vec![Rational::zero(); deg + 1];
    let at = p.index_of(var);
    let values: Vec<Option<&Rational>> = p.vars.iter().map(|v| point.get(v)).collect();
    for (k, coef) in &p.terms {
        let mut t = coef.clone();
        for (i, e) in k.iter().enumerate() {
            if Some(i) != at && *e > 0 {
                if let Some(x) = values[i] {
                    t *= num_traits::pow(x.clone(), *e as usize);
                }
            }
        }
        let e = at.map_or(0, |i| k[i]) as usize;
        c[e] += t;
    }
    Poly::from_ascending(c)
}

/// Whether `a` and `b`, primitive in `var`, are provably coprime: substituting integers for the
/// other variables at a point where both leading coefficients in `var` stay nonzero gives
/// images whose gcd has at least the degree in `var` of the true gcd (the true gcd's leading
/// coefficient divides both leading coefficients, so its degree is kept). An image gcd of
/// degree 0 therefore means a gcd free of `var`, which divides the contents, which are 1.
/// `false` means "not proven", not "not coprime".
fn coprime_by_evaluation(a: &MultiPoly, b: &MultiPoly, var: &str) -> bool {
    let others: Vec<String> = union_vars(&a.vars, &b.vars)
        .into_iter()
        .filter(|v| v != var)
        .collect();
    let (Some(da), Some(db)) = (a.degree_in(var), b.degree_in(var)) else {
        return false;
    };
    const PRIMES: [i64; 12] = [3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41];
    for attempt in 0..3 {
        let point: BTreeMap<String, Rational> = others
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let x = PRIMES[(i + 5 * attempt) % PRIMES.len()] + 2 * attempt as i64;
                (v.clone(), Rational::from_integer(BigInt::from(x)))
            })
            .collect();
        let pa = image_in(a, var, &point);
        let pb = image_in(b, var, &point);
        if pa.degree() != Some(da as usize) || pb.degree() != Some(db as usize) {
            continue;
        }
        return pa.gcd(&pb).degree() == Some(0);
    }
    false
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
            // Most pairs met in practice are coprime: one evaluation of the other variables
            // proves it without the pseudo-remainder sequence, whose cost grows steeply.
            if coprime_by_evaluation(&p, &q, &var) {
                return cg.normalized().mul(&mono);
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
#[path = "mpoly_tests.rs"]
mod tests;
