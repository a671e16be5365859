//! The realized network as a bond graph in the `.bg` language, so that it can be read back.
//!
//! Every inner node of the circuit tree is a junction: a node whose members share the flow
//! (an electrical series chain, a mechanical parallel connection) is a `1` junction, one whose
//! members share the effort (an electrical parallel connection, a mechanical chain, which carries
//! one force) a `0` junction. Parts are one-port elements: resistors and dampers `R`, inductors and
//! inerters (and masses) `I`, capacitors `C` by capacitance, springs `C` by `stiffness`. The port is
//! a flow source `Sf drive` bonded into the root, marked `port p`; behind a motor the electrical
//! network hangs on a gyrator `GY motor = K_T` from a rotational flow source. Values are written at
//! 10 significant digits. Coupled inductors (a Brune section) have no plain-junction form and are
//! refused.

use super::Document;
use crate::domain::{Domain, ElectricalMapping, Node, PartKind};
use crate::number::rational_to_f64;
use std::fmt;

/// Errors of the bond-graph emitter.
#[derive(Debug, Clone, PartialEq)]
pub enum BgError {
    /// Coupled inductors cannot be written with plain junctions.
    Coupled {
        /// The primary inductor.
        primary: String,
        /// The secondary inductor.
        secondary: String,
    },
}

impl fmt::Display for BgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BgError::Coupled { primary, secondary } => write!(
                f,
                "the coupled inductors `{primary}` and `{secondary}` (a brune section) have no bond graph of plain junctions"
            ),
        }
    }
}

impl std::error::Error for BgError {}

fn num(x: f64) -> String {
    format!("{x:.9e}")
}

fn bg_unit(kind: PartKind) -> &'static str {
    match kind {
        PartKind::Resistor => "Ohm",
        PartKind::Inductor => "H",
        PartKind::Capacitor => "F",
        PartKind::Damper => "N*s/m",
        PartKind::Spring => "N/m",
        PartKind::Inerter | PartKind::Mass => "kg",
        PartKind::RotaryDamper => "N*m*s/rad",
        PartKind::TorsionSpring => "N*m/rad",
        PartKind::RotaryInerter => "kg*m^2",
    }
}

struct Writer {
    lines: Vec<String>,
    bonds: usize,
    junctions: usize,
    mechanical: bool,
}

impl Writer {
    fn bond(&mut self, from: &str, to: &str) -> String {
        self.bonds += 1;
        let name = format!("bd{}", self.bonds);
        self.lines.push(format!("  bond {from} -> {to} as {name}"));
        name
    }

    /// Writes `n` and returns the name of the element or junction that represents it.
    fn node(&mut self, n: &Node) -> String {
        match n {
            Node::Part(p) => {
                let v = num(rational_to_f64(&p.value));
                let u = bg_unit(p.kind);
                let line = match p.kind {
                    PartKind::Resistor | PartKind::Damper | PartKind::RotaryDamper => {
                        format!("  R {} = {v} {u}", p.name)
                    }
                    PartKind::Inductor
                    | PartKind::Inerter
                    | PartKind::Mass
                    | PartKind::RotaryInerter => {
                        format!("  I {} = {v} {u}", p.name)
                    }
                    PartKind::Capacitor => format!("  C {} = {v} {u}", p.name),
                    PartKind::Spring | PartKind::TorsionSpring => {
                        format!("  C {} stiffness {v} {u}", p.name)
                    }
                };
                self.lines.push(line);
                p.name.clone()
            }
            Node::Series(c) | Node::Parallel(c) => {
                let series = matches!(n, Node::Series(_));
                // Common flow: electrical series, mechanical parallel.
                let one = series != self.mechanical;
                self.junctions += 1;
                let name = format!("j{}", self.junctions);
                self.lines
                    .push(format!("  {} {name}", if one { "1" } else { "0" }));
                for x in c {
                    let child = self.node(x);
                    self.bond(&name, &child);
                }
                name
            }
        }
    }
}

/// The `.bg` text of the circuit.
pub fn emit(doc: &Document<'_>) -> Result<String, BgError> {
    let c = doc.circuit;
    if let Some(k) = c.couplings.first() {
        return Err(BgError::Coupled {
            primary: k.primary.clone(),
            secondary: k.secondary.clone(),
        });
    }
    let domain = match &c.domain {
        Domain::Translational { .. } => "translational",
        Domain::Rotational => "rotational",
        Domain::Electrical { .. } => "electrical",
    };
    let mut w = Writer {
        lines: Vec::new(),
        bonds: 0,
        junctions: 0,
        mechanical: c.domain.is_mechanical(),
    };
    let root = w.node(&c.root);
    let mut head = vec![
        "cauer 1".to_string(),
        format!(
            "model {} \"realized by cauer: {}, {} domain\"",
            doc.name,
            doc.realization.method,
            c.domain.name()
        ),
        String::new(),
        format!("bondgraph {} domain {domain} {{", doc.name),
    ];
    if let Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt },
    } = &c.domain
    {
        head.push("  Sf drive domain rotational".into());
        head.push(format!("  GY motor = {} N*m/A", num(rational_to_f64(kt))));
        let mut lines = std::mem::take(&mut w.lines);
        let b0 = w.bond("drive", "motor");
        let b1 = w.bond("motor", &root);
        let bonds = std::mem::take(&mut w.lines);
        head.append(&mut lines);
        head.extend(bonds);
        head.push(format!("  port p = {b0}"));
        let _ = b1;
    } else {
        head.push("  Sf drive".into());
        let mut lines = std::mem::take(&mut w.lines);
        let b0 = w.bond("drive", &root);
        let bonds = std::mem::take(&mut w.lines);
        head.append(&mut lines);
        head.extend(bonds);
        head.push(format!("  port p = {b0}"));
    }
    head.push("}".into());
    Ok(head.join("\n") + "\n")
}
