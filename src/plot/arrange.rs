//! The layout pass of a plot (see the module docs, "Layout"): the frame from measured margins,
//! the tick labels, the axis titles, the band, reference-line and point labels at free places,
//! and the legend (split from `plot/mod.rs`).

use super::*;

impl Plot {
    /// One layout pass (see the module docs, "Layout").
    pub(super) fn layout(&self, min_left: f64, min_right: f64, legend_outside: bool) -> Layout<'_> {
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
        // Band labels, then reference-line labels, then point labels: each at the first of its
        // candidate positions that is free (band and line labels also clear of the curves).
        let mut leaders: Vec<((f64, f64), (f64, f64))> = Vec::new();
        // Baselines every 12 pixels from `top` down to `bottom`.
        let rows = |top: f64, bottom: f64| {
            let n = ((bottom - top) / 12.0).max(0.0).floor() as usize;
            (0..=n).map(move |k| top + 12.0 * k as f64)
        };
        let mut placed: Vec<Rect> = texts.iter().map(|x| x.bbox().rect()).collect();
        // The reference lines, sampled every 3 pixels: band labels, the labels of the other
        // lines, point labels and the legend keep clear of them.
        let ref_samples: Vec<Vec<(f64, f64)>> = self
            .lines
            .iter()
            .map(|line| {
                let ends = match line.orientation {
                    Orientation::Horizontal => frame.py(line.value).map(|y| ((l, y), (r, y))),
                    Orientation::Vertical => frame.px(line.value).map(|x| ((x, t), (x, b))),
                };
                let Some(((x0, y0), (x1, y1))) = ends else {
                    return Vec::new();
                };
                let n = ((x1 - x0).hypot(y1 - y0) / 3.0).ceil().clamp(1.0, 4000.0) as usize;
                (0..=n)
                    .map(|k| {
                        let f = k as f64 / n as f64;
                        (x0 + f * (x1 - x0), y0 + f * (y1 - y0))
                    })
                    .filter(|&(x, y)| area.contains(x, y))
                    .collect()
            })
            .collect();
        let with_lines = |except: Option<usize>| -> Vec<(f64, f64)> {
            let mut all = points.clone();
            for (k, samples) in ref_samples.iter().enumerate() {
                if Some(k) != except {
                    all.extend_from_slice(samples);
                }
            }
            all
        };
        let band_obstacles = with_lines(None);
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
            // Inside the band first (centred, then at its edges, bottom before top), then up
            // the band where the curves leave room, then beside it.
            let candidates = [
                (cx, b - 7.0, Anchor::Middle),
                (cx, t + 14.0, Anchor::Middle),
                (x0 + 4.0, b - 7.0, Anchor::Start),
                (x0 + 4.0, t + 14.0, Anchor::Start),
                (x1 - 4.0, b - 7.0, Anchor::End),
                (x1 - 4.0, t + 14.0, Anchor::End),
            ]
            .into_iter()
            .chain(rows(t + 14.0, b - 7.0).flat_map(|y| {
                [
                    (cx, y, Anchor::Middle),
                    (x0 + 4.0, y, Anchor::Start),
                    (x1 - 4.0, y, Anchor::End),
                ]
            }))
            .chain([
                (x1 + 4.0, b - 7.0, Anchor::Start),
                (x0 - 4.0, b - 7.0, Anchor::End),
            ])
            .collect::<Vec<_>>();
            let text = place(
                &candidates,
                &band.label,
                BAND_SIZE,
                TextRole::BandLabel,
                &area,
                &placed,
                &[],
                &band_obstacles,
            );
            placed.push(text.bbox().rect());
            texts.push(text.colour("#2a5d8f"));
        }
        for (line_index, line) in self.lines.iter().enumerate() {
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
                    .into_iter()
                    // Then along the line, where the curves leave room.
                    .chain((1..10).flat_map(|k| {
                        let x = l + (r - l) * k as f64 / 10.0;
                        [(x, y - 4.0, Anchor::Middle), (x, y + 13.0, Anchor::Middle)]
                    }))
                    .collect()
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
                    .into_iter()
                    .chain(
                        rows(t + 14.0, b - 6.0)
                            .flat_map(|y| [(x + 4.0, y, Anchor::Start), (x - 4.0, y, Anchor::End)]),
                    )
                    .collect()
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
                &with_lines(Some(line_index)),
            );
            placed.push(text.bbox().rect());
            texts.push(text.colour("#444"));
        }
        let mut points = with_lines(None);
        for s in &self.series {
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
                for dy in [-6.0, 14.0, -20.0, 28.0] {
                    candidates.push((px + 7.0, py + dy, Anchor::Start));
                    candidates.push((px - 7.0, py + dy, Anchor::End));
                }
                candidates.push((px, py - 9.0, Anchor::Middle));
                candidates.push((px, py + 18.0, Anchor::Middle));
                let (text, leader) = place_point_label(
                    (px, py),
                    &candidates,
                    label,
                    &area,
                    &placed,
                    &markers,
                    &points,
                );
                if let Some((a, b)) = leader {
                    // Later labels and the legend keep clear of the leader too.
                    let n = ((b.0 - a.0).hypot(b.1 - a.1) / 3.0).ceil().max(1.0) as usize;
                    for j in 0..=n {
                        let f = j as f64 / n as f64;
                        points.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
                    }
                    leaders.push((a, b));
                }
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
            leaders,
            legend_fits,
        }
    }
}
