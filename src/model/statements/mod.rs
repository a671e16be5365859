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
pub(crate) mod realize_two_port;
pub(crate) mod reduce;
pub(crate) mod reduce_state;
pub(crate) mod simulate;
pub(crate) mod synthesize;

pub use synthesize::{describe_response, ResponseText};

use crate::lang::ast::{Step, StepKind};
use crate::lang::check::Checker;
use crate::model::context::{Fail, Run, StepOut};
use serde::Serialize;

/// One statement of the step section.
#[derive(Serialize)]
pub struct Statement {
    /// The words that make it, in order, as written (`reduce state of`; `realize two_port`,
    /// whose function stands between its two words).
    pub keyword: &'static str,
    /// Its syntax, with the user's parts in capitals and optional parts in brackets.
    pub syntax: &'static str,
    /// What it does, in one sentence.
    pub summary: &'static str,
    /// Whether its computation is exact (big rationals) or numerical (`f64`).
    pub arithmetic: Arithmetic,
    /// The code of its run-time failures (see [`RUN_CODES`]).
    pub run_code: &'static str,
    /// Checks the statement on the syntax tree, given the names the earlier steps make.
    #[serde(skip)]
    pub(crate) check: for<'m> fn(&mut Checker<'m>, &'m Step, &[&'m str]),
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

/// A run-time failure code: one per cause, each the failure of a step that `check` accepted
/// and that needed the numbers to fail.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct RunCode {
    /// The code, `R001`.
    pub code: &'static str,
    /// The cause, in a few words.
    pub cause: &'static str,
}

/// The run-time codes. A statement's own failures carry its [`Statement::run_code`]; a cost
/// limit anywhere is `R020`; `R099` marks a failure the checker should have reported (a defect of
/// cauer: the property test over mutated models asserts it never happens).
pub static RUN_CODES: [RunCode; 18] = [
    RunCode { code: "R001", cause: "the derivation failed (causality, not a two-port, symbolic values)" },
    RunCode { code: "R002", cause: "the synthesis has no solution (the unknown is not determined by the response)" },
    RunCode { code: "R003", cause: "the positive-real test could not be made" },
    RunCode { code: "R004", cause: "the partial-fraction expansion failed" },
    RunCode { code: "R005", cause: "the reduction failed (unstable, order too high, numerical)" },
    RunCode { code: "R006", cause: "the reduction of the state equations failed" },
    RunCode { code: "R007", cause: "the function is not realizable in the form asked (not positive real, not LC/RC/RL, a negative element)" },
    RunCode { code: "R008", cause: "the figure could not be made" },
    RunCode { code: "R009", cause: "the simulation failed" },
    RunCode { code: "R010", cause: "the comparison with the report could not be made" },
    RunCode { code: "R011", cause: "the data could not be read or fitted" },
    RunCode { code: "R012", cause: "the transfer function has no doubly terminated ladder (not proper, a zero that cannot be placed, a negative element)" },
    RunCode { code: "R013", cause: "the gain of the transfer function is above what the terminations allow" },
    RunCode { code: "R014", cause: "a transmission zero is off the imaginary axis (or irrational)" },
    RunCode { code: "R015", cause: "the denominator of the transfer function is not strictly Hurwitz" },
    RunCode { code: "R016", cause: "the terminations do not suit the transfer function (an even-order Chebyshev or elliptic response between equal terminations)" },
    RunCode { code: "R020", cause: "a cost limit of `cauer::limits` was reached" },
    RunCode { code: "R099", cause: "a failure `cauer check` should have reported (a defect of cauer)" },
];

/// Every statement, in the order the language documentation lists them.
pub static STATEMENTS: [Statement; 12] = [
    Statement {
        keyword: "derive",
        syntax: "derive tmatrix|state|causality of MODEL [form abcd|z|y|h|g]",
        summary: "the transmission matrix (or another two-port form) of a chain or two-port bond graph, the state equations of a bond graph, or its causal assignment",
        arithmetic: Arithmetic::Exact,
        run_code: "R001",
        check: derive::check,
        run: derive::run,
    },
    Statement {
        keyword: "synthesize",
        syntax: "synthesize UNKNOWN in MODEL such that RESPONSE = EXPR",
        summary: "solves for the unknown element so that the model's response equals the desired one",
        arithmetic: Arithmetic::Exact,
        run_code: "R002",
        check: synthesize::check,
        run: synthesize::run,
    },
    Statement {
        keyword: "check passivity",
        syntax: "check passivity FUNCTION",
        summary: "decides whether a function is positive real: a certificate, or the reason with its witness",
        arithmetic: Arithmetic::Exact,
        run_code: "R003",
        check: passivity::check,
        run: passivity::run,
    },
    Statement {
        keyword: "expand",
        syntax: "expand FUNCTION",
        summary: "partial fractions of a function and its split into a passive and an active part",
        arithmetic: Arithmetic::Exact,
        run_code: "R004",
        check: expand::check,
        run: expand::run,
    },
    Statement {
        keyword: "reduce",
        syntax: "reduce FUNCTION to order N [method METHOD] [OPTION = VALUE ...] [as NAME]",
        summary: "a lower-order model of a function (balanced truncation or another method), with its error bound and passivity",
        arithmetic: Arithmetic::Mixed,
        run_code: "R005",
        check: reduce::check,
        run: reduce::run,
    },
    Statement {
        keyword: "reduce state of",
        syntax: "reduce state of GRAPH to order N [method METHOD] [OPTION = VALUE ...] [as NAME]",
        summary: "a lower-order model of a bond graph's port state equations (all its inputs, each with its power-conjugate output)",
        arithmetic: Arithmetic::Numerical,
        run_code: "R006",
        check: reduce_state::check,
        run: reduce_state::run,
    },
    Statement {
        keyword: "realize",
        syntax: "realize FUNCTION [form FORM] [domain DOMAIN] [OPTION = VALUE ...] [as NAME]",
        summary: "a network of springs, dampers and inerters (or their rotary or electrical counterparts) whose impedance is the function, verified by recomputing it",
        arithmetic: Arithmetic::Exact,
        run_code: "R007",
        check: realize::check,
        run: realize::run,
    },
    Statement {
        keyword: "realize two_port",
        syntax: "realize FUNCTION two_port source = R1 load = R2 [domain DOMAIN] [OPTION = VALUE ...] [as NAME]",
        summary: "a doubly terminated LC ladder between a source resistance and a load (or a mechanical isolator between two dampers) whose transfer V2/Es is the function, verified by recomputing it",
        arithmetic: Arithmetic::Exact,
        run_code: "R012",
        check: realize_two_port::check,
        run: realize_two_port::run,
    },
    Statement {
        keyword: "plot",
        syntax: "plot bode|nyquist|step|poles|bondgraph NAME... [from X] [to Y] [points N]",
        summary: "a figure of functions (Bode, Nyquist, step response, poles and zeros) or the drawing of a bond graph",
        arithmetic: Arithmetic::Numerical,
        run_code: "R008",
        check: plot::check,
        run: plot::run,
    },
    Statement {
        keyword: "simulate",
        syntax: "simulate SCENARIO",
        summary: "a named simulation scenario of the submarine and its actuators",
        arithmetic: Arithmetic::Numerical,
        run_code: "R009",
        check: simulate::check,
        run: simulate::run,
    },
    Statement {
        keyword: "compare",
        syntax: "compare NAME with report.KEY",
        summary: "puts a result next to the values the design report prints",
        arithmetic: Arithmetic::Exact,
        run_code: "R010",
        check: compare::check,
        run: compare::run,
    },
    Statement {
        keyword: "fit",
        syntax: "fit NAME from \"FILE\" [order N | tol E] [passive] [as RESULT]",
        summary: "a rational model fitted to measured frequency-response data, certified (or made) passive",
        arithmetic: Arithmetic::Numerical,
        run_code: "R011",
        check: fit::check,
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
        StepKind::RealizeTwoPort { .. } => 7,
        StepKind::Plot { .. } => 8,
        StepKind::Simulate { .. } => 9,
        StepKind::Compare { .. } => 10,
        StepKind::Fit { .. } => 11,
    };
    &STATEMENTS[index]
}

/// Checks every step of `model` after its declarations, in order: each step sees the results of
/// the steps before it. Returns the diagnostics of the declarations and the steps in source
/// order.
pub fn check_model(model: &crate::lang::ast::Model) -> Vec<crate::lang::Diagnostic> {
    let mut checker = Checker::new(model);
    checker.declarations();
    let mut results: Vec<&str> = Vec::new();
    for step in &model.steps {
        (statement_of(&step.kind).check)(&mut checker, step, &results);
        if let Some(r) = step.kind.result() {
            results.push(r.name.as_str());
        }
    }
    checker.finish()
}

/// The checks of steps that need the elaborated model rather than the syntax tree alone (today:
/// state equations of a graph in derivative causality, [`derive::check_state_causality`]).
pub(crate) fn check_elaborated(
    model: &crate::lang::ast::Model,
    elab: &[crate::bondgraph::elaborate::ElabDiagnostic],
    source: &str,
) -> Vec<crate::lang::Diagnostic> {
    model
        .steps
        .iter()
        .filter_map(|step| derive::check_state_causality(model, step, elab, source))
        .collect()
}

/// Parses and checks `src`, declarations and steps: the parse diagnostics followed by the check
/// diagnostics, in source order. The model is `None` only when the text is not a cauer file.
///
/// A step naming a chain that does not exist is located, with a hint:
///
/// ```
/// let source = "cauer 1\nchain c {\n  series 2*s\n}\nderive tmatrix of chian\n";
/// let parsed = cauer::model::analyze(source);
/// assert!(parsed.model.is_some());
/// let [d] = parsed.diagnostics.as_slice() else { panic!("one diagnostic") };
/// assert_eq!(d.code(), "E022");
/// assert_eq!(d.line_col(source), (5, 19));
/// assert!(d.render("model.bg", source).contains("model.bg:5:19"));
/// ```
pub fn analyze(src: &str) -> crate::lang::Parsed {
    let mut parsed = crate::lang::parse(src);
    if let Some(model) = &parsed.model {
        parsed.diagnostics.extend(check_model(model));
        parsed
            .diagnostics
            .sort_by_key(|d| (d.span.start, d.span.end));
    }
    parsed
}

/// Whether the words of `keyword` are those of `text` in order, the first at its start, with
/// at most one word of the user's between them (`realize FUNCTION two_port`).
#[cfg(test)]
fn keyword_fits(keyword: &str, text: &str) -> bool {
    let text: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == '`')
        .filter(|w| !w.is_empty())
        .collect();
    let mut at = 0;
    for (i, word) in keyword.split(' ').enumerate() {
        let window = if i == 0 { 1 } else { 2 };
        match text.iter().skip(at).take(window).position(|w| *w == word) {
            Some(k) => at += k + 1,
            None => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_fit_their_statements() {
        assert!(keyword_fits(
            "realize two_port",
            "realize H two_port source = 1"
        ));
        assert!(!keyword_fits("realize two_port", "realize H form ladder"));
        assert!(keyword_fits(
            "reduce state of",
            "reduce state of g to order 2"
        ));
        assert!(!keyword_fits("reduce state of", "reduce Z to order 2"));
        assert!(keyword_fits("realize", "`realize NAME [form F]`"));
    }

    fn codes(src: &str) -> Vec<&'static str> {
        analyze(src).diagnostics.iter().map(|d| d.code()).collect()
    }

    #[test]
    fn steps_see_only_earlier_results() {
        let src = "cauer 1\nchain c domain rotational { shunt unknown Y ; series 1 }\n\
                   expand Y\nsynthesize Y in c such that flow(port2)/effort(port2) = 1\n\
                   reduce Y to order 1 as Yr\nplot bode Y Yr\n";
        assert_eq!(codes(src), ["E022"]);
    }

    /// The statement table of `docs/language.md` (the rows of its "Steps" section) and
    /// [`STATEMENTS`] list the same statements: each documented row starts with a statement's
    /// keyword, and each statement has a row.
    #[test]
    fn the_language_doc_lists_the_statements_of_the_table() {
        let doc = include_str!("../../../docs/language.md");
        let start = doc.find("### Steps").expect("a Steps section");
        let section = &doc[start..];
        let end = section[4..].find("\n### ").map_or(section.len(), |k| k + 4);
        let rows: Vec<&str> = section[..end]
            .lines()
            .filter(|l| l.starts_with("| `"))
            .map(|l| l.trim_start_matches("| `"))
            .collect();
        assert!(rows.len() >= STATEMENTS.len(), "{rows:?}");
        // The longest keyword whose words start the row, in order, is its statement (`reduce
        // state of` before `reduce`, `realize two_port` before `realize`).
        let statement_of_row = |row: &str| {
            STATEMENTS
                .iter()
                .filter(|s| keyword_fits(s.keyword, row))
                .max_by_key(|s| s.keyword.len())
                .map(|s| s.keyword)
        };
        for row in &rows {
            assert!(
                statement_of_row(row).is_some(),
                "docs/language.md documents a statement the table does not have: {row}"
            );
        }
        for s in &STATEMENTS {
            assert!(
                rows.iter().any(|r| statement_of_row(r) == Some(s.keyword)),
                "docs/language.md has no row for `{}` ({})",
                s.keyword,
                s.syntax
            );
        }
    }

    #[test]
    fn state_equations_of_a_graph_in_derivative_causality_are_refused_by_check() {
        // Two inertias on one 1-junction: one of them is in derivative causality.
        let graph =
            "cauer 1\nbondgraph g domain rotational {\n  Se T\n  1 w\n  I a = 1\n  I b = 2\n  \
                     bond T -> w ; bond w -> a ; bond w -> b\n}\n";
        let report = crate::model::check("g.bg", &format!("{graph}derive state of g\n"));
        let errors: Vec<_> = report
            .diagnostics
            .iter()
            .filter(|d| d.severity == "error")
            .collect();
        assert_eq!(errors.len(), 1, "{:#?}", report.diagnostics);
        assert_eq!(errors[0].code, "E030");
        assert_eq!(errors[0].line, 9);
        assert!(errors[0].message.contains("derivative causality"));
        // Its causality may still be derived and drawn.
        let report = crate::model::check("g.bg", &format!("{graph}derive causality of g\n"));
        assert_eq!(report.errors, 0, "{:#?}", report.diagnostics);
    }

    #[test]
    fn the_table_covers_every_statement_once() {
        let keywords: Vec<&str> = STATEMENTS.iter().map(|s| s.keyword).collect();
        let mut unique = keywords.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), keywords.len(), "{keywords:?}");
        // Each entry's syntax has its keyword's words, in order, from its first word.
        for s in &STATEMENTS {
            assert!(keyword_fits(s.keyword, s.syntax), "{}", s.syntax);
        }
    }

    #[test]
    fn a_wrong_unit_points_at_the_declaration_that_set_it() {
        let src = "cauer 1\nparam c = 2 N/m\nbondgraph g domain translational {\n  Se F\n  \
                   1 j\n  R damper = c\n  bond F -> j ; bond j -> damper\n}\n";
        let report = crate::model::check("u.bg", src);
        let errors: Vec<_> = report.diagnostics.iter().filter(|d| d.is_error()).collect();
        assert_eq!(errors.len(), 1, "{:#?}", report.diagnostics);
        assert_eq!(errors[0].code, "E051");
        assert_eq!(errors[0].line, 6);
        let label = &errors[0].labels[0];
        assert_eq!((label.line, label.column), (2, 7));
        assert_eq!(label.text, "`c` is declared here in N/m");
        assert!(
            errors[0]
                .rendered
                .contains(" ::: u.bg:2:7\n  |\n2 | param c = 2 N/m\n  |       - `c` is declared here in N/m\n"),
            "{}",
            errors[0].rendered
        );
    }
}
