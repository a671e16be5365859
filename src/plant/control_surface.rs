//! The hydrodynamic loads on a submarine control surface (report appendix A.2, eq. 30-33).
//!
//! # Model
//! Hoerner's inverse lift-curve slope of a low-aspect-ratio fin, per radian (eq. 30; the report
//! calls it the lift coefficient, but it is the *inverse* of the lift-curve slope, see `docs/errata.md`):
//!
//! ```text
//! c_h = 1 / (1.8 pi) + A_s / (pi h_s^2)          [1/rad]^-1
//! C_s = 1 / c_h                                    lift-curve slope, 1/rad
//! ```
//!
//! where `A_s` is the plane area (m^2) and `h_s` its height (span, m). With the dynamic pressure
//! `rho U^2 / 2` and two planes (port and starboard), the lift per radian of angle of attack is
//! (eq. 31)
//!
//! ```text
//! F = rho U^2 A_s C_s                              N/rad
//! ```
//!
//! Its centre of pressure sits `l_p` (m) behind the stock, so the hinge moment about the stock,
//! with the angle of attack `delta_s + w/u + l_p q/u` of a plane deflected by `delta_s` on a hull
//! moving with surge `u`, heave `w` and pitch rate `q`, is (eq. 32)
//!
//! ```text
//! M_f = rho A_s C_s l_p (u^2 delta_s + u w + l_p u q)        N m
//! ```
//!
//! Sign convention: `M_f` is the moment the water exerts *against* a positive deflection, i.e. the
//! actuator must supply `+M_f` to hold `delta_s`. Linearized in `delta_s` at `w = q = 0` this is a
//! torsional spring (eq. 33)
//!
//! ```text
//! k_h = rho A_s C_s l_p u^2 > 0                    N m/rad, restoring
//! ```
//!
//! The report writes the plant term as `-K_o/s`, a destabilizing spring; that sign is wrong (see
//! `docs/errata.md`): the water pushes the plane back towards zero angle of attack, so the plant is
//! `Zp(s) = Jt s + B + k_h / s`.
//!
//! With the flagship values rho = 1010 kg/m^3, A_s = 3 m^2, h_s = 2.5 m, l_p = 0.15 m and
//! u = 8 m/s: c_h = 0.329628, C_s = 3.033722 /rad and k_h = 88245.05 N m/rad.
//!
//! # References
//! - S. F. Hoerner and H. V. Borst, *Fluid-Dynamic Lift*, 1985, ch. 3.
//! - Report appendix A.2, eq. 30-33; `docs/errata.md` ("Hydrodynamic stiffness").

use super::{positive, PlantError};
use std::f64::consts::PI;

/// A pair of control surfaces (stern planes) in a uniform flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlSurface {
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Plane area `A_s`, m^2 (each of the two planes).
    pub area: f64,
    /// Plane height (span) `h_s`, m.
    pub height: f64,
    /// Moment arm `l_p` from the stock to the centre of pressure, m.
    pub arm: f64,
    /// Surge speed `u`, m/s.
    pub speed: f64,
}

impl ControlSurface {
    /// Builds a control surface, checking that every parameter is finite and positive.
    pub fn new(rho: f64, area: f64, height: f64, arm: f64, speed: f64) -> Result<Self, PlantError> {
        Ok(ControlSurface {
            rho: positive("rho", rho)?,
            area: positive("area", area)?,
            height: positive("height", height)?,
            arm: positive("arm", arm)?,
            speed: positive("speed", speed)?,
        })
    }

    /// The flagship stern planes of `docs/errata.md`: rho = 1010, A_s = 3, h_s = 2.5, l_p = 0.15, u = 8.
    pub fn flagship() -> Self {
        ControlSurface {
            rho: 1010.0,
            area: 3.0,
            height: 2.5,
            arm: 0.15,
            speed: 8.0,
        }
    }

    /// The same surfaces at another surge speed.
    pub fn at_speed(&self, speed: f64) -> Self {
        ControlSurface { speed, ..*self }
    }

    /// Hoerner's inverse lift-curve slope `c_h = 1/(1.8 pi) + A_s/(pi h_s^2)` (eq. 30), rad.
    pub fn inverse_lift_slope(&self) -> f64 {
        1.0 / (1.8 * PI) + self.area / (PI * self.height * self.height)
    }

    /// The lift-curve slope `C_s = 1/c_h`, 1/rad.
    pub fn lift_slope(&self) -> f64 {
        1.0 / self.inverse_lift_slope()
    }

    /// The lift of both planes per radian of angle of attack, `rho u^2 A_s C_s` (eq. 31), N/rad.
    pub fn lift_per_radian(&self) -> f64 {
        self.rho * self.speed * self.speed * self.area * self.lift_slope()
    }

    /// The lift of both planes at angle of attack `alpha` (rad) and flow speed `u` (m/s), N.
    pub fn lift(&self, u: f64, alpha: f64) -> f64 {
        self.rho * u * u * self.area * self.lift_slope() * alpha
    }

    /// The hinge moment `M_f = rho A_s C_s l_p (u^2 delta + u w + l_p u q)` (eq. 32), N m, for
    /// surge `u` (m/s), heave `w` (m/s), pitch rate `q` (rad/s) and deflection `delta` (rad).
    pub fn hinge_moment(&self, u: f64, w: f64, q: f64, delta: f64) -> f64 {
        self.rho
            * self.area
            * self.lift_slope()
            * self.arm
            * (u * u * delta + u * w + self.arm * u * q)
    }

    /// The linearized restoring stiffness `k_h = rho A_s C_s l_p u^2` (eq. 33), N m/rad.
    pub fn stiffness(&self) -> f64 {
        self.rho * self.area * self.lift_slope() * self.arm * self.speed * self.speed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/errata.md: the flagship parameters give k_h = 88245.05 N m/rad (eq. 33 with eq. 30 inverted).
    #[test]
    fn flagship_stiffness_matches_notes() {
        let c = ControlSurface::flagship();
        assert!((c.inverse_lift_slope() - 0.329628).abs() < 1e-6);
        assert!(
            (c.stiffness() - 88245.05).abs() < 0.005,
            "{}",
            c.stiffness()
        );
    }

    #[test]
    fn hinge_moment_linearizes_to_stiffness() {
        let c = ControlSurface::flagship();
        let d = 1e-3;
        let slope = c.hinge_moment(8.0, 0.0, 0.0, d) / d;
        assert!((slope - c.stiffness()).abs() < 1e-9 * c.stiffness());
        // Heave and pitch rate enter as angle of attack w/u and l_p q/u.
        let m = c.hinge_moment(8.0, 0.4, 0.0, 0.0);
        assert!((m - c.stiffness() * 0.4 / 8.0).abs() < 1e-6);
        let m = c.hinge_moment(8.0, 0.0, 0.1, 0.0);
        assert!((m - c.stiffness() * 0.15 * 0.1 / 8.0).abs() < 1e-6);
    }

    #[test]
    fn stiffness_scales_with_speed_squared() {
        let c = ControlSurface::flagship();
        let r = c.at_speed(4.0).stiffness() / c.stiffness();
        assert!((r - 0.25).abs() < 1e-12);
    }

    #[test]
    fn invalid_parameters_are_rejected() {
        assert!(ControlSurface::new(1010.0, 3.0, 0.0, 0.15, 8.0).is_err());
        assert!(ControlSurface::new(f64::NAN, 3.0, 2.5, 0.15, 8.0).is_err());
    }
}
