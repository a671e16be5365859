//! The runner's figures: thin adapters from named exact functions onto the figure builders of
//! [`crate::figures`] (automatic frequency range from the poles and zeros, the layout rule of
//! [`crate::plot`]), each returning the SVG and the CSV of its series.

use crate::figures::{self, Curve, FigureError, FrequencyOptions};
use crate::number::Rational;
use crate::plot::Figure;
use crate::poly::RationalFunction;

type Rf = RationalFunction<Rational>;

/// A rendered figure: its SVG and the CSV of its series (columns with units in the header).
pub struct Rendered {
    /// The SVG document.
    pub svg: String,
    /// The data behind it.
    pub csv: String,
}

impl Rendered {
    /// The SVG and the CSV of a figure.
    pub fn of(f: Figure) -> Rendered {
        Rendered {
            svg: f.to_svg(),
            csv: f.to_csv(),
        }
    }
}

fn rendered(f: Figure) -> Rendered {
    Rendered::of(f)
}

/// A Bode plot of the curves over `options` (by default the range their poles and zeros span).
pub fn bode(
    title: &str,
    curves: &[Curve],
    options: &FrequencyOptions,
) -> Result<Rendered, FigureError> {
    figures::bode_figure(title, curves, None, options).map(rendered)
}

/// A Nyquist diagram of the curves.
pub fn nyquist(
    title: &str,
    curves: &[Curve],
    options: &FrequencyOptions,
) -> Result<Rendered, FigureError> {
    let figure = figures::nyquist_figure(title, curves, options)?;
    Ok(Rendered {
        svg: figure.to_svg(),
        csv: figures::nyquist_csv(curves, options)?,
    })
}

/// The poles and zeros of the curves.
pub fn pole_zero(title: &str, curves: &[Curve]) -> Result<Rendered, FigureError> {
    Ok(rendered(figures::pole_zero_figure(title, curves)))
}

/// The unit-step responses of the curves (proper functions only), over `span` seconds or the
/// automatic horizon.
pub fn step(title: &str, curves: &[Curve], span: Option<f64>) -> Result<Rendered, FigureError> {
    figures::step_figure(title, curves, span).map(rendered)
}

/// Figure 12 of the report: the Pierson-Moskowitz spectrum and its shaping filter against the
/// natural and desired responses.
pub fn sea_spectrum(natural: &Rf, desired: &Rf) -> Result<Rendered, FigureError> {
    // The report's figure 12: the natural and desired responses against the spectrum.
    let all =
        figures::flagship_figures(natural, desired, None, None, &FrequencyOptions::default())?;
    all.into_iter()
        .find(|(name, _)| name == "fig12_spectrum")
        .map(|(_, f)| rendered(f))
        .ok_or(FigureError::NoCurves)
}
