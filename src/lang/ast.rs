//! The syntax tree of the `.bg` language.
//!
//! Every node carries a [`Span`]: the half-open range `start..end` of byte offsets into the source
//! text it was parsed from. Nothing here is evaluated: number literals keep their source text (the
//! layer above turns them into exact rationals with [`crate::number::parse_decimal`]) and
//! expressions stay trees of names, calls and operators. The parser knows nothing of polynomials;
//! `s` is an identifier like any other, given its meaning (the Laplace variable) by the layers that
//! evaluate expressions.
//!
//! # Architecture invariant
//! This module holds data only: no parsing, no checking, no I/O. The layers above (`symbolic`,
//! `bondgraph`) read it; they never need the grammar.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics: Modeling, Simulation,
//!   and Control of Mechatronic Systems*, Wiley (bond-graph notation).

use std::fmt;

/// A half-open range `start..end` of byte offsets into the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    /// Offset of the first byte.
    pub start: usize,
    /// Offset one past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both `self` and `other`.
    pub fn to(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// The span moved `offset` bytes to the right (used when a piece of the file is parsed alone).
    pub fn shifted(self, offset: usize) -> Span {
        Span {
            start: self.start + offset,
            end: self.end + offset,
        }
    }

    /// The number of bytes covered.
    pub fn len(&self) -> usize {
        self.end.saturating_sub(self.start)
    }

    /// Whether the span covers no byte.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// An identifier with its span, such as the `Js` of `param Js = 20000 kg*m^2`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Ident {
    /// The identifier as written.
    pub name: String,
    /// Where it was written.
    pub span: Span,
}

impl fmt::Display for Ident {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}

/// A possibly dotted name: `s`, `Js`, `stern.stiffness`, `hydro.control_surface`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Path {
    /// The dot-separated parts, at least one.
    pub parts: Vec<Ident>,
    /// The span of the whole name.
    pub span: Span,
}

impl Path {
    /// Whether the name has a single part (no dot).
    pub fn is_simple(&self) -> bool {
        self.parts.len() == 1
    }

    /// The name as written, parts joined by dots.
    pub fn dotted(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for Path {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, part) in self.parts.iter().enumerate() {
            if i > 0 {
                f.write_str(".")?;
            }
            f.write_str(&part.name)?;
        }
        Ok(())
    }
}

/// An expression with its span.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expr {
    /// What the expression is.
    pub kind: ExprKind,
    /// Where it was written; a parenthesized expression's span includes the parentheses.
    pub span: Span,
}

/// The kinds of expression.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExprKind {
    /// A decimal literal as written in the source (`20000`, `2.63e18`, `.5`); never negative,
    /// a minus sign is a [`UnaryOp::Neg`] around it.
    Number(String),
    /// A name: the Laplace variable `s`, a parameter, `inf`, or a dotted name such as
    /// `stern.stiffness`.
    Name(Path),
    /// A prefix operator applied to an operand.
    Unary {
        /// The operator.
        op: UnaryOp,
        /// The operand.
        operand: Box<Expr>,
    },
    /// A binary operator applied to two operands.
    Binary {
        /// The operator.
        op: BinaryOp,
        /// The left operand.
        lhs: Box<Expr>,
        /// The right operand.
        rhs: Box<Expr>,
    },
    /// A call such as `natural(surface)` or
    /// `bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 2)`.
    Call {
        /// The function called, possibly dotted (`hydro.control_surface`).
        callee: Path,
        /// The arguments in source order, positional and named mixed as written.
        args: Vec<Argument>,
    },
}

/// A prefix operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnaryOp {
    /// Negation, `-x`. It binds less tightly than `^`: `-s^2` is `-(s^2)`.
    Neg,
}

/// A binary operator. Precedence, loosest first: `+ -`, then `* /` (both left-associative), then
/// unary minus, then `^` (right-associative).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinaryOp {
    /// `a + b`.
    Add,
    /// `a - b`.
    Sub,
    /// `a * b`.
    Mul,
    /// `a / b`.
    Div,
    /// `a ^ b`.
    Pow,
}

impl BinaryOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Pow => "^",
        }
    }

    /// The binding power: higher binds tighter.
    pub fn precedence(self) -> u8 {
        match self {
            BinaryOp::Add | BinaryOp::Sub => 1,
            BinaryOp::Mul | BinaryOp::Div => 2,
            BinaryOp::Pow => 4,
        }
    }
}

/// One argument of a call: positional (`natural(surface)`) or named (`tau1 = 0.1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Argument {
    /// The name of a named argument, `None` for a positional one.
    pub name: Option<Ident>,
    /// The value.
    pub value: Expr,
    /// The span of the whole argument, name included.
    pub span: Span,
}

/// Precedence of unary minus, between `* /` and `^`.
const NEG_PRECEDENCE: u8 = 3;

impl fmt::Display for Expr {
    /// Prints the expression with the fewest parentheses that keep its structure, so that
    /// printing and parsing again gives the same tree (up to spans).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_expr(self, 0, f)
    }
}

fn write_expr(expr: &Expr, min_prec: u8, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    match &expr.kind {
        ExprKind::Number(text) => f.write_str(text),
        ExprKind::Name(path) => write!(f, "{path}"),
        ExprKind::Call { callee, args } => {
            write!(f, "{callee}(")?;
            for (i, arg) in args.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                if let Some(name) = &arg.name {
                    write!(f, "{name} = ")?;
                }
                write_expr(&arg.value, 0, f)?;
            }
            f.write_str(")")
        }
        ExprKind::Unary { op, operand } => {
            let paren = NEG_PRECEDENCE < min_prec;
            if paren {
                f.write_str("(")?;
            }
            match op {
                UnaryOp::Neg => f.write_str("-")?,
            }
            write_expr(operand, NEG_PRECEDENCE, f)?;
            if paren {
                f.write_str(")")?;
            }
            Ok(())
        }
        ExprKind::Binary { op, lhs, rhs } => {
            let prec = op.precedence();
            let paren = prec < min_prec;
            if paren {
                f.write_str("(")?;
            }
            // Left-associative operators need parentheses around an equal-precedence right
            // operand; the right-associative `^` needs them around an equal-precedence left one.
            let (left_min, right_min) = if *op == BinaryOp::Pow {
                (prec + 1, prec)
            } else {
                (prec, prec + 1)
            };
            write_expr(lhs, left_min, f)?;
            if *op == BinaryOp::Pow {
                f.write_str("^")?;
            } else {
                write!(f, " {} ", op.symbol())?;
            }
            write_expr(rhs, right_min, f)?;
            if paren {
                f.write_str(")")?;
            }
            Ok(())
        }
    }
}
