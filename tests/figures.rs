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
    plot_geometry_check(name, fig);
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

/// Checks a plot figure's geometry (`cauer::plot::Geometry::collisions`): no text crossed by a
/// curve, a reference line or a leader line, none under a marker or a clip mark, none across a
/// frame's edge, no legend box over a curve or a marker.
fn plot_geometry_check(name: &str, fig: &Figure) {
    let found = fig.geometry().collisions();
    assert!(found.is_empty(), "{name}:\n{}", found.join("\n"));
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
                let note = format!("state {state}");
                assert!(
                    d.nodes
                        .iter()
                        .any(|n| n.note.as_deref() == Some(note.as_str())),
                    "{state}"
                );
                // Drawn with the element's name as a subscript.
                let (v, sub) = state.split_once('_').unwrap();
                assert!(
                    svg.contains(&format!(
                        "state {v}<tspan baseline-shift=\"sub\" font-size=\"75%\">{sub}</tspan>"
                    )),
                    "{state}"
                );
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

/// Checks a schematic: every text and symbol inside the canvas, no text over another text, no
/// text crossed by a wire or a symbol's line, no text on a symbol. Saves it with `CAUER_GALLERY`.
fn schematic_check(name: &str, s: &cauer::emit::svg::Schematic) {
    use cauer::emit::svg::Area;
    let inside =
        |a: &Area| a.x0 >= -0.5 && a.y0 >= -0.5 && a.x1 <= s.width + 0.5 && a.y1 <= s.height + 0.5;
    let shrink = |a: &Area| Area {
        x0: a.x0 + 1.0,
        y0: a.y0 + 1.0,
        x1: a.x1 - 1.0,
        y1: a.y1 - 1.0,
        text: a.text.clone(),
    };
    for (i, a) in s.labels.iter().enumerate() {
        assert!(
            inside(a),
            "{name}: {a:?} leaves the {}x{} canvas",
            s.width,
            s.height
        );
        for b in &s.labels[i + 1..] {
            assert!(!a.overlaps(b), "{name}: the text {a:?} overlaps {b:?}");
        }
        let inner = shrink(a);
        for &(x1, y1, x2, y2) in &s.lines {
            assert!(
                !inner.crossed_by((x1, y1), (x2, y2)),
                "{name}: the text {a:?} is crossed by the line ({x1}, {y1})-({x2}, {y2})"
            );
        }
        for b in &s.symbols {
            assert!(
                !inner.overlaps(b),
                "{name}: the text {a:?} lies on the symbol {b:?}"
            );
        }
    }
    for b in &s.symbols {
        assert!(inside(b), "{name}: the symbol {b:?} leaves the canvas");
    }
    assert!(!s.svg.contains("NaN") && !s.svg.contains("inf"), "{name}");
    save(&format!("schematic_{name}"), &s.svg);
}

/// Draws a realized network with the library's schematic writer and checks it.
fn schematic_of(
    name: &str,
    z: &Rf,
    realization: &cauer::realization::Realization,
    circuit: &cauer::domain::Circuit,
) -> cauer::emit::svg::Schematic {
    let doc = cauer::emit::Document {
        name,
        function: z,
        realization,
        circuit,
    };
    let s = cauer::emit::svg::schematic(&doc);
    schematic_check(name, &s);
    s
}

/// Every schematic that the examples (`examples/*.bg`) draw, run through the library.
#[test]
fn schematic_drawings_of_every_example_are_free_of_collisions() {
    use cauer::model::{StepOutcome, StepResult};
    let mut drawn = 0;
    let mut ladders = 0;
    let mut files: Vec<_> = std::fs::read_dir("examples")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bg"))
        .collect();
    files.sort();
    for path in files {
        let source = std::fs::read_to_string(&path).unwrap();
        let loaded = cauer::model::load(&path.display().to_string(), &source).unwrap();
        let report = cauer::model::run(&loaded, &cauer::model::RunOptions { figures: false });
        for step in &report.steps {
            if let StepOutcome::Done {
                result: StepResult::Realization(r),
                ..
            } = &step.outcome
            {
                let z = r.realization.network.impedance().unwrap();
                let s = schematic_of(&r.result, &z, &r.realization, &r.circuit);
                // Junction dots sit at T-junctions only: a ladder has one fewer on each rail
                // than it has shunt arms, never one at a corner.
                assert!(s.svg.contains("class=\"terminal\""), "{}", r.result);
                drawn += 1;
            }
            // The doubly terminated ladders (`realize H two_port ...`): the source with its
            // EMF on the left, the arms over the return rail, the load on the right.
            if let StepOutcome::Done {
                result: StepResult::TwoPort(r),
                ..
            } = &step.outcome
            {
                let s = cauer::emit::ladder_svg::schematic(&r.realization, &r.reading, &r.result);
                schematic_check(&format!("ladder_{}", r.result), &s);
                assert!(s.svg.contains("<circle"), "{}", r.result);
                ladders += 1;
            }
        }
    }
    assert!(drawn >= 10, "{drawn} schematics");
    assert!(ladders >= 3, "{ladders} ladders");
}

/// The forms of the textbooks in every domain, with values of every size: Foster and Cauer
/// forms of reactances of degree 2 to 8, Brune and Bott-Duffin networks, the motor, the
/// grounded mass and the mobility analogy.
#[test]
fn schematic_forms_and_domains_are_free_of_collisions() {
    use cauer::domain::{realize_in, Domain, ElectricalMapping, Frame};
    use cauer::realization::Method;
    let domains = [
        Domain::Electrical {
            mapping: ElectricalMapping::Impedance,
        },
        Domain::Electrical {
            mapping: ElectricalMapping::Mobility,
        },
        Domain::Electrical {
            mapping: ElectricalMapping::Motor { kt: rat(100) },
        },
        Domain::Translational {
            frame: Frame::Floating,
        },
        Domain::Translational {
            frame: Frame::Grounded,
        },
        Domain::Rotational,
    ];
    // Reactances (s^2+1)(s^2+3).../(s (s^2+2)(s^2+4)...), scaled to large and small values.
    let mut functions = Vec::new();
    for n in 1..=4i64 {
        let mut num = Poly::from_descending(vec![rat(1)]);
        let mut den = Poly::from_descending(vec![rat(1), rat(0)]);
        for k in 0..n {
            num = &num * &Poly::from_descending(vec![rat(1), rat(0), rat(2 * k + 1)]);
            if k + 1 < n {
                den = &den * &Poly::from_descending(vec![rat(1), rat(0), rat(2 * k + 2)]);
            }
        }
        let scale = parse_decimal(["1", "2315e-6", "1.7e5", "3e-5"][n as usize - 1]).unwrap();
        let num = Poly::from_descending(num.descending().iter().map(|c| c * &scale).collect());
        functions.push((
            format!("reactance{n}"),
            RationalFunction::new(num, den).unwrap(),
        ));
    }
    functions.push(("brune".into(), rf(&["1", "1", "1"], &["1", "1", "4"])));
    functions.push((
        "strut".into(),
        rf(&["1000000", "12500000", "200000000"], &["250", "4000", "0"]),
    ));
    for (name, z) in &functions {
        for m in [
            Method::Foster1,
            Method::Foster2,
            Method::Cauer1,
            Method::Cauer2,
            Method::Ladder,
            Method::Brune,
            Method::BottDuffin,
        ] {
            for d in &domains {
                if let Ok((r, c)) = realize_in(z, m, d) {
                    schematic_of(&format!("{name}_{}_{}", m.name(), d.name()), z, &r, &c);
                }
            }
        }
    }
}

/// Values in the drawings are in engineering notation with unit symbols: the strut's force-voltage
/// network has 20 µF, 250 H and 4 kΩ, the motor's network 2.315 mΩ, and no value is written with
/// an exponent.
#[test]
fn schematic_values_are_in_engineering_notation() {
    use cauer::domain::{realize_in, Domain, ElectricalMapping};
    use cauer::realization::Method;
    let strut = rf(&["1000000", "12500000", "200000000"], &["250", "4000", "0"]);
    let (r, c) = realize_in(
        &strut,
        Method::Auto,
        &Domain::Electrical {
            mapping: ElectricalMapping::ForceVoltage,
        },
    )
    .unwrap();
    let s = schematic_of("strut_fv", &strut, &r, &c);
    for v in ["20 µF", "250 H", "4 kΩ"] {
        assert!(s.svg.contains(v), "{v} in {}", s.svg);
    }
    assert!(!s.svg.contains("e-5"), "{}", s.svg);
}

/// Every bond graph of the examples and of the test models: drawn without collisions, left to
/// right from the sources, with the moduli of `TF` and `GY`, state variables with subscripts,
/// and a graph of several domains titled with all of them.
#[test]
fn schematic_bond_graphs_of_every_model_are_free_of_collisions() {
    use cauer::bondgraph::causality::assign_causality;
    use cauer::bondgraph::model::NodeKind;
    use cauer::emit::bond_graph;
    let mut files: Vec<_> = ["examples", "tests/data/ok"]
        .iter()
        .flat_map(|d| std::fs::read_dir(d).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bg"))
        .collect();
    files.sort();
    let mut drawn = 0;
    for path in files {
        let source = std::fs::read_to_string(&path).unwrap();
        let Ok(loaded) = cauer::model::load(&path.display().to_string(), &source) else {
            continue;
        };
        for g in &loaded.elab.graphs {
            let ast = loaded
                .model
                .bond_graphs
                .iter()
                .find(|a| a.name.name == g.name)
                .unwrap();
            let domains = bond_graph::node_domains(ast);
            let c = assign_causality(g);
            let d = bond_graph::layout_in_domains(g, &c, &domains);
            let name = format!("bondgraph_{}", g.name);
            check_boxes(&name, &bond_graph::text_boxes(&d), d.width, d.height);
            let svg = bond_graph::svg(&d);
            save(&name, &svg);
            // Left to right: the sources lie left of the graph's middle.
            let xs: Vec<f64> = d.nodes.iter().map(|n| n.x).collect();
            let mid = (xs.iter().cloned().fold(f64::INFINITY, f64::min)
                + xs.iter().cloned().fold(0.0, f64::max))
                / 2.0;
            let sources: Vec<f64> = d
                .nodes
                .iter()
                .filter(|n| matches!(g.nodes[n.node].kind, NodeKind::Se | NodeKind::Sf))
                .map(|n| n.x)
                .collect();
            if !sources.is_empty() {
                let first = sources.iter().cloned().fold(f64::INFINITY, f64::min);
                assert!(
                    first <= mid,
                    "{name}: the first source at x = {first}, the middle {mid}"
                );
            }
            for n in &d.nodes {
                if matches!(g.nodes[n.node].kind, NodeKind::Tf(_) | NodeKind::Gy(_)) {
                    assert!(
                        n.note
                            .as_deref()
                            .is_some_and(|s| s.starts_with("n = ") || s.starts_with("r = ")),
                        "{name}: {n:?} shows no modulus"
                    );
                }
            }
            if svg.contains("state p_") || svg.contains("state q_") {
                panic!("{name}: a state variable without its subscript");
            }
            let kinds: std::collections::BTreeSet<&String> = domains.values().collect();
            if kinds.len() > 1 {
                assert!(d.title.contains("parts"), "{name}: {}", d.title);
                assert!(!d.title.contains("domain)"), "{name}: {}", d.title);
            }
            drawn += 1;
        }
    }
    assert!(drawn >= 7, "{drawn} bond graphs");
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

/// The fit figure of `examples/fit_strut` (the data against the fit, magnitude in N s/m, phase
/// and relative error) passes the plot checks: text off the curves and the markers.
#[test]
fn plot_the_fit_figure_of_the_strut_is_free_of_collisions() {
    use cauer::fit::{self, CsvOverrides, FitOptions, OrderChoice};
    let text = std::fs::read_to_string("examples/fit_strut/strut.csv").unwrap();
    let data = fit::read_data("strut.csv", &text, CsvOverrides::default()).unwrap();
    let options = FitOptions {
        order: OrderChoice::Tolerance {
            tol: 0.02,
            max_order: 12,
        },
        ..FitOptions::default()
    };
    let result = fit::fit(&data, &options).unwrap();
    let fig = fit::figure::figure_in(&result, "N s/m");
    check("fit_strut", &fig);
    // Every panel names its quantity and unit.
    let titles: Vec<String> = fig.plots.iter().map(|p| p.y.title()).collect();
    assert_eq!(titles[0], "magnitude (N s/m)", "{titles:?}");
}

/// The geometry test itself fails on a label crossed by a curve, a label under a marker and a
/// label across the frame's edge (so that a clean figure means something).
#[test]
fn plot_geometry_collisions_are_found() {
    use cauer::plot::{Geometry, PixelBox, Segment, SegmentKind, TextBox, TextRole};
    let text = |x0: f64, y0: f64| TextBox {
        text: "label".into(),
        role: TextRole::PointLabel,
        x0,
        y0,
        x1: x0 + 30.0,
        y1: y0 + 12.0,
    };
    let base = Geometry {
        size: (200.0, 200.0),
        frames: vec![PixelBox::new(20.0, 20.0, 180.0, 180.0)],
        ..Geometry::default()
    };
    let clean = Geometry {
        texts: vec![text(50.0, 50.0)],
        ..base.clone()
    };
    assert!(clean.collisions().is_empty());
    let crossed = Geometry {
        segments: vec![Segment {
            a: (40.0, 40.0),
            b: (100.0, 70.0),
            kind: SegmentKind::Curve,
        }],
        ..clean.clone()
    };
    assert_eq!(crossed.collisions().len(), 1, "{:?}", crossed.collisions());
    let covered = Geometry {
        markers: vec![PixelBox::new(75.0, 58.0, 85.0, 68.0)],
        ..clean.clone()
    };
    assert_eq!(covered.collisions().len(), 1);
    let straddling = Geometry {
        texts: vec![text(165.0, 50.0)],
        ..base
    };
    assert_eq!(straddling.collisions().len(), 1);
}
