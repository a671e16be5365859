//! TikZ schematics for papers: a standalone LaTeX document drawing the network with circuitikz.
//!
//! The layout is that of the SVG schematic ([`super::svg`]): a chain ([`Node::Series`]) runs left
//! to right, members of a parallel connection ([`Node::Parallel`]) are stacked between two vertical
//! bars, the port terminals `p` and `n` are at the ends. Resistors, inductors and capacitors are
//! circuitikz's `R`, `L`, `C`; dampers, springs, inerters and masses are circuitikz's mechanical
//! bipoles `damper`, `spring`, `inerter` and `mass` (circuitikz 1.2 and later), which serve the
//! rotational parts too. Each part is labelled with its name above and its value with unit below.
//! Behind a motor the gyrator is a two-port box between the shaft and the winding (figure 21).
//! Units: 1 = 1 cm. Compile with `pdflatex`.
//!
//! # References
//! - M. Redaelli, S. Lindner et al., *CircuiTikZ manual*, version 1.6 (bipoles, mechanical parts).

use super::bond_graph::tex_escape;
use super::Document;
use crate::domain::{Domain, ElectricalMapping, Node, Part, PartKind};
use crate::number::{format_f64, rational_to_f64};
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

/// A unit in LaTeX text mode (`kg m^2` -> `kg\,m\textsuperscript{2}`, `Ohm` -> `$\Omega$`).
fn unit_tex(unit: &str) -> String {
    if unit == "Ohm" {
        return "$\\Omega$".into();
    }
    tex_escape(unit)
        .replace("\\^{}2", "\\textsuperscript{2}")
        .replace(' ', "\\,")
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

fn draw(out: &mut String, n: &Node, x: f64, top: f64) {
    let (w, h) = size(n);
    // TikZ's y grows upwards: the node spans top .. top - h.
    let ym = top - h / 2.0;
    match n {
        Node::Part(p) => {
            let value = format!(
                "{}~{}",
                format_f64(rational_to_f64(&p.value), 4),
                unit_tex(p.kind.unit())
            );
            let _ = writeln!(
                out,
                "\\draw ({:.2},{ym:.2}) to[{}, l={{{}}}, a={{{}}}] ({:.2},{ym:.2});",
                x,
                bipole(p),
                tex_escape(&p.name),
                value,
                x + w
            );
        }
        Node::Series(c) | Node::Parallel(c) if c.is_empty() => {
            let _ = writeln!(out, "\\draw ({x:.2},{ym:.2}) -- ({:.2},{ym:.2});", x + w);
        }
        Node::Series(c) => {
            let mut cx = x;
            for k in c {
                let (kw, kh) = size(k);
                draw(out, k, cx, ym + kh / 2.0);
                cx += kw;
            }
        }
        Node::Parallel(c) => {
            let (left, right) = (x + BUS, x + w - BUS);
            let _ = writeln!(
                out,
                "\\draw ({x:.2},{ym:.2}) -- ({left:.2},{ym:.2}) ({right:.2},{ym:.2}) -- ({:.2},{ym:.2});",
                x + w
            );
            let mut cy = top;
            let mut mids = Vec::new();
            for k in c {
                let (kw, kh) = size(k);
                draw(out, k, left, cy);
                let km = cy - kh / 2.0;
                if kw < right - left {
                    let _ = writeln!(
                        out,
                        "\\draw ({:.2},{km:.2}) -- ({right:.2},{km:.2});",
                        left + kw
                    );
                }
                mids.push(km);
                cy -= kh;
            }
            let hi = mids.first().copied().unwrap_or(ym).max(ym);
            let lo = mids.last().copied().unwrap_or(ym).min(ym);
            let _ = writeln!(
                out,
                "\\draw ({left:.2},{hi:.2}) -- ({left:.2},{lo:.2}) ({right:.2},{hi:.2}) -- ({right:.2},{lo:.2});"
            );
        }
    }
}

/// The schematic as a standalone LaTeX document.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let (w, h) = size(&c.root);
    let mut body = String::new();
    let ym = -h / 2.0;
    let motor = match &c.domain {
        Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt },
        } => Some(kt.clone()),
        _ => None,
    };
    let x0 = if motor.is_some() { 3.6 } else { 0.8 };
    draw(&mut body, &c.root, x0, 0.0);
    let xe = x0 + w;
    match motor {
        Some(kt) => {
            // The gyrator: shaft port on the left, winding port (p, n) on the right.
            let yr = -h - 0.6;
            let _ = writeln!(
                body,
                "\\draw (1.2,{:.2}) rectangle (2.4,{:.2}); \\node at (1.8,{:.2}) {{GY}};",
                ym + 0.3,
                yr - 0.3,
                (ym + yr) / 2.0
            );
            let _ = writeln!(
                body,
                "\\node[below] at (1.8,{:.2}) {{\\small motor $K_T = {}$~N\\,m/A}};",
                yr - 0.35,
                format_f64(rational_to_f64(&kt), 4)
            );
            let _ = writeln!(
                body,
                "\\draw (0,{ym:.2}) node[ocirc]{{}} node[above]{{shaft}} -- (1.2,{ym:.2});\n\\draw (0,{yr:.2}) node[ocirc]{{}} -- (1.2,{yr:.2});\n\\node at (0.5,{:.2}) {{\\small $T,\\omega$}};",
                (ym + yr) / 2.0
            );
            let _ = writeln!(
                body,
                "\\draw (2.4,{ym:.2}) -- (3.0,{ym:.2}) node[ocirc]{{}} node[above]{{p}} -- ({x0:.2},{ym:.2});\n\\draw (2.4,{yr:.2}) -- (3.0,{yr:.2}) node[ocirc]{{}} node[below]{{n}} -- ({:.2},{yr:.2}) -- ({:.2},{ym:.2}) -- ({xe:.2},{ym:.2});",
                xe + 0.5,
                xe + 0.5
            );
        }
        None => {
            let _ = writeln!(
                body,
                "\\draw (0,{ym:.2}) node[ocirc]{{}} node[above]{{p}} -- ({x0:.2},{ym:.2});\n\\draw ({xe:.2},{ym:.2}) -- ({:.2},{ym:.2}) node[ocirc]{{}} node[above]{{n}};",
                xe + 0.8
            );
        }
    }
    for k in &c.couplings {
        let _ = writeln!(
            body,
            "\\node[below right] at (0,{:.2}) {{\\small {} and {} coupled: $M = {}$~H, $k = 1$}};",
            -h - 1.6,
            tex_escape(&k.primary),
            tex_escape(&k.secondary),
            format_f64(rational_to_f64(&k.mutual), 4)
        );
    }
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
        "\\node[above right] at (0,1.2) {{\\bfseries {} --- {}, {} domain}};",
        tex_escape(doc.name),
        doc.realization.method,
        c.domain.name()
    );
    out.push_str(&body);
    out.push_str("\\end{circuitikz}\n\\end{document}\n");
    out
}
