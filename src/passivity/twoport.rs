//! The exact positive-real test of a 2x2 impedance matrix (appendix E.3).
//!
//! `Z(s)` (entries `Z_ij = n_ij / d_ij`, the impedance form of [`crate::twoport`]: both port flows
//! entering) is positive real iff
//! 1. every entry is real rational (true by construction);
//! 2. no entry has a pole in the open right half plane;
//! 3. the poles on the `jw` axis (origin and infinity included) are simple;
//! 4. at each axis pole the residue matrix `K` is Hermitian positive semidefinite;
//! 5. the Hermitian part `H(w) = (Z(jw) + Z(jw)^*) / 2` is positive semidefinite for all `w`.
//!
//! Condition 5 for a 2x2 Hermitian matrix is `H_11 >= 0`, `H_22 >= 0` and `det H >= 0`. With the
//! common denominator `D` (the lcm of the `d_ij`), `N_ij = Z_ij D` and
//! `N_ij(jw) conj D(jw) = P_ij(x) + j w Q_ij(x)`, `x = w^2`:
//! `|D|^2 H_11 = P_11`, `|D|^2 H_22 = P_22` and
//! `4 |D|^4 det H = 4 P_11 P_22 - (P_12 + P_21)^2 - x (Q_12 - Q_21)^2`,
//! three polynomials in `x` shown nonnegative on `x > 0` exactly as in the one-port test.
//!
//! Condition 4 at `s = 0` and `s = inf` uses the exact real residues (`K` real symmetric PSD). At a
//! pole `+-j w0` (`x0 = w0^2` a simple positive root of the axis gcd `g` of `D`, `D = Q C`) each
//! residue is a positive multiple of `sigma (x0 B_ij(x0) - j w0 A_ij(x0))` with
//! `sigma = -sign g'(x0)`, `A_ij = N_e C_e + x N_o C_o`, `B_ij = N_o C_e - N_e C_o` (see
//! [`super::oneport`]). Hermitian: `A_11 = A_22 = 0`, `B_12 = B_21`, `A_12 = -A_21` at `x0`;
//! semidefinite: `sigma B_11 >= 0`, `sigma B_22 >= 0`, `x0 (B_11 B_22 - B_12^2) - A_12^2 >= 0`,
//! all decided exactly at the algebraic number `x0`.
//!
//! # References
//! - M. E. Van Valkenburg, *Introduction to Modern Network Synthesis*, Wiley 1960, ch. 9.
//! - B. D. O. Anderson and S. Vongpanitlerd, *Network Analysis and Synthesis*, Prentice-Hall
//!   1973, sec. 2.7 (positive real matrices).
//! - The report, appendix E.3.

use super::oneport::{
    add, analyze_denominator, axis_parts, frequency_point, neg, negative_point, normalize_fraction,
    real_part_certificate, shift_x, AxisPoint, FailureReason, PassivityError, RealPartCertificate,
};
use crate::number::Rational;
use crate::poly::realroot;
use crate::poly::RationalFunction;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// Which quantity of the Hermitian part is negative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HermitianQuantity {
    /// `Re Z_11(jw)`.
    FirstDiagonal,
    /// `Re Z_22(jw)`.
    SecondDiagonal,
    /// `det H(w)`.
    Determinant,
}

/// Why a two-port impedance matrix is not positive real.
#[derive(Debug, Clone, PartialEq)]
pub enum TwoPortFailure {
    /// An entry has a forbidden pole (right half plane, multiple on the axis, or at infinity).
    Entry {
        /// The row (1 or 2).
        row: usize,
        /// The column (1 or 2).
        col: usize,
        /// The one-port reason.
        reason: FailureReason,
    },
    /// The residue matrix at an axis pole is not Hermitian.
    ResidueNotHermitian {
        /// The pole.
        point: AxisPoint,
    },
    /// The residue matrix at an axis pole is Hermitian but not positive semidefinite.
    ResidueNotSemidefinite {
        /// The pole.
        point: AxisPoint,
    },
    /// The Hermitian part is not semidefinite at the rational frequency `omega`.
    HermitianPartNegative {
        /// Which quantity is negative.
        quantity: HermitianQuantity,
        /// The frequency (rad/s).
        omega: Rational,
        /// Its exact value there (`Re Z_ii(j omega)` or `det H(omega)`).
        value: Rational,
    },
}

impl std::fmt::Display for TwoPortFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TwoPortFailure::Entry { row, col, reason } => write!(f, "z{row}{col}: {reason}"),
            TwoPortFailure::ResidueNotHermitian { point } => {
                write!(f, "the residue matrix at {point} is not hermitian")
            }
            TwoPortFailure::ResidueNotSemidefinite { point } => {
                write!(
                    f,
                    "the residue matrix at {point} is not positive semidefinite"
                )
            }
            TwoPortFailure::HermitianPartNegative {
                quantity,
                omega,
                value,
            } => write!(
                f,
                "{} = {} < 0 at w = {} rad/s",
                match quantity {
                    HermitianQuantity::FirstDiagonal => "re z11(jw)",
                    HermitianQuantity::SecondDiagonal => "re z22(jw)",
                    HermitianQuantity::Determinant => "det h(w)",
                },
                crate::number::abbreviate_f64_or_exact(value),
                crate::number::abbreviate(omega)
            ),
        }
    }
}

/// The residue matrix at one axis pole.
#[derive(Debug, Clone, PartialEq)]
pub struct ResidueMatrix {
    /// The pole.
    pub point: AxisPoint,
    /// The exact residue coefficients (`k` of `k/s` or `k s`) at the origin or infinity.
    pub exact: Option<[[Rational; 2]; 2]>,
    /// Whether it is Hermitian positive semidefinite.
    pub semidefinite: bool,
}

/// The verdict for a two-port impedance matrix with its certificate.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoPortPassivityReport {
    /// Whether the matrix is positive real.
    pub positive_real: bool,
    /// Every reason found.
    pub reasons: Vec<TwoPortFailure>,
    /// The common denominator `D` of the entries, integer, ascending.
    pub common_denominator: Vec<BigInt>,
    /// The certificates of `P_11 >= 0` and `P_22 >= 0`.
    pub diagonal: [RealPartCertificate; 2],
    /// The certificate of `4 P_11 P_22 - (P_12 + P_21)^2 - x (Q_12 - Q_21)^2 >= 0`.
    pub determinant: RealPartCertificate,
    /// The residue matrices at the axis poles.
    pub residue_matrices: Vec<ResidueMatrix>,
}

/// The least common multiple of two integer polynomials with positive leading coefficients, in
/// `Z[s]`: the lcm of the primitive parts times the lcm of the contents, so that both `a` and `b`
/// divide it exactly (an entry's denominator need not be primitive: `500 (809 s + 500)` comes from
/// the decimal values of a ladder, and the lcm of primitive parts alone is not divisible by it).
fn lcm(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let ca = realroot::content(a);
    let cb = realroot::content(b);
    let c = num_integer::Integer::lcm(&ca, &cb);
    let pa = realroot::primitive_part(a);
    let pb = realroot::primitive_part(b);
    let g = realroot::gcd(&pa, &pb);
    let q = realroot::exact_division(&pa, &g).expect("the gcd of primitive parts divides them");
    realroot::multiply(&q, &pb)
        .into_iter()
        .map(|x| x * &c)
        .collect()
}

/// Decides exactly whether the 2x2 impedance matrix `z` (rows of entries) is positive real.
pub fn is_positive_real_matrix(
    z: &[[RationalFunction<Rational>; 2]; 2],
) -> Result<TwoPortPassivityReport, PassivityError> {
    let mut reasons = Vec::new();
    // Each entry as coprime integer polynomials.
    let mut parts: Vec<(Vec<BigInt>, Vec<BigInt>)> = Vec::new();
    for (i, row) in z.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            let (n, d, _) = normalize_fraction(e.num().ascending(), e.den().ascending())?;
            let an = analyze_denominator(&d);
            let deg_n = realroot::degree(&n);
            let deg_d = realroot::degree(&d).unwrap_or(0);
            let (row, col) = (i + 1, j + 1);
            if deg_n.is_some_and(|dn| dn > deg_d + 1) {
                reasons.push(TwoPortFailure::Entry {
                    row,
                    col,
                    reason: FailureReason::DegreeDifference {
                        numerator_degree: deg_n.unwrap_or(0),
                        denominator_degree: deg_d,
                    },
                });
            }
            if an.origin_multiplicity > 1 {
                reasons.push(TwoPortFailure::Entry {
                    row,
                    col,
                    reason: FailureReason::MultipleAxisPole {
                        point: AxisPoint::Origin,
                        multiplicity: an.origin_multiplicity,
                    },
                });
            }
            for r in an.axis_roots.iter().filter(|r| r.multiplicity > 1) {
                reasons.push(TwoPortFailure::Entry {
                    row,
                    col,
                    reason: FailureReason::MultipleAxisPole {
                        point: frequency_point(r),
                        multiplicity: r.multiplicity,
                    },
                });
            }
            if an.right_half_plane_count > 0 {
                reasons.push(TwoPortFailure::Entry {
                    row,
                    col,
                    reason: FailureReason::RightHalfPlanePole {
                        count: an.right_half_plane_count,
                        witness: an.right_half_plane_witness.clone().unwrap_or(
                            super::PoleWitness::Estimate {
                                re: f64::NAN,
                                im: f64::NAN,
                            },
                        ),
                    },
                });
            }
            parts.push((n, d));
        }
    }
    let poles_ok = reasons.is_empty();
    // The common denominator and the numerators over it.
    let mut dcommon = vec![BigInt::from(1)];
    for (_, d) in &parts {
        dcommon = lcm(&dcommon, d);
    }
    let nums: Vec<Vec<BigInt>> = parts
        .iter()
        .map(|(n, d)| {
            // Every denominator divides the content-aware lcm (Gauss's lemma).
            let cofactor =
                realroot::exact_division(&dcommon, d).expect("each denominator divides the lcm");
            realroot::multiply(n, &cofactor)
        })
        .collect();

    // Residue matrices (only meaningful when every axis pole is simple).
    let mut residue_matrices = Vec::new();
    if poles_ok {
        // Infinity: k = lim Z / s.
        let deg_d = realroot::degree(&dcommon).unwrap_or(0);
        let k_inf: Vec<Rational> = nums
            .iter()
            .map(|n| {
                if realroot::degree(n) == Some(deg_d + 1) {
                    Rational::new(n[deg_d + 1].clone(), dcommon[deg_d].clone())
                } else {
                    Rational::zero()
                }
            })
            .collect();
        if k_inf.iter().any(|k| !k.is_zero()) {
            residue_matrices.push(exact_residue_matrix(AxisPoint::Infinity, &k_inf));
        }
        if dcommon.first().is_some_and(|c| c.is_zero()) {
            let k0: Vec<Rational> = nums
                .iter()
                .map(|n| Rational::new(n.first().cloned().unwrap_or_default(), dcommon[1].clone()))
                .collect();
            residue_matrices.push(exact_residue_matrix(AxisPoint::Origin, &k0));
        }
        for m in &residue_matrices {
            if let Some(k) = &m.exact {
                if k[0][1] != k[1][0] {
                    reasons.push(TwoPortFailure::ResidueNotHermitian {
                        point: m.point.clone(),
                    });
                } else if !m.semidefinite {
                    reasons.push(TwoPortFailure::ResidueNotSemidefinite {
                        point: m.point.clone(),
                    });
                }
            }
        }
        let an = analyze_denominator(&dcommon);
        if !an.axis_roots.is_empty() {
            let (dre, dro) = axis_parts(&an.cofactor);
            let ab: Vec<(Vec<BigInt>, Vec<BigInt>)> = nums
                .iter()
                .map(|n| {
                    let (ne, no) = axis_parts(n);
                    let a = add(
                        &realroot::multiply(&ne, &dre),
                        &shift_x(&realroot::multiply(&no, &dro)),
                    );
                    let b = add(
                        &realroot::multiply(&no, &dre),
                        &neg(&realroot::multiply(&ne, &dro)),
                    );
                    (a, b)
                })
                .collect();
            let g_der = realroot::derivative(&an.axis_gcd);
            for root in &an.axis_roots {
                let at = |p: &[BigInt]| realroot::sign_at_root(p, &root.factor, &root.location);
                let sigma = -at(&g_der);
                let (a11, b11) = &ab[0];
                let (a12, b12) = &ab[1];
                let (a21, b21) = &ab[2];
                let (a22, b22) = &ab[3];
                let hermitian = at(a11) == 0
                    && at(a22) == 0
                    && at(&add(b12, &neg(b21))) == 0
                    && at(&add(a12, a21)) == 0;
                let point = frequency_point(root);
                if !hermitian {
                    reasons.push(TwoPortFailure::ResidueNotHermitian {
                        point: point.clone(),
                    });
                    residue_matrices.push(ResidueMatrix {
                        point,
                        exact: None,
                        semidefinite: false,
                    });
                    continue;
                }
                // x (B11 B22 - B12^2) - A12^2.
                let det = add(
                    &shift_x(&add(
                        &realroot::multiply(b11, b22),
                        &neg(&realroot::multiply(b12, b12)),
                    )),
                    &neg(&realroot::multiply(a12, a12)),
                );
                let psd = sigma * at(b11) >= 0 && sigma * at(b22) >= 0 && at(&det) >= 0;
                if !psd {
                    reasons.push(TwoPortFailure::ResidueNotSemidefinite {
                        point: point.clone(),
                    });
                }
                residue_matrices.push(ResidueMatrix {
                    point,
                    exact: None,
                    semidefinite: psd,
                });
            }
        }
    }

    // The Hermitian part on the axis.
    let (de, do_) = axis_parts(&dcommon);
    let pq: Vec<(Vec<BigInt>, Vec<BigInt>)> = nums
        .iter()
        .map(|n| {
            let (ne, no) = axis_parts(n);
            let p = add(
                &realroot::multiply(&ne, &de),
                &shift_x(&realroot::multiply(&no, &do_)),
            );
            let q = add(
                &realroot::multiply(&no, &de),
                &neg(&realroot::multiply(&ne, &do_)),
            );
            (p, q)
        })
        .collect();
    let four = BigInt::from(4);
    let p11p22: Vec<BigInt> = realroot::multiply(&pq[0].0, &pq[3].0)
        .into_iter()
        .map(|c| c * &four)
        .collect();
    let psum = add(&pq[1].0, &pq[2].0);
    let qdiff = add(&pq[1].1, &neg(&pq[2].1));
    let delta = add(
        &add(&p11p22, &neg(&realroot::multiply(&psum, &psum))),
        &neg(&shift_x(&realroot::multiply(&qdiff, &qdiff))),
    );
    let magnitude = |omega: &Rational| -> Rational {
        let x = omega * omega;
        let e = realroot::eval_rational(&de, &x);
        let o = realroot::eval_rational(&do_, &x);
        &e * &e + &x * &o * &o
    };
    let mut certify = |p: &[BigInt], quantity: HermitianQuantity| -> RealPartCertificate {
        let cert = real_part_certificate(p);
        if !cert.identically_zero {
            if let Some((omega, value)) = negative_point(p, &cert) {
                let m = magnitude(&omega);
                let value = match quantity {
                    HermitianQuantity::Determinant => {
                        value / (Rational::from_integer(4.into()) * &m * &m)
                    }
                    _ => value / m,
                };
                reasons.push(TwoPortFailure::HermitianPartNegative {
                    quantity,
                    omega,
                    value,
                });
            }
        }
        cert
    };
    let c11 = certify(&pq[0].0, HermitianQuantity::FirstDiagonal);
    let c22 = certify(&pq[3].0, HermitianQuantity::SecondDiagonal);
    let cdet = certify(&delta, HermitianQuantity::Determinant);
    debug_assert!(reasons.iter().all(|r| !matches!(r, TwoPortFailure::HermitianPartNegative { value, .. } if !value.is_negative())));
    Ok(TwoPortPassivityReport {
        positive_real: reasons.is_empty(),
        reasons,
        common_denominator: dcommon,
        diagonal: [c11, c22],
        determinant: cdet,
        residue_matrices,
    })
}

fn exact_residue_matrix(point: AxisPoint, k: &[Rational]) -> ResidueMatrix {
    let m = [[k[0].clone(), k[1].clone()], [k[2].clone(), k[3].clone()]];
    let semidefinite = m[0][1] == m[1][0]
        && !m[0][0].is_negative()
        && !m[1][1].is_negative()
        && !(&m[0][0] * &m[1][1] - &m[0][1] * &m[0][1]).is_negative();
    ResidueMatrix {
        point,
        exact: Some(m),
        semidefinite,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;
    use crate::poly::Poly;

    fn f(num: &[i64], den: &[i64]) -> RationalFunction<Rational> {
        RationalFunction::new(
            Poly::from_ascending(num.iter().map(|&c| rat(c)).collect()),
            Poly::from_ascending(den.iter().map(|&c| rat(c)).collect()),
        )
        .unwrap()
    }

    #[test]
    fn resistive_t_network_is_positive_real() {
        // A T of resistors 1, 1 and shunt 2: Z = [[3, 2], [2, 3]].
        let z = [
            [f(&[3], &[1]), f(&[2], &[1])],
            [f(&[2], &[1]), f(&[3], &[1])],
        ];
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(r.positive_real, "{:?}", r.reasons);
        // Z = [[1, 2], [2, 1]] has det H = 1 - 4 < 0.
        let z = [
            [f(&[1], &[1]), f(&[2], &[1])],
            [f(&[2], &[1]), f(&[1], &[1])],
        ];
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(r.reasons.iter().any(|e| matches!(
            e,
            TwoPortFailure::HermitianPartNegative {
                quantity: HermitianQuantity::Determinant,
                ..
            }
        )));
    }

    #[test]
    fn series_inductor_and_shunt_capacitor() {
        // Series L = 1 then shunt C = 1 to port 2: Z = [[s + 1/s, 1/s], [1/s, 1/s]], lossless.
        let z = [
            [f(&[1, 0, 1], &[0, 1]), f(&[1], &[0, 1])],
            [f(&[1], &[0, 1]), f(&[1], &[0, 1])],
        ];
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(r.positive_real, "{:?}", r.reasons);
        assert_eq!(r.residue_matrices.len(), 2);
        assert!(r.residue_matrices.iter().all(|m| m.semidefinite));
        // Make the transfer residue too large: z12 = z21 = 2/s, K0 = [[1, 2], [2, 1]].
        let z = [
            [f(&[1, 0, 1], &[0, 1]), f(&[2], &[0, 1])],
            [f(&[2], &[0, 1]), f(&[1], &[0, 1])],
        ];
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(r
            .reasons
            .iter()
            .any(|e| matches!(e, TwoPortFailure::ResidueNotSemidefinite { .. })));
    }

    #[test]
    fn lc_tank_residue_matrix() {
        // Z = s/(s^2 + 1) [[1, 1], [1, 1]] is PR; with [[1, 2], [2, 1]] it is not.
        let t = f(&[0, 1], &[1, 0, 1]);
        let t2 = f(&[0, 2], &[1, 0, 1]);
        let r = is_positive_real_matrix(&[[t.clone(), t.clone()], [t.clone(), t.clone()]]).unwrap();
        assert!(r.positive_real, "{:?}", r.reasons);
        let r = is_positive_real_matrix(&[[t.clone(), t2.clone()], [t2, t]]).unwrap();
        assert!(r
            .reasons
            .iter()
            .any(|e| matches!(e, TwoPortFailure::ResidueNotSemidefinite { .. })));
        // An entry with a right-half-plane pole.
        let bad = f(&[1], &[-1, 1]);
        let one = f(&[1], &[1]);
        let r = is_positive_real_matrix(&[[one.clone(), bad], [one.clone(), one]]).unwrap();
        assert!(r
            .reasons
            .iter()
            .any(|e| matches!(e, TwoPortFailure::Entry { row: 1, col: 2, .. })));
    }

    /// The z-matrix of a ladder of decimal element values `series(L1 s)`, `shunt(C s)`,
    /// `shunt(1/R)` (and optionally a second series inductor), built by the exact cascade.
    fn ladder_z(
        l1: &Rational,
        c: &Rational,
        r: &Rational,
        l2: Option<&Rational>,
    ) -> [[RationalFunction<Rational>; 2]; 2] {
        use crate::twoport::{Form, TwoPort};
        let s = RationalFunction::s();
        let mut sections = vec![
            TwoPort::series(RationalFunction::constant(l1.clone()) * s.clone()),
            TwoPort::shunt(RationalFunction::constant(c.clone()) * s.clone()),
            TwoPort::shunt(RationalFunction::constant(
                Rational::from_integer(1.into()) / r,
            )),
        ];
        if let Some(l2) = l2 {
            sections.push(TwoPort::series(RationalFunction::constant(l2.clone()) * s));
        }
        let chain = TwoPort::chain(sections.iter()).unwrap();
        chain.to_form(Form::Z).unwrap().entries().clone()
    }

    #[test]
    fn decimal_ladder_of_the_issue_is_positive_real() {
        // `cauer twoport "series(0.618*s)" "shunt(1.618*s)" "shunt(1)" --form z`: the entries have
        // denominators with a content (`404500 s + 250000`), which the lcm must keep.
        let d = |x: &str| crate::number::parse_decimal(x).unwrap();
        let z = ladder_z(&d("0.618"), &d("1.618"), &d("1"), None);
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(r.positive_real, "{:?}", r.reasons);
        let deg = realroot::degree(&r.common_denominator).unwrap();
        assert_eq!(deg, 1);
        // The same ladder with a negative resistor is not positive real.
        let z = ladder_z(&d("0.618"), &d("1.618"), &d("-1"), None);
        let r = is_positive_real_matrix(&z).unwrap();
        assert!(!r.positive_real);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
        /// Ladders with decimal element values (three decimals, like a filter table) are positive
        /// real, exactly, and the test never panics.
        #[test]
        fn decimal_ladders_are_positive_real(
            l1 in 1i64..100_000,
            c in 1i64..100_000,
            r in 1i64..100_000,
            l2 in proptest::option::of(1i64..100_000),
            scale in 0u32..4,
        ) {
            let q = |n: i64| crate::number::ratio(n, 10i64.pow(scale + 1));
            let l2 = l2.map(q);
            let z = ladder_z(&q(l1), &q(c), &q(r), l2.as_ref());
            let rep = is_positive_real_matrix(&z).unwrap();
            proptest::prop_assert!(rep.positive_real, "{:?}", rep.reasons);
        }
    }
}
