//! The steps of a model: the statements asking for work, which `cauer run` executes in order.

use super::*;

// Steps
// ---------------------------------------------------------------------------------------------

/// A statement asking for work, which `cauer run` executes in order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    /// What to do.
    pub kind: StepKind,
    /// The span of the statement.
    pub span: Span,
}

/// What a derivation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Derivation {
    /// `tmatrix`: the two-port matrix (ABCD by default, in any [`crate::twoport::Form`]).
    TransmissionMatrix,
    /// `state`: the state-space model (A, B, C, D) in the energy variables.
    StateSpace,
    /// `causality`: the causal strokes from sequential causality assignment.
    Causality,
}

pub use crate::methods::{RealizationMethod, ReductionMethod};

/// A kind of plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlotKind {
    /// `bode`: magnitude and phase against frequency.
    Bode,
    /// `nyquist`: the frequency response in the complex plane.
    Nyquist,
    /// `step`: the step response.
    Step,
    /// `poles`: poles and zeros in the s-plane.
    PoleZero,
    /// `bondgraph`: a drawing of a bond graph with its causal strokes.
    BondGraph,
}

impl PlotKind {
    /// The word of the statement (`bode`).
    pub fn word(self) -> &'static str {
        match self {
            PlotKind::Bode => "bode",
            PlotKind::Nyquist => "nyquist",
            PlotKind::Step => "step",
            PlotKind::PoleZero => "poles",
            PlotKind::BondGraph => "bondgraph",
        }
    }
}

/// An option of a plot, `from 1e-2`, with its number kept as source text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlotClause {
    /// The option's word (`from`, `to`, `points`), looked up in
    /// [`crate::lang::builtins::PLOT_OPTIONS`].
    pub word: Ident,
    /// The number as written.
    pub value: String,
    /// Where the number is.
    pub value_span: Span,
}

/// The statements that ask for work.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepKind {
    /// `derive tmatrix|state|causality of NAME [form abcd|z|y|h|g]`.
    Derive {
        /// What to derive.
        derivation: Derivation,
        /// The bond graph or chain.
        target: Ident,
        /// The two-port form asked for, for `tmatrix` (the crate's one form type, with its
        /// conventions: Z, Y, H, G with both flows entering, ABCD with the port-2 flow leaving).
        form: Option<crate::twoport::Form>,
    },
    /// `synthesize UNKNOWN in MODEL such that LHS = RHS`: solve for the unknown element so that
    /// the response `lhs` of the model equals `rhs`.
    Synthesize {
        /// The unknown element or section to solve for.
        unknown: Ident,
        /// The bond graph or chain holding it.
        model: Ident,
        /// The response, such as `flow(ws)/effort(Td)`.
        lhs: Expr,
        /// The desired response, such as `natural * bandreject(tau1 = 0.1, ...)`.
        rhs: Expr,
    },
    /// `check passivity NAME`: a positive-real certificate or a counterexample.
    CheckPassivity {
        /// The impedance to test.
        target: Ident,
    },
    /// `expand NAME`: partial fractions.
    Expand {
        /// The function to expand.
        target: Ident,
    },
    /// `reduce [state of] NAME to order N [method M] [NAME = EXPR ...] [as RESULT]`.
    Reduce {
        /// `state of` was written: `target` is a bond graph whose state equations (all its
        /// inputs, each with its power-conjugate output) are reduced, rather than a function.
        state: bool,
        /// The function (or, with `state`, the bond graph) to reduce.
        target: Ident,
        /// The order asked for.
        order: u32,
        /// The method, balanced truncation when not written.
        method: Option<ReductionMethod>,
        /// Further named options, such as `stable_part = 1`
        /// ([`crate::lang::builtins::REDUCE_OPTIONS`]).
        options: Vec<Argument>,
        /// The name given to the reduced function.
        result: Option<Ident>,
    },
    /// `realize NAME [form F] [domain D] [NAME = EXPR ...] [as RESULT]`.
    Realize {
        /// The function to realize.
        target: Ident,
        /// The network form.
        form: Option<RealizationMethod>,
        /// The domain of the network's elements.
        domain: Option<DomainRef>,
        /// Further named options, such as the motor constant `kt = 100`.
        options: Vec<Argument>,
        /// The name given to the network.
        result: Option<Ident>,
    },
    /// `realize NAME two_port source = R1 load = R2 [domain D] [as RESULT]`: a transfer
    /// function `V2/Es` realized as a doubly terminated LC ladder
    /// ([`crate::realization::darlington`]).
    RealizeTwoPort {
        /// The transfer function to realize.
        target: Ident,
        /// The domain of the ladder's elements (electrical, or mechanical by the mobility
        /// analogy).
        domain: Option<DomainRef>,
        /// The named options: `source`, `load` and the others of
        /// [`crate::lang::builtins::TWO_PORT_OPTIONS`].
        options: Vec<Argument>,
        /// The name given to the ladder.
        result: Option<Ident>,
    },
    /// `plot bode|nyquist|step|poles|bondgraph NAME... [from X] [to Y] [points N]`.
    Plot {
        /// The kind of plot.
        kind: PlotKind,
        /// The functions on the plot (the bond graph for `bondgraph`).
        targets: Vec<Ident>,
        /// The options, in source order.
        options: Vec<PlotClause>,
    },
    /// `simulate SCENARIO`: a named simulation scenario (`full-sweep`).
    Simulate {
        /// The scenario's name as written.
        scenario: Ident,
    },
    /// `compare NAME with report.KEY`: compares a result with the published values of the
    /// design report under `KEY` (see [`crate::published`]).
    Compare {
        /// The result (or parameter) to compare.
        target: Ident,
        /// The reference as written, `report.eq44`.
        reference: Path,
    },
    /// `fit NAME from "FILE" [order N | tol E] [passive] [as RESULT]`: a rational model fitted
    /// to the measured frequency response in `FILE` by vector fitting.
    Fit {
        /// The data set's name; the fitted function's too unless `as RESULT` is written.
        name: Ident,
        /// The data file as written between the quotes (a path relative to the model file).
        file: DataFile,
        /// The options in source order (the checker reports a repeated or conflicting one).
        options: Vec<FitOption>,
        /// The name given to the fitted function.
        result: Option<Ident>,
    },
}

/// The data file of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DataFile {
    /// The path without its quotes.
    pub path: String,
    /// The span of the string, quotes included.
    pub span: Span,
}

/// An option of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FitOption {
    /// Which option.
    pub kind: FitOptionKind,
    /// The span of the option, keyword and value.
    pub span: Span,
}

/// The options of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FitOptionKind {
    /// `order N`: exactly `N` poles.
    Order(u32),
    /// `tol E`: the lowest order whose relative rms error is at most `E`; the literal as written
    /// (the checker validates it, the runner reads it).
    Tolerance(String),
    /// `passive`: enforce passivity when the fitted model is not passive.
    Passive,
}

impl FitOptionKind {
    /// The option's keyword.
    pub fn keyword(&self) -> &'static str {
        match self {
            FitOptionKind::Order(_) => "order",
            FitOptionKind::Tolerance(_) => "tol",
            FitOptionKind::Passive => "passive",
        }
    }
}

impl StepKind {
    /// The keyword of the statement (`derive`, `check passivity`, ...), for messages.
    pub fn keyword(&self) -> &'static str {
        match self {
            StepKind::Derive { .. } => "derive",
            StepKind::Synthesize { .. } => "synthesize",
            StepKind::CheckPassivity { .. } => "check passivity",
            StepKind::Expand { .. } => "expand",
            StepKind::Reduce { .. } => "reduce",
            StepKind::Realize { .. } => "realize",
            StepKind::RealizeTwoPort { .. } => "realize two_port",
            StepKind::Plot { .. } => "plot",
            StepKind::Simulate { .. } => "simulate",
            StepKind::Compare { .. } => "compare",
            StepKind::Fit { .. } => "fit",
        }
    }

    /// The name the step gives to its result, if any (`as Zred`, or the unknown a synthesis
    /// solves for). The result of `reduce state of GRAPH ... as NAME` is a function of `s`
    /// when the graph has one input; the checker refuses a multi-input one as a function.
    pub fn result(&self) -> Option<&Ident> {
        match self {
            StepKind::Synthesize { unknown, .. } => Some(unknown),
            StepKind::Reduce { result, .. }
            | StepKind::Realize { result, .. }
            | StepKind::RealizeTwoPort { result, .. } => result.as_ref(),
            StepKind::Fit { name, result, .. } => Some(result.as_ref().unwrap_or(name)),
            _ => None,
        }
    }
}
