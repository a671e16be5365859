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
//! Linear axes use the "nice numbers" rule: the step is 1, 2 or 5 times a power of ten, chosen so
//! that there are about six ticks, and the range is widened to whole steps. Logarithmic axes are
//! widened to whole decades, with a labelled tick at every decade and unlabelled minor ticks at
//! 2..9 times each decade; when the axis spans at most two decades the 2 and 5 ticks are labelled
//! too. Labels use plain decimals between 1e-4 and 1e5 and `1e6`-style exponents outside.
//!
//! # References
//! - P. S. Heckbert, "Nice numbers for graph labels", in *Graphics Gems*, Academic Press, 1990.
//! - W3C, *Scalable Vector Graphics (SVG) 1.1*, 2011 (the elements used: `svg`, `g`, `rect`,
//!   `line`, `polyline`, `circle`, `path`, `text`, `clipPath`).

use std::fmt::Write as _;

/// The colours given to series in order (a colour-blind-aware ten-colour palette).
const PALETTE: [&str; 10] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Default size of one plot in pixels.
const DEFAULT_WIDTH: f64 = 720.0;
const DEFAULT_HEIGHT: f64 = 420.0;

/// Margins around the plotting area in pixels.
const MARGIN_LEFT: f64 = 78.0;
const MARGIN_RIGHT: f64 = 24.0;
const MARGIN_TOP: f64 = 40.0;
const MARGIN_BOTTOM: f64 = 52.0;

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
}

impl Axis {
    /// A linear axis.
    pub fn linear(label: &str, unit: &str) -> Self {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Linear,
            range: None,
        }
    }

    /// A base-10 logarithmic axis.
    pub fn log(label: &str, unit: &str) -> Self {
        Axis {
            label: label.to_string(),
            unit: unit.to_string(),
            scale: Scale::Log10,
            range: None,
        }
    }

    /// Fixes the range instead of taking it from the data (it is still widened to nice ticks on a
    /// linear axis only if it is not given, so a given range is used as is).
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo.min(hi), lo.max(hi)));
        self
    }

    /// The axis title, "label (unit)" or just "label".
    fn title(&self) -> String {
        if self.unit.is_empty() {
            self.label.clone()
        } else {
            format!("{} ({})", self.label, self.unit)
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

/// Where the legend goes inside the plotting area.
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
        let mut out = String::new();
        svg_open(&mut out, self.width, self.height);
        self.render(&mut out, "p0", 0.0);
        out.push_str("</svg>\n");
        out
    }

    /// Writes the plot's elements, shifted down by `dy`, using `id` to make clip-path ids unique.
    fn render(&self, out: &mut String, id: &str, dy: f64) {
        let frame = Frame::new(self);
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
        // Title.
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">{}</text>",
            num((l + r) / 2.0),
            num(t - 14.0),
            escape(&self.title)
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
            if !band.label.is_empty() {
                let _ = writeln!(
                    out,
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" fill=\"#2a5d8f\">{}</text>",
                    num((x0 + x1) / 2.0),
                    num(b - 7.0),
                    escape(&band.label)
                );
            }
        }
        // Grid and ticks.
        let mut grid = String::new();
        let mut labels = String::new();
        for tick in &frame.xticks {
            let Some(x) = frame.px(tick.value) else {
                continue;
            };
            let (colour, len) = if tick.major {
                ("#d0d0d0", 6.0)
            } else {
                ("#ececec", 3.0)
            };
            let _ = writeln!(
                grid,
                "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\" stroke=\"{colour}\" stroke-width=\"1\"/>",
                num(t),
                num(b),
                x = num(x)
            );
            let _ = writeln!(
                grid,
                "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\" stroke=\"black\" stroke-width=\"1\"/>",
                num(b),
                num(b + len),
                x = num(x)
            );
            if let Some(text) = &tick.label {
                let _ = writeln!(
                    labels,
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"12\">{}</text>",
                    num(x),
                    num(b + 19.0),
                    escape(text)
                );
            }
        }
        for tick in &frame.yticks {
            let Some(y) = frame.py(tick.value) else {
                continue;
            };
            let (colour, len) = if tick.major {
                ("#d0d0d0", 6.0)
            } else {
                ("#ececec", 3.0)
            };
            let _ = writeln!(
                grid,
                "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{colour}\" stroke-width=\"1\"/>",
                num(l),
                num(r),
                y = num(y)
            );
            let _ = writeln!(
                grid,
                "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"black\" stroke-width=\"1\"/>",
                num(l - len),
                num(l),
                y = num(y)
            );
            if let Some(text) = &tick.label {
                let _ = writeln!(
                    labels,
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"end\" font-size=\"12\">{}</text>",
                    num(l - 9.0),
                    num(y + 4.0),
                    escape(text)
                );
            }
        }
        out.push_str(&grid);
        out.push_str(&labels);
        // Axis titles.
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>",
            num((l + r) / 2.0),
            num(b + 40.0),
            escape(&self.x.title())
        );
        let _ = writeln!(
            out,
            "<text x=\"{x}\" y=\"{y}\" text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 {x} {y})\">{}</text>",
            escape(&self.y.title()),
            x = num(18.0),
            y = num((t + b) / 2.0)
        );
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
            if !line.label.is_empty() {
                let (tx, ty, anchor) = match line.orientation {
                    Orientation::Horizontal => (r - 4.0, y1 - 4.0, "end"),
                    Orientation::Vertical => (x1 + 4.0, b - 6.0, "start"),
                };
                let _ = writeln!(
                    out,
                    "<text x=\"{}\" y=\"{}\" text-anchor=\"{anchor}\" font-size=\"11\" fill=\"#444\">{}</text>",
                    num(tx),
                    num(ty),
                    escape(&line.label)
                );
            }
        }
        // Series, clipped to the plotting area.
        let _ = writeln!(out, "<g clip-path=\"url(#{id}-area)\">");
        let mut line_index = 0;
        let mut scatter_index = 0;
        let mut styles = Vec::with_capacity(self.series.len());
        // Point labels are drawn after the clipped group so that text near an edge stays whole.
        let mut point_labels = String::new();
        for (k, s) in self.series.iter().enumerate() {
            let colour = s
                .colour
                .clone()
                .unwrap_or_else(|| PALETTE[k % PALETTE.len()].to_string());
            let style = match s.kind {
                SeriesKind::Line => {
                    let dash = s.dash.unwrap_or(Dash::nth(line_index));
                    line_index += 1;
                    render_line(out, &frame, s, &colour, dash);
                    Style::Line(dash)
                }
                SeriesKind::Scatter => {
                    let marker = s.marker.unwrap_or(Marker::nth(scatter_index));
                    scatter_index += 1;
                    render_scatter(out, &mut point_labels, &frame, s, &colour, marker);
                    Style::Marker(marker)
                }
            };
            styles.push((colour, style));
        }
        out.push_str("</g>\n");
        out.push_str(&point_labels);
        // Frame.
        let _ = writeln!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>",
            num(l),
            num(t),
            num(r - l),
            num(b - t)
        );
        self.render_legend(out, &frame, &styles);
        out.push_str("</g>\n");
    }

    /// Writes the legend box.
    fn render_legend(&self, out: &mut String, frame: &Frame, styles: &[(String, Style)]) {
        let entries: Vec<usize> = (0..self.series.len())
            .filter(|&k| !self.series[k].name.is_empty())
            .collect();
        if entries.is_empty() || self.legend == LegendPosition::Hidden {
            return;
        }
        let longest = entries
            .iter()
            .map(|&k| self.series[k].name.chars().count())
            .max()
            .unwrap_or(0);
        let w = 46.0 + 7.2 * longest as f64;
        let h = 8.0 + 17.0 * entries.len() as f64;
        let (x0, y0) = match self.legend {
            LegendPosition::TopRight | LegendPosition::Hidden => {
                (frame.right - w - 8.0, frame.top + 8.0)
            }
            LegendPosition::TopLeft => (frame.left + 8.0, frame.top + 8.0),
            LegendPosition::BottomRight => (frame.right - w - 8.0, frame.bottom - h - 8.0),
            LegendPosition::BottomLeft => (frame.left + 8.0, frame.bottom - h - 8.0),
        };
        let _ = writeln!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.88\" stroke=\"#999\" stroke-width=\"0.8\"/>",
            num(x0),
            num(y0),
            num(w),
            num(h)
        );
        for (row, &k) in entries.iter().enumerate() {
            let y = y0 + 12.5 + 17.0 * row as f64;
            let (colour, style) = &styles[k];
            match style {
                Style::Line(dash) => {
                    let _ = writeln!(
                        out,
                        "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"{colour}\" stroke-width=\"{}\"{}/>",
                        num(x0 + 6.0),
                        num(x0 + 32.0),
                        num(self.series[k].width),
                        dash_attr(*dash),
                        y = num(y)
                    );
                }
                Style::Marker(marker) => {
                    marker_svg(out, *marker, x0 + 19.0, y, colour);
                }
            }
            let _ = writeln!(
                out,
                "<text x=\"{}\" y=\"{}\" font-size=\"12\">{}</text>",
                num(x0 + 38.0),
                num(y + 4.0),
                escape(&self.series[k].name)
            );
        }
    }
}

/// The resolved legend style of a series.
#[derive(Debug, Clone, Copy)]
enum Style {
    Line(Dash),
    Marker(Marker),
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

    /// Renders the figure as one SVG document.
    pub fn to_svg(&self) -> String {
        let width = self
            .plots
            .iter()
            .map(|p| p.width)
            .fold(0.0, f64::max)
            .max(160.0);
        let height: f64 = self.plots.iter().map(|p| p.height).sum::<f64>().max(120.0);
        let mut out = String::new();
        svg_open(&mut out, width, height);
        let mut dy = 0.0;
        for (k, plot) in self.plots.iter().enumerate() {
            let mut p = plot.clone();
            p.width = width;
            p.render(&mut out, &format!("p{k}"), dy);
            dy += p.height;
        }
        out.push_str("</svg>\n");
        out
    }
}

/// A tick on an axis.
#[derive(Debug, Clone, PartialEq)]
struct Tick {
    value: f64,
    major: bool,
    label: Option<String>,
}

/// An axis with its resolved range and ticks.
#[derive(Debug, Clone)]
struct Resolved {
    lo: f64,
    hi: f64,
    ticks: Vec<Tick>,
}

/// The pixel geometry of a plot.
struct Frame<'a> {
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    xaxis: &'a Axis,
    yaxis: &'a Axis,
    x: Resolved,
    y: Resolved,
    xticks: Vec<Tick>,
    yticks: Vec<Tick>,
}

impl<'a> Frame<'a> {
    fn new(plot: &'a Plot) -> Self {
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
        let x = resolve(&plot.x, xs);
        let y = resolve(&plot.y, ys);
        Frame {
            left: MARGIN_LEFT,
            right: plot.width - MARGIN_RIGHT,
            top: MARGIN_TOP,
            bottom: plot.height - MARGIN_BOTTOM,
            xaxis: &plot.x,
            yaxis: &plot.y,
            xticks: x.ticks.clone(),
            yticks: y.ticks.clone(),
            x,
            y,
        }
    }

    /// Pixel column of an x value, or `None` if it cannot be drawn.
    fn px(&self, v: f64) -> Option<f64> {
        if !self.xaxis.accepts(v) {
            return None;
        }
        let (a, b) = (self.xaxis.t(self.x.lo), self.xaxis.t(self.x.hi));
        Some(self.left + (self.xaxis.t(v) - a) / (b - a) * (self.right - self.left))
    }

    /// Pixel column of an x value clamped to the plotting area (for bands).
    fn px_clamped(&self, v: f64) -> Option<f64> {
        let v = if self.xaxis.scale == Scale::Log10 && v <= 0.0 {
            self.x.lo
        } else {
            v
        };
        self.px(v).map(|x| x.clamp(self.left, self.right))
    }

    /// Pixel row of a y value, or `None` if it cannot be drawn.
    fn py(&self, v: f64) -> Option<f64> {
        if !self.yaxis.accepts(v) {
            return None;
        }
        let (a, b) = (self.yaxis.t(self.y.lo), self.yaxis.t(self.y.hi));
        Some(self.bottom - (self.yaxis.t(v) - a) / (b - a) * (self.bottom - self.top))
    }
}

/// Writes a line series as one polyline per unbroken run of drawable points.
fn render_line(out: &mut String, frame: &Frame, s: &Series, colour: &str, dash: Dash) {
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

/// Writes a scatter series: one marker (and optional label) per drawable point.
fn render_scatter(
    out: &mut String,
    labels_out: &mut String,
    frame: &Frame,
    s: &Series,
    colour: &str,
    marker: Marker,
) {
    for (k, (x, y)) in s.points().enumerate() {
        let (Some(px), Some(py)) = (frame.px(x), frame.py(y)) else {
            continue;
        };
        marker_svg(out, marker, px, py, colour);
        if let Some(label) = s.labels.get(k).filter(|l| !l.is_empty()) {
            let _ = writeln!(
                labels_out,
                "<text x=\"{}\" y=\"{}\" font-size=\"11\">{}</text>",
                num(px + 7.0),
                num(py - 6.0),
                escape(label)
            );
        }
    }
}

/// Writes one marker centred at `(x, y)`.
fn marker_svg(out: &mut String, marker: Marker, x: f64, y: f64, colour: &str) {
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
fn dash_attr(dash: Dash) -> String {
    dash.dasharray()
        .map(|d| format!(" stroke-dasharray=\"{d}\""))
        .unwrap_or_default()
}

/// Writes the SVG header.
fn svg_open(out: &mut String, width: f64, height: f64) {
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">",
        w = num(width),
        h = num(height)
    );
}

/// Resolves an axis range and its ticks from the drawable data values.
fn resolve(axis: &Axis, values: impl Iterator<Item = f64>) -> Resolved {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    match axis.scale {
        Scale::Linear => {
            let (lo, hi, fixed) = match axis.range {
                Some((a, b)) if a.is_finite() && b.is_finite() => (a, b, true),
                _ if lo.is_finite() => (lo, hi, false),
                _ => (0.0, 1.0, false),
            };
            linear_ticks(lo, hi, fixed)
        }
        Scale::Log10 => {
            let (lo, hi, fixed) = match axis.range {
                Some((a, b)) if a > 0.0 && b.is_finite() => (a, b, true),
                _ if lo.is_finite() => (lo, hi, false),
                _ => (1.0, 10.0, false),
            };
            log_ticks(lo, hi, fixed)
        }
    }
}

/// The nice number nearest to `x` (Heckbert): 1, 2, 5 or 10 times a power of ten.
fn nice(x: f64, round: bool) -> f64 {
    let e = x.log10().floor();
    let f = x / 10f64.powf(e);
    let n = if round {
        if f < 1.5 {
            1.0
        } else if f < 3.0 {
            2.0
        } else if f < 7.0 {
            5.0
        } else {
            10.0
        }
    } else if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    n * 10f64.powf(e)
}

/// Ticks of a linear axis; widens `[lo, hi]` to whole steps unless `fixed`.
fn linear_ticks(lo: f64, hi: f64, fixed: bool) -> Resolved {
    let (mut lo, mut hi) = (lo, hi);
    if hi - lo <= f64::EPSILON * lo.abs().max(hi.abs()).max(1e-300) {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        lo -= pad;
        hi += pad;
    }
    let range = nice(hi - lo, false);
    let step = nice(range / 5.0, true);
    if !fixed {
        lo = (lo / step).floor() * step;
        hi = (hi / step).ceil() * step;
    }
    let mut ticks = Vec::new();
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    for k in first..=last {
        let v = k as f64 * step;
        ticks.push(Tick {
            value: v,
            major: true,
            label: Some(format_tick(v, step)),
        });
    }
    Resolved { lo, hi, ticks }
}

/// Ticks of a logarithmic axis; widens `[lo, hi]` to whole decades unless `fixed`.
fn log_ticks(lo: f64, hi: f64, fixed: bool) -> Resolved {
    let (mut e0, mut e1) = (lo.log10().floor(), hi.log10().ceil());
    if e1 <= e0 {
        e1 = e0 + 1.0;
    }
    let (lo, hi) = if fixed {
        (lo, hi.max(lo * 1.0001))
    } else {
        (10f64.powf(e0), 10f64.powf(e1))
    };
    e0 = lo.log10().floor();
    let decades = (hi / lo).log10();
    // Label every n-th decade so that at most about eight decade labels appear.
    let every = ((decades / 8.0).ceil() as i64).max(1);
    let mut ticks = Vec::new();
    let mut e = e0 as i64;
    while (e as f64) <= hi.log10().ceil() {
        let base = 10f64.powi(e as i32);
        for m in 1..10 {
            let v = base * m as f64;
            if v < lo * (1.0 - 1e-9) || v > hi * (1.0 + 1e-9) {
                continue;
            }
            let major = m == 1;
            let labelled =
                (major && e.rem_euclid(every) == 0) || (decades <= 2.0 && (m == 2 || m == 5));
            ticks.push(Tick {
                value: v,
                major,
                label: labelled.then(|| format_tick(v, v)),
            });
        }
        e += 1;
    }
    Resolved { lo, hi, ticks }
}

/// Formats a tick value given the tick spacing (to choose the number of decimals).
fn format_tick(v: f64, step: f64) -> String {
    if v.abs() < step.abs() * 1e-9 || v == 0.0 {
        return "0".to_string();
    }
    let mag = v.abs();
    if !(1e-4..1e5).contains(&mag) {
        // Exponent form with the fewest mantissa digits that show the value.
        let e = mag.log10().floor() as i32;
        let m = v / 10f64.powi(e);
        let digits = ((m.abs() * 100.0).round() as i64 % 100 != 0) as usize
            + ((m.abs() * 10.0).round() as i64 % 10 != 0) as usize;
        let text = format!("{:.*}", digits.min(2), m);
        let text = text.trim_end_matches('0').trim_end_matches('.');
        return format!("{text}e{e}");
    }
    let decimals = (-(step.abs().log10().floor())).max(0.0) as usize;
    let text = format!("{:.*}", decimals.min(10), v);
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        return text[1..].to_string();
    }
    text
}

/// Formats a pixel coordinate with at most two decimals, without trailing zeros.
fn num(v: f64) -> String {
    let v = if v.is_finite() { v } else { 0.0 };
    let text = format!("{:.2}", v);
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

/// Escapes text for SVG character data and attributes.
fn escape(text: &str) -> String {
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
mod tests {
    use super::*;

    /// Checks that every opened tag is closed, in order (a tiny well-formedness test).
    fn balanced(svg: &str) -> bool {
        let mut stack: Vec<String> = Vec::new();
        let mut rest = svg;
        while let Some(start) = rest.find('<') {
            let Some(end) = rest[start..].find('>') else {
                return false;
            };
            let tag = &rest[start + 1..start + end];
            rest = &rest[start + end + 1..];
            if let Some(name) = tag.strip_prefix('/') {
                if stack.pop().as_deref() != Some(name.trim()) {
                    return false;
                }
            } else if !tag.ends_with('/') {
                let name = tag.split_whitespace().next().unwrap_or("").to_string();
                stack.push(name);
            }
        }
        stack.is_empty()
    }

    #[test]
    fn nice_numbers_follow_heckbert() {
        assert_eq!(nice(0.9, true), 1.0);
        assert_eq!(nice(2.4, true), 2.0);
        assert_eq!(nice(4.0, true), 5.0);
        assert_eq!(nice(8.0, true), 10.0);
        assert_eq!(nice(13.0, false), 20.0);
    }

    #[test]
    fn linear_ticks_widen_to_whole_steps() {
        let r = linear_ticks(0.13, 9.7, false);
        assert_eq!((r.lo, r.hi), (0.0, 10.0));
        let values: Vec<f64> = r.ticks.iter().map(|t| t.value).collect();
        assert_eq!(values, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let labels: Vec<String> = r.ticks.iter().map(|t| t.label.clone().unwrap()).collect();
        assert_eq!(labels, vec!["0", "2", "4", "6", "8", "10"]);
    }

    #[test]
    fn linear_ticks_of_negative_small_ranges() {
        let r = linear_ticks(-0.61, 0.35, false);
        assert!(r.lo <= -0.61 && r.hi >= 0.35);
        let labels: Vec<String> = r.ticks.iter().map(|t| t.label.clone().unwrap()).collect();
        assert!(labels.contains(&"0".to_string()), "{labels:?}");
        assert!(labels.contains(&"-0.2".to_string()), "{labels:?}");
    }

    #[test]
    fn degenerate_range_is_padded() {
        let r = linear_ticks(5.0, 5.0, false);
        assert!(r.lo < 5.0 && r.hi > 5.0);
    }

    #[test]
    fn log_ticks_mark_decades() {
        let r = log_ticks(0.03, 200.0, false);
        assert_eq!((r.lo, r.hi), (0.01, 1000.0));
        let labelled: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labelled, vec!["0.01", "0.1", "1", "10", "100", "1000"]);
        // Nine ticks per decade (1..9) and the closing decade.
        assert_eq!(r.ticks.len(), 5 * 9 + 1);
    }

    #[test]
    fn log_ticks_label_two_and_five_on_short_axes() {
        let r = log_ticks(0.18, 1.25, false);
        let labelled: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labelled, vec!["0.1", "0.2", "0.5", "1", "2", "5", "10"]);
    }

    #[test]
    fn exponent_labels_for_large_values() {
        assert_eq!(format_tick(1e6, 1e6), "1e6");
        assert_eq!(format_tick(2.5e7, 5e6), "2.5e7");
        assert_eq!(format_tick(-3e-6, 1e-6), "-3e-6");
        assert_eq!(format_tick(-0.0, 0.2), "0");
    }

    #[test]
    fn text_is_escaped() {
        let svg = Plot::new("a < b & \"c\"").to_svg();
        assert!(svg.contains("a &lt; b &amp; &quot;c&quot;"));
        assert!(balanced(&svg));
    }

    #[test]
    fn points_off_a_log_axis_break_the_line() {
        let plot = Plot::new("t")
            .x_axis(Axis::log("x", ""))
            .series(Series::line(
                "s",
                vec![1.0, 2.0, 0.0, 4.0, 5.0],
                vec![1.0, 2.0, 3.0, 4.0, 5.0],
            ));
        let svg = plot.to_svg();
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert!(balanced(&svg));
    }

    #[test]
    fn series_get_distinct_colours_and_dashes() {
        let xs = vec![0.0, 1.0];
        let plot = Plot::new("t")
            .series(Series::line("a", xs.clone(), vec![0.0, 1.0]))
            .series(Series::line("b", xs.clone(), vec![1.0, 0.0]))
            .series(Series::line("c", xs, vec![0.5, 0.5]));
        let svg = plot.to_svg();
        for colour in &PALETTE[..3] {
            assert!(svg.contains(colour));
        }
        assert!(svg.contains("stroke-dasharray=\"8 4\""));
        assert!(svg.contains("stroke-dasharray=\"8 3 2 3\""));
    }

    #[test]
    fn figure_stacks_plots_with_unique_clip_ids() {
        let a = Plot::new("magnitude").size(600.0, 300.0);
        let b = Plot::new("phase").size(600.0, 200.0);
        let svg = Figure::stack(vec![a, b]).to_svg();
        assert!(svg.contains("height=\"500\""));
        assert!(svg.contains("id=\"p0-area\"") && svg.contains("id=\"p1-area\""));
        assert!(svg.contains("translate(0 300)"));
        assert!(balanced(&svg));
    }

    #[test]
    fn scatter_draws_labelled_markers() {
        let plot = Plot::new("Ragone")
            .x_axis(Axis::log("specific energy", "Wh/kg"))
            .y_axis(Axis::log("specific power", "W/kg"))
            .series(
                Series::scatter("tech", vec![5.0, 150.0], vec![5000.0, 300.0])
                    .labels(&["EDLC", "Li-ion"]),
            );
        let svg = plot.to_svg();
        assert_eq!(
            svg.matches("<circle").count(),
            2 + 1,
            "two points and one legend marker"
        );
        assert!(svg.contains(">EDLC</text>") && svg.contains(">Li-ion</text>"));
    }

    #[test]
    fn tiny_plot_snapshot() {
        let plot = Plot::new("tiny")
            .size(300.0, 200.0)
            .x_axis(Axis::log("frequency", "rad/s"))
            .y_axis(Axis::linear("gain", "dB"))
            .band(0.18, 1.25, "sea")
            .hline(-3.0, "-3 dB")
            .series(Series::line(
                "H",
                vec![0.1, 1.0, 10.0],
                vec![0.0, -3.0, -20.0],
            ));
        insta::assert_snapshot!(plot.to_svg());
    }
}
