//! Helpers shared by the commands: reading functions from text, formatting numbers and JSON.

use crate::lang::{self, BinaryOp, Expr, ExprKind, UnaryOp};
use crate::number::{format_f64, parse_decimal, Rational};
use crate::poly::RationalFunction;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt;

/// An error that the CLI prints as it is (already rendered, for example a diagnostic with
/// its file, line and column).
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

/// Renders any error for stderr: pre-rendered diagnostics as they are, others as
/// `error: message` with their causes.
pub fn render_error(e: &anyhow::Error) -> String {
    if let Some(c) = e.downcast_ref::<CliError>() {
        return c.0.trim_end().to_string();
    }
    let mut out = format!("error: {e}");
    for cause in e.chain().skip(1) {
        out.push_str(&format!("\n  caused by: {cause}"));
    }
    out
}

/// The command-line values of a two-port form: `abcd`, `z`, `y`, `h`, `g`, parsed into the
/// library's one form type, [`Form`](crate::twoport::Form), and listed in `--help`.
pub fn form_parser() -> impl clap::builder::TypedValueParser<Value = crate::twoport::Form> {
    use crate::twoport::Form;
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(Form::ALL.map(|f| PossibleValue::new(f.name()).help(f.title())))
        .try_map(|name| name.parse::<Form>())
}

/// Parses `text` as a rational function of `s` with exact coefficients. `origin` names the
/// text in diagnostics (for example `<EXPR>` or `<section 2>`).
pub fn function_from_text(text: &str, origin: &str) -> anyhow::Result<RationalFunction<Rational>> {
    let expr = lang::parse_expr(text).map_err(|diags| {
        CliError(
            diags
                .iter()
                .map(|d| d.render(origin, text))
                .collect::<String>(),
        )
    })?;
    eval_in_s(&expr).map_err(|(msg, span)| {
        let (line, col) = lang::diagnostic::line_col(text, span.start);
        let width = text[span.start..span.end.max(span.start)]
            .chars()
            .count()
            .max(1);
        CliError(format!(
            "error: {msg}\n --> {origin}:{line}:{col}\n  |\n  | {text}\n  | {}{}\n",
            " ".repeat(col - 1),
            "^".repeat(width)
        ))
        .into()
    })
}

/// Evaluates an expression in `s` alone (no parameters) to an exact rational function.
fn eval_in_s(e: &Expr) -> Result<RationalFunction<Rational>, (String, lang::Span)> {
    match &e.kind {
        ExprKind::Number(t) => parse_decimal(t)
            .map(RationalFunction::constant)
            .map_err(|err| (err.to_string(), e.span)),
        ExprKind::Name(p) if p.dotted() == "s" => Ok(RationalFunction::s()),
        ExprKind::Name(p) => Err((
            format!("unknown name `{p}`: an expression here may only use `s` and numbers"),
            e.span,
        )),
        ExprKind::Call { callee, .. } => Err((format!("unknown function `{callee}`"), e.span)),
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => Ok(-eval_in_s(operand)?),
        ExprKind::Binary { op, lhs, rhs } => {
            let a = eval_in_s(lhs)?;
            if *op == BinaryOp::Pow {
                let n = integer_exponent(rhs).ok_or_else(|| {
                    (
                        "the exponent of `^` must be an integer".to_string(),
                        rhs.span,
                    )
                })?;
                return a.pow(n).map_err(|err| (err.to_string(), e.span));
            }
            let b = eval_in_s(rhs)?;
            match op {
                BinaryOp::Add => Ok(&a + &b),
                BinaryOp::Sub => Ok(&a - &b),
                BinaryOp::Mul => Ok(&a * &b),
                BinaryOp::Div => a
                    .checked_div(&b)
                    .map_err(|_| ("division by zero".to_string(), rhs.span)),
                BinaryOp::Pow => unreachable!("handled above"),
            }
        }
    }
}

fn integer_exponent(e: &Expr) -> Option<i32> {
    match &e.kind {
        ExprKind::Number(t) => t.parse::<i32>().ok().filter(|n| n.abs() <= 1000),
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => integer_exponent(operand).map(|n| -n),
        _ => None,
    }
}

/// A complex number as a JSON pair `[re, im]`.
pub fn complex_json(z: Complex64) -> Value {
    json!([z.re, z.im])
}

/// A complex number as text, `a + bj`, with 6 significant digits.
pub fn complex_text(z: Complex64) -> String {
    if z.im == 0.0 {
        return format_f64(z.re, 6);
    }
    let sign = if z.im < 0.0 { "-" } else { "+" };
    format!(
        "{} {sign} {}j",
        format_f64(z.re, 6),
        format_f64(z.im.abs(), 6)
    )
}

/// Prints a JSON document on stdout. A closed pipe (`cauer ... --json | head`) ends the output
/// quietly instead of panicking.
pub fn print_json(v: &Value) -> anyhow::Result<()> {
    use std::io::Write;
    let text = serde_json::to_string_pretty(v)?;
    match writeln!(std::io::stdout().lock(), "{text}") {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}
