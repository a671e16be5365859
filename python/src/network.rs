//! `realize`: a function realized by a method and read in a physical domain
//! (`cauer::domain::realize_in`), verified by the library, and rendered by its emitters.

use crate::errors::{self, CauerError, LimitExceeded, NotPositiveReal, RealizationError};
use crate::function::{coefficient, Function, Rf};
use cauer::domain::{Circuit, Domain, ElectricalMapping, Frame, RealizeInError};
use cauer::emit::{self, Document};
use cauer::realization::{Method, Realization};
use pyo3::prelude::*;

/// A realized network: the function, the realization (method, network, verification) and the
/// circuit read in its domain.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct Network {
    pub name: String,
    pub function: Rf,
    pub realization: Realization,
    pub circuit: Circuit,
}

impl Network {
    fn doc(&self) -> Document<'_> {
        Document {
            name: &self.name,
            function: &self.function,
            realization: &self.realization,
            circuit: &self.circuit,
        }
    }
}

#[pymethods]
impl Network {
    /// The network's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The realized function.
    #[getter]
    fn function(&self) -> Function {
        Function {
            f: self.function.clone(),
        }
    }

    /// The method that built it (never `auto`).
    #[getter]
    fn method(&self) -> &'static str {
        self.realization.method.name()
    }

    /// The document of `cauer realize --json` (elements, topology, verification).
    fn to_json(&self) -> String {
        emit::json::emit(&self.doc()).to_string()
    }

    /// A SPICE `.subckt`.
    fn to_spice(&self) -> String {
        emit::spice::emit(&self.doc())
    }

    /// An SVG schematic.
    fn to_svg(&self) -> String {
        emit::svg::emit(&self.doc())
    }

    /// A standalone LaTeX document (circuitikz).
    fn to_tikz(&self) -> String {
        emit::tikz::emit(&self.doc())
    }

    /// Graphviz DOT.
    fn to_dot(&self) -> String {
        emit::dot::emit(&self.doc())
    }

    /// The indented text tree of `cauer realize`.
    fn to_text(&self) -> String {
        emit::text::emit(&self.doc())
    }

    /// A `.bg` bond graph (an error for coupled coils).
    fn to_bg(&self) -> PyResult<String> {
        emit::bg::emit(&self.doc()).map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }
}

/// The domain from the keyword arguments of `realize` (as `cauer realize` reads its flags).
pub fn domain_of(
    domain: &str,
    kt: Option<&str>,
    analogy: Option<&str>,
    grounded: bool,
) -> PyResult<Domain> {
    let err = |m: String| PyErr::new::<CauerError, _>(m);
    let kt = kt.map(coefficient).transpose()?;
    Ok(match domain {
        "electrical" => Domain::Electrical {
            mapping: match (kt, analogy) {
                (Some(kt), _) => ElectricalMapping::Motor { kt },
                (None, None) => ElectricalMapping::Impedance,
                (None, Some("force_voltage" | "force-voltage")) => ElectricalMapping::ForceVoltage,
                (None, Some("force_current" | "force-current")) => ElectricalMapping::Mobility,
                (None, Some(a)) => {
                    return Err(err(format!(
                        "analogy `{a}`: expected force_voltage or force_current"
                    )))
                }
            },
        },
        "translational" | "rotational" => {
            if kt.is_some() {
                return Err(err("kt applies to the electrical domain only".into()));
            }
            if analogy.is_some() {
                return Err(err("analogy applies to the electrical domain only".into()));
            }
            if domain == "translational" {
                Domain::Translational {
                    frame: if grounded {
                        Frame::Grounded
                    } else {
                        Frame::Floating
                    },
                }
            } else {
                Domain::Rotational
            }
        }
        other => {
            return Err(err(format!(
                "domain `{other}`: expected electrical, translational or rotational"
            )))
        }
    })
}

/// The realization method from its name (`foster1`, ..., `auto`); an old spelling is accepted.
pub fn method_of(form: &str) -> PyResult<Method> {
    Method::parse(form.trim())
        .map(|p| p.value)
        .map_err(|e| PyErr::new::<CauerError, _>(format!("form: {e}")))
}

/// The exception of a failed realization: `NotPositiveReal` (with `reasons`) when the function
/// is not positive real, `LimitExceeded` above the degree limit, else `RealizationError`.
pub fn realize_error(py: Python<'_>, z: &Rf, e: RealizeInError) -> PyErr {
    let message = errors::chain(&e);
    if let RealizeInError::TooLarge(_) = e {
        return PyErr::new::<LimitExceeded, _>(message);
    }
    let cheap = cauer::passivity::check_positivity_cost(z).is_ok();
    if cheap {
        let r = cauer::passivity::is_positive_real(z);
        if !r.positive_real {
            let reasons: Vec<String> = r.reasons.iter().map(|r| r.to_string()).collect();
            let text = format!(
                "{message} (the function is not positive real: {})",
                reasons.join("; ")
            );
            let reasons = reasons.into_pyobject(py).map(|o| o.into_any().unbind());
            return match reasons {
                Ok(o) => errors::with_attrs::<NotPositiveReal>(py, text, &[("reasons", o)]),
                Err(e) => e,
            };
        }
    }
    PyErr::new::<RealizationError, _>(message)
}

/// Realizes `z` with `form` in `domain` (the GIL is released while it runs).
#[pyfunction]
#[pyo3(signature = (z, form = "auto", domain = "electrical", kt = None, analogy = None, grounded = false, name = "Z"))]
#[allow(clippy::too_many_arguments)]
pub fn realize(
    py: Python<'_>,
    z: &Function,
    form: &str,
    domain: &str,
    kt: Option<String>,
    analogy: Option<String>,
    grounded: bool,
    name: &str,
) -> PyResult<Network> {
    let method = method_of(form)?;
    let dom = domain_of(domain, kt.as_deref(), analogy.as_deref(), grounded)?;
    let f = z.f.clone();
    let made = py.allow_threads(|| cauer::domain::realize_in(&f, method, &dom));
    match made {
        Ok((realization, circuit)) => Ok(Network {
            name: name.to_string(),
            function: f,
            realization,
            circuit,
        }),
        Err(e) => Err(realize_error(py, &f, e)),
    }
}
