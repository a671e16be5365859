//! The SVG of one laid-out plot: bands, grid, reference lines, series, clip marks, the frame,
//! the legend and the texts (split from `plot/mod.rs`).

use super::*;

impl Plot {
    /// Writes the plot's elements, shifted down by `dy`, using `id` to make clip-path ids unique.
    pub(super) fn render(
        &self,
        layout: &Layout,
        out: &mut String,
        geo: &mut Geometry,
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
        // Leader lines from markers to labels that could not sit beside them.
        for &((x1, y1), (x2, y2)) in &layout.leaders {
            let _ = writeln!(
                out,
                "<line class=\"leader\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#666\" stroke-width=\"0.8\"/>",
                num(x1),
                num(y1),
                num(x2),
                num(y2)
            );
        }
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
            geo.texts.push(bx);
        }
        out.push_str("</g>\n");
        self.record(layout, geo, dy);
    }

    /// Adds what this plot draws inside its frame to `geo` (see [`Geometry`]), shifted down by
    /// `dy`: the frame, the curves clipped to it, the reference and leader lines, the markers
    /// and clip marks, and the legend box.
    fn record(&self, layout: &Layout, geo: &mut Geometry, dy: f64) {
        let frame = &layout.frame;
        let (l, t, r, b) = (frame.left, frame.top, frame.right, frame.bottom);
        let area = PixelBox::new(l, t, r, b);
        let shift = |(x, y): (f64, f64)| (x, y + dy);
        geo.frames.push(PixelBox::new(l, t + dy, r, b + dy));
        let segment = |geo: &mut Geometry, a, b, kind| {
            if let Some((a, b)) = clip_segment(a, b, &area) {
                geo.segments.push(Segment {
                    a: shift(a),
                    b: shift(b),
                    kind,
                });
            }
        };
        for line in &self.lines {
            let ends = match line.orientation {
                Orientation::Horizontal => frame.py(line.value).map(|y| ((l, y), (r, y))),
                Orientation::Vertical => frame.px(line.value).map(|x| ((x, t), (x, b))),
            };
            if let Some((a, b)) = ends {
                segment(geo, a, b, SegmentKind::Reference);
            }
        }
        for &(a, b) in &layout.leaders {
            segment(geo, a, b, SegmentKind::Leader);
        }
        let marker = |x: f64, y: f64| PixelBox::new(x - 5.9, y + dy - 5.9, x + 5.9, y + dy + 5.9);
        for s in &self.series {
            let mut prev: Option<(f64, f64)> = None;
            for (x, y) in s.points() {
                let p = match (frame.px(x), frame.py(y)) {
                    (Some(px), Some(py)) => Some((px.clamp(-1e6, 1e6), py.clamp(-1e6, 1e6))),
                    _ => None,
                };
                match (s.kind, p) {
                    (SeriesKind::Scatter, Some((px, py))) => {
                        let m = marker(px, py);
                        if m.overlaps(&geo.frames[geo.frames.len() - 1]) {
                            geo.markers.push(m);
                        }
                    }
                    (SeriesKind::Line, Some(q)) => {
                        if let Some(p0) = prev {
                            segment(geo, p0, q, SegmentKind::Curve);
                        }
                        prev = Some(q);
                    }
                    _ => prev = None,
                }
            }
            for (x, up) in clip_marks(frame, s) {
                let (y0, y1) = if up { (t, t + 9.0) } else { (b - 9.0, b) };
                geo.markers
                    .push(PixelBox::new(x - 5.0, y0 + dy, x + 5.0, y1 + dy));
            }
        }
        if let Some(lg) = &layout.legend {
            geo.legends.push(PixelBox::new(
                lg.x0,
                lg.y0 + dy,
                lg.x0 + lg.w,
                lg.y0 + lg.h + dy,
            ));
        }
    }
}
