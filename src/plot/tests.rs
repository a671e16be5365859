//! Unit tests of the plot module.

use super::ticks::*;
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
    let r = linear_ticks(0.13, 9.7, true);
    assert_eq!((r.lo, r.hi), (0.0, 10.0));
    let values: Vec<f64> = r.ticks.iter().map(|t| t.value).collect();
    assert_eq!(values, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
    let labels: Vec<String> = r.ticks.iter().map(|t| t.label.clone().unwrap()).collect();
    assert_eq!(labels, vec!["0", "2", "4", "6", "8", "10"]);
}

#[test]
fn linear_axes_fit_the_data() {
    // A 61 s history ends at 61 s, with ticks every 10 s inside.
    let r = linear_ticks(0.0, 61.0, true);
    assert_eq!((r.lo, r.hi), (0.0, 61.0));
    let values: Vec<f64> = r.ticks.iter().map(|t| t.value).collect();
    assert_eq!(values, vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
}

#[test]
fn linear_ticks_of_negative_small_ranges() {
    let r = linear_ticks(-0.61, 0.35, true);
    assert!(r.lo <= -0.61 && r.hi >= 0.35);
    let labels: Vec<String> = r.ticks.iter().map(|t| t.label.clone().unwrap()).collect();
    assert!(labels.contains(&"0".to_string()), "{labels:?}");
    assert!(labels.contains(&"-0.2".to_string()), "{labels:?}");
}

#[test]
fn degenerate_range_is_padded() {
    let r = linear_ticks(5.0, 5.0, true);
    assert!(r.lo < 5.0 && r.hi > 5.0);
}

#[test]
fn a_log_sweep_abscissa_ends_at_its_data() {
    // A sweep from 1e-2 to 10^1.5 rad/s (the sea-state response): the frequency axis ends at
    // 31.6, not at the next decade; the magnitude axis may still widen.
    let w: Vec<f64> = (0..50)
        .map(|k| 10f64.powf(-2.0 + 3.5 * k as f64 / 49.0))
        .collect();
    let plot = Plot::new("sweep")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("magnitude", "1"))
        .series(Series::line(
            "H",
            w.clone(),
            w.iter().map(|x| 1.0 / (1.0 + x)).collect(),
        ));
    let (x, _) = resolve_axes(&plot);
    assert!((x.lo - 0.01).abs() < 1e-12, "{}", x.lo);
    assert!((x.hi - 10f64.powf(1.5)).abs() < 1e-9, "{}", x.hi);
}

#[test]
fn log_ticks_mark_decades_and_fit_the_data() {
    let r = log_ticks(0.001, 100.0, false);
    assert_eq!((r.lo, r.hi), (0.001, 100.0));
    let labelled: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
    assert_eq!(labelled, vec!["0.001", "0.01", "0.1", "1", "10", "100"]);
    // Nine ticks per decade (1..9) and the closing decade.
    assert_eq!(r.ticks.len(), 5 * 9 + 1);
    // Data from 0.02 to 20 rad/s is not widened to 0.01..100 (figure 12).
    let r = log_ticks(0.02, 20.0, false);
    assert!(
        (r.lo - 0.02).abs() < 1e-12 && (r.hi - 20.0).abs() < 1e-9,
        "{r:?}"
    );
}

#[test]
fn log_ticks_label_two_and_five_on_short_axes() {
    let r = log_ticks(0.18, 1.25, false);
    let labelled: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
    assert_eq!(labelled, vec!["0.1", "0.2", "0.5", "1", "2"]);
}

#[test]
fn one_notation_per_axis() {
    let r = log_ticks(100.0, 1e6, false);
    let labelled: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
    assert_eq!(labelled, vec!["100", "1k", "10k", "100k", "1M"]);
}

#[test]
fn extreme_log_ranges_cost_bounded_ticks() {
    // `plot bode` of 1e308*s and of 1e-300/s^20 (issue: runaway tick loops).
    for (lo, hi) in [
        (1e305, f64::MAX),
        (f64::MIN_POSITIVE, 1e-280),
        (5e-324, 1e-300),
        (5e-324, f64::MAX),
    ] {
        let r = log_ticks(lo, hi, false);
        assert!(
            r.ticks.len() < 400,
            "{lo:e}..{hi:e}: {} ticks",
            r.ticks.len()
        );
        assert!(r.lo > 0.0 && r.hi.is_finite() && r.lo < r.hi);
    }
    let r = linear_ticks(-f64::MAX, f64::MAX, true);
    assert!(r.ticks.len() <= 41 && r.lo.is_finite() && r.hi.is_finite());
    let svg = Plot::new("t")
        .x_axis(Axis::log("x", "u"))
        .y_axis(Axis::log("y", "u"))
        .series(Series::line(
            "s",
            vec![1e-3, 1.0, 1e2],
            vec![1e305, 1e308, f64::MAX],
        ))
        .series(Series::line(
            "z",
            vec![1e-3, 1.0, 1e2],
            vec![1e-240, 1e-300, 5e-324],
        ))
        .to_svg();
    assert!(svg.len() < 200_000);
}

#[test]
fn engineering_labels_for_large_and_small_values() {
    assert_eq!(format_tick(1e6, 1e6, true), "1M");
    assert_eq!(format_tick(2.5e7, 5e6, true), "25M");
    assert_eq!(format_tick(2.5e6, 5e5, true), "2.5M");
    assert_eq!(format_tick(5e4, 1e4, true), "50k");
    assert_eq!(format_tick(1e-3, 1e-3, true), "1m");
    assert_eq!(format_tick(1e-5, 1e-5, true), "10\u{b5}");
    assert_eq!(format_tick(-3e-6, 1e-6, true), "-3\u{b5}");
    assert_eq!(format_tick(999.9e3, 0.1e3, true), "999.9k");
    assert_eq!(format_tick(999.96e3, 1e3, true), "1M");
    assert_eq!(format_tick(1e30, 1e30, true), "1e30");
    assert_eq!(format_tick(-0.0, 0.2, false), "0");
    assert_eq!(format_tick(1000.0, 1000.0, false), "1000");
}

/// No two text boxes overlap and none leaves the canvas.
fn assert_clean(figure: &Figure) {
    let (w, h) = figure.size();
    let boxes = figure.text_boxes();
    for (i, a) in boxes.iter().enumerate() {
        assert!(
            a.x0 >= -0.5 && a.y0 >= -0.5 && a.x1 <= w + 0.5 && a.y1 <= h + 0.5,
            "{a:?} leaves the {w}x{h} canvas"
        );
        for b in &boxes[i + 1..] {
            assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
        }
    }
}

#[test]
fn legends_avoid_data_and_go_outside_when_no_corner_is_free() {
    // Data through every corner: the legend must go outside.
    let xs: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
    let plot = Plot::new("x")
        .x_axis(Axis::linear("time", "s"))
        .y_axis(Axis::linear("v", "m/s"))
        .series(Series::line("rising", xs.clone(), xs.clone()))
        .series(Series::line(
            "falling",
            xs.clone(),
            xs.iter().map(|x| 1.0 - x).collect(),
        ))
        .series(Series::line("high", xs.clone(), vec![0.9; 101]))
        .series(Series::line("middle", xs.clone(), vec![0.5; 101]))
        .series(Series::line("low", xs.clone(), vec![0.1; 101]));
    let layout = plot.laid_out(0.0, 0.0);
    let lg = layout.legend.as_ref().unwrap();
    assert!(lg.x0 > layout.frame.right, "{lg:?}");
    assert_clean(&Figure::stack(vec![plot]));
    // Data in the upper right only: the preferred corner is skipped.
    let plot = Plot::new("y")
        .series(Series::line("a", vec![0.8, 1.0], vec![0.8, 1.0]))
        .series(Series::line("b", vec![0.0, 0.01], vec![0.0, 0.0]));
    let layout = plot.laid_out(0.0, 0.0);
    let lg = layout.legend.as_ref().unwrap();
    assert!(
        lg.x0 < (layout.frame.left + layout.frame.right) / 2.0,
        "{lg:?}"
    );
}

#[test]
fn long_titles_wrap_and_labels_stay_on_the_canvas() {
    let plot = Plot::new(
        "a very long title that cannot possibly fit on one line of a small plot at fifteen pixels",
    )
    .size(320.0, 240.0)
    .x_axis(Axis::log("specific energy", "Wh/kg"))
    .y_axis(Axis::log("specific power", "W/kg"))
    .series(
        Series::scatter("tech", vec![5.0, 150.0, 140.0], vec![5000.0, 300.0, 320.0]).labels(&[
            "electrolytic capacitor",
            "lithium-ion cell",
            "lithium polymer",
        ]),
    );
    assert_clean(&Figure::stack(vec![plot]));
}

#[test]
fn csv_has_units_in_the_header_and_full_precision() {
    let fig = Figure::stack(vec![
        Plot::new("m")
            .x_axis(Axis::log("frequency", "rad/s"))
            .y_axis(Axis::log("magnitude", "N m s/rad"))
            .series(Series::line(
                "Za",
                vec![0.1, 1.0],
                vec![1.0 / 3.0, f64::NAN],
            )),
        Plot::new("p")
            .x_axis(Axis::log("frequency", "rad/s"))
            .y_axis(Axis::linear("phase", "deg"))
            .series(Series::line("Za", vec![0.1, 1.0], vec![-45.0, 2.5])),
    ]);
    let csv = fig.to_csv();
    assert_eq!(
        csv,
        "frequency (rad/s),magnitude Za (N m s/rad),phase Za (deg)
0.1,0.3333333333333333,-45.0
1.0,,2.5
"
    );
    // Different abscissae: a pair of columns per series.
    let plot = Plot::new("t")
        .x_axis(Axis::linear("time", "s"))
        .y_axis(Axis::linear("depth", "m"))
        .series(Series::line("a", vec![0.0, 1.0, 2.0], vec![1.0, 2.0, 3.0]))
        .series(Series::line("b", vec![0.0, 0.5], vec![4.0, 5.0]));
    assert_eq!(
        plot.to_csv(),
        "time a (s),depth a (m),time b (s),depth b (m)
0.0,1.0,0.0,4.0
1.0,2.0,0.5,5.0
2.0,3.0,,
"
    );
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
        2,
        "two points and no legend for a single series"
    );
    assert!(svg.contains(">EDLC</text>") && svg.contains(">Li-ion</text>"));
}

fn value() -> impl proptest::strategy::Strategy<Value = f64> {
    use proptest::prelude::*;
    prop_oneof![
        8 => -1e6f64..1e6,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => 1e-300f64..1e-290,
    ]
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]

    /// Any data, on any axes, gives a well-formed document with finite coordinates.
    #[test]
    fn any_data_gives_well_formed_svg(
        xs in proptest::collection::vec(value(), 0..12),
        ys in proptest::collection::vec(value(), 0..12),
        logx in proptest::bool::ANY,
        logy in proptest::bool::ANY,
        scatter in proptest::bool::ANY,
    ) {
        let axis = |log: bool| if log { Axis::log("a", "u") } else { Axis::linear("a", "u") };
        let series = if scatter {
            Series::scatter("s", xs.clone(), ys.clone())
        } else {
            Series::line("s", xs.clone(), ys.clone())
        };
        let svg = Plot::new("p")
            .x_axis(axis(logx))
            .y_axis(axis(logy))
            .series(series)
            .band(0.5, 2.0, "b")
            .to_svg();
        proptest::prop_assert!(balanced(&svg));
        proptest::prop_assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }
}

/// A band label keeps clear of a curve that crosses its preferred place (the bottom of the
/// band), as the sea-state spectrum's foot crossed "sea-state band".
#[test]
fn a_band_label_keeps_clear_of_the_curves() {
    // A curve near the bottom of the plot across the whole band.
    let xs: Vec<f64> = (0..200).map(|k| 0.1 * 1.02f64.powi(k)).collect();
    let ys: Vec<f64> = xs.iter().map(|_| 0.02).collect();
    let plot = Plot::new("band over a low curve")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("spectrum", "m^2 s"))
        .band(0.3, 1.2, "sea-state band")
        .series(Series::line("S", xs, ys))
        .series(Series::line("T", vec![0.1, 5.0], vec![0.0, 1.0]));
    let label = plot
        .text_boxes()
        .into_iter()
        .find(|t| t.role == TextRole::BandLabel)
        .expect("the band has a label");
    let (l, r) = plot.natural_margins();
    let layout = plot.laid_out(l, r);
    let (points, _) = data_pixels(&plot, &layout.frame);
    assert!(!points.is_empty());
    let hits = points
        .iter()
        .filter(|&&(x, y)| label.rect().contains(x, y))
        .count();
    assert_eq!(hits, 0, "the label {label:?} lies on {hits} curve pixels");
    // The preferred place, at the bottom of the band, is on the curve: the test means it.
    let f = &layout.frame;
    let (x0, x1) = (f.px_clamped(0.3).unwrap(), f.px_clamped(1.2).unwrap());
    let bottom = Text::new(
        (x0 + x1) / 2.0,
        f.bottom - 7.0,
        Anchor::Middle,
        BAND_SIZE,
        "sea-state band",
        TextRole::BandLabel,
    );
    let r = bottom.bbox().rect();
    assert!(points.iter().any(|&(x, y)| r.contains(x, y)));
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

#[test]
fn a_phase_axis_ticks_at_multiples_of_45_degrees() {
    // A reactance's phase is exactly +-90 degrees: ticks every 45 and the curve off the frame.
    let r = stepped_ticks(-90.0, 90.0, 45.0, false);
    let labels: Vec<String> = r.ticks.iter().filter_map(|t| t.label.clone()).collect();
    assert_eq!(labels, ["-135", "-90", "-45", "0", "45", "90", "135"]);
    let r = stepped_ticks(-12.0, 80.0, 45.0, false);
    assert_eq!((r.lo, r.hi), (-45.0, 90.0));
    // A phase falling through three turns gets ticks at multiples of 180.
    let r = stepped_ticks(-1000.0, 0.0, 45.0, false);
    assert!(r.ticks.iter().all(|t| t.value % 180.0 == 0.0), "{r:?}");
    assert!(r.ticks.len() <= 10);
}

#[test]
fn csv_columns_repeat_no_word() {
    assert_eq!(column_name("pitch", "pitch"), "pitch");
    assert_eq!(column_name("energy", "energy drawn"), "energy drawn");
    assert_eq!(column_name("magnitude", "Za"), "magnitude Za");
    assert_eq!(column_name("deflection", ""), "deflection");
    let t = vec![0.0, 1.0];
    let fig = Figure::shared_x(vec![
        Plot::new("a")
            .x_axis(Axis::linear("time", "s"))
            .y_axis(Axis::linear("pitch", "deg"))
            .series(Series::line("pitch", t.clone(), vec![0.0, 1.0])),
        Plot::new("b")
            .x_axis(Axis::linear("time", "s"))
            .y_axis(Axis::linear("depth", "m").reversed())
            .series(Series::line("depth", t.clone(), vec![10.0, 20.0])),
    ]);
    let csv = fig.to_csv();
    assert_eq!(
        csv.lines().next().unwrap(),
        "time (s),pitch (deg),depth (m)"
    );
    // One time axis title, under the bottom panel.
    let titles = fig
        .text_boxes()
        .into_iter()
        .filter(|b| b.text == "time (s)")
        .count();
    assert_eq!(titles, 1);
    // Depth grows downwards: 20 m is drawn below 10 m.
    let svg = fig.to_svg();
    let line = svg
        .lines()
        .filter(|l| l.starts_with("<polyline"))
        .nth(1)
        .unwrap();
    let ys: Vec<f64> = line
        .split('"')
        .nth(1)
        .unwrap()
        .split(' ')
        .map(|p| p.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(ys[1] > ys[0], "{line}");
}

#[test]
fn segments_are_clipped_to_boxes() {
    let r = PixelBox::new(0.0, 0.0, 10.0, 10.0);
    assert!(r.meets_segment((-5.0, 5.0), (15.0, 5.0)));
    assert!(!r.meets_segment((-5.0, 15.0), (15.0, 12.0)));
    assert!(!r.meets_segment((11.0, -5.0), (30.0, 5.0)));
    let ((x0, _), (x1, _)) = clip_segment((-5.0, 5.0), (15.0, 5.0), &r).unwrap();
    assert_eq!((x0, x1), (0.0, 10.0));
}
