//! Resource limits on user input, in one place.
//!
//! Every command must finish in seconds and bounded memory on any input, or refuse it with a
//! located, named error before the work starts. These constants are the bounds; each check
//! names the constant it applies in its message, so that a user who really needs more knows
//! what to change (they are compile-time constants: raise one and rebuild).
//!
//! | limit | bounds | checked by |
//! |---|---|---|
//! | [`crate::lang::MAX_DEPTH`] | nesting of parentheses, `^` chains, unary minus | the parser |
//! | [`crate::lang::MAX_TREE_DEPTH`] | the depth of an expression's tree (long runs of `+` and `*` are balanced; a run of `-` or `/` alone such as `1-1-...-1` nests) | the parser |
//! | [`MAX_EXPONENT`] | the integer `n` of `x^n` | expression evaluation |
//! | [`MAX_DEGREE`] | the degree of any polynomial built from an expression, after expansion, in `s` or any parameter (so exponents after nesting: `((s^10)^10)^10`) | expression evaluation |
//! | [`MAX_TERMS`] | the number of terms of a multivariate polynomial, after expansion | expression evaluation |
//! | [`MAX_COEFFICIENT_BITS`] | the bits of any coefficient built from an expression (estimated before a power or product: `((10^1000)^1000)^1000`) | expression evaluation |
//! | [`MAX_CHAIN_SECTIONS`] | the sections of a chain after its sub-chains are expanded (counted before the expansion) | the checker, `bondgraph::elaborate` |
//! | [`MAX_BAND_REJECT_ORDER`] | the order `n` of the band reject of eq. 39 | `synthesis::BandReject`, `plant::BandReject` |
//! | [`MAX_SIMULATION_STEPS`] | integration steps and output samples of a simulation (its length, whichever option sets it: `--duration`, `--hold`, a surfacing's longest run, over the step or the sample interval) | `sim::maneuver::check_size`, `sim::sea_state::SeaState::check_size` |
//! | [`MAX_DECIMAL_EXPONENT`] | the exponent `e` of a literal `1.5e-7` | `number::parse_decimal` |
//! | [`MAX_SUGGESTION_WORK`] | the characters compared by the "did you mean" searches of one check, made only for the diagnostics shown (the others, and those past the budget, get the plain hint) | `lang::check` |
//! | [`MAX_REALIZATION_COST`] | the estimated cost of a realization method on a function (degree squared times the larger of degree and coefficient bits; Brune times 4, Bott-Duffin times `2^(n/2)`) | `realization::realize`, `realization::auto`, `domain::realize_in` |
//! | [`MAX_LADDER_ORDER`] | the order of a transfer function realized as a doubly terminated ladder | `realization::darlington` |
//! | [`MAX_ZERO_ORDERINGS`] | orderings of the finite transmission zeros tried by the ladder extraction | `realization::darlington` |
//! | [`MAX_TWOPORT_DEGREE`] | the degree of a chain's entries, predicted from its sections before the product | `cauer twoport`, `bondgraph::chain_transmission` |
//! | [`MAX_FIT_SAMPLES`] | frequency samples of a data file for `fit` | `fit::data` |
//! | [`MAX_DIAGNOSTICS_SHOWN`] | diagnostics reported for one source, as text or `--json` (the rest are counted: `... and N more`, `"omitted": N`) | `model::check`, `model::render_diagnostics` |
//! | [`MAX_FIT_ORDER`] | the number of poles of a vector fit | `fit::fit`, the `.bg` checker |
//! | [`MAX_DATA_BYTES`] | the size of a data file read for `fit` | the data sources of `cauer run` and `cauer fit` |
//! | [`MAX_FREQUENCY_POINTS`] | the points of a frequency sweep (`plot bode Z ... points N`) | the checker, `figures` |
//! | [`MAX_POLE_MULTIPLICITY`] | the multiplicity of a pole of an exact function to reduce, from its square-free decomposition | `reduction::exact_stability` |
//! | [`MAX_POSITIVITY_COST`] | the estimated cost (degree × max(degree, coefficient bits)) of an exact positive-real test | `passivity::check_positivity_cost`: `cauer passivity`, `pfe`, the runner's `check ... positive real` |
//! | [`MAX_PFE_COST`] | the estimated cost (degree × max(degree, coefficient bits)) of a partial-fraction expansion of a denominator with more than one distinct factor | `synthesis::partial_fractions` |
//! | [`MAX_MINIMAL_SEARCH_COST`] | the cost of `form minimal`'s search: over the sizes searched, the topologies left by the exact tests times the solver's starts times the elements squared | `realization::minimal::minimal` |
//! | [`MAX_MINIMAL_PROOF_TERMS`] | the terms held at once by the exact elimination that proves a smaller topology of `form minimal` cannot realize the function | `realization::minimal::proof` |
//! | [`MAX_STEP_HORIZON`] | the time span of a step response in seconds (`plot step Z to T`) | the checker, `figures` |

/// The largest multiplicity of a pole of an exact function given to the numerical reduction: an
/// `f64` state space of a pole of multiplicity `m` has eigenvalues scattered about it by about
/// `eps^(1/m)` relative (0.1 at `m = 16`), so a higher multiplicity is refused with this name
/// (`reduction::exact_stability`) rather than reduced as other poles than the function's.
pub const MAX_POLE_MULTIPLICITY: usize = 16;

/// The largest estimated cost of an exact positive-real test: the degree `n` of the function
/// times the larger of `n` and the bit size of its largest integer coefficient
/// (`passivity::positivity_cost`). The test's time grows about as the square of this estimate;
/// at this limit it takes about 2 s in a release build (`(s+1)^100/(s+2)^100`, cost 16,000,
/// about 1.2 s; `1/(s+1)^150`, cost 22,500, about 2.2 s; `(s+1)^200/(s+2)^200` over 20 s).
pub const MAX_POSITIVITY_COST: usize = 20_000;

/// The largest estimated cost of a partial-fraction expansion whose denominator has more than
/// one distinct factor: its degree `n` times the larger of `n` and the bit size of the largest
/// integer coefficient of numerator or denominator. The inverses modulo each factor power
/// (extended Euclid over `Q`) take about 2 s at this limit in a release build: three factors
/// `1/((s+1)^k*(s+2)^k*(s+3))` take 0.35 s at `k = 30` (cost about 5,000), 1.6 s at `k = 50`
/// (13,000), 6 s at `k = 70` (25,000). One repeated linear factor, such as `1/(s+1)^1000` or
/// `(s+1)^1000/(s+2)^1000`, is expanded by a Taylor shift and not limited.
pub const MAX_PFE_COST: usize = 15_000;

/// The largest cost of the search of `form minimal` (`realization::minimal`): summed over the
/// sizes searched, the number of topologies left by the exact tests times the starting points of
/// the numerical solver times the number of elements squared (each solver step evaluates the
/// network about `2 n` times and solves an `n x n` system). A size whose cost would pass the
/// limit is not searched (the report says the search was cut short; with nothing found before it
/// the search is refused). Measured in the test profile (opt-level 1) on a loaded 2-core
/// machine: the flagship's biquadratic over all networks of up to six elements costs 174,312
/// units and took 2.2 s (about 12 microseconds a unit); a release build is not yet measured.
pub const MAX_MINIMAL_SEARCH_COST: usize = 2_000_000;

/// The largest number of terms the exact proof of `form minimal` holds at once while it
/// eliminates the element values from one topology's coefficient equations
/// (`realization::minimal::proof`): past it that topology is left "not proven" (the search's
/// result does not change, only its minimality statement).
pub const MAX_MINIMAL_PROOF_TERMS: usize = 20_000;

/// The largest number of frequency points of a sweep.
pub const MAX_FREQUENCY_POINTS: usize = 100_000;

/// The longest step-response horizon in seconds.
pub const MAX_STEP_HORIZON: f64 = 1e6;

/// The largest exponent `n` accepted in `x^n` (before nesting; the result is bounded by
/// [`MAX_DEGREE`]).
pub const MAX_EXPONENT: u32 = 1000;

/// The largest degree of a polynomial built from an expression, in `s` or in any parameter,
/// after expansion. Exact arithmetic on polynomials of this degree takes well under a second;
/// their numerical roots about a second.
pub const MAX_DEGREE: usize = 1000;

/// The largest number of terms of a multivariate polynomial built from an expression.
pub const MAX_TERMS: usize = 20_000;

/// The largest size in bits of a coefficient (numerator or denominator) of any polynomial built
/// from an expression, about 30,000 decimal digits. It is estimated before the work: a power
/// `c^n` has `n` times the bits of `c`, a product at most the sum of its factors' bits (plus the
/// logarithm of the terms summed); results are checked after each operation. Exact work on
/// such numbers is fast when they are integers (`poly::qarith`), but every later exact stage
/// (normal forms, positive-real tests) runs gcds whose time grows with the square of the bits:
/// `((10^1000)^1000)^1000` would have 3.3e9 bits (400 MB, hours of work) and is refused at
/// once. To go further, raise this constant and rebuild.
pub const MAX_COEFFICIENT_BITS: u64 = 100_000;

/// The largest number of sections of one chain once its sub-chains (`chain NAME` inside a
/// chain) are expanded, counted from the chain declarations before any is expanded: sub-chains
/// that each cascade the previous one twice double the count each time (40 of them would be
/// 2^40 sections, terabytes). Each expanded section is evaluated and multiplied exactly, and
/// the product's degree is bounded by [`MAX_TWOPORT_DEGREE`]; this bounds the memory and the
/// work of the sections themselves (constant ones such as `tf 2` included). To go further,
/// raise it and rebuild.
pub const MAX_CHAIN_SECTIONS: u64 = 10_000;

/// The largest order `n` of the band-reject function `BR(s) = [...]^n` (degree `4 n`).
pub const MAX_BAND_REJECT_ORDER: u32 = 50;

/// The largest number of output samples of one simulation run (the duration divided by the
/// output step).
pub const MAX_SIMULATION_STEPS: usize = 2_000_000;

/// The largest number of diagnostics reported for one source (like gcc's `-fmax-errors`): the
/// first ones in source order are located, rendered and listed, as text or by
/// `cauer check --json`; the rest are only counted, in a closing line (`... and N more`) or the
/// report's `omitted`. The error and warning counts and the exit status count all of them.
pub const MAX_DIAGNOSTICS_SHOWN: usize = 100;

/// The largest magnitude of the exponent of a decimal literal (`1e-4000`). Exact values of
/// this size are still fast to work with; `f64` ends at 1e308.
pub const MAX_DECIMAL_EXPONENT: i64 = 4000;

/// The most work of the "did you mean" searches of one check, in characters of the candidate
/// names compared (each candidate costs its length plus one). A search compares a name with
/// every name of the model, so a search for each of 20,000 unknown names would be quadratic;
/// the searches are made only for the [`MAX_DIAGNOSTICS_SHOWN`] diagnostics reported, and
/// stop (the plain hint) once this budget is spent: about 0.1 s of work.
pub const MAX_SUGGESTION_WORK: usize = 4_000_000;

/// The largest estimated cost of a realization (`realization::cost::realization_cost`): with
/// `n` the degree and `b` the bit size of the largest coefficient scaled to coprime integers,
/// `n^2 max(n, b)` for Foster, Cauer and the ladder, four times that for Brune, and `2^(n/2)`
/// times that for Bott-Duffin (each of its cycles leaves two functions to realize). A method
/// over it is refused before any work (`auto` skips it and says so); lower the degree, round
/// the coefficients, or for Bott-Duffin use Brune. An LC impedance of degree 60 with 400-bit
/// coefficients costs 1.44e6; Bott-Duffin of degree 8 with 20-bit coefficients 2.0e4.
pub const MAX_REALIZATION_COST: usize = 4_000_000;

/// The largest order (denominator degree) of a transfer function realized as a doubly
/// terminated ladder: the spectral factor and the exact extraction grow with it.
pub const MAX_LADDER_ORDER: usize = 40;

/// The most orderings of the finite transmission zeros that the ladder extraction tries before
/// it gives up (zero shifting fails for some orders with a negative element).
pub const MAX_ZERO_ORDERINGS: usize = 720;

/// The largest degree of an entry of a chain of two-port sections, predicted from the sections
/// (the sum of their degrees) before the product is formed. The exact cascade normalizes every
/// entry by a gcd at each section: 100 sections of degree 1 take about a second.
pub const MAX_TWOPORT_DEGREE: usize = 120;

/// The largest number of frequency samples `fit` reads from one data file.
pub const MAX_FIT_SAMPLES: usize = 100_000;

/// The largest number of poles of a vector fit (each relocation solves a least-squares problem
/// with two real rows a frequency and about twice this many columns).
pub const MAX_FIT_ORDER: usize = 200;

/// The largest data file (bytes) a front end reads for a fit: a million samples of a two-port
/// in full precision fit well below it.
pub const MAX_DATA_BYTES: u64 = 64 * 1024 * 1024;

/// A limit that an input exceeds, with what was measured.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LimitExceeded {
    /// What was measured, in words: `the degree in s`, `the band-reject order n`.
    pub what: String,
    /// The measured (or predicted) value.
    pub value: String,
    /// The limit.
    pub limit: String,
    /// The name of the constant, such as `cauer::limits::MAX_DEGREE`.
    pub constant: &'static str,
}

impl LimitExceeded {
    /// A limit error for a measured integer.
    pub fn new(
        what: impl Into<String>,
        value: impl std::fmt::Display,
        limit: impl std::fmt::Display,
        constant: &'static str,
    ) -> Self {
        LimitExceeded {
            what: what.into(),
            value: value.to_string(),
            limit: limit.to_string(),
            constant,
        }
    }
}

impl std::fmt::Display for LimitExceeded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} would be {}, above the limit of {} (`{}`)",
            self.what, self.value, self.limit, self.constant
        )
    }
}

impl std::error::Error for LimitExceeded {}
