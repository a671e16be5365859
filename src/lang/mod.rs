//! The `.bg` language: grammar, syntax tree with spans, diagnostics (layer 3). Knows nothing of
//! polynomials.
//!
//! The grammar is `grammar/cauer.pest`; [`parse_expr`] parses one expression into an
//! [`ast::Expr`], every node carrying its [`ast::Span`] (byte offsets). Errors are
//! [`Diagnostic`]s, rendered with [`Diagnostic::render`].
//!
//! # Architecture invariant
//! The parser never panics and never does I/O: every input gives either a tree or diagnostics.
//! Number literals stay source text; their exact value is the business of the layers above.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics: Modeling, Simulation,
//!   and Control of Mechatronic Systems*, Wiley (bond-graph notation).

pub mod ast;
pub mod diagnostic;
mod parser;

pub use ast::{Argument, BinaryOp, Expr, ExprKind, Ident, Path, Span, UnaryOp};
pub use diagnostic::{Diagnostic, DiagnosticKind, Severity};

/// Parses `src` as one expression: `+ - * / ^`, unary minus, parentheses, decimal literals,
/// (dotted) names and calls with positional and named arguments.
///
/// `^` binds tighter than unary minus and associates to the right; `* /` and `+ -` associate to
/// the left. Spans are byte offsets into `src`.
pub fn parse_expr(src: &str) -> Result<Expr, Vec<Diagnostic>> {
    parser::parse_expr(src)
}
