//! The published values of the design report, in one table.
//!
//! cauer's flagship reproduces a design report on a submarine stern-plane actuator. Each number
//! that report prints and that cauer recomputes is listed here once, as the decimal text the
//! report prints (so it is read exactly, see [`crate::number::parse_decimal`]), with its
//! equation, the number of significant digits it is printed to, and a remark that says how far
//! the value can be trusted (the report is not self-consistent: see `docs/errata.md`, items E1
//! and E2).
//!
//! Nothing here is compared automatically. A `.bg` model asks for a comparison with a `compare`
//! step (`compare Za with report.eq44`), and the runner ([`crate::model`]) looks the reference
//! up by its key; the other layers use these values as data (the sea-state comparison of
//! [`crate::sim::sea_state`] takes the report's eq. 45 and eq. 53 as designs).

use crate::number::{parse_decimal, Rational};
use serde::Serialize;

/// One published number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Published {
    /// What it is, in the report's notation (`a4`, `b11`, `Hankel singular value 1`).
    pub quantity: &'static str,
    /// The value as printed, in SI units (exact decimal text).
    pub text: &'static str,
    /// The unit (empty for a pure number or a coefficient of mixed units).
    pub unit: &'static str,
}

impl Published {
    /// The value as the exact rational the printed decimal denotes.
    pub fn exact(&self) -> Rational {
        parse_decimal(self.text).expect("the table holds valid decimals")
    }

    /// The value as the nearest `f64`.
    pub fn value(&self) -> f64 {
        self.text.parse().expect("the table holds valid decimals")
    }
}

/// What a reference compares with: the kind of result a `compare` step must name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Subject {
    /// A rational function, compared coefficient by coefficient after normalizing both by the
    /// leading denominator coefficient (eq. 44, eq. 53).
    Function,
    /// The passive part of a function's partial fractions, `b11 + k12/(s + k12/b12)` (eq. 45).
    PassivePart,
    /// The Hankel singular values of a reduction (after eq. 51).
    HankelSingularValues,
    /// The element values of a realized ladder, dampers in order of size (eq. 54).
    Ladder,
    /// A constant (eq. 33).
    Constant,
}

/// A set of published values that belong together, with its equation and how to compare it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Reference {
    /// The key a `.bg` model names after `report.` (`eq44`).
    pub key: &'static str,
    /// The report's equation or section (`eq. 44`).
    pub equation: &'static str,
    /// What it compares with.
    pub subject: Subject,
    /// Significant digits the report prints.
    pub digits: u32,
    /// The values, in the order the comparison reads them.
    pub values: &'static [Published],
    /// How far the published values can be trusted, with the errata item behind it.
    pub remark: &'static str,
    /// Errata that apply where this reference is used (see `docs/errata.md`).
    pub errata: &'static [&'static str],
}

const fn p(quantity: &'static str, text: &'static str, unit: &'static str) -> Published {
    Published {
        quantity,
        text,
        unit,
    }
}

/// Every reference of the design report cauer knows.
pub const REFERENCES: &[Reference] = &[
    Reference {
        key: "eq33",
        equation: "eq. 33",
        subject: Subject::Constant,
        digits: 7,
        values: &[p("k_h", "88245.05", "N m/rad")],
        remark: "with the parameters of errata R5 (eq. 30 inverted)",
        errata: &["R1", "R5"],
    },
    Reference {
        key: "eq44",
        equation: "eq. 44",
        subject: Subject::Function,
        digits: 3,
        values: &[
            p("a4", "2.63e18", ""),
            p("a3", "3.42e19", ""),
            p("a2", "9.50e19", ""),
            p("a1", "4.55e19", ""),
            p("a0", "5.00e18", ""),
            p("b4", "1.55e13", ""),
            p("b3", "4.43e13", ""),
            p("b2", "4.72e13", ""),
            p("b1", "2.22e13", ""),
            p("b0", "3.87e12", ""),
        ],
        remark: "printed to 3 digits",
        errata: &["R3", "R4", "E4"],
    },
    Reference {
        key: "eq45",
        equation: "eq. 45",
        subject: Subject::PassivePart,
        digits: 3,
        values: &[
            p("b11", "1.70e5", "N m s/rad"),
            p("k12", "9.16e7", "N m/rad"),
            p("b12", "1.10e8", "N m s/rad"),
        ],
        remark: "passive part of C.3, printed to 3 digits",
        errata: &["E5"],
    },
    Reference {
        key: "hsv",
        equation: "after eq. 51",
        subject: Subject::HankelSingularValues,
        digits: 5,
        values: &[
            p("Hankel singular value 1", "1.5235e6", ""),
            p("Hankel singular value 2", "0.8543e6", ""),
            p("Hankel singular value 3", "0.0972e6", ""),
            p("Hankel singular value 4", "0.0026e6", ""),
        ],
        remark: "printed in units of 1e6 (errata E2); eq. 51 is 2 % off eq. 44 (errata E1)",
        errata: &["E1", "E2", "E3", "E8"],
    },
    Reference {
        key: "eq53",
        equation: "eq. 53",
        subject: Subject::Function,
        digits: 4,
        values: &[
            p("numerator s^2", "1.702e5", ""),
            p("numerator s^1", "2.192e6", ""),
            p("numerator s^0", "6.498e5", ""),
            p("denominator s^2", "1", ""),
            p("denominator s^1", "0.7527", ""),
            p("denominator s^0", "0.4306", ""),
        ],
        remark: "inherits eq. 51's 2 % (errata E1)",
        errata: &["E1", "E8"],
    },
    Reference {
        key: "eq54",
        equation: "eq. 54",
        subject: Subject::Ladder,
        digits: 3,
        values: &[
            p("b11", "1.70e5", "N s/m"),
            p("b21", "1.932e6", "N s/m"),
            p("b12", "4.36e6", "N s/m"),
            p("k12", "2.06e6", "N/m"),
            p("m21", "6.917e6", "kg"),
        ],
        remark: "inherits eq. 51's 2 % (errata E1)",
        errata: &["E1", "E6", "E7", "E9", "E10"],
    },
];

/// The reference with key `key` (`eq44`).
pub fn reference(key: &str) -> Option<&'static Reference> {
    REFERENCES.iter().find(|r| r.key == key)
}

/// The keys of every reference, for error messages.
pub fn keys() -> Vec<&'static str> {
    REFERENCES.iter().map(|r| r.key).collect()
}

/// The values of the reference `key` as `f64`, in table order.
///
/// # Panics
/// Only if `key` is not in [`REFERENCES`]; callers name keys of this table.
pub fn values(key: &str) -> Vec<f64> {
    reference(key)
        .unwrap_or_else(|| panic!("no published reference `{key}`"))
        .values
        .iter()
        .map(Published::value)
        .collect()
}

/// The errata items of `docs/errata.md`, each as a one-line summary, for reports that use a
/// reference.
pub const ERRATA: &[(&str, &str)] = &[
    ("R1", "the plant is `Zp = Jt s + B + k_h/s` with `k_h > 0` (the report writes `-Ko/s`)"),
    ("R3", "eq. 43 prints the band-reject function with `s` replaced by 1; eq. 39 is used"),
    ("R4", "`Za = Zp (1/BR - 1)`; its denominator is exactly `((s + 3/5)(s + 5/6))^2`"),
    ("R5", "eq. 30 is Hoerner's inverse lift-curve slope: `C_s = 1/c_h`"),
    ("E1", "eq. 44 and the C, D of eq. 51 disagree on `Za(0)` by about 2 %; eq. 52-54 inherit it"),
    ("E2", "\"G_error\" holds the Hankel singular values in units of 1e6; the bound of D.1 is an inequality"),
    ("E3", "A12 of eq. 51 is exactly `-2749/900 = -3.05444`, not `-3.055`"),
    ("E4", "the poles of eq. 44 are real and double (-3/5, -5/6); C.6's complex roots come from rounding"),
    ("E5", "eq. 45's quadratic terms are `r/(s-p)^2` terms of the double poles; eq. 46 has a `k22/k22` typo"),
    ("E6", "eq. 58 swaps names and inverts the scaling: behind a motor gyrator the port shows `K_T^2/Zred`"),
    ("E7", "the matrices called Z in eq. 55-57 are transmission matrices"),
    ("E8", "balanced truncation does not preserve positive realness in general; cauer tests the reduced model"),
    ("E9", "dampers are in N s/m (rotational: N m s/rad), not N/s"),
    ("E10", "eq. 54's `m21 s` acts on a relative acceleration: a two-terminal inerter, not a mass"),
];

/// The one-line summary of errata item `id` (`E2`).
pub fn erratum(id: &str) -> Option<&'static str> {
    ERRATA.iter().find(|(k, _)| *k == id).map(|(_, t)| *t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_parses_exactly_and_as_f64() {
        for r in REFERENCES {
            assert!(!r.values.is_empty(), "{}", r.key);
            for v in r.values {
                assert_eq!(crate::number::rational_to_f64(&v.exact()), v.value());
            }
            for e in r.errata {
                assert!(erratum(e).is_some(), "{} names unknown erratum {e}", r.key);
            }
        }
        let mut keys = keys();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), REFERENCES.len(), "keys are unique");
    }

    #[test]
    fn eq44_is_read_exactly() {
        let a4 = reference("eq44").unwrap().values[0].exact();
        assert_eq!(a4, parse_decimal("263e16").unwrap());
        assert_eq!(values("eq33"), vec![88245.05]);
    }
}
