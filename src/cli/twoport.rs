//! `cauer twoport SECTION...` and `cauer twoport --matrix FORM E11 E12 E21 E22`: the matrix of a
//! chain of sections, or of a given matrix, in any form (`abcd`, `z`, `y`, `h`, `g`, and the
//! scattering forms `s` and `t` with reference impedances `--z0`).
//!
//! Sections are written in the words of a chain block (`series 2*s`, `shunt 1`, `tf 2`, `gy 3`;
//! `cauer::lang::section`). Element values may be names (`series R1`, `shunt C1*s`): the entries are then exact
//! expressions in `s` and those names ([`cauer::symbolic::SymRational`]). Values at `--at`
//! frequencies are reported point by point and entry by entry: a pole is reported as a pole
//! (`"pole": true`), never as the loss of the other values.

use super::common::outln;
use super::common::{complex_json, complex_text, function_from_text, print_json, CliError};
use super::tf::function_json;
use cauer::lang;
use cauer::lang::section::{parse_section, SectionKind};
use cauer::number::{format_f64, Rational};
use cauer::poly::{AxisValueError, RationalFunction};
use cauer::symbolic::{Env, EvalErrorKind, SymRational};
use cauer::twoport::chain::{chain_product as product, reciprocity};
use cauer::twoport::forms::{
    convert, convert_with, Converted, Field, MatrixForm, ReferenceImpedance, DEFAULT_Z0,
};
use cauer::twoport::TwoPort;
use clap::Args;
use num_complex::Complex64;
use serde_json::{json, Value};

/// Arguments of `cauer twoport`.
#[derive(Args, Debug)]
#[command(
    after_help = "Sections, from port 1 to port 2, in the words of a chain block: series Z, shunt Y,\n\
tf N (transformer N:1), gy R (gyrator); series(Z), transformer(N) and gyrator(R) also work.\n\
Element values may be names: cauer twoport \"series R1\" \"shunt C1*s\" --form z\n\
Example: cauer twoport \"series 2*s\" \"shunt 1/(3*s)\" \"tf 2\" --form z --at 1\n\
A given matrix: cauer twoport --matrix z 1 2 3 4 --form abcd\n\
Conventions: ABCD maps (V2, I2) to (V1, I1) with I2 leaving port 2; Z, Y, H, G take both port\n\
currents entering their ports; S uses power waves a = (V + z0 I)/(2 sqrt z0) with a real z0 per\n\
port (default 50 ohms); T is scikit-rf's s2t, (b1, a1) = T (a2, b2)."
)]
pub struct TwoportArgs {
    /// The sections in order from port 1 to port 2.
    #[arg(
        value_name = "SECTION",
        required_unless_present = "matrix",
        conflicts_with = "matrix"
    )]
    pub sections: Vec<String>,
    /// A given matrix instead of sections: its form and four entries row by row.
    #[arg(
        long,
        num_args = 5,
        value_names = ["FORM", "E11", "E12", "E21", "E22"],
        allow_hyphen_values = true
    )]
    pub matrix: Option<Vec<String>>,
    /// The form to print: abcd (or a), z, y, h, g, s (scattering), t (scattering transfer).
    #[arg(long, value_parser = form_parser(), default_value = "abcd")]
    pub form: MatrixForm,
    /// The reference impedance (ohms, real and positive) of the S and T forms: once for both
    /// ports, twice for port 1 and port 2. Default 50.
    #[arg(long = "z0", value_name = "R", allow_negative_numbers = true)]
    pub z0: Vec<String>,
    /// Evaluate at s = jW (rad/s) instead of printing symbolically in s; repeatable.
    #[arg(long = "at", value_name = "W", allow_negative_numbers = true)]
    pub at: Vec<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The command-line values of `--form` and of the form of `--matrix`.
fn form_parser() -> impl clap::builder::TypedValueParser<Value = MatrixForm> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    let mut values: Vec<PossibleValue> = MatrixForm::ALL
        .iter()
        .map(|f| PossibleValue::new(f.name()).help(f.title()))
        .collect();
    values.push(PossibleValue::new("a").hide(true));
    PossibleValuesParser::new(values).try_map(|name| name.parse::<MatrixForm>())
}

/// A value read from the command line: exact in `s`, or symbolic in `s` and named values.
enum Value2 {
    Exact(RationalFunction<Rational>),
    Symbolic(SymRational),
}

/// Reads `text` as an exact function of `s`, or, when it names other values, symbolically.
fn value_from_text(text: &str, origin: &str) -> anyhow::Result<Value2> {
    let expr = lang::parse_expr(text)
        .map_err(|d| CliError(d.iter().map(|d| d.render(origin, text)).collect::<String>()))?;
    let exact = match cauer::symbolic::eval_in_s(&expr) {
        Ok(f) => return Ok(Value2::Exact(f)),
        Err(e) => e,
    };
    if !matches!(exact.kind, EvalErrorKind::UnknownName { .. }) {
        // The exact reader renders the error with its location.
        return function_from_text(text, origin).map(Value2::Exact);
    }
    // Every unknown name becomes a symbol; the loop ends because each round binds one more of
    // the finitely many names of the text.
    let mut env = Env::new();
    loop {
        match cauer::symbolic::eval_expr(&expr, &env) {
            Ok(v) => return Ok(Value2::Symbolic(v)),
            Err(e) => match &e.kind {
                EvalErrorKind::UnknownName { name } if !env.contains(name) => {
                    if name == "inf" || name == "j" {
                        return function_from_text(text, origin).map(Value2::Exact);
                    }
                    env.symbol(name);
                }
                _ => {
                    let msg = e.to_string();
                    return Err(CliError(lang::diagnostic::snippet(
                        &format!("error: {msg}"),
                        "here",
                        e.span,
                        origin,
                        text,
                    ))
                    .into());
                }
            },
        }
    }
}

impl Value2 {
    fn symbolic(&self) -> SymRational {
        match self {
            Value2::Symbolic(v) => v.clone(),
            Value2::Exact(f) => f.to_symbolic(),
        }
    }
}

/// The ABCD matrix of one section such as `series 2*s`, `shunt C1*s` or `tf 2` (the words of a
/// chain block, `cauer::lang::section`).
fn section(text: &str, index: usize) -> anyhow::Result<[[Value2; 2]; 2]> {
    let origin = format!("<section {}>", index + 1);
    let parsed =
        parse_section(text).map_err(|e| CliError(format!("error: section {}: {e}", index + 1)))?;
    if parsed.unknown {
        return Err(CliError(format!(
            "error: section {} `{}` is an unknown: `cauer twoport` takes known sections only \
             (solve for an unknown with `cauer synthesize`)",
            index + 1,
            text.trim()
        ))
        .into());
    }
    let value = value_from_text(&parsed.value, &origin)?;
    let not_constant = |what: &str, shown: String| -> anyhow::Error {
        CliError(format!(
            "error: the {what} of section {} must be a constant, not `{shown}`",
            index + 1
        ))
        .into()
    };
    let exact = |r: Rational| Value2::Exact(RationalFunction::constant(r));
    let zero = || exact(Rational::from_integer(0.into()));
    let one = || exact(Rational::from_integer(1.into()));
    // A transformer ratio or gyrator modulus: a non-zero constant (or a name without `s`).
    let constant = |what: &str| -> anyhow::Result<(Value2, Value2)> {
        match &value {
            Value2::Exact(f) => {
                let c = (f.is_polynomial() && f.num().degree_or_zero() == 0)
                    .then(|| f.num().descending().pop())
                    .flatten()
                    .ok_or_else(|| not_constant(what, f.to_string()))?;
                let t = match what {
                    "ratio" => TwoPort::transformer(c)?,
                    _ => TwoPort::gyrator(c)?,
                };
                let e = |i: usize, j: usize| Value2::Exact(t.entry(i, j).clone());
                Ok(if what == "ratio" {
                    (e(0, 0), e(1, 1))
                } else {
                    (e(0, 1), e(1, 0))
                })
            }
            Value2::Symbolic(v) => {
                if v.variables().contains(cauer::symbolic::S) {
                    return Err(not_constant(what, v.to_plain()));
                }
                let inv = v
                    .inv()
                    .map_err(|_| CliError(format!("error: the {what} must be non-zero")))?;
                Ok((Value2::Symbolic(v.clone()), Value2::Symbolic(inv)))
            }
        }
    };
    Ok(match parsed.kind {
        SectionKind::Series => [[one(), value], [zero(), one()]],
        SectionKind::Shunt => [[one(), zero()], [value, one()]],
        SectionKind::Transformer => {
            let (n, inv) = constant("ratio")?;
            [[n, zero()], [zero(), inv]]
        }
        SectionKind::Gyrator => {
            let (r, inv) = constant("modulus")?;
            [[zero(), r], [inv, zero()]]
        }
    })
}

/// The reference impedances from `--z0` (none: 50 ohms; one: both ports; two: port 1, port 2):
/// positive numbers, or names (`--z0 Z0`, symbolic as pytc2's `Z01`).
enum Reference {
    Exact(ReferenceImpedance),
    Symbolic([SymRational; 2]),
}

fn reference(args: &TwoportArgs) -> anyhow::Result<Reference> {
    let read = |t: &String| -> anyhow::Result<Value2> {
        let v = value_from_text(t, "<z0>")?;
        let bad = |shown: String| {
            anyhow::anyhow!(
                "--z0 {t}: the reference impedance is a positive number of ohms (or a name), not \
                 `{shown}`"
            )
        };
        match &v {
            Value2::Exact(f) if f.as_rational().is_none() => Err(bad(f.to_string())),
            Value2::Symbolic(x) if x.variables().contains(cauer::symbolic::S) => {
                Err(bad(x.to_plain()))
            }
            _ => Ok(v),
        }
    };
    let (z1, z2) = match args.z0.as_slice() {
        [] => return Ok(Reference::Exact(ReferenceImpedance::default())),
        [z] => (read(z)?, read(z)?),
        [z1, z2] => (read(z1)?, read(z2)?),
        more => anyhow::bail!(
            "--z0 is given {} times: give it once (both ports) or twice (port 1, port 2)",
            more.len()
        ),
    };
    Ok(match (&z1, &z2) {
        (Value2::Exact(a), Value2::Exact(b)) => {
            let num = |f: &RationalFunction<Rational>| f.as_rational().unwrap_or_default();
            Reference::Exact(ReferenceImpedance::new(num(a), num(b))?)
        }
        _ => Reference::Symbolic([z1.symbolic(), z2.symbolic()]),
    })
}

impl Reference {
    fn symbolic(&self) -> [SymRational; 2] {
        match self {
            Reference::Symbolic(z) => z.clone(),
            Reference::Exact(r) => r.z0.clone().map(SymRational::constant),
        }
    }
}

/// The degree measure of the cost limit: the sum over sections of the largest degree of an
/// entry (total degree in `s` and the names for symbolic entries).
fn degree(v: &Value2) -> usize {
    match v {
        Value2::Exact(e) => e.num().degree_or_zero().max(e.den().degree_or_zero()),
        Value2::Symbolic(x) => {
            let d = |p: &cauer::symbolic::MultiPoly| {
                p.terms().map(|(m, _)| m.total_degree()).max().unwrap_or(0) as usize
            };
            d(x.num()).max(d(x.den()))
        }
    }
}

/// Runs `cauer twoport`.
pub fn run(args: &TwoportArgs) -> anyhow::Result<()> {
    if let Some(w) = args.at.iter().find(|w| !w.is_finite()) {
        anyhow::bail!("--at {w}: the frequency must be a finite number of rad/s");
    }
    let z0 = reference(args)?;
    // The input matrix, in its form.
    let (from, given, count) = match &args.matrix {
        Some(m) => {
            let form: MatrixForm = m[0].parse()?;
            let names = form.entry_names();
            let mut e = Vec::new();
            for (k, text) in m[1..].iter().enumerate() {
                let name = names[k / 2][k % 2];
                e.push(value_from_text(text, &format!("<{name}>"))?);
            }
            let mut it = e.into_iter();
            let mut next = || it.next().expect("four entries");
            let entries = [[next(), next()], [next(), next()]];
            (form, entries, None)
        }
        None => {
            let sections = args
                .sections
                .iter()
                .enumerate()
                .map(|(i, t)| section(t, i))
                .collect::<anyhow::Result<Vec<_>>>()?;
            // The degree of the entries is at most the sum of the sections' degrees: refuse a
            // chain above the limit before the product.
            let total: usize = sections
                .iter()
                .map(|m| m.iter().flatten().map(degree).max().unwrap_or(0))
                .sum();
            if total > cauer::limits::MAX_TWOPORT_DEGREE {
                anyhow::bail!(
                    "{}",
                    cauer::limits::LimitExceeded::new(
                        "the degree of the chain's entries",
                        total,
                        cauer::limits::MAX_TWOPORT_DEGREE,
                        "cauer::limits::MAX_TWOPORT_DEGREE",
                    )
                );
            }
            let n = sections.len();
            (MatrixForm::Abcd, chain(sections), Some(n))
        }
    };
    let symbolic = matches!(z0, Reference::Symbolic(_))
        || given
            .iter()
            .flatten()
            .any(|v| matches!(v, Value2::Symbolic(_)));
    if symbolic {
        let m: [[SymRational; 2]; 2] =
            std::array::from_fn(|i| std::array::from_fn(|j| given[i][j].symbolic()));
        if !args.at.is_empty() {
            let names: std::collections::BTreeSet<String> = m
                .iter()
                .flatten()
                .flat_map(|e| e.variables())
                .filter(|v| v != cauer::symbolic::S)
                .collect();
            anyhow::bail!(
                "--at needs numbers, and the entries depend on {}: give their values",
                names.into_iter().collect::<Vec<_>>().join(", ")
            );
        }
        let z = z0.symbolic();
        let out = convert_with(&m, from, args.form, &z)?;
        let (reciprocal, symmetric) = reciprocity(&m, from, &z);
        return render_symbolic(args, &out, count, reciprocal, symmetric);
    }
    let m: [[RationalFunction<Rational>; 2]; 2] = std::array::from_fn(|i| {
        std::array::from_fn(|j| match &given[i][j] {
            Value2::Exact(f) => f.clone(),
            Value2::Symbolic(_) => unreachable!("checked above"),
        })
    });
    let Reference::Exact(z0) = z0 else {
        unreachable!("a symbolic reference impedance takes the symbolic route above")
    };
    let out = convert(&m, from, args.form, &z0)?;
    let z = z0.z0.clone().map(RationalFunction::constant);
    let (reciprocal, symmetric) = reciprocity(&m, from, &z);
    render_exact(args, &out, count, reciprocal, symmetric)
}

/// The ABCD product of the sections, port 1 first, over exact functions while every value is
/// exact and symbolically otherwise.
fn chain(sections: Vec<[[Value2; 2]; 2]>) -> [[Value2; 2]; 2] {
    let symbolic = sections
        .iter()
        .flatten()
        .flatten()
        .any(|v| matches!(v, Value2::Symbolic(_)));
    if symbolic {
        let acc = product(
            sections
                .iter()
                .map(|m| std::array::from_fn(|i| std::array::from_fn(|j| m[i][j].symbolic()))),
        );
        acc.map(|row| row.map(Value2::Symbolic))
    } else {
        let acc = product(sections.into_iter().map(|m| {
            m.map(|row| {
                row.map(|v| match v {
                    Value2::Exact(f) => f,
                    Value2::Symbolic(_) => unreachable!("checked above"),
                })
            })
        }));
        acc.map(|row| row.map(Value2::Exact))
    }
}

fn entry_names(form: MatrixForm) -> [(usize, usize, &'static str); 4] {
    let [[n11, n12], [n21, n22]] = form.entry_names();
    [(0, 0, n11), (0, 1, n12), (1, 0, n21), (1, 1, n22)]
}

/// The heading: `S matrix (z01 = 50, z02 = 50 ohms) of 2 section(s):`.
fn heading<F: Field>(form: MatrixForm, z0: &Option<[F; 2]>, count: Option<usize>) -> String {
    let mut h = format!("{} matrix", form.name().to_uppercase());
    if let (true, Some(z)) = (form.is_wave(), z0) {
        h.push_str(&format!(" (z01 = {}, z02 = {} ohms)", z[0], z[1]));
    }
    match count {
        Some(n) => h.push_str(&format!(" of {n} section(s):")),
        None => h.push(':'),
    }
    h
}

/// The reference impedances in JSON, when the form is a wave form.
fn z0_json<F: Field>(doc: &mut Value, out_form: MatrixForm, z0: &Option<[F; 2]>) {
    if let (true, Some(z)) = (out_form.is_wave(), z0) {
        let numbers: Option<Vec<f64>> = z
            .iter()
            .map(|x| x.as_rational().map(|q| cauer::number::rational_to_f64(&q)))
            .collect();
        doc["z0"] = json!(numbers);
        doc["z0_exact"] = json!(z.iter().map(|x| x.to_string()).collect::<Vec<_>>());
    }
}

fn render_symbolic(
    args: &TwoportArgs,
    out: &Converted<SymRational>,
    count: Option<usize>,
    reciprocal: Option<bool>,
    symmetric: Option<bool>,
) -> anyhow::Result<()> {
    let names = entry_names(out.form);
    if args.json {
        let mut doc = json!({
            "form": out.form.name(),
            "symbolic": true,
            "reciprocal": reciprocal,
            "symmetric": symmetric,
        });
        z0_json(&mut doc, out.form, &out.z0);
        let mut entries = serde_json::Map::new();
        for (i, j, name) in names {
            let e = &out.m[i][j];
            let mut v = json!({ "text": e.to_string(), "latex": e.value.to_latex() });
            if let Some(q) = &e.sqrt {
                v["sqrt_factor"] = json!(q.to_string());
            }
            entries.insert(name.to_string(), v);
        }
        doc["entries"] = entries.into();
        return print_json(&doc);
    }
    outln!("{}", heading(out.form, &out.z0, count));
    for (i, j, name) in names {
        outln!("  {name} = {}", out.m[i][j]);
    }
    outln!(
        "reciprocal: {}, symmetric: {}",
        yes_no(reciprocal),
        yes_no(symmetric)
    );
    Ok(())
}

fn yes_no(b: Option<bool>) -> String {
    b.map_or("undecided".to_string(), |b| b.to_string())
}

/// One value at one frequency: a number, a pole, or a value beyond `f64`.
fn point_json(v: &Result<Complex64, AxisValueError>) -> Value {
    match v {
        Ok(z) => json!({ "value": complex_json(*z), "magnitude": z.norm(),
                         "phase_deg": z.arg().to_degrees() }),
        Err(AxisValueError::Pole { .. }) => json!({ "pole": true }),
        Err(e) => json!({ "error": e.to_string() }),
    }
}

fn point_text(v: &Result<Complex64, AxisValueError>) -> String {
    match v {
        Ok(z) => complex_text(*z),
        Err(AxisValueError::Pole { .. }) => "pole".to_string(),
        Err(e) => format!("no value ({e})"),
    }
}

fn render_exact(
    args: &TwoportArgs,
    out: &Converted<RationalFunction<Rational>>,
    count: Option<usize>,
    reciprocal: Option<bool>,
    symmetric: Option<bool>,
) -> anyhow::Result<()> {
    let names = entry_names(out.form);
    // The values at s = jW, exactly per entry; a pole is that entry's report, not an error.
    let values: Vec<_> = args.at.iter().map(|&w| out.values_on_axis(w)).collect();
    if args.json {
        let mut doc = json!({
            "form": out.form.name(),
            "reciprocal": reciprocal,
            "symmetric": symmetric,
        });
        z0_json(&mut doc, out.form, &out.z0);
        if args.at.is_empty() {
            let mut entries = serde_json::Map::new();
            for (i, j, name) in names {
                let e = &out.m[i][j];
                let mut v = function_json(&e.value);
                if let Some(q) = &e.sqrt {
                    v["sqrt_factor"] = json!(q.to_string());
                    v["text"] = json!(e.to_string());
                }
                entries.insert(name.to_string(), v);
            }
            doc["entries"] = entries.into();
        } else {
            doc["at"] = args
                .at
                .iter()
                .zip(&values)
                .map(|(&w, v)| {
                    let cell = |i: usize, j: usize| match &v[i][j] {
                        Ok(z) => complex_json(*z),
                        Err(_) => Value::Null,
                    };
                    let mut entries = serde_json::Map::new();
                    for (i, j, name) in names {
                        entries.insert(name.to_string(), point_json(&v[i][j]));
                    }
                    let poles: Vec<&str> = names
                        .iter()
                        .filter(|&&(i, j, _)| matches!(v[i][j], Err(AxisValueError::Pole { .. })))
                        .map(|&(_, _, n)| n)
                        .collect();
                    json!({
                        "w": w,
                        "matrix": [[cell(0, 0), cell(0, 1)], [cell(1, 0), cell(1, 1)]],
                        "entries": entries,
                        "pole": !poles.is_empty(),
                        "poles": poles,
                    })
                })
                .collect::<Vec<_>>()
                .into();
        }
        return print_json(&doc);
    }
    outln!("{}", heading(out.form, &out.z0, count));
    if args.at.is_empty() {
        for (i, j, name) in names {
            outln!("  {name} = {}", out.m[i][j]);
        }
    } else {
        for (&w, v) in args.at.iter().zip(&values) {
            outln!("  at s = j{}:", format_f64(w, 6));
            for (i, j, name) in names {
                outln!("    {name} = {}", point_text(&v[i][j]));
            }
        }
    }
    outln!(
        "reciprocal: {}, symmetric: {}",
        yes_no(reciprocal),
        yes_no(symmetric)
    );
    if out.form.is_wave() && args.z0.is_empty() {
        outln!("reference impedance: {DEFAULT_Z0} ohms at both ports (the default; --z0 R)");
    }
    Ok(())
}
