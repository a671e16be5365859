//! The derivation commands: `cauer check`, `cauer tmatrix`, `cauer state`.
//!
//! - `cauer check FILE [--json]`: every diagnostic of the file (syntax, structure, elaboration,
//!   causality warnings), rendered with file, line and column; exit status 1 if one is an error.
//! - `cauer tmatrix FILE [--chain NAME | --graph NAME] [--symbolic] [--latex] [--form F] [--at W]
//!   [--json]`: the two-port matrix of a chain or of a bond graph with two ports, exact, with the
//!   file's limits (`param K -> inf`) applied; `--at W` also evaluates it at `s = jW`.
//! - `cauer state FILE [--graph NAME] [--symbolic] [--latex] [--input U --output flow(X)] [--json]`:
//!   the state equations in energy variables and, with `--input`/`--output`, a transfer function.
//!
//! Without `--symbolic` the parameters take their values (exact rationals); with it they keep
//! their names. The computations are in [`tmatrix_report`] and [`state_report`], which do no I/O.

use crate::bondgraph::elaborate::{elaborate, ElabDiagnostic, Elaborated, ParameterMode};
use crate::bondgraph::{
    apply_limits, chain_transmission, convert, graph_transmission, state_equations, BondGraph,
    NodeKind, Signal, StateSpace, TwoPortForm,
};
use crate::lang::ast::{Derivation, Model, StepKind};
use crate::number::format_f64;
use crate::symbolic::{LimitPoint, SymMatrix2, SymRational};
use anyhow::{anyhow, bail, Context};
use num_complex::Complex64;
use serde::Serialize;
use std::path::PathBuf;

/// `cauer check FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct CheckArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `cauer tmatrix FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct TmatrixArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// The chain to use (default: the target of the first `derive tmatrix`, else the first chain).
    #[arg(long, conflicts_with = "graph")]
    pub chain: Option<String>,
    /// The two-port bond graph to use instead of a chain.
    #[arg(long)]
    pub graph: Option<String>,
    /// Keep parameter names instead of their values.
    #[arg(long)]
    pub symbolic: bool,
    /// Print the matrix as LaTeX.
    #[arg(long)]
    pub latex: bool,
    /// The two-port form (Z, Y, H, G: both flows entering; ABCD: f2 leaving port 2).
    #[arg(long, value_parser = super::common::form_parser(), default_value = "abcd")]
    pub form: TwoPortForm,
    /// Also evaluate the matrix at s = jW (rad/s); needs numeric parameters.
    #[arg(long, value_name = "W")]
    pub at: Option<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `cauer state FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct StateArgs {
    /// The `.bg` file.
    pub file: PathBuf,
    /// The bond graph (default: the target of the first `derive state`, else the first graph).
    #[arg(long)]
    pub graph: Option<String>,
    /// Keep parameter names instead of their values.
    #[arg(long)]
    pub symbolic: bool,
    /// Print matrices as LaTeX.
    #[arg(long)]
    pub latex: bool,
    /// The input (a source or unknown element) of a transfer function to print.
    #[arg(long, requires = "output")]
    pub input: Option<String>,
    /// The output of the transfer function: `flow(NAME)` or `effort(NAME)`.
    #[arg(long, requires = "input")]
    pub output: Option<String>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// One diagnostic for `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct DiagnosticReport {
    /// `error` or `warning`.
    pub severity: &'static str,
    /// The stable code (`E001`, `B003`).
    pub code: String,
    /// The message.
    pub message: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// The hint, if any.
    pub hint: Option<String>,
    /// The rendered text.
    pub rendered: String,
}

/// Everything `cauer check` found.
#[derive(Debug, Clone, Serialize)]
pub struct CheckReport {
    /// The file name as given.
    pub file: String,
    /// The diagnostics, parser's first, then elaboration's.
    pub diagnostics: Vec<DiagnosticReport>,
    /// How many are errors.
    pub errors: usize,
    /// How many are warnings.
    pub warnings: usize,
}

fn severity_word(error: bool) -> &'static str {
    if error {
        "error"
    } else {
        "warning"
    }
}

fn elab_report(d: &ElabDiagnostic, file: &str, source: &str) -> DiagnosticReport {
    let (line, column) = crate::lang::diagnostic::line_col(source, d.span.start);
    DiagnosticReport {
        severity: severity_word(d.is_error()),
        code: d.code().to_string(),
        message: d.to_string(),
        line,
        column,
        hint: d.hint.clone(),
        rendered: d.render(file, source),
    }
}

/// Parses and elaborates `source`, collecting every diagnostic (no I/O).
pub fn check_source(file: &str, source: &str) -> (Option<Model>, CheckReport) {
    let parsed = crate::lang::analyze(source);
    let mut diagnostics: Vec<DiagnosticReport> = parsed
        .diagnostics
        .iter()
        .map(|d| {
            let (line, column) = d.line_col(source);
            DiagnosticReport {
                severity: severity_word(d.is_error()),
                code: d.code().to_string(),
                message: d.message(),
                line,
                column,
                hint: d.hint.clone(),
                rendered: d.render(file, source),
            }
        })
        .collect();
    if let Some(model) = &parsed.model {
        let (_, elab) = elaborate(
            model,
            ParameterMode::Numeric,
            super::run::plant_env(model).unwrap_or_default(),
        );
        diagnostics.extend(elab.iter().map(|d| elab_report(d, file, source)));
    }
    let errors = diagnostics.iter().filter(|d| d.severity == "error").count();
    let warnings = diagnostics.len() - errors;
    (
        parsed.model,
        CheckReport {
            file: file.to_string(),
            diagnostics,
            errors,
            warnings,
        },
    )
}

fn read(path: &PathBuf) -> anyhow::Result<(String, String)> {
    let source =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok((path.display().to_string(), source))
}

/// Runs `cauer check`.
pub fn run_check(args: &CheckArgs) -> anyhow::Result<()> {
    let (file, source) = read(&args.file)?;
    let (_, report) = check_source(&file, &source);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        for d in &report.diagnostics {
            eprint!("{}", d.rendered);
        }
        println!(
            "{file}: {} error(s), {} warning(s)",
            report.errors, report.warnings
        );
    }
    if report.errors > 0 {
        bail!("{file} has {} error(s)", report.errors);
    }
    Ok(())
}

/// Parses and elaborates, failing with the rendered errors if there are any.
fn load_model(
    file: &str,
    source: &str,
    mode: ParameterMode,
) -> anyhow::Result<(Model, Elaborated, Vec<String>)> {
    let (model, report) = check_source(file, source);
    let rendered: String = report
        .diagnostics
        .iter()
        .filter(|d| d.severity == "error")
        .map(|d| d.rendered.clone())
        .collect();
    if report.errors > 0 {
        bail!("{rendered}{file} has {} error(s)", report.errors);
    }
    let model = model.ok_or_else(|| anyhow!("{file} is not a cauer model"))?;
    let (elab, diags) = elaborate(&model, mode, super::run::plant_env(&model)?);
    let warnings = diags
        .iter()
        .filter(|d| !d.is_error())
        .map(|d| d.render(file, source))
        .collect();
    Ok((model, elab, warnings))
}

/// Which description a transmission matrix comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A chain by name.
    Chain(String),
    /// A bond graph by name.
    Graph(String),
}

/// The result of `cauer tmatrix`.
#[derive(Debug, Clone, Serialize)]
pub struct TmatrixReport {
    /// The chain or graph name.
    pub target: String,
    /// `chain` or `bondgraph`.
    pub source: &'static str,
    /// The form.
    pub form: TwoPortForm,
    /// Whether parameters kept their names.
    pub symbolic: bool,
    /// The limits applied, as `K -> inf`.
    pub limits: Vec<String>,
    /// The entries `[[m11, m12], [m21, m22]]` as plain text.
    pub entries: [[String; 2]; 2],
    /// The same entries in LaTeX.
    pub latex: [[String; 2]; 2],
    /// The entries at `s = jW` as `[re, im]`, when asked for.
    pub at: Option<FrequencyPoint>,
    /// The exact matrix.
    #[serde(skip)]
    pub matrix: SymMatrix2,
}

/// A matrix evaluated at one frequency.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyPoint {
    /// The frequency in rad/s.
    pub w: f64,
    /// The entries as `[re, im]`.
    pub entries: [[[f64; 2]; 2]; 2],
}

fn default_target(model: &Model, elab: &Elaborated, derivation: Derivation) -> Option<Target> {
    for step in &model.steps {
        if let StepKind::Derive {
            derivation: d,
            target,
            ..
        } = &step.kind
        {
            if *d == derivation {
                let name = target.name.clone();
                if elab.chain(&name).is_some() {
                    return Some(Target::Chain(name));
                }
                return Some(Target::Graph(name));
            }
        }
    }
    match derivation {
        Derivation::TransmissionMatrix => elab
            .chains
            .first()
            .map(|c| Target::Chain(c.name.clone()))
            .or_else(|| {
                elab.graphs
                    .iter()
                    .find(|g| g.ports.len() == 2)
                    .map(|g| Target::Graph(g.name.clone()))
            }),
        _ => elab.graphs.first().map(|g| Target::Graph(g.name.clone())),
    }
}

fn limit_text(limits: &[(String, LimitPoint)]) -> Vec<String> {
    limits.iter().map(|(v, p)| format!("{v} -> {p}")).collect()
}

fn entries(m: &SymMatrix2, f: impl Fn(&SymRational) -> String) -> [[String; 2]; 2] {
    [[f(&m.m[0]), f(&m.m[1])], [f(&m.m[2]), f(&m.m[3])]]
}

/// Computes the matrix `cauer tmatrix` prints (no I/O).
pub fn tmatrix_report(
    model: &Model,
    elab: &Elaborated,
    target: Option<Target>,
    symbolic: bool,
    form: TwoPortForm,
    at: Option<f64>,
) -> anyhow::Result<TmatrixReport> {
    let target = target
        .or_else(|| default_target(model, elab, Derivation::TransmissionMatrix))
        .ok_or_else(|| anyhow!("the file has no chain and no bond graph with two ports"))?;
    let (name, source, m) = match &target {
        Target::Chain(name) => {
            let chain = elab
                .chain(name)
                .ok_or_else(|| anyhow!("no chain named `{name}`"))?;
            (name.clone(), "chain", chain_transmission(&chain.sections)?)
        }
        Target::Graph(name) => {
            let graph = elab
                .graph(name)
                .ok_or_else(|| anyhow!("no bond graph named `{name}`"))?;
            (name.clone(), "bondgraph", graph_transmission(graph)?)
        }
    };
    let m = apply_limits(&m, &elab.limits)?;
    let m = convert(&m, form)?;
    let at = match at {
        None => None,
        Some(w) => {
            let s = Complex64::new(0.0, w);
            let mut e = [[[0.0; 2]; 2]; 2];
            for (k, x) in m.m.iter().enumerate() {
                let z = x
                    .eval_complex(s)
                    .map_err(|err| anyhow!("cannot evaluate at s = j{w}: {err}"))?;
                e[k / 2][k % 2] = [z.re, z.im];
            }
            Some(FrequencyPoint { w, entries: e })
        }
    };
    Ok(TmatrixReport {
        target: name,
        source,
        form,
        symbolic,
        limits: limit_text(&elab.limits),
        entries: entries(&m, |x| x.to_plain()),
        latex: entries(&m, |x| x.to_latex()),
        at,
        matrix: m,
    })
}

/// The text `cauer tmatrix` prints.
pub fn render_tmatrix(r: &TmatrixReport, latex: bool) -> String {
    let mut out = format!(
        "{} of {} `{}` ({})",
        r.form.title(),
        r.source,
        r.target,
        if r.symbolic { "symbolic" } else { "exact" }
    );
    if !r.limits.is_empty() {
        out.push_str(&format!(", with {}", r.limits.join(", ")));
    }
    out.push('\n');
    out.push_str(r.form.relation());
    out.push('\n');
    if latex {
        out.push_str(&format!(
            "\\begin{{bmatrix}} {} & {} \\\\ {} & {} \\end{{bmatrix}}\n",
            r.latex[0][0], r.latex[0][1], r.latex[1][0], r.latex[1][1]
        ));
    } else {
        for (i, row) in r.entries.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                out.push_str(&format!("m{}{} = {e}\n", i + 1, j + 1));
            }
        }
    }
    if let Some(p) = &r.at {
        out.push_str(&format!("at s = j{}:\n", format_f64(p.w, 6)));
        for (i, row) in p.entries.iter().enumerate() {
            for (j, [re, im]) in row.iter().enumerate() {
                let sign = if *im < 0.0 { "-" } else { "+" };
                out.push_str(&format!(
                    "m{}{} = {} {sign} {}j\n",
                    i + 1,
                    j + 1,
                    format_f64(*re, 6),
                    format_f64(im.abs(), 6)
                ));
            }
        }
    }
    out
}

/// Runs `cauer tmatrix`.
pub fn run_tmatrix(args: &TmatrixArgs) -> anyhow::Result<()> {
    let (file, source) = read(&args.file)?;
    let mode = if args.symbolic {
        ParameterMode::Symbolic
    } else {
        ParameterMode::Numeric
    };
    let (model, elab, warnings) = load_model(&file, &source, mode)?;
    let target = match (&args.chain, &args.graph) {
        (Some(c), _) => Some(Target::Chain(c.clone())),
        (_, Some(g)) => Some(Target::Graph(g.clone())),
        _ => None,
    };
    let report = tmatrix_report(&model, &elab, target, args.symbolic, args.form, args.at)?;
    for w in warnings {
        eprint!("{w}");
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", render_tmatrix(&report, args.latex));
    }
    Ok(())
}

/// The result of `cauer state`.
#[derive(Debug, Clone, Serialize)]
pub struct StateReport {
    /// The bond graph's name.
    pub graph: String,
    /// Whether parameters kept their names.
    pub symbolic: bool,
    /// The state names (`p_Is`, `q_Ch`).
    pub states: Vec<String>,
    /// The input names.
    pub inputs: Vec<String>,
    /// The output names (`e_<bond>`, `f_<bond>`).
    pub outputs: Vec<String>,
    /// `A`, `B`, `C`, `D` as plain text.
    pub a: Vec<Vec<String>>,
    /// See `a`.
    pub b: Vec<Vec<String>>,
    /// See `a`.
    pub c: Vec<Vec<String>>,
    /// See `a`.
    pub d: Vec<Vec<String>>,
    /// Causality remarks.
    pub warnings: Vec<String>,
    /// The transfer function asked for, as `(input, output, plain, latex)`.
    pub transfer: Option<TransferReport>,
    /// The exact model.
    #[serde(skip)]
    pub model: StateSpace,
}

/// A transfer function.
#[derive(Debug, Clone, Serialize)]
pub struct TransferReport {
    /// The input.
    pub input: String,
    /// The output as asked (`flow(Is)`).
    pub output: String,
    /// Plain text.
    pub plain: String,
    /// LaTeX.
    pub latex: String,
}

/// Resolves `flow(NAME)` / `effort(NAME)` to a bond signal of `graph`.
pub fn parse_signal(graph: &BondGraph, text: &str) -> anyhow::Result<Signal> {
    let t = text.trim();
    let (kind, rest) = t
        .split_once('(')
        .ok_or_else(|| anyhow!("write the output as `flow(NAME)` or `effort(NAME)`"))?;
    let name = rest
        .strip_suffix(')')
        .ok_or_else(|| anyhow!("missing `)` in `{t}`"))?
        .trim();
    let bond = graph
        .bond_index(name)
        .or_else(|| {
            let n = graph.node_index(name)?;
            match graph.nodes[n].kind {
                NodeKind::Zero | NodeKind::One => graph.bonds_at(n).first().copied(),
                _ => None,
            }
        })
        .ok_or_else(|| {
            anyhow!(
                "no bond, element or junction named `{name}` in `{}`",
                graph.name
            )
        })?;
    match kind.trim() {
        "flow" | "f" => Ok(Signal::Flow(bond)),
        "effort" | "e" => Ok(Signal::Effort(bond)),
        other => bail!("`{other}` is neither `flow` nor `effort`"),
    }
}

fn strings(m: &[Vec<SymRational>], latex: bool) -> Vec<Vec<String>> {
    m.iter()
        .map(|r| {
            r.iter()
                .map(|x| if latex { x.to_latex() } else { x.to_plain() })
                .collect()
        })
        .collect()
}

/// Computes what `cauer state` prints (no I/O).
pub fn state_report(
    model: &Model,
    elab: &Elaborated,
    graph: Option<&str>,
    symbolic: bool,
    latex: bool,
    transfer: Option<(&str, &str)>,
) -> anyhow::Result<StateReport> {
    let name = match graph {
        Some(g) => g.to_string(),
        None => match default_target(model, elab, Derivation::StateSpace) {
            Some(Target::Graph(g)) => g,
            _ => bail!("the file has no bond graph"),
        },
    };
    let g = elab
        .graph(&name)
        .ok_or_else(|| anyhow!("no bond graph named `{name}`"))?;
    let (ss, causality) = state_equations(g)?;
    let transfer = match transfer {
        None => None,
        Some((input, output)) => {
            let signal = parse_signal(g, output)?;
            let j = ss.input_index(input).ok_or_else(|| {
                anyhow!(
                    "`{input}` is not an input of `{name}` (inputs: {})",
                    ss.inputs.join(", ")
                )
            })?;
            let tf = ss.transfer_function(j, StateSpace::output_row(signal))?;
            Some(TransferReport {
                input: input.to_string(),
                output: output.to_string(),
                plain: tf.to_plain(),
                latex: tf.to_latex(),
            })
        }
    };
    Ok(StateReport {
        graph: name,
        symbolic,
        states: ss.states.iter().map(|s| s.name.clone()).collect(),
        inputs: ss.inputs.clone(),
        outputs: ss.outputs.clone(),
        a: strings(&ss.a, latex),
        b: strings(&ss.b, latex),
        c: strings(&ss.c, latex),
        d: strings(&ss.d, latex),
        warnings: causality.warnings.iter().map(|w| w.to_string()).collect(),
        transfer,
        model: ss,
    })
}

fn matrix_text(
    name: &str,
    rows: &[String],
    cols: &[String],
    m: &[Vec<String>],
    latex: bool,
) -> String {
    if latex {
        let body: Vec<String> = m.iter().map(|r| r.join(" & ")).collect();
        return format!(
            "{name} = \\begin{{bmatrix}} {} \\end{{bmatrix}}\n",
            body.join(" \\\\ ")
        );
    }
    let mut out = format!(
        "{name} (rows {}; columns {}):\n",
        rows.join(", "),
        cols.join(", ")
    );
    for (label, r) in rows.iter().zip(m) {
        out.push_str(&format!("  {label}: [{}]\n", r.join(", ")));
    }
    out
}

/// The text `cauer state` prints: `A` and `B`, then `C` and `D` for the element bonds.
pub fn render_state(r: &StateReport, latex: bool) -> String {
    let mut out = format!(
        "state equations of bond graph `{}` ({}): dx/dt = A x + B u, y = C x + D u\n",
        r.graph,
        if r.symbolic { "symbolic" } else { "exact" }
    );
    out.push_str(&format!(
        "x = ({})\nu = ({})\n",
        r.states.join(", "),
        r.inputs.join(", ")
    ));
    let derivs: Vec<String> = r.states.iter().map(|s| format!("d{s}/dt")).collect();
    out.push_str(&matrix_text("A", &derivs, &r.states, &r.a, latex));
    out.push_str(&matrix_text("B", &derivs, &r.inputs, &r.b, latex));
    if !latex {
        out.push_str(&matrix_text("C", &r.outputs, &r.states, &r.c, false));
        out.push_str(&matrix_text("D", &r.outputs, &r.inputs, &r.d, false));
    }
    for w in &r.warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    if let Some(t) = &r.transfer {
        let text = if latex { &t.latex } else { &t.plain };
        out.push_str(&format!("{} / {} = {text}\n", t.output, t.input));
    }
    out
}

/// Runs `cauer state`.
pub fn run_state(args: &StateArgs) -> anyhow::Result<()> {
    let (file, source) = read(&args.file)?;
    let mode = if args.symbolic {
        ParameterMode::Symbolic
    } else {
        ParameterMode::Numeric
    };
    let (model, elab, warnings) = load_model(&file, &source, mode)?;
    let transfer = match (&args.input, &args.output) {
        (Some(i), Some(o)) => Some((i.as_str(), o.as_str())),
        _ => None,
    };
    let report = state_report(
        &model,
        &elab,
        args.graph.as_deref(),
        args.symbolic,
        args.latex,
        transfer,
    )?;
    for w in warnings {
        eprint!("{w}");
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", render_state(&report, args.latex));
    }
    Ok(())
}
