//! Built-in plants: the hydrodynamic control surface, ocean spectra and the band-reject
//! specification of the flagship example.
//!
//! This layer turns the submarine report's physical models into numbers the other layers use:
//! - [`control_surface`]: Hoerner's lift-curve slope and the hinge moment of a stern plane
//!   (report eq. 30-33), giving the restoring stiffness `k_h` of the flagship plant
//!   `Zp(s) = Jt s + B + k_h / s`;
//! - [`ocean`]: the Pierson-Moskowitz wave spectrum (eq. 37), its fourth-order shaping filter
//!   (eq. 38), a Beaufort-number table and seeded random-phase wave realizations;
//! - [`spec`]: the band-reject function of eq. 39 as data with `f64` evaluation;
//! - [`tf`]: a small `f64` transfer-function type (descending coefficients) used by this layer and
//!   by `sim` to carry actuator impedances. It is numerical on purpose: the exact polynomial
//!   arithmetic lives in `poly`; this one only evaluates, multiplies and realizes.
//!
//! Everything here is `f64` (numerical). [`builtin`] is the lookup used by `.bg` files, e.g.
//! `hydro.control_surface(rho=1010, area=3, height=2.5, arm=0.15, speed=8)`, whose attributes
//! (`stiffness`, `lift_slope`, ...) can then be read by name.
//!
//! # Where we depart from the report
//! See `docs/errata.md` of the design source: eq. 30 is the *inverse* lift-curve slope; the linearized
//! hinge moment is restoring (`k_h > 0`), not the `-K_o/s` of eq. 40-42; eq. 37 prints
//! `0.0081 g` where the Pierson-Moskowitz constant is `8.1e-3 g^2`; eq. 43 prints the band-reject
//! function with `s` replaced by 1.
//!
//! # References
//! - S. F. Hoerner and H. V. Borst, *Fluid-Dynamic Lift*, Hoerner Fluid Dynamics, 1985 (ch. 3,
//!   lift-curve slope of low-aspect-ratio wings).
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley, 2011,
//!   section 8.2 (wave spectra, Pierson-Moskowitz, linear shaping filters).
//! - W. J. Pierson and L. Moskowitz, "A proposed spectral form for fully developed wind seas",
//!   *J. Geophys. Res.* 69 (1964).
//! - World Meteorological Organization, *Manual on Marine Meteorological Services*, WMO-No. 558
//!   (the Beaufort scale with probable wave heights).

pub mod control_surface;
pub mod ocean;
pub mod spec;
pub mod tf;

pub use control_surface::ControlSurface;
pub use ocean::{PiersonMoskowitz, ShapingFilter, SplitMix64, WaveRealization};
pub use spec::BandReject;
pub use tf::TransferFunction;

/// The flagship's synthesis parameters (docs/errata.md) with the hydrodynamic stiffness of
/// [`ControlSurface::flagship`], `k_h = 88245.05 N m/rad`, taken exactly as the rational its
/// `f64` value is.
pub fn flagship_parameters() -> crate::synthesis::FlagshipParameters {
    let kh = ControlSurface::flagship().stiffness();
    crate::synthesis::FlagshipParameters::notes_with_stiffness(
        crate::number::rational_from_f64(kh).expect("a finite stiffness"),
    )
}

use std::fmt;

/// Errors of the plant layer.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantError {
    /// A parameter is not finite or out of its physical range.
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must satisfy, e.g. "> 0".
        expected: &'static str,
    },
    /// No built-in plant has this name.
    UnknownPlant {
        /// The name asked for.
        name: String,
    },
    /// A built-in plant was given an argument it does not take.
    UnknownArgument {
        /// The plant.
        plant: &'static str,
        /// The argument.
        argument: String,
    },
    /// A built-in plant was given the same argument twice, or two that exclude each other.
    ConflictingArguments {
        /// The plant.
        plant: &'static str,
        /// The arguments.
        arguments: String,
    },
    /// A built-in plant has no attribute of this name.
    UnknownAttribute {
        /// The plant.
        plant: &'static str,
        /// The attribute.
        attribute: String,
    },
    /// A Beaufort number outside 0..=12.
    BeaufortOutOfRange {
        /// The number given.
        number: u32,
    },
    /// A transfer function with an identically zero denominator.
    ZeroDenominator,
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::InvalidParameter {
                name,
                value,
                expected,
            } => write!(f, "parameter `{name}` = {value} must be {expected}"),
            PlantError::UnknownPlant { name } => write!(
                f,
                "unknown built-in plant `{name}` (known: {})",
                BUILTIN_NAMES.join(", ")
            ),
            PlantError::UnknownArgument { plant, argument } => {
                write!(f, "`{plant}` takes no argument `{argument}`")
            }
            PlantError::ConflictingArguments { plant, arguments } => {
                write!(f, "`{plant}` was given conflicting arguments {arguments}")
            }
            PlantError::UnknownAttribute { plant, attribute } => {
                write!(f, "`{plant}` has no attribute `{attribute}`")
            }
            PlantError::BeaufortOutOfRange { number } => {
                write!(f, "beaufort number {number} is outside 0..=12")
            }
            PlantError::ZeroDenominator => write!(f, "transfer function has a zero denominator"),
        }
    }
}

impl std::error::Error for PlantError {}

/// Checks that a parameter is finite and positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, PlantError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(PlantError::InvalidParameter {
            name,
            value,
            expected: "finite and > 0",
        })
    }
}

/// Checks that a parameter is finite and non-negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, PlantError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(PlantError::InvalidParameter {
            name,
            value,
            expected: "finite and >= 0",
        })
    }
}

/// The names [`builtin`] knows.
pub const BUILTIN_NAMES: [&str; 4] = [
    "hydro.control_surface",
    "ocean.pierson_moskowitz",
    "ocean.shaping_filter",
    "spec.band_reject",
];

/// A built-in plant constructed by name from a `.bg` file.
#[derive(Debug, Clone, PartialEq)]
pub enum BuiltinPlant {
    /// `hydro.control_surface(rho, area, height, arm, speed)`.
    ControlSurface(ControlSurface),
    /// `ocean.pierson_moskowitz(hs)` or `ocean.pierson_moskowitz(beaufort)`.
    PiersonMoskowitz(PiersonMoskowitz),
    /// `ocean.shaping_filter(kn, a1, a2, a3, a4)`.
    ShapingFilter(ShapingFilter),
    /// `spec.band_reject(tau1, tau2, alpha, n)`.
    BandReject(BandReject),
}

impl BuiltinPlant {
    /// The name under which it was built.
    pub fn name(&self) -> &'static str {
        match self {
            BuiltinPlant::ControlSurface(_) => BUILTIN_NAMES[0],
            BuiltinPlant::PiersonMoskowitz(_) => BUILTIN_NAMES[1],
            BuiltinPlant::ShapingFilter(_) => BUILTIN_NAMES[2],
            BuiltinPlant::BandReject(_) => BUILTIN_NAMES[3],
        }
    }

    /// Every attribute with its value (SI units, radians).
    pub fn attributes(&self) -> Vec<(&'static str, f64)> {
        match self {
            BuiltinPlant::ControlSurface(c) => vec![
                ("rho", c.rho),
                ("area", c.area),
                ("height", c.height),
                ("arm", c.arm),
                ("speed", c.speed),
                ("inverse_lift_slope", c.inverse_lift_slope()),
                ("lift_slope", c.lift_slope()),
                ("lift_per_radian", c.lift_per_radian()),
                ("stiffness", c.stiffness()),
            ],
            BuiltinPlant::PiersonMoskowitz(p) => vec![
                ("hs", p.hs),
                ("g", p.g),
                ("peak_frequency", p.peak_frequency()),
                ("variance", p.variance()),
            ],
            BuiltinPlant::ShapingFilter(s) => vec![
                ("kn", s.kn),
                ("a1", s.a[0]),
                ("a2", s.a[1]),
                ("a3", s.a[2]),
                ("a4", s.a[3]),
                ("peak_frequency", s.peak_frequency()),
            ],
            BuiltinPlant::BandReject(b) => vec![
                ("tau1", b.tau1),
                ("tau2", b.tau2),
                ("alpha", b.alpha),
                ("n", b.n as f64),
                ("band_low", b.band().0),
                ("band_high", b.band().1),
            ],
        }
    }

    /// One attribute by name, e.g. `stiffness` of a control surface in N m/rad.
    pub fn attribute(&self, name: &str) -> Result<f64, PlantError> {
        self.attributes()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
            .ok_or_else(|| PlantError::UnknownAttribute {
                plant: self.name(),
                attribute: name.to_string(),
            })
    }
}

/// Reads named arguments into `slots` (name, value), rejecting unknown and repeated names.
fn take_args<S: AsRef<str>>(
    plant: &'static str,
    args: &[(S, f64)],
    slots: &mut [(&'static str, Option<f64>)],
) -> Result<(), PlantError> {
    for (name, value) in args {
        let name = name.as_ref();
        let slot = slots.iter_mut().find(|(n, _)| *n == name).ok_or_else(|| {
            PlantError::UnknownArgument {
                plant,
                argument: name.to_string(),
            }
        })?;
        if slot.1.is_some() {
            return Err(PlantError::ConflictingArguments {
                plant,
                arguments: format!("`{name}` twice"),
            });
        }
        slot.1 = Some(*value);
    }
    Ok(())
}

/// Builds a built-in plant from its name and named arguments.
///
/// Missing arguments take the flagship values of `docs/errata.md` (control surface: rho = 1010 kg/m^3,
/// area = 3 m^2, height = 2.5 m, arm = 0.15 m, speed = 8 m/s; band reject: tau1 = 0.1,
/// tau2 = 5, alpha = 6, n = 2; shaping filter: the coefficients of eq. 38; Pierson-Moskowitz:
/// Beaufort 10, see [`ocean`]). Unknown or repeated arguments are errors, so a misspelt name is
/// never silently replaced by a default.
pub fn builtin<S: AsRef<str>>(name: &str, args: &[(S, f64)]) -> Result<BuiltinPlant, PlantError> {
    match name {
        "hydro.control_surface" => {
            let d = ControlSurface::flagship();
            let mut s = [
                ("rho", None),
                ("area", None),
                ("height", None),
                ("arm", None),
                ("speed", None),
            ];
            take_args(BUILTIN_NAMES[0], args, &mut s)?;
            let c = ControlSurface::new(
                s[0].1.unwrap_or(d.rho),
                s[1].1.unwrap_or(d.area),
                s[2].1.unwrap_or(d.height),
                s[3].1.unwrap_or(d.arm),
                s[4].1.unwrap_or(d.speed),
            )?;
            Ok(BuiltinPlant::ControlSurface(c))
        }
        "ocean.pierson_moskowitz" => {
            let mut s = [("hs", None), ("beaufort", None), ("g", None)];
            take_args(BUILTIN_NAMES[1], args, &mut s)?;
            let g = s[2].1.unwrap_or(ocean::G);
            let p = match (s[0].1, s[1].1) {
                (Some(_), Some(_)) => {
                    return Err(PlantError::ConflictingArguments {
                        plant: BUILTIN_NAMES[1],
                        arguments: "`hs` and `beaufort`".to_string(),
                    })
                }
                (Some(hs), None) => PiersonMoskowitz::new(hs, g)?,
                (None, b) => {
                    let b = b.unwrap_or(ocean::DEFAULT_BEAUFORT as f64);
                    if !(b.is_finite() && b >= 0.0 && b.fract() == 0.0) {
                        return Err(PlantError::InvalidParameter {
                            name: "beaufort",
                            value: b,
                            expected: "a whole number in 0..=12",
                        });
                    }
                    let mut p = PiersonMoskowitz::from_beaufort(b as u32)?;
                    p.g = positive("g", g)?;
                    p
                }
            };
            Ok(BuiltinPlant::PiersonMoskowitz(p))
        }
        "ocean.shaping_filter" => {
            let d = ShapingFilter::report();
            let mut s = [
                ("kn", None),
                ("a1", None),
                ("a2", None),
                ("a3", None),
                ("a4", None),
            ];
            take_args(BUILTIN_NAMES[2], args, &mut s)?;
            let f = ShapingFilter::new(
                s[0].1.unwrap_or(d.kn),
                [
                    s[1].1.unwrap_or(d.a[0]),
                    s[2].1.unwrap_or(d.a[1]),
                    s[3].1.unwrap_or(d.a[2]),
                    s[4].1.unwrap_or(d.a[3]),
                ],
            )?;
            Ok(BuiltinPlant::ShapingFilter(f))
        }
        "spec.band_reject" => {
            let d = BandReject::flagship();
            let mut s = [("tau1", None), ("tau2", None), ("alpha", None), ("n", None)];
            take_args(BUILTIN_NAMES[3], args, &mut s)?;
            let n = s[3].1.unwrap_or(d.n as f64);
            if !((1.0..=16.0).contains(&n) && n.fract() == 0.0) {
                return Err(PlantError::InvalidParameter {
                    name: "n",
                    value: n,
                    expected: "a whole number in 1..=16",
                });
            }
            let b = BandReject::new(
                s[0].1.unwrap_or(d.tau1),
                s[1].1.unwrap_or(d.tau2),
                s[2].1.unwrap_or(d.alpha),
                n as u32,
            )?;
            Ok(BuiltinPlant::BandReject(b))
        }
        _ => Err(PlantError::UnknownPlant {
            name: name.to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_control_surface_exposes_stiffness() {
        let p = builtin(
            "hydro.control_surface",
            &[
                ("rho", 1010.0),
                ("area", 3.0),
                ("height", 2.5),
                ("arm", 0.15),
                ("speed", 8.0),
            ],
        )
        .unwrap();
        let k = p.attribute("stiffness").unwrap();
        assert!((k - 88245.05).abs() < 0.01, "{k}");
    }

    #[test]
    fn builtin_rejects_unknown_names_and_arguments() {
        let none: [(&str, f64); 0] = [];
        assert!(matches!(
            builtin("hydro.rudder", &none),
            Err(PlantError::UnknownPlant { .. })
        ));
        assert!(matches!(
            builtin("hydro.control_surface", &[("aera", 3.0)]),
            Err(PlantError::UnknownArgument { .. })
        ));
        assert!(matches!(
            builtin("hydro.control_surface", &[("area", 3.0), ("area", 4.0)]),
            Err(PlantError::ConflictingArguments { .. })
        ));
        assert!(matches!(
            builtin("ocean.pierson_moskowitz", &[("hs", 3.0), ("beaufort", 5.0)]),
            Err(PlantError::ConflictingArguments { .. })
        ));
        assert!(matches!(
            builtin("hydro.control_surface", &[("area", -3.0)]),
            Err(PlantError::InvalidParameter { name: "area", .. })
        ));
        let p = builtin("spec.band_reject", &none).unwrap();
        assert!(matches!(
            p.attribute("stiffness"),
            Err(PlantError::UnknownAttribute { .. })
        ));
    }

    #[test]
    fn builtin_defaults_are_the_flagship() {
        let none: [(&str, f64); 0] = [];
        let b = builtin("spec.band_reject", &none).unwrap();
        assert_eq!(b, BuiltinPlant::BandReject(BandReject::flagship()));
        let pm = builtin("ocean.pierson_moskowitz", &[("beaufort", 6.0)]).unwrap();
        assert_eq!(pm.attribute("hs").unwrap(), 3.0);
        let msg = builtin("x", &none).unwrap_err().to_string();
        assert!(msg.starts_with("unknown built-in plant `x`"), "{msg}");
    }
}
