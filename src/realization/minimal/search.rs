//! The search itself: exact exclusion, numerical solves, verification, ranking (see the parent
//! module's documentation).

use super::catalogue::{catalogue, Entry};
use super::proof;
use super::solve::{self, Rng, Target};
use super::{
    Alternative, Check, Family, MinimalError, MinimalOptions, MinimalReport, Minimality, Prefer,
    Refutation, SizeSummary, Value, MAX_ELEMENTS, TOLERANCE,
};
use crate::limits::{LimitExceeded, MAX_MINIMAL_PROOF_TERMS, MAX_MINIMAL_SEARCH_COST};
use crate::number::{format_rational, rational_from_f64, rational_to_f64, Rational};
use crate::poly::{Poly, RationalFunction};
use crate::realization::{
    coefficient_error, verify, ElementKind, Method, Network, Realization, RealizationError,
    Verification,
};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

type Rf = RationalFunction<Rational>;

/// What the target looks like to the exact tests.
struct Shape {
    degree: usize,
    orders: (i32, i32),
    pattern: (Vec<bool>, Vec<bool>),
}

fn shape(z: &Rf) -> Shape {
    let n = z.num();
    let d = z.den();
    let tz = |p: &Poly<Rational>| p.ascending().iter().position(|c| !c.is_zero()).unwrap_or(0);
    let nz = |p: &Poly<Rational>| p.ascending().iter().map(|c| !c.is_zero()).collect();
    Shape {
        degree: n.degree_or_zero().max(d.degree_or_zero()),
        orders: (
            tz(n) as i32 - tz(d) as i32,
            n.degree_or_zero() as i32 - d.degree_or_zero() as i32,
        ),
        pattern: (nz(n), nz(d)),
    }
}

/// Whether the exact tests exclude `e` for the target.
fn excluded(e: &Entry, s: &Shape) -> bool {
    if e.degree < s.degree || e.orders != s.orders {
        return true;
    }
    // With an unreduced pair of the target's degree, N / D = n / d forces (N, D) = lambda (n, d).
    e.pair_degree == s.degree && e.pattern != s.pattern
}

/// The cost of solving one topology of `n` elements: starts times `n^2`.
fn cost_of(n: usize, starts: usize) -> usize {
    starts * n * n
}

/// Searches for the fewest-element networks realizing `z` (see the module documentation).
///
/// ```
/// use cauer::number::rat;
/// use cauer::poly::{Poly, RationalFunction};
/// use cauer::realization::minimal::{minimal, MinimalOptions};
///
/// // Z = (s^2 + s + 1) / (s^2 + 1) is R + (L || C) with R = L = C = 1: three elements.
/// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
/// let z = RationalFunction::new(p(&[1, 1, 1]), p(&[1, 0, 1])).unwrap();
/// let report = minimal(&z, &MinimalOptions::default()).unwrap();
/// assert_eq!(report.best().elements, 3);
/// assert_eq!(report.best().check.kind, "exact");
/// assert_eq!(report.minimality.status, "proven");
/// ```
pub fn minimal(z: &Rf, opts: &MinimalOptions) -> Result<MinimalReport, MinimalError> {
    if z.is_zero() {
        return Err(MinimalError::ZeroFunction);
    }
    if opts.max_elements > MAX_ELEMENTS {
        return Err(MinimalError::TooManyElements {
            asked: opts.max_elements,
        });
    }
    crate::passivity::check_positivity_cost(z).map_err(|l| MinimalError::NotPositiveReal {
        reason: l.to_string(),
    })?;
    let pr = crate::passivity::is_positive_real(z);
    if !pr.positive_real {
        let reason: Vec<String> = pr.reasons.iter().map(|r| r.to_string()).collect();
        return Err(MinimalError::NotPositiveReal {
            reason: reason.join("; "),
        });
    }
    let sh = shape(z);
    let nothing = |detail: String, cut_short: bool| MinimalError::NothingFound {
        max_elements: opts.max_elements,
        cut_short,
        detail,
    };
    if sh.degree > opts.max_elements {
        return Err(nothing(
            format!(
                "the degree {} needs at least as many reactive elements",
                sh.degree
            ),
            false,
        ));
    }
    let target = Target::new(&z.num().ascending_f64(), &z.den().ascending_f64())
        .ok_or_else(|| nothing("the function cannot be sampled in f64".into(), false))?;
    let starts = opts.starts.max(1);
    let mut alternatives: Vec<Alternative> = Vec::new();
    let mut sizes = Vec::new();
    let mut cost = 0usize;
    let mut cut_short = false;
    // The topologies that passed the exact tests at sizes where nothing was found: the
    // candidates of the exact proof of minimality.
    let mut rejected: Vec<&Entry> = Vec::new();
    let mut excluded_by_tests = 0usize;
    let mut solved_any_size = false;
    for (n, list) in catalogue()
        .iter()
        .enumerate()
        .take(opts.max_elements + 1)
        .skip(1)
    {
        let pool: Vec<&Entry> = list
            .iter()
            .filter(|e| opts.bridges || !e.topology.has_bridge())
            .collect();
        let survivors: Vec<&Entry> = pool.iter().copied().filter(|e| !excluded(e, &sh)).collect();
        let size_cost = survivors.len() * cost_of(n, starts);
        if cost + size_cost > MAX_MINIMAL_SEARCH_COST {
            if !solved_any_size && alternatives.is_empty() {
                return Err(MinimalError::TooCostly(LimitExceeded::new(
                    format!("the cost of the minimal search at {n} elements"),
                    cost + size_cost,
                    MAX_MINIMAL_SEARCH_COST,
                    "cauer::limits::MAX_MINIMAL_SEARCH_COST",
                )));
            }
            cut_short = true;
            sizes.push(SizeSummary {
                elements: n,
                topologies: pool.len(),
                excluded: pool.len() - survivors.len(),
                solved: 0,
                found: 0,
                skipped: true,
            });
            break;
        }
        cost += size_cost;
        solved_any_size = true;
        let before = alternatives.len();
        let mut found_topologies = 0;
        for e in &survivors {
            let alts = solve_topology(e, &target, z, starts);
            if !alts.is_empty() {
                found_topologies += 1;
            }
            alternatives.extend(alts);
        }
        sizes.push(SizeSummary {
            elements: n,
            topologies: pool.len(),
            excluded: pool.len() - survivors.len(),
            solved: survivors.len(),
            found: found_topologies,
            skipped: false,
        });
        if alternatives.len() > before && !opts.all_sizes {
            break;
        }
        if alternatives.len() == before {
            rejected.extend(survivors.iter().copied());
            excluded_by_tests += pool.len() - survivors.len();
        }
    }
    if alternatives.is_empty() {
        return Err(nothing(
            "every topology is excluded or its coefficient equations have no positive solution found"
                .into(),
            cut_short,
        ));
    }
    rank(&mut alternatives, opts.prefer);
    let best = alternatives[0].elements;
    let class = if opts.bridges {
        "series-parallel and bridge networks of dampers, springs and inerters (R, L, C)"
    } else {
        "series-parallel networks of dampers, springs and inerters (R, L, C)"
    };
    let minimality = minimality(z, best, class, excluded_by_tests, &rejected);
    let best_series_parallel = alternatives.iter().position(|a| a.network.is_some());
    Ok(MinimalReport {
        degree: sh.degree,
        prefer: opts.prefer,
        max_elements: opts.max_elements,
        bridges: opts.bridges,
        alternatives,
        best_series_parallel,
        minimality,
        sizes,
        cost,
        cut_short,
    })
}

/// What is known about minimality: the smaller topologies excluded by the exact tests, those
/// whose coefficient equations exact elimination proves to have no positive solution
/// ([`proof`]), and the others (rejected by the numerical solver only).
fn minimality(
    z: &Rf,
    best: usize,
    class: &str,
    excluded_by_tests: usize,
    rejected: &[&Entry],
) -> Minimality {
    let mut refuted = Vec::new();
    let mut unrefuted = Vec::new();
    for e in rejected {
        match proof::prove_excluded(&e.topology, z, MAX_MINIMAL_PROOF_TERMS) {
            Some(certificate) => refuted.push(Refutation {
                topology: e.topology.label(),
                elements: e.topology.size(),
                certificate,
            }),
            None => unrefuted.push(e.topology.label()),
        }
    }
    let (status, statement) = if unrefuted.is_empty() {
        let how = if refuted.is_empty() {
            "every smaller topology is excluded exactly (degree, behaviour at s = 0 and s = inf, coefficient pattern)".to_string()
        } else {
            format!(
                "{excluded_by_tests} smaller topologies are excluded by degree, behaviour at s = 0 and s = inf or coefficient pattern, and the coefficient equations of the other {} have no positive solution (exact elimination over the rationals)",
                refuted.len()
            )
        };
        (
            "proven",
            format!(
                "no network with fewer than {best} elements realizes this function among the {class}: {how}"
            ),
        )
    } else {
        (
            "not proven",
            format!(
                "not proven: {} topologies with fewer than {best} elements ({class}) pass the exact tests, have no positive solution found by the numerical solver and no exact proof ({} others are proven impossible by exact elimination)",
                unrefuted.len(),
                refuted.len()
            ),
        )
    };
    Minimality {
        status,
        statement,
        excluded_by_tests,
        refuted,
        unrefuted,
    }
}

/// Sorts the alternatives best first.
fn rank(alts: &mut [Alternative], prefer: Prefer) {
    let key = |a: &Alternative| match prefer {
        Prefer::Inerters => a.inerters,
        Prefer::Reactive => a.inerters + a.springs,
        Prefer::Springs => a.springs,
        Prefer::Dampers => a.dampers,
        Prefer::Spread => 0,
    };
    alts.sort_by(|a, b| {
        (a.elements, key(a))
            .cmp(&(b.elements, key(b)))
            .then(a.spread.total_cmp(&b.spread))
            .then(a.topology.cmp(&b.topology))
    });
}

/// Every distinct verified solution of one topology.
fn solve_topology(e: &Entry, target: &Target, z: &Rf, starts: usize) -> Vec<Alternative> {
    let t = &e.topology;
    let n = t.size();
    let free: Vec<usize> = (0..n).collect();
    let mut rng = Rng::new(e.index as u64 * 31 + n as u64);
    let mut found: Vec<Vec<f64>> = Vec::new();
    let mut out = Vec::new();
    let mut failures = 0;
    for k in 0..starts {
        let u0: Vec<f64> = if k == 0 {
            vec![0.0; n]
        } else {
            (0..n).map(|_| 2.5 * rng.uniform()).collect()
        };
        let Some(run) = solve::levenberg_marquardt(t, target, &u0, &free, 150) else {
            failures += 1;
            // Half the starts failing with nothing found: the topology rarely has a solution
            // that the other starts would reach (the search is not a proof either way).
            if found.is_empty() && failures * 2 >= starts {
                break;
            }
            continue;
        };
        let (dim, dir) = solve::family_dimension(t, target, &run.u);
        if dim > 0 && !found.is_empty() {
            // One member of a family is enough.
            break;
        }
        if found
            .iter()
            .any(|f| f.iter().zip(&run.u).all(|(a, b)| (a - b).abs() < 1e-5))
        {
            continue;
        }
        found.push(run.u.clone());
        let (u, family) = match (dim, dir) {
            (1, Some(dir)) => {
                let tr = solve::trace_family(t, target, &run.u, &dir);
                let name = t.value_names()[tr.param].clone();
                let kind = t.kinds()[tr.param];
                let phys = |v: f64| physical(kind, v.exp(), target);
                let fam = Family {
                    dimension: 1,
                    parameter: Some(name),
                    range: Some((phys(tr.range.0), phys(tr.range.1))),
                };
                (snap_member(t, target, &tr.member, tr.param), Some(fam))
            }
            (0, _) => (run.u.clone(), None),
            (d, _) => (
                run.u.clone(),
                Some(Family {
                    dimension: d,
                    parameter: None,
                    range: None,
                }),
            ),
        };
        if let Some(a) = alternative(e, target, z, &u, family) {
            out.push(a);
        }
        if dim > 0 {
            break;
        }
    }
    out
}

/// The value in SI units of a scaled value `x` of `kind`.
fn physical(kind: ElementKind, x: f64, t: &Target) -> f64 {
    match kind {
        ElementKind::Resistance => x * t.z0,
        ElementKind::Inductance => x * t.z0 / t.w0,
        ElementKind::Capacitance => x / (t.z0 * t.w0),
    }
}

/// A family member with its free value moved to a nearby short rational (relative change at
/// most `1e-3`) and the other values re-solved, so that an exact member can be recovered; the
/// member itself when that fails.
fn snap_member(t: &super::Topology, target: &Target, u: &[f64], param: usize) -> Vec<f64> {
    let kind = t.kinds()[param];
    let x = physical(kind, u[param].exp(), target);
    let Some(q) = short_rational(x, 1e-3, 1_000) else {
        return u.to_vec();
    };
    let qx = rational_to_f64(&q);
    let scaled = qx / physical(kind, 1.0, target);
    let mut g = u.to_vec();
    g[param] = scaled.ln();
    let free: Vec<usize> = (0..u.len()).filter(|&k| k != param).collect();
    solve::levenberg_marquardt(t, target, &g, &free, 100)
        .map(|r| r.u)
        .unwrap_or_else(|| u.to_vec())
}

/// The first continued-fraction convergent of `x` within `rel` relative error with a
/// denominator at most `max_den`.
fn short_rational(x: f64, rel: f64, max_den: i64) -> Option<Rational> {
    if !(x.is_finite() && x > 0.0) {
        return None;
    }
    let exact = rational_from_f64(x).ok()?;
    let (mut h0, mut h1) = (BigInt::zero(), BigInt::one());
    let (mut k0, mut k1) = (BigInt::one(), BigInt::zero());
    let mut r = exact.clone();
    for _ in 0..64 {
        let a = r.floor().to_integer();
        let h2 = &a * &h1 + &h0;
        let k2 = &a * &k1 + &k0;
        if k2 > BigInt::from(max_den) {
            return None;
        }
        let q = Rational::new(h2.clone(), k2.clone());
        if rational_to_f64(&((&q - &exact).abs() / &exact)) <= rel {
            return Some(q);
        }
        let frac = &r - Rational::from_integer(a);
        if frac.is_zero() {
            return Some(q);
        }
        r = Rational::one() / frac;
        h0 = h1;
        h1 = h2;
        k0 = k1;
        k1 = k2;
    }
    None
}

/// Builds and verifies the alternative of `e` at the scaled log values `u`: exact when every
/// value is recovered as a short rational and the impedance then equals the target, else with
/// the values rounded to `f64` and the coefficient bound.
fn alternative(
    e: &Entry,
    target: &Target,
    z: &Rf,
    u: &[f64],
    family: Option<Family>,
) -> Option<Alternative> {
    let t = &e.topology;
    let kinds = t.kinds();
    let names = t.value_names();
    let vals: Vec<f64> = kinds
        .iter()
        .zip(u)
        .map(|(k, v)| physical(*k, v.exp(), target))
        .collect();
    if vals.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return None;
    }
    let recovered: Option<Vec<Rational>> = vals
        .iter()
        .map(|v| short_rational(*v, 1e-8, 10_000_000))
        .collect();
    let mut result = None;
    if let Some(r) = recovered {
        if let Some(c) = check(t, z, &r, true) {
            result = Some((r, c, true));
        }
    }
    if result.is_none() {
        let r: Option<Vec<Rational>> = vals.iter().map(|v| rational_from_f64(*v).ok()).collect();
        let r = r?;
        let c = check(t, z, &r, false)?;
        result = Some((r, c, false));
    }
    let (r, check, exact) = result?;
    let network = t.network(
        &kinds
            .iter()
            .zip(&r)
            .map(|(k, v)| {
                if exact {
                    Network::Element(crate::realization::Element {
                        kind: *k,
                        value: v.clone(),
                        exactness: crate::realization::Exactness::Exact,
                    })
                } else {
                    Network::rounded(*k, v.clone())
                }
            })
            .collect::<Vec<_>>(),
    );
    let values = kinds
        .iter()
        .zip(&names)
        .zip(&r)
        .map(|((k, name), v)| Value {
            name: name.clone(),
            kind: k.symbol(),
            value: rational_to_f64(v),
            exact: exact.then(|| format_rational(v)),
        })
        .collect();
    Some(Alternative {
        topology: t.label(),
        catalogue_index: e.index,
        elements: t.size(),
        dampers: e.counts.2,
        springs: e.counts.1,
        inerters: e.counts.0,
        bridge: t.has_bridge(),
        values,
        spread: solve::spread(t, u),
        family,
        check,
        network,
    })
}

/// Verifies the topology with the values `r` against `z`: exactly (`exact`), or to
/// [`TOLERANCE`]. A series-parallel network goes through [`crate::realization::verify`] on its
/// [`Network`]; a bridge through its exact impedance pair.
fn check(t: &super::Topology, z: &Rf, r: &[Rational], exact: bool) -> Option<Check> {
    let tol = (!exact).then_some(TOLERANCE);
    let err = if let Some(net) = t.network(
        &t.kinds()
            .iter()
            .zip(r)
            .map(|(k, v)| {
                Network::Element(crate::realization::Element {
                    kind: *k,
                    value: v.clone(),
                    exactness: crate::realization::Exactness::Exact,
                })
            })
            .collect::<Vec<_>>(),
    ) {
        match verify(z, &net, Method::Minimal, tol).ok()? {
            Verification::Exact => 0.0,
            Verification::WithinTolerance { relative_error, .. } => relative_error,
        }
    } else {
        let (n, d) = t.pair(r);
        let err = coefficient_error(z.num(), z.den(), &n, &d);
        if err > tol.unwrap_or(0.0) {
            return None;
        }
        err
    };
    Some(if err == 0.0 {
        Check {
            kind: "exact",
            relative_error: 0.0,
            tolerance: 0.0,
        }
    } else {
        Check {
            kind: "tolerance",
            relative_error: err,
            tolerance: TOLERANCE,
        }
    })
}

/// `form minimal` as a [`Realization`]: the best series-parallel alternative of [`minimal`]
/// with default options, its verification, and notes naming the alternatives (a better bridge
/// network among them), the minimality statement and any cut.
pub fn minimal_realization(
    z: &Rf,
    opts: &MinimalOptions,
) -> Result<(Realization, MinimalReport), RealizationError> {
    let report = minimal(z, opts).map_err(|e| match e {
        MinimalError::NotPositiveReal { reason } => RealizationError::NotPositiveReal {
            method: Method::Minimal,
            reason,
        },
        MinimalError::ZeroFunction => RealizationError::ZeroFunction,
        other => RealizationError::NotRealizable {
            method: Method::Minimal,
            reason: other.to_string(),
        },
    })?;
    let Some(i) = report.best_series_parallel else {
        return Err(RealizationError::NotRealizable {
            method: Method::Minimal,
            reason: format!(
                "only bridge networks realize the function within {} elements (best: {}), and a bridge cannot be drawn as a series-parallel network",
                report.max_elements,
                report.best().topology
            ),
        });
    };
    let alt = &report.alternatives[i];
    let network = alt.network.clone().expect("a series-parallel alternative");
    let verification = if alt.check.kind == "exact" {
        Verification::Exact
    } else {
        Verification::WithinTolerance {
            relative_error: alt.check.relative_error,
            tolerance: alt.check.tolerance,
        }
    };
    let mut notes = vec![format!(
        "minimal: {} ({} elements: {} dampers, {} springs, {} inerters), best of {} verified alternatives ranked by fewest elements, then {}",
        alt.topology,
        alt.elements,
        alt.dampers,
        alt.springs,
        alt.inerters,
        report.alternatives.len(),
        report.prefer.name()
    )];
    if i > 0 {
        notes.push(format!(
            "a bridge network ranks first ({}, {} elements); it is listed, not drawn",
            report.best().topology,
            report.best().elements
        ));
    }
    if let Some(f) = &alt.family {
        notes.push(family_note(f));
    }
    notes.push(report.minimality.statement.clone());
    if report.cut_short {
        notes.push(
            "the search was cut short by `cauer::limits::MAX_MINIMAL_SEARCH_COST`".to_string(),
        );
    }
    if !verification.is_exact() {
        notes.push(format!(
            "the element values come from the numerical solver (given as f64, no short rational reproduces them): the recomputed impedance matches the input to a relative coefficient error of {:.2e} (bound {:.0e})",
            verification.error(),
            TOLERANCE
        ));
    }
    Ok((
        Realization {
            method: Method::Minimal,
            network,
            verification,
            notes,
        },
        report,
    ))
}

/// A family in words.
pub(crate) fn family_note(f: &Family) -> String {
    match (&f.parameter, f.range) {
        (Some(p), Some((lo, hi))) => format!(
            "the values form a one-parameter family: {p} is free in about ({}, {}); the member with the smallest spread of values is shown",
            crate::number::format_f64(lo, 6),
            crate::number::format_f64(hi, 6)
        ),
        _ => format!(
            "the values form a {}-parameter family; one member is shown",
            f.dimension
        ),
    }
}
