//! The state of a run that every statement's run sees: the loaded model, the named results so
//! far, the units of named functions, the files made; and `Fail`, why a step failed.

use crate::figures::Curve;
use crate::lang::ast::{Span, Step};
use crate::model::data::DataSource;
use crate::model::figures;
use crate::model::load::Loaded;
use crate::number::Rational;
use crate::poly::{Poly, RationalFunction};
use crate::symbolic::SymRational;
use std::collections::BTreeMap;

use crate::model::results::*;

/// An exact rational function of `s`.
pub(crate) type Rf = RationalFunction<Rational>;

/// Why a step failed, inside the runner.
#[derive(Debug)]
pub(crate) struct Fail {
    pub(crate) span: Option<Span>,
    pub(crate) message: String,
    pub(crate) checkable: bool,
    /// The run-time code when the cause decides it (`R020`, a cost limit); otherwise the
    /// statement's own code.
    pub(crate) code: Option<&'static str>,
    /// A step this one depends on failed: (reason, step).
    pub(crate) skipped: Option<usize>,
}

impl Fail {
    /// The failure with a sentence added to its message (a hint from an earlier step).
    pub(crate) fn with_note(mut self, note: &str) -> Fail {
        self.message.push_str(&format!("; hint: {note}"));
        self
    }

    /// The table sent a step to the run of another statement: a defect of cauer, reported
    /// as a failure rather than a panic.
    pub(crate) fn wrong_statement(step: &Step) -> Fail {
        Fail::at(
            step.span,
            format!(
                "internal error: the statement table sent `{}` to another statement's run",
                step.kind.keyword()
            ),
        )
    }

    /// A failure located at `span`.
    pub(crate) fn at(span: Span, message: impl Into<String>) -> Fail {
        Fail {
            span: Some(span),
            message: message.into(),
            checkable: false,
            code: None,
            skipped: None,
        }
    }

    /// A failure that the checker should have reported (an unknown name or option).
    pub(crate) fn checkable(span: Span, message: impl Into<String>) -> Fail {
        Fail {
            checkable: true,
            ..Fail::at(span, message)
        }
    }
}

impl<E: std::error::Error + 'static> From<E> for Fail {
    fn from(e: E) -> Fail {
        // A cost limit, here or anywhere down the chain of causes, is `R020`.
        let mut limit = (&e as &dyn std::any::Any)
            .downcast_ref::<crate::limits::LimitExceeded>()
            .is_some();
        let mut message = e.to_string();
        let mut source = e.source();
        while let Some(s) = source {
            limit |= s.downcast_ref::<crate::limits::LimitExceeded>().is_some();
            message.push_str(&format!(": {s}"));
            source = s.source();
        }
        Fail {
            span: None,
            message,
            checkable: false,
            code: limit.then_some("R020"),
            skipped: None,
        }
    }
}

/// What one step produced, inside the runner.
pub(crate) struct StepOut {
    pub(crate) summary: String,
    pub(crate) text: String,
    pub(crate) result: StepResult,
}

/// The state of a run.
pub(crate) struct Run<'a> {
    pub(crate) loaded: &'a Loaded,
    pub(crate) options: &'a RunOptions,
    /// Where `fit` steps get their data files.
    pub(crate) data: &'a dyn DataSource,
    /// Named exact functions: synthesized unknowns, reduced models, natural responses.
    pub(crate) functions: BTreeMap<String, Rf>,
    /// Named functions that came from floating-point computation (reduced models).
    pub(crate) from_float: BTreeMap<String, bool>,
    /// Names a failed step would have bound, with that step's index.
    pub(crate) missing: BTreeMap<String, usize>,
    /// Named results of earlier steps, for `compare`.
    pub(crate) results: BTreeMap<String, StepResult>,
    /// The desired response of the last synthesis, for the sea-state figure.
    pub(crate) desired: Option<Rf>,
    /// The unit of each named function (`N*m*s/rad`), for the axes of its figures: from the
    /// checker's dimension of a parameter, the domain of a synthesized unknown or response, the
    /// function a reduction came from, or the domain a function is realized in.
    pub(crate) units: BTreeMap<String, String>,
    pub(crate) files: Vec<OutputFile>,
    /// What a later failure of a named function should add: the sign hint of a synthesis whose
    /// unknown is not positive real but would be with the response negated.
    pub(crate) hints: BTreeMap<String, String>,
}

impl<'a> Run<'a> {
    /// The unit of a named function's values; `1` when it is not known (a dimensionless ratio,
    /// or a parameter written as pure numbers).
    pub(crate) fn unit(&self, name: &str) -> String {
        if let Some(u) = self.units.get(name) {
            return u.clone();
        }
        self.entry_unit(name).unwrap_or_else(|| "1".into())
    }

    /// The domain in whose admittance unit a named function is (a chain's `shunt unknown Y`, a
    /// `y11 of ladder`, a parameter in S or m/(N*s)), when it is one: such a function is the
    /// admittance of the element, whose network `realize` makes from the impedance `1/Y`.
    pub(crate) fn admittance_domain(&self, name: &str) -> Option<crate::lang::ast::Domain> {
        use crate::lang::ast::Domain;
        use crate::lang::units::Quantity;
        let u = self.unit(name);
        [
            Domain::Translational,
            Domain::Rotational,
            Domain::Electrical,
        ]
        .into_iter()
        .find(|&d| Quantity::Admittance.unit_name(d) == u)
    }

    /// The unit of an entry of a chain or bond graph that names its domain (`z11 of ladder` of a
    /// translational chain is in N s/m): impedance, admittance or dimensionless by the entry.
    fn entry_unit(&self, name: &str) -> Option<String> {
        use crate::lang::units::Quantity;
        use crate::twoport::Form;
        let (entry, of) = name.split_once(" of ")?;
        let domain = self.model_domain(of)?;
        let (form, i, j) = Form::entry(entry)?;
        let quantity = match (form, i, j) {
            (Form::Z, _, _) | (Form::Abcd, 0, 1) | (Form::H, 0, 0) | (Form::G, 1, 1) => {
                Quantity::Impedance
            }
            (Form::Y, _, _) | (Form::Abcd, 1, 0) | (Form::H, 1, 1) | (Form::G, 0, 0) => {
                Quantity::Admittance
            }
            _ => return Some("1".into()),
        };
        Some(quantity.unit_name(domain).to_string())
    }

    /// An entry of a chain or two-port bond graph (`z11 of ladder`) as an exact function of
    /// `s`, with the model's limits applied.
    fn entry_function(&self, entry: &str, of: &str, span: Span) -> Result<Rf, Fail> {
        use crate::model::derive::{tmatrix, Target};
        let Some((form, i, j)) = crate::twoport::Form::entry(entry) else {
            return Err(Fail::checkable(
                span,
                format!("`{entry}` is not an entry of a two-port form"),
            ));
        };
        let m = &self.loaded.model;
        let target = if m.chain(of).is_some() {
            Target::Chain(of.to_string())
        } else {
            Target::Graph(of.to_string())
        };
        let r =
            tmatrix(m, &self.loaded.elab, Some(target), false, form, &[]).map_err(|e| Fail {
                span: Some(span),
                ..Fail::from(e)
            })?;
        let v = &r.matrix.m[2 * i + j];
        univariate(v).map_err(|why| {
            Fail::at(
                span,
                format!("`{entry} of {of}` is not a function of s alone: {why}"),
            )
        })
    }

    /// A curve of a named function with its unit.
    pub(crate) fn curve(&self, label: &str, name: &str, f: &Rf) -> Curve {
        Curve::new(label, f.clone(), &self.unit(name))
    }

    /// The domain of a chain or bond graph, when it names one.
    pub(crate) fn model_domain(&self, model: &str) -> Option<crate::lang::ast::Domain> {
        let m = &self.loaded.model;
        m.chain(model)
            .and_then(|c| c.domain)
            .or_else(|| m.bond_graph(model).and_then(|g| g.domain))
            .map(|d| d.domain)
    }

    /// The value of a named exact function, or of a parameter that is a function of `s` (with
    /// the model's limits, such as `K -> inf`, applied).
    pub(crate) fn function(&self, name: &str, span: Span) -> Result<Rf, Fail> {
        if let Some(f) = self.functions.get(name) {
            return Ok(f.clone());
        }
        if let Some((entry, of)) = name.split_once(" of ") {
            return self.entry_function(entry, of, span);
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

    pub(crate) fn apply_limits(&self, v: &SymRational) -> Result<SymRational, Fail> {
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
    pub(crate) fn figure(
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

    pub(crate) fn file(&mut self, name: String, render: impl FnOnce() -> String) -> String {
        let name = crate::model::results::short_file_name(&name);
        if self.options.figures {
            let contents = render();
            self.files.push(OutputFile::text(name.clone(), contents));
        }
        name
    }
}

/// A symbolic function with every parameter numeric, as an exact function of `s`.
pub(crate) fn univariate(v: &SymRational) -> Result<Rf, String> {
    let (n, d) = v.to_univariate("s").map_err(|e| e.to_string())?;
    RationalFunction::new(Poly::from_ascending(n), Poly::from_ascending(d))
        .map_err(|e| e.to_string())
}
