//! Helpers shared by the integration tests of the realizations (`ngspice`, `tikz`,
//! `realization`): the flagship's reduced impedance and the rendering `cauer realize` does.

#![allow(dead_code)]

use cauer::number::{parse_decimal, Rational};
use cauer::poly::{Poly, RationalFunction};

/// Realizes a function in a domain and renders it, as `cauer realize` does.
pub use cauer::emit::realize_and_render as render;

/// Zred of the flagship, eq. 53, with its printed decimals taken exactly.
pub fn zred() -> RationalFunction<Rational> {
    let d = |s: &str| parse_decimal(s).unwrap();
    RationalFunction::new(
        Poly::from_descending(vec![d("1.702e5"), d("2.192e6"), d("6.498e5")]),
        Poly::from_descending(vec![d("1"), d("0.7527"), d("0.4306")]),
    )
    .unwrap()
}
