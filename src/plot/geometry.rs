//! The geometry of a rendered figure, for collision tests: every text box, every plotting area
//! (frame), every drawn line segment inside a frame (curves clipped to their frame, reference
//! lines, leader lines), every marker and clip mark, and every legend box, in canvas pixels
//! (`y` down). [`Geometry::collisions`] names each text that overlaps another text, leaves the
//! canvas, straddles a frame's edge, or is crossed by a line or covered by a marker.
//!
//! A segment crosses a box when the two share a point (Liang-Barsky clipping of the segment to
//! the box, shrunk by a pixel on each side: a glyph box holds the font's whole ascent and descent,
//! so a line grazing its edge does not touch a glyph).

/// An axis-aligned pixel box.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PixelBox {
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

impl PixelBox {
    /// The box with the given edges (in any order).
    pub fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Self {
        PixelBox {
            x0: x0.min(x1),
            y0: y0.min(y1),
            x1: x0.max(x1),
            y1: y0.max(y1),
        }
    }

    /// Whether two boxes share interior points.
    pub fn overlaps(&self, o: &PixelBox) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    /// Whether `o` lies inside this box (to a tolerance of half a pixel).
    pub fn contains_box(&self, o: &PixelBox) -> bool {
        o.x0 >= self.x0 - 0.5
            && o.x1 <= self.x1 + 0.5
            && o.y0 >= self.y0 - 0.5
            && o.y1 <= self.y1 + 0.5
    }

    /// The box grown by `d` pixels on every side (shrunk for a negative `d`).
    pub fn grow(&self, d: f64) -> PixelBox {
        PixelBox::new(self.x0 - d, self.y0 - d, self.x1 + d, self.y1 + d)
    }

    /// Whether the segment from `a` to `b` has a point inside the box (Liang-Barsky).
    pub fn meets_segment(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        clip_segment(a, b, self).is_some()
    }
}

/// What a drawn segment is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SegmentKind {
    /// A piece of a data curve.
    Curve,
    /// A reference line.
    Reference,
    /// A leader line from a marker to its label.
    Leader,
}

/// A straight piece of a drawn line, in canvas pixels.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Segment {
    /// One end.
    pub a: (f64, f64),
    /// The other end.
    pub b: (f64, f64),
    /// What it is.
    pub kind: SegmentKind,
}

/// The geometry of a rendered figure (see the module docs).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Geometry {
    /// The canvas size `(width, height)`.
    pub size: (f64, f64),
    /// Every text.
    pub texts: Vec<super::TextBox>,
    /// The plotting area of each plot.
    pub frames: Vec<PixelBox>,
    /// The drawn segments, each inside a frame.
    pub segments: Vec<Segment>,
    /// The boxes of the markers and clip marks inside the frames.
    pub markers: Vec<PixelBox>,
    /// The legend boxes.
    pub legends: Vec<PixelBox>,
}

impl Geometry {
    /// Every collision, as a sentence naming the text and what it meets; empty when the figure
    /// is clean: no text over another, every text inside the canvas and either inside one frame
    /// or outside all of them, no text crossed by a curve, a reference or leader line or covered
    /// by a marker, no legend box over a curve or a marker.
    pub fn collisions(&self) -> Vec<String> {
        let mut found = Vec::new();
        let (w, h) = self.size;
        let canvas = PixelBox::new(0.0, 0.0, w, h);
        for (i, t) in self.texts.iter().enumerate() {
            let tb = PixelBox::new(t.x0, t.y0, t.x1, t.y1);
            if !canvas.contains_box(&tb) {
                found.push(format!("`{}` leaves the {w}x{h} canvas", t.text));
            }
            for u in &self.texts[i + 1..] {
                if t.overlaps(u) {
                    found.push(format!("`{}` overlaps `{}`", t.text, u.text));
                }
            }
            for f in &self.frames {
                if tb.overlaps(f) && !f.contains_box(&tb) {
                    found.push(format!("`{}` straddles the edge of a frame", t.text));
                }
            }
            let core = tb.grow(-1.0);
            if let Some(s) = self.segments.iter().find(|s| core.meets_segment(s.a, s.b)) {
                found.push(format!(
                    "`{}` is crossed by a {:?} line from ({:.1}, {:.1}) to ({:.1}, {:.1})",
                    t.text, s.kind, s.a.0, s.a.1, s.b.0, s.b.1
                ));
            }
            if let Some(m) = self.markers.iter().find(|m| m.overlaps(&core)) {
                found.push(format!(
                    "`{}` is covered by a marker at ({:.1}, {:.1})",
                    t.text,
                    (m.x0 + m.x1) / 2.0,
                    (m.y0 + m.y1) / 2.0
                ));
            }
        }
        for lg in &self.legends {
            let core = lg.grow(-1.0);
            if self
                .segments
                .iter()
                .any(|s| s.kind == SegmentKind::Curve && core.meets_segment(s.a, s.b))
            {
                found.push("a legend box lies over a curve".to_string());
            }
            if self.markers.iter().any(|m| m.overlaps(&core)) {
                found.push("a legend box lies over a marker".to_string());
            }
        }
        found
    }
}

/// The part of the segment `a`-`b` inside `r` (Liang-Barsky), or `None` when they do not meet.
pub fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    r: &PixelBox,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}
