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
//! A syntax error ends the parse of its statement, so the functions here return the whole
//! [`Diagnostic`] (with its secondary labels) by value rather than boxed: the size of the error
//! costs nothing on the path that succeeds, hence `clippy::result_large_err` is allowed.
//!
//! # References
//! - V. R. Pratt, "Top down operator precedence", POPL 1973.

#![allow(clippy::result_large_err)]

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

/// The deepest nesting accepted in one piece of text: open parentheses at once, and the length
/// of one chain of `^` (which associates to the right, so each `^` nests) or of consecutive unary
/// minus signs. These bound the recursion of pest and of the conversion below.
pub const MAX_DEPTH: usize = 64;

/// The deepest syntax tree accepted for one expression, counting every operator node. Long runs
/// of `+` and `*` are built as balanced trees (`balanced`), so a written-out polynomial of
/// 20,000 terms is about 30 levels deep and fits; what nests is a run of `-` or `/` alone
/// (`1-1-...-1` of `n` terms is `n - 1` levels deep). This bounds the recursion of every pass over
/// the tree (printing, unit checks, evaluation) and is checked while the tree is built, so that
/// no deeper tree ever exists. The cost of the evaluation is bounded by the limits on its results
/// (`cauer::limits::MAX_DEGREE`, `MAX_TERMS`, `MAX_COEFFICIENT_BITS`), not by the operators.
pub const MAX_TREE_DEPTH: usize = 1000;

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

/// Rejects text whose nesting could exhaust the stack of pest's recursive descent: more than
/// [`MAX_DEPTH`] open parentheses at once, a chain of more than [`MAX_DEPTH`] `^` operators
/// (`a^b^c^...`; the `^` of separate terms such as `s^2 + s^3` do not add up), or more than
/// [`MAX_DEPTH`] consecutive minus signs. Strings (`"..."`) are skipped. `offset` is added to the
/// reported span. Long chains of the left-associative operators are bounded by
/// [`MAX_TREE_DEPTH`] while the tree is built instead.
pub(crate) fn check_depth(text: &str, offset: usize) -> Result<(), Diagnostic> {
    // The length of the current `^` chain, one entry per open parenthesis (the outermost first).
    let mut carets: Vec<usize> = vec![0];
    let mut minus_run = 0usize;
    // Whether the previous significant character ends an operand (so a `-` is binary).
    let mut after_operand = false;
    let mut in_string = false;
    for (i, c) in text.char_indices() {
        if in_string {
            in_string = c != '"';
            continue;
        }
        if c.is_whitespace() {
            continue;
        }
        let too_deep = match c {
            '"' => {
                in_string = true;
                false
            }
            '(' => {
                carets.push(0);
                carets.len() - 1 > MAX_DEPTH
            }
            ')' => {
                if carets.len() > 1 {
                    carets.pop();
                }
                false
            }
            '^' => {
                let top = carets
                    .last_mut()
                    .expect("the outermost level is never popped");
                *top += 1;
                *top > MAX_DEPTH
            }
            '-' if !after_operand => {
                minus_run += 1;
                minus_run > MAX_DEPTH
            }
            // A binary operator, a comma or `=` ends the `^` chain of its level.
            '+' | '-' | '*' | '/' | ',' | '=' => {
                if let Some(top) = carets.last_mut() {
                    *top = 0;
                }
                false
            }
            _ => false,
        };
        if c != '-' || after_operand {
            minus_run = 0;
        }
        after_operand = c.is_alphanumeric() || matches!(c, '_' | '.' | ')' | '"');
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

/// The diagnostic of a tree deeper than [`MAX_TREE_DEPTH`], at the operator that crossed it.
fn too_long(span: Span) -> Diagnostic {
    Diagnostic::new(
        DiagnosticKind::TooLong {
            limit: MAX_TREE_DEPTH,
        },
        span,
    )
    .with_hint(format!(
        "a run of `-` or `/` without a `+` or `*` between nests one level an operator: write \
         `a - (b + c + ...)`, or split the expression with intermediate parameters; the limit \
         ({MAX_TREE_DEPTH} nested operators, `cauer::lang::MAX_TREE_DEPTH`) bounds the \
         recursion of every later pass"
    ))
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
        Some(pair) if pair.as_rule() == Rule::expr => build_expr(pair, 0).map_err(|d| vec![d]),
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

/// A subtree with its depth (operator nodes on the longest path), or the diagnostic of a tree
/// that grew deeper than [`MAX_TREE_DEPTH`] (its parts are dropped as soon as they are made, so
/// no tree deeper than the limit is ever built).
type Built = Result<(Expr, usize), Diagnostic>;

/// Builds an expression from an `expr` pair; spans are shifted by `offset`. Fails with a located
/// diagnostic when the tree would be deeper than [`MAX_TREE_DEPTH`].
pub(crate) fn build_expr(pair: Pair<'_, Rule>, offset: usize) -> Result<Expr, Diagnostic> {
    build_expr_depth(pair, offset).map(|(e, _)| e)
}

fn build_expr_depth(pair: Pair<'_, Rule>, offset: usize) -> Built {
    let mut items: Vec<Pair<'_, Rule>> = pair.into_inner().collect();
    // A lone primary (a number, a name, a call, a parenthesized expression: most values in a
    // model) is built directly; the runs below would make the same node.
    if items.len() == 1 && items[0].as_rule() != Rule::neg {
        if let Some(primary) = items.pop() {
            return build_primary(primary, offset);
        }
    }
    // The operands of `+ -` at this level, with the operator before each (none before the
    // first); the operands of `* /` within each of them likewise. Parentheses are nested pairs,
    // so this level's sequence is flat.
    let mut terms = Vec::new();
    for (op, term) in split_run(items, [Rule::add, Rule::sub]) {
        let mut factors = Vec::new();
        for (fop, factor) in split_run(term, [Rule::mul, Rule::div]) {
            factors.push((fop, build_factor(factor, offset)?));
        }
        terms.push((op, balanced(factors, offset)?));
    }
    balanced(terms, offset)
}

/// A run of pairs cut at the operators `ops`: each operand with the operator before it.
type Run<'i> = Vec<(Option<Pair<'i, Rule>>, Vec<Pair<'i, Rule>>)>;

fn split_run(items: Vec<Pair<'_, Rule>>, ops: [Rule; 2]) -> Run<'_> {
    let mut runs: Run<'_> = vec![(None, vec![])];
    for item in items {
        if ops.contains(&item.as_rule()) {
            runs.push((Some(item), vec![]));
        } else if let Some(last) = runs.last_mut() {
            last.1.push(item);
        }
    }
    runs
}

/// A run shorter than this is built left-deep, as written (`a + b + c` is `(a + b) + c`); a
/// longer one is split at its `+` or `*` nearest the middle, recursively (see [`balanced`]).
const LEFT_DEEP_RUN: usize = 32;

/// One operand of `* /`: unary minus and `^` (which bind tighter), by pest's Pratt parser; their
/// nesting is bounded by [`MAX_DEPTH`] (checked on the text before).
fn build_factor(items: Vec<Pair<'_, Rule>>, offset: usize) -> Built {
    pratt()
        .map_primary(|primary| build_primary(primary, offset))
        .map_prefix(|op, operand| {
            let (operand, depth) = operand?;
            let span = span_of(&op, offset).to(operand.span);
            if depth + 1 > MAX_TREE_DEPTH {
                return Err(too_long(span_of(&op, offset)));
            }
            Ok((
                Expr {
                    kind: ExprKind::Unary {
                        op: UnaryOp::Neg,
                        operand: Box::new(operand),
                    },
                    span,
                },
                depth + 1,
            ))
        })
        .map_infix(|lhs, op, rhs| {
            let (lhs, dl) = lhs?;
            let (rhs, dr) = rhs?;
            binary(lhs, dl, &op, rhs, dr, offset)
        })
        .parse(items.into_iter())
}

/// The node `lhs op rhs` with its depth, or the diagnostic of a tree deeper than
/// [`MAX_TREE_DEPTH`].
fn binary(lhs: Expr, dl: usize, op: &Pair<'_, Rule>, rhs: Expr, dr: usize, offset: usize) -> Built {
    let depth = dl.max(dr) + 1;
    if depth > MAX_TREE_DEPTH {
        return Err(too_long(span_of(op, offset)));
    }
    let op = match op.as_rule() {
        Rule::add => BinaryOp::Add,
        Rule::sub => BinaryOp::Sub,
        Rule::mul => BinaryOp::Mul,
        Rule::div => BinaryOp::Div,
        _ => BinaryOp::Pow,
    };
    let span = lhs.span.to(rhs.span);
    Ok((
        Expr {
            kind: ExprKind::Binary {
                op,
                lhs: Box::new(lhs),
                rhs: Box::new(rhs),
            },
            span,
        },
        depth,
    ))
}

/// Built operands of one precedence level, each with the operator before it.
type Operands<'i> = Vec<(Option<Pair<'i, Rule>>, (Expr, usize))>;

/// Joins a run of operands of one precedence level (`+ -` or `* /`; the operator before each,
/// none before the first). A short run is left-deep, as written. A long one is split at its
/// `+` (or `*`) nearest the middle: `a - b + c - d` is `(a - b) + (c - d)`, exactly the same value,
/// with every node still a piece of the source text; so a written-out polynomial of 20,000 terms
/// is a tree about 30 levels deep, and every later pass (unit checks, evaluation, printing)
/// recurses that deep rather than 20,000 levels. A run of `-` (or `/`) alone has no such
/// split and nests as written, within [`MAX_TREE_DEPTH`].
fn balanced(run: Operands<'_>, offset: usize) -> Built {
    let at = |i: usize| run[i].0.as_ref().map(|p| p.as_rule());
    let split = if run.len() < LEFT_DEEP_RUN {
        None
    } else {
        let mid = run.len() / 2;
        (1..run.len())
            .filter(|&i| matches!(at(i), Some(Rule::add | Rule::mul)))
            .min_by_key(|&i| i.abs_diff(mid))
    };
    match split {
        Some(k) => {
            let mut run = run;
            let mut right = run.split_off(k);
            let op = right[0].0.take().expect("a split is at an operator");
            let (lhs, dl) = balanced(run, offset)?;
            let (rhs, dr) = balanced(right, offset)?;
            binary(lhs, dl, &op, rhs, dr, offset)
        }
        None => {
            let mut items = run.into_iter();
            let Some((_, (mut acc, mut depth))) = items.next() else {
                return Ok((
                    Expr {
                        kind: ExprKind::Number(String::new()),
                        span: Span::new(offset, offset),
                    },
                    0,
                ));
            };
            for (op, (rhs, dr)) in items {
                let Some(op) = op else { continue };
                (acc, depth) = binary(acc, depth, &op, rhs, dr, offset)?;
            }
            Ok((acc, depth))
        }
    }
}

fn build_primary(pair: Pair<'_, Rule>, offset: usize) -> Built {
    let span = span_of(&pair, offset);
    match pair.as_rule() {
        Rule::number => Ok((
            Expr {
                kind: ExprKind::Number(pair.as_str().to_string()),
                span,
            },
            0,
        )),
        Rule::dotted => Ok((
            Expr {
                kind: ExprKind::Name(build_path(pair, offset)),
                span,
            },
            0,
        )),
        Rule::paren => {
            let inner = pair
                .into_inner()
                .find(|p| p.as_rule() == Rule::expr)
                .map(|p| build_expr_depth(p, offset));
            match inner {
                Some(built) => {
                    let (mut e, depth) = built?;
                    e.span = span;
                    Ok((e, depth))
                }
                // The grammar guarantees an inner expression; an empty name keeps this total.
                None => Ok((
                    Expr {
                        kind: ExprKind::Number(String::new()),
                        span,
                    },
                    0,
                )),
            }
        }
        Rule::call => {
            let mut callee = None;
            let mut args = Vec::new();
            let mut depth = 0;
            for inner in pair.into_inner() {
                match inner.as_rule() {
                    Rule::dotted => callee = Some(build_path(inner, offset)),
                    Rule::expr => {
                        let (value, d) = build_expr_depth(inner, offset)?;
                        depth = depth.max(d);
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
                                Rule::expr => {
                                    let (v, d) = build_expr_depth(part, offset)?;
                                    depth = depth.max(d);
                                    value = Some(v);
                                }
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
            if depth + 1 > MAX_TREE_DEPTH {
                return Err(too_long(span));
            }
            Ok((
                Expr {
                    kind: ExprKind::Call { callee, args },
                    span,
                },
                depth + 1,
            ))
        }
        // Unreachable by the grammar; an empty literal keeps the conversion total.
        _ => Ok((
            Expr {
                kind: ExprKind::Number(String::new()),
                span,
            },
            0,
        )),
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
        // A chain of `^` nests; separate powers do not add up.
        let tower = vec!["s"; 100].join("^");
        assert_eq!(
            show(&tower),
            "error: expression nests deeper than 64 levels"
        );
        let flat: Vec<String> = (0..33).map(|k| format!("(a{k})*s^{k}")).collect();
        assert!(parse_expr(&flat.join("+")).is_ok());
        let flat: Vec<String> = (0..300).map(|k| format!("{k}*s^{k}")).collect();
        assert!(parse_expr(&flat.join(" - ")).is_ok());
        // `->`, `^-` and a binary minus after a power.
        assert!(parse_expr(&vec!["s^-2"; 100].join("-")).is_ok());
    }

    #[test]
    fn long_chains_are_an_error_not_a_crash() {
        for op in ["-", "/"] {
            let long = vec!["1"; 20_000].join(op);
            assert_eq!(
                show(&long),
                "error: expression chains more than 1000 operators",
                "{op}"
            );
        }
        let long = vec!["s"; 1002].join("-");
        let d = &parse_expr(&long).unwrap_err()[0];
        // The operator that crossed the limit is the 1001st `-`, at byte 2 * 1001 - 1.
        assert_eq!(d.span, Span::new(2001, 2002));
        // 1000 operators are accepted.
        let ok = vec!["s"; 1001].join("-");
        assert!(parse_expr(&ok).is_ok());
        // Depth adds up through parentheses and calls.
        let inner = vec!["1"; 600].join("/");
        let nested = format!("({inner}) + ({inner})*f({inner}) + 2");
        assert!(parse_expr(&nested).is_ok());
        let nested = format!("({inner}) / {inner}");
        assert_eq!(
            show(&nested),
            "error: expression chains more than 1000 operators"
        );
    }

    #[test]
    fn long_sums_and_products_are_balanced() {
        // Short runs are built as written.
        assert_eq!(show("a+b-c+d"), "(+ (- (+ a b) c) d)");
        // A written-out polynomial of 20,000 terms, signs mixed, is a shallow tree.
        let terms: Vec<String> = (0..20_000).map(|k| format!("{k}*s^{}", k % 7)).collect();
        let mut text = terms[0].clone();
        for (k, t) in terms.iter().enumerate().skip(1) {
            text.push_str(if k % 3 == 0 { " - " } else { " + " });
            text.push_str(t);
        }
        let e = parse_expr(&text).expect("parses");
        fn depth(e: &Expr) -> usize {
            match &e.kind {
                ExprKind::Binary { lhs, rhs, .. } => 1 + depth(lhs).max(depth(rhs)),
                ExprKind::Unary { operand, .. } => 1 + depth(operand),
                _ => 0,
            }
        }
        assert!(depth(&e) < 80, "depth {}", depth(&e));
        assert_eq!(e.span, Span::new(0, text.len()));
        // The printed tree parses to the same tree.
        let again = parse_expr(&e.to_string()).expect("parses");
        assert_eq!(sexp(&again), sexp(&e));
        // Products likewise; `-` alone still nests.
        assert!(parse_expr(&vec!["s"; 20_000].join("*")).is_ok());
        assert!(parse_expr(&vec!["s"; 20_000].join("+")).is_ok());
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
