//! The catalogue of topologies searched by `form minimal`, with the exact properties the search
//! prunes by, and its rendering as the Markdown table of `docs/minimal.md`.
//!
//! The catalogue is built once per process ([`catalogue`]) from [`topology::enumerate`]; for each
//! topology it stores its behaviour at `s = 0` and `s = inf` ([`Topology::orders`]), the pattern
//! and degree of its impedance pair, its generic McMillan degree and the index of its dual.
//! The impedance formulas of the table are exact multivariate rational functions in `s` and the
//! element names ([`crate::symbolic::SymRational`]), collected by powers of `s`.

use super::topology::{self, Topology};
use super::MAX_ELEMENTS;
use crate::realization::ElementKind;
use crate::symbolic::SymRational;
use std::collections::HashMap;
use std::sync::OnceLock;

/// A topology of the catalogue with the properties the search uses.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The topology.
    pub topology: Topology,
    /// Its index among the topologies of its size.
    pub index: usize,
    /// The exponents of `Z` at `s = 0` and `s = inf`.
    pub orders: (i32, i32),
    /// The nonzero coefficients of the impedance pair `(N, D)`, ascending.
    pub pattern: (Vec<bool>, Vec<bool>),
    /// `max(deg N, deg D)` of the unreduced pair.
    pub pair_degree: usize,
    /// The McMillan degree for generic values.
    pub degree: usize,
    /// The index of the dual topology (same size).
    pub dual: usize,
    /// Inerters (`L`), springs (`C`), dampers (`R`).
    pub counts: (usize, usize, usize),
}

/// The catalogue by size (`catalogue()[n]`: the topologies of `n` elements), bridges included.
pub fn catalogue() -> &'static [Vec<Entry>] {
    static CATALOGUE: OnceLock<Vec<Vec<Entry>>> = OnceLock::new();
    CATALOGUE.get_or_init(|| build(MAX_ELEMENTS))
}

fn build(max: usize) -> Vec<Vec<Entry>> {
    let by_size = topology::enumerate(max, true);
    by_size
        .into_iter()
        .map(|list| {
            let index: HashMap<Topology, usize> = list
                .iter()
                .enumerate()
                .map(|(i, t)| (t.clone(), i))
                .collect();
            list.iter()
                .enumerate()
                .map(|(i, t)| {
                    let pattern = t.pattern();
                    let pair_degree = (pattern.0.len().max(pattern.1.len())).saturating_sub(1);
                    Entry {
                        topology: t.clone(),
                        index: i,
                        orders: t.orders(),
                        pair_degree,
                        pattern,
                        degree: topology::generic_degree(t),
                        dual: index.get(&t.dual().0).copied().unwrap_or(usize::MAX),
                        counts: (
                            t.count(ElementKind::Inductance),
                            t.count(ElementKind::Capacitance),
                            t.count(ElementKind::Resistance),
                        ),
                    }
                })
                .collect()
        })
        .collect()
}

/// The impedance of a topology as an exact rational function of `s` and its element names.
pub fn formula(t: &Topology) -> SymRational {
    let names = t.value_names();
    let mut i = 0;
    formula_rec(t, &names, &mut i)
}

fn formula_rec(t: &Topology, names: &[String], i: &mut usize) -> SymRational {
    match t {
        Topology::Leaf(k) => {
            let x = SymRational::var(&names[*i]);
            *i += 1;
            match k {
                ElementKind::Resistance => x,
                ElementKind::Inductance => x.mul(&SymRational::s()),
                ElementKind::Capacitance => x
                    .mul(&SymRational::s())
                    .inv()
                    .expect("a named capacitance is not zero"),
            }
        }
        Topology::Series(c) => c.iter().fold(SymRational::zero(), |acc, x| {
            acc.add(&formula_rec(x, names, i))
        }),
        Topology::Parallel(c) => c
            .iter()
            .fold(SymRational::zero(), |acc, x| {
                acc.add(&formula_rec(x, names, i).inv().expect("nonzero impedance"))
            })
            .inv()
            .expect("nonzero admittance"),
        Topology::Bridge(a) => {
            let z: Vec<SymRational> = a.iter().map(|x| formula_rec(x, names, i)).collect();
            let add = |a: &SymRational, b: &SymRational| a.add(b);
            let num = z[0]
                .mul(&z[1])
                .mul(&add(&z[2], &z[3]))
                .add(&z[2].mul(&z[3]).mul(&add(&z[0], &z[1])))
                .add(&z[4].mul(&add(&z[0], &z[2])).mul(&add(&z[1], &z[3])));
            let den = add(&z[0], &z[1])
                .mul(&add(&z[2], &z[3]))
                .add(&z[4].mul(&add(&add(&z[0], &z[1]), &add(&z[2], &z[3]))));
            num.div(&den).expect("a bridge of positive elements")
        }
    }
}

/// The largest size whose impedance formulas the table prints (larger ones are listed with their
/// properties only: a six-element formula runs to hundreds of terms).
pub const FORMULA_MAX_ELEMENTS: usize = 4;

/// The largest size the table lists one by one (the six-element topologies are counted only).
pub const TABLE_MAX_ELEMENTS: usize = 5;

/// The catalogue as Markdown (the body of `docs/minimal.md` below its introduction): the counts
/// by size, then one table per size.
pub fn markdown() -> String {
    let cat = catalogue();
    let mut out = String::new();
    out.push_str(
        "| elements | topologies | series-parallel | with a bridge |\n|---|---|---|---|\n",
    );
    for (n, list) in cat.iter().enumerate().skip(1) {
        let b = list.iter().filter(|e| e.topology.has_bridge()).count();
        out.push_str(&format!(
            "| {n} | {} | {} | {b} |\n",
            list.len(),
            list.len() - b
        ));
    }
    let ord = |o: i32| match o {
        -1 => "pole",
        0 => "finite",
        _ => "zero",
    };
    for (n, list) in cat.iter().enumerate().skip(1).take(TABLE_MAX_ELEMENTS) {
        out.push_str(&format!(
            "\n## {n} element{}\n\n",
            if n == 1 { "" } else { "s" }
        ));
        let with_formula = n <= FORMULA_MAX_ELEMENTS;
        out.push_str("| # | topology | dual | degree | Z(0) | Z(inf) | L, C, R |");
        if with_formula {
            out.push_str(" Z(s) |\n|---|---|---|---|---|---|---|---|\n");
        } else {
            out.push_str("\n|---|---|---|---|---|---|---|\n");
        }
        for e in list {
            out.push_str(&format!(
                "| {} | `{}` | {} | {} | {} | {} | {}, {}, {} |",
                e.index,
                e.topology.label(),
                e.dual,
                e.degree,
                ord(e.orders.0),
                ord(e.orders.1),
                e.counts.0,
                e.counts.1,
                e.counts.2
            ));
            if with_formula {
                out.push_str(&format!(" `{}` |\n", formula(&e.topology).to_plain()));
            } else {
                out.push('\n');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_topology_has_its_dual_in_the_catalogue() {
        for list in catalogue() {
            for e in list {
                assert!(e.dual < list.len(), "{}", e.topology);
                assert_eq!(list[e.dual].dual, e.index);
            }
        }
    }

    #[test]
    fn the_formula_of_a_ladder() {
        let t = Topology::Series(vec![
            Topology::Leaf(ElementKind::Resistance),
            Topology::Parallel(vec![
                Topology::Leaf(ElementKind::Inductance),
                Topology::Leaf(ElementKind::Capacitance),
            ]),
        ]);
        let f = formula(&t).to_plain();
        assert!(
            f.contains("L1") && f.contains("C1") && f.contains("R1"),
            "{f}"
        );
    }
}
