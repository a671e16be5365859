//! JSON: one [`NetworkDocument`] (typed, `serde::Serialize`) with the function, the method, the
//! domain, the list of `elements`, the `topology` as nested `{"series": [...]}` /
//! `{"parallel": [...]}` of element names, and the verification.
//!
//! Every number is carried twice: `value` is the `f64` at full precision (serde writes the
//! shortest representation that reads back to the same `f64`), and `exact` is the exact rational
//! as a string (`"2/3"`) when the value is rational. An irrational value has `exact: null`,
//! `exactness: "algebraic"` and an `algebraic` object: the integer coefficients of a square-free
//! polynomial (descending) and an isolating interval `[lo, hi]` (exact strings) holding exactly
//! one of its roots, the value; `value` is then that number to full double precision. A value
//! computed from `f64` roundings says `exactness: "rounded"`.
//!
//! Each two-terminal element lists its `nodes` `[a, b]`. A coupled inductor (Brune section) lists
//! its **dotted node first** and names it in `dot`; the coupling element (`kind: "transformer"`)
//! names the two inductors in `coupled`, with the mutual inductance `mutual` (and `mutual_exact`),
//! the coupling coefficient 1, and the turns ratio `n = M / Lp` as `value`/`exact`. With currents
//! entering both dotted nodes, `v_p = Lp s i_p + M s i_s` and `v_s = M s i_p + Ls s i_s`: the
//! network can be rebuilt from this document alone (a test does so for every method).

use super::{netlist, node_name, Document};
use crate::domain::{Domain, Dot, ElectricalMapping, Node, Part};
use crate::number::{format_rational, rational_to_f64, Rational};
use crate::realization::{Exactness, Verification};
use serde::Serialize;

/// An irrational value: the only root of `poly` in `(interval[0], interval[1])`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlgebraicData {
    /// The integer coefficients of a square-free polynomial, descending.
    pub poly: Vec<String>,
    /// The isolating interval, exact rationals.
    pub interval: [String; 2],
}

/// One element of the network.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementData {
    /// A unique name (`R1`, `c2`, `K1`).
    pub name: String,
    /// `R L C damper spring inerter mass rotary_damper torsion_spring rotary_inerter transformer
    /// gyrator`.
    pub kind: String,
    /// The value at full `f64` precision.
    pub value: f64,
    /// The exact rational value, when the value is rational and exact.
    pub exact: Option<String>,
    /// `exact`, `algebraic` or `rounded`.
    pub exactness: &'static str,
    /// The algebraic description of an irrational value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub algebraic: Option<AlgebraicData>,
    /// The SI unit of the value.
    pub unit: &'static str,
    /// The two nodes the element connects (a coupled inductor lists its dotted node first).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nodes: Option<[String; 2]>,
    /// For a coupled inductor, the node that carries the polarity dot.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dot: Option<String>,
    /// For a coupling, the two coupled inductors (primary, secondary).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coupled: Option<[String; 2]>,
    /// For a coupling, the mutual inductance `M` [H].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mutual: Option<f64>,
    /// For a coupling, `M` exactly.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mutual_exact: Option<String>,
    /// For a coupling, the coupling coefficient (1: perfect coupling).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coupling: Option<f64>,
    /// For a coupling, the turns ratio `n = M / Lp` exactly (also its `exact`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turns_ratio_exact: Option<String>,
    /// For the gyrator, its role.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub role: Option<&'static str>,
}

/// The topology: a part's name, or a series or parallel group.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Topology {
    /// A part, by name.
    Part(String),
    /// A chain.
    Series {
        /// The members.
        series: Vec<Topology>,
    },
    /// Members between the same two points.
    Parallel {
        /// The members.
        parallel: Vec<Topology>,
    },
}

/// The realized function, descending coefficients, as floats and exactly.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FunctionData {
    /// Numerator, descending.
    pub num: Vec<f64>,
    /// Denominator, descending.
    pub den: Vec<f64>,
    /// Numerator, exact rationals.
    pub num_exact: Vec<String>,
    /// Denominator, exact rationals.
    pub den_exact: Vec<String>,
}

/// The JSON document of a realized circuit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NetworkDocument {
    /// The network's name.
    pub name: String,
    /// The realized impedance `Z(s)`.
    pub function: FunctionData,
    /// The method that built the network.
    pub method: &'static str,
    /// The domain.
    pub domain: &'static str,
    /// The relation between `Z` and the port.
    pub port: String,
    /// The port terminals.
    pub terminals: [&'static str; 2],
    /// The number of nodes.
    pub node_count: usize,
    /// The elements.
    pub elements: Vec<ElementData>,
    /// The series-parallel tree of part names.
    pub topology: Topology,
    /// Always true: a realization that fails its check is an error, never a document.
    pub verified: bool,
    /// Whether the recomputed impedance equals the input exactly.
    pub exact: bool,
    /// The measured relative error (zero when exact).
    pub error: f64,
    /// The bound it was held to (zero when exact).
    pub tolerance: f64,
    /// How the error is measured.
    pub error_measure: &'static str,
    /// Explanations.
    pub notes: Vec<String>,
}

fn exact_of(value: &Rational, ex: &Exactness) -> (Option<String>, Option<AlgebraicData>) {
    match ex {
        Exactness::Exact => (Some(format_rational(value)), None),
        Exactness::Algebraic(a) => (
            None,
            Some(AlgebraicData {
                poly: a.poly_descending(),
                interval: [format_rational(a.lo()), format_rational(a.hi())],
            }),
        ),
        Exactness::Rounded => (None, None),
    }
}

fn part_data(p: &Part, a: usize, b: usize) -> ElementData {
    let (exact, algebraic) = exact_of(&p.value, &p.exactness);
    let (first, second, dot) = match p.dot {
        Some(Dot::Left) => (a, b, Some(node_name(a))),
        Some(Dot::Right) => (b, a, Some(node_name(b))),
        None => (a, b, None),
    };
    ElementData {
        name: p.name.clone(),
        kind: p.kind.json_kind().into(),
        value: rational_to_f64(&p.value),
        exact,
        exactness: p.exactness.name(),
        algebraic,
        unit: p.kind.unit(),
        nodes: Some([node_name(first), node_name(second)]),
        dot,
        coupled: None,
        mutual: None,
        mutual_exact: None,
        coupling: None,
        turns_ratio_exact: None,
        role: None,
    }
}

/// The typed document of a realized circuit.
pub fn document(doc: &Document<'_>) -> NetworkDocument {
    let c = doc.circuit;
    let (branches, nodes) = netlist(c);
    let mut elements: Vec<ElementData> = branches
        .iter()
        .map(|b| part_data(b.part, b.a, b.b))
        .collect();
    let rounded =
        doc.realization.network.brune_sections() > 0 && !doc.realization.network.is_exact();
    for (i, k) in c.couplings.iter().enumerate() {
        let ex = if rounded {
            Exactness::Rounded
        } else {
            Exactness::Exact
        };
        let (exact, _) = exact_of(&k.turns_ratio, &ex);
        let (mutual_exact, _) = exact_of(&k.mutual, &ex);
        elements.push(ElementData {
            name: format!("K{}", i + 1),
            kind: "transformer".into(),
            value: rational_to_f64(&k.turns_ratio),
            turns_ratio_exact: exact.clone(),
            exact,
            exactness: ex.name(),
            algebraic: None,
            unit: "1",
            nodes: None,
            dot: None,
            coupled: Some([k.primary.clone(), k.secondary.clone()]),
            mutual: Some(rational_to_f64(&k.mutual)),
            mutual_exact,
            coupling: Some(1.0),
            role: None,
        });
    }
    if let Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt },
    } = &c.domain
    {
        elements.push(ElementData {
            name: "GY1".into(),
            kind: "gyrator".into(),
            value: rational_to_f64(kt),
            exact: Some(format_rational(kt)),
            exactness: "exact",
            algebraic: None,
            unit: "N m/A",
            nodes: None,
            dot: None,
            coupled: None,
            mutual: None,
            mutual_exact: None,
            coupling: None,
            turns_ratio_exact: None,
            role: Some("motor between the mechanical port and the electrical network"),
        });
    }
    let (error, tolerance, exact, measure) = match &doc.realization.verification {
        Verification::Exact => (
            0.0,
            0.0,
            true,
            "none: the recomputed impedance equals the input exactly",
        ),
        Verification::WithinTolerance {
            relative_error,
            tolerance,
        } => (
            *relative_error,
            *tolerance,
            false,
            if doc.realization.network.is_exact() {
                "relative error on a logarithmic frequency grid against the floating input"
            } else {
                "relative coefficient error of N D_net - N_net D (realization::coefficient_error)"
            },
        ),
    };
    let exact_list = |p: &crate::poly::Poly<Rational>| {
        p.descending()
            .iter()
            .map(format_rational)
            .collect::<Vec<_>>()
    };
    let float_list = |p: &crate::poly::Poly<Rational>| {
        p.descending()
            .iter()
            .map(rational_to_f64)
            .collect::<Vec<_>>()
    };
    NetworkDocument {
        name: doc.name.to_string(),
        function: FunctionData {
            num: float_list(doc.function.num()),
            den: float_list(doc.function.den()),
            num_exact: exact_list(doc.function.num()),
            den_exact: exact_list(doc.function.den()),
        },
        method: doc.realization.method.name(),
        domain: c.domain.name(),
        port: c.domain.port_relation(),
        terminals: ["p", "n"],
        node_count: nodes,
        elements,
        topology: topology(&c.root),
        verified: true,
        exact,
        error,
        tolerance,
        error_measure: measure,
        notes: doc
            .realization
            .notes
            .iter()
            .chain(c.notes.iter())
            .cloned()
            .collect(),
    }
}

/// The JSON value of a realized circuit (the [`document`] serialized).
pub fn emit(doc: &Document<'_>) -> serde_json::Value {
    serde_json::to_value(document(doc)).expect("the document has no non-string keys")
}

fn topology(n: &Node) -> Topology {
    match n {
        Node::Part(p) => Topology::Part(p.name.clone()),
        Node::Series(c) => Topology::Series {
            series: c.iter().map(topology).collect(),
        },
        Node::Parallel(c) => Topology::Parallel {
            parallel: c.iter().map(topology).collect(),
        },
    }
}
