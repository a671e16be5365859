//! The report of a run for a colleague: `report.md` and a self-contained `report.html`.
//!
//! Both are renderings of one document model ([`Block`]s), so that they say the same thing:
//!
//! - a title and a **summary of results**, one line a step (what was computed, its verdict or
//!   number, or why it did not run);
//! - one section a step: state equations as tables (a matrix of more than [`COMPACT_ABOVE`] rows
//!   or columns as its nonzero pattern and a table of its nonzero entries, so that the 24-row `C`
//!   and `D` of the flagship's state equations stay readable), comparisons as tables, every other
//!   text (trees, networks, certificates) in a code fence so that it does not reflow, and every
//!   figure the step drew embedded with its caption and a link to the CSV of its numbers;
//! - the comparison with the design report's published values, the steps that did not run, and
//!   the errata the comparisons touch.
//!
//! `report.md` refers to the figures by file name (`![caption](bode_Za_Zred.svg)`), so it is read
//! beside them; `report.html` carries each SVG inline as a `data:` URI (an `<img>`, which keeps
//! the SVG's own styles and ids from leaking into the page) and a small inline style sheet, so it
//! opens in a browser on its own. Pure functions of the [`RunReport`] and its files; no I/O.

use super::derive::StateReport;
use super::results::{OutputFile, RunReport, StepOutcome, StepRecord, StepResult};
use crate::number::format_f64;

/// A matrix with more rows or columns than this is shown as its nonzero pattern and a table of
/// its nonzero entries instead of in full.
pub const COMPACT_ABOVE: usize = 8;

/// One block of the document.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A heading of level 1 to 3; text with `code` spans.
    Heading(u8, String),
    /// A paragraph; text with `code` spans.
    Paragraph(String),
    /// Preformatted text (a code fence).
    Code(String),
    /// A table: header cells, then rows; cells are text with `code` spans.
    Table(Vec<String>, Vec<Vec<String>>),
    /// A bulleted list; items are text with `code` spans.
    List(Vec<String>),
    /// A matrix with row and column labels and exact entries as text.
    Matrix {
        /// Its name (`A`).
        name: String,
        /// Row labels.
        rows: Vec<String>,
        /// Column labels.
        cols: Vec<String>,
        /// Entries, row by row.
        entries: Vec<Vec<String>>,
    },
    /// A figure: its SVG file, a caption, and the CSV of its numbers if there is one.
    Figure {
        /// The SVG file name.
        file: String,
        /// The caption.
        caption: String,
        /// The CSV file of the figure's series.
        data: Option<String>,
    },
    /// Further files of a step (netlists, TikZ), with what each is.
    Files(Vec<(String, String)>),
}

/// The document of a run.
pub fn document(r: &RunReport) -> Vec<Block> {
    let mut doc = vec![Block::Heading(1, r.model.clone())];
    let done = r
        .steps
        .iter()
        .filter(|s| matches!(s.outcome, StepOutcome::Done { .. }))
        .count();
    let failed = r
        .steps
        .iter()
        .filter(|s| matches!(s.outcome, StepOutcome::Failed { .. }))
        .count();
    let figures = r.files.iter().filter(|f| f.name.ends_with(".svg")).count();
    doc.push(Block::Paragraph(format!(
        "Model `{}`, run by cauer {}: {} step{}, {done} ran, {failed} failed, {} skipped; {figures} figure{}.",
        r.file,
        env!("CARGO_PKG_VERSION"),
        r.steps.len(),
        plural(r.steps.len()),
        r.steps.len() - done - failed,
        plural(figures),
    )));
    doc.push(Block::Heading(2, "Summary of results".into()));
    doc.push(Block::Table(
        vec!["step".into(), "statement".into(), "result".into()],
        r.steps
            .iter()
            .map(|s| {
                vec![
                    s.step.to_string(),
                    format!("`{}`", s.statement),
                    summary_line(s),
                ]
            })
            .collect(),
    ));
    if !r.warnings.is_empty() {
        doc.push(Block::Heading(2, "Warnings".into()));
        doc.push(Block::Code(
            r.warnings
                .iter()
                .map(|w| w.rendered.trim_end().to_string())
                .collect::<Vec<_>>()
                .join("\n"),
        ));
    }
    for s in &r.steps {
        step_blocks(s, &mut doc);
    }
    if !r.comparisons.is_empty() {
        doc.push(Block::Heading(
            2,
            "Comparison with the report's published values".into(),
        ));
        doc.push(Block::Table(
            [
                "quantity",
                "equation",
                "cauer",
                "report",
                "difference",
                "remark",
            ]
            .map(String::from)
            .to_vec(),
            r.comparisons
                .iter()
                .map(|c| {
                    vec![
                        c.quantity.clone(),
                        c.equation.to_string(),
                        format_f64(c.ours, 5),
                        format_f64(c.report, 5),
                        format!("{:+.2} %", 100.0 * c.relative_difference),
                        c.remark.to_string(),
                    ]
                })
                .collect(),
        ));
    }
    let not_run: Vec<String> = r
        .failures()
        .filter_map(|s| {
            let why = match &s.outcome {
                StepOutcome::Failed { diagnostic, .. } => diagnostic.message.clone(),
                StepOutcome::Skipped { reason, .. } => reason.clone(),
                StepOutcome::Done { .. } => return None,
            };
            Some(format!(
                "step {} (line {}): `{}`: {why}",
                s.step, s.line, s.statement
            ))
        })
        .collect();
    if !not_run.is_empty() {
        doc.push(Block::Heading(2, "Steps that did not run".into()));
        doc.push(Block::List(not_run));
    }
    if !r.errata.is_empty() {
        doc.push(Block::Heading(
            2,
            "Where the report is inconsistent, and what cauer does".into(),
        ));
        doc.push(Block::List(
            r.errata
                .iter()
                .map(|(id, text)| format!("{id}: {text}."))
                .collect(),
        ));
        doc.push(Block::Paragraph(
            "The evidence for each item is in `docs/errata.md` of cauer.".into(),
        ));
    }
    doc
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// The summary line of a step: its own summary, or why it did not run.
fn summary_line(s: &StepRecord) -> String {
    match &s.outcome {
        StepOutcome::Done {
            summary,
            result: StepResult::StateEquations(r),
            ..
        } => format!(
            "{summary}: {} states, {} inputs, {} outputs{}",
            r.states.len(),
            r.inputs.len(),
            r.outputs.len(),
            if r.warnings.is_empty() {
                String::new()
            } else {
                format!(", {} causality warning(s)", r.warnings.len())
            }
        ),
        StepOutcome::Done { summary, .. } => summary.clone(),
        StepOutcome::Failed { diagnostic, .. } => format!("**failed**: {}", diagnostic.message),
        StepOutcome::Skipped { reason, .. } => format!("skipped: {reason}"),
    }
}

/// What a file of a step is, for its caption or its entry in a list of files.
fn describe_file(s: &StepRecord, file: &str) -> String {
    let summary = match &s.outcome {
        StepOutcome::Done { summary, .. } => summary.as_str(),
        _ => "",
    };
    let stem = file.rsplit_once('.').map_or(file, |(a, _)| a);
    if file.ends_with(".cir") {
        return "SPICE netlist (`.subckt`, ngspice)".into();
    }
    if file.ends_with(".tex") {
        return if matches!(s.result(), Some(StepResult::Realization(_))) {
            "the schematic as a standalone LaTeX document (circuitikz)".into()
        } else {
            "the drawing as a standalone LaTeX document (TikZ)".into()
        };
    }
    if let Some(StepResult::Realization(n)) = s.result() {
        if stem.starts_with(&n.result) {
            return format!(
                "Schematic of `{}` in the {} domain, realizing `{}`",
                n.result, n.domain, n.target
            );
        }
    }
    if let Some(StepResult::Simulation(m)) = s.result() {
        return format!(
            "Time histories of the `{}` maneuver (6-DOF submarine), one panel a quantity",
            m.scenario
        );
    }
    if let Some(rest) = stem.strip_prefix("responses_") {
        return format!("Natural and desired responses of the synthesis of `{rest}`");
    }
    if let Some(rest) = stem.strip_prefix("reduction_") {
        return format!("Bode plot of the reduction `{rest}` against the full model");
    }
    if let Some(StepResult::Causality(a)) = s.result() {
        return format!(
            "Bond graph `{}` with its causal strokes and state variables",
            a.graph
        );
    }
    match stem {
        "sea-state" => "Energy and surface angle of each design in the seaway".into(),
        "sea-state-response" => {
            "Frequency responses of the designs against the sea spectrum".into()
        }
        "sea-spectrum" => {
            "Sea spectrum and its shaping filter against the surface response (fig. 12)".into()
        }
        _ => {
            let mut c = summary.to_string();
            if let Some(first) = c.get(0..1) {
                let upper = first.to_uppercase();
                c.replace_range(0..1, &upper);
            }
            if c.is_empty() {
                stem.to_string()
            } else {
                c
            }
        }
    }
}

/// The section of one step.
fn step_blocks(s: &StepRecord, doc: &mut Vec<Block>) {
    let (title, body) = match &s.outcome {
        StepOutcome::Done {
            summary,
            result,
            text,
        } => (format!("Step {}: {summary}", s.step), Some((result, text))),
        StepOutcome::Failed { .. } => (format!("Step {}: failed", s.step), None),
        StepOutcome::Skipped { .. } => (format!("Step {}: skipped", s.step), None),
    };
    doc.push(Block::Heading(2, title));
    doc.push(Block::Paragraph(format!(
        "`{}` (line {})",
        s.statement, s.line
    )));
    match (&s.outcome, body) {
        (_, Some((result, text))) => match result {
            StepResult::StateEquations(r) => state_blocks(r, doc),
            StepResult::Comparison(c) => doc.push(Block::Table(
                ["quantity", "cauer", "report", "difference"]
                    .map(String::from)
                    .to_vec(),
                c.rows
                    .iter()
                    .map(|row| {
                        vec![
                            row.quantity.clone(),
                            format_f64(row.ours, 5),
                            format_f64(row.report, 5),
                            format!("{:+.2} %", 100.0 * row.relative_difference),
                        ]
                    })
                    .collect(),
            )),
            // The figure says it all.
            StepResult::Plot(_) => {}
            _ => doc.push(Block::Code(text.trim_end().to_string())),
        },
        (StepOutcome::Failed { diagnostic, .. }, None) => {
            doc.push(Block::Code(diagnostic.rendered.trim_end().to_string()))
        }
        (StepOutcome::Skipped { reason, .. }, None) => doc.push(Block::Paragraph(reason.clone())),
        _ => {}
    }
    let mut others = Vec::new();
    for f in &s.files {
        if f.ends_with(".svg") {
            let stem = f.trim_end_matches(".svg");
            let csv = format!("{stem}.csv");
            doc.push(Block::Figure {
                file: f.clone(),
                caption: describe_file(s, f),
                data: s.files.contains(&csv).then_some(csv),
            });
        } else if f.ends_with(".csv") && s.files.contains(&f.replace(".csv", ".svg")) {
            // Linked from its figure.
        } else {
            others.push((f.clone(), describe_file(s, f)));
        }
    }
    if !others.is_empty() {
        doc.push(Block::Files(others));
    }
}

fn state_blocks(r: &StateReport, doc: &mut Vec<Block>) {
    doc.push(Block::Paragraph(format!(
        "State equations of bond graph `{}` ({}): dx/dt = A x + B u, y = C x + D u, with the state x = ({}) and the input u = ({}); the outputs y are the effort `e_` and flow `f_` of every bond.",
        r.graph,
        if r.symbolic { "symbolic" } else { "exact" },
        r.states.join(", "),
        r.inputs.join(", ")
    )));
    let derivs: Vec<String> = r.states.iter().map(|s| format!("d{s}/dt")).collect();
    for (name, rows, cols, m) in [
        ("A", &derivs, &r.states, &r.a),
        ("B", &derivs, &r.inputs, &r.b),
        ("C", &r.outputs, &r.states, &r.c),
        ("D", &r.outputs, &r.inputs, &r.d),
    ] {
        doc.push(Block::Matrix {
            name: name.into(),
            rows: rows.clone(),
            cols: cols.clone(),
            entries: m.clone(),
        });
    }
    if !r.warnings.is_empty() {
        doc.push(Block::List(
            r.warnings.iter().map(|w| format!("warning: {w}")).collect(),
        ));
    }
    if let Some(t) = &r.transfer {
        doc.push(Block::Code(format!(
            "{} / {} = {}",
            t.output, t.input, t.plain
        )));
    }
}

/// Whether an exact entry is zero.
fn is_zero(e: &str) -> bool {
    matches!(e.trim(), "0" | "-0" | "0/1")
}

/// An exact entry with its decimal value when it is a fraction (`-3032076675315217/34359738368
/// (-88245.6)`), so that a reader sees the size.
fn entry_text(e: &str) -> String {
    if let Some((n, d)) = e.split_once('/') {
        if let (Ok(n), Ok(d)) = (n.trim().parse::<f64>(), d.trim().parse::<f64>()) {
            if d != 0.0 {
                return format!("{e} (≈ {})", format_f64(n / d, 6));
            }
        }
    }
    e.to_string()
}

/// Whether a matrix is shown compactly.
fn compact(rows: &[String], cols: &[String]) -> bool {
    rows.len() > COMPACT_ABOVE || cols.len() > COMPACT_ABOVE
}

/// The nonzero pattern of a matrix as text: one line a row, `x` for a nonzero, `.` for a zero.
fn pattern(rows: &[String], cols: &[String], entries: &[Vec<String>]) -> String {
    let width = rows.iter().map(|r| r.chars().count()).max().unwrap_or(0);
    let mut out = format!(
        "{:width$}  {}\n",
        "",
        (1..=cols.len())
            .map(|k| (k % 10).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    );
    for (label, row) in rows.iter().zip(entries) {
        let cells: Vec<&str> = row
            .iter()
            .map(|e| if is_zero(e) { "." } else { "x" })
            .collect();
        out.push_str(&format!("{label:width$}  {}\n", cells.join(" ")));
    }
    out.push_str(&format!(
        "columns: {}",
        cols.iter()
            .enumerate()
            .map(|(k, c)| format!("{} = {c}", k + 1))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    out
}

/// The nonzero entries of a matrix as table rows `(row, column, value)`.
fn nonzeros(rows: &[String], cols: &[String], entries: &[Vec<String>]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for (label, row) in rows.iter().zip(entries) {
        for (col, e) in cols.iter().zip(row) {
            if !is_zero(e) {
                out.push(vec![
                    format!("`{label}`"),
                    format!("`{col}`"),
                    format!("`{}`", entry_text(e)),
                ]);
            }
        }
    }
    out
}

/// The full table of a small matrix: the row label, then one cell a column.
fn full_table(
    rows: &[String],
    cols: &[String],
    entries: &[Vec<String>],
) -> (Vec<String>, Vec<Vec<String>>) {
    let mut header = vec![String::new()];
    header.extend(cols.iter().map(|c| format!("`{c}`")));
    let body = rows
        .iter()
        .zip(entries)
        .map(|(label, row)| {
            let mut r = vec![format!("`{label}`")];
            r.extend(row.iter().map(|e| {
                if is_zero(e) {
                    "0".to_string()
                } else {
                    format!("`{}`", entry_text(e))
                }
            }));
            r
        })
        .collect();
    (header, body)
}

// ---------------------------------------------------------------------------------------------
// Markdown
// ---------------------------------------------------------------------------------------------

/// A table cell in Markdown: pipes escaped, one line.
fn md_cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// A matrix block as the report shows it, in Markdown or HTML: a sentence (Markdown inline
/// code), the nonzero pattern of a large matrix, and a table (the nonzero entries of a large
/// matrix, else the whole matrix).
struct MatrixView {
    intro: String,
    pattern: Option<String>,
    head: Vec<String>,
    body: Vec<Vec<String>>,
}

fn matrix_view(
    name: &str,
    rows: &[String],
    cols: &[String],
    entries: &[Vec<String>],
) -> MatrixView {
    if compact(rows, cols) {
        let nz = nonzeros(rows, cols, entries);
        MatrixView {
            intro: format!(
                "{name} ({} x {}, {} nonzero): the pattern (`x` nonzero), then the nonzero entries.",
                rows.len(),
                cols.len(),
                nz.len()
            ),
            pattern: Some(pattern(rows, cols, entries)),
            head: vec!["row".into(), "column".into(), "value".into()],
            body: nz,
        }
    } else {
        let (head, body) = full_table(rows, cols, entries);
        MatrixView {
            intro: format!("{name} ({} x {}):", rows.len(), cols.len()),
            pattern: None,
            head,
            body,
        }
    }
}

fn md_table(header: &[String], rows: &[Vec<String>]) -> String {
    let mut t = format!(
        "| {} |\n|{}|\n",
        header
            .iter()
            .map(|h| md_cell(h))
            .collect::<Vec<_>>()
            .join(" | "),
        header.iter().map(|_| "---").collect::<Vec<_>>().join("|")
    );
    for r in rows {
        t.push_str(&format!(
            "| {} |\n",
            r.iter().map(|c| md_cell(c)).collect::<Vec<_>>().join(" | ")
        ));
    }
    t
}

/// A code fence long enough for the text (longer than any run of backticks in it).
fn fence(text: &str) -> String {
    let mut longest = 0;
    let mut run = 0;
    for c in text.chars() {
        if c == '`' {
            run += 1;
            longest = longest.max(run);
        } else {
            run = 0;
        }
    }
    "`".repeat(longest.max(2) + 1)
}

/// `report.md`: the [`document`] in Markdown, figures by file name.
pub fn render_markdown(r: &RunReport) -> String {
    let mut md = String::new();
    for b in document(r) {
        match b {
            Block::Heading(level, text) => {
                md.push_str(&format!("{} {text}\n\n", "#".repeat(level as usize)))
            }
            Block::Paragraph(text) => md.push_str(&format!("{text}\n\n")),
            Block::Code(text) => {
                let f = fence(&text);
                md.push_str(&format!("{f}text\n{text}\n{f}\n\n"));
            }
            Block::Table(header, rows) => {
                md.push_str(&md_table(&header, &rows));
                md.push('\n');
            }
            Block::List(items) => {
                for i in items {
                    md.push_str(&format!("- {i}\n"));
                }
                md.push('\n');
            }
            Block::Matrix {
                name,
                rows,
                cols,
                entries,
            } => {
                let v = matrix_view(&name, &rows, &cols, &entries);
                md.push_str(&format!("{}\n\n", v.intro));
                if let Some(p) = &v.pattern {
                    md.push_str(&format!("```text\n{p}\n```\n\n"));
                }
                if !v.body.is_empty() {
                    md.push_str(&md_table(&v.head, &v.body));
                    md.push('\n');
                }
            }
            Block::Figure {
                file,
                caption,
                data,
            } => {
                md.push_str(&format!(
                    "![{}]({file})\n\n",
                    caption.replace(['[', ']'], "")
                ));
                match data {
                    Some(csv) => {
                        md.push_str(&format!("*{caption}.* The numbers: [{csv}]({csv}).\n\n"))
                    }
                    None => md.push_str(&format!("*{caption}.*\n\n")),
                }
            }
            Block::Files(files) => {
                for (f, what) in files {
                    md.push_str(&format!("- [{f}]({f}): {what}\n"));
                }
                md.push('\n');
            }
        }
    }
    md.trim_end().to_string() + "\n"
}

// ---------------------------------------------------------------------------------------------
// HTML
// ---------------------------------------------------------------------------------------------

/// Escapes text for HTML (the escaping of SVG text, [`crate::plot::escape`]).
fn esc(text: &str) -> String {
    crate::plot::escape(text)
}

/// Text with `code` spans and `**bold**` as HTML.
fn inline(text: &str) -> String {
    let mut out = String::new();
    for (k, part) in text.split('`').enumerate() {
        if k % 2 == 1 {
            out.push_str(&format!("<code>{}</code>", esc(part)));
        } else {
            let mut bold = false;
            for (j, piece) in esc(part).split("**").enumerate() {
                if j > 0 {
                    out.push_str(if bold { "</strong>" } else { "<strong>" });
                    bold = !bold;
                }
                out.push_str(piece);
            }
            if bold {
                out.push_str("</strong>");
            }
        }
    }
    out
}

fn html_table(header: &[String], rows: &[Vec<String>]) -> String {
    let mut t = String::from("<table>\n<thead><tr>");
    for h in header {
        t.push_str(&format!("<th>{}</th>", inline(h)));
    }
    t.push_str("</tr></thead>\n<tbody>\n");
    for r in rows {
        t.push_str("<tr>");
        for c in r {
            t.push_str(&format!("<td>{}</td>", inline(c)));
        }
        t.push_str("</tr>\n");
    }
    t.push_str("</tbody>\n</table>\n");
    t
}

/// Standard base64 (RFC 4648) of `bytes`, for `data:` URIs.
pub fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ALPHABET[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

const STYLE: &str = "body{font-family:system-ui,-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;max-width:62rem;margin:2rem auto;padding:0 1rem;color:#1a1a1a;line-height:1.45}
h1{font-size:1.6rem;border-bottom:2px solid #ccc;padding-bottom:.3rem}h2{font-size:1.2rem;margin-top:2rem;border-bottom:1px solid #e0e0e0}
code,pre{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:.85rem}
pre{background:#f6f8fa;border:1px solid #e1e4e8;border-radius:4px;padding:.6rem;overflow-x:auto;line-height:1.3}
table{border-collapse:collapse;margin:.6rem 0;font-size:.9rem}th,td{border:1px solid #d0d7de;padding:.2rem .5rem;text-align:left;vertical-align:top}
th{background:#f0f3f6}figure{margin:1rem 0}figure img{max-width:100%;height:auto;border:1px solid #eee}figcaption{font-size:.9rem;color:#444}
.matrix td{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:.8rem}";

/// `report.html`: the [`document`] as one self-contained page; `files` are the run's files (the
/// SVGs are inlined from them, other files are linked by name).
pub fn render_html(r: &RunReport, files: &[OutputFile]) -> String {
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n",
        esc(&r.model)
    );
    let mut figure_number = 0;
    for b in document(r) {
        match b {
            Block::Heading(level, text) => {
                h.push_str(&format!("<h{level}>{}</h{level}>\n", inline(&text)))
            }
            Block::Paragraph(text) => h.push_str(&format!("<p>{}</p>\n", inline(&text))),
            Block::Code(text) => h.push_str(&format!("<pre>{}</pre>\n", esc(&text))),
            Block::Table(header, rows) => h.push_str(&html_table(&header, &rows)),
            Block::List(items) => {
                h.push_str("<ul>\n");
                for i in items {
                    h.push_str(&format!("<li>{}</li>\n", inline(&i)));
                }
                h.push_str("</ul>\n");
            }
            Block::Matrix {
                name,
                rows,
                cols,
                entries,
            } => {
                let v = matrix_view(&name, &rows, &cols, &entries);
                h.push_str(&format!("<p>{}</p>\n", inline(&v.intro)));
                if let Some(p) = &v.pattern {
                    h.push_str(&format!("<pre>{}</pre>\n", esc(p)));
                }
                if !v.body.is_empty() {
                    h.push_str("<div class=\"matrix\">\n");
                    h.push_str(&html_table(&v.head, &v.body));
                    h.push_str("</div>\n");
                }
            }
            Block::Figure {
                file,
                caption,
                data,
            } => {
                figure_number += 1;
                let img = match files.iter().find(|f| f.name == file) {
                    Some(f) => format!(
                        "<img alt=\"{}\" src=\"data:image/svg+xml;base64,{}\">",
                        esc(&caption),
                        base64(f.bytes())
                    ),
                    None => format!("<p>(the figure {} was not made)</p>", esc(&file)),
                };
                let link = data
                    .map(|csv| format!(" The numbers: <a href=\"{0}\">{0}</a>.", esc(&csv)))
                    .unwrap_or_default();
                h.push_str(&format!(
                    "<figure id=\"figure-{figure_number}\">\n{img}\n<figcaption>Figure {figure_number}: {}. File <a href=\"{1}\">{1}</a>.{link}</figcaption>\n</figure>\n",
                    inline(&caption),
                    esc(&file)
                ));
            }
            Block::Files(list) => {
                h.push_str("<ul>\n");
                for (f, what) in list {
                    h.push_str(&format!(
                        "<li><a href=\"{0}\">{0}</a>: {1}</li>\n",
                        esc(&f),
                        inline(&what)
                    ));
                }
                h.push_str("</ul>\n");
            }
        }
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (input, want) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(input.as_bytes()), want, "{input}");
        }
    }

    #[test]
    fn inline_code_and_bold_are_escaped() {
        assert_eq!(
            inline("a `x<y` **b & c**"),
            "a <code>x&lt;y</code> <strong>b &amp; c</strong>"
        );
    }

    #[test]
    fn a_large_matrix_is_shown_as_its_pattern_and_nonzeros() {
        let rows: Vec<String> = (0..10).map(|k| format!("r{k}")).collect();
        let cols = vec!["a".to_string(), "b".to_string()];
        let entries: Vec<Vec<String>> = (0..10)
            .map(|k| vec![if k == 3 { "1/4".into() } else { "0".into() }, "0".into()])
            .collect();
        assert!(compact(&rows, &cols));
        let p = pattern(&rows, &cols, &entries);
        assert!(p.contains("r3  x .") && p.contains("r0  . ."), "{p}");
        let nz = nonzeros(&rows, &cols, &entries);
        assert_eq!(nz, vec![vec!["`r3`", "`a`", "`1/4 (≈ 0.25)`"]]);
    }

    #[test]
    fn a_fence_is_longer_than_the_backticks_inside() {
        assert_eq!(fence("no ticks"), "```");
        assert_eq!(fence("a ```` b"), "`````");
    }
}
