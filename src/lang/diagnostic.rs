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
///
/// Codes are stable: `E0xx` are errors, `W0xx` warnings. E001-E009 are syntax and structure,
/// E010-E013 the header, E020-E031 names, E040-E049 bond graphs and chains, E050-E054 units.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DiagnosticKind {
    /// The text does not follow the grammar.
    Syntax {
        /// What the grammar would have accepted here, in words (`an expression`, `` `)` ``).
        expected: Vec<String>,
        /// What was found instead, in words (`` `*` ``, `end of input`).
        found: String,
    },
    /// An expression nests deeper than the parser accepts.
    TooDeep {
        /// The deepest nesting accepted.
        limit: usize,
    },
    /// An expression whose syntax tree would be deeper than the parser accepts (a long chain of
    /// operators such as `1+1+...+1`).
    TooLong {
        /// The deepest tree accepted, in operator nodes.
        limit: usize,
    },
    /// A bond between nodes of different energy domains, neither a transducer.
    DomainMismatch {
        /// The node power leaves.
        from: String,
        /// Its domain.
        from_domain: super::ast::Domain,
        /// The node power enters.
        to: String,
        /// Its domain.
        to_domain: super::ast::Domain,
    },
    /// A `"` without its closing quote on the same line.
    UnterminatedString,
    /// A block opened with `{` and never closed.
    UnclosedBlock {
        /// The block's keyword and name, such as `bondgraph surface`.
        block: String,
    },
    /// A `}` that closes nothing.
    UnmatchedBrace,
    /// A `{` inside a block: blocks do not nest.
    NestedBlock,
    /// A statement starting with a word that is no statement keyword.
    UnknownStatement {
        /// The word.
        word: String,
        /// The closest keyword, if one is close.
        suggestion: Option<String>,
    },
    /// A statement in the wrong place, such as a `bond` outside a `bondgraph` block.
    MisplacedStatement {
        /// The statement's keyword.
        statement: String,
        /// Where it belongs, such as `inside a bondgraph block`.
        belongs: String,
    },
    /// The file does not start with the `cauer 1` header.
    MissingHeader,
    /// The header names a version this cauer does not read.
    UnsupportedVersion {
        /// The version written.
        found: String,
    },
    /// A `cauer` header after the first statement.
    MisplacedHeader,
    /// A second `model` declaration.
    DuplicateModel,
    /// A name used but never declared.
    UnknownName {
        /// The name.
        name: String,
        /// What it should have been, such as `parameter` or `element or junction`.
        what: String,
        /// The closest declared name, if one is close.
        suggestion: Option<String>,
    },
    /// A name declared twice in the same scope.
    DuplicateName {
        /// The name.
        name: String,
        /// The first declaration.
        first: Span,
    },
    /// A step naming something that is not in the model.
    UnknownItem {
        /// The name.
        name: String,
        /// What the step needs, such as `bond graph or chain`.
        expected: String,
    },
    /// A `plant` naming no built-in plant.
    UnknownBuiltin {
        /// The dotted name written.
        name: String,
    },
    /// A call argument the callee does not take.
    UnknownArgument {
        /// The callee.
        function: String,
        /// The argument.
        argument: String,
    },
    /// A required argument left out.
    MissingArgument {
        /// The callee.
        function: String,
        /// The argument.
        argument: String,
    },
    /// A word that is not one of the options of a statement (`method`, `form`, `plot` kinds).
    UnknownOption {
        /// What the option chooses, such as `reduction method`.
        what: String,
        /// The word written.
        found: String,
        /// The words accepted.
        expected: Vec<String>,
    },
    /// An option of `plot` that does not apply or whose value is out of range.
    BadPlotOption {
        /// The option's word (`from`).
        option: String,
        /// Why.
        reason: String,
    },
    /// A domain name that is not translational, rotational, electrical or hydraulic.
    UnknownDomain {
        /// The word written.
        found: String,
    },
    /// Parameters defined in terms of each other.
    CyclicParameter {
        /// The names around the cycle, first repeated last.
        cycle: Vec<String>,
    },
    /// A declaration using a reserved name (`s`, `inf`).
    ReservedName {
        /// The name.
        name: String,
    },
    /// A name that exists but is the wrong kind of thing here.
    WrongItemKind {
        /// The name.
        name: String,
        /// What was needed.
        expected: String,
        /// What it is.
        found: String,
    },
    /// A value that is missing where the element needs one (`R Rb` with no `= ...`).
    MissingValue {
        /// The element's name.
        element: String,
        /// Its kind keyword.
        kind: String,
    },
    /// A bond naming an element or junction that does not exist.
    DanglingBond {
        /// The missing name.
        name: String,
        /// The closest node name, if one is close.
        suggestion: Option<String>,
    },
    /// An element or junction that no bond touches.
    UnbondedElement {
        /// The name.
        name: String,
    },
    /// A bond marked as a port twice.
    PortUsedTwice {
        /// The bond's name.
        bond: String,
        /// The first port statement naming it.
        first: Span,
    },
    /// A junction with a single bond, which does nothing.
    SingleBondJunction {
        /// The junction's name.
        name: String,
    },
    /// A TF, GY, MTF or MGY without exactly two bonds.
    TwoPortBondCount {
        /// The element's name.
        name: String,
        /// Its kind keyword.
        kind: String,
        /// The number of bonds it has.
        count: usize,
    },
    /// A one-port element (source, R, C, I, unknown) with more than one bond.
    OnePortBondCount {
        /// The element's name.
        name: String,
        /// Its kind keyword.
        kind: String,
        /// The number of bonds it has.
        count: usize,
    },
    /// A bond from a node to itself.
    SelfBond {
        /// The node's name.
        name: String,
    },
    /// A two-port element whose two bonds both point in, or both out (a warning: the usual
    /// convention has power pass through).
    TwoPortDirection {
        /// The element's name.
        name: String,
    },
    /// Chains that contain each other.
    CyclicChain {
        /// The chains around the cycle, first repeated last.
        cycle: Vec<String>,
    },
    /// A unit symbol cauer does not know.
    UnknownUnit {
        /// The symbol.
        symbol: String,
    },
    /// A value whose dimension is not the one its place requires.
    DimensionMismatch {
        /// What the value is, such as `the resistance of Rs`.
        what: String,
        /// The dimension required, in base units.
        expected: String,
        /// The dimension found, in base units.
        found: String,
    },
    /// A sum or difference of terms with different dimensions.
    IncompatibleTerms {
        /// The dimension of the left term.
        left: String,
        /// The dimension of the right term.
        right: String,
    },
    /// A unit exponent or an integer too large.
    NumberTooLarge {
        /// The text written.
        text: String,
    },
    /// A power whose unit exponents leave the range [`crate::lang::units::MAX_UNIT_EXPONENT`].
    UnitExponentTooLarge {
        /// The largest exponent accepted.
        limit: i32,
    },
    /// An option given twice, or two options that exclude each other (`order` and `tol`).
    ConflictingOption {
        /// The option written second.
        option: String,
        /// The option it conflicts with (itself when repeated).
        with: String,
        /// Where that one is.
        first: Span,
    },
    /// An option or operand whose value is out of its range (a zero order, a negative
    /// tolerance, an empty file name).
    InvalidValue {
        /// What the value is, such as `the fit tolerance`.
        what: String,
        /// The value as written.
        found: String,
        /// What it must be, such as `a positive number below 1`.
        expected: String,
    },
}

impl DiagnosticKind {
    /// The stable code of this kind, such as `E001`.
    pub fn code(&self) -> &'static str {
        use DiagnosticKind::*;
        match self {
            Syntax { .. } => "E001",
            TooDeep { .. } => "E002",
            TooLong { .. } => "E009",
            UnterminatedString => "E003",
            UnclosedBlock { .. } => "E004",
            UnmatchedBrace => "E005",
            NestedBlock => "E006",
            UnknownStatement { .. } => "E007",
            MisplacedStatement { .. } => "E008",
            MissingHeader => "E010",
            UnsupportedVersion { .. } => "E011",
            MisplacedHeader => "E012",
            DuplicateModel => "E013",
            UnknownName { .. } => "E020",
            DuplicateName { .. } => "E021",
            UnknownItem { .. } => "E022",
            UnknownBuiltin { .. } => "E023",
            UnknownArgument { .. } => "E024",
            MissingArgument { .. } => "E025",
            UnknownOption { .. } => "E026",
            BadPlotOption { .. } => "E032",
            UnknownDomain { .. } => "E027",
            CyclicParameter { .. } => "E028",
            ReservedName { .. } => "E029",
            WrongItemKind { .. } => "E030",
            MissingValue { .. } => "E031",
            DanglingBond { .. } => "E040",
            UnbondedElement { .. } => "E041",
            PortUsedTwice { .. } => "E042",
            SingleBondJunction { .. } => "E043",
            TwoPortBondCount { .. } => "E044",
            OnePortBondCount { .. } => "E045",
            SelfBond { .. } => "E046",
            TwoPortDirection { .. } => "W047",
            CyclicChain { .. } => "E048",
            DomainMismatch { .. } => "E049",
            UnknownUnit { .. } => "E050",
            DimensionMismatch { .. } => "E051",
            IncompatibleTerms { .. } => "E052",
            NumberTooLarge { .. } => "E053",
            UnitExponentTooLarge { .. } => "E054",
            ConflictingOption { .. } => "E055",
            InvalidValue { .. } => "E056",
        }
    }

    /// The severity of this kind.
    pub fn severity(&self) -> Severity {
        match self {
            DiagnosticKind::TwoPortDirection { .. } => Severity::Warning,
            _ => Severity::Error,
        }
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

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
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

    /// Records `name` as the "did you mean" of an unknown name or a dangling bond, with the hint
    /// that says it (other kinds are left as they are).
    pub fn set_suggestion(&mut self, name: String) {
        match &mut self.kind {
            DiagnosticKind::UnknownName { suggestion, .. }
            | DiagnosticKind::DanglingBond { suggestion, .. } => {
                self.hint = Some(format!("did you mean `{name}`?"));
                *suggestion = Some(name);
            }
            _ => {}
        }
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
        use DiagnosticKind::*;
        match &self.kind {
            Syntax { expected, found } => {
                format!("expected {}, found {}", one_of(expected), found)
            }
            TooDeep { limit } => format!("expression nests deeper than {limit} levels"),
            TooLong { limit } => format!("expression chains more than {limit} operators"),
            DomainMismatch {
                from,
                from_domain,
                to,
                to_domain,
            } => format!(
                "a bond joins `{from}` ({}) to `{to}` ({})",
                from_domain.keyword(),
                to_domain.keyword()
            ),
            UnterminatedString => "unterminated string".into(),
            UnclosedBlock { block } => format!("block `{block}` is never closed"),
            UnmatchedBrace => "`}` closes no block".into(),
            NestedBlock => "blocks do not nest".into(),
            UnknownStatement { word, .. } => format!("unknown statement `{word}`"),
            MisplacedStatement { statement, belongs } => {
                format!("`{statement}` belongs {belongs}")
            }
            MissingHeader => "missing `cauer 1` header".into(),
            UnsupportedVersion { found } => {
                format!("unsupported language version `{found}`")
            }
            MisplacedHeader => "the `cauer` header must be the first statement".into(),
            DuplicateModel => "the model is declared twice".into(),
            UnknownName { name, what, .. } => format!("unknown {what} `{name}`"),
            DuplicateName { name, .. } => format!("`{name}` is declared twice"),
            UnknownItem { name, expected } => {
                format!("`{name}` is not a {expected} of this model")
            }
            UnknownBuiltin { name } => format!("unknown built-in plant `{name}`"),
            UnknownArgument { function, argument } => {
                format!("`{function}` takes no argument `{argument}`")
            }
            MissingArgument { function, argument } => {
                format!("`{function}` needs the argument `{argument}`")
            }
            UnknownOption { what, found, .. } => format!("unknown {what} `{found}`"),
            BadPlotOption { option, reason } => format!("plot option `{option}`: {reason}"),
            UnknownDomain { found } => format!("unknown energy domain `{found}`"),
            CyclicParameter { cycle } => {
                format!("parameters defined in a circle: {}", cycle.join(" -> "))
            }
            ReservedName { name } => format!("`{name}` is reserved and cannot be declared"),
            WrongItemKind {
                name,
                expected,
                found,
            } => format!("`{name}` is {found}, not {expected}"),
            MissingValue { element, kind } => {
                format!("`{kind}` element `{element}` needs a value")
            }
            DanglingBond { name, .. } => {
                format!("bond names `{name}`, which is no element or junction")
            }
            UnbondedElement { name } => format!("`{name}` has no bond"),
            PortUsedTwice { bond, .. } => format!("bond `{bond}` is used as a port twice"),
            SingleBondJunction { name } => format!("junction `{name}` has a single bond"),
            TwoPortBondCount { name, kind, count } => {
                format!(
                    "`{kind}` element `{name}` has {count} bond{}, not 2",
                    plural(*count)
                )
            }
            OnePortBondCount { name, kind, count } => {
                format!("`{kind}` element `{name}` has {count} bonds, not 1")
            }
            SelfBond { name } => format!("bond from `{name}` to itself"),
            TwoPortDirection { name } => {
                format!("power does not pass through `{name}`: its bonds point the same way")
            }
            CyclicChain { cycle } => {
                format!("chains contain each other: {}", cycle.join(" -> "))
            }
            UnknownUnit { symbol } => format!("unknown unit `{symbol}`"),
            DimensionMismatch {
                what,
                expected,
                found,
            } => format!("{what} should have dimension {expected}, not {found}"),
            IncompatibleTerms { left, right } => {
                format!("cannot add terms of dimensions {left} and {right}")
            }
            NumberTooLarge { text } => format!("number `{text}` is too large"),
            UnitExponentTooLarge { limit } => {
                format!("the unit of this power has an exponent beyond {limit}")
            }
            ConflictingOption { option, with, .. } if option == with => {
                format!("option `{option}` is given twice")
            }
            ConflictingOption { option, with, .. } => {
                format!("options `{with}` and `{option}` exclude each other")
            }
            InvalidValue {
                what,
                found,
                expected,
            } => format!("{what} must be {expected}, not `{found}`"),
        }
    }

    /// The short label printed under the underlined source.
    pub fn label(&self) -> String {
        use DiagnosticKind::*;
        match &self.kind {
            Syntax { expected, .. } => format!("expected {}", one_of(expected)),
            TooDeep { .. } => "too deeply nested".into(),
            TooLong { .. } => "one operator too many".into(),
            DomainMismatch { .. } => "different energy domains".into(),
            UnterminatedString => "this string has no closing `\"`".into(),
            UnclosedBlock { .. } => "opened here".into(),
            UnmatchedBrace => "no block to close".into(),
            NestedBlock => "a block cannot open here".into(),
            UnknownStatement { .. } => "not a statement keyword".into(),
            MisplacedStatement { .. } => "not allowed here".into(),
            MissingHeader => "expected `cauer 1` before this".into(),
            UnsupportedVersion { .. } => "this version".into(),
            MisplacedHeader => "header after other statements".into(),
            DuplicateModel => "second declaration".into(),
            UnknownName { .. } => "not declared".into(),
            DuplicateName { .. } => "declared again here".into(),
            UnknownItem { .. } => "not found".into(),
            UnknownBuiltin { .. } => "no such built-in".into(),
            UnknownArgument { .. } => "unexpected argument".into(),
            MissingArgument { .. } => "in this call".into(),
            UnknownOption { .. } => "not an option here".into(),
            BadPlotOption { .. } => "not valid here".into(),
            UnknownDomain { .. } => "no such domain".into(),
            CyclicParameter { .. } => "depends on itself".into(),
            ReservedName { .. } => "reserved name".into(),
            WrongItemKind { .. } => "wrong kind of item".into(),
            MissingValue { .. } => "no value".into(),
            DanglingBond { .. } => "no such element or junction".into(),
            UnbondedElement { .. } => "not connected".into(),
            PortUsedTwice { .. } => "second port on this bond".into(),
            SingleBondJunction { .. } => "one bond only".into(),
            TwoPortBondCount { .. } | OnePortBondCount { .. } => "wrong number of bonds".into(),
            SelfBond { .. } => "both ends are the same".into(),
            TwoPortDirection { .. } => "power does not pass through".into(),
            CyclicChain { .. } => "contains itself".into(),
            UnknownUnit { .. } => "unknown unit".into(),
            DimensionMismatch { found, .. } => format!("this is {found}"),
            IncompatibleTerms { .. } => "mixed dimensions".into(),
            NumberTooLarge { .. } => "too large".into(),
            UnitExponentTooLarge { .. } => "unit exponent too large".into(),
            ConflictingOption { .. } => "conflicting option".into(),
            InvalidValue { .. } => "out of range".into(),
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
    /// A span reaching past its first line is underlined to the end of that line. A diagnostic
    /// that refers to an earlier place (a duplicate's first declaration) adds a `= note:` line
    /// with its location. The result ends with a newline.
    pub fn render(&self, file_name: &str, source: &str) -> String {
        self.render_with(file_name, source, &LineIndex::new(source))
    }

    /// [`Diagnostic::render`] with a [`LineIndex`] of `source` built once for many diagnostics
    /// (each then costs time proportional to its own output, not to the file).
    pub fn render_with(&self, file_name: &str, source: &str, lines: &LineIndex) -> String {
        let mut out = render_at_with(
            &Snippet {
                severity: self.severity(),
                code: self.code(),
                message: &self.message(),
                label: &self.label(),
                span: self.span,
                hint: None,
            },
            file_name,
            source,
            lines,
        );
        let pad = " ".repeat(lines.line_col(source, self.span.start).0.to_string().len());
        if let Some(first) = self.related() {
            let (l, c) = lines.line_col(source, first.start);
            out.push_str(&format!("{pad} = note: first at {file_name}:{l}:{c}\n"));
        }
        if let Some(hint) = &self.hint {
            out.push_str(&format!("{pad} = hint: {hint}\n"));
        }
        out
    }

    /// The earlier declaration or use this diagnostic refers to, if any (a duplicate name's
    /// first declaration, a port's first use of a bond).
    pub fn related(&self) -> Option<Span> {
        match &self.kind {
            DiagnosticKind::DuplicateName { first, .. }
            | DiagnosticKind::PortUsedTwice { first, .. }
            | DiagnosticKind::ConflictingOption { first, .. } => Some(*first),
            _ => None,
        }
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message())
    }
}

impl std::error::Error for Diagnostic {}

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
    let number = line.to_string();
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
    let mut out = format!("{header}\n");
    out.push_str(&format!("{pad}--> {file_name}:{line}:{col}\n"));
    out.push_str(&format!("{pad} |\n"));
    out.push_str(&format!("{number} | {text}\n"));
    let carets = "^".repeat(width);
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
        let index = LineIndex::new(source);
        for offset in 0..=12 {
            assert_eq!(
                index.line_col(source, offset),
                line_col(source, offset),
                "{offset}"
            );
        }
        assert_eq!(index.line_bounds(source, 4), (3, source.len()));
        assert_eq!(index.line_bounds(source, 1), (0, 2));
        // Columns across the blocks of the character counts, with multi-byte characters.
        let long = format!("x\n{}", "aμ".repeat(500));
        let index = LineIndex::new(&long);
        for offset in (0..long.len()).filter(|o| long.is_char_boundary(*o)) {
            assert_eq!(
                index.line_col(&long, offset),
                line_col(&long, offset),
                "{offset}"
            );
        }
    }

    #[test]
    fn alternatives_read_as_a_sentence() {
        let list = |v: &[&str]| one_of(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert_eq!(list(&["a"]), "a");
        assert_eq!(list(&["a", "b"]), "a or b");
        assert_eq!(list(&["a", "b", "c"]), "a, b or c");
    }
}

/// The Levenshtein distance between `a` and `b` when it is at most `limit`, else `None`,
/// counted in characters. Only the band `|i - j| <= limit` of the table is filled (a path that
/// leaves it costs more than `limit`), so the cost is `O(len * limit)`: two 100,000-character
/// names compare in a millisecond.
#[cfg(test)]
fn edit_distance_within(a: &str, b: &str, limit: usize) -> Option<usize> {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    banded_distance(&a, &b, limit, &mut Vec::new(), &mut Vec::new())
}

/// [`edit_distance_within`] on characters, with the two rows of the table passed in so that a
/// search over many candidates allocates them once.
fn banded_distance(
    a: &[char],
    b: &[char],
    limit: usize,
    prev: &mut Vec<usize>,
    cur: &mut Vec<usize>,
) -> Option<usize> {
    if a.len().abs_diff(b.len()) > limit {
        return None;
    }
    let (n, m) = (a.len(), b.len());
    let big = limit + 1;
    // `prev` is row i - 1 of the table, `cur` row i; cells just outside the band are `big`.
    prev.clear();
    prev.extend((0..=m).map(|j| j.min(big)));
    cur.clear();
    cur.resize(m + 1, big);
    for i in 1..=n {
        let (lo, hi) = (i.saturating_sub(limit), (i + limit).min(m));
        if lo == 0 {
            cur[0] = i.min(big);
        } else {
            cur[lo - 1] = big;
        }
        for j in lo.max(1)..=hi {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j - 1] + cost)
                .min(prev[j] + 1)
                .min(cur[j - 1] + 1)
                .min(big);
        }
        if hi < m {
            cur[hi + 1] = big;
        }
        std::mem::swap(prev, cur);
    }
    let d = prev[m];
    (d <= limit).then_some(d)
}

/// The Levenshtein distance between `a` and `b`, counted in characters.
#[cfg(test)]
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cost = usize::from(ca != *cb);
            let next = (prev + cost).min(row[j] + 1).min(row[j + 1] + 1);
            prev = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// The candidate closest to `word`, if it is close enough to be a likely typo (distance at most
/// half the word's length, at most 3, and at least one edit away).
pub(crate) fn closest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    let len = word.chars().count();
    let limit = (len / 2).clamp(1, 3);
    let lower: Vec<char> = word.to_lowercase().chars().collect();
    let (mut chars, mut prev, mut cur) = (Vec::new(), Vec::new(), Vec::new());
    candidates
        .into_iter()
        // The distance is at least the difference in length: skipping those keeps the cost
        // proportional to the candidates' lengths, whatever the length of `word`.
        .filter(|c| c.chars().count().abs_diff(len) <= limit && *c != word)
        .filter_map(|c| {
            chars.clear();
            chars.extend(c.chars().flat_map(char::to_lowercase));
            banded_distance(&lower, &chars, limit, &mut prev, &mut cur).map(|d| (d, c))
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c.to_string())
}

/// [`closest`] within a budget of work: each candidate examined costs its length in characters
/// plus one, taken from `budget`; once the budget is spent the search stops and returns `None`
/// (the plain hint), so that any number of searches over any number of names costs at most the
/// budget in total (`limits::MAX_SUGGESTION_WORK`).
pub(crate) fn closest_within<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    budget: &mut usize,
) -> Option<String> {
    let mut spent = false;
    let bounded = candidates.into_iter().take_while(|c| {
        let cost = c.len() + 1;
        if cost > *budget {
            spent = true;
            *budget = 0;
            return false;
        }
        *budget -= cost;
        true
    });
    let found = closest(word, bounded);
    // A search cut short may have missed a closer name: it suggests nothing rather than a worse
    // one.
    if spent {
        None
    } else {
        found
    }
}

#[cfg(test)]
mod suggestion_tests {
    use super::*;

    #[test]
    fn close_words_are_suggested() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        // The banded distance agrees with the full one within its limit.
        for (a, b) in [
            ("kitten", "sitting"),
            ("abc", "abd"),
            ("", "ab"),
            ("ab", "ba"),
            ("flaw", "lawn"),
        ] {
            for limit in 0..5 {
                let d = edit_distance(a, b);
                assert_eq!(
                    edit_distance_within(a, b, limit),
                    (d <= limit).then_some(d),
                    "{a} {b} {limit}"
                );
            }
        }
        let long = "q".repeat(100_000);
        assert_eq!(edit_distance_within(&long, &long[1..], 3), Some(1));
        assert_eq!(closest("parm", ["param", "plant"]), Some("param".into()));
        assert_eq!(closest("bnod", ["bond", "port"]), Some("bond".into()));
        assert_eq!(closest("xyz", ["param", "plant"]), None);
        // Case alone is a typo worth pointing out.
        assert_eq!(closest("se", ["Se", "Sf"]), Some("Se".into()));
    }

    #[test]
    fn a_search_within_a_budget_stops_when_it_is_spent() {
        // "param" and "plant" cost 6 each.
        let mut budget = 12;
        assert_eq!(
            closest_within("parm", ["param", "plant"], &mut budget),
            Some("param".into())
        );
        assert_eq!(budget, 0);
        // Nothing is left: the plain hint, and the budget stays spent.
        assert_eq!(closest_within("parm", ["param"], &mut budget), None);
        // A search cut short suggests nothing, not the best of what it saw.
        let mut budget = 8;
        assert_eq!(
            closest_within("plan", ["param", "plant"], &mut budget),
            None
        );
        assert_eq!(budget, 0);
    }
}
