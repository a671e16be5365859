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
//! their neighbour are left out. Band, reference-line and point labels take the first of their
//! candidate positions (beside the marker, then along the line or up the band) that lies inside
//! the frame, free of other text and markers and clear of the curves. A point label that finds
//! no such place beside its marker goes to the nearest free place on rings of growing radius
//! around it, joined to it by a leader line that crosses no text and no other marker. The legend
//! takes the preferred corner if neither data nor text is under it, else the first free corner,
//! else it goes outside the axes on the right. [`Plot::text_boxes`] returns the box of every text
//! and [`Figure::geometry`] everything drawn ([`Geometry`]), so that a test can check that no
//! text overlaps another, crosses a line or a marker, or leaves the canvas. The plots of a
//! [`Figure`] share their left and right margins, so that their axes line up.
//!
//! # References
//! - P. S. Heckbert, "Nice numbers for graph labels", in *Graphics Gems*, Academic Press, 1990.
//! - W3C, *Scalable Vector Graphics (SVG) 1.1*, 2011 (the elements used: `svg`, `g`, `rect`,
//!   `line`, `polyline`, `circle`, `path`, `text`, `clipPath`).

mod arrange;
mod draw;
mod geometry;
mod layout;
mod render;
mod ticks;

pub use geometry::{clip_segment, Geometry, PixelBox, Segment, SegmentKind};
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

    /// The geometry of the rendered plot (see [`Geometry`]).
    pub fn geometry(&self) -> Geometry {
        Figure::stack(vec![self.clone()]).geometry()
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
        let (svg, geo) = self.render_geometry();
        (svg, geo.texts)
    }

    /// The geometry of the rendered figure (texts, frames, lines, markers, legends; see
    /// [`Geometry`]), for collision tests.
    pub fn geometry(&self) -> Geometry {
        self.render_geometry().1
    }

    /// Renders the figure: the SVG document and its [`Geometry`].
    pub fn render_geometry(&self) -> (String, Geometry) {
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
        let mut geo = Geometry {
            size: (width, height),
            ..Geometry::default()
        };
        svg_open(&mut out, width, height);
        let mut dy = 0.0;
        for (k, p) in plots.iter().enumerate() {
            let layout = p.laid_out(left, right);
            p.render(&layout, &mut out, &mut geo, &format!("p{k}"), dy);
            dy += p.height;
        }
        out.push_str("</svg>\n");
        (out, geo)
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
