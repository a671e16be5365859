//! State equations in energy variables and transfer functions.
//!
//! For a causal graph whose storage elements are all in integral causality, the states are the
//! momenta `p` of the `I` elements and the displacements `q` of the `C` elements, in node order;
//! the inputs are the sources (`Se`, `Sf`) and the unknown elements (taken as effort inputs, the
//! way eq. 34 of the report takes the actuator torque `Ta`), in node order. Solving the junction
//! and element equations for every bond variable in terms of states and inputs gives
//!
//! ```text
//! dx/dt = A x + B u,    y = C x + D u,
//! ```
//!
//! with `dp/dt = e` on an `I` bond and `dq/dt = f_in` on a `C` bond, and `y` every bond's effort
//! and flow (flow along the bond's direction). Transfer functions follow as
//! `G(s) = C (sI - A)^{-1} B + D`, computed exactly by elimination on the matrix `sI - A` of
//! rational functions. Everything is exact over [`SymRational`]: numeric parameters give rational
//! numbers, named ones stay symbols.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis, R. C. Rosenberg, *System Dynamics*, 5th ed., ch. 5-6.
//! - The report, appendix A.2, eq. 34-36 (figure 23).

use super::causality::{assign_causality, Causality};
use super::linear::{self, Treat};
use super::model::{BondGraph, NodeKind};
use super::BondGraphError;
use crate::symbolic::SymRational;
use serde::Serialize;

/// Which energy variable a state is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum EnergyVariable {
    /// The momentum `p` of an `I` element.
    Momentum,
    /// The displacement `q` of a `C` element.
    Displacement,
}

/// A state variable.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct StateVar {
    /// `p_<element>` or `q_<element>`.
    pub name: String,
    /// The storage element.
    pub element: String,
    /// Momentum or displacement.
    pub kind: EnergyVariable,
}

/// A bond variable named as an output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// The effort of a bond.
    Effort(usize),
    /// The flow of a bond, along its direction.
    Flow(usize),
}

/// The linear state-space model of a bond graph.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StateSpace {
    /// The states, in order.
    pub states: Vec<StateVar>,
    /// The input names (sources and unknown elements), in order.
    pub inputs: Vec<String>,
    /// The output names: `e_<bond>` and `f_<bond>` for every bond, in bond order.
    pub outputs: Vec<String>,
    /// `A` (states x states).
    pub a: Vec<Vec<SymRational>>,
    /// `B` (states x inputs).
    pub b: Vec<Vec<SymRational>>,
    /// `C` (outputs x states).
    pub c: Vec<Vec<SymRational>>,
    /// `D` (outputs x inputs).
    pub d: Vec<Vec<SymRational>>,
}

impl StateSpace {
    /// The output row of a signal.
    pub fn output_row(signal: Signal) -> usize {
        match signal {
            Signal::Effort(b) => linear::e(b),
            Signal::Flow(b) => linear::f(b),
        }
    }

    /// The index of the input named `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|n| n == name)
    }

    /// The index of the state named `name` (`p_Js`) or of the state of element `name`.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.states
            .iter()
            .position(|s| s.name == name || s.element == name)
    }

    /// `G(s) = C_i (sI - A)^{-1} B_j + D_ij` from input `j` to output row `i`, exactly.
    pub fn transfer_function(
        &self,
        input: usize,
        output: usize,
    ) -> Result<SymRational, BondGraphError> {
        let n = self.states.len();
        let s = SymRational::s();
        let mut m = vec![vec![SymRational::zero(); n]; n];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let sij = if i == j {
                    s.clone()
                } else {
                    SymRational::zero()
                };
                *x = sij.sub(&self.a[i][j]);
            }
        }
        let rhs: Vec<Vec<SymRational>> = (0..n).map(|i| vec![self.b[i][input].clone()]).collect();
        let x = linear::solve_dense(m, rhs).map_err(|_| BondGraphError::SingularSystem {
            what: "s I - A".to_string(),
        })?;
        let mut g = self.d[output][input].clone();
        for (k, xk) in x.iter().enumerate() {
            g = g.add(&self.c[output][k].mul(&xk[0]));
        }
        Ok(g)
    }

    /// Substitutes numbers or expressions for parameters in every matrix.
    pub fn substitute(
        &self,
        values: &std::collections::BTreeMap<String, SymRational>,
    ) -> Result<StateSpace, BondGraphError> {
        let sub = |m: &Vec<Vec<SymRational>>| -> Result<Vec<Vec<SymRational>>, BondGraphError> {
            m.iter()
                .map(|r| {
                    r.iter()
                        .map(|x| x.substitute_all(values).map_err(BondGraphError::Symbolic))
                        .collect()
                })
                .collect()
        };
        Ok(StateSpace {
            states: self.states.clone(),
            inputs: self.inputs.clone(),
            outputs: self.outputs.clone(),
            a: sub(&self.a)?,
            b: sub(&self.b)?,
            c: sub(&self.c)?,
            d: sub(&self.d)?,
        })
    }
}

/// The state-space model of `graph` (see the module documentation), with the causality used.
///
/// A mass `m = 2` on a spring `k = 50` and a damper `b = 3`, driven by a force, read from `.bg`
/// text: the states are the momentum `p` of the mass and the displacement `q` of the spring, with
/// `dp/dt = F - k q - (b/m) p` and `dq/dt = p/m`:
///
/// ```
/// use cauer::bondgraph::elaborate::{elaborate, ParameterMode};
/// use cauer::bondgraph::state_equations;
/// use cauer::number::{rat, ratio};
/// use cauer::symbolic::Env;
///
/// let source = "cauer 1
/// param m = 2 kg ; param k = 50 N/m ; param b = 3 N*s/m
/// bondgraph msd domain translational {
///   Se F ; 1 v ; I mass = m ; C spring stiffness k ; R damper = b
///   bond F -> v ; bond v -> mass ; bond v -> spring ; bond v -> damper
/// }
/// ";
/// let parsed = cauer::model::analyze(source);
/// assert!(parsed.diagnostics.is_empty());
/// let model = parsed.model.unwrap();
/// let (elab, diagnostics) = elaborate(&model, ParameterMode::Numeric, Env::new());
/// assert!(diagnostics.is_empty());
/// let (ss, _causality) = state_equations(elab.graph("msd").unwrap()).unwrap();
/// let names: Vec<&str> = ss.states.iter().map(|x| x.name.as_str()).collect();
/// assert_eq!(names, ["p_mass", "q_spring"]);
/// let a: Vec<Vec<_>> = ss.a.iter().map(|row| row.iter().map(|x| x.as_constant().unwrap()).collect()).collect();
/// assert_eq!(a, [[ratio(-3, 2), rat(-50)], [ratio(1, 2), rat(0)]]);
/// assert_eq!(ss.inputs, ["F"]);
/// assert_eq!(ss.b[0][0].as_constant(), Some(rat(1)));
/// ```
pub fn state_equations(graph: &BondGraph) -> Result<(StateSpace, Causality), BondGraphError> {
    let errors = graph.validate();
    if let Some(e) = errors.into_iter().next() {
        return Err(BondGraphError::Model(e));
    }
    let causality = assign_causality(graph);
    let derivative: Vec<String> = graph
        .nodes
        .iter()
        .enumerate()
        .filter(|(i, n)| n.kind.is_storage() && !causality.is_integral(graph, *i))
        .map(|(_, n)| n.name.clone())
        .collect();
    if !derivative.is_empty() {
        return Err(BondGraphError::DerivativeCausality {
            elements: derivative,
        });
    }
    let mut states = Vec::new();
    let mut inputs = Vec::new();
    for n in &graph.nodes {
        match n.kind {
            NodeKind::I(_) => states.push(StateVar {
                name: format!("p_{}", n.name),
                element: n.name.clone(),
                kind: EnergyVariable::Momentum,
            }),
            NodeKind::C(_) => states.push(StateVar {
                name: format!("q_{}", n.name),
                element: n.name.clone(),
                kind: EnergyVariable::Displacement,
            }),
            NodeKind::Se | NodeKind::Sf | NodeKind::Unknown(_) => inputs.push(n.name.clone()),
            _ => {}
        }
    }
    // A state equation divides by every inertance and compliance (`f = p / I`, `e = q / C`):
    // a zero there has no state equation, and is refused rather than read as 0.
    for n in &graph.nodes {
        if let NodeKind::I(v) | NodeKind::C(v) = &n.kind {
            if v.is_zero() {
                return Err(BondGraphError::ZeroStorage {
                    element: n.name.clone(),
                });
            }
        }
    }
    let ns = states.len();
    let ni = inputs.len();
    let mut treat = vec![Treat::Laplace; graph.nodes.len()];
    let (mut si, mut ii) = (0, 0);
    for (i, n) in graph.nodes.iter().enumerate() {
        treat[i] = match n.kind {
            NodeKind::I(_) => {
                si += 1;
                Treat::Momentum(si - 1)
            }
            NodeKind::C(_) => {
                si += 1;
                Treat::Displacement(si - 1)
            }
            NodeKind::Se | NodeKind::Unknown(_) => {
                ii += 1;
                Treat::EffortInput(ns + ii - 1)
            }
            NodeKind::Sf => {
                ii += 1;
                Treat::FlowInput(ns + ii - 1)
            }
            _ => Treat::Laplace,
        };
    }
    let sol = linear::build(graph, &treat, ns + ni).solve().map_err(|e| {
        BondGraphError::SingularSystem {
            what: format!(
                "the junction equations (at {})",
                unknown_label(graph, e.unknown)
            ),
        }
    })?;
    let mut a = Vec::new();
    let mut b = Vec::new();
    for st in &states {
        let n = graph.node_index(&st.element).unwrap_or(0);
        let bond = graph.bonds_at(n)[0];
        let row = match st.kind {
            EnergyVariable::Momentum => sol[linear::e(bond)].clone(),
            EnergyVariable::Displacement => {
                let flow = &sol[linear::f(bond)];
                if graph.bonds[bond].to == n {
                    flow.clone()
                } else {
                    flow.iter().map(|x| x.neg()).collect()
                }
            }
        };
        a.push(row[..ns].to_vec());
        b.push(row[ns..].to_vec());
    }
    let mut outputs = Vec::new();
    let mut c = Vec::new();
    let mut d = Vec::new();
    for (k, row) in sol.iter().enumerate() {
        let bond = k / 2;
        let prefix = if k.is_multiple_of(2) { "e" } else { "f" };
        outputs.push(format!("{prefix}_{}", graph.bond_label(bond)));
        c.push(row[..ns].to_vec());
        d.push(row[ns..].to_vec());
    }
    Ok((
        StateSpace {
            states,
            inputs,
            outputs,
            a,
            b,
            c,
            d,
        },
        causality,
    ))
}

/// The transfer function from source (or unknown element) `input` to `output`, computed directly
/// in the Laplace domain with every element by its impedance (unknown elements stay symbols
/// unless named as the input).
pub fn laplace_transfer(
    graph: &BondGraph,
    input: &str,
    output: Signal,
) -> Result<SymRational, BondGraphError> {
    let errors = graph.validate();
    if let Some(e) = errors.into_iter().next() {
        return Err(BondGraphError::Model(e));
    }
    let k = graph.node_index(input).ok_or_else(|| {
        BondGraphError::Model(super::model::ModelError::UnknownNode {
            name: input.to_string(),
        })
    })?;
    let mut treat = vec![Treat::Laplace; graph.nodes.len()];
    for (i, n) in graph.nodes.iter().enumerate() {
        treat[i] = match (&n.kind, i == k) {
            (NodeKind::Se, true) | (NodeKind::Unknown(_), true) => Treat::EffortInput(0),
            (NodeKind::Sf, true) => Treat::FlowInput(0),
            (NodeKind::Se, false) => Treat::ZeroEffort,
            (NodeKind::Sf, false) => Treat::ZeroFlow,
            _ => Treat::Laplace,
        };
    }
    if !matches!(treat[k], Treat::EffortInput(_) | Treat::FlowInput(_)) {
        return Err(BondGraphError::NotAnInput {
            name: input.to_string(),
        });
    }
    let sol =
        linear::build(graph, &treat, 1)
            .solve()
            .map_err(|e| BondGraphError::SingularSystem {
                what: format!(
                    "the Laplace-domain equations (at {})",
                    unknown_label(graph, e.unknown)
                ),
            })?;
    Ok(sol[StateSpace::output_row(output)][0].clone())
}

pub(crate) fn unknown_label(graph: &BondGraph, unknown: usize) -> String {
    let b = unknown / 2;
    let kind = if unknown.is_multiple_of(2) {
        "effort"
    } else {
        "flow"
    };
    if b < graph.bonds.len() {
        format!("the {kind} of bond {}", graph.bond_label(b))
    } else {
        format!("unknown {unknown}")
    }
}
