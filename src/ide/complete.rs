//! Completion: the words that may come at the cursor, from the language's tables.
//!
//! At the start of a statement: the statement keywords of the block the cursor is in (the
//! parser's keyword list with its usage texts; the steps from
//! [`crate::model::statements::STATEMENTS`] with their syntax and summary). After a word that
//! takes one of a few words (`method`, `form`, `domain`, `derive`, `plot`, `simulate`,
//! `check`): those words, from the tables of methods, forms, domains, scenarios and the
//! statements' syntax. Elsewhere: the names in scope, the built-in functions and the options
//! of the statement. No label is offered twice.

use super::symbols::SymbolKind;
use super::Analysis;
use crate::lang::builtins;
use crate::methods::{Named, RealizationMethod, ReductionMethod};
use crate::model::statements::STATEMENTS;
use serde::Serialize;

/// What a completion item is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CompletionKind {
    /// A statement keyword.
    Keyword,
    /// A name declared in the model.
    Name(SymbolKind),
    /// A built-in function.
    Function,
    /// A named option or one of its words.
    Option,
}

/// One completion item.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Completion {
    /// The text to insert.
    pub label: String,
    /// What it is.
    pub kind: CompletionKind,
    /// A short detail (a syntax, a unit).
    pub detail: String,
    /// A longer description (Markdown), possibly empty.
    pub documentation: String,
}

/// The block a place is in.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Block {
    Top,
    Graph(String),
    Chain(String),
}

/// The innermost `{` block open at `offset`, by the braces outside comments before it.
fn block_at(src: &str, offset: usize) -> Block {
    let mut open: Option<usize> = None;
    let mut line_start = 0;
    for line in src[..offset].split_inclusive('\n') {
        let code = line.split('#').next().unwrap_or("");
        for (k, c) in code.char_indices() {
            match c {
                '{' => open = Some(line_start + k),
                '}' => open = None,
                _ => {}
            }
        }
        line_start += line.len();
    }
    let Some(at) = open else {
        return Block::Top;
    };
    let head_start = src[..at].rfind('\n').map_or(0, |k| k + 1);
    let mut words = src[head_start..at].split_whitespace();
    match (words.next(), words.next()) {
        (Some("bondgraph"), Some(name)) => Block::Graph(name.to_string()),
        (Some("chain"), Some(name)) => Block::Chain(name.to_string()),
        _ => Block::Top,
    }
}

/// Where a keyword may stand.
fn keyword_block(word: &str) -> [bool; 3] {
    // [top, graph, chain]
    match word {
        "chain" => [true, false, true],
        "series" | "shunt" | "tf" | "gy" => [false, false, true],
        "cauer" | "model" | "param" | "plant" | "bondgraph" => [true, false, false],
        w if STATEMENTS
            .iter()
            .any(|s| s.keyword.split(' ').next() == Some(w)) =>
        {
            [true, false, false]
        }
        _ => [false, true, false],
    }
}

fn item(label: &str, kind: CompletionKind, detail: &str, doc: &str) -> Completion {
    Completion {
        label: label.to_string(),
        kind,
        detail: detail.to_string(),
        documentation: doc.to_string(),
    }
}

/// The completion items at byte `offset`.
pub fn complete(a: &Analysis, offset: usize) -> Vec<Completion> {
    let src = a.source.as_str();
    let mut offset = offset.min(src.len());
    while !src.is_char_boundary(offset) {
        offset -= 1;
    }
    let start = src[..offset].rfind(['\n', ';', '{']).map_or(0, |k| k + 1);
    let prefix = &src[start..offset];
    let words: Vec<&str> = prefix.split_whitespace().collect();
    let typing = !prefix.ends_with(char::is_whitespace) && !words.is_empty();
    // The words before the one being typed.
    let before = if typing {
        &words[..words.len() - 1]
    } else {
        &words[..]
    };
    let mut out = Vec::new();
    let block = block_at(src, offset);
    if before.is_empty() {
        keywords(&block, &mut out);
    } else if !after_word(before, &mut out) {
        names(a, &block, before, offset, &mut out);
    }
    let mut seen = std::collections::HashSet::new();
    out.retain(|c| seen.insert(c.label.clone()));
    out
}

fn keywords(block: &Block, out: &mut Vec<Completion>) {
    let col = match block {
        Block::Top => 0,
        Block::Graph(_) => 1,
        Block::Chain(_) => 2,
    };
    for st in STATEMENTS.iter().filter(|_| col == 0) {
        // A keyword with the user's word inside (`realize FUNCTION two_port`) completes as its
        // first word.
        let label = if st.syntax.starts_with(st.keyword) {
            st.keyword
        } else {
            st.keyword.split(' ').next().unwrap_or(st.keyword)
        };
        out.push(item(label, CompletionKind::Keyword, st.syntax, st.summary));
    }
    for &w in crate::lang::statement_keywords() {
        if keyword_block(w)[col] {
            let usage = crate::lang::statement_usage(w).unwrap_or("");
            out.push(item(w, CompletionKind::Keyword, usage, ""));
        }
    }
}

/// The words after a word that takes one of a few; `false` when the previous word is none of
/// those.
fn after_word(before: &[&str], out: &mut Vec<Completion>) -> bool {
    let last = *before.last().unwrap_or(&"");
    let first = before[0];
    let opt = |name: &str| item(name, CompletionKind::Option, "", "");
    match last {
        "method" => out.extend(ReductionMethod::NAMES.iter().map(|(n, _)| opt(n))),
        "form" if first == "realize" => {
            out.extend(RealizationMethod::NAMES.iter().map(|(n, _)| opt(n)))
        }
        "form" => out.extend(
            crate::twoport::Form::ALL
                .iter()
                .map(|f| item(f.name(), CompletionKind::Option, f.title(), "")),
        ),
        "domain" => out.extend(
            crate::lang::ast::Domain::ALL
                .iter()
                .map(|d| opt(d.keyword())),
        ),
        "simulate" => out.extend(
            builtins::SCENARIOS
                .iter()
                .map(|s| item(s.name, CompletionKind::Option, "", s.doc)),
        ),
        "=" if first == "plant" => out.extend(
            builtins::PLANTS
                .iter()
                .map(|p| item(p.name, CompletionKind::Function, "", p.doc)),
        ),
        _ if before.len() == 1 => {
            // The alternatives after a statement's first word, from its syntax
            // (`derive tmatrix|state|causality ...`, `plot bode|nyquist|...`, `check passivity`).
            // Only words when every statement of that first word continues with a word; when
            // some continue with a name (`reduce NAME to ...` beside `reduce state of ...`),
            // the words are offered with the names.
            let mut only_words = false;
            let mut names_too = false;
            for st in STATEMENTS.iter() {
                let mut syntax = st.syntax.split(' ');
                if syntax.next() == Some(first) {
                    match syntax.next().filter(|w| {
                        w.chars()
                            .all(|c| c.is_ascii_lowercase() || c == '|' || c == '_')
                    }) {
                        Some(next) => {
                            only_words = true;
                            for alt in next.split('|') {
                                out.push(item(alt, CompletionKind::Option, st.syntax, st.summary));
                            }
                        }
                        None => names_too = true,
                    }
                }
            }
            return only_words && !names_too;
        }
        _ => return false,
    }
    true
}

fn names(a: &Analysis, block: &Block, before: &[&str], offset: usize, out: &mut Vec<Completion>) {
    let scope = match block {
        Block::Graph(g) | Block::Chain(g) => Some(g.as_str()),
        Block::Top => None,
    };
    let first = before[0];
    // A step sees the results of the steps before it only.
    let step_here = a
        .model
        .as_ref()
        .and_then(|m| m.steps.iter().position(|s| s.span.end >= offset));
    for s in a.index.visible(scope) {
        if s.kind == SymbolKind::Model {
            continue;
        }
        if let (Some(k), Some(here)) = (s.step, step_here) {
            if k >= here {
                continue;
            }
        }
        let decl = a.text(s.span).lines().next().unwrap_or("").trim();
        out.push(item(
            &s.name,
            CompletionKind::Name(s.kind),
            s.kind.describe(),
            decl,
        ));
    }
    if matches!(block, Block::Top) {
        for f in builtins::FUNCTIONS {
            out.push(item(f.name, CompletionKind::Function, "", f.doc));
        }
    }
    if first == "realize" && before.len() == 2 {
        out.push(item(
            "two_port",
            CompletionKind::Keyword,
            "realize FUNCTION two_port source = R1 load = R2",
            "the function is the transfer V2/Es of a doubly terminated ladder",
        ));
    }
    let options: &[builtins::StepOption] = match first {
        "realize" if before.contains(&"two_port") => builtins::TWO_PORT_OPTIONS,
        "realize" => builtins::REALIZE_OPTIONS,
        "reduce" => builtins::REDUCE_OPTIONS,
        _ => &[],
    };
    let last = *before.last().unwrap_or(&"");
    for o in options {
        if last == "=" && before.len() >= 2 && before[before.len() - 2] == o.name {
            out.clear();
            out.extend(
                o.words
                    .iter()
                    .map(|w| item(w, CompletionKind::Option, o.name, o.doc)),
            );
            return;
        }
        out.push(item(o.name, CompletionKind::Option, o.unit, o.doc));
    }
    if first == "plot" {
        for o in builtins::PLOT_OPTIONS {
            out.push(item(o.name, CompletionKind::Option, o.unit, o.doc));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(src: &str, at: &str) -> Vec<String> {
        let a = Analysis::new("m.bg", src);
        let offset = src.find(at).unwrap() + at.len();
        complete(&a, offset).into_iter().map(|c| c.label).collect()
    }

    const SRC: &str = "cauer 1\nparam m = 2 kg\nbondgraph g domain translational {\n  Se F\n  \
                       1 v\n  I M = m\n  bond F -> v ; bond v -> M\n  \n}\nparam Z = 1/s\n\
                       realize Z form  domain electrical as N\nreduce Z to order 1 method \n\n";

    #[test]
    fn statements_by_block_from_the_tables() {
        let top = labels(SRC, "param Z = 1/s\n");
        for w in [
            "param",
            "bondgraph",
            "realize",
            "check passivity",
            "reduce state of",
        ] {
            assert!(top.contains(&w.to_string()), "{w}: {top:?}");
        }
        assert!(!top.contains(&"bond".to_string()));
        let inside = labels(SRC, "bond v -> M\n  ");
        for w in ["bond", "port", "Se", "MGY", "0", "unknown"] {
            assert!(inside.contains(&w.to_string()), "{w}: {inside:?}");
        }
        assert!(!inside.contains(&"param".to_string()));
        let mut sorted = top.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), top.len(), "nothing twice");
    }

    #[test]
    fn names_in_scope_and_option_words() {
        let in_bond = labels(SRC, "bond F -> ");
        for w in ["F", "v", "M", "m"] {
            assert!(in_bond.contains(&w.to_string()), "{w}: {in_bond:?}");
        }
        let forms = labels(SRC, "realize Z form ");
        assert!(forms.contains(&"foster1".to_string()), "{forms:?}");
        let methods = labels(SRC, "method ");
        assert!(methods.contains(&"balanced".to_string()), "{methods:?}");
        let derive = labels("cauer 1\nderive ", "derive ");
        assert_eq!(derive, ["tmatrix", "state", "causality"]);
        // `reduce` continues with a name or with the word `state`: both are offered.
        let reduce = labels(SRC, "reduce ");
        assert!(
            reduce.contains(&"state".to_string()) && reduce.contains(&"Z".to_string()),
            "{reduce:?}"
        );
        let realize = labels(SRC, "realize ");
        assert!(realize.contains(&"Z".to_string()) && realize.contains(&"kt".to_string()));
        assert!(
            !realize.contains(&"N".to_string()),
            "a later result: {realize:?}"
        );
    }
}
