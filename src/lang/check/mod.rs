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

mod dims;
mod graphs;

/// The dimension of an expression as far as it can be inferred.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dim {
    /// A pure number, which adapts to what it is added to.
    Free,
    /// A literal times `s^k` (`k` not zero): `s`, `2*s`, `s^2/3`. It adapts like a number
    /// (`shunt s` and `shunt 2*s` alike), and takes the dimension `(1/s)^k` in a product with a
    /// name that has one (`Jm*s`).
    Laplace(i32),
    /// A definite dimension.
    Known(Dimension),
    /// Not inferable (a call, a non-literal exponent, an error already reported).
    Opaque,
}

/// Where an expression appears, which decides what its names may refer to.
#[derive(Clone, Copy)]
pub(crate) enum Scope<'m> {
    /// Parameters, plant outputs, `s` and `inf`.
    Values,
    /// A step expression of `synthesize`: also the built-in functions, whose item arguments
    /// name nodes and bonds of the given model.
    Response(Option<Item<'m>>),
}

/// A bond graph or a chain.
#[derive(Clone, Copy)]
pub(crate) enum Item<'m> {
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
    checker.declarations();
    checker.finish()
}

impl<'m> Checker<'m> {
    /// The diagnostics in source order, with the put-off "did you mean" searches made for those
    /// shown (see [`check`]).
    pub(crate) fn finish(self) -> Vec<Diagnostic> {
        let model = self.model;
        let checker = self;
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
    checker.declarations();
    model
        .params
        .iter()
        .filter_map(|p| match checker.param_dims.get(p.name.name.as_str()) {
            Some(Dim::Known(d)) => Some((p.name.name.clone(), *d)),
            _ => None,
        })
        .collect()
}

/// The checker's state: the model, the diagnostics so far, the inferred dimensions. The
/// declarations are checked here; each statement's check (`crate::model::statements`) adds
/// its own diagnostics through the `pub(crate)` methods.
pub(crate) struct Checker<'m> {
    pub(crate) model: &'m Model,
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
    pub(crate) state_models: HashMap<&'m str, (usize, &'m str)>,
    /// Root causes already reported, so that one cause gives one error (a graph without ports
    /// is reported at its first signal, not at every one).
    reported: HashSet<String>,
    /// The parameters whose value depends on `s`, directly or through other parameters
    /// (`param r = 2*s`), for the sections that need a constant (`tf r`).
    pub(crate) s_params: HashSet<&'m str>,
}

pub(crate) fn hint_for(suggestion: &Option<String>) -> Option<String> {
    suggestion.as_ref().map(|s| format!("did you mean `{s}`?"))
}

impl<'m> Checker<'m> {
    pub(crate) fn new(model: &'m Model) -> Checker<'m> {
        Checker {
            model,
            diagnostics: Vec::new(),
            param_dims: HashMap::new(),
            deferred: Vec::new(),
            search_budget: crate::limits::MAX_SUGGESTION_WORK,
            param_set: model.params.iter().map(|p| p.name.name.as_str()).collect(),
            state_models: HashMap::new(),
            reported: HashSet::new(),
            s_params: s_parameters(model),
        }
    }

    /// Whether the root cause `key` is reported for the first time (and marks it reported).
    pub(crate) fn first_report(&mut self, key: String) -> bool {
        self.reported.insert(key)
    }

    pub(crate) fn push(&mut self, d: Diagnostic) {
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

    /// Checks the header, the names, parameters, plants, bond graphs and chains: everything
    /// but the steps.
    pub(crate) fn declarations(&mut self) {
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
                StepKind::Reduce { result, .. }
                | StepKind::Realize { result, .. }
                | StepKind::RealizeTwoPort { result, .. } => result.as_ref(),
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
    // Steps
    // -----------------------------------------------------------------------------------------

    pub(crate) fn item(&self, name: &str) -> Option<Item<'m>> {
        let m = self.model;
        m.bond_graph(name)
            .map(Item::Graph)
            .or_else(|| m.chain(name).map(Item::Chain))
    }

    /// An entry of a chain or two-port bond graph as a function (`z11 of ladder`): the entry
    /// must be one of a two-port form's names and the item a chain or a bond graph with two
    /// ports.
    fn entry_target(&mut self, entry: &crate::lang::ast::EntryRef<'_>) {
        if crate::twoport::Form::entry(entry.entry).is_none() {
            let names = crate::twoport::Form::all_entry_names();
            let hint = match closest(entry.entry, names.iter().copied()) {
                Some(c) => format!("did you mean `{c}`?"),
                None => "the entries are A B C D (transmission), z11..z22, y11..y22, h11..h22 and g11..g22".into(),
            };
            self.push(
                Diagnostic::new(
                    DiagnosticKind::InvalidValue {
                        what: "a two-port entry".into(),
                        found: entry.entry.to_string(),
                        expected: "A, B, C, D, z11..z22, y11..y22, h11..h22 or g11..g22".into(),
                    },
                    entry.entry_span,
                )
                .with_hint(hint),
            );
        }
        let of = Ident {
            name: entry.of.to_string(),
            span: entry.of_span,
        };
        let unknown = match self.item(entry.of) {
            Some(Item::Chain(c)) => first_unknown_section(self.model, c, 0, &mut HashSet::new()),
            Some(Item::Graph(g)) => g
                .elements
                .iter()
                .find(|e| matches!(e.kind, ElementKind::Unknown(_)))
                .map(|e| e.name.name.clone()),
            None => None,
        };
        if let Some(u) = unknown {
            self.push(
                Diagnostic::new(
                    DiagnosticKind::WrongItemKind {
                        name: of.name.clone(),
                        expected: "a two-port of known elements".into(),
                        found: format!("a two-port with the unknown `{u}`"),
                    },
                    of.span,
                )
                .with_hint(format!(
                    "an entry with the unknown `{u}` in it is not a function of s; synthesize `{u}` and use the result, or write the chain with known values"
                )),
            );
            return;
        }
        match self.item(entry.of) {
            Some(Item::Chain(_)) => {}
            Some(Item::Graph(g)) if g.ports.len() == 2 => {}
            Some(Item::Graph(g)) => {
                let found = format!("a bond graph with {} port(s)", g.ports.len());
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::WrongItemKind {
                            name: of.name.clone(),
                            expected: "a chain or a two-port bond graph".into(),
                            found,
                        },
                        of.span,
                    )
                    .with_hint(
                        "a two-port entry needs two ports: mark them in the graph with \
                         `port p1 = BOND` and `port p2 = BOND`",
                    ),
                );
            }
            None => {
                let names = self.model_names();
                self.unknown_item(&of, "chain or bond graph", names, None);
            }
        }
    }

    pub(crate) fn model_names(&self) -> Vec<&'m str> {
        let m = self.model;
        m.bond_graphs
            .iter()
            .map(|g| g.name.name.as_str())
            .chain(m.chains.iter().map(|c| c.name.name.as_str()))
            .collect()
    }

    /// What a name is, in words, if it is anything at all.
    pub(crate) fn what_is(&self, name: &str) -> Option<String> {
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

    pub(crate) fn unknown_item(
        &mut self,
        ident: &Ident,
        expected: &str,
        candidates: Vec<&str>,
        extra: Option<String>,
    ) {
        // A declaration that did not parse is reported where it is; its uses are not.
        if self.model.broken.contains(&ident.name) {
            return;
        }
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

    /// Checks that a step's target is the result of an earlier step.
    pub(crate) fn result_target(&mut self, target: &Ident, results: &[&'m str]) {
        if let Some(entry) = target.entry_ref() {
            self.entry_target(&entry);
            return;
        }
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

    /// Checks the named options of a step (`realize Z kt = 100`, `reduce Z to order 2
    /// stable_part = 1`) against the step's table: each name known, a word option one of its
    /// words, a number of the option's dimension.
    pub(crate) fn step_options(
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
                let fixed = match keyword {
                    "realize" => "`form`, `domain`, ",
                    "realize two_port" => "`domain`, ",
                    _ => "`method`, ",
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
                    let mut diagnostic = Diagnostic::new(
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
                    });
                    for (at, text) in self.declared_here(&o.value) {
                        diagnostic = diagnostic.with_label(at, text);
                    }
                    self.push(diagnostic);
                }
            }
        }
    }
}

impl Checker<'_> {
    /// The value of an expression that is a numeric literal (possibly negated) or a parameter
    /// standing for one, following up to 16 parameters (`param R = 50`, `source = R`).
    pub(crate) fn literal_value(&self, expr: &Expr) -> Option<Rational> {
        let mut value = expr;
        for _ in 0..16 {
            match &value.kind {
                ExprKind::Name(p) => match self.model.param(&p.dotted()) {
                    Some(param) if param.binding == crate::lang::ast::Binding::Equals => {
                        value = &param.value
                    }
                    _ => return None,
                },
                _ => break,
            }
        }
        rational_literal(value)
    }
}

/// The indefinite article for a word or element keyword as it is read aloud (`an R`, `a C`,
/// `an unknown`).
pub(crate) fn article(word: &str) -> &'static str {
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
pub(crate) fn chain_unknown(c: &Chain, name: &str) -> bool {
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

/// The parameters whose value depends on `s` (`param r = 2*s`, `param q = r + 1`), in one pass
/// in declaration order (a parameter names only those before it) and a second one for the rest.
fn s_parameters(model: &Model) -> HashSet<&str> {
    let mut set: HashSet<&str> = HashSet::new();
    for _ in 0..2 {
        for p in &model.params {
            if p.binding == crate::lang::ast::Binding::Equals && depends_on_s(&p.value, &set) {
                set.insert(p.name.name.as_str());
            }
        }
    }
    set
}

/// Whether an expression mentions `s`, or a parameter of `s_params` (which depend on `s`).
pub(crate) fn depends_on_s(e: &Expr, s_params: &HashSet<&str>) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Name(p) => {
            let name = p.dotted();
            name == "s" || s_params.contains(name.as_str())
        }
        ExprKind::Unary { operand, .. } => depends_on_s(operand, s_params),
        ExprKind::Binary { lhs, rhs, .. } => {
            depends_on_s(lhs, s_params) || depends_on_s(rhs, s_params)
        }
        ExprKind::Call { callee, args } => {
            is_value_call(callee) || args.iter().any(|a| depends_on_s(&a.value, s_params))
        }
    }
}

/// Whether an expression mentions the Laplace variable `s`.
fn mentions_s(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Name(p) => p.dotted() == "s",
        ExprKind::Unary { operand, .. } => mentions_s(operand),
        ExprKind::Binary { lhs, rhs, .. } => mentions_s(lhs) || mentions_s(rhs),
        ExprKind::Call { callee, args } => {
            is_value_call(callee) || args.iter().any(|a| mentions_s(&a.value))
        }
    }
}

/// Whether `callee` is a built-in function of `s` of its own (a filter prototype).
fn is_value_call(callee: &crate::lang::ast::Path) -> bool {
    crate::lang::builtins::function(&callee.dotted()).is_some_and(|f| f.value)
}

/// The first unknown section of a chain or of the chains it cascades (a cycle of sub-chains is
/// the graphs check's error). Each chain is searched once (`seen`), so sub-chains that cascade
/// each other twice over are linear, not exponential; the depth bound only stops the search.
fn first_unknown_section<'m>(
    model: &'m Model,
    chain: &'m Chain,
    depth: usize,
    seen: &mut HashSet<&'m str>,
) -> Option<String> {
    if depth > 64 || !seen.insert(chain.name.name.as_str()) {
        return None;
    }
    chain.sections.iter().find_map(|s| match &s.kind {
        SectionKind::Series(SectionValue::Unknown(u))
        | SectionKind::Shunt(SectionValue::Unknown(u)) => Some(u.name.clone()),
        SectionKind::SubChain(name) => model
            .chain(&name.name)
            .and_then(|c| first_unknown_section(model, c, depth + 1, seen)),
        _ => None,
    })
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
    fn polynomials_in_s_with_literal_coefficients_adapt_with_or_without_a_unit() {
        // One rule for `s` and literals: a ratio of polynomials in `s` with number coefficients
        // adapts to its unit, written or not.
        let with_unit = "cauer 1\nparam Z1 = (s^2 + s + 1)/(s^2 + s + 4) Ohm\n";
        assert_eq!(codes(with_unit), Vec::<&str>::new());
        let without = "cauer 1\nparam Z1 = (s^2 + s + 1)/(s^2 + s + 4)\n";
        assert_eq!(codes(without), Vec::<&str>::new());
        // `s` alone and `2*s` alike.
        let bare = "cauer 1\nchain c domain translational { shunt s ; series 2*s }\n";
        assert_eq!(codes(bare), Vec::<&str>::new());
        // Next to a name with a unit, `s` is 1/s: an inertia times s is no translational
        // impedance, and a damper plus an inerter-times-s adds up.
        let bad = "cauer 1\nparam J = 2 kg*m^2\nchain c domain translational { series J*s }\n";
        assert_eq!(codes(bad), ["E051"]);
        let ok = "cauer 1\nparam b = 2 kg\nparam c = 3 N*s/m\n\
                  chain q domain translational { series c + b*s }\n";
        assert_eq!(codes(ok), Vec::<&str>::new());
        // The same rule without a unit: a damper plus an inerter times s^2 does not add up.
        let mixed = "cauer 1\nparam b = 2 kg\nparam c = 3 N*s/m\nparam x = c + b*s^2\n";
        assert_eq!(codes(mixed), ["E052"]);
        // A strut's impedance, written without a unit, is checked and has its dimension.
        let strut = "cauer 1\nparam k = 5 N/m\nparam c = 4 N*s/m\nparam b = 2 kg\n\
                     param Z = k/s + 1/(1/c + 1/(b*s))\n";
        assert_eq!(codes(strut), Vec::<&str>::new());
    }

    #[test]
    fn a_transformer_ratio_is_a_constant() {
        let bad = "cauer 1\nchain c {\n  series 1\n  tf s\n  gy 2*s\n}\n";
        assert_eq!(codes(bad), ["E056", "E056"]);
        let ok = "cauer 1\nparam n = 3\nchain c {\n  series 1\n  tf n\n  gy 2\n}\n";
        assert_eq!(codes(ok), Vec::<&str>::new());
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
    fn articles_read_aloud() {
        assert_eq!(article("R"), "an");
        assert_eq!(article("C"), "a");
        assert_eq!(article("unknown element"), "an");
        assert_eq!(article("bond graph"), "a");
    }
}
