//! The 6-DOF submarine model, integrator, maneuvers and actuator requirements.
//!
//! Numerical throughout (`f64`, nalgebra fixed-size vectors for the submarine). The parts:
//! - [`integrator`]: Dormand-Prince 5(4) with dense output and event location;
//! - [`model`]: the 6-DOF equations of the report's appendix A.1 (eq. 1-29, tables 3-4) with the
//!   values the report leaves out chosen and documented there;
//! - [`maneuver`]: the full sweep and hold and the emergency surfacing, with the stern-plane
//!   servo (table 1 limits) and the hinge moment of eq. 32 as the actuator load;
//! - [`requirements`]: table 2 comparison, the storage rule of section 4.1 and a Ragone selection;
//! - [`sea_state`]: the control-surface plant `Zp = Jt s + B + k_h/s` in a Pierson-Moskowitz sea
//!   with actuator designs given as `f64` transfer functions (C.4-C.6);
//! - [`figures`]: SVG figures of all of these (through [`crate::plot`]).
//!
//! It uses `plant` (control surface, ocean, band reject) and `plot`; it does no I/O. A `.bg`
//! `simulate NAME` step maps to [`Run::from_name`].
//!
//! # References
//! - The report, sections 2-4.1 and appendix A; `docs/errata.md`.
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley, 2011.
//! - E. Hairer, S. P. Norsett and G. Wanner, *Solving Ordinary Differential Equations I*,
//!   Springer, 1993.

pub mod figures;
pub mod integrator;
pub mod maneuver;
pub mod model;
pub mod requirements;
pub mod sea_state;

use std::fmt;

/// A named simulation, as written in `cauer simulate NAME` or a `.bg` `simulate NAME` step.
#[derive(Debug, Clone, PartialEq)]
pub enum Run {
    /// A maneuver of the 6-DOF model with its default parameters.
    Maneuver(maneuver::Scenario),
    /// The sea-state comparison with its default seaway.
    SeaState(sea_state::SeaState),
}

impl Run {
    /// `full-sweep`, `emergency-surfacing` or `sea-state` (underscores accepted for hyphens).
    pub fn from_name(name: &str) -> Option<Self> {
        if name.replace('_', "-") == "sea-state" {
            return Some(Run::SeaState(sea_state::SeaState::default()));
        }
        maneuver::Scenario::from_name(name).map(Run::Maneuver)
    }
}

/// Errors of the simulation layer.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// The step size fell below the resolution of the time axis.
    StepSizeUnderflow {
        /// Time reached, s.
        t: f64,
    },
    /// The integrator hit its step budget.
    TooManySteps {
        /// Time reached, s.
        t: f64,
    },
    /// The state became NaN or infinite.
    NonFiniteState {
        /// Time reached, s.
        t: f64,
    },
    /// An actuator impedance with more zeros than poles cannot be simulated as a torque law.
    ImproperImpedance {
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// A design or seaway that cannot be simulated.
    InvalidDesign {
        /// Why.
        reason: String,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::StepSizeUnderflow { t } => write!(f, "step size underflow at t = {t} s"),
            SimError::TooManySteps { t } => write!(f, "too many integration steps at t = {t} s"),
            SimError::NonFiniteState { t } => write!(f, "state became non-finite at t = {t} s"),
            SimError::ImproperImpedance {
                num_degree,
                den_degree,
            } => write!(
                f,
                "impedance of numerator degree {num_degree} over denominator degree {den_degree} is improper"
            ),
            SimError::InvalidDesign { reason } => write!(f, "invalid design: {reason}"),
        }
    }
}

impl std::error::Error for SimError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_by_name() {
        assert!(matches!(
            Run::from_name("full_sweep"),
            Some(Run::Maneuver(_))
        ));
        assert!(matches!(
            Run::from_name("emergency-surfacing"),
            Some(Run::Maneuver(_))
        ));
        assert!(matches!(
            Run::from_name("sea-state"),
            Some(Run::SeaState(_))
        ));
        assert_eq!(Run::from_name("barrel-roll"), None);
    }
}
