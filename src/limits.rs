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
//! | [`crate::lang::MAX_TREE_DEPTH`] | operator chains such as `1+1+...+1` | the parser |
//! | [`MAX_EXPONENT`] | the integer `n` of `x^n` | expression evaluation |
//! | [`MAX_DEGREE`] | the degree of any polynomial built from an expression, after expansion, in `s` or any parameter (so exponents after nesting: `((s^10)^10)^10`) | expression evaluation |
//! | [`MAX_TERMS`] | the number of terms of a multivariate polynomial, after expansion | expression evaluation |
//! | [`MAX_BAND_REJECT_ORDER`] | the order `n` of the band reject of eq. 39 | `synthesis::BandReject`, `plant::BandReject` |
//! | [`MAX_SIMULATION_STEPS`] | output samples of a simulation (duration / step) | `sim` |
//! | [`MAX_FREQUENCY_POINTS`] | the points of a frequency sweep (`plot bode Z ... points N`) | the checker, `figures` |
//! | [`MAX_STEP_HORIZON`] | the time span of a step response in seconds (`plot step Z to T`) | the checker, `figures` |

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

/// The largest order `n` of the band-reject function `BR(s) = [...]^n` (degree `4 n`).
pub const MAX_BAND_REJECT_ORDER: u32 = 50;

/// The largest number of output samples of one simulation run (the duration divided by the
/// output step).
pub const MAX_SIMULATION_STEPS: usize = 2_000_000;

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
