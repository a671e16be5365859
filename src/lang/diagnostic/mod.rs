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
    /// Other places the diagnostic points at, each with its own words ("`c` is declared here");
    /// added with [`Diagnostic::with_label`], read with [`Diagnostic::labels`].
    labels: Vec<Label>,
}

/// A secondary place of a diagnostic, underlined with `-` under the primary one (as rustc
/// draws "declared here").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    /// Where.
    pub span: Span,
    /// What this place is, in a few lowercase words.
    pub text: String,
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
            labels: Vec::new(),
        }
    }

    /// The secondary labels added by [`Diagnostic::with_label`], in order.
    pub fn labels(&self) -> &[Label] {
        &self.labels
    }

    /// The same diagnostic pointing also at `span`, with `text` under it.
    pub fn with_label(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            text: text.into(),
        });
        self
    }

    /// Every secondary place: the labels, and the earlier place of [`Diagnostic::related`]
    /// ("first here").
    pub fn secondary(&self) -> Vec<Label> {
        let mut out = self.labels().to_vec();
        if let Some(first) = self.related() {
            out.push(Label {
                span: first,
                text: "first here".into(),
            });
        }
        out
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
                let article = if expected.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                };
                format!("`{name}` is not {article} {expected} of this model")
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
        for label in self.labels() {
            out.push_str(&secondary_snippet(
                &label.text,
                label.span,
                file_name,
                source,
                lines,
                pad.len(),
            ));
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

mod render;
mod suggest;

pub use render::{
    line_col, render_at, render_at_with, secondary_snippet, snippet, snippet_with, LineIndex,
    Snippet,
};
pub(crate) use suggest::{closest, closest_within};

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
