//! Derivation tests on textbook bond graphs, each against hand-derived state equations:
//! a mass-spring-damper, a DC motor with a gyrator, and the two-inertia shaft of the report's
//! figures 22-23 (the flagship control surface), plus its transmission matrix (eq. 41-42).

use cauer::bondgraph::{
    apply_limits, assign_causality, chain_transmission, convert, graph_transmission,
    laplace_transfer, sections_of_graph, state_equations, BondGraph, CausalityWarning, Domain,
    NodeKind, Section, Signal, TwoPortForm, UnknownForm,
};
use cauer::symbolic::{LimitPoint, SymMatrix2, SymRational};

fn v(n: &str) -> SymRational {
    SymRational::var(n)
}
fn int(n: i64) -> SymRational {
    SymRational::int(n)
}
fn q(a: &SymRational, b: &SymRational) -> SymRational {
    a.div(b).unwrap()
}
fn s() -> SymRational {
    SymRational::s()
}

/// Mass m, damper b, spring k on a common velocity, driven by a force F.
fn mass_spring_damper() -> BondGraph {
    let mut g = BondGraph::new("msd", Domain::Translational);
    g.add("F", NodeKind::Se).unwrap();
    g.add("v", NodeKind::One).unwrap();
    g.add("m", NodeKind::I(v("m"))).unwrap();
    g.add("k", NodeKind::C(q(&int(1), &v("k")))).unwrap();
    g.add("b", NodeKind::R(v("b"))).unwrap();
    for (a, b) in [("F", "v"), ("v", "m"), ("v", "k"), ("v", "b")] {
        g.bond(a, b).unwrap();
    }
    g
}

#[test]
fn mass_spring_damper_state_equations() {
    let (ss, causality) = state_equations(&mass_spring_damper()).unwrap();
    assert!(causality.warnings.is_empty(), "{:?}", causality.warnings);
    assert_eq!(
        ss.states
            .iter()
            .map(|s| s.name.as_str())
            .collect::<Vec<_>>(),
        ["p_m", "q_k"]
    );
    // dp/dt = F - (b/m) p - k q,  dq/dt = p/m.
    let a = vec![
        vec![q(&v("b"), &v("m")).neg(), v("k").neg()],
        vec![q(&int(1), &v("m")), int(0)],
    ];
    assert_eq!(ss.a, a);
    assert_eq!(ss.b, vec![vec![int(1)], vec![int(0)]]);
    // Velocity per force: 1/(m s + b + k/s) = s/(m s^2 + b s + k).
    let g = ss
        .transfer_function(0, StateSpaceRow::flow(&mass_spring_damper(), "m"))
        .unwrap();
    let expected = q(
        &s(),
        &v("m")
            .mul(&s())
            .mul(&s())
            .add(&v("b").mul(&s()))
            .add(&v("k")),
    );
    assert_eq!(g, expected);
}

struct StateSpaceRow;
impl StateSpaceRow {
    fn flow(g: &BondGraph, element: &str) -> usize {
        cauer::bondgraph::StateSpace::output_row(Signal::Flow(g.bond_index(element).unwrap()))
    }
    fn effort(g: &BondGraph, element: &str) -> usize {
        cauer::bondgraph::StateSpace::output_row(Signal::Effort(g.bond_index(element).unwrap()))
    }
}

/// An armature (Ra, La) driven by a voltage V, a gyrator Kt, a rotor (J, b).
fn dc_motor() -> BondGraph {
    let mut g = BondGraph::new("motor", Domain::Generic);
    g.add("V", NodeKind::Se).unwrap();
    g.add("i", NodeKind::One).unwrap();
    g.add("Ra", NodeKind::R(v("Ra"))).unwrap();
    g.add("La", NodeKind::I(v("La"))).unwrap();
    g.add("Kt", NodeKind::Gy(v("Kt"))).unwrap();
    g.add("w", NodeKind::One).unwrap();
    g.add("J", NodeKind::I(v("J"))).unwrap();
    g.add("b", NodeKind::R(v("b"))).unwrap();
    for (a, b) in [
        ("V", "i"),
        ("i", "Ra"),
        ("i", "La"),
        ("i", "Kt"),
        ("Kt", "w"),
        ("w", "J"),
        ("w", "b"),
    ] {
        g.bond(a, b).unwrap();
    }
    g
}

#[test]
fn dc_motor_with_gyrator_state_equations() {
    let g = dc_motor();
    let (ss, causality) = state_equations(&g).unwrap();
    assert!(causality.warnings.is_empty(), "{:?}", causality.warnings);
    // d(lambda)/dt = V - (Ra/La) lambda - (Kt/J) h,  dh/dt = (Kt/La) lambda - (b/J) h.
    let a = vec![
        vec![q(&v("Ra"), &v("La")).neg(), q(&v("Kt"), &v("J")).neg()],
        vec![q(&v("Kt"), &v("La")), q(&v("b"), &v("J")).neg()],
    ];
    assert_eq!(ss.a, a);
    assert_eq!(ss.b, vec![vec![int(1)], vec![int(0)]]);
    // Speed per voltage: Kt / ((La s + Ra)(J s + b) + Kt^2).
    let w = StateSpaceRow::flow(&g, "J");
    let tf = ss.transfer_function(0, w).unwrap();
    let den = v("La")
        .mul(&s())
        .add(&v("Ra"))
        .mul(&v("J").mul(&s()).add(&v("b")))
        .add(&v("Kt").mul(&v("Kt")));
    assert_eq!(tf, q(&v("Kt"), &den));
    // The Laplace-domain solve agrees with C (sI - A)^-1 B + D.
    let direct = laplace_transfer(&g, "V", Signal::Flow(g.bond_index("J").unwrap())).unwrap();
    assert_eq!(direct, tf);
}

/// The control surface of figure 23: hull rate wb (flow source), actuator `actuator` between hull
/// and motor on a 0-junction (common torque), motor inertia Jm with bearing damping B1, shaft
/// compliance 1/K on a 0-junction, surface inertia Js with damping B2 and hydrodynamic spring
/// 1/kh, disturbance torque Td on the surface.
fn control_surface(actuator: NodeKind) -> BondGraph {
    let mut g = BondGraph::new("surface", Domain::Rotational);
    let one = int(1);
    g.add("Td", NodeKind::Se).unwrap();
    g.add("wb", NodeKind::Sf).unwrap();
    let name = if matches!(actuator, NodeKind::Unknown(_)) {
        "Za"
    } else {
        "Ta"
    };
    g.add(name, actuator).unwrap();
    g.add("h0", NodeKind::Zero).unwrap();
    g.add("wm", NodeKind::One).unwrap();
    g.add("k0", NodeKind::Zero).unwrap();
    g.add("ws", NodeKind::One).unwrap();
    g.add("Is", NodeKind::I(v("Js"))).unwrap();
    g.add("Ch", NodeKind::C(q(&one, &v("kh")))).unwrap();
    g.add("Im", NodeKind::I(v("Jm"))).unwrap();
    g.add("Ck", NodeKind::C(q(&one, &v("K")))).unwrap();
    g.add("Rs", NodeKind::R(v("B2"))).unwrap();
    g.add("Rm", NodeKind::R(v("B1"))).unwrap();
    let p1 = g.bond("wb", "h0").unwrap();
    if name == "Ta" {
        g.bond("Ta", "h0").unwrap();
    } else {
        g.bond("h0", "Za").unwrap();
    }
    for (a, b) in [
        ("h0", "wm"),
        ("wm", "Im"),
        ("wm", "Rm"),
        ("wm", "k0"),
        ("k0", "Ck"),
        ("k0", "ws"),
        ("ws", "Is"),
        ("ws", "Rs"),
        ("ws", "Ch"),
    ] {
        g.bond(a, b).unwrap();
    }
    let p2 = g.bond("Td", "ws").unwrap();
    g.port("p1", p1);
    g.port("p2", p2);
    g
}

#[test]
fn two_inertia_shaft_state_equations_eq34() {
    let (ss, causality) = state_equations(&control_surface(NodeKind::Se)).unwrap();
    assert!(causality.warnings.is_empty(), "{:?}", causality.warnings);
    let names: Vec<&str> = ss.states.iter().map(|s| s.name.as_str()).collect();
    // (h_s, theta_s, h_m, theta_k) of eq. 34.
    assert_eq!(names, ["p_Is", "q_Ch", "p_Im", "q_Ck"]);
    assert_eq!(ss.inputs, ["Td", "wb", "Ta"]);
    let z = || int(0);
    // Hand derivation (with +kh, docs/errata.md):
    //   dh_s/dt = -(B2/Js) h_s - kh theta_s + K theta_k + Td
    //   dtheta_s/dt = h_s/Js
    //   dh_m/dt = -(B1/Jm) h_m - K theta_k + Ta
    //   dtheta_k/dt = h_m/Jm - h_s/Js
    let a = vec![
        vec![q(&v("B2"), &v("Js")).neg(), v("kh").neg(), z(), v("K")],
        vec![q(&int(1), &v("Js")), z(), z(), z()],
        vec![z(), z(), q(&v("B1"), &v("Jm")).neg(), v("K").neg()],
        vec![q(&int(1), &v("Js")).neg(), z(), q(&int(1), &v("Jm")), z()],
    ];
    assert_eq!(ss.a, a);
    // B of eq. 34 as printed: the hull rate does not reach the states under an ideal torque.
    let b = vec![
        vec![int(1), z(), z()],
        vec![z(), z(), z()],
        vec![z(), z(), int(1)],
        vec![z(), z(), z()],
    ];
    assert_eq!(ss.b, b);
}

/// Eq. 34 as printed, with `k_o = -kh` (the report's sign) and the printed positions.
fn eq34_printed() -> Vec<Vec<SymRational>> {
    let z = || int(0);
    let ko = v("kh").neg();
    vec![
        vec![z(), v("K"), q(&v("B2"), &v("Js")).neg(), ko],
        vec![z(), z(), z(), q(&int(1), &v("Js"))],
        vec![q(&v("B1"), &v("Jm")).neg(), v("K").neg(), z(), z()],
        vec![q(&int(1), &v("Jm")), z(), q(&int(1), &v("Js")).neg(), z()],
    ]
}

#[test]
fn eq34_printed_a_matrix_is_garbled_as_documented() {
    // What differs: the printed columns are ordered (h_m, theta_k, h_s, theta_s), not as labelled
    // (h_s, theta_s, h_m, theta_k); with that permutation rows 1, 3 and 4 match the derivation
    // (and k_o = -kh), but row 2 puts 1/Js under theta_s where it belongs under h_s. So the printed
    // matrix is neither right as labelled nor under any single column permutation.
    let (ss, _) = state_equations(&control_surface(NodeKind::Se)).unwrap();
    let printed = eq34_printed();
    assert_ne!(ss.a, printed);
    let perm = [2usize, 3, 0, 1]; // printed column j holds derived column perm[j]
    let permuted: Vec<Vec<SymRational>> =
        ss.a.iter()
            .map(|row| perm.iter().map(|&j| row[j].clone()).collect())
            .collect();
    for r in [0, 2, 3] {
        assert_eq!(permuted[r], printed[r], "row {}", r + 1);
    }
    assert_ne!(permuted[1], printed[1]);
    assert_eq!(permuted[1][2], printed[1][3]); // 1/Js, one column off
                                               // Same non-zero count (eight entries), as the structure is otherwise the same.
    let nnz = |m: &Vec<Vec<SymRational>>| m.iter().flatten().filter(|x| !x.is_zero()).count();
    assert_eq!(nnz(&ss.a), nnz(&printed));
}

#[test]
fn surface_rate_per_actuator_torque_eq35() {
    // omega_cs / Ta = s / (n4 s^4 + n3 s^3 + n2 s^2 + n1 s + kh), eq. 35-36 with +kh:
    // n4 = Js Jm / K, n3 = (B1 Js + B2 Jm)/K, n2 = B1 B2/K + Js + Jm + Jm kh/K,
    // n1 = B1 + B2 + B1 kh / K (eq. 36 prints `b1 - b1 ko/k + b`).
    let g = control_surface(NodeKind::Se);
    let (ss, _) = state_equations(&g).unwrap();
    let row = StateSpaceRow::flow(&g, "Is");
    let tf = ss.transfer_function(2, row).unwrap();
    let k = v("K");
    let n4 = q(&v("Js").mul(&v("Jm")), &k);
    let n3 = q(&v("B1").mul(&v("Js")).add(&v("B2").mul(&v("Jm"))), &k);
    let n2 = q(&v("B1").mul(&v("B2")), &k)
        .add(&v("Js"))
        .add(&v("Jm"))
        .add(&q(&v("Jm").mul(&v("kh")), &k));
    let n1 = v("B1").add(&v("B2")).add(&q(&v("B1").mul(&v("kh")), &k));
    let s = s();
    let den = n4
        .mul(&s.pow(4).unwrap())
        .add(&n3.mul(&s.pow(3).unwrap()))
        .add(&n2.mul(&s.pow(2).unwrap()))
        .add(&n1.mul(&s))
        .add(&v("kh"));
    assert_eq!(tf, q(&s, &den));
    // With K -> inf it is the natural response 1/Zp of docs/errata.md.
    let zp = v("Js")
        .add(&v("Jm"))
        .mul(&s)
        .add(&v("B1"))
        .add(&v("B2"))
        .add(&q(&v("kh"), &s));
    assert_eq!(
        tf.limit("K", LimitPoint::Infinity).unwrap(),
        zp.inv().unwrap()
    );
}

fn eq41_chain() -> Vec<Section> {
    let s = s();
    vec![
        Section::Shunt(v("Za").inv().unwrap()),
        Section::Series(v("B1").add(&v("Jm").mul(&s))),
        Section::Shunt(q(&s, &v("K"))),
        Section::Series(v("B2").add(&v("Js").mul(&s)).add(&q(&v("kh"), &s))),
    ]
}

#[test]
fn chain_and_bond_graph_give_the_same_transmission_matrix() {
    let g = control_surface(NodeKind::Unknown(UnknownForm::Impedance));
    let from_graph = graph_transmission(&g).unwrap();
    let from_chain = chain_transmission(&eq41_chain()).unwrap();
    assert_eq!(from_graph, from_chain);
    let sections = sections_of_graph(&g).unwrap();
    assert_eq!(chain_transmission(&sections).unwrap(), from_chain);
}

#[test]
fn eq42_with_the_shaft_rigid() {
    let m = chain_transmission(&eq41_chain()).unwrap();
    let m = apply_limits(&m, &[("K".to_string(), LimitPoint::Infinity)]).unwrap();
    let s = s();
    let zp = v("Js")
        .add(&v("Jm"))
        .mul(&s)
        .add(&v("B1"))
        .add(&v("B2"))
        .add(&q(&v("kh"), &s));
    let ya = v("Za").inv().unwrap();
    let eq42 = SymMatrix2::new(int(1), zp.clone(), ya.clone(), ya.mul(&zp).add(&int(1)));
    assert_eq!(m, eq42);
    assert_eq!(m.m[1].to_plain(), "B1 + B2 + (Jm + Js)*s + kh/s");
    // Reciprocal two-port: det M = 1.
    assert!(m.det().is_one());
    // Z form: e1 = (A/C) f1 - (det/C) f2 with f2 leaving.
    let z = convert(&m, TwoPortForm::Z).unwrap();
    assert_eq!(z.m[0], v("Za"));
}

#[test]
fn derivative_causality_and_algebraic_loops_are_reported() {
    // Two inertias on one common-flow junction: one of them is in derivative causality.
    let mut g = BondGraph::new("rigid", Domain::Rotational);
    g.add("T", NodeKind::Se).unwrap();
    g.add("w", NodeKind::One).unwrap();
    g.add("J1", NodeKind::I(v("J1"))).unwrap();
    g.add("J2", NodeKind::I(v("J2"))).unwrap();
    for (a, b) in [("T", "w"), ("w", "J1"), ("w", "J2")] {
        g.bond(a, b).unwrap();
    }
    let c = assign_causality(&g);
    assert_eq!(
        c.warnings,
        vec![CausalityWarning::DerivativeCausality {
            element: "J2".to_string()
        }]
    );
    assert!(state_equations(&g).is_err());
    // A resistive network without storage: one arbitrary choice fixes the others.
    let mut g = BondGraph::new("loop", Domain::Electrical);
    g.add("E", NodeKind::Se).unwrap();
    g.add("a", NodeKind::One).unwrap();
    g.add("R1", NodeKind::R(v("R1"))).unwrap();
    g.add("b", NodeKind::Zero).unwrap();
    g.add("R2", NodeKind::R(v("R2"))).unwrap();
    g.add("R3", NodeKind::R(v("R3"))).unwrap();
    for (x, y) in [
        ("E", "a"),
        ("a", "R1"),
        ("a", "b"),
        ("b", "R2"),
        ("b", "R3"),
    ] {
        g.bond(x, y).unwrap();
    }
    let c = assign_causality(&g);
    assert!(
        matches!(&c.warnings[..], [CausalityWarning::AlgebraicLoop { chosen, elements }]
            if chosen == "R1" && elements == &["R2".to_string(), "R3".to_string()]),
        "{:?}",
        c.warnings
    );
    // Its current per voltage is 1/(R1 + R2 R3/(R2 + R3)), with the loop solved exactly.
    let i = laplace_transfer(&g, "E", Signal::Flow(g.bond_index("R1").unwrap())).unwrap();
    let par = q(&v("R2").mul(&v("R3")), &v("R2").add(&v("R3")));
    assert_eq!(i, v("R1").add(&par).inv().unwrap());
    let _ = StateSpaceRow::effort(&g, "R1");
}
