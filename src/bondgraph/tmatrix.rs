//! Transmission (ABCD) matrices of two-port chains and two-port bond graphs, exact and symbolic.
//!
//! Convention (the report's figure 27, Huelsman): `(e1, f1) = M (e2, f2)` with `f1` entering port 1
//! and `f2` *leaving* port 2, so that a cascade is a matrix product. The sections:
//!
//! ```text
//! series Z: [[1, Z], [0, 1]]      shunt Y: [[1, 0], [Y, 1]]
//! transformer n: [[n, 0], [0, 1/n]]      gyrator r: [[0, r], [1/r, 0]]
//! ```
//!
//! A bond graph with two marked ports is solved directly: with `(e2, f2)` given, the graph's
//! equations (every element by its impedance) determine `(e1, f1)`, and the two solutions for
//! `(e2, f2) = (1, 0)` and `(0, 1)` are the columns of `M`. Port 1 should be a bond pointing into
//! the two-port and port 2 one leaving it; a port bond drawn the other way keeps its flow and has
//! its effort negated (so that `e f` is still the power in at port 1 and out at port 2). The one-port
//! node at the outer end of a port bond (a source, typically) is replaced by the port. The product of
//! sections read off the graph ([`sections_of_graph`]: each 1-junction on the path between the ports
//! a series section with the sum of its elements' impedances, each 0-junction a shunt section with
//! the sum of their admittances, TF and GY as themselves) gives the same matrix, which is a test.
//!
//! The other forms ([`convert`]) take both flows *entering* their ports, as everywhere in cauer
//! (see [`crate::twoport`]): with `f2' = -f2` and `Δ = AD - BC`,
//! `Z = (1/C) [[A, Δ], [1, D]]` maps `(f1, f2')` to `(e1, e2)`, `Y = (1/B) [[D, -Δ], [-1, A]]`
//! maps `(e1, e2)` to `(f1, f2')`, `H = (1/D) [[B, Δ], [-1, C]]` maps `(f1, e2)` to `(e1, f2')`,
//! `G = (1/A) [[C, -Δ], [1, B]]` maps `(e1, f2')` to `(f1, e2)`. Z and Y of a reciprocal two-port
//! are then symmetric. The report's figure 28 keeps `f2` leaving in every form, so its Z, Y, H and
//! G differ from these by the sign of every entry that multiplies or yields `f2`.
//!
//! # References
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill 1963.
//! - The report, appendix B.1 (figures 27-28) and C.2 (eq. 41-42).

use super::linear::{self, Treat};
use super::model::{BondGraph, ModelError, NodeKind};
use super::BondGraphError;
use crate::symbolic::{SymMatrix2, SymRational, SymbolicError};

/// A section of a two-port chain.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Section {
    /// A series impedance `Z`.
    Series(SymRational),
    /// A shunt admittance `Y`.
    Shunt(SymRational),
    /// A transformer of modulus `n`.
    Transformer(SymRational),
    /// A gyrator of modulus `r`.
    Gyrator(SymRational),
    /// A sub-chain.
    Chain(Vec<Section>),
}

impl Section {
    /// The section's transmission matrix.
    pub fn transmission(&self) -> Result<SymMatrix2, BondGraphError> {
        let one = SymRational::one;
        let zero = SymRational::zero;
        let inv = |x: &SymRational| x.inv().map_err(BondGraphError::Symbolic);
        Ok(match self {
            Section::Series(z) => SymMatrix2::new(one(), z.clone(), zero(), one()),
            Section::Shunt(y) => SymMatrix2::new(one(), zero(), y.clone(), one()),
            Section::Transformer(n) => SymMatrix2::new(n.clone(), zero(), zero(), inv(n)?),
            Section::Gyrator(r) => SymMatrix2::new(zero(), r.clone(), inv(r)?, zero()),
            Section::Chain(sections) => chain_transmission(sections)?,
        })
    }
}

/// The product of the sections' transmission matrices, first section first.
pub fn chain_transmission(sections: &[Section]) -> Result<SymMatrix2, BondGraphError> {
    use crate::limits::{LimitExceeded, MAX_TWOPORT_DEGREE};
    let factors = sections
        .iter()
        .map(|s| s.transmission())
        .collect::<Result<Vec<_>, _>>()?;
    // The degree in `s` of the product is at most the sum of the factors' degrees: refuse a
    // chain above the limit before the exact products (each normalized by a gcd).
    let degree: usize = factors
        .iter()
        .map(|t| {
            t.m.iter()
                .map(|x| {
                    let d = |p: &crate::symbolic::MultiPoly| {
                        p.degree_in(crate::symbolic::S).unwrap_or(0) as usize
                    };
                    d(x.num()).max(d(x.den()))
                })
                .max()
                .unwrap_or(0)
        })
        .sum();
    if degree > MAX_TWOPORT_DEGREE {
        return Err(BondGraphError::TooLarge(LimitExceeded::new(
            "the degree in `s` of the chain's entries",
            degree,
            MAX_TWOPORT_DEGREE,
            "cauer::limits::MAX_TWOPORT_DEGREE",
        )));
    }
    let mut m = SymMatrix2::identity();
    for t in &factors {
        m = m.mul(t);
    }
    Ok(m)
}

/// The two-port form: the crate's one form type, [`crate::twoport::Form`], under the name this
/// module has always exported.
pub type TwoPortForm = crate::twoport::Form;

/// Converts a transmission matrix to another form, with the conventions of
/// [`crate::twoport`]: both flows entering in Z, Y, H and G (module docs).
///
/// An L section (series `Z1`, then shunt `Y2`) is reciprocal, so its impedance matrix is
/// symmetric, `z12 = z21 = 1/Y2`:
///
/// ```
/// use cauer::bondgraph::{chain_transmission, convert, Section};
/// use cauer::symbolic::SymRational;
/// use cauer::twoport::Form;
///
/// let (z1, y2) = (SymRational::var("Z1"), SymRational::var("Y2"));
/// let m = chain_transmission(&[Section::Series(z1.clone()), Section::Shunt(y2.clone())]).unwrap();
/// let z = convert(&m, Form::Z).unwrap();
/// let z22 = y2.inv().unwrap();
/// assert_eq!(z.m, [z1.add(&z22), z22.clone(), z22.clone(), z22]);
/// ```
pub fn convert(m: &SymMatrix2, form: TwoPortForm) -> Result<SymMatrix2, BondGraphError> {
    let [a, b, c, d] = &m.m;
    let delta = m.det();
    let one = SymRational::one();
    let over = |x: &SymRational, p: &SymRational| -> Result<SymRational, BondGraphError> {
        x.div(p).map_err(|_| BondGraphError::FormUndefined { form })
    };
    // With f2' = -f2 entering port 2, the matrices of `crate::twoport` (Huelsman):
    // Z = (1/C) [[A, Δ], [1, D]], Y = (1/B) [[D, -Δ], [-1, A]],
    // H = (1/D) [[B, Δ], [-1, C]], G = (1/A) [[C, -Δ], [1, B]].
    Ok(match form {
        TwoPortForm::Abcd => m.clone(),
        TwoPortForm::Z => {
            SymMatrix2::new(over(a, c)?, over(&delta, c)?, over(&one, c)?, over(d, c)?)
        }
        TwoPortForm::Y => SymMatrix2::new(
            over(d, b)?,
            over(&delta.neg(), b)?,
            over(&one.neg(), b)?,
            over(a, b)?,
        ),
        TwoPortForm::H => SymMatrix2::new(
            over(b, d)?,
            over(&delta, d)?,
            over(&one.neg(), d)?,
            over(c, d)?,
        ),
        TwoPortForm::G => SymMatrix2::new(
            over(c, a)?,
            over(&delta.neg(), a)?,
            over(&one, a)?,
            over(b, a)?,
        ),
    })
}

/// The port bonds of a two-port graph: `(bond, outer node, standard orientation)`.
fn port_ends(graph: &BondGraph) -> Result<[(usize, usize, bool); 2], BondGraphError> {
    if graph.ports.len() != 2 {
        return Err(BondGraphError::Model(ModelError::PortCount {
            found: graph.ports.len(),
        }));
    }
    let mut out = [(0, 0, true); 2];
    for (k, port) in graph.ports.iter().enumerate() {
        let bond = &graph.bonds[port.bond];
        let outer = if graph.nodes[bond.from].kind.is_one_port() {
            bond.from
        } else if graph.nodes[bond.to].kind.is_one_port() {
            bond.to
        } else {
            return Err(BondGraphError::Model(ModelError::PortBetweenJunctions {
                port: port.name.clone(),
            }));
        };
        // Standard: into the two-port at port 1 (from the outer node), out of it at port 2.
        let standard = if k == 0 {
            bond.from == outer
        } else {
            bond.to == outer
        };
        out[k] = (port.bond, outer, standard);
    }
    Ok(out)
}

/// The transmission matrix of a two-port bond graph by solving its equations (module docs).
pub fn graph_transmission(graph: &BondGraph) -> Result<SymMatrix2, BondGraphError> {
    if let Some(e) = graph.validate().into_iter().next() {
        return Err(BondGraphError::Model(e));
    }
    let [(b1, n1, std1), (_, n2, std2)] = port_ends(graph)?;
    let mut treat = vec![Treat::Laplace; graph.nodes.len()];
    for (i, n) in graph.nodes.iter().enumerate() {
        treat[i] = match n.kind {
            NodeKind::Se => Treat::ZeroEffort,
            NodeKind::Sf => Treat::ZeroFlow,
            _ => Treat::Laplace,
        };
    }
    treat[n1] = Treat::Open;
    treat[n2] = Treat::Fixed {
        e: 0,
        f: 1,
        sign: if std2 { 1 } else { -1 },
    };
    let sol =
        linear::build(graph, &treat, 2)
            .solve()
            .map_err(|e| BondGraphError::SingularSystem {
                what: format!(
                    "the two-port equations (at {})",
                    super::state::unknown_label(graph, e.unknown)
                ),
            })?;
    let sign1 = if std1 {
        SymRational::one()
    } else {
        SymRational::int(-1)
    };
    let e1 = &sol[linear::e(b1)];
    let f1 = &sol[linear::f(b1)];
    Ok(SymMatrix2::new(
        e1[0].mul(&sign1),
        e1[1].mul(&sign1),
        f1[0].clone(),
        f1[1].clone(),
    ))
}

/// Reads a two-port graph as a chain of sections along the path from port 1 to port 2 (module
/// docs). Elements hanging off a junction are summed; a side branch that is not a one-port element
/// is an error. Bonds along the path are assumed to point from port 1 towards port 2.
pub fn sections_of_graph(graph: &BondGraph) -> Result<Vec<Section>, BondGraphError> {
    let [(b1, n1, _), (b2, n2, _)] = port_ends(graph)?;
    let start = other_end(graph, b1, n1);
    let goal = other_end(graph, b2, n2);
    // Depth-first search for the path of nodes from `start` to `goal`.
    let path = find_path(graph, start, goal, b1).ok_or_else(|| BondGraphError::NotAChain {
        reason: "no path of bonds joins the two ports".to_string(),
    })?;
    let mut sections = Vec::new();
    for (idx, &(node, _)) in path.iter().enumerate() {
        let on_path: Vec<usize> = {
            let mut v = vec![if idx == 0 { b1 } else { path[idx - 1].1 }];
            v.push(if idx + 1 == path.len() {
                b2
            } else {
                path[idx].1
            });
            v
        };
        match &graph.nodes[node].kind {
            NodeKind::One | NodeKind::Zero => {
                let series = matches!(graph.nodes[node].kind, NodeKind::One);
                let mut total = SymRational::zero();
                for b in graph.bonds_at(node) {
                    if on_path.contains(&b) {
                        continue;
                    }
                    let m = other_end(graph, b, node);
                    let z =
                        graph.nodes[m]
                            .impedance()
                            .ok_or_else(|| BondGraphError::NotAChain {
                                reason: format!(
                                    "`{}` hangs off `{}` but is not an element with an impedance",
                                    graph.nodes[m].name, graph.nodes[node].name
                                ),
                            })?;
                    let term = if series {
                        z
                    } else {
                        z.inv().map_err(BondGraphError::Symbolic)?
                    };
                    total = total.add(&term);
                }
                sections.push(if series {
                    Section::Series(total)
                } else {
                    Section::Shunt(total)
                });
            }
            NodeKind::Tf(n) => sections.push(Section::Transformer(n.clone())),
            NodeKind::Gy(r) => sections.push(Section::Gyrator(r.clone())),
            _ => {
                return Err(BondGraphError::NotAChain {
                    reason: format!(
                        "`{}` lies on the path between the ports",
                        graph.nodes[node].name
                    ),
                })
            }
        }
    }
    Ok(sections)
}

fn other_end(graph: &BondGraph, b: usize, n: usize) -> usize {
    let bond = &graph.bonds[b];
    if bond.from == n {
        bond.to
    } else {
        bond.from
    }
}

/// The nodes from `start` to `goal`, each with the bond leaving it along the path.
fn find_path(
    graph: &BondGraph,
    start: usize,
    goal: usize,
    came: usize,
) -> Option<Vec<(usize, usize)>> {
    fn dfs(
        graph: &BondGraph,
        node: usize,
        goal: usize,
        came: usize,
        seen: &mut Vec<usize>,
        path: &mut Vec<(usize, usize)>,
    ) -> bool {
        if node == goal {
            path.push((node, usize::MAX));
            return true;
        }
        seen.push(node);
        for b in graph.bonds_at(node) {
            if b == came {
                continue;
            }
            let m = other_end(graph, b, node);
            if seen.contains(&m) || graph.nodes[m].kind.is_one_port() {
                continue;
            }
            path.push((node, b));
            if dfs(graph, m, goal, b, seen, path) {
                return true;
            }
            path.pop();
        }
        false
    }
    let mut path = Vec::new();
    let mut seen = Vec::new();
    dfs(graph, start, goal, came, &mut seen, &mut path).then_some(path)
}

/// Applies limits to every entry (`K -> inf` turns eq. 41 into eq. 42).
pub fn apply_limits(
    m: &SymMatrix2,
    limits: &[(String, crate::symbolic::LimitPoint)],
) -> Result<SymMatrix2, SymbolicError> {
    let mut out = m.clone();
    for (var, to) in limits {
        out = out.limit(var, *to)?;
    }
    Ok(out)
}
