//! The two layouts of the schematics and their sizes.
//!
//! - *Between two terminals* (mechanical networks, as Smith's inerter papers draw them): a
//!   chain ([`Node::Series`]) runs left to right, the members of a parallel connection
//!   ([`Node::Parallel`]) are stacked between two vertical bars, terminals at mid-height.
//! - *A ladder over a return rail* (electrical networks, IEEE 315 / IEC 60617): the port on the
//!   left (`p` on the upper rail, `n` on the return rail below), series arms on the upper rail,
//!   shunt arms between the rails, drawn vertically, the ladder continuing to the right
//!   ([`columns`] reads the tree as such a sequence; TikZ uses it too).

use super::canvas::{text_width, Axis, Canvas, LABEL_SIZE, SYMBOL_L};
use crate::domain::{Node, Part};
use crate::emit::value::value_text;

/// The height of a horizontal part with its labels.
pub const PART_H: f64 = 64.0;
/// The room of the vertical bars of a parallel connection.
pub const BUS: f64 = 16.0;
/// The gap between the members of a parallel connection.
pub const GAP: f64 = 10.0;
/// The height of a vertical part (symbol and leads).
pub const PART_V: f64 = 84.0;
/// The offset of a vertical part's axis from its left edge.
pub const V_AXIS: f64 = 17.0;
/// Significant digits of values in drawings (where a value must be rounded).
pub const SIG: usize = 4;

/// The value of `p` as it is drawn.
pub fn value_label(p: &Part) -> String {
    value_text(&p.value, p.kind.unit(), SIG)
}

fn label_w(p: &Part) -> f64 {
    text_width(&p.name, LABEL_SIZE).max(text_width(&value_label(p), LABEL_SIZE))
}

/// Width and height of a node drawn between two terminals, left to right.
pub fn hsize(n: &Node) -> (f64, f64) {
    match n {
        Node::Part(p) => ((label_w(p) + 14.0).max(SYMBOL_L + 24.0), PART_H),
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => (40.0, PART_H),
        Node::Series(c) => c
            .iter()
            .map(hsize)
            .fold((0.0, 0.0), |(w, h), (a, b)| (w + a, f64::max(h, b))),
        Node::Parallel(c) => {
            let w = c.iter().map(|x| hsize(x).0).fold(0.0, f64::max);
            let h: f64 = c.iter().map(|x| hsize(x).1).sum::<f64>() + GAP * (c.len() as f64 - 1.0);
            (w + 2.0 * BUS, h)
        }
    }
}

/// Draws `n` left to right with its top-left corner at `(x, y)`; its terminals are at
/// mid-height.
pub fn hdraw(cv: &mut Canvas, n: &Node, x: f64, y: f64) {
    let (w, h) = hsize(n);
    let ym = y + h / 2.0;
    match n {
        Node::Part(p) => {
            let cx = x + w / 2.0;
            let x0 = cx - SYMBOL_L / 2.0;
            cv.wire((x, ym), (x0, ym));
            cv.symbol(p, x0, ym, Axis::Horizontal);
            if p.kind != crate::domain::PartKind::Mass {
                cv.wire((x0 + SYMBOL_L, ym), (x + w, ym));
            } else {
                // The mass's second terminal is the frame: a dashed line to it.
                let _ = std::fmt::Write::write_fmt(
                    &mut cv.body,
                    format_args!(
                        "<line x1=\"{:.1}\" y1=\"{ym:.1}\" x2=\"{:.1}\" y2=\"{ym:.1}\" class=\"dashed\"/>\n",
                        x0 + SYMBOL_L - 8.0,
                        x + w
                    ),
                );
                cv.ground(x + w, ym);
            }
            name_and_value(cv, p, cx, ym, Axis::Horizontal);
        }
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => cv.wire((x, ym), (x + w, ym)),
        Node::Series(c) => {
            let mut cx = x;
            for k in c {
                let (kw, kh) = hsize(k);
                hdraw(cv, k, cx, ym - kh / 2.0);
                cx += kw;
            }
        }
        Node::Parallel(c) => {
            let (left, right) = (x + BUS, x + w - BUS);
            cv.wire((x, ym), (left, ym));
            cv.wire((right, ym), (x + w, ym));
            let mut cy = y;
            let (mut top, mut bottom) = (ym, ym);
            for k in c {
                let (kw, kh) = hsize(k);
                let km = cy + kh / 2.0;
                // Each member centred between the bars.
                let kx = left + (right - left - kw) / 2.0;
                cv.wire((left, km), (kx, km));
                hdraw(cv, k, kx, cy);
                cv.wire((kx + kw, km), (right, km));
                top = top.min(km);
                bottom = bottom.max(km);
                cy += kh + GAP;
            }
            cv.wire((left, top), (left, bottom));
            cv.wire((right, top), (right, bottom));
        }
    }
}

/// Width, height and axis offset (from the left edge) of a node drawn top to bottom.
pub fn vsize(n: &Node) -> (f64, f64, f64) {
    match n {
        Node::Part(p) => (V_AXIS + 20.0 + label_w(p), PART_V, V_AXIS),
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => (2.0 * V_AXIS, 40.0, V_AXIS),
        Node::Series(c) => {
            let s: Vec<_> = c.iter().map(vsize).collect();
            let axis = s.iter().map(|t| t.2).fold(0.0, f64::max);
            let right = s.iter().map(|t| t.0 - t.2).fold(0.0, f64::max);
            (axis + right, s.iter().map(|t| t.1).sum(), axis)
        }
        Node::Parallel(c) => {
            let s: Vec<_> = c.iter().map(vsize).collect();
            let w = s.iter().map(|t| t.0).sum::<f64>() + GAP * (s.len() as f64 - 1.0);
            let h = s.iter().map(|t| t.1).fold(0.0, f64::max) + 2.0 * BUS;
            (w, h, s[0].2)
        }
    }
}

/// Draws `n` top to bottom on the vertical axis `x`, from `y0` to `y1` (at least its height).
pub fn vdraw(cv: &mut Canvas, n: &Node, x: f64, y0: f64, y1: f64) {
    match n {
        Node::Part(p) => {
            let cy = (y0 + y1) / 2.0;
            let s0 = cy - SYMBOL_L / 2.0;
            cv.wire((x, y0), (x, s0));
            cv.symbol(p, x, s0, Axis::Vertical);
            cv.wire((x, s0 + SYMBOL_L), (x, y1));
            name_and_value(cv, p, x, cy, Axis::Vertical);
        }
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => cv.wire((x, y0), (x, y1)),
        Node::Series(c) => {
            let natural: f64 = c.iter().map(|k| vsize(k).1).sum();
            let extra = ((y1 - y0) - natural).max(0.0) / c.len() as f64;
            let mut y = y0;
            for k in c {
                let h = vsize(k).1 + extra;
                vdraw(cv, k, x, y, y + h);
                y += h;
            }
        }
        Node::Parallel(c) => {
            let (top, bottom) = (y0 + BUS, y1 - BUS);
            cv.wire((x, y0), (x, top));
            cv.wire((x, bottom), (x, y1));
            let first = vsize(&c[0]).2;
            let mut left = x - first;
            let mut last = x;
            for k in c {
                let (kw, _, ka) = vsize(k);
                let kx = left + ka;
                vdraw(cv, k, kx, top, bottom);
                last = kx;
                left += kw + GAP;
            }
            cv.wire((x, top), (last, top));
            cv.wire((x, bottom), (last, bottom));
        }
    }
}

/// The name (with its index as a subscript) and the value of a part: above and below a
/// horizontal part, to the right of a vertical one.
fn name_and_value(cv: &mut Canvas, p: &Part, x: f64, y: f64, axis: Axis) {
    let name = super::canvas::subscripted(&p.name);
    let value = value_label(p);
    match axis {
        Axis::Horizontal => {
            cv.text_sized(x, y - 19.0, &p.name, "name", "middle", LABEL_SIZE, &name);
            cv.text(x, y + 30.0, &value, "value", "middle");
        }
        Axis::Vertical => {
            let lx = x + 20.0;
            cv.text_sized(lx, y - 3.0, &p.name, "name", "start", LABEL_SIZE, &name);
            cv.text(lx, y + 12.0, &value, "value", "start");
        }
    }
}

/// One column of a ladder.
#[derive(Debug, Clone, Copy)]
pub enum Column<'a> {
    /// A series arm on the upper rail, drawn left to right.
    Series(&'a Node),
    /// A shunt arm between the rails, drawn top to bottom.
    Shunt(&'a Node),
    /// The end of the ladder closed by a wire to the return rail.
    Close,
}

/// Whether a node holds a parallel connection inside a chain (a ladder continues through it).
fn deep(n: &Node) -> bool {
    match n {
        Node::Part(_) => false,
        Node::Series(c) => c.iter().any(|k| matches!(k, Node::Parallel(_))),
        Node::Parallel(c) => c.iter().any(|k| matches!(k, Node::Series(_))),
    }
}

/// The tree read as a ladder from its port: series arms on the upper rail and shunt arms to the
/// return rail, left to right. A parallel connection makes each member a shunt arm, except one
/// chain holding a further parallel connection, which continues the ladder to the right; a chain
/// puts its members on the upper rail, except the one parallel connection through which the
/// ladder continues (a single part last in a chain of parts becomes the last shunt arm); a chain
/// of two or more simple parallel connections (a Foster form) stays on the upper rail, closed by
/// a wire to the return rail.
pub fn columns(n: &Node) -> Vec<Column<'_>> {
    let mut out = Vec::new();
    ladder(n, &mut out);
    out
}

fn ladder<'a>(n: &'a Node, out: &mut Vec<Column<'a>>) {
    match n {
        Node::Part(_) => out.push(Column::Shunt(n)),
        Node::Series(c) if c.is_empty() => out.push(Column::Close),
        Node::Parallel(c) if c.is_empty() => {}
        Node::Parallel(c) => {
            let cont = c
                .iter()
                .enumerate()
                .filter(|(_, k)| matches!(k, Node::Series(_)) && deep(k))
                .max_by(|a, b| hsize(a.1).0.total_cmp(&hsize(b.1).0))
                .map(|(i, _)| i);
            for (i, k) in c.iter().enumerate() {
                if Some(i) != cont {
                    out.push(Column::Shunt(k));
                }
            }
            if let Some(i) = cont {
                ladder(&c[i], out);
            }
        }
        Node::Series(c) => {
            let parallels: Vec<usize> = (0..c.len())
                .filter(|&i| matches!(c[i], Node::Parallel(_)))
                .collect();
            let cont = c
                .iter()
                .rposition(|k| matches!(k, Node::Parallel(_)) && deep(k))
                .or(match parallels.as_slice() {
                    [one] => Some(*one),
                    [] => Some(c.len() - 1),
                    _ => None,
                });
            for (i, k) in c.iter().enumerate() {
                if Some(i) != cont {
                    out.push(Column::Series(k));
                }
            }
            match cont {
                Some(i) => ladder(&c[i], out),
                None => out.push(Column::Close),
            }
        }
    }
}
