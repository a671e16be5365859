//! Two-terminal topologies of `R`, `L`, `C` elements: series-parallel trees and bridges, each
//! enumerated once in a canonical form.
//!
//! A [`Topology`] has no values: its leaves are element kinds, numbered depth first (the values
//! of a network are given in that order). Canonical form:
//! - a series node has no series child and a parallel node no parallel child (they are
//!   flattened), and the children of both are sorted by the derived order of [`Topology`];
//! - a series or parallel node has at most one leaf child of each kind (two resistances in
//!   series are one resistance), so no homogeneous part of more than one element exists;
//! - a bridge has terminals `a`, `b`, inner nodes `c`, `d` and arms `[a-c, a-d, c-b, d-b, c-d]`;
//!   of the four orderings related by swapping `c` with `d` and `a` with `b` (the impedance is
//!   reciprocal) the smallest is kept.
//!
//! The bridge's impedance, with arm impedances `Z1 .. Z5` in that order, is
//!
//! ```text
//! Z = [Z1 Z2 (Z3 + Z4) + Z3 Z4 (Z1 + Z2) + Z5 (Z1 + Z3)(Z2 + Z4)]
//!     / [(Z1 + Z2)(Z3 + Z4) + Z5 (Z1 + Z2 + Z3 + Z4)],
//! ```
//!
//! which is `(Z1 + Z3) || (Z2 + Z4)` when the bridge arm is open (`Z5 -> inf`) and
//! `Z1 || Z2 + Z3 || Z4` when it is a short (`Z5 = 0`). Every coefficient of the numerator and
//! denominator of any topology's impedance, written over the common denominator of its element
//! impedances, is a polynomial with positive coefficients in the element values: which powers of
//! `s` appear does not depend on the (positive) values ([`Topology::pattern`]).
//!
//! The dual of a topology ([`Topology::dual`]) swaps series and parallel and `L` with `C`; the dual
//! of a bridge is the bridge with the arms `[a-c, c-b, a-d, d-b, c-d]` read as
//! `[Z1, Z3, Z2, Z4, Z5]` dualized (the planar dual of the Wheatstone bridge is a Wheatstone
//! bridge). With values `R -> 1/R`, `L -> C`, `C -> L` the dual's impedance is `1 / Z`.

use crate::number::Rational;
use crate::poly::Poly;
use crate::realization::network::{ElementKind, Network};
use num_complex::Complex64;
use num_traits::{One, Zero};
use std::fmt;

/// A two-terminal topology without values (see the module documentation).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Topology {
    /// One element.
    Leaf(ElementKind),
    /// Members whose impedances add (at least two, none a series node).
    Series(Vec<Topology>),
    /// Members whose admittances add (at least two, none a parallel node).
    Parallel(Vec<Topology>),
    /// A Wheatstone bridge: arms `a-c`, `a-d`, `c-b`, `d-b`, `c-d`.
    Bridge(Box<[Topology; 5]>),
}

/// The bridge orderings that give the same impedance (swap `c`/`d`, swap `a`/`b`, both).
const BRIDGE_SYMMETRIES: [[usize; 5]; 4] = [
    [0, 1, 2, 3, 4],
    [1, 0, 3, 2, 4],
    [2, 3, 0, 1, 4],
    [3, 2, 1, 0, 4],
];

/// A polynomial in `s` with `f64` coefficients, ascending (for patterns and fast evaluation).
type Pair<T> = (Poly<T>, Poly<T>);

impl Topology {
    /// The number of elements.
    pub fn size(&self) -> usize {
        match self {
            Topology::Leaf(_) => 1,
            Topology::Series(c) | Topology::Parallel(c) => c.iter().map(Topology::size).sum(),
            Topology::Bridge(a) => a.iter().map(Topology::size).sum(),
        }
    }

    /// The element kinds in value order (depth first).
    pub fn kinds(&self) -> Vec<ElementKind> {
        let mut out = Vec::new();
        self.collect_kinds(&mut out);
        out
    }

    fn collect_kinds(&self, out: &mut Vec<ElementKind>) {
        match self {
            Topology::Leaf(k) => out.push(*k),
            Topology::Series(c) | Topology::Parallel(c) => {
                c.iter().for_each(|x| x.collect_kinds(out))
            }
            Topology::Bridge(a) => a.iter().for_each(|x| x.collect_kinds(out)),
        }
    }

    /// The number of elements of `kind`.
    pub fn count(&self, kind: ElementKind) -> usize {
        self.kinds().into_iter().filter(|k| *k == kind).count()
    }

    /// Whether the topology contains a bridge.
    pub fn has_bridge(&self) -> bool {
        match self {
            Topology::Leaf(_) => false,
            Topology::Series(c) | Topology::Parallel(c) => c.iter().any(Topology::has_bridge),
            Topology::Bridge(_) => true,
        }
    }

    /// The exponents `(o0, oinf)` with `Z ~ c0 s^o0` as `s -> 0` and `Z ~ cinf s^oinf` as
    /// `s -> inf` (each in `-1, 0, 1`), the same for all positive values. A series node takes the
    /// most singular member at each end (positive leading coefficients cannot cancel), a parallel
    /// node the least; a bridge is bounded by its two limits (`Z5` open and short), which agree at
    /// each end because the order of each arm there decides whether it is open or a short.
    pub fn orders(&self) -> (i32, i32) {
        match self {
            Topology::Leaf(ElementKind::Resistance) => (0, 0),
            Topology::Leaf(ElementKind::Inductance) => (1, 1),
            Topology::Leaf(ElementKind::Capacitance) => (-1, -1),
            Topology::Series(c) => {
                let o: Vec<(i32, i32)> = c.iter().map(Topology::orders).collect();
                (
                    o.iter().map(|x| x.0).min().unwrap_or(0),
                    o.iter().map(|x| x.1).max().unwrap_or(0),
                )
            }
            Topology::Parallel(c) => {
                let o: Vec<(i32, i32)> = c.iter().map(Topology::orders).collect();
                (
                    o.iter().map(|x| x.0).max().unwrap_or(0),
                    o.iter().map(|x| x.1).min().unwrap_or(0),
                )
            }
            Topology::Bridge(_) => {
                // The exact leading exponents come from the pattern of the impedance pair, whose
                // coefficients are positive polynomials in the values.
                let (n, d) = self.pair_at_ones();
                let low = |p: &Poly<Rational>| p.ascending().iter().position(|c| !c.is_zero());
                let o0 = low(&n).unwrap_or(0) as i32 - low(&d).unwrap_or(0) as i32;
                let oi = n.degree_or_zero() as i32 - d.degree_or_zero() as i32;
                (o0, oi)
            }
        }
    }

    /// The impedance pair `(N, D)` with every value 1 (exact integers): its nonzero coefficients
    /// are exactly those nonzero for every positive value.
    fn pair_at_ones(&self) -> Pair<Rational> {
        let ones = vec![Rational::one(); self.size()];
        self.pair(&ones)
    }

    /// Which coefficients of the unreduced pair `(N, D)` are nonzero (ascending powers of `s`),
    /// the same for all positive values.
    pub fn pattern(&self) -> (Vec<bool>, Vec<bool>) {
        let (n, d) = self.pair_at_ones();
        let nz = |p: &Poly<Rational>| p.ascending().iter().map(|c| !c.is_zero()).collect();
        (nz(&n), nz(&d))
    }

    /// The exact impedance pair `(N, D)`, `Z = N / D`, for the values `v` (in value order), built
    /// with polynomial products only (not reduced).
    pub fn pair(&self, v: &[Rational]) -> Pair<Rational> {
        let mut i = 0;
        self.pair_rec(v, &mut i)
    }

    fn pair_rec(&self, v: &[Rational], i: &mut usize) -> Pair<Rational> {
        type P = Poly<Rational>;
        let s = |a: &Rational| P::monomial(a.clone(), 1);
        match self {
            Topology::Leaf(k) => {
                let x = &v[*i];
                *i += 1;
                match k {
                    ElementKind::Resistance => (P::constant(x.clone()), P::one()),
                    ElementKind::Inductance => (s(x), P::one()),
                    ElementKind::Capacitance => (P::one(), s(x)),
                }
            }
            Topology::Series(c) => {
                let mut acc = (P::zero(), P::one());
                for x in c {
                    let (n, d) = x.pair_rec(v, i);
                    acc = (acc.0 * d.clone() + n * acc.1.clone(), acc.1 * d);
                }
                acc
            }
            Topology::Parallel(c) => {
                let mut acc: Option<Pair<Rational>> = None;
                for x in c {
                    let (n, d) = x.pair_rec(v, i);
                    acc = Some(match acc {
                        None => (n, d),
                        Some((an, ad)) => (an.clone() * n.clone(), ad * n + d * an),
                    });
                }
                acc.expect("a parallel node has members")
            }
            Topology::Bridge(a) => {
                let p: Vec<Pair<Rational>> = a.iter().map(|x| x.pair_rec(v, i)).collect();
                bridge_pair(&p)
            }
        }
    }

    /// The impedance at `s` for the values `v` (value order), in `f64` complex arithmetic.
    pub fn eval(&self, v: &[f64], s: Complex64) -> Complex64 {
        let mut i = 0;
        self.eval_rec(v, s, &mut i)
    }

    fn eval_rec(&self, v: &[f64], s: Complex64, i: &mut usize) -> Complex64 {
        match self {
            Topology::Leaf(k) => {
                let x = v[*i];
                *i += 1;
                match k {
                    ElementKind::Resistance => Complex64::new(x, 0.0),
                    ElementKind::Inductance => s * x,
                    ElementKind::Capacitance => (s * x).inv(),
                }
            }
            Topology::Series(c) => c
                .iter()
                .fold(Complex64::zero(), |acc, x| acc + x.eval_rec(v, s, i)),
            Topology::Parallel(c) => c
                .iter()
                .fold(Complex64::zero(), |acc, x| acc + x.eval_rec(v, s, i).inv())
                .inv(),
            Topology::Bridge(a) => {
                let z1 = a[0].eval_rec(v, s, i);
                let z2 = a[1].eval_rec(v, s, i);
                let z3 = a[2].eval_rec(v, s, i);
                let z4 = a[3].eval_rec(v, s, i);
                let z5 = a[4].eval_rec(v, s, i);
                let num = z1 * z2 * (z3 + z4) + z3 * z4 * (z1 + z2) + z5 * (z1 + z3) * (z2 + z4);
                let den = (z1 + z2) * (z3 + z4) + z5 * (z1 + z2 + z3 + z4);
                num / den
            }
        }
    }

    /// The series-parallel [`Network`] with the values `v` (value order), or `None` for a
    /// topology with a bridge (a [`Network`] is a series-parallel tree).
    pub fn network(&self, v: &[Network]) -> Option<Network> {
        let mut i = 0;
        self.network_rec(v, &mut i)
    }

    fn network_rec(&self, v: &[Network], i: &mut usize) -> Option<Network> {
        match self {
            Topology::Leaf(_) => {
                *i += 1;
                Some(v[*i - 1].clone())
            }
            Topology::Series(c) => Some(Network::Series(
                c.iter()
                    .map(|x| x.network_rec(v, i))
                    .collect::<Option<_>>()?,
            )),
            Topology::Parallel(c) => Some(Network::Parallel(
                c.iter()
                    .map(|x| x.network_rec(v, i))
                    .collect::<Option<_>>()?,
            )),
            Topology::Bridge(_) => None,
        }
    }

    /// The dual topology (series and parallel swapped, `L` and `C` swapped), in canonical form,
    /// with the permutation `perm` such that value `k` of `self` is value `perm[k]` of the dual.
    pub fn dual(&self) -> (Topology, Vec<usize>) {
        // Tag the leaves with their value index first, so that the reordering of bridge arms by
        // the dual and the canonicalization carry the indices along.
        let canon = self.tag(&mut 0).dual().canonical();
        let mut order = Vec::new();
        canon.leaf_tags(&mut order);
        let mut perm = vec![0; order.len()];
        for (new, old) in order.iter().enumerate() {
            perm[*old] = new;
        }
        (canon.untag(), perm)
    }

    fn tag(&self, next: &mut usize) -> Tagged {
        match self {
            Topology::Leaf(k) => {
                *next += 1;
                Tagged::Leaf(*k, *next - 1)
            }
            Topology::Series(c) => Tagged::Series(c.iter().map(|x| x.tag(next)).collect()),
            Topology::Parallel(c) => Tagged::Parallel(c.iter().map(|x| x.tag(next)).collect()),
            Topology::Bridge(a) => {
                let v: Vec<Tagged> = a.iter().map(|x| x.tag(next)).collect();
                Tagged::Bridge(v)
            }
        }
    }

    /// A one-line form with numbered elements, such as `R1 + (L1 || C1)`.
    pub fn label(&self) -> String {
        let mut counters = [0usize; 3];
        let mut out = String::new();
        self.label_rec(&mut counters, &mut out, true);
        out
    }

    /// The names of the values in value order (`R1`, `L1`, `C1`, `R2`, ...), as in [`Self::label`].
    pub fn value_names(&self) -> Vec<String> {
        let mut counters = [0usize; 3];
        self.kinds()
            .into_iter()
            .map(|k| {
                let i = kind_index(k);
                counters[i] += 1;
                format!("{}{}", k.symbol(), counters[i])
            })
            .collect()
    }

    fn label_rec(&self, counters: &mut [usize; 3], out: &mut String, top: bool) {
        match self {
            Topology::Leaf(k) => {
                let i = kind_index(*k);
                counters[i] += 1;
                out.push_str(&format!("{}{}", k.symbol(), counters[i]));
            }
            Topology::Series(c) | Topology::Parallel(c) => {
                let sep = if matches!(self, Topology::Series(_)) {
                    " + "
                } else {
                    " || "
                };
                if !top {
                    out.push('(');
                }
                for (j, x) in c.iter().enumerate() {
                    if j > 0 {
                        out.push_str(sep);
                    }
                    x.label_rec(counters, out, false);
                }
                if !top {
                    out.push(')');
                }
            }
            Topology::Bridge(a) => {
                out.push_str("bridge[");
                for (j, x) in a.iter().enumerate() {
                    if j > 0 {
                        out.push_str(", ");
                    }
                    x.label_rec(counters, out, true);
                }
                out.push(']');
            }
        }
    }
}

impl fmt::Display for Topology {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.label())
    }
}

fn kind_index(k: ElementKind) -> usize {
    match k {
        ElementKind::Resistance => 0,
        ElementKind::Inductance => 1,
        ElementKind::Capacitance => 2,
    }
}

/// The bridge's impedance pair from its arms' pairs (module documentation), every product
/// multiplied through by `d1 d2 d3 d4 d5`.
pub(crate) fn bridge_pair(p: &[Pair<Rational>]) -> Pair<Rational> {
    bridge_pair_with(
        p,
        |a, b| a.clone() * b.clone(),
        |a, b| a.clone() + b.clone(),
    )
}

/// [`bridge_pair`] over any ring of polynomials, given its product `m` and sum `a`.
pub(crate) fn bridge_pair_with<P>(
    p: &[(P, P)],
    m: impl Fn(&P, &P) -> P,
    a: impl Fn(&P, &P) -> P,
) -> (P, P) {
    let (n1, d1) = (&p[0].0, &p[0].1);
    let (n2, d2) = (&p[1].0, &p[1].1);
    let (n3, d3) = (&p[2].0, &p[2].1);
    let (n4, d4) = (&p[3].0, &p[3].1);
    let (n5, d5) = (&p[4].0, &p[4].1);
    let s12 = a(&m(n1, d2), &m(n2, d1));
    let s34 = a(&m(n3, d4), &m(n4, d3));
    let s13 = a(&m(n1, d3), &m(n3, d1));
    let s24 = a(&m(n2, d4), &m(n4, d2));
    let num = a(
        &a(&m(&m(&m(n1, n2), &s34), d5), &m(&m(&m(n3, n4), &s12), d5)),
        &m(&m(n5, &s13), &s24),
    );
    let d34 = m(d3, d4);
    let d12 = m(d1, d2);
    let sum4 = a(&m(&s12, &d34), &m(&s34, &d12));
    let den = a(&m(&m(&s12, &s34), d5), &m(n5, &sum4));
    (num, den)
}

/// A topology whose leaves carry their original index, to follow values through a
/// canonicalization.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
enum Tagged {
    Leaf(ElementKind, usize),
    Series(Vec<Tagged>),
    Parallel(Vec<Tagged>),
    Bridge(Vec<Tagged>),
}

impl Tagged {
    /// The dual (see the module documentation): kinds `L`, `C` swapped, series and parallel
    /// swapped, bridge arms `[Z1, Z3, Z2, Z4, Z5]`.
    fn dual(&self) -> Tagged {
        match self {
            Tagged::Leaf(k, t) => Tagged::Leaf(
                match k {
                    ElementKind::Resistance => ElementKind::Resistance,
                    ElementKind::Inductance => ElementKind::Capacitance,
                    ElementKind::Capacitance => ElementKind::Inductance,
                },
                *t,
            ),
            Tagged::Series(c) => Tagged::Parallel(c.iter().map(Tagged::dual).collect()),
            Tagged::Parallel(c) => Tagged::Series(c.iter().map(Tagged::dual).collect()),
            Tagged::Bridge(a) => {
                let d: Vec<Tagged> = a.iter().map(Tagged::dual).collect();
                Tagged::Bridge(vec![
                    d[0].clone(),
                    d[2].clone(),
                    d[1].clone(),
                    d[3].clone(),
                    d[4].clone(),
                ])
            }
        }
    }

    fn untag(&self) -> Topology {
        match self {
            Tagged::Leaf(k, _) => Topology::Leaf(*k),
            Tagged::Series(c) => Topology::Series(c.iter().map(Tagged::untag).collect()),
            Tagged::Parallel(c) => Topology::Parallel(c.iter().map(Tagged::untag).collect()),
            Tagged::Bridge(a) => Topology::Bridge(Box::new([
                a[0].untag(),
                a[1].untag(),
                a[2].untag(),
                a[3].untag(),
                a[4].untag(),
            ])),
        }
    }

    fn leaf_tags(&self, out: &mut Vec<usize>) {
        match self {
            Tagged::Leaf(_, t) => out.push(*t),
            Tagged::Series(c) | Tagged::Parallel(c) | Tagged::Bridge(c) => {
                c.iter().for_each(|x| x.leaf_tags(out))
            }
        }
    }

    /// Flattens nested series (parallel) nodes and sorts members by their untagged topology;
    /// bridges take their smallest symmetric ordering.
    fn canonical(&self) -> Tagged {
        match self {
            Tagged::Leaf(..) => self.clone(),
            Tagged::Series(c) | Tagged::Parallel(c) => {
                let series = matches!(self, Tagged::Series(_));
                let mut flat = Vec::new();
                for x in c.iter().map(Tagged::canonical) {
                    match x {
                        Tagged::Series(i) if series => flat.extend(i),
                        Tagged::Parallel(i) if !series => flat.extend(i),
                        other => flat.push(other),
                    }
                }
                flat.sort_by_key(|x| x.untag());
                if series {
                    Tagged::Series(flat)
                } else {
                    Tagged::Parallel(flat)
                }
            }
            Tagged::Bridge(a) => {
                let arms: Vec<Tagged> = a.iter().map(Tagged::canonical).collect();
                let best = BRIDGE_SYMMETRIES
                    .iter()
                    .map(|perm| perm.iter().map(|&k| arms[k].clone()).collect::<Vec<_>>())
                    .min_by_key(|v| v.iter().map(Tagged::untag).collect::<Vec<_>>())
                    .expect("four orderings");
                Tagged::Bridge(best)
            }
        }
    }
}

/// Every canonical topology with exactly `n` elements (`n >= 1`), series-parallel ones and
/// those with bridges (`bridges`), in a deterministic order.
pub fn enumerate(max: usize, bridges: bool) -> Vec<Vec<Topology>> {
    // by_size[n]: all topologies of size n; nonseries / nonparallel: those allowed as members.
    let mut by_size: Vec<Vec<Topology>> = vec![Vec::new(); max + 1];
    for n in 1..=max {
        let mut all: Vec<Topology> = Vec::new();
        if n == 1 {
            for k in [
                ElementKind::Resistance,
                ElementKind::Inductance,
                ElementKind::Capacitance,
            ] {
                all.push(Topology::Leaf(k));
            }
        } else {
            for series in [true, false] {
                // Candidate members: every topology of size < n that is not of the same node kind,
                // sorted, so that non-decreasing index sequences are the sorted member lists.
                let mut members: Vec<&Topology> = (1..n)
                    .flat_map(|m| by_size[m].iter())
                    .filter(|t| {
                        if series {
                            !matches!(t, Topology::Series(_))
                        } else {
                            !matches!(t, Topology::Parallel(_))
                        }
                    })
                    .collect();
                members.sort();
                let mut chosen = Vec::new();
                combine(&members, 0, n, &mut chosen, &mut |c: &[&Topology]| {
                    if c.len() < 2 {
                        return;
                    }
                    // At most one leaf of each kind among the members.
                    let mut seen = [false; 3];
                    for t in c {
                        if let Topology::Leaf(k) = t {
                            let i = kind_index(*k);
                            if seen[i] {
                                return;
                            }
                            seen[i] = true;
                        }
                    }
                    let v: Vec<Topology> = c.iter().map(|t| (*t).clone()).collect();
                    all.push(if series {
                        Topology::Series(v)
                    } else {
                        Topology::Parallel(v)
                    });
                });
            }
            if bridges && n >= 5 {
                let mut seen = std::collections::BTreeSet::new();
                bridge_arms(&by_size, n, &mut Vec::new(), &mut |arms: &[&Topology]| {
                    let kinds: Vec<ElementKind> = arms.iter().flat_map(|a| a.kinds()).collect();
                    if kinds.iter().all(|k| *k == kinds[0]) {
                        return;
                    }
                    let best = BRIDGE_SYMMETRIES
                        .iter()
                        .map(|perm| perm.iter().map(|&k| arms[k].clone()).collect::<Vec<_>>())
                        .min()
                        .expect("four orderings");
                    if seen.insert(best.clone()) {
                        all.push(Topology::Bridge(Box::new([
                            best[0].clone(),
                            best[1].clone(),
                            best[2].clone(),
                            best[3].clone(),
                            best[4].clone(),
                        ])));
                    }
                });
            }
        }
        all.sort();
        all.dedup();
        by_size[n] = all;
    }
    by_size
}

/// Calls `f` with every non-decreasing sequence of `members` (from index `start`) whose sizes sum
/// to `left`.
fn combine<'a>(
    members: &[&'a Topology],
    start: usize,
    left: usize,
    chosen: &mut Vec<&'a Topology>,
    f: &mut dyn FnMut(&[&'a Topology]),
) {
    if left == 0 {
        f(chosen);
        return;
    }
    for i in start..members.len() {
        let sz = members[i].size();
        if sz > left {
            continue;
        }
        chosen.push(members[i]);
        combine(members, i, left - sz, chosen, f);
        chosen.pop();
    }
}

/// Calls `f` with every choice of five arms (topologies of `by_size`) whose sizes sum to `left`.
fn bridge_arms<'a>(
    by_size: &'a [Vec<Topology>],
    left: usize,
    chosen: &mut Vec<&'a Topology>,
    f: &mut dyn FnMut(&[&'a Topology]),
) {
    let arms_left = 5 - chosen.len();
    if arms_left == 0 {
        if left == 0 {
            f(chosen);
        }
        return;
    }
    if left < arms_left {
        return;
    }
    for size in 1..=(left - (arms_left - 1)) {
        for t in &by_size[size] {
            chosen.push(t);
            bridge_arms(by_size, left - size, chosen, f);
            chosen.pop();
        }
    }
}

/// The reduced degree of the topology's impedance for generic values: the McMillan degree
/// `max(deg N, deg D)` after cancelling the gcd, at the fixed values `2, 3, 5, 7, 11, 13`
/// (a cancellation that holds for these values and not generically is
/// not known for networks of six elements; the search treats the degree only as a bound).
pub fn generic_degree(t: &Topology) -> usize {
    let primes = [2i64, 3, 5, 7, 11, 13, 17, 19];
    let v: Vec<Rational> = (0..t.size())
        .map(|k| Rational::from_integer(primes[k % 8].into()))
        .collect();
    let (n, d) = t.pair(&v);
    let g = n.gcd(&d);
    let gd = if g.is_zero() { 0 } else { g.degree_or_zero() };
    n.degree_or_zero().max(d.degree_or_zero()) - gd
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    #[test]
    fn counts_of_series_parallel_topologies() {
        let by = enumerate(4, false);
        let counts: Vec<usize> = by.iter().map(Vec::len).collect();
        // One element: R, L, C. Two: RL, RC, LC in series or parallel.
        assert_eq!(&counts[..3], &[0, 3, 6]);
        assert!(counts[3] > counts[2] && counts[4] > counts[3], "{counts:?}");
        // No member list repeats a leaf kind.
        for t in by.iter().flatten() {
            if let Topology::Series(c) | Topology::Parallel(c) = t {
                let leaves: Vec<_> = c
                    .iter()
                    .filter(|x| matches!(x, Topology::Leaf(_)))
                    .collect();
                let mut d = leaves.clone();
                d.dedup();
                assert_eq!(d.len(), leaves.len(), "{t}");
            }
        }
    }

    #[test]
    fn duals_invert_the_impedance() {
        let by = enumerate(5, true);
        for t in by.iter().flatten() {
            let (d, perm) = t.dual();
            assert_eq!(d.size(), t.size());
            let vals: Vec<f64> = (0..t.size()).map(|k| 1.0 + 0.37 * k as f64).collect();
            let mut dv = vec![0.0; vals.len()];
            for (k, kind) in t.kinds().iter().enumerate() {
                dv[perm[k]] = if *kind == ElementKind::Resistance {
                    1.0 / vals[k]
                } else {
                    vals[k]
                };
            }
            let s = Complex64::new(0.3, 0.8);
            let z = t.eval(&vals, s);
            let zd = d.eval(&dv, s);
            assert!((z * zd - 1.0).norm() < 1e-12, "{t} / {d}");
            // The dual of the dual is the topology itself.
            assert_eq!(d.dual().0, *t);
        }
    }

    #[test]
    fn the_exact_pair_agrees_with_the_complex_evaluation() {
        let by = enumerate(6, true);
        let bridges = by.iter().flatten().filter(|t| t.has_bridge()).count();
        assert!(bridges > 10, "{bridges}");
        for t in by.iter().flatten().step_by(97) {
            let v: Vec<Rational> = (0..t.size()).map(|k| rat(k as i64 + 1)).collect();
            let vf: Vec<f64> = (0..t.size()).map(|k| k as f64 + 1.0).collect();
            let (n, d) = t.pair(&v);
            let s = Complex64::new(0.2, 1.1);
            let z = n.map_f64().eval_complex(s) / d.map_f64().eval_complex(s);
            assert!((z - t.eval(&vf, s)).norm() < 1e-9 * z.norm(), "{t}");
        }
    }

    #[test]
    fn the_bridge_formula_reduces_to_its_limits() {
        // All five arms resistances of 1 ohm: the balanced bridge is 1 ohm.
        let b = Topology::Bridge(Box::new([
            Topology::Leaf(ElementKind::Resistance),
            Topology::Leaf(ElementKind::Resistance),
            Topology::Leaf(ElementKind::Resistance),
            Topology::Leaf(ElementKind::Resistance),
            Topology::Leaf(ElementKind::Inductance),
        ]));
        let z = b.eval(&[1.0; 5], Complex64::new(0.0, 2.0));
        assert!((z - 1.0).norm() < 1e-14);
        assert_eq!(b.orders(), (0, 0));
    }
}
