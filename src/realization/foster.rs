//! Foster's first and second forms for LC, RC and RL functions.
//!
//! Each class reduces to partial fractions with simple real poles `x = -a_i <= 0` in a variable
//! `x` and a constant polynomial part:
//!
//! ```text
//! F(x) = c + r_0 / x + sum_i r_i / (x + a_i),      c, r_0, r_i >= 0
//! ```
//!
//! | class | Foster I (`Z`, series of tanks) | Foster II (`Y`, parallel of branches) |
//! | --- | --- | --- |
//! | LC, `x = s^2` | `F = Z/s`: `L = c`, `C = 1/r_0`, tank `L = r/a`, `C = 1/r` | `F = Y/s`: `C = c`, `L = 1/r_0`, branch `L = 1/r`, `C = r/a` |
//! | RC, `x = s` | `F = Z`: `R = c`, `C = 1/r_0`, tank `R = r/a`, `C = 1/r` | `F = Y/s`: `C = c`, `R = 1/r_0`, branch `R = 1/r`, `C = r/a` |
//! | RL, `x = s` | `F = Z/s`: `L = c`, `R = r_0`, tank `R = r`, `L = r/a` | `F = Y`: `R = 1/c`, `L = 1/r_0`, branch `R = a/r`, `L = 1/r` |
//!
//! An LC function is odd (`Z(-s) = -Z(s)`); RC and RL are tried in that order otherwise. The
//! poles are the exact real roots of the denominator of `F`
//! ([`crate::poly::algebraic::real_roots`]): rational ones exactly, the others as algebraic
//! numbers (a square-free integer polynomial and an isolating interval). Whether a pole is
//! complex, multiple or in the right half plane is decided on these exact roots. Each element
//! value is a quotient `a(p) / b(p)` of polynomials at its pole `p`, computed exactly
//! ([`crate::poly::algebraic::quotient_at`]): rational when `p` is, otherwise an algebraic number
//! whose nearest `f64` is stored in the network (the element says so), and the realization is then
//! verified to the bound [`super::APPROXIMATE_TOLERANCE`].
//!
//! # References
//! - R. M. Foster, "A reactance theorem", Bell Syst. Tech. J. 3 (1924), 259-267.
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis" (1960), ch. 5-6.

use super::{
    deg, even_in_x, odd_in_x, require_positive, rf, ElementKind, Method, Network, RealizationError,
    Rf, P,
};
use crate::number::Rational;
use crate::poly::algebraic::{quotient_at, real_roots, RealNumber};
use num_traits::{One, Signed, Zero};

/// Which Foster form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FosterForm {
    /// Partial fractions of `Z`: a series connection.
    First,
    /// Partial fractions of `Y`: a parallel connection.
    Second,
}

/// The class of a one-element-kind-pair function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Inductors and capacitors.
    Lc,
    /// Resistors and capacitors.
    Rc,
    /// Resistors and inductors.
    Rl,
}

impl Class {
    /// `LC`, `RC` or `RL`.
    pub fn name(self) -> &'static str {
        match self {
            Class::Lc => "LC",
            Class::Rc => "RC",
            Class::Rl => "RL",
        }
    }
}

/// Whether `z` is odd, `Z(-s) = -Z(s)`.
pub fn is_odd(z: &Rf) -> bool {
    let n = z.num();
    let d = z.den();
    let nr = n.reflect();
    let dr = d.reflect();
    (nr * d.clone() + n.clone() * dr).is_zero()
}

/// Realizes `z` in Foster's first or second form. Returns the network, whether it is exact, and
/// notes.
pub fn foster(z: &Rf, form: FosterForm) -> Result<(Network, bool, Vec<String>), RealizationError> {
    let method = match form {
        FosterForm::First => Method::Foster1,
        FosterForm::Second => Method::Foster2,
    };
    let w = match form {
        FosterForm::First => z.clone(),
        FosterForm::Second => super::inv(z)?,
    };
    if is_odd(z) {
        let (net, exact) = realize_class(&w, Class::Lc, form, method)?;
        return Ok((
            net,
            exact,
            vec![format!("{}: an LC (reactance) function", method)],
        ));
    }
    let mut reasons = Vec::new();
    for class in [Class::Rc, Class::Rl] {
        match realize_class(&w, class, form, method) {
            Ok((net, exact)) => {
                return Ok((
                    net,
                    exact,
                    vec![format!("{}: an {} function", method, class.name())],
                ));
            }
            Err(e) => {
                let text = e.to_string();
                let prefix = format!("{method}: ");
                let text = text.strip_prefix(&prefix).unwrap_or(&text).to_string();
                reasons.push(format!("not {}: {}", class.name(), text))
            }
        }
    }
    Err(RealizationError::NotRealizable {
        method,
        reason: format!("not an LC, RC or RL function ({})", reasons.join("; ")),
    })
}

/// `w` is `Z` (first form) or `Y` (second form).
fn realize_class(
    w: &Rf,
    class: Class,
    form: FosterForm,
    method: Method,
) -> Result<(Network, bool), RealizationError> {
    let s = P::monomial(Rational::one(), 1);
    // The function F(x) and the variable it lives in.
    let (num, den): (P, P) = match (class, form) {
        // Z/s or Y/s of an odd function, in x = s^2.
        (Class::Lc, _) => {
            let n = w.num();
            let d = w.den();
            if n.coeff(0).is_zero()
                && deg(n) >= 1
                && d.ascending().iter().skip(1).step_by(2).all(|c| c.is_zero())
            {
                // N odd, D even: F = (N/s)/D.
                (odd_in_x(n), even_in_x(d))
            } else {
                // N even, D odd: F = N / (s D) with s D even.
                (even_in_x(n), even_in_x(&(d.clone() * s)))
            }
        }
        (Class::Rc, FosterForm::First) | (Class::Rl, FosterForm::Second) => {
            (w.num().clone(), w.den().clone())
        }
        (Class::Rc, FosterForm::Second) | (Class::Rl, FosterForm::First) => {
            (w.num().clone(), w.den().clone() * s)
        }
    };
    let f = rf(num, den)?;
    let fr = fractions(&f, method, class)?;
    let step = |what: &str| format!("{} ({}): {}", class.name(), form_name(form), what);
    // Check signs first so that the error names the offending term.
    if fr.constant.is_negative() {
        require_positive(&fr.constant, method, step("the constant term"), "k")?;
    }
    if fr.at_zero.is_negative() {
        require_positive(&fr.at_zero, method, step("the residue at x = 0"), "k")?;
    }
    for t in &fr.terms {
        if t.residue.signum() <= 0 {
            return Err(RealizationError::NegativeElement {
                method,
                step: step(&format!(
                    "the residue at x = {}",
                    crate::number::format_f64(t.pole.to_f64(), 12)
                )),
                element: "k",
                value: t.residue.to_f64(),
            });
        }
    }
    let one = Rational::one();
    let inv = |x: &Rational| &one / x;
    let mut parts = Vec::new();
    let c = &fr.constant;
    let r0 = &fr.at_zero;
    use ElementKind::{Capacitance as C, Inductance as L, Resistance as R};
    use Network as N;
    // Each term's element values as exact quotients at its pole p (a = -p, r = rem(p)/d'(p)):
    // `r / a`, `1 / r`, `a / r`, `r`.
    let x = P::monomial(Rational::one(), 1);
    let q = |a: &P, b: &P, t: &Term| -> Result<RealNumber, RealizationError> {
        quotient_at(a, b, &t.pole).ok_or_else(|| RealizationError::NotRealizable {
            method,
            reason: format!("{}: a pole is not simple", class.name()),
        })
    };
    let r_over_a = |t: &Term| {
        q(
            &fr.rem,
            &(fr.dprime.clone() * x.clone()).scale(&-one.clone()),
            t,
        )
    };
    let one_over_r = |t: &Term| q(&fr.dprime, &fr.rem, t);
    let a_over_r = |t: &Term| {
        q(
            &(fr.dprime.clone() * x.clone()).scale(&-one.clone()),
            &fr.rem,
            t,
        )
    };
    match (class, form) {
        (Class::Lc, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::l(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::c(inv(r0)));
            }
            for t in &fr.terms {
                parts.push(N::parallel(vec![
                    N::element(L, &r_over_a(t)?),
                    N::element(C, &one_over_r(t)?),
                ]));
            }
        }
        (Class::Lc, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::c(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::l(inv(r0)));
            }
            for t in &fr.terms {
                parts.push(N::series(vec![
                    N::element(L, &one_over_r(t)?),
                    N::element(C, &r_over_a(t)?),
                ]));
            }
        }
        (Class::Rc, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::r(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::c(inv(r0)));
            }
            for t in &fr.terms {
                parts.push(N::parallel(vec![
                    N::element(R, &r_over_a(t)?),
                    N::element(C, &one_over_r(t)?),
                ]));
            }
        }
        (Class::Rc, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::c(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::r(inv(r0)));
            }
            for t in &fr.terms {
                parts.push(N::series(vec![
                    N::element(R, &one_over_r(t)?),
                    N::element(C, &r_over_a(t)?),
                ]));
            }
        }
        (Class::Rl, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::l(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::r(r0.clone()));
            }
            for t in &fr.terms {
                parts.push(N::parallel(vec![
                    N::element(R, &t.residue),
                    N::element(L, &r_over_a(t)?),
                ]));
            }
        }
        (Class::Rl, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::r(inv(c)));
            }
            if r0.is_positive() {
                parts.push(N::l(inv(r0)));
            }
            for t in &fr.terms {
                parts.push(N::series(vec![
                    N::element(R, &a_over_r(t)?),
                    N::element(L, &one_over_r(t)?),
                ]));
            }
        }
    }
    if parts.is_empty() {
        return Err(RealizationError::ZeroFunction);
    }
    let net = match form {
        FosterForm::First => N::series(parts),
        FosterForm::Second => N::parallel(parts),
    };
    Ok((net, fr.exact))
}

fn form_name(form: FosterForm) -> &'static str {
    match form {
        FosterForm::First => "first form",
        FosterForm::Second => "second form",
    }
}

/// One partial fraction `r / (x - p)` with `p < 0`.
struct Term {
    pole: RealNumber,
    residue: RealNumber,
}

/// Partial fractions in `x`: `c + r0/x + sum r_i/(x - p_i)`, with the remainder `rem` over the
/// denominator `d` kept so that every value can be computed exactly at its pole.
struct Fractions {
    constant: Rational,
    at_zero: Rational,
    terms: Vec<Term>,
    rem: P,
    dprime: P,
    exact: bool,
}

/// Partial fractions of `f` with simple real non-positive poles and a constant polynomial part.
/// Every decision (complex, multiple, in the right half plane) is made on the exact roots of the
/// denominator ([`crate::poly::algebraic::real_roots`]).
fn fractions(f: &Rf, method: Method, class: Class) -> Result<Fractions, RealizationError> {
    let not = |reason: String| RealizationError::NotRealizable {
        method,
        reason: format!("{}: {}", class.name(), reason),
    };
    let (q, rem) = f
        .num()
        .div_rem(f.den())
        .map_err(|e| RealizationError::Poly(e.to_string()))?;
    if deg(&q) > 0 {
        return Err(not(
            "the partial-fraction form has a polynomial part of degree above zero".into(),
        ));
    }
    let constant = q.coeff(0);
    let d = f.den().clone();
    let dprime = d.derivative();
    let roots = real_roots(&d);
    if roots.nonreal > 0 {
        return Err(not(format!(
            "{} complex pole{} (exactly)",
            roots.nonreal,
            if roots.nonreal == 1 { "" } else { "s" }
        )));
    }
    if let Some(m) = roots.roots.iter().find(|r| r.multiplicity > 1) {
        return Err(not(format!(
            "a pole of multiplicity {} at x = {}",
            m.multiplicity,
            crate::number::format_f64(m.value.to_f64(), 12)
        )));
    }
    let mut at_zero = Rational::zero();
    let mut terms = Vec::new();
    let mut exact = true;
    for root in roots.roots.iter().rev() {
        let p = &root.value;
        if p.signum() > 0 {
            return Err(not(format!(
                "a pole in the right half plane at x = {}",
                crate::number::format_f64(p.to_f64(), 12)
            )));
        }
        let r = quotient_at(&rem, &dprime, p).ok_or_else(|| not("a pole is not simple".into()))?;
        if p.signum() == 0 {
            at_zero = r
                .as_rational()
                .cloned()
                .expect("the residue at a rational pole is rational");
        } else {
            if !matches!(p, RealNumber::Rational(_)) {
                exact = false;
            }
            terms.push(Term {
                pole: p.clone(),
                residue: r,
            });
        }
    }
    Ok(Fractions {
        constant,
        at_zero,
        terms,
        rem,
        dprime,
        exact,
    })
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::super::{realize, Method};

    #[test]
    fn lc_foster_first_form_of_a_textbook_reactance() {
        // Z = (s^2 + 1)(s^2 + 3) / (s (s^2 + 2)) = s + 3/(2 s) + (s/2)/(s^2 + 2).
        let z = rfi(&[1, 0, 4, 0, 3], &[1, 0, 2, 0]);
        let r = realize(&z, Method::Foster1).unwrap();
        assert!(r.verification.is_exact());
        assert_eq!(r.network.to_string(), "L(1) + C(2/3) + (L(1/4) || C(2))");
    }

    #[test]
    fn rc_foster_second_form() {
        // Y of Z = (s + 1)(s + 3) / (s (s + 2)).
        let z = rfi(&[1, 4, 3], &[1, 2, 0]);
        let r1 = realize(&z, Method::Foster1).unwrap();
        let r2 = realize(&z, Method::Foster2).unwrap();
        assert!(r1.verification.is_exact() && r2.verification.is_exact());
        assert_eq!(r1.network.to_string(), "R(1) + C(2/3) + (R(1/4) || C(2))");
    }

    #[test]
    fn irrational_poles_are_rounded_and_verified() {
        // Y = (s^3 + s)/(s^4 + 3 s^2 + 1): poles at s^2 = (-3 +- sqrt 5)/2.
        let z = rfi(&[1, 0, 1, 0], &[1, 0, 3, 0, 1]);
        let r = realize(&z, Method::Foster1).unwrap();
        assert!(!r.verification.is_exact());
        assert!(r.verification.error() < 1e-9, "{:?}", r.verification);
        assert_eq!(r.network.element_count(), 4);
    }

    #[test]
    fn a_right_half_plane_pole_is_refused() {
        let z = rfi(&[1, 1], &[1, -2]);
        assert!(realize(&z, Method::Foster1).is_err());
    }
}
