//! What an editor asks about a `.bg` source, answered without any protocol: diagnostics with
//! their byte spans, the symbol index (definitions and references), hover texts, completion
//! items, the outline and formatting. `cauer lsp` (the binary's `cli::lsp`) is a thin Language
//! Server Protocol layer over this module; any other front end can use it as it is.
//!
//! Every answer comes from the tables the checker and the runner read: the diagnostics are
//! those of [`crate::model::check`] (the same text at the same place as `cauer check`), the
//! statements come from [`crate::model::statements::STATEMENTS`] and the parser's keyword list,
//! the functions and options from [`crate::lang::builtins`], the response of a `synthesize`
//! step is read by the runner's own function ([`crate::model::statements::describe_response`]).
//! Parameter values are exact rationals from the elaboration (computed on the first hover of a
//! source, not on every change); their decimal forms are the nearest `f64`.
//!
//! Spans are byte offsets; [`position::Lines`] converts them to the editor's lines and UTF-16
//! columns. No function here panics on any text, half-typed or not.

mod complete;
mod fixes;
mod hover;
mod outline;
pub mod position;
pub mod symbols;

pub use complete::{complete, Completion, CompletionKind};
pub use fixes::{sign_fix, RunFix};
pub use hover::{hover, Hover};
pub use outline::{outline, OutlineItem};
pub use position::{Lines, Position};
pub use symbols::{Occurrence, Symbol, SymbolIndex, SymbolKind};

use crate::lang::ast::Model;
use crate::lang::Span;
use crate::model::{CheckReport, DiagnosticReport};
use serde::Serialize;
use std::sync::OnceLock;

/// One source analyzed: its check report, its syntax tree and symbol index.
#[derive(Debug)]
pub struct Analysis {
    /// The source text.
    pub source: String,
    /// Its line index.
    pub lines: Lines,
    /// The syntax tree (`None` when the text is not a cauer model).
    pub model: Option<Model>,
    /// What `cauer check` reports.
    pub report: CheckReport,
    /// The names and their occurrences.
    pub index: SymbolIndex,
    /// The exact parameter values, computed when first asked.
    values: OnceLock<Option<crate::symbolic::Env>>,
    /// The sign fixes of the `synthesize` steps asked about, by step index (each needs a run,
    /// made once per text: an editor asks for code actions at every move of the cursor).
    sign_fixes: std::sync::Mutex<std::collections::BTreeMap<usize, Option<RunFix>>>,
}

/// A diagnostic as an editor shows it: the check's message at its span, with the related
/// place and the fix a "did you mean" hint suggests.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct EditorDiagnostic {
    /// The bytes to underline (at least one character where the file has one).
    pub span: Span,
    /// `true` for an error, `false` for a warning.
    pub error: bool,
    /// The stable code (`E020`), which `cauer explain` explains.
    pub code: String,
    /// The message of `cauer check`, with its hint on a second line.
    pub message: String,
    /// The other places the diagnostic points at and what each is ("first here", "`c` is
    /// declared here in N/m"): the check's secondary labels.
    pub related: Vec<(Span, String)>,
    /// The replacement a "did you mean" hint suggests for the bytes of `span`.
    pub fix: Option<String>,
}

impl Analysis {
    /// Checks `source` (named `file` in rendered messages) and indexes its names.
    pub fn new(file: &str, source: &str) -> Analysis {
        // Never cancelled, so never `None`.
        Analysis::new_unless(file, source, &|| false).unwrap_or_else(|| Analysis {
            source: source.to_string(),
            lines: Lines::new(source),
            model: None,
            report: CheckReport::default(),
            index: SymbolIndex::default(),
            values: OnceLock::new(),
            sign_fixes: Default::default(),
        })
    }

    /// [`Analysis::new`] that gives up (`None`) as soon as `cancelled()` says so, asked between
    /// the phases of the check ([`crate::model::check_parts_unless`]) and before the index: the
    /// language server's "a newer text of this document has arrived".
    pub fn new_unless(file: &str, source: &str, cancelled: &dyn Fn() -> bool) -> Option<Analysis> {
        let (model, report) = crate::model::check_parts_unless(file, source, cancelled)?;
        if cancelled() {
            return None;
        }
        let index = model.as_ref().map(SymbolIndex::new).unwrap_or_default();
        Some(Analysis {
            source: source.to_string(),
            lines: Lines::new(source),
            model,
            report,
            index,
            values: OnceLock::new(),
            sign_fixes: Default::default(),
        })
    }

    /// The diagnostics of the check, for the editor.
    pub fn diagnostics(&self) -> Vec<EditorDiagnostic> {
        self.report
            .diagnostics
            .iter()
            .map(|d| editor_diagnostic(&self.source, d))
            .collect()
    }

    /// The declaration of the name at `offset`.
    pub fn definition(&self, offset: usize) -> Option<Span> {
        self.index.definition(offset)
    }

    /// Every occurrence of the name at `offset`.
    pub fn references(&self, offset: usize, include_declaration: bool) -> Vec<Span> {
        self.index.references(offset, include_declaration)
    }

    /// The source in the canonical layout of `cauer fmt`, or why it cannot be formatted (a
    /// syntax error).
    pub fn format(&self) -> Result<String, String> {
        crate::lang::format_source(&self.source).map_err(|e| e.to_string())
    }

    /// The parameters' exact values after elaboration (with the plants' outputs), or `None`
    /// when the plants cannot be evaluated.
    pub(crate) fn values(&self) -> Option<&crate::symbolic::Env> {
        self.values
            .get_or_init(|| {
                let model = self.model.as_ref()?;
                let env = crate::model::plant_env(model).ok()?;
                let (elab, _) = crate::bondgraph::elaborate::elaborate(
                    model,
                    crate::bondgraph::elaborate::ParameterMode::Numeric,
                    env,
                );
                Some(elab.env)
            })
            .as_ref()
    }

    /// The text of `span`, or "" for a span outside the source.
    pub(crate) fn text(&self, span: Span) -> &str {
        self.source.get(span.start..span.end).unwrap_or("")
    }
}

fn editor_diagnostic(source: &str, d: &DiagnosticReport) -> EditorDiagnostic {
    let mut span = d.span;
    span.end = span.end.max(span.start).min(source.len());
    span.start = span.start.min(span.end);
    let mut message = d.message.clone();
    if let Some(hint) = &d.hint {
        message.push_str("\nhint: ");
        message.push_str(hint);
    }
    let fix = d.hint.as_deref().and_then(did_you_mean).filter(|_| {
        let text = source.get(span.start..span.end).unwrap_or("");
        !text.is_empty() && !text.contains(char::is_whitespace)
    });
    EditorDiagnostic {
        span,
        error: d.is_error(),
        code: d.code.clone(),
        message,
        related: d
            .labels
            .iter()
            .map(|l| (Span::new(l.span[0], l.span[1]), l.text.clone()))
            .collect(),
        fix,
    }
}

/// The name of a "did you mean `X`?" hint.
fn did_you_mean(hint: &str) -> Option<String> {
    let rest = &hint[hint.find("did you mean `")? + "did you mean `".len()..];
    let name = &rest[..rest.find('`')?];
    (!name.is_empty()).then(|| name.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagnostics_are_those_of_check_with_spans_and_fixes() {
        let src = "cauer 1\nparam mass = 2 kg\nparam k = 3*mas\nparam mass = 1\n";
        let a = Analysis::new("m.bg", src);
        let report = crate::model::check("m.bg", src);
        let ds = a.diagnostics();
        assert_eq!(ds.len(), report.diagnostics.len());
        let unknown = ds.iter().find(|d| d.code == "E020").expect("E020");
        assert_eq!(&src[unknown.span.start..unknown.span.end], "mas");
        assert_eq!(unknown.fix.as_deref(), Some("mass"));
        assert!(unknown.message.starts_with(&report.diagnostics[0].message));
        let twice = ds.iter().find(|d| d.code == "E021").expect("E021");
        let (first, _) = twice.related[0].clone();
        assert_eq!(first.start, src.find("mass").unwrap());
    }

    #[test]
    fn half_typed_sources_do_not_panic() {
        let src = include_str!("../../examples/submarine_actuator.bg");
        for cut in (0..src.len()).step_by(97) {
            let mut end = cut;
            while !src.is_char_boundary(end) {
                end -= 1;
            }
            let a = Analysis::new("m.bg", &src[..end]);
            let _ = a.diagnostics();
            for offset in [0, end / 2, end, end + 10] {
                let _ = hover(&a, offset);
                let _ = complete(&a, offset);
                let _ = a.definition(offset);
            }
            let _ = outline(&a);
        }
    }
}
