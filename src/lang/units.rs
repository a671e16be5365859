//! Units and dimensions: SI unit expressions as dimension vectors over (kg, m, s, A, rad), and
//! the dimension each bond-graph element must have in each energy domain.
//!
//! A unit expression such as `N*m*s/rad` is a product of symbols with integer powers; each symbol
//! is a vector of exponents over the base units kg, m, s, A and rad, and the expression's
//! dimension is the sum of its factors' vectors times their exponents. So
//! `N*m*s/rad = kg m^2 s^-1 rad^-1` while `N*s/m = kg s^-1`: a rotary damper and a translational
//! one differ.
//!
//! With effort e and flow f of a domain, and time s:
//!
//! | element | law | dimension |
//! |---|---|---|
//! | `R` | e = R f | e/f |
//! | `I` | e = I df/dt | e s/f |
//! | `C` | f = C de/dt | f s/e |
//! | `C ... stiffness k` | k = 1/C | e/(f s) |
//! | `Se`, `Sf` | | e, f |
//! | series section (impedance) | | e/f |
//! | shunt section (admittance) | | f/e |
//!
//! # The radian
//! The radian is dimensionless in SI (ISO 80000-3). cauer tracks its exponent, so that messages
//! show angular units and a rotary damper `N*m*s/rad` is a different vector from a translational
//! one, but two dimensions are *compatible* when their kg, m, s and A exponents agree, whatever
//! their rad exponents. This is what lets the moment of inertia be written `kg*m^2`, as every
//! datasheet does (strictly, J = torque / angular acceleration has unit `N*m*s^2/rad`), and lets
//! `B1 + Jm*s` add a damper in `N*m*s/rad` to an inertia in `kg*m^2` times `s`.
//!
//! Prefixed units (`mH`, `kN`) are not accepted: values are written in SI base or derived units
//! so that a number means the same thing everywhere (`2e-3 H`, not `2 mH`); the only exception is
//! the base unit `kg`.
//!
//! # References
//! - BIPM, *The International System of Units (SI)*, 9th edition, 2019.
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics*, Wiley, table of
//!   generalized variables by domain.

use super::ast::{Domain, ElementKind, Immittance, ParameterForm, Unit};
use std::fmt;
use std::ops::{Div, Mul};

/// The largest unit exponent a power may produce, `kg^1000`; beyond it a power is an error
/// ([`exponent_overflow`]) rather than a dimension left unchecked.
pub const MAX_UNIT_EXPONENT: i32 = 1000;

/// The diagnostic of a power whose unit exponent leaves the range of [`MAX_UNIT_EXPONENT`].
pub(crate) fn exponent_overflow(span: super::ast::Span) -> super::Diagnostic {
    super::Diagnostic::new(
        super::DiagnosticKind::UnitExponentTooLarge {
            limit: MAX_UNIT_EXPONENT,
        },
        span,
    )
    .with_hint("no physical quantity has such a unit; check the exponent")
}

/// `a * b` (when `mul`) or `a / b`: the dimension of a product or quotient.
pub(crate) fn product_dimension(mul: bool, a: Dimension, b: Dimension) -> Dimension {
    if mul {
        a * b
    } else {
        a / b
    }
}

/// Whether `expr` mentions a (simple) name for which `known` holds. Iterative, so that the cost
/// is linear and the stack flat whatever the shape of the tree.
pub(crate) fn mentions(expr: &super::ast::Expr, known: &dyn Fn(&str) -> bool) -> bool {
    use super::ast::ExprKind;
    let mut stack = vec![expr];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Number(_) => {}
            ExprKind::Name(p) => {
                if p.is_simple() && p.parts.first().is_some_and(|n| known(&n.name)) {
                    return true;
                }
            }
            ExprKind::Unary { operand, .. } => stack.push(operand),
            ExprKind::Binary { lhs, rhs, .. } => {
                stack.push(lhs);
                stack.push(rhs);
            }
            ExprKind::Call { .. } => {}
        }
    }
    false
}

/// A dimension: integer exponents over the base units kg, m, s, A and rad.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Dimension {
    /// Exponent of the kilogram.
    pub kg: i32,
    /// Exponent of the metre.
    pub m: i32,
    /// Exponent of the second.
    pub s: i32,
    /// Exponent of the ampere.
    pub a: i32,
    /// Exponent of the radian.
    pub rad: i32,
}

impl Dimension {
    /// The dimensionless vector.
    pub const NONE: Dimension = Dimension::new(0, 0, 0, 0, 0);
    /// Time, s: the dimension of 1/s, the Laplace variable's inverse.
    pub const TIME: Dimension = Dimension::new(0, 0, 1, 0, 0);

    /// The vector `kg^kg m^m s^s A^a rad^rad`.
    pub const fn new(kg: i32, m: i32, s: i32, a: i32, rad: i32) -> Dimension {
        Dimension { kg, m, s, a, rad }
    }

    /// The dimension raised to the integer power `n`, or `None` when an exponent would leave
    /// `-MAX_UNIT_EXPONENT..=MAX_UNIT_EXPONENT` (so that no later sum can saturate).
    pub fn powi(self, n: i32) -> Option<Dimension> {
        let p = |e: i32| {
            e.checked_mul(n)
                .filter(|x| x.unsigned_abs() <= MAX_UNIT_EXPONENT as u32)
        };
        Some(Dimension {
            kg: p(self.kg)?,
            m: p(self.m)?,
            s: p(self.s)?,
            a: p(self.a)?,
            rad: p(self.rad)?,
        })
    }

    /// The reciprocal dimension.
    pub fn recip(self) -> Dimension {
        Dimension::NONE / self
    }

    /// Whether `self` and `other` agree in kg, m, s and A (the radian is dimensionless in SI;
    /// see the module documentation).
    pub fn is_compatible(self, other: Dimension) -> bool {
        self.kg == other.kg && self.m == other.m && self.s == other.s && self.a == other.a
    }

    fn exponents(self) -> [(&'static str, i32); 5] {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("rad", self.rad),
        ]
    }
}

impl Mul for Dimension {
    type Output = Dimension;
    fn mul(self, o: Dimension) -> Dimension {
        Dimension {
            kg: self.kg.saturating_add(o.kg),
            m: self.m.saturating_add(o.m),
            s: self.s.saturating_add(o.s),
            a: self.a.saturating_add(o.a),
            rad: self.rad.saturating_add(o.rad),
        }
    }
}

impl Div for Dimension {
    type Output = Dimension;
    fn div(self, o: Dimension) -> Dimension {
        Dimension {
            kg: self.kg.saturating_sub(o.kg),
            m: self.m.saturating_sub(o.m),
            s: self.s.saturating_sub(o.s),
            a: self.a.saturating_sub(o.a),
            rad: self.rad.saturating_sub(o.rad),
        }
    }
}

impl fmt::Display for Dimension {
    /// Base units, positive powers first: `kg*m^2/(s*rad)`; `1` when dimensionless.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let term = |name: &str, e: i32| {
            if e == 1 {
                name.to_string()
            } else {
                format!("{name}^{e}")
            }
        };
        let num: Vec<String> = self
            .exponents()
            .iter()
            .filter(|(_, e)| *e > 0)
            .map(|(n, e)| term(n, *e))
            .collect();
        let den: Vec<String> = self
            .exponents()
            .iter()
            .filter(|(_, e)| *e < 0)
            .map(|(n, e)| term(n, -e))
            .collect();
        let num = if num.is_empty() {
            "1".to_string()
        } else {
            num.join("*")
        };
        match den.len() {
            0 => f.write_str(&num),
            1 => write!(f, "{num}/{}", den[0]),
            _ => write!(f, "{num}/({})", den.join("*")),
        }
    }
}

/// The unit symbols cauer knows, with their dimensions.
pub const UNIT_SYMBOLS: &[(&str, Dimension)] = &[
    ("kg", Dimension::new(1, 0, 0, 0, 0)),
    ("m", Dimension::new(0, 1, 0, 0, 0)),
    ("s", Dimension::new(0, 0, 1, 0, 0)),
    ("A", Dimension::new(0, 0, 0, 1, 0)),
    ("rad", Dimension::new(0, 0, 0, 0, 1)),
    ("N", Dimension::new(1, 1, -2, 0, 0)),
    ("J", Dimension::new(1, 2, -2, 0, 0)),
    ("W", Dimension::new(1, 2, -3, 0, 0)),
    ("Pa", Dimension::new(1, -1, -2, 0, 0)),
    ("V", Dimension::new(1, 2, -3, -1, 0)),
    ("Ohm", Dimension::new(1, 2, -3, -2, 0)),
    ("ohm", Dimension::new(1, 2, -3, -2, 0)),
    ("S", Dimension::new(-1, -2, 3, 2, 0)),
    ("H", Dimension::new(1, 2, -2, -2, 0)),
    ("F", Dimension::new(-1, -2, 4, 2, 0)),
    ("C", Dimension::new(0, 0, 1, 1, 0)),
    ("Wb", Dimension::new(1, 2, -2, -1, 0)),
    ("Hz", Dimension::new(0, 0, -1, 0, 0)),
];

/// The dimension of a unit symbol.
pub fn symbol_dimension(symbol: &str) -> Option<Dimension> {
    UNIT_SYMBOLS
        .iter()
        .find(|(name, _)| *name == symbol)
        .map(|(_, d)| *d)
}

/// If `symbol` is a known unit with an SI prefix (`mH`, `kN`, `um`), the unit without it.
pub fn strip_prefix(symbol: &str) -> Option<&'static str> {
    const PREFIXES: [&str; 11] = ["da", "G", "M", "k", "h", "d", "c", "m", "u", "µ", "n"];
    PREFIXES.iter().find_map(|p| {
        let rest = symbol.strip_prefix(p)?;
        UNIT_SYMBOLS
            .iter()
            .find(|(name, _)| *name == rest && *name != "kg")
            .map(|(name, _)| *name)
    })
}

/// Why a unit expression has no dimension.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UnitError {
    /// A symbol that is not in [`UNIT_SYMBOLS`], at index `factor` of the unit's factors.
    UnknownSymbol {
        /// Index of the offending factor.
        factor: usize,
    },
    /// An exponent so large the dimension overflows.
    Overflow {
        /// Index of the offending factor.
        factor: usize,
    },
}

impl std::fmt::Display for UnitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            UnitError::UnknownSymbol { factor } => {
                write!(
                    f,
                    "factor {} of the unit is not a known unit symbol",
                    factor + 1
                )
            }
            UnitError::Overflow { factor } => write!(
                f,
                "the exponent of factor {} of the unit overflows the dimension",
                factor + 1
            ),
        }
    }
}

impl std::error::Error for UnitError {}

/// The dimension of a unit expression.
pub fn unit_dimension(unit: &Unit) -> Result<Dimension, UnitError> {
    let mut d = Dimension::NONE;
    for (i, factor) in unit.factors.iter().enumerate() {
        let base =
            symbol_dimension(&factor.symbol.name).ok_or(UnitError::UnknownSymbol { factor: i })?;
        let powered = base
            .powi(factor.exponent)
            .ok_or(UnitError::Overflow { factor: i })?;
        d = d * powered;
    }
    Ok(d)
}

/// Effort and flow of a domain, with the units to suggest in messages.
struct DomainUnits {
    effort: Dimension,
    flow: Dimension,
    /// Units written as a user would: effort, flow, R, I, C, stiffness, impedance and
    /// admittance.
    names: [&'static str; 8],
}

fn domain_units(domain: Domain) -> DomainUnits {
    match domain {
        Domain::Translational => DomainUnits {
            effort: Dimension::new(1, 1, -2, 0, 0),
            flow: Dimension::new(0, 1, -1, 0, 0),
            names: ["N", "m/s", "N*s/m", "kg", "m/N", "N/m", "N*s/m", "m/(N*s)"],
        },
        Domain::Rotational => DomainUnits {
            effort: Dimension::new(1, 2, -2, 0, 0),
            flow: Dimension::new(0, 0, -1, 0, 1),
            names: [
                "N*m",
                "rad/s",
                "N*m*s/rad",
                "kg*m^2",
                "rad/(N*m)",
                "N*m/rad",
                "N*m*s/rad",
                "rad/(N*m*s)",
            ],
        },
        Domain::Electrical => DomainUnits {
            effort: Dimension::new(1, 2, -3, -1, 0),
            flow: Dimension::new(0, 0, 0, 1, 0),
            names: ["V", "A", "Ohm", "H", "F", "1/F", "Ohm", "S"],
        },
        Domain::Hydraulic => DomainUnits {
            effort: Dimension::new(1, -1, -2, 0, 0),
            flow: Dimension::new(0, 3, -1, 0, 0),
            names: [
                "Pa",
                "m^3/s",
                "Pa*s/m^3",
                "Pa*s^2/m^3",
                "m^3/Pa",
                "Pa/m^3",
                "Pa*s/m^3",
                "m^3/(Pa*s)",
            ],
        },
    }
}

/// A dimension as an engineer writes its unit: the name a domain gives it when one does
/// (`N*m*s/rad` for a rotational impedance, `Ohm`, `N*s/m`), else the base units
/// ([`Dimension`]'s `Display`, `kg/s`), and `1` when dimensionless.
pub fn unit_label(d: Dimension) -> String {
    if d == Dimension::NONE {
        return "1".into();
    }
    for domain in [
        Domain::Translational,
        Domain::Rotational,
        Domain::Electrical,
        Domain::Hydraulic,
    ] {
        let u = domain_units(domain);
        let t = Dimension::TIME;
        let dims = [
            u.effort,
            u.flow,
            u.effort / u.flow,
            u.effort * t / u.flow,
            u.flow * t / u.effort,
            u.effort / (u.flow * t),
            u.effort / u.flow,
            u.flow / u.effort,
        ];
        if let Some(k) = dims.iter().position(|x| *x == d) {
            return u.names[k].into();
        }
    }
    d.to_string()
}

/// What a value stands for, which fixes its expected dimension in a domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// An effort (a source `Se`).
    Effort,
    /// A flow (a source `Sf`).
    Flow,
    /// A resistance e/f (`R`).
    Resistance,
    /// An inertance e s/f (`I`).
    Inertance,
    /// A compliance f s/e (`C`).
    Compliance,
    /// A stiffness e/(f s) (`C ... stiffness`).
    Stiffness,
    /// An impedance e/f, a function of s (series section).
    Impedance,
    /// An admittance f/e, a function of s (shunt section).
    Admittance,
}

impl Quantity {
    /// What an element's parameter stands for; `None` for TF, GY and their modulated forms,
    /// whose modulus depends on the domains on either side.
    pub fn of_element(kind: ElementKind, form: ParameterForm) -> Option<Quantity> {
        Some(match (kind, form) {
            (ElementKind::EffortSource, _) => Quantity::Effort,
            (ElementKind::FlowSource, _) => Quantity::Flow,
            (ElementKind::Resistor, _) => Quantity::Resistance,
            (ElementKind::Inertia, _) => Quantity::Inertance,
            (ElementKind::Capacitor, ParameterForm::Standard) => Quantity::Compliance,
            (ElementKind::Capacitor, ParameterForm::Stiffness) => Quantity::Stiffness,
            (ElementKind::Unknown(Immittance::Impedance), _) => Quantity::Impedance,
            (ElementKind::Unknown(Immittance::Admittance), _) => Quantity::Admittance,
            _ => return None,
        })
    }

    /// The quantity in words, for messages (`a resistance`).
    pub fn describe(self) -> &'static str {
        match self {
            Quantity::Effort => "an effort",
            Quantity::Flow => "a flow",
            Quantity::Resistance => "a resistance",
            Quantity::Inertance => "an inertance",
            Quantity::Compliance => "a compliance",
            Quantity::Stiffness => "a stiffness",
            Quantity::Impedance => "an impedance",
            Quantity::Admittance => "an admittance",
        }
    }

    /// The quantity's name without article (`resistance`).
    pub fn noun(self) -> &'static str {
        let d = self.describe();
        d.split_once(' ').map_or(d, |(_, n)| n)
    }

    /// The dimension this quantity has in `domain`.
    pub fn dimension(self, domain: Domain) -> Dimension {
        let DomainUnits { effort, flow, .. } = domain_units(domain);
        let t = Dimension::TIME;
        match self {
            Quantity::Effort => effort,
            Quantity::Flow => flow,
            Quantity::Resistance | Quantity::Impedance => effort / flow,
            Quantity::Inertance => effort * t / flow,
            Quantity::Compliance => flow * t / effort,
            Quantity::Stiffness => effort / (flow * t),
            Quantity::Admittance => flow / effort,
        }
    }

    /// The unit of this quantity in `domain` as an engineer writes it (`N*m*s/rad`).
    pub fn unit_name(self, domain: Domain) -> &'static str {
        let names = domain_units(domain).names;
        match self {
            Quantity::Effort => names[0],
            Quantity::Flow => names[1],
            Quantity::Resistance => names[2],
            Quantity::Inertance => names[3],
            Quantity::Compliance => names[4],
            Quantity::Stiffness => names[5],
            Quantity::Impedance => names[6],
            Quantity::Admittance => names[7],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::ast::{Ident, Span, UnitFactor};

    fn unit(text: &str) -> Unit {
        // A tiny reader for `a*b^2/c` used only by these tests; the real one is the grammar.
        let mut factors = Vec::new();
        let mut sign = 1;
        for (i, part) in text.split_inclusive(['*', '/']).enumerate() {
            let (body, next) = match part.strip_suffix('*') {
                Some(b) => (b, 1),
                None => match part.strip_suffix('/') {
                    Some(b) => (b, -1),
                    None => (part, 1),
                },
            };
            let (sym, exp) = match body.split_once('^') {
                Some((s, e)) => (s, e.parse::<i32>().unwrap()),
                None => (body, 1),
            };
            if !(i == 0 && sym == "1") {
                factors.push(UnitFactor {
                    symbol: Ident {
                        name: sym.to_string(),
                        span: Span::default(),
                    },
                    exponent: sign * exp,
                    span: Span::default(),
                });
            }
            sign = next;
        }
        Unit {
            factors,
            span: Span::default(),
        }
    }

    fn dim(text: &str) -> Dimension {
        unit_dimension(&unit(text)).unwrap()
    }

    #[test]
    fn derived_units_reduce_to_base_units() {
        assert_eq!(dim("N*m*s/rad"), Dimension::new(1, 2, -1, 0, -1));
        assert_eq!(dim("N*s/m"), Dimension::new(1, 0, -1, 0, 0));
        assert_eq!(dim("kg*m^2"), Dimension::new(1, 2, 0, 0, 0));
        assert_eq!(dim("V/A"), dim("Ohm"));
        assert_eq!(dim("m^3/s"), Dimension::new(0, 3, -1, 0, 0));
        assert_eq!(dim("Ohm*s"), dim("H"));
        assert_eq!(dim("s/Ohm"), dim("F"));
        assert_eq!(dim("1/s"), dim("Hz"));
        assert_eq!(dim("Pa*m^2"), dim("N"));
    }

    #[test]
    fn rotary_and_translational_dampers_differ() {
        assert_ne!(dim("N*m*s/rad"), dim("N*s/m"));
        assert!(!dim("N*m*s/rad").is_compatible(dim("N*s/m")));
        // The radian alone does not make two dimensions incompatible.
        assert!(dim("N*m*s/rad").is_compatible(dim("N*m*s")));
    }

    #[test]
    fn element_dimensions_by_domain() {
        use Domain::*;
        use Quantity::*;
        for domain in Domain::ALL {
            let r = Resistance.dimension(domain);
            assert_eq!(Impedance.dimension(domain), r);
            assert_eq!(Admittance.dimension(domain), r.recip());
            assert_eq!(
                Stiffness.dimension(domain),
                Compliance.dimension(domain).recip()
            );
        }
        assert_eq!(Resistance.dimension(Rotational), dim("N*m*s/rad"));
        assert_eq!(Resistance.dimension(Electrical), dim("Ohm"));
        assert_eq!(Inertance.dimension(Electrical), dim("H"));
        assert_eq!(Compliance.dimension(Electrical), dim("F"));
        assert_eq!(Inertance.dimension(Translational), dim("kg"));
        assert_eq!(Compliance.dimension(Hydraulic), dim("m^3/Pa"));
        // The moment of inertia as datasheets write it is accepted (see the module docs).
        assert!(Inertance.dimension(Rotational).is_compatible(dim("kg*m^2")));
        assert!(Stiffness
            .dimension(Rotational)
            .is_compatible(dim("N*m/rad")));
        assert_eq!(Stiffness.dimension(Rotational), dim("N*m/rad"));
        // A rotary damper given in kg is not a resistance.
        assert!(!Resistance.dimension(Rotational).is_compatible(dim("kg")));
    }

    #[test]
    fn suggested_unit_names_have_the_right_dimension() {
        for domain in Domain::ALL {
            for q in [
                Quantity::Effort,
                Quantity::Flow,
                Quantity::Resistance,
                Quantity::Inertance,
                Quantity::Compliance,
                Quantity::Stiffness,
                Quantity::Impedance,
                Quantity::Admittance,
            ] {
                let name = q.unit_name(domain).replace(['(', ')'], "");
                // `rad/(N*m)` reads as rad/N/m once the parentheses go.
                let name = if name.contains("/N*m") {
                    name.replace("/N*m", "/N/m")
                } else {
                    name
                };
                let name = name.replace("/m*s", "/m/s").replace("/Pa*s", "/Pa/s");
                let name = name.replace("/N*s", "/N/s");
                assert!(
                    q.dimension(domain).is_compatible(dim(&name)),
                    "{q:?} in {domain:?} named {}",
                    q.unit_name(domain)
                );
            }
        }
    }

    #[test]
    fn dimensions_print_in_base_units() {
        assert_eq!(dim("N*m*s/rad").to_string(), "kg*m^2/(s*rad)");
        assert_eq!(dim("kg").to_string(), "kg");
        assert_eq!(Dimension::NONE.to_string(), "1");
        assert_eq!(dim("1/s").to_string(), "1/s");
    }

    #[test]
    fn prefixes_are_recognized_for_hints() {
        assert_eq!(strip_prefix("mH"), Some("H"));
        assert_eq!(strip_prefix("kN"), Some("N"));
        assert_eq!(strip_prefix("mm"), Some("m"));
        assert_eq!(strip_prefix("foo"), None);
    }
}
