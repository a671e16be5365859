//! The data against the fit: a figure (magnitude, phase and pointwise relative error against
//! frequency in rad/s) and the CSV of both at full precision. Shared by `cauer fit --out` and
//! the `fit` step of `cauer run --out`.
//!
//! Units: frequencies in rad/s, the data and the fit in the data's unit (`N s/m` for a
//! mechanical impedance; [`default_unit`] when the caller knows none), phases in degrees, the
//! relative error in percent in the figure (a plain ratio in the CSV's own columns: the CSV
//! holds the data and the fit, not the error).
//!
//! The relative error at `w_k` is `|H_fit(j w_k) - H(j w_k)| / |H(j w_k)|`, entry by entry; the
//! phase is in degrees, in `(-180, 180]`.

use super::{Fit, Parameter};
use crate::plot::{Axis, Figure, Marker, Plot, Series};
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

/// The unit of the data when the caller knows no better: ohm for an impedance, siemens for an
/// admittance, `1` for scattering and hybrid parameters and for data of unstated kind.
pub fn default_unit(parameter: Parameter) -> &'static str {
    match parameter {
        Parameter::Z => "Ohm",
        Parameter::Y => "S",
        _ => "1",
    }
}

/// [`csv_in`] in the [`default_unit`] of the data.
pub fn csv(fit: &Fit) -> String {
    csv_in(fit, default_unit(fit.parameter))
}

/// The CSV of the data and the fit: `w (rad/s)`, then for each entry `re,im` of the data and
/// `fit_re,fit_im` of the model, each with `unit` in its header (`re (N s/m)`); every float in
/// its shortest round-trip form.
pub fn csv_in(fit: &Fit, unit: &str) -> String {
    let p = fit.model.ports;
    let mut out = String::from("w (rad/s)");
    for i in 0..p * p {
        let s = suffix(i, p);
        let _ = write!(
            out,
            ",re{s} ({unit}),im{s} ({unit}),fit_re{s} ({unit}),fit_im{s} ({unit})"
        );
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

/// [`figure_in`] in the [`default_unit`] of the data.
pub fn figure(fit: &Fit) -> Figure {
    figure_in(fit, default_unit(fit.parameter))
}

/// Magnitude (in `unit`, the data's), phase and relative error of the data (points) against the
/// fit (lines), stacked over one frequency axis (labelled once, under the bottom panel). The
/// data's markers are thinned to at most 40 along the frequency axis, so that they neither
/// overlap nor hide the fit; the abscissa reaches a little past the first and last, so that no
/// marker is cut by the frame. The phase is ticked every 15 degrees or a multiple of it, and the
/// relative error is in percent (an engineering prefix on a dimensionless error would read as a
/// unit: `20m` is not 20 metres).
pub fn figure_in(fit: &Fit, unit: &str) -> Figure {
    // The axes are logarithmic: a DC sample (w = 0) is left out of the figure (it is in the CSV
    // and in the fit's report).
    let positive: Vec<usize> = (0..fit.omega.len())
        .filter(|&k| fit.omega[k] > 0.0)
        .collect();
    let all = fitted_values(fit);
    let m: Vec<Vec<Complex64>> = positive.iter().map(|&k| all[k].clone()).collect();
    let rows: Vec<&Vec<Complex64>> = positive.iter().map(|&k| &fit.data[k]).collect();
    let w: Vec<f64> = positive.iter().map(|&k| fit.omega[k]).collect();
    let p = fit.model.ports;
    let (w_lo, w_hi) = (
        w.first().copied().unwrap_or(1.0),
        w.last().copied().unwrap_or(10.0),
    );
    // Half a marker's worth of room at both ends (a twentieth of the decades spanned, at least
    // 2 %).
    let pad = 10f64.powf(((w_hi / w_lo).log10() / 40.0).max(0.01));
    let freq = || Axis::log("frequency", "rad/s").range(w_lo / pad, w_hi * pad);
    // At most 40 markers across the axis (about one per 16 pixels), so that none overlaps
    // its neighbour and the fit shows between them.
    let keep = w.len().div_ceil(40).max(1);
    let thin = |v: &[f64]| -> Vec<f64> { v.iter().step_by(keep).copied().collect() };
    let scatter = |name: &str, ys: Vec<f64>| {
        Series::scatter(name, thin(&w), thin(&ys))
            .marker(Marker::Circle)
            .colour("#1f77b4")
    };
    let mut mag = Plot::new("Magnitude: data and fit")
        .x_axis(freq())
        .y_axis(Axis::log(
            "magnitude",
            if unit.is_empty() { "1" } else { unit },
        ));
    let mut phase = Plot::new("Phase")
        .x_axis(freq())
        .y_axis(Axis::linear("phase", "deg").step(15.0));
    let mut err = Plot::new("Relative error |H_fit - H| / |H|")
        .x_axis(freq())
        .y_axis(Axis::log("relative error", "%"));
    for i in 0..p * p {
        let tag = if p == 1 {
            String::new()
        } else {
            format!(" {}", suffix(i, p))
        };
        let data: Vec<Complex64> = rows.iter().map(|row| row[i]).collect();
        let model: Vec<Complex64> = m.iter().map(|row| row[i]).collect();
        mag = mag
            .series(scatter(
                &format!("data{tag}"),
                data.iter().map(|z| z.norm()).collect(),
            ))
            .series(Series::line(
                &format!("fit{tag}"),
                w.clone(),
                model.iter().map(|z| z.norm()).collect(),
            ));
        phase = phase
            .series(scatter(
                &format!("data{tag}"),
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
                .map(|(d, f)| 100.0 * (d - f).norm() / d.norm().max(f64::MIN_POSITIVE))
                .collect(),
        ));
    }
    Figure::shared_x(vec![mag, phase, err])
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
        assert!(
            text.starts_with("w (rad/s),re (1),im (1),fit_re (1),fit_im (1)\n1.0,"),
            "{text}"
        );
        assert!(csv_in(&r, "N s/m").starts_with("w (rad/s),re (N s/m),"));
        let fig = figure_in(&r, "N s/m");
        assert_eq!(fig.plots[0].y.title(), "magnitude (N s/m)");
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
