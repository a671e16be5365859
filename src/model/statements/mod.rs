//! The statements of a `.bg` model's step section, one module each, and the one table of them.
//!
//! Each module holds everything about its statement: the static check (the names it refers to,
//! their kinds, what is on a port, dimensions, which forms and options apply), run by
//! [`crate::model::check`] on the syntax tree before any number is computed, and the run, which
//! the runner calls over the named results of the earlier steps. The [`STATEMENTS`] table
//! registers both; the checker, the runner, the language documentation's statement list (a test
//! compares them) and the editor's completion read it, so a statement cannot be checked one way
//! and run another.
//!
//! The guarantee the split serves: whatever the check accepts, the run fails only for reasons
//! that need the numbers (not positive real, not realizable in the form asked, a numerical
//! limit), each with its run-time code ([`RunCode`]).

pub(crate) mod compare;
pub(crate) mod derive;
pub(crate) mod expand;
pub(crate) mod fit;
mod options;
pub(crate) mod passivity;
pub(crate) mod plot;
pub(crate) mod realize;
pub(crate) mod reduce;
pub(crate) mod reduce_state;
pub(crate) mod simulate;
pub(crate) mod synthesize;

use crate::lang::ast::{Step, StepKind};
use crate::model::context::{Fail, Run, StepOut};
use serde::Serialize;

/// One statement of the step section.
#[derive(Serialize)]
pub struct Statement {
    /// The words that start it, as written (`reduce state of`).
    pub keyword: &'static str,
    /// Its syntax, with the user's parts in capitals and optional parts in brackets.
    pub syntax: &'static str,
    /// What it does, in one sentence.
    pub summary: &'static str,
    /// Whether its computation is exact (big rationals) or numerical (`f64`).
    pub arithmetic: Arithmetic,
    /// Runs the statement.
    #[serde(skip)]
    pub(crate) run: fn(&mut Run<'_>, &Step) -> Result<StepOut, Fail>,
}

/// The arithmetic a statement computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Arithmetic {
    /// Big rationals throughout: the result is exact.
    Exact,
    /// Floating point (`f64`).
    Numerical,
    /// Exact algebra followed by numerical work (a reduction rounds; its result is taken as the
    /// exact rationals its floats denote).
    Mixed,
}

/// Every statement, in the order the language documentation lists them.
pub static STATEMENTS: [Statement; 11] = [
    Statement {
        keyword: "derive",
        syntax: "derive tmatrix|state|causality of MODEL [form abcd|z|y|h|g]",
        summary: "the transmission matrix (or another two-port form) of a chain or two-port bond graph, the state equations of a bond graph, or its causal assignment",
        arithmetic: Arithmetic::Exact,
        run: derive::run,
    },
    Statement {
        keyword: "synthesize",
        syntax: "synthesize UNKNOWN in MODEL such that RESPONSE = EXPR",
        summary: "solves for the unknown element so that the model's response equals the desired one",
        arithmetic: Arithmetic::Exact,
        run: synthesize::run,
    },
    Statement {
        keyword: "check passivity",
        syntax: "check passivity FUNCTION",
        summary: "decides whether a function is positive real: a certificate, or the reason with its witness",
        arithmetic: Arithmetic::Exact,
        run: passivity::run,
    },
    Statement {
        keyword: "expand",
        syntax: "expand FUNCTION",
        summary: "partial fractions of a function and its split into a passive and an active part",
        arithmetic: Arithmetic::Exact,
        run: expand::run,
    },
    Statement {
        keyword: "reduce",
        syntax: "reduce FUNCTION to order N [method METHOD] [OPTION = VALUE ...] [as NAME]",
        summary: "a lower-order model of a function (balanced truncation or another method), with its error bound and passivity",
        arithmetic: Arithmetic::Mixed,
        run: reduce::run,
    },
    Statement {
        keyword: "reduce state of",
        syntax: "reduce state of GRAPH to order N [method METHOD] [OPTION = VALUE ...] [as NAME]",
        summary: "a lower-order model of a bond graph's port state equations (all its inputs, each with its power-conjugate output)",
        arithmetic: Arithmetic::Numerical,
        run: reduce_state::run,
    },
    Statement {
        keyword: "realize",
        syntax: "realize FUNCTION [form FORM] [domain DOMAIN] [OPTION = VALUE ...] [as NAME]",
        summary: "a network of springs, dampers and inerters (or their rotary or electrical counterparts) whose impedance is the function, verified by recomputing it",
        arithmetic: Arithmetic::Exact,
        run: realize::run,
    },
    Statement {
        keyword: "plot",
        syntax: "plot bode|nyquist|step|poles|bondgraph NAME... [from X] [to Y] [points N]",
        summary: "a figure of functions (Bode, Nyquist, step response, poles and zeros) or the drawing of a bond graph",
        arithmetic: Arithmetic::Numerical,
        run: plot::run,
    },
    Statement {
        keyword: "simulate",
        syntax: "simulate SCENARIO",
        summary: "a named simulation scenario of the submarine and its actuators",
        arithmetic: Arithmetic::Numerical,
        run: simulate::run,
    },
    Statement {
        keyword: "compare",
        syntax: "compare NAME with report.KEY",
        summary: "puts a result next to the values the design report prints",
        arithmetic: Arithmetic::Exact,
        run: compare::run,
    },
    Statement {
        keyword: "fit",
        syntax: "fit NAME from \"FILE\" [order N | tol E] [passive] [as RESULT]",
        summary: "a rational model fitted to measured frequency-response data, certified (or made) passive",
        arithmetic: Arithmetic::Numerical,
        run: fit::run,
    },
];

/// The table's entry of a step.
pub fn statement_of(kind: &StepKind) -> &'static Statement {
    let index = match kind {
        StepKind::Derive { .. } => 0,
        StepKind::Synthesize { .. } => 1,
        StepKind::CheckPassivity { .. } => 2,
        StepKind::Expand { .. } => 3,
        StepKind::Reduce { state: false, .. } => 4,
        StepKind::Reduce { state: true, .. } => 5,
        StepKind::Realize { .. } => 6,
        StepKind::Plot { .. } => 7,
        StepKind::Simulate { .. } => 8,
        StepKind::Compare { .. } => 9,
        StepKind::Fit { .. } => 10,
    };
    &STATEMENTS[index]
}
