//! `cauer passivity EXPR`, `cauer pfe EXPR` and `cauer synthesize`: the positive-real test with
//! its certificate, the partial-fraction expansion with the passive/active split, and the exact
//! synthesis of an unknown chain element (the flagship by default).

use super::common::{out, outln};
use super::common::{function_from_text, print_json, CliError, ExitWith};
use super::tf::function_json;
use crate::number::{format_f64, rational_to_f64, Rational};
use crate::passivity::twoport::{TwoPortFailure, TwoPortPassivityReport};
use crate::passivity::{
    is_positive_real, is_positive_real_f64, is_positive_real_matrix, AxisPoint, AxisPole,
    FailureReason, PoleWitness, PositiveRealReport, RealPartCertificate,
};
use crate::poly::realroot::RootLocation;
use crate::poly::RationalFunction;
use crate::synthesis::flagship::{eq44_literal, synthesize_actuator};
use crate::synthesis::pfe::{split_passive, PassiveSplit, PfeTerm, TermVerdict};
use crate::synthesis::solve::{solve, Section, Target, UnknownKind};
use crate::twoport::{Form, TwoPort};
use clap::Args;
use num_bigint::BigInt;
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
    after_help = "Without sections: the report's flagship (NOTES.md parameters), Za = Zp (1/BR - 1).\n\
With sections: series(Z) shunt(Y) transformer(N) gyrator(R) from port 1 to port 2, exactly one of\n\
them series(X) or shunt(X), the unknown; --form and --entry name the entry that must equal --desired.\n\
Example: cauer synthesize \"series(X)\" \"shunt(1/(s+1))\" --form z --entry 11 --desired \"s^2+s+2\""
)]
pub struct SynthesizeArgs {
    /// The sections, port 1 first; none for the flagship.
    #[arg(value_name = "SECTION")]
    pub sections: Vec<String>,
    /// The canonical form of the target entry.
    #[arg(long, value_enum, default_value = "h")]
    pub form: super::twoport::FormArg,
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

fn ints(p: &[BigInt]) -> Vec<String> {
    p.iter().map(|c| c.to_string()).collect()
}

fn location_json(l: &RootLocation) -> Value {
    match l {
        RootLocation::Exact(r) => json!({"exact": r.to_string(), "estimate": rational_to_f64(r)}),
        RootLocation::Interval { lo, hi } => json!({
            "lo": lo.to_string(), "hi": hi.to_string(), "estimate": l.estimate()
        }),
    }
}

fn point_json(p: &AxisPoint) -> Value {
    match p {
        AxisPoint::Origin => json!({"at": "origin"}),
        AxisPoint::Infinity => json!({"at": "infinity"}),
        AxisPoint::Frequency {
            omega_squared,
            omega_estimate,
        } => {
            json!({"at": "frequency", "omega": omega_estimate, "omega_squared": location_json(omega_squared)})
        }
    }
}

fn pole_json(p: &AxisPole) -> Value {
    json!({
        "point": point_json(&p.point),
        "residue": p.residue.as_ref().map(|r| r.to_string()),
        "residue_estimate": p.residue_estimate,
        "residue_real": p.residue_is_real,
        "residue_sign": p.residue_sign,
    })
}

fn reason_kind(r: &FailureReason) -> &'static str {
    match r {
        FailureReason::DegreeDifference { .. } => "degree_difference",
        FailureReason::RightHalfPlanePole { .. } => "right_half_plane_pole",
        FailureReason::MultipleAxisPole { .. } => "multiple_axis_pole",
        FailureReason::NonRealResidue { .. } => "non_real_residue",
        FailureReason::NegativeResidue { .. } => "negative_residue",
        FailureReason::NegativeRealPart { .. } => "negative_real_part",
    }
}

fn reason_json(r: &FailureReason) -> Value {
    let mut v = json!({"kind": reason_kind(r), "message": r.to_string()});
    match r {
        FailureReason::NegativeRealPart { omega, value } => {
            v["omega"] = json!(omega.to_string());
            v["omega_estimate"] = json!(rational_to_f64(omega));
            v["value"] = json!(value.to_string());
            v["value_estimate"] = json!(rational_to_f64(value));
        }
        FailureReason::RightHalfPlanePole { count, witness } => {
            v["count"] = json!(count);
            v["witness"] = match witness {
                PoleWitness::RealPositive(l) => json!({"real": location_json(l)}),
                PoleWitness::Estimate { re, im } | PoleWitness::SymmetricPair { re, im } => {
                    json!({"estimate": [re, im]})
                }
            };
        }
        FailureReason::MultipleAxisPole {
            point,
            multiplicity,
        } => {
            v["point"] = point_json(point);
            v["multiplicity"] = json!(multiplicity);
        }
        FailureReason::NonRealResidue { pole } | FailureReason::NegativeResidue { pole } => {
            v["pole"] = pole_json(pole);
        }
        FailureReason::DegreeDifference {
            numerator_degree,
            denominator_degree,
        } => {
            v["numerator_degree"] = json!(numerator_degree);
            v["denominator_degree"] = json!(denominator_degree);
        }
    }
    v
}

fn real_part_json(c: &RealPartCertificate) -> Value {
    json!({
        "p_ascending_in_x": ints(&c.p),
        "identically_zero": c.identically_zero,
        "positive_roots": c.positive_roots.iter().map(|r| json!({
            "location": location_json(&r.location),
            "multiplicity": r.multiplicity,
        })).collect::<Vec<_>>(),
        "sign_at_infinity": c.sign_at_infinity,
        "sturm": c.sturm.as_ref().map(|(seq, count)| json!({
            "sequence": seq.iter().map(|p| ints(p)).collect::<Vec<_>>(),
            "positive_root_count": count,
        })),
    })
}

fn exactness_note(from_f64: bool) -> &'static str {
    if from_f64 {
        "f64 coefficients tested exactly as the rationals they are"
    } else {
        "exact: decimal literals read as the rationals they denote"
    }
}

/// The JSON document of a one-port verdict.
pub fn report_json(z: &Rf, r: &PositiveRealReport) -> Value {
    json!({
        "function": function_json(z),
        "positive_real": r.positive_real,
        "reasons": r.reasons.iter().map(reason_json).collect::<Vec<_>>(),
        "lossless": r.lossless,
        "arithmetic": exactness_note(r.from_f64),
        "numerator_ascending": ints(&r.numerator),
        "denominator_ascending": ints(&r.denominator),
        "cancelled_factor": r.cancelled_factor.as_ref().map(|f| ints(f)),
        "axis_poles": r.axis_poles.iter().map(pole_json).collect::<Vec<_>>(),
        "real_part": real_part_json(&r.real_part),
        "touches_zero": r.touches_zero.iter().map(point_json).collect::<Vec<_>>(),
        "denominator_routh": r.denominator_routh,
        "screen": {
            "n_plus_d_strictly_hurwitz": r.screen_passed(),
            "routh": r.screen,
        },
    })
}

fn poly_x_text(p: &[BigInt]) -> String {
    let mut terms = Vec::new();
    for (k, c) in p.iter().enumerate().rev() {
        if c == &BigInt::from(0) {
            continue;
        }
        terms.push(match k {
            0 => format!("{c}"),
            1 => format!("{c}*x"),
            _ => format!("{c}*x^{k}"),
        });
    }
    if terms.is_empty() {
        "0".to_string()
    } else {
        terms.join(" + ").replace("+ -", "- ")
    }
}

/// The text rendering of a one-port verdict.
pub fn report_text(z: &Rf, r: &PositiveRealReport) -> String {
    let mut out = String::new();
    let mut line = |s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    line(format!("Z(s) = {z}"));
    line(format!("arithmetic: {}", exactness_note(r.from_f64)));
    line(format!(
        "verdict: {}",
        if r.positive_real {
            if r.lossless {
                "positive real (lossless: Re Z(jw) = 0 for all w)"
            } else {
                "positive real"
            }
        } else {
            "NOT positive real"
        }
    ));
    for reason in &r.reasons {
        line(format!("  reason: {reason}"));
    }
    if let Some(f) = &r.cancelled_factor {
        line(format!(
            "cancelled common factor (ascending): [{}]",
            ints(f).join(", ")
        ));
    }
    line(format!(
        "Re Z(jw) = P(w^2) / |D(jw)|^2 with P(x) = {}",
        poly_x_text(&r.real_part.p)
    ));
    if r.real_part.identically_zero {
        line("  P = 0 identically: lossless".to_string());
    } else {
        if r.real_part.positive_roots.is_empty() {
            line("  P has no positive root (Descartes / VCA isolation)".to_string());
        }
        for root in &r.real_part.positive_roots {
            line(format!(
                "  positive root x in {} (w ~ {}), multiplicity {}",
                root.location,
                format_f64(root.location.estimate().sqrt(), 6),
                root.multiplicity
            ));
        }
        line(format!(
            "  sign of P at x -> inf: {}",
            if r.real_part.sign_at_infinity > 0 {
                "+"
            } else {
                "-"
            }
        ));
        if let Some((seq, count)) = &r.real_part.sturm {
            line(format!(
                "  Sturm sequence of the square-free part ({} terms): V(0+) - V(inf) = {count}",
                seq.len()
            ));
        }
    }
    for p in &r.axis_poles {
        line(format!(
            "axis pole at {}: residue coefficient {}",
            p.point,
            match &p.residue {
                Some(k) => k.to_string(),
                None if p.residue_is_real => format!("~{}", format_f64(p.residue_estimate, 6)),
                None => "not real".to_string(),
            }
        ));
    }
    for t in &r.touches_zero {
        line(format!("Re Z(jw) touches zero at {t}"));
    }
    if let Some(il) = &r.denominator_routh.interlacing {
        line(format!(
            "denominator without axis factor: strictly Hurwitz by Hermite-Biehler interlacing ({} roots of its even part and {} of its odd part in w^2 alternate)",
            il.even_part_roots.len(),
            il.odd_part_roots.len()
        ));
    } else {
        line(format!(
            "denominator without axis factor: Routh first-column signs [{}], {} right-half-plane root(s)",
            r.denominator_routh
                .rows
                .iter()
                .map(|row| match row.first_sign {
                    1 => "+",
                    -1 => "-",
                    _ => "0",
                })
                .collect::<Vec<_>>()
                .join(" "),
            r.denominator_routh.right_half_plane_roots
        ));
    }
    line(format!(
        "quick screen (E.2): N + D {} strictly Hurwitz (necessary, not sufficient)",
        if r.screen_passed() { "is" } else { "is not" }
    ));
    out
}

fn twoport_json(r: &TwoPortPassivityReport) -> Value {
    json!({
        "positive_real": r.positive_real,
        "reasons": r.reasons.iter().map(|e| json!({
            "kind": match e {
                TwoPortFailure::Entry { .. } => "entry",
                TwoPortFailure::ResidueNotHermitian { .. } => "residue_not_hermitian",
                TwoPortFailure::ResidueNotSemidefinite { .. } => "residue_not_semidefinite",
                TwoPortFailure::HermitianPartNegative { .. } => "hermitian_part_negative",
            },
            "message": e.to_string(),
        })).collect::<Vec<_>>(),
        "common_denominator_ascending": ints(&r.common_denominator),
        "diagonal": [real_part_json(&r.diagonal[0]), real_part_json(&r.diagonal[1])],
        "determinant": real_part_json(&r.determinant),
        "residue_matrices": r.residue_matrices.iter().map(|m| json!({
            "point": point_json(&m.point),
            "exact": m.exact.as_ref().map(|k| k.iter().map(|row| row.iter().map(|x| x.to_string()).collect::<Vec<_>>()).collect::<Vec<_>>()),
            "semidefinite": m.semidefinite,
        })).collect::<Vec<_>>(),
    })
}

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
            print_json(&twoport_json(&r))?;
            return verdict(r.positive_real);
        }
        outln!(
            "Z = [[{}, {}], [{}, {}]]",
            z[0][0], z[0][1], z[1][0], z[1][1]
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
            poly_x_text(&r.diagonal[0].p),
            poly_x_text(&r.diagonal[1].p),
            poly_x_text(&r.determinant.p)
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
    let report = if args.as_f64 {
        is_positive_real_f64(&z.map_f64())?
    } else {
        is_positive_real(&z)
    };
    if args.json {
        print_json(&report_json(&z, &report))?;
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

fn term_json(t: &PfeTerm) -> Value {
    let mut v = json!({"term": t.to_string()});
    match t {
        PfeTerm::Monomial { coefficient, power } => {
            v["kind"] = json!("monomial");
            v["coefficient"] = json!(coefficient.to_string());
            v["coefficient_estimate"] = json!(rational_to_f64(coefficient));
            v["power"] = json!(power);
        }
        PfeTerm::RealPole {
            pole,
            order,
            residue,
        } => {
            v["kind"] = json!("real_pole");
            v["pole"] = json!(pole.to_string());
            v["order"] = json!(order);
            v["residue"] = json!(residue.to_string());
            v["residue_estimate"] = json!(rational_to_f64(residue));
        }
        PfeTerm::Quadratic { b, c, p, q, order } => {
            v["kind"] = json!("quadratic");
            v["numerator"] = json!([b.to_string(), c.to_string()]);
            v["factor"] = json!([p.to_string(), q.to_string()]);
            v["order"] = json!(order);
        }
        PfeTerm::Unfactored { float_residues, .. } => {
            v["kind"] = json!("unfactored");
            v["float_residues"] = json!(float_residues
                .iter()
                .map(|(p, r)| json!({"pole": [p.re, p.im], "residue": [r.re, r.im]}))
                .collect::<Vec<_>>());
        }
    }
    v
}

fn verdict_text(v: &TermVerdict) -> String {
    let f = |x: &Rational| format_f64(rational_to_f64(x), 4);
    match v {
        TermVerdict::Damper { b } => format!("passive: damper b = {}", f(b)),
        TermVerdict::Inertance { m } => format!("passive: inertance {}", f(m)),
        TermVerdict::Spring { k } => format!("passive: spring k = {}", f(k)),
        TermVerdict::SpringDamperSeries { k, b } => {
            format!(
                "passive: spring k = {} in series with damper b = {}",
                f(k),
                f(b)
            )
        }
        TermVerdict::PositiveReal => "passive: positive real by itself".to_string(),
        TermVerdict::Active { reasons } => format!(
            "active: {}",
            reasons
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>()
                .join("; ")
        ),
    }
}

pub fn split_json(s: &PassiveSplit) -> Value {
    json!({
        "exact": s.expansion.exact,
        "terms": s.terms.iter().map(|t| {
            let mut v = term_json(&t.term);
            v["passive"] = json!(t.passive);
            v["why"] = json!(verdict_text(&t.verdict));
            v
        }).collect::<Vec<_>>(),
        "passive": s.passive.to_string(),
        "active": s.active.to_string(),
    })
}

pub fn split_text(s: &PassiveSplit) -> String {
    let mut out = String::new();
    if !s.expansion.exact {
        out.push_str(
            "note: a denominator factor does not split over Q; its term is exact but its residues are floats\n",
        );
    }
    for t in &s.terms {
        out.push_str(&format!("  {}    [{}]\n", t.term, verdict_text(&t.verdict)));
        if let PfeTerm::Unfactored { float_residues, .. } = &t.term {
            for (p, r) in float_residues {
                out.push_str(&format!(
                    "      pole {} residue {}\n",
                    super::common::complex_text(*p),
                    super::common::complex_text(*r)
                ));
            }
        }
    }
    out.push_str(&format!(
        "Z_passive = {}\nZ_active  = {}\n",
        s.passive, s.active
    ));
    out
}

/// Runs `cauer pfe`.
pub fn run_pfe(args: &PfeArgs) -> anyhow::Result<()> {
    let z = function_from_text(&args.expr, "<EXPR>")?;
    let split = split_passive(&z);
    if args.json {
        let mut doc = split_json(&split);
        doc["function"] = function_json(&z);
        return print_json(&doc);
    }
    outln!("F(s) = {z}");
    outln!("partial fractions (each term classified by the exact positive-real test, C.3):");
    out!("{}", split_text(&split));
    Ok(())
}

fn parse_section(text: &str, index: usize) -> anyhow::Result<Section> {
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    match compact.as_str() {
        "series(X)" => return Ok(Section::Unknown(UnknownKind::SeriesImpedance)),
        "shunt(X)" => return Ok(Section::Unknown(UnknownKind::ShuntAdmittance)),
        _ => {}
    }
    let usage = || {
        CliError(format!(
            "error: section {} `{text}` must be series(Z), shunt(Y), transformer(N), gyrator(R), series(X) or shunt(X)",
            index + 1
        ))
    };
    let (open, close) = match (text.find('('), text.rfind(')')) {
        (Some(o), Some(c)) if o < c => (o, c),
        _ => return Err(usage().into()),
    };
    let name = text[..open].trim();
    let value = function_from_text(&text[open + 1..close], &format!("<section {}>", index + 1))?;
    let constant = || -> anyhow::Result<Rational> {
        if value.is_polynomial() && value.num().degree_or_zero() == 0 {
            Ok(value.num().coeff(0))
        } else {
            Err(CliError(format!(
                "error: the parameter of section {} must be a constant",
                index + 1
            ))
            .into())
        }
    };
    Ok(Section::Known(match name {
        "series" => TwoPort::series(value.clone()),
        "shunt" => TwoPort::shunt(value.clone()),
        "transformer" => TwoPort::transformer(constant()?)?,
        "gyrator" => TwoPort::gyrator(constant()?)?,
        _ => return Err(usage().into()),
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
    let form: Form = args.form.into();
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
                (Some(z), Some(r)) => report_json(z, r),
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
    let p = crate::plant::flagship_parameters();
    let r = synthesize_actuator(&p)?;
    let za = &r.actuator;
    let cert = is_positive_real(za);
    let lit = eq44_literal();
    let lit_cert = is_positive_real(&lit);
    let split = split_passive(za);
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
            "passivity": report_json(za, &cert),
            "eq44_literal_positive_real": lit_cert.positive_real,
            "partial_fractions": split_json(&split),
        }));
    }
    outln!(
        "flagship (NOTES.md parameters): k_h = {} N m/rad (f64, taken exactly)",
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
