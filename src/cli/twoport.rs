//! `cauer twoport SECTION...`: the matrix of a chain of sections in any canonical form.

use super::common::outln;
use super::common::{complex_json, complex_text, function_from_text, print_json, CliError};
use super::tf::function_json;
use cauer::lang::{self, ExprKind};
use cauer::number::{format_f64, Rational};
use cauer::poly::Limit;
use cauer::twoport::{Form, TwoPort};
use clap::Args;
use serde_json::json;

/// Arguments of `cauer twoport`.
#[derive(Args, Debug)]
#[command(
    after_help = "Sections, from port 1 to port 2: series(Z) shunt(Y) transformer(N) gyrator(R).\n\
Example: cauer twoport \"series(2*s)\" \"shunt(1/(3*s))\" --form z --at 1\n\
Conventions: ABCD maps (V2, I2) to (V1, I1) with I2 leaving port 2; Z, Y, H, G take both port\n\
currents entering their ports."
)]
pub struct TwoportArgs {
    /// The sections in order from port 1 to port 2.
    #[arg(required = true, value_name = "SECTION")]
    pub sections: Vec<String>,
    /// The canonical form to print.
    #[arg(long, value_parser = super::common::form_parser(), default_value = "abcd")]
    pub form: Form,
    /// Evaluate at s = jW (rad/s) instead of printing symbolically in s; repeatable.
    #[arg(long = "at", value_name = "W", allow_negative_numbers = true)]
    pub at: Vec<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Reads one section such as `series(2*s)`.
fn section(text: &str, index: usize) -> anyhow::Result<TwoPort<Rational>> {
    let origin = format!("<section {}>", index + 1);
    let expr = lang::parse_expr(text).map_err(|d| {
        CliError(
            d.iter()
                .map(|d| d.render(&origin, text))
                .collect::<String>(),
        )
    })?;
    let usage = || {
        CliError(format!(
            "error: section {} `{text}` must be series(Z), shunt(Y), transformer(N) or gyrator(R)",
            index + 1
        ))
    };
    let ExprKind::Call { callee, args } = &expr.kind else {
        return Err(usage().into());
    };
    let [arg] = args.as_slice() else {
        return Err(usage().into());
    };
    let inner = &text[arg.value.span.start..arg.value.span.end];
    let value = function_from_text(inner, &origin)?;
    let constant = |what: &str| -> anyhow::Result<Rational> {
        match (value.is_polynomial(), value.at_zero()) {
            (true, Limit::Finite(v)) if value.num().degree_or_zero() == 0 => Ok(v),
            _ => Err(CliError(format!(
                "error: the {what} of section {} must be a constant, not `{value}`",
                index + 1
            ))
            .into()),
        }
    };
    Ok(match callee.dotted().as_str() {
        "series" => TwoPort::series(value),
        "shunt" => TwoPort::shunt(value),
        "transformer" => TwoPort::transformer(constant("ratio")?)?,
        "gyrator" => TwoPort::gyrator(constant("modulus")?)?,
        _ => return Err(usage().into()),
    })
}

/// Runs `cauer twoport`.
pub fn run(args: &TwoportArgs) -> anyhow::Result<()> {
    let sections = args
        .sections
        .iter()
        .enumerate()
        .map(|(i, t)| section(t, i))
        .collect::<anyhow::Result<Vec<_>>>()?;
    // The degree of the entries is at most the sum of the sections' degrees: refuse a chain
    // above the limit before the product.
    let degree: usize = sections
        .iter()
        .map(|t| {
            (0..2)
                .flat_map(|i| (0..2).map(move |j| (i, j)))
                .map(|(i, j)| {
                    let e = t.entry(i, j);
                    e.num().degree_or_zero().max(e.den().degree_or_zero())
                })
                .max()
                .unwrap_or(0)
        })
        .sum();
    if degree > cauer::limits::MAX_TWOPORT_DEGREE {
        anyhow::bail!(
            "{}",
            cauer::limits::LimitExceeded::new(
                "the degree of the chain's entries",
                degree,
                cauer::limits::MAX_TWOPORT_DEGREE,
                "cauer::limits::MAX_TWOPORT_DEGREE",
            )
        );
    }
    if let Some(w) = args.at.iter().find(|w| !w.is_finite()) {
        anyhow::bail!("--at {w}: the frequency must be a finite number of rad/s");
    }
    let form = args.form;
    let m = TwoPort::chain(&sections)?.to_form(form)?;
    // The values at s = jW, exactly per entry (a pole is an error, never `NaN` or `inf`).
    let mut values = Vec::new();
    for &w in &args.at {
        let mut v = [[num_complex::Complex64::new(0.0, 0.0); 2]; 2];
        for (i, j, name) in entry_names(form) {
            v[i][j] = m
                .entry(i, j)
                .value_on_axis(w)
                .map_err(|e| anyhow::anyhow!("--at {w}: entry {name}: {e}"))?;
        }
        values.push(v);
    }
    let names = entry_names(form);
    if args.json {
        let mut doc = json!({
            "form": form.name(),
            "reciprocal": m.is_reciprocal()?,
            "symmetric": m.is_symmetric()?,
        });
        if args.at.is_empty() {
            let mut entries = serde_json::Map::new();
            for (i, j, name) in names {
                entries.insert(name.to_string(), function_json(m.entry(i, j)));
            }
            doc["entries"] = entries.into();
        } else {
            doc["at"] = args
                .at
                .iter()
                .zip(&values)
                .map(|(&w, v)| {
                    json!({
                        "w": w,
                        "matrix": [[complex_json(v[0][0]), complex_json(v[0][1])],
                                   [complex_json(v[1][0]), complex_json(v[1][1])]],
                    })
                })
                .collect::<Vec<_>>()
                .into();
        }
        return print_json(&doc);
    }
    outln!(
        "{} matrix of {} section(s):",
        form.name().to_uppercase(),
        sections.len()
    );
    if args.at.is_empty() {
        for (i, j, name) in names {
            outln!("  {name} = {}", m.entry(i, j));
        }
    } else {
        for (&w, v) in args.at.iter().zip(&values) {
            outln!("  at s = j{}:", format_f64(w, 6));
            for (i, j, name) in names {
                outln!("    {name} = {}", complex_text(v[i][j]));
            }
        }
    }
    outln!(
        "reciprocal: {}, symmetric: {}",
        m.is_reciprocal()?,
        m.is_symmetric()?
    );
    Ok(())
}

fn entry_names(form: Form) -> [(usize, usize, &'static str); 4] {
    let [[n11, n12], [n21, n22]] = form.entry_names();
    [(0, 0, n11), (0, 1, n12), (1, 0, n21), (1, 1, n22)]
}
