//! Evaluation of the `.bg` language's expressions into the symbolic algebra.
//!
//! [`eval_expr`] walks a [`crate::lang::Expr`]: number literals become exact rationals through
//! [`crate::number::parse_decimal`] (`0.1` is `1/10`), names are looked up in an [`Env`] (the
//! Laplace variable `s` is always itself), and `+ - * / ^` and unary minus are the field
//! operations; `^` needs an integer exponent (after evaluation, so `s^(1+1)` is fine). Calls and
//! `inf` are not values here and are errors carrying the span of the offending node.

use super::{SymRational, SymbolicError, S};
use crate::lang::ast::{BinaryOp, Expr, ExprKind, Span, UnaryOp};
use crate::number::parse_decimal;
use num_traits::{One, ToPrimitive};
use std::collections::BTreeMap;
use std::fmt;

/// What names mean while evaluating: each bound name stands for an expression (a number, or the
/// variable of the same name when a parameter is kept symbolic).
#[derive(Debug, Clone, Default)]
pub struct Env {
    bindings: BTreeMap<String, SymRational>,
}

impl Env {
    /// An environment that knows only `s`.
    pub fn new() -> Self {
        Env::default()
    }

    /// Binds `name` to `value`.
    pub fn bind(&mut self, name: &str, value: SymRational) {
        self.bindings.insert(name.to_string(), value);
    }

    /// Binds `name` to the variable `name` (a parameter kept symbolic).
    pub fn symbol(&mut self, name: &str) {
        self.bind(name, SymRational::var(name));
    }

    /// The value bound to `name`.
    pub fn get(&self, name: &str) -> Option<&SymRational> {
        self.bindings.get(name)
    }

    /// Whether `name` is bound.
    pub fn contains(&self, name: &str) -> bool {
        self.bindings.contains_key(name)
    }
}

/// Why an expression has no value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EvalErrorKind {
    /// A name the environment does not know.
    UnknownName { name: String },
    /// A number literal that does not parse.
    BadNumber { text: String },
    /// `^` with an exponent that is not an integer constant.
    NonIntegerExponent,
    /// A division by an expression equal to zero.
    DivisionByZero,
    /// A call, which has no value in an element or section expression.
    Call { callee: String },
    /// `inf`, which is only a limit (`param K -> inf`), not a value.
    Infinity,
}

/// An evaluation error with the span of the offending node.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EvalError {
    /// What went wrong.
    pub kind: EvalErrorKind,
    /// Where.
    pub span: Span,
}

impl EvalError {
    /// A hint for the user, when there is one.
    pub fn hint(&self) -> Option<String> {
        match &self.kind {
            EvalErrorKind::UnknownName { name } => Some(format!(
                "declare it with `param {name} = ...`, or check the spelling"
            )),
            EvalErrorKind::NonIntegerExponent => {
                Some("powers must be integers, such as `s^2` or `K^-1`".to_string())
            }
            EvalErrorKind::Call { .. } => {
                Some("calls are only allowed in `synthesize` and `plant` statements".to_string())
            }
            EvalErrorKind::Infinity => {
                Some("take a parameter to a limit with `param K -> inf`".to_string())
            }
            _ => None,
        }
    }
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            EvalErrorKind::UnknownName { name } => write!(f, "unknown name `{name}`"),
            EvalErrorKind::BadNumber { text } => write!(f, "malformed number `{text}`"),
            EvalErrorKind::NonIntegerExponent => write!(f, "the exponent is not an integer"),
            EvalErrorKind::DivisionByZero => write!(f, "division by zero"),
            EvalErrorKind::Call { callee } => {
                write!(f, "`{callee}(...)` has no value in this expression")
            }
            EvalErrorKind::Infinity => write!(f, "`inf` is not a value"),
        }
    }
}

impl std::error::Error for EvalError {}

/// Evaluates `expr` with the names of `env` (see the module documentation).
pub fn eval_expr(expr: &Expr, env: &Env) -> Result<SymRational, EvalError> {
    let err = |kind| EvalError {
        kind,
        span: expr.span,
    };
    match &expr.kind {
        ExprKind::Number(text) => parse_decimal(text)
            .map(SymRational::constant)
            .map_err(|_| err(EvalErrorKind::BadNumber { text: text.clone() })),
        ExprKind::Name(path) => {
            let name = path.dotted();
            if name == S {
                return Ok(SymRational::s());
            }
            if let Some(v) = env.get(&name) {
                return Ok(v.clone());
            }
            if name == "inf" {
                return Err(err(EvalErrorKind::Infinity));
            }
            Err(err(EvalErrorKind::UnknownName { name }))
        }
        ExprKind::Unary { op, operand } => match op {
            UnaryOp::Neg => Ok(eval_expr(operand, env)?.neg()),
        },
        ExprKind::Binary { op, lhs, rhs } => {
            let a = eval_expr(lhs, env)?;
            let b = eval_expr(rhs, env)?;
            match op {
                BinaryOp::Add => Ok(a.add(&b)),
                BinaryOp::Sub => Ok(a.sub(&b)),
                BinaryOp::Mul => Ok(a.mul(&b)),
                BinaryOp::Div => a.div(&b).map_err(|_| EvalError {
                    kind: EvalErrorKind::DivisionByZero,
                    span: rhs.span,
                }),
                BinaryOp::Pow => {
                    let n = b
                        .as_constant()
                        .filter(|c| c.denom().is_one())
                        .and_then(|c| c.numer().to_i64())
                        .filter(|n| n.abs() <= 10_000)
                        .ok_or(EvalError {
                            kind: EvalErrorKind::NonIntegerExponent,
                            span: rhs.span,
                        })?;
                    a.pow(n).map_err(|e| match e {
                        SymbolicError::DivisionByZero => err(EvalErrorKind::DivisionByZero),
                        _ => err(EvalErrorKind::DivisionByZero),
                    })
                }
            }
        }
        ExprKind::Call { callee, .. } => Err(err(EvalErrorKind::Call {
            callee: callee.dotted(),
        })),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::parse_expr;
    use crate::number::ratio;

    fn eval(src: &str, env: &Env) -> Result<SymRational, EvalError> {
        eval_expr(&parse_expr(src).expect("parses"), env)
    }

    #[test]
    fn evaluates_exactly() {
        let mut env = Env::new();
        env.symbol("Js");
        env.symbol("kh");
        env.bind("B2", SymRational::int(26000));
        let z = eval("B2 + Js*s + kh/s", &env).unwrap();
        assert_eq!(z.to_plain(), "26000 + Js*s + kh/s");
        assert_eq!(
            eval("0.1 + 2.5e-1", &env).unwrap(),
            SymRational::constant(ratio(7, 20))
        );
        assert_eq!(
            eval("-s^2", &env).unwrap(),
            SymRational::s().pow(2).unwrap().neg()
        );
        assert_eq!(
            eval("s^(1+1)", &env).unwrap(),
            SymRational::s().pow(2).unwrap()
        );
    }

    #[test]
    fn errors_carry_spans() {
        let env = Env::new();
        let e = eval("1 + Jm*s", &env).unwrap_err();
        assert_eq!(e.kind, EvalErrorKind::UnknownName { name: "Jm".into() });
        assert_eq!((e.span.start, e.span.end), (4, 6));
        let e = eval("s^0.5", &env).unwrap_err();
        assert_eq!(e.kind, EvalErrorKind::NonIntegerExponent);
        assert_eq!(e.span.start, 2);
        assert_eq!(
            eval("1/(s-s)", &env).unwrap_err().kind,
            EvalErrorKind::DivisionByZero
        );
        assert!(matches!(
            eval("f(2)", &env).unwrap_err().kind,
            EvalErrorKind::Call { .. }
        ));
        assert_eq!(eval("inf", &env).unwrap_err().kind, EvalErrorKind::Infinity);
    }
}
