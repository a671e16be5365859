//! Helpers shared by the commands: reading functions from text, formatting numbers and JSON.

use cauer::lang;
use cauer::limits::{MAX_DATA_BYTES, MAX_EXPONENT};
use cauer::model::{DataSource, DataSourceError};
use cauer::number::Rational;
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

/// The command-line values of a two-port form: `abcd`, `z`, `y`, `h`, `g`, parsed into the
/// library's one form type, [`Form`](cauer::twoport::Form), and listed in `--help`.
pub fn form_parser() -> impl clap::builder::TypedValueParser<Value = cauer::twoport::Form> {
    use cauer::twoport::Form;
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
    cauer::symbolic::eval_in_s(&expr).map_err(|e| {
        use cauer::symbolic::EvalErrorKind;
        let msg = match &e.kind {
            EvalErrorKind::UnknownName { name } => {
                format!("unknown name `{name}`: an expression here may only use `s` and numbers")
            }
            EvalErrorKind::Call { callee } => format!("unknown function `{callee}`"),
            EvalErrorKind::TooLarge(l) => format!("{l}; the limit bounds time and memory"),
            EvalErrorKind::NonIntegerExponent => format!(
                "the exponent of `^` must be an integer from -{MAX_EXPONENT} to {MAX_EXPONENT}"
            ),
            _ => e.to_string(),
        };
        CliError(lang::diagnostic::snippet(
            &format!("error: {msg}"),
            "here",
            e.span,
            origin,
            text,
        ))
        .into()
    })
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
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(StdoutClosed.into()),
        other => Ok(other?),
    }
}

/// Writes one line on stdout and returns an error when that fails. A closed pipe (`cauer tf ...
/// | head -c 10`) becomes [`StdoutClosed`], which [`crate::cli::main`] turns into a quiet exit 0.
pub fn write_stdout(args: fmt::Arguments<'_>) -> anyhow::Result<()> {
    write_stdout_with(args, b"\n")
}

/// Writes text on stdout without adding a newline (see [`write_stdout`]).
pub fn write_stdout_raw(args: fmt::Arguments<'_>) -> anyhow::Result<()> {
    write_stdout_with(args, b"")
}

fn write_stdout_with(args: fmt::Arguments<'_>, end: &[u8]) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_fmt(args).and_then(|()| out.write_all(end)) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(StdoutClosed.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to standard output")),
    }
}

/// The command has printed its result and ends with this exit status, without a message (the
/// verdict "not positive real" of `cauer passivity` is 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ExitWith(pub u8);

impl fmt::Display for ExitWith {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "exit status {}", self.0)
    }
}

impl std::error::Error for ExitWith {}

/// Standard output was closed by the reader: the command ends normally, without a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StdoutClosed;

impl fmt::Display for StdoutClosed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("standard output was closed")
    }
}

impl std::error::Error for StdoutClosed {}

/// `println!` for commands: writes a line on stdout and returns from the enclosing function
/// (which must return `anyhow::Result`) when stdout is closed or fails.
macro_rules! outln {
    () => {
        $crate::cli::common::write_stdout(format_args!(""))?
    };
    ($($arg:tt)*) => {
        $crate::cli::common::write_stdout(format_args!($($arg)*))?
    };
}
pub(crate) use outln;

/// `print!` for commands (see [`outln!`]).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::common::write_stdout_raw(format_args!($($arg)*))?
    };
}
pub(crate) use out;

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

/// Reads a data file for a fit, refusing one larger than [`cauer::limits::MAX_DATA_BYTES`]; `path`
/// is the name as written (for messages), `file` where it is.
pub fn read_data_file(path: &str, file: &Path) -> Result<String, DataSourceError> {
    let meta = match std::fs::metadata(file) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(DataSourceError::NotFound {
                path: path.into(),
                looked_at: Some(file.display().to_string()),
            })
        }
        Err(e) => {
            return Err(DataSourceError::Unreadable {
                path: path.into(),
                reason: e.to_string(),
            })
        }
    };
    if !meta.is_file() {
        return Err(DataSourceError::Unreadable {
            path: path.into(),
            reason: "not a regular file".into(),
        });
    }
    if meta.len() > MAX_DATA_BYTES {
        return Err(DataSourceError::TooLarge {
            path: path.into(),
            bytes: meta.len(),
            limit: MAX_DATA_BYTES,
        });
    }
    std::fs::read_to_string(file).map_err(|e| DataSourceError::Unreadable {
        path: path.into(),
        reason: e.to_string(),
    })
}

/// The data source of `cauer run`: paths relative to the model file's directory (an absolute
/// path is taken as it is).
pub struct ModelDirectory {
    /// The model file's directory.
    pub dir: std::path::PathBuf,
}

impl ModelDirectory {
    /// The directory of the model file `model`.
    pub fn of(model: &Path) -> ModelDirectory {
        ModelDirectory {
            dir: model.parent().map(Path::to_path_buf).unwrap_or_default(),
        }
    }
}

impl DataSource for ModelDirectory {
    fn read(&self, path: &str) -> Result<String, DataSourceError> {
        read_data_file(path, &self.dir.join(path))
    }
}

/// Creates the output folder `dir` of `--out` (and its parents) if needed, with an error that
/// names it.
pub fn create_out_dir(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("error: cannot create {}: {e}", dir.display())).into())
}

/// Says which files a command wrote: one line `wrote PATH` a file on stderr (stdout stays the
/// command's report or JSON document). Every command that writes files calls it.
pub fn announce_written<P: AsRef<Path>>(paths: &[P]) {
    for p in paths {
        eprintln!("wrote {}", p.as_ref().display());
    }
}

/// Writes `files` (name, contents) into `dir`, which is created if needed. Each file is written
/// to a temporary name in `dir` and renamed into place, so that a reader never sees half a file;
/// a name that is not a plain file name, or a path in `dir` that is a symbolic link or not a
/// regular file, is refused, so nothing is written outside `dir`. On failure the error says
/// which files were already written. Returns how many were written.
pub fn write_outputs<C: AsRef<[u8]>>(dir: &Path, files: &[(String, C)]) -> anyhow::Result<usize> {
    create_out_dir(dir)?;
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
                    name.chars().take(40).collect::<String>()
                ),
            ));
        }
        write_file(&dir.join(name), contents.as_ref()).map_err(|why| fail(&written, why))?;
        written.push(name);
    }
    Ok(written.len())
}

/// Writes one file: refused when `path` exists and is not a regular file (a symbolic link, which
/// could point outside the folder, or a folder); else written to a temporary name beside it,
/// created new (a link planted under that name is removed first, never followed), and renamed
/// into place. The error is a sentence naming the path.
pub fn write_file(path: &Path, contents: &[u8]) -> Result<(), String> {
    use std::io::Write as _;
    if let Ok(meta) = std::fs::symlink_metadata(path) {
        if !meta.file_type().is_file() {
            return Err(format!(
                "{} exists and is not a regular file (a link or a folder); remove it first",
                path.display()
            ));
        }
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    if std::fs::symlink_metadata(&tmp).is_ok() {
        let _ = std::fs::remove_file(&tmp);
    }
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .and_then(|mut f| f.write_all(contents))
        .and_then(|()| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            format!("cannot write {}: {e}", path.display())
        })
}

/// Refuses `--png` in a build without PNG rendering (the cargo feature `png`), before any work.
pub fn require_png(png: bool) -> anyhow::Result<()> {
    if png && !cauer::emit::png::ENABLED {
        return Err(CliError(format!(
            "error: --png: {}",
            cauer::emit::png::PngError::Disabled
        ))
        .into());
    }
    Ok(())
}

/// Writes an SVG file and, with `png`, its PNG rendering beside it (`x.svg`, `x.png`); returns
/// the paths written.
pub fn write_svg(path: &Path, svg: &str, png: bool) -> anyhow::Result<Vec<std::path::PathBuf>> {
    let rendering = if png {
        Some(
            cauer::emit::png::svg_to_png(svg, cauer::emit::png::DEFAULT_SCALE)
                .map_err(|e| CliError(format!("error: {}: {e}", path.display())))?,
        )
    } else {
        None
    };
    let mut written = vec![path.to_path_buf()];
    write_file(path, svg.as_bytes()).map_err(|why| CliError(format!("error: {why}")))?;
    if let Some(bytes) = rendering {
        let png_path = path.with_extension("png");
        write_file(&png_path, &bytes).map_err(|why| CliError(format!("error: {why}")))?;
        written.push(png_path);
    }
    Ok(written)
}
