//! `cauer reduce`: balanced, DC-matching or positive-real reduction of a transfer function or a
//! state-space model, with the Hankel singular values, the a priori bound, the measured
//! H-infinity error and a positive-real test of the result.
//!
//! Input is either an expression in `s` (`cauer reduce "(s+1)/(s^2+3*s+2)" --order 1`) or a
//! JSON file `{"A": [[...]], "B": [[...]], "C": [[...]], "D": [[...]]}` (row-major nested
//! arrays) given with `--ss`. The order is `--order R`, or the smallest order whose bound is
//! at most `--tol TOL`, or the first ratio `sigma_r / sigma_{r+1}` at least `--gap RATIO`, or by
//! default the largest such ratio. `A` may be sparse: `{"n": N, "triplets": [[i, j, v], ..]}`
//! (zero-based) or the name of a Matrix Market file relative to the JSON file; it is then
//! reduced by low-rank ADI factors (`reduction::lradi`) unless `--dense` is given.
//!
//! The passivity of a square reduced model is decided by `reduction::popov::passivity_verdict`:
//! exactly on the transfer function up to order 4, by the Popov Hamiltonian (or pencil) above;
//! the JSON says which test ran and why. `--no-hinf` skips the measured error.

use super::common::outln;
use super::common::{function_from_text, print_json};
use anyhow::Context;
use cauer::number::{format_f64, Rational};
use cauer::poly::RationalFunction;
use cauer::reduction::lradi::{reduce_sparse, AdiOptions};
use cauer::reduction::sparse::SparseStateSpace;
use cauer::reduction::ss_file::{load_model, parse_ss_file, LoadedModel};
use cauer::reduction::{
    reduce_exact_function, reduce_report, MeasureOptions, OrderChoice, OrderReason, ReduceOptions,
    ReducedFunction, ReductionError, ReductionMethod, StateSpace,
};
use clap::Args;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// Arguments of `cauer reduce`.
#[derive(Args, Debug, Clone)]
pub struct ReduceArgs {
    /// The function to reduce, e.g. "(s^2+3*s+1)/(s^3+4*s^2+5*s+2)" (or give --ss).
    #[arg(required_unless_present = "ss", conflicts_with = "ss")]
    pub expr: Option<String>,
    /// A state-space model as JSON: {"A": [[..]], "B": [[..]], "C": [[..]], "D": [[..]]}; A may
    /// also be sparse, {"n": N, "triplets": [[i, j, v], ..]} (zero-based), or the name of a
    /// Matrix Market file relative to the JSON file.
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
    /// The reduction method: balanced (square-root balanced truncation), match_dc (balanced
    /// singular perturbation, keeps the DC gain) or pr_balanced (positive-real balanced
    /// truncation, keeps passivity; needs D + D^T > 0). The names of the `.bg` language; the old
    /// spellings `match-dc` and `positive-real` are accepted with a warning.
    #[arg(long, default_value = "balanced")]
    pub method: String,
    /// Reduce the stable part only, keeping poles on or right of the imaginary axis (the `.bg`
    /// option `stable_part = 1`).
    #[arg(long)]
    pub stable_part: bool,
    /// Do not measure the H-infinity error of G - Gr (the a priori bound is still given).
    #[arg(long)]
    pub no_hinf: bool,
    /// Reduce a sparse A by the dense route (Schur form, exact Gramian factors).
    #[arg(long)]
    pub dense: bool,
    /// Relative Lyapunov residual at which the low-rank ADI iteration of a sparse A stops.
    #[arg(long, value_name = "TOL", default_value_t = 1e-12)]
    pub adi_tol: f64,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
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
    let parsed = ReductionMethod::parse(&args.method).map_err(|e| anyhow::anyhow!(e))?;
    if let Some(w) = parsed.warning {
        eprintln!("warning: {w}");
    }
    let method = parsed.value;
    Ok(ReduceOptions {
        order,
        method,
        stable_part_only: args.stable_part,
    })
}

fn measure(args: &ReduceArgs) -> MeasureOptions {
    MeasureOptions {
        hinf_error: !args.no_hinf,
        passivity: true,
    }
}

/// Adds the `--stable-part` hint to an unstable or marginal system's error.
fn hint(e: ReductionError) -> anyhow::Error {
    match e {
        ReductionError::Unstable { .. }
        | ReductionError::MarginallyStable { .. }
        | ReductionError::NotStable { .. } => {
            anyhow::anyhow!("{e}; hint: --stable-part reduces the stable part and keeps the rest")
        }
        ReductionError::SingularShift { .. } => anyhow::anyhow!(
            "{e}; hint: --dense --stable-part reduces the stable part and keeps the rest"
        ),
        e => e.into(),
    }
}

fn row_text(row: &[f64]) -> String {
    row.iter()
        .map(|x| format_f64(*x, 6))
        .collect::<Vec<_>>()
        .join(", ")
}

fn print_text(v: &Value) -> anyhow::Result<()> {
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
    outln!("method: {}", v["method"].as_str().unwrap_or("?"));
    outln!("hankel singular values: [{}]", row_text(&list(&v["hsv"])));
    if v.get("pr_values").is_some() {
        outln!(
            "positive-real values: [{}]",
            row_text(&list(&v["pr_values"]))
        );
    }
    outln!(
        "order: {} (minimal {}){}",
        v["order"],
        v["minimal_order"],
        if v["kept_states"].as_u64().unwrap_or(0) > 0 {
            format!(
                ", plus {} kept states on or right of the imaginary axis",
                v["kept_states"]
            )
        } else {
            String::new()
        }
    );
    if let Ok(reason) = serde_json::from_value::<OrderReason>(v["order_reason"].clone()) {
        if reason != OrderReason::Given {
            outln!("  {reason}");
        }
    }
    if let Some(stable) = v["stable"].as_bool() {
        outln!(
            "stable: {}",
            if stable {
                "yes (every pole of the reduced model in the open left half plane)"
            } else if v["kept_states"].as_u64().unwrap_or(0) > 0 {
                "no (the kept states are on or right of the imaginary axis)"
            } else {
                "no (a pole of the reduced model on or right of the imaginary axis)"
            }
        );
    }
    let kind = if v["error_bound_kind"] == "inverse_hinf" {
        "||(G + D')^-1 - (Gr + D')^-1||_inf"
    } else {
        "||G - Gr||_inf"
    };
    outln!("error bound: {kind} <= {}", f(&v["error_bound"]));
    if let Some(e) = v.get("inverse_hinf_error") {
        outln!("measured inverse error: {}", f(&e["value"]));
    }
    let h = &v["hinf_error"];
    if h.is_object() {
        outln!(
            "measured ||G - Gr||_inf: {} at w = {} rad/s (certified <= {})",
            f(&h["value"]),
            if h["omega"].is_null() {
                "inf".to_string()
            } else {
                f(&h["omega"])
            },
            f(&h["upper"])
        );
    } else {
        outln!("measured ||G - Gr||_inf: not measured");
    }
    if v.get("num").is_some() {
        outln!("num: [{}]", row_text(&list(&v["num"])));
        outln!("den: [{}]", row_text(&list(&v["den"])));
    }
    for name in ["A", "B", "C", "D"] {
        let rows = v[name].as_array().cloned().unwrap_or_default();
        outln!("{name}:");
        for r in rows {
            outln!("  [{}]", row_text(&list(&r)));
        }
    }
    let p = &v["passivity"];
    match p["positive_real"].as_bool() {
        Some(ok) => {
            outln!(
                "positive real ({} test): {}",
                p["test"].as_str().unwrap_or("?"),
                if ok { "yes" } else { "no" }
            );
            outln!("  why this test: {}", p["why"].as_str().unwrap_or(""));
            for b in p["bands"].as_array().cloned().unwrap_or_default() {
                outln!(
                    "  violated for w in [{}, {}] rad/s (eigenvalue {} at w = {})",
                    f(&b["from"]),
                    if b["to"].is_null() {
                        "inf".to_string()
                    } else {
                        f(&b["to"])
                    },
                    f(&b["min_eigenvalue"]),
                    f(&b["omega"])
                );
            }
        }
        None => outln!(
            "positive real: not tested ({})",
            v["passivity_not_tested"].as_str().unwrap_or("")
        ),
    }
    Ok(())
}

/// Reduces the exact function `g` and returns the JSON document of the command: the report with
/// the reduced `num` and `den` (descending, the polynomial part added back). The poles are
/// classified exactly first (`reduction::exact`).
pub fn reduce_exact_json(
    g: &RationalFunction<Rational>,
    args: &ReduceArgs,
) -> anyhow::Result<Value> {
    function_json(reduce_exact_function(g, &options(args)?, &measure(args)).map_err(hint)?)
}

fn function_json(r: ReducedFunction) -> anyhow::Result<Value> {
    let mut v = serde_json::to_value(&r.report)?;
    v["num"] = json!(r.function.num().descending());
    v["den"] = json!(r.function.den().descending());
    Ok(v)
}

/// Reduces a state-space model and returns the JSON document of the command.
pub fn reduce_state_space_json(sys: &StateSpace, args: &ReduceArgs) -> anyhow::Result<Value> {
    let opts = options(args)?;
    let report = reduce_report(sys, &opts, &measure(args)).map_err(hint)?;
    let mut v = serde_json::to_value(&report)?;
    v["route"] = json!("dense");
    Ok(v)
}

/// Reduces a sparse model by low-rank ADI and returns the JSON document of the command.
pub fn reduce_sparse_json(sys: &SparseStateSpace, args: &ReduceArgs) -> anyhow::Result<Value> {
    let opts = options(args)?;
    anyhow::ensure!(
        opts.method == ReductionMethod::Balanced && !opts.stable_part_only,
        "a sparse A is reduced by balanced truncation only; give --dense for the other methods"
    );
    let adi = AdiOptions {
        tol: args.adi_tol,
        ..AdiOptions::default()
    };
    let report = reduce_sparse(sys, opts.order, &adi, &measure(args)).map_err(hint)?;
    let mut v = serde_json::to_value(&report)?;
    v["route"] = json!("sparse-lradi");
    Ok(v)
}

/// Runs `cauer reduce`.
pub fn run(args: &ReduceArgs) -> anyhow::Result<()> {
    let v = if let Some(path) = &args.ss {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let f = parse_ss_file(&text)
            .with_context(|| format!("{} is not a state-space JSON file", path.display()))?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let read = |name: &str| -> anyhow::Result<String> {
            let p = dir.join(name);
            std::fs::read_to_string(&p).with_context(|| format!("cannot read {}", p.display()))
        };
        let model = load_model(&f, &read)?;
        // The document and its parse are as large as the model: free them before the work.
        drop((f, text));
        match model {
            LoadedModel::Dense(sys) => reduce_state_space_json(&sys, args)?,
            LoadedModel::Sparse(sys) if args.dense => {
                reduce_state_space_json(&sys.to_dense(), args)?
            }
            LoadedModel::Sparse(sys) => reduce_sparse_json(&sys, args)?,
        }
    } else {
        let expr = args.expr.as_deref().unwrap_or_default();
        let f = function_from_text(expr, "<EXPR>")?;
        reduce_exact_json(&f, args)?
    };
    if args.json {
        print_json(&v)
    } else {
        print_text(&v)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cauer::poly::Poly;

    fn tf_json(num: &[f64], den: &[f64], args: &ReduceArgs) -> anyhow::Result<Value> {
        let g = RationalFunction::new(
            Poly::from_descending(num.to_vec()),
            Poly::from_descending(den.to_vec()),
        )?;
        let r = cauer::reduction::reduce_transfer_function(&g, &options(args)?, &measure(args));
        function_json(r.map_err(hint)?)
    }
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
        let f = parse_ss_file(text).unwrap();
        let no_files = |_: &str| -> anyhow::Result<String> { anyhow::bail!("no files") };
        let LoadedModel::Dense(sys) = load_model(&f, &no_files).unwrap() else {
            panic!("a dense A")
        };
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
        // One discarded state: the bound 2 sigma_3 is attained at w = 0, up to rounding.
        let (measured, bound) = (
            v["hinf_error"]["value"].as_f64().unwrap(),
            v["error_bound"].as_f64().unwrap(),
        );
        assert!(measured <= bound * (1.0 + 1e-9), "{measured} > {bound}");
        assert!(v.get("num").is_none());
        // The order-2 SISO result is tested exactly; it says so.
        assert_eq!(v["passivity"]["test"], "exact_transfer_function");
        let v = reduce_state_space_json(
            &sys,
            &args(&["--ss", "x.json", "--order", "2", "--no-hinf"]),
        )
        .unwrap();
        assert!(v["hinf_error"].is_null());
    }

    #[test]
    fn sparse_inputs_triplets_and_matrix_market() {
        let text = r#"{"A": {"n": 3, "triplets": [[0, 0, -1], [1, 1, -2], [2, 2, -30], [0, 1, 0.5]]},
                       "B": [[1], [1], [1]], "C": [[1, 1, 0.01]], "D": [[0.5]]}"#;
        let f = parse_ss_file(text).unwrap();
        let no_files = |_: &str| -> anyhow::Result<String> { anyhow::bail!("no files") };
        let LoadedModel::Sparse(sys) = load_model(&f, &no_files).unwrap() else {
            panic!("a sparse A")
        };
        assert_eq!(sys.order(), 3);
        let v = reduce_sparse_json(&sys, &args(&["--ss", "x.json", "--order", "2"])).unwrap();
        assert_eq!(v["route"], "sparse-lradi");
        assert_eq!(v["A"].as_array().unwrap().len(), 2);
        let text = r#"{"A": "a.mtx", "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]}"#;
        let f = parse_ss_file(text).unwrap();
        let mtx = |name: &str| -> anyhow::Result<String> {
            assert_eq!(name, "a.mtx");
            Ok(
                "%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 -1\n2 2 -3\n1 2 1\n"
                    .into(),
            )
        };
        assert!(matches!(
            load_model(&f, &mtx).unwrap(),
            LoadedModel::Sparse(_)
        ));
        // Bad sparse input: an index outside the matrix, a non-square dense A.
        let text = r#"{"A": {"n": 2, "triplets": [[0, 2, 1]]}, "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]}"#;
        let f = parse_ss_file(text).unwrap();
        let e = load_model(&f, &no_files).err().unwrap();
        assert!(e.to_string().contains("outside the 2x2 matrix"), "{e}");
        let text = r#"{"A": [[-1, 0], [0, -2, 3]], "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]}"#;
        let f = parse_ss_file(text).unwrap();
        let e = load_model(&f, &no_files).err().unwrap();
        assert!(e.to_string().contains("A has shape"), "{e}");
    }

    /// A file without `D` has `D = 0`; the order chosen without `--order` says why, the
    /// reduced model says it is stable, and an error whose peak is at DC is reported at w = 0
    /// (not at the 1e-8 rad/s where golden section stopped).
    #[test]
    fn d_is_optional_and_the_order_stability_and_dc_peak_are_reported() {
        let text = r#"{"A": [[-1, 0, 0], [0, -2, 0], [0, 0, -50]], "B": [[1], [1], [1]], "C": [[1, 1, 0.01]]}"#;
        let f = parse_ss_file(text).unwrap();
        let no_files = |_: &str| -> anyhow::Result<String> { anyhow::bail!("no files") };
        let LoadedModel::Dense(sys) = load_model(&f, &no_files).unwrap() else {
            panic!("a dense A")
        };
        assert_eq!(sys.D[(0, 0)], 0.0);
        let v = reduce_state_space_json(&sys, &args(&["--ss", "x.json"])).unwrap();
        assert_eq!(v["order"], 2);
        assert_eq!(v["order_reason"]["rule"], "largest_gap");
        let ratio = v["order_reason"]["ratio"].as_f64().unwrap();
        let hsv = list_f64(&v["hsv"]);
        assert!((ratio - hsv[1] / hsv[2]).abs() < 1e-9 * ratio, "{v:#}");
        assert_eq!(v["stable"], true);
        assert_eq!(v["reduced_states"], 2);
        // Every entry of this G - Gr has the sign of its DC value, so the peak is at w = 0.
        assert_eq!(v["hinf_error"]["omega"].as_f64(), Some(0.0), "{v:#}");
        let v = reduce_state_space_json(&sys, &args(&["--ss", "x.json", "--order", "1"])).unwrap();
        assert_eq!(v["order_reason"]["rule"], "given");
        // The positive-real method's refusal of D = 0 names the alternatives.
        let e = reduce_state_space_json(
            &sys,
            &args(&["--ss", "x.json", "--order", "1", "--method", "pr_balanced"]),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("--method balanced"), "{e}");
    }

    fn list_f64(v: &Value) -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    }

    #[test]
    fn unstable_input_names_the_pole_and_suggests_stable_part() {
        let sys = StateSpace::from_rows(
            &[vec![0.25, 0.0], vec![0.0, -1.0]],
            &[vec![1.0], vec![1.0]],
            &[vec![1.0, 1.0]],
            &[vec![0.0]],
        )
        .unwrap();
        let e = reduce_state_space_json(&sys, &args(&["--ss", "x.json", "--order", "1"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("pole 0.25") && e.contains("--stable-part"),
            "{e}"
        );
    }

    #[test]
    fn expression_form_gives_num_and_den() {
        let a = args(&["(s+1)*(s+3)/((s+2)*(s+4)*(s+30))", "--tol", "0.1"]);
        let v = tf_json(&[1.0, 4.0, 3.0], &[1.0, 36.0, 188.0, 240.0], &a).unwrap();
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
        let err = tf_json(&[2.0, 1.0], &[1.0, 1.0, 0.0], &a).unwrap_err();
        assert!(err.to_string().contains("marginally stable"), "{err}");
        let a = args(&["1/s + 1/(s+1)", "--order", "1", "--stable-part"]);
        let v = tf_json(&[2.0, 1.0], &[1.0, 1.0, 0.0], &a).unwrap();
        assert_eq!(v["kept_states"], 1);
    }
}
