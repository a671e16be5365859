//! The `synthesize` statement.

use crate::bondgraph::tmatrix::{sections_of_graph, Section as SymSection};
use crate::figures::FrequencyOptions;
use crate::lang::ast::*;
use crate::lang::ast::{Argument, BinaryOp, Expr, ExprKind, Span, Step, StepKind};
use crate::lang::check::{chain_unknown, Checker, Item, Scope};
use crate::lang::diagnostic::{Diagnostic, DiagnosticKind};
use crate::lang::units::Quantity;
use crate::model::eval::eval_response;
use crate::model::figures;
use crate::number::{format_f64, Rational, Scalar};
use crate::poly::{FunctionData, Limit, Poly};
use crate::symbolic::SymRational;
use crate::synthesis::{self, Section, Target, UnknownKind};
use crate::twoport::{Form, TwoPort};

use crate::model::context::{univariate, Fail, Rf, Run, StepOut};
use crate::model::results::*;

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

/// Which port a name refers to, as the checker resolves it (`BondGraph::port_of`,
/// `Chain::port_of`).
fn port_of(tree: &Model, model: &str, name: &str) -> Option<usize> {
    match tree.bond_graph(model) {
        Some(graph) => graph.port_of(name),
        None => Chain::port_of(name),
    }
}

/// The response a `synthesize` step names: the canonical entry, the sign that relates the
/// written response to it (`-1` when one signal is `flow_out`, the flow leaving a port), and
/// the termination.
pub(crate) struct Response {
    /// The entry of the canonical form.
    pub target: Target,
    /// Its name (`H21`).
    pub entry: String,
    /// `1` or `-1`: the written response is `sign` times the entry.
    pub sign: i32,
    /// Which signal of which port is held at zero.
    pub termination: String,
}

/// The canonical-form entry that a response `signal(X) / signal(Y)` names, its name (`H22`) and
/// the termination it implies (which signal of which port is held at zero).
fn response_target(tree: &Model, model: &str, lhs: &Expr) -> Result<Response, Fail> {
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
    let signal = |e: &Expr| -> Result<(String, usize, i32), Fail> {
        if let ExprKind::Call { callee, args } = &e.kind {
            if let [Argument {
                value, name: None, ..
            }] = args.as_slice()
            {
                if let ExprKind::Name(p) = &value.kind {
                    let port = port_of(tree, model, &p.dotted()).ok_or_else(|| {
                        Fail::checkable(
                            value.span,
                            format!("`{p}` is not on a port of `{model}`: name a port, or an element or junction on a port's bond"),
                        )
                    })?;
                    // `flow_out(X)` is the flow leaving the port: the canonical flow negated.
                    return Ok(match callee.dotted().as_str() {
                        "flow_out" => ("flow".to_string(), port, -1),
                        other => (other.to_string(), port, 1),
                    });
                }
            }
        }
        Err(Fail::checkable(
            e.span,
            "expected `flow(NAME)` or `effort(NAME)`",
        ))
    };
    let (kt, pt, st) = signal(top)?;
    let (kb, pb, sb) = signal(bottom)?;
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
    let entry = format!("{}{}{}", target.form.name(), target.row, target.col);
    Ok(Response {
        target,
        entry,
        sign: st * sb,
        termination: condition,
    })
}

/// What the response `lhs` of a `synthesize` step on `model` names, in words for an editor's
/// hover: `H21 of the hybrid form, sign -1, effort at port 2 held at zero`; the reason when it
/// names no entry. It is the runner's own reading ([`response_target`]), so the two agree.
pub fn describe_response(tree: &Model, model: &str, lhs: &Expr) -> Result<ResponseText, String> {
    response_target(tree, model, lhs)
        .map(|r| ResponseText {
            entry: r.entry,
            form: r.target.form.title().to_string(),
            sign: r.sign,
            termination: r.termination,
        })
        .map_err(|f| f.message)
}

/// The canonical entry a response names, as [`describe_response`] reads it.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct ResponseText {
    /// The entry's name (`H21`).
    pub entry: String,
    /// The two-port form's title (`hybrid matrix`).
    pub form: String,
    /// `1` or `-1`: the written response is `sign` times the entry.
    pub sign: i32,
    /// Which signal of which port is held at zero.
    pub termination: String,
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
    let Response {
        target,
        entry: entry_name,
        sign,
        termination: condition,
    } = response_target(&run.loaded.model, model, lhs)?;
    // The written response is `sign` times the canonical entry (`flow_out` negates a flow), and
    // so is its natural response.
    let signed = |f: Rf| if sign < 0 { -f } else { f };
    let natural_or = synthesis::solve::response(&sections, target, None)
        .map(signed)
        .map_err(|e| e.to_string());
    let desired = eval_response(run, rhs, &natural_or)?;
    let entry_desired = signed(desired.clone());
    let solution = synthesis::solve(&sections, target, &entry_desired)?;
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
    let meets = achieved == entry_desired;
    let sign_hint = sign_hint(
        &sections,
        target,
        &entry_desired,
        &impedance,
        unknown,
        lhs,
        rhs,
    );
    if let Some(h) = &sign_hint {
        run.hints.insert(unknown.to_string(), h.clone());
    }
    let poles = exact_roots(symbol_value.den());
    let signed_entry = if sign < 0 {
        format!("-{entry_name} (sign -1: `flow_out` is the flow leaving its port, minus the flow entering it that {entry_name} takes)")
    } else {
        format!("{entry_name} (sign +1)")
    };
    let mut text = format!(
        "response {lhs} = {signed_entry}, {condition}; solved exactly for `{unknown}`\n\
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
    if let Some(h) = &sign_hint {
        text.push_str(&format!("warning: {h}\n"));
    }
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
            sign,
            termination: condition,
            sign_hint,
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

/// When the solved unknown's impedance is not positive real but the negated response would make
/// it so, the sentence that says so and shows the line to write: the common cause is a flow
/// taken in the other direction (a body velocity is the flow *leaving* its port).
fn sign_hint(
    sections: &[Section],
    target: Target,
    entry_desired: &Rf,
    impedance: &Rf,
    unknown: &str,
    lhs: &Expr,
    rhs: &Expr,
) -> Option<String> {
    let positive_real = |z: &Rf| {
        crate::passivity::check_positivity_cost(z).is_ok()
            && crate::passivity::is_positive_real(z).positive_real
    };
    if positive_real(impedance) {
        return None;
    }
    let negated = synthesis::solve(sections, target, &-entry_desired.clone()).ok()?;
    let z = match negated.kind {
        UnknownKind::SeriesImpedance => negated.unknown,
        UnknownKind::ShuntAdmittance => negated.unknown.inv().ok()?,
    };
    if !positive_real(&z) {
        return None;
    }
    let flipped = flip_flow_direction(lhs)
        .map(|l| format!("`{l} = {rhs}`"))
        .unwrap_or_else(|| format!("`{lhs} = -({rhs})`"));
    Some(format!(
        "`{unknown}` is not positive real, but with the response negated it is: a flow is probably taken in the other direction (Z, Y, H and G take flows entering their ports; a body's velocity or a load's current is the flow leaving, `flow_out(X)`); write {flipped}"
    ))
}

/// The response with its first flow signal's direction flipped (`flow` to `flow_out` and back).
fn flip_flow_direction(lhs: &Expr) -> Option<String> {
    let ExprKind::Binary {
        op: BinaryOp::Div,
        lhs: top,
        rhs: bottom,
    } = &lhs.kind
    else {
        return None;
    };
    let flip = |e: &Expr| -> Option<String> {
        let ExprKind::Call { callee, args } = &e.kind else {
            return None;
        };
        let arg = args.first()?;
        match callee.dotted().as_str() {
            "flow" => Some(format!("flow_out({})", arg.value)),
            "flow_out" => Some(format!("flow({})", arg.value)),
            _ => None,
        }
    };
    if let Some(t) = flip(top) {
        return Some(format!("{t}/{bottom}"));
    }
    flip(bottom).map(|b| format!("{top}/{b}"))
}

/// Runs the statement (the table's `run`).
pub(super) fn run(run: &mut Run<'_>, step: &Step) -> Result<StepOut, Fail> {
    let StepKind::Synthesize {
        unknown,
        model,
        lhs,
        rhs,
    } = &step.kind
    else {
        return Err(Fail::wrong_statement(step));
    };
    synthesize(run, &unknown.name, &model.name, lhs, rhs, step.span)
}

/// Checks the statement on the syntax tree (the table's `check`).
pub(super) fn check<'m>(cx: &mut Checker<'m>, step: &'m Step, results: &[&'m str]) {
    let StepKind::Synthesize {
        unknown,
        model: target,
        lhs,
        rhs,
    } = &step.kind
    else {
        return;
    };
    let _ = results;
    let item = cx.item(&target.name);
    match item {
        None => {
            let names = cx.model_names();
            cx.unknown_item(target, "bond graph or chain", names, None);
        }
        Some(item) => {
            let (is_unknown, candidates): (bool, Vec<&str>) = match item {
                Item::Graph(g) => (
                    g.element(&unknown.name)
                        .is_some_and(|e| matches!(e.kind, ElementKind::Unknown(_))),
                    g.elements
                        .iter()
                        .filter(|e| matches!(e.kind, ElementKind::Unknown(_)))
                        .map(|e| e.name.name.as_str())
                        .collect(),
                ),
                Item::Chain(c) => (
                    chain_unknown(c, &unknown.name),
                    c.sections
                        .iter()
                        .filter_map(|s| match &s.kind {
                            SectionKind::Series(SectionValue::Unknown(i))
                            | SectionKind::Shunt(SectionValue::Unknown(i)) => Some(i.name.as_str()),
                            _ => None,
                        })
                        .collect(),
                ),
            };
            if !is_unknown {
                let extra = Some(format!(
                    "declare it in `{target}` with `unknown {unknown} impedance`"
                ));
                cx.unknown_item(
                    unknown,
                    &format!("unknown element of `{target}`"),
                    candidates,
                    extra,
                );
            }
        }
    }
    if check_response_shape(cx, lhs) {
        check_response_ports(cx, lhs, item);
    }
    cx.infer(lhs, Scope::Response(item));
    cx.infer(rhs, Scope::Response(item));
    check_no_signals(cx, rhs);
}

/// The kind (`flow` for `flow` and `flow_out`, or `effort`) and port of a signal
/// `KIND(NAME)`, when its name resolves to a port (unresolved names are reported by the
/// checker's `infer`).
fn signal_port(e: &Expr, item: Option<Item<'_>>) -> Option<(&'static str, usize)> {
    let ExprKind::Call { callee, args } = &e.kind else {
        return None;
    };
    let ExprKind::Name(p) = &args.first()?.value.kind else {
        return None;
    };
    let name = p.dotted();
    let port = match item? {
        Item::Graph(g) => g.port_of(&name)?,
        Item::Chain(_) => Chain::port_of(&name)?,
    };
    let kind = match callee.dotted().as_str() {
        "flow" | "flow_out" => "flow",
        _ => "effort",
    };
    Some((kind, port))
}

/// A ratio of two like signals at one port (`flow(p2)/flow_out(p2)`) is no entry of a
/// two-port form: the runner would refuse it, so the checker does.
fn check_response_ports(cx: &mut Checker<'_>, lhs: &Expr, item: Option<Item<'_>>) {
    let ExprKind::Binary {
        lhs: top,
        rhs: bottom,
        ..
    } = &lhs.kind
    else {
        return;
    };
    let (Some((kt, pt)), Some((kb, pb))) = (signal_port(top, item), signal_port(bottom, item))
    else {
        return;
    };
    if pt == pb && kt == kb {
        cx.push(
            Diagnostic::new(
                DiagnosticKind::WrongItemKind {
                    name: lhs.to_string(),
                    expected: "an entry of a two-port form".into(),
                    found: format!("a ratio of two {kt}s at port {pt}"),
                },
                lhs.span,
            )
            .with_hint(format!(
                "at one port a response divides a flow by an effort or an effort by a flow (`effort(port{pt})/flow(port{pt})` is the driving-point impedance); a ratio of two {kt}s takes one at each port"
            )),
        );
    }
}

/// The desired response (right of `=`) has no signals: `flow(X)` and `effort(X)` name what the
/// response measures, on the left.
fn check_no_signals(cx: &mut Checker<'_>, e: &Expr) {
    match &e.kind {
        ExprKind::Call { callee, args } => {
            let name = callee.dotted();
            if matches!(name.as_str(), "flow" | "effort" | "flow_out") {
                cx.push(
                    Diagnostic::new(
                        DiagnosticKind::WrongItemKind {
                            name: e.to_string(),
                            expected: "a value of the desired response".into(),
                            found: "a signal".into(),
                        },
                        e.span,
                    )
                    .with_hint(format!(
                        "`{name}(...)` names a signal of the response, on the left of `=`; the right of `=` is the desired value (numbers, parameters, `s`, `natural`, `bandreject(...)`, ...)"
                    )),
                );
                return;
            }
            for a in args {
                check_no_signals(cx, &a.value);
            }
        }
        ExprKind::Unary { operand, .. } => check_no_signals(cx, operand),
        ExprKind::Binary { lhs, rhs, .. } => {
            check_no_signals(cx, lhs);
            check_no_signals(cx, rhs);
        }
        ExprKind::Number(_) | ExprKind::Name(_) => {}
    }
}

/// The response of a `synthesize` step is a ratio of two signals, `flow(X)/effort(Y)`,
/// `effort(X)/flow(Y)`, or a ratio of two flows or two efforts across the ports.
pub(crate) fn check_response_shape(cx: &mut Checker<'_>, lhs: &Expr) -> bool {
    let signal = |e: &Expr| match &e.kind {
        ExprKind::Call { callee, args } => {
            matches!(callee.dotted().as_str(), "flow" | "effort" | "flow_out")
                && args.len() == 1
                && args[0].name.is_none()
                && matches!(args[0].value.kind, ExprKind::Name(_))
        }
        _ => false,
    };
    let ok = match &lhs.kind {
        ExprKind::Binary {
            op: BinaryOp::Div,
            lhs: top,
            rhs: bottom,
        } => signal(top) && signal(bottom),
        _ => false,
    };
    if !ok {
        cx.push(
            Diagnostic::new(
                DiagnosticKind::WrongItemKind {
                    name: lhs.to_string(),
                    expected: "a ratio of two signals".into(),
                    found: "another expression".into(),
                },
                lhs.span,
            )
            .with_hint(
                "write the response as `flow(X)/effort(Y)`, `effort(X)/flow(Y)`, or a ratio \
                 of two flows or two efforts, where X and Y name ports of the model",
            ),
        );
    }
    ok
}
