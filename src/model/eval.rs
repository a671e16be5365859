//! Evaluation of step expressions: the desired response of a `synthesize` step.
//!
//! A desired response is an expression in `s`, numbers, parameters, named results of earlier
//! steps, `natural`, and the built-in functions of [`crate::lang::builtins::FUNCTIONS`]. The
//! checker knows the same table, so the checker and this evaluator accept the same calls: the
//! `match` below is over [`Builtin`], and a function added to the table without an evaluation
//! here does not compile.

use super::context::{Fail, Run};
use crate::lang::ast::{BinaryOp, Expr, ExprKind, UnaryOp};
use crate::lang::builtins::{self, Builtin};
use crate::number::{parse_decimal, Rational};
use crate::poly::{Limit, RationalFunction};
use crate::synthesis::{self, BandReject};

type Rf = RationalFunction<Rational>;

/// The largest exponent `^` accepts in a response (the degree of the result stays small enough
/// for the exact stages).
const MAX_EXPONENT: i64 = 1000;

/// Evaluates a desired-response expression.
///
/// `natural` is the natural response, or why it does not exist (a series unknown of zero can
/// short a port, so that the requested form has no natural response); that is an error only
/// where the expression uses `natural`.
pub(crate) fn eval_response(
    run: &Run<'_>,
    e: &Expr,
    natural: &Result<Rf, String>,
) -> Result<Rf, Fail> {
    // With limits (`param K -> inf`), a response built only of numbers, `s`, parameters and
    // `+ - * / ^` is formed symbolically and the limits are taken of the whole, by its leading
    // terms, as in chains: `(K*s + 1)/(K + 1)` is `s` (each `K` alone would diverge).
    if !run.loaded.elab.limits.is_empty() {
        if let Some(v) = symbolic_response(run, e, 0) {
            let v = run.apply_limits(&v)?;
            if let Ok(f) = super::context::univariate(&v) {
                return Ok(f);
            }
        }
    }
    eval_response_terms(run, e, natural)
}

/// The desired response as a symbolic expression in `s` and the parameters, when it uses
/// nothing else (`None` otherwise, or past a nesting depth or an exponent the term-by-term
/// evaluation refuses with its own message).
fn symbolic_response(
    run: &Run<'_>,
    e: &Expr,
    depth: usize,
) -> Option<crate::symbolic::SymRational> {
    use crate::symbolic::SymRational;
    if depth > 200 {
        return None;
    }
    let rec = |x: &Expr| symbolic_response(run, x, depth + 1);
    Some(match &e.kind {
        ExprKind::Number(t) => SymRational::constant(parse_decimal(t).ok()?),
        ExprKind::Name(p) => {
            let name = p.dotted();
            if name == "s" {
                SymRational::s()
            } else {
                run.loaded.elab.env.get(name.as_str())?.clone()
            }
        }
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => rec(operand)?.neg(),
        ExprKind::Binary { op, lhs, rhs } => {
            let a = rec(lhs)?;
            let b = rec(rhs)?;
            match op {
                BinaryOp::Add => a.add(&b),
                BinaryOp::Sub => a.sub(&b),
                BinaryOp::Mul => a.mul(&b),
                BinaryOp::Div => a.div(&b).ok()?,
                BinaryOp::Pow => {
                    let k = b.as_constant()?;
                    if !k.is_integer() {
                        return None;
                    }
                    let k: i64 = k.to_integer().try_into().ok()?;
                    if k.abs() > MAX_EXPONENT {
                        return None;
                    }
                    a.pow(k).ok()?
                }
            }
        }
        _ => return None,
    })
}

/// The term-by-term evaluation of a desired response (each name's value, limits applied to it
/// alone).
fn eval_response_terms(run: &Run<'_>, e: &Expr, natural: &Result<Rf, String>) -> Result<Rf, Fail> {
    let recurse = |x: &Expr| eval_response_terms(run, x, natural);
    Ok(match &e.kind {
        ExprKind::Number(t) => RationalFunction::constant(
            parse_decimal(t).map_err(|err| Fail::at(e.span, err.to_string()))?,
        ),
        ExprKind::Name(p) => match p.dotted().as_str() {
            "s" => RationalFunction::s(),
            "natural" => natural.clone().map_err(|why| {
                Fail::at(
                    e.span,
                    format!("the natural response does not exist: {why}"),
                )
            })?,
            other => run.function(other, e.span)?,
        },
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => -recurse(operand)?,
        ExprKind::Binary { op, lhs, rhs } => {
            let a = recurse(lhs)?;
            if *op == BinaryOp::Pow {
                let n = recurse(rhs)?;
                let k = match n.at_zero() {
                    Limit::Finite(k) if n.is_polynomial() && k.is_integer() => k,
                    _ => return Err(Fail::at(rhs.span, "the exponent must be an integer")),
                };
                let k: i64 = k
                    .to_integer()
                    .try_into()
                    .ok()
                    .filter(|k: &i64| k.abs() <= MAX_EXPONENT)
                    .ok_or_else(|| {
                        Fail::at(
                            rhs.span,
                            format!("the exponent is larger than {MAX_EXPONENT} in magnitude"),
                        )
                    })?;
                return a
                    .pow(k as i32)
                    .map_err(|err| Fail::at(e.span, err.to_string()));
            }
            let b = recurse(rhs)?;
            match op {
                BinaryOp::Add => &a + &b,
                BinaryOp::Sub => &a - &b,
                BinaryOp::Mul => &a * &b,
                BinaryOp::Div => a
                    .checked_div(&b)
                    .map_err(|_| Fail::at(rhs.span, "division by zero"))?,
                BinaryOp::Pow => unreachable!("handled above"),
            }
        }
        ExprKind::Call { callee, args } => {
            let name = callee.dotted();
            let Some(f) = builtins::function(&name) else {
                return Err(Fail::checkable(
                    callee.span,
                    format!(
                        "unknown function `{name}`: the functions are {}",
                        builtins::function_names().join(", ")
                    ),
                ));
            };
            let named = |key: &str, pos: usize| -> Result<Rational, Fail> {
                let arg = args
                    .iter()
                    .find(|a| a.name.as_ref().is_some_and(|n| n.name == key))
                    .or_else(|| args.get(pos).filter(|a| a.name.is_none()))
                    .ok_or_else(|| Fail::checkable(e.span, format!("`{name}` needs `{key}`")))?;
                let v = recurse(&arg.value)?;
                match v.at_zero() {
                    Limit::Finite(k) if v.is_polynomial() && v.num().degree_or_zero() == 0 => Ok(k),
                    _ => Err(Fail::at(arg.span, format!("`{key}` must be a constant"))),
                }
            };
            match f.id {
                Builtin::BandReject => {
                    let n = named("n", 3)?;
                    let n: u32 = n
                        .to_integer()
                        .try_into()
                        .ok()
                        .filter(|_| n.is_integer())
                        .ok_or_else(|| Fail::at(e.span, "`n` must be a positive integer"))?;
                    BandReject {
                        tau1: named("tau1", 0)?,
                        tau2: named("tau2", 1)?,
                        alpha: named("alpha", 2)?,
                        n,
                    }
                    .function()
                    .map_err(|err| Fail::at(e.span, err.to_string()))?
                }
                Builtin::Butterworth
                | Builtin::Chebyshev1
                | Builtin::Chebyshev2
                | Builtin::Elliptic
                | Builtin::Bessel => {
                    let mut values = Vec::with_capacity(args.len());
                    for a in args {
                        let v = recurse(&a.value)?;
                        let k = match v.at_zero() {
                            Limit::Finite(k)
                                if v.is_polynomial() && v.num().degree_or_zero() == 0 =>
                            {
                                k
                            }
                            _ => return Err(Fail::at(a.span, "the argument must be a constant")),
                        };
                        values.push((a.name.as_ref().map(|n| n.name.clone()), k));
                    }
                    match super::prototypes::call(&name, &values) {
                        Some(Ok(f)) => f,
                        Some(Err(why)) => return Err(Fail::at(e.span, why)),
                        None => return Err(Fail::checkable(callee.span, "not a prototype")),
                    }
                }
                Builtin::Gain => synthesis::gain(named("k", 0)?),
                Builtin::LeadLag => synthesis::lead_lag(&named("tz", 0)?, &named("tp", 1)?)
                    .map_err(|err| Fail::at(e.span, err.to_string()))?,
                // `natural(MODEL)`: the natural response of the model being synthesized (the
                // checker makes sure it names that model).
                Builtin::Natural => natural.clone().map_err(|why| {
                    Fail::at(e.span, format!("the natural response does not exist: {why}"))
                })?,
                Builtin::Flow | Builtin::Effort | Builtin::FlowOut => {
                    return Err(Fail::checkable(
                        callee.span,
                        format!("`{name}(...)` names a signal of the response, on the left of `=`; it has no value in the desired response"),
                    ))
                }
            }
        }
    })
}
