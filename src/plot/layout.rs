//! Text and layout of a plot: the font metrics of labels (`text_width`), wrapping, the boxes
//! of every text (`TextBox`, for the collision tests), label placement and the styles of the
//! series (split from `plot/mod.rs`).

use super::*;

/// Font sizes in pixels.
pub(super) const TITLE_SIZE: f64 = 15.0;
pub(super) const AXIS_SIZE: f64 = 13.0;
pub(super) const TICK_SIZE: f64 = 12.0;
pub(super) const LABEL_SIZE: f64 = 12.0;
pub(super) const BAND_SIZE: f64 = 11.0;

/// What a piece of text is in a plot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TextRole {
    /// A plot's title (one box per line).
    Title,
    /// A tick label.
    TickLabel,
    /// An axis title ("frequency (rad/s)").
    AxisTitle,
    /// A legend entry.
    Legend,
    /// A label next to a scatter point.
    PointLabel,
    /// A band's label.
    BandLabel,
    /// A reference line's label.
    LineLabel,
}

/// The box a piece of rendered text occupies, in canvas pixels (`y` down), from the measured
/// advance widths of its characters (see [`text_width`]), its font's ascent (0.8 em) and descent
/// (0.25 em).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TextBox {
    /// The text.
    pub text: String,
    /// What it is.
    pub role: TextRole,
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

impl TextBox {
    /// Whether two boxes overlap (touching edges do not count).
    pub fn overlaps(&self, other: &TextBox) -> bool {
        self.rect().overlaps(&other.rect())
    }

    pub(super) fn rect(&self) -> Rect {
        Rect::new(self.x0, self.y0, self.x1, self.y1)
    }
}

/// The advance width in pixels of `text` at `size` pixels, from the metrics of DejaVu Sans (the
/// first font the SVGs ask for, and the widest of them, so that the estimate is an upper bound for
/// Helvetica and Arial); bold text is 10% wider.
pub fn text_width(text: &str, size: f64, bold: bool) -> f64 {
    let em: f64 = text
        .chars()
        .map(|c| match c {
            'i' | 'j' | 'l' | 'I' | '!' | '|' | '.' | ',' | ':' | ';' | '\'' => 0.32,
            ' ' => 0.32,
            'f' | 't' | 'r' => 0.42,
            '(' | ')' | '[' | ']' | '{' | '}' => 0.40,
            '-' => 0.37,
            '/' | '\\' => 0.34,
            '0'..='9' => 0.64,
            'm' => 0.98,
            'w' => 0.82,
            'M' => 0.87,
            'W' => 1.0,
            '^' | '=' | '+' | '<' | '>' | '~' => 0.84,
            '_' => 0.5,
            '%' => 0.96,
            'a'..='z' => 0.63,
            'A'..='Z' => 0.73,
            c if c.is_ascii() => 0.64,
            _ => 0.8,
        })
        .sum();
    em * size * if bold { 1.1 } else { 1.0 }
}

/// Splits `text` into lines no wider than `width` at word boundaries (a single long word stays
/// whole).
pub(super) fn wrap(text: &str, size: f64, bold: bool, width: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && text_width(&candidate, size, bold) > width {
            lines.push(std::mem::take(&mut line));
            line = word.to_string();
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// A pixel rectangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rect {
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) x1: f64,
    pub(super) y1: f64,
}

impl Rect {
    pub(super) fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Self {
        Rect { x0, y0, x1, y1 }
    }
    pub(super) fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    pub(super) fn contains(&self, x: f64, y: f64) -> bool {
        (self.x0..=self.x1).contains(&x) && (self.y0..=self.y1).contains(&y)
    }
    pub(super) fn contains_rect(&self, o: &Rect) -> bool {
        o.x0 >= self.x0 - 1e-9
            && o.x1 <= self.x1 + 1e-9
            && o.y0 >= self.y0 - 1e-9
            && o.y1 <= self.y1 + 1e-9
    }
    pub(super) fn grow(&self, d: f64) -> Rect {
        Rect::new(self.x0 - d, self.y0 - d, self.x1 + d, self.y1 + d)
    }
}

/// Horizontal anchoring of text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Anchor {
    Start,
    Middle,
    End,
}

/// A piece of text to draw.
#[derive(Debug, Clone)]
pub(super) struct Text {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) anchor: Anchor,
    pub(super) size: f64,
    pub(super) bold: bool,
    pub(super) rotate: bool,
    pub(super) colour: &'static str,
    pub(super) content: String,
    pub(super) role: TextRole,
}

impl Text {
    pub(super) fn new(
        x: f64,
        y: f64,
        anchor: Anchor,
        size: f64,
        content: &str,
        role: TextRole,
    ) -> Self {
        Text {
            x,
            y,
            anchor,
            size,
            bold: false,
            rotate: false,
            colour: "black",
            content: content.to_string(),
            role,
        }
    }

    pub(super) fn colour(mut self, colour: &'static str) -> Self {
        self.colour = colour;
        self
    }

    /// The box, from the baseline point `(x, y)` and the anchor.
    pub(super) fn bbox(&self) -> TextBox {
        let w = text_width(&self.content, self.size, self.bold);
        let (a, d) = (0.8 * self.size, 0.25 * self.size);
        let (s0, s1) = match self.anchor {
            Anchor::Start => (0.0, w),
            Anchor::Middle => (-w / 2.0, w / 2.0),
            Anchor::End => (-w, 0.0),
        };
        let (x0, y0, x1, y1) = if self.rotate {
            // Rotated by -90 degrees about (x, y): the text runs upwards.
            (self.x - a, self.y - s1, self.x + d, self.y - s0)
        } else {
            (self.x + s0, self.y - a, self.x + s1, self.y + d)
        };
        TextBox {
            text: self.content.clone(),
            role: self.role,
            x0,
            y0,
            x1,
            y1,
        }
    }

    pub(super) fn write(&self, out: &mut String) {
        let anchor = match self.anchor {
            Anchor::Start => "",
            Anchor::Middle => " text-anchor=\"middle\"",
            Anchor::End => " text-anchor=\"end\"",
        };
        let weight = if self.bold {
            " font-weight=\"bold\""
        } else {
            ""
        };
        let fill = if self.colour == "black" {
            String::new()
        } else {
            format!(" fill=\"{}\"", self.colour)
        };
        let rotate = if self.rotate {
            format!(" transform=\"rotate(-90 {} {})\"", num(self.x), num(self.y))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\"{anchor} font-size=\"{}\"{weight}{fill}{rotate}>{}</text>",
            num(self.x),
            num(self.y),
            num(self.size),
            escape(&self.content)
        );
    }
}

/// Places a text at the first candidate whose box lies inside `within`, overlaps neither the
/// boxes placed so far nor the obstacles, and keeps clear of the drawn lines (`points`, in
/// pixels); else at the first candidate free of text and obstacles (a label may cross a curve
/// rather than another label); else at the first candidate.
#[allow(clippy::too_many_arguments)]
pub(super) fn place(
    candidates: &[(f64, f64, Anchor)],
    content: &str,
    size: f64,
    role: TextRole,
    within: &Rect,
    placed: &[Rect],
    obstacles: &[Rect],
    points: &[(f64, f64)],
) -> Text {
    let make = |&(x, y, a): &(f64, f64, Anchor)| Text::new(x, y, a, size, content, role);
    let free = |t: &Text| {
        let r = t.bbox().rect();
        within.contains_rect(&r)
            && !placed.iter().any(|p| p.overlaps(&r.grow(1.0)))
            && !obstacles.iter().any(|p| p.overlaps(&r))
    };
    let clear = |t: &Text| {
        let r = t.bbox().rect().grow(2.0);
        !points.iter().any(|&(x, y)| r.contains(x, y))
    };
    let texts: Vec<Text> = candidates.iter().map(make).collect();
    texts
        .iter()
        .position(|t| free(t) && clear(t))
        .or_else(|| texts.iter().position(free))
        .map(|k| texts[k].clone())
        .unwrap_or_else(|| make(&candidates[0]))
}

/// A leader line from a marker's edge to its label's box, in pixels.
pub(super) type Leader = ((f64, f64), (f64, f64));

/// Places the label of the marker at `at`: at the first of the `near` candidates that lies
/// inside `within`, clear of the texts placed so far, of every marker and of the drawn lines;
/// else at the nearest free place on rings of growing radius around the marker, joined to it by
/// a leader line (returned, from the marker's edge to the label's box) that crosses no text and
/// no other marker; else wherever [`place`] puts it, without a leader.
pub(super) fn place_point_label(
    at: (f64, f64),
    near: &[(f64, f64, Anchor)],
    content: &str,
    within: &Rect,
    placed: &[Rect],
    markers: &[Rect],
    points: &[(f64, f64)],
) -> (Text, Option<Leader>) {
    let size = BAND_SIZE;
    let role = TextRole::PointLabel;
    let free = |r: &Rect| {
        within.contains_rect(r)
            && !placed.iter().any(|p| p.overlaps(&r.grow(1.0)))
            && !markers.iter().any(|m| m.overlaps(r))
            && !points.iter().any(|&(x, y)| r.grow(2.0).contains(x, y))
    };
    for &(x, y, a) in near {
        let t = Text::new(x, y, a, size, content, role);
        if free(&t.bbox().rect()) {
            return (t, None);
        }
    }
    let (px, py) = at;
    let mut radius = 30.0;
    while radius <= 240.0 {
        for k in 0..24 {
            let angle = std::f64::consts::TAU * k as f64 / 24.0;
            let (cx, cy) = (px + radius * angle.cos(), py - radius * angle.sin());
            // The label centred at (cx, cy): its baseline a third of the size below.
            let t = Text::new(cx, cy + 0.3 * size, Anchor::Middle, size, content, role);
            let r = t.bbox().rect();
            if !free(&r) {
                continue;
            }
            // The leader: from the marker's edge to the nearest point of the label's box, two
            // pixels short of it.
            let (qx, qy) = (px.clamp(r.x0, r.x1), py.clamp(r.y0, r.y1));
            let len = (qx - px).hypot(qy - py);
            if len < 12.0 {
                continue;
            }
            let (ux, uy) = ((qx - px) / len, (qy - py) / len);
            let a = (px + 7.0 * ux, py + 7.0 * uy);
            let b = (qx - 2.0 * ux, qy - 2.0 * uy);
            let crosses = |o: &Rect| {
                let o = super::PixelBox::new(o.x0, o.y0, o.x1, o.y1);
                o.meets_segment(a, b)
            };
            if placed.iter().any(crosses)
                || markers.iter().filter(|m| !m.contains(px, py)).any(crosses)
            {
                continue;
            }
            return (t, Some((a, b)));
        }
        radius += 16.0;
    }
    let t = place(near, content, size, role, within, placed, markers, points);
    (t, None)
}

/// The legend's place and entries.
#[derive(Debug, Clone)]
pub(super) struct LegendBox {
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) w: f64,
    pub(super) h: f64,
    pub(super) entries: Vec<usize>,
}

/// A laid-out plot: its frame, every text and the legend.
pub(super) struct Layout<'a> {
    pub(super) frame: Frame<'a>,
    pub(super) texts: Vec<Text>,
    pub(super) legend: Option<LegendBox>,
    /// Leader lines from markers to their labels, in pixels.
    pub(super) leaders: Vec<((f64, f64), (f64, f64))>,
    /// Whether the legend found a free corner (false: lay out again with it outside).
    pub(super) legend_fits: bool,
}

/// The pixels the data covers: points along every line (at most 3 px apart) inside the plotting
/// area, and the boxes of the scatter markers.
pub(super) fn data_pixels(plot: &Plot, frame: &Frame) -> (Vec<(f64, f64)>, Vec<Rect>) {
    let area = Rect::new(frame.left, frame.top, frame.right, frame.bottom);
    let mut points = Vec::new();
    let mut markers = Vec::new();
    // The number of sampled points is bounded (pixel coordinates are clamped).
    let budget = 400_000usize;
    for s in &plot.series {
        for (x, up) in clip_marks(frame, s) {
            let y = if up {
                frame.top + 5.0
            } else {
                frame.bottom - 5.0
            };
            markers.push(Rect::new(x - 6.0, y - 6.0, x + 6.0, y + 6.0));
        }
        let mut prev: Option<(f64, f64)> = None;
        for (x, y) in s.points() {
            let p = match (frame.px(x), frame.py(y)) {
                (Some(px), Some(py)) => Some((px.clamp(-1e4, 1e4), py.clamp(-1e4, 1e4))),
                _ => None,
            };
            match (s.kind, p) {
                (SeriesKind::Scatter, Some((px, py))) => {
                    if area.contains(px, py) {
                        markers.push(Rect::new(px - 6.0, py - 6.0, px + 6.0, py + 6.0));
                    }
                }
                (SeriesKind::Line, Some((px, py))) => {
                    if let Some((qx, qy)) = prev {
                        let len = ((px - qx).powi(2) + (py - qy).powi(2)).sqrt();
                        let n = ((len / 3.0).ceil() as usize).clamp(1, 2000);
                        for k in 0..=n {
                            if points.len() >= budget {
                                break;
                            }
                            let f = k as f64 / n as f64;
                            let (x, y) = (qx + f * (px - qx), qy + f * (py - qy));
                            if area.contains(x, y) {
                                points.push((x, y));
                            }
                        }
                    } else if area.contains(px, py) {
                        points.push((px, py));
                    }
                    prev = Some((px, py));
                }
                _ => prev = None,
            }
        }
    }
    (points, markers)
}

/// The resolved legend style of a series.
#[derive(Debug, Clone, Copy)]
pub(super) enum Style {
    Line(Dash),
    Marker(Marker),
}

/// The colour and style of each series, from its own settings or its position.
pub(super) fn series_styles(plot: &Plot) -> Vec<(String, Style)> {
    let mut line_index = 0;
    let mut scatter_index = 0;
    plot.series
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let colour = s
                .colour
                .clone()
                .unwrap_or_else(|| PALETTE[k % PALETTE.len()].to_string());
            let style = match s.kind {
                SeriesKind::Line => {
                    let dash = s.dash.unwrap_or(Dash::nth(line_index));
                    line_index += 1;
                    Style::Line(dash)
                }
                SeriesKind::Scatter => {
                    let marker = s.marker.unwrap_or(Marker::nth(scatter_index));
                    scatter_index += 1;
                    Style::Marker(marker)
                }
            };
            (colour, style)
        })
        .collect()
}
