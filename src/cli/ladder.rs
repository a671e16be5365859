//! `cauer realize EXPR --two-port --source R1 --load R2 [--domain D] [--format text|json|spice]`
//! and `cauer realize --prototype FAMILY --order N [--ripple-db A] [--stop-db A] [--band B]
//! [--wc W | --w0 W --bandwidth B] --source R1 --load R2`: a transfer function `H = V2/Es` (or a
//! filter prototype) realized as a doubly terminated ladder
//! ([`cauer::realization::darlington`]) and printed ([`cauer::emit::ladder`]).

use super::realize::{domain_of, function_of, FormatArg, RealizeArgs};
use anyhow::{anyhow, bail};
use cauer::emit::ladder as emit;
use cauer::number::{parse_decimal, Rational};
use cauer::realization::darlington::prototype::{design_ladder, Band, Family, PrototypeSpec};
use cauer::realization::darlington::{darlington, FirstArm, Half, TwoPortOptions};
use clap::{Args, ValueEnum};

/// The half plane of the reflection zeros.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HalfArg {
    /// Minimum phase (Hurwitz) reflection numerator.
    Left,
    /// The mirror image.
    Right,
}

/// The first arm at the source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FirstArg {
    /// A shunt arm when possible.
    Auto,
    /// A series arm.
    Series,
    /// A shunt arm.
    Shunt,
}

/// The prototype family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FamilyArg {
    /// Maximally flat.
    Butterworth,
    /// Equal ripple in the passband.
    Chebyshev1,
    /// Equal ripple in the stopband.
    Chebyshev2,
    /// Equal ripple in both bands.
    Elliptic,
    /// Maximally flat delay.
    Bessel,
}

/// The band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BandArg {
    /// Low-pass (`--wc`).
    Lowpass,
    /// High-pass (`--wc`).
    Highpass,
    /// Band-pass (`--w0`, `--bandwidth`).
    Bandpass,
    /// Band-stop (`--w0`, `--bandwidth`).
    Bandstop,
}

/// The options of the two-port form of `cauer realize`.
#[derive(Args, Debug)]
pub struct TwoPortArgs {
    /// Realize EXPR as the transfer V2/Es of a doubly terminated ladder.
    #[arg(long = "two-port")]
    pub two_port: bool,
    /// The source resistance R1 (ohm, or the damper 1/c in a mechanical domain).
    #[arg(long)]
    pub source: Option<String>,
    /// The load resistance R2.
    #[arg(long)]
    pub load: Option<String>,
    /// The half plane of the reflection zeros that are off the axis.
    #[arg(long, value_enum)]
    pub reflection: Option<HalfArg>,
    /// The first arm at the source.
    #[arg(long, value_enum, default_value = "auto")]
    pub first: FirstArg,
    /// Design a filter prototype instead of giving EXPR.
    #[arg(long, value_enum)]
    pub prototype: Option<FamilyArg>,
    /// The prototype's order.
    #[arg(long)]
    pub order: Option<usize>,
    /// Passband ripple in dB (chebyshev1, elliptic).
    #[arg(long = "ripple-db", default_value = "0.5")]
    pub ripple_db: f64,
    /// Stopband attenuation in dB (chebyshev2, elliptic).
    #[arg(long = "stop-db", default_value = "40")]
    pub stop_db: f64,
    /// The band.
    #[arg(long, value_enum, default_value = "lowpass")]
    pub band: BandArg,
    /// The band edge (rad/s) of a low-pass or high-pass.
    #[arg(long, default_value = "1")]
    pub wc: String,
    /// The center (rad/s) of a band-pass or band-stop.
    #[arg(long)]
    pub w0: Option<String>,
    /// The bandwidth (rad/s) of a band-pass or band-stop.
    #[arg(long)]
    pub bandwidth: Option<String>,
}

fn value(text: &Option<String>, what: &str) -> anyhow::Result<Rational> {
    let t = text
        .as_ref()
        .ok_or_else(|| anyhow!("--{what} is required with --two-port and --prototype"))?;
    parse_decimal(t.trim()).map_err(|e| anyhow!("--{what}: {e}"))
}

/// Runs the two-port form of `cauer realize`.
pub fn run(args: &RealizeArgs) -> anyhow::Result<()> {
    let t = &args.two_port;
    let source = value(&t.source, "source")?;
    let load = value(&t.load, "load")?;
    let domain = domain_of(args)?;
    let options = TwoPortOptions {
        reflection_zeros: t.reflection.map(|h| match h {
            HalfArg::Left => Half::Left,
            HalfArg::Right => Half::Right,
        }),
        first: match t.first {
            FirstArg::Auto => FirstArm::Auto,
            FirstArg::Series => FirstArm::Series,
            FirstArg::Shunt => FirstArm::Shunt,
        },
    };
    let result = match t.prototype {
        None => {
            let h = function_of(args)?;
            darlington(&h, &source, &load, &options)?
        }
        Some(f) => {
            if args.expr.is_some() || args.num.is_some() {
                bail!("give either EXPR (with --two-port) or --prototype, not both");
            }
            let order = t
                .order
                .ok_or_else(|| anyhow!("--prototype needs --order N"))?;
            let spec = PrototypeSpec {
                family: match f {
                    FamilyArg::Butterworth => Family::Butterworth,
                    FamilyArg::Chebyshev1 => Family::Chebyshev1,
                    FamilyArg::Chebyshev2 => Family::Chebyshev2,
                    FamilyArg::Elliptic => Family::Elliptic,
                    FamilyArg::Bessel => Family::Bessel,
                },
                order,
                ripple_db: t.ripple_db,
                stop_db: t.stop_db,
            };
            let wc = parse_decimal(t.wc.trim()).map_err(|e| anyhow!("--wc: {e}"))?;
            let band = match t.band {
                BandArg::Lowpass => Band::Lowpass(wc),
                BandArg::Highpass => Band::Highpass(wc),
                b => {
                    let w0 = value(&t.w0, "w0")?;
                    let bandwidth = value(&t.bandwidth, "bandwidth")?;
                    let w0_squared = &w0 * &w0;
                    if b == BandArg::Bandpass {
                        Band::Bandpass {
                            w0_squared,
                            bandwidth,
                        }
                    } else {
                        Band::Bandstop {
                            w0_squared,
                            bandwidth,
                        }
                    }
                }
            };
            design_ladder(&spec, &band, &source, &load, &options)?
        }
    };
    let format = if args.json {
        FormatArg::Json
    } else {
        args.format
    };
    let out = match format {
        FormatArg::Text => emit::text(&result, &domain),
        FormatArg::Json => emit::json(&result, &domain),
        FormatArg::Spice => {
            let scale = result
                .transfer
                .poles()
                .iter()
                .map(|p| p.norm())
                .filter(|x| x.is_finite() && *x > 0.0)
                .fold(1.0f64, |a, b| if a == 1.0 { b } else { a.max(b) });
            let f0 = scale / (2.0 * std::f64::consts::PI);
            emit::spice(&result, &args.name, f0 / 100.0, f0 * 100.0)
        }
        other => bail!(
            "--format {:?} is not available for a two-port ladder yet (use text, json or spice)",
            other
        ),
    };
    super::common::out!("{out}");
    Ok(())
}
