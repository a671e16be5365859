//! `Function`: an exact rational function of `s` (`RationalFunction<Rational>`), made from an
//! expression, from exact coefficient strings (descending powers) or from `f64` coefficients
//! (each read as the exact rational its binary value denotes).

use crate::errors::{self, CauerError, LimitExceeded};
use cauer::number::{parse_decimal, rational_from_f64, rational_to_f64, Rational};
use cauer::poly::{FunctionData, Poly, RationalFunction};
use num_bigint::BigInt;
use num_traits::Zero;
use pyo3::prelude::*;

/// The exact function type of the library.
pub type Rf = RationalFunction<Rational>;

/// An exact rational function of `s`, normalized (monic denominator, no common factor).
#[pyclass(module = "cauer._cauer", name = "Function", frozen)]
#[derive(Clone)]
pub struct Function {
    pub f: Rf,
}

/// Reads `text` (`"(s^2+1)/(s+2)"`) as the CLI does, raising a located `ParseError`.
pub fn parse(py: Python<'_>, text: &str, origin: &str) -> PyResult<Rf> {
    use cauer::lang::diagnostic::{line_col, snippet};
    let expr = cauer::lang::parse_expr(text).map_err(|diags| {
        let rendered: String = diags.iter().map(|d| d.render(origin, text)).collect();
        match diags.first() {
            Some(d) => {
                let (line, column) = line_col(text, d.span.start);
                errors::parse_error(
                    py,
                    format!("{}: {}", d.code(), d.message()),
                    line,
                    column,
                    d.hint.clone(),
                    Some(d.code().to_string()),
                    rendered,
                )
            }
            None => errors::parse_error(py, rendered.clone(), 1, 1, None, None, rendered),
        }
    })?;
    cauer::symbolic::eval_in_s(&expr).map_err(|e| {
        use cauer::symbolic::EvalErrorKind;
        let msg = match &e.kind {
            EvalErrorKind::UnknownName { name } => {
                format!("unknown name `{name}`: an expression here may only use `s` and numbers")
            }
            EvalErrorKind::Call { callee } => format!("unknown function `{callee}`"),
            _ => e.to_string(),
        };
        let (line, column) = line_col(text, e.span.start);
        let rendered = snippet(&format!("error: {msg}"), "here", e.span, origin, text);
        if let EvalErrorKind::TooLarge(_) = &e.kind {
            return PyErr::new::<LimitExceeded, _>(format!(
                "{msg} (the limit bounds time and memory)"
            ));
        }
        errors::parse_error(py, msg, line, column, e.hint(), None, rendered)
    })
}

/// One exact coefficient from text: an integer, `p/q`, or a decimal literal (`0.7527`, `1e-3`).
pub fn coefficient(text: &str) -> PyResult<Rational> {
    let t = text.trim();
    if t.len() > 20_000 {
        return Err(PyErr::new::<LimitExceeded, _>(format!(
            "a coefficient of {} characters (at most 20000)",
            t.len()
        )));
    }
    if let Some((p, q)) = t.split_once('/') {
        let p: BigInt = p
            .trim()
            .parse()
            .map_err(|_| PyErr::new::<CauerError, _>(format!("malformed coefficient `{t}`")))?;
        let q: BigInt = q
            .trim()
            .parse()
            .map_err(|_| PyErr::new::<CauerError, _>(format!("malformed coefficient `{t}`")))?;
        if q.is_zero() {
            return Err(PyErr::new::<CauerError, _>(format!(
                "coefficient `{t}`: division by zero"
            )));
        }
        return Ok(Rational::new(p, q));
    }
    parse_decimal(t).map_err(|e| PyErr::new::<CauerError, _>(format!("coefficient `{t}`: {e}")))
}

fn check_degree(n: usize) -> PyResult<()> {
    if n > cauer::limits::MAX_DEGREE + 1 {
        return Err(PyErr::new::<LimitExceeded, _>(format!(
            "{}",
            cauer::limits::LimitExceeded::new(
                "the degree of a polynomial",
                n - 1,
                cauer::limits::MAX_DEGREE,
                "cauer::limits::MAX_DEGREE",
            )
        )));
    }
    Ok(())
}

/// `num / den` from exact coefficients, descending; a zero denominator is an error.
pub fn from_parts(num: Vec<Rational>, den: Vec<Rational>) -> PyResult<Rf> {
    check_degree(num.len())?;
    check_degree(den.len())?;
    if den.iter().all(|c| c.is_zero()) {
        return Err(PyErr::new::<CauerError, _>(
            "the denominator is zero".to_string(),
        ));
    }
    RationalFunction::new(Poly::from_descending(num), Poly::from_descending(den))
        .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
}

/// Refuses a sum, product or quotient whose degree would pass `cauer::limits::MAX_DEGREE`.
fn combined_degree(a: &Rf, b: &Rf) -> PyResult<()> {
    let deg = |f: &Rf| f.num().degree_or_zero() + f.den().degree_or_zero();
    check_degree(deg(a) + deg(b) + 1)
}

fn floats(c: &[f64]) -> PyResult<Vec<Rational>> {
    c.iter()
        .map(|&x| {
            rational_from_f64(x).map_err(|e| {
                PyErr::new::<CauerError, _>(format!("coefficient {x}: {e} (finite numbers only)"))
            })
        })
        .collect()
}

fn strings(c: &[Rational]) -> Vec<String> {
    c.iter().map(|x| x.to_string()).collect()
}

#[pymethods]
impl Function {
    /// Parses an expression in `s`; decimal literals are exact.
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<expr>"))]
    fn parse(py: Python<'_>, text: &str, origin: &str) -> PyResult<Function> {
        Ok(Function {
            f: parse(py, text, origin)?,
        })
    }

    /// From exact coefficient strings (`"3"`, `"2/3"`, `"0.75"`), descending powers.
    #[staticmethod]
    fn from_strings(num: Vec<String>, den: Vec<String>) -> PyResult<Function> {
        let n = num
            .iter()
            .map(|t| coefficient(t))
            .collect::<PyResult<_>>()?;
        let d = den
            .iter()
            .map(|t| coefficient(t))
            .collect::<PyResult<_>>()?;
        Ok(Function {
            f: from_parts(n, d)?,
        })
    }

    /// From `f64` coefficients, descending; each is read as the exact rational it denotes.
    #[staticmethod]
    fn from_floats(num: Vec<f64>, den: Vec<f64>) -> PyResult<Function> {
        Ok(Function {
            f: from_parts(floats(&num)?, floats(&den)?)?,
        })
    }

    /// The numerator's coefficients, descending, as exact strings (`"2/3"`).
    fn num_exact(&self) -> Vec<String> {
        strings(&self.f.num().descending())
    }

    /// The denominator's coefficients, descending, as exact strings.
    fn den_exact(&self) -> Vec<String> {
        strings(&self.f.den().descending())
    }

    /// The numerator's coefficients, descending, rounded to `f64`.
    fn num_f64(&self) -> Vec<f64> {
        self.f
            .num()
            .descending()
            .iter()
            .map(rational_to_f64)
            .collect()
    }

    /// The denominator's coefficients, descending, rounded to `f64`.
    fn den_f64(&self) -> Vec<f64> {
        self.f
            .den()
            .descending()
            .iter()
            .map(rational_to_f64)
            .collect()
    }

    /// `F(jw)`; a pole on the axis is an error.
    fn at_jw(&self, w: f64) -> PyResult<num_complex::Complex64> {
        if !w.is_finite() {
            return Err(PyErr::new::<CauerError, _>(format!(
                "the frequency must be a finite number of rad/s, got {w}"
            )));
        }
        self.f
            .value_on_axis(w)
            .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }

    /// `F(jw)` at each frequency, as floats (a pole gives an error).
    fn response(&self, w: Vec<f64>) -> PyResult<Vec<num_complex::Complex64>> {
        w.into_iter().map(|w| self.at_jw(w)).collect()
    }

    /// The CLI's `tf --json` document (coefficients, poles, zeros, limits).
    fn to_json(&self) -> String {
        serde_json::to_string(&FunctionData::new(&self.f)).unwrap_or_default()
    }

    /// The sum of two functions.
    fn add(&self, other: &Function) -> PyResult<Function> {
        combined_degree(&self.f, &other.f)?;
        Ok(Function {
            f: &self.f + &other.f,
        })
    }

    /// The difference.
    fn sub(&self, other: &Function) -> PyResult<Function> {
        combined_degree(&self.f, &other.f)?;
        Ok(Function {
            f: &self.f - &other.f,
        })
    }

    /// The product.
    fn mul(&self, other: &Function) -> PyResult<Function> {
        combined_degree(&self.f, &other.f)?;
        Ok(Function {
            f: &self.f * &other.f,
        })
    }

    /// The quotient; dividing by zero is an error.
    fn div(&self, other: &Function) -> PyResult<Function> {
        combined_degree(&self.f, &other.f)?;
        if other.f.num().is_zero() {
            return Err(PyErr::new::<CauerError, _>("division by zero".to_string()));
        }
        self.f
            .checked_div(&other.f)
            .map(|f| Function { f })
            .map_err(|e| PyErr::new::<CauerError, _>(e.to_string()))
    }

    /// Whether two functions are equal exactly.
    fn equals(&self, other: &Function) -> bool {
        self.f == other.f
    }

    fn __str__(&self) -> String {
        self.f.to_string()
    }
}
