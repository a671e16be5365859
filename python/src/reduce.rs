//! `reduce`: balanced truncation (and its variants) of a state-space system given as numpy
//! arrays, or of an exact transfer function (`f64` algorithms, `cauer::reduction`). Each array
//! is read once into the library's matrix (one copy, no text); the GIL is released while the
//! reduction runs.

use crate::errors::{CauerError, ReductionError as PyReductionError};
use crate::function::Function;
use cauer::reduction::balanced::OrderChoice;
use cauer::reduction::reduce::{reduce_report, MeasureOptions, ReduceOptions, ReductionReport};
use cauer::reduction::{reduce_exact_function, ReductionError, ReductionMethod, StateSpace};
use faer::Mat;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use serde_json::json;

/// A reduced model with its Hankel singular values, bound, measured error and verdict.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct Reduction {
    report: ReductionReport,
    /// `cauer reduce --ss`: `"dense"`; of a transfer function: `None`.
    route: Option<&'static str>,
    /// The reduced transfer function's coefficients (descending) of `reduce(f)`.
    function: Option<(Vec<f64>, Vec<f64>)>,
}

fn to_numpy<'py>(py: Python<'py>, m: &Mat<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]).into_pyarray(py)
}

#[pymethods]
impl Reduction {
    /// The method (`balanced`, `match_dc`, `pr_balanced`).
    #[getter]
    fn method(&self) -> &'static str {
        self.report.method.name()
    }

    /// The order of the reduced stable part.
    #[getter]
    fn order(&self) -> usize {
        self.report.order
    }

    /// The order of the minimal realization of the stable part.
    #[getter]
    fn minimal_order(&self) -> usize {
        self.report.minimal_order
    }

    /// The Hankel singular values, descending.
    #[getter]
    fn hsv<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        self.report.hsv.clone().into_pyarray(py)
    }

    /// The a priori error bound.
    #[getter]
    fn error_bound(&self) -> f64 {
        self.report.error_bound
    }

    /// The measured `||G - G_r||_inf` (`None` with `measure=False`).
    #[getter]
    fn hinf_error(&self) -> Option<f64> {
        self.report.hinf_error.as_ref().map(|h| h.value)
    }

    /// The frequency of the measured error's peak (`inf` at infinity).
    #[getter]
    fn hinf_error_omega(&self) -> Option<f64> {
        self.report.hinf_error.as_ref().map(|h| h.omega)
    }

    /// The passivity verdict of the reduced model (`None` when not tested).
    #[getter]
    fn positive_real(&self) -> Option<bool> {
        self.report.passivity.as_ref().map(|p| p.positive_real)
    }

    /// Why passivity was not tested, when it was not.
    #[getter]
    fn passivity_not_tested(&self) -> Option<String> {
        self.report.passivity_not_tested.clone()
    }

    /// The reduced state matrix.
    #[getter(A)]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_numpy(py, &self.report.reduced.A)
    }

    /// The reduced input matrix.
    #[getter(B)]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_numpy(py, &self.report.reduced.B)
    }

    /// The reduced output matrix.
    #[getter(C)]
    fn c<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_numpy(py, &self.report.reduced.C)
    }

    /// The reduced feedthrough matrix.
    #[getter(D)]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_numpy(py, &self.report.reduced.D)
    }

    /// The reduced transfer function's coefficients `(num, den)`, descending (`reduce(f)` only).
    fn coefficients(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        self.function.clone()
    }

    /// The document of `cauer reduce --json`.
    fn to_json(&self) -> PyResult<String> {
        let mut v = serde_json::to_value(&self.report)
            .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))?;
        if let Some(r) = self.route {
            v["route"] = json!(r);
        }
        if let Some((n, d)) = &self.function {
            v["num"] = json!(n);
            v["den"] = json!(d);
        }
        Ok(v.to_string())
    }
}

fn options(
    order: Option<usize>,
    tol: Option<f64>,
    gap: Option<f64>,
    method: &str,
    stable_part: bool,
) -> PyResult<ReduceOptions> {
    let err = |m: String| PyErr::new::<CauerError, _>(m);
    let order = match (order, tol, gap) {
        (Some(r), None, None) => OrderChoice::Fixed(r),
        (None, Some(t), None) => {
            if !(t.is_finite() && t >= 0.0) {
                return Err(err(format!("tol must be a non-negative number, got {t}")));
            }
            OrderChoice::Tolerance(t)
        }
        (None, None, Some(g)) => {
            if !(g.is_finite() && g > 1.0) {
                return Err(err(format!("gap must be a ratio above 1, got {g}")));
            }
            OrderChoice::FirstGap(g)
        }
        (None, None, None) => OrderChoice::LargestGap,
        _ => return Err(err("give one of order, tol and gap".into())),
    };
    let method = ReductionMethod::parse(method.trim())
        .map_err(|e| err(format!("method: {e}")))?
        .value;
    Ok(ReduceOptions {
        order,
        method,
        stable_part_only: stable_part,
    })
}

/// The library's error as an exception, with the CLI's hint for an unstable system.
fn reduction_err(e: ReductionError) -> PyErr {
    let text = match e {
        ReductionError::Unstable { .. }
        | ReductionError::MarginallyStable { .. }
        | ReductionError::NotStable { .. } => {
            format!("{e}; hint: stable_part=True reduces the stable part and keeps the rest")
        }
        e => crate::errors::chain(&e),
    };
    PyErr::new::<PyReductionError, _>(text)
}

fn mat(name: &str, a: &PyReadonlyArray2<'_, f64>) -> PyResult<Mat<f64>> {
    let v = a.as_array();
    let (r, c) = v.dim();
    if r.checked_mul(c).is_none() {
        return Err(PyErr::new::<CauerError, _>(format!("{name}: too large")));
    }
    Ok(Mat::from_fn(r, c, |i, j| v[[i, j]]))
}

/// Reduces the state-space system `(A, B, C, D)` (float64 arrays).
#[pyfunction]
#[pyo3(signature = (a, b, c, d, order = None, tol = None, gap = None, method = "balanced", stable_part = false, measure = true))]
#[allow(clippy::too_many_arguments)]
pub fn reduce_ss(
    py: Python<'_>,
    a: PyReadonlyArray2<'_, f64>,
    b: PyReadonlyArray2<'_, f64>,
    c: PyReadonlyArray2<'_, f64>,
    d: PyReadonlyArray2<'_, f64>,
    order: Option<usize>,
    tol: Option<f64>,
    gap: Option<f64>,
    method: &str,
    stable_part: bool,
    measure: bool,
) -> PyResult<Reduction> {
    let opts = options(order, tol, gap, method, stable_part)?;
    let sys = StateSpace::new(mat("A", &a)?, mat("B", &b)?, mat("C", &c)?, mat("D", &d)?)
        .map_err(reduction_err)?;
    let measure = MeasureOptions {
        hinf_error: measure,
        passivity: measure,
    };
    let report = py
        .allow_threads(|| reduce_report(&sys, &opts, &measure))
        .map_err(reduction_err)?;
    Ok(Reduction {
        report,
        route: Some("dense"),
        function: None,
    })
}

/// Reduces the exact transfer function `g` (its poles classified exactly first).
#[pyfunction]
#[pyo3(signature = (g, order = None, tol = None, gap = None, method = "balanced", stable_part = false, measure = true))]
#[allow(clippy::too_many_arguments)]
pub fn reduce_tf(
    py: Python<'_>,
    g: &Function,
    order: Option<usize>,
    tol: Option<f64>,
    gap: Option<f64>,
    method: &str,
    stable_part: bool,
    measure: bool,
) -> PyResult<Reduction> {
    let opts = options(order, tol, gap, method, stable_part)?;
    let measure = MeasureOptions {
        hinf_error: measure,
        passivity: measure,
    };
    let g = g.f.clone();
    let r = py
        .allow_threads(|| reduce_exact_function(&g, &opts, &measure))
        .map_err(reduction_err)?;
    Ok(Reduction {
        function: Some((r.function.num().descending(), r.function.den().descending())),
        report: r.report,
        route: None,
    })
}

/// Reduces `(A, B, C, D)` with a sparse `A` given as COO triplets (`rows`, `cols`, `values`,
/// zero-based, duplicates summed) of order `n` by low-rank ADI and balanced truncation (the
/// route of `cauer reduce --ss` with a sparse `A`); returns that command's JSON document.
#[pyfunction]
#[pyo3(signature = (n, rows, cols, values, b, c, d, order = None, tol = None, gap = None, adi_tol = 1e-12, measure = true))]
#[allow(clippy::too_many_arguments)]
pub fn reduce_sparse_json(
    py: Python<'_>,
    n: usize,
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
    b: PyReadonlyArray2<'_, f64>,
    c: PyReadonlyArray2<'_, f64>,
    d: PyReadonlyArray2<'_, f64>,
    order: Option<usize>,
    tol: Option<f64>,
    gap: Option<f64>,
    adi_tol: f64,
    measure: bool,
) -> PyResult<String> {
    use cauer::reduction::lradi::{reduce_sparse, AdiOptions};
    use cauer::reduction::sparse::{SparseMatrix, SparseStateSpace};
    if rows.len() != values.len() || cols.len() != values.len() {
        return Err(PyErr::new::<CauerError, _>(
            "rows, cols and values must have one length",
        ));
    }
    if !(adi_tol.is_finite() && adi_tol > 0.0) {
        return Err(PyErr::new::<CauerError, _>(format!(
            "adi_tol must be a positive number, got {adi_tol}"
        )));
    }
    let opts = options(order, tol, gap, "balanced", false)?;
    let triplets = rows
        .into_iter()
        .zip(cols)
        .zip(values)
        .map(|((i, j), v)| (i, j, v))
        .collect();
    let a = SparseMatrix::from_triplets(n, triplets).map_err(reduction_err)?;
    let sys = SparseStateSpace::new(&a, mat("B", &b)?, mat("C", &c)?, mat("D", &d)?)
        .map_err(reduction_err)?;
    let adi = AdiOptions {
        tol: adi_tol,
        ..AdiOptions::default()
    };
    let measure = MeasureOptions {
        hinf_error: measure,
        passivity: measure,
    };
    let report = py
        .allow_threads(|| reduce_sparse(&sys, opts.order, &adi, &measure))
        .map_err(reduction_err)?;
    let mut v =
        serde_json::to_value(&report).map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))?;
    v["route"] = json!("sparse-lradi");
    Ok(v.to_string())
}
