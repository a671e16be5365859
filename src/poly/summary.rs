//! [`FunctionData`]: the machine-readable description of an exact rational function, shared by
//! every JSON output that carries one.

use super::{Limit, RationalFunction};
use crate::number::{Rational, Scalar};
use serde::Serialize;

/// A limit of a function at `s = 0` or `s -> inf`: a number, or `"inf"`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum LimitData {
    /// A finite limit (the `f64` nearest the exact value).
    Finite(f64),
    /// An infinite limit, written `"inf"`.
    Infinite(&'static str),
}

impl From<&Limit<Rational>> for LimitData {
    fn from(l: &Limit<Rational>) -> Self {
        match l {
            Limit::Finite(v) => LimitData::Finite(v.to_f64()),
            Limit::Infinite => LimitData::Infinite("inf"),
        }
    }
}

/// An exact rational function `N(s)/D(s)` as data: its coefficients in descending powers of `s`,
/// exactly (as `"p/q"` strings) and as the nearest `f64` (serialized at full precision), its
/// degrees, properness, limits, and its poles and zeros (`f64`, `[re, im]`).
///
/// ```
/// use cauer::number::rat;
/// use cauer::poly::{FunctionData, Poly, RationalFunction};
/// let f = RationalFunction::new(
///     Poly::from_descending(vec![rat(2)]),
///     Poly::from_descending(vec![rat(3), rat(0)]),
/// )
/// .unwrap();
/// let d = FunctionData::new(&f);
/// assert_eq!(d.num_exact, vec!["2/3"]);
/// assert_eq!(d.num, vec![2.0 / 3.0]);
/// assert_eq!(d.poles, vec![[0.0, 0.0]]);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FunctionData {
    /// The function as text.
    pub expression: String,
    /// Numerator coefficients, descending, `f64`.
    pub num: Vec<f64>,
    /// Denominator coefficients, descending, `f64` (the denominator is monic).
    pub den: Vec<f64>,
    /// Numerator coefficients, descending, exact.
    pub num_exact: Vec<String>,
    /// Denominator coefficients, descending, exact.
    pub den_exact: Vec<String>,
    /// Degree of the numerator (`None` for the zero function).
    pub num_degree: Option<usize>,
    /// Degree of the denominator.
    pub den_degree: Option<usize>,
    /// Whether `deg N <= deg D`.
    pub proper: bool,
    /// Whether `deg N < deg D`.
    pub strictly_proper: bool,
    /// The value at `s = 0`.
    pub at_zero: LimitData,
    /// The limit at `s -> inf`.
    pub at_infinity: LimitData,
    /// The poles, `[re, im]`.
    pub poles: Vec<[f64; 2]>,
    /// The finite zeros, `[re, im]`.
    pub zeros: Vec<[f64; 2]>,
}

impl FunctionData {
    /// The description of `f`.
    pub fn new(f: &RationalFunction<Rational>) -> FunctionData {
        let dec = |c: &[Rational]| c.iter().map(|x| x.to_f64()).collect::<Vec<_>>();
        let exact = |c: &[Rational]| c.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        let pairs = |v: Vec<num_complex::Complex64>| v.iter().map(|z| [z.re, z.im]).collect();
        FunctionData {
            expression: f.to_string(),
            num: dec(&f.num().descending()),
            den: dec(&f.den().descending()),
            num_exact: exact(&f.num().descending()),
            den_exact: exact(&f.den().descending()),
            num_degree: f.num().degree(),
            den_degree: f.den().degree(),
            proper: f.is_proper(),
            strictly_proper: f.is_strictly_proper(),
            at_zero: LimitData::from(&f.at_zero()),
            at_infinity: LimitData::from(&f.at_infinity()),
            poles: pairs(f.poles()),
            zeros: pairs(f.zeros()),
        }
    }
}
