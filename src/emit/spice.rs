//! SPICE: a `.subckt NAME p n` whose pins are the port terminals, in plain SPICE number syntax
//! (`1.702000000e5`), accepted by ngspice. Coupled inductors get a `K` line with coupling 1 and
//! their dotted ends first.
//!
//! A mechanical circuit is written through the force-current (mobility) analogy, which keeps its
//! topology: velocity is voltage, force is current, a damper `c` is `R = 1/c`, a spring `k` is
//! `L = 1/k`, an inerter (or mass) `b` is `C = b`; the subcircuit's port impedance is then
//! `V/I = 1/Z`. Each element's mapping is written as a comment. An electrical circuit is written
//! as it is (`V/I = Z_e`).
//!
//! # The motor gyrator
//! An electrical network behind a motor (`Z_e = K_T^2 / Z`) also gets the motor, so that ngspice
//! simulates shaft and winding together: `NAME_gy sp sn wp wn`, a gyrator of constant `r = K_T`
//! built from two voltage-controlled current sources, `I_s = V_w / r` into the shaft port and
//! `I_w = -V_s / r` into the winding port, so that `V_w = r I_s` and `V_s = -r I_w` (lossless:
//! `V_s I_s + V_w I_w = 0`). The shaft port is read in the force-voltage analogy (torque is
//! voltage, angular velocity is current): `T = K_T i`, `e = K_T w`. `NAME_shaft sp sn wn` is the
//! gyrator with the network `NAME` across its winding (`wp` internal, `wn` brought out so that a
//! deck can ground it); its port impedance is `V/I = r^2 / Z_e = Z`, the mechanical impedance.
//! Subcircuit names are the result's name with characters SPICE does not accept replaced by `_`.

use super::{netlist, node_name, verification_text, Document};
use crate::domain::{Domain, Dot, ElectricalMapping, PartKind};
use crate::number::{rational_to_f64, Rational};
use num_traits::One;

/// A value in SPICE syntax at 10 significant digits.
pub fn spice_number(x: f64) -> String {
    let s = format!("{x:.9e}");
    s
}

/// A SPICE subcircuit name: letters, digits and `_` (others become `_`), starting with a letter.
pub fn subckt_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s.insert(0, 'X');
    }
    s
}

/// The netlist.
pub fn emit(doc: &Document<'_>) -> String {
    let c = doc.circuit;
    let (branches, _) = netlist(c);
    let name = subckt_name(doc.name);
    let doc = &Document {
        name: &name,
        ..*doc
    };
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
        if c.domain.is_mechanical() {
            out.push_str(&format!(
                "* {name}: {} {} = {} {}\n",
                p.kind.noun(),
                p.name,
                spice_number(rational_to_f64(&p.value)),
                p.kind.unit()
            ));
        }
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
    if let Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt },
    } = &c.domain
    {
        let r = rational_to_f64(kt);
        let g = spice_number(1.0 / r);
        let n = doc.name;
        out.push_str(&format!(
            "* the motor: a gyrator of constant K_T = {} N m/A between the shaft (sp, sn; torque as\n",
            spice_number(r)
        ));
        out.push_str("* voltage, angular velocity as current) and the winding (wp, wn): T = K_T i, e = K_T w\n");
        out.push_str(&format!(".subckt {n}_gy sp sn wp wn\n"));
        out.push_str(&format!("G1 sp sn wp wn {g}\n"));
        out.push_str(&format!("G2 wp wn sp sn -{g}\n"));
        out.push_str(&format!(".ends {n}_gy\n"));
        out.push_str(
            "* the shaft port of the motor with the network across its winding: V/I = Z\n",
        );
        out.push_str(&format!(".subckt {n}_shaft sp sn wn\n"));
        out.push_str(&format!("X1 sp sn wp wn {n}_gy\n"));
        out.push_str(&format!("X2 wp wn {n}\n"));
        out.push_str(&format!(".ends {n}_shaft\n"));
    }
    out
}
