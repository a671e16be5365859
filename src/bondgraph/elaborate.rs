//! Elaboration: from the `.bg` syntax tree ([`crate::lang::ast::Model`]) to bond graphs and
//! chains with [`SymRational`] parameters, with diagnostics that carry spans.
//!
//! Parameters are read in source order. In [`ParameterMode::Numeric`] every `param x = e` is
//! evaluated (exactly) and later expressions see its value; in [`ParameterMode::Symbolic`] every
//! parameter stays a symbol with its own name (its expression is still evaluated, to report
//! errors). A parameter whose value cannot be computed here, such as a plant output
//! `stern.stiffness` that the caller did not bind in the starting [`Env`], stays a symbol with a
//! warning. A parameter taken to a limit (`param K -> inf`) is a symbol in both modes, and the
//! limit is recorded so that derivations can apply it last (eq. 41 to eq. 42).
//!
//! Element parameters: `R` resistance, `I` inertance, `C` compliance (`C Ch stiffness kh` gives
//! compliance `1/kh`), `TF`/`GY` modulus (`MTF`/`MGY` are read as `TF`/`GY` with their modulus
//! expression). Sources are inputs (a written value is ignored by the derivations), and an
//! `unknown Za impedance|admittance` element is the symbol `Za`. Chains: `series unknown Za` is the
//! impedance `Za`, `shunt unknown Ya` the admittance `Ya`; `chain NAME` sections are expanded in
//! place.

use super::causality::assign_causality;
use super::model::{BondGraph, Domain, ModelError, NodeKind, UnknownForm};
use super::tmatrix::Section;
use crate::lang::ast::{
    self, Binding, ElementKind, ExprKind, ParameterForm, SectionKind, SectionValue, Span,
};
use crate::lang::Severity;
use crate::symbolic::{eval_expr, Env, EvalErrorKind, LimitPoint, SymRational};
use std::fmt;

/// Whether parameters are replaced by their values or kept as names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParameterMode {
    /// Parameters are numbers (exact rationals).
    Numeric,
    /// Parameters keep their names.
    Symbolic,
}

/// A chain with its name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NamedChain {
    /// The chain's name.
    pub name: String,
    /// Its sections, sub-chains expanded.
    pub sections: Vec<Section>,
}

/// The derivation-ready content of a model.
#[derive(Debug, Clone, Default)]
pub struct Elaborated {
    /// The bond graphs, in source order.
    pub graphs: Vec<BondGraph>,
    /// The chains, in source order.
    pub chains: Vec<NamedChain>,
    /// Parameters taken to a limit, in source order.
    pub limits: Vec<(String, LimitPoint)>,
    /// The parameters' meaning after elaboration.
    pub env: Env,
}

impl Elaborated {
    /// The bond graph named `name`.
    pub fn graph(&self, name: &str) -> Option<&BondGraph> {
        self.graphs.iter().find(|g| g.name == name)
    }

    /// The chain named `name`.
    pub fn chain(&self, name: &str) -> Option<&NamedChain> {
        self.chains.iter().find(|c| c.name == name)
    }
}

/// What a derivation diagnostic is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ElabKind {
    /// An expression without a value (`B001`).
    Eval(String),
    /// A bond or port naming something that does not exist (`B002`).
    UnknownName { what: &'static str, name: String },
    /// A malformed graph (`B003`).
    Model(ModelError),
    /// An element that needs a value has none (`B004`).
    MissingValue { element: String },
    /// A limit other than `inf` or `0` (`B005`).
    BadLimit,
    /// A sub-chain that is unknown or contains itself (`B006`).
    BadSubChain { name: String },
    /// A causality remark (`B007`, a warning).
    Causality(String),
    /// A parameter kept symbolic because its value cannot be computed here (`B008`, a warning).
    KeptSymbolic { name: String, reason: String },
}

/// A diagnostic of elaboration or derivation, located in the source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ElabDiagnostic {
    /// What is wrong.
    pub kind: ElabKind,
    /// Where.
    pub span: Span,
    /// How to fix it.
    pub hint: Option<String>,
}

impl ElabDiagnostic {
    fn new(kind: ElabKind, span: Span, hint: Option<String>) -> Self {
        ElabDiagnostic { kind, span, hint }
    }

    /// The stable code, such as `B001`.
    pub fn code(&self) -> &'static str {
        match self.kind {
            ElabKind::Eval(_) => "B001",
            ElabKind::UnknownName { .. } => "B002",
            ElabKind::Model(_) => "B003",
            ElabKind::MissingValue { .. } => "B004",
            ElabKind::BadLimit => "B005",
            ElabKind::BadSubChain { .. } => "B006",
            ElabKind::Causality(_) => "B007",
            ElabKind::KeptSymbolic { .. } => "B008",
        }
    }

    /// Error or warning.
    pub fn severity(&self) -> Severity {
        match self.kind {
            ElabKind::Causality(_) | ElabKind::KeptSymbolic { .. } => Severity::Warning,
            _ => Severity::Error,
        }
    }

    /// Whether this is an error.
    pub fn is_error(&self) -> bool {
        self.severity() == Severity::Error
    }

    /// Renders like the parser's diagnostics: message, `--> file:line:col`, the source line with
    /// the span underlined, and the hint.
    pub fn render(&self, file_name: &str, source: &str) -> String {
        self.render_with(
            file_name,
            source,
            &crate::lang::diagnostic::LineIndex::new(source),
        )
    }

    /// [`ElabDiagnostic::render`] with a line index of `source` built once for many
    /// diagnostics.
    pub fn render_with(
        &self,
        file_name: &str,
        source: &str,
        lines: &crate::lang::diagnostic::LineIndex,
    ) -> String {
        crate::lang::diagnostic::render_at_with(
            &crate::lang::diagnostic::Snippet {
                severity: self.severity(),
                code: self.code(),
                message: &self.to_string(),
                label: "",
                span: self.span,
                hint: self.hint.as_deref(),
            },
            file_name,
            source,
            lines,
        )
    }
}

impl fmt::Display for ElabDiagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            ElabKind::Eval(m) => write!(f, "{m}"),
            ElabKind::UnknownName { what, name } => write!(f, "no {what} named `{name}`"),
            ElabKind::Model(e) => write!(f, "{e}"),
            ElabKind::MissingValue { element } => write!(f, "`{element}` needs a value"),
            ElabKind::BadLimit => write!(f, "a parameter can only be taken to `inf` or `0`"),
            ElabKind::BadSubChain { name } => {
                write!(f, "`{name}` is not a chain that can be cascaded here")
            }
            ElabKind::Causality(m) => write!(f, "{m}"),
            ElabKind::KeptSymbolic { name, reason } => {
                write!(f, "parameter `{name}` is kept as a symbol: {reason}")
            }
        }
    }
}

fn domain(d: Option<ast::DomainRef>) -> Domain {
    match d.map(|d| d.domain) {
        Some(ast::Domain::Translational) => Domain::Translational,
        Some(ast::Domain::Rotational) => Domain::Rotational,
        Some(ast::Domain::Electrical) => Domain::Electrical,
        Some(ast::Domain::Hydraulic) => Domain::Hydraulic,
        None => Domain::Generic,
    }
}

fn eval_diag(e: crate::symbolic::EvalError) -> ElabDiagnostic {
    let hint = e.hint();
    ElabDiagnostic::new(ElabKind::Eval(e.to_string()), e.span, hint)
}

/// Elaborates `model` (see the module documentation). `env` may bind names in advance, such as
/// plant outputs (`stern.stiffness`). Returns what could be built and every diagnostic.
pub fn elaborate(
    model: &ast::Model,
    mode: ParameterMode,
    env: Env,
) -> (Elaborated, Vec<ElabDiagnostic>) {
    let mut diags = Vec::new();
    let mut out = Elaborated {
        env,
        ..Default::default()
    };
    for p in &model.params {
        let name = p.name.name.as_str();
        match p.binding {
            Binding::Limit => {
                let to = match &p.value.kind {
                    ExprKind::Name(path) if path.dotted() == "inf" => Some(LimitPoint::Infinity),
                    ExprKind::Number(t)
                        if crate::number::parse_decimal(t)
                            .is_ok_and(|v| num_traits::Zero::is_zero(&v)) =>
                    {
                        Some(LimitPoint::Zero)
                    }
                    _ => None,
                };
                match to {
                    Some(to) => out.limits.push((name.to_string(), to)),
                    None => diags.push(ElabDiagnostic::new(
                        ElabKind::BadLimit,
                        p.value.span,
                        Some(format!(
                            "write `param {name} -> inf` or `param {name} -> 0`"
                        )),
                    )),
                }
                out.env.symbol(name);
            }
            Binding::Equals => match eval_expr(&p.value, &out.env) {
                Ok(v) => match mode {
                    ParameterMode::Numeric => out.env.bind(name, v),
                    ParameterMode::Symbolic => out.env.symbol(name),
                },
                Err(e) => {
                    let dotted = matches!(&e.kind, EvalErrorKind::UnknownName { name } if name.contains('.'));
                    if dotted {
                        diags.push(ElabDiagnostic::new(
                            ElabKind::KeptSymbolic {
                                name: name.to_string(),
                                reason: e.to_string(),
                            },
                            e.span,
                            Some("plant outputs are evaluated by the plant layer; give a number to use it here".to_string()),
                        ));
                    } else {
                        diags.push(eval_diag(e));
                    }
                    out.env.symbol(name);
                }
            },
        }
    }
    for g in &model.bond_graphs {
        if let Some(graph) = elaborate_graph(g, &out.env, &mut diags) {
            out.graphs.push(graph);
        }
    }
    let mut counted = std::collections::HashMap::new();
    for c in &model.chains {
        // The expanded size is counted from the declarations (each chain once) before any
        // chain is expanded: sub-chains that double at each level would reach 2^40 sections.
        let count = expanded_sections(model, c, &mut counted, &mut Vec::new());
        if count > crate::limits::MAX_CHAIN_SECTIONS {
            // One root cause, one error: a chain whose sub-chain is already over the limit is
            // not reported again.
            let inherited = c.sections.iter().any(|s| match &s.kind {
                SectionKind::SubChain(n) => counted
                    .get(n.name.as_str())
                    .is_some_and(|&k| k > crate::limits::MAX_CHAIN_SECTIONS),
                _ => false,
            });
            out.chains.push(NamedChain {
                name: c.name.name.clone(),
                sections: Vec::new(),
            });
            if inherited {
                continue;
            }
            let limit = crate::limits::LimitExceeded::new(
                format!(
                    "the sections of chain `{}` once its sub-chains are expanded",
                    c.name
                ),
                count,
                crate::limits::MAX_CHAIN_SECTIONS,
                "cauer::limits::MAX_CHAIN_SECTIONS",
            );
            diags.push(ElabDiagnostic::new(
                ElabKind::Eval(limit.to_string()),
                c.name.span,
                Some(format!(
                    "cascade fewer sub-chains, or write the repeated part once; the limit bounds \
                     time and memory, it is `{}` (raise it and rebuild)",
                    limit.constant
                )),
            ));
            continue;
        }
        let mut stack = vec![c.name.name.clone()];
        let sections = elaborate_chain(model, c, &out.env, &mut stack, &mut diags);
        out.chains.push(NamedChain {
            name: c.name.name.clone(),
            sections,
        });
    }
    (out, diags)
}

fn elaborate_graph(
    g: &ast::BondGraph,
    env: &Env,
    diags: &mut Vec<ElabDiagnostic>,
) -> Option<BondGraph> {
    let mut graph = BondGraph::new(&g.name.name, domain(g.domain));
    let mut spans: Vec<Span> = Vec::new();
    let before = diags.len();
    for el in &g.elements {
        let value = match &el.parameter {
            Some(p) => match eval_expr(&p.value, env) {
                // A bond-graph element's value is a constant of the element (its law supplies
                // the `s`); an `s` in it would change the element's order silently.
                Ok(v) if v.variables().contains(crate::symbolic::S) => {
                    diags.push(ElabDiagnostic::new(
                        ElabKind::Eval(format!(
                            "the value of `{}` depends on `s`: an element value is a constant",
                            el.name.name
                        )),
                        p.value.span,
                        Some(
                            "the element's law brings the `s` (`C` is `1/(C s)`, `I` is `I s`); \
                             write the constant, or use a chain section for an impedance"
                                .to_string(),
                        ),
                    ));
                    Some(SymRational::one())
                }
                Ok(v) => Some(match p.form {
                    ParameterForm::Standard => v,
                    ParameterForm::Stiffness => match v.inv() {
                        Ok(c) => c,
                        Err(_) => {
                            diags.push(ElabDiagnostic::new(
                                ElabKind::Eval("a stiffness of zero has no compliance".to_string()),
                                p.value.span,
                                None,
                            ));
                            SymRational::zero()
                        }
                    },
                }),
                Err(e) => {
                    diags.push(eval_diag(e));
                    Some(SymRational::zero())
                }
            },
            None => None,
        };
        let needs = |diags: &mut Vec<ElabDiagnostic>| -> SymRational {
            match &value {
                Some(v) => v.clone(),
                None => {
                    diags.push(ElabDiagnostic::new(
                        ElabKind::MissingValue {
                            element: el.name.name.clone(),
                        },
                        el.span,
                        Some(format!(
                            "write `{} {} = VALUE`",
                            el.kind.keyword(),
                            el.name.name
                        )),
                    ));
                    SymRational::one()
                }
            }
        };
        let kind = match el.kind {
            ElementKind::EffortSource => NodeKind::Se,
            ElementKind::FlowSource => NodeKind::Sf,
            ElementKind::Resistor => NodeKind::R(needs(diags)),
            ElementKind::Capacitor => NodeKind::C(needs(diags)),
            ElementKind::Inertia => NodeKind::I(needs(diags)),
            ElementKind::Transformer | ElementKind::ModulatedTransformer => {
                NodeKind::Tf(needs(diags))
            }
            ElementKind::Gyrator | ElementKind::ModulatedGyrator => NodeKind::Gy(needs(diags)),
            ElementKind::Unknown(ast::Immittance::Impedance) => {
                NodeKind::Unknown(UnknownForm::Impedance)
            }
            ElementKind::Unknown(ast::Immittance::Admittance) => {
                NodeKind::Unknown(UnknownForm::Admittance)
            }
        };
        if let Err(e) = graph.add(&el.name.name, kind) {
            diags.push(ElabDiagnostic::new(ElabKind::Model(e), el.name.span, None));
        } else {
            spans.push(el.name.span);
        }
    }
    for j in &g.junctions {
        let kind = match j.kind {
            ast::JunctionKind::Zero => NodeKind::Zero,
            ast::JunctionKind::One => NodeKind::One,
        };
        if let Err(e) = graph.add(&j.name.name, kind) {
            diags.push(ElabDiagnostic::new(ElabKind::Model(e), j.name.span, None));
        } else {
            spans.push(j.name.span);
        }
    }
    for b in &g.bonds {
        let mut ok = true;
        for end in [&b.from, &b.to] {
            if graph.node_index(&end.name).is_none() {
                ok = false;
                diags.push(ElabDiagnostic::new(
                    ElabKind::UnknownName {
                        what: "element or junction",
                        name: end.name.clone(),
                    },
                    end.span,
                    Some("declare it in this bondgraph block".to_string()),
                ));
            }
        }
        if ok {
            let r = match &b.name {
                Some(n) => graph.named_bond(&n.name, &b.from.name, &b.to.name),
                None => graph.bond(&b.from.name, &b.to.name),
            };
            if let Err(e) = r {
                diags.push(ElabDiagnostic::new(ElabKind::Model(e), b.span, None));
            }
        }
    }
    for p in &g.ports {
        match graph.bond_index(&p.bond.name) {
            Some(b) => graph.port(&p.name.name, b),
            None => diags.push(ElabDiagnostic::new(
                ElabKind::UnknownName {
                    what: "bond",
                    name: p.bond.name.clone(),
                },
                p.bond.span,
                Some("name the bond with `bond A -> B as NAME`".to_string()),
            )),
        }
    }
    let span_of = |name: &str, graph: &BondGraph| -> Span {
        graph
            .node_index(name)
            .and_then(|i| spans.get(i).copied())
            .unwrap_or(g.name.span)
    };
    for e in graph.validate() {
        let node = match &e {
            ModelError::BondCount { node, .. } | ModelError::NotThrough { node } => node.clone(),
            _ => String::new(),
        };
        let hint = match &e {
            ModelError::NotThrough { .. } => {
                Some("draw one bond into it and one out of it".to_string())
            }
            ModelError::BondCount { .. } => Some("add or remove `bond` statements".to_string()),
            _ => None,
        };
        diags.push(ElabDiagnostic::new(
            ElabKind::Model(e),
            span_of(&node, &graph),
            hint,
        ));
    }
    if diags[before..].iter().any(|d| d.is_error()) {
        return None;
    }
    for w in assign_causality(&graph).warnings {
        let name = match &w {
            super::CausalityWarning::DerivativeCausality { element } => element.clone(),
            super::CausalityWarning::AlgebraicLoop { chosen, .. } => chosen.clone(),
            super::CausalityWarning::Conflict { node } => node.clone(),
        };
        diags.push(ElabDiagnostic::new(
            ElabKind::Causality(w.to_string()),
            span_of(&name, &graph),
            None,
        ));
    }
    Some(graph)
}

/// The number of sections of chain `c` once its sub-chains are expanded (saturating; a sub-chain
/// that is unknown or on a cycle counts nothing, it is reported elsewhere), each chain counted
/// once (`memo`).
fn expanded_sections<'m>(
    model: &'m ast::Model,
    c: &'m ast::Chain,
    memo: &mut std::collections::HashMap<&'m str, u64>,
    stack: &mut Vec<&'m str>,
) -> u64 {
    let name = c.name.name.as_str();
    if let Some(&n) = memo.get(name) {
        return n;
    }
    if stack.contains(&name) {
        return 0;
    }
    stack.push(name);
    let mut n: u64 = 0;
    for s in &c.sections {
        let k = match &s.kind {
            SectionKind::SubChain(sub) => match model.chain(&sub.name) {
                Some(sub) => expanded_sections(model, sub, memo, stack),
                None => 0,
            },
            _ => 1,
        };
        n = n.saturating_add(k);
    }
    stack.pop();
    memo.insert(name, n);
    n
}

fn elaborate_chain(
    model: &ast::Model,
    c: &ast::Chain,
    env: &Env,
    stack: &mut Vec<String>,
    diags: &mut Vec<ElabDiagnostic>,
) -> Vec<Section> {
    let mut out = Vec::new();
    let eval = |e: &ast::Expr, diags: &mut Vec<ElabDiagnostic>| match eval_expr(e, env) {
        Ok(v) => v,
        Err(err) => {
            diags.push(eval_diag(err));
            SymRational::one()
        }
    };
    for s in &c.sections {
        let section = match &s.kind {
            SectionKind::Series(SectionValue::Known(e)) => Section::Series(eval(e, diags)),
            SectionKind::Series(SectionValue::Unknown(n)) => {
                Section::Series(SymRational::var(&n.name))
            }
            SectionKind::Shunt(SectionValue::Known(e)) => Section::Shunt(eval(e, diags)),
            SectionKind::Shunt(SectionValue::Unknown(n)) => {
                Section::Shunt(SymRational::var(&n.name))
            }
            SectionKind::Transformer(e) => Section::Transformer(eval(e, diags)),
            SectionKind::Gyrator(e) => Section::Gyrator(eval(e, diags)),
            SectionKind::SubChain(name) => {
                match model.chain(&name.name) {
                    Some(sub) if !stack.contains(&name.name) => {
                        stack.push(name.name.clone());
                        let inner = elaborate_chain(model, sub, env, stack, diags);
                        stack.pop();
                        Section::Chain(inner)
                    }
                    _ => {
                        diags.push(ElabDiagnostic::new(
                        ElabKind::BadSubChain {
                            name: name.name.clone(),
                        },
                        name.span,
                        Some("cascade a chain declared in this file that does not contain this one".to_string()),
                    ));
                        continue;
                    }
                }
            }
        };
        out.push(section);
    }
    out
}
