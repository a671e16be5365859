//! The pest parser of the `.bg` language and the conversion of its pairs into the syntax tree.
//!
//! The grammar lives in `grammar/cauer.pest`. Operator precedence is resolved with pest's Pratt
//! parser, loosest first: `+ -` (left), `* /` (left), unary `-`, `^` (right). So `-s^2` is
//! `-(s^2)`, `a/b/c` is `(a/b)/c` and `2^3^2` is `2^(3^2)`.
//!
//! The parser never panics on any input: before pest sees a piece of text, [`check_depth`]
//! rejects nesting deeper than [`MAX_DEPTH`] (parentheses, chains of `^` or of unary minus), so
//! that neither pest nor the recursive conversion below can exhaust the stack.
//!
//! # References
//! - V. R. Pratt, "Top down operator precedence", POPL 1973.

use super::ast::{Argument, BinaryOp, Expr, ExprKind, Ident, Path, Span, UnaryOp};
use super::diagnostic::{Diagnostic, DiagnosticKind};
use pest::iterators::Pair;
use pest::pratt_parser::{Assoc, Op, PrattParser};
use pest::Parser;
use std::sync::OnceLock;

/// The parser generated from the grammar.
#[derive(pest_derive::Parser)]
#[grammar = "../grammar/cauer.pest"]
pub(crate) struct BgParser;

/// The deepest nesting of parentheses, `^` chains or unary minus chains accepted in one piece of
/// text.
pub const MAX_DEPTH: usize = 64;

fn pratt() -> &'static PrattParser<Rule> {
    static PRATT: OnceLock<PrattParser<Rule>> = OnceLock::new();
    PRATT.get_or_init(|| {
        PrattParser::new()
            .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
            .op(Op::infix(Rule::mul, Assoc::Left) | Op::infix(Rule::div, Assoc::Left))
            .op(Op::prefix(Rule::neg))
            .op(Op::infix(Rule::pow, Assoc::Right))
    })
}

/// Rejects text whose nesting could exhaust the stack: more than [`MAX_DEPTH`] open parentheses
/// at once, `^` operators or consecutive minus signs. `offset` is added to the reported span.
pub(crate) fn check_depth(text: &str, offset: usize) -> Result<(), Diagnostic> {
    let mut parens = 0usize;
    let mut carets = 0usize;
    let mut minus_run = 0usize;
    for (i, c) in text.char_indices() {
        let too_deep = match c {
            '(' => {
                parens += 1;
                parens > MAX_DEPTH
            }
            ')' => {
                parens = parens.saturating_sub(1);
                false
            }
            '^' => {
                carets += 1;
                carets > MAX_DEPTH
            }
            '-' => {
                minus_run += 1;
                minus_run > MAX_DEPTH
            }
            _ => false,
        };
        if c != '-' && !c.is_whitespace() {
            minus_run = 0;
        }
        if too_deep {
            let span = Span::new(offset + i, offset + i + c.len_utf8());
            return Err(
                Diagnostic::new(DiagnosticKind::TooDeep { limit: MAX_DEPTH }, span)
                    .with_hint("split the expression with intermediate parameters"),
            );
        }
    }
    Ok(())
}

/// Describes a grammar rule in words, for "expected ..." messages.
pub(crate) fn describe_rule(rule: &Rule) -> String {
    match rule {
        Rule::expr
        | Rule::number
        | Rule::dotted
        | Rule::ident
        | Rule::call
        | Rule::paren
        | Rule::neg
        | Rule::named_arg => "an expression".into(),
        Rule::add | Rule::sub | Rule::mul | Rule::div | Rule::pow => "an operator".into(),
        Rule::lparen => "`(`".into(),
        Rule::rparen => "`)`".into(),
        Rule::comma => "`,`".into(),
        Rule::assign => "`=`".into(),
        Rule::EOI => "end of input".into(),
        other => format!("{other:?}").replace('_', " "),
    }
}

/// Describes what stands at byte `pos` of `text`: a word, a character, or the end of the input.
pub(crate) fn describe_found(text: &str, pos: usize) -> (String, usize) {
    let rest = text.get(pos..).unwrap_or("");
    let mut chars = rest.chars();
    match chars.next() {
        None => ("end of input".into(), 0),
        Some(c) if c.is_alphanumeric() || c == '_' || c == '.' => {
            let len: usize = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '.')
                .map(char::len_utf8)
                .sum();
            (format!("`{}`", &rest[..len]), len)
        }
        Some('\n') => ("end of line".into(), 1),
        Some(c) => (format!("`{c}`"), c.len_utf8()),
    }
}

/// Turns a pest error on `text` (which starts at byte `offset` of the file) into a diagnostic.
pub(crate) fn syntax_diagnostic(
    error: &pest::error::Error<Rule>,
    text: &str,
    offset: usize,
    describe: fn(&Rule) -> String,
) -> Diagnostic {
    use pest::error::{ErrorVariant, InputLocation};
    let pos = match error.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((start, _)) => start,
    };
    let mut expected: Vec<String> = match &error.variant {
        ErrorVariant::ParsingError { positives, .. } => positives.iter().map(describe).collect(),
        ErrorVariant::CustomError { message } => vec![message.clone()],
    };
    // Keep the first occurrence of each description, in grammar order.
    let mut seen = std::collections::HashSet::new();
    expected.retain(|e| seen.insert(e.clone()));
    // An expression may start with `(`: saying both is noise.
    if expected.iter().any(|e| e == "an expression") {
        expected.retain(|e| e != "`(`" && e != "a name");
    }
    // A stable order reads best: what starts something, then operators, then the end.
    expected.sort_by_key(|e| match e.as_str() {
        "an expression" => 0,
        "an operator" => 1,
        "end of input" | "end of statement" => 3,
        _ => 2,
    });
    let (found, len) = describe_found(text, pos);
    Diagnostic::new(
        DiagnosticKind::Syntax { expected, found },
        Span::new(offset + pos, offset + pos + len),
    )
}

/// Parses `src` as a single expression.
pub(crate) fn parse_expr(src: &str) -> Result<Expr, Vec<Diagnostic>> {
    check_depth(src, 0).map_err(|d| vec![d])?;
    let mut pairs = BgParser::parse(Rule::expr_input, src).map_err(|e| {
        vec![syntax_diagnostic(&e, src, 0, describe_rule).with_hint(
            "an expression is made of numbers, names, calls `f(x, name = y)`, parentheses \
                 and the operators + - * / ^",
        )]
    })?;
    match pairs.next() {
        Some(pair) if pair.as_rule() == Rule::expr => Ok(build_expr(pair, 0)),
        _ => Err(vec![Diagnostic::new(
            DiagnosticKind::Syntax {
                expected: vec!["an expression".into()],
                found: "end of input".into(),
            },
            Span::new(0, 0),
        )]),
    }
}

fn span_of(pair: &Pair<'_, Rule>, offset: usize) -> Span {
    let s = pair.as_span();
    Span::new(s.start() + offset, s.end() + offset)
}

/// Builds an identifier from an `ident` pair.
pub(crate) fn build_ident(pair: Pair<'_, Rule>, offset: usize) -> Ident {
    Ident {
        name: pair.as_str().to_string(),
        span: span_of(&pair, offset),
    }
}

/// Builds a dotted name from a `dotted` pair.
pub(crate) fn build_path(pair: Pair<'_, Rule>, offset: usize) -> Path {
    let span = span_of(&pair, offset);
    let parts = pair
        .into_inner()
        .filter(|p| p.as_rule() == Rule::ident)
        .map(|p| build_ident(p, offset))
        .collect();
    Path { parts, span }
}

/// Builds an expression from an `expr` pair; spans are shifted by `offset`.
pub(crate) fn build_expr(pair: Pair<'_, Rule>, offset: usize) -> Expr {
    pratt()
        .map_primary(|primary| build_primary(primary, offset))
        .map_prefix(|op, operand| {
            let span = span_of(&op, offset).to(operand.span);
            Expr {
                kind: ExprKind::Unary {
                    op: UnaryOp::Neg,
                    operand: Box::new(operand),
                },
                span,
            }
        })
        .map_infix(|lhs, op, rhs| {
            let op = match op.as_rule() {
                Rule::add => BinaryOp::Add,
                Rule::sub => BinaryOp::Sub,
                Rule::mul => BinaryOp::Mul,
                Rule::div => BinaryOp::Div,
                _ => BinaryOp::Pow,
            };
            let span = lhs.span.to(rhs.span);
            Expr {
                kind: ExprKind::Binary {
                    op,
                    lhs: Box::new(lhs),
                    rhs: Box::new(rhs),
                },
                span,
            }
        })
        .parse(pair.into_inner())
}

fn build_primary(pair: Pair<'_, Rule>, offset: usize) -> Expr {
    let span = span_of(&pair, offset);
    match pair.as_rule() {
        Rule::number => Expr {
            kind: ExprKind::Number(pair.as_str().to_string()),
            span,
        },
        Rule::dotted => Expr {
            kind: ExprKind::Name(build_path(pair, offset)),
            span,
        },
        Rule::paren => {
            let inner = pair
                .into_inner()
                .find(|p| p.as_rule() == Rule::expr)
                .map(|p| build_expr(p, offset));
            match inner {
                Some(mut e) => {
                    e.span = span;
                    e
                }
                // The grammar guarantees an inner expression; an empty name keeps this total.
                None => Expr {
                    kind: ExprKind::Number(String::new()),
                    span,
                },
            }
        }
        Rule::call => {
            let mut callee = None;
            let mut args = Vec::new();
            for inner in pair.into_inner() {
                match inner.as_rule() {
                    Rule::dotted => callee = Some(build_path(inner, offset)),
                    Rule::expr => {
                        let value = build_expr(inner, offset);
                        args.push(Argument {
                            name: None,
                            span: value.span,
                            value,
                        });
                    }
                    Rule::named_arg => {
                        let arg_span = span_of(&inner, offset);
                        let mut name = None;
                        let mut value = None;
                        for part in inner.into_inner() {
                            match part.as_rule() {
                                Rule::ident => name = Some(build_ident(part, offset)),
                                Rule::expr => value = Some(build_expr(part, offset)),
                                _ => {}
                            }
                        }
                        if let Some(value) = value {
                            args.push(Argument {
                                name,
                                value,
                                span: arg_span,
                            });
                        }
                    }
                    _ => {}
                }
            }
            let callee = callee.unwrap_or(Path {
                parts: Vec::new(),
                span,
            });
            Expr {
                kind: ExprKind::Call { callee, args },
                span,
            }
        }
        // Unreachable by the grammar; an empty literal keeps the conversion total.
        _ => Expr {
            kind: ExprKind::Number(String::new()),
            span,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn show(src: &str) -> String {
        match parse_expr(src) {
            Ok(e) => sexp(&e),
            Err(d) => format!("error: {}", d[0].message()),
        }
    }

    /// A fully parenthesized rendering that makes the tree's shape visible.
    fn sexp(e: &Expr) -> String {
        match &e.kind {
            ExprKind::Number(t) => t.clone(),
            ExprKind::Name(p) => p.to_string(),
            ExprKind::Unary { operand, .. } => format!("(neg {})", sexp(operand)),
            ExprKind::Binary { op, lhs, rhs } => {
                format!("({} {} {})", op.symbol(), sexp(lhs), sexp(rhs))
            }
            ExprKind::Call { callee, args } => {
                let args: Vec<String> = args
                    .iter()
                    .map(|a| match &a.name {
                        Some(n) => format!("{n}={}", sexp(&a.value)),
                        None => sexp(&a.value),
                    })
                    .collect();
                format!("{callee}[{}]", args.join(" "))
            }
        }
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(show("-s^2"), "(neg (^ s 2))");
        assert_eq!(show("2^3^2"), "(^ 2 (^ 3 2))");
        assert_eq!(show("a/b/c"), "(/ (/ a b) c)");
        assert_eq!(show("a-b-c"), "(- (- a b) c)");
        assert_eq!(show("a + b*c"), "(+ a (* b c))");
        assert_eq!(show("(a + b)*c"), "(* (+ a b) c)");
        assert_eq!(show("-a*b"), "(* (neg a) b)");
        assert_eq!(show("a*-b"), "(* a (neg b))");
        assert_eq!(show("2^-1"), "(^ 2 (neg 1))");
        assert_eq!(show("(-s)^2"), "(^ (neg s) 2)");
        assert_eq!(show("B2 + Js*s + kh/s"), "(+ (+ B2 (* Js s)) (/ kh s))");
    }

    #[test]
    fn numbers_keep_their_text() {
        assert_eq!(show("2.63e18"), "2.63e18");
        assert_eq!(show("0.1"), "0.1");
        assert_eq!(show(".5"), ".5");
        assert_eq!(show("5E-3"), "5E-3");
        assert_eq!(show("1."), "1.");
    }

    #[test]
    fn names_and_calls() {
        assert_eq!(show("stern.stiffness"), "stern.stiffness");
        assert_eq!(show("natural(surface)"), "natural[surface]");
        assert_eq!(
            show("bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 2)"),
            "bandreject[tau1=0.1 tau2=5 alpha=6 n=2]"
        );
        assert_eq!(show("f()"), "f[]");
        assert_eq!(show("f(1, x = 2,)"), "f[1 x=2]");
        assert_eq!(
            show("hydro.control_surface(rho = 1010)"),
            "hydro.control_surface[rho=1010]"
        );
    }

    #[test]
    fn spans_are_byte_offsets() {
        let e = parse_expr("a + (b*c)").unwrap();
        assert_eq!(e.span, Span::new(0, 9));
        let ExprKind::Binary { lhs, rhs, .. } = &e.kind else {
            panic!("not a binary expression")
        };
        assert_eq!(lhs.span, Span::new(0, 1));
        // The parenthesized operand's span includes its parentheses.
        assert_eq!(rhs.span, Span::new(4, 9));
        let e = parse_expr("-x").unwrap();
        assert_eq!(e.span, Span::new(0, 2));
        let e = parse_expr("f(t = 1)").unwrap();
        let ExprKind::Call { args, .. } = &e.kind else {
            panic!("not a call")
        };
        assert_eq!(args[0].span, Span::new(2, 7));
        assert_eq!(args[0].name.as_ref().unwrap().span, Span::new(2, 3));
    }

    #[test]
    fn errors_say_what_was_expected() {
        assert_eq!(
            show("1 +"),
            "error: expected an expression, found end of input"
        );
        assert_eq!(
            show("1 2"),
            "error: expected an operator or end of input, found `2`"
        );
        assert_eq!(
            show("(a"),
            "error: expected an operator, `(` or `)`, found end of input"
        );
        assert_eq!(
            show(""),
            "error: expected an expression, found end of input"
        );
        assert_eq!(
            show("a $ b"),
            "error: expected an operator, `(` or end of input, found `$`"
        );
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert_eq!(show(&deep), "error: expression nests deeper than 64 levels");
        let minus = format!("{}1", "-".repeat(10_000));
        assert_eq!(
            show(&minus),
            "error: expression nests deeper than 64 levels"
        );
        let ok = format!("{}1{}", "(".repeat(60), ")".repeat(60));
        assert_eq!(show(&ok), "1");
    }

    #[test]
    fn display_round_trips() {
        for src in [
            "-s^2",
            "(-s)^2",
            "2^-1",
            "a - (b - c)",
            "(a/b)/c",
            "a/(b/c)",
            "(2^3)^2",
            "bandreject(tau1 = 0.1, n = 2) * natural(surface)",
            "-(a + b)",
        ] {
            let e = parse_expr(src).unwrap();
            let again = parse_expr(&e.to_string()).unwrap();
            assert_eq!(sexp(&e), sexp(&again), "{src} printed as {e}");
        }
    }
}
