//! The Routh array, exact over the rationals, with both special cases.
//!
//! For `p(s) = a_n s^n + ... + a_0` the first two rows hold `a_n, a_{n-2}, ...` and
//! `a_{n-1}, a_{n-3}, ...`; each further row is
//! `r_{k+1}[j] = r_{k-1}[j + 1] - r_{k-1}[0] r_k[j + 1] / r_k[0]`. Routh's theorem: the number of
//! sign changes down the first column is the number of roots in the open right half plane, and
//! `p` is strictly Hurwitz exactly when the first column has `n + 1` entries of one sign.
//!
//! Special cases (Gantmacher, ch. XV):
//! - **a row of zeros** at the row of `s^m` means `p` has roots symmetric about the origin; they
//!   are the roots of the *auxiliary polynomial* `A(s)` built from the row above (of `s^{m+1}`),
//!   and the row is replaced by the coefficients of `A'(s)`. The sign count still gives the
//!   right-half-plane roots; the imaginary-axis roots are the roots of `A` on the axis, counted
//!   here exactly: `A(s) = s^e alpha(s^2)` and a root `s = j w` is `alpha(-w^2) = 0`, a positive root
//!   of `alpha(-y)` (counted with multiplicity by [`crate::poly::realroot`]).
//! - **a zero first element** in a row that is not all zero: the epsilon method. The zero is
//!   replaced by a small `eps > 0` and the table is continued with entries that are rational
//!   functions of `eps`, kept exactly; a sign is the sign as `eps -> 0+` (of the lowest-order
//!   coefficients). The entries of such a table are displayed as rational functions of `eps`.
//!
//! The test is exact: no floating point decides anything.
//!
//! # References
//! - E. J. Routh, *A Treatise on the Stability of a Given State of Motion*, 1877.
//! - F. R. Gantmacher, *The Theory of Matrices*, vol. II, ch. XV (singular cases).
//! - M. E. Van Valkenburg, *Introduction to Modern Network Synthesis*, Wiley 1960, sec. 4.4
//!   (the Hurwitz test of `N + D` used by the report, appendix E.2).

use crate::number::Rational;
use crate::poly::realroot;
use num_traits::{One, Signed, Zero};
use serde::Serialize;

/// An entry of the Routh array: a rational function of the infinitesimal `eps` (ascending
/// coefficients), a plain rational when both have degree 0.
#[derive(Debug, Clone, PartialEq)]
struct EpsValue {
    num: Vec<Rational>,
    den: Vec<Rational>,
}

fn trim_r(mut v: Vec<Rational>) -> Vec<Rational> {
    while v.last().is_some_and(|c| c.is_zero()) {
        v.pop();
    }
    v
}

fn mul_r(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Rational::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    trim_r(out)
}

fn sub_r(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    let n = a.len().max(b.len());
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let x = a.get(k).cloned().unwrap_or_else(Rational::zero);
        let y = b.get(k).cloned().unwrap_or_else(Rational::zero);
        out.push(x - y);
    }
    trim_r(out)
}

impl EpsValue {
    fn constant(c: Rational) -> Self {
        EpsValue {
            num: trim_r(vec![c]),
            den: vec![Rational::one()],
        }
    }

    fn eps() -> Self {
        EpsValue {
            num: vec![Rational::zero(), Rational::one()],
            den: vec![Rational::one()],
        }
    }

    fn is_constant(&self) -> bool {
        self.num.len() <= 1 && self.den.len() == 1
    }

    fn constant_value(&self) -> Option<Rational> {
        if self.is_constant() {
            Some(self.num.first().cloned().unwrap_or_else(Rational::zero) / &self.den[0])
        } else {
            None
        }
    }

    fn is_zero(&self) -> bool {
        self.num.is_empty()
    }

    /// Strips common powers of `eps` and makes the lowest denominator coefficient 1.
    fn normalize(mut self) -> Self {
        self.num = trim_r(self.num);
        self.den = trim_r(self.den);
        if self.num.is_empty() {
            self.den = vec![Rational::one()];
            return self;
        }
        let zn = self.num.iter().take_while(|c| c.is_zero()).count();
        let zd = self.den.iter().take_while(|c| c.is_zero()).count();
        let z = zn.min(zd);
        self.num.drain(..z);
        self.den.drain(..z);
        let d0 = self
            .den
            .iter()
            .find(|c| !c.is_zero())
            .cloned()
            .expect("nonzero denominator");
        if !d0.is_one() {
            self.num = self.num.iter().map(|c| c / &d0).collect();
            self.den = self.den.iter().map(|c| c / &d0).collect();
        }
        self
    }

    /// The sign as `eps -> 0+`.
    fn sign(&self) -> i8 {
        let n = self.num.iter().find(|c| !c.is_zero());
        let d = self.den.iter().find(|c| !c.is_zero());
        match (n, d) {
            (None, _) | (_, None) => 0,
            (Some(n), Some(d)) => {
                if n.is_negative() == d.is_negative() {
                    1
                } else {
                    -1
                }
            }
        }
    }

    fn sub(&self, other: &EpsValue) -> EpsValue {
        if let (Some(a), Some(b)) = (self.constant_value(), other.constant_value()) {
            return EpsValue::constant(a - b);
        }
        EpsValue {
            num: sub_r(&mul_r(&self.num, &other.den), &mul_r(&other.num, &self.den)),
            den: mul_r(&self.den, &other.den),
        }
        .normalize()
    }

    fn mul(&self, other: &EpsValue) -> EpsValue {
        if let (Some(a), Some(b)) = (self.constant_value(), other.constant_value()) {
            return EpsValue::constant(a * b);
        }
        EpsValue {
            num: mul_r(&self.num, &other.num),
            den: mul_r(&self.den, &other.den),
        }
        .normalize()
    }

    fn div(&self, other: &EpsValue) -> EpsValue {
        if let (Some(a), Some(b)) = (self.constant_value(), other.constant_value()) {
            return EpsValue::constant(a / b);
        }
        EpsValue {
            num: mul_r(&self.num, &other.den),
            den: mul_r(&self.den, &other.num),
        }
        .normalize()
    }

    fn render(&self) -> String {
        if let Some(c) = self.constant_value() {
            return c.to_string();
        }
        let show = |v: &[Rational]| -> String {
            let terms: Vec<String> = v
                .iter()
                .enumerate()
                .filter(|(_, c)| !c.is_zero())
                .map(|(k, c)| match k {
                    0 => format!("{c}"),
                    1 => format!("{c}*eps"),
                    _ => format!("{c}*eps^{k}"),
                })
                .collect();
            if terms.is_empty() {
                "0".to_string()
            } else {
                terms.join(" + ")
            }
        };
        if self.den.len() == 1 && self.den[0].is_one() {
            format!("({})", show(&self.num))
        } else {
            format!("({}) / ({})", show(&self.num), show(&self.den))
        }
    }
}

/// One row of the Routh array.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RouthRow {
    /// The power of `s` the row belongs to.
    pub power: usize,
    /// The entries, as exact rationals or, after the epsilon method, rational functions of `eps`.
    pub entries: Vec<String>,
    /// The sign of the first entry (as `eps -> 0+`): -1, 0 or 1.
    pub first_sign: i8,
}

/// A special case met while building the array.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RouthEvent {
    /// The row of `s^power` vanished; it was replaced by the derivative of the auxiliary
    /// polynomial, whose coefficients (ascending in `s`) are given.
    RowOfZeros {
        /// The power of the row that vanished.
        power: usize,
        /// The auxiliary polynomial built from the row above, ascending in `s`.
        auxiliary: Vec<String>,
    },
    /// The first entry of the row of `s^power` was zero (the rest was not); it was replaced by `eps`.
    ZeroPivot {
        /// The power of the row.
        power: usize,
    },
}

/// Where the roots of a polynomial lie, read from its Routh array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HurwitzClass {
    /// All roots in the open left half plane.
    StrictlyHurwitz,
    /// No root in the open right half plane; roots on the imaginary axis, all simple.
    Hurwitz,
    /// Some root in the open right half plane, or a multiple root on the imaginary axis.
    NotHurwitz,
}

/// The exact Routh array of a real polynomial and what it proves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RouthTable {
    /// The rows from `s^n` down to `s^0`.
    pub rows: Vec<RouthRow>,
    /// The special cases met, in order.
    pub events: Vec<RouthEvent>,
    /// Sign changes down the first column: the number of roots with positive real part.
    pub right_half_plane_roots: usize,
    /// Roots on the imaginary axis (with multiplicity, 0 included), from the auxiliary polynomial.
    pub imaginary_axis_roots: usize,
    /// Whether some imaginary-axis root is multiple.
    pub multiple_imaginary_axis_root: bool,
    /// The classification.
    pub class: HurwitzClass,
    /// For a polynomial of high degree proven strictly Hurwitz without the array (then `rows`
    /// is empty): the Hermite-Biehler certificate ([`hurwitz_test`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interlacing: Option<Interlacing>,
}

/// The Hermite-Biehler certificate that `p(s) = h(-s^2) + s g(-s^2)` (written so that
/// `p(jw) = h(w^2) + j w g(w^2)`) is strictly Hurwitz: all coefficients of `p` have one sign,
/// `h` and `g` have only simple positive roots, as many as their degrees, and they interlace,
/// `0 < x_1 < y_1 < x_2 < y_2 < ...` with `x_i` the roots of `h` and `y_i` those of `g`
/// (Gantmacher, vol. II, ch. XV, sec. 14; the phase of `p(jw)` then rises monotonically through
/// `n pi / 2`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Interlacing {
    /// Disjoint isolating intervals (in `x = w^2`) of the roots of `h`, ascending.
    pub even_part_roots: Vec<String>,
    /// Disjoint isolating intervals of the roots of `g`, ascending.
    pub odd_part_roots: Vec<String>,
}

/// Above this degree [`hurwitz_test`] tries the Hermite-Biehler certificate before the array.
pub const ROUTH_TABLE_MAX_DEGREE: usize = 16;

/// Decides where the roots of `p` (ascending rational coefficients) lie.
///
/// Up to [`ROUTH_TABLE_MAX_DEGREE`] this is [`routh_array`]. Above it, a strictly Hurwitz
/// polynomial is first certified by Hermite-Biehler interlacing (exact real-root isolation of
/// two polynomials of half the degree, far cheaper than an exact array whose integer entries grow
/// to thousands of bits); when the certificate does not apply (a root in the closed right half
/// plane, or a coefficient of the wrong sign) the array decides and counts, as below.
pub fn hurwitz_test(p: &[Rational]) -> Result<RouthTable, RouthError> {
    let p = trim_r(p.to_vec());
    if p.is_empty() {
        return Err(RouthError::ZeroPolynomial);
    }
    if p.len() - 1 > ROUTH_TABLE_MAX_DEGREE {
        if let Some(table) = interlacing_table(&p) {
            return Ok(table);
        }
    }
    routh_array(&p)
}

/// The Hermite-Biehler certificate of `p` (ascending, trimmed) as a table without rows, or
/// `None` when `p` is not strictly Hurwitz by interlacing. Its cost is that of two real-root
/// isolations, whatever the roots of `p`; an exact Routh array of a large polynomial with rows
/// of zeros (`s^22 + 1`) is not bounded that way.
pub fn interlacing_table(p: &[Rational]) -> Option<RouthTable> {
    let cert = hermite_biehler(&realroot::integer_primitive(p))?;
    Some(RouthTable {
        rows: Vec::new(),
        events: Vec::new(),
        right_half_plane_roots: 0,
        imaginary_axis_roots: 0,
        multiple_imaginary_axis_root: false,
        class: HurwitzClass::StrictlyHurwitz,
        interlacing: Some(cert),
    })
}

/// The Hermite-Biehler certificate of an integer polynomial (ascending), or `None` if `p` is
/// not strictly Hurwitz (or not provably so by interlacing).
pub fn hermite_biehler(p: &[num_bigint::BigInt]) -> Option<Interlacing> {
    use num_bigint::BigInt;
    use realroot::RootLocation;
    let n = realroot::degree(p)?;
    if n == 0 {
        return None;
    }
    // Every coefficient nonzero and of one sign (necessary for a strictly Hurwitz polynomial).
    let positive = p[n].is_positive();
    if p.iter().any(|c| c.is_zero() || c.is_positive() != positive) {
        return None;
    }
    // h(x) = sum p_{2k} (-x)^k, g(x) = sum p_{2k+1} (-x)^k.
    let alternate = |start: usize| -> Vec<BigInt> {
        p.iter()
            .skip(start)
            .step_by(2)
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
            .collect()
    };
    let (h, g) = (alternate(0), alternate(1));
    let (dh, dg) = (realroot::degree(&h)?, realroot::degree(&g)?);
    // A common root would be a root of p on the imaginary axis.
    if dh > 0 && dg > 0 && realroot::degree(&realroot::gcd(&h, &g)) != Some(0) {
        return None;
    }
    let mut hr = realroot::isolate_positive_roots(&h);
    let mut gr = realroot::isolate_positive_roots(&g);
    if hr.len() != dh || gr.len() != dg || dh < dg || dh > dg + 1 {
        return None;
    }
    // Position i of the merged order is h's root i/2 (i even) or g's root i/2 (i odd). Refine
    // until each location lies wholly below the next; an endpoint shared by two locations
    // separates them (an open interval's endpoints are not roots, and h and g share none).
    let total = dh + dg;
    for _ in 0..100_000 {
        let mut overlap = None;
        for i in 0..total.saturating_sub(1) {
            let a = if i % 2 == 0 { &hr[i / 2] } else { &gr[i / 2] };
            let b = if i % 2 == 0 {
                &gr[i / 2]
            } else {
                &hr[i / 2 + 1]
            };
            if a.hi() <= b.lo() {
                continue;
            }
            if b.hi() <= a.lo() {
                // Disjoint and reversed: the roots do not interlace.
                return None;
            }
            overlap = Some((i, a.hi() - a.lo() >= b.hi() - b.lo()));
            break;
        }
        let Some((i, first_wider)) = overlap else {
            let show = |v: &[RootLocation]| v.iter().map(|r| r.to_string()).collect();
            return Some(Interlacing {
                even_part_roots: show(&hr),
                odd_part_roots: show(&gr),
            });
        };
        // The wider of the two (an exact root has width zero, so an interval is refined).
        let refine_h = (i % 2 == 0) == first_wider;
        if refine_h {
            let k = if i % 2 == 0 { i / 2 } else { i / 2 + 1 };
            hr[k] = realroot::bisect(&h, &hr[k]);
        } else {
            let k = i / 2;
            gr[k] = realroot::bisect(&g, &gr[k]);
        }
    }
    None
}

impl RouthTable {
    /// Whether every root lies in the open left half plane.
    pub fn is_strictly_hurwitz(&self) -> bool {
        self.class == HurwitzClass::StrictlyHurwitz
    }
}

/// Errors of the Routh test.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RouthError {
    /// The polynomial is zero.
    ZeroPolynomial,
}

impl std::fmt::Display for RouthError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RouthError::ZeroPolynomial => write!(f, "the routh array of the zero polynomial"),
        }
    }
}

impl std::error::Error for RouthError {}

/// Builds the Routh array of the polynomial with **ascending** coefficients `p`.
///
/// The common case (no special case met) runs on integer rows: each row is computed
/// fraction-free, `r_k[0] r_{k-1}[j+1] - r_{k-1}[0] r_k[j+1]`, multiplied by the sign of `r_k[0]`
/// and divided by its positive content. A row scaled by a positive constant leaves every later
/// sign unchanged, so the first-column signs are those of the textbook array, whose rows the
/// displayed ones are positive multiples of. Rational arithmetic on the textbook entries grows
/// much faster (about 0.8 s at degree 32 against milliseconds). When a special case occurs the
/// array is rebuilt with exact rational (and `eps`) entries.
pub fn routh_array(p: &[Rational]) -> Result<RouthTable, RouthError> {
    let p = trim_r(p.to_vec());
    if p.is_empty() {
        return Err(RouthError::ZeroPolynomial);
    }
    if let Some(table) = integer_routh(&p) {
        return Ok(table);
    }
    // The array with `eps` entries grows exponentially with the number of special cases
    // (`s^18 + s + 1` has sixteen); above a small degree the argument principle counts instead.
    if p.len() - 1 > EPS_ARRAY_MAX_DEGREE {
        if let Some(table) = argument_count(&p) {
            return Ok(table);
        }
    }
    general_routh(p)
}

/// Above this degree a Routh array with special cases is replaced by [`argument_count`] when
/// that applies (no root on the imaginary axis).
pub const EPS_ARRAY_MAX_DEGREE: usize = 10;

/// The number of right-half-plane roots of `p` (ascending rational coefficients) by the
/// argument principle, exactly, when `p` has no root on the imaginary axis (else `None`).
///
/// With `p(jw) = R(w) + j I(w)`, each root in the open left half plane turns the phase of
/// `p(jw)` by `+pi` as `w` runs from `-inf` to `+inf`, each one in the right half plane by
/// `-pi`, so the total turn is `pi (n - 2 n_R)`. The turn is a Cauchy index (Gantmacher,
/// vol. II, ch. XV, sec. 3): `I(R/I)` for odd `n`, `-I(I/R)` for even `n`, computed exactly by a
/// generalized Sturm chain of `R` and `I` ([`realroot::cauchy_index`]) with no special case at
/// all. The chain ends in `gcd(R, I)`, whose real roots are the imaginary-axis roots of `p`; if it
/// has any, the Routh array with its auxiliary polynomial decides instead. The table has no rows
/// (like the Hermite-Biehler certificate).
pub fn argument_count(p: &[Rational]) -> Option<RouthTable> {
    use num_bigint::BigInt;
    let ints = realroot::integer_primitive(p);
    let n = realroot::degree(&ints)?;
    // R(w) = sum_{k even} c_k (-1)^(k/2) w^k, I(w) = sum_{k odd} c_k (-1)^((k-1)/2) w^k.
    let mut re = vec![BigInt::zero(); n + 1];
    let mut im = vec![BigInt::zero(); n + 1];
    for (k, c) in ints.iter().enumerate() {
        let negative = (k / 2) % 2 == 1;
        let v = if negative { -c.clone() } else { c.clone() };
        if k % 2 == 0 {
            re[k] = v;
        } else {
            im[k] = v;
        }
    }
    let (turn, gcd) = if n % 2 == 1 {
        realroot::cauchy_index(&re, &im)
    } else {
        let (i, g) = realroot::cauchy_index(&im, &re);
        (-i, g)
    };
    if realroot::degree(&gcd).unwrap_or(0) > 0 && realroot::count_real_roots(&gcd) > 0 {
        return None;
    }
    let rhp = (n as i64 - turn) / 2;
    if !(0..=n as i64).contains(&rhp) || (n as i64 - turn) % 2 != 0 {
        return None;
    }
    Some(RouthTable {
        rows: Vec::new(),
        events: Vec::new(),
        right_half_plane_roots: rhp as usize,
        imaginary_axis_roots: 0,
        multiple_imaginary_axis_root: false,
        class: if rhp == 0 {
            HurwitzClass::StrictlyHurwitz
        } else {
            HurwitzClass::NotHurwitz
        },
        interlacing: None,
    })
}

/// The fraction-free integer array, or `None` if a special case occurs.
///
/// The rows are the subresultant rows of the even and odd parts. With the cross product
/// `X_k[j] = I_k[0] I_{k-1}[j+1] - I_{k-1}[0] I_k[j+1]`, the pseudo-remainder of the row above by
/// the current one is `I_k[0] X_k` (the quotient has one term, by parity), and in the normal
/// case of the subresultant algorithm (Collins 1967; Brown and Traub 1971; every degree drop is
/// one, which is exactly "no special case")
///
/// $$
/// I_2 = I_1[0] X_1, \qquad I_{k+1} = I_k[0] X_k / I_{k-1}[0]^2 \quad (k \ge 2),
/// $$
///
/// where the division is exact. By induction each `I_k` is a positive multiple of the textbook
/// row `R_k` (if `I_k = c_k R_k`, then `I_{k+1} = c_k^2 R_k[0]^2 / (c_{k-1} R_{k-1}[0]^2) R_{k+1}`),
/// so the first-column signs are the textbook ones. The entries grow linearly with the row
/// index, with no gcd at all; removing each row's content instead (the previous method) costs
/// a gcd per entry and was 5 to 10 times slower at degree 32 to 64. Every division is checked,
/// and an inexact one (which the theory excludes) falls back to the content-removing rows.
fn integer_routh(p: &[Rational]) -> Option<RouthTable> {
    integer_routh_with(p, true).or_else(|| integer_routh_with(p, false))
}

/// [`integer_routh`] with subresultant divisions (`subresultant`) or with content removal.
/// `None` for a special case, or (subresultant rows only) for an inexact division.
fn integer_routh_with(p: &[Rational], subresultant: bool) -> Option<RouthTable> {
    use num_bigint::BigInt;
    use num_integer::Integer;
    let ints = realroot::integer_primitive(p);
    let n = ints.len() - 1;
    let desc: Vec<BigInt> = ints.iter().rev().cloned().collect();
    let width = n / 2 + 1;
    let row_of = |start: usize| -> Vec<BigInt> {
        (0..width)
            .map(|j| desc.get(start + 2 * j).cloned().unwrap_or_default())
            .collect()
    };
    let sign = |c: &BigInt| -> i8 {
        if c.is_zero() {
            0
        } else if c.is_negative() {
            -1
        } else {
            1
        }
    };
    // Rows I_k, each a positive multiple of the textbook row R_k.
    let mut rows: Vec<Vec<BigInt>> = vec![row_of(0)];
    if n >= 1 {
        rows.push(row_of(1));
    }
    for k in 1..=n {
        if rows[k][0].is_zero() {
            return None;
        }
        if k == n {
            break;
        }
        let (r0, r1) = (&rows[k - 1], &rows[k]);
        let mut next: Vec<BigInt> = (0..width)
            .map(|j| {
                let a = r0.get(j + 1).cloned().unwrap_or_default();
                let b = r1.get(j + 1).cloned().unwrap_or_default();
                &r1[0] * a - &r0[0] * b
            })
            .collect();
        if subresultant {
            let divisor = if k >= 2 {
                &r0[0] * &r0[0]
            } else {
                BigInt::one()
            };
            for c in next.iter_mut() {
                let (q, rem) = (&r1[0] * &*c).div_rem(&divisor);
                if !rem.is_zero() {
                    return None;
                }
                *c = q;
            }
            rows.push(next);
            continue;
        }
        // The textbook row divides by the pivot: negate when it is negative, so that the row
        // stays a positive multiple; then remove the content.
        if r1[0].is_negative() {
            for c in next.iter_mut() {
                *c = -c.clone();
            }
        }
        let mut g = BigInt::zero();
        for c in &next {
            if !c.is_zero() {
                g = g.gcd(c);
            }
        }
        if g > BigInt::from(1) {
            for c in next.iter_mut() {
                *c = &*c / &g;
            }
        }
        rows.push(next);
    }
    // Small tables are shown with each row divided by its positive content (still a positive
    // multiple of the textbook row, and easier to read); large ones as computed.
    let shown: Vec<Vec<BigInt>> = if subresultant && n <= 16 {
        rows.into_iter()
            .map(|r| {
                let mut g = BigInt::zero();
                for c in &r {
                    if !c.is_zero() {
                        g = g.gcd(c);
                    }
                }
                if g > BigInt::one() {
                    r.into_iter().map(|c| c / &g).collect()
                } else {
                    r
                }
            })
            .collect()
    } else {
        rows
    };
    let first: Vec<i8> = shown.iter().map(|r| sign(&r[0])).collect();
    let changes = first.windows(2).filter(|w| w[0] != w[1]).count();
    let rendered = shown
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let power = n - i;
            RouthRow {
                power,
                entries: r.iter().take(power / 2 + 1).map(render_integer).collect(),
                first_sign: sign(&r[0]),
            }
        })
        .collect();
    Some(RouthTable {
        rows: rendered,
        events: Vec::new(),
        right_half_plane_roots: changes,
        imaginary_axis_roots: 0,
        multiple_imaginary_axis_root: false,
        class: if changes > 0 {
            HurwitzClass::NotHurwitz
        } else {
            HurwitzClass::StrictlyHurwitz
        },
        interlacing: None,
    })
}

/// The largest integer, in bits, that a Routh row shows in full (about 300 decimal digits).
pub const ROUTH_EXACT_DISPLAY_BITS: u64 = 1024;

/// An integer entry of the array as text: in full up to [`ROUTH_EXACT_DISPLAY_BITS`], beyond
/// that as `~d.ddddde+E (N bits)`. The signs, and so the verdict, are always exact; only the
/// display of entries with hundreds of digits is abridged (converting them to decimal would
/// cost more than computing the whole array).
fn render_integer(c: &num_bigint::BigInt) -> String {
    let bits = c.bits();
    if bits <= ROUTH_EXACT_DISPLAY_BITS {
        return c.to_string();
    }
    // The leading 64 bits give the mantissa: |c| = top * 2^shift with top < 2^64.
    let shift = bits - 64;
    let top = (c.magnitude() >> shift)
        .iter_u64_digits()
        .next()
        .unwrap_or(0) as f64;
    let log10 = top.log10() + shift as f64 * std::f64::consts::LOG10_2;
    let exponent = log10.floor();
    let mantissa = 10f64.powf(log10 - exponent);
    let sign = if c.is_negative() { "-" } else { "" };
    format!("~{sign}{mantissa:.5}e+{exponent:.0} ({bits} bits)")
}

/// The array with exact rational entries and both special cases.
fn general_routh(p: Vec<Rational>) -> Result<RouthTable, RouthError> {
    let n = p.len() - 1;
    // Roots at the origin are imaginary-axis roots; the array of p / s^z handles the rest, but the
    // textbook array of p itself would meet a zero row at the bottom. Build it on p as given and
    // count the origin separately through the auxiliary-polynomial route.
    let desc: Vec<Rational> = p.iter().rev().cloned().collect();
    let width = n / 2 + 1;
    let row_of = |start: usize| -> Vec<EpsValue> {
        (0..width)
            .map(|j| {
                desc.get(start + 2 * j)
                    .cloned()
                    .map(EpsValue::constant)
                    .unwrap_or_else(|| EpsValue::constant(Rational::zero()))
            })
            .collect()
    };
    let mut rows: Vec<Vec<EpsValue>> = vec![row_of(0)];
    if n >= 1 {
        rows.push(row_of(1));
    }
    let mut events = Vec::new();
    let mut auxiliaries: Vec<Vec<Rational>> = Vec::new();
    let mut k = 1;
    while k <= n {
        // Check the row of s^(n - k) for the special cases.
        let power = n - k;
        if rows[k].iter().all(|e| e.is_zero()) {
            // Auxiliary polynomial from the row above (power + 1), as constants; after an eps
            // substitution its entries could depend on eps, in which case take the eps -> 0 value.
            let above = &rows[k - 1];
            let m = power + 1;
            let mut aux = vec![Rational::zero(); m + 1];
            for (j, e) in above.iter().enumerate() {
                if 2 * j > m {
                    break;
                }
                aux[m - 2 * j] = limit_value(e);
            }
            let derivative: Vec<EpsValue> = (0..width)
                .map(|j| {
                    if 2 * j < m {
                        let deg = m - 2 * j;
                        EpsValue::constant(&aux[deg] * Rational::from_integer(deg.into()))
                    } else {
                        EpsValue::constant(Rational::zero())
                    }
                })
                .collect();
            events.push(RouthEvent::RowOfZeros {
                power,
                auxiliary: aux.iter().map(|c| c.to_string()).collect(),
            });
            auxiliaries.push(aux);
            rows[k] = derivative;
        }
        if rows[k][0].is_zero() {
            events.push(RouthEvent::ZeroPivot { power });
            rows[k][0] = EpsValue::eps();
        }
        if k == n {
            break;
        }
        let (r0, r1) = (&rows[k - 1], &rows[k]);
        let next: Vec<EpsValue> = (0..width)
            .map(|j| {
                let a = r0
                    .get(j + 1)
                    .cloned()
                    .unwrap_or_else(|| EpsValue::constant(Rational::zero()));
                let b = r1
                    .get(j + 1)
                    .cloned()
                    .unwrap_or_else(|| EpsValue::constant(Rational::zero()));
                a.sub(&r0[0].mul(&b).div(&r1[0]))
            })
            .collect();
        rows.push(next);
        k += 1;
    }
    // With n = 0 there is one row and no special case.
    let first_signs: Vec<i8> = rows.iter().map(|r| r[0].sign()).collect();
    let mut changes = 0;
    for w in first_signs.windows(2) {
        if w[0] != 0 && w[1] != 0 && w[0] != w[1] {
            changes += 1;
        }
    }
    // Imaginary-axis roots: those of the first auxiliary polynomial on the axis.
    let (jw, multiple) = match auxiliaries.first() {
        None => (0, false),
        Some(aux) => imaginary_axis_roots(aux),
    };
    let class = if changes > 0 || multiple {
        HurwitzClass::NotHurwitz
    } else if jw > 0 {
        HurwitzClass::Hurwitz
    } else {
        HurwitzClass::StrictlyHurwitz
    };
    let rendered = rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let power = n - i;
            let len = power / 2 + 1;
            RouthRow {
                power,
                entries: r.iter().take(len).map(|e| e.render()).collect(),
                first_sign: r[0].sign(),
            }
        })
        .collect();
    Ok(RouthTable {
        rows: rendered,
        events,
        right_half_plane_roots: changes,
        imaginary_axis_roots: jw,
        multiple_imaginary_axis_root: multiple,
        class,
        interlacing: None,
    })
}

/// The value of an entry as `eps -> 0` (its constant term if it is a polynomial in `eps`).
fn limit_value(e: &EpsValue) -> Rational {
    if let Some(c) = e.constant_value() {
        return c;
    }
    let lowest_den = e.den.iter().position(|c| !c.is_zero()).unwrap_or(0);
    if lowest_den == 0 {
        e.num.first().cloned().unwrap_or_else(Rational::zero) / &e.den[0]
    } else {
        Rational::zero()
    }
}

/// The number of imaginary-axis roots of an even or odd polynomial `A(s) = s^e alpha(s^2)`
/// (ascending), with multiplicity, and whether one of them is multiple.
pub fn imaginary_axis_roots(aux: &[Rational]) -> (usize, bool) {
    let aux = trim_r(aux.to_vec());
    let e = aux.iter().take_while(|c| c.is_zero()).count();
    // alpha(y) with A(s) = s^e alpha(s^2) (the odd/even structure makes this exact).
    let alpha: Vec<Rational> = aux[e..].iter().step_by(2).cloned().collect();
    // Roots y = -w^2 < 0 of alpha are positive roots of alpha(-y).
    let reflected: Vec<Rational> = alpha
        .iter()
        .enumerate()
        .map(|(k, c)| if k % 2 == 1 { -c.clone() } else { c.clone() })
        .collect();
    let ints = realroot::integer_primitive(&reflected);
    let roots = realroot::positive_roots(&ints);
    let count: usize = e + 2 * roots.iter().map(|r| r.multiplicity).sum::<usize>();
    let multiple = e > 1 || roots.iter().any(|r| r.multiplicity > 1);
    (count, multiple)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    fn ascending(v: &[i64]) -> Vec<Rational> {
        v.iter().map(|&c| rat(c)).collect()
    }

    /// Ascending coefficients of a product of ascending factors.
    fn product(factors: &[Vec<i64>]) -> Vec<Rational> {
        let mut acc = vec![rat(1)];
        for f in factors {
            acc = mul_r(&acc, &ascending(f));
        }
        acc
    }

    #[test]
    fn hermite_biehler_agrees_with_routh() {
        let mut seed = 17u64;
        let mut next = |m: u64| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(7);
            (seed >> 33) % m
        };
        let (mut hurwitz, mut other) = (0, 0);
        for case in 0..400 {
            // Half the cases are products of stable factors (s + a), (s^2 + b s + c); the
            // others perturb one coefficient or flip the sign of one factor's damping.
            let mut factors: Vec<Vec<i64>> = Vec::new();
            let k = 1 + next(6) as usize;
            for _ in 0..k {
                if next(2) == 0 {
                    factors.push(vec![1 + next(9) as i64, 1]);
                } else {
                    factors.push(vec![1 + next(20) as i64, 1 + next(6) as i64, 1]);
                }
            }
            if case % 2 == 1 {
                let f = next(factors.len() as u64) as usize;
                let last = factors[f].len() - 2;
                factors[f][last] = -factors[f][last] + next(3) as i64 - 1;
            }
            let p = product(&factors);
            let ints = realroot::integer_primitive(&p);
            let hb = hermite_biehler(&ints);
            let table = routh_array(&p).unwrap();
            assert_eq!(
                hb.is_some(),
                table.class == HurwitzClass::StrictlyHurwitz,
                "{p:?}: {hb:?} vs {:?}",
                table.class
            );
            if hb.is_some() {
                hurwitz += 1;
            } else {
                other += 1;
            }
        }
        assert!(hurwitz > 100 && other > 100, "{hurwitz} {other}");
    }

    #[test]
    fn hurwitz_test_certifies_high_degrees_by_interlacing() {
        // (s + 1)^2 (s^2 + s + 3)^4 (s + 2)^3 ... of degree 20: strictly Hurwitz.
        let mut f: Vec<Vec<i64>> = vec![vec![1, 1], vec![1, 1], vec![2, 1], vec![2, 1], vec![2, 1]];
        for c in [3, 4, 5, 6, 7, 8, 9] {
            f.push(vec![c, 1, 1]);
        }
        f.push(vec![5, 1]);
        let p = product(&f);
        assert_eq!(p.len() - 1, 20);
        let t = hurwitz_test(&p).unwrap();
        assert!(t.is_strictly_hurwitz());
        let il = t.interlacing.expect("the interlacing certificate");
        assert_eq!((il.even_part_roots.len(), il.odd_part_roots.len()), (10, 9));
        // One unstable factor: the array decides and counts two right-half-plane roots.
        f[5] = vec![3, -1, 1];
        let t = hurwitz_test(&product(&f)).unwrap();
        assert!(t.interlacing.is_none());
        assert_eq!(t.right_half_plane_roots, 2);
        assert_eq!(t.class, HurwitzClass::NotHurwitz);
    }

    #[test]
    fn huge_entries_are_abridged_exactly_signed() {
        let big = num_bigint::BigInt::from(1) << 2000usize;
        assert_eq!(render_integer(&big), "~1.14813e+602 (2001 bits)");
        assert_eq!(render_integer(&-big), "~-1.14813e+602 (2001 bits)");
        assert_eq!(render_integer(&num_bigint::BigInt::from(-42)), "-42");
    }

    #[test]
    fn subresultant_rows_agree_with_content_rows() {
        // Both integer schemes give positive multiples of the textbook rows: equal signs.
        let mut seed = 5u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
            ((seed >> 33) % 19) as i64 - 9
        };
        for degree in 2..=14 {
            for _ in 0..20 {
                let p: Vec<Rational> = (0..=degree)
                    .map(|_| match next() {
                        0 => rat(1),
                        c => rat(c),
                    })
                    .collect();
                let a = integer_routh_with(&p, true);
                let b = integer_routh_with(&p, false);
                assert_eq!(a.is_some(), b.is_some(), "{p:?}");
                if let (Some(a), Some(b)) = (a, b) {
                    let sa: Vec<i8> = a.rows.iter().map(|r| r.first_sign).collect();
                    let sb: Vec<i8> = b.rows.iter().map(|r| r.first_sign).collect();
                    assert_eq!(sa, sb, "{p:?}");
                    assert_eq!(a.right_half_plane_roots, b.right_half_plane_roots);
                }
            }
        }
    }

    #[test]
    fn argument_principle_agrees_with_the_array() {
        // Products of (s + a), (s - a) and (s^2 + b s + c) factors, with and without special
        // cases of the array; no root on the imaginary axis.
        let cases: Vec<Vec<Vec<i64>>> = vec![
            vec![vec![1, 1]],
            vec![vec![-1, 1]],
            vec![vec![2, 3, 1]],
            vec![vec![1, 1], vec![-2, 1], vec![5, -1, 1]],
            vec![vec![1, 1, 0, 0, 0, 1]],
            vec![vec![1, 1, 0, 0, 0, 0, 0, 0, 1]],
            vec![
                vec![3, 1],
                vec![-1, 1],
                vec![-1, 1],
                vec![2, 1, 1],
                vec![2, -1, 1],
            ],
            vec![vec![1, 0, 1, 0, 1, 1]],
        ];
        for factors in cases {
            let p = product(&factors);
            let fast = argument_count(&p).expect("no imaginary-axis root");
            let array = general_routh(p.clone()).unwrap();
            assert_eq!(
                fast.right_half_plane_roots, array.right_half_plane_roots,
                "{factors:?}"
            );
            assert_eq!(fast.class, array.class, "{factors:?}");
        }
        // s^18 + s + 1: the count of a numerical root finder.
        let p = ascending(&[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]);
        let roots = crate::poly::roots(&crate::poly::Poly::from_ascending(
            p.iter().map(crate::number::Scalar::to_f64).collect(),
        ));
        let rhp = roots.iter().filter(|z| z.re > 0.0).count();
        assert_eq!(argument_count(&p).unwrap().right_half_plane_roots, rhp);
        // An imaginary-axis root is left to the array.
        assert!(argument_count(&product(&[vec![1, 0, 1], vec![1, 1]])).is_none());
        assert!(argument_count(&ascending(&[0, 1, 1])).is_none());
    }

    #[test]
    fn strictly_hurwitz_cubic() {
        // (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6.
        let t = routh_array(&ascending(&[6, 11, 6, 1])).unwrap();
        assert_eq!(t.class, HurwitzClass::StrictlyHurwitz);
        assert_eq!(t.rows.len(), 4);
        // The textbook s^1 row is [10]; the integer array shows a positive multiple of it (the
        // subresultant row 6 (6 * 11 - 1 * 6) = 360, shown divided by its content).
        assert_eq!(t.rows[2].entries, vec!["1".to_string()]);
        assert!(t.rows.iter().all(|r| r.first_sign == 1));
        assert!(t.events.is_empty());
    }

    #[test]
    fn counts_right_half_plane_roots() {
        // (s - 1)(s - 2)(s + 3) = s^3 - 7 s + 6: two sign changes.
        let t = routh_array(&ascending(&[6, -7, 0, 1])).unwrap();
        assert_eq!(t.right_half_plane_roots, 2);
        assert_eq!(t.class, HurwitzClass::NotHurwitz);
    }

    #[test]
    fn row_of_zeros_gives_imaginary_axis_roots() {
        // (s + 1)(s^2 + 4) = s^3 + s^2 + 4 s + 4.
        let t = routh_array(&ascending(&[4, 4, 1, 1])).unwrap();
        assert_eq!(t.right_half_plane_roots, 0);
        assert_eq!(t.imaginary_axis_roots, 2);
        assert_eq!(t.class, HurwitzClass::Hurwitz);
        assert!(matches!(
            t.events[0],
            RouthEvent::RowOfZeros { power: 1, .. }
        ));
        // (s^2 + 1)^2 is not Hurwitz: a double root on the axis.
        let t = routh_array(&ascending(&[1, 0, 2, 0, 1])).unwrap();
        assert_eq!(t.right_half_plane_roots, 0);
        assert!(t.multiple_imaginary_axis_root);
        assert_eq!(t.class, HurwitzClass::NotHurwitz);
        // s^4 - 1 = (s - 1)(s + 1)(s^2 + 1): one RHP root, two on the axis.
        let t = routh_array(&ascending(&[-1, 0, 0, 0, 1])).unwrap();
        assert_eq!(t.right_half_plane_roots, 1);
        assert_eq!(t.imaginary_axis_roots, 2);
    }

    #[test]
    fn zero_pivot_uses_epsilon() {
        // s^4 + s^3 + 2 s^2 + 2 s + 3: the s^2 row starts with 0; two RHP roots.
        let t = routh_array(&ascending(&[3, 2, 2, 1, 1])).unwrap();
        assert!(t
            .events
            .iter()
            .any(|e| matches!(e, RouthEvent::ZeroPivot { power: 2 })));
        assert_eq!(t.right_half_plane_roots, 2);
        // s^4 + 1 has roots at angles 45, 135, 225, 315 degrees: two in the RHP; a row of zeros
        // then a zero pivot.
        let t = routh_array(&ascending(&[1, 0, 0, 0, 1])).unwrap();
        assert_eq!(t.right_half_plane_roots, 2);
        assert_eq!(t.imaginary_axis_roots, 0);
    }

    #[test]
    fn roots_at_the_origin() {
        // s (s + 1) = s^2 + s: the s^0 row is zero; the origin is an imaginary-axis root.
        let t = routh_array(&ascending(&[0, 1, 1])).unwrap();
        assert_eq!(t.imaginary_axis_roots, 1);
        assert_eq!(t.class, HurwitzClass::Hurwitz);
        // s^2 (s + 1): a double root at the origin.
        let t = routh_array(&ascending(&[0, 0, 1, 1])).unwrap();
        assert_eq!(t.class, HurwitzClass::NotHurwitz);
    }
}
