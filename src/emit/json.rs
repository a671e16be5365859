//! JSON: one document with the function, method, domain, the list of `elements` (each with
//! `name`, `kind` in `R L C damper spring inerter mass rotary_damper torsion_spring rotary_inerter
//! transformer gyrator`, `value` as the nearest `f64` at full precision, the `exact` rational, `unit` and the
//! `nodes` it connects), the `topology` as nested `{"series": [...]}` / `{"parallel": [...]}` of
//! element names, and the verification (`verified`, `error`, `tolerance`).

use super::{netlist, node_name, Document};
use crate::domain::{Domain, ElectricalMapping, Node};
use crate::number::format_rational;
use crate::realization::Verification;
use serde_json::{json, Value};

/// The `f64` nearest the exact value, serialized at full precision (the shortest decimal that
/// reads back to it); the exact rational stands beside it as a string.
fn fixed(v: &crate::number::Rational) -> f64 {
    crate::number::rational_to_f64(v)
}

/// The JSON document of a realized circuit.
pub fn emit(doc: &Document<'_>) -> Value {
    let c = doc.circuit;
    let (branches, nodes) = netlist(c);
    let mut elements: Vec<Value> = branches
        .iter()
        .map(|b| {
            json!({
                "name": b.part.name,
                "kind": b.part.kind.json_kind(),
                "value": fixed(&b.part.value),
                "exact": format_rational(&b.part.value),
                "unit": b.part.kind.unit(),
                "nodes": [node_name(b.a), node_name(b.b)],
            })
        })
        .collect();
    for (i, k) in c.couplings.iter().enumerate() {
        elements.push(json!({
            "name": format!("K{}", i + 1),
            "kind": "transformer",
            "value": fixed(&k.turns_ratio),
            "exact": format_rational(&k.turns_ratio),
            "unit": "1",
            "coupled": [k.primary, k.secondary],
            "mutual": fixed(&k.mutual),
            "coupling": 1.0,
        }));
    }
    if let Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt },
    } = &c.domain
    {
        elements.push(json!({
            "name": "GY1",
            "kind": "gyrator",
            "value": fixed(kt),
            "exact": format_rational(kt),
            "unit": "N m/A",
            "role": "motor between the mechanical port and the electrical network",
        }));
    }
    let (error, tolerance, exact) = match &doc.realization.verification {
        Verification::Exact => (0.0, 0.0, true),
        Verification::WithinTolerance {
            relative_error,
            tolerance,
        } => (*relative_error, *tolerance, false),
    };
    json!({
        "name": doc.name,
        "function": {
            "num": doc.function.num().descending().iter().map(crate::number::rational_to_f64).collect::<Vec<_>>(),
            "den": doc.function.den().descending().iter().map(crate::number::rational_to_f64).collect::<Vec<_>>(),
        },
        "method": doc.realization.method.name(),
        "domain": c.domain.name(),
        "port": c.domain.port_relation(),
        "terminals": ["p", "n"],
        "node_count": nodes,
        "elements": elements,
        "topology": topology(&c.root),
        "verified": true,
        "exact": exact,
        "error": error,
        "tolerance": tolerance,
        "notes": doc.realization.notes.iter().chain(c.notes.iter()).collect::<Vec<_>>(),
    })
}

fn topology(n: &Node) -> Value {
    match n {
        Node::Part(p) => json!(p.name),
        Node::Series(c) => json!({ "series": c.iter().map(topology).collect::<Vec<_>>() }),
        Node::Parallel(c) => json!({ "parallel": c.iter().map(topology).collect::<Vec<_>>() }),
    }
}
