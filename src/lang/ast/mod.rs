//! The syntax tree of the `.bg` language.
//!
//! Every node carries a [`Span`]: the half-open range `start..end` of byte offsets into the source
//! text it was parsed from. Nothing here is evaluated: number literals keep their source text (the
//! layer above turns them into exact rationals with [`crate::number::parse_decimal`]) and
//! expressions stay trees of names, calls and operators. The parser knows nothing of polynomials;
//! `s` is an identifier like any other, given its meaning (the Laplace variable) by the layers that
//! evaluate expressions.
//!
//! # Architecture invariant
//! This module holds data only: no parsing, no checking, no I/O. The layers above (`symbolic`,
//! `bondgraph`) read it; they never need the grammar.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics: Modeling, Simulation,
//!   and Control of Mechatronic Systems*, Wiley (bond-graph notation).

use std::fmt;

/// A half-open range `start..end` of byte offsets into the source text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub struct Span {
    /// Offset of the first byte.
    pub start: usize,
    /// Offset one past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both `self` and `other`.
    pub fn to(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// The span moved `offset` bytes to the right (used when a piece of the file is parsed alone).
    pub fn shifted(self, offset: usize) -> Span {
        Span {
            start: self.start + offset,
            end: self.end + offset,
        }
    }

    /// The number of bytes covered.
    pub fn len(&self) -> usize {
        self.end.saturating_sub(self.start)
    }

    /// Whether the span covers no byte.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// An identifier with its span, such as the `Js` of `param Js = 20000 kg*m^2`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Ident {
    /// The identifier as written.
    pub name: String,
    /// Where it was written.
    pub span: Span,
}

impl fmt::Display for Ident {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}

/// An entry of a chain or two-port bond graph named where a step takes a function:
/// `realize z11 of ladder`, `check passivity A of ladder`. The parser keeps it as the one name
/// `z11 of ladder` (identifiers hold no spaces, so the two cannot be confused).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EntryRef<'a> {
    /// The entry as written (`z11`, `A`, `h21`).
    pub entry: &'a str,
    /// The chain or bond graph.
    pub of: &'a str,
    /// Where the chain or bond graph's name is.
    pub of_span: Span,
    /// Where the entry's name is.
    pub entry_span: Span,
}

impl Ident {
    /// The entry reference this name is (`z11 of ladder`), if it is one.
    pub fn entry_ref(&self) -> Option<EntryRef<'_>> {
        let (entry, of) = self.name.split_once(" of ")?;
        Some(EntryRef {
            entry,
            of,
            entry_span: Span::new(self.span.start, self.span.start + entry.len()),
            of_span: Span::new(self.span.end.saturating_sub(of.len()), self.span.end),
        })
    }

    /// The name as a file-name stem: an entry reference's spaces become `_` (`z11_of_ladder`).
    pub fn stem(&self) -> String {
        self.name.replace(' ', "_")
    }
}

/// A possibly dotted name: `s`, `Js`, `stern.stiffness`, `hydro.control_surface`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Path {
    /// The dot-separated parts, at least one.
    pub parts: Vec<Ident>,
    /// The span of the whole name.
    pub span: Span,
}

impl Path {
    /// Whether the name has a single part (no dot).
    pub fn is_simple(&self) -> bool {
        self.parts.len() == 1
    }

    /// The name as written, parts joined by dots.
    pub fn dotted(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for Path {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, part) in self.parts.iter().enumerate() {
            if i > 0 {
                f.write_str(".")?;
            }
            f.write_str(&part.name)?;
        }
        Ok(())
    }
}

mod expr;
mod steps;

pub use expr::*;
pub use steps::*;

// ---------------------------------------------------------------------------------------------
// The model
// ---------------------------------------------------------------------------------------------

/// A whole `.bg` file: header, declarations and the steps to run, each list in source order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Model {
    /// The names of items whose declaration did not parse (a misspelled block keyword, a
    /// parameter with a syntax error): their error is reported once, and the checker reports no
    /// follow-on "unknown" error where they are used.
    pub broken: Vec<String>,
    /// The `cauer 1` header, if present.
    pub header: Option<Header>,
    /// The `model NAME "title"` declaration, if present.
    pub declaration: Option<ModelDeclaration>,
    /// The `param` statements.
    pub params: Vec<Param>,
    /// The `plant` statements (references to built-in plants).
    pub plants: Vec<Plant>,
    /// The `bondgraph` blocks.
    pub bond_graphs: Vec<BondGraph>,
    /// The `chain` blocks.
    pub chains: Vec<Chain>,
    /// The statements asking for work, in the order `cauer run` executes them.
    pub steps: Vec<Step>,
}

impl Model {
    /// The bond graph named `name`.
    pub fn bond_graph(&self, name: &str) -> Option<&BondGraph> {
        self.bond_graphs.iter().find(|g| g.name.name == name)
    }

    /// The chain named `name`.
    pub fn chain(&self, name: &str) -> Option<&Chain> {
        self.chains.iter().find(|c| c.name.name == name)
    }

    /// The parameter named `name`.
    pub fn param(&self, name: &str) -> Option<&Param> {
        self.params.iter().find(|p| p.name.name == name)
    }

    /// The plant named `name`.
    pub fn plant(&self, name: &str) -> Option<&Plant> {
        self.plants.iter().find(|p| p.name.name == name)
    }
}

/// The header line `cauer VERSION`, which tells a cauer file from a BondGraphTools YAML file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    /// The language version as written (`1`).
    pub version: String,
    /// The span of the header statement.
    pub span: Span,
}

/// `model NAME "title"`: the model's name and an optional free-text title.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelDeclaration {
    /// The model's name.
    pub name: Ident,
    /// The title without its quotes, if given.
    pub title: Option<String>,
    /// The span of the statement.
    pub span: Span,
}

/// How a parameter is bound to its expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    /// `param x = e`: the parameter equals `e`.
    Equals,
    /// `param K -> e`: the parameter is taken to the limit `e` (`inf` or `0`) once the
    /// expressions using it have been simplified, as the report does with the shaft stiffness in
    /// eq. 41-42.
    Limit,
}

/// `param NAME = EXPR [UNIT]` or `param NAME -> EXPR [UNIT]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Param {
    /// The parameter's name.
    pub name: Ident,
    /// Whether it equals its expression or tends to it.
    pub binding: Binding,
    /// The value or limit; may use other parameters, `inf`, and plant outputs (`stern.stiffness`).
    pub value: Expr,
    /// The SI unit of the value, if written.
    pub unit: Option<Unit>,
    /// The span of the statement.
    pub span: Span,
}

/// `plant NAME = builtin.name(args)`: an instance of a built-in plant model, whose outputs are
/// then read as `NAME.output` (see [`crate::lang::builtins`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plant {
    /// The instance's name.
    pub name: Ident,
    /// The built-in's dotted name, such as `hydro.control_surface`.
    pub builtin: Path,
    /// The arguments as written.
    pub args: Vec<Argument>,
    /// The span of the statement.
    pub span: Span,
}

/// An energy domain, which fixes what effort and flow are and so the dimension of each element.
///
/// | domain | effort | flow |
/// |---|---|---|
/// | translational | force, N | velocity, m/s |
/// | rotational | torque, N*m | angular velocity, rad/s |
/// | electrical | voltage, V | current, A |
/// | hydraulic | pressure, Pa | volume flow, m^3/s |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Domain {
    /// Force and velocity.
    Translational,
    /// Torque and angular velocity.
    Rotational,
    /// Voltage and current.
    Electrical,
    /// Pressure and volume flow.
    Hydraulic,
}

impl Domain {
    /// Every domain, in the order of the table above.
    pub const ALL: [Domain; 4] = [
        Domain::Translational,
        Domain::Rotational,
        Domain::Electrical,
        Domain::Hydraulic,
    ];

    /// The keyword naming the domain in a `.bg` file.
    pub fn keyword(self) -> &'static str {
        match self {
            Domain::Translational => "translational",
            Domain::Rotational => "rotational",
            Domain::Electrical => "electrical",
            Domain::Hydraulic => "hydraulic",
        }
    }

    /// The domain named by `keyword`.
    pub fn from_keyword(keyword: &str) -> Option<Domain> {
        Domain::ALL.into_iter().find(|d| d.keyword() == keyword)
    }
}

/// A domain named in the source, with its span.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DomainRef {
    /// The domain.
    pub domain: Domain,
    /// Where it was named.
    pub span: Span,
}

/// `bondgraph NAME [domain D] { ... }`: elements, junctions, bonds and ports.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BondGraph {
    /// The bond graph's name.
    pub name: Ident,
    /// The default domain of its elements, if given.
    pub domain: Option<DomainRef>,
    /// The elements (sources, storages, resistors, transformers, gyrators, unknowns).
    pub elements: Vec<Element>,
    /// The `0` and `1` junctions.
    pub junctions: Vec<Junction>,
    /// The bonds, in source order.
    pub bonds: Vec<Bond>,
    /// The ports, which make the graph a two-port (or n-port) for transmission matrices.
    pub ports: Vec<Port>,
    /// The span of the whole block, from its keyword to its closing brace.
    pub span: Span,
}

impl BondGraph {
    /// The element named `name`.
    pub fn element(&self, name: &str) -> Option<&Element> {
        self.elements.iter().find(|e| e.name.name == name)
    }

    /// The junction named `name`.
    pub fn junction(&self, name: &str) -> Option<&Junction> {
        self.junctions.iter().find(|j| j.name.name == name)
    }

    /// The bond named `name`.
    pub fn bond(&self, name: &str) -> Option<&Bond> {
        self.bonds
            .iter()
            .find(|b| b.name.as_ref().is_some_and(|n| n.name == name))
    }

    /// The bonds touching the node (element or junction) named `node`, with `true` where power
    /// flows into the node (the node is the bond's `to`).
    pub fn bonds_of<'a>(&'a self, node: &'a str) -> impl Iterator<Item = (&'a Bond, bool)> + 'a {
        self.bonds.iter().filter_map(move |b| {
            if b.to.name == node {
                Some((b, true))
            } else if b.from.name == node {
                Some((b, false))
            } else {
                None
            }
        })
    }

    /// Which port (1 or 2) a name of a response signal refers to: a port's name, the bond it
    /// marks, a node at either end of that bond, or `port1`/`port2` (in that order, so that a
    /// port named `p2` that is port 1 is port 1). The checker and the runner both read this.
    pub fn port_of(&self, name: &str) -> Option<usize> {
        for (k, port) in self.ports.iter().enumerate() {
            if port.name.name == name || port.bond.name == name {
                return Some(k + 1);
            }
        }
        for (k, port) in self.ports.iter().enumerate() {
            if let Some(b) = self.bond(&port.bond.name) {
                if b.from.name == name || b.to.name == name {
                    return Some(k + 1);
                }
            }
        }
        match name {
            "port1" => Some(1),
            "port2" => Some(2),
            _ => None,
        }
    }

    /// The names that [`BondGraph::port_of`] resolves, for "did you mean" and hints.
    pub fn port_names(&self) -> Vec<&str> {
        let mut out = Vec::new();
        for port in &self.ports {
            out.push(port.name.name.as_str());
            out.push(port.bond.name.as_str());
            if let Some(b) = self.bond(&port.bond.name) {
                out.push(b.from.name.as_str());
                out.push(b.to.name.as_str());
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The domain of an element: its own if given, else the graph's.
    pub fn domain_of(&self, element: &Element) -> Option<Domain> {
        element.domain.or(self.domain).map(|d| d.domain)
    }
}

/// The kinds of bond-graph element (Karnopp, Margolis and Rosenberg's notation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ElementKind {
    /// `Se`: effort source.
    EffortSource,
    /// `Sf`: flow source.
    FlowSource,
    /// `R`: resistor, e = R f.
    Resistor,
    /// `C`: capacitor (compliance), q = C e with dq/dt = f.
    Capacitor,
    /// `I`: inertia (inertance), p = I f with dp/dt = e.
    Inertia,
    /// `TF`: transformer with modulus m, e1 = m e2, f2 = m f1.
    Transformer,
    /// `GY`: gyrator with modulus r, e1 = r f2, e2 = r f1.
    Gyrator,
    /// `MTF`: modulated transformer.
    ModulatedTransformer,
    /// `MGY`: modulated gyrator.
    ModulatedGyrator,
    /// `unknown NAME impedance|admittance`: a one-port whose law is to be synthesized.
    Unknown(Immittance),
}

impl ElementKind {
    /// The keyword that declares this kind.
    pub fn keyword(self) -> &'static str {
        match self {
            ElementKind::EffortSource => "Se",
            ElementKind::FlowSource => "Sf",
            ElementKind::Resistor => "R",
            ElementKind::Capacitor => "C",
            ElementKind::Inertia => "I",
            ElementKind::Transformer => "TF",
            ElementKind::Gyrator => "GY",
            ElementKind::ModulatedTransformer => "MTF",
            ElementKind::ModulatedGyrator => "MGY",
            ElementKind::Unknown(_) => "unknown",
        }
    }

    /// The constitutive law in words and symbols (Karnopp, Margolis and Rosenberg's
    /// conventions, the power of every bond pointing into a one-port), for an editor's hover.
    pub fn law(self) -> &'static str {
        match self {
            ElementKind::EffortSource => "effort source: e = E (an input when no value is given)",
            ElementKind::FlowSource => "flow source: f = F (an input when no value is given)",
            ElementKind::Resistor => "resistor: e = R f",
            ElementKind::Capacitor => "capacitor (compliance): q = C e with dq/dt = f",
            ElementKind::Inertia => "inertia (inertance): p = I f with dp/dt = e",
            ElementKind::Transformer => "transformer of modulus m: e1 = m e2, f2 = m f1",
            ElementKind::Gyrator => "gyrator of modulus r: e1 = r f2, e2 = r f1",
            ElementKind::ModulatedTransformer => {
                "modulated transformer: e1 = m e2, f2 = m f1 with a modulated m"
            }
            ElementKind::ModulatedGyrator => {
                "modulated gyrator: e1 = r f2, e2 = r f1 with a modulated r"
            }
            ElementKind::Unknown(Immittance::Impedance) => {
                "unknown one-port, its impedance Z(s) = e/f to be synthesized"
            }
            ElementKind::Unknown(Immittance::Admittance) => {
                "unknown one-port, its admittance Y(s) = f/e to be synthesized"
            }
        }
    }

    /// Whether the element has two bonds (TF, GY, MTF, MGY); all others have one.
    pub fn is_two_port(self) -> bool {
        matches!(
            self,
            ElementKind::Transformer
                | ElementKind::Gyrator
                | ElementKind::ModulatedTransformer
                | ElementKind::ModulatedGyrator
        )
    }

    /// Whether the element is a source (`Se`, `Sf`), whose value is optional (an input).
    pub fn is_source(self) -> bool {
        matches!(self, ElementKind::EffortSource | ElementKind::FlowSource)
    }
}

/// Whether an unknown one-port is described by its impedance Z = e/f or its admittance
/// Y = f/e.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Immittance {
    /// Z(s) = e/f.
    Impedance,
    /// Y(s) = f/e.
    Admittance,
}

/// How an element's parameter expression is to be read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParameterForm {
    /// The element's own constant: resistance of `R`, compliance of `C`, inertance of `I`,
    /// modulus of `TF`/`GY`, effort of `Se`, flow of `Sf` (`C Ch = 1/kh`).
    Standard,
    /// A `C` given by its stiffness k = 1/C (`C Ch stiffness kh`).
    Stiffness,
}

/// An element's parameter: `= EXPR [UNIT]` or, for `C`, `stiffness EXPR [UNIT]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ElementParameter {
    /// How to read the value.
    pub form: ParameterForm,
    /// The value, an expression over parameters.
    pub value: Expr,
    /// The SI unit of the value, if written.
    pub unit: Option<Unit>,
    /// The span from `=` (or `stiffness`) to the end of the unit.
    pub span: Span,
}

/// An element statement such as `I Is = Js`, `Se Td`, `C Ch stiffness kh` or
/// `unknown Za impedance`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Element {
    /// The kind of element.
    pub kind: ElementKind,
    /// The element's name, unique in its bond graph.
    pub name: Ident,
    /// The parameter; `None` for an input source or an unknown.
    pub parameter: Option<ElementParameter>,
    /// The element's own domain (`R Ra = 2 Ohm domain electrical`), overriding the graph's.
    pub domain: Option<DomainRef>,
    /// The span of the statement.
    pub span: Span,
}

/// The two kinds of junction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JunctionKind {
    /// `0`: common effort, flows sum to zero.
    Zero,
    /// `1`: common flow, efforts sum to zero.
    One,
}

/// A junction statement, `0 NAME` or `1 NAME`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Junction {
    /// `0` or `1`.
    pub kind: JunctionKind,
    /// The junction's name, unique in its bond graph.
    pub name: Ident,
    /// The junction's own domain, overriding the graph's.
    pub domain: Option<DomainRef>,
    /// The span of the statement.
    pub span: Span,
}

/// `bond FROM -> TO [as NAME]`: a power bond, half-arrow pointing from `from` to `to` (positive
/// power e*f flows from `from` into `to`). Causality is not written: it is assigned by the
/// `bondgraph` layer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bond {
    /// The node (element or junction) power leaves.
    pub from: Ident,
    /// The node power enters.
    pub to: Ident,
    /// The bond's name, needed to make it a port.
    pub name: Option<Ident>,
    /// The span of the statement.
    pub span: Span,
}

/// `port NAME = BOND`: marks a named bond as an external port of the bond graph (port 1 is the
/// first `port` statement, port 2 the second).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Port {
    /// The port's name.
    pub name: Ident,
    /// The name of the bond it marks.
    pub bond: Ident,
    /// The span of the statement.
    pub span: Span,
}

/// `chain NAME [domain D] { ... }`: a cascade of two-port sections, first section at port 1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Chain {
    /// The chain's name.
    pub name: Ident,
    /// The domain of its impedances, if given.
    pub domain: Option<DomainRef>,
    /// The sections from port 1 to port 2.
    pub sections: Vec<Section>,
    /// The span of the whole block.
    pub span: Span,
}

impl Chain {
    /// Which port (1 or 2) a name of a response signal refers to: `port1` (or `p1`) and
    /// `port2` (or `p2`).
    pub fn port_of(name: &str) -> Option<usize> {
        match name {
            "port1" | "p1" => Some(1),
            "port2" | "p2" => Some(2),
            _ => None,
        }
    }
}

/// A section of a chain with its span.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Section {
    /// What the section is.
    pub kind: SectionKind,
    /// The span of the statement.
    pub span: Span,
}

/// The kinds of chain section, with their transmission (ABCD) matrices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SectionKind {
    /// `series Z`: a series impedance, [[1, Z], [0, 1]].
    Series(SectionValue),
    /// `shunt Y`: a shunt admittance, [[1, 0], [Y, 1]].
    Shunt(SectionValue),
    /// `tf n`: an ideal transformer, [[n, 0], [0, 1/n]].
    Transformer(Expr),
    /// `gy r`: an ideal gyrator, [[0, r], [1/r, 0]].
    Gyrator(Expr),
    /// `chain NAME`: another chain, cascaded in place.
    SubChain(Ident),
}

/// The value of a series or shunt section: a known expression in `s`, or an unknown to be
/// synthesized (`shunt unknown Ya`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SectionValue {
    /// An impedance (series) or admittance (shunt) expression, such as `B1 + Jm*s`.
    Known(Expr),
    /// `unknown NAME`: an impedance (series) or admittance (shunt) to be synthesized.
    Unknown(Ident),
}

// ---------------------------------------------------------------------------------------------
