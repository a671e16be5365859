//! `cauer tf EXPR`: the normalized rational function, its coefficients, poles and zeros.

use super::common::{complex_json, complex_text, function_from_text, print_json};
use cauer::number::{format_f64, Rational};
use cauer::poly::{Limit, RationalFunction};
use clap::Args;
use serde_json::{json, Value};

/// Arguments of `cauer tf`.
#[derive(Args, Debug)]
pub struct TfArgs {
    /// The function, e.g. "(s^2+1)*(s^2+3)/(s*(s^2+2))" or "2.63e18*s^4 + 3.42e19*s^3".
    pub expr: String,
    /// Also evaluate at s = jW (rad/s); repeatable.
    #[arg(long = "at", value_name = "W", allow_negative_numbers = true)]
    pub at: Vec<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

fn limit_text(l: &Limit<Rational>) -> String {
    match l {
        Limit::Finite(v) => v.to_string(),
        Limit::Infinite => "inf".to_string(),
    }
}

/// The JSON description of an exact function, shared with other commands.
pub fn function_json(f: &RationalFunction<Rational>) -> Value {
    serde_json::to_value(cauer::poly::FunctionData::new(f)).unwrap_or(Value::Null)
}

/// Runs `cauer tf`.
pub fn run(args: &TfArgs) -> anyhow::Result<()> {
    let f = function_from_text(&args.expr, "<EXPR>")?;
    let values: Vec<(f64, num_complex::Complex64)> =
        args.at.iter().map(|&w| (w, f.eval_jw(w))).collect();
    if args.json {
        let mut doc = function_json(&f);
        doc["at"] = json!(values
            .iter()
            .map(|(w, z)| json!({
                "w": w,
                "value": complex_json(*z),
                "magnitude": z.norm(),
                "phase_deg": z.arg().to_degrees(),
            }))
            .collect::<Vec<_>>());
        return print_json(&doc);
    }
    let coeffs = |c: Vec<Rational>| {
        c.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!("F(s) = {f}");
    println!(
        "numerator   (degree {}): [{}]",
        f.num().degree().map_or("-".into(), |d| d.to_string()),
        coeffs(f.num().descending())
    );
    println!(
        "denominator (degree {}): [{}]",
        f.den().degree_or_zero(),
        coeffs(f.den().descending())
    );
    println!("coefficients in descending powers of s, exact; denominator monic");
    let properness = if f.is_strictly_proper() {
        "strictly proper"
    } else if f.is_proper() {
        "proper (biproper)"
    } else {
        "improper"
    };
    println!(
        "{properness}; F(0) = {}, F(inf) = {}",
        limit_text(&f.at_zero()),
        limit_text(&f.at_infinity())
    );
    let list = |v: Vec<num_complex::Complex64>| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.into_iter()
                .map(complex_text)
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    println!("poles: {}", list(f.poles()));
    println!("zeros: {}", list(f.zeros()));
    for (w, z) in values {
        println!(
            "F(j{}) = {}  |F| = {}  phase = {} deg",
            format_f64(w, 6),
            complex_text(z),
            format_f64(z.norm(), 6),
            format_f64(z.arg().to_degrees(), 4)
        );
    }
    Ok(())
}
