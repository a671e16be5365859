//! The step runner: executes the steps of a loaded model over named results.
//!
//! A `synthesize` step binds the unknown's value to its name (`Za`) and the natural response to
//! `natural`; `reduce ... as Zred` binds the reduced function; `realize ... as N` binds a
//! network; later steps refer to them by name. A step that fails records its located failure and
//! marks the names it would have bound as missing: a later step that needs one of them is
//! skipped (saying which step it depended on), and every other step still runs.

mod fit;

pub use fit::FitResult;

use super::data::{DataSource, NoData};
use super::eval::eval_response;
use super::load::{DiagnosticReport, Loaded};
use super::{derive, figures};
use crate::bondgraph::elaborate::{elaborate, ParameterMode};
use crate::bondgraph::tmatrix::{sections_of_graph, Section as SymSection};
use crate::domain::{self, Circuit, Domain, ElectricalMapping, Frame};
use crate::figures::Curve;
use crate::figures::FrequencyOptions;
use crate::lang::ast::{
    Argument, BinaryOp, Derivation, Expr, ExprKind, Path, PlotKind, Span, Step, StepKind,
};
use crate::lang::builtins::{self, Scenario, StepOptionId};
use crate::lang::diagnostic::{render_at_with, Severity, Snippet};
use crate::lang::units::{self, Quantity};
use crate::number::{format_f64, Rational, Scalar};
use crate::poly::{FunctionData, Limit, Poly, RationalFunction};
use crate::published::{self, Subject};
use crate::realization::{Method, Realization};
use crate::reduction::{
    reduce_exact_function, MeasureOptions, OrderChoice, ReduceOptions, ReductionMethod,
};
use crate::symbolic::{eval_expr, SymRational};
use crate::synthesis::{self, Section, Target, UnknownKind};
use crate::twoport::{Form, TwoPort};
use serde::Serialize;
use std::collections::BTreeMap;

type Rf = RationalFunction<Rational>;

/// Options of a run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Render the figures, schematics and netlists as files ([`RunReport::files`]). Without them
    /// a run computes the same results, faster.
    pub figures: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions { figures: true }
    }
}

/// A file a run produced (an SVG figure or schematic, a SPICE netlist, a PNG rendering), for a
/// front end to write.
#[derive(Clone, Debug, Serialize)]
pub struct OutputFile {
    /// The file name, without a directory (`bode_Za_Zred.svg`).
    pub name: String,
    /// The contents of a text file; empty for a binary one.
    #[serde(skip)]
    pub contents: String,
    /// The contents of a binary file (a PNG from [`RunReport::render_pngs`]).
    #[serde(skip)]
    pub binary: Option<Vec<u8>>,
}

impl OutputFile {
    /// A text file.
    pub fn text(name: String, contents: String) -> Self {
        OutputFile {
            name,
            contents,
            binary: None,
        }
    }

    /// The bytes to write.
    pub fn bytes(&self) -> &[u8] {
        self.binary.as_deref().unwrap_or(self.contents.as_bytes())
    }
}

/// The result of a `synthesize` step.
#[derive(Clone, Debug, Serialize)]
pub struct SynthesisResult {
    /// The unknown's name.
    pub unknown: String,
    /// The response solved for, as a canonical-form entry (`H22`).
    pub response: String,
    /// The termination the entry implies (`flow at port 1 held at zero`).
    pub termination: String,
    /// The natural response (the unknown's impedance zero), when it exists.
    pub natural: Option<FunctionData>,
    /// The desired response.
    pub desired: FunctionData,
    /// The value of the unknown's symbol.
    pub value: FunctionData,
    /// The unknown element's impedance.
    pub impedance: FunctionData,
    /// Whether the chain with the solution meets the desired response exactly.
    pub meets_desired_exactly: bool,
    /// The poles of the value, exact where rational, with multiplicities (text).
    pub poles: Vec<String>,
    /// The exact value (for Rust users).
    #[serde(skip)]
    pub exact: Rf,
}

/// The result of `check passivity`.
#[derive(Clone, Debug, Serialize)]
pub struct PassivityResult {
    /// The function's name.
    pub target: String,
    /// The function.
    pub function: FunctionData,
    /// Whether it is positive real.
    pub positive_real: bool,
    /// Whether the function came from floating-point arithmetic (its `f64` coefficients are
    /// tested exactly as the rationals they are).
    pub from_float: bool,
    /// The verdict with its certificate and reasons.
    pub report: crate::passivity::PositiveRealReport,
}

/// The result of `expand`: partial fractions and the passive/active split.
#[derive(Clone, Debug, Serialize)]
pub struct SplitResult {
    /// The function's name.
    pub target: String,
    /// The split.
    pub split: synthesis::PassiveSplit,
}

/// The result of `reduce`.
#[derive(Clone, Debug, Serialize)]
pub struct ReductionResult {
    /// The function reduced.
    pub target: String,
    /// The name of the reduced function.
    pub result: String,
    /// The method.
    pub method: &'static str,
    /// The order asked for.
    pub order: usize,
    /// The Hankel singular values of the full model.
    pub hsv: Vec<f64>,
    /// The a-priori bound `2 sum(discarded)`.
    pub error_bound: f64,
    /// The achieved H-infinity error of `G - Gr`.
    pub hinf_error: f64,
    /// The frequency where it is attained (rad/s), `None` at infinity.
    pub hinf_error_frequency: Option<f64>,
    /// The certified upper bound of the achieved error.
    pub hinf_error_upper: f64,
    /// The reduced numerator, descending (`f64`).
    pub num: Vec<f64>,
    /// The reduced denominator, descending (`f64`).
    pub den: Vec<f64>,
    /// The reduced function, taken exactly as the rationals its floats are.
    pub function: FunctionData,
    /// Whether that function is positive real (exact test of its rational coefficients).
    pub positive_real_exact: bool,
    /// The states kept aside, unreduced (`stable_part = 1`: the poles on or right of the
    /// imaginary axis); not written when none.
    #[serde(skip_serializing_if = "is_zero_usize")]
    pub kept_states: usize,
}

/// The result of `reduce state of GRAPH`: the bond graph's state equations, each input with its
/// power-conjugate output ([`derive::PortStateSpace`]), reduced by
/// [`crate::reduction::reduce_report`].
#[derive(Clone, Debug, Serialize)]
pub struct StateReductionResult {
    /// The bond graph.
    pub target: String,
    /// The name given to the reduced model.
    pub result: String,
    /// The method in words.
    pub method_name: &'static str,
    /// The full model's states.
    pub states: Vec<String>,
    /// The inputs (columns of `B` and `D`).
    pub inputs: Vec<String>,
    /// The outputs (rows of `C` and `D`), one power-conjugate output for each input.
    pub outputs: Vec<String>,
    /// The reduction: Hankel singular values, bound, measured error, passivity verdict and the
    /// reduced `A`, `B`, `C`, `D`.
    #[serde(flatten)]
    pub report: crate::reduction::ReductionReport,
    /// With one input and one output, the reduced model's transfer function
    /// `C (sI - A)^{-1} B + D` (`f64` coefficients taken exactly), which later steps use under
    /// the result's name; `None` (not written) for a multi-input model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub function: Option<FunctionData>,
    /// That function, exact (for Rust users).
    #[serde(skip)]
    pub exact: Option<Rf>,
}

fn is_zero_usize(n: &usize) -> bool {
    *n == 0
}

/// The result of `realize`.
#[derive(Clone, Debug, Serialize)]
pub struct RealizationResult {
    /// The function realized.
    pub target: String,
    /// The network's name.
    pub result: String,
    /// The domain (`translational`, `rotational`, `electrical`); also in the network document.
    #[serde(skip)]
    pub domain: &'static str,
    /// The network document (elements, topology, verification), as `cauer realize --json`.
    #[serde(flatten)]
    pub network: serde_json::Value,
    /// The realization (method, network, verification), for Rust users.
    #[serde(skip)]
    pub realization: Realization,
    /// The network read in its domain.
    #[serde(skip)]
    pub circuit: Circuit,
}

/// The result of `plot`.
#[derive(Clone, Debug, Serialize)]
pub struct PlotResult {
    /// The kind (`bode`, `nyquist`, `poles`, `step`).
    pub kind: &'static str,
    /// The functions plotted.
    pub functions: Vec<String>,
    /// The SVG file written with the figures.
    pub file: String,
}

/// The result of `simulate` of a maneuver.
#[derive(Clone, Debug, Serialize)]
pub struct SimulationResult {
    /// The scenario.
    pub scenario: &'static str,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Peak actuator power (W).
    pub peak_power_w: f64,
    /// Actuator energy (J).
    pub energy_j: f64,
    /// Peak actuator torque (N m).
    pub peak_torque_nm: f64,
    /// The lines of table 2.
    pub table2: Vec<crate::sim::requirements::Comparison>,
}

/// The result of `simulate sea-state`.
#[derive(Clone, Debug, Serialize)]
pub struct SeaStateResult {
    /// Where each design's impedance came from.
    pub sources: BTreeMap<&'static str, &'static str>,
    /// Significant wave height (m).
    pub hs_m: f64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// The random seed of the sea.
    pub seed: u64,
    /// Energy drawn by each design (J), by key.
    pub energy_j: BTreeMap<String, f64>,
    /// RMS surface angle of each design (deg), by key.
    pub rms_angle_deg: BTreeMap<String, f64>,
}

/// One row of a comparison with the design report.
#[derive(Clone, Debug, Serialize)]
pub struct ComparisonRow {
    /// What is compared (`Za a4/b4`).
    pub quantity: String,
    /// The report's equation.
    pub equation: &'static str,
    /// Ours.
    pub ours: f64,
    /// The report's value.
    pub report: f64,
    /// `(ours - report) / |report|`.
    pub relative_difference: f64,
    /// How far the report's value can be trusted.
    pub remark: &'static str,
}

/// The result of `compare`.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    /// The result compared.
    pub target: String,
    /// The reference's key (`eq44`).
    pub reference: &'static str,
    /// The rows.
    pub rows: Vec<ComparisonRow>,
    /// The errata that apply, `(id, summary)`.
    pub errata: Vec<(&'static str, &'static str)>,
}

/// What a step produced.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StepResult {
    /// `derive tmatrix`.
    TransmissionMatrix(Box<derive::TmatrixReport>),
    /// `derive state`.
    StateEquations(Box<derive::StateReport>),
    /// `derive causality` or `plot bondgraph`: the causal assignment (every bond's causal
    /// stroke, every storage element's causality, the warnings).
    Causality(Box<crate::emit::bond_graph::CausalAssignment>),
    /// `synthesize`.
    Synthesis(Box<SynthesisResult>),
    /// `check passivity`.
    Passivity(Box<PassivityResult>),
    /// `expand`.
    PartialFractions(Box<SplitResult>),
    /// `reduce`.
    Reduction(Box<ReductionResult>),
    /// `reduce state of`.
    StateReduction(Box<StateReductionResult>),
    /// `realize`.
    Realization(Box<RealizationResult>),
    /// `plot`.
    Plot(Box<PlotResult>),
    /// `simulate` of a maneuver.
    Simulation(Box<SimulationResult>),
    /// `simulate sea-state`.
    SeaState(Box<SeaStateResult>),
    /// `compare`.
    Comparison(Box<Comparison>),
    /// `fit`.
    Fit(Box<FitResult>),
}

/// How a step ended.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum StepOutcome {
    /// It ran.
    Done {
        /// A one-line summary.
        summary: String,
        /// The result.
        result: StepResult,
        /// The section of the text report (also in `report.md`).
        #[serde(skip)]
        text: String,
    },
    /// It failed, with a diagnostic located at the step (or the part of it that failed).
    Failed {
        /// The diagnostic.
        diagnostic: DiagnosticReport,
        /// Whether the checker could have known (a bug in the checker when `check` accepted the
        /// file): an unknown name or option, as opposed to a mathematical property of the
        /// data, such as a function that is not positive real.
        checkable: bool,
    },
    /// It did not run because a result it needs was not made.
    Skipped {
        /// Why.
        reason: String,
        /// The step whose failure it depends on (1-based).
        depends_on: usize,
    },
}

/// One step of a run.
#[derive(Clone, Debug, Serialize)]
pub struct StepRecord {
    /// 1-based index.
    pub step: usize,
    /// The statement's keyword (`synthesize`).
    pub keyword: &'static str,
    /// The statement as written.
    pub statement: String,
    /// 1-based line of the statement.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// How it ended.
    #[serde(flatten)]
    pub outcome: StepOutcome,
    /// The names of the files this step made (with [`RunOptions::figures`]), in order: each
    /// figure's SVG followed by the CSV of its series, schematics, SPICE netlists, TikZ.
    pub files: Vec<String>,
    /// Wall time of the step in milliseconds (not serialized, so that `results.json` of two
    /// runs of one model are identical).
    #[serde(skip)]
    pub elapsed_ms: f64,
}

impl StepRecord {
    /// The result, if the step ran.
    pub fn result(&self) -> Option<&StepResult> {
        match &self.outcome {
            StepOutcome::Done { result, .. } => Some(result),
            _ => None,
        }
    }
}

/// Everything a run produced.
#[derive(Clone, Debug, Serialize)]
pub struct RunReport {
    /// The model's name and title.
    pub model: String,
    /// The file name as given.
    pub file: String,
    /// Warnings of the elaboration.
    pub warnings: Vec<DiagnosticReport>,
    /// One record a step.
    pub steps: Vec<StepRecord>,
    /// Every comparison row of the `compare` steps, in order.
    pub comparisons: Vec<ComparisonRow>,
    /// The errata of the design report that the comparisons touch, `(id, summary)`.
    pub errata: Vec<(&'static str, &'static str)>,
    /// The files made (figures, schematics, netlists), when [`RunOptions::figures`] is set.
    pub files: Vec<OutputFile>,
}

impl RunReport {
    /// Renders a PNG beside every SVG file of the run ([`crate::emit::png::svg_to_png`] at
    /// `scale` pixels per SVG unit): `x.png` follows `x.svg` in [`RunReport::files`] and in the
    /// file list of the step that made it, so `results.json` names it. Returns how many PNGs
    /// were made; the first rendering that fails ends it with that error (a build without the
    /// cargo feature `png` fails at once, before any file is added).
    pub fn render_pngs(&mut self, scale: f32) -> Result<usize, crate::emit::png::PngError> {
        if !crate::emit::png::ENABLED {
            return Err(crate::emit::png::PngError::Disabled);
        }
        let mut files = Vec::with_capacity(self.files.len());
        let mut made = Vec::new();
        for f in std::mem::take(&mut self.files) {
            let png = match f.name.strip_suffix(".svg") {
                Some(stem) if f.binary.is_none() => Some(OutputFile {
                    name: format!("{stem}.png"),
                    contents: String::new(),
                    binary: Some(crate::emit::png::svg_to_png(&f.contents, scale)?),
                }),
                _ => None,
            };
            files.push(f);
            if let Some(png) = png {
                made.push(png.name.clone());
                files.push(png);
            }
        }
        self.files = files;
        for step in &mut self.steps {
            let mut names = Vec::with_capacity(step.files.len());
            for name in std::mem::take(&mut step.files) {
                let png = name
                    .strip_suffix(".svg")
                    .map(|stem| format!("{stem}.png"))
                    .filter(|p| made.contains(p));
                names.push(name);
                names.extend(png);
            }
            step.files = names;
        }
        Ok(made.len())
    }

    /// Whether every step ran.
    pub fn succeeded(&self) -> bool {
        self.steps
            .iter()
            .all(|s| matches!(s.outcome, StepOutcome::Done { .. }))
    }

    /// The failed steps.
    pub fn failures(&self) -> impl Iterator<Item = &StepRecord> {
        self.steps
            .iter()
            .filter(|s| !matches!(s.outcome, StepOutcome::Done { .. }))
    }

    /// The realization bound to `name` by a `realize ... as NAME` step.
    pub fn realization(&self, name: &str) -> Option<&RealizationResult> {
        self.steps.iter().find_map(|s| match s.result() {
            Some(StepResult::Realization(r)) if r.result == name => Some(r.as_ref()),
            _ => None,
        })
    }

    /// Every realized network, in order.
    pub fn realizations(&self) -> impl Iterator<Item = &RealizationResult> {
        self.steps.iter().filter_map(|s| match s.result() {
            Some(StepResult::Realization(r)) => Some(r.as_ref()),
            _ => None,
        })
    }

    /// The exact function bound to `name` by a `synthesize` or `reduce` step.
    pub fn function(&self, name: &str) -> Option<Rf> {
        self.steps.iter().find_map(|s| match s.result() {
            Some(StepResult::Synthesis(r)) if r.unknown == name => Some(r.exact.clone()),
            Some(StepResult::Fit(r)) if r.result == name => r.exact.clone(),
            Some(StepResult::StateReduction(r)) if r.result == name => r.exact.clone(),
            Some(StepResult::Reduction(r)) if r.result == name => {
                let f = RationalFunction::new(
                    Poly::from_descending(r.num.clone()),
                    Poly::from_descending(r.den.clone()),
                )
                .ok()?;
                Rf::from_f64_exact(&f).ok()
            }
            _ => None,
        })
    }
}

/// Why a step failed, inside the runner.
#[derive(Debug)]
pub(super) struct Fail {
    span: Option<Span>,
    message: String,
    checkable: bool,
    /// A step this one depends on failed: (reason, step).
    skipped: Option<usize>,
}

impl Fail {
    /// A failure located at `span`.
    pub(super) fn at(span: Span, message: impl Into<String>) -> Fail {
        Fail {
            span: Some(span),
            message: message.into(),
            checkable: false,
            skipped: None,
        }
    }

    /// A failure that the checker should have reported (an unknown name or option).
    pub(super) fn checkable(span: Span, message: impl Into<String>) -> Fail {
        Fail {
            checkable: true,
            ..Fail::at(span, message)
        }
    }
}

impl<E: std::error::Error> From<E> for Fail {
    fn from(e: E) -> Fail {
        let mut message = e.to_string();
        let mut source = e.source();
        while let Some(s) = source {
            message.push_str(&format!(": {s}"));
            source = s.source();
        }
        Fail {
            span: None,
            message,
            checkable: false,
            skipped: None,
        }
    }
}

/// What one step produced, inside the runner.
struct StepOut {
    summary: String,
    text: String,
    result: StepResult,
}

/// The state of a run.
pub(super) struct Run<'a> {
    loaded: &'a Loaded,
    options: &'a RunOptions,
    /// Where `fit` steps get their data files.
    data: &'a dyn DataSource,
    /// Named exact functions: synthesized unknowns, reduced models, natural responses.
    functions: BTreeMap<String, Rf>,
    /// Named functions that came from floating-point computation (reduced models).
    from_float: BTreeMap<String, bool>,
    /// Names a failed step would have bound, with that step's index.
    missing: BTreeMap<String, usize>,
    /// Named results of earlier steps, for `compare`.
    results: BTreeMap<String, StepResult>,
    /// The desired response of the last synthesis, for the sea-state figure.
    desired: Option<Rf>,
    /// The unit of each named function (`N*m*s/rad`), for the axes of its figures: from the
    /// checker's dimension of a parameter, the domain of a synthesized unknown or response, the
    /// function a reduction came from, or the domain a function is realized in.
    units: BTreeMap<String, String>,
    files: Vec<OutputFile>,
}

impl<'a> Run<'a> {
    /// The unit of a named function's values; `1` when it is not known (a dimensionless ratio,
    /// or a parameter written as pure numbers).
    fn unit(&self, name: &str) -> String {
        self.units.get(name).cloned().unwrap_or_else(|| "1".into())
    }

    /// A curve of a named function with its unit.
    fn curve(&self, label: &str, name: &str, f: &Rf) -> Curve {
        Curve::new(label, f.clone(), &self.unit(name))
    }

    /// The domain of a chain or bond graph, when it names one.
    fn model_domain(&self, model: &str) -> Option<crate::lang::ast::Domain> {
        let m = &self.loaded.model;
        m.chain(model)
            .and_then(|c| c.domain)
            .or_else(|| m.bond_graph(model).and_then(|g| g.domain))
            .map(|d| d.domain)
    }

    /// The value of a named exact function, or of a parameter that is a function of `s` (with
    /// the model's limits, such as `K -> inf`, applied).
    pub(super) fn function(&self, name: &str, span: Span) -> Result<Rf, Fail> {
        if let Some(f) = self.functions.get(name) {
            return Ok(f.clone());
        }
        if let Some(step) = self.missing.get(name) {
            return Err(Fail {
                skipped: Some(*step),
                ..Fail::at(span, format!("`{name}` was not made: step {step} failed"))
            });
        }
        if let Some(v) = self.loaded.elab.env.get(name) {
            let v = self.apply_limits(v)?;
            return univariate(&v).map_err(|why| {
                Fail::at(
                    span,
                    format!("parameter `{name}` is not a function of s alone: {why}"),
                )
            });
        }
        if let Some(StepResult::StateReduction(r)) = self.results.get(name) {
            return Err(Fail::checkable(
                span,
                format!(
                    "`{name}` is the reduced state model of `{}`, which has {} inputs: only a one-input one-output model is a function of s",
                    r.target,
                    r.inputs.len()
                ),
            ));
        }
        if let Some(StepResult::Fit(f)) = self.results.get(name) {
            return Err(Fail::at(
                span,
                format!(
                    "`{name}` is a {}-port fit: only a one-port fit is a function of s",
                    f.fit.model.ports
                ),
            ));
        }
        Err(Fail::checkable(
            span,
            format!("no function named `{name}`: it must be a parameter, or the result of an earlier synthesize or reduce step"),
        ))
    }

    fn apply_limits(&self, v: &SymRational) -> Result<SymRational, Fail> {
        let mut v = v.clone();
        for (var, to) in &self.loaded.elab.limits {
            if v.variables().contains(var) {
                v = v.limit(var, *to)?;
            }
        }
        Ok(v)
    }

    /// Adds a figure and the CSV of its series (`NAME.svg` and `NAME.csv`) when figures are
    /// made. A figure that cannot be drawn is noted in the files as a text file saying why,
    /// rather than failing a step whose result is already computed.
    fn figure(
        &mut self,
        svg_name: &str,
        render: impl FnOnce() -> Result<figures::Rendered, crate::figures::FigureError>,
    ) {
        if !self.options.figures {
            return;
        }
        let stem = svg_name.trim_end_matches(".svg");
        match render() {
            Ok(r) => {
                self.files
                    .push(OutputFile::text(format!("{stem}.svg"), r.svg));
                self.files
                    .push(OutputFile::text(format!("{stem}.csv"), r.csv));
            }
            Err(e) => self.files.push(OutputFile::text(
                format!("{stem}.txt"),
                format!("the figure {stem} could not be drawn: {e}\n"),
            )),
        }
    }

    fn file(&mut self, name: String, render: impl FnOnce() -> String) -> String {
        if self.options.figures {
            let contents = render();
            self.files.push(OutputFile::text(name.clone(), contents));
        }
        name
    }
}

/// A symbolic function with every parameter numeric, as an exact function of `s`.
fn univariate(v: &SymRational) -> Result<Rf, String> {
    let (n, d) = v.to_univariate("s").map_err(|e| e.to_string())?;
    RationalFunction::new(Poly::from_ascending(n), Poly::from_ascending(d))
        .map_err(|e| e.to_string())
}

/// Runs every step of `loaded` (see the module documentation). Never fails: each step's
/// failure is in its [`StepRecord`].
///
/// ```
/// let source = "cauer 1\nparam Z = (s^2 + s + 1)/(s + 2)\ncheck passivity Z\nexpand Zx\nexpand Z\n";
/// // `Zx` is unknown: `check` would report it, so load refuses the model.
/// assert!(cauer::model::load("m.bg", source).is_err());
/// let ok = "cauer 1\nparam Z = (s^2 + s + 1)/(s + 2)\ncheck passivity Z\nexpand Z\n";
/// let model = cauer::model::load("m.bg", ok).unwrap();
/// let report = cauer::model::run(&model, &cauer::model::RunOptions { figures: false });
/// assert!(report.succeeded());
/// assert_eq!(report.steps.len(), 2);
/// ```
pub fn run(loaded: &Loaded, options: &RunOptions) -> RunReport {
    run_with(loaded, options, &NoData)
}

/// [`run`] with a source of the data files that `fit` steps name (see
/// [`DataSource`](super::DataSource)); the runner itself reads no file.
pub fn run_with(loaded: &Loaded, options: &RunOptions, data: &dyn DataSource) -> RunReport {
    let mut run = Run {
        loaded,
        options,
        data,
        functions: BTreeMap::new(),
        from_float: BTreeMap::new(),
        missing: BTreeMap::new(),
        results: BTreeMap::new(),
        desired: None,
        units: crate::lang::parameter_dimensions(&loaded.model)
            .into_iter()
            .map(|(name, d)| (name, units::unit_label(d)))
            .collect(),
        files: Vec::new(),
    };
    let model = &loaded.model;
    let title = model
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
        .unwrap_or_else(|| loaded.file.clone());
    let mut steps = Vec::new();
    let mut comparisons = Vec::new();
    let mut errata: Vec<(&'static str, &'static str)> = Vec::new();
    for (i, step) in model.steps.iter().enumerate() {
        let (line, column) = loaded.lines.line_col(&loaded.source, step.span.start);
        let statement = loaded
            .source
            .get(step.span.start..step.span.end)
            .unwrap_or("")
            .trim()
            .to_string();
        let started = std::time::Instant::now();
        let files_before = run.files.len();
        let outcome = match execute(&mut run, step) {
            Ok(out) => {
                if let StepResult::Comparison(c) = &out.result {
                    comparisons.extend(c.rows.iter().cloned());
                    for e in &c.errata {
                        if !errata.contains(e) {
                            errata.push(*e);
                        }
                    }
                }
                if let Some(name) = step.kind.result() {
                    run.results.insert(name.name.clone(), out.result.clone());
                }
                StepOutcome::Done {
                    summary: out.summary,
                    result: out.result,
                    text: out.text,
                }
            }
            Err(fail) => {
                // The names this step would have made are missing for the steps after it.
                for name in made_by(step) {
                    run.missing.insert(name, i + 1);
                }
                match fail.skipped {
                    Some(depends_on) => StepOutcome::Skipped {
                        reason: fail.message,
                        depends_on,
                    },
                    None => {
                        let span = fail.span.unwrap_or(step.span);
                        let message = format!(
                            "step {} (`{}`) failed: {}",
                            i + 1,
                            step.kind.keyword(),
                            fail.message
                        );
                        StepOutcome::Failed {
                            diagnostic: step_diagnostic(loaded, span, &message),
                            checkable: fail.checkable,
                        }
                    }
                }
            }
        };
        steps.push(StepRecord {
            step: i + 1,
            keyword: step.kind.keyword(),
            statement,
            line,
            column,
            outcome,
            files: run.files[files_before..]
                .iter()
                .map(|f| f.name.clone())
                .collect(),
            elapsed_ms: started.elapsed().as_secs_f64() * 1e3,
        });
    }
    RunReport {
        model: title,
        file: loaded.file.clone(),
        warnings: loaded.warnings.clone(),
        steps,
        comparisons,
        errata,
        files: run.files,
    }
}

/// The names a step binds when it succeeds.
fn made_by(step: &Step) -> Vec<String> {
    match &step.kind {
        StepKind::Synthesize { unknown, .. } => vec![unknown.name.clone(), "natural".into()],
        StepKind::Reduce {
            target,
            order,
            result,
            ..
        } => vec![reduce_name(target, *order, result)],
        StepKind::Realize { target, result, .. } => vec![realize_name(target, result)],
        StepKind::Fit { name, result, .. } => vec![result.as_ref().unwrap_or(name).name.clone()],
        _ => Vec::new(),
    }
}

fn reduce_name(
    target: &crate::lang::ast::Ident,
    order: u32,
    result: &Option<crate::lang::ast::Ident>,
) -> String {
    result
        .as_ref()
        .map(|r| r.name.clone())
        .unwrap_or_else(|| format!("{}_r{order}", target.name))
}

fn realize_name(
    target: &crate::lang::ast::Ident,
    result: &Option<crate::lang::ast::Ident>,
) -> String {
    result
        .as_ref()
        .map(|r| r.name.clone())
        .unwrap_or_else(|| format!("{}_network", target.name))
}

fn step_diagnostic(loaded: &Loaded, span: Span, message: &str) -> DiagnosticReport {
    let (line, column) = loaded.lines.line_col(&loaded.source, span.start);
    let rendered = render_at_with(
        &Snippet {
            severity: Severity::Error,
            code: "R001",
            message,
            label: "",
            span,
            hint: None,
        },
        &loaded.file,
        &loaded.source,
        &loaded.lines,
    );
    DiagnosticReport {
        severity: "error",
        code: "R001".into(),
        message: message.to_string(),
        line,
        column,
        hint: None,
        rendered,
    }
}

fn execute(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    match &step.kind {
        StepKind::Derive {
            derivation,
            target,
            form,
        } => derive_step(run, *derivation, target, *form),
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
            expand(&target.name, &z)
        }
        StepKind::Reduce {
            state: true,
            target,
            order,
            method,
            options,
            result,
        } => {
            let result = reduce_name(target, *order, result);
            reduce_state(run, target, *order as usize, *method, options, &result)
        }
        StepKind::Reduce {
            state: false,
            target,
            order,
            method,
            options,
            result,
        } => {
            let z = run.function(&target.name, target.span)?;
            let result = reduce_name(target, *order, result);
            reduce(
                run,
                &target.name,
                &z,
                *order as usize,
                *method,
                options,
                &result,
            )
        }
        StepKind::Realize {
            target,
            form,
            domain,
            options,
            result,
        } => {
            let z = run.function(&target.name, target.span)?;
            let result = realize_name(target, result);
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
        StepKind::Plot {
            kind,
            targets,
            options,
        } => plot(run, *kind, targets, options, step.span),
        StepKind::Simulate { scenario } => simulate(run, scenario),
        StepKind::Compare { target, reference } => compare(run, target, reference),
        StepKind::Fit {
            name,
            file,
            options,
            result,
        } => {
            let result = result.as_ref().unwrap_or(name).name.clone();
            fit::fit_step(run, name, file, options, &result)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// derive
// ---------------------------------------------------------------------------------------------

fn derive_step(
    run: &mut Run<'_>,
    derivation: Derivation,
    target: &crate::lang::ast::Ident,
    form: Option<crate::twoport::Form>,
) -> Result<StepOut, Fail> {
    let loaded = run.loaded;
    // The whole `source()` chain goes into the message (`Fail::from`), at the target's span.
    let located = |e: super::ModelError| Fail {
        span: Some(target.span),
        ..Fail::from(e)
    };
    match derivation {
        Derivation::TransmissionMatrix => {
            let form = form.unwrap_or(crate::twoport::Form::Abcd);
            let which = if loaded.model.chain(&target.name).is_some() {
                derive::Target::Chain(target.name.clone())
            } else {
                derive::Target::Graph(target.name.clone())
            };
            // The symbolic matrix keeps the parameter names (eq. 41-42 as printed).
            let env = super::plant_env(&loaded.model)?;
            let (sym_elab, _) = elaborate(&loaded.model, ParameterMode::Symbolic, env);
            let r = derive::tmatrix(&loaded.model, &sym_elab, Some(which), true, form, None)
                .map_err(located)?;
            let text = format!(
                "{}\nLaTeX:\n{}",
                derive::render_tmatrix(&r, false),
                derive::render_tmatrix(&r, true)
            );
            Ok(StepOut {
                summary: format!("transmission matrix of `{}` (symbolic, exact)", target.name),
                text,
                result: StepResult::TransmissionMatrix(Box::new(r)),
            })
        }
        Derivation::StateSpace => {
            let r = derive::state(
                &loaded.model,
                &loaded.elab,
                Some(&target.name),
                false,
                false,
                None,
            )
            .map_err(located)?;
            Ok(StepOut {
                summary: format!("state equations of `{}` (exact)", target.name),
                text: derive::render_state(&r, false),
                result: StepResult::StateEquations(Box::new(r)),
            })
        }
        Derivation::Causality => causality_step(run, target, "causality"),
    }
}

/// The causal assignment of a bond graph (SCAP), printed as text and drawn (SVG and TikZ) with
/// figures: `derive causality` (files `causality_NAME.*`) and `plot bondgraph`
/// (`bondgraph_NAME.*`).
fn causality_step(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    prefix: &str,
) -> Result<StepOut, Fail> {
    use crate::emit::bond_graph;
    let graph = run.loaded.elab.graph(&target.name).ok_or_else(|| {
        Fail::checkable(
            target.span,
            format!("no bond graph named `{}`", target.name),
        )
    })?;
    let causality = crate::bondgraph::causality::assign_causality(graph);
    let assignment = bond_graph::causal_assignment(graph, &causality);
    let text = bond_graph::causality_text(&assignment);
    if run.options.figures {
        let drawing = bond_graph::layout(graph, &causality);
        let stem = format!("{prefix}_{}", target.name);
        run.file(format!("{stem}.svg"), || bond_graph::svg(&drawing));
        run.file(format!("{stem}.tex"), || bond_graph::tikz(&drawing));
    }
    let storage = assignment.storage.len();
    let integral = assignment.storage.iter().filter(|s| s.integral).count();
    Ok(StepOut {
        summary: format!(
            "causal assignment of `{}`: {} bonds, {integral} of {storage} storage elements in integral causality, {} warning(s)",
            target.name,
            assignment.bonds.len(),
            assignment.warnings.len()
        ),
        text,
        result: StepResult::Causality(Box::new(assignment)),
    })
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
    span: Span,
) -> Result<(Vec<Section>, UnknownIn), Fail> {
    let elab = &run.loaded.elab;
    let sym: Vec<SymSection> = if let Some(c) = elab.chain(model) {
        c.sections.clone()
    } else if let Some(g) = elab.graph(model) {
        sections_of_graph(g)?
    } else {
        return Err(Fail::checkable(
            span,
            format!("no chain or bond graph named `{model}`"),
        ));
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
                let c = univariate(&run.apply_limits(n)?).map_err(|why| Fail::at(span, why))?;
                let k = match c.at_zero() {
                    Limit::Finite(k) if c.is_polynomial() && c.num().degree_or_zero() == 0 => k,
                    _ => {
                        return Err(Fail::at(
                            span,
                            format!(
                                "a transformer or gyrator modulus must be a constant, not `{c}`"
                            ),
                        ))
                    }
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
            return Err(Fail::at(span, format!("the unknown `{unknown}` must be alone in its section (not summed with other elements)")));
        }
        let f = univariate(&run.apply_limits(&value)?).map_err(|why| {
            Fail::at(
                span,
                format!("a section still has symbolic parameters: {why}"),
            )
        })?;
        out.push(Section::Known(if series {
            TwoPort::series(f)
        } else {
            TwoPort::shunt(f)
        }));
    }
    match (found, relation) {
        (1, Some(how)) => Ok((out, how)),
        (0, _) => Err(Fail::at(
            span,
            format!("`{model}` has no section holding the unknown `{unknown}`"),
        )),
        (n, _) => Err(Fail::at(
            span,
            format!("the unknown `{unknown}` appears in {n} sections"),
        )),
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

/// Which port a name refers to: a port name, `port1`/`port2`, or a node on a port's bond.
fn port_of(run: &Run<'_>, model: &str, name: &str) -> Option<usize> {
    match name {
        "port1" | "p1" => return Some(1),
        "port2" | "p2" => return Some(2),
        _ => {}
    }
    let graph = run.loaded.model.bond_graph(model)?;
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

/// The canonical-form entry that a response `signal(X) / signal(Y)` names, its name (`H22`) and
/// the termination it implies (which signal of which port is held at zero).
fn response_target(
    run: &Run<'_>,
    model: &str,
    lhs: &Expr,
) -> Result<(Target, String, String), Fail> {
    let ExprKind::Binary {
        op: BinaryOp::Div,
        lhs: top,
        rhs: bottom,
    } = &lhs.kind
    else {
        return Err(Fail::checkable(
            lhs.span,
            "the response must read `flow(X)/effort(Y)` or `effort(X)/flow(Y)`",
        ));
    };
    let signal = |e: &Expr| -> Result<(String, usize), Fail> {
        if let ExprKind::Call { callee, args } = &e.kind {
            if let [Argument {
                value, name: None, ..
            }] = args.as_slice()
            {
                if let ExprKind::Name(p) = &value.kind {
                    let port = port_of(run, model, &p.dotted()).ok_or_else(|| {
                        Fail::at(
                            value.span,
                            format!("`{p}` is not on a port of `{model}`: name a port, or an element or junction on a port's bond"),
                        )
                    })?;
                    return Ok((callee.dotted(), port));
                }
            }
        }
        Err(Fail::checkable(
            e.span,
            "expected `flow(NAME)` or `effort(NAME)`",
        ))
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
            _ if pt == pb => return Err(Fail::at(
                lhs.span,
                "at one port the response must divide a flow by an effort or an effort by a flow",
            )),
            _ => {
                return Err(Fail::at(
                    lhs.span,
                    "the response must be a ratio of `flow(X)` and `effort(Y)` signals",
                ))
            }
        };
    let name = format!("{}{}{}", target.form.name(), target.row, target.col);
    Ok((target, name, condition))
}

/// The unit of a response `signal(X)/signal(Y)` in `domain`: an impedance (effort over flow),
/// an admittance (flow over effort) or `1` (a ratio of like signals).
fn response_unit(lhs: &Expr, domain: crate::lang::ast::Domain) -> Option<String> {
    let ExprKind::Binary {
        op: BinaryOp::Div,
        lhs: top,
        rhs: bottom,
    } = &lhs.kind
    else {
        return None;
    };
    let signal = |e: &Expr| match &e.kind {
        ExprKind::Call { callee, .. } => Some(callee.dotted()),
        _ => None,
    };
    Some(
        match (signal(top)?.as_str(), signal(bottom)?.as_str()) {
            ("effort", "flow") => Quantity::Impedance.unit_name(domain),
            ("flow", "effort") => Quantity::Admittance.unit_name(domain),
            _ => "1",
        }
        .to_string(),
    )
}

/// The roots of an exact polynomial from its square-free decomposition: rational roots exactly
/// (a linear square-free factor or a quadratic with a square discriminant), the others
/// numerically, each with its multiplicity. A double root stays one double root instead of a
/// pair of nearby complex roots (errata E4).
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
                out.push(format!("{}{times}", crate::number::complex_text(z)));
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
) -> Result<StepOut, Fail> {
    let (sections, relation) = numeric_sections(run, model, unknown, span)?;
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
    if let Some(d) = run.model_domain(model) {
        // The section holds an impedance (series) or an admittance (shunt); the unknown's
        // symbol is that value or its reciprocal.
        let series = matches!(solution.kind, UnknownKind::SeriesImpedance);
        let direct = matches!(relation, UnknownIn::Direct);
        let q = if series == direct {
            Quantity::Impedance
        } else {
            Quantity::Admittance
        };
        run.units
            .insert(unknown.to_string(), q.unit_name(d).to_string());
        if let Some(u) = response_unit(lhs, d) {
            run.units.insert("natural".into(), u.clone());
            run.units.insert("desired".into(), u);
        }
    }
    if let Ok(natural) = &natural_or {
        run.functions.insert("natural".to_string(), natural.clone());
    }
    run.desired = Some(desired.clone());
    let natural_text = match &natural_or {
        Ok(n) => n.to_string(),
        Err(why) => format!("none ({why})"),
    };
    // Check: the chain with the solution meets the target exactly.
    let achieved = synthesis::solve::response(&sections, target, Some(&impedance))?;
    let meets = achieved == desired;
    let poles = exact_roots(symbol_value.den());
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
        poles.join(", ")
    ));
    // The figures of a synthesis: the natural and desired responses, and the unknown's
    // impedance, over the band of their critical frequencies.
    if let Ok(natural) = &natural_or {
        let file = format!("responses_{unknown}.svg");
        let curves = [
            run.curve("natural", "natural", natural),
            run.curve("desired", "desired", &desired),
        ];
        let title = format!("Natural and desired response {entry_name} of `{model}`");
        run.figure(&file, || {
            figures::bode(&title, &curves, &FrequencyOptions::default())
        });
    }
    Ok(StepOut {
        summary: format!(
            "synthesized `{unknown}` of degree {}/{} exactly",
            symbol_value.num().degree_or_zero(),
            symbol_value.den().degree_or_zero()
        ),
        text,
        result: StepResult::Synthesis(Box::new(SynthesisResult {
            unknown: unknown.to_string(),
            response: entry_name,
            termination: condition,
            natural: natural_or.as_ref().ok().map(FunctionData::new),
            desired: FunctionData::new(&desired),
            value: FunctionData::new(&symbol_value),
            impedance: FunctionData::new(&impedance),
            meets_desired_exactly: meets,
            poles,
            exact: symbol_value,
        })),
    })
}

// ---------------------------------------------------------------------------------------------
// passivity and partial fractions
// ---------------------------------------------------------------------------------------------

fn passivity(run: &mut Run<'_>, name: &str, z: &Rf) -> Result<StepOut, Fail> {
    crate::passivity::check_positivity_cost(z)?;
    let report = crate::passivity::is_positive_real(z);
    let from_float = run.from_float.get(name).copied().unwrap_or(false);
    let mut text = crate::passivity::render::report_text(z, &report);
    if from_float {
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
        result: StepResult::Passivity(Box::new(PassivityResult {
            target: name.to_string(),
            function: FunctionData::new(z),
            positive_real: report.positive_real,
            from_float,
            report,
        })),
    })
}

fn expand(name: &str, z: &Rf) -> Result<StepOut, Fail> {
    let split = synthesis::split_passive(z)?;
    let text = synthesis::render::split_text(&split);
    Ok(StepOut {
        summary: format!("partial fractions of `{name}` (exact) and its passive/active split"),
        text,
        result: StepResult::PartialFractions(Box::new(SplitResult {
            target: name.to_string(),
            split,
        })),
    })
}

// ---------------------------------------------------------------------------------------------
// reduce
// ---------------------------------------------------------------------------------------------

/// The options of a `reduce` step (shared by the function and the `state of` forms).
fn reduce_options(
    run: &Run<'_>,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
) -> Result<ReduceOptions, Fail> {
    let mut stable_part_only = false;
    for (option, value) in step_options(run, "reduce", builtins::REDUCE_OPTIONS, options)? {
        if let (StepOptionId::StablePart, OptionValue::Number(v)) = (option, value) {
            stable_part_only = !num_traits::Zero::is_zero(&v);
        }
    }
    let method = method.unwrap_or(ReductionMethod::Balanced);
    Ok(ReduceOptions {
        order: OrderChoice::Fixed(order),
        method,
        stable_part_only,
    })
}

/// A reduction error, with the hint for an unstable system.
fn reduce_fail(e: crate::reduction::ReductionError) -> Fail {
    use crate::reduction::ReductionError::{MarginallyStable, NotStable, Unstable};
    let unstable = matches!(
        e,
        Unstable { .. } | MarginallyStable { .. } | NotStable { .. }
    );
    let mut fail = Fail::from(e);
    if unstable {
        fail.message
            .push_str("; `stable_part = 1` reduces the stable part and keeps the rest");
    }
    fail
}

/// `reduce state of GRAPH to order N`: the bond graph's port state equations, reduced (MIMO).
fn reduce_state(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let opts = reduce_options(run, order, method, options)?;
    let loaded = run.loaded;
    let name = &target.name;
    let ports = derive::port_state_space(&loaded.model, &loaded.elab, name).map_err(|e| Fail {
        span: Some(target.span),
        ..Fail::from(e)
    })?;
    let report = crate::reduction::reduce_report(&ports.system, &opts, &MeasureOptions::default())
        .map_err(reduce_fail)?;
    let method_name = opts.method.description();
    let hinf = report.hinf_error;
    let verdict = match (&report.passivity, &report.passivity_not_tested) {
        (Some(v), _) if v.positive_real => format!("positive real ({})", v.why),
        (Some(v), _) => format!("NOT positive real ({})", v.why),
        (None, Some(why)) => format!("not tested: {why}"),
        (None, None) => "not tested".to_string(),
    };
    let mut text = render_state_reduction(&ports, &report, method_name, result, &verdict);
    let exact = bind_state_function(run, name, &ports, &report.reduced, result)?;
    if let Some(f) = &exact {
        let d = FunctionData::new(f);
        text.push_str(&format!(
            "{result}(s) = {} = ({}) / ({}) (the reduced model's transfer function, a function of s for later steps)\n",
            ports.outputs[0].clone() + " / " + &ports.inputs[0],
            d.num.iter().map(|c| format_f64(*c, 6)).collect::<Vec<_>>().join(", "),
            d.den.iter().map(|c| format_f64(*c, 6)).collect::<Vec<_>>().join(", ")
        ));
    }
    Ok(StepOut {
        summary: format!(
            "reduced the state equations of `{name}` ({} states, {} inputs) to order {} as `{result}` (bound {}, achieved {}; {})",
            ports.states.len(),
            ports.inputs.len(),
            report.order,
            format_f64(report.error_bound, 3),
            hinf.map_or("not measured".to_string(), |h| format_f64(h.value, 3)),
            match &report.passivity {
                Some(v) if v.positive_real => "positive real",
                Some(_) => "not positive real",
                None => "passivity not tested",
            }
        ),
        text,
        result: StepResult::StateReduction(Box::new(StateReductionResult {
            target: name.clone(),
            result: result.to_string(),
            method_name,
            states: ports.states,
            inputs: ports.inputs,
            outputs: ports.outputs,
            report,
            function: exact.as_ref().map(FunctionData::new),
            exact,
        })),
    })
}

/// Binds the transfer function of a one-input one-output reduced state model to `result`, as
/// a function of `s` for later steps (`plot bode`, `check passivity`, `realize`), with the unit
/// of its immittance: an admittance when the input is an effort (its output a flow), an
/// impedance when it is a flow. A multi-input model binds nothing.
fn bind_state_function(
    run: &mut Run<'_>,
    graph: &str,
    ports: &derive::PortStateSpace,
    reduced: &crate::reduction::StateSpace,
    result: &str,
) -> Result<Option<Rf>, Fail> {
    if reduced.inputs() != 1 || reduced.outputs() != 1 {
        return Ok(None);
    }
    let (num, den) = reduced.to_transfer_function().map_err(reduce_fail)?;
    let f = RationalFunction::new(Poly::from_descending(num), Poly::from_descending(den))?;
    let exact = Rf::from_f64_exact(&f)?;
    run.functions.insert(result.to_string(), exact.clone());
    run.from_float.insert(result.to_string(), true);
    if let Some(d) = run.model_domain(graph) {
        // The output of an effort input is the flow into the graph, and conversely.
        let q = if ports.outputs[0].starts_with('e') {
            Quantity::Impedance
        } else {
            Quantity::Admittance
        };
        run.units
            .insert(result.to_string(), q.unit_name(d).to_string());
    }
    Ok(Some(exact))
}

/// The text section of `reduce state of`.
fn render_state_reduction(
    ports: &derive::PortStateSpace,
    report: &crate::reduction::ReductionReport,
    method_name: &str,
    result: &str,
    verdict: &str,
) -> String {
    let list = |v: &[f64], digits: usize| {
        v.iter()
            .map(|x| format_f64(*x, digits))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut text = format!(
        "{method_name} of the state equations of `{}` ({} states) to order {} as `{result}` (f64)\n",
        ports.graph,
        ports.states.len(),
        report.order
    );
    text.push_str(&format!(
        "u = ({}); y = ({}) (each input with its power-conjugate output)\n",
        ports.inputs.join(", "),
        ports.outputs.join(", ")
    ));
    text.push_str(&format!(
        "Hankel singular values: [{}]\n",
        list(&report.hsv, 5)
    ));
    text.push_str(&format!(
        "a priori bound = {}",
        format_f64(report.error_bound, 5)
    ));
    match &report.hinf_error {
        Some(h) => text.push_str(&format!(
            "; achieved H-inf error = {} at w = {} rad/s (certified upper bound {})\n",
            format_f64(h.value, 5),
            format_f64(h.omega, 4),
            format_f64(h.upper, 5)
        )),
        None => text.push('\n'),
    }
    let r = &report.reduced;
    for (label, m) in [("A", &r.A), ("B", &r.B), ("C", &r.C), ("D", &r.D)] {
        text.push_str(&format!(
            "{label}_{result} ({} x {}):\n",
            m.nrows(),
            m.ncols()
        ));
        for i in 0..m.nrows() {
            let row: Vec<f64> = (0..m.ncols()).map(|j| m[(i, j)]).collect();
            text.push_str(&format!("  [{}]\n", list(&row, 6)));
        }
    }
    text.push_str(&format!("passivity of `{result}`: {verdict}\n"));
    text
}

fn reduce(
    run: &mut Run<'_>,
    name: &str,
    z: &Rf,
    order: usize,
    method: Option<ReductionMethod>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let opts = reduce_options(run, order, method, options)?;
    let method = opts.method;
    let reduction =
        reduce_exact_function(z, &opts, &MeasureOptions::default()).map_err(reduce_fail)?;
    let out = &reduction.report;
    let hinf = out
        .hinf_error
        .ok_or(crate::reduction::ReductionError::HinfNoConvergence { iterations: 0 })?;
    let rn = reduction.function.num().descending();
    let rd = reduction.function.den().descending();
    let reduced = Rf::from_f64_exact(&reduction.function)?;
    run.functions.insert(result.to_string(), reduced.clone());
    run.from_float.insert(result.to_string(), true);
    if let Some(u) = run.units.get(name).cloned() {
        run.units.insert(result.to_string(), u);
    }
    let exact_pr = crate::passivity::is_positive_real(&reduced);
    let lead = rd[0];
    let method_name = method.description();
    let mut text = format!("{method_name} of `{name}` to order {order} (f64)\n");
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
        format_f64(hinf.value, 5),
        format_f64(hinf.omega, 4),
        format_f64(hinf.upper, 5)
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
    let curves = [
        run.curve(
            &format!("{name} (order {})", z.den().degree_or_zero()),
            name,
            z,
        ),
        run.curve(&format!("{result} (order {order})"), result, &reduced),
    ];
    let title = format!("`{name}` against its reduction `{result}`");
    run.figure(&format!("reduction_{result}.svg"), || {
        figures::bode(&title, &curves, &FrequencyOptions::default())
    });
    Ok(StepOut {
        summary: format!(
            "reduced `{name}` to order {order} as `{result}` (bound {}, achieved {}; {})",
            format_f64(out.error_bound, 3),
            format_f64(hinf.value, 3),
            if exact_pr.positive_real {
                "positive real"
            } else {
                "not positive real"
            }
        ),
        text,
        result: StepResult::Reduction(Box::new(ReductionResult {
            target: name.to_string(),
            result: result.to_string(),
            method: method_name,
            order,
            hsv: out.hsv.clone(),
            error_bound: out.error_bound,
            hinf_error: hinf.value,
            hinf_error_frequency: hinf.omega.is_finite().then_some(hinf.omega),
            hinf_error_upper: hinf.upper,
            kept_states: out.kept_states,
            num: rn,
            den: rd,
            function: FunctionData::new(&reduced),
            positive_real_exact: exact_pr.positive_real,
        })),
    })
}

// ---------------------------------------------------------------------------------------------
// realize
// ---------------------------------------------------------------------------------------------

/// The value of a step's named option: a number, or one of the option's words.
enum OptionValue {
    Number(Rational),
    Word(String),
}

/// Reads the named options of a step against its table ([`builtins::REALIZE_OPTIONS`],
/// [`builtins::REDUCE_OPTIONS`]), with the checker's rules: a known name, a word option one of
/// its words, a number option a constant.
fn step_options(
    run: &Run<'_>,
    keyword: &str,
    table: &'static [builtins::StepOption],
    options: &[Argument],
) -> Result<Vec<(StepOptionId, OptionValue)>, Fail> {
    let mut out = Vec::with_capacity(options.len());
    for a in options {
        let key = a.name.as_ref().map(|n| n.name.as_str()).unwrap_or("");
        let Some(option) = table.iter().find(|o| o.name == key) else {
            let names: Vec<&str> = table.iter().map(|o| o.name).collect();
            return Err(Fail::checkable(
                a.span,
                format!(
                    "unknown option `{key}`: {keyword} takes {}",
                    names.join(", ")
                ),
            ));
        };
        let value = if option.words.is_empty() {
            let v = eval_expr(&a.value, &run.loaded.elab.env)
                .ok()
                .and_then(|v| v.as_constant())
                .ok_or_else(|| Fail::at(a.span, format!("`{key}` must be a number")))?;
            OptionValue::Number(v)
        } else {
            let word = match &a.value.kind {
                crate::lang::ast::ExprKind::Name(path) => path.dotted(),
                _ => String::new(),
            };
            if !option.words.contains(&word.as_str()) {
                return Err(Fail::checkable(
                    a.value.span,
                    format!("`{key}` is one of {}", option.words.join(", ")),
                ));
            }
            OptionValue::Word(word)
        };
        out.push((option.id, value));
    }
    Ok(out)
}

fn realize(
    run: &mut Run<'_>,
    name: &str,
    z: &Rf,
    form: Option<Method>,
    domain: Option<crate::lang::ast::Domain>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let method = form.unwrap_or(Method::Auto);
    let mut kt = None;
    let mut grounded = false;
    let mut mobility = false;
    // A function in a mechanical impedance unit, or an explicit `analogy = force_voltage`, is
    // read by the force-voltage analogy; an electrical function is an impedance as it is.
    let mut force_voltage = run.units.get(name).is_some_and(|u| {
        [
            crate::lang::ast::Domain::Translational,
            crate::lang::ast::Domain::Rotational,
        ]
        .iter()
        .any(|&d| Quantity::Impedance.unit_name(d) == u)
    });
    for (option, value) in step_options(run, "realize", builtins::REALIZE_OPTIONS, options)? {
        match (option, value) {
            (StepOptionId::Kt, OptionValue::Number(v)) => kt = Some(v),
            (StepOptionId::Grounded, OptionValue::Number(v)) => {
                grounded = !num_traits::Zero::is_zero(&v)
            }
            (StepOptionId::Analogy, OptionValue::Word(w)) => {
                mobility = w == "force_current";
                force_voltage |= w == "force_voltage";
            }
            _ => {}
        }
    }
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
            mapping: match (kt, mobility) {
                (Some(kt), _) => ElectricalMapping::Motor { kt },
                (None, false) if force_voltage => ElectricalMapping::ForceVoltage,
                (None, false) => ElectricalMapping::Impedance,
                (None, true) => ElectricalMapping::Mobility,
            },
        },
        crate::lang::ast::Domain::Hydraulic => {
            return Err(Fail::checkable(
                options
                    .first()
                    .map_or(Span { start: 0, end: 0 }, |a| a.span),
                "hydraulic networks are not supported by realize",
            ))
        }
    };
    let (realization, circuit) = domain::realize_in(z, method, &domain)?;
    // A function without a unit of its own is an impedance in the domain it is realized in (a
    // motor's electrical network realizes a rotational impedance).
    if !run.units.contains_key(name) {
        let d = match &domain {
            Domain::Translational { .. } => crate::lang::ast::Domain::Translational,
            Domain::Rotational
            | Domain::Electrical {
                mapping: ElectricalMapping::Motor { .. },
            } => crate::lang::ast::Domain::Rotational,
            Domain::Electrical { .. } => crate::lang::ast::Domain::Electrical,
        };
        run.units.insert(
            name.to_string(),
            Quantity::Impedance.unit_name(d).to_string(),
        );
    }
    let doc = crate::emit::Document {
        name: result,
        function: z,
        realization: &realization,
        circuit: &circuit,
    };
    let text = crate::emit::text::emit(&doc);
    let network = crate::emit::json::emit(&doc);
    let dname = domain.name();
    run.file(format!("{result}_{dname}.svg"), || {
        crate::emit::svg::emit(&doc)
    });
    // Every domain gets a netlist: mechanical networks through the force-current analogy (the
    // mapping is in the netlist's comments), the motor as a gyrator subcircuit.
    run.file(format!("{result}.cir"), || crate::emit::spice::emit(&doc));
    run.file(format!("{result}_{dname}.tex"), || {
        crate::emit::tikz::emit(&doc)
    });
    Ok(StepOut {
        summary: format!("realized `{name}` as `{result}` in the {dname} domain (verified)"),
        text,
        result: StepResult::Realization(Box::new(RealizationResult {
            target: name.to_string(),
            result: result.to_string(),
            domain: dname,
            network,
            realization,
            circuit,
        })),
    })
}

// ---------------------------------------------------------------------------------------------
// plot
// ---------------------------------------------------------------------------------------------

/// The frequency sweep and the step-response span a plot's options ask for
/// ([`builtins::PLOT_OPTIONS`]; the checker has checked them).
fn plot_options(
    options: &[crate::lang::ast::PlotClause],
) -> Result<(FrequencyOptions, Option<f64>), Fail> {
    let mut freq = FrequencyOptions::default();
    let (mut from, mut to) = (None, None);
    for o in options {
        let Some(spec) = builtins::plot_option(&o.word.name) else {
            return Err(Fail::checkable(
                o.word.span,
                format!("unknown plot option `{}`", o.word.name),
            ));
        };
        let v: f64 = o
            .value
            .parse()
            .map_err(|_| Fail::checkable(o.value_span, format!("`{}` is not a number", o.value)))?;
        match spec.id {
            builtins::PlotOption::From => from = Some(v),
            builtins::PlotOption::To => to = Some(v),
            builtins::PlotOption::Points => freq.points = v as usize,
        }
    }
    if let (Some(from), Some(to)) = (from, to) {
        freq.range = crate::figures::FrequencyRange::Fixed { from, to };
    }
    Ok((freq, to))
}

fn plot(
    run: &mut Run<'_>,
    kind: PlotKind,
    targets: &[crate::lang::ast::Ident],
    options: &[crate::lang::ast::PlotClause],
    span: Span,
) -> Result<StepOut, Fail> {
    if kind == PlotKind::BondGraph {
        let mut outs = Vec::new();
        for t in targets {
            outs.push(causality_step(run, t, "bondgraph")?);
        }
        if outs.len() == 1 {
            return Ok(outs.remove(0));
        }
        let text = outs
            .iter()
            .map(|o| o.text.as_str())
            .collect::<Vec<_>>()
            .join("\n");
        let summary = outs
            .iter()
            .map(|o| o.summary.as_str())
            .collect::<Vec<_>>()
            .join("; ");
        let last = outs
            .pop()
            .ok_or_else(|| Fail::at(span, "no bond graph to draw"))?;
        return Ok(StepOut {
            summary,
            text,
            result: last.result,
        });
    }
    let (freq, span_s) = plot_options(options)?;
    let mut curves = Vec::new();
    for t in targets {
        let f = run.function(&t.name, t.span)?;
        curves.push(run.curve(&t.name, &t.name, &f));
    }
    let names: Vec<String> = targets.iter().map(|t| t.name.clone()).collect();
    let list = names.join(", ");
    let sweep = format!(
        "f64 sweep, {} points, {}",
        freq.points,
        match freq.range {
            crate::figures::FrequencyRange::Auto =>
                "over the decades of the poles and zeros".to_string(),
            crate::figures::FrequencyRange::Fixed { from, to } => format!(
                "from {} to {} rad/s",
                format_f64(from, 6),
                format_f64(to, 6)
            ),
        }
    );
    let (prefix, what): (&'static str, (&str, String)) = match kind {
        PlotKind::Bode => ("bode", ("Bode plot", sweep)),
        PlotKind::Nyquist => (
            "nyquist",
            (
                "Nyquist diagram",
                format!("{sweep}, and the mirror for w < 0"),
            ),
        ),
        PlotKind::PoleZero => ("poles", ("pole-zero map", "f64 roots".into())),
        PlotKind::Step => (
            "step",
            (
                "step response",
                format!(
                    "f64, companion form, Dormand-Prince 5(4), {}",
                    match span_s {
                        Some(t) => format!("0 to {} s", format_f64(t, 6)),
                        None => "over eight time constants of the slowest pole".into(),
                    }
                ),
            ),
        ),
        PlotKind::BondGraph => return Err(Fail::at(span, "a bond graph is drawn above")),
    };
    // The step response is computed even without figures: an improper function fails here.
    let figure = match kind {
        PlotKind::Bode => figures::bode(&format!("Bode plot of {list}"), &curves, &freq),
        PlotKind::Nyquist => {
            figures::nyquist(&format!("Nyquist diagram of {list}"), &curves, &freq)
        }
        PlotKind::PoleZero => figures::pole_zero(&format!("Poles and zeros of {list}"), &curves),
        PlotKind::Step => figures::step(&format!("Step response of {list}"), &curves, span_s),
        PlotKind::BondGraph => return Err(Fail::at(span, "a bond graph is drawn above")),
    }
    .map_err(|e| Fail::at(span, e.to_string()))?;
    let file = format!("{prefix}_{}.svg", names.join("_"));
    run.figure(&file, || Ok(figure));
    Ok(StepOut {
        summary: format!("{} of {list} ({})", what.0, what.1),
        text: format!("written as {file} with --out\n"),
        result: StepResult::Plot(Box::new(PlotResult {
            kind: prefix,
            functions: names,
            file,
        })),
    })
}

// ---------------------------------------------------------------------------------------------
// simulate
// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------
// compare
// ---------------------------------------------------------------------------------------------

fn compare(
    run: &mut Run<'_>,
    target: &crate::lang::ast::Ident,
    reference: &Path,
) -> Result<StepOut, Fail> {
    let key = match reference.parts.as_slice() {
        [head, key] if head.name == "report" => key.name.as_str(),
        _ => "",
    };
    let Some(r) = published::reference(key) else {
        return Err(Fail::checkable(
            reference.span,
            format!(
                "no published reference `{}`: the references are report.{}",
                reference.dotted(),
                published::keys().join(", report.")
            ),
        ));
    };
    let name = target.name.as_str();
    if let Some(step) = run.missing.get(name) {
        return Err(Fail {
            skipped: Some(*step),
            ..Fail::at(
                target.span,
                format!("`{name}` was not made: step {step} failed"),
            )
        });
    }
    let wrong = |what: &str| {
        Fail::at(
            target.span,
            format!(
                "`{name}` is not {what}, which {} ({}) compares with",
                r.key, r.equation
            ),
        )
    };
    let published: Vec<f64> = r.values.iter().map(|v| v.value()).collect();
    let mut ours: Vec<(String, f64, f64)> = Vec::new();
    match r.subject {
        Subject::Constant => {
            let v = run
                .loaded
                .elab
                .env
                .get(name)
                .and_then(|v| v.as_constant())
                .ok_or_else(|| wrong("a constant parameter"))?;
            ours.push((
                format!("{name} [{}]", r.values[0].unit),
                v.to_f64(),
                published[0],
            ));
        }
        Subject::Function => {
            let f = run.function(name, target.span)?;
            let (num, den) = (f.num().descending(), f.den().descending());
            let half = published.len() / 2;
            if num.len() != half || den.len() != published.len() - half {
                return Err(Fail::at(
                    target.span,
                    format!(
                        "`{name}` has degrees {}/{}, {} prints degrees {}/{}",
                        num.len().saturating_sub(1),
                        den.len().saturating_sub(1),
                        r.equation,
                        half.saturating_sub(1),
                        published.len() - half - 1
                    ),
                ));
            }
            // Both sides normalized by their leading denominator coefficient.
            let scale = den[0].to_f64();
            let pscale = published[half];
            for (k, c) in num.iter().chain(den.iter()).enumerate() {
                if k == half {
                    continue;
                }
                let per = if published[half] == 1.0 {
                    String::new()
                } else {
                    format!("/{}", r.values[half].quantity)
                };
                ours.push((
                    format!("{name} {}{per}", r.values[k].quantity),
                    c.to_f64() / scale,
                    published[k] / pscale,
                ));
            }
        }
        Subject::PassivePart => {
            let f = run.function(name, target.span)?;
            let split = synthesis::split_passive(&f)?;
            let found = passive_parameters(&split);
            for (k, v) in r.values.iter().enumerate() {
                let value = found
                    .iter()
                    .find(|(l, _)| *l == v.quantity)
                    .map(|(_, x)| *x)
                    .ok_or_else(|| {
                        wrong(
                            "a function whose passive part is a damper plus one spring-damper term",
                        )
                    })?;
                ours.push((v.quantity.to_string(), value, published[k]));
            }
        }
        Subject::HankelSingularValues => {
            let Some(StepResult::Reduction(red)) = run.results.get(name) else {
                return Err(wrong("the result of a reduce step"));
            };
            for (k, v) in r.values.iter().enumerate() {
                if let Some(h) = red.hsv.get(k) {
                    ours.push((v.quantity.to_string(), *h, published[k]));
                }
            }
        }
        Subject::Ladder => {
            let Some(StepResult::Realization(real)) = run.results.get(name) else {
                return Err(wrong("the network of a realize step"));
            };
            let values = ladder_values(&real.network).ok_or_else(|| {
                wrong("a mechanical ladder of three dampers, one spring and one inerter")
            })?;
            for (k, v) in r.values.iter().enumerate() {
                ours.push((
                    format!("{} ({})", v.quantity, real.domain),
                    values[k],
                    published[k],
                ));
            }
        }
    }
    let rows: Vec<ComparisonRow> = ours
        .into_iter()
        .map(|(quantity, ours, report)| ComparisonRow {
            quantity,
            equation: r.equation,
            ours,
            report,
            relative_difference: (ours - report) / report.abs().max(f64::MIN_POSITIVE),
            remark: r.remark,
        })
        .collect();
    let worst = rows
        .iter()
        .map(|c| c.relative_difference.abs())
        .fold(0.0, f64::max);
    let mut text = format!(
        "`{name}` against {} of the report ({}; printed to {} digits):\n",
        r.equation, r.remark, r.digits
    );
    for c in &rows {
        text.push_str(&format!(
            "  {}: cauer {}, report {} ({:+.2} %)\n",
            c.quantity,
            format_f64(c.ours, 5),
            format_f64(c.report, 5),
            100.0 * c.relative_difference
        ));
    }
    let errata = r
        .errata
        .iter()
        .filter_map(|id| published::erratum(id).map(|t| (*id, t)))
        .collect();
    Ok(StepOut {
        summary: format!(
            "compared `{name}` with the report, {} ({} value{}, largest difference {:.2} %)",
            r.equation,
            rows.len(),
            if rows.len() == 1 { "" } else { "s" },
            100.0 * worst
        ),
        text,
        result: StepResult::Comparison(Box::new(Comparison {
            target: name.to_string(),
            reference: r.key,
            rows,
            errata,
        })),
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

/// The element values of a mechanical ladder of eq. 54 in the order `b11, b21, b12, k12, m21`:
/// the three dampers in order of size, the spring, the inerter.
fn ladder_values(network: &serde_json::Value) -> Option<[f64; 5]> {
    let elements = network.get("elements")?.as_array()?;
    let values = |kinds: &[&str]| -> Vec<f64> {
        let mut v: Vec<f64> = elements
            .iter()
            .filter(|e| e["kind"].as_str().is_some_and(|k| kinds.contains(&k)))
            .filter_map(|e| e["value"].as_f64())
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let dampers = values(&["damper", "rotary_damper"]);
    let springs = values(&["spring", "torsion_spring"]);
    let inerters = values(&["inerter", "rotary_inerter", "mass"]);
    if dampers.len() != 3 || springs.len() != 1 || inerters.len() != 1 {
        return None;
    }
    Some([dampers[0], dampers[1], dampers[2], springs[0], inerters[0]])
}
