//! The causal assignment of a graph as data ([`CausalAssignment`]) and as text.

use crate::bondgraph::causality::{Causality, CausalityWarning, End};
use crate::bondgraph::model::{BondGraph, NodeKind};
use serde::Serialize;
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// One bond of a causal assignment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CausalBond {
    /// The bond number (1-based, as drawn).
    pub number: usize,
    /// The bond's name, if any.
    pub name: Option<String>,
    /// The tail node.
    pub from: String,
    /// The head node.
    pub to: String,
    /// The node that receives the effort (where the causal stroke is).
    pub effort_to: String,
    /// The node that receives the flow.
    pub flow_to: String,
}

/// The causality of one storage element.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StorageCausality {
    /// The element.
    pub element: String,
    /// `I` or `C`.
    pub kind: &'static str,
    /// Whether it is in integral causality.
    pub integral: bool,
    /// Its state variable when integral (`p_Im`, `q_Ck`).
    pub state: Option<String>,
}

/// The causal assignment of a graph, as `derive causality` reports it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CausalAssignment {
    /// The graph.
    pub graph: String,
    /// Every bond.
    pub bonds: Vec<CausalBond>,
    /// Every storage element.
    pub storage: Vec<StorageCausality>,
    /// The warnings of the assignment (derivative causality, algebraic loops, conflicts).
    pub warnings: Vec<CausalityWarning>,
}

/// The causal assignment as data.
pub fn causal_assignment(graph: &BondGraph, c: &Causality) -> CausalAssignment {
    let name = |k: usize| {
        graph
            .nodes
            .get(k)
            .map(|n| n.name.clone())
            .unwrap_or_default()
    };
    let bonds = graph
        .bonds
        .iter()
        .enumerate()
        .map(|(b, bond)| {
            let (e, f) = match c.effort_to.get(b).copied().unwrap_or(End::To) {
                End::To => (bond.to, bond.from),
                End::From => (bond.from, bond.to),
            };
            CausalBond {
                number: b + 1,
                name: bond.name.clone(),
                from: name(bond.from),
                to: name(bond.to),
                effort_to: name(e),
                flow_to: name(f),
            }
        })
        .collect();
    let storage = graph
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, n)| n.kind.is_storage())
        .map(|(k, n)| {
            let integral = c.is_integral(graph, k);
            let (kind, var) = if matches!(n.kind, NodeKind::I(_)) {
                ("I", "p")
            } else {
                ("C", "q")
            };
            StorageCausality {
                element: n.name.clone(),
                kind,
                integral,
                state: integral.then(|| format!("{var}_{}", n.name)),
            }
        })
        .collect();
    CausalAssignment {
        graph: graph.name.clone(),
        bonds,
        storage,
        warnings: c.warnings.clone(),
    }
}

/// The causal assignment as text: a table of bonds (which end receives the effort: the causal
/// stroke), the storage elements with their causality and state variables, and the warnings.
pub fn causality_text(a: &CausalAssignment) -> String {
    let mut out = format!(
        "causal assignment of bond graph `{}` (SCAP; the stroke is at the end that receives the effort)\n",
        a.graph
    );
    let rows: Vec<[String; 4]> = a
        .bonds
        .iter()
        .map(|b| {
            let bond = match &b.name {
                Some(n) => format!("{} ({n})", b.number),
                None => b.number.to_string(),
            };
            [
                bond,
                format!("{} -> {}", b.from, b.to),
                b.effort_to.clone(),
                b.flow_to.clone(),
            ]
        })
        .collect();
    let head = ["bond", "power", "effort into", "flow into"];
    let mut widths = head.map(|h| h.len());
    for r in &rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cells: [&str; 4]| -> String {
        let mut s = String::from(" ");
        for (c, w) in cells.iter().zip(widths) {
            let _ = write!(s, " {c:<w$}");
        }
        s.trim_end().to_string() + "\n"
    };
    out.push_str(&line(head));
    for r in &rows {
        out.push_str(&line([&r[0], &r[1], &r[2], &r[3]]));
    }
    if !a.storage.is_empty() {
        out.push_str("storage elements:\n");
        for s in &a.storage {
            match &s.state {
                Some(v) => {
                    let _ = writeln!(
                        out,
                        "  {} ({}): integral causality, state {v}",
                        s.element, s.kind
                    );
                }
                None => {
                    let _ = writeln!(
                        out,
                        "  {} ({}): derivative causality, not a state",
                        s.element, s.kind
                    );
                }
            }
        }
    }
    let states: BTreeSet<&str> = a
        .storage
        .iter()
        .filter_map(|s| s.state.as_deref())
        .collect();
    let _ = writeln!(out, "{} state variable(s)", states.len());
    for w in &a.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}
