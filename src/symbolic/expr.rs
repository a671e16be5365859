//! Evaluation of the `.bg` language's expressions into the symbolic algebra.
//!
//! [`eval_expr`] walks a [`crate::lang::Expr`]: number literals become exact rationals through
//! [`crate::number::parse_decimal`] (`0.1` is `1/10`), names are looked up in an [`Env`] (the
//! Laplace variable `s` is always itself), and `+ - * / ^` and unary minus are the field
//! operations; `^` needs an integer exponent (after evaluation, so `s^(1+1)` is fine). `inf` is
//! not a value here, and neither is a call unless the environment carries the functions of the
//! layer above ([`Env::with_calls`]: the filter prototypes of `lang::builtins`, evaluated by the
//! model layer); either is an error carrying the span of the offending node.

use super::{SymRational, SymbolicError, S};
use crate::lang::ast::{BinaryOp, Expr, ExprKind, Span, UnaryOp};
use crate::limits::{LimitExceeded, MAX_COEFFICIENT_BITS, MAX_DEGREE, MAX_EXPONENT, MAX_TERMS};
use crate::number::{parse_decimal, Rational};
use crate::poly::RationalFunction;
use num_traits::{One, ToPrimitive};
use std::collections::BTreeMap;
use std::fmt;

/// What names mean while evaluating: each bound name stands for an expression (a number, or the
/// variable of the same name when a parameter is kept symbolic).
#[derive(Debug, Clone, Default)]
pub struct Env {
    bindings: BTreeMap<String, SymRational>,
    calls: Option<CallFn>,
}

/// The functions a layer above gives the evaluator (see [`Env::with_calls`]): called with the
/// callee's name and the constant values of its arguments (each with its name when it was
/// passed by name); `None` when the name is not one of its functions, else the function of `s`
/// or why it has none.
pub type CallFn =
    fn(&str, &[(Option<String>, Rational)]) -> Option<Result<RationalFunction<Rational>, String>>;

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

    /// The environment with the functions `calls` (a call whose arguments are constants is
    /// evaluated by it).
    pub fn with_calls(mut self, calls: CallFn) -> Self {
        self.calls = Some(calls);
        self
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
    /// A call of a function of the environment that refused its arguments.
    CallFailed { callee: String, reason: String },
    /// `inf`, which is only a limit (`param K -> inf`), not a value.
    Infinity,
    /// The result would exceed a resource limit (degree or size after expansion).
    TooLarge(LimitExceeded),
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
                Some("calls are only allowed in `synthesize` and `plant` statements, and the filter prototypes (`butterworth(...)`, ...) in parameters".to_string())
            }
            EvalErrorKind::Infinity => {
                Some("take a parameter to a limit with `param K -> inf`".to_string())
            }
            EvalErrorKind::TooLarge(l) => Some(format!(
                "the limit bounds time and memory; it is `{}` (raise it and rebuild)",
                l.constant
            )),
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
            EvalErrorKind::CallFailed { callee, reason } => write!(f, "`{callee}(...)`: {reason}"),
            EvalErrorKind::Infinity => write!(f, "`inf` is not a value"),
            EvalErrorKind::TooLarge(l) => write!(f, "{l}"),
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
            .map_err(|e| err(number_error(e, text))),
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
                BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div => {
                    // The operands are within the limits, so is the work on them; what is
                    // checked is the size of the result and of the products it is made of.
                    check_product(&a, &b).map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
                    check_bits(bits_of_operation(&a, &b, *op))
                        .map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
                    let r = match op {
                        BinaryOp::Add => a.add(&b),
                        BinaryOp::Sub => a.sub(&b),
                        BinaryOp::Mul => a.mul(&b),
                        _ => a.div(&b).map_err(|_| EvalError {
                            kind: EvalErrorKind::DivisionByZero,
                            span: rhs.span,
                        })?,
                    };
                    check_size(&r).map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
                    Ok(r)
                }
                BinaryOp::Pow => {
                    let n = exponent(b.as_constant(), rhs.span)?;
                    check_power(&a, n.unsigned_abs())
                        .map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
                    a.pow(n).map_err(|e| match e {
                        SymbolicError::DivisionByZero => err(EvalErrorKind::DivisionByZero),
                        _ => err(EvalErrorKind::DivisionByZero),
                    })
                }
            }
        }
        ExprKind::Call { callee, args } => eval_call(&callee.dotted(), args, expr.span, env),
    }
}

/// A call of a function of the environment ([`Env::with_calls`]): the arguments must be
/// constants.
fn eval_call(
    callee: &str,
    args: &[crate::lang::ast::Argument],
    span: Span,
    env: &Env,
) -> Result<SymRational, EvalError> {
    let err = |kind| EvalError { kind, span };
    let Some(calls) = env.calls else {
        return Err(err(EvalErrorKind::Call {
            callee: callee.to_string(),
        }));
    };
    let mut values = Vec::with_capacity(args.len());
    for a in args {
        let v = eval_expr(&a.value, env)?;
        let Some(c) = v.as_constant() else {
            return Err(EvalError {
                kind: EvalErrorKind::CallFailed {
                    callee: callee.to_string(),
                    reason: "its arguments must be constants".into(),
                },
                span: a.span,
            });
        };
        values.push((a.name.as_ref().map(|n| n.name.clone()), c));
    }
    match calls(callee, &values) {
        None => Err(err(EvalErrorKind::Call {
            callee: callee.to_string(),
        })),
        Some(Err(reason)) => Err(err(EvalErrorKind::CallFailed {
            callee: callee.to_string(),
            reason,
        })),
        Some(Ok(f)) => {
            let poly = |p: &crate::poly::Poly<Rational>| {
                let mut acc = super::MultiPoly::zero();
                for (k, c) in p.ascending().iter().enumerate() {
                    if !num_traits::Zero::is_zero(c) {
                        let m = super::mpoly::Monomial::var(S, k as u32);
                        acc = acc.add(&super::MultiPoly::term(c.clone(), m));
                    }
                }
                acc
            };
            SymRational::new(poly(f.num()), poly(f.den()))
                .map_err(|_| err(EvalErrorKind::DivisionByZero))
        }
    }
}

/// The evaluation error of a literal that does not parse: a decimal exponent beyond the limit
/// names the limit, anything else is malformed.
fn number_error(e: crate::number::NumberError, text: &str) -> EvalErrorKind {
    match e {
        crate::number::NumberError::ExponentTooLarge { .. } => {
            EvalErrorKind::TooLarge(LimitExceeded::new(
                format!("the decimal exponent of `{text}`"),
                "larger",
                format!("+-{}", crate::limits::MAX_DECIMAL_EXPONENT),
                "cauer::limits::MAX_DECIMAL_EXPONENT",
            ))
        }
        _ => EvalErrorKind::BadNumber {
            text: text.to_string(),
        },
    }
}

/// The exponent of `^`: the value of its right operand, which must be an integer constant of
/// at most [`MAX_EXPONENT`] in magnitude (the limit is checked before any power is formed).
fn exponent(value: Option<Rational>, span: Span) -> Result<i64, EvalError> {
    let n = value
        .filter(|c| c.denom().is_one())
        .and_then(|c| c.numer().to_i64())
        .ok_or(EvalError {
            kind: EvalErrorKind::NonIntegerExponent,
            span,
        })?;
    if n.unsigned_abs() > u64::from(MAX_EXPONENT) {
        return Err(EvalError {
            kind: EvalErrorKind::TooLarge(LimitExceeded::new(
                "the exponent",
                n,
                MAX_EXPONENT,
                "cauer::limits::MAX_EXPONENT",
            )),
            span,
        });
    }
    Ok(n)
}

/// The largest degree of `f` in any one variable, numerator or denominator.
fn max_degree(f: &SymRational) -> (usize, String) {
    let mut best = (0usize, S.to_string());
    for v in f.variables() {
        let d = f
            .num()
            .degree_in(&v)
            .unwrap_or(0)
            .max(f.den().degree_in(&v).unwrap_or(0));
        if d as usize > best.0 {
            best = (d as usize, v);
        }
    }
    best
}

fn terms(f: &SymRational) -> usize {
    f.num().len().max(f.den().len())
}

/// The largest coefficient size of `f` in bits.
fn bits(f: &SymRational) -> u64 {
    f.num()
        .max_coefficient_bits()
        .max(f.den().max_coefficient_bits())
}

/// The bits of `ceil(log2(t))` for `t` terms: what a sum of `t` products adds to their size.
fn log2_terms(t: usize) -> u64 {
    u64::from(usize::BITS - t.max(1).leading_zeros())
}

/// An upper bound of the coefficient bits of `a op b` (for `+ - * /`), before it is formed: a
/// sum over one denominator adds one bit; otherwise the coefficients are sums of products of
/// the operands' coefficients (numerators and denominators cross-multiplied).
fn bits_of_operation(a: &SymRational, b: &SymRational, op: BinaryOp) -> u64 {
    let (ba, bb) = (bits(a), bits(b));
    let same_den = a.den() == b.den();
    match op {
        BinaryOp::Add | BinaryOp::Sub if same_den => ba.max(bb) + 1,
        _ => ba + bb + log2_terms(terms(a).min(terms(b))),
    }
}

/// Refuses a coefficient size (measured or estimated) above [`MAX_COEFFICIENT_BITS`].
fn check_bits(b: u64) -> Result<(), LimitExceeded> {
    if b > MAX_COEFFICIENT_BITS {
        return Err(LimitExceeded::new(
            "the size of a coefficient in bits",
            b,
            MAX_COEFFICIENT_BITS,
            "cauer::limits::MAX_COEFFICIENT_BITS",
        ));
    }
    Ok(())
}

/// Refuses a result above [`MAX_DEGREE`], [`MAX_TERMS`] or [`MAX_COEFFICIENT_BITS`].
fn check_size(f: &SymRational) -> Result<(), LimitExceeded> {
    check_bits(bits(f))?;
    let (d, v) = max_degree(f);
    if d > MAX_DEGREE {
        return Err(LimitExceeded::new(
            format!("the degree in `{v}` after expansion"),
            d,
            MAX_DEGREE,
            "cauer::limits::MAX_DEGREE",
        ));
    }
    if terms(f) > MAX_TERMS {
        return Err(LimitExceeded::new(
            "the number of terms after expansion",
            terms(f),
            MAX_TERMS,
            "cauer::limits::MAX_TERMS",
        ));
    }
    Ok(())
}

/// Refuses a sum, product or quotient whose term-by-term products would number more than
/// `MAX_TERMS^2 / 100` (the cost of forming it, before it is reduced).
fn check_product(a: &SymRational, b: &SymRational) -> Result<(), LimitExceeded> {
    let work = terms(a).saturating_mul(terms(b));
    let limit = MAX_TERMS * MAX_TERMS / 100;
    if work > limit {
        return Err(LimitExceeded::new(
            "the number of term products",
            work,
            limit,
            "cauer::limits::MAX_TERMS",
        ));
    }
    Ok(())
}

/// Refuses `f^n` before it is computed when its degree would exceed [`MAX_DEGREE`], or when it
/// has several terms and would exceed [`MAX_TERMS`] (a power of a sum of `t` terms has at least
/// `n + 1` terms).
fn check_power(f: &SymRational, n: u64) -> Result<(), LimitExceeded> {
    let (d, v) = max_degree(f);
    let degree = (d as u64).saturating_mul(n);
    if degree > MAX_DEGREE as u64 {
        return Err(LimitExceeded::new(
            format!("the degree in `{v}` after expansion"),
            degree,
            MAX_DEGREE,
            "cauer::limits::MAX_DEGREE",
        ));
    }
    // The power of a polynomial with `t` terms has at most C(n + t - 1, t - 1) terms, and at
    // most prod_v (n deg_v + 1) (one per exponent vector); both are bounds, the smaller decides.
    let estimate = |p: &crate::symbolic::MultiPoly| -> f64 {
        let t = p.len().max(1) as f64;
        let n = n as f64;
        let mut binomial = 1.0f64;
        let k = (t - 1.0).min(n);
        let mut i = 0.0;
        while i < k && binomial.is_finite() {
            binomial *= (n + t - 1.0 - i) / (i + 1.0);
            i += 1.0;
        }
        let dense = p
            .variables()
            .iter()
            .map(|v| n * p.degree_in(v).unwrap_or(0) as f64 + 1.0)
            .product::<f64>();
        binomial.min(dense)
    };
    // A coefficient of `p^n` is a sum of at most `t^n` products of `n` coefficients of `p`.
    let bits_of_power = |p: &crate::symbolic::MultiPoly| {
        n.saturating_mul(p.max_coefficient_bits().saturating_add(log2_terms(p.len())))
    };
    check_bits(bits_of_power(f.num()).max(bits_of_power(f.den())))?;
    let size = estimate(f.num()).max(estimate(f.den()));
    if size > MAX_TERMS as f64 {
        return Err(LimitExceeded::new(
            "the number of terms after expansion",
            format!("up to {size:.3e}"),
            MAX_TERMS,
            "cauer::limits::MAX_TERMS",
        ));
    }
    Ok(())
}

/// Evaluates an expression in `s` alone (numbers, `s`, `+ - * / ^`, unary minus) to an exact
/// univariate rational function: the fast path of [`eval_expr`] for the command line's
/// `cauer tf "..."`, with the same errors and the same limits ([`MAX_DEGREE`] after expansion,
/// [`MAX_EXPONENT`]). Any other name is [`EvalErrorKind::UnknownName`], a call
/// [`EvalErrorKind::Call`].
///
/// ```
/// use cauer::lang::parse_expr;
/// use cauer::symbolic::eval_in_s;
///
/// let e = parse_expr("(s^2+1)*(s^2+3)/(s*(s^2+2))").unwrap();
/// let z = eval_in_s(&e)?;
/// assert_eq!((z.num().degree(), z.den().degree()), (Some(4), Some(3)));
/// assert!(eval_in_s(&parse_expr("1/(s-s)").unwrap()).is_err());
/// # Ok::<(), cauer::symbolic::EvalError>(())
/// ```
pub fn eval_in_s(expr: &Expr) -> Result<RationalFunction<Rational>, EvalError> {
    let err = |kind| EvalError {
        kind,
        span: expr.span,
    };
    let degree =
        |f: &RationalFunction<Rational>| f.num().degree_or_zero().max(f.den().degree_or_zero());
    let too_large = |d: usize| {
        err(EvalErrorKind::TooLarge(LimitExceeded::new(
            "the degree in `s` after expansion",
            d,
            MAX_DEGREE,
            "cauer::limits::MAX_DEGREE",
        )))
    };
    match &expr.kind {
        ExprKind::Number(text) => parse_decimal(text)
            .map(RationalFunction::constant)
            .map_err(|e| err(number_error(e, text))),
        ExprKind::Name(p) if p.dotted() == S => Ok(RationalFunction::s()),
        ExprKind::Name(p) if p.dotted() == "inf" => Err(err(EvalErrorKind::Infinity)),
        ExprKind::Name(p) => Err(err(EvalErrorKind::UnknownName { name: p.dotted() })),
        ExprKind::Call { callee, .. } => Err(err(EvalErrorKind::Call {
            callee: callee.dotted(),
        })),
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => Ok(-eval_in_s(operand)?),
        ExprKind::Binary { op, lhs, rhs } => {
            let a = eval_in_s(lhs)?;
            if *op == BinaryOp::Pow {
                let b = eval_in_s(rhs)?;
                let constant = (b.den().degree_or_zero() == 0 && b.num().degree_or_zero() == 0)
                    .then(|| b.num().coeff(0) / b.den().coeff(0));
                let n = exponent(constant, rhs.span)?;
                let d = degree(&a).saturating_mul(n.unsigned_abs() as usize);
                if d > MAX_DEGREE {
                    return Err(too_large(d));
                }
                let b = n
                    .unsigned_abs()
                    .saturating_mul(bits_in_s(&a).saturating_add(log2_terms(degree(&a) + 1)));
                check_bits(b).map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
                return a
                    .pow(n as i32)
                    .map_err(|_| err(EvalErrorKind::DivisionByZero));
            }
            let b = eval_in_s(rhs)?;
            let estimate = match op {
                BinaryOp::Add | BinaryOp::Sub if a.den() == b.den() => {
                    bits_in_s(&a).max(bits_in_s(&b)) + 1
                }
                _ => bits_in_s(&a) + bits_in_s(&b) + log2_terms(degree(&a).min(degree(&b)) + 1),
            };
            check_bits(estimate).map_err(|l| err(EvalErrorKind::TooLarge(l)))?;
            let r = match op {
                BinaryOp::Add => &a + &b,
                BinaryOp::Sub => &a - &b,
                BinaryOp::Mul => &a * &b,
                BinaryOp::Div => a.checked_div(&b).map_err(|_| EvalError {
                    kind: EvalErrorKind::DivisionByZero,
                    span: rhs.span,
                })?,
                BinaryOp::Pow => unreachable!("handled above"),
            };
            if degree(&r) > MAX_DEGREE {
                return Err(too_large(degree(&r)));
            }
            Ok(r)
        }
    }
}

/// The largest coefficient size of `f` in bits.
fn bits_in_s(f: &RationalFunction<Rational>) -> u64 {
    f.num()
        .ascending()
        .iter()
        .chain(f.den().ascending())
        .map(crate::poly::qarith::bits)
        .max()
        .unwrap_or(0)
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
