//! Structural checks on a parsed [`Model`]: names, bonds, ports, bond counts and dimensions.
//!
//! Everything here works on the syntax tree alone, without polynomials or causality:
//!
//! - **names**: every name used is declared (parameters, plant outputs, bond-graph nodes, bonds,
//!   chains, step results), and nothing is declared twice in one scope; `s` and `inf` are
//!   reserved; parameters are not defined in a circle;
//! - **bond graphs**: every bond joins two existing nodes, every node has a bond, one-port
//!   elements (sources, R, C, I, unknowns) have exactly one, TF/GY/MTF/MGY exactly two (and power
//!   should pass through them: a warning), junctions at least two; a bond is a port at most once;
//! - **chains**: sub-chains exist and do not contain each other;
//! - **steps**: each names a model item of the right kind, and each result is used after the
//!   step that makes it;
//! - **dimensions**: each element's value has the dimension its kind requires in its energy
//!   domain (see [`crate::lang::units`]), and terms of a sum agree.
//!
//! Dimensions of expressions are inferred bottom-up. A number literal stands for a value in an
//! unstated SI unit, so it adapts to its context: a bare `5` for a resistance means 5 in the SI
//! unit of resistance, and a sum, product, quotient or power with a literal in it (`2 + s`,
//! `3*s`, `1/kh`) adapts as a whole and is not checked. What is checked are the
//! expressions built from declared names with units (`B1 + Jm*s`, `Js + B1`). The Laplace
//! variable `s` has dimension 1/s, `inf` adapts like a literal, and `x^n` with `x` of known
//! dimension needs an integer literal `n`. Calls are not looked into.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics*, Wiley: bond-graph
//!   well-formedness (one bond per one-port, two per two-port).

use super::ast::*;
use super::builtins::{self, Params};
use super::diagnostic::{closest, closest_within, Diagnostic, DiagnosticKind};
use super::units::{self, strip_prefix, unit_dimension, Dimension, Quantity, UnitError};
use crate::number::Rational;
use std::collections::{HashMap, HashSet};

/// The dimension of an expression as far as it can be inferred.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dim {
    /// A pure number, which adapts to what it is added to.
    Free,
    /// A definite dimension.
    Known(Dimension),
    /// Not inferable (a call, a non-literal exponent, an error already reported).
    Opaque,
}

/// Where an expression appears, which decides what its names may refer to.
#[derive(Clone, Copy)]
enum Scope<'m> {
    /// Parameters, plant outputs, `s` and `inf`.
    Values,
    /// A step expression of `synthesize`: also the built-in functions, whose item arguments
    /// name nodes and bonds of the given model.
    Response(Option<Item<'m>>),
}

/// A bond graph or a chain.
#[derive(Clone, Copy)]
enum Item<'m> {
    Graph(&'m BondGraph),
    Chain(&'m Chain),
}

/// Runs every check on `model` and returns the diagnostics in source order.
///
/// The "did you mean" searches over the model's own names (parameters, plants, the nodes of a
/// graph) are put off until the diagnostics are sorted, and made only for the first
/// [`crate::limits::MAX_DIAGNOSTICS_SHOWN`] of them (the ones a report shows), within a total
/// of [`crate::limits::MAX_SUGGESTION_WORK`] characters compared: a file of 200,000 unknown
/// names is then checked in linear time.
pub fn check(model: &Model) -> Vec<Diagnostic> {
    let mut checker = Checker::new(model);
    checker.run();
    let Checker {
        mut diagnostics,
        deferred,
        ..
    } = checker;
    let mut order: Vec<usize> = (0..diagnostics.len()).collect();
    order.sort_by_key(|&k| (diagnostics[k].span.start, diagnostics[k].span.end));
    let mut pending: HashMap<usize, Deferred<'_>> =
        deferred.into_iter().map(|d| (d.index, d)).collect();
    let mut budget = crate::limits::MAX_SUGGESTION_WORK;
    for &k in order.iter().take(crate::limits::MAX_DIAGNOSTICS_SHOWN) {
        if let Some(d) = pending.remove(&k) {
            let suggestion = match d.pool {
                Pool::Params => {
                    let candidates = model
                        .params
                        .iter()
                        .map(|p| p.name.name.as_str())
                        .chain(builtins::RESERVED.iter().copied());
                    closest_within(&d.word, candidates, &mut budget)
                }
                Pool::Plants => closest_within(
                    &d.word,
                    model.plants.iter().map(|p| p.name.name.as_str()),
                    &mut budget,
                ),
                Pool::Nodes(g) => closest_within(&d.word, graph_nodes(g), &mut budget),
            };
            if let Some(s) = suggestion {
                diagnostics[k].set_suggestion(s);
            }
        }
    }
    let mut slots: Vec<Option<Diagnostic>> = diagnostics.into_iter().map(Some).collect();
    order.iter().filter_map(|&k| slots[k].take()).collect()
}

/// The element and junction names of `g`, in source order.
fn graph_nodes(g: &BondGraph) -> impl Iterator<Item = &str> {
    g.elements
        .iter()
        .map(|e| e.name.name.as_str())
        .chain(g.junctions.iter().map(|j| j.name.name.as_str()))
}

/// The names a put-off "did you mean" search compares with.
#[derive(Clone, Copy)]
enum Pool<'m> {
    /// The parameters and the reserved names.
    Params,
    /// The plants.
    Plants,
    /// The elements and junctions of a graph.
    Nodes(&'m BondGraph),
}

/// A "did you mean" search for the diagnostic at `index` of the checker's list, made only if
/// that diagnostic is among those shown (see [`check`]).
struct Deferred<'m> {
    index: usize,
    word: String,
    pool: Pool<'m>,
}

/// The dimension of every parameter whose dimension the checker infers (from its unit or its
/// expression), in source order. Parameters written as pure numbers, or whose dimension cannot be
/// inferred, are left out.
pub fn parameter_dimensions(model: &Model) -> Vec<(String, Dimension)> {
    let mut checker = Checker::new(model);
    checker.run();
    model
        .params
        .iter()
        .filter_map(|p| match checker.param_dims.get(p.name.name.as_str()) {
            Some(Dim::Known(d)) => Some((p.name.name.clone(), *d)),
            _ => None,
        })
        .collect()
}

struct Checker<'m> {
    model: &'m Model,
    diagnostics: Vec<Diagnostic>,
    /// Inferred dimension of each parameter.
    param_dims: HashMap<&'m str, Dim>,
    /// The "did you mean" searches over the model's names, put off until the diagnostics are
    /// sorted (see [`check`]).
    deferred: Vec<Deferred<'m>>,
    /// What is left of [`crate::limits::MAX_SUGGESTION_WORK`] for the searches made at once
    /// (over the graphs, chains and results a step names).
    search_budget: usize,
    /// The parameter names, for lookups in constant time (a file of 20,000 parameters).
    param_set: HashSet<&'m str>,
    /// The `as` results of `reduce state of GRAPH` so far, with the number of inputs of the
    /// graph's state equations and its name: a one-input result is a function of `s`, a
    /// multi-input one is not.
    state_models: HashMap<&'m str, (usize, &'m str)>,
}

fn hint_for(suggestion: &Option<String>) -> Option<String> {
    suggestion.as_ref().map(|s| format!("did you mean `{s}`?"))
}

impl<'m> Checker<'m> {
    fn new(model: &'m Model) -> Checker<'m> {
        Checker {
            model,
            diagnostics: Vec::new(),
            param_dims: HashMap::new(),
            deferred: Vec::new(),
            search_budget: crate::limits::MAX_SUGGESTION_WORK,
            param_set: model.params.iter().map(|p| p.name.name.as_str()).collect(),
            state_models: HashMap::new(),
        }
    }

    fn push(&mut self, d: Diagnostic) {
        self.diagnostics.push(d);
    }

    /// Pushes `d`, whose suggestion is left to a search of `word` in `pool` after the checks.
    fn push_deferred(&mut self, d: Diagnostic, word: &str, pool: Pool<'m>) {
        self.deferred.push(Deferred {
            index: self.diagnostics.len(),
            word: word.to_string(),
            pool,
        });
        self.diagnostics.push(d);
    }

    fn run(&mut self) {
        if let Some(h) = &self.model.header {
            if h.version != "1" {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnsupportedVersion {
                            found: h.version.clone(),
                        },
                        h.span,
                    )
                    .with_hint("this cauer reads version 1: write `cauer 1`"),
                );
            }
        }
        self.global_names();
        self.params();
        self.plants();
        for g in &self.model.bond_graphs {
            self.bond_graph(g);
        }
        for c in &self.model.chains {
            self.chain(c);
        }
        self.chain_cycles();
        self.steps();
    }

    // -----------------------------------------------------------------------------------------
    // Names
    // -----------------------------------------------------------------------------------------

    /// Reports names declared twice among `names` (in order), and reserved names.
    fn unique<'a>(&mut self, names: impl IntoIterator<Item = &'a Ident>) {
        let mut seen: HashMap<&str, Span> = HashMap::new();
        for ident in names {
            if builtins::RESERVED.contains(&ident.name.as_str()) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::ReservedName {
                            name: ident.name.clone(),
                        },
                        ident.span,
                    )
                    .with_hint(
                        "`s` is the Laplace variable and `inf` infinity: choose another name",
                    ),
                );
                continue;
            }
            if let Some(first) = seen.get(ident.name.as_str()) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::DuplicateName {
                            name: ident.name.clone(),
                            first: *first,
                        },
                        ident.span,
                    )
                    .with_hint("rename one of them"),
                );
            } else {
                seen.insert(&ident.name, ident.span);
            }
        }
    }

    fn global_names(&mut self) {
        let m = self.model;
        let names: Vec<&Ident> = m
            .params
            .iter()
            .map(|p| &p.name)
            .chain(m.plants.iter().map(|p| &p.name))
            .chain(m.bond_graphs.iter().map(|g| &g.name))
            .chain(m.chains.iter().map(|c| &c.name))
            .chain(m.steps.iter().filter_map(|s| match &s.kind {
                StepKind::Reduce { result, .. } | StepKind::Realize { result, .. } => {
                    result.as_ref()
                }
                _ => None,
            }))
            // A fit names its data set and, with `as`, its function too.
            .chain(m.steps.iter().flat_map(|s| match &s.kind {
                StepKind::Fit { name, result, .. } => vec![name].into_iter().chain(result),
                _ => vec![].into_iter().chain(&None),
            }))
            .collect();
        let mut sorted = names;
        sorted.sort_by_key(|i| i.span.start);
        self.unique(sorted);
    }

    // -----------------------------------------------------------------------------------------
    // Parameters
    // -----------------------------------------------------------------------------------------

    fn params(&mut self) {
        let model = self.model;
        // The parameters each parameter's expression names directly.
        let index: HashMap<&str, usize> = model
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.name.as_str(), i))
            .rev()
            .collect();
        let deps: Vec<Vec<usize>> = model
            .params
            .iter()
            .map(|p| {
                let mut names = Vec::new();
                simple_names(&p.value, &mut names);
                names
                    .iter()
                    .filter_map(|n| index.get(n.name.as_str()).copied())
                    .collect()
            })
            .collect();
        // Depth-first search for a topological order, reporting each cycle once.
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Active,
            Done,
        }
        let n = model.params.len();
        let mut mark = vec![Mark::New; n];
        let mut order = Vec::with_capacity(n);
        let mut cyclic = vec![false; n];
        for root in 0..n {
            if mark[root] != Mark::New {
                continue;
            }
            // An explicit stack of (node, next dependency index) keeps deep chains off the call
            // stack.
            let mut stack = vec![(root, 0usize)];
            mark[root] = Mark::Active;
            while let Some(&mut (node, ref mut next)) = stack.last_mut() {
                if *next < deps[node].len() {
                    let dep = deps[node][*next];
                    *next += 1;
                    match mark[dep] {
                        Mark::New => {
                            mark[dep] = Mark::Active;
                            stack.push((dep, 0));
                        }
                        Mark::Active => {
                            let pos = stack.iter().position(|(k, _)| *k == dep).unwrap_or(0);
                            let mut cycle: Vec<String> = stack[pos..]
                                .iter()
                                .map(|(k, _)| model.params[*k].name.name.clone())
                                .collect();
                            for (k, _) in &stack[pos..] {
                                cyclic[*k] = true;
                            }
                            cycle.push(model.params[dep].name.name.clone());
                            let at = &model.params[dep];
                            self.push(
                                Diagnostic::new(
                                    DiagnosticKind::CyclicParameter { cycle },
                                    at.name.span,
                                )
                                .with_hint("give one of them a value that does not use the others"),
                            );
                        }
                        Mark::Done => {}
                    }
                } else {
                    mark[node] = Mark::Done;
                    order.push(node);
                    stack.pop();
                }
            }
        }
        for i in order {
            let p = &model.params[i];
            let dim = if cyclic[i] {
                Dim::Opaque
            } else if p.unit.is_none() && mentions_s(&p.value) {
                // A function of `s` written without a unit is a normalized (dimensionless)
                // function, such as a textbook impedance `(s^2 + s + 1)/(s^2 + s + 4)`: its sums
                // mix powers of `s`, so its terms are not dimension-checked.
                Dim::Opaque
            } else {
                let value = self.infer(&p.value, Scope::Values);
                match &p.unit {
                    Some(unit) => match self.unit(unit) {
                        Some(u) => {
                            if let Dim::Known(d) = value {
                                if !d.is_compatible(u) {
                                    self.push(
                                        Diagnostic::new(
                                            DiagnosticKind::DimensionMismatch {
                                                what: format!("the value of `{}`", p.name),
                                                expected: u.to_string(),
                                                found: d.to_string(),
                                            },
                                            p.value.span,
                                        )
                                        .with_hint(format!("its unit is {unit}")),
                                    );
                                }
                            }
                            Dim::Known(u)
                        }
                        None => Dim::Opaque,
                    },
                    None => value,
                }
            };
            self.param_dims.entry(p.name.name.as_str()).or_insert(dim);
        }
    }

    /// The dimension of a unit, reporting unknown symbols.
    fn unit(&mut self, unit: &Unit) -> Option<Dimension> {
        match unit_dimension(unit) {
            Ok(d) => Some(d),
            Err(UnitError::UnknownSymbol { factor }) => {
                let symbol = &unit.factors[factor].symbol;
                let hint = match strip_prefix(&symbol.name) {
                    Some(base) => format!(
                        "write the value in `{base}` without a prefix: cauer takes SI units"
                    ),
                    None => {
                        match closest(&symbol.name, units::UNIT_SYMBOLS.iter().map(|(n, _)| *n)) {
                            Some(s) => format!("did you mean `{s}`?"),
                            None => {
                                "known units: kg, m, s, A, rad, N, J, W, Pa, V, Ohm, S, H, F, C, \
                                 Wb, Hz"
                                    .to_string()
                            }
                        }
                    }
                };
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownUnit {
                            symbol: symbol.name.clone(),
                        },
                        symbol.span,
                    )
                    .with_hint(hint),
                );
                None
            }
            Err(UnitError::Overflow { factor }) => {
                let f = &unit.factors[factor];
                self.push(Diagnostic::new(
                    DiagnosticKind::NumberTooLarge {
                        text: f.exponent.to_string(),
                    },
                    f.span,
                ));
                None
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Expressions
    // -----------------------------------------------------------------------------------------

    /// Infers the dimension of `expr`, reporting unknown names and mixed sums.
    fn infer(&mut self, expr: &Expr, scope: Scope<'m>) -> Dim {
        match &expr.kind {
            ExprKind::Number(_) => Dim::Free,
            ExprKind::Name(path) => self.name_dim(path, scope),
            ExprKind::Unary { operand, .. } => self.infer(operand, scope),
            ExprKind::Binary { op, lhs, rhs } => {
                let l = self.infer(lhs, scope);
                let r = self.infer(rhs, scope);
                match op {
                    BinaryOp::Add | BinaryOp::Sub => match (l, r) {
                        (Dim::Opaque, _) | (_, Dim::Opaque) => Dim::Opaque,
                        // A literal in a sum stands for a value in the other term's unit.
                        (Dim::Free, _) | (_, Dim::Free) => Dim::Free,
                        (Dim::Known(a), Dim::Known(b)) => {
                            if a.is_compatible(b) {
                                Dim::Known(a)
                            } else {
                                self.push(
                                    Diagnostic::new(
                                        DiagnosticKind::IncompatibleTerms {
                                            left: a.to_string(),
                                            right: b.to_string(),
                                        },
                                        expr.span,
                                    )
                                    .with_hint("both terms of a sum must have the same dimension"),
                                );
                                Dim::Opaque
                            }
                        }
                    },
                    BinaryOp::Mul | BinaryOp::Div => match (l, r) {
                        (Dim::Opaque, _) | (_, Dim::Opaque) => Dim::Opaque,
                        // Next to a name with a unit, a literal is a pure number, so that
                        // `1/(C2*s)` is an impedance.
                        (Dim::Free, Dim::Known(b)) if self.has_unit(rhs) => Dim::Known(
                            units::product_dimension(*op == BinaryOp::Mul, Dimension::NONE, b),
                        ),
                        (Dim::Known(a), Dim::Free) if self.has_unit(lhs) => Dim::Known(a),
                        // A literal stands for a value in an unstated SI unit, so a product
                        // with one adapts too: `3*s` may be an impedance of 3 kg times s.
                        (Dim::Free, _) | (_, Dim::Free) => Dim::Free,
                        (Dim::Known(a), Dim::Known(b)) => {
                            Dim::Known(if *op == BinaryOp::Mul { a * b } else { a / b })
                        }
                    },
                    BinaryOp::Pow => match l {
                        Dim::Opaque => Dim::Opaque,
                        Dim::Free => match r {
                            Dim::Opaque => Dim::Opaque,
                            _ => Dim::Free,
                        },
                        Dim::Known(d) => match integer_literal(rhs) {
                            Some(n) => match d.powi(n) {
                                Some(p) => Dim::Known(p),
                                None => {
                                    // An exponent that overflows is reported, not skipped.
                                    self.push(units::exponent_overflow(expr.span));
                                    Dim::Opaque
                                }
                            },
                            None => Dim::Opaque,
                        },
                    },
                }
            }
            ExprKind::Call { callee, args } => {
                match scope {
                    Scope::Values => {
                        let name = callee.dotted();
                        let suggestion = None;
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownName {
                                    name,
                                    what: "function".into(),
                                    suggestion,
                                },
                                callee.span,
                            )
                            .with_hint(
                                "values are built from numbers, parameters, `s` and `+ - * / ^`",
                            ),
                        );
                    }
                    Scope::Response(item) => self.response_call(callee, args, item, expr.span),
                }
                Dim::Opaque
            }
        }
    }

    /// Whether `expr` mentions a parameter whose dimension is known (a name with a unit).
    fn has_unit(&self, expr: &Expr) -> bool {
        units::mentions(expr, &|name| {
            matches!(self.param_dims.get(name), Some(Dim::Known(_)))
        })
    }

    fn name_dim(&mut self, path: &Path, scope: Scope<'m>) -> Dim {
        let first = match path.parts.first() {
            Some(p) => p,
            None => return Dim::Opaque,
        };
        if path.is_simple() {
            match first.name.as_str() {
                "s" => return Dim::Known(Dimension::TIME.recip()),
                "inf" => return Dim::Free,
                _ => {}
            }
            if let Some(d) = self.param_dims.get(first.name.as_str()) {
                return *d;
            }
            if self.param_set.contains(first.name.as_str()) {
                // A parameter in a cycle, already reported.
                return Dim::Opaque;
            }
            if let Scope::Response(_) = scope {
                if let Some(f) = builtins::function(&first.name) {
                    if f.bare {
                        return Dim::Opaque;
                    }
                }
            }
            let hint = format!("declare it with `param {} = ...`", first.name);
            self.push_deferred(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name: first.name.clone(),
                        what: "parameter".into(),
                        suggestion: None,
                    },
                    first.span,
                )
                .with_hint(hint),
                &first.name,
                Pool::Params,
            );
            return Dim::Opaque;
        }
        // A dotted name reads an output of a plant: `stern.stiffness`.
        let Some(plant) = self.model.plant(&first.name) else {
            let hint = format!(
                "declare it with `plant {} = hydro.control_surface(...)`",
                first.name
            );
            self.push_deferred(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name: first.name.clone(),
                        what: "plant".into(),
                        suggestion: None,
                    },
                    first.span,
                )
                .with_hint(hint),
                &first.name,
                Pool::Plants,
            );
            return Dim::Opaque;
        };
        let Some(builtin) = builtins::plant(&plant.builtin.dotted()) else {
            // The unknown built-in is reported at the plant statement.
            return Dim::Opaque;
        };
        let output = &path.parts[1];
        match builtin.outputs.iter().find(|o| o.name == output.name) {
            Some(o) if path.parts.len() == 2 => Dim::Known(o.dimension),
            _ => {
                let names: Vec<&str> = builtin.outputs.iter().map(|o| o.name).collect();
                let suggestion = closest(&output.name, names.iter().copied());
                let hint = hint_for(&suggestion).unwrap_or_else(|| {
                    format!("`{}` has the outputs {}", builtin.name, names.join(", "))
                });
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownName {
                            name: path.dotted(),
                            what: "plant output".into(),
                            suggestion,
                        },
                        Span::new(output.span.start, path.span.end),
                    )
                    .with_hint(hint),
                );
                Dim::Opaque
            }
        }
    }

    /// Checks a call in a response expression (`flow(ws)`, `bandreject(...)`).
    fn response_call(
        &mut self,
        callee: &Path,
        args: &[Argument],
        item: Option<Item<'m>>,
        span: Span,
    ) {
        let name = callee.dotted();
        let Some(f) = builtins::function(&name) else {
            let suggestion = closest(&name, builtins::FUNCTIONS.iter().map(|f| f.name));
            let hint = hint_for(&suggestion).unwrap_or_else(|| {
                let names: Vec<&str> = builtins::FUNCTIONS.iter().map(|f| f.name).collect();
                format!("the functions are {}", names.join(", "))
            });
            self.push(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name,
                        what: "function".into(),
                        suggestion,
                    },
                    callee.span,
                )
                .with_hint(hint),
            );
            return;
        };
        match f.params {
            Params::Item => {
                if args.len() != 1 || args[0].name.is_some() {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::MissingArgument {
                                function: name.clone(),
                                argument: "item".into(),
                            },
                            span,
                        )
                        .with_hint(format!(
                            "`{name}` takes one name: a junction, element or bond, as in `{name}(w1)`"
                        )),
                    );
                    return;
                }
                let ExprKind::Name(path) = &args[0].value.kind else {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::WrongItemKind {
                                name: args[0].value.to_string(),
                                expected: "a name".into(),
                                found: "an expression".into(),
                            },
                            args[0].span,
                        )
                        .with_hint(format!(
                            "`{name}` takes the name of a junction, element or bond"
                        )),
                    );
                    return;
                };
                let target = path.dotted();
                let known = match (f.name, item) {
                    ("natural", Some(Item::Graph(g))) => target == g.name.name,
                    ("natural", Some(Item::Chain(c))) => target == c.name.name,
                    (_, Some(Item::Graph(g))) => {
                        g.element(&target).is_some()
                            || g.junction(&target).is_some()
                            || g.bond(&target).is_some()
                    }
                    (_, Some(Item::Chain(c))) => {
                        c.sections.iter().any(|s| {
                            matches!(&s.kind, SectionKind::Series(SectionValue::Unknown(i))
                            | SectionKind::Shunt(SectionValue::Unknown(i)) if i.name == target)
                        }) || target == "port1"
                            || target == "port2"
                    }
                    (_, None) => true,
                };
                if !known {
                    let (what, candidates): (&str, Vec<&str>) = match item {
                        Some(Item::Graph(g)) if f.name != "natural" => (
                            "element, junction or bond",
                            g.elements
                                .iter()
                                .map(|e| e.name.name.as_str())
                                .chain(g.junctions.iter().map(|j| j.name.name.as_str()))
                                .collect(),
                        ),
                        Some(Item::Chain(_)) if f.name != "natural" => {
                            ("port of the chain", vec!["port1", "port2"])
                        }
                        _ => ("model", vec![]),
                    };
                    let suggestion = closest(&target, candidates);
                    let hint = hint_for(&suggestion)
                        .unwrap_or_else(|| format!("`{name}` names a {what} of the model"));
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownName {
                                name: target,
                                what: what.into(),
                                suggestion,
                            },
                            path.span,
                        )
                        .with_hint(hint),
                    );
                }
            }
            Params::Named(expected) => {
                let mut seen: HashSet<&str> = HashSet::new();
                for arg in args {
                    match &arg.name {
                        Some(n) if expected.contains(&n.name.as_str()) => {
                            if !seen.insert(n.name.as_str()) {
                                self.push(
                                    Diagnostic::new(
                                        DiagnosticKind::DuplicateName {
                                            name: n.name.clone(),
                                            first: arg.span,
                                        },
                                        n.span,
                                    )
                                    .with_hint("give each argument once"),
                                );
                            }
                        }
                        Some(n) => {
                            let suggestion = closest(&n.name, expected.iter().copied());
                            self.push(
                                Diagnostic::new(
                                    DiagnosticKind::UnknownArgument {
                                        function: name.clone(),
                                        argument: n.name.clone(),
                                    },
                                    n.span,
                                )
                                .with_hint(
                                    hint_for(&suggestion).unwrap_or_else(|| {
                                        format!("`{name}` takes {}", expected.join(", "))
                                    }),
                                ),
                            );
                        }
                        None => self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownArgument {
                                    function: name.clone(),
                                    argument: arg.value.to_string(),
                                },
                                arg.span,
                            )
                            .with_hint(format!(
                                "pass arguments by name: {}",
                                expected
                                    .iter()
                                    .map(|e| format!("{e} = ..."))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )),
                        ),
                    }
                    self.infer(&arg.value, Scope::Values);
                }
                if f.id == builtins::Builtin::BandReject {
                    self.band_reject_order(args);
                }
                for e in expected {
                    if !seen.contains(e) && args.iter().all(|a| a.name.is_some()) {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::MissingArgument {
                                    function: name.clone(),
                                    argument: e.to_string(),
                                },
                                span,
                            )
                            .with_hint(format!("add `{e} = ...`")),
                        );
                    }
                }
            }
        }
    }

    /// Checks the order `n` of `bandreject(...)` when it is a literal or a parameter whose value
    /// is one: a positive integer at most [`crate::limits::MAX_BAND_REJECT_ORDER`] (the runner
    /// would refuse it too, after the other steps; the checker says so before any work).
    fn band_reject_order(&mut self, args: &[Argument]) {
        let Some(arg) = args
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| n.name == "n"))
        else {
            return;
        };
        let mut value = &arg.value;
        // Follow a chain of parameters that stand for one another (`param N = 4`, `n = N`).
        for _ in 0..16 {
            match &value.kind {
                ExprKind::Name(p) => match self.model.param(&p.dotted()) {
                    Some(param) if param.binding == Binding::Equals => value = &param.value,
                    _ => return,
                },
                _ => break,
            }
        }
        let Some(n) = rational_literal(value) else {
            return;
        };
        let limit = crate::limits::MAX_BAND_REJECT_ORDER;
        if n.is_integer()
            && n >= Rational::from_integer(1.into())
            && n <= Rational::from_integer(limit.into())
        {
            return;
        }
        self.push(
            Diagnostic::new(
                DiagnosticKind::InvalidValue {
                    what: "the band-reject order `n`".into(),
                    found: value.to_string(),
                    expected: format!(
                        "an integer from 1 to {limit} (`cauer::limits::MAX_BAND_REJECT_ORDER`)"
                    ),
                },
                arg.span,
            )
            .with_hint(format!(
                "BR(s) has degree 4 n; the limit bounds the exact arithmetic of the synthesis (raise `cauer::limits::MAX_BAND_REJECT_ORDER` and rebuild for more than {limit})"
            )),
        );
    }

    /// Checks that a value has the dimension of `quantity` in `domain` (when both are known).
    fn expect(
        &mut self,
        quantity: Quantity,
        domain: Option<Domain>,
        value: &Expr,
        unit: Option<&Unit>,
        what: String,
        span: Span,
    ) {
        let inferred = self.infer(value, Scope::Values);
        let unit_dim = unit.and_then(|u| self.unit(u));
        if let (Some(u), Dim::Known(d)) = (unit_dim, inferred) {
            if !d.is_compatible(u) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::DimensionMismatch {
                            what: format!("the value of {what}"),
                            expected: u.to_string(),
                            found: d.to_string(),
                        },
                        value.span,
                    )
                    .with_hint(format!(
                        "its unit is {}",
                        unit.map(|u| u.to_string()).unwrap_or_default()
                    )),
                );
                return;
            }
        }
        let Some(domain) = domain else { return };
        let found = match unit_dim {
            Some(u) => u,
            None if unit.is_some() => return,
            None => match inferred {
                Dim::Known(d) => d,
                _ => return,
            },
        };
        let expected = quantity.dimension(domain);
        if !expected.is_compatible(found) {
            self.push(
                Diagnostic::new(
                    DiagnosticKind::DimensionMismatch {
                        what: format!("the {} of {what}", quantity.noun()),
                        expected: expected.to_string(),
                        found: found.to_string(),
                    },
                    span,
                )
                .with_hint(format!(
                    "in the {} domain {} is in {}",
                    domain.keyword(),
                    quantity.describe(),
                    quantity.unit_name(domain)
                )),
            );
        }
    }

    // -----------------------------------------------------------------------------------------
    // Plants
    // -----------------------------------------------------------------------------------------

    fn plants(&mut self) {
        for plant in &self.model.plants {
            let name = plant.builtin.dotted();
            let Some(builtin) = builtins::plant(&name) else {
                let suggestion = closest(&name, builtins::PLANTS.iter().map(|p| p.name));
                let hint = hint_for(&suggestion).unwrap_or_else(|| {
                    let names: Vec<&str> = builtins::PLANTS.iter().map(|p| p.name).collect();
                    format!("the built-in plants are {}", names.join(", "))
                });
                self.push(
                    Diagnostic::new(DiagnosticKind::UnknownBuiltin { name }, plant.builtin.span)
                        .with_hint(hint),
                );
                continue;
            };
            let mut seen: HashMap<&str, Span> = HashMap::new();
            for arg in &plant.args {
                let Some(arg_name) = &arg.name else {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownArgument {
                                function: name.clone(),
                                argument: arg.value.to_string(),
                            },
                            arg.span,
                        )
                        .with_hint("pass plant arguments by name, as in `rho = 1010`"),
                    );
                    continue;
                };
                let Some(slot) = builtin.args.iter().find(|s| s.name == arg_name.name) else {
                    let suggestion = closest(&arg_name.name, builtin.args.iter().map(|s| s.name));
                    let hint = hint_for(&suggestion).unwrap_or_else(|| {
                        let names: Vec<&str> = builtin.args.iter().map(|s| s.name).collect();
                        format!("`{name}` takes {}", names.join(", "))
                    });
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownArgument {
                                function: name.clone(),
                                argument: arg_name.name.clone(),
                            },
                            arg_name.span,
                        )
                        .with_hint(hint),
                    );
                    continue;
                };
                if let Some(first) = seen.insert(slot.name, arg_name.span) {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::DuplicateName {
                                name: slot.name.into(),
                                first,
                            },
                            arg_name.span,
                        )
                        .with_hint("give each argument once"),
                    );
                }
                if let Dim::Known(d) = self.infer(&arg.value, Scope::Values) {
                    if !d.is_compatible(slot.dimension) {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::DimensionMismatch {
                                    what: format!("the argument `{}` ({})", slot.name, slot.doc),
                                    expected: slot.dimension.to_string(),
                                    found: d.to_string(),
                                },
                                arg.value.span,
                            )
                            .with_hint(format!("`{}` is in {}", slot.name, slot.unit)),
                        );
                    }
                }
            }
            for slot in builtin.args {
                if !seen.contains_key(slot.name) {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::MissingArgument {
                                function: name.clone(),
                                argument: slot.name.into(),
                            },
                            plant.builtin.span.to(plant.span),
                        )
                        .with_hint(format!(
                            "add `{} = ...` ({}, in {})",
                            slot.name, slot.doc, slot.unit
                        )),
                    );
                }
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Bond graphs
    // -----------------------------------------------------------------------------------------

    fn bond_graph(&mut self, g: &'m BondGraph) {
        let mut local: Vec<&Ident> = g
            .elements
            .iter()
            .map(|e| &e.name)
            .chain(g.junctions.iter().map(|j| &j.name))
            .chain(g.bonds.iter().filter_map(|b| b.name.as_ref()))
            .chain(g.ports.iter().map(|p| &p.name))
            .collect();
        local.sort_by_key(|i| i.span.start);
        self.unique(local);
        for d in super::domains::check_bond_domains(g) {
            self.push(d);
        }

        for e in &g.elements {
            let domain = g.domain_of(e);
            match &e.parameter {
                None => {
                    let needs_value =
                        !e.kind.is_source() && !matches!(e.kind, ElementKind::Unknown(_));
                    if needs_value {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::MissingValue {
                                    element: e.name.name.clone(),
                                    kind: e.kind.keyword().into(),
                                },
                                e.span,
                            )
                            .with_hint(format!(
                                "write `{} {} = VALUE`",
                                e.kind.keyword(),
                                e.name
                            )),
                        );
                    }
                }
                Some(p) => {
                    if p.form == ParameterForm::Stiffness && e.kind != ElementKind::Capacitor {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::WrongItemKind {
                                    name: e.name.name.clone(),
                                    expected: "a `C` element".into(),
                                    found: format!(
                                        "{} `{}` element",
                                        article(e.kind.keyword()),
                                        e.kind.keyword()
                                    ),
                                },
                                p.span,
                            )
                            .with_hint("only a `C` takes `stiffness`; use `=` for other elements"),
                        );
                        continue;
                    }
                    match Quantity::of_element(e.kind, p.form) {
                        Some(q) => self.expect(
                            q,
                            domain,
                            &p.value,
                            p.unit.as_ref(),
                            format!("`{}`", e.name),
                            p.span,
                        ),
                        None => {
                            self.infer(&p.value, Scope::Values);
                            if let Some(u) = &p.unit {
                                self.unit(u);
                            }
                        }
                    }
                }
            }
        }

        // Bonds join existing nodes.
        let nodes: HashSet<&str> = graph_nodes(g).collect();
        for b in &g.bonds {
            for end in [&b.from, &b.to] {
                if !nodes.contains(end.name.as_str()) {
                    let hint = format!(
                        "declare `{}` as an element or junction of `{}`",
                        end, g.name
                    );
                    self.push_deferred(
                        Diagnostic::new(
                            DiagnosticKind::DanglingBond {
                                name: end.name.clone(),
                                suggestion: None,
                            },
                            end.span,
                        )
                        .with_hint(hint),
                        &end.name,
                        Pool::Nodes(g),
                    );
                }
            }
            if b.from.name == b.to.name {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::SelfBond {
                            name: b.from.name.clone(),
                        },
                        b.span,
                    )
                    .with_hint("a bond joins two different nodes"),
                );
            }
        }

        // Bond counts.
        let count = |name: &str| {
            g.bonds
                .iter()
                .filter(|b| b.from.name == name || b.to.name == name)
                .count()
        };
        for e in &g.elements {
            let n = count(&e.name.name);
            let kind = e.kind.keyword().to_string();
            if n == 0 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnbondedElement {
                            name: e.name.name.clone(),
                        },
                        e.name.span,
                    )
                    .with_hint(format!("connect it with `bond {} -> JUNCTION`", e.name)),
                );
            } else if e.kind.is_two_port() {
                if n != 2 {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::TwoPortBondCount {
                                name: e.name.name.clone(),
                                kind,
                                count: n,
                            },
                            e.name.span,
                        )
                        .with_hint("a transformer or gyrator has one bond in and one bond out"),
                    );
                } else {
                    let inward = g.bonds_of(&e.name.name).filter(|(_, into)| *into).count();
                    if inward != 1 {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::TwoPortDirection {
                                    name: e.name.name.clone(),
                                },
                                e.name.span,
                            )
                            .with_hint("point one bond into it and the other out of it"),
                        );
                    }
                }
            } else if n > 1 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::OnePortBondCount {
                            name: e.name.name.clone(),
                            kind,
                            count: n,
                        },
                        e.name.span,
                    )
                    .with_hint("join the bonds at a 0 or 1 junction and bond the element to it"),
                );
            }
        }
        for j in &g.junctions {
            let n = count(&j.name.name);
            if n == 0 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnbondedElement {
                            name: j.name.name.clone(),
                        },
                        j.name.span,
                    )
                    .with_hint("remove it, or bond elements to it"),
                );
            } else if n == 1 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::SingleBondJunction {
                            name: j.name.name.clone(),
                        },
                        j.name.span,
                    )
                    .with_hint("a junction joins at least two bonds; bond the element directly"),
                );
            }
        }

        // Ports mark existing bonds, each at most once.
        let mut used: HashMap<&str, Span> = HashMap::new();
        for p in &g.ports {
            if g.bond(&p.bond.name).is_none() {
                let names: Vec<&str> = g
                    .bonds
                    .iter()
                    .filter_map(|b| b.name.as_ref().map(|n| n.name.as_str()))
                    .collect();
                let suggestion = closest(&p.bond.name, names);
                let hint = hint_for(&suggestion)
                    .unwrap_or_else(|| "name the bond with `bond A -> B as NAME`".to_string());
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownName {
                            name: p.bond.name.clone(),
                            what: "bond".into(),
                            suggestion,
                        },
                        p.bond.span,
                    )
                    .with_hint(hint),
                );
                continue;
            }
            if let Some(first) = used.insert(p.bond.name.as_str(), p.span) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::PortUsedTwice {
                            bond: p.bond.name.clone(),
                            first,
                        },
                        p.span,
                    )
                    .with_hint("each port is a different bond"),
                );
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Chains
    // -----------------------------------------------------------------------------------------

    fn chain(&mut self, c: &'m Chain) {
        let mut unknowns: Vec<&Ident> = Vec::new();
        let domain = c.domain.map(|d| d.domain);
        for s in &c.sections {
            match &s.kind {
                SectionKind::Series(v) | SectionKind::Shunt(v) => {
                    let q = if matches!(s.kind, SectionKind::Series(_)) {
                        Quantity::Impedance
                    } else {
                        Quantity::Admittance
                    };
                    match v {
                        SectionValue::Known(e) => {
                            let owner = if q == Quantity::Impedance {
                                "the series section"
                            } else {
                                "the shunt section"
                            };
                            self.expect(q, domain, e, None, owner.into(), e.span)
                        }
                        SectionValue::Unknown(i) => unknowns.push(i),
                    }
                }
                SectionKind::Transformer(e) | SectionKind::Gyrator(e) => {
                    self.infer(e, Scope::Values);
                }
                SectionKind::SubChain(name) => {
                    if self.model.chain(&name.name).is_none() {
                        let suggestion = closest(
                            &name.name,
                            self.model.chains.iter().map(|c| c.name.name.as_str()),
                        );
                        let hint = hint_for(&suggestion)
                            .unwrap_or_else(|| format!("declare `chain {name} {{ ... }}`"));
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownName {
                                    name: name.name.clone(),
                                    what: "chain".into(),
                                    suggestion,
                                },
                                name.span,
                            )
                            .with_hint(hint),
                        );
                    }
                }
            }
        }
        self.unique(unknowns);
    }

    fn chain_cycles(&mut self) {
        let chains = &self.model.chains;
        let subs = |c: &Chain| -> Vec<usize> {
            c.sections
                .iter()
                .filter_map(|s| match &s.kind {
                    SectionKind::SubChain(n) => chains.iter().position(|c| c.name.name == n.name),
                    _ => None,
                })
                .collect()
        };
        let mut reported = vec![false; chains.len()];
        for start in 0..chains.len() {
            if reported[start] {
                continue;
            }
            // Breadth-first search from the chain's sub-chains, looking for the chain itself.
            let mut parent: Vec<Option<usize>> = vec![None; chains.len()];
            let mut queue: Vec<usize> = subs(&chains[start]);
            for &q in &queue {
                parent[q] = Some(start);
            }
            let mut k = 0;
            let mut found = false;
            while k < queue.len() {
                let node = queue[k];
                k += 1;
                if node == start {
                    found = true;
                    break;
                }
                for next in subs(&chains[node]) {
                    if parent[next].is_none() {
                        parent[next] = Some(node);
                        queue.push(next);
                    }
                }
            }
            if found {
                let mut cycle = vec![chains[start].name.name.clone()];
                let mut node = parent[start];
                let mut guard = 0;
                while let Some(n) = node {
                    if n == start || guard > chains.len() {
                        break;
                    }
                    cycle.push(chains[n].name.name.clone());
                    reported[n] = true;
                    node = parent[n];
                    guard += 1;
                }
                cycle[1..].reverse();
                cycle.push(chains[start].name.name.clone());
                reported[start] = true;
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::CyclicChain { cycle },
                        chains[start].name.span,
                    )
                    .with_hint("a chain cannot contain itself"),
                );
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Steps
    // -----------------------------------------------------------------------------------------

    fn item(&self, name: &str) -> Option<Item<'m>> {
        let m = self.model;
        m.bond_graph(name)
            .map(Item::Graph)
            .or_else(|| m.chain(name).map(Item::Chain))
    }

    fn model_names(&self) -> Vec<&'m str> {
        let m = self.model;
        m.bond_graphs
            .iter()
            .map(|g| g.name.name.as_str())
            .chain(m.chains.iter().map(|c| c.name.name.as_str()))
            .collect()
    }

    /// What a name is, in words, if it is anything at all.
    fn what_is(&self, name: &str) -> Option<String> {
        let m = self.model;
        if m.param(name).is_some() {
            return Some("a parameter".into());
        }
        if m.plant(name).is_some() {
            return Some("a plant".into());
        }
        if m.bond_graph(name).is_some() {
            return Some("a bond graph".into());
        }
        if m.chain(name).is_some() {
            return Some("a chain".into());
        }
        for g in &m.bond_graphs {
            if let Some(e) = g.element(name) {
                return Some(match e.kind {
                    ElementKind::Unknown(_) => format!("an unknown element of `{}`", g.name),
                    k => format!(
                        "{} `{}` element of `{}`",
                        article(k.keyword()),
                        k.keyword(),
                        g.name
                    ),
                });
            }
            if g.junction(name).is_some() {
                return Some(format!("a junction of `{}`", g.name));
            }
        }
        for c in &m.chains {
            if chain_unknown(c, name) {
                return Some(format!("an unknown section of `{}`", c.name));
            }
        }
        None
    }

    fn unknown_item(
        &mut self,
        ident: &Ident,
        expected: &str,
        candidates: Vec<&str>,
        extra: Option<String>,
    ) {
        match self.what_is(&ident.name) {
            Some(found) => {
                let hint =
                    extra.unwrap_or_else(|| format!("name {} {expected}", article(expected)));
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::WrongItemKind {
                            name: ident.name.clone(),
                            expected: format!("{} {expected}", article(expected)),
                            found,
                        },
                        ident.span,
                    )
                    .with_hint(hint),
                );
            }
            None => {
                let suggestion = closest_within(
                    &ident.name,
                    candidates.iter().copied(),
                    &mut self.search_budget,
                );
                let hint = hint_for(&suggestion).or(extra).unwrap_or_else(|| {
                    if candidates.is_empty() {
                        format!("this model has no {expected} yet")
                    } else {
                        format!("the candidates are {}", candidates.join(", "))
                    }
                });
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownItem {
                            name: ident.name.clone(),
                            expected: expected.into(),
                        },
                        ident.span,
                    )
                    .with_hint(hint),
                );
            }
        }
    }

    fn steps(&mut self) {
        let model = self.model;
        // Names defined by the steps so far: synthesized unknowns and `as` results.
        let mut results: Vec<&'m str> = Vec::new();
        for step in &model.steps {
            match &step.kind {
                StepKind::Derive {
                    derivation, target, ..
                } => match self.item(&target.name) {
                    Some(Item::Chain(_)) if *derivation != Derivation::TransmissionMatrix => {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::WrongItemKind {
                                    name: target.name.clone(),
                                    expected: "a bond graph".into(),
                                    found: "a chain".into(),
                                },
                                target.span,
                            )
                            .with_hint(
                                "state equations and causality come from a bond graph; \
                                        a chain gives `derive tmatrix`",
                            ),
                        );
                    }
                    Some(_) => {}
                    None => {
                        let names = self.model_names();
                        self.unknown_item(target, "bond graph or chain", names, None);
                    }
                },
                StepKind::Synthesize {
                    unknown,
                    model: target,
                    lhs,
                    rhs,
                } => {
                    let item = self.item(&target.name);
                    match item {
                        None => {
                            let names = self.model_names();
                            self.unknown_item(target, "bond graph or chain", names, None);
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
                                            | SectionKind::Shunt(SectionValue::Unknown(i)) => {
                                                Some(i.name.as_str())
                                            }
                                            _ => None,
                                        })
                                        .collect(),
                                ),
                            };
                            if !is_unknown {
                                let extra = Some(format!(
                                    "declare it in `{target}` with `unknown {unknown} impedance`"
                                ));
                                self.unknown_item(
                                    unknown,
                                    &format!("unknown element of `{target}`"),
                                    candidates,
                                    extra,
                                );
                            }
                        }
                    }
                    self.response_shape(lhs);
                    self.infer(lhs, Scope::Response(item));
                    self.infer(rhs, Scope::Response(item));
                }
                StepKind::Reduce {
                    state: true,
                    target,
                    options,
                    result,
                    ..
                } => {
                    match self.item(&target.name) {
                        Some(Item::Graph(g)) => {
                            if let Some(r) = result {
                                // The inputs of its state equations (`derive state of`): the
                                // sources and the unknown elements.
                                let inputs = g
                                    .elements
                                    .iter()
                                    .filter(|e| {
                                        matches!(
                                            e.kind,
                                            ElementKind::EffortSource
                                                | ElementKind::FlowSource
                                                | ElementKind::Unknown(_)
                                        )
                                    })
                                    .count();
                                self.state_models
                                    .insert(r.name.as_str(), (inputs, g.name.name.as_str()));
                            }
                        }
                        Some(Item::Chain(_)) => {
                            self.push(
                                Diagnostic::new(
                                    DiagnosticKind::WrongItemKind {
                                        name: target.name.clone(),
                                        expected: "a bond graph".into(),
                                        found: "a chain".into(),
                                    },
                                    target.span,
                                )
                                .with_hint(
                                    "`reduce state of` reduces the state equations of a bond \
                                     graph; a chain has none",
                                ),
                            );
                        }
                        None => {
                            let names: Vec<&str> = self
                                .model
                                .bond_graphs
                                .iter()
                                .map(|g| g.name.name.as_str())
                                .collect();
                            self.unknown_item(target, "bond graph", names, None);
                        }
                    }
                    self.step_options("reduce", builtins::REDUCE_OPTIONS, options);
                }
                StepKind::CheckPassivity { target }
                | StepKind::Expand { target }
                | StepKind::Reduce { target, .. }
                | StepKind::Realize { target, .. } => {
                    self.result_target(target, &results);
                    match &step.kind {
                        StepKind::Realize { options, .. } => {
                            self.step_options("realize", builtins::REALIZE_OPTIONS, options)
                        }
                        StepKind::Reduce { options, .. } => {
                            self.step_options("reduce", builtins::REDUCE_OPTIONS, options)
                        }
                        _ => {}
                    }
                }
                StepKind::Plot {
                    kind,
                    targets,
                    options,
                } => {
                    if *kind == PlotKind::BondGraph {
                        for t in targets {
                            match self.item(&t.name) {
                                Some(Item::Graph(_)) => {}
                                Some(Item::Chain(_)) => self.push(
                                    Diagnostic::new(
                                        DiagnosticKind::WrongItemKind {
                                            name: t.name.clone(),
                                            expected: "a bond graph".into(),
                                            found: "a chain".into(),
                                        },
                                        t.span,
                                    )
                                    .with_hint("`plot bondgraph` draws a bond graph"),
                                ),
                                None => {
                                    let names = self.model_names();
                                    self.unknown_item(t, "bond graph", names, None);
                                }
                            }
                        }
                    } else {
                        for t in targets {
                            self.result_target(t, &results);
                        }
                    }
                    self.plot_options(*kind, options);
                }
                StepKind::Simulate { scenario } => self.scenario(scenario),
                StepKind::Compare { target, reference } => {
                    self.result_target(target, &results);
                    self.reference(reference);
                }
                StepKind::Fit { file, options, .. } => self.fit_options(file, options),
            }
            if let Some(r) = step.kind.result() {
                results.push(r.name.as_str());
            }
        }
    }

    /// Checks the options of a plot against [`builtins::PLOT_OPTIONS`]: each applies to the
    /// kind, is given once, has a positive finite value (`points` an integer from 2 to
    /// [`crate::limits::MAX_FREQUENCY_POINTS`]), and a frequency range has both ends, `from` below `to`.
    fn plot_options(&mut self, kind: PlotKind, options: &[PlotClause]) {
        let bad = |option: &PlotClause, reason: String| {
            Diagnostic::new(
                DiagnosticKind::BadPlotOption {
                    option: option.word.name.clone(),
                    reason,
                },
                option.word.span.to(option.value_span),
            )
        };
        let mut seen: HashMap<builtins::PlotOption, &PlotClause> = HashMap::new();
        for o in options {
            let Some(spec) = builtins::plot_option(&o.word.name) else {
                continue;
            };
            if !spec.kinds.contains(&kind.word()) {
                let d = bad(
                    o,
                    format!("`plot {}` takes no `{}`", kind.word(), spec.name),
                )
                .with_hint(format!(
                    "`{}` applies to `plot {}`",
                    spec.name,
                    spec.kinds.join("`, `plot ")
                ));
                self.push(d);
                continue;
            }
            if seen.insert(spec.id, o).is_some() {
                self.push(bad(o, "given twice".into()));
                continue;
            }
            let value: Option<f64> = o.value.parse().ok().filter(|v: &f64| v.is_finite());
            let ok = match (spec.id, value) {
                (builtins::PlotOption::Points, Some(v)) => {
                    v.fract() == 0.0
                        && (2.0..=crate::limits::MAX_FREQUENCY_POINTS as f64).contains(&v)
                }
                (_, Some(v)) => v > 0.0,
                (_, None) => false,
            };
            if !ok {
                let want = match spec.id {
                    builtins::PlotOption::Points => {
                        format!(
                            "an integer from 2 to {}",
                            crate::limits::MAX_FREQUENCY_POINTS
                        )
                    }
                    _ => format!("a positive number ({})", spec.unit),
                };
                self.push(bad(o, format!("`{}` is not {want}", o.value)));
                seen.remove(&spec.id);
            }
        }
        let from = seen.get(&builtins::PlotOption::From).copied();
        let to = seen.get(&builtins::PlotOption::To).copied();
        if matches!(kind, PlotKind::Bode | PlotKind::Nyquist) {
            match (from, to) {
                (Some(f), None) | (None, Some(f)) => self.push(
                    bad(f, "a frequency range needs both `from` and `to`".into())
                        .with_hint("write `from LOW to HIGH` in rad/s"),
                ),
                (Some(f), Some(t)) => {
                    let (a, b): (f64, f64) = (
                        f.value.parse().unwrap_or(0.0),
                        t.value.parse().unwrap_or(0.0),
                    );
                    if a >= b {
                        self.push(bad(
                            t,
                            format!("`to {}` is not above `from {}`", t.value, f.value),
                        ));
                    }
                }
                (None, None) => {}
            }
        }
        if let Some(t) = to.filter(|_| kind == PlotKind::Step) {
            let v: f64 = t.value.parse().unwrap_or(0.0);
            if v > crate::limits::MAX_STEP_HORIZON {
                self.push(bad(
                    t,
                    format!(
                        "the time span is at most {} s",
                        crate::limits::MAX_STEP_HORIZON
                    ),
                ));
            }
        }
    }

    /// Checks that a step's target is the result of an earlier step.
    fn result_target(&mut self, target: &Ident, results: &[&'m str]) {
        if let Some(&(inputs, graph)) = self.state_models.get(target.name.as_str()) {
            if inputs != 1 && results.contains(&target.name.as_str()) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::WrongItemKind {
                            name: target.name.clone(),
                            expected: "a function of s".into(),
                            found: format!(
                                "the reduced state model of `{graph}`, which has {inputs} inputs"
                            ),
                        },
                        target.span,
                    )
                    .with_hint(
                        "only a reduced state model with one input and one output is a \
                         function of s (its transfer function); a multi-input one is a matrix \
                         of functions, which later steps do not take",
                    ),
                );
                return;
            }
        }
        // A parameter may be a function of `s` (`param Z = k/s + c`): a valid target too.
        if results.contains(&target.name.as_str()) || self.model.param(&target.name).is_some() {
            return;
        }
        let later = self
            .model
            .steps
            .iter()
            .any(|s| s.kind.result().is_some_and(|r| r.name == target.name));
        let extra = if later {
            Some(format!(
                "`{target}` is made by a later step: move this step after it"
            ))
        } else if self
            .what_is(&target.name)
            .is_some_and(|w| w.starts_with("an unknown"))
        {
            Some(format!(
                "synthesize `{target}` first, with `synthesize {target} in MODEL such that ...`"
            ))
        } else {
            None
        };
        if later || extra.is_some() {
            self.push(
                Diagnostic::new(
                    DiagnosticKind::UnknownItem {
                        name: target.name.clone(),
                        expected: "result of an earlier step".into(),
                    },
                    target.span,
                )
                .with_hint(extra.unwrap_or_default()),
            );
            return;
        }
        self.unknown_item(target, "result of an earlier step", results.to_vec(), None);
    }

    /// Checks a `fit` statement's file name and options: `order` and `tol` exclude each other,
    /// no option is repeated, the order is between 1 and [`crate::limits::MAX_FIT_ORDER`], the
    /// tolerance is a positive number below 1.
    fn fit_options(&mut self, file: &DataFile, options: &[FitOption]) {
        if file.path.trim().is_empty() {
            self.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: "the data file".into(),
                        found: file.path.clone(),
                        expected: "a file name".into(),
                    },
                    file.span,
                )
                .with_hint("write the data file's path relative to the model file, as in `from \"strut.csv\"`"),
            );
        }
        let mut seen: Vec<&FitOption> = Vec::new();
        for option in options {
            let clash = seen.iter().find(|o| {
                o.kind.keyword() == option.kind.keyword()
                    || matches!(
                        (&o.kind, &option.kind),
                        (FitOptionKind::Order(_), FitOptionKind::Tolerance(_))
                            | (FitOptionKind::Tolerance(_), FitOptionKind::Order(_))
                    )
            });
            if let Some(first) = clash {
                let hint = if first.kind.keyword() == option.kind.keyword() {
                    "remove one of them".to_string()
                } else {
                    "give the number of poles (`order N`) or an error target (`tol E`), not both"
                        .to_string()
                };
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::ConflictingOption {
                            option: option.kind.keyword().into(),
                            with: first.kind.keyword().into(),
                            first: first.span,
                        },
                        option.span,
                    )
                    .with_hint(hint),
                );
                continue;
            }
            seen.push(option);
            match &option.kind {
                FitOptionKind::Order(n) => {
                    if *n == 0 || *n as usize > crate::limits::MAX_FIT_ORDER {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::InvalidValue {
                                    what: "the fit order".into(),
                                    found: n.to_string(),
                                    expected: format!(
                                        "between 1 and {} (`cauer::limits::MAX_FIT_ORDER`)",
                                        crate::limits::MAX_FIT_ORDER
                                    ),
                                },
                                option.span,
                            )
                            .with_hint("the order is the number of poles of the fitted model"),
                        );
                    }
                }
                FitOptionKind::Tolerance(text) => {
                    // The literal is read as the runner reads it, the nearest `f64`.
                    let ok = text
                        .parse::<f64>()
                        .is_ok_and(|t| t.is_finite() && t > 0.0 && t < 1.0);
                    if !ok {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::InvalidValue {
                                    what: "the fit tolerance".into(),
                                    found: text.clone(),
                                    expected: "a positive number below 1".into(),
                                },
                                option.span,
                            )
                            .with_hint(
                                "the tolerance is the relative rms error to reach, such as \
                                 `tol 1e-3`",
                            ),
                        );
                    }
                }
                FitOptionKind::Passive => {}
            }
        }
    }

    /// Checks the named options of a step (`realize Z kt = 100`, `reduce Z to order 2
    /// stable_part = 1`) against the step's table: each name known, a word option one of its
    /// words, a number of the option's dimension.
    fn step_options(
        &mut self,
        keyword: &str,
        table: &'static [builtins::StepOption],
        options: &[Argument],
    ) {
        for o in options {
            let Some(name) = &o.name else { continue };
            let Some(option) = table.iter().find(|t| t.name == name.name) else {
                let suggestion = closest(&name.name, table.iter().map(|o| o.name));
                let list: Vec<String> = table
                    .iter()
                    .map(|o| format!("`{} = ...` ({})", o.name, o.doc))
                    .collect();
                let fixed = if keyword == "realize" {
                    "`form`, `domain`, "
                } else {
                    "`method`, "
                };
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownArgument {
                            function: keyword.into(),
                            argument: name.name.clone(),
                        },
                        name.span,
                    )
                    .with_hint(hint_for(&suggestion).unwrap_or_else(|| {
                        format!("`{keyword}` takes {fixed}{} and `as`", list.join(", "))
                    })),
                );
                continue;
            };
            if !option.words.is_empty() {
                let word = match &o.value.kind {
                    ExprKind::Name(path) => Some(path.dotted()),
                    _ => None,
                };
                if !word.as_deref().is_some_and(|w| option.words.contains(&w)) {
                    let found = word.unwrap_or_else(|| "an expression".into());
                    let hint = match closest(&found, option.words.iter().copied()) {
                        Some(s) => format!("did you mean `{s}`?"),
                        None => format!("choose one of {}", option.words.join(", ")),
                    };
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownOption {
                                what: format!("value of `{}`", option.name),
                                found,
                                expected: option.words.iter().map(|w| w.to_string()).collect(),
                            },
                            o.value.span,
                        )
                        .with_hint(hint),
                    );
                }
                continue;
            }
            if mentions_s(&o.value) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::DimensionMismatch {
                            what: format!("the option `{name}`"),
                            expected: format!("a constant of dimension {}", option.dimension),
                            found: "a function of `s`".into(),
                        },
                        o.value.span,
                    )
                    .with_hint(format!("`{name}` is a number, not a function of `s`")),
                );
                continue;
            }
            if let Dim::Known(d) = self.infer(&o.value, Scope::Values) {
                if !d.is_compatible(option.dimension) {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::DimensionMismatch {
                                what: format!("the option `{name}`"),
                                expected: option.dimension.to_string(),
                                found: d.to_string(),
                            },
                            o.value.span,
                        )
                        .with_hint(if option.unit.is_empty() {
                            format!("`{name}` is a pure number")
                        } else {
                            format!("`{name}` is in {}", option.unit)
                        }),
                    );
                }
            }
        }
    }

    /// The response of a `synthesize` step is a ratio of two signals, `flow(X)/effort(Y)`,
    /// `effort(X)/flow(Y)`, or a ratio of two flows or two efforts across the ports.
    fn response_shape(&mut self, lhs: &Expr) {
        let signal = |e: &Expr| match &e.kind {
            ExprKind::Call { callee, args } => {
                matches!(callee.dotted().as_str(), "flow" | "effort")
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
            self.push(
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
    }

    fn reference(&mut self, reference: &Path) {
        let parts: Vec<&str> = reference.parts.iter().map(|p| p.name.as_str()).collect();
        if let ["report", key] = parts.as_slice() {
            if crate::published::reference(key).is_some() {
                return;
            }
        }
        let written = reference.dotted();
        let key = parts.last().copied().unwrap_or("");
        let suggestion = closest(key, crate::published::keys()).map(|k| format!("report.{k}"));
        let keys: Vec<String> = crate::published::keys()
            .iter()
            .map(|k| format!("report.{k}"))
            .collect();
        self.push(
            Diagnostic::new(
                DiagnosticKind::UnknownName {
                    name: written,
                    what: "published reference".into(),
                    suggestion: suggestion.clone(),
                },
                reference.span,
            )
            .with_hint(
                hint_for(&suggestion)
                    .unwrap_or_else(|| format!("the references are {}", keys.join(", "))),
            ),
        );
    }

    fn scenario(&mut self, scenario: &Ident) {
        if builtins::scenario(&scenario.name).is_some() {
            return;
        }
        let suggestion = closest(&scenario.name, builtins::SCENARIOS.iter().map(|s| s.name));
        let names: Vec<&str> = builtins::SCENARIOS.iter().map(|s| s.name).collect();
        self.push(
            Diagnostic::new(
                DiagnosticKind::UnknownName {
                    name: scenario.name.clone(),
                    what: "scenario".into(),
                    suggestion: suggestion.clone(),
                },
                scenario.span,
            )
            .with_hint(
                hint_for(&suggestion)
                    .unwrap_or_else(|| format!("the scenarios are {}", names.join(", "))),
            ),
        );
    }
}

/// The indefinite article for a word or element keyword as it is read aloud (`an R`, `a C`,
/// `an unknown`).
fn article(word: &str) -> &'static str {
    let w = word.trim_start_matches('`');
    let spelled_vowel = ["R", "I", "Se", "Sf", "MTF", "MGY", "F", "S"];
    if spelled_vowel
        .iter()
        .any(|k| w == *k || w.starts_with(&format!("{k}`")))
        || w.starts_with(['a', 'e', 'i', 'o', 'u'])
    {
        "an"
    } else {
        "a"
    }
}

/// Whether `name` is an unknown section of chain `c`.
fn chain_unknown(c: &Chain, name: &str) -> bool {
    c.sections.iter().any(|s| {
        matches!(&s.kind, SectionKind::Series(SectionValue::Unknown(i))
            | SectionKind::Shunt(SectionValue::Unknown(i)) if i.name == name)
    })
}

/// The simple (undotted) names in `expr`, outside call argument names.
fn simple_names<'e>(expr: &'e Expr, out: &mut Vec<&'e Ident>) {
    match &expr.kind {
        ExprKind::Number(_) => {}
        ExprKind::Name(p) => {
            if p.is_simple() {
                out.extend(p.parts.first());
            }
        }
        ExprKind::Unary { operand, .. } => simple_names(operand, out),
        ExprKind::Binary { lhs, rhs, .. } => {
            simple_names(lhs, out);
            simple_names(rhs, out);
        }
        ExprKind::Call { args, .. } => {
            for a in args {
                simple_names(&a.value, out);
            }
        }
    }
}

/// The exact value of a numeric literal, possibly negated (`4`, `1e30`, `-2.5`).
fn rational_literal(expr: &Expr) -> Option<Rational> {
    match &expr.kind {
        ExprKind::Number(t) => crate::number::parse_decimal(t).ok(),
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => rational_literal(operand).map(|n| -n),
        _ => None,
    }
}

/// The value of an integer literal, possibly negated (`2`, `-1`).
fn integer_literal(expr: &Expr) -> Option<i32> {
    match &expr.kind {
        ExprKind::Number(t) => t.parse::<i32>().ok(),
        ExprKind::Unary {
            op: UnaryOp::Neg,
            operand,
        } => integer_literal(operand).map(|n| -n),
        _ => None,
    }
}

/// Whether an expression mentions the Laplace variable `s`.
fn mentions_s(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Name(p) => p.dotted() == "s",
        ExprKind::Unary { operand, .. } => mentions_s(operand),
        ExprKind::Binary { lhs, rhs, .. } => mentions_s(lhs) || mentions_s(rhs),
        ExprKind::Call { args, .. } => args.iter().any(|a| mentions_s(&a.value)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::parse;

    fn codes(src: &str) -> Vec<&'static str> {
        let parsed = parse(src);
        assert!(parsed.diagnostics.is_empty(), "{:?}", parsed.diagnostics);
        check(&parsed.model.unwrap())
            .iter()
            .map(|d| d.code())
            .collect()
    }

    #[test]
    fn a_well_formed_model_has_no_diagnostic() {
        let src = "cauer 1\nparam J = 2 kg*m^2\nparam B = 3 N*m*s/rad\n\
                   bondgraph g domain rotational {\n Se T\n 1 w\n I i = J\n R r = B\n \
                   bond T -> w ; bond w -> i ; bond w -> r\n}\n\
                   chain c domain rotational { series B + J*s ; shunt unknown Y }\n\
                   derive tmatrix of c\n";
        assert_eq!(codes(src), Vec::<&str>::new());
    }

    #[test]
    fn literals_adapt_and_names_are_checked() {
        // A literal in a sum or product adapts to its place: no diagnostic.
        let ok = "cauer 1\nchain c domain translational { series 2 + 3*s ; shunt 1/(4*s) }\n";
        assert_eq!(codes(ok), Vec::<&str>::new());
        // Names with units are checked: an inertia is not a translational impedance.
        let bad = "cauer 1\nparam J = 2 kg*m^2\nchain c domain translational { series J*s }\n";
        assert_eq!(codes(bad), ["E051"]);
        // A sum of a damper and an inertia does not add up.
        let sum = "cauer 1\nparam J = 2 kg*m^2\nparam B = 3 N*m*s/rad\nparam x = J + B\n";
        assert_eq!(codes(sum), ["E052"]);
    }

    #[test]
    fn the_radian_does_not_decide_compatibility() {
        // A damper written without the radian, and an inertia in kg*m^2, are accepted in the
        // rotational domain (see the module docs of `units`).
        let src = "cauer 1\nparam B = 3 N*m*s\nparam J = 2 kg*m^2\n\
                   chain c domain rotational { series B + J*s }\n";
        assert_eq!(codes(src), Vec::<&str>::new());
    }

    #[test]
    fn parameters_may_come_in_any_order() {
        let src = "cauer 1\nparam a = b*2\nparam b = 3 N\n\
                   bondgraph g domain translational { Se F = a ; 1 v ; R r = 1 ; \
                   bond F -> v ; bond v -> r }\n";
        assert_eq!(codes(src), Vec::<&str>::new());
        let src = "cauer 1\nparam a = b\nparam b = 3 N\n\
                   bondgraph g domain translational { Sf F = a ; 1 v ; R r = 1 ; \
                   bond F -> v ; bond v -> r }\n";
        // `a` is a force through `b`, given to a flow source.
        assert_eq!(codes(src), ["E051"]);
    }

    #[test]
    fn steps_see_only_earlier_results() {
        let src = "cauer 1\nchain c domain rotational { shunt unknown Y ; series 1 }\n\
                   expand Y\nsynthesize Y in c such that flow(port2)/effort(port2) = 1\n\
                   reduce Y to order 1 as Yr\nplot bode Y Yr\n";
        assert_eq!(codes(src), ["E022"]);
    }

    #[test]
    fn articles_read_aloud() {
        assert_eq!(article("R"), "an");
        assert_eq!(article("C"), "a");
        assert_eq!(article("unknown element"), "an");
        assert_eq!(article("bond graph"), "a");
    }
}
