//! Figures of the runner's steps: Bode plots, Nyquist diagrams, pole-zero maps and step
//! responses of exact functions, each rendered as an SVG string (`f64` throughout: frequency
//! sweeps, `f64` roots, a Dormand-Prince integration of the step response).

use crate::number::Rational;
use crate::plot::{Axis, Dash, Figure, Plot, Series};
use crate::poly::{logspace, FrequencyResponse, RationalFunction};
use nalgebra::DVector;

type Rf = RationalFunction<Rational>;

/// A Bode plot (magnitude and phase over `1e-3..1e2` rad/s) of the named functions, with an
/// optional shaded band `(lo, hi, label)`.
pub fn bode(title: &str, curves: &[(String, Rf)], band: Option<(f64, f64, &str)>) -> String {
    let ws = logspace(1e-3, 1e2, 400);
    let mut mag = Plot::new(title)
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::log("magnitude", ""));
    let mut phase = Plot::new("")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("phase", "deg"));
    let dashes = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];
    for (k, (name, f)) in curves.iter().enumerate() {
        let fr = FrequencyResponse::new(f);
        let v = fr.eval(&ws);
        let m: Vec<f64> = v.iter().map(|z| z.norm()).collect();
        let p: Vec<f64> = v.iter().map(|z| z.arg().to_degrees()).collect();
        let dash = dashes[k % dashes.len()];
        mag = mag.series(Series::line(name, ws.clone(), m).dash(dash));
        phase = phase.series(Series::line(name, ws.clone(), p).dash(dash));
    }
    if let Some((lo, hi, label)) = band {
        mag = mag.band(lo, hi, label);
        phase = phase.band(lo, hi, label);
    }
    Figure::stack(vec![mag, phase]).to_svg()
}

/// Colours shared by a curve and its companions (a Nyquist mirror, poles and zeros).
const PALETTE: [&str; 4] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];

/// The Nyquist diagram: `F(jw)` for `w` from `1e-3` to `1e3` rad/s (solid) and its mirror image
/// for negative frequencies (dotted), on linear axes.
pub fn nyquist(title: &str, curves: &[(String, Rf)]) -> String {
    let ws = logspace(1e-3, 1e3, 800);
    let mut plot = Plot::new(title)
        .x_axis(Axis::linear("real part", ""))
        .y_axis(Axis::linear("imaginary part", ""));
    let dashes = [Dash::Solid, Dash::Dashed, Dash::DashDot];
    for (k, (name, f)) in curves.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let v = FrequencyResponse::new(f).eval(&ws);
        // A pole on the axis sends the curve to infinity: keep the finite, moderate points.
        let finite: Vec<_> = v
            .iter()
            .filter(|z| z.re.is_finite() && z.im.is_finite())
            .collect();
        let re: Vec<f64> = finite.iter().map(|z| z.re).collect();
        let im: Vec<f64> = finite.iter().map(|z| z.im).collect();
        let neg: Vec<f64> = im.iter().map(|y| -y).collect();
        plot = plot
            .series(
                Series::line(name, re.clone(), im)
                    .dash(dashes[k % dashes.len()])
                    .colour(colour),
            )
            .series(
                Series::line(&format!("{name} (w < 0)"), re, neg)
                    .dash(Dash::Dotted)
                    .colour(colour),
            );
    }
    plot.hline(0.0, "").vline(0.0, "").to_svg()
}

/// Poles (crosses) and finite zeros (circles) in the s-plane, computed in `f64`.
pub fn pole_zero(title: &str, curves: &[(String, Rf)]) -> String {
    let mut points: Vec<(f64, f64)> = vec![(0.0, 0.0)];
    let mut series = Vec::new();
    for (k, (name, f)) in curves.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        for (what, marker, roots) in [
            ("poles", crate::plot::Marker::Cross, f.poles()),
            ("zeros", crate::plot::Marker::Circle, f.zeros()),
        ] {
            if roots.is_empty() {
                continue;
            }
            points.extend(roots.iter().map(|z| (z.re, z.im)));
            series.push(
                Series::scatter(
                    &format!("{what} of {name}"),
                    roots.iter().map(|z| z.re).collect(),
                    roots.iter().map(|z| z.im).collect(),
                )
                .marker(marker)
                .colour(colour),
            );
        }
    }
    // Ranges with a margin, symmetric about the real axis, the origin always in view; the
    // legend goes below the plot's lower-left, where left-half-plane maps are usually empty.
    let (mut x_lo, mut x_hi, mut y_hi) = (0.0f64, 0.0f64, 0.0f64);
    for &(x, y) in &points {
        x_lo = x_lo.min(x);
        x_hi = x_hi.max(x);
        y_hi = y_hi.max(y.abs());
    }
    let span = (x_hi - x_lo).max(y_hi).max(1e-12);
    let pad = 0.15 * span;
    let y_hi = (y_hi + pad).max(pad);
    let mut plot = Plot::new(title)
        .x_axis(Axis::linear("real part", "1/s").range(x_lo - pad, x_hi + pad))
        .y_axis(Axis::linear("imaginary part", "rad/s").range(-1.6 * y_hi, y_hi))
        .legend(crate::plot::LegendPosition::BottomLeft);
    for s in series {
        plot = plot.series(s);
    }
    plot.hline(0.0, "").vline(0.0, "").to_svg()
}

/// The horizon of a step-response plot: eight time constants of the slowest pole when all poles
/// are in the open left half plane, else 20 / |p|max (between 1 ms and 10^4 s; 10 s without poles).
pub fn step_horizon(f: &Rf) -> f64 {
    let poles = f.poles();
    let fastest = poles.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let slowest_stable = poles
        .iter()
        .filter(|z| z.re < 0.0)
        .map(|z| -z.re)
        .fold(f64::INFINITY, f64::min);
    if poles.iter().all(|z| z.re < 0.0) && slowest_stable.is_finite() {
        (8.0 / slowest_stable).clamp(1e-3, 1e4)
    } else if fastest > 0.0 {
        (20.0 / fastest).clamp(1e-3, 1e4)
    } else {
        10.0
    }
}

/// Figure 12 of the report: the Pierson-Moskowitz spectrum (eq. 37, Beaufort 6) and its
/// shaping filter (eq. 38) against the natural and desired surface responses, each normalized
/// to its peak.
pub fn sea_spectrum(natural: &Rf, desired: &Rf) -> Result<String, String> {
    // Figure 12: the Pierson-Moskowitz spectrum (eq. 37, Beaufort 6) and its shaping filter
    // (eq. 38) against the system response, each normalized to its peak.
    let spectrum =
        crate::plant::ocean::PiersonMoskowitz::from_beaufort(6).map_err(|e| e.to_string())?;
    let filter = crate::plant::ocean::ShapingFilter::report();
    let ws = logspace(0.02, 20.0, 400);
    let normalized = |v: Vec<f64>| -> Vec<f64> {
        let m = v.iter().cloned().fold(0.0, f64::max).max(f64::MIN_POSITIVE);
        v.into_iter().map(|x| x / m).collect()
    };
    let nat = FrequencyResponse::new(natural);
    let des = FrequencyResponse::new(desired);
    let n: Vec<f64> = ws.iter().map(|w| nat.at(*w).norm()).collect();
    let nmax = n.iter().cloned().fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let d: Vec<f64> = ws.iter().map(|w| des.at(*w).norm() / nmax).collect();
    let plot = Plot::new("Sea spectrum against the surface response (fig. 12)")
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("normalized magnitude", ""))
        .series(Series::line(
            "PM spectrum, Beaufort 6 (eq. 37)",
            ws.clone(),
            normalized(ws.iter().map(|w| spectrum.density(*w)).collect()),
        ))
        .series(
            Series::line(
                "shaping filter |G(jw)| (eq. 38)",
                ws.clone(),
                normalized(ws.iter().map(|w| filter.response(*w).norm()).collect()),
            )
            .dash(Dash::DashDot),
        )
        .series(Series::line("natural |1/Zp|", ws.clone(), normalized(n)).dash(Dash::Dashed))
        .series(Series::line("desired |BR/Zp| (same scale)", ws.clone(), d).dash(Dash::Dotted))
        .band(0.18, 1.25, "sea band")
        .legend(crate::plot::LegendPosition::TopLeft);
    Ok(plot.to_svg())
}

/// The unit-step response of a proper function: `(t, y)` at 1001 points up to `t_end`.
///
/// The function is put in controllable companion form and integrated with the adaptive
/// Dormand-Prince 5(4) method of [`crate::sim::integrator`] (relative tolerance `1e-9`); an
/// improper function is refused, since its step response holds impulses.
pub fn step_response(f: &Rf, t_end: f64) -> Result<(Vec<f64>, Vec<f64>), String> {
    if !f.is_proper() {
        return Err(
            "the step response of an improper function contains impulses (its polynomial \
             part); plot the step response of a proper function, such as an admittance or a \
             ratio of flows"
                .into(),
        );
    }
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(format!(
            "the time span must be positive and finite, not {t_end}"
        ));
    }
    let ff = f.map_f64();
    let (num, den) = (ff.num().descending(), ff.den().descending());
    let (sys, _) = crate::reduction::StateSpace::from_transfer_function(&num, &den)
        .map_err(|e| e.to_string())?;
    let n = sys.order();
    let times: Vec<f64> = (0..=1000).map(|k| t_end * k as f64 / 1000.0).collect();
    let output =
        |x: &DVector<f64>| (0..n).map(|j| sys.C[(0, j)] * x[j]).sum::<f64>() + sys.D[(0, 0)];
    if n == 0 {
        let y = output(&DVector::zeros(0));
        return Ok((times.clone(), vec![y; times.len()]));
    }
    let rhs = |_t: f64, x: &DVector<f64>| {
        DVector::from_fn(n, |i, _| {
            (0..n).map(|j| sys.A[(i, j)] * x[j]).sum::<f64>() + sys.B[(i, 0)]
        })
    };
    let tol = crate::sim::integrator::Tolerances {
        rtol: 1e-9,
        atol: 1e-12,
        h_max: t_end / 200.0,
        max_steps: 2_000_000,
    };
    let (xs, _) =
        crate::sim::integrator::integrate_sampled(rhs, 0.0, DVector::zeros(n), &times, &tol)
            .map_err(|e| e.to_string())?;
    let ys = xs.iter().map(output).collect();
    Ok((times, ys))
}

/// The step responses of the named functions over one horizon (the longest of their own
/// [`step_horizon`]s), as an SVG figure.
pub fn step(title: &str, curves: &[(String, Rf)]) -> Result<String, String> {
    let mut plot = Plot::new(title)
        .x_axis(Axis::linear("time", "s"))
        .y_axis(Axis::linear("response to a unit step", ""));
    let dashes = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];
    let horizon = curves
        .iter()
        .map(|(_, f)| step_horizon(f))
        .fold(0.0, f64::max);
    for (k, (name, f)) in curves.iter().enumerate() {
        let (t, y) = step_response(f, horizon)
            .map_err(|e| format!("cannot plot the step response of `{name}`: {e}"))?;
        plot = plot.series(Series::line(name, t, y).dash(dashes[k % dashes.len()]));
    }
    Ok(plot.to_svg())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;

    #[test]
    fn step_response_of_a_first_order_lag() {
        // 1/(s + 1): y(t) = 1 - exp(-t); the horizon is eight time constants.
        let f = Rf::constant(rat(1))
            .checked_div(&(&Rf::s() + &Rf::constant(rat(1))))
            .unwrap();
        let (t, y) = step_response(&f, step_horizon(&f)).unwrap();
        assert!((t.last().unwrap() - 8.0).abs() < 1e-9);
        for (t, y) in t.iter().zip(&y) {
            assert!((y - (1.0 - (-t).exp())).abs() < 1e-7, "at {t}: {y}");
        }
        // Improper functions are refused.
        assert!(step_response(&Rf::s(), 1.0).is_err());
    }
}
