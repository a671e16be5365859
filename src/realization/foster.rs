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
//! poles are found exactly when they are rational; otherwise they are rounded to `f64` and the
//! residues computed in floating point, and the realization is verified to a tolerance.
//!
//! # References
//! - R. M. Foster, "A reactance theorem", Bell Syst. Tech. J. 3 (1924), 259-267.
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis" (1960), ch. 5-6.

use super::{
    deg, even_in_x, odd_in_x, rational_roots, require_positive, rf, Method, Network,
    RealizationError, Rf, P,
};
use crate::number::{rational_from_f64, Rational};
use num_complex::Complex64;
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

/// Partial fractions in `x`: `c + r0/x + sum r_i/(x + a_i)`.
struct Fractions {
    constant: Rational,
    at_zero: Rational,
    terms: Vec<(Rational, Rational)>,
    exact: bool,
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
    for (a, r) in &fr.terms {
        require_positive(
            r,
            method,
            step(&format!(
                "the residue at x = -{}",
                crate::number::fmt_value(a)
            )),
            "k",
        )?;
    }
    let one = Rational::one();
    let inv = |x: &Rational| &one / x;
    let mut parts = Vec::new();
    let c = &fr.constant;
    let r0 = &fr.at_zero;
    use Network as N;
    match (class, form) {
        (Class::Lc, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::l(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::c(inv(r0)));
            }
            for (a, r) in &fr.terms {
                parts.push(N::parallel(vec![N::l(r / a), N::c(inv(r))]));
            }
        }
        (Class::Lc, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::c(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::l(inv(r0)));
            }
            for (a, r) in &fr.terms {
                parts.push(N::series(vec![N::l(inv(r)), N::c(r / a)]));
            }
        }
        (Class::Rc, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::r(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::c(inv(r0)));
            }
            for (a, r) in &fr.terms {
                parts.push(N::parallel(vec![N::r(r / a), N::c(inv(r))]));
            }
        }
        (Class::Rc, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::c(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::r(inv(r0)));
            }
            for (a, r) in &fr.terms {
                parts.push(N::series(vec![N::r(inv(r)), N::c(r / a)]));
            }
        }
        (Class::Rl, FosterForm::First) => {
            if c.is_positive() {
                parts.push(N::l(c.clone()));
            }
            if r0.is_positive() {
                parts.push(N::r(r0.clone()));
            }
            for (a, r) in &fr.terms {
                parts.push(N::parallel(vec![N::r(r.clone()), N::l(r / a)]));
            }
        }
        (Class::Rl, FosterForm::Second) => {
            if c.is_positive() {
                parts.push(N::r(inv(c)));
            }
            if r0.is_positive() {
                parts.push(N::l(inv(r0)));
            }
            for (a, r) in &fr.terms {
                parts.push(N::series(vec![N::r(a / r), N::l(inv(r))]));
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

/// Partial fractions of `f` with simple real non-positive poles and a constant polynomial part.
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
    let (roots, all_rational) = rational_roots(&d);
    let mut at_zero = Rational::zero();
    let mut terms = Vec::new();
    if all_rational {
        let mut sorted = roots.clone();
        sorted.sort();
        for w in sorted.windows(2) {
            if w[0] == w[1] {
                return Err(not("a multiple pole".into()));
            }
        }
        for p in sorted.iter().rev() {
            if p.is_positive() {
                return Err(not(format!(
                    "a pole in the right half plane at {}",
                    crate::number::fmt_value(p)
                )));
            }
            let r = rem.eval(p) / dprime.eval(p);
            if p.is_zero() {
                at_zero = r;
            } else {
                terms.push((-p.clone(), r));
            }
        }
        return Ok(Fractions {
            constant,
            at_zero,
            terms,
            exact: true,
        });
    }
    // Irrational poles: floating residues, rounded to rationals.
    let fd = d.map_f64();
    let frem = rem.map_f64();
    let fdp = dprime.map_f64();
    let mut approx: Vec<f64> = Vec::new();
    for r in crate::poly::roots(&fd) {
        if r.im.abs() > 1e-7 * (1.0 + r.re.abs()) {
            return Err(not("a complex pole".into()));
        }
        approx.push(r.re);
    }
    approx.sort_by(|a, b| b.partial_cmp(a).unwrap_or(std::cmp::Ordering::Equal));
    let scale = approx.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
    for w in approx.windows(2) {
        if (w[0] - w[1]).abs() <= 1e-9 * scale {
            return Err(not("a multiple pole".into()));
        }
    }
    for p in approx {
        if p > 1e-12 * scale {
            return Err(not(format!("a pole in the right half plane at {p:.6e}")));
        }
        let x = Complex64::new(p, 0.0);
        let r = (frem.eval_complex(x) / fdp.eval_complex(x)).re;
        let rr = rational_from_f64(r).map_err(|e| RealizationError::Poly(e.to_string()))?;
        if p.abs() <= 1e-12 * scale {
            at_zero = rr;
        } else {
            terms.push((
                rational_from_f64(-p).map_err(|e| RealizationError::Poly(e.to_string()))?,
                rr,
            ));
        }
    }
    let _ = crate::number::rational_to_f64(&constant);
    Ok(Fractions {
        constant,
        at_zero,
        terms,
        exact: false,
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
