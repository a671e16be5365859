//! Two-port matrices in the five canonical forms, their conversions and the elementary sections
//! (layer 2; report appendix B, figures 26-28).
//!
//! A two-port relates the effort and flow at its two ports (voltage and current, torque and
//! angular velocity, force and velocity). The conventions used throughout cauer:
//!
//! ```text
//!          I1 -->                    I2 -->            ABCD (transmission), I2 LEAVING port 2:
//!        +-------+----------------+-------+              [V1]   [A  B] [V2]
//!   V1   |       |   two-port     |       |   V2         [I1] = [C  D] [I2]
//!        +-------+----------------+-------+
//!
//!          I1 -->                 <-- I2'              Z, Y, H, G: both currents ENTERING,
//!                                                     I2' = -I2:
//!   Z: [V1 V2]^T = Z [I1 I2']^T       Y: [I1 I2']^T = Y [V1 V2]^T
//!   H: [V1 I2']^T = H [I1 V2]^T       G: [I1 V2]^T  = G [V1 I2']^T
//! ```
//!
//! With the determinant $\Delta = AD - BC$:
//!
//! $$
//! Z = \frac{1}{C}\begin{bmatrix} A & \Delta \\\\ 1 & D \end{bmatrix},\quad
//! Y = \frac{1}{B}\begin{bmatrix} D & -\Delta \\\\ -1 & A \end{bmatrix},\quad
//! H = \frac{1}{D}\begin{bmatrix} B & \Delta \\\\ -1 & C \end{bmatrix},\quad
//! G = \frac{1}{A}\begin{bmatrix} C & -\Delta \\\\ 1 & B \end{bmatrix}.
//! $$
//!
//! The report's figure 28 prints `-Δ` and `-D` in Z (and other sign changes) because it keeps
//! the port-2 flow leaving the port in every form; cauer uses the usual textbook (Huelsman)
//! convention above, in which Z and Y of a reciprocal network are symmetric.
//!
//! Elementary sections (ABCD): series impedance `Z`: `[[1, Z], [0, 1]]`; shunt admittance `Y`:
//! `[[1, 0], [Y, 1]]`; ideal transformer `n:1` (`V1 = n V2`, `I1 = I2/n`): `[[n, 0], [0, 1/n]]`;
//! gyrator `r` (`V1 = r I2`, `I1 = V2/r`): `[[0, r], [1/r, 0]]`. A cascade is the product of the
//! ABCD matrices in order from port 1 to port 2.
//!
//! Everything here is exact over [`Rational`](crate::number::Rational) coefficients.
//!
//! # References
//! - L. P. Huelsman, *Circuits, Matrices and Linear Vector Spaces*, McGraw-Hill, 1963.
//! - Report, appendix B, figures 27-28; eq. 41-42 (the flagship chain).

pub mod chain;
pub mod forms;

use crate::number::Scalar;
use crate::poly::RationalFunction;
use num_complex::Complex64;
use std::fmt;

/// The canonical two-port forms: the one form type of the crate.
///
/// Z, Y, H and G take both port flows entering their ports; ABCD takes the port-2 flow leaving
/// (module docs). The bond-graph matrices ([`crate::bondgraph::convert`]), the `.bg` language's
/// `derive tmatrix ... form F`, synthesis targets and every command of the CLI use this type and
/// this convention. It serializes as its lowercase name and parses from it:
///
/// ```
/// use cauer::twoport::Form;
///
/// let form: Form = "z".parse().unwrap();
/// assert_eq!(form, Form::Z);
/// assert_eq!(serde_json::to_string(&Form::Abcd).unwrap(), "\"abcd\"");
/// assert!("q".parse::<Form>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Form {
    /// Transmission (chain) matrix: `(V1, I1)` from `(V2, I2)`, `I2` leaving.
    Abcd,
    /// Impedance matrix: efforts from entering flows.
    Z,
    /// Admittance matrix: entering flows from efforts.
    Y,
    /// Hybrid matrix: `(V1, I2')` from `(I1, V2)`.
    H,
    /// Inverse hybrid matrix: `(I1, V2)` from `(V1, I2')`.
    G,
}

impl Form {
    /// All forms, in the order the CLI lists them.
    pub const ALL: [Form; 5] = [Form::Abcd, Form::Z, Form::Y, Form::H, Form::G];

    /// The lowercase name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Form::Abcd => "abcd",
            Form::Z => "z",
            Form::Y => "y",
            Form::H => "h",
            Form::G => "g",
        }
    }

    /// What the matrix is called: `transmission matrix`, `impedance matrix`, ...
    pub fn title(self) -> &'static str {
        match self {
            Form::Abcd => "transmission matrix",
            Form::Z => "impedance matrix",
            Form::Y => "admittance matrix",
            Form::H => "hybrid matrix",
            Form::G => "inverse hybrid matrix",
        }
    }

    /// The port variables the matrix relates, with the convention on the port-2 flow, in effort
    /// and flow (`e`, `f`) words.
    pub fn relation(self) -> &'static str {
        match self {
            Form::Abcd => "(e1, f1) = M (e2, f2), f2 leaving port 2",
            Form::Z => "(e1, e2) = Z (f1, f2), both flows entering",
            Form::Y => "(f1, f2) = Y (e1, e2), both flows entering",
            Form::H => "(e1, f2) = H (f1, e2), both flows entering",
            Form::G => "(f1, e2) = G (e1, f2), both flows entering",
        }
    }

    /// The names of the four entries, row by row (`A B C D`, `z11 z12 z21 z22`, ...).
    pub fn entry_names(self) -> [[&'static str; 2]; 2] {
        match self {
            Form::Abcd => [["A", "B"], ["C", "D"]],
            Form::Z => [["z11", "z12"], ["z21", "z22"]],
            Form::Y => [["y11", "y12"], ["y21", "y22"]],
            Form::H => [["h11", "h12"], ["h21", "h22"]],
            Form::G => [["g11", "g12"], ["g21", "g22"]],
        }
    }

    /// The form and the row and column (0-based) of an entry name (`z11`, `A`, `h21`).
    pub fn entry(name: &str) -> Option<(Form, usize, usize)> {
        Form::ALL.iter().find_map(|&f| {
            let names = f.entry_names();
            (0..2)
                .flat_map(|i| (0..2).map(move |j| (i, j)))
                .find(|&(i, j)| names[i][j] == name)
                .map(|(i, j)| (f, i, j))
        })
    }

    /// Every entry name of every form, in the order of [`Form::ALL`].
    pub fn all_entry_names() -> Vec<&'static str> {
        Form::ALL
            .iter()
            .flat_map(|f| f.entry_names().into_iter().flatten())
            .collect()
    }

    /// The ABCD entry whose vanishing makes this form not exist.
    fn pivot_name(self) -> &'static str {
        match self {
            Form::Abcd => "the transfer entry (z21, y21, h21 or g21)",
            Form::Z => "C",
            Form::Y => "B",
            Form::H => "D",
            Form::G => "A",
        }
    }
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.name())
    }
}

impl std::str::FromStr for Form {
    type Err = TwoPortError;

    /// Parses the lowercase name (`abcd`, `z`, `y`, `h`, `g`); upper case is accepted too.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Form::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(text))
            .ok_or_else(|| TwoPortError::UnknownForm {
                name: text.to_string(),
            })
    }
}

/// Errors of two-port algebra.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TwoPortError {
    /// The requested form does not exist for this network (for example a series element has no
    /// Z matrix because its `C` entry is zero).
    FormDoesNotExist {
        form: Form,
        zero_entry: &'static str,
    },
    /// A section parameter is zero where it divides (a transformer ratio or gyrator modulus).
    ZeroParameter { section: &'static str },
    /// A form name that is not one of `abcd`, `z`, `y`, `h`, `g`.
    UnknownForm { name: String },
}

impl fmt::Display for TwoPortError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TwoPortError::FormDoesNotExist { form, zero_entry } => write!(
                f,
                "the {} matrix does not exist: {zero_entry} is identically zero",
                form.name().to_uppercase()
            ),
            TwoPortError::ZeroParameter { section } => {
                write!(f, "the {section} parameter must be non-zero")
            }
            TwoPortError::UnknownForm { name } => write!(
                f,
                "unknown two-port form `{name}`: the forms are abcd, z, y, h, g"
            ),
        }
    }
}

impl std::error::Error for TwoPortError {}

/// A two-port: a 2x2 matrix of rational functions in one canonical form.
#[derive(Clone, Debug, PartialEq)]
pub struct TwoPort<T: Scalar> {
    form: Form,
    m: [[RationalFunction<T>; 2]; 2],
}

/// A 2x2 complex matrix: a two-port evaluated at one frequency.
pub type Matrix2c = [[Complex64; 2]; 2];

impl<T: Scalar> TwoPort<T> {
    /// A two-port from its four entries `[[m11, m12], [m21, m22]]` in `form`.
    pub fn new(form: Form, m: [[RationalFunction<T>; 2]; 2]) -> Self {
        TwoPort { form, m }
    }

    /// The identity (a pair of wires) in ABCD form.
    pub fn identity() -> Self {
        Self::abcd(
            RationalFunction::one(),
            RationalFunction::zero(),
            RationalFunction::zero(),
            RationalFunction::one(),
        )
    }

    /// An ABCD matrix.
    pub fn abcd(
        a: RationalFunction<T>,
        b: RationalFunction<T>,
        c: RationalFunction<T>,
        d: RationalFunction<T>,
    ) -> Self {
        Self::new(Form::Abcd, [[a, b], [c, d]])
    }

    /// A series impedance `Z`.
    pub fn series(z: RationalFunction<T>) -> Self {
        Self::abcd(
            RationalFunction::one(),
            z,
            RationalFunction::zero(),
            RationalFunction::one(),
        )
    }

    /// A shunt admittance `Y`.
    pub fn shunt(y: RationalFunction<T>) -> Self {
        Self::abcd(
            RationalFunction::one(),
            RationalFunction::zero(),
            y,
            RationalFunction::one(),
        )
    }

    /// An ideal transformer `n:1`.
    pub fn transformer(n: T) -> Result<Self, TwoPortError> {
        if n.is_zero() {
            return Err(TwoPortError::ZeroParameter {
                section: "transformer",
            });
        }
        Ok(Self::abcd(
            RationalFunction::constant(n.clone()),
            RationalFunction::zero(),
            RationalFunction::zero(),
            RationalFunction::constant(T::one() / n),
        ))
    }

    /// A gyrator of modulus `r`.
    pub fn gyrator(r: T) -> Result<Self, TwoPortError> {
        if r.is_zero() {
            return Err(TwoPortError::ZeroParameter { section: "gyrator" });
        }
        Ok(Self::abcd(
            RationalFunction::zero(),
            RationalFunction::constant(r.clone()),
            RationalFunction::constant(T::one() / r),
            RationalFunction::zero(),
        ))
    }

    /// The form this matrix is in.
    pub fn form(&self) -> Form {
        self.form
    }

    /// The entry in row `i`, column `j` (0-based).
    pub fn entry(&self, i: usize, j: usize) -> &RationalFunction<T> {
        &self.m[i][j]
    }

    /// The four entries.
    pub fn entries(&self) -> &[[RationalFunction<T>; 2]; 2] {
        &self.m
    }

    /// The determinant `m11 m22 - m12 m21`.
    pub fn determinant(&self) -> RationalFunction<T> {
        &(&self.m[0][0] * &self.m[1][1]) - &(&self.m[0][1] * &self.m[1][0])
    }

    /// The ABCD matrix of the same network.
    pub fn to_abcd(&self) -> Result<Self, TwoPortError> {
        let [[a, _], [c, d]] = &self.m;
        let det = self.determinant();
        let missing = || TwoPortError::FormDoesNotExist {
            form: Form::Abcd,
            zero_entry: Form::Abcd.pivot_name(),
        };
        let div = |x: &RationalFunction<T>, p: &RationalFunction<T>| {
            x.checked_div(p).map_err(|_| missing())
        };
        let one = RationalFunction::one();
        let m = match self.form {
            Form::Abcd => return Ok(self.clone()),
            // Z: A = z11/z21, B = det/z21, C = 1/z21, D = z22/z21.
            Form::Z => [[div(a, c)?, div(&det, c)?], [div(&one, c)?, div(d, c)?]],
            // Y: A = -y22/y21, B = -1/y21, C = -det/y21, D = -y11/y21.
            Form::Y => [[-div(d, c)?, -div(&one, c)?], [-div(&det, c)?, -div(a, c)?]],
            // H: A = -det/h21, B = -h11/h21, C = -h22/h21, D = -1/h21.
            Form::H => [[-div(&det, c)?, -div(a, c)?], [-div(d, c)?, -div(&one, c)?]],
            // G: A = 1/g21, B = g22/g21, C = g11/g21, D = det/g21.
            Form::G => [[div(&one, c)?, div(d, c)?], [div(a, c)?, div(&det, c)?]],
        };
        Ok(Self::new(Form::Abcd, m))
    }

    /// The same network in another canonical form.
    pub fn to_form(&self, form: Form) -> Result<Self, TwoPortError> {
        let t = self.to_abcd()?;
        if form == Form::Abcd {
            return Ok(t);
        }
        let [[a, b], [c, d]] = &t.m;
        let det = t.determinant();
        let pivot = match form {
            Form::Z => c,
            Form::Y => b,
            Form::H => d,
            Form::G => a,
            Form::Abcd => unreachable!("handled above"),
        };
        if pivot.is_zero() {
            return Err(TwoPortError::FormDoesNotExist {
                form,
                zero_entry: form.pivot_name(),
            });
        }
        let q = |x: &RationalFunction<T>| x / pivot;
        let one = RationalFunction::one();
        let m = match form {
            Form::Z => [[q(a), q(&det)], [q(&one), q(d)]],
            Form::Y => [[q(d), -q(&det)], [-q(&one), q(a)]],
            Form::H => [[q(b), q(&det)], [-q(&one), q(c)]],
            Form::G => [[q(c), -q(&det)], [q(&one), q(b)]],
            Form::Abcd => unreachable!("handled above"),
        };
        Ok(Self::new(form, m))
    }

    /// The cascade `self` then `next` (port 2 of `self` to port 1 of `next`), in ABCD form.
    ///
    /// An L section, a series `2s` then a shunt `1/(3s)`: its Z matrix (both currents entering)
    /// is symmetric because the network is reciprocal, and a lone series element has no Z matrix:
    ///
    /// ```
    /// use cauer::number::rat;
    /// use cauer::poly::{Poly, RationalFunction};
    /// use cauer::twoport::{Form, TwoPort, TwoPortError};
    ///
    /// let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
    /// let f = |n: &[i64], d: &[i64]| RationalFunction::new(p(n), p(d)).unwrap();
    /// let series = TwoPort::series(f(&[2, 0], &[1]));
    /// let l = series.cascade(&TwoPort::shunt(f(&[1], &[3, 0]))).unwrap();
    /// assert_eq!(l.determinant(), RationalFunction::one());
    /// let z = l.to_form(Form::Z).unwrap();
    /// assert_eq!(z.entry(0, 0), &f(&[5, 0], &[1])); // z11 = 2s + 3s
    /// assert_eq!(z.entry(0, 1), &f(&[3, 0], &[1])); // z12 = 3s
    /// assert_eq!(z.entry(0, 1), z.entry(1, 0));
    /// // Back to ABCD gives the cascade again.
    /// assert_eq!(z.to_abcd().unwrap(), l);
    /// assert!(matches!(
    ///     series.to_form(Form::Z),
    ///     Err(TwoPortError::FormDoesNotExist { form: Form::Z, zero_entry: "C" })
    /// ));
    /// ```
    pub fn cascade(&self, next: &Self) -> Result<Self, TwoPortError> {
        let a = self.to_abcd()?;
        let b = next.to_abcd()?;
        let mul = |i: usize, j: usize| &(&a.m[i][0] * &b.m[0][j]) + &(&a.m[i][1] * &b.m[1][j]);
        Ok(Self::new(
            Form::Abcd,
            [[mul(0, 0), mul(0, 1)], [mul(1, 0), mul(1, 1)]],
        ))
    }

    /// The cascade of a sequence of two-ports, port 1 first.
    pub fn chain<'a>(sections: impl IntoIterator<Item = &'a Self>) -> Result<Self, TwoPortError> {
        let mut acc = Self::identity();
        for s in sections {
            acc = acc.cascade(s)?;
        }
        Ok(acc)
    }

    /// Whether the network is reciprocal (`AD - BC = 1`, equivalently `z12 = z21`).
    pub fn is_reciprocal(&self) -> Result<bool, TwoPortError> {
        let t = self.to_abcd()?;
        let d = &t.determinant() - &RationalFunction::one();
        Ok(d.is_zero() || (!T::EXACT && d.num().norm_inf() < 1e-9 * t.scale()))
    }

    /// Whether the network is symmetric (reciprocal and `A = D`): the ports can be swapped.
    pub fn is_symmetric(&self) -> Result<bool, TwoPortError> {
        let t = self.to_abcd()?;
        let diff = &t.m[0][0] - &t.m[1][1];
        let same = diff.is_zero() || (!T::EXACT && diff.num().norm_inf() < 1e-9 * t.scale());
        Ok(same && self.is_reciprocal()?)
    }

    fn scale(&self) -> f64 {
        self.m
            .iter()
            .flatten()
            .map(|e| e.num().norm_inf().max(e.den().norm_inf()))
            .fold(1.0, f64::max)
    }

    /// The matrix evaluated at `s = j w`.
    pub fn eval_jw(&self, w: f64) -> Matrix2c {
        let e = |i: usize, j: usize| self.m[i][j].eval_jw(w);
        [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)]]
    }

    /// The same two-port with `f64` coefficients.
    pub fn map_f64(&self) -> TwoPort<f64> {
        let e = |i: usize, j: usize| self.m[i][j].map_f64();
        TwoPort::new(self.form, [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)]])
    }
}

impl<T: Scalar> fmt::Display for TwoPort<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names = self.form.entry_names();
        for (name_row, row) in names.iter().zip(self.m.iter()) {
            for (name, entry) in name_row.iter().zip(row.iter()) {
                writeln!(f, "{name} = {entry}")?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{parse_decimal, rat, Rational};
    use crate::poly::Poly;
    use proptest::prelude::*;

    type Rf = RationalFunction<Rational>;

    fn rf(n: &[i64], d: &[i64]) -> Rf {
        let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
        RationalFunction::new(p(n), p(d)).unwrap()
    }

    fn dec(s: &str) -> Rf {
        RationalFunction::constant(parse_decimal(s).unwrap())
    }

    #[test]
    fn series_element_has_no_z_matrix() {
        let t = TwoPort::series(rf(&[2, 0], &[1]));
        let err = t.to_form(Form::Z).unwrap_err();
        assert_eq!(
            err,
            TwoPortError::FormDoesNotExist {
                form: Form::Z,
                zero_entry: "C"
            }
        );
        assert!(t.to_form(Form::Y).is_ok());
        assert!(TwoPort::<Rational>::transformer(rat(0)).is_err());
    }

    #[test]
    fn l_section_matches_hand_computation() {
        // series 2s then shunt 1/(3s): z11 = 2s + 3s, z22 = 3s, z12 = z21 = 3s.
        let t = TwoPort::series(rf(&[2, 0], &[1]))
            .cascade(&TwoPort::shunt(rf(&[1], &[3, 0])))
            .unwrap();
        let z = t.to_form(Form::Z).unwrap();
        assert_eq!(z.entry(0, 0), &rf(&[5, 0], &[1]));
        assert_eq!(z.entry(0, 1), &rf(&[3, 0], &[1]));
        assert_eq!(z.entry(1, 0), &rf(&[3, 0], &[1]));
        assert_eq!(z.entry(1, 1), &rf(&[3, 0], &[1]));
        assert!(t.is_reciprocal().unwrap());
        assert!(!t.is_symmetric().unwrap());
    }

    #[test]
    fn gyrator_and_transformer_conventions() {
        let g = TwoPort::gyrator(rat(5)).unwrap();
        // A gyrator terminated by Z shows r^2/Z at port 1: Zin = (A Z + B)/(C Z + D).
        let load = rf(&[1, 0], &[1]);
        let [[a, b], [c, d]] = g.entries();
        let zin = &(&(a * &load) + b) / &(&(c * &load) + d);
        assert_eq!(zin, rf(&[25], &[1, 0]));
        let n = TwoPort::transformer(rat(2)).unwrap();
        let [[a, b], [c, d]] = n.entries();
        let zin = &(&(a * &load) + b) / &(&(c * &load) + d);
        assert_eq!(zin, rf(&[4, 0], &[1]));
        assert!(!g.is_reciprocal().unwrap());
    }

    /// Report eq. 41-42: with the shaft section removed (K -> inf), the chain
    /// shunt(Ya) series(B1 + Jm s) series(B2 + Js s + kh/s) equals
    /// [[1, Zp], [Ya, Ya Zp + 1]] with Zp = (Js + Jm) s + B1 + B2 + kh/s. The hydrodynamic term is
    /// taken with the restoring sign (+kh/s; the report's -Ko/s has Ko = -kh, see docs/errata.md).
    #[test]
    fn report_eq_41_42_chain_without_shaft() {
        let (js, jm) = (dec("20000"), dec("3200"));
        let (b1, b2) = (dec("2e5"), dec("26000"));
        let kh = dec("88245.05");
        let s = Rf::s();
        let ya = rf(&[1, 2], &[3, 4, 5]);
        let m1 = &b1 + &(&jm * &s);
        let m2 = &(&b2 + &(&js * &s)) + &(&kh / &s);
        let chain = TwoPort::chain(&[
            TwoPort::shunt(ya.clone()),
            TwoPort::series(m1),
            TwoPort::series(m2),
        ])
        .unwrap();
        let zp = &(&(&(&js + &jm) * &s) + &(&b1 + &b2)) + &(&kh / &s);
        let expect = TwoPort::abcd(Rf::one(), zp.clone(), ya.clone(), &(&ya * &zp) + &Rf::one());
        assert_eq!(chain, expect);
    }

    fn arb_rf() -> impl Strategy<Value = Rf> {
        let poly = proptest::collection::vec(-6i64..6, 1..3);
        (poly.clone(), poly).prop_filter_map("zero", |(n, d)| {
            let p = |c: &[i64]| Poly::from_descending(c.iter().map(|&x| rat(x)).collect());
            RationalFunction::new(p(&n), p(&d))
                .ok()
                .filter(|f| !f.is_zero())
        })
    }

    fn arb_section() -> impl Strategy<Value = TwoPort<Rational>> {
        prop_oneof![
            arb_rf().prop_map(TwoPort::series),
            arb_rf().prop_map(TwoPort::shunt),
            (1i64..5).prop_map(|n| TwoPort::transformer(rat(n)).unwrap()),
            (1i64..5).prop_map(|r| TwoPort::gyrator(rat(r)).unwrap()),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        #[test]
        fn conversions_round_trip(sections in proptest::collection::vec(arb_section(), 1..4)) {
            let t = TwoPort::chain(&sections).unwrap();
            for from in Form::ALL {
                let Ok(x) = t.to_form(from) else { continue };
                for to in Form::ALL {
                    let Ok(y) = x.to_form(to) else { continue };
                    prop_assert_eq!(y.to_abcd().unwrap(), t.clone());
                }
            }
        }

        #[test]
        fn cascade_is_the_matrix_product(a in arb_section(), b in arb_section(), w in 0.1f64..10.0) {
            let c = a.cascade(&b).unwrap();
            let (ma, mb, mc) = (a.eval_jw(w), b.eval_jw(w), c.eval_jw(w));
            for i in 0..2 {
                for j in 0..2 {
                    let p = ma[i][0] * mb[0][j] + ma[i][1] * mb[1][j];
                    prop_assert!((p - mc[i][j]).norm() <= 1e-9 * (1.0 + p.norm()));
                }
            }
        }
    }
}
