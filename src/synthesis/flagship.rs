//! The report's flagship: the retrofit actuator impedance of the submarine control surface
//! (appendix C.1-C.3), reconstructed as docs/errata.md prescribes.
//!
//! - Plant with a rigid shaft (eq. 41 with `K -> inf`, eq. 42): `Z_p(s) = J_t s + B + k_h / s`,
//!   `J_t = J_s + J_m`, `B = B_1 + B_2`, with the **restoring** sign `+k_h/s` (the report's
//!   `-K_o/s` has `K_o = -k_h`; with a destabilizing sign `Z_a` could not be positive real).
//! - Hydrodynamic stiffness (eq. 30-33 as corrected by docs/errata.md): eq. 30 is Hoerner's *inverse*
//!   lift-curve slope `c_h = 1/(1.8 pi) + A_s/(pi h_s^2)` per radian, `C_s = 1/c_h`, and
//!   `k_h = rho A_s C_s l_p u^2` (N m/rad), computed by `plant::control_surface` in `f64` and
//!   taken exactly as the rational that `f64` is, `k_h = 88245.05...` for the notes' parameters.
//!   This module takes `k_h` as a parameter ([`FlagshipParameters::notes_with_stiffness`]).
//! - Chain (eq. 41): `shunt(Y_a) series(B_1 + J_m s) series(B_2 + J_s s + k_h/s)`, ports
//!   `[T_1, w_1]` (hull side) and `[T_d, w_cs]` (surface side).
//! - Desired response (eq. 40 and 43): `H_22 = w_cs / T_d = BR / Z_p`, natural response `1/Z_p`.
//! - The solution is `Y_a = BR / (Z_p (1 - BR))`, so `Z_a = 1 / Y_a = Z_p (1/BR - 1)`: 4th order
//!   over 4th order, denominator exactly `((s + 3/5)(s + 5/6))^2`; the factor `s` of
//!   `(1/BR - 1)` cancels the `1/s` of `Z_p` exactly (in floating point it would leave a spurious
//!   pole-zero pair).
//!
//! Eq. 44 prints `Z_a` with three significant digits; [`eq44_literal`] takes those numbers at face
//! value (as exact decimals). Compared normalized (`b_4` scaled out), the reconstruction matches
//! them to their rounding (errata E1).
//!
//! # References
//! - The report, eq. 30-33, 39-45; docs/errata.md ("The flagship, reconstructed").
//! - S. F. Hoerner, *Fluid-Dynamic Lift*, 1985 (lift-curve slope of low aspect-ratio surfaces).

use super::solve::{solve, Section, Solution, SynthesisError, Target, UnknownKind};
use super::spec::BandReject;
use crate::number::{parse_decimal, Rational};
use crate::poly::{Poly, RationalFunction};
use crate::twoport::TwoPort;

type Rf = RationalFunction<Rational>;

/// The flagship's physical parameters (SI units; rotational).
#[derive(Debug, Clone, PartialEq)]
pub struct FlagshipParameters {
    /// Control-surface inertia `J_s` (kg m^2).
    pub js: Rational,
    /// Motor inertia `J_m` (kg m^2).
    pub jm: Rational,
    /// Damping `B_1` (N m s/rad; the report prints N/s, errata E9).
    pub b1: Rational,
    /// Damping `B_2` (N m s/rad).
    pub b2: Rational,
    /// Hydrodynamic restoring stiffness `k_h` (N m/rad), positive.
    pub kh: Rational,
    /// The band-reject specification.
    pub band: BandReject,
}

fn dec(text: &str) -> Rational {
    parse_decimal(text).expect("a valid literal")
}

impl FlagshipParameters {
    /// The parameters of docs/errata.md, `J_s = 20000`, `J_m = 3200`, `B_1 = 200000`, `B_2 = 26000`
    /// and the report's band reject, with the hydrodynamic stiffness `k_h` given. The plant layer
    /// computes it from the surfaces (`rho = 1010`, `A_s = 3`, `h_s = 2.5`, `l_p = 0.15`,
    /// `u = 8`: `plant::ControlSurface::flagship()`) and builds these parameters with
    /// `plant::flagship_parameters()`; synthesis knows nothing of hydrodynamics.
    pub fn notes_with_stiffness(kh: Rational) -> Self {
        FlagshipParameters {
            js: dec("20000"),
            jm: dec("3200"),
            b1: dec("200000"),
            b2: dec("26000"),
            kh,
            band: BandReject::report(),
        }
    }

    /// `Z_p(s) = (J_s + J_m) s + B_1 + B_2 + k_h / s`.
    pub fn plant_impedance(&self) -> Rf {
        let jt = &self.js + &self.jm;
        let b = &self.b1 + &self.b2;
        let p = Poly::from_ascending(vec![self.kh.clone(), b, jt]);
        RationalFunction::new(p, Poly::s()).expect("nonzero")
    }

    /// The chain of eq. 41 with a rigid shaft and the unknown shunt admittance `Y_a` first.
    pub fn chain(&self) -> Vec<Section> {
        let s = Rf::s();
        let motor = &Rf::constant(self.b1.clone()) + &(&Rf::constant(self.jm.clone()) * &s);
        let surface = &(&Rf::constant(self.b2.clone()) + &(&Rf::constant(self.js.clone()) * &s))
            + &Rf::constant(self.kh.clone())
                .checked_div(&s)
                .expect("s is nonzero");
        vec![
            Section::Unknown(UnknownKind::ShuntAdmittance),
            Section::Known(TwoPort::series(motor)),
            Section::Known(TwoPort::series(surface)),
        ]
    }
}

/// The synthesized flagship.
#[derive(Debug, Clone, PartialEq)]
pub struct FlagshipSynthesis {
    /// The plant impedance `Z_p`.
    pub plant: Rf,
    /// The band reject `BR`.
    pub band_reject: Rf,
    /// The desired `H_22 = BR / Z_p`.
    pub desired: Rf,
    /// The solver's answer (the admittance `Y_a`).
    pub solution: Solution,
    /// The actuator impedance `Z_a = 1 / Y_a`.
    pub actuator: Rf,
}

/// Errors of the flagship synthesis.
#[derive(Debug, Clone, PartialEq)]
pub enum FlagshipError {
    /// The band-reject parameters are invalid.
    Spec(super::spec::SpecError),
    /// The solver failed.
    Solve(SynthesisError),
    /// The solved admittance is zero, so there is no impedance.
    ZeroAdmittance,
}

impl std::fmt::Display for FlagshipError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlagshipError::Spec(_) => write!(f, "the band-reject specification is invalid"),
            FlagshipError::Solve(_) => write!(f, "the flagship chain cannot be solved for Y_a"),
            FlagshipError::ZeroAdmittance => write!(f, "the solved admittance is zero"),
        }
    }
}

/// The specification or solver error is the `source()`.
impl std::error::Error for FlagshipError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            FlagshipError::Spec(e) => Some(e),
            FlagshipError::Solve(e) => Some(e),
            FlagshipError::ZeroAdmittance => None,
        }
    }
}

/// Solves the flagship chain for `Y_a` and returns `Z_a = 1 / Y_a`, exactly.
pub fn synthesize_actuator(p: &FlagshipParameters) -> Result<FlagshipSynthesis, FlagshipError> {
    let plant = p.plant_impedance();
    let band_reject = p.band.function().map_err(FlagshipError::Spec)?;
    let desired = band_reject
        .checked_div(&plant)
        .expect("the plant impedance is nonzero");
    let solution = solve(&p.chain(), Target::port2_flow_per_effort(), &desired)
        .map_err(FlagshipError::Solve)?;
    let actuator = solution
        .impedance
        .clone()
        .ok_or(FlagshipError::ZeroAdmittance)?;
    Ok(FlagshipSynthesis {
        plant,
        band_reject,
        desired,
        solution,
        actuator,
    })
}

/// Eq. 44 taken literally: `Z_a = (a_4 s^4 + ... + a_0) / (b_4 s^4 + ... + b_0)` with the printed
/// three-digit coefficients as exact decimals.
pub fn eq44_literal() -> Rf {
    let values = crate::published::reference("eq44")
        .expect("eq. 44 is in the table")
        .values;
    let (num, den) = values.split_at(5);
    RationalFunction::new(
        Poly::from_descending(num.iter().map(|v| v.exact()).collect()),
        Poly::from_descending(den.iter().map(|v| v.exact()).collect()),
    )
    .expect("nonzero denominator")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{ratio, rational_to_f64};

    #[test]
    fn actuator_is_zp_times_inverse_br_minus_one_exactly() {
        let p = crate::plant::flagship_parameters();
        let r = synthesize_actuator(&p).unwrap();
        let one = Rf::one();
        let expect = &r.plant * &(&r.band_reject.inv().unwrap() - &one);
        assert_eq!(r.actuator, expect);
        // 4th over 4th, denominator ((s + 3/5)(s + 5/6))^2 exactly.
        assert_eq!(r.actuator.num().degree(), Some(4));
        let lin = |a: Rational| Poly::from_ascending(vec![a, Rational::from_integer(1.into())]);
        let d = (&lin(ratio(3, 5)) * &lin(ratio(5, 6))).pow(2);
        assert_eq!(r.actuator.den(), &d);
        // The closed loop reproduces the desired response: 1/(Zp + Za) = BR/Zp.
        let closed = (&r.plant + &r.actuator).inv().unwrap();
        assert_eq!(closed, r.desired);
    }

    /// Eq. 44 to its printed rounding: every coefficient normalized by b4 agrees within 0.6 %
    /// (three printed digits: up to 0.19 % for a4 and 0.32 % for b4, so up to about 0.5 % for the
    /// ratios; the relative rounding of b0 = 3.87e12 is 0.13 %).
    #[test]
    fn matches_report_eq_44() {
        let za = synthesize_actuator(&crate::plant::flagship_parameters())
            .unwrap()
            .actuator;
        let lit = eq44_literal();
        let ours_n = za.num().descending();
        let ours_d = za.den().descending();
        let lit_n = lit.num().descending();
        let lit_d = lit.den().descending();
        for (a, b) in ours_n.iter().zip(&lit_n).chain(ours_d.iter().zip(&lit_d)) {
            let (a, b) = (rational_to_f64(a), rational_to_f64(b));
            assert!((a / b - 1.0).abs() < 6e-3, "{a} vs {b}");
        }
    }

    #[test]
    fn actuator_and_eq_44_literal_are_positive_real() {
        let za = synthesize_actuator(&crate::plant::flagship_parameters())
            .unwrap()
            .actuator;
        let cert = crate::passivity::is_positive_real(&za);
        assert!(cert.positive_real, "{:?}", cert.reasons);
        // Re Za(jw) > 0 for all w: P has no positive root and a positive leading coefficient.
        assert!(cert.real_part.positive_roots.is_empty());
        assert_eq!(cert.real_part.sign_at_infinity, 1);
        assert!(cert.denominator_routh.is_strictly_hurwitz());
        assert!(cert.screen_passed());
        let lit = crate::passivity::is_positive_real(&eq44_literal());
        assert!(lit.positive_real, "{:?}", lit.reasons);
    }

    /// Eq. 45's parameters: b11 = 1.70e5, k12 = 9.16e7, b12 = 1.10e8 (passive) and k41 = -8.98e7,
    /// b41 = -1.50e8 (active), all to their printed rounding (within 0.5 %); the quadratic terms of
    /// eq. 45 are the double-pole terms r/(s - p)^2 (errata E5), classified active.
    #[test]
    fn eq_45_passive_and_active_parameters() {
        use crate::synthesis::pfe::{split_passive, PfeTerm, TermVerdict};
        let za = synthesize_actuator(&crate::plant::flagship_parameters())
            .unwrap()
            .actuator;
        let split = split_passive(&za).unwrap();
        assert!(split.expansion.exact);
        assert_eq!(split.terms.len(), 5);
        let close = |x: &Rational, want: f64| (rational_to_f64(x) / want - 1.0).abs() < 5e-3;
        let mut seen = 0;
        for t in &split.terms {
            match (&t.term, &t.verdict) {
                (_, TermVerdict::Damper { b }) => {
                    assert!(close(b, 1.70e5));
                    seen += 1;
                }
                (_, TermVerdict::SpringDamperSeries { k, b }) => {
                    assert!(close(k, 9.16e7) && close(b, 1.10e8), "{k} {b}");
                    seen += 1;
                }
                (
                    PfeTerm::RealPole {
                        pole,
                        order: 1,
                        residue,
                    },
                    TermVerdict::Active { .. },
                ) => {
                    assert_eq!(pole, &ratio(-3, 5));
                    let b41 = residue / (-pole.clone());
                    assert!(close(residue, -8.98e7) && close(&b41, -1.50e8));
                    seen += 1;
                }
                (PfeTerm::RealPole { order: 2, .. }, TermVerdict::Active { .. }) => seen += 1,
                other => panic!("unexpected term {other:?}"),
            }
        }
        assert_eq!(seen, 5);
        assert_eq!(&split.passive + &split.active, za);
    }
}
