//! Synthesis of the unknown impedance from a desired response (layer 5).
//!
//! Given a chain of two-port sections with exactly one unknown element (a series impedance or a
//! shunt admittance, anywhere in the chain) and the desired function for one entry of one
//! canonical form, [`solve`] finds the unknown exactly: every entry of the chain matrix is affine
//! in the unknown, so the condition is one linear equation over the field of rational functions
//! ([`solve`](mod@solve) has the derivation). Desired responses are built from the natural response
//! and the specification functions of [`spec`] (gains, lead-lag, the band reject of eq. 39). The
//! report's flagship is [`flagship`]; [`pfe`] expands a result in partial fractions and splits it
//! into passive and active terms (appendix C.3).
//!
//! Everything here is exact over [`Rational`](crate::number::Rational); the only floats are the
//! residues of denominator factors that do not split over `Q` (said so in the expansion).
//!
//! # References
//! - The report, appendix C; NOTES.md.
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill 1963.

pub mod flagship;
pub mod pfe;
pub mod render;
pub mod solve;
pub mod spec;

pub use flagship::{eq44_literal, synthesize_actuator, FlagshipParameters, FlagshipSynthesis};
pub use pfe::{partial_fractions, split_passive, PartialFractions, PassiveSplit, PfeTerm};
pub use solve::{solve, Section, Solution, SynthesisError, Target, UnknownKind};
pub use spec::{gain, lead_lag, BandReject, SpecError};
