//! Sequential causality assignment (SCAP, Karnopp, Margolis and Rosenberg).
//!
//! Each bond gets a causal stroke: the end that *receives* the effort (the other end receives the
//! flow). The constraints are
//! - `Se` imposes effort (its bond's effort goes to the far end); `Sf` receives effort;
//! - `C` in integral causality imposes effort (`e = q / C`), `I` in integral causality receives
//!   effort (`dp/dt = e`); the opposite choices are derivative causality;
//! - at a `0` junction exactly one bond brings the effort in; at a `1` junction exactly one bond
//!   brings the flow in (the junction imposes the effort on exactly one bond);
//! - a `TF` passes effort through (exactly one of its bonds brings effort in), a `GY` turns it
//!   around (both bonds bring effort in, or neither);
//! - `R`, unknown elements and ports accept either.
//!
//! The procedure: (1) assign every source and propagate the junction, TF and GY constraints;
//! (2) assign each still-free storage element its integral causality and propagate; (3) assign
//! each still-free resistor (resistance form, `e = R f`) and propagate. A storage element forced
//! into derivative causality is a [`CausalityWarning::DerivativeCausality`]; a choice in step 3
//! that decides other resistors is an [`CausalityWarning::AlgebraicLoop`] naming them; a bond
//! forced both ways is a [`CausalityWarning::Conflict`].
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis, R. C. Rosenberg, *System Dynamics: Modeling, Simulation, and
//!   Control of Mechatronic Systems*, 5th ed., Wiley 2012, ch. 5 (SCAP).

use super::model::{BondGraph, NodeKind};
use serde::Serialize;
use std::fmt;

/// Which end of a bond receives the effort.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum End {
    /// The tail (`from`).
    From,
    /// The head (`to`).
    To,
}

/// A remark of the causality assignment.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CausalityWarning {
    /// A storage element ended in derivative causality: it is not a state.
    DerivativeCausality { element: String },
    /// An arbitrary choice for `chosen` fixed the causality of the other resistors listed.
    AlgebraicLoop {
        chosen: String,
        elements: Vec<String>,
    },
    /// A node whose constraints cannot all be met.
    Conflict { node: String },
}

impl fmt::Display for CausalityWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CausalityWarning::DerivativeCausality { element } => write!(
                f,
                "`{element}` is in derivative causality: it is not a state variable"
            ),
            CausalityWarning::AlgebraicLoop { chosen, elements } => write!(
                f,
                "algebraic loop: choosing the causality of `{chosen}` fixed {}",
                elements
                    .iter()
                    .map(|e| format!("`{e}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            CausalityWarning::Conflict { node } => {
                write!(f, "causality conflict at `{node}`")
            }
        }
    }
}

/// The causal strokes of a graph and the remarks the assignment made.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Causality {
    /// Per bond, the end that receives the effort.
    pub effort_to: Vec<End>,
    /// Remarks, in the order found.
    pub warnings: Vec<CausalityWarning>,
}

impl Causality {
    /// Whether node `n` receives the effort on bond `b`.
    pub fn receives_effort(&self, graph: &BondGraph, n: usize, b: usize) -> bool {
        let bond = &graph.bonds[b];
        match self.effort_to[b] {
            End::To => bond.to == n,
            End::From => bond.from == n,
        }
    }

    /// Whether the storage element `n` is in integral causality.
    pub fn is_integral(&self, graph: &BondGraph, n: usize) -> bool {
        let at = graph.bonds_at(n);
        let Some(&b) = at.first() else { return false };
        match graph.nodes[n].kind {
            NodeKind::I(_) => self.receives_effort(graph, n, b),
            NodeKind::C(_) => !self.receives_effort(graph, n, b),
            _ => false,
        }
    }
}

struct Assigner<'g> {
    graph: &'g BondGraph,
    at: Vec<Vec<usize>>,
    effort_to: Vec<Option<End>>,
    /// The bonds on the propagation stack, each pushed once (a junction of 50,000 bonds would
    /// push its free bonds again at every assignment: quadratic memory).
    pending: Vec<bool>,
    /// The junctions whose bonds are all assigned or pending, which propagate no further.
    settled: Vec<bool>,
}

impl<'g> Assigner<'g> {
    fn end_of(&self, n: usize, b: usize) -> End {
        if self.graph.bonds[b].to == n {
            End::To
        } else {
            End::From
        }
    }

    /// Sets bond `b` so that node `n` receives (or not) the effort, then propagates; the bonds
    /// newly assigned are appended to `newly`.
    fn set(&mut self, n: usize, b: usize, receives: bool, newly: &mut Vec<usize>) {
        let end = self.end_of(n, b);
        let want = if receives {
            end
        } else {
            match end {
                End::To => End::From,
                End::From => End::To,
            }
        };
        let mut stack = vec![(b, want)];
        while let Some((b, want)) = stack.pop() {
            self.pending[b] = false;
            match self.effort_to[b] {
                Some(have) if have == want => continue,
                Some(_) => continue,
                None => {
                    self.effort_to[b] = Some(want);
                    newly.push(b);
                }
            }
            let bond = &self.graph.bonds[b];
            for n in [bond.from, bond.to] {
                self.propagate(n, &mut stack);
            }
        }
    }

    fn receives(&self, n: usize, b: usize) -> Option<bool> {
        self.effort_to[b].map(|e| e == self.end_of(n, b))
    }

    fn push(&mut self, n: usize, b: usize, receives: bool, stack: &mut Vec<(usize, End)>) {
        if self.pending[b] || self.effort_to[b].is_some() {
            return;
        }
        self.pending[b] = true;
        let end = self.end_of(n, b);
        let want = if receives {
            end
        } else {
            match end {
                End::To => End::From,
                End::From => End::To,
            }
        };
        stack.push((b, want));
    }

    fn propagate(&mut self, n: usize, stack: &mut Vec<(usize, End)>) {
        if self.settled[n] {
            return;
        }
        let at = std::mem::take(&mut self.at[n]);
        self.propagate_at(n, &at, stack);
        self.at[n] = at;
    }

    fn propagate_at(&mut self, n: usize, at: &[usize], stack: &mut Vec<(usize, End)>) {
        match &self.graph.nodes[n].kind {
            NodeKind::Zero | NodeKind::One => {
                // At a 0 exactly one bond brings effort in; at a 1 exactly one bond takes the
                // effort from the junction (brings the flow in).
                let special = matches!(self.graph.nodes[n].kind, NodeKind::Zero);
                let mut hits = 0;
                let mut free = Vec::new();
                for &b in at {
                    match self.receives(n, b) {
                        Some(r) if r == special => hits += 1,
                        Some(_) => {}
                        None => free.push(b),
                    }
                }
                if hits >= 1 {
                    for b in free {
                        self.push(n, b, !special, stack);
                    }
                    self.settled[n] = true;
                } else if free.len() == 1 {
                    self.push(n, free[0], special, stack);
                }
            }
            NodeKind::Tf(_) | NodeKind::Gy(_) => {
                if at.len() != 2 {
                    return;
                }
                let same = matches!(self.graph.nodes[n].kind, NodeKind::Gy(_));
                for (x, y) in [(at[0], at[1]), (at[1], at[0])] {
                    if let (Some(r), None) = (self.receives(n, x), self.receives(n, y)) {
                        self.push(n, y, if same { r } else { !r }, stack);
                    }
                }
            }
            _ => {}
        }
    }
}

/// Assigns causality to every bond of `graph` by SCAP (see the module documentation).
pub fn assign_causality(graph: &BondGraph) -> Causality {
    let at: Vec<Vec<usize>> = graph.adjacency();
    let mut a = Assigner {
        graph,
        at,
        effort_to: vec![None; graph.bonds.len()],
        pending: vec![false; graph.bonds.len()],
        settled: vec![false; graph.nodes.len()],
    };
    let mut warnings = Vec::new();
    let one_ports: Vec<(usize, usize)> = graph
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, n)| n.kind.is_one_port())
        .filter_map(|(i, _)| a.at[i].first().map(|b| (i, *b)))
        .collect();
    let mut scratch = Vec::new();
    // Step 1: sources.
    for &(n, b) in &one_ports {
        match graph.nodes[n].kind {
            NodeKind::Se => a.set(n, b, false, &mut scratch),
            NodeKind::Sf => a.set(n, b, true, &mut scratch),
            _ => {}
        }
    }
    // Step 2: storage elements, integral causality preferred.
    for &(n, b) in &one_ports {
        if a.effort_to[b].is_some() {
            continue;
        }
        match graph.nodes[n].kind {
            NodeKind::I(_) => a.set(n, b, true, &mut scratch),
            NodeKind::C(_) => a.set(n, b, false, &mut scratch),
            _ => {}
        }
    }
    // Step 3: resistors and unknown elements, resistance form.
    for &(n, b) in &one_ports {
        if a.effort_to[b].is_some() {
            continue;
        }
        if matches!(graph.nodes[n].kind, NodeKind::R(_) | NodeKind::Unknown(_)) {
            let mut newly = Vec::new();
            a.set(n, b, false, &mut newly);
            let others: Vec<String> = newly
                .iter()
                .flat_map(|&nb| [graph.bonds[nb].from, graph.bonds[nb].to])
                .filter(|&m| m != n && matches!(graph.nodes[m].kind, NodeKind::R(_)))
                .map(|m| graph.nodes[m].name.clone())
                .collect();
            if !others.is_empty() {
                let mut elements = others;
                elements.sort();
                elements.dedup();
                warnings.push(CausalityWarning::AlgebraicLoop {
                    chosen: graph.nodes[n].name.clone(),
                    elements,
                });
            }
        }
    }
    // Anything left (a graph of junctions only, or free ports): arbitrary, then propagate.
    for b in 0..graph.bonds.len() {
        if a.effort_to[b].is_none() {
            let n = graph.bonds[b].to;
            a.set(n, b, true, &mut scratch);
        }
    }
    let effort_to: Vec<End> = a.effort_to.iter().map(|e| e.unwrap_or(End::To)).collect();
    // A conflict shows as a node whose constraint the final strokes violate.
    for (n, node) in graph.nodes.iter().enumerate() {
        let at = &a.at[n];
        let receives: Vec<bool> = at
            .iter()
            .map(|&b| match effort_to[b] {
                End::To => graph.bonds[b].to == n,
                End::From => graph.bonds[b].from == n,
            })
            .collect();
        let count = receives.iter().filter(|r| **r).count();
        let ok = match node.kind {
            NodeKind::Zero => count == 1,
            NodeKind::One => at.len() - count == 1,
            NodeKind::Tf(_) => at.len() != 2 || count == 1,
            NodeKind::Gy(_) => at.len() != 2 || count != 1,
            NodeKind::Se => count == 0,
            NodeKind::Sf => at.is_empty() || count == 1,
            _ => true,
        };
        if !ok && !at.is_empty() {
            warnings.push(CausalityWarning::Conflict {
                node: node.name.clone(),
            });
        }
    }
    let causality = Causality {
        effort_to,
        warnings,
    };
    let mut out = causality.clone();
    for (n, node) in graph.nodes.iter().enumerate() {
        if node.kind.is_storage() && !a.at[n].is_empty() && !causality.is_integral(graph, n) {
            out.warnings.push(CausalityWarning::DerivativeCausality {
                element: node.name.clone(),
            });
        }
    }
    out
}
