//! Printing symbolic expressions as plain text and LaTeX.
//!
//! Both forms collect by powers of `s`, and every printed term is in lowest terms. When the denominator is a single term (`s`, `K s`, `2`),
//! the function is printed as a sum over powers of `s`: non-negative powers ascending, then
//! negative powers, e.g. `B1 + B2 + (Jm + Js)*s + kh/s` for eq. 42's `Zp`. Otherwise it is printed
//! as `(numerator)/(denominator)`, each collected by descending powers of `s`. Within a
//! coefficient, terms follow the order of their parameter names. In LaTeX a name with more than
//! one character is written with its first letter as the symbol and the rest as a subscript
//! (`Js` becomes `J_{s}`, `B1` becomes `B_{1}`); dotted names are set upright.

use super::{Monomial, MultiPoly, SymRational, S};
use crate::number::Rational;
use num_traits::{One, Signed};

#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    Plain,
    Latex,
}

/// The plain-text form of `f`.
pub fn plain(f: &SymRational) -> String {
    render(f, Style::Plain)
}

/// The LaTeX form of `f`.
pub fn latex(f: &SymRational) -> String {
    render(f, Style::Latex)
}

/// The plain-text form of a polynomial.
pub fn poly_plain(p: &MultiPoly) -> String {
    join(&poly_pieces(p, Style::Plain, true))
}

fn render(f: &SymRational, style: Style) -> String {
    if f.is_zero() {
        return "0".to_string();
    }
    if let Some((dm, dc)) = f.den().as_term() {
        let ds = dm.exponent(S) as i64;
        let pm = dm.without(S);
        let inv = Rational::one() / dc;
        let groups = f.num().coefficients_in(S);
        let mut order: Vec<i64> = (0..groups.len() as i64)
            .filter(|k| !groups[*k as usize].is_zero())
            .map(|k| k - ds)
            .collect();
        order.sort_by_key(|e| if *e >= 0 { (0, *e) } else { (1, -*e) });
        let mut pieces = Vec::new();
        for e in order {
            let g = groups[(e + ds) as usize].scale(&inv);
            // Each printed term is in lowest terms: a parameter that divides the whole group
            // and the denominator is cancelled (`C1*L1*s/C1` is `L1*s`).
            let common = g.monomial_content().gcd(&pm);
            let g = g.div_monomial(&common).unwrap_or(g);
            let pm = pm.div(&common).unwrap_or_else(|| pm.clone());
            pieces.extend(group_pieces(&g, &pm, e, style));
        }
        return join(&pieces);
    }
    let n = join(&poly_pieces(f.num(), style, false));
    let d = join(&poly_pieces(f.den(), style, false));
    match style {
        Style::Plain => format!("({n})/({d})"),
        Style::Latex => format!("\\frac{{{n}}}{{{d}}}"),
    }
}

/// The terms of a sum as signed strings (each begins with `-` when negative).
fn join(pieces: &[String]) -> String {
    if pieces.is_empty() {
        return "0".to_string();
    }
    let mut out = String::new();
    for (i, p) in pieces.iter().enumerate() {
        if i == 0 {
            out.push_str(p);
        } else if let Some(rest) = p.strip_prefix('-') {
            out.push_str(" - ");
            out.push_str(rest);
        } else {
            out.push_str(" + ");
            out.push_str(p);
        }
    }
    out
}

/// A polynomial collected by powers of `s` (descending unless `ascending`).
fn poly_pieces(p: &MultiPoly, style: Style, ascending: bool) -> Vec<String> {
    let groups = p.coefficients_in(S);
    let mut ks: Vec<usize> = (0..groups.len())
        .filter(|k| !groups[*k].is_zero())
        .collect();
    if !ascending {
        ks.reverse();
    }
    let mut out = Vec::new();
    for k in ks {
        out.extend(group_pieces(&groups[k], &Monomial::one(), k as i64, style));
    }
    out
}

/// The pieces of `(g / pm) * s^e`, where `g` and `pm` are free of `s`.
fn group_pieces(g: &MultiPoly, pm: &Monomial, e: i64, style: Style) -> Vec<String> {
    if let Some((m, c)) = g.as_term() {
        return vec![term(c, &m, pm, e, style)];
    }
    if e == 0 && pm.is_one() {
        return g
            .terms()
            .map(|(m, c)| term(c, &m, &Monomial::one(), 0, style))
            .collect();
    }
    let inner = join(
        &g.terms()
            .map(|(m, c)| term(c, &m, &Monomial::one(), 0, style))
            .collect::<Vec<_>>(),
    );
    let mut numer: Vec<(String, u32)> = Vec::new();
    let mut denom: Vec<(String, u32)> = pm.factors().to_vec();
    if e > 0 {
        numer.push((S.to_string(), e as u32));
    } else if e < 0 {
        denom.push((S.to_string(), (-e) as u32));
    }
    match style {
        Style::Plain => {
            let mut out = format!("({inner})");
            if !numer.is_empty() {
                out.push('*');
                out.push_str(&factors_plain(&numer));
            }
            if !denom.is_empty() {
                out.push('/');
                out.push_str(&wrap_plain(&denom));
            }
            vec![out]
        }
        Style::Latex => {
            let mut top = format!("\\left({inner}\\right)");
            if !numer.is_empty() {
                top.push(' ');
                top.push_str(&factors_latex(&numer));
            }
            if denom.is_empty() {
                vec![top]
            } else {
                vec![format!("\\frac{{{top}}}{{{}}}", factors_latex(&denom))]
            }
        }
    }
}

/// One term `c * m * s^e / pm` as a signed string.
fn term(c: &Rational, m: &Monomial, pm: &Monomial, e: i64, style: Style) -> String {
    let mut numer: Vec<(String, u32)> = m.factors().to_vec();
    let mut denom: Vec<(String, u32)> = pm.factors().to_vec();
    if e > 0 {
        numer.push((S.to_string(), e as u32));
    } else if e < 0 {
        denom.push((S.to_string(), (-e) as u32));
    }
    let negative = c.is_negative();
    let a = c.abs();
    let (cn, cd) = (a.numer().clone(), a.denom().clone());
    let sign = if negative { "-" } else { "" };
    match style {
        // A fraction in front of names is written as the exact polynomials write it,
        // `(8529/5000)*L*s^6` (as `(8529/5000)*s^5` in `Poly`'s form), so that one coefficient
        // reads the same whether the function is symbolic or exact.
        Style::Plain if !numer.is_empty() && !cd.is_one() => {
            let top = format!("({cn}/{cd})*{}", factors_plain(&numer));
            match denom.len() {
                0 => format!("{sign}{top}"),
                1 => format!("{sign}{top}/{}", factors_plain(&denom)),
                _ => format!("{sign}{top}/({})", factors_plain(&denom)),
            }
        }
        Style::Plain => {
            let mut top = String::new();
            let unit = cn.is_one();
            if !unit || numer.is_empty() {
                top.push_str(&cn.to_string());
            }
            if !numer.is_empty() {
                if !top.is_empty() {
                    top.push('*');
                }
                top.push_str(&factors_plain(&numer));
            }
            let den_num = !cd.is_one();
            if denom.is_empty() && !den_num {
                return format!("{sign}{top}");
            }
            let mut b = String::new();
            if den_num {
                b.push_str(&cd.to_string());
            }
            if !denom.is_empty() {
                if den_num {
                    b.push('*');
                }
                b.push_str(&factors_plain(&denom));
            }
            if b.contains('*') {
                format!("{sign}{top}/({b})")
            } else {
                format!("{sign}{top}/{b}")
            }
        }
        Style::Latex => {
            let mut top = String::new();
            if !cn.is_one() || numer.is_empty() {
                top.push_str(&cn.to_string());
            }
            if !numer.is_empty() {
                if !top.is_empty() {
                    top.push_str(" \\, ");
                }
                top.push_str(&factors_latex(&numer));
            }
            if denom.is_empty() && cd.is_one() {
                return format!("{sign}{top}");
            }
            let mut b = String::new();
            if !cd.is_one() {
                b.push_str(&cd.to_string());
            }
            if !denom.is_empty() {
                if !b.is_empty() {
                    b.push_str(" \\, ");
                }
                b.push_str(&factors_latex(&denom));
            }
            format!("{sign}\\frac{{{top}}}{{{b}}}")
        }
    }
}

fn factors_plain(f: &[(String, u32)]) -> String {
    f.iter()
        .map(|(n, e)| {
            if *e == 1 {
                n.clone()
            } else {
                format!("{n}^{e}")
            }
        })
        .collect::<Vec<_>>()
        .join("*")
}

fn wrap_plain(f: &[(String, u32)]) -> String {
    let t = factors_plain(f);
    if f.len() > 1 {
        format!("({t})")
    } else {
        t
    }
}

fn factors_latex(f: &[(String, u32)]) -> String {
    f.iter()
        .map(|(n, e)| {
            let name = latex_name(n);
            if *e == 1 {
                name
            } else {
                format!("{name}^{{{e}}}")
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A parameter name in LaTeX: `Js` as `J_{s}`, `B1` as `B_{1}`, `s` as `s`.
pub fn latex_name(n: &str) -> String {
    if n.contains('.') || n.contains('_') || !n.is_ascii() {
        return format!("\\mathrm{{{}}}", n.replace('_', "\\_"));
    }
    let mut chars = n.chars();
    match chars.next() {
        None => String::new(),
        Some(first) => {
            let rest: String = chars.collect();
            if rest.is_empty() {
                first.to_string()
            } else {
                format!("{first}_{{{rest}}}")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::SymRational;

    fn v(n: &str) -> SymRational {
        SymRational::var(n)
    }

    #[test]
    fn collects_by_powers_of_s() {
        let s = SymRational::s();
        let zp = v("B1")
            .add(&v("B2"))
            .add(&v("Js").add(&v("Jm")).mul(&s))
            .add(&v("kh").div(&s).unwrap());
        assert_eq!(plain(&zp), "B1 + B2 + (Jm + Js)*s + kh/s");
        assert_eq!(
            latex(&zp),
            "B_{1} + B_{2} + \\left(J_{m} + J_{s}\\right) s + \\frac{k_{h}}{s}"
        );
        assert_eq!(plain(&s.div(&v("K")).unwrap()), "s/K");
        assert_eq!(
            plain(&SymRational::int(-3).div(&s.mul(&s)).unwrap()),
            "-3/s^2"
        );
        let tf = s.div(&s.mul(&s).add(&SymRational::int(2))).unwrap();
        assert_eq!(plain(&tf), "(s)/(s^2 + 2)");
        assert_eq!(
            plain(&SymRational::constant(crate::number::ratio(1, 2))),
            "1/2"
        );
    }

    #[test]
    fn terms_are_in_lowest_terms() {
        // The z form of a series inductor and shunt capacitor: (C1*L1*s^2 + 1)/(C1*s).
        let s = SymRational::s();
        let z = v("C1")
            .mul(&v("L1"))
            .mul(&s)
            .mul(&s)
            .add(&SymRational::one())
            .div(&v("C1").mul(&s))
            .unwrap();
        assert_eq!(plain(&z), "L1*s + 1/(C1*s)");
        assert_eq!(latex(&z), "L_{1} s + \\frac{1}{C_{1} s}");
        // A group with a common parameter: (a*K + b*K)*s / (K*R) is (a + b)*s/R.
        let g = v("a")
            .add(&v("b"))
            .mul(&v("K"))
            .mul(&s)
            .add(&SymRational::one())
            .div(&v("K").mul(&v("R")))
            .unwrap();
        assert_eq!(plain(&g), "1/(K*R) + (a + b)*s/R");
    }

    #[test]
    fn fractions_before_names_read_as_in_exact_polynomials() {
        // `Poly` prints (8529/5000)*s^5; a symbolic term with the same coefficient reads alike.
        let s = SymRational::s();
        let c = SymRational::constant(Rational::new(8529.into(), 5000.into()));
        let t = c.mul(&v("L")).mul(&s);
        assert_eq!(plain(&t), "(8529/5000)*L*s");
        assert_eq!(plain(&t.div(&v("R")).unwrap()), "(8529/5000)*L*s/R");
        let neg = t.neg();
        assert_eq!(plain(&neg), "-(8529/5000)*L*s");
        // A constant over names keeps its fraction in one piece.
        let k = c.div(&v("R")).unwrap();
        assert_eq!(plain(&k), "8529/(5000*R)");
    }
}
