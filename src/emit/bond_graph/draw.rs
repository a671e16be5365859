//! The SVG and TikZ writers of a bond-graph [`Drawing`] and its text boxes.

use super::{marks, stroke_half_lengths, Drawing, LABEL_SIZE, NOTE_SIZE};
use crate::plot::{text_width, TextBox, TextRole};
use std::fmt::Write as _;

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

/// A note as SVG text: a state variable's element name as a subscript (`state p_Is` as `p`
/// with `Is` below the line).
fn note_markup(note: &str) -> String {
    match note.strip_prefix("state ") {
        Some(var) => format!("state {}", crate::emit::svg::canvas::subscripted(var)),
        None => escape(note),
    }
}

/// A note in LaTeX: `state $p_{\mathrm{Is}}$`.
fn note_tex(note: &str) -> String {
    match note.strip_prefix("state ").and_then(|v| v.split_once('_')) {
        Some((a, b)) => format!(
            "state ${}_{{\\mathrm{{{}}}}}$",
            tex_escape(a),
            tex_escape(b)
        ),
        None => tex_escape(note),
    }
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
                note_markup(note)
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
                note_tex(note)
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
