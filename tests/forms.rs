//! One convention for the two-port forms: the bond-graph/chain route (`cauer tmatrix`, the `.bg`
//! step `derive tmatrix`) and the two-port route (`cauer twoport`, synthesis) give the same
//! matrix, entry by entry, in every form: Z, Y, H and G with both port flows entering, ABCD with
//! the port-2 flow leaving.

use cauer::bondgraph::elaborate::{elaborate, ParameterMode};
use cauer::bondgraph::{chain_transmission, convert, BondGraphError, Section};
use cauer::number::{rat, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::symbolic::{Env, SymMatrix2, SymRational};
use cauer::twoport::{Form, TwoPort, TwoPortError};
use std::process::Command;

type Rf = RationalFunction<Rational>;

/// A rational function of `s` from descending integer coefficients.
fn rf(n: &[i64], d: &[i64]) -> Rf {
    let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    RationalFunction::new(p(n), p(d)).unwrap()
}

/// The same function as a symbolic rational in `s`.
fn sym(f: &Rf) -> SymRational {
    let s = SymRational::s();
    let horner = |p: &Poly<Rational>| {
        p.ascending()
            .iter()
            .rev()
            .fold(SymRational::zero(), |acc, c| {
                acc.mul(&s).add(&SymRational::constant(c.clone()))
            })
    };
    horner(f.num()).div(&horner(f.den())).unwrap()
}

/// A symbolic entry, with `s` its only variable, as a rational function of `s`.
fn univariate(x: &SymRational) -> Rf {
    let (n, d) = x.to_univariate("s").unwrap();
    RationalFunction::new(Poly::from_ascending(n), Poly::from_ascending(d)).unwrap()
}

/// The sections of a non-reciprocal chain with every kind of section: series, shunt,
/// transformer, gyrator.
fn sections() -> Vec<(Section, TwoPort<Rational>)> {
    let z1 = rf(&[2, 0], &[1]); // 2s
    let y2 = rf(&[1], &[3, 0]); // 1/(3s)
    let z3 = rf(&[1, 1], &[1, 2]); // (s+1)/(s+2)
    vec![
        (Section::Series(sym(&z1)), TwoPort::series(z1)),
        (Section::Shunt(sym(&y2)), TwoPort::shunt(y2)),
        (
            Section::Transformer(SymRational::int(2)),
            TwoPort::transformer(rat(2)).unwrap(),
        ),
        (
            Section::Gyrator(SymRational::int(5)),
            TwoPort::gyrator(rat(5)).unwrap(),
        ),
        (Section::Series(sym(&z3)), TwoPort::series(z3)),
    ]
}

fn assert_same(sym_m: &SymMatrix2, tp: &TwoPort<Rational>, what: &str) {
    for (k, x) in sym_m.m.iter().enumerate() {
        let (i, j) = (k / 2, k % 2);
        assert_eq!(
            &univariate(x),
            tp.entry(i, j),
            "{what}: entry {}{} of the {} form",
            i + 1,
            j + 1,
            tp.form()
        );
    }
}

#[test]
fn chain_route_and_twoport_route_agree_in_every_form() {
    let (sym_sections, tp_sections): (Vec<_>, Vec<_>) = sections().into_iter().unzip();
    let m = chain_transmission(&sym_sections).unwrap();
    let t = TwoPort::chain(&tp_sections).unwrap();
    for form in Form::ALL {
        let a = convert(&m, form).unwrap();
        let b = t.to_form(form).unwrap();
        assert_eq!(b.form(), form);
        assert_same(&a, &b, "the five-section chain");
    }
}

#[test]
fn z_and_y_of_a_reciprocal_ladder_are_symmetric_by_both_routes() {
    // series 2s, shunt 1/(3s): z11 = 5s, z12 = z21 = z22 = 3s; y12 = y21 = -1/(2s).
    let (sym_sections, tp_sections): (Vec<_>, Vec<_>) = sections().into_iter().take(2).unzip();
    let m = chain_transmission(&sym_sections).unwrap();
    let t = TwoPort::chain(&tp_sections).unwrap();
    let z = convert(&m, Form::Z).unwrap();
    assert_eq!(univariate(&z.m[1]), rf(&[3, 0], &[1]));
    assert_eq!(z.m[1], z.m[2], "z12 = z21 with both currents entering");
    let y = convert(&m, Form::Y).unwrap();
    assert_eq!(univariate(&y.m[1]), rf(&[-1], &[2, 0]));
    assert_eq!(y.m[1], y.m[2]);
    // H and G of a reciprocal two-port are antisymmetric off the diagonal.
    for form in [Form::H, Form::G] {
        let h = convert(&m, form).unwrap();
        assert_eq!(h.m[1], h.m[2].neg(), "{form}");
    }
    for form in Form::ALL {
        assert_same(
            &convert(&m, form).unwrap(),
            &t.to_form(form).unwrap(),
            "the L section",
        );
    }
}

#[test]
fn a_form_that_does_not_exist_fails_by_both_routes() {
    let z = rf(&[2, 0], &[1]);
    let m = chain_transmission(&[Section::Series(sym(&z))]).unwrap();
    assert_eq!(
        convert(&m, Form::Z).unwrap_err(),
        BondGraphError::FormUndefined { form: Form::Z }
    );
    assert!(matches!(
        TwoPort::series(z).to_form(Form::Z).unwrap_err(),
        TwoPortError::FormDoesNotExist { form: Form::Z, .. }
    ));
}

/// The chain `ladder` of `tests/data/ok/05_electrical_ladder.bg` as `cauer twoport` sections.
const LADDER_FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/ok/05_electrical_ladder.bg"
);
const LADDER_SECTIONS: [&str; 7] = [
    "series(s)",
    "shunt(2*s)",
    "series(s)",
    "shunt(2*s)",
    "transformer(2)",
    "gyrator(50)",
    "series(1/(2*s) + 3)",
];

#[test]
fn a_parsed_chain_agrees_with_the_twoport_route() {
    let source = std::fs::read_to_string(LADDER_FILE).unwrap();
    let parsed = cauer::model::analyze(&source);
    assert!(parsed.diagnostics.is_empty(), "{:?}", parsed.diagnostics);
    let model = parsed.model.unwrap();
    let (elab, diags) = elaborate(&model, ParameterMode::Numeric, Env::new());
    assert!(diags.iter().all(|d| !d.is_error()));
    let m = chain_transmission(&elab.chain("ladder").unwrap().sections).unwrap();
    let l = rf(&[1, 0], &[1]);
    let c = rf(&[2, 0], &[1]);
    let cell = [TwoPort::series(l), TwoPort::shunt(c)];
    let tail = [
        TwoPort::transformer(rat(2)).unwrap(),
        TwoPort::gyrator(rat(50)).unwrap(),
        TwoPort::series(rf(&[6, 1], &[2, 0])),
    ];
    let t = TwoPort::chain(cell.iter().chain(&cell).chain(&tail)).unwrap();
    for form in Form::ALL {
        assert_same(
            &convert(&m, form).unwrap(),
            &t.to_form(form).unwrap(),
            "the parsed ladder",
        );
    }
}

#[test]
fn a_two_port_bond_graph_agrees_with_the_twoport_route() {
    // An L section as a bond graph: the 1-junction carries the series inductance 2 (2s), the
    // 0-junction the shunt capacitance 3 (admittance 3s); port 1 points in, port 2 out.
    let source = "cauer 1
bondgraph lsec domain electrical {
  Se Vin ; 1 a ; I L = 2 ; 0 b ; C Cap = 3 ; Se Vout
  bond Vin -> a as in ; bond a -> L ; bond a -> b ; bond b -> Cap ; bond b -> Vout as out
  port p1 = in
  port p2 = out
}
";
    let parsed = cauer::model::analyze(source);
    assert!(parsed.diagnostics.is_empty(), "{:?}", parsed.diagnostics);
    let (elab, diags) = elaborate(&parsed.model.unwrap(), ParameterMode::Numeric, Env::new());
    assert!(diags.iter().all(|d| !d.is_error()));
    let graph = elab.graph("lsec").unwrap();
    let m = cauer::bondgraph::graph_transmission(graph).unwrap();
    let from_sections =
        chain_transmission(&cauer::bondgraph::sections_of_graph(graph).unwrap()).unwrap();
    assert_eq!(m, from_sections);
    let t = TwoPort::series(rf(&[2, 0], &[1]))
        .cascade(&TwoPort::shunt(rf(&[3, 0], &[1])))
        .unwrap();
    for form in Form::ALL {
        assert_same(
            &convert(&m, form).unwrap(),
            &t.to_form(form).unwrap(),
            "the bond-graph L section",
        );
    }
    // Reciprocal: z12 = z21 = 1/(3s).
    let z = convert(&m, Form::Z).unwrap();
    assert_eq!(univariate(&z.m[1]), rf(&[1], &[3, 0]));
    assert_eq!(z.m[1], z.m[2]);
}

fn cauer(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("the cauer binary runs");
    assert!(
        out.status.success(),
        "cauer {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

#[test]
fn cauer_tmatrix_and_cauer_twoport_print_the_same_matrix_in_every_form() {
    let w = "0.7";
    for form in Form::ALL {
        let name = form.name();
        let tm = cauer(&[
            "tmatrix",
            LADDER_FILE,
            "--chain",
            "ladder",
            "--form",
            name,
            "--at",
            w,
            "--json",
        ]);
        assert_eq!(tm["form"], name);
        let mut args = vec!["twoport"];
        args.extend(LADDER_SECTIONS);
        args.extend(["--form", name, "--at", w, "--json"]);
        let tp = cauer(&args);
        assert_eq!(tp["form"], name);
        for i in 0..2 {
            for j in 0..2 {
                for part in 0..2 {
                    let a = tm["at"][0]["entries"][i][j][part].as_f64().unwrap();
                    let b = tp["at"][0]["matrix"][i][j][part].as_f64().unwrap();
                    assert!(
                        (a - b).abs() <= 1e-12 * (1.0 + a.abs()),
                        "{name} entry {}{} part {part}: tmatrix {a}, twoport {b}",
                        i + 1,
                        j + 1
                    );
                }
            }
        }
    }
}

#[test]
fn cauer_tmatrix_z_of_a_reciprocal_cell_is_symmetric() {
    let z = cauer(&[
        "tmatrix",
        LADDER_FILE,
        "--chain",
        "cell",
        "--form",
        "z",
        "--json",
    ]);
    // series s, shunt 2s: z11 = s + 1/(2s), z12 = z21 = z22 = 1/(2s).
    assert_eq!(z["entries"][0][1], z["entries"][1][0]);
    assert_eq!(z["entries"][0][1], z["entries"][1][1]);
}
