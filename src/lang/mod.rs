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
pub mod builtins;
mod check;
pub mod diagnostic;
mod file;
mod parser;
pub mod units;

pub use ast::{Argument, BinaryOp, Expr, ExprKind, Ident, Path, Span, UnaryOp};
pub use diagnostic::{Diagnostic, DiagnosticKind, Severity};
pub use file::Parsed;

/// Parses `src` as one expression: `+ - * / ^`, unary minus, parentheses, decimal literals,
/// (dotted) names and calls with positional and named arguments.
///
/// `^` binds tighter than unary minus and associates to the right; `* /` and `+ -` associate to
/// the left. Spans are byte offsets into `src`.
pub fn parse_expr(src: &str) -> Result<Expr, Vec<Diagnostic>> {
    parser::parse_expr(src)
}

/// Parses a whole `.bg` file into a [`ast::Model`] and the syntax and structure diagnostics.
///
/// Never panics. The model is `None` only when the text is not a cauer file at all (it looks like
/// a BondGraphTools YAML file); otherwise it holds every statement that parsed, so that
/// [`check`] can report the remaining problems too.
pub fn parse(src: &str) -> Parsed {
    file::parse(src)
}

/// Runs the structural checks on a parsed model: names, bonds, ports, bond counts and
/// dimensions. See the `check` module documentation for the list.
pub fn check(model: &ast::Model) -> Vec<Diagnostic> {
    check::check(model)
}

/// Parses and checks `src`: the parse diagnostics followed by the check diagnostics, in source
/// order. The model is `None` only when the text is not a cauer file.
pub fn analyze(src: &str) -> Parsed {
    let mut parsed = parse(src);
    if let Some(model) = &parsed.model {
        parsed.diagnostics.extend(check(model));
        parsed
            .diagnostics
            .sort_by_key(|d| (d.span.start, d.span.end));
    }
    parsed
}
