//! The drawing surface of the schematics: wires, symbols and labels recorded as geometry (for
//! the collision tests and the junction dots) and written as SVG.
//!
//! Every part symbol is drawn along an axis of length [`SYMBOL_L`] from its first terminal, in
//! local coordinates `(u, v)`: `u` along the axis, `v` across it. A horizontal part maps `(u, v)`
//! to `(x + u, y + v)`, a vertical one to `(x - v, y + u)` (so that the side `v < 0`, above a
//! horizontal part, is on the right of a vertical one, where its labels are).

use crate::domain::{Dot, Part, PartKind};
use std::fmt::Write;

/// The length of a part's symbol along its axis, leads included.
pub const SYMBOL_L: f64 = 60.0;
/// Half the width of the widest symbol across its axis.
pub const SYMBOL_HALF: f64 = 15.0;
/// The font size of part names, values and notes.
pub const LABEL_SIZE: f64 = 12.0;

/// The width of a label of `s` at `size` px (the advance widths of DejaVu Sans, the font of the
/// PNG renderings and the widest of the fonts named, [`crate::plot::text_width`]).
pub fn text_width(s: &str, size: f64) -> f64 {
    crate::plot::text_width(s, size, false)
}

/// A rectangle on the canvas: a text's box or a symbol's.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Area {
    /// The text, or what the symbol is.
    pub text: String,
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

impl Area {
    /// Whether two rectangles overlap (touching edges do not count).
    pub fn overlaps(&self, o: &Area) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    /// Whether the segment from `a` to `b` crosses the inside of the rectangle (Liang-Barsky
    /// clipping).
    pub fn crossed_by(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q <= 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        t0 < t1
    }
}

/// A straight wire (a conductor, a shaft or a rod), for the junction dots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wire {
    /// From.
    pub a: (f64, f64),
    /// To.
    pub b: (f64, f64),
}

/// A recorded label: its text box and the SVG that draws it.
#[derive(Debug, Clone)]
pub struct Label {
    /// Where it is.
    pub bbox: Area,
}

/// The drawing surface.
#[derive(Default)]
pub struct Canvas {
    /// The SVG elements drawn so far (without the wires, which are written at the end).
    pub body: String,
    /// The wires.
    pub wires: Vec<Wire>,
    /// The lines inside symbols (with the wires: what text must not cross).
    pub strokes: Vec<Wire>,
    /// The bounding boxes of the symbols.
    pub symbols: Vec<Area>,
    /// The labels.
    pub labels: Vec<Label>,
    /// The centre of each part, by name (for the coupling brackets).
    pub centers: std::collections::BTreeMap<String, (f64, f64)>,
}

/// The orientation of a part.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Left to right.
    Horizontal,
    /// Top to bottom.
    Vertical,
}

/// A local frame: the first terminal of a symbol and its axis.
#[derive(Debug, Clone, Copy)]
struct Local {
    x: f64,
    y: f64,
    axis: Axis,
}

impl Local {
    fn at(&self, u: f64, v: f64) -> (f64, f64) {
        match self.axis {
            Axis::Horizontal => (self.x + u, self.y + v),
            Axis::Vertical => (self.x - v, self.y + u),
        }
    }
}

/// `p_Is` or `R12` as SVG text with the part after `_` (or the trailing digits) as a subscript.
pub fn subscripted(name: &str) -> String {
    let (base, sub) = match name.split_once('_') {
        Some((b, s)) if !b.is_empty() && !s.is_empty() => (b, s),
        _ => {
            let cut = name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
            if cut == 0 || cut == name.len() {
                return escape(name);
            }
            name.split_at(cut)
        }
    };
    format!(
        r#"{}<tspan baseline-shift="sub" font-size="75%">{}</tspan>"#,
        escape(base),
        escape(sub)
    )
}

/// Text with the crate's plain notations typeset: `K_T` and `Z_e` with subscripts, `^2` as a
/// superscript (the text is measured in its plain form, which is wider).
pub fn rich(s: &str) -> String {
    let sub =
        |a: &str, b: &str| format!(r#"{a}<tspan baseline-shift="sub" font-size="75%">{b}</tspan>"#);
    escape(s)
        .replace("K_T", &sub("K", "T"))
        .replace("Z_e", &sub("Z", "e"))
        .replace("^2", "²")
}

/// XML escapes.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Canvas {
    /// A wire from `a` to `b` (zero-length wires are dropped).
    pub fn wire(&mut self, a: (f64, f64), b: (f64, f64)) {
        if (a.0 - b.0).abs() + (a.1 - b.1).abs() > 1e-9 {
            self.wires.push(Wire { a, b });
        }
    }

    fn stroke(&mut self, pts: &[(f64, f64)], class: &str) {
        let mut s = String::new();
        for (x, y) in pts {
            let _ = write!(s, "{x:.1},{y:.1} ");
        }
        let _ = writeln!(
            self.body,
            r#"<polyline points="{}" class="{class}"/>"#,
            s.trim_end()
        );
        for w in pts.windows(2) {
            self.strokes.push(Wire { a: w[0], b: w[1] });
        }
    }

    /// A label centred at `x` (anchor `middle`) or starting at `x` (`start`), baseline `y`.
    pub fn text(&mut self, x: f64, y: f64, s: &str, class: &str, anchor: &str) {
        let size = if class == "title" { 14.0 } else { LABEL_SIZE };
        self.text_sized(x, y, s, class, anchor, size, &escape(s));
    }

    /// A label whose SVG content is `markup` (tspans), measured as `s`.
    #[allow(clippy::too_many_arguments)]
    pub fn text_sized(
        &mut self,
        x: f64,
        y: f64,
        s: &str,
        class: &str,
        anchor: &str,
        size: f64,
        markup: &str,
    ) {
        let w = crate::plot::text_width(s, size, class == "title");
        let x0 = match anchor {
            "start" => x,
            "end" => x - w,
            _ => x - w / 2.0,
        };
        self.labels.push(Label {
            bbox: Area {
                x0,
                y0: y - 0.78 * size,
                x1: x0 + w,
                y1: y + 0.22 * size,
                text: s.to_string(),
            },
        });
        let _ = writeln!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" class="{class}" text-anchor="{anchor}">{markup}</text>"#
        );
    }

    /// A filled dot (a junction or a coil's polarity).
    pub fn dot(&mut self, x: f64, y: f64, r: f64) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r:.1}" class="fill"/>"#
        );
    }

    /// An open terminal circle.
    pub fn terminal(&mut self, x: f64, y: f64) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.5" class="terminal"/>"#
        );
        self.symbols.push(Area {
            x0: x - 3.5,
            y0: y - 3.5,
            x1: x + 3.5,
            y1: y + 3.5,
            text: "terminal".into(),
        });
    }

    /// A rectangle outline (a two-port's box: its text is inside it, its edges are lines that
    /// no other text may cross).
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64) {
        self.stroke(
            &[(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)],
            "open",
        );
    }

    /// Draws the symbol of `p` with its first terminal at `(x, y)` along `axis`, and records its
    /// leads as wires. Labels are not drawn here.
    pub fn symbol(&mut self, p: &Part, x: f64, y: f64, axis: Axis) {
        let f = Local { x, y, axis };
        let l = SYMBOL_L;
        let (cx, cy) = f.at(l / 2.0, 0.0);
        self.centers.insert(p.name.clone(), (cx, cy));
        let (a, b) = (f.at(0.0, 0.0), f.at(l, 0.0));
        let half = SYMBOL_HALF;
        let (x0, y0) = (a.0.min(b.0), a.1.min(b.1));
        let (x1, y1) = (a.0.max(b.0), a.1.max(b.1));
        let bbox = match axis {
            Axis::Horizontal => (x0, y0 - half, x1, y1 + half),
            Axis::Vertical => (x0 - half, y0, x1 + half, y1),
        };
        self.symbols.push(Area {
            x0: bbox.0,
            y0: bbox.1,
            x1: bbox.2,
            y1: bbox.3,
            text: p.name.clone(),
        });
        let _ = writeln!(self.body, "<g class=\"{}\">", p.kind.json_kind());
        let lead = |c: &mut Canvas, u0: f64, u1: f64| c.wire(f.at(u0, 0.0), f.at(u1, 0.0));
        match p.kind {
            PartKind::Resistor => {
                lead(self, 0.0, 14.0);
                lead(self, 46.0, l);
                self.zigzag(&f, 14.0, 46.0, 6.0, 6);
            }
            PartKind::Spring => {
                lead(self, 0.0, 8.0);
                lead(self, 52.0, l);
                self.zigzag(&f, 8.0, 52.0, 10.0, 8);
            }
            PartKind::TorsionSpring => {
                // A helical torsion spring on the shaft: loops of a trochoid.
                lead(self, 0.0, 10.0);
                lead(self, 50.0, l);
                let turns = 5.0;
                let (r, a, n) = (9.0, 4.0, 100);
                let pi = std::f64::consts::PI;
                let b = 40.0 / (2.0 * pi * turns);
                let pts: Vec<(f64, f64)> = (0..=n)
                    .map(|k| {
                        let t = pi / 2.0 + 2.0 * pi * turns * k as f64 / n as f64;
                        f.at(
                            10.0 + b * (t - pi / 2.0) - a * (t.sin() - 1.0),
                            -r * t.cos(),
                        )
                    })
                    .collect();
                self.stroke(&pts, "open");
            }
            PartKind::Inductor => {
                lead(self, 0.0, 10.0);
                lead(self, 50.0, l);
                let mut pts = Vec::new();
                for k in 0..4 {
                    let u0 = 10.0 + 10.0 * k as f64;
                    for j in 0..=10 {
                        let t = std::f64::consts::PI * j as f64 / 10.0;
                        pts.push(f.at(u0 + 5.0 - 5.0 * t.cos(), -6.0 * t.sin()));
                    }
                }
                self.stroke(&pts, "open");
                if let Some(dot) = p.dot {
                    let u = match dot {
                        Dot::Left => 6.0,
                        Dot::Right => 54.0,
                    };
                    let (dx, dy) = f.at(u, 9.0);
                    self.dot(dx, dy, 2.6);
                }
            }
            PartKind::Capacitor => {
                lead(self, 0.0, 27.0);
                lead(self, 33.0, l);
                self.stroke(&[f.at(27.0, -13.0), f.at(27.0, 13.0)], "plate");
                self.stroke(&[f.at(33.0, -13.0), f.at(33.0, 13.0)], "plate");
            }
            PartKind::Damper => {
                // A dashpot: the cylinder, open towards the first terminal, and the piston.
                lead(self, 0.0, 34.0);
                lead(self, 50.0, l);
                self.stroke(
                    &[
                        f.at(16.0, -11.0),
                        f.at(50.0, -11.0),
                        f.at(50.0, 11.0),
                        f.at(16.0, 11.0),
                    ],
                    "open",
                );
                self.stroke(&[f.at(34.0, -8.0), f.at(34.0, 8.0)], "open");
            }
            PartKind::RotaryDamper => {
                // A viscous coupling: two discs on their shafts with the fluid between them,
                // in a housing fixed to the second shaft.
                lead(self, 0.0, 25.0);
                lead(self, 35.0, l);
                self.stroke(&[f.at(25.0, -12.0), f.at(25.0, 12.0)], "plate");
                self.stroke(&[f.at(35.0, -12.0), f.at(35.0, 12.0)], "plate");
                for v in [-8.0, -2.7, 2.7, 8.0] {
                    self.stroke(&[f.at(27.5, v), f.at(32.5, v)], "thin");
                }
                self.stroke(
                    &[
                        f.at(14.0, -15.0),
                        f.at(46.0, -15.0),
                        f.at(46.0, 15.0),
                        f.at(14.0, 15.0),
                    ],
                    "open",
                );
                self.stroke(&[f.at(46.0, 0.0), f.at(46.0, -15.0)], "open");
            }
            PartKind::Inerter => {
                // Smith's symbol: a flywheel on a plunger in a closed housing.
                lead(self, 0.0, 28.0);
                lead(self, 52.0, l);
                self.stroke(
                    &[
                        f.at(14.0, -11.0),
                        f.at(52.0, -11.0),
                        f.at(52.0, 11.0),
                        f.at(14.0, 11.0),
                        f.at(14.0, -11.0),
                    ],
                    "open",
                );
                let (p0, p1) = (f.at(28.0, -8.0), f.at(36.0, 8.0));
                let _ = writeln!(
                    self.body,
                    r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" class="fill"/>"#,
                    p0.0.min(p1.0),
                    p0.1.min(p1.1),
                    (p0.0 - p1.0).abs(),
                    (p0.1 - p1.1).abs()
                );
            }
            PartKind::RotaryInerter => {
                // A flywheel disc on its shaft.
                lead(self, 0.0, l);
                let (rx, ry) = match axis {
                    Axis::Horizontal => (7.0, 15.0),
                    Axis::Vertical => (15.0, 7.0),
                };
                let _ = writeln!(
                    self.body,
                    r#"<ellipse cx="{cx:.1}" cy="{cy:.1}" rx="{rx}" ry="{ry}" class="disc"/>"#
                );
            }
            PartKind::Mass => {
                // A block whose second terminal is the inertial frame (hatched).
                lead(self, 0.0, 8.0);
                let (p0, p1) = (f.at(8.0, -15.0), f.at(52.0, 15.0));
                let _ = writeln!(
                    self.body,
                    r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" class="disc"/>"#,
                    p0.0.min(p1.0),
                    p0.1.min(p1.1),
                    (p0.0 - p1.0).abs(),
                    (p0.1 - p1.1).abs()
                );
                let _ = writeln!(
                    self.body,
                    r#"<text x="{cx:.1}" y="{:.1}" class="sym" text-anchor="middle">m</text>"#,
                    cy + 4.0
                );
            }
        }
        let _ = writeln!(self.body, "</g>");
    }

    fn zigzag(&mut self, f: &Local, u0: f64, u1: f64, amp: f64, teeth: usize) {
        let step = (u1 - u0) / teeth as f64;
        let mut pts = vec![f.at(u0, 0.0)];
        for k in 0..teeth {
            let v = if k % 2 == 0 { -amp } else { amp };
            pts.push(f.at(u0 + step * (k as f64 + 0.5), v));
        }
        pts.push(f.at(u1, 0.0));
        self.stroke(&pts, "open");
    }

    /// The hatched inertial frame at `(x, y)`, to the right of a vertical line.
    pub fn ground(&mut self, x: f64, y: f64) {
        self.stroke(&[(x, y - 12.0), (x, y + 12.0)], "open");
        for k in 0..4 {
            let yy = y - 12.0 + 6.0 * k as f64;
            self.stroke(&[(x, yy), (x + 6.0, yy + 6.0)], "thin");
        }
        self.symbols.push(Area {
            x0: x,
            y0: y - 12.0,
            x1: x + 6.0,
            y1: y + 12.0,
            text: "frame".into(),
        });
    }

    /// The junction dots: every point where three or more wires meet ([`junctions`]).
    pub fn junction_dots(&mut self) {
        for (x, y) in junctions(&self.wires) {
            self.dot(x, y, 2.4);
        }
    }

    /// The wires as SVG lines.
    pub fn wires_svg(&self) -> String {
        let mut s = String::new();
        for w in &self.wires {
            let _ = writeln!(
                s,
                r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"/>"#,
                w.a.0, w.a.1, w.b.0, w.b.1
            );
        }
        s
    }
}

/// The points where three or more wires meet (an end of one wire on the inside of another
/// counts twice), never a plain corner or a straight joint.
pub fn junctions(wires: &[Wire]) -> Vec<(f64, f64)> {
    let key = |p: (f64, f64)| ((p.0 * 10.0).round() as i64, (p.1 * 10.0).round() as i64);
    let mut ends: std::collections::BTreeMap<(i64, i64), ((f64, f64), usize)> = Default::default();
    for w in wires {
        for p in [w.a, w.b] {
            ends.entry(key(p)).or_insert((p, 0)).1 += 1;
        }
    }
    ends.values()
        .filter(|(p, count)| {
            let inside = wires.iter().filter(|w| strictly_inside(*p, w)).count();
            count + 2 * inside >= 3
        })
        .map(|(p, _)| *p)
        .collect()
}

/// Whether `p` lies on the wire `w` strictly between its ends.
fn strictly_inside(p: (f64, f64), w: &Wire) -> bool {
    let (dx, dy) = (w.b.0 - w.a.0, w.b.1 - w.a.1);
    let len2 = dx * dx + dy * dy;
    if len2 < 1e-12 {
        return false;
    }
    let t = ((p.0 - w.a.0) * dx + (p.1 - w.a.1) * dy) / len2;
    let (qx, qy) = (w.a.0 + t * dx, w.a.1 + t * dy);
    let eps = 0.05 / len2.sqrt();
    t > eps && t < 1.0 - eps && (qx - p.0).abs() < 0.05 && (qy - p.1).abs() < 0.05
}
