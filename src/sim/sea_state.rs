//! Time-domain comparison of actuator designs in a seaway (report appendix C.4-C.6).
//!
//! # Plant and disturbance
//! The control-surface plant with a rigid shaft (`NOTES.md`, eq. 41-42 with `K -> infinity`):
//!
//! ```text
//! Jt theta'' + B theta' + k_h theta = T_d(t) - T_a(t),     Zp(s) = Jt s + B + k_h / s
//! ```
//!
//! with `Jt = 23200 kg m^2`, `B = 226000 N m s/rad`, `k_h = 88245.05 N m/rad` (the flagship).
//! The actuator is an impedance between hull and surface: `T_a = Za(s) omega` with
//! `omega = theta'`, so the surface rate per disturbance torque is `1 / (Zp + Za)` (`NOTES.md`).
//!
//! The disturbance is the wave-induced part of eq. 32: the `u w` term with `w` the vertical
//! orbital velocity of the waves at the plane's depth `d`,
//! `T_d(t) = rho A_s C_s l_p u w_wave(t) = (k_h / u) w_wave(t)`. For a deep-water wave component
//! of amplitude `a_k` and frequency `w_k`, the orbital velocity at depth `d` has amplitude
//! `w_k a_k exp(-w_k^2 d / g)`; the elevation is a seeded random-phase Pierson-Moskowitz
//! realization ([`crate::plant::ocean`]). The first `ramp` seconds are faded in with a
//! raised-cosine window so that the designs are compared in (statistically) steady state rather
//! than on the start-up transient. Defaults: Beaufort 10 (`H_s = 9 m`, the sea whose peak matches
//! the report's shaping filter), `d = 20 m`, `u = 8 m/s`, 200 components over 0.1-3 rad/s,
//! 600 s, a 60 s ramp, seed 1.
//!
//! # Designs
//! A design is a sum of parts, each an `f64` transfer function in descending coefficients and
//! marked passive (built from springs, dampers, inerters) or active (produced by a powered motor).
//! Each part is realized in controllable canonical form (`x' = A x + b omega`,
//! `T = c x + d omega`; it must be proper). For the comparison of C.4-C.5:
//! - **(a) purely active**: one active part `Za`;
//! - **(b) separated**: the passive part of eq. 45 (`b11 + 1/(s/k12 + 1/b12)`, a damper plus a
//!   Maxwell spring-damper) built physically, the active remainder `Za - Z_passive` by the motor;
//! - **(c) passive reduced**: one passive part `Zred` (eq. 53);
//! - and, for reference, the **natural** plant (no actuator, `Za = 0`).
//!
//! # Energy
//! A part with torque `T_k` absorbs the power `T_k omega` from the surface. The motor of the
//! active parts delivers `P_m = -sum_active T_k omega`; the energy it *draws* is
//! `int max(P_m, 0) dt` (`energy_j`, no regeneration), its net energy `int P_m dt`. The passive
//! parts dissipate or store `int sum_passive T_k omega dt` and draw nothing from a supply.
//!
//! # References
//! - Report appendix C.3-C.6, eq. 44-54; `NOTES.md`.
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, 2011, section
//!   8.2 (deep-water orbital velocities decay as `exp(-k z)`, `k = w^2 / g`).

use super::integrator::{integrate, Control, Stats, Tolerances};
use super::SimError;
use crate::plant::{
    BandReject, ControlSurface, PiersonMoskowitz, TransferFunction, WaveRealization,
};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

/// The control-surface plant `Zp(s) = Jt s + B + k_h / s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePlant {
    /// Total inertia `Jt = Js + Jm`, kg m^2.
    pub inertia: f64,
    /// Total damping `B = B1 + B2`, N m s/rad.
    pub damping: f64,
    /// Hydrodynamic stiffness `k_h`, N m/rad.
    pub stiffness: f64,
}

impl SurfacePlant {
    /// The flagship plant (`NOTES.md`).
    pub fn flagship() -> Self {
        SurfacePlant {
            inertia: 20000.0 + 3200.0,
            damping: 200000.0 + 26000.0,
            stiffness: ControlSurface::flagship().stiffness(),
        }
    }

    /// `Zp = (Jt s^2 + B s + k_h) / s`.
    pub fn impedance(&self) -> TransferFunction {
        TransferFunction {
            num: vec![self.inertia, self.damping, self.stiffness],
            den: vec![1.0, 0.0],
        }
    }

    /// The actuator impedance `Za = Zp (1/BR - 1)` that makes `1/(Zp + Za) = BR/Zp`, in `f64`
    /// with the spurious pole-zero pair at the origin cancelled.
    pub fn band_reject_actuator(&self, spec: &BandReject) -> TransferFunction {
        let br = spec.transfer_function();
        // 1/BR - 1 = (D - N) / N.
        let diff = TransferFunction {
            num: crate::plant::tf::poly_add(
                &br.den,
                &br.num.iter().map(|c| -c).collect::<Vec<_>>(),
            ),
            den: br.num.clone(),
        };
        let diff = TransferFunction::new(diff.num.clone(), diff.den.clone()).unwrap_or(diff);
        self.impedance().mul(&diff).cancel_origin(1e-12)
    }
}

/// The report's passive part of eq. 45: `b11 + 1/(s/k12 + 1/b12)`.
pub fn report_passive_part() -> TransferFunction {
    let v = crate::published::values("eq45");
    let (b11, k12, b12) = (v[0], v[1], v[2]);
    TransferFunction {
        num: vec![b11 * b12, b11 * k12 + k12 * b12],
        den: vec![b12, k12],
    }
}

/// The reduced passive impedance of eq. 53.
pub fn report_reduced() -> TransferFunction {
    let v = crate::published::values("eq53");
    TransferFunction {
        num: v[..3].to_vec(),
        den: v[3..].to_vec(),
    }
}

/// Whether a part is built physically or produced by the motor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Part {
    /// Springs, dampers, inerters: no supply.
    Passive,
    /// Torque from the powered motor.
    Active,
}

/// An actuator design: a sum of impedance parts.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// Its name.
    pub name: String,
    /// A short identifier for JSON keys (`natural`, `active`, `separated`, `passive`).
    pub key: String,
    /// The parts.
    pub parts: Vec<(Part, TransferFunction)>,
}

impl Design {
    /// No actuator (the natural response).
    pub fn natural() -> Self {
        Design {
            name: "natural (no actuator)".to_string(),
            key: "natural".to_string(),
            parts: Vec::new(),
        }
    }

    /// (a) `Za` realized entirely by the motor.
    pub fn purely_active(za: TransferFunction) -> Self {
        Design {
            name: "(a) purely active Za".to_string(),
            key: "active".to_string(),
            parts: vec![(Part::Active, za)],
        }
    }

    /// (b) `passive` built physically, `za - passive` by the motor.
    pub fn separated(za: TransferFunction, passive: TransferFunction) -> Self {
        let active = za.sub(&passive);
        Design {
            name: "(b) passive part + active remainder".to_string(),
            key: "separated".to_string(),
            parts: vec![(Part::Passive, passive), (Part::Active, active)],
        }
    }

    /// (c) a passive network.
    pub fn passive(z: TransferFunction) -> Self {
        Design {
            name: "(c) passive reduced Zred".to_string(),
            key: "passive".to_string(),
            parts: vec![(Part::Passive, z)],
        }
    }

    /// The total impedance at a complex point.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        self.parts.iter().map(|(_, z)| z.eval(s)).sum()
    }
}

/// A proper transfer function in controllable canonical form.
#[derive(Debug, Clone, PartialEq)]
pub struct Lti {
    /// State matrix.
    pub a: DMatrix<f64>,
    /// Input vector.
    pub b: DVector<f64>,
    /// Output row.
    pub c: DVector<f64>,
    /// Feedthrough.
    pub d: f64,
}

impl Lti {
    /// Realizes `N/D` (descending coefficients, `deg N <= deg D`).
    pub fn from_tf(tf: &TransferFunction) -> Result<Self, SimError> {
        let tf = TransferFunction::new(tf.num.clone(), tf.den.clone())
            .map_err(|_| SimError::InvalidDesign {
                reason: "zero or non-finite denominator".to_string(),
            })?
            .normalized();
        if !tf.is_proper() {
            return Err(SimError::ImproperImpedance {
                num_degree: tf.num_degree(),
                den_degree: tf.den_degree(),
            });
        }
        let n = tf.den_degree();
        let mut num = vec![0.0; n + 1 - tf.num.len()];
        num.extend_from_slice(&tf.num);
        let d = num[0];
        // Strictly proper remainder: num - d den, coefficients of s^(n-1) .. s^0.
        let rem: Vec<f64> = (1..=n).map(|k| num[k] - d * tf.den[k]).collect();
        let mut a = DMatrix::zeros(n, n);
        for k in 0..n {
            a[(0, k)] = -tf.den[k + 1];
            if k + 1 < n {
                a[(k + 1, k)] = 1.0;
            }
        }
        let mut b = DVector::zeros(n);
        if n > 0 {
            b[0] = 1.0;
        }
        Ok(Lti {
            a,
            b,
            c: DVector::from_vec(rem),
            d,
        })
    }

    /// The order.
    pub fn order(&self) -> usize {
        self.b.len()
    }

    /// `c^T (sI - A)^-1 b + d` at a complex point (for tests).
    pub fn eval(&self, s: Complex64) -> Complex64 {
        let n = self.order();
        if n == 0 {
            return Complex64::new(self.d, 0.0);
        }
        let m = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
            let id = if i == j { s } else { Complex64::new(0.0, 0.0) };
            id - Complex64::new(self.a[(i, j)], 0.0)
        });
        let b = self.b.map(|x| Complex64::new(x, 0.0));
        let x = m.lu().solve(&b).unwrap_or_else(|| DVector::zeros(n));
        let c = self.c.map(|x| Complex64::new(x, 0.0));
        c.dot(&x) + self.d
    }
}

/// The seaway and run settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    /// The wave spectrum.
    pub spectrum: PiersonMoskowitz,
    /// Depth of the planes, m.
    pub depth: f64,
    /// Surge speed, m/s.
    pub speed: f64,
    /// Number of wave components.
    pub components: usize,
    /// Frequency range of the components, rad/s.
    pub band: (f64, f64),
    /// Seed of the random phases.
    pub seed: u64,
    /// Length of the run, s.
    pub duration: f64,
    /// Fade-in time, s.
    pub ramp: f64,
    /// Interval of the stored samples, s.
    pub sample_interval: f64,
}

impl Default for SeaState {
    fn default() -> Self {
        SeaState {
            spectrum: PiersonMoskowitz::from_beaufort(crate::plant::ocean::DEFAULT_BEAUFORT)
                .unwrap_or(PiersonMoskowitz { hs: 9.0, g: 9.81 }),
            depth: 20.0,
            speed: 8.0,
            components: 200,
            band: (0.1, 3.0),
            seed: 1,
            duration: 600.0,
            ramp: 60.0,
            sample_interval: 0.5,
        }
    }
}

impl SeaState {
    /// The disturbance torque as a sum of cosines, N m.
    pub fn disturbance(&self, plant: &SurfacePlant) -> Result<WaveRealization, SimError> {
        let waves = self
            .spectrum
            .realization(self.components, self.band.0, self.band.1, self.seed)
            .map_err(|e| SimError::InvalidDesign {
                reason: e.to_string(),
            })?;
        let (g, d, gain) = (self.spectrum.g, self.depth, plant.stiffness / self.speed);
        Ok(waves.filtered(|w| Complex64::new(0.0, w * gain * (-w * w * d / g).exp())))
    }

    /// The fade-in window at time `t`.
    fn window(&self, t: f64) -> f64 {
        if self.ramp <= 0.0 || t >= self.ramp {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * t / self.ramp).cos())
        }
    }
}

/// Sampled time histories of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    /// Times, s.
    pub t: Vec<f64>,
    /// Surface angle, rad.
    pub angle: Vec<f64>,
    /// Disturbance torque, N m.
    pub disturbance: Vec<f64>,
    /// Total actuator torque, N m.
    pub torque: Vec<f64>,
    /// Motor power `P_m`, W.
    pub motor_power: Vec<f64>,
}

/// The outcome for one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignResult {
    /// The design's name.
    pub name: String,
    /// The design's short identifier.
    pub key: String,
    /// Energy drawn by the motor `int max(P_m, 0) dt`, J.
    pub energy_j: f64,
    /// Net motor energy `int P_m dt`, J.
    pub net_motor_energy_j: f64,
    /// Energy absorbed (dissipated or stored) by the passive parts, J.
    pub passive_absorbed_j: f64,
    /// Largest `|P_m|`, W.
    pub peak_motor_power_w: f64,
    /// RMS surface angle after the ramp, rad.
    pub rms_angle_rad: f64,
    /// Largest `|theta|` after the ramp, rad.
    pub max_angle_rad: f64,
    /// RMS actuator torque after the ramp, N m.
    pub rms_torque_nm: f64,
    /// Integrator counters.
    #[serde(skip)]
    pub stats: Stats,
    /// Time histories.
    pub trace: Trace,
}

/// Simulates one design in the seaway.
pub fn simulate(
    plant: &SurfacePlant,
    design: &Design,
    sea: &SeaState,
    progress: &mut dyn FnMut(f64),
) -> Result<DesignResult, SimError> {
    let parts: Vec<(Part, Lti)> = design
        .parts
        .iter()
        .map(|(p, z)| Lti::from_tf(z).map(|l| (*p, l)))
        .collect::<Result<_, _>>()?;
    let disturbance = sea.disturbance(plant)?;
    let n_parts: usize = parts.iter().map(|(_, l)| l.order()).sum();
    // State: theta, omega, part states, E_net, E+, E_passive.
    let n = 2 + n_parts + 3;
    let offsets: Vec<usize> = parts
        .iter()
        .scan(2, |o, (_, l)| {
            let here = *o;
            *o += l.order();
            Some(here)
        })
        .collect();
    // Torques of the passive and active parts at a state.
    let torques = |x: &DVector<f64>| -> (f64, f64) {
        let omega = x[1];
        let (mut tp, mut ta) = (0.0, 0.0);
        for ((kind, l), &o) in parts.iter().zip(&offsets) {
            let xs = x.rows(o, l.order());
            let t = l.c.dot(&xs) + l.d * omega;
            match kind {
                Part::Passive => tp += t,
                Part::Active => ta += t,
            }
        }
        (tp, ta)
    };
    let rhs = |t: f64, x: &DVector<f64>| -> DVector<f64> {
        let (theta, omega) = (x[0], x[1]);
        let (tp, ta) = torques(x);
        let td = sea.window(t) * disturbance.value(t);
        let mut dx = DVector::zeros(n);
        dx[0] = omega;
        dx[1] = (td - plant.damping * omega - plant.stiffness * theta - tp - ta) / plant.inertia;
        for ((_, l), &o) in parts.iter().zip(&offsets) {
            let xs = x.rows(o, l.order());
            let d = &l.a * xs + &l.b * omega;
            dx.rows_mut(o, l.order()).copy_from(&d);
        }
        let pm = -ta * omega;
        dx[n - 3] = pm;
        dx[n - 2] = pm.max(0.0);
        dx[n - 1] = tp * omega;
        dx
    };
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        h_max: 0.1,
        max_steps: 2_000_000,
    };
    let mut trace = Trace {
        t: Vec::new(),
        angle: Vec::new(),
        disturbance: Vec::new(),
        torque: Vec::new(),
        motor_power: Vec::new(),
    };
    let push = |t: f64, x: &DVector<f64>, trace: &mut Trace| {
        let (tp, ta) = torques(x);
        trace.t.push(t);
        trace.angle.push(x[0]);
        trace.disturbance.push(sea.window(t) * disturbance.value(t));
        trace.torque.push(tp + ta);
        trace.motor_power.push(-ta * x[1]);
    };
    let x0 = DVector::zeros(n);
    push(0.0, &x0, &mut trace);
    let dt = sea.sample_interval.max(1e-3);
    let mut next = dt;
    let mut peak = 0.0f64;
    let (_, xf, stats) = integrate(rhs, 0.0, x0, sea.duration, &tol, |step| {
        while next <= step.t1 + 1e-12 {
            let x = step.interpolate(next);
            push(next, &x, &mut trace);
            next += dt;
        }
        let (_, ta) = torques(&step.y1);
        peak = peak.max((ta * step.y1[1]).abs());
        progress(step.t1 / sea.duration);
        Control::Continue
    })?;
    let steady: Vec<usize> = (0..trace.t.len())
        .filter(|&k| trace.t[k] >= sea.ramp)
        .collect();
    let rms = |v: &[f64]| {
        if steady.is_empty() {
            0.0
        } else {
            (steady.iter().map(|&k| v[k] * v[k]).sum::<f64>() / steady.len() as f64).sqrt()
        }
    };
    let max_angle = steady
        .iter()
        .map(|&k| trace.angle[k].abs())
        .fold(0.0, f64::max);
    let peak = trace
        .motor_power
        .iter()
        .map(|p| p.abs())
        .fold(peak, f64::max);
    Ok(DesignResult {
        name: design.name.clone(),
        key: design.key.clone(),
        energy_j: xf[n - 2],
        net_motor_energy_j: xf[n - 3],
        passive_absorbed_j: xf[n - 1],
        peak_motor_power_w: peak,
        rms_angle_rad: rms(&trace.angle),
        max_angle_rad: max_angle,
        rms_torque_nm: rms(&trace.torque),
        stats,
        trace,
    })
}

/// The four designs of the module docs: natural, (a) `za` purely active, (b) `passive` separated
/// from `za` with the remainder active, (c) the passive network `zred`.
pub fn designs(
    za: TransferFunction,
    passive: TransferFunction,
    zred: TransferFunction,
) -> Vec<Design> {
    vec![
        Design::natural(),
        Design::purely_active(za.clone()),
        Design::separated(za, passive),
        Design::passive(zred),
    ]
}

/// [`designs`] for the flagship: Za of eq. 39-44, the passive part of eq. 45, Zred of eq. 53.
pub fn flagship_designs(plant: &SurfacePlant) -> Vec<Design> {
    designs(
        plant.band_reject_actuator(&BandReject::flagship()),
        report_passive_part(),
        report_reduced(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_reject_actuator_gives_the_desired_response() {
        let plant = SurfacePlant::flagship();
        let za = plant.band_reject_actuator(&BandReject::flagship());
        assert_eq!((za.num_degree(), za.den_degree()), (4, 4));
        // Denominator ((s + 3/5)(s + 5/6))^2, monic.
        let d = crate::plant::tf::poly_eval(&za.den, Complex64::new(-0.6, 0.0));
        assert!(d.norm() < 1e-12);
        // Za(inf) = b11 = Jt (10.2 - 2.8667) = 170133 (eq. 45: 1.70e5).
        assert!(
            (za.num[0] / za.den[0] - 170133.33).abs() < 0.1,
            "{}",
            za.num[0]
        );
        // 1 / (Zp + Za) = BR / Zp on the imaginary axis.
        let br = BandReject::flagship();
        for w in [0.05, 0.3, 0.7, 2.0, 9.0] {
            let s = Complex64::new(0.0, w);
            let lhs = 1.0 / (plant.impedance().eval(s) + za.eval(s));
            let rhs = br.eval(s) / plant.impedance().eval(s);
            assert!((lhs - rhs).norm() < 1e-9 * rhs.norm(), "{w}");
        }
        // Eq. 44 to its printed rounding (0.3 %, NOTES.md).
        let eq44 = TransferFunction {
            num: vec![2.63e18, 3.42e19, 9.50e19, 4.55e19, 5.00e18],
            den: vec![1.55e13, 4.43e13, 4.72e13, 2.22e13, 3.87e12],
        };
        for w in [0.01, 0.1, 0.6, 1.0, 5.0] {
            let s = Complex64::new(0.0, w);
            let rel = (za.eval(s) - eq44.eval(s)).norm() / eq44.eval(s).norm();
            assert!(rel < 0.004, "{w}: {rel}");
        }
    }

    #[test]
    fn canonical_realization_matches_the_transfer_function() {
        for tf in [
            report_reduced(),
            report_passive_part(),
            SurfacePlant::flagship().band_reject_actuator(&BandReject::flagship()),
        ] {
            let l = Lti::from_tf(&tf).unwrap();
            for s in [Complex64::new(0.0, 0.4), Complex64::new(0.3, 2.0)] {
                let rel = (l.eval(s) - tf.eval(s)).norm() / tf.eval(s).norm();
                assert!(rel < 1e-10, "{rel}");
            }
        }
        assert!(matches!(
            Lti::from_tf(&SurfacePlant::flagship().impedance()),
            Err(SimError::ImproperImpedance { .. })
        ));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]

        /// The canonical realization of a random proper function with stable poles reproduces it.
        #[test]
        fn realization_round_trip(
            poles in proptest::collection::vec(0.05f64..20.0, 1..5),
            num in proptest::collection::vec(-10.0f64..10.0, 1..6),
            w in 0.01f64..100.0,
        ) {
            let mut den = vec![1.0];
            for p in &poles {
                den = crate::plant::tf::poly_mul(&den, &[1.0, *p]);
            }
            let num: Vec<f64> = num.into_iter().take(den.len()).collect();
            let tf = TransferFunction { num, den };
            let l = Lti::from_tf(&tf).unwrap();
            let s = Complex64::new(0.0, w);
            let want = tf.eval(s);
            proptest::prop_assert!((l.eval(s) - want).norm() <= 1e-8 * (1.0 + want.norm()));
        }
    }

    fn short_sea() -> SeaState {
        SeaState {
            components: 60,
            duration: 240.0,
            ramp: 40.0,
            ..SeaState::default()
        }
    }

    #[test]
    fn natural_response_has_the_variance_of_its_transfer_function() {
        // The steady-state RMS angle of 1/(s Zp) driven by the cosines is
        // sqrt(sum |H(j w_k)|^2 a_k^2 / 2); the time average estimates it.
        let plant = SurfacePlant::flagship();
        let sea = SeaState {
            duration: 1200.0,
            ..short_sea()
        };
        let r = simulate(&plant, &Design::natural(), &sea, &mut |_| {}).unwrap();
        let dist = sea.disturbance(&plant).unwrap();
        let h = |w: f64| {
            let s = Complex64::new(0.0, w);
            1.0 / (s * plant.impedance().eval(s))
        };
        let predicted = dist.filtered(h).variance().sqrt();
        assert!(
            (r.rms_angle_rad / predicted - 1.0).abs() < 0.1,
            "{} {predicted}",
            r.rms_angle_rad
        );
        assert_eq!(r.energy_j, 0.0);
    }

    #[test]
    fn designs_a_and_b_move_alike_and_passive_draws_nothing() {
        let plant = SurfacePlant::flagship();
        let sea = short_sea();
        let designs = flagship_designs(&plant);
        let results: Vec<DesignResult> = designs
            .iter()
            .map(|d| simulate(&plant, d, &sea, &mut |_| {}).unwrap())
            .collect();
        let (a, b, c) = (&results[1], &results[2], &results[3]);
        // Same total impedance: same motion.
        assert!((a.rms_angle_rad / b.rms_angle_rad - 1.0).abs() < 1e-3);
        // The passive network draws nothing and absorbs a positive energy.
        assert_eq!(c.energy_j, 0.0);
        assert!(c.passive_absorbed_j > 0.0);
        // The band reject attenuates the surface motion relative to the natural plant.
        assert!(a.rms_angle_rad < results[0].rms_angle_rad);
        // Energy balance: Za absorbs the same energy whichever way it is split,
        // -E_net(a) = E_passive(b) - E_net(b).
        let absorbed_a = -a.net_motor_energy_j;
        let absorbed_b = b.passive_absorbed_j - b.net_motor_energy_j;
        assert!(
            (absorbed_a / absorbed_b - 1.0).abs() < 1e-3,
            "{absorbed_a} {absorbed_b}"
        );
        assert!(
            absorbed_a > 0.0,
            "Za is positive real, so it absorbs net energy"
        );
    }
}
