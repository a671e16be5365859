//! Parsing a whole `.bg` file into a [`Model`], recovering at statement boundaries.
//!
//! A file is first cut into pieces by [`split`]: statements end at a newline or a `;`, a `#`
//! starts a comment that runs to the end of the line, `{` ends a block header and opens a block,
//! `}` closes it. Each statement is then parsed alone with the pest grammar, so a malformed
//! statement yields one diagnostic and the next statement is parsed as usual: every error in the
//! file is reported, not only the first.
//!
//! Statements are placed by context: `param`, `plant`, `model` and the steps at top level;
//! elements, junctions, bonds and ports inside `bondgraph` blocks; sections inside `chain`
//! blocks. A statement in the wrong context is reported ([`DiagnosticKind::MisplacedStatement`]).
//!
//! # References
//! - rust-analyzer's parser, which likewise always yields a tree and a list of errors; the
//!   `docs/language.md` reference describes every statement.

use super::ast::*;
use super::diagnostic::{closest, Diagnostic, DiagnosticKind};
use super::parser::{
    build_expr, build_ident, build_path, check_depth, syntax_diagnostic, BgParser, Rule,
};
use crate::methods::Named;
use pest::iterators::Pair;
use pest::Parser;

/// The result of parsing a file: a model (absent only when the file is not a cauer file at all)
/// and every diagnostic found.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Parsed {
    /// The model, with every statement that parsed.
    pub model: Option<Model>,
    /// The syntax and structure diagnostics, in source order.
    pub diagnostics: Vec<Diagnostic>,
}

/// A piece of the file found by [`split`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Piece<'a> {
    /// One statement's text (trimmed, without comment) and its byte offset in the file.
    Statement { text: &'a str, offset: usize },
    /// A block header (the text before a `{`) and the offset of the `{`.
    Open {
        text: &'a str,
        offset: usize,
        brace: usize,
    },
    /// A `}` at this offset.
    Close { at: usize },
}

/// Cuts `src` into statements and block delimiters. Strings (`"..."`) may hold `;`, `#`, `{`
/// and `}`; a string left open at the end of its line is reported and ends there.
fn split(src: &str) -> (Vec<Piece<'_>>, Vec<Diagnostic>) {
    let bytes = src.as_bytes();
    let mut pieces = Vec::new();
    let mut diagnostics = Vec::new();
    // A UTF-8 byte-order mark is not part of the text (editors on Windows write one).
    let mut start = if src.starts_with('\u{feff}') { 3 } else { 0 };
    let mut i = start;
    // Only ASCII bytes are inspected, so every cut falls on a character boundary.
    fn trimmed(src: &str, from: usize, to: usize) -> (&str, usize) {
        let text = &src[from..to];
        let lead = text.len() - text.trim_start().len();
        (text.trim(), from + lead)
    }
    fn flush<'a>(src: &'a str, pieces: &mut Vec<Piece<'a>>, from: usize, to: usize) {
        let (text, offset) = trimmed(src, from, to);
        if !text.is_empty() {
            pieces.push(Piece::Statement { text, offset });
        }
    }
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let mut j = i + 1;
                while j < bytes.len() && bytes[j] != b'"' && bytes[j] != b'\n' {
                    j += 1;
                }
                if j < bytes.len() && bytes[j] == b'"' {
                    i = j + 1;
                } else {
                    diagnostics.push(
                        Diagnostic::new(DiagnosticKind::UnterminatedString, Span::new(i, j))
                            .with_hint("close the string with `\"` on the same line"),
                    );
                    // Drop the statement: its syntax error would only repeat this one.
                    i = j;
                    start = j;
                }
            }
            b'#' => {
                flush(src, &mut pieces, start, i);
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                start = i;
            }
            b'\n' | b';' => {
                flush(src, &mut pieces, start, i);
                i += 1;
                start = i;
            }
            b'{' => {
                let (mut text, mut offset) = trimmed(src, start, i);
                // A `{` alone on the line after its header (`bondgraph g domain rotational`,
                // newline, `{`) opens the block of that header.
                if text.is_empty() {
                    if let Some(Piece::Statement { text: t, offset: o }) = pieces.last().copied() {
                        if matches!(first_word(t), "bondgraph" | "chain") {
                            pieces.pop();
                            text = t;
                            offset = o;
                        }
                    }
                }
                pieces.push(Piece::Open {
                    text,
                    offset,
                    brace: i,
                });
                i += 1;
                start = i;
            }
            b'}' => {
                flush(src, &mut pieces, start, i);
                pieces.push(Piece::Close { at: i });
                i += 1;
                start = i;
            }
            _ => i += 1,
        }
    }
    flush(src, &mut pieces, start, bytes.len());
    (pieces, diagnostics)
}

/// The words that may start a statement.
const STATEMENT_KEYWORDS: &[&str] = &[
    "cauer",
    "model",
    "param",
    "plant",
    "bondgraph",
    "chain",
    "bond",
    "port",
    "unknown",
    "Se",
    "Sf",
    "R",
    "C",
    "I",
    "TF",
    "GY",
    "MTF",
    "MGY",
    "0",
    "1",
    "series",
    "shunt",
    "tf",
    "gy",
    "derive",
    "synthesize",
    "check",
    "expand",
    "reduce",
    "realize",
    "plot",
    "simulate",
    "compare",
    "fit",
];

/// How each statement is written, for the hint of a syntax error.
fn usage(keyword: &str) -> Option<&'static str> {
    Some(match keyword {
        "cauer" => "the header is `cauer 1`",
        "model" => "write `model NAME \"title\"`",
        "param" => "write `param NAME = VALUE [UNIT]` or `param NAME -> LIMIT [UNIT]`",
        "plant" => "write `plant NAME = builtin.name(arg = value, ...)`",
        "bondgraph" => "write `bondgraph NAME domain DOMAIN { ... }`",
        "chain" => "write `chain NAME domain DOMAIN { ... }`, or `chain NAME` inside a chain",
        "bond" => "write `bond FROM -> TO [as NAME]`",
        "port" => "write `port NAME = BOND`",
        "unknown" => "write `unknown NAME impedance` or `unknown NAME admittance`",
        "Se" | "Sf" => "write `Se NAME [= VALUE [UNIT]]`",
        "R" | "I" | "TF" | "GY" | "MTF" | "MGY" => "write `KIND NAME = VALUE [UNIT]`",
        "C" => "write `C NAME = COMPLIANCE [UNIT]` or `C NAME stiffness VALUE [UNIT]`",
        "0" | "1" => "write `0 NAME` or `1 NAME`",
        "series" | "shunt" => "write `series EXPR` or `shunt unknown NAME`",
        "tf" | "gy" => "write `tf RATIO` or `gy MODULUS`",
        "derive" => "write `derive tmatrix|state|causality of NAME [form abcd|z|y|h|g]`",
        "synthesize" => "write `synthesize UNKNOWN in MODEL such that RESPONSE = DESIRED`",
        "check" => "write `check passivity NAME`",
        "expand" => "write `expand NAME`",
        "reduce" => {
            "write `reduce [state of] NAME to order N [method balanced|pr_balanced|match_dc] [as RESULT]`"
        }
        "realize" => "write `realize NAME [form F] [domain D] [option = value] [as RESULT]`",
        "plot" => "write `plot bode|nyquist|step|poles NAME...`",
        "simulate" => "write `simulate SCENARIO`",
        "compare" => "write `compare NAME with report.KEY`, as in `compare Za with report.eq44`",
        "fit" => "write `fit NAME from \"FILE\" [order N | tol E] [passive] [as RESULT]`",
        _ => return None,
    })
}

/// The first word of a statement: a run of letters, digits and `_`.
fn first_word(text: &str) -> &str {
    let end = text
        .char_indices()
        .find(|(_, c)| !(c.is_alphanumeric() || *c == '_'))
        .map_or(text.len(), |(i, _)| i);
    &text[..end]
}

/// A statement parsed alone, before it is placed in its block.
enum Statement {
    Header(Header),
    Model(ModelDeclaration),
    Param(Param),
    Plant(Plant),
    Element(Element),
    Junction(Junction),
    Bond(Bond),
    Port(Port),
    Section(Section),
    Step(Step),
}

impl Statement {
    fn keyword(&self) -> String {
        match self {
            Statement::Header(_) => "cauer".into(),
            Statement::Model(_) => "model".into(),
            Statement::Param(_) => "param".into(),
            Statement::Plant(_) => "plant".into(),
            Statement::Element(e) => e.kind.keyword().into(),
            Statement::Junction(j) => match j.kind {
                JunctionKind::Zero => "0".into(),
                JunctionKind::One => "1".into(),
            },
            Statement::Bond(_) => "bond".into(),
            Statement::Port(_) => "port".into(),
            Statement::Section(s) => match &s.kind {
                SectionKind::Series(_) => "series".into(),
                SectionKind::Shunt(_) => "shunt".into(),
                SectionKind::Transformer(_) => "tf".into(),
                SectionKind::Gyrator(_) => "gy".into(),
                SectionKind::SubChain(_) => "chain".into(),
            },
            Statement::Step(s) => s.kind.keyword().into(),
        }
    }

    fn span(&self) -> Span {
        match self {
            Statement::Header(x) => x.span,
            Statement::Model(x) => x.span,
            Statement::Param(x) => x.span,
            Statement::Plant(x) => x.span,
            Statement::Element(x) => x.span,
            Statement::Junction(x) => x.span,
            Statement::Bond(x) => x.span,
            Statement::Port(x) => x.span,
            Statement::Section(x) => x.span,
            Statement::Step(x) => x.span,
        }
    }
}

/// Builds statements from pest pairs, collecting diagnostics that the grammar cannot express
/// (an unknown domain or option word, an integer too large).
struct Builder<'d> {
    offset: usize,
    diagnostics: &'d mut Vec<Diagnostic>,
    /// The first expression of the statement that was too deep to build (the statement is then
    /// dropped with this diagnostic).
    too_deep: std::cell::RefCell<Option<Diagnostic>>,
}

impl Builder<'_> {
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        Span::new(s.start() + self.offset, s.end() + self.offset)
    }

    fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        build_ident(pair, self.offset)
    }

    fn expr(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        build_expr(pair, self.offset).unwrap_or_else(|d| {
            self.too_deep.borrow_mut().get_or_insert(d);
            Expr {
                kind: ExprKind::Number(String::new()),
                span,
            }
        })
    }

    fn domain(&mut self, clause: Pair<'_, Rule>) -> Option<DomainRef> {
        let word = clause.into_inner().find(|p| p.as_rule() == Rule::ident)?;
        let span = self.span(&word);
        match Domain::from_keyword(word.as_str()) {
            Some(domain) => Some(DomainRef { domain, span }),
            None => {
                let names: Vec<&str> = Domain::ALL.iter().map(|d| d.keyword()).collect();
                let hint = match closest(word.as_str(), names.iter().copied()) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => format!("the domains are {}", names.join(", ")),
                };
                self.diagnostics.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownDomain {
                            found: word.as_str().into(),
                        },
                        span,
                    )
                    .with_hint(hint),
                );
                None
            }
        }
    }

    /// Maps an option word to its value, or reports it.
    fn option<T: Copy>(
        &mut self,
        word: Pair<'_, Rule>,
        what: &str,
        table: &[(&str, T)],
    ) -> Option<T> {
        let span = self.span(&word);
        let text = word.as_str().trim();
        if let Some((_, v)) = table.iter().find(|(k, _)| *k == text) {
            return Some(*v);
        }
        let expected: Vec<String> = table.iter().map(|(k, _)| k.to_string()).collect();
        let hint = match closest(text, table.iter().map(|(k, _)| *k)) {
            Some(s) => format!("did you mean `{s}`?"),
            None => format!("choose one of {}", expected.join(", ")),
        };
        self.diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::UnknownOption {
                    what: what.into(),
                    found: text.into(),
                    expected,
                },
                span,
            )
            .with_hint(hint),
        );
        None
    }

    /// An order (`to order 4`, `fit ... order 6`): a whole number that fits in `u32`, or a
    /// diagnostic.
    fn order(&mut self, int: &Pair<'_, Rule>) -> Option<u32> {
        match int.as_str().parse::<u32>() {
            Ok(n) => Some(n),
            Err(_) => {
                let span = self.span(int);
                self.diagnostics.push(
                    Diagnostic::new(
                        DiagnosticKind::NumberTooLarge {
                            text: int.as_str().into(),
                        },
                        span,
                    )
                    .with_hint("the order is a small whole number"),
                );
                None
            }
        }
    }

    fn unit(&mut self, pair: Pair<'_, Rule>) -> Unit {
        let span = self.span(&pair);
        let mut factors = Vec::new();
        let mut sign = 1;
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::unit_mul => sign = 1,
                Rule::unit_div => sign = -1,
                Rule::unit_factor => factors.extend(self.unit_factor(part, sign)),
                Rule::unit_group => {
                    for inner in part.into_inner() {
                        if inner.as_rule() == Rule::unit_factor {
                            factors.extend(self.unit_factor(inner, sign));
                        }
                    }
                }
                _ => {}
            }
        }
        Unit { factors, span }
    }

    fn unit_factor(&mut self, part: Pair<'_, Rule>, sign: i32) -> Option<UnitFactor> {
        let span = self.span(&part);
        let mut symbol = None;
        let mut exponent = 1i32;
        for inner in part.into_inner() {
            match inner.as_rule() {
                Rule::unit_symbol => symbol = Some(self.ident(inner)),
                Rule::unit_exp => match inner.as_str().parse::<i32>() {
                    Ok(e) if e.abs() <= 1000 => exponent = e,
                    _ => {
                        let span = self.span(&inner);
                        self.diagnostics.push(
                            Diagnostic::new(
                                DiagnosticKind::NumberTooLarge {
                                    text: inner.as_str().into(),
                                },
                                span,
                            )
                            .with_hint("unit exponents lie between -1000 and 1000"),
                        );
                    }
                },
                _ => {}
            }
        }
        Some(UnitFactor {
            symbol: symbol?,
            exponent: sign * exponent,
            span,
        })
    }

    fn args(&self, call: Pair<'_, Rule>) -> (Path, Vec<Argument>) {
        let expr = self.expr_from_call(call);
        match expr.kind {
            ExprKind::Call { callee, args } => (callee, args),
            _ => (
                Path {
                    parts: Vec::new(),
                    span: expr.span,
                },
                Vec::new(),
            ),
        }
    }

    fn expr_from_call(&self, call: Pair<'_, Rule>) -> Expr {
        // A call pair is a primary: wrap it through the expression builder by hand.
        let span = self.span(&call);
        let mut callee = None;
        let mut args = Vec::new();
        for inner in call.into_inner() {
            match inner.as_rule() {
                Rule::dotted => callee = Some(build_path(inner, self.offset)),
                Rule::expr => {
                    let value = self.expr(inner);
                    args.push(Argument {
                        name: None,
                        span: value.span,
                        value,
                    });
                }
                Rule::named_arg => args.push(self.named_arg(inner)),
                _ => {}
            }
        }
        Expr {
            kind: ExprKind::Call {
                callee: callee.unwrap_or(Path {
                    parts: Vec::new(),
                    span,
                }),
                args,
            },
            span,
        }
    }

    fn named_arg(&self, pair: Pair<'_, Rule>) -> Argument {
        let span = self.span(&pair);
        let mut name = None;
        let mut value = None;
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::ident => name = Some(self.ident(part)),
                Rule::expr => value = Some(self.expr(part)),
                _ => {}
            }
        }
        Argument {
            name,
            value: value.unwrap_or(Expr {
                kind: ExprKind::Number(String::new()),
                span,
            }),
            span,
        }
    }

    /// Builds one statement from the pair of a `*_stmt` rule.
    fn statement(&mut self, pair: Pair<'_, Rule>) -> Option<Statement> {
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let mut inner = pair.into_inner();
        let mut idents = Vec::new();
        let mut exprs = Vec::new();
        let mut rest = Vec::new();
        for p in inner.by_ref() {
            match p.as_rule() {
                Rule::ident => idents.push(p),
                Rule::expr => exprs.push(p),
                _ => rest.push(p),
            }
        }
        let statement = match rule {
            Rule::header_stmt => {
                let version = find(&rest, Rule::int)?.as_str().to_string();
                Statement::Header(Header { version, span })
            }
            Rule::model_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let title = find(&rest, Rule::string).map(|s| {
                    let t = s.as_str();
                    t[1..t.len() - 1].to_string()
                });
                Statement::Model(ModelDeclaration { name, title, span })
            }
            Rule::param_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let binding = if find(&rest, Rule::arrow).is_some() {
                    Binding::Limit
                } else {
                    Binding::Equals
                };
                let value = self.expr(exprs.into_iter().next()?);
                let unit = find(&rest, Rule::unit).map(|u| self.unit(u));
                Statement::Param(Param {
                    name,
                    binding,
                    value,
                    unit,
                    span,
                })
            }
            Rule::plant_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let (builtin, args) = self.args(find(&rest, Rule::call)?);
                Statement::Plant(Plant {
                    name,
                    builtin,
                    args,
                    span,
                })
            }
            Rule::element_stmt => {
                let kind = match find(&rest, Rule::element_kind)?.as_str() {
                    "Se" => ElementKind::EffortSource,
                    "Sf" => ElementKind::FlowSource,
                    "R" => ElementKind::Resistor,
                    "C" => ElementKind::Capacitor,
                    "I" => ElementKind::Inertia,
                    "TF" => ElementKind::Transformer,
                    "GY" => ElementKind::Gyrator,
                    "MTF" => ElementKind::ModulatedTransformer,
                    _ => ElementKind::ModulatedGyrator,
                };
                let name = self.ident(idents.into_iter().next()?);
                let parameter = match find(&rest, Rule::value_clause) {
                    Some(clause) => Some(self.value_clause(clause)?),
                    None => None,
                };
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Element(Element {
                    kind,
                    name,
                    parameter,
                    domain,
                    span,
                })
            }
            Rule::junction_stmt => {
                let kind = match find(&rest, Rule::junction_kind)?.as_str() {
                    "0" => JunctionKind::Zero,
                    _ => JunctionKind::One,
                };
                let name = self.ident(idents.into_iter().next()?);
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Junction(Junction {
                    kind,
                    name,
                    domain,
                    span,
                })
            }
            Rule::unknown_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let immittance = match find(&rest, Rule::immittance) {
                    Some(word) => self.option(
                        word,
                        "immittance",
                        &[
                            ("impedance", Immittance::Impedance),
                            ("admittance", Immittance::Admittance),
                        ],
                    )?,
                    None => Immittance::Impedance,
                };
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Element(Element {
                    kind: ElementKind::Unknown(immittance),
                    name,
                    parameter: None,
                    domain,
                    span,
                })
            }
            Rule::bond_stmt => {
                let mut idents = idents.into_iter();
                let from = self.ident(idents.next()?);
                let to = self.ident(idents.next()?);
                let name = idents.next().map(|p| self.ident(p));
                Statement::Bond(Bond {
                    from,
                    to,
                    name,
                    span,
                })
            }
            Rule::port_stmt => {
                let mut idents = idents.into_iter();
                let name = self.ident(idents.next()?);
                let bond = self.ident(idents.next()?);
                Statement::Port(Port { name, bond, span })
            }
            Rule::series_stmt | Rule::shunt_stmt => {
                let value = self.section_value(find(&rest, Rule::section_value)?)?;
                let kind = if rule == Rule::series_stmt {
                    SectionKind::Series(value)
                } else {
                    SectionKind::Shunt(value)
                };
                Statement::Section(Section { kind, span })
            }
            Rule::tf_stmt => Statement::Section(Section {
                kind: SectionKind::Transformer(self.expr(exprs.into_iter().next()?)),
                span,
            }),
            Rule::gy_stmt => Statement::Section(Section {
                kind: SectionKind::Gyrator(self.expr(exprs.into_iter().next()?)),
                span,
            }),
            Rule::subchain_stmt => Statement::Section(Section {
                kind: SectionKind::SubChain(self.ident(idents.into_iter().next()?)),
                span,
            }),
            _ => {
                return self
                    .step(rule, idents, exprs, rest, span)
                    .map(Statement::Step)
            }
        };
        Some(statement)
    }

    fn value_clause(&mut self, clause: Pair<'_, Rule>) -> Option<ElementParameter> {
        let span = self.span(&clause);
        let mut form = ParameterForm::Standard;
        let mut value = None;
        let mut unit = None;
        for p in clause.into_inner() {
            match p.as_rule() {
                Rule::kw_stiffness => form = ParameterForm::Stiffness,
                Rule::expr => value = Some(self.expr(p)),
                Rule::unit => unit = Some(self.unit(p)),
                _ => {}
            }
        }
        Some(ElementParameter {
            form,
            value: value?,
            unit,
            span,
        })
    }

    fn section_value(&mut self, pair: Pair<'_, Rule>) -> Option<SectionValue> {
        let mut unknown = false;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::kw_unknown => unknown = true,
                Rule::ident if unknown => return Some(SectionValue::Unknown(self.ident(p))),
                Rule::expr => return Some(SectionValue::Known(self.expr(p))),
                _ => {}
            }
        }
        None
    }

    fn step(
        &mut self,
        rule: Rule,
        idents: Vec<Pair<'_, Rule>>,
        exprs: Vec<Pair<'_, Rule>>,
        rest: Vec<Pair<'_, Rule>>,
        span: Span,
    ) -> Option<Step> {
        let mut idents = idents.into_iter();
        let words: Vec<Pair<'_, Rule>> = rest
            .iter()
            .filter(|p| p.as_rule() == Rule::option_word)
            .cloned()
            .collect();
        let kind = match rule {
            Rule::derive_stmt => {
                let mut words = words.into_iter();
                let derivation = self.option(
                    words.next()?,
                    "derivation",
                    &[
                        ("tmatrix", Derivation::TransmissionMatrix),
                        ("state", Derivation::StateSpace),
                        ("causality", Derivation::Causality),
                    ],
                );
                let target = self.ident(idents.next()?);
                let form = match words.next() {
                    Some(w) => Some(self.option(
                        w,
                        "two-port form",
                        &crate::twoport::Form::ALL.map(|f| (f.name(), f)),
                    )?),
                    None => None,
                };
                StepKind::Derive {
                    derivation: derivation?,
                    target,
                    form,
                }
            }
            Rule::synthesize_stmt => {
                let unknown = self.ident(idents.next()?);
                let model = self.ident(idents.next()?);
                let mut exprs = exprs.into_iter();
                let lhs = self.expr(exprs.next()?);
                let rhs = self.expr(exprs.next()?);
                StepKind::Synthesize {
                    unknown,
                    model,
                    lhs,
                    rhs,
                }
            }
            Rule::passivity_stmt => StepKind::CheckPassivity {
                target: self.ident(idents.next()?),
            },
            Rule::expand_stmt => StepKind::Expand {
                target: self.ident(idents.next()?),
            },
            Rule::reduce_stmt => {
                let state = rest.iter().any(|p| p.as_rule() == Rule::kw_state);
                let target = self.ident(idents.next()?);
                let int = rest.iter().find(|p| p.as_rule() == Rule::int)?;
                let order = self.order(int)?;
                let method = match words.into_iter().next() {
                    Some(w) => Some(self.option(w, "reduction method", ReductionMethod::NAMES)?),
                    None => None,
                };
                let options = rest
                    .iter()
                    .filter(|p| p.as_rule() == Rule::named_arg)
                    .map(|p| self.named_arg(p.clone()))
                    .collect();
                StepKind::Reduce {
                    state,
                    target,
                    order,
                    method,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::realize_stmt => {
                let target = self.ident(idents.next()?);
                let mut form = None;
                let mut domain = None;
                let mut options = Vec::new();
                let mut ok = true;
                for option in rest.iter().filter(|p| p.as_rule() == Rule::realize_option) {
                    for p in option.clone().into_inner() {
                        match p.as_rule() {
                            Rule::option_word => {
                                form = self.option(p, "network form", RealizationMethod::NAMES);
                                ok &= form.is_some();
                            }
                            Rule::domain_clause => {
                                domain = self.domain(p);
                                ok &= domain.is_some();
                            }
                            Rule::named_arg => options.push(self.named_arg(p)),
                            _ => {}
                        }
                    }
                }
                if !ok {
                    return None;
                }
                StepKind::Realize {
                    target,
                    form,
                    domain,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::plot_stmt => {
                let kind = self.option(
                    words.into_iter().next()?,
                    "plot",
                    &[
                        ("bode", PlotKind::Bode),
                        ("nyquist", PlotKind::Nyquist),
                        ("step", PlotKind::Step),
                        ("poles", PlotKind::PoleZero),
                        ("bondgraph", PlotKind::BondGraph),
                    ],
                )?;
                let mut options = Vec::new();
                for clause in rest.iter().filter(|p| p.as_rule() == Rule::plot_clause) {
                    let mut parts = clause.clone().into_inner();
                    let (Some(word), Some(number)) = (parts.next(), parts.next()) else {
                        continue;
                    };
                    options.push(PlotClause {
                        word: Ident {
                            name: word.as_str().to_string(),
                            span: self.span(&word),
                        },
                        value: number.as_str().to_string(),
                        value_span: self.span(&number),
                    });
                }
                StepKind::Plot {
                    kind,
                    targets: idents.map(|p| self.ident(p)).collect(),
                    options,
                }
            }
            Rule::compare_stmt => {
                let target = self.ident(idents.next()?);
                let path = rest.iter().find(|p| p.as_rule() == Rule::dotted)?;
                StepKind::Compare {
                    target,
                    reference: build_path(path.clone(), self.offset),
                }
            }
            Rule::fit_stmt => {
                let name = self.ident(idents.next()?);
                let string = find(&rest, Rule::string)?;
                let text = string.as_str();
                let file = DataFile {
                    path: text[1..text.len() - 1].to_string(),
                    span: self.span(&string),
                };
                let mut options = Vec::new();
                for option in rest.iter().filter(|p| p.as_rule() == Rule::fit_option) {
                    let option_span = self.span(option);
                    let mut parts = option.clone().into_inner();
                    let keyword = parts.next()?;
                    let kind = match keyword.as_rule() {
                        Rule::kw_order => FitOptionKind::Order(self.order(&parts.next()?)?),
                        Rule::kw_tol => FitOptionKind::Tolerance(parts.next()?.as_str().into()),
                        _ => FitOptionKind::Passive,
                    };
                    options.push(FitOption {
                        kind,
                        span: option_span,
                    });
                }
                StepKind::Fit {
                    name,
                    file,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::simulate_stmt => {
                let scenario = rest.iter().find(|p| p.as_rule() == Rule::scenario)?;
                StepKind::Simulate {
                    scenario: Ident {
                        name: scenario.as_str().into(),
                        span: self.span(scenario),
                    },
                }
            }
            _ => return None,
        };
        Some(Step { kind, span })
    }
}

/// The first pair of rule `r` in `rest`.
fn find<'i>(rest: &[Pair<'i, Rule>], r: Rule) -> Option<Pair<'i, Rule>> {
    rest.iter().find(|p| p.as_rule() == r).cloned()
}

/// Describes rules in statement errors (the expression rules are described by the parser).
fn describe(rule: &Rule) -> String {
    use Rule::*;
    match rule {
        ident | dotted | immittance | option_word => "a name".into(),
        int => "an integer".into(),
        unit | unit_factor | unit_symbol | unit_one | unit_group => "a unit".into(),
        unit_exp => "an integer exponent".into(),
        string => "a quoted title".into(),
        arrow => "`->`".into(),
        element_kind => "an element kind".into(),
        junction_kind => "`0` or `1`".into(),
        value_clause => "`=`".into(),
        domain_clause | kw_domain => "`domain`".into(),
        section_value => "an expression".into(),
        scenario => "a scenario name".into(),
        realize_option => "an option".into(),
        kw_cauer => "`cauer`".into(),
        kw_model => "`model`".into(),
        kw_param => "`param`".into(),
        kw_plant => "`plant`".into(),
        kw_bondgraph => "`bondgraph`".into(),
        kw_chain => "`chain`".into(),
        kw_bond => "`bond`".into(),
        kw_port => "`port`".into(),
        kw_as => "`as`".into(),
        kw_unknown => "`unknown`".into(),
        kw_stiffness => "`stiffness`".into(),
        kw_series => "`series`".into(),
        kw_shunt => "`shunt`".into(),
        kw_tf => "`tf`".into(),
        kw_gy => "`gy`".into(),
        kw_derive => "`derive`".into(),
        kw_of => "`of`".into(),
        kw_form => "`form`".into(),
        kw_synthesize => "`synthesize`".into(),
        kw_in => "`in`".into(),
        kw_such => "`such`".into(),
        kw_that => "`that`".into(),
        kw_check => "`check`".into(),
        kw_passivity => "`passivity`".into(),
        kw_expand => "`expand`".into(),
        kw_reduce => "`reduce`".into(),
        kw_to => "`to`".into(),
        kw_order => "`order`".into(),
        kw_method => "`method`".into(),
        kw_state => "`state`".into(),
        kw_realize => "`realize`".into(),
        kw_plot => "`plot`".into(),
        kw_simulate => "`simulate`".into(),
        kw_compare => "`compare`".into(),
        kw_with => "`with`".into(),
        kw_fit => "`fit`".into(),
        kw_from => "`from`".into(),
        kw_tol => "`tol`".into(),
        kw_passive => "`passive`".into(),
        fit_option => "an option (`order N`, `tol E`, `passive`)".into(),
        EOI => "end of statement".into(),
        other => super::parser::describe_rule(other),
    }
}

/// Parses one statement's text; `offset` is its position in the file.
fn parse_statement(
    text: &str,
    offset: usize,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<Statement> {
    if let Err(d) = check_depth(text, offset) {
        diagnostics.push(d);
        return None;
    }
    let word = first_word(text);
    if word == "bondgraph" {
        let end = offset + text.len();
        diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::Syntax {
                    expected: vec!["`{`".into()],
                    found: "end of line".into(),
                },
                Span::new(end, end),
            )
            .with_hint(
                "a bond graph is a block: `bondgraph NAME domain DOMAIN {`, its statements, `}`",
            ),
        );
        return None;
    }
    if !STATEMENT_KEYWORDS.contains(&word) {
        let shown = if word.is_empty() {
            text.chars().next().map(String::from).unwrap_or_default()
        } else {
            word.to_string()
        };
        let suggestion = closest(&shown, STATEMENT_KEYWORDS.iter().copied());
        let hint = match &suggestion {
            Some(s) => format!("did you mean `{s}`?"),
            None => "a statement starts with a keyword such as `param`, `bondgraph`, `bond`, \
                     `series` or `derive`"
                .to_string(),
        };
        let span = Span::new(offset, offset + shown.len().max(1));
        diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::UnknownStatement {
                    word: shown,
                    suggestion,
                },
                span,
            )
            .with_hint(hint),
        );
        return None;
    }
    match BgParser::parse(Rule::statement_input, text) {
        Ok(mut pairs) => {
            let pair = pairs.next()?;
            let mut builder = Builder {
                offset,
                diagnostics,
                too_deep: Default::default(),
            };
            let statement = builder.statement(pair);
            match builder.too_deep.into_inner() {
                Some(d) => {
                    builder.diagnostics.push(d);
                    None
                }
                None => statement,
            }
        }
        Err(e) => {
            diagnostics.push(statement_syntax(&e, text, offset, word));
            None
        }
    }
}

/// A syntax diagnostic for a statement, with the statement's usage as hint.
fn statement_syntax(
    e: &pest::error::Error<Rule>,
    text: &str,
    offset: usize,
    keyword: &str,
) -> Diagnostic {
    let mut d = syntax_diagnostic(e, text, offset, describe);
    if let DiagnosticKind::Syntax { found, .. } = &mut d.kind {
        if found == "end of input" {
            *found = "end of statement".into();
        }
    }
    match usage(keyword) {
        Some(u) => d.with_hint(u),
        None => d,
    }
}

/// The block being filled.
struct OpenBlock {
    /// `None` when the header did not parse: its statements are checked but dropped.
    kind: Option<BlockKind>,
    start: usize,
    header_span: Span,
    title: String,
}

enum BlockKind {
    BondGraph(BondGraph),
    Chain(Chain),
}

fn parse_block_head(
    text: &str,
    offset: usize,
    brace: usize,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<BlockKind> {
    let span = Span::new(offset, brace + 1);
    if text.is_empty() {
        diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::Syntax {
                    expected: vec!["`bondgraph` or `chain`".into()],
                    found: "`{`".into(),
                },
                Span::new(brace, brace + 1),
            )
            .with_hint("a block starts with `bondgraph NAME domain DOMAIN {` or `chain NAME {`"),
        );
        return None;
    }
    if let Err(d) = check_depth(text, offset) {
        diagnostics.push(d);
        return None;
    }
    let pair = match BgParser::parse(Rule::block_head_input, text) {
        Ok(mut pairs) => pairs.next()?,
        Err(e) => {
            let mut d = syntax_diagnostic(&e, text, offset, describe);
            if let DiagnosticKind::Syntax { found, .. } = &mut d.kind {
                if found == "end of input" {
                    *found = "`{`".into();
                }
            }
            let first = text.split_whitespace().next().unwrap_or("");
            let hint = match crate::lang::diagnostic::closest(first, ["bondgraph", "chain"]) {
                Some(k) if k != first => format!(
                    "did you mean `{k}`? a block starts with `bondgraph NAME domain DOMAIN {{` or `chain NAME domain DOMAIN {{`"
                ),
                _ => "a block starts with `bondgraph NAME domain DOMAIN {` or `chain NAME domain DOMAIN {`".to_string(),
            };
            diagnostics.push(d.with_hint(hint));
            return None;
        }
    };
    let rule = pair.as_rule();
    let mut builder = Builder {
        offset,
        diagnostics,
        too_deep: Default::default(),
    };
    let mut name = None;
    let mut domain = None;
    for p in pair.into_inner() {
        match p.as_rule() {
            Rule::ident => name = Some(builder.ident(p)),
            Rule::domain_clause => domain = builder.domain(p),
            _ => {}
        }
    }
    let name = name?;
    Some(match rule {
        Rule::bondgraph_head => BlockKind::BondGraph(BondGraph {
            name,
            domain,
            elements: Vec::new(),
            junctions: Vec::new(),
            bonds: Vec::new(),
            ports: Vec::new(),
            span,
        }),
        _ => BlockKind::Chain(Chain {
            name,
            domain,
            sections: Vec::new(),
            span,
        }),
    })
}

/// Whether the text looks like a BondGraphTools YAML file rather than a cauer file.
fn looks_like_yaml(src: &str) -> bool {
    let first = src
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'));
    match first {
        Some(line) => {
            line == "---"
                || line
                    .split_once(':')
                    .is_some_and(|(k, _)| !k.is_empty() && !k.contains(' '))
        }
        None => false,
    }
}

/// Parses a whole `.bg` file. Never panics; every syntax and structure error is reported.
pub fn parse(src: &str) -> Parsed {
    let mut diagnostics = Vec::new();
    if looks_like_yaml(src) {
        let end = src.find('\n').unwrap_or(src.len());
        diagnostics.push(
            Diagnostic::new(DiagnosticKind::MissingHeader, Span::new(0, end.min(1))).with_hint(
                "this looks like a YAML file (BondGraphTools also uses `.bg`); a cauer file \
                 starts with `cauer 1`",
            ),
        );
        return Parsed {
            model: None,
            diagnostics,
        };
    }
    let (pieces, split_diagnostics) = split(src);
    diagnostics.extend(split_diagnostics);
    let mut model = Model::default();
    let mut block: Option<OpenBlock> = None;
    let mut nested = 0usize;
    let mut seen_statement = false;

    let place = |statement: Statement,
                 block: &mut Option<OpenBlock>,
                 model: &mut Model,
                 diagnostics: &mut Vec<Diagnostic>| {
        let keyword = statement.keyword();
        let span = statement.span();
        let misplaced = |belongs: &str, hint: &str| {
            Diagnostic::new(
                DiagnosticKind::MisplacedStatement {
                    statement: keyword.clone(),
                    belongs: belongs.into(),
                },
                span,
            )
            .with_hint(hint.to_string())
        };
        match (statement, block.as_mut()) {
            (Statement::Header(h), None) => {
                if model.header.is_some() || seen_statement_flag(model) {
                    diagnostics.push(
                        Diagnostic::new(DiagnosticKind::MisplacedHeader, h.span)
                            .with_hint("write `cauer 1` once, on the first line"),
                    );
                } else {
                    model.header = Some(h);
                }
            }
            (Statement::Model(m), None) => {
                if model.declaration.is_some() {
                    diagnostics.push(
                        Diagnostic::new(DiagnosticKind::DuplicateModel, m.span)
                            .with_hint("a file describes one model: remove one declaration"),
                    );
                } else {
                    model.declaration = Some(m);
                }
            }
            (Statement::Param(p), None) => model.params.push(p),
            (Statement::Plant(p), None) => model.plants.push(p),
            (Statement::Step(s), None) => model.steps.push(s),
            (Statement::Element(_) | Statement::Junction(_), None) => diagnostics.push(misplaced(
                "inside a bondgraph block",
                "put it between `bondgraph NAME domain DOMAIN {` and `}`",
            )),
            (Statement::Bond(_) | Statement::Port(_), None) => diagnostics.push(misplaced(
                "inside a bondgraph block",
                "put it between `bondgraph NAME domain DOMAIN {` and `}`",
            )),
            (Statement::Section(_), None) => diagnostics.push(misplaced(
                "inside a chain block",
                "put it between `chain NAME domain DOMAIN {` and `}`",
            )),
            (statement, Some(open)) => match (statement, open.kind.as_mut()) {
                (_, None) => {}
                (Statement::Element(e), Some(BlockKind::BondGraph(g))) => g.elements.push(e),
                (Statement::Junction(j), Some(BlockKind::BondGraph(g))) => g.junctions.push(j),
                (Statement::Bond(b), Some(BlockKind::BondGraph(g))) => g.bonds.push(b),
                (Statement::Port(p), Some(BlockKind::BondGraph(g))) => g.ports.push(p),
                (Statement::Section(s), Some(BlockKind::Chain(c))) => c.sections.push(s),
                (Statement::Section(_), Some(BlockKind::BondGraph(_))) => {
                    diagnostics.push(misplaced(
                        "inside a chain block",
                        "a bond graph holds elements, junctions, bonds and ports",
                    ))
                }
                (
                    Statement::Element(_)
                    | Statement::Junction(_)
                    | Statement::Bond(_)
                    | Statement::Port(_),
                    Some(BlockKind::Chain(_)),
                ) => diagnostics.push(misplaced(
                    "inside a bondgraph block",
                    "a chain holds `series`, `shunt`, `tf`, `gy` and `chain` sections",
                )),
                (_, Some(_)) => diagnostics.push(misplaced(
                    "at the top level",
                    "close the block with `}` first",
                )),
            },
        }
    };

    for piece in pieces {
        match piece {
            Piece::Statement { text, offset } => {
                if nested > 0 {
                    continue;
                }
                let first = !seen_statement;
                seen_statement = true;
                let statement = parse_statement(text, offset, &mut diagnostics);
                if statement.is_none() && matches!(first_word(text), "param" | "plant") {
                    // A declaration that did not parse: its uses are not reported again.
                    if let Some(name) = text.split_whitespace().nth(1) {
                        let name: String = name
                            .chars()
                            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect();
                        if !name.is_empty() {
                            model.broken.push(name);
                        }
                    }
                }
                if first && block.is_none() {
                    let is_header = matches!(statement, Some(Statement::Header(_)))
                        || first_word(text) == "cauer";
                    if !is_header {
                        diagnostics.push(missing_header(offset, text));
                    }
                }
                if let Some(statement) = statement {
                    place(statement, &mut block, &mut model, &mut diagnostics);
                }
            }
            Piece::Open {
                text,
                offset,
                brace,
            } => {
                if block.is_some() || nested > 0 {
                    nested += 1;
                    diagnostics.push(
                        Diagnostic::new(DiagnosticKind::NestedBlock, Span::new(brace, brace + 1))
                            .with_hint("close the enclosing block with `}` first"),
                    );
                    continue;
                }
                if !seen_statement {
                    diagnostics.push(missing_header(offset, text));
                }
                seen_statement = true;
                let kind = parse_block_head(text, offset, brace, &mut diagnostics);
                if kind.is_none() {
                    // The block's name, when its header names one: later uses of it are not
                    // reported again.
                    if let Some(name) = text.split_whitespace().nth(1) {
                        let name = name.trim_end_matches('{');
                        if !name.is_empty()
                            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                        {
                            model.broken.push(name.to_string());
                        }
                    }
                }
                block = Some(OpenBlock {
                    kind,
                    start: offset,
                    header_span: Span::new(offset, brace + 1),
                    title: text.to_string(),
                });
            }
            Piece::Close { at } => {
                if nested > 0 {
                    nested -= 1;
                } else if let Some(open) = block.take() {
                    finish_block(open, at + 1, &mut model);
                } else {
                    diagnostics.push(
                        Diagnostic::new(DiagnosticKind::UnmatchedBrace, Span::new(at, at + 1))
                            .with_hint("remove it, or open a block before it"),
                    );
                }
            }
        }
    }
    if let Some(open) = block.take() {
        let title: String = open
            .title
            .split_whitespace()
            .take(2)
            .collect::<Vec<_>>()
            .join(" ");
        diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::UnclosedBlock { block: title },
                open.header_span,
            )
            .with_hint("close it with `}`"),
        );
        finish_block(open, src.len(), &mut model);
    }
    if !seen_statement {
        diagnostics.push(missing_header(0, ""));
    }
    diagnostics.sort_by_key(|d| (d.span.start, d.span.end));
    Parsed {
        model: Some(model),
        diagnostics,
    }
}

/// Whether any statement other than the header has been placed in the model.
fn seen_statement_flag(model: &Model) -> bool {
    model.declaration.is_some()
        || !model.params.is_empty()
        || !model.plants.is_empty()
        || !model.bond_graphs.is_empty()
        || !model.chains.is_empty()
        || !model.steps.is_empty()
}

fn missing_header(offset: usize, text: &str) -> Diagnostic {
    let len = first_word(text).len().max(usize::from(!text.is_empty()));
    Diagnostic::new(
        DiagnosticKind::MissingHeader,
        Span::new(offset, offset + len),
    )
    .with_hint("start the file with the line `cauer 1`")
}

fn finish_block(open: OpenBlock, end: usize, model: &mut Model) {
    match open.kind {
        Some(BlockKind::BondGraph(mut g)) => {
            g.span = Span::new(open.start, end);
            model.bond_graphs.push(g);
        }
        Some(BlockKind::Chain(mut c)) => {
            c.span = Span::new(open.start, end);
            model.chains.push(c);
        }
        None => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_cuts_statements_and_blocks() {
        let src = "a 1; b 2 # c ; d\nchain x { series 1 ; shunt 2 }\nmodel m \"t; {x}\"";
        let (pieces, diags) = split(src);
        assert!(diags.is_empty());
        let texts: Vec<String> = pieces
            .iter()
            .map(|p| match p {
                Piece::Statement { text, .. } => text.to_string(),
                Piece::Open { text, .. } => format!("{text} {{"),
                Piece::Close { .. } => "}".into(),
            })
            .collect();
        assert_eq!(
            texts,
            [
                "a 1",
                "b 2",
                "chain x {",
                "series 1",
                "shunt 2",
                "}",
                "model m \"t; {x}\""
            ]
        );
        // Offsets point into the file.
        let Piece::Statement { text, offset } = pieces[1] else {
            panic!()
        };
        assert_eq!(&src[offset..offset + text.len()], "b 2");
    }

    #[test]
    fn a_small_model_parses() {
        let src = "cauer 1\nmodel m \"title\"\nparam J = 2 kg*m^2\nparam K -> inf N*m/rad\n\
                   bondgraph g domain rotational {\n Se T\n I Ji = J\n 1 w\n bond T -> w as b1\n \
                   bond w -> Ji\n port p1 = b1\n}\nchain c { shunt unknown Y ; series 2 + J*s }\n\
                   derive tmatrix of c\nreduce Y to order 2 method balanced as Yr\n";
        let parsed = parse(src);
        assert_eq!(parsed.diagnostics, vec![], "{:?}", parsed.diagnostics);
        let model = parsed.model.unwrap();
        assert_eq!(model.header.unwrap().version, "1");
        assert_eq!(model.declaration.unwrap().title.as_deref(), Some("title"));
        assert_eq!(model.params.len(), 2);
        assert_eq!(model.params[1].binding, Binding::Limit);
        assert_eq!(model.params[0].unit.as_ref().unwrap().to_string(), "kg*m^2");
        let g = &model.bond_graphs[0];
        assert_eq!(g.elements.len(), 2);
        assert_eq!(g.junctions.len(), 1);
        assert_eq!(g.bonds.len(), 2);
        assert_eq!(g.bonds[0].name.as_ref().unwrap().name, "b1");
        assert_eq!(g.ports[0].bond.name, "b1");
        assert_eq!(model.chains[0].sections.len(), 2);
        assert_eq!(model.steps.len(), 2);
        assert!(matches!(
            model.steps[1].kind,
            StepKind::Reduce {
                order: 2,
                method: Some(ReductionMethod::Balanced),
                ..
            }
        ));
    }

    #[test]
    fn a_brace_may_open_on_the_next_line() {
        let src = "cauer 1\nchain c domain rotational\n{\n  series 1\n}\nbondgraph g\n";
        let parsed = parse(src);
        let codes: Vec<&str> = parsed.diagnostics.iter().map(|d| d.code()).collect();
        // The chain opens on the next line; the bond graph never opens.
        assert_eq!(codes, ["E001"]);
        assert_eq!(parsed.model.unwrap().chains[0].sections.len(), 1);
    }

    #[test]
    fn every_bad_statement_is_reported() {
        let src = "cauer 1\nparam = 3\nparam b = 2 *\nbnod x -> y\nparam ok = 1\n";
        let parsed = parse(src);
        let codes: Vec<&str> = parsed.diagnostics.iter().map(|d| d.code()).collect();
        assert_eq!(codes, ["E001", "E001", "E007"]);
        assert_eq!(parsed.model.unwrap().params.len(), 1);
    }
}
