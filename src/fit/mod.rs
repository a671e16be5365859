//! From a measured frequency response to a certified passive model (layer 6, `f64` with the exact
//! passivity test of [`crate::passivity`] for one-ports).
//!
//! The pipeline: [`data`] reads the samples (CSV or Touchstone, pure functions of the text);
//! [`vf`] fits a rational model with a common pole set by relaxed vector fitting; [`passive`]
//! assesses its passivity (exactly for a one-port impedance of modest degree, by a named sampled
//! test otherwise) and, when asked, enforces it by residue perturbation and re-certifies; and
//! [`realize_fit`] hands a passive one-port to [`crate::realization`] and reads it in a domain.
//!
//! The model of entry `i` is `H_i(s) = sum_n r_{i,n} / (s - a_n) + d_i + e_i s` (`s` in rad/s).
//! A one-port's model is also returned as a [`RationalFunction<f64>`] (numerator and monic
//! denominator, descending powers at every public boundary).
//!
//! # Errors reported
//! `rms_error` is the root mean square over the frequencies of the pointwise relative error
//! `|H_fit(jw_k) - H(jw_k)| / |H(jw_k)|` (Frobenius norms for a multiport), `max_error` its
//! maximum; `rms_abs_error` is the absolute rms over every entry and frequency (the measure
//! scikit-rf reports).
//!
//! # Order selection
//! [`OrderChoice::Fixed`] fits `N` poles. [`OrderChoice::Tolerance`] fits `N = 1, 2, ...` up to the
//! largest order the data can determine (or the given maximum) and keeps the first whose
//! `rms_error` meets the tolerance; when none does it is [`FitError::NoConvergence`] with the best
//! error reached.
//!
//! # References
//! - B. Gustavsen and A. Semlyen, IEEE Trans. Power Delivery 14 (1999) (vector fitting).
//! - B. Gustavsen, IEEE Trans. Power Delivery 21 (2006) (relaxed vector fitting).
//! - B. Gustavsen and A. Semlyen, IEEE Trans. Power Systems 16 (2001) (residue perturbation).

pub mod bounded_real;
pub mod data;
mod errors;
pub mod figure;
mod lsq;
pub mod passive;
pub mod scattering;
pub mod vf;

pub use data::{
    parse_csv, parse_touchstone, touchstone_extension, CsvOverrides, DataError, FrequencyData,
    FrequencyUnit, Location, PairFormat, Parameter,
};
use errors::dc_check;
pub use errors::{entry_errors, DcCheck};
pub use passive::{assess, Assessment, Enforcement, Violation};
pub use vf::{Asymptote, PoleResidue, StartingPoles, Weighting};

use crate::domain::{self, Circuit, Domain};
use crate::number::{format_f64, Rational};
use crate::poly::RationalFunction;
use crate::realization::{Method, Realization};
use num_complex::Complex64;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};
use std::fmt;
use std::fmt::Write as _;

/// The highest order tried by [`OrderChoice::Tolerance`] unless the data limit is lower.
pub const DEFAULT_MAX_ORDER: usize = 30;

/// How the order is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrderChoice {
    /// Exactly this many poles.
    Fixed(usize),
    /// The lowest order whose relative rms error is at most `tol`, up to `max_order`.
    Tolerance {
        /// The error target (relative rms).
        tol: f64,
        /// The highest order tried.
        max_order: usize,
    },
}

/// The options of a fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// The order.
    pub order: OrderChoice,
    /// The starting poles.
    pub start: StartingPoles,
    /// The weighting; `None` chooses: the data's weights if it has any, `1/|H|` for an
    /// immittance, uniform for scattering parameters.
    pub weighting: Option<Weighting>,
    /// The behaviour at infinity; `None` chooses `Improper` when the magnitude grows like `w` at
    /// the top of the band of a one-port immittance, `Proper` otherwise.
    pub asymptote: Option<Asymptote>,
    /// The most pole relocations per order.
    pub max_iterations: usize,
    /// The relative pole change below which the poles have settled.
    pub pole_tolerance: f64,
    /// Enforce passivity when the fitted model is not passive.
    pub enforce_passivity: bool,
    /// The enforcement margin, relative to the size of the Hermitian part.
    pub margin: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            order: OrderChoice::Tolerance {
                tol: 1e-3,
                max_order: DEFAULT_MAX_ORDER,
            },
            start: StartingPoles::Complex,
            weighting: None,
            asymptote: None,
            max_iterations: 50,
            pole_tolerance: 1e-10,
            enforce_passivity: false,
            margin: 1e-6,
        }
    }
}

/// Errors of the fitting pipeline.
#[derive(Debug, Clone, PartialEq)]
pub enum FitError {
    /// The data could not be read.
    Data(DataError),
    /// Fewer samples than the unknowns of the smallest fit.
    TooFewPoints {
        /// The frequencies given.
        points: usize,
        /// The real unknowns of an order-1 fit (two real equations per frequency).
        unknowns: usize,
    },
    /// The order asked for is more than the data determines.
    OrderTooHigh {
        /// The order asked for.
        order: usize,
        /// The highest order the data determines.
        max: usize,
        /// The frequencies given.
        points: usize,
    },
    /// The order is zero.
    ZeroOrder,
    /// The tolerance is not a positive finite number.
    BadTolerance(f64),
    /// No order up to the limit met the tolerance.
    NoConvergence {
        /// Pole relocations run (at the last order tried).
        iterations: usize,
        /// The last order tried.
        order: usize,
        /// The best relative rms error reached.
        rms_error: f64,
        /// The target, in tolerance mode.
        tolerance: Option<f64>,
        /// Every order tried with its error (tolerance mode).
        trials: Vec<OrderTrial>,
    },
    /// A numerical step failed (an eigenvalue problem, non-finite coefficients).
    Numerical(String),
    /// Passivity enforcement is implemented for immittance parameters only.
    EnforcementUnsupported(Parameter),
    /// Realization needs a one-port.
    NotOnePort {
        /// The port count.
        ports: usize,
    },
    /// The fitted model is not passive, so it cannot be realized with passive elements.
    NotPassive {
        /// Why.
        reasons: Vec<String>,
    },
    /// The realization failed.
    Realization(String),
    /// A resource limit (the order above [`crate::limits::MAX_FIT_ORDER`]).
    Limit(crate::limits::LimitExceeded),
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::Data(e) => write!(f, "{e}"),
            FitError::TooFewPoints { points, unknowns } => write!(
                f,
                "{points} frequencies give {} real equations, fewer than the {unknowns} unknowns \
                 of the smallest fit",
                2 * points
            ),
            FitError::OrderTooHigh { order, max, points } => write!(
                f,
                "order {order} is too high for {points} frequencies: at most {max} poles can be \
                 determined"
            ),
            FitError::ZeroOrder => write!(f, "the order must be at least 1"),
            FitError::BadTolerance(t) => {
                write!(f, "the tolerance must be a positive finite number, got {t}")
            }
            FitError::NoConvergence {
                iterations,
                order,
                rms_error,
                tolerance,
                trials,
            } => match tolerance {
                Some(t) => {
                    write!(
                        f,
                        "no order up to {order} reaches the tolerance {t:e}: the best relative \
                         rms error is {rms_error:.3e} ({iterations} iterations at order {order})"
                    )?;
                    if !trials.is_empty() {
                        write!(f, "\n  orders tried (order: relative rms error):")?;
                        for chunk in trials.chunks(6) {
                            let row: Vec<String> = chunk
                                .iter()
                                .map(|t| format!("{}: {:.3e}", t.order, t.rms_error))
                                .collect();
                            write!(f, "\n    {}", row.join(", "))?;
                        }
                    }
                    write!(
                        f,
                        "\n  help: accept a larger error with --tol {:.0e}, or fix the order with \
                         --order N (the best order above, {})",
                        (rms_error * 2.0).max(*t),
                        trials
                            .iter()
                            .min_by(|a, b| a.rms_error.total_cmp(&b.rms_error))
                            .map_or(*order, |t| t.order)
                    )
                }
                None => write!(
                    f,
                    "the poles did not settle after {iterations} iterations at order {order} \
                     (relative rms error {rms_error:.3e})"
                ),
            },
            FitError::Numerical(e) => write!(f, "numerical failure: {e}"),
            FitError::EnforcementUnsupported(p) => write!(
                f,
                "passivity enforcement of {p:?} parameters is not implemented (immittance \
                 parameters only): convert the data to Y or Z first (`cauer fit FILE --parameter \
                 y --passive` for a Touchstone file); the fit's bounded-real verdict and the \
                 data's own passivity are reported without --passive"
            ),
            FitError::NotOnePort { ports } => write!(
                f,
                "realization of a {ports}-port model is not implemented yet (one-ports only)"
            ),
            FitError::NotPassive { reasons } => write!(
                f,
                "the fitted model is not passive ({}); fit with passivity enforcement",
                reasons.join("; ")
            ),
            FitError::Realization(e) => write!(f, "realization failed: {e}"),
            FitError::Limit(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for FitError {}

impl From<DataError> for FitError {
    fn from(e: DataError) -> Self {
        FitError::Data(e)
    }
}

/// One order tried in tolerance mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderTrial {
    /// The order.
    pub order: usize,
    /// Its relative rms error.
    pub rms_error: f64,
    /// Its iterations.
    pub iterations: usize,
}

/// A fitted, assessed (and possibly enforced) model.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The model (after enforcement when it ran).
    pub model: PoleResidue,
    /// A one-port's model as a rational function.
    pub function: Option<RationalFunction<f64>>,
    /// The parameter of the data.
    pub parameter: Parameter,
    /// Relative rms error over the data (see the module documentation).
    pub rms_error: f64,
    /// Largest pointwise relative error.
    pub max_error: f64,
    /// Absolute rms error over every entry and frequency.
    pub rms_abs_error: f64,
    /// Pole relocations at the final order.
    pub iterations: usize,
    /// Whether the poles settled.
    pub converged: bool,
    /// The asymptote used.
    pub asymptote: Asymptote,
    /// The weighting used, in words.
    pub weighting: &'static str,
    /// The orders tried (tolerance mode).
    pub trials: Vec<OrderTrial>,
    /// The passivity of the returned model.
    pub passivity: Assessment,
    /// The passivity of the unenforced fit, when enforcement ran.
    pub passivity_before: Option<Assessment>,
    /// The enforcement, when it ran.
    pub enforcement: Option<Enforcement>,
    /// The frequencies (rad/s) of the data.
    pub omega: Vec<f64>,
    /// The data.
    pub data: Vec<Vec<Complex64>>,
    /// Each entry's relative rms error (row-major), see [`entry_errors`].
    pub entry_errors: Vec<f64>,
    /// The fit's value at a DC sample (w = 0) against the sample, when the data has one.
    pub dc: Option<DcCheck>,
}

fn pair(z: &Complex64) -> [f64; 2] {
    [z.re, z.im]
}

impl Serialize for PoleResidue {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("PoleResidue", 5)?;
        st.serialize_field("ports", &self.ports)?;
        st.serialize_field("poles", &self.poles.iter().map(pair).collect::<Vec<_>>())?;
        st.serialize_field(
            "residues",
            &self
                .residues
                .iter()
                .map(|r| r.iter().map(pair).collect::<Vec<_>>())
                .collect::<Vec<_>>(),
        )?;
        st.serialize_field("d", &self.d)?;
        st.serialize_field("e", &self.e)?;
        st.end()
    }
}

/// A rational function as `{"num": [...], "den": [...]}`, descending powers.
#[derive(Debug, Clone, Serialize)]
pub struct Coefficients {
    /// The numerator, descending.
    pub num: Vec<f64>,
    /// The monic denominator, descending.
    pub den: Vec<f64>,
}

impl Coefficients {
    /// The coefficients of `f`.
    pub fn of(f: &RationalFunction<f64>) -> Self {
        Coefficients {
            num: f.num().descending(),
            den: f.den().descending(),
        }
    }
}

impl Serialize for Fit {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Fit", 18)?;
        st.serialize_field("order", &self.model.order())?;
        st.serialize_field("ports", &self.model.ports)?;
        st.serialize_field("parameter", &self.parameter)?;
        st.serialize_field(
            "poles",
            &self.model.poles.iter().map(pair).collect::<Vec<_>>(),
        )?;
        st.serialize_field("function", &self.function.as_ref().map(Coefficients::of))?;
        st.serialize_field("model", &self.model)?;
        st.serialize_field("rms_error", &self.rms_error)?;
        st.serialize_field("max_error", &self.max_error)?;
        st.serialize_field("rms_abs_error", &self.rms_abs_error)?;
        st.serialize_field("iterations", &self.iterations)?;
        st.serialize_field("converged", &self.converged)?;
        st.serialize_field("asymptote", self.asymptote.name())?;
        st.serialize_field("weighting", self.weighting)?;
        st.serialize_field("trials", &self.trials)?;
        st.serialize_field("passivity", &self.passivity)?;
        st.serialize_field("passivity_before", &self.passivity_before)?;
        st.serialize_field("enforcement", &self.enforcement)?;
        st.serialize_field("entry_errors", &self.entry_errors)?;
        st.serialize_field("dc", &self.dc)?;
        st.end()
    }
}

/// `(relative rms, relative max, absolute rms)` errors of `model` over the data.
pub fn errors(model: &PoleResidue, omega: &[f64], h: &[Vec<Complex64>]) -> (f64, f64, f64) {
    let mut sum_rel = 0.0;
    let mut max_rel: f64 = 0.0;
    let mut sum_abs = 0.0;
    let mut count = 0usize;
    for (w, row) in omega.iter().zip(h) {
        let m = model.eval(Complex64::new(0.0, *w));
        let d: f64 = m.iter().zip(row).map(|(a, b)| (a - b).norm_sqr()).sum();
        let n: f64 = row.iter().map(|z| z.norm_sqr()).sum();
        let rel = if n > 0.0 { (d / n).sqrt() } else { d.sqrt() };
        sum_rel += rel * rel;
        max_rel = max_rel.max(rel);
        sum_abs += d;
        count += row.len();
    }
    let k = omega.len().max(1) as f64;
    (
        (sum_rel / k).sqrt(),
        max_rel,
        (sum_abs / count.max(1) as f64).sqrt(),
    )
}

/// The largest order the data determines.
pub fn max_order(points: usize, asym: Asymptote) -> usize {
    // 2K real equations for 2N + nd + 1 unknowns.
    (2 * points).saturating_sub(asym.unknowns() + 1) / 2
}

fn choose_asymptote(data: &FrequencyData) -> Asymptote {
    if data.ports != 1 || !data.parameter.is_immittance() || data.len() < 4 {
        return Asymptote::Proper;
    }
    let k = data.len();
    let m = (k / 10).max(2).min(k - 1);
    let (w1, w2) = (data.omega[k - 1 - m], data.omega[k - 1]);
    let (h1, h2) = (
        data.values[k - 1 - m][0].norm(),
        data.values[k - 1][0].norm(),
    );
    if h1 <= 0.0 || h2 <= 0.0 {
        return Asymptote::Proper;
    }
    let slope = (h2 / h1).ln() / (w2 / w1).ln();
    if slope > 0.5 {
        Asymptote::Improper
    } else {
        Asymptote::Proper
    }
}

fn choose_weighting(data: &FrequencyData, given: &Option<Weighting>) -> (Weighting, &'static str) {
    match given {
        Some(Weighting::Uniform) => (Weighting::Uniform, "uniform"),
        Some(Weighting::InverseMagnitude) => (Weighting::InverseMagnitude, "inverse_magnitude"),
        Some(Weighting::InverseSqrtMagnitude) => {
            (Weighting::InverseSqrtMagnitude, "inverse_sqrt_magnitude")
        }
        Some(Weighting::User(w)) => (Weighting::User(w.clone()), "user"),
        None => match &data.weights {
            Some(w) => (Weighting::User(w.clone()), "user"),
            None if data.parameter.is_immittance() => {
                (Weighting::InverseMagnitude, "inverse_magnitude")
            }
            None => (Weighting::Uniform, "uniform"),
        },
    }
}

fn vf_error(e: vf::VfError) -> FitError {
    match e {
        vf::VfError::TooFewPoints { points, unknowns } => {
            FitError::TooFewPoints { points, unknowns }
        }
        vf::VfError::Eigenvalues => FitError::Numerical("the pole relocation eigenvalues".into()),
        vf::VfError::BadStart(s) => FitError::Numerical(s),
    }
}

/// Fits a rational model to `data` (see the module documentation).
pub fn fit(data: &FrequencyData, options: &FitOptions) -> Result<Fit, FitError> {
    if data.is_empty() {
        return Err(FitError::Data(DataError::Empty));
    }
    data.validate()?;
    let asym = options.asymptote.unwrap_or_else(|| choose_asymptote(data));
    let (weighting, weighting_name) = choose_weighting(data, &options.weighting);
    let k = data.len();
    let limit = max_order(k, asym);
    if limit == 0 {
        return Err(FitError::TooFewPoints {
            points: k,
            unknowns: vf::unknowns(1, asym),
        });
    }
    let run = |order: usize| {
        vf::vector_fit(
            &data.omega,
            &data.values,
            data.ports,
            order,
            &options.start,
            &weighting,
            asym,
            options.max_iterations,
            options.pole_tolerance,
        )
        .map_err(vf_error)
    };
    let mut trials = Vec::new();
    let result = match options.order {
        OrderChoice::Fixed(0) => return Err(FitError::ZeroOrder),
        OrderChoice::Fixed(n) => {
            if n > limit {
                return Err(FitError::OrderTooHigh {
                    order: n,
                    max: limit,
                    points: k,
                });
            }
            if n > crate::limits::MAX_FIT_ORDER {
                return Err(FitError::Limit(crate::limits::LimitExceeded::new(
                    "the fit order",
                    n,
                    crate::limits::MAX_FIT_ORDER,
                    "cauer::limits::MAX_FIT_ORDER",
                )));
            }
            // Poles that keep moving (noise fitted by surplus poles) still give a usable model:
            // it is returned with `converged = false` and the iterations run.
            run(n)?
        }
        OrderChoice::Tolerance { tol, max_order } => {
            if !(tol > 0.0 && tol.is_finite()) {
                return Err(FitError::BadTolerance(tol));
            }
            let top = max_order.min(limit).clamp(1, crate::limits::MAX_FIT_ORDER);
            let mut best: Option<(f64, vf::VfResult)> = None;
            let mut found = None;
            for n in 1..=top {
                let r = match options.start {
                    // Given poles fix the order.
                    StartingPoles::Given(ref p) if p.len() != n => continue,
                    _ => run(n)?,
                };
                let (rms, _, _) = errors(&r.model, &data.omega, &data.values);
                trials.push(OrderTrial {
                    order: n,
                    rms_error: rms,
                    iterations: r.iterations,
                });
                if rms <= tol {
                    found = Some(r);
                    break;
                }
                if best.as_ref().is_none_or(|(b, _)| rms < *b) {
                    best = Some((rms, r));
                }
            }
            match found {
                Some(r) => r,
                None => {
                    let (rms, r) = best.ok_or(FitError::ZeroOrder)?;
                    return Err(FitError::NoConvergence {
                        iterations: r.iterations,
                        order: top,
                        rms_error: rms,
                        tolerance: Some(tol),
                        trials,
                    });
                }
            }
        }
    };
    let mut model = result.model;
    if model
        .poles
        .iter()
        .chain(model.residues.iter().flatten())
        .any(|z| !z.re.is_finite() || !z.im.is_finite())
        || model.d.iter().chain(&model.e).any(|x| !x.is_finite())
    {
        return Err(FitError::Numerical("the fitted model is not finite".into()));
    }
    let mut passivity = assess(&model, data.parameter, &data.omega);
    let mut passivity_before = None;
    let mut enforcement = None;
    if options.enforce_passivity && !passivity.positive_real {
        if !data.parameter.is_immittance() {
            return Err(FitError::EnforcementUnsupported(data.parameter));
        }
        let (enf, after) = passive::enforce(
            &mut model,
            data.parameter,
            &data.omega,
            &data.values,
            &weighting,
            options.margin,
        );
        passivity_before = Some(std::mem::replace(&mut passivity, after));
        enforcement = Some(enf);
    }
    let (rms_error, max_error, rms_abs_error) = errors(&model, &data.omega, &data.values);
    let function = (model.ports == 1).then(|| model.entry_function(0));
    Ok(Fit {
        function,
        parameter: data.parameter,
        rms_error,
        max_error,
        rms_abs_error,
        iterations: result.iterations,
        converged: result.converged,
        asymptote: asym,
        weighting: weighting_name,
        trials,
        passivity,
        passivity_before,
        enforcement,
        entry_errors: entry_errors(&model, &data.omega, &data.values),
        dc: dc_check(&model, &data.omega, &data.values),
        model,
        omega: data.omega.clone(),
        data: data.values.clone(),
    })
}

/// Reads `contents` as the format its file name says (`.csv`, or a Touchstone extension such as
/// `.s2p`, `.z1p`), with CSV overrides. The name is used only for its extension.
pub fn read_data(
    file_name: &str,
    contents: &str,
    csv: CsvOverrides,
) -> Result<FrequencyData, DataError> {
    match touchstone_extension(file_name) {
        Some((param, ports)) => data::parse_touchstone_with(contents, Some(ports), Some(param)),
        None if file_name.to_ascii_lowercase().ends_with(".ts") => parse_touchstone(contents, None),
        None => parse_csv(contents, csv),
    }
}

/// Reads and fits a data file's contents in one call: the entry point for the `.bg` statement
/// `fit NAME from "FILE" [order N | tol E] [passive]`.
pub fn fit_contents(
    file_name: &str,
    contents: &str,
    options: &FitOptions,
) -> Result<Fit, FitError> {
    let data = read_data(file_name, contents, CsvOverrides::default())?;
    fit(&data, options)
}

/// A fitted one-port realized as a network in a domain.
#[derive(Debug, Clone)]
pub struct FitRealization {
    /// The exact function realized (the rationals of the fitted `f64` coefficients).
    pub function: RationalFunction<Rational>,
    /// The verified realization.
    pub realization: Realization,
    /// The network read in the domain.
    pub circuit: Circuit,
    /// The relative rms deviation of the network's impedance from the data.
    pub data_rms_error: f64,
    /// The largest pointwise relative deviation from the data.
    pub data_max_error: f64,
}

/// Realizes a passive fitted one-port with `method` and reads it in `domain`. As `cauer realize`
/// does, `auto` outside the plain electrical reading leaves out coupled inductors.
pub fn realize_fit(fit: &Fit, method: Method, domain: &Domain) -> Result<FitRealization, FitError> {
    let Some(f) = &fit.function else {
        return Err(FitError::NotOnePort {
            ports: fit.model.ports,
        });
    };
    if !fit.passivity.positive_real {
        return Err(FitError::NotPassive {
            reasons: fit.passivity.reasons.clone(),
        });
    }
    let exact = RationalFunction::<Rational>::from_f64_exact(f)
        .map_err(|e| FitError::Numerical(e.to_string()))?;
    let (realization, circuit) = domain::realize_in(&exact, method, domain).map_err(|e| {
        // The message with its causes: "the realization failed: ...".
        let mut message = e.to_string();
        let mut cause = std::error::Error::source(&e);
        while let Some(c) = cause {
            message.push_str(&format!(": {c}"));
            cause = c.source();
        }
        FitError::Realization(message)
    })?;
    let mut sum = 0.0;
    let mut worst: f64 = 0.0;
    for (w, row) in fit.omega.iter().zip(&fit.data) {
        let z = realization.network.impedance_at(Complex64::new(0.0, *w));
        let rel = (z - row[0]).norm() / row[0].norm().max(f64::MIN_POSITIVE);
        sum += rel * rel;
        worst = worst.max(rel);
    }
    Ok(FitRealization {
        function: exact,
        realization,
        circuit,
        data_rms_error: (sum / fit.omega.len().max(1) as f64).sqrt(),
        data_max_error: worst,
    })
}

/// The fit in words for people: order, errors, poles, function, passivity (with the test used)
/// and the enforcement, one item a line.
pub fn render_text(r: &Fit) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "order {} ({}-port, {} asymptote, {} weighting), {} iterations{}",
        r.model.order(),
        r.model.ports,
        r.asymptote.name(),
        r.weighting,
        r.iterations,
        if r.converged {
            ""
        } else {
            " (poles not settled)"
        }
    );
    let _ = writeln!(
        out,
        "relative error over the data: rms {} max {}",
        format_f64(r.rms_error, 4),
        format_f64(r.max_error, 4)
    );
    if r.model.ports > 1 {
        let p = r.model.ports;
        let name = match r.parameter {
            Parameter::S => "S",
            Parameter::Y => "Y",
            Parameter::Z => "Z",
            Parameter::H => "H",
            Parameter::G => "G",
            Parameter::Unknown => "H",
        };
        let row: Vec<String> = r
            .entry_errors
            .iter()
            .enumerate()
            .map(|(i, e)| format!("{name}{}{} {}", i / p + 1, i % p + 1, format_f64(*e, 3)))
            .collect();
        let _ = writeln!(out, "relative rms error per entry: {}", row.join(", "));
    }
    if let Some(dc) = &r.dc {
        let text = |v: &[Complex64]| {
            v.iter()
                .map(|z| crate::number::complex_text(*z))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            out,
            "at w = 0 (the DC sample): fit {} against the sample {} (relative error {})",
            text(&dc.model),
            text(&dc.data),
            format_f64(dc.relative_error, 3)
        );
    }
    let _ = writeln!(out, "poles:");
    for p in &r.model.poles {
        let _ = writeln!(out, "  {}", crate::number::complex_text(*p));
    }
    if let Some(f) = &r.function {
        let _ = writeln!(out, "function: {f}");
    }
    let _ = writeln!(
        out,
        "passivity ({}): {}",
        r.passivity.test,
        if r.passivity.positive_real {
            "passive"
        } else {
            "NOT passive"
        }
    );
    for reason in &r.passivity.reasons {
        let _ = writeln!(out, "  {reason}");
    }
    if let Some(b) = &r.passivity_before {
        let _ = writeln!(
            out,
            "before enforcement ({}): {}",
            b.test,
            if b.positive_real {
                "passive"
            } else {
                "NOT passive"
            }
        );
        for reason in &b.reasons {
            let _ = writeln!(out, "  {reason}");
        }
    }
    if let Some(e) = &r.enforcement {
        let _ = writeln!(
            out,
            "enforcement: {} rounds, rms error {} -> {} (added {}), max model change {}",
            e.rounds,
            format_f64(e.rms_error_before, 4),
            format_f64(e.rms_error_after, 4),
            format_f64(e.added_error, 3),
            format_f64(e.max_change, 3)
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spring_damper_inerter(s: Complex64) -> Complex64 {
        // c1 + b s + k c2 / (c2 s + k): a damper, an inerter and a Maxwell branch in parallel.
        let (c1, b, k, c2) = (50.0, 2.0, 400.0, 30.0);
        c1 + b * s + k * c2 / (c2 * s + k)
    }

    fn sampled(f: impl Fn(Complex64) -> Complex64) -> FrequencyData {
        let omega = crate::poly::logspace(0.1, 1000.0, 120);
        let values = omega.iter().map(|w| f(Complex64::new(0.0, *w))).collect();
        let mut d = FrequencyData::one_port(omega, values).unwrap();
        d.parameter = Parameter::Z;
        d
    }

    #[test]
    fn fits_and_certifies_a_mechanical_impedance() {
        let data = sampled(spring_damper_inerter);
        let opts = FitOptions {
            order: OrderChoice::Tolerance {
                tol: 1e-8,
                max_order: 6,
            },
            ..FitOptions::default()
        };
        let fit = fit(&data, &opts).unwrap();
        assert_eq!(fit.asymptote, Asymptote::Improper);
        assert_eq!(fit.model.order(), 1);
        assert!((fit.model.poles[0].re + 400.0 / 30.0).abs() < 1e-8 * 13.4);
        assert!(fit.rms_error < 1e-10, "{}", fit.rms_error);
        assert!(fit.passivity.positive_real);
        assert_eq!(fit.passivity.test, "exact");
        let r = realize_fit(
            &fit,
            Method::Auto,
            &Domain::Translational {
                frame: domain::Frame::Floating,
            },
        )
        .unwrap();
        assert!(r.data_rms_error < 1e-8);
    }

    #[test]
    fn order_errors() {
        let data = sampled(spring_damper_inerter);
        let e = fit(
            &data,
            &FitOptions {
                order: OrderChoice::Fixed(500),
                ..FitOptions::default()
            },
        )
        .unwrap_err();
        assert!(
            matches!(e, FitError::OrderTooHigh { order: 500, .. }),
            "{e}"
        );
        let e = fit(
            &data,
            &FitOptions {
                order: OrderChoice::Tolerance {
                    tol: 1e-30,
                    max_order: 3,
                },
                ..FitOptions::default()
            },
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                FitError::NoConvergence {
                    tolerance: Some(_),
                    ..
                }
            ),
            "{e}"
        );
        // An order the data could determine but above the resource limit.
        let many = FrequencyData::one_port(
            crate::poly::logspace(0.1, 10.0, 400),
            vec![Complex64::new(1.0, 0.0); 400],
        )
        .unwrap();
        let e = fit(
            &many,
            &FitOptions {
                order: OrderChoice::Fixed(crate::limits::MAX_FIT_ORDER + 1),
                ..FitOptions::default()
            },
        )
        .unwrap_err();
        assert!(
            matches!(e, FitError::Limit(_)) && e.to_string().contains("MAX_FIT_ORDER"),
            "{e}"
        );
        // Data built by hand is checked like a file.
        let mut bad = sampled(spring_damper_inerter);
        bad.values[3] = vec![Complex64::new(1.0, 0.0); 2];
        assert!(matches!(
            fit(&bad, &FitOptions::default()),
            Err(FitError::Data(DataError::Shape { .. }))
        ));
        let mut bad = sampled(spring_damper_inerter);
        bad.omega[5] = bad.omega[4];
        assert!(matches!(
            fit(&bad, &FitOptions::default()),
            Err(FitError::Data(DataError::NonIncreasingFrequency {
                at: Location { line: 6, .. },
                ..
            }))
        ));
        let mut bad = sampled(spring_damper_inerter);
        bad.values[0][0].im = f64::NAN;
        assert!(matches!(
            fit(&bad, &FitOptions::default()),
            Err(FitError::Data(DataError::NotFinite { .. }))
        ));
        let mut bad = sampled(spring_damper_inerter);
        bad.weights = Some(vec![1.0; 3]);
        assert!(matches!(
            fit(&bad, &FitOptions::default()),
            Err(FitError::Data(DataError::Shape { .. }))
        ));
        let tiny = FrequencyData::one_port(vec![1.0], vec![Complex64::new(1.0, 0.0)]).unwrap();
        let e = fit(&tiny, &FitOptions::default()).unwrap_err();
        assert!(matches!(e, FitError::TooFewPoints { points: 1, .. }), "{e}");
    }
}
