//! Polynomials and rational functions in `s`, exact and floating (layer 1).
//!
//! [`Poly<T>`] is a polynomial $p(s) = \sum_k c_k s^k$ with coefficients in a [`Scalar`] field
//! (exact [`Rational`] or `f64`); [`RationalFunction<T>`] is a quotient $N(s)/D(s)$. Exact
//! rational functions are kept in lowest terms with a monic denominator, so that equality of two
//! exact functions is equality of their coefficients.
//!
//! Coefficients are printed and taken in **descending** powers of `s` at every public boundary
//! (`from_descending`, `descending`, the CLI and JSON), as MATLAB and the report do; internally they
//! are stored ascending.
//!
//! Which operations are exact: arithmetic, division with remainder, GCD, square-free decomposition,
//! derivative, even/odd parts and substitutions are exact over [`Rational`]. Roots are numerical
//! ([`roots`]: companion-matrix eigenvalues with faer, then Newton polishing on the original
//! polynomial); exact real-root isolation lives in [`realroot`].
//!
//! # References
//! - D. E. Knuth, *The Art of Computer Programming*, vol. 2, §4.6 (division, GCD, Horner).
//! - D. Y. Y. Yun, "On square-free decomposition algorithms", SYMSAC 1976.
//! - A. Edelman and H. Murakami, "Polynomial roots from companion matrix eigenvalues",
//!   Math. Comp. 64 (1995).

pub mod algebraic;
mod polynomial;
pub mod qarith;
mod rational_function;
pub mod realroot;
mod roots;
mod summary;

pub use polynomial::Poly;
pub use rational_function::{logspace, AxisValueError, FrequencyResponse, Limit, RationalFunction};
pub use roots::{polish_root, roots};
pub use summary::{FunctionData, LimitData};

pub use crate::number::{Rational, Scalar};

/// Errors of the polynomial layer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PolyError {
    /// Division by the zero polynomial.
    DivisionByZero,
    /// A rational function with a zero denominator.
    ZeroDenominator,
    /// A negative power of a function that is identically zero.
    ZeroToNegativePower,
    /// The eigenvalue solver did not converge.
    RootsDidNotConverge { degree: usize },
}

impl std::fmt::Display for PolyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PolyError::DivisionByZero => write!(f, "division by the zero polynomial"),
            PolyError::ZeroDenominator => write!(f, "rational function with a zero denominator"),
            PolyError::ZeroToNegativePower => {
                write!(f, "the zero function raised to a negative power")
            }
            PolyError::RootsDidNotConverge { degree } => {
                write!(
                    f,
                    "root finder did not converge for a degree-{degree} polynomial"
                )
            }
        }
    }
}

impl std::error::Error for PolyError {}
