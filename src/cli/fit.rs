//! `cauer fit FILE [--order N | --tol E] [--passive] [--realize FORM --domain D] [--json]
//! [--out DIR]`: fits a rational model to a measured frequency response (CSV or Touchstone),
//! assesses (and with `--passive` enforces) its passivity, and realizes a passive one-port.
//!
//! The JSON document holds `poles` (`[re, im]`), `function` (`num`, `den`, descending; one-ports),
//! `rms_error` and `max_error` (relative, over the data), `passivity` (`positive_real`, `test`),
//! the pole-residue `model`, the enforcement when it ran, and with `--realize` the `network` (the
//! document of `cauer realize --json`) and its deviation from the data. With `--out DIR` the
//! command writes `fit.svg` (magnitude, phase and error of the data against the fit) and `fit.csv`
//! (both, at full precision).

use super::common::{out, outln};
use super::realize::{AnalogyArg, DomainArg};
use anyhow::{anyhow, bail};
use cauer::domain::{Domain, ElectricalMapping, Frame};
use cauer::fit::{
    self, Asymptote, CsvOverrides, FitOptions, FrequencyUnit, OrderChoice, PairFormat, Parameter,
    StartingPoles, Weighting,
};
use cauer::number::format_f64;
use clap::{Args, ValueEnum};
use serde_json::{json, Value};
use std::path::PathBuf;

/// The weighting of the samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WeightArg {
    /// The data's weights, else 1/|H| for an immittance, uniform for S.
    Auto,
    /// Every sample weighs 1.
    Uniform,
    /// 1/|H| (relative error).
    Inverse,
    /// 1/sqrt|H|.
    InverseSqrt,
}

/// The behaviour at infinity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AsymptoteArg {
    /// Improper when |H| grows like w at the top of the band, else proper.
    Auto,
    /// No constant, no s term.
    StrictlyProper,
    /// A constant term.
    Proper,
    /// A constant and an s term.
    Improper,
}

/// The starting poles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StartArg {
    /// Complex pairs spread over the band.
    Complex,
    /// Real poles spread over the band.
    Real,
}

/// The unit of a CSV frequency column (overrides the header).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FreqUnitArg {
    /// Hertz.
    Hz,
    /// Radians per second.
    RadS,
}

/// The pair format of CSV columns (overrides the header).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PairArg {
    /// Real and imaginary parts.
    Ri,
    /// Magnitude and phase in degrees.
    Ma,
    /// Magnitude in dB and phase in degrees.
    Db,
}

/// What the data are (for CSV, whose header does not say).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ParameterArg {
    /// Impedance.
    Z,
    /// Admittance.
    Y,
    /// Scattering.
    S,
}

/// Arguments of `cauer fit`.
#[derive(Args, Debug)]
pub struct FitArgs {
    /// The data file: .csv (header f or w, then re,im / mag,phase_deg / mag_db,phase_deg) or
    /// Touchstone (.s1p, .s2p, .z1p, .y1p, ...).
    pub file: PathBuf,
    /// The number of poles.
    #[arg(long, conflicts_with = "tol")]
    pub order: Option<usize>,
    /// The relative rms error target: the lowest order that meets it (default 1e-3).
    #[arg(long)]
    pub tol: Option<f64>,
    /// The highest order tried with --tol.
    #[arg(long, default_value_t = fit::DEFAULT_MAX_ORDER)]
    pub max_order: usize,
    /// Enforce passivity (residue perturbation) when the fit is not passive.
    #[arg(long)]
    pub passive: bool,
    /// Realize the fitted one-port with this method (auto, foster1, foster2, cauer1, cauer2,
    /// ladder, brune, bott_duffin).
    #[arg(long, value_name = "FORM")]
    pub realize: Option<String>,
    /// The domain of the realization.
    #[arg(long, value_enum, default_value = "electrical")]
    pub domain: DomainArg,
    /// The electrical analogy.
    /// Without it, `Z_e = Z` (the data is taken as an electrical impedance).
    #[arg(long, value_enum)]
    pub analogy: Option<AnalogyArg>,
    /// The port's second terminal is the inertial frame (masses allowed there).
    #[arg(long)]
    pub grounded: bool,
    /// The weighting.
    #[arg(long, value_enum, default_value = "auto")]
    pub weighting: WeightArg,
    /// The behaviour at infinity.
    #[arg(long, value_enum, default_value = "auto")]
    pub asymptote: AsymptoteArg,
    /// The starting poles.
    #[arg(long, value_enum, default_value = "complex")]
    pub start: StartArg,
    /// The most pole relocations per order.
    #[arg(long, default_value_t = 50)]
    pub max_iterations: usize,
    /// CSV: the unit of the frequency column.
    #[arg(long, value_enum)]
    pub freq_unit: Option<FreqUnitArg>,
    /// CSV: the format of the value columns.
    #[arg(long, value_enum)]
    pub pair_format: Option<PairArg>,
    /// CSV: what the values are (default: treated as an immittance).
    #[arg(long, value_enum)]
    pub parameter: Option<ParameterArg>,
    /// Print one JSON document.
    #[arg(long)]
    pub json: bool,
    /// The unit of the data, for the figure's axis and the CSV headers (`N s/m`; default `Ohm`
    /// for impedance data, `S` for admittance data, else `1`).
    #[arg(long, requires = "out")]
    pub unit: Option<String>,
    /// Write fit.svg and fit.csv into this directory (created if needed).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// With --out: also write fit.png beside fit.svg (rendered in Rust with embedded fonts).
    /// Needs a build with the cargo feature `png` (`cargo build --release --features png`).
    #[arg(long, requires = "out")]
    pub png: bool,
}

fn options(args: &FitArgs) -> anyhow::Result<FitOptions> {
    let order = match (args.order, args.tol) {
        (Some(n), None) => OrderChoice::Fixed(n),
        (None, Some(t)) => OrderChoice::Tolerance {
            tol: t,
            max_order: args.max_order,
        },
        (None, None) => OrderChoice::Tolerance {
            tol: 1e-3,
            max_order: args.max_order,
        },
        (Some(_), Some(_)) => bail!("give --order or --tol, not both"),
    };
    Ok(FitOptions {
        order,
        start: match args.start {
            StartArg::Complex => StartingPoles::Complex,
            StartArg::Real => StartingPoles::Real,
        },
        weighting: match args.weighting {
            WeightArg::Auto => None,
            WeightArg::Uniform => Some(Weighting::Uniform),
            WeightArg::Inverse => Some(Weighting::InverseMagnitude),
            WeightArg::InverseSqrt => Some(Weighting::InverseSqrtMagnitude),
        },
        asymptote: match args.asymptote {
            AsymptoteArg::Auto => None,
            AsymptoteArg::StrictlyProper => Some(Asymptote::StrictlyProper),
            AsymptoteArg::Proper => Some(Asymptote::Proper),
            AsymptoteArg::Improper => Some(Asymptote::Improper),
        },
        max_iterations: args.max_iterations.max(1),
        enforce_passivity: args.passive,
        ..FitOptions::default()
    })
}

fn domain(args: &FitArgs) -> Domain {
    match args.domain {
        DomainArg::Electrical => Domain::Electrical {
            mapping: args
                .analogy
                .map_or(ElectricalMapping::Impedance, AnalogyArg::mapping),
        },
        DomainArg::Translational => Domain::Translational {
            frame: if args.grounded {
                Frame::Grounded
            } else {
                Frame::Floating
            },
        },
        DomainArg::Rotational => Domain::Rotational,
    }
}

/// Runs `cauer fit`.
pub fn run(args: &FitArgs) -> anyhow::Result<()> {
    super::common::require_png(args.png)?;
    let name = args.file.to_string_lossy().to_string();
    let text = super::common::read_data_file(&name, &args.file)?;
    let csv = CsvOverrides {
        frequency: args.freq_unit.map(|u| match u {
            FreqUnitArg::Hz => FrequencyUnit::Hz,
            FreqUnitArg::RadS => FrequencyUnit::RadPerSecond,
        }),
        format: args.pair_format.map(|p| match p {
            PairArg::Ri => PairFormat::RealImag,
            PairArg::Ma => PairFormat::MagPhase,
            PairArg::Db => PairFormat::DbPhase,
        }),
    };
    let mut data = fit::read_data(&name, &text, csv).map_err(|e| anyhow!("{name}: {e}"))?;
    let touchstone = fit::touchstone_extension(&name).is_some();
    if let Some(p) = args.parameter {
        let to = match p {
            ParameterArg::Z => Parameter::Z,
            ParameterArg::Y => Parameter::Y,
            ParameterArg::S => Parameter::S,
        };
        // A Touchstone file says what its values are: --parameter converts them (S <-> Z/Y
        // with the file's reference resistance). A CSV file does not: --parameter names them.
        data = if touchstone {
            fit::scattering::convert_data(&data, to).map_err(|e| anyhow!("{name}: {e}"))?
        } else {
            fit::FrequencyData {
                parameter: to,
                ..data
            }
        };
    }
    // Frequencies are reported in the file's unit (Touchstone's option line; a CSV in Hz when
    // --freq-unit hz says so), rad/s otherwise.
    let unit = if touchstone {
        fit::scattering::touchstone_unit(&text).unwrap_or(("GHz", 2.0 * std::f64::consts::PI * 1e9))
    } else if args.freq_unit == Some(FreqUnitArg::Hz) {
        ("Hz", 2.0 * std::f64::consts::PI)
    } else {
        ("rad/s", 1.0)
    };
    let in_unit = |w: f64| format!("{} {}", format_f64(w / unit.1, 6), unit.0);
    // The data's own passivity, before the fit: a fit is not to be blamed for the data.
    let data_passivity = fit::scattering::data_passivity(&data);
    let data_line = data_passivity_text(&data_passivity, &in_unit);
    if !args.json {
        outln!("{data_line}");
    }
    let opts = options(args)?;
    let result = fit::fit(&data, &opts).map_err(|e| anyhow!("{name}: {e}"))?;
    // The band of the data (from its first frequency, 0 with a DC sample), and each violation
    // of the model flagged when it lies outside it.
    let band = fit::scattering::DataBand::of(&data, unit.0, unit.1);
    let mut doc = fit::scattering::fit_document(&result, &data, &band);
    let (lo, hi) = (band.omega_lo, band.omega_hi);
    let outside = |w: f64| band.outside(w);
    let mut extrapolation_lines = Vec::new();
    for key in ["passivity", "passivity_before"] {
        let Some(assessment) = (match key {
            "passivity" => Some(&result.passivity),
            _ => result.passivity_before.as_ref(),
        }) else {
            continue;
        };
        for (i, v) in assessment.violations.iter().enumerate() {
            let flag = outside(v.omega_worst);
            if key == "passivity" {
                extrapolation_lines.push(format!(
                    "  violation {}: worst {} at {}{}",
                    i + 1,
                    format_f64(v.worst, 4),
                    in_unit(v.omega_worst),
                    if flag {
                        format!(
                            " -- outside the data band {}..{}: extrapolation, not a misfit of \
                             the data",
                            in_unit(lo),
                            in_unit(hi)
                        )
                    } else {
                        String::new()
                    }
                ));
            }
        }
    }
    let mut realized_text = None;
    if let Some(form) = &args.realize {
        let parsed = cauer::realization::Method::parse(form.trim())
            .map_err(|e| anyhow!("--realize: {e}"))?;
        if let Some(w) = &parsed.warning {
            eprintln!("warning: {w}");
        }
        let dom = domain(args);
        let r = fit::realize_fit(&result, parsed.value, &dom).map_err(|e| anyhow!("{e}"))?;
        let emitted = cauer::emit::Document {
            name: "Z",
            function: &r.function,
            realization: &r.realization,
            circuit: &r.circuit,
        };
        let network = cauer::emit::json::emit(&emitted);
        let obj = doc.as_object_mut().expect("an object");
        obj.insert("network".into(), network);
        obj.insert(
            "network_data_error".into(),
            json!({"rms_error": r.data_rms_error, "max_error": r.data_max_error}),
        );
        realized_text = Some(cauer::emit::text::emit(&emitted));
    }
    if let Some(dir) = &args.out {
        super::common::create_out_dir(dir)?;
        let unit = args
            .unit
            .clone()
            .unwrap_or_else(|| fit::figure::default_unit(result.parameter).to_string());
        let svg = fit::figure::figure_in(&result, &unit).to_svg();
        let mut written = super::common::write_svg(&dir.join("fit.svg"), &svg, args.png)?;
        let csv = dir.join("fit.csv");
        super::common::write_file(&csv, fit::figure::csv_in(&result, &unit).as_bytes())
            .map_err(|e| anyhow::anyhow!(e))?;
        written.push(csv);
        super::common::announce_written(&written);
    }
    if args.json {
        return super::common::print_json(&doc);
    }
    out!("{}", fit::render_text(&result));
    for line in extrapolation_lines {
        outln!("{line}");
    }
    if let Some(t) = realized_text {
        outln!("network:");
        out!("{t}");
        if let Some(e) = doc.get("network_data_error") {
            outln!(
                "network against the data: rms {} max {}",
                fmt(&e["rms_error"]),
                fmt(&e["max_error"])
            );
        }
    }
    Ok(())
}

/// The data's own passivity in one line, frequencies in the file's unit.
fn data_passivity_text(
    d: &fit::scattering::DataPassivity,
    in_unit: &dyn Fn(f64) -> String,
) -> String {
    let scattering = d.parameter == Parameter::S;
    if d.passive {
        return format!(
            "data: passive at every sample ({} at most {} at {})",
            d.measure,
            format_f64(d.worst_value, 6),
            in_unit(d.worst_omega)
        );
    }
    let what = if scattering {
        format!(
            "the largest singular value of S is {} at {} (smallest eigenvalue of I - S^H S = {})",
            format_f64(d.worst_value, 6),
            in_unit(d.worst_omega),
            format_f64(d.min_eigenvalue, 4)
        )
    } else {
        format!(
            "the smallest eigenvalue of the Hermitian part is {} at {}",
            format_f64(d.min_eigenvalue, 4),
            in_unit(d.worst_omega)
        )
    };
    format!(
        "data: NOT passive at {} of {} samples: {what}; a passive fit cannot match these samples",
        d.violating_samples,
        d.values.len()
    )
}

fn fmt(v: &Value) -> String {
    v.as_f64().map_or("-".into(), |x| format_f64(x, 4))
}
