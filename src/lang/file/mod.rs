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

mod build;
use build::Builder;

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
pub(crate) const STATEMENT_KEYWORDS: &[&str] = &[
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
pub(crate) fn usage(keyword: &str) -> Option<&'static str> {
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
        "realize" => "write `realize NAME [form F] [domain D] [option = value] [as RESULT]`, or `realize NAME two_port source = R1 load = R2 [domain D] [as RESULT]` for a ladder between two terminations",
        "plot" => "write `plot bode|nyquist|step|poles NAME...`",
        "simulate" => "write `simulate SCENARIO`",
        "compare" => "write `compare NAME with report.KEY`, as in `compare Za with report.eq44`",
        "fit" => "write `fit NAME from \"FILE\" [order N | tol E] [passive] [as RESULT]`",
        _ => return None,
    })
}

/// The grammar rule that parses a whole statement starting with the keyword `word`: the one rule
/// of its kind for the declarations and sections (most of a large file's lines), so that pest does
/// not try the alternatives of `statement` in order; `statement_input` for the steps. The
/// diagnostics are the same either way: every other alternative fails on its first keyword,
/// before the place of the error.
fn statement_rule(word: &str) -> Rule {
    match word {
        "cauer" => Rule::header_input,
        "model" => Rule::model_input,
        "param" => Rule::param_input,
        "plant" => Rule::plant_input,
        "bond" => Rule::bond_input,
        "port" => Rule::port_input,
        "unknown" => Rule::unknown_input,
        "Se" | "Sf" | "R" | "C" | "I" | "TF" | "GY" | "MTF" | "MGY" => Rule::element_input,
        "0" | "1" => Rule::junction_input,
        "series" => Rule::series_input,
        "shunt" => Rule::shunt_input,
        "tf" => Rule::tf_input,
        "gy" => Rule::gy_input,
        "chain" => Rule::subchain_input,
        _ => Rule::statement_input,
    }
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
        realize_option | two_port_option => "an option".into(),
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
        kw_two_port => "`two_port`".into(),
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
    match BgParser::parse(statement_rule(word), text) {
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
mod tests;
