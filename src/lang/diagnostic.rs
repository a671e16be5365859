//! Diagnostics: what is wrong in a `.bg` file, where, and how to fix it.
//!
//! A [`Diagnostic`] keeps its data ([`DiagnosticKind`], a [`Span`], an optional hint) apart from
//! its rendering: [`Diagnostic::message`] and [`Diagnostic::label`] hold every message in one
//! place, and [`Diagnostic::render`] lays it out as a compiler would:
//!
//! ```text
//! error[E001]: expected an expression, found end of input
//!  --> model.bg:3:9
//!   |
//! 3 | param a =
//!   |          ^ expected an expression
//!   = hint: write a value after `=`
//! ```
//!
//! Lines and columns are 1-based; a column counts characters (not bytes) from the start of the
//! line. Messages are lowercase without a trailing full stop.
//!
//! # References
//! - The layout follows rustc's diagnostics; the data/rendering split follows gleam's
//!   `ParseError { error, location }` with its `details()`.

use super::ast::Span;
use std::fmt;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The model cannot be used.
    Error,
    /// The model can be used, but something looks wrong.
    Warning,
}

/// What a diagnostic is about, with the data its message needs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DiagnosticKind {
    /// The text does not follow the grammar.
    Syntax {
        /// What the grammar would have accepted here, in words (`an expression`, `` `)` ``).
        expected: Vec<String>,
        /// What was found instead, in words (`` `*` ``, `end of line`).
        found: String,
    },
    /// An expression nests deeper than the parser accepts.
    TooDeep {
        /// The deepest nesting accepted.
        limit: usize,
    },
}

impl DiagnosticKind {
    /// The stable code of this kind, such as `E001`.
    pub fn code(&self) -> &'static str {
        match self {
            DiagnosticKind::Syntax { .. } => "E001",
            DiagnosticKind::TooDeep { .. } => "E002",
        }
    }

    /// The severity of this kind.
    pub fn severity(&self) -> Severity {
        Severity::Error
    }
}

/// A problem found in a source file, with its location and an optional hint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// What is wrong.
    pub kind: DiagnosticKind,
    /// Where: the bytes to underline.
    pub span: Span,
    /// How to fix it, when there is something useful to say.
    pub hint: Option<String>,
}

/// Joins alternatives as `a`, `a or b`, `a, b or c`.
fn one_of(items: &[String]) -> String {
    match items {
        [] => "something else".to_string(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    }
}

impl Diagnostic {
    /// A diagnostic of `kind` at `span`, without a hint.
    pub fn new(kind: DiagnosticKind, span: Span) -> Diagnostic {
        Diagnostic {
            kind,
            span,
            hint: None,
        }
    }

    /// The same diagnostic with a hint.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Diagnostic {
        self.hint = Some(hint.into());
        self
    }

    /// The stable code, such as `E001`.
    pub fn code(&self) -> &'static str {
        self.kind.code()
    }

    /// The severity.
    pub fn severity(&self) -> Severity {
        self.kind.severity()
    }

    /// Whether this diagnostic is an error (not a warning).
    pub fn is_error(&self) -> bool {
        self.severity() == Severity::Error
    }

    /// The one-line message: lowercase, no trailing full stop.
    pub fn message(&self) -> String {
        match &self.kind {
            DiagnosticKind::Syntax { expected, found } => {
                format!("expected {}, found {}", one_of(expected), found)
            }
            DiagnosticKind::TooDeep { limit } => {
                format!("expression nests deeper than {limit} levels")
            }
        }
    }

    /// The short label printed under the underlined source.
    pub fn label(&self) -> String {
        match &self.kind {
            DiagnosticKind::Syntax { expected, .. } => format!("expected {}", one_of(expected)),
            DiagnosticKind::TooDeep { .. } => "too deeply nested".to_string(),
        }
    }

    /// The 1-based line and column (in characters) of the start of the span in `source`.
    pub fn line_col(&self, source: &str) -> (usize, usize) {
        line_col(source, self.span.start)
    }

    /// Renders the diagnostic with the offending source line underlined:
    ///
    /// ```text
    /// error[E001]: message
    ///  --> file:line:col
    ///   |
    /// 3 | source line
    ///   |     ^^^ label
    ///   = hint: ...
    /// ```
    ///
    /// A span reaching past its first line is underlined to the end of that line. The result ends
    /// with a newline.
    pub fn render(&self, file_name: &str, source: &str) -> String {
        let severity = match self.severity() {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let start = clamp_to_char_boundary(source, self.span.start);
        let (line, col) = line_col(source, start);
        let line_start = source[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = source[start..]
            .find('\n')
            .map_or(source.len(), |i| start + i);
        let text = source[line_start..line_end].trim_end_matches('\r');
        let end = clamp_to_char_boundary(source, self.span.end.clamp(start, line_end));
        let width = source[start..end].chars().count().max(1);
        let number = line.to_string();
        let pad = " ".repeat(number.len());
        // Tabs before the span are kept as tabs so that the carets line up in a terminal.
        let lead: String = text
            .chars()
            .take(col - 1)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        let mut out = format!("{severity}[{}]: {}\n", self.code(), self.message());
        out.push_str(&format!("{pad}--> {file_name}:{line}:{col}\n"));
        out.push_str(&format!("{pad} |\n"));
        out.push_str(&format!("{number} | {text}\n"));
        out.push_str(&format!(
            "{pad} | {lead}{} {}\n",
            "^".repeat(width),
            self.label()
        ));
        if let Some(hint) = &self.hint {
            out.push_str(&format!("{pad} = hint: {hint}\n"));
        }
        out
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message())
    }
}

impl std::error::Error for Diagnostic {}

/// The largest char boundary of `source` not after `offset`.
fn clamp_to_char_boundary(source: &str, offset: usize) -> usize {
    let mut i = offset.min(source.len());
    while !source.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The 1-based line and column (in characters) of byte `offset` in `source`.
pub fn line_col(source: &str, offset: usize) -> (usize, usize) {
    let offset = clamp_to_char_boundary(source, offset);
    let before = &source[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_like_a_compiler() {
        let source = "cauer 1\n\nparam a = 2 *\n";
        let d = Diagnostic::new(
            DiagnosticKind::Syntax {
                expected: vec!["an expression".into()],
                found: "end of line".into(),
            },
            Span::new(22, 23),
        )
        .with_hint("write a value after the operator");
        let expected = "error[E001]: expected an expression, found end of line\n \
                        --> m.bg:3:14\n  |\n3 | param a = 2 *\n  |              ^ expected an \
                        expression\n  = hint: write a value after the operator\n";
        assert_eq!(d.render("m.bg", source), expected);
    }

    #[test]
    fn line_and_column_count_characters() {
        let source = "ab\nμx = 1";
        assert_eq!(line_col(source, 0), (1, 1));
        assert_eq!(line_col(source, 3), (2, 1));
        // `μ` is two bytes: the `x` after it is column 2.
        assert_eq!(line_col(source, 5), (2, 2));
        // An offset inside a character or past the end does not panic.
        assert_eq!(line_col(source, 4), (2, 1));
        assert_eq!(line_col(source, 100), (2, 7));
    }

    #[test]
    fn alternatives_read_as_a_sentence() {
        let list = |v: &[&str]| one_of(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert_eq!(list(&["a"]), "a");
        assert_eq!(list(&["a", "b"]), "a or b");
        assert_eq!(list(&["a", "b", "c"]), "a, b or c");
    }
}
