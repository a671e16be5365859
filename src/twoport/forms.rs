//! Every matrix form of a two-port, the scattering forms included, and the exact conversion of a
//! given 2x2 matrix from any form to any other (layer 2, exact over rational functions or over
//! symbolic expressions).
//!
//! # Port variables
//!
//! The port variables are `v = (e1, f1, e2, f2)`, efforts (voltages) and flows (currents), both
//! flows ENTERING their ports (the convention of Z, Y, H and G in [`super`]). Each form is a
//! relation `out = M in` between two pairs of linear combinations of `v`:
//!
//! | form | out | in |
//! |------|-----|----|
//! | `abcd` | `(e1, f1)` | `(e2, -f2)` (the flow leaving port 2) |
//! | `z` | `(e1, e2)` | `(f1, f2)` |
//! | `y` | `(f1, f2)` | `(e1, e2)` |
//! | `h` | `(e1, f2)` | `(f1, e2)` |
//! | `g` | `(f1, e2)` | `(e1, f2)` |
//! | `s` | `(b1, b2)` | `(a1, a2)` |
//! | `t` | `(b1, a1)` | `(a2, b2)` |
//!
//! # Waves
//!
//! With a real, positive reference impedance `z0i` at port `i` the waves are
//! $a_i = (e_i + z_{0i} f_i) / (2\sqrt{z_{0i}})$ and $b_i = (e_i - z_{0i} f_i) / (2\sqrt{z_{0i}})$
//! (Kurokawa's power waves; for a real `z0` they are also the pseudo-waves of Marks and Williams
//! and the travelling waves, so the three definitions of scikit-rf agree). Then
//! $S = (Z - Z_0)(Z + Z_0)^{-1}$ when both `z0` are equal, and in general
//! $S = F (Z - Z_0)(Z + Z_0)^{-1} F^{-1}$ with $Z_0 = \mathrm{diag}(z_{01}, z_{02})$,
//! $F = \mathrm{diag}(1/(2\sqrt{z_{0i}}))$. The scattering transfer matrix `T` is scikit-rf's
//! `s2t`: $(b_1, a_1)^T = T (a_2, b_2)^T$, so that a cascade is the product of the `T` matrices,
//! and from `S`:
//!
//! $$ T = \frac{1}{S_{21}} \begin{bmatrix} -\det S & S_{11} \\\\ -S_{22} & 1 \end{bmatrix}. $$
//!
//! pytc2's `Ts` (and MATLAB's `s2t`) is the other usual convention, $(a_1, b_1)^T = T_s (b_2,
//! a_2)^T$: the same four numbers with rows and columns both reversed ($T_s = J T J$,
//! $J = [[0, 1], [1, 0]]$).
//!
//! The conversion works on the *scaled* waves $a_i' = e_i + z_{0i} f_i$, $b_i' = e_i - z_{0i}
//! f_i$, whose matrices are rational; the true matrices follow by the diagonal scaling
//! $S_{ij} = S'_{ij}\sqrt{z_{0j}/z_{0i}}$ and $T_{ij} = T'_{ij}\sqrt{z_{02}/z_{01}}$. When that
//! ratio is the square of a rational (equal reference impedances, `50` and `12.5`, ...) every
//! entry is an exact rational function; otherwise an entry is an exact rational function times
//! the printed factor `sqrt(q)` ([`Entry::sqrt`]).
//!
//! # Conversion
//!
//! A matrix `M` of form `A` says that the port variables lie in the kernel of the 2x4 matrix
//! $K = O_A - M I_A$. In form `B`, with the 4x4 matrix $P = [K; I_B]$: $v = P^{-1} [0; u]$
//! and $M_B = O_B P^{-1} [0; I]$. Form `B` exists exactly when $\det P \neq 0$; that
//! determinant, a polynomial in the entries of `M`, is the condition an error names (`z21`, for
//! Z to ABCD; `z11*z22 - z12*z21` for Z to Y). Everything is exact: Gaussian elimination over
//! the field of the entries (rational functions of `s`, or symbolic expressions in `s` and named
//! element values, [`crate::symbolic::SymRational`]).
//!
//! # References
//! - K. Kurokawa, "Power waves and the scattering matrix", IEEE Trans. MTT 13(2), 1965.
//! - D. M. Pozar, *Microwave Engineering*, 4th ed., Wiley 2012, table 4.2.
//! - J. A. Dobrowolski, *Scattering Parameters in RF and Microwave Circuit Analysis and Design*,
//!   Artech House 2016, pp. 65-68 (the transfer matrix).

use super::Form;
use crate::number::Rational;
use crate::poly::RationalFunction;
use crate::symbolic::SymRational;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// Every form a two-port matrix can be given or printed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MatrixForm {
    /// Transmission (chain) matrix, the port-2 flow leaving.
    Abcd,
    /// Impedance matrix.
    Z,
    /// Admittance matrix.
    Y,
    /// Hybrid matrix.
    H,
    /// Inverse hybrid matrix.
    G,
    /// Scattering matrix (waves with a reference impedance per port).
    S,
    /// Scattering transfer matrix (scikit-rf's `s2t`).
    T,
}

impl MatrixForm {
    /// All forms, in the order the CLI lists them.
    pub const ALL: [MatrixForm; 7] = [
        MatrixForm::Abcd,
        MatrixForm::Z,
        MatrixForm::Y,
        MatrixForm::H,
        MatrixForm::G,
        MatrixForm::S,
        MatrixForm::T,
    ];

    /// The lowercase name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            MatrixForm::Abcd => "abcd",
            MatrixForm::Z => "z",
            MatrixForm::Y => "y",
            MatrixForm::H => "h",
            MatrixForm::G => "g",
            MatrixForm::S => "s",
            MatrixForm::T => "t",
        }
    }

    /// What the matrix is called.
    pub fn title(self) -> &'static str {
        match self {
            MatrixForm::S => "scattering matrix",
            MatrixForm::T => "scattering transfer matrix",
            other => other.canonical().map_or("", Form::title),
        }
    }

    /// The port variables the matrix relates.
    pub fn relation(self) -> &'static str {
        match self {
            MatrixForm::S => {
                "(b1, b2) = S (a1, a2), a = (e + z0 f)/(2 sqrt z0), b = (e - z0 f)/(2 sqrt z0)"
            }
            MatrixForm::T => "(b1, a1) = T (a2, b2) (scikit-rf's s2t)",
            other => other.canonical().map_or("", Form::relation),
        }
    }

    /// The names of the four entries, row by row.
    pub fn entry_names(self) -> [[&'static str; 2]; 2] {
        match self {
            MatrixForm::S => [["S11", "S12"], ["S21", "S22"]],
            MatrixForm::T => [["T11", "T12"], ["T21", "T22"]],
            other => other
                .canonical()
                .map_or([["", ""], ["", ""]], Form::entry_names),
        }
    }

    /// The canonical (immittance or transmission) form, `None` for the wave forms.
    pub fn canonical(self) -> Option<Form> {
        Some(match self {
            MatrixForm::Abcd => Form::Abcd,
            MatrixForm::Z => Form::Z,
            MatrixForm::Y => Form::Y,
            MatrixForm::H => Form::H,
            MatrixForm::G => Form::G,
            MatrixForm::S | MatrixForm::T => return None,
        })
    }

    /// Whether the form is defined by waves (and so needs reference impedances).
    pub fn is_wave(self) -> bool {
        matches!(self, MatrixForm::S | MatrixForm::T)
    }
}

impl From<Form> for MatrixForm {
    fn from(f: Form) -> Self {
        match f {
            Form::Abcd => MatrixForm::Abcd,
            Form::Z => MatrixForm::Z,
            Form::Y => MatrixForm::Y,
            Form::H => MatrixForm::H,
            Form::G => MatrixForm::G,
        }
    }
}

impl fmt::Display for MatrixForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for MatrixForm {
    type Err = ConversionError;

    /// Parses `abcd` (or `a`), `z`, `y`, `h`, `g`, `s`, `t`; upper case is accepted too.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        if text.eq_ignore_ascii_case("a") {
            return Ok(MatrixForm::Abcd);
        }
        MatrixForm::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(text))
            .ok_or_else(|| ConversionError::UnknownForm {
                name: text.to_string(),
            })
    }
}

/// The real, positive reference impedances of the two ports (ohms), exact.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReferenceImpedance {
    /// `z01`, `z02`.
    pub z0: [Rational; 2],
}

/// The reference impedance when none is given: 50 ohms at both ports, as in Touchstone files,
/// scikit-rf and MATLAB's RF toolbox (pytc2 normalizes to 1 instead: give `--z0 1`).
pub const DEFAULT_Z0: i64 = 50;

impl Default for ReferenceImpedance {
    fn default() -> Self {
        let z = Rational::from_integer(BigInt::from(DEFAULT_Z0));
        ReferenceImpedance { z0: [z.clone(), z] }
    }
}

impl ReferenceImpedance {
    /// Reference impedances `z01`, `z02`; each must be positive.
    pub fn new(z01: Rational, z02: Rational) -> Result<Self, ConversionError> {
        for (port, z) in [(1, &z01), (2, &z02)] {
            if !z.is_positive() {
                return Err(ConversionError::ReferenceImpedance {
                    port,
                    value: z.to_string(),
                });
            }
        }
        Ok(ReferenceImpedance { z0: [z01, z02] })
    }

    /// The same reference impedance at both ports.
    pub fn equal(z: Rational) -> Result<Self, ConversionError> {
        Self::new(z.clone(), z)
    }
}

/// Why a conversion has no result.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConversionError {
    /// The target form does not exist for this matrix: `condition` (a polynomial in the entries
    /// of the source form) is identically zero.
    DoesNotExist {
        from: MatrixForm,
        to: MatrixForm,
        condition: String,
    },
    /// A given wave matrix with reference impedances whose ratio is not the square of a rational
    /// cannot be converted exactly.
    IrrationalScale { z01: String, z02: String },
    /// A reference impedance that is not positive.
    ReferenceImpedance { port: usize, value: String },
    /// A form name that is not known.
    UnknownForm { name: String },
}

impl fmt::Display for ConversionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConversionError::DoesNotExist {
                from,
                to,
                condition,
            } => write!(
                f,
                "the {} matrix does not exist for this {} matrix: it needs `{condition}` to be \
                 non-zero, and it is identically zero here",
                to.name().to_uppercase(),
                from.name().to_uppercase()
            ),
            ConversionError::IrrationalScale { z01, z02 } => write!(
                f,
                "reference impedances {z01} and {z02}: the ratio z02/z01 is not the square of a \
                 rational, so a given S or T matrix cannot be converted exactly; use equal \
                 reference impedances (--z0 R)"
            ),
            ConversionError::ReferenceImpedance { port, value } => write!(
                f,
                "the reference impedance of port {port} is {value}: it must be a positive number \
                 of ohms"
            ),
            ConversionError::UnknownForm { name } => write!(
                f,
                "unknown two-port form `{name}`: the forms are abcd (or a), z, y, h, g, s, t"
            ),
        }
    }
}

impl std::error::Error for ConversionError {}

/// The field operations the conversion needs, implemented for exact rational functions of `s`
/// and for symbolic expressions.
pub trait Field: Clone + PartialEq + fmt::Display {
    /// The constant `c`.
    fn from_rational(c: &Rational) -> Self;
    /// `self + o`.
    fn plus(&self, o: &Self) -> Self;
    /// `self - o`.
    fn minus(&self, o: &Self) -> Self;
    /// `self * o`.
    fn times(&self, o: &Self) -> Self;
    /// `self / o`, `None` when `o` is zero.
    fn over(&self, o: &Self) -> Option<Self>;
    /// Whether the value is identically zero.
    fn is_zero_value(&self) -> bool;
    /// The value as a rational constant, if it is one.
    fn as_rational(&self) -> Option<Rational>;
    /// The value as a symbolic expression.
    fn to_symbolic(&self) -> SymRational;
}

impl Field for RationalFunction<Rational> {
    fn from_rational(c: &Rational) -> Self {
        RationalFunction::constant(c.clone())
    }
    fn plus(&self, o: &Self) -> Self {
        self + o
    }
    fn minus(&self, o: &Self) -> Self {
        self - o
    }
    fn times(&self, o: &Self) -> Self {
        self * o
    }
    fn over(&self, o: &Self) -> Option<Self> {
        self.checked_div(o).ok()
    }
    fn is_zero_value(&self) -> bool {
        self.is_zero()
    }
    fn as_rational(&self) -> Option<Rational> {
        (self.is_polynomial() && self.num().degree_or_zero() == 0)
            .then(|| self.num().descending().pop())
            .flatten()
            .or_else(|| self.is_zero().then(Rational::zero))
    }
    fn to_symbolic(&self) -> SymRational {
        let poly = |c: Vec<Rational>| {
            c.into_iter().fold(SymRational::zero(), |acc, x| {
                acc.mul(&SymRational::s()).add(&SymRational::constant(x))
            })
        };
        poly(self.num().descending())
            .div(&poly(self.den().descending()))
            .unwrap_or_else(|_| SymRational::zero())
    }
}

impl Field for SymRational {
    fn from_rational(c: &Rational) -> Self {
        SymRational::constant(c.clone())
    }
    fn plus(&self, o: &Self) -> Self {
        self.add(o)
    }
    fn minus(&self, o: &Self) -> Self {
        self.sub(o)
    }
    fn times(&self, o: &Self) -> Self {
        self.mul(o)
    }
    fn over(&self, o: &Self) -> Option<Self> {
        self.div(o).ok()
    }
    fn is_zero_value(&self) -> bool {
        self.is_zero()
    }
    fn as_rational(&self) -> Option<Rational> {
        self.as_constant()
    }
    fn to_symbolic(&self) -> SymRational {
        self.clone()
    }
}

/// One entry of a converted matrix: `value * sqrt(sqrt)` when `sqrt` is given (an irrational
/// wave scaling, module docs), else `value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry<F> {
    /// The exact part.
    pub value: F,
    /// The radicand `q` of a factor `sqrt(q)` that is not rational (a ratio of the reference
    /// impedances: a constant, or an expression when they are named).
    pub sqrt: Option<F>,
}

impl<F: Field> fmt::Display for Entry<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.sqrt {
            None => write!(f, "{}", self.value),
            Some(q) => write!(f, "sqrt({q}) * ({})", self.value),
        }
    }
}

/// A matrix in one form: four entries, and the reference impedances when the form is a wave
/// form.
#[derive(Clone, Debug, PartialEq)]
pub struct Converted<F> {
    /// The form of the matrix.
    pub form: MatrixForm,
    /// The reference impedances `z01`, `z02` (when a wave form is involved).
    pub z0: Option<[F; 2]>,
    /// The entries, row by row.
    pub m: [[Entry<F>; 2]; 2],
}

/// The rational square root of `q`, if it has one.
pub fn rational_sqrt(q: &Rational) -> Option<Rational> {
    if q.is_negative() {
        return None;
    }
    let root = |n: &BigInt| {
        let r = n.sqrt();
        (&r * &r == *n).then_some(r)
    };
    Some(Rational::new(root(q.numer())?, root(q.denom())?))
}

/// A 2x4 matrix acting on `(e1, f1, e2, f2)`, over the field of the entries.
type Rows<F> = [[F; 4]; 2];

/// The `out` and `in` rows of a form (module docs); the wave forms use the scaled waves.
fn relation_rows<F: Field>(form: MatrixForm, z0: &[F; 2]) -> (Rows<F>, Rows<F>) {
    let k = |x: i64| F::from_rational(&Rational::from_integer(BigInt::from(x)));
    let r = |c: [i64; 4]| c.map(k);
    let [z1, z2] = z0;
    let neg = |z: &F| k(0).minus(z);
    let a1 = [k(1), z1.clone(), k(0), k(0)];
    let b1 = [k(1), neg(z1), k(0), k(0)];
    let a2 = [k(0), k(0), k(1), z2.clone()];
    let b2 = [k(0), k(0), k(1), neg(z2)];
    let (e1, f1, e2, f2) = (
        r([1, 0, 0, 0]),
        r([0, 1, 0, 0]),
        r([0, 0, 1, 0]),
        r([0, 0, 0, 1]),
    );
    match form {
        MatrixForm::Abcd => ([e1, f1], [e2, r([0, 0, 0, -1])]),
        MatrixForm::Z => ([e1, e2], [f1, f2]),
        MatrixForm::Y => ([f1, f2], [e1, e2]),
        MatrixForm::H => ([e1, f2], [f1, e2]),
        MatrixForm::G => ([f1, e2], [e1, f2]),
        MatrixForm::S => ([b1, b2], [a1, a2]),
        MatrixForm::T => ([b1, a1], [a2, b2]),
    }
}

/// The scale `q` with `true entry (i, j) = scaled entry * sqrt(q)` (module docs); `None` when
/// it is 1.
fn wave_ratio<F: Field>(form: MatrixForm, z: &[F; 2], i: usize, j: usize) -> Option<F> {
    let q = match form {
        MatrixForm::S if i != j => z[j].over(&z[i])?,
        MatrixForm::T => z[1].over(&z[0])?,
        _ => return None,
    };
    let one = F::from_rational(&Rational::one());
    (!q.minus(&one).is_zero_value()).then_some(q)
}

/// `P = [O_from - M I_from; I_to]` over the field of `M`.
#[allow(clippy::needless_range_loop)]
fn stacked<F: Field>(m: &[[F; 2]; 2], from: (&Rows<F>, &Rows<F>), to_in: &Rows<F>) -> [[F; 4]; 4] {
    let (out, inp) = from;
    let mut p: [[F; 4]; 4] =
        std::array::from_fn(|_| std::array::from_fn(|_| F::from_rational(&Rational::zero())));
    for i in 0..2 {
        for c in 0..4 {
            let mut x = out[i][c].clone();
            for (k, row) in inp.iter().enumerate() {
                if !row[c].is_zero_value() {
                    x = x.minus(&m[i][k].times(&row[c]));
                }
            }
            p[i][c] = x;
            p[2 + i][c] = to_in[i][c].clone();
        }
    }
    p
}

/// Solves `P X = [0; I]` (X is 4x2) by exact Gaussian elimination; `None` if `P` is singular.
#[allow(clippy::needless_range_loop)]
fn solve<F: Field>(mut p: [[F; 4]; 4]) -> Option<[[F; 2]; 4]> {
    let zero = F::from_rational(&Rational::zero());
    let one = F::from_rational(&Rational::one());
    let mut rhs: [[F; 2]; 4] = std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            if r == c + 2 {
                one.clone()
            } else {
                zero.clone()
            }
        })
    });
    for col in 0..4 {
        let pivot = (col..4).find(|&r| !p[r][col].is_zero_value())?;
        p.swap(col, pivot);
        rhs.swap(col, pivot);
        for r in 0..4 {
            if r == col || p[r][col].is_zero_value() {
                continue;
            }
            let factor = p[r][col].over(&p[col][col])?;
            for c in col..4 {
                let t = factor.times(&p[col][c]);
                p[r][c] = p[r][c].minus(&t);
            }
            for c in 0..2 {
                let t = factor.times(&rhs[col][c]);
                rhs[r][c] = rhs[r][c].minus(&t);
            }
        }
    }
    for r in 0..4 {
        for c in 0..2 {
            rhs[r][c] = rhs[r][c].over(&p[r][r])?;
        }
    }
    Some(rhs)
}

/// The determinant of `P` for a generic matrix of form `from` (entries named as the form names
/// them): the condition for the form `to` to exist, as text.
fn existence_condition(from: MatrixForm, to: MatrixForm, z0: &[SymRational; 2]) -> String {
    let names = from.entry_names();
    let m: [[SymRational; 2]; 2] =
        std::array::from_fn(|i| std::array::from_fn(|j| SymRational::var(names[i][j])));
    let (o, i) = relation_rows(from, z0);
    let (_, to_in) = relation_rows(to, z0);
    let p = stacked(&m, (&o, &i), &to_in);
    let det = det4(&p);
    // The sign is immaterial to the condition `det != 0`: print it with a leading plus.
    let text = det.to_plain();
    if text.starts_with('-') {
        det.neg().to_plain()
    } else {
        text
    }
}

/// A 4x4 determinant by cofactor expansion along the first row (no division).
fn det4(p: &[[SymRational; 4]; 4]) -> SymRational {
    fn minor(p: &[Vec<SymRational>]) -> SymRational {
        if p.len() == 1 {
            return p[0][0].clone();
        }
        let mut acc = SymRational::zero();
        for c in 0..p.len() {
            if p[0][c].is_zero() {
                continue;
            }
            let sub: Vec<Vec<SymRational>> = p[1..]
                .iter()
                .map(|row| {
                    row.iter()
                        .enumerate()
                        .filter(|&(k, _)| k != c)
                        .map(|(_, x)| x.clone())
                        .collect()
                })
                .collect();
            let term = p[0][c].mul(&minor(&sub));
            acc = if c % 2 == 0 {
                acc.add(&term)
            } else {
                acc.sub(&term)
            };
        }
        acc
    }
    let rows: Vec<Vec<SymRational>> = p.iter().map(|r| r.to_vec()).collect();
    minor(&rows)
}

/// Converts the matrix `m`, given in form `from`, to form `to`, exactly. The wave forms use the
/// reference impedances `z0` (module docs); a given S or T matrix needs `z02/z01` to be the
/// square of a rational. A form that does not exist is an error naming the condition.
///
/// The Z matrix `[[1, 2], [3, 4]]` (not reciprocal) as ABCD is `[[1/3, -2/3], [1/3, 4/3]]`;
/// a Z matrix with `z21 = 0` has none:
///
/// ```
/// use cauer::number::rat;
/// use cauer::poly::RationalFunction;
/// use cauer::twoport::forms::{convert, MatrixForm, ReferenceImpedance};
///
/// let c = |n: i64| RationalFunction::constant(rat(n));
/// let z0 = ReferenceImpedance::default();
/// let m = [[c(1), c(2)], [c(3), c(4)]];
/// let abcd = convert(&m, MatrixForm::Z, MatrixForm::Abcd, &z0).unwrap();
/// assert_eq!(abcd.m[0][1].value, RationalFunction::constant(rat(-2) / rat(3)));
/// let m = [[c(1), c(2)], [c(0), c(4)]];
/// let err = convert(&m, MatrixForm::Z, MatrixForm::Abcd, &z0).unwrap_err();
/// assert!(err.to_string().contains("`z21`"), "{err}");
/// ```
pub fn convert<F: Field>(
    m: &[[F; 2]; 2],
    from: MatrixForm,
    to: MatrixForm,
    z0: &ReferenceImpedance,
) -> Result<Converted<F>, ConversionError> {
    let z = [F::from_rational(&z0.z0[0]), F::from_rational(&z0.z0[1])];
    convert_with(m, from, to, &z)
}

/// [`convert`] with reference impedances in the field of the entries: numbers, or named values
/// (`Z01`, with symbolic entries; pytc2's symbolic `Z01`, `Z02`). Their positivity is the
/// caller's to check ([`ReferenceImpedance::new`] does for numbers).
pub fn convert_with<F: Field>(
    m: &[[F; 2]; 2],
    from: MatrixForm,
    to: MatrixForm,
    z0: &[F; 2],
) -> Result<Converted<F>, ConversionError> {
    let irrational = || ConversionError::IrrationalScale {
        z01: z0[0].to_string(),
        z02: z0[1].to_string(),
    };
    // The given true wave matrix to its scaled form: divide by sqrt(q), which must be rational.
    let mut scaled = m.clone();
    if from.is_wave() {
        for (i, row) in scaled.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let Some(q) = wave_ratio(from, z0, i, j) else {
                    continue;
                };
                let root = q
                    .as_rational()
                    .and_then(|q| rational_sqrt(&q))
                    .ok_or_else(irrational)?;
                *x = x.times(&F::from_rational(&(Rational::one() / root)));
            }
        }
    }
    let result = if from == to {
        scaled
    } else {
        let (o_from, i_from) = relation_rows(from, z0);
        let (o_to, i_to) = relation_rows(to, z0);
        let p = stacked(&scaled, (&o_from, &i_from), &i_to);
        let x = solve(p).ok_or_else(|| ConversionError::DoesNotExist {
            from,
            to,
            condition: existence_condition(from, to, &z0.clone().map(|z| z.to_symbolic())),
        })?;
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let mut acc = F::from_rational(&Rational::zero());
                for (k, coef) in o_to[i].iter().enumerate() {
                    if !coef.is_zero_value() {
                        acc = acc.plus(&x[k][j].times(coef));
                    }
                }
                acc
            })
        })
    };
    let m = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let value = result[i][j].clone();
            let q = match wave_ratio(to, z0, i, j) {
                Some(q) if !value.is_zero_value() => q,
                _ => return Entry { value, sqrt: None },
            };
            match q.as_rational().and_then(|q| rational_sqrt(&q)) {
                Some(root) => Entry {
                    value: value.times(&F::from_rational(&root)),
                    sqrt: None,
                },
                None => Entry {
                    value,
                    sqrt: Some(q),
                },
            }
        })
    });
    Ok(Converted {
        form: to,
        z0: (to.is_wave() || from.is_wave()).then(|| z0.clone()),
        m,
    })
}

impl Converted<RationalFunction<Rational>> {
    /// Each entry at `s = j w`, exactly per entry (a pole is that entry's error, the others are
    /// still computed).
    pub fn values_on_axis(
        &self,
        w: f64,
    ) -> [[Result<num_complex::Complex64, crate::poly::AxisValueError>; 2]; 2] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let e = &self.m[i][j];
                let v = e.value.value_on_axis(w)?;
                Ok(match e.sqrt.as_ref().and_then(Field::as_rational) {
                    None => v,
                    Some(q) => v * crate::number::rational_to_f64(&q).sqrt(),
                })
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};
    use crate::poly::Poly;
    use crate::twoport::TwoPort;
    use proptest::prelude::*;

    type Rf = RationalFunction<Rational>;

    fn c(r: Rational) -> Rf {
        RationalFunction::constant(r)
    }

    fn ci(n: i64) -> Rf {
        c(rat(n))
    }

    fn values(x: &Converted<Rf>) -> [[Rf; 2]; 2] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                assert!(x.m[i][j].sqrt.is_none(), "{:?}", x.m[i][j]);
                x.m[i][j].value.clone()
            })
        })
    }

    #[test]
    fn nonreciprocal_z_to_abcd_by_hand() {
        // A = z11/z21, B = det/z21, C = 1/z21, D = z22/z21 with det = 4 - 6.
        let z0 = ReferenceImpedance::default();
        let m = [[ci(1), ci(2)], [ci(3), ci(4)]];
        let a = convert(&m, MatrixForm::Z, MatrixForm::Abcd, &z0).unwrap();
        assert_eq!(
            values(&a),
            [
                [c(ratio(1, 3)), c(ratio(-2, 3))],
                [c(ratio(1, 3)), c(ratio(4, 3))]
            ]
        );
        // Y = Z^-1 = [[4, -2], [-3, 1]] / (-2).
        let y = convert(&m, MatrixForm::Z, MatrixForm::Y, &z0).unwrap();
        assert_eq!(
            values(&y),
            [[ci(-2), ci(1)], [c(ratio(3, 2)), c(ratio(-1, 2))]]
        );
    }

    #[test]
    fn missing_forms_name_their_condition() {
        let z0 = ReferenceImpedance::default();
        let m = [[ci(1), ci(2)], [ci(0), ci(4)]];
        let err = convert(&m, MatrixForm::Z, MatrixForm::Abcd, &z0).unwrap_err();
        assert!(
            matches!(&err, ConversionError::DoesNotExist { condition, .. } if condition == "z21"),
            "{err}"
        );
        // A Z matrix with z21 = 0 still has Y, H (z22 != 0) and S.
        assert!(convert(&m, MatrixForm::Z, MatrixForm::Y, &z0).is_ok());
        assert!(convert(&m, MatrixForm::Z, MatrixForm::S, &z0).is_ok());
        let singular = [[ci(1), ci(2)], [ci(2), ci(4)]];
        let err = convert(&singular, MatrixForm::Z, MatrixForm::Y, &z0).unwrap_err();
        let ConversionError::DoesNotExist { condition, .. } = &err else {
            panic!("{err}")
        };
        assert!(
            condition.contains("z11") && condition.contains("z12"),
            "{condition}"
        );
        // The series element has no Z matrix: C = 0.
        let series = [[ci(1), ci(5)], [ci(0), ci(1)]];
        let err = convert(&series, MatrixForm::Abcd, MatrixForm::Z, &z0).unwrap_err();
        assert!(
            matches!(&err, ConversionError::DoesNotExist { condition, .. } if condition == "C"),
            "{err}"
        );
        assert!(
            err.to_string().contains("the Z matrix does not exist"),
            "{err}"
        );
    }

    #[test]
    fn series_resistor_scattering_by_hand() {
        // A series R = z0 = 50: S11 = S22 = Z/(Z + 2 z0) = 1/3, S21 = S12 = 2 z0/(Z + 2 z0) = 2/3.
        let z0 = ReferenceImpedance::default();
        let m = [[ci(1), ci(50)], [ci(0), ci(1)]];
        let s = convert(&m, MatrixForm::Abcd, MatrixForm::S, &z0).unwrap();
        let third = c(ratio(1, 3));
        let two_thirds = c(ratio(2, 3));
        assert_eq!(
            values(&s),
            [[third.clone(), two_thirds.clone()], [two_thirds, third]]
        );
        // scikit-rf's s2t: T = [[-det S, S11], [-S22, 1]] / S21 with det S = -1/3.
        let t = convert(&m, MatrixForm::Abcd, MatrixForm::T, &z0).unwrap();
        assert_eq!(
            values(&t),
            [
                [c(ratio(1, 2)), c(ratio(1, 2))],
                [c(ratio(-1, 2)), c(ratio(3, 2))]
            ]
        );
        // Shunt conductance 1/50 S: S11 = -1/3, S21 = 2/3 (Pozar table 4.2 with Y z0 = 1).
        let m = [[ci(1), ci(0)], [c(ratio(1, 50)), ci(1)]];
        let s = convert(&m, MatrixForm::Abcd, MatrixForm::S, &z0).unwrap();
        assert_eq!(values(&s)[0][0], c(ratio(-1, 3)));
        assert_eq!(values(&s)[1][0], c(ratio(2, 3)));
    }

    #[test]
    fn unequal_reference_impedances() {
        // A pair of wires between 50 and 75 ohms: S11 = (75 - 50)/125 = 1/5 and
        // S21 = 2 sqrt(50*75)/125 = (6/5) sqrt(2/3).
        let z0 = ReferenceImpedance::new(rat(50), rat(75)).unwrap();
        let m = [[ci(1), ci(0)], [ci(0), ci(1)]];
        let s = convert(&m, MatrixForm::Abcd, MatrixForm::S, &z0).unwrap();
        assert_eq!(
            s.m[0][0],
            Entry {
                value: c(ratio(1, 5)),
                sqrt: None
            }
        );
        assert_eq!(
            s.m[1][0],
            Entry {
                value: c(ratio(6, 5)),
                sqrt: Some(c(ratio(2, 3)))
            }
        );
        let v = s.values_on_axis(1.0);
        let s21 = v[1][0].as_ref().unwrap();
        assert!((s21.re - 2.0 * (3750f64).sqrt() / 125.0).abs() < 1e-15);
        // A given S with these impedances cannot be converted exactly.
        let err = convert(&values_or_zero(&s), MatrixForm::S, MatrixForm::Z, &z0).unwrap_err();
        assert!(matches!(err, ConversionError::IrrationalScale { .. }));
        // 50 and 12.5 ohms: the ratio 1/4 is a square, every entry is rational, and the
        // conversion goes back to the wires.
        let z0 = ReferenceImpedance::new(rat(50), ratio(25, 2)).unwrap();
        let s = convert(&m, MatrixForm::Abcd, MatrixForm::S, &z0).unwrap();
        let back = convert(&values(&s), MatrixForm::S, MatrixForm::Abcd, &z0).unwrap();
        assert_eq!(values(&back), m);
        assert!(ReferenceImpedance::new(rat(0), rat(1)).is_err());
    }

    fn values_or_zero(x: &Converted<Rf>) -> [[Rf; 2]; 2] {
        std::array::from_fn(|i| std::array::from_fn(|j| x.m[i][j].value.clone()))
    }

    #[test]
    fn symbolic_entries_convert() {
        // A series R1: S11 = R1/(R1 + 2 z0) with z0 = 1.
        let z0 = ReferenceImpedance::equal(rat(1)).unwrap();
        let one = SymRational::one();
        let m = [
            [one.clone(), SymRational::var("R1")],
            [SymRational::zero(), one],
        ];
        let s = convert(&m, MatrixForm::Abcd, MatrixForm::S, &z0).unwrap();
        let expect = SymRational::var("R1")
            .div(&SymRational::var("R1").add(&SymRational::int(2)))
            .unwrap();
        assert_eq!(s.m[0][0].value, expect);
    }

    /// pytc2's `SparZ_s(Zexc, Z01, Z02)`: S11 = (Zexc - Z01 + Z02)/(Z01 + Z02 + Zexc) and
    /// S21 = 2 Z02 sqrt(Z01/Z02)/(Z01 + Z02 + Zexc); with Z01 = Z02, S11 = Zexc/(2 Z01 + Zexc).
    #[test]
    fn named_reference_impedances_as_pytc2() {
        let v = SymRational::var;
        let one = SymRational::one();
        let m = [[one.clone(), v("Zexc")], [SymRational::zero(), one]];
        let z = [v("Z01"), v("Z02")];
        let s = convert_with(&m, MatrixForm::Abcd, MatrixForm::S, &z).unwrap();
        let den = v("Z01").add(&v("Z02")).add(&v("Zexc"));
        let s11 = v("Zexc").sub(&v("Z01")).add(&v("Z02")).div(&den).unwrap();
        assert_eq!(
            s.m[0][0],
            Entry {
                value: s11,
                sqrt: None
            }
        );
        let s21 = v("Z02").scale(&rat(2)).div(&den).unwrap();
        let q = v("Z01").div(&v("Z02")).unwrap();
        assert_eq!(
            s.m[1][0],
            Entry {
                value: s21,
                sqrt: Some(q)
            }
        );
        let z = [v("Z01"), v("Z01")];
        let s = convert_with(&m, MatrixForm::Abcd, MatrixForm::S, &z).unwrap();
        let s11 = v("Zexc")
            .div(&v("Z01").scale(&rat(2)).add(&v("Zexc")))
            .unwrap();
        assert_eq!(
            s.m[0][0],
            Entry {
                value: s11,
                sqrt: None
            }
        );
        assert!(s.m[1][0].sqrt.is_none());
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

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        /// Every conversion that exists agrees with the canonical conversions of [`TwoPort`] and
        /// comes back to the same matrix, for non-reciprocal matrices and both wave forms.
        #[test]
        fn round_trips(e in proptest::collection::vec(arb_rf(), 4), z in 1i64..100) {
            let z0 = ReferenceImpedance::equal(rat(z)).unwrap();
            let m = [[e[0].clone(), e[1].clone()], [e[2].clone(), e[3].clone()]];
            for from in MatrixForm::ALL {
                for to in MatrixForm::ALL {
                    let Ok(x) = convert(&m, from, to, &z0) else { continue };
                    let back = convert(&values(&x), to, from, &z0).unwrap();
                    prop_assert_eq!(values(&back), m.clone());
                    if let (Some(f), Some(t)) = (from.canonical(), to.canonical()) {
                        let tp = TwoPort::new(f, m.clone());
                        if let Ok(y) = tp.to_form(t) {
                            prop_assert_eq!(y.entries().clone(), values(&x));
                        }
                    }
                }
            }
        }

        /// The T matrix of a cascade is the product of the T matrices.
        #[test]
        fn t_of_a_cascade_is_the_product(a in arb_rf(), b in arb_rf(), z in 1i64..100) {
            let z0 = ReferenceImpedance::equal(rat(z)).unwrap();
            let first = TwoPort::series(a);
            let second = TwoPort::shunt(b);
            let whole = first.cascade(&second).unwrap();
            let t = |tp: &TwoPort<Rational>| {
                values(&convert(tp.entries(), MatrixForm::Abcd, MatrixForm::T, &z0).unwrap())
            };
            let (t1, t2, t12) = (t(&first), t(&second), t(&whole));
            for i in 0..2 {
                for j in 0..2 {
                    let p = &(&t1[i][0] * &t2[0][j]) + &(&t1[i][1] * &t2[1][j]);
                    prop_assert_eq!(&p, &t12[i][j]);
                }
            }
        }
    }
}
