//! SVG line plots (Bode plots, spectra, time histories, Ragone charts) with axes, units and legends.
//!
//! A small, dependency-free plotting layer. It is a leaf: it knows nothing of polynomials, networks
//! or simulations, only of numbers to draw. Every function is pure and returns the SVG document as a
//! `String`; writing it to a file is the CLI's job.
//!
//! # Model
//! - A [`Plot`] has a title, an x and a y [`Axis`], any number of [`Series`] (lines or scatter
//!   markers, optionally with point labels), shaded x-bands ([`Band`], e.g. the sea-state band
//!   0.18-1.25 rad/s of the report's appendix A.3) and horizontal or vertical reference lines.
//! - An axis is linear or base-10 logarithmic ([`Scale`]). Its range is taken from the data unless
//!   given with [`Axis::range`].
//! - A [`Figure`] stacks plots vertically with a shared width (magnitude over phase for a Bode plot).
//!
//! # Mapping
//! A data value `v` on an axis with range `[lo, hi]` maps to the pixel fraction
//! `f = (t(v) - t(lo)) / (t(hi) - t(lo))`, where `t` is the identity on a linear axis and `log10`
//! on a logarithmic one. Points that cannot be drawn (a non-finite coordinate, or a coordinate
//! `<= 0` on a logarithmic axis) are skipped: a line is broken there, a marker is not drawn.
//!
//! # Ticks
//! Linear axes use the "nice numbers" rule: the step is 1, 2 or 5 times a power of ten giving 4 to
//! 10 ticks. An ordinate (and the abscissa of markers or of a parametric curve) is widened to whole
//! steps only when that adds at most 8% of the span, else it stays at the data; an abscissa that
//! increases along every line (a time history, a sweep) always ends at its data (a 58 s history
//! ends at 58 s, not 60 s).
//! Logarithmic axes work on exponents clamped to `10^-307 .. 10^307`, so that any input (`1e308`,
//! `1e-300`) costs a bounded number of ticks; each end moves out to the next 1, 2 or 5 times a
//! power of ten (to a whole decade when that adds at most 10%). Decades are labelled, 2 and 5 too
//! on axes of at most two decades. One notation per axis: plain decimals when every label lies in
//! `1e-3 ..= 1e4`, else every label in `1e6`-style exponent form.
//!
//! # Layout
//! Text is measured ([`text_width`], DejaVu Sans advance widths) and the margins grow to hold it:
//! the left margin holds the widest y tick label and the axis title, the right one half of the last
//! x tick label, the top one the title (wrapped to the canvas width). Tick labels that would touch
//! their neighbour are left out. Band, reference-line and point labels take the first of a few
//! candidate positions that is free of other text (and of markers, for point labels). The legend
//! takes the preferred corner if neither data nor text is under it, else the first free corner,
//! else it goes outside the axes on the right. [`Plot::text_boxes`] returns the box of every text,
//! so that a test can check that none overlap and none leave the canvas. The plots of a
//! [`Figure`] share their left and right margins, so that their axes line up.
//!
//! # References
//! - P. S. Heckbert, "Nice numbers for graph labels", in *Graphics Gems*, Academic Press, 1990.
//! - W3C, *Scalable Vector Graphics (SVG) 1.1*, 2011 (the elements used: `svg`, `g`, `rect`,
//!   `line`, `polyline`, `circle`, `path`, `text`, `clipPath`).

mod layout;
mod render;
mod ticks;

pub use layout::*;
use render::*;
use std::fmt::Write as _;
use ticks::{resolve, Resolved};

/// The colours given to series in order (a colour-blind-aware ten-colour palette).
const PALETTE: [&str; 10] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Default size of one plot in pixels.
const DEFAULT_WIDTH: f64 = 720.0;
const DEFAULT_HEIGHT: f64 = 420.0;

/// How values map onto an axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Uniform spacing of values.
    Linear,
    /// Uniform spacing of `log10` of values; only positive values are drawn.
    Log10,
}

/// One axis: a quantity, its unit, its scale and an optional fixed range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The quantity shown, e.g. "frequency".
    pub label: String,
    /// Its unit, e.g. "rad/s"; empty for a dimensionless quantity.
    pub unit: String,
    /// Linear or logarithmic.
    pub scale: Scale,
    /// A fixed range `(lo, hi)`; `None` takes it from the data.
    pub range: Option<(f64, f64)>,
    /// A tick step for a linear axis (45 for a phase in degrees): the ticks fall on its
    /// multiples (or on those of 2, 4, 8, ... times it when that keeps at most ten ticks), and
    /// a range taken from the data grows to them.
    pub step: Option<f64>,
    /// Values grow downwards (a vertical axis of depth); used for the y axis.
    pub reversed: bool,
}

impl Axis {
    /// A linear axis.
    pub fn linear(label: &str, unit: &str) -> Self {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Linear,
            range: None,
            step: None,
            reversed: false,
        }
    }

    /// A base-10 logarithmic axis.
    pub fn log(label: &str, unit: &str) -> Self {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Log10,
            range: None,
            step: None,
            reversed: false,
        }
    }

    /// Fixes the range instead of taking it from the data (it is still widened to nice ticks on a
    /// linear axis only if it is not given, so a given range is used as is).
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo.min(hi), lo.max(hi)));
        self
    }

    /// Draws larger values lower down (for a y axis: depth below the surface).
    pub fn reversed(mut self) -> Self {
        self.reversed = true;
        self
    }

    /// Puts the ticks of a linear axis on multiples of `step` (see [`Axis::step`]).
    pub fn step(mut self, step: f64) -> Self {
        self.step = (step.is_finite() && step > 0.0).then_some(step);
        self
    }

    /// The axis title, "label (unit)", "label (dimensionless)" for the unit `1`, or just
    /// "label" without a unit.
    pub fn title(&self) -> String {
        match self.unit.as_str() {
            "" => self.label.clone(),
            "1" => format!("{} (dimensionless)", self.label),
            u => format!("{} ({u})", self.label),
        }
    }

    /// Whether a value can be drawn on this axis.
    fn accepts(&self, v: f64) -> bool {
        v.is_finite() && (self.scale == Scale::Linear || v > 0.0)
    }

    /// The transform `t` of the module docs.
    fn t(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => v,
            Scale::Log10 => v.log10(),
        }
    }
}

/// The dash pattern of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// A continuous line.
    Solid,
    /// Long dashes.
    Dashed,
    /// Dots.
    Dotted,
    /// Alternating dashes and dots.
    DashDot,
}

impl Dash {
    /// The dash pattern used for the `index`-th series by default.
    fn nth(index: usize) -> Self {
        [Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted][index % 4]
    }

    /// The SVG `stroke-dasharray` value, if any.
    fn dasharray(self) -> Option<&'static str> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some("8 4"),
            Dash::Dotted => Some("2 3"),
            Dash::DashDot => Some("8 3 2 3"),
        }
    }
}

/// The shape of a scatter marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled circle.
    Circle,
    /// A filled square.
    Square,
    /// A filled upward triangle.
    Triangle,
    /// A diamond.
    Diamond,
    /// A cross (two strokes), e.g. for a requirement point.
    Cross,
}

impl Marker {
    /// The marker used for the `index`-th scatter series by default.
    fn nth(index: usize) -> Self {
        [
            Marker::Circle,
            Marker::Square,
            Marker::Triangle,
            Marker::Diamond,
            Marker::Cross,
        ][index % 5]
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    /// A polyline through the points.
    Line,
    /// A marker at each point.
    Scatter,
}

/// One data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend entry; an empty name is left out of the legend.
    pub name: String,
    /// Abscissae.
    pub xs: Vec<f64>,
    /// Ordinates (the shorter of `xs` and `ys` sets the number of points).
    pub ys: Vec<f64>,
    /// Line or markers.
    pub kind: SeriesKind,
    /// A dash pattern; `None` picks one from the series' position.
    pub dash: Option<Dash>,
    /// A marker shape; `None` picks one from the series' position.
    pub marker: Option<Marker>,
    /// A CSS colour; `None` picks one from the palette.
    pub colour: Option<String>,
    /// Text drawn next to each point (scatter), e.g. technology names on a Ragone chart.
    pub labels: Vec<String>,
    /// Line width in pixels.
    pub width: f64,
}

impl Series {
    /// A line through the points `(xs[i], ys[i])`.
    pub fn line(name: &str, xs: Vec<f64>, ys: Vec<f64>) -> Self {
        Series {
            name: name.to_string(),
            xs,
            ys,
            kind: SeriesKind::Line,
            dash: None,
            marker: None,
            colour: None,
            labels: Vec::new(),
            width: 1.8,
        }
    }

    /// Markers at the points `(xs[i], ys[i])`.
    pub fn scatter(name: &str, xs: Vec<f64>, ys: Vec<f64>) -> Self {
        Series {
            kind: SeriesKind::Scatter,
            ..Series::line(name, xs, ys)
        }
    }

    /// Labels each point (drawn to the upper right of it).
    pub fn labels<S: AsRef<str>>(mut self, labels: &[S]) -> Self {
        self.labels = labels.iter().map(|s| s.as_ref().to_string()).collect();
        self
    }

    /// Sets the dash pattern.
    pub fn dash(mut self, dash: Dash) -> Self {
        self.dash = Some(dash);
        self
    }

    /// Sets the marker shape.
    pub fn marker(mut self, marker: Marker) -> Self {
        self.marker = Some(marker);
        self
    }

    /// Sets the colour (any CSS colour, e.g. `"#d62728"` or `"black"`).
    pub fn colour(mut self, colour: &str) -> Self {
        self.colour = Some(colour.to_string());
        self
    }

    /// Sets the line width in pixels.
    pub fn width(mut self, width: f64) -> Self {
        self.width = width;
        self
    }

    /// The points, truncated to the shorter coordinate vector.
    fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.xs.iter().copied().zip(self.ys.iter().copied())
    }
}

/// A shaded interval of the x axis with a label.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Lower end (x units).
    pub lo: f64,
    /// Upper end (x units).
    pub hi: f64,
    /// Text drawn at the top of the band.
    pub label: String,
}

/// Orientation of a reference line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    /// A line at constant y.
    Horizontal,
    /// A line at constant x.
    Vertical,
}

/// A thin reference line across the plot (a limit, a requirement).
#[derive(Debug, Clone, PartialEq)]
pub struct RefLine {
    /// Horizontal (constant y) or vertical (constant x).
    pub orientation: Orientation,
    /// Its coordinate.
    pub value: f64,
    /// Text drawn along it.
    pub label: String,
}

/// Where the legend should go: the preferred place inside the plotting area (the layout takes
/// another corner when this one covers data or text, and goes outside the axes when every corner
/// does), outside to the right, or nowhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    /// Upper right corner.
    TopRight,
    /// Upper left corner.
    TopLeft,
    /// Lower right corner.
    BottomRight,
    /// Lower left corner.
    BottomLeft,
    /// Centred at the top.
    TopCenter,
    /// Centred at the bottom.
    BottomCenter,
    /// To the right of the plotting area.
    Outside,
    /// No legend.
    Hidden,
}

/// One plot: axes, series, bands, reference lines and a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The title drawn above the plotting area.
    pub title: String,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The data.
    pub series: Vec<Series>,
    /// Shaded x-bands.
    pub bands: Vec<Band>,
    /// Reference lines.
    pub lines: Vec<RefLine>,
    /// Legend placement.
    pub legend: LegendPosition,
    /// Width in pixels.
    pub width: f64,
    /// Height in pixels.
    pub height: f64,
    /// Whether the x tick labels and the x axis title are drawn (not on the upper panels of a
    /// figure whose panels share their time axis, see [`Figure::shared_x`]).
    pub x_labels: bool,
}

impl Plot {
    /// An empty plot with linear axes.
    pub fn new(title: &str) -> Self {
        Plot {
            title: title.to_string(),
            x: Axis::linear("x", ""),
            y: Axis::linear("y", ""),
            series: Vec::new(),
            bands: Vec::new(),
            lines: Vec::new(),
            legend: LegendPosition::TopRight,
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
            x_labels: true,
        }
    }

    /// Sets the x axis.
    pub fn x_axis(mut self, axis: Axis) -> Self {
        self.x = axis;
        self
    }

    /// Sets the y axis.
    pub fn y_axis(mut self, axis: Axis) -> Self {
        self.y = axis;
        self
    }

    /// Adds a series.
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds a shaded x-band `[lo, hi]` with a label.
    pub fn band(mut self, lo: f64, hi: f64, label: &str) -> Self {
        self.bands.push(Band {
            lo: lo.min(hi),
            hi: lo.max(hi),
            label: label.to_string(),
        });
        self
    }

    /// Adds a horizontal reference line at `y`.
    pub fn hline(mut self, y: f64, label: &str) -> Self {
        self.lines.push(RefLine {
            orientation: Orientation::Horizontal,
            value: y,
            label: label.to_string(),
        });
        self
    }

    /// Adds a vertical reference line at `x`.
    pub fn vline(mut self, x: f64, label: &str) -> Self {
        self.lines.push(RefLine {
            orientation: Orientation::Vertical,
            value: x,
            label: label.to_string(),
        });
        self
    }

    /// Places the legend.
    pub fn legend(mut self, position: LegendPosition) -> Self {
        self.legend = position;
        self
    }

    /// Sets the size in pixels.
    pub fn size(mut self, width: f64, height: f64) -> Self {
        self.width = width.max(160.0);
        self.height = height.max(120.0);
        self
    }

    /// Renders the plot as a standalone SVG document.
    pub fn to_svg(&self) -> String {
        self.render_document().0
    }

    /// The text boxes of the rendered plot, in canvas pixels (see [`TextBox`]).
    pub fn text_boxes(&self) -> Vec<TextBox> {
        self.render_document().1
    }

    /// Renders the plot and returns the SVG document with its text boxes.
    pub fn render_document(&self) -> (String, Vec<TextBox>) {
        Figure::stack(vec![self.clone()]).render_document()
    }

    /// The plot's series as CSV (see [`Figure::to_csv`]).
    pub fn to_csv(&self) -> String {
        Figure::stack(vec![self.clone()]).to_csv()
    }

    /// The margins this plot needs on its own: `(left, right)` in pixels.
    fn natural_margins(&self) -> (f64, f64) {
        let l = self.layout(0.0, 0.0, false);
        let l = if l.legend_fits {
            l
        } else {
            self.layout(0.0, 0.0, true)
        };
        (l.frame.left, self.width - l.frame.right)
    }

    /// Lays the plot out with at least the given margins; the legend goes outside when no corner
    /// of the plotting area is free of data.
    fn laid_out(&self, min_left: f64, min_right: f64) -> Layout<'_> {
        let inside = self.layout(min_left, min_right, false);
        if inside.legend_fits {
            inside
        } else {
            self.layout(min_left, min_right, true)
        }
    }

    /// One layout pass (see the module docs, "Layout").
    fn layout(&self, min_left: f64, min_right: f64, legend_outside: bool) -> Layout<'_> {
        let (xr, yr) = resolve_axes(self);
        let (w, h) = (self.width, self.height);
        let mut texts: Vec<Text> = Vec::new();
        // Title, wrapped to the canvas width.
        // Backticks (Markdown code spans in a caption) are not shown.
        let title_lines = wrap(&self.title.replace('`', ""), TITLE_SIZE, true, w - 16.0);
        for (k, line) in title_lines.iter().enumerate() {
            texts.push(Text::new(
                w / 2.0,
                20.0 + 19.0 * k as f64,
                Anchor::Middle,
                TITLE_SIZE,
                line,
                TextRole::Title,
            ));
            texts.last_mut().expect("just pushed").bold = true;
        }
        let top = if title_lines.is_empty() {
            16.0
        } else {
            22.0 + 19.0 * title_lines.len() as f64
        };
        // The legend's size, when it has entries.
        let entries: Vec<usize> = (0..self.series.len())
            .filter(|&k| !self.series[k].name.is_empty())
            .collect();
        // A single curve needs no legend: the title or the axis names it.
        let show_legend = entries.len() >= 2 && self.legend != LegendPosition::Hidden;
        let legend_w = 46.0
            + entries
                .iter()
                .map(|&k| text_width(&self.series[k].name, LABEL_SIZE, false))
                .fold(0.0, f64::max);
        let legend_h = 8.0 + 17.0 * entries.len() as f64;
        let outside = show_legend && (legend_outside || self.legend == LegendPosition::Outside);
        // Margins from the measured tick labels.
        let wy = yr
            .ticks
            .iter()
            .filter_map(|t| t.label.as_ref())
            .map(|s| text_width(s, TICK_SIZE, false))
            .fold(0.0, f64::max);
        let left = (34.0 + wy).max(min_left).max(40.0);
        let last_half = xr
            .ticks
            .iter()
            .filter_map(|t| t.label.as_ref())
            .next_back()
            .map(|s| text_width(s, TICK_SIZE, false) / 2.0)
            .unwrap_or(0.0);
        let mut right_margin = (last_half + 6.0).max(16.0);
        if outside {
            right_margin += legend_w + 14.0;
        }
        let right_margin = right_margin.max(min_right);
        let bottom = if self.x_labels { h - 52.0 } else { h - 8.0 };
        let frame = Frame::new(self, xr, yr, left, w - right_margin, top, bottom);
        let (l, t, r, b) = (frame.left, frame.top, frame.right, frame.bottom);
        // Tick labels, thinned so that neighbours keep a gap.
        let mut last_x = f64::NEG_INFINITY;
        for tick in frame.x.ticks.iter().filter(|_| self.x_labels) {
            let (Some(label), Some(x)) = (&tick.label, frame.px(tick.value)) else {
                continue;
            };
            let text = Text::new(
                x,
                b + 19.0,
                Anchor::Middle,
                TICK_SIZE,
                label,
                TextRole::TickLabel,
            );
            let bx = text.bbox();
            if bx.x0 < last_x + 6.0 || bx.x0 < 0.0 || bx.x1 > w {
                continue;
            }
            last_x = bx.x1;
            texts.push(text);
        }
        let mut y_labels: Vec<Rect> = Vec::new();
        for tick in &frame.y.ticks {
            let (Some(label), Some(y)) = (&tick.label, frame.py(tick.value)) else {
                continue;
            };
            let text = Text::new(
                l - 9.0,
                y + 4.0,
                Anchor::End,
                TICK_SIZE,
                label,
                TextRole::TickLabel,
            );
            // Neighbours keep a gap of 2 pixels (in either order: an axis may be reversed).
            let bx = text.bbox().rect();
            if y_labels.iter().any(|p| p.overlaps(&bx.grow(1.0))) || bx.y0 < 0.0 {
                continue;
            }
            y_labels.push(bx);
            texts.push(text);
        }
        // Axis titles.
        if self.x_labels {
            texts.push(Text::new(
                (l + r) / 2.0,
                b + 40.0,
                Anchor::Middle,
                AXIS_SIZE,
                &self.x.title(),
                TextRole::AxisTitle,
            ));
        }
        let mut yt = Text::new(
            18.0,
            (t + b) / 2.0,
            Anchor::Middle,
            AXIS_SIZE,
            &self.y.title(),
            TextRole::AxisTitle,
        );
        yt.rotate = true;
        texts.push(yt);
        // Obstacles: the drawn data, in pixels.
        let (points, markers) = data_pixels(self, &frame);
        let area = Rect::new(l, t, r, b);
        let canvas = Rect::new(0.0, 0.0, w, h);
        // Band labels, then reference-line labels, then point labels: each at the first of its
        // candidate positions that is free (band and line labels also clear of the curves).
        let mut placed: Vec<Rect> = texts.iter().map(|x| x.bbox().rect()).collect();
        for band in &self.bands {
            if band.label.is_empty() {
                continue;
            }
            let (Some(x0), Some(x1)) = (frame.px_clamped(band.lo), frame.px_clamped(band.hi))
            else {
                continue;
            };
            if x1 - x0 <= 0.0 {
                continue;
            }
            let cx = (x0 + x1) / 2.0;
            // Inside the band first (centred, then at its edges, bottom before top), then
            // beside it.
            let candidates = [
                (cx, b - 7.0, Anchor::Middle),
                (cx, t + 14.0, Anchor::Middle),
                (x0 + 4.0, b - 7.0, Anchor::Start),
                (x0 + 4.0, t + 14.0, Anchor::Start),
                (x1 - 4.0, b - 7.0, Anchor::End),
                (x1 - 4.0, t + 14.0, Anchor::End),
                (x1 + 4.0, b - 7.0, Anchor::Start),
                (x0 - 4.0, b - 7.0, Anchor::End),
            ];
            let text = place(
                &candidates,
                &band.label,
                BAND_SIZE,
                TextRole::BandLabel,
                &area,
                &placed,
                &[],
                &points,
            );
            placed.push(text.bbox().rect());
            texts.push(text.colour("#2a5d8f"));
        }
        for line in &self.lines {
            if line.label.is_empty() {
                continue;
            }
            let candidates: Vec<(f64, f64, Anchor)> = match line.orientation {
                Orientation::Horizontal => {
                    let Some(y) = frame.py(line.value).filter(|y| (t..=b).contains(y)) else {
                        continue;
                    };
                    vec![
                        (r - 4.0, y - 4.0, Anchor::End),
                        (l + 4.0, y - 4.0, Anchor::Start),
                        (r - 4.0, y + 13.0, Anchor::End),
                        (l + 4.0, y + 13.0, Anchor::Start),
                        ((l + r) / 2.0, y - 4.0, Anchor::Middle),
                    ]
                }
                Orientation::Vertical => {
                    let Some(x) = frame.px(line.value).filter(|x| (l..=r).contains(x)) else {
                        continue;
                    };
                    vec![
                        (x + 4.0, b - 6.0, Anchor::Start),
                        (x + 4.0, t + 14.0, Anchor::Start),
                        (x - 4.0, b - 6.0, Anchor::End),
                        (x - 4.0, t + 14.0, Anchor::End),
                        (x + 4.0, (t + b) / 2.0, Anchor::Start),
                    ]
                }
            };
            let text = place(
                &candidates,
                &line.label,
                BAND_SIZE,
                TextRole::LineLabel,
                &area,
                &placed,
                &[],
                &points,
            );
            placed.push(text.bbox().rect());
            texts.push(text.colour("#444"));
        }
        for (k, s) in self.series.iter().enumerate() {
            if s.kind != SeriesKind::Scatter {
                continue;
            }
            for (i, (x, y)) in s.points().enumerate() {
                let Some(label) = s.labels.get(i).filter(|l| !l.is_empty()) else {
                    continue;
                };
                let (Some(px), Some(py)) = (frame.px(x), frame.py(y)) else {
                    continue;
                };
                if !area.contains(px, py) {
                    continue;
                }
                let mut candidates = Vec::new();
                for dy in [-6.0, 14.0, -20.0, 28.0, -34.0, 42.0] {
                    candidates.push((px + 7.0, py + dy, Anchor::Start));
                    candidates.push((px - 7.0, py + dy, Anchor::End));
                }
                candidates.push((px, py - 9.0, Anchor::Middle));
                candidates.push((px, py + 18.0, Anchor::Middle));
                let others: Vec<Rect> = markers
                    .iter()
                    .filter(|m| !m.contains(px, py))
                    .copied()
                    .collect();
                let text = place(
                    &candidates,
                    label,
                    BAND_SIZE,
                    TextRole::PointLabel,
                    &canvas,
                    &placed,
                    &others,
                    &points,
                );
                let _ = k;
                placed.push(text.bbox().rect());
                texts.push(text);
            }
        }
        // The legend: the preferred corner first, then the others, where no data and no text is.
        let mut legend = None;
        let mut legend_fits = true;
        if show_legend {
            let inset = 8.0;
            let at = |p: LegendPosition| -> (f64, f64) {
                match p {
                    LegendPosition::TopLeft => (l + inset, t + inset),
                    LegendPosition::BottomRight => (r - legend_w - inset, b - legend_h - inset),
                    LegendPosition::BottomLeft => (l + inset, b - legend_h - inset),
                    LegendPosition::TopCenter => ((l + r - legend_w) / 2.0, t + inset),
                    LegendPosition::BottomCenter => {
                        ((l + r - legend_w) / 2.0, b - legend_h - inset)
                    }
                    _ => (r - legend_w - inset, t + inset),
                }
            };
            let origin = if outside {
                Some((r + 14.0, t))
            } else {
                let mut order = vec![self.legend];
                order.extend([
                    LegendPosition::TopRight,
                    LegendPosition::TopLeft,
                    LegendPosition::BottomRight,
                    LegendPosition::BottomLeft,
                    LegendPosition::TopCenter,
                    LegendPosition::BottomCenter,
                ]);
                order.into_iter().map(at).find(|&(x0, y0)| {
                    let rect = Rect::new(x0, y0, x0 + legend_w, y0 + legend_h);
                    let padded = rect.grow(3.0);
                    area.contains_rect(&rect)
                        && !points.iter().any(|&(x, y)| padded.contains(x, y))
                        && !markers.iter().any(|m| m.overlaps(&padded))
                        && !placed.iter().any(|p| p.overlaps(&padded))
                })
            };
            match origin {
                Some((x0, y0)) => {
                    for (row, &k) in entries.iter().enumerate() {
                        texts.push(Text::new(
                            x0 + 38.0,
                            y0 + 16.5 + 17.0 * row as f64,
                            Anchor::Start,
                            LABEL_SIZE,
                            &self.series[k].name,
                            TextRole::Legend,
                        ));
                    }
                    legend = Some(LegendBox {
                        x0,
                        y0,
                        w: legend_w,
                        h: legend_h,
                        entries,
                    });
                }
                None => legend_fits = false,
            }
        }
        Layout {
            frame,
            texts,
            legend,
            legend_fits,
        }
    }

    /// Writes the plot's elements, shifted down by `dy`, using `id` to make clip-path ids unique.
    fn render(
        &self,
        layout: &Layout,
        out: &mut String,
        boxes: &mut Vec<TextBox>,
        id: &str,
        dy: f64,
    ) {
        let frame = &layout.frame;
        let (l, t, r, b) = (frame.left, frame.top, frame.right, frame.bottom);
        let _ = writeln!(out, "<g transform=\"translate(0 {})\">", num(dy));
        let _ = writeln!(
            out,
            "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>",
            num(self.width),
            num(self.height)
        );
        let _ = writeln!(
            out,
            "<clipPath id=\"{id}-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
            num(l),
            num(t),
            num(r - l),
            num(b - t)
        );
        // Bands, under everything else.
        for band in &self.bands {
            let (Some(x0), Some(x1)) = (frame.px_clamped(band.lo), frame.px_clamped(band.hi))
            else {
                continue;
            };
            if x1 - x0 <= 0.0 {
                continue;
            }
            let _ = writeln!(
                out,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#4a90d9\" fill-opacity=\"0.13\"/>",
                num(x0),
                num(t),
                num(x1 - x0),
                num(b - t)
            );
        }
        // Grid and ticks: a grid line across the frame and a tick mark outside it, for the
        // x ticks below the frame and the y ticks left of it.
        let grid = |out: &mut String,
                    major: bool,
                    (x1, y1, x2, y2): (f64, f64, f64, f64),
                    mark: (f64, f64, f64, f64)| {
            let (colour, _) = tick_style(major);
            let _ = writeln!(
                out,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{colour}\" stroke-width=\"1\"/>\n<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\" stroke-width=\"1\"/>",
                num(x1),
                num(y1),
                num(x2),
                num(y2),
                num(mark.0),
                num(mark.1),
                num(mark.2),
                num(mark.3)
            );
        };
        for tick in &frame.x.ticks {
            if let Some(x) = frame
                .px(tick.value)
                .filter(|x| (l - 0.5..=r + 0.5).contains(x))
            {
                let len = tick_style(tick.major).1;
                grid(out, tick.major, (x, t, x, b), (x, b, x, b + len));
            }
        }
        for tick in &frame.y.ticks {
            if let Some(y) = frame
                .py(tick.value)
                .filter(|y| (t - 0.5..=b + 0.5).contains(y))
            {
                let len = tick_style(tick.major).1;
                grid(out, tick.major, (l, y, r, y), (l - len, y, l, y));
            }
        }
        // Reference lines.
        for line in &self.lines {
            let coords = match line.orientation {
                Orientation::Horizontal => frame.py(line.value).map(|y| (l, y, r, y)),
                Orientation::Vertical => frame.px(line.value).map(|x| (x, t, x, b)),
            };
            let Some((x1, y1, x2, y2)) = coords else {
                continue;
            };
            if !(t - 0.5..=b + 0.5).contains(&y1) || !(l - 0.5..=r + 0.5).contains(&x1) {
                continue;
            }
            let _ = writeln!(
                out,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#444\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"/>",
                num(x1),
                num(y1),
                num(x2),
                num(y2)
            );
        }
        // Series, clipped to the plotting area.
        let _ = writeln!(out, "<g clip-path=\"url(#{id}-area)\">");
        let styles = series_styles(self);
        for (s, (colour, style)) in self.series.iter().zip(&styles) {
            match style {
                Style::Line(dash) => render_line(out, frame, s, colour, *dash),
                Style::Marker(marker) => render_scatter(out, frame, s, colour, *marker),
            }
        }
        out.push_str("</g>\n");
        // A line beyond the top or bottom of the frame (a resonance higher than the range) is
        // clipped there and marked with a triangle pointing out of the frame.
        for (s, (colour, _)) in self.series.iter().zip(&styles) {
            for (x, up) in clip_marks(frame, s) {
                let (y0, y1) = if up {
                    (t + 1.0, t + 9.0)
                } else {
                    (b - 1.0, b - 9.0)
                };
                let _ = writeln!(
                    out,
                    "<path class=\"clip-mark\" d=\"M{} {} L{} {} L{} {} Z\" fill=\"{colour}\" stroke=\"black\" stroke-width=\"0.5\"/>",
                    num(x),
                    num(y0),
                    num(x + 5.0),
                    num(y1),
                    num(x - 5.0),
                    num(y1)
                );
            }
        }
        // Frame.
        let _ = writeln!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>",
            num(l),
            num(t),
            num(r - l),
            num(b - t)
        );
        if let Some(lg) = &layout.legend {
            let _ = writeln!(
                out,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.88\" stroke=\"#999\" stroke-width=\"0.8\"/>",
                num(lg.x0),
                num(lg.y0),
                num(lg.w),
                num(lg.h)
            );
            for (row, &k) in lg.entries.iter().enumerate() {
                let y = lg.y0 + 12.5 + 17.0 * row as f64;
                let (colour, style) = &styles[k];
                match style {
                    Style::Line(dash) => {
                        let _ = writeln!(
                            out,
                            "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{colour}\" stroke-width=\"{}\"{}/>",
                            num(lg.x0 + 6.0),
                            num(lg.x0 + 32.0),
                            num(self.series[k].width),
                            dash_attr(*dash),
                            y = num(y)
                        );
                    }
                    Style::Marker(marker) => marker_svg(out, *marker, lg.x0 + 19.0, y, colour),
                }
            }
        }
        // Every text last, so that nothing is drawn over it.
        for text in &layout.texts {
            text.write(out);
            let mut bx = text.bbox();
            bx.y0 += dy;
            bx.y1 += dy;
            boxes.push(bx);
        }
        out.push_str("</g>\n");
    }
}

/// Several plots stacked vertically (e.g. magnitude over phase).
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The plots, top to bottom.
    pub plots: Vec<Plot>,
}

impl Figure {
    /// Stacks the plots top to bottom; the figure is as wide as the widest.
    pub fn stack(plots: Vec<Plot>) -> Self {
        Figure { plots }
    }

    /// Stacks panels that share their x axis (a time axis): the x tick labels and the axis
    /// title are drawn once, under the bottom panel, and the upper panels lose the 44 pixels
    /// those took.
    pub fn shared_x(plots: Vec<Plot>) -> Self {
        let n = plots.len();
        let plots = plots
            .into_iter()
            .enumerate()
            .map(|(k, mut p)| {
                if k + 1 < n {
                    p.x_labels = false;
                    p.height = (p.height - 44.0).max(120.0);
                }
                p
            })
            .collect();
        Figure { plots }
    }

    /// Renders the figure as one SVG document.
    pub fn to_svg(&self) -> String {
        self.render_document().0
    }

    /// The text boxes of the rendered figure, in canvas pixels.
    pub fn text_boxes(&self) -> Vec<TextBox> {
        self.render_document().1
    }

    /// The canvas size in pixels.
    pub fn size(&self) -> (f64, f64) {
        let width = self
            .plots
            .iter()
            .map(|p| p.width)
            .fold(0.0, f64::max)
            .max(160.0);
        let height: f64 = self.plots.iter().map(|p| p.height).sum::<f64>().max(120.0);
        (width, height)
    }

    /// Renders the figure: the SVG document and the box of every text in it. The plots share
    /// their left and right margins (the largest any of them needs), so that their axes line up.
    pub fn render_document(&self) -> (String, Vec<TextBox>) {
        let (width, height) = self.size();
        let plots: Vec<Plot> = self
            .plots
            .iter()
            .map(|p| {
                let mut p = p.clone();
                p.width = width;
                p
            })
            .collect();
        let (mut left, mut right) = (0.0f64, 0.0f64);
        for p in &plots {
            let (l, r) = p.natural_margins();
            left = left.max(l);
            right = right.max(r);
        }
        let mut out = String::new();
        let mut boxes = Vec::new();
        svg_open(&mut out, width, height);
        let mut dy = 0.0;
        for (k, p) in plots.iter().enumerate() {
            let layout = p.laid_out(left, right);
            p.render(&layout, &mut out, &mut boxes, &format!("p{k}"), dy);
            dy += p.height;
        }
        out.push_str("</svg>\n");
        (out, boxes)
    }

    /// The series of every plot as CSV, floats at full precision (shortest round-trip form), an
    /// empty cell where a value is not finite or a series is shorter. When every series has the
    /// same abscissae the first column holds them and each series adds one column
    /// (`"magnitude Za (N m s/rad)"`); otherwise each series adds its own pair of columns. Column
    /// names carry the axis quantity, the series name and the unit.
    pub fn to_csv(&self) -> String {
        let mut columns: Vec<(String, &[f64])> = Vec::new();
        let all: Vec<(&Plot, &Series)> = self
            .plots
            .iter()
            .flat_map(|p| p.series.iter().map(move |s| (p, s)))
            .collect();
        let shared = all
            .first()
            .map(|(_, s0)| all.iter().all(|(_, s)| s.xs == s0.xs))
            .unwrap_or(false);
        let named = |axis: &Axis, s: &Series| -> String {
            let name = column_name(&axis.label, &s.name);
            let axis = Axis {
                label: name,
                ..axis.clone()
            };
            axis.title()
        };
        if shared {
            let (p, s) = all[0];
            columns.push((p.x.title(), &s.xs));
            for (p, s) in &all {
                let n = s.xs.len().min(s.ys.len());
                columns.push((named(&p.y, s), &s.ys[..n]));
            }
        } else {
            for (p, s) in &all {
                let n = s.xs.len().min(s.ys.len());
                columns.push((named(&p.x, s), &s.xs[..n]));
                columns.push((named(&p.y, s), &s.ys[..n]));
            }
        }
        csv_table(&columns)
    }
}

/// The name of a CSV column from an axis quantity and a series name, without a repeated word:
/// the quantity alone for an unnamed series or one named as the quantity ("pitch"), the series
/// name alone when it already holds the quantity's words ("energy drawn" on an axis "energy"),
/// else both ("magnitude Za").
fn column_name(quantity: &str, series: &str) -> String {
    let words = |t: &str| -> Vec<String> { t.split_whitespace().map(str::to_lowercase).collect() };
    let (q, n) = (words(quantity), words(series));
    if n.is_empty() || n.iter().all(|w| q.contains(w)) {
        quantity.to_string()
    } else if q.iter().all(|w| n.contains(w)) {
        series.to_string()
    } else {
        format!("{quantity} {series}")
    }
}

/// A CSV table of named columns (a header line, then one row a value): floats at full precision
/// (shortest round-trip form), an empty cell where a value is not finite or a column is shorter.
pub fn csv_table(columns: &[(String, &[f64])]) -> String {
    let mut out = String::new();
    let header: Vec<String> = columns.iter().map(|(h, _)| csv_field(h)).collect();
    out.push_str(&header.join(","));
    out.push('\n');
    let rows = columns.iter().map(|(_, c)| c.len()).max().unwrap_or(0);
    for i in 0..rows {
        let row: Vec<String> = columns
            .iter()
            .map(|(_, c)| match c.get(i) {
                Some(v) if v.is_finite() => format!("{v:?}"),
                _ => String::new(),
            })
            .collect();
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// The grid colour and the tick-mark length of a major or minor tick.
fn tick_style(major: bool) -> (&'static str, f64) {
    if major {
        ("#d0d0d0", 6.0)
    } else {
        ("#ececec", 3.0)
    }
}

/// Quotes a CSV field when it needs it (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Escapes text for SVG (and HTML) character data and attributes.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests;
