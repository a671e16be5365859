//! Expressions and units of the syntax tree: names, literals, calls and operators, printed back
//! with the fewest parentheses.

use super::{Ident, Path, Span};
use std::fmt;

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
            // Products and powers are printed tight, sums spaced: `B1 + Jm*s`.
            match op {
                BinaryOp::Add | BinaryOp::Sub => write!(f, " {} ", op.symbol())?,
                _ => f.write_str(op.symbol())?,
            }
            write_expr(rhs, right_min, f)?;
            if paren {
                f.write_str(")")?;
            }
            Ok(())
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Units
// ---------------------------------------------------------------------------------------------

/// A unit expression as written after a value: `kg*m^2`, `N*m*s/rad`, `m^3/s`, `1/s`.
///
/// The factors are kept as written, each with its signed exponent (factors after a `/` are
/// negative); [`crate::lang::units`] turns them into a dimension vector over (kg, m, s, A, rad).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unit {
    /// The factors in source order. `1/s` has the single factor `s^-1`.
    pub factors: Vec<UnitFactor>,
    /// The span of the whole unit expression.
    pub span: Span,
}

/// One factor of a [`Unit`]: a unit symbol raised to an integer power.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnitFactor {
    /// The unit symbol (`kg`, `N`, `Ohm`).
    pub symbol: Ident,
    /// The exponent, negative after `/`: the `m` of `N*s/m` has exponent -1.
    pub exponent: i32,
    /// The span of the factor with its exponent.
    pub span: Span,
}

impl fmt::Display for Unit {
    /// Prints the unit with positive powers first and the others after a `/`:
    /// `N*m*s/rad`, `m^3/s`, `rad/(N*m)`, `1/s`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let term = |factor: &UnitFactor, exponent: i32| {
            if exponent == 1 {
                factor.symbol.name.clone()
            } else {
                format!("{}^{exponent}", factor.symbol.name)
            }
        };
        let num: Vec<String> = self
            .factors
            .iter()
            .filter(|x| x.exponent > 0)
            .map(|x| term(x, x.exponent))
            .collect();
        let den: Vec<String> = self
            .factors
            .iter()
            .filter(|x| x.exponent < 0)
            .map(|x| term(x, -x.exponent))
            .collect();
        if num.is_empty() {
            f.write_str("1")?;
        } else {
            f.write_str(&num.join("*"))?;
        }
        match den.len() {
            0 => Ok(()),
            1 => write!(f, "/{}", den[0]),
            _ => write!(f, "/({})", den.join("*")),
        }
    }
}
