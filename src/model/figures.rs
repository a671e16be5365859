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

fn rendered(f: Figure) -> Rendered {
    Rendered {
        svg: f.to_svg(),
        csv: f.to_csv(),
    }
}

fn curves(named: &[(String, Rf)]) -> Vec<Curve> {
    named
        .iter()
        .map(|(name, f)| Curve::new(name, f.clone(), ""))
        .collect()
}

/// A Bode plot of the named functions over the range their poles and zeros span.
pub fn bode(title: &str, named: &[(String, Rf)]) -> Result<Rendered, FigureError> {
    figures::bode_figure(title, &curves(named), None, &FrequencyOptions::default()).map(rendered)
}

/// A Nyquist diagram of the named functions.
pub fn nyquist(title: &str, named: &[(String, Rf)]) -> Result<Rendered, FigureError> {
    figures::nyquist_figure(title, &curves(named), &FrequencyOptions::default()).map(rendered)
}

/// The poles and zeros of the named functions.
pub fn pole_zero(title: &str, named: &[(String, Rf)]) -> Result<Rendered, FigureError> {
    Ok(rendered(figures::pole_zero_figure(title, &curves(named))))
}

/// The unit-step responses of the named functions (proper functions only).
pub fn step(title: &str, named: &[(String, Rf)]) -> Result<Rendered, FigureError> {
    figures::step_figure(title, &curves(named), None).map(rendered)
}

/// Figure 12 of the report: the Pierson-Moskowitz spectrum and its shaping filter against the
/// natural and desired responses.
pub fn sea_spectrum(natural: &Rf, desired: &Rf) -> Result<Rendered, FigureError> {
    let all =
        figures::flagship_figures(natural, desired, None, None, &FrequencyOptions::default())?;
    all.into_iter()
        .find(|(name, _)| name == "fig12_spectrum")
        .map(|(_, f)| rendered(f))
        .ok_or(FigureError::NoCurves)
}
