//! The symbol index of a model: every declared name with the place it is declared, and every
//! place a name is written, resolved to its declaration.
//!
//! Scopes follow the checker's rules: parameters, plants, bond graphs, chains and the results
//! of steps are global; the elements, junctions, bonds and ports of a bond graph are local to
//! it, as are the unknowns of a chain. The signals of a `synthesize` response (`flow(body)`)
//! name the items of the model the step synthesizes in. A `synthesize Y` step makes no new
//! name: its result is the unknown element `Y` itself, so going to the definition of `Y` in a
//! later step goes to `unknown Y`. A name the index cannot resolve has no occurrence (the
//! checker reports it).

use crate::lang::ast::{
    Argument, Expr, ExprKind, Model, SectionKind, SectionValue, Span, Step, StepKind,
};
use serde::Serialize;
use std::collections::HashMap;

/// What kind of item a symbol is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SymbolKind {
    /// The `model NAME` declaration.
    Model,
    /// A `param`.
    Parameter,
    /// A `plant`.
    Plant,
    /// A `bondgraph` block.
    BondGraph,
    /// A `chain` block.
    Chain,
    /// An element of a bond graph (`R Rm = B1`), unknowns included.
    Element,
    /// A `0` or `1` junction.
    Junction,
    /// A named bond (`bond a -> b as NAME`).
    Bond,
    /// A `port`.
    Port,
    /// The unknown of a chain section (`shunt unknown Y`).
    Unknown,
    /// The named result of a step (`as Zr`, a `fit`'s data set).
    Result,
}

impl SymbolKind {
    /// The kind in words, for hover texts.
    pub fn describe(self) -> &'static str {
        match self {
            SymbolKind::Model => "model",
            SymbolKind::Parameter => "parameter",
            SymbolKind::Plant => "plant",
            SymbolKind::BondGraph => "bond graph",
            SymbolKind::Chain => "chain",
            SymbolKind::Element => "element",
            SymbolKind::Junction => "junction",
            SymbolKind::Bond => "bond",
            SymbolKind::Port => "port",
            SymbolKind::Unknown => "unknown",
            SymbolKind::Result => "step result",
        }
    }
}

/// A declared name.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Symbol {
    /// The name.
    pub name: String,
    /// What it is.
    pub kind: SymbolKind,
    /// Where the name is written in its declaration.
    pub name_span: Span,
    /// The whole declaring statement (or block).
    pub span: Span,
    /// The bond graph or chain it is local to, `None` for a global name.
    pub scope: Option<String>,
    /// The index of the step that makes it, for a step result.
    pub step: Option<usize>,
}

/// One place a name is written: its declaration or a use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Occurrence {
    /// The bytes of the name.
    pub span: Span,
    /// The symbol it names (an index into [`SymbolIndex::symbols`]).
    pub symbol: usize,
    /// Whether this is the declaration.
    pub is_declaration: bool,
}

/// Every symbol of a model and every occurrence of one, sorted by position.
#[derive(Clone, Debug, Default, Serialize)]
pub struct SymbolIndex {
    /// The symbols in source order of their declarations.
    pub symbols: Vec<Symbol>,
    /// The occurrences, sorted by start.
    pub occurrences: Vec<Occurrence>,
}

impl SymbolIndex {
    /// The index of `model`.
    pub fn new(model: &Model) -> SymbolIndex {
        let mut b = Builder::default();
        b.build(model);
        let mut index = SymbolIndex {
            symbols: b.symbols,
            occurrences: b.occurrences,
        };
        index
            .occurrences
            .sort_by_key(|o| (o.span.start, !o.is_declaration));
        index
    }

    /// The occurrence under byte `offset` (a cursor just after a name is on it).
    pub fn at(&self, offset: usize) -> Option<&Occurrence> {
        let k = self.occurrences.partition_point(|o| o.span.start <= offset);
        self.occurrences[..k]
            .iter()
            .rev()
            .take(4)
            .find(|o| o.span.start <= offset && offset <= o.span.end)
    }

    /// The symbol named at `offset`.
    pub fn symbol_at(&self, offset: usize) -> Option<&Symbol> {
        self.at(offset).map(|o| &self.symbols[o.symbol])
    }

    /// The declaration of the name at `offset`.
    pub fn definition(&self, offset: usize) -> Option<Span> {
        self.symbol_at(offset).map(|s| s.name_span)
    }

    /// Every occurrence of the symbol named at `offset`, in source order, with or without its
    /// declaration.
    pub fn references(&self, offset: usize, include_declaration: bool) -> Vec<Span> {
        let Some(o) = self.at(offset) else {
            return Vec::new();
        };
        self.occurrences
            .iter()
            .filter(|x| x.symbol == o.symbol && (include_declaration || !x.is_declaration))
            .map(|x| x.span)
            .collect()
    }

    /// The symbols visible at a place: the global ones and those local to `scope`.
    pub fn visible<'a>(&'a self, scope: Option<&'a str>) -> impl Iterator<Item = &'a Symbol> {
        self.symbols
            .iter()
            .filter(move |s| s.scope.is_none() || s.scope.as_deref() == scope)
    }
}

#[derive(Default)]
struct Builder {
    symbols: Vec<Symbol>,
    occurrences: Vec<Occurrence>,
    /// (scope, name) -> symbol; the global scope is "".
    names: HashMap<(String, String), usize>,
}

impl Builder {
    fn declare(
        &mut self,
        kind: SymbolKind,
        name: &crate::lang::Ident,
        span: Span,
        scope: Option<&str>,
        step: Option<usize>,
    ) -> usize {
        let k = self.symbols.len();
        self.symbols.push(Symbol {
            name: name.name.clone(),
            kind,
            name_span: name.span,
            span,
            scope: scope.map(str::to_string),
            step,
        });
        self.occurrences.push(Occurrence {
            span: name.span,
            symbol: k,
            is_declaration: true,
        });
        // The first declaration wins, as the checker reports the second.
        self.names
            .entry((scope.unwrap_or("").to_string(), name.name.clone()))
            .or_insert(k);
        k
    }

    fn lookup(&self, scope: Option<&str>, name: &str) -> Option<usize> {
        scope
            .and_then(|s| self.names.get(&(s.to_string(), name.to_string())))
            .or_else(|| self.names.get(&(String::new(), name.to_string())))
            .copied()
    }

    fn use_name(&mut self, scope: Option<&str>, name: &crate::lang::Ident) {
        if let Some(k) = self.lookup(scope, &name.name) {
            self.occurrences.push(Occurrence {
                span: name.span,
                symbol: k,
                is_declaration: false,
            });
        }
    }

    /// The names of an expression; `signals` is the model whose items the arguments of
    /// `flow(X)`, `effort(X)` and `flow_out(X)` name.
    fn expr(&mut self, scope: Option<&str>, e: &Expr, signals: Option<&str>) {
        match &e.kind {
            ExprKind::Number(_) => {}
            ExprKind::Name(path) => {
                if let Some(first) = path.parts.first() {
                    self.use_name(scope, first);
                }
            }
            ExprKind::Unary { operand, .. } => self.expr(scope, operand, signals),
            ExprKind::Binary { lhs, rhs, .. } => {
                self.expr(scope, lhs, signals);
                self.expr(scope, rhs, signals);
            }
            ExprKind::Call { callee, args } => {
                let signal = matches!(callee.dotted().as_str(), "flow" | "effort" | "flow_out");
                let inner = if signal { signals.or(scope) } else { scope };
                for Argument { value, .. } in args {
                    self.expr(inner, value, signals);
                }
            }
        }
    }

    fn build(&mut self, model: &Model) {
        if let Some(d) = &model.declaration {
            self.declare(SymbolKind::Model, &d.name, d.span, None, None);
        }
        for p in &model.params {
            self.declare(SymbolKind::Parameter, &p.name, p.span, None, None);
        }
        for p in &model.plants {
            self.declare(SymbolKind::Plant, &p.name, p.span, None, None);
        }
        for g in &model.bond_graphs {
            self.declare(SymbolKind::BondGraph, &g.name, g.span, None, None);
        }
        for c in &model.chains {
            self.declare(SymbolKind::Chain, &c.name, c.span, None, None);
        }
        // Local declarations before any use, so that a bond may name an element declared
        // after it.
        for g in &model.bond_graphs {
            let scope = Some(g.name.name.as_str());
            for e in &g.elements {
                self.declare(SymbolKind::Element, &e.name, e.span, scope, None);
            }
            for j in &g.junctions {
                self.declare(SymbolKind::Junction, &j.name, j.span, scope, None);
            }
            for b in &g.bonds {
                if let Some(name) = &b.name {
                    self.declare(SymbolKind::Bond, name, b.span, scope, None);
                }
            }
            for p in &g.ports {
                self.declare(SymbolKind::Port, &p.name, p.span, scope, None);
            }
        }
        for c in &model.chains {
            let scope = Some(c.name.name.as_str());
            for s in &c.sections {
                if let SectionKind::Series(SectionValue::Unknown(name))
                | SectionKind::Shunt(SectionValue::Unknown(name)) = &s.kind
                {
                    self.declare(SymbolKind::Unknown, name, s.span, scope, None);
                }
            }
        }
        for p in &model.params {
            self.expr(None, &p.value, None);
        }
        for p in &model.plants {
            for a in &p.args {
                self.expr(None, &a.value, None);
            }
        }
        for g in &model.bond_graphs {
            let scope = Some(g.name.name.as_str());
            for e in &g.elements {
                if let Some(p) = &e.parameter {
                    self.expr(scope, &p.value, None);
                }
            }
            for b in &g.bonds {
                self.use_name(scope, &b.from);
                self.use_name(scope, &b.to);
            }
            for p in &g.ports {
                self.use_name(scope, &p.bond);
            }
        }
        for c in &model.chains {
            let scope = Some(c.name.name.as_str());
            for s in &c.sections {
                match &s.kind {
                    SectionKind::Series(SectionValue::Known(e))
                    | SectionKind::Shunt(SectionValue::Known(e))
                    | SectionKind::Transformer(e)
                    | SectionKind::Gyrator(e) => self.expr(scope, e, None),
                    SectionKind::SubChain(name) => self.use_name(None, name),
                    _ => {}
                }
            }
        }
        for (k, step) in model.steps.iter().enumerate() {
            self.step(model, k, step);
        }
    }

    fn step(&mut self, model: &Model, k: usize, step: &Step) {
        match &step.kind {
            StepKind::Derive { target, .. }
            | StepKind::CheckPassivity { target }
            | StepKind::Expand { target } => self.use_name(None, target),
            StepKind::Synthesize {
                unknown,
                model: target,
                lhs,
                rhs,
            } => {
                self.use_name(None, target);
                let scope = Some(target.name.as_str());
                if let Some(u) = self.lookup(scope, &unknown.name) {
                    self.occurrences.push(Occurrence {
                        span: unknown.span,
                        symbol: u,
                        is_declaration: false,
                    });
                    // Later steps name the synthesized unknown by its name alone.
                    self.names
                        .entry((String::new(), unknown.name.clone()))
                        .or_insert(u);
                }
                let in_model =
                    model.bond_graph(&target.name).is_some() || model.chain(&target.name).is_some();
                let signals = in_model.then_some(target.name.as_str());
                self.expr(None, lhs, signals);
                self.expr(None, rhs, None);
            }
            StepKind::Reduce {
                target,
                options,
                result,
                ..
            }
            | StepKind::Realize {
                target,
                options,
                result,
                ..
            }
            | StepKind::RealizeTwoPort {
                target,
                options,
                result,
                ..
            } => {
                self.use_name(None, target);
                for a in options {
                    self.expr(None, &a.value, None);
                }
                if let Some(r) = result {
                    self.declare(SymbolKind::Result, r, step.span, None, Some(k));
                }
            }
            StepKind::Plot { targets, .. } => {
                for t in targets {
                    self.use_name(None, t);
                }
            }
            StepKind::Simulate { .. } => {}
            StepKind::Compare { target, .. } => self.use_name(None, target),
            StepKind::Fit { name, result, .. } => {
                self.declare(SymbolKind::Result, name, step.span, None, Some(k));
                if let Some(r) = result {
                    self.declare(SymbolKind::Result, r, step.span, None, Some(k));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SRC: &str = "cauer 1
param m = 2 kg
param k = 3*m
bondgraph g domain translational {
  Se F
  1 v
  I M = m
  bond F -> v ; bond v -> M as b1
  port p = b1
}
chain c {
  series 2*s
  shunt unknown Y
}
synthesize Y in c such that effort(port1)/flow(port1) = (2*s^2 + 2)/s
reduce Y to order 1 as Yr
plot bode Y Yr
derive state of g
";

    fn index() -> SymbolIndex {
        let parsed = crate::model::analyze(SRC);
        assert!(parsed.diagnostics.is_empty(), "{:?}", parsed.diagnostics);
        SymbolIndex::new(parsed.model.as_ref().unwrap())
    }

    #[test]
    fn a_parameter_use_goes_to_its_declaration() {
        let index = index();
        let use_of_m = SRC.find("3*m").unwrap() + 2;
        let def = index.definition(use_of_m).unwrap();
        assert_eq!(def.start, SRC.find("param m").unwrap() + 6);
        let refs = index.references(def.start, true);
        assert_eq!(refs.len(), 3, "the declaration, `3*m` and `I M = m`");
        assert_eq!(index.references(def.start, false).len(), 2);
    }

    #[test]
    fn bonds_and_ports_resolve_in_their_graph() {
        let index = index();
        let bond_use = SRC.find("= b1").unwrap() + 2;
        let def = index.definition(bond_use).unwrap();
        assert_eq!(&SRC[def.start..def.end], "b1");
        assert_eq!(index.symbol_at(bond_use).unwrap().kind, SymbolKind::Bond);
        let from = SRC.find("bond v").unwrap() + 5;
        let s = index.symbol_at(from).unwrap();
        assert_eq!(
            (s.kind, s.scope.as_deref()),
            (SymbolKind::Junction, Some("g"))
        );
        assert_eq!(
            index
                .symbol_at(SRC.find("state of g").unwrap() + 9)
                .unwrap()
                .kind,
            SymbolKind::BondGraph
        );
    }

    #[test]
    fn a_synthesized_unknown_and_a_step_result_resolve() {
        let index = index();
        let plot_y = SRC.find("bode Y").unwrap() + 5;
        let s = index.symbol_at(plot_y).unwrap();
        assert_eq!((s.kind, s.name.as_str()), (SymbolKind::Unknown, "Y"));
        assert_eq!(index.references(plot_y, true).len(), 4);
        let plot_yr = SRC.find("Y Yr").unwrap() + 2;
        let s = index.symbol_at(plot_yr).unwrap();
        assert_eq!((s.kind, s.step), (SymbolKind::Result, Some(1)));
        assert!(index.at(SRC.find("cauer").unwrap()).is_none());
    }
}
