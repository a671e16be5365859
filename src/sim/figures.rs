//! SVG figures of the simulations (figures 7-10, 12-13 of the report in spirit): pure functions
//! from results to SVG text, drawn with [`crate::plot`]. Writing them to files is the CLI's job.
//!
//! # References
//! - Report figures 7-10 (maneuver time histories), 12 (Pierson-Moskowitz against the plant
//!   response) and 13 (Ragone chart).

use super::maneuver::ManeuverResult;
use super::requirements::{technologies, Sizing};
use super::sea_state::{Design, DesignResult, SeaState, SurfacePlant};
use crate::plant::ocean::SEA_STATE_BAND;
use crate::plot::{Axis, Dash, Figure, LegendPosition, Marker, Plot, Series};
use num_complex::Complex64;

/// Degrees per radian.
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Time histories of a maneuver: planes, pitch, surge, depth, torque, power and energy, one
/// panel per quantity over one shared time axis, labelled once under the bottom panel (render
/// with [`Figure::to_svg`], export with [`Figure::to_csv`]). Depth is drawn downwards. A quantity
/// that stays exactly zero through the maneuver gets no panel; the top panel's title names it.
pub fn maneuver_plots(r: &ManeuverResult) -> Figure {
    let t: Vec<f64> = r.samples.iter().map(|s| s.t).collect();
    let col = |f: &dyn Fn(&super::maneuver::Sample) -> f64| -> Vec<f64> {
        r.samples.iter().map(f).collect()
    };
    let time = || Axis::linear("time", "s");
    let h = 250.0;
    let panel =
        |title: &str, axis: Axis| Plot::new(title).size(760.0, h).x_axis(time()).y_axis(axis);
    let planes = panel("stern planes", Axis::linear("deflection", "deg"))
        .series(Series::line("command", t.clone(), col(&|s| s.command * DEG)).dash(Dash::Dashed))
        .series(Series::line("angle", t.clone(), col(&|s| s.stern * DEG)).dash(Dash::Solid));
    // One panel per unit: pitch (deg) and surge (m/s) apart, so that neither is a flat line.
    let pitch = panel("pitch angle", Axis::linear("pitch", "deg")).series(Series::line(
        "pitch",
        t.clone(),
        col(&|s| s.pitch * DEG),
    ));
    let surge = panel("surge speed", Axis::linear("surge", "m/s")).series(Series::line(
        "surge",
        t.clone(),
        col(&|s| s.surge),
    ));
    let depth = panel("depth (downwards)", Axis::linear("depth", "m").reversed())
        .series(Series::line("depth", t.clone(), col(&|s| s.depth)));
    let torque = panel("actuator torque", Axis::linear("torque", "kN m")).series(Series::line(
        "torque",
        t.clone(),
        col(&|s| s.torque / 1e3),
    ));
    let power = panel(
        &format!("actuator power (peak {:.1} kW)", r.peak_power_w / 1e3),
        Axis::linear("power", "kW"),
    )
    .series(Series::line("power", t.clone(), col(&|s| s.power / 1e3)));
    let energy = panel(
        &format!("actuator energy ({:.1} kJ drawn)", r.energy_j / 1e3),
        Axis::linear("energy", "kJ"),
    )
    .series(Series::line(
        "energy drawn",
        t.clone(),
        col(&|s| s.energy / 1e3),
    ))
    .series(Series::line("net energy", t, col(&|s| s.net_energy / 1e3)));
    let (mut kept, zero): (Vec<Plot>, Vec<Plot>) =
        [planes, pitch, surge, depth, torque, power, energy]
            .into_iter()
            .partition(|p| p.series.iter().any(|s| s.ys.iter().any(|v| *v != 0.0)));
    let mut title = format!(
        "{}: {}",
        r.name,
        kept.first().map_or("", |p| p.title.as_str())
    );
    if !zero.is_empty() {
        let names: Vec<&str> = zero.iter().map(|p| p.y.label.as_str()).collect();
        title.push_str(&format!(
            " ({} zero throughout, not drawn)",
            names.join(" and ")
        ));
    }
    if let Some(first) = kept.first_mut() {
        first.title = title;
    }
    Figure::shared_x(kept)
}

/// The Ragone chart (figure 13) with the requirement at the mass budget marked.
pub fn ragone_plots(energy_j: f64, power_w: f64, mass_budget_kg: f64, sizing: &[Sizing]) -> Figure {
    let tech = technologies();
    let names: Vec<String> = tech
        .iter()
        .map(|t| {
            let feasible = sizing
                .iter()
                .find(|s| s.technology.name == t.name)
                .map(|s| s.feasible)
                .unwrap_or(false);
            if feasible {
                format!("{} (ok)", t.name)
            } else {
                t.name.to_string()
            }
        })
        .collect();
    let e_req = energy_j / 3600.0 / mass_budget_kg;
    let p_req = power_w / mass_budget_kg;
    // The line p = (P/E) e: devices above it can deliver the power at the stored energy.
    let ratio = p_req / e_req;
    // The axes run over the technologies (0.01 .. 1000 Wh/kg, 1 .. 1e6 W/kg) and down to a decade
    // that holds the requirement with room for its marker.
    let below = |v: f64, lo: f64| {
        if v.is_finite() && v > 0.0 {
            lo.min(10f64.powf((v / 2.0).log10().floor()))
        } else {
            lo
        }
    };
    let (e_lo, p_lo) = (below(e_req, 0.01), below(p_req, 1.0));
    // The P/E line starts where it enters the frame (no clip mark at the frame's bottom).
    let e_start = if ratio.is_finite() && ratio > 0.0 {
        e_lo.max(p_lo / ratio).min(1000.0)
    } else {
        e_lo
    };
    let es = vec![e_start, 1000.0];
    let plot = Plot::new(&format!(
        "Ragone chart: store {:.0} kJ (5 times the maneuver's energy, section 4.1) and deliver {:.1} kW within {:.0} kg",
        energy_j / 1e3,
        power_w / 1e3,
        mass_budget_kg
    ))
    .size(760.0, 520.0)
    .x_axis(Axis::log("specific energy", "Wh/kg").range(e_lo, 1000.0))
    .y_axis(Axis::log("specific power", "W/kg").range(p_lo, 1e6))
    .legend(LegendPosition::BottomRight)
    .series(
        Series::scatter(
            "technologies",
            tech.iter().map(|t| t.specific_energy_wh_kg).collect(),
            tech.iter().map(|t| t.specific_power_w_kg).collect(),
        )
        .labels(&names),
    )
    .series(
        Series::line(
            "required P/E ratio",
            es.clone(),
            es.iter().map(|e| e * ratio).collect(),
        )
        .dash(Dash::Dotted)
        .colour("#555"),
    )
    .series(
        Series::scatter("requirement at mass budget", vec![e_req], vec![p_req])
            .marker(Marker::Cross)
            .colour("black"),
    )
    .vline(e_req, "minimum specific energy")
    .hline(p_req, "minimum specific power");
    Figure::stack(vec![plot])
}

/// Surface-angle and motor-power histories of the sea-state designs: one panel per design for
/// each quantity, on shared ranges, so that designs whose traces overlap can be told apart. A
/// design whose trace is zero throughout (a design without a motor draws no power) gets no
/// panel; the quantity's first panel names it.
pub fn sea_state_plots(results: &[DesignResult]) -> Figure {
    let range = |f: &dyn Fn(&DesignResult) -> Vec<f64>| -> (f64, f64) {
        let (mut lo, mut hi) = (0.0f64, 0.0f64);
        for r in results {
            for v in f(r) {
                if v.is_finite() {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        let pad = 0.05 * (hi - lo).max(1e-12);
        (lo - pad, hi + pad)
    };
    let angles = |r: &DesignResult| r.trace.angle.iter().map(|a| a * DEG).collect::<Vec<f64>>();
    let powers = |r: &DesignResult| {
        r.trace
            .motor_power
            .iter()
            .map(|p| p / 1e3)
            .collect::<Vec<f64>>()
    };
    // One panel a design for each quantity, every panel of a quantity on one range.
    type Values<'a> = &'a dyn Fn(&DesignResult) -> Vec<f64>;
    let quantities: [(&str, &str, &str, Values); 2] = [
        (
            "surface angle in a Pierson-Moskowitz sea",
            "angle",
            "deg",
            &angles,
        ),
        ("motor power", "power", "kW", &powers),
    ];
    let mut panels = Vec::new();
    for (heading, quantity, unit, values) in quantities {
        let (lo, hi) = range(values);
        // Three or four ticks a panel (a 190-pixel panel has no room for more).
        let step = tick_step((hi - lo) / 3.0);
        // A design whose trace is zero throughout (no motor: no power) gets no panel; the
        // quantity's first panel names it.
        let (kept, zero): (Vec<_>, Vec<_>) = results
            .iter()
            .enumerate()
            .partition(|(_, r)| values(r).iter().any(|v| *v != 0.0));
        let note = if zero.is_empty() {
            String::new()
        } else {
            let names: Vec<&str> = zero.iter().map(|(_, r)| r.name.as_str()).collect();
            format!(" ({} zero throughout, not drawn)", names.join(" and "))
        };
        for (n, &(k, r)) in kept.iter().enumerate() {
            let title = if n == 0 {
                format!("{heading}{note}: {}", r.name)
            } else {
                r.name.clone()
            };
            panels.push(
                Plot::new(&title)
                    .size(760.0, 190.0)
                    .x_axis(Axis::linear("time", "s"))
                    .y_axis(Axis::linear(quantity, unit).range(lo, hi).step(step))
                    .legend(LegendPosition::Hidden)
                    .series(
                        Series::line(&r.name, r.trace.t.clone(), values(r))
                            .colour(COLOURS[k % COLOURS.len()]),
                    ),
            );
        }
    }
    Figure::shared_x(panels)
}

/// The 1, 2 or 5 times a power of ten nearest above `span` (a tick step).
fn tick_step(span: f64) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(span.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&v| v >= span * 0.999)
        .unwrap_or(10.0 * p)
}

/// Colours of the designs, in order.
const COLOURS: [&str; 5] = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"];

/// Surface rate per disturbance torque `|1/(Zp + Za)|` for each design, and the disturbance
/// spectrum, over the sea-state band (figures 11-12 and 32 in spirit).
pub fn response_plots(plant: &SurfacePlant, designs: &[Design], sea: &SeaState) -> Figure {
    let w: Vec<f64> = (0..300)
        .map(|k| 10f64.powf(-2.0 + 3.5 * k as f64 / 299.0))
        .collect();
    let zp = plant.impedance();
    let mut mag = Plot::new("surface rate per disturbance torque |1/(Zp + Za)|")
        .size(760.0, 340.0)
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("magnitude", "rad/(N m s)"))
        .band(SEA_STATE_BAND.0, SEA_STATE_BAND.1, "sea-state band");
    for d in designs {
        let ys = w
            .iter()
            .map(|&w| {
                let s = Complex64::new(0.0, w);
                (1.0 / (zp.eval(s) + d.eval(s))).norm()
            })
            .collect();
        let k = mag.series.len();
        mag = mag.series(
            Series::line(&d.name, w.clone(), ys)
                .colour(COLOURS[k % COLOURS.len()])
                .dash([Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted][k % 4]),
        );
    }
    let spectrum = Plot::new(&format!(
        "Pierson-Moskowitz spectrum, Hs = {} m",
        sea.spectrum.hs
    ))
    .size(760.0, 300.0)
    .x_axis(Axis::log("frequency", "rad/s"))
    .y_axis(Axis::linear("S", "m^2 s"))
    .band(SEA_STATE_BAND.0, SEA_STATE_BAND.1, "sea-state band")
    .series(Series::line(
        "S(w)",
        w.clone(),
        w.iter().map(|&w| sea.spectrum.density(w)).collect(),
    ));
    Figure::stack(vec![mag, spectrum])
}

/// [`maneuver_plots`] as an SVG document.
pub fn maneuver_figure(r: &ManeuverResult) -> String {
    maneuver_plots(r).to_svg()
}

/// [`ragone_plots`] as an SVG document.
pub fn ragone_figure(
    energy_j: f64,
    power_w: f64,
    mass_budget_kg: f64,
    sizing: &[Sizing],
) -> String {
    ragone_plots(energy_j, power_w, mass_budget_kg, sizing).to_svg()
}

/// [`sea_state_plots`] as an SVG document.
pub fn sea_state_figure(results: &[DesignResult]) -> String {
    sea_state_plots(results).to_svg()
}

/// [`response_plots`] as an SVG document.
pub fn response_figure(plant: &SurfacePlant, designs: &[Design], sea: &SeaState) -> String {
    response_plots(plant, designs, sea).to_svg()
}
