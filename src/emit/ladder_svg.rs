//! Drawings of doubly terminated ladders ([`crate::realization::darlington`]): SVG with the
//! schematic canvas of [`super::svg`], and TikZ.
//!
//! The layout is the filter books' (Zverev, Saal): the source on the left, its EMF `E_s` (a
//! circle with its polarity) behind the series resistor `R_1`, the ladder's arms over the return
//! rail (series arms on the upper rail, shunt arms between the rails, [`super::svg::layout`]),
//! the load `R_2` on the right between the rails with the output voltage `V_2` across it. In a
//! mechanical domain the same topology is read by the force-current (mobility) analogy
//! ([`super::ladder`]): the source a velocity source `v_s` behind the damper `c_1 = 1/R_1`, a
//! shunt capacitor alone a mass on the frame (the return rail), a series inductor a spring, a
//! series capacitor an inerter, the load the damper `c_2 = 1/R_2` with the velocity `v_2`.

use super::svg::canvas::{text_width, Canvas};
use super::svg::layout::{self, hdraw, hsize, vdraw, vsize};
use super::svg::{Area, Schematic};
use crate::domain::{Domain, Node, Part, PartKind};
use crate::number::Rational;
use crate::realization::darlington::{Placement, TwoPortRealization};
use crate::realization::{ElementKind, Exactness, Network};
use num_traits::One;
use std::collections::BTreeMap;
use std::fmt::Write;

const MARGIN: f64 = 24.0;
const TOP: f64 = 64.0;
/// The radius of the source's circle.
const SOURCE_R: f64 = 14.0;

/// The part of an element in `domain`, its value in the part's unit.
fn part_of(
    kind: ElementKind,
    value: &Rational,
    exactness: Exactness,
    alone_shunt: bool,
    domain: &Domain,
    counters: &mut BTreeMap<PartKind, usize>,
) -> Part {
    let rotational = matches!(domain, Domain::Rotational);
    let inv = || Rational::one() / value;
    let (kind, value) = match domain {
        Domain::Electrical { .. } => (
            match kind {
                ElementKind::Resistance => PartKind::Resistor,
                ElementKind::Inductance => PartKind::Inductor,
                ElementKind::Capacitance => PartKind::Capacitor,
            },
            value.clone(),
        ),
        _ => match kind {
            ElementKind::Resistance if rotational => (PartKind::RotaryDamper, inv()),
            ElementKind::Resistance => (PartKind::Damper, inv()),
            ElementKind::Inductance if rotational => (PartKind::TorsionSpring, inv()),
            ElementKind::Inductance => (PartKind::Spring, inv()),
            ElementKind::Capacitance if rotational => (PartKind::RotaryInerter, value.clone()),
            ElementKind::Capacitance if alone_shunt => (PartKind::Mass, value.clone()),
            ElementKind::Capacitance => (PartKind::Inerter, value.clone()),
        },
    };
    let n = counters.entry(kind).or_insert(0);
    *n += 1;
    Part {
        name: format!("{}{}", kind.prefix(), n),
        kind,
        value,
        dot: None,
        exactness,
    }
}

fn node_of(
    n: &Network,
    alone_shunt: bool,
    domain: &Domain,
    counters: &mut BTreeMap<PartKind, usize>,
) -> Node {
    match n {
        Network::Element(e) => Node::Part(part_of(
            e.kind,
            &e.value,
            e.exactness.clone(),
            alone_shunt,
            domain,
            counters,
        )),
        Network::Series(v) => Node::Series(
            v.iter()
                .map(|x| node_of(x, false, domain, counters))
                .collect(),
        ),
        Network::Parallel(v) => Node::Parallel(
            v.iter()
                .map(|x| node_of(x, false, domain, counters))
                .collect(),
        ),
        Network::Brune(_) => Node::Series(Vec::new()),
    }
}

/// The terminations and arms of a ladder as parts in `domain`: `(R1, arms, R2)`.
pub fn ladder_parts(
    r: &TwoPortRealization,
    domain: &Domain,
) -> (Part, Vec<(Placement, Node)>, Part) {
    let mut counters = BTreeMap::new();
    let l = &r.ladder;
    let source = part_of(
        ElementKind::Resistance,
        &l.source,
        Exactness::Exact,
        false,
        domain,
        &mut counters,
    );
    let arms = l
        .arms
        .iter()
        .map(|a| {
            let alone = a.placement == Placement::Shunt && matches!(a.branch, Network::Element(_));
            (
                a.placement,
                node_of(&a.branch, alone, domain, &mut counters),
            )
        })
        .collect();
    let load = part_of(
        ElementKind::Resistance,
        &l.load,
        Exactness::Exact,
        false,
        domain,
        &mut counters,
    );
    (source, arms, load)
}

/// The title of a ladder's drawing.
pub fn title(name: &str, domain: &Domain) -> String {
    format!("{name}: doubly terminated ladder, {} domain", domain.name())
}

fn subtitle(r: &TwoPortRealization, domain: &Domain) -> String {
    let relation = if domain.is_mechanical() {
        "H = v_2/v_s (force-current analogy)"
    } else {
        "H = V_2/E_s"
    };
    let v = &r.verification;
    let check = if v.exact {
        "exact".to_string()
    } else {
        format!("rel. error {:.1e}", v.coefficient_error)
    };
    format!("{relation}; verified: {check}")
}

/// The SVG drawing of the ladder `r` named `name`, read in `domain`.
pub fn svg(r: &TwoPortRealization, domain: &Domain, name: &str) -> String {
    schematic(r, domain, name).svg
}

/// The drawing and its geometry (for the collision tests).
pub fn schematic(r: &TwoPortRealization, domain: &Domain, name: &str) -> Schematic {
    let (r1, arms, r2) = ladder_parts(r, domain);
    let mech = domain.is_mechanical();
    let mut cv = Canvas::default();
    // The rails: the upper one below the tallest series arm, the gap as tall as the tallest
    // shunt arm.
    let mut above: f64 = 24.0;
    let mut gap: f64 = layout::PART_V;
    let r1_node = Node::Part(r1);
    for (placement, n) in arms
        .iter()
        .map(|(p, n)| (*p, n))
        .chain([(Placement::Series, &r1_node)])
    {
        match placement {
            Placement::Series => {
                let h = hsize(n).1 / 2.0;
                above = above.max(h);
                gap = gap.max(h + 24.0);
            }
            Placement::Shunt => gap = gap.max(vsize(n).1),
        }
    }
    let yt = TOP + above;
    let yb = yt + gap;
    // The source: a circle between the rails, its + terminal up.
    let xs = MARGIN + 28.0;
    let cy = (yt + yb) / 2.0;
    cv.wire((xs, yt), (xs, cy - SOURCE_R));
    cv.wire((xs, cy + SOURCE_R), (xs, yb));
    let _ = writeln!(
        cv.body,
        r#"<circle cx="{xs:.1}" cy="{cy:.1}" r="{SOURCE_R:.1}"/>"#
    );
    cv.symbols.push(Area {
        x0: xs - SOURCE_R,
        y0: cy - SOURCE_R,
        x1: xs + SOURCE_R,
        y1: cy + SOURCE_R,
        text: "source".into(),
    });
    // The polarity marks are part of the source's symbol (inside its box), not labels.
    let _ = writeln!(
        cv.body,
        r#"<text x="{xs:.1}" y="{:.1}" class="sym" text-anchor="middle">+</text><text x="{xs:.1}" y="{:.1}" class="sym" text-anchor="middle">−</text>"#,
        cy - 2.0,
        cy + 10.0
    );
    let (emf, markup) = if mech {
        ("v_s", super::svg::canvas::subscripted("v_s"))
    } else {
        ("E_s", super::svg::canvas::subscripted("E_s"))
    };
    cv.text_sized(
        xs - SOURCE_R - 4.0,
        cy + 4.0,
        emf,
        "name",
        "end",
        12.0,
        &markup,
    );
    // R1 on the upper rail, then the arms.
    let mut x = xs;
    let (w, h) = hsize(&r1_node);
    let x1 = x + 12.0;
    cv.wire((x, yt), (x1, yt));
    hdraw(&mut cv, &r1_node, x1, yt - h / 2.0);
    x = x1 + w;
    let mut top = (x, yt);
    let mut rail = vec![xs];
    for (placement, n) in &arms {
        match placement {
            Placement::Series => {
                let (w, h) = hsize(n);
                cv.wire(top, (x, yt));
                hdraw(&mut cv, n, x, yt - h / 2.0);
                x += w;
                top = (x, yt);
            }
            Placement::Shunt => {
                let (w, _, a) = vsize(n);
                let ax = x + a.max(12.0);
                cv.wire(top, (ax, yt));
                vdraw(&mut cv, n, ax, yt, yb);
                rail.push(ax);
                top = (ax, yt);
                x = ax - a + w + 12.0;
            }
        }
    }
    // The load between the rails, the output across it.
    let r2_node = Node::Part(r2);
    let (w2, _, a2) = vsize(&r2_node);
    let ax = x + a2.max(12.0) + 12.0;
    cv.wire(top, (ax, yt));
    vdraw(&mut cv, &r2_node, ax, yt, yb);
    rail.push(ax);
    let xo = ax - a2 + w2 + 16.0;
    cv.wire((ax, yt), (xo - 3.5, yt));
    cv.wire((ax, yb), (xo - 3.5, yb));
    cv.terminal(xo, yt);
    cv.terminal(xo, yb);
    cv.text(xo, yt - 10.0, "+", "sym", "middle");
    let (out, markup) = if mech {
        ("v_2", super::svg::canvas::subscripted("v_2"))
    } else {
        ("V_2", super::svg::canvas::subscripted("V_2"))
    };
    cv.text_sized(xo + 10.0, cy + 4.0, out, "name", "start", 12.0, &markup);
    for w in rail.windows(2) {
        cv.wire((w[0], yb), (w[1], yb));
    }
    let mut bottom = yb + 16.0;
    if mech {
        cv.text(
            (xs + ax) / 2.0,
            yb + 18.0,
            "frame (return rail, v = 0)",
            "value",
            "middle",
        );
        bottom = yb + 26.0;
    }
    cv.junction_dots();
    let right = cv
        .labels
        .iter()
        .map(|l| l.bbox.x1)
        .chain(cv.symbols.iter().map(|s| s.x1))
        .fold(xo + 40.0, f64::max);
    finish(
        cv,
        &title(name, domain),
        &subtitle(r, domain),
        right,
        bottom,
    )
}

/// The heading, the frame of the SVG document and the geometry.
fn finish(cv: Canvas, title: &str, sub: &str, right: f64, bottom: f64) -> Schematic {
    let content = right + MARGIN;
    let title_w = crate::plot::text_width(title, 14.0, true) + 2.0 * MARGIN;
    let sub_w = text_width(sub, 11.0) + 2.0 * MARGIN;
    let width = content.max(title_w).max(sub_w).ceil();
    let dx = ((width - content) / 2.0).max(0.0);
    let height = (bottom + MARGIN / 2.0).ceil();
    let mut heading = Canvas::default();
    heading.text(width / 2.0, 22.0, title, "title", "middle");
    heading.text_sized(
        width / 2.0,
        40.0,
        sub,
        "port",
        "middle",
        11.0,
        &super::svg::canvas::rich(sub),
    );
    let out = super::svg::document(width, height, &heading, &cv, (dx, 0.0), LADDER_STYLE);
    let moved = |b: &Area| Area {
        x0: b.x0 + dx,
        x1: b.x1 + dx,
        y0: b.y0,
        y1: b.y1,
        text: b.text.clone(),
    };
    let mut labels: Vec<Area> = heading.labels.iter().map(|l| l.bbox.clone()).collect();
    labels.extend(cv.labels.iter().map(|l| moved(&l.bbox)));
    let lines = cv
        .wires
        .iter()
        .chain(&cv.strokes)
        .map(|w| (w.a.0 + dx, w.a.1, w.b.0 + dx, w.b.1))
        .collect();
    Schematic {
        svg: out,
        width,
        height,
        labels,
        lines,
        symbols: cv.symbols.iter().map(moved).collect(),
    }
}

/// A standalone TikZ picture of the ladder (circuitikz-free: plain TikZ with the parts as
/// labelled boxes on the rails), in the same layout as [`svg`].
pub fn tikz(r: &TwoPortRealization, domain: &Domain, name: &str) -> String {
    let (r1, arms, r2) = ladder_parts(r, domain);
    let mut s = String::new();
    s.push_str("\\documentclass[tikz,border=4pt]{standalone}\n\\begin{document}\n");
    s.push_str("\\begin{tikzpicture}[x=1cm,y=1cm,part/.style={draw,fill=white,minimum width=1.1cm,minimum height=0.5cm,font=\\small,align=center}]\n");
    let _ = writeln!(
        s,
        "  \\node[font=\\bfseries] at (0,3.4) [anchor=west] {{{}}};",
        tex(&title(name, domain))
    );
    let label = |p: &Part| {
        format!(
            "${}$\\\\{}",
            tex_name(&p.name),
            tex(&layout::value_label(p))
        )
    };
    let (emf, out) = if domain.is_mechanical() {
        ("v_s", "v_2")
    } else {
        ("E_s", "V_2")
    };
    // The source between the rails at x = 0, R1 on the upper rail.
    let _ = writeln!(
        s,
        "  \\draw (0,0) -- (0,0.7); \\draw (0,1.3) -- (0,2); \\draw (0,1) circle (0.3);\n  \\node at (0,1.12) {{\\scriptsize $+$}}; \\node at (0,0.86) {{\\scriptsize $-$}}; \\node[anchor=east] at (-0.35,1) {{${emf}$}};"
    );
    let _ = writeln!(
        s,
        "  \\draw (0,2) -- (2.4,2); \\node[part] at (1.2,2) {{{}}};",
        label(&r1)
    );
    let mut x = 2.4f64;
    for (placement, n) in &arms {
        let text = node_text(n);
        match placement {
            Placement::Series => {
                let _ = writeln!(
                    s,
                    "  \\draw ({x:.2},2) -- ({:.2},2); \\node[part] at ({:.2},2) {{{text}}};",
                    x + 2.4,
                    x + 1.2
                );
                x += 2.4;
            }
            Placement::Shunt => {
                let _ = writeln!(
                    s,
                    "  \\draw ({x:.2},2) -- ({x:.2},0); \\fill ({x:.2},2) circle (1.5pt); \\fill ({x:.2},0) circle (1.5pt); \\node[part] at ({x:.2},1) {{{text}}};"
                );
                x += 0.2;
                let _ = writeln!(s, "  \\draw ({:.2},2) -- ({x:.2},2);", x - 0.2);
                x += 1.2;
                let _ = writeln!(s, "  \\draw ({:.2},2) -- ({x:.2},2);", x - 1.2);
            }
        }
    }
    let xl = x + 0.6;
    let _ = writeln!(
        s,
        "  \\draw ({x:.2},2) -- ({xl:.2},2) -- ({xl:.2},0); \\node[part] at ({xl:.2},1) {{{}}};\n  \\draw (0,0) -- ({xl:.2},0);\n  \\draw ({xl:.2},2) -- ({:.2},2); \\draw ({xl:.2},0) -- ({:.2},0);\n  \\draw[fill=white] ({:.2},2) circle (2pt); \\draw[fill=white] ({:.2},0) circle (2pt);\n  \\node[anchor=west] at ({:.2},1) {{${out}$}};",
        label(&r2),
        xl + 1.0,
        xl + 1.0,
        xl + 1.0,
        xl + 1.0,
        xl + 1.1
    );
    if domain.is_mechanical() {
        let _ = writeln!(
            s,
            "  \\node[font=\\small,anchor=north] at ({:.2},-0.1) {{frame (return rail, $v = 0$)}};",
            xl / 2.0
        );
    }
    s.push_str("\\end{tikzpicture}\n\\end{document}\n");
    s
}

/// The parts of an arm as TikZ text: one per line, `||` for parallel members.
fn node_text(n: &Node) -> String {
    match n {
        Node::Part(p) => format!("${}$ {}", tex_name(&p.name), tex(&layout::value_label(p))),
        Node::Series(c) => c.iter().map(node_text).collect::<Vec<_>>().join("\\\\ + "),
        Node::Parallel(c) => c
            .iter()
            .map(node_text)
            .collect::<Vec<_>>()
            .join("\\\\ $\\parallel$ "),
    }
}

fn tex_name(name: &str) -> String {
    let split = name
        .char_indices()
        .find(|(_, c)| c.is_ascii_digit())
        .map_or(name.len(), |(i, _)| i);
    let (base, sub) = name.split_at(split);
    if sub.is_empty() {
        base.to_string()
    } else {
        format!("{base}_{{{sub}}}")
    }
}

fn tex(s: &str) -> String {
    s.replace('\\', "\\textbackslash{}")
        .replace('_', "\\_")
        .replace('%', "\\%")
        .replace('&', "\\&")
        .replace('#', "\\#")
        .replace('µ', "$\\mu$")
        .replace('Ω', "$\\Omega$")
}

/// The style sheet of the ladder drawings (the schematics' with circles, for the source).
const LADDER_STYLE: &str = "<style>line,polyline,path,rect,ellipse,circle{stroke:#000;stroke-width:1.5;fill:none;stroke-linejoin:round;stroke-linecap:round} .fill{fill:#000;stroke:none} .disc{fill:#ccc} .plate{stroke-width:3} .thin{stroke-width:1} .dashed{stroke-dasharray:4 3} .terminal{fill:#fff;stroke:#000;stroke-width:1.5} text{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;fill:#000;stroke:none} .name{font-size:12px;font-style:italic} .value{font-size:12px} .sym{font-size:13px} .title{font-size:14px;font-weight:bold} .port{font-size:11px}</style>\n";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;
    use crate::realization::darlington::prototype::{design_ladder, Band, Family, PrototypeSpec};
    use crate::realization::darlington::TwoPortOptions;

    fn elliptic5() -> TwoPortRealization {
        let spec = PrototypeSpec {
            family: Family::Elliptic,
            order: 5,
            ripple_db: 0.5,
            stop_db: 40.0,
        };
        design_ladder(
            &spec,
            &Band::Lowpass(rat(1000)),
            &rat(50),
            &rat(50),
            &TwoPortOptions::default(),
        )
        .unwrap()
    }

    #[test]
    fn no_label_of_a_ladder_drawing_overlaps_another_or_a_symbol() {
        let r = elliptic5();
        for domain in [
            Domain::Electrical {
                mapping: crate::domain::ElectricalMapping::Impedance,
            },
            Domain::Translational {
                frame: crate::domain::Frame::Grounded,
            },
        ] {
            let sc = schematic(&r, &domain, "elliptic5");
            assert!(sc.svg.contains("<circle"), "{}", sc.svg);
            for (i, a) in sc.labels.iter().enumerate() {
                for b in &sc.labels[i + 1..] {
                    assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
                }
                for s in &sc.symbols {
                    assert!(!a.overlaps(s), "{a:?} overlaps the symbol {s:?}");
                }
                assert!(a.x1 <= sc.width && a.y1 <= sc.height, "{a:?} outside");
            }
            let tex = tikz(&r, &domain, "elliptic5");
            assert!(tex.contains("\\begin{tikzpicture}"), "{tex}");
            assert!(tex.contains("R_{2}") || tex.contains("c_{2}"), "{tex}");
        }
    }
}
