//! Bond graphs: model, causality, state equations and transmission matrices (layer 4).
//!
//! A [`BondGraph`] holds elements (`Se`, `Sf`, `R`, `C`, `I`, unknown impedances), junctions
//! (`0`, `1`) and two-port elements (`TF`, `GY`) joined by bonds with a power direction; parameters
//! are [`SymRational`](crate::symbolic::SymRational) expressions, so every derivation runs both
//! exactly with numbers and symbolically with parameter names.
//!
//! - [`causality`]: sequential causality assignment (SCAP) with integral causality preferred;
//!   derivative causality and algebraic loops are warnings naming the elements.
//! - [`state`]: the linear model `dx/dt = A x + B u`, `y = C x + D u` in energy variables
//!   (momenta of `I`, displacements of `C`), and transfer functions `C (sI - A)^{-1} B + D`.
//! - [`tmatrix`]: transmission matrices of chains and of two-port graphs, and the other forms.
//!
//! For the flagship (figure 23 of the report), the states `(h_s, θ_s, h_m, θ_k)` of eq. 34 are
//! `(p_Is, q_Ch, p_Im, q_Ck)` here; eq. 34 as printed is garbled (see `tests/derivations.rs` for
//! the correct matrix and what differs), and the hydrodynamic spring enters with `+kh` (docs/errata.md),
//! where the report writes `-Ko`.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis, R. C. Rosenberg, *System Dynamics*, 5th ed., Wiley 2012.
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill 1963.

pub mod causality;
pub mod elaborate;
mod linear;
pub mod model;
pub mod state;
pub mod tmatrix;

pub use causality::{assign_causality, Causality, CausalityWarning, End};
pub use model::{Bond, BondGraph, Domain, ModelError, Node, NodeKind, Port, UnknownForm};
pub use state::{laplace_transfer, state_equations, EnergyVariable, Signal, StateSpace, StateVar};
pub use tmatrix::{
    apply_limits, chain_transmission, convert, graph_transmission, sections_of_graph, Section,
    TwoPortForm,
};

use crate::symbolic::SymbolicError;
use std::fmt;

/// Errors of the bond-graph derivations.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BondGraphError {
    /// The graph is malformed.
    Model(ModelError),
    /// Storage elements in derivative causality have no state of their own.
    DerivativeCausality { elements: Vec<String> },
    /// The equations have no unique solution.
    SingularSystem { what: String },
    /// A name that is not a source or unknown element was used as an input.
    NotAnInput { name: String },
    /// A two-port graph that does not read as a chain of sections.
    NotAChain { reason: String },
    /// The requested two-port form does not exist for this matrix (a division by zero).
    FormUndefined { form: TwoPortForm },
    /// An error of the symbolic algebra.
    Symbolic(SymbolicError),
    /// An `I` or `C` element of value zero, whose state equation would divide by zero.
    ZeroStorage { element: String },
    /// A chain whose entries would exceed [`crate::limits::MAX_TWOPORT_DEGREE`].
    TooLarge(crate::limits::LimitExceeded),
}

impl fmt::Display for BondGraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BondGraphError::Model(_) => write!(f, "the bond graph is malformed"),
            BondGraphError::DerivativeCausality { elements } => write!(
                f,
                "derivative causality on {}: state equations need every storage element in integral causality",
                elements.iter().map(|e| format!("`{e}`")).collect::<Vec<_>>().join(", ")
            ),
            BondGraphError::SingularSystem { what } => {
                write!(f, "{what} have no unique solution")
            }
            BondGraphError::NotAnInput { name } => {
                write!(f, "`{name}` is not a source or an unknown element")
            }
            BondGraphError::NotAChain { reason } => write!(f, "not a chain of sections: {reason}"),
            BondGraphError::FormUndefined { form } => {
                write!(
                    f,
                    "the {} form does not exist for this two-port (division by zero)",
                    form.name().to_uppercase()
                )
            }
            BondGraphError::Symbolic(_) => write!(f, "the symbolic algebra failed"),
            BondGraphError::ZeroStorage { element } => write!(
                f,
                "`{element}` has the value 0: its state equation would divide by zero (give it a \
                 nonzero value, or remove it)"
            ),
            BondGraphError::TooLarge(l) => write!(f, "{l}"),
        }
    }
}

/// The wrapped model and symbolic errors are the `source()`; the message says only where they
/// arose, so that a renderer of the chain (`{:#}` of `anyhow`, the CLI's `caused by:` lines)
/// prints each message once.
impl std::error::Error for BondGraphError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            BondGraphError::Model(e) => Some(e),
            BondGraphError::Symbolic(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SymbolicError> for BondGraphError {
    fn from(e: SymbolicError) -> Self {
        BondGraphError::Symbolic(e)
    }
}
