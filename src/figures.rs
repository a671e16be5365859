//! Figures of rational functions: Bode plots, Nyquist diagrams, pole-zero maps and step
//! responses, as [`Figure`]s (render with [`Figure::to_svg`], export the numbers with
//! [`Figure::to_csv`], check the layout with [`Figure::text_boxes`]). Pure functions; the CLI
//! writes the files.
//!
//! Arithmetic: the functions are exact ([`RationalFunction<Rational>`]); every figure is computed
//! in `f64` (frequency sweeps with [`FrequencyResponse`], roots with the companion matrix, step
//! responses with the adaptive Dormand-Prince 5(4) integrator of [`crate::sim::integrator`]).
//!
//! # Frequency range
//! [`FrequencyOptions`] gives the sweep: a fixed range `from .. to` in rad/s, or
//! [`FrequencyRange::Auto`], which runs from a decade below the smallest nonzero pole or zero
//! magnitude to a decade above the largest (whole decades, within `1e-12 .. 1e12` rad/s; `1e-2 ..
//! 1e2` when the functions have no finite nonzero poles or zeros), so that no resonance is cut off.
//! Points are spaced logarithmically; at most [`MAX_POINTS`].
//!
//! # Units
//! Each [`Curve`] carries the unit of its function (`N m s/rad` for a rotational impedance):
//! magnitudes and Nyquist axes are in it, phases in degrees, frequencies in rad/s, poles and zeros
//! in 1/s (real part) and rad/s (imaginary part). Curves with different units get one magnitude
//! panel per unit.
//!
//! # References
//! - G. F. Franklin, J. D. Powell, A. Emami-Naeini, *Feedback Control of Dynamic Systems*, ch. 6
//!   (Bode and Nyquist plots).

use crate::number::Rational;
use crate::plot::{Axis, Dash, Figure, LegendPosition, Marker, Plot, Series};
use crate::poly::{logspace, FrequencyResponse, RationalFunction};
use num_complex::Complex64;
use std::fmt;

type Rf = RationalFunction<Rational>;

/// The largest number of frequency points of a sweep ([`crate::limits::MAX_FREQUENCY_POINTS`]).
pub const MAX_POINTS: usize = crate::limits::MAX_FREQUENCY_POINTS;

/// The longest step-response horizon in seconds ([`crate::limits::MAX_STEP_HORIZON`]).
pub const MAX_HORIZON: f64 = crate::limits::MAX_STEP_HORIZON;

/// A function to draw, with its legend name and the unit of its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The legend entry (`Za`).
    pub name: String,
    /// The function of `s`.
    pub function: Rf,
    /// The unit of its values (`N m s/rad`); `1` for a dimensionless ratio.
    pub unit: String,
}

impl Curve {
    /// A curve.
    pub fn new(name: &str, function: Rf, unit: &str) -> Self {
        Curve {
            name: name.to_string(),
            function,
            // `N*m*s/rad` (the checker's spelling) is shown as `N m s/rad`.
            unit: if unit.is_empty() {
                "1".into()
            } else {
                unit.replace('*', " ")
            },
        }
    }
}

/// The frequency range of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrequencyRange {
    /// From the poles and zeros (see the module docs).
    Auto,
    /// From `from` to `to` rad/s.
    Fixed {
        /// Lowest frequency (rad/s), positive.
        from: f64,
        /// Highest frequency (rad/s), above `from`.
        to: f64,
    },
}

/// The frequency sweep of a Bode plot or Nyquist diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyOptions {
    /// The range.
    pub range: FrequencyRange,
    /// The number of logarithmically spaced points.
    pub points: usize,
}

impl Default for FrequencyOptions {
    fn default() -> Self {
        FrequencyOptions {
            range: FrequencyRange::Auto,
            points: 400,
        }
    }
}

impl FrequencyOptions {
    /// A fixed range with the default number of points.
    pub fn fixed(from: f64, to: f64) -> Self {
        FrequencyOptions {
            range: FrequencyRange::Fixed { from, to },
            ..Default::default()
        }
    }
}

/// A shaded frequency band (the sea-state band of the report).
#[derive(Debug, Clone, PartialEq)]
pub struct BandMark {
    /// Lower end (rad/s).
    pub lo: f64,
    /// Upper end (rad/s).
    pub hi: f64,
    /// Its label.
    pub label: String,
}

/// Errors of the figure builders.
#[derive(Debug, Clone, PartialEq)]
pub enum FigureError {
    /// A frequency range that is not `0 < from < to < inf`.
    BadRange {
        /// The lower end given.
        from: f64,
        /// The upper end given.
        to: f64,
    },
    /// Too few or too many points.
    BadPoints {
        /// The number given.
        points: usize,
    },
    /// A step-response horizon that is not positive and at most [`MAX_HORIZON`].
    BadHorizon {
        /// The horizon given.
        seconds: f64,
    },
    /// The step response of an improper function contains impulses.
    Improper {
        /// The curve.
        name: String,
    },
    /// Nothing to draw.
    NoCurves,
    /// The state-space form could not be built.
    StateSpace {
        /// The curve.
        name: String,
        /// Why.
        reason: String,
    },
}

impl fmt::Display for FigureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FigureError::BadRange { from, to } => write!(
                f,
                "the frequency range must satisfy 0 < from < to < inf, got from {from} to {to}"
            ),
            FigureError::BadPoints { points } => write!(
                f,
                "the number of frequency points must be between 2 and {MAX_POINTS}, got {points}"
            ),
            FigureError::BadHorizon { seconds } => write!(
                f,
                "the time span must be positive and at most {MAX_HORIZON} s, got {seconds} s"
            ),
            FigureError::Improper { name } => write!(
                f,
                "the step response of `{name}` contains impulses (it is improper); plot the step response of a proper function, such as an admittance"
            ),
            FigureError::NoCurves => write!(f, "no function to plot"),
            FigureError::StateSpace { name, reason } => {
                write!(f, "cannot simulate `{name}`: {reason}")
            }
        }
    }
}

impl std::error::Error for FigureError {}

/// The magnitudes of the finite nonzero poles and zeros of the curves.
fn root_magnitudes(curves: &[Curve]) -> Vec<f64> {
    curves
        .iter()
        .flat_map(|c| {
            let mut r = c.function.poles();
            r.extend(c.function.zeros());
            r
        })
        .map(|z| z.norm())
        .filter(|m| m.is_finite() && *m > 0.0)
        .collect()
}

/// The frequencies of a sweep (see the module docs): the logarithmic grid, and the points that
/// follow the function near its poles and zeros close to the imaginary axis.
pub fn frequency_grid(
    curves: &[Curve],
    options: &FrequencyOptions,
) -> Result<Vec<f64>, FigureError> {
    Ok(sweep(curves, options)?.0)
}

/// The sweep and, for each of its points, whether it is a point of the logarithmic grid (`true`)
/// or one placed at a pole or zero (`false`).
fn sweep(
    curves: &[Curve],
    options: &FrequencyOptions,
) -> Result<(Vec<f64>, Vec<bool>), FigureError> {
    if !(2..=MAX_POINTS).contains(&options.points) {
        return Err(FigureError::BadPoints {
            points: options.points,
        });
    }
    let (from, to) = match options.range {
        FrequencyRange::Fixed { from, to } => {
            if !(from > 0.0 && to > from && to.is_finite()) {
                return Err(FigureError::BadRange { from, to });
            }
            (from, to)
        }
        FrequencyRange::Auto => auto_range(curves),
    };
    let mut points: Vec<(f64, bool)> = logspace(from, to, options.points)
        .into_iter()
        .map(|w| (w, true))
        .collect();
    for c in curves {
        let mut roots = c.function.poles();
        roots.extend(c.function.zeros());
        for r in distinct_roots(&roots) {
            points.extend(
                resonance_points(r.0)
                    .into_iter()
                    .filter(|w| (from..=to).contains(w))
                    .map(|w| (w, false)),
            );
        }
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points.dedup_by(|a, b| a.0 <= b.0 * (1.0 + 1e-12));
    Ok(points.into_iter().unzip())
}

/// The largest number of points placed at one pole or zero.
const POINTS_PER_ROOT: usize = 45;

/// The frequencies placed at a pole or zero `r = -a + jw0` near the imaginary axis (`|a| <= w0`,
/// damping ratio up to 0.7), where a logarithmic grid would step over its peak or notch: `w0`
/// itself (unless `a = 0`, where the value is infinite or zero), and `w0 +- d 2^k` for
/// `d = max(|a|, 1e-7 w0)` and `d 2^k < w0 / 4`, so that the magnitude is drawn up to
/// `|F(j w0)|` (within about `1/(1 + 1/4^k)`), or to `1e7` times the neighbourhood's level for a
/// root on the axis.
fn resonance_points(r: Complex64) -> Vec<f64> {
    let (a, w0) = (r.re.abs(), r.im.abs());
    if !(w0 > 0.0 && w0.is_finite() && a <= w0) {
        return Vec::new();
    }
    let mut out = Vec::new();
    if a > 1e-12 * w0 {
        out.push(w0);
    }
    let mut d = a.max(1e-7 * w0);
    while d < 0.25 * w0 && out.len() + 2 <= POINTS_PER_ROOT {
        out.push(w0 - d);
        out.push(w0 + d);
        d *= 2.0;
    }
    out
}

/// The automatic range: a decade beyond the extreme pole and zero magnitudes, in whole decades.
pub fn auto_range(curves: &[Curve]) -> (f64, f64) {
    let m = root_magnitudes(curves);
    if m.is_empty() {
        return (1e-2, 1e2);
    }
    let lo = m.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = m.iter().cloned().fold(0.0, f64::max);
    let a = (lo.log10().floor() - 1.0).clamp(-12.0, 11.0);
    let b = (hi.log10().ceil() + 1.0).clamp(a + 1.0, 12.0);
    (10f64.powf(a), 10f64.powf(b))
}

/// An axis of function values in `unit` (a dimensionless one, `1`, is titled
/// `dimensionless` by [`Axis::title`]).
fn value_axis(make: fn(&str, &str) -> Axis, quantity: &str, unit: &str) -> Axis {
    make(quantity, if unit.is_empty() { "1" } else { unit })
}

/// The curves grouped by unit, in order of first appearance.
fn by_unit(curves: &[Curve]) -> Vec<(String, Vec<usize>)> {
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        match groups.iter_mut().find(|(u, _)| *u == c.unit) {
            Some((_, v)) => v.push(k),
            None => groups.push((c.unit.clone(), vec![k])),
        }
    }
    groups
}

const DASHES: [Dash; 4] = [Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted];
const PALETTE: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
];

/// The Bode plot: one magnitude panel per unit (log-log) over one phase panel (degrees).
pub fn bode_figure(
    title: &str,
    curves: &[Curve],
    band: Option<&BandMark>,
    options: &FrequencyOptions,
) -> Result<Figure, FigureError> {
    if curves.is_empty() {
        return Err(FigureError::NoCurves);
    }
    let (ws, base) = sweep(curves, options)?;
    let groups = by_unit(curves);
    let freq = || Axis::log("frequency", "rad/s");
    let mut panels = Vec::new();
    let responses: Vec<Vec<Complex64>> = curves
        .iter()
        .map(|c| FrequencyResponse::new(&c.function).eval(&ws))
        .collect();
    for (g, (unit, members)) in groups.iter().enumerate() {
        let name = if g == 0 { title } else { "" };
        let magnitudes: Vec<Vec<f64>> = members
            .iter()
            .map(|&k| responses[k].iter().map(|z| z.norm()).collect())
            .collect();
        let mut axis = value_axis(Axis::log, "magnitude", unit);
        if let Some((lo, hi)) = magnitude_range(&magnitudes, &base) {
            axis = axis.range(lo, hi);
        }
        let mut mag = Plot::new(name)
            .size(760.0, 340.0)
            .x_axis(freq())
            .y_axis(axis);
        for (&k, m) in members.iter().zip(magnitudes) {
            mag = mag.series(
                Series::line(&curves[k].name, ws.clone(), m)
                    .dash(DASHES[k % DASHES.len()])
                    .colour(PALETTE[k % PALETTE.len()]),
            );
        }
        if let Some(b) = band {
            mag = mag.band(b.lo, b.hi, &b.label);
        }
        panels.push(mag);
    }
    let mut phase = Plot::new("")
        .size(760.0, 260.0)
        .x_axis(freq())
        .y_axis(Axis::linear("phase", "deg").step(45.0));
    if groups.len() == 1 {
        phase = phase.legend(LegendPosition::Hidden);
    }
    for (k, c) in curves.iter().enumerate() {
        let p = unwrapped_phase(&responses[k]);
        phase = phase.series(
            Series::line(&c.name, ws.clone(), p)
                .dash(DASHES[k % DASHES.len()])
                .colour(PALETTE[k % PALETTE.len()]),
        );
    }
    if let Some(b) = band {
        phase = phase.band(b.lo, b.hi, "");
    }
    panels.push(phase);
    Ok(Figure::stack(panels))
}

/// The range of a magnitude panel when a resonance or notch would otherwise stretch it: at most
/// three decades above the larger of the logarithmic grid's largest value and 100 times its
/// median, and as far below the smaller of its smallest value and a hundredth of its median, in
/// whole decades. `None` (the range of the data) when every value lies within those bounds. A
/// curve beyond them is clipped at the frame and marked there (see [`crate::plot`]).
fn magnitude_range(magnitudes: &[Vec<f64>], base: &[bool]) -> Option<(f64, f64)> {
    let drawable = |v: &f64| v.is_finite() && *v > 0.0;
    let mut grid: Vec<f64> = magnitudes
        .iter()
        .flat_map(|m| m.iter().zip(base).filter(|(_, b)| **b).map(|(v, _)| *v))
        .filter(drawable)
        .collect();
    if grid.is_empty() {
        return None;
    }
    grid.sort_by(f64::total_cmp);
    let median = grid[grid.len() / 2];
    let cap = 1e3 * grid[grid.len() - 1].max(100.0 * median);
    let floor = 1e-3 * grid[0].min(median / 100.0);
    let all = || magnitudes.iter().flatten().filter(|v| drawable(v));
    let hi = all().cloned().fold(0.0, f64::max);
    let lo = all().cloned().fold(f64::INFINITY, f64::min);
    if hi <= cap && lo >= floor {
        return None;
    }
    let decade_up = |v: f64| 10f64.powf(v.log10().ceil().clamp(-300.0, 300.0));
    let decade_down = |v: f64| 10f64.powf(v.log10().floor().clamp(-300.0, 300.0));
    Some((decade_down(lo.max(floor)), decade_up(hi.min(cap))))
}

/// The phase of a sweep in degrees, continuous along it: a jump of more than 180 degrees between
/// neighbouring points is a wrap of `arg` at -180/+180 and is undone by a whole turn, so that a
/// phase falling past -180 degrees is drawn as one curve instead of a vertical line. The first
/// point keeps its principal value in (-180, 180].
fn unwrapped_phase(response: &[Complex64]) -> Vec<f64> {
    let mut turns = 0.0;
    let mut last: Option<f64> = None;
    response
        .iter()
        .map(|z| {
            let p = z.arg().to_degrees();
            if let Some(prev) = last.filter(|v| v.is_finite()).filter(|_| p.is_finite()) {
                let d = p - prev;
                if d > 180.0 {
                    turns -= 360.0;
                } else if d < -180.0 {
                    turns += 360.0;
                }
            }
            if p.is_finite() {
                last = Some(p);
            }
            p + turns
        })
        .collect()
}

/// The Nyquist diagram: `F(jw)` over the sweep (solid) and its mirror image for negative
/// frequencies (dotted), one panel per unit. Points far beyond the bulk of the curve (near a pole
/// on the imaginary axis) are left out so that the shape stays readable.
pub fn nyquist_figure(
    title: &str,
    curves: &[Curve],
    options: &FrequencyOptions,
) -> Result<Figure, FigureError> {
    if curves.is_empty() {
        return Err(FigureError::NoCurves);
    }
    let ws = frequency_grid(curves, options)?;
    let mut panels = Vec::new();
    for (g, (unit, members)) in by_unit(curves).iter().enumerate() {
        let name = if g == 0 {
            format!("{title} (dotted: w < 0)")
        } else {
            String::new()
        };
        let mut plot = Plot::new(&name)
            .size(760.0, 520.0)
            .x_axis(value_axis(Axis::linear, "real part", unit))
            .y_axis(value_axis(Axis::linear, "imaginary part", unit));
        for &k in members {
            let colour = PALETTE[k % PALETTE.len()];
            let v = FrequencyResponse::new(&curves[k].function).eval(&ws);
            let mut norms: Vec<f64> = v
                .iter()
                .map(|z| z.norm())
                .filter(|m| m.is_finite())
                .collect();
            norms.sort_by(f64::total_cmp);
            let cap = norms
                .get(norms.len() * 9 / 10)
                .map(|m| 100.0 * m.max(f64::MIN_POSITIVE))
                .unwrap_or(f64::INFINITY);
            let kept: Vec<&Complex64> = v
                .iter()
                .filter(|z| z.re.is_finite() && z.im.is_finite() && z.norm() <= cap)
                .collect();
            let re: Vec<f64> = kept.iter().map(|z| z.re).collect();
            let im: Vec<f64> = kept.iter().map(|z| z.im).collect();
            let neg: Vec<f64> = im.iter().map(|y| -y).collect();
            plot = plot
                .series(
                    Series::line(&curves[k].name, re.clone(), im)
                        .dash(DASHES[k % 3])
                        .colour(colour),
                )
                .series(Series::line("", re, neg).dash(Dash::Dotted).colour(colour));
        }
        panels.push(plot.hline(0.0, "").vline(0.0, ""));
    }
    Ok(Figure::stack(panels))
}

/// The numbers behind [`nyquist_figure`] as CSV: the frequency `omega (rad/s)` of the sweep, then
/// the real and imaginary parts of each curve in its unit (every point of the sweep, also those
/// the diagram leaves out; an empty cell where the value is not finite, at a pole on the axis).
pub fn nyquist_csv(curves: &[Curve], options: &FrequencyOptions) -> Result<String, FigureError> {
    if curves.is_empty() {
        return Err(FigureError::NoCurves);
    }
    let ws = frequency_grid(curves, options)?;
    let parts: Vec<(Vec<f64>, Vec<f64>)> = curves
        .iter()
        .map(|c| {
            let v = FrequencyResponse::new(&c.function).eval(&ws);
            (
                v.iter().map(|z| z.re).collect(),
                v.iter().map(|z| z.im).collect(),
            )
        })
        .collect();
    let mut columns: Vec<(String, &[f64])> = vec![("omega (rad/s)".into(), &ws)];
    for (c, (re, im)) in curves.iter().zip(&parts) {
        for (part, values) in [("real part", re), ("imaginary part", im)] {
            let axis = value_axis(Axis::linear, &format!("{part} {}", c.name), &c.unit);
            columns.push((axis.title(), values));
        }
    }
    Ok(crate::plot::csv_table(&columns))
}

/// Roots grouped by coincidence (within `1e-6` relative): each distinct root and its multiplicity.
pub fn distinct_roots(roots: &[Complex64]) -> Vec<(Complex64, usize)> {
    let mut out: Vec<(Complex64, usize)> = Vec::new();
    for &r in roots {
        if !(r.re.is_finite() && r.im.is_finite()) {
            continue;
        }
        let tol = 1e-6 * r.norm().max(1e-9);
        match out
            .iter_mut()
            .find(|(q, _)| (*q - r).norm() <= tol.max(1e-6 * q.norm()))
        {
            Some((_, m)) => *m += 1,
            None => out.push((r, 1)),
        }
    }
    out
}

/// Poles (crosses) and finite zeros (circles) in the s-plane; a root of multiplicity `m > 1` is
/// labelled `xm`. When the roots form a cluster near the origin much smaller than the rest (a gap
/// of more than 20 in magnitude), a second panel shows the cluster.
pub fn pole_zero_figure(title: &str, curves: &[Curve]) -> Figure {
    let mut all = Vec::new();
    let mut sets = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        for (what, marker, roots) in [
            ("poles", Marker::Cross, c.function.poles()),
            ("zeros", Marker::Circle, c.function.zeros()),
        ] {
            let d = distinct_roots(&roots);
            if d.is_empty() {
                continue;
            }
            all.extend(d.iter().map(|(z, _)| *z));
            sets.push((
                format!("{what} of {}", c.name),
                marker,
                PALETTE[k % PALETTE.len()],
                d,
            ));
        }
    }
    let panel = |name: &str, radius: Option<f64>| -> Plot {
        let inside = |z: &Complex64| radius.is_none_or(|r| z.norm() <= r);
        let (mut x_lo, mut x_hi, mut y_hi) = (0.0f64, 0.0f64, 0.0f64);
        for z in all.iter().filter(|z| inside(z)) {
            x_lo = x_lo.min(z.re);
            x_hi = x_hi.max(z.re);
            y_hi = y_hi.max(z.im.abs());
        }
        let span = (x_hi - x_lo).max(y_hi).max(1e-12);
        let pad = 0.12 * span;
        let y_hi = y_hi + pad;
        let mut plot = Plot::new(name)
            .size(760.0, 440.0)
            .x_axis(Axis::linear("real part", "1/s").range(x_lo - pad, x_hi + pad))
            .y_axis(Axis::linear("imaginary part", "rad/s").range(-y_hi, y_hi));
        for (label, marker, colour, d) in &sets {
            let pts: Vec<&(Complex64, usize)> = d.iter().filter(|(z, _)| inside(z)).collect();
            if pts.is_empty() {
                continue;
            }
            let labels: Vec<String> = pts
                .iter()
                .map(|(_, m)| {
                    if *m > 1 {
                        format!("x{m}")
                    } else {
                        String::new()
                    }
                })
                .collect();
            plot = plot.series(
                Series::scatter(
                    label,
                    pts.iter().map(|(z, _)| z.re).collect(),
                    pts.iter().map(|(z, _)| z.im).collect(),
                )
                .labels(&labels)
                .marker(*marker)
                .colour(colour),
            );
        }
        plot.hline(0.0, "").vline(0.0, "")
    };
    let mut panels = vec![panel(title, None)];
    let mut mags: Vec<f64> = all.iter().map(|z| z.norm()).filter(|m| *m > 0.0).collect();
    mags.sort_by(f64::total_cmp);
    if let Some((k, _)) = mags
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[1] > 20.0 * w[0])
        .max_by(|a, b| (a.1[1] / a.1[0]).total_cmp(&(b.1[1] / b.1[0])))
    {
        panels.push(panel("near the origin", Some(1.5 * mags[k])));
    }
    Figure::stack(panels)
}

/// The horizon of a step response: eight time constants of the slowest pole when all poles are in
/// the open left half plane, else 20 / |p|max (between 1 ms and 10^4 s; 10 s without poles).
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

/// The unit-step response of a proper function on a uniform grid up to `t_end`: `(t, y)`, 1001
/// samples. The function is put in controllable companion form and integrated with the adaptive
/// Dormand-Prince 5(4) method of [`crate::sim::integrator`] (relative tolerance `1e-9`), the
/// integrator of the 6-DOF simulations.
pub fn step_response(name: &str, f: &Rf, t_end: f64) -> Result<(Vec<f64>, Vec<f64>), FigureError> {
    if !(t_end > 0.0 && t_end <= MAX_HORIZON) {
        return Err(FigureError::BadHorizon { seconds: t_end });
    }
    if !f.is_proper() {
        return Err(FigureError::Improper { name: name.into() });
    }
    let ff = f.map_f64();
    let (num, den) = (ff.num().descending(), ff.den().descending());
    let (sys, _) =
        crate::reduction::StateSpace::from_transfer_function(&num, &den).map_err(|e| {
            FigureError::StateSpace {
                name: name.into(),
                reason: e.to_string(),
            }
        })?;
    // The adaptive Dormand-Prince 5(4) integrator of the simulations, sampled at 1001 points.
    let n = sys.order();
    let times: Vec<f64> = (0..=1000).map(|k| t_end * k as f64 / 1000.0).collect();
    let output = |x: &nalgebra::DVector<f64>| {
        (0..n).map(|j| sys.C[(0, j)] * x[j]).sum::<f64>() + sys.D[(0, 0)]
    };
    if n == 0 {
        let y = output(&nalgebra::DVector::zeros(0));
        return Ok((times.clone(), vec![y; times.len()]));
    }
    let rhs = |_t: f64, x: &nalgebra::DVector<f64>| {
        nalgebra::DVector::from_fn(n, |i, _| {
            (0..n).map(|j| sys.A[(i, j)] * x[j]).sum::<f64>() + sys.B[(i, 0)]
        })
    };
    let tol = crate::sim::integrator::Tolerances {
        rtol: 1e-9,
        atol: 1e-12,
        h_max: t_end / 200.0,
        max_steps: 2_000_000,
    };
    let (xs, _) = crate::sim::integrator::integrate_sampled(
        rhs,
        0.0,
        nalgebra::DVector::zeros(n),
        &times,
        &tol,
    )
    .map_err(|e| FigureError::StateSpace {
        name: name.into(),
        reason: e.to_string(),
    })?;
    let (ts, ys) = (times, xs.iter().map(output).collect());
    Ok((ts, ys))
}

/// Step responses over one horizon (`span`, or the longest [`step_horizon`] of the curves), one
/// panel per unit. The response of `F` to a unit step has the unit of `F` times the input's unit;
/// the axis says "per unit input".
pub fn step_figure(
    title: &str,
    curves: &[Curve],
    span: Option<f64>,
) -> Result<Figure, FigureError> {
    if curves.is_empty() {
        return Err(FigureError::NoCurves);
    }
    let horizon = span.unwrap_or_else(|| {
        curves
            .iter()
            .map(|c| step_horizon(&c.function))
            .fold(0.0, f64::max)
    });
    let mut panels = Vec::new();
    for (g, (unit, members)) in by_unit(curves).iter().enumerate() {
        let mut plot = Plot::new(if g == 0 { title } else { "" })
            .size(760.0, 380.0)
            .x_axis(Axis::linear("time", "s"))
            .y_axis(value_axis(Axis::linear, "response per unit input", unit));
        for &k in members {
            let (t, y) = step_response(&curves[k].name, &curves[k].function, horizon)?;
            plot = plot.series(
                Series::line(&curves[k].name, t, y)
                    .dash(DASHES[k % DASHES.len()])
                    .colour(PALETTE[k % PALETTE.len()]),
            );
        }
        panels.push(plot);
    }
    Ok(Figure::stack(panels))
}

/// The flagship's figures 32, 35, 18 and 12 of the report, named by their file stems
/// (`fig32_responses`): the natural response `1/Zp` and the desired one, the actuator impedance
/// `Za`, `Za` against the reduced `Zred` (when given), and the Pierson-Moskowitz spectrum (eq. 37,
/// Beaufort 6) with its shaping filter (eq. 38) against the responses, each normalized to its
/// peak. Units: the rotational impedance is in N m s/rad, the surface rate per torque in
/// rad/(N m s).
pub fn flagship_figures(
    natural: &Rf,
    desired: &Rf,
    za: Option<&Rf>,
    zred: Option<&Rf>,
    options: &FrequencyOptions,
) -> Result<Vec<(String, Figure)>, FigureError> {
    let band = BandMark {
        lo: crate::plant::ocean::SEA_STATE_BAND.0,
        hi: crate::plant::ocean::SEA_STATE_BAND.1,
        label: "sea band".into(),
    };
    let rate = "rad/(N m s)";
    let imp = "N m s/rad";
    let mut out = vec![(
        "fig32_responses".to_string(),
        bode_figure(
            "Natural and desired response, surface rate per disturbance torque (fig. 32)",
            &[
                Curve::new("natural 1/Zp", natural.clone(), rate),
                Curve::new("desired BR/Zp", desired.clone(), rate),
            ],
            Some(&band),
            options,
        )?,
    )];
    if let Some(za) = za {
        out.push((
            "fig35_Za".into(),
            bode_figure(
                "Actuator impedance Za (fig. 35)",
                &[Curve::new("Za", za.clone(), imp)],
                Some(&band),
                options,
            )?,
        ));
        if let Some(zred) = zred {
            out.push((
                "fig18_Za_Zred".into(),
                bode_figure(
                    "Za against the reduced Zred (fig. 18)",
                    &[
                        Curve::new("Za (order 4)", za.clone(), imp),
                        Curve::new("Zred (order 2)", zred.clone(), imp),
                    ],
                    Some(&band),
                    options,
                )?,
            ));
        }
    }
    let spectrum = crate::plant::ocean::PiersonMoskowitz::from_beaufort(6).map_err(|e| {
        FigureError::StateSpace {
            name: "Pierson-Moskowitz spectrum".into(),
            reason: e.to_string(),
        }
    })?;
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
        .size(760.0, 440.0)
        .x_axis(Axis::log("frequency", "rad/s"))
        .y_axis(Axis::linear("magnitude normalized to its peak", "1"))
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
        .band(band.lo, band.hi, "sea band")
        .legend(LegendPosition::TopLeft);
    out.push(("fig12_spectrum".into(), Figure::stack(vec![plot])));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::rat;
    use crate::poly::Poly;

    fn rf(num: &[i64], den: &[i64]) -> Rf {
        RationalFunction::new(
            Poly::from_descending(num.iter().map(|&c| rat(c)).collect()),
            Poly::from_descending(den.iter().map(|&c| rat(c)).collect()),
        )
        .unwrap()
    }

    #[test]
    fn auto_range_covers_every_resonance() {
        // Poles at 1 and 89 rad/s: from 0.1 to 1000 rad/s (the shaft resonance is in view).
        let f = rf(&[1], &[1, 90, 89]);
        let (lo, hi) = auto_range(&[Curve::new("f", f, "1")]);
        assert_eq!((lo, hi), (0.1, 1000.0));
        let grid = frequency_grid(&[], &FrequencyOptions::fixed(1e-2, 1e3)).unwrap();
        assert_eq!(grid.len(), 400);
        assert!(frequency_grid(&[], &FrequencyOptions::fixed(0.0, 1.0)).is_err());
        assert!(frequency_grid(&[], &FrequencyOptions::fixed(2.0, 1.0)).is_err());
        let many = FrequencyOptions {
            points: MAX_POINTS + 1,
            ..Default::default()
        };
        assert!(matches!(
            frequency_grid(&[], &many),
            Err(FigureError::BadPoints { .. })
        ));
    }

    #[test]
    fn bode_of_extreme_functions_is_bounded() {
        // 1e308*s and 1e-300/s^20 (issue 14, family 2).
        let big = RationalFunction::new(
            Poly::from_descending(vec![crate::number::parse_decimal("1e308").unwrap(), rat(0)]),
            Poly::from_descending(vec![rat(1)]),
        )
        .unwrap();
        let mut den = vec![rat(0); 21];
        den[0] = rat(1);
        let tiny = RationalFunction::new(
            Poly::from_descending(vec![crate::number::parse_decimal("1e-300").unwrap()]),
            Poly::from_descending(den),
        )
        .unwrap();
        for f in [big, tiny] {
            let fig = bode_figure(
                "x",
                &[Curve::new("f", f, "1")],
                None,
                &FrequencyOptions::fixed(1e-3, 1e2),
            )
            .unwrap();
            let svg = fig.to_svg();
            assert!(svg.len() < 300_000, "{}", svg.len());
            assert!(!svg.contains("NaN") && !svg.contains("inf"));
        }
    }

    #[test]
    fn double_poles_are_marked() {
        // 1/(s+1)^2: one marker labelled x2.
        let f = rf(&[1], &[1, 2, 1]);
        let svg = pole_zero_figure("p", &[Curve::new("f", f, "1")]).to_svg();
        assert!(svg.contains(">x2</text>"), "{svg}");
    }

    #[test]
    fn a_cluster_near_the_origin_gets_its_own_panel() {
        // Poles at -0.01, -0.02 and -100: (s + 100)(10000 s^2 + 300 s + 2).
        let k = rf(&[1], &[10000, 1000300, 30002, 200]);
        let fig = pole_zero_figure("p", &[Curve::new("k", k, "1")]);
        assert_eq!(fig.plots.len(), 2);
    }

    #[test]
    fn step_response_of_a_first_order_lag() {
        // 1/(s + 1): y(t) = 1 - exp(-t); the horizon is eight time constants.
        let f = rf(&[1], &[1, 1]);
        let (t, y) = step_response("f", &f, step_horizon(&f)).unwrap();
        assert!((t.last().unwrap() - 8.0).abs() < 1e-9);
        for (t, y) in t.iter().zip(&y) {
            assert!((y - (1.0 - (-t).exp())).abs() < 1e-9, "at {t}: {y}");
        }
        assert!(step_response("s", &rf(&[1, 0], &[1]), 1.0).is_err());
        assert!(step_response("f", &f, 1e12).is_err());
    }
}
