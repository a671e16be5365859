//! cauer: network synthesis from bond graphs and two-port chains.
//!
//! From a model (a `.bg` file or an expression) cauer derives transmission matrices, solves for an
//! unknown impedance that makes a system meet a desired response, proves or refutes passivity with
//! an exact certificate, reduces the order, and realizes the result as a mechanical (translational
//! or rotational) or electrical network. See `ARCHITECTURE.md` for the layers.
//!
//! # Example
//!
//! The input impedance of a third-order Butterworth ladder over a 1-ohm load,
//! `Z(s) = (2 s^3 + 2 s^2 + 2 s + 1) / (2 s^2 + 2 s + 1)`, is proven positive real and realized
//! as a ladder, exactly (big rationals throughout):
//!
//! ```
//! use cauer::number::rat;
//! use cauer::passivity::is_positive_real;
//! use cauer::poly::{Poly, RationalFunction};
//! use cauer::realization::{realize, Method};
//!
//! let z = RationalFunction::new(
//!     Poly::from_descending(vec![rat(2), rat(2), rat(2), rat(1)]),
//!     Poly::from_descending(vec![rat(2), rat(2), rat(1)]),
//! )
//! .unwrap();
//! // An exact certificate: no right-half-plane pole, Re Z(jw) >= 0 for every w.
//! let report = is_positive_real(&z);
//! assert!(report.positive_real);
//! // A continued fraction about infinity: L = 1, C = 2, L = 1, R = 1.
//! let ladder = realize(&z, Method::Cauer1).unwrap();
//! assert_eq!(ladder.network.impedance().unwrap(), z);
//! assert_eq!(ladder.network.element_count(), 4);
//! ```

#![forbid(unsafe_code)]

pub mod bondgraph;
pub mod domain;
pub mod emit;
pub mod figures;
pub mod fit;
pub mod ide;
pub mod lang;
pub mod limits;
pub mod methods;
pub mod model;
pub mod number;
pub mod passivity;
pub mod plant;
pub mod plot;
pub mod poly;
pub mod published;
pub mod realization;
pub mod reduction;
pub mod sim;
pub mod symbolic;
pub mod synthesis;
pub mod twoport;

// The Rust blocks of the Markdown documentation run as doctests (`cargo test --doc`); the
// `.bg` blocks are checked by `tests/docs.rs`.

/// The Rust blocks of `README.md`.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoc;

/// The Rust blocks of `docs/library.md`.
#[cfg(doctest)]
#[doc = include_str!("../docs/library.md")]
pub struct LibraryDoc;

/// The Rust blocks of `docs/language.md`.
#[cfg(doctest)]
#[doc = include_str!("../docs/language.md")]
pub struct LanguageDoc;
