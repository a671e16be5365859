//! The bond-graph data model: nodes (elements and junctions), bonds with power direction, ports.
//!
//! Parameters are [`SymRational`] expressions, so the same graph serves the exact numeric case
//! (every parameter a number) and the symbolic case (parameters kept as names).
//!
//! Constitutive laws, with `f_in` the flow *into* a one-port element (the bond's flow when the
//! bond points at the element, its negative otherwise), in the Laplace domain:
//! - `R`: `e = R f_in` (resistance);
//! - `C`: `f_in = C s e` (compliance `C`, the inverse of a stiffness), state `q` with `dq/dt = f_in`,
//!   `e = q / C`;
//! - `I`: `e = I s f_in` (inertance), state `p` with `dp/dt = e`, `f_in = p / I`;
//! - unknown: `e = Z f_in` with `Z` the symbol named after the element (or `f_in = Y e` with `Y`
//!   that symbol, for an element declared by its admittance);
//! - `Se`: `e = u`; `Sf`: `f_out = u` (the flow the source delivers along its bond).
//!
//! Junctions: at a `0`, all efforts are equal and the signed flows sum to zero (a bond pointing at
//! the junction counts `+`); at a `1`, all flows are equal and the signed efforts sum to zero.
//! Two-port elements take their first port on the bond that points at them and their second on the
//! bond that leaves them: `TF n`: `e1 = n e2`, `f2 = n f1`; `GY r`: `e1 = r f2`, `e2 = r f1`.

use crate::symbolic::SymRational;
use std::fmt;

/// The energy domain of a graph (it fixes the units of effort and flow).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Domain {
    /// Force (N) and velocity (m/s).
    Translational,
    /// Torque (N m) and angular velocity (rad/s).
    Rotational,
    /// Voltage (V) and current (A).
    Electrical,
    /// Pressure (Pa) and volume flow (m^3/s).
    Hydraulic,
    /// No units attached.
    #[default]
    Generic,
}

impl fmt::Display for Domain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Domain::Translational => "translational",
            Domain::Rotational => "rotational",
            Domain::Electrical => "electrical",
            Domain::Hydraulic => "hydraulic",
            Domain::Generic => "generic",
        };
        f.write_str(s)
    }
}

/// What a node is, with its parameter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NodeKind {
    /// An effort source; its value is the input named after the node.
    Se,
    /// A flow source; its value is the input named after the node.
    Sf,
    /// A resistance `R` (effort per flow).
    R(SymRational),
    /// A compliance `C` (flow times time per effort; the inverse of a stiffness).
    C(SymRational),
    /// An inertance `I` (effort times time per flow).
    I(SymRational),
    /// A one-port whose law is unknown: its impedance is the symbol named after the node, or
    /// the inverse of that symbol when the node names an admittance.
    Unknown(UnknownForm),
    /// A common-effort junction.
    Zero,
    /// A common-flow junction.
    One,
    /// A transformer of modulus `n`: `e1 = n e2`, `f2 = n f1`.
    Tf(SymRational),
    /// A gyrator of modulus `r`: `e1 = r f2`, `e2 = r f1`.
    Gy(SymRational),
}

impl NodeKind {
    /// Whether the node is a one-port (element or source).
    pub fn is_one_port(&self) -> bool {
        !matches!(
            self,
            NodeKind::Zero | NodeKind::One | NodeKind::Tf(_) | NodeKind::Gy(_)
        )
    }

    /// Whether the node stores energy (C or I).
    pub fn is_storage(&self) -> bool {
        matches!(self, NodeKind::C(_) | NodeKind::I(_))
    }

    /// The keyword of the kind (`Se`, `R`, `0`, `TF`, ...).
    pub fn keyword(&self) -> &'static str {
        match self {
            NodeKind::Se => "Se",
            NodeKind::Sf => "Sf",
            NodeKind::R(_) => "R",
            NodeKind::C(_) => "C",
            NodeKind::I(_) => "I",
            NodeKind::Unknown(_) => "unknown",
            NodeKind::Zero => "0",
            NodeKind::One => "1",
            NodeKind::Tf(_) => "TF",
            NodeKind::Gy(_) => "GY",
        }
    }
}

/// Whether an unknown element's symbol is its impedance or its admittance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnknownForm {
    /// The symbol is `Z = e / f_in`.
    Impedance,
    /// The symbol is `Y = f_in / e`.
    Admittance,
}

impl Node {
    /// The impedance `e / f_in` of a one-port element in the Laplace domain (`None` for sources,
    /// junctions and two-port elements).
    pub fn impedance(&self) -> Option<SymRational> {
        let s = SymRational::s();
        match &self.kind {
            NodeKind::R(r) => Some(r.clone()),
            NodeKind::I(i) => Some(i.mul(&s)),
            NodeKind::C(c) => c.mul(&s).inv().ok(),
            NodeKind::Unknown(UnknownForm::Impedance) => Some(SymRational::var(&self.name)),
            NodeKind::Unknown(UnknownForm::Admittance) => SymRational::var(&self.name).inv().ok(),
            _ => None,
        }
    }
}

/// A node of the graph.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Node {
    /// The node's name, unique in the graph.
    pub name: String,
    /// Its kind and parameter.
    pub kind: NodeKind,
}

/// A bond from `from` to `to` (the half-arrow points at `to`: positive power flows that way).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Bond {
    /// An optional name (used by ports and outputs).
    pub name: Option<String>,
    /// The node index at the tail.
    pub from: usize,
    /// The node index at the head.
    pub to: usize,
}

/// A named external port on a bond (for transmission matrices).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Port {
    /// The port's name.
    pub name: String,
    /// The bond index.
    pub bond: usize,
}

/// A bond graph.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct BondGraph {
    /// The graph's name.
    pub name: String,
    /// Its energy domain.
    pub domain: Domain,
    /// The nodes.
    pub nodes: Vec<Node>,
    /// The bonds.
    pub bonds: Vec<Bond>,
    /// The marked ports, in order (port 1 first).
    pub ports: Vec<Port>,
    /// The index of each node by name, kept by [`BondGraph::add`] so that building a graph of
    /// 50,000 elements is linear (a node pushed to `nodes` directly is found by a scan).
    index: std::collections::HashMap<String, usize>,
}

/// Errors building or using a graph.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ModelError {
    /// Two nodes share a name.
    DuplicateNode { name: String },
    /// A name that is not a node.
    UnknownNode { name: String },
    /// A name that is not a bond.
    UnknownBond { name: String },
    /// A node has the wrong number of bonds.
    BondCount {
        node: String,
        kind: &'static str,
        expected: &'static str,
        found: usize,
    },
    /// A two-port element whose bonds do not run through it (one in, one out).
    NotThrough { node: String },
    /// A port bond without a one-port element at one end.
    PortBetweenJunctions { port: String },
    /// A transmission matrix needs exactly two ports.
    PortCount { found: usize },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::DuplicateNode { name } => write!(f, "duplicate node name `{name}`"),
            ModelError::UnknownNode { name } => write!(f, "no node named `{name}`"),
            ModelError::UnknownBond { name } => write!(f, "no bond named `{name}`"),
            ModelError::BondCount {
                node,
                kind,
                expected,
                found,
            } => write!(
                f,
                "{kind} `{node}` has {found} bond(s), expected {expected}"
            ),
            ModelError::NotThrough { node } => write!(
                f,
                "the bonds of `{node}` must run through it (one pointing at it, one leaving it)"
            ),
            ModelError::PortBetweenJunctions { port } => write!(
                f,
                "port `{port}` must be a bond with a one-port element at one end"
            ),
            ModelError::PortCount { found } => {
                write!(
                    f,
                    "a transmission matrix needs exactly 2 ports, found {found}"
                )
            }
        }
    }
}

impl std::error::Error for ModelError {}

impl BondGraph {
    /// An empty graph.
    pub fn new(name: &str, domain: Domain) -> Self {
        BondGraph {
            name: name.to_string(),
            domain,
            ..Default::default()
        }
    }

    /// Adds a node and returns its index.
    pub fn add(&mut self, name: &str, kind: NodeKind) -> Result<usize, ModelError> {
        if self.node_index(name).is_some() {
            return Err(ModelError::DuplicateNode {
                name: name.to_string(),
            });
        }
        self.nodes.push(Node {
            name: name.to_string(),
            kind,
        });
        if self.index.len() + 1 == self.nodes.len() {
            self.index.insert(name.to_string(), self.nodes.len() - 1);
        }
        Ok(self.nodes.len() - 1)
    }

    /// Adds a bond between two named nodes and returns its index.
    pub fn bond(&mut self, from: &str, to: &str) -> Result<usize, ModelError> {
        let f = self.require(from)?;
        let t = self.require(to)?;
        self.bonds.push(Bond {
            name: None,
            from: f,
            to: t,
        });
        Ok(self.bonds.len() - 1)
    }

    /// Adds a named bond.
    pub fn named_bond(&mut self, name: &str, from: &str, to: &str) -> Result<usize, ModelError> {
        let b = self.bond(from, to)?;
        self.bonds[b].name = Some(name.to_string());
        Ok(b)
    }

    /// Marks the bond with index `bond` as the next port.
    pub fn port(&mut self, name: &str, bond: usize) {
        self.ports.push(Port {
            name: name.to_string(),
            bond,
        });
    }

    fn require(&self, name: &str) -> Result<usize, ModelError> {
        self.node_index(name)
            .ok_or_else(|| ModelError::UnknownNode {
                name: name.to_string(),
            })
    }

    /// The index of the node named `name`.
    pub fn node_index(&self, name: &str) -> Option<usize> {
        if self.index.len() == self.nodes.len() {
            return self
                .index
                .get(name)
                .copied()
                .filter(|&i| self.nodes[i].name == name);
        }
        self.nodes.iter().position(|n| n.name == name)
    }

    /// The index of the bond named `name`, or of the unique bond at the one-port `name`.
    pub fn bond_index(&self, name: &str) -> Option<usize> {
        if let Some(b) = self
            .bonds
            .iter()
            .position(|b| b.name.as_deref() == Some(name))
        {
            return Some(b);
        }
        let n = self.node_index(name)?;
        let at = self.bonds_at(n);
        (at.len() == 1).then(|| at[0])
    }

    /// The bonds incident to node `n`, in bond order.
    /// [`BondGraph::bonds_at`] of every node, in one pass over the bonds (linear, where a call
    /// of `bonds_at` per node is quadratic: 50,000 elements on one junction).
    pub fn adjacency(&self) -> Vec<Vec<usize>> {
        let mut adjacency: Vec<Vec<usize>> = vec![Vec::new(); self.nodes.len()];
        for (k, b) in self.bonds.iter().enumerate() {
            if let Some(a) = adjacency.get_mut(b.from) {
                a.push(k);
            }
            if b.to != b.from {
                if let Some(a) = adjacency.get_mut(b.to) {
                    a.push(k);
                }
            }
        }
        adjacency
    }

    pub fn bonds_at(&self, n: usize) -> Vec<usize> {
        self.bonds
            .iter()
            .enumerate()
            .filter(|(_, b)| b.from == n || b.to == n)
            .map(|(i, _)| i)
            .collect()
    }

    /// A display label of bond `b`: its name or `from->to`.
    pub fn bond_label(&self, b: usize) -> String {
        let bond = &self.bonds[b];
        match &bond.name {
            Some(n) => n.clone(),
            None => format!(
                "{}->{}",
                self.nodes[bond.from].name, self.nodes[bond.to].name
            ),
        }
    }

    /// Checks bond counts: one-ports have one bond, TF/GY two running through, junctions two or
    /// more (a junction with a single bond is legal but pointless: it is reported too).
    pub fn validate(&self) -> Vec<ModelError> {
        let mut errors = Vec::new();
        let mut adjacency = self.adjacency();
        for (i, n) in self.nodes.iter().enumerate() {
            let at = std::mem::take(&mut adjacency[i]);
            let found = at.len();
            let kind = n.kind.keyword();
            let node = n.name.clone();
            match &n.kind {
                k if k.is_one_port() => {
                    if found != 1 {
                        errors.push(ModelError::BondCount {
                            node,
                            kind,
                            expected: "exactly 1",
                            found,
                        });
                    }
                }
                NodeKind::Tf(_) | NodeKind::Gy(_) => {
                    if found != 2 {
                        errors.push(ModelError::BondCount {
                            node,
                            kind,
                            expected: "exactly 2",
                            found,
                        });
                    } else {
                        let ins = at.iter().filter(|b| self.bonds[**b].to == i).count();
                        if ins != 1 {
                            errors.push(ModelError::NotThrough { node });
                        }
                    }
                }
                _ => {
                    if found < 2 {
                        errors.push(ModelError::BondCount {
                            node,
                            kind,
                            expected: "at least 2",
                            found,
                        });
                    }
                }
            }
        }
        errors
    }
}
