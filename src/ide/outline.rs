//! The outline of a model (an editor's document symbols): the model, its parameters and plants,
//! its bond graphs with their elements, junctions and ports, its chains with their unknowns,
//! and its steps, in source order.

use super::symbols::SymbolKind;
use super::Analysis;
use crate::lang::Span;
use serde::Serialize;

/// One entry of the outline.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct OutlineItem {
    /// The name shown (a step's first line for a step).
    pub name: String,
    /// What it is; `None` for a step.
    pub kind: Option<SymbolKind>,
    /// The whole statement or block.
    pub span: Span,
    /// The name's bytes (the span to select).
    pub name_span: Span,
    /// The entries inside a block.
    pub children: Vec<OutlineItem>,
}

/// The outline of the analyzed source.
pub fn outline(a: &Analysis) -> Vec<OutlineItem> {
    let mut top: Vec<OutlineItem> = Vec::new();
    for s in &a.index.symbols {
        let entry = OutlineItem {
            name: s.name.clone(),
            kind: Some(s.kind),
            span: s.span,
            name_span: s.name_span,
            children: Vec::new(),
        };
        match (&s.scope, s.kind) {
            (_, SymbolKind::Result) => {}
            (None, _) => top.push(entry),
            (Some(scope), _) => {
                if let Some(parent) = top.iter_mut().find(|p| {
                    p.name == *scope
                        && matches!(p.kind, Some(SymbolKind::BondGraph | SymbolKind::Chain))
                }) {
                    parent.children.push(entry);
                }
            }
        }
    }
    if let Some(model) = &a.model {
        for step in &model.steps {
            let line = a.text(step.span).lines().next().unwrap_or("").trim();
            let name: String = line.chars().take(60).collect();
            top.push(OutlineItem {
                name: if name.is_empty() {
                    step.kind.keyword().to_string()
                } else {
                    name
                },
                kind: None,
                span: step.span,
                name_span: step.span,
                children: Vec::new(),
            });
        }
    }
    top.sort_by_key(|i| i.span.start);
    top
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_hold_their_items_and_steps_follow() {
        let src = include_str!("../../examples/submarine_actuator.bg");
        let a = Analysis::new("m.bg", src);
        let items = outline(&a);
        let shaft = items.iter().find(|i| i.name == "shaft").unwrap();
        assert_eq!(shaft.kind, Some(SymbolKind::BondGraph));
        assert!(shaft.children.iter().any(|c| c.name == "Rm"));
        assert!(items.iter().any(|i| i.kind.is_none()));
        assert!(items.windows(2).all(|w| w[0].span.start <= w[1].span.start));
    }
}
