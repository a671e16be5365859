//! Tests of the multivariate polynomials (in their own file, to keep `mpoly.rs` short).
use super::*;
use crate::number::rat;

fn v(n: &str) -> MultiPoly {
    MultiPoly::var(n)
}
fn c(n: i64) -> MultiPoly {
    MultiPoly::constant(rat(n))
}

#[test]
fn arithmetic_and_division() {
    let a = v("x").add(&v("y"));
    let b = v("x").sub(&v("y"));
    let p = a.mul(&b);
    assert_eq!(p, v("x").pow(2).sub(&v("y").pow(2)));
    assert_eq!(p.exact_div(&a), Some(b.clone()));
    assert_eq!(p.exact_div(&v("x")), None);
    assert_eq!(a.pow(3).coeff_in("x", 1), v("y").pow(2).scale(&rat(3)));
}

#[test]
fn gcd_finds_common_factors() {
    let f = v("s").mul(&v("K")).add(&c(1)); // K s + 1
    let g1 = v("s").add(&v("B"));
    let g2 = v("s").pow(2).add(&c(3));
    let a = f.mul(&g1).mul(&v("J"));
    let b = f.mul(&g2).mul(&v("J")).mul(&v("s"));
    let g = a.gcd(&b);
    assert_eq!(g, f.mul(&v("J")).normalized());
    assert!(g1.gcd(&g2).is_one());
}

#[test]
fn coprime_pairs_are_settled_by_one_evaluation() {
    // (K s + 1)^12 and (K + s)^12: coprime, found without the remainder sequence.
    let a = v("K").mul(&v("s")).add(&c(1)).pow(12);
    let b = v("K").add(&v("s")).pow(12);
    assert!(coprime_by_evaluation(&a, &b, "K"));
    assert!(a.gcd(&b).is_one());
    // A common factor is not mistaken for none, and is found.
    let f = v("K").mul(&v("s")).add(&c(3));
    let a2 = a.mul(&f);
    let b2 = b.mul(&f);
    assert!(!coprime_by_evaluation(&a2, &b2, "K"));
    assert_eq!(a2.gcd(&b2), f.normalized());
}

#[test]
fn substitution_and_evaluation() {
    let p = v("x").pow(2).add(&v("y"));
    let q = p.substitute("x", &v("y").add(&c(1)));
    assert_eq!(q, v("y").pow(2).add(&v("y").scale(&rat(3))).add(&c(1)));
    let mut env = BTreeMap::new();
    env.insert("y".to_string(), rat(2));
    assert_eq!(q.eval(&env), Some(rat(11)));
}
