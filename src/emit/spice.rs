//! SPICE: a `.subckt NAME p n` whose pins are the port terminals, in plain SPICE number syntax
//! (`1.702000000e5`), accepted by ngspice. Coupled inductors get a `K` line with coupling 1 and
//! their dotted ends first.
//!
//! A mechanical circuit is written through the force-current (mobility) analogy, which keeps its
//! topology: velocity is voltage, force is current, a damper `c` is `R = 1/c`, a spring `k` is
//! `L = 1/k`, an inerter (or mass) `b` is `C = b`; the subcircuit's port impedance is then
//! `V/I = 1/Z`. An electrical circuit is written as it is (`V/I = Z_e`).

use super::{netlist, node_name, verification_text, Document};
use crate::domain::{Dot, PartKind};
use crate::number::{rational_to_f64, Rational};
use num_traits::One;

/// A value in SPICE syntax at 10 significant digits.
pub fn spice_number(x: f64) -> String {
    let s = format!("{x:.9e}");
    s
}

/// The netlist.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let (branches, _) = netlist(c);
    let mut out = String::new();
    out.push_str(&format!(
        "* {}: realized by cauer ({}, {} domain)\n",
        doc.name,
        doc.realization.method,
        c.domain.name()
    ));
    out.push_str(&format!("* port: {}\n", c.domain.port_relation()));
    if c.domain.is_mechanical() {
        out.push_str(
            "* mechanical network through the force-current analogy: V = velocity, I = force,\n",
        );
        out.push_str(
            "* damper c -> R = 1/c, spring k -> L = 1/k, inerter/mass b -> C = b; V/I = 1/Z\n",
        );
    }
    out.push_str(&format!(
        "* verified: {}\n",
        verification_text(doc.realization)
    ));
    out.push_str(&format!(".subckt {} p n\n", doc.name));
    let one = Rational::one();
    let mut spice_names = std::collections::BTreeMap::new();
    for b in &branches {
        let p = b.part;
        let (letter, value) = match p.kind {
            PartKind::Resistor => ("R", p.value.clone()),
            PartKind::Inductor => ("L", p.value.clone()),
            PartKind::Capacitor => ("C", p.value.clone()),
            PartKind::Damper | PartKind::RotaryDamper => ("R", &one / &p.value),
            PartKind::Spring | PartKind::TorsionSpring => ("L", &one / &p.value),
            PartKind::Inerter | PartKind::Mass | PartKind::RotaryInerter => ("C", p.value.clone()),
        };
        let name = if p.name.starts_with(letter) {
            p.name.clone()
        } else {
            format!("{letter}_{}", p.name)
        };
        let (a, z) = match p.dot {
            Some(Dot::Right) => (b.b, b.a),
            _ => (b.a, b.b),
        };
        out.push_str(&format!(
            "{name} {} {} {}\n",
            node_name(a),
            node_name(z),
            spice_number(rational_to_f64(&value))
        ));
        spice_names.insert(p.name.clone(), name);
    }
    for (i, k) in c.couplings.iter().enumerate() {
        out.push_str(&format!(
            "K{} {} {} 1\n",
            i + 1,
            spice_names.get(&k.primary).cloned().unwrap_or_default(),
            spice_names.get(&k.secondary).cloned().unwrap_or_default()
        ));
    }
    out.push_str(&format!(".ends {}\n", doc.name));
    out
}
