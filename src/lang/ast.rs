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

/// An expression with its span.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expr {
    /// What the expression is.
    pub kind: ExprKind,
    /// Where it was written; a parenthesized expression's span includes the parentheses.
    pub span: Span,
}

/// The kinds of expression.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExprKind {
    /// A decimal literal as written in the source (`20000`, `2.63e18`, `.5`); never negative,
    /// a minus sign is a [`UnaryOp::Neg`] around it.
    Number(String),
    /// A name: the Laplace variable `s`, a parameter, `inf`, or a dotted name such as
    /// `stern.stiffness`.
    Name(Path),
    /// A prefix operator applied to an operand.
    Unary {
        /// The operator.
        op: UnaryOp,
        /// The operand.
        operand: Box<Expr>,
    },
    /// A binary operator applied to two operands.
    Binary {
        /// The operator.
        op: BinaryOp,
        /// The left operand.
        lhs: Box<Expr>,
        /// The right operand.
        rhs: Box<Expr>,
    },
    /// A call such as `natural(surface)` or
    /// `bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 2)`.
    Call {
        /// The function called, possibly dotted (`hydro.control_surface`).
        callee: Path,
        /// The arguments in source order, positional and named mixed as written.
        args: Vec<Argument>,
    },
}

/// A prefix operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnaryOp {
    /// Negation, `-x`. It binds less tightly than `^`: `-s^2` is `-(s^2)`.
    Neg,
}

/// A binary operator. Precedence, loosest first: `+ -`, then `* /` (both left-associative), then
/// unary minus, then `^` (right-associative).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinaryOp {
    /// `a + b`.
    Add,
    /// `a - b`.
    Sub,
    /// `a * b`.
    Mul,
    /// `a / b`.
    Div,
    /// `a ^ b`.
    Pow,
}

impl BinaryOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Pow => "^",
        }
    }

    /// The binding power: higher binds tighter.
    pub fn precedence(self) -> u8 {
        match self {
            BinaryOp::Add | BinaryOp::Sub => 1,
            BinaryOp::Mul | BinaryOp::Div => 2,
            BinaryOp::Pow => 4,
        }
    }
}

/// One argument of a call: positional (`natural(surface)`) or named (`tau1 = 0.1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Argument {
    /// The name of a named argument, `None` for a positional one.
    pub name: Option<Ident>,
    /// The value.
    pub value: Expr,
    /// The span of the whole argument, name included.
    pub span: Span,
}

/// Precedence of unary minus, between `* /` and `^`.
const NEG_PRECEDENCE: u8 = 3;

impl fmt::Display for Expr {
    /// Prints the expression with the fewest parentheses that keep its structure, so that
    /// printing and parsing again gives the same tree (up to spans).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_expr(self, 0, f)
    }
}

fn write_expr(expr: &Expr, min_prec: u8, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    match &expr.kind {
        ExprKind::Number(text) => f.write_str(text),
        ExprKind::Name(path) => write!(f, "{path}"),
        ExprKind::Call { callee, args } => {
            write!(f, "{callee}(")?;
            for (i, arg) in args.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                if let Some(name) = &arg.name {
                    write!(f, "{name} = ")?;
                }
                write_expr(&arg.value, 0, f)?;
            }
            f.write_str(")")
        }
        ExprKind::Unary { op, operand } => {
            let paren = NEG_PRECEDENCE < min_prec;
            if paren {
                f.write_str("(")?;
            }
            match op {
                UnaryOp::Neg => f.write_str("-")?,
            }
            write_expr(operand, NEG_PRECEDENCE, f)?;
            if paren {
                f.write_str(")")?;
            }
            Ok(())
        }
        ExprKind::Binary { op, lhs, rhs } => {
            let prec = op.precedence();
            let paren = prec < min_prec;
            if paren {
                f.write_str("(")?;
            }
            // Left-associative operators need parentheses around an equal-precedence right
            // operand; the right-associative `^` needs them around an equal-precedence left one.
            let (left_min, right_min) = if *op == BinaryOp::Pow {
                (prec + 1, prec)
            } else {
                (prec, prec + 1)
            };
            write_expr(lhs, left_min, f)?;
            // Products and powers are printed tight, sums spaced: `B1 + Jm*s`.
            match op {
                BinaryOp::Add | BinaryOp::Sub => write!(f, " {} ", op.symbol())?,
                _ => f.write_str(op.symbol())?,
            }
            write_expr(rhs, right_min, f)?;
            if paren {
                f.write_str(")")?;
            }
            Ok(())
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Units
// ---------------------------------------------------------------------------------------------

/// A unit expression as written after a value: `kg*m^2`, `N*m*s/rad`, `m^3/s`, `1/s`.
///
/// The factors are kept as written, each with its signed exponent (factors after a `/` are
/// negative); [`crate::lang::units`] turns them into a dimension vector over (kg, m, s, A, rad).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unit {
    /// The factors in source order. `1/s` has the single factor `s^-1`.
    pub factors: Vec<UnitFactor>,
    /// The span of the whole unit expression.
    pub span: Span,
}

/// One factor of a [`Unit`]: a unit symbol raised to an integer power.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnitFactor {
    /// The unit symbol (`kg`, `N`, `Ohm`).
    pub symbol: Ident,
    /// The exponent, negative after `/`: the `m` of `N*s/m` has exponent -1.
    pub exponent: i32,
    /// The span of the factor with its exponent.
    pub span: Span,
}

impl fmt::Display for Unit {
    /// Prints the unit with positive powers first and the others after a `/`:
    /// `N*m*s/rad`, `m^3/s`, `rad/(N*m)`, `1/s`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let term = |factor: &UnitFactor, exponent: i32| {
            if exponent == 1 {
                factor.symbol.name.clone()
            } else {
                format!("{}^{exponent}", factor.symbol.name)
            }
        };
        let num: Vec<String> = self
            .factors
            .iter()
            .filter(|x| x.exponent > 0)
            .map(|x| term(x, x.exponent))
            .collect();
        let den: Vec<String> = self
            .factors
            .iter()
            .filter(|x| x.exponent < 0)
            .map(|x| term(x, -x.exponent))
            .collect();
        if num.is_empty() {
            f.write_str("1")?;
        } else {
            f.write_str(&num.join("*"))?;
        }
        match den.len() {
            0 => Ok(()),
            1 => write!(f, "/{}", den[0]),
            _ => write!(f, "/({})", den.join("*")),
        }
    }
}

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
// Steps
// ---------------------------------------------------------------------------------------------

/// A statement asking for work, which `cauer run` executes in order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    /// What to do.
    pub kind: StepKind,
    /// The span of the statement.
    pub span: Span,
}

/// What a derivation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Derivation {
    /// `tmatrix`: the two-port matrix (ABCD by default, in any [`crate::twoport::Form`]).
    TransmissionMatrix,
    /// `state`: the state-space model (A, B, C, D) in the energy variables.
    StateSpace,
    /// `causality`: the causal strokes from sequential causality assignment.
    Causality,
}

pub use crate::methods::{RealizationMethod, ReductionMethod};

/// A kind of plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlotKind {
    /// `bode`: magnitude and phase against frequency.
    Bode,
    /// `nyquist`: the frequency response in the complex plane.
    Nyquist,
    /// `step`: the step response.
    Step,
    /// `poles`: poles and zeros in the s-plane.
    PoleZero,
    /// `bondgraph`: a drawing of a bond graph with its causal strokes.
    BondGraph,
}

impl PlotKind {
    /// The word of the statement (`bode`).
    pub fn word(self) -> &'static str {
        match self {
            PlotKind::Bode => "bode",
            PlotKind::Nyquist => "nyquist",
            PlotKind::Step => "step",
            PlotKind::PoleZero => "poles",
            PlotKind::BondGraph => "bondgraph",
        }
    }
}

/// An option of a plot, `from 1e-2`, with its number kept as source text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlotClause {
    /// The option's word (`from`, `to`, `points`), looked up in
    /// [`crate::lang::builtins::PLOT_OPTIONS`].
    pub word: Ident,
    /// The number as written.
    pub value: String,
    /// Where the number is.
    pub value_span: Span,
}

/// The statements that ask for work.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepKind {
    /// `derive tmatrix|state|causality of NAME [form abcd|z|y|h|g]`.
    Derive {
        /// What to derive.
        derivation: Derivation,
        /// The bond graph or chain.
        target: Ident,
        /// The two-port form asked for, for `tmatrix` (the crate's one form type, with its
        /// conventions: Z, Y, H, G with both flows entering, ABCD with the port-2 flow leaving).
        form: Option<crate::twoport::Form>,
    },
    /// `synthesize UNKNOWN in MODEL such that LHS = RHS`: solve for the unknown element so that
    /// the response `lhs` of the model equals `rhs`.
    Synthesize {
        /// The unknown element or section to solve for.
        unknown: Ident,
        /// The bond graph or chain holding it.
        model: Ident,
        /// The response, such as `flow(ws)/effort(Td)`.
        lhs: Expr,
        /// The desired response, such as `natural * bandreject(tau1 = 0.1, ...)`.
        rhs: Expr,
    },
    /// `check passivity NAME`: a positive-real certificate or a counterexample.
    CheckPassivity {
        /// The impedance to test.
        target: Ident,
    },
    /// `expand NAME`: partial fractions.
    Expand {
        /// The function to expand.
        target: Ident,
    },
    /// `reduce [state of] NAME to order N [method M] [NAME = EXPR ...] [as RESULT]`.
    Reduce {
        /// `state of` was written: `target` is a bond graph whose state equations (all its
        /// inputs, each with its power-conjugate output) are reduced, rather than a function.
        state: bool,
        /// The function (or, with `state`, the bond graph) to reduce.
        target: Ident,
        /// The order asked for.
        order: u32,
        /// The method, balanced truncation when not written.
        method: Option<ReductionMethod>,
        /// Further named options, such as `stable_part = 1`
        /// ([`crate::lang::builtins::REDUCE_OPTIONS`]).
        options: Vec<Argument>,
        /// The name given to the reduced function.
        result: Option<Ident>,
    },
    /// `realize NAME [form F] [domain D] [NAME = EXPR ...] [as RESULT]`.
    Realize {
        /// The function to realize.
        target: Ident,
        /// The network form.
        form: Option<RealizationMethod>,
        /// The domain of the network's elements.
        domain: Option<DomainRef>,
        /// Further named options, such as the motor constant `kt = 100`.
        options: Vec<Argument>,
        /// The name given to the network.
        result: Option<Ident>,
    },
    /// `plot bode|nyquist|step|poles|bondgraph NAME... [from X] [to Y] [points N]`.
    Plot {
        /// The kind of plot.
        kind: PlotKind,
        /// The functions on the plot (the bond graph for `bondgraph`).
        targets: Vec<Ident>,
        /// The options, in source order.
        options: Vec<PlotClause>,
    },
    /// `simulate SCENARIO`: a named simulation scenario (`full-sweep`).
    Simulate {
        /// The scenario's name as written.
        scenario: Ident,
    },
    /// `compare NAME with report.KEY`: compares a result with the published values of the
    /// design report under `KEY` (see [`crate::published`]).
    Compare {
        /// The result (or parameter) to compare.
        target: Ident,
        /// The reference as written, `report.eq44`.
        reference: Path,
    },
    /// `fit NAME from "FILE" [order N | tol E] [passive] [as RESULT]`: a rational model fitted
    /// to the measured frequency response in `FILE` by vector fitting.
    Fit {
        /// The data set's name; the fitted function's too unless `as RESULT` is written.
        name: Ident,
        /// The data file as written between the quotes (a path relative to the model file).
        file: DataFile,
        /// The options in source order (the checker reports a repeated or conflicting one).
        options: Vec<FitOption>,
        /// The name given to the fitted function.
        result: Option<Ident>,
    },
}

/// The data file of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DataFile {
    /// The path without its quotes.
    pub path: String,
    /// The span of the string, quotes included.
    pub span: Span,
}

/// An option of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FitOption {
    /// Which option.
    pub kind: FitOptionKind,
    /// The span of the option, keyword and value.
    pub span: Span,
}

/// The options of a `fit` statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FitOptionKind {
    /// `order N`: exactly `N` poles.
    Order(u32),
    /// `tol E`: the lowest order whose relative rms error is at most `E`; the literal as written
    /// (the checker validates it, the runner reads it).
    Tolerance(String),
    /// `passive`: enforce passivity when the fitted model is not passive.
    Passive,
}

impl FitOptionKind {
    /// The option's keyword.
    pub fn keyword(&self) -> &'static str {
        match self {
            FitOptionKind::Order(_) => "order",
            FitOptionKind::Tolerance(_) => "tol",
            FitOptionKind::Passive => "passive",
        }
    }
}

impl StepKind {
    /// The keyword of the statement (`derive`, `check passivity`, ...), for messages.
    pub fn keyword(&self) -> &'static str {
        match self {
            StepKind::Derive { .. } => "derive",
            StepKind::Synthesize { .. } => "synthesize",
            StepKind::CheckPassivity { .. } => "check passivity",
            StepKind::Expand { .. } => "expand",
            StepKind::Reduce { .. } => "reduce",
            StepKind::Realize { .. } => "realize",
            StepKind::Plot { .. } => "plot",
            StepKind::Simulate { .. } => "simulate",
            StepKind::Compare { .. } => "compare",
            StepKind::Fit { .. } => "fit",
        }
    }

    /// The name the step gives to its result, if any (`as Zred`, or the unknown a synthesis
    /// solves for). The result of `reduce state of GRAPH ... as NAME` is a function of `s`
    /// when the graph has one input; the checker refuses a multi-input one as a function.
    pub fn result(&self) -> Option<&Ident> {
        match self {
            StepKind::Synthesize { unknown, .. } => Some(unknown),
            StepKind::Reduce { result, .. } | StepKind::Realize { result, .. } => result.as_ref(),
            StepKind::Fit { name, result, .. } => Some(result.as_ref().unwrap_or(name)),
            _ => None,
        }
    }
}
