//! The `simulate` statement.

use crate::lang::ast::*;
use crate::lang::ast::{Step, StepKind};
use crate::lang::builtins::{self, Scenario};
use crate::lang::check::{hint_for, Checker};
use crate::lang::diagnostic::{closest, Diagnostic, DiagnosticKind};
use crate::model::figures;
use crate::number::format_f64;
use std::collections::BTreeMap;

use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

fn simulate(run: &mut Run<'_>, scenario: &crate::lang::ast::Ident) -> Result<StepOut, Fail> {
    use crate::sim::maneuver::{self, EmergencySurfacing, FullSweep, ManeuverConfig};
    use crate::sim::requirements;
    let Some((spec, _)) = builtins::scenario(&scenario.name) else {
        let names: Vec<&str> = builtins::SCENARIOS.iter().map(|s| s.name).collect();
        return Err(Fail::checkable(
            scenario.span,
            format!(
                "unknown scenario `{}`: use {}",
                scenario.name,
                names.join(", ")
            ),
        ));
    };
    let sc = match spec.id {
        Scenario::SeaState => return simulate_sea_state(run),
        Scenario::FullSweep => maneuver::Scenario::FullSweep(FullSweep::default()),
        Scenario::EmergencySurfacing => {
            maneuver::Scenario::EmergencySurfacing(EmergencySurfacing::default())
        }
    };
    let result = maneuver::run(&sc, &ManeuverConfig::default(), &mut |_| {})?;
    let table2 = requirements::compare_with_table2(&result);
    let mut text = format!(
        "{} (6-DOF submarine, Dormand-Prince 5(4)): {} s simulated\npeak actuator power {} kW, energy {} kJ, peak torque {} kN m\n",
        result.name,
        format_f64(result.duration_s, 4),
        format_f64(result.peak_power_w / 1e3, 4),
        format_f64(result.energy_j / 1e3, 4),
        format_f64(result.peak_torque_nm / 1e3, 4)
    );
    for c in &table2 {
        text.push_str(&format!(
            "  {}: cauer {} {}, report (table 2) {} {}, ratio {}\n",
            c.quantity,
            format_f64(c.ours, 4),
            c.unit,
            format_f64(c.report, 4),
            c.unit,
            format_f64(c.ratio, 3)
        ));
    }
    run.figure(&format!("{}.svg", result.name), || {
        Ok(figures::Rendered::of(crate::sim::figures::maneuver_plots(
            &result,
        )))
    });
    Ok(StepOut {
        summary: format!(
            "simulated `{}`: peak {} kW, {} kJ",
            spec.name,
            format_f64(result.peak_power_w / 1e3, 3),
            format_f64(result.energy_j / 1e3, 3)
        ),
        text,
        result: StepResult::Simulation(Box::new(SimulationResult {
            scenario: spec.name,
            duration_s: result.duration_s,
            peak_power_w: result.peak_power_w,
            energy_j: result.energy_j,
            peak_torque_nm: result.peak_torque_nm,
            table2,
        })),
    })
}

/// The sea-state comparison of actuator designs (report C.4-C.6) in a `.bg` run: the flagship
/// plant in the default sea (`cauer simulate sea-state` has the options), with design (a) the
/// run's own `Za` and design (c) its own `Zred` when the run has made them (else the report's
/// eq. 44 reconstruction and eq. 53), and design (b) the report's eq. 45 passive part.
fn simulate_sea_state(run: &mut Run<'_>) -> Result<StepOut, Fail> {
    use crate::plant::{BandReject, TransferFunction};
    use crate::sim::sea_state::{self, SeaState, SurfacePlant};
    let to_tf = |f: &Rf| {
        let g = f.map_f64();
        TransferFunction {
            num: g.num().descending(),
            den: g.den().descending(),
        }
    };
    let plant = SurfacePlant::flagship();
    let (za, za_from) = match run.functions.get("Za") {
        Some(f) => (to_tf(f), "this run's Za"),
        None => (
            plant.band_reject_actuator(&BandReject::flagship()),
            "Za reconstructed from eq. 39-44",
        ),
    };
    let (zred, zred_from) = match run.functions.get("Zred") {
        Some(f) => (to_tf(f), "this run's Zred"),
        None => (sea_state::report_reduced(), "eq. 53"),
    };
    let designs = sea_state::designs(za, sea_state::report_passive_part(), zred);
    let sea = SeaState::default();
    let mut results = Vec::new();
    for d in &designs {
        results.push(sea_state::simulate(&plant, d, &sea, &mut |_| {})?);
    }
    run.figure("sea-state.svg", || {
        Ok(figures::Rendered::of(crate::sim::figures::sea_state_plots(
            &results,
        )))
    });
    run.figure("sea-state-response.svg", || {
        Ok(figures::Rendered::of(crate::sim::figures::response_plots(
            &plant, &designs, &sea,
        )))
    });
    if let (Some(natural), Some(desired)) =
        (run.functions.get("natural").cloned(), run.desired.clone())
    {
        run.figure("sea-spectrum.svg", || {
            figures::sea_spectrum(&natural, &desired)
        });
    }
    let mut text = format!(
        "Pierson-Moskowitz sea, Hs = {} m, planes at {} m, u = {} m/s, {} s, seed {}; (a) uses {za_from}, (c) {zred_from}, (b) eq. 45\n",
        format_f64(sea.spectrum.hs, 3),
        sea.depth,
        sea.speed,
        sea.duration,
        sea.seed
    );
    text.push_str(&format!(
        "  {:38} {:>11} {:>11} {:>10} {:>10}\n",
        "design", "drawn (kJ)", "passive (kJ)", "rms (deg)", "max (deg)"
    ));
    for r in &results {
        text.push_str(&format!(
            "  {:38} {:>11} {:>11} {:>10} {:>10}\n",
            r.name,
            format_f64(r.energy_j / 1e3, 4),
            format_f64(r.passive_absorbed_j / 1e3, 4),
            format_f64(r.rms_angle_rad.to_degrees(), 3),
            format_f64(r.max_angle_rad.to_degrees(), 3)
        ));
    }
    let passive = results.iter().find(|r| r.key == "passive");
    let natural = results.iter().find(|r| r.key == "natural");
    let summary = match (passive, natural) {
        (Some(p), Some(n)) => format!(
            "sea state: the passive network draws {} kJ and cuts the rms surface angle from {} to {} deg",
            format_f64(p.energy_j / 1e3, 3),
            format_f64(n.rms_angle_rad.to_degrees(), 3),
            format_f64(p.rms_angle_rad.to_degrees(), 3)
        ),
        _ => "sea state simulated".into(),
    };
    let mut sources = BTreeMap::new();
    sources.insert("active", za_from);
    sources.insert("separated", "eq. 45");
    sources.insert("passive", zred_from);
    Ok(StepOut {
        summary,
        text,
        result: StepResult::SeaState(Box::new(SeaStateResult {
            sources,
            hs_m: sea.spectrum.hs,
            duration_s: sea.duration,
            seed: sea.seed,
            energy_j: results
                .iter()
                .map(|r| (r.key.clone(), r.energy_j))
                .collect(),
            rms_angle_deg: results
                .iter()
                .map(|r| (r.key.clone(), r.rms_angle_rad.to_degrees()))
                .collect(),
        })),
    })
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Simulate { scenario } = &step.kind else {
        return Err(Fail::wrong_statement(step));
    };
    simulate(run, scenario)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Simulate { scenario } = &step.kind {
        let _ = results;
        check_scenario(cx, scenario);
    }
}

pub(crate) fn check_scenario(cx: &mut Checker<'_>, scenario: &Ident) {
    if builtins::scenario(&scenario.name).is_some() {
        return;
    }
    let suggestion = closest(&scenario.name, builtins::SCENARIOS.iter().map(|s| s.name));
    let names: Vec<&str> = builtins::SCENARIOS.iter().map(|s| s.name).collect();
    cx.push(
        Diagnostic::new(
            DiagnosticKind::UnknownName {
                name: scenario.name.clone(),
                what: "scenario".into(),
                suggestion: suggestion.clone(),
            },
            scenario.span,
        )
        .with_hint(
            hint_for(&suggestion)
                .unwrap_or_else(|| format!("the scenarios are {}", names.join(", "))),
        ),
    );
}
