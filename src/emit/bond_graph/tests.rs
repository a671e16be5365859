//! Tests of the bond-graph drawings and the causal assignment's text.
use super::*;
use crate::bondgraph::causality::assign_causality;
use crate::bondgraph::model::{BondGraph, Domain, NodeKind};
use crate::symbolic::SymRational;

fn one() -> SymRational {
    SymRational::constant(crate::number::rat(1))
}

/// A ladder of `n` cells: Se -> 1 (R, I) -> 0 (C) -> 1 (R, I) -> ...
pub(crate) fn ladder(n: usize) -> BondGraph {
    let mut g = BondGraph::new("ladder", Domain::Translational);
    g.add("u", NodeKind::Se).unwrap();
    let mut prev = "u".to_string();
    for k in 0..n {
        let (j, kind) = if k % 2 == 0 {
            (format!("j{k}"), NodeKind::One)
        } else {
            (format!("j{k}"), NodeKind::Zero)
        };
        g.add(&j, kind.clone()).unwrap();
        g.bond(&prev, &j).unwrap();
        if kind == NodeKind::One {
            g.add(&format!("R{k}"), NodeKind::R(one())).unwrap();
            g.add(&format!("I{k}"), NodeKind::I(one())).unwrap();
            g.bond(&j, &format!("R{k}")).unwrap();
            g.bond(&j, &format!("I{k}")).unwrap();
        } else {
            g.add(&format!("C{k}"), NodeKind::C(one())).unwrap();
            g.bond(&j, &format!("C{k}")).unwrap();
        }
        prev = j;
    }
    g
}

fn assert_clean(d: &Drawing) {
    let boxes = text_boxes(d);
    for (i, a) in boxes.iter().enumerate() {
        assert!(
            a.x0 >= 0.0 && a.y0 >= 0.0 && a.x1 <= d.width && a.y1 <= d.height,
            "{a:?} leaves the {}x{} canvas",
            d.width,
            d.height
        );
        for b in &boxes[i + 1..] {
            assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
        }
    }
}

#[test]
fn a_thirty_element_graph_is_drawn_without_collisions() {
    let g = ladder(12);
    assert!(g.nodes.len() >= 30, "{}", g.nodes.len());
    let c = assign_causality(&g);
    let d = layout(&g, &c);
    assert_clean(&d);
    let svg = svg(&d);
    assert_eq!(svg.matches("class=\"stroke\"").count(), g.bonds.len());
    assert!(svg.contains("state p<tspan") && svg.contains(">I0</tspan>"));
    assert!(svg.contains(">C1</tspan>"));
    let tikz = tikz(&d);
    assert!(tikz.contains("\\documentclass[tikz") && tikz.contains("state $p_{\\mathrm{I0}}$"));
}

/// Two bonds that leave a junction at a small angle: their causal strokes are shortened so
/// that they do not meet (on the flagship they crossed in a caret at the top of the
/// 1-junction).
#[test]
fn causal_strokes_at_one_junction_do_not_meet() {
    let mut g = BondGraph::new("star", Domain::Rotational);
    g.add("u", NodeKind::Se).unwrap();
    g.add("j", NodeKind::One).unwrap();
    g.bond("u", "j").unwrap();
    for k in 0..5 {
        g.add(&format!("R{k}"), NodeKind::R(one())).unwrap();
        g.bond("j", &format!("R{k}")).unwrap();
    }
    g.add("I", NodeKind::I(one())).unwrap();
    g.bond("j", "I").unwrap();
    let d = layout(&g, &assign_causality(&g));
    let halves = stroke_half_lengths(&d);
    let full = vec![STROKE_HALF; d.bonds.len()];
    let mut met_before = 0;
    for i in 0..d.bonds.len() {
        for j in i + 1..d.bonds.len() {
            let (a, b) = (
                marks(&d.bonds[i], halves[i]).1,
                marks(&d.bonds[j], halves[j]).1,
            );
            assert!(
                segment_distance(a, b) >= 2.0 || halves[i].min(halves[j]) <= STROKE_HALF_MIN,
                "strokes of bonds {i} and {j} meet"
            );
            let (a, b) = (marks(&d.bonds[i], full[i]).1, marks(&d.bonds[j], full[j]).1);
            if segment_distance(a, b) < 2.0 {
                met_before += 1;
            }
        }
    }
    assert!(
        met_before > 0,
        "no two full-length strokes met: the test means nothing"
    );
    assert!(halves.iter().all(|&h| h >= STROKE_HALF_MIN));
}

#[test]
fn segment_distance_is_zero_for_crossing_segments() {
    assert_eq!(
        segment_distance((0.0, 0.0, 2.0, 2.0), (0.0, 2.0, 2.0, 0.0)),
        0.0
    );
    assert!((segment_distance((0.0, 0.0, 1.0, 0.0), (0.0, 3.0, 1.0, 3.0)) - 3.0).abs() < 1e-12);
    assert!((segment_distance((0.0, 0.0, 1.0, 0.0), (2.0, 0.0, 3.0, 0.0)) - 1.0).abs() < 1e-12);
}

#[test]
fn causality_text_lists_strokes_and_states() {
    let g = ladder(2);
    let c = assign_causality(&g);
    let a = causal_assignment(&g, &c);
    let text = causality_text(&a);
    // The source imposes the effort on the first junction.
    assert_eq!(a.bonds[0].effort_to, "j0");
    assert!(
        text.contains("I0 (I): integral causality, state p_I0"),
        "{text}"
    );
    assert!(
        text.contains("C1 (C): integral causality, state q_C1"),
        "{text}"
    );
}
