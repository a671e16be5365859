//! The fewest-element transformerless network for a low-degree positive-real impedance
//! (`realize Z form minimal`).
//!
//! The search enumerates every two-terminal network of `R`, `L`, `C` elements up to a size
//! limit ([`MinimalOptions::max_elements`], 6 by default): the series-parallel trees and the
//! networks with Wheatstone bridges (a five-element bridge, a bridge with one arm of two
//! elements, a bridge in series or parallel with one element), each once up to isomorphism
//! ([`topology`]: canonical forms with sorted members, no two elements of one kind directly in
//! series or parallel). In the mechanical reading (`crate::domain`, force-velocity analogy) `R`
//! is a damper, `L` an inerter (`Z = b s`) and `C` a spring (`Z = k / s`); the force-current
//! analogy maps the inerter to a capacitor, but elements are counted in the mechanical domain,
//! so the inerters counted are the canonical inductances.
//!
//! For a target `Z = n / d` in lowest terms, of degree `k = max(deg n, deg d)`, a topology is
//! **excluded exactly** when
//! 1. its generic McMillan degree is below `k` (a network's degree is at most its number of
//!    reactive elements, fewer with capacitor loops or inductor cut sets);
//! 2. its exponents at `s = 0` and `s = inf` differ from the target's (they do not depend on the
//!    positive values: [`Topology::orders`]);
//! 3. its impedance pair `(N, D)` (over the common denominator of the element impedances) has
//!    degree `k` and a different set of nonzero coefficients from `(n, d)`: then `N / D = n / d`
//!    forces `(N, D) = lambda (n, d)`, and every coefficient of `N`, `D` is a positive polynomial
//!    in the values, zero for all values or for none ([`Topology::pattern`]).
//!
//! The others are solved for their values numerically ([`solve`]: Levenberg-Marquardt on the
//! logarithms of the scaled values, from several deterministic starts, `f64`), and every
//! candidate is **verified** exactly: each value is recovered as a rational by continued
//! fractions and the network's impedance recomputed exactly ([`Network::impedance_pair`] through
//! [`crate::realization::verify`] for a series-parallel network, the bridge formula over the
//! rationals otherwise); where that is not exact the values are the `f64` results, converted
//! exactly, and the network is accepted when the relative coefficient error
//! ([`crate::realization::coefficient_error`]) is at most [`APPROXIMATE_TOLERANCE`] `= 1e-12`, as
//! for every other realization. Nothing unverified is reported.
//!
//! **Families.** When the Jacobian at a solution is rank deficient by one (more elements than
//! independent equations), the solutions form a curve: it is traced by continuation in the value
//! with the largest tangent component, the positive range reached is reported, and the member
//! with the smallest spread (the sum over kinds of `ln(max/min)`) is the alternative shown.
//!
//! **Ranking** ([`Prefer`]): fewest elements, then fewest inerters (or the count the preference
//! names), then the smallest spread. **Minimality** is "proven" when every topology of the
//! searched class with fewer elements than the best is excluded by the exact tests above or
//! its coefficient equations are proven to have no positive solution by exact elimination over
//! the rationals ([`proof`]: resultants down to a nonzero constant, a polynomial of one sign, or
//! a polynomial in one value without a positive root), and "not proven" when some smaller
//! topology was only rejected by the numerical solver. The search
//! runs size by size and stops after the first size with a realization (unless
//! [`MinimalOptions::all_sizes`]); its cost (starts times elements squared, summed over the
//! topologies to solve) is bounded by [`crate::limits::MAX_MINIMAL_SEARCH_COST`]: a size whose cost
//! would pass it is not searched and the report says the search was cut short.
//!
//! # References
//! - M. C. Smith, "Synthesis of mechanical networks: the inerter", IEEE TAC 47 (2002).
//! - J. Z. Jiang and M. C. Smith, "Regular positive-real functions and five-element network
//!   synthesis for electrical and mechanical networks", IEEE TAC 56 (2011).
//! - M. Z. Q. Chen, K. Wang, et al., "Realizations of biquadratic impedances as five-element
//!   bridge networks", IEEE TCAS-I 64 (2017).
//! - E. L. Ladenheim, "A synthesis of biquadratic impedances", MS thesis, Polytechnic Institute
//!   of Brooklyn (1948); T. H. Hughes, A. Morelli, M. C. Smith, on Ladenheim's catalogue.

pub mod catalogue;
pub mod proof;
mod render;
mod search;
pub mod solve;
pub mod topology;

pub use render::report_text;
pub use search::{minimal, minimal_realization};
pub use topology::Topology;

use crate::methods::PREFER_NAMES;
use crate::realization::{Network, APPROXIMATE_TOLERANCE};
use serde::Serialize;
use std::fmt;

/// What the ranking prefers after the number of elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Prefer {
    /// Fewest inerters (canonical `L`), then the smallest spread (the default: an inerter is
    /// the most expensive part).
    #[default]
    Inerters,
    /// Fewest reactive elements (inerters and springs), then the smallest spread.
    Reactive,
    /// Fewest springs (canonical `C`), then the smallest spread.
    Springs,
    /// Fewest dampers (canonical `R`), then the smallest spread.
    Dampers,
    /// The smallest spread of values.
    Spread,
}

impl Prefer {
    /// Every preference with its name (the names of [`crate::methods::PREFER_NAMES`]).
    pub const NAMES: [(&'static str, Prefer); 5] = [
        (PREFER_NAMES[0], Prefer::Inerters),
        (PREFER_NAMES[1], Prefer::Reactive),
        (PREFER_NAMES[2], Prefer::Springs),
        (PREFER_NAMES[3], Prefer::Dampers),
        (PREFER_NAMES[4], Prefer::Spread),
    ];

    /// Reads a name of [`Prefer::NAMES`].
    pub fn parse(text: &str) -> Result<Prefer, String> {
        Prefer::NAMES
            .iter()
            .find(|(n, _)| *n == text)
            .map(|(_, p)| *p)
            .ok_or_else(|| {
                format!(
                    "unknown preference `{text}`: the preferences are {}",
                    Prefer::NAMES.map(|(n, _)| n).join(", ")
                )
            })
    }

    /// The name.
    pub fn name(self) -> &'static str {
        Prefer::NAMES
            .iter()
            .find(|(_, p)| *p == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
}

/// The options of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct MinimalOptions {
    /// The largest number of elements searched (at most [`MAX_ELEMENTS`]).
    pub max_elements: usize,
    /// Whether networks with bridges are searched.
    pub bridges: bool,
    /// The ranking after the number of elements.
    pub prefer: Prefer,
    /// Search every size up to `max_elements` (not only up to the first size that succeeds).
    pub all_sizes: bool,
    /// Starting points of the numerical solver for each topology.
    pub starts: usize,
}

impl Default for MinimalOptions {
    fn default() -> Self {
        MinimalOptions {
            max_elements: 6,
            bridges: true,
            prefer: Prefer::Inerters,
            all_sizes: false,
            starts: 6,
        }
    }
}

/// The most elements the catalogue enumerates.
pub const MAX_ELEMENTS: usize = 6;

/// One element value of an alternative.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Value {
    /// The element's name in the topology's label (`R1`, `L2`, `C1`).
    pub name: String,
    /// `R`, `L` or `C`.
    pub kind: &'static str,
    /// The value (ohm, henry, farad in the canonical reading), at full precision.
    pub value: f64,
    /// The exact value (`3/2`) when it is known exactly.
    pub exact: Option<String>,
}

/// A one-parameter family of solutions of one topology.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Family {
    /// The dimension of the family (the number of free values).
    pub dimension: usize,
    /// The value traced as the free parameter (one-parameter families).
    pub parameter: Option<String>,
    /// The range of the free parameter reached with every value positive and finite (traced
    /// numerically: an end where a value tends to zero or infinity is approached, not reached).
    pub range: Option<(f64, f64)>,
}

/// How an alternative was verified.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// `exact` (the impedance recomputed from rational values equals the target) or
    /// `tolerance` (the relative coefficient error is at most `tolerance`).
    pub kind: &'static str,
    /// The relative coefficient error (zero when exact).
    pub relative_error: f64,
    /// The bound it was held to (zero when exact).
    pub tolerance: f64,
}

/// One verified realization.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alternative {
    /// The topology with numbered elements, such as `R1 + (L1 || (R2 + C1))`.
    pub topology: String,
    /// The index of the topology in the catalogue of its size (`docs/minimal.md`).
    pub catalogue_index: usize,
    /// The number of elements.
    pub elements: usize,
    /// Dampers (`R`).
    pub dampers: usize,
    /// Springs (`C`).
    pub springs: usize,
    /// Inerters (`L`).
    pub inerters: usize,
    /// Whether the network has a bridge (then it is listed, not drawn).
    pub bridge: bool,
    /// The element values in the order of the topology's names.
    pub values: Vec<Value>,
    /// The spread: the sum over kinds of `ln(max / min)` of the values.
    pub spread: f64,
    /// The family the solution belongs to, if the solutions are not isolated.
    pub family: Option<Family>,
    /// How it was verified.
    pub check: Check,
    /// The network (series-parallel alternatives only).
    #[serde(skip)]
    pub network: Option<Network>,
}

/// What the search established about minimality.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Minimality {
    /// `proven` or `not proven`.
    pub status: &'static str,
    /// The statement in words, with the class searched.
    pub statement: String,
    /// The topologies with fewer elements than the best excluded by the exact tests (degree,
    /// behaviour at `s = 0` and `s = inf`, coefficient pattern).
    pub excluded_by_tests: usize,
    /// The smaller topologies that pass those tests and whose coefficient equations exact
    /// elimination proves to have no positive solution, each with its certificate.
    pub refuted: Vec<Refutation>,
    /// The smaller topologies rejected by the numerical solver only (no exact proof).
    pub unrefuted: Vec<String>,
}

/// A smaller topology proven unable to realize the function ([`proof`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Refutation {
    /// The topology with numbered elements.
    pub topology: String,
    /// Its number of elements.
    pub elements: usize,
    /// Why its coefficient equations have no positive solution.
    pub certificate: proof::Certificate,
}

/// The topologies of one size: how many there are, how many the exact tests excluded, how many
/// were solved numerically, how many realize the target.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SizeSummary {
    /// The number of elements.
    pub elements: usize,
    /// Topologies of this size in the catalogue.
    pub topologies: usize,
    /// Excluded by the exact tests (degree, behaviour at 0 and infinity, coefficient pattern).
    pub excluded: usize,
    /// Solved numerically.
    pub solved: usize,
    /// Realizations found (distinct topologies).
    pub found: usize,
    /// Whether this size was skipped by the cost limit.
    pub skipped: bool,
}

/// The result of the search.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MinimalReport {
    /// The degree of the target in lowest terms.
    pub degree: usize,
    /// The preference used by the ranking.
    pub prefer: Prefer,
    /// The largest size searched and whether bridges were included.
    pub max_elements: usize,
    /// Whether networks with bridges were searched.
    pub bridges: bool,
    /// Every verified alternative, best first.
    pub alternatives: Vec<Alternative>,
    /// The index of the best alternative (0) and of the best series-parallel one (drawn).
    pub best_series_parallel: Option<usize>,
    /// What is known about minimality.
    pub minimality: Minimality,
    /// The summary per size.
    pub sizes: Vec<SizeSummary>,
    /// The cost spent (the unit of [`crate::limits::MAX_MINIMAL_SEARCH_COST`]).
    pub cost: usize,
    /// Whether the cost limit cut the search short.
    pub cut_short: bool,
}

impl MinimalReport {
    /// The best alternative.
    pub fn best(&self) -> &Alternative {
        &self.alternatives[0]
    }
}

/// Why the search failed.
#[derive(Debug, Clone, PartialEq)]
pub enum MinimalError {
    /// The zero function (a short circuit).
    ZeroFunction,
    /// The function is not positive real (the reason of `crate::passivity`).
    NotPositiveReal {
        /// The reason.
        reason: String,
    },
    /// The options ask for more than the catalogue holds.
    TooManyElements {
        /// The size asked for.
        asked: usize,
    },
    /// Even the smallest size that could realize the function costs more than the limit.
    TooCostly(crate::limits::LimitExceeded),
    /// No network of the searched class realizes the function.
    NothingFound {
        /// The largest size searched.
        max_elements: usize,
        /// Whether the cost limit cut the search short.
        cut_short: bool,
        /// Why, in words (a degree above the size, or no solution found).
        detail: String,
    },
}

impl fmt::Display for MinimalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MinimalError::ZeroFunction => {
                write!(f, "the zero function is a short circuit and has no elements")
            }
            MinimalError::NotPositiveReal { reason } => {
                write!(f, "the function is not positive real: {reason}")
            }
            MinimalError::TooManyElements { asked } => write!(
                f,
                "the minimal search enumerates networks of at most {MAX_ELEMENTS} elements, not {asked}"
            ),
            MinimalError::TooCostly(l) => write!(f, "{l}"),
            MinimalError::NothingFound {
                max_elements,
                cut_short,
                detail,
            } => {
                write!(
                    f,
                    "no series-parallel or bridge network of at most {max_elements} elements realizes the function ({detail})"
                )?;
                if *cut_short {
                    write!(
                        f,
                        "; the search was cut short by `cauer::limits::MAX_MINIMAL_SEARCH_COST`"
                    )?;
                }
                write!(
                    f,
                    "; a canonical form (`form ladder`, `form bott_duffin`, `form auto`) realizes every positive-real function"
                )
            }
        }
    }
}

impl std::error::Error for MinimalError {}

/// The bound on the relative coefficient error of an alternative with rounded values.
pub const TOLERANCE: f64 = APPROXIMATE_TOLERANCE;

#[cfg(test)]
mod tests;
