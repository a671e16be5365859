//! The 6-DOF submarine: rigid body, added mass, hydrodynamic forces, restoring forces, controls.
//!
//! # Equations (report appendix A.1, eq. 1-29; Fossen 2011, ch. 3, 6 and 8)
//! Body-fixed velocities `nu = [u v w p q r]` (m/s, rad/s), earth-fixed pose
//! `eta = [x y z phi theta psi]` (m, rad; north-east-down, `z` is depth, `theta > 0` bow up):
//!
//! ```text
//! eta' = J(eta) nu                                                  (eq. 3-7)
//! M nu' + C(nu) nu + g(eta) = tau_hydro(nu) + tau_control(nu, u_i)  (eq. 1, 23)
//! ```
//!
//! - `M = M_RB + M_A` (eq. 9, 21): `M_RB = [[m I, -m S(r_G)], [m S(r_G), I_O]]` with the inertia
//!   `I_O` about the body origin from table 4 and `M_A = -[X_u', X_w', ...]`, the added mass of
//!   table 4 made symmetric (see below).
//! - `C(nu) = C_RB(nu) + C_A(nu)` (eq. 10-12, 22), both in the parametrization of Fossen (2011,
//!   eq. 6.43): for a symmetric `M = [[M11, M12], [M21, M22]]`,
//!   `C(nu) = [[0, -S(M11 nu1 + M12 nu2)], [-S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2)]]`.
//!   It gives the same force vector `C(nu) nu` as eq. 10-12 for the rigid body and is skew
//!   symmetric, so `nu^T C(nu) nu = 0`: without damping and restoring forces the kinetic energy
//!   `nu^T M nu / 2` is conserved (a test). `C_A` carries the Munk moment
//!   `(Z_w' - X_u') u w` and the added-mass Coriolis entries that table 4 lists as identities
//!   (`X_vr = -Y_v'`, ...).
//! - `g(eta)` is eq. 13 with weight `W = m g` and buoyancy `B = rho g V + dB(t)` (the ballast
//!   blow adds `dB`).
//! - Hydrodynamic forces `tau_hydro` (eq. 14-17 and the lift derivatives of table 4), with
//!   coefficients in newtons for `u, v, ...` in SI units:
//!
//! ```text
//! X = -X_uu u|u| + X_dsds u^2 ds^2 + X_drdr u^2 dr^2 + X_prop
//! Y = -Y_vv v|v| + Y_uv u v + Y_ur u r + Y_dr u^2 dr
//! Z = -Z_ww w|w| + Z_uw u w + Z_uq u q + Z_ds u^2 ds
//! K = -K_pp p|p| + K_up u p
//! M = -M_qq q|q| + M_uw u w + M_uq u q + M_ds u^2 ds
//! N = -N_rr r|r| + N_uv u v + N_ur u r + N_dr u^2 dr
//! ```
//!
//! # Values the report leaves out, and how we chose them
//! - **Mass**: neutral buoyancy of the hull volume, the hull a prolate spheroid with
//!   `l = 110 m`, `d = l / 8.75 = 12.571 m` (table 3): `V = pi l d^2 / 6 = 9102 m^3`,
//!   `m = rho V = 9.193e6 kg` (a cylinder would give 1.38e7 kg; the spheroid is closer to a
//!   Virginia-class submerged displacement of about 7.9e6 kg).
//! - **Inertias**: table 4 (`I_xx = 2.44e8`, `I_yy = I_zz = 8.13e9` kg m^2), taken about the body
//!   origin; `r_G = (0, 0, 0.55)`, `r_B = (0, 0, -0.55)` m (table 4), a metacentric height of 1.1 m.
//! - **Added mass**: table 4 is not symmetric in two pairs: `M_u' = 6.98e5` against
//!   `X_q' = 6.98e4`, and `N_v' = 1.53e8` against `Y_r' = 1.52e6`. We use the values the table's own
//!   Coriolis identities use (`X_q'`, `Y_r'`) for both entries of each pair.
//! - **Signs**: table 4 mixes conventions. Quadratic damping (`X_uu, Y_vv, Z_ww, K_pp, M_qq,
//!   N_rr`) is applied with the magnitudes of table 4 and the dissipative sign. `M_uq` is printed
//!   `+4.49e8`, which would be pitch anti-damping; by the body's symmetry it must match
//!   `N_ur = -4.77e8`, so we use `-4.49e8`. `Z_uq, Y_ur, K_up, N_ur` and the control derivatives
//!   are used as printed.
//! - **Missing lift derivatives**: table 4 has no `Z_uw, M_uw, Y_uv, N_uv`. We take the fully
//!   appended DARPA SUBOFF values (Roddy 1990): `Z_w' = -0.0139`, total `M_w' = +0.0103` (with
//!   the Munk moment), scaled by `rho/2 l^2` and `rho/2 l^3`. The Munk part `(Z_w' - X_u')` is
//!   already in `C_A` (its nondimensional value is 0.0157), so `M_uw = (0.0103 - 0.0157) rho/2
//!   l^3 = -3.58e6`. By symmetry `Y_uv = Z_uw = -8.49e4` and `N_uv = -M_uw`. Table 4's `Z_uq` and
//!   `M_uq` are within 15 % of SUBOFF's scaled by the same rule, which supports the choice.
//! - **Bow planes**: table 4 gives no bow-plane derivatives, so `delta_b` is not modelled; the
//!   rudder is held at zero in both maneuvers.
//! - **Propeller** (eq. 20, `X_prop`): a speed governor
//!   `X_prop = clamp(X_uu u0^2 + k_u (u0 - u), 0, 3 X_uu u0^2)` with `k_u = (m + m_A11) / 30 s`,
//!   so the cruise speed `u0` (default 8 m/s, the flagship's) is held against the plane drag, a
//!   conservative choice for hinge loads, which grow with `u^2`.
//! - The second-order cross terms of eq. 16-17 (`X_q|q|`, `Y_r|r|`, ...) and the remaining
//!   products of table 4 (`X_pp, X_rr, M_pp, ...`) are left out: they act in roll and yaw, which
//!   neither maneuver excites.
//!
//! # References
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley, 2011.
//! - M. Gertler and G. R. Hagen, "Standard equations of motion for submarine simulation",
//!   NSRDC report 2510, 1967; J. Feldman, DTNSRDC/SPD-0393-09, 1979.
//! - R. F. Roddy, "Investigation of the stability and control characteristics of several
//!   configurations of the DARPA SUBOFF model", DTRC/SHD-1298-08, 1990.
//! - G. D. Watt, "Modelling and simulating unsteady six degrees-of-freedom submarine rising
//!   maneuvers", DRDC Atlantic TR 2007-008 (the report's ref. \[5\]).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use std::f64::consts::PI;

/// A 6-vector (`nu`, `eta` or a force).
pub type Vector6 = SVector<f64, 6>;
/// A 6x6 matrix.
pub type Matrix6 = SMatrix<f64, 6, 6>;
/// The 12 rigid-body states `[eta; nu]`.
pub type BodyState = SVector<f64, 12>;

/// Skew-symmetric cross-product matrix: `S(a) b = a x b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The hull: geometry, mass properties, fluid (table 3, table 4).
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    /// Length, m.
    pub length: f64,
    /// Diameter, m.
    pub diameter: f64,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Displaced volume, m^3.
    pub volume: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of gravity in body axes, m.
    pub r_g: Vector3<f64>,
    /// Centre of buoyancy in body axes, m.
    pub r_b: Vector3<f64>,
    /// Inertia about the body origin, kg m^2.
    pub inertia: Matrix3<f64>,
}

impl Hull {
    /// The Virginia-class hull of table 3 as a prolate spheroid, neutrally buoyant.
    pub fn virginia() -> Self {
        let length = 110.0;
        let diameter = length / 8.75;
        let rho = 1010.0;
        let volume = PI * length * diameter * diameter / 6.0;
        Hull {
            length,
            diameter,
            rho,
            g: 9.81,
            volume,
            mass: rho * volume,
            r_g: Vector3::new(0.0, 0.0, 0.55),
            r_b: Vector3::new(0.0, 0.0, -0.55),
            inertia: Matrix3::from_diagonal(&Vector3::new(2.44e8, 8.13e9, 8.13e9)),
        }
    }

    /// The weight `m g`, N.
    pub fn weight(&self) -> f64 {
        self.mass * self.g
    }

    /// The buoyancy of the hull volume `rho g V`, N.
    pub fn buoyancy(&self) -> f64 {
        self.rho * self.g * self.volume
    }

    /// The rigid-body inertia matrix `M_RB` (eq. 9).
    pub fn rigid_body_mass(&self) -> Matrix6 {
        let m = self.mass;
        let s = skew(&self.r_g) * m;
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&s);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        out
    }
}

/// Hydrodynamic coefficients (table 4, completed as documented in the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrodynamics {
    /// Added mass `M_A` (symmetric, positive definite), SI units.
    pub added_mass: Matrix6,
    /// Quadratic damping magnitudes `[X_uu, Y_vv, Z_ww, K_pp, M_qq, N_rr]`.
    pub quadratic: [f64; 6],
    /// `Z_uw`, N s^2/m^2.
    pub z_uw: f64,
    /// `Z_uq`.
    pub z_uq: f64,
    /// `M_uw`.
    pub m_uw: f64,
    /// `M_uq`.
    pub m_uq: f64,
    /// `Y_uv`.
    pub y_uv: f64,
    /// `Y_ur`.
    pub y_ur: f64,
    /// `N_uv`.
    pub n_uv: f64,
    /// `N_ur`.
    pub n_ur: f64,
    /// `K_up`.
    pub k_up: f64,
    /// `X_dsds`.
    pub x_dsds: f64,
    /// `X_drdr`.
    pub x_drdr: f64,
    /// `Z_ds` (per `u^2`).
    pub z_ds: f64,
    /// `M_ds` (per `u^2`).
    pub m_ds: f64,
    /// `Y_dr` (per `u^2`).
    pub y_dr: f64,
    /// `N_dr` (per `u^2`).
    pub n_dr: f64,
}

impl Hydrodynamics {
    /// Table 4 with the completions of the module docs, for a hull of length `l` in water of
    /// density `rho` (for the SUBOFF lift derivatives).
    pub fn table4(rho: f64, l: f64) -> Self {
        // Added-mass derivatives of table 4 (X_u', X_w', X_q', Y_v', Y_p', Y_r', Z_w', Z_q',
        // K_p', K_r', M_q', N_r'), symmetrized as documented.
        let (xud, xwd, xqd) = (-3.69e5, -1.91e3, 6.98e4);
        let (yvd, ypd, yrd) = (-1.32e6, -2.16e7, 1.52e6);
        let (zwd, zqd) = (-1.09e7, -1.90e7);
        let (kpd, krd) = (-2.18e8, -1.67e8);
        let mqd = -7.49e9;
        let nrd = -7.64e9;
        let d = [
            [xud, 0.0, xwd, 0.0, xqd, 0.0],
            [0.0, yvd, 0.0, ypd, 0.0, yrd],
            [xwd, 0.0, zwd, 0.0, zqd, 0.0],
            [0.0, ypd, 0.0, kpd, 0.0, krd],
            [xqd, 0.0, zqd, 0.0, mqd, 0.0],
            [0.0, yrd, 0.0, krd, 0.0, nrd],
        ];
        let added_mass = Matrix6::from_fn(|i, j| -d[i][j]);
        let half_rho = 0.5 * rho;
        let munk = (-zwd + xud) / (half_rho * l.powi(3));
        let z_uw = -0.0139 * half_rho * l * l;
        let m_uw = (0.0103 - munk) * half_rho * l.powi(3);
        Hydrodynamics {
            added_mass,
            quadratic: [1.00e4, 2.68e6, 2.68e4, 1.63e6, 1.06e10, 1.06e10],
            z_uw,
            z_uq: -8.84e6,
            m_uw,
            m_uq: -4.49e8,
            y_uv: z_uw,
            y_ur: 7.43e6,
            n_uv: -m_uw,
            n_ur: -4.77e8,
            k_up: -3.13e7,
            x_dsds: -1.27e5,
            x_drdr: -1.27e5,
            z_ds: -1.58e5,
            m_ds: -7.34e6,
            y_dr: 1.46e5,
            n_dr: -7.34e6,
        }
    }
}

/// Which force groups are on (the unforced, undamped rigid body switches them off).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForceModel {
    /// Added mass in `M` and `C_A`.
    pub added_mass: bool,
    /// Damping, lift and control forces.
    pub hydrodynamics: bool,
    /// Weight and buoyancy.
    pub restoring: bool,
    /// Propeller thrust.
    pub propulsion: bool,
}

impl ForceModel {
    /// Everything on.
    pub fn full() -> Self {
        ForceModel {
            added_mass: true,
            hydrodynamics: true,
            restoring: true,
            propulsion: true,
        }
    }

    /// The free rigid body in vacuum (no added mass, no forces).
    pub fn rigid_body() -> Self {
        ForceModel {
            added_mass: false,
            hydrodynamics: false,
            restoring: false,
            propulsion: false,
        }
    }
}

/// The control inputs of eq. 20 and the ballast state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Rudder deflection, rad.
    pub rudder: f64,
    /// Stern-plane deflection, rad (positive: trailing edge down, bow-down moment).
    pub stern: f64,
    /// Extra buoyancy from blown ballast, N.
    pub ballast: f64,
}

/// The submarine model.
#[derive(Debug, Clone, PartialEq)]
pub struct Submarine {
    /// Hull and mass properties.
    pub hull: Hull,
    /// Hydrodynamic coefficients.
    pub hydro: Hydrodynamics,
    /// Which forces act.
    pub forces: ForceModel,
    /// Cruise speed held by the propeller governor, m/s.
    pub cruise_speed: f64,
    /// Total inertia `M` and its inverse (constant, computed once).
    mass: Matrix6,
    mass_inv: Matrix6,
}

impl Submarine {
    /// The Virginia-class model with every force, at cruise speed `u0` (m/s).
    pub fn virginia(cruise_speed: f64) -> Self {
        let hull = Hull::virginia();
        let hydro = Hydrodynamics::table4(hull.rho, hull.length);
        Submarine::new(hull, hydro, ForceModel::full(), cruise_speed)
    }

    /// A model from its parts.
    pub fn new(hull: Hull, hydro: Hydrodynamics, forces: ForceModel, cruise_speed: f64) -> Self {
        let mut mass = hull.rigid_body_mass();
        if forces.added_mass {
            mass += hydro.added_mass;
        }
        let mass_inv = mass.try_inverse().unwrap_or_else(Matrix6::zeros);
        Submarine {
            hull,
            hydro,
            forces,
            cruise_speed,
            mass,
            mass_inv,
        }
    }

    /// The total inertia matrix `M = M_RB + M_A`.
    pub fn mass_matrix(&self) -> &Matrix6 {
        &self.mass
    }

    /// The kinetic energy `nu^T M nu / 2`, J.
    pub fn kinetic_energy(&self, nu: &Vector6) -> f64 {
        0.5 * nu.dot(&(self.mass * nu))
    }

    /// The cruise thrust `X_uu u0^2`, N.
    pub fn cruise_thrust(&self) -> f64 {
        self.hydro.quadratic[0] * self.cruise_speed * self.cruise_speed
    }

    /// The governor gain `k_u`, N s/m.
    fn governor_gain(&self) -> f64 {
        (self.hull.mass + self.hydro.added_mass[(0, 0)]) / 30.0
    }

    /// The propeller thrust of the speed governor at surge speed `u`, N.
    pub fn thrust(&self, u: f64) -> f64 {
        if !self.forces.propulsion {
            return 0.0;
        }
        let t0 = self.cruise_thrust();
        (t0 + self.governor_gain() * (self.cruise_speed - u)).clamp(0.0, 3.0 * t0)
    }

    /// The Coriolis-centripetal force `C(nu) nu` (left-hand side) for an inertia matrix `m`.
    pub fn coriolis(m: &Matrix6, nu: &Vector6) -> Vector6 {
        Self::coriolis_matrix(m, nu) * nu
    }

    /// The matrix `C(nu)` of Fossen (2011, eq. 6.43) for a symmetric inertia `m`.
    pub fn coriolis_matrix(m: &Matrix6, nu: &Vector6) -> Matrix6 {
        let nu1 = nu.fixed_rows::<3>(0);
        let nu2 = nu.fixed_rows::<3>(3);
        let a1 = m.fixed_view::<3, 3>(0, 0) * nu1 + m.fixed_view::<3, 3>(0, 3) * nu2;
        let a2 = m.fixed_view::<3, 3>(3, 0) * nu1 + m.fixed_view::<3, 3>(3, 3) * nu2;
        let s1 = skew(&a1);
        let s2 = skew(&a2);
        let mut c = Matrix6::zeros();
        c.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s1));
        c.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-s1));
        c.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-s2));
        c
    }

    /// The restoring force `g(eta)` of eq. 13 (left-hand side), with extra buoyancy `ballast` (N)
    /// acting at the centre of buoyancy.
    pub fn restoring(&self, eta: &Vector6, ballast: f64) -> Vector6 {
        if !self.forces.restoring {
            return Vector6::zeros();
        }
        let w = self.hull.weight();
        let b = self.hull.buoyancy() + ballast;
        let (sphi, cphi) = eta[3].sin_cos();
        let (sth, cth) = eta[4].sin_cos();
        let (g, bb) = (&self.hull.r_g, &self.hull.r_b);
        Vector6::new(
            (w - b) * sth,
            -(w - b) * cth * sphi,
            -(w - b) * cth * cphi,
            -(g.y * w - bb.y * b) * cth * cphi + (g.z * w - bb.z * b) * cth * sphi,
            (g.z * w - bb.z * b) * sth + (g.x * w - bb.x * b) * cth * cphi,
            -(g.x * w - bb.x * b) * cth * sphi + (g.y * w - bb.y * b) * sth,
        )
    }

    /// The hydrodynamic, control and propeller forces (right-hand side) of the module docs.
    pub fn hydrodynamic(&self, nu: &Vector6, inputs: &Inputs) -> Vector6 {
        let mut tau = Vector6::zeros();
        tau[0] = self.thrust(nu[0]);
        if !self.forces.hydrodynamics {
            return tau;
        }
        let h = &self.hydro;
        let [u, v, w, p, q, r] = [nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]];
        let (ds, dr) = (inputs.stern, inputs.rudder);
        let uu = u * u;
        tau[0] += -h.quadratic[0] * u * u.abs() + h.x_dsds * uu * ds * ds + h.x_drdr * uu * dr * dr;
        tau[1] = -h.quadratic[1] * v * v.abs() + h.y_uv * u * v + h.y_ur * u * r + h.y_dr * uu * dr;
        tau[2] = -h.quadratic[2] * w * w.abs() + h.z_uw * u * w + h.z_uq * u * q + h.z_ds * uu * ds;
        tau[3] = -h.quadratic[3] * p * p.abs() + h.k_up * u * p;
        tau[4] = -h.quadratic[4] * q * q.abs() + h.m_uw * u * w + h.m_uq * u * q + h.m_ds * uu * ds;
        tau[5] = -h.quadratic[5] * r * r.abs() + h.n_uv * u * v + h.n_ur * u * r + h.n_dr * uu * dr;
        tau
    }

    /// The kinematic transformation `J(eta)` of eq. 4-7.
    pub fn kinematics(eta: &Vector6) -> Matrix6 {
        let (sphi, cphi) = eta[3].sin_cos();
        let (sth, cth) = eta[4].sin_cos();
        let (spsi, cpsi) = eta[5].sin_cos();
        let tth = sth / cth;
        let j1 = Matrix3::new(
            cpsi * cth,
            -spsi * cphi + cpsi * sth * sphi,
            spsi * sphi + cpsi * cphi * sth,
            spsi * cth,
            cpsi * cphi + sphi * sth * spsi,
            -cpsi * sphi + sth * spsi * cphi,
            -sth,
            cth * sphi,
            cth * cphi,
        );
        let j2 = Matrix3::new(
            1.0,
            sphi * tth,
            cphi * tth,
            0.0,
            cphi,
            -sphi,
            0.0,
            sphi / cth,
            cphi / cth,
        );
        let mut j = Matrix6::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&j1);
        j.fixed_view_mut::<3, 3>(3, 3).copy_from(&j2);
        j
    }

    /// The rigid-body state derivative `[eta'; nu']` for given inputs.
    pub fn derivative(&self, x: &BodyState, inputs: &Inputs) -> BodyState {
        let eta: Vector6 = x.fixed_rows::<6>(0).into_owned();
        let nu: Vector6 = x.fixed_rows::<6>(6).into_owned();
        let eta_dot = Self::kinematics(&eta) * nu;
        let force = self.hydrodynamic(&nu, inputs)
            - Self::coriolis(&self.mass, &nu)
            - self.restoring(&eta, inputs.ballast);
        let nu_dot = self.mass_inv * force;
        let mut out = BodyState::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&eta_dot);
        out.fixed_rows_mut::<6>(6).copy_from(&nu_dot);
        out
    }

    /// The analytic linearization `A = d[eta'; nu']/d[eta; nu]` about straight and level flight
    /// at `u = u0` (planes at zero, neutral buoyancy).
    ///
    /// - Kinematics: `J(0) = I` on `nu`, and `d(J nu0)/d eta` gives `z' = -u0 theta`,
    ///   `y' = u0 psi`.
    /// - `C(nu) nu` is quadratic, so its derivative is `C(nu0) + [C(e_j) nu0]_j` exactly.
    /// - Damping: `-2 X_uu u0` in surge, the governor `-k_u`, and the lift derivatives times `u0`
    ///   (`Z_uw u0`, `M_uq u0`, ...); the `|.|` terms have zero slope at rest.
    /// - Restoring: `(z_G W - z_B B)` on roll and pitch angle.
    pub fn linearize(&self, u0: f64) -> SMatrix<f64, 12, 12> {
        let h = &self.hydro;
        let mut a = SMatrix::<f64, 12, 12>::zeros();
        // Kinematics.
        for i in 0..6 {
            a[(i, 6 + i)] = 1.0;
        }
        a[(2, 4)] = -u0;
        a[(1, 5)] = u0;
        // Forces (right-hand side) per unit perturbation.
        let nu0 = Vector6::new(u0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut dnu = Matrix6::zeros();
        let c0 = Self::coriolis_matrix(&self.mass, &nu0);
        for j in 0..6 {
            let e = Vector6::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
            let col = c0 * e + Self::coriolis_matrix(&self.mass, &e) * nu0;
            dnu.set_column(j, &(-col));
        }
        if self.forces.hydrodynamics {
            dnu[(0, 0)] += -2.0 * h.quadratic[0] * u0.abs();
            dnu[(1, 1)] += h.y_uv * u0;
            dnu[(1, 5)] += h.y_ur * u0;
            dnu[(2, 2)] += h.z_uw * u0;
            dnu[(2, 4)] += h.z_uq * u0;
            dnu[(3, 3)] += h.k_up * u0;
            dnu[(4, 2)] += h.m_uw * u0;
            dnu[(4, 4)] += h.m_uq * u0;
            dnu[(5, 1)] += h.n_uv * u0;
            dnu[(5, 5)] += h.n_ur * u0;
        }
        if self.forces.propulsion {
            let t0 = self.cruise_thrust();
            let t = t0 + self.governor_gain() * (self.cruise_speed - u0);
            if t > 0.0 && t < 3.0 * t0 {
                dnu[(0, 0)] -= self.governor_gain();
            }
        }
        let mut deta = Matrix6::zeros();
        if self.forces.restoring {
            let w = self.hull.weight();
            let b = self.hull.buoyancy();
            let bg = self.hull.r_g.z * w - self.hull.r_b.z * b;
            deta[(3, 3)] = -bg;
            deta[(4, 4)] = -bg;
        }
        let top = self.mass_inv * deta;
        let bottom = self.mass_inv * dnu;
        a.fixed_view_mut::<6, 6>(6, 0).copy_from(&top);
        a.fixed_view_mut::<6, 6>(6, 6).copy_from(&bottom);
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::integrator::{integrate, Control, Tolerances};
    use nalgebra::Complex;

    #[test]
    fn mass_from_neutral_buoyancy() {
        let h = Hull::virginia();
        assert!((h.volume - 9102.0).abs() < 1.0, "{}", h.volume);
        assert!((h.mass - 9.193e6).abs() < 1e3);
        assert!((h.weight() - h.buoyancy()).abs() < 1e-6 * h.weight());
    }

    #[test]
    fn inertia_is_symmetric_positive_definite() {
        let s = Submarine::virginia(8.0);
        let m = s.mass_matrix();
        assert!((m - m.transpose()).norm() < 1e-6 * m.norm());
        assert!(m.cholesky().is_some());
    }

    #[test]
    fn coriolis_is_power_free_and_gives_the_munk_moment() {
        let s = Submarine::virginia(8.0);
        let nu = Vector6::new(8.0, 0.3, -0.4, 0.02, 0.01, -0.03);
        let p = nu.dot(&Submarine::coriolis(s.mass_matrix(), &nu));
        assert!(p.abs() < 1e-9 * s.kinetic_energy(&nu), "{p}");
        // Pure surge and heave: the right-hand-side pitch moment is the Munk moment
        // (m33 - m11) u w = (X_u' - Z_w') u w, nose-up, plus the X_w' coupling m13 (u^2 - w^2).
        let nu = Vector6::new(8.0, 0.0, 0.5, 0.0, 0.0, 0.0);
        let c = Submarine::coriolis(s.mass_matrix(), &nu);
        let munk = (1.09e7 - 3.69e5) * 8.0 * 0.5 + 1.91e3 * (64.0 - 0.25);
        assert!((-c[4] - munk).abs() < 1e-6 * munk, "{} {munk}", -c[4]);
    }

    /// The unforced, undamped rigid body conserves its kinetic energy.
    #[test]
    fn free_rigid_body_conserves_energy() {
        for forces in [
            ForceModel::rigid_body(),
            ForceModel {
                added_mass: true,
                ..ForceModel::rigid_body()
            },
        ] {
            let s = Submarine::new(
                Hull::virginia(),
                Hydrodynamics::table4(1010.0, 110.0),
                forces,
                8.0,
            );
            let nu0 = Vector6::new(1.0, 0.2, -0.3, 0.05, 0.004, -0.006);
            let mut x0 = BodyState::zeros();
            x0.fixed_rows_mut::<6>(6).copy_from(&nu0);
            let e0 = s.kinetic_energy(&nu0);
            let tol = Tolerances {
                rtol: 1e-10,
                atol: 1e-12,
                h_max: 1.0,
                max_steps: 100_000,
            };
            let mut worst = 0.0f64;
            integrate(
                |_, x: &BodyState| s.derivative(x, &Inputs::default()),
                0.0,
                x0,
                120.0,
                &tol,
                |step| {
                    let nu: Vector6 = step.y1.fixed_rows::<6>(6).into_owned();
                    worst = worst.max((s.kinetic_energy(&nu) / e0 - 1.0).abs());
                    Control::Continue
                },
            )
            .unwrap();
            assert!(worst < 1e-8, "relative energy drift {worst}");
        }
    }

    /// Eigenvalues of the analytic linearization against a central-difference Jacobian of the
    /// nonlinear model.
    #[test]
    fn linearization_matches_finite_differences() {
        let s = Submarine::virginia(8.0);
        let mut x0 = BodyState::zeros();
        x0[6] = 8.0;
        let a = s.linearize(8.0);
        let mut fd = SMatrix::<f64, 12, 12>::zeros();
        for j in 0..12 {
            let h = if j == 6 { 1e-4 } else { 1e-6 };
            let mut xp = x0;
            let mut xm = x0;
            xp[j] += h;
            xm[j] -= h;
            let col = (s.derivative(&xp, &Inputs::default())
                - s.derivative(&xm, &Inputs::default()))
                / (2.0 * h);
            fd.set_column(j, &col);
        }
        let mut ea: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
        let mut ef: Vec<Complex<f64>> = fd.complex_eigenvalues().iter().copied().collect();
        let key = |z: &Complex<f64>| {
            (z.re * 1e6).round() as i64 * 1_000_000_000 + (z.im * 1e6).round() as i64
        };
        ea.sort_by_key(key);
        ef.sort_by_key(key);
        for (x, y) in ea.iter().zip(&ef) {
            assert!(
                (x - y).norm() < 1e-5 * (1.0 + x.norm()),
                "{x} vs {y}\n{ea:?}\n{ef:?}"
            );
        }
        // Straight and level flight is dynamically stable: no eigenvalue in the right half plane
        // (the zero eigenvalues are the positions x, y, z and the heading).
        for z in &ea {
            assert!(z.re < 1e-9, "unstable mode {z}");
        }
    }
}
