//! The positive-real tests (one-port and 2x2 matrix), the partial-fraction expansion with its
//! passive/active split, and two-port chains in every canonical form: each result is the
//! library's typed result, and `to_json` is the document the CLI prints with `--json`.

use crate::errors::{CauerError, LimitExceeded};
use crate::function::{Function, Rf};
use cauer::passivity::{
    is_positive_real, is_positive_real_matrix, PositiveRealReport, TwoPortPassivityReport,
};
use cauer::synthesis::pfe::{split_passive, PassiveSplit};
use cauer::twoport::{Form, TwoPort};
use pyo3::prelude::*;
use serde_json::{json, Value};

fn function_json(f: &Rf) -> Value {
    serde_json::to_value(cauer::poly::FunctionData::new(f)).unwrap_or(Value::Null)
}

fn to_string(v: &Value) -> String {
    serde_json::to_string(v).unwrap_or_default()
}

/// The positive-real test of a one-port with its certificate (`cauer passivity --json`).
#[pyclass(module = "cauer._cauer", frozen)]
pub struct Passivity {
    z: Rf,
    report: PositiveRealReport,
}

#[pymethods]
impl Passivity {
    /// Whether the function is positive real (exactly).
    #[getter]
    fn positive_real(&self) -> bool {
        self.report.positive_real
    }

    /// Whether `Re Z(jw) = 0` for every `w`.
    #[getter]
    fn lossless(&self) -> bool {
        self.report.lossless
    }

    /// Each reason it is not positive real, in words.
    fn reasons(&self) -> Vec<String> {
        self.report.reasons.iter().map(|r| r.to_string()).collect()
    }

    /// The CLI's JSON document (the report and the function).
    fn to_json(&self) -> PyResult<String> {
        let mut doc = serde_json::to_value(&self.report)
            .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))?;
        doc["function"] = function_json(&self.z);
        Ok(to_string(&doc))
    }

    /// The CLI's text report.
    fn to_text(&self) -> String {
        cauer::passivity::render::report_text(&self.z, &self.report)
    }
}

/// The exact positive-real test of `z` (the GIL is released while it runs).
#[pyfunction]
pub fn passivity(py: Python<'_>, z: &Function) -> PyResult<Passivity> {
    let z = z.f.clone();
    cauer::passivity::check_positivity_cost(&z)
        .map_err(|e| PyErr::new::<LimitExceeded, _>(e.to_string()))?;
    let report = if z.num().degree_or_zero() + z.den().degree_or_zero() <= 8 {
        // A small test costs microseconds: releasing the GIL would cost more than it saves.
        is_positive_real(&z)
    } else {
        py.allow_threads(|| is_positive_real(&z))
    };
    Ok(Passivity { z, report })
}

/// The positive-real test of a 2x2 impedance matrix (`cauer passivity --matrix --json`).
#[pyclass(module = "cauer._cauer", frozen)]
pub struct MatrixPassivity {
    report: TwoPortPassivityReport,
}

#[pymethods]
impl MatrixPassivity {
    /// Whether the matrix is positive real.
    #[getter]
    fn positive_real(&self) -> bool {
        self.report.positive_real
    }

    /// Each reason it is not, in words.
    fn reasons(&self) -> Vec<String> {
        self.report.reasons.iter().map(|r| r.to_string()).collect()
    }

    /// The CLI's JSON document.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }
}

/// The positive-real test of the matrix `[[z11, z12], [z21, z22]]`.
#[pyfunction]
pub fn passivity_matrix(
    py: Python<'_>,
    z11: &Function,
    z12: &Function,
    z21: &Function,
    z22: &Function,
) -> PyResult<MatrixPassivity> {
    let z = [
        [z11.f.clone(), z12.f.clone()],
        [z21.f.clone(), z22.f.clone()],
    ];
    for row in &z {
        for e in row {
            cauer::passivity::check_positivity_cost(e)
                .map_err(|e| PyErr::new::<LimitExceeded, _>(e.to_string()))?;
        }
    }
    let report = py
        .allow_threads(|| is_positive_real_matrix(&z))
        .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))?;
    Ok(MatrixPassivity { report })
}

/// The partial fractions of a function with each term's positive-real verdict (`cauer pfe`).
#[pyclass(module = "cauer._cauer", frozen)]
pub struct PartialFractions {
    z: Rf,
    split: PassiveSplit,
}

#[pymethods]
impl PartialFractions {
    /// The passive part (the sum of the positive-real terms).
    fn passive(&self) -> Function {
        Function {
            f: self.split.passive.clone(),
        }
    }

    /// The active part (the rest).
    fn active(&self) -> Function {
        Function {
            f: self.split.active.clone(),
        }
    }

    /// The CLI's JSON document (`cauer pfe --json`).
    fn to_json(&self) -> PyResult<String> {
        let mut doc = serde_json::to_value(&self.split)
            .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))?;
        doc["function"] = function_json(&self.z);
        Ok(to_string(&doc))
    }

    /// The CLI's text.
    fn to_text(&self) -> String {
        cauer::synthesis::render::split_text(&self.split)
    }
}

/// The exact partial-fraction expansion of `z` and its passive/active split.
#[pyfunction]
pub fn pfe(py: Python<'_>, z: &Function) -> PyResult<PartialFractions> {
    let z = z.f.clone();
    let split = py
        .allow_threads(|| split_passive(&z))
        .map_err(|e| PyErr::new::<LimitExceeded, _>(e.to_string()))?;
    Ok(PartialFractions { z, split })
}

/// A two-port matrix with exact entries, in one canonical form.
#[pyclass(module = "cauer._cauer", frozen)]
pub struct TwoPortMatrix {
    m: TwoPort<cauer::number::Rational>,
}

fn entry_names(form: Form) -> [(usize, usize, &'static str); 4] {
    let [[n11, n12], [n21, n22]] = form.entry_names();
    [(0, 0, n11), (0, 1, n12), (1, 0, n21), (1, 1, n22)]
}

fn twoport_err(e: impl std::fmt::Display) -> PyErr {
    PyErr::new::<CauerError, _>(e.to_string())
}

#[pymethods]
impl TwoPortMatrix {
    /// The form's name (`abcd`, `z`, `y`, `h`, `g`).
    #[getter]
    fn form(&self) -> &'static str {
        self.m.form().name()
    }

    /// The entry names, row by row (`A`, `B`, `C`, `D` or `z11`, ...).
    fn names(&self) -> Vec<&'static str> {
        entry_names(self.m.form()).iter().map(|e| e.2).collect()
    }

    /// Entry `(i, j)`, 0-based.
    fn entry(&self, i: usize, j: usize) -> PyResult<Function> {
        if i > 1 || j > 1 {
            return Err(PyErr::new::<CauerError, _>(format!(
                "entry ({i}, {j}) of a 2x2 matrix"
            )));
        }
        Ok(Function {
            f: self.m.entry(i, j).clone(),
        })
    }

    /// The matrix in another form (`abcd`, `z`, `y`, `h`, `g`); an error when it does not exist.
    fn to_form(&self, form: &str) -> PyResult<TwoPortMatrix> {
        let form: Form = form.parse().map_err(twoport_err)?;
        Ok(TwoPortMatrix {
            m: self.m.to_form(form).map_err(twoport_err)?,
        })
    }

    /// Whether the two-port is reciprocal.
    fn reciprocal(&self) -> PyResult<bool> {
        self.m.is_reciprocal().map_err(twoport_err)
    }

    /// Whether the two-port is symmetric.
    fn symmetric(&self) -> PyResult<bool> {
        self.m.is_symmetric().map_err(twoport_err)
    }

    /// The matrix at `s = jw`, row-major.
    fn at_jw(&self, w: f64) -> PyResult<Vec<Vec<num_complex::Complex64>>> {
        let mut out = vec![vec![num_complex::Complex64::new(0.0, 0.0); 2]; 2];
        for (i, j, name) in entry_names(self.m.form()) {
            out[i][j] = self
                .m
                .entry(i, j)
                .value_on_axis(w)
                .map_err(|e| PyErr::new::<CauerError, _>(format!("entry {name}: {e}")))?;
        }
        Ok(out)
    }

    /// The CLI's JSON document (`cauer twoport --json`, without `--at`).
    fn to_json(&self) -> PyResult<String> {
        let mut entries = serde_json::Map::new();
        for (i, j, name) in entry_names(self.m.form()) {
            entries.insert(name.to_string(), function_json(self.m.entry(i, j)));
        }
        let doc = json!({
            "form": self.m.form().name(),
            "reciprocal": self.m.is_reciprocal().map_err(twoport_err)?,
            "symmetric": self.m.is_symmetric().map_err(twoport_err)?,
            "entries": entries,
        });
        Ok(to_string(&doc))
    }
}

fn constant(f: &Rf, what: &str, index: usize) -> PyResult<cauer::number::Rational> {
    match (f.is_polynomial(), f.at_zero()) {
        (true, cauer::poly::Limit::Finite(v)) if f.num().degree_or_zero() == 0 => Ok(v),
        _ => Err(PyErr::new::<CauerError, _>(format!(
            "the {what} of section {} must be a constant, not `{f}`",
            index + 1
        ))),
    }
}

/// The chain of `sections` (`(kind, value)` pairs, port 1 first: `series` Z, `shunt` Y,
/// `transformer` N, `gyrator` R) in `form`.
#[pyfunction]
pub fn twoport(sections: Vec<(String, Function)>, form: &str) -> PyResult<TwoPortMatrix> {
    let form: Form = form.parse().map_err(twoport_err)?;
    let mut parts = Vec::with_capacity(sections.len());
    let mut degree = 0usize;
    for (k, (kind, value)) in sections.iter().enumerate() {
        let f = &value.f;
        degree += f.num().degree_or_zero().max(f.den().degree_or_zero());
        parts.push(match kind.as_str() {
            "series" => TwoPort::series(f.clone()),
            "shunt" => TwoPort::shunt(f.clone()),
            "transformer" => TwoPort::transformer(constant(f, "ratio", k)?).map_err(twoport_err)?,
            "gyrator" => TwoPort::gyrator(constant(f, "modulus", k)?).map_err(twoport_err)?,
            other => {
                return Err(PyErr::new::<CauerError, _>(format!(
                    "section {} `{other}` must be series, shunt, transformer or gyrator",
                    k + 1
                )))
            }
        });
    }
    if degree > cauer::limits::MAX_TWOPORT_DEGREE {
        return Err(PyErr::new::<LimitExceeded, _>(
            cauer::limits::LimitExceeded::new(
                "the degree of the chain's entries",
                degree,
                cauer::limits::MAX_TWOPORT_DEGREE,
                "cauer::limits::MAX_TWOPORT_DEGREE",
            )
            .to_string(),
        ));
    }
    let m = TwoPort::chain(&parts)
        .and_then(|m| m.to_form(form))
        .map_err(twoport_err)?;
    Ok(TwoPortMatrix { m })
}

/// The 2x2 matrix with the entries `z`, row by row, in `form` (for a matrix computed elsewhere).
#[pyfunction]
pub fn twoport_matrix(z: [[Function; 2]; 2], form: &str) -> PyResult<TwoPortMatrix> {
    let form: Form = form.parse().map_err(twoport_err)?;
    let [[a, b], [c, d]] = z;
    Ok(TwoPortMatrix {
        m: TwoPort::new(form, [[a.f, b.f], [c.f, d.f]]),
    })
}

/// The median time in seconds of `repeats` calls of the library's positive-real test on `z`,
/// timed in Rust (for measuring the binding's overhead: `cauer.passivity` from Python minus
/// this is what the binding adds).
#[pyfunction]
pub fn time_passivity_in_rust(py: Python<'_>, z: &Function, repeats: usize) -> f64 {
    let z = z.f.clone();
    let repeats = repeats.clamp(1, 100_000);
    py.allow_threads(|| {
        let mut times: Vec<f64> = (0..repeats)
            .map(|_| {
                let t = std::time::Instant::now();
                std::hint::black_box(is_positive_real(std::hint::black_box(&z)));
                t.elapsed().as_secs_f64()
            })
            .collect();
        times.sort_by(f64::total_cmp);
        times[times.len() / 2]
    })
}
