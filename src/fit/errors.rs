//! The errors of a fit entry by entry, and the fit against a DC sample (`f64`).

use super::pair;
use super::vf::PoleResidue;
use num_complex::Complex64;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// The fitted model at `w = 0` against a DC sample.
#[derive(Debug, Clone, PartialEq)]
pub struct DcCheck {
    /// The sample, row-major.
    pub data: Vec<Complex64>,
    /// The model's value at `s = 0`, row-major.
    pub model: Vec<Complex64>,
    /// `||model - data|| / ||data||` (the absolute difference when the sample is zero).
    pub relative_error: f64,
}

impl Serialize for DcCheck {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("DcCheck", 3)?;
        st.serialize_field("data", &self.data.iter().map(pair).collect::<Vec<_>>())?;
        st.serialize_field("model", &self.model.iter().map(pair).collect::<Vec<_>>())?;
        st.serialize_field("relative_error", &self.relative_error)?;
        st.end()
    }
}

/// Each entry's relative rms error, row-major:
/// $e_{ij} = \sqrt{\sum_k |\hat H_{ij}(j w_k) - H_{ij}(j w_k)|^2 / \sum_k |H_{ij}(j w_k)|^2}$,
/// the rms of the entry's error over the rms of the entry's data (the absolute rms error when the
/// entry's data is zero). The overall `rms_error` of a [`Fit`](super::Fit) is the rms over frequencies of
/// the pointwise relative error $\|\hat H(j w_k) - H(j w_k)\|_F / \|H(j w_k)\|_F$, so a
/// small entry (a transmission `S12` next to a large `S11`) can hide in it: these show it.
pub fn entry_errors(model: &PoleResidue, omega: &[f64], h: &[Vec<Complex64>]) -> Vec<f64> {
    let n = h.first().map_or(0, Vec::len);
    let mut err = vec![0.0; n];
    let mut norm = vec![0.0; n];
    for (w, row) in omega.iter().zip(h) {
        let m = model.eval(Complex64::new(0.0, *w));
        for (i, (a, b)) in m.iter().zip(row).enumerate() {
            err[i] += (a - b).norm_sqr();
            norm[i] += b.norm_sqr();
        }
    }
    err.iter()
        .zip(&norm)
        .map(|(e, d)| {
            if *d > 0.0 {
                (e / d).sqrt()
            } else {
                (e / omega.len().max(1) as f64).sqrt()
            }
        })
        .collect()
}

/// The DC check of a fit whose first sample is at `w = 0`.
pub(super) fn dc_check(
    model: &PoleResidue,
    omega: &[f64],
    h: &[Vec<Complex64>],
) -> Option<DcCheck> {
    if omega.first() != Some(&0.0) {
        return None;
    }
    let data = h[0].clone();
    let m = model.eval(Complex64::new(0.0, 0.0));
    let d: f64 = m.iter().zip(&data).map(|(a, b)| (a - b).norm_sqr()).sum();
    let n: f64 = data.iter().map(|z| z.norm_sqr()).sum();
    Some(DcCheck {
        relative_error: if n > 0.0 { (d / n).sqrt() } else { d.sqrt() },
        data,
        model: m,
    })
}
