//! The 6-DOF submarine model, integrator, maneuvers and actuator requirements.

pub mod integrator;
pub mod model;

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
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::StepSizeUnderflow { t } => write!(f, "step size underflow at t = {t} s"),
            SimError::TooManySteps { t } => write!(f, "too many integration steps at t = {t} s"),
            SimError::NonFiniteState { t } => write!(f, "state became non-finite at t = {t} s"),
        }
    }
}

impl std::error::Error for SimError {}
