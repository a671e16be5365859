//! `cauer run FILE`: executes the steps of a `.bg` model in order and reports each one.
//!
//! The run is a pipeline over named results: a `synthesize` step binds the unknown's impedance
//! to its name (`Za`), `reduce ... as Zred` binds the reduced function, and later steps refer to
//! them. Every step prints a progress line on stderr and a section of the report on stdout; with
//! `--out DIR` the run also writes `report.md`, SVG plots and schematics, the SPICE netlist and
//! `results.json`; with `--json` it prints that JSON document on stdout instead of text.
//!
//! Which arithmetic each step uses: `derive`, `synthesize`, `check passivity`, `expand` and
//! `realize` are exact (big rationals); `reduce` is numerical (`f64`; its result is converted
//! exactly to rationals before it is tested and realized, and the report says so); plots are
//! `f64` frequency sweeps.
//!
//! A step that names something the run does not know, or that cannot be carried out, stops the
//! run with an error pointing at the step's line and column. When the model is the report's
//! flagship (`model submarine_actuator`), each number that the report publishes is compared with
//! ours, with the relative difference and the report's equation (see `crate::plant::report`).

use super::common::{print_json, CliError};
use crate::bondgraph::elaborate::{elaborate, Elaborated, ParameterMode};
use crate::bondgraph::tmatrix::{sections_of_graph, Section as SymSection, TwoPortForm};
use crate::domain::{Domain, ElectricalMapping, Frame};
use crate::lang::ast::{
    Argument, BinaryOp, Derivation, Expr, ExprKind, MatrixForm, Model, PlotKind, RealizationForm,
    ReductionMethod, Span, Step, StepKind, UnaryOp,
};
use crate::lang::diagnostic::line_col;
use crate::number::{format_f64, parse_decimal, rational_from_f64, Rational, Scalar};
use crate::plot::{Axis, Dash, Figure, Plot, Series};
use crate::poly::{logspace, FrequencyResponse, Poly, RationalFunction};
use crate::reduction::{reduce_transfer_function, OrderChoice, ReduceMethod, ReduceOptions};
use crate::symbolic::{eval_expr, Env, SymRational};
use crate::synthesis::{self, BandReject, Section, Target, UnknownKind};
use crate::twoport::{Form, TwoPort};
use anyhow::{anyhow, bail, Context};
use clap::Args;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

type Rf = RationalFunction<Rational>;

/// Arguments of `cauer run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// The `.bg` model to run.
    pub file: PathBuf,
    /// Write report.md, SVG plots and schematics, the SPICE netlist and results.json here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the JSON document of all results on stdout instead of the text report.
    #[arg(long)]
    pub json: bool,
    /// No progress lines on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

/// One comparison of a computed number with the report's published value.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// What is compared, such as `Za a4/b4`.
    pub quantity: String,
    /// The report's equation, such as `eq. 44`.
    pub equation: String,
    /// Our value.
    pub ours: f64,
    /// The report's value.
    pub report: f64,
    /// A remark (for instance where the report is inconsistent).
    pub remark: String,
}

impl Comparison {
    fn relative_difference(&self) -> f64 {
        (self.ours - self.report) / self.report.abs().max(f64::MIN_POSITIVE)
    }

    fn json(&self) -> Value {
        json!({
            "quantity": self.quantity,
            "equation": self.equation,
            "ours": self.ours,
            "report": self.report,
            "relative_difference": self.relative_difference(),
            "remark": self.remark,
        })
    }
}

/// What one step produced.
struct StepOut {
    /// A one-line summary for the progress line.
    summary: String,
    /// The section of the text report.
    text: String,
    /// The step's JSON document.
    json: Value,
}

/// The state of a run: the model, its elaboration and the named results so far.
struct Run<'a> {
    file: String,
    source: &'a str,
    model: Model,
    elab: Elaborated,
    /// Named exact functions: synthesized unknowns, reduced models, natural responses.
    functions: BTreeMap<String, Rf>,
    /// Named functions that came from floating-point computation (reduced models).
    from_float: BTreeMap<String, bool>,
    /// Files to write with `--out`: name and contents.
    files: Vec<(String, String)>,
    comparisons: Vec<Comparison>,
    /// The flagship's pieces, for its figures: plant impedance and desired response.
    flagship_plant: Option<Rf>,
    desired: Option<(String, Rf)>,
    natural: Option<Rf>,
}

/// The values of the report's flagship that cauer compares with (see NOTES.md for which of
/// them are consistent).
mod published {
    /// Eq. 44: numerator a4..a0 and denominator b4..b0.
    pub const EQ44_NUM: [f64; 5] = [2.63e18, 3.42e19, 9.50e19, 4.55e19, 5.00e18];
    pub const EQ44_DEN: [f64; 5] = [1.55e13, 4.43e13, 4.72e13, 2.22e13, 3.87e12];
    /// Eq. 45: the passive part b11, k12, b12.
    pub const EQ45_PASSIVE: [(&str, f64); 3] = [("b11", 1.70e5), ("k12", 9.16e7), ("b12", 1.10e8)];
    /// The Hankel singular values after eq. 51 ("G_error", in units of 1e6: NOTES.md item 2).
    pub const HSV: [f64; 4] = [1.5235e6, 0.8543e6, 0.0972e6, 0.0026e6];
    /// Eq. 53: Zred numerator and (monic) denominator.
    pub const EQ53_NUM: [f64; 3] = [1.702e5, 2.192e6, 6.498e5];
    pub const EQ53_DEN: [f64; 3] = [1.0, 0.7527, 0.4306];
    /// Eq. 54: b11, k12, b12, m21, b21.
    pub const EQ54: [(&str, f64); 5] = [
        ("b11", 1.70e5),
        ("k12", 2.06e6),
        ("b12", 4.36e6),
        ("m21", 6.917e6),
        ("b21", 1.932e6),
    ];
    /// Eq. 33 with NOTES.md's parameters.
    pub const KH: f64 = 88245.05;
}

impl<'a> Run<'a> {
    fn is_flagship(&self) -> bool {
        self.model
            .declaration
            .as_ref()
            .is_some_and(|d| d.name.name == "submarine_actuator")
    }

    fn compare(&mut self, quantity: &str, equation: &str, ours: f64, report: f64, remark: &str) {
        self.comparisons.push(Comparison {
            quantity: quantity.to_string(),
            equation: equation.to_string(),
            ours,
            report,
            remark: remark.to_string(),
        });
    }

    /// An error located at `span` of the model file.
    fn error_at(&self, span: Span, message: impl std::fmt::Display) -> anyhow::Error {
        let (line, col) = line_col(self.source, span.start);
        CliError(format!("error: {message}\n --> {}:{line}:{col}", self.file)).into()
    }

    /// The value of a named exact function, or of a parameter that is a function of `s`.
    fn function(&self, name: &str, span: Span) -> anyhow::Result<Rf> {
        if let Some(f) = self.functions.get(name) {
            return Ok(f.clone());
        }
        if let Some(v) = self.elab.env.get(name) {
            if let Ok(f) = univariate(v) {
                return Ok(f);
            }
        }
        Err(self.error_at(
            span,
            format!("no function named `{name}`: it must be a parameter, or the result of an earlier synthesize or reduce step"),
        ))
    }
}

/// A symbolic function with every parameter numeric, as an exact function of `s`.
fn univariate(v: &SymRational) -> anyhow::Result<Rf> {
    let (n, d) = v.to_univariate("s").map_err(|e| anyhow!("{e}"))?;
    Ok(RationalFunction::new(
        Poly::from_ascending(n),
        Poly::from_ascending(d),
    )?)
}

/// Evaluates the `plant` statements and binds their outputs (`stern.stiffness`) as exact
/// rationals (the `f64` the plant model computes, taken exactly).
pub fn plant_env(model: &Model) -> anyhow::Result<Env> {
    let mut env = Env::new();
    for plant in &model.plants {
        let mut args: Vec<(String, f64)> = Vec::new();
        for arg in &plant.args {
            let name =
                arg.name.as_ref().map(|n| n.name.clone()).ok_or_else(|| {
                    anyhow!("plant `{}`: arguments must be named", plant.name.name)
                })?;
            let value = eval_expr(&arg.value, &Env::new())
                .ok()
                .and_then(|v| v.as_constant())
                .ok_or_else(|| {
                    anyhow!(
                        "plant `{}`: argument `{name}` must be a number",
                        plant.name.name
                    )
                })?;
            args.push((name, value.to_f64()));
        }
        let built = crate::plant::builtin(&plant.builtin.dotted(), &args)
            .map_err(|e| anyhow!("plant `{}`: {e}", plant.name.name))?;
        for (attr, value) in built.attributes() {
            let exact = rational_from_f64(value).map_err(|e| anyhow!("{e}"))?;
            env.bind(
                &format!("{}.{attr}", plant.name.name),
                SymRational::constant(exact),
            );
        }
    }
    Ok(env)
}

/// Parses, checks and elaborates `source` numerically, with the plant outputs bound.
fn load(file: &str, source: &str) -> anyhow::Result<(Model, Elaborated, Vec<String>)> {
    let (model, report) = super::bondgraph::check_source(file, source);
    let errors: String = report
        .diagnostics
        .iter()
        .filter(|d| d.severity == "error")
        .map(|d| d.rendered.clone())
        .collect();
    if report.errors > 0 {
        return Err(CliError(format!("{errors}{file}: {} error(s)", report.errors)).into());
    }
    let model = model.ok_or_else(|| anyhow!("{file} is not a cauer model"))?;
    let env = plant_env(&model)?;
    let (elab, diags) = elaborate(&model, ParameterMode::Numeric, env);
    let errors: String = diags
        .iter()
        .filter(|d| d.is_error())
        .map(|d| d.render(file, source))
        .collect();
    if !errors.is_empty() {
        return Err(CliError(errors).into());
    }
    let warnings = diags
        .iter()
        .filter(|d| !d.is_error())
        .map(|d| d.render(file, source))
        .collect();
    Ok((model, elab, warnings))
}

/// Runs `cauer run`.
pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let file = args.file.display().to_string();
    let source =
        std::fs::read_to_string(&args.file).with_context(|| format!("cannot read {file}"))?;
    let (model, elab, warnings) = load(&file, &source)?;
    let progress = !args.quiet;
    for w in &warnings {
        eprint!("{w}");
    }
    let mut run = Run {
        file: file.clone(),
        source: &source,
        model,
        elab,
        functions: BTreeMap::new(),
        from_float: BTreeMap::new(),
        files: Vec::new(),
        comparisons: Vec::new(),
        flagship_plant: None,
        desired: None,
        natural: None,
    };
    let title = run
        .model
        .declaration
        .as_ref()
        .map(|d| {
            format!(
                "{}{}",
                d.name.name,
                d.title
                    .as_ref()
                    .map(|t| format!(": {t}"))
                    .unwrap_or_default()
            )
        })
        .unwrap_or_else(|| file.clone());
    let steps = run.model.steps.clone();
    let mut text = format!("# {title}\n\n");
    let mut step_json = Vec::new();
    for (i, step) in steps.iter().enumerate() {
        let t0 = Instant::now();
        let out = execute(&mut run, step).map_err(|e| {
            if e.downcast_ref::<CliError>().is_some() {
                e
            } else {
                run.error_at(
                    step.span,
                    format!("step {} (`{}`): {e:#}", i + 1, step.kind.keyword()),
                )
            }
        })?;
        if progress {
            eprintln!(
                "[{}/{}] {} ({:.1} ms)",
                i + 1,
                steps.len(),
                out.summary,
                t0.elapsed().as_secs_f64() * 1e3
            );
        }
        text.push_str(&format!(
            "## Step {}: {}\n\n{}\n",
            i + 1,
            out.summary,
            out.text.trim_end()
        ));
        text.push('\n');
        step_json.push(json!({
            "step": i + 1,
            "keyword": step.kind.keyword(),
            "statement": statement_text(&run, step),
            "summary": out.summary,
            "result": out.json,
        }));
    }
    if run.is_flagship() {
        flagship_figures(&mut run)?;
    }
    let comparisons: Vec<Value> = run.comparisons.iter().map(Comparison::json).collect();
    let doc = json!({
        "model": title,
        "file": file,
        "warnings": warnings,
        "steps": step_json,
        "comparisons": comparisons,
    });
    if !run.comparisons.is_empty() {
        text.push_str(&comparison_table(&run.comparisons));
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let mut md = text.clone();
        if run.is_flagship() {
            md.push_str(FLAGSHIP_NOTES);
        }
        run.files.push(("report.md".into(), md));
        run.files.push((
            "results.json".into(),
            serde_json::to_string_pretty(&doc)? + "\n",
        ));
        for (name, contents) in &run.files {
            let path = dir.join(name);
            std::fs::write(&path, contents)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        if progress {
            eprintln!("wrote {} file(s) to {}", run.files.len(), dir.display());
        }
    }
    if args.json {
        print_json(&doc)?;
    } else {
        print!("{text}");
    }
    if progress {
        eprintln!("done in {:.1} ms", started.elapsed().as_secs_f64() * 1e3);
    }
    Ok(())
}

fn statement_text(run: &Run<'_>, step: &Step) -> String {
    run.source
        .get(step.span.start..step.span.end)
        .unwrap_or("")
        .trim()
        .to_string()
}

fn comparison_table(cs: &[Comparison]) -> String {
    let mut t = String::from("## Comparison with the report's published values\n\n");
    t.push_str("| quantity | equation | cauer | report | difference | remark |\n");
    t.push_str("|---|---|---|---|---|---|\n");
    for c in cs {
        t.push_str(&format!(
            "| {} | {} | {} | {} | {:+.2} % | {} |\n",
            c.quantity,
            c.equation,
            format_f64(c.ours, 5),
            format_f64(c.report, 5),
            100.0 * c.relative_difference(),
            c.remark
        ));
    }
    t.push('\n');
    t
}

const FLAGSHIP_NOTES: &str = "## Where the report is inconsistent, and what cauer does\n\n\
- Eq. 33 gives the hydrodynamic stiffness as a magnitude: the moment restores the surface, so the\n  \
plant is `Zp = Jt s + B + kh/s` with `kh > 0` (the report writes `-Ko/s`).\n\
- Eq. 30 is Hoerner's *inverse* lift-curve slope; `C_s = 1/c_h`.\n\
- Eq. 43 prints the band-reject function with `s` replaced by 1: a typo; eq. 39 is used.\n\
- Eq. 44 and the C, D of eq. 51 disagree on `Za(0)` by about 2 %; the Hankel singular values and\n  \
eq. 52-54 were computed from eq. 51 and inherit it, so they agree only to a few percent.\n\
- \"G_error\" holds the Hankel singular values in units of 1e6, not errors; the bound of D.1 is\n  \
an inequality, `||G - Gr||_inf <= 2 sum(discarded)`.\n\
- A12 of eq. 51 is exactly `-2749/900 = -3.05444`, not `-3.055`.\n\
- The poles of eq. 44 are real and double (-3/5, -5/6); the \"complex roots\" of C.6 come from\n  \
rounding; eq. 45's quadratic terms are the `r/(s-p)^2` terms of these double poles.\n\
- Balanced truncation does not preserve positive realness in general (C.6 says it does); cauer\n  \
tests the reduced model exactly.\n\
- Eq. 58 swaps names and inverts the scaling: behind a motor gyrator `K_T` the electrical port\n  \
shows `Z_e = K_T^2 / Zred`, the dual network scaled by `K_T^2`. The matrices called Z in eq.\n  \
55-57 are transmission matrices.\n\
- Dampers are in N s/m (rotational: N m s/rad), not N/s; eq. 54's `m21 s` acts on a relative\n  \
acceleration: a two-terminal inerter, not a mass.\n";

fn execute(run: &mut Run<'_>, step: &Step) -> anyhow::Result<StepOut> {
    match &step.kind {
        StepKind::Derive {
            derivation,
            target,
            form,
        } => derive(run, *derivation, &target.name, *form),
        StepKind::Synthesize {
            unknown,
            model,
            lhs,
            rhs,
        } => synthesize(run, &unknown.name, &model.name, lhs, rhs, step.span),
        StepKind::CheckPassivity { target } => {
            let z = run.function(&target.name, target.span)?;
            passivity(run, &target.name, &z)
        }
        StepKind::Expand { target } => {
            let z = run.function(&target.name, target.span)?;
            expand(run, &target.name, &z)
        }
        StepKind::Reduce {
            target,
            order,
            method,
            result,
        } => {
            let z = run.function(&target.name, target.span)?;
            let result = result
                .as_ref()
                .map(|r| r.name.clone())
                .unwrap_or_else(|| format!("{}_r{order}", target.name));
            reduce(run, &target.name, &z, *order as usize, *method, &result)
        }
        StepKind::Realize {
            target,
            form,
            domain,
            options,
            result,
        } => {
            let z = run.function(&target.name, target.span)?;
            let result = result
                .as_ref()
                .map(|r| r.name.clone())
                .unwrap_or_else(|| format!("{}_network", target.name));
            realize(
                run,
                &target.name,
                &z,
                *form,
                domain.map(|d| d.domain),
                options,
                &result,
            )
        }
        StepKind::Plot { kind, targets } => plot(run, *kind, targets, step.span),
        StepKind::Simulate { scenario } => simulate(run, &scenario.name, scenario.span),
    }
}

// ---------------------------------------------------------------------------------------------
// derive
// ---------------------------------------------------------------------------------------------

fn derive(
    run: &mut Run<'_>,
    derivation: Derivation,
    target: &str,
    form: Option<MatrixForm>,
) -> anyhow::Result<StepOut> {
    use super::bondgraph::{
        render_state, render_tmatrix, state_report, tmatrix_report, Target as BgTarget,
    };
    match derivation {
        Derivation::TransmissionMatrix => {
            let form = match form.unwrap_or(MatrixForm::Transmission) {
                MatrixForm::Transmission => TwoPortForm::Abcd,
                MatrixForm::Impedance => TwoPortForm::Z,
                MatrixForm::Admittance => TwoPortForm::Y,
                MatrixForm::Hybrid => TwoPortForm::H,
                MatrixForm::InverseHybrid => TwoPortForm::G,
            };
            let which = if run.model.chain(target).is_some() {
                BgTarget::Chain(target.to_string())
            } else {
                BgTarget::Graph(target.to_string())
            };
            // The symbolic matrix keeps the parameter names (eq. 41-42 as printed).
            let env = plant_env(&run.model)?;
            let (sym_elab, _) = elaborate(&run.model, ParameterMode::Symbolic, env);
            let r = tmatrix_report(&run.model, &sym_elab, Some(which), true, form, None)?;
            let text = format!(
                "{}\nLaTeX:\n{}",
                render_tmatrix(&r, false),
                render_tmatrix(&r, true)
            );
            Ok(StepOut {
                summary: format!("transmission matrix of `{target}` (symbolic, exact)"),
                text,
                json: serde_json::to_value(&r)?,
            })
        }
        Derivation::StateSpace | Derivation::Causality => {
            let r = state_report(&run.model, &run.elab, Some(target), false, false, None)?;
            Ok(StepOut {
                summary: format!("state equations of `{target}` (exact)"),
                text: render_state(&r, false),
                json: serde_json::to_value(&r)?,
            })
        }
    }
}

// ---------------------------------------------------------------------------------------------
// synthesize
// ---------------------------------------------------------------------------------------------

/// How the unknown appears in a section.
enum UnknownIn {
    /// The section's value is the unknown's symbol.
    Direct,
    /// The section's value is the reciprocal of the unknown's symbol.
    Reciprocal,
}

fn unknown_in(v: &SymRational, unknown: &str) -> Option<UnknownIn> {
    let var = SymRational::var(unknown);
    if *v == var {
        return Some(UnknownIn::Direct);
    }
    if var.inv().is_ok_and(|inv| *v == inv) {
        return Some(UnknownIn::Reciprocal);
    }
    None
}

/// The numeric sections of a chain or two-port graph with the unknown marked, and how the
/// unknown's symbol relates to the solved section value (itself or its reciprocal).
fn numeric_sections(
    run: &Run<'_>,
    model: &str,
    unknown: &str,
) -> anyhow::Result<(Vec<Section>, UnknownIn)> {
    let sym: Vec<SymSection> = if let Some(c) = run.elab.chain(model) {
        c.sections.clone()
    } else if let Some(g) = run.elab.graph(model) {
        sections_of_graph(g)?
    } else {
        bail!("no chain or bond graph named `{model}`");
    };
    let mut flat = Vec::new();
    flatten(&sym, &mut flat);
    let mut out = Vec::new();
    let mut relation = None;
    let mut found = 0;
    for s in flat {
        let (value, series) = match &s {
            SymSection::Series(v) => (v.clone(), true),
            SymSection::Shunt(v) => (v.clone(), false),
            SymSection::Transformer(n) | SymSection::Gyrator(n) => {
                let c = univariate(&apply_limits(run, n)?)?;
                let k = match c.at_zero() {
                    crate::poly::Limit::Finite(k)
                        if c.is_polynomial() && c.num().degree_or_zero() == 0 =>
                    {
                        k
                    }
                    _ => bail!("a transformer or gyrator modulus must be a constant, not `{c}`"),
                };
                out.push(Section::Known(if matches!(s, SymSection::Transformer(_)) {
                    TwoPort::transformer(k)?
                } else {
                    TwoPort::gyrator(k)?
                }));
                continue;
            }
            SymSection::Chain(_) => unreachable!("flattened"),
        };
        if let Some(how) = unknown_in(&value, unknown) {
            found += 1;
            relation = Some(how);
            out.push(Section::Unknown(if series {
                UnknownKind::SeriesImpedance
            } else {
                UnknownKind::ShuntAdmittance
            }));
            continue;
        }
        if value.variables().contains(unknown) {
            bail!("the unknown `{unknown}` must be alone in its section (not summed with other elements)");
        }
        let f = univariate(&apply_limits(run, &value)?)
            .with_context(|| "a section still has symbolic parameters")?;
        out.push(Section::Known(if series {
            TwoPort::series(f)
        } else {
            TwoPort::shunt(f)
        }));
    }
    match (found, relation) {
        (1, Some(how)) => Ok((out, how)),
        (0, _) => bail!("`{model}` has no section holding the unknown `{unknown}`"),
        (n, _) => bail!("the unknown `{unknown}` appears in {n} sections"),
    }
}

fn flatten(sections: &[SymSection], out: &mut Vec<SymSection>) {
    for s in sections {
        match s {
            SymSection::Chain(inner) => flatten(inner, out),
            other => out.push(other.clone()),
        }
    }
}

fn apply_limits(run: &Run<'_>, v: &SymRational) -> anyhow::Result<SymRational> {
    let mut v = v.clone();
    for (var, to) in &run.elab.limits {
        if v.variables().contains(var) {
            v = v.limit(var, *to).map_err(|e| anyhow!("{e}"))?;
        }
    }
    Ok(v)
}

/// Which port a name refers to: a port name, `port1`/`port2`, or a node on a port's bond.
fn port_of(run: &Run<'_>, model: &str, name: &str) -> Option<usize> {
    match name {
        "port1" | "p1" => return Some(1),
        "port2" | "p2" => return Some(2),
        _ => {}
    }
    let graph = run.model.bond_graph(model)?;
    for (k, port) in graph.ports.iter().enumerate() {
        if port.name.name == name {
            return Some(k + 1);
        }
        if let Some(b) = graph.bond(&port.bond.name) {
            if b.from.name == name || b.to.name == name {
                return Some(k + 1);
            }
        }
    }
    None
}

/// The canonical-form entry a response `flow(a)/effort(b)` (or `effort/flow`) denotes, with the
/// other port's flow held at zero.
/// The canonical-form entry that a response `signal(X) / signal(Y)` names, its name (`H22`) and
/// the termination it implies (which signal of which port is held at zero).
fn response_target(
    run: &Run<'_>,
    model: &str,
    lhs: &Expr,
) -> anyhow::Result<(Target, String, String)> {
    let ExprKind::Binary {
        op: BinaryOp::Div,
        lhs: top,
        rhs: bottom,
    } = &lhs.kind
    else {
        return Err(run.error_at(
            lhs.span,
            "the response must read `flow(X)/effort(Y)` or `effort(X)/flow(Y)`",
        ));
    };
    let signal = |e: &Expr| -> anyhow::Result<(String, usize)> {
        if let ExprKind::Call { callee, args } = &e.kind {
            if let [Argument {
                value, name: None, ..
            }] = args.as_slice()
            {
                if let ExprKind::Name(p) = &value.kind {
                    let port = port_of(run, model, &p.dotted()).ok_or_else(|| {
                        run.error_at(
                            value.span,
                            format!("`{p}` is not on a port of `{model}`: name a port, or an element or junction on a port's bond"),
                        )
                    })?;
                    return Ok((callee.dotted(), port));
                }
            }
        }
        Err(run.error_at(e.span, "expected `flow(NAME)` or `effort(NAME)`"))
    };
    let (kt, pt) = signal(top)?;
    let (kb, pb) = signal(bottom)?;
    // Z, Y, H and G take both flows entering their ports. A ratio of signals is the entry of the
    // form whose inputs are the denominator's signal and the other port's held-zero signal:
    // Z (flows in, efforts out), Y (efforts in), H (flow 1 and effort 2 in), G (effort 1 and
    // flow 2 in).
    let held = |port: usize, kind: &str| format!("{kind} at port {port} held at zero");
    let (target, condition) =
        match (kt.as_str(), pt, kb.as_str(), pb) {
            // At one port: driving-point functions.
            ("flow", 2, "effort", 2) => (Target::entry(Form::H, 2, 2), held(1, "flow")),
            ("effort", 2, "flow", 2) => (Target::entry(Form::Z, 2, 2), held(1, "flow")),
            ("flow", 1, "effort", 1) => (Target::entry(Form::G, 1, 1), held(2, "flow")),
            ("effort", 1, "flow", 1) => (Target::entry(Form::Z, 1, 1), held(2, "flow")),
            // Across the ports: transfer functions.
            ("effort", 2, "flow", 1) => (Target::entry(Form::Z, 2, 1), held(2, "flow")),
            ("effort", 1, "flow", 2) => (Target::entry(Form::Z, 1, 2), held(1, "flow")),
            ("flow", 2, "effort", 1) => (Target::entry(Form::Y, 2, 1), held(2, "effort")),
            ("flow", 1, "effort", 2) => (Target::entry(Form::Y, 1, 2), held(1, "effort")),
            ("effort", 2, "effort", 1) => (Target::entry(Form::G, 2, 1), held(2, "flow")),
            ("effort", 1, "effort", 2) => (Target::entry(Form::H, 1, 2), held(1, "flow")),
            ("flow", 2, "flow", 1) => (Target::entry(Form::H, 2, 1), held(2, "effort")),
            ("flow", 1, "flow", 2) => (Target::entry(Form::G, 1, 2), held(1, "effort")),
            _ if pt == pb => return Err(run.error_at(
                lhs.span,
                "at one port the response must divide a flow by an effort or an effort by a flow",
            )),
            _ => {
                return Err(run.error_at(
                    lhs.span,
                    "the response must be a ratio of `flow(X)` and `effort(Y)` signals",
                ))
            }
        };
    let name = format!("{}{}{}", target.form.name(), target.row, target.col);
    Ok((target, name, condition))
}

/// Evaluates a desired-response expression: numbers, `s`, parameters, named functions,
/// `natural`, and the spec builders `bandreject(tau1, tau2, alpha, n)`, `gain(k)`,
/// `leadlag(tz, tp)`.
///
/// `natural` is the natural response, or why it does not exist (a series unknown of zero can
/// short a port, so that the requested form has no natural response); that is an error only
/// where the expression uses `natural`.
fn eval_response(run: &Run<'_>, e: &Expr, natural: &Result<Rf, String>) -> anyhow::Result<Rf> {
    let recurse = |x: &Expr| eval_response(run, x, natural);
    Ok(match &e.kind {
        ExprKind::Number(t) => RationalFunction::constant(parse_decimal(t)?),
        ExprKind::Name(p) => match p.dotted().as_str() {
            "s" => RationalFunction::s(),
            "natural" => natural.clone().map_err(|why| {
                run.error_at(
                    e.span,
                    format!("the natural response does not exist: {why}"),
                )
            })?,
            other => run.function(other, e.span)?,
        },
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => -recurse(operand)?,
        ExprKind::Binary { op, lhs, rhs } => {
            let a = recurse(lhs)?;
            if *op == BinaryOp::Pow {
                let n = recurse(rhs)?;
                let k = match n.at_zero() {
                    crate::poly::Limit::Finite(k) if n.is_polynomial() && k.is_integer() => k,
                    _ => return Err(run.error_at(rhs.span, "the exponent must be an integer")),
                };
                let k: i32 = k
                    .to_integer()
                    .try_into()
                    .map_err(|_| run.error_at(rhs.span, "exponent too large"))?;
                return Ok(a.pow(k)?);
            }
            let b = recurse(rhs)?;
            match op {
                BinaryOp::Add => &a + &b,
                BinaryOp::Sub => &a - &b,
                BinaryOp::Mul => &a * &b,
                BinaryOp::Div => a
                    .checked_div(&b)
                    .map_err(|_| run.error_at(rhs.span, "division by zero"))?,
                BinaryOp::Pow => unreachable!("handled above"),
            }
        }
        ExprKind::Call { callee, args } => {
            let named = |key: &str, pos: usize| -> anyhow::Result<Rational> {
                let arg = args
                    .iter()
                    .find(|a| a.name.as_ref().is_some_and(|n| n.name == key))
                    .or_else(|| args.get(pos).filter(|a| a.name.is_none()))
                    .ok_or_else(|| run.error_at(e.span, format!("`{callee}` needs `{key}`")))?;
                let v = recurse(&arg.value)?;
                match v.at_zero() {
                    crate::poly::Limit::Finite(k)
                        if v.is_polynomial() && v.num().degree_or_zero() == 0 =>
                    {
                        Ok(k)
                    }
                    _ => Err(run.error_at(arg.span, format!("`{key}` must be a constant"))),
                }
            };
            match callee.dotted().as_str() {
                "bandreject" => {
                    let n = named("n", 3)?;
                    let n: u32 = n
                        .to_integer()
                        .try_into()
                        .ok()
                        .filter(|_| n.is_integer())
                        .ok_or_else(|| run.error_at(e.span, "`n` must be a positive integer"))?;
                    BandReject {
                        tau1: named("tau1", 0)?,
                        tau2: named("tau2", 1)?,
                        alpha: named("alpha", 2)?,
                        n,
                    }
                    .function()
                    .map_err(|err| run.error_at(e.span, err))?
                }
                "gain" => synthesis::gain(named("k", 0)?),
                "leadlag" => synthesis::lead_lag(&named("tz", 0)?, &named("tp", 1)?)
                    .map_err(|err| run.error_at(e.span, err))?,
                other => {
                    return Err(run.error_at(
                        callee.span,
                        format!("unknown function `{other}`: use natural, bandreject(tau1, tau2, alpha, n), gain(k) or leadlag(tz, tp)"),
                    ))
                }
            }
        }
    })
}

/// The roots of an exact polynomial from its square-free decomposition: rational roots exactly
/// (a linear square-free factor), the others numerically, each with its multiplicity. A double
/// root stays one double root instead of a pair of nearby complex roots (NOTES.md item 4).
fn exact_roots(p: &Poly<Rational>) -> Vec<String> {
    let mut out = Vec::new();
    for (factor, multiplicity) in p.square_free() {
        let times = if multiplicity > 1 {
            format!(" (x{multiplicity})")
        } else {
            String::new()
        };
        if factor.degree() == Some(1) {
            let root = -factor.coeff(0) / factor.coeff(1);
            out.push(format!("{root}{times}"));
        } else if let Some((r1, r2)) = rational_quadratic_roots(&factor) {
            out.push(format!("{r1}{times}"));
            out.push(format!("{r2}{times}"));
        } else {
            for z in crate::poly::roots(&factor.map_f64()) {
                out.push(format!("{}{times}", super::common::complex_text(z)));
            }
        }
    }
    if out.is_empty() {
        out.push("none".to_string());
    }
    out
}

/// The two roots of a quadratic with rational coefficients when both are rational (its
/// discriminant is the square of a rational).
fn rational_quadratic_roots(p: &Poly<Rational>) -> Option<(Rational, Rational)> {
    use num_traits::Signed;
    if p.degree() != Some(2) {
        return None;
    }
    let (a, b, c) = (p.coeff(2), p.coeff(1), p.coeff(0));
    let four = Rational::from_integer(4.into());
    let disc = &b * &b - four * &a * &c;
    if disc.is_negative() {
        return None;
    }
    let (n, d) = (disc.numer().clone(), disc.denom().clone());
    let (rn, rd) = (n.sqrt(), d.sqrt());
    if &rn * &rn != n || &rd * &rd != d {
        return None;
    }
    let root = Rational::new(rn, rd);
    let two_a = Rational::from_integer(2.into()) * &a;
    Some(((-&b - &root) / &two_a, (-&b + &root) / &two_a))
}

fn coefficients_text(p: &Poly<Rational>) -> String {
    p.descending()
        .iter()
        .map(|c| format_f64(c.to_f64(), 6))
        .collect::<Vec<_>>()
        .join(", ")
}

fn function_summary(name: &str, f: &Rf) -> String {
    format!(
        "{name}(s) = N(s)/D(s), degrees {}/{}\n  N: [{}]\n  D: [{}]   (descending powers of s; exact values in the JSON)\n",
        f.num().degree_or_zero(),
        f.den().degree_or_zero(),
        coefficients_text(f.num()),
        coefficients_text(f.den())
    )
}

fn synthesize(
    run: &mut Run<'_>,
    unknown: &str,
    model: &str,
    lhs: &Expr,
    rhs: &Expr,
    span: Span,
) -> anyhow::Result<StepOut> {
    let (sections, relation) =
        numeric_sections(run, model, unknown).map_err(|e| run.error_at(span, e))?;
    let (target, entry_name, condition) = response_target(run, model, lhs)?;
    let natural_or = synthesis::solve::response(&sections, target, None).map_err(|e| e.to_string());
    let desired = eval_response(run, rhs, &natural_or)?;
    let solution = synthesis::solve(&sections, target, &desired)?;
    // The unknown's symbol is the solved section value or its reciprocal; later steps refer to
    // it by name. The element's impedance is a series value itself, a shunt value's reciprocal.
    let symbol_value = match relation {
        UnknownIn::Direct => solution.unknown.clone(),
        UnknownIn::Reciprocal => solution.unknown.inv()?,
    };
    let impedance = match solution.kind {
        UnknownKind::SeriesImpedance => solution.unknown.clone(),
        UnknownKind::ShuntAdmittance => solution.unknown.inv()?,
    };
    run.functions
        .insert(unknown.to_string(), symbol_value.clone());
    if let Ok(natural) = &natural_or {
        run.functions.insert("natural".to_string(), natural.clone());
        run.natural = Some(natural.clone());
        // The plant impedance seen by the unknown: 1/natural for the flagship's H22.
        if let Ok(zp) = natural.inv() {
            run.flagship_plant = Some(zp);
        }
    }
    run.desired = Some((entry_name.clone(), desired.clone()));
    let natural_text = match &natural_or {
        Ok(n) => n.to_string(),
        Err(why) => format!("none ({why})"),
    };
    // Check: the chain with the solution meets the target exactly.
    let achieved = synthesis::solve::response(&sections, target, Some(&impedance))?;
    let meets = achieved == desired;
    let mut text = format!(
        "response {entry_name} ({condition}), solved exactly for `{unknown}`\n\
         natural response (unknown impedance zero): {natural_text}\n\
         desired response: {desired}\n"
    );
    text.push_str(&function_summary(unknown, &symbol_value));
    text.push_str(&format!(
        "  as exact rationals: {symbol_value}\n  check: the chain with {unknown} meets the desired response exactly: {meets}\n"
    ));
    if symbol_value != impedance {
        text.push_str(&format!(
            "  the element's impedance is 1/{unknown} = {impedance}\n"
        ));
    }
    text.push_str(&format!(
        "  poles (exact where rational, with multiplicity): {}\n",
        exact_roots(symbol_value.den()).join(", ")
    ));
    if run.is_flagship() {
        let b4 = published::EQ44_DEN[0];
        let scale = impedance.den().leading().to_f64();
        let ours = |p: &Poly<Rational>| -> Vec<f64> {
            p.descending().iter().map(|c| c.to_f64() / scale).collect()
        };
        let (ours_num, ours_den) = (ours(impedance.num()), ours(impedance.den()));
        if ours_num.len() == 5 && ours_den.len() == 5 {
            for (k, (ours, report)) in ours_num.iter().zip(published::EQ44_NUM).enumerate() {
                run.compare(
                    &format!("{unknown} a{}/b4", 4 - k),
                    "eq. 44",
                    *ours,
                    report / b4,
                    "printed to 3 digits",
                );
            }
            for (k, (ours, report)) in ours_den.iter().zip(published::EQ44_DEN).enumerate().skip(1)
            {
                run.compare(
                    &format!("{unknown} b{}/b4", 4 - k),
                    "eq. 44",
                    *ours,
                    report / b4,
                    "printed to 3 digits",
                );
            }
        }
        if let Some(kh) = run.elab.env.get("kh").and_then(|v| v.as_constant()) {
            run.compare(
                "k_h [N m/rad]",
                "eq. 33",
                kh.to_f64(),
                published::KH,
                "NOTES.md value",
            );
        }
    }
    let fj = |f: &Rf| super::tf::function_json(f);
    Ok(StepOut {
        summary: format!(
            "synthesized `{unknown}` of degree {}/{} exactly",
            symbol_value.num().degree_or_zero(),
            symbol_value.den().degree_or_zero()
        ),
        text,
        json: json!({
            "unknown": unknown,
            "response": entry_name,
            "termination": condition,
            "natural": natural_or.as_ref().map(fj).unwrap_or(Value::Null),
            "desired": fj(&desired),
            "value": fj(&symbol_value),
            "impedance": fj(&impedance),
            "meets_desired_exactly": meets,
        }),
    })
}

// ---------------------------------------------------------------------------------------------
// passivity and partial fractions
// ---------------------------------------------------------------------------------------------

fn passivity(run: &mut Run<'_>, name: &str, z: &Rf) -> anyhow::Result<StepOut> {
    let report = crate::passivity::is_positive_real(z);
    let mut text = super::passivity::report_text(z, &report);
    if run.from_float.get(name).copied().unwrap_or(false) {
        text.push_str(
            "note: this function came from a floating-point computation; its f64 coefficients were tested exactly as the rationals they are\n",
        );
    }
    Ok(StepOut {
        summary: format!(
            "`{name}` is {}positive real (exact certificate)",
            if report.positive_real { "" } else { "NOT " }
        ),
        text,
        json: super::passivity::report_json(z, &report),
    })
}

fn expand(run: &mut Run<'_>, name: &str, z: &Rf) -> anyhow::Result<StepOut> {
    let split = synthesis::split_passive(z);
    let text = super::passivity::split_text(&split);
    if run.is_flagship() {
        for (label, value) in passive_parameters(&split) {
            if let Some((_, report)) = published::EQ45_PASSIVE.iter().find(|(l, _)| *l == label) {
                run.compare(label, "eq. 45", value, *report, "passive part of C.3");
            }
        }
    }
    Ok(StepOut {
        summary: format!("partial fractions of `{name}` (exact) and its passive/active split"),
        text,
        json: super::passivity::split_json(&split),
    })
}

/// The report's names for the passive part of eq. 45: a constant `b11` and one spring-damper
/// term `k12/(s + k12/b12)`.
fn passive_parameters(split: &synthesis::PassiveSplit) -> Vec<(&'static str, f64)> {
    let z = &split.passive;
    let (q, r) = z.polynomial_part();
    let mut out = Vec::new();
    if q.degree_or_zero() == 0 && !q.is_zero() {
        out.push(("b11", q.coeff(0).to_f64()));
    }
    // r = k/(s + a): k12 = k, b12 = k/a.
    if r.den().degree() == Some(1) && r.num().degree_or_zero() == 0 && !r.is_zero() {
        let k = r.num().coeff(0).to_f64();
        let a = r.den().coeff(0).to_f64();
        out.push(("k12", k));
        if a != 0.0 {
            out.push(("b12", k / a));
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// reduce
// ---------------------------------------------------------------------------------------------

fn reduce(
    run: &mut Run<'_>,
    name: &str,
    z: &Rf,
    order: usize,
    method: Option<ReductionMethod>,
    result: &str,
) -> anyhow::Result<StepOut> {
    let num: Vec<f64> = z.num().descending().iter().map(|c| c.to_f64()).collect();
    let den: Vec<f64> = z.den().descending().iter().map(|c| c.to_f64()).collect();
    let method = match method.unwrap_or(ReductionMethod::Balanced) {
        ReductionMethod::Balanced => ReduceMethod::Balanced,
        ReductionMethod::PositiveRealBalanced => ReduceMethod::PositiveReal,
    };
    let opts = ReduceOptions {
        order: OrderChoice::Fixed(order),
        method,
        stable_part_only: false,
    };
    let (out, rn, rd) = reduce_transfer_function(&num, &den, &opts)?;
    let reduced_f64 = RationalFunction::new(
        Poly::from_descending(rn.clone()),
        Poly::from_descending(rd.clone()),
    )?;
    let reduced = Rf::from_f64_exact(&reduced_f64)?;
    run.functions.insert(result.to_string(), reduced.clone());
    run.from_float.insert(result.to_string(), true);
    let exact_pr = crate::passivity::is_positive_real(&reduced);
    let lead = rd[0];
    let mut text = format!(
        "{} of `{name}` to order {order} (f64)\n",
        match method {
            ReduceMethod::Balanced => "square-root balanced truncation",
            ReduceMethod::MatchDc => "balanced singular perturbation",
            ReduceMethod::PositiveReal => "positive-real balanced truncation",
        }
    );
    text.push_str(&format!(
        "Hankel singular values: [{}]\n",
        out.hsv
            .iter()
            .map(|v| format_f64(*v, 5))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    text.push_str(&format!(
        "a priori bound 2*sum(discarded) = {}; achieved H-inf error = {} at w = {} rad/s (certified upper bound {})\n",
        format_f64(out.error_bound, 5),
        format_f64(out.hinf_error.value, 5),
        format_f64(out.hinf_error.omega, 4),
        format_f64(out.hinf_error.upper, 5)
    ));
    text.push_str(&format!(
        "{result}(s) = ({}) / ({})\n",
        rn.iter()
            .map(|c| format_f64(c / lead, 6))
            .collect::<Vec<_>>()
            .join(", "),
        rd.iter()
            .map(|c| format_f64(c / lead, 6))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    text.push_str(&format!(
        "exact positive-real test of {result} (its f64 coefficients taken exactly): {}\n",
        if exact_pr.positive_real {
            "positive real"
        } else {
            "NOT positive real"
        }
    ));
    if run.is_flagship() && order == 2 {
        for (k, v) in published::HSV.iter().enumerate() {
            if let Some(ours) = out.hsv.get(k) {
                run.compare(
                    &format!("Hankel singular value {}", k + 1),
                    "after eq. 51",
                    *ours,
                    *v,
                    "report's values are in units of 1e6 (NOTES 2); eq. 51 is 2 % off eq. 44",
                );
            }
        }
        if rn.len() == 3 && rd.len() == 3 {
            for (k, (ours, report)) in rn.iter().zip(published::EQ53_NUM).enumerate() {
                run.compare(
                    &format!("{result} numerator s^{}", 2 - k),
                    "eq. 53",
                    ours / lead,
                    report,
                    "inherits eq. 51's 2 %",
                );
            }
            for (k, (ours, report)) in rd.iter().zip(published::EQ53_DEN).enumerate().skip(1) {
                run.compare(
                    &format!("{result} denominator s^{}", 2 - k),
                    "eq. 53",
                    ours / lead,
                    report,
                    "inherits eq. 51's 2 %",
                );
            }
        }
    }
    Ok(StepOut {
        summary: format!(
            "reduced `{name}` to order {order} as `{result}` (bound {}, achieved {}; {})",
            format_f64(out.error_bound, 3),
            format_f64(out.hinf_error.value, 3),
            if exact_pr.positive_real {
                "positive real"
            } else {
                "not positive real"
            }
        ),
        text,
        json: json!({
            "target": name,
            "result": result,
            "order": order,
            "hsv": out.hsv,
            "error_bound": out.error_bound,
            "hinf_error": out.hinf_error.value,
            "hinf_error_frequency": if out.hinf_error.omega.is_finite() { json!(out.hinf_error.omega) } else { json!("inf") },
            "num": rn,
            "den": rd,
            "positive_real_exact": exact_pr.positive_real,
        }),
    })
}

// ---------------------------------------------------------------------------------------------
// realize
// ---------------------------------------------------------------------------------------------

fn realize(
    run: &mut Run<'_>,
    name: &str,
    z: &Rf,
    form: Option<RealizationForm>,
    domain: Option<crate::lang::ast::Domain>,
    options: &[Argument],
    result: &str,
) -> anyhow::Result<StepOut> {
    use super::realize::{render, FormatArg};
    use crate::realization::Method;
    let method = match form {
        None => Method::Auto,
        Some(RealizationForm::Foster1) => Method::Foster1,
        Some(RealizationForm::Foster2) => Method::Foster2,
        Some(RealizationForm::Cauer1) => Method::Cauer1,
        Some(RealizationForm::Cauer2) => Method::Cauer2,
        Some(RealizationForm::Ladder) => Method::Ladder,
        Some(RealizationForm::Brune) => Method::Brune,
        Some(RealizationForm::BottDuffin) => Method::BottDuffin,
    };
    let option = |key: &str| -> anyhow::Result<Option<Rational>> {
        match options
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| n.name == key))
        {
            None => Ok(None),
            Some(a) => {
                let v = eval_expr(&a.value, &run.elab.env)
                    .ok()
                    .and_then(|v| v.as_constant())
                    .ok_or_else(|| run.error_at(a.span, format!("`{key}` must be a number")))?;
                Ok(Some(v))
            }
        }
    };
    for a in options {
        let key = a.name.as_ref().map(|n| n.name.as_str()).unwrap_or("");
        if !matches!(key, "kt" | "grounded") {
            return Err(run.error_at(a.span, format!("unknown option `{key}`: realize takes kt = VALUE (electrical) and grounded = 1 (translational)")));
        }
    }
    let kt = option("kt")?;
    let grounded = option("grounded")?.is_some_and(|v| !v.is_zero());
    let domain = match domain.unwrap_or(crate::lang::ast::Domain::Electrical) {
        crate::lang::ast::Domain::Translational => Domain::Translational {
            frame: if grounded {
                Frame::Grounded
            } else {
                Frame::Floating
            },
        },
        crate::lang::ast::Domain::Rotational => Domain::Rotational,
        crate::lang::ast::Domain::Electrical => Domain::Electrical {
            mapping: match kt {
                Some(kt) => ElectricalMapping::Motor { kt },
                None => ElectricalMapping::Impedance,
            },
        },
        crate::lang::ast::Domain::Hydraulic => {
            bail!("hydraulic networks are not supported by realize")
        }
    };
    let text = render(z, method, &domain, FormatArg::Text, result)?;
    let svg = render(z, method, &domain, FormatArg::Svg, result)?;
    let json_text = render(z, method, &domain, FormatArg::Json, result)?;
    let doc: Value = serde_json::from_str(&json_text).unwrap_or(Value::Null);
    let dname = domain.name();
    run.files.push((format!("{result}_{dname}.svg"), svg));
    if matches!(domain, Domain::Electrical { .. }) {
        let spice = render(z, method, &domain, FormatArg::Spice, result)?;
        run.files.push((format!("{result}.cir"), spice));
    }
    if run.is_flagship() {
        if let Some(elements) = doc.get("elements").and_then(|e| e.as_array()) {
            flagship_ladder_comparison(run, elements, &domain);
        }
    }
    Ok(StepOut {
        summary: format!("realized `{name}` as `{result}` in the {dname} domain (verified)"),
        text,
        json: doc,
    })
}

/// Compares a realized flagship ladder with eq. 54 element by element: the spring with `k12`,
/// the inerter with `m21`, and the three dampers with `b11 < b21 < b12` in order of size.
fn flagship_ladder_comparison(run: &mut Run<'_>, elements: &[Value], domain: &Domain) {
    if !domain.is_mechanical() {
        return;
    }
    let values = |kinds: &[&str]| -> Vec<f64> {
        let mut v: Vec<f64> = elements
            .iter()
            .filter(|e| e["kind"].as_str().is_some_and(|k| kinds.contains(&k)))
            .filter_map(|e| e["value"].as_f64())
            .collect();
        v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
        v
    };
    let dampers = values(&["damper", "rotary_damper"]);
    let springs = values(&["spring", "torsion_spring"]);
    let inerters = values(&["inerter", "rotary_inerter", "mass"]);
    if dampers.len() != 3 || springs.len() != 1 || inerters.len() != 1 {
        return;
    }
    let get = |label: &str| {
        published::EQ54
            .iter()
            .find(|(l, _)| *l == label)
            .map(|(_, v)| *v)
            .unwrap_or(f64::NAN)
    };
    let remark = "inherits eq. 51's 2 %";
    let name = domain.name();
    let rows = [
        ("b11", dampers[0]),
        ("b21", dampers[1]),
        ("b12", dampers[2]),
        ("k12", springs[0]),
        ("m21", inerters[0]),
    ];
    for (label, v) in rows {
        run.compare(
            &format!("{label} ({name})"),
            "eq. 54",
            v,
            get(label),
            remark,
        );
    }
}

// ---------------------------------------------------------------------------------------------
// plot
// ---------------------------------------------------------------------------------------------

fn bode_figure(title: &str, curves: &[(String, Rf)], band: Option<(f64, f64, &str)>) -> String {
    let ws = logspace(1e-3, 1e2, 400);
    let mut mag = Plot::new(title)
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("magnitude", ""));
    let mut phase = Plot::new("")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("phase", "deg"));
    let dashes = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];
    for (k, (name, f)) in curves.iter().enumerate() {
        let fr = FrequencyResponse::new(f);
        let v = fr.eval(&ws);
        let m: Vec<f64> = v.iter().map(|z| z.norm()).collect();
        let p: Vec<f64> = v.iter().map(|z| z.arg().to_degrees()).collect();
        let dash = dashes[k % dashes.len()];
        mag = mag.series(Series::line(name, ws.clone(), m).dash(dash));
        phase = phase.series(Series::line(name, ws.clone(), p).dash(dash));
    }
    if let Some((lo, hi, label)) = band {
        mag = mag.band(lo, hi, label);
        phase = phase.band(lo, hi, label);
    }
    Figure::stack(vec![mag, phase]).to_svg()
}

/// Colours shared by a curve and its companions (a Nyquist mirror, poles and zeros).
const PALETTE: [&str; 4] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];

/// The Nyquist diagram: `F(jw)` for `w` from `1e-3` to `1e3` rad/s (solid) and its mirror image
/// for negative frequencies (dotted), on linear axes.
fn nyquist_figure(title: &str, curves: &[(String, Rf)]) -> String {
    let ws = logspace(1e-3, 1e3, 800);
    let mut plot = Plot::new(title)
        .x_axis(Axis::linear("real part", ""))
        .y_axis(Axis::linear("imaginary part", ""));
    let dashes = [Dash::Solid, Dash::Dashed, Dash::DashDot];
    for (k, (name, f)) in curves.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let v = FrequencyResponse::new(f).eval(&ws);
        // A pole on the axis sends the curve to infinity: keep the finite, moderate points.
        let finite: Vec<_> = v
            .iter()
            .filter(|z| z.re.is_finite() && z.im.is_finite())
            .collect();
        let re: Vec<f64> = finite.iter().map(|z| z.re).collect();
        let im: Vec<f64> = finite.iter().map(|z| z.im).collect();
        let neg: Vec<f64> = im.iter().map(|y| -y).collect();
        plot = plot
            .series(
                Series::line(name, re.clone(), im)
                    .dash(dashes[k % dashes.len()])
                    .colour(colour),
            )
            .series(
                Series::line(&format!("{name} (w < 0)"), re, neg)
                    .dash(Dash::Dotted)
                    .colour(colour),
            );
    }
    plot.hline(0.0, "").vline(0.0, "").to_svg()
}

/// Poles (crosses) and finite zeros (circles) in the s-plane, computed in `f64`.
fn pole_zero_figure(title: &str, curves: &[(String, Rf)]) -> String {
    let mut points: Vec<(f64, f64)> = vec![(0.0, 0.0)];
    let mut series = Vec::new();
    for (k, (name, f)) in curves.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        for (what, marker, roots) in [
            ("poles", crate::plot::Marker::Cross, f.poles()),
            ("zeros", crate::plot::Marker::Circle, f.zeros()),
        ] {
            if roots.is_empty() {
                continue;
            }
            points.extend(roots.iter().map(|z| (z.re, z.im)));
            series.push(
                Series::scatter(
                    &format!("{what} of {name}"),
                    roots.iter().map(|z| z.re).collect(),
                    roots.iter().map(|z| z.im).collect(),
                )
                .marker(marker)
                .colour(colour),
            );
        }
    }
    // Ranges with a margin, symmetric about the real axis, the origin always in view; the
    // legend goes below the plot's lower-left, where left-half-plane maps are usually empty.
    let (mut x_lo, mut x_hi, mut y_hi) = (0.0f64, 0.0f64, 0.0f64);
    for &(x, y) in &points {
        x_lo = x_lo.min(x);
        x_hi = x_hi.max(x);
        y_hi = y_hi.max(y.abs());
    }
    let span = (x_hi - x_lo).max(y_hi).max(1e-12);
    let pad = 0.15 * span;
    let y_hi = (y_hi + pad).max(pad);
    let mut plot = Plot::new(title)
        .x_axis(Axis::linear("real part", "1/s").range(x_lo - pad, x_hi + pad))
        .y_axis(Axis::linear("imaginary part", "rad/s").range(-1.6 * y_hi, y_hi))
        .legend(crate::plot::LegendPosition::BottomLeft);
    for s in series {
        plot = plot.series(s);
    }
    plot.hline(0.0, "").vline(0.0, "").to_svg()
}

/// The horizon of a step-response plot: eight time constants of the slowest pole when all poles
/// are in the open left half plane, else 20 / |p|max (between 1 ms and 10^4 s; 10 s without poles).
fn step_horizon(f: &Rf) -> f64 {
    let poles = f.poles();
    let fastest = poles.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let slowest_stable = poles
        .iter()
        .filter(|z| z.re < 0.0)
        .map(|z| -z.re)
        .fold(f64::INFINITY, f64::min);
    if poles.iter().all(|z| z.re < 0.0) && slowest_stable.is_finite() {
        (8.0 / slowest_stable).clamp(1e-3, 1e4)
    } else if fastest > 0.0 {
        (20.0 / fastest).clamp(1e-3, 1e4)
    } else {
        10.0
    }
}

/// The unit-step response of a proper function on a uniform grid: `(t, y)`.
///
/// The function is put in controllable companion form (`f64`) and integrated with the classical
/// fourth-order Runge-Kutta method up to `t_end` (see [`step_horizon`]), with a step small
/// enough for the fastest pole (at most 2e5 steps).
fn step_response(f: &Rf, t_end: f64) -> Result<(Vec<f64>, Vec<f64>), String> {
    if !f.is_proper() {
        return Err(
            "the step response of an improper function contains impulses (its \
                    polynomial part); plot the step response of a proper function, such as an \
                    admittance or a ratio of flows"
                .into(),
        );
    }
    let ff = f.map_f64();
    let (num, den) = (ff.num().descending(), ff.den().descending());
    let (sys, _) = crate::reduction::StateSpace::from_transfer_function(&num, &den)
        .map_err(|e| e.to_string())?;
    let fastest = f.poles().iter().map(|z| z.norm()).fold(0.0, f64::max);
    let steps = ((t_end * fastest * 4.0).ceil() as usize).clamp(1000, 200_000);
    let dt = t_end / steps as f64;
    let n = sys.order();
    let a = |i: usize, j: usize| sys.A[(i, j)];
    let deriv = |x: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| (0..n).map(|j| a(i, j) * x[j]).sum::<f64>() + sys.B[(i, 0)])
            .collect()
    };
    let output = |x: &[f64]| (0..n).map(|j| sys.C[(0, j)] * x[j]).sum::<f64>() + sys.D[(0, 0)];
    let mut x = vec![0.0; n];
    let stride = (steps / 1000).max(1);
    let (mut ts, mut ys) = (vec![0.0], vec![output(&x)]);
    for k in 1..=steps {
        let k1 = deriv(&x);
        let x2: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k1[i]).collect();
        let k2 = deriv(&x2);
        let x3: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k2[i]).collect();
        let k3 = deriv(&x3);
        let x4: Vec<f64> = (0..n).map(|i| x[i] + dt * k3[i]).collect();
        let k4 = deriv(&x4);
        for i in 0..n {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if k % stride == 0 || k == steps {
            ts.push(k as f64 * dt);
            ys.push(output(&x));
        }
    }
    Ok((ts, ys))
}

fn plot(
    run: &mut Run<'_>,
    kind: PlotKind,
    targets: &[crate::lang::ast::Ident],
    span: Span,
) -> anyhow::Result<StepOut> {
    let mut curves = Vec::new();
    for t in targets {
        curves.push((t.name.clone(), run.function(&t.name, t.span)?));
    }
    let names: Vec<String> = targets.iter().map(|t| t.name.clone()).collect();
    let list = names.join(", ");
    let (prefix, svg, what) = match kind {
        PlotKind::Bode => (
            "bode",
            bode_figure(&format!("Bode plot of {list}"), &curves, None),
            ("Bode plot", "f64 sweep, 400 points"),
        ),
        PlotKind::Nyquist => (
            "nyquist",
            nyquist_figure(&format!("Nyquist diagram of {list}"), &curves),
            (
                "Nyquist diagram",
                "f64 sweep, 800 points and the mirror for w < 0",
            ),
        ),
        PlotKind::PoleZero => (
            "poles",
            pole_zero_figure(&format!("Poles and zeros of {list}"), &curves),
            ("pole-zero map", "f64 roots"),
        ),
        PlotKind::Step => {
            let mut plot = Plot::new(&format!("Step response of {list}"))
                .x_axis(Axis::linear("time", "s"))
                .y_axis(Axis::linear("response to a unit step", ""));
            let dashes = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];
            // One horizon for all curves: the longest of their own.
            let horizon = curves
                .iter()
                .map(|(_, f)| step_horizon(f))
                .fold(0.0, f64::max);
            for (k, (name, f)) in curves.iter().enumerate() {
                let (t, y) = step_response(f, horizon).map_err(|e| {
                    run.error_at(
                        span,
                        format!("cannot plot the step response of `{name}`: {e}"),
                    )
                })?;
                plot = plot.series(Series::line(name, t, y).dash(dashes[k % dashes.len()]));
            }
            (
                "step",
                plot.to_svg(),
                ("step response", "f64, companion form, RK4"),
            )
        }
    };
    let file = format!("{prefix}_{}.svg", names.join("_"));
    run.files.push((file.clone(), svg));
    Ok(StepOut {
        summary: format!("{} of {list} ({})", what.0, what.1),
        text: format!("written as {file} with --out\n"),
        json: json!({ "file": file, "kind": prefix, "functions": names }),
    })
}

/// The flagship's figures 32, 12, 35 and 18 of the report.
fn flagship_figures(run: &mut Run<'_>) -> anyhow::Result<()> {
    let (Some(natural), Some((_, desired))) = (run.natural.clone(), run.desired.clone()) else {
        return Ok(());
    };
    let band = Some((0.18, 1.25, "sea band 0.18-1.25 rad/s"));
    run.files.push((
        "fig32_responses.svg".into(),
        bode_figure(
            "Natural and desired response, surface rate per disturbance torque (fig. 32)",
            &[
                ("natural 1/Zp".into(), natural.clone()),
                ("desired BR/Zp".into(), desired.clone()),
            ],
            band,
        ),
    ));
    if let Some(za) = run.functions.get("Za").cloned() {
        run.files.push((
            "fig35_Za.svg".into(),
            bode_figure(
                "Actuator impedance Za, N m s/rad (fig. 35)",
                &[("Za".into(), za.clone())],
                band,
            ),
        ));
        if let Some(zred) = run.functions.get("Zred").cloned() {
            run.files.push((
                "fig18_Za_Zred.svg".into(),
                bode_figure(
                    "Za against the reduced Zred (fig. 18)",
                    &[("Za (order 4)".into(), za), ("Zred (order 2)".into(), zred)],
                    band,
                ),
            ));
        }
    }
    // Figure 12: the Pierson-Moskowitz spectrum (eq. 37, Beaufort 6) and its shaping filter
    // (eq. 38) against the system response, each normalized to its peak.
    let spectrum =
        crate::plant::ocean::PiersonMoskowitz::from_beaufort(6).map_err(|e| anyhow!("{e}"))?;
    let filter = crate::plant::ocean::ShapingFilter::report();
    let ws = logspace(0.02, 20.0, 400);
    let normalized = |v: Vec<f64>| -> Vec<f64> {
        let m = v.iter().cloned().fold(0.0, f64::max).max(f64::MIN_POSITIVE);
        v.into_iter().map(|x| x / m).collect()
    };
    let nat = FrequencyResponse::new(&natural);
    let des = FrequencyResponse::new(&desired);
    let n: Vec<f64> = ws.iter().map(|w| nat.at(*w).norm()).collect();
    let nmax = n.iter().cloned().fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let d: Vec<f64> = ws.iter().map(|w| des.at(*w).norm() / nmax).collect();
    let plot = Plot::new("Sea spectrum against the surface response (fig. 12)")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("normalized magnitude", ""))
        .series(Series::line(
            "PM spectrum, Beaufort 6 (eq. 37)",
            ws.clone(),
            normalized(ws.iter().map(|w| spectrum.density(*w)).collect()),
        ))
        .series(
            Series::line(
                "shaping filter |G(jw)| (eq. 38)",
                ws.clone(),
                normalized(ws.iter().map(|w| filter.response(*w).norm()).collect()),
            )
            .dash(Dash::DashDot),
        )
        .series(Series::line("natural |1/Zp|", ws.clone(), normalized(n)).dash(Dash::Dashed))
        .series(Series::line("desired |BR/Zp| (same scale)", ws.clone(), d).dash(Dash::Dotted))
        .band(0.18, 1.25, "sea band")
        .legend(crate::plot::LegendPosition::TopLeft);
    run.files.push(("fig12_spectrum.svg".into(), plot.to_svg()));
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// simulate
// ---------------------------------------------------------------------------------------------

fn simulate(run: &mut Run<'_>, scenario: &str, span: Span) -> anyhow::Result<StepOut> {
    use crate::sim::maneuver::{self, EmergencySurfacing, FullSweep, ManeuverConfig, Scenario};
    use crate::sim::requirements;
    if matches!(scenario, "sea-state" | "sea_state") {
        return simulate_sea_state(run);
    }
    let sc = match scenario {
        "full-sweep" | "full_sweep" => Scenario::FullSweep(FullSweep::default()),
        "emergency-surfacing" | "emergency_surfacing" => {
            Scenario::EmergencySurfacing(EmergencySurfacing::default())
        }
        other => {
            return Err(run.error_at(
                span,
                format!(
                    "unknown scenario `{other}`: use full-sweep, emergency-surfacing or sea-state"
                ),
            ))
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
    run.files.push((
        format!("{}.svg", result.name),
        crate::sim::figures::maneuver_figure(&result),
    ));
    Ok(StepOut {
        summary: format!(
            "simulated `{scenario}`: peak {} kW, {} kJ",
            format_f64(result.peak_power_w / 1e3, 3),
            format_f64(result.energy_j / 1e3, 3)
        ),
        text,
        json: json!({
            "scenario": scenario,
            "duration_s": result.duration_s,
            "peak_power_w": result.peak_power_w,
            "energy_j": result.energy_j,
            "peak_torque_nm": result.peak_torque_nm,
            "table2": table2.iter().map(|c| json!({
                "quantity": c.quantity, "ours": c.ours, "report": c.report, "ratio": c.ratio, "unit": c.unit,
            })).collect::<Vec<_>>(),
        }),
    })
}

/// The sea-state comparison of actuator designs (report C.4-C.6) in a `.bg` run: the flagship
/// plant in the default sea (`cauer simulate sea-state` has the options), with design (a) the
/// run's own `Za` and design (c) its own `Zred` when the run has made them (else the report's
/// eq. 44 reconstruction and eq. 53), and design (b) the report's eq. 45 passive part.
fn simulate_sea_state(run: &mut Run<'_>) -> anyhow::Result<StepOut> {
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
    run.files.push((
        "sea-state.svg".into(),
        crate::sim::figures::sea_state_figure(&results),
    ));
    run.files.push((
        "sea-state-response.svg".into(),
        crate::sim::figures::response_figure(&plant, &designs, &sea),
    ));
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
    let energy: serde_json::Map<String, Value> = results
        .iter()
        .map(|r| (r.key.clone(), json!(r.energy_j)))
        .collect();
    Ok(StepOut {
        summary,
        text,
        json: json!({
            "scenario": "sea-state",
            "sources": { "active": za_from, "separated": "eq. 45", "passive": zred_from },
            "hs_m": sea.spectrum.hs,
            "duration_s": sea.duration,
            "seed": sea.seed,
            "energy_j": energy,
            "rms_angle_deg": results.iter().map(|r| (r.key.clone(), json!(r.rms_angle_rad.to_degrees()))).collect::<serde_json::Map<String, Value>>(),
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    #[test]
    fn step_response_of_a_first_order_lag() {
        // 1/(s + 1): y(t) = 1 - exp(-t); the horizon is eight time constants.
        let f = Rf::constant(rat(1))
            .checked_div(&(&Rf::s() + &Rf::constant(rat(1))))
            .unwrap();
        let (t, y) = step_response(&f, step_horizon(&f)).unwrap();
        assert!((t.last().unwrap() - 8.0).abs() < 1e-9);
        for (t, y) in t.iter().zip(&y) {
            assert!((y - (1.0 - (-t).exp())).abs() < 1e-9, "at {t}: {y}");
        }
        // Improper functions are refused.
        assert!(step_response(&Rf::s(), 1.0).is_err());
    }
}
