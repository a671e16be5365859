//! Every plot the examples produce, rendered through the library's figure builders, is checked
//! for collisions: no two text boxes overlap, no text leaves the canvas, every axis names a unit.
//! The bond graphs of the examples are drawn and checked the same way.
//!
//! With `CAUER_GALLERY=DIR` in the environment the SVGs are also written to `DIR` (to look at),
//! and with the cargo feature `png` a PNG rendering of each beside it.

use cauer::figures::{
    bode_figure, flagship_figures, nyquist_figure, pole_zero_figure, step_figure, Curve,
    FrequencyOptions,
};
use cauer::number::{parse_decimal, rat, Rational};
use cauer::plot::{Figure, TextBox};
use cauer::poly::{Poly, RationalFunction};

type Rf = RationalFunction<Rational>;

fn save(name: &str, svg: &str) {
    if let Some(dir) = std::env::var_os("CAUER_GALLERY") {
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(format!("{name}.svg")), svg).unwrap();
        // With the cargo feature `png`, a PNG beside it (to open in an image viewer).
        #[cfg(feature = "png")]
        std::fs::write(
            dir.join(format!("{name}.png")),
            cauer::emit::png::svg_to_png(svg, 1.0).unwrap(),
        )
        .unwrap();
    }
}

fn check_boxes(name: &str, boxes: &[TextBox], w: f64, h: f64) {
    for (i, a) in boxes.iter().enumerate() {
        assert!(
            a.x0 >= -0.5 && a.y0 >= -0.5 && a.x1 <= w + 0.5 && a.y1 <= h + 0.5,
            "{name}: {a:?} leaves the {w}x{h} canvas"
        );
        for b in &boxes[i + 1..] {
            assert!(!a.overlaps(b), "{name}: {a:?} overlaps {b:?}");
        }
    }
}

/// Checks a figure and saves it.
fn check(name: &str, fig: &Figure) {
    let (w, h) = fig.size();
    let (svg, boxes) = fig.render_document();
    check_boxes(name, &boxes, w, h);
    for p in &fig.plots {
        for axis in [&p.x, &p.y] {
            assert!(
                !axis.unit.is_empty(),
                "{name}: the axis `{}` has no unit",
                axis.label
            );
        }
    }
    assert!(!svg.contains("NaN") && !svg.contains("inf"), "{name}");
    let csv = fig.to_csv();
    assert!(
        csv.lines().next().unwrap().contains('('),
        "{name}: {csv:.200}"
    );
    save(name, &svg);
}

fn rf(num: &[&str], den: &[&str]) -> Rf {
    let d = |s: &&str| parse_decimal(s).unwrap();
    RationalFunction::new(
        Poly::from_descending(num.iter().map(d).collect()),
        Poly::from_descending(den.iter().map(d).collect()),
    )
    .unwrap()
}

/// The functions the examples plot, with their units.
fn example_curves() -> Vec<(&'static str, Vec<Curve>)> {
    let flagship = cauer::synthesis::synthesize_actuator(&cauer::plant::flagship_parameters())
        .expect("the flagship synthesizes");
    let zred = rf(
        &["1.702e5", "2.192e6", "6.498e5"],
        &["1", "0.7527", "0.4306"],
    );
    let imp = "N m s/rad";
    // examples/butterworth_filter.bg
    let z = rf(&["2", "2", "2", "1"], &["2", "2", "1"]);
    let x = rf(&["1", "0", "4", "0", "3"], &["1", "0", "2", "0"]);
    // examples/suspension_strut.bg: Z = k/s + 1/(1/c + 1/(b s)) = (b c s^2 + k b s + k c)/(s (b s + c)).
    let (k, c, b) = (50000i64, 4000i64, 250i64);
    let strut = RationalFunction::new(
        Poly::from_descending(vec![rat(b * c), rat(k * b), rat(k * c)]),
        Poly::from_descending(vec![rat(b), rat(c), rat(0)]),
    )
    .unwrap();
    vec![
        (
            "submarine_Za_Zred",
            vec![
                Curve::new("Za", flagship.actuator.clone(), imp),
                Curve::new("Zred", zred, imp),
            ],
        ),
        (
            "butterworth_Z_X",
            vec![Curve::new("Z", z, "Ohm"), Curve::new("X", x, "Ohm")],
        ),
        ("strut_Z", vec![Curve::new("Z", strut, "N s/m")]),
    ]
}

#[test]
fn every_frequency_plot_of_the_examples_is_free_of_collisions() {
    for (name, curves) in example_curves() {
        let opts = FrequencyOptions::default();
        check(
            &format!("bode_{name}"),
            &bode_figure(&format!("Bode plot of {name}"), &curves, None, &opts).unwrap(),
        );
        check(
            &format!("nyquist_{name}"),
            &nyquist_figure(&format!("Nyquist diagram of {name}"), &curves, &opts).unwrap(),
        );
        check(
            &format!("poles_{name}"),
            &pole_zero_figure(&format!("Poles and zeros of {name}"), &curves),
        );
        // Step responses of the proper ones among the functions and their inverses.
        let proper: Vec<Curve> = curves
            .iter()
            .map(|c| {
                if c.function.is_proper() {
                    c.clone()
                } else {
                    Curve::new(&format!("1/{}", c.name), c.function.inv().unwrap(), "1")
                }
            })
            .filter(|c| c.function.is_proper())
            .collect();
        check(
            &format!("step_{name}"),
            &step_figure(&format!("Step response of {name}"), &proper, None).unwrap(),
        );
    }
    // The flagship's report figures.
    let flagship = cauer::synthesis::synthesize_actuator(&cauer::plant::flagship_parameters())
        .expect("the flagship synthesizes");
    let natural = flagship.plant.inv().unwrap();
    let zred = rf(
        &["1.702e5", "2.192e6", "6.498e5"],
        &["1", "0.7527", "0.4306"],
    );
    for (name, fig) in flagship_figures(
        &natural,
        &flagship.desired,
        Some(&flagship.actuator),
        Some(&zred),
        &FrequencyOptions::default(),
    )
    .unwrap()
    {
        check(&name, &fig);
    }
}

#[test]
fn every_simulation_plot_is_free_of_collisions() {
    use cauer::sim::maneuver::{self, EmergencySurfacing, FullSweep, ManeuverConfig, Scenario};
    use cauer::sim::{figures, requirements};
    for sc in [
        Scenario::FullSweep(FullSweep::default()),
        Scenario::EmergencySurfacing(EmergencySurfacing::default()),
    ] {
        let r = maneuver::run(&sc, &ManeuverConfig::default(), &mut |_| {}).unwrap();
        let fig = figures::maneuver_plots(&r);
        check(r.name, &fig);
        // One time axis for the stacked panels, labelled once at the bottom.
        let times = fig
            .text_boxes()
            .iter()
            .filter(|b| b.text == "time (s)")
            .count();
        assert_eq!(times, 1, "{}", r.name);
        assert!(fig
            .plots
            .iter()
            .all(|p| p.series.iter().any(|s| s.ys.iter().any(|v| *v != 0.0))));
        assert!(fig
            .plots
            .iter()
            .any(|p| p.y.label == "depth" && p.y.reversed));
        // CSV headers: a unit in each, no word twice ("pitch pitch (deg)").
        for column in fig.to_csv().lines().next().unwrap().split(',') {
            assert!(column.ends_with(')'), "{column}");
            let words: Vec<&str> = column.split_whitespace().collect();
            for (i, w) in words.iter().enumerate() {
                assert!(!words[i + 1..].contains(w), "{}: `{column}`", r.name);
            }
        }
        let storage = requirements::storage_requirement(&[r.energy_j]);
        let sizing = requirements::ragone_selection(storage, r.peak_power_w, 100.0);
        check(
            &format!("{}-ragone", r.name),
            &figures::ragone_plots(storage, r.peak_power_w, 100.0, &sizing),
        );
    }
}

#[test]
fn sea_state_plots_are_free_of_collisions() {
    use cauer::sim::figures;
    use cauer::sim::sea_state::{self, SeaState, SurfacePlant};
    let plant = SurfacePlant::flagship();
    let designs = sea_state::flagship_designs(&plant);
    let sea = SeaState {
        duration: 120.0,
        ..SeaState::default()
    };
    let results: Vec<_> = designs
        .iter()
        .map(|d| sea_state::simulate(&plant, d, &sea, &mut |_| {}).unwrap())
        .collect();
    check("sea-state", &figures::sea_state_plots(&results));
    check(
        "sea-state-response",
        &figures::response_plots(&plant, &designs, &sea),
    );
}

#[test]
fn the_bond_graphs_of_the_flagship_are_drawn_without_collisions() {
    use cauer::bondgraph::causality::assign_causality;
    use cauer::emit::bond_graph;
    let source = std::fs::read_to_string("examples/submarine_actuator.bg").unwrap();
    let loaded = cauer::model::load("submarine_actuator.bg", &source).unwrap();
    let elab = &loaded.elab;
    for name in ["shaft", "surface"] {
        let g = elab.graph(name).unwrap();
        let c = assign_causality(g);
        let d = bond_graph::layout(g, &c);
        check_boxes(name, &bond_graph::text_boxes(&d), d.width, d.height);
        let svg = bond_graph::svg(&d);
        // Figure 23: four states, the momenta of Is and Im and the displacements of Ch and Ck.
        if name == "shaft" {
            for state in ["p_Im", "p_Is", "q_Ck", "q_Ch"] {
                assert!(svg.contains(&format!("state {state}")), "{state}");
            }
        }
        save(&format!("bondgraph_{name}"), &svg);
        let tikz = bond_graph::tikz(&d);
        if let Some(dir) = std::env::var_os("CAUER_GALLERY") {
            std::fs::write(
                std::path::PathBuf::from(dir).join(format!("bondgraph_{name}.tex")),
                tikz,
            )
            .unwrap();
        }
    }
}

/// The flagship's Bode plot rendered to PNG (the cargo feature `png`): the size is the SVG's
/// times the scale, and the picture is not blank: white background, black text and axes, and the
/// two curves' colours.
#[cfg(feature = "png")]
#[test]
fn the_flagship_bode_plot_renders_to_a_png() {
    let (_, curves) = example_curves().remove(0);
    let fig = bode_figure("Za and Zred", &curves, None, &FrequencyOptions::default()).unwrap();
    let (w, h) = fig.size();
    let png = cauer::emit::png::svg_to_png(&fig.to_svg(), 2.0).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let mut reader = decoder.read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut pixels).unwrap();
    assert_eq!(
        (info.width, info.height),
        ((2.0 * w).ceil() as u32, (2.0 * h).ceil() as u32)
    );
    assert_eq!(info.color_type, png::ColorType::Rgba);
    let mut colours = std::collections::BTreeMap::<[u8; 3], usize>::new();
    for p in pixels[..info.buffer_size()].chunks(4) {
        *colours.entry([p[0], p[1], p[2]]).or_default() += 1;
    }
    let count = |c: [u8; 3]| colours.get(&c).copied().unwrap_or(0);
    let total = (info.width * info.height) as usize;
    assert!(count([255, 255, 255]) > total / 2, "a white background");
    // Text and axes: dark pixels; the curves: the palette's blue (#1f77b4) and red (#d62728).
    let near = |c: [u8; 3]| {
        colours
            .iter()
            .filter(|(k, _)| k.iter().zip(c).all(|(a, b)| a.abs_diff(b) < 40))
            .map(|(_, n)| n)
            .sum::<usize>()
    };
    assert!(near([0, 0, 0]) > 2000, "dark text: {}", near([0, 0, 0]));
    assert!(near([0x1f, 0x77, 0xb4]) > 500, "the blue curve");
    assert!(near([0xd6, 0x27, 0x28]) > 500, "the red curve");
    assert!(colours.len() > 20, "{} colours", colours.len());
}

/// A Foster reactance of degree `n`: `k0/s` (odd `n`) plus `n/2` terms `2 k_i s/(s^2 + w_i^2)`
/// with `w_i^2 = 2 4^i / 3` (incommensurate resonances sqrt(2/3) 2^i) and `k_i = (i + 1)/7`.
fn foster_reactance(n: usize) -> (Rf, Vec<f64>) {
    let s =
        || RationalFunction::new(Poly::from_descending(vec![rat(1), rat(0)]), Poly::one()).unwrap();
    let mut z: Option<Rf> = None;
    let mut poles = Vec::new();
    let add = |z: Option<Rf>, t: Rf| {
        Some(match z {
            Some(z) => &z + &t,
            None => t,
        })
    };
    if n % 2 == 1 {
        z = add(z, s().inv().unwrap().scale(&(rat(3) / rat(5))));
    }
    for i in 0..n / 2 {
        let w2 = rat(2) * rat(4i64.pow(i as u32)) / rat(3);
        let k = rat(i as i64 + 1) / rat(7);
        let term = RationalFunction::new(
            Poly::from_descending(vec![rat(2) * k, rat(0)]),
            Poly::from_descending(vec![rat(1), rat(0), w2.clone()]),
        )
        .unwrap();
        poles.push(cauer::number::rational_to_f64(&w2).sqrt());
        z = add(z, term);
    }
    (z.unwrap(), poles)
}

/// Issue 28: a reactance's Bode magnitude reaches at least 100 times its median, within the
/// plot's range, at each of its poles inside the plot, and falls to a hundredth of it at each
/// zero (a fixed logarithmic sweep drew the pole at sqrt(2) rad/s as a 15 Ohm bump).
#[test]
fn a_reactance_is_drawn_to_its_poles_and_zeros() {
    for n in 4..=12 {
        let (z, poles) = foster_reactance(n);
        let zeros: Vec<f64> = z
            .zeros()
            .iter()
            .filter(|r| r.im > 0.0)
            .map(|r| r.im)
            .collect();
        let curve = Curve::new("Z", z, "Ohm");
        let fig = bode_figure(
            "Foster reactance",
            &[curve],
            None,
            &FrequencyOptions::default(),
        )
        .unwrap();
        check(&format!("foster_{n}"), &fig);
        let mag = &fig.plots[0];
        let (xs, ys) = (&mag.series[0].xs, &mag.series[0].ys);
        let mut sorted: Vec<f64> = ys.iter().copied().filter(|v| v.is_finite()).collect();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        let (lo, hi) = mag.y.range.unwrap_or((0.0, f64::INFINITY));
        let (w_lo, w_hi) = (xs[0], xs[xs.len() - 1]);
        let near = |w: f64| {
            xs.iter()
                .zip(ys)
                .filter(move |(x, _)| (w / 1.05..=w * 1.05).contains(*x))
                .map(|(_, y)| *y)
        };
        for &w in poles.iter().filter(|w| (w_lo..=w_hi).contains(*w)) {
            let peak = near(w).fold(0.0, f64::max).min(hi);
            assert!(
                peak >= 100.0 * median,
                "degree {n}: the pole at {w} rad/s is drawn to {peak}, median {median}"
            );
        }
        assert_eq!(zeros.len(), (n - 1) / 2, "degree {n}: {zeros:?}");
        for &w in zeros.iter().filter(|w| (w_lo..=w_hi).contains(*w)) {
            let dip = near(w).fold(f64::INFINITY, f64::min).max(lo);
            assert!(
                dip <= median / 100.0,
                "degree {n}: the zero at {w} rad/s is drawn to {dip}, median {median}"
            );
        }
        // The phase of a reactance is +-90 degrees: its ticks are multiples of 45.
        let phase = fig.plots.last().unwrap();
        assert_eq!(phase.y.step, Some(45.0));
        // One curve: no legend, and an SVG without backticks.
        let svg = fig.to_svg();
        assert!(!svg.contains('`'));
        assert!(!svg.contains(">Z</text>"), "a legend for a single curve");
    }
}
