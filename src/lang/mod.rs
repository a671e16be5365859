//! The `.bg` language: grammar, syntax tree with spans, diagnostics and structural checks
//! (layer 3). Knows nothing of polynomials.
//!
//! The language is described in `docs/language.md`; the grammar is `grammar/cauer.pest`.
//!
//! # Code map
//! - [`ast`]: the syntax tree (expressions, parameters, plants, bond graphs, chains, steps), every
//!   node with its [`Span`] in byte offsets. Data only.
//! - `parser`: the pest parser and the conversion of expressions (Pratt precedence).
//! - `file`: whole files, cut into statements and blocks, each statement parsed alone so that an
//!   error in one does not hide the others.
//! - `check`: names, bonds, ports, bond counts, dimensions, step order, on the tree alone.
//! - [`section`]: one chain section written as one piece of text (`series 2*s`, `tf 2`), as the
//!   command line takes it, in the words of a chain block.
//! - [`units`]: unit expressions as dimension vectors over (kg, m, s, A, rad), and the dimension
//!   of each element in each energy domain.
//! - [`builtins`]: the signatures of built-in plants and of the functions of step expressions.
//! - [`diagnostic`]: [`Diagnostic`] (kind with data, span, hint) and its rendering.
//! - [`explain`]: the long explanation of every diagnostic code of every layer, with an example
//!   and the fix (`cauer explain E020`).
//! - `fmt`: the canonical layout of a file ([`format_source`], behind `cauer fmt`), checked
//!   against the parse of its own output.
//!
//! # Entry points
//! [`parse_expr`] parses one expression; [`parse`] a whole file into [`Parsed`] (a model and
//! diagnostics); [`check`] runs the structural checks on a model; [`analyze`] does both;
//! [`format_source`] lays a file out canonically.
//!
//! # Architecture invariant
//! The parser never panics and never does I/O: every input gives a tree, diagnostics, or both.
//! Number literals stay source text; their exact value is the business of the layers above
//! (`crate::number::parse_decimal`), as are causality, state equations and matrices.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics: Modeling, Simulation,
//!   and Control of Mechatronic Systems*, Wiley (bond-graph notation).
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill (two-port
//!   chains and their canonical forms; the report's reference).

pub mod ast;
pub mod builtins;
pub(crate) mod check;
pub mod diagnostic;
mod domains;
pub mod explain;
mod file;
mod fmt;
mod parser;
pub mod section;
pub mod units;

pub use ast::{Argument, BinaryOp, Expr, ExprKind, Ident, Path, Span, UnaryOp};
pub use check::parameter_dimensions;
pub use diagnostic::{Diagnostic, DiagnosticKind, Severity};
pub use file::Parsed;
pub use fmt::{format_source, short_diff, FormatError};
pub use parser::{MAX_DEPTH, MAX_TREE_DEPTH};

/// The words that may start a statement, as the parser knows them (an editor completes them).
pub fn statement_keywords() -> &'static [&'static str] {
    file::STATEMENT_KEYWORDS
}

/// How the statement that starts with `keyword` is written (`write \`bond FROM -> TO [as
/// NAME]\``), as the parser's hint says it; `None` for a word that starts no statement.
pub fn statement_usage(keyword: &str) -> Option<&'static str> {
    file::usage(keyword)
}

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

/// Runs the structural checks of the declarations on a parsed model and returns the
/// diagnostics in source order: unknown and duplicate names, reserved names, parameters defined
/// in a circle, dangling bonds, unbonded elements, a port used twice, a junction with a single
/// bond, a TF/GY without exactly two bonds, a one-port with more than one bond, unknown built-ins
/// and arguments, dimension mismatches, an unsupported language version.
///
/// The steps are checked by their statements ([`crate::model::statements`]), which live above
/// this layer because each statement's check sits next to its run: [`crate::model::analyze`]
/// checks a whole file, declarations and steps.
pub fn check(model: &ast::Model) -> Vec<Diagnostic> {
    check::check(model)
}

/// Parses `src` and checks its declarations (not its steps: see [`crate::model::analyze`]), in
/// source order. The model is `None` only when the text is not a cauer file.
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
