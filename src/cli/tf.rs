//! `cauer tf EXPR`: the normalized rational function, its coefficients, poles and zeros.

use super::common::outln;
use super::common::{complex_json, complex_text, function_from_text, print_json};
use cauer::number::{format_f64, Rational};
use cauer::poly::{AxisValueError, Limit, RationalFunction};
use clap::Args;
use num_complex::Complex64;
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
    // Frequencies are checked before any work: a NaN or an infinity is a usage error.
    if let Some(w) = args.at.iter().find(|w| !w.is_finite()) {
        anyhow::bail!("--at {w}: the frequency must be a finite number of rad/s");
    }
    let f = function_from_text(&args.expr, "<EXPR>")?;
    // Each frequency on its own: a pole is reported as a pole and the other values are kept.
    let values: Vec<(f64, Result<Complex64, AxisValueError>)> =
        args.at.iter().map(|&w| (w, f.value_on_axis(w))).collect();
    if args.json {
        let mut doc = function_json(&f);
        doc["at"] = json!(values
            .iter()
            .map(|(w, z)| match z {
                Ok(z) => json!({
                    "w": w,
                    "value": complex_json(*z),
                    "magnitude": z.norm(),
                    "phase_deg": z.arg().to_degrees(),
                }),
                Err(AxisValueError::Pole { .. }) => json!({ "w": w, "pole": true }),
                Err(e) => json!({ "w": w, "error": e.to_string() }),
            })
            .collect::<Vec<_>>());
        return print_json(&doc);
    }
    let coeffs = |c: Vec<Rational>| {
        c.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    outln!("F(s) = {f}");
    outln!(
        "numerator   (degree {}): [{}]",
        f.num().degree().map_or("-".into(), |d| d.to_string()),
        coeffs(f.num().descending())
    );
    outln!(
        "denominator (degree {}): [{}]",
        f.den().degree_or_zero(),
        coeffs(f.den().descending())
    );
    outln!("coefficients in descending powers of s, exact; denominator monic");
    let properness = if f.is_strictly_proper() {
        "strictly proper"
    } else if f.is_proper() {
        "proper (biproper)"
    } else {
        "improper"
    };
    outln!(
        "{properness}; F(0) = {}, F(inf) = {}",
        limit_text(&f.at_zero()),
        limit_text(&f.at_infinity())
    );
    let list = |v: Vec<(Complex64, usize)>| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.into_iter()
                .map(|(z, k)| match k {
                    1 => complex_text(z),
                    k => format!("{} (multiplicity {k})", complex_text(z)),
                })
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    outln!("poles: {}", list(f.poles_with_multiplicity()));
    outln!("zeros: {}", list(f.zeros_with_multiplicity()));
    for (w, z) in values {
        match z {
            Ok(z) => outln!(
                "F(j{}) = {}  |F| = {}  phase = {} deg",
                format_f64(w, 6),
                complex_text(z),
                format_f64(z.norm(), 6),
                format_f64(z.arg().to_degrees(), 4)
            ),
            Err(AxisValueError::Pole { .. }) => outln!("F(j{}) = pole", format_f64(w, 6)),
            Err(e) => outln!("F(j{}): no value ({e})", format_f64(w, 6)),
        }
    }
    Ok(())
}
