//! The data against the fit: a figure (magnitude, phase and pointwise relative error against
//! frequency in rad/s) and the CSV of both at full precision. Shared by `cauer fit --out` and
//! the `fit` step of `cauer run --out`.
//!
//! The relative error at `w_k` is `|H_fit(j w_k) - H(j w_k)| / |H(j w_k)|`, entry by entry; the
//! phase is in degrees, in `(-180, 180]`.

use super::Fit;
use crate::plot::{Axis, Figure, Plot, Series};
use num_complex::Complex64;
use std::fmt::Write as _;

/// The fitted model's values at the data's frequencies, one row a frequency (row-major entries).
pub fn fitted_values(fit: &Fit) -> Vec<Vec<Complex64>> {
    fit.omega
        .iter()
        .map(|w| fit.model.eval(Complex64::new(0.0, *w)))
        .collect()
}

/// The suffix naming entry `i` of a `p`-port (`""` for a one-port, `"12"` for entry (1, 2)).
fn suffix(i: usize, p: usize) -> String {
    if p == 1 {
        String::new()
    } else {
        format!("{}{}", i / p + 1, i % p + 1)
    }
}

/// The CSV of the data and the fit: `w` (rad/s), then for each entry `re,im` of the data and
/// `fit_re,fit_im` of the model; every float in its shortest round-trip form.
pub fn csv(fit: &Fit) -> String {
    let p = fit.model.ports;
    let mut out = String::from("w");
    for i in 0..p * p {
        let s = suffix(i, p);
        let _ = write!(out, ",re{s},im{s},fit_re{s},fit_im{s}");
    }
    out.push('\n');
    for (k, m) in fitted_values(fit).iter().enumerate() {
        let _ = write!(out, "{:?}", fit.omega[k]);
        for (d, f) in fit.data[k].iter().zip(m) {
            let _ = write!(out, ",{:?},{:?},{:?},{:?}", d.re, d.im, f.re, f.im);
        }
        out.push('\n');
    }
    out
}

/// Magnitude, phase and relative error of the data (points) against the fit (lines), stacked.
pub fn figure(fit: &Fit) -> Figure {
    // The axes are logarithmic: a DC sample (w = 0) is left out of the figure (it is in the CSV
    // and in the fit's report).
    let keep: Vec<usize> = (0..fit.omega.len())
        .filter(|&k| fit.omega[k] > 0.0)
        .collect();
    let all = fitted_values(fit);
    let m: Vec<Vec<Complex64>> = keep.iter().map(|&k| all[k].clone()).collect();
    let rows: Vec<&Vec<Complex64>> = keep.iter().map(|&k| &fit.data[k]).collect();
    let w: Vec<f64> = keep.iter().map(|&k| fit.omega[k]).collect();
    let p = fit.model.ports;
    let mut mag = Plot::new("Magnitude: data and fit")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("|H|", ""));
    let mut phase = Plot::new("Phase")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("phase", "deg"));
    let mut err = Plot::new("Relative error |H_fit - H| / |H|")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("error", ""));
    for i in 0..p * p {
        let tag = if p == 1 {
            String::new()
        } else {
            format!(" {}", suffix(i, p))
        };
        let data: Vec<Complex64> = rows.iter().map(|row| row[i]).collect();
        let model: Vec<Complex64> = m.iter().map(|row| row[i]).collect();
        mag = mag
            .series(Series::scatter(
                &format!("data{tag}"),
                w.clone(),
                data.iter().map(|z| z.norm()).collect(),
            ))
            .series(Series::line(
                &format!("fit{tag}"),
                w.clone(),
                model.iter().map(|z| z.norm()).collect(),
            ));
        phase = phase
            .series(Series::scatter(
                &format!("data{tag}"),
                w.clone(),
                data.iter().map(|z| z.arg().to_degrees()).collect(),
            ))
            .series(Series::line(
                &format!("fit{tag}"),
                w.clone(),
                model.iter().map(|z| z.arg().to_degrees()).collect(),
            ));
        err = err.series(Series::line(
            &format!("error{tag}"),
            w.clone(),
            data.iter()
                .zip(&model)
                .map(|(d, f)| (d - f).norm() / d.norm().max(f64::MIN_POSITIVE))
                .collect(),
        ));
    }
    Figure::stack(vec![mag, phase, err])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::{fit, FitOptions, FrequencyData, OrderChoice};

    #[test]
    fn csv_round_trips_floats_and_the_figure_draws() {
        let data = FrequencyData::one_port(
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            (1..=6)
                .map(|k| Complex64::new(1.0, 0.0) / Complex64::new(1.0, k as f64))
                .collect(),
        )
        .unwrap();
        let r = fit(
            &data,
            &FitOptions {
                order: OrderChoice::Fixed(1),
                ..FitOptions::default()
            },
        )
        .unwrap();
        let text = csv(&r);
        assert!(text.starts_with("w,re,im,fit_re,fit_im\n1.0,"), "{text}");
        // Every value reads back to the same float.
        let row: Vec<f64> = text
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(row[1], r.data[0][0].re);
        assert!(figure(&r).to_svg().starts_with("<svg"));
    }
}
