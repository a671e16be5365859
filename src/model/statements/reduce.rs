//! The `reduce` statement.

use crate::figures::FrequencyOptions;
use crate::lang::ast::{Argument, Step, StepKind};
use crate::lang::builtins::{self, StepOptionId};
use crate::lang::check::Checker;
use crate::model::figures;
use crate::number::format_f64;
use crate::poly::FunctionData;
use crate::reduction::{
    reduce_exact_function, MeasureOptions, OrderChoice, ReduceOptions, ReductionMethod,
};

use super::options::{step_options, OptionValue};
use crate::lang::ast::Ident;
use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

pub(super) fn reduce_options(
    run: &Run<'_>,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
) -> Result<ReduceOptions, Fail> {
    let mut stable_part_only = false;
    for (option, value) in step_options(run, "reduce", builtins::REDUCE_OPTIONS, options)? {
        if let (StepOptionId::StablePart, OptionValue::Number(v)) = (option, value) {
            stable_part_only = !num_traits::Zero::is_zero(&v);
        }
    }
    let method = method.unwrap_or(ReductionMethod::Balanced);
    Ok(ReduceOptions {
        order: OrderChoice::Fixed(order),
        method,
        stable_part_only,
    })
}

/// A reduction error, with the hint for an unstable system.
pub(super) fn reduce_fail(e: crate::reduction::ReductionError) -> Fail {
    use crate::reduction::ReductionError::{MarginallyStable, NotStable, Unstable};
    let unstable = matches!(
        e,
        Unstable { .. } | MarginallyStable { .. } | NotStable { .. }
    );
    let mut fail = Fail::from(e);
    if unstable {
        fail.message
            .push_str("; `stable_part = 1` reduces the stable part and keeps the rest");
    }
    fail
}

fn reduce(
    run: &mut Run<'_>,
    name: &str,
    z: &Rf,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let opts = reduce_options(run, order, method, options)?;
    let method = opts.method;
    let reduction =
        reduce_exact_function(z, &opts, &MeasureOptions::default()).map_err(reduce_fail)?;
    let out = &reduction.report;
    let hinf = out
        .hinf_error
        .ok_or(crate::reduction::ReductionError::HinfNoConvergence { iterations: 0 })?;
    let rn = reduction.function.num().descending();
    let rd = reduction.function.den().descending();
    let reduced = Rf::from_f64_exact(&reduction.function)?;
    run.functions.insert(result.to_string(), reduced.clone());
    run.from_float.insert(result.to_string(), true);
    if let Some(u) = run.units.get(name).cloned() {
        run.units.insert(result.to_string(), u);
    }
    let exact_pr = crate::passivity::is_positive_real(&reduced);
    let lead = rd[0];
    let method_name = method.description();
    let mut text = format!("{method_name} of `{name}` to order {order} (f64)\n");
    text.push_str(&format!(
        "Hankel singular values: [{}]\n",
        out.hsv
            .iter()
            .map(|v| format_f64(*v, 5))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    text.push_str(&format!(
        "a priori bound 2*sum(discarded) = {}; achieved H-inf error = {} at w = {} rad/s (certified upper bound {})\n",
        format_f64(out.error_bound, 5),
        format_f64(hinf.value, 5),
        format_f64(hinf.omega, 4),
        format_f64(hinf.upper, 5)
    ));
    text.push_str(&format!(
        "{result}(s) = ({}) / ({})\n",
        rn.iter()
            .map(|c| format_f64(c / lead, 6))
            .collect::<Vec<_>>()
            .join(", "),
        rd.iter()
            .map(|c| format_f64(c / lead, 6))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    text.push_str(&format!(
        "exact positive-real test of {result} (its f64 coefficients taken exactly): {}\n",
        if exact_pr.positive_real {
            "positive real"
        } else {
            "NOT positive real"
        }
    ));
    let curves = [
        run.curve(
            &format!("{name} (order {})", z.den().degree_or_zero()),
            name,
            z,
        ),
        run.curve(&format!("{result} (order {order})"), result, &reduced),
    ];
    let title = format!("`{name}` against its reduction `{result}`");
    run.figure(&format!("reduction_{result}.svg"), || {
        figures::bode(&title, &curves, &FrequencyOptions::default())
    });
    Ok(StepOut {
        summary: format!(
            "reduced `{name}` to order {order} as `{result}` (bound {}, achieved {}; {})",
            format_f64(out.error_bound, 3),
            format_f64(hinf.value, 3),
            if exact_pr.positive_real {
                "positive real"
            } else {
                "not positive real"
            }
        ),
        text,
        result: StepResult::Reduction(Box::new(ReductionResult {
            target: name.to_string(),
            result: result.to_string(),
            method: method_name,
            order,
            hsv: out.hsv.clone(),
            error_bound: out.error_bound,
            hinf_error: hinf.value,
            hinf_error_frequency: hinf.omega.is_finite().then_some(hinf.omega),
            hinf_error_upper: hinf.upper,
            kept_states: out.kept_states,
            num: rn,
            den: rd,
            function: FunctionData::new(&reduced),
            positive_real_exact: exact_pr.positive_real,
        })),
    })
}

/// The name a `reduce` step binds: `as RESULT`, or `TARGET_rN`.
pub(crate) fn result_name(target: &Ident, order: u32, result: &Option<Ident>) -> String {
    result
        .as_ref()
        .map(|r| r.name.clone())
        .unwrap_or_else(|| format!("{}_r{order}", target.stem()))
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Reduce {
        state: false,
        target,
        order,
        method,
        options,
        result,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    let z = run.function(&target.name, target.span)?;
    let result = result_name(target, *order, result);
    reduce(
        run,
        &target.name,
        &z,
        *order as usize,
        *method,
        options,
        &result,
    )
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Reduce {
        state: false,
        target,
        options,
        ..
    } = &step.kind
    {
        cx.result_target(target, results);
        cx.step_options("reduce", builtins::REDUCE_OPTIONS, options);
    }
}
