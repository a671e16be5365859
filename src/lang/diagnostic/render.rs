//! Rendering of located messages: the source line, carets under the span, the hint, and the
//! line index that turns byte offsets into 1-based lines and character columns.

use super::Severity;
use crate::lang::ast::Span;

/// What [`render_at`] draws: a message located at a span, with a label under the carets.
#[derive(Clone, Copy, Debug)]
pub struct Snippet<'a> {
    /// Error or warning.
    pub severity: Severity,
    /// The stable code (`E001`, `B003`, `R001`).
    pub code: &'a str,
    /// The message on the first line.
    pub message: &'a str,
    /// The label after the carets.
    pub label: &'a str,
    /// Where in the source.
    pub span: Span,
    /// A hint line, if any.
    pub hint: Option<&'a str>,
}

/// Renders a located message with the offending source line underlined, as a compiler does:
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
/// A span reaching past its first line is underlined to the end of that line. Every layer that
/// reports a located problem (the checker, the elaborator, the model runner) renders through
/// this one function. The result ends with a newline.
pub fn render_at(s: &Snippet<'_>, file_name: &str, source: &str) -> String {
    render_at_with(s, file_name, source, &LineIndex::new(source))
}

/// [`render_at`] with a [`LineIndex`] of `source` built once for many diagnostics.
pub fn render_at_with(s: &Snippet<'_>, file_name: &str, source: &str, lines: &LineIndex) -> String {
    let severity = match s.severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    };
    let header = format!("{severity}[{}]: {}", s.code, s.message);
    let mut out = snippet_with(&header, s.label, s.span, file_name, source, lines);
    if let Some(hint) = s.hint {
        let pad = " ".repeat(lines.line_col(source, s.span.start).0.to_string().len());
        out.push_str(&format!("{pad} = hint: {hint}\n"));
    }
    out
}

/// The first lines of a rendered diagnostic: `header`, the location of `span` in `source` and
/// the quoted line with the span underlined and labelled (no label when `label` is empty). A
/// long line is quoted as a window around the span (`...` marks a cut), so that the output of
/// many diagnostics on one long line stays proportional to their number. Each line ends with a
/// newline.
pub fn snippet(header: &str, label: &str, span: Span, file_name: &str, source: &str) -> String {
    snippet_with(
        header,
        label,
        span,
        file_name,
        source,
        &LineIndex::new(source),
    )
}

/// [`snippet`] with a [`LineIndex`] of `source` built once for many diagnostics.
pub fn snippet_with(
    header: &str,
    label: &str,
    span: Span,
    file_name: &str,
    source: &str,
    lines: &LineIndex,
) -> String {
    let mut out = format!("{header}\n");
    out.push_str(&quote(label, span, file_name, source, lines, "-->", '^', 0));
    out
}

/// A secondary place of a diagnostic, drawn after the primary one as rustc draws it: `:::`
/// before the location and `-` under the span.
///
/// ```text
///  ::: model.bg:2:7
///   |
/// 2 | param c = 2 N/m
///   |       - `c` is declared here
/// ```
///
/// `gutter` is the width of the primary snippet's line numbers, so that the `|` columns line up.
pub fn secondary_snippet(
    label: &str,
    span: Span,
    file_name: &str,
    source: &str,
    lines: &LineIndex,
    gutter: usize,
) -> String {
    quote(label, span, file_name, source, lines, ":::", '-', gutter)
}

/// The location line and the quoted source line with `mark` under the span.
#[allow(clippy::too_many_arguments)]
fn quote(
    label: &str,
    span: Span,
    file_name: &str,
    source: &str,
    lines: &LineIndex,
    arrow: &str,
    mark: char,
    gutter: usize,
) -> String {
    let start = clamp_to_char_boundary(source, span.start);
    let (line, col) = lines.line_col(source, start);
    let (line_start, line_end) = lines.line_bounds(source, start);
    let end = clamp_to_char_boundary(source, span.end.clamp(start, line_end));
    let from = nth_char_before(source, line_start, start, QUOTE_BEFORE);
    let to = nth_char_after(source, start, line_end, QUOTE_AFTER);
    let end = end.min(to);
    let cut_left = from > line_start;
    let cut_right = to < line_end;
    let text = source[from..to].trim_end_matches('\r');
    let width = count_chars(&source[start..end]).max(1);
    let number = format!("{line:>gutter$}");
    let pad = " ".repeat(number.len());
    // Tabs before the span are kept as tabs so that the carets line up in a terminal.
    let mut lead: String = if cut_left {
        "   ".into()
    } else {
        String::new()
    };
    lead.extend(
        source[from..start]
            .chars()
            .map(|c| if c == '\t' { '\t' } else { ' ' }),
    );
    let text = format!(
        "{}{text}{}",
        if cut_left { "..." } else { "" },
        if cut_right { "..." } else { "" }
    );
    let mut out = format!("{pad}{arrow} {file_name}:{line}:{col}\n");
    out.push_str(&format!("{pad} |\n"));
    out.push_str(&format!("{number} | {text}\n"));
    let carets = mark.to_string().repeat(width);
    if label.is_empty() {
        out.push_str(&format!("{pad} | {lead}{carets}\n"));
    } else {
        out.push_str(&format!("{pad} | {lead}{carets} {label}\n"));
    }
    out
}

/// The byte offsets where the lines of a source begin, for locating many diagnostics in one
/// source: [`LineIndex::line_col`] finds the line of an offset by binary search (`O(log n)`)
/// and counts characters only within that line, where [`line_col`] scans the file from its
/// start. Build it once per source ([`LineIndex::new`] is one pass) and pass it to
/// [`Diagnostic::render_with`], [`render_at_with`] and [`snippet_with`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LineIndex {
    /// The byte offset of the start of each line; the first is 0.
    starts: Vec<usize>,
    /// The number of characters before byte `k * BLOCK`, for every block: a column on a long
    /// line is then counted in `O(BLOCK)`, not from the start of the line.
    block_chars: Vec<usize>,
    /// The length of the source the index was built for.
    len: usize,
}

/// The block size of [`LineIndex`]'s character counts, in bytes.
const BLOCK: usize = 256;

impl LineIndex {
    /// The index of `source`.
    pub fn new(source: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(
            source
                .bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(i, _)| i + 1),
        );
        let mut block_chars = Vec::with_capacity(source.len() / BLOCK + 1);
        let mut chars = 0;
        for block in source.as_bytes().chunks(BLOCK) {
            block_chars.push(chars);
            chars += block.iter().filter(|b| (*b & 0xC0) != 0x80).count();
        }
        block_chars.push(chars);
        LineIndex {
            starts,
            block_chars,
            len: source.len(),
        }
    }

    /// The number of characters of `source` before byte `offset`.
    fn chars_before(&self, source: &str, offset: usize) -> usize {
        let offset = offset.min(source.len());
        let block = offset / BLOCK;
        let base = self.block_chars.get(block).copied().unwrap_or(0);
        base + source.as_bytes()[block * BLOCK..offset]
            .iter()
            .filter(|b| (*b & 0xC0) != 0x80)
            .count()
    }

    /// The number of lines (a final newline starts an empty last line).
    pub fn lines(&self) -> usize {
        self.starts.len()
    }

    /// The 0-based line of a byte offset (clamped to the source).
    fn line_of(&self, offset: usize) -> usize {
        let offset = offset.min(self.len);
        self.starts.partition_point(|&s| s <= offset) - 1
    }

    /// The 1-based line and column (in characters) of byte `offset` in `source`, which must be
    /// the text the index was built from; the same as [`line_col`].
    pub fn line_col(&self, source: &str, offset: usize) -> (usize, usize) {
        let offset = clamp_to_char_boundary(source, offset);
        let line = self.line_of(offset);
        let start = self.starts[line].min(offset);
        (
            line + 1,
            self.chars_before(source, offset) - self.chars_before(source, start) + 1,
        )
    }

    /// The byte range of the line holding `offset`, without its newline.
    pub fn line_bounds(&self, source: &str, offset: usize) -> (usize, usize) {
        let line = self.line_of(offset.min(source.len()));
        let start = self.starts[line].min(source.len());
        let end = self
            .starts
            .get(line + 1)
            .map_or(source.len(), |&next| next - 1)
            .min(source.len());
        (start, end.max(start))
    }
}

/// The largest char boundary of `source` not after `offset`.
fn clamp_to_char_boundary(source: &str, offset: usize) -> usize {
    let mut i = offset.min(source.len());
    while !source.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// How many characters of a long line are quoted before the start of a span.
const QUOTE_BEFORE: usize = 80;
/// How many characters of a long line are quoted from the start of a span on.
const QUOTE_AFTER: usize = 120;

/// The number of characters in `s`, counted on bytes (faster than `chars().count()` on long
/// text).
fn count_chars(s: &str) -> usize {
    s.bytes().filter(|b| (b & 0xC0) != 0x80).count()
}

/// The byte offset `n` characters before `at`, not before `floor` (both char boundaries).
fn nth_char_before(source: &str, floor: usize, at: usize, n: usize) -> usize {
    source[floor..at]
        .char_indices()
        .rev()
        .nth(n.saturating_sub(1))
        .map_or(floor, |(i, _)| floor + i)
}

/// The byte offset `n` characters after `at`, not after `ceiling` (both char boundaries).
fn nth_char_after(source: &str, at: usize, ceiling: usize, n: usize) -> usize {
    source[at..ceiling]
        .char_indices()
        .nth(n)
        .map_or(ceiling, |(i, _)| at + i)
}

/// The 1-based line and column (in characters) of byte `offset` in `source`.
pub fn line_col(source: &str, offset: usize) -> (usize, usize) {
    let offset = clamp_to_char_boundary(source, offset);
    let before = &source[..offset];
    let line = before.bytes().filter(|&b| b == b'\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = count_chars(&before[line_start..]) + 1;
    (line, col)
}
