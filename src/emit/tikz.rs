//! TikZ schematics for papers: a standalone LaTeX document drawing the network with circuitikz.
//!
//! The layout is that of the SVG schematic ([`super::svg`]): an electrical network is a ladder
//! over its return rail with the port on the left (the columns of [`super::svg::layout::columns`]:
//! series arms on the upper rail, shunt arms drawn vertically between the rails, junction dots at
//! the T-junctions only); a mechanical network runs between its two terminals, a chain
//! ([`Node::Series`]) left to right, members of a parallel connection ([`Node::Parallel`]) stacked
//! between two vertical bars. Values are in engineering notation ([`super::value::value_tex`]). Resistors, inductors and capacitors are
//! circuitikz's `R`, `L`, `C`; dampers, springs, inerters and masses are circuitikz's mechanical
//! bipoles `damper`, `spring`, `inerter` and `mass` (circuitikz 1.2 and later); the rotational
//! parts are drawn with the rotary symbols of the SVG schematic (a helix on the shaft for the
//! torsion spring, a viscous coupling for the rotary damper, a flywheel disc for the rotary
//! inerter) as plain TikZ paths. Each part is labelled with its name above and its value with unit below.
//! Behind a motor the gyrator is a two-port box between the shaft and the winding (figure 21).
//! Units: 1 = 1 cm. Compile with `pdflatex`.
//!
//! # References
//! - M. Redaelli, S. Lindner et al., *CircuiTikZ manual*, version 1.6 (bipoles, mechanical parts).

use super::bond_graph::tex_escape;
use super::svg::canvas::{junctions, Wire};
use super::svg::layout::{columns, Column, SIG};
use super::value::value_tex;
use super::Document;
use crate::domain::{Domain, ElectricalMapping, Node, Part, PartKind};
use std::fmt::Write as _;

const PART_W: f64 = 2.6;
const PART_H: f64 = 1.9;
const BUS: f64 = 0.4;

fn size(n: &Node) -> (f64, f64) {
    match n {
        Node::Part(_) => (PART_W, PART_H),
        Node::Series(c) if c.is_empty() => (1.0, PART_H),
        Node::Parallel(c) if c.is_empty() => (1.0, PART_H),
        Node::Series(c) => c
            .iter()
            .map(size)
            .fold((0.0, 0.0), |(w, h), (a, b)| (w + a, f64::max(h, b))),
        Node::Parallel(c) => {
            let w = c.iter().map(|x| size(x).0).fold(0.0, f64::max);
            (w + 2.0 * BUS, c.iter().map(|x| size(x).1).sum())
        }
    }
}

fn bipole(p: &Part) -> &'static str {
    match p.kind {
        PartKind::Resistor => "R",
        PartKind::Inductor => "L",
        PartKind::Capacitor => "C",
        PartKind::Damper | PartKind::RotaryDamper => "damper",
        PartKind::Spring | PartKind::TorsionSpring => "spring",
        PartKind::Inerter | PartKind::RotaryInerter => "inerter",
        PartKind::Mass => "mass",
    }
}

/// The label of a part: its name with its index as a subscript.
fn name_tex(p: &Part) -> String {
    let cut = p.name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if cut == 0 || cut == p.name.len() {
        tex_escape(&p.name)
    } else {
        let (a, b) = p.name.split_at(cut);
        format!("${}_{{{}}}$", tex_escape(a), b)
    }
}

fn part_tex(p: &Part) -> (String, String) {
    (name_tex(p), value_tex(&p.value, p.kind.unit(), SIG))
}

/// The wires drawn so far (for the junction dots) and the TikZ text.
struct Tex {
    out: String,
    wires: Vec<Wire>,
}

impl Tex {
    fn line(&mut self, a: (f64, f64), b: (f64, f64)) {
        if (a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-9 {
            return;
        }
        let _ = writeln!(
            self.out,
            "\\draw ({:.2},{:.2}) -- ({:.2},{:.2});",
            a.0, a.1, b.0, b.1
        );
        self.wires.push(Wire { a, b });
    }

    fn bipole(&mut self, p: &Part, a: (f64, f64), b: (f64, f64)) {
        if matches!(
            p.kind,
            PartKind::RotaryDamper | PartKind::TorsionSpring | PartKind::RotaryInerter
        ) {
            self.rotary(p, a, b);
            return;
        }
        let (name, value) = part_tex(p);
        let _ = writeln!(
            self.out,
            "\\draw ({:.2},{:.2}) to[{}, l={{{}}}, a={{{}}}] ({:.2},{:.2});",
            a.0,
            a.1,
            bipole(p),
            name,
            value,
            b.0,
            b.1
        );
        self.wires.push(Wire { a, b });
    }
}

impl Tex {
    /// A rotational part between `a` and `b`, drawn as the SVG schematic draws it
    /// ([`super::svg`]): the torsion spring a helix on the shaft, the rotary damper a viscous
    /// coupling (two discs with the fluid between them, in a housing on the second shaft), the
    /// rotary inerter a flywheel disc. The symbol is 1.2 cm long, centred on the segment, with
    /// leads to the ends; its name is above it (left of a vertical one), its value below (right).
    fn rotary(&mut self, p: &Part, a: (f64, f64), b: (f64, f64)) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy).max(1e-9);
        let (ex, ey) = (dx / len, dy / len);
        // Across the axis: up for a part drawn left to right, right for one drawn downwards.
        let (nx, ny) = if ey.abs() > ex.abs() {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        // One SVG pixel of the symbol is 0.02 cm; the symbol spans u = 0 .. 60.
        let sc = 0.02;
        let start = (len - 60.0 * sc).max(0.0) / 2.0;
        let at = |u: f64, v: f64| {
            let w = start + u * sc;
            (a.0 + ex * w + nx * v * sc, a.1 + ey * w + ny * v * sc)
        };
        let path = |pts: &[(f64, f64)]| -> String {
            pts.iter()
                .map(|(x, y)| format!("({x:.3},{y:.3})"))
                .collect::<Vec<_>>()
                .join(" -- ")
        };
        let mut body = String::new();
        let lead = |body: &mut String, from: (f64, f64), to: (f64, f64)| {
            let _ = writeln!(body, "\\draw {};", path(&[from, to]));
        };
        match p.kind {
            PartKind::TorsionSpring => {
                lead(&mut body, a, at(10.0, 0.0));
                lead(&mut body, at(50.0, 0.0), b);
                let pi = std::f64::consts::PI;
                let (turns, r, amp, n) = (5.0, 9.0, 4.0, 100);
                let step = 40.0 / (2.0 * pi * turns);
                let pts: Vec<(f64, f64)> = (0..=n)
                    .map(|k| {
                        let t = pi / 2.0 + 2.0 * pi * turns * k as f64 / n as f64;
                        at(
                            10.0 + step * (t - pi / 2.0) - amp * (t.sin() - 1.0),
                            -r * t.cos(),
                        )
                    })
                    .collect();
                let _ = writeln!(body, "\\draw[line join=round] {};", path(&pts));
            }
            PartKind::RotaryDamper => {
                lead(&mut body, a, at(25.0, 0.0));
                lead(&mut body, at(35.0, 0.0), b);
                let _ = writeln!(
                    body,
                    "\\fill[gray!30] {} -- cycle;",
                    path(&[
                        at(25.0, -12.0),
                        at(35.0, -12.0),
                        at(35.0, 12.0),
                        at(25.0, 12.0)
                    ])
                );
                for u in [25.0, 35.0] {
                    let _ = writeln!(
                        body,
                        "\\draw[line width=1.2pt] {};",
                        path(&[at(u, -12.0), at(u, 12.0)])
                    );
                }
                let _ = writeln!(
                    body,
                    "\\draw {};",
                    path(&[
                        at(46.0, 0.0),
                        at(46.0, -15.0),
                        at(14.0, -15.0),
                        at(14.0, 15.0),
                        at(46.0, 15.0),
                        at(46.0, 0.0)
                    ])
                );
            }
            _ => {
                // The rotary inerter: a flywheel disc on its shaft.
                lead(&mut body, a, b);
                // The disc seen edge-on: narrow along the shaft, tall across it.
                let _ = writeln!(
                    body,
                    "\\filldraw[fill=gray!30] {} -- cycle;",
                    path(&[
                        at(26.0, -15.0),
                        at(34.0, -15.0),
                        at(34.0, 15.0),
                        at(26.0, 15.0)
                    ])
                );
            }
        }
        let (name, value) = part_tex(p);
        let vertical = ey.abs() > ex.abs();
        let (name_at, value_at, name_anchor, value_anchor) = if vertical {
            (at(30.0, -18.0), at(30.0, 18.0), "left", "right")
        } else {
            (at(30.0, 18.0), at(30.0, -18.0), "above", "below")
        };
        let _ = writeln!(
            body,
            "\\node[{name_anchor}] at ({:.3},{:.3}) {{{name}}};\n\\node[{value_anchor}] at ({:.3},{:.3}) {{{value}}};",
            name_at.0, name_at.1, value_at.0, value_at.1
        );
        self.out.push_str(&body);
        self.wires.push(Wire { a, b });
    }
}

const PART_V: f64 = 2.2;
const V_W: f64 = 2.6;

fn vsize(n: &Node) -> (f64, f64) {
    match n {
        Node::Part(_) => (V_W, PART_V),
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => (1.0, 1.0),
        Node::Series(c) => c
            .iter()
            .map(vsize)
            .fold((0.0, 0.0), |(w, h), (a, b)| (f64::max(w, a), h + b)),
        Node::Parallel(c) => {
            let h = c.iter().map(|x| vsize(x).1).fold(0.0, f64::max);
            (c.iter().map(|x| vsize(x).0).sum(), h + 2.0 * BUS)
        }
    }
}

/// Draws `n` downwards on the axis `x` from `y0` to `y1 < y0`.
fn vdraw(t: &mut Tex, n: &Node, x: f64, y0: f64, y1: f64) {
    match n {
        Node::Part(p) => {
            let pad = ((y0 - y1) - PART_V).max(0.0) / 2.0;
            if pad > 0.0 {
                t.line((x, y0), (x, y0 - pad));
                t.line((x, y1 + pad), (x, y1));
            }
            t.bipole(p, (x, y0 - pad), (x, y1 + pad));
        }
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => t.line((x, y0), (x, y1)),
        Node::Series(c) => {
            let natural: f64 = c.iter().map(|k| vsize(k).1).sum();
            let extra = ((y0 - y1) - natural).max(0.0) / c.len() as f64;
            let mut y = y0;
            for k in c {
                let h = vsize(k).1 + extra;
                vdraw(t, k, x, y, y - h);
                y -= h;
            }
        }
        Node::Parallel(c) => {
            let (top, bottom) = (y0 - BUS, y1 + BUS);
            t.line((x, y0), (x, top));
            t.line((x, bottom), (x, y1));
            let mut kx = x;
            let mut last = x;
            for k in c {
                vdraw(t, k, kx, top, bottom);
                last = kx;
                kx += vsize(k).0;
            }
            t.line((x, top), (last, top));
            t.line((x, bottom), (last, bottom));
        }
    }
}

fn draw(t: &mut Tex, n: &Node, x: f64, top: f64) {
    let (w, h) = size(n);
    // TikZ's y grows upwards: the node spans top .. top - h.
    let ym = top - h / 2.0;
    match n {
        Node::Part(p) => t.bipole(p, (x, ym), (x + w, ym)),
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => t.line((x, ym), (x + w, ym)),
        Node::Series(c) => {
            let mut cx = x;
            for k in c {
                let (kw, kh) = size(k);
                draw(t, k, cx, ym + kh / 2.0);
                cx += kw;
            }
        }
        Node::Parallel(c) => {
            let (left, right) = (x + BUS, x + w - BUS);
            t.line((x, ym), (left, ym));
            t.line((right, ym), (x + w, ym));
            let mut cy = top;
            let (mut hi, mut lo) = (ym, ym);
            for k in c {
                let (kw, kh) = size(k);
                draw(t, k, left, cy);
                let km = cy - kh / 2.0;
                if kw < right - left {
                    t.line((left + kw, km), (right, km));
                }
                hi = hi.max(km);
                lo = lo.min(km);
                cy -= kh;
            }
            t.line((left, hi), (left, lo));
            t.line((right, hi), (right, lo));
        }
    }
}

/// The schematic as a standalone LaTeX document.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let mut t = Tex {
        out: String::new(),
        wires: Vec::new(),
    };
    let motor = match &c.domain {
        Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt },
        } => Some(kt.clone()),
        _ => None,
    };
    let mut bottom;
    if let Domain::Electrical { .. } = c.domain {
        // A ladder over the return rail: the upper rail at y = 0.
        let cols = columns(&c.root);
        let mut gap: f64 = PART_V;
        for col in &cols {
            match col {
                Column::Series(n) => gap = gap.max(size(n).1 / 2.0 + 0.8),
                Column::Shunt(n) => gap = gap.max(vsize(n).1),
                Column::Close => {}
            }
        }
        let yb = -gap;
        bottom = yb;
        let xp = if let Some(kt) = &motor {
            // The gyrator: shaft port on the left, winding port (p, n) on the right.
            let _ = writeln!(
                t.out,
                "\\draw (1.2,0.4) rectangle (2.4,{:.2}); \\node at (1.8,{:.2}) {{GY}};\n\\node[below right] at (0,{:.2}) {{\\small motor: $K_T = $ {}; $T = K_T i$, $e = K_T \\omega$}};",
                yb - 0.4,
                yb / 2.0,
                yb - 0.5,
                value_tex(kt, "N m/A", SIG)
            );
            let _ = writeln!(
                t.out,
                "\\draw (0,0) node[ocirc]{{}} node[above]{{shaft}} -- (1.2,0);\n\\draw (0,{yb:.2}) node[ocirc]{{}} -- (1.2,{yb:.2});\n\\node at (0.5,{:.2}) {{\\small $T,\\omega$}};\n\\draw (2.4,0) -- (3.2,0); \\draw (2.4,{yb:.2}) -- (3.2,{yb:.2});",
                yb / 2.0
            );
            bottom = yb - 1.2;
            3.2
        } else {
            0.0
        };
        let _ = writeln!(
            t.out,
            "\\draw ({xp:.2},0) node[ocirc]{{}} node[above]{{p}}; \\draw ({xp:.2},{yb:.2}) node[ocirc]{{}} node[below]{{n}};"
        );
        let mut x = xp + 0.6;
        let mut top = (xp, 0.0);
        let mut rail = vec![xp];
        for col in &cols {
            match col {
                Column::Series(n) => {
                    let (w, h) = size(n);
                    t.line(top, (x, 0.0));
                    draw(&mut t, n, x, h / 2.0);
                    x += w;
                    top = (x, 0.0);
                }
                Column::Shunt(n) => {
                    let ax = x + 0.3;
                    t.line(top, (ax, 0.0));
                    vdraw(&mut t, n, ax, 0.0, yb);
                    rail.push(ax);
                    top = (ax, 0.0);
                    x = ax + vsize(n).0;
                }
                Column::Close => {
                    let ax = x + 0.3;
                    t.line(top, (ax, 0.0));
                    t.line((ax, 0.0), (ax, yb));
                    rail.push(ax);
                    top = (ax, 0.0);
                    x = ax + 0.3;
                }
            }
        }
        for w in rail.windows(2) {
            t.line((w[0], yb), (w[1], yb));
        }
    } else {
        let (w, h) = size(&c.root);
        let ym = -h / 2.0;
        draw(&mut t, &c.root, 0.8, 0.0);
        let xe = 0.8 + w;
        let _ = writeln!(
            t.out,
            "\\draw (0,{ym:.2}) node[ocirc]{{}} node[above]{{p}} -- (0.8,{ym:.2});\n\\draw ({xe:.2},{ym:.2}) -- ({:.2},{ym:.2}) node[ocirc]{{}} node[above]{{n}};",
            xe + 0.8
        );
        bottom = -h;
    }
    for (x, y) in junctions(&t.wires) {
        let _ = writeln!(t.out, "\\fill ({x:.2},{y:.2}) circle (1.5pt);");
    }
    for k in &c.couplings {
        bottom -= 0.5;
        let _ = writeln!(
            t.out,
            "\\node[below right] at (0,{bottom:.2}) {{\\small {} and {} coupled ($k = 1$, dots mark the polarity): $M = $ {}}};",
            tex_escape(&k.primary),
            tex_escape(&k.secondary),
            value_tex(&k.mutual, "H", SIG)
        );
    }
    let title = super::svg::title(doc);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "% {}: realized by cauer ({}, {} domain); {}\n% compile with pdflatex",
        doc.name,
        doc.realization.method,
        c.domain.name(),
        c.domain.port_relation()
    );
    out.push_str("\\documentclass[border=6pt]{standalone}\n\\usepackage[american]{circuitikz}\n\\begin{document}\n\\begin{circuitikz}[font=\\sffamily]\n");
    let _ = writeln!(
        out,
        "\\node[above right] at (0,1.2) {{\\bfseries {}}};",
        tex_escape(&title)
    );
    out.push_str(&t.out);
    out.push_str("\\end{circuitikz}\n\\end{document}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::super::{realize_and_render, Format};
    use crate::domain::{Domain, ElectricalMapping, Frame};
    use crate::number::{parse_decimal, rat};
    use crate::poly::{Poly, RationalFunction};
    use crate::realization::Method;

    /// Whether a TeX text is balanced: braces, brackets and parentheses nest (outside math
    /// mode's `$`, which pair up), every `\begin{X}` has its `\end{X}` in order, and every
    /// drawing command (`\draw`, `\fill`, `\filldraw`, `\node`) ends with `;` before the next.
    fn balanced(tex: &str) -> Result<(), String> {
        let mut stack: Vec<char> = Vec::new();
        let mut dollars = 0;
        let mut chars = tex.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                // An escaped character (`\{`, `\_`, `\%`) is not a delimiter.
                '\\' if chars.peek().is_some_and(|n| !n.is_alphabetic()) => {
                    chars.next();
                }
                '%' => {
                    for n in chars.by_ref() {
                        if n == '\n' {
                            break;
                        }
                    }
                }
                '$' => dollars += 1,
                '{' | '[' | '(' => stack.push(c),
                '}' | ']' | ')' => {
                    let open = match c {
                        '}' => '{',
                        ']' => '[',
                        _ => '(',
                    };
                    if stack.pop() != Some(open) {
                        return Err(format!("unbalanced `{c}`"));
                    }
                }
                _ => {}
            }
        }
        if !stack.is_empty() {
            return Err(format!("unclosed {stack:?}"));
        }
        if dollars % 2 != 0 {
            return Err("an odd number of `$`".into());
        }
        let mut envs: Vec<&str> = Vec::new();
        for (k, _) in tex.match_indices("\\begin{") {
            let name = &tex[k + 7..];
            envs.push(&name[..name.find('}').unwrap_or(0)]);
        }
        let ends: Vec<&str> = tex
            .match_indices("\\end{")
            .map(|(k, _)| {
                let name = &tex[k + 5..];
                &name[..name.find('}').unwrap_or(0)]
            })
            .collect();
        envs.reverse();
        if envs != ends {
            return Err(format!("environments {envs:?} end as {ends:?}"));
        }
        // Every drawing command ends with `;` before the next begins.
        let body = &tex[tex.find("\\begin{circuitikz}").unwrap_or(0)..];
        let commands = ["\\draw", "\\fill", "\\filldraw", "\\node"];
        let mut open = false;
        let mut i = 0;
        while i < body.len() {
            let rest = &body[i..];
            if commands.iter().any(|c| {
                rest.starts_with(c)
                    && !rest[c.len()..].starts_with(|n: char| n.is_ascii_alphabetic())
            }) && !body[..i].ends_with('\\')
            {
                if open {
                    return Err(format!("a command before `;`: {:.60}", rest));
                }
                open = true;
            } else if rest.starts_with(';') {
                open = false;
            }
            i += rest.chars().next().map_or(1, char::len_utf8);
        }
        if open {
            return Err("the last command has no `;`".into());
        }
        Ok(())
    }

    #[test]
    fn the_checker_finds_unbalanced_tex() {
        assert!(balanced("\\begin{a}\\draw (0,0) -- (1,1);\\end{a}").is_ok());
        assert!(balanced("\\begin{a}\\draw (0,0 -- (1,1);\\end{a}").is_err());
        assert!(balanced("\\begin{a}\\draw (0,0) -- (1,1)\\node {x};\\end{a}").is_err());
        assert!(balanced("\\begin{a}\\end{b}").is_err());
        assert!(balanced("$x").is_err());
    }

    /// Without pdflatex on the machine (`tests/tikz.rs` compiles the documents when it is
    /// there), every network of the flagship in every domain, and every form, is balanced TeX;
    /// the rotational parts are drawn with their rotary symbols, not circuitikz's linear ones.
    #[test]
    fn every_form_in_every_domain_is_balanced_tex() {
        let d = |s: &str| parse_decimal(s).unwrap();
        let zred = RationalFunction::new(
            Poly::from_descending(vec![d("1.702e5"), d("2.192e6"), d("6.498e5")]),
            Poly::from_descending(vec![d("1"), d("0.7527"), d("0.4306")]),
        )
        .unwrap();
        let domains = [
            Domain::Translational {
                frame: Frame::Floating,
            },
            Domain::Translational {
                frame: Frame::Grounded,
            },
            Domain::Rotational,
            Domain::Electrical {
                mapping: ElectricalMapping::Impedance,
            },
            Domain::Electrical {
                mapping: ElectricalMapping::Motor { kt: rat(100) },
            },
        ];
        let mut drawn = 0;
        for method in [
            Method::Auto,
            Method::Foster1,
            Method::Foster2,
            Method::Cauer1,
            Method::Cauer2,
            Method::Ladder,
        ] {
            for domain in &domains {
                let Ok(tex) = realize_and_render(&zred, method, domain, Format::Tikz, "Z") else {
                    continue;
                };
                if let Err(why) = balanced(&tex) {
                    panic!("{method} in {}: {why}\n{tex}", domain.name());
                }
                if matches!(domain, Domain::Rotational) {
                    for linear in ["to[damper", "to[spring", "to[inerter"] {
                        assert!(!tex.contains(linear), "{method}: {linear}\n{tex}");
                    }
                }
                drawn += 1;
            }
        }
        assert!(drawn >= 5, "{drawn} documents");
    }
}
