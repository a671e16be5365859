//! Doubly terminated ladders ([`crate::realization::darlington`]): text, JSON and a SPICE
//! netlist with an AC analysis, in the electrical domain or read by the force-current (mobility)
//! analogy as a translational or rotational isolator.
//!
//! The mobility analogy maps voltage to velocity and current to force, so the topology stays:
//! a series arm stays in the chain between two bodies (the same force through), a shunt arm ends
//! on the frame (the same velocity across). A resistor `R` reads as a damper `c = 1/R`, an
//! inductor `L` as a spring `k = 1/L`, a capacitor `C` as an inerter `b = C`, and a capacitor
//! that a shunt arm puts on the frame by itself as a mass `m = C` (Firestone 1933). The source
//! `Es` behind `R1` is then a velocity source behind a damper `1/R1`, the load a damper `1/R2`,
//! and `H` the ratio of the load's velocity to the source velocity.
//!
//! The SPICE netlist is always electrical (a mechanical ladder is simulated through its analogue):
//! `Vs in 0 AC 1`, `R1`, the arms between numbered nodes, `R2` from `out` to `0`, and an `.ac`
//! sweep, so that `v(out)` is `H(jw)` at `f = w / (2 pi)`.

use crate::domain::Domain;
use crate::number::{fmt_value, format_rational, rational_to_f64, Rational};
use crate::realization::darlington::{Placement, TwoPortRealization};
use crate::realization::{ElementKind, Network};
use serde::Serialize;

/// One element of a ladder as it is read in a domain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LadderPart {
    /// The arm, counted from the source (1-based).
    pub arm: usize,
    /// `series` or `shunt`.
    pub placement: Placement,
    /// The electrical element (`L`, `C`, `R`).
    pub element: &'static str,
    /// Its electrical value (H, F, ohm), full precision.
    pub value: f64,
    /// Its exact value.
    pub exact: String,
    /// The part in the domain (`inductor`, `spring`, `mass`, ...).
    pub part: &'static str,
    /// Its value in the domain's unit.
    pub part_value: f64,
    /// The unit.
    pub unit: &'static str,
    /// How it sits in its arm (`alone`, `in series`, `in parallel`).
    pub within: &'static str,
}

/// The JSON document of a two-port realization.
#[derive(Debug, Clone, Serialize)]
pub struct LadderDocument {
    /// The domain.
    pub domain: &'static str,
    /// `R1`.
    pub source: f64,
    /// `R2`.
    pub load: f64,
    /// The transfer, descending coefficients as exact strings.
    pub transfer_numerator: Vec<String>,
    /// Its denominator.
    pub transfer_denominator: Vec<String>,
    /// The transmission zeros: at infinity, at zero, and the finite `w^2`.
    pub zeros_at_infinity: usize,
    /// At zero.
    pub zeros_at_zero: usize,
    /// Finite, `w^2`.
    pub finite_zeros_w2: Vec<f64>,
    /// The parts.
    pub parts: Vec<LadderPart>,
    /// The g-values, if all-pole low-pass.
    pub g_values: Option<Vec<f64>>,
    /// The check.
    pub verification: crate::realization::darlington::TwoPortVerification,
    /// The roundings.
    pub rounding: Vec<String>,
    /// Notes.
    pub notes: Vec<String>,
}

fn reading(
    kind: ElementKind,
    value: &Rational,
    alone_shunt: bool,
    domain: &Domain,
) -> (&'static str, f64, &'static str) {
    let v = rational_to_f64(value);
    let rotational = matches!(domain, Domain::Rotational);
    match domain {
        Domain::Electrical { .. } => match kind {
            ElementKind::Resistance => ("resistor", v, "Ohm"),
            ElementKind::Inductance => ("inductor", v, "H"),
            ElementKind::Capacitance => ("capacitor", v, "F"),
        },
        _ => match kind {
            ElementKind::Resistance if rotational => ("rotary damper", 1.0 / v, "N m s/rad"),
            ElementKind::Resistance => ("damper", 1.0 / v, "N s/m"),
            ElementKind::Inductance if rotational => ("torsion spring", 1.0 / v, "N m/rad"),
            ElementKind::Inductance => ("spring", 1.0 / v, "N/m"),
            ElementKind::Capacitance if rotational && alone_shunt => ("flywheel", v, "kg m^2"),
            ElementKind::Capacitance if rotational => ("rotary inerter", v, "kg m^2"),
            ElementKind::Capacitance if alone_shunt => ("mass", v, "kg"),
            ElementKind::Capacitance => ("inerter", v, "kg"),
        },
    }
}

/// The parts of the ladder read in `domain`.
pub fn parts(r: &TwoPortRealization, domain: &Domain) -> Vec<LadderPart> {
    let mut out = Vec::new();
    for (i, arm) in r.ladder.arms.iter().enumerate() {
        let (elements, within): (Vec<&Network>, &'static str) = match &arm.branch {
            Network::Element(_) => (vec![&arm.branch], "alone"),
            Network::Series(v) => (v.iter().collect(), "in series"),
            Network::Parallel(v) => (v.iter().collect(), "in parallel"),
            Network::Brune(_) => (Vec::new(), "alone"),
        };
        for n in elements {
            for e in n.elements() {
                let alone_shunt = arm.placement == Placement::Shunt && within == "alone";
                let (part, part_value, unit) = reading(e.kind, &e.value, alone_shunt, domain);
                out.push(LadderPart {
                    arm: i + 1,
                    placement: arm.placement,
                    element: e.kind.symbol(),
                    value: rational_to_f64(&e.value),
                    exact: format_rational(&e.value),
                    part,
                    part_value,
                    unit,
                    within,
                });
            }
        }
    }
    out
}

/// The JSON document.
pub fn document(r: &TwoPortRealization, domain: &Domain) -> LadderDocument {
    let desc =
        |p: &crate::poly::Poly<Rational>| p.descending().iter().map(format_rational).collect();
    LadderDocument {
        domain: domain.name(),
        source: rational_to_f64(&r.ladder.source),
        load: rational_to_f64(&r.ladder.load),
        transfer_numerator: desc(r.transfer.num()),
        transfer_denominator: desc(r.transfer.den()),
        zeros_at_infinity: r.zeros.infinity,
        zeros_at_zero: r.zeros.zero,
        finite_zeros_w2: r.zeros.finite.iter().map(rational_to_f64).collect(),
        parts: parts(r, domain),
        g_values: r
            .g_values
            .as_ref()
            .map(|g| g.iter().map(rational_to_f64).collect()),
        verification: r.verification.clone(),
        rounding: r.rounding.clone(),
        notes: r.notes.clone(),
    }
}

/// The JSON text.
pub fn json(r: &TwoPortRealization, domain: &Domain) -> String {
    serde_json::to_string_pretty(&document(r, domain))
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// The text report.
pub fn text(r: &TwoPortRealization, domain: &Domain) -> String {
    let mut s = String::new();
    let mech = domain.is_mechanical();
    s.push_str(&format!(
        "doubly terminated ladder ({}): H = V2/Es = ({}) / ({})\n",
        domain.name(),
        r.transfer.num(),
        r.transfer.den()
    ));
    let (r1, r2) = (
        rational_to_f64(&r.ladder.source),
        rational_to_f64(&r.ladder.load),
    );
    if mech {
        s.push_str(&format!(
            "  source: velocity source behind a damper c = {} (R1 = {})\n",
            crate::number::format_f64(1.0 / r1, 6),
            fmt_value(&r.ladder.source)
        ));
    } else {
        s.push_str(&format!(
            "  source: Es behind R1 = {}\n",
            fmt_value(&r.ladder.source)
        ));
    }
    let mut arm = 0;
    for p in parts(r, domain) {
        if p.arm != arm {
            arm = p.arm;
            s.push_str(&format!("  arm {} ({}):\n", p.arm, p.placement.name()));
        }
        s.push_str(&format!(
            "    {} = {} {}{}{}\n",
            p.part,
            crate::number::format_f64(p.part_value, 6),
            p.unit,
            if p.within == "alone" {
                String::new()
            } else {
                format!(" ({})", p.within)
            },
            if mech {
                format!(
                    "  [{} = {}]",
                    p.element,
                    crate::number::format_f64(p.value, 6)
                )
            } else {
                String::new()
            }
        ));
    }
    if mech {
        s.push_str(&format!(
            "  load: damper c = {} (R2 = {})\n",
            crate::number::format_f64(1.0 / r2, 6),
            fmt_value(&r.ladder.load)
        ));
    } else {
        s.push_str(&format!("  load: R2 = {}\n", fmt_value(&r.ladder.load)));
    }
    if let Some(g) = &r.g_values {
        let g: Vec<String> = g.iter().map(fmt_value).collect();
        s.push_str(&format!("  g-values: {}\n", g.join(", ")));
    }
    let v = &r.verification;
    if v.exact {
        s.push_str("  verified: the ladder's transfer equals H exactly");
    } else {
        s.push_str(&format!(
            "  verified: the ladder's transfer matches H to a relative coefficient error of {:.2e} (bound {:.0e})",
            v.coefficient_error, v.tolerance
        ));
    }
    s.push_str(if v.input_impedance_positive_real {
        "; its input impedance is positive real (exact test)\n"
    } else {
        "\n"
    });
    for x in &r.rounding {
        s.push_str(&format!("  rounding: {x}\n"));
    }
    for x in &r.notes {
        s.push_str(&format!("  note: {x}\n"));
    }
    s
}

/// A SPICE netlist of the (electrical) ladder with an AC sweep from `f_lo` to `f_hi` Hz.
pub fn spice(r: &TwoPortRealization, name: &str, f_lo: f64, f_hi: f64) -> String {
    let num = |x: &Rational| super::spice::spice_number(rational_to_f64(x));
    let mut s = format!("* {name}: doubly terminated ladder, v(out) = H(jw)\n");
    s.push_str("Vs in 0 AC 1\n");
    s.push_str(&format!("R1 in n1 {}\n", num(&r.ladder.source)));
    let mut node = 1usize;
    let mut next = 2usize;
    let mut count = 0usize;
    let mut element = |kind: ElementKind, v: &Rational, a: &str, b: &str, s: &mut String| {
        count += 1;
        s.push_str(&format!("{}{} {a} {b} {}\n", kind.symbol(), count, num(v)));
    };
    fn emit_branch(
        n: &Network,
        a: &str,
        b: &str,
        next: &mut usize,
        s: &mut String,
        element: &mut dyn FnMut(ElementKind, &Rational, &str, &str, &mut String),
    ) {
        match n {
            Network::Element(e) => element(e.kind, &e.value, a, b, s),
            Network::Series(v) => {
                let mut from = a.to_string();
                for (i, x) in v.iter().enumerate() {
                    let to = if i + 1 == v.len() {
                        b.to_string()
                    } else {
                        *next += 1;
                        format!("x{}", *next)
                    };
                    emit_branch(x, &from, &to, next, s, element);
                    from = to;
                }
            }
            Network::Parallel(v) => {
                for x in v {
                    emit_branch(x, a, b, next, s, element);
                }
            }
            Network::Brune(_) => {}
        }
    }
    for arm in &r.ladder.arms {
        let here = format!("n{node}");
        match arm.placement {
            Placement::Series => {
                let to = format!("n{next}");
                emit_branch(&arm.branch, &here, &to, &mut next, &mut s, &mut element);
                node = next;
                next += 1;
            }
            Placement::Shunt => {
                emit_branch(&arm.branch, &here, "0", &mut next, &mut s, &mut element);
            }
        }
    }
    s.push_str(&format!("Rout n{node} 0 {}\n", num(&r.ladder.load)));
    s.push_str(&format!("Eout out 0 n{node} 0 1\n"));
    s.push_str(&format!(
        ".ac dec 20 {} {}\n.end\n",
        super::spice::spice_number(f_lo),
        super::spice::spice_number(f_hi)
    ));
    s
}
