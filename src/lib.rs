//! cauer: network synthesis from bond graphs and two-port chains.
//!
//! From a model (a `.bg` file or an expression) cauer derives transmission matrices, solves for an
//! unknown impedance that makes a system meet a desired response, proves or refutes passivity with
//! an exact certificate, reduces the order, and realizes the result as a mechanical (translational
//! or rotational) or electrical network. See `ARCHITECTURE.md` for the layers.

#![forbid(unsafe_code)]

pub mod bondgraph;
pub mod cli;
pub mod domain;
pub mod emit;
pub mod lang;
pub mod number;
pub mod passivity;
pub mod plant;
pub mod plot;
pub mod poly;
pub mod realization;
pub mod reduction;
pub mod sim;
pub mod symbolic;
pub mod synthesis;
pub mod twoport;
