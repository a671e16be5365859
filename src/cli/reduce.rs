//! `cauer reduce`: balanced, DC-matching or positive-real reduction of a transfer function or a
//! state-space model, with the Hankel singular values, the a priori bound, the measured
//! H-infinity error and a positive-real test of the result.
//!
//! Input is either an expression in `s` (`cauer reduce "(s+1)/(s^2+3*s+2)" --order 1`) or a
//! JSON file `{"A": [[...]], "B": [[...]], "C": [[...]], "D": [[...]]}` (row-major nested
//! arrays) given with `--ss`. The order is `--order R`, or the smallest order whose bound is
//! at most `--tol TOL`, or the first ratio `sigma_r / sigma_{r+1}` at least `--gap RATIO`, or by
//! default the largest such ratio. For a SISO result the exact positive-real test of
//! `passivity` is run on the reduced transfer function (its `f64` coefficients taken as exact
//! rationals); otherwise the numerical check of `reduction::positive_real` is reported.

use super::common::{function_from_text, print_json};
use anyhow::Context;
use cauer::number::{format_f64, rational_from_f64, Rational, Scalar};
use cauer::reduction::{
    reduce, reduce_transfer_function, OrderChoice, ReduceMethod, ReduceOptions, ReduceOutcome,
    StateSpace,
};
use clap::{Args, ValueEnum};
use serde_json::{json, Value};
use std::path::PathBuf;

/// The method flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Square-root balanced truncation.
    Balanced,
    /// Balanced singular perturbation: keeps the DC gain.
    MatchDc,
    /// Positive-real balanced truncation: keeps passivity (needs D + D^T > 0).
    PositiveReal,
}

/// Arguments of `cauer reduce`.
#[derive(Args, Debug, Clone)]
pub struct ReduceArgs {
    /// The function to reduce, e.g. "(s^2+3*s+1)/(s^3+4*s^2+5*s+2)" (or give --ss).
    #[arg(required_unless_present = "ss", conflicts_with = "ss")]
    pub expr: Option<String>,
    /// A state-space model as JSON: {"A": [[..]], "B": [[..]], "C": [[..]], "D": [[..]]}.
    #[arg(long, value_name = "FILE")]
    pub ss: Option<PathBuf>,
    /// The reduced order.
    #[arg(long, value_name = "R", conflicts_with_all = ["tol", "gap"])]
    pub order: Option<usize>,
    /// Choose the smallest order whose error bound is at most TOL.
    #[arg(long, value_name = "TOL", conflicts_with = "gap")]
    pub tol: Option<f64>,
    /// Choose the first order where sigma_r / sigma_{r+1} >= RATIO (default: the largest ratio).
    #[arg(long, value_name = "RATIO")]
    pub gap: Option<f64>,
    /// The reduction method.
    #[arg(long, value_enum, default_value = "balanced")]
    pub method: MethodArg,
    /// Reduce the stable part only, keeping poles on or right of the imaginary axis.
    #[arg(long)]
    pub stable_part: bool,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(serde::Deserialize)]
#[allow(non_snake_case)]
struct SsFile {
    A: Vec<Vec<f64>>,
    B: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    D: Vec<Vec<f64>>,
}

/// The library options from the flags.
pub fn options(args: &ReduceArgs) -> anyhow::Result<ReduceOptions> {
    let order = match (args.order, args.tol, args.gap) {
        (Some(r), _, _) => OrderChoice::Fixed(r),
        (None, Some(t), _) => {
            anyhow::ensure!(
                t.is_finite() && t >= 0.0,
                "--tol must be a non-negative number, got {t}"
            );
            OrderChoice::Tolerance(t)
        }
        (None, None, Some(g)) => {
            anyhow::ensure!(
                g.is_finite() && g > 1.0,
                "--gap must be a ratio above 1, got {g}"
            );
            OrderChoice::FirstGap(g)
        }
        (None, None, None) => OrderChoice::LargestGap,
    };
    let method = match args.method {
        MethodArg::Balanced => ReduceMethod::Balanced,
        MethodArg::MatchDc => ReduceMethod::MatchDc,
        MethodArg::PositiveReal => ReduceMethod::PositiveReal,
    };
    Ok(ReduceOptions {
        order,
        method,
        stable_part_only: args.stable_part,
    })
}

fn finite_or_null(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// The exact positive-real test of a SISO function given in descending `f64` coefficients.
fn exact_passivity(num: &[f64], den: &[f64]) -> Option<Value> {
    let asc = |p: &[f64]| -> Option<Vec<Rational>> {
        p.iter().rev().map(|&c| rational_from_f64(c).ok()).collect()
    };
    let report = cauer::passivity::oneport::positive_real_parts(&asc(num)?, &asc(den)?).ok()?;
    Some(json!({
        "test": "exact",
        "positive_real": report.positive_real,
        "reasons": report.reasons.iter().map(|r| format!("{r:?}")).collect::<Vec<_>>(),
    }))
}

fn outcome_json(out: &ReduceOutcome, method: MethodArg, tf: Option<(&[f64], &[f64])>) -> Value {
    let r = &out.reduced;
    let mut v = json!({
        "method": method.to_possible_value().map(|p| p.get_name().to_string()),
        "order": out.order,
        "minimal_order": out.minimal_order,
        "rank_tolerance": out.rank_tolerance,
        "kept_states": out.kept_states,
        "hsv": out.hsv,
        "error_bound": out.error_bound,
        "error_bound_kind": if out.pr_values.is_some() { "inverse_hinf" } else { "hinf" },
        "hinf_error": out.hinf_error.value,
        "hinf_error_omega": finite_or_null(out.hinf_error.omega),
        "A": StateSpace::rows_of(&r.A),
        "B": StateSpace::rows_of(&r.B),
        "C": StateSpace::rows_of(&r.C),
        "D": StateSpace::rows_of(&r.D),
    });
    let obj = v.as_object_mut().expect("a JSON object");
    if let Some(pr) = &out.pr_values {
        obj.insert("pr_values".into(), json!(pr));
        obj.insert("inverse_hinf_error".into(), json!(out.inverse_hinf_error));
    }
    let siso_tf = tf
        .map(|(n, d)| (n.to_vec(), d.to_vec()))
        .or_else(|| r.to_transfer_function().ok());
    let mut passivity = siso_tf.as_ref().and_then(|(n, d)| exact_passivity(n, d));
    if passivity.is_none() {
        passivity = out.passivity.map(|c| {
            json!({
                "test": "numerical",
                "positive_real": c.positive_real,
                "min_eigenvalue": c.min_eigenvalue,
                "omega": finite_or_null(c.omega),
            })
        });
    }
    obj.insert("passivity".into(), passivity.unwrap_or(Value::Null));
    if let Some((n, d)) = tf {
        obj.insert("num".into(), json!(n));
        obj.insert("den".into(), json!(d));
    }
    v
}

fn row_text(row: &[f64]) -> String {
    row.iter()
        .map(|x| format_f64(*x, 6))
        .collect::<Vec<_>>()
        .join(", ")
}

fn print_text(v: &Value) {
    let f = |x: &Value| x.as_f64().map_or("-".to_string(), |x| format_f64(x, 6));
    let list = |x: &Value| {
        x.as_array()
            .map(|a| {
                a.iter()
                    .map(|y| y.as_f64().unwrap_or(f64::NAN))
                    .collect::<Vec<_>>()
            })
            .unwrap_or_default()
    };
    println!("method: {}", v["method"].as_str().unwrap_or("?"));
    println!("hankel singular values: [{}]", row_text(&list(&v["hsv"])));
    if v.get("pr_values").is_some() {
        println!(
            "positive-real values: [{}]",
            row_text(&list(&v["pr_values"]))
        );
    }
    println!(
        "order: {} (minimal {}, rank tolerance {}){}",
        v["order"],
        v["minimal_order"],
        f(&v["rank_tolerance"]),
        if v["kept_states"].as_u64().unwrap_or(0) > 0 {
            format!(
                ", plus {} kept states on or right of the imaginary axis",
                v["kept_states"]
            )
        } else {
            String::new()
        }
    );
    let kind = if v["error_bound_kind"] == "hinf" {
        "||G - Gr||_inf"
    } else {
        "||(G + D')^-1 - (Gr + D')^-1||_inf"
    };
    println!("error bound: {kind} <= {}", f(&v["error_bound"]));
    if v.get("inverse_hinf_error").is_some() {
        println!("measured inverse error: {}", f(&v["inverse_hinf_error"]));
    }
    println!(
        "measured ||G - Gr||_inf: {} at w = {} rad/s",
        f(&v["hinf_error"]),
        f(&v["hinf_error_omega"])
    );
    if v.get("num").is_some() {
        println!("num: [{}]", row_text(&list(&v["num"])));
        println!("den: [{}]", row_text(&list(&v["den"])));
    }
    for name in ["A", "B", "C", "D"] {
        let rows = v[name].as_array().cloned().unwrap_or_default();
        println!("{name}:");
        for r in rows {
            println!("  [{}]", row_text(&list(&r)));
        }
    }
    match v["passivity"]["positive_real"].as_bool() {
        Some(p) => println!(
            "positive real ({} test): {}",
            v["passivity"]["test"].as_str().unwrap_or("?"),
            if p { "yes" } else { "no" }
        ),
        None => println!("positive real: not tested"),
    }
}

/// Reduces `num/den` (descending `f64` coefficients) and returns the JSON document of the
/// command: the entry the lead calls for the `EXPR` form and the reduce step of `cauer run`.
pub fn reduce_transfer_function_json(
    num: &[f64],
    den: &[f64],
    args: &ReduceArgs,
) -> anyhow::Result<Value> {
    let opts = options(args)?;
    let (out, n, d) = reduce_transfer_function(num, den, &opts)?;
    Ok(outcome_json(&out, args.method, Some((&n, &d))))
}

/// Reduces a state-space model and returns the JSON document of the command.
pub fn reduce_state_space_json(sys: &StateSpace, args: &ReduceArgs) -> anyhow::Result<Value> {
    let opts = options(args)?;
    let out = reduce(sys, &opts)?;
    Ok(outcome_json(&out, args.method, None))
}

/// Runs `cauer reduce`.
pub fn run(args: &ReduceArgs) -> anyhow::Result<()> {
    let v = if let Some(path) = &args.ss {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let f: SsFile = serde_json::from_str(&text)
            .with_context(|| format!("{} is not a state-space JSON file", path.display()))?;
        let sys = StateSpace::from_rows(&f.A, &f.B, &f.C, &f.D)?;
        reduce_state_space_json(&sys, args)?
    } else {
        let expr = args.expr.as_deref().unwrap_or_default();
        let f = function_from_text(expr, "<EXPR>")?;
        let num: Vec<f64> = f.num().descending().iter().map(|c| c.to_f64()).collect();
        let den: Vec<f64> = f.den().descending().iter().map(|c| c.to_f64()).collect();
        reduce_transfer_function_json(&num, &den, args)?
    };
    if args.json {
        print_json(&v)
    } else {
        print_text(&v);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Wrapper {
        #[command(flatten)]
        args: ReduceArgs,
    }

    fn args(v: &[&str]) -> ReduceArgs {
        Wrapper::try_parse_from(std::iter::once("reduce").chain(v.iter().copied()))
            .unwrap()
            .args
    }

    #[test]
    fn state_space_file_is_reduced_with_all_fields() {
        let text = r#"{"A": [[-1, 0, 0], [0, -2, 0], [0, 0, -30]], "B": [[1], [1], [1]],
                       "C": [[1, 1, 0.01]], "D": [[0.5]]}"#;
        let f: SsFile = serde_json::from_str(text).unwrap();
        let sys = StateSpace::from_rows(&f.A, &f.B, &f.C, &f.D).unwrap();
        let v = reduce_state_space_json(&sys, &args(&["--ss", "x.json", "--order", "2", "--json"]))
            .unwrap();
        for key in [
            "hsv",
            "error_bound",
            "hinf_error",
            "A",
            "B",
            "C",
            "D",
            "passivity",
        ] {
            assert!(v.get(key).is_some(), "{key} missing");
        }
        assert_eq!(v["order"], 2);
        assert_eq!(v["A"].as_array().unwrap().len(), 2);
        assert!(v["hinf_error"].as_f64().unwrap() <= v["error_bound"].as_f64().unwrap());
        assert!(v.get("num").is_none());
    }

    #[test]
    fn expression_form_gives_num_and_den() {
        let a = args(&["(s+1)*(s+3)/((s+2)*(s+4)*(s+30))", "--tol", "0.1"]);
        let v = reduce_transfer_function_json(&[1.0, 4.0, 3.0], &[1.0, 36.0, 188.0, 240.0], &a)
            .unwrap();
        assert!(v["num"].as_array().is_some() && v["den"].as_array().is_some());
        assert!(v["error_bound"].as_f64().unwrap() <= 0.1);
    }

    #[test]
    fn flag_conflicts_and_bad_values_are_errors() {
        assert!(
            Wrapper::try_parse_from(["reduce", "1/(s+1)", "--order", "1", "--tol", "0.1"]).is_err()
        );
        assert!(Wrapper::try_parse_from(["reduce"]).is_err());
        assert!(options(&args(&["1/(s+1)", "--gap", "0.5"])).is_err());
        // A pole at the origin is a named error unless --stable-part is given.
        let a = args(&["1/s + 1/(s+1)", "--order", "1"]);
        let err = reduce_transfer_function_json(&[2.0, 1.0], &[1.0, 1.0, 0.0], &a).unwrap_err();
        assert!(err.to_string().contains("marginally stable"), "{err}");
        let a = args(&["1/s + 1/(s+1)", "--order", "1", "--stable-part"]);
        let v = reduce_transfer_function_json(&[2.0, 1.0], &[1.0, 1.0, 0.0], &a).unwrap();
        assert_eq!(v["kept_states"], 1);
    }
}
