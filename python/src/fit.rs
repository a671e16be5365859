//! `fit`: vector fitting of frequency-response data (`cauer::fit`, `f64`), with the passivity
//! assessment (and enforcement), and the realization of a passive one-port fit.

use crate::errors::{CauerError, FitError as PyFitError};
use crate::function::Function;
use crate::network::{domain_of, method_of, Network};
use cauer::fit::{self, Fit, FitOptions, FrequencyData, OrderChoice, Parameter};
use num_complex::Complex64;
use pyo3::prelude::*;
use serde_json::json;

/// A fitted model with its errors, passivity and (optionally) its realized network.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct FitResult {
    fit: Fit,
    realized: Option<fit::FitRealization>,
    /// The data fitted (for the data's own passivity in the document).
    data: FrequencyData,
    /// The band of the data, in the unit frequencies are reported in.
    band: fit::scattering::DataBand,
}

#[pymethods]
impl FitResult {
    /// The number of poles.
    #[getter]
    fn order(&self) -> usize {
        self.fit.model.order()
    }

    /// The relative rms error over the data.
    #[getter]
    fn rms_error(&self) -> f64 {
        self.fit.rms_error
    }

    /// The largest pointwise relative error.
    #[getter]
    fn max_error(&self) -> f64 {
        self.fit.max_error
    }

    /// Whether the returned model is passive.
    #[getter]
    fn passive(&self) -> bool {
        self.fit.passivity.positive_real
    }

    /// A one-port's model as an exact function (the rationals of its `f64` coefficients).
    fn function(&self) -> PyResult<Option<Function>> {
        match &self.fit.function {
            None => Ok(None),
            Some(f) => cauer::poly::RationalFunction::from_f64_exact(f)
                .map(|f| Some(Function { f }))
                .map_err(|e| PyErr::new::<CauerError, _>(e.to_string())),
        }
    }

    /// The realized network (with `realize=`).
    fn network(&self) -> Option<Network> {
        self.realized.as_ref().map(|r| Network {
            name: "Z".into(),
            function: r.function.clone(),
            realization: r.realization.clone(),
            circuit: r.circuit.clone(),
        })
    }

    /// The document of `cauer fit --json`.
    fn to_json(&self) -> PyResult<String> {
        let mut doc = fit::scattering::fit_document(&self.fit, &self.data, &self.band);
        if let Some(r) = &self.realized {
            let emitted = cauer::emit::Document {
                name: "Z",
                function: &r.function,
                realization: &r.realization,
                circuit: &r.circuit,
            };
            if let Some(obj) = doc.as_object_mut() {
                obj.insert("network".into(), cauer::emit::json::emit(&emitted));
                obj.insert(
                    "network_data_error".into(),
                    json!({"rms_error": r.data_rms_error, "max_error": r.data_max_error}),
                );
            }
        }
        Ok(doc.to_string())
    }

    /// The CLI's text report.
    fn to_text(&self) -> String {
        fit::render_text(&self.fit)
    }

    /// The figure of the fit against the data (SVG).
    fn to_svg(&self) -> String {
        fit::figure::figure(&self.fit).to_svg()
    }
}

fn fit_err(e: impl std::fmt::Display) -> PyErr {
    PyErr::new::<PyFitError, _>(e.to_string())
}

/// Fits `values` (one complex value per frequency for a one-port, or `ports * ports`
/// row-major per frequency) at `omega` (rad/s, increasing).
#[pyfunction]
#[pyo3(signature = (omega, values, ports = 1, parameter = "unknown", order = None, tol = None, max_order = 30, passive = false, realize = None, domain = "electrical", analogy = None, grounded = false, max_iterations = 50))]
#[allow(clippy::too_many_arguments)]
pub fn fit_data(
    py: Python<'_>,
    omega: Vec<f64>,
    values: Vec<Complex64>,
    ports: usize,
    parameter: &str,
    order: Option<usize>,
    tol: Option<f64>,
    max_order: usize,
    passive: bool,
    realize: Option<String>,
    domain: &str,
    analogy: Option<String>,
    grounded: bool,
    max_iterations: usize,
) -> PyResult<FitResult> {
    let per = ports
        .checked_mul(ports)
        .filter(|&p| p > 0)
        .ok_or_else(|| fit_err("ports must be 1 or more"))?;
    if values.len() != omega.len() * per {
        return Err(fit_err(format!(
            "{} values for {} frequencies of a {ports}-port (expected {})",
            values.len(),
            omega.len(),
            omega.len() * per
        )));
    }
    let parameter = match parameter {
        "z" | "Z" => Parameter::Z,
        "y" | "Y" => Parameter::Y,
        "s" | "S" => Parameter::S,
        "h" | "H" => Parameter::H,
        "g" | "G" => Parameter::G,
        "unknown" => Parameter::Unknown,
        p => {
            return Err(fit_err(format!(
                "parameter `{p}`: expected z, y, s, h, g or unknown"
            )))
        }
    };
    let data = FrequencyData {
        omega,
        ports,
        values: values.chunks(per).map(|c| c.to_vec()).collect(),
        parameter,
        reference: None,
        weights: None,
    };
    let order = match (order, tol) {
        (Some(n), None) => OrderChoice::Fixed(n),
        (None, t) => OrderChoice::Tolerance {
            tol: t.unwrap_or(1e-3),
            max_order,
        },
        (Some(_), Some(_)) => return Err(fit_err("give order or tol, not both")),
    };
    let options = FitOptions {
        order,
        max_iterations: max_iterations.max(1),
        enforce_passivity: passive,
        ..FitOptions::default()
    };
    let realize = match realize {
        Some(form) => Some((
            method_of(&form)?,
            domain_of(domain, None, analogy.as_deref(), grounded)?,
        )),
        None => None,
    };
    let (fit, realized) = py
        .allow_threads(|| -> Result<_, String> {
            let fit = fit::fit(&data, &options).map_err(|e| crate::errors::chain(&e))?;
            let realized = match &realize {
                Some((m, d)) => {
                    Some(fit::realize_fit(&fit, *m, d).map_err(|e| crate::errors::chain(&e))?)
                }
                None => None,
            };
            Ok((fit, realized))
        })
        .map_err(fit_err)?;
    let band = fit::scattering::DataBand::of(&data, "rad/s", 1.0);
    Ok(FitResult {
        fit,
        realized,
        data,
        band,
    })
}

/// Fits the text of a data file (`.csv`, `.s1p`, `.s2p`; the name chooses the format).
#[pyfunction]
#[pyo3(signature = (name, contents, order = None, tol = None, max_order = 30, passive = false))]
pub fn fit_text(
    py: Python<'_>,
    name: &str,
    contents: &str,
    order: Option<usize>,
    tol: Option<f64>,
    max_order: usize,
    passive: bool,
) -> PyResult<FitResult> {
    let order = match (order, tol) {
        (Some(n), None) => OrderChoice::Fixed(n),
        (None, t) => OrderChoice::Tolerance {
            tol: t.unwrap_or(1e-3),
            max_order,
        },
        (Some(_), Some(_)) => return Err(fit_err("give order or tol, not both")),
    };
    let options = FitOptions {
        order,
        enforce_passivity: passive,
        ..FitOptions::default()
    };
    let (fit, data) = py
        .allow_threads(|| -> Result<_, fit::FitError> {
            let data = fit::read_data(name, contents, fit::CsvOverrides::default())?;
            Ok((fit::fit(&data, &options)?, data))
        })
        .map_err(|e| fit_err(format!("{name}: {}", crate::errors::chain(&e))))?;
    // A Touchstone file's frequencies are reported in its own unit, as the command does.
    let (unit, per_unit) = fit::touchstone_extension(name)
        .and_then(|_| fit::scattering::touchstone_unit(contents))
        .unwrap_or(("rad/s", 1.0));
    let band = fit::scattering::DataBand::of(&data, unit, per_unit);
    Ok(FitResult {
        fit,
        realized: None,
        data,
        band,
    })
}
