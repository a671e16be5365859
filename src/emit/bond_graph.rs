//! Bond-graph drawings (SVG and TikZ) and the text of a causal assignment.
//!
//! A drawing shows each junction (`0`, `1`), two-port (`TF`, `GY`) and one-port element (`Se`,
//! `Sf`, `R`, `C`, `I`, unknown) as its label `kind:name`, each bond as a line with a half-arrow at
//! its head (positive power flows from `from` to `to`), the bond's number at its middle, and the
//! causal stroke: a short bar across the bond at the end that *receives the effort* (Karnopp,
//! Margolis and Rosenberg's convention: the effort is imposed on the element at the stroke). Each
//! storage element in integral causality is annotated with its state variable (`p_Im` for an
//! inertance, `q_Ck` for a compliance, the names of `crate::bondgraph::state`); one in derivative
//! causality is marked `derivative`.
//!
//! # Layout
//! The *backbone* is the subgraph of junctions and two-ports; one-ports are its leaves. The
//! longest path of the backbone (found by two breadth-first searches) is drawn as a horizontal
//! spine; each spine node gets a column wide enough for its leaves, which alternate above and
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

use crate::bondgraph::causality::{Causality, CausalityWarning, End};
use crate::bondgraph::model::{BondGraph, NodeKind};
use crate::plot::{text_width, TextBox, TextRole};
use serde::Serialize;
use std::collections::{BTreeSet, VecDeque};
use std::fmt::Write as _;

/// Horizontal distance between a junction and its leaves' row, and between rows.
const LEAF_DY: f64 = 78.0;
/// Gap between neighbouring labels.
const LABEL_GAP: f64 = 34.0;
/// The label font size in pixels.
const LABEL_SIZE: f64 = 14.0;
/// The annotation font size (bond numbers, state variables).
const NOTE_SIZE: f64 = 11.0;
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
        _ => None,
    }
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

/// Lays the graph out (see the module docs).
pub fn layout(graph: &BondGraph, causality: &Causality) -> Drawing {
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
        let path = spine(&p.adj, start, false, &allowed);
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
    let title = format!("bond graph `{}` ({} domain)", graph.name, graph.domain);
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
fn stroke_half_lengths(d: &Drawing) -> Vec<f64> {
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
fn marks(b: &PlacedBond, half: f64) -> (Segment, Segment) {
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

/// The boxes of every text of the drawing (node labels, notes, bond labels, the title).
pub fn text_boxes(d: &Drawing) -> Vec<TextBox> {
    let mut out = Vec::new();
    let tb = |text: &str, cx: f64, baseline: f64, size: f64, role: TextRole| {
        let w = text_width(text, size, false);
        TextBox {
            text: text.into(),
            role,
            x0: cx - w / 2.0,
            y0: baseline - 0.8 * size,
            x1: cx + w / 2.0,
            y1: baseline + 0.25 * size,
        }
    };
    out.push(tb(&d.title, d.width / 2.0, 24.0, 15.0, TextRole::Title));
    for n in &d.nodes {
        out.push(tb(
            &n.label,
            n.x,
            n.y + 0.36 * LABEL_SIZE,
            LABEL_SIZE,
            TextRole::PointLabel,
        ));
        if let Some(note) = &n.note {
            out.push(tb(
                note,
                n.note_at.0,
                n.note_at.1,
                NOTE_SIZE,
                TextRole::PointLabel,
            ));
        }
    }
    for (line, (x, y)) in &d.footer {
        let w = text_width(line, NOTE_SIZE, false);
        out.push(tb(line, x + w / 2.0, *y, NOTE_SIZE, TextRole::LineLabel));
    }
    for b in &d.bonds {
        out.push(tb(
            &b.label,
            b.label_at.0,
            b.label_at.1 + 0.36 * NOTE_SIZE,
            NOTE_SIZE,
            TextRole::LineLabel,
        ));
    }
    out
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The drawing as an SVG document.
pub fn svg(d: &Drawing) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#,
        w = d.width,
        h = d.height
    );
    out.push_str("<style>line{stroke:#000;stroke-width:1.4} .stroke{stroke:#c00;stroke-width:2.4} .label{font-size:14px} .junction{font-size:14px;font-weight:bold} .note{font-size:11px;fill:#1f5fa8;font-style:italic} .bond{font-size:11px;fill:#555} .warn{fill:#c00} .title{font-size:15px;font-weight:bold}</style>\n");
    let _ = writeln!(
        out,
        r##"<rect x="0" y="0" width="{:.0}" height="{:.0}" fill="#fff"/>"##,
        d.width, d.height
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="24" class="title" text-anchor="middle">{}</text>"#,
        d.width / 2.0,
        escape(&d.title)
    );
    let halves = stroke_half_lengths(d);
    for (b, &half) in d.bonds.iter().zip(&halves) {
        let (barb, stroke) = marks(b, half);
        let _ = writeln!(
            out,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"/><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"/><line class="stroke" x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"/>"#,
            b.from.0,
            b.from.1,
            b.to.0,
            b.to.1,
            barb.0,
            barb.1,
            barb.2,
            barb.3,
            stroke.0,
            stroke.1,
            stroke.2,
            stroke.3
        );
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" class="bond" text-anchor="middle">{}</text>"#,
            b.label_at.0,
            b.label_at.1 + 0.36 * NOTE_SIZE,
            escape(&b.label)
        );
    }
    for (line, (x, y)) in &d.footer {
        let _ = writeln!(
            out,
            r#"<text x="{x:.1}" y="{y:.1}" class="bond">{}</text>"#,
            escape(line)
        );
    }
    for n in &d.nodes {
        let class = if n.label == "0" || n.label == "1" {
            "junction"
        } else {
            "label"
        };
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" class="{class}" text-anchor="middle">{}</text>"#,
            n.x,
            n.y + 0.36 * LABEL_SIZE,
            escape(&n.label)
        );
        if let Some(note) = &n.note {
            let warn = if note == "derivative" { " warn" } else { "" };
            let _ = writeln!(
                out,
                r#"<text x="{:.1}" y="{:.1}" class="note{warn}" text-anchor="middle">{}</text>"#,
                n.note_at.0,
                n.note_at.1,
                escape(note)
            );
        }
    }
    out.push_str("</svg>\n");
    out
}

/// Escapes text for LaTeX.
pub fn tex_escape(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '_' | '%' | '&' | '#' | '$' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            '\\' => out.push_str("\\textbackslash{}"),
            c => out.push(c),
        }
    }
    out
}

/// The drawing as a standalone LaTeX document with one TikZ picture (the SVG's geometry, 1 px =
/// 0.35 mm, `y` upwards).
pub fn tikz(d: &Drawing) -> String {
    let mut out = String::new();
    out.push_str("% bond graph drawn by cauer; compile with pdflatex\n");
    out.push_str("\\documentclass[tikz,border=4pt]{standalone}\n\\usetikzlibrary{arrows.meta}\n\\begin{document}\n");
    out.push_str("\\begin{tikzpicture}[x=0.35mm,y=-0.35mm,font=\\sffamily]\n");
    out.push_str("\\tikzset{bond/.style={line width=0.5pt},causal/.style={red!75!black,line width=0.9pt},note/.style={font=\\sffamily\\scriptsize\\itshape,blue!60!black},bondlabel/.style={font=\\sffamily\\scriptsize,gray}}\n");
    let _ = writeln!(
        out,
        "\\node[font=\\sffamily\\bfseries] at ({:.1},{:.1}) {{{}}};",
        d.width / 2.0,
        20.0,
        tex_escape(&d.title)
    );
    let halves = stroke_half_lengths(d);
    for (b, &half) in d.bonds.iter().zip(&halves) {
        let (barb, stroke) = marks(b, half);
        let _ = writeln!(
            out,
            "\\draw[bond] ({:.1},{:.1}) -- ({:.1},{:.1}) -- ({:.1},{:.1});",
            b.from.0, b.from.1, b.to.0, b.to.1, barb.2, barb.3
        );
        let _ = writeln!(
            out,
            "\\draw[causal] ({:.1},{:.1}) -- ({:.1},{:.1});",
            stroke.0, stroke.1, stroke.2, stroke.3
        );
        let _ = writeln!(
            out,
            "\\node[bondlabel] at ({:.1},{:.1}) {{{}}};",
            b.label_at.0,
            b.label_at.1,
            tex_escape(&b.label)
        );
    }
    for n in &d.nodes {
        let bold = if n.label == "0" || n.label == "1" {
            "\\bfseries "
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "\\node at ({:.1},{:.1}) {{{bold}{}}};",
            n.x,
            n.y,
            tex_escape(&n.label)
        );
        if let Some(note) = &n.note {
            let _ = writeln!(
                out,
                "\\node[note] at ({:.1},{:.1}) {{{}}};",
                n.note_at.0,
                n.note_at.1 - 0.36 * NOTE_SIZE,
                tex_escape(note)
            );
        }
    }
    for (line, (x, y)) in &d.footer {
        let _ = writeln!(
            out,
            "\\node[bondlabel,anchor=base west] at ({x:.1},{y:.1}) {{{}}};",
            tex_escape(line)
        );
    }
    out.push_str("\\end{tikzpicture}\n\\end{document}\n");
    out
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bondgraph::causality::assign_causality;
    use crate::bondgraph::model::{BondGraph, Domain, NodeKind};
    use crate::symbolic::SymRational;

    fn one() -> SymRational {
        SymRational::constant(crate::number::rat(1))
    }

    /// A ladder of `n` cells: Se -> 1 (R, I) -> 0 (C) -> 1 (R, I) -> ...
    pub(crate) fn ladder(n: usize) -> BondGraph {
        let mut g = BondGraph::new("ladder", Domain::Translational);
        g.add("u", NodeKind::Se).unwrap();
        let mut prev = "u".to_string();
        for k in 0..n {
            let (j, kind) = if k % 2 == 0 {
                (format!("j{k}"), NodeKind::One)
            } else {
                (format!("j{k}"), NodeKind::Zero)
            };
            g.add(&j, kind.clone()).unwrap();
            g.bond(&prev, &j).unwrap();
            if kind == NodeKind::One {
                g.add(&format!("R{k}"), NodeKind::R(one())).unwrap();
                g.add(&format!("I{k}"), NodeKind::I(one())).unwrap();
                g.bond(&j, &format!("R{k}")).unwrap();
                g.bond(&j, &format!("I{k}")).unwrap();
            } else {
                g.add(&format!("C{k}"), NodeKind::C(one())).unwrap();
                g.bond(&j, &format!("C{k}")).unwrap();
            }
            prev = j;
        }
        g
    }

    fn assert_clean(d: &Drawing) {
        let boxes = text_boxes(d);
        for (i, a) in boxes.iter().enumerate() {
            assert!(
                a.x0 >= 0.0 && a.y0 >= 0.0 && a.x1 <= d.width && a.y1 <= d.height,
                "{a:?} leaves the {}x{} canvas",
                d.width,
                d.height
            );
            for b in &boxes[i + 1..] {
                assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
            }
        }
    }

    #[test]
    fn a_thirty_element_graph_is_drawn_without_collisions() {
        let g = ladder(12);
        assert!(g.nodes.len() >= 30, "{}", g.nodes.len());
        let c = assign_causality(&g);
        let d = layout(&g, &c);
        assert_clean(&d);
        let svg = svg(&d);
        assert_eq!(svg.matches("class=\"stroke\"").count(), g.bonds.len());
        assert!(svg.contains("state p_I0") && svg.contains("state q_C1"));
        let tikz = tikz(&d);
        assert!(tikz.contains("\\documentclass[tikz") && tikz.contains("state p\\_I0"));
    }

    /// Two bonds that leave a junction at a small angle: their causal strokes are shortened so
    /// that they do not meet (on the flagship they crossed in a caret at the top of the
    /// 1-junction).
    #[test]
    fn causal_strokes_at_one_junction_do_not_meet() {
        let mut g = BondGraph::new("star", Domain::Rotational);
        g.add("u", NodeKind::Se).unwrap();
        g.add("j", NodeKind::One).unwrap();
        g.bond("u", "j").unwrap();
        for k in 0..5 {
            g.add(&format!("R{k}"), NodeKind::R(one())).unwrap();
            g.bond("j", &format!("R{k}")).unwrap();
        }
        g.add("I", NodeKind::I(one())).unwrap();
        g.bond("j", "I").unwrap();
        let d = layout(&g, &assign_causality(&g));
        let halves = stroke_half_lengths(&d);
        let full = vec![STROKE_HALF; d.bonds.len()];
        let mut met_before = 0;
        for i in 0..d.bonds.len() {
            for j in i + 1..d.bonds.len() {
                let (a, b) = (
                    marks(&d.bonds[i], halves[i]).1,
                    marks(&d.bonds[j], halves[j]).1,
                );
                assert!(
                    segment_distance(a, b) >= 2.0 || halves[i].min(halves[j]) <= STROKE_HALF_MIN,
                    "strokes of bonds {i} and {j} meet"
                );
                let (a, b) = (marks(&d.bonds[i], full[i]).1, marks(&d.bonds[j], full[j]).1);
                if segment_distance(a, b) < 2.0 {
                    met_before += 1;
                }
            }
        }
        assert!(
            met_before > 0,
            "no two full-length strokes met: the test means nothing"
        );
        assert!(halves.iter().all(|&h| h >= STROKE_HALF_MIN));
    }

    #[test]
    fn segment_distance_is_zero_for_crossing_segments() {
        assert_eq!(
            segment_distance((0.0, 0.0, 2.0, 2.0), (0.0, 2.0, 2.0, 0.0)),
            0.0
        );
        assert!((segment_distance((0.0, 0.0, 1.0, 0.0), (0.0, 3.0, 1.0, 3.0)) - 3.0).abs() < 1e-12);
        assert!((segment_distance((0.0, 0.0, 1.0, 0.0), (2.0, 0.0, 3.0, 0.0)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn causality_text_lists_strokes_and_states() {
        let g = ladder(2);
        let c = assign_causality(&g);
        let a = causal_assignment(&g, &c);
        let text = causality_text(&a);
        // The source imposes the effort on the first junction.
        assert_eq!(a.bonds[0].effort_to, "j0");
        assert!(
            text.contains("I0 (I): integral causality, state p_I0"),
            "{text}"
        );
        assert!(
            text.contains("C1 (C): integral causality, state q_C1"),
            "{text}"
        );
    }
}
