//! Helpers shared by the commands: reading functions from text, formatting numbers and JSON.

use cauer::lang::{self, BinaryOp, Expr, ExprKind, UnaryOp};
use cauer::number::{parse_decimal, Rational};
use cauer::poly::RationalFunction;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt;
use std::path::Path;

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

pub use cauer::number::complex_text;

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

/// Prints text on stdout. A closed pipe (`cauer run ... | head`) ends the output quietly.
pub fn print_text(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}

/// Reads a model file: its name for messages and its text, without a UTF-8 byte-order mark.
pub fn read_source(path: &Path) -> anyhow::Result<(String, String)> {
    let source = std::fs::read_to_string(path)
        .map_err(|e| CliError(format!("error: cannot read {}: {e}", path.display())))?;
    let source = source
        .strip_prefix('\u{feff}')
        .map(str::to_string)
        .unwrap_or(source);
    Ok((path.display().to_string(), source))
}

/// Writes `files` (name, contents) into `dir`, which is created if needed. Each file is written
/// to a temporary name in `dir` and renamed into place, so that a reader never sees half a file;
/// a name that is not a plain file name, or a path in `dir` that is a symbolic link or not a
/// regular file, is refused, so nothing is written outside `dir`. On failure the error says
/// which files were already written. Returns how many were written.
pub fn write_outputs(dir: &Path, files: &[(String, String)]) -> anyhow::Result<usize> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("error: cannot create {}: {e}", dir.display())))?;
    let mut written: Vec<&str> = Vec::new();
    let fail = |written: &[&str], why: String| -> anyhow::Error {
        let done = if written.is_empty() {
            "no file was written".to_string()
        } else {
            format!("already written: {}", written.join(", "))
        };
        CliError(format!("error: {why} ({done})")).into()
    };
    for (name, contents) in files {
        let plain = std::path::Path::new(name)
            .file_name()
            .is_some_and(|f| f == std::ffi::OsStr::new(name));
        if !plain || name.starts_with('.') {
            return Err(fail(&written, format!("`{name}` is not a plain file name")));
        }
        if name.len() > 200 {
            return Err(fail(
                &written,
                format!(
                    "the file name `{}...` is longer than 200 bytes",
                    &name[..40]
                ),
            ));
        }
        let path = dir.join(name);
        if let Ok(meta) = std::fs::symlink_metadata(&path) {
            if !meta.file_type().is_file() {
                return Err(fail(
                    &written,
                    format!(
                        "{} exists and is not a regular file (a link or a folder); remove it first",
                        path.display()
                    ),
                ));
            }
        }
        let tmp = dir.join(format!(".{name}.tmp"));
        std::fs::write(&tmp, contents)
            .and_then(|()| std::fs::rename(&tmp, &path))
            .map_err(|e| {
                let _ = std::fs::remove_file(&tmp);
                fail(&written, format!("cannot write {}: {e}", path.display()))
            })?;
        written.push(name);
    }
    Ok(written.len())
}
