//! Renderings of the partial-fraction expansion and its passive/active split: the JSON
//! document (the `Serialize` impl of [`PassiveSplit`]) and the text a person reads.

use super::pfe::{PassiveSplit, PfeTerm, TermVerdict};
use crate::number::{format_f64, rational_to_f64, Rational};
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

fn term_json(t: &PfeTerm) -> Value {
    let mut v = json!({"term": t.to_string()});
    match t {
        PfeTerm::Monomial { coefficient, power } => {
            v["kind"] = json!("monomial");
            v["coefficient"] = json!(coefficient.to_string());
            v["coefficient_estimate"] = json!(rational_to_f64(coefficient));
            v["power"] = json!(power);
        }
        PfeTerm::RealPole {
            pole,
            order,
            residue,
        } => {
            v["kind"] = json!("real_pole");
            v["pole"] = json!(pole.to_string());
            v["order"] = json!(order);
            v["residue"] = json!(residue.to_string());
            v["residue_estimate"] = json!(rational_to_f64(residue));
        }
        PfeTerm::Quadratic { b, c, p, q, order } => {
            v["kind"] = json!("quadratic");
            v["numerator"] = json!([b.to_string(), c.to_string()]);
            v["factor"] = json!([p.to_string(), q.to_string()]);
            v["order"] = json!(order);
        }
        PfeTerm::Unfactored { float_residues, .. } => {
            v["kind"] = json!("unfactored");
            v["float_residues"] = json!(float_residues
                .iter()
                .map(|(p, r)| json!({"pole": [p.re, p.im], "residue": [r.re, r.im]}))
                .collect::<Vec<_>>());
        }
    }
    v
}

fn verdict_text(v: &TermVerdict) -> String {
    let f = |x: &Rational| format_f64(rational_to_f64(x), 4);
    match v {
        // The letters of the realized networks: c a damper, k a spring, b an inerter.
        TermVerdict::Damper { b } => format!("passive: damper c = {}", f(b)),
        TermVerdict::Inertance { m } => format!("passive: inerter b = {}", f(m)),
        TermVerdict::Spring { k } => format!("passive: spring k = {}", f(k)),
        TermVerdict::SpringDamperSeries { k, b } => {
            format!(
                "passive: spring k = {} in series with damper c = {}",
                f(k),
                f(b)
            )
        }
        TermVerdict::PositiveReal => "passive: positive real by itself".to_string(),
        TermVerdict::Active { reasons } => format!(
            "active: {}",
            reasons
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>()
                .join("; ")
        ),
    }
}

fn split_json(s: &PassiveSplit) -> Value {
    json!({
        "exact": s.expansion.exact,
        "terms": s.terms.iter().map(|t| {
            let mut v = term_json(&t.term);
            v["passive"] = json!(t.passive);
            v["why"] = json!(verdict_text(&t.verdict));
            v
        }).collect::<Vec<_>>(),
        "passive": s.passive.to_string(),
        "active": s.active.to_string(),
    })
}

pub fn split_text(s: &PassiveSplit) -> String {
    let mut out = String::new();
    if !s.expansion.exact {
        out.push_str(
            "note: a denominator factor does not split over Q; its term is exact but its residues are floats\n",
        );
    }
    for t in &s.terms {
        out.push_str(&format!("  {}    [{}]\n", t.term, verdict_text(&t.verdict)));
        if let PfeTerm::Unfactored { float_residues, .. } = &t.term {
            for (p, r) in float_residues {
                out.push_str(&format!(
                    "      pole {} residue {}\n",
                    crate::number::complex_text(*p),
                    crate::number::complex_text(*r)
                ));
            }
        }
    }
    out.push_str(&format!(
        "Z_passive = {}\nZ_active  = {}\n",
        s.passive, s.active
    ));
    out
}

impl Serialize for PassiveSplit {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        split_json(self).serialize(serializer)
    }
}
