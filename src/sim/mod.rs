//! The 6-DOF submarine model, integrator, maneuvers and actuator requirements.
