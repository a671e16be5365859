//! The `realize H two_port source = R1 load = R2 [domain D] [as NAME]` statement: a transfer
//! function `H = V2/Es` realized as a doubly terminated LC ladder between a source resistance
//! `R1` and a load `R2` ([`crate::realization::darlington`], exact rationals, verified by
//! recomputing the ladder's transfer).
//!
//! In a mechanical domain the terminations are dampers (`N*s/m`, `N*m*s/rad`) and the ladder
//! is read by the force-current (mobility) analogy ([`crate::emit::ladder`]): the electrical
//! ladder has `R1 = 1/c1`, `R2 = 1/c2`, and `H` is the ratio of the load's velocity to the
//! source velocity. When `H` is a parameter written as a constant times a filter prototype
//! (`param H = 0.5*elliptic(n = 5, ripple_db = 0.5, stop_db = 40, wc = 1000)`), the ladder is
//! made from the prototype's exact characteristic function
//! ([`crate::realization::darlington::prototype::design_ladder_with_gain`]).

use crate::domain::{Domain, ElectricalMapping, Frame};
use crate::lang::ast::{Argument, Domain as AstDomain, DomainRef, Step, StepKind};
use crate::lang::builtins::{self, StepOptionId};
use crate::lang::check::Checker;
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::model::context::{Fail, Run, StepOut};
use crate::model::results::*;
use crate::number::Rational;
use crate::realization::darlington::prototype::{design_ladder_with_gain, Band};
use crate::realization::darlington::{
    darlington, DarlingtonError, FirstArm, Half, TwoPortOptions, TwoPortRealization,
};
use num_traits::{One, Signed};

use super::options::{step_options, OptionValue};

/// The run-time code of each cause that has one (the others are the statement's `R012`).
fn code_of(e: &DarlingtonError) -> Option<&'static str> {
    Some(match e {
        DarlingtonError::GainTooHigh { .. } => "R013",
        DarlingtonError::ZeroOffAxis { .. } | DarlingtonError::IrrationalZero { .. } => "R014",
        DarlingtonError::NotHurwitz { .. } => "R015",
        DarlingtonError::TerminationMismatch { .. } => "R016",
        DarlingtonError::Limit(_) => "R020",
        _ => return None,
    })
}

/// The name a `realize two_port` step binds: `as RESULT`, or `TARGET_ladder`.
pub(crate) fn result_name(
    target: &crate::lang::ast::Ident,
    result: &Option<crate::lang::ast::Ident>,
) -> String {
    result
        .as_ref()
        .map(|r| r.name.clone())
        .unwrap_or_else(|| format!("{}_ladder", target.stem()))
}

/// The domain of the ladder's reading.
fn domain_of(d: AstDomain) -> Domain {
    match d {
        AstDomain::Translational => Domain::Translational {
            frame: Frame::Grounded,
        },
        AstDomain::Rotational => Domain::Rotational,
        _ => Domain::Electrical {
            mapping: ElectricalMapping::Impedance,
        },
    }
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::RealizeTwoPort {
        target,
        domain,
        options,
        result,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    let d = domain.map_or(AstDomain::Electrical, |d| d.domain);
    let table = builtins::two_port_options(d);
    let mut source = None;
    let mut load = None;
    let mut opts = TwoPortOptions::default();
    for (option, value) in step_options(run, "realize two_port", table, options)? {
        match (option, value) {
            (StepOptionId::Source, OptionValue::Number(v)) => source = Some(v),
            (StepOptionId::Load, OptionValue::Number(v)) => load = Some(v),
            (StepOptionId::Reflection, OptionValue::Word(w)) => {
                opts.reflection_zeros = Some(if w == "right" {
                    Half::Right
                } else {
                    Half::Left
                })
            }
            (StepOptionId::First, OptionValue::Word(w)) => {
                opts.first = match w.as_str() {
                    "series" => FirstArm::Series,
                    "shunt" => FirstArm::Shunt,
                    _ => FirstArm::Auto,
                }
            }
            _ => {}
        }
    }
    let (Some(source), Some(load)) = (source, load) else {
        return Err(Fail::checkable(
            step.span,
            "`realize two_port` needs `source = R1` and `load = R2`",
        ));
    };
    let option_span = |key: &str| {
        options
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| n.name == key))
            .map_or(step.span, |a| a.span)
    };
    // A literal the checker has refused already; an expression is known only now.
    for (v, key) in [(&source, "source"), (&load, "load")] {
        if !v.is_positive() {
            return Err(Fail {
                code: Some("R012"),
                ..Fail::at(
                    option_span(key),
                    format!(
                        "the termination `{key}` is {}: a doubly terminated ladder sits between two positive resistances (dampers)",
                        crate::number::fmt_value(v)
                    ),
                )
            });
        }
    }
    // A mechanical termination is a damper c, read as the resistance 1/c.
    let mechanical = matches!(d, AstDomain::Translational | AstDomain::Rotational);
    let resistance = |v: &Rational| {
        if mechanical {
            Rational::one() / v
        } else {
            v.clone()
        }
    };
    let (r1, r2) = (resistance(&source), resistance(&load));
    let h = run.function(&target.name, target.span)?;
    let name = result_name(target, result);
    let (realized, prototype) = realize(run, &target.name, &h, &r1, &r2, &opts).map_err(|e| {
        let code = code_of(&e);
        let mut message = e.to_string();
        if mechanical {
            if let DarlingtonError::GainTooHigh { min_load, .. } = &e {
                message.push_str(&format!(
                    " (in the mobility analogy the load damper is c2 = 1/R2: at most {})",
                    crate::number::format_f64(1.0 / min_load, 6)
                ));
            }
        }
        let span = match &e {
            DarlingtonError::GainTooHigh { .. } | DarlingtonError::TerminationMismatch { .. } => {
                option_span("load")
            }
            _ => target.span,
        };
        Fail {
            code,
            ..Fail::at(span, message)
        }
    })?;
    let domain = domain_of(d);
    let ladder = crate::emit::ladder::document(&realized, &domain);
    let text = crate::emit::ladder::text(&realized, &domain);
    let dname = domain.name();
    run.file(format!("{name}.cir"), || {
        let (lo, hi) = spice_band(&realized);
        crate::emit::ladder::spice(&realized, &name, lo, hi)
    });
    run.file(format!("{name}_{dname}.json"), || {
        crate::emit::ladder::json(&realized, &domain)
    });
    run.file(format!("{name}_{dname}.svg"), || {
        crate::emit::ladder_svg::svg(&realized, &domain, &name)
    });
    run.file(format!("{name}_{dname}.tex"), || {
        crate::emit::ladder_svg::tikz(&realized, &domain, &name)
    });
    let verified = if realized.verification.exact {
        "verified exactly"
    } else {
        "verified"
    };
    Ok(StepOut {
        summary: format!(
            "realized `{}` as the doubly terminated ladder `{name}` of {} arms in the {dname} domain ({verified})",
            target.name,
            realized.ladder.arms.len()
        ),
        text,
        result: StepResult::TwoPort(Box::new(TwoPortResult {
            target: target.name.clone(),
            result: name.clone(),
            prototype,
            ladder,
            realization: realized,
            reading: domain,
        })),
    })
}

/// The sweep of the netlist's AC analysis (Hz): two decades around the largest pole magnitude.
fn spice_band(r: &TwoPortRealization) -> (f64, f64) {
    let scale = r
        .transfer
        .poles()
        .iter()
        .map(|p| p.norm())
        .filter(|x| x.is_finite() && *x > 0.0)
        .fold(0.0f64, f64::max);
    let scale = if scale > 0.0 { scale } else { 1.0 };
    let f0 = scale / (2.0 * std::f64::consts::PI);
    (f0 / 100.0, f0 * 100.0)
}

/// The ladder of `h`: from the prototype's exact data when the parameter is a constant times a
/// prototype call (and that gives `h` itself), else by the general construction.
fn realize(
    run: &Run<'_>,
    target: &str,
    h: &crate::model::context::Rf,
    r1: &Rational,
    r2: &Rational,
    opts: &TwoPortOptions,
) -> Result<(TwoPortRealization, Option<String>), DarlingtonError> {
    let model = &run.loaded.model;
    let proto = model.param(target).and_then(|p| {
        crate::model::prototypes::prototype_of(&p.value, model, &run.loaded.elab.env)
    });
    if let Some((gain, call)) = proto {
        let r = design_ladder_with_gain(
            &call.spec,
            &Band::Lowpass(call.wc.clone()),
            Some(&gain),
            r1,
            r2,
            opts,
        )?;
        if &r.transfer == h {
            let what = format!("{} of order {}", call.spec.family.name(), call.spec.order);
            return Ok((r, Some(what)));
        }
    }
    Ok((darlington(h, r1, r2, opts)?, None))
}

/// Checks the statement on the syntax tree (the table's `check`): the function is in scope,
/// the options are those of the domain's table (`source` and `load` required, of the domain's
/// resistance dimension, positive when they are literals), the domain one a ladder is read in.
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    let StepKind::RealizeTwoPort {
        target,
        domain,
        options,
        ..
    } = &step.kind
    else {
        return;
    };
    cx.result_target(target, results);
    let d = domain.map_or(AstDomain::Electrical, |d| d.domain);
    if d == AstDomain::Hydraulic {
        hydraulic(cx, domain.as_ref());
        return;
    }
    cx.step_options("realize two_port", builtins::two_port_options(d), options);
    for key in ["source", "load"] {
        match options
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| n.name == key))
        {
            None => cx.push(
                Diagnostic::new(
                    DiagnosticKind::MissingArgument {
                        function: "realize two_port".into(),
                        argument: key.into(),
                    },
                    step.span,
                )
                .with_hint(format!(
                    "add `{key} = ...`: the {} of the ladder's {key} ({})",
                    if matches!(d, AstDomain::Electrical) {
                        "resistance"
                    } else {
                        "damper"
                    },
                    builtins::two_port_options(d)[0].unit
                )),
            ),
            Some(a) => positive(cx, key, a),
        }
    }
}

/// A termination written as a literal (or a parameter holding one) must be positive.
fn positive(cx: &mut Checker<'_>, key: &str, a: &Argument) {
    if let Some(v) = cx.literal_value(&a.value) {
        if !v.is_positive() {
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: format!("the termination `{key}`"),
                        found: a.value.to_string(),
                        expected: "a positive constant".into(),
                    },
                    a.span,
                )
                .with_hint(
                    "a doubly terminated ladder sits between two positive resistances (dampers in a mechanical domain)",
                ),
            );
        }
    }
}

fn hydraulic(cx: &mut Checker<'_>, domain: Option<&DomainRef>) {
    if let Some(dr) = domain {
        cx.push(
            Diagnostic::new(
                DiagnosticKind::InvalidValue {
                    what: "the domain of `realize two_port`".into(),
                    found: "hydraulic".into(),
                    expected: "translational, rotational or electrical".into(),
                },
                dr.span,
            )
            .with_hint(
                "a ladder is made in the electrical domain or read as a mechanical isolator; realize the electrical analogue of a hydraulic filter (`domain electrical`)",
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    fn codes(src: &str) -> Vec<&'static str> {
        crate::model::analyze(src)
            .diagnostics
            .iter()
            .map(|d| d.code())
            .collect()
    }

    #[test]
    fn the_checker_wants_both_terminations_positive() {
        let h = "cauer 1\nparam H = 0.5/(s + 1)\n";
        assert!(codes(&format!("{h}realize H two_port source = 1 load = 1\n")).is_empty());
        assert_eq!(
            codes(&format!("{h}realize H two_port source = 1\n")).len(),
            1
        );
        assert_eq!(
            codes(&format!("{h}realize H two_port source = 1 load = -2\n")).len(),
            1
        );
        assert_eq!(
            codes(&format!(
                "{h}realize H two_port source = 1 load = 1 kt = 2\n"
            ))
            .len(),
            1
        );
        assert_eq!(
            codes(&format!("{h}realize G two_port source = 1 load = 1\n")).len(),
            1
        );
        let ohm = "cauer 1\nparam H = 0.5/(s + 1)\nparam R = 50 Ohm\n";
        assert!(codes(&format!("{ohm}realize H two_port source = R load = R\n")).is_empty());
        assert_eq!(
            codes(&format!(
                "{ohm}realize H two_port source = R load = R domain translational\n"
            ))
            .len(),
            2
        );
    }

    #[test]
    fn a_ladder_is_run_and_its_failures_are_named() {
        let run = |src: &str| {
            let loaded = crate::model::load("t.bg", src).expect("loads");
            crate::model::run(&loaded, &crate::model::RunOptions { figures: false })
        };
        let ok = run("cauer 1\nparam H = 0.5*butterworth(n = 3, wc = 1)\nrealize H two_port source = 1 load = 1 as L\n");
        let json = serde_json::to_string(&ok.steps[0]).unwrap();
        assert!(json.contains("\"kind\":\"two_port\""), "{json}");
        assert!(json.contains("\"g_values\":[1.0,2.0,1.0,1.0]"), "{json}");
        let high = run("cauer 1\nparam H = 1/(s + 1)\nrealize H two_port source = 1 load = 1\n");
        let text = serde_json::to_string(&high.steps[0]).unwrap();
        assert!(text.contains("R013"), "{text}");
        assert!(text.contains("use a load of at least 4"), "{text}");
        let cheb = run("cauer 1\nparam H = 0.5*chebyshev1(n = 4, ripple_db = 0.5, wc = 1)\nrealize H two_port source = 1 load = 1\n");
        let text = serde_json::to_string(&cheb.steps[0]).unwrap();
        assert!(text.contains("R016"), "{text}");
        assert!(text.contains("would work"), "{text}");
        let rhp =
            run("cauer 1\nparam H = 0.1/(s^2 - s + 1)\nrealize H two_port source = 1 load = 1\n");
        let text = serde_json::to_string(&rhp.steps[0]).unwrap();
        assert!(text.contains("R015"), "{text}");
        let off = run(
            "cauer 1\nparam H = 0.1*(s + 1)/(s + 2)^2\nrealize H two_port source = 1 load = 1\n",
        );
        let text = serde_json::to_string(&off.steps[0]).unwrap();
        assert!(text.contains("R014"), "{text}");
    }
}
