//! Polynomials and rational functions in `s`, exact and floating (layer 1).

pub mod realroot;
