//! `cauer fmt FILE... [--check]`: lays `.bg` files out in the canonical layout of
//! [`cauer::lang::format_source`].
//!
//! Each file is rewritten in place (to a temporary file beside it, then renamed over it, with
//! the file's permissions; a symbolic link is followed and kept), and only when its text
//! changes. With `--check` nothing is written:
//! the names of the files that would change are printed on stdout, one a line, each followed on
//! stderr by a short diff of its first differing lines, and the command exits with status 1 if
//! any would change. `-` reads standard input and writes the formatted text on stdout. A file
//! that cannot be read or has syntax errors is reported on stderr with its file, line and
//! column and left as it is; the other files are still formatted, and the command exits with
//! status 2.

use super::common::{write_file, write_stdout_raw, CliError, ExitWith};
use cauer::lang::{format_source, short_diff};
use clap::Args;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The lines of each side that `--check` shows of a file that would change.
const DIFF_LINES: usize = 6;

/// Arguments of `cauer fmt`.
#[derive(Args, Debug)]
#[command(
    after_help = "Exit status: 0 when every file is formatted (or was rewritten), 1 with \
    --check when a file would change, 2 when a file cannot be read or has a syntax error \
    (its diagnostics are printed and it is left as it is)."
)]
pub struct FmtArgs {
    /// The `.bg` files to format in place; `-` reads standard input and writes the formatted
    /// text on standard output.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Write nothing: print the name of every file that would change (on stdout, with a short
    /// diff of its first differing lines on stderr) and exit with status 1 if any would.
    #[arg(long)]
    pub check: bool,
}

/// What happened to one file.
enum Outcome {
    /// Already formatted.
    Unchanged,
    /// Rewritten, or printed on stdout for `-`.
    Formatted,
    /// With `--check`: would change.
    WouldChange,
}

/// Runs `cauer fmt`.
pub fn run(args: &FmtArgs) -> anyhow::Result<()> {
    let stdin = Path::new("-");
    if args.files.iter().filter(|f| f.as_path() == stdin).count() > 1 {
        // A usage error, with the status of the argument parser's.
        eprintln!("error: `-` (standard input) may be given once");
        return Err(ExitWith(2).into());
    }
    let mut failed = 0usize;
    let mut would_change = 0usize;
    for file in &args.files {
        match format_file(file, args.check) {
            Ok(Outcome::WouldChange) => would_change += 1,
            Ok(Outcome::Unchanged | Outcome::Formatted) => {}
            Err(e) => {
                // The closed-stdout case ends the command as every command does.
                if e.downcast_ref::<super::common::StdoutClosed>().is_some() {
                    return Err(e);
                }
                eprintln!("{}", super::common::render_error(&e));
                failed += 1;
            }
        }
    }
    if failed > 0 {
        return Err(ExitWith(2).into());
    }
    if would_change > 0 {
        return Err(ExitWith(1).into());
    }
    Ok(())
}

/// Formats one file (or standard input for `-`).
fn format_file(path: &Path, check: bool) -> anyhow::Result<Outcome> {
    let is_stdin = path == Path::new("-");
    let name = if is_stdin {
        "<stdin>".to_string()
    } else {
        path.display().to_string()
    };
    let bytes = if is_stdin {
        let mut bytes = Vec::new();
        std::io::stdin()
            .read_to_end(&mut bytes)
            .map_err(|e| CliError(format!("error: cannot read standard input: {e}")))?;
        bytes
    } else {
        std::fs::read(path).map_err(|e| CliError(format!("error: cannot read {name}: {e}")))?
    };
    let raw = text_of(bytes, &name)?;
    // The parser skips a byte-order mark; the formatted text has none, and locations are
    // counted without it, as `cauer check` counts them.
    let text = raw.strip_prefix('\u{feff}').unwrap_or(&raw);
    let formatted = format_source(text).map_err(|e| CliError(e.render(&name, text)))?;
    if formatted == raw {
        if is_stdin && !check {
            write_stdout_raw(format_args!("{formatted}"))?;
        }
        return Ok(Outcome::Unchanged);
    }
    if check {
        super::common::write_stdout(format_args!("{name}"))?;
        if let Some(diff) = short_diff(&raw, &formatted, &name, DIFF_LINES) {
            eprint!("{diff}");
        }
        return Ok(Outcome::WouldChange);
    }
    if is_stdin {
        write_stdout_raw(format_args!("{formatted}"))?;
    } else {
        // A symbolic link is followed: the file it names is rewritten and the link kept.
        let target = std::fs::canonicalize(path)
            .map_err(|e| CliError(format!("error: cannot resolve {name}: {e}")))?;
        let permissions = std::fs::metadata(&target).map(|m| m.permissions()).ok();
        write_file(&target, formatted.as_bytes())
            .map_err(|why| CliError(format!("error: {why}")))?;
        if let Some(p) = permissions {
            std::fs::set_permissions(&target, p).map_err(|e| {
                CliError(format!(
                    "error: {name} was formatted, but its permissions could not be restored: {e}"
                ))
            })?;
        }
    }
    Ok(Outcome::Formatted)
}

/// The text of a file, or an error located at its first byte that is not UTF-8.
fn text_of(bytes: Vec<u8>, name: &str) -> anyhow::Result<String> {
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let valid = e.utf8_error().valid_up_to();
        let before = &bytes[..valid];
        let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |k| k + 1);
        // The prefix is valid UTF-8, so its characters can be counted.
        let column = 1 + String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count();
        CliError(format!(
            "error: {name}:{line}:{column}: the file is not UTF-8 text (byte 0x{:02x})",
            bytes[valid]
        ))
        .into()
    })
}
