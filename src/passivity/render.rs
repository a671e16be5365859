//! Renderings of the positive-real verdicts: the JSON document (the `Serialize` impls of
//! [`PositiveRealReport`] and [`TwoPortPassivityReport`]) and the text a person reads.
//!
//! Exact numbers are written as strings (`"-3/5"`, big integers in full), and beside each an
//! `f64` estimate, serialized at full precision (the shortest decimal that reads back to the
//! same `f64`).

use super::twoport::{TwoPortFailure, TwoPortPassivityReport};
use super::{
    AxisPoint, AxisPole, FailureReason, PoleWitness, PositiveRealReport, RealPartCertificate,
};
use crate::number::{format_f64, rational_to_f64, Rational};
use crate::poly::realroot::RootLocation;
use crate::poly::RationalFunction;
use num_bigint::BigInt;
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

type Rf = RationalFunction<Rational>;

fn ints(p: &[BigInt]) -> Vec<String> {
    p.iter().map(|c| c.to_string()).collect()
}

fn location_json(l: &RootLocation) -> Value {
    match l {
        RootLocation::Exact(r) => json!({"exact": r.to_string(), "estimate": rational_to_f64(r)}),
        RootLocation::Interval { lo, hi } => json!({
            "lo": lo.to_string(), "hi": hi.to_string(), "estimate": l.estimate()
        }),
    }
}

fn point_json(p: &AxisPoint) -> Value {
    match p {
        AxisPoint::Origin => json!({"at": "origin"}),
        AxisPoint::Infinity => json!({"at": "infinity"}),
        AxisPoint::Frequency {
            omega_squared,
            omega_estimate,
        } => {
            json!({"at": "frequency", "omega": omega_estimate, "omega_squared": location_json(omega_squared)})
        }
    }
}

fn pole_json(p: &AxisPole) -> Value {
    json!({
        "point": point_json(&p.point),
        "residue": p.residue.as_ref().map(|r| r.to_string()),
        "residue_estimate": p.residue_estimate,
        "residue_real": p.residue_is_real,
        "residue_sign": p.residue_sign,
    })
}

fn reason_kind(r: &FailureReason) -> &'static str {
    match r {
        FailureReason::DegreeDifference { .. } => "degree_difference",
        FailureReason::RightHalfPlanePole { .. } => "right_half_plane_pole",
        FailureReason::MultipleAxisPole { .. } => "multiple_axis_pole",
        FailureReason::NonRealResidue { .. } => "non_real_residue",
        FailureReason::NegativeResidue { .. } => "negative_residue",
        FailureReason::NegativeRealPart { .. } => "negative_real_part",
    }
}

fn reason_json(r: &FailureReason) -> Value {
    let mut v = json!({"kind": reason_kind(r), "message": r.to_string()});
    match r {
        FailureReason::NegativeRealPart { omega, value } => {
            v["omega"] = json!(omega.to_string());
            v["omega_estimate"] = json!(rational_to_f64(omega));
            v["value"] = json!(value.to_string());
            v["value_estimate"] = json!(rational_to_f64(value));
        }
        FailureReason::RightHalfPlanePole { count, witness } => {
            v["count"] = json!(count);
            v["witness"] = match witness {
                PoleWitness::RealPositive(l) => json!({"real": location_json(l)}),
                PoleWitness::Estimate { re, im } | PoleWitness::SymmetricPair { re, im } => {
                    json!({"estimate": [re, im]})
                }
            };
        }
        FailureReason::MultipleAxisPole {
            point,
            multiplicity,
        } => {
            v["point"] = point_json(point);
            v["multiplicity"] = json!(multiplicity);
        }
        FailureReason::NonRealResidue { pole } | FailureReason::NegativeResidue { pole } => {
            v["pole"] = pole_json(pole);
        }
        FailureReason::DegreeDifference {
            numerator_degree,
            denominator_degree,
        } => {
            v["numerator_degree"] = json!(numerator_degree);
            v["denominator_degree"] = json!(denominator_degree);
        }
    }
    v
}

fn real_part_json(c: &RealPartCertificate) -> Value {
    json!({
        "p_ascending_in_x": ints(&c.p),
        "identically_zero": c.identically_zero,
        "positive_roots": c.positive_roots.iter().map(|r| json!({
            "location": location_json(&r.location),
            "multiplicity": r.multiplicity,
        })).collect::<Vec<_>>(),
        "sign_at_infinity": c.sign_at_infinity,
        "sturm": c.sturm.as_ref().map(|(seq, count)| json!({
            "sequence": seq.iter().map(|p| ints(p)).collect::<Vec<_>>(),
            "positive_root_count": count,
        })),
    })
}

fn exactness_note(from_f64: bool) -> &'static str {
    if from_f64 {
        "f64 coefficients tested exactly as the rationals they are"
    } else {
        "exact: decimal literals read as the rationals they denote"
    }
}

/// The JSON document of a one-port verdict.
fn report_json(r: &PositiveRealReport) -> Value {
    json!({
        "positive_real": r.positive_real,
        "reasons": r.reasons.iter().map(reason_json).collect::<Vec<_>>(),
        "lossless": r.lossless,
        "arithmetic": exactness_note(r.from_f64),
        "numerator_ascending": ints(&r.numerator),
        "denominator_ascending": ints(&r.denominator),
        "cancelled_factor": r.cancelled_factor.as_ref().map(|f| ints(f)),
        "axis_poles": r.axis_poles.iter().map(pole_json).collect::<Vec<_>>(),
        "real_part": real_part_json(&r.real_part),
        "touches_zero": r.touches_zero.iter().map(point_json).collect::<Vec<_>>(),
        "denominator_routh": r.denominator_routh,
        "screen": {
            "n_plus_d_strictly_hurwitz": r.screen_passed(),
            "routh": r.screen,
        },
    })
}

fn poly_x_text(p: &[BigInt]) -> String {
    let mut terms = Vec::new();
    for (k, c) in p.iter().enumerate().rev() {
        if c == &BigInt::from(0) {
            continue;
        }
        terms.push(match k {
            0 => format!("{c}"),
            1 => format!("{c}*x"),
            _ => format!("{c}*x^{k}"),
        });
    }
    if terms.is_empty() {
        "0".to_string()
    } else {
        terms.join(" + ").replace("+ -", "- ")
    }
}

/// The text rendering of a one-port verdict.
pub fn report_text(z: &Rf, r: &PositiveRealReport) -> String {
    let mut out = String::new();
    let mut line = |s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    line(format!("Z(s) = {z}"));
    line(format!("arithmetic: {}", exactness_note(r.from_f64)));
    line(format!(
        "verdict: {}",
        if r.positive_real {
            if r.lossless {
                "positive real (lossless: Re Z(jw) = 0 for all w)"
            } else {
                "positive real"
            }
        } else {
            "NOT positive real"
        }
    ));
    for reason in &r.reasons {
        line(format!("  reason: {reason}"));
    }
    if let Some(f) = &r.cancelled_factor {
        line(format!(
            "cancelled common factor (ascending): [{}]",
            ints(f).join(", ")
        ));
    }
    line(format!(
        "Re Z(jw) = P(w^2) / |D(jw)|^2 with P(x) = {}",
        poly_x_text(&r.real_part.p)
    ));
    if r.real_part.identically_zero {
        line("  P = 0 identically: lossless".to_string());
    } else {
        if r.real_part.positive_roots.is_empty() {
            line("  P has no positive root (Descartes / VCA isolation)".to_string());
        }
        for root in &r.real_part.positive_roots {
            line(format!(
                "  positive root x in {} (w ~ {}), multiplicity {}",
                root.location,
                format_f64(root.location.estimate().sqrt(), 6),
                root.multiplicity
            ));
        }
        line(format!(
            "  sign of P at x -> inf: {}",
            if r.real_part.sign_at_infinity > 0 {
                "+"
            } else {
                "-"
            }
        ));
        if let Some((seq, count)) = &r.real_part.sturm {
            line(format!(
                "  Sturm sequence of the square-free part ({} terms): V(0+) - V(inf) = {count}",
                seq.len()
            ));
        }
    }
    for p in &r.axis_poles {
        line(format!(
            "axis pole at {}: residue coefficient {}",
            p.point,
            match &p.residue {
                Some(k) => k.to_string(),
                None if p.residue_is_real => format!("~{}", format_f64(p.residue_estimate, 6)),
                None => "not real".to_string(),
            }
        ));
    }
    for t in &r.touches_zero {
        line(format!("Re Z(jw) touches zero at {t}"));
    }
    if let Some(il) = &r.denominator_routh.interlacing {
        line(format!(
            "denominator without axis factor: strictly Hurwitz by Hermite-Biehler interlacing ({} roots of its even part and {} of its odd part in w^2 alternate)",
            il.even_part_roots.len(),
            il.odd_part_roots.len()
        ));
    } else {
        line(format!(
            "denominator without axis factor: Routh first-column signs [{}], {} right-half-plane root(s)",
            r.denominator_routh
                .rows
                .iter()
                .map(|row| match row.first_sign {
                    1 => "+",
                    -1 => "-",
                    _ => "0",
                })
                .collect::<Vec<_>>()
                .join(" "),
            r.denominator_routh.right_half_plane_roots
        ));
    }
    line(format!(
        "quick screen (E.2): N + D {} strictly Hurwitz (necessary, not sufficient)",
        if r.screen_passed() { "is" } else { "is not" }
    ));
    out
}

/// One two-port reason: its kind, its message and its typed fields (exact values as strings with
/// an `f64` estimate beside them).
fn twoport_reason_json(e: &TwoPortFailure) -> Value {
    let mut v = json!({
        "kind": match e {
            TwoPortFailure::Entry { .. } => "entry",
            TwoPortFailure::ResidueNotHermitian { .. } => "residue_not_hermitian",
            TwoPortFailure::ResidueNotSemidefinite { .. } => "residue_not_semidefinite",
            TwoPortFailure::HermitianPartNegative { .. } => "hermitian_part_negative",
        },
        "message": e.to_string(),
    });
    match e {
        TwoPortFailure::Entry { row, col, reason } => {
            v["row"] = json!(row);
            v["col"] = json!(col);
            v["reason"] = reason_json(reason);
        }
        TwoPortFailure::ResidueNotHermitian { point }
        | TwoPortFailure::ResidueNotSemidefinite { point } => {
            v["point"] = point_json(point);
        }
        TwoPortFailure::HermitianPartNegative {
            quantity,
            omega,
            value,
        } => {
            v["quantity"] = json!(match quantity {
                super::twoport::HermitianQuantity::FirstDiagonal => "re_z11",
                super::twoport::HermitianQuantity::SecondDiagonal => "re_z22",
                super::twoport::HermitianQuantity::Determinant => "det_h",
            });
            v["omega"] = json!(omega.to_string());
            v["omega_estimate"] = json!(rational_to_f64(omega));
            v["value"] = json!(value.to_string());
            v["value_estimate"] = json!(rational_to_f64(value));
        }
    }
    v
}

fn twoport_json(r: &TwoPortPassivityReport) -> Value {
    json!({
        "positive_real": r.positive_real,
        "reasons": r.reasons.iter().map(twoport_reason_json).collect::<Vec<_>>(),
        "common_denominator_ascending": ints(&r.common_denominator),
        "diagonal": [real_part_json(&r.diagonal[0]), real_part_json(&r.diagonal[1])],
        "determinant": real_part_json(&r.determinant),
        "residue_matrices": r.residue_matrices.iter().map(|m| json!({
            "point": point_json(&m.point),
            "exact": m.exact.as_ref().map(|k| k.iter().map(|row| row.iter().map(|x| x.to_string()).collect::<Vec<_>>()).collect::<Vec<_>>()),
            "semidefinite": m.semidefinite,
        })).collect::<Vec<_>>(),
    })
}

impl Serialize for PositiveRealReport {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        report_json(self).serialize(serializer)
    }
}

impl Serialize for FailureReason {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        reason_json(self).serialize(serializer)
    }
}

impl Serialize for TwoPortFailure {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        twoport_reason_json(self).serialize(serializer)
    }
}

impl Serialize for TwoPortPassivityReport {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        twoport_json(self).serialize(serializer)
    }
}

/// The text of a two-port verdict's Hermitian-part polynomials, `P(x)` in `x = w^2`.
pub fn poly_in_x_text(p: &[BigInt]) -> String {
    poly_x_text(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;
    use crate::poly::Poly;

    #[test]
    fn reasons_serialize_typed_with_exact_values() {
        // Z = (s - 1)/(s + 1): Re Z(jw) < 0 below 1 rad/s.
        let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
        let z = RationalFunction::new(p(&[1, -1]), p(&[1, 1])).unwrap();
        let report = crate::passivity::is_positive_real(&z);
        let v = serde_json::to_value(&report.reasons).unwrap();
        let r = &v[0];
        assert_eq!(r["kind"], "negative_real_part");
        assert!(r["value"].as_str().unwrap().starts_with('-'), "{r}");
        assert!(r["message"].as_str().unwrap().contains("< 0"), "{r}");
        // No Rust Debug text anywhere.
        assert!(!v.to_string().contains("Ratio"), "{v}");
        // A two-port reason carries its quantity and exact values.
        let one = RationalFunction::constant(rat(1));
        let two = RationalFunction::constant(rat(2));
        let m = [[one.clone(), two.clone()], [two, one]];
        let t = crate::passivity::is_positive_real_matrix(&m).unwrap();
        let v = serde_json::to_value(&t.reasons).unwrap();
        assert_eq!(v[0]["kind"], "hermitian_part_negative");
        assert_eq!(v[0]["quantity"], "det_h");
    }
}
