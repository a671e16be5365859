//! The 6-DOF submarine model, integrator, maneuvers and actuator requirements.

pub mod figures;
pub mod integrator;
pub mod maneuver;
pub mod model;
pub mod requirements;
pub mod sea_state;

use std::fmt;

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
