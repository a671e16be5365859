//! Plain text: a header (function, method, domain, port relation, verification) and the circuit
//! as an indented tree with each part's name, value and unit (in engineering notation,
//! [`super::value`]), then couplings and notes.

use super::value::value_text;
use super::{function_text, verification_text, Document};
use crate::domain::Node;
use crate::number::fmt_value;

/// The text report of a realized circuit.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let mut out = String::new();
    out.push_str(&format!("network {}\n", doc.name));
    out.push_str(&format!("  Z(s) = {}\n", function_text(doc.function)));
    out.push_str(&format!("  method: {}\n", doc.realization.method));
    out.push_str(&format!("  domain: {}\n", c.domain.name()));
    out.push_str(&format!("  port: {}\n", c.domain.port_relation()));
    out.push_str(&format!(
        "  verified: {}\n",
        verification_text(doc.realization)
    ));
    out.push_str(&format!("  parts: {}\n", c.root.parts().len()));
    out.push_str("tree (series = chain, parallel = between the same two points):\n");
    tree(&c.root, 1, &mut out);
    if !c.couplings.is_empty() {
        out.push_str("couplings:\n");
        for k in &c.couplings {
            out.push_str(&format!(
                "  {} ~ {}: M = {}, k = 1, ideal transformer 1:{}\n",
                k.primary,
                k.secondary,
                value_text(&k.mutual, "H", 6),
                fmt_value(&k.turns_ratio)
            ));
        }
    }
    let notes: Vec<&String> = doc.realization.notes.iter().chain(c.notes.iter()).collect();
    if !notes.is_empty() {
        out.push_str("notes:\n");
        for n in notes {
            out.push_str(&format!("  - {n}\n"));
        }
    }
    out
}

fn tree(n: &Node, depth: usize, out: &mut String) {
    let pad = "  ".repeat(depth);
    match n {
        Node::Part(p) => {
            let dot = match p.dot {
                Some(crate::domain::Dot::Left) => " (dot left)",
                Some(crate::domain::Dot::Right) => " (dot right)",
                None => "",
            };
            let how = match &p.exactness {
                crate::realization::Exactness::Exact => "",
                crate::realization::Exactness::Algebraic(_) => " (irrational: algebraic)",
                crate::realization::Exactness::Rounded => " (from f64 roundings)",
            };
            out.push_str(&format!(
                "{pad}{} {} = {}{dot}{how}\n",
                p.kind.noun(),
                p.name,
                value_text(&p.value, p.kind.unit(), 6)
            ));
        }
        Node::Series(c) if c.is_empty() => out.push_str(&format!("{pad}short circuit\n")),
        Node::Series(c) | Node::Parallel(c) => {
            out.push_str(&format!(
                "{pad}{}\n",
                if matches!(n, Node::Series(_)) {
                    "series"
                } else {
                    "parallel"
                }
            ));
            for x in c {
                tree(x, depth + 1, out);
            }
        }
    }
}
