//! Energy domains along bonds: a bond joins two nodes of the same domain, unless one end is a
//! transducer.
//!
//! Every element and junction of a bond graph has a domain: its own `domain` clause, else the
//! graph's (`bondgraph g domain rotational`). Effort and flow keep their physical meaning along a
//! bond, so a bond from an electrical source into a translational junction would add volts to
//! newtons. Only a two-port element converts between domains: a `TF` (a lever, a gear, a
//! hydraulic piston) or a `GY` (a DC motor's `T = k_t i`), and their modulated forms; bonds at
//! those are not checked. Nodes without a known domain (no clause and none for the graph) are
//! not checked either.
//!
//! # References
//! - D. C. Karnopp, D. L. Margolis and R. C. Rosenberg, *System Dynamics*, Wiley, ch. 3
//!   (transducers between energy domains).

use super::ast::{BondGraph, Domain, ElementKind, Span};
use super::diagnostic::{Diagnostic, DiagnosticKind};
use std::collections::HashMap;

/// What the check knows of a node: its domain, if known, and whether it converts domains.
#[derive(Clone, Copy)]
struct NodeDomain {
    domain: Option<Domain>,
    transducer: bool,
}

/// The diagnostics of bonds whose two ends lie in different energy domains with no transducer
/// at either end, in source order. Linear in the size of the graph.
pub(crate) fn check_bond_domains(g: &BondGraph) -> Vec<Diagnostic> {
    let mut nodes: HashMap<&str, NodeDomain> = HashMap::new();
    for e in &g.elements {
        let transducer = matches!(
            e.kind,
            ElementKind::Transformer
                | ElementKind::Gyrator
                | ElementKind::ModulatedTransformer
                | ElementKind::ModulatedGyrator
        );
        nodes.insert(
            e.name.name.as_str(),
            NodeDomain {
                domain: g.domain_of(e),
                transducer,
            },
        );
    }
    for j in &g.junctions {
        nodes.insert(
            j.name.name.as_str(),
            NodeDomain {
                domain: j.domain.or(g.domain).map(|d| d.domain),
                transducer: false,
            },
        );
    }
    let mut out = Vec::new();
    for b in &g.bonds {
        let (Some(from), Some(to)) = (
            nodes.get(b.from.name.as_str()),
            nodes.get(b.to.name.as_str()),
        ) else {
            // An unknown end is reported as a dangling bond elsewhere.
            continue;
        };
        if from.transducer || to.transducer {
            continue;
        }
        let (Some(a), Some(z)) = (from.domain, to.domain) else {
            continue;
        };
        if a != z {
            out.push(
                Diagnostic::new(
                    DiagnosticKind::DomainMismatch {
                        from: b.from.name.clone(),
                        from_domain: a,
                        to: b.to.name.clone(),
                        to_domain: z,
                    },
                    Span::new(b.from.span.start, b.to.span.end),
                )
                .with_hint(
                    "a bond keeps its domain; join domains through a `TF` or `GY` (a motor is \
                     `GY k = kt`), or give both ends the same `domain`",
                ),
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::lang::{analyze, DiagnosticKind};

    fn mismatches(src: &str) -> Vec<String> {
        analyze(src)
            .diagnostics
            .iter()
            .filter(|d| matches!(d.kind, DiagnosticKind::DomainMismatch { .. }))
            .map(|d| d.message())
            .collect()
    }

    #[test]
    fn a_bond_between_domains_needs_a_transducer() {
        let bad = "cauer 1\nbondgraph g domain translational {\n Se V domain electrical\n \
                   1 v\n R r = 1\n bond V -> v ; bond v -> r\n}\n";
        assert_eq!(
            mismatches(bad),
            vec!["a bond joins `V` (electrical) to `v` (translational)".to_string()]
        );
        // The same source through a gyrator is a motor.
        let ok = "cauer 1\nbondgraph g domain translational {\n Se V domain electrical\n \
                  1 i domain electrical\n GY k = 2\n 1 v\n R r = 1\n \
                  bond V -> i ; bond i -> k ; bond k -> v ; bond v -> r\n}\n";
        assert!(mismatches(ok).is_empty());
        // Two junctions of different domains.
        let bad = "cauer 1\nbondgraph g {\n Se F domain translational\n \
                   1 a domain translational\n 0 b domain hydraulic\n R r = 1 domain hydraulic\n \
                   bond F -> a ; bond a -> b ; bond b -> r\n}\n";
        assert_eq!(mismatches(bad).len(), 1);
    }
}
