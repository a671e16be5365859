//! `cauer realize EXPR --form ... --domain ... [--kt VALUE] [--format text|json|spice|dot|svg|bg|tikz]`:
//! realizes an impedance as a network, reads it in a domain and prints it.
//!
//! The impedance is an expression in `s` (`"(s^2+1)/(s*(s^2+2))"`), or descending coefficient
//! lists with `--num "a,b,c" --den "d,e"`. Decimal literals are exact (`0.7527` is `7527/10000`).
//! `--kt` puts the electrical network behind a motor gyrator (`Z_e = K_T^2 / Z`); without it the
//! electrical reading follows `--analogy` (force-voltage `Z_e = Z`, force-current `Z_e = 1/Z`).
//! `--grounded` says the port's second terminal is the inertial frame (masses allowed there).
//! With `--form auto` outside the plain electrical reading, realizations with coupled inductors are
//! not considered (they have no mechanical or dual counterpart).

use super::common::function_from_text;
use super::common::out;
use anyhow::{anyhow, bail};
use cauer::domain::{Domain, ElectricalMapping, Frame};
use cauer::emit;
use cauer::number::{parse_decimal, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::Method;
use clap::{Args, ValueEnum};

/// The physical domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DomainArg {
    /// Resistors, inductors, capacitors.
    Electrical,
    /// Dampers, springs, inerters (masses at a grounded port).
    Translational,
    /// Rotary dampers, torsion springs, rotary inerters.
    Rotational,
}

/// The electrical analogy (without `--kt`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AnalogyArg {
    /// `Z_e = Z` (the `.bg` option `analogy = force_voltage`).
    #[value(name = "force_voltage", alias = "force-voltage")]
    ForceVoltage,
    /// `Z_e = 1/Z` (the `.bg` option `analogy = force_current`).
    #[value(name = "force_current", alias = "force-current")]
    ForceCurrent,
}

impl AnalogyArg {
    /// The library's mapping of this analogy.
    pub fn mapping(self) -> ElectricalMapping {
        match self {
            AnalogyArg::ForceVoltage => ElectricalMapping::ForceVoltage,
            AnalogyArg::ForceCurrent => ElectricalMapping::Mobility,
        }
    }
}

/// The output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// An indented tree.
    Text,
    /// One JSON document.
    Json,
    /// A SPICE `.subckt`.
    Spice,
    /// Graphviz DOT.
    Dot,
    /// An SVG schematic.
    Svg,
    /// A `.bg` bond graph.
    Bg,
    /// A standalone LaTeX document (circuitikz).
    Tikz,
}

/// Arguments of `cauer realize`.
#[derive(Args, Debug)]
pub struct RealizeArgs {
    /// The impedance Z(s), e.g. "(1.702e5*s^2 + 2.192e6*s + 6.498e5)/(s^2 + 0.7527*s + 0.4306)".
    pub expr: Option<String>,
    /// Numerator coefficients, descending, comma separated (instead of EXPR).
    #[arg(long, allow_hyphen_values = true)]
    pub num: Option<String>,
    /// Denominator coefficients, descending, comma separated (instead of EXPR).
    #[arg(long, allow_hyphen_values = true)]
    pub den: Option<String>,
    /// The realization method: foster1, foster2, cauer1, cauer2, ladder, brune, bott_duffin or
    /// auto (the names of `methods::RealizationMethod::NAMES`, the same as in the `.bg` language; the old
    /// spelling `bott-duffin` is accepted with a warning).
    #[arg(long, default_value = "auto")]
    pub form: String,
    /// The physical domain.
    #[arg(long, value_enum, default_value = "electrical")]
    pub domain: DomainArg,
    /// The electrical analogy when no motor constant is given.
    /// Without it, `Z_e = Z` (the function is taken as an electrical impedance).
    #[arg(long, value_enum)]
    pub analogy: Option<AnalogyArg>,
    /// Motor (gyrator) constant K_T [N m/A]: the electrical network shows Z_e = K_T^2 / Z.
    #[arg(long)]
    pub kt: Option<String>,
    /// The port's second terminal is the inertial frame (translational: masses allowed there).
    #[arg(long)]
    pub grounded: bool,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: FormatArg,
    /// A name for the network (SPICE subcircuit, graph name).
    #[arg(long, default_value = "Z")]
    pub name: String,
    /// Print one JSON document (the same as `--format json`).
    #[arg(long)]
    pub json: bool,
    /// The two-port options (`--two-port`, `--source`, `--load`, `--prototype`, ...).
    #[command(flatten)]
    pub two_port: super::ladder::TwoPortArgs,
    /// With `--form minimal`: what ranks after the number of elements (inerters, reactive,
    /// springs, dampers, spread).
    #[arg(long)]
    pub prefer: Option<String>,
}

fn coefficients(text: &str, what: &str) -> anyhow::Result<Poly<Rational>> {
    let mut c = Vec::new();
    for (i, t) in text.split(',').enumerate() {
        let t = t.trim();
        c.push(
            parse_decimal(t).map_err(|e| anyhow!("--{what}: coefficient {} `{t}`: {e}", i + 1))?,
        );
    }
    Ok(Poly::from_descending(c))
}

/// The impedance (or, with `--two-port`, the transfer) from the arguments.
pub fn function_of(args: &RealizeArgs) -> anyhow::Result<RationalFunction<Rational>> {
    match (&args.expr, &args.num, &args.den) {
        (Some(e), None, None) => function_from_text(e, "<EXPR>"),
        (None, Some(n), Some(d)) => {
            let f = RationalFunction::new(coefficients(n, "num")?, coefficients(d, "den")?)
                .map_err(|e| anyhow!("{e}"))?;
            Ok(f)
        }
        (None, Some(_), None) | (None, None, Some(_)) => bail!("--num and --den go together"),
        (None, None, None) => bail!("give the impedance as EXPR or as --num and --den"),
        _ => bail!("give the impedance either as EXPR or as --num and --den, not both"),
    }
}

/// The domain from the arguments.
pub fn domain_of(args: &RealizeArgs) -> anyhow::Result<Domain> {
    let kt = match &args.kt {
        Some(t) => Some(parse_decimal(t.trim()).map_err(|e| anyhow!("--kt: {e}"))?),
        None => None,
    };
    Ok(match args.domain {
        DomainArg::Electrical => Domain::Electrical {
            mapping: match (kt, args.analogy) {
                (Some(kt), _) => ElectricalMapping::Motor { kt },
                (None, None) => ElectricalMapping::Impedance,
                (None, Some(a)) => a.mapping(),
            },
        },
        d => {
            if kt.is_some() {
                bail!("--kt applies to the electrical domain only");
            }
            match d {
                DomainArg::Translational => Domain::Translational {
                    frame: if args.grounded {
                        Frame::Grounded
                    } else {
                        Frame::Floating
                    },
                },
                _ => Domain::Rotational,
            }
        }
    })
}

/// Realizes `z` with `method`, reads it in `domain` and renders it in `format`. This is the step
/// `realize` of `cauer run` too.
pub fn render(
    z: &RationalFunction<Rational>,
    method: Method,
    domain: &Domain,
    format: FormatArg,
    name: &str,
) -> anyhow::Result<String> {
    Ok(emit::realize_and_render(
        z,
        method,
        domain,
        format.into(),
        name,
    )?)
}

impl From<FormatArg> for emit::Format {
    fn from(f: FormatArg) -> Self {
        match f {
            FormatArg::Text => emit::Format::Text,
            FormatArg::Json => emit::Format::Json,
            FormatArg::Spice => emit::Format::Spice,
            FormatArg::Dot => emit::Format::Dot,
            FormatArg::Svg => emit::Format::Svg,
            FormatArg::Bg => emit::Format::Bg,
            FormatArg::Tikz => emit::Format::Tikz,
        }
    }
}

/// Runs `cauer realize`.
pub fn run(args: &RealizeArgs) -> anyhow::Result<()> {
    if args.two_port.two_port || args.two_port.prototype.is_some() {
        return super::ladder::run(args);
    }
    let z = function_of(args)?;
    let domain = domain_of(args)?;
    let format = if args.json {
        FormatArg::Json
    } else {
        args.format
    };
    let parsed = Method::parse(args.form.trim()).map_err(|e| anyhow!("--form: {e}"))?;
    if let Some(w) = &parsed.warning {
        eprintln!("warning: {w}");
    }
    if parsed.value == Method::Minimal {
        return run_minimal(args, &z, &domain, format);
    }
    if args.prefer.is_some() {
        bail!("--prefer applies to --form minimal only");
    }
    let out = render(&z, parsed.value, &domain, format, &args.name)?;
    out!("{out}");
    Ok(())
}

/// `--form minimal`: the drawn network as in every form, and the search's alternatives (after
/// the text, or as the `minimal` member of the JSON document).
fn run_minimal(
    args: &RealizeArgs,
    z: &RationalFunction<Rational>,
    domain: &Domain,
    format: FormatArg,
) -> anyhow::Result<()> {
    use cauer::realization::minimal::{self, MinimalOptions, Prefer};
    let mut options = MinimalOptions::default();
    if let Some(p) = &args.prefer {
        options.prefer = Prefer::parse(p.trim()).map_err(|e| anyhow!("--prefer: {e}"))?;
    }
    let (realization, circuit, report) = cauer::domain::realize_minimal_in(z, &options, domain)?;
    let doc = emit::Document {
        name: &args.name,
        function: z,
        realization: &realization,
        circuit: &circuit,
    };
    let text = emit::render(&doc, format.into())?;
    match format {
        FormatArg::Text => out!("{text}\n{}", minimal::report_text(&report)),
        FormatArg::Json => {
            let mut v: serde_json::Value = serde_json::from_str(&text)?;
            if let Some(o) = v.as_object_mut() {
                o.insert("minimal".into(), serde_json::to_value(&report)?);
            }
            out!("{}\n", serde_json::to_string_pretty(&v)?);
        }
        _ => out!("{text}"),
    }
    Ok(())
}
