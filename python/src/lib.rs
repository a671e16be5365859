//! The `_cauer` extension module of the Python package `cauer` (PyO3, abi3 for CPython 3.9+).
//!
//! Each function wraps one library call and returns the library's typed result in a Python
//! object; `to_json()` serializes that same result with `serde_json`, so the Python
//! `to_dict()` (its `json.loads`) equals the JSON the CLI prints. The pure-Python layer
//! (`python/cauer/__init__.py`) converts Python types (numpy arrays, `Fraction`, sympy,
//! python-control) and adds the Jupyter displays. Bad input raises a `cauer.CauerError`
//! subclass; no input panics (a panic would surface as `pyo3_runtime.PanicException`).

use pyo3::prelude::*;

mod analysis;
mod errors;
mod fit;
mod function;
mod model;
mod network;
mod reduce;

/// The module.
#[pymodule]
fn _cauer(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<function::Function>()?;
    m.add_class::<analysis::Passivity>()?;
    m.add_class::<analysis::MatrixPassivity>()?;
    m.add_class::<analysis::PartialFractions>()?;
    m.add_class::<analysis::TwoPortMatrix>()?;
    m.add_class::<network::Network>()?;
    m.add_class::<reduce::Reduction>()?;
    m.add_class::<fit::FitResult>()?;
    m.add_class::<model::Model>()?;
    m.add_class::<model::Report>()?;
    m.add_function(wrap_pyfunction!(analysis::passivity, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::passivity_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::pfe, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::time_passivity_in_rust, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::twoport, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::twoport_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(network::realize, m)?)?;
    m.add_function(wrap_pyfunction!(reduce::reduce_ss, m)?)?;
    m.add_function(wrap_pyfunction!(reduce::reduce_tf, m)?)?;
    m.add_function(wrap_pyfunction!(reduce::reduce_sparse_json, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit_data, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit_text, m)?)?;
    m.add_function(wrap_pyfunction!(model::check_text, m)?)?;
    m.add_function(wrap_pyfunction!(model::load_text, m)?)?;
    m.add_function(wrap_pyfunction!(model::model_dir, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
