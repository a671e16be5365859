//! The typed results of a run: one `StepResult` a step, the `StepRecord` around it and the
//! `RunReport` of the whole run. Every type is `Serialize`; the JSON of `cauer run --json` is
//! their serialization.

use crate::domain::Circuit;
use crate::model::derive;
use crate::model::load::DiagnosticReport;
use crate::poly::{FunctionData, Poly, RationalFunction};
use crate::realization::Realization;
use crate::synthesis::{self};
use serde::Serialize;
use std::collections::BTreeMap;

use crate::model::context::Rf;
pub use crate::model::statements::fit::FitResult;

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

/// The longest file name a run produces, in bytes: a longer one (a long result name) is
/// shortened by [`short_file_name`].
pub const MAX_FILE_NAME_BYTES: usize = 100;

/// `name` itself when it has at most [`MAX_FILE_NAME_BYTES`] bytes; otherwise its first bytes
/// (cut at a character boundary), a `-`, 16 hexadecimal digits of a stable hash of the whole
/// name's stem (64-bit FNV-1a, the same on every platform and run) and its extension, so that
/// two long names that share a beginning stay distinct, a name is the same in every run, and
/// the `.svg` and `.csv` of one figure share their stem.
///
/// ```
/// use cauer::model::short_file_name;
/// assert_eq!(short_file_name("bode_Z.svg"), "bode_Z.svg");
/// let long = format!("bode_{}.svg", "x".repeat(300));
/// let short = short_file_name(&long);
/// assert!(short.len() <= 100 && short.ends_with(".svg"));
/// assert_eq!(short, short_file_name(&long));
/// ```
pub fn short_file_name(name: &str) -> String {
    if name.len() <= MAX_FILE_NAME_BYTES {
        return name.to_string();
    }
    let ext = match name.rfind('.') {
        Some(i) if name.len() - i <= 8 => &name[i..],
        _ => "",
    };
    // The hash of the stem, so that the files of one figure (`.svg`, `.csv`, `.png`) keep one
    // stem.
    let hash = name[..name.len() - ext.len()]
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        });
    let room = MAX_FILE_NAME_BYTES - ext.len() - 17;
    let mut cut = room.min(name.len() - ext.len());
    while !name.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}-{hash:016x}{ext}", &name[..cut])
}

impl OutputFile {
    /// A text file (a name longer than [`MAX_FILE_NAME_BYTES`] is shortened with
    /// [`short_file_name`]).
    pub fn text(name: String, contents: String) -> Self {
        OutputFile {
            name: short_file_name(&name),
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
    /// `1`, or `-1` when the written response is the entry negated (a `flow_out` signal).
    pub sign: i32,
    pub termination: String,
    /// When the unknown is not positive real but the negated response would make it so: the
    /// sentence that says so, with the line to write.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sign_hint: Option<String>,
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
    /// The error of every entry (output `i` to input `j`), absolute and relative to the
    /// entry's own peak (`reduction::entries`); `None` when the work limit
    /// `MAX_ENTRY_ERROR_WORK` skipped it or the model has kept unstable states.
    pub entry_errors: Option<Vec<crate::reduction::entries::EntryError>>,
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
    /// The impedance the network was made from and verified against, exactly: the target, or
    /// `1/Y` when the target is an admittance `Y`.
    #[serde(skip)]
    pub impedance: Rf,
}

/// The result of `realize two_port`: a doubly terminated ladder.
#[derive(Clone, Debug, Serialize)]
pub struct TwoPortResult {
    /// The transfer function realized.
    pub target: String,
    /// The ladder's name.
    pub result: String,
    /// The prototype the transfer was made from (`elliptic of order 5`), when the parameter is
    /// a constant times a prototype call.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prototype: Option<String>,
    /// The ladder document (parts, transfer, zeros, verification, roundings), as
    /// `cauer realize --two-port --json`.
    #[serde(flatten)]
    pub ladder: crate::emit::ladder::LadderDocument,
    /// The realization, for Rust users.
    #[serde(skip)]
    pub realization: crate::realization::darlington::TwoPortRealization,
    /// The domain it is read in.
    #[serde(skip)]
    pub reading: crate::domain::Domain,
}

impl TwoPortResult {
    /// The text report of the ladder, as `cauer realize --two-port` prints it.
    pub fn text(&self) -> String {
        crate::emit::ladder::text(&self.realization, &self.reading)
    }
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
    /// `realize two_port`.
    TwoPort(Box<TwoPortResult>),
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
    /// Every parameter that is a function of `s` alone (with the model's limits applied), as
    /// `realize`, `plot` and the other steps read it.
    pub parameters: std::collections::BTreeMap<String, FunctionData>,
    /// The same, exactly, for Rust users.
    #[serde(skip)]
    pub parameter_functions: std::collections::BTreeMap<String, Rf>,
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

    /// Every doubly terminated ladder (`realize ... two_port`), in order.
    pub fn ladders(&self) -> impl Iterator<Item = &TwoPortResult> {
        self.steps.iter().filter_map(|s| match s.result() {
            Some(StepResult::TwoPort(r)) => Some(r.as_ref()),
            _ => None,
        })
    }

    /// The exact function named `name`: a parameter that is a function of `s`, or the result of
    /// a `synthesize`, `reduce`, `fit` or `realize` step (a realized network's impedance).
    pub fn function(&self, name: &str) -> Option<Rf> {
        if let Some(f) = self.parameter_functions.get(name) {
            return Some(f.clone());
        }
        self.steps.iter().find_map(|s| match s.result() {
            Some(StepResult::Synthesis(r)) if r.unknown == name => Some(r.exact.clone()),
            Some(StepResult::Fit(r)) if r.result == name => r.exact.clone(),
            Some(StepResult::StateReduction(r)) if r.result == name => r.exact.clone(),
            // A realized network's impedance is its target's (verified by the step).
            Some(StepResult::Realization(r)) if r.result == name => Some(r.impedance.clone()),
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
