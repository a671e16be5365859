//! The network JSON is complete: the impedance is rebuilt from the document alone (its elements,
//! nodes, dotted nodes and couplings, by nodal analysis in complex `f64`) and compared with the
//! function the document states, for every realization method, including Brune's coupled coils.
//! Exact values agree with their floats, and irrational values carry their algebraic description.

use cauer::domain::{map, Domain, ElectricalMapping};
use cauer::emit::{json, Document};
use cauer::number::{parse_decimal, rat, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::{gewertz::gewertz, realize, Method};
use num_complex::Complex64;
use serde_json::Value;
use std::collections::BTreeMap;

type Rf = RationalFunction<Rational>;

fn rfi(num: &[i64], den: &[i64]) -> Rf {
    RationalFunction::new(
        Poly::from_descending(num.iter().map(|&x| rat(x)).collect()),
        Poly::from_descending(den.iter().map(|&x| rat(x)).collect()),
    )
    .unwrap()
}

fn flagship() -> Rf {
    let d = |s: &str| parse_decimal(s).unwrap();
    RationalFunction::new(
        Poly::from_descending(vec![d("1.702e5"), d("2.192e6"), d("6.498e5")]),
        Poly::from_descending(vec![d("1"), d("0.7527"), d("0.4306")]),
    )
    .unwrap()
}

/// A degree-4 minimum function: D = (s^2 + s + 1)(s^2 + 2 s + 5), A(u) = (u - 2)^2 (u + 1).
fn minimum4() -> Rf {
    let d = Poly::from_descending(vec![rat(1), rat(1), rat(1)])
        * Poly::from_descending(vec![rat(1), rat(2), rat(5)]);
    let a = Poly::from_descending(vec![rat(1), rat(-4), rat(4)])
        * Poly::from_descending(vec![rat(1), rat(1)]);
    gewertz(&d, &a).unwrap()
}

fn document(z: &Rf, method: Method) -> Value {
    let r = realize(z, method).unwrap_or_else(|e| panic!("{method}: {e}"));
    let domain = Domain::Electrical {
        mapping: ElectricalMapping::Impedance,
    };
    let c = map(&r.network, &domain).unwrap();
    let doc = Document {
        name: "Z",
        function: z,
        realization: &r,
        circuit: &c,
    };
    let text = serde_json::to_string(&json::document(&doc)).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn eval_list(v: &Value, s: Complex64) -> Complex64 {
    v.as_array()
        .unwrap()
        .iter()
        .fold(Complex64::new(0.0, 0.0), |acc, c| {
            acc * s + c.as_f64().unwrap()
        })
}

/// Solves `a x = b` by Gaussian elimination with partial pivoting.
#[allow(clippy::needless_range_loop)]
fn solve(mut a: Vec<Vec<Complex64>>, mut b: Vec<Complex64>) -> Vec<Complex64> {
    let n = b.len();
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| a[i][col].norm().partial_cmp(&a[j][col].norm()).unwrap())
            .unwrap();
        a.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..n {
            let f = a[r][col] / a[col][col];
            if f != Complex64::new(0.0, 0.0) {
                for k in col..n {
                    let t = a[col][k];
                    a[r][k] -= f * t;
                }
                let t = b[col];
                b[r] -= f * t;
            }
        }
    }
    let mut x = vec![Complex64::new(0.0, 0.0); n];
    for r in (0..n).rev() {
        let mut acc = b[r];
        for k in r + 1..n {
            acc -= a[r][k] * x[k];
        }
        x[r] = acc / a[r][r];
    }
    x
}

/// The port impedance `V(p) / I` of the document's network at `s`, by modified nodal analysis:
/// node voltages (node `n` is the reference) and one current per inductor, flowing from its first
/// listed (dotted) node to its second; a coupling adds `M s i_other` to both inductors' voltages.
fn rebuilt_impedance(doc: &Value, s: Complex64) -> Complex64 {
    let elements = doc["elements"].as_array().unwrap();
    let mut nodes: BTreeMap<String, usize> = BTreeMap::new();
    let mut inductors: BTreeMap<String, usize> = BTreeMap::new();
    for e in elements {
        if let Some(ns) = e.get("nodes") {
            for n in ns.as_array().unwrap() {
                let n = n.as_str().unwrap().to_string();
                if n != "n" {
                    let k = nodes.len();
                    nodes.entry(n).or_insert(k);
                }
            }
            if e["kind"] == "L" {
                let k = inductors.len();
                inductors.insert(e["name"].as_str().unwrap().to_string(), k);
            }
        }
    }
    let nv = nodes.len();
    let size = nv + inductors.len();
    let zero = Complex64::new(0.0, 0.0);
    let mut a = vec![vec![zero; size]; size];
    let mut b = vec![zero; size];
    let idx = |n: &str| nodes.get(n).copied();
    let stamp = |a: &mut Vec<Vec<Complex64>>, p: Option<usize>, q: Option<usize>, y: Complex64| {
        if let Some(p) = p {
            a[p][p] += y;
        }
        if let Some(q) = q {
            a[q][q] += y;
        }
        if let (Some(p), Some(q)) = (p, q) {
            a[p][q] -= y;
            a[q][p] -= y;
        }
    };
    for e in elements {
        let Some(ns) = e.get("nodes") else { continue };
        let ns: Vec<&str> = ns
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap())
            .collect();
        let (p, q) = (idx(ns[0]), idx(ns[1]));
        let v = e["value"].as_f64().unwrap();
        match e["kind"].as_str().unwrap() {
            "R" => stamp(&mut a, p, q, Complex64::new(1.0 / v, 0.0)),
            "C" => stamp(&mut a, p, q, s * v),
            "L" => {
                let k = nv + inductors[e["name"].as_str().unwrap()];
                if let Some(p) = p {
                    a[p][k] += 1.0;
                    a[k][p] += 1.0;
                }
                if let Some(q) = q {
                    a[q][k] -= 1.0;
                    a[k][q] -= 1.0;
                }
                a[k][k] -= s * v;
            }
            other => panic!("unexpected kind {other}"),
        }
    }
    for e in elements {
        if e["kind"] == "transformer" {
            let c = e["coupled"].as_array().unwrap();
            let i = nv + inductors[c[0].as_str().unwrap()];
            let j = nv + inductors[c[1].as_str().unwrap()];
            let m = e["mutual"].as_f64().unwrap();
            a[i][j] -= s * m;
            a[j][i] -= s * m;
        }
    }
    b[idx("p").unwrap()] = Complex64::new(1.0, 0.0);
    solve(a, b)[idx("p").unwrap()]
}

fn check(z: &Rf, method: Method) {
    let doc = document(z, method);
    assert_eq!(doc["verified"], true);
    for k in -12..=12 {
        let w = 10f64.powf(k as f64 / 6.0 + 0.013);
        let s = Complex64::new(0.0, w);
        let want = eval_list(&doc["function"]["num"], s) / eval_list(&doc["function"]["den"], s);
        let got = rebuilt_impedance(&doc, s);
        let err = (got - want).norm() / want.norm();
        assert!(
            err < 1e-8,
            "{method} at w = {w}: {got} vs {want} ({err:e})\n{doc:#}"
        );
    }
    // Every exact value reads back as its float; irrational ones carry their description.
    for e in doc["elements"].as_array().unwrap() {
        match e["exactness"].as_str().unwrap() {
            "exact" => {
                let exact = e["exact"].as_str().unwrap();
                let q: Rational = exact.parse().unwrap();
                assert_eq!(
                    cauer::number::rational_to_f64(&q),
                    e["value"].as_f64().unwrap(),
                    "{e}"
                );
            }
            "algebraic" => {
                assert!(e["exact"].is_null());
                assert!(e["algebraic"]["poly"].as_array().unwrap().len() >= 3, "{e}");
            }
            _ => {}
        }
    }
}

#[test]
fn every_method_rebuilds_from_its_json() {
    let lc = rfi(&[1, 0, 4, 0, 3], &[1, 0, 2, 0]);
    let rc = rfi(&[1, 4, 3], &[1, 2, 0]);
    for m in [
        Method::Foster1,
        Method::Foster2,
        Method::Cauer1,
        Method::Cauer2,
    ] {
        check(&lc, m);
        check(&rc, m);
    }
    check(&flagship(), Method::Ladder);
    check(&flagship(), Method::Auto);
    let biquad = rfi(&[1, 1, 1], &[1, 1, 4]);
    for m in [Method::Brune, Method::BottDuffin, Method::Auto] {
        check(&biquad, m);
        check(&minimum4(), m);
    }
}

#[test]
fn irrational_foster_values_rebuild_from_their_json() {
    // Poles at s^2 = (-3 +- sqrt 5)/2.
    let z = rfi(&[1, 0, 1, 0], &[1, 0, 3, 0, 1]);
    check(&z, Method::Foster1);
    check(&z, Method::Foster2);
}

#[test]
fn brune_coils_carry_their_polarity_and_exact_mutual_inductance() {
    let doc = document(&rfi(&[1, 1, 1], &[1, 1, 4]), Method::Brune);
    let els = doc["elements"].as_array().unwrap();
    let k = els.iter().find(|e| e["kind"] == "transformer").unwrap();
    assert!(k["mutual_exact"].is_string(), "{k}");
    assert!(k["turns_ratio_exact"].is_string(), "{k}");
    for name in k["coupled"].as_array().unwrap() {
        let l = els.iter().find(|e| e["name"] == *name).unwrap();
        assert_eq!(l["dot"], l["nodes"][0], "{l}");
    }
}

#[test]
fn exact_two_thirds_is_written_at_full_precision() {
    // The example of the issue: C = 2/3 exactly, not 0.666667.
    let doc = document(&rfi(&[1, 0, 4, 0, 3], &[1, 0, 2, 0]), Method::Foster1);
    let c = doc["elements"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["exact"] == "2/3")
        .unwrap();
    assert_eq!(c["value"].as_f64().unwrap(), 2.0 / 3.0);
}
