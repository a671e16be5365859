//! Graphviz DOT: an undirected graph whose vertices are the circuit's nodes (`p`, `n` and the
//! internal ones) and whose edges are its parts, labelled with name, value and unit (engineering notation, [`super::value`]); couplings are
//! dashed edges between invisible midpoints.

use super::value::value_text;
use super::{netlist, node_name, Document};

/// The DOT graph.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let (branches, count) = netlist(c);
    let mut out = String::new();
    out.push_str(&format!("graph \"{}\" {{\n", doc.name));
    out.push_str("  rankdir=LR;\n");
    out.push_str(&format!(
        "  label=\"{} ({}, {})\";\n",
        doc.name,
        doc.realization.method,
        c.domain.name()
    ));
    out.push_str("  node [shape=point, width=0.08];\n");
    out.push_str("  p [shape=circle, width=0.3, label=\"p\"];\n  n [shape=circle, width=0.3, label=\"n\"];\n");
    for k in 2..count {
        out.push_str(&format!("  \"{}\";\n", node_name(k)));
    }
    for b in &branches {
        out.push_str(&format!(
            "  \"{}\" -- \"{}\" [label=\"{} {}\\n{}\"];\n",
            node_name(b.a),
            node_name(b.b),
            b.part.kind.noun(),
            b.part.name,
            value_text(&b.part.value, b.part.kind.unit(), 6)
        ));
    }
    for k in &c.couplings {
        out.push_str(&format!(
            "  \"{}~{}\" [shape=box, style=dashed, label=\"{} ~ {}\\nM = {}, k = 1\"];\n",
            k.primary,
            k.secondary,
            k.primary,
            k.secondary,
            value_text(&k.mutual, "H", 6)
        ));
    }
    out.push_str("}\n");
    out
}
