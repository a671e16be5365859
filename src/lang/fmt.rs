//! The canonical layout of `.bg` files, behind `cauer fmt`: [`format_source`] turns a source
//! into the same model laid out one way, keeping every comment.
//!
//! The formatter works line by line on the source text, with the grammar's parse of each
//! statement to space its words. It never reflows: statements stay on the lines and in the
//! order they were written, and statements sharing a line stay together. The layout:
//!
//! - A block's header ends with ` {` on its line (a `{` written on the next line joins it), each
//!   statement of the body is indented by two spaces, and `}` stands alone on its line.
//! - Statements on one line are separated by ` ; `; a `;` with nothing after it is dropped.
//! - Words are separated by one space. `+`, binary `-`, `=` and `->` have one space on each
//!   side; `*`, `/` and `^` (in expressions and in units) and a unary `-` have none, as in
//!   `B1 + Jm*s`, `kg*m^2` and `s^-2` (two unary signs in a row keep a space: `- -x`); a comma
//!   is followed by one space; parentheses hold no space inside, and a call has none before its
//!   `(`. Strings and number literals are kept as written.
//! - In a run of consecutive lines (no blank line, comment line or block edge between them)
//!   whose first statements are `param` statements, the names are padded so that their `=` line
//!   up (a limit, `param K -> inf`, is left as it is and does not end the run); in a run whose
//!   first statements are elements or junctions of a bond graph, the kinds (`Se`, `0`, `I`,
//!   `MTF`) are padded so that the names line up.
//! - Trailing comments of such a run start in one column, two spaces after the longest line of
//!   the run that has one; a block's header or `}` keeps its comment two spaces after it. A
//!   comment on a line of its own is indented with the code around it. The text of a comment is
//!   kept as written, without trailing white space.
//! - Runs of blank lines become one blank line; blank lines at the start and end of the file
//!   and of a block body are removed. Lines have no trailing white space, the file ends with a
//!   newline, and a byte-order mark or `\r\n` line ends are dropped.
//!
//! A source with syntax errors is not formatted: [`FormatError::Syntax`] returns its errors.
//! Before returning, the formatter parses its own output again and checks that the model is the
//! one of the input (everything but the spans) and that every comment is still there, in order;
//! a statement whose respaced text would not parse to the same tokens keeps its text with only
//! its white space collapsed. The layout is idempotent: formatting a formatted file changes
//! nothing.
//!
//! # References
//! - `gofmt`, whose alignment of consecutive comments in runs of lines this follows, and
//!   `rustfmt --check` for the command line's check mode.

use super::ast::Span;
use super::diagnostic::{line_col, snippet, Diagnostic};
use super::parser::{BgParser, Rule};
use pest::iterators::Pair;
use pest::Parser;
use std::fmt;

/// The indentation of one block level.
const INDENT: &str = "  ";

/// The spaces between the longest line of a run and its trailing comments.
const COMMENT_GAP: usize = 2;

/// Why a source was not formatted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FormatError {
    /// The source does not parse: its errors, in source order.
    Syntax(Vec<Diagnostic>),
    /// The formatted text would not parse to the model of the source, or would lose a comment:
    /// a defect of the formatter, reported instead of returning a text that means something
    /// else. The span is the comment or the block's `{` concerned, or empty at the start of the
    /// file when the difference is in the model as a whole.
    NotPreserved {
        /// Where in the source.
        span: Span,
        /// What was not preserved, as a phrase (`the model`, `a comment`).
        what: &'static str,
    },
}

impl FormatError {
    /// Renders the error with file, line and column, as the checker renders its diagnostics;
    /// `source` is the text that was given to [`format_source`]. The result ends with a newline.
    pub fn render(&self, file_name: &str, source: &str) -> String {
        match self {
            FormatError::Syntax(diagnostics) => diagnostics
                .iter()
                .map(|d| d.render(file_name, source))
                .collect(),
            // A defect of the formatter, not a mistake in the file: no diagnostic code.
            FormatError::NotPreserved { span, what } => {
                let mut out = snippet(
                    &format!("error: {self}"),
                    &format!("formatting changed {what} here"),
                    *span,
                    file_name,
                    source,
                );
                // The hint lines up under the quoted line, as a diagnostic's does.
                let line = line_col(source, span.start).0;
                let pad = " ".repeat(line.to_string().len());
                out.push_str(&format!(
                    "{pad} = hint: the file is left as it is; please report this as a defect of \
                     `cauer fmt`\n"
                ));
                out
            }
        }
    }
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FormatError::Syntax(d) if d.len() == 1 => {
                write!(f, "not formatted: the file has a syntax error: {}", d[0])
            }
            FormatError::Syntax(d) => {
                write!(f, "not formatted: the file has {} syntax errors", d.len())
            }
            FormatError::NotPreserved { what, .. } => {
                write!(f, "the formatted text would not keep {what}")
            }
        }
    }
}

impl std::error::Error for FormatError {}

/// Formats a `.bg` source in the canonical layout (see the module documentation).
///
/// Returns the formatted text, which parses to the same model as `src` (spans aside) and holds
/// every comment of `src`, or the syntax errors of `src` (the error diagnostics of
/// [`super::parse`]; warnings do not stop formatting, and neither do the errors of
/// [`super::check`], which need no syntax).
///
/// ```
/// let src = "cauer 1\nparam J=2 kg * m^2 # inertia\nparam K  ->inf\n\n\nchain c { series J*s+1 }\n";
/// let formatted = cauer::lang::format_source(src).unwrap();
/// assert_eq!(
///     formatted,
///     "cauer 1\nparam J = 2 kg*m^2  # inertia\nparam K -> inf\n\nchain c {\n  series J*s + 1\n}\n"
/// );
/// assert_eq!(cauer::lang::format_source(&formatted).unwrap(), formatted);
/// ```
pub fn format_source(src: &str) -> Result<String, FormatError> {
    let parsed = super::parse(src);
    let errors: Vec<Diagnostic> = parsed
        .diagnostics
        .into_iter()
        .filter(Diagnostic::is_error)
        .collect();
    let Some(model) = parsed.model.filter(|_| errors.is_empty()) else {
        return Err(FormatError::Syntax(errors));
    };
    let events = scan(src);
    let lines = Layout::build(&events)?;
    let out = render(lines);

    // The output must mean what the input meant.
    let again = super::parse(&out);
    let same = !again.diagnostics.iter().any(Diagnostic::is_error)
        && again.model.as_ref().map(span_free) == Some(span_free(&model));
    if !same {
        return Err(FormatError::NotPreserved {
            span: Span::new(0, 0),
            what: "the model",
        });
    }
    let mut rest = out.as_str();
    for event in &events {
        if let Event::Comment { text, offset } = event {
            match rest.find(text) {
                Some(at) => rest = &rest[at + text.len()..],
                None => {
                    return Err(FormatError::NotPreserved {
                        span: Span::new(*offset, offset + text.len()),
                        what: "a comment",
                    })
                }
            }
        }
    }
    Ok(out)
}

/// The `Debug` rendering of a value with every `Span { start: N, end: M }` replaced by `Span`:
/// two models that differ only in where their parts were written render alike.
pub(crate) fn span_free<T: fmt::Debug>(value: &T) -> String {
    /// The length of the span rendering at the start of `text`, if one is there.
    fn span_at(text: &str) -> Option<usize> {
        let digits = |t: &str| t.len() - t.trim_start_matches(|c: char| c.is_ascii_digit()).len();
        let rest = text.strip_prefix("Span { start: ")?;
        let n = digits(rest);
        let rest = rest[n..].strip_prefix(", end: ")?;
        let m = digits(rest);
        rest[m..].strip_prefix(" }")?;
        (n > 0 && m > 0).then_some("Span { start: , end:  }".len() + n + m)
    }
    let text = format!("{value:?}");
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    while let Some(at) = rest.find("Span { ") {
        out.push_str(&rest[..at]);
        rest = &rest[at..];
        match span_at(rest) {
            Some(len) => {
                out.push_str("Span");
                rest = &rest[len..];
            }
            None => {
                out.push_str("Span { ");
                rest = &rest["Span { ".len()..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// A short unified-style diff of `before` and `after` for people: the file names, then the
/// first hunk (the first differing lines, with up to two lines of context around them, under a
/// `@@ -line,count +line,count @@` header) showing at most `max_lines` changed lines, and a
/// note of how many changed lines were left out. `None` when the texts are equal. The result
/// ends with a newline. A line that differs only in its end says so (`\r` for `\r\n`, or no
/// newline at the end of the file).
///
/// The lines are matched by a longest common subsequence after the common start and end are
/// set aside; when the differing middle is larger than 4 million line pairs, its lines are all
/// shown as removed and added.
pub fn short_diff(before: &str, after: &str, file_name: &str, max_lines: usize) -> Option<String> {
    if before == after {
        return None;
    }
    let old: Vec<&str> = before.split_inclusive('\n').collect();
    let new: Vec<&str> = after.split_inclusive('\n').collect();
    let ops = line_diff(&old, &new);
    const CONTEXT: usize = 2;
    let first = ops.iter().position(|op| *op != Op::Equal)?;
    // The hunk ends where more than two contexts' worth of equal lines follow a change.
    let mut end = first;
    let mut equal_run = 0;
    for (k, op) in ops.iter().enumerate().skip(first) {
        if *op == Op::Equal {
            equal_run += 1;
            if equal_run > 2 * CONTEXT {
                break;
            }
        } else {
            equal_run = 0;
            end = k + 1;
        }
    }
    let start = first.saturating_sub(CONTEXT);
    let stop = (end + CONTEXT).min(ops.len());
    // Line numbers: the lines of each side before the hunk, and in it.
    let count = |range: std::ops::Range<usize>, side: Op| {
        ops[range]
            .iter()
            .filter(|op| **op == Op::Equal || **op == side)
            .count()
    };
    let header = |before: usize, len: usize| {
        // A side with no line in the hunk is numbered by the line before it, as `diff -u` does.
        let line = if len == 0 { before } else { before + 1 };
        format!("{line},{len}")
    };
    let mut out = format!(
        "--- {file_name}\n+++ {file_name} (formatted)\n@@ -{} +{} @@\n",
        header(count(0..start, Op::Delete), count(start..stop, Op::Delete)),
        header(count(0..start, Op::Insert), count(start..stop, Op::Insert)),
    );
    let (mut i, mut j) = (count(0..start, Op::Delete), count(0..start, Op::Insert));
    let mut shown = 0;
    let mut left_out = 0;
    for op in &ops[start..stop] {
        let (mark, line) = match op {
            Op::Equal => (' ', old[i]),
            Op::Delete => ('-', old[i]),
            Op::Insert => ('+', new[j]),
        };
        match op {
            Op::Equal => {
                i += 1;
                j += 1;
            }
            Op::Delete => i += 1,
            Op::Insert => j += 1,
        }
        if *op != Op::Equal {
            if shown == max_lines {
                left_out += 1;
                continue;
            }
            shown += 1;
        } else if left_out > 0 {
            continue;
        }
        out.push(mark);
        out.push_str(line.trim_end_matches(['\n', '\r']));
        if line.ends_with("\r\n") {
            out.push_str("\\r");
        } else if !line.ends_with('\n') {
            out.push_str(" (no newline at end of file)");
        }
        out.push('\n');
    }
    left_out += ops[stop..].iter().filter(|op| **op != Op::Equal).count();
    if left_out > 0 {
        out.push_str(&format!("... and {left_out} more changed line(s)\n"));
    }
    Some(out)
}

/// One step of a line diff.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    /// A line of both texts.
    Equal,
    /// A line of the first text only.
    Delete,
    /// A line of the second text only.
    Insert,
}

/// The steps turning the lines `a` into the lines `b`, by a longest common subsequence (the
/// common start and end first; the middle by dynamic programming when it has at most 4 million
/// line pairs, else removed and added whole).
fn line_diff(a: &[&str], b: &[&str]) -> Vec<Op> {
    let prefix = a.iter().zip(b).take_while(|(x, y)| x == y).count();
    let suffix = a[prefix..]
        .iter()
        .rev()
        .zip(b[prefix..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (a_mid, b_mid) = (&a[prefix..a.len() - suffix], &b[prefix..b.len() - suffix]);
    let mut ops = vec![Op::Equal; prefix];
    let (n, m) = (a_mid.len(), b_mid.len());
    if n.saturating_mul(m) > 4_000_000 {
        ops.extend(std::iter::repeat_n(Op::Delete, n));
        ops.extend(std::iter::repeat_n(Op::Insert, m));
    } else {
        // lcs[i * (m + 1) + j]: the longest common subsequence of a_mid[i..] and b_mid[j..].
        let mut lcs = vec![0u32; (n + 1) * (m + 1)];
        for i in (0..n).rev() {
            for j in (0..m).rev() {
                lcs[i * (m + 1) + j] = if a_mid[i] == b_mid[j] {
                    lcs[(i + 1) * (m + 1) + j + 1] + 1
                } else {
                    lcs[(i + 1) * (m + 1) + j].max(lcs[i * (m + 1) + j + 1])
                };
            }
        }
        let (mut i, mut j) = (0, 0);
        while i < n || j < m {
            if i < n && j < m && a_mid[i] == b_mid[j] {
                ops.push(Op::Equal);
                i += 1;
                j += 1;
            } else if j == m || (i < n && lcs[(i + 1) * (m + 1) + j] >= lcs[i * (m + 1) + j + 1]) {
                ops.push(Op::Delete);
                i += 1;
            } else {
                ops.push(Op::Insert);
                j += 1;
            }
        }
    }
    ops.extend(std::iter::repeat_n(Op::Equal, suffix));
    ops
}

// ---------------------------------------------------------------------------------------------
// Scanning: the source as a sequence of statements, braces, comments and line ends
// ---------------------------------------------------------------------------------------------

/// A piece of the source, in order. The cuts are those of the file parser: statements end at a
/// newline or a `;`, a `{` ends a block header, `}` closes a block, `#` starts a comment that
/// runs to the end of the line, and strings may hold any of these.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event<'a> {
    /// A statement's text, trimmed, at its byte offset.
    Statement { text: &'a str, offset: usize },
    /// A `{`, after the header text before it on its line (empty when the header is the
    /// statement before: a `{` on the line after `chain NAME`).
    Open { head: &'a str, offset: usize },
    /// A `}`.
    Close,
    /// A comment from its `#`, without trailing white space.
    Comment { text: &'a str, offset: usize },
    /// The end of a line of the source.
    LineEnd,
}

/// Cuts `src` into [`Event`]s. Only ASCII bytes are inspected, so every cut falls on a character
/// boundary.
fn scan(src: &str) -> Vec<Event<'_>> {
    let bytes = src.as_bytes();
    let mut events = Vec::new();
    let mut start = if src.starts_with('\u{feff}') { 3 } else { 0 };
    let mut i = start;
    fn trimmed(src: &str, from: usize, to: usize) -> (&str, usize) {
        let text = &src[from..to];
        let lead = text.len() - text.trim_start().len();
        (text.trim(), from + lead)
    }
    fn flush<'a>(src: &'a str, events: &mut Vec<Event<'a>>, from: usize, to: usize) {
        let (text, offset) = trimmed(src, from, to);
        if !text.is_empty() {
            events.push(Event::Statement { text, offset });
        }
    }
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
                if i < bytes.len() && bytes[i] == b'"' {
                    i += 1;
                }
            }
            b'#' => {
                flush(src, &mut events, start, i);
                let end = src[i..].find('\n').map_or(src.len(), |e| i + e);
                events.push(Event::Comment {
                    text: src[i..end].trim_end(),
                    offset: i,
                });
                i = end;
                start = i;
            }
            b'\n' => {
                flush(src, &mut events, start, i);
                events.push(Event::LineEnd);
                i += 1;
                start = i;
            }
            b';' => {
                flush(src, &mut events, start, i);
                i += 1;
                start = i;
            }
            b'{' => {
                let (head, offset) = trimmed(src, start, i);
                events.push(Event::Open { head, offset });
                i += 1;
                start = i;
            }
            b'}' => {
                flush(src, &mut events, start, i);
                events.push(Event::Close);
                i += 1;
                start = i;
            }
            _ => i += 1,
        }
    }
    flush(src, &mut events, start, bytes.len());
    if !matches!(events.last(), None | Some(Event::LineEnd)) {
        events.push(Event::LineEnd);
    }
    events
}

// ---------------------------------------------------------------------------------------------
// Statements: respaced from the grammar's parse
// ---------------------------------------------------------------------------------------------

/// What a formatted statement takes part in when a run of lines is aligned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Align {
    /// `param NAME = ...`: the `=` lines up with the neighbours'.
    Param,
    /// `param NAME -> ...`: a limit, not padded, which does not end a run of `param` lines.
    Limit,
    /// An element or junction of a bond graph: the name after the kind lines up.
    Element,
    /// Nothing.
    None,
}

/// A statement (or block header) in its canonical spacing.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Formatted<'a> {
    /// The statement as written (trimmed), kept to format a header again as one.
    source: &'a str,
    /// Its byte offset in the source.
    offset: usize,
    /// The canonical text.
    text: String,
    /// What it aligns with.
    align: Align,
    /// The length in bytes of the part that is padded when aligned (`param NAME`, the kind of
    /// an element); one space follows it in `text`.
    head: usize,
}

impl Formatted<'_> {
    /// The text with the head padded to `width` characters.
    fn padded(&self, width: usize) -> String {
        let (head, tail) = self.text.split_at(self.head);
        let pad = width.saturating_sub(head.chars().count());
        format!("{head}{}{tail}", " ".repeat(pad))
    }
}

/// A leaf of the parse of a statement: a word, a number, a string or a punctuation mark.
#[derive(Clone, Copy, Debug)]
struct Token<'a> {
    rule: Rule,
    parent: Option<Rule>,
    text: &'a str,
}

/// The leaves of `pair` in order. A dotted name is one leaf.
fn leaves<'a>(pair: Pair<'a, Rule>, parent: Option<Rule>, out: &mut Vec<Token<'a>>) {
    let rule = pair.as_rule();
    if rule == Rule::EOI {
        return;
    }
    let text = pair.as_str();
    let mut inner = pair.into_inner().peekable();
    if rule == Rule::dotted || inner.peek().is_none() {
        out.push(Token { rule, parent, text });
    } else {
        for p in inner {
            leaves(p, Some(rule), out);
        }
    }
}

/// The shape of the parse of `text` with `rule`: every pair's rule, nesting, and the text of
/// every leaf. Two texts with the same shape differ only in white space.
fn shape(rule: Rule, text: &str) -> Option<Vec<(Rule, usize, String)>> {
    fn walk(pair: Pair<'_, Rule>, depth: usize, out: &mut Vec<(Rule, usize, String)>) {
        let rule = pair.as_rule();
        let text = pair.as_str().to_string();
        let mut inner = pair.into_inner().peekable();
        if rule == Rule::dotted || inner.peek().is_none() {
            out.push((rule, depth, text));
        } else {
            out.push((rule, depth, String::new()));
            for p in inner {
                walk(p, depth + 1, out);
            }
        }
    }
    let pairs = BgParser::parse(rule, text).ok()?;
    let mut out = Vec::new();
    for p in pairs {
        walk(p, 0, &mut out);
    }
    Some(out)
}

/// Whether no space goes between the leaves `a` and `b`. Two unary minus signs keep a space
/// between them (`- -x`), which reads as two signs.
fn tight(a: &Token<'_>, b: &Token<'_>) -> bool {
    use Rule::*;
    if a.rule == neg && b.rule == neg {
        return false;
    }
    matches!(b.rule, comma | rparen)
        || a.rule == lparen
        || (b.rule == lparen && b.parent == Some(call))
        || matches!(a.rule, mul | div | pow | unit_mul | unit_div | neg)
        || matches!(b.rule, mul | div | pow | unit_mul | unit_div)
}

/// Collapses every run of white space outside strings to one space.
fn collapse_space(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut in_string = false;
    let mut space = false;
    for c in text.chars() {
        if !in_string && c.is_whitespace() {
            space = true;
            continue;
        }
        if space && !out.is_empty() {
            out.push(' ');
        }
        space = false;
        if c == '"' {
            in_string = !in_string;
        }
        out.push(c);
    }
    out
}

/// Formats one statement (`rule` is [`Rule::statement_input`]) or block header
/// ([`Rule::block_head_input`]) written `text` at `offset`.
fn format_statement(text: &str, offset: usize, rule: Rule) -> Formatted<'_> {
    let kept = |kept: String| Formatted {
        source: text,
        offset,
        text: kept,
        align: Align::None,
        head: 0,
    };
    let Ok(pairs) = BgParser::parse(rule, text) else {
        // The file parsed, so this does not happen; the text is then kept as written.
        return kept(text.to_string());
    };
    let mut tokens = Vec::new();
    let mut statement_rule = None;
    for p in pairs {
        if p.as_rule() != Rule::EOI {
            statement_rule = Some(p.as_rule());
        }
        leaves(p, None, &mut tokens);
    }
    let mut out = String::with_capacity(text.len());
    // The number of leaves in the padded head: `param NAME`, or the kind of an element.
    let (align, head_leaves) = match statement_rule {
        Some(Rule::param_stmt) if tokens.iter().any(|t| t.rule == Rule::arrow) => (Align::Limit, 0),
        Some(Rule::param_stmt) => (Align::Param, 2),
        Some(Rule::element_stmt | Rule::junction_stmt) => (Align::Element, 1),
        _ => (Align::None, 0),
    };
    let mut head = 0;
    for (k, token) in tokens.iter().enumerate() {
        if k > 0 && !tight(&tokens[k - 1], token) {
            out.push(' ');
        }
        out.push_str(token.text);
        if k + 1 == head_leaves {
            head = out.len();
        }
    }
    let align = match align {
        Align::Limit => Align::Limit,
        _ if head > 0 && out[head..].starts_with(' ') => align,
        _ => Align::None,
    };
    if shape(rule, &out) == shape(rule, text) {
        return Formatted {
            source: text,
            offset,
            text: out,
            align,
            head,
        };
    }
    // The respaced text would parse differently: keep the text, with its white space collapsed
    // when that is safe, else as written.
    let collapsed = collapse_space(text);
    if shape(rule, &collapsed) == shape(rule, text) {
        kept(collapsed)
    } else {
        kept(text.to_string())
    }
}

// ---------------------------------------------------------------------------------------------
// Layout: the lines of the output
// ---------------------------------------------------------------------------------------------

/// A line of the output.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Line<'a> {
    /// An empty line.
    Blank,
    /// A comment alone on its line, at a block depth.
    Comment { depth: usize, text: &'a str },
    /// Statements, a block header (`open`) or a `}` (`close`, no statements), with a trailing
    /// comment.
    Code {
        depth: usize,
        statements: Vec<Formatted<'a>>,
        open: bool,
        close: bool,
        comment: Option<&'a str>,
    },
}

impl Line<'_> {
    /// Whether this is a line of statements (not a block edge).
    fn is_plain(&self) -> bool {
        matches!(self, Line::Code { open: false, close: false, statements, .. } if !statements.is_empty())
    }
}

/// The lines of the output being built from the events of the source.
struct Layout<'a> {
    lines: Vec<Line<'a>>,
    /// The line being filled from the current line of the source.
    current: Option<Line<'a>>,
    /// The block depth (0 or 1: blocks do not nest).
    depth: usize,
}

impl<'a> Layout<'a> {
    fn build(events: &[Event<'a>]) -> Result<Vec<Line<'a>>, FormatError> {
        let mut layout = Layout {
            lines: Vec::new(),
            current: None,
            depth: 0,
        };
        // Whether the current line of the source has held anything.
        let mut empty = true;
        for event in events {
            match *event {
                Event::Statement { text, offset } => {
                    empty = false;
                    layout.statement(format_statement(text, offset, Rule::statement_input));
                }
                Event::Open { head, offset } => {
                    empty = false;
                    if head.is_empty() {
                        layout.open_after_header(offset)?;
                    } else {
                        layout.flush();
                        layout.open(format_statement(head, offset, Rule::block_head_input));
                    }
                }
                Event::Close => {
                    empty = false;
                    layout.flush();
                    layout.depth = layout.depth.saturating_sub(1);
                    layout.current = Some(Line::Code {
                        depth: layout.depth,
                        statements: Vec::new(),
                        open: false,
                        close: true,
                        comment: None,
                    });
                }
                Event::Comment { text, .. } => {
                    empty = false;
                    layout.comment(text);
                }
                Event::LineEnd => {
                    if empty {
                        layout.lines.push(Line::Blank);
                    }
                    layout.flush();
                    empty = true;
                }
            }
        }
        layout.flush();
        Ok(layout.lines)
    }

    fn flush(&mut self) {
        if let Some(line) = self.current.take() {
            self.lines.push(line);
        }
    }

    fn statement(&mut self, statement: Formatted<'a>) {
        if !matches!(&self.current, Some(l) if l.is_plain()) {
            self.flush();
            self.current = Some(Line::Code {
                depth: self.depth,
                statements: Vec::new(),
                open: false,
                close: false,
                comment: None,
            });
        }
        if let Some(Line::Code { statements, .. }) = &mut self.current {
            statements.push(statement);
        }
    }

    /// A block header with its `{`: statements before it on the line get a line of their own.
    fn open(&mut self, header: Formatted<'a>) {
        self.flush();
        self.current = Some(Line::Code {
            depth: self.depth,
            statements: vec![header],
            open: true,
            close: false,
            comment: None,
        });
        self.depth += 1;
    }

    /// A `{` with nothing before it on its line: the block of the last statement, a header
    /// written on a line before. That statement becomes the header line; comments and blank
    /// lines between it and the `{` move into the block.
    fn open_after_header(&mut self, brace: usize) -> Result<(), FormatError> {
        self.flush();
        let missing = FormatError::NotPreserved {
            span: Span::new(brace, brace + 1),
            what: "the block header",
        };
        let k = self
            .lines
            .iter()
            .rposition(Line::is_plain)
            .ok_or(missing.clone())?;
        let moved: Vec<Line<'a>> = self.lines.drain(k + 1..).collect();
        let Some(Line::Code {
            depth,
            statements,
            comment,
            ..
        }) = self.lines.last_mut()
        else {
            return Err(missing);
        };
        let depth = *depth;
        let header = statements.pop().ok_or(missing)?;
        let header = format_statement(header.source, header.offset, Rule::block_head_input);
        // The header's line keeps the comment that followed the header.
        let comment = comment.take();
        if statements.is_empty() {
            self.lines.pop();
        }
        self.lines.push(Line::Code {
            depth,
            statements: vec![header],
            open: true,
            close: false,
            comment,
        });
        self.depth = depth + 1;
        if moved.is_empty() {
            // A comment after the `{` joins the header's line if that has none.
            self.current = self.lines.pop();
        }
        for line in moved {
            self.lines.push(match line {
                Line::Comment { text, .. } => Line::Comment {
                    depth: self.depth,
                    text,
                },
                other => other,
            });
        }
        Ok(())
    }

    /// A comment: at the end of the current line if it has none, else on a line of its own.
    fn comment(&mut self, text: &'a str) {
        if let Some(Line::Code { comment, .. }) = &mut self.current {
            if comment.is_none() {
                *comment = Some(text);
                return;
            }
        }
        self.flush();
        self.lines.push(Line::Comment {
            depth: self.depth,
            text,
        });
    }
}

/// Drops the blank lines the layout does not keep: repeated ones, those at the start and end of
/// the file and those at the start and end of a block body.
fn drop_blank_lines(lines: Vec<Line<'_>>) -> Vec<Line<'_>> {
    let mut out: Vec<Line<'_>> = Vec::with_capacity(lines.len());
    for line in lines {
        let after_open_or_blank = match out.last() {
            None | Some(Line::Blank) => true,
            Some(Line::Code { open, .. }) => *open,
            Some(Line::Comment { .. }) => false,
        };
        match line {
            Line::Blank if after_open_or_blank => {}
            Line::Code { close: true, .. } => {
                if out.last() == Some(&Line::Blank) {
                    out.pop();
                }
                out.push(line);
            }
            other => out.push(other),
        }
    }
    if out.last() == Some(&Line::Blank) {
        out.pop();
    }
    out
}

/// Lays the lines out as text, aligning the runs of plain lines.
fn render(lines: Vec<Line<'_>>) -> String {
    let lines = drop_blank_lines(lines);
    // The code of each line (without its comment), with the alignments of its run.
    let mut code: Vec<String> = lines
        .iter()
        .map(|line| match line {
            Line::Blank => String::new(),
            Line::Comment { depth, text } => format!("{}{text}", INDENT.repeat(*depth)),
            Line::Code {
                depth,
                statements,
                open,
                close,
                ..
            } => {
                let mut text = INDENT.repeat(*depth);
                if *close {
                    text.push('}');
                }
                text.push_str(&join(statements, None));
                if *open {
                    text.push_str(" {");
                }
                text
            }
        })
        .collect();
    let mut i = 0;
    while i < lines.len() {
        if !lines[i].is_plain() {
            i += 1;
            continue;
        }
        let depth = depth_of(&lines[i]);
        let mut end = i;
        while end < lines.len() && lines[end].is_plain() && depth_of(&lines[end]) == depth {
            end += 1;
        }
        align_run(&lines[i..end], &mut code[i..end]);
        i = end;
    }
    // Comments: one column for each run of plain lines, two spaces after the code elsewhere.
    let mut out = String::new();
    let mut i = 0;
    while i < lines.len() {
        let mut end = i + 1;
        if lines[i].is_plain() {
            let depth = depth_of(&lines[i]);
            while end < lines.len() && lines[end].is_plain() && depth_of(&lines[end]) == depth {
                end += 1;
            }
        }
        let column = (i..end)
            .filter(|&k| comment_of(&lines[k]).is_some())
            .map(|k| code[k].chars().count())
            .max()
            .unwrap_or(0)
            + COMMENT_GAP;
        for k in i..end {
            out.push_str(&code[k]);
            if let Some(comment) = comment_of(&lines[k]) {
                let pad = column - code[k].chars().count();
                out.push_str(&" ".repeat(pad));
                out.push_str(comment);
            }
            out.push('\n');
        }
        i = end;
    }
    out
}

/// The statements of a line joined by ` ; `, the first padded to `width` if given.
fn join(statements: &[Formatted<'_>], width: Option<usize>) -> String {
    let mut text = String::new();
    for (k, s) in statements.iter().enumerate() {
        if k > 0 {
            text.push_str(" ; ");
        }
        match width {
            Some(w) if k == 0 => text.push_str(&s.padded(w)),
            _ => text.push_str(&s.text),
        }
    }
    text
}

fn depth_of(line: &Line<'_>) -> usize {
    match line {
        Line::Blank => 0,
        Line::Comment { depth, .. } | Line::Code { depth, .. } => *depth,
    }
}

fn comment_of<'a>(line: &Line<'a>) -> Option<&'a str> {
    match line {
        Line::Code { comment, .. } => *comment,
        _ => None,
    }
}

/// The alignment of a run of plain lines of one depth: within it, each stretch of lines whose
/// first statements align alike (`param` statements, limits among them, or bond-graph elements)
/// gets their heads padded to the widest head of the stretch; a limit (`param K -> inf`) keeps
/// its text.
fn align_run(lines: &[Line<'_>], code: &mut [String]) {
    let first = |line: &Line<'_>| match line {
        Line::Code { statements, .. } => statements.first().map_or(Align::None, |s| s.align),
        _ => Align::None,
    };
    // Limits belong to the stretch of the `param` lines around them.
    let group = |line: &Line<'_>| match first(line) {
        Align::Limit => Align::Param,
        other => other,
    };
    let mut i = 0;
    while i < lines.len() {
        let kind = group(&lines[i]);
        let mut end = i + 1;
        while end < lines.len() && group(&lines[end]) == kind {
            end += 1;
        }
        if kind != Align::None {
            let padded = |line: &&Line<'_>| first(line) == kind;
            let heads = |line: &Line<'_>| match line {
                Line::Code { statements, .. } => {
                    statements[0].text[..statements[0].head].chars().count()
                }
                _ => 0,
            };
            let width = lines[i..end]
                .iter()
                .filter(padded)
                .map(heads)
                .max()
                .unwrap_or(0);
            for k in i..end {
                if let Line::Code {
                    depth, statements, ..
                } = &lines[k]
                {
                    if padded(&&lines[k]) {
                        code[k] =
                            format!("{}{}", INDENT.repeat(*depth), join(statements, Some(width)));
                    }
                }
            }
        }
        i = end;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The examples and the well-formed test files of the repository, with their names.
    const SOURCES: &[(&str, &str)] = &[
        (
            "examples/brune_biquadratic.bg",
            include_str!("../../examples/brune_biquadratic.bg"),
        ),
        (
            "examples/butterworth_filter.bg",
            include_str!("../../examples/butterworth_filter.bg"),
        ),
        (
            "examples/submarine_actuator.bg",
            include_str!("../../examples/submarine_actuator.bg"),
        ),
        (
            "examples/suspension_strut.bg",
            include_str!("../../examples/suspension_strut.bg"),
        ),
        (
            "examples/fit_strut/strut.bg",
            include_str!("../../examples/fit_strut/strut.bg"),
        ),
        (
            "tests/data/ok/01_minimal.bg",
            include_str!("../../tests/data/ok/01_minimal.bg"),
        ),
        (
            "tests/data/ok/02_mass_spring_damper.bg",
            include_str!("../../tests/data/ok/02_mass_spring_damper.bg"),
        ),
        (
            "tests/data/ok/03_dc_motor.bg",
            include_str!("../../tests/data/ok/03_dc_motor.bg"),
        ),
        (
            "tests/data/ok/04_two_inertia_shaft.bg",
            include_str!("../../tests/data/ok/04_two_inertia_shaft.bg"),
        ),
        (
            "tests/data/ok/05_electrical_ladder.bg",
            include_str!("../../tests/data/ok/05_electrical_ladder.bg"),
        ),
        (
            "tests/data/ok/06_hydraulic.bg",
            include_str!("../../tests/data/ok/06_hydraulic.bg"),
        ),
        (
            "tests/data/ok/07_byte_order_mark.bg",
            include_str!("../../tests/data/ok/07_byte_order_mark.bg"),
        ),
        (
            "tests/data/ok/07_comments_and_layout.bg",
            include_str!("../../tests/data/ok/07_comments_and_layout.bg"),
        ),
    ];

    /// The examples: every `.bg` file in `examples/` and its subdirectories, read when the test
    /// runs (so that a new example is covered), with its name relative to the repository.
    fn examples() -> Vec<(String, String)> {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut dirs = vec![root.join("examples")];
        let mut found = Vec::new();
        while let Some(dir) = dirs.pop() {
            for entry in std::fs::read_dir(&dir).expect("examples/ is readable") {
                let path = entry.expect("a directory entry").path();
                if path.is_dir() {
                    dirs.push(path);
                } else if path.extension().is_some_and(|e| e == "bg") {
                    let relative = path.strip_prefix(root).unwrap().components();
                    let parts: Vec<_> = relative.map(|c| c.as_os_str().to_string_lossy()).collect();
                    let name = parts.join("/");
                    found.push((name, std::fs::read_to_string(&path).unwrap()));
                }
            }
        }
        found.sort();
        found
    }

    fn model_of(src: &str) -> String {
        let parsed = crate::lang::parse(src);
        assert!(
            !parsed.diagnostics.iter().any(Diagnostic::is_error),
            "{:?}",
            parsed.diagnostics
        );
        span_free(&parsed.model.expect("a cauer file"))
    }

    /// The comments of `src`, in order.
    fn comments(src: &str) -> Vec<&str> {
        scan(src)
            .into_iter()
            .filter_map(|e| match e {
                Event::Comment { text, .. } => Some(text),
                _ => None,
            })
            .collect()
    }

    /// Checks the properties of a formatting of `src`: idempotent, the same model, every
    /// comment kept in order, no trailing white space, one final newline.
    fn check_properties(name: &str, src: &str) -> String {
        let once = format_source(src).unwrap_or_else(|e| panic!("{name}: {e}"));
        let twice = format_source(&once).unwrap_or_else(|e| panic!("{name} again: {e}"));
        assert_eq!(once, twice, "{name}: formatting is not idempotent");
        assert_eq!(model_of(&once), model_of(src), "{name}: the model changed");
        let mut rest = once.as_str();
        for c in comments(src) {
            let at = rest
                .find(c)
                .unwrap_or_else(|| panic!("{name}: lost comment {c:?}"));
            rest = &rest[at + c.len()..];
        }
        assert!(once.ends_with('\n') && !once.ends_with("\n\n"), "{name}");
        for line in once.lines() {
            assert_eq!(line, line.trim_end(), "{name}: trailing white space");
        }
        once
    }

    #[test]
    fn every_source_formats_with_its_properties() {
        for (name, src) in SOURCES {
            check_properties(name, src);
        }
    }

    #[test]
    fn the_examples_are_formatted() {
        let examples = examples();
        assert!(examples.len() >= 5, "{examples:?}");
        for (name, src) in &examples {
            let formatted = format_source(src).unwrap_or_else(|e| panic!("{name}: {e}"));
            if &formatted != src {
                panic!(
                    "{name} is not formatted (run `cauer fmt {name}`):\n{}",
                    short_diff(src, &formatted, name, 10).unwrap()
                );
            }
        }
        // The list of the property tests holds every example.
        for (name, _) in &examples {
            assert!(
                SOURCES.iter().any(|(n, _)| n == name),
                "add {name} to SOURCES"
            );
        }
    }

    #[test]
    fn the_span_free_rendering_tells_models_apart() {
        let a = model_of("cauer 1\nparam a = (x + y)*z\n");
        assert_eq!(a, model_of("cauer 1\n\n  param   a=( x+y )  * z   # c\n"));
        assert_ne!(a, model_of("cauer 1\nparam a = x + y*z\n"));
        assert_ne!(a, model_of("cauer 1\nparam a = (x + y)*w\n"));
        assert!(!a.contains("start:"), "{a}");
        assert_ne!(
            model_of("cauer 1\nmodel m \"a\"\n"),
            model_of("cauer 1\nmodel m \"b\"\n")
        );
        assert_eq!(span_free(&Span::new(3, 10)), "Span");
        assert_eq!(span_free(&"Span { x }"), "\"Span { x }\"");
    }

    #[test]
    fn statements_are_spaced_by_the_grammar() {
        let cases = [
            ("param a=-b^-2*c/ d", "param a = -b^-2*c/d"),
            ("param a = 2 - -x", "param a = 2 - -x"),
            ("param a = --x*-(-y)", "param a = - -x*-(-y)"),
            ("param a = f (x,y , z = 3)", "param a = f(x, y, z = 3)"),
            ("param a = ( ( x ) )", "param a = ((x))"),
            ("param a = 2 rad / ( N * m )", "param a = 2 rad/(N*m)"),
            ("param a = 1 m ^ -2", "param a = 1 m^-2"),
            ("param a = 3 1/s", "param a = 3 1/s"),
            ("param K->inf", "param K -> inf"),
            ("param k = stern . stiffness", "param k = stern . stiffness"),
            ("model m   \"a  ;  b\"", "model m \"a  ;  b\""),
            (
                "reduce Za to  order 2 method  balanced stable_part=true as Zr",
                "reduce Za to order 2 method balanced stable_part = true as Zr",
            ),
            (
                "synthesize Za in g such that flow(w)/effort( T )=natural * f(n=2)",
                "synthesize Za in g such that flow(w)/effort(T) = natural*f(n = 2)",
            ),
            (
                "plot bode Z  X from 1e-2 to 1E3",
                "plot bode Z X from 1e-2 to 1E3",
            ),
            ("series -s+1", "series -s + 1"),
            (
                "fit a from \"x y.csv\"  tol 0.02 passive",
                "fit a from \"x y.csv\" tol 0.02 passive",
            ),
        ];
        for (text, want) in cases {
            let got = format_statement(text, 0, Rule::statement_input);
            // A dotted name with spaces around its dot does not parse: kept collapsed.
            assert_eq!(got.text, want, "{text}");
        }
    }

    #[test]
    fn blocks_are_laid_out_one_way() {
        let src = "cauer 1\nchain c { series 1 ; shunt 2 } param x = 1\n\
                   chain d domain rotational # the header\n\n# between\n{ # after\n\n\n  series 3\n\n}  # end\n";
        let want = "cauer 1\nchain c {\n  series 1 ; shunt 2\n}\nparam x = 1\n\
                    chain d domain rotational {  # the header\n  # between\n  # after\n\n  series 3\n}  # end\n";
        assert_eq!(format_source(src).unwrap(), want);
        // A `{` on the line after its header, with a comment after it.
        let src = "cauer 1\nchain d\n{ # after\nseries 3\n}\n";
        let want = "cauer 1\nchain d {  # after\n  series 3\n}\n";
        assert_eq!(format_source(src).unwrap(), want);
        // A header after another statement, its `{` on the next line.
        let src = "cauer 1\nparam x = 1 ; chain d # h\n{\nseries 3 }\n";
        let want = "cauer 1\nparam x = 1\nchain d {  # h\n  series 3\n}\n";
        assert_eq!(format_source(src).unwrap(), want);
    }

    #[test]
    fn runs_are_aligned() {
        let src = "cauer 1\nparam a = 1 # one\nparam long_name -> inf   # two\nparam bb = 2\n\
                   plant p = hydro.control_surface(rho = 1)  # three\n\n\
                   bondgraph g domain translational {\n Se F # force\n 1 v\n I m = 2\n MTF t = 3 # modulated\n \
                   bond F -> v ; bond v -> m  # bonds\n}\n";
        let want = "cauer 1\n\
                    param a  = 1                              # one\n\
                    param long_name -> inf                    # two\n\
                    param bb = 2\n\
                    plant p = hydro.control_surface(rho = 1)  # three\n\n\
                    bondgraph g domain translational {\n  Se  F                      # force\n  1   v\n  \
                    I   m = 2\n  MTF t = 3                  # modulated\n  bond F -> v ; bond v -> m  # bonds\n}\n";
        assert_eq!(format_source(src).unwrap(), want);
    }

    #[test]
    fn syntax_errors_are_returned_not_formatted() {
        let src = "cauer 1\nparam a = 2 *\nparam b = (\n";
        let Err(FormatError::Syntax(errors)) = format_source(src) else {
            panic!("formatted a file with errors");
        };
        assert_eq!(errors.len(), 2);
        let rendered = FormatError::Syntax(errors).render("m.bg", src);
        assert!(rendered.contains("m.bg:2:"), "{rendered}");
        assert!(matches!(
            format_source("key: value\n"),
            Err(FormatError::Syntax(e)) if !e.is_empty()
        ));
        assert!(matches!(format_source(""), Err(FormatError::Syntax(e)) if !e.is_empty()));
        // The checker's errors (an unknown name) need no syntax: the file is formatted.
        assert_eq!(
            format_source("cauer 1\nparam a =b\n").unwrap(),
            "cauer 1\nparam a = b\n"
        );
    }

    #[test]
    fn a_defect_of_the_formatter_is_located() {
        let src = "cauer 1\n\n\n\n\n\n\n\n\nparam a = 1  # c\n";
        let e = FormatError::NotPreserved {
            span: Span::new(29, 32),
            what: "a comment",
        };
        let rendered = e.render("m.bg", src);
        assert!(
            rendered.starts_with(
                "error: the formatted text would not keep a comment\n  --> m.bg:10:14\n"
            ),
            "{rendered}"
        );
        assert!(
            rendered.ends_with("\n   = hint: the file is left as it is; please report this as a defect of `cauer fmt`\n"),
            "{rendered}"
        );
    }

    #[test]
    fn line_ends_and_byte_order_marks_are_dropped() {
        let src = "\u{feff}cauer 1\r\nparam a = 1  \t# c\t\r\n\r\n\r\n";
        assert_eq!(format_source(src).unwrap(), "cauer 1\nparam a = 1  # c\n");
        assert_eq!(format_source("cauer 1").unwrap(), "cauer 1\n");
    }

    #[test]
    fn the_short_diff_shows_the_first_differing_lines() {
        assert_eq!(short_diff("a\n", "a\n", "f", 3), None);
        let d = short_diff("a\nb\nc\nd\ne\n", "a\nb\nc\nD\ne\n", "f.bg", 3).unwrap();
        assert_eq!(
            d,
            "--- f.bg\n+++ f.bg (formatted)\n@@ -2,4 +2,4 @@\n b\n c\n-d\n+D\n e\n"
        );
        let d = short_diff("x\r\n", "x\n", "f", 3).unwrap();
        assert!(d.contains("@@ -1,1 +1,1 @@\n-x\\r\n+x\n"), "{d}");
        let d = short_diff("1\n2\n3\n4\n", "", "f", 2).unwrap();
        assert!(
            d.ends_with("@@ -1,4 +0,0 @@\n-1\n-2\n... and 2 more changed line(s)\n"),
            "{d}"
        );
        // Only the first hunk is shown; a later change is counted.
        let before = "a\nb\nc\nd\ne\nf\ng\nh\ni\nj\n";
        let after = "a\nB\nc\nd\ne\nf\ng\nh\nI\nj\n";
        let d = short_diff(before, after, "f", 5).unwrap();
        assert!(
            d.ends_with("@@ -1,4 +1,4 @@\n a\n-b\n+B\n c\n d\n... and 2 more changed line(s)\n"),
            "{d}"
        );
        // An added line.
        let d = short_diff("a\nc\n", "a\nb\nc\n", "f", 5).unwrap();
        assert!(d.ends_with("@@ -1,2 +1,3 @@\n a\n+b\n c\n"), "{d}");
    }

    /// A whitespace variant: each run of spaces or tabs inside a line chosen from `choices`,
    /// spaces added after punctuation, lines indented, `\r\n` line ends, trailing white space.
    fn respace(src: &str, choices: &[u8]) -> String {
        let mut k = 0;
        let mut next = || {
            let c = choices.get(k % choices.len().max(1)).copied().unwrap_or(0);
            k += 1;
            c
        };
        // A byte-order mark stays first.
        let (mut out, src) = match src.strip_prefix('\u{feff}') {
            Some(rest) => ("\u{feff}".to_string(), rest),
            None => (String::new(), src),
        };
        for line in src.lines() {
            let mut in_string = false;
            let mut in_comment = false;
            let indent = ["", " ", "\t", "    "][usize::from(next() % 4)];
            out.push_str(indent);
            let mut chars = line.trim_start().chars().peekable();
            while let Some(c) = chars.next() {
                if in_comment {
                    out.push(c);
                    continue;
                }
                match c {
                    '"' => {
                        in_string = !in_string;
                        out.push(c);
                    }
                    '#' if !in_string => {
                        in_comment = true;
                        out.push(c);
                    }
                    ' ' | '\t' if !in_string => {
                        while matches!(chars.peek(), Some(' ' | '\t')) {
                            chars.next();
                        }
                        out.push_str([" ", "  ", "\t", " \t "][usize::from(next() % 4)]);
                    }
                    '*' | '/' | '^' | '+' | '=' | ',' | '(' | ')' | ';' | '{' | '}'
                        if !in_string =>
                    {
                        out.push(c);
                        if next() % 3 == 0 {
                            out.push(' ');
                        }
                    }
                    _ => out.push(c),
                }
            }
            out.push_str(["", " ", "\t", ""][usize::from(next() % 4)]);
            out.push_str(if next() % 5 == 0 { "\r\n" } else { "\n" });
        }
        out
    }

    /// A structural variant: blank lines added, lines without comments or braces joined with
    /// `;`, characters deleted.
    fn restructure(src: &str, choices: &[u8], delete: bool) -> String {
        let mut k = 0;
        let mut next = || {
            let c = choices.get(k % choices.len().max(1)).copied().unwrap_or(0);
            k += 1;
            c
        };
        let lines: Vec<&str> = src.lines().collect();
        let mut out = String::new();
        for (i, line) in lines.iter().enumerate() {
            let mut line = line.to_string();
            if delete && next() % 7 == 0 && !line.is_empty() {
                let at = usize::from(next()) % line.len();
                if line.is_char_boundary(at) && line.is_char_boundary(at + 1) {
                    line.remove(at);
                }
            }
            out.push_str(&line);
            let plain = |l: &str| !l.trim().is_empty() && !l.contains(['#', '{', '}', '"']);
            let join =
                next() % 4 == 0 && plain(&line) && lines.get(i + 1).is_some_and(|l| plain(l));
            if join {
                out.push_str(" ; ");
            } else {
                out.push('\n');
                for _ in 0..next() % 3 / 2 {
                    out.push_str("\n  \n");
                }
            }
        }
        out
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// White space is not part of the layout: every respacing of a file formats to the same
        /// text as the file.
        #[test]
        fn respacing_does_not_change_the_layout(
            which in 0..SOURCES.len(),
            choices in proptest::collection::vec(any::<u8>(), 1..64),
        ) {
            let (name, src) = SOURCES[which];
            let variant = respace(src, &choices);
            let want = format_source(src).unwrap();
            let got = check_properties(name, &variant);
            prop_assert_eq!(got, want);
        }

        /// Blank lines and joined lines change the layout, but the properties hold.
        #[test]
        fn restructured_files_keep_their_properties(
            which in 0..SOURCES.len(),
            choices in proptest::collection::vec(any::<u8>(), 1..64),
        ) {
            let (name, src) = SOURCES[which];
            let variant = restructure(src, &choices, false);
            check_properties(name, &variant);
        }

        /// Damaged files are either refused with their errors or formatted with the
        /// properties; nothing panics.
        #[test]
        fn damaged_files_are_refused_or_formatted(
            which in 0..SOURCES.len(),
            choices in proptest::collection::vec(any::<u8>(), 1..64),
        ) {
            let (name, src) = SOURCES[which];
            let variant = restructure(&respace(src, &choices), &choices, true);
            match format_source(&variant) {
                Ok(_) => {
                    check_properties(name, &variant);
                }
                Err(FormatError::Syntax(errors)) => prop_assert!(!errors.is_empty()),
                Err(e) => prop_assert!(false, "{}: {}", name, e),
            }
        }

        /// Arbitrary text never panics the formatter.
        #[test]
        fn arbitrary_text_does_not_panic(text in "[ -~\\t\\n{};#\"]{0,200}") {
            let _ = format_source(&text);
        }
    }
}
