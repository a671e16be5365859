//! The long explanation of every diagnostic code, as `rustc --explain` gives them:
//! `cauer explain E020`.
//!
//! [`CODES`] is the one table of the codes cauer reports, whichever layer reports them: `E0xx`
//! and `W047` from the parser and checker ([`super::DiagnosticKind::code`]), `P001` from the
//! plant statements (`model::load`), `B0xx` from the elaboration of bond graphs and chains
//! (`bondgraph::elaborate`), and `R0xx` from a step that fails at run time (`model::run`).
//! Each [`CodeDoc`] says what is wrong, why cauer refuses it, gives a small `.bg` source that
//! produces the code (a model that passes `cauer check` and fails at run time for an `R` code),
//! and the fix.
//!
//! Adding a code is adding one entry to [`CODES`]: the command line (`cauer explain`, its
//! list and `--json`), the table of `docs/language.md` ([`markdown_table`]) and the tests read
//! this table. `tests/explain.rs` fails when a code literal appears in `src/` without an entry,
//! when an entry's example does not produce its code, and when the documentation's table
//! differs from [`markdown_table`].
//!
//! ```
//! use cauer::lang::explain::{explain, lookup};
//!
//! let doc = explain("e020").unwrap();
//! assert_eq!(doc.code, "E020");
//! assert_eq!(doc.title, "unknown name");
//! // A near miss is answered with the codes it may have meant.
//! let err = lookup("E02").unwrap_err();
//! assert_eq!(err.suggestions, ["E002", "E020"]);
//! ```

use super::diagnostic::{closest, Severity};
use serde::ser::{Serialize, SerializeStruct, Serializer};
use std::fmt;

/// The documentation of one diagnostic code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CodeDoc {
    /// The code, such as `E020`.
    pub code: &'static str,
    /// Whether the code is an error or a warning.
    pub severity: Severity,
    /// A short title, lowercase, as in the list of `cauer explain`.
    pub title: &'static str,
    /// A typical mistake in a few words or a line of `.bg` (empty when none fits on a line), for
    /// the table of `docs/language.md`.
    pub mistake: &'static str,
    /// What is wrong and why cauer refuses it, in paragraphs separated by blank lines.
    pub explanation: &'static str,
    /// A small `.bg` source that produces the code, when one can be written: for a run-time
    /// code, a model that passes `cauer check` and whose run fails with it.
    pub example: Option<&'static str>,
    /// How to fix it, in paragraphs; lines indented by four spaces are `.bg` source.
    pub fix: &'static str,
}

impl CodeDoc {
    /// The layer that reports the code: `check` (`E`, `W`), `plant` (`P`), `elaboration` (`B`)
    /// or `run` (`R`).
    pub fn stage(&self) -> &'static str {
        match self.code.as_bytes().first() {
            Some(b'P') => "plant",
            Some(b'B') => "elaboration",
            Some(b'R') => "run",
            _ => "check",
        }
    }

    /// `error` or `warning`.
    pub fn severity_word(&self) -> &'static str {
        match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }

    /// The kind of the code in words, such as `check error` or `run-time error`.
    pub fn kind(&self) -> String {
        match self.stage() {
            "run" => format!("run-time {}", self.severity_word()),
            stage => format!("{stage} {}", self.severity_word()),
        }
    }

    /// The explanation as text for a terminal: the code and title, the explanation, the
    /// example indented by four spaces, and the fix. Ends with a newline.
    pub fn render(&self) -> String {
        let mut out = format!("{}: {}\n({})\n\n", self.code, self.title, self.kind());
        out.push_str(self.explanation.trim_end());
        out.push_str("\n\n");
        if let Some(example) = self.example {
            if self.stage() == "run" {
                out.push_str(&format!(
                    "This model passes `cauer check`; `cauer run` fails with {}:\n\n",
                    self.code
                ));
            } else {
                out.push_str(&format!("This model gives {}:\n\n", self.code));
            }
            for line in example.lines() {
                if line.is_empty() {
                    out.push('\n');
                } else {
                    out.push_str(&format!("    {line}\n"));
                }
            }
            out.push('\n');
        }
        out.push_str(self.fix.trim_end());
        out.push('\n');
        out
    }
}

impl Serialize for CodeDoc {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut s = serializer.serialize_struct("CodeDoc", 8)?;
        s.serialize_field("code", self.code)?;
        s.serialize_field("severity", self.severity_word())?;
        s.serialize_field("stage", self.stage())?;
        s.serialize_field("title", self.title)?;
        s.serialize_field("mistake", self.mistake)?;
        s.serialize_field("explanation", self.explanation)?;
        s.serialize_field("example", &self.example)?;
        s.serialize_field("fix", self.fix)?;
        s.end()
    }
}

/// A code that is not in [`CODES`], with the codes it may have meant.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownCode {
    /// The code as written.
    pub code: String,
    /// Near misses, best first (empty when nothing is close).
    pub suggestions: Vec<&'static str>,
}

impl fmt::Display for UnknownCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "no diagnostic code `{}`", self.code)?;
        match self.suggestions.as_slice() {
            [] => write!(f, " (`cauer explain` lists them all)"),
            [one] => write!(f, "; did you mean `{one}`?"),
            many => {
                let quoted: Vec<String> = many.iter().map(|c| format!("`{c}`")).collect();
                let (last, rest) = quoted.split_last().expect("two or more");
                write!(f, "; did you mean {} or {last}?", rest.join(", "))
            }
        }
    }
}

impl std::error::Error for UnknownCode {}

/// The documentation of `code`, case-insensitive (`e020` is `E020`), surrounding blanks
/// ignored; `None` if there is no such code.
pub fn explain(code: &str) -> Option<&'static CodeDoc> {
    let code = code.trim();
    CODES.iter().find(|d| d.code.eq_ignore_ascii_case(code))
}

/// [`explain`], or the codes `code` may have meant: every code with the same number when
/// `code` is a number (`20`, `020`); for a letter and one or two digits, the codes with a zero
/// put before or after them (`E02`: `E002`, `E020`); else the closest code by edit distance
/// (`E0200`: `E020`).
pub fn lookup(code: &str) -> Result<&'static CodeDoc, UnknownCode> {
    explain(code).ok_or_else(|| UnknownCode {
        code: code.to_string(),
        suggestions: suggestions(code),
    })
}

/// The codes `code` may have meant (see [`lookup`]).
pub fn suggestions(code: &str) -> Vec<&'static str> {
    let word = code.trim().to_ascii_uppercase();
    if word.is_empty() {
        return Vec::new();
    }
    if word.len() <= 3 && word.bytes().all(|b| b.is_ascii_digit()) {
        let number = format!("{word:0>3}");
        return CODES
            .iter()
            .filter(|d| d.code[1..] == number)
            .map(|d| d.code)
            .collect();
    }
    // Split after the first character, which need not be ASCII.
    let mut chars = word.chars();
    let letter = chars.next().unwrap_or(' ');
    let digits = chars.as_str();
    if (1..=2).contains(&digits.len()) && digits.bytes().all(|b| b.is_ascii_digit()) {
        // A letter and one or two digits: a zero left out before or after them.
        let mut found: Vec<&'static str> = Vec::new();
        for candidate in [
            format!("{letter}{digits:0>3}"),
            format!("{letter}{digits:0<3}"),
        ] {
            if let Some(d) = explain(&candidate) {
                if !found.contains(&d.code) {
                    found.push(d.code);
                }
            }
        }
        return found;
    }
    closest(&word, CODES.iter().map(|d| d.code))
        .and_then(|c| explain(&c))
        .map(|d| vec![d.code])
        .unwrap_or_default()
}

/// The table of every code for `docs/language.md`: code, kind, title and a typical mistake,
/// one row a code in the order of [`CODES`]. Ends with a newline.
pub fn markdown_table() -> String {
    let mut out = String::from("| code | kind | title | for example |\n|---|---|---|---|\n");
    for d in CODES {
        out.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            d.code,
            d.kind(),
            d.title,
            d.mistake
        ));
    }
    out
}

mod codes;

pub use codes::CODES;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_unique_and_well_formed() {
        for (i, d) in CODES.iter().enumerate() {
            let (letter, number) = d.code.split_at(1);
            assert!("EWPBR".contains(letter), "{}", d.code);
            assert!(
                number.len() == 3 && number.bytes().all(|b| b.is_ascii_digit()),
                "{}",
                d.code
            );
            assert_eq!(
                letter == "W",
                d.severity == Severity::Warning && letter != "B",
                "{}",
                d.code
            );
            assert!(
                CODES[..i].iter().all(|e| e.code != d.code),
                "{} twice",
                d.code
            );
            assert!(!d.title.is_empty() && !d.explanation.is_empty() && !d.fix.is_empty());
            assert_eq!(d.title, d.title.trim_end_matches('.'), "{}", d.code);
            assert!(!d.mistake.contains('|'), "{}: a table cell", d.code);
        }
    }

    #[test]
    fn lookup_is_case_insensitive_with_near_misses() {
        assert_eq!(explain("e020").map(|d| d.code), Some("E020"));
        assert_eq!(explain(" W047 ").map(|d| d.code), Some("W047"));
        assert_eq!(explain("E999"), None);
        assert_eq!(suggestions("20"), ["E020", "R020"]);
        assert_eq!(suggestions("47"), ["W047"]);
        assert_eq!(suggestions("001"), ["E001", "P001", "B001", "R001"]);
        assert_eq!(suggestions("E02"), ["E002", "E020"]);
        assert_eq!(suggestions("E0200"), ["E020"]);
        assert_eq!(suggestions("Q020"), ["E020"]);
        assert!(suggestions("xyzzy").is_empty());
        assert!(suggestions("").is_empty());
        let err = lookup("E0200").unwrap_err();
        assert_eq!(
            err.to_string(),
            "no diagnostic code `E0200`; did you mean `E020`?"
        );
        assert_eq!(
            lookup("E02").unwrap_err().to_string(),
            "no diagnostic code `E02`; did you mean `E002` or `E020`?"
        );
    }

    #[test]
    fn the_rendering_shows_the_example_and_the_fix() {
        let text = explain("E020").unwrap().render();
        assert!(
            text.starts_with("E020: unknown name\n(check error)\n"),
            "{text}"
        );
        assert!(
            text.contains("This model gives E020:\n\n    cauer 1\n"),
            "{text}"
        );
        assert!(text.ends_with("    param Jt = Js + Jm\n"), "{text}");
        let run = explain("R007").unwrap().render();
        assert!(run.contains("passes `cauer check`"), "{run}");
    }

    #[test]
    fn the_table_has_a_row_a_code() {
        let table = markdown_table();
        assert_eq!(table.lines().count(), CODES.len() + 2);
        assert!(table.contains("| E020 | check error | unknown name | `Js + Jmm` |\n"));
        assert!(table.contains("| R007 | run-time error |"));
    }
}
