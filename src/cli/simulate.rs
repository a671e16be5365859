//! `cauer simulate SCENARIO`: the maneuvers of the 6-DOF model and the sea-state comparison.
//!
//! Prints a summary (or, with `--json`, one JSON document with the time series and the figures
//! of merit) and, with `--out DIR`, writes SVG plots there. A progress bar is drawn on stderr
//! only when stderr is a terminal.

use super::common::outln;
use cauer::plant::{BandReject, PiersonMoskowitz, TransferFunction};
use cauer::plot::Figure;
use cauer::sim::figures;
use cauer::sim::maneuver::{
    self, EmergencySurfacing, FullSweep, HingeLift, ManeuverConfig, ManeuverResult, Scenario,
};
use cauer::sim::requirements::{self, Comparison};
use cauer::sim::sea_state::{self, SeaState, SurfacePlant};
use serde_json::{json, Value};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// The scenarios.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScenarioName {
    /// Full sweep and hold of the stern planes (report figures 7-8).
    FullSweep,
    /// Emergency surfacing with ballast blow (report figures 9-10).
    EmergencySurfacing,
    /// Actuator designs in a Pierson-Moskowitz sea (report C.4-C.6).
    SeaState,
}

/// The lift behind the hinge moment of eq. 32.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LiftArg {
    /// Hoerner's slope of the flagship planes (A_s = 3 m^2).
    Hoerner,
    /// The lift implied by table 4's Z_ds.
    Table4,
}

/// Arguments of `cauer simulate`.
#[derive(clap::Args, Debug, Clone)]
pub struct SimulateArgs {
    /// The scenario to run.
    #[arg(value_enum)]
    pub scenario: ScenarioName,
    /// Directory for the SVG plots (created if missing).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// With --out: also write a PNG beside each SVG (rendered in Rust with embedded fonts).
    /// Needs a build with the cargo feature `png` (`cargo build --release --features png`).
    #[arg(long, requires = "out")]
    pub png: bool,
    /// Cruise speed, m/s.
    #[arg(long, default_value_t = 8.0)]
    pub speed: f64,
    /// Lift model of the hinge moment.
    #[arg(long, value_enum, default_value = "hoerner")]
    pub hinge_lift: LiftArg,
    /// Starting depth of a maneuver, m.
    #[arg(long, default_value_t = 150.0)]
    pub depth: f64,
    /// Hold time at each extreme of the full sweep, s (the run is 4 sweeps, 2 holds and a coast;
    /// its steps of 0.25 s and samples are limited by cauer::limits::MAX_SIMULATION_STEPS).
    #[arg(long, default_value_t = 10.0)]
    pub hold: f64,
    /// Blown buoyancy of the emergency surfacing as a fraction of the weight.
    #[arg(long, default_value_t = 0.05)]
    pub blow: f64,
    /// Pitch reference of the emergency surfacing, degrees.
    #[arg(long, default_value_t = 15.0)]
    pub pitch: f64,
    /// Mass budget of the storage for the Ragone selection, kg.
    #[arg(long, default_value_t = 2000.0)]
    pub mass_budget: f64,
    /// Interval of the stored samples, s.
    #[arg(long, default_value_t = 0.1)]
    pub sample_interval: f64,
    /// Sea state: Beaufort number (0-12); ignored when --hs is given.
    #[arg(long, default_value_t = 10)]
    pub beaufort: u32,
    /// Sea state: significant wave height, m.
    #[arg(long)]
    pub hs: Option<f64>,
    /// Sea state: seed of the random phases.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Sea state: length of the run, s.
    #[arg(long, default_value_t = 600.0)]
    pub duration: f64,
    /// Sea state: depth of the planes, m.
    #[arg(long, default_value_t = 20.0)]
    pub plane_depth: f64,
    /// Sea state: number of wave components.
    #[arg(long, default_value_t = 200)]
    pub components: usize,
    /// Sea state: the actuator impedance Za as `NUM/DEN`, comma-separated coefficients in
    /// descending powers (default: Zp (1/BR - 1) of the flagship in f64).
    #[arg(long, value_name = "NUM/DEN")]
    pub za: Option<String>,
    /// Sea state: the passive part of design (b) as `NUM/DEN` (default: eq. 45).
    #[arg(long, value_name = "NUM/DEN")]
    pub passive: Option<String>,
    /// Sea state: the passive network of design (c) as `NUM/DEN` (default: Zred of eq. 53).
    #[arg(long, value_name = "NUM/DEN")]
    pub zred: Option<String>,
}

/// Parses `n_k,...,n_0/d_m,...,d_0` into a transfer function.
fn parse_tf(flag: &str, text: &str) -> anyhow::Result<TransferFunction> {
    let (num, den) = text.split_once('/').ok_or_else(|| {
        anyhow::anyhow!("--{flag} must be NUM/DEN with comma-separated coefficients, got `{text}`")
    })?;
    let coeffs = |part: &str| -> anyhow::Result<Vec<f64>> {
        part.split(',')
            .map(|c| {
                let c = c.trim();
                c.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| anyhow::anyhow!("--{flag}: `{c}` is not a finite number"))
            })
            .collect()
    };
    let tf = TransferFunction::new(coeffs(num)?, coeffs(den)?)
        .map_err(|e| anyhow::anyhow!("--{flag}: {e}"))?;
    if !tf.is_proper() {
        anyhow::bail!(
            "--{flag}: numerator degree {} exceeds denominator degree {}",
            tf.num_degree(),
            tf.den_degree()
        );
    }
    Ok(tf)
}

/// A progress bar on stderr, drawn only when stderr is a terminal.
struct Progress {
    enabled: bool,
    label: String,
    last: i64,
}

impl Progress {
    fn new(label: &str) -> Self {
        Progress {
            enabled: std::io::stderr().is_terminal(),
            label: label.to_string(),
            last: -1,
        }
    }

    fn update(&mut self, fraction: f64) {
        if !self.enabled {
            return;
        }
        let pct = (fraction.clamp(0.0, 1.0) * 100.0).floor() as i64;
        if pct == self.last {
            return;
        }
        self.last = pct;
        let filled = (pct / 4) as usize;
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r{} [{}{}] {:3}%",
            self.label,
            "#".repeat(filled),
            " ".repeat(25 - filled),
            pct
        );
        let _ = err.flush();
    }

    fn finish(&mut self) {
        if self.enabled && self.last >= 0 {
            let _ = writeln!(std::io::stderr());
        }
    }
}

fn check_positive(name: &str, v: f64) -> anyhow::Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        anyhow::bail!("--{name} must be a finite number > 0, got {v}")
    }
}

/// Runs `cauer simulate`.
pub fn run(args: &SimulateArgs) -> anyhow::Result<()> {
    super::common::require_png(args.png)?;
    check_positive("speed", args.speed)?;
    check_positive("sample-interval", args.sample_interval)?;
    check_positive("mass-budget", args.mass_budget)?;
    if let Some(dir) = &args.out {
        super::common::create_out_dir(dir)?;
    }
    match args.scenario {
        ScenarioName::FullSweep | ScenarioName::EmergencySurfacing => run_maneuver(args),
        ScenarioName::SeaState => run_sea_state(args),
    }
}

/// Writes a figure as `STEM.svg` (with `STEM.png` when asked) and the numbers behind it as
/// `STEM.csv` (units in every column header); returns the paths written.
fn write_figure(
    dir: &Path,
    stem: &str,
    figure: &Figure,
    png: bool,
) -> anyhow::Result<Vec<PathBuf>> {
    let mut written =
        super::common::write_svg(&dir.join(format!("{stem}.svg")), &figure.to_svg(), png)?;
    let csv = dir.join(format!("{stem}.csv"));
    super::common::write_file(&csv, figure.to_csv().as_bytes())
        .map_err(|why| super::common::CliError(format!("error: {why}")))?;
    written.push(csv);
    Ok(written)
}

fn run_maneuver(args: &SimulateArgs) -> anyhow::Result<()> {
    check_positive("depth", args.depth)?;
    let scenario = match args.scenario {
        ScenarioName::FullSweep => {
            if !(args.hold.is_finite() && args.hold >= 0.0) {
                anyhow::bail!("--hold must be a finite number >= 0, got {}", args.hold);
            }
            Scenario::FullSweep(FullSweep {
                speed: args.speed,
                depth: args.depth,
                hold: args.hold,
                ..FullSweep::default()
            })
        }
        _ => {
            if !(args.blow.is_finite() && args.blow > 0.0 && args.blow < 1.0) {
                anyhow::bail!("--blow must be in (0, 1), got {}", args.blow);
            }
            if !(args.pitch.is_finite() && args.pitch.abs() < 60.0) {
                anyhow::bail!("--pitch must be within +-60 degrees, got {}", args.pitch);
            }
            Scenario::EmergencySurfacing(EmergencySurfacing {
                speed: args.speed,
                depth: args.depth,
                blow_fraction: args.blow,
                pitch_reference: args.pitch.to_radians(),
                ..EmergencySurfacing::default()
            })
        }
    };
    let mut config = ManeuverConfig {
        sample_interval: args.sample_interval,
        ..ManeuverConfig::default()
    };
    if args.hinge_lift == LiftArg::Table4 {
        config.actuator.lift = HingeLift::table4();
    }
    let mut bar = Progress::new(scenario.name());
    let start = std::time::Instant::now();
    let result = maneuver::run(&scenario, &config, &mut |f| bar.update(f));
    let wall = start.elapsed().as_secs_f64();
    bar.finish();
    let result = result?;
    let table2 = requirements::compare_with_table2(&result);
    let storage = requirements::storage_requirement(&[result.energy_j]);
    let sizing = requirements::ragone_selection(storage, result.peak_power_w, args.mass_budget);
    let mut files = Vec::new();
    if let Some(dir) = &args.out {
        files.extend(write_figure(
            dir,
            result.name,
            &figures::maneuver_plots(&result),
            args.png,
        )?);
        files.extend(write_figure(
            dir,
            &format!("{}-ragone", result.name),
            &figures::ragone_plots(storage, result.peak_power_w, args.mass_budget, &sizing),
            args.png,
        )?);
        super::common::announce_written(&files);
    }
    if args.json {
        let mut doc = maneuver_json(args, &result, &table2, storage, &sizing, &files);
        doc["wall_time_s"] = json!(wall);
        outln!("{}", serde_json::to_string(&doc)?);
    } else {
        print_maneuver(args, &result, &table2, storage, &sizing)?;
        outln!(
            "  {:.1} s simulated in {:.2} ms of wall time ({:.0} times real time)",
            result.duration_s,
            wall * 1e3,
            result.duration_s / wall.max(1e-9)
        );
    }
    Ok(())
}

fn maneuver_json(
    args: &SimulateArgs,
    r: &ManeuverResult,
    table2: &[Comparison],
    storage: f64,
    sizing: &[requirements::Sizing],
    files: &[PathBuf],
) -> Value {
    let col =
        |f: &dyn Fn(&maneuver::Sample) -> f64| -> Vec<f64> { r.samples.iter().map(f).collect() };
    json!({
        "scenario": r.name,
        "hinge_lift": format!("{:?}", args.hinge_lift).to_lowercase(),
        "speed_m_s": args.speed,
        "peak_power_w": r.peak_power_w,
        "peak_motoring_w": r.peak_motoring_w,
        "peak_regenerating_w": r.peak_regenerating_w,
        "peak_torque_nm": r.peak_torque_nm,
        "energy_j": r.energy_j,
        "net_energy_j": r.net_energy_j,
        "duration_s": r.duration_s,
        "surfaced_at_s": r.surfaced_at_s,
        "steps": {"accepted": r.stats.accepted, "rejected": r.stats.rejected, "evaluations": r.stats.evaluations},
        "table2": table2,
        "storage_requirement_j": storage,
        "ragone": sizing,
        "files": files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
        "time_series": {
            "t_s": col(&|s| s.t),
            "depth_m": col(&|s| s.depth),
            "pitch_rad": col(&|s| s.pitch),
            "surge_m_s": col(&|s| s.surge),
            "heave_m_s": col(&|s| s.heave),
            "pitch_rate_rad_s": col(&|s| s.pitch_rate),
            "command_rad": col(&|s| s.command),
            "stern_rad": col(&|s| s.stern),
            "stern_rate_rad_s": col(&|s| s.stern_rate),
            "torque_nm": col(&|s| s.torque),
            "power_w": col(&|s| s.power),
            "energy_j": col(&|s| s.energy),
            "net_energy_j": col(&|s| s.net_energy),
            "ballast_n": col(&|s| s.ballast),
        }
    })
}

fn print_maneuver(
    args: &SimulateArgs,
    r: &ManeuverResult,
    table2: &[Comparison],
    storage: f64,
    sizing: &[requirements::Sizing],
) -> anyhow::Result<()> {
    outln!(
        "{} at {} m/s, hinge lift {:?}: {:.1} s simulated in {} steps ({} rejected)",
        r.name,
        args.speed,
        args.hinge_lift,
        r.duration_s,
        r.stats.accepted,
        r.stats.rejected
    );
    if let Some(t) = r.surfaced_at_s {
        outln!("  surfaced at t = {t:.2} s");
    }
    outln!(
        "  peak torque          {:12.1} kN m",
        r.peak_torque_nm / 1e3
    );
    outln!(
        "  peak power |P|       {:12.2} kW (motoring {:.2}, regenerating {:.2})",
        r.peak_power_w / 1e3,
        r.peak_motoring_w / 1e3,
        r.peak_regenerating_w / 1e3
    );
    outln!(
        "  energy drawn         {:12.2} kJ (net {:.2} kJ)",
        r.energy_j / 1e3,
        r.net_energy_j / 1e3
    );
    outln!("  table 2 (report)         report         ours      ratio");
    for c in table2 {
        let (scale, unit) = if c.unit == "W" {
            (1e3, "kW")
        } else {
            (1e3, "kJ")
        };
        outln!(
            "  {:28} {:9.1} {unit} {:9.2} {unit} {:8.3}",
            c.quantity,
            c.report / scale,
            c.ours / scale,
            c.ratio
        );
    }
    outln!(
        "  storage (5 x energy) {:12.1} kJ (report, from table 2: 2465 kJ)",
        storage / 1e3
    );
    outln!(
        "  Ragone selection for {:.1} kJ at {:.2} kW, budget {} kg:",
        storage / 1e3,
        r.peak_power_w / 1e3,
        args.mass_budget
    );
    for s in sizing {
        outln!(
            "    {:28} {:10.1} kg {:10.1} L  {:?}-limited{}",
            s.technology.name,
            s.mass_kg,
            s.volume_l,
            s.limited_by,
            if s.feasible { "" } else { "  (over budget)" }
        );
    }
    Ok(())
}

fn run_sea_state(args: &SimulateArgs) -> anyhow::Result<()> {
    check_positive("duration", args.duration)?;
    if !(args.plane_depth.is_finite() && args.plane_depth >= 0.0) {
        anyhow::bail!(
            "--plane-depth must be a finite number >= 0, got {}",
            args.plane_depth
        );
    }
    if args.components == 0 || args.components > 100_000 {
        anyhow::bail!(
            "--components must be in 1..=100000, got {}",
            args.components
        );
    }
    let spectrum = match args.hs {
        Some(hs) => PiersonMoskowitz::new(hs, cauer::plant::ocean::G)?,
        None => PiersonMoskowitz::from_beaufort(args.beaufort)?,
    };
    let sea = SeaState {
        spectrum,
        depth: args.plane_depth,
        speed: args.speed,
        components: args.components,
        seed: args.seed,
        duration: args.duration,
        ramp: (args.duration / 10.0).min(60.0),
        sample_interval: args.sample_interval.max(0.5),
        ..SeaState::default()
    };
    let mut plant = SurfacePlant::flagship();
    plant.stiffness = cauer::plant::ControlSurface::flagship()
        .at_speed(args.speed)
        .stiffness();
    let za = match &args.za {
        Some(t) => parse_tf("za", t)?,
        None => plant.band_reject_actuator(&BandReject::flagship()),
    };
    let passive = match &args.passive {
        Some(t) => parse_tf("passive", t)?,
        None => sea_state::report_passive_part(),
    };
    let zred = match &args.zred {
        Some(t) => parse_tf("zred", t)?,
        None => sea_state::report_reduced(),
    };
    let designs = sea_state::designs(za, passive, zred);
    let mut results = Vec::new();
    for d in &designs {
        let mut bar = Progress::new(&d.name);
        let r = sea_state::simulate(&plant, d, &sea, &mut |f| bar.update(f));
        bar.finish();
        results.push(r?);
    }
    let mut files = Vec::new();
    if let Some(dir) = &args.out {
        files.extend(write_figure(
            dir,
            "sea-state",
            &figures::sea_state_plots(&results),
            args.png,
        )?);
        files.extend(write_figure(
            dir,
            "sea-state-response",
            &figures::response_plots(&plant, &designs, &sea),
            args.png,
        )?);
        super::common::announce_written(&files);
    }
    if args.json {
        let energy: serde_json::Map<String, Value> = results
            .iter()
            .map(|r| (r.key.clone(), json!(r.energy_j)))
            .collect();
        let doc = json!({
            "scenario": "sea-state",
            "hs_m": sea.spectrum.hs,
            "plane_depth_m": sea.depth,
            "speed_m_s": sea.speed,
            "seed": sea.seed,
            "duration_s": sea.duration,
            "stiffness_nm_rad": plant.stiffness,
            "energy_j": energy,
            "designs": results,
            "files": files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
        });
        outln!("{}", serde_json::to_string(&doc)?);
    } else {
        outln!(
            "sea state: Hs = {} m, planes at {} m, u = {} m/s, {} s, seed {}",
            sea.spectrum.hs,
            sea.depth,
            sea.speed,
            sea.duration,
            sea.seed
        );
        outln!(
            "  {:38} {:>12} {:>12} {:>12} {:>10} {:>10}",
            "design",
            "drawn (kJ)",
            "net (kJ)",
            "passive (kJ)",
            "rms (deg)",
            "max (deg)"
        );
        for r in &results {
            outln!(
                "  {:38} {:12.3} {:12.3} {:12.3} {:10.3} {:10.3}",
                r.name,
                r.energy_j / 1e3,
                r.net_motor_energy_j / 1e3,
                r.passive_absorbed_j / 1e3,
                r.rms_angle_rad.to_degrees(),
                r.max_angle_rad.to_degrees()
            );
        }
    }
    Ok(())
}
