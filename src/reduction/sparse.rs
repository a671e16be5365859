//! Sparse state matrices: triplets, Matrix Market text, and the sparse state-space type (`f64`).
//!
//! Models from finite elements or long bond graphs have thousands of states and a sparse `A`
//! (a few entries a row), with dense, thin `B` (n x m) and `C` (p x n). A [`SparseStateSpace`]
//! holds `A` as a compressed-column matrix of faer (duplicates summed) and `B`, `C`, `D` dense.
//! It is reduced by [`super::lradi`] without ever forming a dense n x n matrix.
//!
//! Input forms:
//! - triplets `(i, j, value)` with zero-based indices ([`SparseMatrix::from_triplets`]), the
//!   `"A": {"n": N, "triplets": [[i, j, v], ...]}` form of `cauer reduce --ss`;
//! - Matrix Market coordinate files ([`parse_matrix_market`], a pure function of the text):
//!   the banner `%%MatrixMarket matrix coordinate real general` (or `integer`, or `symmetric`,
//!   whose lower triangle is mirrored; `skew-symmetric` is mirrored with a sign), comment lines
//!   starting with `%`, the size line `rows cols entries`, then one-based `i j value` lines.
//!   The `array` (dense, column-major) format is accepted as well.
//!
//! # References
//! - R. F. Boisvert, R. Pozo, K. Remington, "The Matrix Market exchange formats: initial
//!   design", NIST IR 5935 (1996).

use super::state_space::StateSpace;
use super::ReductionError;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;

/// A square sparse matrix as checked triplets (zero-based, duplicates allowed and summed).
#[derive(Debug, Clone, PartialEq)]
pub struct SparseMatrix {
    /// The order.
    pub n: usize,
    /// The entries `(row, column, value)`.
    pub triplets: Vec<(usize, usize, f64)>,
}

impl SparseMatrix {
    /// Checks the indices and values of triplets of an `n x n` matrix.
    pub fn from_triplets(
        n: usize,
        triplets: Vec<(usize, usize, f64)>,
    ) -> Result<Self, ReductionError> {
        for &(i, j, v) in &triplets {
            if i >= n || j >= n {
                return Err(ReductionError::SparseIndex { row: i, col: j, n });
            }
            if !v.is_finite() {
                return Err(ReductionError::NonFinite { what: "A" });
            }
        }
        Ok(Self { n, triplets })
    }

    /// The compressed-column form (duplicates summed).
    pub fn to_csc(&self) -> Result<SparseColMat<usize, f64>, ReductionError> {
        let t: Vec<Triplet<usize, usize, f64>> = self
            .triplets
            .iter()
            .map(|&(i, j, v)| Triplet::new(i, j, v))
            .collect();
        SparseColMat::try_new_from_triplets(self.n, self.n, &t).map_err(|_| {
            ReductionError::Factorization {
                what: "sparse assembly",
            }
        })
    }

    /// The dense matrix (for small systems and comparisons).
    pub fn to_dense(&self) -> Mat<f64> {
        let mut a = Mat::zeros(self.n, self.n);
        for &(i, j, v) in &self.triplets {
            a[(i, j)] += v;
        }
        a
    }
}

/// Parses a Matrix Market file's text into a square [`SparseMatrix`].
pub fn parse_matrix_market(text: &str) -> Result<SparseMatrix, ReductionError> {
    let err = |line: usize, message: &str| ReductionError::MatrixMarket {
        line,
        message: message.to_string(),
    };
    let mut lines = text.lines().enumerate();
    let (_, banner) = lines.next().ok_or_else(|| err(1, "empty file"))?;
    let words: Vec<String> = banner
        .split_whitespace()
        .map(|w| w.to_ascii_lowercase())
        .collect();
    if words.len() < 5 || words[0] != "%%matrixmarket" || words[1] != "matrix" {
        return Err(err(
            1,
            "expected the banner %%MatrixMarket matrix <format> <field> <symmetry>",
        ));
    }
    let coordinate = match words[2].as_str() {
        "coordinate" => true,
        "array" => false,
        _ => return Err(err(1, "the format must be coordinate or array")),
    };
    if !matches!(words[3].as_str(), "real" | "integer" | "double") {
        return Err(err(1, "the field must be real or integer"));
    }
    let sym = match words[4].as_str() {
        "general" => 0,
        "symmetric" => 1,
        "skew-symmetric" => -1,
        _ => {
            return Err(err(
                1,
                "the symmetry must be general, symmetric or skew-symmetric",
            ))
        }
    };
    let mut data = lines.filter(|(_, l)| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('%')
    });
    let (size_no, size_line) = data.next().ok_or_else(|| err(2, "missing the size line"))?;
    let size: Vec<usize> = size_line
        .split_whitespace()
        .map(|w| w.parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|_| err(size_no + 1, "the size line must hold integers"))?;
    let (rows, cols) = match size.as_slice() {
        [r, c, _] if coordinate => (*r, *c),
        [r, c] if !coordinate => (*r, *c),
        _ => return Err(err(size_no + 1, "malformed size line")),
    };
    if rows != cols {
        return Err(ReductionError::DimensionMismatch {
            what: "A",
            expected: (rows, rows),
            found: (rows, cols),
        });
    }
    let n = rows;
    let mut triplets = Vec::new();
    if coordinate {
        let nnz = size[2];
        triplets.reserve(nnz * if sym != 0 { 2 } else { 1 });
        let mut count = 0;
        for (no, line) in data {
            let mut it = line.split_whitespace();
            let (Some(i), Some(j), Some(v)) = (it.next(), it.next(), it.next()) else {
                return Err(err(no + 1, "expected `row column value`"));
            };
            let i: usize = i
                .parse()
                .map_err(|_| err(no + 1, "the row index is not an integer"))?;
            let j: usize = j
                .parse()
                .map_err(|_| err(no + 1, "the column index is not an integer"))?;
            let v: f64 = v
                .parse()
                .map_err(|_| err(no + 1, "the value is not a number"))?;
            if i == 0 || j == 0 || i > n || j > n {
                return Err(ReductionError::SparseIndex {
                    row: i.wrapping_sub(1),
                    col: j.wrapping_sub(1),
                    n,
                });
            }
            if !v.is_finite() {
                return Err(ReductionError::NonFinite { what: "A" });
            }
            triplets.push((i - 1, j - 1, v));
            if sym != 0 && i != j {
                triplets.push((j - 1, i - 1, sym as f64 * v));
            }
            count += 1;
        }
        if count != nnz {
            return Err(err(
                size_no + 1,
                &format!("the size line announces {nnz} entries, the file holds {count}"),
            ));
        }
    } else {
        let mut k = 0usize;
        for (no, line) in data {
            for w in line.split_whitespace() {
                let v: f64 = w
                    .parse()
                    .map_err(|_| err(no + 1, "the value is not a number"))?;
                if !v.is_finite() {
                    return Err(ReductionError::NonFinite { what: "A" });
                }
                if k >= n * n {
                    return Err(err(no + 1, "more values than rows x columns"));
                }
                if v != 0.0 {
                    triplets.push((k % n, k / n, v));
                }
                k += 1;
            }
        }
        if k != n * n {
            return Err(err(0, "fewer values than rows x columns"));
        }
    }
    Ok(SparseMatrix { n, triplets })
}

/// A state-space system with a sparse `A` and dense `B`, `C`, `D`.
#[derive(Debug, Clone)]
#[allow(non_snake_case)]
pub struct SparseStateSpace {
    /// The state matrix, compressed columns.
    pub A: SparseColMat<usize, f64>,
    /// Input matrix, n x m.
    pub B: Mat<f64>,
    /// Output matrix, p x n.
    pub C: Mat<f64>,
    /// Feedthrough, p x m.
    pub D: Mat<f64>,
}

impl SparseStateSpace {
    /// Builds the system after checking shapes and finiteness.
    #[allow(non_snake_case)]
    pub fn new(
        A: &SparseMatrix,
        B: Mat<f64>,
        C: Mat<f64>,
        D: Mat<f64>,
    ) -> Result<Self, ReductionError> {
        let n = A.n;
        // Reuse the dense checks on B, C, D with an empty A of the right order.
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
        let m = B.ncols();
        check("B", &B, n, m)?;
        let p = C.nrows();
        check("C", &C, p, n)?;
        check("D", &D, p, m)?;
        Ok(Self {
            A: A.to_csc()?,
            B,
            C,
            D,
        })
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.A.nrows()
    }

    /// The dense system (for small orders and comparisons).
    pub fn to_dense(&self) -> StateSpace {
        StateSpace {
            A: self.A.to_dense(),
            B: self.B.clone(),
            C: self.C.clone(),
            D: self.D.clone(),
        }
    }
}

/// The RC line of the benchmarks: `n` nodes, a unit capacitor from each node to ground, unit
/// resistors between neighbouring nodes and from the last node to ground; current in and
/// voltage out at node 0. With `v` the node voltages, `v' = A v + e_0 u`, `y = v_0`, and `A` is
/// minus the (tridiagonal, positive definite) conductance matrix. The impedance seen at node 0
/// is positive real, with `D = 0`.
pub fn rc_line(n: usize) -> SparseStateSpace {
    let mut t = Vec::with_capacity(3 * n);
    for i in 0..n {
        let deg = usize::from(i > 0) + usize::from(i + 1 < n) + usize::from(i + 1 == n);
        t.push((i, i, -(deg as f64)));
        if i + 1 < n {
            t.push((i, i + 1, 1.0));
            t.push((i + 1, i, 1.0));
        }
    }
    let a = SparseMatrix { n, triplets: t };
    let b = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
    let c = Mat::from_fn(1, n, |_, j| if j == 0 { 1.0 } else { 0.0 });
    SparseStateSpace::new(&a, b, c, Mat::zeros(1, 1)).expect("the RC line is well formed")
}

/// Matrix Market text of a sparse matrix (coordinate, real, general; one-based indices, floats
/// in shortest round-trip form).
pub fn to_matrix_market(a: &SparseMatrix) -> String {
    let mut out = String::with_capacity(32 * a.triplets.len() + 64);
    out.push_str("%%MatrixMarket matrix coordinate real general\n");
    out.push_str(&format!("{} {} {}\n", a.n, a.n, a.triplets.len()));
    for &(i, j, v) in &a.triplets {
        out.push_str(&format!("{} {} {v:?}\n", i + 1, j + 1));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrix_market_coordinate_symmetric_and_errors() {
        let text = "%%MatrixMarket matrix coordinate real symmetric\n% a comment\n3 3 4\n1 1 -2\n2 1 1\n2 2 -2\n3 3 -1.5e0\n";
        let a = parse_matrix_market(text).unwrap();
        let d = a.to_dense();
        assert_eq!(d[(0, 1)], 1.0);
        assert_eq!(d[(1, 0)], 1.0);
        assert_eq!(d[(2, 2)], -1.5);
        assert_eq!(a.triplets.len(), 5);
        let bad = "%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1.0\n";
        assert!(matches!(
            parse_matrix_market(bad),
            Err(ReductionError::SparseIndex { .. })
        ));
        let bad = "%%MatrixMarket matrix coordinate real general\n2 3 0\n";
        assert!(matches!(
            parse_matrix_market(bad),
            Err(ReductionError::DimensionMismatch { .. })
        ));
        let bad = "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1.0\n";
        let e = parse_matrix_market(bad).unwrap_err();
        assert!(e.to_string().contains("announces 2"), "{e}");
        let bad = "%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 nan\n";
        assert!(matches!(
            parse_matrix_market(bad),
            Err(ReductionError::NonFinite { .. })
        ));
        let dense = "%%MatrixMarket matrix array real general\n2 2\n1\n2\n3\n4\n";
        let d = parse_matrix_market(dense).unwrap().to_dense();
        assert_eq!((d[(1, 0)], d[(0, 1)]), (2.0, 3.0));
    }

    #[test]
    fn matrix_market_round_trip() {
        let a = SparseMatrix::from_triplets(3, vec![(0, 0, -1.0 / 3.0), (2, 1, 1e-300)]).unwrap();
        let b = parse_matrix_market(&to_matrix_market(&a)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn triplets_are_checked_and_summed() {
        assert!(matches!(
            SparseMatrix::from_triplets(2, vec![(0, 2, 1.0)]),
            Err(ReductionError::SparseIndex { .. })
        ));
        let a =
            SparseMatrix::from_triplets(2, vec![(0, 0, 1.0), (0, 0, 2.0), (1, 0, -1.0)]).unwrap();
        let csc = a.to_csc().unwrap();
        assert_eq!(csc.to_dense()[(0, 0)], 3.0);
    }
}
