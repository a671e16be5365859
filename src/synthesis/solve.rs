//! Solving a two-port chain for its one unknown element, exactly.
//!
//! The chain is a cascade of ABCD sections `T = L U(X) R` (port 1 first) where `U(X)` is the
//! unknown section: a series impedance `[[1, X], [0, 1]] = I + X E_12` or a shunt admittance
//! `[[1, 0], [X, 1]] = I + X E_21`. So `T(X) = M_0 + X M_1` with `M_0 = L R` and
//! `M_1 = L E R` (`(M_1)_ij = L_i1 R_2j` for a series unknown, `L_i2 R_1j` for a shunt one, 1-based):
//! **every entry of the chain matrix is affine in `X`**, and the determinant
//! `det T = det L det R` does not depend on `X` at all. Every entry of every canonical form is then
//! a quotient of two affine functions (`Z = [[A, det], [1, D]] / C`, `Y = [[D, -det], [-1, A]] / B`,
//! `H = [[B, det], [-1, C]] / D`, `G = [[C, -det], [1, B]] / A`, in the conventions of
//! [`crate::twoport`]), `(alpha + beta X) / (gamma + delta X)`. Setting it equal to the desired
//! function `T_d` gives the linear equation
//! `X (beta - T_d delta) = T_d gamma - alpha`,
//! solved over the field of rational functions: `X = (T_d gamma - alpha) / (beta - T_d delta)`,
//! in lowest terms (common factors cancel exactly; in floating point they would leave spurious
//! pole-zero pairs, as docs/errata.md observes for the flagship). If `beta - T_d delta = 0` there is no
//! solution unless also `T_d gamma = alpha`, in which case every `X` works (not unique). A solution
//! that makes the form's pivot `gamma + delta X` vanish is rejected (the form would not exist).
//!
//! The report's flagship (eq. 41-43): `[T_1, w_1] = shunt(Y_a) series(B_1 + J_m s)
//! series(B_2 + J_s s + k_h/s) [T_d, w_cs]` with the shaft taken rigid, and the desired
//! `H_22 = w_cs / T_d` (port-1 flow held at zero) equal to `BR / Z_p`. See
//! [`super::flagship`].
//!
//! # References
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill 1963 (two-port
//!   forms).
//! - The report, appendix C.2, eq. 41-44.

use crate::number::Rational;
use crate::poly::RationalFunction;
use crate::twoport::{Form, TwoPort, TwoPortError};

/// The kind of the unknown section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnknownKind {
    /// A series impedance `X`: ABCD `[[1, X], [0, 1]]`.
    SeriesImpedance,
    /// A shunt admittance `X`: ABCD `[[1, 0], [X, 1]]`.
    ShuntAdmittance,
}

/// A section of the chain.
#[derive(Debug, Clone, PartialEq)]
pub enum Section {
    /// A known two-port (any form).
    Known(TwoPort<Rational>),
    /// The unknown element.
    Unknown(UnknownKind),
}

/// The entry of a canonical form that the desired function prescribes (1-based row and column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Target {
    /// The form.
    pub form: Form,
    /// The row, 1 or 2.
    pub row: usize,
    /// The column, 1 or 2.
    pub col: usize,
}

impl Target {
    /// An entry of a form.
    pub fn entry(form: Form, row: usize, col: usize) -> Self {
        Target { form, row, col }
    }

    /// The flow entering port 2 per effort at port 2 with the port-1 flow held at zero: `H_22`.
    /// This is the report's `flow(w_cs) / effort(T_d)` of eq. 43 for the flagship chain.
    pub fn port2_flow_per_effort() -> Self {
        Target::entry(Form::H, 2, 2)
    }

    /// The effort at port 1 per flow entering port 1 with port 2 open (no flow): `Z_11`.
    pub fn input_impedance() -> Self {
        Target::entry(Form::Z, 1, 1)
    }
}

/// The solved unknown.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The kind of the unknown.
    pub kind: UnknownKind,
    /// The unknown (an impedance for a series section, an admittance for a shunt one).
    pub unknown: RationalFunction<Rational>,
    /// The unknown as an impedance (`1 / X` for a shunt admittance), if it is nonzero.
    pub impedance: Option<RationalFunction<Rational>>,
    /// `beta - T_d delta`, the coefficient of `X` in the equation.
    pub coefficient: RationalFunction<Rational>,
    /// `T_d gamma - alpha`, the right-hand side.
    pub right_hand_side: RationalFunction<Rational>,
    /// The chain with the unknown substituted, in ABCD form.
    pub chain: TwoPort<Rational>,
}

/// Errors of the solver.
#[derive(Debug, Clone, PartialEq)]
pub enum SynthesisError {
    /// The chain has no unknown section.
    NoUnknown,
    /// The chain has more than one unknown section.
    SeveralUnknowns {
        /// How many.
        count: usize,
    },
    /// Row or column outside 1..=2.
    BadEntry {
        /// The row asked for.
        row: usize,
        /// The column asked for.
        col: usize,
    },
    /// The target entry does not depend on the unknown and differs from the desired function.
    NoSolution,
    /// The target entry equals the desired function for every value of the unknown.
    NotUnique,
    /// The solution makes the form's pivot vanish, so the form does not exist there.
    FormDoesNotExist {
        /// The form.
        form: Form,
    },
    /// A known section could not be converted to ABCD form.
    TwoPort(TwoPortError),
}

impl std::fmt::Display for SynthesisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SynthesisError::NoUnknown => write!(f, "the chain has no unknown section"),
            SynthesisError::SeveralUnknowns { count } => {
                write!(f, "the chain has {count} unknown sections; exactly one is supported")
            }
            SynthesisError::BadEntry { row, col } => {
                write!(f, "entry ({row}, {col}) does not exist in a 2x2 matrix")
            }
            SynthesisError::NoSolution => write!(
                f,
                "no solution: the target entry does not depend on the unknown and differs from the desired function"
            ),
            SynthesisError::NotUnique => write!(
                f,
                "the solution is not unique: the target entry equals the desired function for every value of the unknown"
            ),
            SynthesisError::FormDoesNotExist { form } => write!(
                f,
                "the solution makes the {} matrix undefined (its pivot vanishes)",
                form.name().to_uppercase()
            ),
            SynthesisError::TwoPort(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SynthesisError {}

impl From<TwoPortError> for SynthesisError {
    fn from(e: TwoPortError) -> Self {
        SynthesisError::TwoPort(e)
    }
}

type Rf = RationalFunction<Rational>;
type Mat = [[Rf; 2]; 2];

fn mat_of(t: &TwoPort<Rational>) -> Mat {
    t.entries().clone()
}

/// The affine pair (constant, coefficient of X) of an ABCD entry.
type Affine = (Rf, Rf);

/// `(numerator, pivot)` of the target entry as affine functions of `X`.
fn target_affine(m0: &Mat, m1: &Mat, det: &Rf, target: Target) -> (Affine, Affine) {
    let e = |i: usize, j: usize| -> Affine { (m0[i][j].clone(), m1[i][j].clone()) };
    let constant = |c: Rf| -> Affine { (c, Rf::zero()) };
    let negate = |a: Affine| -> Affine { (-a.0, -a.1) };
    let (a, b, c, d) = (e(0, 0), e(0, 1), e(1, 0), e(1, 1));
    let one = constant(Rf::one());
    let det = constant(det.clone());
    let (r, k) = (target.row - 1, target.col - 1);
    match target.form {
        Form::Abcd => (e(r, k), one),
        Form::Z => {
            let m = [[a, det], [one, d]];
            (m[r][k].clone(), c)
        }
        Form::Y => {
            let m = [[d, negate(det)], [negate(one), a]];
            (m[r][k].clone(), b)
        }
        Form::H => {
            let m = [[b, det], [negate(one), c]];
            (m[r][k].clone(), d)
        }
        Form::G => {
            let m = [[c, negate(det)], [one, b]];
            (m[r][k].clone(), a)
        }
    }
}

fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let m = |i: usize, j: usize| &(&a[i][0] * &b[0][j]) + &(&a[i][1] * &b[1][j]);
    [[m(0, 0), m(0, 1)], [m(1, 0), m(1, 1)]]
}

/// The unknown's position and kind, and the target entry as `(alpha + beta X)/(gamma + delta X)`:
/// the chain is `T(X) = M_0 + X M_1` (module docs).
#[allow(clippy::type_complexity)]
fn affine_target(
    sections: &[Section],
    target: Target,
) -> Result<(usize, UnknownKind, (Affine, Affine)), SynthesisError> {
    let unknowns: Vec<(usize, UnknownKind)> = sections
        .iter()
        .enumerate()
        .filter_map(|(i, s)| match s {
            Section::Unknown(k) => Some((i, *k)),
            Section::Known(_) => None,
        })
        .collect();
    let (position, kind) = match unknowns.len() {
        0 => return Err(SynthesisError::NoUnknown),
        1 => unknowns[0],
        n => return Err(SynthesisError::SeveralUnknowns { count: n }),
    };
    let known = |range: &[Section]| -> Result<Mat, SynthesisError> {
        let mut acc = mat_of(&TwoPort::identity());
        for s in range {
            if let Section::Known(t) = s {
                acc = mat_mul(&acc, &mat_of(&t.to_abcd()?));
            }
        }
        Ok(acc)
    };
    let l = known(&sections[..position])?;
    let r = known(&sections[position + 1..])?;
    let m0 = mat_mul(&l, &r);
    let m1: Mat = {
        let f = |i: usize, j: usize| match kind {
            UnknownKind::SeriesImpedance => &l[i][0] * &r[1][j],
            UnknownKind::ShuntAdmittance => &l[i][1] * &r[0][j],
        };
        [[f(0, 0), f(0, 1)], [f(1, 0), f(1, 1)]]
    };
    let det = &(&m0[0][0] * &m0[1][1]) - &(&m0[0][1] * &m0[1][0]);
    Ok((position, kind, target_affine(&m0, &m1, &det, target)))
}

/// Solves the chain for its unknown so that the target entry equals `desired`, exactly.
pub fn solve(
    sections: &[Section],
    target: Target,
    desired: &Rf,
) -> Result<Solution, SynthesisError> {
    if !(1..=2).contains(&target.row) || !(1..=2).contains(&target.col) {
        return Err(SynthesisError::BadEntry {
            row: target.row,
            col: target.col,
        });
    }
    let (position, kind, ((alpha, beta), (gamma, delta))) = affine_target(sections, target)?;
    // X (beta - T delta) = T gamma - alpha.
    let coefficient = &beta - &(desired * &delta);
    let rhs = &(desired * &gamma) - &alpha;
    if coefficient.is_zero() {
        return Err(if rhs.is_zero() {
            SynthesisError::NotUnique
        } else {
            SynthesisError::NoSolution
        });
    }
    let x = rhs
        .checked_div(&coefficient)
        .expect("the coefficient is nonzero");
    let pivot = &gamma + &(&delta * &x);
    if pivot.is_zero() {
        return Err(SynthesisError::FormDoesNotExist { form: target.form });
    }
    let unknown_section = match kind {
        UnknownKind::SeriesImpedance => TwoPort::series(x.clone()),
        UnknownKind::ShuntAdmittance => TwoPort::shunt(x.clone()),
    };
    let mut all: Vec<TwoPort<Rational>> = Vec::new();
    for (i, s) in sections.iter().enumerate() {
        match s {
            Section::Known(t) => all.push(t.clone()),
            Section::Unknown(_) if i == position => all.push(unknown_section.clone()),
            Section::Unknown(_) => {}
        }
    }
    let chain = TwoPort::chain(&all)?;
    let impedance = match kind {
        UnknownKind::SeriesImpedance => Some(x.clone()),
        UnknownKind::ShuntAdmittance => x.inv().ok(),
    };
    Ok(Solution {
        kind,
        unknown: x,
        impedance,
        coefficient,
        right_hand_side: rhs,
        chain,
    })
}

/// The target entry of the chain with the unknown element's **impedance** set to `impedance`
/// (`None` means zero impedance: a short in a series position, an ideal source of effort
/// across a shunt position). This is the "natural" response the desired function of the
/// report's eq. 40 is built from: for a shunt admittance `X = 1/Z` the entry
/// `(alpha + beta X)/(gamma + delta X)` tends to `beta/delta` as `Z -> 0`.
pub fn response(
    sections: &[Section],
    target: Target,
    impedance: Option<&Rf>,
) -> Result<Rf, SynthesisError> {
    let (_, kind, ((alpha, beta), (gamma, delta))) = affine_target(sections, target)?;
    let (num, den) = match (kind, impedance) {
        (UnknownKind::SeriesImpedance, None) => (alpha, gamma),
        (UnknownKind::SeriesImpedance, Some(z)) => (&alpha + &(&beta * z), &gamma + &(&delta * z)),
        (UnknownKind::ShuntAdmittance, None) => (beta, delta),
        // X = 1/Z: multiply numerator and pivot by Z.
        (UnknownKind::ShuntAdmittance, Some(z)) => (&(&alpha * z) + &beta, &(&gamma * z) + &delta),
    };
    num.checked_div(&den)
        .map_err(|_| SynthesisError::FormDoesNotExist { form: target.form })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;
    use crate::poly::Poly;

    fn f(num: &[i64], den: &[i64]) -> Rf {
        RationalFunction::new(
            Poly::from_ascending(num.iter().map(|&c| rat(c)).collect()),
            Poly::from_ascending(den.iter().map(|&c| rat(c)).collect()),
        )
        .unwrap()
    }

    #[test]
    fn recovers_a_series_element_from_the_input_impedance() {
        // series(X) then shunt(1/(s+1)): Z11 = X + (s + 1). Ask for Z11 = s^2 + s + 2.
        let sections = vec![
            Section::Unknown(UnknownKind::SeriesImpedance),
            Section::Known(TwoPort::shunt(f(&[1], &[1, 1]))),
        ];
        let desired = f(&[2, 1, 1], &[1]);
        let sol = solve(&sections, Target::input_impedance(), &desired).unwrap();
        assert_eq!(sol.unknown, f(&[1, 0, 1], &[1]));
        let z = sol.chain.to_form(Form::Z).unwrap();
        assert_eq!(z.entry(0, 0), &desired);
    }

    #[test]
    fn every_form_entry_round_trips() {
        // A random-ish chain with a shunt unknown in the middle; pick a known X, compute each
        // entry, and solve back for X.
        let x = f(&[1, 2], &[3, 1]);
        let left = TwoPort::series(f(&[1, 1], &[1]));
        let right = TwoPort::series(f(&[2], &[0, 1]));
        let full =
            TwoPort::chain(&[left.clone(), TwoPort::shunt(x.clone()), right.clone()]).unwrap();
        let sections = vec![
            Section::Known(left),
            Section::Unknown(UnknownKind::ShuntAdmittance),
            Section::Known(right),
        ];
        for form in Form::ALL {
            let Ok(m) = full.to_form(form) else { continue };
            for row in 1..=2 {
                for col in 1..=2 {
                    let desired = m.entry(row - 1, col - 1).clone();
                    match solve(&sections, Target::entry(form, row, col), &desired) {
                        Ok(sol) => assert_eq!(sol.unknown, x, "{form:?} {row}{col}"),
                        Err(SynthesisError::NoSolution) | Err(SynthesisError::NotUnique) => {
                            // Entries that do not involve X (e.g. the constant det of Z12).
                        }
                        Err(e) => panic!("{form:?} {row}{col}: {e}"),
                    }
                }
            }
        }
    }

    #[test]
    fn reports_no_solution_and_non_uniqueness() {
        // One series unknown alone: ABCD = [[1, X], [0, 1]]; A = 1 whatever X is.
        let sections = vec![Section::Unknown(UnknownKind::SeriesImpedance)];
        assert_eq!(
            solve(&sections, Target::entry(Form::Abcd, 1, 1), &f(&[2], &[1])),
            Err(SynthesisError::NoSolution)
        );
        assert_eq!(
            solve(&sections, Target::entry(Form::Abcd, 1, 1), &f(&[1], &[1])),
            Err(SynthesisError::NotUnique)
        );
        assert_eq!(
            solve(&[], Target::input_impedance(), &f(&[1], &[1])),
            Err(SynthesisError::NoUnknown)
        );
        assert!(matches!(
            solve(&sections, Target::entry(Form::Z, 3, 1), &f(&[1], &[1])),
            Err(SynthesisError::BadEntry { .. })
        ));
    }

    #[test]
    fn natural_response_is_the_unknown_shorted() {
        // The flagship (docs/errata.md): with Za = 0 the surface rate per disturbance torque is 1/Zp,
        // and with Za given it is 1/(Zp + Za).
        let p = crate::plant::flagship_parameters();
        let chain = p.chain();
        let zp = p.plant_impedance();
        let target = Target::port2_flow_per_effort();
        assert_eq!(response(&chain, target, None).unwrap(), zp.inv().unwrap());
        let za = f(&[3, 2], &[1]);
        assert_eq!(
            response(&chain, target, Some(&za)).unwrap(),
            (&zp + &za).inv().unwrap()
        );
    }
}
