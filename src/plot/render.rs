//! The pixel frame of a plot and the SVG drawing of its series: lines, scatter markers, clip
//! marks at the frame, and the small SVG helpers (split from `plot/mod.rs`).

use super::*;

/// The pixel geometry of a plot.
pub(super) struct Frame<'a> {
    pub(super) left: f64,
    pub(super) right: f64,
    pub(super) top: f64,
    pub(super) bottom: f64,
    pub(super) xaxis: &'a Axis,
    pub(super) yaxis: &'a Axis,
    pub(super) x: Resolved,
    pub(super) y: Resolved,
}

/// Resolves both axes of a plot from its drawable data, bands and reference lines.
pub(super) fn resolve_axes(plot: &Plot) -> (Resolved, Resolved) {
    let xs = plot
        .series
        .iter()
        .flat_map(|s| s.points())
        .filter(|&(x, y)| plot.x.accepts(x) && plot.y.accepts(y))
        .map(|(x, _)| x)
        .chain(
            plot.bands
                .iter()
                .flat_map(|b| [b.lo, b.hi])
                .filter(|&v| plot.x.accepts(v)),
        )
        .chain(
            plot.lines
                .iter()
                .filter(|l| l.orientation == Orientation::Vertical)
                .map(|l| l.value)
                .filter(|&v| plot.x.accepts(v)),
        );
    let ys = plot
        .series
        .iter()
        .flat_map(|s| s.points())
        .filter(|&(x, y)| plot.x.accepts(x) && plot.y.accepts(y))
        .map(|(_, y)| y)
        .chain(
            plot.lines
                .iter()
                .filter(|l| l.orientation == Orientation::Horizontal)
                .map(|l| l.value)
                .filter(|&v| plot.y.accepts(v)),
        );
    // An abscissa that is an independent variable (it increases along every line: a time
    // history, a sweep) fits its data exactly; markers need room, and a parametric curve (a
    // Nyquist diagram) is a shape, so those abscissae may widen to whole steps like an ordinate.
    let independent = plot.series.iter().all(|s| {
        s.kind == SeriesKind::Line
            && s.xs
                .windows(2)
                .all(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Less))
    });
    (
        resolve(&plot.x, xs, false, !independent),
        resolve(&plot.y, ys, true, true),
    )
}

impl<'a> Frame<'a> {
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
        plot: &'a Plot,
        x: Resolved,
        y: Resolved,
        left: f64,
        right: f64,
        top: f64,
        bottom: f64,
    ) -> Self {
        // Keep a drawable area even on a tiny canvas.
        let right = right.max(left + 20.0);
        let bottom = bottom.max(top + 20.0);
        Frame {
            left,
            right,
            top,
            bottom,
            xaxis: &plot.x,
            yaxis: &plot.y,
            x,
            y,
        }
    }

    /// Pixel column of an x value, or `None` if it cannot be drawn.
    pub(super) fn px(&self, v: f64) -> Option<f64> {
        if !self.xaxis.accepts(v) {
            return None;
        }
        let (a, b) = (self.xaxis.t(self.x.lo), self.xaxis.t(self.x.hi));
        Some(self.left + (self.xaxis.t(v) - a) / (b - a) * (self.right - self.left))
    }

    /// Pixel column of an x value clamped to the plotting area (for bands).
    pub(super) fn px_clamped(&self, v: f64) -> Option<f64> {
        let v = if self.xaxis.scale == Scale::Log10 && v <= 0.0 {
            self.x.lo
        } else {
            v
        };
        self.px(v).map(|x| x.clamp(self.left, self.right))
    }

    /// Pixel row of a y value, or `None` if it cannot be drawn.
    pub(super) fn py(&self, v: f64) -> Option<f64> {
        if !self.yaxis.accepts(v) {
            return None;
        }
        let (a, b) = (self.yaxis.t(self.y.lo), self.yaxis.t(self.y.hi));
        let f = (self.yaxis.t(v) - a) / (b - a);
        Some(if self.yaxis.reversed {
            self.top + f * (self.bottom - self.top)
        } else {
            self.bottom - f * (self.bottom - self.top)
        })
    }
}

/// Where a line series leaves the frame through its top (`true`) or bottom (`false`): one mark a
/// run of points beyond it, at the pixel column of the run's farthest point, when that column is
/// inside the frame.
pub(super) fn clip_marks(frame: &Frame, s: &Series) -> Vec<(f64, bool)> {
    let mut marks = Vec::new();
    if s.kind != SeriesKind::Line {
        return marks;
    }
    // The current run: its side and its farthest point (column, excess in pixels).
    let mut run: Option<(bool, f64, f64)> = None;
    let mut flush = |run: &mut Option<(bool, f64, f64)>| {
        if let Some((up, x, _)) = run.take() {
            if (frame.left..=frame.right).contains(&x) {
                marks.push((x, up));
            }
        }
    };
    for (x, y) in s.points() {
        let (Some(px), Some(py)) = (frame.px(x), frame.py(y)) else {
            flush(&mut run);
            continue;
        };
        let side = if py < frame.top - 0.5 {
            Some((true, frame.top - py))
        } else if py > frame.bottom + 0.5 {
            Some((false, py - frame.bottom))
        } else {
            None
        };
        match (side, &mut run) {
            (Some((up, excess)), Some((run_up, rx, rexcess))) if up == *run_up => {
                if excess > *rexcess {
                    *rx = px;
                    *rexcess = excess;
                }
            }
            (Some((up, excess)), _) => {
                flush(&mut run);
                run = Some((up, px, excess));
            }
            (None, _) => flush(&mut run),
        }
    }
    flush(&mut run);
    marks
}

/// Writes a line series as one polyline per unbroken run of drawable points.
pub(super) fn render_line(out: &mut String, frame: &Frame, s: &Series, colour: &str, dash: Dash) {
    let mut run: Vec<(f64, f64)> = Vec::new();
    let flush = |out: &mut String, run: &mut Vec<(f64, f64)>| {
        if run.len() >= 2 {
            let mut pts = String::new();
            for (k, (x, y)) in run.iter().enumerate() {
                if k > 0 {
                    pts.push(' ');
                }
                let _ = write!(pts, "{},{}", num(*x), num(*y));
            }
            let _ = writeln!(
                out,
                "<polyline points=\"{pts}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{}\" stroke-linejoin=\"round\"{}/>",
                num(s.width),
                dash_attr(dash)
            );
        }
        run.clear();
    };
    for (x, y) in s.points() {
        match (frame.px(x), frame.py(y)) {
            // Pixel coordinates are limited so that far-away points stay finite after rounding.
            (Some(px), Some(py)) => run.push((px.clamp(-1e6, 1e6), py.clamp(-1e6, 1e6))),
            _ => flush(out, &mut run),
        }
    }
    flush(out, &mut run);
}

/// Writes a scatter series: one marker per drawable point (labels are laid out with the texts).
pub(super) fn render_scatter(
    out: &mut String,
    frame: &Frame,
    s: &Series,
    colour: &str,
    marker: Marker,
) {
    for (x, y) in s.points() {
        let (Some(px), Some(py)) = (frame.px(x), frame.py(y)) else {
            continue;
        };
        marker_svg(
            out,
            marker,
            px.clamp(-1e6, 1e6),
            py.clamp(-1e6, 1e6),
            colour,
        );
    }
}

/// Writes one marker centred at `(x, y)`.
pub(super) fn marker_svg(out: &mut String, marker: Marker, x: f64, y: f64, colour: &str) {
    let r = 4.5;
    let _ = match marker {
        Marker::Circle => writeln!(
            out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{colour}\" stroke=\"black\" stroke-width=\"0.6\"/>",
            num(x),
            num(y),
            num(r)
        ),
        Marker::Square => writeln!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{colour}\" stroke=\"black\" stroke-width=\"0.6\"/>",
            num(x - r),
            num(y - r),
            num(2.0 * r),
            num(2.0 * r)
        ),
        Marker::Triangle => writeln!(
            out,
            "<path d=\"M{} {} L{} {} L{} {} Z\" fill=\"{colour}\" stroke=\"black\" stroke-width=\"0.6\"/>",
            num(x),
            num(y - 1.2 * r),
            num(x + 1.1 * r),
            num(y + 0.8 * r),
            num(x - 1.1 * r),
            num(y + 0.8 * r)
        ),
        Marker::Diamond => writeln!(
            out,
            "<path d=\"M{} {} L{} {} L{} {} L{} {} Z\" fill=\"{colour}\" stroke=\"black\" stroke-width=\"0.6\"/>",
            num(x),
            num(y - 1.3 * r),
            num(x + r),
            num(y),
            num(x),
            num(y + 1.3 * r),
            num(x - r),
            num(y)
        ),
        Marker::Cross => writeln!(
            out,
            "<path d=\"M{} {} L{} {} M{} {} L{} {}\" stroke=\"{colour}\" stroke-width=\"2.4\"/>",
            num(x - 1.3 * r),
            num(y - 1.3 * r),
            num(x + 1.3 * r),
            num(y + 1.3 * r),
            num(x - 1.3 * r),
            num(y + 1.3 * r),
            num(x + 1.3 * r),
            num(y - 1.3 * r)
        ),
    };
}

/// The `stroke-dasharray` attribute (with a leading space) or nothing.
pub(super) fn dash_attr(dash: Dash) -> String {
    dash.dasharray()
        .map(|d| format!(" stroke-dasharray=\"{d}\""))
        .unwrap_or_default()
}

/// Writes the SVG header.
pub(super) fn svg_open(out: &mut String, width: f64, height: f64) {
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">",
        w = num(width),
        h = num(height)
    );
}

/// Formats a pixel coordinate with at most two decimals, without trailing zeros.
pub(super) fn num(v: f64) -> String {
    let v = if v.is_finite() { v } else { 0.0 };
    let text = format!("{:.2}", v);
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}
