//! State-space systems and their conversion to and from transfer functions (`f64`).
//!
//! A [`StateSpace`] holds `A` (n x n), `B` (n x m), `C` (p x n) and `D` (p x m) with
//!
//! $$
//! G(s) = C (sI - A)^{-1} B + D.
//! $$
//!
//! A scalar transfer function `G = N/D` (coefficients in **descending** powers of `s`) is split
//! by polynomial division into a polynomial part `P(s)` with `P(0) = 0`, a constant `d` and a
//! strictly proper remainder `r(s)/a(s)` with `a` monic:
//!
//! $$
//! G(s) = P(s) + d + \frac{c_1 s^{n-1} + \dots + c_n}{s^n + a_1 s^{n-1} + \dots + a_n}.
//! $$
//!
//! The polynomial part is kept aside: an impedance with an inductor, `L s`, is improper and has
//! no state-space realization, and it must be added back after the reduction. The proper part is
//! realized in the controllable companion form, the report's eq. 51:
//!
//! $$
//! A = \begin{bmatrix} -a_1 & -a_2 & \cdots & -a_n \\\\ 1 & 0 & & \\\\ & \ddots & \ddots & \\\\
//! & & 1 & 0 \end{bmatrix}, \quad B = e_1, \quad C = [c_1, \dots, c_n], \quad D = d,
//! $$
//!
//! or in the observable companion form, its transpose `(A^T, C^T, B^T, D)`.
//! The way back, for a SISO system, uses `det(sI - A + BC) = det(sI - A) (1 + C (sI-A)^{-1} B)`,
//! so that the numerator is `det(sI - A + BC) - det(sI - A) + D det(sI - A)`; both characteristic
//! polynomials come from the eigenvalues of faer.
//!
//! # References
//! - T. Kailath, "Linear Systems", Prentice-Hall (1980), section 2.1 (companion forms).

use super::schur::eigenvalues;
use super::ReductionError;
use faer::{c64, Mat};

/// A continuous-time linear system `x' = A x + B u`, `y = C x + D u` in `f64`.
#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct StateSpace {
    /// State matrix, n x n.
    pub A: Mat<f64>,
    /// Input matrix, n x m.
    pub B: Mat<f64>,
    /// Output matrix, p x n.
    pub C: Mat<f64>,
    /// Feedthrough matrix, p x m.
    pub D: Mat<f64>,
}

impl serde::Serialize for StateSpace {
    /// The four matrices as row-major nested arrays `{"A", "B", "C", "D"}` (the `--ss` format).
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("StateSpace", 4)?;
        st.serialize_field("A", &Self::rows_of(&self.A))?;
        st.serialize_field("B", &Self::rows_of(&self.B))?;
        st.serialize_field("C", &Self::rows_of(&self.C))?;
        st.serialize_field("D", &Self::rows_of(&self.D))?;
        st.end()
    }
}

/// Which companion form [`StateSpace::from_transfer_function_in`] builds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompanionForm {
    /// `B = e_1`, the characteristic coefficients in the first row of `A` (the report's eq. 51).
    Controllable,
    /// The transpose of the controllable form: `C = e_1^T`.
    Observable,
}

/// Removes leading (highest-power) zeros of a descending coefficient list.
fn trim_descending(p: &[f64]) -> &[f64] {
    let first = p.iter().position(|&x| x != 0.0).unwrap_or(p.len());
    &p[first..]
}

/// Divides `num` by `den` (both descending, `den` non-zero with a non-zero leading
/// coefficient), returning quotient and remainder (descending, remainder of length `deg den`).
pub(crate) fn poly_div_descending(num: &[f64], den: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = den.len() - 1;
    if num.len() <= n {
        let mut r = vec![0.0; n - num.len()];
        r.extend_from_slice(num);
        return (vec![0.0], r);
    }
    let mut rem = num.to_vec();
    let qlen = num.len() - n;
    let mut q = vec![0.0; qlen];
    for i in 0..qlen {
        let c = rem[i] / den[0];
        q[i] = c;
        for (j, &dj) in den.iter().enumerate() {
            rem[i + j] -= c * dj;
        }
    }
    (q, rem[qlen..].to_vec())
}

/// Multiplies out `prod (s - lambda_i)` from eigenvalues (descending, real parts kept).
pub(crate) fn poly_from_roots(roots: &[c64]) -> Vec<f64> {
    let mut p: Vec<c64> = vec![c64::new(1.0, 0.0)];
    for &r in roots {
        let mut next = vec![c64::new(0.0, 0.0); p.len() + 1];
        for (i, &c) in p.iter().enumerate() {
            next[i] += c;
            next[i + 1] -= c * r;
        }
        p = next;
    }
    p.into_iter().map(|c| c.re).collect()
}

impl StateSpace {
    /// Builds a system after checking the shapes and that every entry is finite.
    #[allow(non_snake_case)]
    pub fn new(A: Mat<f64>, B: Mat<f64>, C: Mat<f64>, D: Mat<f64>) -> Result<Self, ReductionError> {
        let n = A.nrows();
        let check = |what, m: &Mat<f64>, r, c| {
            if m.nrows() != r || m.ncols() != c {
                Err(ReductionError::DimensionMismatch {
                    what,
                    expected: (r, c),
                    found: (m.nrows(), m.ncols()),
                })
            } else if (0..m.ncols()).any(|j| (0..m.nrows()).any(|i| !m[(i, j)].is_finite())) {
                Err(ReductionError::NonFinite { what })
            } else {
                Ok(())
            }
        };
        check("A", &A, n, n)?;
        let m = B.ncols();
        check("B", &B, n, m)?;
        let p = C.nrows();
        check("C", &C, p, n)?;
        check("D", &D, p, m)?;
        Ok(Self { A, B, C, D })
    }

    /// Builds a system from row-major nested vectors (the CLI's JSON form).
    pub fn from_rows(
        a: &[Vec<f64>],
        b: &[Vec<f64>],
        c: &[Vec<f64>],
        d: &[Vec<f64>],
    ) -> Result<Self, ReductionError> {
        fn to_mat(
            what: &'static str,
            rows: &[Vec<f64>],
            ncols_hint: usize,
        ) -> Result<Mat<f64>, ReductionError> {
            let nr = rows.len();
            let nc = rows.first().map_or(ncols_hint, |r| r.len());
            if let Some(bad) = rows.iter().find(|r| r.len() != nc) {
                return Err(ReductionError::DimensionMismatch {
                    what,
                    expected: (nr, nc),
                    found: (nr, bad.len()),
                });
            }
            Ok(Mat::from_fn(nr, nc, |i, j| rows[i][j]))
        }
        let a = to_mat("A", a, 0)?;
        let b = to_mat("B", b, 0)?;
        let c = to_mat("C", c, a.nrows())?;
        let d = to_mat("D", d, b.ncols())?;
        // A system without states may give B and C as empty lists: fix their shapes from D.
        let b = if a.nrows() == 0 {
            Mat::zeros(0, d.ncols())
        } else {
            b
        };
        let c = if a.nrows() == 0 {
            Mat::zeros(d.nrows(), 0)
        } else {
            c
        };
        Self::new(a, b, c, d)
    }

    /// Row-major nested vectors of a matrix (for JSON output).
    pub fn rows_of(m: &Mat<f64>) -> Vec<Vec<f64>> {
        (0..m.nrows())
            .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
            .collect()
    }

    /// Number of states n.
    pub fn order(&self) -> usize {
        self.A.nrows()
    }

    /// Number of inputs m.
    pub fn inputs(&self) -> usize {
        self.B.ncols()
    }

    /// Number of outputs p.
    pub fn outputs(&self) -> usize {
        self.C.nrows()
    }

    /// Realizes `num/den` (descending powers of `s`) in the controllable companion form of eq. 51.
    /// Returns the system and the polynomial part `P(s)` (descending, `P(0) = 0`, empty when the
    /// function is proper), so that `num/den = P(s) + C (sI - A)^{-1} B + D`.
    pub fn from_transfer_function(
        num: &[f64],
        den: &[f64],
    ) -> Result<(Self, Vec<f64>), ReductionError> {
        Self::from_transfer_function_in(num, den, CompanionForm::Controllable)
    }

    /// As [`StateSpace::from_transfer_function`], in the chosen companion form.
    pub fn from_transfer_function_in(
        num: &[f64],
        den: &[f64],
        form: CompanionForm,
    ) -> Result<(Self, Vec<f64>), ReductionError> {
        if num.iter().chain(den).any(|x| !x.is_finite()) {
            return Err(ReductionError::NonFinite {
                what: "transfer function",
            });
        }
        let den = trim_descending(den);
        if den.is_empty() {
            return Err(ReductionError::ZeroDenominator);
        }
        let num = trim_descending(num);
        let n = den.len() - 1;
        let (q, r) = poly_div_descending(num, den);
        let lead = den[0];
        // The constant of the quotient is D; the higher powers form the polynomial part.
        let d = *q.last().unwrap_or(&0.0);
        let mut poly_part: Vec<f64> = q[..q.len() - 1].to_vec();
        if !poly_part.is_empty() {
            poly_part.push(0.0);
        }
        let a = Mat::from_fn(n, n, |i, j| {
            if i == 0 {
                -den[j + 1] / lead
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let b = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
        let c = Mat::from_fn(1, n, |_, j| r[j] / lead);
        let d = Mat::from_fn(1, 1, |_, _| d);
        let sys = match form {
            CompanionForm::Controllable => Self {
                A: a,
                B: b,
                C: c,
                D: d,
            },
            CompanionForm::Observable => Self {
                A: a.transpose().to_owned(),
                B: c.transpose().to_owned(),
                C: b.transpose().to_owned(),
                D: d,
            },
        };
        Ok((sys, poly_part))
    }

    /// The transfer function `(num, den)` of a SISO system, descending, `den` monic of degree n.
    pub fn to_transfer_function(&self) -> Result<(Vec<f64>, Vec<f64>), ReductionError> {
        self.require_siso()?;
        let n = self.order();
        let d = self.D[(0, 0)];
        let den = poly_from_roots(&eigenvalues(&self.A)?);
        if n == 0 {
            return Ok((vec![d], den));
        }
        let abc = Mat::from_fn(n, n, |i, j| {
            self.A[(i, j)] - self.B[(i, 0)] * self.C[(0, j)]
        });
        let p = poly_from_roots(&eigenvalues(&abc)?);
        let num = (0..=n).map(|k| p[k] - den[k] + d * den[k]).collect();
        Ok((num, den))
    }

    /// Fails unless the system has one input and one output.
    pub fn require_siso(&self) -> Result<(), ReductionError> {
        if self.inputs() != 1 || self.outputs() != 1 {
            return Err(ReductionError::NotSiso {
                inputs: self.inputs(),
                outputs: self.outputs(),
            });
        }
        Ok(())
    }

    /// The poles (eigenvalues of `A`).
    pub fn poles(&self) -> Result<Vec<c64>, ReductionError> {
        eigenvalues(&self.A)
    }

    /// The frequency response `G(s) = C (sI - A)^{-1} B + D` at a complex point (p x m).
    pub fn eval(&self, s: c64) -> Mat<c64> {
        use faer::prelude::Solve;
        let n = self.order();
        let mut g = Mat::from_fn(self.outputs(), self.inputs(), |i, j| {
            c64::new(self.D[(i, j)], 0.0)
        });
        if n == 0 {
            return g;
        }
        let m = Mat::from_fn(n, n, |i, j| {
            let diag = if i == j { s } else { c64::new(0.0, 0.0) };
            diag - c64::new(self.A[(i, j)], 0.0)
        });
        let b = Mat::from_fn(n, self.inputs(), |i, j| c64::new(self.B[(i, j)], 0.0));
        let x = m.partial_piv_lu().solve(&b);
        for i in 0..self.outputs() {
            for j in 0..self.inputs() {
                let mut acc = c64::new(0.0, 0.0);
                for k in 0..n {
                    acc += c64::new(self.C[(i, k)], 0.0) * x[(k, j)];
                }
                g[(i, j)] += acc;
            }
        }
        g
    }

    /// The SISO response `G(jw)`.
    pub fn eval_jw(&self, w: f64) -> c64 {
        self.eval(c64::new(0.0, w))[(0, 0)]
    }

    /// The DC gain `G(0) = D - C A^{-1} B` (p x m); fails for a pole at `s = 0`.
    pub fn dc_gain(&self) -> Mat<f64> {
        let g = self.eval(c64::new(0.0, 0.0));
        Mat::from_fn(g.nrows(), g.ncols(), |i, j| g[(i, j)].re)
    }

    /// The difference system `G1 - G2` (parallel connection with the sign of `G2` flipped).
    pub fn difference(&self, other: &StateSpace) -> Result<StateSpace, ReductionError> {
        if self.inputs() != other.inputs() || self.outputs() != other.outputs() {
            return Err(ReductionError::DimensionMismatch {
                what: "second system",
                expected: (self.outputs(), self.inputs()),
                found: (other.outputs(), other.inputs()),
            });
        }
        let (n1, n2) = (self.order(), other.order());
        let a = Mat::from_fn(n1 + n2, n1 + n2, |i, j| match (i < n1, j < n1) {
            (true, true) => self.A[(i, j)],
            (false, false) => other.A[(i - n1, j - n1)],
            _ => 0.0,
        });
        let b = Mat::from_fn(n1 + n2, self.inputs(), |i, j| {
            if i < n1 {
                self.B[(i, j)]
            } else {
                other.B[(i - n1, j)]
            }
        });
        let c = Mat::from_fn(self.outputs(), n1 + n2, |i, j| {
            if j < n1 {
                self.C[(i, j)]
            } else {
                -other.C[(i, j - n1)]
            }
        });
        let d = Mat::from_fn(self.outputs(), self.inputs(), |i, j| {
            self.D[(i, j)] - other.D[(i, j)]
        });
        Ok(StateSpace {
            A: a,
            B: b,
            C: c,
            D: d,
        })
    }

    /// Applies the state transformation `x = T z` given `T` and `T^{-1}`:
    /// `(T^{-1} A T, T^{-1} B, C T, D)`.
    pub fn transform(&self, t: &Mat<f64>, t_inv: &Mat<f64>) -> StateSpace {
        StateSpace {
            A: t_inv * &self.A * t,
            B: t_inv * &self.B,
            C: &self.C * t,
            D: self.D.clone(),
        }
    }
}

/// Evaluates a descending polynomial at a complex point (Horner).
pub fn poly_eval(p: &[f64], s: c64) -> c64 {
    p.iter()
        .fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c64::new(c, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

    #[test]
    fn companion_form_matches_report_eq51_structure() {
        // Denominator ((s + 3/5)(s + 5/6))^2 of eq. 44 and 51.
        let den = [1.0, 43.0 / 15.0, 2749.0 / 900.0, 43.0 / 30.0, 0.25];
        let num = [2.0, 1.0, 0.5, 3.0, 1.0];
        let (sys, poly) = StateSpace::from_transfer_function(&num, &den).unwrap();
        assert!(poly.is_empty());
        assert!(
            close(sys.A[(0, 1)], -3.05444, 1e-5),
            "A12 = -2749/900 (errata E3)"
        );
        assert_eq!(sys.A[(1, 0)], 1.0);
        assert_eq!(sys.B[(0, 0)], 1.0);
        assert_eq!(sys.D[(0, 0)], 2.0);
        for w in [0.0, 0.3, 1.0, 7.0] {
            let s = c64::new(0.0, w);
            let want = poly_eval(&num, s) / poly_eval(&den, s);
            let got = sys.eval_jw(w);
            assert!((want - got).norm() < 1e-12 * want.norm());
        }
    }

    #[test]
    fn round_trip_both_forms() {
        let num = [3.0, -1.0, 2.0];
        let den = [2.0, 3.0, 5.0, 1.0];
        for form in [CompanionForm::Controllable, CompanionForm::Observable] {
            let (sys, _) = StateSpace::from_transfer_function_in(&num, &den, form).unwrap();
            let (n2, d2) = sys.to_transfer_function().unwrap();
            let want_num = [0.0, 1.5, -0.5, 1.0];
            let want_den = [1.0, 1.5, 2.5, 0.5];
            for k in 0..4 {
                assert!((n2[k] - want_num[k]).abs() < 1e-12, "{form:?} {n2:?}");
                assert!((d2[k] - want_den[k]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn improper_function_keeps_its_polynomial_part() {
        // Zp = (Jt s^2 + B s + kh)/s = Jt s + B + kh/s.
        let (sys, poly) =
            StateSpace::from_transfer_function(&[23200.0, 226000.0, 88245.05], &[1.0, 0.0])
                .unwrap();
        assert_eq!(poly, vec![23200.0, 0.0]);
        assert_eq!(sys.D[(0, 0)], 226000.0);
        assert_eq!(sys.C[(0, 0)], 88245.05);
        assert_eq!(sys.A[(0, 0)], 0.0);
    }

    #[test]
    fn zero_denominator_is_an_error() {
        assert_eq!(
            StateSpace::from_transfer_function(&[1.0], &[0.0, 0.0]).unwrap_err(),
            ReductionError::ZeroDenominator
        );
    }
}
