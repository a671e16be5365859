//! SVG schematics in the standard forms of the textbooks.
//!
//! - Electrical networks are drawn as IEEE 315 / IEC 60617 draw them: a ladder over a return
//!   rail, the port on the left (`p` on the upper rail, `n` on the return rail), series arms on
//!   the upper rail and shunt arms between the rails ([`layout::columns`]). Resistors are
//!   zigzags, inductors four turns, capacitors two plates; coupled coils carry polarity dots and
//!   a note with `M` and `k = 1`. Behind a motor (figure 21 of the report) the winding's network
//!   is this ladder and the motor is a two-port gyrator `GY` with its modulus `K_T`, between the
//!   shaft port (`T`, `ω`) and the winding port (`e`, `i`).
//! - Mechanical networks are drawn between their two terminals as Smith's inerter papers draw
//!   them (M. C. Smith, "Synthesis of mechanical networks: the inerter", IEEE TAC 47, 2002): a
//!   chain left to right, the members of a parallel connection stacked between two bars.
//!   Translational parts: spring (zigzag), damper (dashpot), inerter (Smith's flywheel in a
//!   housing), mass (a block on the inertial frame). Rotational parts have rotary symbols: the
//!   torsion spring a helix on the shaft, the rotary damper a viscous coupling (two discs with
//!   the fluid between them), the rotary inerter a flywheel disc.
//!
//! Junction dots sit exactly where three or more wires meet (T-junctions), never on a plain
//! corner ([`canvas::Canvas::junction_dots`]). Values are in engineering notation with SI
//! prefixes and unit symbols ([`crate::emit::value`]); names carry their index as a subscript.
//! The title and the subtitle (the port relation and the verification) fit the canvas: the
//! canvas is as wide as they are, and a long subtitle is wrapped. [`schematic`] returns the
//! geometry (labels, wires, symbol boxes) with the SVG, for the collision tests; the SVG is a
//! pure function of the circuit.

pub mod canvas;
pub mod layout;

use super::Document;
use crate::domain::{Domain, ElectricalMapping, Frame};
use crate::emit::value::value_text;
pub use canvas::Area;
use canvas::{text_width, Canvas};
use layout::{columns, hdraw, hsize, vdraw, vsize, Column};
use std::fmt::Write;

const MARGIN: f64 = 24.0;
const TOP: f64 = 64.0;
const TITLE_SIZE: f64 = 14.0;

/// A drawn schematic with its geometry.
#[derive(Debug, Clone)]
pub struct Schematic {
    /// The SVG document.
    pub svg: String,
    /// Canvas width in px.
    pub width: f64,
    /// Canvas height in px.
    pub height: f64,
    /// Every text's box (title and subtitle included).
    pub labels: Vec<Area>,
    /// Every wire and every line inside a symbol, as `(x1, y1, x2, y2)`.
    pub lines: Vec<(f64, f64, f64, f64)>,
    /// The bounding box of every symbol.
    pub symbols: Vec<Area>,
}

/// The name of a realization method as the literature writes it.
pub fn method_title(m: crate::realization::Method) -> &'static str {
    use crate::realization::Method as M;
    match m {
        M::Foster1 => "Foster I",
        M::Foster2 => "Foster II",
        M::Cauer1 => "Cauer I",
        M::Cauer2 => "Cauer II",
        M::Ladder => "ladder",
        M::Brune => "Brune",
        M::BottDuffin => "Bott-Duffin",
        M::Auto => "automatic",
        M::Minimal => "minimal",
    }
}

/// The title of a drawing: the network's name, its form and its domain, without repeating the
/// form when the name is the form's (`brune` realized by Brune's method).
pub fn title(doc: &Document<'_>) -> String {
    let method = method_title(doc.realization.method);
    let domain = doc.circuit.domain.name();
    let plain = |s: &str| s.to_lowercase().replace(['_', '-', ' '], "");
    if plain(doc.name) == plain(method) || plain(doc.name) == plain(doc.realization.method.name()) {
        format!("{method} realization, {domain} domain")
    } else {
        format!("{}: {method} realization, {domain} domain", doc.name)
    }
}

/// The SVG schematic.
pub fn emit(doc: &Document<'_>) -> String {
    schematic(doc).svg
}

/// The schematic and its geometry.
pub fn schematic(doc: &Document<'_>) -> Schematic {
    let c = doc.circuit;
    let mut cv = Canvas::default();
    let motor = match &c.domain {
        Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt },
        } => Some(kt.clone()),
        _ => None,
    };
    let (right, bottom) = match &c.domain {
        Domain::Electrical { .. } => electrical(&mut cv, &c.root, motor.as_ref()),
        _ => mechanical(
            &mut cv,
            &c.root,
            matches!(
                c.domain,
                Domain::Translational {
                    frame: Frame::Grounded
                }
            ),
        ),
    };
    let mut y = bottom + 16.0;
    for k in &c.couplings {
        let note = format!(
            "{} and {} coupled (k = 1, dots mark the polarity): M = {}",
            k.primary,
            k.secondary,
            value_text(&k.mutual, "H", layout::SIG)
        );
        cv.text(MARGIN, y, &note, "value", "start");
        y += 16.0;
    }
    cv.junction_dots();
    // The title and the subtitle, wrapped at "; " when wider than the drawing.
    let title = title(doc);
    let sub = format!(
        "{}; verified: {}",
        c.domain.port_relation(),
        short_verification(doc)
    );
    let content = cv.labels.iter().map(|l| l.bbox.x1).fold(right, f64::max) + MARGIN;
    let title_w = crate::plot::text_width(&title, TITLE_SIZE, true) + 2.0 * MARGIN;
    let sub_lines: Vec<String> = if text_width(&sub, 11.0) + 2.0 * MARGIN > content.max(title_w) {
        sub.split("; ").map(str::to_string).collect()
    } else {
        vec![sub]
    };
    let sub_w = sub_lines
        .iter()
        .map(|s| text_width(s, 11.0))
        .fold(0.0, f64::max)
        + 2.0 * MARGIN;
    let width = content.max(title_w).max(sub_w).ceil();
    let shift = ((width - content) / 2.0).max(0.0);
    let extra_sub = 14.0 * (sub_lines.len() as f64 - 1.0);
    let height = (y - 16.0 + MARGIN / 2.0 + extra_sub).ceil();
    // Move the drawing right (centred) and down (under a wrapped subtitle).
    let (dx, dy) = (shift, extra_sub);
    let mut heading = Canvas::default();
    heading.text(width / 2.0, 22.0, &title, "title", "middle");
    for (i, s) in sub_lines.iter().enumerate() {
        let yy = 40.0 + 14.0 * i as f64;
        heading.text_sized(width / 2.0, yy, s, "port", "middle", 11.0, &canvas::rich(s));
    }
    let out = document(width, height, &heading, &cv, (dx, dy), SCHEMATIC_STYLE);
    let moved = |b: &Area| Area {
        x0: b.x0 + dx,
        x1: b.x1 + dx,
        y0: b.y0 + dy,
        y1: b.y1 + dy,
        text: b.text.clone(),
    };
    let mut labels: Vec<Area> = heading.labels.iter().map(|l| l.bbox.clone()).collect();
    labels.extend(cv.labels.iter().map(|l| moved(&l.bbox)));
    let lines = cv
        .wires
        .iter()
        .chain(&cv.strokes)
        .map(|w| (w.a.0 + dx, w.a.1 + dy, w.b.0 + dx, w.b.1 + dy))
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

/// A mechanical network between its two terminals; returns the right and bottom extents.
fn mechanical(cv: &mut Canvas, root: &crate::domain::Node, grounded: bool) -> (f64, f64) {
    let (w, h) = hsize(root);
    let ym = TOP + 8.0 + h / 2.0;
    let xp = MARGIN;
    let x0 = xp + 20.0;
    cv.terminal(xp, ym);
    cv.text(xp, ym - 10.0, "p", "name", "middle");
    cv.wire((xp + 3.5, ym), (x0, ym));
    hdraw(cv, root, x0, ym - h / 2.0);
    let xn = x0 + w + 20.0;
    cv.wire((x0 + w, ym), (xn - 3.5, ym));
    cv.terminal(xn, ym);
    cv.text(xn, ym - 10.0, "n", "name", "middle");
    let mut bottom = ym + h / 2.0;
    if grounded {
        cv.text(xn, ym + 28.0, "frame", "value", "middle");
        bottom = bottom.max(ym + 30.0);
    }
    (xn + 14.0, bottom)
}

/// An electrical network as a ladder over its return rail, behind the motor's gyrator when
/// there is one; returns the right and bottom extents.
fn electrical(
    cv: &mut Canvas,
    root: &crate::domain::Node,
    kt: Option<&crate::number::Rational>,
) -> (f64, f64) {
    let cols = columns(root);
    // The rails: the upper one below the tallest series arm, the gap as tall as the tallest
    // shunt arm and deeper than any series arm reaches.
    let mut above: f64 = 24.0;
    let mut gap: f64 = layout::PART_V;
    for col in &cols {
        match col {
            Column::Series(n) => {
                let h = hsize(n).1 / 2.0;
                above = above.max(h);
                gap = gap.max(h + 24.0);
            }
            Column::Shunt(n) => gap = gap.max(vsize(n).1),
            Column::Close => {}
        }
    }
    let yt = TOP + above;
    let yb = yt + gap;
    let mut xp = MARGIN;
    let mut bottom = yb + 24.0;
    if let Some(kt) = kt {
        xp = gyrator(cv, kt, yt, yb);
        bottom = yb + 46.0;
    }
    cv.terminal(xp, yt);
    cv.terminal(xp, yb);
    cv.text(xp, yt - 10.0, "p", "name", "middle");
    cv.text(xp, yb + 18.0, "n", "name", "middle");
    let mut x = xp + 24.0;
    let mut top = (xp + 3.5, yt);
    let mut rail = vec![xp + 3.5];
    for col in &cols {
        match col {
            Column::Series(n) => {
                let (w, h) = hsize(n);
                cv.wire(top, (x, yt));
                hdraw(cv, n, x, yt - h / 2.0);
                x += w;
                top = (x, yt);
            }
            Column::Shunt(n) => {
                let (w, _, a) = vsize(n);
                let ax = x + a.max(12.0);
                cv.wire(top, (ax, yt));
                vdraw(cv, n, ax, yt, yb);
                rail.push(ax);
                top = (ax, yt);
                x = ax - a + w + 12.0;
            }
            Column::Close => {
                let ax = x + 12.0;
                cv.wire(top, (ax, yt));
                cv.wire((ax, yt), (ax, yb));
                rail.push(ax);
                top = (ax, yt);
                x = ax + 12.0;
            }
        }
    }
    if rail.len() == 1 {
        // A chain with no arm to the rail (not produced by `columns`): close it.
        cv.wire(top, (x + 12.0, yt));
        cv.wire((x + 12.0, yt), (x + 12.0, yb));
        rail.push(x + 12.0);
    }
    for w in rail.windows(2) {
        cv.wire((w[0], yb), (w[1], yb));
    }
    let reach = cv
        .labels
        .iter()
        .map(|l| l.bbox.x1)
        .chain(cv.symbols.iter().map(|s| s.x1))
        .fold(x, f64::max);
    (reach, bottom)
}

/// The motor: a two-port gyrator with its modulus between the shaft port and the winding
/// port; returns the abscissa of the winding terminals.
fn gyrator(cv: &mut Canvas, kt: &crate::number::Rational, yt: f64, yb: f64) -> f64 {
    let xs = MARGIN;
    let bx = xs + 56.0;
    let bw = 56.0;
    cv.terminal(xs, yt);
    cv.terminal(xs, yb);
    cv.wire((xs + 3.5, yt), (bx, yt));
    cv.wire((xs + 3.5, yb), (bx, yb));
    cv.rect(bx, yt - 14.0, bw, yb - yt + 28.0);
    cv.text(bx + bw / 2.0, (yt + yb) / 2.0 - 2.0, "GY", "sym", "middle");
    let (my, kt_markup) = ((yt + yb) / 2.0 + 14.0, canvas::rich("K_T"));
    cv.text_sized(
        bx + bw / 2.0,
        my,
        "K_T",
        "value",
        "middle",
        12.0,
        &kt_markup,
    );
    cv.text(xs + 26.0, yt - 12.0, "shaft", "value", "middle");
    cv.text(xs + 26.0, (yt + yb) / 2.0 + 4.0, "T, ω", "value", "middle");
    let xp = bx + bw + 40.0;
    cv.wire((bx + bw, yt), (xp - 3.5, yt));
    cv.wire((bx + bw, yb), (xp - 3.5, yb));
    cv.text(
        (bx + bw + xp) / 2.0,
        (yt + yb) / 2.0 + 4.0,
        "e, i",
        "value",
        "middle",
    );
    let modulus = format!(
        "motor: K_T = {}; T = K_T i, e = K_T ω",
        value_text(kt, "N m/A", layout::SIG)
    );
    let markup = canvas::rich(&modulus);
    cv.text_sized(
        xs - 4.0,
        yb + 40.0,
        &modulus,
        "value",
        "start",
        12.0,
        &markup,
    );
    xp
}

fn short_verification(doc: &Document<'_>) -> String {
    match &doc.realization.verification {
        crate::realization::Verification::Exact => "exact".into(),
        crate::realization::Verification::WithinTolerance { relative_error, .. } => {
            format!("rel. error {relative_error:.1e}")
        }
    }
}

/// The style sheet of the schematics.
const SCHEMATIC_STYLE: &str = "<style>line,polyline,path,rect,ellipse{stroke:#000;stroke-width:1.5;fill:none;stroke-linejoin:round;stroke-linecap:round} .fill{fill:#000;stroke:none} .disc{fill:#ccc} .plate{stroke-width:3} .thin{stroke-width:1} .dashed{stroke-dasharray:4 3} .terminal{fill:#fff;stroke:#000;stroke-width:1.5} text{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;fill:#000} .name{font-size:12px;font-style:italic} .value{font-size:12px} .sym{font-size:13px} .title{font-size:14px;font-weight:bold} .port{font-size:11px}</style>\n";

/// An SVG document of `width` x `height`: a white page, the `heading` in place and the drawing
/// `cv` moved by `shift`, styled by `style` (one `<style>` element).
pub(crate) fn document(
    width: f64,
    height: f64,
    heading: &Canvas,
    cv: &Canvas,
    shift: (f64, f64),
    style: &str,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}">"#
    );
    out.push_str(style);
    let _ = writeln!(
        out,
        r##"<rect x="0" y="0" width="{width:.0}" height="{height:.0}" style="fill:#fff;stroke:none"/>"##
    );
    out.push_str(&heading.body);
    let _ = writeln!(
        out,
        r#"<g transform="translate({:.1},{:.1})">"#,
        shift.0, shift.1
    );
    out.push_str(&cv.wires_svg());
    out.push_str(&cv.body);
    out.push_str("</g>\n</svg>\n");
    out
}
