//! Bond-graph drawings (SVG and TikZ) and the text of a causal assignment.
//!
//! A drawing shows each junction (`0`, `1`), two-port (`TF`, `GY`) and one-port element (`Se`,
//! `Sf`, `R`, `C`, `I`, unknown) as its label `kind:name`, each bond as a line with a half-arrow at
//! its head (positive power flows from `from` to `to`), the bond's number at its middle, and the
//! causal stroke: a short bar across the bond at the end that *receives the effort* (Karnopp,
//! Margolis and Rosenberg's convention: the effort is imposed on the element at the stroke). Each
//! storage element in integral causality is annotated with its state variable (`p_Im` for an
//! inertance, `q_Ck` for a compliance, the names of `crate::bondgraph::state`, drawn with the
//! element's name as a subscript); one in derivative causality is marked `derivative`. A `TF`
//! carries its modulus `n` (`e1 = n e2`), a `GY` its modulus `r` (`e1 = r f2`). A graph whose
//! nodes lie in several energy domains ([`node_domains`], from the source's `domain` clauses) is
//! titled with all of them and its footer lists the nodes of each.
//!
//! # Layout
//! The *backbone* is the subgraph of junctions and two-ports; one-ports are its leaves. The
//! longest path of the backbone (found by two breadth-first searches) is drawn as a horizontal
//! spine, left to right from the sources (the end nearer a source, or nearer port 1's source or
//! the first source declared, on the left; a spine end's sources are its outer leaves); each spine node gets a column wide enough for its leaves, which alternate above and
//! below it (the first leaf of a spine end goes beside it, on the outer side). A backbone branch
//! leaving the spine is laid out the same way, recursively, as a spine of its own one row lower,
//! starting under its parent, whose leaves then all go above. Bonds that close a loop of the
//! backbone are drawn straight. The geometry is one pure function ([`layout`]) that the SVG and
//! TikZ writers share, and [`text_boxes`] returns its text boxes for the collision tests.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis, R. C. Rosenberg, *System Dynamics: Modeling, Simulation, and
//!   Control of Mechatronic Systems*, 5th ed., Wiley 2012, ch. 3-5 (notation, causal strokes).
//! - P. J. Gawthrop, L. P. S. Smith, *Metamodelling: Bond Graphs and Dynamic Systems*, 1996.

use crate::bondgraph::causality::{Causality, End};
use crate::bondgraph::model::{BondGraph, NodeKind};
use crate::plot::text_width;
use serde::Serialize;
use std::collections::{BTreeMap, VecDeque};

/// Horizontal distance between a junction and its leaves' row, and between rows.
const LEAF_DY: f64 = 78.0;
/// Gap between neighbouring labels.
const LABEL_GAP: f64 = 34.0;
/// The label font size in pixels.
pub(super) const LABEL_SIZE: f64 = 14.0;
/// The annotation font size (bond numbers, state variables).
pub(super) const NOTE_SIZE: f64 = 11.0;
/// Canvas margin.
const MARGIN: f64 = 30.0;

/// One placed node.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacedNode {
    /// The node index in the graph.
    pub node: usize,
    /// The label drawn (`I:Im`, `0`, `GY:r`).
    pub label: String,
    /// A second line under the label (a junction's name, a state variable).
    pub note: Option<String>,
    /// Centre of the label.
    pub x: f64,
    /// Centre of the label.
    pub y: f64,
    /// Half-width of the label's box.
    pub half_w: f64,
    /// Half-height of the label's box.
    pub half_h: f64,
    /// Where the note goes (centre, baseline), on a side no bond leaves from.
    pub note_at: (f64, f64),
}

/// One drawn bond: its end points on the boxes of its nodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacedBond {
    /// The bond index.
    pub bond: usize,
    /// Tail point (at `from`).
    pub from: (f64, f64),
    /// Head point (at `to`).
    pub to: (f64, f64),
    /// Which end gets the causal stroke (the end that receives the effort).
    pub stroke: End,
    /// The text at its middle: its number and name.
    pub label: String,
    /// Where that text goes (its centre).
    pub label_at: (f64, f64),
}

/// The geometry of a drawing, in pixels (`y` down).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Drawing {
    /// The graph's name.
    pub name: String,
    /// The canvas width.
    pub width: f64,
    /// The canvas height.
    pub height: f64,
    /// The nodes.
    pub nodes: Vec<PlacedNode>,
    /// The bonds.
    pub bonds: Vec<PlacedBond>,
    /// The title.
    pub title: String,
    /// Lines under the drawing (named bonds and ports) with their start point (left, baseline).
    pub footer: Vec<(String, (f64, f64))>,
}

/// The label of a node: `kind:name`, or the junction symbol.
fn node_label(graph: &BondGraph, n: usize) -> String {
    let node = &graph.nodes[n];
    match &node.kind {
        NodeKind::Zero => "0".into(),
        NodeKind::One => "1".into(),
        NodeKind::Unknown(_) => format!("Z:{}", node.name),
        k => format!("{}:{}", k.keyword(), node.name),
    }
}

/// The note under a node: a junction's name, or a storage element's state variable.
fn node_note(graph: &BondGraph, c: &Causality, n: usize) -> Option<String> {
    let node = &graph.nodes[n];
    match &node.kind {
        NodeKind::Zero | NodeKind::One => Some(node.name.clone()),
        NodeKind::I(_) | NodeKind::C(_) => {
            let var = if matches!(node.kind, NodeKind::I(_)) {
                "p"
            } else {
                "q"
            };
            Some(if c.is_integral(graph, n) {
                format!("state {var}_{}", node.name)
            } else {
                "derivative".into()
            })
        }
        NodeKind::Tf(m) => Some(modulus_text("n", m)),
        NodeKind::Gy(r) => Some(modulus_text("r", r)),
        _ => None,
    }
}

/// The modulus of a transformer (`n`) or gyrator (`r`) as drawn beside it: `r = 0.05` (exact,
/// without unit: the graph does not carry the transducer's units), or the symbolic expression.
fn modulus_text(symbol: &str, m: &crate::symbolic::SymRational) -> String {
    let v = match m.as_constant() {
        Some(c) => crate::emit::value::value_text(&c, "", 4),
        None => m.to_string(),
    };
    format!("{symbol} = {}", v.trim_end())
}

fn is_backbone(kind: &NodeKind) -> bool {
    !kind.is_one_port()
}

/// The neighbours of every node (through bonds), without repetition, in bond order.
fn neighbours(graph: &BondGraph) -> Vec<Vec<usize>> {
    let mut adj = vec![Vec::new(); graph.nodes.len()];
    for b in &graph.bonds {
        if b.from < adj.len() && b.to < adj.len() && b.from != b.to {
            if !adj[b.from].contains(&b.to) {
                adj[b.from].push(b.to);
            }
            if !adj[b.to].contains(&b.from) {
                adj[b.to].push(b.from);
            }
        }
    }
    adj
}

/// Breadth-first distances from `start` within `allowed`; returns the farthest node and the
/// predecessor map.
fn bfs(
    adj: &[Vec<usize>],
    start: usize,
    allowed: &dyn Fn(usize) -> bool,
) -> (usize, Vec<Option<usize>>) {
    let mut prev = vec![None; adj.len()];
    let mut seen = vec![false; adj.len()];
    let mut q = VecDeque::from([start]);
    seen[start] = true;
    let mut last = start;
    while let Some(u) = q.pop_front() {
        last = u;
        for &v in &adj[u] {
            if !seen[v] && allowed(v) {
                seen[v] = true;
                prev[v] = Some(u);
                q.push_back(v);
            }
        }
    }
    (last, prev)
}

/// The longest path found from `start` inside `allowed` (an end-to-end path when `start` may move).
fn spine(
    adj: &[Vec<usize>],
    start: usize,
    fixed_start: bool,
    allowed: &dyn Fn(usize) -> bool,
) -> Vec<usize> {
    let a = if fixed_start {
        start
    } else {
        bfs(adj, start, allowed).0
    };
    let (b, prev) = bfs(adj, a, allowed);
    let mut path = vec![b];
    let mut u = b;
    while let Some(p) = prev[u] {
        path.push(p);
        u = p;
    }
    path.reverse();
    path
}

struct Placer<'g> {
    graph: &'g BondGraph,
    causality: &'g Causality,
    adj: Vec<Vec<usize>>,
    placed: Vec<Option<(f64, f64)>>,
    labels: Vec<String>,
    notes: Vec<Option<String>>,
}

impl Placer<'_> {
    fn label_w(&self, n: usize) -> f64 {
        let w = text_width(&self.labels[n], LABEL_SIZE, false);
        let note = self.notes[n]
            .as_ref()
            .map(|s| text_width(s, NOTE_SIZE, false))
            .unwrap_or(0.0);
        w.max(note) + 10.0
    }

    /// The leaves (unplaced one-ports) of backbone node `n`.
    fn leaves(&self, n: usize) -> Vec<usize> {
        self.adj[n]
            .iter()
            .copied()
            .filter(|&v| !is_backbone(&self.graph.nodes[v].kind) && self.placed[v].is_none())
            .collect()
    }

    /// Lays out a spine starting at `x0` on row `y`; returns the right edge used. `parent` is the
    /// node the spine hangs from (already placed), if any.
    fn spine_at(&mut self, path: &[usize], x0: f64, y: f64, leaves_below: bool) -> f64 {
        let mut x = x0;
        for (i, &n) in path.iter().enumerate() {
            let mut leaves = self.leaves(n);
            // Sources first, so that the first leaf of the spine's start (drawn on its left) is
            // a source when there is one, and the last one's (on the right) is not.
            leaves
                .sort_by_key(|&v| !matches!(self.graph.nodes[v].kind, NodeKind::Se | NodeKind::Sf));
            if i + 1 == path.len() && i > 0 {
                leaves.reverse();
            }
            // Backbone branches that leave the spine here.
            let branches: Vec<usize> = self.adj[n]
                .iter()
                .copied()
                .filter(|&v| {
                    is_backbone(&self.graph.nodes[v].kind)
                        && self.placed[v].is_none()
                        && !path.contains(&v)
                })
                .collect();
            let below_allowed = leaves_below && branches.is_empty();
            // Outer leaves at the ends of the spine.
            let mut left_leaf = None;
            let mut right_leaf = None;
            if i == 0 && !leaves.is_empty() {
                left_leaf = Some(leaves.remove(0));
            }
            if i + 1 == path.len() && !leaves.is_empty() {
                right_leaf = Some(leaves.remove(0));
            }
            let (mut above, mut below) = (Vec::new(), Vec::new());
            for (k, v) in leaves.into_iter().enumerate() {
                if below_allowed && k % 2 == 1 {
                    below.push(v);
                } else {
                    above.push(v);
                }
            }
            let row_w = |p: &Self, vs: &[usize]| -> f64 {
                vs.iter().map(|&v| p.label_w(v) + LABEL_GAP).sum::<f64>()
            };
            let own = self.label_w(n) + LABEL_GAP;
            if let Some(v) = left_leaf {
                let w = self.label_w(v);
                self.placed[v] = Some((x + w / 2.0, y));
                x += w + 1.6 * LABEL_GAP;
            }
            let col = own.max(row_w(self, &above)).max(row_w(self, &below));
            let cx = x + col / 2.0;
            self.placed[n] = Some((cx, y));
            for (vs, dy) in [(above, -LEAF_DY), (below, LEAF_DY)] {
                let total = row_w(self, &vs);
                let mut lx = cx - total / 2.0;
                for v in vs {
                    let w = self.label_w(v) + LABEL_GAP;
                    self.placed[v] = Some((lx + w / 2.0, y + dy));
                    lx += w;
                }
            }
            let mut right = x + col;
            // Branches: spines of their own, one row lower, starting under this node.
            let mut bx = x;
            for v in branches {
                if self.placed[v].is_some() {
                    continue;
                }
                let allowed =
                    |u: usize| is_backbone(&self.graph.nodes[u].kind) && self.placed[u].is_none();
                let sub = spine(&self.adj, v, true, &allowed);
                let end = self.spine_at(&sub, bx, y + 2.0 * LEAF_DY, true);
                bx = end + LABEL_GAP;
                right = right.max(end);
            }
            x = right;
            if let Some(v) = right_leaf {
                let w = self.label_w(v);
                x += 0.6 * LABEL_GAP;
                self.placed[v] = Some((x + w / 2.0, y));
                x += w + LABEL_GAP;
            }
        }
        x
    }
}

/// The number of bonds from node `n` to the nearest source (`Se`, `Sf`) and a rank of the
/// sources at that distance (`0` for the source on port 1's bond, else `1 +` its index:
/// `(usize::MAX, usize::MAX)` when no source is connected), so that of two spine ends equally
/// near a source, the one nearer port 1, else nearer the first source declared (the system's
/// input, by the custom of a `.bg` file), is drawn on the left.
fn source_distance(graph: &BondGraph, adj: &[Vec<usize>], n: usize) -> (usize, usize) {
    let mut dist = vec![usize::MAX; adj.len()];
    let mut q = VecDeque::from([n]);
    dist[n] = 0;
    let mut best = (usize::MAX, usize::MAX);
    while let Some(u) = q.pop_front() {
        if dist[u] > best.0 {
            break;
        }
        if matches!(graph.nodes[u].kind, NodeKind::Se | NodeKind::Sf) {
            // The source of port 1 ranks first among equally near ones.
            let port1 = graph.ports.first().and_then(|p| graph.bonds.get(p.bond));
            let first = port1.is_some_and(|b| b.from == u || b.to == u);
            best = best.min((dist[u], if first { 0 } else { 1 + u }));
        }
        for &v in &adj[u] {
            if dist[v] == usize::MAX {
                dist[v] = dist[u] + 1;
                q.push_back(v);
            }
        }
    }
    best
}

/// Clips the segment from the centre of box `a` towards `b` to the edge of box `a` (with a gap).
fn edge_point(a: &PlacedNode, toward: (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (toward.0 - a.x, toward.1 - a.y);
    if dx == 0.0 && dy == 0.0 {
        return (a.x, a.y);
    }
    let (hw, hh) = (a.half_w + 3.0, a.half_h + 3.0);
    let t = (hw / dx.abs().max(1e-12)).min(hh / dy.abs().max(1e-12));
    (a.x + t * dx, a.y + t * dy)
}

/// The energy domain of every element and junction of a graph as its source declares it (its
/// own `domain` clause, else the graph's), by node name; transducers (`TF`, `GY`) have none.
pub fn node_domains(g: &crate::lang::ast::BondGraph) -> BTreeMap<String, String> {
    use crate::lang::ast::ElementKind as K;
    let mut out = BTreeMap::new();
    for e in &g.elements {
        let transducer = matches!(
            e.kind,
            K::Transformer | K::Gyrator | K::ModulatedTransformer | K::ModulatedGyrator
        );
        if let (false, Some(d)) = (transducer, g.domain_of(e)) {
            out.insert(e.name.name.clone(), d.keyword().to_string());
        }
    }
    for j in &g.junctions {
        if let Some(d) = j.domain.or(g.domain) {
            out.insert(j.name.name.clone(), d.domain.keyword().to_string());
        }
    }
    out
}

/// Lays the graph out (see the module docs); the title names the graph's domain.
pub fn layout(graph: &BondGraph, causality: &Causality) -> Drawing {
    layout_in_domains(graph, causality, &BTreeMap::new())
}

/// Lays the graph out with the domain of each node (from [`node_domains`]): a graph whose nodes
/// lie in more than one domain is titled with all of them, and the footer names the nodes of
/// each.
pub fn layout_in_domains(
    graph: &BondGraph,
    causality: &Causality,
    domains: &BTreeMap<String, String>,
) -> Drawing {
    let n = graph.nodes.len();
    let mut p = Placer {
        graph,
        causality,
        adj: neighbours(graph),
        placed: vec![None; n],
        labels: (0..n).map(|k| node_label(graph, k)).collect(),
        notes: (0..n).map(|k| node_note(graph, causality, k)).collect(),
    };
    let _ = p.causality;
    let mut y = 0.0;
    let mut x_end: f64 = 0.0;
    // Each connected part of the backbone, top to bottom.
    while let Some(start) =
        (0..n).find(|&k| is_backbone(&graph.nodes[k].kind) && p.placed[k].is_none())
    {
        let allowed = |u: usize| is_backbone(&graph.nodes[u].kind) && p.placed[u].is_none();
        let mut path = spine(&p.adj, start, false, &allowed);
        // Left to right from the sources: the spine starts at its end nearer a source.
        let near = |k: usize| source_distance(graph, &p.adj, path[k]);
        if path.len() > 1 && near(path.len() - 1) < near(0) {
            path.reverse();
        }
        let before: Vec<bool> = p.placed.iter().map(|q| q.is_some()).collect();
        let end = p.spine_at(&path, 0.0, y, true);
        x_end = x_end.max(end);
        let lowest = p
            .placed
            .iter()
            .zip(&before)
            .filter(|(q, was)| q.is_some() && !**was)
            .map(|(q, _)| q.expect("placed").1)
            .fold(y, f64::max);
        y = lowest + 2.0 * LEAF_DY;
    }
    // One-ports left over (bonded to each other or to nothing), in a row.
    let mut x = 0.0;
    let mut any = false;
    for k in 0..n {
        if p.placed[k].is_none() {
            let w = p.label_w(k);
            p.placed[k] = Some((x + w / 2.0, y));
            x += w + LABEL_GAP;
            any = true;
        }
    }
    let _ = any;
    let mut nodes: Vec<PlacedNode> = (0..n)
        .map(|k| {
            let (x, y) = p.placed[k].expect("every node is placed");
            let label_w = text_width(&p.labels[k], LABEL_SIZE, false);
            PlacedNode {
                node: k,
                label: p.labels[k].clone(),
                note: p.notes[k].clone(),
                x,
                y,
                half_w: label_w / 2.0 + 4.0,
                half_h: 0.55 * LABEL_SIZE + 2.0,
                note_at: (x, y),
            }
        })
        .collect();
    // Shift onto the canvas.
    let mut parts: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for node in &graph.nodes {
        if let Some(d) = domains.get(&node.name) {
            parts
                .entry(d.as_str())
                .or_default()
                .push(node.name.as_str());
        }
    }
    let title = if parts.len() > 1 {
        let names: Vec<&str> = parts.keys().copied().collect();
        format!(
            "bond graph {} ({} and {} parts)",
            graph.name,
            names[..names.len() - 1].join(", "),
            names[names.len() - 1]
        )
    } else {
        format!("bond graph {} ({} domain)", graph.name, graph.domain)
    };
    let min_x = nodes
        .iter()
        .map(|q| q.x - p.label_w(q.node) / 2.0)
        .fold(f64::INFINITY, f64::min);
    let min_y = nodes
        .iter()
        .map(|q| q.y - q.half_h)
        .fold(f64::INFINITY, f64::min);
    let (min_x, min_y) = if nodes.is_empty() {
        (0.0, 0.0)
    } else {
        (min_x, min_y)
    };
    let top = MARGIN + 30.0;
    for q in &mut nodes {
        q.x += MARGIN - min_x;
        q.y += top - min_y;
    }
    let max_x = nodes
        .iter()
        .map(|q| q.x + p.label_w(q.node) / 2.0)
        .fold(0.0, f64::max);
    let max_y = nodes
        .iter()
        .map(|q| q.y + q.half_h + if q.note.is_some() { 16.0 } else { 0.0 })
        .fold(0.0, f64::max);
    let width = (max_x + MARGIN)
        .max(text_width(&title, 15.0, true) + 2.0 * MARGIN)
        .max(200.0);
    let height = (max_y + MARGIN).max(120.0);
    let _ = x_end;
    // Notes go on a side of their node that no bond leaves from.
    let centres: Vec<(f64, f64)> = nodes.iter().map(|q| (q.x, q.y)).collect();
    for (k, q) in nodes.iter_mut().enumerate() {
        let dirs: Vec<(f64, f64)> = p.adj[k]
            .iter()
            .map(|&v| {
                let (dx, dy) = (centres[v].0 - q.x, centres[v].1 - q.y);
                let l = (dx * dx + dy * dy).sqrt().max(1e-9);
                (dx / l, dy / l)
            })
            .collect();
        let nw = q
            .note
            .as_ref()
            .map(|s| text_width(s, NOTE_SIZE, false))
            .unwrap_or(0.0);
        let below = q.half_h + NOTE_SIZE + 1.0;
        let above = -q.half_h - 4.0;
        let side = q.half_w + nw / 2.0 + 2.0;
        let candidates = [
            ((0.0, below), (0.0, 1.0)),
            ((0.0, above), (0.0, -1.0)),
            ((side, below), (0.8, 0.6)),
            ((-side, below), (-0.8, 0.6)),
            ((side, above), (0.8, -0.6)),
            ((-side, above), (-0.8, -0.6)),
        ];
        // A candidate is free when no bond of the node passes through its box (sampled every
        // 2 px over the first 120 px of each bond).
        let free = |(ox, oy): (f64, f64)| -> bool {
            let (cx, base) = (q.x + ox, q.y + oy);
            let bx = [
                cx - nw / 2.0 - 1.0,
                base - 0.8 * NOTE_SIZE - 1.0,
                cx + nw / 2.0 + 1.0,
                base + 0.25 * NOTE_SIZE + 1.0,
            ];
            dirs.iter().all(|d| {
                (0..60).all(|i| {
                    let t = 2.0 * i as f64;
                    let (x, y) = (q.x + t * d.0, q.y + t * d.1);
                    !(x > bx[0] && x < bx[2] && y > bx[1] && y < bx[3])
                })
            })
        };
        let pick = candidates
            .iter()
            .find(|(o, _)| free(*o))
            .unwrap_or(&candidates[0]);
        q.note_at = (q.x + pick.0 .0, q.y + pick.0 .1);
    }
    // Bonds. Their labels avoid the node labels, the notes and each other.
    let mut occupied: Vec<[f64; 4]> = Vec::new();
    for q in &nodes {
        let w = text_width(&q.label, LABEL_SIZE, false);
        occupied.push([
            q.x - w / 2.0 - 2.0,
            q.y - q.half_h,
            q.x + w / 2.0 + 2.0,
            q.y + q.half_h,
        ]);
        if let Some(note) = &q.note {
            let w = text_width(note, NOTE_SIZE, false);
            let (cx, base) = q.note_at;
            occupied.push([
                cx - w / 2.0 - 2.0,
                base - 0.8 * NOTE_SIZE - 1.0,
                cx + w / 2.0 + 2.0,
                base + 0.25 * NOTE_SIZE + 1.0,
            ]);
        }
    }
    let mut bonds = Vec::new();
    let mut footer = Vec::new();
    if parts.len() > 1 {
        for (d, names) in &parts {
            footer.push(format!("{d}: {}", names.join(", ")));
        }
    }
    for (b, bond) in graph.bonds.iter().enumerate() {
        if bond.from >= n || bond.to >= n {
            continue;
        }
        let (a, z) = (&nodes[bond.from], &nodes[bond.to]);
        let from = edge_point(a, (z.x, z.y));
        let to = edge_point(z, (a.x, a.y));
        let label = (b + 1).to_string();
        let mut named = Vec::new();
        if let Some(name) = &bond.name {
            named.push(format!("`{name}`"));
        }
        if let Some(port) = graph.ports.iter().find(|p| p.bond == b) {
            named.push(format!("port {}", port.name));
        }
        if !named.is_empty() {
            footer.push(format!("bond {label}: {}", named.join(", ")));
        }
        // The label sits beside the bond, at the first free place: the middle on the side away
        // from the barb, then the other side, then nearer either end.
        let len = ((to.0 - from.0).powi(2) + (to.1 - from.1).powi(2))
            .sqrt()
            .max(1e-9);
        let (nx, ny) = (-(to.1 - from.1) / len, (to.0 - from.0) / len);
        let lw = text_width(&label, NOTE_SIZE, false);
        // Far enough that the box clears the line whatever its direction.
        let off = 6.0 + (lw / 2.0) * nx.abs() + 0.5 * NOTE_SIZE * ny.abs();
        let mut label_at = None;
        let mut first = None;
        'search: for (t, k) in [0.5, 0.35, 0.65, 0.2, 0.8]
            .iter()
            .flat_map(|t| [1.0, 1.8].map(|k| (*t, k)))
        {
            for side in [-1.0, 1.0] {
                let (mx, my) = (from.0 + t * (to.0 - from.0), from.1 + t * (to.1 - from.1));
                let at = (mx + side * nx * off * k, my + side * ny * off * k);
                first.get_or_insert(at);
                let bx = note_box(&label, at);
                if !occupied.iter().any(|o| overlap(o, &bx)) {
                    label_at = Some(at);
                    break 'search;
                }
            }
        }
        let label_at = label_at.or(first).expect("a candidate");
        occupied.push(note_box(&label, label_at));
        bonds.push(PlacedBond {
            bond: b,
            from,
            to,
            stroke: causality.effort_to.get(b).copied().unwrap_or(End::To),
            label,
            label_at,
        });
    }
    // Bond labels beyond the nodes' extent widen the canvas (shifting everything if needed).
    let (mut lo_x, mut lo_y, mut hi_x, mut hi_y) = (f64::INFINITY, f64::INFINITY, 0.0f64, 0.0f64);
    let notes = nodes.iter().filter_map(|q| {
        q.note
            .as_ref()
            .map(|n| (n.as_str(), (q.note_at.0, q.note_at.1 - 0.36 * NOTE_SIZE)))
    });
    for (label, at) in bonds
        .iter()
        .map(|b| (b.label.as_str(), b.label_at))
        .chain(notes)
    {
        let bx = note_box(label, at);
        lo_x = lo_x.min(bx[0]);
        lo_y = lo_y.min(bx[1]);
        hi_x = hi_x.max(bx[2]);
        hi_y = hi_y.max(bx[3]);
    }
    let dx = if lo_x < 8.0 { 8.0 - lo_x } else { 0.0 };
    let dy = if lo_y < 40.0 { 40.0 - lo_y } else { 0.0 };
    for q in &mut nodes {
        q.x += dx;
        q.y += dy;
        q.note_at = (q.note_at.0 + dx, q.note_at.1 + dy);
    }
    for b in &mut bonds {
        b.from = (b.from.0 + dx, b.from.1 + dy);
        b.to = (b.to.0 + dx, b.to.1 + dy);
        b.label_at = (b.label_at.0 + dx, b.label_at.1 + dy);
    }
    let mut width = (width + dx).max(hi_x + dx + 8.0);
    let mut height = (height + dy).max(hi_y + dy + 8.0);
    // The footer: the named bonds and the ports, one line each.
    let mut footer_lines = Vec::new();
    let mut fy = height + 4.0;
    for line in footer {
        width = width.max(text_width(&line, NOTE_SIZE, false) + 2.0 * MARGIN);
        footer_lines.push((line, (MARGIN, fy)));
        fy += NOTE_SIZE + 5.0;
    }
    if !footer_lines.is_empty() {
        height = fy + 8.0;
    }
    Drawing {
        name: graph.name.clone(),
        width,
        height,
        nodes,
        bonds,
        title,
        footer: footer_lines,
    }
}

/// The box of a bond label centred at `at`, with a margin of 2 px.
fn note_box(label: &str, at: (f64, f64)) -> [f64; 4] {
    let w = text_width(label, NOTE_SIZE, false);
    let base = at.1 + 0.36 * NOTE_SIZE;
    [
        at.0 - w / 2.0 - 2.0,
        base - 0.8 * NOTE_SIZE - 2.0,
        at.0 + w / 2.0 + 2.0,
        base + 0.25 * NOTE_SIZE + 2.0,
    ]
}

fn overlap(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// A line segment `(x1, y1, x2, y2)`.
type Segment = (f64, f64, f64, f64);

/// The half-length of a causal stroke, px, where no other stroke is near.
const STROKE_HALF: f64 = 7.0;

/// The shortest half-length a stroke is shortened to, px.
const STROKE_HALF_MIN: f64 = 3.5;

/// The distance from point `p` to segment `s`.
fn point_segment_distance(p: (f64, f64), s: Segment) -> f64 {
    let (dx, dy) = (s.2 - s.0, s.3 - s.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - s.0) * dx + (p.1 - s.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p.0 - s.0 - t * dx).powi(2) + (p.1 - s.1 - t * dy).powi(2)).sqrt()
}

/// The distance between two segments: zero when they cross, else the least distance from an
/// end point of one to the other.
fn segment_distance(a: Segment, b: Segment) -> f64 {
    let cross = |o: (f64, f64), p: (f64, f64), q: (f64, f64)| {
        (p.0 - o.0) * (q.1 - o.1) - (p.1 - o.1) * (q.0 - o.0)
    };
    let (a0, a1, b0, b1) = ((a.0, a.1), (a.2, a.3), (b.0, b.1), (b.2, b.3));
    let (d1, d2) = (cross(b0, b1, a0), cross(b0, b1, a1));
    let (d3, d4) = (cross(a0, a1, b0), cross(a0, a1, b1));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return 0.0;
    }
    point_segment_distance(a0, b)
        .min(point_segment_distance(a1, b))
        .min(point_segment_distance(b0, a))
        .min(point_segment_distance(b1, a))
}

/// The half-length of every bond's causal stroke: [`STROKE_HALF`], except where two strokes at
/// one node would meet (two bonds leaving a junction at a small angle, whose strokes crossed in a
/// caret): both are shortened together, down to [`STROKE_HALF_MIN`], until they are 2 px apart.
pub(super) fn stroke_half_lengths(d: &Drawing) -> Vec<f64> {
    let mut half = vec![STROKE_HALF; d.bonds.len()];
    for i in 0..d.bonds.len() {
        for j in i + 1..d.bonds.len() {
            while half[i].min(half[j]) > STROKE_HALF_MIN
                && segment_distance(marks(&d.bonds[i], half[i]).1, marks(&d.bonds[j], half[j]).1)
                    < 2.0
            {
                half[i] = (half[i] - 0.5).max(STROKE_HALF_MIN);
                half[j] = (half[j] - 0.5).max(STROKE_HALF_MIN);
            }
        }
    }
    half
}

/// The half-arrow barb at the head of a bond and the causal stroke (of half-length `half`), as
/// line segments.
pub(super) fn marks(b: &PlacedBond, half: f64) -> (Segment, Segment) {
    let (x0, y0) = b.from;
    let (x1, y1) = b.to;
    let len = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt().max(1e-9);
    let (ux, uy) = ((x1 - x0) / len, (y1 - y0) / len);
    let (nx, ny) = (-uy, ux);
    // The barb: from the tip back 11 px and 7 px to the side (the side of +n).
    let barb = (x1, y1, x1 - 11.0 * ux + 7.0 * nx, y1 - 11.0 * uy + 7.0 * ny);
    let (sx, sy) = match b.stroke {
        End::To => (x1, y1),
        End::From => (x0, y0),
    };
    let stroke = (
        sx - half * nx,
        sy - half * ny,
        sx + half * nx,
        sy + half * ny,
    );
    (barb, stroke)
}

mod causal;
mod draw;
#[cfg(test)]
mod tests;

pub use causal::{
    causal_assignment, causality_text, CausalAssignment, CausalBond, StorageCausality,
};
pub use draw::{svg, tex_escape, text_boxes, tikz};
