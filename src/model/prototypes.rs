//! The filter prototypes of the language (`butterworth(n = 5, wc = 1000)`, `chebyshev1`,
//! `chebyshev2`, `elliptic`, `bessel`; [`crate::lang::builtins::FUNCTIONS`] with `value`) as
//! functions of `s`, and the recognition of a parameter defined by one.
//!
//! A prototype call is the normalized low-pass `t(s) = P(s) / E(s)` of
//! [`crate::realization::darlington::prototype`] (peak gain 1; a Bessel filter gain 1 at DC)
//! with its band edge moved to `wc` by `s -> s / wc`: exact rationals, with the irrational parts
//! of the design (the elliptic functions, the Hurwitz factor `E`) rounded once as the prototype
//! states. [`call`] is the hook the evaluator of parameters takes
//! ([`crate::symbolic::Env::with_calls`]); [`prototype_of`] finds, for `realize H two_port`, a
//! parameter written as a constant times a prototype call, so that the ladder is made from the
//! prototype's exact characteristic function `F F*` rather than from `|E|^2 - |P|^2` of a
//! rounded `E` (whose reflection zeros on the axis the rounding moves).

use crate::lang::ast::{BinaryOp, Expr, ExprKind};
use crate::lang::builtins::{self, Builtin};
use crate::number::{rational_to_f64, Rational};
use crate::poly::RationalFunction;
use crate::realization::darlington::prototype::{
    band_substitution, prototype, substitute, Band, Family, PrototypeSpec,
};
use crate::symbolic::{eval_expr, Env};
use num_traits::{Signed, ToPrimitive};

type Rf = RationalFunction<Rational>;

/// A prototype call with its arguments read: the specification and the band edge.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PrototypeCall {
    /// The family, order, ripple and stopband attenuation.
    pub(crate) spec: PrototypeSpec,
    /// The band edge `wc` (rad/s).
    pub(crate) wc: Rational,
}

/// The family of a prototype built-in.
fn family(id: Builtin) -> Option<Family> {
    Some(match id {
        Builtin::Butterworth => Family::Butterworth,
        Builtin::Chebyshev1 => Family::Chebyshev1,
        Builtin::Chebyshev2 => Family::Chebyshev2,
        Builtin::Elliptic => Family::Elliptic,
        Builtin::Bessel => Family::Bessel,
        Builtin::Flow
        | Builtin::Effort
        | Builtin::FlowOut
        | Builtin::Natural
        | Builtin::BandReject
        | Builtin::Gain
        | Builtin::LeadLag => return None,
    })
}

/// Reads the arguments of the prototype built-in `name` (by name, or by position in the
/// table's order); `None` when `name` is not a prototype.
pub(crate) fn read_call(
    name: &str,
    args: &[(Option<String>, Rational)],
) -> Option<Result<PrototypeCall, String>> {
    let f = builtins::function(name)?;
    let family = family(f.id)?;
    let builtins::Params::Named(expected) = f.params else {
        return None;
    };
    Some((|| {
        let get = |key: &str| -> Result<Rational, String> {
            let pos = expected
                .iter()
                .position(|e| *e == key)
                .unwrap_or(usize::MAX);
            args.iter()
                .find(|(n, _)| n.as_deref() == Some(key))
                .or_else(|| args.get(pos).filter(|(n, _)| n.is_none()))
                .map(|(_, v)| v.clone())
                .ok_or_else(|| format!("`{name}` needs `{key} = ...`"))
        };
        let n = get("n")?;
        let limit = crate::limits::MAX_LADDER_ORDER;
        let order = n
            .is_integer()
            .then(|| n.to_integer().to_usize())
            .flatten()
            .filter(|&k| (1..=limit).contains(&k))
            .ok_or_else(|| {
                format!(
                    "the order `n` must be an integer from 1 to {limit} (`cauer::limits::MAX_LADDER_ORDER`); it is {}",
                    crate::number::fmt_value(&n)
                )
            })?;
        let wc = get("wc")?;
        if !wc.is_positive() {
            return Err(format!(
                "the band edge `wc` must be positive (rad/s); it is {}",
                crate::number::fmt_value(&wc)
            ));
        }
        let db = |key: &str| -> Result<f64, String> {
            if expected.contains(&key) {
                Ok(rational_to_f64(&get(key)?))
            } else {
                Ok(0.0)
            }
        };
        Ok(PrototypeCall {
            spec: PrototypeSpec {
                family,
                order,
                ripple_db: db("ripple_db")?,
                stop_db: db("stop_db")?,
            },
            wc,
        })
    })())
}

/// The function of `s` of a prototype call (see the module documentation).
pub(crate) fn transfer(call: &PrototypeCall) -> Result<Rf, String> {
    let proto = prototype(&call.spec).map_err(|e| e.to_string())?;
    let (a, b) = band_substitution(&Band::Lowpass(call.wc.clone()));
    Ok(substitute(&proto.transfer(), &a, &b))
}

/// The evaluator's hook for calls ([`crate::symbolic::CallFn`]): the prototypes.
pub(crate) fn call(name: &str, args: &[(Option<String>, Rational)]) -> Option<Result<Rf, String>> {
    Some(read_call(name, args)?.and_then(|c| transfer(&c)))
}

/// A parameter's value read as `K * prototype(...)` (or `prototype(...) * K`,
/// `prototype(...) / K`, the call alone with `K = 1`), following parameters that stand for one
/// another; `None` for anything else.
pub(crate) fn prototype_of(
    value: &Expr,
    model: &crate::lang::ast::Model,
    env: &Env,
) -> Option<(Rational, PrototypeCall)> {
    let constant = |e: &Expr| eval_expr(e, env).ok()?.as_constant();
    let mut e = value;
    for _ in 0..16 {
        match &e.kind {
            ExprKind::Name(p) => {
                let param = model.param(&p.dotted())?;
                if param.binding != crate::lang::ast::Binding::Equals {
                    return None;
                }
                e = &param.value;
            }
            _ => break,
        }
    }
    let read = |c: &Expr| -> Option<PrototypeCall> {
        let ExprKind::Call { callee, args } = &c.kind else {
            return None;
        };
        let values: Option<Vec<(Option<String>, Rational)>> = args
            .iter()
            .map(|a| Some((a.name.as_ref().map(|n| n.name.clone()), constant(&a.value)?)))
            .collect();
        read_call(&callee.dotted(), &values?)?.ok()
    };
    match &e.kind {
        ExprKind::Call { .. } => Some((Rational::from_integer(1.into()), read(e)?)),
        ExprKind::Binary {
            op: BinaryOp::Mul,
            lhs,
            rhs,
        } => match (read(lhs.as_ref()), read(rhs.as_ref())) {
            (Some(c), None) => Some((constant(rhs.as_ref())?, c)),
            (None, Some(c)) => Some((constant(lhs.as_ref())?, c)),
            _ => None,
        },
        ExprKind::Binary {
            op: BinaryOp::Div,
            lhs,
            rhs,
        } => {
            let k = constant(rhs.as_ref())?;
            if num_traits::Zero::is_zero(&k) {
                return None;
            }
            Some((Rational::from_integer(1.into()) / k, read(lhs.as_ref())?))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    #[test]
    fn a_butterworth_call_is_its_low_pass() {
        let args = [
            (Some("n".to_string()), rat(3)),
            (Some("wc".to_string()), rat(2)),
        ];
        let h = call("butterworth", &args).unwrap().unwrap();
        // 1 / ((s/2)^3 + 2 (s/2)^2 + 2 (s/2) + 1) = 8 / (s^3 + 4 s^2 + 8 s + 8).
        assert_eq!(h.den().degree_or_zero(), 3);
        let g = h.map_f64().eval_jw(2.0).norm();
        assert!((g - 0.5f64.sqrt()).abs() < 1e-12, "{g}");
        assert!(call("flow", &args).is_none());
        let bad = [
            (Some("n".to_string()), rat(0)),
            (Some("wc".to_string()), rat(1)),
        ];
        assert!(call("butterworth", &bad)
            .unwrap()
            .unwrap_err()
            .contains("order"));
    }
}
