//! The bond graph's equations as a sparse linear system, and its exact solution.
//!
//! Unknowns are the effort and flow of every bond (`e_b` has index `2 b`, `f_b` index `2 b + 1`).
//! Every node contributes as many equations as it has bonds (see [`super::model`] for the laws),
//! so a well-posed graph gives a square system `M z = R k` in the knowns `k` (inputs, states or
//! port variables). It is solved by Gauss-Jordan elimination over [`SymRational`], choosing as
//! pivot the simplest entry in the column (constants first, then fewest terms) from the sparsest
//! row; fill-in stays small because most rows are junction identities `e_a = e_b`.

use super::model::{BondGraph, NodeKind, UnknownForm};
use crate::symbolic::SymRational;
use std::collections::BTreeMap;

/// How a one-port node enters the equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Treat {
    /// Its Laplace-domain law (R, C, I, unknown).
    Laplace,
    /// Its effort is known number `k` (`Se`, or an unknown element taken as a torque input).
    EffortInput(usize),
    /// The flow it delivers is known number `k` (`Sf`).
    FlowInput(usize),
    /// An `I` whose momentum is known number `k`: `f_in = p / I`.
    Momentum(usize),
    /// A `C` whose displacement is known number `k`: `e = q / C`.
    Displacement(usize),
    /// No equation: the bond's variables are free (port 1 of a two-port).
    Open,
    /// The bond's effort is `sign * k_e` and its flow `k_f` (port 2 of a two-port).
    Fixed { e: usize, f: usize, sign: i64 },
    /// The bond is silenced: zero effort (an unused effort source).
    ZeroEffort,
    /// Zero flow (an unused flow source).
    ZeroFlow,
}

/// Errors of the linear solve.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Singular {
    /// The unknown index left without a pivot.
    pub unknown: usize,
}

type Row = BTreeMap<usize, SymRational>;

/// A map from a bond to the index of one of its variables.
type Index = fn(usize) -> usize;

/// A square sparse system `M z = R k`: `M` in columns `0..n`, `-R` in columns `n..n + m`.
pub(crate) struct LinearSystem {
    n: usize,
    m: usize,
    rows: Vec<Row>,
}

impl LinearSystem {
    fn push(&mut self, coeffs: Vec<(usize, SymRational)>, knowns: Vec<(usize, SymRational)>) {
        let mut row = Row::new();
        for (j, c) in coeffs {
            add_into(&mut row, j, c);
        }
        for (k, c) in knowns {
            add_into(&mut row, self.n + k, c.neg());
        }
        self.rows.push(row);
    }

    /// Solves for every unknown as a combination of the knowns: `z[i] = sum_k out[i][k] k_k`.
    #[allow(clippy::needless_range_loop)]
    pub(crate) fn solve(mut self) -> Result<Vec<Vec<SymRational>>, Singular> {
        let n = self.n;
        let mut pivot_row_of = vec![usize::MAX; n];
        let mut used = vec![false; self.rows.len()];
        for col in 0..n {
            let mut best: Option<(usize, (usize, usize, usize))> = None;
            for (r, row) in self.rows.iter().enumerate() {
                if used[r] {
                    continue;
                }
                if let Some(v) = row.get(&col) {
                    let cost = (complexity(v), row.len(), r);
                    if best.as_ref().is_none_or(|(_, c)| cost < *c) {
                        best = Some((r, cost));
                    }
                }
            }
            let Some((p, _)) = best else {
                return Err(Singular { unknown: col });
            };
            used[p] = true;
            pivot_row_of[col] = p;
            let pv = self.rows[p][&col].clone();
            let inv = pv.inv().map_err(|_| Singular { unknown: col })?;
            let prow: Row = self.rows[p]
                .iter()
                .map(|(j, v)| (*j, v.mul(&inv)))
                .collect();
            self.rows[p] = prow.clone();
            for r in 0..self.rows.len() {
                if r == p {
                    continue;
                }
                let Some(f) = self.rows[r].get(&col).cloned() else {
                    continue;
                };
                let row = &mut self.rows[r];
                for (j, v) in &prow {
                    add_into(row, *j, v.mul(&f).neg());
                }
                row.remove(&col);
            }
        }
        let mut out = vec![vec![SymRational::zero(); self.m]; n];
        for (col, &p) in pivot_row_of.iter().enumerate() {
            for (j, v) in &self.rows[p] {
                if *j >= n {
                    out[col][*j - n] = v.neg();
                }
            }
        }
        Ok(out)
    }
}

fn add_into(row: &mut Row, j: usize, c: SymRational) {
    if c.is_zero() {
        return;
    }
    let sum = match row.get(&j) {
        Some(v) => v.add(&c),
        None => c,
    };
    if sum.is_zero() {
        row.remove(&j);
    } else {
        row.insert(j, sum);
    }
}

fn complexity(v: &SymRational) -> usize {
    if v.as_constant().is_some() {
        0
    } else {
        v.num().len() + v.den().len()
    }
}

/// The index of `e_b`.
pub(crate) fn e(b: usize) -> usize {
    2 * b
}

/// The index of `f_b`.
pub(crate) fn f(b: usize) -> usize {
    2 * b + 1
}

/// Builds the equations of `graph`, each one-port node treated as `treat[node]` (junctions and
/// two-port elements always by their laws), with `m` knowns.
pub(crate) fn build(graph: &BondGraph, treat: &[Treat], m: usize) -> LinearSystem {
    let s = SymRational::s();
    let one = SymRational::one;
    let mut sys = LinearSystem {
        n: 2 * graph.bonds.len(),
        m,
        rows: Vec::new(),
    };
    for (i, node) in graph.nodes.iter().enumerate() {
        let at = graph.bonds_at(i);
        if node.kind.is_one_port() {
            let Some(&b) = at.first() else { continue };
            // Sign of the flow into the element along its bond.
            let sigma = if graph.bonds[b].to == i {
                SymRational::one()
            } else {
                SymRational::int(-1)
            };
            match (treat[i], &node.kind) {
                (Treat::Open, _) => {}
                (Treat::Fixed { e: ke, f: kf, sign }, _) => {
                    sys.push(vec![(e(b), one())], vec![(ke, SymRational::int(sign))]);
                    sys.push(vec![(f(b), one())], vec![(kf, one())]);
                }
                (Treat::EffortInput(k), _) => sys.push(vec![(e(b), one())], vec![(k, one())]),
                (Treat::FlowInput(k), _) => {
                    sys.push(vec![(f(b), sigma.neg())], vec![(k, one())]);
                }
                (Treat::ZeroEffort, _) => sys.push(vec![(e(b), one())], vec![]),
                (Treat::ZeroFlow, _) => sys.push(vec![(f(b), one())], vec![]),
                (Treat::Momentum(k), NodeKind::I(inertance)) => {
                    // A zero inertance is refused before the system is built (`state.rs`).
                    let inv = inertance.inv().unwrap_or_else(|_| SymRational::zero());
                    sys.push(vec![(f(b), sigma)], vec![(k, inv)]);
                }
                (Treat::Displacement(k), NodeKind::C(compliance)) => {
                    let inv = compliance.inv().unwrap_or_else(|_| SymRational::zero());
                    sys.push(vec![(e(b), one())], vec![(k, inv)]);
                }
                (_, NodeKind::R(r)) => {
                    sys.push(vec![(e(b), one()), (f(b), r.mul(&sigma).neg())], vec![]);
                }
                (_, NodeKind::C(c)) => {
                    sys.push(vec![(f(b), sigma), (e(b), c.mul(&s).neg())], vec![]);
                }
                (_, NodeKind::I(inertance)) => {
                    let z = inertance.mul(&s).mul(&sigma).neg();
                    sys.push(vec![(e(b), one()), (f(b), z)], vec![]);
                }
                (_, NodeKind::Unknown(UnknownForm::Impedance)) => {
                    let z = SymRational::var(&node.name).mul(&sigma).neg();
                    sys.push(vec![(e(b), one()), (f(b), z)], vec![]);
                }
                (_, NodeKind::Unknown(UnknownForm::Admittance)) => {
                    let y = SymRational::var(&node.name).neg();
                    sys.push(vec![(f(b), sigma), (e(b), y)], vec![]);
                }
                // Sources always come with an input treatment; keep the system square otherwise.
                (_, NodeKind::Se) => sys.push(vec![(e(b), one())], vec![]),
                (_, NodeKind::Sf) => sys.push(vec![(f(b), one())], vec![]),
                (_, _) => {}
            }
            continue;
        }
        let tau = |b: usize| {
            if graph.bonds[b].to == i {
                SymRational::one()
            } else {
                SymRational::int(-1)
            }
        };
        match &node.kind {
            NodeKind::Zero | NodeKind::One => {
                let (same, summed): (Index, Index) = if matches!(node.kind, NodeKind::Zero) {
                    (e, f)
                } else {
                    (f, e)
                };
                for w in at.windows(2) {
                    sys.push(
                        vec![(same(w[0]), one()), (same(w[1]), SymRational::int(-1))],
                        vec![],
                    );
                }
                if !at.is_empty() {
                    sys.push(at.iter().map(|&b| (summed(b), tau(b))).collect(), vec![]);
                }
            }
            NodeKind::Tf(n) | NodeKind::Gy(n) => {
                let b_in = at.iter().copied().find(|&b| graph.bonds[b].to == i);
                let b_out = at.iter().copied().find(|&b| graph.bonds[b].from == i);
                let (Some(bi), Some(bo)) = (b_in, b_out) else {
                    continue;
                };
                if matches!(node.kind, NodeKind::Tf(_)) {
                    sys.push(vec![(e(bi), one()), (e(bo), n.neg())], vec![]);
                    sys.push(vec![(f(bo), one()), (f(bi), n.neg())], vec![]);
                } else {
                    sys.push(vec![(e(bi), one()), (f(bo), n.neg())], vec![]);
                    sys.push(vec![(e(bo), one()), (f(bi), n.neg())], vec![]);
                }
            }
            _ => {}
        }
    }
    sys
}

/// Solves the dense square system `m x = rhs` (several right-hand sides) exactly.
pub(crate) fn solve_dense(
    m: Vec<Vec<SymRational>>,
    rhs: Vec<Vec<SymRational>>,
) -> Result<Vec<Vec<SymRational>>, Singular> {
    let n = m.len();
    let k = rhs.first().map_or(0, |r| r.len());
    let mut sys = LinearSystem {
        n,
        m: k,
        rows: Vec::new(),
    };
    for (row, r) in m.into_iter().zip(rhs) {
        sys.push(
            row.into_iter().enumerate().collect(),
            r.into_iter().enumerate().collect(),
        );
    }
    sys.solve()
}
