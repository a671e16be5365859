//! SVG schematics in the style of the report's figures 20 and 21.
//!
//! The network is drawn between its two port terminals `p` (left) and `n` (right). A chain
//! ([`Node::Series`]) is laid out horizontally, members of a parallel connection
//! ([`Node::Parallel`]) are stacked between two vertical bars. Each part is drawn with its own
//! symbol, its name above and its value with unit below:
//!
//! - spring and torsion spring: a zigzag; damper and rotary damper: a dashpot (an open cylinder
//!   and a piston);
//! - inerter: after Smith's symbol, a flywheel (the filled block) on a plunger inside a closed
//!   housing; rotary inerter: a flywheel disc on a shaft;
//! - mass: a block whose right terminal is the inertial frame (hatched);
//! - resistor: a zigzag of smaller pitch; inductor: four turns; capacitor: two plates.
//!
//! Coupled inductors carry polarity dots and a dashed bracket labelled with `M` and `k = 1`.
//! Values are printed at 4 significant digits. The layout is computed in two passes (sizes, then
//! positions), so that the SVG is a pure function of the circuit.

use super::Document;
use crate::domain::{Domain, Dot, Frame, Node, Part, PartKind};
use crate::number::{format_f64, rational_to_f64};
use std::collections::BTreeMap;
use std::fmt::Write;

const PART_H: f64 = 64.0;
const SYMBOL_W: f64 = 60.0;
const BUS: f64 = 16.0;
const GAP: f64 = 10.0;
const MARGIN: f64 = 40.0;
const TOP: f64 = 56.0;
const GY_W: f64 = 120.0;

fn value_label(p: &Part) -> String {
    format!(
        "{} {}",
        format_f64(rational_to_f64(&p.value), 4),
        p.kind.unit()
    )
}

fn part_width(p: &Part) -> f64 {
    let chars = p.name.len().max(value_label(p).len()) as f64;
    (chars * 6.6 + 16.0).max(SYMBOL_W + 30.0)
}

/// Width and height of a node.
fn size(n: &Node) -> (f64, f64) {
    match n {
        Node::Part(p) => (part_width(p), PART_H),
        Node::Series(c) if c.is_empty() => (40.0, PART_H),
        Node::Series(c) => c
            .iter()
            .map(size)
            .fold((0.0, 0.0), |(w, h), (a, b)| (w + a, f64::max(h, b))),
        Node::Parallel(c) if c.is_empty() => (40.0, PART_H),
        Node::Parallel(c) => {
            let w = c.iter().map(|x| size(x).0).fold(0.0, f64::max);
            let h: f64 = c.iter().map(|x| size(x).1).sum::<f64>() + GAP * (c.len() as f64 - 1.0);
            (w + 2.0 * BUS, h)
        }
    }
}

struct Canvas {
    body: String,
    centers: BTreeMap<String, (f64, f64)>,
    grounded: bool,
}

impl Canvas {
    fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}"/>"#
        );
    }

    fn text(&mut self, x: f64, y: f64, s: &str, class: &str) {
        let _ = writeln!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" class="{class}" text-anchor="middle">{}</text>"#,
            escape(s)
        );
    }

    fn dot(&mut self, x: f64, y: f64, r: f64) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r:.1}" class="fill"/>"#
        );
    }

    /// Draws `n` with its top-left corner at `(x, y)`; its terminals are at mid-height.
    fn draw(&mut self, n: &Node, x: f64, y: f64) {
        let (w, h) = size(n);
        let ym = y + h / 2.0;
        match n {
            Node::Part(p) => self.part(p, x, w, ym),
            Node::Series(c) if c.is_empty() => self.line(x, ym, x + w, ym),
            Node::Parallel(c) if c.is_empty() => {
                self.line(x, ym, x + 12.0, ym);
                self.line(x + w - 12.0, ym, x + w, ym);
            }
            Node::Series(c) => {
                let mut cx = x;
                for k in c {
                    let (kw, kh) = size(k);
                    self.draw(k, cx, ym - kh / 2.0);
                    cx += kw;
                }
            }
            Node::Parallel(c) => {
                let inner = w - 2.0 * BUS;
                let left = x + BUS;
                let right = x + BUS + inner;
                self.line(x, ym, left, ym);
                self.line(right, ym, x + w, ym);
                let mut cy = y;
                let mut mids = Vec::new();
                for k in c {
                    let (kw, kh) = size(k);
                    self.draw(k, left, cy);
                    let km = cy + kh / 2.0;
                    if kw < inner {
                        self.line(left + kw, km, right, km);
                    }
                    mids.push(km);
                    cy += kh + GAP;
                }
                let top = mids.first().copied().unwrap_or(ym).min(ym);
                let bottom = mids.last().copied().unwrap_or(ym).max(ym);
                self.line(left, top, left, bottom);
                self.line(right, top, right, bottom);
                for m in mids {
                    self.dot(left, m, 2.2);
                    self.dot(right, m, 2.2);
                }
            }
        }
    }

    fn part(&mut self, p: &Part, x: f64, w: f64, y: f64) {
        let cx = x + w / 2.0;
        let x0 = cx - SYMBOL_W / 2.0;
        let x1 = cx + SYMBOL_W / 2.0;
        self.line(x, y, x0, y);
        if p.kind != PartKind::Mass {
            self.line(x1, y, x + w, y);
        }
        self.centers.insert(p.name.clone(), (cx, y));
        let _ = writeln!(self.body, "<g class=\"{}\">", p.kind.json_kind());
        match p.kind {
            PartKind::Spring | PartKind::TorsionSpring => self.zigzag(x0, x1, y, 10.0, 8),
            PartKind::Resistor => self.zigzag(x0, x1, y, 6.0, 6),
            PartKind::Damper | PartKind::RotaryDamper => {
                // The cylinder, open to the left, fixed to the right terminal.
                let _ = writeln!(
                    self.body,
                    r#"<polyline points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" class="open"/>"#,
                    x0 + 14.0,
                    y - 11.0,
                    x1 - 10.0,
                    y - 11.0,
                    x1 - 10.0,
                    y + 11.0,
                    x0 + 14.0,
                    y + 11.0
                );
                self.line(x1 - 10.0, y, x1, y);
                // The piston on its rod.
                self.line(x0, y, x0 + 34.0, y);
                self.line(x0 + 34.0, y - 8.0, x0 + 34.0, y + 8.0);
            }
            PartKind::Inerter => {
                // Smith's symbol: a flywheel on a plunger in a closed housing.
                let _ = writeln!(
                    self.body,
                    r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="22" class="open"/>"#,
                    x0 + 14.0,
                    y - 11.0,
                    SYMBOL_W - 22.0
                );
                self.line(x1 - 8.0, y, x1, y);
                self.line(x0, y, x0 + 28.0, y);
                let _ = writeln!(
                    self.body,
                    r#"<rect x="{:.1}" y="{:.1}" width="8" height="16" class="fill"/>"#,
                    x0 + 28.0,
                    y - 8.0
                );
            }
            PartKind::RotaryInerter => {
                self.line(x0, y, x1, y);
                let _ = writeln!(
                    self.body,
                    r#"<ellipse cx="{cx:.1}" cy="{y:.1}" rx="7" ry="17" class="disc"/>"#
                );
            }
            PartKind::Mass => {
                let _ = writeln!(
                    self.body,
                    r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="30" class="disc"/>"#,
                    x0 + 8.0,
                    y - 15.0,
                    SYMBOL_W - 16.0
                );
                self.text(cx, y + 4.0, "m", "sym");
                self.line(x0, y, x0 + 8.0, y);
                // The right face rests on the inertial frame.
                let gx = x1 - 8.0;
                let _ = writeln!(
                    self.body,
                    r#"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" class="dashed"/>"#,
                    gx,
                    x + w
                );
                self.ground(x + w, y);
            }
            PartKind::Inductor => {
                let mut d = format!("M {:.1} {y:.1} L {:.1} {y:.1}", x0, x0 + 6.0);
                for _ in 0..4 {
                    d.push_str(" a 6 6 0 0 1 12 0");
                }
                d.push_str(&format!(" L {x1:.1} {y:.1}"));
                let _ = writeln!(self.body, r#"<path d="{d}" class="open"/>"#);
                if let Some(dot) = p.dot {
                    let dx = match dot {
                        Dot::Left => x0 + 4.0,
                        Dot::Right => x1 - 4.0,
                    };
                    self.dot(dx, y - 10.0, 2.6);
                }
            }
            PartKind::Capacitor => {
                self.line(x0, y, cx - 4.0, y);
                self.line(cx + 4.0, y, x1, y);
                let _ = writeln!(
                    self.body,
                    r#"<line x1="{a:.1}" y1="{t:.1}" x2="{a:.1}" y2="{b:.1}" class="plate"/><line x1="{c:.1}" y1="{t:.1}" x2="{c:.1}" y2="{b:.1}" class="plate"/>"#,
                    a = cx - 4.0,
                    c = cx + 4.0,
                    t = y - 13.0,
                    b = y + 13.0
                );
            }
        }
        let _ = writeln!(self.body, "</g>");
        let _ = self.grounded;
        self.text(cx, y - 19.0, &p.name, "name");
        self.text(cx, y + 30.0, &value_label(p), "value");
    }

    fn zigzag(&mut self, x0: f64, x1: f64, y: f64, amp: f64, teeth: usize) {
        let start = x0 + 5.0;
        let end = x1 - 5.0;
        let step = (end - start) / teeth as f64;
        let mut pts = format!("{x0:.1},{y:.1} {start:.1},{y:.1}");
        for k in 0..teeth {
            let sx = start + step * (k as f64 + 0.5);
            let sy = if k % 2 == 0 { y - amp } else { y + amp };
            let _ = write!(pts, " {sx:.1},{sy:.1}");
        }
        let _ = write!(pts, " {end:.1},{y:.1} {x1:.1},{y:.1}");
        let _ = writeln!(self.body, r#"<polyline points="{pts}" class="open"/>"#);
    }

    fn ground(&mut self, x: f64, y: f64) {
        self.line(x, y - 12.0, x, y + 12.0);
        for k in 0..5 {
            let yy = y - 12.0 + 6.0 * k as f64;
            let _ = writeln!(
                self.body,
                r#"<line x1="{x:.1}" y1="{yy:.1}" x2="{:.1}" y2="{:.1}" class="thin"/>"#,
                x + 6.0,
                yy + 6.0
            );
        }
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG schematic.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let (w, h) = size(&c.root);
    let subtitle = format!(
        "{}; verified: {}",
        c.domain.port_relation(),
        short_verification(doc)
    );
    let natural = w;
    let w = w.max(subtitle.len() as f64 * 6.4 - 2.0 * MARGIN + 20.0);
    let motor = matches!(
        c.domain,
        Domain::Electrical {
            mapping: crate::domain::ElectricalMapping::Motor { .. }
        }
    );
    let w = if motor { w + GY_W } else { w };
    let x_root = MARGIN + (w - natural) / 2.0 + if motor { GY_W / 2.0 } else { 0.0 };
    let width = w + 2.0 * MARGIN;
    let extra = if c.couplings.is_empty() { 0.0 } else { 40.0 };
    // Behind a motor, the winding's return rail and the motor's labels need room below.
    let motor_extra = if motor { 64.0 } else { 0.0 };
    let height = h + TOP + 30.0 + extra + motor_extra;
    let grounded = matches!(
        c.domain,
        Domain::Translational {
            frame: Frame::Grounded
        }
    );
    let mut cv = Canvas {
        body: String::new(),
        centers: BTreeMap::new(),
        grounded,
    };
    let y0 = TOP;
    let ym = y0 + h / 2.0;
    cv.draw(&c.root, x_root, y0);
    let xn = x_root + natural + 16.0;
    if let Domain::Electrical {
        mapping: crate::domain::ElectricalMapping::Motor { kt },
    } = &c.domain
    {
        // Figure 21: the motor is a two-port gyrator. Its shaft port (T, w) is on the left; its
        // winding port (e, i) on the right, with the network between the winding's terminals p
        // (upper rail) and n (the return rail below the network).
        let y_ret = y0 + h + 18.0;
        let bx = MARGIN + 34.0;
        let bw = 50.0;
        let _ = writeln!(
            cv.body,
            r#"<rect x="{bx:.1}" y="{:.1}" width="{bw:.1}" height="{:.1}" class="open"/>"#,
            ym - 10.0,
            y_ret - ym + 20.0
        );
        cv.text(bx + bw / 2.0, (ym + y_ret) / 2.0 + 5.0, "GY", "sym");
        cv.text(
            bx + bw / 2.0,
            y_ret + 28.0,
            &format!("motor K_T = {} N m/A", format_f64(rational_to_f64(kt), 4)),
            "value",
        );
        cv.text(bx + bw / 2.0, y_ret + 42.0, "T = K_T i, e = K_T w", "value");
        // Shaft terminals.
        let sx = 14.0;
        cv.line(sx, ym, bx, ym);
        cv.line(sx, y_ret, bx, y_ret);
        let _ = writeln!(
            cv.body,
            r#"<circle cx="{sx:.1}" cy="{ym:.1}" r="4" class="terminal"/><circle cx="{sx:.1}" cy="{y_ret:.1}" r="4" class="terminal"/>"#
        );
        cv.text(sx + 16.0, ym - 10.0, "shaft", "name");
        cv.text(sx + 16.0, (ym + y_ret) / 2.0 + 4.0, "T, w", "value");
        // Winding terminals and the network.
        let px = bx + bw + 14.0;
        cv.line(bx + bw, ym, x_root, ym);
        cv.line(x_root + natural, ym, xn, ym);
        cv.line(xn, ym, xn, y_ret);
        cv.line(bx + bw, y_ret, xn, y_ret);
        cv.dot(xn, ym, 2.2);
        let _ = writeln!(
            cv.body,
            r#"<circle cx="{px:.1}" cy="{ym:.1}" r="3.5" class="terminal"/><circle cx="{px:.1}" cy="{y_ret:.1}" r="3.5" class="terminal"/>"#
        );
        cv.text(px, ym - 10.0, "p", "name");
        cv.text(px, y_ret + 16.0, "n", "name");
        cv.text((px + xn) / 2.0, y_ret - 6.0, "winding (e, i)", "value");
    } else {
        cv.line(14.0, ym, x_root, ym);
        let _ = writeln!(
            cv.body,
            r#"<circle cx="14" cy="{ym:.1}" r="4" class="terminal"/>"#
        );
        cv.text(14.0, ym - 10.0, "p", "name");
        // The right port terminal.
        cv.line(x_root + natural, ym, width - 14.0, ym);
        let _ = writeln!(
            cv.body,
            r#"<circle cx="{:.1}" cy="{ym:.1}" r="4" class="terminal"/>"#,
            width - 14.0
        );
        cv.text(width - 14.0, ym - 10.0, "n", "name");
    }
    if grounded {
        cv.text(width - 30.0, ym + 20.0, "frame", "value");
    }
    // Couplings: a dashed bracket below the two coupled inductors.
    for k in &c.couplings {
        if let (Some(&(ax, ay)), Some(&(bx, by))) =
            (cv.centers.get(&k.primary), cv.centers.get(&k.secondary))
        {
            let bottom = ay.max(by) + 46.0;
            let _ = writeln!(
                cv.body,
                r#"<polyline points="{ax:.1},{:.1} {ax:.1},{bottom:.1} {bx:.1},{bottom:.1} {bx:.1},{:.1}" class="dashed"/>"#,
                ay + 36.0,
                by + 36.0
            );
            cv.text(
                (ax + bx) / 2.0,
                bottom + 15.0,
                &format!(
                    "{} ~ {}: M = {} H, k = 1",
                    k.primary,
                    k.secondary,
                    format_f64(rational_to_f64(&k.mutual), 4)
                ),
                "value",
            );
        }
    }
    let title = format!(
        "{} — {}, {} domain",
        doc.name,
        doc.realization.method,
        c.domain.name()
    );
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}">"#
    );
    out.push_str("<style>line,polyline,path,rect,ellipse{stroke:#000;stroke-width:1.5;fill:none} .fill{fill:#000;stroke:none} .disc{fill:#ccc} .plate{stroke-width:3} .thin{stroke-width:1} .dashed{stroke-dasharray:4 3} .terminal{fill:#fff;stroke:#000;stroke-width:1.5} text{font-family:Helvetica,Arial,sans-serif;fill:#000} .name{font-size:12px;font-style:italic} .value{font-size:11px} .sym{font-size:13px} .title{font-size:14px;font-weight:bold} .port{font-size:11px}</style>\n");
    let _ = writeln!(
        out,
        r##"<rect x="0" y="0" width="{width:.0}" height="{height:.0}" style="fill:#fff;stroke:none"/>"##
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="20" class="title" text-anchor="middle">{}</text>"#,
        width / 2.0,
        escape(&title)
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="38" class="port" text-anchor="middle">{}</text>"#,
        width / 2.0,
        escape(&subtitle)
    );
    out.push_str(&cv.body);
    out.push_str("</svg>\n");
    out
}

fn short_verification(doc: &Document<'_>) -> String {
    match &doc.realization.verification {
        crate::realization::Verification::Exact => "exact".into(),
        crate::realization::Verification::WithinTolerance { relative_error, .. } => {
            format!("rel. error {relative_error:.1e}")
        }
    }
}
