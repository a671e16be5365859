//! The report of the minimal search as text (the alternatives, the minimality statement, the
//! summary per size).

use super::{Alternative, MinimalReport};
use crate::number::format_f64;

/// One line per alternative: rank, topology, counts, values, check.
fn line(rank: usize, a: &Alternative) -> String {
    let values: Vec<String> = a
        .values
        .iter()
        .map(|v| match &v.exact {
            Some(e) => format!("{} = {e}", v.name),
            None => format!("{} = {}", v.name, format_f64(v.value, 6)),
        })
        .collect();
    let check = if a.check.kind == "exact" {
        "exact".to_string()
    } else {
        format!("error {:.1e}", a.check.relative_error)
    };
    let mut s = format!(
        "{rank:>3}. {} [{} elements: {} dampers, {} springs, {} inerters{}; spread {:.3}; {check}]\n     {}",
        a.topology,
        a.elements,
        a.dampers,
        a.springs,
        a.inerters,
        if a.bridge { "; bridge, not drawn" } else { "" },
        a.spread,
        values.join(", ")
    );
    if let Some(f) = &a.family {
        s.push_str("\n     ");
        s.push_str(&super::search::family_note(f));
    }
    s
}

/// The report as text.
pub fn report_text(r: &MinimalReport) -> String {
    let mut out = format!(
        "minimal search: degree {}, networks of at most {} elements ({}), ranked by fewest elements, then {}\n",
        r.degree,
        r.max_elements,
        if r.bridges {
            "series-parallel and bridges"
        } else {
            "series-parallel"
        },
        r.prefer.name()
    );
    for s in &r.sizes {
        out.push_str(&format!(
            "  {} elements: {} topologies, {} excluded exactly, {} solved, {} realize{}\n",
            s.elements,
            s.topologies,
            s.excluded,
            s.solved,
            s.found,
            if s.skipped {
                " (skipped: cost limit)"
            } else {
                ""
            }
        ));
    }
    out.push_str(&format!(
        "{} alternatives (canonical elements: R a damper c = R, L an inerter b = L, C a spring k = 1/C):\n",
        r.alternatives.len()
    ));
    for (i, a) in r.alternatives.iter().enumerate() {
        out.push_str(&line(i + 1, a));
        out.push('\n');
    }
    out.push_str(&format!("minimality: {}\n", r.minimality.statement));
    for p in &r.minimality.refuted {
        out.push_str(&format!(
            "  impossible: {} ({} elements): {}\n",
            p.topology,
            p.elements,
            p.certificate.describe()
        ));
    }
    for t in &r.minimality.unrefuted {
        out.push_str(&format!("  not proven impossible: {t}\n"));
    }
    if r.cut_short {
        out.push_str("the search was cut short by `cauer::limits::MAX_MINIMAL_SEARCH_COST`\n");
    }
    out
}
