//! Model reduction of linear time-invariant systems (layer 6), in `f64` arithmetic.
//!
//! A system is held in state-space form ([`StateSpace`]),
//!
//! $$
//! \dot x = A x + B u, \qquad y = C x + D u, \qquad G(s) = C (sI - A)^{-1} B + D,
//! $$
//!
//! and reduced by balancing its two Gramians. Everything here is numerical (`f64`, faer
//! matrices); the exact stages of cauer (synthesis, the exact positive-real certificate) live
//! in `synthesis` and `passivity`, and the lead wires them to this module. Transfer functions
//! cross this module's boundary as coefficient slices in **descending** powers of `s`.
//!
//! # Map of the module (one file per verb)
//! - [`state_space`]: the [`StateSpace`] type, companion forms from a transfer function (the
//!   controllable form is the report's eq. 51), the polynomial part of an improper function,
//!   the transfer function back, frequency response.
//! - [`schur`]: the real Schur form `A = Q T Q^T` (`T` upper quasi-triangular).
//! - [`sylvester`]: Bartels-Stewart for `A X + X B = C` with quasi-triangular `A`, `B`.
//! - [`lyapunov`]: `A X + X A^T + B B^T = 0` and its dual, by Bartels-Stewart, and the Cholesky
//!   factors of their solutions directly by Hammarling's method.
//! - [`balanced`]: Hankel singular values, square-root balanced truncation, the DC-matching
//!   (singular perturbation) variant, the a priori bound and the choice of the order.
//! - `decimal`: the reader of the numbers of a `--ss` file's dense `A` (one pass, correctly
//!   rounded, the same bits as `f64::from_str`).
//! - `small`: an allocation-free fast path of balanced truncation for small systems whose
//!   Gramians are well conditioned (it declines otherwise, and the general route runs).
//! - [`hinf`]: the H-infinity norm by the Hamiltonian level-set method.
//! - [`sign`]: the matrix sign function (Newton iteration with determinant scaling).
//! - [`riccati`]: the positive-real Riccati equations, through the sign function of their
//!   Hamiltonian.
//! - [`positive_real`]: positive-real balanced truncation (Desai and Pal) and a numerical
//!   positive-real check used until the exact test of `passivity` is wired.
//! - [`reduce()`]: the entry point of `cauer reduce`, with the measured error and the passivity
//!   check of the result.
//! - [`decompose`]: the additive decomposition `G = G_stable + G_rest` used to reduce the stable
//!   part of a system with poles on or right of the imaginary axis.
//!
//! # Notes on the report
//! The report's appendix D calls the Hankel singular values an "error G vector" and states the
//! bound of balanced truncation as an equality; it is the inequality
//! `||G - G_r||_inf <= 2 (sigma_{r+1} + ... + sigma_n)` (Glover 1984, Enns 1984). Section C.6
//! claims that balanced truncation keeps positive realness: it does not in general, which is
//! why [`positive_real`] exists and why every reduced model should be checked.
//!
//! # Passivity of the result
//! [`positive_real::check_positive_real`] is a numerical test (stability, the imaginary-axis
//! eigenvalues of the Popov Hamiltonian, a frequency sweep). `cauer reduce` runs the exact test
//! of `passivity::oneport::positive_real_parts` on a SISO result, taking its `f64`
//! coefficients as exact rationals. Positive-real balancing needs `D + D^T > 0`; with `D = 0`
//! it fails with [`ReductionError::FeedthroughNotPositive`] rather than regularizing silently.
//!
//! # References
//! - B. C. Moore, "Principal component analysis in linear systems", IEEE TAC 26 (1981).
//! - A. J. Laub, M. T. Heath, C. C. Paige, R. C. Ward, "Computation of system balancing
//!   transformations", IEEE TAC 32 (1987); M. S. Tombs, I. Postlethwaite, "Truncated balanced
//!   realization of a stable non-minimal state-space system", Int. J. Control 46 (1987).
//! - K. Glover, "All optimal Hankel-norm approximations", Int. J. Control 39 (1984).
//! - S. Gugercin, A. C. Antoulas, "A survey of model reduction by balanced truncation and some
//!   new results", Int. J. Control 77 (2004).

pub mod balanced;
mod decimal;
pub mod decompose;
pub mod entries;
pub mod exact;
pub mod hinf;
pub mod lradi;
pub mod lyapunov;
pub mod popov;
pub mod positive_real;
pub mod reduce;
pub mod response;
pub mod riccati;
pub mod schur;
pub mod sign;
mod small;
pub mod sparse;
pub mod ss_file;
pub mod state_space;
pub mod sylvester;

pub use balanced::{
    balanced_truncation, hankel_singular_values, BalancedTruncation, OrderChoice, TruncationMethod,
};
pub use exact::{exact_stability, reduce_exact_function, ExactStability};
pub use hinf::{hinf_norm, HinfNorm};
pub use positive_real::{check_positive_real, positive_real_truncation, PositiveRealCheck};
pub use reduce::{
    reduce, reduce_report, reduce_transfer_function, MeasureOptions, OrderReason, ReduceOptions,
    ReduceOutcome, ReducedFunction, ReductionMethod, ReductionReport,
};
pub use state_space::StateSpace;

use std::fmt;

/// Multiplies two polynomials given in descending powers of `s`.
pub(crate) fn balanced_poly_mul(p: &[f64], q: &[f64]) -> Vec<f64> {
    if p.is_empty() || q.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0.0; p.len() + q.len() - 1];
    for (i, a) in p.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            out[i + j] += a * b;
        }
    }
    out
}

/// Errors of the reduction layer.
#[derive(Debug, Clone, PartialEq)]
pub enum ReductionError {
    /// The denominator of a transfer function is the zero polynomial.
    ZeroDenominator,
    /// Matrix dimensions do not fit together.
    DimensionMismatch {
        /// Which matrix is wrong.
        what: &'static str,
        /// The expected shape (rows, columns).
        expected: (usize, usize),
        /// The shape found.
        found: (usize, usize),
    },
    /// An operation defined for single-input single-output systems got a MIMO one.
    NotSiso {
        /// Number of inputs.
        inputs: usize,
        /// Number of outputs.
        outputs: usize,
    },
    /// A matrix holds NaN or an infinity.
    NonFinite {
        /// Which matrix.
        what: &'static str,
    },
    /// A pole lies in the open right half plane.
    Unstable {
        /// Real part of the offending pole.
        re: f64,
        /// Imaginary part of the offending pole.
        im: f64,
    },
    /// A pole lies on the imaginary axis (within the stability tolerance), as the poles of an
    /// LC impedance do.
    MarginallyStable {
        /// Real part of the offending pole.
        re: f64,
        /// Imaginary part of the offending pole.
        im: f64,
    },
    /// The QR iteration of the Schur form did not converge.
    SchurNoConvergence {
        /// Order of the matrix.
        n: usize,
    },
    /// A Lyapunov or Sylvester equation is singular: two eigenvalues sum to (nearly) zero.
    SingularEquation {
        /// The smallest pivot met.
        pivot: f64,
    },
    /// The requested order is larger than the order of the (minimal) system.
    OrderTooLarge {
        /// The requested order.
        requested: usize,
        /// The largest possible order.
        available: usize,
    },
    /// Positive-real balancing needs `D + D^T > 0`.
    FeedthroughNotPositive {
        /// The smallest eigenvalue of `D + D^T`.
        min_eigenvalue: f64,
    },
    /// The matrix sign iteration did not converge (an eigenvalue on or near the imaginary axis).
    SignNoConvergence {
        /// Iterations spent.
        iterations: usize,
    },
    /// A Riccati solution failed its residual or definiteness check.
    RiccatiFailed {
        /// Relative residual reached.
        residual: f64,
    },
    /// The system is not positive real, so positive-real balancing does not apply.
    NotPositiveReal {
        /// Frequency (rad/s) where the Hermitian part is most negative.
        omega: f64,
        /// The most negative eigenvalue of `G(jw) + G(jw)^H` found.
        min_eigenvalue: f64,
    },
    /// The H-infinity norm iteration did not converge.
    HinfNoConvergence {
        /// Iterations spent.
        iterations: usize,
    },
    /// A test defined for square systems (as many inputs as outputs) got a non-square one.
    NotSquare {
        /// Number of inputs.
        inputs: usize,
        /// Number of outputs.
        outputs: usize,
    },
    /// The requested reduced order is zero.
    ZeroOrder,
    /// A shift of the low-rank ADI iteration makes `A + p I` (numerically) singular, so `-p`
    /// is (nearly) an eigenvalue of `A` in the right half plane.
    SingularShift {
        /// Real part of the shift.
        re: f64,
        /// Imaginary part of the shift.
        im: f64,
    },
    /// The low-rank ADI iteration for a Gramian factor did not converge.
    AdiNoConvergence {
        /// Which Gramian.
        gramian: &'static str,
        /// Steps spent.
        steps: usize,
        /// The relative residual reached.
        residual: f64,
    },
    /// A sparse matrix entry lies outside the matrix.
    SparseIndex {
        /// Row index (zero-based).
        row: usize,
        /// Column index (zero-based).
        col: usize,
        /// The order of the matrix.
        n: usize,
    },
    /// A Matrix Market text is malformed.
    MatrixMarket {
        /// The line (one-based; 0 for the end of the file).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A dense factorization of faer failed.
    Factorization {
        /// Which factorization.
        what: &'static str,
    },
    /// An input exceeds a resource limit of [`crate::limits`] (see [`exact`]).
    Limit(crate::limits::LimitExceeded),
    /// The exact denominator has roots in the closed right half plane (exact Routh-Hurwitz
    /// test, [`exact::exact_stability`]).
    NotStable {
        /// Roots in the open right half plane, with multiplicity.
        right_half_plane: usize,
        /// Roots on the imaginary axis, with multiplicity.
        imaginary_axis: usize,
    },
    /// The exact test proves the system stable, but the `f64` eigenvalue test cannot tell one
    /// of its poles from the imaginary axis.
    IllConditioned {
        /// Real part of the pole as computed.
        re: f64,
        /// Imaginary part of the pole as computed.
        im: f64,
        /// Why, in words.
        reason: String,
    },
}

impl fmt::Display for ReductionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ZeroDenominator => write!(f, "the denominator is the zero polynomial"),
            Self::DimensionMismatch { what, expected, found } => write!(
                f,
                "{what} has shape {}x{}, expected {}x{}",
                found.0, found.1, expected.0, expected.1
            ),
            Self::NotSiso { inputs, outputs } => write!(
                f,
                "expected a single-input single-output system, got {inputs} inputs and {outputs} outputs"
            ),
            Self::NonFinite { what } => write!(f, "{what} holds a non-finite entry"),
            Self::Unstable { re, im } => write!(
                f,
                "the system is unstable: pole {re} {} {}j in the right half plane (reduce the stable part only)",
                if *im < 0.0 { '-' } else { '+' },
                im.abs()
            ),
            Self::MarginallyStable { re, im } => write!(
                f,
                "the system is marginally stable: pole {re} {} {}j on the imaginary axis (reduce the stable part only)",
                if *im < 0.0 { '-' } else { '+' },
                im.abs()
            ),
            Self::SchurNoConvergence { n } => {
                write!(f, "the real Schur form of a {n}x{n} matrix did not converge")
            }
            Self::SingularEquation { pivot } => write!(
                f,
                "the matrix equation is singular or nearly so (pivot {pivot:e}): two eigenvalues sum to zero"
            ),
            Self::OrderTooLarge { requested, available } => write!(
                f,
                "requested order {requested} exceeds the order {available} of the minimal system"
            ),
            Self::FeedthroughNotPositive { min_eigenvalue } => write!(
                f,
                "positive-real balancing needs D + D^T > 0, its smallest eigenvalue is {}; use --method balanced (the reduced model's passivity is then tested and reported), or reduce a model with a feedthrough (an impedance with a series resistance, Z(inf) > 0)",
                crate::number::format_f64(*min_eigenvalue, 6)
            ),
            Self::SignNoConvergence { iterations } => write!(
                f,
                "the matrix sign iteration did not converge in {iterations} steps (eigenvalue near the imaginary axis)"
            ),
            Self::RiccatiFailed { residual } => write!(
                f,
                "the Riccati solution failed its check (relative residual {residual:e})"
            ),
            Self::NotPositiveReal { omega, min_eigenvalue } => write!(
                f,
                "the system is not positive real: G(jw) + G(jw)^H has eigenvalue {min_eigenvalue:e} at w = {omega:e} rad/s"
            ),
            Self::HinfNoConvergence { iterations } => write!(
                f,
                "the H-infinity norm iteration did not converge in {iterations} steps"
            ),
            Self::NotSquare { inputs, outputs } => write!(
                f,
                "the passivity test needs a square system, got {inputs} inputs and {outputs} outputs"
            ),
            Self::ZeroOrder => write!(f, "the reduced order must be at least 1"),
            Self::SingularShift { re, im } => write!(
                f,
                "the ADI shift p = {re} {sign} {}j makes A + p I (numerically) singular: -p = {} {} {}j is (nearly) an eigenvalue of A in the right half plane, so A is not stable",
                im.abs(),
                -re,
                if *im > 0.0 { '-' } else { '+' },
                im.abs(),
                sign = if *im < 0.0 { '-' } else { '+' },
            ),
            Self::AdiNoConvergence {
                gramian,
                steps,
                residual,
            } => write!(
                f,
                "the low-rank ADI iteration for the {gramian} Gramian did not converge in {steps} steps (relative residual {residual:e})"
            ),
            Self::SparseIndex { row, col, n } => write!(
                f,
                "the sparse entry ({row}, {col}) lies outside the {n}x{n} matrix"
            ),
            Self::MatrixMarket { line, message } => {
                write!(f, "matrix market text, line {line}: {message}")
            }
            Self::Factorization { what } => write!(f, "the {what} factorization failed"),
            Self::Limit(e) => write!(f, "{e}"),
            Self::NotStable {
                right_half_plane,
                imaginary_axis,
            } => write!(
                f,
                "the system is not stable: its exact denominator has {right_half_plane} root(s) in the right half plane and {imaginary_axis} on the imaginary axis (exact Routh-Hurwitz test; reduce the stable part only)"
            ),
            Self::IllConditioned { re, im, reason } => write!(
                f,
                "the system is stable (exact Routh-Hurwitz test of its exact denominator), but in f64 its pole {re:e} {} {:e}j cannot be told from the imaginary axis: {reason}",
                if *im < 0.0 { '-' } else { '+' },
                im.abs()
            ),
        }
    }
}

impl std::error::Error for ReductionError {}
