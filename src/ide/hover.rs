//! Hover texts (Markdown): what a name, a keyword or a response under the cursor means.
//!
//! - a parameter: its declaration, its exact value and the nearest `f64`, its dimension and unit;
//! - an element: its constitutive law, its value and the quantity it stands for in its domain;
//! - a plant: the built-in's description and its outputs with their computed values;
//! - the response of a `synthesize` step (`flow(body)/flow(road)`): the canonical two-port
//!   entry it names, the sign relating the two and the termination, as the runner reads it;
//! - a statement keyword, a built-in function or an option: its syntax and meaning, from the
//!   tables.

use super::symbols::SymbolKind;
use super::Analysis;
use crate::lang::ast::{Span, StepKind};
use crate::lang::builtins;
use crate::number::{rational_to_f64, Rational};
use serde::Serialize;

/// A hover: the bytes it is about and its Markdown text.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Hover {
    /// The bytes the text is about.
    pub span: Span,
    /// The text, Markdown.
    pub markdown: String,
}

/// The hover at byte `offset` of the analyzed source, if there is something to say.
pub fn hover(a: &Analysis, offset: usize) -> Option<Hover> {
    let offset = offset.min(a.source.len());
    let mut out = a.index.at(offset).map(|o| Hover {
        span: o.span,
        markdown: symbol_text(a, o.symbol),
    });
    if let Some(text) = response_text(a, offset) {
        match &mut out {
            Some(h) => {
                h.markdown.push_str("\n\n---\n\n");
                h.markdown.push_str(&text.1);
            }
            None => {
                out = Some(Hover {
                    span: text.0,
                    markdown: text.1,
                })
            }
        }
    }
    out.or_else(|| word_text(a, offset))
}

fn code(text: &str) -> String {
    format!("```bg\n{}\n```", text.trim_end())
}

/// An exact value and its decimal form.
fn value_text(v: &Rational) -> String {
    let f = rational_to_f64(v);
    if v.is_integer() {
        format!("`{v}`")
    } else {
        format!("`{v}` ≈ `{f}`")
    }
}

fn constant(a: &Analysis, e: &crate::lang::Expr) -> Option<Rational> {
    let env = a.values()?;
    crate::symbolic::eval_expr(e, env).ok()?.as_constant()
}

fn symbol_text(a: &Analysis, k: usize) -> String {
    let sym = &a.index.symbols[k];
    let model = a.model.as_ref();
    let decl = a.text(sym.span).lines().next().unwrap_or("").trim();
    let mut lines = Vec::new();
    match sym.kind {
        SymbolKind::Parameter => {
            lines.push(code(decl));
            let param = model.and_then(|m| m.param(&sym.name));
            if let Some(p) = param {
                if p.binding == crate::lang::ast::Binding::Limit {
                    lines.push(format!("taken to the limit `{}`", a.text(p.value.span)));
                } else if let Some(v) = a
                    .values()
                    .and_then(|env| env.get(&sym.name))
                    .and_then(|v| v.as_constant())
                {
                    lines.push(format!("value: {}", value_text(&v)));
                }
            }
            if let Some((_, d)) = model.and_then(|m| {
                crate::lang::parameter_dimensions(m)
                    .into_iter()
                    .find(|(n, _)| *n == sym.name)
            }) {
                lines.push(format!(
                    "dimension: `{d}`, unit: `{}`",
                    crate::lang::units::unit_label(d)
                ));
            } else {
                lines.push("dimensionless (a number, or a function of `s`)".into());
            }
        }
        SymbolKind::Element => {
            lines.push(code(decl));
            let graph = model.and_then(|m| m.bond_graph(sym.scope.as_deref()?));
            if let Some((g, e)) =
                graph.and_then(|g| Some((g, g.elements.iter().find(|e| e.name.name == sym.name)?)))
            {
                lines.push(format!("**{}** `{}`", e.kind.keyword(), e.kind.law()));
                if let Some(p) = &e.parameter {
                    if let Some(v) = constant(a, &p.value) {
                        lines.push(format!("value: {}", value_text(&v)));
                    }
                    let quantity = crate::lang::units::Quantity::of_element(e.kind, p.form);
                    if let (Some(q), Some(d)) = (quantity, g.domain_of(e)) {
                        lines.push(format!("{}, in `{}`", q.noun(), q.unit_name(d)));
                    }
                }
            }
        }
        SymbolKind::Junction => {
            lines.push(code(decl));
            lines.push(if decl.starts_with('0') {
                "0-junction: one effort on every bond, the flows sum to zero".into()
            } else {
                "1-junction: one flow on every bond, the efforts sum to zero".into()
            });
        }
        SymbolKind::Plant => {
            lines.push(code(decl));
            if let Some(p) = model.and_then(|m| m.plant(&sym.name)) {
                if let Some(b) = builtins::plant(&p.builtin.dotted()) {
                    lines.push(b.doc.to_string());
                    let env = a.values();
                    for out in b.outputs {
                        let name = format!("{}.{}", sym.name, out.name);
                        let v = env
                            .and_then(|e| e.get(&name))
                            .and_then(|v| v.as_constant())
                            .map(|v| format!(" = `{}`", rational_to_f64(&v)))
                            .unwrap_or_default();
                        lines.push(format!("- `{name}`{v} {} ({})", out.unit, out.doc));
                    }
                }
            }
        }
        SymbolKind::Result | SymbolKind::Unknown => {
            lines.push(code(decl));
            lines.push(format!("{} `{}`", sym.kind.describe(), sym.name));
        }
        _ => {
            lines.push(code(decl));
            let scope = sym
                .scope
                .as_ref()
                .map(|s| format!(" of `{s}`"))
                .unwrap_or_default();
            lines.push(format!("{} `{}`{scope}", sym.kind.describe(), sym.name));
        }
    }
    lines.join("\n\n")
}

/// The canonical entry of the response of the `synthesize` step whose left side holds `offset`.
fn response_text(a: &Analysis, offset: usize) -> Option<(Span, String)> {
    let model = a.model.as_ref()?;
    model.steps.iter().find_map(|step| {
        let StepKind::Synthesize {
            model: target, lhs, ..
        } = &step.kind
        else {
            return None;
        };
        if !(lhs.span.start <= offset && offset <= lhs.span.end) {
            return None;
        }
        let text = match crate::model::statements::describe_response(model, &target.name, lhs) {
            Ok(r) => format!(
                "response `{}` of `{}`: the entry **{}** of the {}, sign `{}`{}; {}",
                a.text(lhs.span),
                target.name,
                r.entry,
                r.form,
                if r.sign < 0 { "-1" } else { "+1" },
                if r.sign < 0 {
                    " (the written response is minus the entry)"
                } else {
                    ""
                },
                r.termination
            ),
            Err(why) => format!("response `{}`: {why}", a.text(lhs.span)),
        };
        Some((lhs.span, text))
    })
}

/// The word (letters, digits, `_`, `.`) around `offset`.
fn word_at(src: &str, offset: usize) -> Option<(Span, &str)> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    let mut start = offset.min(src.len());
    while !src.is_char_boundary(start) {
        start -= 1;
    }
    let mut end = start;
    while let Some(c) = src[..start].chars().next_back().filter(|c| is_word(*c)) {
        start -= c.len_utf8();
    }
    while let Some(c) = src[end..].chars().next().filter(|c| is_word(*c)) {
        end += c.len_utf8();
    }
    (end > start).then(|| (Span { start, end }, &src[start..end]))
}

fn word_text(a: &Analysis, offset: usize) -> Option<Hover> {
    let (span, word) = word_at(&a.source, offset)?;
    // Keywords count only at the start of a statement; functions and options anywhere.
    let line_start = a.source[..span.start]
        .rfind(['\n', ';', '{'])
        .map_or(0, |k| k + 1);
    let first = a.source[line_start..span.start].trim().is_empty();
    let markdown = if let Some(st) = crate::model::statements::STATEMENTS
        .iter()
        .find(|st| st.keyword.split(' ').next() == Some(word))
        .filter(|_| first)
    {
        format!("{}\n\n{}", code(st.syntax), st.summary)
    } else if let Some(usage) = crate::lang::statement_usage(word).filter(|_| first) {
        let law = kind_law(word)
            .map(|l| format!("\n\n{l}"))
            .unwrap_or_default();
        format!("`{word}`: {usage}{law}")
    } else if let Some(f) = builtins::function(word) {
        format!("built-in function `{}`\n\n{}", f.name, f.doc)
    } else if let Some(o) = builtins::realize_option(word).or(builtins::reduce_option(word)) {
        format!("option `{}`: {} {}", o.name, o.doc, o.unit)
    } else if let Some(o) = builtins::plot_option(word) {
        format!("plot option `{}`: {} {}", o.name, o.doc, o.unit)
    } else {
        return None;
    };
    Some(Hover { span, markdown })
}

/// The law of the element kind a keyword declares.
fn kind_law(word: &str) -> Option<&'static str> {
    use crate::lang::ast::{ElementKind as K, Immittance};
    [
        K::EffortSource,
        K::FlowSource,
        K::Resistor,
        K::Capacitor,
        K::Inertia,
        K::Transformer,
        K::Gyrator,
        K::ModulatedTransformer,
        K::ModulatedGyrator,
        K::Unknown(Immittance::Impedance),
    ]
    .into_iter()
    .find(|k| k.keyword() == word)
    .map(|k| k.law())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hover_at(src: &str, needle: &str, delta: usize) -> String {
        let a = Analysis::new("m.bg", src);
        let offset = src.find(needle).unwrap() + delta;
        hover(&a, offset).map(|h| h.markdown).unwrap_or_default()
    }

    #[test]
    fn a_parameter_shows_its_exact_value_dimension_and_unit() {
        let src = "cauer 1\nparam Js = 20000 kg*m^2\nparam h = Js/3\nparam r = 1/3 + h\n";
        let text = hover_at(src, "Js/3", 0);
        assert!(text.contains("param Js = 20000 kg*m^2"), "{text}");
        assert!(text.contains("value: `20000`"), "{text}");
        assert!(text.contains("unit: `kg*m^2`"), "{text}");
        let text = hover_at(src, "param h", 6);
        assert!(text.contains("`20000/3` ≈ `6666.666666666667`"), "{text}");
    }

    #[test]
    fn an_element_shows_its_law_and_value() {
        let src = include_str!("../../examples/submarine_actuator.bg");
        let text = hover_at(src, "R  Rm = B1", 3);
        assert!(text.contains("e = R f"), "{text}");
        assert!(text.contains("value: `200000`"), "{text}");
        assert!(text.contains("N*m*s/rad"), "{text}");
        let text = hover_at(src, "stern = hydro", 0);
        assert!(text.contains("stern.stiffness"), "{text}");
    }

    #[test]
    fn a_response_shows_its_entry_sign_and_termination() {
        let src = include_str!("../../examples/submarine_actuator.bg");
        let k = src.find("such that flow(ws)").expect("a synthesize step");
        let a = Analysis::new("m.bg", src);
        // On `/`: the response alone; on `ws`: the junction, then the response.
        let text = hover(&a, k + 18).unwrap().markdown;
        assert!(
            text.starts_with("response `flow(ws)/effort(Td)` of `surface`"),
            "{text}"
        );
        assert!(text.contains("the entry **"), "{text}");
        assert!(text.contains("held at zero"), "{text}");
        let text = hover(&a, k + 15).unwrap().markdown;
        assert!(text.contains("1-junction"), "{text}");
        assert!(text.contains("the entry **"), "{text}");
    }

    #[test]
    fn keywords_and_functions_explain_themselves() {
        let src = "cauer 1\nparam Z = (s + 1)/(s + 2)\nrealize Z form foster1 as N\n";
        let text = hover_at(src, "realize", 2);
        assert!(text.contains("realize FUNCTION"), "{text}");
        assert!(hover_at(src, "param", 1).contains("param NAME"));
    }
}
