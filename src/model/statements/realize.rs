//! The `realize` statement.

use crate::domain::{self, Domain, ElectricalMapping, Frame};
use crate::lang::ast::{Argument, Span, Step, StepKind};
use crate::lang::builtins::{self, StepOptionId};
use crate::lang::check::Checker;
use crate::lang::units::Quantity;
use crate::realization::Method;

use super::options::{step_options, OptionValue};
use crate::lang::ast::Domain as AstDomain;
use crate::lang::ast::Ident;
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::model::context::{Fail, Rf, Run, StepOut};
use crate::model::results::*;

/// The function a `realize` step makes a network of: an impedance as it is, or an admittance
/// (a function in a domain's admittance unit) as the impedance `1/Y` of the same element.
struct Target<'a> {
    name: &'a str,
    z: Rf,
    /// The impedance unit, when the function's unit is known.
    unit: Option<String>,
    /// The domain of the admittance the function was, with the note that says so.
    from_admittance: Option<String>,
}

fn realize(
    run: &mut Run<'_>,
    target: &Target<'_>,
    form: Option<Method>,
    domain: Option<crate::lang::ast::Domain>,
    options: &[Argument],
    result: &str,
) -> Result<StepOut, Fail> {
    let (name, z) = (target.name, &target.z);
    let method = form.unwrap_or(Method::Auto);
    let mut kt = None;
    let mut grounded = false;
    let mut mobility = false;
    let mut prefer = None;
    // A function in a mechanical impedance unit, or an explicit `analogy = force_voltage`, is
    // read by the force-voltage analogy; an electrical function is an impedance as it is.
    let mut force_voltage = target.unit.as_ref().is_some_and(|u| {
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
            (StepOptionId::Prefer, OptionValue::Word(w)) => {
                prefer = crate::realization::minimal::Prefer::parse(&w).ok()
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
    // `form minimal` also gives its search's report: every alternative and the minimality
    // statement follow the drawn network in the step's text.
    let (realization, circuit, search) = if method == Method::Minimal {
        let options = crate::realization::minimal::MinimalOptions {
            prefer: prefer.unwrap_or_default(),
            ..Default::default()
        };
        let (r, c, report) = domain::realize_minimal_in(z, &options, &domain)?;
        (r, c, Some(report))
    } else {
        let (r, c) = domain::realize_in(z, method, &domain)?;
        (r, c, None)
    };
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
    // The realized network is a one-port whose (verified) impedance is the target's: later
    // steps may use its name wherever a function is expected (`plot bode Z Z_foster2`), as
    // `cauer check` allows.
    run.functions.insert(result.to_string(), z.clone());
    if let Some(unit) = target.unit.clone().or_else(|| run.units.get(name).cloned()) {
        run.units.insert(result.to_string(), unit);
    }
    let doc = crate::emit::Document {
        name: result,
        function: z,
        realization: &realization,
        circuit: &circuit,
    };
    let mut text = crate::emit::text::emit(&doc);
    if let Some(note) = &target.from_admittance {
        text = format!("{note}\n{text}");
    }
    if let Some(report) = &search {
        text.push('\n');
        text.push_str(&crate::realization::minimal::report_text(report));
    }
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
            impedance: z.clone(),
        })),
    })
}

/// The name a `realize` step binds: `as RESULT`, or `TARGET_network`.
pub(crate) fn result_name(target: &Ident, result: &Option<Ident>) -> String {
    result
        .as_ref()
        .map(|r| r.name.clone())
        .unwrap_or_else(|| format!("{}_network", target.stem()))
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Realize {
        target,
        form,
        domain,
        options,
        result,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    let f = run.function(&target.name, target.span)?;
    let result = result_name(target, result);
    let hint = run.hints.get(&target.name).cloned();
    // An admittance (a chain's `shunt unknown Y`, `y11 of ladder`, a value in S) is realized as
    // the element it is the admittance of: the network of the impedance 1/Y.
    let what = match run.admittance_domain(&target.name) {
        Some(d) => {
            let z = f.inv().map_err(|_| {
                Fail::at(
                    target.span,
                    format!(
                        "`{}` is an admittance that is zero: it has no network",
                        target.name
                    ),
                )
            })?;
            let note = format!(
                "`{}` is an admittance ({}): the network is the element whose impedance is 1/{} = {z}",
                target.name,
                Quantity::Admittance.unit_name(d),
                target.name
            );
            Target {
                name: &target.name,
                z,
                unit: Some(Quantity::Impedance.unit_name(d).to_string()),
                from_admittance: Some(note),
            }
        }
        None => Target {
            name: &target.name,
            z: f,
            unit: run.units.get(&target.name).cloned(),
            from_admittance: None,
        },
    };
    realize(
        run,
        &what,
        *form,
        domain.map(|d| d.domain),
        options,
        &result,
    )
    .map_err(|fail| match hint {
        Some(h) => fail.with_note(&h),
        None => fail,
    })
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    if let StepKind::Realize {
        target,
        options,
        domain,
        form,
        ..
    } = &step.kind
    {
        cx.result_target(target, results);
        cx.step_options("realize", builtins::REALIZE_OPTIONS, options);
        check_domain_options(cx, domain.as_ref(), options);
        check_form_options(cx, *form, options);
    }
}

/// `prefer` ranks the networks of `form minimal` and means nothing to another form: it is
/// refused there rather than ignored.
fn check_form_options(cx: &mut Checker<'_>, form: Option<Method>, options: &[Argument]) {
    if form == Some(Method::Minimal) {
        return;
    }
    for o in options {
        if o.name.as_ref().is_some_and(|n| n.name == "prefer") {
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: "the form of a `realize` with `prefer`".into(),
                        found: form.unwrap_or(Method::Auto).to_string(),
                        expected: "minimal".into(),
                    },
                    o.span,
                )
                .with_hint(
                    "`prefer` ranks the networks of `form minimal` after their number of elements: add `form minimal`, or leave the option out",
                ),
            );
        }
    }
}

/// No option is silently ignored: `grounded` applies to a translational network (its second
/// terminal on the inertial frame), `kt` and `analogy` to an electrical one (the default
/// domain); a hydraulic network is not made at all.
fn check_domain_options(
    cx: &mut Checker<'_>,
    domain: Option<&crate::lang::ast::DomainRef>,
    options: &[Argument],
) {
    let d = domain.map_or(AstDomain::Electrical, |d| d.domain);
    if d == AstDomain::Hydraulic {
        if let Some(dr) = domain {
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: "the domain of `realize`".into(),
                        found: "hydraulic".into(),
                        expected: "translational, rotational or electrical".into(),
                    },
                    dr.span,
                )
                .with_hint(
                    "realize makes mechanical and electrical networks; a hydraulic impedance can be realized by its electrical analogue (`domain electrical`)",
                ),
            );
        }
        return;
    }
    for o in options {
        let Some(name) = &o.name else { continue };
        let applies = match name.name.as_str() {
            "grounded" => Some((d == AstDomain::Translational, "translational")),
            "kt" | "analogy" => Some((d == AstDomain::Electrical, "electrical")),
            _ => None,
        };
        if let Some((false, wanted)) = applies {
            let hint = match name.name.as_str() {
                "grounded" if d == AstDomain::Rotational => "a rotational network's terminals are two shafts; a flywheel to the frame is the rotary inertia of a one-terminal network, which `grounded` does not make yet: leave the option out, or realize it in the translational domain".to_string(),
                "grounded" => "an electrical network has no inertial frame: leave the option out".to_string(),
                other => format!("`{other}` says how a mechanical impedance is read as an electrical network: add `domain electrical`, or leave the option out"),
            };
            cx.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: format!("the option `{}`", name.name),
                        found: format!("in the {} domain", d.keyword()),
                        expected: format!("the {wanted} domain"),
                    },
                    o.span,
                )
                .with_hint(hint),
            );
        }
    }
}
