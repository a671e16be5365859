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

mod diff;
pub use diff::short_diff;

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
mod tests;
