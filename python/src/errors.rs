//! The exceptions of the `cauer` Python package and the conversion of the library's errors to
//! them. Every error carries its message (the library's, with its chain of causes); the
//! located ones carry `line`, `column` (1-based), `hint` and `code` as attributes, and the
//! errors of a model carry its `diagnostics` (a list of dicts, the CLI's `check --json`).

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    cauer,
    CauerError,
    PyValueError,
    "Base of every cauer error (a ValueError)."
);
create_exception!(
    cauer,
    ParseError,
    CauerError,
    "An expression or a model did not parse or check (with line, column, hint, code)."
);
create_exception!(
    cauer,
    NotPositiveReal,
    CauerError,
    "The function is not positive real, so no passive network realizes it."
);
create_exception!(
    cauer,
    RealizationError,
    CauerError,
    "No network was made (not realizable by the method, or not readable in the domain)."
);
create_exception!(
    cauer,
    ReductionError,
    CauerError,
    "The model reduction failed (an unstable system, a bad order, ...)."
);
create_exception!(
    cauer,
    FitError,
    CauerError,
    "The rational fit failed (bad data, no convergence)."
);
create_exception!(
    cauer,
    ModelError,
    CauerError,
    "A model could not be loaded or a name is not in it."
);
create_exception!(
    cauer,
    LimitExceeded,
    CauerError,
    "The input is above one of the limits that bound time and memory (cauer::limits)."
);

/// The message of `e` followed by its causes, `a: b: c`.
pub fn chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let t = s.to_string();
        if !text.contains(&t) {
            text.push_str(": ");
            text.push_str(&t);
        }
        source = s.source();
    }
    text
}

/// An error of type `T` with `message`, and the attributes `attrs` set on the instance.
pub fn with_attrs<T: pyo3::PyTypeInfo>(
    py: Python<'_>,
    message: String,
    attrs: &[(&str, PyObject)],
) -> PyErr {
    let err = PyErr::from_type(py.get_type::<T>(), message);
    let value = err.value(py);
    for (k, v) in attrs {
        // An exception instance has a `__dict__`: setting an attribute cannot fail.
        let _ = value.setattr(*k, v);
    }
    err
}

/// A located parse error: `line`, `column`, `hint`, `code`, `rendered` (the caret snippet).
pub fn parse_error(
    py: Python<'_>,
    message: String,
    line: usize,
    column: usize,
    hint: Option<String>,
    code: Option<String>,
    rendered: String,
) -> PyErr {
    let attrs = [
        ("line", line.into_pyobject(py).unwrap().into_any().unbind()),
        (
            "column",
            column.into_pyobject(py).unwrap().into_any().unbind(),
        ),
        ("hint", hint.into_pyobject(py).unwrap().into_any().unbind()),
        ("code", code.into_pyobject(py).unwrap().into_any().unbind()),
        (
            "rendered",
            rendered.into_pyobject(py).unwrap().into_any().unbind(),
        ),
    ];
    with_attrs::<ParseError>(py, message, &attrs)
}

/// A JSON value as a Python object (through the `json` module: the same parse as `to_dict`).
pub fn json_to_py(py: Python<'_>, text: &str) -> PyResult<PyObject> {
    let json = py.import("json")?;
    Ok(json.call_method1("loads", (text,))?.unbind())
}

/// Adds the exception types to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("CauerError", py.get_type::<CauerError>())?;
    m.add("ParseError", py.get_type::<ParseError>())?;
    m.add("NotPositiveReal", py.get_type::<NotPositiveReal>())?;
    m.add("RealizationError", py.get_type::<RealizationError>())?;
    m.add("ReductionError", py.get_type::<ReductionError>())?;
    m.add("FitError", py.get_type::<FitError>())?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("LimitExceeded", py.get_type::<LimitExceeded>())?;
    Ok(())
}
