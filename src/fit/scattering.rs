//! Measured scattering data: conversion between S, Z and Y samples, and the data's own passivity
//! (numerical, `f64`, per frequency; layer of [`crate::fit`]).
//!
//! With the file's real reference resistance `R` at every port (Touchstone's `R`, default 50 ohm),
//! the conversions at each frequency are
//!
//! $$ Z = R (I + S)(I - S)^{-1},\quad S = (Z - R I)(Z + R I)^{-1},\quad Y = Z^{-1}, $$
//!
//! the power-wave definition (for a real `R` the same as scikit-rf's `s2z`/`z2s` with any
//! `s_def`). A frequency where `I - S` (or `Z + R I`, or `Z`) is singular has no converted value
//! and is an error naming that frequency.
//!
//! Passivity of samples: a scattering matrix is passive (bounded real) at `w` when its largest
//! singular value is at most 1, equivalently when the smallest eigenvalue of `I - S^H S`, which is
//! `1 - sigma_max^2`, is non-negative; an immittance when the smallest eigenvalue of its Hermitian
//! part `(H + H^H)/2` is non-negative. [`data_passivity`] reports the worst frequency of the
//! data, so that a fit is not blamed for the data's own violations.

use super::data::{DataError, FrequencyData, Parameter};
use nalgebra::{DMatrix, SymmetricEigen, SVD};
use num_complex::Complex64;
use serde::Serialize;

/// The samples' passivity (see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DataPassivity {
    /// What the data are.
    pub parameter: Parameter,
    /// Whether every sample is passive (within `1e-12`).
    pub passive: bool,
    /// What is measured: `largest singular value of S` or `smallest eigenvalue of the Hermitian
    /// part`.
    pub measure: &'static str,
    /// The measure at each frequency.
    pub values: Vec<f64>,
    /// The frequency (rad/s) of the worst sample.
    pub worst_omega: f64,
    /// The measure there (`sigma_max` for S).
    pub worst_value: f64,
    /// The smallest eigenvalue there (of `I - S^H S` for S, of the Hermitian part otherwise).
    pub min_eigenvalue: f64,
    /// How many samples are not passive.
    pub violating_samples: usize,
}

fn matrix(row: &[Complex64], p: usize) -> DMatrix<Complex64> {
    DMatrix::from_row_slice(p, p, row)
}

/// The inverse of `m`, `None` when `m` is singular to working precision (a condition number
/// `||m|| ||m^-1||` above `1e12`, Frobenius norms).
fn inverse(m: &DMatrix<Complex64>) -> Option<DMatrix<Complex64>> {
    let inv = m.clone().try_inverse()?;
    let cond = m.norm() * inv.norm();
    (cond.is_finite() && cond <= 1e12).then_some(inv)
}

fn row(m: &DMatrix<Complex64>) -> Vec<Complex64> {
    let p = m.nrows();
    (0..p * p).map(|k| m[(k / p, k % p)]).collect()
}

/// The passivity of each sample of `data` (S, or an immittance).
pub fn data_passivity(data: &FrequencyData) -> DataPassivity {
    let p = data.ports;
    let scattering = data.parameter == Parameter::S;
    let mut values = Vec::with_capacity(data.len());
    let mut min_eigs = Vec::with_capacity(data.len());
    for r in &data.values {
        let m = matrix(r, p);
        if scattering {
            let sigma = SVD::new(m, false, false)
                .singular_values
                .iter()
                .copied()
                .fold(0.0, f64::max);
            values.push(sigma);
            min_eigs.push(1.0 - sigma * sigma);
        } else {
            let herm = (&m + m.adjoint()) * Complex64::new(0.5, 0.0);
            let lam = SymmetricEigen::new(herm)
                .eigenvalues
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            values.push(lam);
            min_eigs.push(lam);
        }
    }
    let worst = (0..min_eigs.len())
        .min_by(|&a, &b| min_eigs[a].total_cmp(&min_eigs[b]))
        .unwrap_or(0);
    let tol = 1e-12;
    let violating_samples = min_eigs.iter().filter(|&&x| x < -tol).count();
    DataPassivity {
        parameter: data.parameter,
        passive: violating_samples == 0,
        measure: if scattering {
            "largest singular value of S"
        } else {
            "smallest eigenvalue of the Hermitian part"
        },
        worst_omega: data.omega.get(worst).copied().unwrap_or(0.0),
        worst_value: values.get(worst).copied().unwrap_or(0.0),
        min_eigenvalue: min_eigs.get(worst).copied().unwrap_or(0.0),
        values,
        violating_samples,
    }
}

/// The data converted to another parameter (`S`, `Z` or `Y`), with the data's reference
/// resistance (50 ohm when the file gives none). The same parameter returns the data unchanged.
pub fn convert_data(data: &FrequencyData, to: Parameter) -> Result<FrequencyData, DataError> {
    let from = data.parameter;
    let supported = |p: Parameter| matches!(p, Parameter::S | Parameter::Z | Parameter::Y);
    if from == to {
        return Ok(data.clone());
    }
    if !supported(from) || !supported(to) {
        return Err(DataError::Shape {
            what: format!(
                "a conversion from {from:?} to {to:?} parameters (S, Z and Y convert into each \
                 other)"
            ),
        });
    }
    let r = data.reference.unwrap_or(50.0);
    let p = data.ports;
    let id = DMatrix::<Complex64>::identity(p, p);
    let rc = Complex64::new(r, 0.0);
    debug_assert!(from != to);
    let mut values = Vec::with_capacity(data.len());
    for (k, sample) in data.values.iter().enumerate() {
        let m = matrix(sample, p);
        let singular = |what: &str| DataError::Shape {
            what: format!(
                "a {to:?} value at sample {} (w = {:e} rad/s): {what} is singular there",
                k + 1,
                data.omega[k]
            ),
        };
        // One inverse each, never through a third form (a series element has Y but no Z: going
        // through Z would invert a singular matrix).
        let g = Complex64::new(1.0 / r, 0.0);
        let out = match (from, to) {
            (Parameter::S, Parameter::Z) => {
                (&id + &m) * inverse(&(&id - &m)).ok_or_else(|| singular("I - S"))? * rc
            }
            (Parameter::S, _) => {
                (&id - &m) * inverse(&(&id + &m)).ok_or_else(|| singular("I + S"))? * g
            }
            (Parameter::Z, Parameter::S) => {
                (&m - &id * rc) * inverse(&(&m + &id * rc)).ok_or_else(|| singular("Z + R I"))?
            }
            (Parameter::Y, Parameter::S) => {
                (&id - &m * rc) * inverse(&(&id + &m * rc)).ok_or_else(|| singular("I + R Y"))?
            }
            (Parameter::Z, _) => inverse(&m).ok_or_else(|| singular("Z"))?,
            _ => inverse(&m).ok_or_else(|| singular("Y"))?,
        };
        let v = row(&out);
        if v.iter().any(|x| !x.re.is_finite() || !x.im.is_finite()) {
            return Err(singular("the conversion"));
        }
        values.push(v);
    }
    Ok(FrequencyData {
        values,
        parameter: to,
        ..data.clone()
    })
}

/// The frequency unit of a Touchstone file's option line (`# GHz S MA R 50`): its name and the
/// number of rad/s in one unit; GHz when the line does not say (the specification's default),
/// `None` when the text has no option line.
pub fn touchstone_unit(text: &str) -> Option<(&'static str, f64)> {
    let line = text
        .lines()
        .map(|l| l.split('!').next().unwrap_or("").trim())
        .find(|l| l.starts_with('#'))?;
    let two_pi = 2.0 * std::f64::consts::PI;
    let unit = line[1..]
        .split_whitespace()
        .find_map(|t| match t.to_ascii_uppercase().as_str() {
            "HZ" => Some(("Hz", two_pi)),
            "KHZ" => Some(("kHz", two_pi * 1e3)),
            "MHZ" => Some(("MHz", two_pi * 1e6)),
            "GHZ" => Some(("GHz", two_pi * 1e9)),
            _ => None,
        });
    Some(unit.unwrap_or(("GHz", two_pi * 1e9)))
}

/// The band of the data, with the unit its frequencies are reported in (the file's: GHz for a
/// Touchstone file in GHz, rad/s for a CSV in rad/s); `per_unit` is rad/s per unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DataBand {
    /// The lowest sample, rad/s (0 with a DC sample).
    pub omega_lo: f64,
    /// The highest sample, rad/s.
    pub omega_hi: f64,
    /// The unit frequencies are reported in.
    pub unit: String,
    /// rad/s per `unit`.
    pub per_unit: f64,
}

impl DataBand {
    /// The band of `data`, reported in `unit` (`per_unit` rad/s each).
    pub fn of(data: &FrequencyData, unit: &str, per_unit: f64) -> Self {
        Self {
            omega_lo: data.omega.first().copied().unwrap_or(0.0),
            omega_hi: data.omega.last().copied().unwrap_or(0.0),
            unit: unit.to_string(),
            per_unit,
        }
    }

    /// Whether `omega` (rad/s) lies outside the band (a model's value there is extrapolated).
    pub fn outside(&self, omega: f64) -> bool {
        omega < self.omega_lo * (1.0 - 1e-12) || omega > self.omega_hi * (1.0 + 1e-12)
    }
}

/// The document of `cauer fit --json` (and of the Python `FitResult.to_dict`): the fit, the
/// data's own passivity (`data_passivity`), the band of the data (`data_band`), and each
/// passivity violation of the model (before and after enforcement) flagged `extrapolation`
/// when its worst frequency lies outside the band.
pub fn fit_document(
    result: &super::Fit,
    data: &FrequencyData,
    band: &DataBand,
) -> serde_json::Value {
    let mut doc = serde_json::to_value(result).unwrap_or(serde_json::Value::Null);
    doc["data_passivity"] = serde_json::to_value(data_passivity(data)).unwrap_or_default();
    doc["data_band"] = serde_json::to_value(band).unwrap_or_default();
    for (key, assessment) in [
        ("passivity", Some(&result.passivity)),
        ("passivity_before", result.passivity_before.as_ref()),
    ] {
        let Some(assessment) = assessment else {
            continue;
        };
        for (i, v) in assessment.violations.iter().enumerate() {
            doc[key]["violations"][i]["extrapolation"] =
                serde_json::json!(band.outside(v.omega_worst));
        }
    }
    doc
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_port(
        omega: Vec<f64>,
        values: Vec<Vec<Complex64>>,
        parameter: Parameter,
    ) -> FrequencyData {
        FrequencyData {
            omega,
            ports: 2,
            values,
            parameter,
            reference: Some(50.0),
            weights: None,
        }
    }

    fn c(re: f64) -> Complex64 {
        Complex64::new(re, 0.0)
    }

    #[test]
    fn s_to_z_and_back_by_hand() {
        // Z = [[1, 2], [3, 4]] with R = 50: S11 = -221/229, S12 = 50/687, S21 = 25/229 (the
        // exact conversion of `cauer twoport --matrix z 1 2 3 4 --form s`; scikit-rf's z2s).
        let z = two_port(
            vec![1.0],
            vec![vec![c(1.0), c(2.0), c(3.0), c(4.0)]],
            Parameter::Z,
        );
        let s = convert_data(&z, Parameter::S).unwrap();
        let v = &s.values[0];
        assert!((v[0].re + 221.0 / 229.0).abs() < 1e-14);
        assert!((v[1].re - 50.0 / 687.0).abs() < 1e-14);
        assert!((v[2].re - 25.0 / 229.0).abs() < 1e-14);
        let back = convert_data(&s, Parameter::Z).unwrap();
        for (a, b) in back.values[0].iter().zip(&z.values[0]) {
            assert!((a - b).norm() < 1e-11, "{a} {b}");
        }
        let y = convert_data(&s, Parameter::Y).unwrap();
        // Y = Z^-1 = [[-2, 1], [3/2, -1/2]].
        assert!((y.values[0][0].re + 2.0).abs() < 1e-12);
        assert!((y.values[0][2].re - 1.5).abs() < 1e-12);
        // A series 50 ohm (S11 = 1/3, S21 = 2/3 in floats): I - S is singular, so no Z, but
        // Y = [[1, -1], [-1, 1]] / 50 is accurate.
        let third = 1.0 / 3.0;
        let series = two_port(
            vec![1.0],
            vec![vec![c(third), c(2.0 * third), c(2.0 * third), c(third)]],
            Parameter::S,
        );
        let y = convert_data(&series, Parameter::Y).unwrap();
        for (a, b) in y.values[0].iter().zip([0.02, -0.02, -0.02, 0.02]) {
            assert!((a.re - b).abs() < 1e-15 && a.im == 0.0, "{a}");
        }
        assert!(convert_data(&series, Parameter::Z).is_err());
        // A matched through line (S = [[0, 1], [1, 0]]) has I - S singular: no Z.
        let thru = two_port(
            vec![1.0],
            vec![vec![c(0.0), c(1.0), c(1.0), c(0.0)]],
            Parameter::S,
        );
        let e = convert_data(&thru, Parameter::Z).unwrap_err();
        assert!(e.to_string().contains("I - S"), "{e}");
    }

    #[test]
    fn passivity_of_samples() {
        // |S21| = 1.318 at the second frequency: sigma_max = 1.318 and 1 - 1.318^2 = -0.737.
        let s = two_port(
            vec![1.0, 2.0],
            vec![
                vec![c(0.1), c(0.5), c(0.5), c(0.1)],
                vec![c(0.0), c(0.0), c(1.318), c(0.0)],
            ],
            Parameter::S,
        );
        let d = data_passivity(&s);
        assert!(!d.passive);
        assert_eq!(d.violating_samples, 1);
        assert_eq!(d.worst_omega, 2.0);
        assert!((d.worst_value - 1.318).abs() < 1e-12);
        assert!((d.min_eigenvalue - (1.0 - 1.318f64 * 1.318)).abs() < 1e-12);
        assert!((d.values[0] - 0.6).abs() < 1e-12);
        // A resistive Z is passive; a negative resistance is not.
        let z = two_port(
            vec![1.0],
            vec![vec![c(2.0), c(1.0), c(1.0), c(-1.0)]],
            Parameter::Z,
        );
        let d = data_passivity(&z);
        assert!(!d.passive);
        assert!((d.min_eigenvalue - (0.5 - 3.25f64.sqrt())).abs() < 1e-12);
    }

    #[test]
    fn units_of_option_lines() {
        assert_eq!(
            touchstone_unit("! c\n# GHz S MA R 50\n1 2 3").unwrap().0,
            "GHz"
        );
        assert_eq!(touchstone_unit("# hz z ri\n").unwrap().0, "Hz");
        assert_eq!(touchstone_unit("# S RI R 50\n").unwrap().0, "GHz");
        assert!(touchstone_unit("1 2 3\n").is_none());
    }
}
