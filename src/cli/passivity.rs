//! `cauer passivity EXPR`, `cauer pfe EXPR` and `cauer synthesize`: the positive-real test with
//! its certificate, the partial-fraction expansion with the passive/active split, and the exact
//! synthesis of an unknown chain element (the flagship by default).

use super::common::{function_from_text, print_json, CliError, ExitWith};
use super::common::{out, outln};
use super::tf::function_json;
use cauer::lang::section::SectionKind;
use cauer::number::{format_f64, rational_to_f64, Rational};
use cauer::passivity::render::{poly_in_x_text, report_text};
use cauer::passivity::{is_positive_real, is_positive_real_f64, is_positive_real_matrix};
use cauer::poly::RationalFunction;
use cauer::synthesis::flagship::{eq44_literal, synthesize_actuator};
use cauer::synthesis::pfe::split_passive;
use cauer::synthesis::render::split_text;
use cauer::synthesis::solve::{solve, Section, Target, UnknownKind};
use cauer::twoport::{Form, TwoPort};
use clap::Args;
use serde_json::{json, Value};

type Rf = RationalFunction<Rational>;

/// Arguments of `cauer passivity`.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  cauer passivity \"(s^2+s+1)/(s^2+2*s+100)\"\n  \
cauer passivity --matrix \"3\" \"2\" \"2\" \"3\"\n\
Exit status: 0 positive real, 1 not positive real, 2 an error (bad input or usage), so that a\n\
script can branch on the verdict; --json prints the same document either way.\n\
Decimal literals are read as the exact rationals they denote; with --f64 each coefficient is first\n\
rounded to an f64 and the test is run exactly on the rationals those f64 values are."
)]
pub struct PassivityArgs {
    /// The impedance Z(s), or with --matrix the four entries z11 z12 z21 z22.
    #[arg(required = true, value_name = "EXPR")]
    pub exprs: Vec<String>,
    /// Test a 2x2 impedance matrix (four expressions, row by row).
    #[arg(long)]
    pub matrix: bool,
    /// Round the coefficients to f64 first, then test those values exactly.
    #[arg(long = "f64")]
    pub as_f64: bool,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `cauer pfe`.
#[derive(Args, Debug)]
pub struct PfeArgs {
    /// The function, e.g. "(s^4+1)/((s+1)^2*(s^2+s+1)*s)".
    pub expr: String,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `cauer synthesize`.
#[derive(Args, Debug)]
#[command(
    after_help = "Without sections: the report's flagship (errata R5 parameters), Za = Zp (1/BR - 1).\n\
With sections from port 1 to port 2 in the words of a chain block (series Z, shunt Y, tf N, gy R;\n\
series(Z), transformer(N), gyrator(R) also work), exactly one of\n\
them series(X) or shunt(X), the unknown; --form and --entry name the entry that must equal --desired.\n\
Example: cauer synthesize \"series(X)\" \"shunt 1/(s+1)\" --form z --entry 11 --desired \"s^2+s+2\""
)]
pub struct SynthesizeArgs {
    /// The sections, port 1 first; none for the flagship.
    #[arg(value_name = "SECTION")]
    pub sections: Vec<String>,
    /// The canonical form of the target entry.
    #[arg(long, value_parser = super::common::form_parser(), default_value = "h")]
    pub form: Form,
    /// The target entry as row and column digits, e.g. 22.
    #[arg(long, default_value = "22")]
    pub entry: String,
    /// The desired function for the entry.
    #[arg(long)]
    pub desired: Option<String>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

// ---------------------------------------------------------------------------------------------
// Rendering.
// ---------------------------------------------------------------------------------------------

/// Runs `cauer passivity`.
pub fn run_passivity(args: &PassivityArgs) -> anyhow::Result<()> {
    let read = |t: &str, origin: &str| -> anyhow::Result<Rf> {
        let f = function_from_text(t, origin)?;
        Ok(f)
    };
    if args.matrix {
        if args.exprs.len() != 4 {
            return Err(CliError(format!(
                "error: --matrix takes four expressions (z11 z12 z21 z22), got {}",
                args.exprs.len()
            ))
            .into());
        }
        let e: Vec<Rf> = args
            .exprs
            .iter()
            .enumerate()
            .map(|(i, t)| read(t, &format!("<z{}{}>", i / 2 + 1, i % 2 + 1)))
            .collect::<anyhow::Result<_>>()?;
        let z = [[e[0].clone(), e[1].clone()], [e[2].clone(), e[3].clone()]];
        let r = is_positive_real_matrix(&z)?;
        if args.json {
            print_json(&serde_json::to_value(&r)?)?;
            return verdict(r.positive_real);
        }
        outln!(
            "Z = [[{}, {}], [{}, {}]]",
            z[0][0],
            z[0][1],
            z[1][0],
            z[1][1]
        );
        outln!(
            "verdict: {}",
            if r.positive_real {
                "positive real"
            } else {
                "NOT positive real"
            }
        );
        for e in &r.reasons {
            outln!("  reason: {e}");
        }
        for m in &r.residue_matrices {
            outln!(
                "residue matrix at {}: {}",
                m.point,
                if m.semidefinite {
                    "hermitian psd"
                } else {
                    "not hermitian psd"
                }
            );
        }
        outln!(
            "hermitian part: Re z11 -> {}, Re z22 -> {}, 4|D|^4 det H -> {}",
            poly_in_x_text(&r.diagonal[0].p),
            poly_in_x_text(&r.diagonal[1].p),
            poly_in_x_text(&r.determinant.p)
        );
        return verdict(r.positive_real);
    }
    if args.exprs.len() != 1 {
        return Err(CliError(format!(
            "error: expected one expression, got {} (use --matrix for a two-port)",
            args.exprs.len()
        ))
        .into());
    }
    let z = read(&args.exprs[0], "<EXPR>")?;
    cauer::passivity::check_positivity_cost(&z)?;
    let report = if args.as_f64 {
        is_positive_real_f64(&z.map_f64())?
    } else {
        is_positive_real(&z)
    };
    if args.json {
        let mut doc = serde_json::to_value(&report)?;
        doc["function"] = function_json(&z);
        print_json(&doc)?;
        return verdict(report.positive_real);
    }
    out!("{}", report_text(&z, &report));
    verdict(report.positive_real)
}

/// The end of `cauer passivity` once the report is printed: `Ok` for positive real, otherwise
/// [`ExitWith`] 1 (see the command's help for the exit status).
fn verdict(positive_real: bool) -> anyhow::Result<()> {
    if positive_real {
        Ok(())
    } else {
        Err(ExitWith(1).into())
    }
}

/// Runs `cauer pfe`.
pub fn run_pfe(args: &PfeArgs) -> anyhow::Result<()> {
    let z = function_from_text(&args.expr, "<EXPR>")?;
    let split = split_passive(&z)?;
    if args.json {
        let mut doc = serde_json::to_value(&split)?;
        doc["function"] = function_json(&z);
        return print_json(&doc);
    }
    outln!("F(s) = {z}");
    outln!("partial fractions (each term classified by the exact positive-real test, C.3):");
    out!("{}", split_text(&split));
    Ok(())
}

/// One section of `cauer synthesize`, in the words of a chain block (`cauer::lang::section`):
/// `series 2*s`, `shunt 1`, `tf 2`, `gy 3`, and the unknown as `series(X)`, `shunt(X)` or
/// `series unknown Z`.
fn parse_section(text: &str, index: usize) -> anyhow::Result<Section> {
    let parsed = cauer::lang::section::parse_section(text)
        .map_err(|e| CliError(format!("error: section {}: {e}", index + 1)))?;
    if parsed.unknown {
        return Ok(Section::Unknown(match parsed.kind {
            SectionKind::Shunt => UnknownKind::ShuntAdmittance,
            _ => UnknownKind::SeriesImpedance,
        }));
    }
    let value = function_from_text(&parsed.value, &format!("<section {}>", index + 1))?;
    let constant = || -> anyhow::Result<Rational> {
        if value.is_polynomial() && value.num().degree_or_zero() == 0 {
            Ok(value.num().coeff(0))
        } else {
            Err(CliError(format!(
                "error: the {} of section {} must be a constant, not `{value}`",
                parsed.kind.value_name(),
                index + 1
            ))
            .into())
        }
    };
    Ok(Section::Known(match parsed.kind {
        SectionKind::Series => TwoPort::series(value.clone()),
        SectionKind::Shunt => TwoPort::shunt(value.clone()),
        SectionKind::Transformer => TwoPort::transformer(constant()?)?,
        SectionKind::Gyrator => TwoPort::gyrator(constant()?)?,
    }))
}

/// Runs `cauer synthesize`.
pub fn run_synthesize(args: &SynthesizeArgs) -> anyhow::Result<()> {
    if args.sections.is_empty() {
        return run_flagship(args.json);
    }
    let sections = args
        .sections
        .iter()
        .enumerate()
        .map(|(i, t)| parse_section(t, i))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let digits: Vec<usize> = args
        .entry
        .chars()
        .filter_map(|c| c.to_digit(10).map(|d| d as usize))
        .collect();
    let [row, col] = digits[..] else {
        return Err(CliError(format!(
            "error: --entry must be two digits such as 22, got `{}`",
            args.entry
        ))
        .into());
    };
    let Some(desired_text) = &args.desired else {
        return Err(CliError("error: --desired is required with sections".to_string()).into());
    };
    let desired = function_from_text(desired_text, "<desired>")?;
    let form = args.form;
    let sol = solve(&sections, Target::entry(form, row, col), &desired)?;
    let pr = sol.impedance.as_ref().map(is_positive_real);
    if args.json {
        return print_json(&json!({
            "kind": match sol.kind {
                UnknownKind::SeriesImpedance => "series_impedance",
                UnknownKind::ShuntAdmittance => "shunt_admittance",
            },
            "unknown": function_json(&sol.unknown),
            "impedance": sol.impedance.as_ref().map(function_json),
            "positive_real": pr.as_ref().map(|r| r.positive_real),
            "passivity": match (&sol.impedance, &pr) {
                (Some(_), Some(r)) => serde_json::to_value(r)?,
                _ => Value::Null,
            },
        }));
    }
    outln!("unknown X = {}", sol.unknown);
    if let (Some(z), Some(r)) = (&sol.impedance, &pr) {
        outln!("as an impedance: {z}");
        out!("{}", report_text(z, r));
    }
    Ok(())
}

fn run_flagship(json_out: bool) -> anyhow::Result<()> {
    let p = cauer::plant::flagship_parameters();
    let r = synthesize_actuator(&p)?;
    let za = &r.actuator;
    let cert = is_positive_real(za);
    let lit = eq44_literal();
    let lit_cert = is_positive_real(&lit);
    let split = split_passive(za)?;
    // Normalized comparison with eq. 44 (b4 scaled out).
    let compare: Vec<(String, f64, f64)> = {
        let names_n = ["a4", "a3", "a2", "a1", "a0"];
        let names_d = ["b4", "b3", "b2", "b1", "b0"];
        let mut v = Vec::new();
        let (on, od) = (za.num().descending(), za.den().descending());
        let (ln, ld) = (lit.num().descending(), lit.den().descending());
        for (i, name) in names_n.iter().enumerate() {
            v.push((
                name.to_string(),
                rational_to_f64(&on[i]),
                rational_to_f64(&ln[i]),
            ));
        }
        for (i, name) in names_d.iter().enumerate() {
            v.push((
                name.to_string(),
                rational_to_f64(&od[i]),
                rational_to_f64(&ld[i]),
            ));
        }
        v
    };
    if json_out {
        return print_json(&json!({
            "kh": rational_to_f64(&p.kh),
            "kh_exact": p.kh.to_string(),
            "plant": function_json(&r.plant),
            "band_reject": function_json(&r.band_reject),
            "desired": function_json(&r.desired),
            "actuator": function_json(za),
            "eq44_comparison": compare.iter().map(|(n, ours, rep)| json!({
                "coefficient": n, "ours_over_b4": ours, "report_over_b4": rep,
                "relative_difference": ours / rep - 1.0,
            })).collect::<Vec<_>>(),
            "positive_real": cert.positive_real,
            "passivity": &cert,
            "eq44_literal_positive_real": lit_cert.positive_real,
            "partial_fractions": &split,
        }));
    }
    outln!(
        "flagship (errata R5 parameters): k_h = {} N m/rad (f64, taken exactly)",
        format_f64(rational_to_f64(&p.kh), 8)
    );
    outln!("Zp(s) = {}", r.plant);
    outln!("BR(s) = {}", r.band_reject);
    outln!("desired H22 = BR/Zp = {}", r.desired);
    outln!("Za(s) = Zp (1/BR - 1) = {za}");
    outln!("comparison with eq. 44 (coefficients divided by b4):");
    for (n, ours, rep) in &compare {
        outln!(
            "  {n}: ours {}  report {}  ({:+.3} %)",
            format_f64(*ours, 6),
            format_f64(*rep, 6),
            (ours / rep - 1.0) * 100.0
        );
    }
    outln!("--- positive-real certificate of Za ---");
    out!("{}", report_text(za, &cert));
    outln!(
        "eq. 44 taken literally: {}",
        if lit_cert.positive_real {
            "positive real"
        } else {
            "NOT positive real"
        }
    );
    outln!("--- partial fractions of Za (C.3, eq. 45) ---");
    out!("{}", split_text(&split));
    Ok(())
}
